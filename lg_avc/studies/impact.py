"""The periodic impact force (section 3.3, eq. 3.6): an idealised train of
half-sine impacts at the two stroke ends, its Fourier phasors, and harmonic
signals built from or analysed into phasors.
"""

from __future__ import annotations

import dataclasses
import math
import numpy as np

from lg_avc.assumptions import IMPACT_PROFILE
from lg_avc.core.parameters import AVCParameters, OPERATING_CASE_RULE, get_case
from lg_avc.core.validation import POSITIVE, ParameterError, ParameterSet, array, checked, integer, param, real, reject, sequence

__all__ = ["ImpactProfile", "impact_profile", "harmonic_signal", "harmonic_content"]


@dataclasses.dataclass(frozen=True)
class ImpactProfile(ParameterSet):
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
        Not stated in the thesis; the default (:data:`lg_avc.assumptions.IMPACT_PROFILE`: one eighth of a cycle per
        impact, 27.5 ms for 3BM and 3BC, 17.5 ms for 5BM) is a choice.
    max_order : int
        Highest harmonic order kept in the Fourier series, >= 1.

    Raises
    ------
    ParameterError
        Naming the field and its valid range.
    """

    amplitude: float = param(POSITIVE)
    cycle_time: float = param(POSITIVE)
    impact_width: float = param(real(gt=0, le=0.5), IMPACT_PROFILE["impact_width"])
    max_order: int = param(integer(ge=1), IMPACT_PROFILE["max_order"])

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

    @checked(t=array())
    def force(self, t) -> np.ndarray:
        """The exact pulse train ``f(t)``, N (not truncated)."""
        t = np.asarray(t, dtype=float)
        T, tau, F = self.cycle_time, self.impact_width * self.cycle_time, self.amplitude
        s = np.mod(t, T)
        first = np.where(s < tau, F * np.sin(math.pi * s / tau), 0.0)
        s2 = s - 0.5 * T
        second = np.where((s2 >= 0.0) & (s2 < tau), -F * np.sin(math.pi * s2 / tau), 0.0)
        return first + second


@checked(p=OPERATING_CASE_RULE, impact_width=real(gt=0, le=0.5), max_order=integer(ge=1))
def impact_profile(p: AVCParameters | str, impact_width: float = IMPACT_PROFILE["impact_width"],
                   max_order: int = IMPACT_PROFILE["max_order"]) -> ImpactProfile:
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


@checked(phasors=array(dtype=complex), orders=sequence(integer(ge=0)), omega=POSITIVE, t=array())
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
    t = np.atleast_1d(t)
    if phasors.shape[-1:] != (len(orders),):
        reject("harmonic_signal", "phasors", f"an array whose last axis has one phasor per order "
               f"({len(orders)})", phasors)
    E = np.exp(1j * omega * np.outer(np.asarray(orders, dtype=float), t))
    return np.real(np.asarray(phasors) @ E)


@checked(samples=array(), orders=sequence(integer(ge=0)), samples_per_cycle=integer(ge=2))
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
    x = samples
    n = x.shape[-1] if x.ndim else 0
    if n == 0 or n % samples_per_cycle:
        reject("harmonic_content", "samples", f"a whole number of cycles of {samples_per_cycle} "
               "samples along the last axis", x)
    k = np.arange(n)
    E = np.exp(-2j * np.pi * np.outer(k, np.asarray(orders, dtype=float)) / samples_per_cycle)
    return (2.0 / n) * (x @ E)
