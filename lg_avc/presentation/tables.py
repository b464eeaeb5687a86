"""Tables for the notebooks: Markdown in JupyterLab, aligned plain text elsewhere.

A :class:`Table` formats every number by an explicit format specification, so outputs are
stable (and nbval's comparison of the plain text exact). Built on it: the choices a
notebook makes where the thesis is silent, the reproduction ledger, its hypotheses and
its counts; beside it the symbolic displays of an erratum (:class:`ErratumReport`) and of
labelled formulas (:class:`Formulas`).
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Iterable, Sequence

from lg_avc import assumptions
from lg_avc.audit.errata import Confirmation, Erratum, differs, latex, plain_text
from lg_avc.audit.ledger import LEDGER_CATEGORIES, category_counts
from lg_avc.core.validation import checked, choice

__all__ = ["Table", "choices_table", "ledger_table", "strength_table", "hypotheses_table",
           "ErratumReport", "Formulas"]


def _format_value(value, spec: str = ".4g") -> str:
    """One cell: numbers with ``spec``, ``None`` as an em dash, the rest as ``str``.

    ``"<FLOOR:SPEC"`` (``"<1e-10:.1e"``) prints a number below ``FLOOR`` in magnitude as
    ``"< FLOOR"``: a residual that is zero up to rounding has no stable digits.
    """
    if spec.startswith("<"):
        floor_text, _, spec = spec[1:].partition(":")
        spec = spec or ".4g"
        if isinstance(value, (int, float, complex)) or hasattr(value, "__float__"):
            if not isinstance(value, bool) and abs(value) < float(floor_text):
                return f"< {floor_text}"
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, complex):
        real, imag = _format_value(value.real, spec), _format_value(abs(value.imag), spec)
        sign = "-" if value.imag < 0 and _format_value(value.imag, spec) != imag else "+"
        return f"{real} {sign} {imag}j"
    if isinstance(value, numbers.Integral) and spec.endswith("d"):
        return f"{int(value):{spec}}"
    if isinstance(value, (int, float)) or hasattr(value, "__float__"):
        x = float(value)
        if math.isinf(x):
            return "∞" if x > 0 else "-∞"
        if math.isnan(x):
            return "n/a"
        text = f"{x:{spec}}"
        try:                      # a zero is printed one way: no "-0.000"
            return f"{0.0:{spec}}" if float(text.rstrip("%")) == 0.0 else text
        except ValueError:
            return text
    return str(value)


class Table:
    """A titled table of rows; ``formats`` holds one format spec per column (default
    ``".4g"``) for the numeric cells."""

    def __init__(self, header: Sequence[str], rows: Sequence[Sequence], formats=None,
                 title: str | None = None):
        self.header = list(header)
        self.formats = list(formats) if formats is not None else [".4g"] * len(self.header)
        if len(self.formats) != len(self.header) or any(len(r) != len(self.header) for r in rows):
            raise ValueError(f"Table: every row and the formats need one entry per column "
                             f"({len(self.header)})")
        self.cells = [[_format_value(v, f) for v, f in zip(row, self.formats)] for row in rows]
        self.title = title

    def _repr_markdown_(self) -> str:
        esc = [[c.replace("|", "\\|") for c in row] for row in [self.header] + self.cells]
        lines = [f"**{self.title}**", ""] if self.title else []
        lines.append("| " + " | ".join(esc[0]) + " |")
        lines.append("|" + "|".join("---" for _ in self.header) + "|")
        lines += ["| " + " | ".join(row) + " |" for row in esc[1:]]
        return "\n".join(lines)

    def __repr__(self) -> str:
        widths = [max(len(c) for c in column) for column in zip(self.header, *self.cells)]
        fmt = lambda row: "  ".join(c.ljust(w) for c, w in zip(row, widths)).rstrip()  # noqa: E731
        lines = [self.title] if self.title else []
        lines += [fmt(self.header), fmt(["-" * w for w in widths])] + [fmt(r) for r in self.cells]
        return "\n".join(lines)


@checked(part=choice(assumptions.PARTS))
def choices_table(part: str) -> Table:
    """The choices a part of the workbook makes where the thesis is silent, from
    :mod:`lg_avc.assumptions`: a thesis chapter (``"III"`` ... ``"VII"``), ``"audit"``,
    ``"explorers"`` or ``"design"``."""
    return Table(["input", "thesis", "chosen here", "why"],
                 [[a.topic, a.thesis, a.choice, a.reason or "—"]
                  for a in assumptions.REGISTER if part in a.parts],
                 formats=["s"] * 4, title="Choices where the thesis is silent (lg_avc.assumptions)")


def _short(text: str, width: int | None) -> str:
    return text if width is None or len(text) <= width else text[: width - 1].rstrip() + "…"


def _nan_as_none(x: float):
    return None if math.isnan(x) else x


def ledger_table(rows: Iterable, title: str | None = None,
                 reason_width: int | None = None) -> Table:
    """The ledger rows as a table; reasons cut to ``reason_width`` characters (the CSV
    holds them in full)."""
    return Table(
        ["location", "case", "quantity", "printed", "reproduced", "explained", "unit",
         "tolerance", "admits", "status", "hypothesis", "reason"],
        [[r.location, r.case, r.quantity, r.printed, r.reproduced, _nan_as_none(r.explained),
          r.unit, _nan_as_none(r.tolerance),
          "" if r.admits is None else f"[{r.admits[0]:.4g}, {r.admits[1]:.4g}]", r.status,
          r.hypothesis, _short(r.reason, reason_width)] for r in rows],
        formats=["s", "s", "s", ".6g", ".6g", ".6g", "s", ".2g", "s", "s", "s", "s"],
        title=title,
    )


#: The thesis order of the ledger's chapters (others follow in order of appearance).
_CHAPTER_ORDER = ("Abstract", "III", "IV", "V", "VI", "VII", "Appendix A")


def strength_table(rows: Sequence, entries: Sequence,
                   by: str = "chapter", order: Sequence[str] | None = None,
                   title: str | None = None) -> Table:
    """Rows per status, "explained" split by the strength of its hypothesis, with a total row.

    Only the categories that occur are shown; ``order`` sorts the groups (default: the
    chapters in thesis order).
    """
    counts = category_counts(rows, by, entries)
    if order is None:
        rank = {c: i for i, c in enumerate(_CHAPTER_ORDER)}
        order = sorted(counts, key=lambda g: rank.get(g, len(rank)))
    groups = list(order)
    used = [c for c in LEDGER_CATEGORIES if any(counts[g][c] for g in groups)]
    body = [[g] + [counts[g][c] for c in used] + [sum(counts[g].values())] for g in groups]
    total = [sum(counts[g][c] for g in groups) for c in used]
    body.append(["total"] + total + [sum(total)])
    return Table([by] + used + ["rows"], body, formats=["s"] + ["d"] * (len(used) + 1),
                 title=title)


def hypotheses_table(entries: Sequence, title: str | None = None,
                     statement_width: int | None = None) -> Table:
    """One row per hypothesis: id, strength, how found, choices, what it explains."""
    return Table(
        ["id", "strength", "how found", "discrete choices", "continuous choices", "explains",
         "tried on", "not fitted to", "largest residual (last digits)", "chance fits",
         "rivals", "statement"],
        [[e.id, e.strength, e.hypothesis.how_found, e.hypothesis.discrete_choices,
          e.hypothesis.continuous_choices, len(e.explains), len(e.tried_on), len(e.predictions),
          _nan_as_none(e.largest_residual), _nan_as_none(e.chance), ", ".join(e.rivals),
          _short(e.hypothesis.statement, statement_width)] for e in entries],
        formats=["s", "s", "s", "d", "d", "d", "d", "d", ".2g", ".2g", "s", "s"],
        title=title,
    )


def _lhs(lhs: str) -> str:
    """``lhs = `` (or ``lhs `` if it already ends in a relation)."""
    if not lhs:
        return ""
    return f"{lhs} " if lhs.rstrip().endswith(("=", r"\iff", ":")) else f"{lhs} = "


def _shown_latex(value) -> str:
    """:func:`~lg_avc.audit.errata.latex`, or a note of its length when longer than 2500
    characters."""
    out = latex(value)
    if len(out) > 2500:
        return rf"\text{{(an expression of {len(out)} characters; evaluate the entry to see it)}}"
    return out


def _shown_text(value) -> str:
    """:func:`~lg_avc.audit.errata.plain_text`, cut at 1200 characters."""
    out = plain_text(value)
    return out if len(out) <= 1200 else out[:1200] + f" ... ({len(out)} characters)"


class ErratumReport:
    """An erratum's printed and derived forms: Markdown with LaTeX, or plain text."""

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
            f"$$ {lhs}{_shown_latex(self.printed)} $$",
            "Derived:",
            f"$$ {lhs}{_shown_latex(self.derived)} $$",
            f"*Re-derived now:* printed {self._verdict()}. *How checked:* {e.check}",
            "",
            f"*Consequence* (impact: **{e.impact}**): {e.consequence}",
        ])

    def __repr__(self) -> str:
        e = self.entry
        return "\n".join([
            f"{e.id}: {e.location} ({e.chapter}) - {e.title}",
            f"  printed: {_shown_text(self.printed)}",
            f"  derived: {_shown_text(self.derived)}",
            f"  re-derived now: printed {self._verdict()}",
            f"  impact: {e.impact}",
        ])


class Formulas:
    """Labelled sympy expressions ``items = [(label, expression), ...]``: LaTeX in a
    notebook, text elsewhere."""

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
