"""A fair comparison of the driven forces: 3BM, 5BM and 3BC at one PRA mass and
one PRA travel, by the force on the base and the actuator effort.

The thesis ranks the cases by the dB of ``z22`` per unit input, the unit being
each case's own printed force (Table 6.2), so the ranking mixes the plant with
three forces that move the PRA through 13, 6 and 37 mm. At a fixed travel
the force is set by the cycle rate alone (``|A_1| ~ m_PRA omega_0^2``), 3BM and
3BC, which share the cycle time, become the same engine, and the Table 4.1
rule (every stiffness ~ ``1/T^2``) makes the transmissibility at the cycle rate
the same for all three: the base force then scales as ``omega_0^2``.
"""

from __future__ import annotations

import dataclasses

from lg_avc.core.parameters import OPERATING_CASE_RULE, AVCParameters, get_case
from lg_avc.core.validation import POSITIVE, checked, instance, unchanged
from lg_avc.studies.cancellation.actuator import ActuatorSizing, InertialActuator, strategy_sizing
from lg_avc.studies.cancellation.feedforward import operating_point
from lg_avc.studies.cancellation.impact import ImpactProfile, impact_profile
from lg_avc.studies.design.absorber import absorber_response, tuned_absorber
from lg_avc.studies.design.excitation import consistent_profile, pulse_travel

__all__ = ["FairCase", "fair_case"]


@dataclasses.dataclass(frozen=True)
class FairCase:
    """One driven force at the fixed PRA travel (forces at the fundamental unless stated).

    Attributes
    ----------
    case : str
    printed_travel : float
        PRA travel implied by the printed force and the impact profile, m.
    profile : ImpactProfile
        The profile scaled to the fixed travel.
    fundamental : float
        ``|A_1|`` of that profile, N.
    ft_mount_alone, ft_none : float
        ``|FT|`` at the fundamental on the mount alone and with Table 4.1's LM
        branch (no counter-force), N.
    collocated : ActuatorSizing
        The inertial actuator on the block cancelling every harmonic.
    lm_cancel_z2 : ActuatorSizing
        The LM counter-force cancelling ``z2`` at the fundamental (strategy (c)).
    absorber_stroke : float
        Stroke of the LM retuned as an absorber at the cycle rate, m (fundamental).
    """

    case: str
    printed_travel: float
    profile: ImpactProfile
    fundamental: float
    ft_mount_alone: float
    ft_none: float
    collocated: ActuatorSizing
    lm_cancel_z2: ActuatorSizing
    absorber_stroke: float


@checked(case=unchanged(OPERATING_CASE_RULE), pra_mass=POSITIVE, travel=POSITIVE,
         actuator=instance(InertialActuator))
def fair_case(case: str | AVCParameters, pra_mass: float, travel: float,
              actuator: InertialActuator = InertialActuator(), **profile_kw) -> FairCase:
    """Everything of :class:`FairCase` for one Table 4.1 case.

    ``profile_kw`` go to :func:`lg_avc.studies.cancellation.impact_profile`
    (impact width, harmonics).
    """
    p = get_case(case)
    printed = impact_profile(p, **profile_kw)
    prof = consistent_profile(printed, pra_mass, travel)
    op = operating_point(p, prof)
    A1 = prof.phasors()[0]
    w0 = prof.omega
    alone = abs(p.k3 / (p.k3 - p.M2 * w0 ** 2 + 1j * w0 * p.c3) * A1)
    tva = absorber_response(p, tuned_absorber(p), w0, f2=A1)
    return FairCase(case if isinstance(case, str) else "", pulse_travel(printed, pra_mass)[0], prof,
                    abs(A1), alone, op["none"].amplitude("FT"),
                    strategy_sizing(op["collocated_all"], actuator),
                    strategy_sizing(op["cancel_z2"], actuator), abs(tva.stroke))
