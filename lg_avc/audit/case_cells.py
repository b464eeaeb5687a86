"""Every printed cell of Tables 6.1 and 6.2 against the model, and the hypotheses that
explain them.

The MATLAB-grid hypothesis: every printed frequency lies on one ``logspace(a, b, n)``
grid (:func:`grid_fit`, :func:`matlab_grid`). The model hypotheses: a
:class:`ModelHypothesis` applies stated corrections to Table 4.1 and eq. 4.13
(``k2 = k1 + k3``, one damping coupling term left out of ``A``, ``c`` by the rule);
:data:`HYPOTHESES` lists them cumulatively, in the order tried. Each cell is recomputed
(a) as the exact frequency from the roots, (b) as the magnitude at the printed
frequency, (c) as the true extremum, and as the plot on the grid shows it, for the model
as printed and under each hypothesis. Also Appendix A: the printed modal form of the LG
before AVC (eq. A.8-A.12).
"""

from __future__ import annotations

import control as ct
import dataclasses
import functools
import math
import numpy as np
import scipy.optimize

from lg_avc.assumptions import DAMPING_RATIO, TABLE_TOLERANCE
from lg_avc.audit.printed import PRINTED_VALUES, PrintedValue, printed_value, printed_values
from lg_avc.core.avc import avc_state_space, before_avc_state_space, force_matrix
from lg_avc.core.frequency import frequency_response, magnitude_db, round_significant, significant_half_unit
from lg_avc.core.logspace import LogspaceGrid, fit_logspace
from lg_avc.core.parameters import AVCParameters, CASES, CASE_RULE, get_case
from lg_avc.core.validation import ParameterError, ParameterSet, Rule, checked, choice, param, reject, text
from lg_avc.studies.case_study import FEATURES, check_feature, check_table, exact_feature, sampled_feature
from lg_avc.studies.methodology import rule_damping_rate

__all__ = ["table_tolerance", "printed_table_frequencies", "grid_fit", "matlab_grid",
           "ModelHypothesis", "AS_PRINTED", "HYPOTHESES", "lg_system", "feature_values",
           "sibling_frequency", "compare_cell", "grid_consistency", "fit_damping_matrix",
           "coupling_variant_misses", "thesis_before_avc_modal_state_space"]


#: Significant digits of every cell of Tables 6.1 and 6.2 (2.583, 10.84, -1.144, ...).
_TABLE_DIGITS = TABLE_TOLERANCE.value

#: The ``logspace(a, b, n)`` candidates searched: whole decades from 1e-3 to 1e4 rad/s,
#: 2 to 2000 points.
_GRID_SEARCH = {"a_values": range(-3, 2), "b_values": range(0, 5), "n_values": range(2, 2001)}


def table_tolerance(printed: float) -> float:
    """Half a unit in the fourth significant digit of a printed cell: a computed value within
    this rounds to the printed one (the tolerance of every Table 6.1 / 6.2 ledger row)."""
    return significant_half_unit(printed, _TABLE_DIGITS)


def printed_table_frequencies(values=PRINTED_VALUES) -> tuple[PrintedValue, ...]:
    """Every frequency cell (rad/s) of Tables 6.1 and 6.2."""
    return tuple(v for v in printed_values("table_6_", values) if v.unit == "rad/s")


@functools.lru_cache(maxsize=None)
def grid_fit():
    """Search whole-decade ``logspace`` grids of up to 2000 points for one that holds every
    printed frequency of Tables 6.1 and 6.2 to its four digits."""
    return fit_logspace([v.value for v in printed_table_frequencies()], _TABLE_DIGITS,
                        **_GRID_SEARCH)


def matlab_grid() -> LogspaceGrid:
    """The grid of the hypothesis: the best candidate of :func:`grid_fit`.

    Raises ``RuntimeError`` if no candidate explains every printed frequency.
    """
    fit = grid_fit()
    if fit.best is None or int(fit.explained.max()) != fit.frequencies.size:
        raise RuntimeError("no logspace grid of GRID_SEARCH explains every printed frequency")
    return fit.best


def _flag(value) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError
    return bool(value)


_FLAG = Rule("True or False", _flag)


@dataclasses.dataclass(frozen=True)
class ModelHypothesis(ParameterSet):
    """A stated guess at what the author simulated, applied to Table 4.1.

    Attributes
    ----------
    name, description : str
        Short identifier; one line for the ledger.
    k2_parallel : bool
        ``k2 = k1 + k3`` (section 4.1.1: "k1 and k3 in parallel"; holds for the printed 5BM
        row, not for 3BM/3BC, where 266.16 is printed and k1 + k3 = 266.46).
    dropped_coupling : {None, "lg", "lm"}
        Leave one damping coupling term out of the state matrix: ``"lg"`` drops
        ``+c z1'/M2`` from the LG row (``A[3, 1]`` of eq. 4.13), ``"lm"`` drops ``+c z2'/M1``
        from the LM row (``A[1, 3]``). Both give the same ``z22``.
    c_rule : bool
        ``c = 2 zeta sqrt(k2 M2)`` to 3 digits (applied after ``k2_parallel``).
    """

    name: str = param(text())
    description: str = param(text())
    k2_parallel: bool = param(_FLAG, False)
    dropped_coupling: str | None = param(choice((None, "lg", "lm")), None)
    c_rule: bool = param(_FLAG, False)

    def parameters(self, p: AVCParameters | str) -> AVCParameters:
        """Table 4.1 parameters as the hypothesis reads them."""
        p = get_case(p)
        if self.k2_parallel:
            p = p.replace(k2=p.k1 + p.k3)
        if self.c_rule:  # our reading of the Table 4.1 footnote "zeta = 2 %"
            c = rule_damping_rate(p.k2, p.M2, DAMPING_RATIO.value)
            p = p.replace(c=round_significant(c, 3))
        return p

    def after_avc(self, p: AVCParameters | str) -> ct.StateSpace:
        """State space of eq. 4.13-4.17 under the hypothesis (thesis input scaling), its
        damping matrix eq. 4.5 with a term dropped."""
        p = self.parameters(p)
        C = p.c * np.array([[1.0, -1.0], [-1.0, 1.0]])
        if self.dropped_coupling is not None:
            C[(1, 0) if self.dropped_coupling == "lg" else (0, 1)] = 0.0
        return avc_state_space(p, damping=C)

    def summary(self, p: AVCParameters | str) -> str:
        """The hypothesis applied to one case, in a few words with its numbers."""
        q = self.parameters(p)
        parts = []
        if self.k2_parallel:
            parts.append(f"k2 = k1 + k3 = {q.k2:.2f} N/m")
        if self.dropped_coupling == "lg":
            parts.append("c z1'/M2 missing from A")
        elif self.dropped_coupling == "lm":
            parts.append("c z2'/M1 missing from A")
        if self.c_rule:
            parts.append(f"c = {q.c:g} N s/m (2({DAMPING_RATIO.value:g})sqrt(k2 M2), 3 digits)")
        return ", ".join(parts) if parts else self.description


#: The model exactly as printed (Table 4.1, eq. 4.13).
AS_PRINTED = ModelHypothesis("as printed", "Table 4.1 and eq. 4.13 as printed")

#: Cumulative hypotheses for the after-AVC magnitudes, in the order tried.
HYPOTHESES: tuple[ModelHypothesis, ...] = (
    ModelHypothesis("k2 = k1 + k3", "Table 4.1's k2 read as k1 + k3", k2_parallel=True),
    ModelHypothesis("+ c z1' dropped", "k2 = k1 + k3 and the c z1'/M2 term missing from the "
                    "LG row of A (eq. 4.13)", k2_parallel=True, dropped_coupling="lg"),
    ModelHypothesis("+ c rule", f"k2 = k1 + k3, c z1'/M2 missing, and c = "
                    f"2({DAMPING_RATIO.value:g})sqrt(k2 M2) to 3 digits",
                    k2_parallel=True, dropped_coupling="lg", c_rule=True),
)


def lg_system(table: str, case: AVCParameters | str,
              hypothesis: ModelHypothesis = AS_PRINTED) -> ct.StateSpace:
    """The LG response of a table as a SISO system, thesis input scaling: ``"6.1"``, ``z2``
    per unit ``F2`` before AVC (eq. A.6, A.7); ``"6.2"``, ``z22`` after AVC (eq. 4.13-4.17)."""
    check_table(table)
    return _lg_system(table, get_case(case), hypothesis)


@functools.lru_cache(maxsize=None)
def _lg_system(table: str, p: AVCParameters, hypothesis: ModelHypothesis) -> ct.StateSpace:
    if table == "6.1":
        return before_avc_state_space(hypothesis.parameters(p))
    return hypothesis.after_avc(p)[1, 1]


@dataclasses.dataclass(frozen=True)
class _FeatureValues:
    """One feature of one table for one case and hypothesis: the exact ``frequency``
    (rad/s) and ``damping_ratio`` of its root, the true extremum ``peak`` of ``|z22|`` in
    the feature's band, and the extremum ``sampled`` among the points of ``grid``."""

    frequency: float
    damping_ratio: float
    peak: object
    sampled: object
    grid: LogspaceGrid


@functools.lru_cache(maxsize=None)
def _feature_values(table: str, case: AVCParameters, feature: str,
                    hypothesis: ModelHypothesis, grid: LogspaceGrid) -> _FeatureValues:
    sys = lg_system(table, case, hypothesis)
    exact = _exact(table, case, feature, hypothesis)
    return _FeatureValues(exact.frequency, exact.damping_ratio, exact.peak,
                          sampled_feature(sys, table, feature, grid.omega), grid)


@functools.lru_cache(maxsize=None)
def _exact(table: str, case: AVCParameters, feature: str, hypothesis: ModelHypothesis):
    return exact_feature(lg_system(table, case, hypothesis), table, feature)


@checked(table=choice(tuple(FEATURES)), case=CASE_RULE)
def feature_values(table: str, case: AVCParameters | str, feature: str,
                   hypothesis: ModelHypothesis = AS_PRINTED,
                   grid: LogspaceGrid | None = None) -> _FeatureValues:
    """Exact, true-extremum and grid-sampled values of a feature (a key of
    ``FEATURES[table]``) of Table ``table`` ("6.1", "6.2") on ``grid`` (default
    :func:`matlab_grid`)."""
    check_feature(table, feature)
    return _feature_values(table, case, feature, hypothesis,
                           matlab_grid() if grid is None else grid)


def _parse_cell_key(key: str) -> tuple[str, str, str, str]:
    """``table_6_2.3bm.lg_zero_magnitude`` -> ("6.2", "3BM", "lg_zero", "magnitude")."""
    try:
        prefix, case, rest = key.split(".")
        table = {"table_6_1": "6.1", "table_6_2": "6.2"}[prefix]
        feature, quantity = rest.rsplit("_", 1)
        case = case.upper()
        check_feature(table, feature)
        if case not in CASES or quantity not in ("frequency", "magnitude"):
            raise ValueError
    except (ValueError, KeyError, ParameterError):
        reject("compare_cell", "pv", "a printed value of a Table 6.1/6.2 cell key such as "
               "'table_6_2.3bm.lg_zero_magnitude'", key)
    return table, case, feature, quantity


@dataclasses.dataclass(frozen=True)
class _CellComparison:
    """One printed cell of Table 6.1 or 6.2 against the model.

    ``exact`` is (a) the frequency from the roots (frequency cells) or (c) the true extremum
    in dB (magnitude cells; ``inf`` for an undamped peak), at ``peak_frequency`` (rad/s);
    ``at_printed`` (b) the model's dB at the printed frequency (NaN for frequency cells);
    ``grid`` the sampled extremum on :func:`matlab_grid` (model as printed) at
    ``grid_index``; ``hypotheses`` (name, sampled dB) under each of :data:`HYPOTHESES`
    (Table 6.2 magnitude cells only); ``tolerance`` :func:`table_tolerance` of the printed.
    """

    key: str
    table: str
    case: str
    feature: str
    quantity: str
    unit: str
    printed: float
    exact: float
    peak_frequency: float
    at_printed: float
    grid: float
    grid_index: int
    hypotheses: tuple[tuple[str, float], ...]
    tolerance: float


def sibling_frequency(key: str) -> float:
    """The printed frequency of the cell whose magnitude has this key."""
    return printed_value(key.rsplit("_", 1)[0] + "_frequency").value


def compare_cell(pv: PrintedValue) -> _CellComparison:
    """Recompute one printed cell (a), (b), (c), on the grid and under the hypotheses."""
    table, case, feature, quantity = _parse_cell_key(pv.key)
    base = feature_values(table, case, feature)
    if quantity == "frequency":
        exact, at_printed, grid, hyps = base.frequency, math.nan, base.sampled.frequency, ()
    else:
        exact, grid = base.peak.magnitude_db, base.sampled.magnitude_db
        w = sibling_frequency(pv.key)
        at_printed = float(magnitude_db(frequency_response(lg_system(table, case), [w], 0, 0))[0])
        hyps = () if table == "6.1" else tuple(
            (h.name, feature_values(table, case, feature, h, matlab_grid()).sampled.magnitude_db)
            for h in HYPOTHESES)
    return _CellComparison(pv.key, table, case, FEATURES[table][feature][1], quantity, pv.unit,
                           pv.value, exact, base.peak.frequency, at_printed, grid,
                           base.sampled.index, hyps, table_tolerance(pv.value))


def grid_consistency(grid: LogspaceGrid, values=PRINTED_VALUES) -> int:
    """How many printed frequency cells equal the model's sampled extremum on ``grid``.

    Lying on the lattice is necessary; a grid explains a cell only if the plotted peak or
    dip of the model (as printed) falls on that very point. Finer grids that contain the
    lattice fail this test.
    """
    count = 0
    for pv in printed_table_frequencies(values):
        table, case, feature, _ = _parse_cell_key(pv.key)
        w = feature_values(table, case, feature, AS_PRINTED, grid).sampled.frequency
        count += abs(w - pv.value) <= table_tolerance(pv.value) * (1 + 1e-9)
    return count


def _printed_6_2(case: str, values=PRINTED_VALUES) -> np.ndarray:
    return np.array([printed_value(f"table_6_2.{case.lower()}.{f}_magnitude", values).value
                     for f in FEATURES["6.2"]])


def fit_damping_matrix(case: str, hypothesis: ModelHypothesis = HYPOTHESES[0],
                       values=PRINTED_VALUES) -> tuple[np.ndarray, np.ndarray]:
    """Least-squares symmetric damping matrix that reproduces a case's Table 6.2 magnitudes.

    The three printed magnitudes are matched at the grid points where the model's plotted
    extrema fall, with the stiffnesses of ``hypothesis`` and a free symmetric ``C``, from
    the printed ``c [[1, -1], [-1, 1]]``: three equations, three unknowns, evidence about
    *which* damping the author's model had (used nowhere else).

    Returns
    -------
    C : ndarray, shape (2, 2)
        The fitted damping matrix divided by the case's ``c``.
    residual : ndarray, shape (3,)
        Fitted minus printed, dB.
    """
    p = hypothesis.parameters(case)
    idx = [feature_values("6.2", case, f).sampled.index for f in FEATURES["6.2"]]
    omega = matlab_grid().omega[idx]
    target = _printed_6_2(case, values)

    def residual(x):
        C = np.array([[x[0], x[1]], [x[1], x[2]]])
        sys = avc_state_space(p, damping=C, name="fit")
        return magnitude_db(frequency_response(sys, omega, "z2", "F2")) - target

    sol = scipy.optimize.least_squares(residual, [p.c, -p.c, p.c], x_scale=p.c, xtol=1e-12,
                                       ftol=1e-12, gtol=1e-12)
    x = sol.x / p.c
    return np.array([[x[0], x[1]], [x[1], x[2]]]), residual(sol.x)


#: Damping-coupling variants of :func:`coupling_variant_misses`: name -> (C / c, c by the rule).
_COUPLING_VARIANTS = {
    "eq. 4.5 (full coupling)": (((1.0, -1.0), (-1.0, 1.0)), False),
    "half coupling, symmetric": (((1.0, -0.5), (-0.5, 1.0)), False),
    "c z1'/M2 missing (LG row)": (((1.0, -1.0), (0.0, 1.0)), False),
    "c z2'/M1 missing (LM row)": (((1.0, 0.0), (-1.0, 1.0)), False),
    "c z1'/M2 missing, c rule": (((1.0, -1.0), (0.0, 1.0)), True),
    "half coupling, c rule": (((1.0, -0.5), (-0.5, 1.0)), True),
}


def coupling_variant_misses(values=PRINTED_VALUES) -> dict[str, dict[str, float]]:
    """Largest |sampled - printed| (dB) of the Table 6.2 magnitudes per damping variant
    (all with ``k2 = k1 + k3``; "c rule": ``c = 2 zeta sqrt(k2 M2)`` to 3 digits), on
    :func:`matlab_grid`: variant -> case -> the worst of the case's three cells."""
    omega = matlab_grid().omega
    out = {}
    for name, (shape, rule) in _COUPLING_VARIANTS.items():
        worst = {}
        for case in ("3BM", "3BC", "5BM"):
            p = ModelHypothesis("v", "v", k2_parallel=True, c_rule=rule).parameters(case)
            sys = avc_state_space(p, damping=p.c * np.array(shape), name="variant")[1, 1]
            got = [sampled_feature(sys, "6.2", f, omega).magnitude_db for f in FEATURES["6.2"]]
            worst[case] = float(np.max(np.abs(np.array(got) - _printed_6_2(case, values))))
        out[name] = worst
    return out


def thesis_before_avc_modal_state_space(p: AVCParameters | str,
                                        input_scaling: str = "thesis") -> ct.StateSpace:
    """Eq. A.8-A.12 as printed: ``x_p'' = -F_p2``, output ``y_p = x_p``, ``F_p2 = F2/sqrt(M2)``.

    No stiffness (``k3`` is gone: a rigid-body mode, like eq. 4.42a), a flipped sign and an
    output in principal, not physical, coordinates.
    """
    p = get_case(p)
    F_p2 = force_matrix(p, input_scaling)[1, 1] / math.sqrt(p.M2)
    return ct.ss([[0.0, 1.0], [0.0, 0.0]], [[0.0], [-F_p2]], [[1.0, 0.0]], [[0.0]],
                 inputs=["F2"], outputs=["y_p"], states=["x_p", "x_p_dot"], name="thesis_eq_a11")
