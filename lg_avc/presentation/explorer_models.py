"""Explorer of the 2-DOF AVC model (Figure 4.1, eq. 4.1-4.5, Chapter IV).

Three panels: the pole-zero map (poles as asterisks, zeros of ``z22`` as
circles, section 4.2.3), the Bode plot of ``z22`` (thesis input scaling: a
unit input is the force ``F2``, eq. 4.13) and the response of both masses to
the forces switched on at ``t = 0`` (section 4.3.4), with the LM counter-force
``F1`` and without it. A case selector loads a row of Table 4.1. The axes are
fixed, so a change shows as movement.

Explorer of the cancellation at the engine's cycle rate (Chapter VII and beyond).

The periodic impact force of :mod:`lg_avc.studies.cancellation.impact` drives
the Table 4.1 model at the cycle rate ``omega_0 = 2 pi / T``; a feedforward
strategy of :data:`~lg_avc.studies.cancellation.STRATEGY_LABELS` supplies a
counter-force, delivered with an amplitude error ``e`` and a phase error
``phi`` (``(1 + e) e^{j phi}`` times the intended phasors, every harmonic).
Panels: ``z2`` and the transmitted force ``FT`` over two cycles, each divided
by its peak without counter-force (so the axes stay fixed whatever the cycle
time), and the harmonic levels of both in dB re the uncontrolled fundamental.
The cycle time moves the operating point; the masses, stiffnesses and damping
stay those of the case.

Explorer of the three quarter cars of Chapter V ([44], [45], [46]).

A model selector picks the smart suspension of [44] (constant extra damping
``v1`` and stiffness ``v2``, eq. 5.10-5.12), the LQR active suspension of
[45] (weights ``Q = diag(q1..q4)``, ``R = r``, section 5.2.2, with the printed
designs A-E as presets) or the active suspension of [46] (the H2 stand-in
with its weights and the tyre damping ``ct``). Panels: suspension travel per
road displacement against frequency (Hz), the travel after a unit step of
road displacement, and the poles; the passive car of the same table is drawn
dotted in each.

Explorer of the design study's absorber and mount (notebook 10).

The LG sits on its mount (frequency ``f_m = sqrt(k3/M2)/2 pi``, damping ratio
``zeta_3``) and carries the LM retuned as a vibration absorber (``k1 = 0``,
``k2 = M1 (nu omega_0)^2`` with tuning ``nu`` and damping ratio ``zeta``;
:func:`lg_avc.studies.design.tuned_absorber`). The impact force's fundamental
is the one that moves the 5 kg PRA through its fixed travel, so it grows as
``omega^2`` when the cycle rate drifts. Panels: the force on the base over the
impact force, ``|FT/F2|`` in dB, for the mount alone, the passive absorber and
the adaptive absorber (retuned to every rate), against frequency, with the
cycle rate, the drift band and the target; and the absorber's stroke
``|z1 - z2|`` in mm against the actuator's stroke limit. The worst values over
the band are computed on a grid through every resonance inside it, so an
undamped resonance in the band reads as unbounded.

The list of the workbook's explorers.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import numpy as np
from collections.abc import Mapping

from lg_avc.assumptions import EXPLORER_RANGES, MOUNT_DAMPING, MOUNT_SWEEP, PRA_TRAVEL
from lg_avc.core.avc import avc_state_space
from lg_avc.core.frequency import frequency_response, log_grid, magnitude_db, phase_deg
from lg_avc.core.parameters import AVCParameters, CASES, TABLE_4_1
from lg_avc.core.validation import FINITE, NONNEGATIVE, POSITIVE, ParameterError, ParameterSet, checked, choice, instance, integer, mapping, pair, param, real, text
from lg_avc.presentation.explorers import Choice, ExplorerSpec, Invalid, Slider
from lg_avc.studies.absorber import absorber_response, adaptive_absorber_response, model_arrays, mount_alone_response, mount_frequency, static_deflection, tuned_absorber, two_mass_poles, with_mount
from lg_avc.studies.actuator import InertialActuator
from lg_avc.studies.cancellation import HarmonicResponse, STRATEGY_LABELS, harmonic_response, operating_point
from lg_avc.studies.design import DesignTarget
from lg_avc.studies.impact import impact_profile
from lg_avc.studies.methodology import pra_mass
from lg_avc.studies.quarter_car import DEFAULT_H2_WEIGHTS, H2Weights, LQR_WEIGHTS, REPRESENTATIVE_ELEMENTS, SuspensionLQRWeights, TABLE_5_1, TABLE_5_2, TABLE_5_3, closed_loop_45, closed_loop_46, h2_design_46, lqr_design_45, passive_44, passive_45, passive_46, smart_44
from lg_avc.studies.road import road_frequency_response, road_step_response
from lg_avc.studies.transients import consistent_profile

__all__ = ["AVC_FIELDS", "AVCLimits", "AVCState", "avc_state", "AVC_MODEL", "CancellationState", "cancellation_state", "CANCELLATION", "QUARTER_CAR_MODELS", "QuarterCarState", "quarter_car_state", "QUARTER_CAR", "DesignState", "design_state", "DESIGN", "EXPLORERS"]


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


#: Level shown for a harmonic that is absent (even orders) or cancelled, dB.
_FLOOR_DB = -80.0


@dataclasses.dataclass(frozen=True)
class CancellationState:
    """What the cancellation panels draw.

    Attributes
    ----------
    cycles : ndarray
        Time in cycles ``t / T`` (two cycles).
    z2_open, z2, ft_open, ft : ndarray
        ``z2`` and ``FT`` without and with the counter-force, each divided by
        the peak of its uncontrolled waveform.
    orders : ndarray of int
        Odd harmonic orders (the impact train has no even ones).
    z2_open_db, z2_db, ft_open_db, ft_db : ndarray
        Harmonic levels, dB re the uncontrolled fundamental of the same signal.
    z2_peak_open, ft_peak_open : float
        Peaks of the uncontrolled waveforms, m and N.
    z2_change_db, ft_change_db : float
        RMS with counter-force over RMS without, dB.
    counter_force_peak, lm_stroke_peak : float
        Peak counter-force, N, and peak LM displacement ``z1``, m (on the time grid).
    omega : float
        Cycle rate, rad/s.
    notes : tuple of str
    """

    cycles: np.ndarray
    z2_open: np.ndarray
    z2: np.ndarray
    ft_open: np.ndarray
    ft: np.ndarray
    orders: np.ndarray
    z2_open_db: np.ndarray
    z2_db: np.ndarray
    ft_open_db: np.ndarray
    ft_db: np.ndarray
    z2_peak_open: float
    ft_peak_open: float
    z2_change_db: float
    ft_change_db: float
    counter_force_peak: float
    lm_stroke_peak: float
    omega: float
    notes: tuple[str, ...] = ()


@functools.lru_cache(maxsize=16)
def _operating_point(p: AVCParameters) -> tuple[object, dict[str, HarmonicResponse]]:
    profile = impact_profile(p)
    return profile, operating_point(p, profile)


@functools.lru_cache(maxsize=4)
def _basis(max_order: int, points_per_cycle: int) -> tuple[np.ndarray, np.ndarray]:
    """Two cycles in cycles ``t/T`` and ``exp(j h 2 pi t/T)`` for orders ``1..max_order``: a
    harmonic sum is then ``Re(X basis)`` (the same for every cycle time)."""
    cycles = np.linspace(0.0, 2.0, 2 * points_per_cycle + 1)
    basis = np.exp(2j * np.pi * np.outer(np.arange(1, max_order + 1), cycles))
    basis.setflags(write=False)
    return cycles, basis


def _sum(phasors: np.ndarray, basis: np.ndarray) -> np.ndarray:
    """``Re(sum_h X_h basis_h)`` (einsum: a product this small runs faster without BLAS threads)."""
    return np.real(np.einsum("h,hk->k", phasors, basis))


def _levels(signal: np.ndarray, reference: complex, orders: np.ndarray) -> np.ndarray:
    with np.errstate(divide="ignore"):
        db = 20.0 * np.log10(np.abs(signal[orders - 1]) / abs(reference))
    return np.maximum(db, _FLOOR_DB)


@checked(case=choice(CASES), cycle_time=POSITIVE, strategy=choice(tuple(STRATEGY_LABELS)),
         amplitude_error=real(ge=-1), phase_error_deg=FINITE, points_per_cycle=integer(ge=1))
def cancellation_state(case: str, cycle_time: float, strategy: str, amplitude_error: float,
                       phase_error_deg: float, points_per_cycle: int = 256) -> CancellationState:
    """Steady state at the cycle rate of one strategy delivered with errors.

    Parameters
    ----------
    case : {"3BM", "5BM", "3BC"}
        Table 4.1 case: masses, stiffnesses, damping and forces.
    cycle_time : float
        Cycle time ``T``, s (> 0).
    strategy : str
        A key of :data:`~lg_avc.studies.cancellation.STRATEGY_LABELS`.
    amplitude_error : float
        ``e`` (>= -1): the counter-force is delivered as ``(1 + e)`` times the intended one.
    phase_error_deg : float
        ``phi``, degrees.
    points_per_cycle : int
        Time samples per cycle (>= 1).

    Raises
    ------
    ParameterError
        For an unknown case or strategy, or a value outside its range (the message names it).
    """
    p = TABLE_4_1[case].replace(cycle_time=cycle_time)
    profile, op = _operating_point(p)
    base, chosen = op["none"], op[strategy]
    error = (1.0 + amplitude_error) * np.exp(1j * math.radians(phase_error_deg))
    r = harmonic_response(p, profile, F1=chosen.signals["F1"] * error,
                          Fc=chosen.signals["Fc"] * error)
    cycles, basis = _basis(profile.max_order, points_per_cycle)
    waves = {name: (_sum(base.signals[name], basis), _sum(r.signals[name], basis))
             for name in ("z2", "FT")}
    peaks = {name: float(np.max(np.abs(w[0]))) for name, w in waves.items()}
    odd = profile.orders[profile.orders % 2 == 1]
    path = "Fc" if np.any(chosen.signals["Fc"] != 0) else "F1"
    counter = float(np.max(np.abs(_sum(r.signals[path], basis))))
    stroke = float(np.max(np.abs(_sum(r.signals["z1"], basis))))
    notes = []
    if strategy != "none" and amplitude_error == -1.0:
        notes.append("The counter-force is zero (amplitude error -100 %), so the response is "
                     "the one without counter-force.")
    return CancellationState(
        cycles, waves["z2"][0] / peaks["z2"], waves["z2"][1] / peaks["z2"],
        waves["FT"][0] / peaks["FT"], waves["FT"][1] / peaks["FT"], odd,
        _levels(base.signals["z2"], base.signals["z2"][0], odd),
        _levels(r.signals["z2"], base.signals["z2"][0], odd),
        _levels(base.signals["FT"], base.signals["FT"][0], odd),
        _levels(r.signals["FT"], base.signals["FT"][0], odd),
        peaks["z2"], peaks["FT"],
        20.0 * math.log10(max(r.rms("z2"), 1e-300) / base.rms("z2")),
        20.0 * math.log10(max(r.rms("FT"), 1e-300) / base.rms("FT")),
        counter, stroke, profile.omega, tuple(notes))


def _compute_cancellation(values: Mapping[str, object]):
    try:
        return cancellation_state(values["case"], values["cycle_time"], values["strategy"],
                                  values["amplitude_error"], values["phase_error"])
    except ParameterError as exc:
        return Invalid(f"Invalid parameters: {exc}")


def _panels_cancellation(fig) -> dict:
    grid = fig.add_gridspec(2, 2)
    z2 = fig.add_subplot(grid[0, 0])
    ft = fig.add_subplot(grid[1, 0], sharex=z2)
    lev = fig.add_subplot(grid[:, 1])
    z2.set(xlim=(0.0, 2.0), ylim=(-1.6, 1.6), ylabel="$z_2$ / peak without (-)",
           title="LG displacement $z_2$ over two cycles")
    ft.set(ylim=(-1.6, 1.6), xlabel="Time (cycles, $t/T$)", ylabel="$F_T$ / peak without (-)",
           title="Force transmitted to the base $F_T$")
    lev.set(xlim=(0.0, 16.0), ylim=(_FLOOR_DB - 5.0, 40.0), xlabel="Harmonic order (-)",
            ylabel="Level (dB re uncontrolled fundamental)", title="Harmonic levels")
    return {"z2": z2, "ft": ft, "levels": lev}


def _draw_cancellation(canvas, d: CancellationState) -> None:
    grey = {"color": "0.45", "linestyle": ":"}
    canvas.line("z2_open", "z2", d.cycles, d.z2_open, label="no counter-force", **grey)
    canvas.line("z2", "z2", d.cycles, d.z2, color="#d62728", label="with counter-force")
    canvas.legend("z2", ["z2_open", "z2"], loc="upper right")
    canvas.line("ft_open", "ft", d.cycles, d.ft_open, label="no counter-force", **grey)
    canvas.line("ft", "ft", d.cycles, d.ft, color="#1f77b4", label="with counter-force")
    canvas.legend("ft", ["ft_open", "ft"], loc="upper right")
    shift = 0.18
    canvas.line("z2_open_db", "levels", d.orders - shift, d.z2_open_db, linestyle="none",
                marker="o", markerfacecolor="none", color="#d62728", label="$z_2$ without")
    canvas.line("z2_db", "levels", d.orders - shift, d.z2_db, linestyle="none", marker="o",
                color="#d62728", label="$z_2$ with")
    canvas.line("ft_open_db", "levels", d.orders + shift, d.ft_open_db, linestyle="none",
                marker="s", markerfacecolor="none", color="#1f77b4", label="$F_T$ without")
    canvas.line("ft_db", "levels", d.orders + shift, d.ft_db, linestyle="none", marker="s",
                color="#1f77b4", label="$F_T$ with")
    canvas.legend("levels", ["z2_open_db", "z2_db", "ft_open_db", "ft_db"], loc="lower left",
                  ncols=2)
    canvas.text("readout", "levels", 0.97, 0.97,          # plain text: no mathtext per update
                f"\u03c9\u2080 = 2\u03c0/T = {d.omega:.1f} rad/s\n"
                f"peak z2 without: {1e3 * d.z2_peak_open:.3g} mm\n"
                f"peak FT without: {d.ft_peak_open:.3g} N\n"
                f"RMS change: z2 {d.z2_change_db:+.1f} dB, FT {d.ft_change_db:+.1f} dB\n"
                f"peak counter-force: {d.counter_force_peak:.3g} N\n"
                f"peak LM stroke z1: {1e3 * d.lm_stroke_peak:.3g} mm",
                ha="right", va="top", fontsize=8.5,
                bbox={"boxstyle": "round", "facecolor": "white", "edgecolor": "0.7"})


_R = EXPLORER_RANGES["cancellation"]
_ERRORS = ("strategy", tuple(k for k in STRATEGY_LABELS if k != "none"))


#: The cancellation explorer (Chapter VII).
CANCELLATION = ExplorerSpec(
    key="cancellation",
    title="Cancellation at the cycle rate (Chapter VII)",
    controls=(
        Choice("case", "case", tuple((c, f"{c} (Table 4.1)") for c in CASES),
               {c: {"cycle_time": TABLE_4_1[c].cycle_time} for c in CASES}),
        Slider("cycle_time", "T (s)", *_R["cycle_time"], fmt=".3f"),
        Choice("strategy", "strategy", tuple(STRATEGY_LABELS.items())),
        Slider("amplitude_error", "ampl. error", *_R["amplitude_error"], fmt="+.0%",
               when=_ERRORS),
        Slider("phase_error", "phase (deg)", *_R["phase_error"], fmt="+.0f", when=_ERRORS),
    ),
    defaults={"case": "3BM", "cycle_time": TABLE_4_1["3BM"].cycle_time, "strategy": "cancel_z2",
              "amplitude_error": 0.1, "phase_error": 10.0},
    panels=_panels_cancellation, compute=_compute_cancellation, draw=_draw_cancellation)


#: Model key -> label.
QUARTER_CAR_MODELS = {"44": "[44] smart suspension", "45": "[45] LQR active suspension",
                      "46": "[46] active suspension (H2)"}


_TABLES = {"44": TABLE_5_1, "45": TABLE_5_2, "46": TABLE_5_3}
_HZ = (0.1, 100.0)
_TIME = (0.0, 3.0)


@dataclasses.dataclass(frozen=True)
class QuarterCarState:
    """What the quarter-car panels draw.

    Attributes
    ----------
    hz : ndarray
        Frequency, Hz.
    passive_db, active_db : ndarray
        ``|travel / road displacement|``, dB re 1 m/m.
    t, passive_step, active_step : ndarray
        Travel after a unit road-displacement step, m per m.
    passive_poles, active_poles : ndarray
        rad/s.
    peak_hz, peak_db : float
        Highest peak of the controlled travel response.
    notes : tuple of str
    """

    hz: np.ndarray
    passive_db: np.ndarray
    active_db: np.ndarray
    t: np.ndarray
    passive_step: np.ndarray
    active_step: np.ndarray
    passive_poles: np.ndarray
    active_poles: np.ndarray
    peak_hz: float
    peak_db: float
    notes: tuple[str, ...] = ()


def _models(v: Mapping[str, object]):
    model = v["model"]
    if model == "44":
        p = TABLE_5_1.replace(ms=v["ms"], mu=v["mu"])
        return passive_44(p), smart_44(p, v["v1"], v["v2"])
    if model == "45":
        p = TABLE_5_2.replace(ms=v["ms"], mu=v["mu"])
        weights = SuspensionLQRWeights(v["q1"], v["q2"], v["q3"], v["q4"], v["r"])
        return passive_45(p), closed_loop_45(lqr_design_45(weights, p), p)
    if model == "46":
        p = TABLE_5_3.replace(ms=v["ms"], mu=v["mu"], ct=v["ct"])
        weights = H2Weights(v["rho_travel"], v["rho_tyre"])
        return passive_46(p), closed_loop_46(h2_design_46(weights, p), p)
    raise ParameterError(f"model must be one of {tuple(QUARTER_CAR_MODELS)}; got {model!r}")


@checked(values=mapping(text()), points=integer(ge=3))
def quarter_car_state(values: Mapping[str, object], points: int = 400) -> QuarterCarState:
    """Travel responses and poles of the selected model and its passive car.

    ``values`` are the explorer's control values (``model`` and the parameters of that
    model; the parameter tables check them); ``points`` sample the frequency axis (>= 3).
    """
    passive, active = _models(values)
    hz = log_grid(*_HZ, points_per_decade=points // 3)
    omega = 2.0 * math.pi * hz
    t = np.linspace(*_TIME, 600)
    db = {}
    steps = {}
    for name, sys in (("passive", passive), ("active", active)):
        db[name] = magnitude_db(road_frequency_response(sys, omega, "travel", "displacement"))
        steps[name] = road_step_response(sys, t, "travel", "displacement").y
    k = int(np.argmax(db["active"]))
    notes = []
    if values["model"] == "44" and values["v1"] == 0 and values["v2"] == 0:
        notes.append("v1 = v2 = 0: the smart suspension adds no damping and no stiffness, so it "
                     "is the passive car (the two curves coincide).")
    return QuarterCarState(hz, db["passive"], db["active"], t, steps["passive"], steps["active"],
                           passive.poles(), active.poles(), float(hz[k]), float(db["active"][k]),
                           tuple(notes))


def _compute_quarter_car(values: Mapping[str, object]):
    try:
        return quarter_car_state(values)
    except ParameterError as exc:
        return Invalid(f"Invalid parameters: {exc}")


def _panels_quarter_car(fig) -> dict:
    grid = fig.add_gridspec(2, 2)
    fr = fig.add_subplot(grid[0, 0])
    step = fig.add_subplot(grid[1, 0])
    pz = fig.add_subplot(grid[:, 1])
    fr.set(xscale="log", xlim=_HZ, ylim=(-70.0, 30.0), xlabel="Frequency (Hz)",
           ylabel="|travel / road| (dB re 1 m/m)", title="Suspension travel per road displacement")
    step.set(xlim=_TIME, ylim=(-2.0, 2.5), xlabel="Time (s)", ylabel="Travel (m per m of step)",
             title="Travel after a unit road-displacement step")
    pz.set(xlim=(-160.0, 5.0), ylim=(-90.0, 90.0), xlabel="Real axis (1/s)",
           ylabel="Imaginary axis (rad/s)", title="Poles")
    pz.axhline(0, color="0.5", linewidth=0.8)
    pz.axvline(0, color="0.5", linewidth=0.8)
    return {"frequency": fr, "step": step, "poles": pz}


def _draw_quarter_car(canvas, d: QuarterCarState) -> None:
    grey = {"color": "0.45", "linestyle": ":"}
    canvas.line("fr_passive", "frequency", d.hz, d.passive_db, label="passive", **grey)
    canvas.line("fr_active", "frequency", d.hz, d.active_db, color="#d62728", label="controlled")
    canvas.line("fr_peak", "frequency", [d.peak_hz], [d.peak_db], linestyle="none", marker="v",
                color="#d62728", label="highest peak")
    canvas.legend("frequency", ["fr_passive", "fr_active", "fr_peak"], loc="lower left")
    canvas.line("step_passive", "step", d.t, d.passive_step, label="passive", **grey)
    canvas.line("step_active", "step", d.t, d.active_step, color="#d62728", label="controlled")
    canvas.legend("step", ["step_passive", "step_active"], loc="upper right")
    canvas.line("poles_passive", "poles", d.passive_poles.real, d.passive_poles.imag,
                linestyle="none", marker="x", markersize=9, color="0.45", label="passive")
    canvas.line("poles_active", "poles", d.active_poles.real, d.active_poles.imag,
                linestyle="none", marker="*", markersize=11, color="#d62728", label="controlled")
    canvas.legend("poles", ["poles_passive", "poles_active"], loc="upper left")
    outside = int(np.sum(d.active_poles.real < -160.0))
    canvas.text("readout", "poles", 0.97, 0.03,
                f"highest peak: {d.peak_db:+.1f} dB at {d.peak_hz:.3g} Hz"
                + (f"\n{outside} pole(s) left of the axis" if outside else ""),
                ha="right", va="bottom", fontsize=8.5,
                bbox={"boxstyle": "round", "facecolor": "white", "edgecolor": "0.7"})


_R_quarter_car = EXPLORER_RANGES["quarter_car"]


def _log(name: str, label: str, when: str) -> Slider:
    return Slider(name, label, *_R_quarter_car[name], log=True, fmt=".3g", when=("model", (when,)))


_LQR = {k: {"q1": w.q1, "q2": w.q2, "q3": w.q3, "q4": w.q4, "r": w.r} for k, w in LQR_WEIGHTS.items()}


#: The quarter-car explorer (Chapter V).
QUARTER_CAR = ExplorerSpec(
    key="quarter_car",
    title="The quarter cars of Chapter V",
    controls=(
        Choice("model", "model", tuple(QUARTER_CAR_MODELS.items()),
               {m: {"ms": t.ms, "mu": t.mu} for m, t in _TABLES.items()}),
        Slider("ms", "ms (kg)", *_R_quarter_car["ms"]),
        Slider("mu", "mu (kg)", *_R_quarter_car["mu"]),
        Slider("v1", "v1 (N s/m)", *_R_quarter_car["v1"], when=("model", ("44",))),
        Slider("v2", "v2 (N/m)", *_R_quarter_car["v2"], when=("model", ("44",))),
        Choice("lqr", "preset", tuple((k, f"LQR {k} (section 5.2.2)") for k in LQR_WEIGHTS),
               _LQR, when=("model", ("45",))),
        _log("q1", "q1", "45"), _log("q2", "q2", "45"), _log("q3", "q3", "45"),
        _log("q4", "q4", "45"), _log("r", "r", "45"),
        _log("rho_travel", "rho travel", "46"), _log("rho_tyre", "rho tyre", "46"),
        Slider("ct", "ct (N s/m)", *_R_quarter_car["ct"], when=("model", ("46",))),
    ),
    defaults={"model": "45", "ms": TABLE_5_2.ms, "mu": TABLE_5_2.mu,
              "v1": REPRESENTATIVE_ELEMENTS.v1, "v2": REPRESENTATIVE_ELEMENTS.v2,
              "lqr": "C", **_LQR["C"], "rho_travel": DEFAULT_H2_WEIGHTS.rho_travel,
              "rho_tyre": DEFAULT_H2_WEIGHTS.rho_tyre, "ct": TABLE_5_3.ct},
    panels=_panels_quarter_car, compute=_compute_quarter_car, draw=_draw_quarter_car)


#: Frequency axis of the panels, Hz (both cycle rates of Table 4.1 inside).
_F_AXIS = (2.0, 10.0)
_DB_AXIS = (-80.0, 20.0)
_STROKE_AXIS = (0.1, 1000.0)
_CURVES = ("mount", "passive", "adaptive")


@dataclasses.dataclass(frozen=True)
class DesignState:
    """What the design panels draw.

    Attributes
    ----------
    frequency : ndarray
        Frequency axis, Hz.
    ft_db : mapping of str to ndarray
        ``|FT/F2|`` in dB for ``"mount"``, ``"passive"`` and ``"adaptive"``
        (clipped to the panel; ``inf`` at an undamped resonance).
    stroke_mm : mapping of str to ndarray
        Absorber stroke ``|z1 - z2|`` at the fixed-travel force, mm, for
        ``"passive"`` and ``"adaptive"``.
    cycle_rate : float
        ``1/T``, Hz.
    band : (float, float)
        The drift band, Hz.
    worst_db : mapping of str to float
        Largest ``|FT/F2|`` over the band, dB, on a grid through every
        resonance inside it (``inf``: an undamped resonance in the band).
    worst_stroke_mm : mapping of str to float
        Largest absorber stroke over the band, mm.
    static_sag : float
        Sag of the LG on its mount under gravity, m.
    target_db : float
        ``-DesignTarget.reduction_db``.
    stroke_limit_mm : float
    notes : tuple of str
    """

    frequency: np.ndarray
    ft_db: Mapping[str, np.ndarray]
    stroke_mm: Mapping[str, np.ndarray]
    cycle_rate: float
    band: tuple[float, float]
    worst_db: Mapping[str, float]
    worst_stroke_mm: Mapping[str, float]
    static_sag: float
    target_db: float
    stroke_limit_mm: float
    notes: tuple[str, ...] = ()


@functools.lru_cache(maxsize=4)
def _force_per_omega2(case: str) -> float:
    """``|A_1| / omega^2`` of the impact force that moves the PRA its fixed travel, N s^2."""
    p = TABLE_4_1[case]
    profile = consistent_profile(impact_profile(p), pra_mass(p.M2), PRA_TRAVEL.value)
    return abs(profile.phasors()[0]) / p.operating_frequency ** 2


@functools.lru_cache(maxsize=2)
def _axis(points: int) -> np.ndarray:
    w = 2.0 * np.pi * np.linspace(*_F_AXIS, points)
    w.setflags(write=False)
    return w


def _db(ft) -> np.ndarray:
    with np.errstate(divide="ignore"):
        return 20.0 * np.log10(np.abs(ft))


@checked(case=choice(CASES), mount_frequency_hz=POSITIVE, mount_damping=NONNEGATIVE,
         tuning=POSITIVE, absorber_damping=NONNEGATIVE, drift=real(ge=0, lt=1),
         points=integer(ge=2))
def design_state(case: str, mount_frequency_hz: float, mount_damping: float, tuning: float,
                 absorber_damping: float, drift: float, points: int = 801) -> DesignState:
    """The absorber and mount of one design, over the frequency axis and the drift band.

    Parameters
    ----------
    case : str
        Table 4.1 case: the masses, the LM damper and the cycle time.
    mount_frequency_hz : float
        ``sqrt(k3/M2)/2 pi``, Hz (> 0).
    mount_damping : float
        ``zeta_3`` (>= 0).
    tuning : float
        Absorber frequency over the cycle rate (> 0).
    absorber_damping : float
        Absorber damping ratio ``c/(2 sqrt(k M1))`` (>= 0).
    drift : float
        Half-width of the band of cycle rates, a fraction of ``omega_0`` (>= 0, < 1).
    points : int
        Points of the frequency axis (>= 2).

    Raises
    ------
    ParameterError
        For an unknown case or a value outside its range (the message names it).
    """
    fm, zm, nu, za = mount_frequency_hz, mount_damping, tuning, absorber_damping
    p = with_mount(TABLE_4_1[case], 2.0 * np.pi * fm, zm)
    w0 = p.operating_frequency
    absorber = tuned_absorber(p, tuning=nu, damping_ratio=za)
    a1 = _force_per_omega2(case)
    target = DesignTarget()

    model = dict(model_arrays(p), M1=absorber.mass, k1=0.0, k2=absorber.stiffness,
                 c=absorber.damping)
    lo, hi = (1.0 - drift) * w0, (1.0 + drift) * w0
    # the band grid passes through every resonance inside it: the coupled system's natural
    # frequencies (passive absorber) and the mount's own (the mount alone)
    natural = np.concatenate([np.abs(two_mass_poles(**model)), [math.sqrt(p.k3 / p.M2)]])
    band = np.unique(np.concatenate([np.linspace(lo, hi, 201),
                                     natural[(natural >= lo) & (natural <= hi)]]))
    w = _axis(points)
    curves, strokes, worst, worst_stroke = {}, {}, {}, {}
    for grid, store_ft, store_stroke in ((w, curves, strokes), (band, worst, worst_stroke)):
        F = a1 * grid ** 2
        with np.errstate(divide="ignore", invalid="ignore"):
            _, ft_alone = mount_alone_response(p, grid, F)
            passive = absorber_response(p, absorber, grid, F)
            adaptive = adaptive_absorber_response(p, absorber, grid, F).response
            ft = {"mount": ft_alone / F, "passive": passive.FT / F, "adaptive": adaptive.FT / F}
            stroke = {"passive": 1e3 * np.abs(passive.stroke), "adaptive": 1e3 * np.abs(adaptive.stroke)}
        for key, value in ft.items():
            db = _db(value)
            store_ft[key] = np.where(np.isnan(db), np.inf, db)      # nan: 0/0 at a resonance
        for key, value in stroke.items():
            store_stroke[key] = np.where(np.isnan(value), np.inf, value)
    worst = {k: float(np.max(v)) for k, v in worst.items()}
    worst_stroke = {k: float(np.max(v)) for k, v in worst_stroke.items()}
    notes = []
    if drift == 0.0:
        notes.append("The drift is zero: the band is the cycle rate alone.")
    if za == 0.0 and zm == 0.0:
        notes.append("Absorber and mount are undamped: their resonances are unbounded (drawn "
                     "clipped).")
    clip = lambda y, lim: np.clip(y, lim[0] - 10.0, lim[1] + 10.0)   # noqa: E731
    return DesignState(
        w / (2.0 * np.pi), {k: clip(v, _DB_AXIS) for k, v in curves.items()},
        {k: np.clip(v, _STROKE_AXIS[0] / 2, _STROKE_AXIS[1] * 2) for k, v in strokes.items()},
        w0 / (2.0 * np.pi), (lo / (2.0 * np.pi), hi / (2.0 * np.pi)), worst, worst_stroke,
        static_deflection(p)[0], -target.reduction_db, 1e3 * InertialActuator().stroke_limit,
        tuple(notes))


def _compute_design(values: Mapping[str, object]):
    try:
        return design_state(values["case"], values["mount_frequency"], values["mount_damping"],
                            values["tuning"], values["absorber_damping"], values["drift"])
    except ParameterError as exc:
        return Invalid(f"Invalid parameters: {exc}")


def _panels_design(fig) -> dict:
    ft, stroke = fig.subplots(1, 2, gridspec_kw={"width_ratios": (1.35, 1.0)})
    ft.set(xlim=_F_AXIS, ylim=_DB_AXIS, xlabel="Frequency (Hz)",
           ylabel="$|F_T/F_2|$ (dB)", title="Force on the base per impact force")
    stroke.set(xlim=_F_AXIS, ylim=_STROKE_AXIS, yscale="log", xlabel="Frequency (Hz)",
               ylabel="Absorber stroke $|z_1 - z_2|$ (mm)",
               title="Stroke at the force of the fixed PRA travel")
    return {"ft": ft, "stroke": stroke}


def _fmt(db: float) -> str:
    return "unbounded" if math.isinf(db) else f"{db:+.1f}"


_COLORS = {"mount": "0.35", "passive": "#1f77b4", "adaptive": "#2ca02c"}
_LABELS = {"mount": "mount alone", "passive": "absorber, fixed tuning",
           "adaptive": "absorber retuned to each rate"}
_SHORT = {"mount": "mount", "passive": "fixed", "adaptive": "retuned"}


def _draw_design(canvas, d: DesignState) -> None:
    for key in _CURVES:
        canvas.line(f"ft_{key}", "ft", d.frequency, d.ft_db[key], color=_COLORS[key],
                    linestyle=":" if key == "mount" else "-", label=_LABELS[key])
    for key in ("passive", "adaptive"):
        canvas.line(f"stroke_{key}", "stroke", d.frequency, d.stroke_mm[key], color=_COLORS[key],
                    label=_LABELS[key])
    lo, hi = d.band
    for panel, ylim in (("ft", _DB_AXIS), ("stroke", _STROKE_AXIS)):
        canvas.line(f"{panel}_w0", panel, [d.cycle_rate] * 2, ylim, color="0.5", linewidth=0.8,
                    label="cycle rate 1/T")
        canvas.line(f"{panel}_band", panel, [lo, lo, np.nan, hi, hi], [*ylim, np.nan, *ylim],
                    color="0.5", linestyle="--", linewidth=0.8, label="drift band")
    canvas.line("target", "ft", _F_AXIS, [d.target_db] * 2, color="#d62728", linestyle="-.",
                linewidth=1.0, label=f"target {d.target_db:g} dB")
    canvas.line("limit", "stroke", _F_AXIS, [d.stroke_limit_mm] * 2, color="#d62728",
                linestyle="-.", linewidth=1.0, label=f"stroke limit {d.stroke_limit_mm:g} mm")
    canvas.legend("ft", [f"ft_{k}" for k in _CURVES] + ["target", "ft_band"], loc="lower left",
                  fontsize=7)
    canvas.legend("stroke", ["stroke_passive", "stroke_adaptive", "limit", "stroke_w0"],
                  loc="upper right", fontsize=7)
    worst = ", ".join(f"{_SHORT[k]} {_fmt(d.worst_db[k])}" for k in _CURVES)
    stroke = ", ".join(f"{_SHORT[k]} {d.worst_stroke_mm[k]:.3g}" for k in ("passive", "adaptive"))
    canvas.text("readout", "ft", 0.98, 0.98,          # plain text, short: glyphs cost per update
                f"band {lo:.2f}-{hi:.2f} Hz, sag {1e3 * d.static_sag:.3g} mm\n"
                f"worst |FT/F2| (dB): {worst}\nworst stroke (mm): {stroke}",
                ha="right", va="top", fontsize=7.5,
                bbox={"boxstyle": "round", "facecolor": "white", "edgecolor": "0.7"})


_R_design = EXPLORER_RANGES["design"]

#: The design explorer (notebook 10).
DESIGN = ExplorerSpec(
    key="design",
    title="Absorber and mount (design study)",
    controls=(
        Choice("case", "case", tuple((c, f"{c} (Table 4.1)") for c in CASES),
               {c: {"mount_frequency": mount_frequency(TABLE_4_1[c]) / (2.0 * np.pi)} for c in CASES}),
        Slider("mount_frequency", "mount (Hz)", *_R_design["mount_frequency"], fmt=".2f"),
        Slider("mount_damping", "mount ζ3", *_R_design["mount_damping"], fmt=".3f"),
        Slider("tuning", "tuning ν", *_R_design["tuning"], fmt=".2f"),
        Slider("absorber_damping", "absorber ζ", *_R_design["absorber_damping"], fmt=".3f"),
        Slider("drift", "drift ±", *_R_design["drift"], fmt=".0%"),
    ),
    # notebook 10's summary design: its damped mount, the LM retuned with Table 4.1's damper
    defaults={"case": "3BM", "mount_frequency": MOUNT_SWEEP["summary_frequency"],
              "mount_damping": MOUNT_DAMPING["design"], "tuning": 1.0,
              "absorber_damping": round(tuned_absorber(TABLE_4_1["3BM"]).damping_ratio, 3),
              "drift": DesignTarget().drift},
    panels=_panels_design, compute=_compute_design, draw=_draw_design, figsize=(9.0, 4.6))


#: Every explorer by key, in the order of ``notebooks/09_explore.ipynb``.
EXPLORERS = {spec.key: spec for spec in (AVC_MODEL, CANCELLATION, QUARTER_CAR, DESIGN)}
