"""The three driven forces as one system on three time scales: the products
Table 4.1's rule keeps equal, and the LG response on the normalised frequency
``omega T`` (at given points, or on a resolving grid with its exact peaks).
"""

from __future__ import annotations

import numpy as np

from lg_avc.core.arguments import FREQUENCIES_RULE
from lg_avc.core.avc import avc_state_space
from lg_avc.core.frequency import frequency_response
from lg_avc.core.parameters import OPERATING_CASE_RULE, AVCParameters, get_case
from lg_avc.core.resolved import ResolvedResponse, resolved_response
from lg_avc.core.validation import POSITIVE, ParameterError, checked, reject

__all__ = ["scaling_invariants", "time_scaled_response", "resolved_time_scaled_response"]


@checked(case=OPERATING_CASE_RULE)
def scaling_invariants(case: AVCParameters | str) -> dict[str, float]:
    """Products that the Table 4.1 parameter rule keeps (nearly) equal across cases.

    ``k T^2`` (N s^2/m = kg), ``c T`` (kg) and ``F T^2`` (N s^2) with ``T`` the
    cycle time. If the masses and the first two agree, the cases are one
    dynamical system on the time scale ``T``: every frequency scales as
    ``1/T`` and every displacement per unit input as ``F T^2``.
    """
    p = get_case(case)
    if p.cycle_time is None:
        raise ParameterError("scaling_invariants needs AVCParameters.cycle_time > 0 s")
    T = p.cycle_time
    return {"k1 T^2": p.k1 * T**2, "k2 T^2": p.k2 * T**2, "k3 T^2": p.k3 * T**2,
            "c T": p.c * T, "F2 T^2": p.F2 * T**2}


@checked(case=OPERATING_CASE_RULE, nu=FREQUENCIES_RULE)
def time_scaled_response(case: AVCParameters | str, nu) -> np.ndarray:
    """``|z22(j nu / T)| / (F2 T^2)`` (1/kg) against the normalised frequency ``nu = omega T``.

    Collapses the three driven forces onto (almost) one curve; see
    :func:`scaling_invariants`.
    """
    p = get_case(case)
    if p.cycle_time is None:
        raise ParameterError("time_scaled_response needs AVCParameters.cycle_time > 0 s")
    nu = np.asarray(nu, dtype=float)
    H = frequency_response(avc_state_space(p), nu / p.cycle_time, "z2", "F2")
    return np.abs(H) / (p.F2 * p.cycle_time**2)



@checked(case=OPERATING_CASE_RULE, nu_min=POSITIVE, nu_max=POSITIVE)
def resolved_time_scaled_response(case: AVCParameters | str, nu_min: float,
                                  nu_max: float) -> ResolvedResponse:
    """:func:`time_scaled_response` on a resolving grid from ``nu_min`` to ``nu_max``.

    The frequency of the result is ``nu = omega T`` (rad, unit "1") and its
    response ``z22 / (F2 T^2)`` (1/kg), with the exact peaks and dips.
    """
    if not nu_max > nu_min:
        reject("resolved_time_scaled_response", "nu_max", f"a finite real number > nu_min = "
               f"{nu_min:g}", nu_max)
    p = case
    T = p.cycle_time
    r = resolved_response(avc_state_space(p), nu_min / T, nu_max / T, "z2", "F2")
    return r.scaled(T, 1.0 / (p.F2 * T**2), "1")
