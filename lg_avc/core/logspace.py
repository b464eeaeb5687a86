"""MATLAB's and numpy's ``logspace(a, b, n)`` grid, and the test whether a set of
printed (rounded) frequencies all lie on one such grid.
"""

from __future__ import annotations

import dataclasses
import numpy as np
from collections.abc import Iterable, Sequence

from lg_avc.core.frequency import significant_half_unit
from lg_avc.core.validation import FINITE, NONNEGATIVE, ParameterSet, Rule, array, checked, integer, param, reject, sequence

__all__ = ["LogspaceGrid", "LogspaceFit", "fit_logspace"]


def _grid(value):
    if not isinstance(value, LogspaceGrid):
        raise TypeError
    return value


@dataclasses.dataclass(frozen=True)
class LogspaceGrid(ParameterSet):
    """The grid ``logspace(a, b, n)``: ``n`` points from ``10**a`` to ``10**b`` rad/s.

    Point ``i`` is ``10**(a + i (b - a) / (n - 1))`` (MATLAB's and numpy's
    ``logspace``).

    Raises
    ------
    ParameterError
        Unless ``a`` and ``b`` are finite real numbers with ``b > a`` and ``n``
        is an integer >= 2.
    """

    a: float = param(FINITE)
    b: float = param(FINITE)
    n: int = param(integer(ge=2))

    def _check(self) -> None:
        if not self.b > self.a:
            self._fail("b", f"a finite real number > a = {self.a:g}")

    @property
    def step(self) -> float:
        """Spacing in decades, ``(b - a) / (n - 1)``."""
        return (self.b - self.a) / (self.n - 1)

    @property
    def omega(self) -> np.ndarray:
        """The grid, rad/s."""
        return np.logspace(self.a, self.b, self.n)

    @checked(w=array(gt=0, nonempty=False))
    def nearest_index(self, w):
        """Index of the grid point nearest (in log frequency) to ``w``."""
        i = np.rint((np.log10(np.asarray(w, dtype=float)) - self.a) / self.step)
        i = np.clip(i, 0, self.n - 1).astype(int)
        return int(i) if i.ndim == 0 else i

    @checked(other=Rule("a LogspaceGrid", lambda v: _grid(v)), tol=NONNEGATIVE)
    def contains_points_of(self, other: "LogspaceGrid", tol: float = 1e-9) -> bool:
        """True if every point of ``other`` inside this grid's range is a point of this grid.

        That holds when ``other``'s step is a whole multiple of this step and
        the offset between the first points is a whole number of steps.
        """
        ratio = other.step / self.step
        offset = (other.a - self.a) / self.step
        return bool(abs(ratio - round(ratio)) < tol * max(1.0, ratio) and round(ratio) >= 1
                    and abs(offset - round(offset)) < tol * max(1.0, abs(offset)))

    def __str__(self) -> str:
        return f"logspace({self.a:g}, {self.b:g}, {self.n})"


@dataclasses.dataclass(frozen=True)
class LogspaceFit:
    """Result of :func:`fit_logspace`.

    Attributes
    ----------
    frequencies : ndarray
        The printed frequencies tested, rad/s.
    candidates : ndarray, shape (K, 3)
        Every ``(a, b, n)`` searched.
    explained : ndarray of int, shape (K,)
        How many of the frequencies each candidate explains (a grid point
        that rounds to the printed value).
    best : LogspaceGrid or None
        The candidate with the fewest points among those explaining the most
        frequencies (``None`` if none explains any).
    indices : ndarray of int
        Grid index of each frequency on ``best`` (-1 where not explained).
    full : tuple of LogspaceGrid
        Every candidate that explains all the frequencies.
    chance : float
        Expected number of candidates that would explain all the frequencies
        by chance, if they were log-uniformly random: the sum over candidates
        of the product of ``(rounding window in decades) / step``.
    """

    frequencies: np.ndarray
    candidates: np.ndarray
    explained: np.ndarray
    best: LogspaceGrid | None
    indices: np.ndarray
    full: tuple[LogspaceGrid, ...]
    chance: float


def _on_lattice(freqs, a, step, n, tol):
    """Boolean (K, F): frequency rounds to a point of the grid; and the index."""
    logs = np.log10(freqs)[None, :]
    i = np.rint((logs - a[:, None]) / step[:, None])
    g = 10.0 ** (a[:, None] + i * step[:, None])
    ok = (np.abs(g - freqs[None, :]) <= tol[None, :] * (1 + 1e-9)) & (i >= 0) & (i <= n[:, None] - 1)
    return ok, i.astype(int)


@checked(
    frequencies=array(ndim=1, gt=0),
    digits=integer(ge=1, le=17),
    a_values=array(ndim=1),
    b_values=array(ndim=1),
    n_values=sequence(integer(ge=2)),
)
def fit_logspace(frequencies: Iterable[float], digits: int = 4,
                 a_values: Sequence[float] = range(-3, 2),
                 b_values: Sequence[float] = range(0, 5),
                 n_values: Sequence[int] = range(2, 2001)) -> LogspaceFit:
    """Test whether printed frequencies all lie on one ``logspace(a, b, n)`` grid.

    A frequency printed with ``digits`` significant digits is *explained* by a
    grid if some grid point rounds to it (differs by at most
    :func:`significant_half_unit`). Every combination of ``a`` in
    ``a_values``, ``b > a`` in ``b_values`` and ``n`` in ``n_values`` is tested
    in one vectorised evaluation.

    Parameters
    ----------
    frequencies : iterable of float
        Printed frequencies, rad/s (> 0).
    digits : int
        Significant digits of the printed values.
    a_values, b_values : sequence of float
        Candidate exponents of the first and last grid points (default the
        whole decades ``10**-3 .. 10**1`` and ``10**0 .. 10**4``, what one types
        into ``logspace``).
    n_values : sequence of int
        Candidate numbers of points.
    """
    freqs = np.unique(frequencies)
    tol = np.asarray(significant_half_unit(freqs, digits), dtype=float).reshape(-1)
    A, B, N = np.meshgrid(np.asarray(a_values, float), np.asarray(b_values, float),
                          np.asarray(n_values, int), indexing="ij")
    keep = (B > A) & (N >= 2)
    a, b, n = A[keep], B[keep], N[keep]
    if a.size == 0:
        reject("fit_logspace", "b_values", "values giving at least one candidate grid with "
               "b > a (for some a of a_values)", b_values)
    step = (b - a) / (n - 1)
    ok, idx = _on_lattice(freqs, a, step, n, tol)
    explained = ok.sum(axis=1)
    window = 2.0 * tol / (freqs * np.log(10.0))             # decades
    chance = float(np.sum(np.prod(np.minimum(1.0, window[None, :] / step[:, None]), axis=1)))
    candidates = np.column_stack([a, b, n])
    best_count = explained.max()
    if best_count == 0:
        return LogspaceFit(freqs, candidates, explained, None, np.full(freqs.size, -1), (), chance)
    top = np.flatnonzero(explained == best_count)
    k = top[np.lexsort((b[top] - a[top], n[top]))[0]]
    best = LogspaceGrid(float(a[k]), float(b[k]), int(n[k]))
    indices = np.where(ok[k], idx[k], -1)
    full = tuple(LogspaceGrid(float(a[j]), float(b[j]), int(n[j]))
                 for j in np.flatnonzero(explained == freqs.size))
    return LogspaceFit(freqs, candidates, explained, best, indices, full, chance)
