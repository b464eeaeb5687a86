"""Ledger reproducers of what sections 4.2.5, 4.3.5, 6.1 and 6.2 say about the
Bode plots: the phase levels, the number of peaks and the signs of the peaks.

Each statement covers the three driven forces; the model values of all three
must fall in the interval the words admit. The systems are the thesis's:
the transfer-function approach per newton (Figures 4.6-4.8), the state-space
approach per unit input (Figures 4.11, 4.12, 6.1, 6.2).

*Phase.* The phase is followed continuously from the low-frequency end of the
plot as the sum of the angles of ``j omega - zero`` less those of
``j omega - pole`` (an undamped pole is passed as a lag), so a lightly damped
resonance cannot flip its sign by sampling. A level read off a plot is
accepted within half of MATLAB's 45-degree phase tick, and 180 and -180
degrees are the same angle: the value is shown on the printed branch.

*Peaks.* Counted as the local maxima of ``|z22|`` on the Chapter IV axis
merged with the damped frequency of every pole, so that no resonance is
missed; the sign of a peak is that of its true extremum (refined), and, as
the plot on MATLAB's grid shows it, under ``matlab_grid``.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import control as ct
import numpy as np

from lg_avc.assumptions import CHAPTER_4_AXIS, SS_INPUT_SCALING, TF_INPUT_SCALING
from lg_avc.audit.case_study.grid import matlab_grid
from lg_avc.audit.reproduction import Explanation, Reproduction
from lg_avc.core.arguments import FREQUENCIES_RULE, SYSTEM_RULE
from lg_avc.core.avc import (
    avc_state_space,
    avc_transfer_matrix,
    before_avc_state_space,
    before_avc_transfer_function,
)
from lg_avc.core.frequency import frequency_response, log_grid
from lg_avc.core.parameters import CASES
from lg_avc.core.resonance import antiresonance_frequencies, resonance_frequencies
from lg_avc.core.validation import POSITIVE, checked
from lg_avc.studies.case_study.features import exact_feature, sampled_feature

__all__ = ["REPRODUCERS", "LEVEL_READING", "continuous_phase_deg", "peak_count"]


#: Half of MATLAB's 45-degree phase tick: how closely a level is read off a plot, deg.
LEVEL_READING = 22.5

_W0 = CHAPTER_4_AXIS["w_min"]


def _angles(s: np.ndarray, roots: np.ndarray) -> np.ndarray:
    """Sum over ``roots`` of ``angle(s - root)``, deg, for each ``s`` (a column)."""
    if roots.size == 0:
        return np.zeros(s.shape[0])
    d = s - roots.reshape(1, -1)
    return np.degrees(np.arctan2(d.imag, d.real + 0.0)).sum(axis=1)   # -0.0 -> +0.0


@checked(sys=SYSTEM_RULE, omega=FREQUENCIES_RULE, w0=POSITIVE)
def continuous_phase_deg(sys: ct.LTI, omega, w0: float = _W0) -> np.ndarray:
    """Phase of a SISO ``sys`` (deg), followed continuously from ``w0`` (rad/s).

    ``angle H(j w0)`` plus the change of ``sum angle(j w - z) - sum angle(j w - p)``
    from ``w0`` to each ``omega``; each factor's angle is continuous for a
    left-half-plane root, and a pole on the imaginary axis is passed as a lag
    of 180 degrees (the limit of vanishing damping).
    """
    z, p = np.asarray(sys.zeros(), complex), np.asarray(sys.poles(), complex)
    s = 1j * omega.reshape(-1, 1)
    s0 = np.array([[1j * w0]])
    H0 = frequency_response(sys, [w0], 0, 0)[0]
    return (math.degrees(np.angle(H0)) + (_angles(s, z) - _angles(s0, z))
            - (_angles(s, p) - _angles(s0, p)))


def _resolving_grid(sys: ct.LTI) -> np.ndarray:
    p = np.asarray(sys.poles(), complex)
    extra = np.concatenate([np.abs(p.imag), np.abs(p)])
    w = np.concatenate([log_grid(**CHAPTER_4_AXIS.value), extra[extra > 0]])
    lo, hi = CHAPTER_4_AXIS["w_min"], CHAPTER_4_AXIS["w_max"]
    return np.unique(w[(w >= lo) & (w <= hi)])


@checked(sys=SYSTEM_RULE)
def peak_count(sys: ct.LTI) -> int:
    """Number of local maxima of ``|H|`` on the Chapter IV axis (pole frequencies included)."""
    w = _resolving_grid(sys)
    mag = np.abs(frequency_response(sys, w, 0, 0))
    return int(np.count_nonzero((mag[1:-1] > mag[:-2]) & (mag[1:-1] > mag[2:])))


def _z22(approach: str, case: str):
    if approach == "before":
        return before_avc_transfer_function(case, TF_INPUT_SCALING.value)
    if approach == "before_ss":
        return before_avc_state_space(case, SS_INPUT_SCALING.value)
    if approach == "tf":
        return avc_transfer_matrix(case, TF_INPUT_SCALING.value)[1, 1]
    return avc_state_space(case, SS_INPUT_SCALING.value)[1, 1]


def _on_branch(printed: float, value: float) -> float:
    return printed + ((value - printed + 180.0) % 360.0 - 180.0)


def _phase(approach: str, where: str) -> Callable:
    def level(sys) -> float:
        if where == "end":
            return float(continuous_phase_deg(sys, [CHAPTER_4_AXIS["w_max"]])[0])
        w1, w2 = resonance_frequencies(sys)
        (wz,) = antiresonance_frequencies(sys)
        if where == "plateau":
            return float(continuous_phase_deg(sys, [math.sqrt(w1 * wz)])[0])
        return float(np.max(continuous_phase_deg(sys, np.geomspace(wz, w2, 2001))))

    def reproduce(pv) -> Reproduction:
        raw = {case: level(_z22(approach, case)) for case in CASES}
        values = tuple(_on_branch(pv.value, v) for v in raw.values())
        worst = max(values, key=lambda v: abs(v - pv.value))
        words = ", ".join(f"{c} {v:.1f}" for c, v in raw.items())
        return Reproduction(
            worst, math.nan,
            note=(f"continuous phase change from {_W0:g} rad/s: {words} deg; shown on the "
                  f"printed branch (±180 deg are the same angle); a level read off a plot, "
                  f"within {LEVEL_READING:g} deg"),
            admits=(pv.value - LEVEL_READING, pv.value + LEVEL_READING), values=values)
    return reproduce


def _count(approach: str) -> Callable:
    def reproduce(pv) -> Reproduction:
        counts = {case: peak_count(_z22(approach, case)) for case in CASES}
        worst = max(counts.values(), key=lambda n: abs(n - pv.value))
        return Reproduction(float(worst), 0.0, note="local maxima of |z22|: " + ", ".join(
            f"{c} {n}" for c, n in counts.items()))
    return reproduce


_FEATURES = {"lm": ("6.2", "lm_pole"), "lg": ("6.2", "lg_pole"), "before": ("6.1", "pole")}


def _sign(approach: str, peaks: tuple[str, ...], positive: bool) -> Callable:
    admits = (0.0, math.inf) if positive else (-math.inf, 0.0)

    def reproduce(pv) -> Reproduction:
        omega = matlab_grid().omega
        true, plotted = [], []
        for case in CASES:
            sys = _z22(approach, case)
            for name in peaks:
                table, feature = _FEATURES[name]
                true.append(exact_feature(sys, table, feature).peak.magnitude_db)
                plotted.append(sampled_feature(sys, table, feature, omega).magnitude_db)
        side = min if positive else max
        unit = "dB re 1 m/N" if approach in ("tf", "before") else "dB re 1 m per unit input"
        shown = ", ".join("unbounded" if math.isinf(v) else f"{v:.2f}" for v in true)
        return Reproduction(
            side(true), math.nan,
            (Explanation(f"peaks as plotted on {matlab_grid()}: "
                         + ", ".join(f"{v:.2f}" for v in plotted), side(plotted), "matlab_grid",
                         values=tuple(plotted)),),
            note=f"true peaks ({', '.join(peaks)}; {', '.join(CASES)}): {shown} {unit}",
            admits=admits, values=tuple(true))
    return reproduce


REPRODUCERS: dict[str, Callable] = {
    "section_4_2_5_1.all.lg_phase_shift": _phase("before", "end"),
    "section_4_2_5_2.all.z22_peak_count": _count("tf"),
    "section_4_2_5_2.all.z22_peak_magnitude": _sign("tf", ("lm", "lg"), positive=False),
    "section_4_2_5_2.all.z22_phase_shift": _phase("tf", "plateau"),
    "section_4_3_5.all.z22_peak_count": _count("ss"),
    "section_4_3_5.all.lg_peak_magnitude": _sign("ss", ("lg",), positive=False),
    "section_4_3_5.all.lm_peak_magnitude": _sign("ss", ("lm",), positive=True),
    "section_4_3_5.all.z22_phase_shift": _phase("ss", "plateau"),
    "section_4_3_5.all.z22_phase_shift_back": _phase("ss", "between"),
    "section_6_1.all.lg_peak_magnitude": _sign("before_ss", ("before",), positive=True),
    "section_6_2.all.z22_peak_count": _count("ss"),
    "section_6_2.all.lm_peak_magnitude": _sign("ss", ("lm",), positive=True),
    "section_6_2.all.lg_peak_magnitude": _sign("ss", ("lg",), positive=False),
    "section_6_2.all.z22_phase_shift": _phase("ss", "plateau"),
    "section_6_2.all.z22_phase_shift_back": _phase("ss", "between"),
}
