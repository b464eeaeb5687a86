"""The quantities Chapter V's numeric claims are about: resonance bands, the
settling-time ratio of [44], the [45] displacement range and resonance, and
the [45] quantities in both of its formulations.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from lg_avc.core.validation import (
    FINITE,
    ParameterError,
    checked,
    choice,
    instance,
    mapping,
    optional,
    reject,
    sequence,
    text,
)
from lg_avc.studies.quarter_car.model_44 import passive_44
from lg_avc.studies.quarter_car.model_45 import (
    COORDINATES_45,
    closed_loop_45,
    lqr_design_45,
    passive_45,
)
from lg_avc.studies.quarter_car.model_46 import closed_loop_46, h2_design_46, passive_46
from lg_avc.studies.quarter_car.parameters import (
    DEFAULT_H2_WEIGHTS,
    LQR_WEIGHTS,
    TABLE_5_1,
    TABLE_5_2,
    TABLE_5_3,
    LQRSuspensionParameters,
)
from lg_avc.studies.quarter_car.responses import (
    CLAIM_GRID,
    ROADS,
    resolved_road_response,
    resonance_band,
    resonance_peaks,
    road_frequency_response,
    road_step_response,
    settling_time,
)

__all__ = ["claim_band", "settling_ratio_44", "step_range_45", "resonance_45", "CLAIM_T",
           "Formulation45", "formulations_45"]


#: Time grid for the settling and range computations, s.
CLAIM_T = np.linspace(0.0, 20.0, 10001)


@checked(
    model=choice(('[44] passive', '[46] passive', '[46] active')),
    unit=choice(('Hz', 'rad/s')),
    road=choice(ROADS),
)
def claim_band(model: str, unit: str = "Hz", road: str = "velocity", **changes) -> tuple[float, float]:
    """Resonance band of the suspension travel for a claim of section 5.1.5 / 5.3.1.

    Parameters
    ----------
    model : {"[44] passive", "[46] passive", "[46] active"}
        ``"[46] active"`` is the H2 stand-in (:func:`closed_loop_46`).
    unit : {"Hz", "rad/s"}
    road : {"velocity", "displacement"}
    **changes
        Parameter changes applied to the model's table (e.g. ``mu=36.0``).
    """
    if model == "[44] passive":
        sys = passive_44(TABLE_5_1.replace(**changes))
    elif model == "[46] passive":
        sys = passive_46(TABLE_5_3.replace(**changes))
    elif model == "[46] active":
        p = TABLE_5_3.replace(**changes)
        sys = closed_loop_46(h2_design_46(DEFAULT_H2_WEIGHTS, p), p)
    else:
        raise ParameterError(f"unknown model {model!r}")
    return resonance_band(sys, "travel", road, unit)


@checked(numerator=mapping(keys=text()), denominator=mapping(keys=text()))
def settling_ratio_44(numerator: dict, denominator: dict) -> float:
    """Ratio of 2 % settling times of the [44] passive suspension deflection.

    Each argument is ``{"road": "velocity"|"displacement", **parameter
    changes}``, a unit road step of that kind.
    """
    for name, spec in (("numerator", numerator), ("denominator", denominator)):
        if spec.get("road") not in ROADS:
            reject("settling_ratio_44", name, f"a mapping with a 'road' entry in {ROADS} and "
                   "Table 5.1 field changes", spec)

    def t_s(spec):
        spec = dict(spec)
        road = spec.pop("road")
        sys = passive_44(TABLE_5_1.replace(**spec))
        return settling_time(road_step_response(sys, CLAIM_T, "travel", road))
    return t_s(numerator) / t_s(denominator)


@checked(design=optional(choice(tuple(LQR_WEIGHTS))), output=text(), amplitude=FINITE)
def step_range_45(design: str | None = None, output: str = "travel",
                  amplitude: float = 1.0) -> tuple[float, float]:
    """Minimum and maximum of an output of [45] under a road-displacement step.

    ``design=None`` is the plant alone (``Fu = 0``); otherwise an LQR name.
    """
    sys = passive_45() if design is None else closed_loop_45(design)
    r = road_step_response(sys, CLAIM_T[:2501], output, "displacement", amplitude)
    return float(np.min(r.y)), float(np.max(r.y))


@checked(design=optional(choice(tuple(LQR_WEIGHTS))), output=text())
def resonance_45(design: str | None = "C", output: str = "travel") -> float:
    """Frequency (rad/s) of the highest resonance peak of ``output / zt`` of [45]."""
    sys = passive_45() if design is None else closed_loop_45(design)
    H = road_frequency_response(sys, CLAIM_GRID, output, "displacement")
    w, mag = resonance_peaks(CLAIM_GRID, H)
    return float(w[np.argmax(mag)])



@dataclasses.dataclass(frozen=True)
class Formulation45:
    """The [45] quantities of Chapter V's verdicts for one model in one formulation.

    Attributes
    ----------
    model : str
        ``"Fu = 0"`` (the plant alone) or ``"LQR A"`` ... ``"LQR E"``.
    coordinates : str
        ``"absolute"`` (eq. 5.17) or ``"physical"`` (states relative to the road).
    travel_min, travel_max, travel_final : float
        Suspension travel for a 1 m road-displacement step: range over
        :data:`CLAIM_T` and the exact final value, m.
    settling_s : float
        2 % settling time of that travel, s.
    peak_frequency, peak_db : float
        Highest exact peak of ``|travel / zt|``, rad/s and dB re 1 m/m.
    max_real_pole : float
        Largest real part of the closed-loop poles, 1/s.
    force_peak : float
        Largest ``|Fu / zt|`` on the resolving grid, N/m (``nan`` for ``Fu = 0``).
    """

    model: str
    coordinates: str
    travel_min: float
    travel_max: float
    travel_final: float
    settling_s: float
    peak_frequency: float
    peak_db: float
    max_real_pole: float
    force_peak: float


@checked(p=instance(LQRSuspensionParameters),
         coordinates=sequence(choice(COORDINATES_45), unique=True))
def formulations_45(p: LQRSuspensionParameters = TABLE_5_2,
                    coordinates=COORDINATES_45) -> tuple[Formulation45, ...]:
    """The plant alone and LQR A-E of [45] in each formulation (absolute, physical).

    The weights of section 5.2.2 are applied to the states of each formulation
    in order (:func:`lg_avc.studies.quarter_car.lqr_design_45`); the plant
    alone is the same car in both.
    """
    band = (float(CLAIM_GRID[0]), float(CLAIM_GRID[-1]))
    rows = []
    for coords in coordinates:
        models = [("Fu = 0", passive_45(p, coords))]
        models += [(f"LQR {n}", closed_loop_45(lqr_design_45(n, p, coords), p)) for n in LQR_WEIGHTS]
        for name, sys in models:
            step = road_step_response(sys, CLAIM_T, "travel", "displacement")
            peak = resolved_road_response(sys, *band, "travel", "displacement").highest_peak()
            force = (math.nan if "Fu" not in sys.output_labels else float(np.max(np.abs(
                resolved_road_response(sys, *band, "Fu", "displacement").response))))
            rows.append(Formulation45(name, coords, float(step.y.min()), float(step.y.max()),
                                      step.final, settling_time(step), peak.frequency,
                                      peak.magnitude_db, float(np.max(sys.poles().real)), force))
    return tuple(rows)
