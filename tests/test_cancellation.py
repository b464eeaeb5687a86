"""Tests of the cancellation studies (Chapter VII and beyond): impact force, plants,
feedforward, FXLMS, feedback designs, actuator sizing."""

import control as ct
import numpy as np
import pytest

from lg_avc.core import avc
from lg_avc.core import frequency as fr
from lg_avc.core import lti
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

def test_tracking_residual_has_the_closed_form_tolerances():
    r = 10 ** (-20.0 / 20.0)                    # 20 dB: amplitude within +/-r, phase 2 asin(r/2)
    assert cn.tracking_residual_db(r, 0.0) == pytest.approx(-20.0)
    assert cn.tracking_residual_db(-r, 0.0) == pytest.approx(-20.0)
    assert cn.tracking_residual_db(0.0, np.degrees(2 * np.arcsin(r / 2))) == pytest.approx(-20.0)
    assert cn.tracking_residual_db(0.0, 0.0) == -np.inf
    assert cn.tracking_residual_db(np.zeros((2, 3)), 10.0).shape == (2, 3)


def test_nominal_counter_force_is_exact_for_any_k3_and_not_for_k2(pulses):
    F1 = cn.cancelling_counter_force(P, pulses)
    for q, exact in ((P.replace(k3=1.2 * P.k3), True), (P.replace(k2=1.2 * P.k2), False)):
        z2 = cn.harmonic_response(q, pulses, F1=F1).signals["z2"][0]
        z2_open = cn.harmonic_response(q, pulses).signals["z2"][0]
        assert bool(abs(z2) < 1e-12 * abs(z2_open)) is exact


# --- FXLMS ----------------------------------------------------------------

def radius(p, settings, model=None):
    """Largest pole modulus of the LMS recursion's equivalent loop (< 1: converges)."""
    return np.max(np.abs(fx.equivalent_loop(p, settings, model).poles()))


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
    s = fx.FXLMSSettings()
    r = [radius(P, s.replace(model_phase_deg=phi)) for phi in (0.0, 60.0, 80.0, 95.0, 120.0, -95.0)]
    assert np.all(np.array(r[:3]) < 1.0) and np.all(np.array(r[3:]) > 1.0)
    # without the velocity loop and the error high-pass, the same step diverges
    assert radius(P, s.replace(damping_gain=0.0, highpass_order=0)) > 1.0
    # a wrong plant as the model is a wrong phase: +/-20 % in k2 stays far from 90 degrees
    assert radius(P, s, P.replace(k2=0.8 * P.k2)) < 1.0


def test_step_bound_is_where_the_equivalent_loop_reaches_the_unit_circle(pulses):
    s = fx.FXLMSSettings()
    for case in ("3BM", "5BM"):
        q = parameters.TABLE_4_1[case]
        bound = fx.fxlms_step_bound(q, s)
        assert s.step < bound < 2.0             # below the averaged recursion's 2
        assert radius(q, s.replace(step=0.99 * bound)) < 1.0 < radius(q, s.replace(step=1.01 * bound))
    bound = fx.fxlms_step_bound(P, s)
    with pytest.raises(ParameterError, match="step"):     # it would diverge: refused
        fx.simulate_fxlms(P, pulses, s.replace(step=1.01 * bound, cycles=1))
    below = fx.simulate_fxlms(P, pulses, s.replace(step=0.9 * bound))
    assert below.attenuation_db("z2")[-1] > 20.0


def test_lms_recursion_equals_its_lti_equivalent(fxlms_runs):
    s, (exact, _, _, _) = fxlms_runs
    dt = fx.discrete_paths(P, s)[1].dt
    C = fx.equivalent_controller(exact.model_path, s, P.operating_frequency, dt)
    t = np.arange(exact.t.size) * dt
    u = ct.forced_response(C, t, exact.signals["error_filtered"]).outputs
    np.testing.assert_allclose(u, exact.signals["u"], atol=1e-9 * np.max(np.abs(exact.signals["u"])))


def test_velocity_loop_damps_both_modes_most_near_the_default_gain():
    def least_damping(g):
        return np.min(ct.damp(fx.damped_plant(P, g), doprint=False)[1])

    g0 = fx.FXLMSSettings().damping_gain
    assert least_damping(0.0) < 1e-3             # the bare model's in-phase mode
    best = least_damping(g0)
    assert all(least_damping(g) < best for g in (g0 / 2, g0 - 1.0, g0 + 1.0, 2 * g0))


# --- feedback designs --------------------------------------------------------

@pytest.fixture(scope="module")
def designs():
    return (fb.lqr_design(P), fb.lqr_design(P, fb.CancellationLQRWeights(internal_model_scale=1e-6)),
            fb.hinf_design(P))


def test_lqr_gains_satisfy_the_riccati_equation(designs):
    for d in designs[:2]:
        assert lti.riccati_residual(d.A, d.B, d.Q, d.R, d.S) < 1e-9
        assert np.linalg.norm(d.K - np.linalg.solve(d.R, d.B.T @ d.S)) < 1e-12 * np.linalg.norm(d.K)
        np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(d.A - d.B @ d.K)),
                                   np.sort_complex(d.poles), rtol=1e-8)
        assert np.all(d.poles.real < 0)
        # Kalman's return-difference inequality |1 + L(jw)| >= 1
        L = fr.frequency_response(d.loop(), fr.log_grid(1e-2, 1e4, 100))[0, 0]
        assert np.min(np.abs(1 + L)) > 1 - 1e-8


def test_lqr_closed_loop_is_the_interconnection_of_plant_and_gain(designs):
    d = designs[0]
    assert np.allclose(np.sort_complex(d.closed_loop().poles()), np.sort_complex(d.poles))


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
    H = fr.frequency_response(cl, fr.log_grid(1e-2, 1e4, 200))
    sigma = np.linalg.svd(np.moveaxis(H, -1, 0), compute_uv=False)[:, 0]
    assert np.max(sigma) <= h.gamma * (1 + 1e-6)
    # the physical loop is stable on the nominal and on every +/-20 % plant
    assert np.max(np.linalg.eigvals(h.closed_loop().A).real) < 0
    for field in ("k1", "k2", "k3", "c"):
        assert np.all(fb.closed_loop_sensitivity(h, field, [0.8, 1.2])[1] < 0)


def test_closed_loop_sensitivity_equals_rebuilt_perturbed_loops(designs):
    w = [P.operating_frequency]
    factors = np.array([0.8, 1.0, 1.2])
    for d in (designs[0], designs[2]):
        for field in ("k1", "k2", "k3", "c"):
            att, pole = fb.closed_loop_sensitivity(d, field, factors)
            for f, a, re in zip(factors, att, pole):
                q = P.replace(**{field: getattr(P, field) * f})
                cl = d.closed_loop(q)
                ref = fr.db_ratio(fr.frequency_response(cn.avc_plant(q), w, "z2", "F2")[0],
                                  fr.frequency_response(cl, w, "z2", "F2")[0])
                assert a == pytest.approx(ref, abs=1e-8)
                assert re == pytest.approx(np.max(cl.poles().real), rel=1e-8, abs=1e-12)


def test_counter_forces_are_sized_by_their_inertial_actuators(pulses, sinusoid):
    op = cn.operating_point(P, pulses)
    assert op["cancel_z2"].peak("F1") == pytest.approx(op["cancel_z2"].amplitude("F1"), rel=1e-3)
    # the collocated counter-force over every harmonic is the pulse train itself
    assert op["collocated_all"].peak("Fc") == pytest.approx(P.F2, rel=1e-2)
    none = actuator.strategy_sizing(op["none"])
    assert none.stroke == 0.0 and none.feasible
    lm = actuator.strategy_sizing(op["cancel_z2"])
    assert not lm.feasible and "stroke" in lm.exceeded
    # the block is still under the collocated force: the forcer travels F/(m_f w^2)
    sized = actuator.strategy_sizing(cn.operating_point(P, sinusoid)["collocated"])
    m_f = actuator.InertialActuator().forcer_mass
    assert sized.stroke == pytest.approx(P.F2 / (m_f * sinusoid.omega ** 2), rel=1e-6)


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


# --- bad input at the boundary -------------------------------------------------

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
    (lambda: fb.lqr_design(P, omega=0.0), "omega"),
    (lambda: cn.cancelling_counter_force(P, impact.impact_profile(P), target="z1"), "target"),
    (lambda: cn.cancelling_counter_force(P, impact.impact_profile(P), orders=(99,)), "orders"),
    (lambda: cn.harmonic_response(P, impact.impact_profile(P), F1=[1.0]), "F1"),
    (lambda: actuator.InertialActuator(forcer_mass=0.0), "forcer_mass"),
    (lambda: actuator.InertialActuator(stroke_limit=-0.1), "stroke_limit"),
    (lambda: actuator.size_actuator([1.0, 2.0], [0.0], [1], 1.0), "body_displacement"),
])
def test_bad_input_raises_parameter_error_naming_the_field(make, field):
    with pytest.raises(ParameterError, match=field):
        make()
