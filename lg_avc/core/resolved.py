"""Resonances and anti-resonances: from the roots, as true extrema of ``|H(j omega)|``, and
on a resonance-resolving frequency grid, rad/s.

The in-phase mode of the AVC model is damped about 1.4e-4 of critical: its half-power
bandwidth is far below the step of any plain grid, on which a drawn peak is an accident.
:func:`resolved_response` evaluates a channel on :func:`resolving_grid` (refined around every
oscillatory pole and zero) through its refined extrema, the exact peaks and dips.
"""

from __future__ import annotations

import control as ct
import dataclasses
import math
import numpy as np
from collections.abc import Mapping

from lg_avc.assumptions import RESOLVED_GRID
from lg_avc.core.frequency import _signal_index, frequency_response, lag_phase_deg, log_grid, magnitude_db
from lg_avc.core.validation import POSITIVE, ParameterError, Rule, SIGNAL_RULE, SYSTEM_RULE, array, checked, choice, integer, reject, text

__all__ = ["oscillatory_roots", "natural_frequencies", "damping_ratios", "resonance_frequencies",
           "antiresonance_frequencies", "sampled_extremum", "peak_search", "resolving_grid",
           "refine_extrema", "resolved_response", "sampled_response", "resolved_matrix",
           "refine_gains"]

_KIND = choice(("max", "min"))


def _band(value) -> tuple[float, float]:
    if isinstance(value, (str, bytes, Mapping)):
        raise TypeError
    lo, hi = value
    lo, hi = POSITIVE.test(lo), POSITIVE.test(hi)
    if not lo < hi:
        raise ValueError
    return lo, hi


#: A band ``(w_lo, w_hi)``, rad/s, ``0 < w_lo < w_hi``.
_BAND_RULE = Rule("a pair (low, high) of finite real numbers > 0 with low < high", _band)
_COMPLEX_ARRAY = array(dtype=complex, nonempty=False)


def _roots(value) -> np.ndarray:
    a = _COMPLEX_ARRAY.test(value)
    if a.ndim > 1:
        raise ValueError
    return np.atleast_1d(a)


#: Poles or zeros: a number or a 1-D array of finite complex numbers.
_ROOTS_RULE = Rule("a 1-D array of finite complex numbers (poles or zeros)", _roots)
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
class _Extremum:
    """A peak or dip of ``|H(j omega)|``: its ``frequency`` (rad/s), ``magnitude`` (``inf`` for an
    undamped pole, 0 for an undamped zero) and grid ``index`` (``None`` if refined)."""

    frequency: float
    magnitude: float
    index: int | None = None

    @property
    def magnitude_db(self) -> float:
        """``20 log10 |H|``, dB."""
        return float(magnitude_db(np.asarray(self.magnitude)))


def sampled_extremum(omega, H, band=None, kind: str = "max") -> _Extremum:
    """The extremum (``kind`` "max" or "min") of ``|H|`` among the points of the ascending grid
    ``omega`` (rad/s) inside the closed ``band`` (default the whole grid): what a plot drawn on
    the grid shows."""
    kind = _KIND("sampled_extremum", "kind", kind)
    omega, mag = np.asarray(omega, dtype=float), np.abs(np.asarray(H))
    lo, hi = (omega[0], omega[-1]) if band is None else _BAND_RULE("sampled_extremum", "band", band)
    inside = np.flatnonzero((omega >= lo) & (omega <= hi))
    if inside.size == 0:
        reject("sampled_extremum", "band", f"a band holding a point of omega "
               f"({omega[0]:.6g}..{omega[-1]:.6g} rad/s); there is no grid point in it", band)
    k = inside[np.argmax(mag[inside]) if kind == "max" else np.argmin(mag[inside])]
    return _Extremum(float(omega[k]), float(mag[k]), int(k))


def peak_search(sys: ct.LTI, band, kind: str = "max", output=None, input=None,
                rtol: float = 1e-10, max_iter: int = 60) -> _Extremum:
    """The true extremum of ``|H(j omega)|`` in ``band`` (rad/s), refined to ``rtol``.

    A dense grid plus points around every lightly damped pole (peak) or zero (dip) in the band,
    then a zoom on the best point; an undamped pole gives ``inf``, an undamped zero 0.
    """
    kind = _KIND("peak_search", "kind", kind)
    lo, hi = _BAND_RULE("peak_search", "band", band)
    siso = _siso(sys, output, input, "peak_search")
    roots = oscillatory_roots(siso.poles() if kind == "max" else siso.zeros())
    in_band = roots[(roots.imag >= lo) & (roots.imag <= hi)]
    undamped = in_band[np.abs(in_band.real) <= _UNDAMPED * np.abs(in_band)]
    if undamped.size:
        return _Extremum(float(undamped[0].imag), math.inf if kind == "max" else 0.0)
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
    return _Extremum(float(w[k]), float(mag[k]))


_W_MAX = Rule("a finite frequency > w_min (rad/s)", POSITIVE.test)   # > w_min: _check_range


def _check_range(owner: str, w_min: float, w_max: float) -> tuple[float, float]:
    if not w_max > w_min:
        reject(owner, "w_max", f"a finite frequency > w_min = {w_min:g} (rad/s)", w_max)
    return w_min, w_max


def _anchors(r: complex, finest: float) -> tuple[float, float, float]:
    """``(Im r, |r|, |Re r|)`` rounded (``|Re r|`` to two digits, the others to a tenth of the
    finest offset), so that roots equal to rounding give the same grid."""
    wn = abs(r)
    undamped = abs(r.real) <= _UNDAMPED * wn
    sigma = RESOLVED_GRID["undamped_offset"] * wn / finest if undamped else abs(r.real)
    sigma = float(f"{sigma:.2g}")
    quantum = 10.0 ** math.floor(math.log10(0.1 * finest * sigma))
    return round(r.imag / quantum) * quantum, round(wn / quantum) * quantum, sigma


def _upper_roots(roots) -> np.ndarray:
    roots = np.atleast_1d(np.asarray(roots, dtype=complex))
    return roots[roots.imag > 0]


@checked(roots=_ROOTS_RULE, w_min=POSITIVE, w_max=_W_MAX, points_per_decade=integer(ge=1),
         finest=POSITIVE, points_per_octave=integer(ge=1), reach=POSITIVE)
def resolving_grid(roots, w_min: float, w_max: float,
                   points_per_decade: int = RESOLVED_GRID["points_per_decade"],
                   finest: float = RESOLVED_GRID["finest"],
                   points_per_octave: int = RESOLVED_GRID["points_per_octave"],
                   reach: float = RESOLVED_GRID["reach"]) -> np.ndarray:
    """A logarithmic grid over ``[w_min, w_max]`` (rad/s) refined around every oscillatory root.

    Around each root ``r`` (``Im r > 0``; poles and zeros alike): ``Im r +- sigma
    geomspace(finest, D / sigma)``, ``sigma = |Re r|`` the half-power half-width (1/s), ``D``
    being ``reach`` base-grid steps, ``points_per_octave`` per factor two; plus ``Im r`` and
    ``|r|`` exactly. An undamped root is approached to ``undamped_offset |r|``
    (:data:`lg_avc.assumptions.RESOLVED_GRID`, the defaults), its singular point left out.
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
    """Refine unimodal brackets ``[left_i, right_i]`` (rad/s) to the extremum of ``magnitude``.

    Each step evaluates ``points`` frequencies per bracket in one call of ``magnitude(w)`` (an
    array in, the same shape out) and keeps the two intervals around the best, until every
    bracket is narrower than ``rtol`` times its frequency. Returns the frequencies and values.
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


@dataclasses.dataclass(frozen=True)
class _ResolvedResponse:
    """One channel's response ``H(j omega)`` on the grid ``frequency`` (rad/s unless rescaled),
    with every local maximum and minimum of ``|H|`` inside the range refined (``peaks``,
    ``dips``, ascending); ``grid`` is ``"resolved"`` or the name of the grid sampled."""

    frequency: np.ndarray
    response: np.ndarray
    peaks: tuple[_Extremum, ...]
    dips: tuple[_Extremum, ...]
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

    def highest_peak(self) -> _Extremum:
        """The largest of :attr:`peaks` (``ParameterError`` if there is none)."""
        if not self.peaks:
            raise ParameterError("the response has no peak in its frequency range")
        return max(self.peaks, key=lambda e: e.magnitude)

    def scaled(self, frequency: float = 1.0, gain: float = 1.0,
               frequency_unit: str | None = None) -> "_ResolvedResponse":
        """The response on the axis ``frequency * omega``, times ``gain``.

        Hz: ``scaled(1 / (2 pi), frequency_unit="Hz")``; Chapter III: ``scaled(1 / omega_op, k3, "1")``.
        """
        f = POSITIVE("ResolvedResponse.scaled", "frequency", frequency)
        move = lambda e: _Extremum(e.frequency * f, e.magnitude * abs(gain))  # noqa: E731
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
    """Exact extrema of ``|H|`` at the interior local extrema of ``mag`` on ``grid``."""
    a, b, c = mag[:-2], mag[1:-1], mag[2:]                    # a plateau counts once
    k = np.flatnonzero(((b >= a) & (b > c)) if kind == "max" else ((b <= a) & (b < c))) + 1
    singular = np.array([r.imag for r in _upper_roots(roots) if abs(r.real) <= _UNDAMPED * abs(r)])
    lo, hi = grid[k - 1], grid[k + 1]
    at = [singular[(singular >= a) & (singular <= b)] for a, b in zip(lo, hi)]
    out = [_Extremum(float(s[0]), math.inf if kind == "max" else 0.0) for s in at if s.size]
    smooth = np.array([s.size == 0 for s in at], dtype=bool)
    w, value = refine_extrema(_evaluator(siso), lo[smooth], hi[smooth], kind)
    out += [_Extremum(float(a), float(b)) for a, b in zip(w, value)]
    merged: list[_Extremum] = []
    for e in sorted(out, key=lambda e: e.frequency):
        if not (merged and abs(e.frequency - merged[-1].frequency) <= 1e-9 * e.frequency):
            merged.append(e)
    return tuple(merged)


def _exact(siso: ct.LTI, lo: float, hi: float) -> tuple[np.ndarray, tuple, tuple]:
    poles, zeros = (r[np.isfinite(r)] for r in (siso.poles(), siso.zeros()))  # no zeros at infinity
    grid = resolving_grid(np.concatenate([poles, zeros]), lo, hi)
    mag = _evaluator(siso)(grid)
    peaks = _extrema(siso, grid, mag, poles, "max")
    dips = _extrema(siso, grid, mag, zeros, "min")
    finite = [e.frequency for e in peaks + dips if 0 < e.magnitude < math.inf]
    return np.unique(np.concatenate([grid, finite])), peaks, dips


@checked(sys=SYSTEM_RULE, w_min=POSITIVE, w_max=_W_MAX, output=SIGNAL_RULE, input=SIGNAL_RULE)
def resolved_response(sys: ct.LTI, w_min: float, w_max: float, output=None,
                      input=None) -> _ResolvedResponse:
    """The channel ``output <- input`` (names or indices, default the first) of ``sys`` on a
    resolving grid over ``[w_min, w_max]`` (rad/s), through its exact peaks and dips."""
    lo, hi = _check_range("resolved_response", w_min, w_max)
    siso = _siso(sys, output, input, "resolved_response")
    grid, peaks, dips = _exact(siso, lo, hi)
    return _ResolvedResponse(grid, frequency_response(siso, grid, 0, 0), peaks, dips)


_SAMPLING_GRID = Rule("an ascending 1-D array of at least 2 finite frequencies > 0 (rad/s)",
                      array(ndim=1, gt=0, increasing=True, min_size=2).test)


@checked(sys=SYSTEM_RULE, omega=_SAMPLING_GRID, grid=text(), output=SIGNAL_RULE,
         input=SIGNAL_RULE)
def sampled_response(sys: ct.LTI, omega, grid: str, output=None, input=None) -> _ResolvedResponse:
    """One channel on the given grid ``omega`` (rad/s) named ``grid``, with the exact extrema
    of :func:`resolved_response` over ``[omega[0], omega[-1]]`` beside it."""
    if grid == "resolved":
        reject("sampled_response", "grid", "the name of the sampling grid (not 'resolved')", grid)
    siso = _siso(sys, output, input, "sampled_response")
    _, peaks, dips = _exact(siso, omega[0], omega[-1])
    return _ResolvedResponse(omega, frequency_response(siso, omega, 0, 0), peaks, dips, grid)


def resolved_matrix(sys: ct.LTI, w_min: float,
                    w_max: float) -> tuple[tuple[_ResolvedResponse, ...], ...]:
    """Every channel of ``sys`` resolved: ``out[i][j]`` is output ``i`` per input ``j``."""
    return tuple(tuple(resolved_response(sys, w_min, w_max, i, j) for j in range(sys.ninputs))
                 for i in range(sys.noutputs))


_GAINS = Rule("an ascending 1-D array of at least 2 finite gains >= 0",
              array(ndim=1, ge=0, increasing=True, min_size=2).test)


def refine_gains(gains, roots_of, max_step: float, max_rounds: int = 24) -> np.ndarray:
    """Ascending root-locus ``gains`` (>= 0) refined until no root of ``roots_of(gains)`` (shape
    ``(len(gains), n)``) moves more than ``max_step`` (1/s) between neighbours.

    Midpoints (geometric for positive gains) are inserted, up to ``max_rounds`` times; near a
    breakaway the roots move like the square root of the gain, so the points crowd there.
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
