"""The evidence behind the claims of the thesis: each function computes, from the
model, the studies and the audit, the quantity that decides one claim.

:data:`EVIDENCE` names the evidence functions that
:data:`lg_avc.audit.claims.thesis.CLAIMS` refers to; :func:`recomputed` and
:func:`not_checkable` build the evidence of sentences that say what was computed
and of sentences no quantity of the model decides.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable

import numpy as np

from lg_avc.assumptions import LQR_WEIGHTS_AVC, PRA_TRAVEL
from lg_avc.audit.claims.chapter_5 import claim_checks
from lg_avc.audit.claims.verdicts import Evidence
from lg_avc.audit.errata.consequences import eq_4_40_state_eigenvalues, rhp_verdict
from lg_avc.audit.printed import printed_values
from lg_avc.core.avc import (
    avc_state_space,
    avc_transfer_matrix,
    before_avc_state_space,
)
from lg_avc.core.frequency import db_ratio, frequency_response, log_grid
from lg_avc.core.modal import complex_modes, modal_damping_ratios
from lg_avc.core.parameters import CASE_RULE, CASES, TABLE_4_1, get_case
from lg_avc.core.precision import chop
from lg_avc.core.resonance import oscillatory_roots, peak_search, resonance_frequencies
from lg_avc.core.validation import FINITE, checked, choice, text
from lg_avc.studies.cancellation.actuator import InertialActuator
from lg_avc.studies.cancellation.feedforward import operating_point
from lg_avc.studies.cancellation.hinf import hinf_design
from lg_avc.studies.cancellation.impact import impact_profile
from lg_avc.studies.cancellation.lqr import CancellationLQRWeights, lqr_design
from lg_avc.studies.case_study.ranking import (
    RANKING_METRICS,
    case_response,
    rank_driven_forces,
)
from lg_avc.studies.case_study.scaling import time_scaled_response
from lg_avc.studies.design.absorber import tuned_absorber
from lg_avc.studies.design.cases import fair_case
from lg_avc.studies.design.chart import DesignTarget
from lg_avc.studies.design.excitation import consistent_profile
from lg_avc.studies.design.summary import strategy_summary
from lg_avc.studies.methodology import pra_mass

__all__ = ["EVIDENCE", "recomputed", "not_checkable", "mode_1_h2_share", "design_summary"]

_NB04, _NB05, _NB06, _NB07, _NB08, _NB10 = (
    "04_modeling_and_simulation", "05_quarter_car_validation", "06_case_study",
    "07_conclusion_and_future_work", "08_reproduction_audit", "10_design_study")


# --- the computations behind the evidence ------------------------------------------------

@functools.lru_cache(maxsize=None)
def _rhp_counts() -> tuple[int, int]:
    rows = rhp_verdict()
    return (sum(r["derived_real_rhp"] + r["derived_rhp"] for r in rows),
            sum(r["printed_real_rhp"] for r in rows))


def _max_real_part() -> float:
    """Largest real part over the poles and the zeros of z22, every case (1/s)."""
    parts = []
    for case in CASES:
        G = avc_transfer_matrix(case)[1, 1]
        parts += list(np.real(G.poles())) + list(np.real(G.zeros()))
    return float(max(parts))


def _slowest_decay(case: str = "3BM") -> tuple[float, float]:
    """Time constant of the slowest mode (s) and its damping ratio."""
    modes = complex_modes(avc_state_space(case))
    k = int(np.argmax(modes.eigenvalues.real))
    lam = modes.eigenvalues[k]
    return float(-1.0 / lam.real), float(-lam.real / abs(lam))


@functools.lru_cache(maxsize=None)
def _peaks(case: str = "3BM") -> dict[str, float]:
    """Before and after AVC: the LG resonance frequencies (rad/s) and the highest peak (dB)."""
    before = before_avc_state_space(case)
    w_before = float(resonance_frequencies(before)[0])
    peak_before = peak_search(before, (w_before / 2, 2 * w_before)).magnitude_db
    r = case_response(case)
    return {"w_before": w_before, "peak_before_db": peak_before, "w_first": r.lm_resonance,
            "peak_after_db": r.lm_peak_db, "amplitude_m": 10 ** (r.lm_peak_db / 20.0),
            "force_n": TABLE_4_1[case].F2}


def _phase_swings(sys) -> int:
    """Number of 180-degree phase swings of a lightly damped SISO response (oscillatory poles and zeros)."""
    return int(oscillatory_roots(sys.poles()).size + oscillatory_roots(sys.zeros()).size)


def _tf_against_ss() -> float:
    """Largest relative difference between the transfer matrix and the state space (same
    scaling); 0 where it is rounding (below 1e-10: its digits move with the CPU)."""
    w = log_grid(0.1, 100.0, 200)
    worst = 0.0
    for case in CASES:
        H_tf = frequency_response(avc_transfer_matrix(case), w)
        H_ss = frequency_response(avc_state_space(case), w)
        worst = max(worst, float(np.max(np.abs(H_tf - H_ss) / np.abs(H_ss))))
    return chop(worst)


@functools.lru_cache(maxsize=None)
def _chapter_5() -> tuple[int, int]:
    checks = claim_checks()
    return sum(c.holds for c in checks), len(checks)


@checked(case=CASE_RULE)
def mode_1_h2_share(case: str = "3BM") -> float:
    """Share of the squared H2 norm of ``z22`` that the in-phase mode carries.

    For lightly damped, well separated modes ``z22(s) = sum_k r_k/(s - p_k)`` and the
    squared H2 norm is approximately ``sum_k |r_k|^2 / (2 |Re p_k|)`` over the upper
    poles (twice that with the conjugates); the share of mode 1 is its term over the
    sum, so the H2 norm grows like ``zeta_1^(-1/2)`` when that term dominates.
    """
    sys = avc_state_space(case)[1, 1]
    values, vectors = np.linalg.eig(sys.A)
    left = np.linalg.inv(vectors)
    residues = (sys.C @ vectors)[0] * (left @ sys.B)[:, 0]
    upper = values.imag > 0
    terms = np.abs(residues[upper]) ** 2 / (-values[upper].real)
    order = np.argsort(values[upper].imag)
    return float(terms[order][0] / terms.sum())


@functools.lru_cache(maxsize=None)
def _cycle_rate(case: str = "3BM") -> dict[str, float]:
    """At the cycle rate, the thesis's F1 = F2 and an internal-model LQR against no control (dB)."""
    p = TABLE_4_1[case]
    sine = impact_profile(p, impact_width=0.5, max_order=1)
    op = operating_point(p, sine)
    thesis = db_ratio(op["none"].amplitude("z2"), op["thesis"].amplitude("z2"))
    weights = CancellationLQRWeights(internal_model_scale=LQR_WEIGHTS_AVC["internal_model_scale"])
    design = lqr_design(p, weights)
    H = frequency_response(design.closed_loop(), [p.operating_frequency], "z2", "F2")[0]
    open_loop = frequency_response(avc_state_space(p, "newton"), [p.operating_frequency],
                                   "z2", "F2")[0]
    lm = op["cancel_z2"]
    return {"thesis_db": float(thesis), "internal_model_db": float(db_ratio(open_loop, H)),
            "lm_force_ratio": lm.amplitude("F1") / lm.amplitude("F2"),
            "lm_base_force_db": float(db_ratio(op["none"].amplitude("FT"), lm.amplitude("FT")))}


@functools.lru_cache(maxsize=None)
def _ranking() -> dict:
    ranking = rank_driven_forces(input_scaling="thesis")
    firsts = [m for m in RANKING_METRICS if m != "avc_change_db" and ranking.best(m) == ("5BM",)]
    nu = np.geomspace(0.3, 15.0, 400)
    spread = max(float(np.max(np.abs(20 * np.log10(time_scaled_response(c, nu)
                                                   / time_scaled_response("3BM", nu)))))
                 for c in CASES)
    return {"firsts": len(firsts), "criteria": len(RANKING_METRICS) - 1, "spread_db": spread,
            "h2_share": mode_1_h2_share("3BM"), "zeta_1": float(modal_damping_ratios("3BM")[0][0])}


def _highest_printed_frequency() -> float:
    return max(v.value for prefix in ("table_6_1.", "table_6_2.")
               for v in printed_values(prefix) if v.unit == "rad/s")


# --- the evidence of each claim ----------------------------------------------------------------

def _stable_evidence() -> Evidence:
    worst = _max_real_part()
    return Evidence("largest real part of the poles and z22 zeros, every case (the forces enter no "
                    "pole: the model is linear)", worst, "1/s", "every pole has Re < 0", worst < 0.0,
                    "", f"{_NB04}, section 4.2.3")


def _no_rhp_evidence() -> Evidence:
    worst = _max_real_part()
    tau, zeta = _slowest_decay("3BM")
    return Evidence("largest real part of the poles and z22 zeros, every case", worst, "1/s",
                    "every pole and zero has Re < 0", worst < 0.0,
                    f"the in-phase pair lies only {abs(worst):.1e} 1/s left of the imaginary axis "
                    f"(damping ratio {zeta:.1e})" if zeta < 1e-3 else "", f"{_NB04}, section 4.2.3")


def _rhp_evidence() -> Evidence:
    derived, printed = _rhp_counts()
    eig = eq_4_40_state_eigenvalues()
    return Evidence(
        "poles with Re > 0 of det(M s^2 + C s + K) derived from eq. 4.5, summed over 3BM, 5BM, 3BC",
        float(derived), "", "at least one real pole in the right half plane", derived > 0, "",
        f"{_NB08}, stability claims: the abstract's pole comes from a misprint, the printed eq. 4.8 "
        f"constant ({printed} real RHP roots over the three cases, one each) or the textbook "
        f"stiffness of eq. 4.40 (det K = -5k^2, a real pole at +{float(np.max(eig.real)):.3f} for "
        f"m = k = 1)")


def _instability_evidence() -> Evidence:
    worst = _max_real_part()
    return Evidence("largest real part of the poles and z22 zeros, every case", worst, "1/s",
                    "some pole has Re >= 0 (instability)", worst >= 0.0, "",
                    f"{_NB04}, section 4.2.3")


def _decay_evidence() -> Evidence:
    tau, zeta = _slowest_decay("3BM")
    cycles = tau / TABLE_4_1["3BM"].cycle_time
    caveat = (f"the in-phase mode (damping ratio {zeta:.2e}) decays with a time constant of "
              f"{tau:.0f} s, {cycles:.0f} engine cycles" if cycles > 100 else "")
    return Evidence("time constant of the slowest mode of the AVC model, 3BM", tau, "s",
                    "every mode decays (finite time constant)", math.isfinite(tau) and tau > 0,
                    caveat, f"{_NB04}, section 4.3.4 (Figures 4.9, 4.10)")


def _resonance_evidence() -> Evidence:
    k = _peaks("3BM")
    reduced = math.isinf(k["peak_before_db"]) and math.isfinite(k["peak_after_db"])
    delayed = k["w_first"] > k["w_before"]
    caveat = (f"the LG alone is undamped, so any damping bounds its peak; the first peak after AVC "
              f"is still {k['peak_after_db']:.1f} dB re 1 m per unit input at {k['w_first']:.3f} "
              f"rad/s, a linear-model amplitude of {k['amplitude_m']:.0f} m for {k['force_n']:g} N"
              if k["amplitude_m"] > 1.0 else "")
    return Evidence("highest LG peak before AVC (undamped) and after AVC, 3BM, unit input = Table 4.1 "
                    "force; first resonance before and after", k["peak_after_db"], "dB",
                    f"the peak falls from unbounded and the first resonance moves up "
                    f"({k['w_before']:.3f} -> {k['w_first']:.3f} rad/s)", reduced and delayed,
                    caveat, f"{_NB06}, section 6.6; {_NB04}, section 4.2.5")


def _phase_evidence() -> Evidence:
    before = _phase_swings(before_avc_state_space("3BM"))
    after = _phase_swings(avc_state_space("3BM")[1, 1])
    return Evidence("180-degree phase swings of the LG response z22 after AVC (one per lightly damped "
                    f"pole or zero pair); before AVC: {before}", float(after), "",
                    "fewer phase swings after AVC than before", after < before, "",
                    f"{_NB04}, section 4.2.5 (Figures 4.6, 4.8, 4.12)")


def _same_model_evidence() -> Evidence:
    diff = _tf_against_ss()
    return Evidence("largest relative difference between the transfer-function and the state-space "
                    "responses at the same input scaling, every case, 0.1-100 rad/s (0: below "
                    "1e-10, rounding)", diff, "",
                    "the two approaches give different responses (> 1e-6)", diff > 1e-6, "",
                    f"{_NB04}, section 4.3.5")


def _tf_forces_evidence() -> Evidence:
    diff = _tf_against_ss()
    return Evidence("largest relative difference between the force-scaled transfer matrix and the "
                    "state space, every case (0: below 1e-10, rounding)", diff, "",
                    "the transfer-function approach cannot carry the force amplitudes "
                    "(differs from the state space once they are included)", diff > 1e-6, "",
                    f"{_NB04}, section 4.3.5")


def _proportional_evidence() -> Evidence:
    zeta, _ = modal_damping_ratios("3BM")
    ratio = 0.02 / float(zeta[0])
    eig = eq_4_40_state_eigenvalues()
    zero_modes = int(np.sum(np.abs(eig) < 1e-9))
    rigid = float(np.max(eig.real))
    caveat = ("the \"contradictions\" of the printed Figures 4.13, 4.14 come from the textbook "
              f"template of eq. 4.40-4.44 (indefinite stiffness, a real pole at +{rigid:.3f}); built "
              "for this model, the proportional response differs from the exact one by the damping "
              "of the in-phase mode") if rigid > 0 or zero_modes else ""
    return Evidence("assumed 2 % over the damping ratio the damper gives the in-phase mode, 3BM",
                    ratio, "", "the proportional model misrepresents the damping (ratio > 2)",
                    ratio > 2.0, caveat, f"{_NB04}, section 4.4.7; {_NB08}")


def _chapter_5_evidence() -> Evidence:
    held, total = _chapter_5()
    return Evidence("comparative claims of Chapter V that the rebuilt models confirm "
                    f"({held} of {total})", held / total, "",
                    "most comparisons with the papers agree (share >= 0.5)", held / total >= 0.5, "",
                    f"{_NB05}, the claim table")


def _validation_evidence() -> Evidence:
    held, total = _chapter_5()
    return Evidence("parameters or equations the quarter-car models share with the LG model", 0.0, "",
                    "the validation model is the LG model or shares its parameters", False, "",
                    f"{_NB05} ({held} of {total} comparative claims hold; a quarter car checks the "
                    "simulation method on another system, not the LG model)")


def _five_bm_evidence() -> Evidence:
    r = _ranking()
    ft = _fair_forces()
    caveat = (f"the three cases are one system on three time scales (normalised responses within "
              f"{r['spread_db']:.2f} dB), so the ranking measures F T^2; the RMS criterion is the "
              f"H2 norm, {100 * r['h2_share']:.0f} % of which comes from the in-phase mode (damping "
              f"ratio {r['zeta_1']:.1e}, H2 ~ zeta^-1/2); at one PRA travel "
              f"({1e3 * PRA_TRAVEL.value:.0f} mm) 5BM puts {ft['5BM'] / ft['3BM']:.2f} times 3BM's "
              f"force on the base ({_NB10})") if r["spread_db"] < 1.0 else ""
    return Evidence("criteria (of the ranking, force-scaled) that put 5BM first", float(r["firsts"]),
                    f"of {r['criteria']}", "5BM first by every criterion", r["firsts"] == r["criteria"],
                    caveat, f"{_NB06}, section 6.6")


def _three_bm_evidence() -> Evidence:
    a = case_response("3BM")
    c = case_response("3BC")
    shift = c.lm_peak_db - a.lm_peak_db
    ratio = 20 * math.log10(TABLE_4_1["3BC"].F2 / TABLE_4_1["3BM"].F2)
    return Evidence("3BC minus 3BM at the first peak of z22 (force-scaled)", shift, "dB",
                    "the LG responds less under 3BM", shift > 0,
                    f"the difference is the force ratio 20 log10(212.5/75) = {ratio:.2f} dB at every "
                    "frequency; combustion is not in the model" if abs(shift - ratio) < 0.01 else "",
                    f"{_NB06}, section 6.2")


@functools.lru_cache(maxsize=None)
def _internal_model_lqr(case: str = "3BM"):
    weights = CancellationLQRWeights(internal_model_scale=LQR_WEIGHTS_AVC["internal_model_scale"])
    return lqr_design(TABLE_4_1[case], weights)


@checked(case=choice(CASES))
@functools.lru_cache(maxsize=None)
def design_summary(case: str = "3BM") -> dict:
    """Notebook 10's strategies on the thesis's mount at the fixed PRA travel, over the drift band.

    Parameters
    ----------
    case : {"3BM", "5BM", "3BC"}
        A Table 4.1 case name.

    Returns
    -------
    dict of str to lg_avc.studies.design.SummaryRow
        By strategy key: the mount alone, the counter-forces of notebook 07, the
        LQR with an internal model, a passive absorber tuned to the cycle rate and
        the adaptive absorber, over ``DesignTarget()``'s band at
        ``PRA_TRAVEL`` of travel.
    """
    p = get_case(case)
    profile = consistent_profile(impact_profile(p), pra_mass(p.M2), PRA_TRAVEL.value)
    a1 = abs(profile.phasors()[0]) / p.operating_frequency ** 2
    rows = strategy_summary(p, a1,
                            designs={"lqr_im": ("LQR with an internal model", _internal_model_lqr(case))},
                            absorbers={"tva": ("absorber tuned to the cycle rate", tuned_absorber(p))},
                            adaptive=tuned_absorber(p))
    return {r.key: r for r in rows}


@functools.lru_cache(maxsize=None)
def _fair_forces() -> dict[str, float]:
    """Force on the base at the fundamental with Table 4.1's LM branch, one PRA travel (N)."""
    m = pra_mass(TABLE_4_1["3BM"].M2)
    return {c: fair_case(c, m, PRA_TRAVEL.value).ft_none for c in CASES}


def _desirable_level_evidence() -> Evidence:
    rows = design_summary("3BM")
    k = _cycle_rate("3BM")
    target = DesignTarget()
    ok = [r for key, r in rows.items()
          if key != "mount" and r.feasible and r.worst_z2_reduction_db >= target.reduction_db]
    best = max((r for r in rows.values() if r.feasible), key=lambda r: r.worst_z2_reduction_db)
    lqr = rows["lqr_im"]
    caveat = (f"not with the thesis's counter-force F1 = F2 ({k['thesis_db']:+.2f} dB on z2 at the "
              f"cycle rate); the internal-model LQR cancels z2 at the cycle rate but keeps "
              f"{lqr.worst_z2_reduction_db:+.1f} dB under ±{100 * target.drift:g} % drift and needs "
              f"{lqr.stroke:.1f} m of LM stroke; only the {', '.join(r.label for r in ok)} "
              f"meets the level within a {InertialActuator().forcer_mass:g} kg actuator's limits "
              f"({1e3 * best.stroke:.1f} mm, {best.peak_power:.1f} W)") if ok else ""
    return Evidence(f"reduction of z2 over ±{100 * target.drift:g} % of the cycle rate by the best "
                    "strategy within the actuator's stroke and power, against the mount alone "
                    f"(3BM, {1e3 * PRA_TRAVEL.value:.0f} mm of PRA travel)", best.worst_z2_reduction_db,
                    "dB", f"some control keeps the LG vibration {target.reduction_db:g} dB below the "
                    "mount alone's over the drift band", bool(ok), caveat,
                    f"{_NB10}, the summary table; {_NB07}, section 7.3")


def _detailed_model_evidence() -> Evidence:
    r = _ranking()
    return Evidence("largest difference between the three cases' responses on the time scale of "
                    "their cycle (normalised by F T^2)", r["spread_db"], "dB",
                    "the model tells the driven forces apart only by time scale and force "
                    "(difference < 1 dB)", r["spread_db"] < 1.0, "",
                    f"{_NB06}, section 6.6; {_NB10}, the fair comparison")


def _optimal_control_evidence() -> Evidence:
    p = TABLE_4_1["3BM"]
    w0 = p.operating_frequency
    open_loop = frequency_response(avc_state_space(p, "newton"), [w0], "z2", "F2")[0]
    hinf = frequency_response(hinf_design(p).closed_loop(), [w0], "z2", "F2")[0]
    hinf_db = float(db_ratio(open_loop, hinf))
    lqr = design_summary("3BM")["lqr_im"]
    drift = 100 * DesignTarget().drift
    caveat = (f"an LQR with an internal model cancels z2 at the cycle rate, but both are fixed at one "
              f"rate: under ±{drift:g} % drift the LQR keeps {lqr.worst_z2_reduction_db:+.1f} dB and "
              f"needs {lqr.stroke:.1f} m of LM stroke; an adaptive absorber or the FXLMS canceller "
              "tracks the rate")
    return Evidence("reduction of z2 at the cycle rate by the H-infinity controller, 3BM", hinf_db,
                    "dB", "an optimal or robust controller reduces z2 at the cycle rate by more "
                    "than 20 dB", hinf_db > 20.0, caveat if lqr.worst_z2_reduction_db < 20.0 else "",
                    f"{_NB07}, sections 7.4, 7.6; {_NB10}, the summary table")


def _investigation_evidence() -> Evidence:
    w_max = _highest_printed_frequency()
    w_op = min(TABLE_4_1[c].operating_frequency for c in CASES)
    return Evidence("highest frequency at which the thesis evaluates a response (Tables 6.1, 6.2)",
                    w_max, "rad/s", "the thesis investigates control of the LG vibration", True,
                    f"every evaluated frequency lies below the engines' cycle rates ({w_op:.1f} rad/s "
                    "and above): no cancellation at the operating point is computed"
                    if w_max < w_op else "", f"{_NB07}, section 7.1")


def _data_evidence() -> Evidence:
    p = TABLE_4_1["3BM"]
    kt2 = p.k3 * p.cycle_time ** 2
    return Evidence("k3 T^2 of Table 4.1 (3BM): the mount stiffness as the cycle-time rule gives it",
                    kt2, "kg", "the model's stiffnesses and damping are not measured", True, "",
                    "03_methodology, section 4.1.4")


def _proposal_evidence() -> Evidence:
    k = _cycle_rate("3BM")
    return Evidence("reduction of z2 at the cycle rate by the thesis's anti-phase counter-force "
                    "F1 = F2 (Table 4.1), sinusoidal impact force, 3BM", k["thesis_db"], "dB",
                    "the counter-force reduces the LG vibration at the engine's cycle rate",
                    k["thesis_db"] > 0.0, "", f"{_NB07}, section 7.3")


@checked(quantity=text(), value=FINITE, where=text())
def recomputed(quantity: str, value: float, where: str) -> Callable[[], Evidence]:
    """Evidence for a sentence that says what was computed: the workbook computes it too."""
    def evidence() -> Evidence:
        return Evidence(quantity, value, "", "the workbook recomputes it from the model", value > 0,
                        "", where)
    return evidence


@checked(reason=text())
def not_checkable(reason: str) -> Callable[[], Evidence]:
    """Evidence for a sentence no quantity of the model decides, with the reason why."""
    def evidence() -> Evidence:
        return Evidence(f"no quantity of the model decides it: {reason}", None, "", "—", None, "",
                        "—")
    return evidence


#: The evidence functions of the claims, by name.
EVIDENCE: dict[str, Callable[[], Evidence]] = {
    "stable": _stable_evidence,
    "no_rhp": _no_rhp_evidence,
    "rhp": _rhp_evidence,
    "instability": _instability_evidence,
    "decay": _decay_evidence,
    "resonance": _resonance_evidence,
    "phase": _phase_evidence,
    "same_model": _same_model_evidence,
    "tf_forces": _tf_forces_evidence,
    "proportional": _proportional_evidence,
    "chapter_5": _chapter_5_evidence,
    "validation": _validation_evidence,
    "five_bm": _five_bm_evidence,
    "three_bm": _three_bm_evidence,
    "desirable_level": _desirable_level_evidence,
    "detailed_model": _detailed_model_evidence,
    "optimal_control": _optimal_control_evidence,
    "investigation": _investigation_evidence,
    "data": _data_evidence,
    "proposal": _proposal_evidence,
}
