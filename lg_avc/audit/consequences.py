"""What the errata change in numbers: the printed eq. 4.8 against the derived
characteristic polynomial and its right-half-plane roots, the printed
eq. 4.9d numerator, the printed modal model of eq. 4.40-4.44, and the shift
the input scaling puts on every dB value.
"""

from __future__ import annotations

import control as ct
import math
import numpy as np
import sympy as sp

from lg_avc.assumptions import DAMPING_RATIO
from lg_avc.audit.printed_forms import modal_symbols, printed_eq_4_40, printed_eq_4_44, printed_eq_4_8_expanded, printed_eq_4_8_first_line, printed_eq_4_9, printed_eq_A_11
from lg_avc.core.avc import INPUT_SCALINGS, before_avc_transfer_function, characteristic_polynomial, force_matrix
from lg_avc.core.frequency import frequency_response, magnitude_db
from lg_avc.core.modal import modal_state_space, undamped_modes
from lg_avc.core.parameters import AVCParameters, CASES, CASE_RULE, get_case
from lg_avc.core.validation import NONNEGATIVE, POSITIVE, ParameterError, array, checked, choice, flag, reject, sequence
from lg_avc.audit import symbolic

__all__ = ["parameter_values", "printed_polynomials", "rhp_pole_count", "pole_comparison", "rhp_verdict", "printed_z22", "printed_modal_state_space", "derived_modal_z22", "before_avc_modal_poles", "eq_4_40_state_eigenvalues", "mode_poles", "input_scaling_shift_db"]


@checked(p=CASE_RULE)
def parameter_values(p: AVCParameters | str) -> dict[str, float]:
    """Symbol name -> value for substituting a parameter set into printed forms.

    The undefined 'c1' and 'c4' of eq. 4.9 are given the value of ``c``.
    """
    p = get_case(p)
    return {"M1": p.M1, "M2": p.M2, "k1": p.k1, "k2": p.k2, "k3": p.k3, "c": p.c,
            "c_1": p.c, "c_4": p.c, "F1": p.F1, "F2": p.F2}


def _subs(expr, values: dict[str, float]):
    return expr.subs({f: values[f.name] for f in expr.free_symbols if f.name in values})


@checked(p=CASE_RULE)
def printed_polynomials(p: AVCParameters | str) -> dict[str, np.ndarray]:
    """Characteristic polynomial coefficients (highest power first).

    Keys: ``"derived"`` (:func:`lg_avc.core.avc.characteristic_polynomial`),
    ``"eq. 4.8 as printed"`` (the printed second line) and
    ``"eq. 4.8 first line"`` (the printed first line, expanded).
    """
    values = parameter_values(p)
    poly = symbolic.polynomial_coefficients
    return {
        "derived": np.asarray(characteristic_polynomial(p), dtype=float),
        "eq. 4.8 as printed": np.array(poly(printed_eq_4_8_expanded(), values)),
        "eq. 4.8 first line": np.array(poly(printed_eq_4_8_first_line(), values)),
    }


@checked(coefficients=array(ndim=1), real_only=flag(), rel_tol=NONNEGATIVE)
def rhp_pole_count(coefficients, real_only: bool = False, rel_tol: float = 1e-9) -> int:
    """Number of roots with ``Re > rel_tol * max|root|`` (optionally only real ones).

    Parameters
    ----------
    coefficients : array_like
        Polynomial coefficients, highest power first, finite, leading one non-zero.
    real_only : bool
        Count only real roots (``|Im| <= rel_tol * max|root|``).
    """
    a = coefficients
    if a.size < 2 or a[0] == 0:
        reject("rhp_pole_count", "coefficients", "a finite 1-D array of polynomial coefficients "
               "with a non-zero leading one", coefficients)
    roots = np.roots(a)
    scale = max(np.max(np.abs(roots)), 1.0)
    rhp = roots.real > rel_tol * scale
    if real_only:
        rhp &= np.abs(roots.imag) <= rel_tol * scale
    return int(np.count_nonzero(rhp))


@checked(p=CASE_RULE)
def pole_comparison(p: AVCParameters | str) -> dict[str, np.ndarray]:
    """Roots of each polynomial of :func:`printed_polynomials`, sorted by real part."""
    return {name: np.sort_complex(np.roots(a))[::-1] for name, a in printed_polynomials(p).items()}


@checked(cases=sequence(CASE_RULE))
def rhp_verdict(cases=CASES) -> list[dict]:
    """Right-half-plane pole counts per case: derived model and printed eq. 4.8.

    Returns
    -------
    list of dict
        One per case: ``case``, ``derived_rhp`` (all RHP poles of the derived
        model), ``derived_real_rhp``, ``printed_rhp``, ``printed_real_rhp``
        (printed second line of eq. 4.8), ``printed_positive_root`` (its
        largest real root, 1/s), ``first_line_rhp`` (printed first line),
        ``printed_constant`` (its constant term).
    """
    rows = []
    for case in cases:
        polys = printed_polynomials(case)
        roots = np.roots(polys["eq. 4.8 as printed"])
        real = roots[np.abs(roots.imag) <= 1e-9 * np.max(np.abs(roots))].real
        rows.append({
            "case": case,
            "derived_rhp": rhp_pole_count(polys["derived"]),
            "derived_real_rhp": rhp_pole_count(polys["derived"], real_only=True),
            "printed_rhp": rhp_pole_count(polys["eq. 4.8 as printed"]),
            "printed_real_rhp": rhp_pole_count(polys["eq. 4.8 as printed"], real_only=True),
            "printed_positive_root": float(np.max(real)) if real.size else math.nan,
            "first_line_rhp": rhp_pole_count(polys["eq. 4.8 first line"]),
            "printed_constant": float(polys["eq. 4.8 as printed"][-1]),
        })
    return rows


@checked(p=CASE_RULE)
def printed_z22(p: AVCParameters | str) -> ct.TransferFunction:
    """The printed eq. 4.9d (``c4 = c``) over the derived denominator, input in N.

    Only the numerator is the printed one, so the comparison with
    ``avc_transfer_matrix(p, "newton")[1, 1]`` isolates that misprint.
    """

    values = parameter_values(p)
    num = sp.numer(printed_eq_4_9()[1, 1])
    coeffs = symbolic.polynomial_coefficients(num, values)
    return ct.tf(coeffs, np.asarray(characteristic_polynomial(p), dtype=float),
                 inputs=["F2"], outputs=["z2"], name="printed_z22")


def _modal_values(p: AVCParameters, input_scaling: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    modes = undamped_modes(p)
    Fp = modes.shapes.T @ force_matrix(p, input_scaling)
    return modes.frequencies, modes.shapes, Fp


@checked(p=CASE_RULE, zeta=NONNEGATIVE, input_scaling=choice(INPUT_SCALINGS))
def printed_modal_state_space(p: AVCParameters | str, zeta: float = DAMPING_RATIO.value,
                              input_scaling: str = "newton") -> ct.StateSpace:
    """The printed eq. 4.44 at the model's parameters, back-transformed to ``z1, z2``.

    ``omega2`` is the model's second natural frequency, ``zeta2 = zeta``,
    ``F_p = Phi^T f`` per unit of each input (so two input columns, the
    printed ``-F_p1`` sign kept); the outputs are ``z = Phi x_p`` (the
    back-transformation eq. 4.45 omits), so the result compares with
    :func:`lg_avc.core.modal.modal_state_space` of the same ``input_scaling``
    (``"newton"``: inputs in newtons; ``"thesis"``: a unit input is the Table 4.1
    force, eq. 4.13).
    """
    p = get_case(p)
    w, Phi, Fp = _modal_values(p, input_scaling)
    A_sym, B_sym = printed_eq_4_44()
    _, w2, _, z2, f1, f2 = modal_symbols()
    A = np.array(A_sym.subs({w2: w[1], z2: zeta}), dtype=float)
    B = np.column_stack([np.array(B_sym.subs({f1: Fp[0, j], f2: Fp[1, j]}), dtype=float).ravel()
                         for j in range(2)])
    C = np.zeros((2, 4))
    C[:, 0], C[:, 2] = Phi[:, 0], Phi[:, 1]
    return ct.ss(A, B, C, np.zeros((2, 2)), inputs=["F1", "F2"], outputs=["z1", "z2"],
                 states=["xp1", "xp1_dot", "xp2", "xp2_dot"], name="printed_modal")


@checked(p=CASE_RULE, zeta=NONNEGATIVE)
def derived_modal_z22(p: AVCParameters | str, zeta: float = DAMPING_RATIO.value) -> ct.StateSpace:
    """The derived modal model (two elastic modes) in the same form as :func:`printed_modal_state_space`."""

    return modal_state_space(get_case(p), zeta, "newton")


@checked(p=CASE_RULE, zeta=NONNEGATIVE)
def before_avc_modal_poles(p: AVCParameters | str, zeta: float = 0.0) -> dict[str, np.ndarray]:
    """Eigenvalues of the printed eq. A.11 and of the derived before-AVC modal model."""

    p = get_case(p)
    printed = np.array(printed_eq_A_11()[0], dtype=float)
    A_sym = symbolic.before_avc_modal_state_matrices()[0]
    values = dict(parameter_values(p), zeta=zeta)
    derived = np.array(_subs(A_sym, values), dtype=float)
    return {"eq. A.11 as printed": np.sort_complex(np.linalg.eigvals(printed)),
            "derived": np.sort_complex(np.linalg.eigvals(derived))}


@checked(m=POSITIVE, k=POSITIVE)
def eq_4_40_state_eigenvalues(m: float = 1.0, k: float = 1.0) -> np.ndarray:
    """Eigenvalues of the undamped state matrix of the printed eq. 4.40, 1/s.

    For every ``m, k > 0`` one pair is real (``+-sqrt(0.854 k/m)``): the
    printed stiffness matrix is indefinite.
    """
    for name, v in (("m", m), ("k", k)):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not (math.isfinite(v) and v > 0):
            raise ParameterError(f"{name} must be a finite real number > 0; got {v!r}")
    M_sym, K_sym = printed_eq_4_40()
    values = {"m": m, "k": k}
    M, K = (np.array(_subs(x, values), dtype=float) for x in (M_sym, K_sym))
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(M, K), np.zeros((2, 2))]])
    return np.sort_complex(np.linalg.eigvals(A))


@checked(poles=array(dtype=complex))
def mode_poles(poles) -> np.ndarray:
    """One pole per mode: the upper-half-plane member of each pair, by ascending ``|p|``.

    A real or zero pole stands for itself (a double pole at 0, as in the
    printed eq. 4.44, appears once as the first mode).
    """
    poles = np.asarray(poles, dtype=complex).ravel()
    if poles.size % 2:
        reject("mode_poles", "poles", "an even number of poles (two per mode)", poles)
    order = np.lexsort((-poles.imag, np.round(np.abs(poles), 9)))
    return poles[order][::2]


@checked(p=CASE_RULE, omega=POSITIVE)
def input_scaling_shift_db(p: AVCParameters | str, omega: float = 1.0) -> float:
    """dB difference of the before-AVC ``z2/F2`` between the thesis and newton input scalings.

    Evaluated from the two models at ``omega`` (rad/s); equals
    ``20 log10 |F2|`` at every frequency: the sign of a dB value depends on
    the unit of the input.
    """

    p = get_case(p)
    w = np.array([float(omega)])
    thesis = magnitude_db(frequency_response(before_avc_transfer_function(p, "thesis"), w)[0, 0])
    newton = magnitude_db(frequency_response(before_avc_transfer_function(p, "newton"), w)[0, 0])
    return float(thesis[0] - newton[0])
