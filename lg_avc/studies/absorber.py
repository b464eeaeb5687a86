"""The steady state of the two-mass model in closed form, vectorised over any
grid of parameters and frequencies, and the power balance over a cycle.

The model is Figure 4.1 with eq. 4.1-4.5 and the optional mount damper:
masses ``M1`` (LM or absorber) and ``M2`` (LG), springs ``k1`` (LM to base),
``k2`` and damper ``c`` (LM to LG), spring ``k3`` and damper ``c3`` (LG to
base). With forces ``f1`` on ``M1`` and ``f2`` on ``M2`` (N, positive along
``x``) and phasors ``x(t) = Re(X e^{j omega t})``, eq. 4.7 reads::

    [a11  a12] [Z1]   [f1]      a11 = k1 + k2 - M1 w^2 + j w c
    [a12  a22] [Z2] = [f2],     a12 = -(k2 + j w c)
                                a22 = k2 + k3 - M2 w^2 + j w (c + c3)

and Cramer's rule gives ``Z1 = (a22 f1 - a12 f2)/D``, ``Z2 = (a11 f2 - a12 f1)/D``,
``D = a11 a22 - a12^2`` (the characteristic polynomial of eq. 4.8 derived, at
``s = j w``). The force on the base is ``FT = k1 Z1 + (k3 + j w c3) Z2``. Every
argument broadcasts, so a design chart of thousands of designs and drift
points is one numpy expression. ``k1 = 0`` (a tuned absorber) is allowed
here, unlike in :class:`lg_avc.AVCParameters`, which describes Table 4.1.

Realistic mounts: the mount's frequency, damping and static deflection, and the
workbook's conclusions recomputed over decades of mount frequency.

The mount is ``k3`` (and the optional ``c3``) between the LG and the base.
Its frequency is ``omega_m = sqrt(k3 / M2)`` (the LG on its mount alone,
Appendix A), its damping ratio ``zeta_3 = c3 / (2 sqrt(k3 M2))``, and under
gravity it sags by ``M2 g / k3`` (the LG alone) or by the ``z2`` of
``K^-1 (M1 g, M2 g)`` with the LM hung on ``k1`` and ``k2`` (eq. 4.5).

The passive baseline: the LM branch retuned as a tuned vibration absorber,
Den Hartog's optimum, a brute-force band-optimal design, and an absorber whose
stiffness tracks the cycle rate.

With ``k1 = 0`` the LM mass ``m`` hangs on the LG alone through ``k`` and
``c``. By eq. 4.9d the LG response ``z2/F2`` has the numerator
``m s^2 + c s + k``, so an undamped absorber tuned to ``k = m omega_0^2`` holds
the LG still at ``omega_0`` and, with no spring to the base from ``m``, the
force on the base ``FT = (k3 + j w c3) z2`` vanishes with it. The absorber force
``k (z1 - z2)`` then equals ``-F2``: its stroke is ``|F2| / k``.

A fair comparison of the driven forces: 3BM, 5BM and 3BC at one PRA mass and
one PRA travel, by the force on the base and the actuator effort.

The thesis ranks the cases by the dB of ``z22`` per unit input, the unit being
each case's own printed force (Table 6.2), so the ranking mixes the plant with
three forces that move the PRA through 13, 6 and 37 mm. At a fixed travel
the force is set by the cycle rate alone (``|A_1| ~ m_PRA omega_0^2``), 3BM and
3BC, which share the cycle time, become the same engine, and the Table 4.1
rule (every stiffness ~ ``1/T^2``) makes the transmissibility at the cycle rate
the same for all three: the base force then scales as ``omega_0^2``.
"""

from __future__ import annotations

import dataclasses
import math
import numpy as np

from lg_avc.assumptions import ABSORBER_DESIGN
from lg_avc.core.avc import stiffness_matrix
from lg_avc.core.parameters import AVCParameters, CASE_RULE, OPERATING_CASE_RULE, get_case
from lg_avc.core.validation import FINITE, NONNEGATIVE, POSITIVE, ParameterSet, TRUTH_VALUES_RULE, array, checked, instance, optional, param, reject, unchanged
from lg_avc.studies.actuator import ActuatorSizing, InertialActuator, strategy_sizing
from lg_avc.studies.cancellation import operating_point
from lg_avc.studies.impact import ImpactProfile, impact_profile
from lg_avc.studies.transients import consistent_profile, pulse_travel

__all__ = ["TwoMassResponse", "two_mass_response", "two_mass_poles", "model_arrays", "mean_power", "dissipated_power", "STANDARD_GRAVITY", "mount_frequency", "mount_damping_ratio", "with_mount", "static_deflection", "MountSweep", "mount_sweep", "MountVerdict", "verdicts", "holding_ranges", "Absorber", "tuned_absorber", "DenHartog", "den_hartog", "absorber_response", "mount_alone_response", "reduction_db", "BandOptimum", "band_optimal_absorber", "den_hartog_search", "AdaptiveAbsorber", "adaptive_absorber_response", "band_edges", "FairCase", "fair_case"]


#: Masses (kg), a stiffness that must not vanish (N/m), and the others: real arrays.
_POSITIVE = array(gt=0)
_NONNEGATIVE = array(ge=0)
#: Force phasors (N) and velocity phasors (m/s): complex arrays (real ones become complex).
_PHASORS = array(dtype=complex)



@dataclasses.dataclass(frozen=True)
class TwoMassResponse:
    """Phasors of the steady state (arrays of the broadcast shape).

    Attributes
    ----------
    omega : ndarray
        Frequency, rad/s.
    z1, z2 : ndarray, complex
        Displacements of ``M1`` and ``M2`` relative to the base, m.
    FT : ndarray, complex
        Force on the base, ``k1 z1 + (k3 + j w c3) z2``, N.
    """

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
def two_mass_response(*, M1, M2, k1, k2, k3, c, c3=0.0, omega, f1=0.0, f2=1.0) -> TwoMassResponse:
    """Steady state of eq. 4.5 (with the mount damper) under harmonic forces.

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
        Force phasors on ``M1`` and ``M2``, N (``f1 = -F1`` for the thesis's LM
        input, eq. 4.1).

    Returns
    -------
    TwoMassResponse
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
    shape = np.broadcast(w, z1).shape
    return TwoMassResponse(np.broadcast_to(w, shape), z1, z2, FT)


@checked(M1=_POSITIVE, M2=_POSITIVE, k1=_NONNEGATIVE, k2=_POSITIVE, k3=_POSITIVE,
         c=_NONNEGATIVE, c3=_NONNEGATIVE)
def two_mass_poles(*, M1, M2, k1, k2, k3, c, c3=0.0) -> np.ndarray:
    """Roots of ``det(M s^2 + C s + K)`` (eq. 4.8 derived, with ``c3``), vectorised.

    Arguments as in :func:`two_mass_response` (arrays broadcast); returns the
    four poles of every parameter set, shape ``broadcast shape + (4,)``, 1/s.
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


@checked(p=CASE_RULE)
def model_arrays(p: AVCParameters | str) -> dict[str, float]:
    """The model fields of ``p`` as keyword arguments of :func:`two_mass_response`."""
    return {name: getattr(p, name) for name in ("M1", "M2", "k1", "k2", "k3", "c", "c3")}


@checked(force=_PHASORS, velocity=_PHASORS)
def mean_power(force, velocity) -> np.ndarray:
    """Mean power of a harmonic force on a harmonic velocity, ``Re(F conj(V))/2`` (W).

    Phasors in N and m/s; summed over the last axis for several harmonics
    (harmonics of different order do no mean work on each other).
    """
    return 0.5 * np.real(np.asarray(force) * np.conj(np.asarray(velocity)))


@checked(r=instance(TwoMassResponse), c=_NONNEGATIVE, c3=_NONNEGATIVE)
def dissipated_power(r: TwoMassResponse, c, c3=0.0) -> np.ndarray:
    """Mean power dissipated by the dampers over a cycle, W.

    ``c w^2 |z2 - z1|^2 / 2 + c3 w^2 |z2|^2 / 2``: in a periodic steady state it
    equals the mean power the forces put in (:func:`mean_power` of ``f1`` on
    ``j w z1`` plus ``f2`` on ``j w z2``), since the springs and masses store
    no net energy over a cycle.
    """
    w2 = np.asarray(r.omega) ** 2
    return 0.5 * w2 * (np.asarray(c) * np.abs(r.z2 - r.z1) ** 2 + np.asarray(c3) * np.abs(r.z2) ** 2)


#: Standard gravity, m/s^2 (for the static deflection).
STANDARD_GRAVITY = 9.80665


@checked(p=CASE_RULE)
def mount_frequency(p: AVCParameters | str) -> float:
    """``sqrt(k3/M2)``, rad/s: the LG on its mount alone (Appendix A)."""
    return math.sqrt(p.k3 / p.M2)


@checked(p=CASE_RULE)
def mount_damping_ratio(p: AVCParameters | str) -> float:
    """``c3 / (2 sqrt(k3 M2))`` (0 for the thesis's model)."""
    return p.c3 / (2.0 * math.sqrt(p.k3 * p.M2))


@checked(p=CASE_RULE, frequency=optional(POSITIVE), damping_ratio=NONNEGATIVE)
def with_mount(p: AVCParameters | str, frequency: float | None = None,
               damping_ratio: float = 0.0) -> AVCParameters:
    """``p`` with the mount set by its frequency (rad/s; default kept) and damping ratio.

    ``k3 = M2 omega_m^2``, ``c3 = 2 zeta_3 sqrt(k3 M2)``; the LM branch
    (``k1``, ``k2``, ``c``) is kept.
    """
    k3 = p.k3 if frequency is None else p.M2 * frequency ** 2
    return p.replace(k3=k3, c3=2.0 * damping_ratio * math.sqrt(k3 * p.M2))


@checked(p=CASE_RULE, g=POSITIVE)
def static_deflection(p: AVCParameters | str, g: float = STANDARD_GRAVITY) -> tuple[float, float]:
    """Sag of the LG under gravity, m: ``(M2 g / k3, z2 of K^-1 (M1 g, M2 g))``.

    The first is the LG on its mount alone (Appendix A), the second the model
    of eq. 4.5 with the LM hung on it.
    """
    z = np.linalg.solve(stiffness_matrix(p), [p.M1 * g, p.M2 * g])
    return p.M2 * g / p.k3, float(z[1])


@dataclasses.dataclass(frozen=True)
class MountSweep:
    """Quantities behind the workbook's conclusions, over mount frequencies.

    All arrays have shape ``(len(damping_ratios), len(frequencies))``; forces
    are per newton of impact force at the cycle rate ``omega_0`` of ``p``.

    Attributes
    ----------
    frequencies : ndarray
        Mount frequencies ``omega_m``, rad/s.
    damping_ratios : ndarray
        Mount damping ratios ``zeta_3``.
    mount_alone : ndarray
        ``|FT/F2|`` of the LG on its mount alone, dB.
    after_avc : ndarray
        ``|FT/F2|`` with the LM branch of Table 4.1 and no counter-force, dB.
    thesis_z2_db : ndarray
        Reduction of ``z2`` by the thesis's ``F1 = F2``, dB.
    cancel_z2_ft_db : ndarray
        Reduction of ``FT`` by the LM counter-force that cancels ``z2``, dB
        (negative: the base force grows).
    counter_force : ndarray
        ``|F1/F2|`` of that counter-force.
    absorber_ft_db : ndarray
        Reduction of ``FT`` against the mount alone by the LM branch retuned as
        an absorber at ``omega_0`` (Table 4.1's ``c``), dB.
    top_mode_ratio : ndarray
        ``omega_0`` over the higher natural frequency of eq. 4.5 (> 1: the
        engine runs above both resonances).
    decay_time : ndarray
        ``1 / min(-Re s)`` over the poles of eq. 4.5, s: how long a transient rings.
    """

    frequencies: np.ndarray
    damping_ratios: np.ndarray
    mount_alone: np.ndarray
    after_avc: np.ndarray
    thesis_z2_db: np.ndarray
    cancel_z2_ft_db: np.ndarray
    counter_force: np.ndarray
    absorber_ft_db: np.ndarray
    top_mode_ratio: np.ndarray
    decay_time: np.ndarray


@checked(p=OPERATING_CASE_RULE, frequencies=array(1, gt=0), damping_ratios=array(1, ge=0))
def mount_sweep(p: AVCParameters | str, frequencies, damping_ratios) -> MountSweep:
    """Recompute the workbook's conclusions for each mount (vectorised).

    The LM branch (``k1``, ``k2``, ``c``), the masses and the cycle rate of
    ``p`` are kept; ``k3 = M2 omega_m^2`` and ``c3 = 2 zeta_3 sqrt(k3 M2)``.
    """
    wm, zeta = frequencies, damping_ratios
    k3 = p.M2 * wm[None, :] ** 2
    c3 = 2.0 * zeta[:, None] * np.sqrt(k3 * p.M2)
    w0 = p.operating_frequency
    base = {**model_arrays(p), "k3": k3, "c3": c3}
    none = two_mass_response(**base, omega=w0)
    per_f1 = two_mass_response(**base, omega=w0, f1=-1.0, f2=0.0)      # per newton of F1
    thesis = per_f1.z2 + none.z2                                        # F1 = F2
    F1 = -none.z2 / per_f1.z2                                           # nulls z2
    cancel_ft = none.FT + F1 * per_f1.FT
    alone_ft = (k3 + 1j * w0 * c3) / (k3 + 1j * w0 * c3 - p.M2 * w0 ** 2)   # Appendix A
    a = tuned_absorber(p)
    tva = two_mass_response(M1=a.mass, M2=p.M2, k1=0.0, k2=a.stiffness, k3=k3, c=a.damping,
                            c3=c3, omega=w0)
    poles = two_mass_poles(M1=p.M1, M2=p.M2, k1=p.k1, k2=p.k2, k3=k3, c=p.c, c3=c3)
    top = np.max(np.abs(poles), axis=-1)
    return MountSweep(wm, zeta, -reduction_db(1.0, alone_ft), -reduction_db(1.0, none.FT),
                      reduction_db(none.z2, thesis), reduction_db(none.FT, cancel_ft),
                      np.abs(F1), reduction_db(alone_ft, tva.FT), w0 / top,
                      1.0 / np.min(-poles.real, axis=-1))


@dataclasses.dataclass(frozen=True)
class MountVerdict:
    """One conclusion of the workbook over the mounts of a :class:`MountSweep`.

    Attributes
    ----------
    conclusion : str
        The statement, as the workbook makes it for Table 4.1's mount.
    holds : ndarray of bool, shape of the sweep
        Where it holds.
    """

    conclusion: str
    holds: np.ndarray

    @checked(frequencies=array(1, gt=0))
    def range_held(self, frequencies) -> tuple[float, float]:
        """Lowest and highest mount frequency (rad/s) at which it holds for every
        damping ratio (``nan`` if nowhere); ``frequencies`` are those of the sweep."""
        ok = np.all(self.holds, axis=0)
        if frequencies.shape != ok.shape:
            reject("MountVerdict.range_held", "frequencies", f"the {ok.size} mount frequencies "
                   "of the sweep (rad/s)", frequencies)
        f = frequencies[ok]
        return (float(f.min()), float(f.max())) if f.size else (math.nan, math.nan)


@checked(s=instance(MountSweep), target_db=POSITIVE)
def verdicts(s: MountSweep, target_db: float = 20.0) -> list[MountVerdict]:
    """The conclusions of notebooks 07 and 10 tested on every mount of ``s``."""
    return [
        MountVerdict("the mount alone keeps |FT/F2| 20 dB or more below the impact force",
                s.mount_alone <= -target_db),
        MountVerdict("the engine runs above both natural frequencies", s.top_mode_ratio > 1.0),
        MountVerdict("F1 = F2 leaves z2 practically unchanged (within 1 dB)",
                np.abs(s.thesis_z2_db) < 1.0),
        MountVerdict("cancelling z2 through the LM raises the force on the base",
                s.cancel_z2_ft_db < 0.0),
        MountVerdict("the LM counter-force that cancels z2 exceeds the impact force tenfold",
                s.counter_force > 10.0),
        MountVerdict("the retuned absorber cuts FT by 20 dB or more against the mount alone",
                s.absorber_ft_db >= target_db),
        MountVerdict("a transient decays within a minute", s.decay_time <= 60.0),
    ]


@checked(frequencies=array(1), ok=TRUTH_VALUES_RULE)
def holding_ranges(frequencies, ok) -> list[tuple[float, float]]:
    """The contiguous runs of ``frequencies`` (ascending) where ``ok`` is true, as
    ``(first, last)`` pairs of grid frequencies."""
    f = frequencies
    if ok.shape != f.shape:
        reject("holding_ranges", "ok", f"an array of True/False of the shape of frequencies "
               f"{f.shape}", ok)
    edges = np.flatnonzero(np.diff(np.concatenate([[0], ok.astype(int), [0]])))
    return [(float(f[a]), float(f[b - 1])) for a, b in zip(edges[::2], edges[1::2])]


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
_PHASORS_absorber = array(dtype=complex)


@checked(p=CASE_RULE, absorber=instance(Absorber), omega=_FREQUENCIES, f2=_PHASORS_absorber)
def absorber_response(p: AVCParameters | str, absorber: Absorber, omega, f2=1.0) -> TwoMassResponse:
    """Steady state of the LG on its mount (``M2``, ``k3``, ``c3`` of ``p``) with ``absorber``.

    ``f2`` is the impact-force phasor, N (default 1: per newton).
    """
    return two_mass_response(M1=absorber.mass, M2=p.M2, k1=0.0, k2=absorber.stiffness, k3=p.k3,
                             c=absorber.damping, c3=p.c3, omega=omega, f2=f2)


@checked(p=CASE_RULE, omega=_FREQUENCIES, f2=_PHASORS_absorber)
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


@checked(p=CASE_RULE, absorber=instance(Absorber), omega=array(gt=0), f2=_PHASORS_absorber)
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


@dataclasses.dataclass(frozen=True)
class FairCase:
    """One driven force at the fixed PRA travel (forces at the fundamental unless stated).

    Attributes
    ----------
    case : str
    printed_travel : float
        PRA travel implied by the printed force and the impact profile, m.
    profile : ImpactProfile
        The profile scaled to the fixed travel.
    fundamental : float
        ``|A_1|`` of that profile, N.
    ft_mount_alone, ft_none : float
        ``|FT|`` at the fundamental on the mount alone and with Table 4.1's LM
        branch (no counter-force), N.
    collocated : ActuatorSizing
        The inertial actuator on the block cancelling every harmonic.
    lm_cancel_z2 : ActuatorSizing
        The LM counter-force cancelling ``z2`` at the fundamental (strategy (c)).
    absorber_stroke : float
        Stroke of the LM retuned as an absorber at the cycle rate, m (fundamental).
    """

    case: str
    printed_travel: float
    profile: ImpactProfile
    fundamental: float
    ft_mount_alone: float
    ft_none: float
    collocated: ActuatorSizing
    lm_cancel_z2: ActuatorSizing
    absorber_stroke: float


@checked(case=unchanged(OPERATING_CASE_RULE), pra_mass=POSITIVE, travel=POSITIVE,
         actuator=instance(InertialActuator))
def fair_case(case: str | AVCParameters, pra_mass: float, travel: float,
              actuator: InertialActuator = InertialActuator(), **profile_kw) -> FairCase:
    """Everything of :class:`FairCase` for one Table 4.1 case.

    ``profile_kw`` go to :func:`lg_avc.studies.cancellation.impact_profile`
    (impact width, harmonics).
    """
    p = get_case(case)
    printed = impact_profile(p, **profile_kw)
    prof = consistent_profile(printed, pra_mass, travel)
    op = operating_point(p, prof)
    A1 = prof.phasors()[0]
    w0 = prof.omega
    alone = abs(p.k3 / (p.k3 - p.M2 * w0 ** 2 + 1j * w0 * p.c3) * A1)
    tva = absorber_response(p, tuned_absorber(p), w0, f2=A1)
    return FairCase(case if isinstance(case, str) else "", pulse_travel(printed, pra_mass)[0], prof,
                    abs(A1), alone, op["none"].amplitude("FT"),
                    strategy_sizing(op["collocated_all"], actuator),
                    strategy_sizing(op["cancel_z2"], actuator), abs(tva.stroke))
