"""What a reproducer returns, and how a status follows from it.

A *reproducer* recomputes one printed value from the model and returns a
:class:`Reproduction`: the value, the tolerance (or, for an approximate
statement, the interval the printed words admit), and the hypotheses
(:class:`Explanation`) tried when it is not reproduced, each with the value
it predicts and the id of its entry in
:data:`lg_avc.audit.hypothesis_register.HYPOTHESIS_REGISTER`. :func:`judge`
computes the status (:data:`STATUSES`); nothing here is typed by hand.

``reproduced``
    A number (form ``"number"``) computed independently of the printed value
    lies within the tolerance: half a unit of its last printed digit unless
    the reproducer justifies a wider one in its note.
``consistent``
    An approximate statement (a band, a decade, "about", a sign, a level):
    every model value it is about lies in the interval the printed words admit.
``explained``
    Not reproduced or consistent as printed, but a *named* hypothesis lands:
    the row names it, and any other hypothesis that lands as well.
``not reproducible``
    Neither; the reason says by how much it differs and what was tried.
``input``
    Measured data or a value taken from a reference: not checkable (the
    reason names the source; the model's value, if any, is context).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Collection

from lg_avc.audit.printed import PrintedValue
from lg_avc.core.validation import anything, checked, flag, instance, optional

__all__ = ["STATUSES", "Explanation", "Reproduction", "Verdict", "judge"]


STATUSES = ("reproduced", "consistent", "explained", "not reproducible", "input")


@dataclasses.dataclass(frozen=True)
class Explanation:
    """A stated hypothesis for a difference, with the value it predicts.

    Attributes
    ----------
    reason : str
        One line a reader can check in the notebook.
    value : float
        The printed quantity recomputed under the hypothesis.
    hypothesis : str or None
        Id of the hypothesis in the register. Only a named hypothesis can
        explain a row; an unnamed reading is listed among those tried.
    admits : (float, float) or None
        For an approximate statement: the interval the printed words admit
        under this hypothesis (default: the reproduction's).
    values : tuple of float
        Every model value the statement is about under the hypothesis (all
        must lie in the interval); default ``(value,)``.
    """

    reason: str
    value: float
    hypothesis: str | None = None
    admits: tuple[float, float] | None = None
    values: tuple[float, ...] = ()


@dataclasses.dataclass(frozen=True)
class Reproduction:
    """What the model gives for one printed value.

    Attributes
    ----------
    value : float
        The model's value, in the printed unit.
    tolerance : float
        Absolute tolerance, in the printed unit, for a number (NaN for an
        approximate statement, which uses ``admits``).
    explanations : tuple of Explanation
        Hypotheses tried when the value is not reproduced, in order.
    note : str
        Extra context (what is computed, why a tolerance is wider).
    admits : (float, float) or None
        For an approximate statement: the interval of model values the
        printed words admit, in the printed unit (bounds may be infinite).
    values : tuple of float
        Every model value an approximate statement is about (all must lie in
        ``admits``); default ``(value,)``.
    hypothesis : str or None
        Set when ``value`` itself rests on a hypothesis (no independent
        computation exists, as for a rule the thesis never states): the row
        can then be *explained* by it, never *reproduced*.
    """

    value: float
    tolerance: float
    explanations: tuple[Explanation, ...] = ()
    note: str = ""
    admits: tuple[float, float] | None = None
    values: tuple[float, ...] = ()
    hypothesis: str | None = None


@dataclasses.dataclass(frozen=True)
class Verdict:
    """The status of one printed value and what led to it.

    Attributes
    ----------
    status : str
        One of :data:`STATUSES`.
    reason : str
        One line (empty only for a reproduced or consistent row without a note).
    hypothesis : str
        Id of the hypothesis that explains the row ("" unless ``explained``).
    explained : float
        The value under that hypothesis (NaN unless ``explained``).
    rivals : tuple of str
        Other named hypotheses that land as well.
    landing : tuple of str or None
        Every reading that lands, ``None`` standing for the value as computed.
    tried : tuple of (str, float)
        ``(hypothesis id, value)`` of every named hypothesis tried.
    """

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
    checked = values or (value,)
    return all(not math.isnan(v) and admits[0] <= v <= admits[1] for v in checked)


def _check_form(printed: PrintedValue, reproduction: Reproduction) -> None:
    if printed.form == "approximate" and reproduction.admits is None:
        raise ValueError(f"{printed.key}: an approximate statement needs the interval its "
                         "words admit (Reproduction.admits)")
    if printed.form == "number" and reproduction.admits is not None:
        raise ValueError(f"{printed.key}: a number is judged by its tolerance, not by an "
                         "interval")


def _interval(admits: tuple[float, float]) -> str:
    return f"[{admits[0]:.4g}, {admits[1]:.4g}]"


def _candidates(reproduction: Reproduction):
    """``(hypothesis, value, values, admits, reason)`` of every named reading."""
    out = []
    if reproduction.hypothesis:
        out.append((reproduction.hypothesis, reproduction.value, reproduction.values,
                    reproduction.admits, reproduction.note))
    for e in reproduction.explanations:
        if e.hypothesis:
            out.append((e.hypothesis, e.value, e.values, e.admits or reproduction.admits,
                        e.reason))
    return out


@checked(printed=instance(PrintedValue), reproduction=instance(Reproduction),
         allowed=optional(anything("a collection of hypothesis ids")), independent=flag())
def judge(printed: PrintedValue, reproduction: Reproduction,
          allowed: Collection[str] | None = None, independent: bool = True) -> Verdict:
    """The status of one printed value (see the module docstring).

    Parameters
    ----------
    printed : PrintedValue
    reproduction : Reproduction
    allowed : collection of str, optional
        Restrict the hypotheses that may explain the row (the ledger passes
        the readings common to every value of a statement).
    independent : bool
        Whether the value as computed may reproduce the row (the ledger
        turns it off when another value of the same statement needs a
        hypothesis that explains this one too).

    Raises
    ------
    ValueError
        If the form of the printed value and the reproduction disagree (an
        approximate statement without an interval, a number with one).
    """
    tried = tuple((h, float(v)) for h, v, *_ in _candidates(reproduction))
    if printed.form == "input":
        context = (f"model value for comparison {reproduction.value:.6g} {printed.unit}"
                   if math.isfinite(reproduction.value) else "")
        parts = [f"not checkable: {printed.source}", context, reproduction.note]
        return Verdict("input", "; ".join(p for p in parts if p), tried=tried)
    _check_form(printed, reproduction)
    tol = reproduction.tolerance
    plain = reproduction.hypothesis is None and _lands(
        printed, reproduction.value, reproduction.values, reproduction.admits, tol)
    landing = [(h, v, reason) for h, v, values, admits, reason in _candidates(reproduction)
               if _lands(printed, v, values, admits, tol)]
    names = tuple(dict.fromkeys(h for h, _, _ in landing))
    all_landing = ((None,) if plain else ()) + names
    if plain and independent:
        status = "reproduced" if reproduction.admits is None else "consistent"
        return Verdict(status, reproduction.note, landing=all_landing, tried=tried)
    usable = [c for c in landing if allowed is None or c[0] in allowed]
    if usable:
        h, v, reason = usable[0]
        rivals = tuple(n for n in dict.fromkeys(c[0] for c in usable) if n != h)
        text = reason + (f"; also explained by {', '.join(rivals)}" if rivals else "")
        return Verdict("explained", text, h, float(v), rivals, all_landing, tried)
    if reproduction.admits is not None:
        shown = reproduction.values or (reproduction.value,)
        gap = (f"model values {', '.join(f'{x:.4g}' for x in shown)} {printed.unit} not all "
               f"in {_interval(reproduction.admits)}, the interval the printed words admit")
    elif reproduction.hypothesis is not None:
        gap = (f"under {reproduction.hypothesis}: {reproduction.value:.6g} differs by "
               f"{reproduction.value - printed.value:+.4g} {printed.unit} (tolerance {tol:.3g})")
    elif not math.isfinite(reproduction.value):
        gap = "the model gives no finite value"
    else:
        gap = (f"differs by {reproduction.value - printed.value:+.4g} {printed.unit} "
               f"(tolerance {tol:.3g})")
    if plain or landing:
        gap += "; no single reading explains every value printed in the same statement"
    tried_words = "; ".join(f"{e.reason} -> {e.value:.6g}" for e in reproduction.explanations)
    parts = [gap] + ([f"hypotheses tried: {tried_words}"] if tried_words else [])
    parts += [reproduction.note] if reproduction.note else []
    return Verdict("not reproducible", "; ".join(parts), landing=all_landing, tried=tried)
