"""Explorer of the 2-DOF AVC model (Figure 4.1, eq. 4.1-4.5, Chapter IV).

Three panels: the pole-zero map (poles as asterisks, zeros of ``z22`` as
circles, section 4.2.3), the Bode plot of ``z22`` (thesis input scaling: a
unit input is the force ``F2``, eq. 4.13) and the response of both masses to
the forces switched on at ``t = 0`` (section 4.3.4), with the LM counter-force
``F1`` and without it. A case selector loads a row of Table 4.1. The axes are
fixed, so a change shows as movement.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping

import numpy as np

from lg_avc.assumptions import EXPLORER_RANGES
from lg_avc.core.avc import avc_state_space
from lg_avc.core.frequency import frequency_response, log_grid, magnitude_db, phase_deg
from lg_avc.core.parameters import CASES, TABLE_4_1, AVCParameters
from lg_avc.core.validation import (
    FINITE,
    NONNEGATIVE,
    POSITIVE,
    ParameterError,
    ParameterSet,
    checked,
    instance,
    integer,
    pair,
    param,
)
from lg_avc.presentation.explorers.mechanism import Choice, ExplorerSpec, Invalid, Slider

__all__ = ["AVC_FIELDS", "AVCLimits", "AVCState", "avc_state", "AVC_MODEL"]


#: Parameters the AVC explorer controls, in slider order.
AVC_FIELDS = ("M1", "M2", "k1", "k2", "k3", "c", "F1", "F2")


_UNITS = {"M1": "kg", "M2": "kg", "k1": "N/m", "k2": "N/m", "k3": "N/m", "c": "N s/m",
          "F1": "N", "F2": "N"}


_RANGE = pair(FINITE)


@dataclasses.dataclass(frozen=True)
class AVCLimits(ParameterSet):
    """Fixed axis limits of the three panels, each ``(low, high)`` with ``low < high``."""

    real: tuple[float, float] = param(_RANGE, (-2.0, 0.5))          # 1/s
    imag: tuple[float, float] = param(_RANGE, (-15.0, 15.0))        # rad/s
    omega: tuple[float, float] = param(pair(POSITIVE), (0.5, 50.0))  # rad/s
    magnitude: tuple[float, float] = param(_RANGE, (-100.0, 80.0))  # dB re 1 m per unit input
    phase: tuple[float, float] = param(_RANGE, (-200.0, 20.0))      # deg
    time: tuple[float, float] = param(pair(NONNEGATIVE), (0.0, 30.0))  # s
    displacement: tuple[float, float] = param(_RANGE, (-0.5, 2.0))  # m


_LIMITS = AVCLimits()


@dataclasses.dataclass(frozen=True)
class AVCState:
    """Everything the three panels draw, for one parameter set.

    Attributes
    ----------
    params : AVCParameters
    poles, zeros : ndarray
        Poles of the AVC model and zeros of ``z22`` (rad/s).
    omega, magnitude_db, phase_deg : ndarray
        Bode data of ``z22``; empty if ``F2 = 0`` (the response is zero).
    t : ndarray
        Time, s.
    z1, z2 : ndarray
        Response to ``F1`` and ``F2`` switched on together at ``t = 0`` (m).
    z2_without_f1 : ndarray
        ``z2`` under ``F2`` alone (no counter-force), m.
    notes : tuple of str
        Why a response is zero, when it is.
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
    z2_without_f1: np.ndarray
    notes: tuple[str, ...] = ()


def _notes(p: AVCParameters) -> tuple[str, ...]:
    notes = []
    if p.F2 == 0 and p.F1 == 0:
        notes.append("F1 = F2 = 0 N: with no force on either mass every response is zero; "
                     "only the poles and zeros (which do not depend on the forces) are drawn.")
    elif p.F2 == 0:
        notes.append("F2 = 0 N: the thesis's input scaling makes a unit input the force F2 "
                     "(eq. 4.13), so z22 and the response to F2 are zero (no Bode curve); "
                     "the step response is that of F1 alone.")
    elif p.F1 == 0:
        notes.append("F1 = 0 N: there is no counter-force, so the response with F1 is the "
                     "one to F2 alone (the two step-response curves of z2 coincide).")
    return tuple(notes)


def _step_responses(ss, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``z1``, ``z2`` under both unit inputs and ``z2`` under ``F2`` alone, switched on at 0.

    Exact, from the eigen-decomposition ``A = V diag(lam) V^-1``:
    ``y(t) = C V diag((e^{lam t} - 1) / lam) V^-1 B u`` (``A`` is invertible for a valid
    parameter set), all three in one exponential and one product.
    """
    lam, V = np.linalg.eig(ss.A)
    CV = ss.C @ V                                   # (outputs, modes)
    WB = np.linalg.solve(V, ss.B)                   # (modes, inputs)
    gains = np.stack([CV[0] * WB[:, :].sum(axis=1), CV[1] * WB.sum(axis=1),
                      CV[1] * WB[:, ss.input_index["F2"]]], axis=1)
    P = (np.exp(np.outer(t, lam)) - 1.0) / lam
    y = np.real(P @ gains)
    return y[:, 0], y[:, 1], y[:, 2]


@checked(p=instance(AVCParameters), limits=instance(AVCLimits), n_omega=integer(ge=1),
         n_time=integer(ge=1))
def avc_state(p: AVCParameters, limits: AVCLimits = _LIMITS, n_omega: int = 600,
              n_time: int = 1000) -> AVCState:
    """Pole-zero map, ``z22`` Bode data and the step responses for ``p``.

    The step responses are exact (:func:`_step_responses`; a step of the unit inputs,
    that is of the Table 4.1 forces in the thesis's scaling).
    """
    ss = avc_state_space(p)
    # zeros of z22 = (M1 s^2 + c s + k1 + k2) F2 / (M2 det): roots of the LM's dynamic stiffness
    zeros = np.roots([p.M1, p.c, p.k1 + p.k2])
    t = np.linspace(*limits.time, n_time)
    z1, z2, z2_alone = _step_responses(ss, t)
    if p.F2 != 0:
        decades = np.log10(limits.omega[1] / limits.omega[0])
        omega = log_grid(*limits.omega, points_per_decade=max(1, int(n_omega / decades)))
        H = frequency_response(ss, omega, "z2", "F2")
        mag, ph = magnitude_db(H), phase_deg(H)
    else:
        omega = mag = ph = np.empty(0)
    return AVCState(p, ss.poles(), zeros, omega, mag, ph, t, z1, z2, z2_alone, _notes(p))


def _compute(values: Mapping[str, object]):
    try:
        p = AVCParameters(**{name: values[name] for name in AVC_FIELDS})
    except ParameterError as exc:
        return Invalid(f"Invalid parameters: {exc}")
    return avc_state(p)


def _panels(fig) -> dict:
    grid = fig.add_gridspec(2, 2)
    pz = fig.add_subplot(grid[:, 0])
    mag = fig.add_subplot(grid[0, 1])
    t = fig.add_subplot(grid[1, 1])
    L = _LIMITS
    pz.set(xlim=L.real, ylim=L.imag, xlabel="Real axis (1/s)", ylabel="Imaginary axis (rad/s)",
           title="Pole-zero map")
    pz.axhline(0, color="0.5", linewidth=0.8)
    pz.axvline(0, color="0.5", linewidth=0.8)
    mag.set(xscale="log", xlim=L.omega, ylim=L.magnitude, xlabel="Frequency (rad/s)",
            ylabel="$|z_{22}|$ (dB re 1 m)", title="Bode plot of $z_{22}$ (LG per PRA force)")
    ph = mag.twinx()
    ph.set(ylim=L.phase, ylabel="Phase (deg)")
    ph.grid(False)
    t.set(xlim=L.time, ylim=L.displacement, xlabel="Time (s)", ylabel="Displacement (m)",
          title="Forces switched on at $t = 0$")
    return {"pole_zero": pz, "bode": mag, "phase": ph, "step": t}


def _draw(canvas, d: AVCState) -> None:
    canvas.line("poles", "pole_zero", d.poles.real, d.poles.imag, linestyle="none", marker="*",
                markersize=11, color="#1f77b4", label="poles")
    canvas.line("zeros", "pole_zero", d.zeros.real, d.zeros.imag, linestyle="none", marker="o",
                markerfacecolor="none", markersize=9, color="#d62728", label="zeros of $z_{22}$")
    canvas.legend("pole_zero", ["poles", "zeros"], loc="upper left")
    if d.omega.size:
        canvas.line("magnitude", "bode", d.omega, d.magnitude_db, color="#1f77b4",
                    label="magnitude")
        canvas.line("phase", "phase", d.omega, d.phase_deg, color="#d62728", linestyle="--",
                    label="phase")
        canvas.legend("bode", ["magnitude", "phase"], loc="lower left")
    else:
        canvas.text("zero_bode", "bode", 0.5, 0.5, "F2 = 0: z22 is zero", ha="center",
                    va="center", color="#7a4b00")
    canvas.line("z1", "step", d.t, d.z1, color="#1f77b4", label="LM, $z_1$ (F1 and F2)")
    canvas.line("z2", "step", d.t, d.z2, color="#d62728", label="LG, $z_2$ (F1 and F2)")
    canvas.line("z2_alone", "step", d.t, d.z2_without_f1, color="#d62728", linestyle=":",
                label="LG, $z_2$ (F2 alone)")
    canvas.legend("step", ["z1", "z2", "z2_alone"], loc="upper right")


def _slider(name: str) -> Slider:
    lo, hi, step = EXPLORER_RANGES["avc"][name]
    return Slider(name, f"{name} ({_UNITS[name]})", lo, hi, step)


#: The AVC model explorer (Chapter IV).
AVC_MODEL = ExplorerSpec(
    key="avc",
    title="The AVC model (Chapter IV)",
    controls=(Choice("case", "case", tuple((c, f"{c} (Table 4.1)") for c in CASES),
                     {c: {f: getattr(TABLE_4_1[c], f) for f in AVC_FIELDS} for c in CASES}),
              *(_slider(name) for name in AVC_FIELDS)),
    defaults={"case": "3BM", **{f: getattr(TABLE_4_1["3BM"], f) for f in AVC_FIELDS}},
    panels=_panels, compute=_compute, draw=_draw)
