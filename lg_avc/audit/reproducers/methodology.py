"""Ledger reproducers of Chapter III and Table 4.1: the parameter rule and the
impact forces of section 3.3.

Table 4.1 has no independent reproduction: the thesis gives no formula, so
every entry is computed under the inferred rule (hypothesis
``table_4_1_rule``); the 5BM k2 is the sum of the printed k1 and k3
(``k2_printed_sum``). The impact forces of section 3.3 are inputs read off
measured profiles; the eq. 3.6 estimate is shown for comparison only.
"""

from __future__ import annotations

import math

from lg_avc.assumptions import DAMPING_RATIO
from lg_avc.audit.printed import PrintedValue
from lg_avc.audit.reproduction import Explanation, Reproduction
from lg_avc.core.parameters import TABLE_4_1
from lg_avc.core.precision import printed_resolution
from lg_avc.studies.methodology.impact import harmonic_impact_force
from lg_avc.studies.methodology.rule import RULE_FIELDS, table_4_1_rule

__all__ = ["REPRODUCERS"]


def _table_4_1_reproducer(pv: PrintedValue) -> Reproduction:
    _, case, name = pv.key.split(".")
    case = case.upper()
    p = TABLE_4_1[case]
    v = table_4_1_rule(p.cycle_time, p.M2)
    tol = printed_resolution(pv.value)
    explanations: list[Explanation] = []
    note = ("rule: k1 = 2 (7.1/2.9)/T^2, k3 = 2*4/T^2, k2 = k1 + k3, c = 2 zeta sqrt(k2 M2), "
            f"T = {p.cycle_time:g} s")
    if name == "k2":
        explanations.append(Explanation(
            "k2 = printed k1 + printed k3 (the sum taken after rounding k1 and k3 to the "
            "printed digits)", p.k1 + p.k3, "k2_printed_sum"))
    if name == "c":
        explanations += [
            Explanation("c = 2 zeta sqrt(k2 M2) with the printed k2", 2 * DAMPING_RATIO.value * math.sqrt(p.k2 * p.M2)),
            Explanation("c scaled from the printed 3BM value as 1/T",
                        TABLE_4_1["3BM"].c * TABLE_4_1["3BM"].cycle_time / p.cycle_time),
            Explanation("zeta = 0.02032, the measured value quoted in section 2.8",
                        2 * 0.02032 * math.sqrt(v.k2 * p.M2)),
        ]
    return Reproduction(getattr(v, name), tol, tuple(explanations), note,
                        hypothesis="table_4_1_rule")


def _section_3_3_reproducer(pv: PrintedValue) -> Reproduction:
    case = pv.key.split(".")[1].upper()
    peak = harmonic_impact_force(case)
    return Reproduction(
        peak, printed_resolution(pv.value),
        (Explanation("mean |m_PRA a| over a cycle of the harmonic motion (2/pi of the peak)",
                     2.0 / math.pi * peak),),
        note=("value shown: eq. 3.6 peak for a harmonic PRA motion, m_PRA = 5 kg, 60 mm "
              "travel, at 2 pi/T"),
    )


#: Ledger reproducers (see lg_avc.audit.reproduction).
REPRODUCERS: dict = {
    **{f"table_4_1.{case.lower()}.{name}": _table_4_1_reproducer
       for case in TABLE_4_1 for name in RULE_FIELDS},
    **{f"section_3_3.{case.lower()}.impact_force": _section_3_3_reproducer for case in TABLE_4_1},
}

