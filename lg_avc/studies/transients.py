"""Transients the steady state hides: an exact simulation of a linear model under
sampled forces, the periodic state to start it from, the impact force consistent
with the PRA's travel, and the FXLMS canceller on an engine whose cycle rate drifts.

The simulation diagonalises the state matrix, ``A = V diag(s) V^-1``, and
integrates each mode ``q' = s q + b u`` exactly for an input that is linear
between samples (first-order hold)::

    q[k+1] = e^{s h} q[k] + b (a0 u[k] + a1 u[k+1]),
    a1 = (e^{s h} - 1 - s h) / (s^2 h),   a0 = (e^{s h} - 1)/s - a1,

a first-order recursion that ``scipy.signal.lfilter`` runs in compiled code, so
a lightly damped model (the in-phase mode of Table 4.1 decays over thousands of
seconds) accumulates no error.

Eq. 3.6 makes the impact force the PRA's inertia force, ``F = m_PRA x''``. For
the half-sine pulses of :class:`lg_avc.studies.impact.ImpactProfile` each impact
of width ``tau`` reverses the velocity ``V = F tau / (pi m)``, so the PRA coasts
at ``+/-V`` between impacts and travels ``V (T/2 - tau + 2 tau/pi)`` between its
turning points; the relation is linear in the force.
"""

from __future__ import annotations

import dataclasses

import control as ct
import numpy as np
import scipy.signal

from lg_avc.core.parameters import AVCParameters, get_case
from lg_avc.core.validation import POSITIVE, ParameterError, checked, reject
from lg_avc.studies.cancellation import avc_plant
from lg_avc.studies.fxlms import FXLMSSettings, discrete_paths, error_path, model_response
from lg_avc.studies.impact import ImpactProfile

__all__ = ["simulate_linear", "periodic_state", "pulse_travel", "consistent_profile",
           "simulate_tracking_fxlms"]


def simulate_linear(sys: ct.StateSpace, t, u, x0=None, *, states: bool = False) -> np.ndarray:
    """Response of a continuous state space to inputs sampled at uniform times.

    Exact for inputs linear between the samples (module docstring).

    Parameters
    ----------
    sys : control.StateSpace
        Continuous, with distinct eigenvalues, none at 0 (every model of the workbook).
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
    t = np.asarray(t, dtype=float)
    h = float((t[-1] - t[0]) / (t.size - 1)) if t.ndim == 1 and t.size > 1 else 0.0
    if not h > 0 or not np.allclose(np.diff(t), h, rtol=1e-9, atol=0):
        reject("simulate_linear", "t", "uniformly spaced, increasing sample times (s)", t)
    U = np.atleast_2d(np.asarray(u, dtype=float))
    if U.shape != (sys.ninputs, t.size):
        reject("simulate_linear", "u", f"an array of finite inputs of shape ({sys.ninputs}, "
               f"{t.size}) (inputs by samples)", u)
    A, B, C, D = (np.asarray(m, dtype=float) for m in (sys.A, sys.B, sys.C, sys.D))
    n = A.shape[0]
    x0 = np.zeros(n) if x0 is None else np.asarray(x0, dtype=float)
    s, V = np.linalg.eig(A)
    if not sys.isctime() or np.linalg.cond(V) > 1e10 or np.any(np.abs(s) * h < 1e-12):
        raise ParameterError("simulate_linear needs a continuous-time StateSpace with a "
                             "diagonalisable state matrix without eigenvalues at 0")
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


def periodic_state(sys: ct.StateSpace, omega: float, orders, input_phasors) -> np.ndarray:
    """The state at ``t = 0`` of the periodic steady state under harmonic inputs.

    ``x(0) = Re sum_h (j h omega I - A)^-1 B U_h`` with ``U_h`` the input phasors
    (shape (m, H)), ``omega`` the fundamental (rad/s) and ``orders`` the harmonic
    orders ``h``.
    """
    h = np.atleast_1d(np.asarray(orders, dtype=float))
    U = np.atleast_2d(np.asarray(input_phasors, dtype=complex))
    A, B = np.asarray(sys.A, dtype=float), np.asarray(sys.B, dtype=float)
    n = A.shape[0]
    M = 1j * h[:, None, None] * omega * np.eye(n)[None] - A[None]
    X = np.linalg.solve(M, (B @ U).T[:, :, None])[..., 0]
    return np.real(X.sum(axis=0))


def pulse_travel(profile: ImpactProfile, pra_mass: float) -> tuple[float, float]:
    """Travel (m) and coasting speed ``V`` (m/s) of a PRA of ``pra_mass`` (kg) driven by
    ``profile``, in closed form (module docstring)."""
    T, F = profile.cycle_time, profile.amplitude
    tau = profile.impact_width * T
    V = F * tau / (np.pi * pra_mass)
    return float(V * (0.5 * T - tau + 2.0 * tau / np.pi)), float(V)


@checked(pra_mass=POSITIVE, travel=POSITIVE)
def consistent_profile(profile: ImpactProfile, pra_mass: float, travel: float) -> ImpactProfile:
    """The same pulse shape with the peak force that moves the PRA (``pra_mass``, kg)
    through ``travel`` (m)."""
    implied = pulse_travel(profile, pra_mass)[0]
    return profile.replace(amplitude=profile.amplitude * travel / implied)


@dataclasses.dataclass(frozen=True)
class _TrackingRun:
    """One run of the phase-tracking canceller: sample times ``t`` (s); ``signals`` ``z1``,
    ``z2`` (m), ``FT``, ``F1``, ``u`` (N) with the canceller and ``open_z2``, ``open_FT``
    without any control; the ``weights`` at every sample (complex, (K, H), N); and
    ``model_phase_error_deg``, the nominal model's phase against the true path at the
    instantaneous rate ((K, H), deg: the quantity whose 90-degree limit decides convergence)."""

    t: np.ndarray
    signals: dict
    weights: np.ndarray
    model_phase_error_deg: np.ndarray


def _discrete_response(sys, z: np.ndarray, output: int) -> np.ndarray:
    """``C (z I - A)^-1 B + D`` of one output and the first input, for many ``z``."""
    A, B, C, D = sys.A, sys.B[:, 0], sys.C[output], sys.D[output, 0]
    M = z[..., None, None] * np.eye(A.shape[0]) - A
    X = np.linalg.solve(M, np.broadcast_to(B, z.shape + B.shape)[..., None])[..., 0]
    return X @ C + D


def _periodic_run(sys, t, omega0: float, phasor: complex, force) -> np.ndarray:
    """Outputs of ``sys`` (one input) from the periodic state under ``Re(A e^{j omega0 t})``."""
    x0 = periodic_state(sys, omega0, [1], [[phasor]])
    return simulate_linear(sys, t, force[None, :], x0)


def simulate_tracking_fxlms(p: AVCParameters | str, settings: FXLMSSettings, omega, theta,
                            phasor: complex, *, noise=0.0, seed: int = 0) -> list[_TrackingRun]:
    """The FXLMS canceller on engines whose cycle phases are the rows of ``theta``.

    The canceller is that of :mod:`lg_avc.studies.fxlms` with its reference
    ``e^{j h theta[k]}`` on the measured cycle phase (a tachometer) and its
    secondary-path model identified at the nominal ``omega_0``. The impact force
    is ``Re(phasor (omega/omega_0)^2 e^{j theta})`` (fixed PRA travel), simulated
    exactly from the periodic steady state at ``omega_0``; the weights start at zero.

    Parameters
    ----------
    p : AVCParameters or str
        The plant (its cycle time is the nominal one).
    settings : FXLMSSettings
    omega, theta : array_like, shape (R, K) or (K,)
        Cycle rate (rad/s) and phase (rad, 0 at the first sample) at ``k dt``,
        ``dt = T_0/N``, for each of ``R`` runs.
    phasor : complex
        The force's phasor at ``omega_0``, N.
    noise : float or array_like, shape (R,)
        RMS of white noise added to the error signal of each run (m or N).
    seed : int
        Seed of the noise.

    Returns
    -------
    list of runs
        Each with ``t``, ``signals``, ``weights`` and ``model_phase_error_deg``.
    """
    p = get_case(p)
    omega, theta = (np.atleast_2d(np.asarray(x, dtype=float)) for x in (omega, theta))
    if omega.shape != theta.shape or omega.ndim != 2 or omega.shape[1] < 2:
        raise ParameterError("omega and theta must be arrays of one shape (R, K), K >= 2")
    R, K = omega.shape
    noise = np.broadcast_to(np.asarray(noise, dtype=float), (R,))
    plant, S, Fe = discrete_paths(p, settings)
    path = error_path(S, Fe, settings.error)
    dt, w0 = S.dt, p.operating_frequency
    t = np.arange(K) * dt
    force = np.real(phasor * (omega / w0) ** 2 * np.exp(1j * theta))     # (R, K)
    F2_path = plant[:, plant.input_index["F2"]]
    open_plant = avc_plant(p)[:, plant.input_index["F2"]]
    primary = np.stack([_periodic_run(F2_path, t, w0, phasor, f) for f in force])
    open_loop = np.stack([_periodic_run(open_plant, t, w0, phasor, f) for f in force])
    rng = np.random.default_rng(seed)
    pe = primary[:, plant.output_index[settings.error]] + noise[:, None] * rng.standard_normal((R, K))
    orders = np.asarray(settings.orders, dtype=float)
    Shat = model_response(S, Fe, settings, w0)
    mu = 2.0 * settings.step / (settings.samples_per_cycle * np.abs(Shat) ** 2)
    E = np.exp(1j * theta[:, :, None] * orders)                         # (R, K, H)
    Rc = mu * np.conj(Shat * E)
    A, Bu, Bp = path.A, path.B[:, 0], path.B[:, 1]
    Ce, Du, Dp = path.C[0], path.D[0, 0], path.D[0, 1]
    x = np.zeros((R, path.nstates))
    W = np.zeros((R, orders.size), dtype=complex)
    states = np.empty((K, R, path.nstates))
    U = np.empty((K, R))
    weights = np.empty((K, R, orders.size), dtype=complex)
    for k in range(K):
        u = np.real(np.sum(W * E[:, k], axis=1))
        ef = x @ Ce + Du * u + Dp * pe[:, k]
        states[k], U[k], weights[k] = x, u, W
        x = x @ A.T + np.outer(u, Bu) + np.outer(pe[:, k], Bp)
        W = W - ef[:, None] * Rc[:, k]
    z = np.exp(1j * omega[:, :, None] * orders * dt)
    true = _discrete_response(S, z, S.output_index[settings.error]) * _discrete_response(Fe, z, 0)
    runs = []
    for r in range(R):
        Y = states[:, r] @ path.C[1:].T + U[:, r, None] * path.D[1:, 0][None]   # secondary part
        signals = {name: primary[r, i] + Y[:, i] for i, name in enumerate(S.output_labels)}
        signals["u"] = U[:, r].copy()
        for name in ("z2", "FT"):
            signals[f"open_{name}"] = open_loop[r, open_plant.output_index[name]]
        runs.append(_TrackingRun(t, signals, weights[:, r].copy(),
                                 np.degrees(np.angle(Shat / true[r]))))
    return runs
