"""Chapter VI: Tables 6.1/6.2 in the ledger, the MATLAB-grid hypothesis, the new
frequency functions, the ranking and Appendix A."""

import dataclasses
import math

import control as ct
import numpy as np
import pytest

from lg_avc.core import avc
from lg_avc.core import frequency as fr
from lg_avc.core import logspace
from lg_avc.core import parameters
from lg_avc.core import resolved as rs
from lg_avc.core import validation
from lg_avc.audit import ledger as ldg
from lg_avc.audit import printed as prv
from lg_avc.audit.printed import PRINTED_VALUES, printed_values
from lg_avc.audit import case_cells as acs
from lg_avc.audit import reproducers as rp
from lg_avc.studies import case_study as cs

TABLE_KEYS = [v.key for v in printed_values("table_6_1.") + printed_values("table_6_2.")]


@pytest.fixture(scope="module")
def rows():
    return {r.key: r for r in ldg.ledger(table_values(), rp.REPRODUCERS)}


def table_values(values=PRINTED_VALUES):
    return tuple(v for v in values if v.key in set(TABLE_KEYS))


def modified(key, value):
    return tuple(dataclasses.replace(v, value=value) if v.key == key else v for v in PRINTED_VALUES)


# --- the ledger rows of Tables 6.1 and 6.2 ---------------------------------------------

def test_every_table_cell_has_a_reproducer_and_a_ledger_row(rows):
    assert len(TABLE_KEYS) == 6 + 18
    assert {k for k in rp.REPRODUCERS if k.startswith("table_6")} == set(TABLE_KEYS)
    full = {r.key for r in ldg.ledger()}
    assert set(TABLE_KEYS) <= full
    assert set(rows) == set(TABLE_KEYS)


def test_non_reproduced_rows_have_a_reason_naming_what_was_tried(rows):
    for r in rows.values():
        if r.status != "reproduced":
            assert r.reason.strip()
        if r.status == "not reproducible":
            assert "hypotheses tried" in r.reason and "logspace(0, 2, 200)" in r.reason


@pytest.mark.parametrize("key", ["table_6_1.3bm.pole_magnitude", "table_6_2.5bm.lg_pole_frequency",
                                 "table_6_2.3bc.lm_pole_magnitude"])
def test_changing_a_printed_value_changes_its_status(rows, key):
    assert rows[key].status == "explained"
    values = modified(key, rows[key].printed + 1.0)
    (row,) = [r for r in ldg.ledger(table_values(values), rp.REPRODUCERS) if r.key == key]
    assert row.status == "not reproducible" and row.printed == rows[key].printed + 1.0
    # the other rows do not move
    others = {r.key: r.status for r in ldg.ledger(table_values(values), rp.REPRODUCERS) if r.key in rows}
    assert all(others[k] == rows[k].status for k in rows if k != key)


def test_a_printed_value_equal_to_the_model_is_reproduced(rows):
    key = "table_6_2.3bm.lg_zero_frequency"
    exact = rows[key].reproduced
    (row,) = [r for r in ldg.ledger(table_values(modified(key, round(exact, 3))), rp.REPRODUCERS) if r.key == key]
    assert row.status == "reproduced"


def test_zero_frequencies_agree_only_under_the_grid_hypothesis(rows):
    """The tolerance is the printed precision (half a unit of the 4th digit). The exact
    zeros |z| = sqrt((k1 + k2)/M1)-ish lie 0.3 % (3BM/3BC) and 0.95 % (5BM) from the printed
    values, far outside it; the plotted dip on logspace(0, 2, 200) lies inside it."""
    for case in ("3bm", "3bc", "5bm"):
        r = rows[f"table_6_2.{case}.lg_zero_frequency"]
        p = parameters.TABLE_4_1[case.upper()]
        assert r.tolerance == pytest.approx(0.0005)
        assert r.reproduced == pytest.approx(math.sqrt((p.k1 + p.k2) / p.M1), rel=1e-12)
        assert abs(r.reproduced - r.printed) > 10 * r.tolerance
        assert r.status == "explained" and abs(r.explained - r.printed) <= r.tolerance
        assert r.explained in acs.matlab_grid().omega


def test_statuses_of_tables_6_1_and_6_2(rows):
    statuses = [r.status for r in rows.values()]
    assert statuses.count("reproduced") == 0
    assert [k for k, r in rows.items() if r.status == "not reproducible"] == \
        ["table_6_2.5bm.lg_zero_magnitude"]
    for v in printed_values("table_6_1."):
        reason = rows[v.key].reason
        assert "logspace(0, 2, 200) point" in reason and "k2 = k1 + k3" not in reason
        if v.unit == "dB":
            assert "model as printed" in reason      # the grid alone explains Table 6.1
    for v in printed_values("table_6_2."):
        if v.unit == "dB" and rows[v.key].status == "explained":
            assert "k2 = k1 + k3" in rows[v.key].reason
    # every explained cell names its hypothesis: the grid, or the grid and the Table 6.2 model
    for key, r in rows.items():
        if r.status == "explained":
            model = key.startswith("table_6_2.") and r.unit == "dB"
            assert r.hypothesis == ("table_6_2_model" if model else "matlab_grid"), key


def test_undamped_peaks_are_unbounded_and_table_6_1_is_the_grid_value(rows):
    for case in ("3bm", "3bc", "5bm"):
        r = rows[f"table_6_1.{case}.pole_magnitude"]
        assert math.isinf(r.reproduced)
        assert abs(r.explained - r.printed) <= 0.005


def test_force_scaling_shifts_every_3bc_cell_by_the_force_ratio():
    shift = 20 * math.log10(parameters.TABLE_4_1["3BC"].F2 / parameters.TABLE_4_1["3BM"].F2)
    for table in ("6.1", "6.2"):
        cells = map(acs.compare_cell, printed_values(f"table_{table.replace('.', '_')}."))
        by = {(c.case, c.feature): c for c in cells if c.quantity == "magnitude"}
        for (case, feature), c in by.items():
            if case == "3BC":
                other = by[("3BM", feature)]
                assert c.grid - other.grid == pytest.approx(shift, abs=1e-9)
                assert c.at_printed - other.at_printed == pytest.approx(shift, abs=1e-9)


# --- the MATLAB grid --------------------------------------------------------------------

def test_one_logspace_grid_holds_every_printed_frequency():
    fit = acs.grid_fit()
    assert str(fit.best) == "logspace(0, 2, 200)"
    assert fit.explained.max() == fit.frequencies.size == 8
    assert fit.chance < 0.05
    assert np.all(fit.indices >= 0)
    grid = acs.matlab_grid()
    assert np.all(np.abs(grid.omega[fit.indices] - fit.frequencies)
                  <= fr.significant_half_unit(fit.frequencies, 4))
    assert acs.grid_consistency(grid) == 12
    assert all(g.contains_points_of(grid) for g in fit.full)
    assert not logspace.LogspaceGrid(-1, 1, 200).contains_points_of(grid)
    # a finer lattice through the same points puts the plotted peaks elsewhere
    assert acs.grid_consistency(logspace.LogspaceGrid(0, 2, 399)) < 12


def test_hypotheses_reproduce_the_3bm_and_3bc_table_6_2_magnitudes():
    final = acs.HYPOTHESES[1]
    for case in ("3BM", "3BC"):
        for feature in cs.FEATURES["6.2"]:
            key = f"table_6_2.{case.lower()}.{feature}_magnitude"
            printed = prv.printed_value(key).value
            got = acs.feature_values("6.2", case, feature, final).sampled.magnitude_db
            assert abs(got - printed) <= acs.table_tolerance(printed)


def test_dropping_either_coupling_entry_gives_the_same_z22():
    w = acs.matlab_grid().omega
    for case in parameters.CASES:
        lg = dataclasses.replace(acs.HYPOTHESES[1], dropped_coupling="lg").after_avc(case)
        lm = dataclasses.replace(acs.HYPOTHESES[1], dropped_coupling="lm").after_avc(case)
        np.testing.assert_allclose(fr.frequency_response(lg[1, 1], w, 0, 0), fr.frequency_response(lm[1, 1], w, 0, 0),
                                   rtol=1e-10)
        assert lg.A[3, 1] == 0 and lm.A[1, 3] == 0 and lg.A[1, 3] != 0


def test_hypothesis_parameters():
    h = acs.HYPOTHESES[-1]
    assert h.parameters("3BM").k2 == pytest.approx(101.17 + 165.29)
    assert h.parameters("3BM").c == 3.26            # the rule reproduces the printed value
    assert h.parameters("5BM").c == 5.13
    assert acs.AS_PRINTED.parameters("3BM") == parameters.TABLE_4_1["3BM"]
    with pytest.raises(validation.ParameterError, match="dropped_coupling"):
        acs.ModelHypothesis("x", "x", dropped_coupling="both")


def test_damping_fit_finds_half_the_coupling():
    C, resid = acs.fit_damping_matrix("5BM")
    assert np.max(np.abs(resid)) < 1e-8
    np.testing.assert_allclose(C, [[1.0, -0.5], [-0.5, 1.0]], atol=0.01)


def test_bad_keys_tables_and_features_fail_clearly():
    with pytest.raises(validation.ParameterError, match="Table 6.1/6.2 cell"):
        acs.compare_cell(dataclasses.replace(PRINTED_VALUES[0]))
    with pytest.raises(validation.ParameterError, match="Table 6.2.feature must be one of"):
        acs.feature_values("6.2", "3BM", "pole")
    with pytest.raises(validation.ParameterError, match="feature_values.case must be a Table 4.1 case name"):
        acs.feature_values("6.2", "4BM", "lg_pole")


# --- the new frequency functions --------------------------------------------------------

def one_dof(m=2.0, c=0.4, k=50.0):
    return ct.ss([[0.0, 1.0], [-k / m, -c / m]], [[0.0], [1.0 / m]], [[1.0, 0.0]], [[0.0]])


def test_resonance_is_the_pole_modulus_and_damping_ratio_is_exact():
    m, c, k = 2.0, 0.4, 50.0
    sys = one_dof(m, c, k)
    (w,) = rs.resonance_frequencies(sys)
    (z,) = rs.damping_ratios(sys.poles())
    assert w == pytest.approx(math.sqrt(k / m), rel=1e-12)
    assert z == pytest.approx(c / (2 * math.sqrt(k * m)), rel=1e-12)
    # damped frequency = Im of the root
    (r,) = rs.oscillatory_roots(sys.poles())
    assert r.imag == pytest.approx(w * math.sqrt(1 - z * z), rel=1e-12)
    assert rs.natural_frequencies([-1.0, -2.0]).size == 0      # real roots: no resonance


def test_antiresonance_equals_the_zero_of_z22():
    for case in parameters.CASES:
        p = parameters.TABLE_4_1[case].replace(c=0.0)
        (wz,) = rs.antiresonance_frequencies(avc.avc_state_space(p), "z2", "F2")
        assert wz == pytest.approx(math.sqrt((p.k1 + p.k2) / p.M1), rel=1e-10)
        dip = rs.peak_search(avc.avc_state_space(p), (wz / 1.5, wz * 1.5), "min", "z2", "F2")
        assert dip.magnitude == 0.0 and dip.frequency == pytest.approx(wz, rel=1e-10)


@pytest.mark.parametrize("zeta", [0.3, 0.02, 1e-4])
def test_peak_search_converges_to_the_analytic_peak(zeta):
    m, k = 2.0, 50.0
    wn = math.sqrt(k / m)
    sys = one_dof(m, 2 * zeta * math.sqrt(k * m), k)
    peak = rs.peak_search(sys, (1.0, 20.0))
    assert peak.frequency == pytest.approx(wn * math.sqrt(1 - 2 * zeta**2), rel=1e-8)
    assert peak.magnitude == pytest.approx(1 / (2 * zeta * math.sqrt(1 - zeta**2) * k), rel=1e-9)
    grid = fr.log_grid(1.0, 20.0, 50)
    sampled = rs.sampled_extremum(grid, fr.frequency_response(sys, grid, 0, 0))
    assert sampled.magnitude <= peak.magnitude and sampled.index is not None


def test_undamped_peak_is_unbounded():
    peak = rs.peak_search(one_dof(c=0.0), (1.0, 20.0))
    assert math.isinf(peak.magnitude) and peak.frequency == pytest.approx(5.0)
    assert peak.magnitude_db == math.inf


def test_lag_phase():
    w = np.geomspace(0.5, 50, 300)
    ph = fr.lag_phase_deg(fr.frequency_response(avc.before_avc_state_space("3BM"), w, 0, 0))
    assert np.all((ph > -270) & (ph <= 90)) and set(np.round(ph)) == {0.0, -180.0}


def test_printed_precision_helpers():
    np.testing.assert_allclose(fr.significant_half_unit([2.583, 6.08, 10.84, -33.65, -1.144]),
                               [5e-4, 5e-4, 5e-3, 5e-3, 5e-4])
    assert fr.round_significant(2.58262, 4) == 2.583
    assert fr.round_significant(-1.14445, 4) == -1.144
    with pytest.raises(validation.ParameterError):
        fr.significant_half_unit(0.0)


def test_logspace_grid_and_fit_recover_a_synthetic_grid():
    g = logspace.LogspaceGrid(-1, 1, 61)
    np.testing.assert_array_equal(g.omega, np.logspace(-1, 1, 61))
    picks = g.omega[[3, 17, 30, 44, 58]]
    assert list(g.nearest_index(picks * 1.0001)) == [3, 17, 30, 44, 58]
    fit = logspace.fit_logspace(fr.round_significant(picks, 4), 4, range(-2, 1), range(0, 3), range(2, 200))
    assert (fit.best.a, fit.best.b, fit.best.n) == (-1, 1, 61)
    for bad in ({"a": 1, "b": 1, "n": 5}, {"a": 0, "b": 1, "n": 1}, {"a": math.nan, "b": 1, "n": 5}):
        with pytest.raises(validation.ParameterError):
            logspace.LogspaceGrid(**bad)
    with pytest.raises(validation.ParameterError):
        logspace.fit_logspace([-1.0])


def test_bands_and_kinds_are_validated():
    sys = one_dof()
    for band in ((2.0, 1.0), (0.0, 1.0), (1.0, math.inf), "ab"):
        with pytest.raises(validation.ParameterError, match="band"):
            rs.peak_search(sys, band)
    with pytest.raises(validation.ParameterError, match="kind"):
        rs.peak_search(sys, (1.0, 2.0), kind="peak")
    with pytest.raises(validation.ParameterError, match="no grid point"):
        rs.sampled_extremum([1.0, 2.0], [1.0, 1.0], (3.0, 4.0))


# --- item 4: ranking; item 5: Appendix A ------------------------------------------------

def test_ranking_puts_5bm_first_and_the_avc_change_is_the_same_for_all():
    ranking = cs.rank_driven_forces()
    for metric in cs.RANKING_METRICS:
        if metric != "avc_change_db":
            assert ranking.best(metric) == ("5BM",)
    assert ranking.orders["avc_change_db"] == (("3BM", "3BC", "5BM"),)
    newton = cs.rank_driven_forces(input_scaling="newton")
    assert ("3BM", "3BC") in newton.orders["lg_peak_db"]
    r = {x.case: x for x in ranking.responses}
    assert r["3BC"].lg_peak_db - r["3BM"].lg_peak_db == pytest.approx(20 * math.log10(212.5 / 75))
    assert r["3BM"].op_ratio == pytest.approx(r["5BM"].op_ratio, rel=1e-3)


def test_h2_norm_of_a_one_dof_oscillator():
    m, c, k = 2.0, 0.4, 50.0
    assert ct.norm(one_dof(m, c, k), 2) == pytest.approx(math.sqrt(1 / (2 * c * k)), rel=1e-10)


def test_rms_criterion_is_the_h2_norm_from_the_lyapunov_equation():
    import scipy.linalg
    sys = avc.avc_state_space("3BM")[1, 1]
    P = scipy.linalg.solve_continuous_lyapunov(sys.A, -sys.B @ sys.B.T)
    h2 = math.sqrt((sys.C @ P @ sys.C.T).item())
    assert cs.case_response("3BM").rms_db == pytest.approx(20 * math.log10(h2), abs=1e-9)


def test_normalised_responses_collapse():
    nu = np.geomspace(0.3, 15, 400)
    a, b, c = (cs.time_scaled_response(x, nu) for x in ("3BM", "3BC", "5BM"))
    np.testing.assert_allclose(a, b, rtol=1e-12)
    assert np.max(np.abs(20 * np.log10(c / a))) < 0.2


def test_appendix_a_modal_form_built_properly_is_eq_a3():
    w = np.geomspace(0.5, 20, 200)
    for case in parameters.CASES:
        p = parameters.TABLE_4_1[case]
        modal = cs.before_avc_modal_state_space(p)
        np.testing.assert_allclose(fr.frequency_response(modal, w, 0, 0),
                                   fr.frequency_response(avc.before_avc_transfer_function(p), w, 0, 0),
                                   rtol=1e-10)
        damped = cs.before_avc_modal_state_space(p, 0.02)
        assert rs.damping_ratios(damped.poles())[0] == pytest.approx(0.02)
        assert rs.resonance_frequencies(damped)[0] == pytest.approx(math.sqrt(p.k3 / p.M2))
        printed = acs.thesis_before_avc_modal_state_space(p)
        np.testing.assert_array_equal(printed.poles(), [0.0, 0.0])  # k3 has disappeared
        stiffer = acs.thesis_before_avc_modal_state_space(p.replace(k3=10 * p.k3))
        np.testing.assert_array_equal(stiffer.A, printed.A)


def test_resolved_normalised_response_is_the_normalised_response_on_a_resolving_grid():
    p = parameters.TABLE_4_1["5BM"]
    T = p.cycle_time
    r = rs.resolved_response(avc.avc_state_space(p), 0.2 / T, 20.0 / T, "z2", "F2").scaled(
        T, 1.0 / (p.F2 * T**2), "1")
    np.testing.assert_allclose(np.abs(r.response), cs.time_scaled_response("5BM", r.frequency), rtol=1e-12)
    (w1, _) = rs.resonance_frequencies(avc.avc_state_space("5BM")[1, 1])
    assert r.peaks[0].frequency == pytest.approx(w1 * T, rel=1e-3)
    # the first peak is the exact one, not what a 3000-point grid shows
    grid = np.geomspace(0.2, 20.0, 3000)
    assert r.peaks[0].magnitude > np.max(cs.time_scaled_response("5BM", grid))
