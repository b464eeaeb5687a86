"""The parameters of the 2-DOF AVC model: :class:`AVCParameters`, Table 4.1
(:data:`TABLE_4_1`, cycle times from Figures 3.3-3.5) and the case rules.
"""

from __future__ import annotations

import dataclasses
import math
import numpy as np
from collections.abc import Iterator, Mapping
from typing import Any

from lg_avc.core.validation import FINITE, NONNEGATIVE, POSITIVE, ParameterError, ParameterSet, Rule, checked, choice, optional, param

__all__ = ["AVCParameters", "CASES", "TABLE_4_1", "get_case", "CASE_RULE", "OPERATING_CASE_RULE"]

# Largest ratio of the moduli of the model's poles: beyond it the eigenvalues lose about
# eps * spread**2 of relative accuracy and the slow poles drown in the rounding of the fast.
_SPREAD_LIMIT = 1e6


@dataclasses.dataclass(frozen=True)
class AVCParameters(ParameterSet):
    """Parameters of the 2-DOF AVC model, Figure 4.1 and Table 4.1.

    Parameters
    ----------
    M1, M2 : float
        Masses of the linear motor (LM) and of the linear generator engine (LG) block, kg.
    k1, k2, k3 : float
        Stiffnesses LM-ground, LM-LG and LG-ground, N/m.
    c : float
        Damping rate between LM and LG, N s/m.
    F1, F2 : float
        Amplitudes of the LM counter-force (acting as ``-F1``, eq. 4.1) and of the PRA
        impact force on the LG (eq. 4.2), N.
    cycle_time : float or None
        Duration of one PRA cycle, s (Figures 3.3-3.5).
    c3 : float
        Damping of the engine mount, parallel to ``k3``, N s/m (not in the thesis: 0).

    Raises
    ------
    ParameterError
        For a value outside its range, or poles whose moduli span more than 1e6.
    """

    M1: float = param(POSITIVE)
    M2: float = param(POSITIVE)
    k1: float = param(POSITIVE)
    k2: float = param(POSITIVE)
    k3: float = param(POSITIVE)
    c: float = param(NONNEGATIVE)
    F1: float = param(FINITE)
    F2: float = param(FINITE)
    cycle_time: float | None = param(optional(POSITIVE), None)
    c3: float = param(NONNEGATIVE, 0.0)

    def _check(self) -> None:
        # det(M s^2 + C s + K), eq. 4.8 derived: its roots are the poles of the model.
        M1, M2, k1, k2, k3, c, c3 = (self.M1, self.M2, self.k1, self.k2, self.k3, self.c,
                                     self.c3)
        moduli = np.abs(np.roots([M1 * M2, M1 * (c + c3) + M2 * c,
                                  M1 * (k2 + k3) + M2 * (k1 + k2) + c * c3,
                                  c * (k1 + k3) + c3 * (k1 + k2), k1 * k2 + k1 * k3 + k2 * k3]))
        spread = moduli.max() / moduli.min() if moduli.min() > 0 else math.inf
        if not spread <= _SPREAD_LIMIT:
            raise ParameterError(
                f"AVCParameters.(M1, M2, k1, k2, k3, c, c3) must be a set whose poles' moduli span "
                f"at most a factor {_SPREAD_LIMIT:g} (double precision resolves them only so "
                f"far); got a span of {spread:.3g}")

    @property
    def operating_frequency(self) -> float:
        """Engine cycle rate ``2 pi / cycle_time``, rad/s (``ParameterError`` without a cycle time)."""
        if self.cycle_time is None:
            raise ParameterError("AVCParameters.cycle_time is None; the operating frequency "
                                 "needs a cycle time > 0 s")
        return 2.0 * math.pi / self.cycle_time


class _ParameterTable(Mapping):
    """A read-only mapping of case name to parameters, in the order of the printed table;
    an unknown key raises :class:`KeyError` listing the valid names."""

    def __init__(self, name: str, rows: Mapping[str, Any]):
        self._name, self._rows = name, dict(rows)

    def __getitem__(self, key: str) -> Any:
        try:
            return self._rows[key]
        except (KeyError, TypeError):
            valid = ", ".join(repr(k) for k in self._rows)
            raise KeyError(f"unknown case {key!r} in {self._name}; valid names: {valid}") from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._rows)

    def __len__(self) -> int:
        return len(self._rows)

    def __repr__(self) -> str:
        return f"ParameterTable({self._name!r}, cases={list(self._rows)})"


#: Driven-force cases of section 1.2 / 3.3, in the order of Table 4.1.
CASES: tuple[str, ...] = ("3BM", "5BM", "3BC")

#: Table 4.1 exactly as printed, with the cycle times of Figures 3.3-3.5.
TABLE_4_1 = _ParameterTable(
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

_CASE_NAME = choice(tuple(TABLE_4_1))


def _case(value: Any) -> AVCParameters:
    if isinstance(value, AVCParameters):
        return value
    if isinstance(value, str):
        return TABLE_4_1[_CASE_NAME.test(value)]
    raise TypeError


#: A Table 4.1 case name or an :class:`AVCParameters` (the argument arrives as the parameters).
CASE_RULE = Rule("a Table 4.1 case name ('3BM', '5BM', '3BC') or an AVCParameters", _case)


def _operating(value: Any) -> AVCParameters:
    p = CASE_RULE.test(value)
    if p.cycle_time is None:
        raise ValueError
    return p


#: A case whose ``cycle_time`` is set (the cycle rate ``2 pi / T`` is needed).
OPERATING_CASE_RULE = Rule("a Table 4.1 case name ('3BM', '5BM', '3BC') or an AVCParameters "
                           "with a cycle_time", _operating)


@checked(case=CASE_RULE)
def get_case(case: str | AVCParameters) -> AVCParameters:
    """The Table 4.1 row named ``case``, or ``case`` itself if it is an :class:`AVCParameters`
    (``ParameterError`` naming the valid cases otherwise)."""
    return case
