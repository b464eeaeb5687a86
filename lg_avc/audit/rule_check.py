"""Every printed Table 4.1 stiffness and damping rate against the recovered parameter rule.
"""

from __future__ import annotations

import dataclasses

from lg_avc.audit.printed import PRINTED_VALUES, PrintedValue
from lg_avc.core.parameters import TABLE_4_1
from lg_avc.core.precision import printed_resolution
from lg_avc.core.validation import UnknownNameError, checked, instance, reject, sequence
from lg_avc.studies.methodology.rule import (
    RULE_FIELDS,
    THESIS_RULE,
    ParameterRule,
    table_4_1_rule,
)

__all__ = ["RuleCheck", "table_4_1_check"]


@dataclasses.dataclass(frozen=True)
class RuleCheck:
    """One printed Table 4.1 value against the rule.

    Attributes
    ----------
    key : str
        Ledger key (``table_4_1.<case>.<name>``).
    case, name : str
    printed : float
    rule : float
        Unrounded rule value.
    resolution : float
        Half a unit of the last printed digit.
    follows_rule : bool
        ``|printed - rule| <= resolution``.
    rounded_sum : float or None
        For ``k2`` only: printed ``k1`` + printed ``k3`` (the sum taken
        after rounding), which is how the printed 5BM ``k2`` was obtained.
    """

    key: str
    case: str
    name: str
    printed: float
    rule: float
    resolution: float
    follows_rule: bool
    rounded_sum: float | None = None

    @property
    def relative_deviation(self) -> float:
        """``(printed - rule) / rule``."""
        return (self.printed - self.rule) / self.rule

    @property
    def follows_rounded_sum(self) -> bool:
        """For ``k2``: the printed value is printed ``k1`` + printed ``k3`` to the last digit."""
        return self.rounded_sum is not None and abs(self.printed - self.rounded_sum) <= self.resolution


def _printed_row(case: str, values) -> dict[str, PrintedValue]:
    out = {}
    for name in RULE_FIELDS:
        key = f"table_4_1.{case.lower()}.{name}"
        matches = [v for v in values if v.key == key]
        if not matches:
            reject("table_4_1_check", "values", f"printed values with every Table 4.1 entry "
                   f"(no printed value {key!r})", len(values), UnknownNameError)
        out[name] = matches[0]
    return out


@checked(values=sequence(instance(PrintedValue), nonempty=False), rule=instance(ParameterRule))
def table_4_1_check(values=PRINTED_VALUES, rule: ParameterRule = THESIS_RULE) -> list[RuleCheck]:
    """Every printed Table 4.1 stiffness and damping rate against the rule.

    Parameters
    ----------
    values : iterable of PrintedValue
        Default: the printed values of :mod:`lg_avc.audit.printed`; pass a
        modified copy to see a changed printed value detected.
    """
    values = tuple(values)
    out = []
    for case, p in TABLE_4_1.items():
        printed = _printed_row(case, values)
        v = table_4_1_rule(p.cycle_time, p.M2, rule)
        for name in RULE_FIELDS:
            pv = printed[name]
            res = printed_resolution(pv.value)
            rule_value = getattr(v, name)
            rounded = (printed["k1"].value + printed["k3"].value) if name == "k2" else None
            out.append(RuleCheck(pv.key, case, name, pv.value, rule_value, res,
                                 abs(pv.value - rule_value) <= res, rounded))
    return out

