"""Display objects for symbolic results: an erratum's printed and derived forms
(:class:`ErratumReport`) and a list of labelled formulas (:class:`Formulas`),
as Markdown with LaTeX in a notebook and as plain text elsewhere.
"""

from __future__ import annotations

from lg_avc.audit.errata.base import Confirmation, Erratum
from lg_avc.audit.errata.compare import (
    differs,
    latex,
    plain_text,
    shown_latex,
    shown_text,
)
from lg_avc.core.validation import anything, checked, instance, pair, sequence, text

__all__ = ["ErratumReport", "Formulas"]


def _lhs(lhs: str) -> str:
    """``lhs = `` (or ``lhs `` if it already ends in a relation)."""
    if not lhs:
        return ""
    return f"{lhs} " if lhs.rstrip().endswith(("=", r"\iff", ":")) else f"{lhs} = "


@checked(entry=instance(Erratum))
class ErratumReport:
    """Markdown (with LaTeX) and plain-text rendering of one entry."""

    def __init__(self, entry: Erratum):
        self.entry = entry
        self.printed = entry.printed()
        self.derived = entry.derived()
        self.differs = differs(self.printed, self.derived, abs_tol=entry.tolerance)

    def _verdict(self) -> str:
        if isinstance(self.entry, Confirmation):
            return "agrees" if not self.differs else "DIFFERS (the confirmation no longer holds)"
        return "differs" if self.differs else "AGREES (the erratum no longer holds)"

    def _repr_markdown_(self) -> str:
        e = self.entry
        lhs = _lhs(e.lhs)
        return "\n".join([
            f"**{e.location}** ({e.chapter}) — {e.title} &nbsp; `{e.id}`",
            "",
            "Printed:",
            f"$$ {lhs}{shown_latex(self.printed)} $$",
            "Derived:",
            f"$$ {lhs}{shown_latex(self.derived)} $$",
            f"*Re-derived now:* printed {self._verdict()}. *How checked:* {e.check}",
            "",
            f"*Consequence* (impact: **{e.impact}**): {e.consequence}",
        ])

    def __repr__(self) -> str:
        e = self.entry
        return "\n".join([
            f"{e.id}: {e.location} ({e.chapter}) - {e.title}",
            f"  printed: {shown_text(self.printed)}",
            f"  derived: {shown_text(self.derived)}",
            f"  re-derived now: printed {self._verdict()}",
            f"  impact: {e.impact}",
        ])


@checked(
    items=sequence(pair(anything('a label or an expression'), increasing=False), nonempty=False),
    title=text(nonempty=False),
)
class Formulas:
    """A list of labelled sympy expressions: LaTeX in a notebook, text elsewhere.

    Parameters
    ----------
    items : sequence of (str, object)
        Label (LaTeX) and expression.
    title : str, optional
    """

    def __init__(self, items, title: str = ""):
        self.items = [(str(label), value) for label, value in items]
        self.title = title

    def _repr_markdown_(self) -> str:
        lines = [f"**{self.title}**", ""] if self.title else []
        lines += [f"$$ {_lhs(label)}{latex(value)} $$" for label, value in self.items]
        return "\n".join(lines)

    def __repr__(self) -> str:
        lines = [self.title] if self.title else []
        lines += [f"{label}: {plain_text(value)}" for label, value in self.items]
        return "\n".join(lines)

