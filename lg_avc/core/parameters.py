"""The parameters of the 2-DOF AVC model: :class:`AVCParameters`, Table 4.1
(:data:`TABLE_4_1`) and read-only case tables (:class:`ParameterTable`).

The model has eight physical parameters (Table 4.1) and, for the operating
point, the cycle time of the piston-rod assembly (PRA) read off
Figures 3.3-3.5.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator, Mapping
from typing import Any

from lg_avc.core.validation import (
    FINITE,
    NONNEGATIVE,
    POSITIVE,
    ParameterError,
    ParameterSet,
    optional,
    param,
)

__all__ = ["AVCParameters", "ParameterTable", "CASES", "TABLE_4_1", "get_case"]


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
        > 0, ``c`` or ``c3`` is negative, or ``cycle_time`` is given and not > 0.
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

