"""[44] passive, semi-active and smart suspension (section 5.1, Table 5.1,
eq. 5.1-5.12).

States ``x = (zs - zu, zs', zu - zr, zu')`` (eq. 5.3-5.6), disturbance the
road *velocity* ``zr'`` (eq. 5.7). The semi-active damper ``v`` and the smart
damper/spring ``v1``, ``v2`` are frozen at constant values
(:class:`~lg_avc.studies.quarter_car.parameters.VariableElements`), which
turns the bilinear eq. 5.9 and 5.12 into linear systems; the loops are closed
with :func:`control.interconnect`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import control as ct
import numpy as np

from lg_avc.core.arguments import GRID_RULE
from lg_avc.core.frequency import log_grid, magnitude_db
from lg_avc.core.resolved import refine_extrema
from lg_avc.core.validation import (
    NONNEGATIVE,
    ParameterError,
    array,
    checked,
    choice,
    instance,
    optional,
    sequence,
    text,
)
from lg_avc.studies.quarter_car.parameters import (
    REPRESENTATIVE_ELEMENTS,
    TABLE_5_1,
    SmartSuspensionParameters,
    VariableElements,
)
from lg_avc.studies.quarter_car.two_mass import (
    absolute_model,
    check_type,
    gain_block,
    relative_coordinates,
)

__all__ = ["SUSPENSIONS_44", "plant_44", "passive_44", "semi_active_44", "smart_44",
    "suspension_44", "state_matrix_grid_44", "sweep_44", "STATES_44"]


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

