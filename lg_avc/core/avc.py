"""The 2-DOF AVC model of Chapter IV, built from its equations of motion.

Equations of motion (eq. 4.1-4.5), coordinates ``z1`` (LM) and ``z2`` (LG)
measured from the common base ``x0``::

    M q'' + C q' + K q = f,   q = (z1, z2),   f = (-F1 u1, F2 u2)

    M = [[M1, 0], [0, M2]]                        (eq. 4.5)
    C = [[c, -c], [-c, c]]   (+ [[0, 0], [0, c3]] with the optional mount damper)
    K = [[k1 + k2, -k2], [-k2, k2 + k3]]

Everything else (state space, transfer matrix, characteristic polynomial, the
root locus over ``c``, the before-AVC model of Appendix A) is computed from
``M``, ``C`` and ``K``; no printed matrix or polynomial is used.

Input scaling
-------------
The thesis puts the force amplitudes into the input matrix (eq. 4.13,
``B`` holds ``-F1/M1`` and ``F2/M2``), so a unit input means "the Table 4.1
force". That is ``input_scaling="thesis"`` (the default): outputs are metres
per unit input. ``input_scaling="newton"`` gives inputs in newtons (``B``
holds ``-1/M1`` and ``1/M2``), which is what the thesis's transfer-function
approach plots (section 4.2.5: "3BM and 3BC are overlapping").
"""

from __future__ import annotations

import control as ct
import dataclasses
import numpy as np

from lg_avc.core.lti import mechanical_state_space
from lg_avc.core.parameters import AVCParameters, CASE_RULE, get_case
from lg_avc.core.validation import ParameterError, array, checked, choice, optional, reject, text

__all__ = ["INPUT_SCALINGS", "AVC_STATES", "AVC_INPUTS", "AVC_OUTPUTS", "mass_matrix", "damping_matrix", "stiffness_matrix", "force_matrix", "avc_state_space", "characteristic_polynomial", "avc_transfer_matrix", "damping_locus_system", "poles_over_damping", "DampingSweep", "damping_sweep", "static_displacement", "before_avc_state_space", "before_avc_transfer_function"]


#: Valid values of the ``input_scaling`` keyword.
INPUT_SCALINGS = ("thesis", "newton")
_SCALING = choice(INPUT_SCALINGS)


#: Signal names of the AVC model (eq. 4.11, 4.14): states, inputs, outputs.
AVC_STATES = ("z1", "z1_dot", "z2", "z2_dot")
AVC_INPUTS = ("F1", "F2")
AVC_OUTPUTS = ("z1", "z2")


@checked(p=CASE_RULE)
def mass_matrix(p: AVCParameters) -> np.ndarray:
    """Mass matrix ``M`` of eq. 4.5, kg."""
    p = get_case(p)
    return np.array([[p.M1, 0.0], [0.0, p.M2]])


@checked(p=CASE_RULE)
def damping_matrix(p: AVCParameters) -> np.ndarray:
    """Damping matrix ``C`` of eq. 4.5, N s/m.

    With the optional mount damper (``p.c3 > 0``, not in the thesis) ``c3`` is
    added to ``C[1, 1]``; with ``c3 = 0`` (the default) this is eq. 4.5 exactly.
    """
    p = get_case(p)
    C = p.c * np.array([[1.0, -1.0], [-1.0, 1.0]])
    if p.c3:
        C[1, 1] += p.c3
    return C


@checked(p=CASE_RULE)
def stiffness_matrix(p: AVCParameters) -> np.ndarray:
    """Stiffness matrix ``K`` of eq. 4.5, N/m."""
    p = get_case(p)
    return np.array([[p.k1 + p.k2, -p.k2], [-p.k2, p.k2 + p.k3]])


def _check_scaling(input_scaling: str) -> None:
    if input_scaling not in INPUT_SCALINGS:
        raise ParameterError(
            f"input_scaling must be one of {INPUT_SCALINGS}; got {input_scaling!r}"
        )


@checked(p=CASE_RULE, input_scaling=_SCALING)
def force_matrix(p: AVCParameters, input_scaling: str = "thesis") -> np.ndarray:
    """Generalised force per unit input, ``f = force_matrix(p) @ u`` (eq. 4.5).

    Returns ``diag(-F1, F2)`` for ``input_scaling="thesis"`` (N per unit
    input) and ``diag(-1, 1)`` for ``"newton"`` (dimensionless). The minus
    sign is the counter-force direction of eq. 4.1.
    """
    p = get_case(p)
    _check_scaling(input_scaling)
    if input_scaling == "thesis":
        return np.diag([-p.F1, p.F2])
    return np.diag([-1.0, 1.0])


@checked(p=CASE_RULE, input_scaling=_SCALING, damping=optional(array(shape=(2, 2))), name=text())
def avc_state_space(p: AVCParameters | str, input_scaling: str = "thesis", *,
                    damping: np.ndarray | None = None, name: str = "avc") -> ct.StateSpace:
    """State space of the AVC model, eq. 4.13-4.17.

    Parameters
    ----------
    p : AVCParameters or str
        Parameters, or a Table 4.1 case name.
    input_scaling : {"thesis", "newton"}
        See the module docstring.
    damping : ndarray, shape (2, 2), optional
        A damping matrix in place of eq. 4.5's ``c [[1, -1], [-1, 1]]`` (N s/m),
        for stating what a model with other damping would give.
    name : str
        System name.

    Returns
    -------
    control.StateSpace
        States ``(z1, z1', z2, z2')`` (m, m/s), inputs ``F1``, ``F2``,
        outputs ``z1``, ``z2`` (m).
    """
    p = get_case(p)
    C = damping_matrix(p) if damping is None else np.asarray(damping, dtype=float)
    if C.shape != (2, 2) or not np.all(np.isfinite(C)):
        raise ParameterError(f"avc_state_space.damping must be a finite 2x2 matrix (N s/m); "
                             f"got shape {C.shape}")
    return mechanical_state_space(
        mass_matrix(p), C, stiffness_matrix(p), force_matrix(p, input_scaling),
        inputs=list(AVC_INPUTS), outputs=list(AVC_OUTPUTS), states=list(AVC_STATES), name=name,
    )


def _dynamic_stiffness_polys(p: AVCParameters) -> list[list[np.ndarray]]:
    """Entries of ``M s^2 + C s + K`` (eq. 4.7) as polynomial coefficients."""
    M, C, K = mass_matrix(p), damping_matrix(p), stiffness_matrix(p)
    return [[np.array([M[i, j], C[i, j], K[i, j]]) for j in range(2)] for i in range(2)]


@checked(p=CASE_RULE)
def characteristic_polynomial(p: AVCParameters | str) -> np.ndarray:
    """Determinant of eq. 4.7, ``det(M s^2 + C s + K)``, highest power first.

    Derived from the matrices of eq. 4.5 (not the printed eq. 4.8). Its roots
    are the poles of every entry of the transfer matrix.
    """
    p = get_case(p)
    Z = _dynamic_stiffness_polys(p)
    return np.polysub(np.polymul(Z[0][0], Z[1][1]), np.polymul(Z[0][1], Z[1][0]))


@checked(p=CASE_RULE, input_scaling=_SCALING)
def avc_transfer_matrix(p: AVCParameters | str, input_scaling: str = "thesis") -> ct.TransferFunction:
    """The 2x2 transfer matrix of eq. 4.9, from Cramer's rule on eq. 4.7.

    ``Z = adj(M s^2 + C s + K) @ Bf / det(M s^2 + C s + K)``. Entry
    ``[i, j]`` is ``z_{i+1}`` per unit input ``F_{j+1}``; ``G[1, 1]`` is
    ``z22``, the LG response to the PRA force.

    Parameters
    ----------
    p : AVCParameters or str
        Parameters, or a Table 4.1 case name.
    input_scaling : {"thesis", "newton"}
        See the module docstring.
    """
    p = get_case(p)
    Z = _dynamic_stiffness_polys(p)
    adj = [[Z[1][1], -Z[0][1]], [-Z[1][0], Z[0][0]]]
    Bf = force_matrix(p, input_scaling)
    den = characteristic_polynomial(p)
    num = [
        [np.trim_zeros(sum(adj[i][k] * Bf[k, j] for k in range(2)), "f") for j in range(2)]
        for i in range(2)
    ]
    num = [[n if n.size else np.array([0.0]) for n in row] for row in num]
    return ct.tf(num, [[den, den], [den, den]], inputs=list(AVC_INPUTS),
                 outputs=list(AVC_OUTPUTS), name="avc_tf")


@checked(p=CASE_RULE)
def damping_locus_system(p: AVCParameters | str) -> ct.TransferFunction:
    """Loop whose root locus in the gain ``c`` gives the AVC poles (Figure 4.5).

    The characteristic polynomial is affine in the damping rate:
    ``Den(s; c) = Den(s; 0) + c N(s)`` with
    ``N(s) = (M1 + M2) s^3 + (k1 + k3) s``. So the poles for damping ``c`` are
    the closed-loop poles of ``L(s) = N(s) / Den(s; 0)`` under gain ``c``:
    an exact root locus, with ``c`` (N s/m) as the gain.
    """
    p = get_case(p)
    den0 = characteristic_polynomial(p.replace(c=0.0))
    n = np.polysub(characteristic_polynomial(p.replace(c=1.0)), den0)
    return ct.tf(np.trim_zeros(n, "f"), den0, inputs=["c"], outputs=["y"],
                 name="damping_locus")


@checked(p=CASE_RULE, c_values=array(ndim=1, ge=0))
def poles_over_damping(p: AVCParameters | str, c_values: np.ndarray) -> np.ndarray:
    """Poles of the AVC model for each damping rate in ``c_values``.

    ``A(c) = A(0) + c dA`` is affine in ``c``; the eigenvalues of the stacked
    matrices are computed in one vectorised call.

    Returns
    -------
    ndarray, shape (len(c_values), 4), complex
        Each row sorted by imaginary part (rad/s).
    """
    p = get_case(p)
    for c in (c_values.min(initial=0.0), c_values.max(initial=0.0)):
        try:
            p.replace(c=c)  # the extremes must be valid parameters (AVCParameters: limits)
        except ParameterError as exc:
            reject("poles_over_damping", "c_values", f"damping rates that give valid parameters "
                   f"({exc})", c_values)
    A0 = avc_state_space(p.replace(c=0.0)).A
    dA = avc_state_space(p.replace(c=1.0)).A - A0
    eig = np.linalg.eigvals(A0[None, :, :] + c_values[:, None, None] * dA[None, :, :])
    order = np.lexsort((eig.real, eig.imag), axis=-1)
    return np.take_along_axis(eig, order, axis=-1)


@dataclasses.dataclass(frozen=True)
class DampingSweep:
    """The AVC poles over a range of damping rates (the data behind Figure 4.5).

    Attributes
    ----------
    c : ndarray, shape (n,)
        Damping rates, N s/m.
    poles : ndarray, shape (n, 4)
        Poles for each ``c`` (see :func:`poles_over_damping`).
    slowest_decay : ndarray, shape (n,)
        ``min(-Re p)``, the decay rate of the slowest pole, 1/s.
    least_damping_ratio : ndarray, shape (n,)
        Smallest ``-Re p / |p|`` among the oscillatory poles (``nan`` if none).
    """

    c: np.ndarray
    poles: np.ndarray
    slowest_decay: np.ndarray
    least_damping_ratio: np.ndarray

    @property
    def best_index(self) -> int:
        """Index of the ``c`` that maximises the slowest decay rate."""
        return int(np.argmax(self.slowest_decay))


@checked(p=CASE_RULE, c_values=array(ndim=1, ge=0))
def damping_sweep(p: AVCParameters | str, c_values: np.ndarray) -> DampingSweep:
    """How fast the slowest mode decays, and how well damped it is, over ``c``."""
    poles = poles_over_damping(p, c_values)
    oscillatory = np.abs(poles.imag) > 1e-9 * np.maximum(np.abs(poles), 1e-300)
    ratio = np.where(oscillatory, -poles.real / np.abs(np.where(poles == 0, 1, poles)), np.inf)
    least = ratio.min(axis=1)
    least = np.where(np.isinf(least), np.nan, least)
    return DampingSweep(np.asarray(c_values, dtype=float), poles, (-poles.real).min(axis=1), least)


@checked(p=CASE_RULE, input_scaling=_SCALING)
def static_displacement(p: AVCParameters | str, input_scaling: str = "thesis") -> np.ndarray:
    """Static solution ``K^-1 Bf``: displacement (m) per unit input, 2x2."""
    p = get_case(p)
    return np.linalg.solve(stiffness_matrix(p), force_matrix(p, input_scaling))


@checked(p=CASE_RULE, input_scaling=_SCALING)
def before_avc_state_space(p: AVCParameters | str, input_scaling: str = "thesis") -> ct.StateSpace:
    """The LG alone, before AVC: Appendix A, eq. A.1-A.7.

    ``M2 z2'' + k3 z2 = F2``; states ``(z2, z2')``, input ``F2``, output
    ``z2``. With ``input_scaling="thesis"`` ``B = [0, F2/M2]`` (eq. A.6).
    The optional mount damper adds ``c3 z2'`` (``p.c3``, default 0).
    """
    p = get_case(p)
    _check_scaling(input_scaling)
    gain = p.F2 if input_scaling == "thesis" else 1.0
    return mechanical_state_space(
        [[p.M2]], [[p.c3]], [[p.k3]], [[gain]],
        inputs=["F2"], outputs=["z2"], states=["z2", "z2_dot"], name="before_avc",
    )


@checked(p=CASE_RULE, input_scaling=_SCALING)
def before_avc_transfer_function(p: AVCParameters | str, input_scaling: str = "thesis") -> ct.TransferFunction:
    """``z2/F2`` before AVC, eq. A.3: ``gain / (M2 s^2 + c3 s + k3)`` (``c3 = 0`` in the thesis)."""
    p = get_case(p)
    _check_scaling(input_scaling)
    gain = p.F2 if input_scaling == "thesis" else 1.0
    return ct.tf([gain], [p.M2, p.c3, p.k3], inputs=["F2"], outputs=["z2"],
                 name="before_avc_tf")
