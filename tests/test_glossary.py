"""The glossary (the last section of notebook 00): every technical term a notebook uses is
defined there, one sentence each, and every notebook links to it."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

NOTEBOOKS = sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("[0-9][0-9]_*.ipynb"))
INDEX = NOTEBOOKS[0]
#: The anchor every notebook links to.
GLOSSARY_LINK = "00_index.ipynb#Glossary"


def glossary_lines() -> list[str]:
    """The lines of the glossary cell of notebook 00."""
    cells = json.loads(INDEX.read_text(encoding="utf-8"))["cells"]
    (cell,) = [c for c in cells if c.get("id") == "glossary"]
    return [line for line in "".join(cell["source"]).splitlines() if line]


#: Term -> its sentence.
GLOSSARY = dict(re.fullmatch(r"- \*\*(.+?)\*\*: (.+)", line).groups() for line in glossary_lines())

#: Technical terms (regular expressions, lower case) and the glossary entry that defines each.
JARGON = {
    r"affine in": "affine in c", r"anti-phase": "anti-phase mode", r"anti-resonance": "anti-resonance",
    r"air spring": "air spring", r"bode plot": "Bode plot", r"sensitivity integral":
    "Bode's sensitivity integral", r"body bounce": "body bounce", r"collocated": "collocated",
    r"complex modes?\b": "complex mode", r"cramer": "Cramer's rule", r"cycle rate": "cycle rate",
    r"damping ratio": "damping ratio", r"data tip": "data tip", r"den hartog": "Den Hartog's optimum",
    r"errat": "erratum", r"exosystem": "exosystem", r"feedforward": "feedforward",
    r"filtered-x|fxlms": "filtered-x LMS", r"\bforcer\b": "forcer", r"\bh2\b": "H2 norm",
    r"h-infinity": "H-infinity norm", r"half-power": "half-power bandwidth",
    r"in-phase": "in-phase mode", r"input scaling": "input scaling",
    r"internal[- ]model": "internal-model principle", r"invariant point": "invariant point",
    r"kalman": "Kalman's guaranteed margins", r"\blqr\b": "LQR", r"mass line": "mass line",
    r"mass-normali[sz]ed": "mass-normalised mode", r"logspace\(0, 2, 200\)": "MATLAB grid",
    r"modal damping": "modal damping ratio", r"modulus margin": "modulus margin",
    r"natural frequenc": "natural frequency", r"non-proportional": "non-proportional damping",
    r"phasor": "phasor", r"\bproportional damp": "proportional damping",
    r"quasi-static": "quasi-static", r"receptance": "receptance", r"relative degree":
    "relative degree", r"ledger": "reproduction ledger", r"riccati": "Riccati equation",
    r"root locus": "root locus", r"routh|hurwitz": "Routh-Hurwitz", r"secondary path":
    "secondary path", r"settling time": "settling time", r"shooting": "shooting",
    r"\bsprung": "sprung mass", r"state space": "state space", r"suspension travel":
    "suspension travel", r"\btdc\b": "TDC", r"transmissibility": "transmissibility",
    r"transmitted force|force on the base": "transmitted force", r"tuned (vibration )?absorber":
    "tuned vibration absorber", r"tyre deflection": "tyre deflection", r"wheel hop": "wheel hop",
    r"youla": "Youla parametrisation", r"zero-order hold": "zero-order hold",
}


def markdown(path: Path) -> str:
    cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    return "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")


def test_every_jargon_entry_names_a_glossary_term():
    assert set(JARGON.values()) <= set(GLOSSARY)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_every_term_a_notebook_uses_is_defined_and_linked(path):
    text = markdown(path).lower()
    used = {term for pattern, term in JARGON.items() if re.search(pattern, text)}
    assert used <= set(GLOSSARY), sorted(used - set(GLOSSARY))
    if path.stem == "00_index":
        assert "## glossary" in text
    else:
        assert GLOSSARY_LINK.lower() in text, f"{path.name} does not link to the glossary"


def test_the_glossary_is_one_sentence_per_term_in_alphabetical_order():
    assert INDEX.name == "00_index.ipynb" and len(GLOSSARY) == len(glossary_lines())
    assert list(GLOSSARY) == sorted(GLOSSARY, key=str.lower)
    for term, sentence in GLOSSARY.items():
        assert sentence.endswith(".") and (sentence[0].isupper() or sentence[0].isdigit()), term
        assert ". " not in sentence.replace("eq. ", "").replace("e.g. ", ""), term
