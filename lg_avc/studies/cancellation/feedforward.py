"""Feedforward counter-forces at the cycle rate: the one that nulls ``z2`` (or
the transmitted force) through the LM or on the engine block, and the steady
state of every feedforward strategy.
"""

from __future__ import annotations

import numpy as np

from lg_avc.core.frequency import frequency_response
from lg_avc.core.parameters import CASE_RULE, AVCParameters, get_case
from lg_avc.core.validation import (
    ParameterError,
    any_of,
    checked,
    choice,
    instance,
    integers,
    reject,
)
from lg_avc.studies.cancellation.harmonic import (
    HarmonicResponse,
    channel,
    harmonic_response,
)
from lg_avc.studies.cancellation.impact import ImpactProfile
from lg_avc.studies.cancellation.plants import avc_plant, collocated_plant

__all__ = ["cancelling_counter_force", "STRATEGY_LABELS", "operating_point"]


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

