"""Chapter VI, the case study: Tables 6.1 and 6.2 recomputed, the MATLAB grid,
the ranking of the driven forces, and Appendix A (the LG before AVC).

Tables 6.1 and 6.2 print, for the LG response ``z22`` (``z2`` per unit ``F2``
before AVC, eq. A.3; the entry ``z22`` of eq. 4.13-4.17 after AVC), the
frequency and the magnitude (dB) of each resonance and anti-resonance. The
magnitudes use the thesis's input scaling (a unit input is the Table 4.1
force, eq. 4.13): 3BC lies ``20 log10(212.5 / 75) = 9.046`` dB above 3BM in
every cell.

Every printed cell is compared three ways (issue 3, item 2):

(a) the exact frequency from the eigenvalues or zeros (``|lambda|``, ``|z|``);
(b) the model's magnitude at the printed (rounded) frequency;
(c) the true peak or dip of ``|z22|``, refined on a fine grid
    (:func:`lg_avc.frequency.peak_search`; unbounded before AVC, where the
    LG alone has no damping).

The printed frequencies all lie on the single grid ``logspace(0, 2, 200)``
(found by :func:`grid_fit`, a vectorised search over every
``logspace(a, b, n)`` with whole-decade ends and ``n <= 2000``), and the
printed magnitudes are what a plot drawn on that grid shows at its sampled
extrema, read with a data tip (four significant digits, as a MATLAB data tip
shows them by default).
The reproducers of :data:`REPRODUCERS` state these readings, and the model
corrections that the after-AVC magnitudes need, as cumulative
:class:`ModelHypothesis` objects; :func:`lg_avc.reproduction.judge` decides
which, if any, lands within the printed precision.

Nothing here reads a printed value except to compare with it (and to fit
the grid hypothesis to the printed frequencies).
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np
import scipy.linalg
import scipy.optimize
import control as ct

from .avc import (
    avc_state_space,
    before_avc_state_space,
    before_avc_transfer_function,
    force_matrix,
    mass_matrix,
    mechanical_state_space,
    stiffness_matrix,
)
from .frequency import (
    Extremum,
    LogspaceFit,
    LogspaceGrid,
    antiresonance_frequencies,
    damping_ratios,
    fit_logspace,
    frequency_response,
    magnitude_db,
    natural_frequencies,
    peak_search,
    resonance_frequencies,
    round_significant,
    sampled_extremum,
    significant_half_unit,
)
from .methodology import rule_damping_rate
from .parameters import CASES, AVCParameters, ParameterError, get_case
from .reproduction import Explanation, Reproduction
from .tables import Table
from .thesis_values import PRINTED_VALUES, PrintedValue, printed_value, printed_values

__all__ = [
    "TABLE_DIGITS",
    "GRID_SEARCH",
    "DAMPING_RULE_ZETA",
    "FEATURES",
    "table_tolerance",
    "printed_table_frequencies",
    "grid_fit",
    "matlab_grid",
    "grid_consistency",
    "damping_rule",
    "ModelHypothesis",
    "AS_PRINTED",
    "HYPOTHESES",
    "lg_system",
    "feature_bands",
    "FeatureValues",
    "feature_values",
    "CellComparison",
    "compare_cell",
    "comparisons",
    "comparison_table",
    "hypothesis_table",
    "printed_points",
    "grid_points_table",
    "fit_damping_matrix",
    "COUPLING_VARIANTS",
    "coupling_variants_table",
    "reproduce_table_cell",
    "REPRODUCERS",
    "CaseResponse",
    "case_response",
    "RANKING_METRICS",
    "Ranking",
    "rank_driven_forces",
    "ranking_table",
    "scaling_invariants",
    "normalised_lg_response",
    "before_avc_modal_state_space",
    "thesis_before_avc_modal_state_space",
    "appendix_a_checks",
]

#: Significant digits of every cell of Tables 6.1 and 6.2 (2.583, 6.080,
#: 10.84, -1.144, ...): the default precision of a MATLAB data tip.
TABLE_DIGITS = 4

#: The ``logspace(a, b, n)`` candidates searched by :func:`grid_fit`: whole
#: decades from 1e-3 to 1e4 rad/s, 2 to 2000 points.
GRID_SEARCH = {"a_values": range(-3, 2), "b_values": range(0, 5), "n_values": range(2, 2001)}

#: Damping ratio of the parameter rule (Table 4.1 footnote: "zeta = 2 %").
DAMPING_RULE_ZETA = 0.02

#: Features of each table: name -> (kind of extremum, words).
FEATURES = {
    "6.1": {"pole": ("max", "LG pole (before AVC)")},
    "6.2": {
        "lm_pole": ("max", "LM pole"),
        "lg_zero": ("min", "LG zero"),
        "lg_pole": ("max", "LG pole"),
    },
}

_PREFIX = {"6.1": "table_6_1.", "6.2": "table_6_2."}


def table_tolerance(printed: float) -> float:
    """Half a unit in the fourth significant digit of a printed cell.

    A computed value within this of the printed one rounds to it: the
    tolerance of every Table 6.1 / 6.2 row of the ledger.
    """
    return significant_half_unit(printed, TABLE_DIGITS)


# ---------------------------------------------------------------------------
# The MATLAB grid hypothesis
# ---------------------------------------------------------------------------

def printed_table_frequencies(values=PRINTED_VALUES) -> tuple[PrintedValue, ...]:
    """Every frequency cell (rad/s) of Tables 6.1 and 6.2."""
    return tuple(v for prefix in _PREFIX.values() for v in printed_values(prefix, values)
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


# ---------------------------------------------------------------------------
# Model hypotheses
# ---------------------------------------------------------------------------

def damping_rule(p: AVCParameters | str, zeta: float = DAMPING_RULE_ZETA, digits: int = 3) -> float:
    """``c = 2 zeta sqrt(k2 M2)`` rounded to ``digits`` significant digits, N s/m.

    Our reading of the Table 4.1 footnote ("zeta = 2 %"); it gives the
    printed 3.26 N s/m for 3BM and 3BC (with ``k2 = k1 + k3``) and 5.13 N s/m
    for 5BM, where 5.113 is printed.
    """
    p = get_case(p)
    return round_significant(rule_damping_rate(p.k2, p.M2, zeta), digits)


_COUPLINGS = (None, "lg", "lm")


@dataclasses.dataclass(frozen=True)
class ModelHypothesis:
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

    name: str
    description: str
    k2_parallel: bool = False
    dropped_coupling: str | None = None
    c_rule: bool = False

    def __post_init__(self) -> None:
        if self.dropped_coupling not in _COUPLINGS:
            raise ParameterError(f"ModelHypothesis.dropped_coupling must be one of {_COUPLINGS}; "
                                 f"got {self.dropped_coupling!r}")

    def parameters(self, p: AVCParameters | str) -> AVCParameters:
        """Table 4.1 parameters as the hypothesis reads them."""
        p = get_case(p)
        if self.k2_parallel:
            p = p.replace(k2=p.k1 + p.k3)
        if self.c_rule:
            p = p.replace(c=damping_rule(p))
        return p

    def damping_matrix(self, p: AVCParameters | str) -> np.ndarray:
        """The damping matrix the hypothesis simulates (eq. 4.5 with a term dropped)."""
        p = self.parameters(p)
        C = p.c * np.array([[1.0, -1.0], [-1.0, 1.0]])
        if self.dropped_coupling == "lg":
            C[1, 0] = 0.0
        elif self.dropped_coupling == "lm":
            C[0, 1] = 0.0
        return C

    def after_avc(self, p: AVCParameters | str) -> ct.StateSpace:
        """State space of eq. 4.13-4.17 under the hypothesis (thesis input scaling)."""
        p = self.parameters(p)
        return mechanical_state_space(
            mass_matrix(p), self.damping_matrix(p), stiffness_matrix(p), force_matrix(p),
            inputs=["F1", "F2"], outputs=["z1", "z2"],
            states=["z1", "z1_dot", "z2", "z2_dot"], name="avc",
        )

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
            parts.append(f"c = {q.c:g} N s/m (2(0.02)sqrt(k2 M2), 3 digits)")
        return ", ".join(parts) if parts else self.description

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
    ModelHypothesis("+ c rule", "k2 = k1 + k3, c z1'/M2 missing, and c = 2(0.02)sqrt(k2 M2) "
                    "to 3 digits", k2_parallel=True, dropped_coupling="lg", c_rule=True),
)


def _check_table(table: str) -> None:
    if table not in FEATURES:
        raise ParameterError(f"table must be one of {tuple(FEATURES)}; got {table!r}")


def _check_feature(table: str, feature: str) -> None:
    _check_table(table)
    if feature not in FEATURES[table]:
        raise ParameterError(f"feature of Table {table} must be one of "
                             f"{tuple(FEATURES[table])}; got {feature!r}")


def lg_system(table: str, case: AVCParameters | str,
              hypothesis: ModelHypothesis = AS_PRINTED) -> ct.StateSpace:
    """The LG response of a table as a SISO system, thesis input scaling.

    ``"6.1"``: ``z2`` per unit ``F2`` before AVC (eq. A.6, A.7);
    ``"6.2"``: ``z22`` after AVC (eq. 4.13-4.17, output ``z2``, input ``F2``).
    """
    _check_table(table)
    return _lg_system(table, get_case(case), hypothesis)


@functools.lru_cache(maxsize=None)
def _lg_system(table: str, p: AVCParameters, hypothesis: ModelHypothesis) -> ct.StateSpace:
    if table == "6.1":
        return hypothesis.before_avc(p)
    return hypothesis.after_avc(p)[1, 1]



def feature_bands(sys: ct.LTI, table: str) -> dict[str, tuple[float, float]]:
    """Frequency band (rad/s) that isolates each feature of a table.

    Before AVC: one octave pair around the resonance. After AVC the bands
    are split at the geometric means of neighbouring resonance and
    anti-resonance frequencies, so each band holds exactly one feature.
    """
    _check_table(table)
    poles = resonance_frequencies(sys)
    if table == "6.1":
        (w,) = poles
        return {"pole": (w / 4.0, 4.0 * w)}
    w1, w2 = poles
    (wz,) = antiresonance_frequencies(sys)
    s1, s2 = math.sqrt(w1 * wz), math.sqrt(wz * w2)
    return {"lm_pole": (w1 / 4.0, s1), "lg_zero": (s1, s2), "lg_pole": (s2, 4.0 * w2)}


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
def _exact_feature(table: str, case: AVCParameters, feature: str,
                   hypothesis: ModelHypothesis) -> tuple[float, float, Extremum, tuple]:
    sys = lg_system(table, case, hypothesis)
    kind = FEATURES[table][feature][0]
    band = feature_bands(sys, table)[feature]
    roots = sys.poles() if kind == "max" else sys.zeros()
    order = 1 if feature == "lg_pole" else 0
    return (float(natural_frequencies(roots)[order]), float(damping_ratios(roots)[order]),
            peak_search(sys, band, kind), band)


@functools.lru_cache(maxsize=None)
def _feature_values(table: str, case: AVCParameters, feature: str,
                    hypothesis: ModelHypothesis, grid: LogspaceGrid) -> FeatureValues:
    w_exact, zeta, peak, band = _exact_feature(table, case, feature, hypothesis)
    sys = lg_system(table, case, hypothesis)
    omega = grid.omega
    inside = np.flatnonzero((omega >= band[0]) & (omega <= band[1]))
    if inside.size == 0:
        raise ParameterError(f"{grid} has no point in the band of {feature} ({band[0]:.4g}, "
                             f"{band[1]:.4g}) rad/s")
    local = sampled_extremum(omega[inside], frequency_response(sys, omega[inside], 0, 0),
                             None, FEATURES[table][feature][0])
    sampled = Extremum(local.frequency, local.magnitude, int(inside[local.index]))
    return FeatureValues(w_exact, zeta, peak, sampled, grid)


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
    _check_feature(table, feature)
    return _feature_values(table, get_case(case), feature, hypothesis,
                           matlab_grid() if grid is None else grid)


def grid_consistency(grid: LogspaceGrid, values=PRINTED_VALUES) -> int:
    """How many printed frequency cells equal the model's sampled extremum on ``grid``.

    Lying on the lattice is necessary; a grid explains a cell only if the
    plotted peak or dip of the model (as printed) falls on that very point.
    Finer grids that contain the lattice fail this test.
    """
    count = 0
    for pv in printed_table_frequencies(values):
        table, case, feature, _ = _parse(pv.key)
        w = feature_values(table, case, feature, AS_PRINTED, grid).sampled.frequency
        count += abs(w - pv.value) <= table_tolerance(pv.value) * (1 + 1e-9)
    return count


# ---------------------------------------------------------------------------
# Cell by cell
# ---------------------------------------------------------------------------

def _parse(key: str) -> tuple[str, str, str, str]:
    """``table_6_2.3bm.lg_zero_magnitude`` -> ("6.2", "3BM", "lg_zero", "magnitude")."""
    try:
        prefix, case, rest = key.split(".")
        table = {"table_6_1": "6.1", "table_6_2": "6.2"}[prefix]
        feature, quantity = rest.rsplit("_", 1)
        case = case.upper()
        _check_feature(table, feature)
        if case not in CASES or quantity not in ("frequency", "magnitude"):
            raise ValueError
    except (ValueError, KeyError, ParameterError):
        raise ParameterError(f"not a Table 6.1/6.2 cell key: {key!r}") from None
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


def _sibling_frequency(key: str) -> float:
    return printed_value(key.rsplit("_", 1)[0] + "_frequency").value


def compare_cell(pv: PrintedValue) -> CellComparison:
    """Recompute one printed cell (a), (b), (c), on the grid and under the hypotheses."""
    table, case, feature, quantity = _parse(pv.key)
    base = feature_values(table, case, feature)
    grid = matlab_grid()
    if quantity == "frequency":
        return CellComparison(pv.key, table, case, FEATURES[table][feature][1], quantity, pv.unit,
                              pv.value, base.frequency, base.peak.frequency, math.nan,
                              base.sampled.frequency, base.sampled.index, (),
                              table_tolerance(pv.value))
    sys = lg_system(table, case)
    w_printed = _sibling_frequency(pv.key)
    at_printed = float(magnitude_db(frequency_response(sys, [w_printed], 0, 0))[0])
    hyps = () if table == "6.1" else tuple(
        (h.name, feature_values(table, case, feature, h, grid).sampled.magnitude_db)
        for h in HYPOTHESES)
    return CellComparison(pv.key, table, case, FEATURES[table][feature][1], quantity, pv.unit,
                          pv.value, base.peak.magnitude_db, base.peak.frequency, at_printed,
                          base.sampled.magnitude_db, base.sampled.index, hyps,
                          table_tolerance(pv.value))


def comparisons(table: str, values=PRINTED_VALUES) -> tuple[CellComparison, ...]:
    """:func:`compare_cell` for every printed cell of one table, in printed order."""
    _check_table(table)
    return tuple(compare_cell(pv) for pv in printed_values(_PREFIX[table], values))


def comparison_table(table: str, values=PRINTED_VALUES) -> Table:
    """Printed against (a), (b), (c) and the MATLAB grid, one row per printed pole/zero."""
    rows = []
    cells = comparisons(table, values)
    freq = {(c.case, c.feature): c for c in cells if c.quantity == "frequency"}
    for m in (c for c in cells if c.quantity == "magnitude"):
        f = freq[(m.case, m.feature)]
        rows.append([
            m.case, m.feature, f.printed, f.exact, 100.0 * (f.exact / f.printed - 1.0),
            f.grid, m.printed, m.at_printed, m.at_printed - m.printed, m.exact,
            m.exact - m.printed, m.grid, m.grid - m.printed,
        ])
    return Table(
        ["case", "feature", "printed ω (rad/s)", "(a) exact ω (rad/s)", "(a) Δ (%)",
         "grid ω (rad/s)", "printed (dB)", "(b) at printed ω (dB)", "(b) Δ (dB)",
         "(c) true extremum (dB)", "(c) Δ (dB)", "grid (dB)", "grid Δ (dB)"],
        rows,
        formats=["s", "s", "#.4g", "#.5g", "+.2f", "#.5g", "#.4g", ".3f", "+.3f", ".3f", "+.3f",
                 ".3f", "+.3f"],
        title=f"Table {table}: printed against the model (thesis input scaling, "
              f"grid = {matlab_grid()})",
    )


def printed_points(table: str, values=PRINTED_VALUES) -> dict[str, list[tuple[str, float, float]]]:
    """The printed (frequency, magnitude) pairs of a table, per case: ``(feature, rad/s, dB)``."""
    _check_table(table)
    out: dict[str, list[tuple[str, float, float]]] = {}
    for feature, (_, words) in FEATURES[table].items():
        for case in CASES:
            base = f"{_PREFIX[table]}{case.lower()}.{feature}"
            out.setdefault(case, []).append((words, printed_value(base + "_frequency", values).value,
                                             printed_value(base + "_magnitude", values).value))
    return out


def grid_points_table(values=PRINTED_VALUES) -> Table:
    """Each distinct printed frequency against the nearest point of :func:`matlab_grid`."""
    grid = matlab_grid()
    rows = []
    for f in np.unique([v.value for v in printed_table_frequencies(values)]):
        i = grid.nearest_index(f)
        g = grid.omega[i]
        tol = table_tolerance(f)
        rows.append([f, i, g, g - f, tol, bool(abs(g - f) <= tol * (1 + 1e-9))])
    return Table(["printed ω (rad/s)", "grid index i", "grid point (rad/s)",
                  "grid - printed (rad/s)", "half unit of the 4th digit", "rounds to the printed"],
                 rows, formats=["#.4g", "d", ".6f", "+.6f", ".4f", ""],
                 title=f"The printed frequencies on {grid}")


def hypothesis_table(values=PRINTED_VALUES) -> Table:
    """Table 6.2 magnitudes: printed, on the grid as printed, and under each hypothesis."""
    rows = []
    for c in comparisons("6.2", values):
        if c.quantity != "magnitude":
            continue
        rows.append([c.case, c.feature, c.printed, c.grid - c.printed]
                    + [v - c.printed for _, v in c.hypotheses])
    return Table(
        ["case", "feature", "printed (dB)", "Δ as printed (dB)"]
        + [f"Δ {name} (dB)" for name, _ in compare_cell(
            printed_values("table_6_2.", values)[1]).hypotheses],
        rows, formats=["s", "s", "#.4g"] + ["+.4f"] * (1 + len(HYPOTHESES)),
        title=f"Table 6.2 magnitudes on {matlab_grid()}: sampled value minus printed "
              f"(tolerance ±0.005 dB, ±0.0005 dB for -1.144)",
    )


def _printed_6_2(case: str, values=PRINTED_VALUES) -> np.ndarray:
    return np.array([printed_value(f"table_6_2.{case.lower()}.{f}_magnitude", values).value
                     for f in FEATURES["6.2"]])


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
        sys = mechanical_state_space(mass_matrix(p), C, stiffness_matrix(p), force_matrix(p),
                                     inputs=["F1", "F2"], outputs=["z1", "z2"],
                                     states=["z1", "z1_dot", "z2", "z2_dot"], name="fit")
        return magnitude_db(frequency_response(sys, omega, "z2", "F2")) - target

    sol = scipy.optimize.least_squares(residual, [p.c, -p.c, p.c], x_scale=p.c, xtol=1e-12,
                                       ftol=1e-12, gtol=1e-12)
    x = sol.x / p.c
    return np.array([[x[0], x[1]], [x[1], x[2]]]), residual(sol.x)


#: Damping-coupling variants compared by :func:`coupling_variants_table`:
#: name -> (C / c, ``c_rule``).
COUPLING_VARIANTS = {
    "eq. 4.5 (full coupling)": (((1.0, -1.0), (-1.0, 1.0)), False),
    "half coupling, symmetric": (((1.0, -0.5), (-0.5, 1.0)), False),
    "c z1'/M2 missing (LG row)": (((1.0, -1.0), (0.0, 1.0)), False),
    "c z2'/M1 missing (LM row)": (((1.0, 0.0), (-1.0, 1.0)), False),
    "c z1'/M2 missing, c rule": (((1.0, -1.0), (0.0, 1.0)), True),
    "half coupling, c rule": (((1.0, -0.5), (-0.5, 1.0)), True),
}


def coupling_variants_table(values=PRINTED_VALUES) -> Table:
    """Largest |sampled - printed| over the nine Table 6.2 magnitudes, per damping variant.

    All variants use ``k2 = k1 + k3``; "c rule" replaces ``c`` by
    :func:`damping_rule`. Columns: the worst cell of each case and overall.
    """
    rows = []
    for name, (shape, rule) in COUPLING_VARIANTS.items():
        worst = []
        for case in ("3BM", "3BC", "5BM"):
            p = ModelHypothesis("v", "v", k2_parallel=True, c_rule=rule).parameters(case)
            sys = mechanical_state_space(
                mass_matrix(p), p.c * np.array(shape), stiffness_matrix(p), force_matrix(p),
                inputs=["F1", "F2"], outputs=["z1", "z2"],
                states=["z1", "z1_dot", "z2", "z2_dot"], name="variant")[1, 1]
            omega = matlab_grid().omega
            H = frequency_response(sys, omega, 0, 0)
            bands = feature_bands(sys, "6.2")
            got = [sampled_extremum(omega, H, bands[f], FEATURES["6.2"][f][0]).magnitude_db
                   for f in FEATURES["6.2"]]
            worst.append(float(np.max(np.abs(np.array(got) - _printed_6_2(case, values)))))
        rows.append([name] + worst + [max(worst)])
    return Table(["damping of the simulated model (k2 = k1 + k3)", "3BM", "3BC", "5BM", "all"],
                 rows, formats=["s", ".4f", ".4f", ".4f", ".4f"],
                 title=f"Largest |sampled - printed| (dB) of the Table 6.2 magnitudes on "
                       f"{matlab_grid()}")


def _fmt_db(x: float) -> str:
    return "unbounded" if math.isinf(x) else f"{x:.4f} dB"


def reproduce_table_cell(pv: PrintedValue) -> Reproduction:
    """Ledger reproducer for one cell of Table 6.1 or 6.2.

    The reproduced value is (a) for frequencies and (c) for magnitudes; the
    explanations, tried in order, are the readings and model hypotheses of
    the module docstring, each with the value it predicts.
    """
    c = compare_cell(pv)
    grid = matlab_grid()
    kind = "dip" if c.feature == "LG zero" else "peak"
    point = f"{grid} point {c.grid_index}"
    if c.quantity == "frequency":
        explanations = (
            Explanation(f"frequency of the true {kind} of |z22|", c.peak_frequency),
            Explanation(f"plotted {kind} on MATLAB's grid {point} (data tip, 4 digits)", c.grid),
        )
        note = f"exact |{'z' if kind == 'dip' else 'λ'}| of the model"
        return Reproduction(c.exact, c.tolerance, explanations, note=note)
    w_printed = _sibling_frequency(pv.key)
    explanations = [
        Explanation(f"model read at the printed {w_printed:g} rad/s", c.at_printed),
        Explanation(f"plotted {kind} on MATLAB's grid {point} (data tip, 4 digits), "
                    "model as printed", c.grid),
    ]
    for h, (_, value) in zip(HYPOTHESES, c.hypotheses):
        explanations.append(Explanation(f"plotted {kind} on {point} with {h.summary(c.case)}",
                                        value))
    note = f"true {kind} of the model: {_fmt_db(c.exact)} at {c.peak_frequency:.5f} rad/s"
    return Reproduction(c.exact, c.tolerance, tuple(explanations), note=note)


#: Ledger reproducers: every cell of Tables 6.1 and 6.2.
REPRODUCERS = {pv.key: reproduce_table_cell
               for prefix in _PREFIX.values() for pv in printed_values(prefix)}


# ---------------------------------------------------------------------------
# Item 4: which driven force is "most suitable"?
# ---------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class CaseResponse:
    """The LG response ``z22`` of one driven force, after and before AVC.

    Magnitudes in dB re 1 m per unit input (``input_scaling="thesis"``: the
    unit input is the Table 4.1 force) or re 1 m/N (``"newton"``).

    Attributes
    ----------
    case : str
    lm_resonance, lg_resonance : float
        ``|lambda|`` of the LM-dominated (first) and LG-dominated (second)
        mode, rad/s.
    antiresonance : float
        ``|z|`` of the zero of ``z22``, rad/s.
    lm_peak_db, lg_peak_db : float
        True peaks of ``|z22|`` at the two resonances, dB.
    rms_db : float
        ``20 log10`` of the H2 norm of ``z22`` (RMS displacement under a unit
        white-noise input, all frequencies; dB re 1 m (rad/s)^1/2 per unit input).
    operating_frequency : float
        ``2 pi / cycle_time``, rad/s: the rate of the PRA force.
    before_op_db, after_op_db : float
        ``|z2/F2|`` before AVC (eq. A.3) and ``|z22|`` after, at the operating
        frequency, dB.
    before_op, after_op : float
        The same as amplitudes, m per unit input.
    both_op_db : float
        ``|z21 + z22|`` at the operating frequency, dB: the LG response with
        the LM force applied too, at the same unit input (``F1`` acting as
        ``-F1``, eq. 4.1). ``z22`` alone (the tables) leaves the LM force out.
    """

    case: str
    lm_resonance: float
    lg_resonance: float
    antiresonance: float
    lm_peak_db: float
    lg_peak_db: float
    rms_db: float
    operating_frequency: float
    before_op_db: float
    after_op_db: float
    before_op: float
    after_op: float
    both_op_db: float

    @property
    def avc_change_db(self) -> float:
        """After minus before AVC at the operating frequency, dB (negative = AVC helps)."""
        return self.after_op_db - self.before_op_db

    @property
    def op_ratio(self) -> float:
        """Operating frequency over the LG resonance."""
        return self.operating_frequency / self.lg_resonance


def _h2_norm(sys: ct.StateSpace) -> float:
    P = scipy.linalg.solve_continuous_lyapunov(sys.A, -sys.B @ sys.B.T)
    return float(np.sqrt((sys.C @ P @ sys.C.T).item()))


def case_response(case: AVCParameters | str, input_scaling: str = "thesis",
                  name: str | None = None) -> CaseResponse:
    """Resonances, peaks, RMS and operating-point response of ``z22`` for one case.

    Parameters
    ----------
    case : str or AVCParameters
        Needs ``cycle_time`` (for the operating frequency).
    input_scaling : {"thesis", "newton"}
    name : str, optional
        Label (default the case name, or "custom").
    """
    p = get_case(case)
    label = name or (case if isinstance(case, str) else "custom")
    full = avc_state_space(p, input_scaling)
    sys = full[1, 1]
    before = before_avc_state_space(p, input_scaling)
    w1, w2 = resonance_frequencies(sys)
    (wz,) = antiresonance_frequencies(sys)
    bands = feature_bands(sys, "6.2")
    lm = peak_search(sys, bands["lm_pole"], "max")
    lg = peak_search(sys, bands["lg_pole"], "max")
    w_op = p.operating_frequency
    after = float(np.abs(frequency_response(sys, [w_op], 0, 0))[0])
    bef = float(np.abs(frequency_response(before, [w_op], 0, 0))[0])
    both = float(np.abs(frequency_response(full, [w_op])[1, :, 0].sum()))
    return CaseResponse(label, float(w1), float(w2), float(wz), lm.magnitude_db,
                        lg.magnitude_db, float(magnitude_db(np.asarray(_h2_norm(sys)))),
                        w_op, float(magnitude_db(np.asarray(bef))),
                        float(magnitude_db(np.asarray(after))), bef, after,
                        float(magnitude_db(np.asarray(both))))


#: Ranking criteria: attribute -> (words, True if a higher value is better).
RANKING_METRICS = {
    "lg_resonance": ("LG resonance frequency (thesis: 'resonance happens after')", True),
    "lg_peak_db": ("LG-mode peak of |z22|", False),
    "lm_peak_db": ("LM-mode peak of |z22| (the largest LG response)", False),
    "rms_db": ("RMS of z22 over all frequencies (H2 norm)", False),
    "after_op_db": ("|z22| at the operating frequency 2π/cycle time", False),
    "avc_change_db": ("change of |z22| by AVC at the operating frequency", False),
    "both_op_db": ("|z21 + z22| at the operating frequency (F1 applied too)", False),
}


@dataclasses.dataclass(frozen=True)
class Ranking:
    """Driven forces ordered by each criterion of :data:`RANKING_METRICS`.

    Attributes
    ----------
    responses : tuple of CaseResponse
    orders : dict
        Criterion -> tuple of groups of cases, best first; a group holds
        cases that tie (within ``tie_db`` dB, or ``tie_rel`` relative for
        frequencies).
    input_scaling : str
    """

    responses: tuple[CaseResponse, ...]
    orders: dict[str, tuple[tuple[str, ...], ...]]
    input_scaling: str

    def best(self, metric: str) -> tuple[str, ...]:
        """The case(s) ranked first by ``metric``."""
        return self.orders[metric][0]

    def order_text(self, metric: str) -> str:
        """E.g. ``"5BM > 3BM = 3BC"``."""
        return " > ".join(" = ".join(group) for group in self.orders[metric])


def rank_driven_forces(cases=CASES, input_scaling: str = "thesis", tie_db: float = 0.05,
                       tie_rel: float = 1e-6) -> Ranking:
    """Rank the driven forces by the LG response after AVC (issue 3, item 4).

    Two cases tie for a dB criterion if they differ by less than ``tie_db``
    (0.05 dB: well below anything a reader of a Bode plot can see, above the
    effect of Table 4.1's rounding), for the frequency criterion if they differ
    by less than ``tie_rel`` relative.
    """
    responses = tuple(case_response(c, input_scaling) for c in cases)
    orders = {}
    for metric, (_, higher) in RANKING_METRICS.items():
        ranked = sorted(responses, key=lambda r: getattr(r, metric), reverse=higher)
        groups: list[list[str]] = []
        last = None
        for r in ranked:
            v = getattr(r, metric)
            same = last is not None and (
                abs(v - last) <= (tie_rel * abs(last) if metric == "lg_resonance" else tie_db))
            if same:
                groups[-1].append(r.case)
            else:
                groups.append([r.case])
                last = v
        orders[metric] = tuple(tuple(g) for g in groups)
    return Ranking(responses, orders, input_scaling)


def ranking_table(ranking: Ranking) -> Table:
    """One row per criterion: the value for each case and the order."""
    unit = "dB re 1 m per unit input" if ranking.input_scaling == "thesis" else "dB re 1 m/N"
    rows = []
    for metric, (words, _) in RANKING_METRICS.items():
        this = {"lg_resonance": "rad/s", "avc_change_db": "dB"}.get(metric, unit)
        rows.append([f"{words} ({this})"]
                    + [getattr(r, metric) for r in ranking.responses]
                    + [ranking.order_text(metric)])
    return Table(["criterion"] + [r.case for r in ranking.responses] + ["order (best first)"],
                 rows, formats=["s"] + [".3f"] * len(ranking.responses) + ["s"],
                 title=f"Ranking of the driven forces (input scaling: {ranking.input_scaling})")


def scaling_invariants(case: AVCParameters | str) -> dict[str, float]:
    """Products that the Table 4.1 parameter rule keeps (nearly) equal across cases.

    ``k T^2`` (N s^2/m = kg), ``c T`` (kg) and ``F T^2`` (N s^2) with ``T`` the
    cycle time. If the masses and the first two agree, the cases are one
    dynamical system on the time scale ``T``: every frequency scales as
    ``1/T`` and every displacement per unit input as ``F T^2``.
    """
    p = get_case(case)
    if p.cycle_time is None:
        raise ParameterError("scaling_invariants needs AVCParameters.cycle_time > 0 s")
    T = p.cycle_time
    return {"k1 T^2": p.k1 * T**2, "k2 T^2": p.k2 * T**2, "k3 T^2": p.k3 * T**2,
            "c T": p.c * T, "F2 T^2": p.F2 * T**2}


def normalised_lg_response(case: AVCParameters | str, nu) -> np.ndarray:
    """``|z22(j nu / T)| / (F2 T^2)`` (1/kg) against the normalised frequency ``nu = omega T``.

    Collapses the three driven forces onto (almost) one curve; see
    :func:`scaling_invariants`.
    """
    p = get_case(case)
    if p.cycle_time is None:
        raise ParameterError("normalised_lg_response needs AVCParameters.cycle_time > 0 s")
    nu = np.asarray(nu, dtype=float)
    H = frequency_response(avc_state_space(p), nu / p.cycle_time, "z2", "F2")
    return np.abs(H) / (p.F2 * p.cycle_time**2)


# ---------------------------------------------------------------------------
# Item 5: Appendix A, the LG before AVC, and its modal form
# ---------------------------------------------------------------------------

def before_avc_modal_state_space(p: AVCParameters | str, zeta: float = 0.0,
                                 input_scaling: str = "thesis") -> ct.StateSpace:
    """Modal state space of eq. A.1, built the way section 4.4 builds it.

    One mode: mass-normalised shape ``phi = 1/sqrt(M2)`` (``phi M2 phi = 1``,
    eq. 4.30), ``omega^2 = phi k3 phi = k3/M2`` (eq. 4.31), modal force
    ``F_p = phi F2`` (eq. 4.41), ``x_p'' + 2 zeta omega x_p' + omega^2 x_p = F_p u``
    and the physical output ``z2 = phi x_p``. With ``zeta = 0`` it is eq. A.3
    exactly; ``zeta`` is an assumed modal damping ratio like the 2 % of
    section 4.4.6 (the LG alone has no damper: ``c`` acts between LM and LG).

    Parameters
    ----------
    p : AVCParameters or str
    zeta : float
        Modal damping ratio, >= 0.
    input_scaling : {"thesis", "newton"}
    """
    p = get_case(p)
    if isinstance(zeta, bool) or not isinstance(zeta, (int, float)) or not math.isfinite(zeta) \
            or zeta < 0:
        raise ParameterError(f"zeta must be a finite real number >= 0; got {zeta!r}")
    gain = force_matrix(p, input_scaling)[1, 1]
    phi = 1.0 / math.sqrt(p.M2)
    w = math.sqrt(phi * p.k3 * phi)
    return ct.ss([[0.0, 1.0], [-w**2, -2.0 * zeta * w]], [[0.0], [phi * gain]], [[phi, 0.0]],
                 [[0.0]], inputs=["F2"], outputs=["z2"], states=["x_p", "x_p_dot"],
                 name="before_avc_modal")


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


def appendix_a_checks(p: AVCParameters | str, omega=None, zeta: float = DAMPING_RULE_ZETA) -> Table:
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
        rows.append([name, poles[0], static, float(np.max(np.abs(H - ref) / np.abs(ref)))])
    return Table(["form", "pole (upper)", "static gain (m per unit input)",
                  "max |H - H_A.3| / |H_A.3| on the grid"], rows,
                 formats=["s", ".5f", ".5g", "<1e-9:.2e"],
                 title=f"Appendix A for {p.k3:g} N/m, {p.M2:g} kg: the LG before AVC")
