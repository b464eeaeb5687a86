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
"""

from __future__ import annotations

import dataclasses

import numpy as np

from lg_avc.core.parameters import CASE_RULE, AVCParameters
from lg_avc.core.validation import array, checked, instance

#: Masses (kg), a stiffness that must not vanish (N/m), and the others: real arrays.
_POSITIVE = array(gt=0)
_NONNEGATIVE = array(ge=0)
#: Force phasors (N) and velocity phasors (m/s): complex arrays (real ones become complex).
_PHASORS = array(dtype=complex)

__all__ = ["TwoMassResponse", "two_mass_response", "two_mass_poles", "model_arrays",
           "mean_power", "dissipated_power"]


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
