"""The MATLAB-grid hypothesis: every printed frequency of Tables 6.1 and 6.2 lies
on one ``logspace(a, b, n)`` grid.

:func:`grid_fit` searches :data:`GRID_SEARCH` (whole-decade ends, up to 2000
points) for grids holding every printed frequency to its four printed digits;
:func:`matlab_grid` is the grid of the hypothesis.
"""

from __future__ import annotations

import functools

from lg_avc.assumptions import TABLE_TOLERANCE
from lg_avc.audit.printed import PRINTED_VALUES, PrintedValue, printed_values
from lg_avc.core.logspace import LogspaceFit, LogspaceGrid, fit_logspace
from lg_avc.core.precision import significant_half_unit
from lg_avc.core.validation import FINITE, checked, instance, sequence

__all__ = ["TABLE_DIGITS", "GRID_SEARCH", "table_tolerance", "printed_table_frequencies",
    "grid_fit", "matlab_grid", "TABLE_PREFIX"]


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
