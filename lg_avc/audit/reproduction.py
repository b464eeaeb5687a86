"""What a reproducer returns, and the rule that turns it into a status (:data:`STATUSES`).

*reproduced*: a number computed independently lies within its tolerance (half a unit of the
last printed digit unless the reproducer's note justifies more); *consistent*: every model
value an approximate statement is about lies in the interval its words admit; *explained*:
neither, but a named hypothesis of the register lands; *not reproducible*: neither, with the
gap and what was tried; *input*: measured data or a reference, not checkable.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Collection

from lg_avc.audit.printed import PrintedValue

__all__ = ["STATUSES", "Explanation", "Reproduction", "judge"]


STATUSES = ("reproduced", "consistent", "explained", "not reproducible", "input")


@dataclasses.dataclass(frozen=True)
class Explanation:
    """A reading of a difference and the value it predicts; only one naming a registered
    ``hypothesis`` can explain a row (``admits``, ``values``: as for the reproduction)."""

    reason: str
    value: float
    hypothesis: str | None = None
    admits: tuple[float, float] | None = None
    values: tuple[float, ...] = ()


@dataclasses.dataclass(frozen=True)
class Reproduction:
    """What the model gives for one printed value, in the printed unit.

    An approximate statement has ``tolerance`` NaN and is judged by ``admits`` on every one
    of ``values`` (default ``(value,)``). ``hypothesis`` is set when ``value`` itself rests
    on one: the row can then be explained by it, never reproduced.
    """

    value: float
    tolerance: float
    explanations: tuple[Explanation, ...] = ()
    note: str = ""
    admits: tuple[float, float] | None = None
    values: tuple[float, ...] = ()
    hypothesis: str | None = None


@dataclasses.dataclass(frozen=True)
class _Verdict:
    """A status with its reason; ``landing`` lists every reading that lands (``None``: the
    value as computed) and ``tried`` every named hypothesis with its value."""

    status: str
    reason: str
    hypothesis: str = ""
    explained: float = math.nan
    rivals: tuple[str, ...] = ()
    landing: tuple[str | None, ...] = ()
    tried: tuple[tuple[str, float], ...] = ()


def _lands(printed: PrintedValue, value: float, values: tuple[float, ...],
           admits: tuple[float, float] | None, tolerance: float) -> bool:
    if admits is None:
        return math.isfinite(value) and abs(value - printed.value) <= tolerance
    return all(not math.isnan(v) and admits[0] <= v <= admits[1] for v in values or (value,))


def _candidates(rep: Reproduction):
    """``(hypothesis, value, values, admits, reason)`` of every named reading."""
    out = [(rep.hypothesis, rep.value, rep.values, rep.admits, rep.note)] if rep.hypothesis else []
    return out + [(e.hypothesis, e.value, e.values, e.admits or rep.admits, e.reason)
                  for e in rep.explanations if e.hypothesis]


def _gap(printed: PrintedValue, rep: Reproduction) -> str:
    if rep.admits is not None:
        shown = ", ".join(f"{x:.4g}" for x in rep.values or (rep.value,))
        return (f"model values {shown} {printed.unit} not all in [{rep.admits[0]:.4g}, "
                f"{rep.admits[1]:.4g}], the interval the printed words admit")
    differs = (f"{rep.value - printed.value:+.4g} {printed.unit} (tolerance "
               f"{rep.tolerance:.3g})")
    if rep.hypothesis is not None:
        return f"under {rep.hypothesis}: {rep.value:.6g} differs by {differs}"
    if not math.isfinite(rep.value):
        return "the model gives no finite value"
    return f"differs by {differs}"


def judge(printed: PrintedValue, reproduction: Reproduction,
          allowed: Collection[str] | None = None, independent: bool = True) -> _Verdict:
    """The status of one printed value (see the module docstring).

    ``allowed`` restricts the hypotheses that may explain the row and ``independent=False``
    forbids the value as computed to reproduce it: the ledger uses both to read the values
    of one statement one way. Raises ``ValueError`` if an approximate statement has no
    interval or a number has one.
    """
    rep = reproduction
    tried = tuple((h, float(v)) for h, v, *_ in _candidates(rep))
    if printed.form == "input":
        context = (f"model value for comparison {rep.value:.6g} {printed.unit}"
                   if math.isfinite(rep.value) else "")
        parts = [f"not checkable: {printed.source}", context, rep.note]
        return _Verdict("input", "; ".join(p for p in parts if p), tried=tried)
    if printed.form == "approximate" and rep.admits is None:
        raise ValueError(f"{printed.key}: an approximate statement needs the interval its "
                         "words admit (Reproduction.admits)")
    if printed.form == "number" and rep.admits is not None:
        raise ValueError(f"{printed.key}: a number is judged by its tolerance, not by an "
                         "interval")
    plain = rep.hypothesis is None and _lands(printed, rep.value, rep.values, rep.admits,
                                              rep.tolerance)
    landing = [(h, v, reason) for h, v, values, admits, reason in _candidates(rep)
               if _lands(printed, v, values, admits, rep.tolerance)]
    all_landing = ((None,) if plain else ()) + tuple(dict.fromkeys(h for h, _, _ in landing))
    if plain and independent:
        status = "reproduced" if rep.admits is None else "consistent"
        return _Verdict(status, rep.note, landing=all_landing, tried=tried)
    usable = [c for c in landing if allowed is None or c[0] in allowed]
    if usable:
        h, v, reason = usable[0]
        rivals = tuple(n for n in dict.fromkeys(c[0] for c in usable) if n != h)
        text = reason + (f"; also explained by {', '.join(rivals)}" if rivals else "")
        return _Verdict("explained", text, h, float(v), rivals, all_landing, tried)
    gap = _gap(printed, rep)
    if plain or landing:
        gap += "; no single reading explains every value printed in the same statement"
    tried_words = "; ".join(f"{e.reason} -> {e.value:.6g}" for e in rep.explanations)
    parts = [gap] + ([f"hypotheses tried: {tried_words}"] if tried_words else [])
    parts += [rep.note] if rep.note else []
    return _Verdict("not reproducible", "; ".join(parts), landing=all_landing, tried=tried)
