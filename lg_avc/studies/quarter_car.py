"""The quarter cars of Chapter V: Tables 5.1-5.3 and the two-mass model of [44], [45], [46].

One model, ``M q'' + C q' + K q = Bf u`` in ``q = (zs, zu)`` (eq. 5.1-5.2,
5.15-5.16, 5.18-5.19), written in the states each paper uses:

* [44] (section 5.1): ``x = (zs - zu, zs', zu - zr, zu')`` (eq. 5.3-5.6), road
  velocity ``zr'`` in (eq. 5.7); the semi-active damper ``v`` and the smart
  damper and spring ``v1``, ``v2`` of eq. 5.8-5.12 frozen at constants, which
  makes the bilinear models linear.
* [45] (section 5.2): ``(Zs', Zs, Zu', Zu)`` and the road displacement (eq. 5.17,
  ``coordinates="absolute"``), or ``(Zs', Zs - Zu, Zu', Zu - Zt)`` and the road
  velocity (``"physical"``: the car at rest on a raised road is the state zero);
  LQR A-E of section 5.2.2 by :func:`control.lqr`.
* [46] S. Turkay and H. Akcay, J. Sound Vib. 311 (2008) 440-460 (section 5.3):
  ``(x1 - x2, x2 - w, x1', x2')``, road velocity in (eq. 5.18-5.23); a full-state
  H2 design stands in for the paper's active designs, which the thesis does not give.

Loops are closed with :func:`control.interconnect`.
"""

from __future__ import annotations

import control as ct
import dataclasses
import math
import numpy as np
from collections.abc import Sequence

from lg_avc.assumptions import H2_WEIGHTS_46, VARIABLE_ELEMENTS_44
from lg_avc.core.lti import mechanical_state_space
from types import MappingProxyType
from lg_avc.core.validation import NONNEGATIVE, POSITIVE, ParameterSet, any_of, checked, choice, instance, optional, param, reject

__all__ = ["SmartSuspensionParameters", "TABLE_5_1", "VariableElements", "REPRESENTATIVE_ELEMENTS", "LQRSuspensionParameters", "TABLE_5_2", "SuspensionLQRWeights", "LQR_WEIGHTS", "TurkayAkcayParameters", "TABLE_5_3", "H2Weights", "DEFAULT_H2_WEIGHTS", "SUSPENSIONS_44", "passive_44", "semi_active_44", "smart_44", "suspension_44", "plant_45", "passive_45", "lqr_design_45", "closed_loop_45", "plant_46", "passive_46", "h2_design_46", "closed_loop_46"]


@dataclasses.dataclass(frozen=True)
class SmartSuspensionParameters(ParameterSet):
    """Quarter car of [44], Table 5.1: masses ``ms``, ``mu`` (kg, > 0), stiffnesses
    ``ks``, ``kt`` (N/m, > 0), damping rates ``bs``, ``bt`` (N s/m, >= 0).

    The printed ``mu = 360 kg`` exceeds the sprung mass (notebook 05 checks it).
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
    """Constant values of the controlled elements of [44] (eq. 5.8-5.11), all >= 0.

    ``v``: semi-active damping, N s/m; ``v1``: smart damping, N s/m; ``v2``:
    smart stiffness, N/m. The paper varies them in time by a control law the
    thesis does not give.
    """

    v: float = param(NONNEGATIVE)
    v1: float = param(NONNEGATIVE)
    v2: float = param(NONNEGATIVE)


#: Each element at the middle of a range that at most doubles the passive element
#: beside it (``v = v1 = bs``, ``v2 = ks / 2``): a choice, not a printed value.
REPRESENTATIVE_ELEMENTS = VariableElements(**VARIABLE_ELEMENTS_44.value)


@dataclasses.dataclass(frozen=True)
class LQRSuspensionParameters(ParameterSet):
    """Quarter car of [45], Table 5.2: ``ms``, ``mu`` (kg, > 0), ``ks``, ``kt`` (N/m, > 0),
    ``cst`` (N s/m, >= 0).

    ``mt`` (kg, optional, > 0) is the printed "total car mass" 730 kg; it is not
    in eq. 5.13-5.17 and the model does not use it.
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
    """Diagonal LQR weights of section 5.2.2, ``Q = diag(q1..q4)`` (>= 0), ``R = [r]`` (> 0).

    In SI units on the states of the formulation in order (``r`` per N^2).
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
LQR_WEIGHTS = MappingProxyType({
    "A": SuspensionLQRWeights(1e8, 100.0, 100.0, 1e8, 1.0),
    "B": SuspensionLQRWeights(1e8, 100.0, 100.0, 100.0, 10.0),
    "C": SuspensionLQRWeights(1e9, 100.0, 100.0, 1e8, 1.0),
    "D": SuspensionLQRWeights(1e6, 100.0, 1e4, 2e8, 0.1),
    "E": SuspensionLQRWeights(100.0, 100.0, 1e4, 2e9, 0.1),
})


@dataclasses.dataclass(frozen=True)
class TurkayAkcayParameters(ParameterSet):
    """Quarter car of [46], Table 5.3: ``ms``, ``mu`` (kg, > 0), ``ks``, ``kt`` (N/m, > 0),
    ``cs``, ``ct`` (N s/m, >= 0).

    Table 5.3 labels the 240 kg entry ``m_t`` (eq. 5.18: ``m_s``) and prints
    ``ct = 980 N s/m`` while the paper's Figure 4 is "without tire damping".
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
    """Weights of the H2 stand-in for [46], 1/s^4 (>= 0).

    Cost ``E[zs''^2 + rho_travel (zs - zu)^2 + rho_tyre (zu - w)^2]`` for white
    road velocity ``w'``; the acceleration carries the force through ``D``.
    """

    rho_travel: float = param(NONNEGATIVE)
    rho_tyre: float = param(NONNEGATIVE)


#: Each term of the cost comparable for the passive car of Table 5.3 (a choice).
DEFAULT_H2_WEIGHTS = H2Weights(**H2_WEIGHTS_46.value)


def _absolute_model(ms, mu, ks, cs, kt, ct_, force_sign: float, name: str) -> ct.StateSpace:
    """``M q'' + C q' + K q = Bf u`` in states ``(zs, zs', zu, zu')``, inputs ``(zr, zr', f)``.

    The road acts on the unsprung mass through ``kt zr + ct zr'``; the force
    acts ``force_sign * f`` on the sprung mass and the opposite on the unsprung one.
    """
    M = np.diag([ms, mu])
    C = np.array([[cs, -cs], [-cs, cs + ct_]])
    K = np.array([[ks, -ks], [-ks, ks + kt]])
    Bf = np.array([[0.0, 0.0, force_sign], [kt, ct_, -force_sign]])
    return mechanical_state_space(M, C, K, Bf, inputs=["zr", "zr_dot", "f"], outputs=["zs", "zu"],
                                  states=["zs", "zs_dot", "zu", "zu_dot"], name=name)


# Each relative coordinate as a row on (zs, zs', zu, zu'), and its coefficient of zr.
_REL_ROWS = {
    "travel": (np.array([1.0, 0.0, -1.0, 0.0]), 0.0),
    "zs_dot": (np.array([0.0, 1.0, 0.0, 0.0]), 0.0),
    "tyre_defl": (np.array([0.0, 0.0, 1.0, 0.0]), -1.0),
    "zu_dot": (np.array([0.0, 0.0, 0.0, 1.0]), 0.0),
}


def _relative_coordinates(sys: ct.StateSpace, order: Sequence[str]):
    """``A``, road-velocity column and force column in the states ``xi = T x + e zr``.

    Only relative positions enter the forces, so the road displacement must
    drop out (translation invariance; checked).
    """
    T = np.array([_REL_ROWS[n][0] for n in order])
    e = np.array([_REL_ROWS[n][1] for n in order])
    A = T @ sys.A @ np.linalg.inv(T)
    B = sys.B
    # x = T^-1 (xi - e zr):  xi' = A xi + (T B_zr - A e) zr + (T B_v + e) zr' + T B_f f
    zr_col = T @ B[:, 0] - A @ e
    if np.max(np.abs(zr_col)) > 1e-12 * (np.max(np.abs(A)) + np.max(np.abs(B))):  # pragma: no cover
        raise RuntimeError("road displacement does not cancel in deflection coordinates")
    return A, T @ B[:, 1] + e, T @ B[:, 2]


def _gain_block(D, inputs, outputs, name) -> ct.StateSpace:
    """A static gain ``y = D u`` for :func:`control.interconnect`."""
    D = np.atleast_2d(np.asarray(D, dtype=float))
    return ct.ss(np.zeros((0, 0)), np.zeros((0, D.shape[1])), np.zeros((D.shape[0], 0)), D,
                 inputs=list(inputs), outputs=list(outputs), name=name)


#: The three suspensions of [44].
SUSPENSIONS_44 = ("passive", "semi-active", "smart")

#: States of [44], eq. 5.3-5.6.
_STATES_44 = ("travel", "zs_dot", "tyre_defl", "zu_dot")


def _plant_44(p: SmartSuspensionParameters, forces: Sequence[str] = ()) -> ct.StateSpace:
    """``x' = A0 x + L zr' + B f`` (eq. 5.7, 5.9, 5.12), each force up on the sprung mass.

    Inputs ``zr_dot`` (m/s) and the forces (N); outputs the states and
    ``rel_vel = x2 - x4`` (m/s), the damper velocity of eq. 5.8.
    """
    forces = list(forces)
    A, L, Bf = _relative_coordinates(_absolute_model(p.ms, p.mu, p.ks, p.bs, p.kt, p.bt, +1.0,
                                                     "abs44"), _STATES_44)
    B = np.column_stack([L] + [Bf] * len(forces))
    C = np.vstack([np.eye(4), [0.0, 1.0, 0.0, -1.0]])
    return ct.ss(A, B, C, np.zeros((5, 1 + len(forces))), inputs=["zr_dot"] + forces,
                 outputs=list(_STATES_44) + ["rel_vel"], states=list(_STATES_44), name="plant44")


def passive_44(p: SmartSuspensionParameters = TABLE_5_1) -> ct.StateSpace:
    """[44] passive suspension, eq. 5.7: input ``zr_dot`` (m/s), outputs the states."""
    return _plant_44(p)[list(_STATES_44), ["zr_dot"]]


def _closed_44(p, forces, gains, measured, name) -> ct.StateSpace:
    """[44] with the forces ``-gains @ measured`` fed back; outputs the states and the forces."""
    law = _gain_block(-np.asarray(gains, dtype=float), measured, forces,
                      name.replace("44", "") + "_law")
    outs = list(_STATES_44) + list(forces)
    return ct.interconnect([_plant_44(p, forces), law], inplist=["zr_dot"], inputs=["zr_dot"],
                           outlist=outs, outputs=outs, name=name)


@checked(p=instance(SmartSuspensionParameters), v=NONNEGATIVE)
def semi_active_44(p: SmartSuspensionParameters = TABLE_5_1,
                   v: float = REPRESENTATIVE_ELEMENTS.v) -> ct.StateSpace:
    """[44] semi-active suspension, eq. 5.8-5.9, with constant damping ``v`` (N s/m).

    ``fs = -v (x2 - x4)``; outputs the states and ``fs`` (N).
    """
    return _closed_44(p, ["fs"], [[v]], ["rel_vel"], "semi_active44")


@checked(p=instance(SmartSuspensionParameters), v1=NONNEGATIVE, v2=NONNEGATIVE)
def smart_44(p: SmartSuspensionParameters = TABLE_5_1, v1: float = REPRESENTATIVE_ELEMENTS.v1,
             v2: float = REPRESENTATIVE_ELEMENTS.v2) -> ct.StateSpace:
    """[44] smart suspension, eq. 5.10-5.12, with constant ``v1`` (N s/m) and ``v2`` (N/m).

    ``u1 = -v1 (x2 - x4)``, ``u2 = -v2 x1``; outputs the states, ``u1``, ``u2`` (N).
    """
    return _closed_44(p, ["u1", "u2"], [[v1, 0.0], [0.0, v2]], ["rel_vel", "travel"], "smart44")


@checked(kind=choice(SUSPENSIONS_44), p=instance(SmartSuspensionParameters),
         elements=instance(VariableElements))
def suspension_44(kind: str, p: SmartSuspensionParameters = TABLE_5_1,
                  elements: VariableElements = REPRESENTATIVE_ELEMENTS) -> ct.StateSpace:
    """One of :data:`SUSPENSIONS_44` by name."""
    if kind == "passive":
        return passive_44(p)
    if kind == "semi-active":
        return semi_active_44(p, elements.v)
    return smart_44(p, elements.v1, elements.v2)


#: The two formulations of [45]: eq. 5.17 and states relative to the road.
_COORDINATES_45 = ("absolute", "physical")

#: States of eq. 5.17 (the ordering its rows 2 and 4 imply).
_STATES_45 = ("zs_dot", "zs", "zu_dot", "zu")

_STATES_45_PHYSICAL = ("zs_dot", "travel", "zu_dot", "tyre_defl")
_OUTPUTS_45 = {"absolute": _STATES_45 + ("travel", "tyre_defl", "zs_ddot"),
               "physical": _STATES_45_PHYSICAL + ("zs_ddot",)}
_ROAD_45 = {"absolute": "zt", "physical": "zt_dot"}


def _check_coordinates(coordinates: str) -> str:
    if coordinates not in _COORDINATES_45:
        reject("[45] model", "coordinates", f"one of {_COORDINATES_45}", coordinates)
    return coordinates


def plant_45(p: LQRSuspensionParameters = TABLE_5_2, coordinates: str = "absolute") -> ct.StateSpace:
    """[45] active quarter car, eq. 5.13-5.17, from ``M``, ``C``, ``K``.

    Inputs ``Fu`` (N, acting ``-Fu`` on the sprung and ``+Fu`` on the unsprung
    mass, eq. 5.15-5.16) and the road: ``zt`` (m) in ``"absolute"`` coordinates,
    states ``(Zs', Zs, Zu', Zu)``, outputs the states, ``travel``, ``tyre_defl``,
    ``zs_ddot``; ``zt_dot`` (m/s) in ``"physical"`` ones, states
    ``(Zs', Zs - Zu, Zu', Zu - Zt)``, outputs the states and ``zs_ddot`` (m/s^2).
    """
    absolute = _absolute_model(p.ms, p.mu, p.ks, p.cst, p.kt, 0.0, -1.0, "abs45")
    outputs = list(_OUTPUTS_45[_check_coordinates(coordinates)])
    if coordinates == "physical":
        A, B_road, B_force = _relative_coordinates(absolute, _STATES_45_PHYSICAL)
        B = np.column_stack([B_force, B_road])
        D = np.zeros((5, 2))
        D[4] = B[0]                          # zs'' has the direct force term
        return ct.ss(A, B, np.vstack([np.eye(4), A[0]]), D, inputs=["Fu", "zt_dot"],
                     outputs=outputs, states=list(_STATES_45_PHYSICAL), name="plant45_physical")
    # inputs (zr, zr_dot, f) -> (Fu, zt) (no tyre damper); states reordered to (zs', zs, zu', zu)
    sys = ct.similarity_transform(ct.ss(absolute.A, absolute.B[:, [2, 0]], np.eye(4),
                                        np.zeros((4, 2))), np.eye(4)[[1, 0, 3, 2]])
    A, B, I = sys.A, sys.B, np.eye(4)
    C = np.vstack([I, I[1] - I[3], I[3], A[0]])
    D = np.zeros((7, 2))
    D[5, 1] = -1.0                       # tyre_defl = zu - zt
    D[6] = B[0]                          # zs'' has the direct force term
    return ct.ss(A, B, C, D, inputs=["Fu", "zt"], outputs=outputs, states=list(_STATES_45),
                 name="plant45")


def passive_45(p: LQRSuspensionParameters = TABLE_5_2, coordinates: str = "absolute") -> ct.StateSpace:
    """[45] with ``Fu = 0``, driven by the road alone: the thesis's "state-space approach"."""
    return plant_45(p, coordinates)[list(_OUTPUTS_45[coordinates]), [_ROAD_45[coordinates]]]


@dataclasses.dataclass(frozen=True)
class _Design:
    """A state-feedback design ``u = -K x`` minimising ``int x'Qx + u'Ru + 2x'Nu dt``.

    ``S``: Riccati solution; ``poles``: ``eig(A - B K)``; ``coordinates``: the
    [45] formulation the gain acts on.
    """

    name: str
    Q: np.ndarray
    R: np.ndarray
    N: np.ndarray
    K: np.ndarray
    S: np.ndarray
    poles: np.ndarray
    coordinates: str = "absolute"


@checked(weights=any_of(choice(tuple(LQR_WEIGHTS)), instance(SuspensionLQRWeights)),
         p=instance(LQRSuspensionParameters), coordinates=choice(_COORDINATES_45))
def lqr_design_45(weights: str | SuspensionLQRWeights = "C",
                  p: LQRSuspensionParameters = TABLE_5_2, coordinates: str = "absolute") -> _Design:
    """LQR A-E of section 5.2.2 (or any :class:`SuspensionLQRWeights`) by :func:`control.lqr`.

    The weights act on the states of the formulation in order.
    """
    name, weights = (weights, LQR_WEIGHTS[weights]) if isinstance(weights, str) else ("custom", weights)
    plant = plant_45(p, coordinates)
    # scipy's solver: slycot's leaves a relative Riccati residual of ~1e-4 on these
    # badly scaled weights (1e8..1e9 against 1)
    K, S, E = ct.lqr(plant.A, plant.B[:, [0]], weights.Q, weights.R, method="scipy")
    return _Design(name, weights.Q, weights.R, np.zeros((4, 1)), np.asarray(K), np.asarray(S),
                   np.asarray(E), coordinates)


@checked(design=any_of(choice(tuple(LQR_WEIGHTS)), instance(_Design, "an LQR design or a name A-E")),
         p=instance(LQRSuspensionParameters))
def closed_loop_45(design: _Design | str = "C",
                   p: LQRSuspensionParameters = TABLE_5_2) -> ct.StateSpace:
    """[45] closed loop ``Fu = -K x``, in the formulation of the design (a name: absolute).

    Input the road of :func:`plant_45`; outputs those of the plant and ``Fu`` (N).
    """
    design = lqr_design_45(design, p) if isinstance(design, str) else design
    coords = design.coordinates
    states = _STATES_45 if coords == "absolute" else _STATES_45_PHYSICAL
    law = _gain_block(-design.K, states, ["Fu"], f"lqr_{design.name}")
    outs = list(_OUTPUTS_45[coords]) + ["Fu"]
    return ct.interconnect([plant_45(p, coords), law], inplist=[_ROAD_45[coords]],
                           inputs=[_ROAD_45[coords]], outlist=outs, outputs=outs,
                           name=f"lqr45_{design.name}" + ("" if coords == "absolute" else "_physical"))


_STATES_46 = ("travel", "tyre_defl", "zs_dot", "zu_dot")
_OUTPUTS_46 = ("zs_ddot", "travel", "tyre_defl", "zs_dot", "zu_dot")


def plant_46(p: TurkayAkcayParameters = TABLE_5_3) -> ct.StateSpace:
    """[46] quarter car, eq. 5.18-5.23, from ``M``, ``C``, ``K``.

    States ``(x1 - x2, x2 - w, x1', x2')``; inputs ``w_dot`` (road velocity, m/s,
    eq. 5.21's ``B1``) and ``u`` (N, acting ``-u`` on the sprung mass, ``B2``);
    outputs ``zs_ddot``, ``travel`` (eq. 5.22-5.23), ``tyre_defl``, ``zs_dot``, ``zu_dot``.
    """
    A, Bw, Bu = _relative_coordinates(_absolute_model(p.ms, p.mu, p.ks, p.cs, p.kt, p.ct, -1.0,
                                                      "abs46"), _STATES_46)
    B = np.column_stack([Bw, Bu])
    D = np.zeros((5, 2))
    D[0] = B[2]
    return ct.ss(A, B, np.vstack([A[2], np.eye(4)]), D, inputs=["w_dot", "u"],
                 outputs=list(_OUTPUTS_46), states=list(_STATES_46), name="plant46")


def passive_46(p: TurkayAkcayParameters = TABLE_5_3) -> ct.StateSpace:
    """[46] with ``u = 0``: input ``w_dot``, outputs as :func:`plant_46`."""
    return plant_46(p)[list(_OUTPUTS_46), ["w_dot"]]


def h2_design_46(weights: H2Weights = DEFAULT_H2_WEIGHTS,
                 p: TurkayAkcayParameters = TABLE_5_3) -> _Design:
    """Full-state H2 design for [46]: :func:`control.lqr` with a cross weight.

    Performance ``z = (zs'', sqrt(rho_travel) travel, sqrt(rho_tyre) tyre_defl)
    = Cz x + Dz u``; ``Q = Cz'Cz``, ``R = Dz'Dz``, ``N = Cz'Dz``.
    """
    plant = plant_46(p)
    Wz = np.diag([1.0, math.sqrt(weights.rho_travel), math.sqrt(weights.rho_tyre)])
    Cz, Dz = Wz @ plant.C[:3], Wz @ plant.D[:3][:, [1]]
    Q, R, N = Cz.T @ Cz, Dz.T @ Dz, Cz.T @ Dz
    K, S, E = ct.lqr(plant.A, plant.B[:, [1]], Q, R, N, method="scipy")
    return _Design("H2", Q, R, N, np.asarray(K), np.asarray(S), np.asarray(E))


def closed_loop_46(design: _Design | None = None,
                   p: TurkayAkcayParameters = TABLE_5_3) -> ct.StateSpace:
    """[46] closed loop ``u = -K x`` (default: :func:`h2_design_46` of ``p``); outputs and ``u``."""
    design = h2_design_46(DEFAULT_H2_WEIGHTS, p) if design is None else design
    law = _gain_block(-design.K, _STATES_46, ["u"], "h2_law")
    outs = list(_OUTPUTS_46) + ["u"]
    return ct.interconnect([plant_46(p), law], inplist=["w_dot"], inputs=["w_dot"], outlist=outs,
                           outputs=outs, name="h2_46")
