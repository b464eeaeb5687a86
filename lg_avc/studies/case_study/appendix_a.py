"""Appendix A: the LG before AVC in modal form, built the way section 4.4 builds it.
"""

from __future__ import annotations

import math

import control as ct

from lg_avc.core.avc import INPUT_SCALINGS, force_matrix
from lg_avc.core.parameters import CASE_RULE, AVCParameters, get_case
from lg_avc.core.validation import NONNEGATIVE, ParameterError, checked, choice

__all__ = ["before_avc_modal_state_space"]


@checked(p=CASE_RULE, zeta=NONNEGATIVE, input_scaling=choice(INPUT_SCALINGS))
def before_avc_modal_state_space(p: AVCParameters | str, zeta: float = 0.0,
                                 input_scaling: str = "thesis") -> ct.StateSpace:
    """Modal state space of eq. A.1, built the way section 4.4 builds it.

    One mode: mass-normalised shape ``phi = 1/sqrt(M2)`` (``phi M2 phi = 1``,
    eq. 4.30), ``omega^2 = phi k3 phi = k3/M2`` (eq. 4.31), modal force
    ``F_p = phi F2`` (eq. 4.41), ``x_p'' + 2 zeta omega x_p' + omega^2 x_p = F_p u``
    and the physical output ``z2 = phi x_p``. With ``zeta = 0`` it is eq. A.3
    exactly; ``zeta`` is an assumed modal damping ratio like the 2 % of
    section 4.4.6 (the LG alone has no damper: ``c`` acts between LM and LG).

    Parameters
    ----------
    p : AVCParameters or str
    zeta : float
        Modal damping ratio, >= 0.
    input_scaling : {"thesis", "newton"}
    """
    p = get_case(p)
    if isinstance(zeta, bool) or not isinstance(zeta, (int, float)) or not math.isfinite(zeta) \
            or zeta < 0:
        raise ParameterError(f"zeta must be a finite real number >= 0; got {zeta!r}")
    gain = force_matrix(p, input_scaling)[1, 1]
    phi = 1.0 / math.sqrt(p.M2)
    w = math.sqrt(phi * p.k3 * phi)
    return ct.ss([[0.0, 1.0], [-w**2, -2.0 * zeta * w]], [[0.0], [phi * gain]], [[phi, 0.0]],
                 [[0.0]], inputs=["F2"], outputs=["z2"], states=["x_p", "x_p_dot"],
                 name="before_avc_modal")
