"""The argument rules shared by the public functions besides the case
(:data:`lg_avc.core.parameters.CASE_RULE`): a python-control system,
frequencies and frequency grids, a frequency band, a signal of a system,
sample times, a phasor, a real number or a level in decibels that may be infinite, an
array of truth values.

They are :class:`lg_avc.core.validation.Rule` objects, used with
:func:`lg_avc.core.validation.checked` (``@checked(sys=SYSTEM_RULE,
omega=GRID_RULE)``) like the rules of the parameter tables.
"""

from __future__ import annotations

import math
import numbers

import control as ct
import numpy as np

from lg_avc.core.validation import (
    POSITIVE,
    Rule,
    any_of,
    array,
    instance,
    integer,
    optional,
    pair,
    text,
)

__all__ = ["SYSTEM_RULE", "STATE_SPACE_RULE", "FREQUENCIES_RULE", "GRID_RULE",
           "BAND_RULE", "SIGNAL_RULE", "ROOTS_RULE", "TIMES_RULE", "PHASOR_RULE", "EXTENDED_REAL_RULE",
           "DECIBELS_RULE",
           "TRUTH_VALUES_RULE"]


#: A python-control system.
SYSTEM_RULE = instance((ct.StateSpace, ct.TransferFunction),
                       "a python-control system (StateSpace or TransferFunction)")

#: A python-control state space.
STATE_SPACE_RULE = instance(ct.StateSpace, "a python-control StateSpace")

_NONNEGATIVE_ARRAY = array(ge=0)


def _frequencies(value) -> np.ndarray:
    a = _NONNEGATIVE_ARRAY.test(value)
    if a.ndim > 1:
        raise ValueError
    return np.atleast_1d(a)


#: Frequencies at which to evaluate a response: a number or a 1-D array, rad/s, >= 0.
FREQUENCIES_RULE = Rule("a frequency or a 1-D array of finite frequencies >= 0 (rad/s)",
                        _frequencies)

#: A frequency grid for peaks, bands and plots: 1-D, strictly increasing, every point > 0 rad/s
#: (a point at 0 would put the static response, or an integrator's infinity, on a log axis).
GRID_RULE = array(ndim=1, gt=0, increasing=True)

#: A frequency band ``(w_lo, w_hi)`` in rad/s with ``0 < w_lo < w_hi``.
BAND_RULE = pair(POSITIVE)

#: One input or output of a system: its name or its index (checked against the system later).
SIGNAL_RULE = optional(any_of(text(), integer(ge=0)))

def _roots(value) -> np.ndarray:
    a = _COMPLEX_ARRAY.test(value)
    if a.ndim > 1:
        raise ValueError
    return np.atleast_1d(a)


_COMPLEX_ARRAY = array(dtype=complex, nonempty=False)

#: Roots of a polynomial (poles or zeros): a number or a 1-D array of finite complex numbers.
ROOTS_RULE = Rule("a 1-D array of finite complex numbers (poles or zeros)", _roots)

#: Sample times of a simulation: 1-D, strictly increasing, from t >= 0 (s).
TIMES_RULE = array(ndim=1, ge=0, increasing=True)


def _phasor(value) -> complex:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Number):
        raise TypeError
    z = complex(value)
    if not (math.isfinite(z.real) and math.isfinite(z.imag)):
        raise ValueError
    return z


#: One phasor: a finite real or complex number (returned as ``complex``).
PHASOR_RULE = Rule("a finite real or complex number (a phasor)", _phasor)


def _extended_real(value) -> float:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError
    v = float(value)
    if math.isnan(v):
        raise ValueError
    return v


#: A computed real number, ``+-inf`` allowed (a response cancelled exactly, or an undamped
#: resonance), NaN refused (returned as ``float``).
EXTENDED_REAL_RULE = Rule("a real number (+-inf allowed, not NaN)", _extended_real)

#: A level or a reduction in dB, as :data:`EXTENDED_REAL_RULE`.
DECIBELS_RULE = Rule("a real number of dB (+-inf allowed, not NaN)", _extended_real)


def _truth_values(value) -> np.ndarray:
    if isinstance(value, (str, bytes)) or value is None:
        raise TypeError
    a = np.asarray(value)
    if a.dtype.kind in "iu" and np.all((a == 0) | (a == 1)):
        return a.astype(bool)
    if a.dtype.kind != "b":
        raise TypeError
    return a


#: An array of truth values, ``True``/``False`` or ``1``/``0`` (a mask; returned as bool).
TRUTH_VALUES_RULE = Rule("an array of True/False (or 1/0) values", _truth_values)
