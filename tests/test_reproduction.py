"""The ledger framework: computed statuses, reasons, registry and CSV."""

import csv
import dataclasses
import io
import math
import types

import pytest

from lg_avc import audit as au
from lg_avc.audit import PRINTED_VALUES, PrintedValue, registry
from lg_avc.presentation import ledger_view as lv


def pv(value, key="x.case.q", unit="dB"):
    return PrintedValue(key, "Table 9.9", "IX", "a quantity", "3BM", value, unit, "context")


def test_status_follows_the_values_not_a_label():
    rep_ = au.Reproduction(10.0, 0.5, (au.Explanation("grid", 12.0), au.Explanation("typo", 14.0)))
    assert au.judge(pv(10.4), rep_)[0] == "reproduced"
    assert au.judge(pv(11.6), rep_) == ("explained", "grid")
    assert au.judge(pv(13.9), rep_) == ("explained", "typo")
    status, reason = au.judge(pv(20.0), rep_)
    assert status == "not reproducible"
    assert "-10" in reason and "grid -> 12" in reason and "typo -> 14" in reason


def test_first_matching_explanation_wins_and_boundaries_are_inclusive():
    rep_ = au.Reproduction(0.0, 1.0, (au.Explanation("a", 5.0), au.Explanation("b", 5.5)))
    assert au.judge(pv(1.0), rep_)[0] == "reproduced"           # |1 - 0| == tolerance
    assert au.judge(pv(5.2), rep_) == ("explained", "a")
    assert au.accepted_explanation(pv(5.2), rep_).reason == "a"
    assert au.accepted_explanation(pv(0.5), rep_) is None       # reproduced: none needed


def test_non_finite_values_never_count_as_agreement():
    rep_ = au.Reproduction(math.inf, 1e9, (au.Explanation("nan", math.nan),))
    status, reason = au.judge(pv(1.0), rep_)
    assert status == "not reproducible" and "no finite value" in reason


@pytest.fixture(scope="module")
def full_ledger():
    return au.ledger()


def test_ledger_has_one_row_per_printed_value_and_reasons_where_needed(full_ledger):
    rows = full_ledger
    assert [r.key for r in rows] == [v.key for v in PRINTED_VALUES]
    assert len({r.key for r in rows}) == len(rows)
    for r in rows:
        assert r.status in au.STATUSES
        if r.status != "reproduced":
            assert r.reason.strip(), r.key
        if r.status == "explained":
            assert math.isfinite(r.explained) and abs(r.explained - r.printed) <= r.tolerance
        else:
            assert math.isnan(r.explained)


def test_modified_printed_value_changes_the_status():
    registry = {"x.case.q": lambda p: au.Reproduction(3.0, 0.01, (au.Explanation("h", 4.0),))}
    statuses = [au.ledger([pv(v)], registry)[0].status for v in (3.0, 4.0, 5.0)]
    assert statuses == ["reproduced", "explained", "not reproducible"]
    # a value without a reproducer is an error, not a row
    with pytest.raises(KeyError, match="no reproducer"):
        au.ledger([pv(1.0, key="y.case.q")], registry)


def fake_module(name, keys):
    module = types.ModuleType(name)
    module.REPRODUCERS = {k: (lambda p: au.Reproduction(0.0, 0.0)) for k in keys}
    return module


def test_the_registry_refuses_a_duplicate_a_missing_and_an_unknown_reproducer():
    values = [pv(1.0, key="k")]
    a, b = fake_module("a", ["k"]), fake_module("b", ["k"])
    assert set(registry.merge((a,), values)) == {"k"}
    with pytest.raises(registry.RegistryError, match="two reproducers"):
        registry.merge((a, b), values)
    with pytest.raises(registry.RegistryError, match="no reproducer is registered for k2"):
        registry.merge((a,), values + [pv(1.0, key="k2")])
    with pytest.raises(registry.RegistryError, match="does not print: extra"):
        registry.merge((fake_module("c", ["k", "extra"]),), values)


def test_every_printed_value_has_exactly_one_registered_reproducer():
    assert sorted(au.REPRODUCERS) == sorted(v.key for v in PRINTED_VALUES)
    counts = {}
    for module in registry.REPRODUCER_SOURCES:
        for key in module.REPRODUCERS:
            counts[key] = counts.get(key, 0) + 1
    assert set(counts.values()) == {1}


def test_csv_is_parseable_deterministic_and_complete(tmp_path):
    registry = {"x.case.q": lambda p: au.Reproduction(3.0, 0.01, (au.Explanation("h, with comma", 4.0),))}
    rows = au.ledger([pv(3.0), pv(4.0), pv(9.0)], registry)
    text = au.ledger_csv(rows)
    assert text == au.ledger_csv(rows)
    parsed = list(csv.DictReader(io.StringIO(text)))
    assert [p["status"] for p in parsed] == ["reproduced", "explained", "not reproducible"]
    assert parsed[1]["reason"] == "h, with comma" and parsed[1]["explained"] == "4"
    assert parsed[0]["explained"] == "nan"
    path = tmp_path / "ledger.csv"
    au.write_ledger_csv(path, rows)
    assert path.read_text(encoding="utf-8") == text


def test_status_counts_and_tables_add_up(full_ledger):
    rows = full_ledger
    counts = au.status_counts(rows)
    assert sum(sum(c.values()) for c in counts.values()) == len(rows)
    table = lv.status_table(rows)
    assert table.cells[-1][0] == "total" and table.cells[-1][-1] == str(len(rows))
    assert len(lv.ledger_table(rows).cells) == len(rows)
    short = lv.ledger_table(rows, reason_width=20)
    assert all(len(row[-1]) <= 20 for row in short.cells)


def test_printed_values_can_be_replaced_to_probe_a_row():
    first = PRINTED_VALUES[0]
    changed = dataclasses.replace(first, value=first.value + 1000.0)
    (row,) = au.ledger([changed])
    assert row.printed == changed.value and row.status == "not reproducible"
