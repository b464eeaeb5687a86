"""lg_avc.audit.symbolic: the sympy derivations agree with the numeric model and with physics."""

import numpy as np
import pytest
import sympy as sp
from helpers import random_avc_parameters

from lg_avc.core import avc
from lg_avc.core import modal
from lg_avc.audit import errata as er
from lg_avc.audit import symbolic as sy
from lg_avc.studies import methodology as lm

RNG = np.random.default_rng(20090601)


def random_parameters(n=4, seed=20090601):
    return random_avc_parameters(n, seed, signed_forces=True)


def values(p):
    return {"M1": p.M1, "M2": p.M2, "k1": p.k1, "k2": p.k2, "k3": p.k3, "c": p.c,
            "F1": p.F1, "F2": p.F2}


def evaluate(expr, p, **extra):
    """Substitute the parameters of ``p`` (and ``extra``) by symbol name."""
    expr = sp.sympify(expr)
    named = dict(values(p), **extra)
    return expr.subs({f: named[f.name] for f in expr.free_symbols if f.name in named})


@pytest.fixture(scope="module")
def derived():
    return {
        "matrices": sy.avc_matrices(),
        "char": sy.symbolic_characteristic_polynomial(),
        "N": sy.transfer_numerators(),
        "ss_thesis": sy.avc_state_matrices("thesis"),
        "ss_newton": sy.avc_state_matrices("newton"),
    }


def test_matrices_equal_the_numeric_model(derived):
    M, C, K, Bf = derived["matrices"]
    for p in random_parameters():
        np.testing.assert_allclose(np.array(evaluate(M, p), dtype=float), avc.mass_matrix(p))
        np.testing.assert_allclose(np.array(evaluate(C, p), dtype=float), avc.damping_matrix(p))
        np.testing.assert_allclose(np.array(evaluate(K, p), dtype=float), avc.stiffness_matrix(p))
        np.testing.assert_allclose(np.array(Bf, dtype=float), avc.force_matrix(p, "newton"))
    assert M.is_symmetric() and C.is_symmetric() and K.is_symmetric()


def test_characteristic_polynomial_matches_numeric_and_eigenvalues(derived):
    for p in random_parameters():
        poly = sp.Poly(evaluate(derived["char"], p), sy.avc_symbols()["s"])
        coeffs = [float(x) for x in poly.all_coeffs()]
        np.testing.assert_allclose(coeffs, avc.characteristic_polynomial(p), rtol=1e-12)
        roots = np.sort_complex(np.roots(coeffs))
        eig = np.sort_complex(np.linalg.eigvals(avc.avc_state_space(p).A))
        np.testing.assert_allclose(roots, eig, rtol=1e-8, atol=1e-10)


def test_transfer_matrix_matches_numeric_at_random_s(derived):
    s = sy.avc_symbols()["s"]
    G_sym = sy.transfer_numerators(derived["char"])   # Cramer numerators over det(M s^2 + C s + K)
    for p in random_parameters():
        G = avc.avc_transfer_matrix(p, "newton")
        for s0 in RNG.normal(size=3) + 1j * RNG.uniform(0.1, 20.0, 3):
            Gs = np.asarray(G(s0))
            symbolic = np.array(evaluate(G_sym, p).subs(s, s0).evalf(), dtype=complex)
            np.testing.assert_allclose(symbolic, Gs, rtol=1e-10)


def test_transfer_numerators_are_reciprocal_up_to_the_sign_of_f1(derived):
    N = derived["N"]
    assert sp.simplify(N[0, 1] + N[1, 0]) == 0   # z12 = -z21


def test_state_matrices_match_numeric(derived):
    for scaling in ("thesis", "newton"):
        A, B, C, D = derived[f"ss_{scaling}"]
        for p in random_parameters(n=2):
            ss = avc.avc_state_space(p, scaling)
            np.testing.assert_allclose(np.array(evaluate(A, p), dtype=float), ss.A, rtol=1e-12)
            np.testing.assert_allclose(np.array(evaluate(B, p), dtype=float), ss.B, rtol=1e-12)
            np.testing.assert_allclose(np.array(C, dtype=float), ss.C)
            np.testing.assert_allclose(np.array(D, dtype=float), ss.D)


def test_state_derivative_equals_eom_right_hand_side(derived):
    A, B, _, _ = derived["ss_newton"]
    q = sp.symbols("z1 z2", real=True)
    v = sp.symbols("zdot1 zdot2", real=True)
    a = sp.symbols("zddot1 zddot2", real=True)
    S = sy.avc_symbols()
    M1, M2, k1, k2, k3, c, F1, F2 = (S[n] for n in ("M1", "M2", "k1", "k2", "k3", "c", "F1", "F2"))
    eom = [sp.Eq(-F1 - k1 * q[0] + k2 * (q[1] - q[0]) + c * (v[1] - v[0]), M1 * a[0]),  # eq. 4.1
           sp.Eq(F2 - k3 * q[1] - k2 * (q[1] - q[0]) - c * (v[1] - v[0]), M2 * a[1])]  # eq. 4.2
    for p in random_parameters(n=3):
        x = RNG.normal(size=4)
        u = RNG.normal(size=2)
        xdot = np.array(evaluate(A, p), dtype=float) @ x + np.array(evaluate(B, p), dtype=float) @ u
        subs = {q[0]: x[0], v[0]: x[1], q[1]: x[2], v[1]: x[3], S["F1"]: u[0], S["F2"]: u[1]}
        for name, val in values(p).items():
            if name not in ("F1", "F2"):
                subs[S[name]] = val
        acc = sp.solve([eq.subs(subs) for eq in eom], a)
        np.testing.assert_allclose(xdot[[0, 2]], x[[1, 3]])
        np.testing.assert_allclose(xdot[[1, 3]], [float(acc[a[0]]), float(acc[a[1]])], rtol=1e-10)


def test_modal_state_matrices_have_the_damped_modal_poles():
    A, B, C, D = sy.modal_state_matrices()
    w1, w2, z1, z2 = sp.symbols("omega1 omega2 zeta1 zeta2", positive=True)
    vals = {w1: 2.0, w2: 7.0, z1: 0.05, z2: 0.02}
    eig = np.sort_complex(np.linalg.eigvals(np.array(A.subs(vals), dtype=float)))
    expected = []
    for w, z in ((2.0, 0.05), (7.0, 0.02)):
        expected += [-z * w + 1j * w * np.sqrt(1 - z**2), -z * w - 1j * w * np.sqrt(1 - z**2)]
    np.testing.assert_allclose(eig, np.sort_complex(np.array(expected)), rtol=1e-12)
    assert B.shape == (4, 1) and C.shape == (2, 4) and D.shape == (2, 1)


def test_natural_frequency_invariants_match_undamped_modes(derived):
    M, _, K, _ = derived["matrices"]
    total = (M.inv() * K).trace()
    product = er.erratum("eq4_42a_rigid_body_mode").derived()   # det K / det M
    for p in random_parameters():
        w = modal.undamped_modes(p).frequencies
        np.testing.assert_allclose(float(evaluate(total, p)), np.sum(w**2), rtol=1e-12)
        np.testing.assert_allclose(float(evaluate(product, p)), np.prod(w**2), rtol=1e-12)
    assert product.is_positive  # no rigid-body mode for positive stiffnesses


def test_before_avc_forms():
    s = sy.avc_symbols()["s"]
    tf = er.erratum("eqA_3_transfer_function").derived()
    A, B, C, D = sy.modal_state_matrices(before_avc=True)
    for p in random_parameters(n=2):
        num = avc.before_avc_transfer_function(p, "newton")
        s0 = 0.3 + 1.7j
        np.testing.assert_allclose(complex(evaluate(tf, p).subs(s, s0)),
                                   complex(np.asarray(num(s0))), rtol=1e-12)
        eig = np.linalg.eigvals(np.array(evaluate(A, p, zeta=0.0), dtype=float))
        np.testing.assert_allclose(np.sort(eig.imag), [-np.sqrt(p.k3 / p.M2), np.sqrt(p.k3 / p.M2)])
        # modal force times the mass-normalised shape is the physical input column F2/M2
        phi = 1 / np.sqrt(p.M2)
        np.testing.assert_allclose(phi * float(evaluate(B[1, 0], p)),
                                   avc.before_avc_state_space(p).B[1, 0])


def test_hurwitz_and_routh_against_numeric_roots():
    s = sy.avc_symbols()["s"]
    cases = {
        (s + 1) * (s + 2) * (s**2 + s + 4): 0,
        (s - 1) * (s + 2) * (s**2 + s + 4): 1,
        (s + 2) * (s**2 - s + 4): 2,
        (s - 1) * (s - 2) * (s - 3) * (s + 5): 3,
    }
    for poly, rhp in cases.items():
        assert sy.routh_sign_changes(poly, s) == rhp
        roots = np.roots([float(x) for x in sp.Poly(sp.expand(poly), s).all_coeffs()])
        assert np.count_nonzero(roots.real > 0) == rhp
    stable = sy.hurwitz_determinants((s + 1) * (s + 2) * (s + 3), s)
    assert all(d > 0 for d in stable)


def test_derived_polynomial_is_hurwitz_for_all_positive_parameters(derived):
    D = sy.hurwitz_determinants(derived["char"])
    S = sy.avc_symbols()
    assert all(d.is_nonnegative for d in D)
    assert sp.factor(D[2]) == sp.factor(S["c"]**2 * (S["M2"] * S["k1"] - S["M1"] * S["k3"])**2)
    assert sy.routh_sign_changes(derived["char"]) == 0


def test_routh_raises_when_a_sign_is_undecided_or_degenerate():
    s = sy.avc_symbols()["s"]
    a = sp.Symbol("a", real=True)
    with pytest.raises(ValueError, match="not decided"):
        sy.routh_sign_changes(s**2 + a * s + 1, s)
    with pytest.raises(ValueError, match="zero"):
        sy.routh_sign_changes((s + 1) * (s**2 - s + 4), s)  # s^3 + 3 s + 4: a zero entry


def test_air_spring_slope_matches_finite_differences_of_eq_3_2():
    S = sy.air_spring_symbols()
    spring = lm.AirSpring()
    vals = {S["K1"]: spring.K1, S["K2"]: spring.K2, S["l"]: spring.crevice_length,
            S["n"]: spring.polytropic_index}
    F = sp.lambdify(S["x"], sy.symbolic_air_spring_force().subs(vals))
    dF = sp.lambdify(S["x"], er.erratum("eq3_4_linear_spring_slope").derived().subs(vals))
    h = 1e-7
    for x0 in (0.001, 0.01, 0.03):
        assert dF(x0) == pytest.approx((F(x0 + h) - F(x0 - h)) / (2 * h), rel=1e-6)
        assert dF(x0) < 0
