"""The AVC model with forces in newtons and the force transmitted to the base,
and the same masses with a collocated counter-force on the engine block.

Steady-state harmonic responses of the AVC plants as phasors per harmonic.

Phasors ``X`` stand for ``x(t) = Re(X exp(j h omega_0 t))``; ``F1`` is the
thesis's counter-force input (it acts as ``-F1`` on the LM mass, eq. 4.1), a
collocated counter-force ``Fc`` acts as ``+Fc`` on the engine block, like
``F2``.

Feedforward counter-forces at the cycle rate: the one that nulls ``z2`` (or
the transmitted force) through the LM or on the engine block, and the steady
state of every feedforward strategy.

Time simulation of the periodic steady state: harmonic inputs from an
exosystem, the periodic initial state found by shooting over one cycle.

Sensitivity of a cancellation: the residual against the counter-force's
amplitude and phase error, and the models as affine functions of one
stiffness or damping rate, evaluated for many errors at once.
"""

from __future__ import annotations

import control as ct
import dataclasses
import math
import numpy as np
import scipy.linalg
from collections.abc import Callable, Sequence
from collections.abc import Mapping

from lg_avc.assumptions import MODEL_ERROR
from lg_avc.core.avc import AVC_INPUTS, AVC_STATES, avc_state_space, damping_matrix, mass_matrix, stiffness_matrix
from lg_avc.core.frequency import db_ratio, frequency_response
from lg_avc.core.lti import mechanical_state_space
from lg_avc.core.parameters import AVCParameters, CASE_RULE, get_case
from lg_avc.core.validation import FINITE, FREQUENCIES_RULE, POSITIVE, ParameterError, STATE_SPACE_RULE, SYSTEM_RULE, UnknownNameError, any_of, array, checked, choice, function, instance, integer, integers, mapping, optional, pair, real, reject, sequence, text
from lg_avc.studies.impact import ImpactProfile, harmonic_signal

__all__ = ["PLANT_OUTPUTS", "LOOP_OUTPUTS", "avc_plant", "collocated_plant", "transmitted_force", "relative_phase_deg", "HarmonicResponse", "harmonic_response", "closed_loop_harmonic_response", "channel", "cancelling_counter_force", "STRATEGY_LABELS", "operating_point", "STABILITY_MARGIN", "PeriodicSimulation", "simulate_periodic", "tracking_residual_db", "tracking_tolerance", "PERTURBED_FIELDS", "perturbed_parameters", "affine_family", "perturbed_frequency_response", "feedforward_model_error", "check_factors", "affine_response"]


#: Outputs of :func:`avc_plant`: displacements (m), transmitted force (N), velocities (m/s).
PLANT_OUTPUTS = ("z1", "z2", "FT", "z1_dot", "z2_dot")

#: Outputs of every closed loop driven by the impact force: displacements, base force, LM force.
LOOP_OUTPUTS = ("z1", "z2", "FT", "F1")


def _mount_block(p: AVCParameters, name: str = "mount") -> ct.StateSpace:
    """``FT = k1 z1 + k3 z2 + c3 z2'``: what touches the base (see :func:`transmitted_force`)."""
    return ct.ss([], [], [], [[p.k1, p.k3, p.c3]], inputs=["z1", "z2", "z2_dot"], outputs=["FT"],
                 name=name)


@checked(p=CASE_RULE)
def avc_plant(p: AVCParameters | str) -> ct.StateSpace:
    """The AVC model (eq. 4.1-4.5) with forces in N and the transmitted force.

    :func:`lg_avc.avc_state_space` with ``input_scaling="newton"`` (``F1`` acts
    as ``-F1`` on the LM), given two extra velocity outputs and interconnected
    with the mount block ``FT = k1 z1 + k3 z2 + c3 z2'`` (``c3 = 0`` in the thesis).

    Returns
    -------
    control.StateSpace
        States ``(z1, z1', z2, z2')``; inputs ``F1``, ``F2`` (N); outputs
        ``z1``, ``z2`` (m), ``FT`` (N), ``z1_dot``, ``z2_dot`` (m/s).
    """
    p = get_case(p)
    sys = avc_state_space(p, "newton")
    velocity_rows = np.eye(4)[[1, 3]]
    full = ct.ss(sys.A, sys.B, np.vstack([sys.C, velocity_rows]), np.zeros((4, 2)),
                 inputs=list(AVC_INPUTS), outputs=["z1", "z2", "z1_dot", "z2_dot"],
                 states=list(sys.state_labels), name="avc")
    return ct.interconnect([full, _mount_block(p)], inplist=list(AVC_INPUTS),
                           outlist=list(PLANT_OUTPUTS), inputs=list(AVC_INPUTS),
                           outputs=list(PLANT_OUTPUTS), name="avc_plant")


@checked(p=CASE_RULE)
def collocated_plant(p: AVCParameters | str) -> ct.StateSpace:
    """The same masses, springs and damper with the counter-force on the engine block.

    ``M q'' + C q' + K q = [0, Fc + F2]``: an idealised inertial actuator (for
    example the LM's forcer reacting directly against the block) whose reaction
    mass is not modelled. Built with :func:`lg_avc.mechanical_state_space` from
    the matrices of eq. 4.5.

    Returns
    -------
    control.StateSpace
        Inputs ``Fc``, ``F2`` (N); outputs ``z1``, ``z2`` (m), ``FT`` (N).
    """
    p = get_case(p)
    disp = mechanical_state_space(
        mass_matrix(p), damping_matrix(p), stiffness_matrix(p), np.array([[0.0, 0.0], [1.0, 1.0]]),
        inputs=["Fc", "F2"], outputs=["z1", "z2"],
        states=list(AVC_STATES), name="collocated")
    sys = ct.ss(disp.A, disp.B, np.vstack([disp.C, np.eye(4)[[3]]]), np.zeros((3, 2)),
                inputs=["Fc", "F2"], outputs=["z1", "z2", "z2_dot"], states=list(AVC_STATES),
                name="collocated")
    return ct.interconnect([sys, _mount_block(p)], inplist=["Fc", "F2"],
                           outlist=["z1", "z2", "FT"], inputs=["Fc", "F2"],
                           outputs=["z1", "z2", "FT"], name="collocated_plant")


#: A time series (real) or phasors (complex) of one signal.
_SERIES = any_of(array(), array(dtype=complex))


@checked(p=CASE_RULE, z1=_SERIES, z2=_SERIES, actuator_reaction=optional(_SERIES),
         z2_dot=optional(_SERIES))
def transmitted_force(p: AVCParameters | str, z1, z2, actuator_reaction=None, z2_dot=None):
    """Force the AVC model exerts on its base, N.

    In Figure 4.1 only the springs ``k1`` (LM to base) and ``k3`` (LG to base)
    touch the base; ``k2`` and ``c`` join the two masses, so their forces are
    internal and cancel in the sum. The force on the base (positive along
    ``x``) is therefore ``FT = k1 z1 + k3 z2`` (works for time series and for
    phasors), plus ``c3 z2'`` with the optional mount damper (pass the LG
    velocity ``z2_dot``, m/s; required when ``p.c3 > 0``). The thesis's LM force
    is an external force on ``M1`` (eq. 4.1); if the LM's stator were fixed to the
    base its reaction ``+F1`` would reach the base as well: pass it as
    ``actuator_reaction`` to include it.

    Raises
    ------
    ParameterError
        If ``p.c3 > 0`` and ``z2_dot`` is not given.
    """
    p = get_case(p)
    for name, value in (("z2", z2), ("actuator_reaction", actuator_reaction), ("z2_dot", z2_dot)):
        if value is not None and value.shape != z1.shape:
            reject("transmitted_force", name, f"an array of the shape of z1 {z1.shape}", value)
    if p.c3 and z2_dot is None:
        reject("transmitted_force", "z2_dot", "the LG velocity (m/s) when the mount has damping "
               f"c3 = {p.c3:g} N s/m > 0", z2_dot)
    ft = p.k1 * z1 + p.k3 * z2
    if p.c3:
        ft = ft + p.c3 * z2_dot
    return ft if actuator_reaction is None else ft + np.asarray(actuator_reaction)


@checked(x=array(dtype=complex, ndim=0), reference=array(dtype=complex, ndim=0))
def relative_phase_deg(x, reference) -> float:
    """Phase of ``x`` relative to ``reference``, degrees, wrapped to (-180, 180].

    The wrap is explicit so that a phase of exactly 180 degrees prints as
    ``180`` whatever the sign of a rounding-level imaginary part.
    """
    angle = math.degrees(float(np.angle(complex(x) / complex(reference))))
    return 180.0 - ((180.0 - round(angle, 9)) % 360.0)


@dataclasses.dataclass(frozen=True)
class HarmonicResponse:
    """Periodic steady state as phasors per harmonic.

    Attributes
    ----------
    orders : ndarray of int, shape (H,)
    omega : float
        Fundamental, rad/s.
    signals : mapping of str to ndarray, shape (H,), complex
        ``"F2"`` (impact force, N), ``"F1"`` (LM counter-force input, N),
        ``"Fc"`` (collocated force on the block, N), ``"z1"``, ``"z2"`` (m),
        ``"FT"`` (transmitted force, N).
    """

    orders: np.ndarray
    omega: float
    signals: Mapping[str, np.ndarray]

    @checked(name=text(), order=integer(ge=1))
    def amplitude(self, name: str, order: int = 1) -> float:
        """``|X_h|`` of one signal at one harmonic order."""
        index = self._index("amplitude", name, order)
        return float(np.abs(self.signals[name][index]))

    def _index(self, method: str, name: str, order: int, reference: str | None = None) -> int:
        """Index of ``order``; :class:`ParameterError` for an unknown signal or order."""
        owner = f"HarmonicResponse.{method}"
        for argument, signal in (("name", name), ("reference", reference)):
            if signal is not None and signal not in self.signals:
                reject(owner, argument, f"one of the signals {tuple(self.signals)}", signal,
                       UnknownNameError)
        index = np.flatnonzero(self.orders == order)
        if index.size == 0:
            reject(owner, "order", f"one of the orders {self.orders.tolist()}", order)
        return int(index[0])

    @checked(name=text(), reference=text(), order=integer(ge=1), sign=FINITE)
    def phase_deg(self, name: str, reference: str = "F2", order: int = 1,
                  sign: float = 1.0) -> float:
        """Phase of ``sign * name`` relative to ``reference`` at one order, degrees in (-180, 180].

        ``sign=-1`` gives the push of the LM input on the LM mass (``-F1``, eq. 4.1).
        """
        i = self._index("phase_deg", name, order, reference)
        return relative_phase_deg(sign * self.signals[name][i], self.signals[reference][i])

    @checked(name=text())
    def rms(self, name: str) -> float:
        """RMS over the cycle of the harmonic sum, ``sqrt(sum |X_h|^2 / 2)``."""
        self._index("rms", name, int(self.orders[0]))
        return float(np.sqrt(0.5 * np.sum(np.abs(self.signals[name]) ** 2)))

    @checked(name=text(), t=array())
    def waveform(self, name: str, t) -> np.ndarray:
        """Time series of one signal (the truncated harmonic sum)."""
        self._index("waveform", name, int(self.orders[0]))
        return harmonic_signal(self.signals[name], self.orders, self.omega, t)

    @checked(name=text(), points_per_cycle=integer(ge=2))
    def peak(self, name: str, points_per_cycle: int = 2048) -> float:
        """``max |x(t)|`` over one cycle, on a grid of ``points_per_cycle`` points."""
        self._index("peak", name, int(self.orders[0]))
        t = np.arange(points_per_cycle) * (2.0 * math.pi / self.omega) / points_per_cycle
        return float(np.max(np.abs(self.waveform(name, t))))


@checked(
    H=array(dtype=complex, finite=False),
    sys=SYSTEM_RULE,
    output=text(),
    input=text(),
)
def channel(H: np.ndarray, sys, output: str, input: str) -> np.ndarray:
    """The ``output <- input`` entries of a response ``H`` of ``sys`` (first two axes)."""
    for argument, name, labels in (("output", output, sys.output_labels),
                                   ("input", input, sys.input_labels)):
        if name not in labels:
            reject("channel", argument, f"one of the {argument}s of {sys.name!r}: {tuple(labels)}",
                   name, UnknownNameError)
    if H.ndim < 2 or H.shape[:2] != (sys.noutputs, sys.ninputs):
        reject("channel", "H", f"a response of {sys.name!r}, of shape ({sys.noutputs}, "
               f"{sys.ninputs}, ...)", H)
    return H[sys.output_index[output], sys.input_index[input]]


@checked(
    p=CASE_RULE,
    profile=instance(ImpactProfile),
    F1=optional(array(dtype=complex, ndim=1)),
    Fc=optional(array(dtype=complex, ndim=1)),
)
def harmonic_response(p: AVCParameters | str, profile: ImpactProfile, *,
                      F1=None, Fc=None) -> HarmonicResponse:
    """Steady state under the impact force plus given counter-force phasors.

    ``z = G(j h omega_0) [F1_h, F2_h]`` for the LM path (:func:`avc_plant`) and
    ``G_c(j h omega_0) [Fc_h, 0]`` added for the collocated path
    (:func:`collocated_plant`), all harmonics in one vectorised call.

    Parameters
    ----------
    p : AVCParameters or str
    profile : ImpactProfile
    F1, Fc : array_like, shape (H,), optional
        LM counter-force and collocated counter-force phasors (N); zero if omitted.
    """
    p = get_case(p)
    w = profile.frequencies
    F2 = profile.phasors()
    zeros = np.zeros_like(F2)
    F1 = zeros if F1 is None else F1
    Fc = zeros if Fc is None else Fc
    for name, value in (("F1", F1), ("Fc", Fc)):
        if value.shape != F2.shape:
            reject("harmonic_response", name, f"{F2.size} counter-force phasors (N), one per "
                   f"harmonic order 1..{profile.max_order}", value)
    plant = avc_plant(p)
    H = frequency_response(plant, w)
    out = {name: channel(H, plant, name, "F1") * F1 + channel(H, plant, name, "F2") * F2
           for name in ("z1", "z2", "FT")}
    if np.any(Fc != 0):
        colloc = collocated_plant(p)
        Hc = frequency_response(colloc, w)
        for name in ("z1", "z2", "FT"):
            out[name] = out[name] + channel(Hc, colloc, name, "Fc") * Fc
    return HarmonicResponse(profile.orders, profile.omega,
                            {"F2": F2, "F1": F1, "Fc": Fc, **out})


@checked(closed_loop=STATE_SPACE_RULE, profile=instance(ImpactProfile))
def closed_loop_harmonic_response(closed_loop: ct.StateSpace,
                                  profile: ImpactProfile) -> HarmonicResponse:
    """Steady state of a closed loop driven by the impact force.

    Parameters
    ----------
    closed_loop : control.StateSpace
        Input ``F2``; outputs ``z1``, ``z2``, ``FT`` and ``F1`` (for example
        ``CancellationLQRDesign.closed_loop()``).
    """
    missing = [n for n in LOOP_OUTPUTS if n not in closed_loop.output_labels]
    if "F2" not in closed_loop.input_labels or missing:
        reject("closed_loop_harmonic_response", "closed_loop", f"a closed loop with input 'F2' and "
               f"outputs {LOOP_OUTPUTS}", closed_loop.name)
    w = profile.frequencies
    F2 = profile.phasors()
    H = frequency_response(closed_loop, w)
    sig = {name: channel(H, closed_loop, name, "F2") * F2 for name in LOOP_OUTPUTS}
    return HarmonicResponse(profile.orders, profile.omega,
                            {"F2": F2, "Fc": np.zeros_like(F2), **sig})


def _select_orders(profile: ImpactProfile, orders) -> np.ndarray:
    if isinstance(orders, str):
        return np.ones(profile.max_order, dtype=bool)
    if max(orders) > profile.max_order:
        reject("cancelling_counter_force", "orders", f"'all' or harmonic orders within the "
               f"profile's 1..{profile.max_order}", orders)
    return np.isin(profile.orders, orders)


@checked(
    p=CASE_RULE,
    profile=instance(ImpactProfile),
    target=choice(('z2', 'FT')),
    orders=any_of(choice(('all',)), integers(ge=1)),
    path=choice(('lm', 'collocated')),
)
def cancelling_counter_force(p: AVCParameters | str, profile: ImpactProfile, *,
                             target: str = "z2", orders=(1,), path: str = "lm") -> np.ndarray:
    """Counter-force phasors that null ``target`` at the chosen harmonics.

    ``F_h = -G_{target,F2}(j h omega_0) / G_{target,u}(j h omega_0) A_h`` for the
    selected orders (0 elsewhere), ``u`` being the LM input ``F1`` (``path="lm"``)
    or the collocated force ``Fc`` (``path="collocated"``). For ``target="z2"``
    and the LM path this is, from Cramer's rule on eq. 4.7,
    ``F1/F2 = (k1 + k2 - M1 w^2 + j c w) / (k2 + j c w)`` (independent of ``k3``
    and ``M2``); for the collocated path it is simply ``Fc = -F2``.

    Parameters
    ----------
    p : AVCParameters or str
    profile : ImpactProfile
    target : {"z2", "FT"}
    orders : sequence of int or "all"
    path : {"lm", "collocated"}

    Returns
    -------
    ndarray, shape (max_order,), complex
        Phasors in N.
    """
    p = get_case(p)
    if target not in ("z2", "FT"):
        raise ParameterError(f"target must be 'z2' or 'FT'; got {target!r}")
    if path not in ("lm", "collocated"):
        raise ParameterError(f"path must be 'lm' or 'collocated'; got {path!r}")
    mask = _select_orders(profile, orders)
    plant, u = (avc_plant(p), "F1") if path == "lm" else (collocated_plant(p), "Fc")
    H = frequency_response(plant, profile.frequencies)
    ratio = -channel(H, plant, target, "F2") / channel(H, plant, target, u)
    return np.where(mask, ratio * profile.phasors(), 0.0)


#: Feedforward strategies of :func:`operating_point`, key -> label.
STRATEGY_LABELS: dict[str, str] = {
    "none": "(a) no counter-force",
    "thesis": "(b) thesis: F1 = F2 (anti-phase on the LM)",
    "cancel_z2": "(c) LM counter-force cancelling z2 at the fundamental",
    "cancel_z2_all": "(c') LM counter-force cancelling z2 at every harmonic",
    "cancel_ft": "(d) LM counter-force cancelling FT at the fundamental",
    "collocated": "(e) collocated -F2 on the block, fundamental",
    "collocated_all": "(e') collocated -F2(t) on the block, every harmonic",
}


@checked(p=CASE_RULE, profile=instance(ImpactProfile))
def operating_point(p: AVCParameters | str, profile: ImpactProfile) -> dict[str, HarmonicResponse]:
    """Steady state at the cycle rate for every feedforward strategy.

    Returns
    -------
    dict
        Keys of :data:`STRATEGY_LABELS`; the thesis's strategy feeds the impact
        force itself into the ``F1`` input (``F1(t) = F2(t)``, so the LM is pushed
        with ``-F2(t)``: "anti-phase", Table 4.1).
    """
    p = get_case(p)
    F2 = profile.phasors()
    lm = lambda **kw: cancelling_counter_force(p, profile, path="lm", **kw)  # noqa: E731
    colloc = lambda **kw: cancelling_counter_force(p, profile, path="collocated", **kw)  # noqa: E731
    return {
        "none": harmonic_response(p, profile),
        "thesis": harmonic_response(p, profile, F1=F2),
        "cancel_z2": harmonic_response(p, profile, F1=lm(target="z2", orders=(1,))),
        "cancel_z2_all": harmonic_response(p, profile, F1=lm(target="z2", orders="all")),
        "cancel_ft": harmonic_response(p, profile, F1=lm(target="FT", orders=(1,))),
        "collocated": harmonic_response(p, profile, Fc=colloc(target="z2", orders=(1,))),
        "collocated_all": harmonic_response(p, profile, Fc=colloc(target="z2", orders="all")),
    }


#: Smallest relative decay rate ``-Re(p) / |p|`` (the least damping ratio) of a pole that
#: :func:`simulate_periodic` accepts. The least damped mode of the AVC model has about 1.4e-4;
#: a mode with no damping has ``Re(p)`` at rounding level, some 1e-16 |p|.
STABILITY_MARGIN = 1e-9


@dataclasses.dataclass(frozen=True)
class PeriodicSimulation:
    """Result of :func:`simulate_periodic`.

    Attributes
    ----------
    t : ndarray
        Sample times, s (``cycles * samples_per_cycle`` samples from 0).
    outputs : mapping of str to ndarray
        Plant outputs and the generated inputs, sampled at ``t``.
    samples_per_cycle : int
    periodicity_error : float
        ``max |x(T) - x(0)|`` of the plant state over the first simulated cycle
        (m and m/s): zero up to rounding in a true periodic steady state.
    """

    t: np.ndarray
    outputs: Mapping[str, np.ndarray]
    samples_per_cycle: int
    periodicity_error: float


def _exosystem(omega: float, orders: np.ndarray,
               phasors: Mapping[str, np.ndarray]) -> ct.StateSpace:
    """Undamped oscillators generating ``Re(X_h e^{j h omega t})`` for each input."""
    blocks, names = [], []
    for h in orders:
        blocks.append(np.array([[0.0, -h * omega], [h * omega, 0.0]]))
        names += [f"cos{h}", f"sin{h}"]
    A = scipy.linalg.block_diag(*blocks)
    rows = []
    for X in phasors.values():
        X = np.asarray(X, dtype=complex)
        rows.append(np.ravel(np.column_stack([X.real, -X.imag])))
    n = A.shape[0]
    return ct.ss(A, np.zeros((n, 0)), np.array(rows), np.zeros((len(rows), 0)),
                 outputs=list(phasors), states=names, name="exosystem")


@checked(
    plant=STATE_SPACE_RULE,
    omega=POSITIVE,
    orders=integers(ge=1),
    input_phasors=mapping(keys=text(), values=array(dtype=complex, ndim=1)),
    samples_per_cycle=integer(ge=4),
    cycles=integer(ge=1),
)
def simulate_periodic(plant: ct.StateSpace, omega: float, orders, input_phasors: Mapping,
                      *, samples_per_cycle: int = 64, cycles: int = 2) -> PeriodicSimulation:
    """Simulate the periodic steady state of ``plant`` under harmonic inputs.

    The inputs are generated by an exosystem of undamped oscillators (one pair
    of states per harmonic), interconnected with the plant
    (``control.interconnect``) into an autonomous system. Its periodic initial
    state is found by shooting over one cycle: with the state transition matrix
    ``Phi = exp(A T)`` partitioned into plant (p) and exosystem (e) blocks, the
    plant part solves ``(I - Phi_pp) x_p(0) = Phi_pe w(0)``. The response is then
    computed by ``control.initial_response`` (matrix exponential, exact for an
    autonomous linear system). This avoids waiting for the transients to decay:
    the in-phase mode of the AVC model decays with a time constant of the order
    of 2600 s.

    Parameters
    ----------
    plant : control.StateSpace
        Asymptotically stable; every input must be named in ``input_phasors``.
    omega : float
        Fundamental, rad/s.
    orders : sequence of int
    input_phasors : mapping of input name to phasors (shape (H,))
    samples_per_cycle, cycles : int

    Returns
    -------
    PeriodicSimulation
    """
    owner = "simulate_periodic"
    orders = np.asarray(orders, dtype=int)
    missing = [name for name in plant.input_labels if name not in input_phasors]
    if missing:
        reject(owner, "input_phasors", f"phasors for every plant input ({plant.input_labels}; "
               f"missing {missing})", sorted(input_phasors))
    phasors = {name: input_phasors[name] for name in plant.input_labels}
    if any(X.shape != orders.shape for X in phasors.values()):
        reject(owner, "input_phasors", f"one phasor per order ({orders.size}) for every input",
               {name: X.shape for name, X in phasors.items()})
    if 2 * orders.max() >= samples_per_cycle:
        reject(owner, "samples_per_cycle", f"an integer > 2 x the highest order {orders.max()} "
               "(Nyquist)", samples_per_cycle)
    poles = np.linalg.eigvals(plant.A)
    # A periodic steady state needs every pole strictly inside the left half plane; an undamped
    # mode (c = 0) has poles on the imaginary axis up to rounding, so "< 0" alone would pass it.
    if poles.size and np.max(poles.real) >= -STABILITY_MARGIN * max(np.max(np.abs(poles)), 1.0):
        reject(owner, "plant", "an asymptotically stable plant (every pole with Re < "
               f"-{STABILITY_MARGIN:g} |pole|: an undamped model such as c = 0 has no periodic "
               "steady state)", float(np.max(poles.real)))
    exo = _exosystem(omega, orders, phasors)
    system = ct.interconnect([plant, exo], inplist=[],
                             outlist=list(plant.output_labels) + list(phasors),
                             name="periodic")
    n = plant.nstates
    T = 2.0 * math.pi / omega
    Phi = scipy.linalg.expm(system.A * T)
    w0 = np.tile([1.0, 0.0], orders.size)
    xp0 = np.linalg.solve(np.eye(n) - Phi[:n, :n], Phi[:n, n:] @ w0)
    x0 = np.concatenate([xp0, w0])
    t = np.arange(cycles * samples_per_cycle + 1) * (T / samples_per_cycle)
    response = ct.initial_response(system, t, x0)
    states = np.asarray(response.states)
    periodicity = float(np.max(np.abs(states[:n, samples_per_cycle] - xp0)))
    y = np.asarray(response.outputs)
    names = list(plant.output_labels) + list(phasors)
    return PeriodicSimulation(t[:-1], {name: y[i, :-1] for i, name in enumerate(names)},
                              samples_per_cycle, periodicity)


@checked(amplitude_error=array(nonempty=False), phase_error_deg=array(nonempty=False))
def tracking_residual_db(amplitude_error, phase_error_deg) -> np.ndarray:
    """Residual of a cancellation whose counter-force is off in amplitude and phase.

    If the exact counter-force ``F*`` is delivered as ``(1 + e) e^{j phi} F*``, the
    residual at that harmonic is ``D (1 - (1 + e) e^{j phi})`` for the
    uncontrolled response ``D``, whatever the plant. Returns
    ``20 log10 |1 - (1 + e) e^{j phi}|`` in dB (negative = attenuation), broadcast
    over the inputs.

    Parameters
    ----------
    amplitude_error : array_like
        Relative amplitude error ``e`` (0.1 = 10 % too large).
    phase_error_deg : array_like
        Phase error ``phi``, degrees.
    """
    try:
        np.broadcast_shapes(amplitude_error.shape, phase_error_deg.shape)
    except ValueError:
        reject("tracking_residual_db", "phase_error_deg", f"an array broadcastable with "
               f"amplitude_error of shape {amplitude_error.shape}", phase_error_deg)
    e = amplitude_error
    phi = np.radians(phase_error_deg)
    with np.errstate(divide="ignore"):
        return 20.0 * np.log10(np.abs(1.0 - (1.0 + e) * np.exp(1j * phi)))


@checked(attenuation_db=POSITIVE, omega=optional(POSITIVE))
def tracking_tolerance(attenuation_db: float, omega: float | None = None) -> dict[str, float]:
    """How precisely the counter-force must be delivered for a given attenuation.

    From :func:`tracking_residual_db`: with no phase error the amplitude may be
    off by ``+/- r``, with ``r = 10^(-A/20)``; with no amplitude error the phase
    may be off by ``2 arcsin(r/2)``. ``omega`` (rad/s) converts the phase to a
    timing error, s.

    Returns
    -------
    dict
        ``"amplitude"`` (relative), ``"phase_deg"`` (deg) and, if ``omega`` is
        given, ``"timing_s"`` (s).
    """
    r = 10.0 ** (-attenuation_db / 20.0)
    phase = 2.0 * math.degrees(math.asin(min(r / 2.0, 1.0)))
    out = {"amplitude": r, "phase_deg": phase}
    if omega is not None:
        out["timing_s"] = math.radians(phase) / omega
    return out


#: Parameters varied in the robustness studies (Table 4.1's stiffnesses and damping).
PERTURBED_FIELDS: tuple[str, ...] = ("k1", "k2", "k3", "c")


@checked(
    p=CASE_RULE,
    fraction=real(gt=0, lt=1),
    fields=sequence(choice(PERTURBED_FIELDS), unique=True),
)
def perturbed_parameters(p: AVCParameters | str, fraction: float = MODEL_ERROR.value,
                         fields: Sequence[str] = PERTURBED_FIELDS
                         ) -> list[tuple[str, AVCParameters]]:
    """One-at-a-time perturbations ``field * (1 -/+ fraction)``.

    Returns
    -------
    list of (label, AVCParameters)
        Labels such as ``"k2 -20%"``.
    """
    p = get_case(p)
    out = []
    for field in fields:
        _field_value(p, field)
        for sign in (-1, 1):
            value = getattr(p, field) * (1 + sign * fraction)
            out.append((f"{field} {sign * 100 * fraction:+.0f}%", p.replace(**{field: value})))
    return out


def _field_value(p: AVCParameters, field: str) -> float:
    if field not in PERTURBED_FIELDS:
        raise ParameterError(f"field must be one of {PERTURBED_FIELDS}; got {field!r}")
    return getattr(p, field)


@checked(
    builder=function(),
    p=CASE_RULE,
    field=choice(PERTURBED_FIELDS),
    nominal=optional(STATE_SPACE_RULE),
)
def affine_family(builder: Callable[[AVCParameters], ct.StateSpace], p: AVCParameters | str,
                  field: str, nominal: ct.StateSpace | None = None):
    """A state-space model as an affine function of one stiffness or damping rate.

    The equations of motion are linear in ``k1``, ``k2``, ``k3`` and ``c``, and so
    are the matrices of any model built from them with fixed controller matrices
    (open or closed loop; the mount force ``k1 z1 + k3 z2`` makes ``C`` depend on
    ``k1`` and ``k3``). ``builder(p)`` is called at the nominal value ``v`` and at
    ``2 v``; the differences ``dX`` give ``X(f) = X + (f - 1) dX`` for a factor
    ``f`` on the field.

    ``nominal`` may pass ``builder(p)`` if it is already built.

    Returns
    -------
    (A, dA), (B, dB), (C, dC), (D, dD) : pairs of ndarray
        Nominal matrices and their changes per unit factor.
    """
    p = get_case(p)
    value = _field_value(p, field)
    a = builder(p) if nominal is None else nominal
    b = builder(p.replace(**{field: 2.0 * value}))
    return tuple((getattr(a, n), getattr(b, n) - getattr(a, n)) for n in ("A", "B", "C", "D"))


@checked(factors=array(gt=0))
def check_factors(factors) -> np.ndarray:
    f = np.atleast_1d(np.asarray(factors, dtype=float))
    if f.ndim != 1 or not np.all(np.isfinite(f)) or np.any(f <= 0):
        raise ParameterError("factors must be a 1-D array of finite values > 0")
    return f


@checked(
    builder=function(),
    p=CASE_RULE,
    field=choice(PERTURBED_FIELDS),
    factors=array(gt=0),
    omega=FREQUENCIES_RULE,
    nominal=optional(STATE_SPACE_RULE),
)
def perturbed_frequency_response(builder, p, field: str, factors, omega,
                                 nominal: ct.StateSpace | None = None) -> np.ndarray:
    """Frequency response for every factor on ``field``, vectorised.

    ``H(f, j w) = C(f) (j w I - A(f))^{-1} B(f) + D(f)`` with the affine
    matrices of :func:`affine_family`, solved for all factors and frequencies in
    one batched ``numpy.linalg.solve``.

    Returns
    -------
    ndarray, shape (len(factors), n_outputs, n_inputs, len(omega)), complex
    """
    return affine_response(affine_family(builder, p, field, nominal), factors, omega)


@checked(
    family=sequence(pair(array(), increasing=False)),
    factors=array(gt=0),
    omega=FREQUENCIES_RULE,
)
def affine_response(family, factors, omega) -> np.ndarray:
    (A, dA), (B, dB), (C, dC), (D, dD) = family
    f = check_factors(factors) - 1.0
    w = np.atleast_1d(np.asarray(omega, dtype=float))
    n = A.shape[0]
    Af = A[None] + f[:, None, None] * dA[None]
    Bf = B[None] + f[:, None, None] * dB[None]
    Cf = C[None] + f[:, None, None] * dC[None]
    Df = D[None] + f[:, None, None] * dD[None]
    M = 1j * w[None, :, None, None] * np.eye(n)[None, None] - Af[:, None]
    X = np.linalg.solve(M, np.broadcast_to(Bf[:, None], M.shape[:2] + B.shape))
    return np.einsum("fij,fwjk->fikw", Cf, X) + Df[..., None]


@checked(
    p=CASE_RULE,
    profile=instance(ImpactProfile),
    field=choice(PERTURBED_FIELDS),
    factors=array(gt=0),
    target=choice(('z2', 'FT')),
)
def feedforward_model_error(p: AVCParameters | str, profile: ImpactProfile, field: str,
                            factors, target: str = "z2") -> np.ndarray:
    """Attenuation at the fundamental when the counter-force comes from a wrong model.

    The counter-force cancelling ``target`` at the fundamental is computed from
    the nominal parameters and applied to the plant with ``field`` scaled by each
    factor. Returns ``20 log10 |z2_open / z2_with_counter-force|`` (dB) on the
    perturbed plant, for ``z2`` (``target`` selects which output the nominal
    counter-force was designed to null).
    """
    p = get_case(p)
    F1 = cancelling_counter_force(p, profile, target=target, orders=(1,))[0]
    A2 = profile.phasors()[0]
    H = perturbed_frequency_response(avc_plant, p, field, factors, [profile.omega])[..., 0]
    plant = avc_plant(p)
    i, j1, j2 = plant.output_index["z2"], plant.input_index["F1"], plant.input_index["F2"]
    return db_ratio(H[:, i, j2] * A2, H[:, i, j1] * F1 + H[:, i, j2] * A2)
