"""The printed equations of the AVC model, transcribed from the thesis (the only
typed algebra of the audit), and the derived counterparts that need a little
assembly from :mod:`lg_avc.audit.symbolic.avc`.
"""

from __future__ import annotations

import sympy as sp
from sympy.physics import units as u
from typing import Any

from lg_avc.audit.printed import printed_value
from lg_avc.core.frequency import printed_resolution
from lg_avc.core.parameters import TABLE_4_1
from lg_avc.core.validation import checked, choice, flag, integer, sequence, text
from lg_avc.studies.methodology import THESIS_RULE, table_4_1_rule
from lg_avc.audit import symbolic

__all__ = ["printed_forms", "sympy_integer", "avc_sympy_symbols", "printed_eq_4_7", "printed_eq_4_8_first_line", "printed_eq_4_8_coefficients", "printed_eq_4_8_expanded", "printed_eq_4_9", "printed_eq_4_16", "printed_eq_4_40", "modal_symbols", "printed_eq_4_44", "printed_eq_A_11", "derived_det_unexpanded", "derived_constant_term", "derived_coefficients", "derived_numerator", "printed_numerator", "printed_input_term", "derived_input_term", "derived_modal_AB", "printed_modal_AB", "derived_modal_output", "printed_modal_output", "printed_A_7", "derived_A_7", "derived_A_11", "printed_A_11_AB", "derived_before_avc_sign", "derived_rhp_count", "printed_count", "rhp_definitions", "printed_spring_slope", "stiffness_unit", "rule_value", "printed_resolution_of", "phase_forms", "printed_pair_motion", "matrices_45", "derived_matrices_45", "printed_40", "derived_40"]


@checked(n=integer())
def sympy_integer(n: int):
    return sp.Integer(n)


def avc_sympy_symbols():
    return symbolic.avc_symbols()


def _printed_eq_4_5():
    S = avc_sympy_symbols()
    M1, M2, k1, k2, k3, c = (S[n] for n in ("M1", "M2", "k1", "k2", "k3", "c"))
    return (sp.Matrix([[M1, 0], [0, M2]]), sp.Matrix([[c, -c], [-c, c]]),
            sp.Matrix([[k1 + k2, -k2], [-k2, k2 + k3]]))


def printed_eq_4_7():
    S = avc_sympy_symbols()
    M1, M2, k1, k2, k3, c, s = (S[n] for n in ("M1", "M2", "k1", "k2", "k3", "c", "s"))
    return sp.Matrix([[M1 * s**2 + c * s + (k1 + k2), -c * s - k2],
                      [-c * s - k2, M2 * s**2 + c * s + (k2 + k3)]])


def printed_eq_4_8_first_line():
    S = avc_sympy_symbols()
    M1, M2, k1, k2, k3, c, s = (S[n] for n in ("M1", "M2", "k1", "k2", "k3", "c", "s"))
    return (M1 * s**2 + c * s + (k1 + k2)) * (M2 * s**2 + c * s + (k2 + k3)) - (c * s - k2)**2


def printed_eq_4_8_coefficients():
    """The printed second line of eq. 4.8, coefficient by coefficient (s^4 .. s^0)."""
    S = avc_sympy_symbols()
    M1, M2, k1, k2, k3, c = (S[n] for n in ("M1", "M2", "k1", "k2", "k3", "c"))
    return [M1 * M2, M1 * c + M2 * c, M1 * (k2 + k3) + M2 * (k1 + k2),
            c * (k2 + k3) + c * (k1 + k2) - 2 * c * k2,
            (k1 + k2) * (k2 - k3) - k2**2]


def printed_eq_4_8_expanded():
    s = avc_sympy_symbols()["s"]
    return sum(a * s**(4 - i) for i, a in enumerate(printed_eq_4_8_coefficients()))


def printed_eq_4_9():
    """Eq. 4.9a-d over the symbol Den; '-cs - k2/Den' read as (-c s - k2)/Den."""
    S = avc_sympy_symbols()
    M1, M2, k1, k2, k3, c, s = (S[n] for n in ("M1", "M2", "k1", "k2", "k3", "c", "s"))
    c_1, c_4 = sp.symbols("c_1 c_4", positive=True)
    Den = sp.Symbol("Den")
    return sp.Matrix([[(M1 * s**2 + c_1 * s + (k1 + k2)) / Den, (-c * s - k2) / Den],
                      [(-c * s - k2) / Den, (M2 * s**2 - c_4 * s + (k2 + k3)) / Den]])


def printed_eq_4_16():
    """A (eq. 4.16a), B (eq. 4.13, 4.16b) and C (eq. 4.17a)."""
    S = avc_sympy_symbols()
    M1, M2, k1, k2, k3, c, F1, F2 = (S[n] for n in ("M1", "M2", "k1", "k2", "k3", "c", "F1", "F2"))
    A = sp.Matrix([[0, 1, 0, 0],
                   [-(k1 + k2) / M1, -c / M1, k2 / M1, c / M1],
                   [0, 0, 0, 1],
                   [k2 / M2, c / M2, -(k2 + k3) / M2, -c / M2]])
    B = sp.Matrix([[0, 0], [-F1 / M1, 0], [0, 0], [0, F2 / M2]])
    C = sp.Matrix([[1, 0, 0, 0], [0, 0, 1, 0]])
    D = sp.Matrix([[0], [0]])
    return A, B, C, D


def printed_eq_4_40():
    """Mass and stiffness of eq. 4.40: ``m z1'' + 4k z1 - 3k z2 = -F1``, ``m z2'' - 3k z1 + k z2 = F2``."""
    m, k = sp.symbols("m k", positive=True)
    return sp.Matrix([[m, 0], [0, m]]), sp.Matrix([[4 * k, -3 * k], [-3 * k, k]])


def modal_symbols():
    w1, w2, z1, z2 = sp.symbols("omega1 omega2 zeta1 zeta2", positive=True)
    f1, f2 = sp.symbols("F_p1 F_p2", real=True)
    return w1, w2, z1, z2, f1, f2


def printed_eq_4_44():
    _, w2, _, z2, f1, f2 = modal_symbols()
    A = sp.Matrix([[0, 1, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1], [0, 0, -w2**2, -2 * z2 * w2]])
    B = sp.Matrix([0, -f1, 0, f2])
    return A, B


def printed_eq_A_11():
    f2 = sp.Symbol("F_p2", real=True)
    return sp.Matrix([[0, 1], [0, 0]]), sp.Matrix([0, -f2])


def printed_forms() -> dict[str, Any]:
    """Every transcribed printed form, by equation (for the notebook and tests)."""
    A, B, C, D = printed_eq_4_16()
    return {
        "eq. 4.5": _printed_eq_4_5(), "eq. 4.7": printed_eq_4_7(),
        "eq. 4.8 first line": printed_eq_4_8_first_line(),
        "eq. 4.8 second line": printed_eq_4_8_expanded(),
        "eq. 4.9": printed_eq_4_9(), "eq. 4.16": (A, B, C, D),
        "eq. 4.40": printed_eq_4_40(), "eq. 4.44": printed_eq_4_44(),
        "eq. A.11": printed_eq_A_11(),
    }


def derived_det_unexpanded():
    Z = symbolic.dynamic_stiffness()
    return Z[0, 0] * Z[1, 1] - Z[0, 1] * Z[1, 0]


def derived_constant_term():
    return symbolic.symbolic_characteristic_polynomial().subs(avc_sympy_symbols()["s"], 0)


@checked(powers=sequence(integer(ge=0, le=4)))
def derived_coefficients(powers=(4, 3, 2, 1, 0)):
    poly = sp.Poly(symbolic.symbolic_characteristic_polynomial(), avc_sympy_symbols()["s"])
    return [sp.factor(poly.coeff_monomial(avc_sympy_symbols()["s"] ** k)) for k in powers]


@checked(i=integer(ge=0, le=1), j=integer(ge=0, le=1))
def derived_numerator(i: int, j: int):
    return symbolic.transfer_numerators()[i, j]


@checked(i=integer(ge=0, le=1), j=integer(ge=0, le=1))
def printed_numerator(i: int, j: int):
    return printed_eq_4_9()[i, j]


def printed_input_term():
    return printed_eq_4_16()[1]


def derived_input_term():
    _, B, _, _ = symbolic.avc_state_matrices("thesis")
    return B * sp.Matrix(sp.symbols("u1 u2", real=True))


def derived_modal_AB():
    A, B, _, _ = symbolic.modal_state_matrices()
    return sp.Matrix.hstack(A, B)


def printed_modal_AB():
    A, B = printed_eq_4_44()
    return sp.Matrix.hstack(A, B)


def derived_modal_output():
    """``z = Phi x_p``: the physical displacements from the modal states (section 4.4.4, step 3)."""
    _, _, Cp, _ = symbolic.modal_state_matrices()
    Phi = sp.Matrix(2, 2, sp.symbols("phi11 phi12 phi21 phi22", real=True))
    return Phi * Cp


def printed_modal_output():
    return sp.eye(4)


def printed_A_7():
    y1, y2 = sp.symbols("y1 y2", real=True)
    return sp.Matrix([[1, 0]]) * sp.Matrix([y1, y2])


def derived_A_7():
    _, _, C, _ = symbolic.first_order_form(*symbolic.before_avc_matrices())
    return C * sp.Matrix(sp.symbols("x1 x2", real=True))


def derived_A_11():
    A, B, _, _ = symbolic.before_avc_modal_state_matrices()
    return sp.Matrix.hstack(A, B)


def printed_A_11_AB():
    return sp.Matrix.hstack(*printed_eq_A_11())


def derived_before_avc_sign():
    """``sign(max Re p)`` over the poles of eq. A.3 (0: on the imaginary axis)."""
    s = avc_sympy_symbols()["s"]
    den = sp.denom(symbolic.symbolic_before_avc_transfer_function())
    return sp.Max(*[sp.sign(sp.re(r)) for r in sp.roots(sp.Poly(den, s))])


def derived_rhp_count():
    return sp.Integer(symbolic.routh_sign_changes(symbolic.symbolic_characteristic_polynomial()))


@checked(key=text())
def printed_count(key: str):
    return sp.Integer(int(round(printed_value(key).value)))


def rhp_definitions():
    p = sp.Symbol("p")
    return sp.Eq(sp.im(p), 0), sp.re(p) > 0


def printed_spring_slope():
    return sp.Symbol("k", positive=True)


@checked(printed=flag())
def stiffness_unit(printed: bool):

    if printed:
        return u.convert_to(u.newton / u.meter, [u.kilogram, u.meter, u.second])
    T = TABLE_4_1["3BM"].cycle_time * u.second
    k3 = THESIS_RULE.factor * THESIS_RULE.lg_block_over_pra / T**2  # the rule, with units
    _, unit = sp.sympify(k3).as_coeff_Mul()
    return unit


@checked(case=choice(tuple(TABLE_4_1)), name=choice(('k1', 'k2', 'k3', 'c')))
def rule_value(case: str, name: str) -> float:

    p = TABLE_4_1[case]
    return getattr(table_4_1_rule(p.cycle_time, p.M2), name)


@checked(key=text())
def printed_resolution_of(key: str) -> float:

    return printed_resolution(printed_value(key).value)


@checked(printed=flag())
def phase_forms(printed: bool):
    w, t, phi = sp.symbols("omega t phi", real=True)
    if printed:
        return sp.simplify(sp.im(sp.exp(sp.I * w * t + phi)))
    return sp.simplify(sp.im(sp.exp(sp.I * (w * t + phi))))


def printed_pair_motion():
    sigma, a, t = sp.symbols("sigma a t", real=True)
    return 2 * sp.exp(sigma * t) * a  # 2 e^{sigma t} Re(x), x = a + j b


def matrices_45():
    M, C, K = _printed_eq_4_5()
    return sp.Matrix.hstack(M, C, K)


def derived_matrices_45():
    M, C, K, _ = symbolic.avc_matrices()
    return sp.Matrix.hstack(M, C, K)


def printed_40():
    return sp.Matrix.hstack(*printed_eq_4_40())


def derived_40():
    M, _, K, _ = symbolic.avc_matrices()
    return sp.Matrix.hstack(M, K)
