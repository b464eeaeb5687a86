"""H-infinity output feedback with the LM force as control and the PRA force as
disturbance (section 7.4's "robust control theory").
"""

from __future__ import annotations

import dataclasses

import control as ct
import numpy as np

from lg_avc.assumptions import HINF_WEIGHTS
from lg_avc.core.frequency import frequency_response
from lg_avc.core.parameters import CASE_RULE, AVCParameters, get_case
from lg_avc.core.validation import (
    POSITIVE,
    ParameterError,
    ParameterSet,
    checked,
    instance,
    optional,
    param,
    real,
)
from lg_avc.studies.cancellation.harmonic import channel
from lg_avc.studies.cancellation.plants import LOOP_OUTPUTS, avc_plant

__all__ = ["HinfWeights", "HinfDesign", "hinf_design"]


@dataclasses.dataclass(frozen=True)
class HinfWeights(ParameterSet):
    """Weights of the H-infinity design, in normalised units.

    Signals are normalised: ``z2`` by its open-loop amplitude at the cycle rate,
    ``F1`` by the amplitude of the ideal cancelling counter-force, ``F2`` by its
    amplitude. The generalised plant has inputs ``(w, n, u)`` (impact force,
    sensor noise, control) and outputs ``(W_p z2, W_u u, y)`` with
    ``y = z2 + W_n n`` and ``W_p(s) = floor + peak 2 z w0 s / (s^2 + 2 z w0 s + w0^2)``.

    Parameters
    ----------
    floor : float
        ``W_p`` away from the cycle rate (> 0): bounds the closed-loop ``z2``
        everywhere, including the resonances.
    peak : float
        Extra weight at ``w0`` (> 0): asks for ``|z2| <= gamma/(floor + peak)``
        there, in units of the open-loop amplitude.
    bandwidth : float
        Damping ratio ``z`` of the band-pass weight (> 0).
    effort : float
        ``W_u`` (> 0).
    noise : float
        ``W_n`` (> 0), sensor noise in units of the open-loop ``z2``.
    gamma_factor : float
        The controller is the central sub-optimal one at
        ``gamma = gamma_factor * gamma_opt`` (>= 1; 1 keeps
        ``control.hinfsyn``'s near-optimal controller).
    """

    floor: float = param(POSITIVE, HINF_WEIGHTS["floor"])
    peak: float = param(POSITIVE, HINF_WEIGHTS["peak"])
    bandwidth: float = param(POSITIVE, HINF_WEIGHTS["bandwidth"])
    effort: float = param(POSITIVE, HINF_WEIGHTS["effort"])
    noise: float = param(POSITIVE, HINF_WEIGHTS["noise"])
    gamma_factor: float = param(real(ge=1), HINF_WEIGHTS["gamma_factor"])


@dataclasses.dataclass(frozen=True)
class HinfDesign:
    """An H-infinity output-feedback design ``F1 = K(s) z2``.

    Attributes
    ----------
    p : AVCParameters
    omega : float
        Cycle rate the weights target, rad/s.
    weights : HinfWeights
    generalized_plant : control.StateSpace
        Normalised; inputs ``w``, ``n``, ``u``, outputs ``e_p``, ``e_u``, ``y``.
    controller_normalised : control.StateSpace
        ``y -> u``.
    controller : control.StateSpace
        Physical controller, input ``z2`` (m), output ``F1`` (N).
    gamma_opt : float
        Optimal gamma estimated by ``control.hinfsyn``.
    gamma : float
        The bound the returned controller guarantees.
    z_ref, F_ref : float
        Normalising displacement (m) and force (N).
    """

    p: AVCParameters
    omega: float
    weights: HinfWeights
    generalized_plant: ct.StateSpace
    controller_normalised: ct.StateSpace
    controller: ct.StateSpace
    gamma_opt: float
    gamma: float
    z_ref: float
    F_ref: float

    def generalized_closed_loop(self) -> ct.StateSpace:
        """``(w, n) -> (e_p, e_u)`` with the normalised controller (``control.interconnect``)."""
        return ct.interconnect([self.generalized_plant, self.controller_normalised],
                               inplist=["w", "n"], outlist=["e_p", "e_u"],
                               inputs=["w", "n"], outputs=["e_p", "e_u"], name="hinf_cl")

    @checked(p=optional(CASE_RULE))
    def closed_loop(self, p: AVCParameters | str | None = None) -> ct.StateSpace:
        """Closed loop ``F2 -> (z1, z2, FT, F1)`` on plant ``p`` (default nominal)."""
        p = self.p if p is None else get_case(p)
        return ct.interconnect([avc_plant(p), self.controller], inplist=["F2"],
                               outlist=list(LOOP_OUTPUTS), inputs=["F2"],
                               outputs=list(LOOP_OUTPUTS), name="hinf_loop",
                               check_unused=False)

    def loop(self) -> ct.StateSpace:
        """Loop transfer ``L = -K G_{z2,F1}`` broken at the LM input (negative-feedback form)."""
        G = avc_plant(self.p)
        G21 = ct.ss(G.A, G.B[:, [G.input_index["F1"]]], G.C[[G.output_index["z2"]]],
                    np.zeros((1, 1)), inputs=["F1"], outputs=["z2"], name="G21")
        return ct.series(G21, -self.controller)


def _weight(tf: ct.TransferFunction, inp: str, out: str, name: str) -> ct.StateSpace:
    sys = ct.ss(tf)
    return ct.ss(sys.A, sys.B, sys.C, sys.D, inputs=[inp], outputs=[out], name=name)


@checked(p=CASE_RULE, weights=instance(HinfWeights), omega=optional(POSITIVE))
def hinf_design(p: AVCParameters | str, weights: HinfWeights = HinfWeights(),
                omega: float | None = None) -> HinfDesign:
    """H-infinity design with the LM force as control and the PRA force as disturbance.

    The generalised plant (see :class:`HinfWeights`) is assembled with
    ``control.interconnect``; ``control.hinfsyn`` (SLICOT SB10AD through
    slycot) gives ``gamma_opt``. Its near-optimal controller comes from nearly
    singular Riccati equations (reciprocal condition numbers down to 1e-15
    here), so by default the central sub-optimal controller at
    ``gamma = gamma_factor * gamma_opt`` is computed by the same SLICOT routine
    (``job=4``: no gamma iteration).

    Parameters
    ----------
    p : AVCParameters or str
    weights : HinfWeights
    omega : float, optional
        Frequency to attenuate, rad/s (default ``p.operating_frequency``).
    """
    p = get_case(p)
    if not isinstance(weights, HinfWeights):
        raise ParameterError(f"weights must be HinfWeights; got {type(weights).__name__}")
    omega = p.operating_frequency if omega is None else float(omega)
    plant = avc_plant(p)
    H = frequency_response(plant, [omega])[..., 0]
    G22 = channel(H, plant, "z2", "F2")
    G21 = channel(H, plant, "z2", "F1")
    z_ref = float(abs(G22) * abs(p.F2))
    F_ref = float(abs(G22 / G21) * abs(p.F2))
    scale_in = ct.ss([], [], [], np.diag([F_ref, abs(p.F2)]), inputs=["u", "w"],
                     outputs=["F1", "F2"], name="scale_in")
    scale_out = ct.ss([], [], [], [[1.0 / z_ref]], inputs=["z2"], outputs=["zn"], name="scale_out")
    z, w0 = weights.bandwidth, omega
    Wp = _weight(ct.tf([weights.floor, (weights.floor + weights.peak) * 2 * z * w0,
                        weights.floor * w0 ** 2], [1.0, 2 * z * w0, w0 ** 2]), "zn", "e_p", "Wp")
    Wu = ct.ss([], [], [], [[weights.effort]], inputs=["u"], outputs=["e_u"], name="Wu")
    Wn = ct.ss([], [], [], [[weights.noise]], inputs=["n"], outputs=["ns"], name="Wn")
    sensor = ct.summing_junction(inputs=["zn", "ns"], output="y", name="sensor")
    P = ct.interconnect([scale_in, plant, scale_out, Wp, Wu, Wn, sensor],
                        inplist=["w", "n", "u"], outlist=["e_p", "e_u", "y"],
                        inputs=["w", "n", "u"], outputs=["e_p", "e_u", "y"],
                        name="generalized_plant", check_unused=False)
    K, _, gamma_opt, _ = ct.hinfsyn(P, 1, 1)
    gamma = float(gamma_opt)
    if weights.gamma_factor > 1.0:
        from slycot import sb10ad
        from slycot.exceptions import SlycotArithmeticError

        # SB10AD's admissibility test can reject a gamma slightly above its own
        # estimate of the optimum; back off geometrically until it accepts.
        for attempt in range(8):
            gamma = weights.gamma_factor ** (attempt + 1) * float(gamma_opt)
            try:
                out = sb10ad(P.nstates, P.ninputs, P.noutputs, 1, 1, gamma, P.A, P.B, P.C, P.D,
                             job=4)
                break
            except SlycotArithmeticError:
                continue
        else:  # pragma: no cover - not reached for the Table 4.1 cases
            raise RuntimeError(f"no admissible sub-optimal controller up to gamma = {gamma:.3g}")
        K = ct.ss(out[1], out[2], out[3], out[4])
    Kn = ct.ss(K.A, K.B, K.C, K.D, inputs=["y"], outputs=["u"],
               states=[f"k{i}" for i in range(K.nstates)], name="hinf_controller_normalised")
    Kp = ct.ss(K.A, K.B * (1.0 / z_ref), K.C * F_ref, K.D * (F_ref / z_ref), inputs=["z2"],
               outputs=["F1"], states=[f"k{i}" for i in range(K.nstates)], name="hinf_controller")
    return HinfDesign(p, omega, weights, P, Kn, Kp, float(gamma_opt), gamma, z_ref, F_ref)

