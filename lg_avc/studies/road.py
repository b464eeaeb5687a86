"""Responses of the quarter cars to the road, and the quantities Chapter V's claims
read off them (settling times, resonance peaks, the [45] step range and resonance).

[44] and [46] take the road velocity, [45] the road displacement:
``H_displacement(jw) = jw H_velocity(jw)``, and a road-displacement step of
height ``h`` is, for a velocity-driven model, the impulse ``h delta(t)``.
"""

from __future__ import annotations

import control as ct
import dataclasses
import math
import numpy as np

from lg_avc.assumptions import SETTLING_BAND
from lg_avc.core.frequency import frequency_response, log_grid, magnitude_db
from lg_avc.core.resolved import resolved_response
from lg_avc.core.validation import FINITE, POSITIVE, STATE_SPACE_RULE, ParameterError, Rule, UnknownNameError, array, checked, choice, reject, text
from lg_avc.studies.quarter_car import closed_loop_45, passive_45

__all__ = ["ROADS", "CLAIM_GRID", "CLAIM_T", "road_frequency_response",
           "resolved_road_response", "road_step_response", "settling_time", "resonance_peaks",
           "steady_state", "highest_peak", "step_range_45", "resonance_45"]


#: What a unit road input is: 1 m/s of road velocity or 1 m of road displacement.
ROADS = ("velocity", "displacement")
#: Sample times: 1-D, strictly increasing, from t >= 0 (s).
_TIMES_RULE = array(ndim=1, ge=0, increasing=True)

#: Frequency grid of the claim computations, rad/s (0.01-10^4 rad/s, 2000 per decade).
CLAIM_GRID = log_grid(1e-2, 1e4, 2000)

#: Time grid of the settling and range computations, s.
CLAIM_T = np.linspace(0.0, 20.0, 10001)

#: The road input of each model and what it is.
_ROAD_INPUTS = {"zr_dot": "velocity", "w_dot": "velocity", "zt_dot": "velocity",
                "zt": "displacement"}


def _road_input(sys: ct.StateSpace, owner: str) -> tuple[str, str]:
    for name in sys.input_labels:
        if name in _ROAD_INPUTS:
            return name, _ROAD_INPUTS[name]
    reject(owner, "sys", f"a quarter-car model with a road input ({', '.join(_ROAD_INPUTS)})",
           sys.name)


def _channel(sys: ct.StateSpace, output: str, input_: str, owner: str):
    """``(A, b, c, d)`` of one channel by signal name."""
    if output not in sys.output_index:
        reject(owner, "output", f"one of the outputs of {sys.name!r}: {tuple(sys.output_labels)}",
               output, UnknownNameError)
    i, j = sys.output_index[output], sys.input_index[input_]
    return sys.A, sys.B[:, j], sys.C[i], float(sys.D[i, j])


def _frequencies(value) -> np.ndarray:
    a = array(gt=0).test(value)
    if a.ndim > 1:
        raise ValueError
    return np.atleast_1d(a)


_ROAD_FREQUENCIES = Rule("a frequency or a 1-D array of finite frequencies > 0 (rad/s; "
                         "the road conversions divide by j omega)", _frequencies)


@checked(sys=STATE_SPACE_RULE, omega=_ROAD_FREQUENCIES, output=text(), road=choice(ROADS))
def road_frequency_response(sys: ct.StateSpace, omega, output: str,
                            road: str = "velocity") -> np.ndarray:
    """Complex response of ``output`` per unit road velocity or displacement at ``omega`` (rad/s).

    ``sys`` is a quarter-car model (it has a road input); ``road`` says what the
    unit input is.
    """
    name, native = _road_input(sys, "road_frequency_response")
    _channel(sys, output, name, "road_frequency_response")
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    H = frequency_response(sys, omega, output, name)
    if native == road:
        return H
    return H * (1j * omega) if native == "velocity" else H / (1j * omega)


def _road_channel(sys: ct.StateSpace, output: str, road: str, owner: str) -> ct.StateSpace:
    """The SISO system ``output`` per unit road input; per road displacement on a
    velocity-driven model it is ``s c (sI - A)^-1 b = c A (sI - A)^-1 b + c b`` (``d = 0``)."""
    name, native = _road_input(sys, owner)
    A, b, c, d = _channel(sys, output, name, owner)
    if native == road:
        return ct.ss(A, b[:, None], c[None, :], [[d]], inputs=[name], outputs=[output])
    if native == "displacement":
        reject(owner, "road", "'displacement' for a model driven by the road displacement (a "
               "road velocity would integrate the input)", road)
    if d != 0.0:
        raise ParameterError(f"{output!r} per road velocity has a direct term; its response "
                             "per road displacement is improper")
    return ct.ss(A, b[:, None], (c @ A)[None, :], [[c @ b]], inputs=["zr"], outputs=[output])


@checked(sys=STATE_SPACE_RULE, w_min=POSITIVE, w_max=POSITIVE, output=text(), road=choice(ROADS))
def resolved_road_response(sys: ct.StateSpace, w_min: float, w_max: float, output: str,
                           road: str = "velocity"):
    """``output`` per unit road input on a resolving grid from ``w_min`` to ``w_max`` (rad/s),
    with its exact peaks and dips (:func:`lg_avc.core.resolved.resolved_response`)."""
    if not w_max > w_min:
        reject("resolved_road_response", "w_max", f"a finite real number > w_min = {w_min:g} "
               "(rad/s)", w_max)
    return resolved_response(_road_channel(sys, output, road, "resolved_road_response"),
                             w_min, w_max)


@dataclasses.dataclass(frozen=True)
class _RoadResponse:
    """A response to a road step: time ``t`` (s), output ``y`` and its exact final value."""

    t: np.ndarray
    y: np.ndarray
    final: float


def _step_or_impulse(A, b, c, d, t, kind: str) -> np.ndarray:
    """Exact step or impulse response from the eigen-decomposition, vectorised over ``t``.

    Step ``sum_k r_k (e^{lam_k t} - 1) / lam_k + d``, impulse ``sum_k r_k e^{lam_k t}``
    (without ``d delta``), ``r_k = (c v_k)(w_k b)``; needs a diagonalisable, invertible ``A``.
    """
    lam, V = np.linalg.eig(A)
    if np.linalg.cond(V) > 1e8 or np.min(np.abs(lam)) < 1e-9 * np.max(np.abs(lam)):
        raise ParameterError("the state matrix must be diagonalisable and invertible "
                             "(use control.step_response)")
    gains = (c @ V) * np.linalg.solve(V, b.astype(complex))
    E = np.exp(np.outer(t, lam))
    if kind == "step":
        return np.real(((E - 1.0) / lam) @ gains) + d
    # exp(A 0) = I: at t = 0 the impulse response is c b exactly, not the modal sum's rounding.
    return np.where(t == 0.0, float(c @ b), np.real(E @ gains))


@checked(sys=STATE_SPACE_RULE, t=_TIMES_RULE, output=text(), road=choice(ROADS), amplitude=FINITE)
def road_step_response(sys: ct.StateSpace, t, output: str, road: str = "velocity",
                       amplitude: float = 1.0) -> _RoadResponse:
    """Response of ``output`` to a step of road velocity (m/s) or displacement (m) of ``amplitude``.

    ``t``: times, s. A velocity step is MATLAB's ``step`` of eq. 5.7 (a road rising
    at a constant rate); on the displacement-driven [45] it would be a ramp and is refused.
    """
    name, native = _road_input(sys, "road_step_response")
    A, b, c, d = _channel(sys, output, name, "road_step_response")
    t = np.asarray(t, dtype=float)
    if native == road:
        y, final = _step_or_impulse(A, b, c, d, t, "step"), float(d - c @ np.linalg.solve(A, b))
    elif native == "velocity":
        y, final = _step_or_impulse(A, b, c, d, t, "impulse"), 0.0
    else:
        reject("road_step_response", "road", "'displacement' for a model driven by the road "
               "displacement (a road-velocity step would be a ramp)", road)
    return _RoadResponse(t, y * amplitude, final * amplitude)


def settling_time(response, fraction: float = SETTLING_BAND.value) -> float:
    """Time (s) after which ``response.y`` stays within ``fraction * max|y|`` of its final value.

    The 2 % criterion referred to the peak, so that it also applies to responses
    that return to zero. Raises :class:`ParameterError` if the response has not
    settled by the end of ``response.t``.
    """
    t, y, final = response.t, response.y, response.final
    outside = np.nonzero(np.abs(y - final) > fraction * np.max(np.abs(y)))[0]
    if outside.size == 0:
        return float(t[0])
    if outside[-1] >= len(t) - 1:
        reject("settling_time", "response", "a response that has settled within its time vector "
               f"(this one has not settled: it is outside the {fraction:g} band at the last "
               "sample; lengthen t)", t[-1])
    return float(t[outside[-1] + 1])


def resonance_peaks(omega, H) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies (unit of ``omega``) and magnitudes (dB) of the interior local maxima of ``|H|``."""
    omega, mag = np.asarray(omega, dtype=float), np.abs(np.asarray(H))
    k = np.nonzero((mag[1:-1] > mag[:-2]) & (mag[1:-1] >= mag[2:]))[0] + 1
    return omega[k], magnitude_db(mag[k])


def steady_state(sys: ct.StateSpace, input_: str) -> dict[str, float]:
    """Final value of every output for a unit step of ``input_``, ``D - C A^-1 B``."""
    j = sys.input_index[input_]
    g = sys.D[:, j] - sys.C @ np.linalg.solve(sys.A, sys.B[:, j])
    return {name: float(g[i]) for i, name in enumerate(sys.output_labels)}


def highest_peak(sys: ct.StateSpace, output: str, road: str = "velocity",
                 omega=None) -> tuple[float, float]:
    """Frequency (rad/s) and magnitude (dB) of the highest peak of ``output`` per unit road
    input on ``omega`` (default :data:`CLAIM_GRID`); NaNs if there is none."""
    omega = CLAIM_GRID if omega is None else np.asarray(omega, dtype=float)
    w, mag = resonance_peaks(omega, road_frequency_response(sys, omega, output, road))
    if w.size == 0:
        return (math.nan, math.nan)
    k = int(np.argmax(mag))
    return float(w[k]), float(mag[k])


def step_range_45(design: str | None = None, output: str = "travel",
                  amplitude: float = 1.0) -> tuple[float, float]:
    """Minimum and maximum of an output of [45] under a road-displacement step (m).

    ``design=None`` is the plant alone (``Fu = 0``), else an LQR name A-E.
    """
    sys = passive_45() if design is None else closed_loop_45(design)
    r = road_step_response(sys, CLAIM_T[:2501], output, "displacement", amplitude)
    return float(np.min(r.y)), float(np.max(r.y))


def resonance_45(design: str | None = "C", output: str = "travel") -> float:
    """Frequency (rad/s) of the highest peak of ``output / zt`` of [45] on :data:`CLAIM_GRID`."""
    sys = passive_45() if design is None else closed_loop_45(design)
    w, mag = resonance_peaks(CLAIM_GRID, road_frequency_response(sys, CLAIM_GRID, output,
                                                                 "displacement"))
    return float(w[np.argmax(mag)])
