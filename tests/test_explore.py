"""The explorers: their data are the models, the mechanism draws in place, the view wires it.

Physics: the AVC explorer's poles, zeros, Bode data and step responses are the
model's (cross-checked against python-control); the cancellation explorer's
residual at the fundamental is the closed form ``|1 - (1 + e) e^{j phi}|`` of a
counter-force off in amplitude and phase; the quarter-car explorer's smart
suspension with no extra element is the passive car and its LQR presets are
the printed designs. Mechanism: artists are made once and moved after, the
layout and limits never change, a blitted picture equals a full redraw, and
invalid values give the validation message, never a traceback. The explorers are the cells
of notebook 09 tagged ``explorer`` (``tools/notebook_explorers.py`` runs them).
"""

import json
from pathlib import Path

import control as ct
import numpy as np
import pytest
from catalog import CATALOG   # tools/ (on the path from conftest.py)
from helpers import FIELDS
from notebook_explorers import load_explorers   # tools/: the cells of notebook 09

from lg_avc.assumptions import PRA_TRAVEL
from lg_avc.core import avc
from lg_avc.core import frequency as fr
from lg_avc.core import parameters
from lg_avc.core import validation
from lg_avc.presentation import explorers as ex
from lg_avc.studies import cancellation as cn
from lg_avc.studies import absorber as ab
from lg_avc.studies import design as ds
from lg_avc.studies import impact
from lg_avc.studies import methodology as lm
from lg_avc.studies import quarter_car as qc
from lg_avc.studies import road as roads
from lg_avc.studies import transients as trn

ROOT = Path(__file__).resolve().parents[1]
EXPLORERS = load_explorers()

#: explorer key -> the saved default figure the notebook shows without a kernel
FIGURES = dict(zip(EXPLORERS, sorted(f[:-4] for e in CATALOG if e.notebook == "09_explore.ipynb"
                                     for f in e.files)))
AVC, CANCELLATION, QUARTER_CAR, DESIGN = (EXPLORERS[k] for k in
                                          ("avc", "cancellation", "quarter_car", "design"))


@pytest.mark.parametrize("case", parameters.CASES)
def test_avc_state_is_the_model(case):
    p = parameters.TABLE_4_1[case]
    d = AVC.evaluate(case=case, **{f: getattr(p, f) for f in FIELDS})
    ss = avc.avc_state_space(p)
    np.testing.assert_allclose(np.sort_complex(d.poles), np.sort_complex(ss.poles()))
    np.testing.assert_allclose(np.sort_complex(d.zeros),
                               np.sort_complex(avc.avc_transfer_matrix(p)[1, 1].zeros()), rtol=1e-9)
    H = fr.frequency_response(ss, d.omega, "z2", "F2")
    np.testing.assert_allclose(d.magnitude_db, fr.magnitude_db(H))
    # the exact step responses agree with a numerical integration of both unit inputs
    step = ct.forced_response(ss, T=d.t, U=np.ones((2, d.t.size)))
    y = np.asarray(step.outputs)
    scale = np.max(np.abs(y))
    np.testing.assert_allclose(d.z1, y[0], atol=1e-6 * scale)
    np.testing.assert_allclose(d.z2, y[1], atol=1e-6 * scale)
    # they start at rest and oscillate about the static deflection
    z_static = np.linalg.solve(avc.stiffness_matrix(p), avc.force_matrix(p)).sum(axis=1)
    assert d.z1[0] == pytest.approx(0, abs=1e-12) and d.z2[0] == pytest.approx(0, abs=1e-12)
    assert abs(np.mean(d.z2[d.t > 20]) - z_static[1]) < 0.15 * abs(z_static[1])


def test_zero_forces_say_which_response_is_zero():
    no_f2 = AVC.evaluate(F2=0.0)
    assert no_f2.omega.size == 0 and "F2 = 0" in no_f2.notes[0] and "zero" in no_f2.notes[0]
    no_f1 = AVC.evaluate(F1=0.0)
    np.testing.assert_allclose(no_f1.z2, no_f1.z2_without_f1)
    assert "no counter-force" in no_f1.notes[0]
    neither = AVC.evaluate(F1=0.0, F2=0.0)
    assert np.all(neither.z2 == 0) and "every response is zero" in neither.notes[0]
    assert AVC.evaluate().notes == ()


def test_invalid_values_give_the_validation_message_not_a_traceback():
    for field in ("M1", "M2", "k1", "k2", "k3"):
        state = AVC.evaluate(**{field: 0.0})
        assert isinstance(state, str)                     # the state is the message
        assert f"AVCParameters.{field}" in state and "> 0" in state
    assert "AVCParameters.c" in AVC.evaluate(c=-1.0)
    assert "cycle_time" in CANCELLATION.evaluate(cycle_time=0.0)
    assert "cancellation.amplitude_error must be" in CANCELLATION.evaluate(amplitude_error=-1.5)
    assert "ms" in QUARTER_CAR.evaluate(ms=0.0)
    with pytest.raises(validation.ParameterError, match="no control"):
        AVC.evaluate(M3=1.0)
    with pytest.raises(validation.ParameterError, match="must be one of"):
        AVC.evaluate(case="7BM")


@pytest.mark.parametrize("strategy", ["cancel_z2", "collocated"])
@pytest.mark.parametrize("error", [(0.1, 10.0), (-0.3, 0.0), (0.0, -45.0)])
def test_cancellation_residual_is_the_tracking_formula(strategy, error):
    e, phi = error
    d = CANCELLATION.evaluate(case="3BM", cycle_time=0.22, strategy=strategy, amplitude_error=e,
                              phase_error=phi)
    residual = d.z2_db[0] - d.z2_open_db[0]              # fundamental, dB re uncontrolled
    assert residual == pytest.approx(float(cn.tracking_residual_db(e, phi)), abs=1e-6)


def test_cancellation_limits():
    none = CANCELLATION.evaluate(case="5BM", cycle_time=0.14, strategy="none",
                                 amplitude_error=0.3, phase_error=30.0)
    np.testing.assert_allclose(none.z2, none.z2_open)
    assert none.z2_change_db == pytest.approx(0.0, abs=1e-12)
    assert np.max(np.abs(none.z2_open)) == pytest.approx(1.0)
    perfect = CANCELLATION.evaluate(case="3BC", cycle_time=0.22, strategy="collocated_all",
                                    amplitude_error=0.0, phase_error=0.0)
    assert np.max(np.abs(perfect.z2)) < 1e-9 and perfect.z2_change_db < -150
    off = CANCELLATION.evaluate(amplitude_error=-1.0)
    np.testing.assert_allclose(off.z2, off.z2_open, atol=1e-12)
    assert "counter-force is zero" in off.notes[0]
    # the cycle time moves the operating point: omega_0 = 2 pi / T
    assert CANCELLATION.evaluate(cycle_time=0.3).omega == pytest.approx(2 * np.pi / 0.3)


def test_quarter_car_states_are_the_chapter_v_models():
    passive = QUARTER_CAR.evaluate(model="44", ms=240.0, mu=360.0, v1=0.0, v2=0.0)
    np.testing.assert_allclose(passive.active_db, passive.passive_db, atol=1e-9)
    assert "passive car" in passive.notes[0]
    lqr = QUARTER_CAR.evaluate()                      # [45], LQR C of section 5.2.2
    np.testing.assert_allclose(np.sort_complex(lqr.active_poles),
                               np.sort_complex(qc.closed_loop_45("C").poles()))
    h2 = QUARTER_CAR.evaluate(model="46", ms=240.0, mu=36.0)
    omega = 2 * np.pi * h2.hz
    H = roads.road_frequency_response(qc.closed_loop_46(), omega, "travel", "displacement")
    np.testing.assert_allclose(h2.active_db, fr.magnitude_db(H))


def test_design_states_are_the_absorber_and_mount_of_notebook_10():
    p = ab.with_mount("3BM", 2 * np.pi * 3.0, 0.05)
    w0 = p.operating_frequency
    # no drift, an undamped absorber tuned to the cycle rate: the base force is nulled there
    still = DESIGN.evaluate(drift=0.0, absorber_damping=0.0)
    assert still.worst_db["passive"] == -np.inf and still.worst_db["adaptive"] == -np.inf
    assert "drift is zero" in still.notes[0]
    # the mount alone, at the band's edges, is |k3 + j w c3| / |k3 - M2 w^2 + j w c3|
    d = DESIGN.evaluate()
    w = np.array([0.95, 1.05]) * w0
    _, ft = ab.mount_alone_response(p, w, 1.0)
    assert d.worst_db["mount"] == pytest.approx(float(np.max(20 * np.log10(np.abs(ft)))), abs=1e-9)
    # the band grid goes through every resonance in it: an undamped mount at the cycle rate
    # reads as unbounded
    tuned = DESIGN.evaluate(mount_frequency=w0 / (2 * np.pi), mount_damping=0.0)
    assert tuned.worst_db["mount"] == np.inf
    # the adaptive absorber of notebook 10's summary: that table evaluates 11 rates of the band,
    # the explorer 201 and the resonances, so it finds the worst case a little higher
    # (a1: |A_1| / omega^2 of the impact force that moves the PRA its fixed travel, N s^2)
    q = parameters.TABLE_4_1["3BM"]
    pulse = trn.consistent_profile(impact.impact_profile(q), lm.pra_mass(q.M2), PRA_TRAVEL.value)
    a1 = abs(pulse.phasors()[0]) / q.operating_frequency ** 2
    rows = {r.key: r for r in ds.strategy_summary(p, a1, adaptive=ab.tuned_absorber(p))}
    assert rows["adaptive"].worst_ft_db - 1.0 < d.worst_db["adaptive"] <= rows["adaptive"].worst_ft_db + 1.0
    for field, value in (("mount_frequency", 0.0), ("tuning", 0.0), ("drift", 1.0),
                         ("mount_damping", -0.1)):
        state = DESIGN.evaluate(**{field: value})
        assert isinstance(state, str) and f"design.{field} must be" in state


def test_the_canvas_updates_artists_in_place_and_never_lays_out_again():
    explorer = ex.Explorer(AVC)
    renderer = explorer.renderer
    artists = dict(renderer.canvas.artists)
    positions = {k: ax.get_position().bounds for k, ax in renderer.canvas.panels.items()}
    limits = {k: (ax.get_xlim(), ax.get_ylim()) for k, ax in renderer.canvas.panels.items()}
    explorer.update(k2=500.0, c=10.0)
    explorer.update(F2=0.0)                              # the Bode curve is not drawn
    assert all(renderer.canvas.artists[k] is a for k, a in artists.items())
    assert not renderer.canvas.artists["magnitude"].get_visible()
    assert renderer.canvas.artists["zero_bode"].get_visible()
    explorer.update(F2=75.0)
    assert renderer.canvas.artists["magnitude"].get_visible()
    assert not renderer.canvas.artists["zero_bode"].get_visible()
    assert {k: ax.get_position().bounds for k, ax in renderer.canvas.panels.items()} == positions
    assert {k: (ax.get_xlim(), ax.get_ylim()) for k, ax in renderer.canvas.panels.items()} == limits


@pytest.mark.parametrize("key", list(EXPLORERS))
def test_a_blitted_picture_is_the_full_figure(key):
    spec = EXPLORERS[key]
    explorer = ex.Explorer(spec)
    first = spec.controls[1]
    value = explorer.values[first.name]
    explorer.update(**{first.name: value * 1.2 if not first.log else value * 10})
    blitted = explorer.renderer.pixels().copy()
    with explorer.renderer.whole() as fig:
        fig.canvas.draw()
        full = np.asarray(fig.canvas.buffer_rgba()).copy()
    differs = np.mean(np.any(blitted != full, axis=-1))
    assert blitted.shape == full.shape and differs < 0.01, differs  # lines over legends only
    assert explorer.picture[:8] == b"\x89PNG\r\n\x1a\n"


def test_an_invalid_state_replaces_the_picture_by_the_message():
    explorer = ex.Explorer(AVC)
    figure = explorer.picture
    state = explorer.update(M1=0.0)
    assert not explorer.valid and explorer.notes == (state,)
    assert explorer.picture != figure
    explorer.update(M1=10.0)
    assert explorer.picture == figure and explorer.notes == ()


def test_the_view_has_a_control_per_parameter_and_loads_presets():
    view = ex.ExplorerView(AVC, FIGURES["avc"], case="5BM",
                           **{f: getattr(parameters.TABLE_4_1["5BM"], f) for f in FIELDS})
    assert list(view.controls) == ["case", *FIELDS]
    assert all(view.controls[f].value == getattr(parameters.TABLE_4_1["5BM"], f) for f in FIELDS)
    assert all(view.controls[f].continuous_update for f in FIELDS)
    view.set("M1", 0.0)
    assert "AVCParameters.M1" in view.status.value and view.image.value == view.explorer.picture
    view.set("M1", 10.0)
    assert "&nbsp;" in view.status.value
    view.set("case", "3BC")                              # the case selector loads a row
    assert view.controls["F2"].value == 212.5 and view.explorer.values["F2"] == 212.5
    quarter = ex.ExplorerView(QUARTER_CAR, FIGURES["quarter_car"])
    assert quarter.controls["v1"].disabled and not quarter.controls["q1"].disabled
    quarter.set("model", "44")
    assert not quarter.controls["v1"].disabled and quarter.controls["q1"].disabled
    assert quarter.controls["ms"].value == qc.TABLE_5_1.ms
    quarter.set("lqr", "E")                              # a preset of section 5.2.2
    assert quarter.explorer.values["q4"] == qc.LQR_WEIGHTS["E"].q4


def test_without_a_kernel_the_output_shows_the_saved_figure_and_says_why():
    assert len(FIGURES) == len(EXPLORERS) == 4
    for key, spec in EXPLORERS.items():
        bundle = ex.ExplorerView(spec, FIGURES[key])._repr_mimebundle_()
        assert "application/vnd.jupyter.widget-view+json" in bundle
        assert "need a running kernel" in bundle["text/plain"]
        html = bundle["text/html"]
        assert f"../figures/{FIGURES[key]}.png" in html and "need a running kernel" in html
        assert (ROOT / "figures" / f"{FIGURES[key]}.png").exists()


def test_a_spec_needs_one_default_per_control():
    with pytest.raises(validation.ParameterError, match="exactly one default"):
        ex.ExplorerSpec("x", "x", (ex.Slider("a", "a", 0, 1, 0.1),), {}, AVC.panels,
                        AVC.compute, AVC.draw)


def test_the_notebook_says_the_ranges_reach_invalid_values_on_purpose():
    cells = json.loads((ROOT / "notebooks" / "09_explore.ipynb").read_text())["cells"]
    prose = " ".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
    assert "invalid values on purpose" in prose and "need a running kernel" in prose
    source = " ".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")
    for key in EXPLORERS:
        assert f'ExplorerView(EXPLORERS["{key}"], "{FIGURES[key]}")' in source, key
