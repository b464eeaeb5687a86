"""Section 3.3: the PRA mass, the stroke reading and the inertia force of eq. 3.6
for a harmonic PRA motion at the cycle rate.
"""

from __future__ import annotations

import dataclasses

from lg_avc.assumptions import PRA_TRAVEL
from lg_avc.core.parameters import OPERATING_CASE_RULE, AVCParameters, get_case
from lg_avc.core.validation import POSITIVE, ParameterSet, checked, instance, param
from lg_avc.studies.methodology.rule import THESIS_RULE, ParameterRule

__all__ = ["pra_mass", "OperatingStroke", "THESIS_STROKE", "harmonic_impact_force"]


@checked(M2=POSITIVE, lg_block_over_pra=POSITIVE)
def pra_mass(M2: float = 25.0, lg_block_over_pra: float = THESIS_RULE.lg_block_over_pra) -> float:
    """PRA mass, kg, if ``M2`` is PRA plus block with block/PRA = ``lg_block_over_pra``.

    ``25 / (1 + 4) = 5 kg``, the "moving mass ~ 5 kg" of Table A.1 (so
    ``M2`` is read as the whole LG: block 20 kg plus PRA 5 kg; likewise
    ``M1 = 10 kg`` is LM block 7.1 kg plus forcer 2.9 kg).
    """
    return POSITIVE("pra_mass", "M2", M2) / (1.0 + POSITIVE("pra_mass", "lg_block_over_pra",
                                                            lg_block_over_pra))


@dataclasses.dataclass(frozen=True)
class OperatingStroke(ParameterSet):
    """The PRA motion assumed for eq. 3.6.

    Parameters
    ----------
    pra_travel : float
        Distance between the PRA's turning points, m. Section 3.3 quotes a
        "120 mm stroke"; Chapter VI quotes 138 mm for full combustion, which
        is twice the 69 mm stroke of Table A.1 (whose 626 cc are two
        cylinders of 76 mm bore and 69 mm stroke). Read the same way, the
        120 mm are 2 x 60 mm: the PRA travels 60 mm (the default).

    Raises
    ------
    ParameterError
        If ``pra_travel`` is not a finite number > 0.
    """

    pra_travel: float = param(POSITIVE, PRA_TRAVEL.value)




#: The stroke reading used in the notebook.
THESIS_STROKE = OperatingStroke()


@checked(case=OPERATING_CASE_RULE, stroke=instance(OperatingStroke), rule=instance(ParameterRule))
def harmonic_impact_force(case: str | AVCParameters, stroke: OperatingStroke = THESIS_STROKE,
                          rule: ParameterRule = THESIS_RULE) -> float:
    """Peak PRA inertia force of eq. 3.6, N, for a harmonic motion.

    ``m_PRA * (travel/2) * (2 pi/T)^2`` with ``m_PRA`` from :func:`pra_mass`:
    what eq. 3.6 gives if the PRA moved sinusoidally at the cycle rate. The
    printed impact forces of section 3.3 are read off measured force
    profiles (Figures 3.3-3.5, from [3, 13]) which the thesis does not
    tabulate, so this is the only check available.
    """
    p = get_case(case)
    m = pra_mass(p.M2, rule.lg_block_over_pra)
    return m * 0.5 * stroke.pra_travel * p.operating_frequency**2

