"""The model's frequencies and damping against the engine's cycle rate.

With every stiffness proportional to ``1/T^2`` and ``c`` to ``1/T``, each
natural frequency is a fixed fraction of the cycle rate ``2 pi / T``:
:func:`frequency_picture` puts them side by side with the modal damping the
damper really gives; :func:`cycle_rate_response` is the LG response on a
frequency axis scaled by the cycle rate, at given ratios or
(:func:`resolved_cycle_rate_response`) on a resolving grid with its exact peaks.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from lg_avc.core.avc import avc_transfer_matrix, mass_matrix, stiffness_matrix
from lg_avc.core.frequency import frequency_response
from lg_avc.core.modal import modal_damping_ratios, undamped_modes
from lg_avc.core.parameters import CASE_RULE, OPERATING_CASE_RULE, AVCParameters, get_case
from lg_avc.core.resolved import ResolvedResponse, resolved_response
from lg_avc.core.validation import (
    POSITIVE,
    ParameterError,
    array,
    checked,
    optional,
    reject,
    text,
    unchanged,
)

__all__ = ["FrequencyPicture", "frequency_picture", "locked_frequency", "cycle_rate_response",
           "resolved_cycle_rate_response"]


@dataclasses.dataclass(frozen=True)
class FrequencyPicture:
    """The model's frequencies and damping against the engine's operating point.

    Attributes
    ----------
    case : str
    operating_frequency : float
        ``2 pi / T``, rad/s.
    natural_frequencies : ndarray, shape (2,)
        Undamped natural frequencies, rad/s.
    ratios : ndarray, shape (2,)
        ``natural_frequencies / operating_frequency``.
    natural_times_cycle : ndarray, shape (2,)
        ``omega_i T`` (1): the same for every case if the rule holds.
    modal_zeta : ndarray, shape (2,)
        Damping ratio the damper ``c`` gives each undamped mode.
    design_zeta : float
        ``c / (2 sqrt(k2 M2))``: the ratio ``c`` was designed for.
    coupling : float
        Off-diagonal term of ``Phi^T C Phi``, 1/s.
    """

    case: str
    operating_frequency: float
    natural_frequencies: np.ndarray
    ratios: np.ndarray
    natural_times_cycle: np.ndarray
    modal_zeta: np.ndarray
    design_zeta: float
    coupling: float


@checked(case=unchanged(OPERATING_CASE_RULE), name=optional(text()))
def frequency_picture(case: str | AVCParameters, name: str | None = None) -> FrequencyPicture:
    """Natural frequencies vs ``2 pi / T`` and modal damping vs the design value."""
    p = get_case(case)
    label = name if name is not None else (case if isinstance(case, str) else "custom")
    w = undamped_modes(p).frequencies
    w_op = p.operating_frequency
    zeta, coupling = modal_damping_ratios(p)
    return FrequencyPicture(label, w_op, w, w / w_op, w * p.cycle_time, zeta,
                            p.c / (2.0 * math.sqrt(p.k2 * p.M2)), float(coupling))


@checked(case=CASE_RULE)
def locked_frequency(case: str | AVCParameters) -> float:
    """Frequency of the two masses moving together, ``sqrt((k1 + k3)/(M1 + M2))``, rad/s.

    The Rayleigh quotient of ``u = (1, 1)``: the only motion in which ``k1``
    and ``k3`` act "in parallel" (section 4.1.1); ``k2`` and ``c`` do not
    enter it. The in-phase mode is close to it, which is why the damper
    barely damps that mode.
    """
    p = get_case(case)
    u = np.ones(2)
    return float(np.sqrt(u @ stiffness_matrix(p) @ u / (u @ mass_matrix(p) @ u)))


@checked(case=OPERATING_CASE_RULE, ratio=array(ndim=1, gt=0))
def cycle_rate_response(case: str | AVCParameters, ratio: np.ndarray) -> np.ndarray:
    """Normalised LG response ``k3 z22(j omega)`` at ``omega = ratio * 2 pi/T`` (1).

    ``z22`` per newton times ``k3``: the LG displacement over ``F2/k3``, the
    static deflection of the LG alone on its spring (a pure number; 1 at
    ``omega = 0`` before AVC).

    With every stiffness proportional to ``1/T^2`` and ``c`` to ``1/T``, this
    curve is the same for every cycle time: a printed value that breaks the
    rule shows as a difference between the cases.
    """
    p = get_case(case)
    ratio = np.asarray(ratio, dtype=float)
    if ratio.ndim != 1 or not np.all(np.isfinite(ratio)) or np.any(ratio <= 0):
        raise ParameterError("ratio must be a 1-D array of finite values > 0 (omega / (2 pi/T))")
    H = frequency_response(avc_transfer_matrix(p, "newton"), ratio * p.operating_frequency,
                           "z2", "F2")
    return p.k3 * H



@checked(case=OPERATING_CASE_RULE, ratio_min=POSITIVE, ratio_max=POSITIVE)
def resolved_cycle_rate_response(case: str | AVCParameters, ratio_min: float,
                                 ratio_max: float) -> ResolvedResponse:
    """:func:`cycle_rate_response` on a resolving grid, with its exact peaks and dips.

    The frequency of the result is the ratio ``omega / (2 pi / T)`` (unit "1")
    and its response ``k3 z22``.
    """
    if not ratio_max > ratio_min:
        reject("resolved_cycle_rate_response", "ratio_max", f"a finite real number > ratio_min = "
               f"{ratio_min:g}", ratio_max)
    p = case
    w_op = p.operating_frequency
    r = resolved_response(avc_transfer_matrix(p, "newton"), ratio_min * w_op, ratio_max * w_op,
                          "z2", "F2")
    return r.scaled(1.0 / w_op, p.k3, "1")
