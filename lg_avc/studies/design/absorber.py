"""The passive baseline: the LM branch retuned as a tuned vibration absorber,
Den Hartog's optimum, a brute-force band-optimal design, and an absorber whose
stiffness tracks the cycle rate.

With ``k1 = 0`` the LM mass ``m`` hangs on the LG alone through ``k`` and
``c``. By eq. 4.9d the LG response ``z2/F2`` has the numerator
``m s^2 + c s + k``, so an undamped absorber tuned to ``k = m omega_0^2`` holds
the LG still at ``omega_0`` and, with no spring to the base from ``m``, the
force on the base ``FT = (k3 + j w c3) z2`` vanishes with it. The absorber force
``k (z1 - z2)`` then equals ``-F2``: its stroke is ``|F2| / k``.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from lg_avc.assumptions import ABSORBER_DESIGN
from lg_avc.core.parameters import CASE_RULE, OPERATING_CASE_RULE, AVCParameters
from lg_avc.core.validation import (
    FINITE,
    NONNEGATIVE,
    POSITIVE,
    ParameterSet,
    array,
    checked,
    instance,
    optional,
    param,
    reject,
)
from lg_avc.studies.design.dynamics import TwoMassResponse, two_mass_response

__all__ = ["Absorber", "tuned_absorber", "DenHartog", "den_hartog", "absorber_response",
           "mount_alone_response", "reduction_db", "BandOptimum", "band_optimal_absorber",
           "den_hartog_search", "AdaptiveAbsorber", "adaptive_absorber_response", "band_edges"]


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


@checked(p=CASE_RULE, omega=optional(POSITIVE), tuning=POSITIVE,
         damping_ratio=optional(NONNEGATIVE))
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
    w = p.operating_frequency if omega is None else omega
    k = p.M1 * (tuning * w) ** 2
    c = p.c if damping_ratio is None else 2.0 * damping_ratio * math.sqrt(k * p.M1)
    return Absorber(p.M1, k, c)


@dataclasses.dataclass(frozen=True)
class DenHartog:
    """Den Hartog's optimum absorber on an undamped primary (fixed-point theory).

    Attributes
    ----------
    mass_ratio : float
        ``mu = m / M`` (absorber over primary).
    tuning : float
        Absorber over primary natural frequency, ``1 / (1 + mu)``.
    primary_damping_ratio : float
        ``c / (2 m Omega) = sqrt(3 mu / (8 (1 + mu)^3))``, Den Hartog's form,
        referred to the primary's natural frequency ``Omega``.
    damping_ratio : float
        The same damper referred to the absorber itself, ``c / (2 sqrt(k m))``
        ``= (1 + mu)`` times the above (the form :func:`tuned_absorber` takes).
    peak : float
        Largest ``|x k_primary / F|`` over frequency, ``sqrt(1 + 2/mu)``.
    """

    mass_ratio: float
    tuning: float
    primary_damping_ratio: float
    damping_ratio: float
    peak: float


@checked(mass_ratio=POSITIVE)
def den_hartog(mass_ratio: float) -> DenHartog:
    """Den Hartog's equal-peak tuning and damping for mass ratio ``mu`` (> 0)."""
    mu = mass_ratio
    zeta = math.sqrt(3.0 * mu / (8.0 * (1.0 + mu) ** 3))
    return DenHartog(mu, 1.0 / (1.0 + mu), zeta, (1.0 + mu) * zeta, math.sqrt(1.0 + 2.0 / mu))


#: Frequencies of a steady state (rad/s, >= 0), any shape.
_FREQUENCIES = array(ge=0)
#: Force phasors (N), any shape broadcasting with the frequencies.
_PHASORS = array(dtype=complex)


@checked(p=CASE_RULE, absorber=instance(Absorber), omega=_FREQUENCIES, f2=_PHASORS)
def absorber_response(p: AVCParameters | str, absorber: Absorber, omega, f2=1.0) -> TwoMassResponse:
    """Steady state of the LG on its mount (``M2``, ``k3``, ``c3`` of ``p``) with ``absorber``.

    ``f2`` is the impact-force phasor, N (default 1: per newton).
    """
    return two_mass_response(M1=absorber.mass, M2=p.M2, k1=0.0, k2=absorber.stiffness, k3=p.k3,
                             c=absorber.damping, c3=p.c3, omega=omega, f2=f2)


@checked(p=CASE_RULE, omega=_FREQUENCIES, f2=_PHASORS)
def mount_alone_response(p: AVCParameters | str, omega, f2=1.0) -> tuple[np.ndarray, np.ndarray]:
    """``(z2, FT)`` of the LG on its mount alone (Appendix A, eq. A.1, with ``c3``).

    ``z2 = f2 / (k3 - M2 w^2 + j w c3)``, ``FT = (k3 + j w c3) z2``; at the undamped
    resonance itself (``c3 = 0``, ``w`` exactly ``sqrt(k3/M2)``) both are returned as
    ``inf``: the response is unbounded.
    """
    w = np.asarray(omega, dtype=float)
    den = p.k3 - p.M2 * w ** 2 + 1j * w * p.c3
    mount = p.k3 + 1j * w * p.c3
    resonant = den == 0
    safe = np.where(resonant, 1.0, den)
    z2 = np.where(resonant, np.inf, f2 / safe)
    return z2, np.where(resonant, np.inf, mount * f2 / safe)


@checked(reference=array(dtype=complex, finite=False), value=array(dtype=complex, finite=False))
def reduction_db(reference, value) -> np.ndarray:
    """``20 log10 |reference / value|``, dB (positive: a reduction), vectorised.

    Real or complex amplitudes; an infinite one (an undamped resonance) or a zero
    one (a cancelled response) gives ``+-inf``.
    """
    with np.errstate(divide="ignore"):
        return 20.0 * np.log10(np.abs(reference) / np.abs(value))


@dataclasses.dataclass(frozen=True)
class BandOptimum:
    """Result of a brute-force min-max search over absorber designs.

    Attributes
    ----------
    absorber : Absorber
        The best design.
    tuning : float
        Its natural frequency over the reference frequency.
    worst : float
        The objective at the optimum (the largest ``|FT/F2|`` over the band, or
        the Den Hartog peak).
    objective : ndarray, shape (n_tunings, n_zetas)
        The objective of every design searched.
    tunings, damping_ratios : ndarray
        The grid searched.
    """

    absorber: Absorber
    tuning: float
    worst: float
    objective: np.ndarray
    tunings: np.ndarray
    damping_ratios: np.ndarray


#: A search grid of tunings (absorber over reference frequency, > 0) and of damping ratios.
_TUNINGS = array(1, gt=0)
_DAMPING_RATIOS = array(1, ge=0)


def _grid(tunings, damping_ratios):
    if tunings is None:
        tunings = np.linspace(ABSORBER_DESIGN["tuning_min"], ABSORBER_DESIGN["tuning_max"],
                              ABSORBER_DESIGN["tunings"])
    if damping_ratios is None:
        damping_ratios = np.concatenate([[0.0], np.geomspace(ABSORBER_DESIGN["zeta_min"],
                                         ABSORBER_DESIGN["zeta_max"], ABSORBER_DESIGN["zetas"])])
    return np.asarray(tunings, dtype=float), np.asarray(damping_ratios, dtype=float)


@checked(p=OPERATING_CASE_RULE, band=array(1, gt=0), tunings=optional(_TUNINGS),
         damping_ratios=optional(_DAMPING_RATIOS), mass=optional(POSITIVE))
def band_optimal_absorber(p: AVCParameters | str, band, *, tunings=None, damping_ratios=None,
                          mass: float | None = None) -> BandOptimum:
    """The absorber that minimises the largest ``|FT/F2|`` over a band (brute force).

    Den Hartog's min-max principle applied to the band of cycle rates the
    engine runs at rather than to every frequency: every design of the grid
    (tuning ``x omega_0``, damping ratio ``zeta``) is evaluated on every frequency
    of ``band`` in one vectorised expression.

    Parameters
    ----------
    p : AVCParameters or str
        The LG, its mount and the cycle rate (``M1`` is the absorber mass).
    band : array_like
        Frequencies the engine may run at, rad/s.
    tunings, damping_ratios : array_like, optional
        The grid (default :data:`lg_avc.assumptions.ABSORBER_DESIGN`).
    mass : float, optional
        Absorber mass, kg (default ``p.M1``).
    """
    x, zeta = _grid(tunings, damping_ratios)
    m = p.M1 if mass is None else mass
    k = m * (x[:, None, None] * p.operating_frequency) ** 2
    c = 2.0 * zeta[None, :, None] * np.sqrt(k * m)
    r = two_mass_response(M1=m, M2=p.M2, k1=0.0, k2=k, k3=p.k3, c=c, c3=p.c3,
                          omega=band[None, None, :])
    objective = np.max(np.abs(r.FT), axis=-1)
    i, j = np.unravel_index(int(np.argmin(objective)), objective.shape)
    best = Absorber(m, float(k[i, 0, 0]), float(c[i, j, 0]))
    return BandOptimum(best, float(x[i]), float(objective[i, j]), objective, x, zeta)


@checked(mass_ratio=POSITIVE, tunings=_TUNINGS, damping_ratios=_DAMPING_RATIOS,
         frequencies=array(1, gt=0))
def den_hartog_search(mass_ratio: float, *, tunings, damping_ratios, frequencies) -> BandOptimum:
    """Brute-force min-max of the classical problem Den Hartog solved in closed form.

    An undamped primary (mass 1 kg, stiffness 1 N/m) with an absorber of mass
    ``mu`` attached, force on the primary: minimise the largest
    ``|x k / F|`` over ``frequencies`` (rad/s, around the primary's 1 rad/s) on
    the grid of tunings and damping ratios.
    """
    mu = mass_ratio
    x, zeta = _grid(tunings, damping_ratios)
    w = frequencies
    k = mu * x[:, None, None] ** 2
    c = 2.0 * zeta[None, :, None] * np.sqrt(k * mu)
    r = two_mass_response(M1=mu, M2=1.0, k1=0.0, k2=k, k3=1.0, c=c, omega=w[None, None, :])
    objective = np.max(np.abs(r.z2), axis=-1)
    i, j = np.unravel_index(int(np.argmin(objective)), objective.shape)
    best = Absorber(mu, float(k[i, 0, 0]), float(c[i, j, 0]))
    return BandOptimum(best, float(x[i]), float(objective[i, j]), objective, x, zeta)


@dataclasses.dataclass(frozen=True)
class AdaptiveAbsorber:
    """An absorber whose stiffness follows the cycle rate, ``k(w) = m w^2``.

    Attributes
    ----------
    response : TwoMassResponse
        Steady state at each frequency with the stiffness retuned to it.
    stiffness : ndarray
        ``k(w)``, N/m.
    emulation_force : ndarray, complex
        The LM force that turns the fixed spring ``k0`` into ``k(w)``,
        ``(k(w) - k0)(z1 - z2)``, N: an internal force between the LM and the
        LG, if the stiffness change is made by the LM rather than by a
        variable spring.
    emulation_peak_power : ndarray
        Its peak power ``|F| |w (z1 - z2)| / 2`` (a spring force does no mean work), W.
    """

    response: TwoMassResponse
    stiffness: np.ndarray
    emulation_force: np.ndarray
    emulation_peak_power: np.ndarray


@checked(p=CASE_RULE, absorber=instance(Absorber), omega=array(gt=0), f2=_PHASORS)
def adaptive_absorber_response(p: AVCParameters | str, absorber: Absorber, omega,
                               f2=1.0) -> AdaptiveAbsorber:
    """Steady state of an absorber retuned to each frequency in ``omega`` (quasi-static).

    The damper stays at ``absorber.damping``; ``absorber.stiffness`` is the fixed
    spring ``k0`` the emulation force is measured from.
    """
    w = omega
    k = absorber.mass * w ** 2
    r = two_mass_response(M1=absorber.mass, M2=p.M2, k1=0.0, k2=k, k3=p.k3, c=absorber.damping,
                          c3=p.c3, omega=w, f2=f2)
    force = (k - absorber.stiffness) * r.stroke
    return AdaptiveAbsorber(r, k, force, 0.5 * np.abs(force) * np.abs(w * r.stroke))


@checked(omega=array(ndim=1, ge=0, increasing=True), reduction=array(ndim=1, finite=False),
         target_db=FINITE, center=POSITIVE)
def band_edges(omega, reduction, target_db: float, center: float) -> tuple[float, float]:
    """The band around ``center`` over which ``reduction >= target_db`` without a gap.

    Parameters
    ----------
    omega : array_like, ascending, rad/s
    reduction : array_like
        Reduction (dB) at each frequency (``+-inf`` allowed).
    target_db : float
    center : float
        A frequency inside the band, rad/s.

    Returns
    -------
    (lower, upper) : grid frequencies, rad/s (``nan`` if ``center`` misses the target).
    """
    w = omega
    if reduction.shape != w.shape:
        reject("band_edges", "reduction", f"an array of the shape of omega {w.shape} (dB)",
               reduction)
    ok = reduction >= target_db
    i = int(np.argmin(np.abs(w - center)))
    if not ok[i]:
        return math.nan, math.nan
    lo, hi = i, i
    while lo > 0 and ok[lo - 1]:
        lo -= 1
    while hi < w.size - 1 and ok[hi + 1]:
        hi += 1
    return float(w[lo]), float(w[hi])
