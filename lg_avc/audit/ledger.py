"""The reproduction ledger: every printed value against the model.

One :class:`LedgerRow` per entry of :data:`lg_avc.audit.printed.PRINTED_VALUES`.
The model's value comes from the value's reproducer in
:data:`lg_avc.audit.registry.REPRODUCERS`; the status is computed by
:func:`lg_avc.audit.reproduction.judge`, never typed. Values printed as one
statement (a band's two edges, a range's two ends: a shared ``group``) are
read one way: a hypothesis explains them only if it explains all of them.
Every hypothesis a row names is in
:data:`lg_avc.audit.hypothesis_register.HYPOTHESIS_REGISTER`.

How strong each hypothesis is, computed from the ledger, and the ledger counted
by status and by the strength of the hypotheses its rows rest on.

For every hypothesis of
:data:`lg_avc.audit.hypothesis_register.HYPOTHESIS_REGISTER`,
:func:`hypothesis_entries` counts the printed values it explains and those it
was tried on, the explained values it was *not* fitted to (its predictions),
the largest residual in units of the last printed digit, and the other
hypotheses that explain the same rows; :func:`classify_strength` turns those
numbers into one word of :data:`STRENGTHS`. :func:`ledger_summary` counts the
ledger so that "reproduced" means independent reproductions only and each
"explained" carries the strength of its hypothesis.
"""

from __future__ import annotations

import csv
import dataclasses
import functools
import io
import math
import numbers
from collections.abc import Callable, Collection, Iterable, Mapping
from collections.abc import Iterable, Sequence

from lg_avc.audit.hypotheses import Alternative, HOW_FOUND, HYPOTHESIS_IDS, HYPOTHESIS_REGISTER, Hypothesis
from lg_avc.audit.printed import PRINTED_VALUES, PrintedValue
from lg_avc.audit.reproducers import REPRODUCERS
from lg_avc.audit.reproduction import Reproduction, STATUSES, Verdict, judge
from lg_avc.core.validation import Rule, UnknownNameError, anything, checked, choice, instance, integer, mapping, optional, path, reject, sequence, text, unchanged

__all__ = ["LedgerRow", "ledger", "csv_text", "ledger_csv", "write_ledger_csv", "status_counts", "STRENGTHS", "STRENGTH_MEANINGS", "classify_strength", "HypothesisEntry", "hypothesis_entries", "hypotheses_csv", "write_hypotheses_csv", "LEDGER_CATEGORIES", "row_category", "category_counts", "LedgerSummary", "ledger_summary"]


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


#: How strong a hypothesis is, strongest first.
STRENGTHS = ("independent", "corroborated", "fitted", "weak", "ambiguous", "explains nothing")

#: What each strength means.
STRENGTH_MEANINGS = {
    "independent": "rests on evidence other than the values it explains",
    "corroborated": "selected by fitting, and it also explains values it was not fitted to, "
                    "or the search it came from would fit by luck less than once in a hundred",
    "fitted": "selected by fitting the values it explains, more than two of them per choice "
              "it makes",
    "weak": "selected by fitting, at most two explained values per choice it makes",
    "ambiguous": "another hypothesis explains the same values as well",
    "explains nothing": "registered, but it explains no printed value",
}


def _chance(value) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError
    v = float(value)
    if not (math.isnan(v) or (math.isfinite(v) and v >= 0)):
        raise ValueError
    return v


#: An expected number of chance fits: a finite number >= 0, or NaN where it is not defined.
_CHANCE = Rule("a finite real number >= 0, or NaN (not defined)", _chance)

_COUNT = integer(ge=0)


@checked(how_found=choice(HOW_FOUND), explains=_COUNT, predictions=_COUNT, choices=_COUNT,
         rivals=_COUNT, chance=_CHANCE)
def classify_strength(how_found: str, explains: int, predictions: int, choices: int,
                      rivals: int, chance: float = math.nan) -> str:
    """One word of :data:`STRENGTHS` for a hypothesis (the rule of :data:`STRENGTH_MEANINGS`).

    Parameters
    ----------
    how_found : str
        "independent evidence" or "selected by fitting".
    explains : int
        Printed values it explains.
    predictions : int
        Of those, the ones it was not fitted to.
    choices : int
        Discrete plus continuous choices it makes.
    rivals : int
        Other hypotheses that explain some of the same values.
    chance : float
        Expected number of chance fits of the search it came from (NaN if
        the search is not a defined set).
    """
    if explains == 0:
        return "explains nothing"
    if rivals:
        return "ambiguous"
    if how_found == "independent evidence":
        return "independent"
    if predictions > 0 or chance < 0.01:
        return "corroborated"
    if explains > 2 * choices:
        return "fitted"
    return "weak"


@dataclasses.dataclass(frozen=True)
class HypothesisEntry:
    """One hypothesis with what the ledger says of it.

    Attributes
    ----------
    hypothesis : Hypothesis
        The registered statement, how it was found and its choices.
    explains : tuple of str
        Ledger keys of the rows it explains (named first, or as a rival).
    tried_on : tuple of str
        Ledger keys of the rows that needed a hypothesis (explained or not
        reproducible) and tried this one.
    predictions : tuple of str
        The explained keys it was not fitted to.
    largest_residual : float
        Largest ``|explained - printed|`` over the explained numbers, in units
        of the last printed digit (NaN if it explains no number).
    rivals : tuple of str
        Other hypotheses that explain some of the same rows.
    alternatives : tuple of Alternative
        The alternatives tried, with their computed residuals.
    chance : float
        Expected number of chance fits (NaN where not defined).
    strength : str
        :func:`classify_strength` of the above.
    """

    hypothesis: Hypothesis
    explains: tuple[str, ...]
    tried_on: tuple[str, ...]
    predictions: tuple[str, ...]
    largest_residual: float
    rivals: tuple[str, ...]
    alternatives: tuple[Alternative, ...]
    chance: float
    strength: str

    @property
    def id(self) -> str:
        return self.hypothesis.id

    @property
    def words(self) -> str:
        """The strength in plain words, with the numbers behind it."""
        h = self.hypothesis
        parts = [f"{self.strength} — {h.how_found} ({h.discrete_choices} discrete, "
                 f"{h.continuous_choices} continuous choices); explains {len(self.explains)} of "
                 f"the {len(self.tried_on)} printed values it was tried on"
                 + (f", {len(self.predictions)} of them not used to select it"
                    if h.how_found == "selected by fitting" else "")]
        if math.isfinite(self.largest_residual):
            parts.append(f"largest residual {self.largest_residual:.2g} of the last printed digit")
        if math.isfinite(self.chance):
            parts.append(f"expected chance fits of its search {self.chance:.2g}")
        if self.rivals:
            parts.append(f"explained as well by {', '.join(self.rivals)}")
        return "; ".join(parts)


#: Ledger rows, hypotheses, hypothesis entries (sequences, possibly empty).
_ROWS_evidence = sequence(instance(LedgerRow), nonempty=False)
_HYPOTHESES = sequence(instance(Hypothesis), nonempty=False)
_ENTRIES = sequence(instance(HypothesisEntry), nonempty=False)
#: What the ledger is counted by (an attribute of LedgerRow).
_BY = choice(("chapter", "location", "case", "unit", "status"))


@checked(rows=optional(_ROWS_evidence), register=_HYPOTHESES)
def hypothesis_entries(rows: Sequence[LedgerRow] | None = None,
                       register: Iterable[Hypothesis] = HYPOTHESIS_REGISTER
                       ) -> tuple[HypothesisEntry, ...]:
    """Every registered hypothesis with what ``rows`` (default the whole ledger) say of it."""
    rows = ledger() if rows is None else rows
    out = []
    for h in register:
        mine = [r for r in rows if h.id == r.hypothesis or h.id in r.rivals]
        tried = tuple(r.key for r in rows if r.status in ("explained", "not reproducible")
                      and any(t == h.id for t, _ in r.tried))
        rivals = tuple(dict.fromkeys(x for r in mine for x in (r.hypothesis, *r.rivals)
                                     if x != h.id))
        residuals = [_residual_digits(r, h.id) for r in mine if r.form == "number"]
        chance = h.chance() if h.chance is not None else math.nan
        predictions = tuple(r.key for r in mine if r.key not in h.fitted_to)
        strength = classify_strength(h.how_found, len(mine), len(predictions),
                                     h.discrete_choices + h.continuous_choices, len(rivals),
                                     chance)
        out.append(HypothesisEntry(h, tuple(r.key for r in mine), tried, predictions,
                                   max(residuals) if residuals else math.nan, rivals,
                                   tuple(h.alternatives()), chance, strength))
    return tuple(out)


def _residual_digits(row: LedgerRow, hypothesis_id: str) -> float:
    value = next(v for t, v in row.tried if t == hypothesis_id)
    return abs(value - row.printed) / row.last_digit


_CSV_COLUMNS = ("id", "strength", "how_found", "discrete_choices", "continuous_choices",
                "explains", "tried_on", "not_fitted_to", "largest_residual_digits", "chance",
                "rivals", "depends_on", "statement", "evidence", "alternatives", "script",
                "explained_rows", "summary")


def _fmt_evidence(x) -> str:
    return f"{x:.4g}" if isinstance(x, float) else str(x)


@checked(entries=optional(_ENTRIES))
def hypotheses_csv(entries: Sequence[HypothesisEntry] | None = None) -> str:
    """The hypotheses as CSV text (one row each, ``\\n`` line ends, fixed precision)."""
    entries = hypothesis_entries() if entries is None else entries
    return csv_text(_CSV_COLUMNS, ([_fmt_evidence(x) for x in (
        e.id, e.strength, e.hypothesis.how_found, e.hypothesis.discrete_choices,
        e.hypothesis.continuous_choices, len(e.explains), len(e.tried_on), len(e.predictions),
        e.largest_residual, e.chance, " ".join(e.rivals), " ".join(e.hypothesis.depends_on),
        e.hypothesis.statement, e.hypothesis.evidence,
        " | ".join(f"{a.name}: {a.residual}" for a in e.alternatives), e.hypothesis.script,
        " ".join(e.explains), e.words)] for e in entries))


@checked(path=path(), entries=optional(_ENTRIES))
def write_hypotheses_csv(path, entries: Sequence[HypothesisEntry] | None = None) -> None:
    """Write :func:`hypotheses_csv` to ``path`` (UTF-8)."""
    with open(path, "w", encoding="utf-8", newline="") as fh:
        fh.write(hypotheses_csv(entries))


#: The categories the ledger is counted in: each status, with "explained" split by
#: the strength of the hypothesis.
LEDGER_CATEGORIES = tuple(
    c for s in STATUSES
    for c in ([f"explained ({w})" for w in STRENGTHS if w != "explains nothing"]
              if s == "explained" else [s]))


@checked(row=instance(LedgerRow), strengths=mapping(text(), choice(STRENGTHS)))
def row_category(row: LedgerRow, strengths: dict[str, str]) -> str:
    """The category of :data:`LEDGER_CATEGORIES` of one row (``strengths``: id -> strength)."""
    if row.status != "explained":
        return row.status
    return f"explained ({strengths[row.hypothesis]})"


@checked(rows=optional(_ROWS_evidence), by=_BY, entries=optional(_ENTRIES))
def category_counts(rows: Sequence[LedgerRow] | None = None, by: str = "chapter",
                    entries: Sequence[HypothesisEntry] | None = None
                    ) -> dict[str, dict[str, int]]:
    """Rows per :data:`LEDGER_CATEGORIES` entry, grouped by a row attribute."""
    rows = ledger() if rows is None else rows
    entries = hypothesis_entries(rows) if entries is None else entries
    strengths = {e.id: e.strength for e in entries}
    counts: dict[str, dict[str, int]] = {}
    for row in rows:
        group = counts.setdefault(getattr(row, by), {c: 0 for c in LEDGER_CATEGORIES})
        group[row_category(row, strengths)] += 1
    return counts


@dataclasses.dataclass(frozen=True)
class LedgerSummary:
    """The whole ledger counted (see :func:`ledger_summary`).

    Attributes
    ----------
    rows : int
    by_status : dict
        Status -> rows.
    explained_by_strength : dict
        Strength -> explained rows whose hypothesis has it.
    """

    rows: int
    by_status: dict[str, int]
    explained_by_strength: dict[str, int]

    @property
    def text(self) -> str:
        """One sentence: "N printed values: n reproduced, ..., n explained (n by a ... hypothesis, ...), ..."."""
        parts = []
        for status in STATUSES:
            n = self.by_status[status]
            words = f"{n} {status}"
            if status == "explained" and n:
                inner = ", ".join(f"{k} by {'an' if w[0] in 'aeiou' else 'a'} {w} hypothesis"
                                  for w, k in self.explained_by_strength.items() if k)
                words += f" ({inner})"
            parts.append(words)
        return f"{self.rows} printed values: " + ", ".join(parts)


@checked(rows=optional(_ROWS_evidence), entries=optional(_ENTRIES))
def ledger_summary(rows: Sequence[LedgerRow] | None = None,
                   entries: Sequence[HypothesisEntry] | None = None) -> LedgerSummary:
    """The ledger counted by status and, for explained rows, by hypothesis strength."""
    rows = ledger() if rows is None else rows
    entries = hypothesis_entries(rows) if entries is None else entries
    strengths = {e.id: e.strength for e in entries}
    by_status = {s: sum(r.status == s for r in rows) for s in STATUSES}
    by_strength = {w: sum(r.status == "explained" and strengths[r.hypothesis] == w for r in rows)
                   for w in STRENGTHS if w != "explains nothing"}
    return LedgerSummary(len(rows), by_status, by_strength)
