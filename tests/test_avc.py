"""Physics of the 2-DOF AVC model (eq. 4.1-4.17) and the before-AVC model (App. A)."""

import control as ct
import numpy as np
import pytest
from helpers import random_avc_parameters

from lg_avc.core import avc
from lg_avc.core import modal
from lg_avc.core import parameters

CASES = parameters.CASES
RNG = np.random.default_rng(20090601)


def by_frequency(z):
    """Sort complex numbers by imaginary then real part (robust to rounding noise)."""
    z = np.asarray(z)
    return z[np.lexsort((np.round(z.real, 9), np.round(z.imag, 9)))]


def random_parameters(n=5):
    return random_avc_parameters(n, seed=20090601)


ALL = [parameters.TABLE_4_1[c] for c in CASES] + list(random_parameters())


@pytest.mark.parametrize("p", ALL)
def test_state_derivative_is_the_eom(p):
    """A x + B u equals the accelerations of eq. 4.10 at random states and inputs."""
    ss = avc.avc_state_space(p)
    for _ in range(5):
        x = RNG.normal(size=4)
        u = RNG.normal(size=2)
        z1, v1, z2, v2 = x
        a1 = (-p.F1 * u[0] - p.c * v1 + p.c * v2 - (p.k1 + p.k2) * z1 + p.k2 * z2) / p.M1
        a2 = (p.F2 * u[1] + p.c * v1 - p.c * v2 + p.k2 * z1 - (p.k2 + p.k3) * z2) / p.M2
        np.testing.assert_allclose(ss.A @ x + ss.B @ u, [v1, a1, v2, a2], rtol=1e-12, atol=1e-12)
    np.testing.assert_array_equal(ss.C, [[1, 0, 0, 0], [0, 0, 1, 0]])
    np.testing.assert_array_equal(ss.D, np.zeros((2, 2)))


def test_thesis_input_scaling_and_names():
    p = parameters.TABLE_4_1["5BM"]
    ss = avc.avc_state_space(p)
    assert ss.input_labels == ["F1", "F2"] and ss.output_labels == ["z1", "z2"]
    assert ss.state_labels == ["z1", "z1_dot", "z2", "z2_dot"]
    assert np.isclose(ss.B[1, 0], -p.F1 / p.M1) and np.isclose(ss.B[3, 1], p.F2 / p.M2)
    assert ss.B[1, 1] == 0 and ss.B[3, 0] == 0
    newton = avc.avc_state_space(p, "newton")
    np.testing.assert_allclose(newton.B[[1, 3]], [[-1 / p.M1, 0], [0, 1 / p.M2]])
    G = avc.avc_transfer_matrix(p)
    assert G.input_labels == ["F1", "F2"] and G.output_labels == ["z1", "z2"]


@pytest.mark.parametrize("scaling", avc.INPUT_SCALINGS)
@pytest.mark.parametrize("p", ALL)
def test_transfer_matrix_equals_state_space(p, scaling):
    s = np.array([0.3j, 1.7j, 2.9j, 6.5j, 11.0j, 40.0j, -0.5 + 3.0j, 0.2 - 1.0j])
    G = avc.avc_transfer_matrix(p, scaling)(s)
    S = avc.avc_state_space(p, scaling)(s)
    np.testing.assert_allclose(G, S, rtol=1e-9)


@pytest.mark.parametrize("p", ALL)
def test_eigenvalues_are_roots_of_the_derived_denominator(p):
    eig = by_frequency(np.linalg.eigvals(avc.avc_state_space(p).A))
    roots = by_frequency(np.roots(avc.characteristic_polynomial(p)))
    np.testing.assert_allclose(eig, roots, rtol=1e-9, atol=1e-12)
    G = avc.avc_transfer_matrix(p)
    for i in range(2):
        for j in range(2):
            np.testing.assert_allclose(by_frequency(G[i, j].poles()), roots, rtol=1e-8)


def test_denominator_coefficients_from_the_matrices():
    """det(M s^2 + C s + K) term by term (the printed eq. 4.8 differs; see errata)."""
    p = parameters.TABLE_4_1["3BM"]
    M1, M2, k1, k2, k3, c = p.M1, p.M2, p.k1, p.k2, p.k3, p.c
    expected = [M1 * M2, c * (M1 + M2), M1 * (k2 + k3) + M2 * (k1 + k2), c * (k1 + k3),
                (k1 + k2) * (k2 + k3) - k2 ** 2]
    np.testing.assert_allclose(avc.characteristic_polynomial(p), expected, rtol=1e-12)


@pytest.mark.parametrize("p", ALL)
def test_undamped_limit_puts_every_pole_on_the_imaginary_axis(p):
    poles = avc.avc_state_space(p.replace(c=0.0)).poles()
    assert np.max(np.abs(poles.real)) < 1e-9 * np.max(np.abs(poles))
    w = np.sort(np.abs(poles.imag))[::2]
    np.testing.assert_allclose(w, modal.undamped_modes(p).frequencies, rtol=1e-9)


@pytest.mark.parametrize("p", ALL)
def test_damped_model_is_stable(p):
    assert np.all(avc.avc_state_space(p).poles().real < 0)


@pytest.mark.parametrize("p", ALL)
def test_static_gain_is_the_static_solution(p):
    K = avc.stiffness_matrix(p)
    expected = np.linalg.solve(K, np.diag([-p.F1, p.F2]))
    np.testing.assert_allclose(avc.avc_transfer_matrix(p)(0), expected, rtol=1e-10)
    np.testing.assert_allclose(avc.avc_state_space(p)(0), expected, rtol=1e-10)
    newton = avc.avc_transfer_matrix(p, "newton")(0)
    np.testing.assert_allclose(K @ np.real(newton), np.diag([-1.0, 1.0]), atol=1e-12)


@pytest.mark.parametrize("case", CASES)
def test_before_avc_natural_frequency(case):
    p = parameters.TABLE_4_1[case]
    w_n = np.sqrt(p.k3 / p.M2)
    for sys in (avc.before_avc_state_space(p), avc.before_avc_transfer_function(p)):
        np.testing.assert_allclose(np.sort(sys.poles().imag), [-w_n, w_n], rtol=1e-12)
        assert np.allclose(sys.poles().real, 0.0)
        np.testing.assert_allclose(sys(0), p.F2 / p.k3, rtol=1e-12)
    s = np.array([0.5j, 3.0j, 9.0j])
    np.testing.assert_allclose(avc.before_avc_state_space(p)(s),
                               avc.before_avc_transfer_function(p)(s), rtol=1e-12)
    np.testing.assert_allclose(avc.before_avc_transfer_function(p)(s), p.F2 / (p.M2 * s ** 2 + p.k3),
                               rtol=1e-12)


@pytest.mark.parametrize("case", CASES)
def test_decoupled_masses_reduce_to_the_before_avc_model(case):
    """With k2 -> 0 and c = 0 the LG no longer feels the LM: z22 is eq. A.3."""
    p = parameters.TABLE_4_1[case]
    decoupled = p.replace(k2=1e-12, c=0.0)
    s = np.array([0.4j, 1.3j, 5.0j, 20.0j])
    G = avc.avc_transfer_matrix(decoupled)
    np.testing.assert_allclose(G[1, 1](s), avc.before_avc_transfer_function(p)(s), rtol=1e-9)
    np.testing.assert_allclose(G[0, 0](s), -p.F1 / (p.M1 * s ** 2 + p.k1), rtol=1e-9)
    assert np.max(np.abs(G[0, 1](s))) < 1e-9 * np.max(np.abs(G[1, 1](s)))


def test_z22_zeros_are_the_lm_branch_dynamic_stiffness():
    """z22 = (M1 s^2 + c s + k1 + k2) F2 / Den (Cramer's rule on eq. 4.7)."""
    for p in ALL:
        zeros = avc.avc_transfer_matrix(p)[1, 1].zeros()
        np.testing.assert_allclose(by_frequency(zeros),
                                   by_frequency(np.roots([p.M1, p.c, p.k1 + p.k2])), rtol=1e-9)
        np.testing.assert_allclose(avc.avc_transfer_matrix(p)[0, 1].zeros(), [-p.k2 / p.c], rtol=1e-9)


@pytest.mark.parametrize("case", ["3BM", "5BM"])
def test_root_locus_in_c_is_exact(case):
    """Den(s; c) = Den(s; 0) + c N(s), N(s) = (M1 + M2) s^3 + (k1 + k3) s: the poles for a
    damping rate c are the closed-loop poles of N / Den(s; 0) under the gain c."""
    p = parameters.TABLE_4_1[case]
    N = np.array([0.0, p.M1 + p.M2, 0.0, p.k1 + p.k3, 0.0])
    den0 = avc.characteristic_polynomial(p.replace(c=0.0))
    L = ct.tf(N[1:], den0)
    gains = np.array([0.0, 0.5, p.c, 30.0, 300.0])
    direct = avc.poles_over_damping(p, gains)
    for g, row in zip(gains, direct):
        np.testing.assert_allclose(avc.characteristic_polynomial(p.replace(c=g)), den0 + g * N,
                                   rtol=1e-12, atol=1e-9)
        eig = by_frequency(np.linalg.eigvals(avc.avc_state_space(p.replace(c=g)).A))
        closed = by_frequency(ct.feedback(g * L, 1).poles()) if g else by_frequency(L.poles())
        np.testing.assert_allclose(by_frequency(row), eig, rtol=1e-8, atol=1e-10)
        np.testing.assert_allclose(closed, eig, rtol=1e-6, atol=1e-8)
    # c -> infinity: the masses lock together at sqrt((k1 + k3) / (M1 + M2)).
    w_locked = np.sqrt((p.k1 + p.k3) / (p.M1 + p.M2))
    np.testing.assert_allclose(np.sort(np.abs(L.zeros())), [0.0, w_locked, w_locked], atol=1e-9)
    far = avc.poles_over_damping(p, np.array([1e4]))[0]   # about the largest c AVCParameters allows
    assert np.min(np.abs(np.abs(far) - w_locked)) < 1e-5


def test_the_best_damper_leaves_the_in_phase_mode_lightly_damped():
    """The slowest decay over c has an interior optimum; no c damps every mode to 2 %."""
    p = parameters.TABLE_4_1["3BM"]
    c = np.logspace(-1, 4, 600)
    poles = avc.poles_over_damping(p, c)
    slowest = (-poles.real).min(axis=1)
    k = int(np.argmax(slowest))
    assert 0 < k < c.size - 1
    assert slowest[k] >= slowest[k - 1] and slowest[k] >= slowest[k + 1]
    oscillatory = np.abs(poles.imag) > 1e-9 * np.abs(poles)
    least = np.where(oscillatory, -poles.real / np.abs(poles), np.inf).min(axis=1)
    assert np.max(least[np.isfinite(least)]) < 0.02
