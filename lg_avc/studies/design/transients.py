"""Transients the steady state hides: an exact simulation of a linear model under
sampled forces, engine speed profiles (run-up, shut-down, drift), the impact
force at a varying cycle rate, a misfire, and the ringing they leave.

The simulation diagonalises the state matrix, ``A = V diag(s) V^-1``, and
integrates each mode ``q' = s q + b u`` exactly for an input that is linear
between samples (first-order hold)::

    q[k+1] = e^{s h} q[k] + b (a0 u[k] + a1 u[k+1]),
    a1 = (e^{s h} - 1 - s h) / (s^2 h),   a0 = (e^{s h} - 1)/s - a1,

a first-order recursion that ``scipy.signal.lfilter`` runs in compiled code, so
tens of thousands of samples of a lightly damped model cost milliseconds and
no error accumulates (the in-phase mode of Table 4.1 decays over thousands of
seconds).
"""

from __future__ import annotations

import dataclasses
import math

import control as ct
import numpy as np
import scipy.signal

from lg_avc.core.arguments import ROOTS_RULE, STATE_SPACE_RULE, TRUTH_VALUES_RULE
from lg_avc.core.validation import (
    FINITE,
    NONNEGATIVE,
    POSITIVE,
    ParameterError,
    Rule,
    array,
    checked,
    flag,
    instance,
    integer,
    optional,
    reject,
)
from lg_avc.studies.cancellation.impact import ImpactProfile

__all__ = ["simulate_linear", "periodic_state", "speed_ramp", "engine_force", "misfire_force",
           "Ringing", "ringing"]


#: Sample times of a simulation (s): 1-D, increasing, at least two.
_SAMPLE_TIMES = Rule("a 1-D array of at least two increasing sample times (s)",
                     array(ndim=1, increasing=True, min_size=2).test)


def _uniform(t) -> tuple[np.ndarray, float]:
    h = (t[-1] - t[0]) / (t.size - 1)
    if not np.allclose(np.diff(t), h, rtol=1e-9, atol=0):
        reject("simulate_linear", "t", "uniformly spaced, increasing sample times (s)", t)
    return t, float(h)


@checked(sys=STATE_SPACE_RULE, t=_SAMPLE_TIMES, u=array(), x0=optional(array(ndim=1)),
         states=flag())
def simulate_linear(sys: ct.StateSpace, t, u, x0=None, *, states: bool = False) -> np.ndarray:
    """Response of a continuous state space to inputs sampled at uniform times.

    Exact for inputs linear between the samples (module docstring).

    Parameters
    ----------
    sys : control.StateSpace
        Continuous, with distinct eigenvalues (every model of the workbook).
    t : array_like, shape (K,)
        Uniform sample times, s.
    u : array_like, shape (m, K) or (K,) for one input
        Inputs at ``t`` (units of the model's inputs).
    x0 : array_like, shape (n,), optional
        Initial state (default rest).
    states : bool
        Return the states instead of the outputs.

    Returns
    -------
    ndarray, shape (p, K) (outputs) or (n, K) (states)
    """
    if not sys.isctime():
        raise ParameterError("simulate_linear.sys must be a continuous-time StateSpace; got a "
                             f"discrete one (dt = {sys.dt})")
    t, h = _uniform(t)
    U = np.atleast_2d(np.asarray(u, dtype=float))
    if U.shape != (sys.ninputs, t.size):
        reject("simulate_linear", "u", f"an array of finite inputs of shape ({sys.ninputs}, "
               f"{t.size}) (inputs by samples)", u)
    A, B, C, D = (np.asarray(m, dtype=float) for m in (sys.A, sys.B, sys.C, sys.D))
    n = A.shape[0]
    x0 = np.zeros(n) if x0 is None else np.asarray(x0, dtype=float)
    s, V = np.linalg.eig(A)
    if np.linalg.cond(V) > 1e10 or np.any(np.abs(s) * h < 1e-12):
        raise ParameterError("simulate_linear needs a diagonalisable state matrix without "
                             "eigenvalues at 0")
    b = np.linalg.solve(V, B.astype(complex))          # (n, m)
    q0 = np.linalg.solve(V, x0.astype(complex))
    E = np.exp(s * h)
    a1 = (E - 1.0 - s * h) / (s ** 2 * h)
    a0 = (E - 1.0) / s - a1
    drive = b @ U                                       # (n, K): b u[k] per mode
    Q = np.empty((n, t.size), dtype=complex)
    for i in range(n):
        g = a0[i] * drive[i, :-1] + a1[i] * drive[i, 1:]   # input of step k -> k+1
        # y[k] = g[k] + E y[k-1] with y[-1] = q[0]: y[k] = q[k+1]
        rest, _ = scipy.signal.lfilter([1.0], [1.0, -E[i]], g, zi=[E[i] * q0[i]])
        Q[i, 0] = q0[i]
        Q[i, 1:] = rest
    X = np.real(V @ Q)
    return X if states else C @ X + D @ U


@checked(sys=STATE_SPACE_RULE, omega=POSITIVE, orders=array(gt=0),
         input_phasors=array(dtype=complex))
def periodic_state(sys: ct.StateSpace, omega: float, orders, input_phasors) -> np.ndarray:
    """The state at ``t = 0`` of the periodic steady state under harmonic inputs.

    ``x(0) = Re sum_h (j h omega I - A)^-1 B U_h`` with ``U_h`` the input phasors
    (shape (m, H), inputs as in ``sys``), ``omega`` the fundamental (rad/s) and
    ``orders`` the harmonic orders ``h`` (> 0).
    """
    h = np.atleast_1d(np.asarray(orders, dtype=float))
    U = np.atleast_2d(np.asarray(input_phasors, dtype=complex))
    A, B = np.asarray(sys.A, dtype=float), np.asarray(sys.B, dtype=float)
    if U.shape != (B.shape[1], h.size):
        raise ParameterError(f"input_phasors must have shape ({B.shape[1]}, {h.size})")
    n = A.shape[0]
    M = 1j * h[:, None, None] * omega * np.eye(n)[None] - A[None]
    X = np.linalg.solve(M, (B @ U).T[:, :, None])[..., 0]
    return np.real(X.sum(axis=0))


@checked(t=array(), omega_start=NONNEGATIVE, omega_end=NONNEGATIVE, t_start=FINITE,
         t_ramp=POSITIVE)
def speed_ramp(t, omega_start: float, omega_end: float, t_start: float, t_ramp: float
               ) -> tuple[np.ndarray, np.ndarray]:
    """A cycle rate ramped linearly from ``omega_start`` to ``omega_end`` (rad/s).

    Constant before ``t_start`` and after ``t_start + t_ramp`` (s). Returns the
    rate ``omega(t)`` (rad/s) and the cycle phase ``theta(t) = int_0^t omega``
    (rad), integrated in closed form.
    """
    tau = np.clip(t - t_start, 0.0, t_ramp)
    rate = (omega_end - omega_start) / t_ramp
    omega = omega_start + rate * tau
    theta = omega_start * np.minimum(t, t_start) + omega_start * tau + 0.5 * rate * tau ** 2 \
        + omega_end * np.maximum(t - t_start - t_ramp, 0.0)
    return omega, theta


@checked(profile=instance(ImpactProfile), omega=array(ge=0), theta=array())
def engine_force(profile: ImpactProfile, omega, theta) -> np.ndarray:
    """Impact force at a varying cycle rate: ``(omega/omega_0)^2 f(theta/omega_0)``, N.

    ``f`` is the profile's pulse train at its own cycle rate ``omega_0``, read at
    the cycle phase ``theta``; the factor ``(omega/omega_0)^2`` keeps the PRA's
    travel fixed (eq. 3.6: the force is the PRA's mass times its acceleration).
    """
    ratio = omega / profile.omega
    return ratio ** 2 * profile.force(theta / profile.omega)


@checked(profile=instance(ImpactProfile), t=array(), cycle=integer(ge=0),
         half=integer(ge=0, le=1))
def misfire_force(profile: ImpactProfile, t, cycle: int, half: int = 0) -> np.ndarray:
    """The steady pulse train with one impact missing, N.

    Parameters
    ----------
    profile : ImpactProfile
    t : array_like
        Times, s.
    cycle : int
        Index of the cycle (from 0) whose impact is missing (>= 0).
    half : {0, 1}
        The impact at the start of the cycle (0) or at mid-cycle (1).
    """
    T = profile.cycle_time
    start = (cycle + 0.5 * half) * T
    inside = (t >= start) & (t < start + profile.impact_width * T)
    return np.where(inside, 0.0, profile.force(t))


@dataclasses.dataclass(frozen=True)
class Ringing:
    """The transient part of a response against its steady state.

    Attributes
    ----------
    transient_peak : float
        ``max |y - y_steady|`` over the window (units of ``y``).
    steady_peak : float
        ``max |y_steady|`` over the window.
    ratio_db : float
        ``20 log10(transient_peak / steady_peak)``, dB.
    decay_time : float
        Time constant ``1 / min(-Re s)`` of the slowest mode, s (``nan`` if not given).
    """

    transient_peak: float
    steady_peak: float
    ratio_db: float
    decay_time: float = math.nan


def _window(value):
    if isinstance(value, slice):
        return value
    return TRUTH_VALUES_RULE.test(value)


#: Samples compared by :func:`ringing`.
_WINDOW = Rule("a slice or an array of True/False values", _window)


@checked(y=array(1), y_steady=array(1), window=optional(_WINDOW), poles=optional(ROOTS_RULE))
def ringing(y, y_steady, window=None, poles=None) -> Ringing:
    """How large the transient part ``y - y_steady`` is against the steady state.

    Parameters
    ----------
    y, y_steady : array_like, shape (K,)
    window : slice or boolean array, optional
        Samples compared (default all).
    poles : array_like, optional
        Poles of the model (1/s), for the decay time of the slowest mode.
    """
    ys = y_steady
    if y.shape != ys.shape:
        reject("ringing", "y_steady", f"a 1-D array of the shape of y {y.shape}", ys)
    sel = slice(None) if window is None else window
    tr, st = float(np.max(np.abs(y[sel] - ys[sel]))), float(np.max(np.abs(ys[sel])))
    decay = math.nan if poles is None else 1.0 / float(np.min(-np.real(poles)))
    with np.errstate(divide="ignore"):
        ratio = 20.0 * math.log10(tr / st) if st > 0 and tr > 0 else math.inf
    return Ringing(tr, st, ratio, decay)
