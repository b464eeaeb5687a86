"""One validation mechanism for parameter tables and function arguments.

A :class:`Rule` checks one value and returns it normalised (a ``float`` for a
real number, an ``int`` for an integer, a ``tuple`` for a sequence), or raises
:class:`ParameterError` whose message names the owner (a class or a
function), the field or argument, the value received and the valid range::

    AVCParameters.M1 must be a finite real number > 0; got 0.0
    tracking_tolerance.omega must be a finite real number > 0; got 0

The same rules serve two purposes:

* **parameter tables**: a frozen dataclass derived from :class:`ParameterSet`
  declares each field with :func:`param` (``M1: float = param(POSITIVE)``);
  ``ParameterSet.__post_init__`` applies the rules, then the class's own
  :meth:`ParameterSet._check` for rules that tie several fields together, and
  :meth:`ParameterSet.replace` re-validates;
* **function arguments**: a public function declares the rule of each
  argument with :func:`checked` (``@checked(omega=POSITIVE)``), which checks
  and normalises the arguments given before the body runs, names the
  function in the message and records the rules (``fn.argument_rules``) so
  that a test can see that every argument of every public function has one;
  a single value is checked with ``rule(owner, name, value)``, for example
  ``POSITIVE("tracking_tolerance", "omega", omega)``, and a rule that ties
  several arguments together raises through :func:`reject`.

Where a value is valid but a method cannot handle it (a step beyond the
stability bound of an adaptive filter, parameters whose ratios exceed what
double precision resolves), the function refuses it with the same message
and its docstring states the limit.

Real numbers reject ``bool``, strings, ``None``, complex numbers and arrays;
integers reject ``bool`` and non-integral numbers (``2.0`` is not an integer
here); NumPy scalars of the right kind are accepted.

The argument rules shared by the public functions besides the case
(:data:`lg_avc.core.parameters.CASE_RULE`): a python-control system,
frequencies and frequency grids, a frequency band, a signal of a system,
sample times, a phasor, a real number or a level in decibels that may be infinite, an
array of truth values.

They are :class:`lg_avc.core.validation.Rule` objects, used with
:func:`lg_avc.core.validation.checked` (``@checked(sys=SYSTEM_RULE,
omega=GRID_RULE)``) like the rules of the parameter tables.
"""

from __future__ import annotations

import control as ct
import dataclasses
import functools
import inspect
import math
import numbers
import numpy as np
import os
import re
import reprlib
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from types import MappingProxyType
from typing import Any


__all__ = ["ParameterError", "UnknownNameError", "Rule", "real", "integer", "integers", "choice", "instance", "array", "text", "flag", "function", "optional", "unchanged", "anything", "pair", "sequence", "entry", "pattern", "path", "mapping", "any_of", "POSITIVE", "NONNEGATIVE", "FINITE", "SMALLEST", "LARGEST", "param", "ParameterSet", "check_integer", "reject", "checked", "SYSTEM_RULE", "STATE_SPACE_RULE", "FREQUENCIES_RULE", "GRID_RULE", "BAND_RULE", "SIGNAL_RULE", "ROOTS_RULE", "TIMES_RULE", "PHASOR_RULE", "EXTENDED_REAL_RULE", "DECIBELS_RULE", "TRUTH_VALUES_RULE"]


class ParameterError(ValueError):
    """A parameter value outside its valid range, or of the wrong kind.

    Subclass of :class:`ValueError`; the message names the owner (class or
    function), the field or argument, the value received and the valid range.
    """


class UnknownNameError(ParameterError, KeyError):
    """An unknown name (a case, a signal, a registry key): a :class:`ParameterError`
    that is also a :class:`KeyError`, as a failed lookup is."""

    __str__ = BaseException.__str__


class _Unknown(ValueError):
    """Raised by a rule's test for a name that is not among the valid ones."""


@dataclasses.dataclass(frozen=True)
class Rule:
    """A check of one value: ``rule(owner, name, value)`` returns it normalised.

    Attributes
    ----------
    wanted : str
        The valid range in words ("a finite real number > 0"), used in the
        error message.
    test : callable
        ``test(value)`` returns the normalised value or raises ``TypeError``
        or ``ValueError`` (turned into :class:`ParameterError`).
    """

    wanted: str
    test: Callable[[Any], Any]

    def __call__(self, owner: str, name: str, value: Any) -> Any:
        try:
            return self.test(value)
        except _Unknown:
            reject(owner, name, self.wanted, value, UnknownNameError)
        except (TypeError, ValueError, OverflowError, ZeroDivisionError):
            reject(owner, name, self.wanted, value)


def _plain(value: Any) -> bool:
    """True if a value's repr already says what it is (numbers of the usual kinds)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool)


_REPR = reprlib.Repr()
_REPR.maxstring = _REPR.maxother = 80
_REPR.maxlist = _REPR.maxtuple = _REPR.maxdict = 6


def _shown(value: Any) -> str:
    """A short repr of ``value`` (long strings, sequences and arrays are abbreviated)."""
    if isinstance(value, np.ndarray) and value.size > 6:
        return f"array of shape {value.shape}"
    if isinstance(value, np.generic):
        return repr(value.item())
    return _REPR.repr(value)


def reject(owner: str, name: str, wanted: str, value: Any,
           error: type[ParameterError] = ParameterError) -> None:
    """Raise the standard :class:`ParameterError` for ``owner.name``.

    For rules that tie several arguments or fields together (``w_max`` must
    exceed ``w_min``), after each was checked by its own rule::

        reject("log_grid", "w_max", f"a finite real number > w_min = {w_min:g}", w_max)

    Raises
    ------
    ParameterError
        ``"<owner>.<name> must be <wanted>; got <value>"`` (the value's type
        is added unless it is a plain number).
    """
    kind = "" if _plain(value) else f" of type {type(value).__name__}"
    raise error(f"{owner}.{name} must be {wanted}; got {_shown(value)}{kind}") from None


def _as_float(value: Any) -> float:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError
    out = float(value)
    if not math.isfinite(out):
        raise ValueError
    return out


def real(gt: float | None = None, ge: float | None = None, lt: float | None = None,
         le: float | None = None) -> Rule:
    """A finite real number, optionally bounded (``gt``: > , ``ge``: >=, ``lt``, ``le``)."""
    bounds = [(gt, ">", lambda v, b: v > b), (ge, ">=", lambda v, b: v >= b),
              (lt, "<", lambda v, b: v < b), (le, "<=", lambda v, b: v <= b)]
    bounds = [(b, sign, op) for b, sign, op in bounds if b is not None]
    wanted = "a finite real number" + "".join(
        (" and" if i else "") + f" {sign} {b:g}" for i, (b, sign, _) in enumerate(bounds))

    def test(value):
        v = _as_float(value)
        if not all(op(v, b) for b, _, op in bounds):
            raise ValueError
        return v

    return Rule(wanted, test)


def integer(ge: int | None = None, le: int | None = None) -> Rule:
    """An integer (``bool`` and floats rejected), optionally bounded."""
    parts = [f">= {ge}"] if ge is not None else []
    parts += [f"<= {le}"] if le is not None else []
    wanted = "an integer" + (" " + " and ".join(parts) if parts else "")

    def test(value):
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
            raise TypeError
        v = int(value)
        if (ge is not None and v < ge) or (le is not None and v > le):
            raise ValueError
        return v

    return Rule(wanted, test)


def integers(ge: int | None = None, nonempty: bool = True) -> Rule:
    """A non-empty sequence of integers (a single integer is accepted as a 1-tuple)."""
    one = integer(ge=ge)
    wanted = ("a non-empty sequence of " if nonempty else "a sequence of ") + \
        one.wanted.replace("an integer", "integers")

    def test(value):
        if isinstance(value, (str, bytes)):
            raise TypeError
        items = (value,) if isinstance(value, numbers.Integral) else tuple(value)
        if nonempty and not items:
            raise ValueError
        return tuple(one.test(v) for v in items)

    return Rule(wanted, test)


def choice(options: Iterable[Any]) -> Rule:
    """One of ``options`` (compared with ``==``)."""
    options = tuple(options)

    def test(value):
        if isinstance(value, np.ndarray):
            raise TypeError
        if value not in options:
            raise _Unknown if isinstance(value, str) else ValueError
        return value

    return Rule(f"one of {options}", test)


def instance(cls: type | tuple[type, ...], words: str | None = None) -> Rule:
    """An instance of ``cls``."""
    names = " or ".join(c.__name__ for c in (cls if isinstance(cls, tuple) else (cls,)))

    def test(value):
        if not isinstance(value, cls):
            raise TypeError
        return value

    return Rule(words or f"an instance of {names}", test)


def array(ndim: int | None = None, ge: float | None = None, gt: float | None = None,
          nonempty: bool = True, *, le: float | None = None, lt: float | None = None,
          dtype: type = float, shape: tuple | None = None, increasing: bool = False,
          min_size: int = 1, finite: bool = True) -> Rule:
    """A finite real (or, with ``dtype=complex``, complex) array, returned read-only.

    Parameters
    ----------
    ndim : int, optional
        Required number of dimensions.
    ge, gt, le, lt : float, optional
        Bounds on every element (real arrays only).
    nonempty : bool
        Refuse an empty array (at least ``min_size`` elements).
    dtype : {float, complex}
    shape : tuple, optional
        Required shape (``None`` entries match any length).
    increasing : bool
        Strictly increasing (a 1-D grid).
    finite : bool
        Refuse infinities (NaN is always refused).
    """
    kind = "complex" if dtype is complex else "real"
    parts = [f"{ndim}-D"] if ndim is not None else []
    if shape is not None:
        parts = ["x".join("n" if d is None else str(d) for d in shape)]
    wanted = "a " + " ".join(parts + [f"array of {'finite ' if finite else ''}{kind} numbers"])
    wanted += "" if finite else " (not NaN)"
    for bound, sign in ((ge, ">="), (gt, ">"), (le, "<="), (lt, "<")):
        wanted += f" {sign} {bound:g}" if bound is not None else ""
    wanted += ", strictly increasing" if increasing else ""
    wanted += f", at least {min_size} of them" if nonempty and min_size > 1 else ""

    def test(value):
        if isinstance(value, (str, bytes, Mapping)) or value is None:
            raise TypeError
        if dtype is not complex and np.iscomplexobj(value):
            raise TypeError
        if isinstance(value, np.ndarray) and value.dtype.kind not in "biufc":
            raise TypeError
        a = np.array(value, dtype=dtype)
        if a.dtype.kind == "b" or (ndim is not None and a.ndim != ndim) \
                or (nonempty and a.size < min_size) or np.any(np.isnan(a)) \
                or (finite and not np.all(np.isfinite(a))):
            raise ValueError
        if shape is not None and (a.ndim != len(shape) or any(
                d is not None and n != d for n, d in zip(a.shape, shape))):
            raise ValueError
        if dtype is not complex and ((ge is not None and np.any(a < ge))
                                     or (gt is not None and np.any(a <= gt))
                                     or (le is not None and np.any(a > le))
                                     or (lt is not None and np.any(a >= lt))):
            raise ValueError
        if increasing and np.any(np.diff(a, axis=-1) <= 0):
            raise ValueError
        a.setflags(write=False)
        return a

    return Rule(wanted, test)


def text(nonempty: bool = True) -> Rule:
    """A string (non-empty by default)."""
    def test(value):
        if not isinstance(value, str):
            raise TypeError
        if nonempty and not value:
            raise ValueError
        return value

    return Rule("a non-empty string" if nonempty else "a string", test)


def flag() -> Rule:
    """``True`` or ``False`` (NumPy booleans accepted, numbers refused)."""
    def test(value):
        if not isinstance(value, (bool, np.bool_)):
            raise TypeError
        return bool(value)

    return Rule("True or False", test)


def function() -> Rule:
    """A callable."""
    def test(value):
        if not callable(value):
            raise TypeError
        return value

    return Rule("callable", test)


def optional(rule: Rule) -> Rule:
    """``None`` or a value that passes ``rule``."""
    return Rule(f"None or {rule.wanted}", lambda v: None if v is None else rule.test(v))


def _plural(wanted: str) -> str:
    """``"a finite real number > 0"`` -> ``"finite real numbers > 0"`` (for pairs and sequences)."""
    for one, many in (("a finite real number", "finite real numbers"), ("an integer", "integers"),
                      ("a non-empty string", "non-empty strings"), ("a string", "strings")):
        if wanted.startswith(one):
            return many + wanted[len(one):]
    return f"values that are {wanted}"


def unchanged(rule: Rule) -> Rule:
    """``rule``'s check, but the argument is passed on as given (not normalised).

    For a function that uses the form of the argument (a case name as a label).
    """
    def test(value):
        rule.test(value)
        return value

    return Rule(rule.wanted, test)


def anything(words: str = "any value") -> Rule:
    """Every value (for an argument that takes any object, say so explicitly)."""
    return Rule(words, lambda value: value)


def pair(rule: Rule, increasing: bool = True) -> Rule:
    """Two values ``(low, high)`` passing ``rule``, with ``low < high`` (returned as a tuple)."""
    wanted = f"a pair (low, high) of {_plural(rule.wanted)}" + \
        (" with low < high" if increasing else "")

    def test(value):
        if isinstance(value, (str, bytes, Mapping)):
            raise TypeError
        lo, hi = value
        lo, hi = rule.test(lo), rule.test(hi)
        if increasing and not lo < hi:
            raise ValueError
        return lo, hi

    return Rule(wanted, test)


def sequence(rule: Rule, nonempty: bool = True, unique: bool = False) -> Rule:
    """A sequence (not a string) of values each passing ``rule``, returned as a tuple."""
    wanted = ("a non-empty " if nonempty else "a ") + f"sequence of {_plural(rule.wanted)}" + \
        (" without repeats" if unique else "")

    def test(value):
        if isinstance(value, (str, bytes, Mapping)) or not isinstance(value, Iterable):
            raise TypeError
        items = tuple(rule.test(v) for v in value)
        if (nonempty and not items) or (unique and len(set(items)) != len(items)):
            raise ValueError
        return items

    return Rule(wanted, test)


def entry(table: Mapping, cls: type, words: str | None = None) -> Rule:
    """An instance of ``cls``, or the name of one of the rows of ``table`` (returned as the row).

    For example "a Table 4.1 case name or AVCParameters": ``"3BM"`` gives
    ``TABLE_4_1["3BM"]``.
    """
    names = ", ".join(repr(k) for k in table)
    wanted = words or f"one of {names} or an instance of {cls.__name__}"

    def test(value):
        if isinstance(value, cls):
            return value
        if isinstance(value, str):
            if value in tuple(table):
                return table[value]
            raise _Unknown
        raise TypeError

    return Rule(wanted, test)


def pattern(regex: str, words: str) -> Rule:
    """A string matching ``regex`` in full (``words`` describes it in the message)."""
    compiled = re.compile(regex)

    def test(value):
        if not isinstance(value, str):
            raise TypeError
        if not compiled.fullmatch(value):
            raise ValueError
        return value

    return Rule(words, test)


def path() -> Rule:
    """A file-system path (``str`` or ``os.PathLike``), returned as a :class:`pathlib.Path`."""
    def test(value):
        if not isinstance(value, (str, os.PathLike)) or not str(value):
            raise TypeError
        return Path(value)

    return Rule("a path (str or os.PathLike)", test)


def mapping(keys: Rule | None = None, values: Rule | None = None) -> Rule:
    """A mapping (returned as a ``dict``) whose keys and values pass the rules given."""
    wanted = "a mapping" + (f" from {keys.wanted}" if keys else "") + \
        (f" to {values.wanted}" if values else "")

    def test(value):
        if not isinstance(value, Mapping):
            raise TypeError
        return {(keys.test(k) if keys else k): (values.test(v) if values else v)
                for k, v in value.items()}

    return Rule(wanted, test)


def any_of(*rules: Rule) -> Rule:
    """A value passing one of ``rules`` (tried in order)."""
    def test(value):
        unknown = False
        for rule in rules:
            try:
                return rule.test(value)
            except _Unknown:
                unknown = True
            except (TypeError, ValueError, OverflowError):
                continue
        raise _Unknown if unknown else ValueError

    return Rule(" or ".join(r.wanted for r in rules), test)


#: The three common rules for real numbers.
POSITIVE = real(gt=0)
NONNEGATIVE = real(ge=0)
FINITE = real()

#: The range of magnitudes a non-zero real field of a :class:`ParameterSet` may take. The
#: models form products and quotients of two or three parameters (``k/M``, ``M1 M2``,
#: ``k1 k2 + k2 k3``); beyond this range they underflow to zero (spurious zero poles) or
#: overflow to inf (NaN).
SMALLEST = 1e-100
LARGEST = 1e100


def param(rule: Rule, default: Any = dataclasses.MISSING, doc: str = "") -> Any:
    """A dataclass field checked by ``rule`` (see :class:`ParameterSet`)."""
    metadata = {"rule": rule, "doc": doc}
    if default is dataclasses.MISSING:
        return dataclasses.field(metadata=metadata)
    return dataclasses.field(default=default, metadata=metadata)


def _accepts(rule: Rule, value: Any) -> bool:
    try:
        rule.test(value)
    except (TypeError, ValueError, OverflowError):
        return False
    return True


class ParameterSet:
    """Base of every validated, frozen parameter table of :mod:`lg_avc`.

    Subclasses are ``@dataclasses.dataclass(frozen=True)`` classes whose fields
    are declared with :func:`param`. On construction every field is checked
    by its rule and replaced by the normalised value; a non-zero real value
    must lie within :data:`SMALLEST` .. :data:`LARGEST` in magnitude (the
    models underflow or overflow beyond); then :meth:`_check` runs the rules
    that tie fields together. Nothing half-built is returned: an invalid
    value raises :class:`ParameterError` naming the class, the field and the
    valid range.
    """

    def __post_init__(self) -> None:
        owner = type(self).__name__
        for f in dataclasses.fields(self):
            rule = f.metadata.get("rule")
            if rule is not None:
                value = rule(owner, f.name, getattr(self, f.name))
                if type(value) is float and value != 0 and not SMALLEST <= abs(value) <= LARGEST:
                    zero = "0 or " if _accepts(rule, 0.0) else ""
                    reject(owner, f.name, f"{rule.wanted}, {zero}of magnitude "
                           f"{SMALLEST:g}..{LARGEST:g}", value)
                object.__setattr__(self, f.name, value)
        self._check()

    def _check(self) -> None:
        """Rules across fields (none by default); raise :class:`ParameterError`."""

    def _fail(self, name: str, wanted: str) -> None:
        """Raise the standard error for field ``name``."""
        raise ParameterError(f"{type(self).__name__}.{name} must be {wanted}; "
                             f"got {getattr(self, name)!r}")

    def replace(self, **changes: Any):
        """A validated copy with some fields changed.

        Raises
        ------
        ParameterError
            For a name that is not a field, or a value its rule refuses.
        """
        fields = tuple(f.name for f in dataclasses.fields(self) if f.init)
        for name in changes:
            if name not in fields:
                reject(f"{type(self).__name__}.replace", name,
                       f"a field of {type(self).__name__} ({', '.join(fields)})", changes[name])
        return dataclasses.replace(self, **changes)


def check_integer(owner: str, name: str, value: Any, minimum: int) -> int:
    """``value`` as an int ``>= minimum`` (``bool`` and non-integral numbers rejected)."""
    return integer(ge=minimum)(owner, name, value)


def checked(**rules: Rule) -> Callable:
    """Check the named arguments of a public function (or class) with their rules.

    ``@checked(omega=POSITIVE, orders=integers(ge=1))`` above a function binds
    each call's arguments to its signature, replaces every argument that was
    given by the value its rule returns (so ``np.int64(3)`` arrives as ``3``
    and a case name as its parameters) and only then runs the body; a bad
    argument raises :class:`ParameterError` naming the function, the argument
    and the valid range before anything is computed. Defaults are not
    re-checked. Above a class (a dataclass that is not a
    :class:`ParameterSet`) it checks the arguments of ``__init__``, so
    ``dataclasses.replace`` is checked too.

    The rules are kept as ``argument_rules`` on the function (on ``__init__``
    for a class), so a test can list the arguments of every public function
    that have no rule.

    Raises
    ------
    TypeError
        At decoration, for a rule naming no argument of the function.
    """
    def decorate(target):
        if isinstance(target, type):
            target.__init__ = _checking(target.__init__, rules, target.__name__)
            return target
        return _checking(target, rules, target.__qualname__)

    return decorate


def _checking(fn: Callable, rules: Mapping[str, Rule], owner: str) -> Callable:
    signature = inspect.signature(fn)
    unknown = sorted(set(rules) - set(signature.parameters))
    if unknown:
        raise TypeError(f"checked: {owner} has no argument {', '.join(unknown)}")
    items = tuple(rules.items())

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        bound = signature.bind(*args, **kwargs)
        given = bound.arguments
        for name, rule in items:
            if name in given:
                given[name] = rule(owner, name, given[name])
        return fn(*bound.args, **bound.kwargs)

    wrapper.argument_rules = MappingProxyType(dict(rules))
    return wrapper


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
