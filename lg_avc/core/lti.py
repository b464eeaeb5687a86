"""The state space of a mechanical system ``M q'' + C q' + K q = Bf u``, and the residual
of the continuous algebraic Riccati equation (the LQR designs of Chapters V and VII).
"""

from __future__ import annotations

import control as ct
import numpy as np

__all__ = ["mechanical_state_space", "riccati_residual"]


def mechanical_state_space(M, C, K, Bf, *, inputs: list[str], outputs: list[str],
                           states: list[str], name: str) -> ct.StateSpace:
    """State space of ``M q'' + C q' + K q = Bf u`` with the displacements as outputs.

    States interleaved ``(q1, q1', q2, q2', ...)`` (eq. 4.11), ``y = q`` (eq. 4.14), ``D = 0``.

    Parameters
    ----------
    M, C, K : array_like, shape (n, n)
        Mass (kg), damping (N s/m) and stiffness (N/m) matrices.
    Bf : array_like, shape (n, m)
        Generalised force per unit input.
    inputs, outputs, states, name : list of str, str
        Signal names (``m``, ``n``, ``2 n`` of them) and the system name.
    """
    M, C, K, Bf = (np.atleast_2d(np.asarray(x, dtype=float)) for x in (M, C, K, Bf))
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])    # (q, q') order
    B = np.vstack([np.zeros_like(Bf), Minv @ Bf])
    Cq = np.hstack([np.eye(n), np.zeros((n, n))])
    P = np.eye(2 * n)[np.ravel(np.column_stack([np.arange(n), n + np.arange(n)]))]  # interleave
    return ct.ss(P @ A @ P.T, P @ B, Cq @ P.T, np.zeros((n, Bf.shape[1])),
                 inputs=list(inputs), outputs=list(outputs), states=list(states), name=name)


def riccati_residual(A, B, Q, R, S, N=None) -> float:
    """Relative residual of ``A'S + SA - (SB + N) R^-1 (B'S + N') + Q = 0`` for a candidate ``S``.

    The Frobenius norm of the left side over ``||Q|| + 2 ||A'S||``: near machine precision for
    a solution correct to rounding, whatever the scaling of the weights (``N`` defaults to 0).
    """
    A, B, Q, R, S = (np.atleast_2d(np.asarray(x, dtype=float)) for x in (A, B, Q, R, S))
    N = np.zeros_like(B) if N is None else np.atleast_2d(N)
    SBN = S @ B + N
    res = A.T @ S + S @ A - SBN @ np.linalg.solve(R, SBN.T) + Q
    return float(np.linalg.norm(res) / (np.linalg.norm(Q) + 2.0 * np.linalg.norm(A.T @ S)))
