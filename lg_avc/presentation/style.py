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

Saving figures: stable names, fixed PNG metadata, the project's ``figures/`` folder.

The default folder is ``figures/`` of the project this package belongs to
(found from the package's own location, never from the working directory),
or the folder named by the environment variable ``LG_AVC_FIGURES``, which
the test suite points at a temporary folder so that running the notebooks
under test writes nothing into the checkout. Every PNG is written to a
temporary file in the target folder and renamed over the old one, so an
interrupted run leaves either the old figure or the new one, never half a
file.

One figure style for the whole workbook, the thesis's line conventions, and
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

import io
import math
import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
import os
import re
import tempfile
import weakref
from matplotlib.artist import Artist
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from pathlib import Path

from lg_avc.core.frequency import lag_phase_deg, magnitude_db, phase_deg
from lg_avc.core.resolved import Extremum, ResolvedResponse
from lg_avc.core.validation import FINITE, POSITIVE, ParameterError, Rule, any_of, array, checked, choice, flag, instance, optional, pair, path, pattern, real, reject, text

__all__ = ["lint_figure", "PEAK_TOLERANCE_DB", "register_curve", "registered_peaks", "register_magnitude_axes", "register_peak_mark", "COUNTING_UNITS", "has_unit", "FIGURES_ENVIRONMENT", "FIGURE_NAME_RULE", "project_root", "figures_folder", "SavedFigure", "save_figure", "write_atomically", "STYLE", "CASE_COLORS", "CASE_LINESTYLES", "use_style", "case_style", "bode_axes", "declare_magnitude_axes", "PHASE_CONVENTIONS", "PEAK_MARKER", "exact_peak_handle", "plot_magnitude", "plot_phase", "plot_bode", "set_magnitude_limits", "annotate_peak", "plot_with_jumps", "add_hz_axis", "plot_pole_zero", "transfer_matrix_axes", "plot_transfer_matrix"]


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


#: Environment variable naming another folder for :func:`save_figure`'s default.
FIGURES_ENVIRONMENT = "LG_AVC_FIGURES"

#: The folder that holds this package (``lg_avc``).
_PACKAGE = Path(__file__).resolve().parents[1]

#: The argument rule of a figure's name (``figures/<name>.png``).
FIGURE_NAME_RULE = pattern(r"(fig|ext)[0-9A-Z]+_[0-9]{2}[a-z]?_[a-z0-9_]+",
                           "a figure name like 'fig4_05_root_locus' or 'ext7_01_operating_point' "
                           "(lower-case slug)")


@checked(start=optional(path()))
def project_root(start: str | os.PathLike | None = None) -> Path:
    """The project directory: the nearest directory at or above ``start`` that holds
    ``pyproject.toml``.

    Without ``start``, the directory above this package, provided it holds
    the project's ``pyproject.toml`` (an editable install or a checkout); the
    working directory plays no part, so a notebook run from another folder
    cannot write into another project's ``figures/``.

    Raises
    ------
    FileNotFoundError
        If there is none (for example a package installed into
        ``site-packages``: pass ``directory`` to :func:`save_figure` or set
        ``LG_AVC_FIGURES``).
    """
    if start is None:
        root = _PACKAGE.parent
        if (root / "pyproject.toml").is_file() and (root / "lg_avc").resolve() == _PACKAGE:
            return root
        raise FileNotFoundError(
            f"lg_avc is not inside its project (no pyproject.toml next to {_PACKAGE.name!r}); "
            f"pass save_figure(directory=...) or set {FIGURES_ENVIRONMENT}")
    here = start.resolve()
    for candidate in (here, *here.parents):
        if (candidate / "pyproject.toml").is_file():
            return candidate
    raise FileNotFoundError(f"no pyproject.toml at or above {here.name!r}")


def figures_folder() -> Path:
    """Where :func:`save_figure` writes by default: ``$LG_AVC_FIGURES`` if set, else
    ``figures/`` of :func:`project_root`."""
    override = os.environ.get(FIGURES_ENVIRONMENT)
    return Path(override) if override else project_root() / "figures"


@checked(target=path(), data=instance(bytes, "bytes"))
def write_atomically(target: str | os.PathLike, data: bytes) -> Path:
    """Write ``data`` to ``target`` through a temporary file in the same folder and a rename.

    A reader (or a run interrupted half-way) sees the old file or the new one,
    never a truncated file. The file is left untouched if it already holds
    ``data``.
    """
    target.parent.mkdir(parents=True, exist_ok=True)
    if target.is_file() and target.read_bytes() == data:
        return target
    fd, temporary = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.chmod(temporary, 0o644)
        os.replace(temporary, target)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
    return target


@checked(path=path(), shown=text())
class SavedFigure:
    """A figure written to disk; displays as the saved PNG in a notebook.

    Its text form is the path, so a notebook's text output names the file
    and its image output is byte-for-byte the file under ``figures/``.
    """

    def __init__(self, path: Path, shown: str):
        self.path = Path(path)
        self.shown = shown

    def _repr_png_(self) -> bytes:
        return self.path.read_bytes()

    def __repr__(self) -> str:
        return self.shown

    __str__ = __repr__


@checked(name=FIGURE_NAME_RULE, fig=instance(Figure, "a matplotlib Figure"),
         directory=optional(path()), close=flag())
def save_figure(fig, name: str, directory: str | os.PathLike | None = None,
                close: bool = True) -> SavedFigure:
    """Save ``fig`` as ``<directory>/<name>.png`` with fixed metadata.

    The PNG carries no software or date metadata, so running a notebook twice
    writes identical bytes; it is rendered in memory and written atomically
    (:func:`write_atomically`). The figure is rendered once: it is closed
    after saving (unless ``close=False``) and the returned object displays
    the saved file.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    name : str
        Stable name carrying the thesis figure number, for example
        ``"fig4_05_root_locus"``; workbook figures with no thesis counterpart
        start with ``ext`` and the chapter (``"ext7_01_operating_point"``).
    directory : path, optional
        Default: :func:`figures_folder` (``figures/`` of the project, or
        ``$LG_AVC_FIGURES``).
    close : bool
        Close the figure after saving (default true).

    Returns
    -------
    SavedFigure
        Shows as the PNG in a notebook; its text is ``"figures/<name>.png"``
        for the default folder (whichever it is), or the file name if
        ``directory`` is given.
    """
    if directory is None:
        path_, shown = figures_folder() / f"{name}.png", f"figures/{name}.png"
    else:
        path_, shown = directory / f"{name}.png", f"{name}.png"
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", metadata={"Software": None})
    if os.environ.get("LG_AVC_FIGURE_LINT") == "1":
        problems = lint_figure(fig, saved=True)      # as just drawn into the file
        if problems:
            reject("save_figure", "fig", "a figure that passes the figure lint ("
                   + "; ".join(problems) + ")", name)
    write_atomically(path_, buffer.getvalue())
    if close:
        plt.close(fig)
    return SavedFigure(path_, shown)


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
