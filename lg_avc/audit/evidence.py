"""How strong each hypothesis is, computed from the ledger, and the ledger counted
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

import dataclasses
import math
import numbers
from collections.abc import Iterable, Sequence

from lg_avc.audit.hypothesis_register import (
    HOW_FOUND,
    HYPOTHESIS_REGISTER,
    Alternative,
    Hypothesis,
)
from lg_avc.audit.ledger import LedgerRow, csv_text, ledger
from lg_avc.audit.reproduction import STATUSES
from lg_avc.core.validation import (
    Rule,
    checked,
    choice,
    instance,
    integer,
    mapping,
    optional,
    path,
    sequence,
    text,
)

__all__ = ["STRENGTHS", "STRENGTH_MEANINGS", "classify_strength", "HypothesisEntry",
           "hypothesis_entries", "hypotheses_csv", "write_hypotheses_csv", "LEDGER_CATEGORIES",
           "row_category", "category_counts", "LedgerSummary", "ledger_summary"]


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
_ROWS = sequence(instance(LedgerRow), nonempty=False)
_HYPOTHESES = sequence(instance(Hypothesis), nonempty=False)
_ENTRIES = sequence(instance(HypothesisEntry), nonempty=False)
#: What the ledger is counted by (an attribute of LedgerRow).
_BY = choice(("chapter", "location", "case", "unit", "status"))


@checked(rows=optional(_ROWS), register=_HYPOTHESES)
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


def _fmt(x) -> str:
    return f"{x:.4g}" if isinstance(x, float) else str(x)


@checked(entries=optional(_ENTRIES))
def hypotheses_csv(entries: Sequence[HypothesisEntry] | None = None) -> str:
    """The hypotheses as CSV text (one row each, ``\\n`` line ends, fixed precision)."""
    entries = hypothesis_entries() if entries is None else entries
    return csv_text(_CSV_COLUMNS, ([_fmt(x) for x in (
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


@checked(rows=optional(_ROWS), by=_BY, entries=optional(_ENTRIES))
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


@checked(rows=optional(_ROWS), entries=optional(_ENTRIES))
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
