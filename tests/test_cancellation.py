"""Tests of lg_avc.cancellation and lg_avc.fxlms (Chapter VII and beyond)."""

import math

import control as ct
import numpy as np
import pytest

from lg_avc.core import avc
from lg_avc.core import frequency as fr
from lg_avc.core import parameters
from lg_avc.core.validation import ParameterError
from lg_avc.studies import actuator
from lg_avc.studies import cancellation as cn
from lg_avc.studies import feedback as fb
from lg_avc.studies import fxlms as fx
from lg_avc.studies import impact

P = parameters.TABLE_4_1["3BM"]


@pytest.fixture(scope="module")
def pulses():
    return impact.impact_profile(P)


@pytest.fixture(scope="module")
def sinusoid():
    return impact.impact_profile(P, impact_width=0.5, max_order=3)


# --- the impact force -------------------------------------------------------

def test_pulse_phasors_equal_dft_of_exact_pulse_train(pulses):
    n = 8192
    t = np.arange(n) * P.cycle_time / n
    dft = impact.harmonic_content(pulses.force(t), pulses.orders, n)
    # the sampled pulse train has a kink at each pulse end: O(1/n^2) aliasing
    np.testing.assert_allclose(dft, pulses.phasors(), atol=1e-5 * P.F2)
    assert np.all(pulses.phasors()[1::2] == 0)          # even harmonics vanish
    np.testing.assert_allclose(pulses.force(t + P.cycle_time / 2), -pulses.force(t), atol=1e-12)


def test_half_cycle_impacts_are_a_pure_sinusoid(sinusoid):
    A = sinusoid.phasors()
    np.testing.assert_allclose(A, [-1j * P.F2, 0, 0], atol=1e-12)
    t = np.linspace(0, 2 * P.cycle_time, 101)
    np.testing.assert_allclose(sinusoid.force(t), P.F2 * np.sin(P.operating_frequency * t),
                               atol=1e-9)


def test_harmonic_signal_and_content_are_inverse(pulses):
    n = 64
    t = np.arange(3 * n) * P.cycle_time / n
    x = impact.harmonic_signal(pulses.phasors()[:9], np.arange(1, 10), pulses.omega, t)
    np.testing.assert_allclose(impact.harmonic_content(x, np.arange(1, 10), n), pulses.phasors()[:9],
                               atol=1e-12)


# --- plants and steady state ------------------------------------------------

def test_avc_plant_is_the_chapter_iv_model_with_the_mount_force():
    w = np.array([0.5, 2.7, 28.56, 300.0])
    H = fr.frequency_response(cn.avc_plant(P), w)
    ref = fr.frequency_response(avc.avc_state_space(P, "newton"), w)
    np.testing.assert_allclose(H[:2], ref, rtol=1e-10)
    np.testing.assert_allclose(H[2], P.k1 * ref[0] + P.k3 * ref[1], rtol=1e-10)
    # velocity outputs are j w times the displacements
    np.testing.assert_allclose(H[3], 1j * w * ref[0], rtol=1e-10)


def test_cancelling_force_has_the_cramer_closed_form_and_ignores_k3(sinusoid):
    w = P.operating_frequency
    F1 = cn.cancelling_counter_force(P, sinusoid)[0]
    expected = (P.k1 + P.k2 - P.M1 * w ** 2 + 1j * P.c * w) / (P.k2 + 1j * P.c * w)
    assert F1 / sinusoid.phasors()[0] == pytest.approx(expected, rel=1e-10)
    F1_k3 = cn.cancelling_counter_force(P.replace(k3=3 * P.k3), sinusoid)[0]
    assert F1_k3 == pytest.approx(F1, rel=1e-10)
    # far above both resonances the LM is pushed nearly in phase with F2 (F1 ~ -F2 M1 w^2/k2)
    assert abs(np.degrees(np.angle(-F1 / sinusoid.phasors()[0]))) < 25.0


def test_ideal_counter_force_nulls_the_fundamental_in_a_simulated_steady_state(sinusoid):
    F2 = sinusoid.phasors()
    F1 = cn.cancelling_counter_force(P, sinusoid)
    plant = cn.avc_plant(P)
    sim = cn.simulate_periodic(plant, sinusoid.omega, sinusoid.orders, {"F1": F1, "F2": F2},
                               samples_per_cycle=64, cycles=3)
    open_ = cn.simulate_periodic(plant, sinusoid.omega, sinusoid.orders,
                                 {"F1": 0 * F1, "F2": F2}, samples_per_cycle=64, cycles=3)
    assert sim.periodicity_error < 1e-12 and open_.periodicity_error < 1e-12
    z2 = impact.harmonic_content(sim.outputs["z2"], [1], 64)[0]
    z2_open = impact.harmonic_content(open_.outputs["z2"], [1], 64)[0]
    # the uncontrolled simulation agrees with the phasor algebra ...
    assert z2_open == pytest.approx(cn.harmonic_response(P, sinusoid).signals["z2"][0], rel=1e-9)
    # ... and the counter-force leaves nothing at the fundamental
    assert abs(z2) < 1e-11 * abs(z2_open)
    # the simulated inputs are the prescribed phasors
    assert impact.harmonic_content(sim.outputs["F1"], [1], 64)[0] == pytest.approx(F1[0], rel=1e-12)


def test_all_harmonic_cancellation_of_the_pulse_train_is_exact_in_simulation(pulses):
    F1 = cn.cancelling_counter_force(P, pulses, orders="all")
    sim = cn.simulate_periodic(cn.avc_plant(P), pulses.omega, pulses.orders,
                               {"F1": F1, "F2": pulses.phasors()}, samples_per_cycle=64)
    z2 = impact.harmonic_content(sim.outputs["z2"], pulses.orders, 64)
    open_z2 = cn.harmonic_response(P, pulses).signals["z2"]
    assert np.max(np.abs(z2)) < 1e-10 * np.max(np.abs(open_z2))


def test_collocated_counter_force_is_minus_the_impact_force_and_stops_everything(pulses):
    Fc = cn.cancelling_counter_force(P, pulses, orders="all", path="collocated")
    np.testing.assert_allclose(Fc, -pulses.phasors(), rtol=1e-10, atol=1e-12)
    r = cn.harmonic_response(P, pulses, Fc=Fc)
    for name in ("z1", "z2", "FT"):
        assert np.max(np.abs(r.signals[name])) < 1e-12


def test_transmitted_force_sums_the_springs_to_the_base(pulses):
    r = cn.harmonic_response(P, pulses)
    np.testing.assert_allclose(r.signals["FT"],
                               cn.transmitted_force(P, r.signals["z1"], r.signals["z2"]),
                               rtol=1e-10)
    # above the mounting resonances the mounts isolate: |FT| << |F2| at the fundamental
    assert r.amplitude("FT") < 0.01 * r.amplitude("F2")


# --- sensitivity --------------------------------------------------------------

def test_tracking_tolerance_inverts_the_residual_map():
    tol = cn.tracking_tolerance(20.0, omega=P.operating_frequency)
    assert tol["amplitude"] == pytest.approx(0.1)
    assert cn.tracking_residual_db(tol["amplitude"], 0.0) == pytest.approx(-20.0)
    assert cn.tracking_residual_db(0.0, tol["phase_deg"]) == pytest.approx(-20.0)
    assert tol["timing_s"] == pytest.approx(math.radians(tol["phase_deg"]) / P.operating_frequency)
    assert cn.tracking_residual_db(0.0, 0.0) == -np.inf


def test_perturbed_response_matches_rebuilt_models():
    factors = np.array([0.8, 1.0, 1.2])
    w = np.array([1.0, 28.56])
    for field in cn.PERTURBED_FIELDS:
        H = cn.perturbed_frequency_response(cn.avc_plant, P, field, factors, w)
        for f, Hf in zip(factors, H):
            q = P.replace(**{field: getattr(P, field) * f})
            np.testing.assert_allclose(Hf, fr.frequency_response(cn.avc_plant(q), w), rtol=1e-9)


def test_feedforward_model_error_is_zero_error_at_nominal_and_k3_free(pulses):
    att = cn.feedforward_model_error(P, pulses, "k2", [0.8, 1.0, 1.2])
    assert att[1] == np.inf and np.all(np.isfinite(att[[0, 2]]))
    assert np.all(cn.feedforward_model_error(P, pulses, "k3", [0.8, 1.2]) == np.inf)


# --- FXLMS ----------------------------------------------------------------

@pytest.fixture(scope="module")
def fxlms_runs(pulses):
    s = fx.FXLMSSettings(cycles=40)
    runs = fx.simulate_fxlms_batch([(P, None, 0.0, 1.0), (P, None, 60.0, 1.0),
                                    (P, None, 100.0, 1.0), (P, None, 120.0, 1.0)], pulses, s)
    return s, runs


def test_fxlms_converges_on_the_exact_secondary_path(fxlms_runs):
    _, (exact, sixty, _, _) = fxlms_runs
    att = exact.attenuation_db("z2", 1)
    assert att[0] < 1.0 and att[-1] > 60.0
    assert sixty.attenuation_db("z2", 1)[-1] > 20.0
    # converged weight = the ideal counter-force on the damped plant
    assert abs(exact.steady_state.signals["z2"][0]) < 1e-3 * abs(exact.baseline.signals["z2"][0])


def test_fxlms_diverges_beyond_ninety_degrees_of_phase_error(fxlms_runs):
    _, (_, _, hundred, hundred_twenty) = fxlms_runs
    for run in (hundred, hundred_twenty):
        att = run.attenuation_db("z2", 1)
        assert att[-1] < att[0] - 3.0          # the residual grows
    assert hundred_twenty.attenuation_db("z2", 1)[-1] < -20.0


def test_equivalent_loop_predicts_the_ninety_degree_limit():
    radius = fx.loop_radius_over_phase(P, [0.0, 60.0, 80.0, 95.0, 120.0, -95.0])
    assert np.all(radius[:3] < 1.0) and np.all(radius[3:] > 1.0)
    assert fx.loop_radius(P) == pytest.approx(radius[0], rel=1e-12)
    # without the velocity loop and the error high-pass, the same step diverges
    assert fx.loop_radius(P, fx.FXLMSSettings(damping_gain=0.0, highpass_order=0)) > 1.0


def test_lms_recursion_equals_its_lti_equivalent(fxlms_runs):
    s, (exact, _, _, _) = fxlms_runs
    S = fx.secondary_path(P, s)
    C = fx.equivalent_controller(exact.model_path, s, P.operating_frequency, S.dt)
    t = np.arange(exact.t.size) * S.dt
    u = ct.forced_response(C, t, exact.signals["error_filtered"]).outputs
    np.testing.assert_allclose(u, exact.signals["u"], atol=1e-9 * np.max(np.abs(exact.signals["u"])))


def test_velocity_loop_damping_is_largest_near_the_default_gain():
    g = np.linspace(0.0, 200.0, 401)
    zeta = fx.velocity_loop_damping(P, g)
    assert zeta[0] < 1e-3                     # the bare model's in-phase mode
    assert abs(g[np.argmax(zeta)] - fx.FXLMSSettings().damping_gain) <= 1.0


# --- feedback designs --------------------------------------------------------

@pytest.fixture(scope="module")
def designs():
    return (fb.lqr_design(P), fb.lqr_design(P, fb.CancellationLQRWeights(internal_model_scale=1e-6)),
            fb.hinf_design(P))


def test_lqr_gains_satisfy_the_riccati_equation(designs):
    for d in designs[:2]:
        are, gain = fb.lqr_residuals(d)
        assert are < 1e-9 and gain < 1e-12
        np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(d.A - d.B @ d.K)),
                                   np.sort_complex(d.poles), rtol=1e-8)
        assert np.all(d.poles.real < 0)
        # Kalman's return-difference inequality |1 + L(jw)| >= 1
        L = fr.frequency_response(d.loop(), fb.frequency_log_grid(1e-2, 1e4, 100))[0, 0]
        assert np.min(np.abs(1 + L)) > 1 - 1e-8


def test_lqr_closed_loop_is_the_interconnection_of_plant_and_gain(designs):
    d = designs[0]
    cl = d.closed_loop()
    assert np.allclose(np.sort_complex(cl.poles()), np.sort_complex(d.poles))


def test_internal_model_puts_a_transmission_zero_at_the_cycle_rate(designs):
    d = designs[1]
    w = [P.operating_frequency]
    for q in (P, P.replace(k2=1.2 * P.k2), P.replace(c=0.8 * P.c)):
        cl = d.closed_loop(q)
        assert np.max(np.linalg.eigvals(cl.A).real) < 0
        ratio = abs(fr.frequency_response(cl, w, "z2", "F2")[0]) / \
            abs(fr.frequency_response(cn.avc_plant(q), w, "z2", "F2")[0])
        assert ratio < 1e-9


def test_hinf_closed_loop_is_stable_and_meets_its_norm_bound(designs):
    h = designs[2]
    cl = h.generalized_closed_loop()
    assert np.max(np.linalg.eigvals(cl.A).real) < 0
    assert h.gamma >= h.gamma_opt
    w = fb.frequency_log_grid(1e-2, 1e4, 200)
    H = fr.frequency_response(cl, w)
    sigma = np.linalg.svd(np.moveaxis(H, -1, 0), compute_uv=False)[:, 0]
    assert np.max(sigma) <= h.gamma * (1 + 1e-6)
    # the physical loop has the same poles as the normalised one (minus the weights')
    assert np.max(np.linalg.eigvals(h.closed_loop().A).real) < 0
    assert all(row.stable for row in fb.closed_loop_robustness(h))


def test_comparison_table_numbers_are_consistent(pulses, sinusoid, designs):
    rows = fb.compare_strategies(P, pulses, lqr=designs[0], lqr_im=designs[1], hinf=designs[2])
    by = {r.key: r for r in rows}
    assert by["none"].z2_fundamental_db == 0.0
    assert by["cancel_z2"].z2_fundamental_db == np.inf
    ideal = cn.operating_point(P, pulses)["cancel_z2"].amplitude("F1")
    assert by["cancel_z2"].peak_force == pytest.approx(ideal, rel=1e-3)
    assert by["collocated_all"].peak_force == pytest.approx(P.F2, rel=1e-2)
    assert rows[-1].strategy.startswith("H-infinity") and len(rows) == 10
    # every counter-force is sized by its inertial actuator: the forcer travels F/(m_f w^2)
    # relative to inertial space, less the body's motion
    assert by["collocated"].actuator == actuator.strategy_sizing(cn.operating_point(P, pulses)["collocated"])
    sized = actuator.strategy_sizing(cn.operating_point(P, sinusoid)["collocated"])   # the block is still
    m_f = actuator.InertialActuator().forcer_mass
    assert sized.stroke == pytest.approx(P.F2 / (m_f * sinusoid.omega ** 2), rel=1e-6)
    assert by["none"].actuator.stroke == 0.0 and by["none"].actuator.feasible
    assert not by["cancel_z2"].actuator.feasible and "stroke" in by["cancel_z2"].actuator.exceeded


def test_the_mount_damper_enters_both_plants_and_the_base_force():
    q = P.replace(c3=12.0)
    w = np.array([2.0, P.operating_frequency])
    H = fr.frequency_response(cn.avc_plant(q), w)
    np.testing.assert_allclose(H[2], H[0] * q.k1 + H[1] * (q.k3 + 1j * w * q.c3), rtol=1e-10)
    Hc = fr.frequency_response(cn.collocated_plant(q), w)
    np.testing.assert_allclose(Hc[2], Hc[0] * q.k1 + Hc[1] * (q.k3 + 1j * w * q.c3), rtol=1e-10)
    # without it, the plants are those of the thesis: the velocity channel carries no force
    for plant in (cn.avc_plant(P), cn.collocated_plant(P)):
        H0 = fr.frequency_response(plant, w)
        np.testing.assert_allclose(H0[2], H0[0] * P.k1 + H0[1] * P.k3, rtol=1e-12)


# --- bad input ---------------------------------------------------------------

@pytest.mark.parametrize("make, field", [
    (lambda: impact.ImpactProfile(-1.0, 0.22), "amplitude"),
    (lambda: impact.ImpactProfile(75.0, 0.22, impact_width=0.7), "impact_width"),
    (lambda: impact.ImpactProfile(75.0, 0.22, max_order=0), "max_order"),
    (lambda: impact.ImpactProfile(75.0, float("nan")), "cycle_time"),
    (lambda: impact.impact_profile(P.replace(cycle_time=None)), "cycle_time"),
    (lambda: fx.FXLMSSettings(error="z1"), "error"),
    (lambda: fx.FXLMSSettings(step=0.0), "step"),
    (lambda: fx.FXLMSSettings(orders=(1, 40)), "samples_per_cycle"),
    (lambda: fx.FXLMSSettings(damping_gain=-1.0), "damping_gain"),
    (lambda: fb.CancellationLQRWeights(z2_scale=0.0), "z2_scale"),
    (lambda: fb.HinfWeights(gamma_factor=0.5), "gamma_factor"),
    (lambda: cn.cancelling_counter_force(P, impact.impact_profile(P), target="z1"), "target"),
    (lambda: cn.cancelling_counter_force(P, impact.impact_profile(P), orders=(99,)), "orders"),
    (lambda: cn.perturbed_parameters(P, fraction=1.5), "fraction"),
    (lambda: cn.perturbed_frequency_response(cn.avc_plant, P, "M1", [1.0], [1.0]), "field"),
    (lambda: cn.tracking_tolerance(-3.0), "attenuation_db"),
    (lambda: actuator.InertialActuator(forcer_mass=0.0), "forcer_mass"),
    (lambda: actuator.InertialActuator(stroke_limit=-0.1), "stroke_limit"),
    (lambda: actuator.forcer_mass(M1=-1.0), "M1"),
])
def test_bad_input_raises_parameter_error_naming_the_field(make, field):
    with pytest.raises(ParameterError, match=field):
        make()
