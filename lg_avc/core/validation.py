"""Validation of parameter tables and boundary arguments: one :class:`Rule` per value.

A rule returns the value normalised or raises :class:`ParameterError` naming the owner, the
field or argument, the valid range and the value (``AVCParameters.M1 must be a finite real
number > 0; got 0.0``). Parameter tables are frozen :class:`ParameterSet` dataclasses with
:func:`param` fields; boundary functions declare their rules with :func:`checked`; a rule tying
several values together raises through :func:`reject`. The shared argument rules are at the end.
"""

from __future__ import annotations

import control as ct
import dataclasses
import functools
import inspect
import math
import numbers
import operator
import numpy as np
import reprlib
from collections.abc import Callable, Iterable, Mapping
from types import MappingProxyType
from typing import Any


__all__ = ["ParameterError", "UnknownNameError", "Rule", "real", "integer", "integers", "choice",
           "instance", "array", "text", "optional", "any_of", "POSITIVE", "NONNEGATIVE", "FINITE",
           "param", "ParameterSet", "reject", "checked", "SYSTEM_RULE", "STATE_SPACE_RULE",
           "SIGNAL_RULE"]


class ParameterError(ValueError):
    """A value outside its valid range, or of the wrong kind (a :class:`ValueError`)."""


class UnknownNameError(ParameterError, KeyError):
    """An unknown name (case, signal, key): a :class:`ParameterError` and a :class:`KeyError`."""

    __str__ = BaseException.__str__


class _Unknown(ValueError):
    """Raised by a rule's test for a name that is not among the valid ones."""


@dataclasses.dataclass(frozen=True)
class Rule:
    """A check of one value: ``rule(owner, name, value)`` returns ``test(value)``, the value
    normalised, or raises the standard error with ``wanted``, the valid range in words."""

    wanted: str
    test: Callable[[Any], Any]

    def __call__(self, owner: str, name: str, value: Any) -> Any:
        try:
            return self.test(value)
        except _Unknown:
            reject(owner, name, self.wanted, value, UnknownNameError)
        except (TypeError, ValueError, OverflowError, ZeroDivisionError):
            reject(owner, name, self.wanted, value)


_REPR = reprlib.Repr()
_REPR.maxstring = _REPR.maxother = 80
_REPR.maxlist = _REPR.maxtuple = _REPR.maxdict = 6


def _shown(value: Any) -> str:
    """A short repr (long strings, sequences and arrays abbreviated)."""
    if isinstance(value, np.ndarray) and value.size > 6:
        return f"array of shape {value.shape}"
    if isinstance(value, np.generic):
        return repr(value.item())
    return _REPR.repr(value)


def reject(owner: str, name: str, wanted: str, value: Any,
           error: type[ParameterError] = ParameterError) -> None:
    """Raise ``"<owner>.<name> must be <wanted>; got <value>"`` (plus the type of a non-number)."""
    plain = isinstance(value, (int, float)) and not isinstance(value, bool)
    kind = "" if plain else f" of type {type(value).__name__}"
    raise error(f"{owner}.{name} must be {wanted}; got {_shown(value)}{kind}") from None


def _rule(wanted: str, ok: Callable[[Any], Any], convert: Callable[[Any], Any] | None = None) -> Rule:
    """The rule refusing a value for which ``ok(value)`` is false; it returns ``convert(value)``."""
    def test(value):
        if not ok(value):
            raise ValueError
        return value if convert is None else convert(value)

    return Rule(wanted, test)


def _as_float(value: Any) -> float:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError
    out = float(value)
    if not math.isfinite(out):
        raise ValueError
    return out


def real(gt: float | None = None, ge: float | None = None, lt: float | None = None,
         le: float | None = None) -> Rule:
    """A finite real number, optionally bounded (``gt`` >, ``ge`` >=, ``lt`` <, ``le`` <=)."""
    bounds = [(b, sign, op) for b, sign, op in ((gt, ">", operator.gt), (ge, ">=", operator.ge),
                                                (lt, "<", operator.lt), (le, "<=", operator.le))
              if b is not None]
    return _rule("a finite real number" + " and".join(f" {sign} {b:g}" for b, sign, _ in bounds),
                 lambda v: all(op(_as_float(v), b) for b, _, op in bounds), _as_float)


def integer(ge: int | None = None, le: int | None = None) -> Rule:
    """An integer (``bool`` and floats refused), optionally bounded."""
    parts = ([f">= {ge}"] if ge is not None else []) + ([f"<= {le}"] if le is not None else [])
    return _rule("an integer" + (" " + " and ".join(parts) if parts else ""),
                 lambda v: isinstance(v, numbers.Integral) and not isinstance(v, (bool, np.bool_))
                 and (ge is None or v >= ge) and (le is None or v <= le), int)


def integers(ge: int | None = None, nonempty: bool = True) -> Rule:
    """A sequence of integers (a single integer gives a 1-tuple)."""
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
    return _rule(words or f"an instance of {names}", lambda v: isinstance(v, cls))


def array(ndim: int | None = None, ge: float | None = None, gt: float | None = None,
          nonempty: bool = True, *, le: float | None = None, lt: float | None = None,
          dtype: type = float, shape: tuple | None = None, increasing: bool = False,
          min_size: int = 1, finite: bool = True) -> Rule:
    """A real (``dtype=complex``: complex) array without NaN, returned read-only.

    ``ndim``/``shape`` (``None`` entries match any length), bounds on every element (real
    arrays), ``nonempty`` (at least ``min_size`` elements), ``increasing`` (strictly, along
    the last axis), ``finite`` (refuse infinities).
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
        if isinstance(value, (str, bytes, Mapping)) or value is None \
                or (dtype is not complex and np.iscomplexobj(value)) \
                or (isinstance(value, np.ndarray) and value.dtype.kind not in "biufc"):
            raise TypeError
        a = np.array(value, dtype=dtype)
        if a.dtype.kind == "b" or (ndim is not None and a.ndim != ndim) \
                or (nonempty and a.size < min_size) or np.any(np.isnan(a)) \
                or (finite and not np.all(np.isfinite(a))) \
                or (shape is not None and (a.ndim != len(shape) or any(
                    d is not None and n != d for n, d in zip(a.shape, shape)))) \
                or (dtype is not complex and any(
                    b is not None and np.any(out(a, b)) for b, out in
                    ((ge, np.less), (gt, np.less_equal), (le, np.greater), (lt, np.greater_equal)))) \
                or (increasing and np.any(np.diff(a, axis=-1) <= 0)):
            raise ValueError
        a.setflags(write=False)
        return a

    return Rule(wanted, test)


def text(nonempty: bool = True) -> Rule:
    """A string (non-empty by default)."""
    return _rule("a non-empty string" if nonempty else "a string",
                 lambda v: isinstance(v, str) and (bool(v) or not nonempty))


def optional(rule: Rule) -> Rule:
    """``None`` or a value that passes ``rule``."""
    return Rule(f"None or {rule.wanted}", lambda v: None if v is None else rule.test(v))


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


POSITIVE = real(gt=0)
NONNEGATIVE = real(ge=0)
FINITE = real()

# Magnitudes a non-zero real field may take: the models form products and quotients of two
# or three parameters, which beyond this range underflow to 0 or overflow to inf.
_SMALLEST, _LARGEST = 1e-100, 1e100


def param(rule: Rule, default: Any = dataclasses.MISSING, doc: str = "") -> Any:
    """A dataclass field checked by ``rule`` (see :class:`ParameterSet`)."""
    return dataclasses.field(default=default, metadata={"rule": rule, "doc": doc})


def _accepts(rule: Rule, value: Any) -> bool:
    try:
        rule.test(value)
    except (TypeError, ValueError, OverflowError):
        return False
    return True


class ParameterSet:
    """Base of the frozen, validated parameter tables.

    On construction every :func:`param` field is checked by its rule and replaced by the
    normalised value (a non-zero real within 1e-100..1e100 in magnitude), then
    :meth:`_check` runs the rules across fields; :meth:`replace` re-validates.
    """

    def __post_init__(self) -> None:
        owner = type(self).__name__
        for f in dataclasses.fields(self):
            rule = f.metadata.get("rule")
            if rule is not None:
                value = rule(owner, f.name, getattr(self, f.name))
                if type(value) is float and value != 0 and not _SMALLEST <= abs(value) <= _LARGEST:
                    zero = "0 or " if _accepts(rule, 0.0) else ""
                    reject(owner, f.name, f"{rule.wanted}, {zero}of magnitude "
                           f"{_SMALLEST:g}..{_LARGEST:g}", value)
                object.__setattr__(self, f.name, value)
        self._check()

    def _check(self) -> None:
        """Rules across fields (none by default)."""

    def _fail(self, name: str, wanted: str) -> None:
        """Raise the standard error for field ``name``."""
        raise ParameterError(f"{type(self).__name__}.{name} must be {wanted}; "
                             f"got {getattr(self, name)!r}")

    def replace(self, **changes: Any):
        """A validated copy with some fields changed (an unknown field is refused)."""
        fields = tuple(f.name for f in dataclasses.fields(self) if f.init)
        for name in changes:
            if name not in fields:
                reject(f"{type(self).__name__}.replace", name,
                       f"a field of {type(self).__name__} ({', '.join(fields)})", changes[name])
        return dataclasses.replace(self, **changes)


def checked(**rules: Rule) -> Callable:
    """Check the named arguments of a boundary function (or a class's ``__init__``).

    ``@checked(omega=POSITIVE)``: each argument given is replaced by what its rule returns
    before the body runs; defaults are not re-checked. The rules are kept as
    ``fn.argument_rules``. A rule naming no argument raises ``TypeError`` at decoration.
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


# --- the shared argument rules ---------------------------------------------------------

SYSTEM_RULE = instance((ct.StateSpace, ct.TransferFunction),
                       "a python-control system (StateSpace or TransferFunction)")
STATE_SPACE_RULE = instance(ct.StateSpace, "a python-control StateSpace")
#: One input or output of a system: its name or index.
SIGNAL_RULE = optional(any_of(text(), integer(ge=0)))
