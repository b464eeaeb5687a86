"""Explorer of the cancellation at the engine's cycle rate (Chapter VII and beyond).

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
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping

import numpy as np

from lg_avc.assumptions import EXPLORER_RANGES
from lg_avc.core.parameters import CASES, TABLE_4_1, AVCParameters
from lg_avc.core.validation import FINITE, POSITIVE, ParameterError, checked, choice, integer, real
from lg_avc.presentation.explorers.mechanism import Choice, ExplorerSpec, Invalid, Slider
from lg_avc.studies.cancellation.feedforward import STRATEGY_LABELS, operating_point
from lg_avc.studies.cancellation.harmonic import HarmonicResponse, harmonic_response
from lg_avc.studies.cancellation.impact import impact_profile

__all__ = ["CancellationState", "cancellation_state", "CANCELLATION"]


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


def _compute(values: Mapping[str, object]):
    try:
        return cancellation_state(values["case"], values["cycle_time"], values["strategy"],
                                  values["amplitude_error"], values["phase_error"])
    except ParameterError as exc:
        return Invalid(f"Invalid parameters: {exc}")


def _panels(fig) -> dict:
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


def _draw(canvas, d: CancellationState) -> None:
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
    panels=_panels, compute=_compute, draw=_draw)
