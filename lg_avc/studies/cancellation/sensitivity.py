"""Sensitivity of a cancellation: the residual against the counter-force's
amplitude and phase error, and the models as affine functions of one
stiffness or damping rate, evaluated for many errors at once.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import control as ct
import numpy as np

from lg_avc.assumptions import MODEL_ERROR
from lg_avc.core.arguments import FREQUENCIES_RULE, STATE_SPACE_RULE
from lg_avc.core.frequency import db_ratio
from lg_avc.core.parameters import CASE_RULE, AVCParameters, get_case
from lg_avc.core.validation import (
    POSITIVE,
    ParameterError,
    array,
    checked,
    choice,
    function,
    instance,
    optional,
    pair,
    real,
    reject,
    sequence,
)
from lg_avc.studies.cancellation.feedforward import cancelling_counter_force
from lg_avc.studies.cancellation.impact import ImpactProfile
from lg_avc.studies.cancellation.plants import avc_plant

__all__ = ["tracking_residual_db", "tracking_tolerance", "PERTURBED_FIELDS",
    "perturbed_parameters", "affine_family", "perturbed_frequency_response",
    "feedforward_model_error", "check_factors", "affine_response"]


@checked(amplitude_error=array(nonempty=False), phase_error_deg=array(nonempty=False))
def tracking_residual_db(amplitude_error, phase_error_deg) -> np.ndarray:
    """Residual of a cancellation whose counter-force is off in amplitude and phase.

    If the exact counter-force ``F*`` is delivered as ``(1 + e) e^{j phi} F*``, the
    residual at that harmonic is ``D (1 - (1 + e) e^{j phi})`` for the
    uncontrolled response ``D``, whatever the plant. Returns
    ``20 log10 |1 - (1 + e) e^{j phi}|`` in dB (negative = attenuation), broadcast
    over the inputs.

    Parameters
    ----------
    amplitude_error : array_like
        Relative amplitude error ``e`` (0.1 = 10 % too large).
    phase_error_deg : array_like
        Phase error ``phi``, degrees.
    """
    try:
        np.broadcast_shapes(amplitude_error.shape, phase_error_deg.shape)
    except ValueError:
        reject("tracking_residual_db", "phase_error_deg", f"an array broadcastable with "
               f"amplitude_error of shape {amplitude_error.shape}", phase_error_deg)
    e = amplitude_error
    phi = np.radians(phase_error_deg)
    with np.errstate(divide="ignore"):
        return 20.0 * np.log10(np.abs(1.0 - (1.0 + e) * np.exp(1j * phi)))


@checked(attenuation_db=POSITIVE, omega=optional(POSITIVE))
def tracking_tolerance(attenuation_db: float, omega: float | None = None) -> dict[str, float]:
    """How precisely the counter-force must be delivered for a given attenuation.

    From :func:`tracking_residual_db`: with no phase error the amplitude may be
    off by ``+/- r``, with ``r = 10^(-A/20)``; with no amplitude error the phase
    may be off by ``2 arcsin(r/2)``. ``omega`` (rad/s) converts the phase to a
    timing error, s.

    Returns
    -------
    dict
        ``"amplitude"`` (relative), ``"phase_deg"`` (deg) and, if ``omega`` is
        given, ``"timing_s"`` (s).
    """
    r = 10.0 ** (-attenuation_db / 20.0)
    phase = 2.0 * math.degrees(math.asin(min(r / 2.0, 1.0)))
    out = {"amplitude": r, "phase_deg": phase}
    if omega is not None:
        out["timing_s"] = math.radians(phase) / omega
    return out


#: Parameters varied in the robustness studies (Table 4.1's stiffnesses and damping).
PERTURBED_FIELDS: tuple[str, ...] = ("k1", "k2", "k3", "c")


@checked(
    p=CASE_RULE,
    fraction=real(gt=0, lt=1),
    fields=sequence(choice(PERTURBED_FIELDS), unique=True),
)
def perturbed_parameters(p: AVCParameters | str, fraction: float = MODEL_ERROR.value,
                         fields: Sequence[str] = PERTURBED_FIELDS
                         ) -> list[tuple[str, AVCParameters]]:
    """One-at-a-time perturbations ``field * (1 -/+ fraction)``.

    Returns
    -------
    list of (label, AVCParameters)
        Labels such as ``"k2 -20%"``.
    """
    p = get_case(p)
    out = []
    for field in fields:
        _field_value(p, field)
        for sign in (-1, 1):
            value = getattr(p, field) * (1 + sign * fraction)
            out.append((f"{field} {sign * 100 * fraction:+.0f}%", p.replace(**{field: value})))
    return out


def _field_value(p: AVCParameters, field: str) -> float:
    if field not in PERTURBED_FIELDS:
        raise ParameterError(f"field must be one of {PERTURBED_FIELDS}; got {field!r}")
    return getattr(p, field)


@checked(
    builder=function(),
    p=CASE_RULE,
    field=choice(PERTURBED_FIELDS),
    nominal=optional(STATE_SPACE_RULE),
)
def affine_family(builder: Callable[[AVCParameters], ct.StateSpace], p: AVCParameters | str,
                  field: str, nominal: ct.StateSpace | None = None):
    """A state-space model as an affine function of one stiffness or damping rate.

    The equations of motion are linear in ``k1``, ``k2``, ``k3`` and ``c``, and so
    are the matrices of any model built from them with fixed controller matrices
    (open or closed loop; the mount force ``k1 z1 + k3 z2`` makes ``C`` depend on
    ``k1`` and ``k3``). ``builder(p)`` is called at the nominal value ``v`` and at
    ``2 v``; the differences ``dX`` give ``X(f) = X + (f - 1) dX`` for a factor
    ``f`` on the field.

    ``nominal`` may pass ``builder(p)`` if it is already built.

    Returns
    -------
    (A, dA), (B, dB), (C, dC), (D, dD) : pairs of ndarray
        Nominal matrices and their changes per unit factor.
    """
    p = get_case(p)
    value = _field_value(p, field)
    a = builder(p) if nominal is None else nominal
    b = builder(p.replace(**{field: 2.0 * value}))
    return tuple((getattr(a, n), getattr(b, n) - getattr(a, n)) for n in ("A", "B", "C", "D"))


@checked(factors=array(gt=0))
def check_factors(factors) -> np.ndarray:
    f = np.atleast_1d(np.asarray(factors, dtype=float))
    if f.ndim != 1 or not np.all(np.isfinite(f)) or np.any(f <= 0):
        raise ParameterError("factors must be a 1-D array of finite values > 0")
    return f


@checked(
    builder=function(),
    p=CASE_RULE,
    field=choice(PERTURBED_FIELDS),
    factors=array(gt=0),
    omega=FREQUENCIES_RULE,
    nominal=optional(STATE_SPACE_RULE),
)
def perturbed_frequency_response(builder, p, field: str, factors, omega,
                                 nominal: ct.StateSpace | None = None) -> np.ndarray:
    """Frequency response for every factor on ``field``, vectorised.

    ``H(f, j w) = C(f) (j w I - A(f))^{-1} B(f) + D(f)`` with the affine
    matrices of :func:`affine_family`, solved for all factors and frequencies in
    one batched ``numpy.linalg.solve``.

    Returns
    -------
    ndarray, shape (len(factors), n_outputs, n_inputs, len(omega)), complex
    """
    return affine_response(affine_family(builder, p, field, nominal), factors, omega)


@checked(
    family=sequence(pair(array(), increasing=False)),
    factors=array(gt=0),
    omega=FREQUENCIES_RULE,
)
def affine_response(family, factors, omega) -> np.ndarray:
    (A, dA), (B, dB), (C, dC), (D, dD) = family
    f = check_factors(factors) - 1.0
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    n = A.shape[0]
    Af = A[None] + f[:, None, None] * dA[None]
    Bf = B[None] + f[:, None, None] * dB[None]
    Cf = C[None] + f[:, None, None] * dC[None]
    Df = D[None] + f[:, None, None] * dD[None]
    M = 1j * w[None, :, None, None] * np.eye(n)[None, None] - Af[:, None]
    X = np.linalg.solve(M, np.broadcast_to(Bf[:, None], M.shape[:2] + B.shape))
    return np.einsum("fij,fwjk->fikw", Cf, X) + Df[..., None]


@checked(
    p=CASE_RULE,
    profile=instance(ImpactProfile),
    field=choice(PERTURBED_FIELDS),
    factors=array(gt=0),
    target=choice(('z2', 'FT')),
)
def feedforward_model_error(p: AVCParameters | str, profile: ImpactProfile, field: str,
                            factors, target: str = "z2") -> np.ndarray:
    """Attenuation at the fundamental when the counter-force comes from a wrong model.

    The counter-force cancelling ``target`` at the fundamental is computed from
    the nominal parameters and applied to the plant with ``field`` scaled by each
    factor. Returns ``20 log10 |z2_open / z2_with_counter-force|`` (dB) on the
    perturbed plant, for ``z2`` (``target`` selects which output the nominal
    counter-force was designed to null).
    """
    p = get_case(p)
    F1 = cancelling_counter_force(p, profile, target=target, orders=(1,))[0]
    A2 = profile.phasors()[0]
    H = perturbed_frequency_response(avc_plant, p, field, factors, [profile.omega])[..., 0]
    plant = avc_plant(p)
    i, j1, j2 = plant.output_index["z2"], plant.input_index["F1"], plant.input_index["F2"]
    return db_ratio(H[:, i, j2] * A2, H[:, i, j1] * F1 + H[:, i, j2] * A2)

