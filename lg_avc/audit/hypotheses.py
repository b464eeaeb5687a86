"""Every hypothesis the ledger may name: what it says, how it was found, how many choices it
makes, and the alternatives tried against it, each with its computed residual.

A row is *explained* only by a hypothesis of :data:`HYPOTHESIS_REGISTER`. It was *selected
by fitting* when chosen because it matches the values it explains (a grid search, a choice
among variants, the reading that makes a sentence hold), and rests on *independent
evidence* when something else points to it (a printed equation, a sentence of the thesis).
What it explains, and how strong that makes it, is computed by :mod:`lg_avc.audit.ledger`.
"""

from __future__ import annotations

import dataclasses
import functools
import itertools
import math
import numpy as np
from collections.abc import Callable

from lg_avc.audit.case_cells import AS_PRINTED, HYPOTHESES, compare_cell, coupling_variant_misses, fit_damping_matrix, grid_consistency, grid_fit, printed_table_frequencies
from lg_avc.audit.consequences import eq_4_40_state_eigenvalues, rhp_verdict
from lg_avc.audit.printed import printed_value, printed_values
from lg_avc.core.parameters import TABLE_4_1
from lg_avc.core.validation import UnknownNameError, checked, reject, text
from lg_avc.studies.methodology import ParameterRule, table_4_1_rule
from lg_avc.studies.quarter_car import LQR_WEIGHTS
from lg_avc.studies.road import resonance_45, step_range_45

__all__ = ["HYPOTHESIS_REGISTER", "hypothesis"]


@dataclasses.dataclass(frozen=True)
class _Alternative:
    """One alternative tried against a hypothesis, and how far it lands (in words)."""

    name: str
    residual: str


@dataclasses.dataclass(frozen=True)
class _Hypothesis:
    """A stated guess at what the thesis computed or meant.

    ``how_found`` is "independent evidence" or "selected by fitting"; ``discrete_choices``
    (a reading, a variant, a grid) and ``continuous_choices`` (a fitted number) count what
    it chooses; ``fitted_to`` lists the ledger keys it was selected on (what it explains
    beyond them are predictions); ``script`` is its MATLAB / GNU Octave reconstruction;
    ``alternatives()`` and ``chance()`` (the expected number of chance fits of its search,
    where the search is a defined set) are computed on demand.
    """

    id: str
    statement: str
    how_found: str
    evidence: str
    discrete_choices: int
    continuous_choices: int
    fitted_to: tuple[str, ...] = ()
    depends_on: tuple[str, ...] = ()
    script: str = ""
    alternatives: Callable[[], tuple] = dataclasses.field(default=tuple, compare=False, repr=False)
    chance: Callable[[], float] | None = dataclasses.field(default=None, compare=False, repr=False)


def _units(miss: float, unit: float) -> str:
    return f"{miss / unit:.3g} units of the last printed digit"


def _keys(prefix: str, unit: str | None = None) -> tuple[str, ...]:
    return tuple(v.key for v in printed_values(prefix) if unit in (None, v.unit))


@functools.lru_cache(maxsize=None)
def _grid_alternatives() -> tuple[_Alternative, ...]:
    fit = grid_fit()
    cells = printed_table_frequencies()
    out = [_Alternative(
        f"{len(fit.candidates)} grids logspace(a, b, n) searched (whole decades a, b from "
        "10^-3 to 10^4 rad/s, n = 2 to 2000)",
        f"{len(fit.full)} hold all {fit.frequencies.size} distinct printed frequencies "
        f"on their points; {fit.chance:.2g} would by chance")]
    by_count: dict[int, list] = {}
    for g in fit.full:
        by_count.setdefault(grid_consistency(g), []).append(str(g))
    for count in sorted(by_count, reverse=True):
        grids = by_count[count]
        shown = ", ".join(grids[:3]) + (f" and {len(grids) - 3} more" if len(grids) > 3 else "")
        out.append(_Alternative(shown, f"plotted extremum on {count} of the {len(cells)} printed "
                                      "frequency cells"))
    misses = [abs(compare_cell(pv).exact - pv.value) / pv.last_digit for pv in cells]
    out.append(_Alternative("no grid: the exact |pole| and |zero| of the model",
                           f"largest miss {max(misses):.0f} units of the last printed digit"))
    return tuple(out)


@functools.lru_cache(maxsize=None)
def _table_6_2_alternatives() -> tuple[_Alternative, ...]:
    cells = [compare_cell(printed_value(k)) for k in _keys("table_6_2.", "dB")]
    out = [_Alternative(f"{AS_PRINTED.description}, on the grid",
                       f"largest miss {max(abs(c.grid - c.printed) for c in cells):.3g} dB")]
    for i in range(len(HYPOTHESES) - 1):
        miss = max(abs(c.hypotheses[i][1] - c.printed) for c in cells)
        out.append(_Alternative(f"{HYPOTHESES[i].description}, on the grid",
                               f"largest miss {miss:.3g} dB = {_units(miss, 0.01)}"))
    for name, worst in coupling_variant_misses().items():
        miss = max(worst.values())
        out.append(_Alternative(f"k2 = k1 + k3, damping {name}",
                               f"largest miss {miss:.3g} dB = {_units(miss, 0.01)}"))
    fitted = {case: fit_damping_matrix(case)[0] for case in ("3BM", "3BC", "5BM")}
    out.append(_Alternative(
        "k2 = k1 + k3, a free symmetric damping matrix per case (3 continuous choices per "
        "case, 3 equations)",
        "fits exactly with C/c = " + "; ".join(
            f"{case} [[{C[0, 0]:.3f}, {C[0, 1]:.3f}], [., {C[1, 1]:.3f}]]"
            for case, C in fitted.items())))
    return tuple(out)


#: The variants of the Table 4.1 rule searched (every combination): ``k = factor r / T**power``
#: with the mass ratios read either way up, and ``c = 2 zeta sqrt(k2 m)``.
_RULE_SEARCH = {"factor": (1.0, 2.0, 4.0), "power of T": (1, 2),
                "ratios": ("block over moving part", "moving part over block"),
                "mass in c": ("M1", "M2", "M1 + M2")}
_BLOCK_OVER_PART = _RULE_SEARCH["ratios"][0]

#: The distinct printed values the rule matches (3BC repeats 3BM; k2 and the 5BM c break it).
_RULE_TARGETS = ("table_4_1.3bm.k1", "table_4_1.3bm.k3", "table_4_1.5bm.k1", "table_4_1.5bm.k3",
                 "table_4_1.3bm.c")


def _rule_variant(factor: float, power: int, ratios: str, mass: str) -> dict[str, float]:
    rule = ParameterRule(factor=factor)
    if ratios != _BLOCK_OVER_PART:
        rule = rule.replace(lg_block_over_pra=1.0 / rule.lg_block_over_pra,
                            lm_block_over_forcer=1.0 / rule.lm_block_over_forcer)
    out = {}
    for case in ("3BM", "5BM"):
        p = TABLE_4_1[case]
        v = table_4_1_rule(p.cycle_time, p.M2, rule)
        k1, k3 = (k * p.cycle_time ** (2 - power) for k in (v.k1, v.k3))
        m = {"M1": p.M1, "M2": p.M2, "M1 + M2": p.M1 + p.M2}[mass]
        out.update({f"table_4_1.{case.lower()}.k1": k1, f"table_4_1.{case.lower()}.k3": k3,
                    f"table_4_1.{case.lower()}.c": 2.0 * rule.zeta * math.sqrt((k1 + k3) * m)})
    return out


@functools.lru_cache(maxsize=None)
def _rule_search() -> tuple[int, int, float]:
    """The number of variants, how many match every target to its printed digits, and how
    many would by chance if a wrong variant put each value anywhere in the decade around it
    (the product of the rounding windows, in decades)."""
    targets = [printed_value(k) for k in _RULE_TARGETS]
    variants = list(itertools.product(*_RULE_SEARCH.values()))
    fits = sum(all(abs(_rule_variant(*variant)[t.key] - t.value) <= t.last_digit / 2
                   for t in targets) for variant in variants)
    windows = [t.last_digit / (t.value * math.log(10.0)) for t in targets]
    return len(variants), fits, len(variants) * math.prod(windows)


@functools.lru_cache(maxsize=None)
def _rule_alternatives() -> tuple[_Alternative, ...]:
    n, fits, chance = _rule_search()
    out = [_Alternative(f"{n} variants searched (" + "; ".join(
        f"{name}: {', '.join(str(o) for o in options)}" for name, options in _RULE_SEARCH.items())
        + ")", f"{fits} match k1, k3 of 3BM and 5BM and c of 3BM to the printed digits; "
               f"{chance:.2g} would by chance")]
    for variant, words, key in (((1.0, 2, _BLOCK_OVER_PART, "M2"), "factor 1: k = r/T^2", "k1"),
                                ((2.0, 1, _BLOCK_OVER_PART, "M2"), "k = 2 r/T", "k1"),
                                ((2.0, 2, _BLOCK_OVER_PART, "M1"),
                                 "c = 2 zeta sqrt(k2 M1) (the LM mass)", "c")):
        pv = printed_value(f"table_4_1.3bm.{key}")
        value = _rule_variant(*variant)[pv.key]
        out.append(_Alternative(words, f"{key} (3BM) {value:.5g}, "
                                       f"{_units(abs(value - pv.value), pv.last_digit)}"))
    return tuple(out)


@functools.lru_cache(maxsize=None)
def _sum_alternatives() -> tuple[_Alternative, ...]:
    p5 = TABLE_4_1["5BM"]
    k2 = printed_value("table_4_1.5bm.k2")
    rule = table_4_1_rule(p5.cycle_time, p5.M2).k2
    p3 = TABLE_4_1["3BM"]
    return (
        _Alternative("the unrounded rule k1 + k3 (5BM)",
                    f"{rule:.6g} N/m, {_units(abs(rule - k2.value), k2.last_digit)}"),
        _Alternative("the same sum for 3BM and 3BC",
                    f"{p3.k1 + p3.k3:.5g} N/m against the printed {p3.k2:g} "
                    "(the erratum table4_1_k2_3bm)"),
    )


@functools.lru_cache(maxsize=None)
def _rhp_alternatives() -> tuple[_Alternative, ...]:
    rows = rhp_verdict()
    eig = eq_4_40_state_eigenvalues()
    real_rhp = int(np.sum((np.abs(eig.imag) < 1e-12) & (eig.real > 0)))

    def per_case(field):
        return ", ".join(f"{r['case']}: {r[field]}" for r in rows)

    return (
        _Alternative("the derived characteristic polynomial (eq. 4.5)",
                    f"real RHP poles {per_case('derived_real_rhp')}"),
        _Alternative("eq. 4.8 as printed (constant term (k1 + k2)(k2 - k3) - k2^2)",
                    f"real RHP poles {per_case('printed_real_rhp')}"),
        _Alternative("eq. 4.8, printed first line", f"RHP poles {per_case('first_line_rhp')}"),
        _Alternative("eq. 4.40, K = k [[4, -3], [-3, 1]] (det -5 k^2), undamped",
                    f"{real_rhp} real RHP pole for every m, k > 0 "
                    f"(+{eig.real.max():.4f} sqrt(k/m) 1/s)"),
    )


@functools.lru_cache(maxsize=None)
def _ten_e2_alternatives() -> tuple[_Alternative, ...]:
    w = {"LQR C": resonance_45("C"), "plant": resonance_45(None)}
    readings = (("10 x 10^2 = 1000 rad/s, as written", 1000.0),
                ("10^2 Hz", 200.0 * math.pi), ("10^2 rad/s", 100.0))
    return tuple(_Alternative(name, "resonances " + ", ".join(
        f"{k} {abs(math.log10(v / target)):.2f} decades away" for k, v in w.items()))
        for name, target in readings)


@functools.lru_cache(maxsize=None)
def _lqr_alternatives() -> tuple[_Alternative, ...]:
    out = []
    for design in (None, *LQR_WEIGHTS):
        lo, hi = step_range_45(design)
        name = "the plant alone (Fu = 0)" if design is None else f"LQR {design}"
        out.append(_Alternative(name, f"range {lo:.3f} to {hi:.3f}; largest distance from "
                                     f"(-1, 0.5) {max(abs(lo + 1.0), abs(hi - 0.5)):.3f}"))
    return tuple(out)


_RHP_AGAINST = ("against: sections 4.2.3 and 7.3 report no pole in the right half plane, and "
                "the derived model has none for any positive parameters")


#: Every hypothesis the ledger may name, in thesis order of what it explains.
HYPOTHESIS_REGISTER: tuple[_Hypothesis, ...] = (
    _Hypothesis(
        "rhp_eq_4_8", "The abstract's real right-half-plane pole is the positive real root of "
        "eq. 4.8 coded as printed: its constant term (k1 + k2)(k2 - k3) - k2^2 is negative in "
        "every case.", "independent evidence", "the misprinted constant term is established by "
        f"the sympy derivation (erratum eq4_8_constant_term); {_RHP_AGAINST}", 0, 0,
        alternatives=_rhp_alternatives),
    _Hypothesis(
        "rhp_eq_4_40", "The abstract's real right-half-plane pole comes from the modal section's "
        "stiffness matrix eq. 4.40, k [[4, -3], [-3, 1]]: indefinite (det -5 k^2), its undamped "
        "model has one real positive pole for every m, k > 0.", "independent evidence",
        f"eq. 4.40 is printed so (erratum eq4_40_textbook_stiffness); {_RHP_AGAINST}", 0, 0,
        alternatives=_rhp_alternatives),
    _Hypothesis(
        "table_4_1_rule", "Table 4.1 was computed as k1 = 2 r_LM / T^2 and k3 = 2 r_LG / T^2 "
        "with the printed mass ratios read as block over moving part (r_LM = 7.1/2.9, r_LG = 4), "
        "k2 = k1 + k3 and c = 2 zeta sqrt(k2 M2), zeta = 0.02, T = 0.22 s (3BM, 3BC) or 0.14 s "
        "(5BM).", "selected by fitting", "section 4.1.4 names the inputs (mass ratios, damping "
        "ratio, cycle time) but no formula; the factor 2, the power of T, the way the ratios are "
        "read and the mass in c were chosen to match the printed entries; k2 = k1 + k3 is "
        "section 4.1.1's 'in parallel'", 4, 0, fitted_to=_keys("table_4_1."),
        alternatives=_rule_alternatives, chance=lambda: _rule_search()[2]),
    _Hypothesis(
        "k2_printed_sum", "The printed k2 is the sum of k1 and k3 after rounding them to the "
        "printed digits (657.98 = 249.82 + 408.16 for 5BM).", "independent evidence",
        "section 4.1.1: 'k2 is the equivalent spring coefficient of k1 and k3 in parallel'; "
        "against: the printed 3BM and 3BC k2 (266.16) is not the sum (266.46)", 1, 0,
        alternatives=_sum_alternatives),
    _Hypothesis(
        "ten_e2_power", "'≈ 10e2' in section 5.2.2 means about 10^2 rad/s (a power of ten on "
        "MATLAB's rad/s axis), not 10 x 10^2 = 1000 as written.", "selected by fitting",
        "the reading that makes the sentence hold; the axis unit of Figures 5.12 and 5.13 is "
        "not printed", 2, 0, fitted_to=("section_5_2_2.[45].resonance_frequency",),
        alternatives=_ten_e2_alternatives),
    _Hypothesis(
        "lqr_b_range", "The LQR time response whose range section 5.2.2 compares ('from -1 to "
        "0.5') is LQR B (Q = diag[1e8 100 100 100], R = 10), not the LQR C of the frequency "
        "comparison.", "selected by fitting", "chosen among the five printed weightings because "
        "it lands; 'after enhancements are made to the control loop with more constraint' fits "
        "LQR B's larger R, and nothing else names it", 1, 0,
        fitted_to=_keys("section_5_2_2.[45].lqr_"), alternatives=_lqr_alternatives),
    _Hypothesis(
        "matlab_grid", "The thesis's Bode plots were drawn on MATLAB's logspace(0, 2, 200) "
        "rad/s, and Tables 6.1 and 6.2 read off them: each printed number is the plotted "
        "(grid-sampled) extremum nearest the feature, to the 4 digits of a data tip, of the "
        "model as printed (Table 4.1, eq. 4.13, A.6).", "selected by fitting", "found by a "
        "search over logspace grids for one holding the printed frequencies; MATLAB's bode "
        "picks its own grid when none is given", 3, 0,
        fitted_to=tuple(v.key for v in printed_table_frequencies()),
        script="matlab/matlab_grid.m", alternatives=_grid_alternatives,
        chance=lambda: float(grid_fit().chance)),
    _Hypothesis(
        "table_6_2_model", "The after-AVC model behind Table 6.2 had k2 = k1 + k3 (266.46 N/m "
        "for 3BM and 3BC), no c z1'/M2 term in the LG row of A (eq. 4.13), and c = 2(0.02) "
        "sqrt(k2 M2) to 3 digits (5.13 N s/m for 5BM, where 5.113 is printed), read on MATLAB's "
        "grid.", "selected by fitting", "chosen among damping variants and parameter readings "
        "by the printed Table 6.2 magnitudes; k2 = k1 + k3 is section 4.1.1's 'in parallel', "
        "the c rule that of Table 4.1", 3, 0, fitted_to=_keys("table_6_2.", "dB"),
        depends_on=("matlab_grid",), script="matlab/table_6_2_model.m",
        alternatives=_table_6_2_alternatives),
)


_IDS = tuple(h.id for h in HYPOTHESIS_REGISTER)


@checked(hypothesis_id=text())
def hypothesis(hypothesis_id: str) -> _Hypothesis:
    """The registered hypothesis with this id (an unknown id raises, listing the known ones)."""
    for h in HYPOTHESIS_REGISTER:
        if h.id == hypothesis_id:
            return h
    reject("hypothesis", "hypothesis_id", "the id of a registered hypothesis (known: "
           f"{', '.join(_IDS)})", hypothesis_id, UnknownNameError)
