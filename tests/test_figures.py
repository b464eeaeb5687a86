"""Figures a vibration engineer can trust: resolved responses, the root-locus gains, the
phase convention, and the figure lint (every rule catches its defect; a clean figure passes).

nbval lints every figure a notebook saves (``tools/figure_lint.py``, installed in every kernel
by ``conftest.py``), so the lint's resonance rule checks each drawn local maximum of every
magnitude curve against its exact peak; the last test makes sure that every Bode figure of
notebooks 03-06 is drawn on declared magnitude axes, where an unregistered curve fails the lint.
"""

from __future__ import annotations

import io
import json
import math
import re
from pathlib import Path

import control as ct
import matplotlib.pyplot as plt
import numpy as np
import pytest
from figure_lint import PEAK_TOLERANCE_DB, FigureLintError, has_unit, lint_figure  # tools/
from helpers import random_avc_parameters

from lg_avc.core import avc
from lg_avc.core import frequency as fr
from lg_avc.core import parameters
from lg_avc.core import resolved as rs
from lg_avc.core import validation
from lg_avc.presentation import style as lp
from lg_avc.studies import methodology as lm

ROOT = Path(__file__).resolve().parents[1]


def one_dof(m=2.0, c=0.02, k=50.0):
    return ct.tf([1.0], [m, c, k])


# --- the resolving grid and the exact extrema --------------------------------------------

@pytest.mark.parametrize("zeta", [1e-4, 0.02, 0.3])
def test_resolved_peak_of_one_dof_is_the_closed_form(zeta):
    m, k = 2.0, 50.0
    wn = math.sqrt(k / m)
    r = rs.resolved_response(one_dof(m, 2 * zeta * math.sqrt(k * m), k), 1.0, 20.0)
    (peak,) = r.peaks
    # a maximum is flat to second order: its frequency is known to about sqrt(eps)
    assert peak.frequency == pytest.approx(wn * math.sqrt(1 - 2 * zeta**2), rel=1e-7)
    assert peak.magnitude == pytest.approx(1 / (2 * zeta * math.sqrt(1 - zeta**2) * k), rel=1e-10)
    # the drawn curve passes through the exact peak: its maximum is the peak
    assert np.max(np.abs(r.response)) == pytest.approx(peak.magnitude, rel=1e-12)
    # and the half-power band (|Re p| either side of Im p) holds many points
    (p,) = rs.oscillatory_roots(one_dof(m, 2 * zeta * math.sqrt(k * m), k).poles())
    inside = np.abs(r.frequency - p.imag) <= abs(p.real)
    assert inside.sum() >= 20


@pytest.mark.parametrize("case", parameters.CASES)
def test_grid_contains_every_root_frequency_and_the_z22_peaks_are_exact(case):
    sys = avc.avc_transfer_matrix(case, "newton")
    r = rs.resolved_response(sys, 1.0, 100.0, "z2", "F2")
    siso = sys[1, 1]
    for root in rs.oscillatory_roots(np.concatenate([siso.poles(), siso.zeros()])):
        for w in (root.imag, abs(root)):
            assert np.min(np.abs(r.frequency - w)) <= 1e-12 * w
    assert [e.frequency for e in r.peaks] == sorted(e.frequency for e in r.peaks)
    assert len(r.peaks) == 2 and len(r.dips) == 1
    # each exact peak against an independent search (peak_search, its own refinement)
    for e, band in zip(r.peaks, ((1.0, r.dips[0].frequency), (r.dips[0].frequency, 100.0))):
        ref = rs.peak_search(siso, band)
        assert e.frequency == pytest.approx(ref.frequency, rel=1e-8)
        assert e.magnitude_db == pytest.approx(ref.magnitude_db, abs=1e-8)
    first = {"3BM": 23.185, "3BC": 23.185, "5BM": 15.369}[case]
    assert r.peaks[0].magnitude_db == pytest.approx(first, abs=5e-4)


def test_resolved_peaks_equal_a_brute_force_search():
    for p in random_avc_parameters(3, seed=11):
        sys = avc.avc_state_space(p)
        r = rs.resolved_response(sys, 0.3, 300.0, "z2", "F2")
        exact = np.array([[e.frequency, e.magnitude_db] for e in r.peaks])
        for pole in rs.oscillatory_roots(sys.poles()):
            if not 0.5 < pole.imag < 200.0:
                continue
            half = min(10 * abs(pole.real), 0.5 * pole.imag)
            w = pole.imag + half * np.linspace(-1, 1, 40001)
            mag = fr.magnitude_db(fr.frequency_response(sys, w, "z2", "F2"))
            k = np.flatnonzero((mag[1:-1] > mag[:-2]) & (mag[1:-1] >= mag[2:])) + 1
            for wk, mk in zip(w[k], mag[k]):          # every brute-force peak is an exact one
                j = np.argmin(np.abs(exact[:, 0] - wk))
                assert exact[j, 0] == pytest.approx(wk, rel=1e-5)      # a flat top: ~sqrt(eps)
                assert -1e-9 <= exact[j, 1] - mk < 1e-6


def test_undamped_roots_give_unbounded_peaks_and_zero_dips():
    r = rs.resolved_response(one_dof(c=0.0), 1.0, 20.0)
    (peak,) = r.peaks
    assert math.isinf(peak.magnitude) and peak.frequency == pytest.approx(5.0)
    assert np.all(np.isfinite(r.response)) and np.min(np.abs(r.frequency - 5.0)) > 0
    zero = rs.resolved_response(ct.tf([1.0, 0.0, 25.0], [1.0, 2.0, 1.0]), 1.0, 20.0)
    (dip,) = zero.dips
    assert dip.magnitude == 0.0 and dip.frequency == pytest.approx(5.0)


def test_sampled_response_keeps_the_grid_and_the_exact_extrema():
    sys = avc.avc_state_space("3BM")
    grid = np.logspace(0, 2, 200)
    s = rs.sampled_response(sys, grid, "logspace(0, 2, 200)", "z2", "F2")
    r = rs.resolved_response(sys, 1.0, 100.0, "z2", "F2")
    assert not s.resolved and r.resolved
    np.testing.assert_array_equal(s.frequency, grid)
    assert [e.magnitude for e in s.peaks] == pytest.approx([e.magnitude for e in r.peaks], rel=1e-12)
    assert np.max(s.magnitude_db) < r.peaks[0].magnitude_db - 30      # the grid misses the peak
    with pytest.raises(validation.ParameterError, match="grid"):
        rs.sampled_response(sys, grid, "resolved")


def test_scaling_moves_frequencies_and_levels():
    r = rs.resolved_response(avc.avc_state_space("5BM"), 1.0, 100.0, "z2", "F2")
    hz = r.scaled(1 / (2 * math.pi), 10.0, "Hz")
    assert hz.frequency_unit == "Hz"
    np.testing.assert_allclose(hz.frequency, r.frequency / (2 * math.pi))
    assert hz.peaks[0].magnitude_db == pytest.approx(r.peaks[0].magnitude_db + 20.0)
    with pytest.raises(validation.ParameterError):
        r.scaled(0.0)


def test_cycle_rate_response_resolved_is_k3_z22_on_the_scaled_axis():
    p = parameters.TABLE_4_1["3BM"]
    w_op = p.operating_frequency
    r = rs.resolved_response(avc.avc_transfer_matrix(p, "newton"), 0.02 * w_op, 5.0 * w_op,
                             "z2", "F2").scaled(1.0 / w_op, p.k3, "1")
    assert r.frequency_unit == "1"
    # (the ratio times 2 pi/T rounds back to the grid frequency; near the sharp peak that shows)
    np.testing.assert_allclose(r.response, lm.cycle_rate_response("3BM", r.frequency), rtol=1e-6)
    w1 = rs.resonance_frequencies(avc.avc_state_space("3BM")[1, 1])[0]
    assert r.peaks[0].frequency == pytest.approx(w1 / parameters.TABLE_4_1["3BM"].operating_frequency, rel=1e-3)


def test_resolved_matrix_and_bad_ranges():
    m = rs.resolved_matrix(avc.avc_transfer_matrix("3BM", "newton"), 1.0, 100.0)
    assert len(m) == 2 and len(m[0]) == 2
    # z12 and z21 are the same function (reciprocity, inputs in N)
    assert m[0][1].peaks[0].magnitude == pytest.approx(m[1][0].peaks[0].magnitude, rel=1e-12)
    for bad in ((0.0, 1.0), (2.0, 1.0), (1.0, math.inf)):
        with pytest.raises(validation.ParameterError, match="w_min"):
            rs.resolved_response(one_dof(), *bad)
    with pytest.raises(validation.ParameterError, match="kind"):
        rs.refine_extrema(np.abs, [1.0], [2.0], "peak")


def test_refined_gains_follow_the_breakaway():
    p = parameters.TABLE_4_1["3BM"]
    coarse = np.concatenate([[0.0], np.logspace(-2, 2.5, 60)])
    gains = rs.refine_gains(coarse, lambda g: avc.poles_over_damping(p, g), 0.1)
    assert set(coarse) <= set(gains) and np.all(np.diff(gains) > 0)
    poles = avc.poles_over_damping(p, gains)
    d = np.abs(poles[:-1, :, None] - poles[1:, None, :]).min(axis=2).max(axis=1)
    assert d.max() <= 0.1 + 1e-12
    # the steps crowd where the anti-phase pair meets the real axis
    step = np.diff(np.log(gains[1:]))
    assert step.min() < 1e-3 * step.max()
    with pytest.raises(validation.ParameterError, match="ascending"):
        rs.refine_gains([1.0, 0.5], lambda g: g[:, None], 0.1)


def test_lag_phase_convention_is_continuous_and_starts_in_its_interval():
    w = rs.resolved_response(avc.avc_state_space("3BM"), 1.0, 100.0, "z1", "F2").frequency
    H = fr.frequency_response(avc.avc_state_space("3BM"), w)
    phase = fr.lag_phase_deg(H)
    assert np.all((phase[..., 0] > -270) & (phase[..., 0] <= 90))
    assert np.max(np.abs(np.diff(phase, axis=-1))) < 180.0          # no wrap anywhere
    assert phase[1, 0, -1] < -360.0                                  # z21 goes on lagging
    undamped = fr.lag_phase_deg(fr.frequency_response(avc.before_avc_state_space("3BM"), w, 0, 0))
    assert set(np.round(undamped)) == {0.0, -180.0}                  # the half turn taken as a lag


# --- the figure lint ----------------------------------------------------------------------

@pytest.fixture(autouse=True)
def _style_and_cleanup():
    lp.use_style()
    yield
    plt.close("all")


def _resolved_bode():
    fig, axes = lp.bode_axes("dB re 1 m/N", title="z22")
    lp.plot_bode(axes, rs.resolved_response(avc.avc_transfer_matrix("3BM", "newton"), 1, 100, "z2", "F2"),
                 **lp.case_style("3BM"))
    axes[0].legend()
    return fig, axes


def test_a_resolved_bode_figure_passes():
    fig, _ = _resolved_bode()
    assert lint_figure(fig) == []


def test_the_lint_leaves_the_saved_file_unchanged():
    # the layout engine starts from the current axes positions; the lint puts them back
    def png(fig):
        buf = io.BytesIO()
        fig.savefig(buf, format="png", metadata={"Software": None})
        return buf.getvalue()

    def bars():
        fig, ax = plt.subplots(figsize=(7.0, 3.8))
        names = ["Abstract", "III", "IV", "V", "VI"]
        left = np.zeros(5)
        for values, label in (([0, 0, 8, 7, 0], "reproduced"), ([1, 0, 1, 1, 23], "explained"),
                              ([0, 3, 3, 4, 1], "not reproducible")):
            ax.barh(names, values, left=left, label=label)
            left += values
        ax.invert_yaxis()
        ax.set_xlabel("Printed values (count)")
        ax.set_ylabel("Chapter")
        ax.set_title("Reproduction ledger by chapter")
        ax.legend(loc="lower right")
        return fig

    for make in (lambda: _resolved_bode()[0], bars):
        plain = png(make())
        fig = make()
        lint_figure(fig)
        assert png(fig) == plain


def test_save_figure_refuses_a_figure_the_lint_fails(tmp_path):
    fig, ax = _labelled()
    ax.set_xlabel("time")
    with pytest.raises(FigureLintError, match="ext0_01_bad.*no label with a unit"):
        lp.save_figure(fig, "ext0_01_bad", directory=tmp_path)
    assert not (tmp_path / "ext0_01_bad.png").exists()


def test_every_kernel_the_tests_start_lints_the_figures_it_saves(tmp_path):
    from jupyter_client.manager import start_new_kernel

    km, kc = start_new_kernel(kernel_name="python3")
    try:
        reply = kc.execute_interactive(
            "import matplotlib.pyplot as plt\nfrom lg_avc.presentation import style as lp\n"
            "fig, ax = plt.subplots()\nax.plot([0, 1], [0, 1])\nax.set_xlabel('time')\n"
            f"lp.save_figure(fig, 'ext0_01_bad', directory={str(tmp_path)!r})",
            timeout=120, output_hook=lambda msg: None)
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)
    assert reply["content"]["status"] == "error"
    assert reply["content"]["ename"] == "FigureLintError", reply["content"]
    assert not (tmp_path / "ext0_01_bad.png").exists()


def test_a_curve_on_a_coarse_grid_fails_the_peak_rule():
    sys = avc.avc_transfer_matrix("3BM", "newton")
    exact = rs.resolved_response(sys, 1, 100, "z2", "F2")
    fig, ax = plt.subplots()
    ax.set_xscale("log")
    grid = np.logspace(0, 2, 200)
    line, = ax.plot(grid, fr.magnitude_db(fr.frequency_response(sys, grid, "z2", "F2")), label="coarse")
    line.lg_avc_peaks = ([e.frequency for e in exact.peaks], [e.magnitude_db for e in exact.peaks],
                         "resolved")              # what plot_magnitude records for the lint
    ax.set_xlabel("Frequency (rad/s)")
    ax.set_ylabel("Magnitude (dB re 1 m/N)")
    problems = lint_figure(fig)
    assert any("where the exact peak is" in p for p in problems)
    assert any("does not draw its exact peak" in p for p in problems)
    assert PEAK_TOLERANCE_DB == 0.5


def test_an_unregistered_curve_on_a_magnitude_axis_fails():
    fig, axes = lp.bode_axes("dB re 1 m/N")
    w = np.logspace(0, 2, 50)
    lp.plot_bode(axes, w, fr.frequency_response(avc.avc_state_space("3BM"), w, "z2", "F2"), label="raw")
    assert any("not a registered frequency response" in p for p in lint_figure(fig))


def test_an_off_axis_peak_needs_its_mark():
    fig, axes = _resolved_bode()
    axes[0].set_ylim(-100, 0)                                     # cuts the 23.2 dB peak
    assert any("above the axis without a mark" in p for p in lint_figure(fig))
    lp.set_magnitude_limits(axes[0], -100, 0)
    assert lint_figure(fig) == []
    marks = [t.get_text() for t in axes[0].texts]
    assert any("23.2 dB" in t for t in marks)


def test_an_undamped_peak_is_marked_as_unbounded():
    fig, axes = lp.bode_axes("dB re 1 m/N")
    lp.plot_bode(axes, rs.resolved_response(avc.before_avc_transfer_function("3BM", "newton"), 1, 100))
    lp.set_magnitude_limits(axes[0], -100, 0)
    assert lint_figure(fig) == [] and any("∞" in t.get_text() for t in axes[0].texts)


def test_a_sampled_curve_must_name_its_grid():
    sys = avc.avc_state_space("3BM")
    s = rs.sampled_response(sys, np.logspace(0, 2, 200), "logspace(0, 2, 200)", "z2", "F2")
    for title, passes in ((None, False), ("on logspace(0, 2, 200)", True)):
        fig, axes = lp.bode_axes(title=title)
        lp.plot_bode(axes, s, label="3BM")
        problems = lint_figure(fig)
        assert (problems == []) == passes, problems
        assert passes or any("neither its label nor the title" in p for p in problems)


def _labelled():
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot([0, 1], [0, 1], label="a")
    ax.set_xlabel("Time (s)")
    ax.set_ylabel("y (m)")
    return fig, ax


def test_the_canvas_rules():
    fig, ax = _labelled()
    assert lint_figure(fig) == []
    ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5)).set_in_layout(False)
    assert any("legend is outside the canvas" in p for p in lint_figure(fig))
    fig, ax = _labelled()
    ax.text(1.6, 0.5, "far right", transform=ax.transAxes).set_in_layout(False)
    assert any("'far right'" in p and "outside the canvas" in p for p in lint_figure(fig))


def test_the_legend_rules():
    fig, ax = _labelled()
    ax.legend(loc="center")
    fig.legend(handles=[plt.Line2D([], [], label="another legend")], loc="center",
               bbox_to_anchor=(0.5, 0.5), bbox_transform=ax.transAxes)
    assert any("two legends overlap" in p for p in lint_figure(fig))
    fig, ax = _labelled()
    ax.set_title("a title")
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, 0.98))
    assert any("legend overlaps the title" in p for p in lint_figure(fig))


def test_the_unit_rule():
    fig, ax = _labelled()
    ax.set_xlabel("time")
    assert any("x axis" in p and "no label with a unit" in p for p in lint_figure(fig))
    for label, passes in (("", False), ("Time (s)", True)):   # stacked panels sharing x
        fig = plt.figure()
        top = fig.add_subplot(2, 1, 1)
        bottom = fig.add_subplot(2, 1, 2, sharex=top)
        for ax in (top, bottom):
            ax.plot([0, 1], [0, 1])
            ax.set_ylabel("y (m)")
        bottom.set_xlabel(label)                              # the top one never has one
        problems = lint_figure(fig)
        assert (problems == []) == passes, problems


def test_a_title_over_an_axis_label_fails():
    fig, ax = plt.subplots()
    ax.set_xlabel("Frequency (rad/s)")
    ax.set_ylabel("y (1)")
    ax.set_title("a title", y=-0.13)                              # drawn over the x label
    assert any("overlaps the axis label" in p for p in lint_figure(fig))


def test_units_and_categorical_axes():
    for label in ("Frequency (rad/s)", "$|x_1/\\dot z_r|$ (dB re 1 m/(m/s))", "count (1)", "PRA cycle",
                  "Stiffness [N/m]"):
        assert has_unit(label), label
    for label in ("", "Frequency", "printed frequencies of 8"):
        assert not has_unit(label), label
    fig, ax = plt.subplots()
    ax.bar([0, 1], [1.0, 2.0])
    ax.set_xticks([0, 1], ["3BM k1", "5BM c"])                     # named ticks need no unit
    ax.set_ylabel("deviation (%)")
    assert lint_figure(fig) == []


def test_the_dotted_3bm_line_has_a_solid_underlay_and_peak_markers():
    fig, axes = _resolved_bode()
    lines = axes[0].get_lines()
    styles = [ln.get_linestyle() for ln in lines]
    assert ":" in styles and "-" in styles
    markers = [ln for ln in lines if ln.get_marker() == "o"]
    assert markers and np.allclose(sorted(markers[0].get_ydata()), [-49.48, 23.185], atol=5e-3)


# --- every Bode figure of notebooks 03-06 is drawn on declared magnitude axes ------------

DECLARING = ("lp.bode_axes(", "transfer_matrix_axes(", "lp.declare_magnitude_axes(", "grid_and_resolved(")


@pytest.mark.parametrize("stem", ["03_methodology", "04_modeling_and_simulation",
                                  "05_quarter_car_validation", "06_case_study"])
def test_every_bode_figure_declares_its_magnitude_axes(stem):
    nb = json.loads((ROOT / "notebooks" / f"{stem}.ipynb").read_text(encoding="utf-8"))
    cells = ["".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code"]
    for src in cells:
        if "save_figure(" not in src:
            continue
        db_axis = re.search(r"set_ylabel\([^)]*dB", src) or "bode_axes(" in src or "transfer_matrix_axes(" in src
        log_x = any(s in src for s in ("semilogx(", 'set_xscale("log")', "plot_magnitude(", "plot_bode(",
                                        "plot_transfer_matrix(", "grid_and_resolved("))
        if db_axis and log_x:
            assert any(d in src for d in DECLARING), f"{stem}: undeclared magnitude axes in\n{src[:200]}"
            assert "magnitude_db(" not in src.replace(".magnitude_db", ""), \
                f"{stem}: a figure cell computes magnitudes itself instead of drawing a resolved response"
