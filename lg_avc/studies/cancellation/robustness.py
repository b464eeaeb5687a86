"""Margins of a loop and robustness of a closed loop under one-at-a-time errors
in ``k1``, ``k2``, ``k3``, ``c``.
"""

from __future__ import annotations

import dataclasses
import math

import control as ct
import numpy as np

from lg_avc.assumptions import MODEL_ERROR
from lg_avc.core.arguments import GRID_RULE, SYSTEM_RULE
from lg_avc.core.frequency import db_ratio, frequency_response, log_grid
from lg_avc.core.validation import (
    POSITIVE,
    array,
    checked,
    choice,
    instance,
    integer,
    optional,
    real,
)
from lg_avc.studies.cancellation.hinf import HinfDesign
from lg_avc.studies.cancellation.lqr import CancellationLQRDesign
from lg_avc.studies.cancellation.plants import avc_plant
from lg_avc.studies.cancellation.sensitivity import (
    PERTURBED_FIELDS,
    affine_family,
    affine_response,
    check_factors,
)

__all__ = ["LoopMargins", "loop_margins", "frequency_log_grid", "RobustnessRow",
    "closed_loop_sensitivity", "closed_loop_robustness"]



#: A feedback design whose nominal controller is put on the perturbed plants.
_DESIGN = instance((CancellationLQRDesign, HinfDesign), "a CancellationLQRDesign or a HinfDesign")

@dataclasses.dataclass(frozen=True)
class LoopMargins:
    """Margins of a loop transfer ``L`` (negative-feedback form, return difference ``1 + L``).

    Attributes
    ----------
    gain_margin_up_db : float
        Smallest gain increase that destabilises, dB (``inf`` if none).
    gain_margin_down_db : float
        Smallest gain decrease that destabilises, dB (negative; ``-inf`` if none).
    phase_margin_deg : float
        Smallest phase margin over all gain crossovers, degrees (``inf`` if none).
    modulus_margin : float
        ``min |1 + L(j w)|`` on the frequency grid (distance to the critical point).
    modulus_frequency : float
        Where that minimum occurs, rad/s.
    """

    gain_margin_up_db: float
    gain_margin_down_db: float
    phase_margin_deg: float
    modulus_margin: float
    modulus_frequency: float


@checked(loop=SYSTEM_RULE, omega=optional(GRID_RULE))
def loop_margins(loop: ct.StateSpace, omega=None) -> LoopMargins:
    """Classical and modulus margins of ``loop``.

    Gain and phase margins come from every crossover found by
    ``control.stability_margins(..., returnall=True)`` (a lightly damped plant
    has several); the modulus margin is evaluated on ``omega`` (default
    1e-2 to 1e4 rad/s, 400 points per decade).
    """
    gm, pm, _, _, _, _ = ct.stability_margins(loop, returnall=True)
    gm = np.atleast_1d(np.asarray(gm, dtype=float))
    pm = np.atleast_1d(np.asarray(pm, dtype=float))
    gm = gm[np.isfinite(gm) & (gm > 0)]
    up = gm[gm > 1.0]
    down = gm[gm < 1.0]
    pm = pm[np.isfinite(pm)]
    omega = frequency_log_grid() if omega is None else np.asarray(omega, dtype=float)
    L = frequency_response(loop, omega)[0, 0]
    i = int(np.argmin(np.abs(1.0 + L)))
    return LoopMargins(
        20.0 * math.log10(up.min()) if up.size else math.inf,
        20.0 * math.log10(down.max()) if down.size else -math.inf,
        float(np.min(np.abs(pm))) if pm.size else math.inf,
        float(np.abs(1.0 + L[i])), float(omega[i]))


@checked(w_min=POSITIVE, w_max=POSITIVE, points_per_decade=integer(ge=1))
def frequency_log_grid(w_min: float = 1e-2, w_max: float = 1e4, points_per_decade: int = 400):
    """The default grid of the margin and norm checks, rad/s."""
    return log_grid(w_min, w_max, points_per_decade)


@dataclasses.dataclass(frozen=True)
class RobustnessRow:
    """One perturbed plant under a fixed controller.

    Attributes
    ----------
    label : str
        For example ``"k2 +20%"``.
    max_real_pole : float
        Largest real part of the closed-loop poles, 1/s (< 0: stable).
    attenuation_db : float
        ``20 log10 |z2_open / z2_closed|`` at the cycle rate on the perturbed plant.
    """

    label: str
    max_real_pole: float
    attenuation_db: float

    @property
    def stable(self) -> bool:
        return self.max_real_pole < 0.0


@checked(design=_DESIGN, field=choice(PERTURBED_FIELDS), factors=array(gt=0))
def closed_loop_sensitivity(design, field: str, factors) -> tuple[np.ndarray, np.ndarray]:
    """The nominal controller of ``design`` on plants with ``field`` scaled by ``factors``.

    The closed loop (``design.closed_loop``, an interconnection of plant and
    controller) is affine in the field (:func:`affine_family`), so all factors
    are evaluated in one vectorised call.

    Returns
    -------
    attenuation_db : ndarray
        ``20 log10 |z2_open / z2_closed|`` at ``design.omega`` on each perturbed plant.
    max_real_pole : ndarray
        Largest real part of the closed-loop poles, 1/s (< 0: stable).
    """
    cl0, ol0 = design.closed_loop(), avc_plant(design.p)
    fam_cl = affine_family(design.closed_loop, design.p, field, cl0)
    fam_ol = affine_family(avc_plant, design.p, field, ol0)
    w = [design.omega]
    Hc = affine_response(fam_cl, factors, w)[:, cl0.output_index["z2"], cl0.input_index["F2"], 0]
    Ho = affine_response(fam_ol, factors, w)[:, ol0.output_index["z2"], ol0.input_index["F2"], 0]
    (A, dA) = fam_cl[0]
    f = check_factors(factors) - 1.0
    poles = np.linalg.eigvals(A[None] + f[:, None, None] * dA[None])
    return db_ratio(Ho, Hc), np.max(poles.real, axis=1)


@checked(design=_DESIGN, fraction=real(gt=0, lt=1))
def closed_loop_robustness(design, fraction: float = MODEL_ERROR.value) -> list[RobustnessRow]:
    """The nominal controller of ``design`` on the one-at-a-time perturbed plants.

    Parameters
    ----------
    design : CancellationLQRDesign or HinfDesign
    fraction : float
        Relative error of ``k1``, ``k2``, ``k3``, ``c`` (0.2 = +/-20 %).

    Returns
    -------
    list of RobustnessRow
        The nominal plant first, then ``field -/+ fraction`` for each field.
    """
    factors = np.array([1.0, 1.0 - fraction, 1.0 + fraction])
    rows = []
    for field in PERTURBED_FIELDS:
        att, pole = closed_loop_sensitivity(design, field, factors)
        if not rows:
            rows.append(RobustnessRow("nominal", float(pole[0]), float(att[0])))
        for i, sign in ((1, -1), (2, 1)):
            rows.append(RobustnessRow(f"{field} {sign * 100 * fraction:+.0f}%", float(pole[i]),
                                      float(att[i])))
    return rows

