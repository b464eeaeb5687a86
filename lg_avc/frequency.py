"""Frequency grids, frequency responses, resonances and dB helpers (section 4.2.5, Ch. VI).

Frequencies are in rad/s throughout (the thesis's Bode plots and Tables 6.1,
6.2 use rad/s). Responses are evaluated directly from the system at
``s = j omega`` in one vectorised call.

Besides the grids and responses, this module extracts the features a Bode
table reports, each three ways:

* exactly, from the roots: :func:`resonance_frequencies` (natural frequency
  ``|lambda|`` of each oscillatory pole pair) and
  :func:`antiresonance_frequencies` (``|z|`` of each oscillatory zero pair);
* as the true extremum of ``|H(j omega)|`` in a band, refined until the
  bracket is below a relative tolerance (:func:`peak_search`; an undamped
  pole gives an unbounded peak, an undamped zero a zero dip);
* as what a plot drawn on a given grid shows (:func:`sampled_extremum`).

:class:`LogspaceGrid` is MATLAB's / numpy's ``logspace(a, b, n)``, and
:func:`fit_logspace` tests whether a set of printed (rounded) frequencies all
lie on one such grid.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable, Sequence

import numpy as np
import control as ct

from .parameters import ParameterError

__all__ = [
    "log_grid",
    "frequency_response",
    "magnitude_db",
    "phase_deg",
    "lag_phase_deg",
    "oscillatory_roots",
    "natural_frequencies",
    "damping_ratios",
    "resonance_frequencies",
    "antiresonance_frequencies",
    "Extremum",
    "sampled_extremum",
    "peak_search",
    "round_significant",
    "significant_half_unit",
    "LogspaceGrid",
    "LogspaceFit",
    "fit_logspace",
]


def log_grid(w_min: float, w_max: float, points_per_decade: int = 400) -> np.ndarray:
    """Logarithmically spaced frequencies from ``w_min`` to ``w_max`` (rad/s).

    Raises
    ------
    ParameterError
        Unless ``0 < w_min < w_max`` are finite and ``points_per_decade >= 1``.
    """
    if not (np.isfinite(w_min) and np.isfinite(w_max) and 0 < w_min < w_max):
        raise ParameterError(
            f"log_grid needs finite 0 < w_min < w_max (rad/s); got {w_min!r}, {w_max!r}"
        )
    if int(points_per_decade) != points_per_decade or points_per_decade < 1:
        raise ParameterError(f"points_per_decade must be an integer >= 1; got {points_per_decade!r}")
    n = int(np.ceil(np.log10(w_max / w_min) * points_per_decade)) + 1
    return np.logspace(np.log10(w_min), np.log10(w_max), n)


def _index(labels_index: dict, key, kind: str, sys) -> int:
    if key is None:
        return 0
    if isinstance(key, str):
        if key not in labels_index:
            raise ParameterError(f"system {sys.name!r} has no {kind} {key!r}; its {kind}s are "
                                 f"{list(labels_index)}")
        return labels_index[key]
    if isinstance(key, (int, np.integer)) and 0 <= key < len(labels_index):
        return int(key)
    raise ParameterError(f"{kind} must be a signal name or an index 0..{len(labels_index) - 1}; "
                         f"got {key!r}")


def frequency_response(sys: ct.LTI, omega, output=None, input=None) -> np.ndarray:
    """Complex frequency response ``G(j omega)``, vectorised over ``omega``.

    A state space is evaluated as ``C (j omega I - A)^-1 B + D`` in one
    batched linear solve, a transfer function by evaluating its numerator
    and denominator polynomials on the whole grid (python-control's
    ``sys(s)`` evaluates one frequency at a time, which is slow on fine
    grids; the values agree to rounding).

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
    omega : array_like
        Frequencies, rad/s.
    output, input : str or int, optional
        Select one channel (by signal name or index). If either is given the
        result is the 1-D response of that channel (the other defaults to
        index 0); otherwise it has shape ``(n_out, n_in, len(omega))``.

    Raises
    ------
    ParameterError
        For an unknown signal name or index.
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    channel = output is not None or input is not None
    if channel:
        i = _index(sys.output_index, output, "output", sys)
        j = _index(sys.input_index, input, "input", sys)
    if isinstance(sys, ct.StateSpace):
        A, B, C, D = (np.asarray(m, dtype=float) for m in (sys.A, sys.B, sys.C, sys.D))
        if channel:
            B, C, D = B[:, [j]], C[[i]], D[[i]][:, [j]]
        n = A.shape[0]
        if n == 0:
            H = np.broadcast_to(D[:, :, None], D.shape + omega.shape).astype(complex)
        else:
            X = np.linalg.solve(1j * omega[:, None, None] * np.eye(n) - A,
                                np.broadcast_to(B, (omega.size,) + B.shape))
            H = np.einsum("pn,knm->pmk", C, X) + D[:, :, None]
    elif isinstance(sys, ct.TransferFunction):
        s = 1j * omega
        rows = [i] if channel else range(sys.noutputs)
        cols = [j] if channel else range(sys.ninputs)
        H = np.array([[np.polyval(sys.num[r][c], s) / np.polyval(sys.den[r][c], s)
                       for c in cols] for r in rows])
    else:
        H = np.asarray(sys(1j * omega, squeeze=False))
        if channel:
            H = H[[i]][:, [j]]
    return H[0, 0] if channel else H


def magnitude_db(H: np.ndarray) -> np.ndarray:
    """``20 log10 |H|`` in dB (``-inf`` where ``H == 0``)."""
    with np.errstate(divide="ignore"):
        return 20.0 * np.log10(np.abs(H))


def phase_deg(H: np.ndarray, unwrap: bool = True) -> np.ndarray:
    """Phase of ``H`` in degrees, unwrapped along the last axis by default."""
    phase = np.angle(H)
    if unwrap:
        phase = np.unwrap(phase, axis=-1)
    return np.degrees(phase)


def lag_phase_deg(H: np.ndarray, upper: float = 90.0) -> np.ndarray:
    """Unwrapped phase (deg) shifted by whole turns into ``(upper - 360, upper]``.

    At an undamped resonance the response is real and changes sign, so its
    angle jumps by exactly 180 deg and ``+180`` and ``-180`` are the same
    angle; this picks the lag (``-180``) for every curve alike.
    """
    phase = phase_deg(H)
    return phase - 360.0 * np.ceil((phase - upper) / 360.0)


# ---------------------------------------------------------------------------
# Resonances and anti-resonances from the roots
# ---------------------------------------------------------------------------

def _roots(roots) -> np.ndarray:
    roots = np.atleast_1d(np.asarray(roots, dtype=complex))
    if roots.ndim != 1 or not np.all(np.isfinite(roots)):
        raise ParameterError("roots must be a 1-D array of finite complex numbers")
    return roots


def oscillatory_roots(roots) -> np.ndarray:
    """The roots with positive imaginary part (one of each conjugate pair), by ``|r|``.

    Real roots (no oscillation, no resonance peak) are left out.
    """
    roots = _roots(roots)
    upper = roots[roots.imag > 0]
    return upper[np.argsort(np.abs(upper), kind="stable")]


def natural_frequencies(roots) -> np.ndarray:
    """Natural frequencies ``|r|`` (rad/s) of the oscillatory roots, ascending.

    For a pole pair ``-zeta w_n +- j w_n sqrt(1 - zeta^2)`` this is ``w_n``,
    what MATLAB's ``damp`` reports.
    """
    return np.abs(oscillatory_roots(roots))


def damping_ratios(roots) -> np.ndarray:
    """Damping ratios ``-Re r / |r|`` of the oscillatory roots (order of :func:`natural_frequencies`)."""
    upper = oscillatory_roots(roots)
    return -upper.real / np.abs(upper)


def _channel(sys: ct.LTI, output=None, input=None) -> ct.LTI:
    """The SISO channel ``output <- input`` of ``sys`` (``sys`` itself if SISO)."""
    if sys.noutputs == 1 and sys.ninputs == 1:
        return sys
    return sys[_index(sys.output_index, output, "output", sys),
               _index(sys.input_index, input, "input", sys)]


def resonance_frequencies(sys: ct.LTI) -> np.ndarray:
    """Natural frequencies (rad/s) of the oscillatory poles of ``sys``, ascending."""
    return natural_frequencies(sys.poles())


def antiresonance_frequencies(sys: ct.LTI, output=None, input=None) -> np.ndarray:
    """Natural frequencies (rad/s) of the oscillatory zeros of one channel, ascending.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
    output, input : str or int, optional
        The channel (default: the first; required to be meaningful for MIMO).
    """
    return natural_frequencies(_channel(sys, output, input).zeros())


# ---------------------------------------------------------------------------
# Extrema of |H(j omega)|: on a given grid and refined
# ---------------------------------------------------------------------------

_KINDS = ("max", "min")


@dataclasses.dataclass(frozen=True)
class Extremum:
    """A peak (``kind="max"``) or dip (``"min"``) of ``|H(j omega)|``.

    Attributes
    ----------
    frequency : float
        Where it is, rad/s.
    magnitude : float
        ``|H|`` there (``inf`` for an undamped pole, ``0`` for an undamped zero).
    index : int or None
        Index on the grid for a sampled extremum; ``None`` if refined.
    """

    frequency: float
    magnitude: float
    index: int | None = None

    @property
    def magnitude_db(self) -> float:
        """``20 log10 |H|`` (``inf`` / ``-inf`` for an unbounded peak / a zero dip)."""
        return float(magnitude_db(np.asarray(self.magnitude)))


def _check_band(band) -> tuple[float, float]:
    try:
        lo, hi = (float(x) for x in band)
    except (TypeError, ValueError):
        raise ParameterError(f"band must be a pair (w_lo, w_hi) in rad/s; got {band!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo < hi):
        raise ParameterError(f"band needs finite 0 < w_lo < w_hi (rad/s); got {band!r}")
    return lo, hi


def _check_kind(kind: str) -> None:
    if kind not in _KINDS:
        raise ParameterError(f"kind must be one of {_KINDS}; got {kind!r}")


def sampled_extremum(omega, H, band=None, kind: str = "max") -> Extremum:
    """The extremum of ``|H|`` among the grid points inside ``band``.

    This is what a plot drawn on the grid ``omega`` shows (and what a data
    cursor snapped to the plotted points reads).

    Parameters
    ----------
    omega : array_like
        The grid, rad/s, ascending.
    H : array_like
        Response on the grid (complex or magnitude), same length.
    band : (float, float), optional
        Closed frequency band, rad/s; default the whole grid.
    kind : {"max", "min"}

    Raises
    ------
    ParameterError
        If no grid point lies in the band, or the shapes differ.
    """
    _check_kind(kind)
    omega = np.asarray(omega, dtype=float)
    mag = np.abs(np.asarray(H))
    if omega.ndim != 1 or mag.shape != omega.shape:
        raise ParameterError("omega and H must be 1-D arrays of the same length")
    lo, hi = (omega[0], omega[-1]) if band is None else _check_band(band)
    inside = np.flatnonzero((omega >= lo) & (omega <= hi))
    if inside.size == 0:
        raise ParameterError(f"no grid point in the band ({lo:.6g}, {hi:.6g}) rad/s")
    k = inside[np.argmax(mag[inside]) if kind == "max" else np.argmin(mag[inside])]
    return Extremum(float(omega[k]), float(mag[k]), int(k))


def peak_search(sys: ct.LTI, band, kind: str = "max", output=None, input=None,
                rtol: float = 1e-10, max_iter: int = 60) -> Extremum:
    """The true extremum of ``|H(j omega)|`` in ``band``, refined to ``rtol``.

    Starts from a dense logarithmic grid over the band plus points clustered
    around every lightly damped pole (for a peak) or zero (for a dip) in the
    band, so that a resonance narrower than the grid spacing is not missed;
    then zooms on the best point until the bracket is below ``rtol`` times
    its frequency (each step evaluates the response in one vectorised call).

    An undamped pole (``Re = 0``) inside the band gives an unbounded peak
    (``magnitude = inf`` at the pole's frequency); an undamped zero a dip of
    exactly 0.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
    band : (float, float)
        Search band, rad/s.
    kind : {"max", "min"}
    output, input : str or int, optional
        The channel of a MIMO system.
    rtol : float
        Relative width of the final bracket.
    max_iter : int
        Upper bound on the zoom steps.
    """
    _check_kind(kind)
    lo, hi = _check_band(band)
    siso = _channel(sys, output, input)
    roots = oscillatory_roots(siso.poles() if kind == "max" else siso.zeros())
    in_band = roots[(roots.imag >= lo) & (roots.imag <= hi)]
    undamped = in_band[np.abs(in_band.real) <= 1e-13 * np.abs(in_band)]
    if undamped.size:
        w = float(undamped[0].imag)
        return Extremum(w, math.inf if kind == "max" else 0.0)
    pick = np.argmax if kind == "max" else np.argmin
    clusters = [r.imag + max(-r.real, 1e-12 * r.imag) * np.linspace(-8.0, 8.0, 65)
                for r in in_band]
    w = np.unique(np.concatenate([np.geomspace(lo, hi, 2001), *clusters]))
    w = w[(w >= lo) & (w <= hi)]
    for _ in range(max_iter):
        mag = np.abs(frequency_response(siso, w, 0, 0))
        k = int(pick(mag))
        left, right = w[max(k - 1, 0)], w[min(k + 1, w.size - 1)]
        if right - left <= rtol * w[k]:
            break
        w = np.linspace(left, right, 41)
    return Extremum(float(w[k]), float(mag[k]))


# ---------------------------------------------------------------------------
# Printed precision and logarithmic grids
# ---------------------------------------------------------------------------

def _digits(digits) -> int:
    if isinstance(digits, bool) or int(digits) != digits or digits < 1:
        raise ParameterError(f"digits must be an integer >= 1; got {digits!r}")
    return int(digits)


def round_significant(x, digits: int = 4):
    """``x`` rounded to ``digits`` significant digits (elementwise; 0 stays 0)."""
    digits = _digits(digits)
    x = np.asarray(x, dtype=float)
    with np.errstate(divide="ignore"):
        exponent = np.where(x == 0, 0, np.floor(np.log10(np.abs(np.where(x == 0, 1, x)))))
    scale = 10.0 ** (digits - 1 - exponent)
    out = np.round(x * scale) / scale
    return float(out) if out.ndim == 0 else out


def significant_half_unit(x, digits: int = 4):
    """Half a unit in the last of ``digits`` significant digits of ``x``.

    The largest difference from ``x`` that still rounds to ``x`` when
    printed with ``digits`` significant digits: 0.0005 for 2.583 or 6.080,
    0.005 for 10.84 or -33.65, 0.0005 for -1.144 (``digits=4``).
    """
    digits = _digits(digits)
    x = np.asarray(x, dtype=float)
    if not np.all(np.isfinite(x)) or np.any(x == 0):
        raise ParameterError("significant_half_unit needs finite, non-zero values")
    out = 0.5 * 10.0 ** (np.floor(np.log10(np.abs(x))) - (digits - 1))
    return float(out) if out.ndim == 0 else out


@dataclasses.dataclass(frozen=True)
class LogspaceGrid:
    """The grid ``logspace(a, b, n)``: ``n`` points from ``10**a`` to ``10**b`` rad/s.

    Point ``i`` is ``10**(a + i (b - a) / (n - 1))`` (MATLAB's and numpy's
    ``logspace``).
    """

    a: float
    b: float
    n: int

    def __post_init__(self) -> None:
        for name in ("a", "b"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)) \
                    or not math.isfinite(value):
                raise ParameterError(f"LogspaceGrid.{name} must be a finite real number; got {value!r}")
        if not self.b > self.a:
            raise ParameterError(f"LogspaceGrid needs b > a; got a={self.a!r}, b={self.b!r}")
        if isinstance(self.n, bool) or int(self.n) != self.n or self.n < 2:
            raise ParameterError(f"LogspaceGrid.n must be an integer >= 2; got {self.n!r}")
        object.__setattr__(self, "n", int(self.n))

    @property
    def step(self) -> float:
        """Spacing in decades, ``(b - a) / (n - 1)``."""
        return (self.b - self.a) / (self.n - 1)

    @property
    def omega(self) -> np.ndarray:
        """The grid, rad/s."""
        return np.logspace(self.a, self.b, self.n)

    def nearest_index(self, w):
        """Index of the grid point nearest (in log frequency) to ``w``."""
        i = np.rint((np.log10(np.asarray(w, dtype=float)) - self.a) / self.step)
        i = np.clip(i, 0, self.n - 1).astype(int)
        return int(i) if i.ndim == 0 else i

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
    freqs = np.unique(np.asarray(list(frequencies), dtype=float))
    if freqs.size == 0 or not np.all(np.isfinite(freqs)) or np.any(freqs <= 0):
        raise ParameterError("frequencies must be finite and > 0 (rad/s)")
    tol = np.asarray(significant_half_unit(freqs, digits), dtype=float).reshape(-1)
    A, B, N = np.meshgrid(np.asarray(a_values, float), np.asarray(b_values, float),
                          np.asarray(n_values, int), indexing="ij")
    keep = (B > A) & (N >= 2)
    a, b, n = A[keep], B[keep], N[keep]
    if a.size == 0:
        raise ParameterError("no candidate grid with b > a and n >= 2")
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
