"""Bad input is refused by every public function of lg_avc, with a message naming the
function, the argument and the valid range, before anything is computed.

Three layers:

* ``CASES``: real calls with the bad values a user types (a zero frequency, a
  grid starting at 0, a fractional harmonic order, an unknown name, an
  extreme magnitude, a step beyond the FXLMS stability bound, ...), each with
  the error type and the ``<function>.<argument>`` the message must name;
* every public function, class and method is accounted for: it declares a
  rule for every argument (``lg_avc.core.validation.checked``), or is a
  parameter table (every field has a rule), a record the package returns, a
  part of the validation mechanism itself, or one of the two functions of
  the lowest layer (``lg_avc.assumptions``, which imports nothing of lg_avc);
* every checked function is called with an object no rule accepts in every
  argument it requires, and must refuse the first checked one by name.
"""

from __future__ import annotations

import dataclasses
import importlib
import inspect
import pkgutil

import numpy as np
import pytest

from lg_avc.core import avc
from lg_avc.core import frequency as fr
from lg_avc.core import logspace
from lg_avc.core import lti
from lg_avc.core import modal
from lg_avc.core import parameters
from lg_avc.core import resolved as rs
from lg_avc.studies import actuator
from lg_avc.studies import cancellation as cn
from lg_avc.studies import feedback as fb
from lg_avc.studies import fxlms as fx
from lg_avc.studies import impact
from lg_avc.presentation import style as lp
from lg_avc.presentation import tables as tb
from lg_avc.audit import consequences as cq
from lg_avc.audit import case_cells as acs
from lg_avc.audit import claims
from lg_avc.audit.errata import erratum
from lg_avc.audit.hypotheses import hypothesis
from lg_avc.audit import reproducers as rp
from lg_avc.audit import symbolic as sy
from lg_avc.core.validation import ParameterError, ParameterSet, UnknownNameError
from lg_avc.presentation import catalog
from lg_avc.presentation import explorer_models as em
from lg_avc.presentation import explorers as ex
from lg_avc.presentation.catalog import render
from lg_avc.presentation.style import has_unit, lint_figure
from lg_avc.presentation.catalog import readme_with_findings
from lg_avc.presentation.tables import ledger_table, status_table, strength_table
from lg_avc.studies import case_study as cs
from lg_avc.studies import absorber as ab
from lg_avc.studies import design as ds
from lg_avc.studies import transients as trn
from lg_avc.studies import methodology as lm
from lg_avc.studies import quarter_car as qc
from lg_avc.studies import road as roads

# Modules whose names the package also uses for functions (lg_avc.audit.ledger, ...).
audit_ledger = importlib.import_module("lg_avc.audit.ledger")
audit_printed = importlib.import_module("lg_avc.audit.printed")
audit_evidence = importlib.import_module("lg_avc.audit.ledger")
printed_forms = importlib.import_module("lg_avc.audit.printed_forms")

P = parameters.TABLE_4_1["3BM"]
W = fr.log_grid(1.0, 10.0, 20)
SS = avc.avc_state_space("3BM")
PROFILE = impact.impact_profile("3BM")
UNDAMPED = cn.avc_plant(P.replace(c=0.0))


def _periodic(plant=None, orders=(1,), **kw):
    plant = cn.avc_plant("3BM") if plant is None else plant
    phasors = {name: np.ones(len(np.atleast_1d(orders))) for name in plant.input_labels}
    return cn.simulate_periodic(plant, PROFILE.omega, orders, phasors, **kw)


def _figure():
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    ax.plot([1, 2], [1, 2])
    return fig


#: (call, error type, "<function>.<argument>" the message names). Grouped by the module of
#: the function; the first group lists the failures users met, in the order they met them.
CASES = [
    # --- what users met
    (lambda: cn.tracking_tolerance(20.0, omega=0), ParameterError, "tracking_tolerance.omega"),
    (lambda: fb.lqr_design("3BM", omega=0), ParameterError, "lqr_design.omega"),
    (lambda: fb.CancellationLQRWeights(internal_model_orders=1.5), ParameterError,
     "CancellationLQRWeights.internal_model_orders"),
    (lambda: fb.CancellationLQRWeights(internal_model_orders=0), ParameterError,
     "CancellationLQRWeights.internal_model_orders"),
    (lambda: qc.closed_loop_46("H2"), ParameterError, "closed_loop_46.design"),
    (lambda: fr.log_grid("1", 100), ParameterError, "log_grid.w_min"),
    (lambda: rs.sampled_extremum([], []), ParameterError, "sampled_extremum.omega"),
    (lambda: rs.peak_search(SS[1, 1], (1.0, 10.0), max_iter=0), ParameterError,
     "peak_search.max_iter"),
    (lambda: _periodic(orders=[1.7]), ParameterError, "simulate_periodic.orders"),
    (lambda: _periodic(UNDAMPED), ParameterError, "simulate_periodic.plant"),
    (lambda: rs.sampled_extremum([0.0, 1.0, 2.0], [1.0, 2.0, 1.0]), ParameterError,
     "sampled_extremum.omega"),
    (lambda: roads.resonance_band(qc.passive_44(), "travel", omega=[0.0, 1.0, 10.0]), ParameterError,
     "resonance_band.omega"),
    (lambda: roads.highest_peak(qc.passive_46(), "travel", omega=np.linspace(0.0, 100.0, 50)),
     ParameterError, "highest_peak.omega"),
    (lambda: roads.road_frequency_response(qc.passive_44(), [0.0, 1.0], "travel"), ParameterError,
     "road_frequency_response.omega"),
    (lambda: fx.simulate_fxlms("3BM", PROFILE, fx.FXLMSSettings(step=0.8)), ParameterError,
     "simulate_fxlms.settings"),
    (lambda: fx.simulate_fxlms_batch([("3BM", None, 0.0, 1.0)], PROFILE,
                                     fx.FXLMSSettings(step=1.5)), ParameterError,
     "simulate_fxlms_batch.settings"),
    (lambda: P.replace(M1=1e-320), ParameterError, "AVCParameters.M1"),
    (lambda: P.replace(k3=1e200), ParameterError, "AVCParameters.k3"),
    (lambda: P.replace(F2=1e200), ParameterError, "AVCParameters.F2"),
    (lambda: P.replace(c=1e12), ParameterError, "AVCParameters.(M1, M2, k1, k2, k3, c, c3)"),
    (lambda: P.replace(M1=1e-9), ParameterError, "AVCParameters.(M1, M2, k1, k2, k3, c, c3)"),
    (lambda: P.replace(c3=1e12), ParameterError, "AVCParameters.(M1, M2, k1, k2, k3, c, c3)"),
    (lambda: qc.TABLE_5_1.replace(ms=1e-320), ParameterError, "SmartSuspensionParameters.ms"),
    (lambda: P.replace(M3=1.0), ParameterError, "AVCParameters.replace.M3"),
    # --- the explorers
    (lambda: em.AVC_MODEL.evaluate(M3=1.0), ParameterError, "no control 'M3'"),
    (lambda: em.AVC_MODEL.evaluate(case="4BM"), ParameterError, "avc.case"),
    (lambda: em.cancellation_state("4BM", 0.22, "none", 0.0, 0.0), ParameterError,
     "cancellation_state.case"),
    (lambda: em.cancellation_state("3BM", 0.22, "cancel_all", 0.0, 0.0), ParameterError,
     "cancellation_state.strategy"),
    (lambda: em.design_state("3BM", 0.0, 0.05, 1.0, 0.02, 0.05), ParameterError,
     "design_state.mount_frequency_hz"),
    (lambda: em.design_state("3BM", 3.0, 0.05, 1.0, 0.02, 1.0), ParameterError,
     "design_state.drift"),
    (lambda: ex.Renderer("avc"), ParameterError, "Renderer.spec"),
    (lambda: em.cancellation_state("3BM", 0.0, "thesis", 0.0, 0.0), ParameterError,
     "cancellation_state.cycle_time"),
    (lambda: em.cancellation_state("3BM", 0.22, "thesis", -1.5, 0.0), ParameterError,
     "cancellation_state.amplitude_error"),
    (lambda: em.design_state("4BM", 3.0, 0.05, 1.0, 0.02, 0.05), UnknownNameError,
     "design_state.case"),
    (lambda: em.design_state("3BM", 3.0, 0.05, 0.0, 0.02, 0.05), ParameterError,
     "design_state.tuning"),
    (lambda: em.avc_state("3BM"), ParameterError, "avc_state.p"),
    (lambda: ex.Slider("M1", "M1 (kg)", 50.0, 0.0, 0.1), ParameterError, "Slider.hi"),
    (lambda: ex.Choice("case", "case", ("3BM", "5BM")), ParameterError, "Choice.options"),
    (lambda: em.AVC_MODEL.replace(figsize=(8.0, 0.0)), ParameterError, "ExplorerSpec.figsize"),
    (lambda: ex.Explorer(em.AVC_MODEL).select("M1", "3BM"), ParameterError,
     "Explorer.select.name"),
    (lambda: ex.ExplorerView(em.AVC_MODEL, "avc explorer"), ParameterError,
     "ExplorerView.figure"),
    # --- core
    (lambda: avc.avc_state_space("3bm"), UnknownNameError, "avc_state_space.p"),
    (lambda: avc.avc_state_space("3BM", input_scaling="volts"), ParameterError,
     "avc_state_space.input_scaling"),
    (lambda: avc.avc_state_space("3BM", damping=np.eye(3)), ParameterError,
     "avc_state_space.damping"),
    (lambda: parameters.get_case(3), ParameterError, "get_case.case"),
    (lambda: modal.modal_state_space("3BM", zeta=-0.01), ParameterError, "modal_state_space.zeta"),
    (lambda: modal.modal_state_space("3BM", zeta=[0.1, 0.2, 0.3]), ParameterError,
     "modal_state_space.zeta"),
    (lambda: fr.frequency_response(SS, -1.0), ParameterError, "frequency_response.omega"),
    (lambda: fr.frequency_response(SS, W, "z3"), UnknownNameError, "frequency_response.output"),
    (lambda: rs.antiresonance_frequencies(SS, "z1", "F9"), UnknownNameError,
     "antiresonance_frequencies.input"),
    (lambda: rs.peak_search(SS, (10.0, 1.0), output="z2", input="F2"), ParameterError,
     "peak_search.band"),
    (lambda: rs.sampled_extremum(W, W[:-1]), ParameterError, "sampled_extremum.H"),
    (lambda: rs.sampled_extremum(W, W, band=(20.0, 30.0)), ParameterError,
     "sampled_extremum.band"),
    (lambda: fr.log_grid(1.0, 1e9, 10 ** 7), ParameterError, "log_grid.points_per_decade"),
    (lambda: fr.log_grid(10.0, 1.0), ParameterError, "log_grid.w_max"),
    (lambda: avc.damping_sweep("3BM", [-1.0]), ParameterError, "damping_sweep.c_values"),
    (lambda: avc.poles_over_damping("3BM", [1e9]), ParameterError, "poles_over_damping.c_values"),
    (lambda: logspace.fit_logspace([]), ParameterError, "fit_logspace.frequencies"),
    (lambda: logspace.LogspaceGrid(0, 0, 5), ParameterError, "LogspaceGrid.b"),
    (lambda: lti.mechanical_state_space(np.eye(2), np.eye(2), np.eye(3), np.eye(2), inputs=["a", "b"],
                                       outputs=["x", "y"], states=["1", "2", "3", "4"], name="m"),
     ParameterError, "mechanical_state_space.K"),
    (lambda: lti.riccati_residual(np.eye(2), np.ones((2, 1)), np.eye(3), np.eye(1), np.eye(2)),
     ParameterError, "riccati_residual.Q"),
    (lambda: fr.round_significant(1.0, digits=0), ParameterError, "round_significant.digits"),
    (lambda: fr.significant_half_unit(0.0), ParameterError, "significant_half_unit.x"),
    (lambda: modal.complex_mode_motion(modal.complex_modes(SS), 9, W), ParameterError,
     "complex_mode_motion.mode"),
    (lambda: modal.free_response(SS, [0.0, 1.0], W), ParameterError, "free_response.x0"),
    (lambda: parameters.ParameterTable(3, {}), ParameterError, "ParameterTable.name"),
    (lambda: logspace.LogspaceGrid(0, 2, 200).contains_points_of((0, 2, 200)), ParameterError,
     "LogspaceGrid.contains_points_of.other"),
    # --- core: resolved responses
    (lambda: rs.resolved_response(SS, 0.0, 10.0, "z2", "F2"), ParameterError,
     "resolved_response.w_min"),
    (lambda: rs.resolved_response(SS, 10.0, 1.0, "z2", "F2"), ParameterError,
     "resolved_response.w_max"),
    (lambda: rs.resolved_response(SS, 1.0, 10.0, "z3", "F2"), UnknownNameError,
     "resolved_response.output"),
    (lambda: rs.sampled_response(SS, [1.0, 0.5], "logspace(0, 2, 200)", "z2", "F2"),
     ParameterError, "sampled_response.omega"),
    (lambda: rs.resolved_matrix(SS, 1.0, float("inf")), ParameterError, "resolved_matrix.w_max"),
    (lambda: rs.resolving_grid(SS.poles(), 1.0, 10.0, points_per_decade=2.5), ParameterError,
     "resolving_grid.points_per_decade"),
    (lambda: rs.refine_extrema(np.abs, [1.0], [2.0], "peak"), ParameterError,
     "refine_extrema.kind"),
    (lambda: rs.refine_gains([1.0, 0.5], lambda g: g[:, None], 0.1), ParameterError,
     "refine_gains.gains"),
    (lambda: rs.resolved_response(SS, 1.0, 10.0, "z2", "F2").scaled(0.0), ParameterError,
     "ResolvedResponse.scaled.frequency"),
    (lambda: rs.resolved_response(SS, 1.0, 10.0, "z2", "F2").scaled(gain=0.0), ParameterError,
     "ResolvedResponse.scaled.gain"),
    # --- studies: cancellation
    (lambda: impact.impact_profile(P.replace(cycle_time=None)), ParameterError, "impact_profile.p"),
    (lambda: impact.harmonic_signal([1.0, 2.0], [1], 1.0, W), ParameterError,
     "harmonic_signal.phasors"),
    (lambda: impact.harmonic_content(np.ones(10), [1], 4), ParameterError, "harmonic_content.samples"),
    (lambda: cn.cancelling_counter_force("3BM", PROFILE, orders=[20]), ParameterError,
     "cancelling_counter_force.orders"),
    (lambda: cn.cancelling_counter_force("3BM", PROFILE, orders="most"), ParameterError,
     "cancelling_counter_force.orders"),
    (lambda: cn.cancelling_counter_force("3BM", PROFILE, target="z1"), UnknownNameError,
     "cancelling_counter_force.target"),
    (lambda: cn.harmonic_response("3BM", PROFILE, F1=[1.0]), ParameterError, "harmonic_response.F1"),
    (lambda: cn.operating_point("3BM", "profile"), ParameterError, "operating_point.profile"),
    (lambda: cn.harmonic_response("3BM", PROFILE).amplitude("zz"), UnknownNameError,
     "HarmonicResponse.amplitude.name"),
    (lambda: cn.harmonic_response("3BM", PROFILE).amplitude("z2", order=99), ParameterError,
     "HarmonicResponse.amplitude.order"),
    (lambda: cn.perturbed_parameters("3BM", fraction=1.5), ParameterError,
     "perturbed_parameters.fraction"),
    (lambda: cn.perturbed_parameters("3BM", fields=["M1"]), UnknownNameError,
     "perturbed_parameters.fields"),
    (lambda: cn.affine_family(3, "3BM", "k1"), ParameterError, "affine_family.builder"),
    (lambda: cn.feedforward_model_error("3BM", PROFILE, "k1", [0.0]), ParameterError,
     "feedforward_model_error.factors"),
    (lambda: cn.tracking_residual_db([0.1, 0.2], [1.0, 2.0, 3.0]), ParameterError,
     "tracking_residual_db.phase_error_deg"),
    (lambda: cn.transmitted_force("3BM", [1.0, 2.0], [1.0]), ParameterError, "transmitted_force.z2"),
    (lambda: fx.damped_plant("3BM", -1.0), ParameterError, "damped_plant.damping_gain"),
    (lambda: fx.FXLMSSettings(orders=(1, 40)), ParameterError, "FXLMSSettings.samples_per_cycle"),
    (lambda: fx.fxlms_step_bound("3BM", 3), ParameterError, "fxlms_step_bound.settings"),
    (lambda: fx.simulate_fxlms_batch([("3BM", None, 0.0, -1.0)], PROFILE), ParameterError,
     "simulate_fxlms_batch.runs"),
    (lambda: fx.simulate_fxlms("3BM", impact.impact_profile("5BM")), ParameterError,
     "simulate_fxlms.profile"),
    (lambda: fx.loop_radius_over_phase("3BM", [float("nan")]), ParameterError,
     "loop_radius_over_phase.phases_deg"),
    (lambda: fx.velocity_loop_damping("3BM", [-1.0]), ParameterError, "velocity_loop_damping.gains"),
    (lambda: fx.error_filter(fx.FXLMSSettings(), 28.6, 1.0), ParameterError, "error_filter.dt"),
    (lambda: fb.hinf_design("3BM", omega=-1.0), ParameterError, "hinf_design.omega"),
    (lambda: fb.hinf_design("3BM", weights=fb.CancellationLQRWeights()), ParameterError,
     "hinf_design.weights"),
    (lambda: fb.lqr_residuals(None), ParameterError, "lqr_residuals.design"),
    (lambda: fb.loop_margins(3), ParameterError, "loop_margins.loop"),
    (lambda: fb.closed_loop_robustness("lqr"), ParameterError, "closed_loop_robustness.design"),
    (lambda: fb.compare_strategies("3BM", PROFILE, fraction=0.0), ParameterError,
     "compare_strategies.fraction"),
    (lambda: cn.closed_loop_harmonic_response(cn.avc_plant("3BM"), PROFILE), ParameterError,
     "closed_loop_harmonic_response.closed_loop"),
    (lambda: fb.frequency_log_grid(0.0), ParameterError, "frequency_log_grid.w_min"),
    (lambda: actuator.forcer_mass(M1=0.0), ParameterError, "forcer_mass.M1"),
    (lambda: actuator.size_actuator([1.0], [0.0], [1], 0.0), ParameterError, "size_actuator.omega"),
    (lambda: actuator.size_actuator([1.0, 2.0], [0.0], [1], 1.0), ParameterError,
     "size_actuator.body_displacement"),
    (lambda: actuator.InertialActuator(stroke_limit=0.0), ParameterError, "InertialActuator.stroke_limit"),
    (lambda: actuator.strategy_sizing({"F1": [1.0]}), ParameterError, "strategy_sizing.response"),
    (lambda: fx.error_path(fx.secondary_path("3BM", fx.FXLMSSettings()), None, "z2"),
     ParameterError, "error_path.Fe"),
    # --- studies: design
    (lambda: ab.two_mass_response(**{**ab.model_arrays("3BM"), "M1": 0.0}, omega=1.0),
     ParameterError, "two_mass_response.M1"),
    (lambda: ab.two_mass_poles(**{**ab.model_arrays("3BM"), "c": -1.0}), ParameterError,
     "two_mass_poles.c"),
    (lambda: ab.tuned_absorber("3BM", tuning=0.0), ParameterError, "tuned_absorber.tuning"),
    (lambda: ab.Absorber(10.0, 0.0), ParameterError, "Absorber.stiffness"),
    (lambda: ab.den_hartog(0), ParameterError, "den_hartog.mass_ratio"),
    (lambda: ab.absorber_response("3BM", ab.den_hartog(0.1), 1.0), ParameterError,
     "absorber_response.absorber"),
    (lambda: ab.band_optimal_absorber("3BM", [0.0, 30.0]), ParameterError,
     "band_optimal_absorber.band"),
    (lambda: ab.band_edges(W, W, 20.0, 0.0), ParameterError, "band_edges.center"),
    (lambda: ab.with_mount("3BM", frequency=-1.0), ParameterError, "with_mount.frequency"),
    (lambda: ab.with_mount("3BM", damping_ratio=-0.05), ParameterError,
     "with_mount.damping_ratio"),
    (lambda: ab.mount_sweep("3BM", [0.0, 1.0], [0.0]), ParameterError, "mount_sweep.frequencies"),
    (lambda: ab.holding_ranges([1.0, 2.0], [True]), ParameterError, "holding_ranges.ok"),
    (lambda: ds.DesignTarget(drift=1.0), ParameterError, "DesignTarget.drift"),
    (lambda: ds.design_chart("3BM", 1.0, [0.22], [2.0], target="20 dB"), ParameterError,
     "design_chart.target"),
    (lambda: ds.strategy_summary("3BM", 0.0), ParameterError,
     "strategy_summary.fundamental_per_omega2"),
    (lambda: ab.fair_case("4BM", 5.0, 0.013), UnknownNameError, "fair_case.case"),
    (lambda: trn.pulse_travel(PROFILE, 0.0), ParameterError, "pulse_travel.pra_mass"),
    (lambda: trn.width_sweep(PROFILE, 5.0, 0.013, [0.1, 0.6]), ParameterError, "width_sweep.widths"),
    (lambda: trn.DriftScenario(amplitude=1.5), ParameterError, "DriftScenario.amplitude"),
    (lambda: trn.drifting_speed(trn.DriftScenario(), 28.6, [1.0, 0.5]), ParameterError,
     "drifting_speed.t"),
    (lambda: trn.cycle_rms(np.ones(10), 0), ParameterError, "cycle_rms.samples_per_cycle"),
    (lambda: trn.simulate_linear(cn.avc_plant("3BM"), [0.0, 1.0, 3.0], np.zeros((2, 3))),
     ParameterError, "simulate_linear.t"),
    (lambda: trn.misfire_force(PROFILE, W, 1.5), ParameterError, "misfire_force.cycle"),
    (lambda: trn.misfire_force(PROFILE, W, 1, half=2), ParameterError, "misfire_force.half"),
    (lambda: trn.speed_ramp(W, 10.0, 20.0, 0.0, 0.0), ParameterError, "speed_ramp.t_ramp"),
    (lambda: ds.improves(float("nan"), 1.0), ParameterError, "improves.z2_reduction_db"),
    (lambda: ds.harmonic_ratio(cn.harmonic_response("3BM", PROFILE), "z3"), UnknownNameError,
     "harmonic_ratio.name"),
    # --- studies: case study, methodology
    (lambda: cs.case_response("3BM", input_scaling="volts"), UnknownNameError,
     "case_response.input_scaling"),
    (lambda: cs.rank_driven_forces(cases=["4BM"]), ParameterError, "rank_driven_forces.cases"),
    (lambda: cs.time_scaled_response("3BM", [-1.0]), ParameterError, "time_scaled_response.nu"),
    (lambda: cs.resolved_time_scaled_response("3BM", 2.0, 1.0), ParameterError,
     "resolved_time_scaled_response.nu_max"),
    (lambda: lm.resolved_cycle_rate_response(P.replace(cycle_time=None), 0.1, 5.0),
     ParameterError, "resolved_cycle_rate_response.case"),
    (lambda: lm.resolved_cycle_rate_response("3BM", 0.0, 5.0), ParameterError,
     "resolved_cycle_rate_response.ratio_min"),
    (lambda: cs.feature_bands(SS[1, 1], "6.3"), UnknownNameError, "feature_bands.table"),
    (lambda: cs.feature_bands(avc.before_avc_state_space("3BM"), "6.2"), ParameterError,
     "feature_bands.sys"),
    (lambda: cs.sampled_feature(SS[1, 1], "6.2", "lg_pole", [100.0, 200.0]), ParameterError,
     "sampled_feature.omega"),
    (lambda: cs.before_avc_modal_state_space("3BM", zeta=-1.0), ParameterError,
     "before_avc_modal_state_space.zeta"),
    (lambda: lm.air_spring_force(1.0), ParameterError, "air_spring_force.x"),
    (lambda: lm.air_spring_secant_stiffness(0.04), ParameterError,
     "air_spring_secant_stiffness.x_inner"),
    (lambda: lm.turnaround_distance(lm.OperatingStroke(pra_travel=0.1)), ParameterError,
     "turnaround_distance.stroke"),
    (lambda: lm.rule_damping_rate(-1.0, 25.0), ParameterError, "rule_damping_rate.k2"),
    (lambda: lm.table_4_1_rule(0.0), ParameterError, "table_4_1_rule.cycle_time"),
    (lambda: lm.pra_mass(M2=0.0), ParameterError, "pra_mass.M2"),
    (lambda: lm.frequency_picture("4BM"), UnknownNameError, "frequency_picture.case"),
    (lambda: lm.cycle_rate_response("3BM", np.array([-1.0, 1.0])), ParameterError,
     "cycle_rate_response.ratio"),
    (lambda: lm.rule_parameters(P.replace(cycle_time=None)), ParameterError, "rule_parameters.case"),
    # --- studies: quarter car
    (lambda: roads.claim_band("[45]"), UnknownNameError, "claim_band.model"),
    (lambda: roads.claim_band("[44] passive", mx=1.0), ParameterError,
     "SmartSuspensionParameters.replace.mx"),
    (lambda: roads.settling_ratio_44({"ms": 240.0}, {"road": "velocity"}), ParameterError,
     "settling_ratio_44.numerator"),
    (lambda: roads.step_range_45(design="F"), UnknownNameError, "step_range_45.design"),
    (lambda: qc.plant_44(qc.TABLE_5_3), ParameterError, "plant_44.p"),
    (lambda: qc.sweep_44(qc.TABLE_5_1, [-1.0], [0.0]), ParameterError, "sweep_44.damping"),
    (lambda: qc.lqr_design_45("F"), UnknownNameError, "lqr_design_45.weights"),
    (lambda: qc.closed_loop_45(3), ParameterError, "closed_loop_45.design"),
    (lambda: roads.road_step_response(qc.passive_45(), np.linspace(0.0, 1.0, 11), "travel",
                                   "velocity"), ParameterError, "road_step_response.road"),
    (lambda: roads.road_step_response(qc.passive_45(), [1.0, 0.5], "travel", "displacement"),
     ParameterError, "road_step_response.t"),
    (lambda: roads.channel_response(qc.passive_44(), W, "zs", "zr_dot"), UnknownNameError,
     "channel_response.output"),
    (lambda: roads.steady_state(qc.passive_44(), "F"), UnknownNameError, "steady_state.input_"),
    (lambda: roads.decade_band([-1.0]), ParameterError, "decade_band.frequencies"),
    (lambda: qc.body_wheel_modes(3), ParameterError, "body_wheel_modes.p"),
    (lambda: qc.gain_block([[1.0]], [], ["y"], "g"), ParameterError, "gain_block.inputs"),
    (lambda: qc.suspension_44("active"), UnknownNameError, "suspension_44.kind"),
    (lambda: roads.road_channel(qc.passive_44(), "travel", "speed"), UnknownNameError,
     "road_channel.road"),
    (lambda: roads.resolved_road_response(qc.passive_44(), 100.0, 1.0, "travel"), ParameterError,
     "resolved_road_response.w_max"),
    (lambda: roads.formulations_45(coordinates=("absolute", "relative")), UnknownNameError,
     "formulations_45.coordinates"),
    (lambda: qc.lqr_design_45("C", coordinates="relative"), UnknownNameError,
     "lqr_design_45.coordinates"),
    # --- audit
    (lambda: acs.feature_values("6.3", "3BM", "pole"), UnknownNameError, "feature_values.table"),
    (lambda: acs.feature_values("6.2", "4BM", "lg_pole"), UnknownNameError, "feature_values.case"),
    (lambda: acs.parse_cell_key("table_6_1"), ParameterError, "parse_cell_key.key"),
    (lambda: acs.compare_cell("table_6_1.3bm.pole_frequency"), ParameterError, "compare_cell.pv"),
    (lambda: erratum("no-such-erratum"), UnknownNameError, "erratum.id"),
    (lambda: audit_printed.printed_value("table_9_9.3bm.k1"), UnknownNameError, "printed_value.key"),
    (lambda: audit_ledger.ledger(registry={}), UnknownNameError, "ledger.registry"),
    (lambda: audit_ledger.status_counts([], by="colour"), UnknownNameError, "status_counts.by"),
    (lambda: cq.rhp_pole_count([0.0, 1.0]), ParameterError, "rhp_pole_count.coefficients"),
    (lambda: cq.eq_4_40_state_eigenvalues(m=-1.0), ParameterError, "eq_4_40_state_eigenvalues.m"),
    (lambda: cq.mode_poles([1.0, 2.0, 3.0]), ParameterError, "mode_poles.poles"),
    (lambda: printed_forms.derived_numerator(2, 0), ParameterError, "derived_numerator.i"),
    (lambda: printed_forms.rule_value("4BM", "k1"), UnknownNameError, "rule_value.case"),
    (lambda: sy.derived_matrices("[47]"), UnknownNameError, "derived_matrices.model"),
    (lambda: sy.printed_state_space("[46]"), ParameterError, "printed_state_space.model"),
    (lambda: claims.Claim("k", "Chapter IX", "t", lambda: None), UnknownNameError,
     "Claim.location"),
    (lambda: claims.Evidence("q", float("nan"), "", "c", True, "", "w"), ParameterError,
     "Evidence.value"),
    (lambda: claims.Evidence("q", 1.0, "", "c", "yes", "", "w"), ParameterError,
     "Evidence.holds"),
    (lambda: claims.verdict("holds"), ParameterError, "verdict.evidence"),
    (lambda: claims.design_summary("4BM"), UnknownNameError, "design_summary.case"),
    (lambda: claims.recomputed("cases", float("nan"), "06"), ParameterError,
     "recomputed.value"),
    (lambda: claims.claims_csv(["holds"]), ParameterError, "claims_csv.verdicts"),
    (lambda: hypothesis("no such"), UnknownNameError, "hypothesis.hypothesis_id"),
    (lambda: audit_evidence.classify_strength("guessed", 1, 0, 1, 0), UnknownNameError,
     "classify_strength.how_found"),
    (lambda: audit_evidence.classify_strength("selected by fitting", 1, 0, 1, 0, chance=-1.0),
     ParameterError, "classify_strength.chance"),
    (lambda: audit_evidence.category_counts([], by="colour"), UnknownNameError,
     "category_counts.by"),
    (lambda: audit_ledger.ledger(known=3), ParameterError, "ledger.known"),
    (lambda: rp.resonance_peak_frequencies(["[47] passive"]),
     UnknownNameError, "resonance_peak_frequencies.models"),
    (lambda: rp.continuous_phase_deg(SS[1, 1], [-1.0]), ParameterError,
     "continuous_phase_deg.omega"),
    # --- presentation
    (lambda: lp.save_figure(_figure(), "Figure 1"), ParameterError, "save_figure.name"),
    (lambda: lp.save_figure("figure", "ext0_01_test"), ParameterError, "save_figure.fig"),
    (lambda: lp.case_style("4BM"), UnknownNameError, "case_style.case"),
    (lambda: lp.bode_axes(figsize=(0.0, 5.0)), ParameterError, "bode_axes.figsize"),
    (lambda: tb.Table(["a"], [[1, 2]]), ParameterError, "Table.rows"),
    (lambda: tb.Table(["a", "b"], [[1, 2]], formats=["s"]), ParameterError, "Table.formats"),
    (lambda: tb.choices_table("10_nothing"), UnknownNameError, "choices_table.notebook"),
    (lambda: tb.format_value(1.0, spec=3), ParameterError, "format_value.spec"),
    (lambda: lp.project_root(start=3), ParameterError, "project_root.start"),
    (lambda: ledger_table(3), ParameterError, "ledger_table.rows"),
    (lambda: status_table([], by="colour"), UnknownNameError, "status_table.by"),
    (lambda: catalog.readme_with_results("no markers here"), ParameterError,
     "readme_with_results.text"),
    (lambda: catalog.results_markdown([], thumbnail_width=0), ParameterError,
     "results_markdown.thumbnail_width"),
    (lambda: render(3), ParameterError, "render.read"),
    (lambda: lint_figure(3), ParameterError, "lint_figure.fig"),
    (lambda: lp.plot_magnitude(_figure().axes[0], np.ones(3)), ParameterError,
     "plot_magnitude.response"),
    (lambda: lp.plot_bode(_figure().axes[0], W), ParameterError, "plot_bode.H"),
    (lambda: lp.plot_with_jumps(_figure().axes[0], W, -W), ParameterError, "plot_with_jumps.y"),
    (lambda: lp.exact_peak_handle("not a colour"), ParameterError, "exact_peak_handle.color"),
    (lambda: lp.transfer_matrix_axes("gain"), UnknownNameError, "transfer_matrix_axes.quantity"),
    (lambda: has_unit(None), ParameterError, "has_unit.label"),
    (lambda: readme_with_findings("no markers here"), ParameterError, "readme_with_findings.text"),
    (lambda: strength_table([], [], by="colour"), UnknownNameError, "strength_table.by"),
    # --- the lowest layer (imports nothing of lg_avc: plain KeyError and TypeError)
    (lambda: la_assumptions().assumption("no-such-choice"), KeyError, "assumption.key"),
    (lambda: la_assumptions().for_notebook(3), TypeError, "for_notebook.notebook"),
]


def la_assumptions():
    from lg_avc import assumptions

    return assumptions


def _label(case) -> str:
    return case[2]


@pytest.mark.parametrize("call, error, names", CASES, ids=[_label(c) for c in CASES])
def test_a_bad_argument_is_refused_naming_it(call, error, names):
    import matplotlib.pyplot as plt

    try:
        with pytest.raises(error) as caught:
            call()
    finally:
        plt.close("all")   # a figure drawn for a refused save_figure
    message = str(caught.value)
    assert names in message, message
    assert "must be" in message, message


# --- values that are valid keep working ------------------------------------------------

def test_numpy_numbers_and_single_orders_are_accepted():
    t = np.linspace(0.0, 2.0, 201)
    sys = qc.passive_45()
    np.testing.assert_allclose(
        roads.road_step_response(sys, t, "travel", "displacement", np.int64(2)).y,
        2.0 * roads.road_step_response(sys, t, "travel", "displacement", 1.0).y)
    assert fb.CancellationLQRWeights(internal_model_orders=1).internal_model_orders == (1,)
    assert fx.FXLMSSettings(orders=1).orders == (1,)
    assert fx.FXLMSSettings(orders=np.int64(1)).orders == (1,)
    assert fr.log_grid(np.float32(1.0), 10, np.int64(5)).size == 6


def test_a_vanishing_coupling_is_not_an_extreme_value():
    """k2 -> 0 and c = 0 decouple the masses: the time scales stay alike, nothing is refused."""
    p = P.replace(k2=1e-12, c=0.0)
    np.testing.assert_allclose(np.sort(np.abs(avc.avc_state_space(p).poles()))[[0, 2]],
                               np.sort([np.sqrt(p.k3 / p.M2), np.sqrt(p.k1 / p.M1)]), rtol=1e-9)


def test_the_explorers_report_bad_slider_values_instead_of_raising():
    for spec, field in ((em.AVC_MODEL, "M1"), (em.CANCELLATION, "cycle_time"),
                        (em.QUARTER_CAR, "ms"), (em.DESIGN, "mount_frequency")):
        state = spec.evaluate(**{field: 0.0})
        assert isinstance(state, ex.Invalid) and "must be" in state.message, spec.key


def test_the_fxlms_step_bound_is_where_the_equivalent_loop_loses_stability():
    """Just below the bound the LMS loop's poles are inside the unit circle, just above one is
    outside; the bound lies between the averaged value 2 and the default step."""
    settings = fx.FXLMSSettings()
    for case in ("3BM", "5BM"):
        bound = fx.fxlms_step_bound(case, settings)
        assert settings.step < bound < 2.0
        assert fx.loop_radius(case, settings.replace(step=0.99 * bound)) < 1.0
        assert fx.loop_radius(case, settings.replace(step=1.01 * bound)) > 1.0
    # the refused step diverges indeed; a step just below the bound converges
    below = fx.simulate_fxlms("3BM", PROFILE, settings.replace(step=0.9 * fx.fxlms_step_bound("3BM")))
    assert below.attenuation_db("z2")[-1] > 20.0


def test_poles_within_the_spread_limit_are_accurate():
    """At the corners of the accepted range the eigenvalues of the state matrix match the
    roots of det(M s^2 + C s + K) computed with 50 digits to 1e-6."""
    mpmath = pytest.importorskip("mpmath")
    mpmath.mp.dps = 50
    rng = np.random.default_rng(3)
    checked = 0
    for _ in range(400):
        f = np.exp(rng.uniform(-np.log(1e4), np.log(1e4), 6))
        try:
            p = P.replace(M1=f[0], M2=f[1], k1=f[2], k2=f[3], k3=f[4], c=f[5])
        except ParameterError:
            continue
        M1, M2, k1, k2, k3, c = (mpmath.mpf(float(getattr(p, n)))
                                 for n in ("M1", "M2", "k1", "k2", "k3", "c"))
        exact = np.array([complex(r) for r in mpmath.polyroots(
            [M1 * M2, c * (M1 + M2), M1 * (k2 + k3) + M2 * (k1 + k2), c * (k1 + k3),
             k1 * k2 + k1 * k3 + k2 * k3], maxsteps=400, extraprec=400)])
        numeric = np.linalg.eigvals(avc.avc_state_space(p).A)
        worst = max(np.min(np.abs(numeric - r)) / abs(r) for r in exact)
        assert worst < 1e-6, (p, worst)
        checked += 1
    assert checked > 100


# --- every public function is accounted for ---------------------------------------------

#: Records the package returns (frozen dataclasses the user reads, not builds).
RECORDS = {
    "Assumption", "AppendixAForm", "FeatureValues", "CellComparison", "GridPoint", "ClaimCheck",
    "LedgerRow", "PrintedValue", "Explanation", "Reproduction", "RuleCheck", "DampingSweep",
    "LogspaceFit", "UndampedModes", "ComplexModes", "Extremum", "CatalogEntry", "ExplorerData",
    "StrategySummary", "FXLMSResult", "FXLMSComparison", "HarmonicResponse", "HinfDesign",
    "CancellationLQRDesign", "PeriodicSimulation", "LoopMargins", "RobustnessRow",
    "ExactFeature", "CaseResponse", "Ranking", "FrequencyPicture", "RuleValues",
    "SuspensionLQRDesign", "H2Design", "RoadResponse", "BodyWheelModes",
    # resolved responses, the claims and the evidence of the audit
    "ResolvedResponse", "ClaimVerdict", "HypothesisEntry", "LedgerSummary", "Verdict",
    # the hypotheses of the register (checked as they are defined, in __post_init__)
    "Alternative", "Hypothesis",
    # the design study and the actuator sizing
    "ActuatorSizing", "HarmonicSizing", "DenHartog", "BandOptimum", "AdaptiveAbsorber",
    "FairCase", "CandidateResult", "DesignChart", "TrackingRun", "TwoMassResponse",
    "PistonMotion", "WidthSweep", "MountSweep", "MountVerdict", "SummaryRow", "Ringing",
    "Formulation45",
    # the explorers' states
    "Invalid", "AVCState", "CancellationState", "DesignState", "QuarterCarState",
}

#: The validation mechanism itself: rule factories and the functions that apply rules.
MECHANISM = "lg_avc.core.validation"

#: The lowest layer imports nothing of lg_avc; its two functions check by hand (tested above).
BY_HAND = {"lg_avc.assumptions.assumption", "lg_avc.assumptions.for_notebook"}


def public_callables():
    """(qualified name, object, function whose arguments count) for every public callable."""
    for info in pkgutil.walk_packages(importlib.import_module("lg_avc").__path__, "lg_avc."):
        module = importlib.import_module(info.name)
        for name in getattr(module, "__all__", []):
            obj = getattr(module, name)
            if getattr(obj, "__module__", None) != info.name or not callable(obj):
                continue
            if inspect.isclass(obj):
                yield f"{info.name}.{name}", obj, obj.__init__
                for attr, fn in vars(obj).items():
                    if not attr.startswith("_") and inspect.isfunction(fn):
                        yield f"{info.name}.{name}.{attr}", obj, fn
            else:
                yield f"{info.name}.{name}", obj, obj


def arguments(fn) -> list[str]:
    try:
        signature = inspect.signature(fn)
    except (TypeError, ValueError):
        return []
    return [p.name for p in signature.parameters.values() if p.name != "self"
            and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]


def test_every_argument_of_every_public_function_has_a_rule():
    unaccounted, without_rule = [], []
    for qualname, owner, fn in public_callables():
        if not arguments(fn) or qualname.startswith(MECHANISM) or qualname in BY_HAND:
            continue
        if inspect.isclass(owner) and fn is owner.__init__:
            if issubclass(owner, ParameterSet):
                fields = [f for f in dataclasses.fields(owner) if f.init]
                without_rule += [f"{qualname}.{f.name}" for f in fields if "rule" not in f.metadata]
                continue
            if owner.__name__ in RECORDS and not hasattr(fn, "argument_rules"):
                continue
        rules = getattr(fn, "argument_rules", None)
        if rules is None:
            unaccounted.append(qualname)
            continue
        without_rule += [f"{qualname}.{a}" for a in arguments(fn) if a not in rules]
    assert not unaccounted, f"public callables with no argument rules: {unaccounted}"
    assert not without_rule, f"arguments with no rule: {without_rule}"


#: Functions of any object (printing, comparing and converting sympy or numeric values).
ANY_VALUE = {"audit.errata.latex", "audit.errata.shown_latex",
             "audit.errata.shown_text", "audit.errata.plain_text",
             "audit.symbolic.first_order_form", "audit.symbolic.numeric_matrix"}


class _Nothing:
    """A value that no rule but ``anything`` accepts."""

    def __repr__(self):
        return "<nothing>"


def _accepts(rule) -> bool:
    try:
        rule.test(_Nothing())
    except (TypeError, ValueError, OverflowError):
        return False
    return True


def checked_functions():
    for qualname, owner, fn in public_callables():
        rules = getattr(fn, "argument_rules", None)
        if rules is None or qualname.startswith(MECHANISM):
            continue
        if all(_accepts(rule) for rule in rules.values()):
            assert qualname.removeprefix("lg_avc.") in ANY_VALUE, f"{qualname} refuses nothing"
            continue
        if inspect.isclass(owner) and fn is not owner.__init__:
            continue  # a method: exercised through CASES
        target = owner if inspect.isclass(owner) else fn
        yield pytest.param(target, fn, rules, id=qualname.removeprefix("lg_avc."))


@pytest.mark.parametrize("target, fn, rules", list(checked_functions()))
def test_every_checked_function_refuses_a_bad_first_argument(target, fn, rules):
    """Every required argument gets a value no rule accepts: the first checked one is named."""
    signature = inspect.signature(fn)
    required = [p for p in signature.parameters.values() if p.name != "self"
                and p.default is p.empty and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]
    given = {p.name: _Nothing() for p in required}
    candidates = [n for n in rules if n in given and not _accepts(rules[n])]
    if not candidates:
        # every required argument takes anything (or there is none): give an optional one
        optional = [n for n in rules if n not in given and not _accepts(rules[n])]
        given[optional[0]] = _Nothing()
        candidates = [n for n in rules if n in given and not _accepts(rules[n])]
    keywords = {k: v for k, v in given.items()
                if signature.parameters[k].kind is not inspect.Parameter.POSITIONAL_ONLY}
    owner = target.__name__ if inspect.isclass(target) else fn.__qualname__
    with pytest.raises(ParameterError) as caught:
        target(**keywords)
    assert str(caught.value).startswith(f"{owner}.{candidates[0]} must be "), str(caught.value)


def test_the_mechanism_checks_before_the_body_runs():
    """A checked function's body never sees a bad value; defaults are not re-checked."""
    from lg_avc.core.validation import POSITIVE, checked, integers

    seen = []

    @checked(x=POSITIVE, orders=integers(ge=1))
    def f(x, orders=(1,)):
        seen.append((x, orders))
        return x

    assert f(np.int64(2), [1, np.int64(3)]) == 2.0 and seen == [(2.0, (1, 3))]
    with pytest.raises(ParameterError, match=r"<locals>\.f\.orders must be a non-empty sequence of "):
        f(1.0, [1.7])
    with pytest.raises(ParameterError, match=r"<locals>\.f\.x must be a finite real number > 0; got 0$"):
        f(0)
    assert len(seen) == 1
    with pytest.raises(TypeError, match="has no argument y"):
        checked(y=POSITIVE)(lambda x: x)
