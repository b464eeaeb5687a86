"""Every printed Table 4.1 stiffness and damping rate against the recovered parameter rule.

Ledger reproducers of Chapter III and Table 4.1: the parameter rule and the
impact forces of section 3.3.

Table 4.1 has no independent reproduction: the thesis gives no formula, so
every entry is computed under the inferred rule (hypothesis
``table_4_1_rule``); the 5BM k2 is the sum of the printed k1 and k3
(``k2_printed_sum``). The impact forces of section 3.3 are inputs read off
measured profiles; the eq. 3.6 estimate is shown for comparison only.

Ledger reproducers of the stability claims: the abstract's real right-half-plane
pole, and the "no pole in the right half plane" of sections 4.2.3 and 7.3.

The abstract's pole has two candidate sources, each a registered hypothesis:
eq. 4.8 coded as printed (``rhp_eq_4_8``) and the indefinite stiffness matrix
of eq. 4.40 (``rhp_eq_4_40``); both predict exactly one real positive pole.

Ledger reproducers of what sections 4.2.5, 4.3.5, 6.1 and 6.2 say about the
Bode plots: the phase levels, the number of peaks and the signs of the peaks.

Each statement covers the three driven forces; the model values of all three
must fall in the interval the words admit. The systems are the thesis's:
the transfer-function approach per newton (Figures 4.6-4.8), the state-space
approach per unit input (Figures 4.11, 4.12, 6.1, 6.2).

*Phase.* The phase is followed continuously from the low-frequency end of the
plot as the sum of the angles of ``j omega - zero`` less those of
``j omega - pole`` (an undamped pole is passed as a lag), so a lightly damped
resonance cannot flip its sign by sampling. A level read off a plot is
accepted within half of MATLAB's 45-degree phase tick, and 180 and -180
degrees are the same angle: the value is shown on the printed branch.

*Peaks.* Counted as the local maxima of ``|z22|`` on the Chapter IV axis
merged with the damped frequency of every pole, so that no resonance is
missed; the sign of a peak is that of its true extremum (refined), and, as
the plot on MATLAB's grid shows it, under ``matlab_grid``.

Ledger reproducers of Chapter V: the resonance bands of sections 5.1.5 and
5.3.1, the settling-time ratio, and the [45] resonance and displacement ranges.

A band ("resonance happens between 1 Hz and 10 Hz") is an approximate
statement: the model is consistent with it when every resonance peak of the
curves it describes lies in the band; both edges are judged on the same
peaks. "≈ 10e2" admits half a decade either side of the number it names.

Ledger reproducers of Tables 6.1 and 6.2, one per printed cell.

The model's value is the exact frequency (|pole| or |zero|) of a frequency
cell and the true extremum of a magnitude cell; the named hypotheses are
``matlab_grid`` (the plotted extremum on MATLAB's grid, model as printed) and,
for the Table 6.2 magnitudes, ``table_6_2_model`` (the same grid with the
model of the last of :data:`lg_avc.audit.case_study.hypotheses.HYPOTHESES`).
The intermediate steps of that cumulative hypothesis are listed as readings
tried, unnamed.

The one registry of reproducers: every printed value and the function that recomputes it.

Each module of :mod:`lg_avc.audit.reproducers` maps the ledger keys it owns to
reproducers (``f(printed) -> Reproduction``). This module imports them by name
and merges them into :data:`REPRODUCERS`, checking at import time that every
printed value of :data:`lg_avc.audit.printed.PRINTED_VALUES` has exactly one
reproducer and that no reproducer is registered for a value the thesis does
not print: forgetting one is an error here, not a ledger row.
"""

from __future__ import annotations

import control as ct
import dataclasses
import math
import numpy as np
import types
from collections.abc import Callable
from collections.abc import Callable, Mapping
from collections.abc import Callable, Sequence
from types import MappingProxyType

from lg_avc.assumptions import CHAPTER_4_AXIS, DAMPING_RATIO, SS_INPUT_SCALING, TF_INPUT_SCALING
from lg_avc.audit.case_cells import HYPOTHESES, TABLE_PREFIX, compare_cell, matlab_grid, sibling_frequency
from lg_avc.audit.consequences import eq_4_40_state_eigenvalues, rhp_verdict
from lg_avc.audit.printed import PRINTED_VALUES, PrintedValue, printed_value, printed_values
from lg_avc.audit.reproduction import Explanation, Reproduction
from lg_avc.core.avc import avc_state_space, avc_transfer_matrix, before_avc_state_space, before_avc_transfer_function
from lg_avc.core.frequency import frequency_response, log_grid, printed_resolution
from lg_avc.core.parameters import CASES, TABLE_4_1
from lg_avc.core.resolved import antiresonance_frequencies, resonance_frequencies
from lg_avc.core.validation import FREQUENCIES_RULE, POSITIVE, SYSTEM_RULE, UnknownNameError, checked, choice, instance, reject, sequence
from lg_avc.studies.case_study import exact_feature, sampled_feature
from lg_avc.studies.methodology import ParameterRule, RULE_FIELDS, THESIS_RULE, harmonic_impact_force, table_4_1_rule
from lg_avc.studies.quarter_car import DEFAULT_H2_WEIGHTS, TABLE_5_1, TABLE_5_3, closed_loop_46, h2_design_46, passive_44, passive_46, semi_active_44, smart_44
from lg_avc.studies.road import CLAIM_GRID, CLAIM_T, ROADS, resonance_45, resonance_peaks, road_frequency_response, settling_ratio_44, step_range_45

__all__ = ["RuleCheck", "table_4_1_check", "LEVEL_READING", "continuous_phase_deg", "peak_count", "resonance_peak_frequencies", "reproduce_table_cell", "REPRODUCER_SOURCES", "RegistryError", "merge", "REPRODUCERS"]


@dataclasses.dataclass(frozen=True)
class RuleCheck:
    """One printed Table 4.1 value against the rule.

    Attributes
    ----------
    key : str
        Ledger key (``table_4_1.<case>.<name>``).
    case, name : str
    printed : float
    rule : float
        Unrounded rule value.
    resolution : float
        Half a unit of the last printed digit.
    follows_rule : bool
        ``|printed - rule| <= resolution``.
    rounded_sum : float or None
        For ``k2`` only: printed ``k1`` + printed ``k3`` (the sum taken
        after rounding), which is how the printed 5BM ``k2`` was obtained.
    """

    key: str
    case: str
    name: str
    printed: float
    rule: float
    resolution: float
    follows_rule: bool
    rounded_sum: float | None = None

    @property
    def relative_deviation(self) -> float:
        """``(printed - rule) / rule``."""
        return (self.printed - self.rule) / self.rule

    @property
    def follows_rounded_sum(self) -> bool:
        """For ``k2``: the printed value is printed ``k1`` + printed ``k3`` to the last digit."""
        return self.rounded_sum is not None and abs(self.printed - self.rounded_sum) <= self.resolution


def _printed_row(case: str, values) -> dict[str, PrintedValue]:
    out = {}
    for name in RULE_FIELDS:
        key = f"table_4_1.{case.lower()}.{name}"
        matches = [v for v in values if v.key == key]
        if not matches:
            reject("table_4_1_check", "values", f"printed values with every Table 4.1 entry "
                   f"(no printed value {key!r})", len(values), UnknownNameError)
        out[name] = matches[0]
    return out


@checked(values=sequence(instance(PrintedValue), nonempty=False), rule=instance(ParameterRule))
def table_4_1_check(values=PRINTED_VALUES, rule: ParameterRule = THESIS_RULE) -> list[RuleCheck]:
    """Every printed Table 4.1 stiffness and damping rate against the rule.

    Parameters
    ----------
    values : iterable of PrintedValue
        Default: the printed values of :mod:`lg_avc.audit.printed`; pass a
        modified copy to see a changed printed value detected.
    """
    values = tuple(values)
    out = []
    for case, p in TABLE_4_1.items():
        printed = _printed_row(case, values)
        v = table_4_1_rule(p.cycle_time, p.M2, rule)
        for name in RULE_FIELDS:
            pv = printed[name]
            res = printed_resolution(pv.value)
            rule_value = getattr(v, name)
            rounded = (printed["k1"].value + printed["k3"].value) if name == "k2" else None
            out.append(RuleCheck(pv.key, case, name, pv.value, rule_value, res,
                                 abs(pv.value - rule_value) <= res, rounded))
    return out


def _table_4_1_reproducer(pv: PrintedValue) -> Reproduction:
    _, case, name = pv.key.split(".")
    case = case.upper()
    p = TABLE_4_1[case]
    v = table_4_1_rule(p.cycle_time, p.M2)
    tol = printed_resolution(pv.value)
    explanations: list[Explanation] = []
    note = ("rule: k1 = 2 (7.1/2.9)/T^2, k3 = 2*4/T^2, k2 = k1 + k3, c = 2 zeta sqrt(k2 M2), "
            f"T = {p.cycle_time:g} s")
    if name == "k2":
        explanations.append(Explanation(
            "k2 = printed k1 + printed k3 (the sum taken after rounding k1 and k3 to the "
            "printed digits)", p.k1 + p.k3, "k2_printed_sum"))
    if name == "c":
        explanations += [
            Explanation("c = 2 zeta sqrt(k2 M2) with the printed k2", 2 * DAMPING_RATIO.value * math.sqrt(p.k2 * p.M2)),
            Explanation("c scaled from the printed 3BM value as 1/T",
                        TABLE_4_1["3BM"].c * TABLE_4_1["3BM"].cycle_time / p.cycle_time),
            Explanation("zeta = 0.02032, the measured value quoted in section 2.8",
                        2 * 0.02032 * math.sqrt(v.k2 * p.M2)),
        ]
    return Reproduction(getattr(v, name), tol, tuple(explanations), note,
                        hypothesis="table_4_1_rule")


def _section_3_3_reproducer(pv: PrintedValue) -> Reproduction:
    case = pv.key.split(".")[1].upper()
    peak = harmonic_impact_force(case)
    return Reproduction(
        peak, printed_resolution(pv.value),
        (Explanation("mean |m_PRA a| over a cycle of the harmonic motion (2/pi of the peak)",
                     2.0 / math.pi * peak),),
        note=("value shown: eq. 3.6 peak for a harmonic PRA motion, m_PRA = 5 kg, 60 mm "
              "travel, at 2 pi/T"),
    )


#: Ledger reproducers (see lg_avc.audit.reproduction).
_REPRODUCERS_METHODOLOGY: dict = {
    **{f"table_4_1.{case.lower()}.{name}": _table_4_1_reproducer
       for case in TABLE_4_1 for name in RULE_FIELDS},
    **{f"section_3_3.{case.lower()}.impact_force": _section_3_3_reproducer for case in TABLE_4_1},
}


def _counts_note(rows, field: str) -> str:
    return ", ".join(f"{r['case']}: {r[field]}" for r in rows)


def _eq_4_40_real_rhp() -> int:
    eig = eq_4_40_state_eigenvalues()
    scale = float(np.max(np.abs(eig)))
    return int(np.sum((np.abs(eig.imag) <= 1e-9 * scale) & (eig.real > 1e-9 * scale)))


def _reproduce_abstract(pv) -> Reproduction:
    rows = rhp_verdict()
    derived = max(r["derived_real_rhp"] for r in rows)
    printed = max(r["printed_real_rhp"] for r in rows)
    return Reproduction(
        float(derived), 0.0,
        (Explanation("characteristic polynomial coded as printed in eq. 4.8 (constant term "
                     "(k1 + k2)(k2 - k3) - k2^2)", float(printed), "rhp_eq_4_8"),
         Explanation("the modal section's stiffness matrix eq. 4.40, k [[4, -3], [-3, 1]] "
                     "(det -5 k^2), undamped", float(_eq_4_40_real_rhp()), "rhp_eq_4_40")),
        note=(f"real RHP poles of the derived model ({_counts_note(rows, 'derived_real_rhp')}); "
              f"of the printed eq. 4.8 ({_counts_note(rows, 'printed_real_rhp')})"),
    )


def _reproduce_no_rhp(pv) -> Reproduction:
    rows = rhp_verdict()
    return Reproduction(float(max(r["derived_rhp"] for r in rows)), 0.0,
                        note=f"RHP poles of the derived model ({_counts_note(rows, 'derived_rhp')})")


#: Reproducers for ledger rows owned by the audit (see lg_avc.audit.reproduction).
_REPRODUCERS_STABILITY: dict = {
    "abstract.all.rhp_real_poles": _reproduce_abstract,
    "section_4_2_3.all.rhp_poles": _reproduce_no_rhp,
    "section_7_3.all.rhp_poles": _reproduce_no_rhp,
}


#: Half of MATLAB's 45-degree phase tick: how closely a level is read off a plot, deg.
LEVEL_READING = 22.5

_W0 = CHAPTER_4_AXIS["w_min"]


def _angles(s: np.ndarray, roots: np.ndarray) -> np.ndarray:
    """Sum over ``roots`` of ``angle(s - root)``, deg, for each ``s`` (a column)."""
    if roots.size == 0:
        return np.zeros(s.shape[0])
    d = s - roots.reshape(1, -1)
    return np.degrees(np.arctan2(d.imag, d.real + 0.0)).sum(axis=1)   # -0.0 -> +0.0


@checked(sys=SYSTEM_RULE, omega=FREQUENCIES_RULE, w0=POSITIVE)
def continuous_phase_deg(sys: ct.LTI, omega, w0: float = _W0) -> np.ndarray:
    """Phase of a SISO ``sys`` (deg), followed continuously from ``w0`` (rad/s).

    ``angle H(j w0)`` plus the change of ``sum angle(j w - z) - sum angle(j w - p)``
    from ``w0`` to each ``omega``; each factor's angle is continuous for a
    left-half-plane root, and a pole on the imaginary axis is passed as a lag
    of 180 degrees (the limit of vanishing damping).
    """
    z, p = np.asarray(sys.zeros(), complex), np.asarray(sys.poles(), complex)
    s = 1j * omega.reshape(-1, 1)
    s0 = np.array([[1j * w0]])
    H0 = frequency_response(sys, [w0], 0, 0)[0]
    return (math.degrees(np.angle(H0)) + (_angles(s, z) - _angles(s0, z))
            - (_angles(s, p) - _angles(s0, p)))


def _resolving_grid(sys: ct.LTI) -> np.ndarray:
    p = np.asarray(sys.poles(), complex)
    extra = np.concatenate([np.abs(p.imag), np.abs(p)])
    w = np.concatenate([log_grid(**CHAPTER_4_AXIS.value), extra[extra > 0]])
    lo, hi = CHAPTER_4_AXIS["w_min"], CHAPTER_4_AXIS["w_max"]
    return np.unique(w[(w >= lo) & (w <= hi)])


@checked(sys=SYSTEM_RULE)
def peak_count(sys: ct.LTI) -> int:
    """Number of local maxima of ``|H|`` on the Chapter IV axis (pole frequencies included)."""
    w = _resolving_grid(sys)
    mag = np.abs(frequency_response(sys, w, 0, 0))
    return int(np.count_nonzero((mag[1:-1] > mag[:-2]) & (mag[1:-1] > mag[2:])))


def _z22(approach: str, case: str):
    if approach == "before":
        return before_avc_transfer_function(case, TF_INPUT_SCALING.value)
    if approach == "before_ss":
        return before_avc_state_space(case, SS_INPUT_SCALING.value)
    if approach == "tf":
        return avc_transfer_matrix(case, TF_INPUT_SCALING.value)[1, 1]
    return avc_state_space(case, SS_INPUT_SCALING.value)[1, 1]


def _on_branch(printed: float, value: float) -> float:
    return printed + ((value - printed + 180.0) % 360.0 - 180.0)


def _phase(approach: str, where: str) -> Callable:
    def level(sys) -> float:
        if where == "end":
            return float(continuous_phase_deg(sys, [CHAPTER_4_AXIS["w_max"]])[0])
        w1, w2 = resonance_frequencies(sys)
        (wz,) = antiresonance_frequencies(sys)
        if where == "plateau":
            return float(continuous_phase_deg(sys, [math.sqrt(w1 * wz)])[0])
        return float(np.max(continuous_phase_deg(sys, np.geomspace(wz, w2, 2001))))

    def reproduce(pv) -> Reproduction:
        raw = {case: level(_z22(approach, case)) for case in CASES}
        values = tuple(_on_branch(pv.value, v) for v in raw.values())
        worst = max(values, key=lambda v: abs(v - pv.value))
        words = ", ".join(f"{c} {v:.1f}" for c, v in raw.items())
        return Reproduction(
            worst, math.nan,
            note=(f"continuous phase change from {_W0:g} rad/s: {words} deg; shown on the "
                  f"printed branch (±180 deg are the same angle); a level read off a plot, "
                  f"within {LEVEL_READING:g} deg"),
            admits=(pv.value - LEVEL_READING, pv.value + LEVEL_READING), values=values)
    return reproduce


def _count(approach: str) -> Callable:
    def reproduce(pv) -> Reproduction:
        counts = {case: peak_count(_z22(approach, case)) for case in CASES}
        worst = max(counts.values(), key=lambda n: abs(n - pv.value))
        return Reproduction(float(worst), 0.0, note="local maxima of |z22|: " + ", ".join(
            f"{c} {n}" for c, n in counts.items()))
    return reproduce


_FEATURES = {"lm": ("6.2", "lm_pole"), "lg": ("6.2", "lg_pole"), "before": ("6.1", "pole")}


def _sign(approach: str, peaks: tuple[str, ...], positive: bool) -> Callable:
    admits = (0.0, math.inf) if positive else (-math.inf, 0.0)

    def reproduce(pv) -> Reproduction:
        omega = matlab_grid().omega
        true, plotted = [], []
        for case in CASES:
            sys = _z22(approach, case)
            for name in peaks:
                table, feature = _FEATURES[name]
                true.append(exact_feature(sys, table, feature).peak.magnitude_db)
                plotted.append(sampled_feature(sys, table, feature, omega).magnitude_db)
        side = min if positive else max
        unit = "dB re 1 m/N" if approach in ("tf", "before") else "dB re 1 m per unit input"
        shown = ", ".join("unbounded" if math.isinf(v) else f"{v:.2f}" for v in true)
        return Reproduction(
            side(true), math.nan,
            (Explanation(f"peaks as plotted on {matlab_grid()}: "
                         + ", ".join(f"{v:.2f}" for v in plotted), side(plotted), "matlab_grid",
                         values=tuple(plotted)),),
            note=f"true peaks ({', '.join(peaks)}; {', '.join(CASES)}): {shown} {unit}",
            admits=admits, values=tuple(true))
    return reproduce


_REPRODUCERS_BODE_STATEMENTS: dict[str, Callable] = {
    "section_4_2_5_1.all.lg_phase_shift": _phase("before", "end"),
    "section_4_2_5_2.all.z22_peak_count": _count("tf"),
    "section_4_2_5_2.all.z22_peak_magnitude": _sign("tf", ("lm", "lg"), positive=False),
    "section_4_2_5_2.all.z22_phase_shift": _phase("tf", "plateau"),
    "section_4_3_5.all.z22_peak_count": _count("ss"),
    "section_4_3_5.all.lg_peak_magnitude": _sign("ss", ("lg",), positive=False),
    "section_4_3_5.all.lm_peak_magnitude": _sign("ss", ("lm",), positive=True),
    "section_4_3_5.all.z22_phase_shift": _phase("ss", "plateau"),
    "section_4_3_5.all.z22_phase_shift_back": _phase("ss", "between"),
    "section_6_1.all.lg_peak_magnitude": _sign("before_ss", ("before",), positive=True),
    "section_6_2.all.z22_peak_count": _count("ss"),
    "section_6_2.all.lm_peak_magnitude": _sign("ss", ("lm",), positive=True),
    "section_6_2.all.lg_peak_magnitude": _sign("ss", ("lg",), positive=False),
    "section_6_2.all.z22_phase_shift": _phase("ss", "plateau"),
    "section_6_2.all.z22_phase_shift_back": _phase("ss", "between"),
}


_MODELS = {
    "[44] passive": lambda p: passive_44(TABLE_5_1.replace(**p)),
    "[44] semi-active": lambda p: semi_active_44(TABLE_5_1.replace(**p)),
    "[44] smart": lambda p: smart_44(TABLE_5_1.replace(**p)),
    "[46] passive": lambda p: passive_46(TABLE_5_3.replace(**p)),
    "[46] active": lambda p: closed_loop_46(h2_design_46(DEFAULT_H2_WEIGHTS,
                                                         TABLE_5_3.replace(**p)),
                                            TABLE_5_3.replace(**p)),
}


@checked(models=sequence(choice(tuple(_MODELS))), unit=choice(("Hz", "rad/s")), road=choice(ROADS))
def resonance_peak_frequencies(models: Sequence[str], unit: str = "Hz", road: str = "velocity",
                               **changes) -> tuple[float, ...]:
    """Every resonance peak of |travel / road input| of the named quarter-car curves.

    Parameters
    ----------
    models : sequence of str
        Keys of the [44] and [46] models: ``"[44] passive"``, ``"[44] semi-active"``,
        ``"[44] smart"`` (constant elements), ``"[46] passive"``, ``"[46] active"``
        (the H2 stand-in).
    unit : {"Hz", "rad/s"}
        The axis the peaks are read on.
    road : {"velocity", "displacement"}
    **changes
        Parameter changes of the model's table (``mu=36.0``, ``ct=0.0``).
    """
    out = []
    for name in models:
        H = road_frequency_response(_MODELS[name](changes), CLAIM_GRID, "travel", road)
        w = resonance_peaks(CLAIM_GRID, H)[0]
        out += list(w / (2.0 * math.pi) if unit == "Hz" else w)
    return tuple(float(x) for x in sorted(out))


def _band_reproducer(models: Sequence[str], hypotheses: Sequence[tuple[str, dict]],
                     note: str) -> Callable:
    def reproduce(pv) -> Reproduction:
        group = pv.key.rsplit("_", 1)[0]
        band = (printed_value(group + "_low").value, printed_value(group + "_high").value)
        side = min if pv.key.endswith("_low") else max

        def peaks(spec):
            spec = dict(spec)
            return resonance_peak_frequencies(spec.pop("models", models), **spec)

        shown = peaks({})
        tried = []
        for reason, spec in hypotheses:
            p = peaks(spec)
            tried.append(Explanation(f"{reason} (peaks {', '.join(f'{x:.3g}' for x in p)})",
                                     side(p), values=p))
        peaks_words = ", ".join(f"{x:.3g}" for x in shown)
        return Reproduction(side(shown), math.nan, tuple(tried),
                            f"{note}; resonance peaks {peaks_words} Hz", admits=band,
                            values=shown)
    return reproduce


_44_PAPER = ("[44] passive", "[44] semi-active", "[44] smart")
_44_PAPER_NOTE = ("peaks of |suspension deflection / road velocity| of the paper's three "
                  "suspensions, Table 5.1; the paper's optimal control law is not given, so "
                  "the semi-active and smart ones have constant elements "
                  "(REPRESENTATIVE_ELEMENTS), Hz")

_44_STATE_SPACE_HYPOTHESES = (
    ("the thesis's rad/s axis (MATLAB bode) read as Hz", {"unit": "rad/s"}),
    ("rad/s read as Hz, road displacement instead of road velocity as input",
     {"unit": "rad/s", "road": "displacement"}),
    ("unsprung mass 36 kg instead of the printed 360 kg", {"mu": 36.0}),
    ("unsprung mass 36 kg and rad/s read as Hz", {"mu": 36.0, "unit": "rad/s"}),
)

_46_PAPER_HYPOTHESES = (
    ("the paper's curves are active: full-state H2 stand-in, ct = 0",
     {"models": ("[46] active",), "ct": 0.0}),
    ("passive without tyre damping (ct = 0), the paper's Figure 4 setting", {"ct": 0.0}),
    ("road displacement instead of road velocity as input", {"road": "displacement"}),
)


def _reproduce_settling(pv) -> Reproduction:
    value = settling_ratio_44({"road": "displacement"}, {"road": "velocity"})
    return Reproduction(value, math.nan, (),
                        "computed for comparison: passive suspension under a road-displacement "
                        "step over a road-velocity step (settling time is set by the slowest "
                        f"pole, whatever the input), 2 % settling on {CLAIM_T[-1]:g} s")


_ABOUT = 10.0 ** 0.5          # "about" a power of ten: half a decade either side


def _reproduce_resonance_45(pv) -> Reproduction:
    values = (resonance_45("C"), resonance_45(None))
    words = (f"highest resonance of |travel / road displacement|: LQR C {values[0]:.4g} rad/s "
             f"(Figure 5.12), eq. 5.17 with Fu = 0 {values[1]:.4g} rad/s (Figure 5.13); '≈' "
             "admits half a decade either side")
    as_power = 10.0 ** (math.log10(pv.value) - 1.0)
    return Reproduction(
        max(values), math.nan,
        (Explanation(f"'10e2' read as 10^2 = {as_power:g} rad/s", max(values), "ten_e2_power",
                     admits=(as_power / _ABOUT, as_power * _ABOUT), values=values),
         Explanation(f"'10e2' read as 10^2 Hz = {2 * math.pi * as_power:.4g} rad/s", max(values),
                     admits=(2 * math.pi * as_power / _ABOUT, 2 * math.pi * as_power * _ABOUT),
                     values=values)),
        words, admits=(pv.value / _ABOUT, pv.value * _ABOUT), values=values)


_RANGE_TOLERANCE = 0.25
_RANGE_NOTE = ("suspension travel for a 1 m road step; tolerance {tol:g} = half the 0.5 tick "
               "spacing implied by the printed range (read off a plot)")


def _reproduce_range_45(edge: int, design: str | None) -> Callable:
    def reproduce(pv) -> Reproduction:
        value = step_range_45(design)[edge]
        explanations = ()
        if design is not None:
            explanations = tuple(
                Explanation(f"LQR {name} closed loop", step_range_45(name)[edge],
                            "lqr_b_range" if name == "B" else None)
                for name in ("B", "A", "D", "E"))
        what = ("eq. 5.17 with Fu = 0 (the thesis's 'state-space approach')" if design is None
                else f"LQR {design} closed loop (the design section 5.2.2 compares)")
        return Reproduction(value, _RANGE_TOLERANCE, explanations,
                            f"{what}, " + _RANGE_NOTE.format(tol=_RANGE_TOLERANCE))
    return reproduce


_REPRODUCERS_QUARTER_CAR: dict[str, Callable] = {
    "section_5_1_5.[44].settling_time_ratio": _reproduce_settling,
    **{f"section_5_1_5.[44].paper_resonance_band_{edge}":
       _band_reproducer(_44_PAPER, (), _44_PAPER_NOTE) for edge in ("low", "high")},
    **{f"section_5_1_5.[44].state_space_resonance_band_{edge}":
       _band_reproducer(("[44] passive",), _44_STATE_SPACE_HYPOTHESES,
                        "peaks of |suspension deflection / road velocity|, eq. 5.7 as printed")
       for edge in ("low", "high")},
    "section_5_2_2.[45].resonance_frequency": _reproduce_resonance_45,
    "section_5_2_2.[45].displacement_min": _reproduce_range_45(0, None),
    "section_5_2_2.[45].displacement_max": _reproduce_range_45(1, None),
    "section_5_2_2.[45].lqr_displacement_min": _reproduce_range_45(0, "C"),
    "section_5_2_2.[45].lqr_displacement_max": _reproduce_range_45(1, "C"),
    **{f"section_5_3_1.[46].paper_resonance_band_{edge}":
       _band_reproducer(("[46] passive",), _46_PAPER_HYPOTHESES,
                        "peaks of |suspension travel / road velocity|, Table 5.3 as printed")
       for edge in ("low", "high")},
    **{f"section_5_3_1.[46].state_space_resonance_band_{edge}":
       _band_reproducer(("[46] passive",), (),
                        "peaks of |suspension travel / road velocity|, Table 5.3 as printed")
       for edge in ("low", "high")},
}


def _fmt_db(x: float) -> str:
    return "unbounded" if math.isinf(x) else f"{x:.4f} dB"


@checked(pv=instance(PrintedValue))
def reproduce_table_cell(pv: PrintedValue) -> Reproduction:
    """Ledger reproducer for one cell of Table 6.1 or 6.2 (see the module docstring)."""
    c = compare_cell(pv)
    grid = matlab_grid()
    kind = "dip" if c.feature == "LG zero" else "peak"
    point = f"{grid} point {c.grid_index}"
    if c.quantity == "frequency":
        explanations = (
            Explanation(f"frequency of the true {kind} of |z22|", c.peak_frequency),
            Explanation(f"plotted {kind} on MATLAB's grid {point} (data tip, 4 digits)", c.grid,
                        "matlab_grid"),
        )
        note = f"exact |{'z' if kind == 'dip' else 'λ'}| of the model"
        return Reproduction(c.exact, c.tolerance, explanations, note=note)
    w_printed = sibling_frequency(pv.key)
    explanations = [
        Explanation(f"model read at the printed {w_printed:g} rad/s", c.at_printed),
        Explanation(f"plotted {kind} on MATLAB's grid {point} (data tip, 4 digits), "
                    "model as printed", c.grid, "matlab_grid"),
    ]
    last = len(HYPOTHESES) - 1
    for i, (h, (_, value)) in enumerate(zip(HYPOTHESES, c.hypotheses)):
        explanations.append(Explanation(f"plotted {kind} on {point} with {h.summary(c.case)}",
                                        value, "table_6_2_model" if i == last else None))
    explanations.sort(key=lambda e: e.hypothesis is None)      # the named ones first
    note = f"true {kind} of the model: {_fmt_db(c.exact)} at {c.peak_frequency:.5f} rad/s"
    return Reproduction(c.exact, c.tolerance, tuple(explanations), note=note)


#: Ledger reproducers: every cell of Tables 6.1 and 6.2.
_REPRODUCERS_CASE_STUDY = {pv.key: reproduce_table_cell
               for prefix in TABLE_PREFIX.values() for pv in printed_values(prefix)}


#: The reproducers of each chapter, in thesis order.
REPRODUCER_SOURCES = (_REPRODUCERS_STABILITY, _REPRODUCERS_METHODOLOGY, _REPRODUCERS_BODE_STATEMENTS,
                      _REPRODUCERS_QUARTER_CAR, _REPRODUCERS_CASE_STUDY)


class RegistryError(RuntimeError):
    """A printed value without a reproducer, or a reproducer without a printed value."""


@checked(
    sources=sequence(instance(Mapping, 'a mapping of ledger keys to reproducers')),
    values=sequence(instance(PrintedValue), nonempty=False),
)
def merge(sources=REPRODUCER_SOURCES, values=PRINTED_VALUES) -> Mapping[str, Callable]:
    """Merge the reproducer tables ``sources`` and check them against ``values``.

    Raises
    ------
    RegistryError
        If two modules register the same key, a printed value has no
        reproducer, or a reproducer's key is not a printed value.
    """
    merged: dict[str, Callable] = {}
    for table in sources:
        for key, fn in table.items():
            if key in merged:
                raise RegistryError(f"printed value {key!r} has two reproducers")
            merged[key] = fn
    keys = [v.key for v in values]
    missing = [k for k in keys if k not in merged]
    unknown = sorted(set(merged) - set(keys))
    if missing:
        raise RegistryError(f"no reproducer is registered for {', '.join(missing)}")
    if unknown:
        raise RegistryError(f"reproducers registered for values the thesis does not print: "
                            f"{', '.join(unknown)}")
    return MappingProxyType(merged)


#: Ledger key -> reproducer, for every printed value.
REPRODUCERS: Mapping[str, Callable] = merge()
