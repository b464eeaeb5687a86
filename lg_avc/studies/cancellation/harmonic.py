"""Steady-state harmonic responses of the AVC plants as phasors per harmonic.

Phasors ``X`` stand for ``x(t) = Re(X exp(j h omega_0 t))``; ``F1`` is the
thesis's counter-force input (it acts as ``-F1`` on the LM mass, eq. 4.1), a
collocated counter-force ``Fc`` acts as ``+Fc`` on the engine block, like
``F2``.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping

import control as ct
import numpy as np

from lg_avc.core.arguments import STATE_SPACE_RULE, SYSTEM_RULE
from lg_avc.core.frequency import frequency_response
from lg_avc.core.parameters import CASE_RULE, AVCParameters, get_case
from lg_avc.core.validation import (
    FINITE,
    UnknownNameError,
    array,
    checked,
    instance,
    integer,
    optional,
    reject,
    text,
)
from lg_avc.studies.cancellation.impact import ImpactProfile, harmonic_signal
from lg_avc.studies.cancellation.plants import LOOP_OUTPUTS, avc_plant, collocated_plant

__all__ = ["relative_phase_deg", "HarmonicResponse", "harmonic_response",
    "closed_loop_harmonic_response", "channel"]


@checked(x=array(dtype=complex, ndim=0), reference=array(dtype=complex, ndim=0))
def relative_phase_deg(x, reference) -> float:
    """Phase of ``x`` relative to ``reference``, degrees, wrapped to (-180, 180].

    The wrap is explicit so that a phase of exactly 180 degrees prints as
    ``180`` whatever the sign of a rounding-level imaginary part.
    """
    angle = math.degrees(float(np.angle(complex(x) / complex(reference))))
    return 180.0 - ((180.0 - round(angle, 9)) % 360.0)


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

    @checked(name=text(), order=integer(ge=1))
    def amplitude(self, name: str, order: int = 1) -> float:
        """``|X_h|`` of one signal at one harmonic order."""
        index = self._index("amplitude", name, order)
        return float(np.abs(self.signals[name][index]))

    def _index(self, method: str, name: str, order: int, reference: str | None = None) -> int:
        """Index of ``order``; :class:`ParameterError` for an unknown signal or order."""
        owner = f"HarmonicResponse.{method}"
        for argument, signal in (("name", name), ("reference", reference)):
            if signal is not None and signal not in self.signals:
                reject(owner, argument, f"one of the signals {tuple(self.signals)}", signal,
                       UnknownNameError)
        index = np.flatnonzero(self.orders == order)
        if index.size == 0:
            reject(owner, "order", f"one of the orders {self.orders.tolist()}", order)
        return int(index[0])

    @checked(name=text(), reference=text(), order=integer(ge=1), sign=FINITE)
    def phase_deg(self, name: str, reference: str = "F2", order: int = 1,
                  sign: float = 1.0) -> float:
        """Phase of ``sign * name`` relative to ``reference`` at one order, degrees in (-180, 180].

        ``sign=-1`` gives the push of the LM input on the LM mass (``-F1``, eq. 4.1).
        """
        i = self._index("phase_deg", name, order, reference)
        return relative_phase_deg(sign * self.signals[name][i], self.signals[reference][i])

    @checked(name=text())
    def rms(self, name: str) -> float:
        """RMS over the cycle of the harmonic sum, ``sqrt(sum |X_h|^2 / 2)``."""
        self._index("rms", name, int(self.orders[0]))
        return float(np.sqrt(0.5 * np.sum(np.abs(self.signals[name]) ** 2)))

    @checked(name=text(), t=array())
    def waveform(self, name: str, t) -> np.ndarray:
        """Time series of one signal (the truncated harmonic sum)."""
        self._index("waveform", name, int(self.orders[0]))
        return harmonic_signal(self.signals[name], self.orders, self.omega, t)

    @checked(name=text(), points_per_cycle=integer(ge=2))
    def peak(self, name: str, points_per_cycle: int = 2048) -> float:
        """``max |x(t)|`` over one cycle, on a grid of ``points_per_cycle`` points."""
        self._index("peak", name, int(self.orders[0]))
        t = np.arange(points_per_cycle) * (2.0 * math.pi / self.omega) / points_per_cycle
        return float(np.max(np.abs(self.waveform(name, t))))


@checked(
    H=array(dtype=complex, finite=False),
    sys=SYSTEM_RULE,
    output=text(),
    input=text(),
)
def channel(H: np.ndarray, sys, output: str, input: str) -> np.ndarray:
    """The ``output <- input`` entries of a response ``H`` of ``sys`` (first two axes)."""
    for argument, name, labels in (("output", output, sys.output_labels),
                                   ("input", input, sys.input_labels)):
        if name not in labels:
            reject("channel", argument, f"one of the {argument}s of {sys.name!r}: {tuple(labels)}",
                   name, UnknownNameError)
    if H.ndim < 2 or H.shape[:2] != (sys.noutputs, sys.ninputs):
        reject("channel", "H", f"a response of {sys.name!r}, of shape ({sys.noutputs}, "
               f"{sys.ninputs}, ...)", H)
    return H[sys.output_index[output], sys.input_index[input]]


@checked(
    p=CASE_RULE,
    profile=instance(ImpactProfile),
    F1=optional(array(dtype=complex, ndim=1)),
    Fc=optional(array(dtype=complex, ndim=1)),
)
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
    F1 = zeros if F1 is None else F1
    Fc = zeros if Fc is None else Fc
    for name, value in (("F1", F1), ("Fc", Fc)):
        if value.shape != F2.shape:
            reject("harmonic_response", name, f"{F2.size} counter-force phasors (N), one per "
                   f"harmonic order 1..{profile.max_order}", value)
    plant = avc_plant(p)
    H = frequency_response(plant, w)
    out = {name: channel(H, plant, name, "F1") * F1 + channel(H, plant, name, "F2") * F2
           for name in ("z1", "z2", "FT")}
    if np.any(Fc != 0):
        colloc = collocated_plant(p)
        Hc = frequency_response(colloc, w)
        for name in ("z1", "z2", "FT"):
            out[name] = out[name] + channel(Hc, colloc, name, "Fc") * Fc
    return HarmonicResponse(profile.orders, profile.omega,
                            {"F2": F2, "F1": F1, "Fc": Fc, **out})


@checked(closed_loop=STATE_SPACE_RULE, profile=instance(ImpactProfile))
def closed_loop_harmonic_response(closed_loop: ct.StateSpace,
                                  profile: ImpactProfile) -> HarmonicResponse:
    """Steady state of a closed loop driven by the impact force.

    Parameters
    ----------
    closed_loop : control.StateSpace
        Input ``F2``; outputs ``z1``, ``z2``, ``FT`` and ``F1`` (for example
        ``CancellationLQRDesign.closed_loop()``).
    """
    missing = [n for n in LOOP_OUTPUTS if n not in closed_loop.output_labels]
    if "F2" not in closed_loop.input_labels or missing:
        reject("closed_loop_harmonic_response", "closed_loop", f"a closed loop with input 'F2' and "
               f"outputs {LOOP_OUTPUTS}", closed_loop.name)
    w = profile.frequencies
    F2 = profile.phasors()
    H = frequency_response(closed_loop, w)
    sig = {name: channel(H, closed_loop, name, "F2") * F2 for name in LOOP_OUTPUTS}
    return HarmonicResponse(profile.orders, profile.omega,
                            {"F2": F2, "Fc": np.zeros_like(F2), **sig})

