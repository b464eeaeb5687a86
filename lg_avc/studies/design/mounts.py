"""Realistic mounts: the mount's frequency, damping and static deflection, and the
workbook's conclusions recomputed over decades of mount frequency.

The mount is ``k3`` (and the optional ``c3``) between the LG and the base.
Its frequency is ``omega_m = sqrt(k3 / M2)`` (the LG on its mount alone,
Appendix A), its damping ratio ``zeta_3 = c3 / (2 sqrt(k3 M2))``, and under
gravity it sags by ``M2 g / k3`` (the LG alone) or by the ``z2`` of
``K^-1 (M1 g, M2 g)`` with the LM hung on ``k1`` and ``k2`` (eq. 4.5).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from lg_avc.core.arguments import TRUTH_VALUES_RULE
from lg_avc.core.avc import stiffness_matrix
from lg_avc.core.parameters import CASE_RULE, OPERATING_CASE_RULE, AVCParameters
from lg_avc.core.validation import (
    NONNEGATIVE,
    POSITIVE,
    array,
    checked,
    instance,
    optional,
    reject,
)
from lg_avc.studies.design.absorber import reduction_db, tuned_absorber
from lg_avc.studies.design.dynamics import model_arrays, two_mass_poles, two_mass_response

__all__ = ["STANDARD_GRAVITY", "mount_frequency", "mount_damping_ratio", "with_mount",
           "static_deflection", "MountSweep", "mount_sweep", "MountVerdict", "verdicts",
           "holding_ranges"]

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
