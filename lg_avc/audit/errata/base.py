"""The erratum record: a printed form, its derivation, how it was checked and
what it changes.

:class:`Erratum` carries two callables, ``printed`` and ``derived``;
:meth:`Erratum.holds` re-derives both and confirms they still differ, so the
list cannot drift from the algebra. A :class:`Confirmation` is a printed form
checked the same way and found to agree.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import Any

from lg_avc.audit.errata.compare import differs, latex
from lg_avc.core.validation import (
    NONNEGATIVE,
    ParameterSet,
    choice,
    function,
    param,
    text,
)

__all__ = ["IMPACTS", "Erratum", "Confirmation"]


#: What an erratum does to the thesis's results, mildest first.
IMPACTS = ("none", "number", "figure", "conclusion", "unassessed")


@dataclasses.dataclass(frozen=True)
class Erratum(ParameterSet):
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
    lhs : str, optional
        LaTeX of the quantity both forms give (shown as ``lhs = ...``).
    tolerance : float, optional
        Absolute tolerance for numbers (the printed resolution); default 0.
    impact : str, optional
        One of :data:`IMPACTS`: ``"none"`` (a misprint no result depends
        on), ``"number"`` (a printed number is off), ``"figure"`` (a printed
        figure is affected), ``"conclusion"`` (a stated conclusion does not
        follow); default ``"unassessed"``.

    Raises
    ------
    ParameterError
        For an empty ``id`` or an unknown ``impact``.
    """

    id: str = param(text())
    location: str = param(text())
    chapter: str = param(text())
    title: str = param(text())
    printed: Callable[[], Any] = param(function())
    derived: Callable[[], Any] = param(function())
    check: str = param(text())
    consequence: str = param(text())
    lhs: str = param(text(nonempty=False), "")
    tolerance: float = param(NONNEGATIVE, 0.0)
    impact: str = param(choice(IMPACTS), "unassessed")

    def holds(self) -> bool:
        """Re-derive and confirm the printed form still differs."""
        return differs(self.printed(), self.derived(), abs_tol=self.tolerance)

    def printed_latex(self) -> str:
        """LaTeX of the printed form."""
        return latex(self.printed())

    def derived_latex(self) -> str:
        """LaTeX of the derived form."""
        return latex(self.derived())



@dataclasses.dataclass(frozen=True)
class Confirmation(Erratum):
    """A printed form checked like an erratum and found to agree."""

    impact: str = param(choice(IMPACTS), "none")

    def agrees(self) -> bool:
        """Re-derive and confirm the printed form equals the derived one."""
        return not self.holds()

