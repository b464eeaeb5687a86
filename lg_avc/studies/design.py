"""The objective measured: the LG motion ``z2`` and the force transmitted to the
base ``FT``, per newton of impact force, over frequency and at the harmonics
of the cycle rate, for the engine before AVC, after AVC and under every
strategy of notebook 07.

Before AVC (Appendix A, eq. A.1) the LG sits on its mount alone and the force
transmissibility is ``FT/F2 = (k3 + j w c3) / (k3 + j w c3 - M2 w^2)``; far
above the mount frequency it falls as ``(omega_m / omega)^2``. After AVC the
base also carries ``k1 z1`` (:func:`lg_avc.studies.cancellation.transmitted_force`).

The designer's chart: for a base-force target under cycle-rate drift, which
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

The summary table behind the designer's chart: every strategy of notebooks 07
and 10 on one engine and mount, under cycle-rate drift, by the target met and
the actuator it takes.

Each strategy is evaluated quasi-statically at every rate of the drift band
(the steady state at that rate; :mod:`lg_avc.studies.design.drift` simulates
the transients of drift): a *fixed* strategy keeps what it was designed with
at ``omega_0`` (a counter-force in fixed proportion to the impact force, a
controller, a tuned absorber), a *tracking* one is redesigned at each rate (the
converged FXLMS canceller, the adaptive absorber). The impact force's
fundamental grows as ``omega^2`` (fixed PRA travel).
"""

from __future__ import annotations

import dataclasses
import numpy as np

from lg_avc.assumptions import ABSORBER_DESIGN, DESIGN_TARGET
from lg_avc.core.frequency import db_ratio, frequency_response
from lg_avc.core.parameters import AVCParameters, OPERATING_CASE_RULE
from lg_avc.core.resolved import resolving_grid
from lg_avc.core.validation import DECIBELS_RULE, NONNEGATIVE, POSITIVE, ParameterSet, Rule, STATE_SPACE_RULE, UnknownNameError, array, checked, instance, integer, integers, mapping, optional, param, real, reject, sequence, text
from lg_avc.studies.absorber import Absorber, absorber_response, adaptive_absorber_response, model_arrays, mount_alone_response, tuned_absorber, two_mass_response
from lg_avc.studies.actuator import InertialActuator, harmonic_sizing
from lg_avc.studies.cancellation import HarmonicResponse, avc_plant

__all__ = ["resolved_grid", "open_loop_transfer", "closed_loop_transfer", "harmonic_ratio", "improves", "DesignTarget", "CHART_STRATEGIES", "CandidateResult", "DesignChart", "design_chart", "rule_branch", "SummaryRow", "strategy_summary"]


@checked(w_min=POSITIVE, w_max=POSITIVE, points_per_decade=integer(ge=1),
         systems=sequence(STATE_SPACE_RULE, nonempty=False), extra=array(ge=0, nonempty=False))
def resolved_grid(w_min: float, w_max: float, points_per_decade: int, systems=(),
                  extra=()) -> np.ndarray:
    """The resolving grid of ``systems`` over ``[w_min, w_max]`` (rad/s), with ``extra``.

    The roots are the poles of each system and the transmission zeros of each of
    its SISO channels; the grid around them is :func:`lg_avc.core.resolved.resolving_grid`'s
    (the grid of every Bode figure, :data:`lg_avc.assumptions.RESOLVED_GRID`) on a base of
    ``points_per_decade``. The frequencies ``extra`` (rad/s, for example the harmonics
    of the cycle rate) are added as they are.
    """
    if not w_max > w_min:
        reject("resolved_grid", "w_max", f"a finite real number > w_min = {w_min:g} (rad/s)", w_max)
    roots = [np.zeros(0, dtype=complex)]
    for sys in systems:
        roots.append(sys.poles())
        for i in range(sys.noutputs):
            for j in range(sys.ninputs):
                zeros = np.asarray(sys[i, j].zeros() if sys.nstates else [], dtype=complex)
                roots.append(zeros[np.isfinite(zeros)])
    w = resolving_grid(np.concatenate(roots), w_min, w_max, points_per_decade)
    extra = np.asarray(extra, dtype=float).ravel()
    return np.unique(np.concatenate([w, extra[(extra >= w_min) & (extra <= w_max)]]))


@checked(p=OPERATING_CASE_RULE, omega=array(ge=0))
def open_loop_transfer(p: AVCParameters | str, omega) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """``(z2/F2, FT/F2)`` over ``omega`` (m/N, 1) for the passive and fixed configurations.

    Keys: ``"mount_alone"`` (before AVC, Appendix A), ``"none"`` (Table 4.1's LM
    branch, no counter-force: "after AVC" in the thesis's sense), ``"thesis"``
    (the impact force fed to the LM input, ``F1 = F2``) and ``"absorber"`` (the
    LM branch retuned as an absorber at the cycle rate, ``k1 = 0``,
    :func:`lg_avc.studies.design.tuned_absorber`).
    """
    w = omega
    plant = avc_plant(p)
    H = frequency_response(plant, w)
    i2, iF = plant.output_index["z2"], plant.output_index["FT"]
    j1, j2 = plant.input_index["F1"], plant.input_index["F2"]
    out = {"mount_alone": mount_alone_response(p, w),
           "none": (H[i2, j2], H[iF, j2]),
           "thesis": (H[i2, j2] + H[i2, j1], H[iF, j2] + H[iF, j1])}
    r = absorber_response(p, tuned_absorber(p), w)
    out["absorber"] = (r.z2, r.FT)
    return out


def _design(value):
    if not callable(getattr(value, "closed_loop", None)):
        raise TypeError
    return value


#: A feedback design of the AVC plant (LQR, H-infinity): it has ``closed_loop()``.
_DESIGN = Rule("a feedback design with a closed_loop() (input F2; outputs z2, FT)", _design)


@checked(design=_DESIGN, omega=array(ge=0))
def closed_loop_transfer(design, omega) -> tuple[np.ndarray, np.ndarray]:
    """``(z2/F2, FT/F2)`` of a feedback design's closed loop (``design.closed_loop()``)."""
    cl = design.closed_loop()
    H = frequency_response(cl, omega)
    j = cl.input_index["F2"]
    return H[cl.output_index["z2"], j], H[cl.output_index["FT"], j]


@checked(response=instance(HarmonicResponse), name=text(), orders=integers(ge=1))
def harmonic_ratio(response: HarmonicResponse, name: str, orders=(1, 3, 5)) -> np.ndarray:
    """``X_h / F2_h`` at the given harmonic orders of a steady state (``name``: ``z2`` or ``FT``)."""
    if name not in response.signals:
        reject("harmonic_ratio", "name", f"one of the signals {tuple(response.signals)}", name,
               UnknownNameError)
    missing = [h for h in orders if h not in response.orders]
    if missing:
        reject("harmonic_ratio", "orders", f"orders of the steady state {response.orders.tolist()}",
               orders)
    idx = [int(np.flatnonzero(response.orders == h)[0]) for h in orders]
    return np.asarray(response.signals[name])[idx] / np.asarray(response.signals["F2"])[idx]


@checked(z2_reduction_db=DECIBELS_RULE, ft_reduction_db=DECIBELS_RULE, tolerance_db=NONNEGATIVE)
def improves(z2_reduction_db: float, ft_reduction_db: float, tolerance_db: float = 1.0) -> str:
    """Which target a strategy improves by more than ``tolerance_db``: ``"z2 and FT"``,
    ``"z2 only"``, ``"FT only"`` or ``"neither"`` (a reduction below ``-tolerance_db``
    makes a target worse, said as ``"... (FT worse)"``)."""
    z, f = z2_reduction_db > tolerance_db, ft_reduction_db > tolerance_db
    words = {(True, True): "z2 and FT", (True, False): "z2 only", (False, True): "FT only",
             (False, False): "neither"}[(z, f)]
    worse = [name for name, v in (("z2", z2_reduction_db), ("FT", ft_reduction_db))
             if v < -tolerance_db]
    return words + (f" ({' and '.join(worse)} worse)" if worse else "")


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


@dataclasses.dataclass(frozen=True)
class SummaryRow:
    """One strategy over the drift band (worst cases over the band).

    Attributes
    ----------
    key, label : str
    worst_ft_db : float
        Largest ``|FT/F2|`` over the band, dB.
    worst_ft_reduction_db : float
        Smallest reduction of ``|FT|`` against the mount alone over the band, dB.
    worst_z2_reduction_db : float
        Smallest reduction of ``|z2|`` against the mount alone, dB.
    meets : bool
        ``worst_ft_db <= -target.reduction_db``.
    peak_force, stroke, peak_power : float
        Largest over the band: N (the actuator's force; for the adaptive absorber the
        LM force emulating its change of stiffness), m (forcer travel; for an absorber its
        stroke), W.
    feasible : bool
        Stroke and power within the actuator's limits.
    """

    key: str
    label: str
    worst_ft_db: float
    worst_ft_reduction_db: float
    worst_z2_reduction_db: float
    meets: bool
    peak_force: float
    stroke: float
    peak_power: float
    feasible: bool


def _labelled(value, test) -> tuple:
    """``(label, thing)`` with a non-empty label and ``test(thing)`` passing."""
    if isinstance(value, (str, bytes)):
        raise TypeError
    label, thing = value
    return _LABEL.test(label), test(thing)


_LABEL = text()


def _design_summary(value):
    if not callable(getattr(value, "closed_loop", None)):
        raise TypeError
    return value


#: ``(label, design)`` with ``design.closed_loop()`` a feedback loop of the AVC plant.
_LABELLED_DESIGN = Rule("a pair (label, design) of a non-empty string and a feedback design "
                        "with a closed_loop()", lambda v: _labelled(v, _design_summary))

#: ``(label, Absorber)``.
_LABELLED_ABSORBER = Rule("a pair (label, Absorber) of a non-empty string and an Absorber",
                          lambda v: _labelled(v, instance(Absorber).test))


@checked(p=OPERATING_CASE_RULE, fundamental_per_omega2=POSITIVE, target=instance(DesignTarget),
         designs=optional(mapping(text(), _LABELLED_DESIGN)),
         absorbers=optional(mapping(text(), _LABELLED_ABSORBER)), adaptive=optional(instance(Absorber)),
         actuator=instance(InertialActuator))
def strategy_summary(p: AVCParameters | str, fundamental_per_omega2: float, *,
                     target: DesignTarget = DesignTarget(), designs=None,
                     absorbers: dict[str, tuple[str, Absorber]] | None = None,
                     adaptive: Absorber | None = None,
                     actuator: InertialActuator = InertialActuator()) -> list[SummaryRow]:
    """Every strategy on engine and mount ``p`` over the band of ``target``.

    Parameters
    ----------
    p : AVCParameters or str
        Engine, LM branch and mount (``k3``, ``c3``); its cycle rate is ``omega_0``.
    fundamental_per_omega2 : float
        ``|A_1| / omega^2`` of the impact force at fixed PRA travel, N s^2.
    target : DesignTarget
    designs : dict of str to (label, design), optional
        Feedback designs with a ``closed_loop()`` (input ``F2``; outputs ``z1``,
        ``z2``, ``FT``, ``F1``), fixed at their design.
    absorbers : dict of str to (label, Absorber), optional
        Passive absorbers (``k1 = 0``) to include.
    adaptive : Absorber, optional
        An absorber retuned to every rate (its damper kept).
    actuator : InertialActuator

    Returns
    -------
    list of SummaryRow
    """
    a1 = fundamental_per_omega2
    w0 = p.operating_frequency
    w = target.band(w0)
    F = a1 * w ** 2
    alone_z2, alone_ft = mount_alone_response(p, w, F)
    kw = model_arrays(p)
    per_f2 = two_mass_response(**kw, omega=w, f2=1.0)
    per_f1 = two_mass_response(**kw, omega=w, f1=-1.0, f2=0.0)          # per newton of F1
    at0 = (two_mass_response(**kw, omega=w0, f2=1.0), two_mass_response(**kw, omega=w0, f1=-1.0, f2=0.0))
    rows = []

    def add(key, label, z1, z2, FT, force=None, body=None, stroke=None, power=None,
            internal_force=None):
        if force is not None:
            s = harmonic_sizing(force, body, w, actuator.forcer_mass)
            peak_force, stroke, power = np.max(s.peak_force), np.max(s.stroke), np.max(s.peak_power)
        else:
            peak_force = 0.0 if internal_force is None else np.max(np.abs(internal_force))
            stroke = 0.0 if stroke is None else np.max(stroke)
            power = 0.0 if power is None else np.max(power)
        worst = float(np.max(-db_ratio(F, FT)))             # -inf: cancelled to rounding
        ft_red = float(np.min(db_ratio(alone_ft, FT)))
        z2_red = float(np.min(db_ratio(alone_z2, z2)))
        rows.append(SummaryRow(key, label, worst, ft_red, z2_red, worst <= -target.reduction_db,
                               float(peak_force), float(stroke), float(power),
                               bool(stroke <= actuator.stroke_limit and power <= actuator.power_limit)))

    add("mount", "mount alone (before AVC)", 0 * w, alone_z2, alone_ft)
    add("none", "(a) Table 4.1's LM, no counter-force", per_f2.z1 * F, per_f2.z2 * F, per_f2.FT * F)

    def lm(key, label, F1):                       # F1 per newton of F2, at each rate
        z1 = (per_f2.z1 + F1 * per_f1.z1) * F
        add(key, label, z1, (per_f2.z2 + F1 * per_f1.z2) * F, (per_f2.FT + F1 * per_f1.FT) * F,
            force=-F1 * F, body=z1)

    lm("thesis", "(b) thesis: F1 = F2", np.ones_like(w))
    for target_name, name in (("z2", "z2"), ("FT", "FT")):
        G_f = getattr(per_f2, target_name)
        G_u = getattr(per_f1, target_name)
        fixed = -getattr(at0[0], target_name) / getattr(at0[1], target_name)
        tag = "c" if name == "z2" else "d"
        lm(f"cancel_{name}_fixed", f"({tag}) LM cancelling {name} at ω0, fixed gain",
           fixed * np.ones_like(w))
        lm(f"cancel_{name}_tracking", f"({tag}) LM cancelling {name}, tracking (FXLMS)", -G_f / G_u)
    # Collocated -F2: z2 = z1 = FT = 0 at every rate, the block does not move.
    still = np.zeros_like(w, dtype=complex)
    add("collocated", "(e) collocated -F2 on the block", still, still, still, force=-F, body=still)
    for key, (label, design) in (designs or {}).items():
        cl = design.closed_loop()
        H = frequency_response(cl, w)
        j = cl.input_index["F2"]
        z1, z2, FT, F1 = (H[cl.output_index[n], j] * F for n in ("z1", "z2", "FT", "F1"))
        add(key, label, z1, z2, FT, force=-F1, body=z1)
    for key, (label, a) in (absorbers or {}).items():
        r = absorber_response(p, a, w, F)
        add(key, label, r.z1, r.z2, r.FT, stroke=np.abs(r.stroke))
    if adaptive is not None:
        r = adaptive_absorber_response(p, adaptive, w, F)
        add("adaptive", "adaptive absorber (LM emulating the stiffness)", r.response.z1,
            r.response.z2, r.response.FT, stroke=np.abs(r.response.stroke),
            power=r.emulation_peak_power, internal_force=r.emulation_force)
    return rows
