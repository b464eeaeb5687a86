"""Sizing the actuator that makes a counter-force: an inertial actuator whose
moving forcer reacts against the body it pushes.

The actuator pushes a body with ``F`` and its forcer, of mass ``m_f``, with
``-F``, so the forcer moves by ``x_f = F / (m_f w^2)`` at each harmonic
(``m_f x_f'' = -F``) and travels ``x_f - x_body`` relative to its stator on the
body: the stroke the linear motor must allow. Its power is ``F v_body - F v_f``;
the forcer term is reactive (no mean work), so the mean power is that into the
structure while the peak power is dominated by accelerating the forcer.
"""

from __future__ import annotations

import dataclasses
import math
import numpy as np

from lg_avc.assumptions import ACTUATOR_LIMITS, MASS_SPLIT
from lg_avc.core.validation import POSITIVE, ParameterSet, array, checked, instance, integer, param, reject

__all__ = ["InertialActuator", "size_actuator", "strategy_sizing", "harmonic_sizing"]


def _forcer_mass(M1: float = 10.0,
                 lm_block_over_forcer: float = MASS_SPLIT["lm_block_over_forcer"]) -> float:
    """Mass of the LM's moving forcer, kg: ``M1 / (1 + LM block/forcer)``.

    ``10 / (1 + 7.1/2.9) = 2.9 kg`` for Table 4.1's ``M1`` (section 4.1.4).
    """
    return M1 / (1.0 + lm_block_over_forcer)


@dataclasses.dataclass(frozen=True)
class InertialActuator(ParameterSet):
    """An inertial actuator and the limits it is judged against.

    Parameters
    ----------
    forcer_mass : float
        Moving (reaction) mass, kg (> 0); default the LM's forcer, ``M1 / (1 + LM block/forcer)``
        (section 4.1.4).
    stroke_limit : float
        Largest forcer travel from its centre, m (> 0).
    power_limit : float
        Largest mechanical power, W (> 0); default the 5 kW of the linear
        generator (Table A.1).
    """

    forcer_mass: float = param(POSITIVE, _forcer_mass())
    stroke_limit: float = param(POSITIVE, ACTUATOR_LIMITS["stroke_limit"])
    power_limit: float = param(POSITIVE, ACTUATOR_LIMITS["power_limit"])


@dataclasses.dataclass(frozen=True)
class _ActuatorSizing:
    """What an inertial actuator must deliver for a periodic counter-force.

    Attributes
    ----------
    peak_force : float
        ``max |F(t)|``, N.
    stroke : float
        ``max |x_f(t) - x_body(t)|``, m.
    peak_velocity : float
        ``max |v_f(t) - v_body(t)|``, m/s.
    mean_power : float
        Mean power into the structure over a cycle, W (negative: absorbed).
    peak_power : float
        ``max |F(t) (v_body(t) - v_f(t))|``, W.
    actuator : InertialActuator
    """

    peak_force: float
    stroke: float
    peak_velocity: float
    mean_power: float
    peak_power: float
    actuator: InertialActuator

    @property
    def exceeded(self) -> tuple[str, ...]:
        """The limits exceeded: ``"stroke"`` and/or ``"power"`` (empty if feasible)."""
        return tuple(name for name, over in (
            ("stroke", self.stroke > self.actuator.stroke_limit),
            ("power", self.peak_power > self.actuator.power_limit)) if over)

    @property
    def feasible(self) -> bool:
        """True if the stroke and the peak power are within the actuator's limits."""
        return not self.exceeded


@checked(force=array(dtype=complex), body_displacement=array(dtype=complex), orders=array(gt=0),
         omega=POSITIVE, actuator=instance(InertialActuator), points_per_cycle=integer(ge=8))
def size_actuator(force, body_displacement, orders, omega: float,
                  actuator: InertialActuator = InertialActuator(),
                  points_per_cycle: int = 2048) -> _ActuatorSizing:
    """Stroke, velocity and power of an inertial actuator for harmonic force phasors.

    Parameters
    ----------
    force : array_like, complex, shape (H,)
        Phasors of the force on the body, N (``-F1`` on the LM, eq. 4.1; ``Fc``
        on the engine block).
    body_displacement : array_like, complex, shape (H,)
        Phasors of the body's displacement, m (``z1`` or ``z2``).
    orders : array_like of int, shape (H,)
        Harmonic orders ``h`` (frequency ``h omega``).
    omega : float
        Fundamental, rad/s.
    actuator : InertialActuator
    points_per_cycle : int
        Time grid of the peaks.
    """
    F, Xb, h = np.atleast_1d(force), np.atleast_1d(body_displacement), np.atleast_1d(orders)
    for name, value in (("body_displacement", Xb), ("orders", h)):
        if value.shape != F.shape:
            reject("size_actuator", name, f"an array of the shape of force {F.shape} (one per "
                   "harmonic)", value)
    if not np.any(F):
        return _ActuatorSizing(0.0, 0.0, 0.0, 0.0, 0.0, actuator)
    w = h * omega
    rel = F / (actuator.forcer_mass * w ** 2) - Xb          # x_f - x_body
    t = np.arange(points_per_cycle) * (2.0 * math.pi / omega) / points_per_cycle
    E = np.exp(1j * np.outer(w, t))
    f_t, x_t, v_t = (np.real(X @ E) for X in (F, rel, 1j * w * rel))
    mean = float(np.sum(0.5 * np.real(F * np.conj(1j * w * Xb))))
    return _ActuatorSizing(float(np.max(np.abs(f_t))), float(np.max(np.abs(x_t))),
                           float(np.max(np.abs(v_t))), mean, float(np.max(np.abs(-f_t * v_t))),
                           actuator)


def strategy_sizing(response,
                    actuator: InertialActuator = InertialActuator()) -> _ActuatorSizing:
    """:func:`size_actuator` for a steady state ``response`` (one of
    :func:`lg_avc.studies.cancellation.operating_point`): a collocated ``Fc`` pushes the engine
    block (body ``z2``), otherwise the LM input pushes the LM with ``-F1`` (body ``z1``)."""
    s = response.signals
    if np.any(s["Fc"] != 0):
        return size_actuator(s["Fc"], s["z2"], response.orders, response.omega, actuator)
    return size_actuator(-np.asarray(s["F1"]), s["z1"], response.orders, response.omega, actuator)


@dataclasses.dataclass(frozen=True)
class _HarmonicSizing:
    """The sizing of :func:`size_actuator` for one harmonic, as arrays (N, m, m/s, W, W)."""

    peak_force: np.ndarray
    stroke: np.ndarray
    peak_velocity: np.ndarray
    mean_power: np.ndarray
    peak_power: np.ndarray

    def feasible(self, actuator: InertialActuator = InertialActuator()) -> np.ndarray:
        """Stroke and peak power within the limits of ``actuator``."""
        return (self.stroke <= actuator.stroke_limit) & (self.peak_power <= actuator.power_limit)


def harmonic_sizing(force, body_displacement, omega, forcer_mass: float) -> _HarmonicSizing:
    """Closed-form sizing for one harmonic, broadcast over arrays.

    With ``x_rel = F/(m_f w^2) - X_body`` and ``V = j w x_rel``, ``p(t) = -F(t) v(t)``
    has mean ``-Re(F conj V)/2`` and peak ``|F| |V| (1 + |cos phi|) / 2``.
    """
    F, w = np.asarray(force, dtype=complex), np.asarray(omega, dtype=float)
    rel = F / (forcer_mass * w ** 2) - np.asarray(body_displacement)
    V = 1j * w * rel
    FV = np.abs(F) * np.abs(V)
    with np.errstate(invalid="ignore", divide="ignore"):
        cos = np.where(FV > 0, np.real(F * np.conj(V)) / np.where(FV > 0, FV, 1.0), 0.0)
    return _HarmonicSizing(np.abs(F), np.abs(rel), np.abs(V), -0.5 * np.real(F * np.conj(V)),
                           0.5 * FV * (1.0 + np.abs(cos)))
