"""Physics tests of the design study (lg_avc.studies.absorber, transients, design) and of the
optional mount damper."""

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
        # mean power Re(F conj(V))/2 of each force on its mass, and the dampers' c w^2 |dz|^2 / 2
        put_in = 0.5 * np.real(f1 * np.conj(1j * w * r.z1) + f2 * np.conj(1j * w * r.z2))
        lost = 0.5 * w ** 2 * (p.c * np.abs(r.z2 - r.z1) ** 2 + p.c3 * np.abs(r.z2) ** 2)
        np.testing.assert_allclose(put_in, lost, rtol=1e-9)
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
    # an undamped primary of 1 kg on 1 N/m, the force on it, an absorber of mass mu
    mu = 0.4
    tuning = 1 / (1 + mu)
    zeta = (1 + mu) * math.sqrt(3 * mu / (8 * (1 + mu) ** 3))      # referred to the absorber
    peak = math.sqrt(1 + 2 / mu)
    assert tuning == pytest.approx(1 / 1.4) and peak == pytest.approx(math.sqrt(6.0))
    x = np.linspace(0.95, 1.05, 21)[:, None, None] * tuning
    k = mu * x ** 2
    c = 2 * np.linspace(0.8, 1.2, 21)[None, :, None] * zeta * np.sqrt(k * mu)
    r = ab.two_mass_response(M1=mu, M2=1.0, k1=0.0, k2=k, k3=1.0, c=c,
                             omega=np.linspace(0.5, 1.6, 1101)[None, None, :])
    worst = np.max(np.abs(r.z2), axis=-1)
    i, j = np.unravel_index(np.argmin(worst), worst.shape)
    best = ab.Absorber(mu, float(k[i, 0, 0]), float(c[i, j, 0]))
    assert best.natural_frequency == pytest.approx(tuning, rel=0.006)
    assert best.damping_ratio == pytest.approx(zeta, rel=0.05)
    assert worst[i, j] == pytest.approx(peak, rel=0.01)
    assert worst[i, j] >= peak * (1 - 1e-3)          # nothing beats the fixed points


def test_adaptive_absorber_tracks_and_its_emulation_force_vanishes_at_the_tuning():
    a = ab.tuned_absorber(P)
    w = W0 * np.array([0.8, 1.0, 1.2])
    ad = ab.adaptive_absorber_response(P, a, w)
    fixed = ab.absorber_response(P, a, W0)
    assert ad.response.FT[1] == pytest.approx(fixed.FT, rel=1e-12)
    assert abs(ad.emulation_force[1]) == 0.0
    _, alone = ab.mount_alone_response(P, w)
    assert np.all(fr.db_ratio(alone, ad.response.FT) > 25.0)
    assert ad.stiffness == pytest.approx(a.mass * w ** 2)


# --- the actuator -----------------------------------------------------------------

def test_the_forcer_is_the_thesis_split_of_the_lm():
    assert actuator.InertialActuator().forcer_mass == pytest.approx(2.9)


def test_a_collocated_canceller_mirrors_the_pras_momentum():
    prof = trn.consistent_profile(impact.impact_profile(P), 5.0, 0.060)
    op = cn.operating_point(P, prof)
    size = actuator.strategy_sizing(op["collocated_all"])
    # the block stays still, so m_f x_f = -m_PRA x_PRA: the forcer travels m_PRA/m_f times as far
    assert size.stroke == pytest.approx(5.0 / 2.9 * 0.5 * _travel(prof, 5.0, prof.max_order), rel=1e-6)
    assert abs(size.mean_power) < 1e-9 * size.peak_power


def test_harmonic_sizing_agrees_with_the_time_grid():
    F, X = 120.0 * np.exp(0.3j), 0.004 * np.exp(-1.1j)
    s = actuator.size_actuator([F], [X], [1], W0, points_per_cycle=4096)
    h = actuator.harmonic_sizing(F, X, W0, s.actuator.forcer_mass)
    for name in ("peak_force", "stroke", "peak_velocity", "mean_power", "peak_power"):
        assert float(getattr(h, name)) == pytest.approx(getattr(s, name), rel=1e-5)
    assert s.mean_power == pytest.approx(0.5 * np.real(F * np.conj(1j * W0 * X)))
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
    f = prof.force(t)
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
    tau = np.clip(t, 0.0, 5.0)                       # the rate ramped from rest to W0 in 5 s
    w, theta = W0 * tau / 5.0, W0 * tau ** 2 / 10.0 + W0 * np.maximum(t - 5.0, 0.0)
    f = (w / W0) ** 2 * prof.force(theta / W0)       # fixed PRA travel: the force grows as w^2
    y = trn.simulate_linear(plant, t, np.vstack([0 * f, f]))
    steady = cn.harmonic_response(DAMPED, prof)
    # the phase at the end of the ramp is that of a run that started 2.5 s late at full speed
    shift = 2.5
    ref = steady.waveform("FT", t - shift)
    ringing = np.abs(y[plant.output_index["FT"]] - ref)
    late, early = t > 100.0, (t > 5) & (t < 10)
    assert np.max(ringing[late]) < 1e-2 * np.max(np.abs(ref[late]))
    assert np.max(ringing[early]) > np.max(ringing[late])
    integral = np.concatenate([[0.0], np.cumsum(0.5 * (w[1:] + w[:-1]) * np.diff(t))])
    dt = t[1] - t[0]            # the phase is the integral of the rate (trapezoids exact but at the kink)
    np.testing.assert_allclose(theta, integral, atol=W0 / 5.0 * dt ** 2)


def test_a_misfire_removes_exactly_one_impact():
    prof = impact.impact_profile(P)
    t = np.linspace(0.0, 10 * P.cycle_time, 20001)
    start = 3 * P.cycle_time
    misfire = np.where((t >= start) & (t < start + prof.impact_width * P.cycle_time), 0.0, prof.force(t))
    missing = prof.force(t) - misfire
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

def _cycle_reduction_db(reference, y, n):
    rms = lambda x: np.sqrt(np.mean(x[: x.size // n * n].reshape(-1, n) ** 2, axis=1))   # noqa: E731
    return 20 * np.log10(rms(reference) / rms(y))


def test_the_tracking_canceller_converges_on_a_steady_engine_and_tracks_a_slow_drift():
    settings = fx.FXLMSSettings()
    dt = P.cycle_time / settings.samples_per_cycle
    t = np.arange(40 * settings.samples_per_cycle) * dt
    A1 = impact.impact_profile(P).phasors()[0]
    slow = W0 * (1 + 0.02 * np.sin(2 * np.pi * t / 40.0))
    theta = np.concatenate([[0.0], np.cumsum(0.5 * (slow[1:] + slow[:-1]) * dt)])
    steady, drifting = trn.simulate_tracking_fxlms(P, settings, np.stack([W0 + 0 * t, slow]),
                                                  np.stack([W0 * t, theta]), A1)
    red = _cycle_reduction_db(steady.signals["open_z2"], steady.signals["z2"], settings.samples_per_cycle)
    assert red[-1] > 60.0 and red[-1] > red[10]
    red_d = _cycle_reduction_db(drifting.signals["open_z2"], drifting.signals["z2"],
                                settings.samples_per_cycle)
    assert 20.0 < np.median(red_d[20:]) < red[-1]
    assert np.max(np.abs(steady.model_phase_error_deg)) < 1e-6


# --- mounts -----------------------------------------------------------------------

def test_mount_frequency_damping_and_sag():
    assert ab.mount_frequency(P) == pytest.approx(math.sqrt(P.k3 / P.M2))
    assert ab.mount_frequency("3BM") == ab.mount_frequency(P)
    assert DAMPED.c3 / (2 * math.sqrt(DAMPED.k3 * DAMPED.M2)) == pytest.approx(0.05)
    stiff = ab.with_mount(P, 2 * np.pi * 3.0)
    assert ab.mount_frequency(stiff) == pytest.approx(2 * np.pi * 3.0) and stiff.k1 == P.k1
    alone, with_lm = ab.static_deflection(P)
    assert alone == pytest.approx(9.80665 / ab.mount_frequency(P) ** 2)
    z = np.linalg.solve(avc.stiffness_matrix(P), [P.M1 * 9.80665, P.M2 * 9.80665])
    assert with_lm == pytest.approx(z[1])


def test_the_model_over_a_grid_of_mounts_is_the_state_space_of_each():
    wm = np.array([ab.mount_frequency(P), 2 * np.pi * 5.0])
    k3 = P.M2 * wm[None, :] ** 2                                   # (damping ratios, mounts)
    c3 = 2 * np.array([0.0, 0.1])[:, None] * np.sqrt(k3 * P.M2)
    kw = {**ab.model_arrays(P), "k3": k3, "c3": c3}
    none = ab.two_mass_response(**kw, omega=W0)
    per_f1 = ab.two_mass_response(**kw, omega=W0, f1=-1.0, f2=0.0)
    F1 = -none.z2 / per_f1.z2                                        # the LM force that nulls z2
    H = fr.frequency_response(cn.avc_plant(ab.with_mount(P, wm[1], 0.1)), [W0])[..., 0]
    assert none.FT[1, 1] == pytest.approx(H[2, 1], rel=1e-9)
    assert F1[1, 1] == pytest.approx(-H[1, 1] / H[1, 0], rel=1e-9)
    assert (none.FT + F1 * per_f1.FT)[1, 1] == pytest.approx(H[2, 1] - H[1, 1] / H[1, 0] * H[2, 0], rel=1e-9)
    assert abs(F1[0, 0]) == pytest.approx(abs(cn.cancelling_counter_force(
        P, impact.impact_profile(P, impact_width=0.5, max_order=1))[0]) / P.F2, rel=1e-9)
    poles = ab.two_mass_poles(M1=P.M1, M2=P.M2, k1=P.k1, k2=P.k2, k3=k3, c=P.c, c3=c3)
    assert 1 / np.min(-poles[0, 0].real) == pytest.approx(
        1 / np.min(-np.linalg.eigvals(cn.avc_plant(P).A).real), rel=1e-6)
    # on the thesis's mount the mount alone keeps FT 20 dB down and the engine runs above both modes
    _, alone = ab.mount_alone_response(P, W0)
    assert 20 * np.log10(abs(alone)) <= -20.0 and W0 / np.max(np.abs(poles[0, 0])) > 1.0


# --- the excitation ---------------------------------------------------------------

def _travel(profile, pra_mass, orders=201, samples=1024):
    """Span of the PRA's motion whose inertia force is the profile (eq. 3.6), by the harmonic sum."""
    full = profile.replace(max_order=orders)
    t = np.arange(samples) * profile.cycle_time / samples
    x = impact.harmonic_signal(full.phasors() / (pra_mass * full.frequencies ** 2), full.orders, full.omega, t)
    return x.max() - x.min()


def test_pulse_travel_closed_form_against_the_harmonic_sum():
    for case, expected in (("3BM", 13.1), ("5BM", 6.2), ("3BC", 37.2)):
        prof = impact.impact_profile(case)
        travel, speed = trn.pulse_travel(prof, 5.0)
        assert 1e3 * travel == pytest.approx(expected, abs=0.05)
        assert _travel(prof, 5.0) == pytest.approx(travel, rel=1e-6)
        assert speed == pytest.approx(prof.amplitude * prof.impact_width * prof.cycle_time / (math.pi * 5.0))
    sine = impact.impact_profile(P, impact_width=0.5)
    assert trn.pulse_travel(sine, 5.0)[0] == pytest.approx(2 * P.F2 / (5.0 * W0 ** 2))


def test_the_fundamental_at_fixed_travel_lies_between_the_triangle_wave_and_the_sinusoid():
    widths = [1e-3, 0.125, 0.5]
    profiles = [trn.consistent_profile(impact.impact_profile(P).replace(impact_width=w), 5.0, 0.06)
                for w in widths]
    ratio = np.array([abs(r.phasors()[0]) for r in profiles]) / (5.0 * 0.5 * 0.06 * W0 ** 2)
    assert ratio[0] == pytest.approx(8 / math.pi ** 2, rel=1e-3)
    assert ratio[-1] == pytest.approx(1.0, rel=1e-9)
    assert np.all(np.diff(ratio) > 0) and np.all(np.diff([r.amplitude for r in profiles]) < 0)
    for prof in profiles:
        assert trn.pulse_travel(prof, 5.0)[0] == pytest.approx(0.06)


def test_the_cases_at_one_travel():
    fair = {case: ab.fair_case(case, 5.0, 0.06) for case in parameters.CASES}
    assert fair["3BM"].fundamental == pytest.approx(fair["3BC"].fundamental)
    assert fair["5BM"].fundamental / fair["3BM"].fundamental == pytest.approx((0.22 / 0.14) ** 2)
    assert fair["5BM"].collocated.stroke == pytest.approx(fair["3BM"].collocated.stroke, rel=1e-3)


# --- the strategy summary ---------------------------------------------------------

def test_the_strategy_summary_against_the_closed_forms():
    a1 = abs(trn.consistent_profile(impact.impact_profile(P), 5.0, 0.06).phasors()[0]) / W0 ** 2
    q = ab.with_mount(P, 2 * np.pi * 0.41, 0.05)
    target = ds.DesignTarget()
    w = target.band(W0)
    assert w.shape == (target.drift_points,) and w[0] == pytest.approx(0.95 * W0)
    summary = {r.key: r for r in ds.strategy_summary(q, a1, target=target)}
    mount = q.k3 + 1j * w * q.c3
    alone = 20 * np.log10(np.max(np.abs(mount / (mount - q.M2 * w ** 2))))     # eq. A.1
    assert summary["mount"].worst_ft_db == pytest.approx(alone, abs=1e-9)
    assert summary["mount"].meets == (alone <= -target.reduction_db)
    assert summary["collocated"].worst_ft_db == -math.inf       # -F2 on the block cancels everything
    assert summary["cancel_FT_tracking"].worst_ft_db == -math.inf


def test_design_target_validates():
    with pytest.raises(ParameterError, match="drift"):
        ds.DesignTarget(drift=1.0)
    assert ds.DesignTarget().limit == pytest.approx(0.1)
