"""Modal analysis of the AVC model, sections 4.3.2-4.4 (eq. 4.18-4.45).

* Complex modes (non-proportional damping, eq. 4.18-4.24): eigenvalues and eigenvectors of
  the state matrix ``A``.
* Real (undamped) modes (eq. 4.28-4.31): ``K phi = omega^2 M phi`` with mass-normalised
  shapes, and the proportional-damped modal state space of eq. 4.41-4.45 with an assumed
  modal damping ratio. The model is grounded through ``k1`` and ``k3``: two elastic modes,
  not the rigid-body mode of the printed eq. 4.40-4.44.
"""

from __future__ import annotations

import control as ct
import dataclasses
import numpy as np
import scipy.linalg

from lg_avc.assumptions import DAMPING_RATIO
from lg_avc.core.avc import INPUT_SCALINGS, damping_matrix, force_matrix, mass_matrix, stiffness_matrix
from lg_avc.core.parameters import AVCParameters, CASE_RULE, get_case
from lg_avc.core.validation import Rule, STATE_SPACE_RULE, array, checked, choice, reject

__all__ = ["undamped_modes", "modal_damping_ratios", "modal_state_space", "complex_modes", "complex_mode_motion"]


@dataclasses.dataclass(frozen=True)
class _UndampedModes:
    """``frequencies`` (rad/s, ascending) and ``shapes`` (kg^-1/2; column ``i`` is mode ``i`` in
    ``(z1, z2)``, its z2 entry positive)."""

    frequencies: np.ndarray
    shapes: np.ndarray


def undamped_modes(p: AVCParameters | str) -> _UndampedModes:
    """Natural frequencies (rad/s) and mass-normalised shapes of ``K phi = omega^2 M phi``
    (eq. 4.28-4.31): ``shapes.T @ M @ shapes = I``, ``shapes.T @ K @ shapes = diag(omega**2)``."""
    p = get_case(p)
    eigenvalues, shapes = scipy.linalg.eigh(stiffness_matrix(p), mass_matrix(p))
    shapes = shapes * np.where(shapes[1] < 0, -1.0, 1.0)[None, :]
    return _UndampedModes(np.sqrt(eigenvalues), shapes)


def modal_damping_ratios(p: AVCParameters | str) -> tuple[np.ndarray, float]:
    """The damping ratios ``diag(Phi^T C Phi) / (2 omega)`` the damper ``c`` gives the undamped
    modes, and the off-diagonal of ``Phi^T C Phi`` (1/s), which a proportional model drops."""
    p = get_case(p)
    modes = undamped_modes(p)
    Cp = modes.shapes.T @ damping_matrix(p) @ modes.shapes
    return np.diag(Cp) / (2.0 * modes.frequencies), Cp[0, 1]


_ZETA_ARRAY = array(ge=0)
_ZETA = Rule("a finite damping ratio >= 0, or a pair of them (one per mode)",
             lambda zeta: np.broadcast_to(_ZETA_ARRAY.test(zeta), (2,)))


@checked(p=CASE_RULE, zeta=_ZETA, input_scaling=choice(INPUT_SCALINGS))
def modal_state_space(p: AVCParameters | str, zeta=DAMPING_RATIO.value,
                      input_scaling: str = "thesis") -> ct.StateSpace:
    """Proportional-damped modal state space of the two elastic modes, eq. 4.41-4.45.

    ``x_pi'' + 2 zeta_i omega_i x_pi' + omega_i^2 x_pi = F_pi`` with ``F_p = Phi^T Bf u``,
    outputs back-transformed to ``z = Phi x_p`` (m).

    Parameters
    ----------
    p : AVCParameters or str
    zeta : float or pair of float
        Modal damping ratio(s), default :data:`lg_avc.assumptions.DAMPING_RATIO`.
    input_scaling : {"thesis", "newton"}
    """
    zeta = np.broadcast_to(zeta, (2,))
    modes = undamped_modes(p)
    w, Phi = modes.frequencies, modes.shapes
    Fp = Phi.T @ force_matrix(p, input_scaling)
    A, B, C = np.zeros((4, 4)), np.zeros((4, 2)), np.zeros((2, 4))
    for i in range(2):
        A[2 * i, 2 * i + 1] = 1.0
        A[2 * i + 1, 2 * i] = -w[i] ** 2
        A[2 * i + 1, 2 * i + 1] = -2.0 * zeta[i] * w[i]
        B[2 * i + 1] = Fp[i]
        C[:, 2 * i] = Phi[:, i]
    return ct.ss(A, B, C, np.zeros((2, 2)), inputs=["F1", "F2"], outputs=["z1", "z2"],
                 states=["xp1", "xp1_dot", "xp2", "xp2_dot"], name="avc_modal")


@dataclasses.dataclass(frozen=True)
class _ComplexModes:
    """See :func:`complex_modes`."""

    eigenvalues: np.ndarray
    eigenvectors: np.ndarray
    output_shapes: np.ndarray


@checked(sys=STATE_SPACE_RULE)
def complex_modes(sys: ct.StateSpace) -> _ComplexModes:
    """Complex eigenvalues and eigenvectors of ``sys.A`` (eq. 4.21-4.23).

    One eigenvalue ``sigma + j omega`` (1/s, rad/s, ``omega > 0``) per conjugate pair, by
    frequency, with its eigenvector and output entries ``C v`` scaled so that the largest
    output entry is 1 (section 4.3.4). ``ParameterError`` for a real eigenvalue (an
    overdamped mode).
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
    return _ComplexModes(values, vectors / pivot, shapes / pivot)


def complex_mode_motion(modes: _ComplexModes, mode: int, t) -> np.ndarray:
    """The rotating motion ``e^{lambda t} C x_m`` of one mode (eq. 4.19) at the times ``t`` (s),
    per unit amplitude, shape (n_outputs, len(t)): its parts are the complex components of
    Figures 4.9, 4.10, twice its real part the real motion of the pair (eq. 4.24)."""
    t = np.asarray(t, dtype=float)
    return modes.output_shapes[:, mode, None] * np.exp(modes.eigenvalues[mode] * t)[None, :]
