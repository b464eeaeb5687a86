"""The residual of the continuous algebraic Riccati equation, shared by the LQR
designs of Chapters V and VII.
"""

from __future__ import annotations

import numpy as np

from lg_avc.core.validation import array, checked, optional, reject

__all__ = ["riccati_residual"]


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

