"""LQR state feedback with the LM force as control input (section 7.4,
"optimal control law"), optionally with an internal model of the cycle rate.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import control as ct
import numpy as np
import scipy.linalg

from lg_avc.assumptions import LQR_WEIGHTS_AVC
from lg_avc.core.avc import AVC_STATES
from lg_avc.core.parameters import CASE_RULE, AVCParameters, get_case
from lg_avc.core.riccati import riccati_residual as are_residual
from lg_avc.core.validation import (
    POSITIVE,
    ParameterError,
    ParameterSet,
    checked,
    instance,
    integers,
    optional,
    param,
)
from lg_avc.studies.cancellation.plants import LOOP_OUTPUTS, avc_plant

__all__ = ["CancellationLQRWeights", "CancellationLQRDesign", "lqr_design", "lqr_residuals"]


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

