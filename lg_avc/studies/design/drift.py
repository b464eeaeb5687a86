"""The cycle rate drifting: a drift-and-jitter speed profile, the filtered-x LMS
canceller whose reference follows the measured cycle phase, and the per-cycle
reduction of any simulated signal against the uncontrolled engine.

The canceller is that of :mod:`lg_avc.studies.cancellation.fxlms` (one complex
weight per referenced harmonic, normalised step, the LM's velocity loop and
the error high-pass) with two differences that a drifting engine forces:

* the reference is ``e^{j h theta[k]}`` with ``theta`` the engine's measured
  cycle phase (a tachometer), not ``h omega_0 k dt``; the sampling stays at the
  nominal ``dt = T_0 / N``;
* the secondary-path model ``S^_h`` stays the one identified at the nominal
  ``omega_0``, so that at another rate its phase error is what the plant's
  phase has changed by.

The impact force acts in continuous time: its contribution to every output is
simulated exactly (:func:`lg_avc.studies.design.simulate_linear`) from the
periodic steady state at ``omega_0``, and sensor noise may be added to the error.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from lg_avc.assumptions import DRIFT_SCENARIO
from lg_avc.core.arguments import PHASOR_RULE, TIMES_RULE
from lg_avc.core.parameters import OPERATING_CASE_RULE, AVCParameters
from lg_avc.core.validation import (
    NONNEGATIVE,
    POSITIVE,
    ParameterError,
    ParameterSet,
    array,
    checked,
    instance,
    integer,
    param,
    real,
    reject,
)
from lg_avc.studies.cancellation.fxlms import (
    FXLMSSettings,
    discrete_paths,
    error_path,
    model_response,
)
from lg_avc.studies.cancellation.plants import avc_plant
from lg_avc.studies.design.transients import periodic_state, simulate_linear

__all__ = ["DriftScenario", "drifting_speed", "harmonic_force", "TrackingRun",
           "simulate_tracking_fxlms", "cycle_rms", "cycle_reduction_db", "band_fraction"]


@dataclasses.dataclass(frozen=True)
class DriftScenario(ParameterSet):
    """A cycle rate that drifts slowly and jitters from cycle to cycle.

    ``omega(t) = omega_0 (1 + a sin(2 pi t / P) + j_n)`` with ``j_n`` drawn once
    per nominal cycle ``n`` from a normal distribution (``numpy`` generator
    seeded with ``seed``).

    Parameters
    ----------
    amplitude : float
        Drift ``a`` as a fraction of ``omega_0`` (0 <= a < 1).
    period : float
        Drift period ``P``, s (> 0).
    jitter : float
        RMS of ``j_n`` (>= 0).
    duration : float
        Simulated time, s (> 0).
    noise : float
        RMS of the white sensor noise added to the canceller's error, as a
        fraction of the RMS of the uncontrolled error signal (>= 0).
    seed : int
        Seed of the jitter and the noise (>= 0).
    """

    amplitude: float = param(real(ge=0, lt=1), DRIFT_SCENARIO["amplitude"])
    period: float = param(POSITIVE, DRIFT_SCENARIO["period"])
    jitter: float = param(NONNEGATIVE, DRIFT_SCENARIO["jitter"])
    duration: float = param(POSITIVE, DRIFT_SCENARIO["duration"])
    noise: float = param(NONNEGATIVE, DRIFT_SCENARIO["noise"])
    seed: int = param(integer(ge=0), DRIFT_SCENARIO["seed"])


@checked(scenario=instance(DriftScenario), omega0=POSITIVE, t=TIMES_RULE)
def drifting_speed(scenario: DriftScenario, omega0: float, t) -> tuple[np.ndarray, np.ndarray]:
    """Cycle rate ``omega(t)`` (rad/s) and phase ``theta(t)`` (rad, 0 at ``t[0]``).

    The phase is the trapezoidal integral of the rate on ``t`` (uniform, s, from
    ``t >= 0``).
    """
    T0 = 2.0 * math.pi / omega0
    cycle = np.floor((t - t[0]) / T0).astype(int)
    rng = np.random.default_rng(scenario.seed)
    jitter = scenario.jitter * rng.standard_normal(int(cycle.max()) + 1)
    omega = omega0 * (1.0 + scenario.amplitude * np.sin(2.0 * math.pi * t / scenario.period)
                      + jitter[cycle])
    theta = np.concatenate([[0.0], np.cumsum(0.5 * (omega[1:] + omega[:-1]) * np.diff(t))])
    return omega, theta


@checked(phasor=PHASOR_RULE, omega0=POSITIVE, omega=array(ge=0), theta=array())
def harmonic_force(phasor: complex, omega0: float, omega, theta) -> np.ndarray:
    """``Re(A (omega/omega_0)^2 e^{j theta})``, N: one harmonic of the impact force
    at a varying rate (rad/s, >= 0) and cycle phase (rad), its amplitude growing as
    ``omega^2`` (fixed PRA travel)."""
    return np.real(phasor * (omega / omega0) ** 2 * np.exp(1j * theta))


@dataclasses.dataclass(frozen=True)
class TrackingRun:
    """A simulated run of the phase-tracking canceller.

    Attributes
    ----------
    t : ndarray
        Sample times, s.
    signals : dict of str to ndarray
        ``z1``, ``z2`` (m), ``FT``, ``F1`` (N) with the canceller, ``u`` (LM
        command, N), and ``open_z2``, ``open_FT``: the same engine without any
        control (no velocity loop either).
    weights : ndarray, complex, shape (K, H)
        The weights at every sample, N.
    model_phase_error_deg : ndarray, shape (K, H)
        Phase of the nominal model against the true path at the instantaneous
        rate, deg (the quantity whose 90-degree limit decides convergence).
    """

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


@checked(p=OPERATING_CASE_RULE, settings=instance(FXLMSSettings), omega=array(gt=0),
         theta=array(), phasor=PHASOR_RULE, noise=array(ge=0), seed=integer(ge=0))
def simulate_tracking_fxlms(p: AVCParameters | str, settings: FXLMSSettings, omega, theta,
                            phasor: complex, *, noise=0.0, seed: int = 0) -> list[TrackingRun]:
    """Simulate the canceller on engines whose cycle phases are the rows of ``theta``.

    The impact force is :func:`harmonic_force` of ``phasor`` at the rate ``omega``;
    before ``t = 0`` the engine ran at ``omega_0`` (every model starts in that
    periodic steady state; the canceller starts with zero weights). Several runs
    (rows) are simulated side by side, one Python loop over the samples.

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
        RMS of white noise added to the error signal of each run (m or N, >= 0).
    seed : int
        Seed of the noise.

    Returns
    -------
    list of TrackingRun
    """
    omega, theta = (np.atleast_2d(x) for x in (omega, theta))
    if omega.shape != theta.shape or omega.ndim != 2 or omega.shape[1] < 2:
        raise ParameterError("omega and theta must be arrays of one shape (R, K), K >= 2")
    R, K = omega.shape
    try:
        noise = np.broadcast_to(noise, (R,))
    except ValueError:
        raise ParameterError(f"simulate_tracking_fxlms.noise must be a number or one per run "
                             f"({R}) >= 0 (m or N); got shape {noise.shape}") from None
    plant, S, Fe = discrete_paths(p, settings)
    path = error_path(S, Fe, settings.error)
    dt, w0 = S.dt, p.operating_frequency
    t = np.arange(K) * dt
    force = harmonic_force(phasor, w0, omega, theta)                    # (R, K)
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
        runs.append(TrackingRun(t, signals, weights[:, r].copy(),
                                np.degrees(np.angle(Shat / true[r]))))
    return runs


@checked(y=array(1), samples_per_cycle=integer(ge=1))
def cycle_rms(y, samples_per_cycle: int) -> np.ndarray:
    """RMS of ``y`` over consecutive blocks of ``samples_per_cycle`` samples (a partial
    last block is dropped)."""
    n = samples_per_cycle
    blocks = y.size // n
    if blocks == 0:
        reject("cycle_rms", "y", f"a 1-D array of at least samples_per_cycle = {n} samples", y)
    return np.sqrt(np.mean(y[: blocks * n].reshape(blocks, n) ** 2, axis=1))


@checked(reference=array(1), y=array(1), samples_per_cycle=integer(ge=1))
def cycle_reduction_db(reference, y, samples_per_cycle: int) -> np.ndarray:
    """``20 log10`` of the per-block RMS of ``reference`` over that of ``y``, dB."""
    with np.errstate(divide="ignore"):
        return 20.0 * np.log10(cycle_rms(reference, samples_per_cycle)
                               / cycle_rms(y, samples_per_cycle))


@checked(y=array(1), dt=POSITIVE, omega_cut=POSITIVE)
def band_fraction(y, dt: float, omega_cut: float) -> float:
    """Fraction of the RMS of ``y`` (uniform samples ``dt`` apart, s) below ``omega_cut`` (rad/s).

    From the discrete Fourier transform: ``sqrt(sum_{w < cut} |Y|^2 / sum |Y|^2)``
    (the mean removed first).
    """
    Y = np.abs(np.fft.rfft(y - y.mean())) ** 2
    w = 2.0 * math.pi * np.fft.rfftfreq(y.size, dt)
    total = Y.sum()
    return float(math.sqrt(Y[w < omega_cut].sum() / total)) if total > 0 else 0.0
