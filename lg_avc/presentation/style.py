"""One figure style for the whole workbook, the thesis's line conventions, and
the generic plot helpers (Bode axes, transfer-matrix panels, pole-zero maps).

Line conventions (stated in sections 4.3.5, 4.4.8, 6.1, 6.2): 3BM dotted,
5BM dashed, 3BC solid. In the transfer-function figures (section 4.2.5) the
3BM and 3BC curves coincide and the thesis draws them as one solid line
("3BM & 3BC: ____, 5BM: ---"); :func:`case_style` with ``merged=True``.
A dotted spike narrower than its dots would vanish, so :func:`plot_magnitude`
draws a dotted curve over a thin solid one of the same colour and marks every
exact peak.

Magnitude curves are drawn from a :class:`lg_avc.ResolvedResponse`
(:func:`plot_magnitude`, :func:`plot_bode`, :func:`plot_transfer_matrix`),
which registers them with :mod:`lg_avc.presentation.figure_lint`: the lint
checks every drawn peak against the exact one. Phases are drawn in one
convention, :func:`lg_avc.lag_phase_deg`.

Call :func:`use_style` once at the top of a notebook; it sets matplotlib's
``rcParams`` explicitly (no import-time side effect).
"""

from __future__ import annotations

import math

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes

from lg_avc.core.frequency import lag_phase_deg, magnitude_db, phase_deg
from lg_avc.core.resolved import ResolvedResponse
from lg_avc.core.resonance import Extremum
from lg_avc.core.validation import (
    FINITE,
    POSITIVE,
    ParameterError,
    Rule,
    any_of,
    array,
    checked,
    choice,
    flag,
    instance,
    optional,
    pair,
    real,
    reject,
    text,
)
from lg_avc.presentation.figure_lint import (
    register_curve,
    register_magnitude_axes,
    register_peak_mark,
    registered_peaks,
)

__all__ = ["STYLE", "CASE_COLORS", "CASE_LINESTYLES", "use_style", "case_style", "bode_axes",
    "declare_magnitude_axes", "PHASE_CONVENTIONS", "PEAK_MARKER", "exact_peak_handle",
    "plot_magnitude", "plot_phase", "plot_bode", "set_magnitude_limits", "annotate_peak",
    "plot_with_jumps", "add_hz_axis",
    "plot_pole_zero", "transfer_matrix_axes", "plot_transfer_matrix"]


_AX = instance(Axes, "matplotlib Axes")

#: Bode axes: the (magnitude, phase) pair of bode_axes, or one magnitude Axes.
_AXES = any_of(_AX, pair(_AX, increasing=False))

#: A figure size, inches.
_FIGSIZE = pair(POSITIVE, increasing=False)

_RESPONSE = instance(ResolvedResponse, "a ResolvedResponse (lg_avc.resolved_response)")


def _color(value):
    if not mpl.colors.is_color_like(value):
        raise TypeError
    return value


#: A matplotlib colour (a name, "0.3", "#1f77b4", an RGB(A) tuple).
_COLOR = Rule("a matplotlib colour", _color)


def _panel_grid(value):
    if np.shape(value) != (2, 2) or not all(isinstance(ax, Axes) for ax in np.ravel(value)):
        raise TypeError
    return value


def _response_matrix(value):
    if np.shape(value) != (2, 2) or not all(isinstance(r, ResolvedResponse)
                                            for row in value for r in row):
        raise TypeError
    return value


#: rcParams applied by :func:`use_style`.
STYLE = {
    "figure.figsize": (7.0, 4.5),
    "figure.dpi": 100,
    "figure.constrained_layout.use": True,
    "savefig.dpi": 120,
    "font.size": 10,
    "axes.titlesize": 10,
    "axes.labelsize": 10,
    "legend.fontsize": 8.5,
    "axes.grid": True,
    "grid.alpha": 0.35,
    "grid.linewidth": 0.6,
    "lines.linewidth": 1.5,
    "axes.prop_cycle": mpl.cycler(color=["#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                         "#ff7f0e", "#8c564b", "#e377c2", "#7f7f7f"]),
    "image.cmap": "viridis",
    "svg.hashsalt": "lg-avc",
}


#: Colours per driven-force case (the line style carries the thesis convention).
CASE_COLORS = {"3BM": "#1f77b4", "5BM": "#d62728", "3BC": "#2ca02c", "3BM & 3BC": "#1f77b4"}


#: The thesis's line styles per case.
CASE_LINESTYLES = {"3BM": ":", "5BM": "--", "3BC": "-", "3BM & 3BC": "-"}


def use_style() -> None:
    """Apply :data:`STYLE` to matplotlib's ``rcParams``."""
    mpl.rcParams.update(STYLE)


@checked(case=choice(("3BM", "5BM", "3BC")), merged=flag())
def case_style(case: str, merged: bool = False) -> dict:
    """Line keyword arguments for a driven-force case.

    Parameters
    ----------
    case : {"3BM", "5BM", "3BC"}
    merged : bool
        If true, 3BM and 3BC share the solid line labelled "3BM & 3BC" (the
        transfer-function figures of section 4.2.5).
    """
    if merged and case in ("3BM", "3BC"):
        case = "3BM & 3BC"
    return {"color": CASE_COLORS[case], "linestyle": CASE_LINESTYLES[case], "label": case}


def declare_magnitude_axes(*axes) -> None:
    """Declare magnitude axes: the figure lint then requires every curve on them to be
    drawn by :func:`plot_magnitude` (resolved, or sampled on a named grid)."""
    register_magnitude_axes(*axes)


@checked(magnitude_unit=text(), figsize=_FIGSIZE, title=optional(text()))
def bode_axes(magnitude_unit: str = "dB re 1 m per unit input", figsize=(7.0, 5.5),
              title: str | None = None):
    """A figure with magnitude (dB) and phase (deg) axes over rad/s.

    The magnitude axis is declared (:func:`declare_magnitude_axes`) and is the
    taller of the two, so that its label fits beside it.

    Returns
    -------
    fig, (ax_mag, ax_phase)
    """
    fig, (ax_mag, ax_phase) = plt.subplots(2, 1, sharex=True, figsize=figsize, height_ratios=[3, 2])
    ax_mag.set_xscale("log")
    ax_mag.set_ylabel(f"Magnitude ({magnitude_unit})")
    ax_phase.set_ylabel("Phase (deg)")
    ax_phase.set_xlabel("Frequency (rad/s)")
    if title:
        ax_mag.set_title(title)
    declare_magnitude_axes(ax_mag)
    return fig, (ax_mag, ax_phase)


#: Phase conventions of :func:`plot_bode`.
PHASE_CONVENTIONS = ("unwrapped", "lag")


#: Marker drawn at every exact peak of a resolved curve.
PEAK_MARKER = {"marker": "o", "markersize": 4.5, "markerfacecolor": "none", "markeredgewidth": 1.0,
               "linestyle": "none"}


@checked(color=_COLOR)
def exact_peak_handle(color: str = "0.3"):
    """A legend entry for the exact-peak markers of :func:`plot_magnitude`."""
    return mpl.lines.Line2D([], [], color=color, label="exact peak", **PEAK_MARKER)


def _phase_values(response, phase: str) -> np.ndarray:
    if phase not in PHASE_CONVENTIONS:
        raise ParameterError(f"phase must be one of {PHASE_CONVENTIONS}; got {phase!r}")
    H = response.response if isinstance(response, ResolvedResponse) else response
    return lag_phase_deg(H) if phase == "lag" else phase_deg(H)


@checked(ax=_AX, response=_RESPONSE, peaks=flag())
def plot_magnitude(ax, response: ResolvedResponse, peaks: bool = True, **line_kwargs):
    """Draw ``20 log10 |H|`` of a resolved (or sampled) response and register it for the lint.

    Parameters
    ----------
    ax : Axes
        Set to a logarithmic frequency axis.
    response : ResolvedResponse
        From :func:`lg_avc.resolved_response` (or :func:`lg_avc.sampled_response`,
        whose grid name must then appear in the label or the title).
    peaks : bool
        Mark every exact peak with :data:`PEAK_MARKER` in the line's colour.
    **line_kwargs
        Passed to :meth:`Axes.plot`. A dotted line (the thesis's 3BM) is drawn
        over a thin solid line of the same colour, so that a spike narrower
        than the dots stays visible.

    Returns
    -------
    list of Line2D
        The curve (first) and, for a dotted line, its solid underlay.
    """
    ax.set_xscale("log")
    x, y = response.frequency, response.magnitude_db
    px = np.array([e.frequency for e in response.peaks])
    pdb = np.array([e.magnitude_db for e in response.peaks])
    lines = ax.plot(x, y, **line_kwargs)
    line = lines[0]
    register_curve(line, px, pdb, response.grid)
    if line.get_linestyle() == ":":
        under = ax.plot(x, y, color=line.get_color(), linestyle="-", linewidth=0.5, alpha=0.7,
                        label="_nolegend_", zorder=line.get_zorder() - 0.1)[0]
        register_curve(under, px, pdb, response.grid)
        lines.append(under)
    if peaks and response.resolved:
        finite = np.isfinite(pdb)
        ax.plot(px[finite], pdb[finite], color=line.get_color(), label="_nolegend_", **PEAK_MARKER)
    return lines


@checked(ax=_AX, response=_RESPONSE, phase=choice(PHASE_CONVENTIONS))
def plot_phase(ax, response: ResolvedResponse, phase: str = "lag", **line_kwargs):
    """Draw the phase (deg) of a response in one of :data:`PHASE_CONVENTIONS`."""
    ax.set_xscale("log")
    return ax.plot(response.frequency, _phase_values(response, phase), **line_kwargs)


@checked(axes=_AXES, response=any_of(_RESPONSE, array(ndim=1, ge=0)),
         H=optional(array(ndim=1, dtype=complex, finite=False)), phase=choice(PHASE_CONVENTIONS),
         peaks=flag())
def plot_bode(axes, response, H=None, phase: str = "lag", peaks: bool = True, **line_kwargs):
    """Draw the magnitude (dB) and the phase (deg) of a response on a pair of axes.

    Parameters
    ----------
    axes : (Axes, Axes) or Axes
        ``(ax_mag, ax_phase)``, or a single axis for magnitude only.
    response : ResolvedResponse or ndarray
        A response from :func:`lg_avc.resolved_response` (drawn with
        :func:`plot_magnitude`); or frequencies in rad/s with ``H`` the complex
        response on them (a plain curve, which a declared magnitude axis refuses).
    phase : {"lag", "unwrapped"}
        ``"lag"`` (the convention of every Bode figure, :func:`lg_avc.lag_phase_deg`):
        continuous, an undamped half-turn drawn as a lag, starting in
        (-270, 90] deg; ``"unwrapped"``: :func:`lg_avc.phase_deg`.
    peaks : bool
        Mark the exact peaks (resolved responses only).
    """
    if not isinstance(response, ResolvedResponse) and (H is None or H.shape != response.shape):
        reject("plot_bode", "H", f"the complex response on the {response.size} frequencies given "
               "as response", H)
    if isinstance(axes, (tuple, list, np.ndarray)):
        ax_mag, ax_phase = axes
    else:
        ax_mag, ax_phase = axes, None
    if isinstance(response, ResolvedResponse):
        lines = plot_magnitude(ax_mag, response, peaks, **line_kwargs)
        omega, values = response.frequency, _phase_values(response, phase)
    else:
        omega = np.asarray(response, dtype=float)
        lines = ax_mag.semilogx(omega, magnitude_db(H), **line_kwargs)
        values = _phase_values(np.asarray(H), phase)
    if ax_phase is not None:
        style = {k: v for k, v in line_kwargs.items() if k != "label"}
        ax_phase.semilogx(omega, values, **style)
        if lines[0].get_linestyle() == ":":
            ax_phase.semilogx(omega, values, color=lines[0].get_color(), linestyle="-",
                              linewidth=0.5, alpha=0.7, zorder=lines[0].get_zorder() - 0.1)
    return lines


@checked(ax=_AX, bottom=optional(FINITE), top=optional(FINITE))
def set_magnitude_limits(ax, bottom: float | None = None, top: float | None = None) -> None:
    """Set the magnitude limits (dB) and mark every exact peak above the top with its value.

    Each resolved curve on ``ax`` whose exact peak lies above ``top`` (an
    undamped resonance, ``inf``, or a level cut off by the limits) gets a
    caret at the top edge and its value ("∞" or "60.7 dB") in the curve's
    colour; marks within a factor of two in frequency are stacked.
    """
    ax.set_ylim(bottom, top)
    top = ax.get_ylim()[1]
    lo, hi = sorted(ax.get_xlim())
    done: set[tuple[str, float]] = set()
    placed: list[float] = []
    for line in ax.get_lines():
        peaks = registered_peaks(line)
        if peaks is None:
            continue
        for x, db in zip(*peaks):
            key = (str(line.get_color()), round(math.log(x), 6))
            if not (lo <= x <= hi and db > top) or key in done:
                continue
            done.add(key)
            level = sum(abs(math.log(x / other)) < math.log(2.0) for other in placed)
            placed.append(x)
            text = "∞" if math.isinf(db) else f"{db:.1f} dB"
            mark = ax.annotate(f"▲ {text}", xy=(x, 1.0), xycoords=("data", "axes fraction"),
                               xytext=(-3.5, -7 - 10 * level), textcoords="offset points",
                               fontsize=8, color=line.get_color(), ha="left", va="center")
            register_peak_mark(mark, ax, x)


@checked(ax=_AX, response=_RESPONSE, peak=optional(instance(Extremum)), color=optional(_COLOR),
         offset=pair(FINITE, increasing=False), unit=text(nonempty=False))
def annotate_peak(ax, response: ResolvedResponse, peak=None, color=None, offset=(6, 0),
                  unit: str = "dB", **text_kwargs):
    """Write the exact value of one peak (default the highest) next to its marker.

    ``offset`` is in points from the peak; the text is in the colour ``color``.
    """
    e = response.highest_peak() if peak is None else peak
    value = "∞" if math.isinf(e.magnitude) else f"{e.magnitude_db:.1f} {unit}"
    kwargs = dict(fontsize=7.5, color=color, va="center", ha="left" if offset[0] >= 0 else "right")
    kwargs.update(text_kwargs)
    return ax.annotate(value, (e.frequency, e.magnitude_db), xytext=offset,
                       textcoords="offset points", **kwargs)


@checked(ax=_AX, x=array(ndim=1), y=array(ndim=1, gt=0, finite=False), ratio=real(gt=1))
def plot_with_jumps(ax, x, y, ratio: float = 1.15, **line_kwargs):
    """Draw ``y(x)`` as markers joined by lines except across jumps.

    Where ``y`` changes by more than the factor ``ratio`` between neighbours
    (the largest peak passing from one mode to another, say) the line is
    broken, so that a jump is not drawn as a transition (``y`` > 0, ``ratio`` > 1).
    """
    if y.shape != x.shape:
        reject("plot_with_jumps", "y", f"a 1-D array of the shape of x {x.shape}, values > 0", y)
    jump = np.abs(np.log(y[1:] / y[:-1])) > math.log(ratio)
    cut = np.flatnonzero(jump) + 1
    xs, ys = np.insert(x, cut, np.nan), np.insert(y, cut, np.nan)
    kwargs = dict(line_kwargs)
    kwargs.setdefault("marker", ".")
    kwargs.setdefault("markersize", 3)
    return ax.plot(xs, ys, **kwargs)


@checked(ax=_AX, label=text())
def add_hz_axis(ax, label: str = "Frequency (Hz)"):
    """A secondary frequency axis in Hz on top of an axis in rad/s."""
    top = ax.secondary_xaxis("top", functions=(lambda w: w / (2.0 * np.pi),
                                               lambda f: 2.0 * np.pi * f))
    top.set_xlabel(label)
    return top


@checked(ax=_AX, poles=array(dtype=complex, nonempty=False),
         zeros=array(dtype=complex, nonempty=False), label=text(nonempty=False),
         color=optional(_COLOR), pole_marker=text())
def plot_pole_zero(ax, poles, zeros=(), *, label: str = "", color=None,
                   pole_marker: str = "*"):
    """Poles as asterisks (``pole_marker``) and zeros as open circles (section 4.2.3)."""
    poles, zeros = np.asarray(poles), np.asarray(zeros)
    ax.plot(poles.real, poles.imag, linestyle="none", marker=pole_marker, markersize=10,
            color=color, label=f"poles {label}".strip())
    if zeros.size:
        ax.plot(zeros.real, zeros.imag, linestyle="none", marker="o", markersize=8,
                markerfacecolor="none", color=color, label=f"zeros {label}".strip())
    ax.axhline(0.0, color="0.5", linewidth=0.8)
    ax.axvline(0.0, color="0.5", linewidth=0.8)
    ax.set_xlabel("Real axis (1/s)")
    ax.set_ylabel("Imaginary axis (rad/s)")


_TF_NAMES = (("z11", "z12"), ("z21", "z22"))


@checked(quantity=choice(("magnitude", "phase")), figsize=_FIGSIZE, magnitude_unit=text())
def transfer_matrix_axes(quantity: str = "magnitude", figsize=(9.0, 6.5),
                         magnitude_unit: str = "dB re 1 m per unit input"):
    """A 2x2 grid, one panel per entry ``z_ij`` of the transfer matrix.

    Magnitude panels are declared (:func:`declare_magnitude_axes`).

    Parameters
    ----------
    quantity : {"magnitude", "phase"}
    """
    fig, axes = plt.subplots(2, 2, sharex=True, figsize=figsize)
    for i in range(2):
        for j in range(2):
            ax = axes[i, j]
            ax.set_xscale("log")
            ax.set_title(f"$z_{{{i + 1}{j + 1}}}$: $z_{i + 1}$ per unit $F_{j + 1}$")
            if i == 1:
                ax.set_xlabel("Frequency (rad/s)")
            ax.set_ylabel(f"Magnitude ({magnitude_unit})" if quantity == "magnitude"
                          else "Phase (deg)")
            if quantity == "magnitude":
                declare_magnitude_axes(ax)
    return fig, axes


@checked(axes=Rule("a 2x2 array of matplotlib Axes (transfer_matrix_axes)", _panel_grid),
         responses=Rule("a 2x2 nested sequence of ResolvedResponse (lg_avc.resolved_matrix)",
                        _response_matrix),
         quantity=choice(("magnitude", "phase")), phase=choice(PHASE_CONVENTIONS), peaks=flag())
def plot_transfer_matrix(axes, responses, quantity: str = "magnitude", phase: str = "lag",
                         peaks: bool = True, **line_kwargs) -> None:
    """Draw the magnitude (dB) or the phase (deg) of each entry of a resolved transfer matrix.

    ``responses[i][j]`` is the :class:`lg_avc.ResolvedResponse` of ``z_{i+1}``
    per ``F_{j+1}`` (see :func:`lg_avc.resolved_matrix`); only the first panel's
    curve carries the label.
    """
    for i in range(2):
        for j in range(2):
            kwargs = dict(line_kwargs) if (i, j) == (0, 0) else dict(line_kwargs, label=None)
            if quantity == "magnitude":
                plot_magnitude(axes[i, j], responses[i][j], peaks, **kwargs)
            else:
                _phase_panel(axes[i, j], responses[i][j], phase, kwargs)


def _phase_panel(ax, response, phase, kwargs) -> None:
    lines = plot_phase(ax, response, phase, **kwargs)
    if lines[0].get_linestyle() == ":":
        ax.semilogx(response.frequency, _phase_values(response, phase), color=lines[0].get_color(),
                    linestyle="-", linewidth=0.5, alpha=0.7, zorder=lines[0].get_zorder() - 0.1)
