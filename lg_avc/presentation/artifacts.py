"""The derived text files of the workbook, rendered from the package.

:data:`ARTIFACTS` lists every file the report command writes besides the
notebooks and their figures: the ledger CSV, the hypotheses CSV, the claim
verdicts and the generated sections of the README. Each entry is a path relative
to the project root and a function from
the file's current text (``""`` if it does not exist) to its new text; the
report builder writes them, and a test checks that the committed files equal
what the functions give.
"""

from __future__ import annotations

from collections.abc import Callable

from lg_avc.audit.claims.thesis import claims_csv
from lg_avc.audit.evidence import hypotheses_csv, hypothesis_entries
from lg_avc.audit.ledger import ledger, ledger_csv
from lg_avc.core.validation import checked, function
from lg_avc.presentation.catalog import readme_with_results
from lg_avc.presentation.findings import readme_with_findings

__all__ = ["ARTIFACTS", "render"]


def _ledger_csv(_current: str) -> str:
    return ledger_csv(ledger())


def _hypotheses_csv(_current: str) -> str:
    return hypotheses_csv(hypothesis_entries(ledger()))


def _claims_csv(_current: str) -> str:
    return claims_csv()


def _readme(current: str) -> str:
    return readme_with_findings(readme_with_results(current))


#: Path relative to the project root -> function of the current text giving the new text.
ARTIFACTS: dict[str, Callable[[str], str]] = {
    "figures/reproduction_ledger.csv": _ledger_csv,
    "figures/hypotheses.csv": _hypotheses_csv,
    "figures/claims.csv": _claims_csv,
    "README.md": _readme,
}


@checked(read=function())
def render(read: Callable[[str], str]) -> dict[str, str]:
    """The new text of every artifact; ``read(path)`` gives a file's current text or ``""``."""
    return {path: make(read(path)) for path, make in ARTIFACTS.items()}
