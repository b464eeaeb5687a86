"""The reproduction ledger: every printed value against the model, and how strong each
hypothesis its rows rest on is.

One row per printed value, its status computed by
:func:`lg_avc.audit.reproduction.judge`. Values printed as one statement (a ``group``) are
read one way: a hypothesis explains them only if it explains all of them.
:func:`hypothesis_entries` rates every registered hypothesis (:data:`STRENGTH_MEANINGS`).
"""

from __future__ import annotations

import csv
import dataclasses
import functools
import io
import math
from collections.abc import Callable, Collection, Iterable, Mapping, Sequence

from lg_avc.audit.hypotheses import HYPOTHESIS_REGISTER
from lg_avc.audit.printed import PRINTED_VALUES, PrintedValue
from lg_avc.audit.reproducers import REPRODUCERS
from lg_avc.audit.reproduction import STATUSES, judge

__all__ = ["ledger", "ledger_csv", "STRENGTH_MEANINGS", "hypothesis_entries", "hypotheses_csv",
           "LEDGER_CATEGORIES", "category_counts"]

_KNOWN = tuple(h.id for h in HYPOTHESIS_REGISTER)


@dataclasses.dataclass(frozen=True)
class _LedgerRow:
    """One printed value against the model: ``explained`` is the value under the hypothesis
    that explains the row (NaN unless explained), ``rivals`` other hypotheses that land as
    well, ``tried`` every named hypothesis tried with its value."""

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


def ledger(values: Iterable[PrintedValue] = PRINTED_VALUES,
           registry: Mapping[str, Callable] | None = None,
           known: Collection[str] = _KNOWN) -> list[_LedgerRow]:
    """One row per printed value (pass modified copies to see how a status
    follows the printed value), with the reproducers of ``registry`` (default
    :data:`lg_avc.audit.reproducers.REPRODUCERS`), naming only hypotheses in ``known``."""
    if values is PRINTED_VALUES and registry is None and known is _KNOWN:
        return list(_default_ledger())          # every input is immutable: once per process
    return _ledger(list(values), REPRODUCERS if registry is None else registry, known)


@functools.lru_cache(maxsize=1)
def _default_ledger() -> tuple[_LedgerRow, ...]:
    return tuple(_ledger(list(PRINTED_VALUES), REPRODUCERS, _KNOWN))


def _ledger(values, registry, known) -> list[_LedgerRow]:
    reps = []
    for pv in values:
        if pv.key not in registry:
            raise KeyError(f"no reproducer is registered for {pv.key!r}")
        rep = registry[pv.key](pv)
        named = [rep.hypothesis] + [e.hypothesis for e in rep.explanations]
        unknown = sorted({h for h in named if h and h not in known})
        if unknown:
            raise KeyError(f"the reproducer of {pv.key!r} names unregistered hypotheses "
                           f"{', '.join(unknown)}")
        reps.append(rep)
    verdicts = [judge(pv, rep) for pv, rep in zip(values, reps)]
    groups: dict[str, list[int]] = {}
    for i, pv in enumerate(values):
        if pv.group:
            groups.setdefault(pv.group, []).append(i)
    for members in groups.values():            # one reading for every value of a statement
        common = set.intersection(*(set(verdicts[i].landing) for i in members))
        if len(members) < 2 or None in common:
            continue
        shared = [h for h in verdicts[members[0]].landing if h in common]
        for i in members:
            verdicts[i] = (judge(values[i], reps[i], allowed=shared[:1], independent=False)
                           if shared else judge(values[i], reps[i], allowed=()))
    return [_LedgerRow(pv.key, pv.location, pv.chapter, pv.quantity, pv.case, pv.value,
                       float(rep.value), pv.unit, float(rep.tolerance), v.status, v.reason,
                       v.explained, v.hypothesis, v.rivals, rep.admits, pv.form, pv.last_digit,
                       v.tried)
            for pv, rep, v in zip(values, reps, verdicts)]


def _csv(header: Iterable[str], rows: Iterable[Iterable[str]]) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(list(header))
    writer.writerows(list(r) for r in rows)
    return buffer.getvalue()


_COLUMNS = ("location", "quantity", "case", "printed", "reproduced", "explained", "unit",
            "tolerance", "admits", "status", "hypothesis", "reason", "key")


def _fmt(x) -> str:
    if isinstance(x, tuple):
        return f"[{_fmt(float(x[0]))}, {_fmt(float(x[1]))}]"
    if x is None:
        return ""
    return f"{x:.6g}" if isinstance(x, float) else str(x)


def ledger_csv(rows: Iterable[_LedgerRow] | None = None) -> str:
    """The ledger (default the whole) as CSV text, numbers to 6 significant digits."""
    rows = ledger() if rows is None else rows
    return _csv(_COLUMNS, ([_fmt(getattr(row, c)) for c in _COLUMNS] for row in rows))


#: How strong a hypothesis is, strongest first, and what each strength means.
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


def _strength(how_found: str, explains: int, predictions: int, choices: int, rivals: int,
              chance: float) -> str:
    """The rule of :data:`STRENGTH_MEANINGS`; ``chance`` is the expected number of chance
    fits of the search the hypothesis came from (NaN if not a defined set)."""
    if explains == 0:
        return "explains nothing"
    if rivals:
        return "ambiguous"
    if how_found == "independent evidence":
        return "independent"
    if predictions > 0 or chance < 0.01:
        return "corroborated"
    return "fitted" if explains > 2 * choices else "weak"


@dataclasses.dataclass(frozen=True)
class _HypothesisEntry:
    """A registered hypothesis with what the ledger says of it.

    ``explains`` and ``tried_on`` are ledger keys (rows it explains, named first or as a
    rival; rows that needed a hypothesis and tried it), ``predictions`` the explained keys
    it was not fitted to, ``largest_residual`` the largest ``|explained - printed|`` over
    the explained numbers in units of the last printed digit, ``chance`` the expected number
    of chance fits of its search (NaN where not defined).
    """

    hypothesis: object          # an entry of HYPOTHESIS_REGISTER
    explains: tuple[str, ...]
    tried_on: tuple[str, ...]
    predictions: tuple[str, ...]
    largest_residual: float
    rivals: tuple[str, ...]
    alternatives: tuple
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


def hypothesis_entries(rows: Sequence[_LedgerRow] | None = None,
                       register: Iterable = HYPOTHESIS_REGISTER
                       ) -> tuple[_HypothesisEntry, ...]:
    """Every registered hypothesis with what ``rows`` (default the whole ledger) say of it."""
    rows = ledger() if rows is None else rows
    out = []
    for h in register:
        mine = [r for r in rows if h.id == r.hypothesis or h.id in r.rivals]
        tried = tuple(r.key for r in rows if r.status in ("explained", "not reproducible")
                      and any(t == h.id for t, _ in r.tried))
        rivals = tuple(dict.fromkeys(x for r in mine for x in (r.hypothesis, *r.rivals)
                                     if x != h.id))
        residuals = [abs(next(v for t, v in r.tried if t == h.id) - r.printed) / r.last_digit
                     for r in mine if r.form == "number"]
        chance = h.chance() if h.chance is not None else math.nan
        predictions = tuple(r.key for r in mine if r.key not in h.fitted_to)
        strength = _strength(h.how_found, len(mine), len(predictions),
                             h.discrete_choices + h.continuous_choices, len(rivals), chance)
        out.append(_HypothesisEntry(h, tuple(r.key for r in mine), tried, predictions,
                                    max(residuals) if residuals else math.nan, rivals,
                                    tuple(h.alternatives()), chance, strength))
    return tuple(out)


_HYPOTHESIS_COLUMNS = (
    "id", "strength", "how_found", "discrete_choices", "continuous_choices", "explains",
    "tried_on", "not_fitted_to", "largest_residual_digits", "chance", "rivals", "depends_on",
    "statement", "evidence", "alternatives", "script", "explained_rows", "summary")


def hypotheses_csv(entries: Sequence[_HypothesisEntry] | None = None) -> str:
    """The hypotheses (default every entry of the whole ledger) as CSV text."""
    entries = hypothesis_entries() if entries is None else entries
    return _csv(_HYPOTHESIS_COLUMNS, ([f"{x:.4g}" if isinstance(x, float) else str(x) for x in (
        e.id, e.strength, e.hypothesis.how_found, e.hypothesis.discrete_choices,
        e.hypothesis.continuous_choices, len(e.explains), len(e.tried_on), len(e.predictions),
        e.largest_residual, e.chance, " ".join(e.rivals), " ".join(e.hypothesis.depends_on),
        e.hypothesis.statement, e.hypothesis.evidence,
        " | ".join(f"{a.name}: {a.residual}" for a in e.alternatives), e.hypothesis.script,
        " ".join(e.explains), e.words)] for e in entries))


_EXPLAINED = [w for w in STRENGTH_MEANINGS if w != "explains nothing"]

#: The categories the ledger is counted in: each status, "explained" split by strength.
LEDGER_CATEGORIES = tuple(c for s in STATUSES for c in (
    [f"explained ({w})" for w in _EXPLAINED] if s == "explained" else [s]))


def category_counts(rows: Sequence[_LedgerRow] | None = None, by: str = "chapter",
                    entries: Sequence[_HypothesisEntry] | None = None
                    ) -> dict[str, dict[str, int]]:
    """Rows per :data:`LEDGER_CATEGORIES` entry, grouped by a row attribute."""
    rows = ledger() if rows is None else rows
    entries = hypothesis_entries(rows) if entries is None else entries
    strength = {e.id: e.strength for e in entries}
    counts: dict[str, dict[str, int]] = {}
    for r in rows:
        category = f"explained ({strength[r.hypothesis]})" if r.status == "explained" else r.status
        counts.setdefault(getattr(r, by), {c: 0 for c in LEDGER_CATEGORIES})[category] += 1
    return counts
