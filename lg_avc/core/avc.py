"""The 2-DOF AVC model of Chapter IV, built from its equations of motion (eq. 4.1-4.5)::

    M q'' + C q' + K q = f,   q = (z1, z2),   f = (-F1 u1, F2 u2)

    M = [[M1, 0], [0, M2]]   C = c [[1, -1], [-1, 1]]   K = [[k1 + k2, -k2], [-k2, k2 + k3]]

The state space (eq. 4.13-4.17), the transfer matrix (eq. 4.9), the characteristic
polynomial (eq. 4.7-4.8) and the before-AVC model (Appendix A) are computed from ``M``,
``C``, ``K``; no printed matrix or polynomial is used.

``input_scaling="thesis"`` puts the Table 4.1 force amplitudes into the input matrix, as
eq. 4.13 does (outputs in m per unit input); ``"newton"`` takes inputs in N, as the
transfer-function plots of section 4.2.5 do.
"""

from __future__ import annotations

import control as ct
import numpy as np

from lg_avc.core.lti import mechanical_state_space
from lg_avc.core.parameters import AVCParameters, CASE_RULE, get_case
from lg_avc.core.validation import array, checked, choice, optional, text

__all__ = ["INPUT_SCALINGS", "AVC_STATES", "mass_matrix", "damping_matrix", "stiffness_matrix", "force_matrix", "avc_state_space", "characteristic_polynomial", "avc_transfer_matrix", "poles_over_damping", "before_avc_state_space", "before_avc_transfer_function"]

#: Valid values of ``input_scaling``.
INPUT_SCALINGS = ("thesis", "newton")
_SCALING = choice(INPUT_SCALINGS)
#: Signal names (eq. 4.11, 4.14): states, inputs, outputs.
AVC_STATES = ("z1", "z1_dot", "z2", "z2_dot")
_INPUTS = ("F1", "F2")
_OUTPUTS = ("z1", "z2")


def mass_matrix(p: AVCParameters | str) -> np.ndarray:
    """Mass matrix ``M`` of eq. 4.5, kg."""
    p = get_case(p)
    return np.array([[p.M1, 0.0], [0.0, p.M2]])


def damping_matrix(p: AVCParameters | str) -> np.ndarray:
    """Damping matrix ``C`` of eq. 4.5, N s/m (plus ``c3`` in ``C[1, 1]`` if a mount damper is set)."""
    p = get_case(p)
    C = p.c * np.array([[1.0, -1.0], [-1.0, 1.0]])
    if p.c3:
        C[1, 1] += p.c3
    return C


def stiffness_matrix(p: AVCParameters | str) -> np.ndarray:
    """Stiffness matrix ``K`` of eq. 4.5, N/m."""
    p = get_case(p)
    return np.array([[p.k1 + p.k2, -p.k2], [-p.k2, p.k2 + p.k3]])


def force_matrix(p: AVCParameters | str, input_scaling: str = "thesis") -> np.ndarray:
    """Generalised force per unit input ``Bf``, ``f = Bf u`` (eq. 4.5): ``diag(-F1, F2)`` (N) for
    ``"thesis"``, ``diag(-1, 1)`` for ``"newton"``; ``-F1``, the counter-force (eq. 4.1)."""
    p = get_case(p)
    return np.diag([-p.F1, p.F2] if input_scaling == "thesis" else [-1.0, 1.0])


@checked(p=CASE_RULE, input_scaling=_SCALING, damping=optional(array(shape=(2, 2))), name=text())
def avc_state_space(p: AVCParameters | str, input_scaling: str = "thesis", *,
                    damping: np.ndarray | None = None, name: str = "avc") -> ct.StateSpace:
    """State space of the AVC model, eq. 4.13-4.17.

    Parameters
    ----------
    p : AVCParameters or str
        Parameters, or a Table 4.1 case name.
    input_scaling : {"thesis", "newton"}
    damping : array_like, shape (2, 2), optional
        A damping matrix in place of eq. 4.5's, N s/m.

    Returns
    -------
    control.StateSpace
        States ``(z1, z1', z2, z2')`` (m, m/s), inputs ``F1``, ``F2``, outputs ``z1``, ``z2`` (m).
    """
    C = damping_matrix(p) if damping is None else np.asarray(damping, dtype=float)
    return mechanical_state_space(
        mass_matrix(p), C, stiffness_matrix(p), force_matrix(p, input_scaling),
        inputs=list(_INPUTS), outputs=list(_OUTPUTS), states=list(AVC_STATES), name=name,
    )


def _dynamic_stiffness(p: AVCParameters) -> list[list[np.ndarray]]:
    """Entries of ``M s^2 + C s + K`` (eq. 4.7) as polynomial coefficients."""
    M, C, K = mass_matrix(p), damping_matrix(p), stiffness_matrix(p)
    return [[np.array([M[i, j], C[i, j], K[i, j]]) for j in range(2)] for i in range(2)]


def characteristic_polynomial(p: AVCParameters | str) -> np.ndarray:
    """``det(M s^2 + C s + K)`` (eq. 4.7; not the printed eq. 4.8), highest power first: its
    roots are the poles of every entry of the transfer matrix."""
    Z = _dynamic_stiffness(get_case(p))
    return np.polysub(np.polymul(Z[0][0], Z[1][1]), np.polymul(Z[0][1], Z[1][0]))


@checked(p=CASE_RULE, input_scaling=_SCALING)
def avc_transfer_matrix(p: AVCParameters | str, input_scaling: str = "thesis") -> ct.TransferFunction:
    """The 2x2 transfer matrix of eq. 4.9 by Cramer's rule on eq. 4.7.

    ``Z = adj(M s^2 + C s + K) Bf / det(M s^2 + C s + K)``; entry ``[i, j]`` is
    ``z_{i+1}`` per unit input ``F_{j+1}`` (``[1, 1]`` is ``z22``).
    """
    Z = _dynamic_stiffness(p)
    adj = [[Z[1][1], -Z[0][1]], [-Z[1][0], Z[0][0]]]
    Bf = force_matrix(p, input_scaling)
    den = characteristic_polynomial(p)
    num = [[np.trim_zeros(sum(adj[i][k] * Bf[k, j] for k in range(2)), "f") for j in range(2)]
           for i in range(2)]
    num = [[n if n.size else np.array([0.0]) for n in row] for row in num]
    return ct.tf(num, [[den, den], [den, den]], inputs=list(_INPUTS),
                 outputs=list(_OUTPUTS), name="avc_tf")


def poles_over_damping(p: AVCParameters | str, c_values) -> np.ndarray:
    """Poles of the AVC model for each damping rate of ``c_values`` (N s/m), shape
    ``(len(c_values), 4)``, each row sorted by imaginary part: ``A(c) = A(0) + c dA``."""
    p = get_case(p)
    c_values = np.asarray(c_values, dtype=float)
    A0 = avc_state_space(p.replace(c=0.0)).A
    dA = avc_state_space(p.replace(c=1.0)).A - A0
    eig = np.linalg.eigvals(A0[None, :, :] + c_values[:, None, None] * dA[None, :, :])
    order = np.lexsort((eig.real, eig.imag), axis=-1)
    return np.take_along_axis(eig, order, axis=-1)


@checked(p=CASE_RULE, input_scaling=_SCALING)
def before_avc_state_space(p: AVCParameters | str, input_scaling: str = "thesis") -> ct.StateSpace:
    """The LG alone before AVC, ``M2 z2'' + c3 z2' + k3 z2 = F2`` (eq. A.1-A.7, ``c3 = 0``).

    States ``(z2, z2')``, input ``F2``, output ``z2``; ``B = [0, F2/M2]`` for ``"thesis"`` (eq. A.6).
    """
    gain = p.F2 if input_scaling == "thesis" else 1.0
    return mechanical_state_space(
        [[p.M2]], [[p.c3]], [[p.k3]], [[gain]],
        inputs=["F2"], outputs=["z2"], states=["z2", "z2_dot"], name="before_avc",
    )


@checked(p=CASE_RULE, input_scaling=_SCALING)
def before_avc_transfer_function(p: AVCParameters | str, input_scaling: str = "thesis") -> ct.TransferFunction:
    """``z2/F2`` before AVC, eq. A.3: ``gain / (M2 s^2 + c3 s + k3)`` (``c3 = 0`` in the thesis)."""
    gain = p.F2 if input_scaling == "thesis" else 1.0
    return ct.tf([gain], [p.M2, p.c3, p.k3], inputs=["F2"], outputs=["z2"],
                 name="before_avc_tf")
