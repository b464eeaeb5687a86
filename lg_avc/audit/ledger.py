"""The reproduction ledger: every printed value against the model.

One :class:`LedgerRow` per entry of :data:`lg_avc.audit.printed.PRINTED_VALUES`.
The model's value comes from the value's reproducer in
:data:`lg_avc.audit.registry.REPRODUCERS`; the status is computed by
:func:`lg_avc.audit.reproduction.judge`, never typed. Values printed as one
statement (a band's two edges, a range's two ends: a shared ``group``) are
read one way: a hypothesis explains them only if it explains all of them.
Every hypothesis a row names is in
:data:`lg_avc.audit.hypothesis_register.HYPOTHESIS_REGISTER`.
"""

from __future__ import annotations

import csv
import dataclasses
import functools
import io
import math
from collections.abc import Callable, Collection, Iterable, Mapping

from lg_avc.audit.hypothesis_register import HYPOTHESIS_IDS
from lg_avc.audit.printed import PRINTED_VALUES, PrintedValue
from lg_avc.audit.registry import REPRODUCERS
from lg_avc.audit.reproduction import STATUSES, Reproduction, Verdict, judge
from lg_avc.core.validation import (
    UnknownNameError,
    anything,
    checked,
    choice,
    instance,
    mapping,
    optional,
    path,
    reject,
    sequence,
    text,
    unchanged,
)

__all__ = ["LedgerRow", "ledger", "csv_text", "ledger_csv", "write_ledger_csv", "status_counts"]


@dataclasses.dataclass(frozen=True)
class LedgerRow:
    """One ledger row (see the module docstring).

    ``reproduced`` is the model's value (under ``hypothesis`` when the value
    itself rests on one), ``explained`` the value under the hypothesis that
    explains the row (NaN unless ``explained``), ``admits`` the interval an
    approximate statement admits, ``rivals`` other hypotheses that land as
    well, ``tried`` every named hypothesis tried with its value, and
    ``last_digit`` one unit of the printed value's last digit.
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
    hypothesis: str = ""
    rivals: tuple[str, ...] = ()
    admits: tuple[float, float] | None = None
    form: str = "number"
    last_digit: float = math.nan
    tried: tuple[tuple[str, float], ...] = ()

    @property
    def difference(self) -> float:
        """``reproduced - printed`` in the printed unit."""
        return self.reproduced - self.printed

    @property
    def residual_digits(self) -> float:
        """``|explained - printed|`` in units of the last printed digit (NaN unless
        a number is explained)."""
        if self.status != "explained" or self.form != "number":
            return math.nan
        return abs(self.explained - self.printed) / self.last_digit


def _row(pv: PrintedValue, rep: Reproduction, v: Verdict) -> LedgerRow:
    return LedgerRow(pv.key, pv.location, pv.chapter, pv.quantity, pv.case, pv.value,
                     float(rep.value), pv.unit, float(rep.tolerance), v.status, v.reason,
                     v.explained, v.hypothesis, v.rivals, rep.admits, pv.form, pv.last_digit,
                     v.tried)


def _one_reading(values, reps, verdicts) -> list[Verdict]:
    """Re-judge each group of values printed as one statement under one reading."""
    verdicts = list(verdicts)
    groups: dict[str, list[int]] = {}
    for i, pv in enumerate(values):
        if pv.group:
            groups.setdefault(pv.group, []).append(i)
    for members in groups.values():
        if len(members) < 2:
            continue
        common = set.intersection(*(set(verdicts[i].landing) for i in members))
        if None in common:
            continue
        shared = [h for h in verdicts[members[0]].landing if h in common]
        for i in members:
            if shared:
                verdicts[i] = judge(values[i], reps[i], allowed=shared[:1], independent=False)
            else:
                verdicts[i] = judge(values[i], reps[i], allowed=())
    return verdicts



#: Ledger rows (a sequence of LedgerRow).
_ROWS = sequence(instance(LedgerRow), nonempty=False)

@checked(values=sequence(instance(PrintedValue), nonempty=False), registry=optional(mapping()),
         known=unchanged(sequence(text(), nonempty=False)))
def ledger(
    values: Iterable[PrintedValue] = PRINTED_VALUES,
    registry: Mapping[str, Callable] | None = None,
    known: Collection[str] = HYPOTHESIS_IDS,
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
    known : collection of str
        The hypothesis ids a reproducer may name (default the register's).

    Raises
    ------
    KeyError
        For a printed value with no reproducer in ``registry``, or a
        reproducer naming a hypothesis that is not in ``known``.

    Notes
    -----
    The ledger of the defaults (every printed value, the registry, the
    register) is computed once per process: every input is immutable.
    """
    if values is PRINTED_VALUES and registry is None and known is HYPOTHESIS_IDS:
        return list(_default_ledger())
    return _ledger(values, registry, known)


@functools.lru_cache(maxsize=1)
def _default_ledger() -> tuple[LedgerRow, ...]:
    return tuple(_ledger(PRINTED_VALUES, None, HYPOTHESIS_IDS))


def _ledger(values, registry, known) -> list[LedgerRow]:
    values = list(values)
    registry = REPRODUCERS if registry is None else registry
    reps = []
    for pv in values:
        try:
            fn = registry[pv.key]
        except KeyError:
            reject("ledger", "registry", "a registry with a reproducer for every printed value "
                   f"(no reproducer is registered for {pv.key!r})", sorted(registry)[:3],
                   UnknownNameError)
        rep = fn(pv)
        named = [rep.hypothesis] + [e.hypothesis for e in rep.explanations]
        unknown = sorted({h for h in named if h and h not in known})
        if unknown:
            raise KeyError(f"the reproducer of {pv.key!r} names unregistered hypotheses "
                           f"{', '.join(unknown)}")
        reps.append(rep)
    verdicts = _one_reading(values, reps, [judge(pv, rep) for pv, rep in zip(values, reps)])
    return [_row(pv, rep, v) for pv, rep, v in zip(values, reps, verdicts)]


_COLUMNS = ("location", "quantity", "case", "printed", "reproduced", "explained", "unit",
            "tolerance", "admits", "status", "hypothesis", "reason", "key")


def _fmt(x) -> str:
    if isinstance(x, tuple):
        return f"[{_fmt(float(x[0]))}, {_fmt(float(x[1]))}]"
    if x is None:
        return ""
    return f"{x:.6g}" if isinstance(x, float) else str(x)


@checked(header=sequence(text()), rows=anything("an iterable of rows of formatted cells"))
def csv_text(header: Iterable[str], rows: Iterable[Iterable[str]]) -> str:
    """CSV text of a header and rows of cells already formatted (``\\n`` line ends)."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(list(header))
    writer.writerows(list(r) for r in rows)
    return buffer.getvalue()


@checked(rows=optional(_ROWS))
def ledger_csv(rows: Iterable[LedgerRow] | None = None) -> str:
    """The ledger as CSV text (numbers to 6 significant digits, ``\\n`` line ends)."""
    rows = ledger() if rows is None else rows
    return csv_text(_COLUMNS, ([_fmt(getattr(row, c)) for c in _COLUMNS] for row in rows))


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
