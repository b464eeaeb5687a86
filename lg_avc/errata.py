"""The errata audit: where the thesis's printed equations and tables differ
from what its own equations of motion and parameter rules give.

Each :class:`Erratum` carries two callables: ``printed`` returns the printed
form (a sympy object or number transcribed from the thesis, the only typed
part) and ``derived`` returns what the equations of motion give (derived with
sympy or computed by the model, never typed). :meth:`Erratum.holds` compares
the two, so a test can re-derive every entry and the list cannot drift from
the algebra.

Entries of Chapter V live next to their models in :mod:`lg_avc.quarter_car`
(its ``ERRATA`` tuple); :func:`all_errata` collects them.

(Placeholder: the Chapter III/IV/VI/Appendix A entries are filled by the
errata issue.)
"""

from __future__ import annotations

import dataclasses
import importlib
from collections.abc import Callable
from typing import Any

__all__ = ["Erratum", "ERRATA", "ERRATA_MODULES", "all_errata", "differs"]

#: Modules whose ``ERRATA`` tuple is collected by :func:`all_errata`.
ERRATA_MODULES = ("lg_avc.quarter_car",)


def differs(printed: Any, derived: Any, rel_tol: float = 1e-9) -> bool:
    """True if the printed form differs from the derived one.

    Numbers are compared with a relative tolerance; sympy expressions and
    matrices by simplifying their difference.
    """
    import sympy

    if isinstance(printed, (int, float)) and isinstance(derived, (int, float)):
        return abs(printed - derived) > rel_tol * max(abs(printed), abs(derived), 1e-300)
    p, d = sympy.sympify(printed), sympy.sympify(derived)
    if isinstance(p, sympy.MatrixBase) or isinstance(d, sympy.MatrixBase):
        p, d = sympy.Matrix(p), sympy.Matrix(d)
        if p.shape != d.shape:
            return True
        return not all(sympy.simplify(x) == 0 for x in (p - d))
    return sympy.simplify(p - d) != 0


@dataclasses.dataclass(frozen=True)
class Erratum:
    """One discrepancy between the printed thesis and its own equations.

    Attributes
    ----------
    id : str
        Stable identifier, e.g. ``"eq4_8_constant_term"``.
    location : str
        Equation, table or section number ("Eq. 4.8").
    chapter : str
        Roman numeral, "Abstract" or "Appendix A".
    title : str
        One line.
    printed : callable
        ``printed()`` returns the printed form (sympy object or number).
    derived : callable
        ``derived()`` returns the form derived from the equations of motion.
    check : str
        How it was checked.
    consequence : str
        What it changes: a figure, a number, a conclusion, or nothing.
    """

    id: str
    location: str
    chapter: str
    title: str
    printed: Callable[[], Any]
    derived: Callable[[], Any]
    check: str
    consequence: str

    def holds(self) -> bool:
        """Re-derive and confirm the printed form still differs."""
        return differs(self.printed(), self.derived())

    def printed_latex(self) -> str:
        """LaTeX of the printed form."""
        import sympy

        return sympy.latex(self.printed())

    def derived_latex(self) -> str:
        """LaTeX of the derived form."""
        import sympy

        return sympy.latex(self.derived())


#: Chapter III, IV, VI and Appendix A entries.
ERRATA: tuple[Erratum, ...] = ()

#: Reproducers for ledger rows owned by the audit (see lg_avc.reproduction).
REPRODUCERS: dict = {}


def all_errata() -> tuple[Erratum, ...]:
    """Every erratum: :data:`ERRATA` and those of :data:`ERRATA_MODULES`."""
    collected = list(ERRATA)
    for name in ERRATA_MODULES:
        collected += list(getattr(importlib.import_module(name), "ERRATA", ()))
    return tuple(collected)
