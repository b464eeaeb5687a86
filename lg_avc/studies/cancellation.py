"""Feedforward cancellation at the cycle rate: the AVC plants in newtons with the
force transmitted to the base, their periodic steady state as phasors per
harmonic, the counter-forces that null ``z2`` (or the base force), the same
steady state simulated in time, and the residual of a counter-force delivered
with errors.

Phasors ``X`` stand for ``x(t) = Re(X exp(j h omega_0 t))``; ``F1`` is the
thesis's counter-force input (it acts as ``-F1`` on the LM, eq. 4.1), a
collocated counter-force ``Fc`` acts as ``+Fc`` on the engine block, like ``F2``.
"""

from __future__ import annotations

import control as ct
import dataclasses
import math
import numpy as np
import scipy.linalg
from collections.abc import Mapping

from lg_avc.core.avc import AVC_STATES, avc_state_space, damping_matrix, mass_matrix, stiffness_matrix
from lg_avc.core.frequency import db_ratio, frequency_response
from lg_avc.core.lti import mechanical_state_space
from lg_avc.core.parameters import AVCParameters, CASE_RULE, get_case
from lg_avc.core.validation import POSITIVE, Rule, STATE_SPACE_RULE, UnknownNameError, any_of, array, checked, choice, instance, integer, integers, optional, reject, text
from lg_avc.studies.impact import ImpactProfile, harmonic_signal

_INPUTS = ["F1", "F2"]       # the inputs of the AVC model (eq. 4.5)

__all__ = ["LOOP_OUTPUTS", "avc_plant", "collocated_plant", "transmitted_force",
           "harmonic_response", "closed_loop_harmonic_response", "cancelling_counter_force",
           "STRATEGY_LABELS", "operating_point", "simulate_periodic", "tracking_residual_db"]


#: Outputs of every closed loop driven by the impact force: displacements, base force, LM force.
LOOP_OUTPUTS = ("z1", "z2", "FT", "F1")


_PLANT_OUTPUTS = ("z1", "z2", "FT", "z1_dot", "z2_dot")


def _mount_block(p: AVCParameters) -> ct.StateSpace:
    """``FT = k1 z1 + k3 z2 + c3 z2'``: what touches the base (see :func:`transmitted_force`)."""
    return ct.ss([], [], [], [[p.k1, p.k3, p.c3]], inputs=["z1", "z2", "z2_dot"], outputs=["FT"],
                 name="mount")


def avc_plant(p: AVCParameters | str) -> ct.StateSpace:
    """The AVC model (eq. 4.1-4.5) with forces in N and the transmitted force
    ``FT = k1 z1 + k3 z2 + c3 z2'`` (``c3 = 0`` in the thesis).

    States ``(z1, z1', z2, z2')``; inputs ``F1``, ``F2`` (N); outputs ``z1``,
    ``z2`` (m), ``FT`` (N), ``z1_dot``, ``z2_dot`` (m/s).
    """
    p = get_case(p)
    sys = avc_state_space(p, "newton")
    full = ct.ss(sys.A, sys.B, np.vstack([sys.C, np.eye(4)[[1, 3]]]), np.zeros((4, 2)),
                 inputs=_INPUTS, outputs=["z1", "z2", "z1_dot", "z2_dot"],
                 states=list(sys.state_labels), name="avc")
    return ct.interconnect([full, _mount_block(p)], inplist=_INPUTS,
                           outlist=list(_PLANT_OUTPUTS), inputs=_INPUTS,
                           outputs=list(_PLANT_OUTPUTS), name="avc_plant")


def collocated_plant(p: AVCParameters | str) -> ct.StateSpace:
    """The same masses with the counter-force on the engine block, ``M q'' + C q' + K q = [0, Fc + F2]``.

    An idealised inertial actuator on the block (eq. 4.5's matrices). Inputs
    ``Fc``, ``F2`` (N); outputs ``z1``, ``z2`` (m), ``FT`` (N).
    """
    p = get_case(p)
    disp = mechanical_state_space(
        mass_matrix(p), damping_matrix(p), stiffness_matrix(p), np.array([[0.0, 0.0], [1.0, 1.0]]),
        inputs=["Fc", "F2"], outputs=["z1", "z2"], states=list(AVC_STATES), name="collocated")
    sys = ct.ss(disp.A, disp.B, np.vstack([disp.C, np.eye(4)[[3]]]), np.zeros((3, 2)),
                inputs=["Fc", "F2"], outputs=["z1", "z2", "z2_dot"], states=list(AVC_STATES),
                name="collocated")
    return ct.interconnect([sys, _mount_block(p)], inplist=["Fc", "F2"],
                           outlist=["z1", "z2", "FT"], inputs=["Fc", "F2"],
                           outputs=["z1", "z2", "FT"], name="collocated_plant")


def transmitted_force(p: AVCParameters | str, z1, z2, actuator_reaction=None, z2_dot=None):
    """Force the AVC model exerts on its base, N (time series or phasors).

    Only ``k1`` and ``k3`` touch the base (Figure 4.1; ``k2`` and ``c`` are
    internal), so ``FT = k1 z1 + k3 z2``, plus ``c3 z2'`` with a mount damper
    (``z2_dot`` in m/s, required when ``p.c3 > 0``). ``actuator_reaction``
    adds the LM's reaction ``+F1`` if its stator were fixed to the base.
    """
    p = get_case(p)
    if p.c3 and z2_dot is None:
        reject("transmitted_force", "z2_dot", "the LG velocity (m/s) when the mount has damping "
               f"c3 = {p.c3:g} N s/m > 0", z2_dot)
    ft = p.k1 * np.asarray(z1) + p.k3 * np.asarray(z2)
    if p.c3:
        ft = ft + p.c3 * np.asarray(z2_dot)
    return ft if actuator_reaction is None else ft + np.asarray(actuator_reaction)


@dataclasses.dataclass(frozen=True)
class _HarmonicResponse:
    """Periodic steady state as phasors per harmonic.

    Attributes
    ----------
    orders : ndarray of int, shape (H,)
    omega : float
        Fundamental, rad/s.
    signals : mapping of str to ndarray, shape (H,), complex
        ``"F2"`` (impact force), ``"F1"`` (LM input), ``"Fc"`` (collocated
        force), N; ``"z1"``, ``"z2"``, m; ``"FT"`` (base force), N.
    """

    orders: np.ndarray
    omega: float
    signals: Mapping[str, np.ndarray]

    def _at(self, name: str, order: int = 1) -> complex:
        if name not in self.signals:
            reject("HarmonicResponse", "name", f"one of the signals {tuple(self.signals)}", name,
                   UnknownNameError)
        i = np.flatnonzero(self.orders == order)
        if i.size == 0:
            reject("HarmonicResponse", "order", f"one of the orders {self.orders.tolist()}", order)
        return self.signals[name][i[0]]

    def amplitude(self, name: str, order: int = 1) -> float:
        """``|X_h|`` of one signal at one harmonic order."""
        return float(np.abs(self._at(name, order)))

    def phase_deg(self, name: str, reference: str = "F2", order: int = 1,
                  sign: float = 1.0) -> float:
        """Phase of ``sign * name`` relative to ``reference``, degrees in (-180, 180].

        ``sign=-1`` gives the push of the LM input on the LM (``-F1``, eq. 4.1).
        """
        ratio = sign * self._at(name, order) / self._at(reference, order)
        angle = math.degrees(float(np.angle(ratio)))
        return 180.0 - ((180.0 - round(angle, 9)) % 360.0)   # exactly 180, not -180

    def rms(self, name: str) -> float:
        """RMS over the cycle of the harmonic sum, ``sqrt(sum |X_h|^2 / 2)``."""
        self._at(name, int(self.orders[0]))
        return float(np.sqrt(0.5 * np.sum(np.abs(self.signals[name]) ** 2)))

    def waveform(self, name: str, t) -> np.ndarray:
        """Time series of one signal (the truncated harmonic sum) at ``t``, s."""
        self._at(name, int(self.orders[0]))
        return harmonic_signal(self.signals[name], self.orders, self.omega, t)

    def peak(self, name: str, points_per_cycle: int = 2048) -> float:
        """``max |x(t)|`` over one cycle, on a grid of ``points_per_cycle`` points."""
        t = np.arange(points_per_cycle) * (2.0 * math.pi / self.omega) / points_per_cycle
        return float(np.max(np.abs(self.waveform(name, t))))


@checked(p=CASE_RULE, profile=instance(ImpactProfile), F1=optional(array(dtype=complex, ndim=1)),
         Fc=optional(array(dtype=complex, ndim=1)))
def harmonic_response(p: AVCParameters | str, profile: ImpactProfile, *,
                      F1=None, Fc=None) -> _HarmonicResponse:
    """Steady state under the impact force plus counter-force phasors ``F1``, ``Fc`` (N).

    ``G(j h omega_0) [F1_h, F2_h]`` through :func:`avc_plant`, plus
    ``G_c(j h omega_0) [Fc_h, 0]`` through :func:`collocated_plant`; a
    counter-force omitted is zero.
    """
    p = get_case(p)
    w, F2 = profile.frequencies, profile.phasors()
    F1 = np.zeros_like(F2) if F1 is None else F1
    Fc = np.zeros_like(F2) if Fc is None else Fc
    for name, value in (("F1", F1), ("Fc", Fc)):
        if value.shape != F2.shape:
            reject("harmonic_response", name, f"{F2.size} counter-force phasors (N), one per "
                   f"harmonic order 1..{profile.max_order}", value)
    plant = avc_plant(p)
    H = frequency_response(plant, w)
    j1, j2 = plant.input_index["F1"], plant.input_index["F2"]
    out = {n: H[plant.output_index[n], j1] * F1 + H[plant.output_index[n], j2] * F2
           for n in ("z1", "z2", "FT")}
    if np.any(Fc != 0):
        colloc = collocated_plant(p)
        Hc = frequency_response(colloc, w)
        for n in ("z1", "z2", "FT"):
            out[n] = out[n] + Hc[colloc.output_index[n], colloc.input_index["Fc"]] * Fc
    return _HarmonicResponse(profile.orders, profile.omega, {"F2": F2, "F1": F1, "Fc": Fc, **out})


def closed_loop_harmonic_response(closed_loop: ct.StateSpace,
                                  profile: ImpactProfile) -> _HarmonicResponse:
    """Steady state of a closed loop (input ``F2``; outputs :data:`LOOP_OUTPUTS`) under the impact force."""
    F2 = profile.phasors()
    H = frequency_response(closed_loop, profile.frequencies)
    j = closed_loop.input_index["F2"]
    sig = {n: H[closed_loop.output_index[n], j] * F2 for n in LOOP_OUTPUTS}
    return _HarmonicResponse(profile.orders, profile.omega,
                             {"F2": F2, "Fc": np.zeros_like(F2), **sig})


@checked(p=CASE_RULE, profile=instance(ImpactProfile), target=choice(("z2", "FT")),
         orders=any_of(choice(("all",)), integers(ge=1)), path=choice(("lm", "collocated")))
def cancelling_counter_force(p: AVCParameters | str, profile: ImpactProfile, *,
                             target: str = "z2", orders=(1,), path: str = "lm") -> np.ndarray:
    """Counter-force phasors (N, shape ``(max_order,)``) that null ``target`` at ``orders``.

    ``F_h = -G_{target,F2} / G_{target,u} A_h`` at ``j h omega_0`` for the chosen
    orders (0 elsewhere), ``u`` the LM input ``F1`` (``path="lm"``) or the
    collocated force ``Fc``. For ``z2`` through the LM, Cramer's rule on eq. 4.7
    gives ``F1/F2 = (k1 + k2 - M1 w^2 + j c w) / (k2 + j c w)``; collocated, ``Fc = -F2``.
    """
    p = get_case(p)
    if orders == "all":
        mask = np.ones(profile.max_order, dtype=bool)
    elif max(orders) > profile.max_order:
        reject("cancelling_counter_force", "orders", f"'all' or harmonic orders within the "
               f"profile's 1..{profile.max_order}", orders)
    else:
        mask = np.isin(profile.orders, orders)
    plant, u = (avc_plant(p), "F1") if path == "lm" else (collocated_plant(p), "Fc")
    H = frequency_response(plant, profile.frequencies)
    i = plant.output_index[target]
    ratio = -H[i, plant.input_index["F2"]] / H[i, plant.input_index[u]]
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


def operating_point(p: AVCParameters | str, profile: ImpactProfile) -> dict[str, _HarmonicResponse]:
    """Steady state at the cycle rate for every key of :data:`STRATEGY_LABELS`.

    The thesis's strategy feeds the impact force itself into ``F1`` (``F1(t) =
    F2(t)``: the LM is pushed with ``-F2(t)``, "anti-phase", Table 4.1).
    """
    p = get_case(p)
    F2 = profile.phasors()

    def lm(target, orders):
        return cancelling_counter_force(p, profile, target=target, orders=orders)

    def colloc(orders):
        return cancelling_counter_force(p, profile, orders=orders, path="collocated")

    return {
        "none": harmonic_response(p, profile),
        "thesis": harmonic_response(p, profile, F1=F2),
        "cancel_z2": harmonic_response(p, profile, F1=lm("z2", (1,))),
        "cancel_z2_all": harmonic_response(p, profile, F1=lm("z2", "all")),
        "cancel_ft": harmonic_response(p, profile, F1=lm("FT", (1,))),
        "collocated": harmonic_response(p, profile, Fc=colloc((1,))),
        "collocated_all": harmonic_response(p, profile, Fc=colloc("all")),
    }


@dataclasses.dataclass(frozen=True)
class _PeriodicSimulation:
    """Result of :func:`simulate_periodic`.

    Attributes
    ----------
    t : ndarray
        Sample times from 0, s.
    outputs : mapping of str to ndarray
        Plant outputs and the generated inputs at ``t``.
    samples_per_cycle : int
    periodicity_error : float
        ``max |x_p(T) - x_p(0)|`` of the plant state (m, m/s): zero up to rounding.
    """

    t: np.ndarray
    outputs: Mapping[str, np.ndarray]
    samples_per_cycle: int
    periodicity_error: float


def _exosystem(omega: float, orders: np.ndarray, phasors: Mapping) -> ct.StateSpace:
    """Undamped oscillators generating ``Re(X_h e^{j h omega t})`` for each input."""
    A = scipy.linalg.block_diag(*[np.array([[0.0, -h * omega], [h * omega, 0.0]]) for h in orders])
    C = np.array([np.ravel(np.column_stack([X.real, -X.imag])) for X in phasors.values()])
    return ct.ss(A, np.zeros((A.shape[0], 0)), C, np.zeros((len(C), 0)), outputs=list(phasors),
                 states=[f"{f}{h}" for h in orders for f in ("cos", "sin")], name="exosystem")


_PHASORS = array(dtype=complex, ndim=1)
_NAME = text()


def _input_phasors(value) -> dict:
    if not isinstance(value, Mapping):
        raise ValueError
    return {_NAME.test(k): _PHASORS.test(x) for k, x in value.items()}


_INPUT_PHASORS = Rule("a mapping from a non-empty string to a 1-D array of finite complex numbers",
                      _input_phasors)


@checked(plant=STATE_SPACE_RULE, omega=POSITIVE, orders=integers(ge=1),
         input_phasors=_INPUT_PHASORS,
         samples_per_cycle=integer(ge=4), cycles=integer(ge=1))
def simulate_periodic(plant: ct.StateSpace, omega: float, orders, input_phasors: Mapping,
                      *, samples_per_cycle: int = 64, cycles: int = 2) -> _PeriodicSimulation:
    """Simulate the periodic steady state of a stable ``plant`` under harmonic inputs.

    An exosystem of undamped oscillators (one pair of states per order) generates
    the inputs; interconnected with the plant it is autonomous, ``x' = A x``.
    Its periodic initial state solves ``(I - Phi_pp) x_p(0) = Phi_pe w(0)``,
    ``Phi = exp(A T)`` partitioned into plant and exosystem blocks (shooting over
    one cycle), and ``control.initial_response`` gives the exact response.

    Parameters
    ----------
    plant : control.StateSpace
        Every pole with ``Re < -1e-9 |pole|``; every input named in ``input_phasors``.
    omega : float
        Fundamental, rad/s.
    orders : sequence of int
    input_phasors : mapping of input name to phasors, shape ``(len(orders),)``
    samples_per_cycle, cycles : int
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
    poles = plant.poles()
    # An undamped mode (c = 0) has poles on the imaginary axis up to rounding: "< 0" would pass it.
    if poles.size and np.max(poles.real) >= -1e-9 * max(np.max(np.abs(poles)), 1.0):
        reject(owner, "plant", "an asymptotically stable plant (every pole with Re < -1e-9 |pole|:"
               " an undamped model such as c = 0 has no periodic steady state)",
               float(np.max(poles.real)))
    system = ct.interconnect([plant, _exosystem(omega, orders, phasors)], inplist=[],
                             outlist=list(plant.output_labels) + list(phasors), name="periodic")
    n, T = plant.nstates, 2.0 * math.pi / omega
    Phi = scipy.linalg.expm(system.A * T)
    w0 = np.tile([1.0, 0.0], orders.size)
    xp0 = np.linalg.solve(np.eye(n) - Phi[:n, :n], Phi[:n, n:] @ w0)
    t = np.arange(cycles * samples_per_cycle + 1) * (T / samples_per_cycle)
    response = ct.initial_response(system, t, np.concatenate([xp0, w0]))
    periodicity = float(np.max(np.abs(np.asarray(response.states)[:n, samples_per_cycle] - xp0)))
    y = np.asarray(response.outputs)
    names = list(plant.output_labels) + list(phasors)
    return _PeriodicSimulation(t[:-1], {name: y[i, :-1] for i, name in enumerate(names)},
                               samples_per_cycle, periodicity)


def tracking_residual_db(amplitude_error, phase_error_deg) -> np.ndarray:
    """Residual ``20 log10 |1 - (1 + e) e^{j phi}|`` (dB) of a counter-force delivered as
    ``(1 + e) e^{j phi}`` times the exact one, whatever the plant; broadcast over
    ``e`` (relative) and ``phi`` (degrees)."""
    delivered = (1.0 + np.asarray(amplitude_error)) * np.exp(1j * np.radians(phase_error_deg))
    return -db_ratio(1.0, 1.0 - delivered)
