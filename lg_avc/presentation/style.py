"""The workbook's figure style, the thesis's line conventions, plot helpers and saving figures.

Call :func:`use_style` once at the top of a notebook (it sets matplotlib's ``rcParams``;
importing does nothing). Line conventions (sections 4.3.5, 4.4.8, 6.1, 6.2): 3BM dotted,
5BM dashed, 3BC solid; in the transfer-function figures (section 4.2.5) 3BM and 3BC are
one solid line, :func:`case_style` with ``merged=True``.

Magnitude curves are drawn from a resolved response (:func:`lg_avc.core.resolved.resolved_response`)
by :func:`plot_magnitude` and :func:`plot_bode`, which record the exact peaks on each curve
(``line.lg_avc_peaks``), so that the figure lint of the test suite (``tools/figure_lint.py``)
can check every drawn peak against the exact one.
A dotted curve is drawn over a thin solid one of its colour, so that a spike narrower
than the dots stays visible. Phases are drawn in one convention,
:func:`lg_avc.core.frequency.lag_phase_deg`.

:func:`save_figure` writes ``figures/<name>.png`` of this project (or of the folder named
by ``$LG_AVC_FIGURES``, where the test suite sends them) with no date or software
metadata, through a temporary file and a rename, so a rebuild writes the same bytes and
an interrupted one never half a file.
"""

from __future__ import annotations

import io
import math
import os
import re
import sys
import tempfile
from pathlib import Path

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np

from lg_avc.core.frequency import lag_phase_deg, magnitude_db, phase_deg
from lg_avc.core.validation import Rule, checked, choice

__all__ = ["use_style", "case_style", "bode_axes", "declare_magnitude_axes", "exact_peak_handle",
           "plot_magnitude", "plot_bode", "set_magnitude_limits", "save_figure", "save_table"]

#: rcParams applied by :func:`use_style`.
_STYLE = {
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

#: Colour and line style per driven-force case (the line style is the thesis's).
_CASES = {"3BM": ("#1f77b4", ":"), "5BM": ("#d62728", "--"), "3BC": ("#2ca02c", "-"),
          "3BM & 3BC": ("#1f77b4", "-")}

#: Marker drawn at every exact peak of a resolved curve.
_PEAK_MARKER = {"marker": "o", "markersize": 4.5, "markerfacecolor": "none",
                "markeredgewidth": 1.0, "linestyle": "none"}


def use_style() -> None:
    """Apply the workbook's figure style to matplotlib's ``rcParams``."""
    mpl.rcParams.update(_STYLE)


@checked(case=choice(("3BM", "5BM", "3BC")))
def case_style(case: str, merged: bool = False) -> dict:
    """Line keyword arguments (colour, line style, label) for a driven-force case.

    With ``merged=True`` 3BM and 3BC share the solid line "3BM & 3BC" (section 4.2.5).
    """
    if merged and case in ("3BM", "3BC"):
        case = "3BM & 3BC"
    color, linestyle = _CASES[case]
    return {"color": color, "linestyle": linestyle, "label": case}


def declare_magnitude_axes(*axes) -> None:
    """Mark axes as magnitude axes: the figure lint then requires every curve on them to
    be drawn by :func:`plot_magnitude`."""
    for ax in axes:
        ax.lg_avc_magnitude = True


def bode_axes(magnitude_unit: str = "dB re 1 m per unit input", figsize=(7.0, 5.5),
              title: str | None = None):
    """A figure with a (taller) magnitude axis in dB over a phase axis in deg, in rad/s.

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


def exact_peak_handle(color: str = "0.3"):
    """A legend entry for the exact-peak markers of :func:`plot_magnitude`."""
    return mpl.lines.Line2D([], [], color=color, label="exact peak", **_PEAK_MARKER)


def _phase(H, phase: str) -> np.ndarray:
    return lag_phase_deg(H) if phase == "lag" else phase_deg(H)


def _underlay(ax, x, y, line) -> list:
    """A thin solid copy of a dotted ``line`` (empty for any other line)."""
    if line.get_linestyle() != ":":
        return []
    return ax.plot(x, y, color=line.get_color(), linestyle="-", linewidth=0.5, alpha=0.7,
                   label="_nolegend_", zorder=line.get_zorder() - 0.1)


def plot_magnitude(ax, response, peaks: bool = True, **line_kwargs):
    """Draw ``20 log10 |H|`` of a resolved (or sampled) response on a log frequency axis.

    Parameters
    ----------
    response : resolved response
        From :func:`lg_avc.core.resolved.resolved_response`, or
        :func:`~lg_avc.core.resolved.sampled_response` (whose grid name must then appear
        in the label or the title).
    peaks : bool
        Mark every exact peak of a resolved response in the line's colour.
    **line_kwargs
        Passed to :meth:`matplotlib.axes.Axes.plot`.

    Returns
    -------
    list of Line2D
        The curve and, for a dotted one, its solid underlay.
    """
    ax.set_xscale("log")
    x, y = response.frequency, response.magnitude_db
    px = np.array([e.frequency for e in response.peaks])
    pdb = np.array([e.magnitude_db for e in response.peaks])
    lines = ax.plot(x, y, **line_kwargs)
    lines += _underlay(ax, x, y, lines[0])
    for line in lines:
        line.lg_avc_peaks = (px, pdb, response.grid)
    if peaks and response.resolved:
        finite = np.isfinite(pdb)
        ax.plot(px[finite], pdb[finite], color=lines[0].get_color(), label="_nolegend_",
                **_PEAK_MARKER)
    return lines


def plot_bode(axes, response, H=None, phase: str = "lag", peaks: bool = True, **line_kwargs):
    """Draw the magnitude (dB) and the phase (deg) of a response on ``(ax_mag, ax_phase)``
    (or on one axis, magnitude only).

    ``response`` is a resolved response (drawn with
    :func:`plot_magnitude`), or frequencies in rad/s with ``H`` the complex response on
    them (a plain curve, which a magnitude axis refuses). ``phase`` is ``"lag"`` (every
    Bode figure: continuous, starting in (-270, 90] deg) or ``"unwrapped"``.
    """
    ax_mag, ax_phase = axes if isinstance(axes, (tuple, list, np.ndarray)) else (axes, None)
    if H is None:
        lines = plot_magnitude(ax_mag, response, peaks, **line_kwargs)
        omega, values = response.frequency, _phase(response.response, phase)
    else:
        omega = np.asarray(response, dtype=float)
        lines = ax_mag.semilogx(omega, magnitude_db(H), **line_kwargs)
        values = _phase(np.asarray(H), phase)
    if ax_phase is not None:
        ax_phase.semilogx(omega, values, **{k: v for k, v in line_kwargs.items() if k != "label"})
        if lines[0].get_linestyle() == ":":
            ax_phase.semilogx(omega, values, color=lines[0].get_color(), linestyle="-",
                              linewidth=0.5, alpha=0.7, zorder=lines[0].get_zorder() - 0.1)
    return lines


def set_magnitude_limits(ax, bottom: float | None = None, top: float | None = None) -> None:
    """Set the magnitude limits (dB) and mark every exact peak above the top with its value.

    An exact peak above ``top`` (an undamped resonance, or a level cut off) gets a caret at
    the top edge and its value ("∞" or "60.7 dB") in its curve's colour; marks within a
    factor of two in frequency are stacked.
    """
    ax.set_ylim(bottom, top)
    top = ax.get_ylim()[1]
    lo, hi = sorted(ax.get_xlim())
    done: set[tuple[str, float]] = set()
    placed: list[float] = []
    for line in ax.get_lines():
        if not hasattr(line, "lg_avc_peaks"):
            continue
        for x, db in zip(*line.lg_avc_peaks[:2]):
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
            mark.lg_avc_peak_mark = x


#: A figure's name: the thesis figure number or ``ext`` and the chapter, and a slug.
_FIGURE_NAME_PATTERN = re.compile(r"(fig|ext)[0-9A-Z]+_[0-9]{2}[a-z]?_[a-z0-9_]+")


def _figure_name(value: str) -> str:
    if not (isinstance(value, str) and _FIGURE_NAME_PATTERN.fullmatch(value)):
        raise ValueError
    return value


_FIGURE_NAME = Rule("a figure name like 'fig4_05_root_locus' or 'ext7_01_operating_point' "
                    "(lower-case slug)", _figure_name)


def _figures_folder() -> Path:
    """``$LG_AVC_FIGURES`` if set, else ``figures/`` of the project that holds this package."""
    if os.environ.get("LG_AVC_FIGURES"):
        return Path(os.environ["LG_AVC_FIGURES"])
    root = Path(__file__).resolve().parents[2]
    if not (root / "pyproject.toml").is_file():
        raise FileNotFoundError("lg_avc is not inside its project (no pyproject.toml above it): "
                                "pass save_figure(directory=...) or set LG_AVC_FIGURES")
    return root / "figures"


def _write_atomically(target: Path, data: bytes) -> None:
    """Write through a temporary file in the same folder and a rename (unless unchanged)."""
    target.parent.mkdir(parents=True, exist_ok=True)
    if target.is_file() and target.read_bytes() == data:
        return
    fd, temporary = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.chmod(temporary, 0o644)
        os.replace(temporary, target)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


class _SavedFigure:
    """A saved figure: displays as the PNG in a notebook, its text is the path shown."""

    def __init__(self, path: Path, shown: str):
        self.path, self.shown = path, shown

    def _repr_png_(self) -> bytes:
        return self.path.read_bytes()

    def __repr__(self) -> str:
        return self.shown

    __str__ = __repr__


@checked(name=_FIGURE_NAME)
def save_figure(fig, name: str, directory: str | os.PathLike | None = None, close: bool = True):
    """Save ``fig`` as ``<directory>/<name>.png`` with fixed metadata and close it.

    Parameters
    ----------
    name : str
        Stable name carrying the thesis figure number (``"fig4_05_root_locus"``);
        a workbook figure with no thesis counterpart starts with ``ext`` and the
        chapter (``"ext7_01_operating_point"``).
    directory : path, optional
        Default ``figures/`` of the project, or ``$LG_AVC_FIGURES``.
    close : bool
        Close the figure after saving (it is rendered once).

    Returns
    -------
    object
        Shows as the saved PNG in a notebook; its text is ``"figures/<name>.png"``
        (the file name if ``directory`` is given).

    Notes
    -----
    Once the figure is drawn into the file and before the file is written, the audit
    event ``lg_avc.save_figure`` is raised with ``(fig, name)`` (:func:`sys.audit`): a
    checker such as the test suite's figure lint can refuse the figure there.
    """
    if directory is None:
        path, shown = _figures_folder() / f"{name}.png", f"figures/{name}.png"
    else:
        path, shown = Path(directory) / f"{name}.png", f"{name}.png"
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", metadata={"Software": None})
    sys.audit("lg_avc.save_figure", fig, name)
    _write_atomically(path, buffer.getvalue())
    if close:
        plt.close(fig)
    return _SavedFigure(path, shown)


def save_table(text: str, name: str) -> str:
    """Write ``text`` (a CSV table) as ``figures/<name>`` (or under ``$LG_AVC_FIGURES``, as
    :func:`save_figure`), through a temporary file and a rename; return ``"figures/<name>"``.

    The report builder reads the tables the notebooks save (the README's findings and
    notebook 00's results are made from them)."""
    _write_atomically(_figures_folder() / name, text.encode("utf-8"))
    return f"figures/{name}"
