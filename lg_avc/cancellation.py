"""Chapter VII and beyond: cancelling the impact force at the engine's cycle rate.

The thesis proposes active vibration cancellation (AVC) with a linear motor (LM)
but never computes a cancellation: its Bode plots and Tables 6.1-6.2 are read
only at the resonances, all below the cycle rate ``omega_0 = 2 pi / T`` of the
piston-rod assembly (PRA), and the counter-force is simply set equal to the
impact force (Table 4.1, ``F1 = F2``). This module
computes what the 2-DOF model of eq. 4.1-4.5 (:func:`lg_avc.avc_state_space`,
inputs in newtons) says at the operating point.

Contents
--------
* The periodic impact force (section 3.3, eq. 3.6): :class:`ImpactProfile`, an
  idealised train of half-sine impacts at the two stroke ends, alternating in
  sign, with its Fourier phasors.
* Steady-state harmonic responses from the transfer matrix, vectorised over
  harmonics, and the force transmitted to the base (:func:`transmitted_force`).
* Feedforward strategies: none, the thesis's ``F1 = F2``, the counter-force that
  cancels ``z2`` (or the transmitted force) at chosen harmonics, and a collocated
  counter-force acting directly on the engine block
  (:func:`operating_point`).
* A time simulation of the periodic steady state (:func:`simulate_periodic`):
  an exosystem generating the harmonic forces, interconnected with the plant, and
  started from the periodic initial state found by shooting over one cycle.
* Sensitivity: the residual against the counter-force's amplitude and phase
  error (:func:`tracking_residual_db`, :func:`tracking_tolerance`) and against
  parameter errors (:func:`perturbed_frequency_response`,
  :func:`feedforward_model_error`).
* Feedback designs as section 7.4 recommends, with the LM force ``F1`` as the
  control input and the PRA force ``F2`` as the disturbance: LQR state feedback,
  optionally with an internal model of the cycle rate (:func:`lqr_design`), and
  an H-infinity output-feedback design (:func:`hinf_design`); their margins
  (:func:`loop_margins`) and robustness (:func:`closed_loop_robustness`).
* The comparison of all strategies (:func:`compare_strategies`).

The filtered-x LMS canceller is in :mod:`lg_avc.fxlms`.

Sign conventions
----------------
``F1`` is the thesis's counter-force input: it acts as ``-F1`` on the LM mass
(eq. 4.1). A collocated counter-force ``Fc`` acts as ``+Fc`` on the engine block,
like ``F2``. Phasors ``X`` stand for ``x(t) = Re(X exp(j h omega_0 t))``.
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from collections.abc import Callable, Mapping, Sequence

import numpy as np
import scipy.linalg
import control as ct

from .avc import (
    avc_state_space,
    damping_matrix,
    mass_matrix,
    mechanical_state_space,
    stiffness_matrix,
)
from .frequency import frequency_response, log_grid
from .parameters import AVCParameters, ParameterError, check_integer, get_case, validate_fields
from .riccati import riccati_residual as are_residual

__all__ = [
    "ImpactProfile",
    "impact_profile",
    "relative_phase_deg",
    "harmonic_signal",
    "harmonic_content",
    "avc_plant",
    "collocated_plant",
    "transmitted_force",
    "HarmonicResponse",
    "harmonic_response",
    "closed_loop_harmonic_response",
    "cancelling_counter_force",
    "STRATEGY_LABELS",
    "operating_point",
    "PeriodicSimulation",
    "simulate_periodic",
    "db_ratio",
    "tracking_residual_db",
    "tracking_tolerance",
    "PERTURBED_FIELDS",
    "perturbed_parameters",
    "affine_family",
    "perturbed_frequency_response",
    "perturbed_poles",
    "feedforward_model_error",
    "LQRWeights",
    "LQRDesign",
    "lqr_design",
    "riccati_residual",
    "HinfWeights",
    "HinfDesign",
    "hinf_design",
    "LoopMargins",
    "loop_margins",
    "frequency_log_grid",
    "RobustnessRow",
    "closed_loop_sensitivity",
    "closed_loop_robustness",
    "StrategySummary",
    "compare_strategies",
]


# ---------------------------------------------------------------------------
# The periodic impact force (section 3.3)
# ---------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class ImpactProfile:
    """Idealised PRA impact force on the engine block over one cycle.

    Section 3.3 identifies the force on the engine block with the PRA's inertia
    force, ``m_PRA d^2 x_PRA / dt^2`` (eq. 3.6, 3.8), and gives its size "on one
    side of the engine block" (75, 87.5, 212.5 N) for a cycle of 0.22 or 0.14 s
    (Figures 3.3-3.5). The PRA of a dual-opposed free-piston engine coasts
    through mid-stroke and is reversed near each dead centre by the gas spring
    (the compression force of eq. 3.2 grows like ``(x + l)^-k``), so its
    acceleration is concentrated in two short impacts per cycle, one at each
    stroke end and of opposite sign. The profile chosen here is therefore a train
    of half-sine pulses::

        f(t) = +F sin(pi t / tau)           0   <= t < tau
             = -F sin(pi (t - T/2) / tau)   T/2 <= t < T/2 + tau
             = 0                            otherwise (period T)

    with peak ``F`` (the Table 4.1 force) and width ``tau = impact_width * T``.
    Its mean is zero (the momentum of the PRA returns every cycle) and it has
    half-wave symmetry ``f(t + T/2) = -f(t)``, so only odd harmonics appear.
    ``impact_width = 0.5`` gives the pure sinusoid ``F sin(omega_0 t)``.

    Parameters
    ----------
    amplitude : float
        Peak impact force ``F``, N. Must be > 0.
    cycle_time : float
        PRA cycle ``T``, s. Must be > 0.
    impact_width : float
        Width of each impact as a fraction of the cycle, ``0 < tau/T <= 0.5``.
        Not stated in the thesis; the default 0.125 (one eighth of a cycle per
        impact, 27.5 ms for 3BM and 3BC, 17.5 ms for 5BM) is a choice.
    max_order : int
        Highest harmonic order kept in the Fourier series, >= 1.

    Raises
    ------
    ParameterError
        Naming the field and its valid range.
    """

    amplitude: float
    cycle_time: float
    impact_width: float = 0.125
    max_order: int = 15

    _RULES = {"amplitude": "positive", "cycle_time": "positive", "impact_width": "positive"}

    def __post_init__(self) -> None:
        validate_fields(self, self._RULES)
        if self.impact_width > 0.5:
            raise ParameterError(
                f"ImpactProfile.impact_width must be in (0, 0.5] (fraction of the cycle); "
                f"got {self.impact_width!r}")
        object.__setattr__(self, "max_order",
                           check_integer("ImpactProfile", "max_order", self.max_order, 1))

    @property
    def omega(self) -> float:
        """Fundamental ``omega_0 = 2 pi / T``, rad/s."""
        return 2.0 * math.pi / self.cycle_time

    @property
    def orders(self) -> np.ndarray:
        """Harmonic orders ``1 .. max_order``."""
        return np.arange(1, self.max_order + 1)

    @property
    def frequencies(self) -> np.ndarray:
        """Harmonic frequencies ``h omega_0``, rad/s."""
        return self.orders * self.omega

    def phasors(self) -> np.ndarray:
        """Fourier phasors ``A_h`` (N) with ``f(t) = sum_h Re(A_h e^{j h omega_0 t})``.

        For one half-sine pulse of width ``tau`` the Fourier transform is
        ``P(w) = F tau (2/pi) cos(w tau/2) e^{-j w tau/2} / (1 - x^2)`` with
        ``x = w tau / pi``; the alternating train gives ``A_h = 4 P(h omega_0) / T``
        for odd ``h`` and 0 for even ``h``. (At ``x = 1`` the ratio
        ``cos(pi x/2) / (1 - x^2)`` is replaced by its limit ``pi/4``.)
        """
        tau = self.impact_width * self.cycle_time
        w = self.frequencies
        x = w * tau / math.pi
        near = np.isclose(x, 1.0, rtol=0.0, atol=1e-12)
        ratio = np.where(near, math.pi / 4.0,
                         np.cos(math.pi * x / 2.0) / np.where(near, 1.0, 1.0 - x ** 2))
        P = self.amplitude * tau * (2.0 / math.pi) * ratio * np.exp(-0.5j * w * tau)
        return np.where(self.orders % 2 == 1, 4.0 * P / self.cycle_time, 0.0)

    def force(self, t) -> np.ndarray:
        """The exact pulse train ``f(t)``, N (not truncated)."""
        t = np.asarray(t, dtype=float)
        T, tau, F = self.cycle_time, self.impact_width * self.cycle_time, self.amplitude
        s = np.mod(t, T)
        first = np.where(s < tau, F * np.sin(math.pi * s / tau), 0.0)
        s2 = s - 0.5 * T
        second = np.where((s2 >= 0.0) & (s2 < tau), -F * np.sin(math.pi * s2 / tau), 0.0)
        return first + second


def relative_phase_deg(x, reference) -> float:
    """Phase of ``x`` relative to ``reference``, degrees, wrapped to (-180, 180].

    The wrap is explicit so that a phase of exactly 180 degrees prints as
    ``180`` whatever the sign of a rounding-level imaginary part.
    """
    angle = math.degrees(float(np.angle(complex(x) / complex(reference))))
    return 180.0 - ((180.0 - round(angle, 9)) % 360.0)


def impact_profile(p: AVCParameters | str, impact_width: float = 0.125,
                   max_order: int = 15) -> ImpactProfile:
    """The :class:`ImpactProfile` of a Table 4.1 case: peak ``F2``, cycle ``T``.

    Raises
    ------
    ParameterError
        If ``p.cycle_time`` is not set or a profile field is invalid.
    """
    p = get_case(p)
    if p.cycle_time is None:
        raise ParameterError("AVCParameters.cycle_time is None; the impact profile needs "
                             "a cycle time > 0 s")
    return ImpactProfile(amplitude=abs(p.F2), cycle_time=p.cycle_time,
                         impact_width=impact_width, max_order=max_order)


def harmonic_signal(phasors, orders, omega: float, t) -> np.ndarray:
    """``x(t) = sum_h Re(X_h e^{j h omega t})`` for phasors ``X_h``.

    Parameters
    ----------
    phasors : array_like, shape (H,) or (..., H)
    orders : array_like of int, shape (H,)
    omega : float
        Fundamental, rad/s.
    t : array_like
        Times, s.

    Returns
    -------
    ndarray, shape (..., len(t))
    """
    t = np.atleast_1d(np.asarray(t, dtype=float))
    E = np.exp(1j * omega * np.outer(np.asarray(orders, dtype=float), t))
    return np.real(np.asarray(phasors) @ E)


def harmonic_content(samples, orders, samples_per_cycle: int) -> np.ndarray:
    """Phasors of sampled periodic data by a DFT over whole cycles.

    ``X_h = (2/N) sum_k x[k] e^{-j h 2 pi k / N_c}`` over the ``N`` samples
    (an integer number of cycles of ``N_c = samples_per_cycle`` samples, the
    first sample at ``t = 0``), so that ``x[k] ~ sum_h Re(X_h e^{j h 2 pi k/N_c})``.

    Parameters
    ----------
    samples : array_like, shape (..., N)
    orders : array_like of int
    samples_per_cycle : int

    Raises
    ------
    ParameterError
        If ``N`` is not a positive multiple of ``samples_per_cycle``.
    """
    x = np.asarray(samples, dtype=float)
    n = x.shape[-1]
    samples_per_cycle = check_integer("harmonic_content", "samples_per_cycle", samples_per_cycle, 2)
    if n == 0 or n % samples_per_cycle:
        raise ParameterError(f"harmonic_content needs a whole number of cycles of "
                             f"{samples_per_cycle} samples; got {n} samples")
    k = np.arange(n)
    E = np.exp(-2j * np.pi * np.outer(k, np.asarray(orders, dtype=float)) / samples_per_cycle)
    return (2.0 / n) * (x @ E)


# ---------------------------------------------------------------------------
# Plants with the transmitted force as an output
# ---------------------------------------------------------------------------

def _mount_block(p: AVCParameters, name: str = "mount") -> ct.StateSpace:
    """``FT = k1 z1 + k3 z2``: the springs to the base (see :func:`transmitted_force`)."""
    return ct.ss([], [], [], [[p.k1, p.k3]], inputs=["z1", "z2"], outputs=["FT"], name=name)


def avc_plant(p: AVCParameters | str) -> ct.StateSpace:
    """The AVC model (eq. 4.1-4.5) with forces in N and the transmitted force.

    :func:`lg_avc.avc_state_space` with ``input_scaling="newton"`` (``F1`` acts
    as ``-F1`` on the LM), given two extra velocity outputs and interconnected
    with the mount block ``FT = k1 z1 + k3 z2``.

    Returns
    -------
    control.StateSpace
        States ``(z1, z1', z2, z2')``; inputs ``F1``, ``F2`` (N); outputs
        ``z1``, ``z2`` (m), ``FT`` (N), ``z1_dot``, ``z2_dot`` (m/s).
    """
    p = get_case(p)
    sys = avc_state_space(p, "newton")
    velocity_rows = np.eye(4)[[1, 3]]
    full = ct.ss(sys.A, sys.B, np.vstack([sys.C, velocity_rows]), np.zeros((4, 2)),
                 inputs=["F1", "F2"], outputs=["z1", "z2", "z1_dot", "z2_dot"],
                 states=list(sys.state_labels), name="avc")
    return ct.interconnect([full, _mount_block(p)], inplist=["F1", "F2"],
                           outlist=["z1", "z2", "FT", "z1_dot", "z2_dot"],
                           inputs=["F1", "F2"],
                           outputs=["z1", "z2", "FT", "z1_dot", "z2_dot"], name="avc_plant")


def collocated_plant(p: AVCParameters | str) -> ct.StateSpace:
    """The same masses, springs and damper with the counter-force on the engine block.

    ``M q'' + C q' + K q = [0, Fc + F2]``: an idealised inertial actuator (for
    example the LM's forcer reacting directly against the block) whose reaction
    mass is not modelled. Built with :func:`lg_avc.mechanical_state_space` from
    the matrices of eq. 4.5.

    Returns
    -------
    control.StateSpace
        Inputs ``Fc``, ``F2`` (N); outputs ``z1``, ``z2`` (m), ``FT`` (N).
    """
    p = get_case(p)
    sys = mechanical_state_space(
        mass_matrix(p), damping_matrix(p), stiffness_matrix(p), np.array([[0.0, 0.0], [1.0, 1.0]]),
        inputs=["Fc", "F2"], outputs=["z1", "z2"],
        states=["z1", "z1_dot", "z2", "z2_dot"], name="collocated")
    return ct.interconnect([sys, _mount_block(p)], inplist=["Fc", "F2"],
                           outlist=["z1", "z2", "FT"], inputs=["Fc", "F2"],
                           outputs=["z1", "z2", "FT"], name="collocated_plant")


def transmitted_force(p: AVCParameters | str, z1, z2, actuator_reaction=None):
    """Force the AVC model exerts on its base, N.

    In Figure 4.1 only the springs ``k1`` (LM to base) and ``k3`` (LG to base)
    touch the base; ``k2`` and ``c`` join the two masses, so their forces are
    internal and cancel in the sum. The force on the base (positive along
    ``x``) is therefore ``FT = k1 z1 + k3 z2`` (works for time series and for
    phasors). The thesis's LM force is an external force on ``M1`` (eq. 4.1); if
    the LM's stator were fixed to the base its reaction ``+F1`` would reach the
    base as well: pass it as ``actuator_reaction`` to include it.
    """
    p = get_case(p)
    ft = p.k1 * np.asarray(z1) + p.k3 * np.asarray(z2)
    return ft if actuator_reaction is None else ft + np.asarray(actuator_reaction)


# ---------------------------------------------------------------------------
# Steady-state harmonic responses
# ---------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class HarmonicResponse:
    """Periodic steady state as phasors per harmonic.

    Attributes
    ----------
    orders : ndarray of int, shape (H,)
    omega : float
        Fundamental, rad/s.
    signals : mapping of str to ndarray, shape (H,), complex
        ``"F2"`` (impact force, N), ``"F1"`` (LM counter-force input, N),
        ``"Fc"`` (collocated force on the block, N), ``"z1"``, ``"z2"`` (m),
        ``"FT"`` (transmitted force, N).
    """

    orders: np.ndarray
    omega: float
    signals: Mapping[str, np.ndarray]

    def amplitude(self, name: str, order: int = 1) -> float:
        """``|X_h|`` of one signal at one harmonic order."""
        index = np.flatnonzero(self.orders == order)
        if index.size == 0:
            raise ParameterError(f"order must be one of {self.orders.tolist()}; got {order!r}")
        return float(np.abs(self.signals[name][index[0]]))

    def phase_deg(self, name: str, reference: str = "F2", order: int = 1,
                  sign: float = 1.0) -> float:
        """Phase of ``sign * name`` relative to ``reference`` at one order, degrees in (-180, 180].

        ``sign=-1`` gives the push of the LM input on the LM mass (``-F1``, eq. 4.1).
        """
        i = int(np.flatnonzero(self.orders == order)[0])
        return relative_phase_deg(sign * self.signals[name][i], self.signals[reference][i])

    def rms(self, name: str) -> float:
        """RMS over the cycle of the harmonic sum, ``sqrt(sum |X_h|^2 / 2)``."""
        return float(np.sqrt(0.5 * np.sum(np.abs(self.signals[name]) ** 2)))

    def waveform(self, name: str, t) -> np.ndarray:
        """Time series of one signal (the truncated harmonic sum)."""
        return harmonic_signal(self.signals[name], self.orders, self.omega, t)

    def peak(self, name: str, points_per_cycle: int = 2048) -> float:
        """``max |x(t)|`` over one cycle, on a grid of ``points_per_cycle`` points."""
        t = np.arange(points_per_cycle) * (2.0 * math.pi / self.omega) / points_per_cycle
        return float(np.max(np.abs(self.waveform(name, t))))


def _channel(H: np.ndarray, sys, output: str, input: str) -> np.ndarray:
    return H[sys.output_index[output], sys.input_index[input]]


def harmonic_response(p: AVCParameters | str, profile: ImpactProfile, *,
                      F1=None, Fc=None) -> HarmonicResponse:
    """Steady state under the impact force plus given counter-force phasors.

    ``z = G(j h omega_0) [F1_h, F2_h]`` for the LM path (:func:`avc_plant`) and
    ``G_c(j h omega_0) [Fc_h, 0]`` added for the collocated path
    (:func:`collocated_plant`), all harmonics in one vectorised call.

    Parameters
    ----------
    p : AVCParameters or str
    profile : ImpactProfile
    F1, Fc : array_like, shape (H,), optional
        LM counter-force and collocated counter-force phasors (N); zero if omitted.
    """
    p = get_case(p)
    w = profile.frequencies
    F2 = profile.phasors()
    zeros = np.zeros_like(F2)
    F1 = zeros if F1 is None else np.asarray(F1, dtype=complex)
    Fc = zeros if Fc is None else np.asarray(Fc, dtype=complex)
    if F1.shape != F2.shape or Fc.shape != F2.shape:
        raise ParameterError(f"counter-force phasors must have shape {F2.shape} "
                             f"(one per harmonic order 1..{profile.max_order})")
    plant = avc_plant(p)
    H = frequency_response(plant, w)
    out = {name: _channel(H, plant, name, "F1") * F1 + _channel(H, plant, name, "F2") * F2
           for name in ("z1", "z2", "FT")}
    if np.any(Fc != 0):
        colloc = collocated_plant(p)
        Hc = frequency_response(colloc, w)
        for name in ("z1", "z2", "FT"):
            out[name] = out[name] + _channel(Hc, colloc, name, "Fc") * Fc
    return HarmonicResponse(profile.orders, profile.omega,
                            {"F2": F2, "F1": F1, "Fc": Fc, **out})


def closed_loop_harmonic_response(closed_loop: ct.StateSpace,
                                  profile: ImpactProfile) -> HarmonicResponse:
    """Steady state of a closed loop driven by the impact force.

    Parameters
    ----------
    closed_loop : control.StateSpace
        Input ``F2``; outputs ``z1``, ``z2``, ``FT`` and ``F1`` (for example
        ``LQRDesign.closed_loop()``).
    """
    w = profile.frequencies
    F2 = profile.phasors()
    H = frequency_response(closed_loop, w)
    sig = {name: _channel(H, closed_loop, name, "F2") * F2 for name in ("z1", "z2", "FT", "F1")}
    return HarmonicResponse(profile.orders, profile.omega,
                            {"F2": F2, "Fc": np.zeros_like(F2), **sig})


def _select_orders(profile: ImpactProfile, orders) -> np.ndarray:
    if isinstance(orders, str):
        if orders != "all":
            raise ParameterError("orders must be 'all' or a sequence of harmonic orders; "
                                 f"got {orders!r}")
        return np.ones(profile.max_order, dtype=bool)
    orders = np.atleast_1d(np.asarray(orders))
    if orders.size == 0 or not np.all(np.isin(orders, profile.orders)):
        raise ParameterError(f"orders must be within 1..{profile.max_order}; got {orders.tolist()}")
    return np.isin(profile.orders, orders)


def cancelling_counter_force(p: AVCParameters | str, profile: ImpactProfile, *,
                             target: str = "z2", orders=(1,), path: str = "lm") -> np.ndarray:
    """Counter-force phasors that null ``target`` at the chosen harmonics.

    ``F_h = -G_{target,F2}(j h omega_0) / G_{target,u}(j h omega_0) A_h`` for the
    selected orders (0 elsewhere), ``u`` being the LM input ``F1`` (``path="lm"``)
    or the collocated force ``Fc`` (``path="collocated"``). For ``target="z2"``
    and the LM path this is, from Cramer's rule on eq. 4.7,
    ``F1/F2 = (k1 + k2 - M1 w^2 + j c w) / (k2 + j c w)`` (independent of ``k3``
    and ``M2``); for the collocated path it is simply ``Fc = -F2``.

    Parameters
    ----------
    p : AVCParameters or str
    profile : ImpactProfile
    target : {"z2", "FT"}
    orders : sequence of int or "all"
    path : {"lm", "collocated"}

    Returns
    -------
    ndarray, shape (max_order,), complex
        Phasors in N.
    """
    p = get_case(p)
    if target not in ("z2", "FT"):
        raise ParameterError(f"target must be 'z2' or 'FT'; got {target!r}")
    if path not in ("lm", "collocated"):
        raise ParameterError(f"path must be 'lm' or 'collocated'; got {path!r}")
    mask = _select_orders(profile, orders)
    plant, u = (avc_plant(p), "F1") if path == "lm" else (collocated_plant(p), "Fc")
    H = frequency_response(plant, profile.frequencies)
    ratio = -_channel(H, plant, target, "F2") / _channel(H, plant, target, u)
    return np.where(mask, ratio * profile.phasors(), 0.0)


#: Feedforward strategies of :func:`operating_point`, key -> label.
STRATEGY_LABELS: dict[str, str] = {
    "none": "(a) no counter-force",
    "thesis": "(b) thesis: F1 = F2 (anti-phase on the LM)",
    "cancel_z2": "(c) LM counter-force cancelling z2 at the fundamental",
    "cancel_z2_all": "(c') LM counter-force cancelling z2 at every harmonic",
    "cancel_ft": "(c'') LM counter-force cancelling FT at the fundamental",
    "collocated": "(d) collocated -F2 on the block, fundamental",
    "collocated_all": "(d') collocated -F2(t) on the block, every harmonic",
}


def operating_point(p: AVCParameters | str, profile: ImpactProfile) -> dict[str, HarmonicResponse]:
    """Steady state at the cycle rate for every feedforward strategy.

    Returns
    -------
    dict
        Keys of :data:`STRATEGY_LABELS`; the thesis's strategy feeds the impact
        force itself into the ``F1`` input (``F1(t) = F2(t)``, so the LM is pushed
        with ``-F2(t)``: "anti-phase", Table 4.1).
    """
    p = get_case(p)
    F2 = profile.phasors()
    lm = lambda **kw: cancelling_counter_force(p, profile, path="lm", **kw)  # noqa: E731
    colloc = lambda **kw: cancelling_counter_force(p, profile, path="collocated", **kw)  # noqa: E731
    return {
        "none": harmonic_response(p, profile),
        "thesis": harmonic_response(p, profile, F1=F2),
        "cancel_z2": harmonic_response(p, profile, F1=lm(target="z2", orders=(1,))),
        "cancel_z2_all": harmonic_response(p, profile, F1=lm(target="z2", orders="all")),
        "cancel_ft": harmonic_response(p, profile, F1=lm(target="FT", orders=(1,))),
        "collocated": harmonic_response(p, profile, Fc=colloc(target="z2", orders=(1,))),
        "collocated_all": harmonic_response(p, profile, Fc=colloc(target="z2", orders="all")),
    }


# ---------------------------------------------------------------------------
# Time simulation of the periodic steady state
# ---------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class PeriodicSimulation:
    """Result of :func:`simulate_periodic`.

    Attributes
    ----------
    t : ndarray
        Sample times, s (``cycles * samples_per_cycle`` samples from 0).
    outputs : mapping of str to ndarray
        Plant outputs and the generated inputs, sampled at ``t``.
    samples_per_cycle : int
    periodicity_error : float
        ``max |x(T) - x(0)|`` of the plant state over the first simulated cycle
        (m and m/s): zero up to rounding in a true periodic steady state.
    """

    t: np.ndarray
    outputs: Mapping[str, np.ndarray]
    samples_per_cycle: int
    periodicity_error: float


def _exosystem(omega: float, orders: np.ndarray,
               phasors: Mapping[str, np.ndarray]) -> ct.StateSpace:
    """Undamped oscillators generating ``Re(X_h e^{j h omega t})`` for each input."""
    blocks, names = [], []
    for h in orders:
        blocks.append(np.array([[0.0, -h * omega], [h * omega, 0.0]]))
        names += [f"cos{h}", f"sin{h}"]
    A = scipy.linalg.block_diag(*blocks)
    rows = []
    for X in phasors.values():
        X = np.asarray(X, dtype=complex)
        rows.append(np.ravel(np.column_stack([X.real, -X.imag])))
    n = A.shape[0]
    return ct.ss(A, np.zeros((n, 0)), np.array(rows), np.zeros((len(rows), 0)),
                 outputs=list(phasors), states=names, name="exosystem")


def simulate_periodic(plant: ct.StateSpace, omega: float, orders, input_phasors: Mapping,
                      *, samples_per_cycle: int = 64, cycles: int = 2) -> PeriodicSimulation:
    """Simulate the periodic steady state of ``plant`` under harmonic inputs.

    The inputs are generated by an exosystem of undamped oscillators (one pair
    of states per harmonic), interconnected with the plant
    (``control.interconnect``) into an autonomous system. Its periodic initial
    state is found by shooting over one cycle: with the state transition matrix
    ``Phi = exp(A T)`` partitioned into plant (p) and exosystem (e) blocks, the
    plant part solves ``(I - Phi_pp) x_p(0) = Phi_pe w(0)``. The response is then
    computed by ``control.initial_response`` (matrix exponential, exact for an
    autonomous linear system). This avoids waiting for the transients to decay:
    the in-phase mode of the AVC model decays with a time constant of the order
    of 2600 s.

    Parameters
    ----------
    plant : control.StateSpace
        Asymptotically stable; every input must be named in ``input_phasors``.
    omega : float
        Fundamental, rad/s.
    orders : sequence of int
    input_phasors : mapping of input name to phasors (shape (H,))
    samples_per_cycle, cycles : int

    Returns
    -------
    PeriodicSimulation
    """
    orders = np.atleast_1d(np.asarray(orders, dtype=int))
    samples_per_cycle = check_integer("simulate_periodic", "samples_per_cycle", samples_per_cycle, 4)
    cycles = check_integer("simulate_periodic", "cycles", cycles, 1)
    missing = [name for name in plant.input_labels if name not in input_phasors]
    if missing:
        raise ParameterError(f"input_phasors must give every plant input; missing {missing}")
    phasors = {name: np.asarray(input_phasors[name], dtype=complex) for name in plant.input_labels}
    if any(X.shape != orders.shape for X in phasors.values()):
        raise ParameterError("each input's phasors must have one entry per order")
    if np.max(np.linalg.eigvals(plant.A).real) >= 0:
        raise ParameterError("simulate_periodic needs an asymptotically stable plant")
    exo = _exosystem(omega, orders, phasors)
    system = ct.interconnect([plant, exo], inplist=[],
                             outlist=list(plant.output_labels) + list(phasors),
                             name="periodic")
    n = plant.nstates
    T = 2.0 * math.pi / omega
    Phi = scipy.linalg.expm(system.A * T)
    w0 = np.tile([1.0, 0.0], orders.size)
    xp0 = np.linalg.solve(np.eye(n) - Phi[:n, :n], Phi[:n, n:] @ w0)
    x0 = np.concatenate([xp0, w0])
    t = np.arange(cycles * samples_per_cycle + 1) * (T / samples_per_cycle)
    response = ct.initial_response(system, t, x0)
    states = np.asarray(response.states)
    periodicity = float(np.max(np.abs(states[:n, samples_per_cycle] - xp0)))
    y = np.asarray(response.outputs)
    names = list(plant.output_labels) + list(phasors)
    return PeriodicSimulation(t[:-1], {name: y[i, :-1] for i, name in enumerate(names)},
                              samples_per_cycle, periodicity)


# ---------------------------------------------------------------------------
# Sensitivity
# ---------------------------------------------------------------------------

def db_ratio(reference, value, floor: float = 1e-12):
    """Attenuation ``20 log10(|reference| / |value|)`` in dB (positive = reduction).

    Returns ``inf`` where ``|value| <= floor * |reference|`` (cancellation exact
    to rounding).
    """
    reference, value = np.abs(np.asarray(reference)), np.abs(np.asarray(value))
    exact = value <= floor * reference
    with np.errstate(divide="ignore"):
        out = np.where(exact, np.inf, 20.0 * np.log10(reference / np.where(exact, 1.0, value)))
    return float(out) if out.ndim == 0 else out


def tracking_residual_db(amplitude_error, phase_error_deg) -> np.ndarray:
    """Residual of a cancellation whose counter-force is off in amplitude and phase.

    If the exact counter-force ``F*`` is delivered as ``(1 + e) e^{j phi} F*``, the
    residual at that harmonic is ``D (1 - (1 + e) e^{j phi})`` for the
    uncontrolled response ``D``, whatever the plant. Returns
    ``20 log10 |1 - (1 + e) e^{j phi}|`` in dB (negative = attenuation), broadcast
    over the inputs.

    Parameters
    ----------
    amplitude_error : array_like
        Relative amplitude error ``e`` (0.1 = 10 % too large).
    phase_error_deg : array_like
        Phase error ``phi``, degrees.
    """
    e = np.asarray(amplitude_error, dtype=float)
    phi = np.radians(np.asarray(phase_error_deg, dtype=float))
    with np.errstate(divide="ignore"):
        return 20.0 * np.log10(np.abs(1.0 - (1.0 + e) * np.exp(1j * phi)))


def tracking_tolerance(attenuation_db: float, omega: float | None = None) -> dict[str, float]:
    """How precisely the counter-force must be delivered for a given attenuation.

    From :func:`tracking_residual_db`: with no phase error the amplitude may be
    off by ``+/- r``, with ``r = 10^(-A/20)``; with no amplitude error the phase
    may be off by ``2 arcsin(r/2)``. ``omega`` (rad/s) converts the phase to a
    timing error, s.

    Returns
    -------
    dict
        ``"amplitude"`` (relative), ``"phase_deg"`` (deg) and, if ``omega`` is
        given, ``"timing_s"`` (s).
    """
    if not (isinstance(attenuation_db, numbers.Real) and math.isfinite(attenuation_db)
            and attenuation_db > 0):
        raise ParameterError("attenuation_db must be a finite number > 0 dB; "
                             f"got {attenuation_db!r}")
    r = 10.0 ** (-attenuation_db / 20.0)
    phase = 2.0 * math.degrees(math.asin(min(r / 2.0, 1.0)))
    out = {"amplitude": r, "phase_deg": phase}
    if omega is not None:
        out["timing_s"] = math.radians(phase) / omega
    return out


#: Parameters varied in the robustness studies (Table 4.1's stiffnesses and damping).
PERTURBED_FIELDS: tuple[str, ...] = ("k1", "k2", "k3", "c")


def perturbed_parameters(p: AVCParameters | str, fraction: float = 0.2,
                         fields: Sequence[str] = PERTURBED_FIELDS
                         ) -> list[tuple[str, AVCParameters]]:
    """One-at-a-time perturbations ``field * (1 -/+ fraction)``.

    Returns
    -------
    list of (label, AVCParameters)
        Labels such as ``"k2 -20%"``.
    """
    p = get_case(p)
    if not (isinstance(fraction, numbers.Real) and 0 < fraction < 1):
        raise ParameterError(f"fraction must be in (0, 1); got {fraction!r}")
    out = []
    for field in fields:
        _field_value(p, field)
        for sign in (-1, 1):
            value = getattr(p, field) * (1 + sign * fraction)
            out.append((f"{field} {sign * 100 * fraction:+.0f}%", p.replace(**{field: value})))
    return out


def _field_value(p: AVCParameters, field: str) -> float:
    if field not in PERTURBED_FIELDS:
        raise ParameterError(f"field must be one of {PERTURBED_FIELDS}; got {field!r}")
    return getattr(p, field)


def affine_family(builder: Callable[[AVCParameters], ct.StateSpace], p: AVCParameters | str,
                  field: str, nominal: ct.StateSpace | None = None):
    """A state-space model as an affine function of one stiffness or damping rate.

    The equations of motion are linear in ``k1``, ``k2``, ``k3`` and ``c``, and so
    are the matrices of any model built from them with fixed controller matrices
    (open or closed loop; the mount force ``k1 z1 + k3 z2`` makes ``C`` depend on
    ``k1`` and ``k3``). ``builder(p)`` is called at the nominal value ``v`` and at
    ``2 v``; the differences ``dX`` give ``X(f) = X + (f - 1) dX`` for a factor
    ``f`` on the field.

    ``nominal`` may pass ``builder(p)`` if it is already built.

    Returns
    -------
    (A, dA), (B, dB), (C, dC), (D, dD) : pairs of ndarray
        Nominal matrices and their changes per unit factor.
    """
    p = get_case(p)
    value = _field_value(p, field)
    a = builder(p) if nominal is None else nominal
    b = builder(p.replace(**{field: 2.0 * value}))
    return tuple((getattr(a, n), getattr(b, n) - getattr(a, n)) for n in ("A", "B", "C", "D"))


def _factors(factors) -> np.ndarray:
    f = np.atleast_1d(np.asarray(factors, dtype=float))
    if f.ndim != 1 or not np.all(np.isfinite(f)) or np.any(f <= 0):
        raise ParameterError("factors must be a 1-D array of finite values > 0")
    return f


def perturbed_frequency_response(builder, p, field: str, factors, omega,
                                 nominal: ct.StateSpace | None = None) -> np.ndarray:
    """Frequency response for every factor on ``field``, vectorised.

    ``H(f, j w) = C(f) (j w I - A(f))^{-1} B(f) + D(f)`` with the affine
    matrices of :func:`affine_family`, solved for all factors and frequencies in
    one batched ``numpy.linalg.solve``.

    Returns
    -------
    ndarray, shape (len(factors), n_outputs, n_inputs, len(omega)), complex
    """
    return _affine_response(affine_family(builder, p, field, nominal), factors, omega)


def _affine_response(family, factors, omega) -> np.ndarray:
    (A, dA), (B, dB), (C, dC), (D, dD) = family
    f = _factors(factors) - 1.0
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    n = A.shape[0]
    Af = A[None] + f[:, None, None] * dA[None]
    Bf = B[None] + f[:, None, None] * dB[None]
    Cf = C[None] + f[:, None, None] * dC[None]
    Df = D[None] + f[:, None, None] * dD[None]
    M = 1j * w[None, :, None, None] * np.eye(n)[None, None] - Af[:, None]
    X = np.linalg.solve(M, np.broadcast_to(Bf[:, None], M.shape[:2] + B.shape))
    return np.einsum("fij,fwjk->fikw", Cf, X) + Df[..., None]


def perturbed_poles(builder, p, field: str, factors) -> np.ndarray:
    """Eigenvalues of ``A(f)`` for every factor, shape ``(len(factors), n)``."""
    (A, dA), _, _, _ = affine_family(builder, p, field)
    f = _factors(factors)
    return np.linalg.eigvals(A[None] + (f - 1.0)[:, None, None] * dA[None])


def feedforward_model_error(p: AVCParameters | str, profile: ImpactProfile, field: str,
                            factors, target: str = "z2") -> np.ndarray:
    """Attenuation at the fundamental when the counter-force comes from a wrong model.

    The counter-force cancelling ``target`` at the fundamental is computed from
    the nominal parameters and applied to the plant with ``field`` scaled by each
    factor. Returns ``20 log10 |z2_open / z2_with_counter-force|`` (dB) on the
    perturbed plant, for ``z2`` (``target`` selects which output the nominal
    counter-force was designed to null).
    """
    p = get_case(p)
    F1 = cancelling_counter_force(p, profile, target=target, orders=(1,))[0]
    A2 = profile.phasors()[0]
    H = perturbed_frequency_response(avc_plant, p, field, factors, [profile.omega])[..., 0]
    plant = avc_plant(p)
    i, j1, j2 = plant.output_index["z2"], plant.input_index["F1"], plant.input_index["F2"]
    return db_ratio(H[:, i, j2] * A2, H[:, i, j1] * F1 + H[:, i, j2] * A2)


# ---------------------------------------------------------------------------
# Feedback designs (section 7.4)
# ---------------------------------------------------------------------------

_STATE_OUTPUTS = ["z1", "z1_dot", "z2", "z2_dot"]


def _resonator(omega: float, orders: Sequence[int]) -> ct.StateSpace:
    """Internal model ``xi' = A_r xi + B_r z2``, an undamped oscillator per order."""
    blocks = [np.array([[0.0, h * omega], [-h * omega, 0.0]]) for h in orders]
    A = scipy.linalg.block_diag(*blocks)
    B = np.tile([[0.0], [1.0]], (len(orders), 1))
    names = [f"xi{h}_{k}" for h in orders for k in ("a", "b")]
    return ct.ss(A, B, np.eye(A.shape[0]), np.zeros((A.shape[0], 1)),
                 inputs=["z2"], outputs=names, states=names, name="internal_model")


@dataclasses.dataclass(frozen=True)
class LQRWeights:
    """Weights of the LQR cost, as Bryson scales.

    ``J = int (z2/z2_scale)^2 + |xi|^2/internal_model_scale^2 + (F1/force_scale)^2 dt``.

    Parameters
    ----------
    z2_scale : float
        Acceptable LG displacement, m (> 0).
    force_scale : float
        Acceptable LM force, N (> 0).
    internal_model_scale : float or None
        Scale of the internal-model states (m s). ``None`` (default): plain LQR
        on the plant states. Otherwise the plant is augmented with an undamped
        oscillator at each ``internal_model_orders`` harmonic driven by ``z2``.
    internal_model_orders : tuple of int
        Harmonic orders of the internal model (default the fundamental).
    """

    z2_scale: float = 1e-4
    force_scale: float = 1.0
    internal_model_scale: float | None = None
    internal_model_orders: tuple[int, ...] = (1,)

    _RULES = {"z2_scale": "positive", "force_scale": "positive",
              "internal_model_scale": "optional positive"}

    def __post_init__(self) -> None:
        validate_fields(self, self._RULES)
        orders = tuple(self.internal_model_orders)
        if not orders:
            raise ParameterError("LQRWeights.internal_model_orders must not be empty")
        object.__setattr__(self, "internal_model_orders", tuple(
            check_integer("LQRWeights", "internal_model_orders", h, 1) for h in orders))


@dataclasses.dataclass(frozen=True)
class LQRDesign:
    """An LQR state-feedback design ``F1 = -K [x; xi]`` (``control.lqr``).

    Attributes
    ----------
    p : AVCParameters
        Nominal plant.
    omega : float
        Fundamental of the internal model, rad/s.
    weights : LQRWeights
    A, B : ndarray
        Design model (plant, augmented with the internal model if any); inputs F1.
    Q, R : ndarray
        Weights of the quadratic cost.
    K : ndarray, shape (1, n)
        State-feedback gain.
    S : ndarray
        Solution of the algebraic Riccati equation.
    poles : ndarray
        Closed-loop eigenvalues returned by ``control.lqr``.
    state_names : list of str
        Names of the design-model states (the signals fed back).
    """

    p: AVCParameters
    omega: float
    weights: LQRWeights
    A: np.ndarray
    B: np.ndarray
    Q: np.ndarray
    R: np.ndarray
    K: np.ndarray
    S: np.ndarray
    poles: np.ndarray
    state_names: list

    @property
    def has_internal_model(self) -> bool:
        return self.weights.internal_model_scale is not None

    def _blocks(self, p: AVCParameters) -> list:
        blocks = [avc_plant(p)]
        if self.has_internal_model:
            blocks.append(_resonator(self.omega, self.weights.internal_model_orders))
        blocks.append(ct.ss([], [], [], -self.K, inputs=self.state_names, outputs=["F1"],
                            name="lqr_gain"))
        return blocks

    def closed_loop(self, p: AVCParameters | str | None = None) -> ct.StateSpace:
        """Closed loop ``F2 -> (z1, z2, FT, F1)`` on plant ``p`` (default nominal)."""
        p = self.p if p is None else get_case(p)
        return ct.interconnect(self._blocks(p), inplist=["F2"],
                               outlist=["z1", "z2", "FT", "F1"], inputs=["F2"],
                               outputs=["z1", "z2", "FT", "F1"], name="lqr_loop",
                               check_unused=False)

    def loop(self) -> ct.StateSpace:
        """Loop transfer ``L = K (sI - A)^{-1} B`` broken at the LM input."""
        return ct.ss(self.A, self.B, self.K, np.zeros((1, 1)), inputs=["F1"], outputs=["-F1"],
                     name="lqr_loop_transfer")


def _design_model(p: AVCParameters, omega: float, weights: LQRWeights) -> ct.StateSpace:
    """Plant (and internal model) with input F1 and all states as outputs."""
    blocks = [avc_plant(p)]
    outputs = list(_STATE_OUTPUTS)
    if weights.internal_model_scale is not None:
        res = _resonator(omega, weights.internal_model_orders)
        blocks.append(res)
        outputs += list(res.output_labels)
    sys = ct.interconnect(blocks, inplist=["F1"], outlist=outputs, inputs=["F1"],
                          outputs=outputs, name="lqr_design_model", check_unused=False)
    if not np.allclose(sys.C, np.eye(sys.nstates)) or np.any(sys.D):
        raise RuntimeError("design model outputs are not its states")  # pragma: no cover
    return sys


def lqr_design(p: AVCParameters | str, weights: LQRWeights = LQRWeights(),
               omega: float | None = None) -> LQRDesign:
    """LQR with the LM force as control input (section 7.4, "optimal control law").

    Minimises ``int x'Qx + F1' R F1 dt`` (see :class:`LQRWeights`) with
    ``control.lqr`` (``method="scipy"``: for the augmented model the SLICOT
    solver returns a gain whose Riccati residual is of order 1 here, while
    SciPy's Schur solver meets the equation to rounding; see
    :func:`riccati_residual`). The plain design feeds back the four plant
    states (an idealisation: all must be measured). With an internal model the
    gain also acts on ``xi``, the states of an undamped oscillator at the cycle
    rate driven by ``z2``; a stable closed loop then has a transmission zero of
    ``z2/F2`` at ``omega`` (internal-model principle).

    Parameters
    ----------
    p : AVCParameters or str
    weights : LQRWeights
    omega : float, optional
        Internal-model frequency, rad/s (default ``p.operating_frequency``).
    """
    p = get_case(p)
    if not isinstance(weights, LQRWeights):
        raise ParameterError(f"weights must be LQRWeights; got {type(weights).__name__}")
    omega = p.operating_frequency if omega is None else float(omega)
    model = _design_model(p, omega, weights)
    n = model.nstates
    q = np.zeros(n)
    q[_STATE_OUTPUTS.index("z2")] = 1.0 / weights.z2_scale ** 2
    if weights.internal_model_scale is not None:
        q[len(_STATE_OUTPUTS):] = 1.0 / weights.internal_model_scale ** 2
    Q = np.diag(q)
    R = np.array([[1.0 / weights.force_scale ** 2]])
    K, S, E = ct.lqr(model.A, model.B, Q, R, method="scipy")
    return LQRDesign(p, omega, weights, model.A, model.B, Q, R, np.asarray(K), np.asarray(S),
                     np.asarray(E), list(model.output_labels))


def riccati_residual(design: LQRDesign) -> tuple[float, float]:
    """Relative residuals of the LQR solution.

    Returns
    -------
    are : float
        :func:`lg_avc.riccati.riccati_residual` of ``A'S + SA - S B R^-1 B' S + Q``.
    gain : float
        ``||K - R^-1 B' S|| / ||K||``.
    """
    A, B, Q, R, S, K = design.A, design.B, design.Q, design.R, design.S, design.K
    return (are_residual(A, B, Q, R, S),
            float(np.linalg.norm(K - np.linalg.solve(R, B.T @ S)) / np.linalg.norm(K)))


@dataclasses.dataclass(frozen=True)
class HinfWeights:
    """Weights of the H-infinity design, in normalised units.

    Signals are normalised: ``z2`` by its open-loop amplitude at the cycle rate,
    ``F1`` by the amplitude of the ideal cancelling counter-force, ``F2`` by its
    amplitude. The generalised plant has inputs ``(w, n, u)`` (impact force,
    sensor noise, control) and outputs ``(W_p z2, W_u u, y)`` with
    ``y = z2 + W_n n`` and ``W_p(s) = floor + peak 2 z w0 s / (s^2 + 2 z w0 s + w0^2)``.

    Parameters
    ----------
    floor : float
        ``W_p`` away from the cycle rate (> 0): bounds the closed-loop ``z2``
        everywhere, including the resonances.
    peak : float
        Extra weight at ``w0`` (> 0): asks for ``|z2| <= gamma/(floor + peak)``
        there, in units of the open-loop amplitude.
    bandwidth : float
        Damping ratio ``z`` of the band-pass weight (> 0).
    effort : float
        ``W_u`` (> 0).
    noise : float
        ``W_n`` (> 0), sensor noise in units of the open-loop ``z2``.
    gamma_factor : float
        The controller is the central sub-optimal one at
        ``gamma = gamma_factor * gamma_opt`` (>= 1; 1 keeps
        ``control.hinfsyn``'s near-optimal controller).
    """

    floor: float = 0.03
    peak: float = 30.0
    bandwidth: float = 0.05
    effort: float = 0.5
    noise: float = 0.01
    gamma_factor: float = 1.1

    _RULES = {name: "positive" for name in
              ("floor", "peak", "bandwidth", "effort", "noise", "gamma_factor")}

    def __post_init__(self) -> None:
        validate_fields(self, self._RULES)
        if self.gamma_factor < 1.0:
            raise ParameterError("HinfWeights.gamma_factor must be >= 1; "
                                 f"got {self.gamma_factor!r}")


@dataclasses.dataclass(frozen=True)
class HinfDesign:
    """An H-infinity output-feedback design ``F1 = K(s) z2``.

    Attributes
    ----------
    p : AVCParameters
    omega : float
        Cycle rate the weights target, rad/s.
    weights : HinfWeights
    generalized_plant : control.StateSpace
        Normalised; inputs ``w``, ``n``, ``u``, outputs ``e_p``, ``e_u``, ``y``.
    controller_normalised : control.StateSpace
        ``y -> u``.
    controller : control.StateSpace
        Physical controller, input ``z2`` (m), output ``F1`` (N).
    gamma_opt : float
        Optimal gamma estimated by ``control.hinfsyn``.
    gamma : float
        The bound the returned controller guarantees.
    z_ref, F_ref : float
        Normalising displacement (m) and force (N).
    """

    p: AVCParameters
    omega: float
    weights: HinfWeights
    generalized_plant: ct.StateSpace
    controller_normalised: ct.StateSpace
    controller: ct.StateSpace
    gamma_opt: float
    gamma: float
    z_ref: float
    F_ref: float

    def generalized_closed_loop(self) -> ct.StateSpace:
        """``(w, n) -> (e_p, e_u)`` with the normalised controller (``control.interconnect``)."""
        return ct.interconnect([self.generalized_plant, self.controller_normalised],
                               inplist=["w", "n"], outlist=["e_p", "e_u"],
                               inputs=["w", "n"], outputs=["e_p", "e_u"], name="hinf_cl")

    def closed_loop(self, p: AVCParameters | str | None = None) -> ct.StateSpace:
        """Closed loop ``F2 -> (z1, z2, FT, F1)`` on plant ``p`` (default nominal)."""
        p = self.p if p is None else get_case(p)
        return ct.interconnect([avc_plant(p), self.controller], inplist=["F2"],
                               outlist=["z1", "z2", "FT", "F1"], inputs=["F2"],
                               outputs=["z1", "z2", "FT", "F1"], name="hinf_loop",
                               check_unused=False)

    def loop(self) -> ct.StateSpace:
        """Loop transfer ``L = -K G_{z2,F1}`` broken at the LM input (negative-feedback form)."""
        G = avc_plant(self.p)
        G21 = ct.ss(G.A, G.B[:, [G.input_index["F1"]]], G.C[[G.output_index["z2"]]],
                    np.zeros((1, 1)), inputs=["F1"], outputs=["z2"], name="G21")
        return ct.series(G21, -self.controller)


def _weight(tf: ct.TransferFunction, inp: str, out: str, name: str) -> ct.StateSpace:
    sys = ct.ss(tf)
    return ct.ss(sys.A, sys.B, sys.C, sys.D, inputs=[inp], outputs=[out], name=name)


def hinf_design(p: AVCParameters | str, weights: HinfWeights = HinfWeights(),
                omega: float | None = None) -> HinfDesign:
    """H-infinity design with the LM force as control and the PRA force as disturbance.

    The generalised plant (see :class:`HinfWeights`) is assembled with
    ``control.interconnect``; ``control.hinfsyn`` (SLICOT SB10AD through
    slycot) gives ``gamma_opt``. Its near-optimal controller comes from nearly
    singular Riccati equations (reciprocal condition numbers down to 1e-15
    here), so by default the central sub-optimal controller at
    ``gamma = gamma_factor * gamma_opt`` is computed by the same SLICOT routine
    (``job=4``: no gamma iteration).

    Parameters
    ----------
    p : AVCParameters or str
    weights : HinfWeights
    omega : float, optional
        Frequency to attenuate, rad/s (default ``p.operating_frequency``).
    """
    p = get_case(p)
    if not isinstance(weights, HinfWeights):
        raise ParameterError(f"weights must be HinfWeights; got {type(weights).__name__}")
    omega = p.operating_frequency if omega is None else float(omega)
    plant = avc_plant(p)
    H = frequency_response(plant, [omega])[..., 0]
    G22 = _channel(H, plant, "z2", "F2")
    G21 = _channel(H, plant, "z2", "F1")
    z_ref = float(abs(G22) * abs(p.F2))
    F_ref = float(abs(G22 / G21) * abs(p.F2))
    scale_in = ct.ss([], [], [], np.diag([F_ref, abs(p.F2)]), inputs=["u", "w"],
                     outputs=["F1", "F2"], name="scale_in")
    scale_out = ct.ss([], [], [], [[1.0 / z_ref]], inputs=["z2"], outputs=["zn"], name="scale_out")
    z, w0 = weights.bandwidth, omega
    Wp = _weight(ct.tf([weights.floor, (weights.floor + weights.peak) * 2 * z * w0,
                        weights.floor * w0 ** 2], [1.0, 2 * z * w0, w0 ** 2]), "zn", "e_p", "Wp")
    Wu = ct.ss([], [], [], [[weights.effort]], inputs=["u"], outputs=["e_u"], name="Wu")
    Wn = ct.ss([], [], [], [[weights.noise]], inputs=["n"], outputs=["ns"], name="Wn")
    sensor = ct.summing_junction(inputs=["zn", "ns"], output="y", name="sensor")
    P = ct.interconnect([scale_in, plant, scale_out, Wp, Wu, Wn, sensor],
                        inplist=["w", "n", "u"], outlist=["e_p", "e_u", "y"],
                        inputs=["w", "n", "u"], outputs=["e_p", "e_u", "y"],
                        name="generalized_plant", check_unused=False)
    K, _, gamma_opt, _ = ct.hinfsyn(P, 1, 1)
    gamma = float(gamma_opt)
    if weights.gamma_factor > 1.0:
        from slycot import sb10ad
        from slycot.exceptions import SlycotArithmeticError

        # SB10AD's admissibility test can reject a gamma slightly above its own
        # estimate of the optimum; back off geometrically until it accepts.
        for attempt in range(8):
            gamma = weights.gamma_factor ** (attempt + 1) * float(gamma_opt)
            try:
                out = sb10ad(P.nstates, P.ninputs, P.noutputs, 1, 1, gamma, P.A, P.B, P.C, P.D,
                             job=4)
                break
            except SlycotArithmeticError:
                continue
        else:  # pragma: no cover - not reached for the Table 4.1 cases
            raise RuntimeError(f"no admissible sub-optimal controller up to gamma = {gamma:.3g}")
        K = ct.ss(out[1], out[2], out[3], out[4])
    Kn = ct.ss(K.A, K.B, K.C, K.D, inputs=["y"], outputs=["u"],
               states=[f"k{i}" for i in range(K.nstates)], name="hinf_controller_normalised")
    Kp = ct.ss(K.A, K.B * (1.0 / z_ref), K.C * F_ref, K.D * (F_ref / z_ref), inputs=["z2"],
               outputs=["F1"], states=[f"k{i}" for i in range(K.nstates)], name="hinf_controller")
    return HinfDesign(p, omega, weights, P, Kn, Kp, float(gamma_opt), gamma, z_ref, F_ref)


@dataclasses.dataclass(frozen=True)
class LoopMargins:
    """Margins of a loop transfer ``L`` (negative-feedback form, return difference ``1 + L``).

    Attributes
    ----------
    gain_margin_up_db : float
        Smallest gain increase that destabilises, dB (``inf`` if none).
    gain_margin_down_db : float
        Smallest gain decrease that destabilises, dB (negative; ``-inf`` if none).
    phase_margin_deg : float
        Smallest phase margin over all gain crossovers, degrees (``inf`` if none).
    modulus_margin : float
        ``min |1 + L(j w)|`` on the frequency grid (distance to the critical point).
    modulus_frequency : float
        Where that minimum occurs, rad/s.
    """

    gain_margin_up_db: float
    gain_margin_down_db: float
    phase_margin_deg: float
    modulus_margin: float
    modulus_frequency: float


def loop_margins(loop: ct.StateSpace, omega=None) -> LoopMargins:
    """Classical and modulus margins of ``loop``.

    Gain and phase margins come from every crossover found by
    ``control.stability_margins(..., returnall=True)`` (a lightly damped plant
    has several); the modulus margin is evaluated on ``omega`` (default
    1e-2 to 1e4 rad/s, 400 points per decade).
    """
    gm, pm, _, _, _, _ = ct.stability_margins(loop, returnall=True)
    gm = np.atleast_1d(np.asarray(gm, dtype=float))
    pm = np.atleast_1d(np.asarray(pm, dtype=float))
    gm = gm[np.isfinite(gm) & (gm > 0)]
    up = gm[gm > 1.0]
    down = gm[gm < 1.0]
    pm = pm[np.isfinite(pm)]
    omega = frequency_log_grid() if omega is None else np.asarray(omega, dtype=float)
    L = frequency_response(loop, omega)[0, 0]
    i = int(np.argmin(np.abs(1.0 + L)))
    return LoopMargins(
        20.0 * math.log10(up.min()) if up.size else math.inf,
        20.0 * math.log10(down.max()) if down.size else -math.inf,
        float(np.min(np.abs(pm))) if pm.size else math.inf,
        float(np.abs(1.0 + L[i])), float(omega[i]))


def frequency_log_grid(w_min: float = 1e-2, w_max: float = 1e4, points_per_decade: int = 400):
    """The default grid of the margin and norm checks, rad/s."""
    return log_grid(w_min, w_max, points_per_decade)


@dataclasses.dataclass(frozen=True)
class RobustnessRow:
    """One perturbed plant under a fixed controller.

    Attributes
    ----------
    label : str
        For example ``"k2 +20%"``.
    max_real_pole : float
        Largest real part of the closed-loop poles, 1/s (< 0: stable).
    attenuation_db : float
        ``20 log10 |z2_open / z2_closed|`` at the cycle rate on the perturbed plant.
    """

    label: str
    max_real_pole: float
    attenuation_db: float

    @property
    def stable(self) -> bool:
        return self.max_real_pole < 0.0


def closed_loop_sensitivity(design, field: str, factors) -> tuple[np.ndarray, np.ndarray]:
    """The nominal controller of ``design`` on plants with ``field`` scaled by ``factors``.

    The closed loop (``design.closed_loop``, an interconnection of plant and
    controller) is affine in the field (:func:`affine_family`), so all factors
    are evaluated in one vectorised call.

    Returns
    -------
    attenuation_db : ndarray
        ``20 log10 |z2_open / z2_closed|`` at ``design.omega`` on each perturbed plant.
    max_real_pole : ndarray
        Largest real part of the closed-loop poles, 1/s (< 0: stable).
    """
    cl0, ol0 = design.closed_loop(), avc_plant(design.p)
    fam_cl = affine_family(design.closed_loop, design.p, field, cl0)
    fam_ol = affine_family(avc_plant, design.p, field, ol0)
    w = [design.omega]
    Hc = _affine_response(fam_cl, factors, w)[:, cl0.output_index["z2"], cl0.input_index["F2"], 0]
    Ho = _affine_response(fam_ol, factors, w)[:, ol0.output_index["z2"], ol0.input_index["F2"], 0]
    (A, dA) = fam_cl[0]
    f = _factors(factors) - 1.0
    poles = np.linalg.eigvals(A[None] + f[:, None, None] * dA[None])
    return db_ratio(Ho, Hc), np.max(poles.real, axis=1)


def closed_loop_robustness(design, fraction: float = 0.2) -> list[RobustnessRow]:
    """The nominal controller of ``design`` on the one-at-a-time perturbed plants.

    Parameters
    ----------
    design : LQRDesign or HinfDesign
    fraction : float
        Relative error of ``k1``, ``k2``, ``k3``, ``c`` (0.2 = +/-20 %).

    Returns
    -------
    list of RobustnessRow
        The nominal plant first, then ``field -/+ fraction`` for each field.
    """
    if not (isinstance(fraction, numbers.Real) and 0 < fraction < 1):
        raise ParameterError(f"fraction must be in (0, 1); got {fraction!r}")
    factors = np.array([1.0, 1.0 - fraction, 1.0 + fraction])
    rows = []
    for field in PERTURBED_FIELDS:
        att, pole = closed_loop_sensitivity(design, field, factors)
        if not rows:
            rows.append(RobustnessRow("nominal", float(pole[0]), float(att[0])))
        for i, sign in ((1, -1), (2, 1)):
            rows.append(RobustnessRow(f"{field} {sign * 100 * fraction:+.0f}%", float(pole[i]),
                                      float(att[i])))
    return rows


# ---------------------------------------------------------------------------
# Comparison of all strategies
# ---------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class StrategySummary:
    """One row of the comparison table (all from the model).

    Attributes
    ----------
    strategy : str
    z2_fundamental_db : float
        Attenuation of ``z2`` at the cycle rate, dB (``inf``: exact).
    z2_total_db : float
        Attenuation of the RMS of ``z2`` over the harmonics 1..max_order, dB.
    ft_total_db : float
        Attenuation of the RMS of the transmitted force, dB (negative: larger).
    peak_force : float
        Peak counter-force over the cycle, N (LM ``F1`` or collocated ``Fc``).
    peak_lm_stroke : float
        Peak LM displacement ``|z1|``, m.
    worst_model_error_db : float or None
        Smallest ``z2`` attenuation at the cycle rate over the +/-20 % errors in
        ``k1``, ``k2``, ``k3``, ``c`` (``None`` where it does not apply).
    note : str
    """

    strategy: str
    z2_fundamental_db: float
    z2_total_db: float
    ft_total_db: float
    peak_force: float
    peak_lm_stroke: float
    worst_model_error_db: float | None
    note: str = ""


def _summary(name: str, base: HarmonicResponse, r: HarmonicResponse, worst, note="",
             force: str | None = None) -> StrategySummary:
    if force is None:
        force = "Fc" if np.any(r.signals["Fc"] != 0) else "F1"
    return StrategySummary(
        name,
        db_ratio(base.signals["z2"][0], r.signals["z2"][0]),
        db_ratio(base.rms("z2"), r.rms("z2")),
        db_ratio(base.rms("FT"), r.rms("FT")),
        r.peak(force), r.peak("z1"), worst, note)


def compare_strategies(p: AVCParameters | str, profile: ImpactProfile, *, fxlms=None,
                       lqr: LQRDesign | None = None, lqr_im: LQRDesign | None = None,
                       hinf: HinfDesign | None = None, fraction: float = 0.2
                       ) -> list[StrategySummary]:
    """The comparison table: every strategy at the operating point.

    Parameters
    ----------
    p : AVCParameters or str
    profile : ImpactProfile
    fxlms : lg_avc.fxlms.FXLMSComparison, optional
        FXLMS entry to include (:func:`lg_avc.fxlms.fxlms_comparison`: steady
        state of the last simulated cycle, worst case over the perturbed plants).
    lqr, lqr_im, hinf : designs, optional
        Feedback designs to include.
    fraction : float
        Parameter error for the model-error column (0.2 = +/-20 %).

    Returns
    -------
    list of StrategySummary
        Feedforward strategies first (see :data:`STRATEGY_LABELS`), then FXLMS,
        LQR, LQR with internal model, H-infinity.
    """
    p = get_case(p)
    op = operating_point(p, profile)
    base = op["none"]
    perturbed = perturbed_parameters(p, fraction)

    w1 = [profile.omega]
    A1 = profile.phasors()[0]
    responses = []
    for _, q in perturbed:
        lm, colloc = avc_plant(q), collocated_plant(q)
        responses.append((frequency_response(lm, w1, "z2", "F1")[0],
                          frequency_response(lm, w1, "z2", "F2")[0],
                          frequency_response(colloc, w1, "z2", "Fc")[0]))

    def worst_feedforward(key):
        F1, Fc = op[key].signals["F1"][0], op[key].signals["Fc"][0]
        return float(min(db_ratio(g2 * A1, g1 * F1 + g2 * A1 + gc * Fc)
                         for g1, g2, gc in responses))

    rows = [_summary(STRATEGY_LABELS["none"], base, base, None)]
    for key in ("thesis", "cancel_z2", "cancel_z2_all", "cancel_ft", "collocated",
                "collocated_all"):
        rows.append(_summary(STRATEGY_LABELS[key], base, op[key], worst_feedforward(key)))
    if fxlms is not None:
        rows.append(_summary(fxlms.label, base, fxlms.steady_state, fxlms.worst_model_error_db,
                             fxlms.note, force="F1"))
    for design, label in ((lqr, "LQR state feedback"),
                          (lqr_im, "LQR + internal model of the cycle rate"),
                          (hinf, "H-infinity output feedback (z2 measured)")):
        if design is None:
            continue
        robust = closed_loop_robustness(design, fraction)
        unstable = [r.label for r in robust if not r.stable]
        worst = min(r.attenuation_db for r in robust[1:]) if not unstable else -math.inf
        note = f"unstable for {', '.join(unstable)}" if unstable else "stable for every error"
        steady = closed_loop_harmonic_response(design.closed_loop(), profile)
        rows.append(_summary(label, base, steady, worst, note))
    return rows
