"""The reproduction ledger and its hypotheses as notebook tables."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

from lg_avc.audit.evidence import (
    LEDGER_CATEGORIES,
    STRENGTH_MEANINGS,
    HypothesisEntry,
    category_counts,
)
from lg_avc.audit.ledger import LedgerRow, status_counts
from lg_avc.audit.reproduction import STATUSES
from lg_avc.core.validation import checked, choice, instance, integer, optional, sequence, text
from lg_avc.presentation.tables import Table

__all__ = ["CHAPTER_ORDER", "ledger_table", "status_table", "strength_table", "hypotheses_table",
           "strength_meanings_table"]


#: The thesis order of the ledger's chapters (others follow in order of appearance).
CHAPTER_ORDER = ("Abstract", "III", "IV", "V", "VI", "VII", "Appendix A")


def _short(text: str, width: int | None) -> str:
    if width is None or len(text) <= width:
        return text
    return text[: width - 1].rstrip() + "…"


def _admits(row: LedgerRow) -> str:
    if row.admits is None:
        return ""
    return f"[{row.admits[0]:.4g}, {row.admits[1]:.4g}]"


@checked(
    rows=sequence(instance(LedgerRow), nonempty=False),
    title=optional(text()),
    reason_width=optional(integer(ge=2)),
)
def ledger_table(rows: Iterable[LedgerRow], title: str | None = None,
                 reason_width: int | None = None) -> Table:
    """The ledger rows as a :class:`lg_avc.presentation.tables.Table` for a notebook.

    Parameters
    ----------
    rows : iterable of LedgerRow
    title : str, optional
    reason_width : int, optional
        Truncate reasons to this many characters (with an ellipsis); the
        CSV always holds the full reason.
    """
    return Table(
        ["location", "case", "quantity", "printed", "reproduced", "explained", "unit",
         "tolerance", "admits", "status", "hypothesis", "reason"],
        [[r.location, r.case, r.quantity, r.printed, r.reproduced,
          None if math.isnan(r.explained) else r.explained, r.unit,
          None if math.isnan(r.tolerance) else r.tolerance, _admits(r), r.status,
          r.hypothesis, _short(r.reason, reason_width)] for r in rows],
        formats=["s", "s", "s", ".6g", ".6g", ".6g", "s", ".2g", "s", "s", "s", "s"],
        title=title,
    )


@checked(
    rows=sequence(instance(LedgerRow), nonempty=False),
    by=choice(('chapter', 'location', 'case', 'unit', 'status')),
    title=optional(text()),
)
def status_table(rows: Iterable[LedgerRow], by: str = "chapter", title: str | None = None) -> Table:
    """:func:`status_counts` as a table, with a total row."""
    counts = status_counts(rows, by)
    body = [[group] + [c[s] for s in STATUSES] + [sum(c.values())] for group, c in counts.items()]
    total = ["total"] + [sum(c[s] for c in counts.values()) for s in STATUSES]
    body.append(total + [sum(total[1:])])
    return Table([by] + list(STATUSES) + ["rows"], body,
                 formats=["s"] + ["d"] * (len(STATUSES) + 1), title=title)


_BY = choice(("chapter", "location", "case", "unit", "status"))
_ENTRIES = sequence(instance(HypothesisEntry), nonempty=False)


@checked(rows=sequence(instance(LedgerRow), nonempty=False), entries=_ENTRIES, by=_BY,
         order=optional(sequence(text(), nonempty=False)), title=optional(text()))
def strength_table(rows: Sequence[LedgerRow], entries: Sequence[HypothesisEntry],
                   by: str = "chapter", order: Sequence[str] | None = None,
                   title: str | None = None) -> Table:
    """Rows per status, "explained" split by the strength of its hypothesis, with a total row.

    Only the categories that occur are shown; ``order`` sorts the groups (default: chapters
    in :data:`CHAPTER_ORDER`).
    """
    counts = category_counts(rows, by, entries)
    if order is None:
        rank = {c: i for i, c in enumerate(CHAPTER_ORDER)}
        order = sorted(counts, key=lambda g: rank.get(g, len(rank)))
    groups = list(order)
    used = [c for c in LEDGER_CATEGORIES if any(counts[g][c] for g in groups)]
    body = [[g] + [counts[g][c] for c in used] + [sum(counts[g].values())] for g in groups]
    total = [sum(counts[g][c] for g in groups) for c in used]
    body.append(["total"] + total + [sum(total)])
    return Table([by] + used + ["rows"], body, formats=["s"] + ["d"] * (len(used) + 1),
                 title=title)


@checked(entries=_ENTRIES, title=optional(text()), statement_width=optional(integer(ge=2)))
def hypotheses_table(entries: Sequence[HypothesisEntry], title: str | None = None,
                     statement_width: int | None = None) -> Table:
    """One row per hypothesis: id, strength, how found, choices, what it explains."""
    return Table(
        ["id", "strength", "how found", "discrete choices", "continuous choices", "explains",
         "tried on", "not fitted to", "largest residual (last digits)", "chance fits",
         "rivals", "statement"],
        [[e.id, e.strength, e.hypothesis.how_found, e.hypothesis.discrete_choices,
          e.hypothesis.continuous_choices, len(e.explains), len(e.tried_on), len(e.predictions),
          None if math.isnan(e.largest_residual) else e.largest_residual,
          None if math.isnan(e.chance) else e.chance, ", ".join(e.rivals),
          _short(e.hypothesis.statement, statement_width)] for e in entries],
        formats=["s", "s", "s", "d", "d", "d", "d", "d", ".2g", ".2g", "s", "s"],
        title=title,
    )


@checked(title=optional(text()))
def strength_meanings_table(title: str | None = None) -> Table:
    """What each strength word means (the rule that computes it)."""
    return Table(["strength", "meaning"], [[k, v] for k, v in STRENGTH_MEANINGS.items()],
                 formats=["s", "s"], title=title)
