"""Where Table 4.1 comes from: the parameter rule of section 4.1.4.

Section 4.1.4 says the stiffnesses and the damping rate of Table 4.1 were
"calculated based on the mass ratio, damping ratio and time for a complete
single full cycle" without giving the formula. The rule that reproduces the
printed digits is::

    k1 = 2 r_LM / T^2,   r_LM = LM block / forcer   = 7.1/2.9
    k3 = 2 r_LG / T^2,   r_LG = LG block / PRA      = 4   (PRA/LG block = 1/4)
    k2 = k1 + k3                  ("k1 and k3 in parallel", section 4.1.1)
    c  = 2 zeta sqrt(k2 M2),      zeta = 0.02

with ``T`` the cycle time of Figures 3.3-3.5. ``2 m / T^2`` is the
constant-acceleration relation (``x = a T^2/2``, ``F = m a = k x``) with the
dimensionless mass ratio standing in for a mass in kg, so the "stiffnesses"
carry no hardware information: every frequency of the model is a fixed
fraction of the engine's cycle rate ``2 pi / T``. The rule is inferred (the
thesis never states it).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from lg_avc.assumptions import DAMPING_RATIO, MASS_SPLIT, TABLE_4_1_RULE
from lg_avc.core.avc import avc_transfer_matrix
from lg_avc.core.modal import undamped_modes
from lg_avc.core.parameters import OPERATING_CASE_RULE, AVCParameters, get_case
from lg_avc.core.resonance import oscillatory_roots
from lg_avc.core.validation import POSITIVE, ParameterError, ParameterSet, checked, instance, param

__all__ = ["ParameterRule", "THESIS_RULE", "RuleValues", "rule_damping_rate", "table_4_1_rule",
    "rule_parameters", "rule_consequences", "RULE_FIELDS"]


RULE_FIELDS = ("k1", "k2", "k3", "c")


@dataclasses.dataclass(frozen=True)
class ParameterRule(ParameterSet):
    """Inputs of the Table 4.1 rule (section 4.1.4).

    Parameters
    ----------
    lg_block_over_pra : float
        LG engine block mass over PRA mass, 1 ("PRA/LG engine block = 1/4").
    lm_block_over_forcer : float
        LM block mass over forcer mass, 1 ("'forcer'/LM block = 2.9/7.1").
    zeta : float
        Damping ratio, 1 (2 %, section 2.8).
    factor : float
        The 2 of ``k = 2 r / T^2`` (constant acceleration, ``x = a T^2/2``).

    Raises
    ------
    ParameterError
        If a field is not a finite real number > 0.
    """

    lg_block_over_pra: float = param(POSITIVE, MASS_SPLIT["lg_block_over_pra"])
    lm_block_over_forcer: float = param(POSITIVE, MASS_SPLIT["lm_block_over_forcer"])
    zeta: float = param(POSITIVE, DAMPING_RATIO.value)
    factor: float = param(POSITIVE, TABLE_4_1_RULE.value)




#: The rule with the thesis's ratios and zeta.
THESIS_RULE = ParameterRule()


@dataclasses.dataclass(frozen=True)
class RuleValues:
    """Stiffnesses (N/m, numerically) and damping rate (N s/m) from the rule."""

    cycle_time: float
    k1: float
    k2: float
    k3: float
    c: float


@checked(k2=POSITIVE, M2=POSITIVE, zeta=POSITIVE)
def rule_damping_rate(k2: float, M2: float, zeta: float = DAMPING_RATIO.value) -> float:
    """The damping part of the rule, ``c = 2 zeta sqrt(k2 M2)``, N s/m.

    ``k2`` in N/m, ``M2`` in kg, ``zeta`` dimensionless (all > 0).
    """
    owner = "rule_damping_rate"
    return 2.0 * POSITIVE(owner, "zeta", zeta) * math.sqrt(POSITIVE(owner, "k2", k2)
                                                  * POSITIVE(owner, "M2", M2))


@checked(cycle_time=POSITIVE, M2=POSITIVE, rule=instance(ParameterRule))
def table_4_1_rule(cycle_time: float, M2: float = 25.0,
                   rule: ParameterRule = THESIS_RULE) -> RuleValues:
    """Table 4.1's ``k1, k2, k3, c`` for a cycle time (the rule of the module docstring).

    Parameters
    ----------
    cycle_time : float
        Duration of one PRA cycle ``T``, s (> 0).
    M2 : float
        LG mass, kg (> 0), in ``c = 2 zeta sqrt(k2 M2)``.
    rule : ParameterRule

    Returns
    -------
    RuleValues
        Unrounded values.

    Raises
    ------
    ParameterError
        For a cycle time or mass that is not a finite number > 0.
    """
    T = POSITIVE("table_4_1_rule", "cycle_time", cycle_time)
    M2 = POSITIVE("table_4_1_rule", "M2", M2)
    if not isinstance(rule, ParameterRule):
        raise ParameterError(f"rule must be a ParameterRule; got {type(rule).__name__}")
    k1 = rule.factor * rule.lm_block_over_forcer / T**2
    k3 = rule.factor * rule.lg_block_over_pra / T**2
    k2 = k1 + k3
    return RuleValues(T, k1, k2, k3, rule_damping_rate(k2, M2, rule.zeta))


@checked(case=OPERATING_CASE_RULE, rule=instance(ParameterRule))
def rule_parameters(case: str | AVCParameters, rule: ParameterRule = THESIS_RULE) -> AVCParameters:
    """A Table 4.1 case with ``k1, k2, k3, c`` replaced by the unrounded rule values."""
    p = get_case(case)
    if p.cycle_time is None:
        raise ParameterError("rule_parameters needs AVCParameters.cycle_time > 0 s")
    v = table_4_1_rule(p.cycle_time, p.M2, rule)
    return p.replace(k1=v.k1, k2=v.k2, k3=v.k3, c=v.c)


@checked(case=OPERATING_CASE_RULE)
def rule_consequences(case: str) -> dict[str, dict[str, np.ndarray]]:
    """What the printed values that break the rule change in the model.

    Returns
    -------
    dict
        ``{"printed": {...}, "rule": {...}}``, each with ``poles`` (the
        upper-half-plane pole of each mode, lowest frequency first, 1/s), ``natural_frequencies`` (rad/s), ``lg_zero``
        (``|zero|`` of ``z22``, the undamped anti-resonance ``sqrt((k1 + k2)/M1)``, rad/s).
    """
    out = {}
    for label, p in (("printed", get_case(case)), ("rule", rule_parameters(case))):
        G = avc_transfer_matrix(p, "newton")
        zeros = G[1, 1].zeros()
        out[label] = {
            "poles": oscillatory_roots(G[1, 1].poles()),
            "natural_frequencies": undamped_modes(p).frequencies,
            "lg_zero": float(np.max(np.abs(zeros))),
        }
    return out

