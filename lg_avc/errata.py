"""The errata audit: where the thesis's printed equations and tables differ
from what its own equations of motion and parameter rules give.

Each :class:`Erratum` carries two callables: ``printed`` returns the printed
form (a sympy object or number transcribed from the thesis, the only typed
part; printed numbers come from :mod:`lg_avc.thesis_values`) and ``derived``
returns what the equations of motion give (derived with sympy in
:mod:`lg_avc.symbolic` or computed by the model, never typed).
:meth:`Erratum.holds` compares the two, so a test can re-derive every entry
and the list cannot drift from the algebra.

* :data:`ERRATA` - the discrepancies of the Abstract, Chapters III, IV, VI and
  Appendix A, in thesis order;
* :data:`CONFIRMED` - printed equations that were checked the same way and
  agree (a :class:`Confirmation` is an :class:`Erratum` whose
  :meth:`~Confirmation.agrees` is true);
* :data:`REPRODUCERS` - the ledger rows of the stability claims (the
  abstract's real right-half-plane pole, section 7.3's "no RHP").

Entries of Chapter V live next to their models in :mod:`lg_avc.quarter_car`
(its ``ERRATA`` tuple); :func:`all_errata` collects them. To add entries
elsewhere, construct :class:`Erratum` with the eight documented fields (all
keyword-compatible); ``lhs``, ``tolerance`` and ``impact`` are optional.

The numeric helpers at the end (:func:`rhp_verdict`, :func:`pole_comparison`,
:func:`printed_z22`, :func:`printed_modal_state_space`, ...) evaluate printed
and derived forms at the Table 4.1 parameters to show each consequence.
"""

from __future__ import annotations

import dataclasses
import importlib
import math
from collections.abc import Callable
from typing import Any

import numpy as np
import control as ct

from .avc import avc_transfer_matrix, characteristic_polynomial, force_matrix
from .modal import undamped_modes
from .parameters import CASES, AVCParameters, ParameterError, get_case
from .reproduction import Explanation, Reproduction
from .thesis_values import printed_value

__all__ = [
    "IMPACTS",
    "Erratum",
    "Confirmation",
    "ErratumReport",
    "Formulas",
    "ERRATA",
    "CONFIRMED",
    "ERRATA_MODULES",
    "REPRODUCERS",
    "all_errata",
    "all_confirmed",
    "erratum",
    "differs",
    "printed_forms",
    "parameter_values",
    "printed_polynomials",
    "rhp_pole_count",
    "pole_comparison",
    "rhp_verdict",
    "printed_z22",
    "printed_modal_state_space",
    "derived_modal_z22",
    "before_avc_modal_poles",
    "eq_4_40_state_eigenvalues",
    "input_scaling_shift_db",
    "mode_poles",
]

#: Modules whose ``ERRATA`` (and ``CONFIRMED``) tuples :func:`all_errata` collects.
ERRATA_MODULES = ("lg_avc.quarter_car",)

#: What an erratum does to the thesis's results, mildest first.
IMPACTS = ("none", "number", "figure", "conclusion", "unassessed")


# --------------------------------------------------------------------------
# Comparison
# --------------------------------------------------------------------------

def _nonzero_somewhere(expr) -> bool:
    """True if ``expr`` is provably non-zero: it does not vanish at a fixed rational point.

    Every free symbol gets a rational value in (0.5, 1.5) (so positivity
    assumptions hold); the value is evaluated to 30 digits. A non-zero value
    at one point proves the expression is not identically zero; a zero value
    proves nothing (the caller then simplifies).
    """
    import sympy

    symbols = sorted(expr.free_symbols, key=str)
    if not all(isinstance(x, sympy.Symbol) for x in symbols):
        return False  # matrix elements and the like: decide symbolically
    for shift in (0.0, 0.3819660113):
        values = {x: sympy.Rational(int(1e6 * (0.5 + (0.7548776662 * (i + 1) + shift) % 1.0)), 10**6)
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
    import sympy

    expr = sympy.sympify(expr)
    if expr == 0:
        return True
    if _nonzero_somewhere(expr):
        return False
    num = sympy.expand(sympy.numer(sympy.together(sympy.expand(expr))))
    if num == 0:
        return True
    symbols = sorted(num.free_symbols, key=str)
    if symbols and num.is_polynomial(*symbols) and not num.atoms(sympy.Function):
        return False  # a non-zero polynomial in independent symbols
    return sympy.simplify(num) == 0


def differs(printed: Any, derived: Any, rel_tol: float = 1e-9, abs_tol: float = 0.0) -> bool:
    """True if the printed form differs from the derived one.

    Numbers differ if ``|printed - derived| > max(abs_tol, rel_tol * scale)``
    (``abs_tol`` is the printed resolution for a printed number); sympy
    expressions and matrices if their difference is not identically zero
    (matrices of different shapes always differ); relations and booleans
    (definitions) if they are not structurally equal.
    """
    import sympy

    number = (int, float, np.integer, np.floating)
    if isinstance(printed, number) and isinstance(derived, number) \
            and not isinstance(printed, bool) and not isinstance(derived, bool):
        gap = abs(float(printed) - float(derived))
        return gap > max(abs_tol, rel_tol * max(abs(float(printed)), abs(float(derived)), 1e-300))
    p, d = sympy.sympify(printed), sympy.sympify(derived)
    if isinstance(p, sympy.MatrixBase) or isinstance(d, sympy.MatrixBase):
        if not (isinstance(p, sympy.MatrixBase) and isinstance(d, sympy.MatrixBase)):
            return True
        p, d = sympy.Matrix(p), sympy.Matrix(d)
        if p.shape != d.shape:
            return True
        return not all(_is_zero(x) for x in (p - d))
    if isinstance(p, (sympy.Rel, sympy.logic.boolalg.Boolean)) or \
            isinstance(d, (sympy.Rel, sympy.logic.boolalg.Boolean)):
        return p != d
    if p.is_number and d.is_number:
        gap = abs(complex(p - d))
        return gap > max(abs_tol, rel_tol * max(abs(complex(p)), abs(complex(d)), 1e-300))
    return not _is_zero(p - d)


# --------------------------------------------------------------------------
# The entry type and its rendering
# --------------------------------------------------------------------------

def _latex(value) -> str:
    import sympy

    if isinstance(value, (float, np.floating)):
        return format(float(value), ".6g")
    try:
        return sympy.latex(value)
    except Exception:  # noqa: BLE001 - any printable object
        return str(value)


_MAX_LATEX = 2500
_MAX_TEXT = 1200


def _shown_latex(value) -> str:
    out = _latex(value)
    if len(out) > _MAX_LATEX:
        return rf"\text{{(an expression of {len(out)} characters; evaluate the entry to see it)}}"
    return out


def _shown_text(value) -> str:
    out = _text(value)
    if len(out) > _MAX_TEXT:
        return out[:_MAX_TEXT] + f" ... ({len(out)} characters)"
    return out


def _text(value) -> str:
    import sympy

    if isinstance(value, (float, np.floating)):
        return format(float(value), ".6g")
    try:
        return sympy.sstr(value)
    except Exception:  # noqa: BLE001
        return str(value)


@dataclasses.dataclass(frozen=True)
class Erratum:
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

    def __post_init__(self) -> None:
        if not isinstance(self.id, str) or not self.id:
            raise ParameterError(f"Erratum.id must be a non-empty string; got {self.id!r}")
        if self.impact not in IMPACTS:
            raise ParameterError(f"Erratum.impact must be one of {IMPACTS}; got {self.impact!r}")
        if not (isinstance(self.tolerance, (int, float)) and math.isfinite(self.tolerance)
                and self.tolerance >= 0):
            raise ParameterError(f"Erratum.tolerance must be a finite number >= 0; "
                                 f"got {self.tolerance!r}")
        for name in ("printed", "derived"):
            if not callable(getattr(self, name)):
                raise ParameterError(f"Erratum.{name} must be callable")

    def holds(self) -> bool:
        """Re-derive and confirm the printed form still differs."""
        return differs(self.printed(), self.derived(), abs_tol=self.tolerance)

    def printed_latex(self) -> str:
        """LaTeX of the printed form."""
        return _latex(self.printed())

    def derived_latex(self) -> str:
        """LaTeX of the derived form."""
        return _latex(self.derived())

    def report(self) -> "ErratumReport":
        """A displayable summary (Markdown with LaTeX in a notebook)."""
        return ErratumReport(self)


@dataclasses.dataclass(frozen=True)
class Confirmation(Erratum):
    """A printed form checked like an erratum and found to agree."""

    impact: str = "none"

    def agrees(self) -> bool:
        """Re-derive and confirm the printed form equals the derived one."""
        return not self.holds()


def _lhs(lhs: str) -> str:
    """``lhs = `` (or ``lhs `` if it already ends in a relation)."""
    if not lhs:
        return ""
    return f"{lhs} " if lhs.rstrip().endswith(("=", r"\iff", ":")) else f"{lhs} = "


class ErratumReport:
    """Markdown (with LaTeX) and plain-text rendering of one entry."""

    def __init__(self, entry: Erratum):
        self.entry = entry
        self.printed = entry.printed()
        self.derived = entry.derived()
        self.differs = differs(self.printed, self.derived, abs_tol=entry.tolerance)

    def _verdict(self) -> str:
        if isinstance(self.entry, Confirmation):
            return "agrees" if not self.differs else "DIFFERS (the confirmation no longer holds)"
        return "differs" if self.differs else "AGREES (the erratum no longer holds)"

    def _repr_markdown_(self) -> str:
        e = self.entry
        lhs = _lhs(e.lhs)
        return "\n".join([
            f"**{e.location}** ({e.chapter}) — {e.title} &nbsp; `{e.id}`",
            "",
            "Printed:",
            f"$$ {lhs}{_shown_latex(self.printed)} $$",
            "Derived:",
            f"$$ {lhs}{_shown_latex(self.derived)} $$",
            f"*Re-derived now:* printed {self._verdict()}. *How checked:* {e.check}",
            "",
            f"*Consequence* (impact: **{e.impact}**): {e.consequence}",
        ])

    def __repr__(self) -> str:
        e = self.entry
        return "\n".join([
            f"{e.id}: {e.location} ({e.chapter}) - {e.title}",
            f"  printed: {_shown_text(self.printed)}",
            f"  derived: {_shown_text(self.derived)}",
            f"  re-derived now: printed {self._verdict()}",
            f"  impact: {e.impact}",
        ])


class Formulas:
    """A list of labelled sympy expressions: LaTeX in a notebook, text elsewhere.

    Parameters
    ----------
    items : sequence of (str, object)
        Label (LaTeX) and expression.
    title : str, optional
    """

    def __init__(self, items, title: str = ""):
        self.items = [(str(label), value) for label, value in items]
        self.title = title

    def _repr_markdown_(self) -> str:
        lines = [f"**{self.title}**", ""] if self.title else []
        lines += [f"$$ {_lhs(label)}{_latex(value)} $$" for label, value in self.items]
        return "\n".join(lines)

    def __repr__(self) -> str:
        lines = [self.title] if self.title else []
        lines += [f"{label}: {_text(value)}" for label, value in self.items]
        return "\n".join(lines)


# --------------------------------------------------------------------------
# Printed forms (transcribed from the thesis; the only typed algebra)
# --------------------------------------------------------------------------

def _sym():
    from . import symbolic

    return symbolic


def _sp():
    import sympy

    return sympy


def _integer(n: int):
    return _sp().Integer(n)


def _S():
    return _sym().avc_symbols()


def _printed_eq_4_5():
    import sympy as sp
    S = _S()
    M1, M2, k1, k2, k3, c = (S[n] for n in ("M1", "M2", "k1", "k2", "k3", "c"))
    return (sp.Matrix([[M1, 0], [0, M2]]), sp.Matrix([[c, -c], [-c, c]]),
            sp.Matrix([[k1 + k2, -k2], [-k2, k2 + k3]]))


def _printed_eq_4_7():
    import sympy as sp
    S = _S()
    M1, M2, k1, k2, k3, c, s = (S[n] for n in ("M1", "M2", "k1", "k2", "k3", "c", "s"))
    return sp.Matrix([[M1 * s**2 + c * s + (k1 + k2), -c * s - k2],
                      [-c * s - k2, M2 * s**2 + c * s + (k2 + k3)]])


def _printed_eq_4_8_first_line():
    S = _S()
    M1, M2, k1, k2, k3, c, s = (S[n] for n in ("M1", "M2", "k1", "k2", "k3", "c", "s"))
    return (M1 * s**2 + c * s + (k1 + k2)) * (M2 * s**2 + c * s + (k2 + k3)) - (c * s - k2)**2


def _printed_eq_4_8_coefficients():
    """The printed second line of eq. 4.8, coefficient by coefficient (s^4 .. s^0)."""
    S = _S()
    M1, M2, k1, k2, k3, c = (S[n] for n in ("M1", "M2", "k1", "k2", "k3", "c"))
    return [M1 * M2, M1 * c + M2 * c, M1 * (k2 + k3) + M2 * (k1 + k2),
            c * (k2 + k3) + c * (k1 + k2) - 2 * c * k2,
            (k1 + k2) * (k2 - k3) - k2**2]


def _printed_eq_4_8_expanded():
    s = _S()["s"]
    return sum(a * s**(4 - i) for i, a in enumerate(_printed_eq_4_8_coefficients()))


def _printed_eq_4_9():
    """Eq. 4.9a-d over the symbol Den; '-cs - k2/Den' read as (-c s - k2)/Den."""
    import sympy as sp
    S = _S()
    M1, M2, k1, k2, k3, c, s = (S[n] for n in ("M1", "M2", "k1", "k2", "k3", "c", "s"))
    c_1, c_4 = sp.symbols("c_1 c_4", positive=True)
    Den = sp.Symbol("Den")
    return sp.Matrix([[(M1 * s**2 + c_1 * s + (k1 + k2)) / Den, (-c * s - k2) / Den],
                      [(-c * s - k2) / Den, (M2 * s**2 - c_4 * s + (k2 + k3)) / Den]])


def _printed_eq_4_16():
    """A (eq. 4.16a), B (eq. 4.13, 4.16b) and C (eq. 4.17a)."""
    import sympy as sp
    S = _S()
    M1, M2, k1, k2, k3, c, F1, F2 = (S[n] for n in ("M1", "M2", "k1", "k2", "k3", "c", "F1", "F2"))
    A = sp.Matrix([[0, 1, 0, 0],
                   [-(k1 + k2) / M1, -c / M1, k2 / M1, c / M1],
                   [0, 0, 0, 1],
                   [k2 / M2, c / M2, -(k2 + k3) / M2, -c / M2]])
    B = sp.Matrix([[0, 0], [-F1 / M1, 0], [0, 0], [0, F2 / M2]])
    C = sp.Matrix([[1, 0, 0, 0], [0, 0, 1, 0]])
    D = sp.Matrix([[0], [0]])
    return A, B, C, D


def _printed_eq_4_40():
    """Mass and stiffness of eq. 4.40: ``m z1'' + 4k z1 - 3k z2 = -F1``, ``m z2'' - 3k z1 + k z2 = F2``."""
    import sympy as sp
    m, k = sp.symbols("m k", positive=True)
    return sp.Matrix([[m, 0], [0, m]]), sp.Matrix([[4 * k, -3 * k], [-3 * k, k]])


def _modal_symbols():
    import sympy as sp
    w1, w2, z1, z2 = sp.symbols("omega1 omega2 zeta1 zeta2", positive=True)
    f1, f2 = sp.symbols("F_p1 F_p2", real=True)
    return w1, w2, z1, z2, f1, f2


def _printed_eq_4_44():
    import sympy as sp
    _, w2, _, z2, f1, f2 = _modal_symbols()
    A = sp.Matrix([[0, 1, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1], [0, 0, -w2**2, -2 * z2 * w2]])
    B = sp.Matrix([0, -f1, 0, f2])
    return A, B


def _printed_eq_A_11():
    import sympy as sp
    f2 = sp.Symbol("F_p2", real=True)
    return sp.Matrix([[0, 1], [0, 0]]), sp.Matrix([0, -f2])


def printed_forms() -> dict[str, Any]:
    """Every transcribed printed form, by equation (for the notebook and tests)."""
    A, B, C, D = _printed_eq_4_16()
    return {
        "eq. 4.5": _printed_eq_4_5(), "eq. 4.7": _printed_eq_4_7(),
        "eq. 4.8 first line": _printed_eq_4_8_first_line(),
        "eq. 4.8 second line": _printed_eq_4_8_expanded(),
        "eq. 4.9": _printed_eq_4_9(), "eq. 4.16": (A, B, C, D),
        "eq. 4.40": _printed_eq_4_40(), "eq. 4.44": _printed_eq_4_44(),
        "eq. A.11": _printed_eq_A_11(),
    }


# --------------------------------------------------------------------------
# Derived counterparts that need a little assembly
# --------------------------------------------------------------------------

def _derived_det_unexpanded():
    Z = _sym().dynamic_stiffness()
    return Z[0, 0] * Z[1, 1] - Z[0, 1] * Z[1, 0]


def _derived_constant_term():
    return _sym().characteristic_polynomial().subs(_S()["s"], 0)


def _derived_coefficients(powers=(4, 3, 2, 1, 0)):
    import sympy as sp
    poly = sp.Poly(_sym().characteristic_polynomial(), _S()["s"])
    return [sp.factor(poly.coeff_monomial(_S()["s"] ** k)) for k in powers]


def _derived_numerator(i: int, j: int):
    return _sym().transfer_numerators()[i, j]


def _printed_numerator(i: int, j: int):
    return _printed_eq_4_9()[i, j]


def _printed_input_term():
    return _printed_eq_4_16()[1]


def _derived_input_term():
    import sympy as sp
    _, B, _, _ = _sym().avc_state_matrices("thesis")
    return B * sp.Matrix(sp.symbols("u1 u2", real=True))


def _derived_modal_AB():
    import sympy as sp
    A, B, _, _ = _sym().modal_state_matrices()
    return sp.Matrix.hstack(A, B)


def _printed_modal_AB():
    import sympy as sp
    A, B = _printed_eq_4_44()
    return sp.Matrix.hstack(A, B)


def _derived_modal_output():
    """``z = Phi x_p``: the physical displacements from the modal states (section 4.4.4, step 3)."""
    import sympy as sp
    _, _, Cp, _ = _sym().modal_state_matrices()
    Phi = sp.Matrix(2, 2, sp.symbols("phi11 phi12 phi21 phi22", real=True))
    return Phi * Cp


def _printed_modal_output():
    import sympy as sp
    return sp.eye(4)


def _printed_A_7():
    import sympy as sp
    y1, y2 = sp.symbols("y1 y2", real=True)
    return sp.Matrix([[1, 0]]) * sp.Matrix([y1, y2])


def _derived_A_7():
    import sympy as sp
    _, _, C, _ = _sym().first_order_form(*_sym().before_avc_matrices())
    return C * sp.Matrix(sp.symbols("x1 x2", real=True))


def _derived_A_11():
    import sympy as sp
    A, B, _, _ = _sym().before_avc_modal_state_matrices()
    return sp.Matrix.hstack(A, B)


def _printed_A_11_AB():
    import sympy as sp
    return sp.Matrix.hstack(*_printed_eq_A_11())


def _derived_before_avc_sign():
    """``sign(max Re p)`` over the poles of eq. A.3 (0: on the imaginary axis)."""
    import sympy as sp
    s = _S()["s"]
    den = sp.denom(_sym().before_avc_transfer_function())
    return sp.Max(*[sp.sign(sp.re(r)) for r in sp.roots(sp.Poly(den, s))])


def _derived_rhp_count():
    import sympy as sp
    return sp.Integer(_sym().routh_sign_changes(_sym().characteristic_polynomial()))


def _printed_count(key: str):
    import sympy as sp
    return sp.Integer(int(round(printed_value(key).value)))


def _rhp_definitions():
    import sympy as sp
    p = sp.Symbol("p")
    return sp.Eq(sp.im(p), 0), sp.re(p) > 0


def _printed_spring_slope():
    import sympy as sp
    return sp.Symbol("k", positive=True)


def _stiffness_unit(printed: bool):
    import sympy as sp
    from sympy.physics import units as u
    from .methodology import THESIS_RULE
    from .parameters import TABLE_4_1

    if printed:
        return u.convert_to(u.newton / u.meter, [u.kilogram, u.meter, u.second])
    T = TABLE_4_1["3BM"].cycle_time * u.second
    k3 = THESIS_RULE.factor * THESIS_RULE.lg_block_over_pra / T**2  # the rule, with units
    _, unit = sp.sympify(k3).as_coeff_Mul()
    return unit


def _rule_value(case: str, name: str) -> float:
    from .methodology import table_4_1_rule
    from .parameters import TABLE_4_1

    p = TABLE_4_1[case]
    return getattr(table_4_1_rule(p.cycle_time, p.M2), name)


def _printed_resolution(key: str) -> float:
    from .methodology import printed_resolution

    return printed_resolution(printed_value(key).value)


def _phase_forms(printed: bool):
    import sympy as sp
    w, t, phi = sp.symbols("omega t phi", real=True)
    if printed:
        return sp.simplify(sp.im(sp.exp(sp.I * w * t + phi)))
    return sp.simplify(sp.im(sp.exp(sp.I * (w * t + phi))))


def _printed_pair_motion():
    import sympy as sp
    sigma, a, t = sp.symbols("sigma a t", real=True)
    return 2 * sp.exp(sigma * t) * a  # 2 e^{sigma t} Re(x), x = a + j b


def _matrices_45():
    import sympy as sp
    M, C, K = _printed_eq_4_5()
    return sp.Matrix.hstack(M, C, K)


def _derived_matrices_45():
    import sympy as sp
    M, C, K, _ = _sym().avc_matrices()
    return sp.Matrix.hstack(M, C, K)


def _printed_40():
    import sympy as sp
    return sp.Matrix.hstack(*_printed_eq_4_40())


def _derived_40():
    import sympy as sp
    M, _, K, _ = _sym().avc_matrices()
    return sp.Matrix.hstack(M, K)


# --------------------------------------------------------------------------
# The entries
# --------------------------------------------------------------------------

#: Abstract, Chapter III, IV, VI and Appendix A entries, in thesis order.
ERRATA: tuple[Erratum, ...] = (
    Erratum(
        id="abstract_real_rhp_pole", location="Abstract", chapter="Abstract",
        title="'a real pole at the right hand side of complex plane'",
        lhs=r"N_{\mathrm{RHP}}",
        printed=lambda: _printed_count("abstract.all.rhp_real_poles"),
        derived=_derived_rhp_count,
        check="Routh-Hurwitz on the derived det(M s^2 + C s + K) with every parameter a "
              "positive symbol: the Hurwitz determinants are c (M1 + M2), "
              "c [M1^2 (k2 + k3) + 2 M1 M2 k2 + M2^2 (k1 + k2)], c^2 (M2 k1 - M1 k3)^2 and "
              "c^2 (M2 k1 - M1 k3)^2 (k1 k2 + k1 k3 + k2 k3): no sign change, so no pole in "
              "the right half plane for any positive parameters (a pair on the imaginary axis "
              "only if c = 0 or M2 k1 = M1 k3). Numerically: no RHP pole for 3BM, 5BM or 3BC.",
        consequence="The abstract's headline result does not hold for the thesis's own model; "
                    "section 7.3 ('no presence of RHP') and the text on the pole-zero maps "
                    "(Figures 4.3, 4.4: all poles on the left) agree with the derivation. The printed eq. 4.8 (entry "
                    "eq4_8_constant_term) has exactly one real positive root for every case: "
                    "coding that polynomial as printed is the one way found to obtain the "
                    "abstract's claim.",
        impact="conclusion",
    ),
    Erratum(
        id="eq3_4_linear_spring_slope", location="Eq. 3.2-3.4", chapter="III",
        title="Linear air-spring law F = k x has the slope of the wrong sign",
        lhs=r"\frac{dF}{dx}",
        printed=_printed_spring_slope,
        derived=lambda: _sym().air_spring_slope(),
        check="dF/dx of eq. 3.2 by sympy: negative for every x > -l (the compression force "
              "grows towards TDC, x decreasing). About an operating point x0 the linear law is "
              "dF = -k dx with k = n F(x0)/(x0 + l) "
              "(lg_avc.methodology.air_spring_stiffness).",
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
        printed=lambda: _stiffness_unit(True),
        derived=lambda: _stiffness_unit(False),
        check="k3 = 2 r / T^2 (r = LG block/PRA = 4, T = 0.22 s), the rule that reproduces 8 "
              "of the 12 printed entries to the last digit and a 9th with k2 summed after "
              "rounding (lg_avc.methodology), evaluated with "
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
        derived=lambda: _rule_value("3BM", "k2"),
        tolerance=_printed_resolution("table_4_1.3bm.k2"),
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
        derived=lambda: _rule_value("5BM", "c"),
        tolerance=_printed_resolution("table_4_1.5bm.c"),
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
        printed=lambda: _rhp_definitions()[0],
        derived=lambda: _rhp_definitions()[1],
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
        printed=_printed_eq_4_8_first_line,
        derived=_derived_det_unexpanded,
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
        printed=lambda: _printed_eq_4_8_coefficients()[-1],
        derived=_derived_constant_term,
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
        printed=lambda: _printed_numerator(0, 0),
        derived=lambda: _derived_numerator(0, 0),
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
        printed=lambda: _printed_numerator(0, 1),
        derived=lambda: _derived_numerator(0, 1),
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
        printed=lambda: _printed_numerator(1, 1),
        derived=lambda: _derived_numerator(1, 1),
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
        printed=_printed_input_term,
        derived=_derived_input_term,
        check="first-order form of eq. 4.5 (sympy): the forcing term is B u, 4 x 1; the printed "
              "equation adds the 4 x 2 matrix B itself (eq. 4.16 restores B u).",
        consequence="None (notation).",
        impact="none",
    ),
    Erratum(
        id="eq4_15_direct_transmission", location="Eq. 4.15, 4.17b", chapter="IV",
        title="D printed as a 2 x 1 column for a system with two inputs",
        lhs=r"\mathbf{D}",
        printed=lambda: _printed_eq_4_16()[3],
        derived=lambda: _sym().avc_state_matrices("thesis")[3],
        check="first-order form of eq. 4.5 (sympy): two outputs, two inputs.",
        consequence="None (notation).",
        impact="none",
    ),
    Erratum(
        id="eq4_24_real_motion", location="Eq. 4.24, last line", chapter="IV",
        title="The real motion of a mode drops the rotation e^{j omega t}",
        lhs=r"e^{\lambda t}x + e^{\bar\lambda t}\bar{x}",
        printed=_printed_pair_motion,
        derived=lambda: _sym().conjugate_pair_motion(),
        check="sympy on e^{(sigma + j omega) t} x + e^{(sigma - j omega) t} conj(x) with "
              "x = a + j b: 2 e^{sigma t} Re(x e^{j omega t}), not 2 e^{sigma t} Re(x).",
        consequence="As printed a mode would decay without oscillating; the text around it "
                    "(counter-rotating vectors) describes the derived form, which "
                    "lg_avc.modal.complex_mode_motion uses. No result depends on the misprint.",
        impact="none",
    ),
    Erratum(
        id="eq4_28_phase", location="Eq. 4.28", chapter="IV",
        title="Im(e^{j omega t + phi}) instead of Im(e^{j (omega t + phi)})",
        lhs=r"\mathbf{x}_i / \mathbf{x}_{mi}",
        printed=lambda: _phase_forms(True),
        derived=lambda: _phase_forms(False),
        check="sympy: the printed exponential gives e^phi sin(omega t), not the "
              "sin(omega t + phi) on the left of the same equation.",
        consequence="None (notation).",
        impact="none",
    ),
    Erratum(
        id="eq4_40_textbook_stiffness", location="Eq. 4.40", chapter="IV",
        title="The physical-coordinate EOM of the modal section are not those of eq. 4.5",
        lhs=r"[\mathbf{M}\ \ \mathbf{K}]",
        printed=_printed_40,
        derived=_derived_40,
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
        printed=lambda: _integer(0),
        derived=lambda: _sym().natural_frequency_invariants()[1],
        check="product of the squared undamped natural frequencies, det K / det M (sympy): "
              "positive for all positive stiffnesses, so both modes are elastic "
              "(lg_avc.modal.undamped_modes gives their frequencies). The printed mode 1 has "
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
        printed=_printed_modal_AB,
        derived=_derived_modal_AB,
        check="first-order form (lg_avc.symbolic.first_order_form) of "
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
        printed=_printed_modal_output,
        derived=_derived_modal_output,
        check="section 4.4.4 step 3: the physical displacements are z = Phi x_p (sympy, "
              "mass-normalised shapes phi_ij); the identity outputs the modal displacements "
              "and velocities.",
        consequence="Figures 4.15-4.16, 'plotted based on eq. 4.44 and 4.45', label their "
                    "panels z11 ... z22, which needs the back-transformation; "
                    "lg_avc.modal.modal_state_space applies it.",
        impact="figure",
    ),
    Erratum(
        id="sec6_1_unstable_before_avc", location="Section 6.1", chapter="VI",
        title="'all resonances have positive magnitude, which reflect the responds of LG are "
              "unstable'",
        lhs=r"\operatorname{sign}\max\operatorname{Re} p",
        printed=lambda: _integer(1),
        derived=_derived_before_avc_sign,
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
        printed=_printed_A_7,
        derived=_derived_A_7,
        check="first-order form of eq. A.1 (sympy): y1 = C x with x = (z2, z2').",
        consequence="None (notation).",
        impact="none",
    ),
    Erratum(
        id="eqA_8_modal_drops_k3", location="Eq. A.8-A.11", chapter="Appendix A",
        title="The before-AVC modal model drops the stiffness k3",
        lhs=r"[\mathbf{A}_p\ \ \mathbf{B}_p]",
        printed=_printed_A_11_AB,
        derived=_derived_A_11,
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
        printed=_matrices_45, derived=_derived_matrices_45,
        check="Jacobians of the residual of eq. 4.1-4.2 (lg_avc.symbolic.avc_matrices).",
        consequence="The model of every chapter is built from these matrices."),
    Confirmation(
        id="eq4_7_dynamic_stiffness", location="Eq. 4.6-4.7", chapter="IV",
        title="Dynamic stiffness M s^2 + C s + K",
        lhs=r"\mathbf{M}s^2 + \mathbf{C}s + \mathbf{K}",
        printed=_printed_eq_4_7, derived=lambda: _sym().dynamic_stiffness(),
        check="Laplace transform of eq. 4.5 with zero initial conditions (sympy).",
        consequence="-"),
    Confirmation(
        id="eq4_8_s4_to_s1", location="Eq. 4.8, second line, s^4 ... s^1", chapter="IV",
        title="The four leading coefficients of the characteristic polynomial",
        lhs=r"[a_4\ a_3\ a_2\ a_1]",
        printed=lambda: _sp().Matrix([_printed_eq_4_8_coefficients()[:4]]),
        derived=lambda: _sp().Matrix([_derived_coefficients((4, 3, 2, 1))]),
        check="coefficients of the derived det(M s^2 + C s + K) (sympy).",
        consequence="Only the constant term is misprinted (eq4_8_constant_term)."),
    Confirmation(
        id="eq4_9c_z21", location="Eq. 4.9c", chapter="IV",
        title="Z2/F1 (read as (-c s - k2)/Den)",
        lhs=r"Z_2/F_1",
        printed=lambda: _printed_numerator(1, 0), derived=lambda: _derived_numerator(1, 0),
        check="Cramer's rule on eq. 4.7 with the right-hand side (-F1, F2) (sympy).",
        consequence="-"),
    Confirmation(
        id="eq4_16_state_matrices", location="Eq. 4.10-4.16b", chapter="IV",
        title="State and input matrices A, B (thesis input scaling)",
        lhs=r"[\mathbf{A}\ \ \mathbf{B}]",
        printed=lambda: _sp().Matrix.hstack(*_printed_eq_4_16()[:2]),
        derived=lambda: _sp().Matrix.hstack(*_sym().avc_state_matrices("thesis")[:2]),
        check="first-order form of eq. 4.1-4.2 with states (z1, z1', z2, z2') and B carrying "
              "-F1/M1, F2/M2 (sympy).",
        consequence="lg_avc.avc_state_space(p, 'thesis') is this model."),
    Confirmation(
        id="eq4_17a_output_matrix", location="Eq. 4.14-4.17a", chapter="IV",
        title="Output matrix C", lhs=r"\mathbf{C}",
        printed=lambda: _printed_eq_4_16()[2],
        derived=lambda: _sym().avc_state_matrices("thesis")[2],
        check="displacement outputs of the first-order form (sympy).", consequence="-"),
    Confirmation(
        id="eqA_3_transfer_function", location="Eq. A.1-A.3", chapter="Appendix A",
        title="LG alone before AVC, Z2/F2", lhs=r"Z_2/F_2",
        printed=lambda: 1 / (_S()["M2"] * _S()["s"]**2 + _S()["k3"]),
        derived=lambda: _sym().before_avc_transfer_function(),
        check="Laplace transform of eq. A.1 (sympy).", consequence="-"),
    Confirmation(
        id="eqA_6_state_matrices", location="Eq. A.4-A.6", chapter="Appendix A",
        title="State matrices before AVC", lhs=r"[\mathbf{A}\ \ \mathbf{B}]",
        printed=lambda: _sp().Matrix(
            [[0, 1, 0], [-_S()["k3"] / _S()["M2"], 0, _S()["F2"] / _S()["M2"]]]),
        derived=lambda: _sp().Matrix.hstack(
            *_sym().first_order_form(*_sym().before_avc_matrices()[:3],
                                     _sym().before_avc_matrices()[3] * _S()["F2"])[:2]),
        check="first-order form of eq. A.1 with the input carrying F2 (sympy).",
        consequence="-"),
    Confirmation(
        id="sec7_3_no_rhp", location="Section 7.3", chapter="VII",
        title="'No presence of RHP'", lhs=r"N_{\mathrm{RHP}}",
        printed=lambda: _printed_count("section_7_3.all.rhp_poles"),
        derived=_derived_rhp_count,
        check="Routh-Hurwitz on the derived characteristic polynomial (see "
              "abstract_real_rhp_pole).",
        consequence="Section 7.3 contradicts the abstract and agrees with the model."),
)


def all_errata() -> tuple[Erratum, ...]:
    """Every erratum: :data:`ERRATA` and those of :data:`ERRATA_MODULES`."""
    collected = list(ERRATA)
    for name in ERRATA_MODULES:
        collected += list(getattr(importlib.import_module(name), "ERRATA", ()))
    return tuple(collected)


def all_confirmed() -> tuple[Erratum, ...]:
    """Every confirmation: :data:`CONFIRMED` and the ``CONFIRMED`` of :data:`ERRATA_MODULES`."""
    collected = list(CONFIRMED)
    for name in ERRATA_MODULES:
        collected += list(getattr(importlib.import_module(name), "CONFIRMED", ()))
    return tuple(collected)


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
    raise KeyError(f"no erratum {id!r}; known: {', '.join(e.id for e in entries)}")


# --------------------------------------------------------------------------
# Numeric consequences
# --------------------------------------------------------------------------

def parameter_values(p: AVCParameters | str) -> dict[str, float]:
    """Symbol name -> value for substituting a parameter set into printed forms.

    The undefined 'c1' and 'c4' of eq. 4.9 are given the value of ``c``.
    """
    p = get_case(p)
    return {"M1": p.M1, "M2": p.M2, "k1": p.k1, "k2": p.k2, "k3": p.k3, "c": p.c,
            "c_1": p.c, "c_4": p.c, "F1": p.F1, "F2": p.F2}


def _subs(expr, values: dict[str, float]):
    return expr.subs({f: values[f.name] for f in expr.free_symbols if f.name in values})


def printed_polynomials(p: AVCParameters | str) -> dict[str, np.ndarray]:
    """Characteristic polynomial coefficients (highest power first).

    Keys: ``"derived"`` (:func:`lg_avc.avc.characteristic_polynomial`),
    ``"eq. 4.8 as printed"`` (the printed second line) and
    ``"eq. 4.8 first line"`` (the printed first line, expanded).
    """
    values = parameter_values(p)
    poly = _sym().polynomial_coefficients
    return {
        "derived": np.asarray(characteristic_polynomial(p), dtype=float),
        "eq. 4.8 as printed": np.array(poly(_printed_eq_4_8_expanded(), values)),
        "eq. 4.8 first line": np.array(poly(_printed_eq_4_8_first_line(), values)),
    }


def rhp_pole_count(coefficients, real_only: bool = False, rel_tol: float = 1e-9) -> int:
    """Number of roots with ``Re > rel_tol * max|root|`` (optionally only real ones).

    Parameters
    ----------
    coefficients : array_like
        Polynomial coefficients, highest power first, finite, leading one non-zero.
    real_only : bool
        Count only real roots (``|Im| <= rel_tol * max|root|``).
    """
    a = np.asarray(coefficients, dtype=float)
    if a.ndim != 1 or a.size < 2 or not np.all(np.isfinite(a)) or a[0] == 0:
        raise ParameterError("coefficients must be a finite 1-D array with a non-zero leading "
                             f"coefficient; got {coefficients!r}")
    roots = np.roots(a)
    scale = max(np.max(np.abs(roots)), 1.0)
    rhp = roots.real > rel_tol * scale
    if real_only:
        rhp &= np.abs(roots.imag) <= rel_tol * scale
    return int(np.count_nonzero(rhp))


def pole_comparison(p: AVCParameters | str) -> dict[str, np.ndarray]:
    """Roots of each polynomial of :func:`printed_polynomials`, sorted by real part."""
    return {name: np.sort_complex(np.roots(a))[::-1] for name, a in printed_polynomials(p).items()}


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


def printed_z22(p: AVCParameters | str) -> ct.TransferFunction:
    """The printed eq. 4.9d (``c4 = c``) over the derived denominator, input in N.

    Only the numerator is the printed one, so the comparison with
    ``avc_transfer_matrix(p, "newton")[1, 1]`` isolates that misprint.
    """
    import sympy as sp

    values = parameter_values(p)
    num = sp.numer(_printed_eq_4_9()[1, 1])
    coeffs = _sym().polynomial_coefficients(num, values)
    return ct.tf(coeffs, np.asarray(characteristic_polynomial(p), dtype=float),
                 inputs=["F2"], outputs=["z2"], name="printed_z22")


def _modal_values(p: AVCParameters, zeta: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    modes = undamped_modes(p)
    Fp = modes.shapes.T @ force_matrix(p, "newton")
    return modes.frequencies, modes.shapes, Fp


def printed_modal_state_space(p: AVCParameters | str, zeta: float = 0.02) -> ct.StateSpace:
    """The printed eq. 4.44 at the model's parameters, back-transformed to ``z1, z2``.

    ``omega2`` is the model's second natural frequency, ``zeta2 = zeta``,
    ``F_p = Phi^T f`` per newton of each input (so two input columns, the
    printed ``-F_p1`` sign kept); the outputs are ``z = Phi x_p`` (the
    back-transformation eq. 4.45 omits), so the result compares with
    :func:`lg_avc.modal.modal_state_space` (``input_scaling="newton"``).
    """
    p = get_case(p)
    w, Phi, Fp = _modal_values(p, zeta)
    A_sym, B_sym = _printed_eq_4_44()
    _, w2, _, z2, f1, f2 = _modal_symbols()
    A = np.array(A_sym.subs({w2: w[1], z2: zeta}), dtype=float)
    B = np.column_stack([np.array(B_sym.subs({f1: Fp[0, j], f2: Fp[1, j]}), dtype=float).ravel()
                         for j in range(2)])
    C = np.zeros((2, 4))
    C[:, 0], C[:, 2] = Phi[:, 0], Phi[:, 1]
    return ct.ss(A, B, C, np.zeros((2, 2)), inputs=["F1", "F2"], outputs=["z1", "z2"],
                 states=["xp1", "xp1_dot", "xp2", "xp2_dot"], name="printed_modal")


def derived_modal_z22(p: AVCParameters | str, zeta: float = 0.02) -> ct.StateSpace:
    """The derived modal model (two elastic modes) in the same form as :func:`printed_modal_state_space`."""
    from .modal import modal_state_space

    return modal_state_space(get_case(p), zeta, "newton")


def before_avc_modal_poles(p: AVCParameters | str, zeta: float = 0.0) -> dict[str, np.ndarray]:
    """Eigenvalues of the printed eq. A.11 and of the derived before-AVC modal model."""
    import sympy as sp

    p = get_case(p)
    printed = np.array(_printed_eq_A_11()[0], dtype=float)
    A_sym = _sym().before_avc_modal_state_matrices()[0]
    values = dict(parameter_values(p), zeta=zeta)
    derived = np.array(_subs(A_sym, values), dtype=float)
    return {"eq. A.11 as printed": np.sort_complex(np.linalg.eigvals(printed)),
            "derived": np.sort_complex(np.linalg.eigvals(derived))}


def eq_4_40_state_eigenvalues(m: float = 1.0, k: float = 1.0) -> np.ndarray:
    """Eigenvalues of the undamped state matrix of the printed eq. 4.40, 1/s.

    For every ``m, k > 0`` one pair is real (``+-sqrt(0.854 k/m)``): the
    printed stiffness matrix is indefinite.
    """
    for name, v in (("m", m), ("k", k)):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not (math.isfinite(v) and v > 0):
            raise ParameterError(f"{name} must be a finite real number > 0; got {v!r}")
    M_sym, K_sym = _printed_eq_4_40()
    values = {"m": m, "k": k}
    M, K = (np.array(_subs(x, values), dtype=float) for x in (M_sym, K_sym))
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(M, K), np.zeros((2, 2))]])
    return np.sort_complex(np.linalg.eigvals(A))


def mode_poles(poles) -> np.ndarray:
    """One pole per mode: the upper-half-plane member of each pair, by ascending ``|p|``.

    A real or zero pole stands for itself (a double pole at 0, as in the
    printed eq. 4.44, appears once as the first mode).
    """
    poles = np.asarray(poles, dtype=complex).ravel()
    if poles.size % 2:
        raise ParameterError("mode_poles needs an even number of poles (two per mode)")
    order = np.lexsort((-poles.imag, np.round(np.abs(poles), 9)))
    return poles[order][::2]


def input_scaling_shift_db(p: AVCParameters | str, omega: float = 1.0) -> float:
    """dB difference of the before-AVC ``z2/F2`` between the thesis and newton input scalings.

    Evaluated from the two models at ``omega`` (rad/s); equals
    ``20 log10 |F2|`` at every frequency: the sign of a dB value depends on
    the unit of the input.
    """
    from .avc import before_avc_transfer_function
    from .frequency import frequency_response, magnitude_db

    p = get_case(p)
    w = np.array([float(omega)])
    thesis = magnitude_db(frequency_response(before_avc_transfer_function(p, "thesis"), w)[0, 0])
    newton = magnitude_db(frequency_response(before_avc_transfer_function(p, "newton"), w)[0, 0])
    return float(thesis[0] - newton[0])


# --------------------------------------------------------------------------
# Ledger reproducers
# --------------------------------------------------------------------------

def _counts_note(rows, field: str) -> str:
    return ", ".join(f"{r['case']}: {r[field]}" for r in rows)


def _reproduce_abstract(pv) -> Reproduction:
    rows = rhp_verdict()
    derived = max(r["derived_real_rhp"] for r in rows)
    printed = max(r["printed_real_rhp"] for r in rows)
    return Reproduction(
        float(derived), 0.0,
        (Explanation("characteristic polynomial coded as printed in eq. 4.8 (constant term "
                     "(k1 + k2)(k2 - k3) - k2^2)", float(printed)),),
        note=(f"real RHP poles of the derived model ({_counts_note(rows, 'derived_real_rhp')}); "
              f"of the printed eq. 4.8 ({_counts_note(rows, 'printed_real_rhp')})"),
    )


def _reproduce_section_7_3(pv) -> Reproduction:
    rows = rhp_verdict()
    return Reproduction(float(max(r["derived_rhp"] for r in rows)), 0.0,
                        note=f"RHP poles of the derived model ({_counts_note(rows, 'derived_rhp')})")


#: Reproducers for ledger rows owned by the audit (see lg_avc.reproduction).
REPRODUCERS: dict = {
    "abstract.all.rhp_real_poles": _reproduce_abstract,
    "section_7_3.all.rhp_poles": _reproduce_section_7_3,
}
