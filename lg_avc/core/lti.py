"""The state space of a mechanical system ``M q'' + C q' + K q = Bf u``.

The residual of the continuous algebraic Riccati equation, shared by the LQR
designs of Chapters V and VII.
"""

from __future__ import annotations

import control as ct
import numpy as np

from lg_avc.core.validation import array, checked, optional, reject, sequence, text

__all__ = ["mechanical_state_space", "riccati_residual"]


@checked(
    M=array(),
    C=array(),
    K=array(),
    Bf=array(),
    inputs=sequence(text()),
    outputs=sequence(text()),
    states=sequence(text()),
    name=text(),
)
def mechanical_state_space(
    M: np.ndarray,
    C: np.ndarray,
    K: np.ndarray,
    Bf: np.ndarray,
    *,
    inputs: list[str],
    outputs: list[str],
    states: list[str],
    name: str,
) -> ct.StateSpace:
    """State space of ``M q'' + C q' + K q = Bf u`` with displacement outputs.

    States are interleaved ``(q1, q1', q2, q2', ...)`` as in eq. 4.11, the
    outputs are the displacements ``q`` (eq. 4.14) and ``D = 0`` (eq. 4.17b).

    Parameters
    ----------
    M, C, K : ndarray, shape (n, n)
        Mass (kg), damping (N s/m) and stiffness (N/m) matrices.
    Bf : ndarray, shape (n, m)
        Generalised force per unit input.
    inputs, outputs, states : list of str
        Signal names (``m``, ``n`` and ``2 n`` of them).
    name : str
        System name (given explicitly so that printed systems are stable).
    """
    M, C, K, Bf = (np.atleast_2d(x) for x in (M, C, K, Bf))
    n = M.shape[0]
    owner = "mechanical_state_space"
    for name, value, shape in (("M", M, (n, n)), ("C", C, (n, n)), ("K", K, (n, n)),
                               ("Bf", Bf, (n, len(inputs)))):
        if value.shape != shape:
            reject(owner, name, f"a {shape[0]}x{shape[1]} matrix (n = {n} coordinates, "
                   f"{len(inputs)} inputs)", value)
    if len(outputs) != n or len(states) != 2 * n:
        reject(owner, "states" if len(outputs) == n else "outputs",
               f"{2 * n if len(outputs) == n else n} signal names", states if len(outputs) == n
               else outputs)
    if np.linalg.cond(M) > 1e12:
        reject(owner, "M", "a nonsingular mass matrix", M)
    Minv = np.linalg.inv(M)
    # First-order form in (q, q') ordering ...
    A_qv = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
    B_qv = np.vstack([np.zeros_like(Bf), Minv @ Bf])
    C_qv = np.hstack([np.eye(n), np.zeros((n, n))])
    # ... permuted to the interleaved (q1, q1', q2, q2', ...) ordering.
    order = np.ravel(np.column_stack([np.arange(n), n + np.arange(n)]))
    P = np.eye(2 * n)[order]
    return ct.ss(
        P @ A_qv @ P.T, P @ B_qv, C_qv @ P.T, np.zeros((n, Bf.shape[1])),
        inputs=inputs, outputs=outputs, states=states, name=name,
    )


@checked(A=array(), B=array(), Q=array(), R=array(), S=array(), N=optional(array()))
def riccati_residual(A, B, Q, R, S, N=None) -> float:
    """Relative residual of ``A'S + SA - (SB + N) R^-1 (B'S + N') + Q = 0``.

    Frobenius norm of the left-hand side over ``||Q|| + 2 ||A'S||``, so that
    a solution correct to rounding gives a value near machine precision
    whatever the scaling of the weights.

    Parameters
    ----------
    A, B : array_like
        Plant (n x n, n x m).
    Q, R, N : array_like
        State, input and cross weights (``N`` defaults to zero).
    S : array_like
        Candidate solution (n x n).
    """
    A, B, Q, R, S = (np.atleast_2d(x) for x in (A, B, Q, R, S))
    N = np.zeros_like(B) if N is None else np.atleast_2d(N)
    n, m = A.shape[0], B.shape[1] if B.ndim == 2 else 0
    for name, value, shape in (("A", A, (n, n)), ("B", B, (n, m)), ("Q", Q, (n, n)),
                               ("R", R, (m, m)), ("S", S, (n, n)), ("N", N, (n, m))):
        if value.shape != shape:
            reject("riccati_residual", name, f"a {shape[0]}x{shape[1]} matrix", value)
    SBN = S @ B + N
    res = A.T @ S + S @ A - SBN @ np.linalg.solve(R, SBN.T) + Q
    scale = np.linalg.norm(Q) + 2.0 * np.linalg.norm(A.T @ S)
    return float(np.linalg.norm(res) / scale)
