"""Chapter III: where Table 4.1 comes from, what it means, and the air spring.

Three pieces:

**The parameter rule.** Section 4.1.4 says the stiffnesses and the damping
rate of Table 4.1 were "calculated based on the mass ratio, damping ratio and
time for a complete single full cycle" without giving the formula. The rule
that reproduces the printed digits is::

    k1 = 2 r_LM / T^2,   r_LM = LM block / forcer   = 7.1/2.9
    k3 = 2 r_LG / T^2,   r_LG = LG block / PRA      = 4   (PRA/LG block = 1/4)
    k2 = k1 + k3                  ("k1 and k3 in parallel", section 4.1.1)
    c  = 2 zeta sqrt(k2 M2),      zeta = 0.02

with ``T`` the cycle time of Figures 3.3-3.5 (0.22 s for 3BM and 3BC, 0.14 s
for 5BM). ``2 m / T^2`` is the constant-acceleration relation
(``x = a T^2/2``, ``F = m a = k x``) with the dimensionless mass ratio
standing in for a mass in kg, so the "stiffnesses" carry no hardware
information: every frequency of the model is a fixed fraction of the
engine's cycle rate ``2 pi / T``. The rule is inferred (the thesis never
states it); :func:`table_4_1_check` shows where the printed values follow
it and where they break it.

**Physical meaning.** :func:`frequency_picture` puts the model's natural
frequencies next to the operating frequency and the modal damping ratios the
damper ``c`` really gives (:func:`lg_avc.modal.modal_damping_ratios`) next to
the assumed 2 %.

**The air spring** (eq. 3.1-3.4) with the geometry of Table A.1:
:class:`AirSpring`, :func:`air_spring_force`, :func:`air_spring_stiffness`.

The ledger reproducers for ``table_4_1.*`` and ``section_3_3.*`` are in
:data:`REPRODUCERS`.
"""

from __future__ import annotations

import dataclasses
import decimal
import math

import numpy as np

from .avc import avc_transfer_matrix, mass_matrix, stiffness_matrix
from .frequency import frequency_response
from .modal import modal_damping_ratios, undamped_modes
from .parameters import (TABLE_4_1, AVCParameters, ParameterError, check_real, get_case,
                         validate_fields)
from .reproduction import Explanation, Reproduction
from .thesis_values import PRINTED_VALUES, PrintedValue

__all__ = [
    "ParameterRule",
    "THESIS_RULE",
    "RuleValues",
    "table_4_1_rule",
    "rule_parameters",
    "printed_resolution",
    "rule_damping_rate",
    "RuleCheck",
    "table_4_1_check",
    "rule_consequences",
    "FrequencyPicture",
    "frequency_picture",
    "normalised_lg_response",
    "locked_frequency",
    "pra_mass",
    "OperatingStroke",
    "THESIS_STROKE",
    "harmonic_impact_force",
    "AirSpring",
    "TABLE_A_1_AIR_SPRING",
    "air_spring_force",
    "air_spring_stiffness",
    "air_spring_secant_stiffness",
    "turnaround_distance",
    "REPRODUCERS",
]

_PARAMETERS = ("k1", "k2", "k3", "c")


# --------------------------------------------------------------------------
# The Table 4.1 rule
# --------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class ParameterRule:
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

    lg_block_over_pra: float = 4.0
    lm_block_over_forcer: float = 7.1 / 2.9
    zeta: float = 0.02
    factor: float = 2.0

    _RULES = {"lg_block_over_pra": "positive", "lm_block_over_forcer": "positive",
              "zeta": "positive", "factor": "positive"}

    def __post_init__(self) -> None:
        validate_fields(self, self._RULES)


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


def _positive(name: str, value) -> float:
    return check_real("methodology", name, value, "positive")


def rule_damping_rate(k2: float, M2: float, zeta: float = 0.02) -> float:
    """The damping part of the rule, ``c = 2 zeta sqrt(k2 M2)``, N s/m.

    ``k2`` in N/m, ``M2`` in kg, ``zeta`` dimensionless (all > 0).
    """
    return 2.0 * _positive("zeta", zeta) * math.sqrt(_positive("k2", k2) * _positive("M2", M2))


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
    T = _positive("cycle_time", cycle_time)
    M2 = _positive("M2", M2)
    if not isinstance(rule, ParameterRule):
        raise ParameterError(f"rule must be a ParameterRule; got {type(rule).__name__}")
    k1 = rule.factor * rule.lm_block_over_forcer / T**2
    k3 = rule.factor * rule.lg_block_over_pra / T**2
    k2 = k1 + k3
    return RuleValues(T, k1, k2, k3, rule_damping_rate(k2, M2, rule.zeta))


def rule_parameters(case: str | AVCParameters, rule: ParameterRule = THESIS_RULE) -> AVCParameters:
    """A Table 4.1 case with ``k1, k2, k3, c`` replaced by the unrounded rule values."""
    p = get_case(case)
    if p.cycle_time is None:
        raise ParameterError("rule_parameters needs AVCParameters.cycle_time > 0 s")
    v = table_4_1_rule(p.cycle_time, p.M2, rule)
    return p.replace(k1=v.k1, k2=v.k2, k3=v.k3, c=v.c)


def printed_resolution(value: float) -> float:
    """Half a unit of the last printed digit of ``value`` (``5.113`` -> ``0.0005``).

    The printed digits are those of ``format(value, "g")`` (six significant
    digits at most, as every printed value of the thesis).
    """
    exponent = decimal.Decimal(format(float(value), "g")).as_tuple().exponent
    return 0.5 * 10.0 ** exponent


@dataclasses.dataclass(frozen=True)
class RuleCheck:
    """One printed Table 4.1 value against the rule.

    Attributes
    ----------
    key : str
        Ledger key (``table_4_1.<case>.<name>``).
    case, name : str
    printed : float
    rule : float
        Unrounded rule value.
    resolution : float
        Half a unit of the last printed digit.
    follows_rule : bool
        ``|printed - rule| <= resolution``.
    rounded_sum : float or None
        For ``k2`` only: printed ``k1`` + printed ``k3`` (the sum taken
        after rounding), which is how the printed 5BM ``k2`` was obtained.
    """

    key: str
    case: str
    name: str
    printed: float
    rule: float
    resolution: float
    follows_rule: bool
    rounded_sum: float | None = None

    @property
    def relative_deviation(self) -> float:
        """``(printed - rule) / rule``."""
        return (self.printed - self.rule) / self.rule

    @property
    def follows_rounded_sum(self) -> bool:
        """For ``k2``: the printed value is printed ``k1`` + printed ``k3`` to the last digit."""
        return self.rounded_sum is not None and abs(self.printed - self.rounded_sum) <= self.resolution


def _printed_row(case: str, values) -> dict[str, PrintedValue]:
    out = {}
    for name in _PARAMETERS:
        key = f"table_4_1.{case.lower()}.{name}"
        matches = [v for v in values if v.key == key]
        if not matches:
            raise KeyError(f"no printed value {key!r}")
        out[name] = matches[0]
    return out


def table_4_1_check(values=PRINTED_VALUES, rule: ParameterRule = THESIS_RULE) -> list[RuleCheck]:
    """Every printed Table 4.1 stiffness and damping rate against the rule.

    Parameters
    ----------
    values : iterable of PrintedValue
        Default: the printed values of :mod:`lg_avc.thesis_values`; pass a
        modified copy to see a changed printed value detected.
    """
    values = tuple(values)
    out = []
    for case, p in TABLE_4_1.items():
        printed = _printed_row(case, values)
        v = table_4_1_rule(p.cycle_time, p.M2, rule)
        for name in _PARAMETERS:
            pv = printed[name]
            res = printed_resolution(pv.value)
            rule_value = getattr(v, name)
            rounded = (printed["k1"].value + printed["k3"].value) if name == "k2" else None
            out.append(RuleCheck(pv.key, case, name, pv.value, rule_value, res,
                                 abs(pv.value - rule_value) <= res, rounded))
    return out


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
        poles = G[1, 1].poles()
        upper = poles[poles.imag > 0]
        out[label] = {
            "poles": upper[np.argsort(upper.imag)],
            "natural_frequencies": undamped_modes(p).frequencies,
            "lg_zero": float(np.max(np.abs(zeros))),
        }
    return out


# --------------------------------------------------------------------------
# Physical meaning: natural frequencies vs the engine's cycle rate
# --------------------------------------------------------------------------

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


def frequency_picture(case: str | AVCParameters, name: str | None = None) -> FrequencyPicture:
    """Natural frequencies vs ``2 pi / T`` and modal damping vs the design value."""
    p = get_case(case)
    label = name if name is not None else (case if isinstance(case, str) else "custom")
    w = undamped_modes(p).frequencies
    w_op = p.operating_frequency
    zeta, coupling = modal_damping_ratios(p)
    return FrequencyPicture(label, w_op, w, w / w_op, w * p.cycle_time, zeta,
                            p.c / (2.0 * math.sqrt(p.k2 * p.M2)), float(coupling))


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


def normalised_lg_response(case: str | AVCParameters, ratio: np.ndarray) -> np.ndarray:
    """Dimensionless LG dynamic compliance ``k3 z22(j omega)`` at ``omega = ratio * 2 pi/T``.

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


# --------------------------------------------------------------------------
# Section 3.3: the impact forces (eq. 3.6)
# --------------------------------------------------------------------------

def pra_mass(M2: float = 25.0, lg_block_over_pra: float = THESIS_RULE.lg_block_over_pra) -> float:
    """PRA mass, kg, if ``M2`` is PRA plus block with block/PRA = ``lg_block_over_pra``.

    ``25 / (1 + 4) = 5 kg``, the "moving mass ~ 5 kg" of Table A.1 (so
    ``M2`` is read as the whole LG: block 20 kg plus PRA 5 kg; likewise
    ``M1 = 10 kg`` is LM block 7.1 kg plus forcer 2.9 kg).
    """
    return _positive("M2", M2) / (1.0 + _positive("lg_block_over_pra", lg_block_over_pra))


@dataclasses.dataclass(frozen=True)
class OperatingStroke:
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

    pra_travel: float = 0.060

    _RULES = {"pra_travel": "positive"}

    def __post_init__(self) -> None:
        validate_fields(self, self._RULES)


#: The stroke reading used in the notebook.
THESIS_STROKE = OperatingStroke()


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


# --------------------------------------------------------------------------
# The air spring, eq. 3.1-3.4, with the geometry of Table A.1
# --------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class AirSpring:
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

    bore: float = 0.076
    stroke: float = 0.069
    compression_ratio: float = 14.0
    trapped_length: float = 0.040
    p_atm: float = 101325.0
    polytropic_index: float = 1.4

    _RULES = {"bore": "positive", "stroke": "positive", "compression_ratio": "positive",
              "trapped_length": "positive", "p_atm": "positive", "polytropic_index": "positive"}

    def __post_init__(self) -> None:
        validate_fields(self, self._RULES)
        if self.compression_ratio <= 1.0:
            raise ParameterError(f"AirSpring.compression_ratio must be > 1; got {self.compression_ratio!r}")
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


def _positions(x, spring: AirSpring) -> np.ndarray:
    if not isinstance(spring, AirSpring):
        raise ParameterError(f"spring must be an AirSpring; got {type(spring).__name__}")
    x = np.asarray(x, dtype=float)
    if not np.all(np.isfinite(x)) or np.any(x < 0) or np.any(x > spring.trapped_length):
        raise ParameterError(
            f"x (distance from TDC, m) must be finite and within 0 .. {spring.trapped_length:g} "
            "(the charge is trapped only between TDC and the exhaust port)")
    return x


def air_spring_force(x, spring: AirSpring = TABLE_A_1_AIR_SPRING) -> np.ndarray:
    """Compression force of eq. 3.2, ``K1 (K2 / (x + l))^n``, N.

    Parameters
    ----------
    x : float or array_like
        Piston distance from TDC, m, between 0 and ``spring.trapped_length``.
    """
    x = _positions(x, spring)
    return spring.K1 * (spring.K2 / (x + spring.crevice_length)) ** spring.polytropic_index


def air_spring_stiffness(x, spring: AirSpring = TABLE_A_1_AIR_SPRING) -> np.ndarray:
    """Linearised (tangent) air-spring stiffness ``-dF/dx = n F / (x + l)``, N/m.

    This is the ``k`` of eq. 3.4 for small motions about ``x`` (with the
    sign of a restoring spring, ``dF = -k dx``).
    """
    x = _positions(x, spring)
    return spring.polytropic_index * air_spring_force(x, spring) / (x + spring.crevice_length)


def air_spring_secant_stiffness(x_inner: float, spring: AirSpring = TABLE_A_1_AIR_SPRING) -> float:
    """Secant stiffness between ``x_inner`` and the port, N/m.

    ``(F(x_inner) - F(trapped_length)) / (trapped_length - x_inner)``: the
    linear spring of eq. 3.4 that gives the same force rise over the
    compression from port closing to ``x_inner``.
    """
    x_inner = float(_positions(x_inner, spring))
    if x_inner >= spring.trapped_length:
        raise ParameterError("x_inner must be < the trapped length (m)")
    rise = air_spring_force(x_inner, spring) - air_spring_force(spring.trapped_length, spring)
    return float(rise / (spring.trapped_length - x_inner))


def turnaround_distance(stroke: OperatingStroke = THESIS_STROKE,
                        spring: AirSpring = TABLE_A_1_AIR_SPRING) -> float:
    """Distance from TDC at which a centred PRA travel turns, m: ``(stroke - travel)/2``."""
    gap = 0.5 * (spring.stroke - stroke.pra_travel)
    if gap < 0:
        raise ParameterError("OperatingStroke.pra_travel must not exceed AirSpring.stroke")
    return gap


# --------------------------------------------------------------------------
# Ledger reproducers
# --------------------------------------------------------------------------

def _table_4_1_reproducer(pv: PrintedValue) -> Reproduction:
    _, case, name = pv.key.split(".")
    case = case.upper()
    p = TABLE_4_1[case]
    v = table_4_1_rule(p.cycle_time, p.M2)
    tol = printed_resolution(pv.value)
    explanations: list[Explanation] = []
    note = ("rule: k1 = 2 (7.1/2.9)/T^2, k3 = 2*4/T^2, k2 = k1 + k3, c = 2 zeta sqrt(k2 M2), "
            f"T = {p.cycle_time:g} s")
    if name == "k2":
        explanations.append(Explanation(
            "k2 = printed k1 + printed k3 (the sum taken after rounding k1 and k3 to the "
            "printed digits)", p.k1 + p.k3))
    if name == "c":
        explanations += [
            Explanation("c = 2 zeta sqrt(k2 M2) with the printed k2", 2 * 0.02 * math.sqrt(p.k2 * p.M2)),
            Explanation("c scaled from the printed 3BM value as 1/T",
                        TABLE_4_1["3BM"].c * TABLE_4_1["3BM"].cycle_time / p.cycle_time),
            Explanation("zeta = 0.02032, the measured value quoted in section 2.8",
                        2 * 0.02032 * math.sqrt(v.k2 * p.M2)),
        ]
    return Reproduction(getattr(v, name), tol, tuple(explanations), note)


def _section_3_3_reproducer(pv: PrintedValue) -> Reproduction:
    case = pv.key.split(".")[1].upper()
    peak = harmonic_impact_force(case)
    return Reproduction(
        peak, printed_resolution(pv.value),
        (Explanation("mean |m_PRA a| over a cycle of the harmonic motion (2/pi of the peak)",
                     2.0 / math.pi * peak),),
        note=("printed value read off measured force profiles (Figures 3.3-3.5, from [3, 13]) "
              "that the thesis does not tabulate; value shown: eq. 3.6 peak for a harmonic PRA "
              "motion, m_PRA = 5 kg, 60 mm travel, at 2 pi/T"),
    )


#: Ledger reproducers (see lg_avc.reproduction).
REPRODUCERS: dict = {
    **{f"table_4_1.{case.lower()}.{name}": _table_4_1_reproducer
       for case in TABLE_4_1 for name in _PARAMETERS},
    **{f"section_3_3.{case.lower()}.impact_force": _section_3_3_reproducer for case in TABLE_4_1},
}
