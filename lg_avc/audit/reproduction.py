"""What a reproducer returns, and how a status follows from it.

A *reproducer* recomputes one printed value from the model and returns a
:class:`Reproduction`: the value, the tolerance for calling it reproduced, and
the hypotheses (:class:`Explanation`) tried when it is not, each with the
value it predicts. :func:`judge` computes the status; nothing here is typed by
hand.

``reproduced``
    ``|printed - reproduced| <= tolerance``.
``explained``
    Not reproduced, but one of the stated hypotheses lands within the
    tolerance of the printed value.
``not reproducible``
    Neither; the reason says by how much it differs and what was tried.
"""

from __future__ import annotations

import dataclasses
import math

from lg_avc.audit.printed import PrintedValue
from lg_avc.core.validation import checked, instance

__all__ = ["STATUSES", "Explanation", "Reproduction", "accepted_explanation", "judge"]


STATUSES = ("reproduced", "explained", "not reproducible")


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


def _within(printed: float, value: float, tolerance: float) -> bool:
    return math.isfinite(value) and abs(value - printed) <= tolerance


@checked(printed=instance(PrintedValue), reproduction=instance(Reproduction))
def accepted_explanation(printed: PrintedValue, reproduction: Reproduction) -> Explanation | None:
    """The first explanation within tolerance of the printed value, if the value itself is not."""
    if _within(printed.value, reproduction.value, reproduction.tolerance):
        return None
    for explanation in reproduction.explanations:
        if _within(printed.value, explanation.value, reproduction.tolerance):
            return explanation
    return None


@checked(printed=instance(PrintedValue), reproduction=instance(Reproduction))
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


