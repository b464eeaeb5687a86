"""Physics tests of lg_avc.studies.design (the design study) and of the optional mount damper."""

import math

import control as ct
import numpy as np
import pytest

from lg_avc.core import avc
from lg_avc.core import frequency as fr
from lg_avc.core import lti
from lg_avc.core import parameters
from lg_avc.core import resolved as rs
from lg_avc.core.validation import ParameterError
from lg_avc.studies import actuator
from lg_avc.studies import cancellation as cn
from lg_avc.studies import fxlms as fx
from lg_avc.studies import impact
from lg_avc.studies import absorber as ab
from lg_avc.studies import design as ds
from lg_avc.studies import transients as trn

P = parameters.TABLE_4_1["3BM"]
W0 = P.operating_frequency
DAMPED = ab.with_mount(P, damping_ratio=0.05)


# --- the model with and without the mount damper ---------------------------------

def test_mount_damping_off_leaves_every_matrix_of_the_thesis_model_unchanged():
    for case in parameters.CASES:
        p = parameters.TABLE_4_1[case]
        assert p.c3 == 0.0
        np.testing.assert_array_equal(avc.damping_matrix(p), p.c * np.array([[1, -1], [-1, 1]]))
        sys = avc.avc_state_space(p)
        ref = lti.mechanical_state_space(avc.mass_matrix(p), p.c * np.array([[1, -1], [-1, 1]]),
                                        avc.stiffness_matrix(p), avc.force_matrix(p),
                                        inputs=["F1", "F2"], outputs=["z1", "z2"],
                                        states=list(avc.AVC_STATES), name="avc")
        for name in "ABCD":
            np.testing.assert_array_equal(getattr(sys, name), getattr(ref, name))
        before = avc.before_avc_state_space(p)
        ref = lti.mechanical_state_space([[p.M2]], [[0.0]], [[p.k3]], [[p.F2]], inputs=["F2"],
                                        outputs=["z2"], states=["z2", "z2_dot"], name="before_avc")
        for name in "ABCD":
            np.testing.assert_array_equal(getattr(before, name), getattr(ref, name))


def test_two_mass_response_is_the_state_space_model_with_and_without_mount_damping():
    w = np.array([0.7, 2.747, 6.8, W0, 3 * W0])
    for p in (P, DAMPED, parameters.TABLE_4_1["5BM"]):
        H = fr.frequency_response(cn.avc_plant(p), w)
        kw = ab.model_arrays(p)
        r2 = ab.two_mass_response(**kw, omega=w, f2=1.0)
        r1 = ab.two_mass_response(**kw, omega=w, f1=-1.0, f2=0.0)     # F1 acts as -F1 (eq. 4.1)
        for i, name in enumerate(("z1", "z2", "FT")):
            np.testing.assert_allclose(getattr(r2, name), H[i, 1], rtol=1e-9)
            np.testing.assert_allclose(getattr(r1, name), H[i, 0], rtol=1e-9)
        poles = np.sort_complex(ab.two_mass_poles(**kw))
        np.testing.assert_allclose(poles, np.sort_complex(np.linalg.eigvals(cn.avc_plant(p).A)),
                                   rtol=1e-9)


def test_the_mount_damper_reaches_the_base_force():
    r = ab.two_mass_response(**ab.model_arrays(DAMPED), omega=W0, f2=1.0)
    ft = cn.transmitted_force(DAMPED, r.z1, r.z2, z2_dot=1j * W0 * r.z2)
    assert ft == pytest.approx(r.FT, rel=1e-12)
    assert abs(ft - cn.transmitted_force(P, r.z1, r.z2)) == pytest.approx(DAMPED.c3 * W0 * abs(r.z2))
    with pytest.raises(ParameterError, match="z2_dot"):
        cn.transmitted_force(DAMPED, r.z1, r.z2)
    with pytest.raises(ParameterError, match="c3"):
        P.replace(c3=-1.0)


# --- transmissibility -------------------------------------------------------------

def test_transmissibility_tends_to_one_at_low_frequency_for_any_mount():
    for p in (P, DAMPED, ab.with_mount(P, 2 * np.pi * 20.0, 0.1)):
        _, ft = ab.mount_alone_response(p, 1e-5)
        assert abs(ft) == pytest.approx(1.0, rel=1e-6)
        r = ab.two_mass_response(**ab.model_arrays(p), omega=1e-5)
        assert abs(r.FT) == pytest.approx(1.0, rel=1e-6)    # static: all of F2 reaches the base


def test_transmissibility_tends_to_one_at_every_frequency_for_a_stiff_mount():
    w = np.array([0.5, 3.0, W0, 3 * W0])
    stiff = P.replace(k3=P.k3 * 1e8)
    _, ft = ab.mount_alone_response(stiff, w)
    np.testing.assert_allclose(np.abs(ft), 1.0, rtol=1e-4)
    r = ab.two_mass_response(**ab.model_arrays(stiff), omega=w)
    np.testing.assert_allclose(np.abs(r.FT), 1.0, rtol=1e-4)


def test_soft_mount_transmissibility_at_the_cycle_rate_is_the_closed_form():
    _, ft = ab.mount_alone_response(P, W0)
    r = (W0 / ab.mount_frequency(P)) ** 2
    assert abs(ft) == pytest.approx(1.0 / (r - 1.0), rel=1e-12)
    assert 20 * math.log10(abs(ft)) == pytest.approx(-41.75, abs=0.01)


def test_power_put_in_equals_power_dissipated_over_a_cycle():
    w = np.array([1.0, 2.747, 6.8, W0, 77.0])
    f1, f2 = 0.3 - 0.7j, 1.0 + 0.2j
    for p in (P, DAMPED):
        kw = ab.model_arrays(p)
        r = ab.two_mass_response(**kw, omega=w, f1=f1, f2=f2)
        put_in = ab.mean_power(f1, 1j * w * r.z1) + ab.mean_power(f2, 1j * w * r.z2)
        np.testing.assert_allclose(put_in, ab.dissipated_power(r, p.c, p.c3), rtol=1e-9)
        assert np.all(put_in > 0)


def test_power_balance_of_a_simulated_periodic_steady_state():
    prof = impact.impact_profile(DAMPED, impact_width=0.5, max_order=1)     # a sinusoid
    plant = cn.avc_plant(DAMPED)
    N = 512
    t = np.arange(4 * N) * prof.cycle_time / N
    A = prof.phasors()
    x0 = trn.periodic_state(plant, W0, [1], np.vstack([[0.0], A]))
    f = prof.force(t)
    y = trn.simulate_linear(plant, t, np.vstack([0 * f, f]), x0)
    v1, v2 = y[plant.output_index["z1_dot"]], y[plant.output_index["z2_dot"]]
    last = slice(3 * N, 4 * N)
    put_in = np.mean(f[last] * v2[last])
    lost = np.mean(DAMPED.c * (v2 - v1)[last] ** 2 + DAMPED.c3 * v2[last] ** 2)
    assert put_in == pytest.approx(lost, rel=1e-4)


def test_improves_names_the_targets():
    assert ds.improves(30.0, 30.0) == "z2 and FT"
    assert ds.improves(math.inf, -32.9) == "z2 only (FT worse)"
    assert ds.improves(-0.2, math.inf) == "FT only"
    assert ds.improves(0.1, -0.1) == "neither"


def test_resolved_grid_holds_every_resonance_and_antiresonance():
    plant = cn.avc_plant(P)
    w = ds.resolved_grid(0.5, 50.0, 20, systems=[plant], extra=[W0])
    for wn in np.abs(np.linalg.eigvals(plant.A)):
        assert np.min(np.abs(w / wn - 1)) < 1e-12
    # the in-phase peak (damping ratio ~1e-4) is drawn at its exact height
    exact = 20 * np.log10(rs.resolved_response(plant, 0.5, 50.0, "z2", "F2").highest_peak().magnitude)
    drawn = 20 * np.log10(np.abs(fr.frequency_response(plant, w, "z2", "F2")).max())
    assert drawn == pytest.approx(exact, abs=0.01)
    assert W0 in w
    zero = math.sqrt((P.k1 + P.k2) / P.M1)          # z22's undamped zero (eq. 4.9d)
    assert np.min(np.abs(w / zero - 1)) < 1e-3


# --- the tuned vibration absorber ------------------------------------------------

def test_an_undamped_absorber_tuned_to_the_cycle_rate_holds_the_lg_still():
    a = ab.tuned_absorber(P, damping_ratio=0.0)
    assert a.natural_frequency == pytest.approx(W0) and a.stiffness == pytest.approx(P.M1 * W0 ** 2)
    r = ab.absorber_response(P, a, W0, f2=75.0)
    assert abs(r.z2) < 1e-12 * 75.0 / a.stiffness and abs(r.FT) < 1e-9
    assert abs(r.stroke) == pytest.approx(75.0 / a.stiffness, rel=1e-9)   # k (z1 - z2) = -F2
    off = ab.absorber_response(P, a, 1.05 * W0)
    assert abs(off.z2) > 1e-7


def test_den_hartog_optimum_against_a_brute_force_search():
    mu = 0.4
    dh = ab.den_hartog(mu)
    assert dh.tuning == pytest.approx(1 / 1.4) and dh.peak == pytest.approx(math.sqrt(6.0))
    search = ab.den_hartog_search(mu, tunings=np.linspace(0.95, 1.05, 21) * dh.tuning,
                                  damping_ratios=np.linspace(0.8, 1.2, 21) * dh.damping_ratio,
                                  frequencies=np.linspace(0.5, 1.6, 1101))
    assert search.tuning == pytest.approx(dh.tuning, rel=0.006)
    assert search.absorber.damping_ratio == pytest.approx(dh.damping_ratio, rel=0.05)
    assert search.worst == pytest.approx(dh.peak, rel=0.01)
    assert search.worst >= dh.peak * (1 - 1e-3)          # nothing beats the fixed points


def test_band_optimal_absorber_is_exact_for_a_single_rate_and_no_better_than_it_claims():
    best = ab.band_optimal_absorber(P, [W0])
    assert best.tuning == pytest.approx(1.0, abs=1e-12) and best.absorber.damping == 0.0
    band = ds.DesignTarget().band(W0)
    wide = ab.band_optimal_absorber(P, band)
    r = ab.absorber_response(P, wide.absorber, band)
    assert np.max(np.abs(r.FT)) == pytest.approx(wide.worst, rel=1e-12)
    assert wide.worst <= np.min(wide.objective) * (1 + 1e-12)


def test_adaptive_absorber_tracks_and_its_emulation_force_vanishes_at_the_tuning():
    a = ab.tuned_absorber(P)
    w = W0 * np.array([0.8, 1.0, 1.2])
    ad = ab.adaptive_absorber_response(P, a, w)
    fixed = ab.absorber_response(P, a, W0)
    assert ad.response.FT[1] == pytest.approx(fixed.FT, rel=1e-12)
    assert abs(ad.emulation_force[1]) == 0.0
    _, alone = ab.mount_alone_response(P, w)
    assert np.all(ab.reduction_db(alone, ad.response.FT) > 25.0)


def test_band_edges():
    w = np.linspace(0.9, 1.1, 21)
    lo, hi = ab.band_edges(w, 30 - 900 * (w - 1.0) ** 2, 20.0, 1.0)
    assert (lo, hi) == pytest.approx((0.9, 1.1))
    lo, hi = ab.band_edges(w, 30 - 5000 * (w - 1.0) ** 2, 20.0, 1.0)
    assert (lo, hi) == pytest.approx((0.96, 1.04))
    assert all(math.isnan(x) for x in ab.band_edges(w, 0 * w, 20.0, 1.0))


# --- the actuator -----------------------------------------------------------------

def test_the_forcer_is_the_thesis_split_of_the_lm():
    assert actuator.forcer_mass() == pytest.approx(2.9)
    assert actuator.InertialActuator().forcer_mass == pytest.approx(2.9)


def test_a_collocated_canceller_mirrors_the_pras_momentum():
    prof = trn.consistent_profile(impact.impact_profile(P), 5.0, 0.060)
    op = cn.operating_point(P, prof)
    size = actuator.strategy_sizing(op["collocated_all"])
    # the block stays still, so m_f x_f = -m_PRA x_PRA: the forcer travels m_PRA/m_f times as far
    motion = trn.piston_motion(prof.replace(max_order=prof.max_order), 5.0, orders=prof.max_order)
    assert size.stroke == pytest.approx(5.0 / 2.9 * 0.5 * motion.travel, rel=1e-6)
    assert abs(size.mean_power) < 1e-9 * size.peak_power


def test_harmonic_sizing_agrees_with_the_time_grid():
    F, X = 120.0 * np.exp(0.3j), 0.004 * np.exp(-1.1j)
    s = actuator.size_actuator([F], [X], [1], W0, points_per_cycle=4096)
    h = actuator.harmonic_sizing(F, X, W0, s.actuator.forcer_mass)
    for name in ("peak_force", "stroke", "peak_velocity", "mean_power", "peak_power"):
        assert float(getattr(h, name)) == pytest.approx(getattr(s, name), rel=1e-5)
    assert s.mean_power == pytest.approx(ab.mean_power(F, 1j * W0 * X))
    assert not actuator.size_actuator([1e4], [0.0], [1], W0).feasible
    assert actuator.size_actuator([0.0], [0.0], [1], W0).feasible


def test_size_actuator_rejects_bad_input():
    with pytest.raises(ParameterError, match="omega"):
        actuator.size_actuator([1.0], [0.0], [1], 0.0)
    with pytest.raises(ParameterError, match="shape"):
        actuator.size_actuator([1.0, 2.0], [0.0], [1], W0)


# --- transients -------------------------------------------------------------------

def test_simulate_linear_agrees_with_python_control():
    plant = cn.avc_plant(DAMPED)
    t = np.linspace(0.0, 3.0, 3001)
    u = np.vstack([np.sin(7 * t), np.cos(3 * t) * t])
    x0 = np.array([1e-3, 0.0, -2e-3, 0.01])
    y = trn.simulate_linear(plant, t, u, x0)
    ref = ct.forced_response(plant, t, u, x0).outputs
    np.testing.assert_allclose(y, ref, atol=1e-6 * np.max(np.abs(ref)))


def test_a_run_at_constant_speed_stays_in_the_steady_state():
    prof = impact.impact_profile(P, impact_width=0.5, max_order=1)
    plant = cn.avc_plant(P)
    N = 512     # the input is linear between samples: the error is that of the chords, ~ N^-2
    t = np.arange(20 * N) * prof.cycle_time / N
    w, theta = trn.speed_ramp(t, W0, W0, 0.0, 1.0)
    f = trn.engine_force(prof, w, theta)
    np.testing.assert_allclose(f, prof.force(t), atol=1e-9 * prof.amplitude)
    x0 = trn.periodic_state(plant, W0, [1], np.vstack([[0.0], prof.phasors()]))
    y = trn.simulate_linear(plant, t, np.vstack([0 * f, f]), x0)
    steady = cn.harmonic_response(P, prof).waveform("z2", t)
    assert np.max(np.abs(y[1] - steady)) < 2e-4 * np.max(np.abs(steady))
    coarse = trn.simulate_linear(plant, t[::4], np.vstack([0 * f, f])[:, ::4], x0)
    assert np.max(np.abs(coarse[1] - steady[::4])) > 4 * np.max(np.abs(y[1] - steady))


def test_a_run_up_settles_to_the_steady_state_at_constant_speed():
    prof = impact.impact_profile(DAMPED, impact_width=0.5, max_order=1)
    plant = cn.avc_plant(DAMPED)
    N = 64
    t = np.arange(int(120 / prof.cycle_time) * N) * prof.cycle_time / N
    w, theta = trn.speed_ramp(t, 0.0, W0, 0.0, 5.0)
    f = trn.engine_force(prof, w, theta)
    y = trn.simulate_linear(plant, t, np.vstack([0 * f, f]))
    steady = cn.harmonic_response(DAMPED, prof)
    # the phase at the end of the ramp is that of a run that started 2.5 s late at full speed
    shift = 2.5
    late = t > 100.0
    ref = steady.waveform("FT", t - shift)
    r = trn.ringing(y[plant.output_index["FT"]], ref, late)
    assert r.transient_peak < 1e-2 * r.steady_peak
    early = trn.ringing(y[plant.output_index["FT"]], ref, (t > 5) & (t < 10))
    assert early.transient_peak > r.transient_peak


def test_speed_ramp_phase_is_the_integral_of_the_rate():
    t = np.linspace(0.0, 10.0, 100001)
    w, theta = trn.speed_ramp(t, 1.0, 5.0, 2.0, 4.0)
    assert w[0] == 1.0 and w[-1] == 5.0
    integral = np.concatenate([[0.0], np.cumsum(0.5 * (w[1:] + w[:-1]) * np.diff(t))])
    np.testing.assert_allclose(theta, integral, atol=1e-8)


def test_a_misfire_removes_exactly_one_impact():
    prof = impact.impact_profile(P)
    t = np.linspace(0.0, 10 * P.cycle_time, 20001)
    missing = prof.force(t) - trn.misfire_force(prof, t, 3)
    impulse = np.trapezoid(missing, t)
    assert impulse == pytest.approx(prof.amplitude * 2 * prof.impact_width * P.cycle_time / math.pi,
                                    rel=1e-4)
    assert np.all(missing[(t < 3 * P.cycle_time) | (t > 3.2 * P.cycle_time)] == 0.0)


def test_simulate_linear_rejects_bad_input():
    plant = cn.avc_plant(P)
    with pytest.raises(ParameterError, match="uniformly"):
        trn.simulate_linear(plant, [0.0, 1.0, 3.0], np.zeros((2, 3)))
    with pytest.raises(ParameterError, match="shape"):
        trn.simulate_linear(plant, [0.0, 1.0, 2.0], np.zeros((1, 3)))


# --- drift ------------------------------------------------------------------------

def test_drifting_speed_is_deterministic_and_bounded():
    sc = trn.DriftScenario(jitter=0.0)
    t = np.linspace(0.0, 40.0, 4001)
    w, theta = trn.drifting_speed(sc, W0, t)
    assert np.max(w) == pytest.approx(W0 * 1.05, rel=1e-4) and np.min(w) == pytest.approx(W0 * 0.95, rel=1e-4)
    w2, _ = trn.drifting_speed(trn.DriftScenario(), W0, t)
    np.testing.assert_array_equal(w2, trn.drifting_speed(trn.DriftScenario(), W0, t)[0])
    with pytest.raises(ParameterError, match="amplitude"):
        trn.DriftScenario(amplitude=1.5)


def test_the_tracking_canceller_converges_on_a_steady_engine_and_tracks_a_slow_drift():
    settings = fx.FXLMSSettings()
    dt = P.cycle_time / settings.samples_per_cycle
    t = np.arange(40 * settings.samples_per_cycle) * dt
    A1 = impact.impact_profile(P).phasors()[0]
    slow = W0 * (1 + 0.02 * np.sin(2 * np.pi * t / 40.0))
    theta = np.concatenate([[0.0], np.cumsum(0.5 * (slow[1:] + slow[:-1]) * dt)])
    steady, drifting = trn.simulate_tracking_fxlms(P, settings, np.stack([W0 + 0 * t, slow]),
                                                  np.stack([W0 * t, theta]), A1)
    red = trn.cycle_reduction_db(steady.signals["open_z2"], steady.signals["z2"], settings.samples_per_cycle)
    assert red[-1] > 60.0 and red[-1] > red[10]
    red_d = trn.cycle_reduction_db(drifting.signals["open_z2"], drifting.signals["z2"],
                                  settings.samples_per_cycle)
    assert 20.0 < np.median(red_d[20:]) < red[-1]
    assert np.max(np.abs(steady.model_phase_error_deg)) < 1e-6


def test_band_fraction_of_two_tones():
    dt = 0.01
    t = np.arange(10000) * dt
    y = np.sin(2 * np.pi * 1.0 * t) + 2 * np.sin(2 * np.pi * 10.0 * t)
    assert trn.band_fraction(y, dt, 2 * np.pi * 5.0) == pytest.approx(1 / math.sqrt(5), rel=1e-6)


# --- mounts -----------------------------------------------------------------------

def test_mount_frequency_damping_and_sag():
    assert ab.mount_frequency(P) == pytest.approx(math.sqrt(P.k3 / P.M2))
    assert ab.mount_damping_ratio(DAMPED) == pytest.approx(0.05)
    alone, with_lm = ab.static_deflection(P)
    assert alone == pytest.approx(P.M2 * ab.STANDARD_GRAVITY / P.k3)
    z = np.linalg.solve(avc.stiffness_matrix(P), [P.M1 * 9.80665, P.M2 * 9.80665])
    assert with_lm == pytest.approx(z[1])


def test_mount_sweep_against_direct_evaluation():
    wm = np.array([ab.mount_frequency(P), 2 * np.pi * 5.0])
    s = ab.mount_sweep(P, wm, [0.0, 0.1])
    q = ab.with_mount(P, wm[1], 0.1)
    H = fr.frequency_response(cn.avc_plant(q), [W0])[..., 0]
    assert s.after_avc[1, 1] == pytest.approx(20 * math.log10(abs(H[2, 1])), abs=1e-9)
    F1 = -H[1, 1] / H[1, 0]
    ft = H[2, 1] + F1 * H[2, 0]
    assert s.cancel_z2_ft_db[1, 1] == pytest.approx(20 * math.log10(abs(H[2, 1]) / abs(ft)), abs=1e-9)
    assert s.counter_force[0, 0] == pytest.approx(abs(cn.cancelling_counter_force(
        P, impact.impact_profile(P, impact_width=0.5, max_order=1))[0]) / P.F2, rel=1e-9)
    assert s.decay_time[0, 0] == pytest.approx(1 / np.min(-np.linalg.eigvals(cn.avc_plant(P).A).real),
                                               rel=1e-6)
    assert [v.holds[0, 0] for v in ab.verdicts(s)][:2] == [True, True]


def test_holding_ranges():
    f = np.arange(6.0)
    assert ab.holding_ranges(f, [1, 1, 0, 1, 0, 1]) == [(0.0, 1.0), (3.0, 3.0), (5.0, 5.0)]
    assert ab.holding_ranges(f, [0] * 6) == []


# --- the excitation ---------------------------------------------------------------

def test_pulse_travel_closed_form_against_the_harmonic_sum():
    for case, expected in (("3BM", 13.1), ("5BM", 6.2), ("3BC", 37.2)):
        prof = impact.impact_profile(case)
        travel, speed = trn.pulse_travel(prof, 5.0)
        assert 1e3 * travel == pytest.approx(expected, abs=0.05)
        assert trn.piston_motion(prof, 5.0).travel == pytest.approx(travel, rel=1e-6)
        assert speed == pytest.approx(prof.amplitude * prof.impact_width * prof.cycle_time / (math.pi * 5.0))
    sine = impact.impact_profile(P, impact_width=0.5)
    assert trn.pulse_travel(sine, 5.0)[0] == pytest.approx(2 * P.F2 / (5.0 * W0 ** 2))


def test_the_fundamental_at_fixed_travel_lies_between_the_triangle_wave_and_the_sinusoid():
    sweep = trn.width_sweep(impact.impact_profile(P), 5.0, 0.06, [1e-3, 0.125, 0.5])
    ratio = sweep.fundamental / sweep.reference
    assert ratio[0] == pytest.approx(8 / math.pi ** 2, rel=1e-3)
    assert ratio[-1] == pytest.approx(1.0, rel=1e-9)
    assert np.all(np.diff(ratio) > 0) and np.all(np.diff(sweep.peak_force) < 0)
    for w, F in zip(sweep.widths, sweep.peak_force):
        prof = impact.impact_profile(P).replace(impact_width=float(w), amplitude=float(F))
        assert trn.pulse_travel(prof, 5.0)[0] == pytest.approx(0.06)


def test_the_cases_at_one_travel():
    fair = {case: ab.fair_case(case, 5.0, 0.06) for case in parameters.CASES}
    assert fair["3BM"].fundamental == pytest.approx(fair["3BC"].fundamental)
    assert fair["5BM"].fundamental / fair["3BM"].fundamental == pytest.approx((0.22 / 0.14) ** 2)
    assert fair["5BM"].collocated.stroke == pytest.approx(fair["3BM"].collocated.stroke, rel=1e-3)


# --- the chart --------------------------------------------------------------------

def test_design_chart_picks_the_cheapest_qualifying_candidate():
    a1 = abs(trn.consistent_profile(impact.impact_profile(P), 5.0, 0.06).phasors()[0]) / W0 ** 2
    chart = ds.design_chart(P, a1, [0.22], 2 * np.pi * np.array([0.41, 3.0, 30.0]),
                            mount_damping=0.05)
    keys = list(ds.CHART_STRATEGIES)
    assert chart.winner_key(0, 0) == "mount"
    for j in range(3):
        k = chart.winner[0, j]
        if k >= 0:
            c = chart.candidates[keys[k]]
            assert c.qualifies[0, j]
            others = [chart.candidates[x].peak_power[0, j] for x in keys
                      if chart.candidates[x].qualifies[0, j]]
            assert c.peak_power[0, j] == min(others)
    coll = chart.candidates["collocated"]
    assert np.all(coll.worst_db <= -20.0 + 1e-9)     # least force meets the target exactly or better
    summary = {r.key: r for r in ds.strategy_summary(ab.with_mount(P, 2 * np.pi * 0.41, 0.05), a1)}
    assert summary["mount"].worst_ft_db == pytest.approx(chart.candidates["mount"].worst_db[0, 0],
                                                         abs=0.5)
    assert summary["collocated"].worst_ft_db == -math.inf


def test_design_target_validates():
    with pytest.raises(ParameterError, match="drift"):
        ds.DesignTarget(drift=1.0)
    assert ds.DesignTarget().limit == pytest.approx(0.1)
