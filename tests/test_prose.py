"""A guard on the prose: every number a notebook's Markdown quotes comes from somewhere.

nbval compares the outputs of the code cells but not the Markdown around them,
so a sentence can keep quoting a number the model no longer gives. This test
extracts every number of a notebook's Markdown (after removing equation,
figure, table and section numbers, citations, years, case names, identifiers
such as ``k_1`` or ``z_{22}``, powers of ten, inline code and numbered
headings) and fails unless it

* appears, to its quoted precision, among the numbers of that notebook's
  outputs (a number of two or more significant digits matches an output that
  rounds to it; a one-digit number must appear as a token);
* is a value the thesis prints (:data:`lg_avc.audit.PRINTED_VALUES`); or
* is in the notebook's entry of :data:`ALLOWED` below, with the reason.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from lg_avc.audit.printed import PRINTED_VALUES

NOTEBOOKS = sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("[0-9][0-9]_*.ipynb"))

#: Numbers that may appear in a notebook's prose without an output, with the reason.
ALLOWED: dict[str, dict[str, str]] = {
    "*": {
        "180": "phase angle of the sign convention (±180° are the same angle)",
        "-180": "phase angle of the sign convention (a lag of 180°)",
        "90": "phase angle: the quarter turn of the FXLMS stability limit",
        "20": "the 20 of 20 log10, the decibel",
    },
    "00_index": {      # the results table (generated from the ledger) and the glossary
        "1": "ledger-row counts of the results table; unit factors in the glossary's formulas",
        "2": "ledger-row counts of the results table; the 2 of 2 pi/T and logspace(0, 2, 200)",
        "3": "ledger-row counts of the results table; the 3 dB of the half-power bandwidth",
        "4": "ledger-row counts of the results table",
        "5": "ledger-row counts of the results table; the 5 % damping of ext9_04's caption",
        "6": "ledger-row counts of the results table",
        "9": "ledger-row counts of the results table",
        "0": "the 0 of logspace(0, 2, 200) and of equations written out in the glossary",
        "-1": "the critical point -1 of the modulus margin (glossary)",
        "-20": "the +/-20 % errors in k1, k2, k3, c of ext7_04's caption (an input of its sweep)",
        "0.14": "the 5BM cycle time of Table 4.1 (glossary: cycle rate)",
        "0.22": "the 3BM and 3BC cycle time of Table 4.1 (glossary: cycle rate)",
        "2.9": "the forcer's mass, section 4.1.4 (glossary: forcer)",
        "20": "the 20 of 20 log10 (glossary: dB re 1 m per unit input, input scaling)",
        "200": "the 200 of logspace(0, 2, 200); the thumbnail width of the results table",
        "60": "the 60-degree phase margin of Kalman's guaranteed margins (glossary)",
    },
    "03_methodology": {
        "2.5": "(0.22/0.14)^2, the ratio of the squared cycle times, worked in the sentence",
        "17": "87.5/75 - 1, the growth of the printed impact force, worked in the sentence",
    },
    "05_quarter_car_validation": {
        "160": "the printed tyre stiffness of Tables 5.1 and 5.3, 160 kN/m (an input)",
    },
    "06_case_study": {
        "0.01": "the 5BM zero miss of the hypothesis table above, rounded to one digit",
        "0.3": "the largest (b) difference of the Table 6.1 comparison above, rounded",
        "2000": "the upper end of the candidate grids searched (lg_avc.audit.case_study.GRID_SEARCH)",
    },
    "09_explore": {
        "1": "the unit factor of (1 + e) e^{j phi}, a counter-force delivered without error",
        "2": "the 2 of omega_0 = 2 pi / T, the definition of the cycle rate",
    },
}

REF = re.compile(r"""(?xim)
   ^\#+\s*[A-Z]?\d+(?:\.\d+)*                      # numbered headings
 | ^\s*\d+\.\s                                   # numbered list items
 | \b\d+-DOF\b                                    # 2-DOF
 | \b10\^\{?-?\d+\}?                             # powers of ten
 |
   \b(?:eqs?\.|equations?|figures?|figs?\.|tables?|sections?|chapters?|appendix|appendices|steps?|items?|points?|rows?|cells?|columns?|notebooks?)\s*
       \(?[A-Z]?\d+(?:\.\d+)*[a-z]?\)?(?:\s*(?:[–\-,]|and|to|&)\s*\(?[A-Z]?\d+(?:\.\d+)*[a-z]?\)?)*
 | \[\d+(?:\s*,\s*\d+)*\]                       # citations [44], [3, 13]
 | \(\d+\.\d+[a-z]?\)                            # (4.13)
 | \b\d+\s*\(\d{4}\)\s*\d+[–-]\d+                # 311 (2008) 440-460
 | \b(?:19|20)\d\d\b                             # years
 | \b[0-9]+B[MC]\b                               # case names 3BM
 | \b(?:fig|ext)\d+_\d+\w*                       # figure file names
 | \b\d\d_\w+\.ipynb | \b\d\d_\w+                # notebook names
 | [A-Za-z]+_?\{?\d+\}?                          # identifiers k1, z_{22}, H2, x_p1
 | \\[a-zA-Z]+                                   # latex commands
 | \^\{?-?\d+\}?                                 # exponents
 | _\{?\d+\}?                                    # subscripts
 | \d+(?:st|nd|rd|th)\b                          # ordinals
 | `[^`]*`                                       # inline code
""")
NUMBER = re.compile(r"(?<![\w.])[-−]?\d+(?:\.\d+)?(?:e[-+]?\d+)?(?![\w.]\d)(\s*%)?")
OUTPUT_NUMBER = re.compile(r"[-−]?\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def quoted_numbers(markdown: str) -> list[tuple[str, bool]]:
    """``(number as written, followed by %)`` for every number left after the references."""
    text = REF.sub(" ", markdown)
    return [(m.group(0).rstrip(" %").replace("−", "-"), bool(m.group(1)))
            for m in NUMBER.finditer(text)]


def output_text(nb: dict) -> str:
    parts = []
    for cell in nb["cells"]:
        for out in cell.get("outputs", []):
            if "text" in out:
                parts.append("".join(out["text"]))
            for mime, value in out.get("data", {}).items():
                if mime.startswith("text/"):
                    parts.append("".join(value) if isinstance(value, list) else value)
    return "\n".join(parts)


def backed_by(token: str, percent: bool, text: str, values: list[float]) -> bool:
    """True if ``token`` appears in ``text`` or one of ``values`` rounds to it."""
    if re.search(rf"(?<![\w.]){re.escape(token.lstrip('-'))}(?![\w]|\.\d)", text):
        return True
    digits = len(token.lstrip("-0.").replace(".", "").split("e")[0])
    if digits < 2:
        return False
    x = abs(float(token))
    decimals = len(token.split(".")[1].split("e")[0]) if "." in token else 0
    candidates = [abs(v) for v in values] + ([100 * abs(v) for v in values] if percent else [])
    return any(round(v, decimals) == x for v in candidates)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_every_number_in_the_prose_is_computed_printed_or_allowed(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    markdown = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")
    text = output_text(nb)
    values = [float(m.group(0).replace("−", "-")) for m in OUTPUT_NUMBER.finditer(text)]
    values += [v.value for v in PRINTED_VALUES]
    allowed = {**ALLOWED["*"], **ALLOWED.get(path.stem, {})}
    stray = sorted({token for token, percent in quoted_numbers(markdown)
                    if token not in allowed and not backed_by(token, percent, text, values)})
    assert not stray, f"{path.name}: numbers in the Markdown with no output behind them: {stray}"


def test_every_allowed_number_is_still_quoted():
    for path in NOTEBOOKS:
        nb = json.loads(path.read_text(encoding="utf-8"))
        markdown = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")
        quoted = {token for token, _ in quoted_numbers(markdown)}
        unused = set(ALLOWED.get(path.stem, {})) - quoted
        assert not unused, f"{path.name}: allowed but no longer quoted: {sorted(unused)}"


def test_the_guard_catches_a_stale_number():
    nb = {"cells": [{"cell_type": "code", "outputs": [{"text": ["peak 23.21 dB at 2.583 rad/s"]}]}]}
    text = output_text(nb)
    values = [float(m.group(0)) for m in OUTPUT_NUMBER.finditer(text)]
    assert backed_by("23.2", False, text, values) and backed_by("2.583", False, text, values)
    assert not backed_by("21.8", False, text, values)
    assert quoted_numbers("Figure 4.7, eq. 4.13, [44], 3BM, $k_1$, $10^{4}$ and 23.2 dB") == [("23.2", False)]
