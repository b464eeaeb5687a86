"""The comparative claims of Chapter V (sign, stability and ordering statements),
each with the computed quantity that tests it and a computed verdict.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from lg_avc.audit.symbolic.quarter_car import printed_state_space
from lg_avc.core.frequency import magnitude_db
from lg_avc.core.precision import chop
from lg_avc.studies.quarter_car.claim_quantities import CLAIM_T
from lg_avc.studies.quarter_car.model_44 import (
    SUSPENSIONS_44,
    passive_44,
    suspension_44,
)
from lg_avc.studies.quarter_car.model_45 import closed_loop_45, passive_45, plant_45
from lg_avc.studies.quarter_car.model_46 import closed_loop_46, h2_design_46, passive_46
from lg_avc.studies.quarter_car.parameters import (
    DEFAULT_H2_WEIGHTS,
    LQR_WEIGHTS,
    TABLE_5_3,
)
from lg_avc.studies.quarter_car.responses import (
    CLAIM_GRID,
    ROADS,
    channel_response,
    highest_peak,
    road_frequency_response,
    road_step_response,
    settling_time,
    steady_state,
)

__all__ = ["ClaimCheck", "claim_checks"]

#: A computed displacement this small (m) is zero up to rounding: the criteria below treat it
#: as zero, and it is reported as 0 (its digits would move with the CPU's numeric kernels).
_ZERO = 1e-12


@dataclasses.dataclass(frozen=True)
class ClaimCheck:
    """One comparative claim of Chapter V with the quantity that tests it.

    Attributes
    ----------
    location : str
    claim : str
        The thesis's words, shortened.
    quantity : str
        What is computed, with the input and output it refers to.
    value : float
        The computed quantity, in ``unit``.
    unit : str
    criterion : str
        The condition under which the claim holds.
    holds : bool
        The criterion evaluated on ``value`` (computed, not typed).
    """

    location: str
    claim: str
    quantity: str
    value: float
    unit: str
    criterion: str
    holds: bool


def _peak_abs(sys, output, road, omega=None) -> float:
    omega = CLAIM_GRID if omega is None else omega
    return float(np.max(np.abs(road_frequency_response(sys, omega, output, road))))


def claim_checks() -> tuple[ClaimCheck, ...]:
    """Every comparative claim of Chapter V that is not a ledger number, tested.

    The numeric claims (bands, settling-time ratio, resonance, range) are the
    ledger rows :data:`REPRODUCERS`; the claims here are sign, stability and
    ordering statements. Inputs: unit road steps, Table 5.1-5.3 as printed,
    :data:`REPRESENTATIVE_ELEMENTS`, LQR C, :data:`DEFAULT_H2_WEIGHTS`.
    """
    t = CLAIM_T
    checks = []
    add = lambda *a: checks.append(ClaimCheck(*a))  # noqa: E731

    # [44]
    for road in ROADS:
        y0 = chop(road_step_response(passive_44(), t, "travel", road).y[0], _ZERO)
        add("Section 5.1.5", "the state-space approach always has a non-zero initial condition",
            f"suspension deflection x1 at t = 0, unit road-{road} step, passive", y0, "m",
            "|x1(0)| > 0", bool(abs(y0) > _ZERO))
    x1_final = chop(steady_state(passive_44(), "zr_dot")["travel"], _ZERO)
    add("Section 5.1.5", "the suspension deflection stays at zero without road disturbance",
        "steady-state x1 under a constant road velocity, passive", x1_final, "m per m/s",
        "|x1(inf)| < 1e-12", bool(abs(x1_final) < _ZERO))
    tyre_printed = chop(steady_state(printed_state_space("[44] passive"), "zr_dot")["tyre_defl"], _ZERO)
    add("Eq. 5.7", "(printed L) the model is at rest relative to a road rising at constant rate",
        "steady-state tyre deflection x3 with the printed L", tyre_printed, "m per m/s",
        "|x3(inf)| < 1e-12", bool(abs(tyre_printed) < _ZERO))
    ts = {k: settling_time(road_step_response(suspension_44(k), t, "travel", "velocity"))
          for k in SUSPENSIONS_44}
    add("Section 5.1.5", "a control loop around the suspension delays the response "
        "(optimal control 'significantly delay[s] the response time')",
        "2 % settling time of x1 with the simplest loop, f = -v (x2 - x4) at constant v, "
        "over passive, road-velocity step",
        ts["semi-active"] / ts["passive"], "1", "ratio > 1", bool(ts["semi-active"] > ts["passive"]))

    # [45]
    loops = {name: closed_loop_45(name) for name in LQR_WEIGHTS}
    cl = loops["C"]
    pas = passive_45()
    travel0 = chop(road_step_response(pas, t[:11], "travel", "displacement").y[0], _ZERO)
    add("Section 5.2.1", "the time responses differ in the initial condition",
        "suspension travel at t = 0, unit road-displacement step, eq. 5.17 with Fu = 0",
        travel0, "m", "|travel(0)| > 0", bool(abs(travel0) > _ZERO))
    r = road_step_response(cl, t, "travel", "displacement")
    lo, hi = float(np.min(r.y)), float(np.max(r.y))
    add("Section 5.2.2", "the displacement range is the same for both approaches, -1 to 0.5",
        "largest distance of the LQR C travel range from (-1, 0.5), unit road step",
        max(abs(lo + 1.0), abs(hi - 0.5)), "m", "<= 0.25 (the ledger tolerance)",
        bool(max(abs(lo + 1.0), abs(hi - 0.5)) <= 0.25))
    peak_c = highest_peak(cl, "travel", "displacement")[1]
    add("Section 5.2.2", "the LQR frequency response has a positive gain",
        "highest peak of |travel / zt|, LQR C", peak_c, "dB re 1 m/m", "> 0 dB", bool(peak_c > 0))
    re_max = float(np.max(cl.poles().real))
    add("Section 5.2.2", "a positive gain means positive feedback, which destabilises",
        "largest real part of the LQR C closed-loop poles", re_max, "1/s", "> 0 (unstable)",
        bool(re_max > 0))
    for inp, unit in (("zt", "dB re 1 m/m"), ("Fu", "dB re 1 m/N")):
        road_sys = plant_45()[["travel"], [inp]]
        peak = magnitude_db(np.max(np.abs(channel_response(road_sys, CLAIM_GRID, "travel", inp))))
        add("Section 5.2.2", "the state-space approach obtains a negative gain",
            f"largest |travel / {inp}| of eq. 5.17 with no controller", float(peak), unit,
            "< 0 dB", bool(peak < 0))
    ts_pas = settling_time(road_step_response(pas, t, "travel", "displacement"))
    for name in LQR_WEIGHTS:
        ts_lqr = settling_time(road_step_response(loops[name], t, "travel", "displacement"))
        add("Section 5.2.2", "the additional feedback K delays the response",
            f"2 % settling time of travel, LQR {name} over Fu = 0, unit road step",
            ts_lqr / ts_pas, "1", "ratio > 1", bool(ts_lqr > ts_pas))
    fu = {n: _peak_abs(loops[n], "Fu", "displacement") for n in LQR_WEIGHTS}
    zu = {n: _peak_abs(loops[n], "zu", "displacement") for n in LQR_WEIGHTS}
    add("Section 5.2.2", "LQR B decreases the actuator force (against A)",
        "peak |Fu / zt|, LQR B over LQR A", fu["B"] / fu["A"], "1", "< 1", bool(fu["B"] < fu["A"]))
    for n in ("D", "E"):
        add("Section 5.2.2", f"LQR {n} decreases the unsprung mass motion (against A)",
            f"peak |zu / zt|, LQR {n} over LQR A", zu[n] / zu["A"], "1", "< 1", bool(zu[n] < zu["A"]))
        add("Section 5.2.2", f"... with more actuator force (LQR {n} against A)",
            f"peak |Fu / zt|, LQR {n} over LQR A", fu[n] / fu["A"], "1", "> 1", bool(fu[n] > fu["A"]))

    # [46]
    plant = passive_46()
    for out, unit in (("zs_ddot", "dB re 1 (m/s^2)/(m/s)"), ("travel", "dB re 1 m/(m/s)")):
        peak = highest_peak(plant, out)[1]
        add("Section 5.3.1", "the state-space approach has a positive gain",
            f"highest peak of |{out} / w'|, eq. 5.20-5.23 with u = 0", peak, unit, "> 0 dB",
            bool(peak > 0))
    active = closed_loop_46(h2_design_46(DEFAULT_H2_WEIGHTS, TABLE_5_3.replace(ct=0.0)),
                            TABLE_5_3.replace(ct=0.0))
    peak = highest_peak(active, "travel")[1]
    add("Section 5.3.1", "the paper's (Youla) design obtains a negative gain",
        "highest peak of |travel / w'|, H2 stand-in, ct = 0", peak, "dB re 1 m/(m/s)", "< 0 dB",
        bool(peak < 0))
    re_plant = float(np.max(plant.poles().real))
    add("Section 5.3.1", "the state-space approach does not address internal stability",
        "largest real part of the poles of eq. 5.20 (u = 0)", re_plant, "1/s",
        "> 0 (an unstable plant would need it)", bool(re_plant > 0))
    return tuple(checks)

