"""Frequency and time responses of the quarter cars to the road, and the
features the claims of Chapter V read off them (settling time, resonance
peaks and decade bands).

The models of [44] and [46] take the road velocity, [45] the road
displacement; :func:`road_frequency_response` and :func:`road_step_response`
convert between them.

The quantities Chapter V's numeric claims are about: resonance bands, the
settling-time ratio of [44], the [45] displacement range and resonance, and
the [45] quantities in both of its formulations.
"""

from __future__ import annotations

import control as ct
import dataclasses
import math
import numpy as np

from lg_avc.assumptions import SETTLING_BAND
from lg_avc.core.frequency import frequency_response, log_grid, magnitude_db
from lg_avc.core.resolved import ResolvedResponse, resolved_response
from lg_avc.core.validation import FINITE, FREQUENCIES_RULE, GRID_RULE, POSITIVE, ParameterError, Rule, STATE_SPACE_RULE, TIMES_RULE, UnknownNameError, array, checked, choice, instance, mapping, optional, real, reject, sequence, text
from lg_avc.studies.quarter_car import COORDINATES_45, DEFAULT_H2_WEIGHTS, LQRSuspensionParameters, LQR_WEIGHTS, TABLE_5_1, TABLE_5_2, TABLE_5_3, closed_loop_45, closed_loop_46, h2_design_46, lqr_design_45, passive_44, passive_45, passive_46

__all__ = ["channel_response", "road_frequency_response", "road_channel", "resolved_road_response", "RoadResponse", "channel_time_response", "road_step_response", "settling_time", "resonance_peaks", "decade_band", "resonance_band", "steady_state", "highest_peak", "CLAIM_GRID", "ROADS", "claim_band", "settling_ratio_44", "step_range_45", "resonance_45", "CLAIM_T", "Formulation45", "formulations_45"]


#: Road input signal of each model and whether it is a velocity or a displacement.
_ROAD_INPUTS = {"zr_dot": "velocity", "w_dot": "velocity", "zt_dot": "velocity",
                "zt": "displacement"}


ROADS = ("velocity", "displacement")


def _road_input(sys: ct.StateSpace, owner: str = "road_frequency_response") -> tuple[str, str]:
    for name in sys.input_labels:
        if name in _ROAD_INPUTS:
            return name, _ROAD_INPUTS[name]
    reject(owner, "sys", f"a quarter-car model with a road input ({', '.join(_ROAD_INPUTS)})",
           sys.name)


def _check_road(road: str) -> None:
    if road not in ROADS:
        raise ParameterError(f"road must be one of {ROADS}; got {road!r}")


def _channel(sys: ct.StateSpace, output: str, input_: str, owner: str = "channel_response"):
    """``(A, b, c, d)`` of one input-output channel, by signal name."""
    if output not in sys.output_index:
        reject(owner, "output", f"one of the outputs of {sys.name!r}: {tuple(sys.output_labels)}",
               output, UnknownNameError)
    if input_ not in sys.input_index:
        reject(owner, "input_", f"one of the inputs of {sys.name!r}: {tuple(sys.input_labels)}",
               input_, UnknownNameError)
    i, j = sys.output_index[output], sys.input_index[input_]
    return sys.A, sys.B[:, j], sys.C[i], float(sys.D[i, j])


def _positive_frequencies(value) -> np.ndarray:
    a = _POSITIVE_ARRAY.test(value)
    if a.ndim > 1:
        raise ValueError
    return np.atleast_1d(a)


_POSITIVE_ARRAY = array(gt=0)
#: Frequencies of a road response: > 0 (the conversions divide by ``j omega``).
_ROAD_FREQUENCIES = Rule("a frequency or a 1-D array of finite frequencies > 0 (rad/s; "
                         "the road conversions divide by j omega)", _positive_frequencies)


def _modal_gains(A, b, c):
    """Eigenvalues and residues ``(c v_k)(w_k b)`` of one channel, or None if
    ``A`` is (nearly) defective."""
    lam, V = np.linalg.eig(A)
    if np.linalg.cond(V) > 1e8:
        return None
    return lam, (c @ V) * np.linalg.solve(V, b.astype(complex))


@checked(sys=STATE_SPACE_RULE, omega=FREQUENCIES_RULE, output=text(), input_=text())
def channel_response(sys: ct.StateSpace, omega, output: str, input_: str) -> np.ndarray:
    """``c (jw I - A)^-1 b + d`` for one named channel (see
    :func:`lg_avc.core.frequency.frequency_response`), with this module's error
    message for an unknown signal name."""
    _channel(sys, output, input_)
    return frequency_response(sys, omega, output, input_)


@checked(sys=STATE_SPACE_RULE, omega=_ROAD_FREQUENCIES, output=text(), road=choice(ROADS))
def road_frequency_response(sys: ct.StateSpace, omega, output: str,
                            road: str = "velocity") -> np.ndarray:
    """Complex response of ``output`` per unit road velocity or displacement.

    The models of [44] and [46] take the road velocity, [45] the road
    displacement; ``H_displacement(jw) = jw H_velocity(jw)``.

    Parameters
    ----------
    sys : control.StateSpace
        A model of this module (it has a road input).
    omega : array_like
        Frequencies, rad/s.
    output : str
        Output signal name.
    road : {"velocity", "displacement"}
        What the unit input is: 1 m/s of road velocity, or 1 m of road
        displacement.
    """
    _check_road(road)
    name, native = _road_input(sys)
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    H = channel_response(sys, omega, output, name)
    if native == road:
        return H
    return H * (1j * omega) if native == "velocity" else H / (1j * omega)


@checked(sys=STATE_SPACE_RULE, output=text(), road=choice(ROADS))
def road_channel(sys: ct.StateSpace, output: str, road: str = "velocity") -> ct.LTI:
    """The SISO system ``output`` per unit road velocity or road displacement.

    The channel itself where the model takes that input; for a model driven
    by the road velocity and ``road="displacement"``, the channel times ``s``:
    ``s c (sI - A)^-1 b = c A (sI - A)^-1 b + c b`` (the channel has ``d = 0``).

    Raises
    ------
    ParameterError
        For an unknown signal or road, a road velocity on the
        displacement-driven model of [45] (a pole at the origin; not offered),
        or a velocity channel with a direct term (``s d`` is improper).
    """
    name, native = _road_input(sys, "road_channel")
    A, b, c, d = _channel(sys, output, name, "road_channel")
    if native == road:
        return ct.ss(A, b[:, None], c[None, :], [[d]], inputs=[name], outputs=[output])
    if native == "displacement":
        raise ParameterError("a road velocity on a road-displacement model integrates the "
                             "input; use road='displacement'")
    if d != 0.0:
        raise ParameterError(f"{output!r} per road velocity has a direct term; its response "
                             "per road displacement is improper")
    return ct.ss(A, b[:, None], (c @ A)[None, :], [[c @ b]], inputs=["zr"], outputs=[output])


@checked(sys=STATE_SPACE_RULE, w_min=POSITIVE, w_max=POSITIVE, output=text(), road=choice(ROADS))
def resolved_road_response(sys: ct.StateSpace, w_min: float, w_max: float, output: str,
                           road: str = "velocity") -> ResolvedResponse:
    """:func:`lg_avc.resolved_response` of :func:`road_channel`: ``output`` per unit road input
    on a resolving grid from ``w_min`` to ``w_max`` (rad/s), with its exact peaks and dips."""
    if not w_max > w_min:
        reject("resolved_road_response", "w_max", f"a finite real number > w_min = {w_min:g} "
               "(rad/s)", w_max)
    return resolved_response(road_channel(sys, output, road), w_min, w_max)


@dataclasses.dataclass(frozen=True)
class RoadResponse:
    """A time response to a road step.

    Attributes
    ----------
    t : ndarray
        Time, s.
    y : ndarray
        Output, in its SI unit per the stated step.
    final : float
        Steady-state value (exact, from the DC gain).
    """

    t: np.ndarray
    y: np.ndarray
    final: float


@checked(
    sys=STATE_SPACE_RULE,
    t=TIMES_RULE,
    output=text(),
    input_=text(),
    kind=choice(('step', 'impulse')),
)
def channel_time_response(sys: ct.StateSpace, t, output: str, input_: str,
                          kind: str = "step") -> np.ndarray:
    """Exact step or impulse response of one channel from the eigen-decomposition.

    ``y(t) = sum_k (c v_k)(w_k b) (e^{lam_k t} - 1) / lam_k + d`` (step) or
    ``sum_k (c v_k)(w_k b) e^{lam_k t}`` (impulse, without the ``d delta``
    term), vectorised over ``t``. Needs a diagonalisable, invertible ``A``
    (true for every model here; checked); the tests compare it with
    :func:`control.step_response`.
    """
    A, b, c, d = _channel(sys, output, input_, "channel_time_response")
    modal = _modal_gains(A, b, c)
    if modal is None or np.min(np.abs(modal[0])) < 1e-9 * np.max(np.abs(modal[0])):
        reject("channel_time_response", "sys", "a model with a diagonalisable, invertible state "
               "matrix (otherwise use control.step_response)", sys.name)
    lam, gains = modal
    t = np.asarray(t, dtype=float)
    E = np.exp(np.outer(t, lam))
    if kind == "step":
        return np.real(((E - 1.0) / lam) @ gains) + d
    if kind == "impulse":
        # exp(A 0) = I: at t = 0 the response is c b exactly, not the modal sum's rounding.
        return np.where(t == 0.0, float(c @ b), np.real(E @ gains))
    raise ParameterError(f"kind must be 'step' or 'impulse'; got {kind!r}")


@checked(sys=STATE_SPACE_RULE, t=TIMES_RULE, output=text(), road=choice(ROADS), amplitude=FINITE)
def road_step_response(sys: ct.StateSpace, t, output: str, road: str = "velocity",
                       amplitude: float = 1.0) -> RoadResponse:
    """Response of ``output`` to a step of road velocity or road displacement.

    A road-*displacement* step of height ``h`` is, for a model driven by the
    road velocity, the impulse ``h delta(t)``; a road-*velocity* step is a
    step of the velocity input (a road rising at a constant rate: MATLAB's
    ``step`` applied to eq. 5.7).

    Raises
    ------
    ParameterError
        For an unknown ``road``, a non-finite amplitude, or a velocity step on
        the displacement-driven model of [45] (a ramp; not offered).
    """
    name, native = _road_input(sys, "road_step_response")
    A, b, c, d = _channel(sys, output, name, "road_step_response")
    if native == road:
        y = channel_time_response(sys, t, output, name, "step")
        final = float(d - c @ np.linalg.solve(A, b))
    elif native == "velocity":
        y = channel_time_response(sys, t, output, name, "impulse")
        final = 0.0
    else:
        reject("road_step_response", "road", "'displacement' for a model driven by the road "
               "displacement (a road-velocity step would be a ramp)", road)
    return RoadResponse(t, y * amplitude, final * amplitude)


@checked(response=instance(RoadResponse), fraction=real(gt=0, lt=1))
def settling_time(response: RoadResponse, fraction: float = SETTLING_BAND.value) -> float:
    """Time after which the output stays within ``fraction`` of its peak |y|
    around the final value (s).

    The band is ``fraction * max|y|`` (the usual 2 % criterion, referred to
    the peak so that it also applies to responses that return to zero).

    Raises
    ------
    ParameterError
        If the response has not settled by the end of the time vector.
    """
    t, y, final = response.t, response.y, response.final
    band = fraction * np.max(np.abs(y))
    outside = np.nonzero(np.abs(y - final) > band)[0]
    if outside.size == 0:
        return float(t[0])
    if outside[-1] >= len(t) - 1:
        reject("settling_time", "response", "a response that has settled within its time vector "
               f"(this one has not settled: it is outside the {fraction:g} band at the last "
               "sample; lengthen t)", response.t[-1])
    return float(t[outside[-1] + 1])


@checked(omega=GRID_RULE, H=array(dtype=complex, ndim=1))
def resonance_peaks(omega, H) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies and magnitudes (dB) of the local maxima of ``|H|``.

    Interior grid points only; the frequency unit is that of ``omega``.
    """
    if np.shape(H) != np.shape(omega):
        reject("resonance_peaks", "H", f"a 1-D array of {np.size(omega)} responses (one per point "
               "of omega)", H)
    omega = np.asarray(omega, dtype=float)
    mag = np.abs(np.asarray(H))
    k = np.nonzero((mag[1:-1] > mag[:-2]) & (mag[1:-1] >= mag[2:]))[0] + 1
    return omega[k], magnitude_db(mag[k])


@checked(frequencies=array(gt=0, nonempty=False))
def decade_band(frequencies) -> tuple[float, float]:
    """The smallest interval between powers of ten holding all ``frequencies``.

    ``(10**floor(log10 f_min), 10**ceil(log10 f_max))``; NaNs if there is none.
    """
    f = np.asarray(frequencies, dtype=float)
    if f.size == 0:
        return (math.nan, math.nan)
    lo, hi = np.log10(f.min()), np.log10(f.max())
    return (float(10.0 ** np.floor(lo)), float(10.0 ** np.ceil(hi)))


@checked(
    sys=STATE_SPACE_RULE,
    output=text(),
    road=choice(ROADS),
    unit=choice(('Hz', 'rad/s')),
    omega=optional(GRID_RULE),
)
def resonance_band(sys: ct.StateSpace, output: str, road: str = "velocity",
                   unit: str = "Hz", omega=None) -> tuple[float, float]:
    """Decade band that holds every resonance peak of ``output`` per road input.

    Parameters
    ----------
    unit : {"Hz", "rad/s"}
        Unit of the frequency axis the band is read on.
    omega : array_like, optional
        Grid, rad/s (default :data:`CLAIM_GRID`).
    """
    if unit not in ("Hz", "rad/s"):
        raise ParameterError(f"unit must be 'Hz' or 'rad/s'; got {unit!r}")
    omega = CLAIM_GRID if omega is None else np.asarray(omega, dtype=float)
    H = road_frequency_response(sys, omega, output, road)
    axis = omega / (2.0 * math.pi) if unit == "Hz" else omega
    return decade_band(resonance_peaks(axis, H)[0])


@checked(sys=STATE_SPACE_RULE, input_=text())
def steady_state(sys: ct.StateSpace, input_: str) -> dict[str, float]:
    """Steady-state value of every output for a unit step of ``input_``
    (``D - C A^-1 B``; needs an invertible ``A``)."""
    if input_ not in sys.input_index:
        reject("steady_state", "input_", f"one of the inputs of {sys.name!r}: "
               f"{tuple(sys.input_labels)}", input_, UnknownNameError)
    j = sys.input_index[input_]
    g = sys.D[:, j] - sys.C @ np.linalg.solve(sys.A, sys.B[:, j])
    return {name: float(g[i]) for i, name in enumerate(sys.output_labels)}


@checked(sys=STATE_SPACE_RULE, output=text(), road=choice(ROADS), omega=optional(GRID_RULE))
def highest_peak(sys: ct.StateSpace, output: str, road: str = "velocity",
                 omega=None) -> tuple[float, float]:
    """Frequency (rad/s) and magnitude (dB) of the highest resonance peak of
    ``output`` per unit road input (NaNs if the response has no peak)."""
    omega = CLAIM_GRID if omega is None else np.asarray(omega, dtype=float)
    w, mag = resonance_peaks(omega, road_frequency_response(sys, omega, output, road))
    if w.size == 0:
        return (math.nan, math.nan)
    k = int(np.argmax(mag))
    return float(w[k]), float(mag[k])


#: Frequency grid for the claim computations, rad/s (0.01-10^4 rad/s, 2000/decade).
CLAIM_GRID = log_grid(1e-2, 1e4, 2000)


#: Time grid for the settling and range computations, s.
CLAIM_T = np.linspace(0.0, 20.0, 10001)


@checked(
    model=choice(('[44] passive', '[46] passive', '[46] active')),
    unit=choice(('Hz', 'rad/s')),
    road=choice(ROADS),
)
def claim_band(model: str, unit: str = "Hz", road: str = "velocity", **changes) -> tuple[float, float]:
    """Resonance band of the suspension travel for a claim of section 5.1.5 / 5.3.1.

    Parameters
    ----------
    model : {"[44] passive", "[46] passive", "[46] active"}
        ``"[46] active"`` is the H2 stand-in (:func:`closed_loop_46`).
    unit : {"Hz", "rad/s"}
    road : {"velocity", "displacement"}
    **changes
        Parameter changes applied to the model's table (e.g. ``mu=36.0``).
    """
    if model == "[44] passive":
        sys = passive_44(TABLE_5_1.replace(**changes))
    elif model == "[46] passive":
        sys = passive_46(TABLE_5_3.replace(**changes))
    elif model == "[46] active":
        p = TABLE_5_3.replace(**changes)
        sys = closed_loop_46(h2_design_46(DEFAULT_H2_WEIGHTS, p), p)
    else:
        raise ParameterError(f"unknown model {model!r}")
    return resonance_band(sys, "travel", road, unit)


@checked(numerator=mapping(keys=text()), denominator=mapping(keys=text()))
def settling_ratio_44(numerator: dict, denominator: dict) -> float:
    """Ratio of 2 % settling times of the [44] passive suspension deflection.

    Each argument is ``{"road": "velocity"|"displacement", **parameter
    changes}``, a unit road step of that kind.
    """
    for name, spec in (("numerator", numerator), ("denominator", denominator)):
        if spec.get("road") not in ROADS:
            reject("settling_ratio_44", name, f"a mapping with a 'road' entry in {ROADS} and "
                   "Table 5.1 field changes", spec)

    def t_s(spec):
        spec = dict(spec)
        road = spec.pop("road")
        sys = passive_44(TABLE_5_1.replace(**spec))
        return settling_time(road_step_response(sys, CLAIM_T, "travel", road))
    return t_s(numerator) / t_s(denominator)


@checked(design=optional(choice(tuple(LQR_WEIGHTS))), output=text(), amplitude=FINITE)
def step_range_45(design: str | None = None, output: str = "travel",
                  amplitude: float = 1.0) -> tuple[float, float]:
    """Minimum and maximum of an output of [45] under a road-displacement step.

    ``design=None`` is the plant alone (``Fu = 0``); otherwise an LQR name.
    """
    sys = passive_45() if design is None else closed_loop_45(design)
    r = road_step_response(sys, CLAIM_T[:2501], output, "displacement", amplitude)
    return float(np.min(r.y)), float(np.max(r.y))


@checked(design=optional(choice(tuple(LQR_WEIGHTS))), output=text())
def resonance_45(design: str | None = "C", output: str = "travel") -> float:
    """Frequency (rad/s) of the highest resonance peak of ``output / zt`` of [45]."""
    sys = passive_45() if design is None else closed_loop_45(design)
    H = road_frequency_response(sys, CLAIM_GRID, output, "displacement")
    w, mag = resonance_peaks(CLAIM_GRID, H)
    return float(w[np.argmax(mag)])



@dataclasses.dataclass(frozen=True)
class Formulation45:
    """The [45] quantities of Chapter V's verdicts for one model in one formulation.

    Attributes
    ----------
    model : str
        ``"Fu = 0"`` (the plant alone) or ``"LQR A"`` ... ``"LQR E"``.
    coordinates : str
        ``"absolute"`` (eq. 5.17) or ``"physical"`` (states relative to the road).
    travel_min, travel_max, travel_final : float
        Suspension travel for a 1 m road-displacement step: range over
        :data:`CLAIM_T` and the exact final value, m.
    settling_s : float
        2 % settling time of that travel, s.
    peak_frequency, peak_db : float
        Highest exact peak of ``|travel / zt|``, rad/s and dB re 1 m/m.
    max_real_pole : float
        Largest real part of the closed-loop poles, 1/s.
    force_peak : float
        Largest ``|Fu / zt|`` on the resolving grid, N/m (``nan`` for ``Fu = 0``).
    """

    model: str
    coordinates: str
    travel_min: float
    travel_max: float
    travel_final: float
    settling_s: float
    peak_frequency: float
    peak_db: float
    max_real_pole: float
    force_peak: float


@checked(p=instance(LQRSuspensionParameters),
         coordinates=sequence(choice(COORDINATES_45), unique=True))
def formulations_45(p: LQRSuspensionParameters = TABLE_5_2,
                    coordinates=COORDINATES_45) -> tuple[Formulation45, ...]:
    """The plant alone and LQR A-E of [45] in each formulation (absolute, physical).

    The weights of section 5.2.2 are applied to the states of each formulation
    in order (:func:`lg_avc.studies.quarter_car.lqr_design_45`); the plant
    alone is the same car in both.
    """
    band = (float(CLAIM_GRID[0]), float(CLAIM_GRID[-1]))
    rows = []
    for coords in coordinates:
        models = [("Fu = 0", passive_45(p, coords))]
        models += [(f"LQR {n}", closed_loop_45(lqr_design_45(n, p, coords), p)) for n in LQR_WEIGHTS]
        for name, sys in models:
            step = road_step_response(sys, CLAIM_T, "travel", "displacement")
            peak = resolved_road_response(sys, *band, "travel", "displacement").highest_peak()
            force = (math.nan if "Fu" not in sys.output_labels else float(np.max(np.abs(
                resolved_road_response(sys, *band, "Fu", "displacement").response))))
            rows.append(Formulation45(name, coords, float(step.y.min()), float(step.y.max()),
                                      step.final, settling_time(step), peak.frequency,
                                      peak.magnitude_db, float(np.max(sys.poles().real)), force))
    return tuple(rows)
