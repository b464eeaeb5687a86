"""Chapter V quarter-car models: physics, derivation, audit and ledger."""

import math
from types import SimpleNamespace

import control as ct
import numpy as np
import pytest
import sympy as sp

from lg_avc.core import frequency as fr
from lg_avc.core import lti
from lg_avc.core import validation
from lg_avc.core.validation import ParameterError
from lg_avc.audit import reproduction
from lg_avc.audit.reproduction import Reproduction
from lg_avc.audit.ledger import ledger
from lg_avc.audit.printed import printed_values
from lg_avc.audit import errata as er
from lg_avc.audit import claims
from lg_avc.audit.errata import differs
from lg_avc.audit import reproducers as rp
from lg_avc.audit import symbolic as sy
from lg_avc.studies import quarter_car as qc
from lg_avc.studies import road as roads

RNG = np.random.default_rng(20090705)
P44, P45, P46 = qc.TABLE_5_1, qc.TABLE_5_2, qc.TABLE_5_3


# --------------------------------------------------------------------------- EOM

def _eom_44(p, x, zr_dot, f=0.0, zr=0.37):
    """Eq. 5.1-5.2 written from the forces, in absolute coordinates."""
    zu = x[2] + zr
    zs = x[0] + zu
    vs, vu = x[1], x[3]
    spring, damper = p.ks * (zs - zu), p.bs * (vs - vu)
    tyre = p.kt * (zu - zr) + p.bt * (vu - zr_dot)
    a_s = (-spring - damper + f) / p.ms
    a_u = (spring + damper - tyre - f) / p.mu
    return np.array([vs - vu, a_s, vu - zr_dot, a_u])


@pytest.mark.parametrize("kind", qc.SUSPENSIONS_44)
def test_44_state_derivative_equals_eom(kind):
    e = qc.VariableElements(v=730.0, v1=1234.0, v2=5678.0)
    sys = qc.suspension_44(kind, P44, e)
    for _ in range(5):
        x, w = RNG.normal(size=4), RNG.normal()
        if kind == "passive":
            f = 0.0
        elif kind == "semi-active":
            f = -e.v * (x[1] - x[3])                          # eq. 5.8
        else:
            f = -e.v1 * (x[1] - x[3]) - e.v2 * x[0]          # eq. 5.10-5.11
        np.testing.assert_allclose(sys.A @ x + sys.B[:, 0] * w, _eom_44(P44, x, w, f),
                                   rtol=1e-12, atol=1e-9)


def test_44_force_output_is_the_control_law():
    e = qc.REPRESENTATIVE_ELEMENTS
    semi, smart = qc.semi_active_44(P44, e.v), qc.smart_44(P44, e.v1, e.v2)
    x = RNG.normal(size=4)
    assert semi.C[semi.output_index["fs"]] @ x == pytest.approx(-e.v * (x[1] - x[3]))
    assert smart.C[smart.output_index["u2"]] @ x == pytest.approx(-e.v2 * x[0])


def test_constant_elements_are_extra_damper_and_spring():
    e = qc.VariableElements(v=900.0, v1=400.0, v2=3000.0)
    np.testing.assert_allclose(qc.semi_active_44(P44, e.v).A,
                               qc.passive_44(P44.replace(bs=P44.bs + e.v)).A, atol=1e-12)
    np.testing.assert_allclose(qc.smart_44(P44, e.v1, e.v2).A,
                               qc.passive_44(P44.replace(bs=P44.bs + e.v1, ks=P44.ks + e.v2)).A,
                               atol=1e-12)


def test_45_state_derivative_and_outputs_equal_eom():
    sys = qc.plant_45(P45)
    for _ in range(5):
        vs, zs, vu, zu = x = RNG.normal(size=4)
        Fu, zt = RNG.normal(scale=100.0), RNG.normal()
        fsc = P45.ks * (zs - zu) + P45.cst * (vs - vu)        # eq. 5.14
        ft = P45.kt * (zu - zt)                                # eq. 5.13
        a_s = (-fsc - Fu) / P45.ms                             # eq. 5.15
        a_u = (fsc + Fu - ft) / P45.mu                         # eq. 5.16
        u = np.array([Fu, zt])
        np.testing.assert_allclose(sys.A @ x + sys.B @ u, [a_s, vs, a_u, vu], rtol=1e-12, atol=1e-9)
        y = dict(zip(sys.output_labels, sys.C @ x + sys.D @ u))
        assert y["zs_ddot"] == pytest.approx(a_s)
        assert y["travel"] == pytest.approx(zs - zu)
        assert y["tyre_defl"] == pytest.approx(zu - zt)


def test_46_state_derivative_and_outputs_equal_eom():
    sys = qc.plant_46(P46)
    for _ in range(5):
        x = RNG.normal(size=4)
        w, wd, u = 0.21, RNG.normal(), RNG.normal(scale=100.0)
        x2 = x[1] + w                                          # unsprung displacement
        x1 = x[0] + x2                                         # sprung displacement
        v1, v2 = x[2], x[3]
        a1 = (-P46.ks * (x1 - x2) - P46.cs * (v1 - v2) - u) / P46.ms                  # eq. 5.18
        a2 = (P46.ks * (x1 - x2) + P46.cs * (v1 - v2) + u - P46.kt * (x2 - w)
              - P46.ct * (v2 - wd)) / P46.mu                                          # eq. 5.19
        inp = np.array([wd, u])
        np.testing.assert_allclose(sys.A @ x + sys.B @ inp, [v1 - v2, v2 - wd, a1, a2],
                                   rtol=1e-12, atol=1e-9)
        y = dict(zip(sys.output_labels, sys.C @ x + sys.D @ inp))
        assert y["zs_ddot"] == pytest.approx(a1)               # eq. 5.22-5.23
        assert y["travel"] == pytest.approx(x1 - x2)


# ----------------------------------------------------------- numeric = symbolic

def _smart_force_columns(p):
    """B of eq. 5.12 read off the smart loop: u1 = -v1 (x2 - x4) and u2 = -v2 x1 enter A as -B."""
    A0 = qc.smart_44(p, 0.0, 0.0).A
    B1 = -(qc.smart_44(p, 1000.0, 0.0).A - A0)[:, 1] / 1000.0
    B2 = -(qc.smart_44(p, 0.0, 1000.0).A - A0)[:, 0] / 1000.0
    return ct.ss(A0, np.column_stack([np.zeros(4), B1, B2]), np.eye(4), np.zeros((4, 3)))


def numeric(matrix, p):
    """A sympy matrix of the quarter-car symbols (``m_s``, ``c_st``, ...) at a parameter table."""
    m = sp.Matrix(matrix)
    return np.array(m.subs({x: getattr(p, x.name.replace("_", "")) for x in m.free_symbols}).tolist(),
                    dtype=float)


@pytest.mark.parametrize("model, sys_fn, names", [
    ("[44] passive", lambda: qc.passive_44(P44), {"A0": "A", "L": ("B", [0])}),
    ("[44] smart", lambda: _smart_force_columns(P44), {"B": ("B", [1, 2])}),
    ("[45]", lambda: qc.plant_45(P45), {"A": "A", "B1": ("B", [0]), "B2": ("B", [1])}),
    ("[46]", lambda: qc.plant_46(P46), {"A": "A", "B1": ("B", [0]), "B2": ("B", [1])}),
])
def test_numeric_model_equals_sympy_derivation(model, sys_fn, names):
    sys = sys_fn()
    derived = sy.derived_matrices(model)
    p = {"[45]": P45, "[46]": P46}.get(model, P44)
    for sym_name, target in names.items():
        expected = numeric(derived[sym_name], p)
        actual = sys.A if target == "A" else sys.B[:, target[1]]
        np.testing.assert_allclose(actual, expected, rtol=1e-10, atol=1e-12)


def test_46_output_matrices_equal_sympy_derivation():
    derived = sy.derived_matrices("[46]")
    sys = qc.plant_46(P46)
    np.testing.assert_allclose(sys.C[:2], numeric(derived["C"], P46), rtol=1e-12)
    np.testing.assert_allclose(sys.D[:2, [1]], numeric(derived["D"], P46), rtol=1e-12)


# ------------------------------------------------------------------------- LQR

@pytest.mark.parametrize("name", list(qc.LQR_WEIGHTS))
def test_lqr_closed_loops_are_stable_and_solve_the_riccati_equation(name):
    plant = qc.plant_45(P45)
    A, B = plant.A, plant.B[:, [0]]
    d = qc.lqr_design_45(name, P45)
    assert lti.riccati_residual(A, B, d.Q, d.R, d.S) < 1e-10
    np.testing.assert_allclose(d.K, np.linalg.solve(d.R, B.T @ d.S), rtol=1e-9)
    assert np.all(np.linalg.eigvalsh(d.S) > 0)
    loop = qc.closed_loop_45(d, P45)
    assert np.all(loop.poles().real < 0)
    np.testing.assert_allclose(loop.A, A - B @ d.K, rtol=1e-12, atol=1e-9)
    # the force output is -K x
    x = RNG.normal(size=4)
    assert loop.C[loop.output_index["Fu"]] @ x == pytest.approx(float((-d.K @ x)[0]))


def test_lqr_is_optimal_against_perturbed_gains():
    """The LQR cost x0' S x0 is not beaten by nearby stabilising gains."""
    plant = qc.plant_45(P45)
    A, B = plant.A, plant.B[:, [0]]
    d = qc.lqr_design_45("A", P45)
    x0 = np.array([0.1, 0.01, 0.2, 0.01])

    def cost(K):
        Acl = A - B @ K
        X = ct.lyap(Acl.T, d.Q + K.T @ d.R @ K)
        return float(x0 @ X @ x0)

    best = cost(d.K)
    assert best == pytest.approx(float(x0 @ d.S @ x0), rel=1e-6)
    for _ in range(5):
        assert cost(d.K * (1.0 + 0.05 * RNG.normal(size=d.K.shape))) >= best * (1 - 1e-9)


def test_unknown_lqr_weighting_raises():
    with pytest.raises(validation.ParameterError, match="lqr_design_45.weights must be one of .'A'"):
        qc.lqr_design_45("F")


@pytest.mark.parametrize("ct_", [P46.ct, 0.0])
def test_h2_design_solves_riccati_and_is_stable(ct_):
    p = P46.replace(ct=ct_)
    plant = qc.plant_46(p)
    d = qc.h2_design_46(qc.DEFAULT_H2_WEIGHTS, p)
    assert lti.riccati_residual(plant.A, plant.B[:, [1]], d.Q, d.R, d.S, d.N) < 1e-10
    loop = qc.closed_loop_46(d, p)
    assert np.all(loop.poles().real < 0)
    np.testing.assert_allclose(loop.A, plant.A - plant.B[:, [1]] @ d.K, rtol=1e-12, atol=1e-9)


def test_46_invariant_point_without_tyre_damping_only():
    """With ct = 0 no suspension force changes the travel at sqrt(kt/(ms+mu))."""
    for ct_, invariant in ((0.0, True), (P46.ct, False)):
        p = P46.replace(ct=ct_)
        w = np.array([math.sqrt(p.kt / (p.ms + p.mu))])
        force_to_travel = fr.frequency_response(qc.plant_46(p), w, "travel", "u")
        assert bool(abs(force_to_travel[0]) < 1e-12) is invariant
        pas = roads.road_frequency_response(qc.passive_46(p), w, "travel")
        act = roads.road_frequency_response(qc.closed_loop_46(None, p), w, "travel")
        assert bool(np.isclose(abs(act[0]), abs(pas[0]), rtol=1e-9)) is invariant


# ------------------------------------------------------------ static behaviour

def test_44_road_velocity_step_leaves_no_deflection():
    for kind in qc.SUSPENSIONS_44:
        final = roads.steady_state(qc.suspension_44(kind), "zr_dot")
        assert final["travel"] == pytest.approx(0.0, abs=1e-12)
        assert final["tyre_defl"] == pytest.approx(0.0, abs=1e-12)
        assert final["zs_dot"] == pytest.approx(1.0)
        assert final["zu_dot"] == pytest.approx(1.0)


def test_44_road_displacement_step_returns_to_rest():
    t = np.linspace(0.0, 20.0, 4001)
    for out in ("travel", "tyre_defl"):
        r = roads.road_step_response(qc.passive_44(), t, out, "displacement")
        assert r.final == 0.0
        assert abs(r.y[-1]) < 1e-6 * np.max(np.abs(r.y))
    # the tyre deflects by the full step at t = 0+, the suspension not at all
    assert roads.road_step_response(qc.passive_44(), t, "tyre_defl", "displacement").y[0] == pytest.approx(-1.0)
    assert roads.road_step_response(qc.passive_44(), t, "travel", "displacement").y[0] == 0.0


def test_44_printed_road_column_breaks_the_static_behaviour():
    final = roads.steady_state(sy.printed_state_space("[44] passive"), "zr_dot")
    assert final["tyre_defl"] == pytest.approx(2 * P44.bt / P44.kt)
    assert final["zs_dot"] == pytest.approx(-1.0)


def test_45_and_46_road_step_leaves_no_suspension_deflection():
    final45 = roads.steady_state(qc.passive_45(), "zt")
    assert final45["travel"] == pytest.approx(0.0, abs=1e-12)
    assert final45["zs"] == pytest.approx(1.0) and final45["zu"] == pytest.approx(1.0)
    final46 = roads.steady_state(qc.passive_46(), "w_dot")
    assert final46["travel"] == pytest.approx(0.0, abs=1e-12)
    assert final46["tyre_defl"] == pytest.approx(0.0, abs=1e-12)


def body_wheel_hz(p):
    """Body-bounce and wheel-hop frequencies (Hz): the roots of det(K - w^2 M) = 0, q = (zs, zu)."""
    a, b, c = p.ms * p.mu, -(p.ms * (p.ks + p.kt) + p.mu * p.ks), p.ks * p.kt
    w2 = np.sort(np.roots([a, b, c]).real)
    return np.sqrt(w2) / (2 * np.pi)


def test_body_and_wheel_modes_are_the_poles_of_the_undamped_cars():
    undamped = {P44: qc.passive_44(P44.replace(bs=0.0, bt=0.0)),
                P45: qc.plant_45(P45.replace(cst=0.0)),
                P46: qc.passive_46(P46.replace(cs=0.0, ct=0.0))}
    for p, sys in undamped.items():
        poles = sys.poles()
        assert np.max(np.abs(poles.real)) < 1e-9 * np.max(np.abs(poles))
        np.testing.assert_allclose(np.unique(np.round(np.abs(poles), 8)) / (2 * np.pi),
                                   body_wheel_hz(p), rtol=1e-8)
    # a car: body about 1 Hz, wheel hop about 10 Hz; Table 5.1's 360 kg is not one
    body, wheel = body_wheel_hz(P46)
    assert 0.5 < body < 2 and 8 < wheel < 15
    assert body_wheel_hz(P44)[1] < 5


# --------------------------------------------------------- responses and helpers

def test_fast_responses_equal_python_control():
    sys = qc.passive_44()
    w = np.logspace(-1, 3, 50)
    np.testing.assert_allclose(fr.frequency_response(sys, w, "travel", "zr_dot"),
                               sys(1j * w)[0, 0], rtol=1e-10)
    t = np.linspace(0.0, 3.0, 301)
    sub = sys[["travel"], ["zr_dot"]]
    # a road-velocity step is a step of zr', a road-displacement step its impulse
    for road, fn in (("velocity", ct.step_response), ("displacement", ct.impulse_response)):
        ref = np.asarray(fn(sub, t).outputs).ravel()
        np.testing.assert_allclose(roads.road_step_response(sys, t, "travel", road).y,
                                   ref, atol=1e-9 * np.max(np.abs(ref)))


def test_road_displacement_response_is_jw_times_velocity_response():
    sys, w = qc.passive_46(), np.logspace(0, 2, 7)
    np.testing.assert_allclose(roads.road_frequency_response(sys, w, "travel", "displacement"),
                               1j * w * roads.road_frequency_response(sys, w, "travel", "velocity"))


def test_smart_44_is_affine_in_its_elements_and_its_exact_peak_tops_any_grid():
    A0 = qc.smart_44(P44, 0.0, 0.0).A
    dAv, dAk = qc.smart_44(P44, 1.0, 0.0).A - A0, qc.smart_44(P44, 0.0, 1.0).A - A0
    for v1, v2 in ((1500.0, 0.0), (0.0, 6000.0), (1500.0, 6000.0)):
        sys = qc.smart_44(P44, v1, v2)
        np.testing.assert_allclose(sys.A, A0 + v1 * dAv + v2 * dAk, rtol=1e-12, atol=1e-9)
        exact = roads.resolved_road_response(sys, 0.5, 500.0, "travel").highest_peak()
        H = roads.road_frequency_response(sys, fr.log_grid(0.5, 500.0, 400), "travel")
        assert exact.magnitude >= np.max(np.abs(H))
        assert exact.magnitude == pytest.approx(abs(roads.road_frequency_response(
            sys, [exact.frequency], "travel")[0]), rel=1e-12)


# --------------------------------------------------------------------------- [45] in physical coordinates

def test_45_physical_plant_is_the_same_car():
    absolute, physical = qc.plant_45(P45), qc.plant_45(P45, "physical")
    np.testing.assert_allclose(np.sort_complex(absolute.poles()), np.sort_complex(physical.poles()), rtol=1e-10)
    w = np.logspace(-1, 3, 9)
    for out in ("travel", "zs_ddot"):
        np.testing.assert_allclose(roads.road_frequency_response(qc.passive_45(P45, "physical"), w, out, "displacement"),
                                   roads.road_frequency_response(qc.passive_45(P45), w, out, "displacement"),
                                   rtol=1e-9)
        np.testing.assert_allclose(fr.frequency_response(physical, w, out, "Fu"),
                                   fr.frequency_response(absolute, w, out, "Fu"), rtol=1e-9)


def test_45_physical_lqr_settles_to_zero_travel_and_absolute_lqr_keeps_an_offset():
    for name in qc.LQR_WEIGHTS:
        phys = qc.closed_loop_45(qc.lqr_design_45(name, P45, "physical"), P45)
        r = roads.road_step_response(phys, roads.CLAIM_T, "travel", "displacement")
        assert r.final == 0.0 and abs(r.y[-1]) < 1e-4          # the slowest pole of LQR C: -0.63 1/s
        d = qc.lqr_design_45(name, P45)
        absolute = qc.closed_loop_45(d, P45)
        # the absolute LQR holds the static travel that balances K against the raised road:
        # at rest zu = zt = 1 (tyre), and Fu = -K x = -(K_zs zs + K_zu) must equal -ks (zs - 1)
        K = d.K.ravel()
        zs = (P45.ks + K[3]) / (P45.ks - K[1])
        assert roads.steady_state(absolute, "zt")["travel"] == pytest.approx(zs - 1.0, rel=1e-9)
    with pytest.raises(ParameterError, match="coordinates"):
        qc.plant_45(P45, "relative")


def test_45_formulations_are_the_same_closed_loops():
    """The weights act on different states, yet every loop is stable with the same slowest
    pole, and the plant alone is the same car in both formulations."""
    for name in qc.LQR_WEIGHTS:
        a, p = (qc.lqr_design_45(name, P45, coords).poles for coords in ("absolute", "physical"))
        assert np.max(a.real) < 0 and np.max(a.real) == pytest.approx(np.max(p.real), rel=1e-6)
    t = roads.CLAIM_T
    a = roads.road_step_response(qc.passive_45(P45), t, "travel", "displacement")
    p = roads.road_step_response(qc.passive_45(P45, "physical"), t, "travel", "displacement")
    np.testing.assert_allclose(a.y, p.y, atol=1e-9)
    assert a.final == pytest.approx(0.0, abs=1e-12) and p.final == 0.0


def test_resolved_road_response_is_the_road_response_on_a_resolving_grid():
    sys = qc.passive_46()
    for road in ("velocity", "displacement"):
        r = roads.resolved_road_response(sys, 1.0, 500.0, "travel", road)
        np.testing.assert_allclose(r.response, roads.road_frequency_response(sys, r.frequency, "travel", road),
                                   rtol=1e-10)
        assert r.resolved and r.highest_peak().magnitude >= np.max(np.abs(
            roads.road_frequency_response(sys, fr.log_grid(1.0, 500.0, 400), "travel", road)))
    with pytest.raises(ParameterError, match="road"):
        roads.resolved_road_response(qc.passive_45(), 1.0, 500.0, "travel", "velocity")


def test_settling_time():
    t = np.linspace(0.0, 10.0, 10001)
    r = SimpleNamespace(t=t, y=np.exp(-t), final=0.0)
    assert roads.settling_time(r) == pytest.approx(-np.log(0.02), abs=2e-3)
    with pytest.raises(ParameterError, match="not settled"):
        roads.settling_time(SimpleNamespace(t=t[:100], y=np.exp(-t[:100]), final=0.0))


# ------------------------------------------------------------------ bad input

@pytest.mark.parametrize("cls, base, field, bad", [
    (qc.SmartSuspensionParameters, P44, "ms", 0.0),
    (qc.SmartSuspensionParameters, P44, "mu", -360.0),
    (qc.SmartSuspensionParameters, P44, "kt", float("nan")),
    (qc.SmartSuspensionParameters, P44, "bs", -1.0),
    (qc.SmartSuspensionParameters, P44, "bt", "100"),
    (qc.LQRSuspensionParameters, P45, "ks", 0.0),
    (qc.LQRSuspensionParameters, P45, "cst", float("inf")),
    (qc.LQRSuspensionParameters, P45, "mt", -730.0),
    (qc.TurkayAkcayParameters, P46, "mu", True),
    (qc.TurkayAkcayParameters, P46, "ct", -980.0),
])
def test_bad_parameters_raise_naming_the_field(cls, base, field, bad):
    with pytest.raises(ParameterError, match=rf"{cls.__name__}\.{field}"):
        base.replace(**{field: bad})


@pytest.mark.parametrize("make, field", [
    (lambda: qc.VariableElements(v=-1.0, v1=0.0, v2=0.0), "v"),
    (lambda: qc.semi_active_44(P44, v=-5.0), "v"),
    (lambda: qc.smart_44(P44, v1=10.0, v2=float("nan")), "v2"),
    (lambda: qc.SuspensionLQRWeights(1.0, 1.0, 1.0, 1.0, 0.0), "r"),
    (lambda: qc.SuspensionLQRWeights(-1.0, 1.0, 1.0, 1.0, 1.0), "q1"),
    (lambda: qc.H2Weights(rho_travel=-1.0, rho_tyre=1.0), "rho_travel"),
])
def test_bad_settings_raise_naming_the_field(make, field):
    with pytest.raises(ParameterError, match=rf"\.{field} must be"):
        make()


def test_bad_choices_raise():
    with pytest.raises(ParameterError, match="passive"):
        qc.suspension_44("active")
    with pytest.raises(ParameterError, match="road"):
        roads.road_frequency_response(qc.passive_44(), [1.0], "travel", "acceleration")
    with pytest.raises(ParameterError, match="ramp"):
        roads.road_step_response(qc.passive_45(), [0.0, 1.0], "travel", "velocity")
    with pytest.raises(ParameterError, match="outputs"):
        roads.road_frequency_response(qc.passive_44(), [1.0], "zs")
    with pytest.raises(ParameterError, match="model must be"):
        sy.derived_matrices("[47]")


# ------------------------------------------------------------------- the audit

def test_every_erratum_holds():
    ids = [e.id for e in er.ERRATA]
    assert len(ids) == len(set(ids))
    for e in er.ERRATA:
        assert e.holds(), e.id


def test_printed_matrices_differ_exactly_where_an_erratum_says_so():
    matrix_errata = [e for e in er.ERRATA if e.location.startswith("Eq. 5.")]
    disagreeing = []
    for m in er.MATRIX_AUDIT:
        agrees = m.agrees()
        assert agrees is (not differs(m.printed(), m.derived()))   # cancel = simplify
        if not agrees:
            disagreeing.append(m)
            # an erratum records this very matrix
            assert any(e.location == m.location and e.printed() == m.printed()
                       and e.derived() == m.derived() for e in matrix_errata), (m.location, m.name)
    assert len(disagreeing) == len(matrix_errata)


def test_eq_5_17_differs_only_in_the_sprung_damping_entry():
    d = sy.derived_matrices("[45]")["A"] - sy.printed_matrices("[45]")["A"]
    nonzero = [(i, j) for i in range(4) for j in range(4) if not (d[i, j]).equals(0)]
    assert nonzero == [(0, 0)]


# ------------------------------------------------------------------ the ledger

def test_every_chapter_5_value_has_a_reproducer():
    keys = {pv.key for pv in printed_values("section_5")}
    assert keys and keys <= set(rp.REPRODUCERS)
    assert {k for k in rp.REPRODUCERS if k.startswith("section_5")} == keys


def test_chapter_5_ledger_rows_are_computed():
    pv = printed_values("section_5_2_2.[45].resonance")[0]
    assert isinstance(rp.REPRODUCERS[pv.key](pv), Reproduction)
    rows = {r.key: r for r in ledger(printed_values("section_5"))}
    for r in rows.values():
        assert math.isfinite(r.reproduced)
        assert r.tolerance > 0 or r.form != "number"
        assert r.status in reproduction.STATUSES
    # the paper's [44] band holds the plant's two resonances, computed independently
    body, wheel = body_wheel_hz(P44)
    low = rows["section_5_1_5.[44].paper_resonance_band_low"]
    assert low.status == "consistent" and low.admits[0] <= body and wheel <= low.admits[1]


def test_claim_checks_evaluate_their_criterion():
    checks = claims.claim_checks()
    assert len(checks) > 10
    by_quantity = {c.quantity: c for c in checks}
    lqr = by_quantity["largest real part of the LQR C closed-loop poles"]
    assert lqr.holds is (lqr.value > 0) and lqr.value < 0
