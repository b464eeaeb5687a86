"""Filtered-x LMS cancellation of the impact force (section 2.3, active engine mounts).

The canceller of Hillis et al. (thesis reference [22]) adapts the amplitude and
phase of a counter-force synchronised with the engine cycle. Here:

* **Reference**: one complex weight ``W_h`` per harmonic order ``h`` of the PRA
  cycle; the LM command is ``u[k] = Re(sum_h W_h e^{j h theta_k})`` with
  ``theta_k = omega_0 k dt`` and ``dt = T / N`` (sampling synchronised with the
  cycle, ``N`` samples per cycle).
* **Plant**: the AVC model (:func:`lg_avc.studies.cancellation.avc_plant`) with the LM's
  velocity loop (:func:`damped_plant`), discretised with a zero-order hold
  (``control.c2d``) for the LM command. The PRA force acts
  in continuous time: its contribution is the exact periodic steady state (the
  engine runs before the canceller is switched on at ``k = 0``).
* **Error**: ``z2`` (or the transmitted force ``FT``), passed through a
  Butterworth high-pass filter ``F_e(z)`` (the band-limited error sensor).
* **Update** (filtered-x LMS with a harmonic reference):
  ``W_h <- W_h - mu_h e_f[k] conj(S^_h e^{j h theta_k})``, where
  ``S^_h = F_e S_d`` at ``e^{j h omega_0 dt}`` is the canceller's model of the
  secondary path, which may be wrong by a stated gain and phase. The step is
  normalised, ``mu_h = 2 alpha / (N |S^_h|^2)``, so that on average a fraction
  ``alpha`` of the remaining error is removed per cycle.

Two findings shape the defaults (see :func:`equivalent_loop`, the LTI
controller equivalent to the LMS recursion):

1. On the bare model the canceller diverges unless its step is so small that
   it needs thousands of cycles to converge: its equivalent controller has a
   low-frequency gain of order ``mu |S^| / (omega_0 dt)``, the plant's
   quasi-static compliance ``z2/F1`` is about 64 dB above its compliance at the
   cycle rate, and one suspension mode has a damping ratio of 1.4e-4, so the
   adaptation closes a strong loop around the suspension.
2. With the LM's own velocity loop (``F1 = u + g z1'``, a collocated, passive
   damper) and the error high-pass, the loop is stable and the classical limit
   holds: the canceller converges for model phase errors up to within a few
   degrees of 90 and diverges beyond 90.

The FXLMS canceller analysed: its equivalent LTI controller and loop, the
loop's pole radius against the secondary-path phase error, and the
comparison row of the canceller on the nominal and perturbed plants.
"""

from __future__ import annotations

import control as ct
import dataclasses
import math
import numpy as np
import scipy.linalg
import scipy.signal

from lg_avc.assumptions import FXLMS_SETTINGS, MODEL_ERROR
from lg_avc.core.frequency import db_ratio, frequency_response
from lg_avc.core.parameters import AVCParameters, CASE_RULE, OPERATING_CASE_RULE, get_case
from lg_avc.core.validation import FINITE, NONNEGATIVE, POSITIVE, ParameterError, ParameterSet, Rule, STATE_SPACE_RULE, array, checked, choice, instance, integer, integers, optional, param, real, reject, sequence
from lg_avc.studies.cancellation import HarmonicResponse, LOOP_OUTPUTS, avc_plant, harmonic_response, perturbed_parameters
from lg_avc.studies.impact import ImpactProfile, harmonic_content

__all__ = ["ERROR_SIGNALS", "FXLMSSettings", "damped_plant", "error_filter", "error_path", "secondary_path", "equivalent_controller", "fxlms_step_bound", "FXLMSResult", "simulate_fxlms_batch", "simulate_fxlms", "discrete_paths", "model_response", "equivalent_loop", "loop_radius", "loop_radius_over_phase", "velocity_loop_damping", "FXLMSComparison", "perturbed_runs", "fxlms_comparison"]


#: Error signals the canceller can minimise.
ERROR_SIGNALS = ("z2", "FT")


@dataclasses.dataclass(frozen=True)
class FXLMSSettings(ParameterSet):
    """Settings of the filtered-x LMS canceller.

    Parameters
    ----------
    orders : tuple of int
        Harmonic orders in the reference (default the fundamental).
    samples_per_cycle : int
        Samples per PRA cycle ``N`` (>= 8).
    cycles : int
        Simulated cycles (>= 1).
    step : float
        Normalised step ``alpha`` (> 0): average fraction of the error removed per cycle.
    model_gain : float
        ``|S^| / |S|`` of the canceller's secondary-path model (> 0).
    model_phase_deg : float
        Phase error of the model, degrees (finite).
    error : {"z2", "FT"}
        Signal minimised.
    damping_gain : float
        LM velocity-loop gain ``g`` (N s/m, >= 0): ``F1 = u + g z1'``.
    highpass_order : int
        Order of the Butterworth high-pass on the error (0: none).
    highpass_fraction : float
        Its cut-off as a fraction of ``omega_0`` (0 < fraction < 1).
    """

    orders: tuple[int, ...] = param(integers(ge=1), (1,))
    samples_per_cycle: int = param(integer(ge=8), FXLMS_SETTINGS["samples_per_cycle"])
    cycles: int = param(integer(ge=1), FXLMS_SETTINGS["cycles"])
    step: float = param(POSITIVE, FXLMS_SETTINGS["step"])
    model_gain: float = param(POSITIVE, 1.0)
    model_phase_deg: float = param(FINITE, 0.0)
    error: str = param(choice(ERROR_SIGNALS), "z2")
    damping_gain: float = param(NONNEGATIVE, FXLMS_SETTINGS["damping_gain"])
    highpass_order: int = param(integer(ge=0), FXLMS_SETTINGS["highpass_order"])
    highpass_fraction: float = param(real(gt=0, lt=1), FXLMS_SETTINGS["highpass_fraction"])

    def _check(self) -> None:
        if 2 * max(self.orders) >= self.samples_per_cycle:
            self._fail("samples_per_cycle", f"an integer > twice the highest reference order "
                       f"{max(self.orders)} (Nyquist)")


@checked(p=CASE_RULE, damping_gain=NONNEGATIVE)
def damped_plant(p: AVCParameters | str, damping_gain: float) -> ct.StateSpace:
    """The AVC plant with the LM velocity loop ``F1 = u + g z1'`` closed.

    The loop pushes the LM with ``-F1 = -u - g z1'`` (eq. 4.1), a viscous damper
    on the LM alone (collocated: stable for every ``g >= 0`` and every
    stiffness). Built with ``control.interconnect``.

    Returns
    -------
    control.StateSpace
        Inputs ``u`` (LM command, N), ``F2`` (N); outputs ``z1``, ``z2`` (m),
        ``FT`` and ``F1`` (total LM force, N).
    """
    p = get_case(p)
    velocity = ct.ss([], [], [], [[float(damping_gain)]], inputs=["z1_dot"], outputs=["Fv"],
                     name="velocity_loop")
    junction = ct.summing_junction(inputs=["u", "Fv"], output="F1", name="lm_force")
    return ct.interconnect([avc_plant(p), velocity, junction], inplist=["u", "F2"],
                           outlist=list(LOOP_OUTPUTS), inputs=["u", "F2"],
                           outputs=list(LOOP_OUTPUTS), name="damped_plant",
                           check_unused=False)


def _dt(p: AVCParameters, settings: FXLMSSettings) -> float:
    return p.cycle_time / settings.samples_per_cycle if p.cycle_time else \
        2 * math.pi / p.operating_frequency / settings.samples_per_cycle


@checked(settings=instance(FXLMSSettings), omega=POSITIVE, dt=POSITIVE)
def error_filter(settings: FXLMSSettings, omega: float, dt: float) -> ct.StateSpace:
    """Discrete Butterworth high-pass on the error (``scipy.signal.butter``), unity if order 0."""
    if settings.highpass_fraction * omega * dt >= math.pi:
        reject("error_filter", "dt", f"a sampling interval < {math.pi / (settings.highpass_fraction * omega):.4g}"
               " s (the high-pass cut-off must lie below the Nyquist frequency)", dt)
    if settings.highpass_order == 0:
        return ct.ss([], [], [], [[1.0]], dt, inputs=["e"], outputs=["ef"], name="error_filter")
    z, p, k = scipy.signal.butter(settings.highpass_order,
                                  settings.highpass_fraction * omega / (2 * math.pi),
                                  btype="highpass", output="zpk", fs=1.0 / dt)
    A, B, C, D = scipy.signal.zpk2ss(z, p, k)
    return ct.ss(A, B, C, D, dt, inputs=["e"], outputs=["ef"], name="error_filter")


@checked(p=OPERATING_CASE_RULE, settings=instance(FXLMSSettings))
def discrete_paths(p: AVCParameters, settings: FXLMSSettings):
    """(damped plant, its discretised LM-command path, error filter) for one plant."""
    plant = damped_plant(p, settings.damping_gain)
    j = plant.input_index["u"]
    path = ct.ss(plant.A, plant.B[:, [j]], plant.C, plant.D[:, [j]], inputs=["u"],
                 outputs=list(plant.output_labels), name="secondary_path")
    S = ct.c2d(path, _dt(p, settings), "zoh")
    return plant, S, error_filter(settings, p.operating_frequency, S.dt)


@checked(S=STATE_SPACE_RULE, Fe=STATE_SPACE_RULE, settings=instance(FXLMSSettings), omega=POSITIVE)
def model_response(S: ct.StateSpace, Fe: ct.StateSpace, settings: FXLMSSettings,
                    omega: float) -> np.ndarray:
    """The canceller's model ``S^_h`` of the filtered secondary path at the reference orders.

    ``F_e(z) S_d(z)`` at ``z = e^{j h omega dt}`` for the error signal of
    ``settings``, times ``model_gain e^{j model_phase_deg}``.
    """
    for name, sys in (("S", S), ("Fe", Fe)):
        if not sys.dt:
            reject("model_response", name, "a discrete-time StateSpace (from discrete_paths)", sys)
    if settings.error not in S.output_labels:
        reject("model_response", "S", f"a path with the output {settings.error!r}", S.output_labels)
    z = np.exp(1j * omega * S.dt * np.asarray(settings.orders, dtype=float))
    Sz = np.asarray(S(z, squeeze=False))[S.output_index[settings.error], 0]
    Fz = np.asarray(Fe(z, squeeze=False))[0, 0]
    return Sz * Fz * settings.model_gain * np.exp(1j * math.radians(settings.model_phase_deg))


@checked(p=OPERATING_CASE_RULE, settings=instance(FXLMSSettings))
def secondary_path(p: AVCParameters | str, settings: FXLMSSettings) -> ct.StateSpace:
    """ZOH discretisation (``control.c2d``) of the damped plant's LM-command path.

    Returns
    -------
    control.StateSpace (discrete, ``dt = T/N``)
        Input ``u``; outputs ``z1``, ``z2``, ``FT``, ``F1``.
    """
    return discrete_paths(get_case(p), settings)[1]


@checked(Shat=array(dtype=complex), settings=instance(FXLMSSettings), omega=POSITIVE, dt=POSITIVE)
def equivalent_controller(Shat: np.ndarray, settings: FXLMSSettings, omega: float,
                          dt: float) -> ct.StateSpace:
    """The LTI controller equivalent to the LMS recursion, ``u = C(z) e_f``.

    With ``V_h = W_h e^{j h theta_k}`` the update becomes
    ``V_h[k+1] = e^{j Omega_h} (V_h[k] - mu_h conj(S^_h) e_f[k])`` and
    ``u = sum_h Re V_h``: a bank of resonators at ``h omega_0``
    (``Omega_h = h omega_0 dt``), two real states each (Elliott's equivalent
    feedback controller of narrow-band adaptive cancellation).
    """
    blocks = []
    for h, S in zip(settings.orders, np.atleast_1d(Shat)):
        Om = h * omega * dt
        mu = 2.0 * settings.step / (settings.samples_per_cycle * abs(S) ** 2)
        a = np.conj(S) * np.exp(1j * Om)
        A = np.array([[math.cos(Om), -math.sin(Om)], [math.sin(Om), math.cos(Om)]])
        blocks.append(ct.ss(A, -mu * np.array([[a.real], [a.imag]]), [[1.0, 0.0]], [[0.0]], dt))
    C = blocks[0]
    for block in blocks[1:]:
        C = ct.parallel(C, block)
    return ct.ss(C.A, C.B, C.C, C.D, dt, inputs=["ef"], outputs=["u"], name="lms_equivalent")


def _equivalent_loop(S: ct.StateSpace, Fe: ct.StateSpace, Shat: np.ndarray,
                     settings: FXLMSSettings, omega: float) -> ct.StateSpace:
    i = S.output_index[settings.error]
    Se = ct.ss(S.A, S.B, S.C[[i]], S.D[[i]], S.dt, inputs=["u"], outputs=["e"], name="path")
    C = equivalent_controller(Shat, settings, omega, S.dt)
    return ct.feedback(Se, ct.series(Fe, C), sign=1)


#: Steps scanned by :func:`fxlms_step_bound` before the crossing is refined: the averaged
#: recursion (one update per cycle, an exact model) converges for ``0 < alpha < 2``.
_STEP_SCAN = np.linspace(0.0, 2.0, 81)[1:]


def _step_bound(S: ct.StateSpace, Fe: ct.StateSpace, settings: FXLMSSettings,
                omega: float) -> float:
    """:func:`fxlms_step_bound` for a discretised path ``S`` and error filter ``Fe``."""
    exact = model_response(S, Fe, settings.replace(model_phase_deg=0.0, model_gain=1.0), omega)
    # The loop's state matrix is affine in the step (mu_h is proportional to it).
    one = _equivalent_loop(S, Fe, exact, settings.replace(step=1.0), omega).A
    two = _equivalent_loop(S, Fe, exact, settings.replace(step=2.0), omega).A
    slope, base = two - one, 2.0 * one - two

    def radius(steps):
        return np.max(np.abs(np.linalg.eigvals(base[None] + np.asarray(steps)[:, None, None]
                                               * slope[None])), axis=1)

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
    """Largest normalised step ``alpha`` for which the canceller converges on plant ``p``.

    With an exact secondary-path model the averaged recursion removes a
    fraction ``alpha`` of the error per cycle and converges for
    ``0 < alpha < 2``; sample by sample, the lag of the secondary path within
    a cycle (the ZOH path ``S_d`` and the error filter ``F_e``) lowers the
    bound. It is computed from the secondary path: the LMS recursion is the LTI
    loop of :func:`lg_avc.studies.cancellation.equivalent_loop`, whose state
    matrix is affine in the step, ``A(alpha) = A0 + alpha A1``; the bound is
    the smallest step at which a pole of that loop reaches the unit circle
    (scanned over ``(0, 2]`` in steps of 0.025, then bisected to a relative
    1e-4). For Table 4.1 and the default settings it is about 0.68.
    :func:`simulate_fxlms` refuses a step at or above it (the run would
    diverge whatever the model); a wrong model (``model_phase_deg``,
    ``model_gain``, another ``model`` plant) moves the limit, and such runs
    are simulated as asked (that is how the 90-degree limit is shown).

    Returns
    -------
    float
        The bound (dimensionless, per cycle); 2 if no pole reaches the unit
        circle below 2.
    """
    _, S, Fe = discrete_paths(p, settings)
    return _step_bound(S, Fe, settings, p.operating_frequency)


@dataclasses.dataclass(frozen=True)
class FXLMSResult:
    """A simulated run of the canceller.

    Attributes
    ----------
    settings : FXLMSSettings
    omega : float
        Cycle rate, rad/s.
    t : ndarray
        Sample times, s.
    signals : dict of str to ndarray
        ``z1``, ``z2`` (m), ``FT``, ``F1`` (total LM force, N), ``u`` (LM command,
        N), ``error_filtered`` (filtered error, m or N), sampled at ``t``.
    weights : ndarray, shape (cycles + 1, len(orders)), complex
        Weights at the start of each cycle and at the end, N.
    cycle_phasors : dict of str to ndarray, shape (cycles, max_order), complex
        Per-cycle DFT of ``z1``, ``z2``, ``FT``, ``F1`` at every harmonic of the profile.
    baseline : HarmonicResponse
        The plant without any control (no velocity loop): the reference for dB.
    steady_state : HarmonicResponse
        Harmonic content of the last simulated cycle.
    true_path, model_path : ndarray, shape (len(orders),), complex
        Filtered secondary path ``F_e S_d`` of the true plant at the reference
        orders, and the canceller's model of it ``S^_h``.
    """

    settings: FXLMSSettings
    omega: float
    t: np.ndarray
    signals: dict
    weights: np.ndarray
    cycle_phasors: dict
    baseline: HarmonicResponse
    steady_state: HarmonicResponse
    true_path: np.ndarray
    model_path: np.ndarray

    @property
    def model_phase_error_deg(self) -> np.ndarray:
        """``angle(S^_h / (F_e S_d)_h)`` per reference order, degrees."""
        return np.degrees(np.angle(self.model_path / self.true_path))

    @checked(name=choice(LOOP_OUTPUTS), order=integer(ge=1))
    def attenuation_db(self, name: str = "z2", order: int = 1) -> np.ndarray:
        """Per-cycle attenuation of ``name`` at ``order`` against the uncontrolled plant, dB."""
        i = order - 1
        return db_ratio(self.baseline.signals[name][i], self.cycle_phasors[name][:, i])


@checked(S=STATE_SPACE_RULE, Fe=STATE_SPACE_RULE, error=choice(ERROR_SIGNALS))
def error_path(S: ct.StateSpace, Fe: ct.StateSpace, error: str) -> ct.StateSpace:
    """Secondary path plus error filter: inputs ``u``, ``pe`` (primary error);
    outputs ``ef`` and the plant outputs (``control.interconnect``).

    ``S`` is the discrete secondary path (:func:`secondary_path`), ``Fe`` the
    error filter (:func:`error_filter`), ``error`` one of :data:`ERROR_SIGNALS`.
    """
    plant = ct.ss(S.A, S.B, S.C, S.D, S.dt, inputs=["u"],
                  outputs=[f"{n}_s" for n in S.output_labels], name="secondary")
    junction = ct.summing_junction(inputs=[f"{error}_s", "pe"], output="e", dt=S.dt,
                                   name="error_sum")
    outputs = ["ef"] + [f"{n}_s" for n in S.output_labels]
    return ct.interconnect([plant, junction, Fe], inplist=["u", "pe"], outlist=outputs,
                           inputs=["u", "pe"], outputs=outputs, dt=S.dt, name="error_path",
                           check_unused=False)


def _run(value) -> tuple:
    plant, model, phase, gain = value
    return (OPERATING_CASE_RULE.test(plant),
            None if model is None else OPERATING_CASE_RULE.test(model),
            FINITE.test(phase), POSITIVE.test(gain))


#: One run of :func:`simulate_fxlms_batch`.
_RUN = Rule("a run (plant, model or None, model_phase_deg, model_gain): Table 4.1 case names or "
            "AVCParameters with a cycle_time, a finite phase (deg) and a gain > 0", _run)


@checked(runs=sequence(_RUN), profile=instance(ImpactProfile), settings=instance(FXLMSSettings))
def simulate_fxlms_batch(runs, profile: ImpactProfile,
                         settings: FXLMSSettings = FXLMSSettings()) -> list[FXLMSResult]:
    """Simulate several cancellers side by side, sample by sample.

    The LMS recursion of the module docstring is run for every entry of
    ``runs`` at once (numpy arrays over the runs, one Python loop over the
    samples), which is what keeps a study of model errors cheap.

    Parameters
    ----------
    runs : sequence of (plant, model, model_phase_deg, model_gain)
        ``plant`` and ``model`` are AVCParameters or case names (``model=None``:
        the plant itself); the phase (deg) and gain errors of the model replace
        those of ``settings``.
    profile : ImpactProfile
        The impact force; all its harmonics act on the plant.
    settings : FXLMSSettings
        Shared by every run (except the model error).

    Returns
    -------
    list of FXLMSResult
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
            reject(owner, "settings", f"FXLMSSettings with step < {bound:.4g}, the bound above which "
                   "the canceller diverges on this plant even with an exact model "
                   "(fxlms_step_bound)", settings.step)

    prepared = []
    for plant_p, model_p, phase, gain in runs:
        p = get_case(plant_p)
        q = p if model_p is None else get_case(model_p)
        if not np.isclose(profile.omega, p.operating_frequency, rtol=1e-12):
            reject(owner, "profile", f"an ImpactProfile with the plant's cycle_time "
                   f"{p.cycle_time:g} s", profile.cycle_time)
        run_settings = settings.replace(model_phase_deg=phase, model_gain=gain)
        plant, S, Fe, path = paths(p)
        # Primary: periodic steady state of the damped plant under the PRA force.
        Hp = frequency_response(plant, profile.frequencies)[:, plant.input_index["F2"], :]
        primary_phasors = Hp * F2[None, :]
        # Start in the periodic steady state of the error filter under the primary error.
        ie = plant.output_index[settings.error]
        zf = np.exp(1j * w0 * S.dt * profile.orders)
        n_s, n_f = S.nstates, Fe.nstates
        s0 = np.zeros(path.nstates)
        if n_f:
            Xf = np.linalg.solve(zf[:, None, None] * np.eye(n_f)[None] - Fe.A[None],
                                 np.broadcast_to(Fe.B, (zf.size,) + Fe.B.shape))[..., 0]
            s0[n_s:] = np.real(np.sum(Xf * primary_phasors[ie][:, None], axis=0))
        _, Sq, Feq, _ = paths(q)
        Shat = model_response(Sq, Feq, run_settings, w0)
        exact = model_response(S, Fe, settings.replace(model_phase_deg=0.0, model_gain=1.0), w0)
        prepared.append((p, S, path, primary_phasors, ie, s0, Shat, exact))
    dims = {item[2].nstates for item in prepared}
    if len(dims) != 1:
        reject(owner, "runs", "runs whose plants have the same number of states (the same "
               "settings and model structure)", sorted(dims))
    dt = prepared[0][1].dt
    t = k * dt
    R = len(prepared)
    n = prepared[0][2].nstates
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
        pi = pe[i]
        ef = Ce @ x + Du * u + Dp * pi
        states[i], U[i], EF[i] = x, u, ef
        x = A @ x + Bu @ u + Bp @ pi
        W = W - ef[:, None] * Rc[i]
    weights[cycles] = W
    results = []
    for r, (p, S, path, primary_phasors, ie, s0, Sh, exact) in enumerate(prepared):
        Y = states[:, r * n:(r + 1) * n] @ path.C.T + U[:, r, None] * path.D[:, 0][None] \
            + pe[:, r, None] * path.D[:, 1][None]
        total = {name: primary[r, j] + Y[:, 1 + j] for j, name in enumerate(S.output_labels)}
        signals = {**total, "u": U[:, r].copy(), "error_filtered": EF[:, r].copy()}
        per_cycle = {name: harmonic_content(total[name].reshape(cycles, N), profile.orders, N)
                     for name in LOOP_OUTPUTS}
        last = {name: per_cycle[name][-1] for name in per_cycle}
        steady = HarmonicResponse(profile.orders, w0, {"F2": F2, "Fc": np.zeros_like(F2), **last})
        run_settings = settings.replace(model_phase_deg=runs[r][2], model_gain=runs[r][3])
        results.append(FXLMSResult(run_settings, w0, t, signals, weights[:, r], per_cycle,
                                   harmonic_response(p, profile), steady, exact, Sh))
    return results


@checked(
    p=OPERATING_CASE_RULE,
    profile=instance(ImpactProfile),
    settings=instance(FXLMSSettings),
    model=optional(OPERATING_CASE_RULE),
)
def simulate_fxlms(p: AVCParameters | str, profile: ImpactProfile,
                   settings: FXLMSSettings = FXLMSSettings(),
                   model: AVCParameters | str | None = None) -> FXLMSResult:
    """Simulate the filtered-x LMS canceller sample by sample.

    Parameters
    ----------
    p : AVCParameters or str
        The true plant.
    profile : ImpactProfile
        The impact force (all its harmonics act on the plant).
    settings : FXLMSSettings
    model : AVCParameters or str, optional
        Parameters of the canceller's secondary-path model (default: the true
        plant; ``settings.model_gain`` and ``model_phase_deg`` apply on top).

    Returns
    -------
    FXLMSResult
    """
    return _simulate([(p, model, settings.model_phase_deg, settings.model_gain)], profile, settings,
                     "simulate_fxlms")[0]


@checked(
    p=OPERATING_CASE_RULE,
    settings=instance(FXLMSSettings),
    model=optional(OPERATING_CASE_RULE),
)
def equivalent_loop(p: AVCParameters | str, settings: FXLMSSettings = FXLMSSettings(),
                    model: AVCParameters | str | None = None) -> ct.StateSpace:
    """Closed loop of the secondary path, the error filter and the equivalent controller.

    ``control.feedback(S_e, C F_e, sign=+1)``, with ``S_e`` the discrete path from
    the LM command to the error. Its poles decide whether the canceller
    converges (all inside the unit circle) or diverges.
    """
    p = get_case(p)
    model = p if model is None else get_case(model)
    _, S, Fe = discrete_paths(p, settings)
    _, Sq, Feq = discrete_paths(model, settings)
    Shat = model_response(Sq, Feq, settings, p.operating_frequency)
    return _equivalent_loop(S, Fe, Shat, settings, p.operating_frequency)


@checked(
    p=OPERATING_CASE_RULE,
    settings=instance(FXLMSSettings),
    model=optional(OPERATING_CASE_RULE),
)
def loop_radius(p: AVCParameters | str, settings: FXLMSSettings = FXLMSSettings(),
                model: AVCParameters | str | None = None) -> float:
    """Largest pole modulus of :func:`equivalent_loop` (< 1: the canceller converges)."""
    return float(np.max(np.abs(np.linalg.eigvals(equivalent_loop(p, settings, model).A))))


@checked(p=OPERATING_CASE_RULE, phases_deg=array(), settings=instance(FXLMSSettings))
def loop_radius_over_phase(p: AVCParameters | str, phases_deg,
                           settings: FXLMSSettings = FXLMSSettings()) -> np.ndarray:
    """:func:`loop_radius` for each model phase error in ``phases_deg`` (deg).

    The plant, its discretisation and the error filter are built once.
    """
    p = get_case(p)
    phases = np.atleast_1d(np.asarray(phases_deg, dtype=float))
    if not np.all(np.isfinite(phases)):
        raise ParameterError("phases_deg must be finite (degrees)")
    _, S, Fe = discrete_paths(p, settings)
    exact = model_response(S, Fe, settings.replace(model_phase_deg=0.0), p.operating_frequency)
    out = np.empty(phases.size)
    for i, phi in enumerate(phases):
        loop = _equivalent_loop(S, Fe, exact * np.exp(1j * math.radians(phi)), settings,
                                p.operating_frequency)
        out[i] = np.max(np.abs(np.linalg.eigvals(loop.A)))
    return out


@checked(p=OPERATING_CASE_RULE, gains=array(ge=0))
def velocity_loop_damping(p: AVCParameters | str, gains) -> np.ndarray:
    """Smallest modal damping ratio of :func:`damped_plant` for each gain (N s/m).

    The state matrix is affine in the gain, ``A(g) = A(0) + g (A(1) - A(0))``;
    the eigenvalues of all gains are computed in one vectorised call.
    """
    p = get_case(p)
    g = np.atleast_1d(np.asarray(gains, dtype=float))
    if not np.all(np.isfinite(g)) or np.any(g < 0):
        raise ParameterError("gains must be finite and >= 0 (N s/m)")
    A0 = damped_plant(p, 0.0).A
    dA = damped_plant(p, 1.0).A - A0
    poles = np.linalg.eigvals(A0[None] + g[:, None, None] * dA[None])
    return np.min(-poles.real / np.abs(poles), axis=1)


@dataclasses.dataclass(frozen=True)
class FXLMSComparison:
    """FXLMS entry of :func:`lg_avc.studies.cancellation.compare_strategies`.

    Attributes
    ----------
    label : str
    steady_state : HarmonicResponse
        Last simulated cycle on the nominal plant.
    worst_model_error_db : float
        Smallest attenuation of ``z2`` at the cycle rate (last cycle) over the
        plants with +/-``fraction`` errors in ``k1``, ``k2``, ``k3``, ``c``, the
        canceller's model being the nominal plant.
    worst_phase_error_deg : float
        Largest phase error of the nominal model over those plants, degrees.
    note : str
    """

    label: str
    steady_state: HarmonicResponse
    worst_model_error_db: float
    worst_phase_error_deg: float
    note: str


@checked(p=OPERATING_CASE_RULE, settings=instance(FXLMSSettings), fraction=real(gt=0, lt=1))
def perturbed_runs(p: AVCParameters | str, settings: FXLMSSettings = FXLMSSettings(),
                   fraction: float = MODEL_ERROR.value) -> list[tuple]:
    """Run specifications for :func:`simulate_fxlms_batch`: every one-at-a-time
    perturbed plant, each with the nominal plant as the canceller's model."""
    p = get_case(p)
    return [(q, p, settings.model_phase_deg, settings.model_gain)
            for _, q in perturbed_parameters(p, fraction)]


@checked(
    p=OPERATING_CASE_RULE,
    profile=instance(ImpactProfile),
    settings=instance(FXLMSSettings),
    fraction=real(gt=0, lt=1),
    nominal=optional(instance(FXLMSResult)),
    perturbed=optional(sequence(instance(FXLMSResult))),
)
def fxlms_comparison(p: AVCParameters | str, profile: ImpactProfile,
                     settings: FXLMSSettings = FXLMSSettings(),
                     fraction: float = MODEL_ERROR.value,
                     nominal: FXLMSResult | None = None,
                     perturbed: list[FXLMSResult] | None = None) -> FXLMSComparison:
    """Run the canceller on the nominal and on every perturbed plant.

    The model is always the nominal plant (with the settings' gain and phase
    error); the plant is perturbed one parameter at a time
    (:func:`perturbed_runs`). Results already simulated may be passed as
    ``nominal`` and ``perturbed`` (in the order of :func:`perturbed_runs`).
    """
    p = get_case(p)
    runs = [] if perturbed is not None else perturbed_runs(p, settings, fraction)
    if nominal is None:
        runs = [(p, None, settings.model_phase_deg, settings.model_gain)] + runs
    results = simulate_fxlms_batch(runs, profile, settings) if runs else []
    if nominal is None:
        nominal, results = results[0], results[1:]
    if perturbed is not None:
        results = list(perturbed)
    worst = min(float(r.attenuation_db("z2", 1)[-1]) for r in results)
    phase = max(float(np.max(np.abs(r.model_phase_error_deg))) for r in results)
    s = settings
    label = (f"FXLMS on {s.error}, orders {','.join(map(str, s.orders))} "
             f"({s.cycles} cycles)")
    note = (f"LM velocity loop g = {s.damping_gain:g} N s/m; error high-pass order "
            f"{s.highpass_order} at {s.highpass_fraction:g} w0; step {s.step:g}/cycle")
    return FXLMSComparison(label, nominal.steady_state, worst, phase, note)
