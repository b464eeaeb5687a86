"""Filtered-x LMS cancellation of the impact force (section 2.3, the active engine
mounts of thesis reference [22]) and its equivalent LTI loop.

* **Reference**: one complex weight ``W_h`` per harmonic order ``h``; the LM
  command is ``u[k] = Re(sum_h W_h e^{j h theta_k})``, ``theta_k = omega_0 k dt``,
  ``dt = T / N`` (``N`` samples per cycle).
* **Plant**: :func:`lg_avc.studies.cancellation.avc_plant` with the LM's velocity
  loop (:func:`damped_plant`), discretised with a zero-order hold for the LM
  command; the PRA force acts in continuous time (exact periodic steady state,
  the engine running before the canceller starts at ``k = 0``).
* **Error**: ``z2`` (or ``FT``) through a Butterworth high-pass ``F_e(z)``.
* **Update**: ``W_h <- W_h - mu_h e_f[k] conj(S^_h e^{j h theta_k})``, with
  ``S^_h`` the canceller's model of ``F_e S_d`` at ``e^{j h omega_0 dt}`` (wrong
  by a stated gain and phase) and ``mu_h = 2 alpha / (N |S^_h|^2)``: a fraction
  ``alpha`` of the error removed per cycle on average.
"""

from __future__ import annotations

import control as ct
import dataclasses
import math
import numpy as np
import scipy.linalg
import scipy.signal
from collections.abc import Iterable, Mapping

from lg_avc.assumptions import FXLMS_SETTINGS
from lg_avc.core.frequency import db_ratio, frequency_response
from lg_avc.core.parameters import AVCParameters, OPERATING_CASE_RULE, get_case
from lg_avc.core.validation import FINITE, NONNEGATIVE, POSITIVE, ParameterSet, Rule, checked, choice, instance, integer, integers, optional, param, real, reject
from lg_avc.studies.cancellation import LOOP_OUTPUTS, avc_plant, harmonic_response
from lg_avc.studies.impact import ImpactProfile, harmonic_content

__all__ = ["FXLMSSettings", "damped_plant", "discrete_paths", "model_response", "error_path",
           "equivalent_controller", "equivalent_loop", "fxlms_step_bound", "simulate_fxlms_batch",
           "simulate_fxlms"]


@dataclasses.dataclass(frozen=True)
class FXLMSSettings(ParameterSet):
    """Settings of the filtered-x LMS canceller.

    Parameters
    ----------
    orders : tuple of int
        Harmonic orders of the reference.
    samples_per_cycle : int
        ``N`` (>= 8, > twice the highest order).
    cycles : int
        Simulated cycles.
    step : float
        Normalised step ``alpha`` per cycle (> 0).
    model_gain, model_phase_deg : float
        ``|S^|/|S|`` (> 0) and the phase error (deg) of the secondary-path model.
    error : {"z2", "FT"}
        Signal minimised.
    damping_gain : float
        LM velocity-loop gain ``g``, N s/m (>= 0): ``F1 = u + g z1'``.
    highpass_order : int
        Order of the Butterworth high-pass on the error (0: none).
    highpass_fraction : float
        Its cut-off as a fraction of ``omega_0``, in (0, 1).
    """

    orders: tuple[int, ...] = param(integers(ge=1), (1,))
    samples_per_cycle: int = param(integer(ge=8), FXLMS_SETTINGS["samples_per_cycle"])
    cycles: int = param(integer(ge=1), FXLMS_SETTINGS["cycles"])
    step: float = param(POSITIVE, FXLMS_SETTINGS["step"])
    model_gain: float = param(POSITIVE, 1.0)
    model_phase_deg: float = param(FINITE, 0.0)
    error: str = param(choice(("z2", "FT")), "z2")
    damping_gain: float = param(NONNEGATIVE, FXLMS_SETTINGS["damping_gain"])
    highpass_order: int = param(integer(ge=0), FXLMS_SETTINGS["highpass_order"])
    highpass_fraction: float = param(real(gt=0, lt=1), FXLMS_SETTINGS["highpass_fraction"])

    def _check(self) -> None:
        if 2 * max(self.orders) >= self.samples_per_cycle:
            self._fail("samples_per_cycle", f"an integer > twice the highest reference order "
                       f"{max(self.orders)} (Nyquist)")


def damped_plant(p: AVCParameters | str, damping_gain: float) -> ct.StateSpace:
    """The AVC plant with the LM velocity loop ``F1 = u + g z1'`` closed (``g`` in N s/m).

    A viscous damper on the LM alone (it pushes with ``-g z1'``, eq. 4.1).
    Inputs ``u`` (LM command), ``F2`` (N); outputs :data:`LOOP_OUTPUTS`
    (``F1`` the total LM force).
    """
    velocity = ct.ss([], [], [], [[float(damping_gain)]], inputs=["z1_dot"], outputs=["Fv"],
                     name="velocity_loop")
    junction = ct.summing_junction(inputs=["u", "Fv"], output="F1", name="lm_force")
    return ct.interconnect([avc_plant(p), velocity, junction], inplist=["u", "F2"],
                           outlist=list(LOOP_OUTPUTS), inputs=["u", "F2"],
                           outputs=list(LOOP_OUTPUTS), name="damped_plant", check_unused=False)


def _error_filter(settings: FXLMSSettings, omega: float, dt: float) -> ct.StateSpace:
    """Discrete Butterworth high-pass on the error (``scipy.signal.butter``), unity if order 0."""
    if settings.highpass_order == 0:
        return ct.ss([], [], [], [[1.0]], dt, inputs=["e"], outputs=["ef"], name="error_filter")
    z, p, k = scipy.signal.butter(settings.highpass_order,
                                  settings.highpass_fraction * omega / (2 * math.pi),
                                  btype="highpass", output="zpk", fs=1.0 / dt)
    return ct.ss(*scipy.signal.zpk2ss(z, p, k), dt, inputs=["e"], outputs=["ef"],
                 name="error_filter")


def discrete_paths(p: AVCParameters, settings: FXLMSSettings):
    """``(damped plant, its ZOH-discretised LM-command path S, error filter F_e)``, ``dt = T/N``."""
    p = get_case(p)
    plant = damped_plant(p, settings.damping_gain)
    j = plant.input_index["u"]
    path = ct.ss(plant.A, plant.B[:, [j]], plant.C, plant.D[:, [j]], inputs=["u"],
                 outputs=list(plant.output_labels), name="secondary_path")
    S = ct.c2d(path, p.cycle_time / settings.samples_per_cycle, "zoh")
    return plant, S, _error_filter(settings, p.operating_frequency, S.dt)


def model_response(S: ct.StateSpace, Fe: ct.StateSpace, settings: FXLMSSettings,
                   omega: float) -> np.ndarray:
    """The canceller's model ``S^_h = F_e S_d`` at ``z = e^{j h omega dt}`` (the error of
    ``settings``, reference orders), times ``model_gain e^{j model_phase_deg}``."""
    z = np.exp(1j * omega * S.dt * np.asarray(settings.orders, dtype=float))
    Sz = np.asarray(S(z, squeeze=False))[S.output_index[settings.error], 0]
    Fz = np.asarray(Fe(z, squeeze=False))[0, 0]
    return Sz * Fz * settings.model_gain * np.exp(1j * math.radians(settings.model_phase_deg))


def error_path(S: ct.StateSpace, Fe: ct.StateSpace, error: str) -> ct.StateSpace:
    """Secondary path plus error filter: inputs ``u``, ``pe`` (primary error);
    outputs ``ef`` and the plant outputs (suffixed ``_s``)."""
    plant = ct.ss(S.A, S.B, S.C, S.D, S.dt, inputs=["u"],
                  outputs=[f"{n}_s" for n in S.output_labels], name="secondary")
    junction = ct.summing_junction(inputs=[f"{error}_s", "pe"], output="e", dt=S.dt,
                                   name="error_sum")
    outputs = ["ef"] + [f"{n}_s" for n in S.output_labels]
    return ct.interconnect([plant, junction, Fe], inplist=["u", "pe"], outlist=outputs,
                           inputs=["u", "pe"], outputs=outputs, dt=S.dt, name="error_path",
                           check_unused=False)


def equivalent_controller(Shat: np.ndarray, settings: FXLMSSettings, omega: float,
                          dt: float) -> ct.StateSpace:
    """The LTI controller ``u = C(z) e_f`` equivalent to the LMS recursion.

    With ``V_h = W_h e^{j h theta_k}``, ``V_h[k+1] = e^{j Omega_h} (V_h[k] -
    mu_h conj(S^_h) e_f[k])`` and ``u = sum_h Re V_h``: a resonator at each
    ``Omega_h = h omega_0 dt`` (Elliott's equivalent feedback controller).
    """
    C = None
    for h, S in zip(settings.orders, np.atleast_1d(Shat)):
        Om = h * omega * dt
        mu = 2.0 * settings.step / (settings.samples_per_cycle * abs(S) ** 2)
        a = np.conj(S) * np.exp(1j * Om)
        A = np.array([[math.cos(Om), -math.sin(Om)], [math.sin(Om), math.cos(Om)]])
        block = ct.ss(A, -mu * np.array([[a.real], [a.imag]]), [[1.0, 0.0]], [[0.0]], dt)
        C = block if C is None else ct.parallel(C, block)
    return ct.ss(C.A, C.B, C.C, C.D, dt, inputs=["ef"], outputs=["u"], name="lms_equivalent")


def _equivalent_loop(S, Fe, Shat, settings: FXLMSSettings, omega: float) -> ct.StateSpace:
    i = S.output_index[settings.error]
    Se = ct.ss(S.A, S.B, S.C[[i]], S.D[[i]], S.dt, inputs=["u"], outputs=["e"], name="path")
    return ct.feedback(Se, ct.series(Fe, equivalent_controller(Shat, settings, omega, S.dt)),
                       sign=1)


def equivalent_loop(p: AVCParameters | str, settings: FXLMSSettings = FXLMSSettings(),
                    model: AVCParameters | str | None = None) -> ct.StateSpace:
    """``control.feedback(S_e, C F_e, sign=+1)``: the secondary path to the error, the
    error filter and :func:`equivalent_controller`, the model taken from ``model``
    (default ``p``). The canceller converges iff every pole is inside the unit circle."""
    p = get_case(p)
    _, S, Fe = discrete_paths(p, settings)
    _, Sq, Feq = discrete_paths(p if model is None else get_case(model), settings)
    Shat = model_response(Sq, Feq, settings, p.operating_frequency)
    return _equivalent_loop(S, Fe, Shat, settings, p.operating_frequency)


#: Steps scanned before the crossing is refined: the averaged recursion converges for 0 < alpha < 2.
_STEP_SCAN = np.linspace(0.0, 2.0, 81)[1:]


def _step_bound(S, Fe, settings: FXLMSSettings, omega: float) -> float:
    exact = model_response(S, Fe, settings.replace(model_phase_deg=0.0, model_gain=1.0), omega)
    # The loop's state matrix is affine in the step (mu_h is proportional to it).
    one = _equivalent_loop(S, Fe, exact, settings.replace(step=1.0), omega).A
    two = _equivalent_loop(S, Fe, exact, settings.replace(step=2.0), omega).A
    slope, base = two - one, 2.0 * one - two

    def radius(steps):
        A = base[None] + np.asarray(steps)[:, None, None] * slope[None]
        return np.max(np.abs(np.linalg.eigvals(A)), axis=1)

    unstable = np.flatnonzero(radius(_STEP_SCAN) >= 1.0)
    if unstable.size == 0:
        return 2.0
    hi = float(_STEP_SCAN[unstable[0]])
    lo = float(_STEP_SCAN[unstable[0] - 1]) if unstable[0] else 0.0
    while hi - lo > 1e-4 * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if radius([mid])[0] < 1.0 else (lo, mid)
    return lo


@checked(p=OPERATING_CASE_RULE, settings=instance(FXLMSSettings))
def fxlms_step_bound(p: AVCParameters | str, settings: FXLMSSettings = FXLMSSettings()) -> float:
    """Largest step ``alpha`` for which the canceller converges with an exact model.

    The state matrix of :func:`equivalent_loop` is affine in the step; the bound
    is the smallest step at which a pole reaches the unit circle (scanned over
    ``(0, 2]``, then bisected to a relative 1e-4); 2 if none below 2, the bound
    of the averaged recursion. :func:`simulate_fxlms` refuses a step at or above it.
    """
    _, S, Fe = discrete_paths(p, settings)
    return _step_bound(S, Fe, settings, p.operating_frequency)


@dataclasses.dataclass(frozen=True)
class _FXLMSResult:
    """A simulated run of the canceller.

    Attributes
    ----------
    settings : FXLMSSettings
    omega : float
        Cycle rate, rad/s.
    t : ndarray
        Sample times, s.
    signals : dict of str to ndarray
        ``z1``, ``z2`` (m), ``FT``, ``F1`` (total LM force), ``u`` (LM command), N;
        ``error_filtered`` (m or N).
    weights : ndarray, shape (cycles + 1, len(orders)), complex
        Weights at the start of each cycle and at the end, N.
    cycle_phasors : dict of str to ndarray, shape (cycles, max_order), complex
        Per-cycle DFT of :data:`LOOP_OUTPUTS` at every harmonic of the profile.
    baseline : harmonic response
        The plant without any control (no velocity loop): the reference for dB.
    steady_state : harmonic response
        The last simulated cycle.
    true_path, model_path : ndarray, complex
        ``F_e S_d`` of the true plant and its model ``S^_h`` at the reference orders.
    """

    settings: FXLMSSettings
    omega: float
    t: np.ndarray
    signals: dict
    weights: np.ndarray
    cycle_phasors: dict
    baseline: object
    steady_state: object
    true_path: np.ndarray
    model_path: np.ndarray

    @property
    def model_phase_error_deg(self) -> np.ndarray:
        """``angle(S^_h / (F_e S_d)_h)`` per reference order, degrees."""
        return np.degrees(np.angle(self.model_path / self.true_path))

    def attenuation_db(self, name: str = "z2", order: int = 1) -> np.ndarray:
        """Per-cycle attenuation of ``name`` at ``order`` against the uncontrolled plant, dB."""
        return db_ratio(self.baseline.signals[name][order - 1], self.cycle_phasors[name][:, order - 1])


def _run(value) -> tuple:
    plant, model, phase, gain = value
    return (OPERATING_CASE_RULE.test(plant),
            None if model is None else OPERATING_CASE_RULE.test(model),
            FINITE.test(phase), POSITIVE.test(gain))


#: One run of :func:`simulate_fxlms_batch`.
_RUN = Rule("a run (plant, model or None, model_phase_deg, model_gain): Table 4.1 case names or "
            "AVCParameters with a cycle_time, a finite phase (deg) and a gain > 0", _run)


def _runs(value) -> tuple:
    if isinstance(value, (str, bytes, Mapping)) or not isinstance(value, Iterable):
        raise TypeError
    runs = tuple(_RUN.test(v) for v in value)
    if not runs:
        raise ValueError
    return runs


_RUNS = Rule("a non-empty sequence of values that are " + _RUN.wanted, _runs)


@checked(runs=_RUNS, profile=instance(ImpactProfile), settings=instance(FXLMSSettings))
def simulate_fxlms_batch(runs, profile: ImpactProfile,
                         settings: FXLMSSettings = FXLMSSettings()) -> list[_FXLMSResult]:
    """Simulate several cancellers side by side, sample by sample (one loop over the samples).

    Parameters
    ----------
    runs : sequence of (plant, model, model_phase_deg, model_gain)
        Case names or AVCParameters (``model=None``: the plant itself); the
        model's phase (deg) and gain errors replace those of ``settings``.
    profile : ImpactProfile
        The impact force (all its harmonics act on the plant).
    settings : FXLMSSettings
        Shared by every run (except the model error); a step at or above
        :func:`fxlms_step_bound` of a plant is refused.
    """
    return _simulate(runs, profile, settings, "simulate_fxlms_batch")


def _simulate(runs, profile: ImpactProfile, settings: FXLMSSettings, owner: str) -> list:
    if max(settings.orders) > profile.max_order:
        reject(owner, "settings", f"FXLMSSettings whose orders are within the profile's "
               f"1..{profile.max_order}", settings.orders)
    N, cycles, w0 = settings.samples_per_cycle, settings.cycles, profile.omega
    k = np.arange(cycles * N)
    orders = np.asarray(settings.orders, dtype=float)
    F2 = profile.phasors()
    E_profile = np.exp(1j * w0 * np.outer(profile.orders, k * (profile.cycle_time / N)))
    built: dict = {}

    def paths(q: AVCParameters):
        if q not in built:
            plant, S, Fe = discrete_paths(q, settings)
            built[q] = (plant, S, Fe, error_path(S, Fe, settings.error))
        return built[q]

    for q in {plant_p for plant_p, _, _, _ in runs}:
        _, S, Fe, _ = paths(q)
        bound = _step_bound(S, Fe, settings, q.operating_frequency)
        if settings.step >= bound:
            reject(owner, "settings", f"FXLMSSettings with step < {bound:.4g}, the bound above "
                   "which the canceller diverges on this plant even with an exact model "
                   "(fxlms_step_bound)", settings.step)
    prepared = []
    for p, model_p, phase, gain in runs:
        if not np.isclose(profile.omega, p.operating_frequency, rtol=1e-12):
            reject(owner, "profile", f"an ImpactProfile with the plant's cycle_time "
                   f"{p.cycle_time:g} s", profile.cycle_time)
        plant, S, Fe, path = paths(p)
        # Primary: periodic steady state of the damped plant under the PRA force.
        Hp = frequency_response(plant, profile.frequencies)[:, plant.input_index["F2"], :]
        primary_phasors = Hp * F2[None, :]
        # Start in the periodic steady state of the error filter under the primary error.
        ie = plant.output_index[settings.error]
        zf = np.exp(1j * w0 * S.dt * profile.orders)
        s0 = np.zeros(path.nstates)
        if Fe.nstates:
            Xf = np.linalg.solve(zf[:, None, None] * np.eye(Fe.nstates)[None] - Fe.A[None],
                                 np.broadcast_to(Fe.B, (zf.size,) + Fe.B.shape))[..., 0]
            s0[S.nstates:] = np.real(np.sum(Xf * primary_phasors[ie][:, None], axis=0))
        _, Sq, Feq, _ = paths(p if model_p is None else model_p)
        Shat = model_response(Sq, Feq, settings.replace(model_phase_deg=phase, model_gain=gain), w0)
        exact = model_response(S, Fe, settings.replace(model_phase_deg=0.0, model_gain=1.0), w0)
        prepared.append((p, S, path, primary_phasors, ie, s0, Shat, exact))
    dt = prepared[0][1].dt
    R, n = len(prepared), prepared[0][2].nstates
    # All runs in one block-diagonal state vector: one matrix product per sample.
    A = scipy.linalg.block_diag(*[item[2].A for item in prepared])
    Bu = scipy.linalg.block_diag(*[item[2].B[:, [0]] for item in prepared])
    Bp = scipy.linalg.block_diag(*[item[2].B[:, [1]] for item in prepared])
    Ce = scipy.linalg.block_diag(*[item[2].C[[0]] for item in prepared])
    Du = np.array([item[2].D[0, 0] for item in prepared])
    Dp = np.array([item[2].D[0, 1] for item in prepared])
    primary = np.real(np.stack([item[3] for item in prepared]) @ E_profile)  # (R, outputs, K)
    pe = np.ascontiguousarray(primary[np.arange(R), [item[4] for item in prepared]].T)  # (K, R)
    Shat = np.stack([item[6] for item in prepared])
    mu = 2.0 * settings.step / (N * np.abs(Shat) ** 2)
    E = np.exp(1j * w0 * dt * np.outer(k, orders))
    Rc = mu[None, :, :] * np.conj(Shat[None, :, :] * E[:, None, :])   # (K, R, H)
    x = np.concatenate([item[5] for item in prepared])
    W = np.zeros((R, orders.size), dtype=complex)
    states = np.empty((k.size, R * n))
    U = np.empty((k.size, R))
    EF = np.empty((k.size, R))
    weights = np.empty((cycles + 1, R, orders.size), dtype=complex)
    for i in range(k.size):
        if i % N == 0:
            weights[i // N] = W
        u = (W @ E[i]).real
        ef = Ce @ x + Du * u + Dp * pe[i]
        states[i], U[i], EF[i] = x, u, ef
        x = A @ x + Bu @ u + Bp @ pe[i]
        W = W - ef[:, None] * Rc[i]
    weights[cycles] = W
    results = []
    for r, (p, S, path, _, _, _, Sh, exact) in enumerate(prepared):
        Y = states[:, r * n:(r + 1) * n] @ path.C.T + U[:, r, None] * path.D[:, 0][None] \
            + pe[:, r, None] * path.D[:, 1][None]
        total = {name: primary[r, j] + Y[:, 1 + j] for j, name in enumerate(S.output_labels)}
        signals = {**total, "u": U[:, r].copy(), "error_filtered": EF[:, r].copy()}
        per_cycle = {name: harmonic_content(total[name].reshape(cycles, N), profile.orders, N)
                     for name in LOOP_OUTPUTS}
        last = {name: per_cycle[name][-1] for name in per_cycle}
        baseline = harmonic_response(p, profile)
        steady = dataclasses.replace(baseline, signals={"F2": F2, "Fc": np.zeros_like(F2), **last})
        run_settings = settings.replace(model_phase_deg=runs[r][2], model_gain=runs[r][3])
        results.append(_FXLMSResult(run_settings, w0, k * dt, signals, weights[:, r], per_cycle,
                                    baseline, steady, exact, Sh))
    return results


@checked(p=OPERATING_CASE_RULE, profile=instance(ImpactProfile), settings=instance(FXLMSSettings),
         model=optional(OPERATING_CASE_RULE))
def simulate_fxlms(p: AVCParameters | str, profile: ImpactProfile,
                   settings: FXLMSSettings = FXLMSSettings(),
                   model: AVCParameters | str | None = None) -> _FXLMSResult:
    """Simulate the canceller on plant ``p`` sample by sample (see :func:`simulate_fxlms_batch`).

    ``model`` gives the parameters of the secondary-path model (default the true
    plant; ``settings.model_gain`` and ``model_phase_deg`` apply on top).
    """
    return _simulate([(p, model, settings.model_phase_deg, settings.model_gain)], profile,
                     settings, "simulate_fxlms")[0]
