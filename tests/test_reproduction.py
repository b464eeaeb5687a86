"""The ledger framework: computed statuses, reasons, registry and CSV."""

import csv
import dataclasses
import io
import math
import sys
import types

import pytest

from lg_avc import reproduction as rep
from lg_avc.thesis_values import PRINTED_VALUES, PrintedValue


def pv(value, key="x.case.q", unit="dB"):
    return PrintedValue(key, "Table 9.9", "IX", "a quantity", "3BM", value, unit, "context")


def test_status_follows_the_values_not_a_label():
    rep_ = rep.Reproduction(10.0, 0.5, (rep.Explanation("grid", 12.0), rep.Explanation("typo", 14.0)))
    assert rep.judge(pv(10.4), rep_)[0] == "reproduced"
    assert rep.judge(pv(11.6), rep_) == ("explained", "grid")
    assert rep.judge(pv(13.9), rep_) == ("explained", "typo")
    status, reason = rep.judge(pv(20.0), rep_)
    assert status == "not reproducible"
    assert "-10" in reason and "grid -> 12" in reason and "typo -> 14" in reason


def test_first_matching_explanation_wins_and_boundaries_are_inclusive():
    rep_ = rep.Reproduction(0.0, 1.0, (rep.Explanation("a", 5.0), rep.Explanation("b", 5.5)))
    assert rep.judge(pv(1.0), rep_)[0] == "reproduced"           # |1 - 0| == tolerance
    assert rep.judge(pv(5.2), rep_) == ("explained", "a")
    assert rep.accepted_explanation(pv(5.2), rep_).reason == "a"
    assert rep.accepted_explanation(pv(0.5), rep_) is None       # reproduced: none needed


def test_non_finite_values_never_count_as_agreement():
    rep_ = rep.Reproduction(math.inf, 1e9, (rep.Explanation("nan", math.nan),))
    status, reason = rep.judge(pv(1.0), rep_)
    assert status == "not reproducible" and "no finite value" in reason


@pytest.fixture(scope="module")
def full_ledger():
    return rep.ledger()


def test_ledger_has_one_row_per_printed_value_and_reasons_where_needed(full_ledger):
    rows = full_ledger
    assert [r.key for r in rows] == [v.key for v in PRINTED_VALUES]
    assert len({r.key for r in rows}) == len(rows)
    for r in rows:
        assert r.status in rep.STATUSES
        if r.status != "reproduced":
            assert r.reason.strip(), r.key
        if r.status == "explained":
            assert math.isfinite(r.explained) and abs(r.explained - r.printed) <= r.tolerance
        else:
            assert math.isnan(r.explained)


def test_modified_printed_value_changes_the_status():
    registry = {"x.case.q": lambda p: rep.Reproduction(3.0, 0.01, (rep.Explanation("h", 4.0),))}
    statuses = [rep.ledger([pv(v)], registry)[0].status for v in (3.0, 4.0, 5.0)]
    assert statuses == ["reproduced", "explained", "not reproducible"]
    # a value without a reproducer is reported, not skipped
    (row,) = rep.ledger([pv(1.0, key="y.case.q")], registry)
    assert row.status == "not reproducible" and "no reproducer" in row.reason


def test_two_modules_registering_one_key_is_an_error(monkeypatch):
    for name in ("_fake_a", "_fake_b"):
        module = types.ModuleType(name)
        module.REPRODUCERS = {"k": lambda p: rep.Reproduction(0.0, 0.0)}
        monkeypatch.setitem(sys.modules, name, module)
    assert set(rep.reproducers(("_fake_a",))) == {"k"}
    with pytest.raises(ValueError, match="two reproducers"):
        rep.reproducers(("_fake_a", "_fake_b"))


def test_csv_is_parseable_deterministic_and_complete(tmp_path):
    registry = {"x.case.q": lambda p: rep.Reproduction(3.0, 0.01, (rep.Explanation("h, with comma", 4.0),))}
    rows = rep.ledger([pv(3.0), pv(4.0), pv(9.0)], registry)
    text = rep.ledger_csv(rows)
    assert text == rep.ledger_csv(rows)
    parsed = list(csv.DictReader(io.StringIO(text)))
    assert [p["status"] for p in parsed] == ["reproduced", "explained", "not reproducible"]
    assert parsed[1]["reason"] == "h, with comma" and parsed[1]["explained"] == "4"
    assert parsed[0]["explained"] == "nan"
    path = tmp_path / "ledger.csv"
    rep.write_ledger_csv(path, rows)
    assert path.read_text(encoding="utf-8") == text


def test_status_counts_and_tables_add_up(full_ledger):
    rows = full_ledger
    counts = rep.status_counts(rows)
    assert sum(sum(c.values()) for c in counts.values()) == len(rows)
    table = rep.status_table(rows)
    assert table.cells[-1][0] == "total" and table.cells[-1][-1] == str(len(rows))
    assert len(rep.ledger_table(rows).cells) == len(rows)
    short = rep.ledger_table(rows, reason_width=20)
    assert all(len(row[-1]) <= 20 for row in short.cells)


def test_printed_values_can_be_replaced_to_probe_a_row():
    first = PRINTED_VALUES[0]
    changed = dataclasses.replace(first, value=first.value + 1000.0)
    (row,) = rep.ledger([changed])
    assert row.printed == changed.value and row.status == "not reproducible"
