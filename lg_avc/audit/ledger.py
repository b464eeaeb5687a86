"""The reproduction ledger: every printed value against the model.

One :class:`LedgerRow` per entry of :data:`lg_avc.audit.printed.PRINTED_VALUES`.
The reproduced value comes from the value's reproducer in
:data:`lg_avc.audit.registry.REPRODUCERS`; the status is computed by
:func:`lg_avc.audit.reproduction.judge`, never typed.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import math
from collections.abc import Callable, Iterable, Mapping

from lg_avc.audit.printed import PRINTED_VALUES, PrintedValue
from lg_avc.audit.registry import REPRODUCERS
from lg_avc.audit.reproduction import STATUSES, accepted_explanation, judge
from lg_avc.core.validation import (
    UnknownNameError,
    checked,
    choice,
    instance,
    mapping,
    optional,
    path,
    reject,
    sequence,
)

__all__ = ["LedgerRow", "ledger", "ledger_csv", "write_ledger_csv", "status_counts"]


@dataclasses.dataclass(frozen=True)
class LedgerRow:
    """One ledger row (see the module docstring).

    ``explained`` is the value computed under the accepted hypothesis of an
    ``explained`` row (NaN otherwise).
    """

    key: str
    location: str
    chapter: str
    quantity: str
    case: str
    printed: float
    reproduced: float
    unit: str
    tolerance: float
    status: str
    reason: str
    explained: float = math.nan

    @property
    def difference(self) -> float:
        """``reproduced - printed`` in the printed unit."""
        return self.reproduced - self.printed



#: Ledger rows (a sequence of LedgerRow).
_ROWS = sequence(instance(LedgerRow), nonempty=False)

@checked(values=sequence(instance(PrintedValue), nonempty=False), registry=optional(mapping()))
def ledger(
    values: Iterable[PrintedValue] = PRINTED_VALUES,
    registry: Mapping[str, Callable] | None = None,
) -> list[LedgerRow]:
    """One :class:`LedgerRow` per printed value.

    Parameters
    ----------
    values : iterable of PrintedValue
        Default: every value the thesis prints. Pass a modified copy to see
        how the status follows the printed value.
    registry : mapping, optional
        Key -> reproducer ``f(printed) -> Reproduction``; default
        :data:`lg_avc.audit.registry.REPRODUCERS`.

    Raises
    ------
    KeyError
        For a printed value with no reproducer in ``registry``.
    """
    registry = REPRODUCERS if registry is None else registry
    rows = []
    for pv in values:
        try:
            fn = registry[pv.key]
        except KeyError:
            reject("ledger", "registry", "a registry with a reproducer for every printed value "
                   f"(no reproducer is registered for {pv.key!r})", sorted(registry)[:3],
                   UnknownNameError)
        rep = fn(pv)
        status, reason = judge(pv, rep)
        accepted = accepted_explanation(pv, rep)
        rows.append(LedgerRow(pv.key, pv.location, pv.chapter, pv.quantity, pv.case,
                              pv.value, float(rep.value), pv.unit, float(rep.tolerance),
                              status, reason,
                              math.nan if accepted is None else float(accepted.value)))
    return rows


_COLUMNS = ("location", "quantity", "case", "printed", "reproduced", "explained", "unit",
            "tolerance", "status", "reason", "key")


def _fmt(x) -> str:
    return f"{x:.6g}" if isinstance(x, float) else str(x)


@checked(rows=optional(_ROWS))
def ledger_csv(rows: Iterable[LedgerRow] | None = None) -> str:
    """The ledger as CSV text (numbers to 6 significant digits, ``\\n`` line ends)."""
    rows = ledger() if rows is None else rows
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(_COLUMNS)
    for row in rows:
        writer.writerow([_fmt(getattr(row, c)) for c in _COLUMNS])
    return buffer.getvalue()


@checked(path=path(), rows=optional(_ROWS))
def write_ledger_csv(path, rows: Iterable[LedgerRow] | None = None) -> None:
    """Write :func:`ledger_csv` to ``path`` (UTF-8)."""
    with open(path, "w", encoding="utf-8", newline="") as fh:
        fh.write(ledger_csv(rows))


@checked(rows=_ROWS, by=choice(('chapter', 'location', 'case', 'unit', 'status')))
def status_counts(rows: Iterable[LedgerRow], by: str = "chapter") -> dict[str, dict[str, int]]:
    """Counts of each status grouped by a row attribute (default the chapter)."""
    counts: dict[str, dict[str, int]] = {}
    for row in rows:
        group = counts.setdefault(getattr(row, by), {s: 0 for s in STATUSES})
        group[row.status] += 1
    return counts
