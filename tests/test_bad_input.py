"""Bad values a person can type are refused at the boundary, with a message that names the
field or argument and its valid range, before anything is computed.

The boundary is where a person's values come in: the parameter tables and their
``replace()``, case names, the functions a notebook or an explorer calls with typed values
(model builders, frequency ranges, designs and simulations), the lookups by key, and the
explorers' controls. Inner functions trust their callers, as python-control does. Each row
is a real call with a value someone will type: a zero or negative mass, NaN, a wrong type,
an unknown case or key, a range turned round, a step beyond the FXLMS stability bound.
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
import pytest
from notebook_explorers import load_explorers   # tools/: the explorers of notebook 09

from lg_avc import assumptions
from lg_avc.audit import case_cells, errata, hypotheses, printed
from lg_avc.core import avc, frequency as fr, modal, parameters, resolved as rs
from lg_avc.core.validation import ParameterError, UnknownNameError
from lg_avc.presentation import style as lp, tables as tb
from lg_avc.studies import absorber as ab, actuator, cancellation as cn, design as ds
from lg_avc.studies import feedback as fb, fxlms as fx, impact, methodology as lm
from lg_avc.studies import quarter_car as qc, road as roads, transients as trn

P = parameters.TABLE_4_1["3BM"]
SS = avc.avc_state_space("3BM")
PROFILE = impact.impact_profile("3BM")
NO_CYCLE = P.replace(cycle_time=None)
CAR = qc.passive_44()


def _figure():
    fig, ax = plt.subplots()
    ax.plot([1, 2], [1, 2])
    return fig


def _explore(key, **changes):
    return load_explorers()[key].evaluate(**changes)


#: (call, error type, words the message must contain: what it names, then its valid range)
CASES = [
    # --- Table 4.1 and the AVC parameters (eq. 4.5)
    (lambda: P.replace(M1=0.0), ParameterError, ("AVCParameters.M1", "> 0")),
    (lambda: P.replace(M2=-25.0), ParameterError, ("AVCParameters.M2", "> 0")),
    (lambda: P.replace(k1=math.nan), ParameterError, ("AVCParameters.k1", "finite")),
    (lambda: P.replace(k2=math.inf), ParameterError, ("AVCParameters.k2", "finite")),
    (lambda: P.replace(k3="165.29"), ParameterError, ("AVCParameters.k3", "real number")),
    (lambda: P.replace(c=-3.26), ParameterError, ("AVCParameters.c", ">= 0")),
    (lambda: P.replace(F1=True), ParameterError, ("AVCParameters.F1", "real number")),
    (lambda: P.replace(cycle_time=0.0), ParameterError, ("AVCParameters.cycle_time", "> 0")),
    (lambda: P.replace(c3=-1.0), ParameterError, ("AVCParameters.c3", ">= 0")),
    (lambda: P.replace(m1=10.0), ParameterError, ("AVCParameters.replace.m1", "a field of")),
    (lambda: P.replace(M1=1e-9), ParameterError, ("AVCParameters", "span")),
    (lambda: NO_CYCLE.operating_frequency, ParameterError, ("cycle_time", "> 0 s")),
    # --- case names
    (lambda: parameters.get_case("4BM"), UnknownNameError, ("get_case.case", "'3BM'")),
    (lambda: parameters.get_case(None), ParameterError, ("get_case.case", "'3BM'")),
    (lambda: parameters.TABLE_4_1["3bm"], KeyError, ("'3bm'", "'3BM'")),
    (lambda: avc.avc_state_space("5bm"), UnknownNameError, ("avc_state_space.p", "'5BM'")),
    (lambda: avc.avc_transfer_matrix(3), ParameterError, ("avc_transfer_matrix.p", "'3BM'")),
    (lambda: avc.avc_state_space("3BM", "newtons"), UnknownNameError,
     ("avc_state_space.input_scaling", "'newton'")),
    (lambda: avc.before_avc_state_space("3BC", input_scaling="N"), UnknownNameError,
     ("before_avc_state_space.input_scaling", "'thesis'")),
    (lambda: avc.avc_state_space("3BM", damping=np.eye(3)), ParameterError,
     ("avc_state_space.damping", "2x2")),
    (lambda: modal.modal_state_space("3BM", zeta=-0.02), ParameterError,
     ("modal_state_space.zeta", ">= 0")),
    (lambda: modal.complex_modes("3BM"), ParameterError, ("complex_modes.sys", "StateSpace")),
    # --- frequency ranges and grids
    (lambda: fr.log_grid(0.0, 100.0), ParameterError, ("log_grid.w_min", "> 0")),
    (lambda: fr.log_grid("1", 100.0), ParameterError, ("log_grid.w_min", "real number")),
    (lambda: fr.log_grid(100.0, 1.0), ParameterError, ("log_grid.w_max", "w_min")),
    (lambda: fr.log_grid(1.0, 100.0, 0), ParameterError, ("log_grid.points_per_decade", ">= 1")),
    (lambda: fr.log_grid(1.0, 100.0, 2.5), ParameterError, ("log_grid.points_per_decade", "integer")),
    (lambda: fr.frequency_response(SS, -1.0), ParameterError, ("frequency_response.omega", ">= 0")),
    (lambda: fr.frequency_response(SS, [1.0, math.nan]), ParameterError,
     ("frequency_response.omega", "finite")),
    (lambda: fr.frequency_response(SS, 1.0, "z3"), UnknownNameError,
     ("frequency_response.output", "z1")),
    (lambda: fr.frequency_response("3BM", 1.0), ParameterError,
     ("frequency_response.sys", "python-control")),
    (lambda: rs.resolved_response(SS, 0.0, 100.0), ParameterError, ("resolved_response.w_min", "> 0")),
    (lambda: rs.resolved_response(SS, 10.0, 1.0), ParameterError, ("resolved_response.w_max", "w_min")),
    (lambda: rs.resolved_response(SS, 1.0, 10.0, "z2", "F3"), UnknownNameError,
     ("resolved_response.input", "F1")),
    (lambda: rs.sampled_response(SS, [3.0, 2.0, 1.0], "logspace"), ParameterError,
     ("sampled_response.omega", "ascending")),
    (lambda: rs.resolving_grid(SS.poles(), 1.0, 100.0, points_per_decade=0), ParameterError,
     ("resolving_grid.points_per_decade", ">= 1")),
    # --- Chapter III
    (lambda: lm.table_4_1_rule(0.0), ParameterError, ("table_4_1_rule.cycle_time", "> 0")),
    (lambda: lm.table_4_1_rule(0.22, M2=-25.0), ParameterError, ("table_4_1_rule.M2", "> 0")),
    (lambda: lm.ParameterRule(zeta=-0.02), ParameterError, ("ParameterRule.zeta", "> 0")),
    (lambda: lm.OperatingStroke(pra_travel=0.0), ParameterError, ("OperatingStroke.pra_travel", "> 0")),
    (lambda: lm.AirSpring(bore=0.0), ParameterError, ("AirSpring.bore", "> 0")),
    # --- Chapter V: the quarter cars of [44], [45], [46]
    (lambda: qc.TABLE_5_1.replace(ms=0.0), ParameterError, ("SmartSuspensionParameters.ms", "> 0")),
    (lambda: qc.TABLE_5_1.replace(kt=-160e3), ParameterError, ("SmartSuspensionParameters.kt", "> 0")),
    (lambda: qc.VariableElements(v=-1.0, v1=0.0, v2=0.0), ParameterError, ("VariableElements.v", ">= 0")),
    (lambda: qc.semi_active_44(qc.TABLE_5_1, v=-100.0), ParameterError, ("semi_active_44.v", ">= 0")),
    (lambda: qc.smart_44(qc.TABLE_5_1, 1000.0, math.nan), ParameterError, ("smart_44.v2", "finite")),
    (lambda: qc.suspension_44("active", qc.TABLE_5_1, qc.REPRESENTATIVE_ELEMENTS), UnknownNameError,
     ("suspension_44.kind", "'passive'")),
    (lambda: qc.TABLE_5_2.replace(cst=-1.0), ParameterError, ("LQRSuspensionParameters.cst", ">= 0")),
    (lambda: qc.SuspensionLQRWeights(1e8, 100, 100, 1e8, 0.0), ParameterError,
     ("SuspensionLQRWeights.r", "> 0")),
    (lambda: qc.lqr_design_45("F"), ParameterError, ("lqr_design_45.weights", "'A'")),
    (lambda: qc.closed_loop_45("Z"), ParameterError, ("closed_loop_45.design", "'A'")),
    (lambda: qc.TABLE_5_3.replace(ct=-980.0), ParameterError, ("TurkayAkcayParameters.ct", ">= 0")),
    (lambda: qc.H2Weights(rho_travel=-1.0, rho_tyre=1e5), ParameterError, ("H2Weights.rho_travel", ">= 0")),
    (lambda: roads.road_frequency_response(CAR, [0.0, 1.0], "travel"), ParameterError,
     ("road_frequency_response.omega", "> 0")),
    (lambda: roads.road_step_response(CAR, [1.0, 0.0], "travel"), ParameterError,
     ("road_step_response.t", "increasing")),
    (lambda: roads.road_step_response(CAR, [0.0, 1.0], "travel", "gravel"), UnknownNameError,
     ("road_step_response.road", "'velocity'")),
    (lambda: roads.road_step_response(CAR, [0.0, 1.0], "heave"), ParameterError,
     ("road_step_response.output", "travel")),
    (lambda: roads.resolved_road_response(CAR, 10.0, 1.0, "travel"), ParameterError,
     ("resolved_road_response.w_max", "w_min")),
    # --- Chapter VII: the impact force, cancellation, FXLMS, LQR, H-infinity, the actuator
    (lambda: impact.impact_profile("3BM", impact_width=0.7), ParameterError,
     ("impact_profile.impact_width", "<= 0.5")),
    (lambda: impact.impact_profile("3BM", max_order=0), ParameterError,
     ("impact_profile.max_order", ">= 1")),
    (lambda: impact.impact_profile(NO_CYCLE), ParameterError, ("impact_profile.p", "cycle_time")),
    (lambda: cn.harmonic_response("3BM", PROFILE, F1=[math.nan] * 15), ParameterError,
     ("harmonic_response.F1", "finite")),
    (lambda: cn.cancelling_counter_force("3BM", PROFILE, target="z3"), UnknownNameError,
     ("cancelling_counter_force.target", "'z2'")),
    (lambda: cn.cancelling_counter_force("3BM", PROFILE, orders=(1.5,)), ParameterError,
     ("cancelling_counter_force.orders", "integer")),
    (lambda: cn.simulate_periodic(cn.avc_plant("3BM"), 0.0, (1,), {}), ParameterError,
     ("simulate_periodic.omega", "> 0")),
    (lambda: fx.FXLMSSettings(step=0.0), ParameterError, ("FXLMSSettings.step", "> 0")),
    (lambda: fx.FXLMSSettings(orders=(1, 1.5)), ParameterError, ("FXLMSSettings.orders", "integer")),
    (lambda: fx.FXLMSSettings(error="z3"), UnknownNameError, ("FXLMSSettings.error", "'z2'")),
    (lambda: fx.simulate_fxlms("3BM", PROFILE, fx.FXLMSSettings(step=0.8)), ParameterError,
     ("simulate_fxlms.settings", "step")),
    (lambda: fx.fxlms_step_bound(NO_CYCLE), ParameterError, ("fxlms_step_bound.p", "cycle_time")),
    (lambda: fb.CancellationLQRWeights(z2_scale=0.0), ParameterError,
     ("CancellationLQRWeights.z2_scale", "> 0")),
    (lambda: fb.CancellationLQRWeights(internal_model_orders=0), ParameterError,
     ("CancellationLQRWeights.internal_model_orders", ">= 1")),
    (lambda: fb.lqr_design("3BM", omega=0.0), ParameterError, ("lqr_design.omega", "> 0")),
    (lambda: fb.HinfWeights(peak=-30.0), ParameterError, ("HinfWeights.peak", "> 0")),
    (lambda: fb.hinf_design("3BM", weights=1.1), ParameterError, ("hinf_design.weights", "HinfWeights")),
    (lambda: actuator.InertialActuator(forcer_mass=0.0), ParameterError,
     ("InertialActuator.forcer_mass", "> 0")),
    (lambda: actuator.size_actuator([1.0], [0.0], [1.0], omega=0.0), ParameterError,
     ("size_actuator.omega", "> 0")),
    # --- the design study
    (lambda: ab.two_mass_response(M1=0.0, M2=25.0, k1=0.0, k2=1.0, k3=1.0, c=0.0, omega=1.0),
     ParameterError, ("two_mass_response.M1", "> 0")),
    (lambda: ab.tuned_absorber("3BM", tuning=0.0), ParameterError, ("tuned_absorber.tuning", "> 0")),
    (lambda: ab.with_mount("3BM", -1.0), ParameterError, ("with_mount.frequency", "> 0")),
    (lambda: ab.with_mount("3BM", 3.0, damping_ratio=-0.05), ParameterError,
     ("with_mount.damping_ratio", ">= 0")),
    (lambda: trn.consistent_profile(PROFILE, 0.0, 0.06), ParameterError,
     ("consistent_profile.pra_mass", "> 0")),
    (lambda: ds.DesignTarget(drift=-0.05), ParameterError, ("DesignTarget.drift", ">= 0")),
    (lambda: ds.strategy_summary(NO_CYCLE, 1.0), ParameterError, ("strategy_summary.p", "cycle_time")),
    # --- lookups by key
    (lambda: printed.printed_value("table_4_1.3bm.k4"), UnknownNameError,
     ("printed_value.key", "known locations")),
    (lambda: hypotheses.hypothesis("typo"), UnknownNameError, ("hypothesis.hypothesis_id", "grid")),
    (lambda: errata.erratum("eq4_99"), UnknownNameError, ("erratum.id", "known errata")),
    (lambda: assumptions.assumption("zeta"), KeyError, ("assumption.key", "damping_ratio")),
    (lambda: case_cells.feature_values("6.3", "3BM", "lm_pole_frequency"), UnknownNameError,
     ("feature_values.table", "'6.1'")),
    # --- figures and tables
    (lambda: lp.case_style("4BM"), UnknownNameError, ("case_style.case", "'3BM'")),
    (lambda: lp.save_figure(_figure(), "Figure 4.5"), ParameterError, ("save_figure.name", "fig4_05")),
    (lambda: tb.choices_table("IX"), UnknownNameError, ("choices_table.part", "'III'")),
]


def _label(case) -> str:
    return case[2][0]


@pytest.mark.parametrize("call, error, words", CASES, ids=[_label(c) for c in CASES])
def test_a_bad_value_is_refused_naming_it_and_its_range(call, error, words):
    with pytest.raises(error) as info:
        call()
    message = str(info.value) if not isinstance(info.value, KeyError) or \
        isinstance(info.value, ParameterError) else info.value.args[0]
    for word in words:
        assert word in message, (word, message)
    plt.close("all")


#: A value typed into an explorer's control: the picture is replaced by the message, which
#: names the control and its valid range (the explorer keeps running).
EXPLORER_CASES = [
    ("avc", {"M1": 0.0}, ("M1", "> 0")),
    ("avc", {"k2": 0.0}, ("k2", "> 0")),
    ("cancellation", {"cycle_time": 0.0}, ("cycle_time", "> 0")),
    ("cancellation", {"amplitude_error": -1.5}, ("amplitude_error", ">= -1")),
    ("quarter_car", {"ms": 0.0}, ("ms", "> 0")),
    ("design", {"mount_frequency": 0.0}, ("mount_frequency", "> 0")),
    ("design", {"tuning": 0.0}, ("tuning", "> 0")),
]


@pytest.mark.parametrize("key, changes, words", EXPLORER_CASES,
                         ids=[f"{k}.{next(iter(c))}" for k, c, _ in EXPLORER_CASES])
def test_an_explorer_shows_a_bad_value_as_its_message(key, changes, words):
    state = _explore(key, **changes)
    assert isinstance(state, str), state
    for word in words:
        assert word in state, (word, state)


def test_an_explorer_refuses_a_control_it_does_not_have():
    with pytest.raises(ParameterError, match="M3"):
        load_explorers()["avc"].evaluate(M3=1.0)
