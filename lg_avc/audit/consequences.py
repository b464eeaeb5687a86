"""What the errata change in numbers: the printed eq. 4.8 against the derived
characteristic polynomial and its right-half-plane roots, the printed eq. 4.9d
numerator and the printed modal models of eq. 4.40-4.44.
"""

from __future__ import annotations

import control as ct
import math
import numpy as np
import sympy as sp

from lg_avc.assumptions import DAMPING_RATIO
from lg_avc.audit import symbolic as sy
from lg_avc.audit.printed_forms import printed_form
from lg_avc.core.avc import characteristic_polynomial, force_matrix
from lg_avc.core.modal import undamped_modes
from lg_avc.core.parameters import AVCParameters, CASES, get_case

__all__ = ["rhp_verdict", "printed_z22", "printed_modal_state_space", "eq_4_40_state_eigenvalues"]


def _at(expr, values: dict):
    """``expr`` with its symbols replaced by name (the undefined 'c_1', 'c_4' of eq. 4.9 by
    ``c``)."""
    return expr.subs({f: values[f.name] for f in expr.free_symbols if f.name in values})


def _values(p: AVCParameters) -> dict[str, float]:
    return {"M1": p.M1, "M2": p.M2, "k1": p.k1, "k2": p.k2, "k3": p.k3, "c": p.c,
            "c_1": p.c, "c_4": p.c, "F1": p.F1, "F2": p.F2}


def _coefficients(expr, p: AVCParameters) -> list[float]:
    """Coefficients in ``s`` of ``expr`` at the parameters ``p``, highest power first."""
    poly = sp.Poly(sp.expand(_at(expr, _values(p))), sy.avc_symbols()["s"])
    return [float(x) for x in poly.all_coeffs()]


def _polynomials(p: AVCParameters | str) -> dict[str, np.ndarray]:
    """Characteristic polynomials, highest power first: derived, eq. 4.8 as printed (its
    second line) and its printed first line, expanded."""
    p = get_case(p)
    return {"derived": np.asarray(characteristic_polynomial(p), dtype=float),
            "eq. 4.8 as printed": np.array(_coefficients(printed_form("eq. 4.8 second line"), p)),
            "eq. 4.8 first line": np.array(_coefficients(printed_form("eq. 4.8 first line"), p))}


def _rhp_count(coefficients, real_only: bool = False, rel_tol: float = 1e-9) -> int:
    """Roots with ``Re > rel_tol * max|root|`` (optionally only the real ones)."""
    roots = np.roots(coefficients)
    scale = max(np.max(np.abs(roots)), 1.0)
    rhp = roots.real > rel_tol * scale
    if real_only:
        rhp &= np.abs(roots.imag) <= rel_tol * scale
    return int(np.count_nonzero(rhp))


def rhp_verdict(cases=CASES) -> list[dict]:
    """Right-half-plane pole counts per case: derived model and printed eq. 4.8.

    Returns
    -------
    list of dict
        One per case: ``case``, ``derived_rhp``, ``derived_real_rhp``, ``printed_rhp``,
        ``printed_real_rhp`` (printed second line of eq. 4.8), ``printed_positive_root``
        (its largest real root, 1/s), ``first_line_rhp`` (printed first line),
        ``printed_constant`` (the printed constant term).
    """
    rows = []
    for case in cases:
        polys = _polynomials(case)
        printed = polys["eq. 4.8 as printed"]
        roots = np.roots(printed)
        real = roots[np.abs(roots.imag) <= 1e-9 * np.max(np.abs(roots))].real
        rows.append({
            "case": case,
            "derived_rhp": _rhp_count(polys["derived"]),
            "derived_real_rhp": _rhp_count(polys["derived"], real_only=True),
            "printed_rhp": _rhp_count(printed),
            "printed_real_rhp": _rhp_count(printed, real_only=True),
            "printed_positive_root": float(np.max(real)) if real.size else math.nan,
            "first_line_rhp": _rhp_count(polys["eq. 4.8 first line"]),
            "printed_constant": float(printed[-1]),
        })
    return rows


def printed_z22(p: AVCParameters | str) -> ct.TransferFunction:
    """The printed eq. 4.9d numerator (``c4 = c``) over the derived denominator, input in N:
    compared with ``avc_transfer_matrix(p, "newton")[1, 1]`` it isolates that misprint."""
    p = get_case(p)
    num = _coefficients(sp.numer(printed_form("eq. 4.9")[1, 1]), p)
    return ct.tf(num, np.asarray(characteristic_polynomial(p), dtype=float),
                 inputs=["F2"], outputs=["z2"], name="printed_z22")


def printed_modal_state_space(p: AVCParameters | str, zeta: float = DAMPING_RATIO.value,
                              input_scaling: str = "newton") -> ct.StateSpace:
    """The printed eq. 4.44 at the model's parameters, back-transformed to ``z1, z2``.

    ``omega2`` is the model's second natural frequency, ``zeta2 = zeta``, ``F_p = Phi^T f`` per
    unit of each input (the printed ``-F_p1`` kept); the outputs are ``z = Phi x_p`` (the
    back-transformation eq. 4.45 omits), so it compares with
    :func:`lg_avc.core.modal.modal_state_space` of the same ``input_scaling``.
    """
    p = get_case(p)
    modes = undamped_modes(p)
    w, Phi = modes.frequencies, modes.shapes
    Fp = Phi.T @ force_matrix(p, input_scaling)
    A_sym, B_sym = printed_form("eq. 4.44")
    A = np.array(_at(A_sym, {"omega2": w[1], "zeta2": zeta}), dtype=float)
    B = np.column_stack([np.array(_at(B_sym, {"F_p1": Fp[0, j], "F_p2": Fp[1, j]}),
                                  dtype=float).ravel() for j in range(2)])
    C = np.zeros((2, 4))
    C[:, 0], C[:, 2] = Phi[:, 0], Phi[:, 1]
    return ct.ss(A, B, C, np.zeros((2, 2)), inputs=["F1", "F2"], outputs=["z1", "z2"],
                 states=["xp1", "xp1_dot", "xp2", "xp2_dot"], name="printed_modal")


def eq_4_40_state_eigenvalues(m: float = 1.0, k: float = 1.0) -> np.ndarray:
    """Eigenvalues (1/s) of the undamped state matrix of the printed eq. 4.40.

    For every ``m, k > 0`` one pair is real (``+-sqrt(0.854 k/m)``): the printed stiffness
    matrix is indefinite.
    """
    M, K = (np.array(_at(x, {"m": m, "k": k}), dtype=float) for x in printed_form("eq. 4.40"))
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(M, K), np.zeros((2, 2))]])
    return np.sort_complex(np.linalg.eigvals(A))
