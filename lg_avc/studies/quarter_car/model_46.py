"""[46] S. Turkay and H. Akcay, J. Sound Vib. 311 (2008) 440-460 (Table 5.3,
eq. 5.18-5.23): the quarter car and a full-state H2 stand-in for the paper's
active designs (which the thesis does not give numerically).
"""

from __future__ import annotations

import dataclasses
import math

import control as ct
import numpy as np

from lg_avc.core.validation import checked, instance, optional
from lg_avc.studies.quarter_car.model_45 import SuspensionLQRDesign
from lg_avc.studies.quarter_car.parameters import (
    DEFAULT_H2_WEIGHTS,
    TABLE_5_3,
    H2Weights,
    TurkayAkcayParameters,
)
from lg_avc.studies.quarter_car.two_mass import (
    absolute_model,
    check_type,
    gain_block,
    relative_coordinates,
)

__all__ = ["plant_46", "passive_46", "H2Design", "h2_design_46", "closed_loop_46",
    "invariant_frequencies_46"]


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

