"""The design study's objective: the LG motion ``z2`` and the force on the base
``FT`` per newton of impact force, on the grid that resolves every resonance, and
every strategy of notebooks 07 and 10 judged against a base-force target under
cycle-rate drift, by the actuator it takes.

Each strategy is evaluated quasi-statically at every rate of the drift band
``omega_0 (1 +/- d)`` (the steady state at that rate): a *fixed* strategy keeps
what it was designed with at ``omega_0`` (a counter-force in fixed proportion to
the impact force, a controller, a tuned absorber), a *tracking* one is
redesigned at each rate (the converged FXLMS canceller, the adaptive absorber).
The impact force's fundamental grows as ``omega^2`` (fixed PRA travel).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from lg_avc.assumptions import DESIGN_TARGET
from lg_avc.core.frequency import db_ratio, frequency_response
from lg_avc.core.parameters import AVCParameters, OPERATING_CASE_RULE
from lg_avc.core.resolved import resolving_grid
from lg_avc.core.validation import POSITIVE, ParameterSet, checked, instance, integer, param, real, reject
from lg_avc.studies.absorber import Absorber, absorber_response, adaptive_absorber_response, model_arrays, mount_alone_response, two_mass_response
from lg_avc.studies.actuator import InertialActuator, harmonic_sizing

__all__ = ["resolved_grid", "DesignTarget", "strategy_summary"]


def resolved_grid(w_min: float, w_max: float, points_per_decade: int, systems=(),
                  extra=()) -> np.ndarray:
    """The resolving grid of ``systems`` over ``[w_min, w_max]`` (rad/s), with ``extra``.

    The roots are the poles of each system and the transmission zeros of each of
    its SISO channels; the grid around them is :func:`lg_avc.core.resolved.resolving_grid`'s
    on a base of ``points_per_decade``. The frequencies ``extra`` (rad/s, for example
    the harmonics of the cycle rate) are added as they are.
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

    def band(self, omega0) -> np.ndarray:
        """The rates of the band around ``omega0`` (rad/s), shape ``np.shape(omega0) +
        (drift_points,)``."""
        omega0 = np.asarray(omega0, dtype=float)
        return omega0[..., None] * np.linspace(1 - self.drift, 1 + self.drift, self.drift_points)


@dataclasses.dataclass(frozen=True)
class _SummaryRow:
    """One strategy, worst cases over the band: ``worst_ft_db`` (largest ``|FT/F2|``, dB),
    ``worst_ft_reduction_db`` and ``worst_z2_reduction_db`` (smallest reductions against
    the mount alone, dB), ``meets`` the target; the largest ``peak_force`` (N; for the
    adaptive absorber the LM force emulating its stiffness), ``stroke`` (m; forcer
    travel, or an absorber's stroke) and ``peak_power`` (W), and ``feasible`` within the
    actuator's limits."""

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


@checked(p=OPERATING_CASE_RULE, fundamental_per_omega2=POSITIVE, target=instance(DesignTarget),
         actuator=instance(InertialActuator))
def strategy_summary(p: AVCParameters | str, fundamental_per_omega2: float, *,
                     target: DesignTarget = DesignTarget(), designs=None,
                     absorbers: dict[str, tuple[str, Absorber]] | None = None,
                     adaptive: Absorber | None = None,
                     actuator: InertialActuator = InertialActuator()) -> list[_SummaryRow]:
    """Every strategy on engine and mount ``p`` over the band of ``target``.

    Parameters
    ----------
    p : AVCParameters or str
        Engine, LM branch and mount (``k3``, ``c3``); its cycle rate is ``omega_0``.
    fundamental_per_omega2 : float
        ``|A_1| / omega^2`` of the impact force at fixed PRA travel, N s^2 (> 0).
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
    list of rows
        Each with ``key``, ``label`` and the worst cases over the band (``worst_ft_db``,
        ``worst_ft_reduction_db``, ``worst_z2_reduction_db`` in dB, ``meets``,
        ``peak_force`` in N, ``stroke`` in m, ``peak_power`` in W, ``feasible``).
    """
    w0 = p.operating_frequency
    w = target.band(w0)
    F = fundamental_per_omega2 * w ** 2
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
        rows.append(_SummaryRow(key, label, worst, float(np.min(db_ratio(alone_ft, FT))),
                                float(np.min(db_ratio(alone_z2, z2))), worst <= -target.reduction_db,
                                float(peak_force), float(stroke), float(power),
                                bool(stroke <= actuator.stroke_limit and power <= actuator.power_limit)))

    def lm(key, label, F1):                       # F1 per newton of F2, at each rate
        z1 = (per_f2.z1 + F1 * per_f1.z1) * F
        add(key, label, z1, (per_f2.z2 + F1 * per_f1.z2) * F, (per_f2.FT + F1 * per_f1.FT) * F,
            force=-F1 * F, body=z1)

    add("mount", "mount alone (before AVC)", 0 * w, alone_z2, alone_ft)
    add("none", "(a) Table 4.1's LM, no counter-force", per_f2.z1 * F, per_f2.z2 * F, per_f2.FT * F)
    lm("thesis", "(b) thesis: F1 = F2", np.ones_like(w))
    for name, tag in (("z2", "c"), ("FT", "d")):
        fixed = -getattr(at0[0], name) / getattr(at0[1], name)
        lm(f"cancel_{name}_fixed", f"({tag}) LM cancelling {name} at ω0, fixed gain",
           fixed * np.ones_like(w))
        lm(f"cancel_{name}_tracking", f"({tag}) LM cancelling {name}, tracking (FXLMS)",
           -getattr(per_f2, name) / getattr(per_f1, name))
    # collocated -F2: z2 = z1 = FT = 0 at every rate, the block does not move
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
