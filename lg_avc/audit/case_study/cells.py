"""Every printed cell of Tables 6.1 and 6.2 against the model.

Each cell is recomputed three ways: (a) the exact frequency from the roots,
(b) the model's magnitude at the printed (rounded) frequency, (c) the true
peak or dip; and as the plot on MATLAB's grid shows it, for the model as
printed and under each hypothesis of :mod:`lg_avc.audit.case_study.hypotheses`.
Also here: the grid points of the printed frequencies, the consistency test
of a candidate grid, and the damping-matrix evidence behind the hypotheses.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np
import scipy.linalg
import scipy.optimize

from lg_avc.audit.case_study.grid import (
    TABLE_PREFIX,
    matlab_grid,
    printed_table_frequencies,
    table_tolerance,
)
from lg_avc.audit.case_study.hypotheses import (
    AS_PRINTED,
    HYPOTHESES,
    ModelHypothesis,
    lg_system,
)
from lg_avc.audit.printed import (
    PRINTED_VALUES,
    PrintedValue,
    printed_value,
    printed_values,
)
from lg_avc.core.avc import avc_state_space
from lg_avc.core.frequency import frequency_response, magnitude_db
from lg_avc.core.logspace import LogspaceGrid
from lg_avc.core.parameters import CASE_RULE, CASES, AVCParameters, get_case
from lg_avc.core.resonance import Extremum
from lg_avc.core.validation import (
    ParameterError,
    checked,
    choice,
    instance,
    optional,
    reject,
    sequence,
    text,
)
from lg_avc.studies.case_study.features import (
    FEATURES,
    TABLES,
    check_feature,
    check_table,
    exact_feature,
    sampled_feature,
)

__all__ = ['FeatureValues', 'feature_values', 'parse_cell_key', 'CellComparison', 'sibling_frequency', 'compare_cell', 'comparisons',
           'paired_comparisons', 'printed_points', 'GridPoint', 'grid_points', 'grid_consistency',
           'fit_damping_matrix', 'COUPLING_VARIANTS', 'coupling_variant_misses']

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
