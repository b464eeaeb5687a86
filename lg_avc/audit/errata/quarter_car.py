"""Errata of Chapter V and Appendix E: every printed quarter-car matrix against the
one derived from its equations of motion.
"""

from __future__ import annotations

import dataclasses

import sympy as sp

from lg_avc.audit.errata.base import Erratum
from lg_avc.audit.symbolic.quarter_car import derived_matrices, printed_matrices
from lg_avc.core.validation import checked, text

__all__ = ["PrintedMatrix", "MATRIX_AUDIT", "ERRATA"]


@checked(location=text(), model=text(), name=text())
@dataclasses.dataclass(frozen=True)
class PrintedMatrix:
    """One printed Chapter V matrix with its derived counterpart."""

    location: str
    model: str
    name: str

    def printed(self):
        """The printed matrix (sympy)."""
        return printed_matrices(self.model)[self.name]

    def derived(self):
        """The matrix derived from the equations of motion (sympy)."""
        return derived_matrices(self.model)[self.name]

    def agrees(self) -> bool:
        """True if printed and derived are the same matrix.

        Entries are rational functions of the symbols, so ``cancel`` of the
        difference decides equality exactly (faster than ``simplify``, which
        :meth:`lg_avc.audit.errata.Erratum.holds` uses; the tests check both agree).
        """
        printed, derived = sp.Matrix(self.printed()), sp.Matrix(self.derived())
        if printed.shape != derived.shape:
            return False
        return all(sp.cancel(x) == 0 for x in printed - derived)


#: Every matrix Chapter V prints, in thesis order.
MATRIX_AUDIT: tuple[PrintedMatrix, ...] = (
    PrintedMatrix("Eq. 5.7", "[44] passive", "A0"),
    PrintedMatrix("Eq. 5.7", "[44] passive", "L"),
    PrintedMatrix("Eq. 5.9", "[44] semi-active", "A0"),
    PrintedMatrix("Eq. 5.9", "[44] semi-active", "B"),
    PrintedMatrix("Eq. 5.9", "[44] semi-active", "L"),
    PrintedMatrix("Eq. 5.9", "[44] semi-active", "Phi"),
    PrintedMatrix("Eq. 5.12", "[44] smart", "A0"),
    PrintedMatrix("Eq. 5.12", "[44] smart", "B"),
    PrintedMatrix("Eq. 5.12", "[44] smart", "L"),
    PrintedMatrix("Eq. 5.17", "[45]", "A"),
    PrintedMatrix("Eq. 5.17", "[45]", "B1"),
    PrintedMatrix("Eq. 5.17", "[45]", "B2"),
    PrintedMatrix("Eq. 5.20", "[46]", "A"),
    PrintedMatrix("Eq. 5.21", "[46]", "B1"),
    PrintedMatrix("Eq. 5.21", "[46]", "B2"),
    PrintedMatrix("Eq. 5.22", "[46]", "C"),
    PrintedMatrix("Eq. 5.23", "[46]", "D"),
)


def _audit_entry(location: str, name: str) -> PrintedMatrix:
    for entry in MATRIX_AUDIT:
        if entry.location == location and entry.name == name:
            return entry
    raise KeyError((location, name))  # pragma: no cover


def _riccati_printed():
    P, B, R = sp.MatrixSymbol("P", 4, 4), sp.MatrixSymbol("B", 4, 1), sp.MatrixSymbol("R", 1, 1)
    return sp.Matrix(P * B * R.I)


def _riccati_derived():
    P, B, R = sp.MatrixSymbol("P", 4, 4), sp.MatrixSymbol("B", 4, 1), sp.MatrixSymbol("R", 1, 1)
    return sp.Matrix(P * B * R.I * B.T * P)


#: Chapter V (and Appendix E) printed matrices that differ from the derived ones.
ERRATA: tuple[Erratum, ...] = (
    Erratum(
        id="eq5_7_passive_road_input",
        location="Eq. 5.7", chapter="V",
        title="Passive [44] model: the road-velocity column L has +1 in the tyre-deflection row",
        printed=_audit_entry("Eq. 5.7", "L").printed,
        derived=_audit_entry("Eq. 5.7", "L").derived,
        check="x3 = zu - zr (eq. 5.5) gives x3' = x4 - zr', so L3 = -1 (sympy, from eq. 5.1-5.2); "
              "eq. 5.9 prints -1 for the same model",
        consequence="With the printed L a constant road velocity leaves a permanent tyre "
                    "deflection 2 bt/kt per m/s instead of none, and the suspension-deflection "
                    "response changes sign; the derived L is used",
        impact="figure",
    ),
    Erratum(
        id="eq5_12_smart_road_input",
        location="Eq. 5.12", chapter="V",
        title="Smart [44] model: the same sign error in L as eq. 5.7",
        printed=_audit_entry("Eq. 5.12", "L").printed,
        derived=_audit_entry("Eq. 5.12", "L").derived,
        check="as for eq. 5.7: x3' = x4 - zr' (sympy)",
        consequence="as for eq. 5.7; the derived L is used",
        impact="figure",
    ),
    Erratum(
        id="eq5_17_sprung_damping_entry",
        location="Eq. 5.17", chapter="V",
        title="[45] state matrix: entry (1,1) printed -c_st/m_u instead of -c_st/m_s",
        printed=_audit_entry("Eq. 5.17", "A").printed,
        derived=_audit_entry("Eq. 5.17", "A").derived,
        check="eq. 5.15 divided by m_s, states (Zs', Zs, Zu', Zu) as implied by rows 2 and 4 "
              "(sympy)",
        consequence="The printed entry makes the sprung mass's own damping m_s/m_u times too "
                    "large and breaks the action-reaction symmetry of the damper; the derived "
                    "A is used for the LQR designs (Figure 5.13 draws both)",
        impact="figure",
    ),
    Erratum(
        id="appE_riccati_quadratic_term",
        location="Appendix E", chapter="Appendix E",
        title="Algebraic Riccati equation printed with P B R^-1 instead of P B R^-1 B' P",
        printed=_riccati_printed,
        derived=_riccati_derived,
        check="the ARE of the LQR problem (Appendix E's own gain K = R^-1 B' P); the printed "
              "term is n x r, not n x n",
        consequence="None on the results (control.lqr solves the correct equation; the "
                    "residual is checked in the tests)",
        impact="none",
    ),
)

