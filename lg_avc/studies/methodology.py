"""Where Table 4.1 comes from: the parameter rule of section 4.1.4.

Section 4.1.4 says the stiffnesses and the damping rate of Table 4.1 were
"calculated based on the mass ratio, damping ratio and time for a complete
single full cycle" without giving the formula. The rule that reproduces the
printed digits is::

    k1 = 2 r_LM / T^2,   r_LM = LM block / forcer   = 7.1/2.9
    k3 = 2 r_LG / T^2,   r_LG = LG block / PRA      = 4   (PRA/LG block = 1/4)
    k2 = k1 + k3                  ("k1 and k3 in parallel", section 4.1.1)
    c  = 2 zeta sqrt(k2 M2),      zeta = 0.02

with ``T`` the cycle time of Figures 3.3-3.5. ``2 m / T^2`` is the
constant-acceleration relation (``x = a T^2/2``, ``F = m a = k x``) with the
dimensionless mass ratio standing in for a mass in kg, so the "stiffnesses"
carry no hardware information: every frequency of the model is a fixed
fraction of the engine's cycle rate ``2 pi / T``. The rule is inferred (the
thesis never states it).

Section 3.3: the PRA mass, the stroke reading and the inertia force of eq. 3.6
for a harmonic PRA motion at the cycle rate.

The model's frequencies and damping against the engine's cycle rate.

With every stiffness proportional to ``1/T^2`` and ``c`` to ``1/T``, each
natural frequency is a fixed fraction of the cycle rate ``2 pi / T``:
:func:`frequency_picture` puts them side by side with the modal damping the
damper really gives; :func:`cycle_rate_response` is the LG response on a
frequency axis scaled by the cycle rate, at given ratios or
(:func:`resolved_cycle_rate_response`) on a resolving grid with its exact peaks.

The air spring of eq. 3.1-3.4 with the engine geometry of Table A.1: force,
tangent and secant stiffness, and where a centred PRA travel turns.
"""

from __future__ import annotations

import dataclasses
import math
import numpy as np

from lg_avc.assumptions import DAMPING_RATIO, MASS_SPLIT, POLYTROPIC_INDEX, PRA_TRAVEL, TABLE_4_1_RULE, TRAPPED_LENGTH, TRAPPED_PRESSURE
from lg_avc.core.avc import avc_transfer_matrix, mass_matrix, stiffness_matrix
from lg_avc.core.frequency import frequency_response
from lg_avc.core.modal import modal_damping_ratios, undamped_modes
from lg_avc.core.parameters import AVCParameters, CASE_RULE, OPERATING_CASE_RULE, get_case
from lg_avc.core.resolved import ResolvedResponse, oscillatory_roots, resolved_response
from lg_avc.core.validation import FINITE, POSITIVE, ParameterError, ParameterSet, array, checked, instance, optional, param, real, reject, text, unchanged

__all__ = ["ParameterRule", "THESIS_RULE", "RuleValues", "rule_damping_rate", "table_4_1_rule", "rule_parameters", "rule_consequences", "RULE_FIELDS", "pra_mass", "OperatingStroke", "THESIS_STROKE", "harmonic_impact_force", "FrequencyPicture", "frequency_picture", "locked_frequency", "cycle_rate_response", "resolved_cycle_rate_response", "AirSpring", "TABLE_A_1_AIR_SPRING", "air_spring_force", "air_spring_stiffness", "air_spring_secant_stiffness", "air_spring_work", "turnaround_distance"]


RULE_FIELDS = ("k1", "k2", "k3", "c")


@dataclasses.dataclass(frozen=True)
class ParameterRule(ParameterSet):
    """Inputs of the Table 4.1 rule (section 4.1.4).

    Parameters
    ----------
    lg_block_over_pra : float
        LG engine block mass over PRA mass, 1 ("PRA/LG engine block = 1/4").
    lm_block_over_forcer : float
        LM block mass over forcer mass, 1 ("'forcer'/LM block = 2.9/7.1").
    zeta : float
        Damping ratio, 1 (2 %, section 2.8).
    factor : float
        The 2 of ``k = 2 r / T^2`` (constant acceleration, ``x = a T^2/2``).

    Raises
    ------
    ParameterError
        If a field is not a finite real number > 0.
    """

    lg_block_over_pra: float = param(POSITIVE, MASS_SPLIT["lg_block_over_pra"])
    lm_block_over_forcer: float = param(POSITIVE, MASS_SPLIT["lm_block_over_forcer"])
    zeta: float = param(POSITIVE, DAMPING_RATIO.value)
    factor: float = param(POSITIVE, TABLE_4_1_RULE.value)




#: The rule with the thesis's ratios and zeta.
THESIS_RULE = ParameterRule()


@dataclasses.dataclass(frozen=True)
class RuleValues:
    """Stiffnesses (N/m, numerically) and damping rate (N s/m) from the rule."""

    cycle_time: float
    k1: float
    k2: float
    k3: float
    c: float


@checked(k2=POSITIVE, M2=POSITIVE, zeta=POSITIVE)
def rule_damping_rate(k2: float, M2: float, zeta: float = DAMPING_RATIO.value) -> float:
    """The damping part of the rule, ``c = 2 zeta sqrt(k2 M2)``, N s/m.

    ``k2`` in N/m, ``M2`` in kg, ``zeta`` dimensionless (all > 0).
    """
    owner = "rule_damping_rate"
    return 2.0 * POSITIVE(owner, "zeta", zeta) * math.sqrt(POSITIVE(owner, "k2", k2)
                                                  * POSITIVE(owner, "M2", M2))


@checked(cycle_time=POSITIVE, M2=POSITIVE, rule=instance(ParameterRule))
def table_4_1_rule(cycle_time: float, M2: float = 25.0,
                   rule: ParameterRule = THESIS_RULE) -> RuleValues:
    """Table 4.1's ``k1, k2, k3, c`` for a cycle time (the rule of the module docstring).

    Parameters
    ----------
    cycle_time : float
        Duration of one PRA cycle ``T``, s (> 0).
    M2 : float
        LG mass, kg (> 0), in ``c = 2 zeta sqrt(k2 M2)``.
    rule : ParameterRule

    Returns
    -------
    RuleValues
        Unrounded values.

    Raises
    ------
    ParameterError
        For a cycle time or mass that is not a finite number > 0.
    """
    T = POSITIVE("table_4_1_rule", "cycle_time", cycle_time)
    M2 = POSITIVE("table_4_1_rule", "M2", M2)
    if not isinstance(rule, ParameterRule):
        raise ParameterError(f"rule must be a ParameterRule; got {type(rule).__name__}")
    k1 = rule.factor * rule.lm_block_over_forcer / T**2
    k3 = rule.factor * rule.lg_block_over_pra / T**2
    k2 = k1 + k3
    return RuleValues(T, k1, k2, k3, rule_damping_rate(k2, M2, rule.zeta))


@checked(case=OPERATING_CASE_RULE, rule=instance(ParameterRule))
def rule_parameters(case: str | AVCParameters, rule: ParameterRule = THESIS_RULE) -> AVCParameters:
    """A Table 4.1 case with ``k1, k2, k3, c`` replaced by the unrounded rule values."""
    p = get_case(case)
    if p.cycle_time is None:
        raise ParameterError("rule_parameters needs AVCParameters.cycle_time > 0 s")
    v = table_4_1_rule(p.cycle_time, p.M2, rule)
    return p.replace(k1=v.k1, k2=v.k2, k3=v.k3, c=v.c)


@checked(case=OPERATING_CASE_RULE)
def rule_consequences(case: str) -> dict[str, dict[str, np.ndarray]]:
    """What the printed values that break the rule change in the model.

    Returns
    -------
    dict
        ``{"printed": {...}, "rule": {...}}``, each with ``poles`` (the
        upper-half-plane pole of each mode, lowest frequency first, 1/s), ``natural_frequencies`` (rad/s), ``lg_zero``
        (``|zero|`` of ``z22``, the undamped anti-resonance ``sqrt((k1 + k2)/M1)``, rad/s).
    """
    out = {}
    for label, p in (("printed", get_case(case)), ("rule", rule_parameters(case))):
        G = avc_transfer_matrix(p, "newton")
        zeros = G[1, 1].zeros()
        out[label] = {
            "poles": oscillatory_roots(G[1, 1].poles()),
            "natural_frequencies": undamped_modes(p).frequencies,
            "lg_zero": float(np.max(np.abs(zeros))),
        }
    return out


@checked(M2=POSITIVE, lg_block_over_pra=POSITIVE)
def pra_mass(M2: float = 25.0, lg_block_over_pra: float = THESIS_RULE.lg_block_over_pra) -> float:
    """PRA mass, kg, if ``M2`` is PRA plus block with block/PRA = ``lg_block_over_pra``.

    ``25 / (1 + 4) = 5 kg``, the "moving mass ~ 5 kg" of Table A.1 (so
    ``M2`` is read as the whole LG: block 20 kg plus PRA 5 kg; likewise
    ``M1 = 10 kg`` is LM block 7.1 kg plus forcer 2.9 kg).
    """
    return POSITIVE("pra_mass", "M2", M2) / (1.0 + POSITIVE("pra_mass", "lg_block_over_pra",
                                                            lg_block_over_pra))


@dataclasses.dataclass(frozen=True)
class OperatingStroke(ParameterSet):
    """The PRA motion assumed for eq. 3.6.

    Parameters
    ----------
    pra_travel : float
        Distance between the PRA's turning points, m. Section 3.3 quotes a
        "120 mm stroke"; Chapter VI quotes 138 mm for full combustion, which
        is twice the 69 mm stroke of Table A.1 (whose 626 cc are two
        cylinders of 76 mm bore and 69 mm stroke). Read the same way, the
        120 mm are 2 x 60 mm: the PRA travels 60 mm (the default).

    Raises
    ------
    ParameterError
        If ``pra_travel`` is not a finite number > 0.
    """

    pra_travel: float = param(POSITIVE, PRA_TRAVEL.value)




#: The stroke reading used in the notebook.
THESIS_STROKE = OperatingStroke()


@checked(case=OPERATING_CASE_RULE, stroke=instance(OperatingStroke), rule=instance(ParameterRule))
def harmonic_impact_force(case: str | AVCParameters, stroke: OperatingStroke = THESIS_STROKE,
                          rule: ParameterRule = THESIS_RULE) -> float:
    """Peak PRA inertia force of eq. 3.6, N, for a harmonic motion.

    ``m_PRA * (travel/2) * (2 pi/T)^2`` with ``m_PRA`` from :func:`pra_mass`:
    what eq. 3.6 gives if the PRA moved sinusoidally at the cycle rate. The
    printed impact forces of section 3.3 are read off measured force
    profiles (Figures 3.3-3.5, from [3, 13]) which the thesis does not
    tabulate, so this is the only check available.
    """
    p = get_case(case)
    m = pra_mass(p.M2, rule.lg_block_over_pra)
    return m * 0.5 * stroke.pra_travel * p.operating_frequency**2


@dataclasses.dataclass(frozen=True)
class FrequencyPicture:
    """The model's frequencies and damping against the engine's operating point.

    Attributes
    ----------
    case : str
    operating_frequency : float
        ``2 pi / T``, rad/s.
    natural_frequencies : ndarray, shape (2,)
        Undamped natural frequencies, rad/s.
    ratios : ndarray, shape (2,)
        ``natural_frequencies / operating_frequency``.
    natural_times_cycle : ndarray, shape (2,)
        ``omega_i T`` (1): the same for every case if the rule holds.
    modal_zeta : ndarray, shape (2,)
        Damping ratio the damper ``c`` gives each undamped mode.
    design_zeta : float
        ``c / (2 sqrt(k2 M2))``: the ratio ``c`` was designed for.
    coupling : float
        Off-diagonal term of ``Phi^T C Phi``, 1/s.
    """

    case: str
    operating_frequency: float
    natural_frequencies: np.ndarray
    ratios: np.ndarray
    natural_times_cycle: np.ndarray
    modal_zeta: np.ndarray
    design_zeta: float
    coupling: float


@checked(case=unchanged(OPERATING_CASE_RULE), name=optional(text()))
def frequency_picture(case: str | AVCParameters, name: str | None = None) -> FrequencyPicture:
    """Natural frequencies vs ``2 pi / T`` and modal damping vs the design value."""
    p = get_case(case)
    label = name if name is not None else (case if isinstance(case, str) else "custom")
    w = undamped_modes(p).frequencies
    w_op = p.operating_frequency
    zeta, coupling = modal_damping_ratios(p)
    return FrequencyPicture(label, w_op, w, w / w_op, w * p.cycle_time, zeta,
                            p.c / (2.0 * math.sqrt(p.k2 * p.M2)), float(coupling))


@checked(case=CASE_RULE)
def locked_frequency(case: str | AVCParameters) -> float:
    """Frequency of the two masses moving together, ``sqrt((k1 + k3)/(M1 + M2))``, rad/s.

    The Rayleigh quotient of ``u = (1, 1)``: the only motion in which ``k1``
    and ``k3`` act "in parallel" (section 4.1.1); ``k2`` and ``c`` do not
    enter it. The in-phase mode is close to it, which is why the damper
    barely damps that mode.
    """
    p = get_case(case)
    u = np.ones(2)
    return float(np.sqrt(u @ stiffness_matrix(p) @ u / (u @ mass_matrix(p) @ u)))


@checked(case=OPERATING_CASE_RULE, ratio=array(ndim=1, gt=0))
def cycle_rate_response(case: str | AVCParameters, ratio: np.ndarray) -> np.ndarray:
    """Normalised LG response ``k3 z22(j omega)`` at ``omega = ratio * 2 pi/T`` (1).

    ``z22`` per newton times ``k3``: the LG displacement over ``F2/k3``, the
    static deflection of the LG alone on its spring (a pure number; 1 at
    ``omega = 0`` before AVC).

    With every stiffness proportional to ``1/T^2`` and ``c`` to ``1/T``, this
    curve is the same for every cycle time: a printed value that breaks the
    rule shows as a difference between the cases.
    """
    p = get_case(case)
    ratio = np.asarray(ratio, dtype=float)
    if ratio.ndim != 1 or not np.all(np.isfinite(ratio)) or np.any(ratio <= 0):
        raise ParameterError("ratio must be a 1-D array of finite values > 0 (omega / (2 pi/T))")
    H = frequency_response(avc_transfer_matrix(p, "newton"), ratio * p.operating_frequency,
                           "z2", "F2")
    return p.k3 * H



@checked(case=OPERATING_CASE_RULE, ratio_min=POSITIVE, ratio_max=POSITIVE)
def resolved_cycle_rate_response(case: str | AVCParameters, ratio_min: float,
                                 ratio_max: float) -> ResolvedResponse:
    """:func:`cycle_rate_response` on a resolving grid, with its exact peaks and dips.

    The frequency of the result is the ratio ``omega / (2 pi / T)`` (unit "1")
    and its response ``k3 z22``.
    """
    if not ratio_max > ratio_min:
        reject("resolved_cycle_rate_response", "ratio_max", f"a finite real number > ratio_min = "
               f"{ratio_min:g}", ratio_max)
    p = case
    w_op = p.operating_frequency
    r = resolved_response(avc_transfer_matrix(p, "newton"), ratio_min * w_op, ratio_max * w_op,
                          "z2", "F2")
    return r.scaled(1.0 / w_op, p.k3, "1")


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
