"""The reproduction ledger as notebook tables."""

from __future__ import annotations

import math
from collections.abc import Iterable

from lg_avc.audit.ledger import LedgerRow, status_counts
from lg_avc.audit.reproduction import STATUSES
from lg_avc.core.validation import checked, choice, instance, integer, optional, sequence, text
from lg_avc.presentation.tables import Table

__all__ = ["ledger_table", "status_table"]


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
    def short(text: str) -> str:
        if reason_width is None or len(text) <= reason_width:
            return text
        return text[: reason_width - 1].rstrip() + "…"

    return Table(
        ["location", "case", "quantity", "printed", "reproduced", "explained", "unit",
         "tolerance", "status", "reason"],
        [[r.location, r.case, r.quantity, r.printed, r.reproduced,
          None if math.isnan(r.explained) else r.explained, r.unit, r.tolerance, r.status,
          short(r.reason)] for r in rows],
        formats=["s", "s", "s", ".6g", ".6g", ".6g", "s", ".2g", "s", "s"],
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

