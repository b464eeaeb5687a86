"""Resonances and anti-resonances: from the roots, as true extrema of ``|H(j omega)|``, and
on a resonance-resolving frequency grid.

The in-phase mode of the AVC model has a damping ratio of about 1.4e-4: its half-power
bandwidth (``2 |Re lambda|``, about 8e-4 rad/s for 3BM) is far below the step of any
logarithmic grid a figure can afford, so a peak drawn on one is an accident of the grid.
:func:`resolving_grid` adds points around every oscillatory pole and zero;
:func:`resolved_response` evaluates one channel on it and refines every local extremum
(:func:`refine_extrema`), so the drawn curve passes through the exact peaks and dips.
Frequencies in rad/s unless a :class:`ResolvedResponse` has been rescaled.
"""

from __future__ import annotations

import control as ct
import dataclasses
import math
import numpy as np

from lg_avc.assumptions import RESOLVED_GRID
from lg_avc.core.frequency import _signal_index, frequency_response, lag_phase_deg, log_grid, magnitude_db
from lg_avc.core.validation import BAND_RULE, POSITIVE, ROOTS_RULE, ParameterError, Rule, SIGNAL_RULE, SYSTEM_RULE, array, checked, choice, integer, reject, text

__all__ = ["oscillatory_roots", "natural_frequencies", "damping_ratios", "resonance_frequencies", "antiresonance_frequencies", "Extremum", "sampled_extremum", "peak_search", "resolving_grid", "refine_extrema", "ResolvedResponse", "resolved_response", "sampled_response", "resolved_matrix", "refine_gains"]

_KIND = choice(("max", "min"))
# Relative size of Re r below which a root counts as undamped.
_UNDAMPED = 1e-13


def oscillatory_roots(roots) -> np.ndarray:
    """The roots with positive imaginary part (one per conjugate pair), sorted by ``|r|``."""
    roots = np.atleast_1d(np.asarray(roots, dtype=complex))
    upper = roots[roots.imag > 0]
    return upper[np.argsort(np.abs(upper), kind="stable")]


def natural_frequencies(roots) -> np.ndarray:
    """Natural frequencies ``|r|`` of the oscillatory roots, rad/s, ascending (MATLAB's ``damp``)."""
    return np.abs(oscillatory_roots(roots))


def damping_ratios(roots) -> np.ndarray:
    """Damping ratios ``-Re r / |r|`` of the oscillatory roots, in the order of :func:`natural_frequencies`."""
    upper = oscillatory_roots(roots)
    return -upper.real / np.abs(upper)


def _siso(sys: ct.LTI, output, input, owner: str) -> ct.LTI:
    """The channel ``output <- input`` of ``sys`` (``sys`` itself if SISO)."""
    if sys.noutputs == 1 and sys.ninputs == 1:
        return sys
    return sys[_signal_index(sys.output_index, output, "output", sys, owner),
               _signal_index(sys.input_index, input, "input", sys, owner)]


def resonance_frequencies(sys: ct.LTI) -> np.ndarray:
    """Natural frequencies of the oscillatory poles of ``sys``, rad/s, ascending."""
    return natural_frequencies(sys.poles())


def antiresonance_frequencies(sys: ct.LTI, output=None, input=None) -> np.ndarray:
    """Natural frequencies of the oscillatory zeros of one channel (default the first), rad/s."""
    return natural_frequencies(_siso(sys, output, input, "antiresonance_frequencies").zeros())


@dataclasses.dataclass(frozen=True)
class Extremum:
    """A peak or dip of ``|H(j omega)|``.

    Attributes
    ----------
    frequency : float
        rad/s.
    magnitude : float
        ``|H|`` there (``inf`` for an undamped pole, 0 for an undamped zero).
    index : int or None
        Grid index of a sampled extremum; ``None`` if refined.
    """

    frequency: float
    magnitude: float
    index: int | None = None

    @property
    def magnitude_db(self) -> float:
        """``20 log10 |H|``, dB."""
        return float(magnitude_db(np.asarray(self.magnitude)))


def sampled_extremum(omega, H, band=None, kind: str = "max") -> Extremum:
    """The extremum of ``|H|`` among the points of the grid ``omega`` inside ``band``.

    What a plot drawn on the grid shows (and a data cursor snapped to it reads).

    Parameters
    ----------
    omega : array_like
        The grid, rad/s, ascending.
    H : array_like
        The response on it (complex or magnitude).
    band : (float, float), optional
        Closed band, rad/s; default the whole grid.
    kind : {"max", "min"}
    """
    kind = _KIND("sampled_extremum", "kind", kind)
    omega, mag = np.asarray(omega, dtype=float), np.abs(np.asarray(H))
    lo, hi = (omega[0], omega[-1]) if band is None else BAND_RULE("sampled_extremum", "band", band)
    inside = np.flatnonzero((omega >= lo) & (omega <= hi))
    if inside.size == 0:
        reject("sampled_extremum", "band", f"a band holding a point of omega "
               f"({omega[0]:.6g}..{omega[-1]:.6g} rad/s); there is no grid point in it", band)
    k = inside[np.argmax(mag[inside]) if kind == "max" else np.argmin(mag[inside])]
    return Extremum(float(omega[k]), float(mag[k]), int(k))


def peak_search(sys: ct.LTI, band, kind: str = "max", output=None, input=None,
                rtol: float = 1e-10, max_iter: int = 60) -> Extremum:
    """The true extremum of ``|H(j omega)|`` in ``band`` (rad/s), refined to ``rtol``.

    A dense logarithmic grid over the band plus points clustered around every lightly damped
    pole (peak) or zero (dip) in it, then a zoom on the best point until the bracket is below
    ``rtol`` times its frequency. An undamped pole in the band gives ``magnitude = inf`` at
    its frequency, an undamped zero a dip of 0.
    """
    kind = _KIND("peak_search", "kind", kind)
    lo, hi = BAND_RULE("peak_search", "band", band)
    siso = _siso(sys, output, input, "peak_search")
    roots = oscillatory_roots(siso.poles() if kind == "max" else siso.zeros())
    in_band = roots[(roots.imag >= lo) & (roots.imag <= hi)]
    undamped = in_band[np.abs(in_band.real) <= _UNDAMPED * np.abs(in_band)]
    if undamped.size:
        return Extremum(float(undamped[0].imag), math.inf if kind == "max" else 0.0)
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


# The upper end of a range: > 0 by the rule, > w_min checked after.
_W_MAX = Rule("a finite frequency > w_min (rad/s)", POSITIVE.test)


def _check_range(owner: str, w_min: float, w_max: float) -> tuple[float, float]:
    if not w_max > w_min:
        reject(owner, "w_max", f"a finite frequency > w_min = {w_min:g} (rad/s)", w_max)
    return w_min, w_max


def _anchors(r: complex, finest: float) -> tuple[float, float, float]:
    """``(Im r, |r|, |Re r|)`` rounded, so that roots equal to rounding give the same grid.

    ``|Re r|`` to two digits; ``Im r`` and ``|r|`` to a power of ten below a tenth of the
    finest offset ``finest |Re r|``. An undamped root takes ``undamped_offset |r| / finest``
    for ``|Re r|`` (:data:`lg_avc.assumptions.RESOLVED_GRID`).
    """
    wn = abs(r)
    undamped = abs(r.real) <= _UNDAMPED * wn
    sigma = RESOLVED_GRID["undamped_offset"] * wn / finest if undamped else abs(r.real)
    sigma = float(f"{sigma:.2g}")
    quantum = 10.0 ** math.floor(math.log10(0.1 * finest * sigma))
    return round(r.imag / quantum) * quantum, round(wn / quantum) * quantum, sigma


def _finite(roots) -> np.ndarray:
    """The finite roots (a transfer function may report zeros at infinity)."""
    roots = np.atleast_1d(np.asarray(roots, dtype=complex))
    return roots[np.isfinite(roots)]


def _upper_roots(roots) -> np.ndarray:
    roots = np.atleast_1d(np.asarray(roots, dtype=complex))
    return roots[roots.imag > 0]


@checked(roots=ROOTS_RULE, w_min=POSITIVE, w_max=_W_MAX, points_per_decade=integer(ge=1),
         finest=POSITIVE, points_per_octave=integer(ge=1), reach=POSITIVE)
def resolving_grid(roots, w_min: float, w_max: float,
                   points_per_decade: int = RESOLVED_GRID["points_per_decade"],
                   finest: float = RESOLVED_GRID["finest"],
                   points_per_octave: int = RESOLVED_GRID["points_per_octave"],
                   reach: float = RESOLVED_GRID["reach"]) -> np.ndarray:
    """A logarithmic grid refined around every oscillatory root in ``[w_min, w_max]`` (rad/s).

    Around each root ``r`` with ``Im r > 0``: ``Im r +- sigma geomspace(finest, D / sigma)``,
    ``sigma = |Re r|`` (the half-power half-width of a light resonance, 1/s), ``D`` being
    ``reach`` base-grid steps, ``points_per_octave`` per factor two, plus ``Im r`` and ``|r|``
    exactly. The singular point of an undamped root is left out, approached to
    ``undamped_offset |r|``.

    Parameters
    ----------
    roots : array_like of complex
        Poles and zeros (the lower half plane and real roots are ignored).
    w_min, w_max : float
        Range, rad/s.
    points_per_decade : int
        Density of the base grid.
    finest : float
        Smallest offset from ``Im r``, in units of ``|Re r|``.
    points_per_octave : int
    reach : float
        Outermost offset, in base-grid steps.

    Returns
    -------
    ndarray
        Sorted, unique frequencies in ``[w_min, w_max]``, rad/s.
    """
    lo, hi = _check_range("resolving_grid", w_min, w_max)
    step = 10.0 ** (1.0 / points_per_decade) - 1.0
    parts, singular = [log_grid(lo, hi, points_per_decade)], []
    for r in _upper_roots(roots):
        w0, wn, sigma = _anchors(r, finest)
        if not (lo <= w0 <= hi or lo <= wn <= hi):
            continue
        far = reach * step * w0
        if sigma * finest < far:
            n = int(math.ceil(math.log2(far / (sigma * finest)) * points_per_octave)) + 1
            offsets = np.geomspace(sigma * finest, far, n)
            parts += [w0 - offsets, w0 + offsets]
        if abs(r.real) <= _UNDAMPED * abs(r):
            singular.append(w0)
        else:
            parts.append(np.array([r.imag, abs(r)]))    # the exact frequencies themselves
    grid = np.unique(np.concatenate(parts))
    grid = grid[(grid >= lo) & (grid <= hi)]
    for w0 in singular:
        grid = grid[np.abs(grid - w0) > 0.5 * RESOLVED_GRID["undamped_offset"] * w0]
    return grid


def refine_extrema(magnitude, left, right, kind: str = "max", rtol: float = 1e-10,
                   max_iter: int = 60, points: int = 41) -> tuple[np.ndarray, np.ndarray]:
    """Refine many brackets ``[left_i, right_i]`` (rad/s) to the extremum of ``magnitude`` in each.

    Each step evaluates ``points`` equally spaced frequencies per bracket in one call of
    ``magnitude(w)`` (any shape in, the same shape out) and keeps the two intervals around
    the best, until every bracket is narrower than ``rtol`` times its frequency. Each bracket
    is assumed unimodal.

    Returns
    -------
    frequency, value : ndarray, shape (m,)
    """
    kind = _KIND("refine_extrema", "kind", kind)
    left = np.atleast_1d(np.asarray(left, dtype=float)).copy()
    right = np.atleast_1d(np.asarray(right, dtype=float)).copy()
    if left.size == 0:
        return left, left.copy()
    pick = np.argmax if kind == "max" else np.argmin
    u = np.linspace(0.0, 1.0, points)
    rows = np.arange(left.size)
    for _ in range(max_iter):
        W = left[:, None] + (right - left)[:, None] * u[None, :]
        M = magnitude(W)
        k = pick(M, axis=1)
        best, value = W[rows, k], M[rows, k]
        if np.all(right - left <= rtol * best):
            break
        left, right = W[rows, np.maximum(k - 1, 0)], W[rows, np.minimum(k + 1, points - 1)]
    return best, value


def _local_extrema(mag: np.ndarray, kind: str) -> np.ndarray:
    """Interior indices ``k`` with ``mag[k]`` an extremum (a plateau counts once)."""
    a, b, c = mag[:-2], mag[1:-1], mag[2:]
    hit = ((b >= a) & (b > c)) if kind == "max" else ((b <= a) & (b < c))
    return np.flatnonzero(hit) + 1


@dataclasses.dataclass(frozen=True)
class ResolvedResponse:
    """One channel's frequency response with its exact peaks and dips.

    Attributes
    ----------
    frequency : ndarray
        The grid (rad/s unless rescaled).
    response : ndarray, complex
        ``H(j omega)`` on the grid (times ``gain`` if rescaled).
    peaks, dips : tuple of Extremum
        Every local maximum and minimum of ``|H|`` inside the range, refined, ascending.
    grid : str
        ``"resolved"``, or the name of the grid sampled (``"logspace(0, 2, 200)"``).
    frequency_unit : str
    """

    frequency: np.ndarray
    response: np.ndarray
    peaks: tuple[Extremum, ...]
    dips: tuple[Extremum, ...]
    grid: str = "resolved"
    frequency_unit: str = "rad/s"

    @property
    def resolved(self) -> bool:
        """True on a resolving grid."""
        return self.grid == "resolved"

    @property
    def magnitude_db(self) -> np.ndarray:
        """``20 log10 |H|`` on the grid, dB."""
        return magnitude_db(self.response)

    def phase_deg(self, upper: float = 90.0) -> np.ndarray:
        """Phase on the grid, deg, in the lag convention of :func:`lg_avc.core.frequency.lag_phase_deg`."""
        return lag_phase_deg(self.response, upper)

    def index(self, frequency: float) -> int:
        """Index of the grid point nearest ``frequency`` (every finite extremum is a grid point)."""
        return int(np.argmin(np.abs(np.log(self.frequency / frequency))))

    def highest_peak(self) -> Extremum:
        """The largest of :attr:`peaks` (``ParameterError`` if there is none)."""
        if not self.peaks:
            raise ParameterError("the response has no peak in its frequency range")
        return max(self.peaks, key=lambda e: e.magnitude)

    def scaled(self, frequency: float = 1.0, gain: float = 1.0,
               frequency_unit: str | None = None) -> "ResolvedResponse":
        """The response on the axis ``frequency * omega``, times ``gain``.

        Hz: ``scaled(1 / (2 pi), frequency_unit="Hz")``; Chapter III: ``scaled(1 / omega_op, k3, "1")``.
        """
        f = POSITIVE("ResolvedResponse.scaled", "frequency", frequency)
        move = lambda e: Extremum(e.frequency * f, e.magnitude * abs(gain))  # noqa: E731
        return dataclasses.replace(
            self, frequency=self.frequency * f, response=self.response * gain,
            peaks=tuple(map(move, self.peaks)), dips=tuple(map(move, self.dips)),
            frequency_unit=self.frequency_unit if frequency_unit is None else frequency_unit)


def _evaluator(siso: ct.LTI):
    def magnitude(w):
        w = np.asarray(w, dtype=float)
        return np.abs(frequency_response(siso, w.ravel(), 0, 0)).reshape(w.shape)
    return magnitude


def _extrema(siso: ct.LTI, grid: np.ndarray, mag: np.ndarray, roots, kind: str):
    """Exact extrema of ``|H|`` at the local extrema of ``mag`` on ``grid``."""
    k = _local_extrema(mag, kind)
    singular = np.array([r.imag for r in _upper_roots(roots) if abs(r.real) <= _UNDAMPED * abs(r)])
    lo, hi = grid[k - 1], grid[k + 1]
    at = [singular[(singular >= a) & (singular <= b)] for a, b in zip(lo, hi)]
    out = [Extremum(float(s[0]), math.inf if kind == "max" else 0.0) for s in at if s.size]
    smooth = np.array([s.size == 0 for s in at], dtype=bool)
    w, value = refine_extrema(_evaluator(siso), lo[smooth], hi[smooth], kind)
    out += [Extremum(float(a), float(b)) for a, b in zip(w, value)]
    merged: list[Extremum] = []
    for e in sorted(out, key=lambda e: e.frequency):
        if not (merged and abs(e.frequency - merged[-1].frequency) <= 1e-9 * e.frequency):
            merged.append(e)
    return tuple(merged)


def _exact(siso: ct.LTI, lo: float, hi: float) -> tuple[np.ndarray, tuple, tuple]:
    poles, zeros = _finite(siso.poles()), _finite(siso.zeros())
    grid = resolving_grid(np.concatenate([poles, zeros]), lo, hi)
    mag = _evaluator(siso)(grid)
    peaks = _extrema(siso, grid, mag, poles, "max")
    dips = _extrema(siso, grid, mag, zeros, "min")
    finite = [e.frequency for e in peaks + dips if 0 < e.magnitude < math.inf]
    return np.unique(np.concatenate([grid, finite])), peaks, dips


@checked(sys=SYSTEM_RULE, w_min=POSITIVE, w_max=_W_MAX, output=SIGNAL_RULE, input=SIGNAL_RULE)
def resolved_response(sys: ct.LTI, w_min: float, w_max: float, output=None,
                      input=None) -> ResolvedResponse:
    """One channel of ``sys`` on a resolving grid over ``[w_min, w_max]`` (rad/s), with its
    exact peaks and dips (their frequencies added to the grid).

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
    w_min, w_max : float
        Range, rad/s.
    output, input : str or int, optional
        The channel (name or index; default the first).
    """
    lo, hi = _check_range("resolved_response", w_min, w_max)
    siso = _siso(sys, output, input, "resolved_response")
    grid, peaks, dips = _exact(siso, lo, hi)
    return ResolvedResponse(grid, frequency_response(siso, grid, 0, 0), peaks, dips)


_SAMPLING_GRID = Rule("an ascending 1-D array of at least 2 finite frequencies > 0 (rad/s)",
                      array(ndim=1, gt=0, increasing=True, min_size=2).test)


@checked(sys=SYSTEM_RULE, omega=_SAMPLING_GRID, grid=text(), output=SIGNAL_RULE,
         input=SIGNAL_RULE)
def sampled_response(sys: ct.LTI, omega, grid: str, output=None, input=None) -> ResolvedResponse:
    """One channel on the given grid ``omega`` (rad/s) named ``grid``, with the exact extrema
    of :func:`resolved_response` over ``[omega[0], omega[-1]]`` beside it."""
    if grid == "resolved":
        reject("sampled_response", "grid", "the name of the sampling grid (not 'resolved')", grid)
    siso = _siso(sys, output, input, "sampled_response")
    _, peaks, dips = _exact(siso, omega[0], omega[-1])
    return ResolvedResponse(omega, frequency_response(siso, omega, 0, 0), peaks, dips, grid)


def resolved_matrix(sys: ct.LTI, w_min: float,
                    w_max: float) -> tuple[tuple[ResolvedResponse, ...], ...]:
    """Every channel of ``sys`` resolved: ``out[i][j]`` is output ``i`` per input ``j``."""
    return tuple(tuple(resolved_response(sys, w_min, w_max, i, j) for j in range(sys.ninputs))
                 for i in range(sys.noutputs))


_GAINS = Rule("an ascending 1-D array of at least 2 finite gains >= 0",
              array(ndim=1, ge=0, increasing=True, min_size=2).test)


def refine_gains(gains, roots_of, max_step: float, max_rounds: int = 24) -> np.ndarray:
    """Root-locus gains refined until no root moves more than ``max_step`` between neighbours.

    Between neighbouring gains whose root sets are further apart than ``max_step`` (1/s) the
    midpoint is inserted (geometric for positive gains), up to ``max_rounds`` times; near a
    breakaway the roots move like the square root of the gain, so the points crowd there.

    Parameters
    ----------
    gains : array_like
        Ascending gains (>= 0).
    roots_of : callable
        ``roots_of(gains)`` gives the roots for each gain, shape ``(len(gains), n)``.
    max_step : float
        Largest move of a root between neighbouring gains, 1/s.
    """
    g = _GAINS("refine_gains", "gains", gains)
    for _ in range(max_rounds):
        R = np.asarray(roots_of(g))
        d = np.abs(R[:-1, :, None] - R[1:, None, :])
        gap = np.maximum(d.min(axis=2).max(axis=1), d.min(axis=1).max(axis=1))
        wide = np.flatnonzero(gap > max_step)
        if wide.size == 0:
            break
        a, b = g[wide], g[wide + 1]
        mid = np.where(a > 0, np.sqrt(a * np.maximum(b, a)), 0.5 * (a + b))
        g = np.unique(np.concatenate([g, mid]))
    return g
