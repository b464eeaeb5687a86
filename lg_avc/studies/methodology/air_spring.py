"""The air spring of eq. 3.1-3.4 with the engine geometry of Table A.1: force,
tangent and secant stiffness, and where a centred PRA travel turns.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from lg_avc.assumptions import POLYTROPIC_INDEX, TRAPPED_LENGTH, TRAPPED_PRESSURE
from lg_avc.core.validation import (
    FINITE,
    POSITIVE,
    ParameterError,
    ParameterSet,
    array,
    checked,
    instance,
    param,
    real,
    reject,
)
from lg_avc.studies.methodology.impact import THESIS_STROKE, OperatingStroke

__all__ = ["AirSpring", "TABLE_A_1_AIR_SPRING", "air_spring_force", "air_spring_stiffness",
    "air_spring_secant_stiffness", "air_spring_work", "turnaround_distance"]


@dataclasses.dataclass(frozen=True)
class AirSpring(ParameterSet):
    """Air spring of one cylinder (eq. 3.1-3.3) with the geometry of Table A.1.

    Parameters
    ----------
    bore : float
        Cylinder bore, m (Table A.1: 76 mm).
    stroke : float
        Maximum stroke, m (Table A.1: 69 mm).
    compression_ratio : float
        Maximum (geometric) compression ratio, 1 (Table A.1: 14); must be > 1.
        It fixes the equivalent crevice length ``l = stroke / (CR - 1)`` of
        eq. 3.2 (clearance volume over bore area).
    trapped_length : float
        Distance from TDC at which the exhaust port closes and the charge is
        trapped, m. Not printed as such: Table A.1 gives the exhaust port as
        5.5-34.5 mm "from origin"; both ports end at 34.5 mm = half the
        stroke, so the origin is read as mid-stroke and the port's top edge
        lies 34.5 + 5.5 = 40 mm from TDC (the default).
    p_atm : float
        Pressure of the trapped charge, Pa (eq. 3.1: atmospheric, 101325).
    polytropic_index : float
        The exponent ``k`` of eq. 3.1 ("adiabatic constant"), 1 (1.4, air).

    Raises
    ------
    ParameterError
        If a field is not finite and > 0, the compression ratio is not > 1,
        or the trapped length exceeds the stroke.
    """

    bore: float = param(POSITIVE, 0.076)
    stroke: float = param(POSITIVE, 0.069)
    compression_ratio: float = param(real(gt=1), 14.0)
    trapped_length: float = param(POSITIVE, TRAPPED_LENGTH.value)
    p_atm: float = param(POSITIVE, TRAPPED_PRESSURE.value)
    polytropic_index: float = param(POSITIVE, POLYTROPIC_INDEX.value)

    def _check(self) -> None:
        if self.trapped_length > self.stroke:
            raise ParameterError(f"AirSpring.trapped_length must be <= stroke ({self.stroke!r} m); "
                                 f"got {self.trapped_length!r}")

    @property
    def area(self) -> float:
        """Piston area ``A = pi bore^2 / 4``, m^2."""
        return math.pi * self.bore**2 / 4.0

    @property
    def crevice_length(self) -> float:
        """Equivalent crevice length ``l = stroke / (CR - 1)`` of eq. 3.2, m."""
        return self.stroke / (self.compression_ratio - 1.0)

    @property
    def K1(self) -> float:
        """``K1 = p_atm A`` of eq. 3.2, N."""
        return self.p_atm * self.area

    @property
    def K2(self) -> float:
        """``K2 = V_trapped / A = trapped_length + l`` of eq. 3.2, m."""
        return self.trapped_length + self.crevice_length

    @property
    def trapped_compression_ratio(self) -> float:
        """``(trapped_length + l) / l``, 1."""
        return self.K2 / self.crevice_length


#: Table A.1 geometry with the choices stated in :class:`AirSpring`.
TABLE_A_1_AIR_SPRING = AirSpring()


def _positions(x, spring: AirSpring, owner: str, name: str = "x") -> np.ndarray:
    x = np.asarray(x, dtype=float)
    if np.any(x < 0) or np.any(x > spring.trapped_length):
        reject(owner, name, f"a distance from TDC within 0..{spring.trapped_length:g} m (the "
               "charge is trapped only between TDC and the exhaust port)", x)
    return x


@checked(x=array(), spring=instance(AirSpring))
def air_spring_force(x, spring: AirSpring = TABLE_A_1_AIR_SPRING) -> np.ndarray:
    """Compression force of eq. 3.2, ``K1 (K2 / (x + l))^n``, N.

    Parameters
    ----------
    x : float or array_like
        Piston distance from TDC, m, between 0 and ``spring.trapped_length``.
    """
    x = _positions(x, spring, "air_spring_force")
    return spring.K1 * (spring.K2 / (x + spring.crevice_length)) ** spring.polytropic_index


@checked(x=array(), spring=instance(AirSpring))
def air_spring_stiffness(x, spring: AirSpring = TABLE_A_1_AIR_SPRING) -> np.ndarray:
    """Linearised (tangent) air-spring stiffness ``-dF/dx = n F / (x + l)``, N/m.

    This is the ``k`` of eq. 3.4 for small motions about ``x`` (with the
    sign of a restoring spring, ``dF = -k dx``).
    """
    x = _positions(x, spring, "air_spring_stiffness")
    return spring.polytropic_index * air_spring_force(x, spring) / (x + spring.crevice_length)


@checked(x_inner=FINITE, spring=instance(AirSpring))
def air_spring_secant_stiffness(x_inner: float, spring: AirSpring = TABLE_A_1_AIR_SPRING) -> float:
    """Secant stiffness between ``x_inner`` and the port, N/m.

    ``(F(x_inner) - F(trapped_length)) / (trapped_length - x_inner)``: the
    linear spring of eq. 3.4 that gives the same force rise over the
    compression from port closing to ``x_inner``.
    """
    x_inner = float(_positions(x_inner, spring, "air_spring_secant_stiffness", "x_inner"))
    if x_inner >= spring.trapped_length:
        reject("air_spring_secant_stiffness", "x_inner", f"a distance from TDC < the trapped "
               f"length {spring.trapped_length:g} m", x_inner)
    rise = air_spring_force(x_inner, spring) - air_spring_force(spring.trapped_length, spring)
    return float(rise / (spring.trapped_length - x_inner))


@checked(x_inner=real(ge=0), spring=instance(AirSpring))
def air_spring_work(x_inner: float, spring: AirSpring = TABLE_A_1_AIR_SPRING) -> float:
    """Work of compressing the trapped charge from the port to ``x_inner``, J.

    Eq. 3.2 integrated from ``x_inner`` to the trapped length:
    ``K1 K2^n ((x_inner + l)^(1 - n) - K2^(1 - n)) / (n - 1)``, and
    ``K1 K2 ln(K2 / (x_inner + l))`` for ``n = 1``. When motoring (no combustion) it is
    the kinetic energy the PRA must bring to the port to turn at ``x_inner``.
    """
    x_inner = float(_positions(x_inner, spring, "air_spring_work", "x_inner"))
    n, l, K2 = spring.polytropic_index, spring.crevice_length, spring.K2
    if n == 1.0:
        return float(spring.K1 * K2 * math.log(K2 / (x_inner + l)))
    return float(spring.K1 * K2 ** n * ((x_inner + l) ** (1.0 - n) - K2 ** (1.0 - n)) / (n - 1.0))


@checked(stroke=instance(OperatingStroke), spring=instance(AirSpring))
def turnaround_distance(stroke: OperatingStroke = THESIS_STROKE,
                        spring: AirSpring = TABLE_A_1_AIR_SPRING) -> float:
    """Distance from TDC at which a centred PRA travel turns, m: ``(stroke - travel)/2``."""
    gap = 0.5 * (spring.stroke - stroke.pra_travel)
    if gap < 0:
        reject("turnaround_distance", "stroke", f"an OperatingStroke whose pra_travel does not "
               f"exceed the AirSpring stroke {spring.stroke:g} m", stroke.pra_travel)
    return gap

