"""The claim verdicts: computed from the evidence, every claim quoted once, the README and
the CSV generated from them."""

from __future__ import annotations

import csv
import dataclasses
import io

import pytest

from lg_avc.audit import claims
from lg_avc.audit.claims import VERDICTS, verdict


@pytest.fixture(scope="module")
def verdicts():
    return claims.claim_verdicts()


def test_the_verdict_follows_the_evidence(verdicts):
    evidence = lambda holds, caveat="": dataclasses.replace(  # noqa: E731
        verdicts[0].evidence, holds=holds, caveat=caveat)
    assert verdict(evidence(None)) == "cannot be checked"
    assert verdict(evidence(False, "some caveat")) == "does not hold"
    assert verdict(evidence(True)) == "holds"
    assert verdict(evidence(True, "but")) == "holds with a caveat"


def test_every_verdict_is_the_rule_applied_to_its_evidence(verdicts):
    for v in verdicts:
        assert v.verdict in VERDICTS
        assert v.verdict == verdict(v.evidence), v.claim.key
        if v.verdict != "cannot be checked":
            assert v.evidence.value is not None and v.evidence.where != "—", v.claim.key
        if v.evidence.caveat:
            assert any(ch.isdigit() for ch in v.evidence.caveat), v.claim.key   # it quotes numbers


def test_claims_are_unique_and_cover_the_abstract_and_chapter_vii(verdicts):
    keys = [v.claim.key for v in verdicts]
    texts = [v.claim.text for v in verdicts]
    assert len(set(keys)) == len(keys) and len(set(texts)) == len(texts)
    locations = {v.claim.location for v in verdicts}
    assert {"Abstract", "Section 7.3", "Section 7.4", "Section 7.5", "Section 7.6"} <= locations
    assert locations <= {"Abstract", "Section 4.5", "Section 6.2", "Section 7.3", "Section 7.4",
                         "Section 7.5", "Section 7.6"}


def test_the_headline_verdicts(verdicts):
    by = {v.claim.key: v for v in verdicts}
    assert by["abstract_rhp_pole"].verdict == "does not hold"
    assert by["sec7_3_no_rhp"].verdict in ("holds", "holds with a caveat")
    assert by["sec7_3_state_space"].verdict == "does not hold"
    assert by["sec7_3_phase"].verdict == "does not hold"
    assert by["abstract_proposal"].evidence.value < 0            # F1 = F2 makes z2 larger
    resonance = by["abstract_resonance"].evidence
    assert resonance.value == pytest.approx(60.7, abs=0.05)
    assert "1082 m" in resonance.caveat


def test_mode_1_carries_most_of_the_h2_norm():
    share = claims.mode_1_h2_share("3BM")
    assert 0.5 < share < 1.0


def test_the_csv_holds_every_claim_with_its_verdict(verdicts):
    rows = list(csv.DictReader(io.StringIO(claims.claims_csv(verdicts))))
    assert [r["key"] for r in rows] == [v.claim.key for v in verdicts]
    assert [r["verdict"] for r in rows] == [v.verdict for v in verdicts]
