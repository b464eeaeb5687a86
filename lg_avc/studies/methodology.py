"""Chapter III's inputs: the rule behind Table 4.1, the PRA inertia force of eq. 3.6
and the air spring of eq. 3.1-3.4.

Section 4.1.4 says Table 4.1 was "calculated based on the mass ratio, damping
ratio and time for a complete single full cycle" without the formula. The rule
that reproduces the printed digits (inferred; notebook 03 recovers it) is::

    k1 = 2 r_LM / T^2,   r_LM = LM block / forcer = 7.1/2.9
    k3 = 2 r_LG / T^2,   r_LG = LG block / PRA    = 4
    k2 = k1 + k3,        c = 2 zeta sqrt(k2 M2),   zeta = 0.02

with ``T`` the cycle time of Figures 3.3-3.5: every stiffness scales as
``1/T^2`` and ``c`` as ``1/T``, so each frequency of the model is a fixed
fraction of the cycle rate ``2 pi / T``.
"""

from __future__ import annotations

import dataclasses
import math
import numpy as np

from lg_avc.assumptions import AIR_SPRING_CHARGE, DAMPING_RATIO, MASS_SPLIT, PRA_TRAVEL, TABLE_4_1_RULE
from lg_avc.core.avc import avc_transfer_matrix
from lg_avc.core.frequency import frequency_response
from lg_avc.core.parameters import AVCParameters, get_case
from lg_avc.core.validation import POSITIVE, ParameterError, ParameterSet, checked, instance, param, real, reject

__all__ = ["ParameterRule", "THESIS_RULE", "rule_damping_rate", "table_4_1_rule", "pra_mass",
           "OperatingStroke", "harmonic_impact_force", "cycle_rate_response", "AirSpring",
           "air_spring_force", "air_spring_stiffness"]


@dataclasses.dataclass(frozen=True)
class ParameterRule(ParameterSet):
    """Inputs of the Table 4.1 rule (section 4.1.4), all > 0.

    Parameters
    ----------
    lg_block_over_pra : float
        LG engine block mass over PRA mass, 1 ("PRA/LG engine block = 1/4").
    lm_block_over_forcer : float
        LM block mass over forcer mass, 1 ("'forcer'/LM block = 2.9/7.1").
    zeta : float
        Design damping ratio, 1 (2 %, section 2.8).
    factor : float
        The 2 of ``k = 2 r / T^2`` (constant acceleration, ``x = a T^2/2``).
    """

    lg_block_over_pra: float = param(POSITIVE, MASS_SPLIT["lg_block_over_pra"])
    lm_block_over_forcer: float = param(POSITIVE, MASS_SPLIT["lm_block_over_forcer"])
    zeta: float = param(POSITIVE, DAMPING_RATIO.value)
    factor: float = param(POSITIVE, TABLE_4_1_RULE.value)


#: The rule with the thesis's ratios and zeta.
THESIS_RULE = ParameterRule()


@dataclasses.dataclass(frozen=True)
class _RuleValues:
    """Unrounded ``k1, k2, k3`` (N/m) and ``c`` (N s/m) of the rule for a cycle time (s)."""

    cycle_time: float
    k1: float
    k2: float
    k3: float
    c: float


def rule_damping_rate(k2: float, M2: float, zeta: float = DAMPING_RATIO.value) -> float:
    """``c = 2 zeta sqrt(k2 M2)``, N s/m, for ``k2`` in N/m and ``M2`` in kg."""
    return 2.0 * zeta * math.sqrt(k2 * M2)


@checked(cycle_time=POSITIVE, M2=POSITIVE, rule=instance(ParameterRule))
def table_4_1_rule(cycle_time: float, M2: float = 25.0,
                   rule: ParameterRule = THESIS_RULE) -> _RuleValues:
    """Table 4.1's ``k1, k2, k3, c`` for a cycle time ``T`` (s) and LG mass ``M2`` (kg).

    Returns the unrounded values of the rule of the module docstring.
    """
    k1 = rule.factor * rule.lm_block_over_forcer / cycle_time**2
    k3 = rule.factor * rule.lg_block_over_pra / cycle_time**2
    k2 = k1 + k3
    return _RuleValues(cycle_time, k1, k2, k3, rule_damping_rate(k2, M2, rule.zeta))


def pra_mass(M2: float = 25.0, lg_block_over_pra: float = THESIS_RULE.lg_block_over_pra) -> float:
    """PRA mass, kg, if ``M2`` (kg) is PRA plus block with block/PRA = ``lg_block_over_pra``.

    ``25 / (1 + 4) = 5 kg``, the "moving mass ~ 5 kg" of Table A.1.
    """
    return M2 / (1.0 + lg_block_over_pra)


@dataclasses.dataclass(frozen=True)
class OperatingStroke(ParameterSet):
    """The PRA motion assumed for eq. 3.6.

    Parameters
    ----------
    pra_travel : float
        Distance between the PRA's turning points, m (> 0). Section 3.3's
        "120 mm stroke" read as two cylinders of 60 mm, as Chapter VI's 138 mm
        are 2 x 69 mm (Table A.1).
    """

    pra_travel: float = param(POSITIVE, PRA_TRAVEL.value)


def harmonic_impact_force(case: str | AVCParameters, stroke: OperatingStroke = OperatingStroke(),
                          rule: ParameterRule = THESIS_RULE) -> float:
    """Peak PRA inertia force of eq. 3.6 for a harmonic motion at the cycle rate, N.

    ``m_PRA (travel/2) (2 pi/T)^2`` with ``m_PRA`` from :func:`pra_mass`. The
    printed impact forces are read off measured profiles (Figures 3.3-3.5), so
    this is only an order-of-magnitude check.
    """
    p = get_case(case)
    return pra_mass(p.M2, rule.lg_block_over_pra) * 0.5 * stroke.pra_travel * p.operating_frequency**2


def cycle_rate_response(case: str | AVCParameters, ratio: np.ndarray) -> np.ndarray:
    """``k3 z22(j omega)`` at ``omega = ratio * 2 pi/T``: the LG displacement over ``F2/k3`` (1).

    ``z22`` per newton (eq. 4.13-4.17); 1 at ``omega = 0`` before AVC. With the
    rule this curve is the same for every cycle time.
    """
    p = get_case(case)
    omega = np.asarray(ratio, dtype=float) * p.operating_frequency
    return p.k3 * frequency_response(avc_transfer_matrix(p, "newton"), omega, "z2", "F2")


@dataclasses.dataclass(frozen=True)
class AirSpring(ParameterSet):
    """Air spring of one cylinder (eq. 3.1-3.3) with the geometry of Table A.1.

    Parameters
    ----------
    bore, stroke : float
        Cylinder bore and maximum stroke, m (Table A.1: 76 mm, 69 mm).
    compression_ratio : float
        Maximum compression ratio, > 1 (Table A.1: 14); it fixes the crevice
        length ``l = stroke / (CR - 1)`` of eq. 3.2.
    trapped_length : float
        Distance from TDC at which the exhaust port closes, m (<= stroke):
        the port's top edge, 34.5 + 5.5 = 40 mm from TDC if Table A.1's
        "origin" is mid-stroke.
    p_atm : float
        Pressure of the trapped charge, Pa (eq. 3.1: atmospheric).
    polytropic_index : float
        The exponent ``k`` of eq. 3.1, 1 (1.4, air).
    """

    bore: float = param(POSITIVE, 0.076)
    stroke: float = param(POSITIVE, 0.069)
    compression_ratio: float = param(real(gt=1), 14.0)
    trapped_length: float = param(POSITIVE, AIR_SPRING_CHARGE["trapped_length"])
    p_atm: float = param(POSITIVE, AIR_SPRING_CHARGE["pressure"])
    polytropic_index: float = param(POSITIVE, AIR_SPRING_CHARGE["polytropic_index"])

    def _check(self) -> None:
        if self.trapped_length > self.stroke:
            raise ParameterError(f"AirSpring.trapped_length must be <= stroke ({self.stroke!r} m); "
                                 f"got {self.trapped_length!r}")

    @property
    def area(self) -> float:
        """Piston area ``A = pi bore^2 / 4``, m^2."""
        return math.pi * self.bore**2 / 4.0

    @property
    def crevice_length(self) -> float:
        """Equivalent crevice length ``l = stroke / (CR - 1)`` of eq. 3.2, m."""
        return self.stroke / (self.compression_ratio - 1.0)

    @property
    def K1(self) -> float:
        """``K1 = p_atm A`` of eq. 3.2, N."""
        return self.p_atm * self.area

    @property
    def K2(self) -> float:
        """``K2 = V_trapped / A = trapped_length + l`` of eq. 3.2, m."""
        return self.trapped_length + self.crevice_length

    @property
    def trapped_compression_ratio(self) -> float:
        """``(trapped_length + l) / l``, 1."""
        return self.K2 / self.crevice_length


#: Table A.1 geometry with the choices stated in :class:`AirSpring`.
_TABLE_A_1 = AirSpring()   # Table A.1's engine


def _positions(x, spring: AirSpring, owner: str) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    if np.any(x < 0) or np.any(x > spring.trapped_length):
        reject(owner, "x", f"a distance from TDC within 0..{spring.trapped_length:g} m (the "
               "charge is trapped only between TDC and the exhaust port)", x)
    return x


def air_spring_force(x, spring: AirSpring = _TABLE_A_1) -> np.ndarray:
    """Compression force of eq. 3.2, ``K1 (K2 / (x + l))^n``, N.

    ``x``: piston distance from TDC, m, between 0 and ``spring.trapped_length``.
    """
    x = _positions(x, spring, "air_spring_force")
    return spring.K1 * (spring.K2 / (x + spring.crevice_length)) ** spring.polytropic_index


def air_spring_stiffness(x, spring: AirSpring = _TABLE_A_1) -> np.ndarray:
    """Tangent stiffness ``-dF/dx = n F / (x + l)``, N/m: the ``k`` of eq. 3.4 about ``x`` (m).

    With the sign of a restoring spring, ``dF = -k dx``.
    """
    x = _positions(x, spring, "air_spring_stiffness")
    return spring.polytropic_index * air_spring_force(x, spring) / (x + spring.crevice_length)
