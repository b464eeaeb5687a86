"""Resonances and anti-resonances: from the roots, as true extrema of
``|H(j omega)|``, and as a plot on a given grid shows them.

* exactly, from the roots: :func:`resonance_frequencies` (natural frequency
  ``|lambda|`` of each oscillatory pole pair) and
  :func:`antiresonance_frequencies` (``|z|`` of each oscillatory zero pair);
* as the true extremum of ``|H(j omega)|`` in a band, refined until the
  bracket is below a relative tolerance (:func:`peak_search`; an undamped
  pole gives an unbounded peak, an undamped zero a zero dip);
* as what a plot drawn on a given grid shows (:func:`sampled_extremum`).
"""

from __future__ import annotations

import dataclasses
import math

import control as ct
import numpy as np

from lg_avc.core.arguments import BAND_RULE, GRID_RULE, ROOTS_RULE, SIGNAL_RULE, SYSTEM_RULE
from lg_avc.core.frequency import frequency_response, magnitude_db, signal_index
from lg_avc.core.validation import (
    ParameterError,
    array,
    checked,
    choice,
    integer,
    optional,
    real,
    reject,
    text,
)

__all__ = ["oscillatory_roots", "natural_frequencies", "damping_ratios", "siso_channel",
    "resonance_frequencies", "antiresonance_frequencies", "Extremum", "sampled_extremum",
    "peak_search"]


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

