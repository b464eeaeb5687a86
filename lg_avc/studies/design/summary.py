"""The summary table behind the designer's chart: every strategy of notebooks 07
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

from lg_avc.core.frequency import db_ratio, frequency_response
from lg_avc.core.parameters import OPERATING_CASE_RULE, AVCParameters
from lg_avc.core.validation import (
    POSITIVE,
    Rule,
    checked,
    instance,
    mapping,
    optional,
    text,
)
from lg_avc.studies.cancellation.actuator import InertialActuator, harmonic_sizing
from lg_avc.studies.design.absorber import (
    Absorber,
    absorber_response,
    adaptive_absorber_response,
    mount_alone_response,
)
from lg_avc.studies.design.chart import DesignTarget
from lg_avc.studies.design.dynamics import model_arrays, two_mass_response

__all__ = ["SummaryRow", "strategy_summary"]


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


def _design(value):
    if not callable(getattr(value, "closed_loop", None)):
        raise TypeError
    return value


#: ``(label, design)`` with ``design.closed_loop()`` a feedback loop of the AVC plant.
_LABELLED_DESIGN = Rule("a pair (label, design) of a non-empty string and a feedback design "
                        "with a closed_loop()", lambda v: _labelled(v, _design))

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
