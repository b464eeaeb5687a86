"""Appendix A checked: the printed modal form of the LG before AVC (eq. A.8-A.12)
against the transfer function, the state space and the modal form built properly.
"""

from __future__ import annotations

import dataclasses
import math

import control as ct
import numpy as np

from lg_avc.assumptions import DAMPING_RATIO
from lg_avc.audit.case_study.grid import matlab_grid
from lg_avc.core.arguments import GRID_RULE
from lg_avc.core.avc import (
    INPUT_SCALINGS,
    before_avc_state_space,
    before_avc_transfer_function,
    force_matrix,
)
from lg_avc.core.frequency import frequency_response
from lg_avc.core.parameters import CASE_RULE, AVCParameters, get_case
from lg_avc.core.validation import NONNEGATIVE, checked, choice, optional
from lg_avc.studies.case_study.appendix_a import before_avc_modal_state_space

__all__ = ["thesis_before_avc_modal_state_space", "AppendixAForm", "appendix_a_checks"]


@checked(p=CASE_RULE, input_scaling=choice(INPUT_SCALINGS))
def thesis_before_avc_modal_state_space(p: AVCParameters | str,
                                        input_scaling: str = "thesis") -> ct.StateSpace:
    """Eq. A.8-A.12 as printed: ``x_p'' = -F_p2``, output ``y_p = x_p``.

    ``F_p2 = phi F2`` with ``phi = 1/sqrt(M2)`` (eq. 4.41). The printed model
    has no stiffness (``k3`` is gone: a rigid-body mode, like eq. 4.42a), a
    flipped sign and an output in principal, not physical, coordinates.
    """
    p = get_case(p)
    gain = force_matrix(p, input_scaling)[1, 1]
    F_p2 = gain / math.sqrt(p.M2)
    return ct.ss([[0.0, 1.0], [0.0, 0.0]], [[0.0], [-F_p2]], [[1.0, 0.0]], [[0.0]],
                 inputs=["F2"], outputs=["y_p"], states=["x_p", "x_p_dot"],
                 name="thesis_eq_a11")


@dataclasses.dataclass(frozen=True)
class AppendixAForm:
    """One form of the LG before AVC (see :func:`appendix_a_checks`).

    Attributes
    ----------
    name : str
    pole : complex
        The pole in the upper half plane (or at the origin), 1/s.
    static_gain : float
        Static displacement per unit input, m (``inf`` with a pole at 0).
    max_relative_difference : float
        Largest ``|H - H_A.3| / |H_A.3|`` on the grid.
    """

    name: str
    pole: complex
    static_gain: float
    max_relative_difference: float


@checked(p=CASE_RULE, omega=optional(GRID_RULE), zeta=NONNEGATIVE)
def appendix_a_checks(p: AVCParameters | str, omega=None, zeta: float = DAMPING_RATIO.value) -> list[AppendixAForm]:
    """Appendix A, computed: the three forms of the LG before AVC compared.

    Rows: the transfer function (eq. A.3), the state space (eq. A.6, A.7),
    the modal form built properly (``zeta = 0`` and ``zeta``) and the printed
    modal form (eq. A.11, A.12): poles, static gain, and the largest relative
    difference of the frequency response from eq. A.3 on ``omega``
    (default :func:`matlab_grid`).
    """
    p = get_case(p)
    omega = matlab_grid().omega if omega is None else np.asarray(omega, dtype=float)
    tf = before_avc_transfer_function(p)
    ref = frequency_response(tf, omega, 0, 0)
    forms = [
        ("eq. A.3 transfer function", tf),
        ("eq. A.6-A.7 state space", before_avc_state_space(p)),
        ("modal, built properly, ζ = 0", before_avc_modal_state_space(p, 0.0)),
        (f"modal, built properly, ζ = {zeta:g}", before_avc_modal_state_space(p, zeta)),
        ("eq. A.11-A.12 as printed", thesis_before_avc_modal_state_space(p)),
    ]
    rows = []
    for name, sys in forms:
        poles = sorted(np.asarray(sys.poles()), key=lambda z: (-z.imag, z.real))
        H = frequency_response(sys, omega, 0, 0)
        static = float(np.real(sys.dcgain())) if np.all(np.abs(poles) > 0) else math.inf
        rows.append(AppendixAForm(name, complex(poles[0]), static,
                                  float(np.max(np.abs(H - ref) / np.abs(ref)))))
    return rows

