"""Modal analysis (eq. 4.18-4.45): normalisation, limits, agreement with the exact model."""

import control as ct
import numpy as np
import pytest

from lg_avc.core import avc
from lg_avc.core import modal
from lg_avc.core import parameters
from lg_avc.core import resolved as rs
from lg_avc.core import validation

CASES = parameters.CASES


def upper_by_frequency(poles):
    """Poles in the upper half plane, sorted by frequency."""
    return rs.oscillatory_roots(poles)


@pytest.mark.parametrize("case", CASES)
def test_modes_are_mass_normalised_and_diagonalise_k(case):
    p = parameters.TABLE_4_1[case]
    modes = modal.undamped_modes(p)
    Phi, w = modes.shapes, modes.frequencies
    np.testing.assert_allclose(Phi.T @ avc.mass_matrix(p) @ Phi, np.eye(2), atol=1e-12)   # eq. 4.30
    np.testing.assert_allclose(Phi.T @ avc.stiffness_matrix(p) @ Phi, np.diag(w ** 2),
                               rtol=1e-10, atol=1e-9)                                       # eq. 4.31
    assert np.all(np.diff(w) > 0) and np.all(Phi[1] > 0)
    # each mode solves the undamped eigenproblem
    K, M = avc.stiffness_matrix(p), avc.mass_matrix(p)
    for k in range(2):
        np.testing.assert_allclose(K @ Phi[:, k], w[k] ** 2 * M @ Phi[:, k], rtol=1e-10)


@pytest.mark.parametrize("case", CASES)
def test_modal_model_without_damping_equals_the_exact_undamped_model(case):
    p = parameters.TABLE_4_1[case].replace(c=0.0)
    s = np.array([0.7j, 2.0j, 5.5j, 9.0j, 30.0j])
    np.testing.assert_allclose(modal.modal_state_space(p, zeta=0.0)(s), avc.avc_state_space(p)(s),
                               rtol=1e-9)


@pytest.mark.parametrize("case", CASES)
def test_modal_model_has_the_assumed_damping(case):
    p = parameters.TABLE_4_1[case]
    upper = upper_by_frequency(modal.modal_state_space(p, zeta=[0.02, 0.05]).poles())
    zeta = -upper.real / np.abs(upper)
    np.testing.assert_allclose(np.sort(np.abs(upper)), modal.undamped_modes(p).frequencies, rtol=1e-12)
    np.testing.assert_allclose(zeta, [0.02, 0.05], rtol=1e-10)


def test_real_damper_is_not_proportional():
    zeta, coupling = modal.modal_damping_ratios("3BM")
    assert abs(coupling) > 1e-3              # C is not diagonalised by the undamped modes
    assert zeta[0] < 1e-3 < 0.02 < zeta[1]   # in-phase mode nearly undamped
    # light damping: the modal damping ratios predict the exact poles' damping to first order
    upper = upper_by_frequency(avc.avc_state_space("3BM").poles())
    np.testing.assert_allclose(-upper.real / np.abs(upper), zeta, rtol=0.05)


@pytest.mark.parametrize("case", CASES)
def test_complex_modes_are_the_poles_and_solve_the_ode(case):
    ss = avc.avc_state_space(case)
    modes = modal.complex_modes(ss)
    np.testing.assert_allclose(modes.eigenvalues, upper_by_frequency(ss.poles()), rtol=1e-10)
    for k in range(2):
        v, lam = modes.eigenvectors[:, k], modes.eigenvalues[k]
        np.testing.assert_allclose(ss.A @ v, lam * v, atol=1e-10)
        assert np.isclose(np.max(np.abs(modes.output_shapes[:, k])), 1.0)
        # 2 Re(v e^{lambda t}) is a real free motion: compare with the simulated one
        t = np.linspace(0.0, 3.0, 31)
        x0 = 2.0 * v.real
        expected = ct.initial_response(ss, T=t, X0=x0).outputs
        np.testing.assert_allclose(2.0 * modal.complex_mode_motion(modes, k, t).real, expected,
                                   atol=1e-6)


@pytest.mark.parametrize("case", CASES)
def test_free_response_is_a_sum_of_complex_modes(case):
    """x0 = V a in the eigenvectors of A: y(t) = sum_i a_i e^{lambda_i t} C v_i (eq. 4.18-4.24)."""
    ss = avc.avc_state_space(case)
    t = np.linspace(0.0, 10.0, 201)
    x0 = np.array([0.01, -0.02, 0.03, 0.0])
    modes = modal.complex_modes(ss)
    V = np.hstack([modes.eigenvectors, modes.eigenvectors.conj()])
    a = np.linalg.solve(V, x0)[:2]           # a real x0 has conjugate coefficients
    y = sum(2.0 * (a[k] * modal.complex_mode_motion(modes, k, t)).real for k in range(2))
    np.testing.assert_allclose(y, ct.initial_response(ss, T=t, X0=x0).outputs, atol=1e-7)


def test_principal_coordinates_give_the_exact_free_response_without_damping():
    """x_p = Phi^T M z (eq. 4.30): with c = 0 and zeta = 0 the modal model is exact."""
    p = parameters.TABLE_4_1["5BM"].replace(c=0.0)
    t = np.linspace(0.0, 8.0, 161)
    z0 = np.array([0.002, 0.01, -0.004, 0.0])
    T = modal.undamped_modes(p).shapes.T @ avc.mass_matrix(p)
    xp, vp = T @ z0[[0, 2]], T @ z0[[1, 3]]
    modal_ss = modal.modal_state_space(p, zeta=0.0)
    np.testing.assert_allclose(
        ct.initial_response(modal_ss, T=t, X0=[xp[0], vp[0], xp[1], vp[1]]).outputs,
        ct.initial_response(avc.avc_state_space(p), T=t, X0=z0).outputs, atol=1e-9)


def test_complex_modes_reject_overdamped_systems():
    with pytest.raises(validation.ParameterError, match="conjugate pair"):
        modal.complex_modes(avc.avc_state_space(parameters.TABLE_4_1["3BM"].replace(c=1e4)))
