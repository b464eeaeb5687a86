"""The interactive explorer of ``notebooks/09_explore.ipynb``.

The update logic is a pure function from parameters to figure data,
:func:`explorer_data`, so tests can call it; :func:`explorer_figure` draws the
data on axes whose limits are fixed by :class:`ExplorerLimits` (so a change
of a slider is visible as a movement, not hidden by autoscaling), and
:func:`build_explorer` wires ipywidgets sliders to them. Invalid slider
combinations produce the validation message of :class:`AVCParameters`
instead of a traceback (:func:`explorer_update`).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping

import control as ct
import matplotlib.pyplot as plt
import numpy as np

from lg_avc.assumptions import EXPLORER_RANGES
from lg_avc.core.avc import avc_state_space, avc_transfer_matrix
from lg_avc.core.frequency import frequency_response, log_grid, magnitude_db, phase_deg
from lg_avc.core.parameters import CASES, TABLE_4_1, AVCParameters
from lg_avc.core.validation import (
    FINITE,
    POSITIVE,
    ParameterError,
    checked,
    choice,
    instance,
    integer,
    mapping,
    optional,
    pair,
    text,
)

__all__ = ["FIELDS", "SLIDER_RANGES", "ExplorerLimits", "ExplorerData", "explorer_data",
    "explorer_update", "explorer_figure", "build_explorer"]


#: Parameters the explorer controls, in slider order.
FIELDS = ("M1", "M2", "k1", "k2", "k3", "c", "F1", "F2")


#: (min, max, step) of each slider; the lower ends include invalid values
#: (a zero mass or stiffness) on purpose, to show the validation message.
SLIDER_RANGES = EXPLORER_RANGES.value


@checked(
    real=pair(FINITE),
    imag=pair(FINITE),
    omega=pair(POSITIVE),
    magnitude=pair(FINITE),
    phase=pair(FINITE),
    time=pair(FINITE),
    displacement=pair(FINITE),
)
@dataclasses.dataclass(frozen=True)
class ExplorerLimits:
    """Fixed axis limits of the three explorer panels."""

    real: tuple[float, float] = (-2.0, 0.5)          # 1/s
    imag: tuple[float, float] = (-15.0, 15.0)        # rad/s
    omega: tuple[float, float] = (0.5, 50.0)         # rad/s
    magnitude: tuple[float, float] = (-100.0, 80.0)  # dB re 1 m per unit input
    phase: tuple[float, float] = (-200.0, 20.0)      # deg
    time: tuple[float, float] = (0.0, 30.0)          # s
    displacement: tuple[float, float] = (-0.5, 2.0)  # m


@dataclasses.dataclass(frozen=True)
class ExplorerData:
    """Everything the three panels draw, for one parameter set.

    Attributes
    ----------
    params : AVCParameters
    poles, zeros : ndarray
        Poles of the AVC model and zeros of ``z22`` (rad/s).
    omega, magnitude_db, phase_deg : ndarray
        Bode data of ``z22`` (thesis input scaling: a unit input is ``F2``).
    t, z1, z2 : ndarray
        Step response to the PRA force ``F2`` switched on at ``t = 0`` (s, m).
    """

    params: AVCParameters
    poles: np.ndarray
    zeros: np.ndarray
    omega: np.ndarray
    magnitude_db: np.ndarray
    phase_deg: np.ndarray
    t: np.ndarray
    z1: np.ndarray
    z2: np.ndarray


@checked(
    p=instance(AVCParameters),
    limits=instance(ExplorerLimits),
    n_omega=integer(ge=2),
    n_time=integer(ge=2),
)
def explorer_data(p: AVCParameters, limits: ExplorerLimits = ExplorerLimits(),
                  n_omega: int = 600, n_time: int = 1500) -> ExplorerData:
    """Pole-zero map, ``z22`` Bode data and the step response for ``p``."""
    if not isinstance(p, AVCParameters):
        raise ParameterError(f"explorer_data needs AVCParameters; got {type(p).__name__}")
    ss = avc_state_space(p)
    G = avc_transfer_matrix(p)
    omega = log_grid(*limits.omega, points_per_decade=max(1, int(n_omega / np.log10(limits.omega[1] / limits.omega[0]))))
    H = frequency_response(ss, omega, "z2", "F2")
    t = np.linspace(*limits.time, n_time)
    step = ct.step_response(ss, T=t, input=1)
    y = np.asarray(step.outputs).reshape(2, -1)
    return ExplorerData(p, ss.poles(), G[1, 1].zeros(), omega, magnitude_db(H), phase_deg(H),
                        t, y[0], y[1])


@checked(values=mapping(keys=text()), limits=instance(ExplorerLimits))
def explorer_update(values: Mapping[str, float], limits: ExplorerLimits = ExplorerLimits()):
    """Validate slider values and compute the figure data.

    Returns
    -------
    ExplorerData or str
        The data, or the validation message if the values are not a valid
        parameter set (never raises for bad slider values).
    """
    try:
        p = AVCParameters(**{name: values[name] for name in FIELDS},
                          cycle_time=values.get("cycle_time"))
    except (ParameterError, KeyError, TypeError) as exc:
        return f"Invalid parameters: {exc}"
    return explorer_data(p, limits)


@checked(data=instance(ExplorerData), limits=instance(ExplorerLimits), title=optional(text()))
def explorer_figure(data: ExplorerData, limits: ExplorerLimits = ExplorerLimits(),
                    title: str | None = None):
    """Draw the pole-zero map, the ``z22`` Bode plot and the step response."""
    fig = plt.figure(figsize=(11.0, 6.5), layout="constrained")
    grid = fig.add_gridspec(2, 2)
    ax_pz = fig.add_subplot(grid[:, 0])
    ax_mag = fig.add_subplot(grid[0, 1])
    ax_t = fig.add_subplot(grid[1, 1])
    ax_pz.plot(data.poles.real, data.poles.imag, "*", markersize=11, label="poles")
    ax_pz.plot(data.zeros.real, data.zeros.imag, "o", markerfacecolor="none", markersize=9,
               label="zeros of $z_{22}$")
    ax_pz.set(xlim=limits.real, ylim=limits.imag, xlabel="Real axis (1/s)",
              ylabel="Imaginary axis (rad/s)", title="Pole-zero map")
    ax_pz.axhline(0, color="0.5", linewidth=0.8)
    ax_pz.axvline(0, color="0.5", linewidth=0.8)
    ax_pz.legend(loc="upper left")
    ax_mag.semilogx(data.omega, data.magnitude_db, color="#1f77b4", label="magnitude")
    ax_mag.set(xlim=limits.omega, ylim=limits.magnitude, xlabel="Frequency (rad/s)",
               ylabel="$|z_{22}|$ (dB re 1 m)", title="Bode plot of $z_{22}$ (LG per PRA force)")
    ax_ph = ax_mag.twinx()
    ax_ph.semilogx(data.omega, data.phase_deg, color="#d62728", linestyle="--", label="phase")
    ax_ph.set(ylim=limits.phase, ylabel="Phase (deg)")
    ax_ph.grid(False)
    lines = ax_mag.get_lines() + ax_ph.get_lines()
    ax_mag.legend(lines, [line.get_label() for line in lines], loc="lower left")
    ax_t.plot(data.t, data.z1, label="LM, $z_1$")
    ax_t.plot(data.t, data.z2, label="LG, $z_2$")
    ax_t.set(xlim=limits.time, ylim=limits.displacement, xlabel="Time (s)",
             ylabel="Displacement (m)", title="Step response to the PRA force $F_2$")
    ax_t.legend(loc="upper right")
    if title:
        fig.suptitle(title)
    return fig


@checked(limits=instance(ExplorerLimits), case=choice(CASES))
def build_explorer(limits: ExplorerLimits = ExplorerLimits(), case: str = "3BM"):
    """ipywidgets controls (a case selector and one slider per parameter) and a live figure.

    Returns
    -------
    ipywidgets.VBox
    """
    import ipywidgets as widgets

    if case not in CASES:
        raise ParameterError(f"unknown case {case!r}; valid names: {', '.join(map(repr, CASES))}")
    start = TABLE_4_1[case]
    selector = widgets.Dropdown(options=list(CASES), value=case, description="case")
    sliders = {
        name: widgets.FloatSlider(value=getattr(start, name), min=lo, max=hi, step=step,
                                  description=name, continuous_update=False,
                                  readout_format=".4g")
        for name, (lo, hi, step) in SLIDER_RANGES.items()
    }
    message = widgets.HTML(value="")
    output = widgets.Output()

    def redraw(_change=None):
        # The figure goes into the Output widget's state (not through the cell's
        # output stream), so re-executing the notebook adds no cell output.
        result = explorer_update({name: s.value for name, s in sliders.items()}, limits)
        if isinstance(result, str):
            message.value = f"<b style='color:#b00'>{result}</b>"
            return
        message.value = ""
        fig = explorer_figure(result, limits)
        output.outputs = ()
        output.append_display_data(fig)
        plt.close(fig)

    def load_case(change):
        row = TABLE_4_1[change["new"]]
        for name, slider in sliders.items():
            slider.unobserve(redraw, names="value")
            slider.value = getattr(row, name)
            slider.observe(redraw, names="value")
        redraw()

    for slider in sliders.values():
        slider.observe(redraw, names="value")
    selector.observe(load_case, names="value")
    redraw()
    controls = widgets.VBox([selector, *sliders.values(), message],
                            layout=widgets.Layout(width="340px"))
    return widgets.HBox([controls, output])

