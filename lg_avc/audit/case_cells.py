"""The MATLAB-grid hypothesis: every printed frequency of Tables 6.1 and 6.2 lies
on one ``logspace(a, b, n)`` grid.

:func:`grid_fit` searches :data:`GRID_SEARCH` (whole-decade ends, up to 2000
points) for grids holding every printed frequency to its four printed digits;
:func:`matlab_grid` is the grid of the hypothesis.

Hypotheses about the model the thesis simulated for Table 6.2.

A :class:`ModelHypothesis` applies stated corrections to Table 4.1 and
eq. 4.13 (``k2 = k1 + k3``, one damping coupling term left out of ``A``, ``c``
by the rule); :data:`HYPOTHESES` lists them cumulatively, in the order tried.
:func:`lg_system` gives the LG response of a table under a hypothesis.

Every printed cell of Tables 6.1 and 6.2 against the model.

Each cell is recomputed three ways: (a) the exact frequency from the roots,
(b) the model's magnitude at the printed (rounded) frequency, (c) the true
peak or dip; and as the plot on MATLAB's grid shows it, for the model as
printed and under each hypothesis of :mod:`lg_avc.audit.case_study.hypotheses`.
Also here: the grid points of the printed frequencies, the consistency test
of a candidate grid, and the damping-matrix evidence behind the hypotheses.

Appendix A checked: the printed modal form of the LG before AVC (eq. A.8-A.12)
against the transfer function, the state space and the modal form built properly.
"""

from __future__ import annotations

import control as ct
import dataclasses
import functools
import math
import numpy as np
import scipy.linalg
import scipy.optimize

from lg_avc.assumptions import DAMPING_RATIO, TABLE_TOLERANCE
from lg_avc.audit.printed import PRINTED_VALUES, PrintedValue, printed_value, printed_values
from lg_avc.core.avc import INPUT_SCALINGS, avc_state_space, before_avc_state_space, before_avc_transfer_function, force_matrix
from lg_avc.core.frequency import frequency_response, magnitude_db, round_significant, significant_half_unit
from lg_avc.core.logspace import LogspaceFit, LogspaceGrid, fit_logspace
from lg_avc.core.parameters import AVCParameters, CASES, CASE_RULE, get_case
from lg_avc.core.resolved import Extremum
from lg_avc.core.validation import FINITE, GRID_RULE, NONNEGATIVE, POSITIVE, ParameterError, ParameterSet, checked, choice, flag, instance, integer, optional, param, reject, sequence, text
from lg_avc.studies.case_study import FEATURES, TABLES, before_avc_modal_state_space, check_feature, check_table, exact_feature, sampled_feature
from lg_avc.studies.methodology import rule_damping_rate

__all__ = ["TABLE_DIGITS", "GRID_SEARCH", "table_tolerance", "printed_table_frequencies", "grid_fit", "matlab_grid", "TABLE_PREFIX", "damping_rule", "ModelHypothesis", "AS_PRINTED", "HYPOTHESES", "lg_system", "FeatureValues", "feature_values", "parse_cell_key", "CellComparison", "sibling_frequency", "compare_cell", "comparisons", "paired_comparisons", "printed_points", "GridPoint", "grid_points", "grid_consistency", "fit_damping_matrix", "COUPLING_VARIANTS", "coupling_variant_misses", "thesis_before_avc_modal_state_space", "AppendixAForm", "appendix_a_checks"]


#: Significant digits of every cell of Tables 6.1 and 6.2 (2.583, 6.080,
#: 10.84, -1.144, ...): the default precision of a MATLAB data tip.
TABLE_DIGITS = TABLE_TOLERANCE.value


#: The ``logspace(a, b, n)`` candidates searched by :func:`grid_fit`: whole
#: decades from 1e-3 to 1e4 rad/s, 2 to 2000 points.
GRID_SEARCH = {"a_values": range(-3, 2), "b_values": range(0, 5), "n_values": range(2, 2001)}


#: Ledger-key prefix of each table's printed cells.
TABLE_PREFIX = {"6.1": "table_6_1.", "6.2": "table_6_2."}


@checked(printed=FINITE)
def table_tolerance(printed: float) -> float:
    """Half a unit in the fourth significant digit of a printed cell.

    A computed value within this of the printed one rounds to it: the
    tolerance of every Table 6.1 / 6.2 row of the ledger.
    """
    return significant_half_unit(printed, TABLE_DIGITS)


@checked(values=sequence(instance(PrintedValue), nonempty=False))
def printed_table_frequencies(values=PRINTED_VALUES) -> tuple[PrintedValue, ...]:
    """Every frequency cell (rad/s) of Tables 6.1 and 6.2."""
    return tuple(v for prefix in TABLE_PREFIX.values() for v in printed_values(prefix, values)
                 if v.unit == "rad/s")


@functools.lru_cache(maxsize=None)
def grid_fit() -> LogspaceFit:
    """Search :data:`GRID_SEARCH` for a ``logspace`` grid holding every printed frequency.

    Uses the distinct frequencies of Tables 6.1 and 6.2 as printed.
    """
    return fit_logspace([v.value for v in printed_table_frequencies()], TABLE_DIGITS,
                        **GRID_SEARCH)


def matlab_grid() -> LogspaceGrid:
    """The grid of the hypothesis: the best candidate of :func:`grid_fit`.

    Raises
    ------
    RuntimeError
        If no candidate explains every printed frequency (then there is no
        single-grid explanation to state).
    """
    fit = grid_fit()
    if fit.best is None or int(fit.explained.max()) != fit.frequencies.size:
        raise RuntimeError("no logspace grid of GRID_SEARCH explains every printed frequency")
    return fit.best


#: Damping ratio of the parameter rule (Table 4.1 footnote: "zeta = 2 %").


@checked(p=CASE_RULE, zeta=POSITIVE, digits=integer(ge=1, le=17))
def damping_rule(p: AVCParameters | str, zeta: float = DAMPING_RATIO.value, digits: int = 3) -> float:
    """``c = 2 zeta sqrt(k2 M2)`` rounded to ``digits`` significant digits, N s/m.

    Our reading of the Table 4.1 footnote ("zeta = 2 %"); it gives the
    printed 3.26 N s/m for 3BM and 3BC (with ``k2 = k1 + k3``) and 5.13 N s/m
    for 5BM, where 5.113 is printed.
    """
    p = get_case(p)
    return round_significant(rule_damping_rate(p.k2, p.M2, zeta), digits)


_COUPLINGS = (None, "lg", "lm")


@dataclasses.dataclass(frozen=True)
class ModelHypothesis(ParameterSet):
    """A stated guess at what the author simulated, applied to Table 4.1.

    Attributes
    ----------
    name : str
        Short identifier.
    description : str
        One line for the ledger.
    k2_parallel : bool
        Use ``k2 = k1 + k3`` (section 4.1.1: "k2 is the equivalent spring
        coefficient of k1 and k3 in parallel"; holds for the printed 5BM row,
        not for 3BM/3BC where 266.16 is printed and k1 + k3 = 266.46).
    dropped_coupling : {None, "lg", "lm"}
        Leave one damping coupling term out of the state matrix: ``"lg"``
        drops ``+c z1'/M2`` from the LG row (``A[3, 1]`` of eq. 4.13),
        ``"lm"`` drops ``+c z2'/M1`` from the LM row (``A[1, 3]``). Both give
        the same ``z22`` (its numerator does not contain them and the
        determinant only their product, ``c^2 s^2``, and the sum
        ``c k2 s``).
    c_rule : bool
        Replace ``c`` by :func:`damping_rule` (applied after ``k2_parallel``).
    """

    name: str = param(text())
    description: str = param(text())
    k2_parallel: bool = param(flag(), False)
    dropped_coupling: str | None = param(choice(_COUPLINGS), None)
    c_rule: bool = param(flag(), False)

    @checked(p=CASE_RULE)
    def parameters(self, p: AVCParameters | str) -> AVCParameters:
        """Table 4.1 parameters as the hypothesis reads them."""
        p = get_case(p)
        if self.k2_parallel:
            p = p.replace(k2=p.k1 + p.k3)
        if self.c_rule:
            p = p.replace(c=damping_rule(p))
        return p

    @checked(p=CASE_RULE)
    def damping_matrix(self, p: AVCParameters | str) -> np.ndarray:
        """The damping matrix the hypothesis simulates (eq. 4.5 with a term dropped)."""
        p = self.parameters(p)
        C = p.c * np.array([[1.0, -1.0], [-1.0, 1.0]])
        if self.dropped_coupling == "lg":
            C[1, 0] = 0.0
        elif self.dropped_coupling == "lm":
            C[0, 1] = 0.0
        return C

    @checked(p=CASE_RULE)
    def after_avc(self, p: AVCParameters | str) -> ct.StateSpace:
        """State space of eq. 4.13-4.17 under the hypothesis (thesis input scaling)."""
        p = self.parameters(p)
        return avc_state_space(p, damping=self.damping_matrix(p))

    @checked(p=CASE_RULE)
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

    @checked(p=CASE_RULE)
    def before_avc(self, p: AVCParameters | str) -> ct.StateSpace:
        """Appendix A state space (eq. A.6, A.7) under the hypothesis."""
        return before_avc_state_space(self.parameters(p))


#: The model exactly as printed (Table 4.1, eq. 4.13).
AS_PRINTED = ModelHypothesis("as printed", "Table 4.1 and eq. 4.13 as printed")


#: Cumulative hypotheses for the after-AVC magnitudes, in the order tried.
HYPOTHESES: tuple[ModelHypothesis, ...] = (
    ModelHypothesis("k2 = k1 + k3", "Table 4.1's k2 read as k1 + k3", k2_parallel=True),
    ModelHypothesis("+ c z1' dropped", "k2 = k1 + k3 and the c z1'/M2 term missing from the "
                    "LG row of A (eq. 4.13)", k2_parallel=True, dropped_coupling="lg"),
    ModelHypothesis("+ c rule", f"k2 = k1 + k3, c z1'/M2 missing, and c = 2({DAMPING_RATIO.value:g})sqrt(k2 M2) "
                    "to 3 digits", k2_parallel=True, dropped_coupling="lg", c_rule=True),
)


@checked(table=choice(TABLES), case=CASE_RULE, hypothesis=instance(ModelHypothesis))
def lg_system(table: str, case: AVCParameters | str,
              hypothesis: ModelHypothesis = AS_PRINTED) -> ct.StateSpace:
    """The LG response of a table as a SISO system, thesis input scaling.

    ``"6.1"``: ``z2`` per unit ``F2`` before AVC (eq. A.6, A.7);
    ``"6.2"``: ``z22`` after AVC (eq. 4.13-4.17, output ``z2``, input ``F2``).
    """
    check_table(table)
    return _lg_system(table, get_case(case), hypothesis)


@functools.lru_cache(maxsize=None)
def _lg_system(table: str, p: AVCParameters, hypothesis: ModelHypothesis) -> ct.StateSpace:
    if table == "6.1":
        return hypothesis.before_avc(p)
    return hypothesis.after_avc(p)[1, 1]


#: Printed values (a sequence of PrintedValue).
_VALUES = sequence(instance(PrintedValue), nonempty=False)


@dataclasses.dataclass(frozen=True)
class FeatureValues:
    """One feature of one table for one case and hypothesis.

    Attributes
    ----------
    frequency : float
        Exact frequency from the roots, ``|lambda|`` or ``|z|``, rad/s.
    damping_ratio : float
        ``-Re/|.|`` of that root.
    peak : Extremum
        True extremum of ``|z22|`` in the feature's band (refined).
    sampled : Extremum
        Extremum among the points of ``grid`` in the band (what the plot shows).
    grid : LogspaceGrid
    """

    frequency: float
    damping_ratio: float
    peak: Extremum
    sampled: Extremum
    grid: LogspaceGrid


@functools.lru_cache(maxsize=None)
def _feature_values(table: str, case: AVCParameters, feature: str,
                    hypothesis: ModelHypothesis, grid: LogspaceGrid) -> FeatureValues:
    sys = lg_system(table, case, hypothesis)
    exact = _exact(table, case, feature, hypothesis)
    return FeatureValues(exact.frequency, exact.damping_ratio, exact.peak,
                         sampled_feature(sys, table, feature, grid.omega), grid)


@functools.lru_cache(maxsize=None)
def _exact(table: str, case: AVCParameters, feature: str, hypothesis: ModelHypothesis):
    return exact_feature(lg_system(table, case, hypothesis), table, feature)


@checked(
    table=choice(TABLES),
    case=CASE_RULE,
    feature=text(),
    hypothesis=instance(ModelHypothesis),
    grid=optional(instance(LogspaceGrid)),
)
def feature_values(table: str, case: AVCParameters | str, feature: str,
                   hypothesis: ModelHypothesis = AS_PRINTED,
                   grid: LogspaceGrid | None = None) -> FeatureValues:
    """Exact, true-extremum and grid-sampled values of one table feature.

    Parameters
    ----------
    table : {"6.1", "6.2"}
    case : str or AVCParameters
    feature : str
        A key of ``FEATURES[table]``.
    hypothesis : ModelHypothesis
    grid : LogspaceGrid, optional
        Default :func:`matlab_grid`.
    """
    check_feature(table, feature)
    return _feature_values(table, get_case(case), feature, hypothesis,
                           matlab_grid() if grid is None else grid)


@checked(key=text())
def parse_cell_key(key: str) -> tuple[str, str, str, str]:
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
        reject("parse_cell_key", "key", "a Table 6.1/6.2 cell key such as "
               "'table_6_2.3bm.lg_zero_magnitude'", key)
    return table, case, feature, quantity


@dataclasses.dataclass(frozen=True)
class CellComparison:
    """One printed cell of Table 6.1 or 6.2 against the model.

    Attributes
    ----------
    key, table, case, feature, quantity, unit : str
    printed : float
    exact : float
        (a) frequency from the roots (frequency cells) or (c) the true
        extremum in dB (magnitude cells; ``inf`` for an undamped peak).
    peak_frequency : float
        Where the true extremum is, rad/s.
    at_printed : float
        (b) the model's dB at the printed frequency (magnitude cells; NaN
        for frequency cells).
    grid : float
        The sampled extremum on :func:`matlab_grid`, model as printed
        (frequency or dB).
    grid_index : int
        Its index on the grid.
    hypotheses : tuple of (str, float)
        The sampled extremum (dB) under each of :data:`HYPOTHESES`
        (Table 6.2 magnitude cells only).
    tolerance : float
        :func:`table_tolerance` of the printed value.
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


@checked(key=text())
def sibling_frequency(key: str) -> float:
    return printed_value(key.rsplit("_", 1)[0] + "_frequency").value


@checked(pv=instance(PrintedValue))
def compare_cell(pv: PrintedValue) -> CellComparison:
    """Recompute one printed cell (a), (b), (c), on the grid and under the hypotheses."""
    table, case, feature, quantity = parse_cell_key(pv.key)
    base = feature_values(table, case, feature)
    grid = matlab_grid()
    if quantity == "frequency":
        return CellComparison(pv.key, table, case, FEATURES[table][feature][1], quantity, pv.unit,
                              pv.value, base.frequency, base.peak.frequency, math.nan,
                              base.sampled.frequency, base.sampled.index, (),
                              table_tolerance(pv.value))
    sys = lg_system(table, case)
    w_printed = sibling_frequency(pv.key)
    at_printed = float(magnitude_db(frequency_response(sys, [w_printed], 0, 0))[0])
    hyps = () if table == "6.1" else tuple(
        (h.name, feature_values(table, case, feature, h, grid).sampled.magnitude_db)
        for h in HYPOTHESES)
    return CellComparison(pv.key, table, case, FEATURES[table][feature][1], quantity, pv.unit,
                          pv.value, base.peak.magnitude_db, base.peak.frequency, at_printed,
                          base.sampled.magnitude_db, base.sampled.index, hyps,
                          table_tolerance(pv.value))


@checked(table=choice(TABLES), values=_VALUES)
def comparisons(table: str, values=PRINTED_VALUES) -> tuple[CellComparison, ...]:
    """:func:`compare_cell` for every printed cell of one table, in printed order."""
    check_table(table)
    return tuple(compare_cell(pv) for pv in printed_values(TABLE_PREFIX[table], values))


@checked(table=choice(TABLES), values=_VALUES)
def paired_comparisons(table: str, values=PRINTED_VALUES
                       ) -> list[tuple[CellComparison, CellComparison]]:
    """``(frequency cell, magnitude cell)`` of every printed pole or zero of a table."""
    cells = comparisons(table, values)
    freq = {(c.case, c.feature): c for c in cells if c.quantity == "frequency"}
    return [(freq[(m.case, m.feature)], m) for m in cells if m.quantity == "magnitude"]


@checked(table=choice(TABLES), values=_VALUES)
def printed_points(table: str, values=PRINTED_VALUES) -> dict[str, list[tuple[str, float, float]]]:
    """The printed (frequency, magnitude) pairs of a table, per case: ``(feature, rad/s, dB)``."""
    check_table(table)
    out: dict[str, list[tuple[str, float, float]]] = {}
    for feature, (_, words) in FEATURES[table].items():
        for case in CASES:
            base = f"{TABLE_PREFIX[table]}{case.lower()}.{feature}"
            out.setdefault(case, []).append((words, printed_value(base + "_frequency", values).value,
                                             printed_value(base + "_magnitude", values).value))
    return out


@dataclasses.dataclass(frozen=True)
class GridPoint:
    """One distinct printed frequency of Tables 6.1, 6.2 against the nearest grid point.

    Attributes
    ----------
    printed : float
        The printed frequency, rad/s.
    index : int
        Index of the nearest point of the grid.
    grid_value : float
        That point, rad/s.
    tolerance : float
        Half a unit in the 4th significant digit of the printed value, rad/s.
    """

    printed: float
    index: int
    grid_value: float
    tolerance: float

    @property
    def difference(self) -> float:
        """Grid point minus printed, rad/s."""
        return self.grid_value - self.printed

    @property
    def rounds_to_printed(self) -> bool:
        """The grid point rounds to the printed four digits."""
        return bool(abs(self.difference) <= self.tolerance * (1 + 1e-9))


@checked(grid=optional(instance(LogspaceGrid)), values=_VALUES)
def grid_points(grid: LogspaceGrid | None = None, values=PRINTED_VALUES) -> list[GridPoint]:
    """Each distinct printed frequency against the nearest point of ``grid`` (default
    :func:`matlab_grid`)."""
    grid = matlab_grid() if grid is None else grid
    out = []
    for f in np.unique([v.value for v in printed_table_frequencies(values)]):
        i = grid.nearest_index(f)
        out.append(GridPoint(float(f), int(i), float(grid.omega[i]), table_tolerance(f)))
    return out


@checked(grid=instance(LogspaceGrid), values=_VALUES)
def grid_consistency(grid: LogspaceGrid, values=PRINTED_VALUES) -> int:
    """How many printed frequency cells equal the model's sampled extremum on ``grid``.

    Lying on the lattice is necessary; a grid explains a cell only if the
    plotted peak or dip of the model (as printed) falls on that very point.
    Finer grids that contain the lattice fail this test.
    """
    count = 0
    for pv in printed_table_frequencies(values):
        table, case, feature, _ = parse_cell_key(pv.key)
        w = feature_values(table, case, feature, AS_PRINTED, grid).sampled.frequency
        count += abs(w - pv.value) <= table_tolerance(pv.value) * (1 + 1e-9)
    return count


def _printed_6_2(case: str, values=PRINTED_VALUES) -> np.ndarray:
    return np.array([printed_value(f"table_6_2.{case.lower()}.{f}_magnitude", values).value
                     for f in FEATURES["6.2"]])


@checked(case=choice(CASES), hypothesis=instance(ModelHypothesis), values=_VALUES)
def fit_damping_matrix(case: str, hypothesis: ModelHypothesis = HYPOTHESES[0],
                       values=PRINTED_VALUES) -> tuple[np.ndarray, np.ndarray]:
    """Least-squares symmetric damping matrix that reproduces a case's Table 6.2 magnitudes.

    The three printed magnitudes of ``case`` are matched at the grid points
    where the model's plotted extrema fall, with the stiffnesses of
    ``hypothesis`` and a free symmetric ``C = [[c11, c12], [c12, c22]]``,
    starting from the printed ``c [[1, -1], [-1, 1]]``. Three equations,
    three unknowns: the result is evidence about *which* damping the
    author's model had, not a fitted model used anywhere else.

    Returns
    -------
    C : ndarray, shape (2, 2)
        The fitted damping matrix divided by the case's ``c`` (dimensionless).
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


#: Damping-coupling variants compared by :func:`coupling_variant_misses`:
#: name -> (C / c, ``c_rule``).
COUPLING_VARIANTS = {
    "eq. 4.5 (full coupling)": (((1.0, -1.0), (-1.0, 1.0)), False),
    "half coupling, symmetric": (((1.0, -0.5), (-0.5, 1.0)), False),
    "c z1'/M2 missing (LG row)": (((1.0, -1.0), (0.0, 1.0)), False),
    "c z2'/M1 missing (LM row)": (((1.0, 0.0), (-1.0, 1.0)), False),
    "c z1'/M2 missing, c rule": (((1.0, -1.0), (0.0, 1.0)), True),
    "half coupling, c rule": (((1.0, -0.5), (-0.5, 1.0)), True),
}


@checked(values=_VALUES)
def coupling_variant_misses(values=PRINTED_VALUES) -> dict[str, dict[str, float]]:
    """Largest |sampled - printed| (dB) of the Table 6.2 magnitudes, per damping variant.

    All variants of :data:`COUPLING_VARIANTS` use ``k2 = k1 + k3``; "c rule"
    replaces ``c`` by :func:`damping_rule`. Returns variant -> case -> the
    worst of the case's three cells, sampled on :func:`matlab_grid`.
    """
    omega = matlab_grid().omega
    out = {}
    for name, (shape, rule) in COUPLING_VARIANTS.items():
        worst = {}
        for case in ("3BM", "3BC", "5BM"):
            p = ModelHypothesis("v", "v", k2_parallel=True, c_rule=rule).parameters(case)
            sys = avc_state_space(p, damping=p.c * np.array(shape), name="variant")[1, 1]
            got = [sampled_feature(sys, "6.2", f, omega).magnitude_db for f in FEATURES["6.2"]]
            worst[case] = float(np.max(np.abs(np.array(got) - _printed_6_2(case, values))))
        out[name] = worst
    return out


@checked(p=CASE_RULE, input_scaling=choice(INPUT_SCALINGS))
def thesis_before_avc_modal_state_space(p: AVCParameters | str,
                                        input_scaling: str = "thesis") -> ct.StateSpace:
    """Eq. A.8-A.12 as printed: ``x_p'' = -F_p2``, output ``y_p = x_p``.

    ``F_p2 = phi F2`` with ``phi = 1/sqrt(M2)`` (eq. 4.41). The printed model
    has no stiffness (``k3`` is gone: a rigid-body mode, like eq. 4.42a), a
    flipped sign and an output in principal, not physical, coordinates.
    """
    p = get_case(p)
    gain = force_matrix(p, input_scaling)[1, 1]
    F_p2 = gain / math.sqrt(p.M2)
    return ct.ss([[0.0, 1.0], [0.0, 0.0]], [[0.0], [-F_p2]], [[1.0, 0.0]], [[0.0]],
                 inputs=["F2"], outputs=["y_p"], states=["x_p", "x_p_dot"],
                 name="thesis_eq_a11")


@dataclasses.dataclass(frozen=True)
class AppendixAForm:
    """One form of the LG before AVC (see :func:`appendix_a_checks`).

    Attributes
    ----------
    name : str
    pole : complex
        The pole in the upper half plane (or at the origin), 1/s.
    static_gain : float
        Static displacement per unit input, m (``inf`` with a pole at 0).
    max_relative_difference : float
        Largest ``|H - H_A.3| / |H_A.3|`` on the grid.
    """

    name: str
    pole: complex
    static_gain: float
    max_relative_difference: float


@checked(p=CASE_RULE, omega=optional(GRID_RULE), zeta=NONNEGATIVE)
def appendix_a_checks(p: AVCParameters | str, omega=None, zeta: float = DAMPING_RATIO.value) -> list[AppendixAForm]:
    """Appendix A, computed: the three forms of the LG before AVC compared.

    Rows: the transfer function (eq. A.3), the state space (eq. A.6, A.7),
    the modal form built properly (``zeta = 0`` and ``zeta``) and the printed
    modal form (eq. A.11, A.12): poles, static gain, and the largest relative
    difference of the frequency response from eq. A.3 on ``omega``
    (default :func:`matlab_grid`).
    """
    p = get_case(p)
    omega = matlab_grid().omega if omega is None else np.asarray(omega, dtype=float)
    tf = before_avc_transfer_function(p)
    ref = frequency_response(tf, omega, 0, 0)
    forms = [
        ("eq. A.3 transfer function", tf),
        ("eq. A.6-A.7 state space", before_avc_state_space(p)),
        ("modal, built properly, ζ = 0", before_avc_modal_state_space(p, 0.0)),
        (f"modal, built properly, ζ = {zeta:g}", before_avc_modal_state_space(p, zeta)),
        ("eq. A.11-A.12 as printed", thesis_before_avc_modal_state_space(p)),
    ]
    rows = []
    for name, sys in forms:
        poles = sorted(np.asarray(sys.poles()), key=lambda z: (-z.imag, z.real))
        H = frequency_response(sys, omega, 0, 0)
        static = float(np.real(sys.dcgain())) if np.all(np.abs(poles) > 0) else math.inf
        rows.append(AppendixAForm(name, complex(poles[0]), static,
                                  float(np.max(np.abs(H - ref) / np.abs(ref)))))
    return rows
