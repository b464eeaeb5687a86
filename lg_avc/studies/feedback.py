"""LQR state feedback with the LM force as control input (section 7.4,
"optimal control law"), optionally with an internal model of the cycle rate.

H-infinity output feedback with the LM force as control and the PRA force as
disturbance (section 7.4's "robust control theory").

Margins of a loop and robustness of a closed loop under one-at-a-time errors
in ``k1``, ``k2``, ``k3``, ``c``.

Every strategy at the operating point in one comparison: feedforward, FXLMS,
LQR, LQR with an internal model, H-infinity.
"""

from __future__ import annotations

import control as ct
import dataclasses
import math
import numpy as np
import scipy.linalg
from collections.abc import Sequence

from lg_avc.assumptions import HINF_WEIGHTS, LQR_WEIGHTS_AVC, MODEL_ERROR
from lg_avc.core.avc import AVC_STATES
from lg_avc.core.frequency import db_ratio, frequency_response, log_grid
from lg_avc.core.lti import riccati_residual as are_residual
from lg_avc.core.parameters import AVCParameters, CASE_RULE, OPERATING_CASE_RULE, get_case
from lg_avc.core.validation import GRID_RULE, POSITIVE, ParameterError, ParameterSet, SYSTEM_RULE, array, checked, choice, instance, integer, integers, optional, param, real
from lg_avc.studies.actuator import ActuatorSizing, InertialActuator, strategy_sizing
from lg_avc.studies.cancellation import HarmonicResponse, LOOP_OUTPUTS, PERTURBED_FIELDS, STRATEGY_LABELS, affine_family, affine_response, avc_plant, channel, check_factors, closed_loop_harmonic_response, collocated_plant, operating_point, perturbed_parameters
from lg_avc.studies.fxlms import FXLMSComparison
from lg_avc.studies.impact import ImpactProfile

__all__ = ["CancellationLQRWeights", "CancellationLQRDesign", "lqr_design", "lqr_residuals", "HinfWeights", "HinfDesign", "hinf_design", "LoopMargins", "loop_margins", "frequency_log_grid", "RobustnessRow", "closed_loop_sensitivity", "closed_loop_robustness", "FEEDBACK_LABELS", "StrategySummary", "compare_strategies"]


_STATE_OUTPUTS = list(AVC_STATES)


def _resonator(omega: float, orders: Sequence[int]) -> ct.StateSpace:
    """Internal model ``xi' = A_r xi + B_r z2``, an undamped oscillator per order."""
    blocks = [np.array([[0.0, h * omega], [-h * omega, 0.0]]) for h in orders]
    A = scipy.linalg.block_diag(*blocks)
    B = np.tile([[0.0], [1.0]], (len(orders), 1))
    names = [f"xi{h}_{k}" for h in orders for k in ("a", "b")]
    return ct.ss(A, B, np.eye(A.shape[0]), np.zeros((A.shape[0], 1)),
                 inputs=["z2"], outputs=names, states=names, name="internal_model")


@dataclasses.dataclass(frozen=True)
class CancellationLQRWeights(ParameterSet):
    """Weights of the LQR cost, as Bryson scales.

    ``J = int (z2/z2_scale)^2 + |xi|^2/internal_model_scale^2 + (F1/force_scale)^2 dt``.

    Parameters
    ----------
    z2_scale : float
        Acceptable LG displacement, m (> 0).
    force_scale : float
        Acceptable LM force, N (> 0).
    internal_model_scale : float or None
        Scale of the internal-model states (m s). ``None`` (default): plain LQR
        on the plant states. Otherwise the plant is augmented with an undamped
        oscillator at each ``internal_model_orders`` harmonic driven by ``z2``.
    internal_model_orders : tuple of int
        Harmonic orders of the internal model (default the fundamental).
    """

    z2_scale: float = param(POSITIVE, LQR_WEIGHTS_AVC["z2_scale"])
    force_scale: float = param(POSITIVE, LQR_WEIGHTS_AVC["force_scale"])
    internal_model_scale: float | None = param(optional(POSITIVE), None)
    internal_model_orders: tuple[int, ...] = param(integers(ge=1), (1,))


@dataclasses.dataclass(frozen=True)
class CancellationLQRDesign:
    """An LQR state-feedback design ``F1 = -K [x; xi]`` (``control.lqr``).

    Attributes
    ----------
    p : AVCParameters
        Nominal plant.
    omega : float
        Fundamental of the internal model, rad/s.
    weights : CancellationLQRWeights
    A, B : ndarray
        Design model (plant, augmented with the internal model if any); inputs F1.
    Q, R : ndarray
        Weights of the quadratic cost.
    K : ndarray, shape (1, n)
        State-feedback gain.
    S : ndarray
        Solution of the algebraic Riccati equation.
    poles : ndarray
        Closed-loop eigenvalues returned by ``control.lqr``.
    state_names : list of str
        Names of the design-model states (the signals fed back).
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

    def _blocks(self, p: AVCParameters) -> list:
        blocks = [avc_plant(p)]
        if self.has_internal_model:
            blocks.append(_resonator(self.omega, self.weights.internal_model_orders))
        blocks.append(ct.ss([], [], [], -self.K, inputs=self.state_names, outputs=["F1"],
                            name="lqr_gain"))
        return blocks

    @checked(p=optional(CASE_RULE))
    def closed_loop(self, p: AVCParameters | str | None = None) -> ct.StateSpace:
        """Closed loop ``F2 -> (z1, z2, FT, F1)`` on plant ``p`` (default nominal)."""
        p = self.p if p is None else get_case(p)
        return ct.interconnect(self._blocks(p), inplist=["F2"],
                               outlist=list(LOOP_OUTPUTS), inputs=["F2"],
                               outputs=list(LOOP_OUTPUTS), name="lqr_loop",
                               check_unused=False)

    def loop(self) -> ct.StateSpace:
        """Loop transfer ``L = K (sI - A)^{-1} B`` broken at the LM input."""
        return ct.ss(self.A, self.B, self.K, np.zeros((1, 1)), inputs=["F1"], outputs=["-F1"],
                     name="lqr_loop_transfer")


def _design_model(p: AVCParameters, omega: float, weights: CancellationLQRWeights) -> ct.StateSpace:
    """Plant (and internal model) with input F1 and all states as outputs."""
    blocks = [avc_plant(p)]
    outputs = list(_STATE_OUTPUTS)
    if weights.internal_model_scale is not None:
        res = _resonator(omega, weights.internal_model_orders)
        blocks.append(res)
        outputs += list(res.output_labels)
    sys = ct.interconnect(blocks, inplist=["F1"], outlist=outputs, inputs=["F1"],
                          outputs=outputs, name="lqr_design_model", check_unused=False)
    if not np.allclose(sys.C, np.eye(sys.nstates)) or np.any(sys.D):
        raise RuntimeError("design model outputs are not its states")  # pragma: no cover
    return sys


@checked(p=CASE_RULE, weights=instance(CancellationLQRWeights), omega=optional(POSITIVE))
def lqr_design(p: AVCParameters | str, weights: CancellationLQRWeights = CancellationLQRWeights(),
               omega: float | None = None) -> CancellationLQRDesign:
    """LQR with the LM force as control input (section 7.4, "optimal control law").

    Minimises ``int x'Qx + F1' R F1 dt`` (see :class:`CancellationLQRWeights`) with
    ``control.lqr`` (``method="scipy"``: for the augmented model the SLICOT
    solver returns a gain whose Riccati residual is of order 1 here, while
    SciPy's Schur solver meets the equation to rounding; see
    :func:`lqr_residuals`). The plain design feeds back the four plant
    states (an idealisation: all must be measured). With an internal model the
    gain also acts on ``xi``, the states of an undamped oscillator at the cycle
    rate driven by ``z2``; a stable closed loop then has a transmission zero of
    ``z2/F2`` at ``omega`` (internal-model principle).

    Parameters
    ----------
    p : AVCParameters or str
    weights : CancellationLQRWeights
    omega : float, optional
        Internal-model frequency, rad/s (default ``p.operating_frequency``).
    """
    p = get_case(p)
    if not isinstance(weights, CancellationLQRWeights):
        raise ParameterError(f"weights must be CancellationLQRWeights; got {type(weights).__name__}")
    omega = p.operating_frequency if omega is None else float(omega)
    model = _design_model(p, omega, weights)
    n = model.nstates
    q = np.zeros(n)
    q[_STATE_OUTPUTS.index("z2")] = 1.0 / weights.z2_scale ** 2
    if weights.internal_model_scale is not None:
        q[len(_STATE_OUTPUTS):] = 1.0 / weights.internal_model_scale ** 2
    Q = np.diag(q)
    R = np.array([[1.0 / weights.force_scale ** 2]])
    K, S, E = ct.lqr(model.A, model.B, Q, R, method="scipy")
    return CancellationLQRDesign(p, omega, weights, model.A, model.B, Q, R, np.asarray(K), np.asarray(S),
                     np.asarray(E), list(model.output_labels))


@checked(design=instance(CancellationLQRDesign))
def lqr_residuals(design: CancellationLQRDesign) -> tuple[float, float]:
    """Relative residuals of the LQR solution.

    Returns
    -------
    are : float
        :func:`lg_avc.core.riccati.riccati_residual` of ``A'S + SA - S B R^-1 B' S + Q``.
    gain : float
        ``||K - R^-1 B' S|| / ||K||``.
    """
    A, B, Q, R, S, K = design.A, design.B, design.Q, design.R, design.S, design.K
    return (are_residual(A, B, Q, R, S),
            float(np.linalg.norm(K - np.linalg.solve(R, B.T @ S)) / np.linalg.norm(K)))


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


#: A feedback design whose nominal controller is put on the perturbed plants.
_DESIGN = instance((CancellationLQRDesign, HinfDesign), "a CancellationLQRDesign or a HinfDesign")

@dataclasses.dataclass(frozen=True)
class LoopMargins:
    """Margins of a loop transfer ``L`` (negative-feedback form, return difference ``1 + L``).

    Attributes
    ----------
    gain_margin_up_db : float
        Smallest gain increase that destabilises, dB (``inf`` if none).
    gain_margin_down_db : float
        Smallest gain decrease that destabilises, dB (negative; ``-inf`` if none).
    phase_margin_deg : float
        Smallest phase margin over all gain crossovers, degrees (``inf`` if none).
    modulus_margin : float
        ``min |1 + L(j w)|`` on the frequency grid (distance to the critical point).
    modulus_frequency : float
        Where that minimum occurs, rad/s.
    """

    gain_margin_up_db: float
    gain_margin_down_db: float
    phase_margin_deg: float
    modulus_margin: float
    modulus_frequency: float


@checked(loop=SYSTEM_RULE, omega=optional(GRID_RULE))
def loop_margins(loop: ct.StateSpace, omega=None) -> LoopMargins:
    """Classical and modulus margins of ``loop``.

    Gain and phase margins come from every crossover found by
    ``control.stability_margins(..., returnall=True)`` (a lightly damped plant
    has several); the modulus margin is evaluated on ``omega`` (default
    1e-2 to 1e4 rad/s, 400 points per decade).
    """
    gm, pm, _, _, _, _ = ct.stability_margins(loop, returnall=True)
    gm = np.atleast_1d(np.asarray(gm, dtype=float))
    pm = np.atleast_1d(np.asarray(pm, dtype=float))
    gm = gm[np.isfinite(gm) & (gm > 0)]
    up = gm[gm > 1.0]
    down = gm[gm < 1.0]
    pm = pm[np.isfinite(pm)]
    omega = frequency_log_grid() if omega is None else np.asarray(omega, dtype=float)
    L = frequency_response(loop, omega)[0, 0]
    i = int(np.argmin(np.abs(1.0 + L)))
    return LoopMargins(
        20.0 * math.log10(up.min()) if up.size else math.inf,
        20.0 * math.log10(down.max()) if down.size else -math.inf,
        float(np.min(np.abs(pm))) if pm.size else math.inf,
        float(np.abs(1.0 + L[i])), float(omega[i]))


@checked(w_min=POSITIVE, w_max=POSITIVE, points_per_decade=integer(ge=1))
def frequency_log_grid(w_min: float = 1e-2, w_max: float = 1e4, points_per_decade: int = 400):
    """The default grid of the margin and norm checks, rad/s."""
    return log_grid(w_min, w_max, points_per_decade)


@dataclasses.dataclass(frozen=True)
class RobustnessRow:
    """One perturbed plant under a fixed controller.

    Attributes
    ----------
    label : str
        For example ``"k2 +20%"``.
    max_real_pole : float
        Largest real part of the closed-loop poles, 1/s (< 0: stable).
    attenuation_db : float
        ``20 log10 |z2_open / z2_closed|`` at the cycle rate on the perturbed plant.
    """

    label: str
    max_real_pole: float
    attenuation_db: float

    @property
    def stable(self) -> bool:
        return self.max_real_pole < 0.0


@checked(design=_DESIGN, field=choice(PERTURBED_FIELDS), factors=array(gt=0))
def closed_loop_sensitivity(design, field: str, factors) -> tuple[np.ndarray, np.ndarray]:
    """The nominal controller of ``design`` on plants with ``field`` scaled by ``factors``.

    The closed loop (``design.closed_loop``, an interconnection of plant and
    controller) is affine in the field (:func:`affine_family`), so all factors
    are evaluated in one vectorised call.

    Returns
    -------
    attenuation_db : ndarray
        ``20 log10 |z2_open / z2_closed|`` at ``design.omega`` on each perturbed plant.
    max_real_pole : ndarray
        Largest real part of the closed-loop poles, 1/s (< 0: stable).
    """
    cl0, ol0 = design.closed_loop(), avc_plant(design.p)
    fam_cl = affine_family(design.closed_loop, design.p, field, cl0)
    fam_ol = affine_family(avc_plant, design.p, field, ol0)
    w = [design.omega]
    Hc = affine_response(fam_cl, factors, w)[:, cl0.output_index["z2"], cl0.input_index["F2"], 0]
    Ho = affine_response(fam_ol, factors, w)[:, ol0.output_index["z2"], ol0.input_index["F2"], 0]
    (A, dA) = fam_cl[0]
    f = check_factors(factors) - 1.0
    poles = np.linalg.eigvals(A[None] + f[:, None, None] * dA[None])
    return db_ratio(Ho, Hc), np.max(poles.real, axis=1)


@checked(design=_DESIGN, fraction=real(gt=0, lt=1))
def closed_loop_robustness(design, fraction: float = MODEL_ERROR.value) -> list[RobustnessRow]:
    """The nominal controller of ``design`` on the one-at-a-time perturbed plants.

    Parameters
    ----------
    design : CancellationLQRDesign or HinfDesign
    fraction : float
        Relative error of ``k1``, ``k2``, ``k3``, ``c`` (0.2 = +/-20 %).

    Returns
    -------
    list of RobustnessRow
        The nominal plant first, then ``field -/+ fraction`` for each field.
    """
    factors = np.array([1.0, 1.0 - fraction, 1.0 + fraction])
    rows = []
    for field in PERTURBED_FIELDS:
        att, pole = closed_loop_sensitivity(design, field, factors)
        if not rows:
            rows.append(RobustnessRow("nominal", float(pole[0]), float(att[0])))
        for i, sign in ((1, -1), (2, 1)):
            rows.append(RobustnessRow(f"{field} {sign * 100 * fraction:+.0f}%", float(pole[i]),
                                      float(att[i])))
    return rows


#: Feedback strategies of :func:`compare_strategies`, key -> label.
FEEDBACK_LABELS: dict[str, str] = {
    "lqr": "LQR state feedback",
    "lqr_internal_model": "LQR + internal model of the cycle rate",
    "hinf": "H-infinity output feedback (z2 measured)",
}


@dataclasses.dataclass(frozen=True)
class StrategySummary:
    """One row of the comparison table (all from the model).

    Attributes
    ----------
    key : str
        Stable identifier: a key of :data:`STRATEGY_LABELS`, or ``"fxlms"``,
        ``"lqr"``, ``"lqr_internal_model"``, ``"hinf"`` (see :data:`FEEDBACK_LABELS`).
    strategy : str
        The label shown in tables.
    z2_fundamental_db : float
        Attenuation of ``z2`` at the cycle rate, dB (``inf``: exact).
    z2_total_db : float
        Attenuation of the RMS of ``z2`` over the harmonics 1..max_order, dB.
    ft_total_db : float
        Attenuation of the RMS of the transmitted force, dB (negative: larger).
    peak_force : float
        Peak counter-force over the cycle, N (LM ``F1`` or collocated ``Fc``).
    actuator : ActuatorSizing
        What the inertial actuator making the counter-force must deliver: its
        forcer's stroke, velocity and power, and whether they fit its limits
        (:func:`lg_avc.studies.cancellation.strategy_sizing`).
    worst_model_error_db : float or None
        Smallest ``z2`` attenuation at the cycle rate over the +/-20 % errors in
        ``k1``, ``k2``, ``k3``, ``c`` (``None`` where it does not apply).
    note : str
    """

    key: str
    strategy: str
    z2_fundamental_db: float
    z2_total_db: float
    ft_total_db: float
    peak_force: float
    actuator: ActuatorSizing
    worst_model_error_db: float | None
    note: str = ""


def _summary(key: str, name: str, base: HarmonicResponse, r: HarmonicResponse, worst, note="",
             force: str | None = None,
             actuator: InertialActuator = InertialActuator()) -> StrategySummary:
    if force is None:
        force = "Fc" if np.any(r.signals["Fc"] != 0) else "F1"
    return StrategySummary(
        key, name,
        db_ratio(base.signals["z2"][0], r.signals["z2"][0]),
        db_ratio(base.rms("z2"), r.rms("z2")),
        db_ratio(base.rms("FT"), r.rms("FT")),
        r.peak(force), strategy_sizing(r, actuator), worst, note)


@checked(
    p=OPERATING_CASE_RULE,
    profile=instance(ImpactProfile),
    fxlms=optional(instance(FXLMSComparison)),
    lqr=optional(instance(CancellationLQRDesign)),
    lqr_im=optional(instance(CancellationLQRDesign)),
    hinf=optional(instance(HinfDesign)),
    fraction=real(gt=0, lt=1),
    actuator=instance(InertialActuator),
)
def compare_strategies(p: AVCParameters | str, profile: ImpactProfile, *, fxlms=None,
                       lqr: CancellationLQRDesign | None = None, lqr_im: CancellationLQRDesign | None = None,
                       hinf: HinfDesign | None = None, fraction: float = MODEL_ERROR.value,
                       actuator: InertialActuator = InertialActuator()) -> list[StrategySummary]:
    """The comparison table: every strategy at the operating point.

    Parameters
    ----------
    p : AVCParameters or str
    profile : ImpactProfile
    fxlms : lg_avc.studies.cancellation.FXLMSComparison, optional
        FXLMS entry to include (:func:`lg_avc.studies.cancellation.fxlms_comparison`: steady
        state of the last simulated cycle, worst case over the perturbed plants).
    lqr, lqr_im, hinf : designs, optional
        Feedback designs to include.
    fraction : float
        Parameter error for the model-error column (0.2 = +/-20 %).
    actuator : InertialActuator
        The actuator every counter-force is sized for.

    Returns
    -------
    list of StrategySummary
        Feedforward strategies first (see :data:`STRATEGY_LABELS`), then FXLMS,
        LQR, LQR with internal model, H-infinity.
    """
    p = get_case(p)
    op = operating_point(p, profile)
    base = op["none"]
    perturbed = perturbed_parameters(p, fraction)

    w1 = [profile.omega]
    A1 = profile.phasors()[0]
    responses = []
    for _, q in perturbed:
        lm, colloc = avc_plant(q), collocated_plant(q)
        responses.append((frequency_response(lm, w1, "z2", "F1")[0],
                          frequency_response(lm, w1, "z2", "F2")[0],
                          frequency_response(colloc, w1, "z2", "Fc")[0]))

    def worst_feedforward(key):
        F1, Fc = op[key].signals["F1"][0], op[key].signals["Fc"][0]
        return float(min(db_ratio(g2 * A1, g1 * F1 + g2 * A1 + gc * Fc)
                         for g1, g2, gc in responses))

    rows = [_summary("none", STRATEGY_LABELS["none"], base, base, None, actuator=actuator)]
    for key in ("thesis", "cancel_z2", "cancel_z2_all", "cancel_ft", "collocated",
                "collocated_all"):
        rows.append(_summary(key, STRATEGY_LABELS[key], base, op[key], worst_feedforward(key),
                             actuator=actuator))
    if fxlms is not None:
        rows.append(_summary("fxlms", fxlms.label, base, fxlms.steady_state,
                             fxlms.worst_model_error_db, fxlms.note, force="F1",
                             actuator=actuator))
    for key, design in (("lqr", lqr), ("lqr_internal_model", lqr_im), ("hinf", hinf)):
        if design is None:
            continue
        robust = closed_loop_robustness(design, fraction)
        unstable = [r.label for r in robust if not r.stable]
        worst = min(r.attenuation_db for r in robust[1:]) if not unstable else -math.inf
        note = f"unstable for {', '.join(unstable)}" if unstable else "stable for every error"
        steady = closed_loop_harmonic_response(design.closed_loop(), profile)
        rows.append(_summary(key, FEEDBACK_LABELS[key], base, steady, worst, note,
                             actuator=actuator))
    return rows
