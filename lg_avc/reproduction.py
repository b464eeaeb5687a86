"""The reproduction ledger: every printed value against the model.

One row per entry of :data:`lg_avc.thesis_values.PRINTED_VALUES`. The
reproduced value is computed by a *reproducer*, a function registered by the
chapter module that owns the computation (``REPRODUCERS`` in each module of
:data:`REPRODUCER_MODULES`). The status is computed, never typed:

``reproduced``
    ``|printed - reproduced| <= tolerance``.
``explained``
    Not reproduced, but one of the stated hypotheses (an
    :class:`Explanation`, which carries the value *computed under that
    hypothesis*, for example on MATLAB's frequency grid or with a printed
    typo corrected) lands within the tolerance of the printed value.
``not reproducible``
    Neither; the reason says by how much it differs and what was tried.
"""

from __future__ import annotations

import csv
import dataclasses
import importlib
import io
import math
from collections.abc import Callable, Iterable, Mapping

from .tables import Table
from .thesis_values import PRINTED_VALUES, PrintedValue

__all__ = [
    "STATUSES",
    "REPRODUCER_MODULES",
    "Explanation",
    "Reproduction",
    "LedgerRow",
    "judge",
    "accepted_explanation",
    "reproducers",
    "ledger",
    "ledger_csv",
    "write_ledger_csv",
    "status_counts",
    "ledger_table",
    "status_table",
]

STATUSES = ("reproduced", "explained", "not reproducible")

#: Modules whose ``REPRODUCERS`` mapping (key -> callable) feeds the ledger.
REPRODUCER_MODULES = (
    "lg_avc.methodology",
    "lg_avc.errata",
    "lg_avc.quarter_car",
    "lg_avc.case_study",
)


@dataclasses.dataclass(frozen=True)
class Explanation:
    """A stated hypothesis for a difference, with the value it predicts.

    Attributes
    ----------
    reason : str
        One line a reader can check in the notebook.
    value : float
        The printed quantity recomputed under the hypothesis.
    """

    reason: str
    value: float


@dataclasses.dataclass(frozen=True)
class Reproduction:
    """What the model gives for one printed value.

    Attributes
    ----------
    value : float
        The reproduced value, in the printed unit.
    tolerance : float
        Absolute tolerance, in the printed unit, for calling it reproduced
        (and for accepting an explanation).
    explanations : tuple of Explanation
        Hypotheses tried when the value is not reproduced, in order.
    note : str
        Extra context (for example why no hypothesis applies).
    """

    value: float
    tolerance: float
    explanations: tuple[Explanation, ...] = ()
    note: str = ""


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


def _within(printed: float, value: float, tolerance: float) -> bool:
    return math.isfinite(value) and abs(value - printed) <= tolerance


def accepted_explanation(printed: PrintedValue, reproduction: Reproduction) -> Explanation | None:
    """The first explanation within tolerance of the printed value, if the value itself is not."""
    if _within(printed.value, reproduction.value, reproduction.tolerance):
        return None
    for explanation in reproduction.explanations:
        if _within(printed.value, explanation.value, reproduction.tolerance):
            return explanation
    return None


def judge(printed: PrintedValue, reproduction: Reproduction) -> tuple[str, str]:
    """Status and one-line reason for one printed value.

    The reason is empty only for ``reproduced`` rows without a note.
    """
    value, tol = reproduction.value, reproduction.tolerance
    if _within(printed.value, value, tol):
        return "reproduced", reproduction.note
    explanation = accepted_explanation(printed, reproduction)
    if explanation is not None:
        return "explained", explanation.reason
    gap = ("the model gives no finite value" if not math.isfinite(value)
           else f"differs by {value - printed.value:+.4g} {printed.unit} "
                f"(tolerance {tol:.3g})")
    tried = "; ".join(f"{e.reason} -> {e.value:.6g}" for e in reproduction.explanations)
    parts = [gap] + ([f"hypotheses tried: {tried}"] if tried else [])
    parts += [reproduction.note] if reproduction.note else []
    return "not reproducible", "; ".join(parts)


def reproducers(modules: Iterable[str] = REPRODUCER_MODULES) -> dict[str, Callable]:
    """Merge the ``REPRODUCERS`` mappings of ``modules`` (key -> callable).

    Raises
    ------
    ValueError
        If two modules register the same key.
    """
    merged: dict[str, Callable] = {}
    for name in modules:
        module = importlib.import_module(name)
        for key, fn in getattr(module, "REPRODUCERS", {}).items():
            if key in merged:
                raise ValueError(f"printed value {key!r} has two reproducers ({name})")
            merged[key] = fn
    return merged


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
        :func:`reproducers`.
    """
    registry = reproducers() if registry is None else registry
    rows = []
    for pv in values:
        fn = registry.get(pv.key)
        if fn is None:
            rep = Reproduction(math.nan, 0.0, note="no reproducer is registered for this value")
        else:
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


def ledger_csv(rows: Iterable[LedgerRow] | None = None) -> str:
    """The ledger as CSV text (numbers to 6 significant digits, ``\\n`` line ends)."""
    rows = ledger() if rows is None else rows
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(_COLUMNS)
    for row in rows:
        writer.writerow([_fmt(getattr(row, c)) for c in _COLUMNS])
    return buffer.getvalue()


def write_ledger_csv(path, rows: Iterable[LedgerRow] | None = None) -> None:
    """Write :func:`ledger_csv` to ``path`` (UTF-8)."""
    with open(path, "w", encoding="utf-8", newline="") as fh:
        fh.write(ledger_csv(rows))


def status_counts(rows: Iterable[LedgerRow], by: str = "chapter") -> dict[str, dict[str, int]]:
    """Counts of each status grouped by a row attribute (default the chapter)."""
    counts: dict[str, dict[str, int]] = {}
    for row in rows:
        group = counts.setdefault(getattr(row, by), {s: 0 for s in STATUSES})
        group[row.status] += 1
    return counts


def ledger_table(rows: Iterable[LedgerRow], title: str | None = None,
                 reason_width: int | None = None) -> Table:
    """The ledger rows as a :class:`lg_avc.tables.Table` for a notebook.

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


def status_table(rows: Iterable[LedgerRow], by: str = "chapter", title: str | None = None) -> Table:
    """:func:`status_counts` as a table, with a total row."""
    counts = status_counts(rows, by)
    body = [[group] + [c[s] for s in STATUSES] + [sum(c.values())] for group, c in counts.items()]
    total = ["total"] + [sum(c[s] for c in counts.values()) for s in STATUSES]
    body.append(total + [sum(total[1:])])
    return Table([by] + list(STATUSES) + ["rows"], body,
                 formats=["s"] + ["d"] * (len(STATUSES) + 1), title=title)
