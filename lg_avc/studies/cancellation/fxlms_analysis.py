"""The FXLMS canceller analysed: its equivalent LTI controller and loop, the
loop's pole radius against the secondary-path phase error, and the
comparison row of the canceller on the nominal and perturbed plants.
"""

from __future__ import annotations

import dataclasses
import math

import control as ct
import numpy as np

from lg_avc.assumptions import MODEL_ERROR
from lg_avc.core.parameters import OPERATING_CASE_RULE, AVCParameters, get_case
from lg_avc.core.validation import (
    ParameterError,
    array,
    checked,
    instance,
    optional,
    real,
    sequence,
)
from lg_avc.studies.cancellation.fxlms import (
    FXLMSResult,
    FXLMSSettings,
    _equivalent_loop,
    damped_plant,
    discrete_paths,
    model_response,
    simulate_fxlms_batch,
)
from lg_avc.studies.cancellation.harmonic import HarmonicResponse
from lg_avc.studies.cancellation.impact import ImpactProfile
from lg_avc.studies.cancellation.sensitivity import perturbed_parameters

__all__ = ["equivalent_loop", "loop_radius", "loop_radius_over_phase",
    "velocity_loop_damping", "FXLMSComparison", "perturbed_runs", "fxlms_comparison"]


@checked(
    p=OPERATING_CASE_RULE,
    settings=instance(FXLMSSettings),
    model=optional(OPERATING_CASE_RULE),
)
def equivalent_loop(p: AVCParameters | str, settings: FXLMSSettings = FXLMSSettings(),
                    model: AVCParameters | str | None = None) -> ct.StateSpace:
    """Closed loop of the secondary path, the error filter and the equivalent controller.

    ``control.feedback(S_e, C F_e, sign=+1)``, with ``S_e`` the discrete path from
    the LM command to the error. Its poles decide whether the canceller
    converges (all inside the unit circle) or diverges.
    """
    p = get_case(p)
    model = p if model is None else get_case(model)
    _, S, Fe = discrete_paths(p, settings)
    _, Sq, Feq = discrete_paths(model, settings)
    Shat = model_response(Sq, Feq, settings, p.operating_frequency)
    return _equivalent_loop(S, Fe, Shat, settings, p.operating_frequency)


@checked(
    p=OPERATING_CASE_RULE,
    settings=instance(FXLMSSettings),
    model=optional(OPERATING_CASE_RULE),
)
def loop_radius(p: AVCParameters | str, settings: FXLMSSettings = FXLMSSettings(),
                model: AVCParameters | str | None = None) -> float:
    """Largest pole modulus of :func:`equivalent_loop` (< 1: the canceller converges)."""
    return float(np.max(np.abs(np.linalg.eigvals(equivalent_loop(p, settings, model).A))))


@checked(p=OPERATING_CASE_RULE, phases_deg=array(), settings=instance(FXLMSSettings))
def loop_radius_over_phase(p: AVCParameters | str, phases_deg,
                           settings: FXLMSSettings = FXLMSSettings()) -> np.ndarray:
    """:func:`loop_radius` for each model phase error in ``phases_deg`` (deg).

    The plant, its discretisation and the error filter are built once.
    """
    p = get_case(p)
    phases = np.atleast_1d(np.asarray(phases_deg, dtype=float))
    if not np.all(np.isfinite(phases)):
        raise ParameterError("phases_deg must be finite (degrees)")
    _, S, Fe = discrete_paths(p, settings)
    exact = model_response(S, Fe, settings.replace(model_phase_deg=0.0), p.operating_frequency)
    out = np.empty(phases.size)
    for i, phi in enumerate(phases):
        loop = _equivalent_loop(S, Fe, exact * np.exp(1j * math.radians(phi)), settings,
                                p.operating_frequency)
        out[i] = np.max(np.abs(np.linalg.eigvals(loop.A)))
    return out


@checked(p=OPERATING_CASE_RULE, gains=array(ge=0))
def velocity_loop_damping(p: AVCParameters | str, gains) -> np.ndarray:
    """Smallest modal damping ratio of :func:`damped_plant` for each gain (N s/m).

    The state matrix is affine in the gain, ``A(g) = A(0) + g (A(1) - A(0))``;
    the eigenvalues of all gains are computed in one vectorised call.
    """
    p = get_case(p)
    g = np.atleast_1d(np.asarray(gains, dtype=float))
    if not np.all(np.isfinite(g)) or np.any(g < 0):
        raise ParameterError("gains must be finite and >= 0 (N s/m)")
    A0 = damped_plant(p, 0.0).A
    dA = damped_plant(p, 1.0).A - A0
    poles = np.linalg.eigvals(A0[None] + g[:, None, None] * dA[None])
    return np.min(-poles.real / np.abs(poles), axis=1)


@dataclasses.dataclass(frozen=True)
class FXLMSComparison:
    """FXLMS entry of :func:`lg_avc.studies.cancellation.compare_strategies`.

    Attributes
    ----------
    label : str
    steady_state : HarmonicResponse
        Last simulated cycle on the nominal plant.
    worst_model_error_db : float
        Smallest attenuation of ``z2`` at the cycle rate (last cycle) over the
        plants with +/-``fraction`` errors in ``k1``, ``k2``, ``k3``, ``c``, the
        canceller's model being the nominal plant.
    worst_phase_error_deg : float
        Largest phase error of the nominal model over those plants, degrees.
    note : str
    """

    label: str
    steady_state: HarmonicResponse
    worst_model_error_db: float
    worst_phase_error_deg: float
    note: str


@checked(p=OPERATING_CASE_RULE, settings=instance(FXLMSSettings), fraction=real(gt=0, lt=1))
def perturbed_runs(p: AVCParameters | str, settings: FXLMSSettings = FXLMSSettings(),
                   fraction: float = MODEL_ERROR.value) -> list[tuple]:
    """Run specifications for :func:`simulate_fxlms_batch`: every one-at-a-time
    perturbed plant, each with the nominal plant as the canceller's model."""
    p = get_case(p)
    return [(q, p, settings.model_phase_deg, settings.model_gain)
            for _, q in perturbed_parameters(p, fraction)]


@checked(
    p=OPERATING_CASE_RULE,
    profile=instance(ImpactProfile),
    settings=instance(FXLMSSettings),
    fraction=real(gt=0, lt=1),
    nominal=optional(instance(FXLMSResult)),
    perturbed=optional(sequence(instance(FXLMSResult))),
)
def fxlms_comparison(p: AVCParameters | str, profile: ImpactProfile,
                     settings: FXLMSSettings = FXLMSSettings(),
                     fraction: float = MODEL_ERROR.value,
                     nominal: FXLMSResult | None = None,
                     perturbed: list[FXLMSResult] | None = None) -> FXLMSComparison:
    """Run the canceller on the nominal and on every perturbed plant.

    The model is always the nominal plant (with the settings' gain and phase
    error); the plant is perturbed one parameter at a time
    (:func:`perturbed_runs`). Results already simulated may be passed as
    ``nominal`` and ``perturbed`` (in the order of :func:`perturbed_runs`).
    """
    p = get_case(p)
    runs = [] if perturbed is not None else perturbed_runs(p, settings, fraction)
    if nominal is None:
        runs = [(p, None, settings.model_phase_deg, settings.model_gain)] + runs
    results = simulate_fxlms_batch(runs, profile, settings) if runs else []
    if nominal is None:
        nominal, results = results[0], results[1:]
    if perturbed is not None:
        results = list(perturbed)
    worst = min(float(r.attenuation_db("z2", 1)[-1]) for r in results)
    phase = max(float(np.max(np.abs(r.model_phase_error_deg))) for r in results)
    s = settings
    label = (f"FXLMS on {s.error}, orders {','.join(map(str, s.orders))} "
             f"({s.cycles} cycles)")
    note = (f"LM velocity loop g = {s.damping_gain:g} N s/m; error high-pass order "
            f"{s.highpass_order} at {s.highpass_fraction:g} w0; step {s.step:g}/cycle")
    return FXLMSComparison(label, nominal.steady_state, worst, phase, note)

