"""The reproducers of every printed value, in one registry.

A reproducer ``f(printed) -> Reproduction`` recomputes one printed value from the model
(:mod:`lg_avc.audit.reproduction`). :data:`REPRODUCERS` maps every key of
:data:`lg_avc.audit.printed.PRINTED_VALUES` to its reproducer; a value without one, or a
reproducer without a value, is an error at import. Table 4.1 has no independent
reproduction (the thesis gives no formula): its rows rest on ``table_4_1_rule``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from types import MappingProxyType

import numpy as np

from lg_avc.assumptions import CHAPTER_4_AXIS, DAMPING_RATIO, INPUT_SCALING
from lg_avc.audit.case_cells import HYPOTHESES, compare_cell, matlab_grid, sibling_frequency
from lg_avc.audit.consequences import eq_4_40_state_eigenvalues, rhp_verdict
from lg_avc.audit.printed import PRINTED_VALUES, PrintedValue, printed_value, printed_values
from lg_avc.audit.reproduction import Explanation, Reproduction
from lg_avc.core.avc import avc_state_space, avc_transfer_matrix, before_avc_state_space, before_avc_transfer_function
from lg_avc.core.frequency import frequency_response, log_grid, printed_resolution
from lg_avc.core.parameters import CASES, TABLE_4_1
from lg_avc.core.resolved import antiresonance_frequencies, resonance_frequencies
from lg_avc.studies.case_study import exact_feature, sampled_feature
from lg_avc.studies.methodology import harmonic_impact_force, table_4_1_rule
from lg_avc.studies.quarter_car import DEFAULT_H2_WEIGHTS, TABLE_5_1, TABLE_5_3, closed_loop_46, h2_design_46, passive_44, passive_46, semi_active_44, smart_44
from lg_avc.studies.road import CLAIM_GRID, CLAIM_T, resonance_45, resonance_peaks, road_frequency_response, road_step_response, settling_time, step_range_45

__all__ = ["REPRODUCERS"]


# --- Chapter III and Table 4.1 ----------------------------------------------------------


def _table_4_1(pv: PrintedValue) -> Reproduction:
    _, case, name = pv.key.split(".")
    p = TABLE_4_1[case.upper()]
    v = table_4_1_rule(p.cycle_time, p.M2)
    explanations = []
    if name == "k2":
        explanations.append(Explanation(
            "k2 = printed k1 + printed k3 (the sum taken after rounding k1 and k3 to the "
            "printed digits)", p.k1 + p.k3, "k2_printed_sum"))
    if name == "c":
        p3 = TABLE_4_1["3BM"]
        explanations += [
            Explanation("c = 2 zeta sqrt(k2 M2) with the printed k2",
                        2 * DAMPING_RATIO.value * math.sqrt(p.k2 * p.M2)),
            Explanation("c scaled from the printed 3BM value as 1/T",
                        p3.c * p3.cycle_time / p.cycle_time),
            Explanation("zeta = 0.02032, the measured value quoted in section 2.8",
                        2 * 0.02032 * math.sqrt(v.k2 * p.M2)),
        ]
    note = ("rule: k1 = 2 (7.1/2.9)/T^2, k3 = 2*4/T^2, k2 = k1 + k3, c = 2 zeta sqrt(k2 M2), "
            f"T = {p.cycle_time:g} s")
    return Reproduction(getattr(v, name), printed_resolution(pv.value), tuple(explanations),
                        note, hypothesis="table_4_1_rule")


def _impact_force(pv: PrintedValue) -> Reproduction:
    peak = harmonic_impact_force(pv.key.split(".")[1].upper())
    return Reproduction(
        peak, printed_resolution(pv.value),
        (Explanation("mean |m_PRA a| over a cycle of the harmonic motion (2/pi of the peak)",
                     2.0 / math.pi * peak),),
        note=("value shown: eq. 3.6 peak for a harmonic PRA motion, m_PRA = 5 kg, 60 mm "
              "travel, at 2 pi/T"))


# --- the stability claims ---------------------------------------------------------------

def _per_case(rows, field: str) -> str:
    return ", ".join(f"{r['case']}: {r[field]}" for r in rows)


def _rhp_real_poles(pv) -> Reproduction:
    rows = rhp_verdict()
    eig = eq_4_40_state_eigenvalues()
    scale = float(np.max(np.abs(eig)))
    eq_4_40 = int(np.sum((np.abs(eig.imag) <= 1e-9 * scale) & (eig.real > 1e-9 * scale)))
    return Reproduction(
        float(max(r["derived_real_rhp"] for r in rows)), 0.0,
        (Explanation("characteristic polynomial coded as printed in eq. 4.8 (constant term "
                     "(k1 + k2)(k2 - k3) - k2^2)",
                     float(max(r["printed_real_rhp"] for r in rows)), "rhp_eq_4_8"),
         Explanation("the modal section's stiffness matrix eq. 4.40, k [[4, -3], [-3, 1]] "
                     "(det -5 k^2), undamped", float(eq_4_40), "rhp_eq_4_40")),
        note=(f"real RHP poles of the derived model ({_per_case(rows, 'derived_real_rhp')}); "
              f"of the printed eq. 4.8 ({_per_case(rows, 'printed_real_rhp')})"))


def _rhp_poles(pv) -> Reproduction:
    rows = rhp_verdict()
    return Reproduction(float(max(r["derived_rhp"] for r in rows)), 0.0,
                        note=f"RHP poles of the derived model ({_per_case(rows, 'derived_rhp')})")


# --- what sections 4.2.5, 4.3.5, 6.1 and 6.2 say about the Bode plots --------------------
# Each statement covers the three driven forces: all three model values must fall in the
# interval the words admit. A level read off a plot is accepted within half of MATLAB's
# 45-degree phase tick; +-180 degrees are the same angle (shown on the printed branch).

_LEVEL_READING = 22.5          # deg
_W0 = CHAPTER_4_AXIS["w_min"]


def _angles(s: np.ndarray, roots: np.ndarray) -> np.ndarray:
    """Sum over ``roots`` of ``angle(s - root)``, deg, for each ``s`` (a column)."""
    if roots.size == 0:
        return np.zeros(s.shape[0])
    d = s - roots.reshape(1, -1)
    return np.degrees(np.arctan2(d.imag, d.real + 0.0)).sum(axis=1)   # -0.0 -> +0.0


def _continuous_phase_deg(sys, omega) -> np.ndarray:
    """Phase of a SISO ``sys`` (deg) followed continuously from ``_W0``: the angles of
    ``j w - z`` less those of ``j w - p`` (an undamped pole passed as a lag of 180 deg)."""
    z, p = np.asarray(sys.zeros(), complex), np.asarray(sys.poles(), complex)
    s = 1j * np.asarray(omega, float).reshape(-1, 1)
    s0 = np.array([[1j * _W0]])
    H0 = frequency_response(sys, [_W0], 0, 0)[0]
    return (math.degrees(np.angle(H0)) + (_angles(s, z) - _angles(s0, z))
            - (_angles(s, p) - _angles(s0, p)))


def _peak_count(sys) -> int:
    """Local maxima of ``|H|`` on the Chapter IV axis merged with every pole's frequencies."""
    p = np.asarray(sys.poles(), complex)
    extra = np.concatenate([np.abs(p.imag), np.abs(p)])
    w = np.concatenate([log_grid(**CHAPTER_4_AXIS.value), extra[extra > 0]])
    w = np.unique(w[(w >= CHAPTER_4_AXIS["w_min"]) & (w <= CHAPTER_4_AXIS["w_max"])])
    mag = np.abs(frequency_response(sys, w, 0, 0))
    return int(np.count_nonzero((mag[1:-1] > mag[:-2]) & (mag[1:-1] > mag[2:])))


#: z22 of each approach: per newton (Figures 4.6-4.8), per unit input (4.11, 4.12, 6.1, 6.2).
_Z22 = {"before": lambda c: before_avc_transfer_function(c, INPUT_SCALING["transfer_function"]),
        "before_ss": lambda c: before_avc_state_space(c, INPUT_SCALING["state_space"]),
        "tf": lambda c: avc_transfer_matrix(c, INPUT_SCALING["transfer_function"])[1, 1],
        "ss": lambda c: avc_state_space(c, INPUT_SCALING["state_space"])[1, 1]}


def _phase(approach: str, where: str) -> Callable:
    def level(sys) -> float:
        if where == "end":
            return float(_continuous_phase_deg(sys, [CHAPTER_4_AXIS["w_max"]])[0])
        w1, w2 = resonance_frequencies(sys)
        (wz,) = antiresonance_frequencies(sys)
        if where == "plateau":
            return float(_continuous_phase_deg(sys, [math.sqrt(w1 * wz)])[0])
        return float(np.max(_continuous_phase_deg(sys, np.geomspace(wz, w2, 2001))))

    def reproduce(pv) -> Reproduction:
        raw = {case: level(_Z22[approach](case)) for case in CASES}
        values = tuple(pv.value + ((v - pv.value + 180.0) % 360.0 - 180.0) for v in raw.values())
        words = ", ".join(f"{c} {v:.1f}" for c, v in raw.items())
        return Reproduction(
            max(values, key=lambda v: abs(v - pv.value)), math.nan,
            note=(f"continuous phase change from {_W0:g} rad/s: {words} deg; shown on the "
                  f"printed branch (±180 deg are the same angle); a level read off a plot, "
                  f"within {_LEVEL_READING:g} deg"),
            admits=(pv.value - _LEVEL_READING, pv.value + _LEVEL_READING), values=values)
    return reproduce


def _count(approach: str) -> Callable:
    def reproduce(pv) -> Reproduction:
        counts = {case: _peak_count(_Z22[approach](case)) for case in CASES}
        worst = max(counts.values(), key=lambda n: abs(n - pv.value))
        return Reproduction(float(worst), 0.0, note="local maxima of |z22|: " + ", ".join(
            f"{c} {n}" for c, n in counts.items()))
    return reproduce


_FEATURES = {"lm": ("6.2", "lm_pole"), "lg": ("6.2", "lg_pole"), "before": ("6.1", "pole")}


def _sign(approach: str, peaks: tuple[str, ...], positive: bool) -> Callable:
    """The sign of the true peaks (refined) and, under ``matlab_grid``, of the plotted ones."""
    def reproduce(pv) -> Reproduction:
        true, plotted = [], []
        for case in CASES:
            sys = _Z22[approach](case)
            for table, feature in (_FEATURES[name] for name in peaks):
                true.append(exact_feature(sys, table, feature).peak.magnitude_db)
                plotted.append(sampled_feature(sys, table, feature, matlab_grid().omega).magnitude_db)
        side = min if positive else max
        unit = "dB re 1 m/N" if approach in ("tf", "before") else "dB re 1 m per unit input"
        shown = ", ".join("unbounded" if math.isinf(v) else f"{v:.2f}" for v in true)
        return Reproduction(
            side(true), math.nan,
            (Explanation(f"peaks as plotted on {matlab_grid()}: "
                         + ", ".join(f"{v:.2f}" for v in plotted), side(plotted), "matlab_grid",
                         values=tuple(plotted)),),
            note=f"true peaks ({', '.join(peaks)}; {', '.join(CASES)}): {shown} {unit}",
            admits=(0.0, math.inf) if positive else (-math.inf, 0.0), values=tuple(true))
    return reproduce


_BODE: dict[str, Callable] = {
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


# --- Chapter V: resonance bands, the settling-time ratio, the [45] resonance and ranges ----
# A band is consistent when every resonance peak of the curves it describes lies in it (both
# edges judged on the same peaks); "≈ 10e2" admits half a decade either side.

_MODELS = {
    "[44] passive": lambda p: passive_44(TABLE_5_1.replace(**p)),
    "[44] semi-active": lambda p: semi_active_44(TABLE_5_1.replace(**p)),
    "[44] smart": lambda p: smart_44(TABLE_5_1.replace(**p)),
    "[46] passive": lambda p: passive_46(TABLE_5_3.replace(**p)),
    "[46] active": lambda p: closed_loop_46(h2_design_46(DEFAULT_H2_WEIGHTS, TABLE_5_3.replace(**p)),
                                            TABLE_5_3.replace(**p)),
}


def _resonance_peaks(models: Sequence[str], unit: str = "Hz", road: str = "velocity",
                     **changes) -> tuple[float, ...]:
    """Every resonance peak of |travel / road input| of the curves (``changes``: their table)."""
    out = []
    for name in models:
        H = road_frequency_response(_MODELS[name](changes), CLAIM_GRID, "travel", road)
        w = resonance_peaks(CLAIM_GRID, H)[0]
        out += list(w / (2.0 * math.pi) if unit == "Hz" else w)
    return tuple(float(x) for x in sorted(out))


def _band(models: Sequence[str], hypotheses: Sequence[tuple[str, dict]], note: str) -> Callable:
    def reproduce(pv) -> Reproduction:
        group = pv.key.rsplit("_", 1)[0]
        band = (printed_value(group + "_low").value, printed_value(group + "_high").value)
        side = min if pv.key.endswith("_low") else max

        def peaks(spec):
            spec = dict(spec)
            return _resonance_peaks(spec.pop("models", models), **spec)

        tried = []
        for reason, spec in hypotheses:
            p = peaks(spec)
            tried.append(Explanation(f"{reason} (peaks {', '.join(f'{x:.3g}' for x in p)})",
                                     side(p), values=p))
        shown = peaks({})
        return Reproduction(side(shown), math.nan, tuple(tried),
                            f"{note}; resonance peaks {', '.join(f'{x:.3g}' for x in shown)} Hz",
                            admits=band, values=shown)
    return reproduce


_44_PAPER_NOTE = ("peaks of |suspension deflection / road velocity| of the paper's three "
                  "suspensions, Table 5.1; the paper's optimal control law is not given, so the "
                  "semi-active and smart ones have constant elements (REPRESENTATIVE_ELEMENTS), Hz")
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
_46_NOTE = "peaks of |suspension travel / road velocity|, Table 5.3 as printed"


def _settling_time_44(road: str) -> float:
    """2 % settling time (s) of the [44] passive suspension deflection, unit road step."""
    return settling_time(road_step_response(passive_44(), CLAIM_T, "travel", road))


def _settling(pv) -> Reproduction:
    value = _settling_time_44("displacement") / _settling_time_44("velocity")
    return Reproduction(value, math.nan, (),
                        "computed for comparison: passive suspension under a road-displacement "
                        "step over a road-velocity step (settling time is set by the slowest "
                        f"pole, whatever the input), 2 % settling on {CLAIM_T[-1]:g} s")


_ABOUT = 10.0 ** 0.5          # "about" a power of ten: half a decade either side


def _resonance_45(pv) -> Reproduction:
    values = (resonance_45("C"), resonance_45(None))
    words = (f"highest resonance of |travel / road displacement|: LQR C {values[0]:.4g} rad/s "
             f"(Figure 5.12), eq. 5.17 with Fu = 0 {values[1]:.4g} rad/s (Figure 5.13); '≈' "
             "admits half a decade either side")
    power = 10.0 ** (math.log10(pv.value) - 1.0)
    hz = 2 * math.pi * power
    return Reproduction(
        max(values), math.nan,
        (Explanation(f"'10e2' read as 10^2 = {power:g} rad/s", max(values), "ten_e2_power",
                     admits=(power / _ABOUT, power * _ABOUT), values=values),
         Explanation(f"'10e2' read as 10^2 Hz = {hz:.4g} rad/s", max(values),
                     admits=(hz / _ABOUT, hz * _ABOUT), values=values)),
        words, admits=(pv.value / _ABOUT, pv.value * _ABOUT), values=values)


_RANGE_TOLERANCE = 0.25       # half the 0.5 tick spacing implied by the printed range


def _range_45(edge: int, design: str | None) -> Callable:
    def reproduce(pv) -> Reproduction:
        explanations = () if design is None else tuple(
            Explanation(f"LQR {name} closed loop", step_range_45(name)[edge],
                        "lqr_b_range" if name == "B" else None) for name in ("B", "A", "D", "E"))
        what = ("eq. 5.17 with Fu = 0 (the thesis's 'state-space approach')" if design is None
                else f"LQR {design} closed loop (the design section 5.2.2 compares)")
        return Reproduction(step_range_45(design)[edge], _RANGE_TOLERANCE, explanations,
                            f"{what}, suspension travel for a 1 m road step; tolerance "
                            f"{_RANGE_TOLERANCE:g} = half the 0.5 tick spacing implied by the "
                            "printed range (read off a plot)")
    return reproduce


_K44, _K45, _K46 = "section_5_1_5.[44].", "section_5_2_2.[45].", "section_5_3_1.[46]."
_BANDS = {
    _K44 + "paper_resonance_band": _band(("[44] passive", "[44] semi-active", "[44] smart"), (),
                                         _44_PAPER_NOTE),
    _K44 + "state_space_resonance_band": _band(
        ("[44] passive",), _44_STATE_SPACE_HYPOTHESES,
        "peaks of |suspension deflection / road velocity|, eq. 5.7 as printed"),
    _K46 + "paper_resonance_band": _band(("[46] passive",), _46_PAPER_HYPOTHESES, _46_NOTE),
    _K46 + "state_space_resonance_band": _band(("[46] passive",), (), _46_NOTE),
}
_CHAPTER_5: dict[str, Callable] = {
    _K44 + "settling_time_ratio": _settling,
    _K45 + "resonance_frequency": _resonance_45,
    **{f"{_K45}{side}displacement_{edge}": _range_45(i, design)
       for side, design in (("", None), ("lqr_", "C")) for i, edge in enumerate(("min", "max"))},
    **{f"{key}_{edge}": fn for key, fn in _BANDS.items() for edge in ("low", "high")},
}


# --- Tables 6.1 and 6.2 -----------------------------------------------------------------

def _table_cell(pv: PrintedValue) -> Reproduction:
    """The exact |pole| or |zero| of a frequency cell, the true extremum of a magnitude cell;
    ``matlab_grid``: the plotted extremum on MATLAB's grid, ``table_6_2_model``: the same
    under the last (cumulative) model hypothesis of case_cells."""
    c = compare_cell(pv)
    kind = "dip" if c.feature == "LG zero" else "peak"
    point = f"{matlab_grid()} point {c.grid_index}"
    grid = f"plotted {kind} on MATLAB's grid {point} (data tip, 4 digits)"
    if c.quantity == "frequency":
        explanations = (Explanation(f"frequency of the true {kind} of |z22|", c.peak_frequency),
                        Explanation(grid, c.grid, "matlab_grid"))
        note = f"exact |{'z' if kind == 'dip' else 'λ'}| of the model"
        return Reproduction(c.exact, c.tolerance, explanations, note=note)
    explanations = [
        Explanation(f"model read at the printed {sibling_frequency(pv.key):g} rad/s", c.at_printed),
        Explanation(f"{grid}, model as printed", c.grid, "matlab_grid"),
    ]
    for i, (h, (_, value)) in enumerate(zip(HYPOTHESES, c.hypotheses)):
        explanations.append(Explanation(f"plotted {kind} on {point} with {h.summary(c.case)}",
                                        value, "table_6_2_model" if i == len(HYPOTHESES) - 1
                                        else None))
    explanations.sort(key=lambda e: e.hypothesis is None)      # the named ones first
    true = "unbounded" if math.isinf(c.exact) else f"{c.exact:.4f} dB"
    note = f"true {kind} of the model: {true} at {c.peak_frequency:.5f} rad/s"
    return Reproduction(c.exact, c.tolerance, tuple(explanations), note=note)


# --- the registry ----------------------------------------------------------------------

def _registry() -> Mapping[str, Callable]:
    tables = (
        {"abstract.all.rhp_real_poles": _rhp_real_poles, "section_4_2_3.all.rhp_poles": _rhp_poles,
         "section_7_3.all.rhp_poles": _rhp_poles},
        {f"table_4_1.{case.lower()}.{name}": _table_4_1 for case in TABLE_4_1
         for name in ("k1", "k2", "k3", "c")},
        {f"section_3_3.{case.lower()}.impact_force": _impact_force for case in TABLE_4_1},
        _BODE, _CHAPTER_5,
        {pv.key: _table_cell for pv in printed_values("table_6_")},
    )
    merged = {k: fn for table in tables for k, fn in table.items()}
    keys = [v.key for v in PRINTED_VALUES]
    if sum(map(len, tables)) != len(merged) or sorted(merged) != sorted(keys):
        raise RuntimeError("every printed value needs exactly one reproducer: "
                           f"{sorted(set(keys) ^ set(merged))}")
    return MappingProxyType(merged)


#: Ledger key -> reproducer, for every printed value.
REPRODUCERS: Mapping[str, Callable] = _registry()
