"""One figure style for the whole workbook, the thesis's line conventions,
and :func:`save_figure`.

Line conventions (stated in sections 4.3.5, 4.4.8, 6.1, 6.2): 3BM dotted,
5BM dashed, 3BC solid. In the transfer-function figures (section 4.2.5) the
3BM and 3BC curves coincide and the thesis draws them as one solid line
("3BM & 3BC: ____, 5BM: ---"); :func:`case_style` with ``merged=True``.

Call :func:`use_style` once at the top of a notebook; it sets matplotlib's
``rcParams`` explicitly (no import-time side effect).
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import numpy as np
import matplotlib as mpl
import matplotlib.pyplot as plt

from .frequency import magnitude_db, phase_deg
from .parameters import ParameterError

__all__ = [
    "STYLE",
    "CASE_COLORS",
    "CASE_LINESTYLES",
    "use_style",
    "case_style",
    "bode_axes",
    "plot_bode",
    "plot_pole_zero",
    "project_root",
    "save_figure",
    "SavedFigure",
    "transfer_matrix_axes",
    "plot_transfer_matrix",
    "plot_mode_motion",
    "pole_zero_before_after",
    "mode_motion_figure",
]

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
    if case not in CASE_LINESTYLES:
        raise ParameterError(f"unknown case {case!r}; valid names: '3BM', '5BM', '3BC'")
    return {"color": CASE_COLORS[case], "linestyle": CASE_LINESTYLES[case], "label": case}


def bode_axes(magnitude_unit: str = "dB re 1 m per unit input", figsize=(7.0, 5.5),
              title: str | None = None):
    """A figure with magnitude (dB) and phase (deg) axes over rad/s.

    Returns
    -------
    fig, (ax_mag, ax_phase)
    """
    fig, (ax_mag, ax_phase) = plt.subplots(2, 1, sharex=True, figsize=figsize)
    ax_mag.set_xscale("log")
    ax_mag.set_ylabel(f"Magnitude ({magnitude_unit})")
    ax_phase.set_ylabel("Phase (deg)")
    ax_phase.set_xlabel("Frequency (rad/s)")
    if title:
        ax_mag.set_title(title)
    return fig, (ax_mag, ax_phase)


def plot_bode(axes, omega: np.ndarray, H: np.ndarray, **line_kwargs):
    """Draw ``20 log10 |H|`` and the unwrapped phase on a pair of axes.

    ``axes`` is ``(ax_mag, ax_phase)``, or a single axis for magnitude only.
    """
    if isinstance(axes, (tuple, list, np.ndarray)):
        ax_mag, ax_phase = axes
    else:
        ax_mag, ax_phase = axes, None
    lines = ax_mag.semilogx(omega, magnitude_db(H), **line_kwargs)
    if ax_phase is not None:
        line_kwargs = dict(line_kwargs, label=None)
        ax_phase.semilogx(omega, phase_deg(H), **line_kwargs)
    return lines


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


def project_root(start: str | os.PathLike | None = None) -> Path:
    """The nearest directory at or above ``start`` (default: the working
    directory) that holds ``pyproject.toml``.

    Raises
    ------
    FileNotFoundError
        If there is none.
    """
    here = Path(start or Path.cwd()).resolve()
    for candidate in (here, *here.parents):
        if (candidate / "pyproject.toml").is_file():
            return candidate
    raise FileNotFoundError(f"no pyproject.toml at or above {here.name!r}")


_NAME = re.compile(r"^(fig|ext)[0-9A-Z]+_[0-9]{2}[a-z]?_[a-z0-9_]+$")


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


def save_figure(fig, name: str, directory: str | os.PathLike | None = None,
                close: bool = True) -> SavedFigure:
    """Save ``fig`` as ``<directory>/<name>.png`` with fixed metadata.

    The PNG carries no software or date metadata, so running a notebook twice
    writes identical bytes. The figure is rendered once: it is closed after
    saving (unless ``close=False``) and the returned object displays the
    saved file.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    name : str
        Stable name carrying the thesis figure number, for example
        ``"fig4_05_root_locus"``; workbook figures with no thesis counterpart
        start with ``ext`` and the chapter (``"ext7_01_operating_point"``).
    directory : path, optional
        Default: ``figures/`` of :func:`project_root`.
    close : bool
        Close the figure after saving (default true).

    Returns
    -------
    SavedFigure
        Shows as the PNG in a notebook; its text is the path relative to the
        project root (``"figures/<name>.png"``), or the file name if
        ``directory`` is given.
    """
    if not _NAME.match(name):
        raise ParameterError(
            f"figure name {name!r} must look like 'fig4_05_root_locus' or "
            "'ext7_01_operating_point' (lower-case slug)"
        )
    if directory is None:
        root = project_root()
        path = root / "figures" / f"{name}.png"
        shown = path.relative_to(root).as_posix()
    else:
        path = Path(directory) / f"{name}.png"
        shown = path.name
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, format="png", metadata={"Software": None})
    if close:
        plt.close(fig)
    return SavedFigure(path, shown)


_TF_NAMES = (("z11", "z12"), ("z21", "z22"))


def transfer_matrix_axes(quantity: str = "magnitude", figsize=(9.0, 6.5),
                         magnitude_unit: str = "dB re 1 m per unit input"):
    """A 2x2 grid, one panel per entry ``z_ij`` of the transfer matrix.

    Parameters
    ----------
    quantity : {"magnitude", "phase"}
    """
    if quantity not in ("magnitude", "phase"):
        raise ParameterError(f"quantity must be 'magnitude' or 'phase'; got {quantity!r}")
    fig, axes = plt.subplots(2, 2, sharex=True, figsize=figsize)
    for i in range(2):
        for j in range(2):
            ax = axes[i, j]
            ax.set_xscale("log")
            ax.set_title(f"$z_{{{i + 1}{j + 1}}}$: $z_{i + 1}$ per unit $F_{j + 1}$")
            if i == 1:
                ax.set_xlabel("Frequency (rad/s)")
            if j == 0:
                ax.set_ylabel(f"Magnitude ({magnitude_unit})" if quantity == "magnitude"
                              else "Phase (deg)")
    return fig, axes


def plot_transfer_matrix(axes, omega: np.ndarray, H: np.ndarray, quantity: str = "magnitude",
                         **line_kwargs) -> None:
    """Draw the magnitude (dB) or unwrapped phase (deg) of each entry of ``H``.

    ``H`` has shape ``(2, 2, len(omega))`` (see :func:`lg_avc.frequency_response`).
    """
    values = magnitude_db(H) if quantity == "magnitude" else phase_deg(H)
    for i in range(2):
        for j in range(2):
            kwargs = dict(line_kwargs) if (i, j) == (0, 0) else dict(line_kwargs, label=None)
            axes[i, j].semilogx(omega, values[i, j], **kwargs)


def plot_mode_motion(axes, t: np.ndarray, motion: np.ndarray, *, real_only: bool = False,
                     names=("LM, $z_1$", "LG, $z_2$")) -> None:
    """Real and imaginary parts of a mode's rotating motion (Figures 4.9, 4.13).

    ``axes`` is ``(ax_complex, ax_real)``; ``motion`` has shape ``(2, len(t))``
    (from :func:`lg_avc.complex_mode_motion`). The upper axis shows the
    real (solid) and imaginary (dashed) components, the lower one the real
    motion of the conjugate pair, ``2 Re``. Amplitudes are per unit modal
    amplitude (dimensionless, the mode normalised to a largest entry of 1).
    """
    ax_c, ax_r = axes
    for k, (name, color) in enumerate(zip(names, ("#1f77b4", "#d62728"))):
        ax_c.plot(t, motion[k].real, color=color, linestyle="-", label=f"Re {name}")
        if not real_only:
            ax_c.plot(t, motion[k].imag, color=color, linestyle="--", label=f"Im {name}")
        ax_r.plot(t, 2.0 * motion[k].real, color=color, label=name)
    ax_c.set_ylabel("Complex components (1)")
    ax_r.set_ylabel("Real motion, $2\\,\\mathrm{Re}$ (1)")
    ax_r.set_xlabel("Time (s)")


def pole_zero_before_after(before, after, title: str, xlim=(-1.0, 0.5),
                           labels=("$z_2/F_2$", "$z_{22}$")):
    """Two pole-zero maps side by side: the LG before and after AVC (Figures 4.3, 4.4).

    Parameters
    ----------
    before, after : control.LTI
        SISO systems (for example :func:`lg_avc.before_avc_transfer_function`
        and entry ``[1, 1]`` of :func:`lg_avc.avc_transfer_matrix`).
    title : str
        Prefix of the panel titles.
    """
    fig, (ax_b, ax_a) = plt.subplots(1, 2, figsize=(9.0, 4.2), sharey=True)
    for ax, sys, label, when in ((ax_b, before, labels[0], "before AVC"),
                                 (ax_a, after, labels[1], "after AVC")):
        plot_pole_zero(ax, sys.poles(), sys.zeros(), label=label)
        ax.set_title(f"{title}: {when}")
        ax.set_xlim(*xlim)
        ax.legend(loc="upper left")
    return fig


def mode_motion_figure(modes, t: np.ndarray, title: str):
    """Each mode's complex components and real motion, one column per mode
    (Figures 4.9, 4.10, 4.13, 4.14).

    Parameters
    ----------
    modes : lg_avc.ComplexModes
        From :func:`lg_avc.complex_modes`.
    t : ndarray
        Time, s.
    """
    from .modal import complex_mode_motion

    n = modes.eigenvalues.size
    fig, axes = plt.subplots(2, n, sharex=True, figsize=(5.0 * n, 6.5), squeeze=False)
    for k in range(n):
        plot_mode_motion(axes[:, k], t, complex_mode_motion(modes, k, t))
        lam = modes.eigenvalues[k]
        axes[0, k].set_title(f"mode {k + 1}: λ = {lam.real:.4f} + {lam.imag:.4f}j")
    axes[0, 0].legend(ncol=2, fontsize=7.5)
    axes[1, 0].legend(fontsize=7.5)
    fig.suptitle(title)
    return fig
