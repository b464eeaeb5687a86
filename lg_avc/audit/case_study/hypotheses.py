"""Hypotheses about the model the thesis simulated for Table 6.2.

A :class:`ModelHypothesis` applies stated corrections to Table 4.1 and
eq. 4.13 (``k2 = k1 + k3``, one damping coupling term left out of ``A``, ``c``
by the rule); :data:`HYPOTHESES` lists them cumulatively, in the order tried.
:func:`lg_system` gives the LG response of a table under a hypothesis.
"""

from __future__ import annotations

import dataclasses
import functools

import control as ct
import numpy as np

from lg_avc.assumptions import DAMPING_RATIO
from lg_avc.core.avc import (
    avc_state_space,
    before_avc_state_space,
)
from lg_avc.core.parameters import CASE_RULE, AVCParameters, get_case
from lg_avc.core.precision import round_significant
from lg_avc.core.validation import (
    POSITIVE,
    ParameterSet,
    checked,
    choice,
    flag,
    instance,
    integer,
    param,
    text,
)
from lg_avc.studies.case_study.features import TABLES, check_table
from lg_avc.studies.methodology.rule import rule_damping_rate

__all__ = ["damping_rule", "ModelHypothesis", "AS_PRINTED", "HYPOTHESES",
    "lg_system"]


#: Damping ratio of the parameter rule (Table 4.1 footnote: "zeta = 2 %").


@checked(p=CASE_RULE, zeta=POSITIVE, digits=integer(ge=1, le=17))
def damping_rule(p: AVCParameters | str, zeta: float = DAMPING_RATIO.value, digits: int = 3) -> float:
    """``c = 2 zeta sqrt(k2 M2)`` rounded to ``digits`` significant digits, N s/m.

    Our reading of the Table 4.1 footnote ("zeta = 2 %"); it gives the
    printed 3.26 N s/m for 3BM and 3BC (with ``k2 = k1 + k3``) and 5.13 N s/m
    for 5BM, where 5.113 is printed.
    """
    p = get_case(p)
    return round_significant(rule_damping_rate(p.k2, p.M2, zeta), digits)


_COUPLINGS = (None, "lg", "lm")


@dataclasses.dataclass(frozen=True)
class ModelHypothesis(ParameterSet):
    """A stated guess at what the author simulated, applied to Table 4.1.

    Attributes
    ----------
    name : str
        Short identifier.
    description : str
        One line for the ledger.
    k2_parallel : bool
        Use ``k2 = k1 + k3`` (section 4.1.1: "k2 is the equivalent spring
        coefficient of k1 and k3 in parallel"; holds for the printed 5BM row,
        not for 3BM/3BC where 266.16 is printed and k1 + k3 = 266.46).
    dropped_coupling : {None, "lg", "lm"}
        Leave one damping coupling term out of the state matrix: ``"lg"``
        drops ``+c z1'/M2`` from the LG row (``A[3, 1]`` of eq. 4.13),
        ``"lm"`` drops ``+c z2'/M1`` from the LM row (``A[1, 3]``). Both give
        the same ``z22`` (its numerator does not contain them and the
        determinant only their product, ``c^2 s^2``, and the sum
        ``c k2 s``).
    c_rule : bool
        Replace ``c`` by :func:`damping_rule` (applied after ``k2_parallel``).
    """

    name: str = param(text())
    description: str = param(text())
    k2_parallel: bool = param(flag(), False)
    dropped_coupling: str | None = param(choice(_COUPLINGS), None)
    c_rule: bool = param(flag(), False)

    @checked(p=CASE_RULE)
    def parameters(self, p: AVCParameters | str) -> AVCParameters:
        """Table 4.1 parameters as the hypothesis reads them."""
        p = get_case(p)
        if self.k2_parallel:
            p = p.replace(k2=p.k1 + p.k3)
        if self.c_rule:
            p = p.replace(c=damping_rule(p))
        return p

    @checked(p=CASE_RULE)
    def damping_matrix(self, p: AVCParameters | str) -> np.ndarray:
        """The damping matrix the hypothesis simulates (eq. 4.5 with a term dropped)."""
        p = self.parameters(p)
        C = p.c * np.array([[1.0, -1.0], [-1.0, 1.0]])
        if self.dropped_coupling == "lg":
            C[1, 0] = 0.0
        elif self.dropped_coupling == "lm":
            C[0, 1] = 0.0
        return C

    @checked(p=CASE_RULE)
    def after_avc(self, p: AVCParameters | str) -> ct.StateSpace:
        """State space of eq. 4.13-4.17 under the hypothesis (thesis input scaling)."""
        p = self.parameters(p)
        return avc_state_space(p, damping=self.damping_matrix(p))

    @checked(p=CASE_RULE)
    def summary(self, p: AVCParameters | str) -> str:
        """The hypothesis applied to one case, in a few words with its numbers."""
        q = self.parameters(p)
        parts = []
        if self.k2_parallel:
            parts.append(f"k2 = k1 + k3 = {q.k2:.2f} N/m")
        if self.dropped_coupling == "lg":
            parts.append("c z1'/M2 missing from A")
        elif self.dropped_coupling == "lm":
            parts.append("c z2'/M1 missing from A")
        if self.c_rule:
            parts.append(f"c = {q.c:g} N s/m (2({DAMPING_RATIO.value:g})sqrt(k2 M2), 3 digits)")
        return ", ".join(parts) if parts else self.description

    @checked(p=CASE_RULE)
    def before_avc(self, p: AVCParameters | str) -> ct.StateSpace:
        """Appendix A state space (eq. A.6, A.7) under the hypothesis."""
        return before_avc_state_space(self.parameters(p))


#: The model exactly as printed (Table 4.1, eq. 4.13).
AS_PRINTED = ModelHypothesis("as printed", "Table 4.1 and eq. 4.13 as printed")


#: Cumulative hypotheses for the after-AVC magnitudes, in the order tried.
HYPOTHESES: tuple[ModelHypothesis, ...] = (
    ModelHypothesis("k2 = k1 + k3", "Table 4.1's k2 read as k1 + k3", k2_parallel=True),
    ModelHypothesis("+ c z1' dropped", "k2 = k1 + k3 and the c z1'/M2 term missing from the "
                    "LG row of A (eq. 4.13)", k2_parallel=True, dropped_coupling="lg"),
    ModelHypothesis("+ c rule", f"k2 = k1 + k3, c z1'/M2 missing, and c = 2({DAMPING_RATIO.value:g})sqrt(k2 M2) "
                    "to 3 digits", k2_parallel=True, dropped_coupling="lg", c_rule=True),
)


@checked(table=choice(TABLES), case=CASE_RULE, hypothesis=instance(ModelHypothesis))
def lg_system(table: str, case: AVCParameters | str,
              hypothesis: ModelHypothesis = AS_PRINTED) -> ct.StateSpace:
    """The LG response of a table as a SISO system, thesis input scaling.

    ``"6.1"``: ``z2`` per unit ``F2`` before AVC (eq. A.6, A.7);
    ``"6.2"``: ``z22`` after AVC (eq. 4.13-4.17, output ``z2``, input ``F2``).
    """
    check_table(table)
    return _lg_system(table, get_case(case), hypothesis)


@functools.lru_cache(maxsize=None)
def _lg_system(table: str, p: AVCParameters, hypothesis: ModelHypothesis) -> ct.StateSpace:
    if table == "6.1":
        return hypothesis.before_avc(p)
    return hypothesis.after_avc(p)[1, 1]

