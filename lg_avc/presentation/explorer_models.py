"""The workbook's four explorers: the AVC model, the cancellation, the quarter cars, the design.

* **The AVC model** (Figure 4.1, eq. 4.1-4.5): the pole-zero map (poles as asterisks, zeros
  of ``z22`` as circles, section 4.2.3), the Bode plot of ``z22`` (thesis input scaling: a
  unit input is the force ``F2``, eq. 4.13) and the response of both masses to the forces
  switched on at ``t = 0``, with and without the LM counter-force ``F1``.
* **The cancellation at the cycle rate** (Chapter VII): the impact force of
  :mod:`lg_avc.studies.impact` drives the Table 4.1 model at ``omega_0 = 2 pi / T``; a
  feedforward strategy supplies a counter-force delivered as ``(1 + e) e^{j phi}`` times the
  intended phasors. ``z2`` and the transmitted force ``FT`` over two cycles are divided by
  their peaks without counter-force (fixed axes whatever the cycle time), beside their
  harmonic levels in dB re the uncontrolled fundamental.
* **The quarter cars of Chapter V**: the smart suspension of [44] (extra damping ``v1`` and
  stiffness ``v2``, eq. 5.10-5.12), the LQR active suspension of [45] (weights
  ``Q = diag(q1..q4)``, ``R = r``, the printed designs A-E as presets) and the H2 stand-in for
  [46]: travel per road displacement, the travel after a unit road step, the poles; the
  passive car of the same table dotted.
* **The absorber and the mount** (notebook 10): the LM retuned as a vibration absorber
  (``k1 = 0``, ``k2 = M1 (nu omega_0)^2``, damping ratio ``zeta``) on an LG whose mount
  frequency ``sqrt(k3/M2)/2 pi`` and damping ratio ``zeta_3`` are free; the impact force is
  the one that moves the PRA through its fixed travel, so it grows as ``omega^2``. Panels:
  ``|FT/F2|`` in dB and the absorber's stroke over frequency, with the cycle rate, the drift
  band, the target and the stroke limit. The worst values over the band are taken on a grid
  through every resonance inside it, so an undamped resonance in the band reads as unbounded.

The axes of every panel are fixed, so a change shows as movement.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping

import numpy as np

from lg_avc.assumptions import MOUNT_DAMPING, MOUNT_SWEEP, PRA_TRAVEL
from lg_avc.core.avc import avc_state_space
from lg_avc.core.frequency import frequency_response, log_grid, magnitude_db, phase_deg
from lg_avc.core.parameters import AVCParameters, CASES, TABLE_4_1
from lg_avc.core.validation import FINITE, NONNEGATIVE, POSITIVE, real
from lg_avc.presentation.explorers import Choice, ExplorerSpec, Slider
from lg_avc.studies.absorber import absorber_response, adaptive_absorber_response, model_arrays, mount_alone_response, mount_frequency, static_deflection, tuned_absorber, two_mass_poles, with_mount
from lg_avc.studies.actuator import InertialActuator
from lg_avc.studies.cancellation import STRATEGY_LABELS, harmonic_response, operating_point
from lg_avc.studies.design import DesignTarget
from lg_avc.studies.impact import impact_profile
from lg_avc.studies.methodology import pra_mass
from lg_avc.studies.quarter_car import DEFAULT_H2_WEIGHTS, H2Weights, LQR_WEIGHTS, REPRESENTATIVE_ELEMENTS, SuspensionLQRWeights, TABLE_5_1, TABLE_5_2, TABLE_5_3, closed_loop_45, closed_loop_46, h2_design_46, lqr_design_45, passive_44, passive_45, passive_46, smart_44
from lg_avc.studies.road import road_frequency_response, road_step_response
from lg_avc.studies.transients import consistent_profile

__all__ = ["EXPLORERS"]

#: Slider ranges (low, high, step) and their units as the controls show them. The lower ends
#: of the mass, stiffness, cycle-time, mount-frequency and tuning ranges are zero on purpose:
#: the explorer then shows the validation message instead of a figure.
_RANGES = {
    "avc": {"M1": (0.0, 50.0, 0.1), "M2": (0.0, 100.0, 0.1), "k1": (0.0, 1000.0, 0.01),
            "k2": (0.0, 2000.0, 0.01), "k3": (0.0, 1500.0, 0.01), "c": (0.0, 50.0, 0.001),
            "F1": (0.0, 400.0, 0.5), "F2": (0.0, 400.0, 0.5)},
    "cancellation": {"cycle_time": (0.0, 0.5, 0.005), "amplitude_error": (-1.0, 1.0, 0.01),
                      "phase_error": (-180.0, 180.0, 1.0)},
     "quarter_car": {"ms": (0.0, 600.0, 1.0), "mu": (0.0, 400.0, 1.0), "v1": (0.0, 4000.0, 10.0),
                     "v2": (0.0, 32000.0, 100.0), "q1": (0.0, 10.0, 0.1), "q2": (0.0, 10.0, 0.1),
                     "q3": (0.0, 10.0, 0.1), "q4": (0.0, 10.0, 0.1), "r": (-3.0, 2.0, 0.1),
                     "rho_travel": (0.0, 8.0, 0.1), "rho_tyre": (0.0, 8.0, 0.1),
                     "ct": (0.0, 2000.0, 10.0)},
     "design": {"mount_frequency": (0.0, 10.0, 0.05), "mount_damping": (0.0, 0.3, 0.005),
                "tuning": (0.0, 1.5, 0.01), "absorber_damping": (0.0, 0.3, 0.001),
                "drift": (0.0, 0.3, 0.005)}}

_BOX = {"boxstyle": "round", "facecolor": "white", "edgecolor": "0.7"}   # readout boxes
_GREY = {"color": "0.45", "linestyle": ":"}                              # the reference curve


def _case_choice(presets) -> Choice:
    return Choice("case", "case", tuple((c, f"{c} (Table 4.1)") for c in CASES), presets)


def _pole_zero_axes(ax, xlim, ylim, title: str) -> None:
    ax.set(xlim=xlim, ylim=ylim, xlabel="Real axis (1/s)", ylabel="Imaginary axis (rad/s)",
           title=title)
    ax.axhline(0, color="0.5", linewidth=0.8)
    ax.axvline(0, color="0.5", linewidth=0.8)


# --- the AVC model -------------------------------------------------------------------------

#: Parameters the AVC explorer controls, in slider order, and their units.
_AVC_UNITS = {"M1": "kg", "M2": "kg", "k1": "N/m", "k2": "N/m", "k3": "N/m", "c": "N s/m",
              "F1": "N", "F2": "N"}

#: Fixed axis limits: 1/s, rad/s, rad/s, dB re 1 m per unit input, deg, s, m.
_AVC_AXES = {"real": (-2.0, 0.5), "imag": (-15.0, 15.0), "omega": (0.5, 50.0),
             "magnitude": (-100.0, 80.0), "phase": (-200.0, 20.0), "time": (0.0, 30.0),
             "displacement": (-0.5, 2.0)}


@dataclasses.dataclass(frozen=True)
class _AVCState:
    poles: np.ndarray           # of the AVC model, rad/s
    zeros: np.ndarray           # of z22, rad/s
    omega: np.ndarray           # Bode data of z22 (empty if F2 = 0: the response is zero)
    magnitude_db: np.ndarray
    phase_deg: np.ndarray
    t: np.ndarray               # s
    z1: np.ndarray              # under F1 and F2 switched on at t = 0, m
    z2: np.ndarray
    z2_without_f1: np.ndarray   # z2 under F2 alone, m
    notes: tuple[str, ...] = ()


def _avc_notes(p: AVCParameters) -> tuple[str, ...]:
    if p.F2 == 0 and p.F1 == 0:
        return ("F1 = F2 = 0 N: with no force on either mass every response is zero; "
                "only the poles and zeros (which do not depend on the forces) are drawn.",)
    if p.F2 == 0:
        return ("F2 = 0 N: the thesis's input scaling makes a unit input the force F2 "
                "(eq. 4.13), so z22 and the response to F2 are zero (no Bode curve); "
                "the step response is that of F1 alone.",)
    if p.F1 == 0:
        return ("F1 = 0 N: there is no counter-force, so the response with F1 is the "
                "one to F2 alone (the two step-response curves of z2 coincide).",)
    return ()


def _avc_state(values: Mapping[str, object], n_omega: int = 600, n_time: int = 1000) -> _AVCState:
    """Poles, zeros of ``z22``, its Bode data and the exact step responses."""
    p = AVCParameters(**{name: values[name] for name in _AVC_UNITS})
    ss = avc_state_space(p)
    # zeros of z22 = (M1 s^2 + c s + k1 + k2) F2 / (M2 det): roots of the LM's dynamic stiffness
    zeros = np.roots([p.M1, p.c, p.k1 + p.k2])
    # step responses from A = V diag(lam) V^-1: y(t) = C V diag((e^{lam t} - 1)/lam) V^-1 B u
    # (A is invertible for a valid parameter set), all three in one exponential and one product
    t = np.linspace(*_AVC_AXES["time"], n_time)
    lam, V = np.linalg.eig(ss.A)
    CV, WB = ss.C @ V, np.linalg.solve(V, ss.B)
    gains = np.stack([CV[0] * WB.sum(axis=1), CV[1] * WB.sum(axis=1),
                      CV[1] * WB[:, ss.input_index["F2"]]], axis=1)
    y = np.real(((np.exp(np.outer(t, lam)) - 1.0) / lam) @ gains)
    if p.F2 != 0:
        lo, hi = _AVC_AXES["omega"]
        omega = log_grid(lo, hi, points_per_decade=max(1, int(n_omega / np.log10(hi / lo))))
        H = frequency_response(ss, omega, "z2", "F2")
        mag, ph = magnitude_db(H), phase_deg(H)
    else:
        omega = mag = ph = np.empty(0)
    return _AVCState(ss.poles(), zeros, omega, mag, ph, t, y[:, 0], y[:, 1], y[:, 2],
                     _avc_notes(p))


def _avc_panels(fig) -> dict:
    grid = fig.add_gridspec(2, 2)
    pz, mag, t = (fig.add_subplot(grid[s]) for s in ((slice(None), 0), (0, 1), (1, 1)))
    L = _AVC_AXES
    _pole_zero_axes(pz, L["real"], L["imag"], "Pole-zero map")
    mag.set(xscale="log", xlim=L["omega"], ylim=L["magnitude"], xlabel="Frequency (rad/s)",
            ylabel="$|z_{22}|$ (dB re 1 m)", title="Bode plot of $z_{22}$ (LG per PRA force)")
    ph = mag.twinx()
    ph.set(ylim=L["phase"], ylabel="Phase (deg)")
    ph.grid(False)
    t.set(xlim=L["time"], ylim=L["displacement"], xlabel="Time (s)", ylabel="Displacement (m)",
          title="Forces switched on at $t = 0$")
    return {"pole_zero": pz, "bode": mag, "phase": ph, "step": t}


def _avc_draw(canvas, d: _AVCState) -> None:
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


def _table_4_1(case: str) -> dict:
    return {f: getattr(TABLE_4_1[case], f) for f in _AVC_UNITS}


_AVC_MODEL = ExplorerSpec(
    key="avc",
    title="The AVC model (Chapter IV)",
    controls=(_case_choice({c: _table_4_1(c) for c in CASES}),
              *(Slider(f, f"{f} ({unit})", *_RANGES["avc"][f])
                for f, unit in _AVC_UNITS.items())),
    defaults={"case": "3BM", **_table_4_1("3BM")},
    panels=_avc_panels, compute=_avc_state, draw=_avc_draw)


# --- the cancellation at the cycle rate ----------------------------------------------------

#: Level shown for a harmonic that is absent (even orders) or cancelled, dB.
_FLOOR_DB = -80.0


@dataclasses.dataclass(frozen=True)
class _CancellationState:
    cycles: np.ndarray              # time in cycles t/T, two cycles
    z2_open: np.ndarray             # z2 and FT without and with the counter-force, each
    z2: np.ndarray                  # divided by the peak of its uncontrolled waveform
    ft_open: np.ndarray
    ft: np.ndarray
    orders: np.ndarray              # the odd harmonic orders (the impacts have no even ones)
    z2_open_db: np.ndarray          # harmonic levels, dB re the uncontrolled fundamental
    z2_db: np.ndarray
    ft_open_db: np.ndarray
    ft_db: np.ndarray
    z2_peak_open: float             # m
    ft_peak_open: float             # N
    z2_change_db: float             # RMS with counter-force over RMS without, dB
    ft_change_db: float
    counter_force_peak: float       # N
    lm_stroke_peak: float           # peak z1, m
    omega: float                    # cycle rate, rad/s
    notes: tuple[str, ...] = ()


@functools.lru_cache(maxsize=16)
def _operating_point(p: AVCParameters):
    profile = impact_profile(p)
    return profile, operating_point(p, profile)


@functools.lru_cache(maxsize=4)
def _basis(max_order: int, points_per_cycle: int) -> tuple[np.ndarray, np.ndarray]:
    """Two cycles in ``t/T`` and ``exp(j h 2 pi t/T)`` for orders ``1..max_order``: a
    harmonic sum is then ``Re(X basis)``, the same for every cycle time."""
    cycles = np.linspace(0.0, 2.0, 2 * points_per_cycle + 1)
    basis = np.exp(2j * np.pi * np.outer(np.arange(1, max_order + 1), cycles))
    basis.setflags(write=False)
    return cycles, basis


def _sum(phasors: np.ndarray, basis: np.ndarray) -> np.ndarray:
    """``Re(sum_h X_h basis_h)`` (einsum: a product this small runs faster without BLAS)."""
    return np.real(np.einsum("h,hk->k", phasors, basis))


def _levels(response, base, name: str, orders: np.ndarray) -> np.ndarray:
    """Levels of ``name`` at ``orders``, dB re its uncontrolled fundamental (floored)."""
    signal, reference = response.signals[name][orders - 1], base.signals[name][0]
    with np.errstate(divide="ignore"):
        db = 20.0 * np.log10(np.abs(signal) / abs(reference))
    return np.maximum(db, _FLOOR_DB)


def _cancellation_state(v: Mapping[str, object], points_per_cycle: int = 256) -> _CancellationState:
    """The steady state at the cycle rate of one strategy delivered with errors."""
    p = TABLE_4_1[v["case"]].replace(cycle_time=v["cycle_time"])
    profile, op = _operating_point(p)
    base, chosen = op["none"], op[v["strategy"]]
    error = (1.0 + v["amplitude_error"]) * np.exp(1j * math.radians(v["phase_error"]))
    r = harmonic_response(p, profile, F1=chosen.signals["F1"] * error,
                          Fc=chosen.signals["Fc"] * error)
    cycles, basis = _basis(profile.max_order, points_per_cycle)
    waves = {name: (_sum(base.signals[name], basis), _sum(r.signals[name], basis))
             for name in ("z2", "FT")}
    peaks = {name: float(np.max(np.abs(w[0]))) for name, w in waves.items()}
    odd = profile.orders[profile.orders % 2 == 1]
    path = "Fc" if np.any(chosen.signals["Fc"] != 0) else "F1"
    notes = ()
    if v["strategy"] != "none" and v["amplitude_error"] == -1.0:
        notes = ("The counter-force is zero (amplitude error -100 %), so the response is the "
                 "one without counter-force.",)
    return _CancellationState(
        cycles, waves["z2"][0] / peaks["z2"], waves["z2"][1] / peaks["z2"],
        waves["FT"][0] / peaks["FT"], waves["FT"][1] / peaks["FT"], odd,
        _levels(base, base, "z2", odd), _levels(r, base, "z2", odd),
        _levels(base, base, "FT", odd), _levels(r, base, "FT", odd),
        peaks["z2"], peaks["FT"],
        20.0 * math.log10(max(r.rms("z2"), 1e-300) / base.rms("z2")),
        20.0 * math.log10(max(r.rms("FT"), 1e-300) / base.rms("FT")),
        float(np.max(np.abs(_sum(r.signals[path], basis)))),
        float(np.max(np.abs(_sum(r.signals["z1"], basis)))), profile.omega, notes)


def _cancellation_panels(fig) -> dict:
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


def _cancellation_draw(canvas, d: _CancellationState) -> None:
    canvas.line("z2_open", "z2", d.cycles, d.z2_open, label="no counter-force", **_GREY)
    canvas.line("z2", "z2", d.cycles, d.z2, color="#d62728", label="with counter-force")
    canvas.legend("z2", ["z2_open", "z2"], loc="upper right")
    canvas.line("ft_open", "ft", d.cycles, d.ft_open, label="no counter-force", **_GREY)
    canvas.line("ft", "ft", d.cycles, d.ft, color="#1f77b4", label="with counter-force")
    canvas.legend("ft", ["ft_open", "ft"], loc="upper right")
    for key, x, y, marker, color, label in (
            ("z2_open_db", d.orders - 0.18, d.z2_open_db, "o", "#d62728", "$z_2$ without"),
            ("z2_db", d.orders - 0.18, d.z2_db, "o", "#d62728", "$z_2$ with"),
            ("ft_open_db", d.orders + 0.18, d.ft_open_db, "s", "#1f77b4", "$F_T$ without"),
            ("ft_db", d.orders + 0.18, d.ft_db, "s", "#1f77b4", "$F_T$ with")):
        open_marker = {"markerfacecolor": "none"} if "open" in key else {}
        canvas.line(key, "levels", x, y, linestyle="none", marker=marker, color=color,
                    label=label, **open_marker)
    canvas.legend("levels", ["z2_open_db", "z2_db", "ft_open_db", "ft_db"], loc="lower left",
                  ncols=2)
    canvas.text("readout", "levels", 0.97, 0.97,          # plain text: no mathtext per update
                f"\u03c9\u2080 = 2\u03c0/T = {d.omega:.1f} rad/s\n"
                f"peak z2 without: {1e3 * d.z2_peak_open:.3g} mm\n"
                f"peak FT without: {d.ft_peak_open:.3g} N\n"
                f"RMS change: z2 {d.z2_change_db:+.1f} dB, FT {d.ft_change_db:+.1f} dB\n"
                f"peak counter-force: {d.counter_force_peak:.3g} N\n"
                f"peak LM stroke z1: {1e3 * d.lm_stroke_peak:.3g} mm",
                ha="right", va="top", fontsize=8.5, bbox=_BOX)


_R = _RANGES["cancellation"]
_ERRORS = ("strategy", tuple(k for k in STRATEGY_LABELS if k != "none"))

_CANCELLATION = ExplorerSpec(
    key="cancellation",
    title="Cancellation at the cycle rate (Chapter VII)",
    controls=(
        _case_choice({c: {"cycle_time": TABLE_4_1[c].cycle_time} for c in CASES}),
        Slider("cycle_time", "T (s)", *_R["cycle_time"], fmt=".3f"),
        Choice("strategy", "strategy", tuple(STRATEGY_LABELS.items())),
        Slider("amplitude_error", "ampl. error", *_R["amplitude_error"], fmt="+.0%",
               when=_ERRORS, rule=real(ge=-1)),
        Slider("phase_error", "phase (deg)", *_R["phase_error"], fmt="+.0f", when=_ERRORS,
               rule=FINITE),
    ),
    defaults={"case": "3BM", "cycle_time": TABLE_4_1["3BM"].cycle_time, "strategy": "cancel_z2",
              "amplitude_error": 0.1, "phase_error": 10.0},
    panels=_cancellation_panels, compute=_cancellation_state, draw=_cancellation_draw)


# --- the quarter cars of Chapter V ---------------------------------------------------------

_MODELS = {"44": "[44] smart suspension", "45": "[45] LQR active suspension",
           "46": "[46] active suspension (H2)"}
_TABLES = {"44": TABLE_5_1, "45": TABLE_5_2, "46": TABLE_5_3}
_HZ = (0.1, 100.0)
_TIME = (0.0, 3.0)


@dataclasses.dataclass(frozen=True)
class _QuarterCarState:
    hz: np.ndarray                  # frequency, Hz
    passive_db: np.ndarray          # |travel / road displacement|, dB re 1 m/m
    active_db: np.ndarray
    t: np.ndarray                   # travel after a unit road-displacement step, m per m
    passive_step: np.ndarray
    active_step: np.ndarray
    passive_poles: np.ndarray       # rad/s
    active_poles: np.ndarray
    peak_hz: float                  # the highest peak of the controlled travel response
    peak_db: float
    notes: tuple[str, ...] = ()


def _cars(v: Mapping[str, object]):
    """The passive and the controlled car of the selected model (the tables check ``v``)."""
    model = v["model"]
    p = _TABLES[model].replace(ms=v["ms"], mu=v["mu"], **({"ct": v["ct"]} if model == "46" else {}))
    if model == "44":
        return passive_44(p), smart_44(p, v["v1"], v["v2"])
    if model == "45":
        weights = SuspensionLQRWeights(v["q1"], v["q2"], v["q3"], v["q4"], v["r"])
        return passive_45(p), closed_loop_45(lqr_design_45(weights, p), p)
    weights = H2Weights(v["rho_travel"], v["rho_tyre"])
    return passive_46(p), closed_loop_46(h2_design_46(weights, p), p)


def _quarter_car_state(v: Mapping[str, object], points: int = 400) -> _QuarterCarState:
    """Travel responses and poles of the selected model and its passive car."""
    passive, active = _cars(v)
    hz = log_grid(*_HZ, points_per_decade=points // 3)
    omega = 2.0 * math.pi * hz
    t = np.linspace(*_TIME, 600)
    db = {name: magnitude_db(road_frequency_response(sys, omega, "travel", "displacement"))
          for name, sys in (("passive", passive), ("active", active))}
    steps = {name: road_step_response(sys, t, "travel", "displacement").y
             for name, sys in (("passive", passive), ("active", active))}
    k = int(np.argmax(db["active"]))
    notes = ()
    if v["model"] == "44" and v["v1"] == 0 and v["v2"] == 0:
        notes = ("v1 = v2 = 0: the smart suspension adds no damping and no stiffness, so it "
                 "is the passive car (the two curves coincide).",)
    return _QuarterCarState(hz, db["passive"], db["active"], t, steps["passive"], steps["active"],
                            passive.poles(), active.poles(), float(hz[k]), float(db["active"][k]),
                            notes)


def _quarter_car_panels(fig) -> dict:
    grid = fig.add_gridspec(2, 2)
    fr, step, pz = (fig.add_subplot(grid[s]) for s in ((0, 0), (1, 0), (slice(None), 1)))
    fr.set(xscale="log", xlim=_HZ, ylim=(-70.0, 30.0), xlabel="Frequency (Hz)",
           ylabel="|travel / road| (dB re 1 m/m)", title="Suspension travel per road displacement")
    step.set(xlim=_TIME, ylim=(-2.0, 2.5), xlabel="Time (s)", ylabel="Travel (m per m of step)",
             title="Travel after a unit road-displacement step")
    _pole_zero_axes(pz, (-160.0, 5.0), (-90.0, 90.0), "Poles")
    return {"frequency": fr, "step": step, "poles": pz}


def _quarter_car_draw(canvas, d: _QuarterCarState) -> None:
    canvas.line("fr_passive", "frequency", d.hz, d.passive_db, label="passive", **_GREY)
    canvas.line("fr_active", "frequency", d.hz, d.active_db, color="#d62728", label="controlled")
    canvas.line("fr_peak", "frequency", [d.peak_hz], [d.peak_db], linestyle="none", marker="v",
                color="#d62728", label="highest peak")
    canvas.legend("frequency", ["fr_passive", "fr_active", "fr_peak"], loc="lower left")
    canvas.line("step_passive", "step", d.t, d.passive_step, label="passive", **_GREY)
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
                ha="right", va="bottom", fontsize=8.5, bbox=_BOX)


_Q = _RANGES["quarter_car"]
_LQR = {k: {q: getattr(w, q) for q in ("q1", "q2", "q3", "q4", "r")} for k, w in LQR_WEIGHTS.items()}


def _when(model: str, name: str, label: str, **kwargs) -> Slider:
    return Slider(name, label, *_Q[name], when=("model", (model,)), **kwargs)


_QUARTER_CAR = ExplorerSpec(
    key="quarter_car",
    title="The quarter cars of Chapter V",
    controls=(
        Choice("model", "model", tuple(_MODELS.items()),
               {m: {"ms": t.ms, "mu": t.mu} for m, t in _TABLES.items()}),
        Slider("ms", "ms (kg)", *_Q["ms"]),
        Slider("mu", "mu (kg)", *_Q["mu"]),
        _when("44", "v1", "v1 (N s/m)"), _when("44", "v2", "v2 (N/m)"),
        Choice("lqr", "preset", tuple((k, f"LQR {k} (section 5.2.2)") for k in LQR_WEIGHTS),
               _LQR, when=("model", ("45",))),
        *(_when("45", q, q, log=True, fmt=".3g") for q in ("q1", "q2", "q3", "q4", "r")),
        _when("46", "rho_travel", "rho travel", log=True, fmt=".3g"),
        _when("46", "rho_tyre", "rho tyre", log=True, fmt=".3g"),
        _when("46", "ct", "ct (N s/m)"),
    ),
    defaults={"model": "45", "ms": TABLE_5_2.ms, "mu": TABLE_5_2.mu,
              "v1": REPRESENTATIVE_ELEMENTS.v1, "v2": REPRESENTATIVE_ELEMENTS.v2,
              "lqr": "C", **_LQR["C"], "rho_travel": DEFAULT_H2_WEIGHTS.rho_travel,
              "rho_tyre": DEFAULT_H2_WEIGHTS.rho_tyre, "ct": TABLE_5_3.ct},
    panels=_quarter_car_panels, compute=_quarter_car_state, draw=_quarter_car_draw)


# --- the absorber and the mount ------------------------------------------------------------

_F_AXIS = (2.0, 10.0)       # Hz: both cycle rates of Table 4.1 inside
_DB_AXIS = (-80.0, 20.0)
_STROKE_AXIS = (0.1, 1000.0)
_CURVES = ("mount", "passive", "adaptive")
_COLORS = {"mount": "0.35", "passive": "#1f77b4", "adaptive": "#2ca02c"}
_LABELS = {"mount": "mount alone", "passive": "absorber, fixed tuning",
           "adaptive": "absorber retuned to each rate"}
_SHORT = {"mount": "mount", "passive": "fixed", "adaptive": "retuned"}


@dataclasses.dataclass(frozen=True)
class _DesignState:
    frequency: np.ndarray                   # Hz
    ft_db: Mapping[str, np.ndarray]         # |FT/F2| per curve, dB, clipped to the panel
    stroke_mm: Mapping[str, np.ndarray]     # |z1 - z2| at the fixed-travel force, mm
    cycle_rate: float                       # 1/T, Hz
    band: tuple[float, float]               # the drift band, Hz
    worst_db: Mapping[str, float]           # largest |FT/F2| over the band (inf: unbounded)
    worst_stroke_mm: Mapping[str, float]
    static_sag: float                       # of the LG on its mount under gravity, m
    target_db: float                        # -DesignTarget.reduction_db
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


def _design_state(v: Mapping[str, object], points: int = 801) -> _DesignState:
    """The absorber and mount of one design over the frequency axis and the drift band."""
    case, drift, zm, za = v["case"], v["drift"], v["mount_damping"], v["absorber_damping"]
    p = with_mount(TABLE_4_1[case], 2.0 * np.pi * v["mount_frequency"], zm)
    w0 = p.operating_frequency
    absorber = tuned_absorber(p, tuning=v["tuning"], damping_ratio=za)
    a1 = _force_per_omega2(case)
    model = dict(model_arrays(p), M1=absorber.mass, k1=0.0, k2=absorber.stiffness,
                 c=absorber.damping)
    lo, hi = (1.0 - drift) * w0, (1.0 + drift) * w0
    # the band grid passes through every resonance inside it: the coupled system's natural
    # frequencies (passive absorber) and the mount's own (the mount alone)
    natural = np.concatenate([np.abs(two_mass_poles(**model)), [math.sqrt(p.k3 / p.M2)]])
    band = np.unique(np.concatenate([np.linspace(lo, hi, 201),
                                     natural[(natural >= lo) & (natural <= hi)]]))
    out = []
    for grid in (_axis(points), band):
        F = a1 * grid ** 2
        with np.errstate(divide="ignore", invalid="ignore"):
            _, ft_alone = mount_alone_response(p, grid, F)
            passive = absorber_response(p, absorber, grid, F)
            adaptive = adaptive_absorber_response(p, absorber, grid, F).response
            ft = {"mount": ft_alone / F, "passive": passive.FT / F, "adaptive": adaptive.FT / F}
            ft = {k: 20.0 * np.log10(np.abs(x)) for k, x in ft.items()}
            stroke = {k: 1e3 * np.abs(r.stroke) for k, r in (("passive", passive),
                                                             ("adaptive", adaptive))}
        # nan: 0/0 at a resonance
        out.append(({k: np.where(np.isnan(x), np.inf, x) for k, x in ft.items()},
                    {k: np.where(np.isnan(x), np.inf, x) for k, x in stroke.items()}))
    (curves, strokes), (worst, worst_stroke) = out
    notes = []
    if drift == 0.0:
        notes.append("The drift is zero: the band is the cycle rate alone.")
    if za == 0.0 and zm == 0.0:
        notes.append("Absorber and mount are undamped: their resonances are unbounded (drawn "
                     "clipped).")
    return _DesignState(
        _axis(points) / (2.0 * np.pi),
        {k: np.clip(x, _DB_AXIS[0] - 10.0, _DB_AXIS[1] + 10.0) for k, x in curves.items()},
        {k: np.clip(x, _STROKE_AXIS[0] / 2, _STROKE_AXIS[1] * 2) for k, x in strokes.items()},
        w0 / (2.0 * np.pi), (lo / (2.0 * np.pi), hi / (2.0 * np.pi)),
        {k: float(np.max(x)) for k, x in worst.items()},
        {k: float(np.max(x)) for k, x in worst_stroke.items()},
        static_deflection(p)[0], -DesignTarget().reduction_db,
        1e3 * InertialActuator().stroke_limit, tuple(notes))


def _design_panels(fig) -> dict:
    ft, stroke = fig.subplots(1, 2, gridspec_kw={"width_ratios": (1.35, 1.0)})
    ft.set(xlim=_F_AXIS, ylim=_DB_AXIS, xlabel="Frequency (Hz)",
           ylabel="$|F_T/F_2|$ (dB)", title="Force on the base per impact force")
    stroke.set(xlim=_F_AXIS, ylim=_STROKE_AXIS, yscale="log", xlabel="Frequency (Hz)",
               ylabel="Absorber stroke $|z_1 - z_2|$ (mm)",
               title="Stroke at the force of the fixed PRA travel")
    return {"ft": ft, "stroke": stroke}


def _db_text(db: float) -> str:
    return "unbounded" if math.isinf(db) else f"{db:+.1f}"


def _design_draw(canvas, d: _DesignState) -> None:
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
    worst = ", ".join(f"{_SHORT[k]} {_db_text(d.worst_db[k])}" for k in _CURVES)
    stroke = ", ".join(f"{_SHORT[k]} {d.worst_stroke_mm[k]:.3g}" for k in ("passive", "adaptive"))
    canvas.text("readout", "ft", 0.98, 0.98,          # plain text, short: glyphs cost per update
                f"band {lo:.2f}-{hi:.2f} Hz, sag {1e3 * d.static_sag:.3g} mm\n"
                f"worst |FT/F2| (dB): {worst}\nworst stroke (mm): {stroke}",
                ha="right", va="top", fontsize=7.5, bbox=_BOX)


_D = _RANGES["design"]

_DESIGN = ExplorerSpec(
    key="design",
    title="Absorber and mount (design study)",
    controls=(
        _case_choice({c: {"mount_frequency": mount_frequency(TABLE_4_1[c]) / (2.0 * np.pi)}
                      for c in CASES}),
        Slider("mount_frequency", "mount (Hz)", *_D["mount_frequency"], fmt=".2f", rule=POSITIVE),
        Slider("mount_damping", "mount ζ3", *_D["mount_damping"], fmt=".3f", rule=NONNEGATIVE),
        Slider("tuning", "tuning ν", *_D["tuning"], fmt=".2f", rule=POSITIVE),
        Slider("absorber_damping", "absorber ζ", *_D["absorber_damping"], fmt=".3f",
               rule=NONNEGATIVE),
        Slider("drift", "drift ±", *_D["drift"], fmt=".0%", rule=real(ge=0, lt=1)),
    ),
    # notebook 10's summary design: its damped mount, the LM retuned with Table 4.1's damper
    defaults={"case": "3BM", "mount_frequency": MOUNT_SWEEP["summary_frequency"],
              "mount_damping": MOUNT_DAMPING["design"], "tuning": 1.0,
              "absorber_damping": round(tuned_absorber(TABLE_4_1["3BM"]).damping_ratio, 3),
              "drift": DesignTarget().drift},
    panels=_design_panels, compute=_design_state, draw=_design_draw, figsize=(9.0, 4.6))


#: Every explorer by key, in the order the explorer notebook shows them.
EXPLORERS = {spec.key: spec for spec in (_AVC_MODEL, _CANCELLATION, _QUARTER_CAR, _DESIGN)}
