"""The AVC model with forces in newtons and the force transmitted to the base,
and the same masses with a collocated counter-force on the engine block.
"""

from __future__ import annotations

import control as ct
import numpy as np

from lg_avc.core.avc import (
    AVC_INPUTS,
    AVC_STATES,
    avc_state_space,
    damping_matrix,
    mass_matrix,
    stiffness_matrix,
)
from lg_avc.core.mechanics import mechanical_state_space
from lg_avc.core.parameters import CASE_RULE, AVCParameters, get_case
from lg_avc.core.validation import any_of, array, checked, optional, reject

__all__ = ["PLANT_OUTPUTS", "LOOP_OUTPUTS", "avc_plant", "collocated_plant", "transmitted_force"]


#: Outputs of :func:`avc_plant`: displacements (m), transmitted force (N), velocities (m/s).
PLANT_OUTPUTS = ("z1", "z2", "FT", "z1_dot", "z2_dot")

#: Outputs of every closed loop driven by the impact force: displacements, base force, LM force.
LOOP_OUTPUTS = ("z1", "z2", "FT", "F1")


def _mount_block(p: AVCParameters, name: str = "mount") -> ct.StateSpace:
    """``FT = k1 z1 + k3 z2 + c3 z2'``: what touches the base (see :func:`transmitted_force`)."""
    return ct.ss([], [], [], [[p.k1, p.k3, p.c3]], inputs=["z1", "z2", "z2_dot"], outputs=["FT"],
                 name=name)


@checked(p=CASE_RULE)
def avc_plant(p: AVCParameters | str) -> ct.StateSpace:
    """The AVC model (eq. 4.1-4.5) with forces in N and the transmitted force.

    :func:`lg_avc.avc_state_space` with ``input_scaling="newton"`` (``F1`` acts
    as ``-F1`` on the LM), given two extra velocity outputs and interconnected
    with the mount block ``FT = k1 z1 + k3 z2 + c3 z2'`` (``c3 = 0`` in the thesis).

    Returns
    -------
    control.StateSpace
        States ``(z1, z1', z2, z2')``; inputs ``F1``, ``F2`` (N); outputs
        ``z1``, ``z2`` (m), ``FT`` (N), ``z1_dot``, ``z2_dot`` (m/s).
    """
    p = get_case(p)
    sys = avc_state_space(p, "newton")
    velocity_rows = np.eye(4)[[1, 3]]
    full = ct.ss(sys.A, sys.B, np.vstack([sys.C, velocity_rows]), np.zeros((4, 2)),
                 inputs=list(AVC_INPUTS), outputs=["z1", "z2", "z1_dot", "z2_dot"],
                 states=list(sys.state_labels), name="avc")
    return ct.interconnect([full, _mount_block(p)], inplist=list(AVC_INPUTS),
                           outlist=list(PLANT_OUTPUTS), inputs=list(AVC_INPUTS),
                           outputs=list(PLANT_OUTPUTS), name="avc_plant")


@checked(p=CASE_RULE)
def collocated_plant(p: AVCParameters | str) -> ct.StateSpace:
    """The same masses, springs and damper with the counter-force on the engine block.

    ``M q'' + C q' + K q = [0, Fc + F2]``: an idealised inertial actuator (for
    example the LM's forcer reacting directly against the block) whose reaction
    mass is not modelled. Built with :func:`lg_avc.mechanical_state_space` from
    the matrices of eq. 4.5.

    Returns
    -------
    control.StateSpace
        Inputs ``Fc``, ``F2`` (N); outputs ``z1``, ``z2`` (m), ``FT`` (N).
    """
    p = get_case(p)
    disp = mechanical_state_space(
        mass_matrix(p), damping_matrix(p), stiffness_matrix(p), np.array([[0.0, 0.0], [1.0, 1.0]]),
        inputs=["Fc", "F2"], outputs=["z1", "z2"],
        states=list(AVC_STATES), name="collocated")
    sys = ct.ss(disp.A, disp.B, np.vstack([disp.C, np.eye(4)[[3]]]), np.zeros((3, 2)),
                inputs=["Fc", "F2"], outputs=["z1", "z2", "z2_dot"], states=list(AVC_STATES),
                name="collocated")
    return ct.interconnect([sys, _mount_block(p)], inplist=["Fc", "F2"],
                           outlist=["z1", "z2", "FT"], inputs=["Fc", "F2"],
                           outputs=["z1", "z2", "FT"], name="collocated_plant")


#: A time series (real) or phasors (complex) of one signal.
_SERIES = any_of(array(), array(dtype=complex))


@checked(p=CASE_RULE, z1=_SERIES, z2=_SERIES, actuator_reaction=optional(_SERIES),
         z2_dot=optional(_SERIES))
def transmitted_force(p: AVCParameters | str, z1, z2, actuator_reaction=None, z2_dot=None):
    """Force the AVC model exerts on its base, N.

    In Figure 4.1 only the springs ``k1`` (LM to base) and ``k3`` (LG to base)
    touch the base; ``k2`` and ``c`` join the two masses, so their forces are
    internal and cancel in the sum. The force on the base (positive along
    ``x``) is therefore ``FT = k1 z1 + k3 z2`` (works for time series and for
    phasors), plus ``c3 z2'`` with the optional mount damper (pass the LG
    velocity ``z2_dot``, m/s; required when ``p.c3 > 0``). The thesis's LM force
    is an external force on ``M1`` (eq. 4.1); if the LM's stator were fixed to the
    base its reaction ``+F1`` would reach the base as well: pass it as
    ``actuator_reaction`` to include it.

    Raises
    ------
    ParameterError
        If ``p.c3 > 0`` and ``z2_dot`` is not given.
    """
    p = get_case(p)
    for name, value in (("z2", z2), ("actuator_reaction", actuator_reaction), ("z2_dot", z2_dot)):
        if value is not None and value.shape != z1.shape:
            reject("transmitted_force", name, f"an array of the shape of z1 {z1.shape}", value)
    if p.c3 and z2_dot is None:
        reject("transmitted_force", "z2_dot", "the LG velocity (m/s) when the mount has damping "
               f"c3 = {p.c3:g} N s/m > 0", z2_dot)
    ft = p.k1 * z1 + p.k3 * z2
    if p.c3:
        ft = ft + p.c3 * z2_dot
    return ft if actuator_reaction is None else ft + np.asarray(actuator_reaction)

