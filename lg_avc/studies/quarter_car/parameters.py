"""The parameter tables of Chapter V: Tables 5.1-5.3, the constant values of the
controlled elements of [44], the LQR weights A-E of section 5.2.2 and the H2
weights of the [46] stand-in.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from lg_avc.assumptions import H2_WEIGHTS_46, VARIABLE_ELEMENTS_44
from lg_avc.core.parameters import ParameterTable
from lg_avc.core.validation import NONNEGATIVE, POSITIVE, ParameterSet, optional, param

__all__ = ["SmartSuspensionParameters", "TABLE_5_1", "VariableElements",
    "REPRESENTATIVE_ELEMENTS", "LQRSuspensionParameters", "TABLE_5_2", "SuspensionLQRWeights",
    "LQR_WEIGHTS", "TurkayAkcayParameters", "TABLE_5_3", "H2Weights", "DEFAULT_H2_WEIGHTS"]


@dataclasses.dataclass(frozen=True)
class SmartSuspensionParameters(ParameterSet):
    """Quarter car of [44], Table 5.1 (Figures 5.1-5.3).

    Parameters
    ----------
    ms : float
        Sprung mass, kg (> 0).
    mu : float
        Unsprung mass, kg (> 0). Printed as 360 kg, larger than the sprung
        mass; see :func:`body_wheel_modes` for the plausibility check.
    ks : float
        Suspension stiffness, N/m (> 0).
    kt : float
        Tyre stiffness, N/m (> 0).
    bs : float
        Suspension damping rate, N s/m (>= 0).
    bt : float
        Tyre damping rate, N s/m (>= 0).

    Raises
    ------
    ParameterError
        Naming the field, the value and the valid range.
    """

    ms: float = param(POSITIVE)
    mu: float = param(POSITIVE)
    ks: float = param(POSITIVE)
    kt: float = param(POSITIVE)
    bs: float = param(NONNEGATIVE)
    bt: float = param(NONNEGATIVE)




#: Table 5.1 as printed.
TABLE_5_1 = SmartSuspensionParameters(ms=240.0, mu=360.0, ks=16000.0, kt=160000.0,
                                      bs=1000.0, bt=100.0)


@dataclasses.dataclass(frozen=True)
class VariableElements(ParameterSet):
    """Constant values of the controlled elements of [44] (eq. 5.8-5.11).

    The paper varies them in time (``0 < v(t) < v_max`` and so on) with an
    optimal control law that the thesis does not give; frozen at constants
    they are an extra damper ``v`` (semi-active), or an extra damper ``v1``
    and an extra spring ``v2`` (smart) in parallel with ``bs`` and ``ks``.

    Parameters
    ----------
    v : float
        Semi-active variable damping coefficient, N s/m (>= 0).
    v1 : float
        Smart variable damping coefficient, N s/m (>= 0).
    v2 : float
        Smart variable stiffness, N/m (>= 0).
    """

    v: float = param(NONNEGATIVE)
    v1: float = param(NONNEGATIVE)
    v2: float = param(NONNEGATIVE)




#: Representative constants: each controllable element at the middle of a
#: range that at most doubles the passive element it acts beside
#: (``v = v1 = bs``, ``v2 = ks / 2``). A choice, not a printed value.
REPRESENTATIVE_ELEMENTS = VariableElements(**VARIABLE_ELEMENTS_44.value)


@dataclasses.dataclass(frozen=True)
class LQRSuspensionParameters(ParameterSet):
    """Quarter car of [45], Table 5.2 (Figure 5.9).

    Parameters
    ----------
    ms : float
        Sprung mass, kg (> 0).
    mu : float
        Unsprung mass, kg (> 0).
    ks : float
        Suspension stiffness, N/m (> 0); printed 19.96 kN/m.
    kt : float
        Tyre stiffness, N/m (> 0); printed 175.5 kN/m.
    cst : float
        Suspension damping rate, N s/m (>= 0); printed 1.29 kN s/m.
    mt : float or None
        Printed ``m_t = 730 kg`` ("total car mass" in section 5.2.2). It does
        not appear in eq. 5.13-5.17 and is not used by the model; kept so the
        table is complete. Optional, > 0.
    """

    ms: float = param(POSITIVE)
    mu: float = param(POSITIVE)
    ks: float = param(POSITIVE)
    kt: float = param(POSITIVE)
    cst: float = param(NONNEGATIVE)
    mt: float | None = param(optional(POSITIVE), None)




#: Table 5.2 as printed (kN converted to N).
TABLE_5_2 = LQRSuspensionParameters(ms=234.0, mu=40.0, ks=19960.0, kt=175500.0,
                                    cst=1290.0, mt=730.0)


@dataclasses.dataclass(frozen=True)
class SuspensionLQRWeights(ParameterSet):
    """Diagonal LQR weights of section 5.2.2, ``Q = diag(q1..q4)``, ``R = [r]``.

    The weights act on the states ``(Zs', Zs, Zu', Zu)`` of eq. 5.17 (SI
    units, ``r`` per N^2).

    Raises
    ------
    ParameterError
        If a ``q`` is negative or ``r`` is not > 0.
    """

    q1: float = param(NONNEGATIVE)
    q2: float = param(NONNEGATIVE)
    q3: float = param(NONNEGATIVE)
    q4: float = param(NONNEGATIVE)
    r: float = param(POSITIVE)

    @property
    def Q(self) -> np.ndarray:
        """State weight, 4x4 diagonal."""
        return np.diag([self.q1, self.q2, self.q3, self.q4])

    @property
    def R(self) -> np.ndarray:
        """Control weight, 1x1."""
        return np.array([[self.r]])


#: LQR A-E of section 5.2.2 as printed.
LQR_WEIGHTS = ParameterTable("Section 5.2.2", {
    "A": SuspensionLQRWeights(1e8, 100.0, 100.0, 1e8, 1.0),
    "B": SuspensionLQRWeights(1e8, 100.0, 100.0, 100.0, 10.0),
    "C": SuspensionLQRWeights(1e9, 100.0, 100.0, 1e8, 1.0),
    "D": SuspensionLQRWeights(1e6, 100.0, 1e4, 2e8, 0.1),
    "E": SuspensionLQRWeights(100.0, 100.0, 1e4, 2e9, 0.1),
})


@dataclasses.dataclass(frozen=True)
class TurkayAkcayParameters(ParameterSet):
    """Quarter car of [46], Table 5.3 (Figure 5.15).

    Parameters
    ----------
    ms : float
        Sprung mass, kg (> 0). Table 5.3 labels the 240 kg entry ``m_t``;
        the text and eq. 5.18 call it ``m_s``.
    mu : float
        Unsprung mass, kg (> 0).
    ks : float
        Suspension stiffness, N/m (> 0).
    kt : float
        Tyre stiffness, N/m (> 0).
    cs : float
        Suspension damping rate, N s/m (>= 0).
    ct : float
        Tyre damping rate, N s/m (>= 0). The text says the table holds the
        values "except c_t", yet prints 980 N s/m; the paper's Figure 4
        (thesis Figure 5.16) is "without tire damping", ``ct = 0``.
    """

    ms: float = param(POSITIVE)
    mu: float = param(POSITIVE)
    ks: float = param(POSITIVE)
    kt: float = param(POSITIVE)
    cs: float = param(NONNEGATIVE)
    ct: float = param(NONNEGATIVE)




#: Table 5.3 as printed.
TABLE_5_3 = TurkayAkcayParameters(ms=240.0, mu=36.0, ks=16000.0, kt=160000.0,
                                  cs=980.0, ct=980.0)


@dataclasses.dataclass(frozen=True)
class H2Weights(ParameterSet):
    """Weights of the H2 (LQR) stand-in for the active designs of [46].

    Cost ``J = E[zs''^2 + rho_travel (zs - zu)^2 + rho_tyre (zu - w)^2]``
    for white road velocity ``w'`` (the classical quarter-car H2 problem;
    the acceleration term carries the force through ``D``, so no separate
    control weight is needed).

    Parameters
    ----------
    rho_travel : float
        Weight on suspension travel, 1/s^4 (>= 0).
    rho_tyre : float
        Weight on tyre deflection, 1/s^4 (>= 0).
    """

    rho_travel: float = param(NONNEGATIVE)
    rho_tyre: float = param(NONNEGATIVE)




#: Weights that make each term of the cost comparable for the passive car of
#: Table 5.3 (peak acceleration ~20 (m/s^2)/(m/s), travel ~0.3 s, tyre
#: deflection ~0.03 s). A choice; the paper's weights are not printed.
DEFAULT_H2_WEIGHTS = H2Weights(**H2_WEIGHTS_46.value)

