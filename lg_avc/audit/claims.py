"""The claims of the thesis, the evidence the model gives on each, and their verdicts.

:data:`CLAIMS` quotes every claim sentence of the abstract, of sections 7.3 to 7.6 and of the
summaries they rest on (sections 4.5, 6.2), each with the function computing its
evidence; :func:`verdict` is the rule from evidence to verdict, never typed.
:func:`claim_checks` tests the comparative claims of Chapter V that are not ledger numbers.
"""

from __future__ import annotations

import csv
import dataclasses
import functools
import io
import math
from collections.abc import Callable

import numpy as np

from lg_avc.assumptions import LQR_WEIGHTS_AVC, PRA_TRAVEL
from lg_avc.audit.consequences import eq_4_40_state_eigenvalues, rhp_verdict
from lg_avc.audit.printed import printed_values
from lg_avc.audit.symbolic import printed_state_space
from lg_avc.core.avc import avc_state_space, avc_transfer_matrix, before_avc_state_space
from lg_avc.core.frequency import chop, db_ratio, frequency_response, log_grid, magnitude_db
from lg_avc.core.modal import complex_modes, modal_damping_ratios
from lg_avc.core.parameters import CASES, TABLE_4_1, get_case
from lg_avc.core.resolved import oscillatory_roots, peak_search, resonance_frequencies
from lg_avc.studies.absorber import fair_case, tuned_absorber
from lg_avc.studies.actuator import InertialActuator
from lg_avc.studies.cancellation import operating_point
from lg_avc.studies.case_study import RANKING_METRICS, case_response, rank_driven_forces, time_scaled_response
from lg_avc.studies.design import DesignTarget, strategy_summary
from lg_avc.studies.feedback import CancellationLQRWeights, hinf_design, lqr_design
from lg_avc.studies.impact import impact_profile
from lg_avc.studies.methodology import pra_mass
from lg_avc.studies.quarter_car import DEFAULT_H2_WEIGHTS, LQR_WEIGHTS, SUSPENSIONS_44, TABLE_5_3, closed_loop_45, closed_loop_46, h2_design_46, passive_44, passive_45, passive_46, plant_45, suspension_44
from lg_avc.studies.road import CLAIM_GRID, CLAIM_T, ROADS, highest_peak, road_frequency_response, road_step_response, settling_time, steady_state
from lg_avc.studies.transients import consistent_profile

__all__ = ["VERDICTS", "verdict", "claim_checks", "mode_1_h2_share", "design_summary", "CLAIMS",
           "claim_verdicts", "claims_csv"]


#: The verdict vocabulary, strongest agreement first.
VERDICTS = ("holds", "holds with a caveat", "does not hold", "cannot be checked")


@dataclasses.dataclass(frozen=True)
class _Evidence:
    """What the model says about one claim: a quantity and its value (``None``: nothing to
    compute), the criterion and whether it ``holds`` (``None``: the model cannot decide), a
    ``caveat`` quoting a second computed fact, and ``where`` the notebooks show it."""

    quantity: str
    value: float | None
    unit: str
    criterion: str
    holds: bool | None
    caveat: str
    where: str


@dataclasses.dataclass(frozen=True)
class _Claim:
    """One claim sentence of the thesis, where it is, and the function computing its evidence."""

    key: str
    location: str
    text: str
    evidence: Callable[[], _Evidence]


def verdict(evidence: _Evidence) -> str:
    """``cannot be checked``, ``does not hold``, ``holds with a caveat`` or ``holds``."""
    if evidence.holds is None:
        return "cannot be checked"
    if not evidence.holds:
        return "does not hold"
    return "holds with a caveat" if evidence.caveat else "holds"


@dataclasses.dataclass(frozen=True)
class _ClaimVerdict:
    """A claim with its evidence and computed verdict."""

    claim: _Claim
    evidence: _Evidence
    verdict: str


#: A computed displacement this small (m) is zero up to rounding: the criteria below treat it
#: as zero, and it is reported as 0 (its digits would move with the CPU's numeric kernels).
_ZERO = 1e-12


@dataclasses.dataclass(frozen=True)
class _ClaimCheck:
    """One comparative claim of Chapter V (``claim``: the thesis's words, shortened), the
    quantity that tests it, the criterion, and the criterion evaluated (``holds``)."""

    location: str
    claim: str
    quantity: str
    value: float
    unit: str
    criterion: str
    holds: bool


def claim_checks() -> tuple[_ClaimCheck, ...]:
    """Every comparative claim of Chapter V that is not a ledger number, tested (unit road
    steps, Tables 5.1-5.3 as printed, REPRESENTATIVE_ELEMENTS, LQR C, DEFAULT_H2_WEIGHTS)."""
    t, checks = CLAIM_T, []
    add = lambda *a: checks.append(_ClaimCheck(*a))  # noqa: E731
    s515, s522, s531 = "Section 5.1.5", "Section 5.2.2", "Section 5.3.1"
    # [44]
    for road in ROADS:
        y0 = chop(road_step_response(passive_44(), t, "travel", road).y[0], _ZERO)
        add(s515, "the state-space approach always has a non-zero initial condition",
            f"suspension deflection x1 at t = 0, unit road-{road} step, passive", y0, "m",
            "|x1(0)| > 0", bool(abs(y0) > _ZERO))
    x1 = chop(steady_state(passive_44(), "zr_dot")["travel"], _ZERO)
    add(s515, "the suspension deflection stays at zero without road disturbance",
        "steady-state x1 under a constant road velocity, passive", x1, "m per m/s",
        "|x1(inf)| < 1e-12", bool(abs(x1) < _ZERO))
    x3 = chop(steady_state(printed_state_space("[44] passive"), "zr_dot")["tyre_defl"], _ZERO)
    add("Eq. 5.7", "(printed L) the model is at rest relative to a road rising at constant rate",
        "steady-state tyre deflection x3 with the printed L", x3, "m per m/s",
        "|x3(inf)| < 1e-12", bool(abs(x3) < _ZERO))
    ts = {k: settling_time(road_step_response(suspension_44(k), t, "travel", "velocity"))
          for k in SUSPENSIONS_44}
    add(s515, "a control loop around the suspension delays the response (optimal control "
        "'significantly delay[s] the response time')", "2 % settling time of x1 with the "
        "simplest loop, f = -v (x2 - x4) at constant v, over passive, road-velocity step",
        ts["semi-active"] / ts["passive"], "1", "ratio > 1", bool(ts["semi-active"] > ts["passive"]))
    # [45]
    loops = {name: closed_loop_45(name) for name in LQR_WEIGHTS}
    cl, pas = loops["C"], passive_45()
    travel0 = chop(road_step_response(pas, t[:11], "travel", "displacement").y[0], _ZERO)
    add("Section 5.2.1", "the time responses differ in the initial condition",
        "suspension travel at t = 0, unit road-displacement step, eq. 5.17 with Fu = 0",
        travel0, "m", "|travel(0)| > 0", bool(abs(travel0) > _ZERO))
    y = road_step_response(cl, t, "travel", "displacement").y
    gap = max(abs(float(np.min(y)) + 1.0), abs(float(np.max(y)) - 0.5))
    add(s522, "the displacement range is the same for both approaches, -1 to 0.5",
        "largest distance of the LQR C travel range from (-1, 0.5), unit road step", gap, "m",
        "<= 0.25 (the ledger tolerance)", bool(gap <= 0.25))
    peak_c = highest_peak(cl, "travel", "displacement")[1]
    add(s522, "the LQR frequency response has a positive gain",
        "highest peak of |travel / zt|, LQR C", peak_c, "dB re 1 m/m", "> 0 dB", bool(peak_c > 0))
    re_max = float(np.max(cl.poles().real))
    add(s522, "a positive gain means positive feedback, which destabilises",
        "largest real part of the LQR C closed-loop poles", re_max, "1/s", "> 0 (unstable)",
        bool(re_max > 0))
    for inp, unit in (("zt", "dB re 1 m/m"), ("Fu", "dB re 1 m/N")):
        H = frequency_response(plant_45()[["travel"], [inp]], CLAIM_GRID, "travel", inp)
        peak = magnitude_db(np.max(np.abs(H)))
        add(s522, "the state-space approach obtains a negative gain",
            f"largest |travel / {inp}| of eq. 5.17 with no controller", float(peak), unit,
            "< 0 dB", bool(peak < 0))
    ts_pas = settling_time(road_step_response(pas, t, "travel", "displacement"))
    for name in LQR_WEIGHTS:
        ts_lqr = settling_time(road_step_response(loops[name], t, "travel", "displacement"))
        add(s522, "the additional feedback K delays the response",
            f"2 % settling time of travel, LQR {name} over Fu = 0, unit road step",
            ts_lqr / ts_pas, "1", "ratio > 1", bool(ts_lqr > ts_pas))
    fu, zu = ({n: float(np.max(np.abs(road_frequency_response(loops[n], CLAIM_GRID, out,
                                                              "displacement"))))
               for n in LQR_WEIGHTS} for out in ("Fu", "zu"))
    add(s522, "LQR B decreases the actuator force (against A)",
        "peak |Fu / zt|, LQR B over LQR A", fu["B"] / fu["A"], "1", "< 1", bool(fu["B"] < fu["A"]))
    for n in ("D", "E"):
        add(s522, f"LQR {n} decreases the unsprung mass motion (against A)",
            f"peak |zu / zt|, LQR {n} over LQR A", zu[n] / zu["A"], "1", "< 1", bool(zu[n] < zu["A"]))
        add(s522, f"... with more actuator force (LQR {n} against A)",
            f"peak |Fu / zt|, LQR {n} over LQR A", fu[n] / fu["A"], "1", "> 1", bool(fu[n] > fu["A"]))
    # [46]
    plant = passive_46()
    for out, unit in (("zs_ddot", "dB re 1 (m/s^2)/(m/s)"), ("travel", "dB re 1 m/(m/s)")):
        peak = highest_peak(plant, out)[1]
        add(s531, "the state-space approach has a positive gain",
            f"highest peak of |{out} / w'|, eq. 5.20-5.23 with u = 0", peak, unit, "> 0 dB",
            bool(peak > 0))
    table = TABLE_5_3.replace(ct=0.0)
    peak = highest_peak(closed_loop_46(h2_design_46(DEFAULT_H2_WEIGHTS, table), table), "travel")[1]
    add(s531, "the paper's (Youla) design obtains a negative gain",
        "highest peak of |travel / w'|, H2 stand-in, ct = 0", peak, "dB re 1 m/(m/s)", "< 0 dB",
        bool(peak < 0))
    re_plant = float(np.max(plant.poles().real))
    add(s531, "the state-space approach does not address internal stability",
        "largest real part of the poles of eq. 5.20 (u = 0)", re_plant, "1/s",
        "> 0 (an unstable plant would need it)", bool(re_plant > 0))
    return tuple(checks)


_NB04, _NB05, _NB06, _NB07, _NB08, _NB10 = (
    "04_modeling_and_simulation", "05_quarter_car_validation", "06_case_study",
    "07_conclusion_and_future_work", "08_reproduction_audit", "10_design_study")


def _max_real_part() -> float:
    """Largest real part over the poles and the zeros of z22, every case (1/s)."""
    G = [avc_transfer_matrix(case)[1, 1] for case in CASES]
    return float(max(max(np.real(g.poles()).max(), np.real(g.zeros()).max()) for g in G))


def _slowest_decay(case: str = "3BM") -> tuple[float, float]:
    """Time constant of the slowest mode (s) and its damping ratio."""
    eigenvalues = complex_modes(avc_state_space(case)).eigenvalues
    lam = eigenvalues[int(np.argmax(eigenvalues.real))]
    return float(-1.0 / lam.real), float(-lam.real / abs(lam))


def _phase_swings(sys) -> int:
    """180-degree phase swings of a lightly damped SISO response (oscillatory poles, zeros)."""
    return int(oscillatory_roots(sys.poles()).size + oscillatory_roots(sys.zeros()).size)


def _tf_against_ss() -> float:
    """Largest relative difference between the transfer matrix and the state space (same
    scaling); 0 where it is rounding (below 1e-10: its digits move with the CPU)."""
    w = log_grid(0.1, 100.0, 200)
    H = [(frequency_response(avc_transfer_matrix(c), w), frequency_response(avc_state_space(c), w))
         for c in CASES]
    return chop(max(float(np.max(np.abs(tf - ss) / np.abs(ss))) for tf, ss in H))


@functools.lru_cache(maxsize=None)
def _chapter_5() -> tuple[int, int]:
    checks = claim_checks()
    return sum(c.holds for c in checks), len(checks)


def mode_1_h2_share(case: str = "3BM") -> float:
    """Share of the squared H2 norm of ``z22`` that the in-phase mode carries.

    For lightly damped, well separated modes ``z22(s) = sum_k r_k/(s - p_k)`` and
    ``||z22||^2 ~ sum_k |r_k|^2 / |Re p_k|`` over the upper poles; the share of mode 1 is its
    term over the sum.
    """
    sys = avc_state_space(case)[1, 1]
    values, vectors = np.linalg.eig(sys.A)
    residues = (sys.C @ vectors)[0] * (np.linalg.inv(vectors) @ sys.B)[:, 0]
    upper = values.imag > 0
    terms = np.abs(residues[upper]) ** 2 / (-values[upper].real)
    return float(terms[np.argsort(values[upper].imag)][0] / terms.sum())


@functools.lru_cache(maxsize=None)
def _counter_force_db(case: str = "3BM") -> float:
    """Reduction of z2 at the cycle rate by the thesis's F1 = F2, sinusoidal impact force (dB)."""
    p = TABLE_4_1[case]
    op = operating_point(p, impact_profile(p, impact_width=0.5, max_order=1))
    return float(db_ratio(op["none"].amplitude("z2"), op["thesis"].amplitude("z2")))


@functools.lru_cache(maxsize=None)
def _ranking() -> dict:
    ranking = rank_driven_forces(input_scaling="thesis")
    firsts = [m for m in RANKING_METRICS if m != "avc_change_db" and ranking.best(m) == ("5BM",)]
    nu = np.geomspace(0.3, 15.0, 400)
    spread = max(float(np.max(np.abs(20 * np.log10(time_scaled_response(c, nu)
                                                   / time_scaled_response("3BM", nu)))))
                 for c in CASES)
    m = pra_mass(TABLE_4_1["3BM"].M2)
    base = {c: fair_case(c, m, PRA_TRAVEL.value).ft_none for c in CASES}   # N, one PRA travel
    return {"firsts": len(firsts), "criteria": len(RANKING_METRICS) - 1, "spread_db": spread,
            "h2_share": mode_1_h2_share("3BM"), "zeta_1": float(modal_damping_ratios("3BM")[0][0]),
            "base_ratio": base["5BM"] / base["3BM"]}


@functools.lru_cache(maxsize=None)
def design_summary(case: str = "3BM") -> dict:
    """Notebook 10's strategies on the thesis's mount at ``PRA_TRAVEL``, over the drift band
    of ``DesignTarget()``: strategy key -> :class:`lg_avc.studies.design.SummaryRow`."""
    p = get_case(case)
    profile = consistent_profile(impact_profile(p), pra_mass(p.M2), PRA_TRAVEL.value)
    a1 = abs(profile.phasors()[0]) / p.operating_frequency ** 2
    weights = CancellationLQRWeights(internal_model_scale=LQR_WEIGHTS_AVC["internal_model_scale"])
    rows = strategy_summary(
        p, a1, designs={"lqr_im": ("LQR with an internal model", lqr_design(p, weights))},
        absorbers={"tva": ("absorber tuned to the cycle rate", tuned_absorber(p))},
        adaptive=tuned_absorber(p))
    return {r.key: r for r in rows}


def _stable_evidence() -> _Evidence:
    worst = _max_real_part()
    return _Evidence("largest real part of the poles and z22 zeros, every case (the forces enter no "
                     "pole: the model is linear)", worst, "1/s", "every pole has Re < 0", worst < 0.0,
                     "", f"{_NB04}, section 4.2.3")


def _no_rhp_evidence() -> _Evidence:
    worst = _max_real_part()
    tau, zeta = _slowest_decay("3BM")
    return _Evidence("largest real part of the poles and z22 zeros, every case", worst, "1/s",
                     "every pole and zero has Re < 0", worst < 0.0,
                     f"the in-phase pair lies only {abs(worst):.1e} 1/s left of the imaginary axis "
                     f"(damping ratio {zeta:.1e})" if zeta < 1e-3 else "", f"{_NB04}, section 4.2.3")


def _rhp_evidence() -> _Evidence:
    rows = rhp_verdict()
    derived = sum(r["derived_real_rhp"] + r["derived_rhp"] for r in rows)
    printed = sum(r["printed_real_rhp"] for r in rows)
    eig = eq_4_40_state_eigenvalues()
    return _Evidence(
        "poles with Re > 0 of det(M s^2 + C s + K) derived from eq. 4.5, summed over 3BM, 5BM, 3BC",
        float(derived), "", "at least one real pole in the right half plane", derived > 0, "",
        f"{_NB08}, stability claims: the abstract's pole comes from a misprint, the printed eq. 4.8 "
        f"constant ({printed} real RHP roots over the three cases, one each) or the textbook "
        f"stiffness of eq. 4.40 (det K = -5k^2, a real pole at +{float(np.max(eig.real)):.3f} for "
        f"m = k = 1)")


def _instability_evidence() -> _Evidence:
    worst = _max_real_part()
    return _Evidence("largest real part of the poles and z22 zeros, every case", worst, "1/s",
                     "some pole has Re >= 0 (instability)", worst >= 0.0, "",
                     f"{_NB04}, section 4.2.3")


def _decay_evidence() -> _Evidence:
    tau, zeta = _slowest_decay("3BM")
    cycles = tau / TABLE_4_1["3BM"].cycle_time
    caveat = (f"the in-phase mode (damping ratio {zeta:.2e}) decays with a time constant of "
              f"{tau:.0f} s, {cycles:.0f} engine cycles" if cycles > 100 else "")
    return _Evidence("time constant of the slowest mode of the AVC model, 3BM", tau, "s",
                     "every mode decays (finite time constant)", math.isfinite(tau) and tau > 0,
                     caveat, f"{_NB04}, section 4.3.4 (Figures 4.9, 4.10)")


def _resonance_evidence() -> _Evidence:
    before = before_avc_state_space("3BM")
    w_before = float(resonance_frequencies(before)[0])
    peak_before = peak_search(before, (w_before / 2, 2 * w_before)).magnitude_db
    r = case_response("3BM")
    amplitude = 10 ** (r.lm_peak_db / 20.0)            # m, for the Table 4.1 force
    reduced = math.isinf(peak_before) and math.isfinite(r.lm_peak_db)
    caveat = (f"the LG alone is undamped, so any damping bounds its peak; the first peak after AVC "
              f"is still {r.lm_peak_db:.1f} dB re 1 m per unit input at {r.lm_resonance:.3f} "
              f"rad/s, a linear-model amplitude of {amplitude:.0f} m for {TABLE_4_1['3BM'].F2:g} N"
              if amplitude > 1.0 else "")
    return _Evidence("highest LG peak before AVC (undamped) and after AVC, 3BM, unit input = Table 4.1 "
                     "force; first resonance before and after", r.lm_peak_db, "dB",
                     f"the peak falls from unbounded and the first resonance moves up "
                     f"({w_before:.3f} -> {r.lm_resonance:.3f} rad/s)",
                     reduced and r.lm_resonance > w_before, caveat,
                     f"{_NB06}, section 6.6; {_NB04}, section 4.2.5")


def _phase_evidence() -> _Evidence:
    before = _phase_swings(before_avc_state_space("3BM"))
    after = _phase_swings(avc_state_space("3BM")[1, 1])
    return _Evidence("180-degree phase swings of the LG response z22 after AVC (one per lightly damped "
                     f"pole or zero pair); before AVC: {before}", float(after), "",
                     "fewer phase swings after AVC than before", after < before, "",
                     f"{_NB04}, section 4.2.5 (Figures 4.6, 4.8, 4.12)")


def _same_model_evidence() -> _Evidence:
    diff = _tf_against_ss()
    return _Evidence("largest relative difference between the transfer-function and the state-space "
                     "responses at the same input scaling, every case, 0.1-100 rad/s (0: below "
                     "1e-10, rounding)", diff, "",
                     "the two approaches give different responses (> 1e-6)", diff > 1e-6, "",
                     f"{_NB04}, section 4.3.5")


def _tf_forces_evidence() -> _Evidence:
    diff = _tf_against_ss()
    return _Evidence("largest relative difference between the force-scaled transfer matrix and the "
                     "state space, every case (0: below 1e-10, rounding)", diff, "",
                     "the transfer-function approach cannot carry the force amplitudes "
                     "(differs from the state space once they are included)", diff > 1e-6, "",
                     f"{_NB04}, section 4.3.5")


def _proportional_evidence() -> _Evidence:
    ratio = 0.02 / float(modal_damping_ratios("3BM")[0][0])
    eig = eq_4_40_state_eigenvalues()
    rigid = float(np.max(eig.real))
    caveat = ("the \"contradictions\" of the printed Figures 4.13, 4.14 come from the textbook "
              f"template of eq. 4.40-4.44 (indefinite stiffness, a real pole at +{rigid:.3f}); built "
              "for this model, the proportional response differs from the exact one by the damping "
              "of the in-phase mode") if rigid > 0 or np.any(np.abs(eig) < 1e-9) else ""
    return _Evidence("assumed 2 % over the damping ratio the damper gives the in-phase mode, 3BM",
                     ratio, "", "the proportional model misrepresents the damping (ratio > 2)",
                     ratio > 2.0, caveat, f"{_NB04}, section 4.4.7; {_NB08}")


def _chapter_5_evidence() -> _Evidence:
    held, total = _chapter_5()
    return _Evidence("comparative claims of Chapter V that the rebuilt models confirm "
                     f"({held} of {total})", held / total, "",
                     "most comparisons with the papers agree (share >= 0.5)", held / total >= 0.5, "",
                     f"{_NB05}, the claim table")


def _validation_evidence() -> _Evidence:
    held, total = _chapter_5()
    return _Evidence("parameters or equations the quarter-car models share with the LG model", 0.0, "",
                     "the validation model is the LG model or shares its parameters", False, "",
                     f"{_NB05} ({held} of {total} comparative claims hold; a quarter car checks the "
                     "simulation method on another system, not the LG model)")


def _five_bm_evidence() -> _Evidence:
    r = _ranking()
    caveat = (f"the three cases are one system on three time scales (normalised responses within "
              f"{r['spread_db']:.2f} dB), so the ranking measures F T^2; the RMS criterion is the "
              f"H2 norm, {100 * r['h2_share']:.0f} % of which comes from the in-phase mode (damping "
              f"ratio {r['zeta_1']:.1e}, H2 ~ zeta^-1/2); at one PRA travel "
              f"({1e3 * PRA_TRAVEL.value:.0f} mm) 5BM puts {r['base_ratio']:.2f} times 3BM's "
              f"force on the base ({_NB10})") if r["spread_db"] < 1.0 else ""
    return _Evidence("criteria (of the ranking, force-scaled) that put 5BM first", float(r["firsts"]),
                     f"of {r['criteria']}", "5BM first by every criterion", r["firsts"] == r["criteria"],
                     caveat, f"{_NB06}, section 6.6")


def _three_bm_evidence() -> _Evidence:
    shift = case_response("3BC").lm_peak_db - case_response("3BM").lm_peak_db
    ratio = 20 * math.log10(TABLE_4_1["3BC"].F2 / TABLE_4_1["3BM"].F2)
    return _Evidence("3BC minus 3BM at the first peak of z22 (force-scaled)", shift, "dB",
                     "the LG responds less under 3BM", shift > 0,
                     f"the difference is the force ratio 20 log10(212.5/75) = {ratio:.2f} dB at every "
                     "frequency; combustion is not in the model" if abs(shift - ratio) < 0.01 else "",
                     f"{_NB06}, section 6.2")


def _desirable_level_evidence() -> _Evidence:
    rows = design_summary("3BM")
    target = DesignTarget()
    ok = [r for key, r in rows.items()
          if key != "mount" and r.feasible and r.worst_z2_reduction_db >= target.reduction_db]
    best = max((r for r in rows.values() if r.feasible), key=lambda r: r.worst_z2_reduction_db)
    lqr = rows["lqr_im"]
    caveat = (f"not with the thesis's counter-force F1 = F2 ({_counter_force_db():+.2f} dB on z2 at "
              f"the cycle rate); the internal-model LQR cancels z2 at the cycle rate but keeps "
              f"{lqr.worst_z2_reduction_db:+.1f} dB under ±{100 * target.drift:g} % drift and needs "
              f"{lqr.stroke:.1f} m of LM stroke; only the {', '.join(r.label for r in ok)} "
              f"meets the level within a {InertialActuator().forcer_mass:g} kg actuator's limits "
              f"({1e3 * best.stroke:.1f} mm, {best.peak_power:.1f} W)") if ok else ""
    return _Evidence(f"reduction of z2 over ±{100 * target.drift:g} % of the cycle rate by the best "
                     "strategy within the actuator's stroke and power, against the mount alone "
                     f"(3BM, {1e3 * PRA_TRAVEL.value:.0f} mm of PRA travel)", best.worst_z2_reduction_db,
                     "dB", f"some control keeps the LG vibration {target.reduction_db:g} dB below the "
                     "mount alone's over the drift band", bool(ok), caveat,
                     f"{_NB10}, the summary table; {_NB07}, section 7.3")


def _detailed_model_evidence() -> _Evidence:
    r = _ranking()
    return _Evidence("largest difference between the three cases' responses on the time scale of "
                     "their cycle (normalised by F T^2)", r["spread_db"], "dB",
                     "the model tells the driven forces apart only by time scale and force "
                     "(difference < 1 dB)", r["spread_db"] < 1.0, "",
                     f"{_NB06}, section 6.6; {_NB10}, the fair comparison")


def _optimal_control_evidence() -> _Evidence:
    p = TABLE_4_1["3BM"]
    w0 = p.operating_frequency
    open_loop = frequency_response(avc_state_space(p, "newton"), [w0], "z2", "F2")[0]
    hinf_db = float(db_ratio(open_loop, frequency_response(hinf_design(p).closed_loop(), [w0],
                                                           "z2", "F2")[0]))
    lqr = design_summary("3BM")["lqr_im"]
    caveat = (f"an LQR with an internal model cancels z2 at the cycle rate, but both are fixed at one "
              f"rate: under ±{100 * DesignTarget().drift:g} % drift the LQR keeps "
              f"{lqr.worst_z2_reduction_db:+.1f} dB and needs {lqr.stroke:.1f} m of LM stroke; an "
              "adaptive absorber or the FXLMS canceller tracks the rate")
    return _Evidence("reduction of z2 at the cycle rate by the H-infinity controller, 3BM", hinf_db,
                     "dB", "an optimal or robust controller reduces z2 at the cycle rate by more "
                     "than 20 dB", hinf_db > 20.0, caveat if lqr.worst_z2_reduction_db < 20.0 else "",
                     f"{_NB07}, sections 7.4, 7.6; {_NB10}, the summary table")


def _investigation_evidence() -> _Evidence:
    w_max = max(v.value for v in printed_values("table_6_") if v.unit == "rad/s")
    w_op = min(TABLE_4_1[c].operating_frequency for c in CASES)
    return _Evidence("highest frequency at which the thesis evaluates a response (Tables 6.1, 6.2)",
                     w_max, "rad/s", "the thesis investigates control of the LG vibration", True,
                     f"every evaluated frequency lies below the engines' cycle rates ({w_op:.1f} rad/s "
                     "and above): no cancellation at the operating point is computed"
                     if w_max < w_op else "", f"{_NB07}, section 7.1")


def _data_evidence() -> _Evidence:
    p = TABLE_4_1["3BM"]
    return _Evidence("k3 T^2 of Table 4.1 (3BM): the mount stiffness as the cycle-time rule gives it",
                     p.k3 * p.cycle_time ** 2, "kg",
                     "the model's stiffnesses and damping are not measured", True, "",
                     "03_methodology, section 4.1.4")


def _proposal_evidence() -> _Evidence:
    db = _counter_force_db()
    return _Evidence("reduction of z2 at the cycle rate by the thesis's anti-phase counter-force "
                     "F1 = F2 (Table 4.1), sinusoidal impact force, 3BM", db, "dB",
                     "the counter-force reduces the LG vibration at the engine's cycle rate",
                     db > 0.0, "", f"{_NB07}, section 7.3")


def _recomputed(quantity: str, value: float, where: str) -> Callable[[], _Evidence]:
    """Evidence for a sentence that says what was computed: the workbook computes it too."""
    return lambda: _Evidence(quantity, value, "", "the workbook recomputes it from the model",
                             value > 0, "", where)


def _not_checkable(reason: str) -> Callable[[], _Evidence]:
    """Evidence for a sentence no quantity of the model decides, with the reason why."""
    return lambda: _Evidence(f"no quantity of the model decides it: {reason}", None, "", "—", None,
                             "", "—")


#: Every claim, in thesis order.
CLAIMS: tuple[_Claim, ...] = (
    _Claim("abstract_vibration_source", "Abstract", "The unbalanced forces provide an undesirable "
           "impact force acting on the engine block, causing the engine to vibrate.",
           _not_checkable("it is the model's premise (the impact force is its input, section 3.3)")),
    _Claim("abstract_importance", "Abstract", "The control of vibration for the LG becomes "
           "crucial, because proper vibration controls maintain a consistent electricity output "
           "and maximize the efficiency of the engine.",
           _not_checkable("there is no electrical or efficiency model (Appendix B is qualitative)")),
    _Claim("abstract_proposal", "Abstract", "Current work proposed using a linear motor (LM) to "
           "create an anti-phase momentum into the system to counter the impact forces created by "
           "PRA.", _proposal_evidence),
    _Claim("abstract_instability", "Abstract", "Simulation shows the system instability "
           "characteristics, the time and frequency responses for LG.", _instability_evidence),
    _Claim("abstract_rhp_pole", "Abstract", "The results showed the existence of a real pole at "
           "the right hand side of complex plane which contribute to the system instability.",
           _rhp_evidence),
    _Claim("abstract_time_response", "Abstract", "The non-proportional damped time response "
           "obtained using state-space approach shows the overall interaction between mass forcer "
           "and PRA decreased with respect to time.", _decay_evidence),
    _Claim("abstract_resonance", "Abstract", "The frequency responses showed that with the "
           "application of active vibration cancellation, the resonance can be delayed and the "
           "magnitude of the resonance can be reduced.", _resonance_evidence),
    _Claim("abstract_validation", "Abstract", "A lumped-mass quarter car suspension model is used "
           "for validation.", _validation_evidence),
    _Claim("abstract_case_study", "Abstract", "Case study is carried out to decide the best "
           "available driven forces that drive the LG.",
           _recomputed("driven forces ranked by the case study (section 6.6)", float(len(CASES)),
                       f"{_NB06}, section 6.6")),
    _Claim("abstract_conclusion", "Abstract", "The conclusion of current study showed that with "
           "proper vibration control for the LG, the vibration level of LG can be reduced to a "
           "desirable level while maintaining the optimum operating conditions.",
           _desirable_level_evidence),
    _Claim("sec4_5_tf_forces", "Section 4.5", "Frequency response obtained using transfer "
           "function approach is not considered, because the method does not consider the amount "
           "and direction of applied force.", _tf_forces_evidence),
    _Claim("sec4_5_state_space", "Section 4.5", "State-space is more suitable approach because it "
           "meets objective of present study without idealization of the model.",
           _same_model_evidence),
    _Claim("sec6_2_3bm", "Section 6.2", "LG operates better on 3BM rather than 3BC because the "
           "combustion process is very hard to control.", _three_bm_evidence),
    _Claim("sec6_2_5bm", "Section 6.2", "Among the driven forces, 5BM is the more suitable. The "
           "resonance for 5BM happens after 3BM and 3BC, with much more negative magnitudes are "
           "obtained.", _five_bm_evidence),
    _Claim("sec7_3_methods", "Section 7.3", "The pole-zero plots and root locus plots are "
           "obtained using transfer function approach.",
           _recomputed("pole-zero maps and root loci recomputed from the transfer matrix (Figures "
                       "4.3-4.5)", 3.0, f"{_NB04}, sections 4.2.3, 4.2.4")),
    _Claim("sec7_3_stable", "Section 7.3", "Transfer function approach does not consider the "
           "magnitude and direction of available forces, the system is stable initially.",
           _stable_evidence),
    _Claim("sec7_3_no_rhp", "Section 7.3", "No presence of RHP, with all the 'poles' and 'zeros' "
           "are on the left hand side of the complex plane.", _no_rhp_evidence),
    _Claim("sec7_3_two_responses", "Section 7.3", "Two types of time responses are obtained; "
           "proportional and non-proportional damped time response.",
           _recomputed("time responses recomputed (complex modes, Figures 4.9, 4.10; proportional, "
                       "Figures 4.13, 4.14)", 2.0, f"{_NB04}, sections 4.3.4, 4.4.7")),
    _Claim("sec7_3_time_response", "Section 7.3", "The non-proportional damped time response "
           "showed the interactions of masses LM and LG, with the overall amplitude of the "
           "interactions reduced after the application of AVC.", _decay_evidence),
    _Claim("sec7_3_proportional", "Section 7.3", "As for the proportional damped time responses, "
           "some contradictions to the mathematical modeling are appealing. Thus, the "
           "non-proportional damped time response is a more relevant approach.",
           _proportional_evidence),
    _Claim("sec7_3_four_functions", "Section 7.3", "Frequency responses are obtained using all "
           "approaches derived in four distinct transfer functions.",
           _recomputed("entries of the 2x2 transfer matrix recomputed for the three approaches "
                       "(Figures 4.7, 4.11, 4.15)", 4.0, f"{_NB04}, sections 4.2.5, 4.3.5, 4.4.8")),
    _Claim("sec7_3_lg_focus", "Section 7.3", "However, only the function that represents the LG "
           "is focused.",
           _recomputed("features of z22 recomputed (Tables 6.1, 6.2)", 24.0, _NB06)),
    _Claim("sec7_3_phase", "Section 7.3", "The frequency responses showed that with the "
           "application of AVC more consistent of phase is achieved", _phase_evidence),
    _Claim("sec7_3_magnitude", "Section 7.3", "and the magnitude of resonance is reduced with "
           "delay.", _resonance_evidence),
    _Claim("sec7_3_state_space", "Section 7.3", "State-space approach is selected as a more "
           "suitable and relevant approach compare to other two methods.", _same_model_evidence),
    _Claim("sec7_3_validation", "Section 7.3", "Lumped-mass quarter car suspension model is "
           "selected for validation purpose.", _validation_evidence),
    _Claim("sec7_3_three_models", "Section 7.3", "Three literatures using different methods are "
           "evaluated for validation.",
           _recomputed("quarter-car models rebuilt from their equations of motion ([44], [45], "
                       "[46])", 3.0, _NB05)),
    _Claim("sec7_3_similar_results", "Section 7.3", "By using the parameters highlighted in the "
           "literatures, similar results are achieved with minor differences due to different "
           "approaches.", _chapter_5_evidence),
    _Claim("sec7_3_limited_stroke", "Section 7.3", "The case studies examined the LG under "
           "motoring limited stroke.",
           _recomputed("driven forces of the case study (3BM, 5BM, 3BC)", float(len(CASES)), _NB06)),
    _Claim("sec7_3_case_study", "Section 7.3", "The results showed that with the appropriate AVC "
           "applied to the LG, the resonance can be delayed and the magnitude of the resonance "
           "also can be reduced.", _resonance_evidence),
    _Claim("sec7_3_5bm", "Section 7.3", "The drive force, 5BM offers the optimum operating "
           "conditions for LG under motoring limited stroke.", _five_bm_evidence),
    _Claim("sec7_4_detailed_model", "Section 7.4", "A more detailed and specific mathematical "
           "modeling should be used.", _detailed_model_evidence),
    _Claim("sec7_4_optimal_control", "Section 7.4", "For enhancement, instead of state-space "
           "approach, optimal control law or robust control theory can be applied.",
           _optimal_control_evidence),
    _Claim("sec7_4_experiments", "Section 7.4", "If possible, experimental works should be "
           "carried out to test the effectiveness of AVC for LG.",
           _not_checkable("there is no experiment to compare with (section 7.5)")),
    _Claim("sec7_5_data", "Section 7.5", "The lack of real experimental data and related "
           "literatures to prove the AVC for LG cause the difficulty to validate the simulation "
           "results.", _data_evidence),
    _Claim("sec7_6_review", "Section 7.6", "The review of literature highlighted the importance "
           "of active vibration control in structure and machinery.",
           _not_checkable("a statement about the literature (Chapter II)")),
    _Claim("sec7_6_literature", "Section 7.6", "However the literature does not show any related "
           "vibration control for free-piston linear generator engine.",
           _not_checkable("a statement about the literature (Chapter II)")),
    _Claim("sec7_6_investigation", "Section 7.6", "Present study makes use of some fundamental "
           "control approach to investigate the active vibration control for a free-piston linear "
           "generator engine.", _investigation_evidence),
    _Claim("sec7_6_documented", "Section 7.6", "The works conducted still has not been documented "
           "yet.", _not_checkable("a statement about publication")),
)


@functools.lru_cache(maxsize=None)
def claim_verdicts() -> tuple[_ClaimVerdict, ...]:
    """Every claim of :data:`CLAIMS` with its evidence and verdict (computed once per process)."""
    out = []
    for claim in CLAIMS:
        evidence = claim.evidence()
        out.append(_ClaimVerdict(claim, evidence, verdict(evidence)))
    return tuple(out)


_COLUMNS = ("key", "location", "claim", "verdict", "quantity", "value", "unit", "criterion",
            "caveat", "evidence in")


def claims_csv(verdicts=None) -> str:
    """The claim table (default every verdict) as CSV text, numbers to 4 significant digits."""
    verdicts = claim_verdicts() if verdicts is None else verdicts
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(_COLUMNS)
    for v in verdicts:
        e = v.evidence
        writer.writerow([v.claim.key, v.claim.location, v.claim.text, v.verdict, e.quantity,
                         "" if e.value is None else f"{e.value:.4g}", e.unit, e.criterion,
                         e.caveat, e.where])
    return buffer.getvalue()
