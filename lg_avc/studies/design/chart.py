"""The designer's chart: for a base-force target under cycle-rate drift, which
strategy meets it with the least actuator power and stroke, over cycle times
and mount frequencies.

Every design point is an engine of Table 4.1's masses whose PRA travels a
fixed distance at the cycle rate ``omega`` (so the impact force's fundamental
grows as ``omega^2``, :mod:`lg_avc.studies.design.excitation`), on a mount of
frequency ``omega_m`` and damping ratio ``zeta_3``. The target is
``|FT / F2| <= -R`` dB at the fundamental for every rate in
``omega_0 (1 +/- d)``. The candidates, each evaluated on the whole band in one
vectorised expression:

``mount``
    the mount alone (no device; no power, no stroke);
``absorber``
    the LM mass as a passive absorber (``k1 = 0``), its tuning and damping
    chosen by brute force for the least worst-case ``|FT/F2|`` over the band;
``adaptive``
    the same absorber retuned to every rate (``k = M1 omega^2``), with the
    damper of the Table 4.1 rule; its power is that of the LM emulating the
    change of stiffness;
``collocated``
    an inertial actuator on the engine block, tracking the rate, with the least
    force that meets the target at each rate;
``lm``
    the LM of the Table 4.1 rule driven to reduce ``FT`` (strategy (d) of
    notebook 07), tracking, with the least force that meets the target.

A candidate qualifies if it meets the target everywhere in the band within
the actuator's stroke and power limits; the winner is the qualifying one of
least peak power, then least stroke.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from lg_avc.assumptions import ABSORBER_DESIGN, DESIGN_TARGET
from lg_avc.core.parameters import OPERATING_CASE_RULE, AVCParameters
from lg_avc.core.validation import (
    NONNEGATIVE,
    POSITIVE,
    ParameterSet,
    array,
    checked,
    instance,
    integer,
    optional,
    param,
    real,
)
from lg_avc.studies.cancellation.actuator import InertialActuator, harmonic_sizing
from lg_avc.studies.design.dynamics import two_mass_response

__all__ = ["DesignTarget", "CHART_STRATEGIES", "CandidateResult", "DesignChart", "design_chart",
           "rule_branch"]


@dataclasses.dataclass(frozen=True)
class DesignTarget(ParameterSet):
    """The designer's target.

    Parameters
    ----------
    reduction_db : float
        ``|FT/F2|`` must be at most ``-reduction_db`` dB (> 0).
    drift : float
        For every rate within ``omega_0 (1 +/- drift)`` (0 <= drift < 1).
    drift_points : int
        Rates sampled across the band (>= 2, edges included).
    """

    reduction_db: float = param(POSITIVE, DESIGN_TARGET["reduction_db"])
    drift: float = param(real(ge=0, lt=1), DESIGN_TARGET["drift"])
    drift_points: int = param(integer(ge=2), DESIGN_TARGET["drift_points"])

    @property
    def limit(self) -> float:
        """The largest ``|FT/F2|`` allowed, ``10^(-R/20)``."""
        return 10.0 ** (-self.reduction_db / 20.0)

    @checked(omega0=array(gt=0))
    def band(self, omega0) -> np.ndarray:
        """The rates of the band, shape ``np.shape(omega0) + (drift_points,)``, rad/s
        (``omega0`` > 0, rad/s)."""
        return omega0[..., None] * np.linspace(1 - self.drift, 1 + self.drift,
                                                           self.drift_points)


#: Candidates of the chart, key -> label.
CHART_STRATEGIES: dict[str, str] = {
    "mount": "mount alone",
    "absorber": "passive absorber (band-optimal)",
    "adaptive": "adaptive absorber (LM emulating the stiffness)",
    "collocated": "inertial actuator on the engine block",
    "lm": "LM counter-force on FT (d)",
}


@dataclasses.dataclass(frozen=True)
class CandidateResult:
    """One candidate over the chart (arrays of shape ``(n_T, n_f)``).

    Attributes
    ----------
    worst_db : ndarray
        Largest ``|FT/F2|`` over the band, dB.
    meets : ndarray of bool
        ``worst_db <= -reduction_db``.
    peak_force, stroke, peak_power : ndarray
        Largest over the band: N, m (forcer travel, or the absorber's stroke), W.
    feasible : ndarray of bool
        Stroke and power within the actuator's limits.
    """

    worst_db: np.ndarray
    meets: np.ndarray
    peak_force: np.ndarray
    stroke: np.ndarray
    peak_power: np.ndarray
    feasible: np.ndarray

    @property
    def qualifies(self) -> np.ndarray:
        return self.meets & self.feasible


@dataclasses.dataclass(frozen=True)
class DesignChart:
    """The chart: every candidate on every design point and the winner.

    Attributes
    ----------
    cycle_times : ndarray, shape (n_T,)
        s.
    mount_frequencies : ndarray, shape (n_f,)
        rad/s.
    candidates : dict of str to CandidateResult
        Keys of :data:`CHART_STRATEGIES`.
    winner : ndarray of int, shape (n_T, n_f)
        Index into :data:`CHART_STRATEGIES` of the winner, ``-1`` where none qualifies.
    target : DesignTarget
    """

    cycle_times: np.ndarray
    mount_frequencies: np.ndarray
    candidates: dict
    winner: np.ndarray
    target: DesignTarget

    @checked(i=integer(), j=integer())
    def winner_key(self, i: int, j: int) -> str | None:
        """The key of the winner at cycle time ``i`` and mount frequency ``j`` (indices,
        negative from the end), ``None`` where no candidate qualifies."""
        k = int(self.winner[i, j])
        return None if k < 0 else list(CHART_STRATEGIES)[k]


@checked(p=OPERATING_CASE_RULE, cycle_times=array(gt=0))
def rule_branch(p: AVCParameters, cycle_times) -> dict[str, np.ndarray]:
    """``k1``, ``k2``, ``c`` of the Table 4.1 rule at other cycle times, from ``p``'s row.

    The rule makes every stiffness scale as ``1/T^2`` and the damping rate as
    ``1/T`` (notebook 03): ``k(T) = k (T_p/T)^2``, ``c(T) = c T_p/T``.
    """
    s = p.cycle_time / cycle_times
    return {"k1": p.k1 * s ** 2, "k2": p.k2 * s ** 2, "c": p.c * s}


def _least_force(G_u, G_f, limit):
    """Least control phasor per newton of impact force with ``|G_f + G_u u| <= limit``."""
    need = np.clip(1.0 - limit / np.abs(G_f), 0.0, None)
    return -(G_f / G_u) * need


@checked(p=OPERATING_CASE_RULE, fundamental_per_omega2=POSITIVE, cycle_times=array(1, gt=0),
         mount_frequencies=array(1, gt=0), target=instance(DesignTarget), mount_damping=NONNEGATIVE,
         actuator=instance(InertialActuator), tunings=optional(array(1, gt=0)),
         damping_ratios=optional(array(1, ge=0)))
def design_chart(p: AVCParameters | str, fundamental_per_omega2: float, cycle_times,
                 mount_frequencies, *, target: DesignTarget = DesignTarget(),
                 mount_damping: float = 0.0, actuator: InertialActuator = InertialActuator(),
                 tunings=None, damping_ratios=None) -> DesignChart:
    """Evaluate every candidate of :data:`CHART_STRATEGIES` on every design point.

    Parameters
    ----------
    p : AVCParameters or str
        Masses and the LM branch of the Table 4.1 rule (scaled to each cycle time).
    fundamental_per_omega2 : float
        ``|A_1| / omega^2`` of the impact force at fixed PRA travel, N s^2 (> 0).
    cycle_times : array_like
        s.
    mount_frequencies : array_like
        rad/s.
    target : DesignTarget
    mount_damping : float
        Mount damping ratio ``zeta_3`` (>= 0).
    actuator : InertialActuator
    tunings, damping_ratios : array_like, optional
        Grid of the passive absorber (default the ranges of
        :data:`lg_avc.assumptions.ABSORBER_DESIGN` with 11 tunings and 8 damping ratios).
    """
    a1, T, wm, zeta3 = fundamental_per_omega2, cycle_times, mount_frequencies, mount_damping
    w0 = 2.0 * np.pi / T
    w = target.band(w0)[:, None, :]                                    # (nT, 1, nb)
    k3 = p.M2 * wm[None, :, None] ** 2                                 # (1, nf, 1)
    c3 = 2.0 * zeta3 * np.sqrt(k3 * p.M2)
    F = a1 * w ** 2                                                    # impact fundamental, N
    limit = target.limit
    mount_k = k3 + 1j * w * c3
    Tm = mount_k / (mount_k - p.M2 * w ** 2)
    out = {}
    zero = np.zeros(np.broadcast_shapes(w.shape, k3.shape))

    def result(FT, force, stroke, power):
        worst = np.max(np.abs(FT), axis=-1)
        stroke, power = np.max(stroke, axis=-1), np.max(power, axis=-1)
        return CandidateResult(20 * np.log10(worst), worst <= limit * (1 + 1e-12),
                               np.max(np.abs(force), axis=-1), stroke, power,
                               (stroke <= actuator.stroke_limit) & (power <= actuator.power_limit))

    out["mount"] = result(Tm + zero, zero, zero, zero)
    # Passive absorber: brute force over tuning x damping, the best worst case per point.
    if tunings is None:
        tunings = np.linspace(ABSORBER_DESIGN["tuning_min"], ABSORBER_DESIGN["tuning_max"], 11)
    if damping_ratios is None:
        damping_ratios = np.concatenate([[0.0], np.geomspace(ABSORBER_DESIGN["zeta_min"],
                                                             ABSORBER_DESIGN["zeta_max"], 7)])
    best = np.full(zero.shape[:-1], np.inf)
    best_stroke = np.zeros_like(best)
    for x in np.asarray(tunings, dtype=float):
        ka = p.M1 * (x * w0[:, None, None]) ** 2
        for zeta in np.asarray(damping_ratios, dtype=float):
            r = two_mass_response(M1=p.M1, M2=p.M2, k1=0.0, k2=ka,
                                  k3=k3, c=2 * zeta * np.sqrt(ka * p.M1), c3=c3, omega=w)
            worst = np.max(np.abs(r.FT), axis=-1)
            better = worst < best
            best = np.where(better, worst, best)
            best_stroke = np.where(better, np.max(np.abs(r.stroke) * F, axis=-1), best_stroke)
    out["absorber"] = CandidateResult(20 * np.log10(best), best <= limit, 0 * best, best_stroke,
                                      0 * best, best_stroke <= actuator.stroke_limit)
    # Adaptive absorber: k = M1 w^2 at every rate, the damper of the rule at this cycle time.
    branch = rule_branch(p, T)
    c_abs = branch["c"][:, None, None]
    k0 = p.M1 * w0[:, None, None] ** 2
    ka = p.M1 * w ** 2
    r = two_mass_response(M1=p.M1, M2=p.M2, k1=0.0, k2=ka, k3=k3, c=c_abs, c3=c3, omega=w)
    emul = (ka - k0) * r.stroke * F
    out["adaptive"] = result(r.FT, emul, np.abs(r.stroke) * F,
                             0.5 * np.abs(emul) * np.abs(w * r.stroke * F))
    # Collocated inertial actuator: least force on the block.
    u = _least_force(Tm, Tm, limit)                                    # Fc per newton of F2
    z2 = (1.0 + u) / (mount_k - p.M2 * w ** 2)
    s = harmonic_sizing(u * F, z2 * F, w, actuator.forcer_mass)
    out["collocated"] = result(Tm * (1.0 + u), s.peak_force, s.stroke, s.peak_power)
    # The LM of the Table 4.1 rule: least F1 on FT (the force on M1 is -F1, eq. 4.1).
    kw = dict(M1=p.M1, M2=p.M2, k1=branch["k1"][:, None, None], k2=branch["k2"][:, None, None],
              k3=k3, c=c_abs, c3=c3, omega=w)
    rf = two_mass_response(**kw, f1=0.0, f2=1.0)
    ru = two_mass_response(**kw, f1=-1.0, f2=0.0)
    F1 = _least_force(ru.FT, rf.FT, limit)
    s = harmonic_sizing(-F1 * F, (rf.z1 + F1 * ru.z1) * F, w, actuator.forcer_mass)
    out["lm"] = result(rf.FT + F1 * ru.FT, s.peak_force, s.stroke, s.peak_power)
    # The winner: least peak power, then least stroke, among those that qualify.
    keys = list(CHART_STRATEGIES)
    power = np.stack([np.where(out[k].qualifies, out[k].peak_power, np.inf) for k in keys])
    stroke = np.stack([np.where(out[k].qualifies, out[k].stroke, np.inf) for k in keys])
    order = np.lexsort((stroke, power), axis=0)[0]
    any_ok = np.any(np.isfinite(power), axis=0)
    return DesignChart(T, wm, out, np.where(any_ok, order, -1), target)
