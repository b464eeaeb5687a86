"""Verdicts on claims: the record of one claim, its computed evidence, and the rule that
turns the evidence into a verdict.

A :class:`Claim` quotes a sentence of the thesis verbatim with its location and
names a function that computes its :class:`Evidence`: the quantity, its value,
the criterion under which the claim holds, that criterion evaluated
(``holds``), and a caveat that a second computed fact attaches. The verdict is
computed from the evidence, never typed (:func:`verdict`):

``cannot be checked``
    nothing in the model decides it (``holds is None``);
``does not hold``
    the criterion is false;
``holds with a caveat``
    the criterion is true and a caveat was raised;
``holds``
    the criterion is true and no caveat was raised.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

from lg_avc.core.arguments import EXTENDED_REAL_RULE
from lg_avc.core.validation import (
    ParameterSet,
    checked,
    choice,
    flag,
    function,
    instance,
    optional,
    param,
    text,
)

__all__ = ["VERDICTS", "Evidence", "Claim", "ClaimVerdict", "verdict", "judge_claim"]

#: The verdict vocabulary, strongest agreement first.
VERDICTS = ("holds", "holds with a caveat", "does not hold", "cannot be checked")

_LOCATIONS = ("Abstract", "Section 4.5", "Section 6.2", "Section 7.3", "Section 7.4", "Section 7.5",
              "Section 7.6")


#: A computed value: a real number (``inf`` allowed: a response cancelled exactly).
_VALUE = EXTENDED_REAL_RULE


@checked(quantity=text(), value=optional(_VALUE), unit=text(nonempty=False), criterion=text(),
         holds=optional(flag()), caveat=text(nonempty=False), where=text())
@dataclasses.dataclass(frozen=True)
class Evidence:
    """What the model says about one claim.

    Attributes
    ----------
    quantity : str
        What is computed, with its input, output and case.
    value : float or None
        The computed value (``None`` when nothing can be computed).
    unit : str
    criterion : str
        The condition under which the claim holds, in words.
    holds : bool or None
        The criterion evaluated on the computed values (``None``: the model
        cannot decide the claim).
    caveat : str
        Non-empty when a second computed fact qualifies a claim that holds
        (it quotes that fact's numbers).
    where : str
        The notebook and section that compute and show the evidence.
    """

    quantity: str
    value: float | None
    unit: str
    criterion: str
    holds: bool | None
    caveat: str
    where: str


@dataclasses.dataclass(frozen=True)
class Claim(ParameterSet):
    """One claim sentence of the thesis and the function that computes its evidence."""

    key: str = param(text())
    location: str = param(choice(_LOCATIONS))
    text: str = param(text())
    evidence: Callable[[], Evidence] = param(function())


@checked(evidence=instance(Evidence))
def verdict(evidence: Evidence) -> str:
    """The verdict the evidence gives (see the module docstring)."""
    if evidence.holds is None:
        return "cannot be checked"
    if not evidence.holds:
        return "does not hold"
    return "holds with a caveat" if evidence.caveat else "holds"


@dataclasses.dataclass(frozen=True)
class ClaimVerdict:
    """A claim with its evidence and computed verdict."""

    claim: Claim
    evidence: Evidence
    verdict: str


@checked(claim=instance(Claim))
def judge_claim(claim: Claim) -> ClaimVerdict:
    """Compute the evidence of ``claim`` and its verdict."""
    evidence = claim.evidence()
    return ClaimVerdict(claim, evidence, verdict(evidence))
