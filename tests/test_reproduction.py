"""The ledger framework: computed statuses, named hypotheses, one reading per
statement, the registry, the CSVs and the counts by strength."""

import csv
import dataclasses
import io
import math

import pytest

from lg_avc.audit import ledger as ldg
from lg_avc.audit import printed as prv
from lg_avc.audit import reproduction
from lg_avc.audit import reproducers as rp
from lg_avc.audit.printed import PRINTED_VALUES, PrintedValue
from lg_avc.audit.hypotheses import HYPOTHESIS_REGISTER, hypothesis
from lg_avc.presentation import tables as tb

KNOWN = ("h", "typo", "grid", "a", "b")
HYPOTHESIS_IDS = [h.id for h in HYPOTHESIS_REGISTER]


def pv(value, key="x.case.q", unit="dB", form="number", group="", source=""):
    return PrintedValue(key, "Table 9.9", "IX", "a quantity", "3BM", value, unit, "context",
                        form, group=group, source=source)


def E(reason, value, hypothesis=None, **kw):
    return reproduction.Explanation(reason, value, hypothesis, **kw)


# --- the status of one value ------------------------------------------------------------

def test_status_follows_the_values_not_a_label():
    rep_ = reproduction.Reproduction(10.0, 0.5, (E("grid", 12.0, "grid"), E("typo", 14.0, "typo")))
    assert reproduction.judge(pv(10.4), rep_).status == "reproduced"
    v = reproduction.judge(pv(11.6), rep_)
    assert (v.status, v.reason, v.hypothesis, v.explained) == ("explained", "grid", "grid", 12.0)
    assert reproduction.judge(pv(13.9), rep_).hypothesis == "typo"
    v = reproduction.judge(pv(20.0), rep_)
    assert v.status == "not reproducible" and v.hypothesis == ""
    assert "-10" in v.reason and "grid -> 12" in v.reason and "typo -> 14" in v.reason
    assert v.tried == (("grid", 12.0), ("typo", 14.0))


def test_only_a_named_hypothesis_explains_and_rivals_are_named():
    unnamed = reproduction.Reproduction(0.0, 1.0, (E("a reading", 5.0),))
    assert reproduction.judge(pv(5.0), unnamed).status == "not reproducible"
    both = reproduction.Reproduction(0.0, 1.0, (E("a", 5.0, "a"), E("b", 5.5, "b")))
    v = reproduction.judge(pv(5.2), both)
    assert v.hypothesis == "a" and v.rivals == ("b",) and "also explained by b" in v.reason
    assert reproduction.judge(pv(1.0), both).status == "reproduced"        # |1 - 0| == tolerance
    assert reproduction.judge(pv(5.2), both, allowed=("b",)).hypothesis == "b"


def test_non_finite_values_never_count_as_agreement():
    v = reproduction.judge(pv(1.0), reproduction.Reproduction(math.inf, 1e9, (E("nan", math.nan, "h"),)))
    assert v.status == "not reproducible" and "no finite value" in v.reason


def test_a_value_resting_on_a_hypothesis_is_explained_never_reproduced():
    rep_ = reproduction.Reproduction(3.0, 0.01, hypothesis="h", note="rule")
    v = reproduction.judge(pv(3.0), rep_)
    assert (v.status, v.reason, v.hypothesis, v.explained, v.rivals, v.landing, v.tried) == (
        "explained", "rule", "h", 3.0, (), ("h",), (("h", 3.0),))
    assert "under h" in reproduction.judge(pv(4.0), rep_).reason


def test_an_approximate_statement_is_consistent_when_every_value_falls_in_its_interval():
    band = reproduction.Reproduction(2.0, math.nan, (E("rad/s as Hz", 30.0, "h", values=(20.0, 30.0)),),
                           admits=(1.0, 10.0), values=(1.5, 2.0))
    assert reproduction.judge(pv(1.0, form="approximate"), band).status == "consistent"
    outside = dataclasses.replace(band, values=(1.5, 12.0))
    assert reproduction.judge(pv(1.0, form="approximate"), outside).status == "not reproducible"
    # a hypothesis may change the interval the words admit
    reading = reproduction.Reproduction(65.0, math.nan, (E("10e2 as 10^2", 65.0, "h", admits=(31.6, 316.0)),),
                              admits=(316.0, 3162.0))
    assert reproduction.judge(pv(1000.0, form="approximate"), reading).hypothesis == "h"
    sign = reproduction.Reproduction(math.inf, math.nan, admits=(0.0, math.inf))
    assert reproduction.judge(pv(0.0, form="approximate"), sign).status == "consistent"


def test_the_form_of_the_value_and_of_its_reproduction_must_agree():
    with pytest.raises(ValueError, match="interval"):
        reproduction.judge(pv(1.0, form="approximate"), reproduction.Reproduction(1.0, 0.1))
    with pytest.raises(ValueError, match="tolerance"):
        reproduction.judge(pv(1.0), reproduction.Reproduction(1.0, 0.1, admits=(0.0, 2.0)))


def test_every_printed_value_has_a_form_and_only_inputs_name_a_source():
    for v in PRINTED_VALUES:
        assert v.form in ("number", "approximate", "input"), v.key
        assert (v.form == "input") == bool(v.source), v.key


def test_an_input_is_not_checked_whatever_the_model_gives():
    for model in (1.0, 99.0, math.nan):
        v = reproduction.judge(pv(1.0, form="input", source="a reference"), reproduction.Reproduction(model, 0.1))
        assert v.status == "input" and "a reference" in v.reason


def test_last_printed_digit():
    assert pv(6.08).last_digit == pytest.approx(0.01)
    assert dataclasses.replace(pv(6.08), text="6.080").last_digit == pytest.approx(0.001)
    assert pv(-1.0).last_digit == 1.0 and pv(0.5).last_digit == pytest.approx(0.1)
    assert prv.printed_value("section_5_2_2.[45].resonance_frequency").last_digit == 100.0


# --- the ledger -------------------------------------------------------------------------

@pytest.fixture(scope="module")
def full_ledger():
    return ldg.ledger()


@pytest.fixture(scope="module")
def entries(full_ledger):
    return ldg.hypothesis_entries(full_ledger)


def test_every_printed_value_has_one_ledger_row(full_ledger):
    assert [r.key for r in full_ledger] == [v.key for v in PRINTED_VALUES]
    assert len({r.key for r in full_ledger}) == len(full_ledger)


def test_every_row_follows_the_vocabulary(full_ledger):
    forms = {v.key: v.form for v in PRINTED_VALUES}
    allowed = {"number": {"reproduced", "explained", "not reproducible"},
               "approximate": {"consistent", "explained", "not reproducible"},
               "input": {"input"}}
    for r in full_ledger:
        assert r.status in allowed[forms[r.key]], r.key
        if r.status not in ("reproduced", "consistent"):
            assert r.reason.strip(), r.key
        if r.status == "explained":
            assert r.hypothesis in HYPOTHESIS_IDS, r.key
            if r.form == "number":
                assert abs(r.explained - r.printed) <= r.tolerance, r.key
        else:
            assert r.hypothesis == "" and math.isnan(r.explained), r.key
        if r.status == "reproduced":           # independent: no hypothesis behind the value
            assert rp.REPRODUCERS[r.key](prv.printed_value(r.key)).hypothesis is None


def test_no_unnamed_reading_is_left_hiding_an_explanation(full_ledger):
    for r in full_ledger:
        if r.status != "not reproducible" or r.form != "number":
            continue
        rep_ = rp.REPRODUCERS[r.key](prv.printed_value(r.key))
        for e in rep_.explanations:
            if e.hypothesis is None:
                assert not abs(e.value - r.printed) <= r.tolerance, (r.key, e.reason)


def test_the_printed_results_that_had_no_row_have_one(full_ledger):
    keys = {r.key for r in full_ledger}
    for key in ("section_4_2_5_1.all.lg_phase_shift", "section_4_2_5_2.all.z22_phase_shift",
                "section_4_3_5.all.z22_phase_shift", "section_4_3_5.all.z22_phase_shift_back",
                "section_6_2.all.z22_phase_shift", "section_4_2_5_2.all.z22_peak_count",
                "section_4_3_5.all.z22_peak_count", "section_6_2.all.z22_peak_count",
                "section_4_2_5_2.all.z22_peak_magnitude", "section_4_3_5.all.lg_peak_magnitude",
                "section_5_2_2.[45].lqr_displacement_min", "section_4_2_3.all.rhp_poles"):
        assert key in keys, key


def test_a_group_is_read_one_way():
    """Two edges of one band: a hypothesis that explains one edge but not the other
    explains neither; one that explains both explains both."""
    low = pv(10.0, key="b.x.low", form="approximate", group="b")
    high = pv(100.0, key="b.x.high", form="approximate", group="b")

    def band(values_h):
        def reproduce(p):
            side = min if p.key.endswith("low") else max
            per_edge = values_h[1:] if p.key.endswith("high") else values_h[:1]
            return reproduction.Reproduction(side((1.2, 3.4)), math.nan,
                                   (E("reading", side(per_edge), "h", values=per_edge),),
                                   admits=(10.0, 100.0), values=(1.2, 3.4))
        return {"b.x.low": reproduce, "b.x.high": reproduce}

    rows = ldg.ledger([low, high], band((7.9, 21.6)), known=KNOWN)
    assert [r.status for r in rows] == ["not reproducible", "not reproducible"]
    assert "no single reading" in rows[1].reason
    rows = ldg.ledger([low, high], band((12.0, 21.6)), known=KNOWN)
    assert [(r.status, r.hypothesis) for r in rows] == [("explained", "h")] * 2


def test_modified_printed_value_changes_the_status():
    reg = {"x.case.q": lambda p: reproduction.Reproduction(3.0, 0.01, (E("h", 4.0, "h"),))}
    statuses = [ldg.ledger([pv(v)], reg, known=KNOWN)[0].status for v in (3.0, 4.0, 5.0)]
    assert statuses == ["reproduced", "explained", "not reproducible"]
    with pytest.raises(KeyError, match="no reproducer"):
        ldg.ledger([pv(1.0, key="y.case.q")], reg, known=KNOWN)
    with pytest.raises(KeyError, match="unregistered hypotheses h"):
        ldg.ledger([pv(1.0)], reg)


def test_printed_values_can_be_replaced_to_probe_a_row():
    first = PRINTED_VALUES[0]
    changed = dataclasses.replace(first, value=first.value + 1000.0)
    (row,) = ldg.ledger([changed])
    assert row.printed == changed.value and row.status == "not reproducible"


def test_every_printed_value_has_exactly_one_registered_reproducer():
    assert sorted(rp.REPRODUCERS) == sorted(v.key for v in PRINTED_VALUES)


def test_csv_is_parseable_deterministic_and_complete():
    reg = {"x.case.q": lambda p: reproduction.Reproduction(3.0, 0.01, (E("h, with comma", 4.0, "h"),))}
    rows = ldg.ledger([pv(3.0), pv(4.0), pv(9.0)], reg, known=KNOWN)
    text = ldg.ledger_csv(rows)
    assert text == ldg.ledger_csv(rows)
    parsed = list(csv.DictReader(io.StringIO(text)))
    assert [p["status"] for p in parsed] == ["reproduced", "explained", "not reproducible"]
    assert parsed[1]["reason"] == "h, with comma" and parsed[1]["explained"] == "4"
    assert parsed[1]["hypothesis"] == "h" and parsed[0]["hypothesis"] == ""
    assert parsed[0]["explained"] == "nan" and parsed[0]["admits"] == ""


def test_category_counts_and_tables_add_up(full_ledger, entries):
    rows = full_ledger
    counts = ldg.category_counts(rows, entries=entries)
    assert sum(sum(c.values()) for c in counts.values()) == len(rows)
    assert len(tb.ledger_table(rows).cells) == len(rows)
    short = tb.ledger_table(rows, reason_width=20)
    assert all(len(row[-1]) <= 20 for row in short.cells)
    strength = tb.strength_table(rows, entries)
    assert strength.cells[-1][-1] == str(len(rows))
    assert len(tb.hypotheses_table(entries).cells) == len(HYPOTHESIS_REGISTER)


# --- hypotheses and their strength ------------------------------------------------------

def test_the_register_is_consistent():
    assert len(set(HYPOTHESIS_IDS)) == len(HYPOTHESIS_IDS)
    for h in HYPOTHESIS_REGISTER:
        assert h.how_found in ("independent evidence", "selected by fitting"), h.id
        assert (h.how_found == "selected by fitting") == bool(h.fitted_to), h.id


def test_every_explained_row_names_a_hypothesis_whose_entry_lists_it(full_ledger, entries):
    entries = {e.id: e for e in entries}
    assert list(entries) == list(HYPOTHESIS_IDS)
    for r in full_ledger:
        if r.status == "explained":
            assert r.key in entries[r.hypothesis].explains
            for rival in r.rivals:
                assert r.key in entries[rival].explains
    for e in entries.values():
        h = e.hypothesis
        assert set(e.explains) <= {r.key for r in full_ledger}
        assert set(e.predictions) == set(e.explains) - set(h.fitted_to)
        assert e.strength in ldg.STRENGTH_MEANINGS
        assert all(d in entries for d in h.depends_on)
        assert e.alternatives, h.id
        if math.isfinite(e.largest_residual):
            assert e.largest_residual <= 0.5 or h.id == "lqr_b_range"   # its tolerance is wider


def test_the_strengths_say_what_is_fitted(entries):
    entries = {e.id: e for e in entries}
    assert entries["matlab_grid"].strength == "corroborated"        # predicts Table 6.1 dB
    assert {"table_6_1.3bm.pole_magnitude"} <= set(entries["matlab_grid"].predictions)
    assert entries["matlab_grid"].chance < 0.01
    assert entries["table_6_2_model"].strength == "fitted"
    assert len(entries["table_6_2_model"].explains) == 8
    assert entries["rhp_eq_4_8"].strength == entries["rhp_eq_4_40"].strength == "ambiguous"
    assert entries["table_4_1_rule"].strength == "corroborated"      # by its search, not
    assert not entries["table_4_1_rule"].predictions                 # by predictions
    assert entries["ten_e2_power"].strength == "weak"
    assert entries["lqr_b_range"].strength == "weak"


def test_only_the_thesis_variant_of_the_table_4_1_rule_fits():
    rule = hypothesis("table_4_1_rule")
    search = rule.alternatives()[0]
    assert search.name.startswith(f"{3 * 2 * 2 * 3} variants searched")
    assert search.residual.startswith("1 match") and rule.chance() < 1e-6


def test_hypotheses_csv_has_one_row_per_hypothesis(entries):
    text = ldg.hypotheses_csv(entries)
    parsed = list(csv.DictReader(io.StringIO(text)))
    assert [p["id"] for p in parsed] == list(HYPOTHESIS_IDS)
    for p in parsed:
        h = hypothesis(p["id"])
        assert p["how_found"] == h.how_found and p["statement"] == h.statement
        assert int(p["explains"]) == len(p["explained_rows"].split())
    with pytest.raises(KeyError, match="known"):
        hypothesis("no such")


def test_the_categories_count_independent_reproductions_only(full_ledger, entries):
    counts = ldg.category_counts(full_ledger, entries=entries)
    total = {c: sum(g[c] for g in counts.values()) for c in ldg.LEDGER_CATEGORIES}
    assert sum(total.values()) == len(full_ledger)
    independent = [r for r in full_ledger if r.status == "reproduced"]
    assert total["reproduced"] == len(independent) and all(not r.hypothesis for r in independent)
    explained = sum(r.status == "explained" for r in full_ledger)
    assert explained == sum(n for c, n in total.items() if c.startswith("explained"))


# --- the rows the vocabulary changed ----------------------------------------------------

def test_chapter_5_rows_under_the_vocabulary(full_ledger):
    rows = {r.key: r for r in full_ledger}
    k = "section_5_1_5.[44]."
    assert rows[k + "settling_time_ratio"].status == "input"
    assert rows[k + "paper_resonance_band_low"].status == "consistent"
    # one reading for both edges of the state-space band
    low, high = rows[k + "state_space_resonance_band_low"], rows[k + "state_space_resonance_band_high"]
    assert low.status == high.status == "not reproducible"
    # "≈ 10e2": as written (1000 rad/s) the resonance is not there; read as 10^2 it is
    r = rows["section_5_2_2.[45].resonance_frequency"]
    assert r.printed == 1000.0 and not r.admits[0] <= r.reproduced <= r.admits[1]
    assert r.status == "explained" and r.hypothesis == "ten_e2_power"
    # the LQR side of "the same for both approaches" is computed (LQR C), and is not it
    for edge in ("min", "max"):
        lqr = rows[f"section_5_2_2.[45].lqr_displacement_{edge}"]
        assert abs(lqr.reproduced - lqr.printed) > lqr.tolerance
        assert lqr.hypothesis == "lqr_b_range"
        assert rows[f"section_5_2_2.[45].displacement_{edge}"].status == "reproduced"
