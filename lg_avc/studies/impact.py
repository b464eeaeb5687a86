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
from lg_avc.core.validation import POSITIVE, ParameterSet, checked, integer, param, real

__all__ = ["ImpactProfile", "impact_profile", "harmonic_signal", "harmonic_content"]


@dataclasses.dataclass(frozen=True)
class ImpactProfile(ParameterSet):
    """Idealised PRA impact force on the engine block over one cycle (eq. 3.6, 3.8).

    A train of half-sine pulses, one at each stroke end and of opposite sign::

        f(t) = +F sin(pi t / tau)           0   <= t < tau
             = -F sin(pi (t - T/2) / tau)   T/2 <= t < T/2 + tau
             = 0                            otherwise (period T)

    Zero mean and half-wave symmetry ``f(t + T/2) = -f(t)``: only odd harmonics.
    ``impact_width = 0.5`` gives the sinusoid ``F sin(omega_0 t)``.

    Parameters
    ----------
    amplitude : float
        Peak impact force ``F``, N (> 0).
    cycle_time : float
        PRA cycle ``T``, s (> 0).
    impact_width : float
        ``tau / T``, in (0, 0.5]; the default is a choice
        (:data:`lg_avc.assumptions.IMPACT_PROFILE`).
    max_order : int
        Highest harmonic order kept (>= 1).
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
        """Fourier phasors ``A_h`` (N), ``f(t) = sum_h Re(A_h e^{j h omega_0 t})``.

        One pulse has ``P(w) = F tau (2/pi) cos(w tau/2) e^{-j w tau/2} / (1 - x^2)``,
        ``x = w tau / pi`` (limit ``pi/4`` for the ratio at ``x = 1``); the
        alternating train has ``A_h = 4 P(h omega_0) / T`` for odd ``h``, 0 for even.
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
        """The exact pulse train ``f(t)``, N (not truncated); ``t`` in s."""
        T, tau, F = self.cycle_time, self.impact_width * self.cycle_time, self.amplitude
        s = np.mod(np.asarray(t, dtype=float), T)
        first = np.where(s < tau, F * np.sin(math.pi * s / tau), 0.0)
        s2 = s - 0.5 * T
        second = np.where((s2 >= 0.0) & (s2 < tau), -F * np.sin(math.pi * s2 / tau), 0.0)
        return first + second


@checked(p=OPERATING_CASE_RULE, impact_width=real(gt=0, le=0.5), max_order=integer(ge=1))
def impact_profile(p: AVCParameters | str, impact_width: float = IMPACT_PROFILE["impact_width"],
                   max_order: int = IMPACT_PROFILE["max_order"]) -> ImpactProfile:
    """The :class:`ImpactProfile` of a Table 4.1 case: peak ``|F2|``, cycle ``T``."""
    p = get_case(p)
    return ImpactProfile(amplitude=abs(p.F2), cycle_time=p.cycle_time,
                         impact_width=impact_width, max_order=max_order)


def harmonic_signal(phasors, orders, omega: float, t) -> np.ndarray:
    """``x(t) = sum_h Re(X_h e^{j h omega t})``; phasors of shape ``(..., H)``, ``t`` in s."""
    E = np.exp(1j * omega * np.outer(np.asarray(orders, dtype=float), np.atleast_1d(t)))
    return np.real(np.asarray(phasors) @ E)


def harmonic_content(samples, orders, samples_per_cycle: int) -> np.ndarray:
    """Phasors of periodic samples by a DFT over whole cycles (the inverse of
    :func:`harmonic_signal`): ``X_h = (2/N) sum_k x[k] e^{-j h 2 pi k / N_c}``.

    ``samples`` has shape ``(..., N)``, ``N`` a multiple of ``N_c = samples_per_cycle``,
    the first sample at ``t = 0``.
    """
    x = np.asarray(samples, dtype=float)
    k = np.arange(x.shape[-1])
    E = np.exp(-2j * np.pi * np.outer(k, np.asarray(orders, dtype=float)) / samples_per_cycle)
    return (2.0 / x.shape[-1]) * (x @ E)
