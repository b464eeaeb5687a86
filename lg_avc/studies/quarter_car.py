"""The parameter tables of Chapter V: Tables 5.1-5.3, the constant values of the
controlled elements of [44], the LQR weights A-E of section 5.2.2 and the H2
weights of the [46] stand-in.

The two-mass quarter car common to the three models of Chapter V: mass,
damping and stiffness matrices in absolute coordinates, the change to the
deflection coordinates the papers use, body-bounce and wheel-hop modes, and a
static gain block for closing loops.

[44] passive, semi-active and smart suspension (section 5.1, Table 5.1,
eq. 5.1-5.12).

States ``x = (zs - zu, zs', zu - zr, zu')`` (eq. 5.3-5.6), disturbance the
road *velocity* ``zr'`` (eq. 5.7). The semi-active damper ``v`` and the smart
damper/spring ``v1``, ``v2`` are frozen at constant values
(:class:`~lg_avc.studies.quarter_car.parameters.VariableElements`), which
turns the bilinear eq. 5.9 and 5.12 into linear systems; the loops are closed
with :func:`control.interconnect`.

[45] active suspension with LQR (section 5.2, Table 5.2, eq. 5.13-5.17).

Two formulations of the same car:

* ``coordinates="absolute"``, the thesis's eq. 5.17: states ``(Zs', Zs, Zu',
  Zu)`` (the ordering implied by the printed ``A``), inputs the actuator
  force ``Fu`` and the road *displacement* ``Zt``. An LQR on these states
  regulates the absolute displacements to zero, which a raised road does not
  allow: the loop holds a static suspension offset.
* ``coordinates="physical"``: states relative to the road, ``(Zs',
  Zs - Zu, Zu', Zu - Zt)`` (suspension travel and tyre deflection in place
  of the two displacements), inputs ``Fu`` and the road *velocity* ``Zt'``.
  The car at rest on a raised road is the state zero, so an LQR on these
  states settles the travel back to zero.

Five LQR weightings A-E (section 5.2.2; in physical coordinates the weights
of ``Zs`` and ``Zu`` go to the travel and the tyre deflection), designed with
:func:`control.lqr`, closed with :func:`control.interconnect`.

[46] S. Turkay and H. Akcay, J. Sound Vib. 311 (2008) 440-460 (Table 5.3,
eq. 5.18-5.23): the quarter car and a full-state H2 stand-in for the paper's
active designs (which the thesis does not give numerically).
"""

from __future__ import annotations

import control as ct
import dataclasses
import math
import numpy as np
from collections.abc import Sequence

from lg_avc.assumptions import H2_WEIGHTS_46, VARIABLE_ELEMENTS_44
from lg_avc.core.frequency import log_grid, magnitude_db
from lg_avc.core.lti import mechanical_state_space
from lg_avc.core.parameters import ParameterTable
from lg_avc.core.resolved import refine_extrema
from lg_avc.core.validation import GRID_RULE, NONNEGATIVE, POSITIVE, ParameterError, ParameterSet, Rule, STATE_SPACE_RULE, any_of, anything, array, checked, choice, instance, optional, param, sequence, text

__all__ = ["SmartSuspensionParameters", "TABLE_5_1", "VariableElements", "REPRESENTATIVE_ELEMENTS", "LQRSuspensionParameters", "TABLE_5_2", "SuspensionLQRWeights", "LQR_WEIGHTS", "TurkayAkcayParameters", "TABLE_5_3", "H2Weights", "DEFAULT_H2_WEIGHTS", "BodyWheelModes", "body_wheel_modes", "check_type", "absolute_model", "relative_coordinates", "gain_block", "SUSPENSIONS_44", "plant_44", "passive_44", "semi_active_44", "smart_44", "suspension_44", "state_matrix_grid_44", "sweep_44", "STATES_44", "COORDINATES_45", "plant_45", "passive_45", "SuspensionLQRDesign", "lqr_design_45", "closed_loop_45", "STATES_45", "STATES_45_PHYSICAL", "plant_46", "passive_46", "H2Design", "h2_design_46", "closed_loop_46", "invariant_frequencies_46"]


@dataclasses.dataclass(frozen=True)
class SmartSuspensionParameters(ParameterSet):
    """Quarter car of [44], Table 5.1 (Figures 5.1-5.3).

    Parameters
    ----------
    ms : float
        Sprung mass, kg (> 0).
    mu : float
        Unsprung mass, kg (> 0). Printed as 360 kg, larger than the sprung
        mass; see :func:`body_wheel_modes` for the plausibility check.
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

    ms: float = param(POSITIVE)
    mu: float = param(POSITIVE)
    ks: float = param(POSITIVE)
    kt: float = param(POSITIVE)
    bs: float = param(NONNEGATIVE)
    bt: float = param(NONNEGATIVE)




#: Table 5.1 as printed.
TABLE_5_1 = SmartSuspensionParameters(ms=240.0, mu=360.0, ks=16000.0, kt=160000.0,
                                      bs=1000.0, bt=100.0)


@dataclasses.dataclass(frozen=True)
class VariableElements(ParameterSet):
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

    v: float = param(NONNEGATIVE)
    v1: float = param(NONNEGATIVE)
    v2: float = param(NONNEGATIVE)




#: Representative constants: each controllable element at the middle of a
#: range that at most doubles the passive element it acts beside
#: (``v = v1 = bs``, ``v2 = ks / 2``). A choice, not a printed value.
REPRESENTATIVE_ELEMENTS = VariableElements(**VARIABLE_ELEMENTS_44.value)


@dataclasses.dataclass(frozen=True)
class LQRSuspensionParameters(ParameterSet):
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

    ms: float = param(POSITIVE)
    mu: float = param(POSITIVE)
    ks: float = param(POSITIVE)
    kt: float = param(POSITIVE)
    cst: float = param(NONNEGATIVE)
    mt: float | None = param(optional(POSITIVE), None)




#: Table 5.2 as printed (kN converted to N).
TABLE_5_2 = LQRSuspensionParameters(ms=234.0, mu=40.0, ks=19960.0, kt=175500.0,
                                    cst=1290.0, mt=730.0)


@dataclasses.dataclass(frozen=True)
class SuspensionLQRWeights(ParameterSet):
    """Diagonal LQR weights of section 5.2.2, ``Q = diag(q1..q4)``, ``R = [r]``.

    The weights act on the states ``(Zs', Zs, Zu', Zu)`` of eq. 5.17 (SI
    units, ``r`` per N^2).

    Raises
    ------
    ParameterError
        If a ``q`` is negative or ``r`` is not > 0.
    """

    q1: float = param(NONNEGATIVE)
    q2: float = param(NONNEGATIVE)
    q3: float = param(NONNEGATIVE)
    q4: float = param(NONNEGATIVE)
    r: float = param(POSITIVE)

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
    "A": SuspensionLQRWeights(1e8, 100.0, 100.0, 1e8, 1.0),
    "B": SuspensionLQRWeights(1e8, 100.0, 100.0, 100.0, 10.0),
    "C": SuspensionLQRWeights(1e9, 100.0, 100.0, 1e8, 1.0),
    "D": SuspensionLQRWeights(1e6, 100.0, 1e4, 2e8, 0.1),
    "E": SuspensionLQRWeights(100.0, 100.0, 1e4, 2e9, 0.1),
})


@dataclasses.dataclass(frozen=True)
class TurkayAkcayParameters(ParameterSet):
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

    ms: float = param(POSITIVE)
    mu: float = param(POSITIVE)
    ks: float = param(POSITIVE)
    kt: float = param(POSITIVE)
    cs: float = param(NONNEGATIVE)
    ct: float = param(NONNEGATIVE)




#: Table 5.3 as printed.
TABLE_5_3 = TurkayAkcayParameters(ms=240.0, mu=36.0, ks=16000.0, kt=160000.0,
                                  cs=980.0, ct=980.0)


@dataclasses.dataclass(frozen=True)
class H2Weights(ParameterSet):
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

    rho_travel: float = param(NONNEGATIVE)
    rho_tyre: float = param(NONNEGATIVE)




#: Weights that make each term of the cost comparable for the passive car of
#: Table 5.3 (peak acceleration ~20 (m/s^2)/(m/s), travel ~0.3 s, tyre
#: deflection ~0.03 s). A choice; the paper's weights are not printed.
DEFAULT_H2_WEIGHTS = H2Weights(**H2_WEIGHTS_46.value)


@checked(value=anything('any value (checked against cls)'), cls=instance((type, tuple), 'a class'))
def check_type(value, cls) -> None:
    if not isinstance(value, cls):
        raise ParameterError(f"expected {cls.__name__}; got {value!r} of type "
                             f"{type(value).__name__}")


def _two_mass_matrices(ms, mu, ks, cs, kt, ct_):
    """``M``, ``C``, ``K`` of a quarter car in ``q = (zs, zu)`` (eq. 5.1-5.2)."""
    M = np.diag([ms, mu])
    C = np.array([[cs, -cs], [-cs, cs + ct_]])
    K = np.array([[ks, -ks], [-ks, ks + kt]])
    return M, C, K


@checked(
    ms=POSITIVE,
    mu=POSITIVE,
    ks=POSITIVE,
    cs=NONNEGATIVE,
    kt=POSITIVE,
    ct_=NONNEGATIVE,
    force_sign=choice((1.0, -1.0)),
    name=text(),
)
def absolute_model(ms, mu, ks, cs, kt, ct_, force_sign: float, name: str) -> ct.StateSpace:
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


@checked(sys=STATE_SPACE_RULE, order=sequence(choice(tuple(_REL_ROWS)), unique=True))
def relative_coordinates(sys: ct.StateSpace, order: Sequence[str]):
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
class BodyWheelModes:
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


_SUSPENSION = Rule("a quarter-car parameter table (Table 5.1, 5.2 or 5.3: ms, mu, ks, kt)",
                   lambda p: p if all(isinstance(getattr(p, n, None), float)
                                      for n in ("ms", "mu", "ks", "kt")) else _refuse())


def _refuse():
    raise TypeError


@checked(p=_SUSPENSION)
def body_wheel_modes(p) -> BodyWheelModes:
    """Body-bounce and wheel-hop frequencies of any of the three tables.

    For a car one expects about 1 Hz (body) and about 10 Hz (wheel hop).
    """
    M, _, K = _two_mass_matrices(p.ms, p.mu, p.ks, 0.0, p.kt, 0.0)
    w2, shapes = np.linalg.eig(np.linalg.solve(M, K))
    order = np.argsort(w2.real)
    w = np.sqrt(w2.real[order])
    shapes = shapes.real[:, order]
    shapes = shapes / shapes[np.argmax(np.abs(shapes), axis=0), [0, 1]]
    return BodyWheelModes(float(w[0]), float(w[1]), shapes[:, 0], shapes[:, 1])


@checked(D=array(), inputs=sequence(text()), outputs=sequence(text()), name=text())
def gain_block(D, inputs, outputs, name) -> ct.StateSpace:
    """A static gain ``y = D u`` as a state-space block for interconnection."""
    D = np.atleast_2d(np.asarray(D, dtype=float))
    return ct.ss(np.zeros((0, 0)), np.zeros((0, D.shape[1])), np.zeros((D.shape[0], 0)), D,
                 inputs=list(inputs), outputs=list(outputs), name=name)


SUSPENSIONS_44 = ("passive", "semi-active", "smart")


STATES_44 = ("travel", "zs_dot", "tyre_defl", "zu_dot")


@checked(
    p=instance(SmartSuspensionParameters),
    forces=sequence(text(), nonempty=False, unique=True),
)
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
    check_type(p, SmartSuspensionParameters)
    forces = list(forces)
    absolute = absolute_model(p.ms, p.mu, p.ks, p.bs, p.kt, p.bt, +1.0, "abs44")
    A, L, Bf = relative_coordinates(absolute, STATES_44)
    B = np.column_stack([L] + [Bf] * len(forces))
    C = np.vstack([np.eye(4), [0.0, 1.0, 0.0, -1.0]])
    return ct.ss(A, B, C, np.zeros((5, 1 + len(forces))), inputs=["zr_dot"] + forces,
                 outputs=list(STATES_44) + ["rel_vel"], states=list(STATES_44),
                 name="plant44")


@checked(p=instance(SmartSuspensionParameters))
def passive_44(p: SmartSuspensionParameters = TABLE_5_1) -> ct.StateSpace:
    """[44] passive suspension, eq. 5.7: input ``zr_dot``, outputs the states."""
    return plant_44(p)[list(STATES_44), ["zr_dot"]]


@checked(p=instance(SmartSuspensionParameters), v=NONNEGATIVE)
def semi_active_44(p: SmartSuspensionParameters = TABLE_5_1,
                   v: float = REPRESENTATIVE_ELEMENTS.v) -> ct.StateSpace:
    """[44] semi-active suspension, eq. 5.8-5.9, with constant damping ``v`` (N s/m).

    The loop ``fs = -v (x2 - x4)`` is closed with :func:`control.interconnect`.
    Outputs the states and ``fs`` (N).
    """
    v = VariableElements(v=v, v1=0.0, v2=0.0).v
    plant = plant_44(p, ["fs"])
    gain = gain_block([[-v]], ["rel_vel"], ["fs"], "semi_active_law")
    return ct.interconnect([plant, gain], inplist=["zr_dot"], inputs=["zr_dot"],
                           outlist=list(STATES_44) + ["fs"],
                           outputs=list(STATES_44) + ["fs"], name="semi_active44")


@checked(p=instance(SmartSuspensionParameters), v1=NONNEGATIVE, v2=NONNEGATIVE)
def smart_44(p: SmartSuspensionParameters = TABLE_5_1, v1: float = REPRESENTATIVE_ELEMENTS.v1,
             v2: float = REPRESENTATIVE_ELEMENTS.v2) -> ct.StateSpace:
    """[44] smart suspension, eq. 5.10-5.12, with constant ``v1`` (N s/m), ``v2`` (N/m).

    The loops ``u1 = -v1 (x2 - x4)`` and ``u2 = -v2 x1`` are closed with
    :func:`control.interconnect`. Outputs the states, ``u1`` and ``u2`` (N).
    """
    e = VariableElements(v=0.0, v1=v1, v2=v2)
    plant = plant_44(p, ["u1", "u2"])
    gain = gain_block([[-e.v1, 0.0], [0.0, -e.v2]], ["rel_vel", "travel"], ["u1", "u2"],
                       "smart_law")
    return ct.interconnect([plant, gain], inplist=["zr_dot"], inputs=["zr_dot"],
                           outlist=list(STATES_44) + ["u1", "u2"],
                           outputs=list(STATES_44) + ["u1", "u2"], name="smart44")


@checked(
    kind=choice(SUSPENSIONS_44),
    p=instance(SmartSuspensionParameters),
    elements=instance(VariableElements),
)
def suspension_44(kind: str, p: SmartSuspensionParameters = TABLE_5_1,
                  elements: VariableElements = REPRESENTATIVE_ELEMENTS) -> ct.StateSpace:
    """One of :data:`SUSPENSIONS_44` by name.

    Raises
    ------
    ParameterError
        For an unknown ``kind`` (the message lists the valid names).
    """
    check_type(elements, VariableElements)
    if kind == "passive":
        return passive_44(p)
    if kind == "semi-active":
        return semi_active_44(p, elements.v)
    if kind == "smart":
        return smart_44(p, elements.v1, elements.v2)
    raise ParameterError(f"kind must be one of {SUSPENSIONS_44}; got {kind!r}")


@checked(p=instance(SmartSuspensionParameters), damping=array(ge=0), stiffness=array(ge=0))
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


@checked(
    p=instance(SmartSuspensionParameters),
    damping=array(ge=0),
    stiffness=array(ge=0),
    omega=optional(GRID_RULE),
)
def sweep_44(p: SmartSuspensionParameters, damping, stiffness, omega=None) -> dict:
    """Resonance and settling figures of [44] over a grid of ``v1`` and ``v2``.

    The frequency response ``x1 / zr'`` is computed for all grid points at once
    from the eigen-decomposition of the stacked state matrices (partial
    fractions), its largest value on ``omega`` refined to the exact peak
    (:func:`lg_avc.refine_extrema`); the settling time is the slowest-pole estimate ``4 /
    sigma_min`` (2 % envelope).

    Returns
    -------
    dict
        ``"peak_db"`` (largest ``|x1/zr'|``, exact, dB re 1 m/(m/s)), ``"peak_hz"``
        (its frequency, Hz; it jumps where another mode's peak becomes the largest), ``"settling_s"`` (s), each of shape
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
    k = np.clip(np.argmax(H, axis=-1), 1, omega.size - 2)
    # refine every grid maximum to the exact peak (one vectorised zoom for all settings)
    res, poles = residues.reshape(-1, lam.shape[-1]), lam.reshape(-1, lam.shape[-1])

    def magnitude(W):
        return np.abs(np.sum(res[:, None, :] / (1j * W[..., None] - poles[:, None, :]), axis=-1))

    w_peak, peak = refine_extrema(magnitude, omega[k - 1].ravel(), omega[k + 1].ravel())
    sigma = -np.max(lam.real, axis=-1)
    return {"damping": np.atleast_1d(damping), "stiffness": np.atleast_1d(stiffness),
            "peak_db": magnitude_db(peak.reshape(k.shape)),
            "peak_hz": w_peak.reshape(k.shape) / (2.0 * math.pi), "settling_s": 4.0 / sigma}


#: The two formulations of [45]: the thesis's eq. 5.17 and states relative to the road.
COORDINATES_45 = ("absolute", "physical")


STATES_45 = ("zs_dot", "zs", "zu_dot", "zu")


#: States of the physical formulation, in the places of ``STATES_45``.
STATES_45_PHYSICAL = ("zs_dot", "travel", "zu_dot", "tyre_defl")


_OUTPUTS_45 = STATES_45 + ("travel", "tyre_defl", "zs_ddot")


_OUTPUTS_45_PHYSICAL = STATES_45_PHYSICAL + ("zs_ddot",)


def _coordinates(coordinates: str) -> str:
    return choice(COORDINATES_45)("[45] model", "coordinates", coordinates)


def _states(coordinates: str) -> tuple[str, ...]:
    return STATES_45 if _coordinates(coordinates) == "absolute" else STATES_45_PHYSICAL


def _outputs(coordinates: str) -> tuple[str, ...]:
    return _OUTPUTS_45 if _coordinates(coordinates) == "absolute" else _OUTPUTS_45_PHYSICAL


def _physical_plant(p: LQRSuspensionParameters) -> ct.StateSpace:
    """[45] in states relative to the road, from the same ``M``, ``C``, ``K``."""
    absolute = absolute_model(p.ms, p.mu, p.ks, p.cst, p.kt, 0.0, -1.0, "abs45")
    A, B_road, B_force = relative_coordinates(absolute, STATES_45_PHYSICAL)
    B = np.column_stack([B_force, B_road])
    C = np.vstack([np.eye(4), A[0]])
    D = np.zeros((5, 2))
    D[4] = B[0]                          # zs'' has the direct force term
    return ct.ss(A, B, C, D, inputs=["Fu", "zt_dot"], outputs=list(_OUTPUTS_45_PHYSICAL),
                 states=list(STATES_45_PHYSICAL), name="plant45_physical")


@checked(p=instance(LQRSuspensionParameters), coordinates=choice(COORDINATES_45))
def plant_45(p: LQRSuspensionParameters = TABLE_5_2, coordinates: str = "absolute") -> ct.StateSpace:
    """[45] active quarter car, eq. 5.13-5.17, derived from ``M``, ``C``, ``K``.

    ``coordinates="absolute"`` (eq. 5.17): states ``(Zs', Zs, Zu', Zu)``;
    inputs ``Fu`` (N, acting ``-Fu`` on the sprung and ``+Fu`` on the unsprung
    mass, eq. 5.15-5.16) and ``zt`` (road displacement, m). Outputs the
    states, ``travel = Zs - Zu``, ``tyre_defl = Zu - Zt`` and ``zs_ddot``
    (m/s^2).

    ``coordinates="physical"``: states ``(Zs', Zs - Zu, Zu', Zu - Zt)``
    (:data:`STATES_45_PHYSICAL`); inputs ``Fu`` and ``zt_dot`` (road
    velocity, m/s); outputs the states and ``zs_ddot``.
    """
    check_type(p, LQRSuspensionParameters)
    if _coordinates(coordinates) == "physical":
        return _physical_plant(p)
    absolute = absolute_model(p.ms, p.mu, p.ks, p.cst, p.kt, 0.0, -1.0, "abs45")
    # inputs (zr, zr_dot, f) -> (Fu, zt); the tyre has no damper, so zr_dot drops out
    sys = ct.ss(absolute.A, absolute.B[:, [2, 0]], np.eye(4), np.zeros((4, 2)))
    # reorder (zs, zs', zu, zu') -> (zs', zs, zu', zu): z = T x
    T = np.eye(4)[[1, 0, 3, 2]]
    sys = ct.similarity_transform(sys, T)
    A, B = sys.A, sys.B
    idx = {n: i for i, n in enumerate(STATES_45)}
    C_travel = np.eye(4)[idx["zs"]] - np.eye(4)[idx["zu"]]
    C = np.vstack([np.eye(4), C_travel, np.eye(4)[idx["zu"]], A[idx["zs_dot"]]])
    D = np.zeros((7, 2))
    D[5, 1] = -1.0                       # tyre_defl = zu - zt
    D[6] = B[idx["zs_dot"]]              # zs'' has the direct force term
    return ct.ss(A, B, C, D, inputs=["Fu", "zt"], outputs=list(_OUTPUTS_45),
                 states=list(STATES_45), name="plant45")


@checked(p=instance(LQRSuspensionParameters), coordinates=choice(COORDINATES_45))
def passive_45(p: LQRSuspensionParameters = TABLE_5_2, coordinates: str = "absolute") -> ct.StateSpace:
    """[45] with ``Fu = 0``: the plant of eq. 5.17 driven by the road alone.

    This is what the thesis's "state-space approach" simulates (no
    controller; "only one feedback loop, A"). Both formulations give the same
    travel.
    """
    road = "zt" if _coordinates(coordinates) == "absolute" else "zt_dot"
    return plant_45(p, coordinates)[list(_outputs(coordinates)), [road]]


@dataclasses.dataclass(frozen=True)
class SuspensionLQRDesign:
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
    coordinates : str
        The formulation the gain acts on (:data:`COORDINATES_45`).
    """

    name: str
    Q: np.ndarray
    R: np.ndarray
    N: np.ndarray
    K: np.ndarray
    S: np.ndarray
    poles: np.ndarray
    coordinates: str = "absolute"


@checked(
    weights=any_of(choice(tuple(LQR_WEIGHTS)), instance(SuspensionLQRWeights)),
    p=instance(LQRSuspensionParameters),
    coordinates=choice(COORDINATES_45),
)
def lqr_design_45(weights: str | SuspensionLQRWeights = "C",
                  p: LQRSuspensionParameters = TABLE_5_2,
                  coordinates: str = "absolute") -> SuspensionLQRDesign:
    """LQR A-E of section 5.2.2 (or any :class:`SuspensionLQRWeights`), via :func:`control.lqr`.

    The diagonal weights act on the states of the formulation in order: on
    ``(Zs', Zs, Zu', Zu)`` as the thesis prints them, or on ``(Zs', Zs - Zu,
    Zu', Zu - Zt)`` in physical coordinates
    (:data:`lg_avc.assumptions.PHYSICAL_WEIGHTS_45`).

    Raises
    ------
    KeyError
        For an unknown weighting name (the message lists A-E).
    """
    if isinstance(weights, str):
        name, weights = weights, LQR_WEIGHTS[weights]
    else:
        check_type(weights, SuspensionLQRWeights)
        name = "custom"
    plant = plant_45(p, coordinates)
    B = plant.B[:, [0]]
    # scipy's solver: slycot's (python-control's default) leaves a relative
    # Riccati residual of ~1e-4 on these badly scaled weights (1e8..1e9 against 1)
    K, S, E = ct.lqr(plant.A, B, weights.Q, weights.R, method="scipy")
    return SuspensionLQRDesign(name, weights.Q, weights.R, np.zeros((4, 1)), np.asarray(K),
                               np.asarray(S), np.asarray(E), coordinates)


@checked(
    design=any_of(choice(tuple(LQR_WEIGHTS)), instance(SuspensionLQRDesign)),
    p=instance(LQRSuspensionParameters),
)
def closed_loop_45(design: SuspensionLQRDesign | str = "C",
                   p: LQRSuspensionParameters = TABLE_5_2) -> ct.StateSpace:
    """[45] closed loop ``Fu = -K x`` built with :func:`control.interconnect`.

    In the formulation of the design: input ``zt`` (m) for the absolute one,
    ``zt_dot`` (m/s) for the physical one; outputs those of :func:`plant_45`
    and ``Fu`` (N). A name designs in absolute coordinates.
    """
    if isinstance(design, str):
        design = lqr_design_45(design, p)
    coordinates = design.coordinates
    plant = plant_45(p, coordinates)
    law = gain_block(-design.K, _states(coordinates), ["Fu"], f"lqr_{design.name}")
    outs = list(_outputs(coordinates)) + ["Fu"]
    road = "zt" if coordinates == "absolute" else "zt_dot"
    return ct.interconnect([plant, law], inplist=[road], inputs=[road], outlist=outs,
                           outputs=outs, name=f"lqr45_{design.name}"
                           + ("" if coordinates == "absolute" else "_physical"))


_STATES_46 = ("travel", "tyre_defl", "zs_dot", "zu_dot")


_OUTPUTS_46 = ("zs_ddot", "travel", "tyre_defl", "zs_dot", "zu_dot")


@checked(p=instance(TurkayAkcayParameters))
def plant_46(p: TurkayAkcayParameters = TABLE_5_3) -> ct.StateSpace:
    """[46] quarter car, eq. 5.18-5.23, derived from ``M``, ``C``, ``K``.

    States ``(x1 - x2, x2 - w, x1', x2')``; inputs ``w_dot`` (road velocity,
    m/s; eq. 5.21's ``B1``) and ``u`` (force, N, acting ``-u`` on the sprung
    mass; ``B2``). Outputs ``zs_ddot`` and ``travel`` (eq. 5.22-5.23), then
    ``tyre_defl``, ``zs_dot``, ``zu_dot``.
    """
    check_type(p, TurkayAkcayParameters)
    absolute = absolute_model(p.ms, p.mu, p.ks, p.cs, p.kt, p.ct, -1.0, "abs46")
    A, Bw, Bu = relative_coordinates(absolute, _STATES_46)
    B = np.column_stack([Bw, Bu])
    C = np.vstack([A[2], np.eye(4)])
    D = np.zeros((5, 2))
    D[0] = B[2]
    return ct.ss(A, B, C, D, inputs=["w_dot", "u"], outputs=list(_OUTPUTS_46),
                 states=list(_STATES_46), name="plant46")


@checked(p=instance(TurkayAkcayParameters))
def passive_46(p: TurkayAkcayParameters = TABLE_5_3) -> ct.StateSpace:
    """[46] with ``u = 0``: input ``w_dot``, outputs as :func:`plant_46`."""
    return plant_46(p)[list(_OUTPUTS_46), ["w_dot"]]


@dataclasses.dataclass(frozen=True)
class H2Design(SuspensionLQRDesign):
    """An H2 (LQR with cross weight) design for [46]; see :class:`H2Weights`."""


@checked(weights=instance(H2Weights), p=instance(TurkayAkcayParameters))
def h2_design_46(weights: H2Weights = DEFAULT_H2_WEIGHTS,
                 p: TurkayAkcayParameters = TABLE_5_3) -> H2Design:
    """Full-state H2 design for [46]: :func:`control.lqr` with ``N``.

    Performance output ``z = (zs'', sqrt(rho_travel) travel, sqrt(rho_tyre)
    tyre_defl) = Cz x + Dz u``; ``Q = Cz'Cz``, ``R = Dz'Dz``, ``N = Cz'Dz``.
    """
    check_type(weights, H2Weights)
    plant = plant_46(p)
    rows = [0, 1, 2]
    Wz = np.diag([1.0, math.sqrt(weights.rho_travel), math.sqrt(weights.rho_tyre)])
    Cz = Wz @ plant.C[rows]
    Dz = Wz @ plant.D[rows][:, [1]]
    Q, R, N = Cz.T @ Cz, Dz.T @ Dz, Cz.T @ Dz
    K, S, E = ct.lqr(plant.A, plant.B[:, [1]], Q, R, N, method="scipy")
    return H2Design("H2", Q, R, N, np.asarray(K), np.asarray(S), np.asarray(E))


@checked(design=optional(instance(H2Design)), p=instance(TurkayAkcayParameters))
def closed_loop_46(design: H2Design | None = None,
                   p: TurkayAkcayParameters = TABLE_5_3) -> ct.StateSpace:
    """[46] closed loop ``u = -K x`` built with :func:`control.interconnect`."""
    design = h2_design_46(DEFAULT_H2_WEIGHTS, p) if design is None else design
    plant = plant_46(p)
    law = gain_block(-design.K, _STATES_46, ["u"], "h2_law")
    outs = list(_OUTPUTS_46) + ["u"]
    return ct.interconnect([plant, law], inplist=["w_dot"], inputs=["w_dot"], outlist=outs,
                           outputs=outs, name="h2_46")


@checked(p=instance(TurkayAkcayParameters))
def invariant_frequencies_46(p: TurkayAkcayParameters = TABLE_5_3) -> dict[str, float]:
    """Frequencies (rad/s) where no suspension force changes the response.

    With ``ct = 0``: the travel and tyre deflection are fixed at
    ``sqrt(kt / (ms + mu))`` and the sprung acceleration at the wheel-hop
    frequency ``sqrt(kt / mu)`` (zeros of the force-to-output transfer
    functions on the imaginary axis). Tyre damping moves these zeros off the
    axis, which is the constraint [46] says it removes.
    """
    check_type(p, TurkayAkcayParameters)
    return {"travel": math.sqrt(p.kt / (p.ms + p.mu)), "zs_ddot": math.sqrt(p.kt / p.mu)}
