"""The erratum record: a printed form, its derivation, how it was checked and
what it changes.

:class:`Erratum` carries two callables, ``printed`` and ``derived``;
:meth:`Erratum.holds` re-derives both and confirms they still differ, so the
list cannot drift from the algebra. A :class:`Confirmation` is a printed form
checked the same way and found to agree.

Deciding whether a printed form differs from its derivation, and showing both
(LaTeX and plain text, truncated when long).

Errata and confirmations of the AVC model: the abstract, Chapters III, IV and VI
and Appendix A, in thesis order.

Each :class:`~lg_avc.audit.errata.base.Erratum` pairs a printed form
(transcribed in :mod:`lg_avc.audit.errata.printed_forms`) with its derivation
(sympy, :mod:`lg_avc.audit.symbolic.avc`, or the model); a test re-derives
every entry.

Errata of Chapter V and Appendix E: every printed quarter-car matrix against the
one derived from its equations of motion.

Every erratum and confirmation of the audit, collected from the modules that define them.
"""

from __future__ import annotations

import dataclasses
import math
import numpy as np
import sympy as sp
from collections.abc import Callable
from typing import Any

from lg_avc.audit.printed import printed_value
from lg_avc.audit.printed_forms import avc_sympy_symbols, derived_40, derived_A_11, derived_A_7, derived_before_avc_sign, derived_coefficients, derived_constant_term, derived_det_unexpanded, derived_input_term, derived_matrices_45, derived_modal_AB, derived_modal_output, derived_numerator, derived_rhp_count, matrices_45, phase_forms, printed_40, printed_A_11_AB, printed_A_7, printed_count, printed_eq_4_16, printed_eq_4_7, printed_eq_4_8_coefficients, printed_eq_4_8_first_line, printed_input_term, printed_modal_AB, printed_modal_output, printed_numerator, printed_pair_motion, printed_resolution_of, printed_spring_slope, rhp_definitions, rule_value, stiffness_unit, sympy_integer
from lg_avc.audit.symbolic import derived_matrices, printed_matrices
from lg_avc.core.validation import NONNEGATIVE, ParameterSet, UnknownNameError, anything, checked, choice, function, param, reject, text
from lg_avc.audit import symbolic

__all__ = ["IMPACTS", "Erratum", "Confirmation", "differs", "latex", "shown_latex", "shown_text", "plain_text", "PrintedMatrix", "MATRIX_AUDIT", "ERRATA", "CONFIRMED", "all_errata", "all_confirmed", "erratum"]


#: What an erratum does to the thesis's results, mildest first.
IMPACTS = ("none", "number", "figure", "conclusion", "unassessed")


@dataclasses.dataclass(frozen=True)
class Erratum(ParameterSet):
    """One discrepancy between the printed thesis and its own equations.

    Attributes
    ----------
    id : str
        Stable identifier, e.g. ``"eq4_8_constant_term"``.
    location : str
        Equation, table or section number ("Eq. 4.8").
    chapter : str
        Roman numeral, "Abstract" or "Appendix A".
    title : str
        One line.
    printed : callable
        ``printed()`` returns the printed form (sympy object or number).
    derived : callable
        ``derived()`` returns the form derived from the equations of motion.
    check : str
        How it was checked.
    consequence : str
        What it changes: a figure, a number, a conclusion, or nothing.
    lhs : str, optional
        LaTeX of the quantity both forms give (shown as ``lhs = ...``).
    tolerance : float, optional
        Absolute tolerance for numbers (the printed resolution); default 0.
    impact : str, optional
        One of :data:`IMPACTS`: ``"none"`` (a misprint no result depends
        on), ``"number"`` (a printed number is off), ``"figure"`` (a printed
        figure is affected), ``"conclusion"`` (a stated conclusion does not
        follow); default ``"unassessed"``.

    Raises
    ------
    ParameterError
        For an empty ``id`` or an unknown ``impact``.
    """

    id: str = param(text())
    location: str = param(text())
    chapter: str = param(text())
    title: str = param(text())
    printed: Callable[[], Any] = param(function())
    derived: Callable[[], Any] = param(function())
    check: str = param(text())
    consequence: str = param(text())
    lhs: str = param(text(nonempty=False), "")
    tolerance: float = param(NONNEGATIVE, 0.0)
    impact: str = param(choice(IMPACTS), "unassessed")

    def holds(self) -> bool:
        """Re-derive and confirm the printed form still differs."""
        return differs(self.printed(), self.derived(), abs_tol=self.tolerance)

    def printed_latex(self) -> str:
        """LaTeX of the printed form."""
        return latex(self.printed())

    def derived_latex(self) -> str:
        """LaTeX of the derived form."""
        return latex(self.derived())



@dataclasses.dataclass(frozen=True)
class Confirmation(Erratum):
    """A printed form checked like an erratum and found to agree."""

    impact: str = param(choice(IMPACTS), "none")

    def agrees(self) -> bool:
        """Re-derive and confirm the printed form equals the derived one."""
        return not self.holds()


def _nonzero_somewhere(expr) -> bool:
    """True if ``expr`` is provably non-zero: it does not vanish at a fixed rational point.

    Every free symbol gets a rational value in (0.5, 1.5) (so positivity
    assumptions hold); the value is evaluated to 30 digits. A non-zero value
    at one point proves the expression is not identically zero; a zero value
    proves nothing (the caller then simplifies).
    """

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


@checked(
    printed=anything('a number or a sympy object'),
    derived=anything('a number or a sympy object'),
    rel_tol=NONNEGATIVE,
    abs_tol=NONNEGATIVE,
)
def differs(printed: Any, derived: Any, rel_tol: float = 1e-9, abs_tol: float = 0.0) -> bool:
    """True if the printed form differs from the derived one.

    Numbers differ if ``|printed - derived| > max(abs_tol, rel_tol * scale)``
    (``abs_tol`` is the printed resolution for a printed number); sympy
    expressions and matrices if their difference is not identically zero
    (matrices of different shapes always differ); relations and booleans
    (definitions) if they are not structurally equal.
    """

    number = (int, float, np.integer, np.floating)
    if isinstance(printed, number) and isinstance(derived, number) \
            and not isinstance(printed, bool) and not isinstance(derived, bool):
        gap = abs(float(printed) - float(derived))
        return gap > max(abs_tol, rel_tol * max(abs(float(printed)), abs(float(derived)), 1e-300))
    p, d = sp.sympify(printed), sp.sympify(derived)
    if isinstance(p, sp.MatrixBase) or isinstance(d, sp.MatrixBase):
        if not (isinstance(p, sp.MatrixBase) and isinstance(d, sp.MatrixBase)):
            return True
        p, d = sp.Matrix(p), sp.Matrix(d)
        if p.shape != d.shape:
            return True
        return not all(_is_zero(x) for x in (p - d))
    if isinstance(p, (sp.Rel, sp.logic.boolalg.Boolean)) or \
            isinstance(d, (sp.Rel, sp.logic.boolalg.Boolean)):
        return p != d
    if p.is_number and d.is_number:
        gap = abs(complex(p - d))
        return gap > max(abs_tol, rel_tol * max(abs(complex(p)), abs(complex(d)), 1e-300))
    return not _is_zero(p - d)


@checked(value=anything('a number or a sympy object'))
def latex(value) -> str:

    if isinstance(value, (float, np.floating)):
        return format(float(value), ".6g")
    try:
        return sp.latex(value)
    except Exception:  # noqa: BLE001 - any printable object
        return str(value)


_MAX_LATEX = 2500


_MAX_TEXT = 1200


@checked(value=anything('a number or a sympy object'))
def shown_latex(value) -> str:
    out = latex(value)
    if len(out) > _MAX_LATEX:
        return rf"\text{{(an expression of {len(out)} characters; evaluate the entry to see it)}}"
    return out


@checked(value=anything('a number or a sympy object'))
def shown_text(value) -> str:
    out = plain_text(value)
    if len(out) > _MAX_TEXT:
        return out[:_MAX_TEXT] + f" ... ({len(out)} characters)"
    return out


@checked(value=anything('a number or a sympy object'))
def plain_text(value) -> str:

    if isinstance(value, (float, np.floating)):
        return format(float(value), ".6g")
    try:
        return sp.sstr(value)
    except Exception:  # noqa: BLE001
        return str(value)


#: Abstract, Chapter III, IV, VI and Appendix A entries, in thesis order.
_ERRATA_AVC_MODEL: tuple[Erratum, ...] = (
    Erratum(
        id="abstract_real_rhp_pole", location="Abstract", chapter="Abstract",
        title="'a real pole at the right hand side of complex plane'",
        lhs=r"N_{\mathrm{RHP}}",
        printed=lambda: printed_count("abstract.all.rhp_real_poles"),
        derived=derived_rhp_count,
        check="Routh-Hurwitz on the derived det(M s^2 + C s + K) with every parameter a "
              "positive symbol: the Hurwitz determinants are c (M1 + M2), "
              "c [M1^2 (k2 + k3) + 2 M1 M2 k2 + M2^2 (k1 + k2)], c^2 (M2 k1 - M1 k3)^2 and "
              "c^2 (M2 k1 - M1 k3)^2 (k1 k2 + k1 k3 + k2 k3): no sign change, so no pole in "
              "the right half plane for any positive parameters (a pair on the imaginary axis "
              "only if c = 0 or M2 k1 = M1 k3). Numerically: no RHP pole for 3BM, 5BM or 3BC.",
        consequence="The abstract's headline result does not hold for the thesis's own model; "
                    "section 7.3 ('no presence of RHP') and the text on the pole-zero maps "
                    "(Figures 4.3, 4.4: all poles on the left) agree with the derivation. The printed eq. 4.8 (entry "
                    "eq4_8_constant_term) has exactly one real positive root for every case, and "
                    "so has the modal section's indefinite stiffness matrix eq. 4.40 (entry "
                    "eq4_40_textbook_stiffness, det -5 k^2): two printed equations produce the "
                    "abstract's claim, and nothing shows which one the author computed.",
        impact="conclusion",
    ),
    Erratum(
        id="eq3_4_linear_spring_slope", location="Eq. 3.2-3.4", chapter="III",
        title="Linear air-spring law F = k x: its sign depends on how x is defined",
        lhs=r"\frac{dF}{dx}",
        printed=printed_spring_slope,
        derived=lambda: symbolic.air_spring_slope(),
        check="dF/dx of eq. 3.2 by sympy, with x the distance from TDC as eq. 3.2 defines it: "
              "negative for every x > -l (the compression force grows towards TDC, x "
              "decreasing), so F = k x with k > 0 has the opposite slope. Measured as the "
              "compression (towards TDC) instead, the same law has the right sign; eq. 3.4 does "
              "not say which x it means, so this is a sign convention left undefined rather "
              "than a wrong law. About an operating point x0 the linear law is dF = -k dx with "
              "k = n F(x0)/(x0 + l) (lg_avc.studies.methodology.air_spring_stiffness).",
        consequence="None on the thesis's results: eq. 3.4 is never evaluated and the air "
                    "spring does not enter Table 4.1. Notebook 03 evaluates the correct "
                    "linearisation with the Table A.1 geometry: orders of magnitude stiffer "
                    "than k3.",
        impact="none",
    ),
    Erratum(
        id="table4_1_stiffness_units", location="Table 4.1, section 4.1.4", chapter="IV",
        title="The rule that reproduces the printed stiffnesses does not give a stiffness",
        lhs=r"[k]",
        printed=lambda: stiffness_unit(True),
        derived=lambda: stiffness_unit(False),
        check="k3 = 2 r / T^2 (r = LG block/PRA = 4, T = 0.22 s), the rule that reproduces 8 "
              "of the 12 printed entries to the last digit and a 9th with k2 summed after "
              "rounding (lg_avc.studies.methodology), evaluated with "
              "sympy.physics.units: 1/s^2, against N/m = kg/s^2 printed. The printed numbers "
              "are 2 r/T^2 N/m only if the mass ratio r is read as a mass in kg.",
        consequence="The stiffnesses (and c) are fixed by the cycle time alone, k ~ 1/T^2 and "
                    "c ~ 1/T, not by the hardware: the natural frequencies are the same "
                    "fractions (about a tenth and a quarter) of the cycle rate 2 pi/T in every "
                    "case (notebook 03), so the 5BM model is the 3BM model with time compressed "
                    "by 0.14/0.22, and Chapter VI's ranking of the cases by resonant frequency "
                    "restates the ratio of the cycle times.",
        impact="conclusion",
    ),
    Erratum(
        id="table4_1_k2_3bm", location="Table 4.1 (3BM and 3BC)", chapter="IV",
        title="k2 is not k1 + k3 for 3BM and 3BC",
        lhs=r"k_2\ (\mathrm{N/m})",
        printed=lambda: printed_value("table_4_1.3bm.k2").value,
        derived=lambda: rule_value("3BM", "k2"),
        tolerance=printed_resolution_of("table_4_1.3bm.k2"),
        check="section 4.1.1 ('k2 ... of k1 and k3 in parallel') with the rule values of k1 and "
              "k3; the printed k1 + printed k3 gives the same last digits. The same sum "
              "reproduces the printed 5BM k2 exactly.",
        consequence="k2 of 3BM and 3BC is 0.1 % low, a one-digit misprint; the natural "
                    "frequencies and the z22 anti-resonance move by less than 0.1 %, the decay "
                    "rates by less than 0.2 % (notebook 08). No figure or conclusion changes.",
        impact="number",
    ),
    Erratum(
        id="table4_1_c_5bm", location="Table 4.1 (5BM)", chapter="IV",
        title="c of 5BM does not follow c = 2 zeta sqrt(k2 M2)",
        lhs=r"c\ (\mathrm{N\,s/m})",
        printed=lambda: printed_value("table_4_1.5bm.c").value,
        derived=lambda: rule_value("5BM", "c"),
        tolerance=printed_resolution_of("table_4_1.5bm.c"),
        check="c = 2 zeta sqrt(k2 M2) with zeta = 0.02 reproduces the printed 3BM and 3BC "
              "value; for 5BM it does not, with the rule or the printed k2; no other "
              "hypothesis tried (1/T scaling from 3BM, zeta = 0.02032) gives the printed value "
              "(ledger row table_4_1.5bm.c).",
        consequence="The 5BM damping is a fraction of a percent below the rule (a design ratio "
                    "just under 2 %); the damped poles' real parts scale with it, the "
                    "frequencies do not move (notebook 08). No figure or conclusion changes.",
        impact="number",
    ),
    Erratum(
        id="sec4_2_2_rhp_named_real_poles", location="Section 4.2.2, list of abbreviations",
        chapter="IV",
        title="'RHP' defined as 'real poles'",
        lhs=r"p \text{ is an 'RHP' pole} \iff",
        printed=lambda: rhp_definitions()[0],
        derived=lambda: rhp_definitions()[1],
        check="definitions: a real pole has Im p = 0, a right-half-plane pole Re p > 0; the "
              "thesis names the second set by the first ('If there are poles on the right hand "
              "side ... it is known as real poles (RHP)').",
        consequence="The Abstract ('a real pole at the right hand side') and section 7.3 ('No "
                    "presence of RHP') use one acronym for two different sets, so they cannot "
                    "be reconciled as written. For the derived model both sets are empty, so "
                    "under either reading the model is stable.",
        impact="conclusion",
    ),
    Erratum(
        id="eq4_8_first_line", location="Eq. 4.8, first line", chapter="IV",
        title="(cs - k2)^2 instead of (cs + k2)^2",
        lhs=r"\mathrm{Den}",
        printed=printed_eq_4_8_first_line,
        derived=derived_det_unexpanded,
        check="determinant of eq. 4.7 (sympy). Expanding the printed first line gives the "
              "s-coefficient c (k1 + k3) + 4 c k2, while the printed second line has c (k1 + k3) "
              "(the derived value): the two printed lines disagree with each other.",
        consequence="None on the thesis's results (its expansion, the second line, has the "
                    "derived s-term). Coded, it would damp the LM-dominated mode far more "
                    "strongly (notebook 08 lists its roots); it puts no pole in the RHP.",
        impact="none",
    ),
    Erratum(
        id="eq4_8_constant_term", location="Eq. 4.8, constant term", chapter="IV",
        title="(k1 + k2)(k2 - k3) - k2^2 instead of (k1 + k2)(k2 + k3) - k2^2",
        lhs=r"\mathrm{Den}(s=0)",
        printed=lambda: printed_eq_4_8_coefficients()[-1],
        derived=derived_constant_term,
        check="constant coefficient of the derived det(M s^2 + C s + K) (sympy); the other four "
              "printed coefficients agree (confirmation eq4_8_s4_to_s1).",
        consequence="The printed constant term is k1 k2 - k1 k3 - k2 k3, negative for every "
                    "case of Table 4.1, while the other coefficients are positive: one sign "
                    "change (Descartes), so exactly one real positive root, a real pole in the "
                    "right half plane: the abstract's claim. The derived constant term is "
                    "det K > 0 and the derived polynomial is Hurwitz (abstract_real_rhp_pole).",
        impact="conclusion",
    ),
    Erratum(
        id="eq4_9a_z11", location="Eq. 4.9a", chapter="IV",
        title="Z1/F1: numerator of Z2/F2, an undefined 'c1', and no minus sign",
        lhs=r"Z_1/F_1",
        printed=lambda: printed_numerator(0, 0),
        derived=lambda: derived_numerator(0, 0),
        check="Cramer's rule on eq. 4.7 with the right-hand side (-F1, F2) (sympy); equals "
              "lg_avc.avc_transfer_matrix(p, 'newton')[0, 0] at random s and parameters "
              "(tests).",
        consequence="None on the thesis's results: no printed number depends on z11.",
        impact="none",
    ),
    Erratum(
        id="eq4_9b_z12_sign", location="Eq. 4.9b", chapter="IV",
        title="Z1/F2 printed with the sign of Z2/F1 (and as '-cs - k2/Den')",
        lhs=r"Z_1/F_2",
        printed=lambda: printed_numerator(0, 1),
        derived=lambda: derived_numerator(0, 1),
        check="Cramer's rule on eq. 4.7 (sympy); checked against lg_avc.avc_transfer_matrix "
              "numerically (tests).",
        consequence="As printed z12 = z21. Derived z12 = -z21 at every frequency because F1 "
                    "acts as -F1 (eq. 4.1): the 180 deg phase difference section 4.3.5 reports "
                    "and attributes to 'the consideration of available forces': the thesis's "
                    "text describes the derived behaviour. No number changes.",
        impact="none",
    ),
    Erratum(
        id="eq4_9d_z22", location="Eq. 4.9d", chapter="IV",
        title="Z2/F2: numerator of Z1/F1, an undefined 'c4' with a minus sign",
        lhs=r"Z_2/F_2",
        printed=lambda: printed_numerator(1, 1),
        derived=lambda: derived_numerator(1, 1),
        check="Cramer's rule on eq. 4.7 (sympy); checked against lg_avc.avc_transfer_matrix "
              "numerically (tests).",
        consequence="With c4 = c the printed numerator would put the zeros of z22 in the right "
                    "half plane (Re = c/(2 M2) > 0, against section 7.3's 'all zeros on the "
                    "left') and the LG anti-resonance at sqrt((k2 + k3)/M2) instead of "
                    "sqrt((k1 + k2)/M1). Table 6.2's LG zero frequencies lie near the derived "
                    "values (notebook 08), so the thesis's results were computed from the "
                    "correct numerator: a misprint.",
        impact="none",
    ),
    Erratum(
        id="eq4_13_input_term", location="Eq. 4.13 (also eq. A.6)", chapter="IV",
        title="The input vector u is missing from the state equation",
        lhs=r"\dot{\mathbf{x}} - \mathbf{A}\mathbf{x}",
        printed=printed_input_term,
        derived=derived_input_term,
        check="first-order form of eq. 4.5 (sympy): the forcing term is B u, 4 x 1; the printed "
              "equation adds the 4 x 2 matrix B itself (eq. 4.16 restores B u).",
        consequence="None (notation).",
        impact="none",
    ),
    Erratum(
        id="eq4_15_direct_transmission", location="Eq. 4.15, 4.17b", chapter="IV",
        title="D printed as a 2 x 1 column for a system with two inputs",
        lhs=r"\mathbf{D}",
        printed=lambda: printed_eq_4_16()[3],
        derived=lambda: symbolic.avc_state_matrices("thesis")[3],
        check="first-order form of eq. 4.5 (sympy): two outputs, two inputs.",
        consequence="None (notation).",
        impact="none",
    ),
    Erratum(
        id="eq4_24_real_motion", location="Eq. 4.24, last line", chapter="IV",
        title="The real motion of a mode drops the rotation e^{j omega t}",
        lhs=r"e^{\lambda t}x + e^{\bar\lambda t}\bar{x}",
        printed=printed_pair_motion,
        derived=lambda: symbolic.conjugate_pair_motion(),
        check="sympy on e^{(sigma + j omega) t} x + e^{(sigma - j omega) t} conj(x) with "
              "x = a + j b: 2 e^{sigma t} Re(x e^{j omega t}), not 2 e^{sigma t} Re(x).",
        consequence="As printed a mode would decay without oscillating; the text around it "
                    "(counter-rotating vectors) describes the derived form, which "
                    "lg_avc.core.modal.complex_mode_motion uses. No result depends on the misprint.",
        impact="none",
    ),
    Erratum(
        id="eq4_28_phase", location="Eq. 4.28", chapter="IV",
        title="Im(e^{j omega t + phi}) instead of Im(e^{j (omega t + phi)})",
        lhs=r"\mathbf{x}_i / \mathbf{x}_{mi}",
        printed=lambda: phase_forms(True),
        derived=lambda: phase_forms(False),
        check="sympy: the printed exponential gives e^phi sin(omega t), not the "
              "sin(omega t + phi) on the left of the same equation.",
        consequence="None (notation).",
        impact="none",
    ),
    Erratum(
        id="eq4_40_textbook_stiffness", location="Eq. 4.40", chapter="IV",
        title="The physical-coordinate EOM of the modal section are not those of eq. 4.5",
        lhs=r"[\mathbf{M}\ \ \mathbf{K}]",
        printed=printed_40,
        derived=derived_40,
        check="compared with M and K derived from eq. 4.1-4.2. The printed K = k [[4, -3], "
              "[-3, 1]] has det -5 k^2 < 0: it is indefinite (one negative eigenvalue omega^2, "
              "i.e. a real pole in the RHP) and has no zero eigenvalue, so not even the "
              "rigid-body mode of eq. 4.42a follows from it. Also announced 'with "
              "consideration on damping effect' and printed without damping.",
        consequence="The modal development (eq. 4.40-4.45, Figures 4.13-4.16) starts from an "
                    "example unrelated to the AVC model (apparently copied from a textbook; "
                    "eq. 4.32-4.39, which it cites, are not printed). Its conclusions are "
                    "those of eq4_42a_rigid_body_mode.",
        impact="conclusion",
    ),
    Erratum(
        id="eq4_42a_rigid_body_mode", location="Eq. 4.42a, 4.43b", chapter="IV",
        title="A rigid-body mode x_p1'' = -F_p1 in a model grounded through k1 and k3",
        lhs=r"\omega_1^2\,\omega_2^2",
        printed=lambda: sympy_integer(0),
        derived=lambda: symbolic.natural_frequency_invariants()[1],
        check="product of the squared undamped natural frequencies, det K / det M (sympy): "
              "positive for all positive stiffnesses, so both modes are elastic "
              "(lg_avc.core.modal.undamped_modes gives their frequencies). The printed mode 1 has "
              "omega1 = 0 and no damping term.",
        consequence="The rigid-body mode is why Figure 4.13(b) 'shows no motion' and why "
                    "sections 4.4.7, 4.5 and 7.3 reject the modal approach as a 'contradiction "
                    "to the dynamic modeling'. With the two elastic modes the proportional-"
                    "damped model moves and matches the exact one except for the damping of "
                    "the in-phase mode (notebook 04).",
        impact="conclusion",
    ),
    Erratum(
        id="eq4_44_modal_state_space", location="Eq. 4.44", chapter="IV",
        title="Modal state matrices with a zero row for mode 1 and -F_p1",
        lhs=r"[\mathbf{A}_p\ \ \mathbf{B}_p]",
        printed=printed_modal_AB,
        derived=derived_modal_AB,
        check="first-order form (lg_avc.audit.symbolic.avc.first_order_form) of "
              "x_pi'' + 2 zeta_i omega_i x_pi' + omega_i^2 x_pi = F_pi with F_p = Phi^T f "
              "(eq. 4.41), the form eq. 4.42b prints for mode 2.",
        consequence="The printed modal model has a double pole at s = 0; below the first "
                    "resonance its response grows as 1/omega^2 instead of tending to the static "
                    "compliance, and the first resonance is missing (notebook 08), which is "
                    "what Figures 4.15-4.16 ('almost eliminated the resonances') describe.",
        impact="figure",
    ),
    Erratum(
        id="eq4_45_modal_output", location="Eq. 4.45", chapter="IV",
        title="Modal output matrix is the 4 x 4 identity, not a back-transformation",
        lhs=r"\mathbf{C}_p",
        printed=printed_modal_output,
        derived=derived_modal_output,
        check="section 4.4.4 step 3: the physical displacements are z = Phi x_p (sympy, "
              "mass-normalised shapes phi_ij); the identity outputs the modal displacements "
              "and velocities.",
        consequence="Figures 4.15-4.16, 'plotted based on eq. 4.44 and 4.45', label their "
                    "panels z11 ... z22, which needs the back-transformation; "
                    "lg_avc.core.modal.modal_state_space applies it.",
        impact="figure",
    ),
    Erratum(
        id="sec6_1_unstable_before_avc", location="Section 6.1", chapter="VI",
        title="'all resonances have positive magnitude, which reflect the responds of LG are "
              "unstable'",
        lhs=r"\operatorname{sign}\max\operatorname{Re} p",
        printed=lambda: sympy_integer(1),
        derived=derived_before_avc_sign,
        check="poles of eq. A.3 by sympy: +- j sqrt(k3/M2), on the imaginary axis (undamped, "
              "marginally stable), none in the RHP. The dB value of a resonance peak moves by "
              "20 log10 F2 with the unit of the input (notebook 08), so its sign carries no "
              "stability information.",
        consequence="The instability claim does not follow. Before AVC the model is undamped: "
                    "its resonance is unbounded, and the finite peak magnitudes of Table 6.1 "
                    "come from the frequency grid (Chapter VI ledger rows).",
        impact="conclusion",
    ),
    Erratum(
        id="eqA_7_output_equation", location="Eq. A.7", chapter="Appendix A",
        title="Output equation written in the outputs, y1 = [1 0][y1 y2]^T",
        lhs=r"y_1",
        printed=printed_A_7,
        derived=derived_A_7,
        check="first-order form of eq. A.1 (sympy): y1 = C x with x = (z2, z2').",
        consequence="None (notation).",
        impact="none",
    ),
    Erratum(
        id="eqA_8_modal_drops_k3", location="Eq. A.8-A.11", chapter="Appendix A",
        title="The before-AVC modal model drops the stiffness k3",
        lhs=r"[\mathbf{A}_p\ \ \mathbf{B}_p]",
        printed=printed_A_11_AB,
        derived=derived_A_11,
        check="modal transformation of eq. A.1 (sympy): phi = 1/sqrt(M2), omega^2 = k3/M2, "
              "F_p = F2/sqrt(M2), modal damping added as in eq. 4.42b.",
        consequence="The printed model is a double integrator, which is why 'equation (A.11) "
                    "shows no sign of zeta'. The derived one is an oscillator at sqrt(k3/M2) "
                    "that takes a modal damping ratio like any other mode, so 'modal "
                    "state-space approach cannot apply for the case before the application of "
                    "AVC' (Appendix A, section 4.4.6) does not follow.",
        impact="conclusion",
    ),
)


#: Printed forms that were checked the same way and agree.
CONFIRMED: tuple[Confirmation, ...] = (
    Confirmation(
        id="eq4_5_matrices", location="Eq. 4.3-4.5", chapter="IV",
        title="Mass, damping and stiffness matrices",
        lhs=r"[\mathbf{M}\ \ \mathbf{C}\ \ \mathbf{K}]",
        printed=matrices_45, derived=derived_matrices_45,
        check="Jacobians of the residual of eq. 4.1-4.2 (lg_avc.audit.symbolic.avc.avc_matrices).",
        consequence="The model of every chapter is built from these matrices."),
    Confirmation(
        id="eq4_7_dynamic_stiffness", location="Eq. 4.6-4.7", chapter="IV",
        title="Dynamic stiffness M s^2 + C s + K",
        lhs=r"\mathbf{M}s^2 + \mathbf{C}s + \mathbf{K}",
        printed=printed_eq_4_7, derived=lambda: symbolic.dynamic_stiffness(),
        check="Laplace transform of eq. 4.5 with zero initial conditions (sympy).",
        consequence="-"),
    Confirmation(
        id="eq4_8_s4_to_s1", location="Eq. 4.8, second line, s^4 ... s^1", chapter="IV",
        title="The four leading coefficients of the characteristic polynomial",
        lhs=r"[a_4\ a_3\ a_2\ a_1]",
        printed=lambda: sp.Matrix([printed_eq_4_8_coefficients()[:4]]),
        derived=lambda: sp.Matrix([derived_coefficients((4, 3, 2, 1))]),
        check="coefficients of the derived det(M s^2 + C s + K) (sympy).",
        consequence="Only the constant term is misprinted (eq4_8_constant_term)."),
    Confirmation(
        id="eq4_9c_z21", location="Eq. 4.9c", chapter="IV",
        title="Z2/F1 (read as (-c s - k2)/Den)",
        lhs=r"Z_2/F_1",
        printed=lambda: printed_numerator(1, 0), derived=lambda: derived_numerator(1, 0),
        check="Cramer's rule on eq. 4.7 with the right-hand side (-F1, F2) (sympy).",
        consequence="-"),
    Confirmation(
        id="eq4_16_state_matrices", location="Eq. 4.10-4.16b", chapter="IV",
        title="State and input matrices A, B (thesis input scaling)",
        lhs=r"[\mathbf{A}\ \ \mathbf{B}]",
        printed=lambda: sp.Matrix.hstack(*printed_eq_4_16()[:2]),
        derived=lambda: sp.Matrix.hstack(*symbolic.avc_state_matrices("thesis")[:2]),
        check="first-order form of eq. 4.1-4.2 with states (z1, z1', z2, z2') and B carrying "
              "-F1/M1, F2/M2 (sympy).",
        consequence="lg_avc.avc_state_space(p, 'thesis') is this model."),
    Confirmation(
        id="eq4_17a_output_matrix", location="Eq. 4.14-4.17a", chapter="IV",
        title="Output matrix C", lhs=r"\mathbf{C}",
        printed=lambda: printed_eq_4_16()[2],
        derived=lambda: symbolic.avc_state_matrices("thesis")[2],
        check="displacement outputs of the first-order form (sympy).", consequence="-"),
    Confirmation(
        id="eqA_3_transfer_function", location="Eq. A.1-A.3", chapter="Appendix A",
        title="LG alone before AVC, Z2/F2", lhs=r"Z_2/F_2",
        printed=lambda: 1 / (avc_sympy_symbols()["M2"] * avc_sympy_symbols()["s"]**2 + avc_sympy_symbols()["k3"]),
        derived=lambda: symbolic.symbolic_before_avc_transfer_function(),
        check="Laplace transform of eq. A.1 (sympy).", consequence="-"),
    Confirmation(
        id="eqA_6_state_matrices", location="Eq. A.4-A.6", chapter="Appendix A",
        title="State matrices before AVC", lhs=r"[\mathbf{A}\ \ \mathbf{B}]",
        printed=lambda: sp.Matrix(
            [[0, 1, 0], [-avc_sympy_symbols()["k3"] / avc_sympy_symbols()["M2"], 0, avc_sympy_symbols()["F2"] / avc_sympy_symbols()["M2"]]]),
        derived=lambda: sp.Matrix.hstack(
            *symbolic.first_order_form(*symbolic.before_avc_matrices()[:3],
                                     symbolic.before_avc_matrices()[3] * avc_sympy_symbols()["F2"])[:2]),
        check="first-order form of eq. A.1 with the input carrying F2 (sympy).",
        consequence="-"),
    Confirmation(
        id="sec7_3_no_rhp", location="Section 7.3", chapter="VII",
        title="'No presence of RHP'", lhs=r"N_{\mathrm{RHP}}",
        printed=lambda: printed_count("section_7_3.all.rhp_poles"),
        derived=derived_rhp_count,
        check="Routh-Hurwitz on the derived characteristic polynomial (see "
              "abstract_real_rhp_pole).",
        consequence="Section 7.3 contradicts the abstract and agrees with the model."),
)


@checked(location=text(), model=text(), name=text())
@dataclasses.dataclass(frozen=True)
class PrintedMatrix:
    """One printed Chapter V matrix with its derived counterpart."""

    location: str
    model: str
    name: str

    def printed(self):
        """The printed matrix (sympy)."""
        return printed_matrices(self.model)[self.name]

    def derived(self):
        """The matrix derived from the equations of motion (sympy)."""
        return derived_matrices(self.model)[self.name]

    def agrees(self) -> bool:
        """True if printed and derived are the same matrix.

        Entries are rational functions of the symbols, so ``cancel`` of the
        difference decides equality exactly (faster than ``simplify``, which
        :meth:`lg_avc.audit.errata.Erratum.holds` uses; the tests check both agree).
        """
        printed, derived = sp.Matrix(self.printed()), sp.Matrix(self.derived())
        if printed.shape != derived.shape:
            return False
        return all(sp.cancel(x) == 0 for x in printed - derived)


#: Every matrix Chapter V prints, in thesis order.
MATRIX_AUDIT: tuple[PrintedMatrix, ...] = (
    PrintedMatrix("Eq. 5.7", "[44] passive", "A0"),
    PrintedMatrix("Eq. 5.7", "[44] passive", "L"),
    PrintedMatrix("Eq. 5.9", "[44] semi-active", "A0"),
    PrintedMatrix("Eq. 5.9", "[44] semi-active", "B"),
    PrintedMatrix("Eq. 5.9", "[44] semi-active", "L"),
    PrintedMatrix("Eq. 5.9", "[44] semi-active", "Phi"),
    PrintedMatrix("Eq. 5.12", "[44] smart", "A0"),
    PrintedMatrix("Eq. 5.12", "[44] smart", "B"),
    PrintedMatrix("Eq. 5.12", "[44] smart", "L"),
    PrintedMatrix("Eq. 5.17", "[45]", "A"),
    PrintedMatrix("Eq. 5.17", "[45]", "B1"),
    PrintedMatrix("Eq. 5.17", "[45]", "B2"),
    PrintedMatrix("Eq. 5.20", "[46]", "A"),
    PrintedMatrix("Eq. 5.21", "[46]", "B1"),
    PrintedMatrix("Eq. 5.21", "[46]", "B2"),
    PrintedMatrix("Eq. 5.22", "[46]", "C"),
    PrintedMatrix("Eq. 5.23", "[46]", "D"),
)


def _audit_entry(location: str, name: str) -> PrintedMatrix:
    for entry in MATRIX_AUDIT:
        if entry.location == location and entry.name == name:
            return entry
    raise KeyError((location, name))  # pragma: no cover


def _riccati_printed():
    P, B, R = sp.MatrixSymbol("P", 4, 4), sp.MatrixSymbol("B", 4, 1), sp.MatrixSymbol("R", 1, 1)
    return sp.Matrix(P * B * R.I)


def _riccati_derived():
    P, B, R = sp.MatrixSymbol("P", 4, 4), sp.MatrixSymbol("B", 4, 1), sp.MatrixSymbol("R", 1, 1)
    return sp.Matrix(P * B * R.I * B.T * P)


#: Chapter V (and Appendix E) printed matrices that differ from the derived ones.
_ERRATA_QUARTER_CAR: tuple[Erratum, ...] = (
    Erratum(
        id="eq5_7_passive_road_input",
        location="Eq. 5.7", chapter="V",
        title="Passive [44] model: the road-velocity column L has +1 in the tyre-deflection row",
        printed=_audit_entry("Eq. 5.7", "L").printed,
        derived=_audit_entry("Eq. 5.7", "L").derived,
        check="x3 = zu - zr (eq. 5.5) gives x3' = x4 - zr', so L3 = -1 (sympy, from eq. 5.1-5.2); "
              "eq. 5.9 prints -1 for the same model",
        consequence="With the printed L a constant road velocity leaves a permanent tyre "
                    "deflection 2 bt/kt per m/s instead of none, and the suspension-deflection "
                    "response changes sign; the derived L is used",
        impact="figure",
    ),
    Erratum(
        id="eq5_12_smart_road_input",
        location="Eq. 5.12", chapter="V",
        title="Smart [44] model: the same sign error in L as eq. 5.7",
        printed=_audit_entry("Eq. 5.12", "L").printed,
        derived=_audit_entry("Eq. 5.12", "L").derived,
        check="as for eq. 5.7: x3' = x4 - zr' (sympy)",
        consequence="as for eq. 5.7; the derived L is used",
        impact="figure",
    ),
    Erratum(
        id="eq5_17_sprung_damping_entry",
        location="Eq. 5.17", chapter="V",
        title="[45] state matrix: entry (1,1) printed -c_st/m_u instead of -c_st/m_s",
        printed=_audit_entry("Eq. 5.17", "A").printed,
        derived=_audit_entry("Eq. 5.17", "A").derived,
        check="eq. 5.15 divided by m_s, states (Zs', Zs, Zu', Zu) as implied by rows 2 and 4 "
              "(sympy)",
        consequence="The printed entry makes the sprung mass's own damping m_s/m_u times too "
                    "large and breaks the action-reaction symmetry of the damper; the derived "
                    "A is used for the LQR designs (Figure 5.13 draws both)",
        impact="figure",
    ),
    Erratum(
        id="appE_riccati_quadratic_term",
        location="Appendix E", chapter="Appendix E",
        title="Algebraic Riccati equation printed with P B R^-1 instead of P B R^-1 B' P",
        printed=_riccati_printed,
        derived=_riccati_derived,
        check="the ARE of the LQR problem (Appendix E's own gain K = R^-1 B' P); the printed "
              "term is n x r, not n x n",
        consequence="None on the results (control.lqr solves the correct equation; the "
                    "residual is checked in the tests)",
        impact="none",
    ),
)


#: Every erratum, in thesis order: the AVC model (abstract, Chapters III, IV, VI), then
#: Chapter V and Appendix E.
ERRATA = _ERRATA_AVC_MODEL + _ERRATA_QUARTER_CAR


def all_errata() -> tuple[Erratum, ...]:
    """Every erratum, in thesis order (:data:`ERRATA`)."""
    return ERRATA


def all_confirmed() -> tuple[Confirmation, ...]:
    """Every confirmation (:data:`CONFIRMED`)."""
    return CONFIRMED


@checked(id=text())
def erratum(id: str) -> Erratum:
    """The entry of :func:`all_errata` or :func:`all_confirmed` with this id.

    Raises
    ------
    KeyError
        For an unknown id (the message lists the known ones).
    """
    entries = all_errata() + all_confirmed()
    for e in entries:
        if e.id == id:
            return e
    reject("erratum", "id", f"one of the known errata ({', '.join(e.id for e in entries)})", id,
           UnknownNameError)
