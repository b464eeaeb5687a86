"""One figure style for the whole workbook, the thesis's line conventions, and
the generic plot helpers (Bode axes, transfer-matrix panels, pole-zero maps).

Line conventions (stated in sections 4.3.5, 4.4.8, 6.1, 6.2): 3BM dotted,
5BM dashed, 3BC solid. In the transfer-function figures (section 4.2.5) the
3BM and 3BC curves coincide and the thesis draws them as one solid line
("3BM & 3BC: ____, 5BM: ---"); :func:`case_style` with ``merged=True``.

Call :func:`use_style` once at the top of a notebook; it sets matplotlib's
``rcParams`` explicitly (no import-time side effect).
"""

from __future__ import annotations

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes

from lg_avc.core.frequency import lag_phase_deg, magnitude_db, phase_deg
from lg_avc.core.validation import (
    POSITIVE,
    ParameterError,
    any_of,
    anything,
    array,
    checked,
    choice,
    flag,
    instance,
    optional,
    pair,
    text,
)

__all__ = ["STYLE", "CASE_COLORS", "CASE_LINESTYLES", "use_style", "case_style", "bode_axes",
    "PHASE_CONVENTIONS", "plot_bode", "add_hz_axis", "plot_pole_zero", "transfer_matrix_axes", "plot_transfer_matrix"]

#: Bode axes: the (magnitude, phase) pair of bode_axes, or one magnitude Axes.
_AXES = any_of(instance(Axes), pair(instance(Axes), increasing=False))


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


@checked(case=choice(('3BM', '5BM', '3BC')), merged=flag())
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


@checked(magnitude_unit=text(), figsize=pair(POSITIVE, increasing=False), title=optional(text()))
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


#: Phase conventions of :func:`plot_bode`.
PHASE_CONVENTIONS = ("unwrapped", "lag")


@checked(
    axes=_AXES,
    omega=array(ndim=1, ge=0),
    H=array(ndim=1, dtype=complex, finite=False),
    phase=choice(PHASE_CONVENTIONS),
)
def plot_bode(axes, omega: np.ndarray, H: np.ndarray, phase: str = "unwrapped", **line_kwargs):
    """Draw ``20 log10 |H|`` and the phase on a pair of axes.

    Parameters
    ----------
    axes : (Axes, Axes) or Axes
        ``(ax_mag, ax_phase)``, or a single axis for magnitude only.
    omega : ndarray
        Frequencies, rad/s.
    H : ndarray
        Complex response on ``omega``.
    phase : {"unwrapped", "lag"}
        ``"unwrapped"``: continuous from the first frequency
        (:func:`lg_avc.phase_deg`); ``"lag"``: shifted by whole turns into
        (-270, 90] deg (:func:`lg_avc.lag_phase_deg`), so that every curve of a
        figure uses the same branch.
    """
    if phase not in PHASE_CONVENTIONS:
        raise ParameterError(f"plot_bode.phase must be one of {PHASE_CONVENTIONS}; got {phase!r}")
    if isinstance(axes, (tuple, list, np.ndarray)):
        ax_mag, ax_phase = axes
    else:
        ax_mag, ax_phase = axes, None
    lines = ax_mag.semilogx(omega, magnitude_db(H), **line_kwargs)
    if ax_phase is not None:
        line_kwargs = dict(line_kwargs, label=None)
        values = phase_deg(H) if phase == "unwrapped" else lag_phase_deg(H)
        ax_phase.semilogx(omega, values, **line_kwargs)
    return lines


@checked(ax=instance(Axes, 'matplotlib Axes'), label=text())
def add_hz_axis(ax, label: str = "Frequency (Hz)"):
    """A secondary frequency axis in Hz on top of an axis in rad/s."""
    top = ax.secondary_xaxis("top", functions=(lambda w: w / (2.0 * np.pi),
                                               lambda f: 2.0 * np.pi * f))
    top.set_xlabel(label)
    return top


@checked(
    ax=instance(Axes, 'matplotlib Axes'),
    poles=array(dtype=complex, nonempty=False),
    zeros=array(dtype=complex, nonempty=False),
    label=text(nonempty=False),
    color=anything('a matplotlib colour or None'),
    pole_marker=text(),
)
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


@checked(
    quantity=choice(('magnitude', 'phase')),
    figsize=pair(POSITIVE, increasing=False),
    magnitude_unit=text(),
)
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


@checked(
    axes=anything('a 2x2 array of matplotlib Axes (transfer_matrix_axes)'),
    omega=array(ndim=1, ge=0),
    H=array(dtype=complex, shape=(2, 2, None), finite=False),
    quantity=choice(('magnitude', 'phase')),
)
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

