"""Chapter V: the three quarter-car suspension models, rebuilt from their
equations of motion.

The thesis validates its "state-space approach" on three published
quarter-car models (section 5.1-5.3). Each one is built here from its
equations of motion, numerically from mass, damping and stiffness matrices
(:func:`lg_avc.avc.mechanical_state_space`) followed by the change of
coordinates the paper uses, and symbolically with sympy for the audit
(:data:`MATRIX_AUDIT`, :data:`ERRATA`). The printed matrices are transcribed
only to be compared with the derived ones.

[44] passive, semi-active and smart suspension (Table 5.1, eq. 5.1-5.12)
    States ``x = (zs - zu, zs', zu - zr, zu')`` (eq. 5.3-5.6), disturbance
    the road *velocity* ``zr'`` (eq. 5.7). The semi-active damper ``v`` and
    the smart damper/spring ``v1``, ``v2`` are control variables in the
    paper; here they are frozen at constant values (:class:`VariableElements`),
    which turns the bilinear eq. 5.9 and 5.12 into linear systems. The
    closed loops ``f = -v (x2 - x4)`` (eq. 5.8) and ``u1 = -v1 (x2 - x4)``,
    ``u2 = -v2 x1`` (eq. 5.10-5.11) are built with
    :func:`control.interconnect`.
[45] active suspension with LQR (Table 5.2, eq. 5.13-5.17, section 5.2.2)
    States ``(Zs', Zs, Zu', Zu)`` (the ordering implied by the printed
    ``A``: row 2 reads ``x2' = x1``, row 4 ``x4' = x3``; Appendix E: "the
    first and last state ... sprung mass velocity and unsprung mass
    displacement"), inputs the actuator force ``Fu`` and the road
    *displacement* ``Zt``. Five LQR weightings A-E, designed with
    :func:`control.lqr`, closed with :func:`control.interconnect`.
[46] S. Turkay and H. Akcay, J. Sound Vib. 311 (2008) 440-460 (Table 5.3,
    eq. 5.18-5.23)
    States ``(x1 - x2, x2 - w, x1', x2')``, inputs the road *velocity* ``w'``
    and the force ``u``; outputs the sprung-mass acceleration and the
    suspension travel (eq. 5.22). The paper's controllers (Youla /
    coprime-factorisation designs with measurement feedback) are not given
    numerically; the "active" curves here are a full-state H2 (LQR) design
    with stated weights (:class:`H2Weights`), a stand-in, not the paper's
    controller.

Signal names used throughout: ``travel`` is ``zs - zu`` (what [44] calls the
suspension deflection), ``tyre_defl`` is ``zu - zr``, ``zs_ddot`` the
sprung-mass acceleration. Frequencies are in rad/s unless a function says Hz.

The module also computes every quantity behind a comparative claim of
Chapter V (resonance bands, settling times, displacement ranges, peak gains)
and registers the ledger reproducers (:data:`REPRODUCERS`).
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import control as ct

from .avc import mechanical_state_space
from .errata import Erratum
from .frequency import frequency_response, log_grid, magnitude_db
from .parameters import ParameterError, ParameterTable, validate_fields
from .reproduction import Explanation, Reproduction
from .riccati import riccati_residual

__all__ = [
    # parameters
    "SmartSuspensionParameters", "TABLE_5_1", "VariableElements", "REPRESENTATIVE_ELEMENTS",
    "LQRSuspensionParameters", "TABLE_5_2", "LQRWeights", "LQR_WEIGHTS",
    "TurkayAkcayParameters", "TABLE_5_3", "H2Weights", "DEFAULT_H2_WEIGHTS",
    # common
    "NaturalFrequencies", "natural_frequencies", "channel_response", "channel_time_response",
    "road_frequency_response",
    "RoadResponse", "road_step_response", "settling_time", "resonance_peaks",
    "resonance_band", "decade_band", "riccati_residual",
    # [44]
    "SUSPENSIONS_44", "plant_44", "passive_44", "semi_active_44", "smart_44",
    "suspension_44", "state_matrix_grid_44", "sweep_44",
    # [45]
    "plant_45", "passive_45", "LQRDesign", "lqr_design_45", "closed_loop_45",
    # [46]
    "plant_46", "passive_46", "H2Design", "h2_design_46", "closed_loop_46",
    "invariant_frequencies_46",
    # audit
    "derived_matrices", "printed_matrices", "numeric_matrix", "printed_state_space",
    "steady_state", "highest_peak", "PrintedMatrix", "MATRIX_AUDIT",
    "ERRATA", "REPRODUCERS",
    # claims
    "CLAIM_GRID", "claim_band", "settling_ratio_44", "step_range_45",
    "resonance_45", "ClaimCheck", "claim_checks",
]

# ============================================================================
# Parameter tables
# ============================================================================


class _Replaceable:
    def replace(self, **changes: Any):
        """Return a validated copy with some fields changed."""
        return dataclasses.replace(self, **changes)


@dataclasses.dataclass(frozen=True)
class SmartSuspensionParameters(_Replaceable):
    """Quarter car of [44], Table 5.1 (Figures 5.1-5.3).

    Parameters
    ----------
    ms : float
        Sprung mass, kg (> 0).
    mu : float
        Unsprung mass, kg (> 0). Printed as 360 kg, larger than the sprung
        mass; see :func:`natural_frequencies` for the plausibility check.
    ks : float
        Suspension stiffness, N/m (> 0).
    kt : float
        Tyre stiffness, N/m (> 0).
    bs : float
        Suspension damping rate, N s/m (>= 0).
    bt : float
        Tyre damping rate, N s/m (>= 0).

    Raises
    ------
    ParameterError
        Naming the field, the value and the valid range.
    """

    ms: float
    mu: float
    ks: float
    kt: float
    bs: float
    bt: float

    _RULES = {"ms": "positive", "mu": "positive", "ks": "positive", "kt": "positive",
              "bs": "nonnegative", "bt": "nonnegative"}

    def __post_init__(self) -> None:
        validate_fields(self, self._RULES)


#: Table 5.1 as printed.
TABLE_5_1 = SmartSuspensionParameters(ms=240.0, mu=360.0, ks=16000.0, kt=160000.0,
                                      bs=1000.0, bt=100.0)


@dataclasses.dataclass(frozen=True)
class VariableElements(_Replaceable):
    """Constant values of the controlled elements of [44] (eq. 5.8-5.11).

    The paper varies them in time (``0 < v(t) < v_max`` and so on) with an
    optimal control law that the thesis does not give; frozen at constants
    they are an extra damper ``v`` (semi-active), or an extra damper ``v1``
    and an extra spring ``v2`` (smart) in parallel with ``bs`` and ``ks``.

    Parameters
    ----------
    v : float
        Semi-active variable damping coefficient, N s/m (>= 0).
    v1 : float
        Smart variable damping coefficient, N s/m (>= 0).
    v2 : float
        Smart variable stiffness, N/m (>= 0).
    """

    v: float
    v1: float
    v2: float

    _RULES = {"v": "nonnegative", "v1": "nonnegative", "v2": "nonnegative"}

    def __post_init__(self) -> None:
        validate_fields(self, self._RULES)


#: Representative constants: each controllable element at the middle of a
#: range that at most doubles the passive element it acts beside
#: (``v = v1 = bs``, ``v2 = ks / 2``). A choice, not a printed value.
REPRESENTATIVE_ELEMENTS = VariableElements(v=1000.0, v1=1000.0, v2=8000.0)


@dataclasses.dataclass(frozen=True)
class LQRSuspensionParameters(_Replaceable):
    """Quarter car of [45], Table 5.2 (Figure 5.9).

    Parameters
    ----------
    ms : float
        Sprung mass, kg (> 0).
    mu : float
        Unsprung mass, kg (> 0).
    ks : float
        Suspension stiffness, N/m (> 0); printed 19.96 kN/m.
    kt : float
        Tyre stiffness, N/m (> 0); printed 175.5 kN/m.
    cst : float
        Suspension damping rate, N s/m (>= 0); printed 1.29 kN s/m.
    mt : float or None
        Printed ``m_t = 730 kg`` ("total car mass" in section 5.2.2). It does
        not appear in eq. 5.13-5.17 and is not used by the model; kept so the
        table is complete. Optional, > 0.
    """

    ms: float
    mu: float
    ks: float
    kt: float
    cst: float
    mt: float | None = None

    _RULES = {"ms": "positive", "mu": "positive", "ks": "positive", "kt": "positive",
              "cst": "nonnegative", "mt": "optional positive"}

    def __post_init__(self) -> None:
        validate_fields(self, self._RULES)


#: Table 5.2 as printed (kN converted to N).
TABLE_5_2 = LQRSuspensionParameters(ms=234.0, mu=40.0, ks=19960.0, kt=175500.0,
                                    cst=1290.0, mt=730.0)


@dataclasses.dataclass(frozen=True)
class LQRWeights(_Replaceable):
    """Diagonal LQR weights of section 5.2.2, ``Q = diag(q1..q4)``, ``R = [r]``.

    The weights act on the states ``(Zs', Zs, Zu', Zu)`` of eq. 5.17 (SI
    units, ``r`` per N^2).

    Raises
    ------
    ParameterError
        If a ``q`` is negative or ``r`` is not > 0.
    """

    q1: float
    q2: float
    q3: float
    q4: float
    r: float

    _RULES = {"q1": "nonnegative", "q2": "nonnegative", "q3": "nonnegative",
              "q4": "nonnegative", "r": "positive"}

    def __post_init__(self) -> None:
        validate_fields(self, self._RULES)

    @property
    def Q(self) -> np.ndarray:
        """State weight, 4x4 diagonal."""
        return np.diag([self.q1, self.q2, self.q3, self.q4])

    @property
    def R(self) -> np.ndarray:
        """Control weight, 1x1."""
        return np.array([[self.r]])


#: LQR A-E of section 5.2.2 as printed.
LQR_WEIGHTS = ParameterTable("Section 5.2.2", {
    "A": LQRWeights(1e8, 100.0, 100.0, 1e8, 1.0),
    "B": LQRWeights(1e8, 100.0, 100.0, 100.0, 10.0),
    "C": LQRWeights(1e9, 100.0, 100.0, 1e8, 1.0),
    "D": LQRWeights(1e6, 100.0, 1e4, 2e8, 0.1),
    "E": LQRWeights(100.0, 100.0, 1e4, 2e9, 0.1),
})


@dataclasses.dataclass(frozen=True)
class TurkayAkcayParameters(_Replaceable):
    """Quarter car of [46], Table 5.3 (Figure 5.15).

    Parameters
    ----------
    ms : float
        Sprung mass, kg (> 0). Table 5.3 labels the 240 kg entry ``m_t``;
        the text and eq. 5.18 call it ``m_s``.
    mu : float
        Unsprung mass, kg (> 0).
    ks : float
        Suspension stiffness, N/m (> 0).
    kt : float
        Tyre stiffness, N/m (> 0).
    cs : float
        Suspension damping rate, N s/m (>= 0).
    ct : float
        Tyre damping rate, N s/m (>= 0). The text says the table holds the
        values "except c_t", yet prints 980 N s/m; the paper's Figure 4
        (thesis Figure 5.16) is "without tire damping", ``ct = 0``.
    """

    ms: float
    mu: float
    ks: float
    kt: float
    cs: float
    ct: float

    _RULES = {"ms": "positive", "mu": "positive", "ks": "positive", "kt": "positive",
              "cs": "nonnegative", "ct": "nonnegative"}

    def __post_init__(self) -> None:
        validate_fields(self, self._RULES)


#: Table 5.3 as printed.
TABLE_5_3 = TurkayAkcayParameters(ms=240.0, mu=36.0, ks=16000.0, kt=160000.0,
                                  cs=980.0, ct=980.0)


@dataclasses.dataclass(frozen=True)
class H2Weights(_Replaceable):
    """Weights of the H2 (LQR) stand-in for the active designs of [46].

    Cost ``J = E[zs''^2 + rho_travel (zs - zu)^2 + rho_tyre (zu - w)^2]``
    for white road velocity ``w'`` (the classical quarter-car H2 problem;
    the acceleration term carries the force through ``D``, so no separate
    control weight is needed).

    Parameters
    ----------
    rho_travel : float
        Weight on suspension travel, 1/s^4 (>= 0).
    rho_tyre : float
        Weight on tyre deflection, 1/s^4 (>= 0).
    """

    rho_travel: float
    rho_tyre: float

    _RULES = {"rho_travel": "nonnegative", "rho_tyre": "nonnegative"}

    def __post_init__(self) -> None:
        validate_fields(self, self._RULES)


#: Weights that make each term of the cost comparable for the passive car of
#: Table 5.3 (peak acceleration ~20 (m/s^2)/(m/s), travel ~0.3 s, tyre
#: deflection ~0.03 s). A choice; the paper's weights are not printed.
DEFAULT_H2_WEIGHTS = H2Weights(rho_travel=1e4, rho_tyre=1e5)


# ============================================================================
# Common machinery
# ============================================================================

#: Road input signal of each model and whether it is a velocity or a displacement.
_ROAD_INPUTS = {"zr_dot": "velocity", "w_dot": "velocity", "zt": "displacement"}
_ROADS = ("velocity", "displacement")


def _check_type(value, cls) -> None:
    if not isinstance(value, cls):
        raise ParameterError(f"expected {cls.__name__}; got {value!r} of type "
                             f"{type(value).__name__}")


def _two_mass_matrices(ms, mu, ks, cs, kt, ct_):
    """``M``, ``C``, ``K`` of a quarter car in ``q = (zs, zu)`` (eq. 5.1-5.2)."""
    M = np.diag([ms, mu])
    C = np.array([[cs, -cs], [-cs, cs + ct_]])
    K = np.array([[ks, -ks], [-ks, ks + kt]])
    return M, C, K


def _absolute_model(ms, mu, ks, cs, kt, ct_, force_sign: float, name: str) -> ct.StateSpace:
    """Quarter car in absolute coordinates from ``M q'' + C q' + K q = Bf u``.

    Inputs ``(zr, zr_dot, f)``: the road acts on the unsprung mass through
    the tyre spring (``kt zr``) and the tyre damper (``ct zr'``); the force
    ``f`` acts ``force_sign * f`` on the sprung mass and the opposite on the
    unsprung mass. States ``(zs, zs', zu, zu')``.
    """
    M, C, K = _two_mass_matrices(ms, mu, ks, cs, kt, ct_)
    Bf = np.array([[0.0, 0.0, force_sign], [kt, ct_, -force_sign]])
    return mechanical_state_space(
        M, C, K, Bf, inputs=["zr", "zr_dot", "f"], outputs=["zs", "zu"],
        states=["zs", "zs_dot", "zu", "zu_dot"], name=name)


# Rows of the relative coordinates in terms of (zs, zs', zu, zu'), and the
# coefficient of zr in each: travel = zs - zu, tyre = zu - zr.
_REL_ROWS = {
    "travel": (np.array([1.0, 0.0, -1.0, 0.0]), 0.0),
    "zs_dot": (np.array([0.0, 1.0, 0.0, 0.0]), 0.0),
    "tyre_defl": (np.array([0.0, 0.0, 1.0, 0.0]), -1.0),
    "zu_dot": (np.array([0.0, 0.0, 0.0, 1.0]), 0.0),
}


def _relative_coordinates(sys: ct.StateSpace, order: Sequence[str]):
    """Rewrite an absolute model in deflection coordinates ``x = T xi + e zr``.

    Returns ``A``, the column of the road velocity ``zr'`` and the column of
    the force, for the states named in ``order``. Because only relative
    positions enter the forces, the coefficient of the road displacement
    ``zr`` must vanish; that is checked (translation invariance).
    """
    T = np.array([_REL_ROWS[n][0] for n in order])
    e = np.array([_REL_ROWS[n][1] for n in order])
    Tinv = np.linalg.inv(T)
    A = T @ sys.A @ Tinv
    B = sys.B
    # xi = Tinv (x - e zr)  =>  x' = A x + (T B_zr - A e) zr + (T B_v + e) zr' + T B_f f
    zr_col = T @ B[:, 0] - A @ e
    scale = np.max(np.abs(A)) + np.max(np.abs(B))
    if np.max(np.abs(zr_col)) > 1e-12 * scale:  # pragma: no cover - a derivation bug
        raise RuntimeError("road displacement does not cancel in deflection coordinates")
    return A, T @ B[:, 1] + e, T @ B[:, 2]


@dataclasses.dataclass(frozen=True)
class NaturalFrequencies:
    """Undamped natural frequencies of a quarter car (``K phi = w^2 M phi``).

    Attributes
    ----------
    body, wheel : float
        Body-bounce and wheel-hop natural frequencies, rad/s.
    body_shape, wheel_shape : ndarray, shape (2,)
        Mode shapes ``(zs, zu)``, scaled so the larger entry is 1.
    """

    body: float
    wheel: float
    body_shape: np.ndarray
    wheel_shape: np.ndarray

    @property
    def body_hz(self) -> float:
        """Body-bounce frequency, Hz."""
        return self.body / (2.0 * math.pi)

    @property
    def wheel_hz(self) -> float:
        """Wheel-hop frequency, Hz."""
        return self.wheel / (2.0 * math.pi)


def natural_frequencies(p) -> NaturalFrequencies:
    """Body-bounce and wheel-hop frequencies of any of the three tables.

    For a car one expects about 1 Hz (body) and about 10 Hz (wheel hop).
    """
    M, _, K = _two_mass_matrices(p.ms, p.mu, p.ks, 0.0, p.kt, 0.0)
    w2, shapes = np.linalg.eig(np.linalg.solve(M, K))
    order = np.argsort(w2.real)
    w = np.sqrt(w2.real[order])
    shapes = shapes.real[:, order]
    shapes = shapes / shapes[np.argmax(np.abs(shapes), axis=0), [0, 1]]
    return NaturalFrequencies(float(w[0]), float(w[1]), shapes[:, 0], shapes[:, 1])


def _road_input(sys: ct.StateSpace) -> tuple[str, str]:
    for name in sys.input_labels:
        if name in _ROAD_INPUTS:
            return name, _ROAD_INPUTS[name]
    raise ParameterError(f"system {sys.name!r} has no road input ({', '.join(_ROAD_INPUTS)})")


def _check_road(road: str) -> None:
    if road not in _ROADS:
        raise ParameterError(f"road must be one of {_ROADS}; got {road!r}")


def _channel(sys: ct.StateSpace, output: str, input_: str):
    """``(A, b, c, d)`` of one input-output channel, by signal name."""
    try:
        i, j = sys.output_index[output], sys.input_index[input_]
    except KeyError:
        raise ParameterError(f"system {sys.name!r} has outputs {sys.output_labels} and "
                             f"inputs {sys.input_labels}; got {output!r}, {input_!r}") from None
    return sys.A, sys.B[:, j], sys.C[i], float(sys.D[i, j])


def _modal_gains(A, b, c):
    """Eigenvalues and residues ``(c v_k)(w_k b)`` of one channel, or None if
    ``A`` is (nearly) defective."""
    lam, V = np.linalg.eig(A)
    if np.linalg.cond(V) > 1e8:
        return None
    return lam, (c @ V) * np.linalg.solve(V, b.astype(complex))


def channel_response(sys: ct.StateSpace, omega, output: str, input_: str) -> np.ndarray:
    """``c (jw I - A)^-1 b + d`` for one named channel (see
    :func:`lg_avc.frequency.frequency_response`), with this module's error
    message for an unknown signal name."""
    _channel(sys, output, input_)
    return frequency_response(sys, omega, output, input_)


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


def channel_time_response(sys: ct.StateSpace, t, output: str, input_: str,
                          kind: str = "step") -> np.ndarray:
    """Exact step or impulse response of one channel from the eigen-decomposition.

    ``y(t) = sum_k (c v_k)(w_k b) (e^{lam_k t} - 1) / lam_k + d`` (step) or
    ``sum_k (c v_k)(w_k b) e^{lam_k t}`` (impulse, without the ``d delta``
    term), vectorised over ``t``. Needs a diagonalisable, invertible ``A``
    (true for every model here; checked); the tests compare it with
    :func:`control.step_response`.
    """
    A, b, c, d = _channel(sys, output, input_)
    modal = _modal_gains(A, b, c)
    if modal is None or np.min(np.abs(modal[0])) < 1e-9 * np.max(np.abs(modal[0])):
        raise ParameterError("state matrix is defective or singular; use control.step_response")
    lam, gains = modal
    E = np.exp(np.outer(np.asarray(t, dtype=float), lam))
    if kind == "step":
        return np.real(((E - 1.0) / lam) @ gains) + d
    if kind == "impulse":
        return np.real(E @ gains)
    raise ParameterError(f"kind must be 'step' or 'impulse'; got {kind!r}")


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
    _check_road(road)
    if isinstance(amplitude, bool) or not isinstance(amplitude, (int, float)) \
            or not math.isfinite(amplitude):
        raise ParameterError(f"amplitude must be a finite real number; got {amplitude!r}")
    name, native = _road_input(sys)
    t = np.asarray(t, dtype=float)
    A, b, c, d = _channel(sys, output, name)
    if native == road:
        y = channel_time_response(sys, t, output, name, "step")
        final = float(d - c @ np.linalg.solve(A, b))
    elif native == "velocity":
        y = channel_time_response(sys, t, output, name, "impulse")
        final = 0.0
    else:
        raise ParameterError("a road-velocity step on a road-displacement model is a ramp; "
                             "use road='displacement'")
    return RoadResponse(t, y * amplitude, final * amplitude)


def settling_time(response: RoadResponse, fraction: float = 0.02) -> float:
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
        raise ParameterError("the response has not settled within the time vector; "
                             "lengthen t")
    return float(t[outside[-1] + 1])


def resonance_peaks(omega, H) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies and magnitudes (dB) of the local maxima of ``|H|``.

    Interior grid points only; the frequency unit is that of ``omega``.
    """
    omega = np.asarray(omega, dtype=float)
    mag = np.abs(np.asarray(H))
    k = np.nonzero((mag[1:-1] > mag[:-2]) & (mag[1:-1] >= mag[2:]))[0] + 1
    return omega[k], magnitude_db(mag[k])


def decade_band(frequencies) -> tuple[float, float]:
    """The smallest interval between powers of ten holding all ``frequencies``.

    ``(10**floor(log10 f_min), 10**ceil(log10 f_max))``; NaNs if there is none.
    """
    f = np.asarray(frequencies, dtype=float)
    if f.size == 0:
        return (math.nan, math.nan)
    lo, hi = np.log10(f.min()), np.log10(f.max())
    return (float(10.0 ** np.floor(lo)), float(10.0 ** np.ceil(hi)))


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


def _gain_block(D, inputs, outputs, name) -> ct.StateSpace:
    """A static gain ``y = D u`` as a state-space block for interconnection."""
    D = np.atleast_2d(np.asarray(D, dtype=float))
    return ct.ss(np.zeros((0, 0)), np.zeros((0, D.shape[1])), np.zeros((D.shape[0], 0)), D,
                 inputs=list(inputs), outputs=list(outputs), name=name)


# ============================================================================
# [44] passive, semi-active and smart suspension (section 5.1)
# ============================================================================

SUSPENSIONS_44 = ("passive", "semi-active", "smart")
_STATES_44 = ("travel", "zs_dot", "tyre_defl", "zu_dot")


def plant_44(p: SmartSuspensionParameters = TABLE_5_1, forces: Sequence[str] = ()) -> ct.StateSpace:
    """[44] quarter car in the states of eq. 5.3-5.6, with optional force inputs.

    ``x' = A0 x + L zr' + B f`` (eq. 5.7, 5.9, 5.12). Every force in
    ``forces`` acts upward on the sprung mass and downward on the unsprung
    mass (``B = [0, 1/ms, 0, -1/mu]``).

    Returns
    -------
    control.StateSpace
        Inputs ``zr_dot`` (m/s) and the forces (N); outputs the four states
        and ``rel_vel = x2 - x4`` (m/s), the damper velocity of eq. 5.8.
    """
    _check_type(p, SmartSuspensionParameters)
    forces = list(forces)
    absolute = _absolute_model(p.ms, p.mu, p.ks, p.bs, p.kt, p.bt, +1.0, "abs44")
    A, L, Bf = _relative_coordinates(absolute, _STATES_44)
    B = np.column_stack([L] + [Bf] * len(forces))
    C = np.vstack([np.eye(4), [0.0, 1.0, 0.0, -1.0]])
    return ct.ss(A, B, C, np.zeros((5, 1 + len(forces))), inputs=["zr_dot"] + forces,
                 outputs=list(_STATES_44) + ["rel_vel"], states=list(_STATES_44),
                 name="plant44")


def passive_44(p: SmartSuspensionParameters = TABLE_5_1) -> ct.StateSpace:
    """[44] passive suspension, eq. 5.7: input ``zr_dot``, outputs the states."""
    return plant_44(p)[list(_STATES_44), ["zr_dot"]]


def semi_active_44(p: SmartSuspensionParameters = TABLE_5_1,
                   v: float = REPRESENTATIVE_ELEMENTS.v) -> ct.StateSpace:
    """[44] semi-active suspension, eq. 5.8-5.9, with constant damping ``v`` (N s/m).

    The loop ``fs = -v (x2 - x4)`` is closed with :func:`control.interconnect`.
    Outputs the states and ``fs`` (N).
    """
    v = VariableElements(v=v, v1=0.0, v2=0.0).v
    plant = plant_44(p, ["fs"])
    gain = _gain_block([[-v]], ["rel_vel"], ["fs"], "semi_active_law")
    return ct.interconnect([plant, gain], inplist=["zr_dot"], inputs=["zr_dot"],
                           outlist=list(_STATES_44) + ["fs"],
                           outputs=list(_STATES_44) + ["fs"], name="semi_active44")


def smart_44(p: SmartSuspensionParameters = TABLE_5_1, v1: float = REPRESENTATIVE_ELEMENTS.v1,
             v2: float = REPRESENTATIVE_ELEMENTS.v2) -> ct.StateSpace:
    """[44] smart suspension, eq. 5.10-5.12, with constant ``v1`` (N s/m), ``v2`` (N/m).

    The loops ``u1 = -v1 (x2 - x4)`` and ``u2 = -v2 x1`` are closed with
    :func:`control.interconnect`. Outputs the states, ``u1`` and ``u2`` (N).
    """
    e = VariableElements(v=0.0, v1=v1, v2=v2)
    plant = plant_44(p, ["u1", "u2"])
    gain = _gain_block([[-e.v1, 0.0], [0.0, -e.v2]], ["rel_vel", "travel"], ["u1", "u2"],
                       "smart_law")
    return ct.interconnect([plant, gain], inplist=["zr_dot"], inputs=["zr_dot"],
                           outlist=list(_STATES_44) + ["u1", "u2"],
                           outputs=list(_STATES_44) + ["u1", "u2"], name="smart44")


def suspension_44(kind: str, p: SmartSuspensionParameters = TABLE_5_1,
                  elements: VariableElements = REPRESENTATIVE_ELEMENTS) -> ct.StateSpace:
    """One of :data:`SUSPENSIONS_44` by name.

    Raises
    ------
    ParameterError
        For an unknown ``kind`` (the message lists the valid names).
    """
    _check_type(elements, VariableElements)
    if kind == "passive":
        return passive_44(p)
    if kind == "semi-active":
        return semi_active_44(p, elements.v)
    if kind == "smart":
        return smart_44(p, elements.v1, elements.v2)
    raise ParameterError(f"kind must be one of {SUSPENSIONS_44}; got {kind!r}")


def state_matrix_grid_44(p: SmartSuspensionParameters, damping, stiffness) -> np.ndarray:
    """Closed-loop ``A`` of [44] for every extra damping and stiffness value.

    ``A(v1, v2) = A0 + v1 B dA_v + v2 B dA_k`` is affine in the element
    values; the derivatives are taken from the interconnected smart model,
    so the semi-active model is the row ``stiffness = 0``.

    Returns
    -------
    ndarray, shape (len(damping), len(stiffness), 4, 4)
    """
    damping = np.atleast_1d(np.asarray(damping, dtype=float))
    stiffness = np.atleast_1d(np.asarray(stiffness, dtype=float))
    for name, values in (("damping", damping), ("stiffness", stiffness)):
        if not np.all(np.isfinite(values)) or np.any(values < 0):
            raise ParameterError(f"{name} values must be finite and >= 0")
    A0 = smart_44(p, 0.0, 0.0).A
    dAv = smart_44(p, 1.0, 0.0).A - A0
    dAk = smart_44(p, 0.0, 1.0).A - A0
    return (A0[None, None] + damping[:, None, None, None] * dAv
            + stiffness[None, :, None, None] * dAk)


def sweep_44(p: SmartSuspensionParameters, damping, stiffness, omega=None) -> dict:
    """Resonance and settling figures of [44] over a grid of ``v1`` and ``v2``.

    The frequency response ``x1 / zr'`` is computed for all grid points at once
    from the eigen-decomposition of the stacked state matrices (partial
    fractions); the settling time is the slowest-pole estimate ``4 /
    sigma_min`` (2 % envelope).

    Returns
    -------
    dict
        ``"peak_db"`` (largest ``|x1/zr'|``, dB re 1 m/(m/s)), ``"peak_hz"``
        (its frequency, Hz), ``"settling_s"`` (s), each of shape
        ``(len(damping), len(stiffness))``, and ``"damping"``,
        ``"stiffness"``.
    """
    omega = log_grid(0.5, 500.0, 400) if omega is None else np.asarray(omega, dtype=float)
    A = state_matrix_grid_44(p, damping, stiffness)
    L = passive_44(p).B[:, 0]
    lam, V = np.linalg.eig(A)
    # H(s) = e1' V diag(1 / (s - lam)) V^-1 L, for every grid point at once
    rhs = np.broadcast_to(L[:, None], A.shape[:-1] + (1,))
    residues = V[..., 0, :] * np.linalg.solve(V, rhs)[..., 0]
    s = 1j * omega
    H = np.abs(np.sum(residues[..., None, :] / (s[:, None] - lam[..., None, :]), axis=-1))
    k = np.argmax(H, axis=-1)
    sigma = -np.max(lam.real, axis=-1)
    return {"damping": np.atleast_1d(damping), "stiffness": np.atleast_1d(stiffness),
            "peak_db": magnitude_db(np.max(H, axis=-1)),
            "peak_hz": omega[k] / (2.0 * math.pi), "settling_s": 4.0 / sigma}


# ============================================================================
# [45] active suspension with LQR (section 5.2)
# ============================================================================

_STATES_45 = ("zs_dot", "zs", "zu_dot", "zu")
_OUTPUTS_45 = _STATES_45 + ("travel", "tyre_defl", "zs_ddot")


def plant_45(p: LQRSuspensionParameters = TABLE_5_2) -> ct.StateSpace:
    """[45] active quarter car, eq. 5.13-5.17, derived from ``M``, ``C``, ``K``.

    States ``(Zs', Zs, Zu', Zu)``; inputs ``Fu`` (N, acting ``-Fu`` on the
    sprung and ``+Fu`` on the unsprung mass, eq. 5.15-5.16) and ``zt`` (road
    displacement, m). Outputs the states, ``travel = Zs - Zu``,
    ``tyre_defl = Zu - Zt`` and ``zs_ddot`` (m/s^2).
    """
    _check_type(p, LQRSuspensionParameters)
    absolute = _absolute_model(p.ms, p.mu, p.ks, p.cst, p.kt, 0.0, -1.0, "abs45")
    # inputs (zr, zr_dot, f) -> (Fu, zt); the tyre has no damper, so zr_dot drops out
    sys = ct.ss(absolute.A, absolute.B[:, [2, 0]], np.eye(4), np.zeros((4, 2)))
    # reorder (zs, zs', zu, zu') -> (zs', zs, zu', zu): z = T x
    T = np.eye(4)[[1, 0, 3, 2]]
    sys = ct.similarity_transform(sys, T)
    A, B = sys.A, sys.B
    idx = {n: i for i, n in enumerate(_STATES_45)}
    C_travel = np.eye(4)[idx["zs"]] - np.eye(4)[idx["zu"]]
    C = np.vstack([np.eye(4), C_travel, np.eye(4)[idx["zu"]], A[idx["zs_dot"]]])
    D = np.zeros((7, 2))
    D[5, 1] = -1.0                       # tyre_defl = zu - zt
    D[6] = B[idx["zs_dot"]]              # zs'' has the direct force term
    return ct.ss(A, B, C, D, inputs=["Fu", "zt"], outputs=list(_OUTPUTS_45),
                 states=list(_STATES_45), name="plant45")


def passive_45(p: LQRSuspensionParameters = TABLE_5_2) -> ct.StateSpace:
    """[45] with ``Fu = 0``: the plant of eq. 5.17 driven by the road alone.

    This is what the thesis's "state-space approach" simulates (no
    controller; "only one feedback loop, A").
    """
    return plant_45(p)[list(_OUTPUTS_45), ["zt"]]


@dataclasses.dataclass(frozen=True)
class LQRDesign:
    """An LQR design: ``u = -K x`` minimising ``int x'Qx + u'Ru + 2x'Nu dt``.

    Attributes
    ----------
    name : str
    Q, R, N : ndarray
        Weights (``N`` the cross weight).
    K : ndarray
        Gain, shape (1, 4).
    S : ndarray
        Riccati solution.
    poles : ndarray
        Closed-loop eigenvalues ``eig(A - B K)``.
    """

    name: str
    Q: np.ndarray
    R: np.ndarray
    N: np.ndarray
    K: np.ndarray
    S: np.ndarray
    poles: np.ndarray


def lqr_design_45(weights: str | LQRWeights = "C",
                  p: LQRSuspensionParameters = TABLE_5_2) -> LQRDesign:
    """LQR A-E of section 5.2.2 (or any :class:`LQRWeights`), via :func:`control.lqr`.

    Raises
    ------
    KeyError
        For an unknown weighting name (the message lists A-E).
    """
    if isinstance(weights, str):
        name, weights = weights, LQR_WEIGHTS[weights]
    else:
        _check_type(weights, LQRWeights)
        name = "custom"
    plant = plant_45(p)
    B = plant.B[:, [0]]
    # scipy's solver: slycot's (python-control's default) leaves a relative
    # Riccati residual of ~1e-4 on these badly scaled weights (1e8..1e9 against 1)
    K, S, E = ct.lqr(plant.A, B, weights.Q, weights.R, method="scipy")
    return LQRDesign(name, weights.Q, weights.R, np.zeros((4, 1)), np.asarray(K),
                     np.asarray(S), np.asarray(E))


def closed_loop_45(design: LQRDesign | str = "C",
                   p: LQRSuspensionParameters = TABLE_5_2) -> ct.StateSpace:
    """[45] closed loop ``Fu = -K x`` built with :func:`control.interconnect`.

    Input ``zt`` (m); outputs those of :func:`plant_45` and ``Fu`` (N).
    """
    if isinstance(design, str):
        design = lqr_design_45(design, p)
    plant = plant_45(p)
    law = _gain_block(-design.K, _STATES_45, ["Fu"], f"lqr_{design.name}")
    outs = list(_OUTPUTS_45) + ["Fu"]
    return ct.interconnect([plant, law], inplist=["zt"], inputs=["zt"], outlist=outs,
                           outputs=outs, name=f"lqr45_{design.name}")


# ============================================================================
# [46] Turkay & Akcay (section 5.3)
# ============================================================================

_STATES_46 = ("travel", "tyre_defl", "zs_dot", "zu_dot")
_OUTPUTS_46 = ("zs_ddot", "travel", "tyre_defl", "zs_dot", "zu_dot")


def plant_46(p: TurkayAkcayParameters = TABLE_5_3) -> ct.StateSpace:
    """[46] quarter car, eq. 5.18-5.23, derived from ``M``, ``C``, ``K``.

    States ``(x1 - x2, x2 - w, x1', x2')``; inputs ``w_dot`` (road velocity,
    m/s; eq. 5.21's ``B1``) and ``u`` (force, N, acting ``-u`` on the sprung
    mass; ``B2``). Outputs ``zs_ddot`` and ``travel`` (eq. 5.22-5.23), then
    ``tyre_defl``, ``zs_dot``, ``zu_dot``.
    """
    _check_type(p, TurkayAkcayParameters)
    absolute = _absolute_model(p.ms, p.mu, p.ks, p.cs, p.kt, p.ct, -1.0, "abs46")
    A, Bw, Bu = _relative_coordinates(absolute, _STATES_46)
    B = np.column_stack([Bw, Bu])
    C = np.vstack([A[2], np.eye(4)])
    D = np.zeros((5, 2))
    D[0] = B[2]
    return ct.ss(A, B, C, D, inputs=["w_dot", "u"], outputs=list(_OUTPUTS_46),
                 states=list(_STATES_46), name="plant46")


def passive_46(p: TurkayAkcayParameters = TABLE_5_3) -> ct.StateSpace:
    """[46] with ``u = 0``: input ``w_dot``, outputs as :func:`plant_46`."""
    return plant_46(p)[list(_OUTPUTS_46), ["w_dot"]]


@dataclasses.dataclass(frozen=True)
class H2Design(LQRDesign):
    """An H2 (LQR with cross weight) design for [46]; see :class:`H2Weights`."""


def h2_design_46(weights: H2Weights = DEFAULT_H2_WEIGHTS,
                 p: TurkayAkcayParameters = TABLE_5_3) -> H2Design:
    """Full-state H2 design for [46]: :func:`control.lqr` with ``N``.

    Performance output ``z = (zs'', sqrt(rho_travel) travel, sqrt(rho_tyre)
    tyre_defl) = Cz x + Dz u``; ``Q = Cz'Cz``, ``R = Dz'Dz``, ``N = Cz'Dz``.
    """
    _check_type(weights, H2Weights)
    plant = plant_46(p)
    rows = [0, 1, 2]
    Wz = np.diag([1.0, math.sqrt(weights.rho_travel), math.sqrt(weights.rho_tyre)])
    Cz = Wz @ plant.C[rows]
    Dz = Wz @ plant.D[rows][:, [1]]
    Q, R, N = Cz.T @ Cz, Dz.T @ Dz, Cz.T @ Dz
    K, S, E = ct.lqr(plant.A, plant.B[:, [1]], Q, R, N, method="scipy")
    return H2Design("H2", Q, R, N, np.asarray(K), np.asarray(S), np.asarray(E))


def closed_loop_46(design: H2Design | None = None,
                   p: TurkayAkcayParameters = TABLE_5_3) -> ct.StateSpace:
    """[46] closed loop ``u = -K x`` built with :func:`control.interconnect`."""
    design = h2_design_46(DEFAULT_H2_WEIGHTS, p) if design is None else design
    plant = plant_46(p)
    law = _gain_block(-design.K, _STATES_46, ["u"], "h2_law")
    outs = list(_OUTPUTS_46) + ["u"]
    return ct.interconnect([plant, law], inplist=["w_dot"], inputs=["w_dot"], outlist=outs,
                           outputs=outs, name="h2_46")


def invariant_frequencies_46(p: TurkayAkcayParameters = TABLE_5_3) -> dict[str, float]:
    """Frequencies (rad/s) where no suspension force changes the response.

    With ``ct = 0``: the travel and tyre deflection are fixed at
    ``sqrt(kt / (ms + mu))`` and the sprung acceleration at the wheel-hop
    frequency ``sqrt(kt / mu)`` (zeros of the force-to-output transfer
    functions on the imaginary axis). Tyre damping moves these zeros off the
    axis, which is the constraint [46] says it removes.
    """
    _check_type(p, TurkayAkcayParameters)
    return {"travel": math.sqrt(p.kt / (p.ms + p.mu)), "zs_ddot": math.sqrt(p.kt / p.mu)}


# ============================================================================
# Symbolic derivation and the audit of the printed matrices
# ============================================================================


def _sym():
    import sympy as sp
    names = "m_s m_u k_s k_t b_s b_t c_st c_s c_t"
    syms = dict(zip(names.split(), sp.symbols(names, positive=True)))
    syms.update(zip(("v", "v1", "v2"), sp.symbols("v v_1 v_2", nonnegative=True)))
    syms.update(zip(("x1", "x2", "x3", "x4"), sp.symbols("x_1:5", real=True)))
    return sp, syms


def _state_equations(sp, eoms, accelerations, subs, rates):
    """Solve the EOM for the accelerations and write the state derivatives.

    Parameters
    ----------
    eoms : list of sympy expressions, each ``= 0`` (Newton's second law)
    accelerations : the acceleration symbols to solve for
    subs : dict
        Absolute positions and velocities in terms of the states and inputs.
    rates : list
        The state derivatives in absolute terms (accelerations, velocity
        differences).

    Returns
    -------
    xdot : sympy.Matrix
        The state derivatives in the states and inputs (linear).
    accel : dict
        The solved accelerations, in absolute terms.
    """
    accel = sp.solve(eoms, accelerations, dict=True)[0]
    xdot = sp.Matrix([sp.expand(sp.sympify(r).subs(accel).subs(subs)) for r in rates])
    return xdot, accel


def _derive_44(kind: str) -> dict:
    sp, s = _sym()
    zs, zu, zr, vs, vu, vr, a_s, a_u, f1, f2 = sp.symbols(
        "z_s z_u z_r zdot_s zdot_u zdot_r zddot_s zddot_u f_1 f_2", real=True)
    ms, mu, ks, kt, bs, bt = (s[n] for n in ("m_s", "m_u", "k_s", "k_t", "b_s", "b_t"))
    x1, x2, x3, x4 = (s[n] for n in ("x1", "x2", "x3", "x4"))
    force = f1 + f2                                 # control forces up on m_s, down on m_u
    eoms = [ms * a_s + bs * (vs - vu) + ks * (zs - zu) - force,                        # (5.1)
            mu * a_u + bt * (vu - vr) + kt * (zu - zr) - bs * (vs - vu) - ks * (zs - zu)
            + force]                                                                 # (5.2)
    subs = {zs: x1 + x3 + zr, zu: x3 + zr, vs: x2, vu: x4}
    rates = [vs - vu, a_s, vu - vr, a_u]            # (5.3)-(5.6) differentiated
    xdot, _ = _state_equations(sp, eoms, [a_s, a_u], subs, rates)
    if xdot.has(zr):  # pragma: no cover - a derivation bug
        raise RuntimeError("road displacement did not cancel")
    X = sp.Matrix([x1, x2, x3, x4])
    out = {"A0": xdot.subs({f1: 0, f2: 0, vr: 0}).jacobian(X),
           "L": xdot.jacobian([vr])}
    if kind == "semi-active":
        out["B"] = xdot.jacobian([f1])
        closed = xdot.subs({f1: -s["v"] * (x2 - x4), f2: 0})                         # (5.8)
        out["Phi"] = closed.jacobian([s["v"]])
    elif kind == "smart":
        out["B"] = xdot.jacobian([f1, f2])
    return out


def _derive_45() -> dict:
    sp, s = _sym()
    Zs, Zu, Zt, Vs, Vu, As, Au, Fu = sp.symbols(
        "Z_s Z_u Z_t Zdot_s Zdot_u Zddot_s Zddot_u F_u", real=True)
    ms, mu, ks, kt, cst = (s[n] for n in ("m_s", "m_u", "k_s", "k_t", "c_st"))
    Fsc = ks * (Zs - Zu) + cst * (Vs - Vu)                                            # (5.14)
    Ft = kt * (Zu - Zt)                                                               # (5.13)
    eoms = [ms * As + Fsc + Fu,                                                       # (5.15)
            mu * Au - Fsc - Fu + Ft]                                                  # (5.16)
    # states (Zs', Zs, Zu', Zu) = (x1, x2, x3, x4), the ordering of the printed A
    subs = dict(zip([Vs, Zs, Vu, Zu], [s["x1"], s["x2"], s["x3"], s["x4"]]))
    xdot, _ = _state_equations(sp, eoms, [As, Au], subs, [As, Vs, Au, Vu])
    X = sp.Matrix([s["x1"], s["x2"], s["x3"], s["x4"]])
    return {"A": xdot.jacobian(X), "B1": xdot.jacobian([Fu]), "B2": xdot.jacobian([Zt])}


def _derive_46() -> dict:
    sp, s = _sym()
    z1, z2, w, v1, v2, wd, a1, a2, u = sp.symbols(
        "x_s x_u w xdot_s xdot_u wdot xddot_s xddot_u u", real=True)
    ms, mu, ks, kt, cs, ct_ = (s[n] for n in ("m_s", "m_u", "k_s", "k_t", "c_s", "c_t"))
    x1, x2, x3, x4 = (s[n] for n in ("x1", "x2", "x3", "x4"))
    eoms = [ms * a1 + ks * (z1 - z2) + cs * (v1 - v2) + u,                            # (5.18)
            mu * a2 - ks * (z1 - z2) - cs * (v1 - v2) - u + kt * (z2 - w)
            + ct_ * (v2 - wd)]                                                        # (5.19)
    subs = {z1: x1 + x2 + w, z2: x2 + w, v1: x3, v2: x4}
    rates = [v1 - v2, v2 - wd, a1, a2]
    xdot, sol = _state_equations(sp, eoms, [a1, a2], subs, rates)
    if xdot.has(w):  # pragma: no cover - a derivation bug
        raise RuntimeError("road displacement did not cancel")
    X = sp.Matrix([x1, x2, x3, x4])
    y = sp.Matrix([sp.expand(sol[a1].subs(subs)), x1])                               # (5.22)
    return {"A": xdot.jacobian(X), "B1": xdot.jacobian([wd]), "B2": xdot.jacobian([u]),
            "C": y.jacobian(X), "D": y.jacobian([u])}


_MODELS = ("[44] passive", "[44] semi-active", "[44] smart", "[45]", "[46]")


def derived_matrices(model: str) -> dict:
    """State-space matrices derived with sympy from the equations of motion.

    The derivation runs once per model (memoised; the matrices are immutable).

    Parameters
    ----------
    model : {"[44] passive", "[44] semi-active", "[44] smart", "[45]", "[46]"}

    Returns
    -------
    dict of str to sympy.Matrix
        Named as the thesis names them (``A0``, ``L``, ``B``, ``Phi``; ``A``,
        ``B1``, ``B2``, ``C``, ``D``), in the thesis's state ordering.
    """
    if model not in _MODELS:
        raise ParameterError(f"model must be one of {_MODELS}; got {model!r}")
    return dict(_derived_cached(model))


@functools.lru_cache(maxsize=None)
def _derived_cached(model: str) -> tuple:
    import sympy as sp
    if model.startswith("[44]"):
        out = _derive_44(model.split()[1])
    else:
        out = _derive_45() if model == "[45]" else _derive_46()
    return tuple((k, sp.ImmutableMatrix(v)) for k, v in out.items())


def printed_matrices(model: str) -> dict:
    """The matrices as printed in Chapter V, transcribed (the only typed part)."""
    if model not in _MODELS:
        raise ParameterError(f"model must be one of {_MODELS}; got {model!r}")
    sp, s = _sym()
    M = sp.Matrix
    x2, x4 = s["x2"], s["x4"]
    if model.startswith("[44]"):
        ms, mu, ks, kt, bs, bt = (s[n] for n in ("m_s", "m_u", "k_s", "k_t", "b_s", "b_t"))
        A0 = M([[0, 1, 0, -1], [-ks / ms, -bs / ms, 0, bs / ms], [0, 0, 0, 1],
                [ks / mu, bs / mu, -kt / mu, -bt / mu - bs / mu]])
        B = M([0, 1 / ms, 0, -1 / mu])
        if model == "[44] passive":                                            # eq. 5.7
            return {"A0": A0, "L": M([0, 0, 1, bt / mu])}
        if model == "[44] semi-active":                                        # eq. 5.9
            return {"A0": A0, "B": B, "L": M([0, 0, -1, bt / mu]), "Phi": -B * (x2 - x4)}
        return {"A0": A0, "B": M([[0, 0], [1 / ms, 1 / ms], [0, 0], [-1 / mu, -1 / mu]]),
                "L": M([0, 0, 1, bt / mu])}                                    # eq. 5.12
    if model == "[45]":                                                        # eq. 5.17
        ms, mu, ks, kt, c = (s[n] for n in ("m_s", "m_u", "k_s", "k_t", "c_st"))
        return {"A": M([[-c / mu, -ks / ms, c / ms, ks / ms], [1, 0, 0, 0],
                        [c / mu, ks / mu, -c / mu, -(ks + kt) / mu], [0, 0, 1, 0]]),
                "B1": M([-1 / ms, 0, 1 / mu, 0]), "B2": M([0, 0, kt / mu, 0])}
    ms, mu, ks, kt, cs, ct_ = (s[n] for n in ("m_s", "m_u", "k_s", "k_t", "c_s", "c_t"))
    return {"A": M([[0, 0, 1, -1], [0, 0, 0, 1], [-ks / ms, 0, -cs / ms, cs / ms],       # 5.20
                    [ks / mu, -kt / mu, cs / mu, -(cs + ct_) / mu]]),
            "B1": M([0, -1, 0, ct_ / mu]), "B2": M([0, 0, -1 / ms, 1 / mu]),        # 5.21
            "C": M([[-ks / ms, 0, -cs / ms, cs / ms], [1, 0, 0, 0]]),               # 5.22
            "D": M([-1 / ms, 0])}                                                   # 5.23


def numeric_matrix(matrix, p, **extra) -> np.ndarray:
    """Evaluate a sympy matrix of this module at the values of a parameter table.

    Parameters
    ----------
    matrix : sympy.Matrix
        From :func:`derived_matrices` or :func:`printed_matrices`.
    p : SmartSuspensionParameters, LQRSuspensionParameters or TurkayAkcayParameters
    **extra
        Values for the other symbols (``v``, ``v1``, ``v2``, ``x1``...).
    """
    sp, s = _sym()
    values = {s[f"{name[0]}_{name[1:]}"]: getattr(p, name)
              for name in ("ms", "mu", "ks", "kt", "bs", "bt", "cst", "cs", "ct")
              if hasattr(p, name)}
    values.update({s[k]: v for k, v in extra.items()})
    out = sp.Matrix(matrix).subs(values)
    if out.free_symbols:
        raise ParameterError(f"no value for {sorted(map(str, out.free_symbols))}")
    return np.array(out.tolist(), dtype=float)


def printed_state_space(model: str, p=None) -> ct.StateSpace:
    """The model built from the matrices *as printed* (for showing what an erratum does).

    Parameters
    ----------
    model : {"[44] passive", "[45]"}
        Eq. 5.7 (input ``zr_dot``, outputs the states) or eq. 5.17 (inputs
        ``Fu``, ``zt``; outputs the states and ``travel``).
    """
    printed = printed_matrices(model)
    if model == "[44] passive":
        p = TABLE_5_1 if p is None else p
        return ct.ss(numeric_matrix(printed["A0"], p), numeric_matrix(printed["L"], p),
                     np.eye(4), np.zeros((4, 1)), inputs=["zr_dot"],
                     outputs=list(_STATES_44), states=list(_STATES_44), name="printed44")
    if model == "[45]":
        p = TABLE_5_2 if p is None else p
        B = np.hstack([numeric_matrix(printed["B1"], p), numeric_matrix(printed["B2"], p)])
        C = np.vstack([np.eye(4), [0.0, 1.0, 0.0, -1.0]])
        return ct.ss(numeric_matrix(printed["A"], p), B, C, np.zeros((5, 2)),
                     inputs=["Fu", "zt"], outputs=list(_STATES_45) + ["travel"],
                     states=list(_STATES_45), name="printed45")
    raise ParameterError(f"model must be '[44] passive' or '[45]'; got {model!r}")


def steady_state(sys: ct.StateSpace, input_: str) -> dict[str, float]:
    """Steady-state value of every output for a unit step of ``input_``
    (``D - C A^-1 B``; needs an invertible ``A``)."""
    j = sys.input_index[input_]
    g = sys.D[:, j] - sys.C @ np.linalg.solve(sys.A, sys.B[:, j])
    return {name: float(g[i]) for i, name in enumerate(sys.output_labels)}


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


@dataclasses.dataclass(frozen=True)
class PrintedMatrix:
    """One printed Chapter V matrix with its derived counterpart."""

    location: str
    model: str
    name: str

    def printed(self):
        """The printed matrix (sympy)."""
        return printed_matrices(self.model)[self.name]

    def derived(self):
        """The matrix derived from the equations of motion (sympy)."""
        return derived_matrices(self.model)[self.name]

    def agrees(self) -> bool:
        """True if printed and derived are the same matrix.

        Entries are rational functions of the symbols, so ``cancel`` of the
        difference decides equality exactly (faster than ``simplify``, which
        :meth:`lg_avc.errata.Erratum.holds` uses; the tests check both agree).
        """
        import sympy as sp
        printed, derived = sp.Matrix(self.printed()), sp.Matrix(self.derived())
        if printed.shape != derived.shape:
            return False
        return all(sp.cancel(x) == 0 for x in printed - derived)


#: Every matrix Chapter V prints, in thesis order.
MATRIX_AUDIT: tuple[PrintedMatrix, ...] = (
    PrintedMatrix("Eq. 5.7", "[44] passive", "A0"),
    PrintedMatrix("Eq. 5.7", "[44] passive", "L"),
    PrintedMatrix("Eq. 5.9", "[44] semi-active", "A0"),
    PrintedMatrix("Eq. 5.9", "[44] semi-active", "B"),
    PrintedMatrix("Eq. 5.9", "[44] semi-active", "L"),
    PrintedMatrix("Eq. 5.9", "[44] semi-active", "Phi"),
    PrintedMatrix("Eq. 5.12", "[44] smart", "A0"),
    PrintedMatrix("Eq. 5.12", "[44] smart", "B"),
    PrintedMatrix("Eq. 5.12", "[44] smart", "L"),
    PrintedMatrix("Eq. 5.17", "[45]", "A"),
    PrintedMatrix("Eq. 5.17", "[45]", "B1"),
    PrintedMatrix("Eq. 5.17", "[45]", "B2"),
    PrintedMatrix("Eq. 5.20", "[46]", "A"),
    PrintedMatrix("Eq. 5.21", "[46]", "B1"),
    PrintedMatrix("Eq. 5.21", "[46]", "B2"),
    PrintedMatrix("Eq. 5.22", "[46]", "C"),
    PrintedMatrix("Eq. 5.23", "[46]", "D"),
)


def _audit_entry(location: str, name: str) -> PrintedMatrix:
    for entry in MATRIX_AUDIT:
        if entry.location == location and entry.name == name:
            return entry
    raise KeyError((location, name))  # pragma: no cover


def _riccati_printed():
    import sympy as sp
    P, B, R = sp.MatrixSymbol("P", 4, 4), sp.MatrixSymbol("B", 4, 1), sp.MatrixSymbol("R", 1, 1)
    return sp.Matrix(P * B * R.I)


def _riccati_derived():
    import sympy as sp
    P, B, R = sp.MatrixSymbol("P", 4, 4), sp.MatrixSymbol("B", 4, 1), sp.MatrixSymbol("R", 1, 1)
    return sp.Matrix(P * B * R.I * B.T * P)


#: Chapter V (and Appendix E) printed matrices that differ from the derived ones.
ERRATA: tuple[Erratum, ...] = (
    Erratum(
        id="eq5_7_passive_road_input",
        location="Eq. 5.7", chapter="V",
        title="Passive [44] model: the road-velocity column L has +1 in the tyre-deflection row",
        printed=_audit_entry("Eq. 5.7", "L").printed,
        derived=_audit_entry("Eq. 5.7", "L").derived,
        check="x3 = zu - zr (eq. 5.5) gives x3' = x4 - zr', so L3 = -1 (sympy, from eq. 5.1-5.2); "
              "eq. 5.9 prints -1 for the same model",
        consequence="With the printed L a constant road velocity leaves a permanent tyre "
                    "deflection 2 bt/kt per m/s instead of none, and the suspension-deflection "
                    "response changes sign; the derived L is used",
        impact="figure",
    ),
    Erratum(
        id="eq5_12_smart_road_input",
        location="Eq. 5.12", chapter="V",
        title="Smart [44] model: the same sign error in L as eq. 5.7",
        printed=_audit_entry("Eq. 5.12", "L").printed,
        derived=_audit_entry("Eq. 5.12", "L").derived,
        check="as for eq. 5.7: x3' = x4 - zr' (sympy)",
        consequence="as for eq. 5.7; the derived L is used",
        impact="figure",
    ),
    Erratum(
        id="eq5_17_sprung_damping_entry",
        location="Eq. 5.17", chapter="V",
        title="[45] state matrix: entry (1,1) printed -c_st/m_u instead of -c_st/m_s",
        printed=_audit_entry("Eq. 5.17", "A").printed,
        derived=_audit_entry("Eq. 5.17", "A").derived,
        check="eq. 5.15 divided by m_s, states (Zs', Zs, Zu', Zu) as implied by rows 2 and 4 "
              "(sympy)",
        consequence="The printed entry makes the sprung mass's own damping m_s/m_u times too "
                    "large and breaks the action-reaction symmetry of the damper; the derived "
                    "A is used for the LQR designs (Figure 5.13 draws both)",
        impact="figure",
    ),
    Erratum(
        id="appE_riccati_quadratic_term",
        location="Appendix E", chapter="Appendix E",
        title="Algebraic Riccati equation printed with P B R^-1 instead of P B R^-1 B' P",
        printed=_riccati_printed,
        derived=_riccati_derived,
        check="the ARE of the LQR problem (Appendix E's own gain K = R^-1 B' P); the printed "
              "term is n x r, not n x n",
        consequence="None on the results (control.lqr solves the correct equation; the "
                    "residual is checked in the tests)",
        impact="none",
    ),
)


# ============================================================================
# Chapter V claims: computed quantities and ledger reproducers
# ============================================================================

#: Frequency grid for the claim computations, rad/s (0.01-10^4 rad/s, 2000/decade).
CLAIM_GRID = log_grid(1e-2, 1e4, 2000)

#: Time grid for the settling and range computations, s.
_CLAIM_T = np.linspace(0.0, 20.0, 10001)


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


def settling_ratio_44(numerator: dict, denominator: dict) -> float:
    """Ratio of 2 % settling times of the [44] passive suspension deflection.

    Each argument is ``{"road": "velocity"|"displacement", **parameter
    changes}``, a unit road step of that kind.
    """
    def t_s(spec):
        spec = dict(spec)
        road = spec.pop("road")
        sys = passive_44(TABLE_5_1.replace(**spec))
        return settling_time(road_step_response(sys, _CLAIM_T, "travel", road))
    return t_s(numerator) / t_s(denominator)


def step_range_45(design: str | None = None, output: str = "travel",
                  amplitude: float = 1.0) -> tuple[float, float]:
    """Minimum and maximum of an output of [45] under a road-displacement step.

    ``design=None`` is the plant alone (``Fu = 0``); otherwise an LQR name.
    """
    sys = passive_45() if design is None else closed_loop_45(design)
    r = road_step_response(sys, _CLAIM_T[:2501], output, "displacement", amplitude)
    return float(np.min(r.y)), float(np.max(r.y))


def resonance_45(design: str | None = "C", output: str = "travel") -> float:
    """Frequency (rad/s) of the highest resonance peak of ``output / zt`` of [45]."""
    sys = passive_45() if design is None else closed_loop_45(design)
    H = road_frequency_response(sys, CLAIM_GRID, output, "displacement")
    w, mag = resonance_peaks(CLAIM_GRID, H)
    return float(w[np.argmax(mag)])


def _band_reproducer(model: str, edge: int, default: dict, hypotheses: Sequence[tuple[str, dict]],
                     note: str = "") -> Callable:
    def reproduce(pv) -> Reproduction:
        value = claim_band(model, **default)[edge]
        explanations = tuple(Explanation(reason, claim_band(spec.get("model", model),
                                                            **{k: v for k, v in spec.items()
                                                               if k != "model"})[edge])
                             for reason, spec in hypotheses)
        return Reproduction(value, 1e-6 * abs(pv.value), explanations, note)
    return reproduce


_BAND_NOTE = ("band = smallest interval between powers of ten holding every resonance peak "
              "of |travel / road input|")

_44_STATE_SPACE_HYPOTHESES = (
    ("the thesis's rad/s axis (MATLAB bode) read as Hz", {"unit": "rad/s"}),
    ("rad/s read as Hz, road displacement instead of road velocity as input",
     {"unit": "rad/s", "road": "displacement"}),
    ("unsprung mass 36 kg instead of the printed 360 kg", {"mu": 36.0}),
    ("unsprung mass 36 kg and rad/s read as Hz", {"mu": 36.0, "unit": "rad/s"}),
)

_46_PAPER_HYPOTHESES = (
    ("the paper's curves are active: full-state H2 stand-in, ct = 0",
     {"model": "[46] active", "ct": 0.0}),
    ("passive without tyre damping (ct = 0), the paper's Figure 4 setting", {"ct": 0.0}),
    ("road displacement instead of road velocity as input", {"road": "displacement"}),
)


def _reproduce_settling(pv) -> Reproduction:
    value = settling_ratio_44({"road": "displacement"}, {"road": "velocity"})
    explanations = (
        Explanation("paper with unsprung mass 36 kg, thesis with the printed 360 kg "
                    "(same road-velocity step)",
                    settling_ratio_44({"road": "velocity", "mu": 36.0}, {"road": "velocity"})),
        Explanation("paper 36 kg with a road-displacement step, thesis 360 kg with a "
                    "road-velocity step",
                    settling_ratio_44({"road": "displacement", "mu": 36.0},
                                      {"road": "velocity"})),
    )
    return Reproduction(value, 2.0, explanations,
                        "the paper's settling time is not printed and its optimal control law "
                        "is not given; computed: passive suspension under a road-displacement "
                        "step over a road-velocity step (settling time is set by the slowest "
                        "pole, whatever the input)")


def _reproduce_resonance_45(pv) -> Reproduction:
    value = resonance_45("C")
    return Reproduction(value, pv.value * (1.0 - 10.0 ** -0.5), (),
                        "LQR C, |travel / road displacement|; '≈ 10e2' read as an order of "
                        "magnitude (accepted down to half a decade below 100 rad/s)")


def _reproduce_range_45(edge: int) -> Callable:
    def reproduce(pv) -> Reproduction:
        value = step_range_45(None)[edge]
        lqr_c = step_range_45("C")[edge]
        return Reproduction(value, 0.25, (Explanation("LQR C closed loop", lqr_c),),
                            "eq. 5.17 with Fu = 0 (the thesis's 'state-space approach'), "
                            "suspension travel for a 1 m road step; tolerance = half the 0.5 "
                            "tick spacing implied by the printed range")
    return reproduce


REPRODUCERS: dict[str, Callable] = {
    "section_5_1_5.[44].settling_time_ratio": _reproduce_settling,
    "section_5_1_5.[44].paper_resonance_band_low":
        _band_reproducer("[44] passive", 0, {}, (), _BAND_NOTE + "; Hz, road velocity"),
    "section_5_1_5.[44].paper_resonance_band_high":
        _band_reproducer("[44] passive", 1, {}, (), _BAND_NOTE + "; Hz, road velocity"),
    "section_5_1_5.[44].state_space_resonance_band_low":
        _band_reproducer("[44] passive", 0, {}, _44_STATE_SPACE_HYPOTHESES, _BAND_NOTE),
    "section_5_1_5.[44].state_space_resonance_band_high":
        _band_reproducer("[44] passive", 1, {}, _44_STATE_SPACE_HYPOTHESES, _BAND_NOTE),
    "section_5_2_2.[45].resonance_frequency": _reproduce_resonance_45,
    "section_5_2_2.[45].displacement_min": _reproduce_range_45(0),
    "section_5_2_2.[45].displacement_max": _reproduce_range_45(1),
    "section_5_3_1.[46].paper_resonance_band_low":
        _band_reproducer("[46] passive", 0, {}, _46_PAPER_HYPOTHESES, _BAND_NOTE),
    "section_5_3_1.[46].paper_resonance_band_high":
        _band_reproducer("[46] passive", 1, {}, _46_PAPER_HYPOTHESES, _BAND_NOTE),
    "section_5_3_1.[46].state_space_resonance_band_low":
        _band_reproducer("[46] passive", 0, {}, (), _BAND_NOTE + "; Hz, Table 5.3 as printed"),
    "section_5_3_1.[46].state_space_resonance_band_high":
        _band_reproducer("[46] passive", 1, {}, (), _BAND_NOTE + "; Hz, Table 5.3 as printed"),
}


@dataclasses.dataclass(frozen=True)
class ClaimCheck:
    """One comparative claim of Chapter V with the quantity that tests it.

    Attributes
    ----------
    location : str
    claim : str
        The thesis's words, shortened.
    quantity : str
        What is computed, with the input and output it refers to.
    value : float
        The computed quantity, in ``unit``.
    unit : str
    criterion : str
        The condition under which the claim holds.
    holds : bool
        The criterion evaluated on ``value`` (computed, not typed).
    """

    location: str
    claim: str
    quantity: str
    value: float
    unit: str
    criterion: str
    holds: bool


def _peak_abs(sys, output, road, omega=None) -> float:
    omega = CLAIM_GRID if omega is None else omega
    return float(np.max(np.abs(road_frequency_response(sys, omega, output, road))))


def claim_checks() -> tuple[ClaimCheck, ...]:
    """Every comparative claim of Chapter V that is not a ledger number, tested.

    The numeric claims (bands, settling-time ratio, resonance, range) are the
    ledger rows :data:`REPRODUCERS`; the claims here are sign, stability and
    ordering statements. Inputs: unit road steps, Table 5.1-5.3 as printed,
    :data:`REPRESENTATIVE_ELEMENTS`, LQR C, :data:`DEFAULT_H2_WEIGHTS`.
    """
    t = _CLAIM_T
    checks = []
    add = lambda *a: checks.append(ClaimCheck(*a))  # noqa: E731

    # [44]
    for road in _ROADS:
        y0 = road_step_response(passive_44(), t, "travel", road).y[0]
        add("Section 5.1.5", "the state-space approach always has a non-zero initial condition",
            f"suspension deflection x1 at t = 0, unit road-{road} step, passive", y0, "m",
            "|x1(0)| > 0", bool(abs(y0) > 1e-12))
    x1_final = steady_state(passive_44(), "zr_dot")["travel"]
    add("Section 5.1.5", "the suspension deflection stays at zero without road disturbance",
        "steady-state x1 under a constant road velocity, passive", x1_final, "m per m/s",
        "|x1(inf)| < 1e-12", bool(abs(x1_final) < 1e-12))
    tyre_printed = steady_state(printed_state_space("[44] passive"), "zr_dot")["tyre_defl"]
    add("Eq. 5.7", "(printed L) the model is at rest relative to a road rising at constant rate",
        "steady-state tyre deflection x3 with the printed L", tyre_printed, "m per m/s",
        "|x3(inf)| < 1e-12", bool(abs(tyre_printed) < 1e-12))
    ts = {k: settling_time(road_step_response(suspension_44(k), t, "travel", "velocity"))
          for k in SUSPENSIONS_44}
    add("Section 5.1.5", "a control loop around the suspension delays the response "
        "(optimal control 'significantly delay[s] the response time')",
        "2 % settling time of x1 with the simplest loop, f = -v (x2 - x4) at constant v, "
        "over passive, road-velocity step",
        ts["semi-active"] / ts["passive"], "1", "ratio > 1", bool(ts["semi-active"] > ts["passive"]))

    # [45]
    loops = {name: closed_loop_45(name) for name in LQR_WEIGHTS}
    cl = loops["C"]
    pas = passive_45()
    travel0 = road_step_response(pas, t[:11], "travel", "displacement").y[0]
    add("Section 5.2.1", "the time responses differ in the initial condition",
        "suspension travel at t = 0, unit road-displacement step, eq. 5.17 with Fu = 0",
        travel0, "m", "|travel(0)| > 0", bool(abs(travel0) > 1e-12))
    r = road_step_response(cl, t, "travel", "displacement")
    lo, hi = float(np.min(r.y)), float(np.max(r.y))
    add("Section 5.2.2", "the displacement range is the same for both approaches, -1 to 0.5",
        "largest distance of the LQR C travel range from (-1, 0.5), unit road step",
        max(abs(lo + 1.0), abs(hi - 0.5)), "m", "<= 0.25 (the ledger tolerance)",
        bool(max(abs(lo + 1.0), abs(hi - 0.5)) <= 0.25))
    peak_c = highest_peak(cl, "travel", "displacement")[1]
    add("Section 5.2.2", "the LQR frequency response has a positive gain",
        "highest peak of |travel / zt|, LQR C", peak_c, "dB re 1 m/m", "> 0 dB", bool(peak_c > 0))
    re_max = float(np.max(cl.poles().real))
    add("Section 5.2.2", "a positive gain means positive feedback, which destabilises",
        "largest real part of the LQR C closed-loop poles", re_max, "1/s", "> 0 (unstable)",
        bool(re_max > 0))
    for inp, unit in (("zt", "dB re 1 m/m"), ("Fu", "dB re 1 m/N")):
        road_sys = plant_45()[["travel"], [inp]]
        peak = magnitude_db(np.max(np.abs(channel_response(road_sys, CLAIM_GRID, "travel", inp))))
        add("Section 5.2.2", "the state-space approach obtains a negative gain",
            f"largest |travel / {inp}| of eq. 5.17 with no controller", float(peak), unit,
            "< 0 dB", bool(peak < 0))
    ts_pas = settling_time(road_step_response(pas, t, "travel", "displacement"))
    for name in LQR_WEIGHTS:
        ts_lqr = settling_time(road_step_response(loops[name], t, "travel", "displacement"))
        add("Section 5.2.2", "the additional feedback K delays the response",
            f"2 % settling time of travel, LQR {name} over Fu = 0, unit road step",
            ts_lqr / ts_pas, "1", "ratio > 1", bool(ts_lqr > ts_pas))
    fu = {n: _peak_abs(loops[n], "Fu", "displacement") for n in LQR_WEIGHTS}
    zu = {n: _peak_abs(loops[n], "zu", "displacement") for n in LQR_WEIGHTS}
    add("Section 5.2.2", "LQR B decreases the actuator force (against A)",
        "peak |Fu / zt|, LQR B over LQR A", fu["B"] / fu["A"], "1", "< 1", bool(fu["B"] < fu["A"]))
    for n in ("D", "E"):
        add("Section 5.2.2", f"LQR {n} decreases the unsprung mass motion (against A)",
            f"peak |zu / zt|, LQR {n} over LQR A", zu[n] / zu["A"], "1", "< 1", bool(zu[n] < zu["A"]))
        add("Section 5.2.2", f"... with more actuator force (LQR {n} against A)",
            f"peak |Fu / zt|, LQR {n} over LQR A", fu[n] / fu["A"], "1", "> 1", bool(fu[n] > fu["A"]))

    # [46]
    plant = passive_46()
    for out, unit in (("zs_ddot", "dB re 1 (m/s^2)/(m/s)"), ("travel", "dB re 1 m/(m/s)")):
        peak = highest_peak(plant, out)[1]
        add("Section 5.3.1", "the state-space approach has a positive gain",
            f"highest peak of |{out} / w'|, eq. 5.20-5.23 with u = 0", peak, unit, "> 0 dB",
            bool(peak > 0))
    active = closed_loop_46(h2_design_46(DEFAULT_H2_WEIGHTS, TABLE_5_3.replace(ct=0.0)),
                            TABLE_5_3.replace(ct=0.0))
    peak = highest_peak(active, "travel")[1]
    add("Section 5.3.1", "the paper's (Youla) design obtains a negative gain",
        "highest peak of |travel / w'|, H2 stand-in, ct = 0", peak, "dB re 1 m/(m/s)", "< 0 dB",
        bool(peak < 0))
    re_plant = float(np.max(plant.poles().real))
    add("Section 5.3.1", "the state-space approach does not address internal stability",
        "largest real part of the poles of eq. 5.20 (u = 0)", re_plant, "1/s",
        "> 0 (an unstable plant would need it)", bool(re_plant > 0))
    return tuple(checks)
