"""Feedback control of the impact force with the LM force as control input
(section 7.4): LQR state feedback, optionally with an internal model of the
cycle rate ("optimal control law"), and H-infinity output feedback from ``z2``
("robust control theory"), with the nominal designs evaluated on plants whose
stiffness or damping is wrong.
"""

from __future__ import annotations

import control as ct
import dataclasses
import numpy as np
import scipy.linalg
from collections.abc import Sequence

from lg_avc.assumptions import HINF_WEIGHTS, LQR_WEIGHTS_AVC
from lg_avc.core.avc import AVC_STATES
from lg_avc.core.frequency import db_ratio, frequency_response
from lg_avc.core.parameters import AVCParameters, CASE_RULE, get_case
from lg_avc.core.validation import POSITIVE, ParameterSet, checked, instance, integers, optional, param, real
from lg_avc.studies.cancellation import LOOP_OUTPUTS, avc_plant

__all__ = ["CancellationLQRWeights", "lqr_design", "HinfWeights", "hinf_design",
           "closed_loop_sensitivity"]


_STATE_OUTPUTS = list(AVC_STATES)


def _resonator(omega: float, orders: Sequence[int]) -> ct.StateSpace:
    """Internal model ``xi' = A_r xi + B_r z2``, an undamped oscillator per order."""
    A = scipy.linalg.block_diag(*[np.array([[0.0, h * omega], [-h * omega, 0.0]]) for h in orders])
    B = np.tile([[0.0], [1.0]], (len(orders), 1))
    names = [f"xi{h}_{k}" for h in orders for k in ("a", "b")]
    return ct.ss(A, B, np.eye(A.shape[0]), np.zeros((A.shape[0], 1)),
                 inputs=["z2"], outputs=names, states=names, name="internal_model")


@dataclasses.dataclass(frozen=True)
class CancellationLQRWeights(ParameterSet):
    """Bryson scales of the LQR cost ``J = int (z2/z2_scale)^2 + |xi|^2/internal_model_scale^2
    + (F1/force_scale)^2 dt``.

    Parameters
    ----------
    z2_scale : float
        Acceptable LG displacement, m (> 0).
    force_scale : float
        Acceptable LM force, N (> 0).
    internal_model_scale : float or None
        Scale of the internal-model states, m s; ``None``: plain LQR on the
        plant states, otherwise the plant is augmented with an undamped
        oscillator driven by ``z2`` at each ``internal_model_orders`` harmonic.
    internal_model_orders : tuple of int
    """

    z2_scale: float = param(POSITIVE, LQR_WEIGHTS_AVC["z2_scale"])
    force_scale: float = param(POSITIVE, LQR_WEIGHTS_AVC["force_scale"])
    internal_model_scale: float | None = param(optional(POSITIVE), None)
    internal_model_orders: tuple[int, ...] = param(integers(ge=1), (1,))


@dataclasses.dataclass(frozen=True)
class _CancellationLQRDesign:
    """An LQR state-feedback design ``F1 = -K [x; xi]`` (``control.lqr``).

    Attributes
    ----------
    p : AVCParameters
        Nominal plant.
    omega : float
        Fundamental of the internal model, rad/s.
    weights : CancellationLQRWeights
    A, B : ndarray
        Design model (plant, with the internal model if any), input F1.
    Q, R, K, S : ndarray
        Weights, gain and Riccati solution.
    poles : ndarray
        Closed-loop eigenvalues returned by ``control.lqr``.
    state_names : list of str
        The signals fed back.
    """

    p: AVCParameters
    omega: float
    weights: CancellationLQRWeights
    A: np.ndarray
    B: np.ndarray
    Q: np.ndarray
    R: np.ndarray
    K: np.ndarray
    S: np.ndarray
    poles: np.ndarray
    state_names: list

    @property
    def has_internal_model(self) -> bool:
        return self.weights.internal_model_scale is not None

    def closed_loop(self, p: AVCParameters | str | None = None) -> ct.StateSpace:
        """Closed loop ``F2 -> (z1, z2, FT, F1)`` on plant ``p`` (default nominal)."""
        blocks = [avc_plant(self.p if p is None else p)]
        if self.has_internal_model:
            blocks.append(_resonator(self.omega, self.weights.internal_model_orders))
        blocks.append(ct.ss([], [], [], -self.K, inputs=self.state_names, outputs=["F1"],
                            name="lqr_gain"))
        return ct.interconnect(blocks, inplist=["F2"], outlist=list(LOOP_OUTPUTS), inputs=["F2"],
                               outputs=list(LOOP_OUTPUTS), name="lqr_loop", check_unused=False)

    def loop(self) -> ct.StateSpace:
        """Loop transfer ``L = K (sI - A)^{-1} B`` broken at the LM input."""
        return ct.ss(self.A, self.B, self.K, np.zeros((1, 1)), inputs=["F1"], outputs=["-F1"],
                     name="lqr_loop_transfer")


@checked(p=CASE_RULE, weights=instance(CancellationLQRWeights), omega=optional(POSITIVE))
def lqr_design(p: AVCParameters | str, weights: CancellationLQRWeights = CancellationLQRWeights(),
               omega: float | None = None) -> _CancellationLQRDesign:
    """LQR with the LM force as control input (section 7.4, "optimal control law").

    ``control.lqr(..., method="scipy")``: for the augmented model SLICOT's
    gain misses the Riccati equation by order 1, SciPy's Schur solver meets it
    to rounding. The plain design feeds back the four plant states; with an
    internal model also ``xi``, so that a stable closed loop has a transmission
    zero of ``z2/F2`` at ``omega`` (default ``p.operating_frequency``, rad/s).
    """
    p = get_case(p)
    omega = p.operating_frequency if omega is None else float(omega)
    blocks, outputs = [avc_plant(p)], list(_STATE_OUTPUTS)
    if weights.internal_model_scale is not None:
        blocks.append(_resonator(omega, weights.internal_model_orders))
        outputs += list(blocks[-1].output_labels)
    model = ct.interconnect(blocks, inplist=["F1"], outlist=outputs, inputs=["F1"],
                            outputs=outputs, name="lqr_design_model", check_unused=False)
    assert np.allclose(model.C, np.eye(model.nstates)) and not np.any(model.D)  # outputs = states
    q = np.zeros(model.nstates)
    q[_STATE_OUTPUTS.index("z2")] = 1.0 / weights.z2_scale ** 2
    if weights.internal_model_scale is not None:
        q[len(_STATE_OUTPUTS):] = 1.0 / weights.internal_model_scale ** 2
    Q, R = np.diag(q), np.array([[1.0 / weights.force_scale ** 2]])
    K, S, E = ct.lqr(model.A, model.B, Q, R, method="scipy")
    return _CancellationLQRDesign(p, omega, weights, model.A, model.B, Q, R, np.asarray(K),
                                  np.asarray(S), np.asarray(E), list(model.output_labels))


@dataclasses.dataclass(frozen=True)
class HinfWeights(ParameterSet):
    """Weights of the H-infinity design, in normalised units.

    ``z2`` is normalised by its open-loop amplitude at the cycle rate, ``F1`` by
    the ideal cancelling counter-force, ``F2`` by its amplitude. The generalised
    plant maps ``(w, n, u)`` to ``(W_p z2, W_u u, y)``, ``y = z2 + W_n n``,
    ``W_p(s) = floor + peak 2 z w0 s / (s^2 + 2 z w0 s + w0^2)``.

    Parameters
    ----------
    floor : float
        ``W_p`` away from the cycle rate (> 0).
    peak : float
        Extra weight at ``w0`` (> 0): ``|z2| <= gamma/(floor + peak)`` there.
    bandwidth : float
        Damping ratio ``z`` of the band-pass (> 0).
    effort, noise : float
        ``W_u`` and ``W_n`` (> 0).
    gamma_factor : float
        The central sub-optimal controller at ``gamma_factor * gamma_opt`` (>= 1;
        1 keeps ``control.hinfsyn``'s near-optimal controller).
    """

    floor: float = param(POSITIVE, HINF_WEIGHTS["floor"])
    peak: float = param(POSITIVE, HINF_WEIGHTS["peak"])
    bandwidth: float = param(POSITIVE, HINF_WEIGHTS["bandwidth"])
    effort: float = param(POSITIVE, HINF_WEIGHTS["effort"])
    noise: float = param(POSITIVE, HINF_WEIGHTS["noise"])
    gamma_factor: float = param(real(ge=1), HINF_WEIGHTS["gamma_factor"])


@dataclasses.dataclass(frozen=True)
class _HinfDesign:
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
        ``z2`` (m) -> ``F1`` (N).
    gamma_opt, gamma : float
        ``control.hinfsyn``'s optimum and the bound the controller guarantees.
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
        """``(w, n) -> (e_p, e_u)`` with the normalised controller."""
        return ct.interconnect([self.generalized_plant, self.controller_normalised],
                               inplist=["w", "n"], outlist=["e_p", "e_u"],
                               inputs=["w", "n"], outputs=["e_p", "e_u"], name="hinf_cl")

    def closed_loop(self, p: AVCParameters | str | None = None) -> ct.StateSpace:
        """Closed loop ``F2 -> (z1, z2, FT, F1)`` on plant ``p`` (default nominal)."""
        return ct.interconnect([avc_plant(self.p if p is None else p), self.controller],
                               inplist=["F2"], outlist=list(LOOP_OUTPUTS), inputs=["F2"],
                               outputs=list(LOOP_OUTPUTS), name="hinf_loop", check_unused=False)

    def loop(self) -> ct.StateSpace:
        """Loop transfer ``L = -K G_{z2,F1}`` broken at the LM input (negative-feedback form)."""
        G = avc_plant(self.p)
        G21 = ct.ss(G.A, G.B[:, [G.input_index["F1"]]], G.C[[G.output_index["z2"]]],
                    np.zeros((1, 1)), inputs=["F1"], outputs=["z2"], name="G21")
        return ct.series(G21, -self.controller)


@checked(p=CASE_RULE, weights=instance(HinfWeights), omega=optional(POSITIVE))
def hinf_design(p: AVCParameters | str, weights: HinfWeights = HinfWeights(),
                omega: float | None = None) -> _HinfDesign:
    """H-infinity design with the LM force as control and the PRA force as disturbance.

    The generalised plant (:class:`HinfWeights`) is assembled with
    ``control.interconnect`` and ``control.hinfsyn`` (SLICOT SB10AD) gives
    ``gamma_opt``. Its near-optimal controller comes from nearly singular
    Riccati equations, so the central sub-optimal controller at
    ``gamma_factor * gamma_opt`` is computed by SB10AD with ``job=4``.
    ``omega`` is the frequency to attenuate (default ``p.operating_frequency``, rad/s).
    """
    p = get_case(p)
    omega = p.operating_frequency if omega is None else float(omega)
    plant = avc_plant(p)
    H = frequency_response(plant, [omega])[..., 0]
    i = plant.output_index["z2"]
    G22, G21 = H[i, plant.input_index["F2"]], H[i, plant.input_index["F1"]]
    z_ref = float(abs(G22) * abs(p.F2))
    F_ref = float(abs(G22 / G21) * abs(p.F2))
    scale_in = ct.ss([], [], [], np.diag([F_ref, abs(p.F2)]), inputs=["u", "w"],
                     outputs=["F1", "F2"], name="scale_in")
    scale_out = ct.ss([], [], [], [[1.0 / z_ref]], inputs=["z2"], outputs=["zn"], name="scale_out")
    z, w0 = weights.bandwidth, omega
    Wp = ct.ss(ct.tf([weights.floor, (weights.floor + weights.peak) * 2 * z * w0,
                      weights.floor * w0 ** 2], [1.0, 2 * z * w0, w0 ** 2]))
    Wp = ct.ss(Wp.A, Wp.B, Wp.C, Wp.D, inputs=["zn"], outputs=["e_p"], name="Wp")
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
    states = [f"k{i}" for i in range(K.nstates)]
    Kn = ct.ss(K.A, K.B, K.C, K.D, inputs=["y"], outputs=["u"], states=states,
               name="hinf_controller_normalised")
    Kp = ct.ss(K.A, K.B * (1.0 / z_ref), K.C * F_ref, K.D * (F_ref / z_ref), inputs=["z2"],
               outputs=["F1"], states=states, name="hinf_controller")
    return _HinfDesign(p, omega, weights, P, Kn, Kp, float(gamma_opt), gamma, z_ref, F_ref)


def _affine_family(builder, p: AVCParameters, field: str, nominal: ct.StateSpace):
    """``(X, dX)`` for ``X`` in A, B, C, D: the model with ``field`` scaled by ``f`` is
    ``X + (f - 1) dX`` (the equations of motion are linear in ``k1, k2, k3, c``)."""
    doubled = builder(p.replace(**{field: 2.0 * getattr(p, field)}))
    return tuple((getattr(nominal, n), getattr(doubled, n) - getattr(nominal, n)) for n in "ABCD")


def _affine_response(family, f: np.ndarray, omega) -> np.ndarray:
    """``C(f) (j w I - A(f))^{-1} B(f) + D(f)``, shape (factors, outputs, inputs, omega)."""
    (A, dA), (B, dB), (C, dC), (D, dD) = family
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    Af, Bf, Cf, Df = (X[None] + f[:, None, None] * dX[None]
                      for X, dX in ((A, dA), (B, dB), (C, dC), (D, dD)))
    M = 1j * w[None, :, None, None] * np.eye(A.shape[0])[None, None] - Af[:, None]
    X = np.linalg.solve(M, np.broadcast_to(Bf[:, None], M.shape[:2] + B.shape))
    return np.einsum("fij,fwjk->fikw", Cf, X) + Df[..., None]


def closed_loop_sensitivity(design, field: str, factors) -> tuple[np.ndarray, np.ndarray]:
    """The nominal controller of ``design`` on plants with ``field`` (a stiffness or the
    damping of Table 4.1: ``"k1"``, ``"k2"``, ``"k3"``, ``"c"``) scaled by each factor.

    The closed loop is affine in the field, so all factors are evaluated at once.

    Returns
    -------
    attenuation_db : ndarray
        ``20 log10 |z2_open / z2_closed|`` at ``design.omega`` on each perturbed plant.
    max_real_pole : ndarray
        Largest real part of the closed-loop poles, 1/s (< 0: stable).
    """
    f = np.atleast_1d(np.asarray(factors, dtype=float)) - 1.0
    cl, ol = design.closed_loop(), avc_plant(design.p)
    fam_cl = _affine_family(design.closed_loop, design.p, field, cl)
    fam_ol = _affine_family(avc_plant, design.p, field, ol)
    w = [design.omega]
    Hc = _affine_response(fam_cl, f, w)[:, cl.output_index["z2"], cl.input_index["F2"], 0]
    Ho = _affine_response(fam_ol, f, w)[:, ol.output_index["z2"], ol.input_index["F2"], 0]
    A, dA = fam_cl[0]
    poles = np.linalg.eigvals(A[None] + f[:, None, None] * dA[None])
    return db_ratio(Ho, Hc), np.max(poles.real, axis=1)
