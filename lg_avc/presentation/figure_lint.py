"""Checks of a figure before it is saved: what a reader must be able to read.

:func:`lint_figure` returns the problems it finds (an empty list for a clean
figure). :func:`lg_avc.presentation.save_figure` raises on them when the
environment variable ``LG_AVC_FIGURE_LINT`` is ``1`` (the test suite sets it, so
nbval fails on a figure that does not pass). The rules:

1. every text (titles, labels, drawn tick labels, annotations) and every legend
   lies inside the canvas (to 2 pixels at the resolution of the saved file: a
   legend frame that touches the edge passes, a cut text does not);
2. no legend overlaps another legend or a title, and no title overlaps an axis
   label (a secondary axis's label under a title, for instance);
3. every axis with numeric tick labels has a label that ends with its unit in
   brackets, ``"Frequency (rad/s)"``, ``"(1)"`` for a pure number, or with a
   counting unit (``"PRA cycle"``); categorical axes (named ticks) are exempt, and
   so is an unlabelled axis shared with a labelled one;
4. on an axis declared a magnitude axis (:func:`register_magnitude_axes`, done by
   :func:`lg_avc.presentation.bode_axes` and friends) every curve is a
   registered frequency response (:func:`register_curve`); on a resolved curve
   every local maximum drawn lies within :data:`PEAK_TOLERANCE_DB` of the exact
   peak next to it and every exact peak on the axis is drawn to that
   tolerance; an exact peak above the axis (an undamped one, or one cut off by
   the limits) carries a mark with its value (:func:`register_peak_mark`); a
   curve sampled on a coarse grid names the grid in its label or its axes'
   title.

The registries hold weak references: a closed figure leaves nothing behind.
"""

from __future__ import annotations

import math
import re
import weakref

import matplotlib as mpl
import numpy as np
from matplotlib.artist import Artist
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from lg_avc.core.validation import POSITIVE, array, checked, flag, instance, text

__all__ = ["lint_figure", "PEAK_TOLERANCE_DB", "register_curve", "registered_peaks",
           "register_magnitude_axes", "register_peak_mark", "COUNTING_UNITS", "has_unit"]

#: Largest allowed difference between a drawn local maximum and the exact peak, dB.
PEAK_TOLERANCE_DB = 0.5

_CURVES: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()
_MAGNITUDE_AXES: "weakref.WeakSet" = weakref.WeakSet()
_MARKS: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()

_PIXELS = 1.5          # overlap below this many pixels is not an overlap
_MARGIN = 0.0          # texts and legends stay on the canvas


_LINE = instance(Line2D, "a matplotlib Line2D")


@checked(line=_LINE, peaks_x=array(nonempty=False), peaks_db=array(nonempty=False, finite=False),
         grid=text())
def register_curve(line, peaks_x, peaks_db, grid: str = "resolved") -> None:
    """Declare ``line`` a magnitude curve with exact peaks at ``(peaks_x, peaks_db)``.

    Parameters
    ----------
    line : matplotlib.lines.Line2D
        Its data are the drawn frequencies and magnitudes (dB).
    peaks_x, peaks_db : array_like
        The exact peaks in the same coordinates (``inf`` for an unbounded peak).
    grid : str
        ``"resolved"``, or the name of the coarse grid the curve is sampled on.
    """
    _CURVES[line] = (peaks_x, peaks_db, grid)


@checked(line=_LINE)
def registered_peaks(line):
    """``(peaks_x, peaks_db)`` registered for ``line`` by :func:`register_curve`, or ``None``."""
    entry = _CURVES.get(line)
    return None if entry is None else entry[:2]


def register_magnitude_axes(*axes) -> None:
    """Declare that every curve drawn on these axes is a registered magnitude curve."""
    for ax in axes:
        _MAGNITUDE_AXES.add(ax)


@checked(artist=instance(Artist, "a matplotlib Artist"), ax=instance(Axes, "matplotlib Axes"),
         x=POSITIVE)
def register_peak_mark(artist, ax, x: float) -> None:
    """Declare ``artist`` the mark of the off-axis exact peak at frequency ``x`` on ``ax``."""
    _MARKS[artist] = (ax, x)


_UNIT = re.compile(r"(\((?:[^()]|\([^()]*\))+\)|\[[^\[\]]+\])\s*$")

#: A label that ends with one of these words counts in that unit ("PRA cycle").
COUNTING_UNITS = ("cycle", "cycles")


@checked(label=text(nonempty=False))
def has_unit(label: str) -> bool:
    """True if ``label`` ends with a unit in brackets (``"(rad/s)"``, ``"(dB re 1 m/N)"``,
    ``"(1)"``) or with a counting unit of :data:`COUNTING_UNITS` (``"PRA cycle"``)."""
    label = label.strip()
    return bool(_UNIT.search(label)) or label.split(" ")[-1] in COUNTING_UNITS


def _all_axes(fig):
    out, todo = [], list(fig.axes)
    while todo:
        ax = todo.pop(0)
        if ax in out:
            continue
        out.append(ax)
        todo.extend(getattr(ax, "child_axes", []))
    return out


def _tick_labels(axis) -> list:
    """The major tick labels the axis draws: shown, and at a tick inside the view interval."""
    lo, hi = sorted(axis.get_view_interval())
    scale = axis.get_transform()
    a, b = scale.transform([lo, hi])
    tol = 1e-9 * max(1.0, abs(b - a))
    out = []
    for tick, loc in zip(axis.get_major_ticks(), axis.get_majorticklocs()):
        t = scale.transform([loc])[0]
        if np.isfinite(t) and a - tol <= t <= b + tol:
            out += [lab for lab in (tick.label1, tick.label2) if _shown(lab)]
    return out


def _inside(bbox, canvas) -> bool:
    return (bbox.x0 >= canvas.x0 + _MARGIN and bbox.y0 >= canvas.y0 + _MARGIN
            and bbox.x1 <= canvas.x1 - _MARGIN and bbox.y1 <= canvas.y1 - _MARGIN)


def _overlap(a, b) -> bool:
    return (min(a.x1, b.x1) - max(a.x0, b.x0) > _PIXELS
            and min(a.y1, b.y1) - max(a.y0, b.y0) > _PIXELS)


def _shown(text) -> bool:
    return text.get_visible() and bool(text.get_text().strip())


def _name(ax) -> str:
    title = ax.title.get_text() or ax.yaxis.label.get_text() or ax.xaxis.label.get_text()
    return f"axes {title!r}" if title else "an untitled axes"


def _titles(fig):
    out = [(f"title {t.get_text()!r}", t) for ax in _all_axes(fig)
           for t in (ax.title, ax._left_title, ax._right_title)]
    if fig._suptitle is not None and _shown(fig._suptitle):
        out.append((f"suptitle {fig._suptitle.get_text()!r}", fig._suptitle))
    return [(n, t) for n, t in out if _shown(t)]


def _legends(fig):
    legends = [ax.get_legend() for ax in _all_axes(fig)] + list(fig.legends)
    return [lg for lg in legends if lg is not None and lg.get_visible()]


def _canvas_rules(fig, renderer) -> list[str]:
    canvas = fig.bbox
    problems = []
    for ax in _all_axes(fig):
        if not ax.get_visible():
            continue
        texts = [ax.title, ax._left_title, ax._right_title, ax.xaxis.label, ax.yaxis.label,
                 *ax.texts, *_tick_labels(ax.xaxis), *_tick_labels(ax.yaxis)]
        for t in texts:
            if _shown(t) and not _inside(t.get_window_extent(renderer), canvas):
                problems.append(f"text {t.get_text()!r} of {_name(ax)} is outside the canvas")
    for t in fig.texts + ([fig._suptitle] if fig._suptitle is not None else []):
        if _shown(t) and not _inside(t.get_window_extent(renderer), canvas):
            problems.append(f"figure text {t.get_text()!r} is outside the canvas")
    for lg in _legends(fig):
        if not _inside(lg.get_window_extent(renderer), canvas):
            problems.append("a legend is outside the canvas")
    return problems


def _overlap_rules(fig, renderer) -> list[str]:
    problems = []
    legends = [lg.get_window_extent(renderer) for lg in _legends(fig)]
    for i in range(len(legends)):
        for j in range(i + 1, len(legends)):
            if _overlap(legends[i], legends[j]):
                problems.append("two legends overlap")
    titles = [(n, t.get_window_extent(renderer)) for n, t in _titles(fig)]
    for name, box in titles:
        if any(_overlap(box, lg) for lg in legends):
            problems.append(f"a legend overlaps the {name}")
    labels = [(ax, ax_label) for ax in _all_axes(fig) for ax_label in (ax.xaxis.label, ax.yaxis.label)
              if ax.get_visible() and _shown(ax_label) and ax_label.get_visible()]
    for name, box in titles:
        for ax, lab in labels:
            if _overlap(box, lab.get_window_extent(renderer)):
                problems.append(f"the {name} overlaps the axis label {lab.get_text()!r}")
    return problems


_NUMBER = re.compile(r"^[-−+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?%?$|^[-−]?(\d+(\.\d+)?\\times)?10\^\{?[-−]?\d+\}?$")


def _numeric(text: str) -> bool:
    """True for a numeric tick label: ``"-40"``, ``"0.5"``, ``"$\\mathdefault{10^{-2}}$"``."""
    t = text.replace("$", "").replace("\\mathdefault", "").replace(" ", "")
    while t.startswith("{") and t.endswith("}"):
        t = t[1:-1]
    return bool(_NUMBER.match(t))


def _categorical(axis) -> bool:
    """Named ticks (case names, chapters): the tick labels are not numbers."""
    labels = _tick_labels(axis)
    return bool(labels) and not all(_numeric(t.get_text()) for t in labels)


def _unit_rules(fig) -> list[str]:
    problems = []
    for ax in _all_axes(fig):
        if not ax.get_visible() or not ax.axison:
            continue
        for which, axis in (("x", ax.xaxis), ("y", ax.yaxis)):
            if not axis.get_visible() or _categorical(axis):
                continue
            if not _tick_labels(axis):
                continue
            label = axis.get_label_text()
            shared = ax.get_shared_x_axes() if which == "x" else ax.get_shared_y_axes()
            siblings = [a for a in shared.get_siblings(ax) if a is not ax]
            if not label.strip() and any(has_unit(getattr(a, f"{which}axis").get_label_text())
                                         for a in siblings):
                continue          # a shared axis: its sibling carries the label (label_outer)
            if not has_unit(label):
                problems.append(f"the {which} axis of {_name(ax)} has no label with a unit "
                                f"in brackets (label {label!r})")
    return problems


def _local_maxima(y: np.ndarray) -> np.ndarray:
    a, b, c = y[:-2], y[1:-1], y[2:]
    return np.flatnonzero((b >= a) & (b > c) & np.isfinite(b)) + 1


def _curve(line) -> bool:
    """A drawn curve: visible, a line style, more than two points spread over x."""
    x = np.asarray(line.get_xdata(), dtype=float)
    x = x[np.isfinite(x)]
    drawn = line.get_visible() and line.get_linestyle() not in ("None", "none", " ", "")
    return bool(drawn and x.size > 2 and np.ptp(x) > 0)


def _resonance_rules(fig) -> list[str]:
    problems = []
    for ax in _all_axes(fig):
        lines = list(ax.get_lines())
        if ax in _MAGNITUDE_AXES:
            loose = [ln for ln in lines if _curve(ln) and ln not in _CURVES]
            for ln in loose:
                problems.append(f"{_name(ax)}: the curve {ln.get_label()!r} is not a registered "
                                "frequency response (use lg_avc.presentation.plot_magnitude)")
        lo_x, hi_x = sorted(ax.get_xlim())
        top = max(ax.get_ylim())
        marks = [x for art, (a, x) in _MARKS.items() if a is ax and art.get_visible()]
        for ln in lines:
            if ln not in _CURVES or not _curve(ln):
                continue
            px, pdb, grid = _CURVES[ln]
            label = ln.get_label()
            if grid != "resolved":
                if grid not in label and grid not in ax.title.get_text():
                    problems.append(f"{_name(ax)}: the curve {label!r} is sampled on {grid} but "
                                    "neither its label nor the title says so")
                continue
            x = np.asarray(ln.get_xdata(), dtype=float)
            y = np.asarray(ln.get_ydata(), dtype=float)
            keep = (x >= lo_x) & (x <= hi_x)
            inside = (px >= lo_x) & (px <= hi_x)
            for k in _local_maxima(np.where(keep, y, -np.inf)):
                if not inside.any():
                    problems.append(f"{_name(ax)}: {label!r} has a local maximum at {x[k]:.4g} but "
                                    "no exact peak is registered there")
                    continue
                j = np.argmin(np.abs(np.log(px[inside] / x[k])))
                exact = pdb[inside][j]
                if math.isinf(exact):
                    continue
                if abs(y[k] - exact) > PEAK_TOLERANCE_DB:
                    problems.append(f"{_name(ax)}: {label!r} draws a peak of {y[k]:.2f} dB at "
                                    f"{x[k]:.5g} where the exact peak is {exact:.2f} dB")
            for xp, yp in zip(px[inside], pdb[inside]):
                if yp > top:
                    if not any(abs(math.log(m / xp)) < 0.02 for m in marks):
                        value = "an unbounded" if math.isinf(yp) else f"a {yp:.1f} dB"
                        problems.append(f"{_name(ax)}: {label!r} has {value} peak at {xp:.4g} "
                                        "above the axis without a mark giving its value")
                    continue
                near = keep & (np.abs(np.log(x / xp)) < 1e-3)
                if not near.any() or abs(np.nanmax(y[near]) - yp) > PEAK_TOLERANCE_DB:
                    problems.append(f"{_name(ax)}: {label!r} does not draw its exact peak of "
                                    f"{yp:.2f} dB at {xp:.5g}")
    return problems


@checked(fig=instance(Figure, "a matplotlib Figure"), saved=flag())
def lint_figure(fig, saved: bool = False) -> list[str]:
    """Problems of ``fig`` under the rules of this module (empty if none).

    The figure is drawn once (without rendering to a file) at the resolution
    it will be saved with (``rcParams["savefig.dpi"]``), so that the positions
    of its texts and legends are those of the saved file; the axes positions
    are put back afterwards. Lint a figure once, when it is finished (as
    :func:`lg_avc.presentation.save_figure` does): after a draw the layout
    engine starts from its previous solution, so a figure changed and linted
    again can show a layout that a single draw of the final figure would not.

    With ``saved=True`` the figure has just been saved with ``savefig`` at that
    resolution (its layout and texts are placed as in the file) and is linted as
    it stands, without drawing it again.
    """
    saved_dpi = mpl.rcParams["savefig.dpi"]
    dpi = fig.dpi if saved_dpi == "figure" else float(saved_dpi)
    original = fig.dpi
    # the layout engine starts from the axes' current positions: put them back afterwards,
    # so that the file saved after the lint is byte-for-byte the one saved without it
    positions = [(ax, ax.get_position(original=False).frozen()) for ax in _all_axes(fig)]
    fig.set_dpi(dpi)
    try:
        if not saved:
            fig.draw_without_rendering()
        renderer = fig.canvas.get_renderer()
        problems = (_canvas_rules(fig, renderer) + _overlap_rules(fig, renderer) + _unit_rules(fig)
                    + _resonance_rules(fig))
    finally:
        fig.set_dpi(original)
        for ax, position in positions:
            ax.set_position(position, which="active")
    return list(dict.fromkeys(problems))
