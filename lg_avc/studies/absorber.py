"""The two-mass model in steady state: the closed form of eq. 4.7, the mount, the
LM retuned as a tuned vibration absorber, and the driven forces at one PRA travel.

Masses ``M1`` (LM or absorber) and ``M2`` (LG), springs ``k1`` (LM to base),
``k2`` and damper ``c`` (LM to LG), spring ``k3`` and damper ``c3`` (LG to
base; Figure 4.1, eq. 4.1-4.5 with the optional mount damper). With forces
``f1`` on ``M1`` and ``f2`` on ``M2`` (N) and phasors ``x(t) = Re(X e^{j w t})``,
eq. 4.7 reads::

    [a11  a12] [Z1]   [f1]      a11 = k1 + k2 - M1 w^2 + j w c
    [a12  a22] [Z2] = [f2],     a12 = -(k2 + j w c)
                                a22 = k2 + k3 - M2 w^2 + j w (c + c3)

solved by Cramer's rule (``D = a11 a22 - a12^2`` is the characteristic
polynomial of eq. 4.8 at ``s = j w``); the force on the base is
``FT = k1 Z1 + (k3 + j w c3) Z2``. Every argument broadcasts, so a grid of
designs and frequencies is one numpy expression. ``k1 = 0`` is allowed: the LM
mass then hangs on the LG alone, an absorber.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy.constants import g as _STANDARD_GRAVITY

from lg_avc.core.avc import stiffness_matrix
from lg_avc.core.parameters import AVCParameters, get_case
from lg_avc.core.validation import NONNEGATIVE, POSITIVE, ParameterSet, array, checked, optional, param
from lg_avc.studies.actuator import InertialActuator, strategy_sizing
from lg_avc.studies.cancellation import operating_point
from lg_avc.studies.impact import ImpactProfile, impact_profile
from lg_avc.studies.transients import consistent_profile

__all__ = ["two_mass_response", "two_mass_poles", "model_arrays", "mount_frequency", "with_mount",
           "static_deflection", "Absorber", "tuned_absorber", "absorber_response",
           "mount_alone_response", "adaptive_absorber_response", "fair_case"]

#: Masses, a stiffness that must not vanish, the others; force phasors (complex).
_POSITIVE, _NONNEGATIVE, _PHASORS = array(gt=0), array(ge=0), array(dtype=complex)


@dataclasses.dataclass(frozen=True)
class _TwoMassResponse:
    """Phasors of the steady state: ``omega`` (rad/s), displacements ``z1``, ``z2``
    relative to the base (m) and the force on the base ``FT`` (N)."""

    omega: np.ndarray
    z1: np.ndarray
    z2: np.ndarray
    FT: np.ndarray

    @property
    def stroke(self) -> np.ndarray:
        """Deflection of the ``k2``-``c`` branch, ``z1 - z2`` (m): an absorber's stroke."""
        return self.z1 - self.z2


@checked(M1=_POSITIVE, M2=_POSITIVE, k1=_NONNEGATIVE, k2=_POSITIVE, k3=_POSITIVE,
         c=_NONNEGATIVE, c3=_NONNEGATIVE, omega=_NONNEGATIVE, f1=_PHASORS, f2=_PHASORS)
def two_mass_response(*, M1, M2, k1, k2, k3, c, c3=0.0, omega, f1=0.0, f2=1.0) -> _TwoMassResponse:
    """Steady state of eq. 4.5 (with the mount damper) under harmonic forces, eq. 4.7.

    Parameters
    ----------
    M1, M2 : array_like
        Masses, kg (> 0).
    k1, k2, k3 : array_like
        Stiffnesses, N/m (> 0; ``k1`` may be 0: an absorber on the LG alone).
    c, c3 : array_like
        Damping rates of the coupling and of the mount, N s/m (>= 0).
    omega : array_like
        Frequency, rad/s (>= 0).
    f1, f2 : array_like, complex
        Force phasors on ``M1`` and ``M2``, N (``f1 = -F1`` for the LM input, eq. 4.1).

    Returns
    -------
    response
        ``omega``, ``z1``, ``z2`` (m), ``FT`` (N) and ``stroke = z1 - z2`` (m),
        arrays of the broadcast shape.
    """
    w = np.asarray(omega, dtype=float)
    jw = 1j * w
    a11 = k1 + k2 - M1 * w ** 2 + jw * c
    a12 = -(k2 + jw * c)
    a22 = k2 + k3 - M2 * w ** 2 + jw * (c + c3)
    det = a11 * a22 - a12 * a12
    z1 = (a22 * f1 - a12 * f2) / det
    z2 = (a11 * f2 - a12 * f1) / det
    FT = k1 * z1 + (k3 + jw * c3) * z2
    return _TwoMassResponse(np.broadcast_to(w, np.broadcast(w, z1).shape), z1, z2, FT)


def two_mass_poles(*, M1, M2, k1, k2, k3, c, c3=0.0) -> np.ndarray:
    """Roots of ``det(M s^2 + C s + K)`` (eq. 4.8 with ``c3``), 1/s, vectorised.

    Arguments as in :func:`two_mass_response`; returns shape ``broadcast shape + (4,)``.
    """
    a4 = M1 * M2 + 0.0 * np.asarray(k3, dtype=float)
    a3 = M1 * (c + c3) + M2 * c
    a2 = M1 * (k2 + k3) + M2 * (k1 + k2) + c * c3
    a1 = c * (k1 + k3) + c3 * (k1 + k2)
    a0 = k1 * k2 + k1 * k3 + k2 * k3
    coeffs = np.stack(np.broadcast_arrays(a4, a3, a2, a1, a0), axis=-1).astype(float)
    companion = np.zeros(coeffs.shape[:-1] + (4, 4))
    companion[..., 0, :] = -coeffs[..., 1:] / coeffs[..., :1]
    companion[..., 1, 0] = companion[..., 2, 1] = companion[..., 3, 2] = 1.0
    return np.linalg.eigvals(companion)


def model_arrays(p: AVCParameters | str) -> dict[str, float]:
    """The model fields of ``p`` as keyword arguments of :func:`two_mass_response`."""
    p = get_case(p)
    return {name: getattr(p, name) for name in ("M1", "M2", "k1", "k2", "k3", "c", "c3")}


def mount_frequency(p: AVCParameters | str) -> float:
    """``omega_m = sqrt(k3/M2)``, rad/s: the LG on its mount alone (Appendix A)."""
    p = get_case(p)
    return math.sqrt(p.k3 / p.M2)


@checked(frequency=optional(POSITIVE), damping_ratio=NONNEGATIVE)
def with_mount(p: AVCParameters | str, frequency: float | None = None,
               damping_ratio: float = 0.0) -> AVCParameters:
    """``p`` with the mount set by its frequency (rad/s; default kept) and damping ratio.

    ``k3 = M2 omega_m^2``, ``c3 = 2 zeta_3 sqrt(k3 M2)``; the LM branch is kept.
    """
    p = get_case(p)
    k3 = p.k3 if frequency is None else p.M2 * frequency ** 2
    return p.replace(k3=k3, c3=2.0 * damping_ratio * math.sqrt(k3 * p.M2))


def static_deflection(p: AVCParameters | str, g: float = _STANDARD_GRAVITY) -> tuple[float, float]:
    """Sag of the LG under gravity ``g`` (m/s^2), m: ``(M2 g / k3, z2 of K^-1 (M1 g, M2 g))``.

    The first is the LG on its mount alone (``g / omega_m^2``), the second the
    model of eq. 4.5 with the LM hung on it.
    """
    p = get_case(p)
    z = np.linalg.solve(stiffness_matrix(p), [p.M1 * g, p.M2 * g])
    return p.M2 * g / p.k3, float(z[1])


@dataclasses.dataclass(frozen=True)
class Absorber(ParameterSet):
    """A mass on a spring and damper attached to the LG only (``k1 = 0``).

    Parameters
    ----------
    mass : float
        Absorber mass, kg (> 0); the LM's ``M1``.
    stiffness : float
        Absorber spring, N/m (> 0).
    damping : float
        Absorber damper, N s/m (>= 0).
    """

    mass: float = param(POSITIVE)
    stiffness: float = param(POSITIVE)
    damping: float = param(NONNEGATIVE, 0.0)

    @property
    def natural_frequency(self) -> float:
        """``sqrt(k/m)``, rad/s: the frequency it holds the LG still at when undamped."""
        return math.sqrt(self.stiffness / self.mass)

    @property
    def damping_ratio(self) -> float:
        """``c / (2 sqrt(k m))``."""
        return self.damping / (2.0 * math.sqrt(self.stiffness * self.mass))


@checked(omega=optional(POSITIVE), tuning=POSITIVE, damping_ratio=optional(NONNEGATIVE))
def tuned_absorber(p: AVCParameters | str, omega: float | None = None, *, tuning: float = 1.0,
                   damping_ratio: float | None = None) -> Absorber:
    """The LM branch retuned: ``k1 = 0``, ``k2 = M1 (tuning omega)^2``.

    Parameters
    ----------
    p : AVCParameters or str
        The LM mass ``M1`` and, by default, the damper ``c`` of Table 4.1.
    omega : float, optional
        Frequency to tune to, rad/s (default the cycle rate ``p.operating_frequency``).
    tuning : float
        Absorber frequency over ``omega`` (> 0).
    damping_ratio : float, optional
        ``c / (2 sqrt(k M1))`` (>= 0); default: keep Table 4.1's ``c``.
    """
    p = get_case(p)
    w = p.operating_frequency if omega is None else omega
    k = p.M1 * (tuning * w) ** 2
    c = p.c if damping_ratio is None else 2.0 * damping_ratio * math.sqrt(k * p.M1)
    return Absorber(p.M1, k, c)


def absorber_response(p: AVCParameters | str, absorber: Absorber, omega, f2=1.0) -> _TwoMassResponse:
    """Steady state of the LG on its mount (``M2``, ``k3``, ``c3`` of ``p``) with ``absorber``
    under the impact-force phasor ``f2`` (N; default per newton) at ``omega`` (rad/s)."""
    p = get_case(p)
    return two_mass_response(M1=absorber.mass, M2=p.M2, k1=0.0, k2=absorber.stiffness, k3=p.k3,
                             c=absorber.damping, c3=p.c3, omega=omega, f2=f2)


def mount_alone_response(p: AVCParameters | str, omega, f2=1.0) -> tuple[np.ndarray, np.ndarray]:
    """``(z2, FT)`` of the LG on its mount alone (Appendix A, eq. A.1, with ``c3``).

    ``z2 = f2 / (k3 - M2 w^2 + j w c3)``, ``FT = (k3 + j w c3) z2``; at the undamped
    resonance itself both are ``inf``.
    """
    p = get_case(p)
    w = np.asarray(omega, dtype=float)
    f2 = np.asarray(f2, dtype=complex)
    den = p.k3 - p.M2 * w ** 2 + 1j * w * p.c3
    resonant = den == 0
    safe = np.where(resonant, 1.0, den)
    z2 = np.where(resonant, np.inf, f2 / safe)
    return z2, np.where(resonant, np.inf, (p.k3 + 1j * w * p.c3) * f2 / safe)


@dataclasses.dataclass(frozen=True)
class _AdaptiveAbsorber:
    """An absorber retuned to each rate: its ``response``, its ``stiffness`` ``k(w) = m w^2``
    (N/m), the LM force that turns the fixed spring ``k0`` into ``k(w)``,
    ``emulation_force = (k(w) - k0)(z1 - z2)`` (N), and that force's peak power
    ``|F| |w (z1 - z2)| / 2`` (W; a spring force does no mean work)."""

    response: _TwoMassResponse
    stiffness: np.ndarray
    emulation_force: np.ndarray
    emulation_peak_power: np.ndarray


def adaptive_absorber_response(p: AVCParameters | str, absorber: Absorber, omega,
                               f2=1.0) -> _AdaptiveAbsorber:
    """Steady state of an absorber retuned to each frequency of ``omega`` (rad/s, quasi-static).

    The damper stays at ``absorber.damping``; ``absorber.stiffness`` is the fixed
    spring ``k0`` the emulation force is measured from.
    """
    p = get_case(p)
    w = np.asarray(omega, dtype=float)
    k = absorber.mass * w ** 2
    r = two_mass_response(M1=absorber.mass, M2=p.M2, k1=0.0, k2=k, k3=p.k3, c=absorber.damping,
                          c3=p.c3, omega=w, f2=f2)
    force = (k - absorber.stiffness) * r.stroke
    return _AdaptiveAbsorber(r, k, force, 0.5 * np.abs(force) * np.abs(w * r.stroke))


@dataclasses.dataclass(frozen=True)
class _FairCase:
    """One driven force at the fixed PRA travel, at the fundamental unless stated:
    the consistent ``profile``, its ``fundamental`` ``|A_1|`` (N), ``|FT|`` on the mount
    alone and with Table 4.1's LM branch (``ft_mount_alone``, ``ft_none``, N), the
    ``collocated`` canceller of every harmonic and the LM cancelling ``z2``
    (``lm_cancel_z2``, strategy (c)) sized by :func:`~lg_avc.studies.actuator.strategy_sizing`,
    and the stroke of the LM retuned as an absorber (``absorber_stroke``, m)."""

    profile: ImpactProfile
    fundamental: float
    ft_mount_alone: float
    ft_none: float
    collocated: object
    lm_cancel_z2: object
    absorber_stroke: float


def fair_case(case: str | AVCParameters, pra_mass: float, travel: float,
              actuator: InertialActuator = InertialActuator(), **profile_kw) -> _FairCase:
    """One Table 4.1 case driven by the force that moves the PRA (``pra_mass``, kg)
    through ``travel`` (m): base force and actuator effort.

    ``profile_kw`` go to :func:`lg_avc.studies.impact.impact_profile` (impact width,
    harmonics).
    """
    p = get_case(case)
    prof = consistent_profile(impact_profile(p, **profile_kw), pra_mass, travel)
    op = operating_point(p, prof)
    A1, w0 = prof.phasors()[0], prof.omega
    alone = abs(p.k3 / (p.k3 - p.M2 * w0 ** 2 + 1j * w0 * p.c3) * A1)
    tva = absorber_response(p, tuned_absorber(p), w0, f2=A1)
    return _FairCase(prof, abs(A1), alone, op["none"].amplitude("FT"),
                     strategy_sizing(op["collocated_all"], actuator),
                     strategy_sizing(op["cancel_z2"], actuator), abs(tva.stroke))
