"""Resonances and anti-resonances: from the roots, as true extrema of
``|H(j omega)|``, and as a plot on a given grid shows them.

* exactly, from the roots: :func:`resonance_frequencies` (natural frequency
  ``|lambda|`` of each oscillatory pole pair) and
  :func:`antiresonance_frequencies` (``|z|`` of each oscillatory zero pair);
* as the true extremum of ``|H(j omega)|`` in a band, refined until the
  bracket is below a relative tolerance (:func:`peak_search`; an undamped
  pole gives an unbounded peak, an undamped zero a zero dip);
* as what a plot drawn on a given grid shows (:func:`sampled_extremum`).

Resonance-resolving frequency responses: grids that contain every resonance
and anti-resonance of a system, and the exact peaks and dips on them.

The in-phase mode of the AVC model has a damping ratio of about 1.4e-4, so its
half-power bandwidth (``2 |Re lambda|``, about 8e-4 rad/s for 3BM) is far below
the spacing of any logarithmic grid a figure can afford. On such a grid the
drawn peak is an accident of where the points fall. :func:`resolving_grid`
adds, around every oscillatory pole and zero ``r``, points at
``Im r +- |Re r| * geomspace(finest, ...)`` out to a few base-grid steps, and
the root frequencies ``Im r`` and ``|r|`` themselves; :func:`resolved_response`
evaluates one channel on it, refines every local extremum of ``|H|`` to a
relative ``1e-10`` in frequency (:func:`refine_extrema`) and puts the refined
frequencies into the grid, so the drawn curve passes through the exact peaks.
:func:`sampled_response` is the same channel on a given grid (MATLAB's
``logspace`` where the thesis's data tips are reproduced) with the exact
extrema beside it; :func:`refine_gains` does for a root locus what the grid
does for a Bode plot (gains refined where the poles move fast).

Frequencies in rad/s unless a :class:`ResolvedResponse` has been rescaled.
"""

from __future__ import annotations

import control as ct
import dataclasses
import math
import numbers
import numpy as np

from lg_avc.assumptions import RESOLVED_GRID
from lg_avc.core.frequency import frequency_response, lag_phase_deg, log_grid, magnitude_db, signal_index
from lg_avc.core.validation import BAND_RULE, FINITE, GRID_RULE, POSITIVE, ParameterError, ROOTS_RULE, Rule, SIGNAL_RULE, SYSTEM_RULE, array, checked, choice, function, integer, optional, real, reject, text

__all__ = ["oscillatory_roots", "natural_frequencies", "damping_ratios", "siso_channel", "resonance_frequencies", "antiresonance_frequencies", "Extremum", "sampled_extremum", "peak_search", "resolving_grid", "refine_extrema", "ResolvedResponse", "resolved_response", "sampled_response", "resolved_matrix", "refine_gains"]


def _roots(roots) -> np.ndarray:
    roots = np.atleast_1d(np.asarray(roots, dtype=complex))
    if roots.ndim != 1 or not np.all(np.isfinite(roots)):
        raise ParameterError("roots must be a 1-D array of finite complex numbers")
    return roots


@checked(roots=ROOTS_RULE)
def oscillatory_roots(roots) -> np.ndarray:
    """The roots with positive imaginary part (one of each conjugate pair), by ``|r|``.

    Real roots (no oscillation, no resonance peak) are left out.
    """
    roots = _roots(roots)
    upper = roots[roots.imag > 0]
    return upper[np.argsort(np.abs(upper), kind="stable")]


@checked(roots=ROOTS_RULE)
def natural_frequencies(roots) -> np.ndarray:
    """Natural frequencies ``|r|`` (rad/s) of the oscillatory roots, ascending.

    For a pole pair ``-zeta w_n +- j w_n sqrt(1 - zeta^2)`` this is ``w_n``,
    what MATLAB's ``damp`` reports.
    """
    return np.abs(oscillatory_roots(roots))


@checked(roots=ROOTS_RULE)
def damping_ratios(roots) -> np.ndarray:
    """Damping ratios ``-Re r / |r|`` of the oscillatory roots (order of :func:`natural_frequencies`)."""
    upper = oscillatory_roots(roots)
    return -upper.real / np.abs(upper)


@checked(sys=SYSTEM_RULE, output=SIGNAL_RULE, input=SIGNAL_RULE, owner=text())
def siso_channel(sys: ct.LTI, output=None, input=None, owner: str = "siso_channel") -> ct.LTI:
    """The SISO channel ``output <- input`` of ``sys`` (``sys`` itself if SISO).

    ``output`` and ``input`` are signal names or indices (default the first);
    ``owner`` names the function in the error for an unknown signal.
    """
    if sys.noutputs == 1 and sys.ninputs == 1:
        return sys
    return sys[signal_index(sys.output_index, output, "output", sys, owner),
               signal_index(sys.input_index, input, "input", sys, owner)]


@checked(sys=SYSTEM_RULE)
def resonance_frequencies(sys: ct.LTI) -> np.ndarray:
    """Natural frequencies (rad/s) of the oscillatory poles of ``sys``, ascending."""
    return natural_frequencies(sys.poles())


@checked(sys=SYSTEM_RULE, output=SIGNAL_RULE, input=SIGNAL_RULE)
def antiresonance_frequencies(sys: ct.LTI, output=None, input=None) -> np.ndarray:
    """Natural frequencies (rad/s) of the oscillatory zeros of one channel, ascending.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
    output, input : str or int, optional
        The channel (default: the first; required to be meaningful for MIMO).
    """
    siso = siso_channel(sys, output, input, "antiresonance_frequencies")
    return natural_frequencies(siso.zeros())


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


@checked(
    omega=GRID_RULE,
    H=array(ndim=1, dtype=complex),
    band=optional(BAND_RULE),
    kind=choice(_KINDS),
)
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
    if mag.shape != omega.shape:
        reject("sampled_extremum", "H", f"a 1-D array of {omega.size} responses (one per point "
               "of omega)", H)
    lo, hi = (omega[0], omega[-1]) if band is None else _check_band(band)
    inside = np.flatnonzero((omega >= lo) & (omega <= hi))
    if inside.size == 0:
        reject("sampled_extremum", "band", f"a band holding a point of omega "
               f"({omega[0]:.6g}..{omega[-1]:.6g} rad/s); there is no grid point in it", band)
    k = inside[np.argmax(mag[inside]) if kind == "max" else np.argmin(mag[inside])]
    return Extremum(float(omega[k]), float(mag[k]), int(k))


@checked(
    sys=SYSTEM_RULE,
    band=BAND_RULE,
    kind=choice(_KINDS),
    output=SIGNAL_RULE,
    input=SIGNAL_RULE,
    rtol=real(gt=0, lt=1),
    max_iter=integer(ge=1),
)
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
    siso = siso_channel(sys, output, input, "peak_search")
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


#: Relative size of ``Re r`` below which a root counts as undamped (as :func:`peak_search`).
_UNDAMPED = 1e-13


#: The upper end of a frequency range (the rule checks > 0; ``> w_min`` is checked after).
_W_MAX = Rule("a finite frequency > w_min (rad/s)", POSITIVE.test)


def _check_range(owner: str, w_min: float, w_max: float) -> tuple[float, float]:
    """``(w_min, w_max)`` once each passed its rule: refuse ``w_max <= w_min``."""
    if not w_max > w_min:
        reject(owner, "w_max", f"a finite frequency > w_min = {w_min:g} (rad/s)", w_max)
    return w_min, w_max


def _anchors(r: complex, finest: float) -> tuple[float, float, float]:
    """``(Im r, |r|, |Re r|)`` rounded so that roots which agree to rounding (one model
    computed twice, or on another CPU's numeric kernels) give the same offsets.

    ``|Re r|`` is kept to two significant digits; ``Im r`` and ``|r|`` to a decimal
    quantum of a tenth of the finest offset ``finest |Re r|`` (a power of ten), so each
    anchor lies within 5 % of that offset of its root. An undamped root is rounded to a
    tenth of its approach distance (:data:`lg_avc.assumptions.RESOLVED_GRID`).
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
    """A logarithmic grid refined around every oscillatory root in ``[w_min, w_max]``.

    For each root ``r`` with ``Im r > 0`` (poles and zeros alike) the grid gets
    ``Im r +- sigma * geomspace(finest, D / sigma)`` with ``sigma = |Re r|``
    (the half-power half-width of a lightly damped resonance, 1/s) and ``D``
    ``reach`` base-grid steps at ``Im r``, ``points_per_octave`` points per
    factor two of offset, plus ``Im r`` and ``|r|`` (the natural frequency
    MATLAB's ``damp`` reports). The offsets are taken from ``Im r`` and ``|Re r|``
    rounded (to a twentieth of the finest offset, and to two digits), so that the grid
    does not move with the last bits of the roots; ``Im r`` and ``|r|`` are exact.
    An undamped root (``|Re r| <= 1e-13 |r|``)
    has an unbounded peak or a zero dip at ``Im r``: the grid approaches it to
    ``undamped_offset * |r|`` (:data:`lg_avc.assumptions.RESOLVED_GRID`) but
    leaves the singular point itself out.

    Parameters
    ----------
    roots : array_like of complex
        Poles and zeros (any order; the lower half plane and real roots are
        ignored).
    w_min, w_max : float
        Range, rad/s.
    points_per_decade : int
        Density of the base grid (:func:`lg_avc.log_grid`).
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
    base = log_grid(lo, hi, points_per_decade)
    step = 10.0 ** (1.0 / points_per_decade) - 1.0
    parts = [base]
    singular = []
    for r in _upper_roots(roots):
        w0, wn, sigma = _anchors(r, finest)
        if not (lo <= w0 <= hi or lo <= wn <= hi):
            continue
        undamped = abs(r.real) <= _UNDAMPED * abs(r)
        far = reach * step * w0
        if sigma * finest < far:
            n = int(math.ceil(math.log2(far / (sigma * finest)) * points_per_octave)) + 1
            offsets = np.geomspace(sigma * finest, far, n)
            parts += [w0 - offsets, w0 + offsets]
        if undamped:
            singular.append(w0)
        else:
            parts.append(np.array([r.imag, abs(r)]))    # the exact frequencies themselves
    grid = np.unique(np.concatenate(parts))
    grid = grid[(grid >= lo) & (grid <= hi)]
    for w0 in singular:
        grid = grid[np.abs(grid - w0) > 0.5 * RESOLVED_GRID["undamped_offset"] * w0]
    return grid


@checked(magnitude=function(), left=array(nonempty=False), right=array(nonempty=False),
         kind=choice(("max", "min")), rtol=POSITIVE, max_iter=integer(ge=1), points=integer(ge=3))
def refine_extrema(magnitude, left, right, kind: str = "max", rtol: float = 1e-10,
                   max_iter: int = 60, points: int = 41) -> tuple[np.ndarray, np.ndarray]:
    """Refine many brackets ``[left_i, right_i]`` to the extremum of ``magnitude`` in each.

    Each step evaluates ``points`` equally spaced frequencies in every bracket
    in one call of ``magnitude`` and keeps the two intervals around the best
    one, until every bracket is narrower than ``rtol`` times its frequency.
    The function is assumed unimodal in each bracket (a bracket made of the two
    grid neighbours of a local extremum of a resolving grid).

    Parameters
    ----------
    magnitude : callable
        ``magnitude(w)`` for an array ``w`` of any shape (rad/s) returns ``|H|``
        of the same shape.
    left, right : array_like, shape (m,)
        Brackets, rad/s.
    kind : {"max", "min"}
    rtol : float
        Relative width at which a bracket is done (> 0).
    max_iter : int
        Most refinement steps (>= 1).
    points : int
        Frequencies per bracket and step (>= 3: the bracket shrinks to two of
        ``points - 1`` intervals).

    Returns
    -------
    frequency, value : ndarray, shape (m,)
    """
    left = np.atleast_1d(np.asarray(left, dtype=float)).copy()
    right = np.atleast_1d(np.asarray(right, dtype=float)).copy()
    if left.shape != right.shape or np.any(~(right >= left)):
        reject("refine_extrema", "right", f"an array of the shape of left {left.shape} with "
               "right >= left (brackets, rad/s)", right)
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
    if kind == "max":
        hit = (b >= a) & (b > c)
    else:
        hit = (b <= a) & (b < c)
    return np.flatnonzero(hit) + 1


def _gain(value) -> complex:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Number):
        raise TypeError
    g = complex(value)
    if not (np.isfinite(g) and g != 0):
        raise ValueError
    return g


#: A non-zero finite gain, real or complex (returned as a complex number).
_GAIN = Rule("a finite non-zero real or complex number", _gain)


@dataclasses.dataclass(frozen=True)
class ResolvedResponse:
    """One channel's frequency response with its exact peaks and dips.

    Attributes
    ----------
    frequency : ndarray
        The grid (rad/s unless rescaled, see ``frequency_unit``).
    response : ndarray, complex
        ``H(j omega)`` on the grid (times ``gain`` if rescaled).
    peaks, dips : tuple of Extremum
        Every local maximum and minimum of ``|H|`` strictly inside the range,
        refined; ascending in frequency. An undamped pole gives a peak of
        ``inf``, an undamped zero a dip of ``0``.
    grid : str
        ``"resolved"`` for a resolving grid, otherwise the name of the grid the
        response was sampled on (e.g. ``"logspace(0, 2, 200)"``).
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
        """True if the grid resolves every extremum (a resolving grid)."""
        return self.grid == "resolved"

    @property
    def magnitude_db(self) -> np.ndarray:
        """``20 log10 |H|`` on the grid, dB."""
        return magnitude_db(self.response)

    @checked(upper=FINITE)
    def phase_deg(self, upper: float = 90.0) -> np.ndarray:
        """Phase on the grid in the lag convention (:func:`lg_avc.lag_phase_deg`), deg."""
        return lag_phase_deg(self.response, upper)

    @checked(frequency=POSITIVE)
    def index(self, frequency: float) -> int:
        """Index of the grid point nearest ``frequency`` (in log frequency).

        Every finite extremum is a grid point of a resolved response, so
        ``r.phase_deg()[r.index(r.dips[0].frequency)]`` is the phase at the dip.
        """
        return int(np.argmin(np.abs(np.log(self.frequency / frequency))))

    def highest_peak(self) -> Extremum:
        """The largest of :attr:`peaks`.

        Raises
        ------
        ParameterError
            If the response has no peak in its range.
        """
        if not self.peaks:
            raise ParameterError("the response has no peak in its frequency range")
        return max(self.peaks, key=lambda e: e.magnitude)

    @checked(frequency=POSITIVE, gain=_GAIN, frequency_unit=optional(text()))
    def scaled(self, frequency: float = 1.0, gain: float = 1.0,
               frequency_unit: str | None = None) -> "ResolvedResponse":
        """The same response on the frequency axis ``frequency * omega`` and times ``gain``.

        For a Hz axis, ``scaled(1 / (2 pi), frequency_unit="Hz")``; for the
        axis of Chapter III, ``scaled(1 / omega_op, k3, "1")``.
        """
        f, g = frequency, gain
        move = lambda e: Extremum(e.frequency * f, e.magnitude * abs(g))  # noqa: E731
        return dataclasses.replace(
            self, frequency=self.frequency * f, response=self.response * g,
            peaks=tuple(map(move, self.peaks)), dips=tuple(map(move, self.dips)),
            frequency_unit=self.frequency_unit if frequency_unit is None else frequency_unit)


#: A grid a response was sampled on: 1-D, ascending, at least two frequencies > 0 (rad/s).
_SAMPLING_GRID = Rule("an ascending 1-D array of at least 2 finite frequencies > 0 (rad/s)",
                      array(ndim=1, gt=0, increasing=True, min_size=2).test)

#: Gains of a root locus.
_GAINS = Rule("an ascending 1-D array of at least 2 finite gains >= 0",
              array(ndim=1, ge=0, increasing=True, min_size=2).test)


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
        if merged and abs(e.frequency - merged[-1].frequency) <= 1e-9 * e.frequency:
            continue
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
    """One channel of ``sys`` on a resolving grid, with its exact peaks and dips.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
    w_min, w_max : float
        Range, rad/s.
    output, input : str or int, optional
        The channel (signal name or index; default the first).

    Returns
    -------
    ResolvedResponse
        On :func:`resolving_grid` of the channel's poles and zeros, with every
        refined extremum frequency added to the grid.

    Raises
    ------
    ParameterError
        For a bad range or an unknown channel.
    """
    lo, hi = _check_range("resolved_response", w_min, w_max)
    siso = siso_channel(sys, output, input, "resolved_response")
    grid, peaks, dips = _exact(siso, lo, hi)
    return ResolvedResponse(grid, frequency_response(siso, grid, 0, 0), peaks, dips)


@checked(sys=SYSTEM_RULE, omega=_SAMPLING_GRID, grid=text(), output=SIGNAL_RULE,
         input=SIGNAL_RULE)
def sampled_response(sys: ct.LTI, omega, grid: str, output=None, input=None) -> ResolvedResponse:
    """One channel on a given grid (what a plot on that grid shows), with the exact extrema.

    Parameters
    ----------
    omega : array_like
        The grid, rad/s, ascending (for example MATLAB's ``logspace(0, 2, 200)``).
    grid : str
        Its name, as the figure labels it.

    The exact extrema are those of :func:`resolved_response` over
    ``[omega[0], omega[-1]]``, so a figure can mark them beside the sampled curve.
    """
    if grid == "resolved":
        reject("sampled_response", "grid", "the name of the sampling grid (not 'resolved')", grid)
    siso = siso_channel(sys, output, input, "sampled_response")
    _, peaks, dips = _exact(siso, omega[0], omega[-1])
    return ResolvedResponse(omega, frequency_response(siso, omega, 0, 0), peaks, dips, grid)


@checked(sys=SYSTEM_RULE, w_min=POSITIVE, w_max=_W_MAX)
def resolved_matrix(sys: ct.LTI, w_min: float,
                    w_max: float) -> tuple[tuple[ResolvedResponse, ...], ...]:
    """Every channel of ``sys`` resolved: ``out[i][j]`` is output ``i`` per input ``j``."""
    _check_range("resolved_matrix", w_min, w_max)
    return tuple(tuple(resolved_response(sys, w_min, w_max, i, j) for j in range(sys.ninputs))
                 for i in range(sys.noutputs))


@checked(gains=_GAINS, roots_of=function(), max_step=POSITIVE, max_rounds=integer(ge=0))
def refine_gains(gains, roots_of, max_step: float, max_rounds: int = 24) -> np.ndarray:
    """Gains of a root locus refined until no root moves more than ``max_step`` between neighbours.

    Between two neighbouring gains whose root sets are further apart than
    ``max_step`` (the largest distance from a root of one set to the nearest
    root of the other), the midpoint is inserted (geometric if both gains are
    positive); this repeats until every step is below ``max_step`` or
    ``max_rounds`` is reached. Near a breakaway point the roots move like the
    square root of the gain, so the refinement concentrates there.

    Parameters
    ----------
    gains : array_like
        Ascending gains (>= 0).
    roots_of : callable
        ``roots_of(gains)`` returns the roots for each gain, shape
        ``(len(gains), n)``, complex (e.g. :func:`lg_avc.poles_over_damping`).
    max_step : float
        Largest allowed move of a root between neighbouring gains (units of
        the complex plane, 1/s).
    """
    g = np.asarray(gains)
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
