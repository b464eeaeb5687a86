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
* **function arguments**: ``rule(owner, name, value)``, for example
  ``POSITIVE("tracking_tolerance", "omega", omega)``.

Real numbers reject ``bool``, strings, ``None``, complex numbers and arrays;
integers reject ``bool`` and non-integral numbers (``2.0`` is not an integer
here); NumPy scalars of the right kind are accepted.
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from collections.abc import Callable, Iterable
from typing import Any

import numpy as np

__all__ = [
    "ParameterError",
    "Rule",
    "real",
    "integer",
    "integers",
    "choice",
    "instance",
    "array",
    "text",
    "flag",
    "function",
    "optional",
    "POSITIVE",
    "NONNEGATIVE",
    "FINITE",
    "param",
    "ParameterSet",
    "check_integer",
]


class ParameterError(ValueError):
    """A parameter value outside its valid range, or of the wrong kind.

    Subclass of :class:`ValueError`; the message names the owner (class or
    function), the field or argument, the value received and the valid range.
    """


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
        except (TypeError, ValueError, OverflowError):
            kind = "" if _plain(value) else f" of type {type(value).__name__}"
            raise ParameterError(f"{owner}.{name} must be {self.wanted}; got {value!r}{kind}") \
                from None


def _plain(value: Any) -> bool:
    """True if a value's repr already says what it is (numbers of the usual kinds)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool)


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
        if isinstance(value, np.ndarray) or value not in options:
            raise ValueError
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
          nonempty: bool = True) -> Rule:
    """A finite real array (returned as a read-only float ``ndarray``)."""
    parts = [f"{ndim}-D"] if ndim is not None else []
    wanted = "a " + " ".join(parts + ["array of finite real numbers"])
    wanted += f" >= {ge:g}" if ge is not None else ""
    wanted += f" > {gt:g}" if gt is not None else ""

    def test(value):
        if isinstance(value, (str, bytes)) or value is None:
            raise TypeError
        a = np.array(value, dtype=float)
        if (ndim is not None and a.ndim != ndim) or (nonempty and a.size == 0) \
                or not np.all(np.isfinite(a)) or (ge is not None and np.any(a < ge)) \
                or (gt is not None and np.any(a <= gt)):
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


#: The three common rules for real numbers.
POSITIVE = real(gt=0)
NONNEGATIVE = real(ge=0)
FINITE = real()


def param(rule: Rule, default: Any = dataclasses.MISSING, doc: str = "") -> Any:
    """A dataclass field checked by ``rule`` (see :class:`ParameterSet`)."""
    metadata = {"rule": rule, "doc": doc}
    if default is dataclasses.MISSING:
        return dataclasses.field(metadata=metadata)
    return dataclasses.field(default=default, metadata=metadata)


class ParameterSet:
    """Base of every validated, frozen parameter table of :mod:`lg_avc`.

    Subclasses are ``@dataclasses.dataclass(frozen=True)`` classes whose fields
    are declared with :func:`param`. On construction every field is checked
    by its rule and replaced by the normalised value; then :meth:`_check` runs
    the rules that tie fields together. Nothing half-built is returned: an
    invalid value raises :class:`ParameterError` naming the class, the field
    and the valid range.
    """

    def __post_init__(self) -> None:
        owner = type(self).__name__
        for f in dataclasses.fields(self):
            rule = f.metadata.get("rule")
            if rule is not None:
                object.__setattr__(self, f.name, rule(owner, f.name, getattr(self, f.name)))
        self._check()

    def _check(self) -> None:
        """Rules across fields (none by default); raise :class:`ParameterError`."""

    def _fail(self, name: str, wanted: str) -> None:
        """Raise the standard error for field ``name``."""
        raise ParameterError(f"{type(self).__name__}.{name} must be {wanted}; "
                             f"got {getattr(self, name)!r}")

    def replace(self, **changes: Any):
        """A validated copy with some fields changed."""
        return dataclasses.replace(self, **changes)


def check_integer(owner: str, name: str, value: Any, minimum: int) -> int:
    """``value`` as an int ``>= minimum`` (``bool`` and non-integral numbers rejected)."""
    return integer(ge=minimum)(owner, name, value)
