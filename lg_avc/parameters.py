"""Parameter tables and the one validation helper every parameter dataclass uses.

The 2-DOF active-vibration-cancellation (AVC) model of Chapter IV has eight
physical parameters (Table 4.1 of the thesis) and, for the operating point, the
cycle time of the piston-rod assembly (PRA) read off Figures 3.3-3.5.

Every parameter dataclass in :mod:`lg_avc` (this one and the quarter-car
tables of Chapter V) validates its fields with :func:`validate_fields`, so the
error rules are stated once:

* every field must be a finite real number (``bool``, ``str``, ``None``,
  complex numbers and arrays are rejected);
* a field with the rule ``"positive"`` must be ``> 0``, ``"nonnegative"``
  ``>= 0``, ``"finite"`` any finite value;
* a violation raises :class:`ParameterError` (a :class:`ValueError`) whose
  message names the dataclass, the field, the value and the valid range.
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from collections.abc import Iterator, Mapping
from typing import Any

import numpy as np

__all__ = [
    "ParameterError",
    "validate_fields",
    "check_real",
    "check_integer",
    "AVCParameters",
    "ParameterTable",
    "CASES",
    "TABLE_4_1",
    "get_case",
]


class ParameterError(ValueError):
    """A parameter value outside its valid range, or not a real number.

    Subclass of :class:`ValueError`; the message names the offending field,
    the value received and the valid range.
    """


_RULES = {
    "positive": (lambda v: v > 0, "a finite real number > 0"),
    "nonnegative": (lambda v: v >= 0, "a finite real number >= 0"),
    "finite": (lambda v: True, "a finite real number"),
}


def _as_real(owner: str, name: str, value: Any, rule: str) -> float:
    """Return ``value`` as a float or raise :class:`ParameterError`."""
    test, wanted = _RULES[rule]
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise ParameterError(
            f"{owner}.{name} must be {wanted}; got {value!r} "
            f"of type {type(value).__name__}"
        )
    as_float = float(value)
    if not math.isfinite(as_float) or not test(as_float):
        raise ParameterError(f"{owner}.{name} must be {wanted}; got {value!r}")
    return as_float


def check_real(owner: str, name: str, value: Any, rule: str = "positive") -> float:
    """``value`` as a float, or :class:`ParameterError` naming ``owner.name``.

    ``rule`` is ``"positive"``, ``"nonnegative"`` or ``"finite"`` (as in
    :func:`validate_fields`); for function arguments, ``owner`` is the
    function's name.
    """
    return _as_real(owner, name, value, rule)


def check_integer(owner: str, name: str, value: Any, minimum: int) -> int:
    """``value`` as an int ``>= minimum``, or :class:`ParameterError` naming ``owner.name``.

    ``bool`` and non-integral numbers are rejected.
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral) \
            or int(value) < minimum:
        raise ParameterError(f"{owner}.{name} must be an integer >= {minimum}; got {value!r}")
    return int(value)


def validate_fields(instance: Any, rules: Mapping[str, str]) -> None:
    """Validate and normalise the fields of a frozen parameter dataclass.

    Parameters
    ----------
    instance : dataclass instance
        Called from ``__post_init__``; fields are replaced by their ``float``
        value so that equal parameters compare and print equally.
    rules : mapping of str to str
        Field name to rule: ``"positive"``, ``"nonnegative"`` or ``"finite"``.
        A field whose value is ``None`` is accepted only if its rule name is
        prefixed with ``"optional "`` (for example ``"optional positive"``).

    Raises
    ------
    ParameterError
        Naming the dataclass, the field, the value and the valid range.
    """
    owner = type(instance).__name__
    for name, rule in rules.items():
        value = getattr(instance, name)
        if rule.startswith("optional "):
            if value is None:
                continue
            rule = rule[len("optional "):]
        object.__setattr__(instance, name, _as_real(owner, name, value, rule))


@dataclasses.dataclass(frozen=True)
class AVCParameters:
    """Parameters of the 2-DOF AVC model, Figure 4.1 and Table 4.1.

    Parameters
    ----------
    M1 : float
        Mass of the linear motor (LM), kg. Must be > 0.
    M2 : float
        Mass of the linear generator engine (LG) block, kg. Must be > 0.
    k1 : float
        Stiffness between the LM and the ground (the 'forcer' motion), N/m.
    k2 : float
        Coupling stiffness between LM and LG, N/m.
    k3 : float
        Stiffness between the LG and the ground (PRA oscillation), N/m.
    c : float
        Coupling damping rate between LM and LG, N s/m. Must be >= 0.
    F1 : float
        Amplitude of the LM counter-force, N (acts as ``-F1`` on M1, eq. 4.1).
    F2 : float
        Amplitude of the PRA impact force on the LG block, N (eq. 4.2).
    cycle_time : float or None
        Duration of one PRA cycle, s (Figures 3.3-3.5). Optional; > 0.

    Raises
    ------
    ParameterError
        If a field is not a finite real number, a mass or stiffness is not
        > 0, ``c`` is negative, or ``cycle_time`` is given and not > 0.
    """

    M1: float
    M2: float
    k1: float
    k2: float
    k3: float
    c: float
    F1: float
    F2: float
    cycle_time: float | None = None

    _RULES = {
        "M1": "positive",
        "M2": "positive",
        "k1": "positive",
        "k2": "positive",
        "k3": "positive",
        "c": "nonnegative",
        "F1": "finite",
        "F2": "finite",
        "cycle_time": "optional positive",
    }

    def __post_init__(self) -> None:
        validate_fields(self, self._RULES)

    def replace(self, **changes: Any) -> "AVCParameters":
        """Return a validated copy with some fields changed."""
        return dataclasses.replace(self, **changes)

    @property
    def operating_frequency(self) -> float:
        """Engine cycle rate ``2*pi/cycle_time``, rad/s.

        Raises
        ------
        ParameterError
            If ``cycle_time`` is not set.
        """
        if self.cycle_time is None:
            raise ParameterError(
                "AVCParameters.cycle_time is None; the operating frequency "
                "needs a cycle time > 0 s"
            )
        return 2.0 * math.pi / self.cycle_time


class ParameterTable(Mapping):
    """A read-only mapping of case name to parameters.

    An unknown key raises :class:`KeyError` whose message lists the valid
    names. Iteration follows the order of the printed table.
    """

    def __init__(self, name: str, rows: Mapping[str, Any]):
        self._name = name
        self._rows = dict(rows)

    def __getitem__(self, key: str) -> Any:
        try:
            return self._rows[key]
        except (KeyError, TypeError):
            valid = ", ".join(repr(k) for k in self._rows)
            raise KeyError(
                f"unknown case {key!r} in {self._name}; valid names: {valid}"
            ) from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._rows)

    def __len__(self) -> int:
        return len(self._rows)

    def __repr__(self) -> str:
        return f"ParameterTable({self._name!r}, cases={list(self._rows)})"


#: Driven-force cases of section 1.2 / 3.3, in the order of Table 4.1.
CASES: tuple[str, ...] = ("3BM", "5BM", "3BC")

#: Table 4.1 exactly as printed, with the cycle times of Figures 3.3-3.5.
TABLE_4_1 = ParameterTable(
    "Table 4.1",
    {
        "3BM": AVCParameters(
            M1=10.0, M2=25.0, k1=101.17, k2=266.16, k3=165.29, c=3.26,
            F1=75.0, F2=75.0, cycle_time=0.22,
        ),
        "5BM": AVCParameters(
            M1=10.0, M2=25.0, k1=249.82, k2=657.98, k3=408.16, c=5.113,
            F1=87.5, F2=87.5, cycle_time=0.14,
        ),
        "3BC": AVCParameters(
            M1=10.0, M2=25.0, k1=101.17, k2=266.16, k3=165.29, c=3.26,
            F1=212.5, F2=212.5, cycle_time=0.22,
        ),
    },
)


def get_case(case: str | AVCParameters) -> AVCParameters:
    """Return the Table 4.1 row for ``case``, or ``case`` itself if given parameters.

    Raises
    ------
    KeyError
        For an unknown case name (the message lists the valid names).
    ParameterError
        For an argument that is neither a case name nor ``AVCParameters``.
    """
    if isinstance(case, AVCParameters):
        return case
    if isinstance(case, str):
        return TABLE_4_1[case]
    raise ParameterError(
        f"case must be one of {', '.join(map(repr, CASES))} or an "
        f"AVCParameters instance; got {case!r} of type {type(case).__name__}"
    )
