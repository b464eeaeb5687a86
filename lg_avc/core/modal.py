"""Modal analysis of the AVC model: section 4.3.2-4.4 (eq. 4.18-4.45).

Two routes, as in the thesis:

* **Complex modes** (non-proportional damping, eq. 4.18-4.24): eigenvalues and
  eigenvectors of the full state matrix ``A``; each conjugate pair combines
  into a real motion ``2 e^{sigma t} Re(x_m e^{j omega t})``.
* **Real (undamped) modes** (eq. 4.28-4.31): the generalised eigenproblem
  ``K phi = omega^2 M phi`` with mass-normalised shapes, then the
  proportional-damped modal state space of eq. 4.41-4.45 with an assumed
  modal damping ratio, back-transformed to ``z1``, ``z2``.

The thesis's eq. 4.40-4.44 are copied from a textbook example with a rigid
body mode (``x_p1'' = -F_p1``); this model is grounded through ``k1`` and
``k3`` and has **two elastic modes**, which is what is built here.
"""

from __future__ import annotations

import control as ct
import dataclasses
import numpy as np
import scipy.linalg

from lg_avc.assumptions import DAMPING_RATIO
from lg_avc.core.avc import AVC_INPUTS, AVC_OUTPUTS, INPUT_SCALINGS, damping_matrix, force_matrix, mass_matrix, stiffness_matrix
from lg_avc.core.parameters import AVCParameters, CASE_RULE, get_case
from lg_avc.core.validation import Rule, STATE_SPACE_RULE, array, checked, choice, instance, integer, reject

__all__ = ["UndampedModes", "undamped_modes", "modal_damping_ratios", "modal_state_space", "ComplexModes", "complex_modes", "complex_mode_motion", "free_response", "modal_free_response"]


@dataclasses.dataclass(frozen=True)
class UndampedModes:
    """Undamped natural frequencies and mass-normalised mode shapes.

    Attributes
    ----------
    frequencies : ndarray, shape (2,)
        Natural frequencies ``omega_i``, rad/s, ascending.
    shapes : ndarray, shape (2, 2)
        Column ``i`` is mode ``i`` in physical coordinates ``(z1, z2)``,
        scaled so that ``shapes.T @ M @ shapes = I`` (eq. 4.30) and
        ``shapes.T @ K @ shapes = diag(omega**2)`` (eq. 4.31). Sign
        convention: the ``z2`` (LG) entry of each mode is positive.
    """

    frequencies: np.ndarray
    shapes: np.ndarray


@checked(p=CASE_RULE)
def undamped_modes(p: AVCParameters | str) -> UndampedModes:
    """Solve ``K phi = omega^2 M phi`` (section 4.4.1-4.4.3)."""
    p = get_case(p)
    eigenvalues, shapes = scipy.linalg.eigh(stiffness_matrix(p), mass_matrix(p))
    shapes = shapes * np.where(shapes[1] < 0, -1.0, 1.0)[None, :]
    return UndampedModes(np.sqrt(eigenvalues), shapes)


@checked(p=CASE_RULE)
def modal_damping_ratios(p: AVCParameters | str) -> tuple[np.ndarray, np.ndarray]:
    """Damping that the physical damper ``c`` gives each undamped mode.

    Returns
    -------
    zeta : ndarray, shape (2,)
        ``diag(Phi^T C Phi) / (2 omega)``, the equivalent modal damping ratios.
    coupling : float
        The off-diagonal term of ``Phi^T C Phi`` (1/s). Non-zero means the
        damping is not proportional, so the modal model of eq. 4.41-4.45 is
        an approximation.
    """
    p = get_case(p)
    modes = undamped_modes(p)
    Cp = modes.shapes.T @ damping_matrix(p) @ modes.shapes
    return np.diag(Cp) / (2.0 * modes.frequencies), Cp[0, 1]


def _zeta_vector(zeta) -> np.ndarray:
    zeta = np.broadcast_to(_ZETA_ARRAY.test(zeta), (2,))
    return zeta


_ZETA_ARRAY = array(ge=0)
#: A modal damping ratio >= 0, or one per mode.
_ZETA = Rule("a finite damping ratio >= 0, or a pair of them (one per mode)", _zeta_vector)


@checked(p=CASE_RULE, zeta=_ZETA, input_scaling=choice(INPUT_SCALINGS))
def modal_state_space(
    p: AVCParameters | str, zeta=DAMPING_RATIO.value, input_scaling: str = "thesis"
) -> ct.StateSpace:
    """Proportional-damped modal state space, eq. 4.41-4.45, two elastic modes.

    Principal coordinates ``x_p = Phi^T M z``; each mode obeys
    ``x_pi'' + 2 zeta_i omega_i x_pi' + omega_i^2 x_pi = F_pi`` with
    ``F_p = Phi^T Bf u`` (eq. 4.41). The outputs are back-transformed to
    physical coordinates, ``z = Phi x_p``.

    Parameters
    ----------
    p : AVCParameters or str
    zeta : float or sequence of 2 floats
        Modal damping ratio(s); default :data:`lg_avc.assumptions.DAMPING_RATIO`.
    input_scaling : {"thesis", "newton"}

    Returns
    -------
    control.StateSpace
        States ``(x_p1, x_p1', x_p2, x_p2')``, inputs ``F1``, ``F2``,
        outputs ``z1``, ``z2`` (m).
    """
    p = get_case(p)
    zeta = _zeta_vector(zeta)
    modes = undamped_modes(p)
    w, Phi = modes.frequencies, modes.shapes
    Fp = Phi.T @ force_matrix(p, input_scaling)
    A = np.zeros((4, 4))
    B = np.zeros((4, 2))
    C = np.zeros((2, 4))
    for i in range(2):
        A[2 * i, 2 * i + 1] = 1.0
        A[2 * i + 1, 2 * i] = -w[i] ** 2
        A[2 * i + 1, 2 * i + 1] = -2.0 * zeta[i] * w[i]
        B[2 * i + 1] = Fp[i]
        C[:, 2 * i] = Phi[:, i]
    return ct.ss(A, B, C, np.zeros((2, 2)), inputs=list(AVC_INPUTS), outputs=list(AVC_OUTPUTS),
                 states=["xp1", "xp1_dot", "xp2", "xp2_dot"], name="avc_modal")


@dataclasses.dataclass(frozen=True)
class ComplexModes:
    """Eigen-solution of the state matrix, eq. 4.18-4.23.

    Attributes
    ----------
    eigenvalues : ndarray, shape (n_pairs,)
        One eigenvalue ``sigma + j omega`` (omega > 0) per conjugate pair,
        sorted by ``omega``; 1/s (real part) and rad/s (imaginary part).
    eigenvectors : ndarray, shape (n_states, n_pairs)
        Matching eigenvectors of ``A``.
    output_shapes : ndarray, shape (n_outputs, n_pairs)
        ``C @ eigenvectors``: the mode in the output (physical) coordinates
        ``z1``, ``z2``. Both are scaled so that the output entry of largest
        modulus equals 1 ("normalise the eigenvector entries to unity",
        section 4.3.4).
    """

    eigenvalues: np.ndarray
    eigenvectors: np.ndarray
    output_shapes: np.ndarray


@checked(sys=STATE_SPACE_RULE)
def complex_modes(sys: ct.StateSpace) -> ComplexModes:
    """Complex eigenvalues and eigenvectors of ``sys.A`` (eq. 4.21-4.23).

    Parameters
    ----------
    sys : control.StateSpace
        For example :func:`lg_avc.avc_state_space` or
        :func:`modal_state_space` (whose outputs are back-transformed to the
        physical coordinates).

    Raises
    ------
    ParameterError
        If ``A`` has a real eigenvalue (an overdamped mode), which does not
        form a conjugate pair.
    """
    values, vectors = np.linalg.eig(sys.A)
    upper = values.imag > 0
    if 2 * np.count_nonzero(upper) != values.size:
        reject("complex_modes", "sys", "a system whose modes are all underdamped (every "
               "eigenvalue in a conjugate pair)", np.round(values, 6))
    values, vectors = values[upper], vectors[:, upper]
    order = np.argsort(values.imag)
    values, vectors = values[order], vectors[:, order]
    shapes = sys.C @ vectors
    pivot = shapes[np.argmax(np.abs(shapes), axis=0), np.arange(values.size)]
    return ComplexModes(values, vectors / pivot, shapes / pivot)


@checked(modes=instance(ComplexModes), mode=integer(ge=0), t=array(ndim=1))
def complex_mode_motion(modes: ComplexModes, mode: int, t: np.ndarray) -> np.ndarray:
    """Rotating complex motion ``e^{lambda t} x_m`` of one mode (eq. 4.19).

    Its real and imaginary parts are the "complex components" of Figures 4.9
    and 4.10; the observable real motion of the conjugate pair is
    ``2 * complex_mode_motion(...).real`` (eq. 4.24, which the thesis prints
    without the ``e^{j omega t}`` factor).

    Returns
    -------
    ndarray, shape (n_outputs, len(t)), complex
        Output (physical displacement) entries, per unit modal amplitude.
    """
    if not mode < modes.eigenvalues.size:
        reject("complex_mode_motion", "mode", f"an integer in 0..{modes.eigenvalues.size - 1}", mode)
    return modes.output_shapes[:, mode, None] * np.exp(modes.eigenvalues[mode] * t)[None, :]


@checked(sys=STATE_SPACE_RULE, x0=array(ndim=1), t=array(ndim=1))
def free_response(sys: ct.StateSpace, x0, t: np.ndarray) -> np.ndarray:
    """Free (unforced) response ``C e^{A t} x0`` as a sum of complex modes.

    ``x0 = V a`` is expanded in the eigenvectors of ``A``; the response is
    ``sum_i a_i e^{lambda_i t} C v_i``, which is real up to rounding.

    Returns
    -------
    ndarray, shape (n_outputs, len(t))
    """
    if x0.shape != (sys.nstates,):
        reject("free_response", "x0", f"a vector of {sys.nstates} finite initial states", x0)
    values, vectors = np.linalg.eig(sys.A)
    a = np.linalg.solve(vectors, x0)
    y = (sys.C @ vectors) @ (a[:, None] * np.exp(np.outer(values, np.asarray(t, dtype=float))))
    return y.real


@checked(p=CASE_RULE, z0=array(shape=(4,)), t=array(ndim=1), zeta=_ZETA)
def modal_free_response(p: AVCParameters | str, z0, t: np.ndarray,
                        zeta=DAMPING_RATIO.value) -> np.ndarray:
    """Free response of the proportional-damped modal model (Figures 4.13, 4.14).

    The physical initial state ``z0 = (z1, z1', z2, z2')`` is transformed to
    principal coordinates with ``x_p = Phi^T M z`` (section 4.4.4 step 2),
    propagated in the modal state space and back-transformed.
    """
    p = get_case(p)
    modes = undamped_modes(p)
    T = modes.shapes.T @ mass_matrix(p)
    xp_pos = T @ z0[[0, 2]]
    xp_vel = T @ z0[[1, 3]]
    x0 = np.array([xp_pos[0], xp_vel[0], xp_pos[1], xp_vel[1]])
    return free_response(modal_state_space(p, zeta), x0, t)
