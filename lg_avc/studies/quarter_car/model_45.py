"""[45] active suspension with LQR (section 5.2, Table 5.2, eq. 5.13-5.17).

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
"""

from __future__ import annotations

import dataclasses

import control as ct
import numpy as np

from lg_avc.core.validation import any_of, checked, choice, instance
from lg_avc.studies.quarter_car.parameters import (
    LQR_WEIGHTS,
    TABLE_5_2,
    LQRSuspensionParameters,
    SuspensionLQRWeights,
)
from lg_avc.studies.quarter_car.two_mass import (
    absolute_model,
    check_type,
    gain_block,
    relative_coordinates,
)

__all__ = ["COORDINATES_45", "plant_45", "passive_45", "SuspensionLQRDesign", "lqr_design_45",
    "closed_loop_45", "STATES_45", "STATES_45_PHYSICAL"]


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

