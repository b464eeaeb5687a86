"""The objective measured: the LG motion ``z2`` and the force transmitted to the
base ``FT``, per newton of impact force, over frequency and at the harmonics
of the cycle rate, for the engine before AVC, after AVC and under every
strategy of notebook 07.

Before AVC (Appendix A, eq. A.1) the LG sits on its mount alone and the force
transmissibility is ``FT/F2 = (k3 + j w c3) / (k3 + j w c3 - M2 w^2)``; far
above the mount frequency it falls as ``(omega_m / omega)^2``. After AVC the
base also carries ``k1 z1`` (:func:`lg_avc.studies.cancellation.transmitted_force`).
"""

from __future__ import annotations

import numpy as np

from lg_avc.core.arguments import DECIBELS_RULE, STATE_SPACE_RULE
from lg_avc.core.frequency import frequency_response
from lg_avc.core.parameters import OPERATING_CASE_RULE, AVCParameters
from lg_avc.core.resolved import resolving_grid
from lg_avc.core.validation import (
    NONNEGATIVE,
    POSITIVE,
    Rule,
    UnknownNameError,
    array,
    checked,
    instance,
    integer,
    integers,
    reject,
    sequence,
    text,
)
from lg_avc.studies.cancellation.harmonic import HarmonicResponse
from lg_avc.studies.cancellation.plants import avc_plant
from lg_avc.studies.design.absorber import absorber_response, mount_alone_response, tuned_absorber

__all__ = ["resolved_grid", "open_loop_transfer", "closed_loop_transfer", "harmonic_ratio",
           "improves"]


@checked(w_min=POSITIVE, w_max=POSITIVE, points_per_decade=integer(ge=1),
         systems=sequence(STATE_SPACE_RULE, nonempty=False), extra=array(ge=0, nonempty=False))
def resolved_grid(w_min: float, w_max: float, points_per_decade: int, systems=(),
                  extra=()) -> np.ndarray:
    """The resolving grid of ``systems`` over ``[w_min, w_max]`` (rad/s), with ``extra``.

    The roots are the poles of each system and the transmission zeros of each of
    its SISO channels; the grid around them is :func:`lg_avc.core.resolved.resolving_grid`'s
    (the grid of every Bode figure, :data:`lg_avc.assumptions.RESOLVED_GRID`) on a base of
    ``points_per_decade``. The frequencies ``extra`` (rad/s, for example the harmonics
    of the cycle rate) are added as they are.
    """
    if not w_max > w_min:
        reject("resolved_grid", "w_max", f"a finite real number > w_min = {w_min:g} (rad/s)", w_max)
    roots = [np.zeros(0, dtype=complex)]
    for sys in systems:
        roots.append(sys.poles())
        for i in range(sys.noutputs):
            for j in range(sys.ninputs):
                zeros = np.asarray(sys[i, j].zeros() if sys.nstates else [], dtype=complex)
                roots.append(zeros[np.isfinite(zeros)])
    w = resolving_grid(np.concatenate(roots), w_min, w_max, points_per_decade)
    extra = np.asarray(extra, dtype=float).ravel()
    return np.unique(np.concatenate([w, extra[(extra >= w_min) & (extra <= w_max)]]))


@checked(p=OPERATING_CASE_RULE, omega=array(ge=0))
def open_loop_transfer(p: AVCParameters | str, omega) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """``(z2/F2, FT/F2)`` over ``omega`` (m/N, 1) for the passive and fixed configurations.

    Keys: ``"mount_alone"`` (before AVC, Appendix A), ``"none"`` (Table 4.1's LM
    branch, no counter-force: "after AVC" in the thesis's sense), ``"thesis"``
    (the impact force fed to the LM input, ``F1 = F2``) and ``"absorber"`` (the
    LM branch retuned as an absorber at the cycle rate, ``k1 = 0``,
    :func:`lg_avc.studies.design.tuned_absorber`).
    """
    w = omega
    plant = avc_plant(p)
    H = frequency_response(plant, w)
    i2, iF = plant.output_index["z2"], plant.output_index["FT"]
    j1, j2 = plant.input_index["F1"], plant.input_index["F2"]
    out = {"mount_alone": mount_alone_response(p, w),
           "none": (H[i2, j2], H[iF, j2]),
           "thesis": (H[i2, j2] + H[i2, j1], H[iF, j2] + H[iF, j1])}
    r = absorber_response(p, tuned_absorber(p), w)
    out["absorber"] = (r.z2, r.FT)
    return out


def _design(value):
    if not callable(getattr(value, "closed_loop", None)):
        raise TypeError
    return value


#: A feedback design of the AVC plant (LQR, H-infinity): it has ``closed_loop()``.
_DESIGN = Rule("a feedback design with a closed_loop() (input F2; outputs z2, FT)", _design)


@checked(design=_DESIGN, omega=array(ge=0))
def closed_loop_transfer(design, omega) -> tuple[np.ndarray, np.ndarray]:
    """``(z2/F2, FT/F2)`` of a feedback design's closed loop (``design.closed_loop()``)."""
    cl = design.closed_loop()
    H = frequency_response(cl, omega)
    j = cl.input_index["F2"]
    return H[cl.output_index["z2"], j], H[cl.output_index["FT"], j]


@checked(response=instance(HarmonicResponse), name=text(), orders=integers(ge=1))
def harmonic_ratio(response: HarmonicResponse, name: str, orders=(1, 3, 5)) -> np.ndarray:
    """``X_h / F2_h`` at the given harmonic orders of a steady state (``name``: ``z2`` or ``FT``)."""
    if name not in response.signals:
        reject("harmonic_ratio", "name", f"one of the signals {tuple(response.signals)}", name,
               UnknownNameError)
    missing = [h for h in orders if h not in response.orders]
    if missing:
        reject("harmonic_ratio", "orders", f"orders of the steady state {response.orders.tolist()}",
               orders)
    idx = [int(np.flatnonzero(response.orders == h)[0]) for h in orders]
    return np.asarray(response.signals[name])[idx] / np.asarray(response.signals["F2"])[idx]


@checked(z2_reduction_db=DECIBELS_RULE, ft_reduction_db=DECIBELS_RULE, tolerance_db=NONNEGATIVE)
def improves(z2_reduction_db: float, ft_reduction_db: float, tolerance_db: float = 1.0) -> str:
    """Which target a strategy improves by more than ``tolerance_db``: ``"z2 and FT"``,
    ``"z2 only"``, ``"FT only"`` or ``"neither"`` (a reduction below ``-tolerance_db``
    makes a target worse, said as ``"... (FT worse)"``)."""
    z, f = z2_reduction_db > tolerance_db, ft_reduction_db > tolerance_db
    words = {(True, True): "z2 and FT", (True, False): "z2 only", (False, True): "FT only",
             (False, False): "neither"}[(z, f)]
    worse = [name for name, v in (("z2", z2_reduction_db), ("FT", ft_reduction_db))
             if v < -tolerance_db]
    return words + (f" ({' and '.join(worse)} worse)" if worse else "")
