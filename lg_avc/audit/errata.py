"""The errata of the thesis: each printed form against its derivation from the equations
of motion, what the difference changes, and the printed forms found to agree.

An :class:`Erratum` pairs a printed form (transcribed in :mod:`lg_avc.audit.printed_forms`,
or a printed number of the ledger) with its derivation (sympy, :mod:`lg_avc.audit.symbolic`,
or the model); :meth:`Erratum.holds` re-derives both, so the list cannot drift from the
algebra. :data:`ERRATA` holds the AVC model's (abstract, Chapters III, IV, VI, Appendix A)
and then Chapter V's and Appendix E's, in thesis order; :data:`CONFIRMED` the
:class:`Confirmation` entries; :data:`MATRIX_AUDIT` every printed Chapter V matrix.
"""

from __future__ import annotations

import dataclasses
import math
import numpy as np
import sympy as sp
from collections.abc import Callable
from sympy.physics import units as u
from typing import Any

from lg_avc.audit import symbolic as sy
from lg_avc.audit.printed import printed_value
from lg_avc.audit.printed_forms import printed_form
from lg_avc.core.frequency import printed_resolution
from lg_avc.core.parameters import TABLE_4_1
from lg_avc.core.validation import UnknownNameError, reject
from lg_avc.studies.methodology import THESIS_RULE, table_4_1_rule

__all__ = ["IMPACTS", "Erratum", "Confirmation", "differs", "latex", "plain_text", "MATRIX_AUDIT",
           "ERRATA", "CONFIRMED", "erratum"]


#: What an erratum does to the thesis's results, mildest first: ``"none"`` (a misprint no
#: result depends on), ``"number"`` (a printed number is off), ``"figure"`` (a printed figure
#: is affected), ``"conclusion"`` (a stated conclusion does not follow).
IMPACTS = ("none", "number", "figure", "conclusion", "unassessed")


@dataclasses.dataclass(frozen=True)
class Erratum:
    """One discrepancy between the printed thesis and its own equations.

    ``printed()`` and ``derived()`` return the two forms (sympy objects or numbers);
    ``location`` is the equation, table or section ("Eq. 4.8"), ``chapter`` a Roman numeral,
    "Abstract" or "Appendix A"; ``check`` says how it was checked, ``consequence`` what it
    changes; ``lhs`` is the LaTeX of the quantity both forms give; ``tolerance`` the absolute
    tolerance for numbers (the printed resolution); ``impact`` one of :data:`IMPACTS`.
    """

    id: str
    location: str
    chapter: str
    title: str
    printed: Callable[[], Any]
    derived: Callable[[], Any]
    check: str
    consequence: str
    lhs: str = ""
    tolerance: float = 0.0
    impact: str = "unassessed"

    def holds(self) -> bool:
        """Re-derive and confirm the printed form still differs."""
        return differs(self.printed(), self.derived(), abs_tol=self.tolerance)

    def printed_latex(self) -> str:
        return latex(self.printed())

    def derived_latex(self) -> str:
        return latex(self.derived())


@dataclasses.dataclass(frozen=True)
class Confirmation(Erratum):
    """A printed form checked like an erratum and found to agree."""

    impact: str = "none"

    def agrees(self) -> bool:
        """Re-derive and confirm the printed form equals the derived one."""
        return not self.holds()


def _nonzero_somewhere(expr) -> bool:
    """True if ``expr`` does not vanish at one of two fixed rational points in (0.5, 1.5)
    (so positivity assumptions hold): then it is not identically zero."""
    symbols = sorted(expr.free_symbols, key=str)
    if not all(isinstance(x, sp.Symbol) for x in symbols):
        return False  # matrix elements and the like: decide symbolically
    for shift in (0.0, 0.3819660113):
        values = {x: sp.Rational(int(1e6 * (0.5 + (0.7548776662 * (i + 1) + shift) % 1.0)), 10**6)
                  for i, x in enumerate(symbols)}
        try:
            value = complex(expr.subs(values).evalf(30))
        except (TypeError, ValueError, ZeroDivisionError):
            return False
        if math.isfinite(value.real) and math.isfinite(value.imag) and abs(value) > 1e-15:
            return True
    return False


def _is_zero(expr) -> bool:
    """True if a sympy expression is identically zero."""
    expr = sp.sympify(expr)
    if expr == 0:
        return True
    if _nonzero_somewhere(expr):
        return False
    num = sp.expand(sp.numer(sp.together(sp.expand(expr))))
    if num == 0:
        return True
    symbols = sorted(num.free_symbols, key=str)
    if symbols and num.is_polynomial(*symbols) and not num.atoms(sp.Function):
        return False  # a non-zero polynomial in independent symbols
    return sp.simplify(num) == 0


def _beyond(gap: float, a: float, b: float, rel_tol: float, abs_tol: float) -> bool:
    return gap > max(abs_tol, rel_tol * max(abs(a), abs(b), 1e-300))


def differs(printed: Any, derived: Any, rel_tol: float = 1e-9, abs_tol: float = 0.0) -> bool:
    """True if the printed form differs from the derived one.

    Numbers differ beyond ``max(abs_tol, rel_tol * scale)`` (``abs_tol``: the printed
    resolution); expressions and matrices if their difference is not identically zero
    (matrices of different shapes always differ); relations and booleans (definitions) if
    they are not structurally equal.
    """
    number = (int, float, np.integer, np.floating)
    if isinstance(printed, number) and isinstance(derived, number) \
            and not isinstance(printed, bool) and not isinstance(derived, bool):
        gap = abs(float(printed) - float(derived))
        return _beyond(gap, float(printed), float(derived), rel_tol, abs_tol)
    p, d = sp.sympify(printed), sp.sympify(derived)
    if isinstance(p, sp.MatrixBase) or isinstance(d, sp.MatrixBase):
        if not (isinstance(p, sp.MatrixBase) and isinstance(d, sp.MatrixBase)):
            return True
        p, d = sp.Matrix(p), sp.Matrix(d)
        return p.shape != d.shape or not all(_is_zero(x) for x in (p - d))
    if isinstance(p, (sp.Rel, sp.logic.boolalg.Boolean)) or \
            isinstance(d, (sp.Rel, sp.logic.boolalg.Boolean)):
        return p != d
    if p.is_number and d.is_number:
        return _beyond(abs(complex(p - d)), complex(p), complex(d), rel_tol, abs_tol)
    return not _is_zero(p - d)


def _shown(value, to_text) -> str:
    if isinstance(value, (float, np.floating)):
        return format(float(value), ".6g")
    try:
        return to_text(value)
    except Exception:  # noqa: BLE001 - any printable object
        return str(value)


def latex(value) -> str:
    """LaTeX of a sympy object or number (floats to 6 digits)."""
    return _shown(value, sp.latex)


def plain_text(value) -> str:
    """Plain text of a sympy object or number (floats to 6 digits)."""
    return _shown(value, sp.sstr)


# ------------------------------------------------------- derived forms that need a few lines

def _printed_count(key: str):
    return sp.Integer(int(round(printed_value(key).value)))


def _rhp_count():
    """Right-half-plane roots of the derived characteristic polynomial (Routh-Hurwitz)."""
    return sp.Integer(sy.routh_sign_changes(sy.symbolic_characteristic_polynomial()))


def _rule(case: str):
    """The Table 4.1 rule (lg_avc.studies.methodology) at a case's cycle time and M2."""
    p = TABLE_4_1[case]
    return table_4_1_rule(p.cycle_time, p.M2)


def _rule_unit():
    """The unit of the rule ``k3 = 2 r / T^2`` evaluated with units."""
    T = TABLE_4_1["3BM"].cycle_time * u.second
    k3 = THESIS_RULE.factor * THESIS_RULE.lg_block_over_pra / T**2
    return sp.sympify(k3).as_coeff_Mul()[1]


def _det_unexpanded():
    Z = sy.dynamic_stiffness()
    return Z[0, 0] * Z[1, 1] - Z[0, 1] * Z[1, 0]


def _leading_coefficients():
    """The s^4 ... s^1 coefficients of the derived characteristic polynomial, factorised."""
    s = sy.avc_symbols()["s"]
    poly = sp.Poly(sy.symbolic_characteristic_polynomial(), s)
    return sp.Matrix([[sp.factor(poly.coeff_monomial(s**k)) for k in (4, 3, 2, 1)]])


def _pair_motion():
    """The real motion of a conjugate eigen-pair (eq. 4.24): ``e^{lambda t} x + conj(...)``
    with ``lambda = sigma + j omega``, ``x = a + j b``."""
    sigma, omega, a, b, t = sp.symbols("sigma omega a b t", real=True)
    x = a + sp.I * b
    pair = (sp.exp((sigma + sp.I * omega) * t) * x
            + sp.exp((sigma - sp.I * omega) * t) * sp.conjugate(x))
    return sp.factor(sp.simplify(sp.expand_complex(pair)))


def _phase():
    w, t, phi = sp.symbols("omega t phi", real=True)
    return sp.simplify(sp.im(sp.exp(sp.I * (w * t + phi))))


def _omega_product():
    """``omega1^2 omega2^2 = det K / det M`` of ``K phi = omega^2 M phi``."""
    M, _, K, _ = sy.avc_matrices()
    return sp.factor(K.det() / M.det())


def _modal_output():
    """``z = Phi x_p``: the physical displacements from the modal states (section 4.4.4, step 3)."""
    Phi = sp.Matrix(2, 2, sp.symbols("phi11 phi12 phi21 phi22", real=True))
    return Phi * sy.modal_state_matrices()[2]


def _before_avc_tf():
    """``Z2/F2`` of eq. A.1."""
    _, _, _, Bf = sy.avc_matrices(before_avc=True)
    return sp.cancel(Bf[0, 0] / sy.dynamic_stiffness(before_avc=True)[0, 0])


def _before_avc_sign():
    """``sign(max Re p)`` over the poles of eq. A.3 (0: on the imaginary axis)."""
    s = sy.avc_symbols()["s"]
    return sp.Max(*[sp.sign(sp.re(r)) for r in sp.roots(sp.Poly(sp.denom(_before_avc_tf()), s))])


def _riccati_derived():
    P, B, R = sp.MatrixSymbol("P", 4, 4), sp.MatrixSymbol("B", 4, 1), sp.MatrixSymbol("R", 1, 1)
    return sp.Matrix(P * B * R.I * B.T * P)


def _chapter_v(model: str, name: str) -> dict:
    """``printed`` and ``derived`` of one Chapter V matrix."""
    return {"printed": lambda: sy.printed_matrices(model)[name],
            "derived": lambda: sy.derived_matrices(model)[name]}


#: Abstract, Chapter III, IV, VI and Appendix A entries, in thesis order.
_ERRATA_AVC_MODEL: tuple[Erratum, ...] = (
    Erratum(
        id="abstract_real_rhp_pole", location="Abstract", chapter="Abstract",
        title="'a real pole at the right hand side of complex plane'", lhs=r"N_{\mathrm{RHP}}",
        printed=lambda: _printed_count("abstract.all.rhp_real_poles"), derived=_rhp_count,
        check="Routh-Hurwitz on the derived det(M s^2 + C s + K) with every parameter a positive "
              "symbol: the Hurwitz determinants are c (M1 + M2), c [M1^2 (k2 + k3) + 2 M1 M2 k2 "
              "+ M2^2 (k1 + k2)], c^2 (M2 k1 - M1 k3)^2 and c^2 (M2 k1 - M1 k3)^2 (k1 k2 + k1 k3 "
              "+ k2 k3): no sign change, so no pole in the right half plane for any positive "
              "parameters (a pair on the imaginary axis only if c = 0 or M2 k1 = M1 k3). "
              "Numerically: no RHP pole for 3BM, 5BM or 3BC.",
        consequence="The abstract's headline result does not hold for the thesis's own model; "
                    "section 7.3 ('no presence of RHP') and the text on the pole-zero maps "
                    "(Figures 4.3, 4.4: all poles on the left) agree with the derivation. The "
                    "printed eq. 4.8 (entry eq4_8_constant_term) has exactly one real positive "
                    "root for every case, and so has the modal section's indefinite stiffness "
                    "matrix eq. 4.40 (entry eq4_40_textbook_stiffness, det -5 k^2): two printed "
                    "equations produce the abstract's claim, and nothing shows which one the "
                    "author computed.", impact="conclusion"),
    Erratum(
        id="eq3_4_linear_spring_slope", location="Eq. 3.2-3.4", chapter="III",
        title="Linear air-spring law F = k x: its sign depends on how x is defined",
        lhs=r"\frac{dF}{dx}", printed=lambda: printed_form("eq. 3.4"),
        derived=lambda: sp.diff(sy.symbolic_air_spring_force(), sy.air_spring_symbols()["x"]),
        check="dF/dx of eq. 3.2 by sympy, with x the distance from TDC as eq. 3.2 defines it: "
              "negative for every x > -l (the compression force grows towards TDC, x "
              "decreasing), so F = k x with k > 0 has the opposite slope. Measured as the "
              "compression (towards TDC) instead, the same law has the right sign; eq. 3.4 does "
              "not say which x it means, so this is a sign convention left undefined rather than "
              "a wrong law. About an operating point x0 the linear law is dF = -k dx with k = n "
              "F(x0)/(x0 + l) (lg_avc.studies.methodology.air_spring_stiffness).",
        consequence="None on the thesis's results: eq. 3.4 is never evaluated and the air spring "
                    "does not enter Table 4.1. Notebook 03 evaluates the correct linearisation "
                    "with the Table A.1 geometry: orders of magnitude stiffer than k3.",
        impact="none"),
    Erratum(
        id="table4_1_stiffness_units", location="Table 4.1, section 4.1.4", chapter="IV",
        title="The rule that reproduces the printed stiffnesses does not give a stiffness",
        lhs=r"[k]", printed=lambda: printed_form("Table 4.1 unit of k"), derived=_rule_unit,
        check="k3 = 2 r / T^2 (r = LG block/PRA = 4, T = 0.22 s), the rule that reproduces 8 of "
              "the 12 printed entries to the last digit and a 9th with k2 summed after rounding "
              "(lg_avc.studies.methodology), evaluated with sympy.physics.units: 1/s^2, against "
              "N/m = kg/s^2 printed. The printed numbers are 2 r/T^2 N/m only if the mass ratio "
              "r is read as a mass in kg.",
        consequence="The stiffnesses (and c) are fixed by the cycle time alone, k ~ 1/T^2 and c "
                    "~ 1/T, not by the hardware: the natural frequencies are the same fractions "
                    "(about a tenth and a quarter) of the cycle rate 2 pi/T in every case "
                    "(notebook 03), so the 5BM model is the 3BM model with time compressed by "
                    "0.14/0.22, and Chapter VI's ranking of the cases by resonant frequency "
                    "restates the ratio of the cycle times.", impact="conclusion"),
    Erratum(
        id="table4_1_k2_3bm", location="Table 4.1 (3BM and 3BC)", chapter="IV",
        title="k2 is not k1 + k3 for 3BM and 3BC", lhs=r"k_2\ (\mathrm{N/m})",
        printed=lambda: printed_value("table_4_1.3bm.k2").value, derived=lambda: _rule("3BM").k2,
        tolerance=printed_resolution(printed_value("table_4_1.3bm.k2").value),
        check="section 4.1.1 ('k2 ... of k1 and k3 in parallel') with the rule values of k1 and "
              "k3; the printed k1 + printed k3 gives the same last digits. The same sum "
              "reproduces the printed 5BM k2 exactly.",
        consequence="k2 of 3BM and 3BC is 0.1 % low, a one-digit misprint; the natural "
                    "frequencies and the z22 anti-resonance move by less than 0.1 %, the decay "
                    "rates by less than 0.2 % (notebook 08). No figure or conclusion changes.",
        impact="number"),
    Erratum(
        id="table4_1_c_5bm", location="Table 4.1 (5BM)", chapter="IV",
        title="c of 5BM does not follow c = 2 zeta sqrt(k2 M2)", lhs=r"c\ (\mathrm{N\,s/m})",
        printed=lambda: printed_value("table_4_1.5bm.c").value, derived=lambda: _rule("5BM").c,
        tolerance=printed_resolution(printed_value("table_4_1.5bm.c").value),
        check="c = 2 zeta sqrt(k2 M2) with zeta = 0.02 reproduces the printed 3BM and 3BC value; "
              "for 5BM it does not, with the rule or the printed k2; no other hypothesis tried "
              "(1/T scaling from 3BM, zeta = 0.02032) gives the printed value (ledger row "
              "table_4_1.5bm.c).",
        consequence="The 5BM damping is a fraction of a percent below the rule (a design ratio "
                    "just under 2 %); the damped poles' real parts scale with it, the "
                    "frequencies do not move (notebook 08). No figure or conclusion changes.",
        impact="number"),
    Erratum(
        id="sec4_2_2_rhp_named_real_poles", location="Section 4.2.2, list of abbreviations",
        chapter="IV", title="'RHP' defined as 'real poles'",
        lhs=r"p \text{ is an 'RHP' pole} \iff", printed=lambda: printed_form("section 4.2.2"),
        derived=lambda: sp.re(sp.Symbol("p")) > 0,
        check="definitions: a real pole has Im p = 0, a right-half-plane pole Re p > 0; the "
              "thesis names the second set by the first ('If there are poles on the right hand "
              "side ... it is known as real poles (RHP)').",
        consequence="The Abstract ('a real pole at the right hand side') and section 7.3 ('No "
                    "presence of RHP') use one acronym for two different sets, so they cannot be "
                    "reconciled as written. For the derived model both sets are empty, so under "
                    "either reading the model is stable.", impact="conclusion"),
    Erratum(
        id="eq4_8_first_line", location="Eq. 4.8, first line", chapter="IV",
        title="(cs - k2)^2 instead of (cs + k2)^2", lhs=r"\mathrm{Den}",
        printed=lambda: printed_form("eq. 4.8 first line"), derived=_det_unexpanded,
        check="determinant of eq. 4.7 (sympy). Expanding the printed first line gives the "
              "s-coefficient c (k1 + k3) + 4 c k2, while the printed second line has c (k1 + k3) "
              "(the derived value): the two printed lines disagree with each other.",
        consequence="None on the thesis's results (its expansion, the second line, has the "
                    "derived s-term). Coded, it would damp the LM-dominated mode far more "
                    "strongly (notebook 08 lists its roots); it puts no pole in the RHP.",
        impact="none"),
    Erratum(
        id="eq4_8_constant_term", location="Eq. 4.8, constant term", chapter="IV",
        title="(k1 + k2)(k2 - k3) - k2^2 instead of (k1 + k2)(k2 + k3) - k2^2",
        lhs=r"\mathrm{Den}(s=0)", printed=lambda: printed_form("eq. 4.8 coefficients")[-1],
        derived=lambda: sy.symbolic_characteristic_polynomial().subs(sy.avc_symbols()["s"], 0),
        check="constant coefficient of the derived det(M s^2 + C s + K) (sympy); the other four "
              "printed coefficients agree (confirmation eq4_8_s4_to_s1).",
        consequence="The printed constant term is k1 k2 - k1 k3 - k2 k3, negative for every case "
                    "of Table 4.1, while the other coefficients are positive: one sign change "
                    "(Descartes), so exactly one real positive root, a real pole in the right "
                    "half plane: the abstract's claim. The derived constant term is det K > 0 "
                    "and the derived polynomial is Hurwitz (abstract_real_rhp_pole).",
        impact="conclusion"),
    Erratum(
        id="eq4_9a_z11", location="Eq. 4.9a", chapter="IV",
        title="Z1/F1: numerator of Z2/F2, an undefined 'c1', and no minus sign", lhs=r"Z_1/F_1",
        printed=lambda: printed_form("eq. 4.9")[0, 0],
        derived=lambda: sy.transfer_numerators()[0, 0],
        check="Cramer's rule on eq. 4.7 with the right-hand side (-F1, F2) (sympy); equals "
              "lg_avc.core.avc.avc_transfer_matrix(p, 'newton')[0, 0] at random s and "
              "parameters (tests).",
        consequence="None on the thesis's results: no printed number depends on z11.",
        impact="none"),
    Erratum(
        id="eq4_9b_z12_sign", location="Eq. 4.9b", chapter="IV",
        title="Z1/F2 printed with the sign of Z2/F1 (and as '-cs - k2/Den')", lhs=r"Z_1/F_2",
        printed=lambda: printed_form("eq. 4.9")[0, 1],
        derived=lambda: sy.transfer_numerators()[0, 1],
        check="Cramer's rule on eq. 4.7 (sympy); checked against "
              "lg_avc.core.avc.avc_transfer_matrix numerically (tests).",
        consequence="As printed z12 = z21. Derived z12 = -z21 at every frequency because F1 acts "
                    "as -F1 (eq. 4.1): the 180 deg phase difference section 4.3.5 reports and "
                    "attributes to 'the consideration of available forces': the thesis's text "
                    "describes the derived behaviour. No number changes.", impact="none"),
    Erratum(
        id="eq4_9d_z22", location="Eq. 4.9d", chapter="IV",
        title="Z2/F2: numerator of Z1/F1, an undefined 'c4' with a minus sign", lhs=r"Z_2/F_2",
        printed=lambda: printed_form("eq. 4.9")[1, 1],
        derived=lambda: sy.transfer_numerators()[1, 1],
        check="Cramer's rule on eq. 4.7 (sympy); checked against "
              "lg_avc.core.avc.avc_transfer_matrix numerically (tests).",
        consequence="With c4 = c the printed numerator would put the zeros of z22 in the right "
                    "half plane (Re = c/(2 M2) > 0, against section 7.3's 'all zeros on the "
                    "left') and the LG anti-resonance at sqrt((k2 + k3)/M2) instead of sqrt((k1 "
                    "+ k2)/M1). Table 6.2's LG zero frequencies lie near the derived values "
                    "(notebook 08), so the thesis's results were computed from the correct "
                    "numerator: a misprint.", impact="none"),
    Erratum(
        id="eq4_13_input_term", location="Eq. 4.13 (also eq. A.6)", chapter="IV",
        title="The input vector u is missing from the state equation",
        lhs=r"\dot{\mathbf{x}} - \mathbf{A}\mathbf{x}",
        printed=lambda: printed_form("eq. 4.16")[1],
        derived=lambda: (sy.avc_state_matrices("thesis")[1]
                         * sp.Matrix(sp.symbols("u1 u2", real=True))),
        check="first-order form of eq. 4.5 (sympy): the forcing term is B u, 4 x 1; the printed "
              "equation adds the 4 x 2 matrix B itself (eq. 4.16 restores B u).",
        consequence="None (notation).", impact="none"),
    Erratum(
        id="eq4_15_direct_transmission", location="Eq. 4.15, 4.17b", chapter="IV",
        title="D printed as a 2 x 1 column for a system with two inputs", lhs=r"\mathbf{D}",
        printed=lambda: printed_form("eq. 4.16")[3],
        derived=lambda: sy.avc_state_matrices("thesis")[3],
        check="first-order form of eq. 4.5 (sympy): two outputs, two inputs.",
        consequence="None (notation).", impact="none"),
    Erratum(
        id="eq4_24_real_motion", location="Eq. 4.24, last line", chapter="IV",
        title="The real motion of a mode drops the rotation e^{j omega t}",
        lhs=r"e^{\lambda t}x + e^{\bar\lambda t}\bar{x}", printed=lambda: printed_form("eq. 4.24"),
        derived=_pair_motion,
        check="sympy on e^{(sigma + j omega) t} x + e^{(sigma - j omega) t} conj(x) with x = a + "
              "j b: 2 e^{sigma t} Re(x e^{j omega t}), not 2 e^{sigma t} Re(x).",
        consequence="As printed a mode would decay without oscillating; the text around it "
                    "(counter-rotating vectors) describes the derived form, which "
                    "lg_avc.core.modal.complex_mode_motion uses. No result depends on the "
                    "misprint.", impact="none"),
    Erratum(
        id="eq4_28_phase", location="Eq. 4.28", chapter="IV",
        title="Im(e^{j omega t + phi}) instead of Im(e^{j (omega t + phi)})",
        lhs=r"\mathbf{x}_i / \mathbf{x}_{mi}", printed=lambda: printed_form("eq. 4.28"),
        derived=_phase,
        check="sympy: the printed exponential gives e^phi sin(omega t), not the sin(omega t + "
              "phi) on the left of the same equation.", consequence="None (notation).",
        impact="none"),
    Erratum(
        id="eq4_40_textbook_stiffness", location="Eq. 4.40", chapter="IV",
        title="The physical-coordinate EOM of the modal section are not those of eq. 4.5",
        lhs=r"[\mathbf{M}\ \ \mathbf{K}]",
        printed=lambda: sp.Matrix.hstack(*printed_form("eq. 4.40")),
        derived=lambda: sp.Matrix.hstack(*sy.avc_matrices()[0:3:2]),
        check="compared with M and K derived from eq. 4.1-4.2. The printed K = k [[4, -3], [-3, "
              "1]] has det -5 k^2 < 0: it is indefinite (one negative eigenvalue omega^2, i.e. a "
              "real pole in the RHP) and has no zero eigenvalue, so not even the rigid-body mode "
              "of eq. 4.42a follows from it. Also announced 'with consideration on damping "
              "effect' and printed without damping.",
        consequence="The modal development (eq. 4.40-4.45, Figures 4.13-4.16) starts from an "
                    "example unrelated to the AVC model (apparently copied from a textbook; eq. "
                    "4.32-4.39, which it cites, are not printed). Its conclusions are those of "
                    "eq4_42a_rigid_body_mode.", impact="conclusion"),
    Erratum(
        id="eq4_42a_rigid_body_mode", location="Eq. 4.42a, 4.43b", chapter="IV",
        title="A rigid-body mode x_p1'' = -F_p1 in a model grounded through k1 and k3",
        lhs=r"\omega_1^2\,\omega_2^2", printed=lambda: sp.Integer(0), derived=_omega_product,
        check="product of the squared undamped natural frequencies, det K / det M (sympy): "
              "positive for all positive stiffnesses, so both modes are elastic "
              "(lg_avc.core.modal.undamped_modes gives their frequencies). The printed mode 1 "
              "has omega1 = 0 and no damping term.",
        consequence="The rigid-body mode is why Figure 4.13(b) 'shows no motion' and why "
                    "sections 4.4.7, 4.5 and 7.3 reject the modal approach as a 'contradiction "
                    "to the dynamic modeling'. With the two elastic modes the "
                    "proportional-damped model moves and matches the exact one except for the "
                    "damping of the in-phase mode (notebook 04).", impact="conclusion"),
    Erratum(
        id="eq4_44_modal_state_space", location="Eq. 4.44", chapter="IV",
        title="Modal state matrices with a zero row for mode 1 and -F_p1",
        lhs=r"[\mathbf{A}_p\ \ \mathbf{B}_p]",
        printed=lambda: sp.Matrix.hstack(*printed_form("eq. 4.44")),
        derived=lambda: sp.Matrix.hstack(*sy.modal_state_matrices()[:2]),
        check="first-order form (lg_avc.audit.symbolic.avc.first_order_form) of x_pi'' + 2 "
              "zeta_i omega_i x_pi' + omega_i^2 x_pi = F_pi with F_p = Phi^T f (eq. 4.41), the "
              "form eq. 4.42b prints for mode 2.",
        consequence="The printed modal model has a double pole at s = 0; below the first "
                    "resonance its response grows as 1/omega^2 instead of tending to the static "
                    "compliance, and the first resonance is missing (notebook 08), which is what "
                    "Figures 4.15-4.16 ('almost eliminated the resonances') describe.",
        impact="figure"),
    Erratum(
        id="eq4_45_modal_output", location="Eq. 4.45", chapter="IV",
        title="Modal output matrix is the 4 x 4 identity, not a back-transformation",
        lhs=r"\mathbf{C}_p", printed=lambda: printed_form("eq. 4.45"), derived=_modal_output,
        check="section 4.4.4 step 3: the physical displacements are z = Phi x_p (sympy, "
              "mass-normalised shapes phi_ij); the identity outputs the modal displacements and "
              "velocities.",
        consequence="Figures 4.15-4.16, 'plotted based on eq. 4.44 and 4.45', label their panels "
                    "z11 ... z22, which needs the back-transformation; "
                    "lg_avc.core.modal.modal_state_space applies it.", impact="figure"),
    Erratum(
        id="sec6_1_unstable_before_avc", location="Section 6.1", chapter="VI",
        title="'all resonances have positive magnitude, which reflect the responds of LG are "
              "unstable'", lhs=r"\operatorname{sign}\max\operatorname{Re} p",
        printed=lambda: sp.Integer(1), derived=_before_avc_sign,
        check="poles of eq. A.3 by sympy: +- j sqrt(k3/M2), on the imaginary axis (undamped, "
              "marginally stable), none in the RHP. The dB value of a resonance peak moves by 20 "
              "log10 F2 with the unit of the input (notebook 08), so its sign carries no "
              "stability information.",
        consequence="The instability claim does not follow. Before AVC the model is undamped: "
                    "its resonance is unbounded, and the finite peak magnitudes of Table 6.1 "
                    "come from the frequency grid (Chapter VI ledger rows).", impact="conclusion"),
    Erratum(
        id="eqA_7_output_equation", location="Eq. A.7", chapter="Appendix A",
        title="Output equation written in the outputs, y1 = [1 0][y1 y2]^T", lhs=r"y_1",
        printed=lambda: printed_form("eq. A.7"),
        derived=lambda: (sy.avc_state_matrices(before_avc=True)[2]
                         * sp.Matrix(sp.symbols("x1 x2", real=True))),
        check="first-order form of eq. A.1 (sympy): y1 = C x with x = (z2, z2').",
        consequence="None (notation).", impact="none"),
    Erratum(
        id="eqA_8_modal_drops_k3", location="Eq. A.8-A.11", chapter="Appendix A",
        title="The before-AVC modal model drops the stiffness k3",
        lhs=r"[\mathbf{A}_p\ \ \mathbf{B}_p]",
        printed=lambda: sp.Matrix.hstack(*printed_form("eq. A.11")),
        derived=lambda: sp.Matrix.hstack(*sy.modal_state_matrices(before_avc=True)[:2]),
        check="modal transformation of eq. A.1 (sympy): phi = 1/sqrt(M2), omega^2 = k3/M2, F_p = "
              "F2/sqrt(M2), modal damping added as in eq. 4.42b.",
        consequence="The printed model is a double integrator, which is why 'equation (A.11) "
                    "shows no sign of zeta'. The derived one is an oscillator at sqrt(k3/M2) "
                    "that takes a modal damping ratio like any other mode, so 'modal state-space "
                    "approach cannot apply for the case before the application of AVC' (Appendix "
                    "A, section 4.4.6) does not follow.", impact="conclusion"),
)


#: Printed forms that were checked the same way and agree.
CONFIRMED: tuple[Confirmation, ...] = (
    Confirmation(
        id="eq4_5_matrices", location="Eq. 4.3-4.5", chapter="IV",
        title="Mass, damping and stiffness matrices",
        lhs=r"[\mathbf{M}\ \ \mathbf{C}\ \ \mathbf{K}]",
        printed=lambda: sp.Matrix.hstack(*printed_form("eq. 4.5")),
        derived=lambda: sp.Matrix.hstack(*sy.avc_matrices()[:3]),
        check="Jacobians of the residual of eq. 4.1-4.2 (lg_avc.audit.symbolic.avc.avc_matrices).",
        consequence="The model of every chapter is built from these matrices."),
    Confirmation(
        id="eq4_7_dynamic_stiffness", location="Eq. 4.6-4.7", chapter="IV",
        title="Dynamic stiffness M s^2 + C s + K", lhs=r"\mathbf{M}s^2 + \mathbf{C}s + \mathbf{K}",
        printed=lambda: printed_form("eq. 4.7"), derived=sy.dynamic_stiffness,
        check="Laplace transform of eq. 4.5 with zero initial conditions (sympy).",
        consequence="-"),
    Confirmation(
        id="eq4_8_s4_to_s1", location="Eq. 4.8, second line, s^4 ... s^1", chapter="IV",
        title="The four leading coefficients of the characteristic polynomial",
        lhs=r"[a_4\ a_3\ a_2\ a_1]",
        printed=lambda: sp.Matrix([printed_form("eq. 4.8 coefficients")[:4]]),
        derived=_leading_coefficients,
        check="coefficients of the derived det(M s^2 + C s + K) (sympy).",
        consequence="Only the constant term is misprinted (eq4_8_constant_term)."),
    Confirmation(
        id="eq4_9c_z21", location="Eq. 4.9c", chapter="IV",
        title="Z2/F1 (read as (-c s - k2)/Den)", lhs=r"Z_2/F_1",
        printed=lambda: printed_form("eq. 4.9")[1, 0],
        derived=lambda: sy.transfer_numerators()[1, 0],
        check="Cramer's rule on eq. 4.7 with the right-hand side (-F1, F2) (sympy).",
        consequence="-"),
    Confirmation(
        id="eq4_16_state_matrices", location="Eq. 4.10-4.16b", chapter="IV",
        title="State and input matrices A, B (thesis input scaling)",
        lhs=r"[\mathbf{A}\ \ \mathbf{B}]",
        printed=lambda: sp.Matrix.hstack(*printed_form("eq. 4.16")[:2]),
        derived=lambda: sp.Matrix.hstack(*sy.avc_state_matrices("thesis")[:2]),
        check="first-order form of eq. 4.1-4.2 with states (z1, z1', z2, z2') and B carrying "
              "-F1/M1, F2/M2 (sympy).",
        consequence="lg_avc.core.avc.avc_state_space(p, 'thesis') is this model."),
    Confirmation(
        id="eq4_17a_output_matrix", location="Eq. 4.14-4.17a", chapter="IV",
        title="Output matrix C", lhs=r"\mathbf{C}", printed=lambda: printed_form("eq. 4.16")[2],
        derived=lambda: sy.avc_state_matrices("thesis")[2],
        check="displacement outputs of the first-order form (sympy).", consequence="-"),
    Confirmation(
        id="eqA_3_transfer_function", location="Eq. A.1-A.3", chapter="Appendix A",
        title="LG alone before AVC, Z2/F2", lhs=r"Z_2/F_2",
        printed=lambda: printed_form("eq. A.3"), derived=_before_avc_tf,
        check="Laplace transform of eq. A.1 (sympy).", consequence="-"),
    Confirmation(
        id="eqA_6_state_matrices", location="Eq. A.4-A.6", chapter="Appendix A",
        title="State matrices before AVC", lhs=r"[\mathbf{A}\ \ \mathbf{B}]",
        printed=lambda: printed_form("eq. A.6"),
        derived=lambda: sp.Matrix.hstack(*sy.avc_state_matrices("thesis", before_avc=True)[:2]),
        check="first-order form of eq. A.1 with the input carrying F2 (sympy).", consequence="-"),
    Confirmation(
        id="sec7_3_no_rhp", location="Section 7.3", chapter="VII", title="'No presence of RHP'",
        lhs=r"N_{\mathrm{RHP}}", printed=lambda: _printed_count("section_7_3.all.rhp_poles"),
        derived=_rhp_count,
        check="Routh-Hurwitz on the derived characteristic polynomial (see "
              "abstract_real_rhp_pole).",
        consequence="Section 7.3 contradicts the abstract and agrees with the model."),
)


#: Chapter V (and Appendix E) printed matrices that differ from the derived ones.
_ERRATA_QUARTER_CAR: tuple[Erratum, ...] = (
    Erratum(
        id="eq5_7_passive_road_input", location="Eq. 5.7", chapter="V",
        title="Passive [44] model: the road-velocity column L has +1 in the tyre-deflection row",
        **_chapter_v("[44] passive", "L"),
        check="x3 = zu - zr (eq. 5.5) gives x3' = x4 - zr', so L3 = -1 (sympy, from eq. "
              "5.1-5.2); eq. 5.9 prints -1 for the same model",
        consequence="With the printed L a constant road velocity leaves a permanent tyre "
                    "deflection 2 bt/kt per m/s instead of none, and the suspension-deflection "
                    "response changes sign; the derived L is used", impact="figure"),
    Erratum(
        id="eq5_12_smart_road_input", location="Eq. 5.12", chapter="V",
        title="Smart [44] model: the same sign error in L as eq. 5.7",
        **_chapter_v("[44] smart", "L"), check="as for eq. 5.7: x3' = x4 - zr' (sympy)",
        consequence="as for eq. 5.7; the derived L is used", impact="figure"),
    Erratum(
        id="eq5_17_sprung_damping_entry", location="Eq. 5.17", chapter="V",
        title="[45] state matrix: entry (1,1) printed -c_st/m_u instead of -c_st/m_s",
        **_chapter_v("[45]", "A"),
        check="eq. 5.15 divided by m_s, states (Zs', Zs, Zu', Zu) as implied by rows 2 and 4 "
              "(sympy)",
        consequence="The printed entry makes the sprung mass's own damping m_s/m_u times too "
                    "large and breaks the action-reaction symmetry of the damper; the derived A "
                    "is used for the LQR designs (Figure 5.13 draws both)", impact="figure"),
    Erratum(
        id="appE_riccati_quadratic_term", location="Appendix E", chapter="Appendix E",
        title="Algebraic Riccati equation printed with P B R^-1 instead of P B R^-1 B' P",
        printed=lambda: printed_form("Appendix E"), derived=_riccati_derived,
        check="the ARE of the LQR problem (Appendix E's own gain K = R^-1 B' P); the printed "
              "term is n x r, not n x n",
        consequence="None on the results (control.lqr solves the correct equation; the residual "
                    "is checked in the tests)", impact="none"),
)


@dataclasses.dataclass(frozen=True)
class _PrintedMatrix:
    """One printed Chapter V matrix with its derived counterpart."""

    location: str
    model: str
    name: str

    def printed(self):
        return sy.printed_matrices(self.model)[self.name]

    def derived(self):
        return sy.derived_matrices(self.model)[self.name]

    def agrees(self) -> bool:
        """True if printed and derived are the same matrix (``cancel`` of the difference of
        rational functions decides it exactly, faster than :func:`differs`)."""
        printed, derived = sp.Matrix(self.printed()), sp.Matrix(self.derived())
        return printed.shape == derived.shape and all(sp.cancel(x) == 0 for x in printed - derived)


#: Every matrix Chapter V prints, in thesis order.
MATRIX_AUDIT: tuple[_PrintedMatrix, ...] = tuple(
    _PrintedMatrix(location, model, name) for location, model, names in (
        ("Eq. 5.7", "[44] passive", ("A0", "L")),
        ("Eq. 5.9", "[44] semi-active", ("A0", "B", "L", "Phi")),
        ("Eq. 5.12", "[44] smart", ("A0", "B", "L")),
        ("Eq. 5.17", "[45]", ("A", "B1", "B2")),
        ("Eq. 5.20", "[46]", ("A",)), ("Eq. 5.21", "[46]", ("B1", "B2")),
        ("Eq. 5.22", "[46]", ("C",)), ("Eq. 5.23", "[46]", ("D",)))
    for name in names)


#: Every erratum, in thesis order: the AVC model, then Chapter V and Appendix E.
ERRATA = _ERRATA_AVC_MODEL + _ERRATA_QUARTER_CAR


def erratum(id: str) -> Erratum:
    """The entry of :data:`ERRATA` or :data:`CONFIRMED` with this id.

    Raises
    ------
    UnknownNameError
        For an unknown id (a ``KeyError``; the message lists the known ones).
    """
    entries = ERRATA + CONFIRMED
    for e in entries:
        if e.id == id:
            return e
    reject("erratum", "id", f"one of the known errata ({', '.join(e.id for e in entries)})", id,
           UnknownNameError)
