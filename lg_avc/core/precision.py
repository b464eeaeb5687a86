"""Printed precision: significant digits and half a unit of the last printed digit.
"""

from __future__ import annotations

import decimal

import numpy as np

from lg_avc.core.validation import FINITE, POSITIVE, ParameterError, array, checked, integer, reject

__all__ = ["round_significant", "significant_half_unit", "printed_resolution", "chop"]


def _digits(digits) -> int:
    if isinstance(digits, bool) or int(digits) != digits or digits < 1:
        raise ParameterError(f"digits must be an integer >= 1; got {digits!r}")
    return int(digits)


@checked(x=array(nonempty=False), digits=integer(ge=1, le=17))
def round_significant(x, digits: int = 4):
    """``x`` rounded to ``digits`` significant digits (elementwise; 0 stays 0)."""
    digits = _digits(digits)
    x = np.asarray(x, dtype=float)
    with np.errstate(divide="ignore"):
        exponent = np.where(x == 0, 0, np.floor(np.log10(np.abs(np.where(x == 0, 1, x)))))
    scale = 10.0 ** (digits - 1 - exponent)
    out = np.round(x * scale) / scale
    return float(out) if out.ndim == 0 else out


@checked(x=array(nonempty=False), digits=integer(ge=1, le=17))
def significant_half_unit(x, digits: int = 4):
    """Half a unit in the last of ``digits`` significant digits of ``x``.

    The largest difference from ``x`` that still rounds to ``x`` when
    printed with ``digits`` significant digits: 0.0005 for 2.583 or 6.080,
    0.005 for 10.84 or -33.65, 0.0005 for -1.144 (``digits=4``).
    """
    digits = _digits(digits)
    if np.any(x == 0):
        reject("significant_half_unit", "x", "finite, non-zero values", x)
    out = 0.5 * 10.0 ** (np.floor(np.log10(np.abs(x))) - (digits - 1))
    return float(out) if out.ndim == 0 else out


@checked(value=FINITE)
def printed_resolution(value: float) -> float:
    """Half a unit of the last printed digit of ``value`` (``5.113`` -> ``0.0005``).

    The printed digits are those of ``format(value, "g")`` (six significant
    digits at most, as every printed value of the thesis).
    """
    exponent = decimal.Decimal(format(float(value), "g")).as_tuple().exponent
    return 0.5 * 10.0 ** exponent



@checked(x=array(nonempty=False), tol=POSITIVE)
def chop(x, tol: float = 1e-10):
    """``x`` with every value of magnitude at most ``tol`` replaced by exactly 0.

    As Mathematica's ``Chop``: for a quantity that is zero up to rounding (the
    difference of two computations of one thing), whose digits would otherwise
    change with the CPU's numeric kernels.
    """
    out = np.where(np.abs(np.asarray(x, dtype=float)) <= tol, 0.0, x)
    return float(out) if out.ndim == 0 else out
