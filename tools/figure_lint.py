"""The figure lint: what a reader must be able to read in every figure a notebook saves.

:func:`lint_figure` returns the problems of a figure (an empty list for a clean one).
:func:`install` makes every ``lg_avc`` ``save_figure`` of this process refuse a figure
with problems: ``save_figure`` raises the audit event ``lg_avc.save_figure`` (figure,
name) once the figure is drawn into its file, and the hook installed here lints it there.
The test suite installs it in its own process and, through a startup file of the pinned
IPython profile, in every notebook kernel it starts (``conftest.py``), so nbval fails on
a figure that does not pass. The rules:

1. every text (titles, labels, drawn tick labels, annotations) and every legend lies
   inside the canvas (to 2 pixels at the resolution of the saved file: a legend frame that
   touches the edge passes, a cut text does not);
2. no legend overlaps another legend or a title, and no title overlaps an axis label;
3. every axis with numeric tick labels has a label that ends with its unit in brackets
   (``"Frequency (rad/s)"``, ``"(1)"`` for a pure number) or with a counting unit
   (``"PRA cycle"``); categorical axes and an unlabelled axis shared with a labelled one
   are exempt;
4. on a magnitude axis every curve is a frequency response drawn by
   ``lg_avc.presentation.style.plot_magnitude``; on a resolved curve every local maximum
   lies within :data:`PEAK_TOLERANCE_DB` of the exact peak next to it and every exact peak
   is drawn to that tolerance; an exact peak above the axis carries a mark with its value;
   a curve sampled on a coarse grid names the grid in its label or its axes' title.

What rule 4 reads the plot helpers record on the artists: ``line.lg_avc_peaks`` (exact
peak frequencies, their levels in dB, the grid name or ``"resolved"``),
``ax.lg_avc_magnitude`` (a magnitude axis) and ``text.lg_avc_peak_mark`` (the frequency
of the off-axis peak a text marks).
"""

from __future__ import annotations

import math
import re
import sys

import matplotlib as mpl
import numpy as np

__all__ = ["PEAK_TOLERANCE_DB", "has_unit", "lint_figure", "install", "FigureLintError"]

#: Largest allowed difference between a drawn local maximum and the exact peak, dB.
PEAK_TOLERANCE_DB = 0.5

_PIXELS = 1.5          # overlap below this many pixels is not an overlap
_UNIT = re.compile(r"(\((?:[^()]|\([^()]*\))+\)|\[[^\[\]]+\])\s*$")
_COUNTING_UNITS = ("cycle", "cycles")
_NUMBER = re.compile(r"^[-−+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?%?$|^[-−]?(\d+(\.\d+)?\\times)?10\^\{?[-−]?\d+\}?$")


class FigureLintError(ValueError):
    """A saved figure has problems under the rules of :mod:`figure_lint`."""


def has_unit(label: str) -> bool:
    """True if ``label`` ends with a unit in brackets or with a counting unit."""
    label = label.strip()
    return bool(_UNIT.search(label)) or label.split(" ")[-1] in _COUNTING_UNITS


def _all_axes(fig):
    out, todo = [], list(fig.axes)
    while todo:
        ax = todo.pop(0)
        if ax not in out:
            out.append(ax)
            todo.extend(getattr(ax, "child_axes", []))
    return out


def _shown(text) -> bool:
    return text.get_visible() and bool(text.get_text().strip())


def _tick_labels(axis) -> list:
    """The major tick labels the axis draws: shown, and at a tick inside the view interval."""
    scale = axis.get_transform()
    a, b = scale.transform(sorted(axis.get_view_interval()))
    tol = 1e-9 * max(1.0, abs(b - a))
    out = []
    for tick, loc in zip(axis.get_major_ticks(), axis.get_majorticklocs()):
        t = scale.transform([loc])[0]
        if np.isfinite(t) and a - tol <= t <= b + tol:
            out += [lab for lab in (tick.label1, tick.label2) if _shown(lab)]
    return out


def _inside(bbox, canvas) -> bool:
    return bbox.x0 >= canvas.x0 and bbox.y0 >= canvas.y0 and bbox.x1 <= canvas.x1 and bbox.y1 <= canvas.y1


def _overlap(a, b) -> bool:
    return (min(a.x1, b.x1) - max(a.x0, b.x0) > _PIXELS
            and min(a.y1, b.y1) - max(a.y0, b.y0) > _PIXELS)


def _name(ax) -> str:
    title = ax.title.get_text() or ax.yaxis.label.get_text() or ax.xaxis.label.get_text()
    return f"axes {title!r}" if title else "an untitled axes"


def _titles(fig):
    out = [(f"title {t.get_text()!r}", t) for ax in _all_axes(fig)
           for t in (ax.title, ax._left_title, ax._right_title)]
    if fig._suptitle is not None:
        out.append((f"suptitle {fig._suptitle.get_text()!r}", fig._suptitle))
    return [(n, t) for n, t in out if _shown(t)]


def _legends(fig):
    legends = [ax.get_legend() for ax in _all_axes(fig)] + list(fig.legends)
    return [lg for lg in legends if lg is not None and lg.get_visible()]


def _canvas_rules(fig, renderer) -> list[str]:
    canvas, problems = fig.bbox, []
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
    labels = [lab for ax in _all_axes(fig) if ax.get_visible()
              for lab in (ax.xaxis.label, ax.yaxis.label) if _shown(lab)]
    for name, box in titles:
        if any(_overlap(box, lg) for lg in legends):
            problems.append(f"a legend overlaps the {name}")
        for lab in labels:
            if _overlap(box, lab.get_window_extent(renderer)):
                problems.append(f"the {name} overlaps the axis label {lab.get_text()!r}")
    return problems


def _numeric(text: str) -> bool:
    """True for a numeric tick label: ``"-40"``, ``"0.5"``, ``"$\\mathdefault{10^{-2}}$"``."""
    t = text.replace("$", "").replace("\\mathdefault", "").replace(" ", "")
    while t.startswith("{") and t.endswith("}"):
        t = t[1:-1]
    return bool(_NUMBER.match(t))


def _unit_rules(fig) -> list[str]:
    problems = []
    for ax in _all_axes(fig):
        if not ax.get_visible() or not ax.axison:
            continue
        for which, axis in (("x", ax.xaxis), ("y", ax.yaxis)):
            labels = _tick_labels(axis)
            if not axis.get_visible() or not labels or not all(_numeric(t.get_text()) for t in labels):
                continue              # hidden, no ticks, or named ticks (categories)
            label = axis.get_label_text()
            shared = ax.get_shared_x_axes() if which == "x" else ax.get_shared_y_axes()
            siblings = [a for a in shared.get_siblings(ax) if a is not ax]
            if not label.strip() and any(has_unit(getattr(a, f"{which}axis").get_label_text())
                                         for a in siblings):
                continue              # a shared axis: its sibling carries the label (label_outer)
            if not has_unit(label):
                problems.append(f"the {which} axis of {_name(ax)} has no label with a unit "
                                f"in brackets (label {label!r})")
    return problems


def _curve(line) -> bool:
    """A drawn curve: visible, a line style, more than two points spread over x."""
    x = np.asarray(line.get_xdata(), dtype=float)
    x = x[np.isfinite(x)]
    drawn = line.get_visible() and line.get_linestyle() not in ("None", "none", " ", "")
    return bool(drawn and x.size > 2 and np.ptp(x) > 0)


def _peak_rules(ax, line, px, pdb, marks) -> list[str]:
    """Rule 4 for one resolved curve with exact peaks ``(px, pdb)``."""
    problems, label = [], line.get_label()
    lo, hi = sorted(ax.get_xlim())
    top = max(ax.get_ylim())
    x = np.asarray(line.get_xdata(), dtype=float)
    y = np.asarray(line.get_ydata(), dtype=float)
    keep = (x >= lo) & (x <= hi)
    inside = (px >= lo) & (px <= hi)
    z = np.where(keep, y, -np.inf)
    for k in np.flatnonzero((z[1:-1] >= z[:-2]) & (z[1:-1] > z[2:]) & np.isfinite(z[1:-1])) + 1:
        if not inside.any():
            problems.append(f"{_name(ax)}: {label!r} has a local maximum at {x[k]:.4g} but "
                            "no exact peak is registered there")
            continue
        exact = pdb[inside][np.argmin(np.abs(np.log(px[inside] / x[k])))]
        if not math.isinf(exact) and abs(y[k] - exact) > PEAK_TOLERANCE_DB:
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


def _resonance_rules(fig) -> list[str]:
    problems = []
    for ax in _all_axes(fig):
        curves = [ln for ln in ax.get_lines() if _curve(ln)]
        if getattr(ax, "lg_avc_magnitude", False):
            problems += [f"{_name(ax)}: the curve {ln.get_label()!r} is not a registered "
                         "frequency response (use lg_avc.presentation.style.plot_magnitude)"
                         for ln in curves if not hasattr(ln, "lg_avc_peaks")]
        marks = [t.lg_avc_peak_mark for t in ax.texts
                 if hasattr(t, "lg_avc_peak_mark") and t.get_visible()]
        for ln in curves:
            if not hasattr(ln, "lg_avc_peaks"):
                continue
            px, pdb, grid = ln.lg_avc_peaks
            if grid == "resolved":
                problems += _peak_rules(ax, ln, np.asarray(px, float), np.asarray(pdb, float), marks)
            elif grid not in ln.get_label() and grid not in ax.title.get_text():
                problems.append(f"{_name(ax)}: the curve {ln.get_label()!r} is sampled on {grid} "
                                "but neither its label nor the title says so")
    return problems


def lint_figure(fig, saved: bool = False) -> list[str]:
    """Problems of ``fig`` under the rules above (empty if none).

    The figure is drawn once (without rendering to a file) at the resolution it will be
    saved with (``rcParams["savefig.dpi"]``), and the axes positions are put back
    afterwards, so that the file saved after the lint is the one saved without it. With
    ``saved=True`` it has just been saved at that resolution and is linted as it stands.
    """
    saved_dpi = mpl.rcParams["savefig.dpi"]
    dpi = fig.dpi if saved_dpi == "figure" else float(saved_dpi)
    original = fig.dpi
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


def _hook(event: str, args: tuple) -> None:
    if event == "lg_avc.save_figure":
        fig, name = args
        problems = lint_figure(fig, saved=True)
        if problems:
            raise FigureLintError(f"figure {name!r} fails the figure lint: " + "; ".join(problems))


def install() -> None:
    """Lint every figure ``save_figure`` saves in this process from now on (an audit hook
    stays for the life of the process; a second call adds nothing)."""
    global _INSTALLED
    if not _INSTALLED:
        sys.addaudithook(_hook)
        _INSTALLED = True


_INSTALLED = False
