"""Deciding whether a printed form differs from its derivation, and showing both
(LaTeX and plain text, truncated when long).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import sympy as sp

from lg_avc.core.validation import NONNEGATIVE, anything, checked

__all__ = ["differs", "latex", "shown_latex", "shown_text", "plain_text"]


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

