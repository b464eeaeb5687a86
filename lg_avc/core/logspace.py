"""MATLAB's and numpy's ``logspace(a, b, n)`` grid, and the test whether printed (rounded)
frequencies all lie on one such grid.
"""

from __future__ import annotations

import dataclasses
import numpy as np
from collections.abc import Iterable, Sequence

from lg_avc.core.frequency import significant_half_unit
from lg_avc.core.validation import FINITE, ParameterSet, integer, param, reject

__all__ = ["LogspaceGrid", "fit_logspace"]


@dataclasses.dataclass(frozen=True)
class LogspaceGrid(ParameterSet):
    """The grid ``logspace(a, b, n)``: point ``i`` is ``10**(a + i (b - a) / (n - 1))`` rad/s
    (``a < b`` finite, ``n >= 2``)."""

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

    def nearest_index(self, w):
        """Index of the grid point nearest (in log frequency) to ``w`` (rad/s)."""
        i = np.rint((np.log10(np.asarray(w, dtype=float)) - self.a) / self.step)
        i = np.clip(i, 0, self.n - 1).astype(int)
        return int(i) if i.ndim == 0 else i

    def contains_points_of(self, other: "LogspaceGrid", tol: float = 1e-9) -> bool:
        """True if every point of ``other`` within this range is a point of this grid
        (``other``'s step a whole multiple of this step, the offset whole steps)."""
        ratio = other.step / self.step
        offset = (other.a - self.a) / self.step
        return bool(abs(ratio - round(ratio)) < tol * max(1.0, ratio) and round(ratio) >= 1
                    and abs(offset - round(offset)) < tol * max(1.0, abs(offset)))

    def __str__(self) -> str:
        return f"logspace({self.a:g}, {self.b:g}, {self.n})"


@dataclasses.dataclass(frozen=True)
class _LogspaceFit:
    """Result of :func:`fit_logspace`.

    Attributes
    ----------
    frequencies : ndarray
        The printed frequencies tested, rad/s.
    candidates, explained : ndarray
        Every ``(a, b, n)`` searched, and how many frequencies each explains.
    best : LogspaceGrid or None
        The fewest points among the candidates explaining the most.
    indices : ndarray of int
        Index of each frequency on ``best`` (-1 where not explained).
    full : tuple of LogspaceGrid
        Every candidate explaining all the frequencies.
    chance : float
        Expected number of candidates explaining all of them by chance (log-uniform random
        frequencies): the sum over candidates of the product of (rounding window / step).
    """

    frequencies: np.ndarray
    candidates: np.ndarray
    explained: np.ndarray
    best: LogspaceGrid | None
    indices: np.ndarray
    full: tuple[LogspaceGrid, ...]
    chance: float


def fit_logspace(frequencies: Iterable[float], digits: int = 4,
                 a_values: Sequence[float] = range(-3, 2),
                 b_values: Sequence[float] = range(0, 5),
                 n_values: Sequence[int] = range(2, 2001)) -> _LogspaceFit:
    """Test whether printed frequencies (rad/s) all lie on one ``logspace(a, b, n)`` grid.

    A frequency printed with ``digits`` significant digits is explained by a grid if a grid
    point rounds to it. Every ``a`` of ``a_values``, ``b > a`` of ``b_values`` (default the
    whole decades one types into ``logspace``) and ``n`` of ``n_values`` is tested at once.
    """
    freqs = np.unique(np.asarray(frequencies, dtype=float))
    if np.any(freqs <= 0):
        reject("fit_logspace", "frequencies", "frequencies > 0 (rad/s)", frequencies)
    tol = np.asarray(significant_half_unit(freqs, digits), dtype=float).reshape(-1)
    A, B, N = np.meshgrid(np.asarray(a_values, float), np.asarray(b_values, float),
                          np.asarray(n_values, int), indexing="ij")
    keep = (B > A) & (N >= 2)
    a, b, n = A[keep], B[keep], N[keep]
    step = (b - a) / (n - 1)
    # which printed frequency rounds to a point of which candidate grid, and at which index
    i = np.rint((np.log10(freqs)[None, :] - a[:, None]) / step[:, None])
    g = 10.0 ** (a[:, None] + i * step[:, None])
    ok = (np.abs(g - freqs[None, :]) <= tol[None, :] * (1 + 1e-9)) & (i >= 0) & (i <= n[:, None] - 1)
    idx = i.astype(int)
    explained = ok.sum(axis=1)
    window = 2.0 * tol / (freqs * np.log(10.0))             # decades
    chance = float(np.sum(np.prod(np.minimum(1.0, window[None, :] / step[:, None]), axis=1)))
    candidates = np.column_stack([a, b, n])
    if explained.max() == 0:
        return _LogspaceFit(freqs, candidates, explained, None, np.full(freqs.size, -1), (), chance)
    top = np.flatnonzero(explained == explained.max())
    k = top[np.lexsort((b[top] - a[top], n[top]))[0]]
    full = tuple(LogspaceGrid(float(a[j]), float(b[j]), int(n[j]))
                 for j in np.flatnonzero(explained == freqs.size))
    return _LogspaceFit(freqs, candidates, explained, LogspaceGrid(float(a[k]), float(b[k]), int(n[k])),
                        np.where(ok[k], idx[k], -1), full, chance)
