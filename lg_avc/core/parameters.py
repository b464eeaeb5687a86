"""The parameters of the 2-DOF AVC model: :class:`AVCParameters`, Table 4.1
(:data:`TABLE_4_1`) and read-only case tables (:class:`ParameterTable`).

The model has eight physical parameters (Table 4.1) and, for the operating
point, the cycle time of the piston-rod assembly (PRA) read off
Figures 3.3-3.5.
"""

from __future__ import annotations

import dataclasses
import math
import numpy as np
from collections.abc import Iterator, Mapping
from typing import Any

from lg_avc.core.validation import FINITE, NONNEGATIVE, POSITIVE, ParameterError, ParameterSet, Rule, checked, entry, mapping, optional, param, text

__all__ = ["AVCParameters", "SPREAD_LIMIT", "ParameterTable", "CASES", "TABLE_4_1", "get_case", "CASE_RULE", "OPERATING_CASE_RULE"]


@dataclasses.dataclass(frozen=True)
class AVCParameters(ParameterSet):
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
    c3 : float
        Damping rate of the engine mount, between the LG and the base, in
        parallel with ``k3``, N s/m (>= 0). Not in the thesis: the default 0
        is the thesis's model (eq. 4.5, A.1) exactly; a positive value adds
        ``c3`` to ``C[1, 1]`` and ``c3 z2'`` to the force on the base.

    Raises
    ------
    ParameterError
        If a field is not a finite real number, a mass or stiffness is not
        > 0, ``c`` or ``c3`` is negative, ``cycle_time`` is given and not > 0, a
        non-zero value lies outside 1e-100..1e100 in magnitude (every
        :class:`ParameterSet`), or the poles span more than the limit below.

    Notes
    -----
    *Limits of the model in double precision.* The moduli of the four poles
    (the time scales of the model) must span at most a factor
    :data:`SPREAD_LIMIT` (``1e6``). The eigenvalues of the state matrix then
    have a relative error below about ``1e-6`` (in a test against 60-digit
    roots of the characteristic polynomial the error grows like
    ``eps * spread**2``); beyond it the slow poles drown in the rounding of
    the fast ones, down to spurious zero poles. A mass a million times the
    other, or a damper so stiff that a mode is overdamped by the same factor,
    is refused; a vanishing coupling (``k2 -> 0``, ``c = 0``) is not, since
    it leaves the time scales alike.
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
        # det(M s^2 + C s + K) (eq. 4.8, derived): its roots are the poles of the model.
        M1, M2, k1, k2, k3, c, c3 = (self.M1, self.M2, self.k1, self.k2, self.k3, self.c,
                                     self.c3)
        moduli = np.abs(np.roots([M1 * M2, M1 * (c + c3) + M2 * c,
                                  M1 * (k2 + k3) + M2 * (k1 + k2) + c * c3,
                                  c * (k1 + k3) + c3 * (k1 + k2), k1 * k2 + k1 * k3 + k2 * k3]))
        spread = moduli.max() / moduli.min() if moduli.min() > 0 else math.inf
        if not spread <= SPREAD_LIMIT:
            raise ParameterError(
                f"AVCParameters.(M1, M2, k1, k2, k3, c, c3) must be a set whose poles' moduli span "
                f"at most a factor {SPREAD_LIMIT:g} (double precision resolves them only so "
                f"far); got a span of {spread:.3g}")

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


#: Largest ratio of the moduli of the poles of :class:`AVCParameters` (see its Notes).
SPREAD_LIMIT = 1e6


@checked(name=text(), rows=mapping(keys=text()))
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


#: The argument rule of every function taking a case: a Table 4.1 case name or an
#: :class:`AVCParameters` (``@checked(p=CASE_RULE)``); the argument arrives as the parameters.
CASE_RULE = entry(TABLE_4_1, AVCParameters,
                  "a Table 4.1 case name ('3BM', '5BM', '3BC') or an AVCParameters")


def _operating(value: Any) -> AVCParameters:
    p = CASE_RULE.test(value)
    if p.cycle_time is None:
        raise ValueError
    return p


#: A case at the engine's operating point: a Table 4.1 case name, or an :class:`AVCParameters`
#: whose ``cycle_time`` is set (the cycle rate ``2 pi / T`` is needed).
OPERATING_CASE_RULE = Rule("a Table 4.1 case name ('3BM', '5BM', '3BC') or an AVCParameters "
                           "with a cycle_time", _operating)


@checked(case=CASE_RULE)
def get_case(case: str | AVCParameters) -> AVCParameters:
    """Return the Table 4.1 row for ``case``, or ``case`` itself if given parameters.

    Raises
    ------
    ParameterError
        For an unknown case name or an argument that is neither a case name
        nor ``AVCParameters`` (the message lists the valid names).
    """
    return case
