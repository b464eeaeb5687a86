"""Every strategy at the operating point in one comparison: feedforward, FXLMS,
LQR, LQR with an internal model, H-infinity.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from lg_avc.assumptions import MODEL_ERROR
from lg_avc.core.frequency import db_ratio, frequency_response
from lg_avc.core.parameters import OPERATING_CASE_RULE, AVCParameters, get_case
from lg_avc.core.validation import checked, instance, optional, real
from lg_avc.studies.cancellation.actuator import (
    ActuatorSizing,
    InertialActuator,
    strategy_sizing,
)
from lg_avc.studies.cancellation.feedforward import STRATEGY_LABELS, operating_point
from lg_avc.studies.cancellation.fxlms_analysis import FXLMSComparison
from lg_avc.studies.cancellation.harmonic import (
    HarmonicResponse,
    closed_loop_harmonic_response,
)
from lg_avc.studies.cancellation.hinf import HinfDesign
from lg_avc.studies.cancellation.impact import ImpactProfile
from lg_avc.studies.cancellation.lqr import CancellationLQRDesign
from lg_avc.studies.cancellation.plants import avc_plant, collocated_plant
from lg_avc.studies.cancellation.robustness import closed_loop_robustness
from lg_avc.studies.cancellation.sensitivity import perturbed_parameters

__all__ = ["FEEDBACK_LABELS", "StrategySummary", "compare_strategies"]

#: Feedback strategies of :func:`compare_strategies`, key -> label.
FEEDBACK_LABELS: dict[str, str] = {
    "lqr": "LQR state feedback",
    "lqr_internal_model": "LQR + internal model of the cycle rate",
    "hinf": "H-infinity output feedback (z2 measured)",
}


@dataclasses.dataclass(frozen=True)
class StrategySummary:
    """One row of the comparison table (all from the model).

    Attributes
    ----------
    key : str
        Stable identifier: a key of :data:`STRATEGY_LABELS`, or ``"fxlms"``,
        ``"lqr"``, ``"lqr_internal_model"``, ``"hinf"`` (see :data:`FEEDBACK_LABELS`).
    strategy : str
        The label shown in tables.
    z2_fundamental_db : float
        Attenuation of ``z2`` at the cycle rate, dB (``inf``: exact).
    z2_total_db : float
        Attenuation of the RMS of ``z2`` over the harmonics 1..max_order, dB.
    ft_total_db : float
        Attenuation of the RMS of the transmitted force, dB (negative: larger).
    peak_force : float
        Peak counter-force over the cycle, N (LM ``F1`` or collocated ``Fc``).
    actuator : ActuatorSizing
        What the inertial actuator making the counter-force must deliver: its
        forcer's stroke, velocity and power, and whether they fit its limits
        (:func:`lg_avc.studies.cancellation.strategy_sizing`).
    worst_model_error_db : float or None
        Smallest ``z2`` attenuation at the cycle rate over the +/-20 % errors in
        ``k1``, ``k2``, ``k3``, ``c`` (``None`` where it does not apply).
    note : str
    """

    key: str
    strategy: str
    z2_fundamental_db: float
    z2_total_db: float
    ft_total_db: float
    peak_force: float
    actuator: ActuatorSizing
    worst_model_error_db: float | None
    note: str = ""


def _summary(key: str, name: str, base: HarmonicResponse, r: HarmonicResponse, worst, note="",
             force: str | None = None,
             actuator: InertialActuator = InertialActuator()) -> StrategySummary:
    if force is None:
        force = "Fc" if np.any(r.signals["Fc"] != 0) else "F1"
    return StrategySummary(
        key, name,
        db_ratio(base.signals["z2"][0], r.signals["z2"][0]),
        db_ratio(base.rms("z2"), r.rms("z2")),
        db_ratio(base.rms("FT"), r.rms("FT")),
        r.peak(force), strategy_sizing(r, actuator), worst, note)


@checked(
    p=OPERATING_CASE_RULE,
    profile=instance(ImpactProfile),
    fxlms=optional(instance(FXLMSComparison)),
    lqr=optional(instance(CancellationLQRDesign)),
    lqr_im=optional(instance(CancellationLQRDesign)),
    hinf=optional(instance(HinfDesign)),
    fraction=real(gt=0, lt=1),
    actuator=instance(InertialActuator),
)
def compare_strategies(p: AVCParameters | str, profile: ImpactProfile, *, fxlms=None,
                       lqr: CancellationLQRDesign | None = None, lqr_im: CancellationLQRDesign | None = None,
                       hinf: HinfDesign | None = None, fraction: float = MODEL_ERROR.value,
                       actuator: InertialActuator = InertialActuator()) -> list[StrategySummary]:
    """The comparison table: every strategy at the operating point.

    Parameters
    ----------
    p : AVCParameters or str
    profile : ImpactProfile
    fxlms : lg_avc.studies.cancellation.FXLMSComparison, optional
        FXLMS entry to include (:func:`lg_avc.studies.cancellation.fxlms_comparison`: steady
        state of the last simulated cycle, worst case over the perturbed plants).
    lqr, lqr_im, hinf : designs, optional
        Feedback designs to include.
    fraction : float
        Parameter error for the model-error column (0.2 = +/-20 %).
    actuator : InertialActuator
        The actuator every counter-force is sized for.

    Returns
    -------
    list of StrategySummary
        Feedforward strategies first (see :data:`STRATEGY_LABELS`), then FXLMS,
        LQR, LQR with internal model, H-infinity.
    """
    p = get_case(p)
    op = operating_point(p, profile)
    base = op["none"]
    perturbed = perturbed_parameters(p, fraction)

    w1 = [profile.omega]
    A1 = profile.phasors()[0]
    responses = []
    for _, q in perturbed:
        lm, colloc = avc_plant(q), collocated_plant(q)
        responses.append((frequency_response(lm, w1, "z2", "F1")[0],
                          frequency_response(lm, w1, "z2", "F2")[0],
                          frequency_response(colloc, w1, "z2", "Fc")[0]))

    def worst_feedforward(key):
        F1, Fc = op[key].signals["F1"][0], op[key].signals["Fc"][0]
        return float(min(db_ratio(g2 * A1, g1 * F1 + g2 * A1 + gc * Fc)
                         for g1, g2, gc in responses))

    rows = [_summary("none", STRATEGY_LABELS["none"], base, base, None, actuator=actuator)]
    for key in ("thesis", "cancel_z2", "cancel_z2_all", "cancel_ft", "collocated",
                "collocated_all"):
        rows.append(_summary(key, STRATEGY_LABELS[key], base, op[key], worst_feedforward(key),
                             actuator=actuator))
    if fxlms is not None:
        rows.append(_summary("fxlms", fxlms.label, base, fxlms.steady_state,
                             fxlms.worst_model_error_db, fxlms.note, force="F1",
                             actuator=actuator))
    for key, design in (("lqr", lqr), ("lqr_internal_model", lqr_im), ("hinf", hinf)):
        if design is None:
            continue
        robust = closed_loop_robustness(design, fraction)
        unstable = [r.label for r in robust if not r.stable]
        worst = min(r.attenuation_db for r in robust[1:]) if not unstable else -math.inf
        note = f"unstable for {', '.join(unstable)}" if unstable else "stable for every error"
        steady = closed_loop_harmonic_response(design.closed_loop(), profile)
        rows.append(_summary(key, FEEDBACK_LABELS[key], base, steady, worst, note,
                             actuator=actuator))
    return rows

