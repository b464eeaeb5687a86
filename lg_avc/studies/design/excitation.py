"""A consistent excitation: the PRA travel an impact-force profile implies, the
force consistent with a given travel, and how the impact width shapes it.

Eq. 3.6 makes the impact force the PRA's inertia force, ``F = m_PRA x''``, so a
force profile fixes the PRA's motion: ``X_h = A_h / (m_PRA (h omega_0)^2)`` at
each harmonic (up to the sign of the reaction), and the travel is the span of
``x(t)`` over a cycle. The relation is linear in the force, so the peak force
that moves the PRA through a given travel is the profile's peak times the
ratio of the travels. Whatever the impact width, the fundamental of the force
is then ``m_PRA omega_0^2`` times the fundamental of a motion that spans the
travel: between ``8/pi^2`` (a triangle wave, impacts infinitely short) and 1 (a
sinusoid) times ``m_PRA (travel/2) omega_0^2``.

For the half-sine pulses of :class:`lg_avc.studies.cancellation.ImpactProfile`
the motion is known in closed form: each impact of width ``tau`` reverses the
velocity ``V = F tau / (pi m)``, which is zero at mid-impact, so the PRA
coasts at ``+/-V`` between impacts and travels ::

    travel = (F tau / (pi m)) (T/2 - tau + 2 tau/pi)

between its turning points (``2 F / (m omega_0^2)`` for the sinusoid, ``tau = T/2``).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from lg_avc.core.validation import POSITIVE, Rule, array, checked, instance, integer
from lg_avc.studies.cancellation.impact import ImpactProfile, harmonic_signal

__all__ = ["pulse_travel", "PistonMotion", "piston_motion", "consistent_profile", "WidthSweep",
           "width_sweep"]


_PROFILE = instance(ImpactProfile)

#: Impact widths as fractions of the cycle, ``0 < tau/T <= 1/2``.
_WIDTHS = Rule("a 1-D array of impact widths in (0, 0.5] (fractions of a cycle)",
               array(1, gt=0, le=0.5).test)


@checked(profile=_PROFILE, pra_mass=POSITIVE)
def pulse_travel(profile: ImpactProfile, pra_mass: float) -> tuple[float, float]:
    """Travel (m) and coasting speed ``V`` (m/s) of the PRA, in closed form (module docstring)."""
    m = pra_mass
    T, F = profile.cycle_time, profile.amplitude
    tau = profile.impact_width * T
    V = F * tau / (np.pi * m)
    return float(V * (0.5 * T - tau + 2.0 * tau / np.pi)), float(V)


@dataclasses.dataclass(frozen=True)
class PistonMotion:
    """The PRA motion implied by an impact-force profile.

    Attributes
    ----------
    t : ndarray
        One cycle of sample times, s.
    x : ndarray
        PRA displacement about its mean, m.
    travel : float
        ``max x - min x``, m: the distance between the turning points.
    peak_velocity : float
        ``max |x'|``, m/s.
    """

    t: np.ndarray
    x: np.ndarray
    travel: float
    peak_velocity: float


@checked(profile=_PROFILE, pra_mass=POSITIVE, orders=integer(ge=1), samples=integer(ge=8))
def piston_motion(profile: ImpactProfile, pra_mass: float, *, orders: int = 201,
                  samples: int = 1024) -> PistonMotion:
    """PRA displacement ``x(t)`` whose inertia force is the profile (eq. 3.6).

    The harmonic sum converges like ``h^-3`` (the force's phasors fall like
    ``h^-1`` at most, divided by ``h^2``), so ``orders`` harmonics give the
    travel to about ``orders^-2``.

    Parameters
    ----------
    profile : ImpactProfile
    pra_mass : float
        Mass of the PRA, kg (> 0).
    orders : int
        Highest harmonic of the sum (>= 1; odd harmonics only contribute).
    samples : int
        Samples over the cycle (>= 8).
    """
    m = pra_mass
    full = profile.replace(max_order=orders)
    w = full.frequencies
    X = full.phasors() / (m * w ** 2)
    t = np.arange(samples) * profile.cycle_time / samples
    x = harmonic_signal(X, full.orders, full.omega, t)
    v = harmonic_signal(1j * w * X, full.orders, full.omega, t)
    return PistonMotion(t, x, float(x.max() - x.min()), float(np.max(np.abs(v))))


@checked(profile=_PROFILE, pra_mass=POSITIVE, travel=POSITIVE)
def consistent_profile(profile: ImpactProfile, pra_mass: float, travel: float) -> ImpactProfile:
    """The same pulse shape with the peak force that moves the PRA through ``travel`` (m)."""
    implied = pulse_travel(profile, pra_mass)[0]
    return profile.replace(amplitude=profile.amplitude * travel / implied)


@dataclasses.dataclass(frozen=True)
class WidthSweep:
    """Consistent profiles over impact widths (all arrays over ``widths``).

    Attributes
    ----------
    widths : ndarray
        Impact width over the cycle, ``tau/T``.
    peak_force : ndarray
        Peak impact force for the travel, N.
    fundamental : ndarray
        ``|A_1|``, N.
    harmonics : ndarray, shape (len(widths), H)
        ``|A_h|`` for ``h = 1..H``, N.
    reference : float
        ``m_PRA (travel/2) omega_0^2``, N: the sinusoid's force (width 1/2).
    """

    widths: np.ndarray
    peak_force: np.ndarray
    fundamental: np.ndarray
    harmonics: np.ndarray
    reference: float


@checked(profile=_PROFILE, pra_mass=POSITIVE, travel=POSITIVE, widths=_WIDTHS)
def width_sweep(profile: ImpactProfile, pra_mass: float, travel: float, widths) -> WidthSweep:
    """Peak force and harmonics of the consistent profile for each impact width."""
    rows = [consistent_profile(profile.replace(impact_width=float(w)), pra_mass, travel)
            for w in widths]
    H = np.array([np.abs(r.phasors()) for r in rows])
    reference = pra_mass * 0.5 * travel * profile.omega ** 2
    return WidthSweep(widths, np.array([r.amplitude for r in rows]), H[:, 0], H, reference)
