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

A consistent excitation: the PRA travel an impact-force profile implies, the
force consistent with a given travel, and how the impact width shapes it.

Eq. 3.6 makes the impact force the PRA's inertia force, ``F = m_PRA x''``, so a
force profile fixes the PRA's motion: ``X_h = A_h / (m_PRA (h omega_0)^2)`` at
each harmonic (up to the sign of the reaction), and the travel is the span of
``x(t)`` over a cycle. The relation is linear in the force, so the peak force
that moves the PRA through a given travel is the profile's peak times the
ratio of the travels. Whatever the impact width, the fundamental of the force
is then ``m_PRA omega_0^2`` times the fundamental of a motion that spans the
travel: between ``8/pi^2`` (a triangle wave, impacts infinitely short) and 1 (a
sinusoid) times ``m_PRA (travel/2) omega_0^2``.

For the half-sine pulses of :class:`lg_avc.studies.cancellation.ImpactProfile`
the motion is known in closed form: each impact of width ``tau`` reverses the
velocity ``V = F tau / (pi m)``, which is zero at mid-impact, so the PRA
coasts at ``+/-V`` between impacts and travels ::

    travel = (F tau / (pi m)) (T/2 - tau + 2 tau/pi)

between its turning points (``2 F / (m omega_0^2)`` for the sinusoid, ``tau = T/2``).

The cycle rate drifting: a drift-and-jitter speed profile, the filtered-x LMS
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

import control as ct
import dataclasses
import math
import numpy as np
import scipy.signal

from lg_avc.assumptions import DRIFT_SCENARIO
from lg_avc.core.parameters import AVCParameters, OPERATING_CASE_RULE
from lg_avc.core.validation import FINITE, NONNEGATIVE, PHASOR_RULE, POSITIVE, ParameterError, ParameterSet, ROOTS_RULE, Rule, STATE_SPACE_RULE, TIMES_RULE, TRUTH_VALUES_RULE, array, checked, flag, instance, integer, optional, param, real, reject
from lg_avc.studies.cancellation import avc_plant
from lg_avc.studies.fxlms import FXLMSSettings, discrete_paths, error_path, model_response
from lg_avc.studies.impact import ImpactProfile, harmonic_signal

__all__ = ["simulate_linear", "periodic_state", "speed_ramp", "engine_force", "misfire_force", "Ringing", "ringing", "pulse_travel", "PistonMotion", "piston_motion", "consistent_profile", "WidthSweep", "width_sweep", "DriftScenario", "drifting_speed", "harmonic_force", "TrackingRun", "simulate_tracking_fxlms", "cycle_rms", "cycle_reduction_db", "band_fraction"]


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


_PROFILE = instance(ImpactProfile)

#: Impact widths as fractions of the cycle, ``0 < tau/T <= 1/2``.
_WIDTHS = Rule("a 1-D array of impact widths in (0, 0.5] (fractions of a cycle)",
               array(1, gt=0, le=0.5).test)


@checked(profile=_PROFILE, pra_mass=POSITIVE)
def pulse_travel(profile: ImpactProfile, pra_mass: float) -> tuple[float, float]:
    """Travel (m) and coasting speed ``V`` (m/s) of the PRA, in closed form (module docstring)."""
    m = pra_mass
    T, F = profile.cycle_time, profile.amplitude
    tau = profile.impact_width * T
    V = F * tau / (np.pi * m)
    return float(V * (0.5 * T - tau + 2.0 * tau / np.pi)), float(V)


@dataclasses.dataclass(frozen=True)
class PistonMotion:
    """The PRA motion implied by an impact-force profile.

    Attributes
    ----------
    t : ndarray
        One cycle of sample times, s.
    x : ndarray
        PRA displacement about its mean, m.
    travel : float
        ``max x - min x``, m: the distance between the turning points.
    peak_velocity : float
        ``max |x'|``, m/s.
    """

    t: np.ndarray
    x: np.ndarray
    travel: float
    peak_velocity: float


@checked(profile=_PROFILE, pra_mass=POSITIVE, orders=integer(ge=1), samples=integer(ge=8))
def piston_motion(profile: ImpactProfile, pra_mass: float, *, orders: int = 201,
                  samples: int = 1024) -> PistonMotion:
    """PRA displacement ``x(t)`` whose inertia force is the profile (eq. 3.6).

    The harmonic sum converges like ``h^-3`` (the force's phasors fall like
    ``h^-1`` at most, divided by ``h^2``), so ``orders`` harmonics give the
    travel to about ``orders^-2``.

    Parameters
    ----------
    profile : ImpactProfile
    pra_mass : float
        Mass of the PRA, kg (> 0).
    orders : int
        Highest harmonic of the sum (>= 1; odd harmonics only contribute).
    samples : int
        Samples over the cycle (>= 8).
    """
    m = pra_mass
    full = profile.replace(max_order=orders)
    w = full.frequencies
    X = full.phasors() / (m * w ** 2)
    t = np.arange(samples) * profile.cycle_time / samples
    x = harmonic_signal(X, full.orders, full.omega, t)
    v = harmonic_signal(1j * w * X, full.orders, full.omega, t)
    return PistonMotion(t, x, float(x.max() - x.min()), float(np.max(np.abs(v))))


@checked(profile=_PROFILE, pra_mass=POSITIVE, travel=POSITIVE)
def consistent_profile(profile: ImpactProfile, pra_mass: float, travel: float) -> ImpactProfile:
    """The same pulse shape with the peak force that moves the PRA through ``travel`` (m)."""
    implied = pulse_travel(profile, pra_mass)[0]
    return profile.replace(amplitude=profile.amplitude * travel / implied)


@dataclasses.dataclass(frozen=True)
class WidthSweep:
    """Consistent profiles over impact widths (all arrays over ``widths``).

    Attributes
    ----------
    widths : ndarray
        Impact width over the cycle, ``tau/T``.
    peak_force : ndarray
        Peak impact force for the travel, N.
    fundamental : ndarray
        ``|A_1|``, N.
    harmonics : ndarray, shape (len(widths), H)
        ``|A_h|`` for ``h = 1..H``, N.
    reference : float
        ``m_PRA (travel/2) omega_0^2``, N: the sinusoid's force (width 1/2).
    """

    widths: np.ndarray
    peak_force: np.ndarray
    fundamental: np.ndarray
    harmonics: np.ndarray
    reference: float


@checked(profile=_PROFILE, pra_mass=POSITIVE, travel=POSITIVE, widths=_WIDTHS)
def width_sweep(profile: ImpactProfile, pra_mass: float, travel: float, widths) -> WidthSweep:
    """Peak force and harmonics of the consistent profile for each impact width."""
    rows = [consistent_profile(profile.replace(impact_width=float(w)), pra_mass, travel)
            for w in widths]
    H = np.array([np.abs(r.phasors()) for r in rows])
    reference = pra_mass * 0.5 * travel * profile.omega ** 2
    return WidthSweep(widths, np.array([r.amplitude for r in rows]), H[:, 0], H, reference)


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
