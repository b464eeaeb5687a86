"""Frequency grids, frequency responses and dB helpers (section 4.2.5, Ch. VI).

Frequencies are in rad/s throughout (the thesis's Bode plots and Tables 6.1,
6.2 use rad/s). Responses are evaluated directly from the system at
``s = j omega`` in one vectorised call.
"""

from __future__ import annotations

import numpy as np
import control as ct

from .parameters import ParameterError

__all__ = [
    "log_grid",
    "frequency_response",
    "magnitude_db",
    "phase_deg",
]


def log_grid(w_min: float, w_max: float, points_per_decade: int = 400) -> np.ndarray:
    """Logarithmically spaced frequencies from ``w_min`` to ``w_max`` (rad/s).

    Raises
    ------
    ParameterError
        Unless ``0 < w_min < w_max`` are finite and ``points_per_decade >= 1``.
    """
    if not (np.isfinite(w_min) and np.isfinite(w_max) and 0 < w_min < w_max):
        raise ParameterError(
            f"log_grid needs finite 0 < w_min < w_max (rad/s); got {w_min!r}, {w_max!r}"
        )
    if int(points_per_decade) != points_per_decade or points_per_decade < 1:
        raise ParameterError(f"points_per_decade must be an integer >= 1; got {points_per_decade!r}")
    n = int(np.ceil(np.log10(w_max / w_min) * points_per_decade)) + 1
    return np.logspace(np.log10(w_min), np.log10(w_max), n)


def frequency_response(sys: ct.LTI, omega: np.ndarray, output=None, input=None) -> np.ndarray:
    """Complex frequency response ``G(j omega)``.

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
    omega : array_like
        Frequencies, rad/s.
    output, input : str or int, optional
        Select one channel (by signal name or index). If both are given the
        result is 1-D; otherwise it has shape ``(n_out, n_in, len(omega))``.
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    H = np.asarray(sys(1j * omega, squeeze=False))
    if output is None and input is None:
        return H
    i = sys.output_index[output] if isinstance(output, str) else (output or 0)
    j = sys.input_index[input] if isinstance(input, str) else (input or 0)
    return H[i, j]


def magnitude_db(H: np.ndarray) -> np.ndarray:
    """``20 log10 |H|`` in dB (``-inf`` where ``H == 0``)."""
    with np.errstate(divide="ignore"):
        return 20.0 * np.log10(np.abs(H))


def phase_deg(H: np.ndarray, unwrap: bool = True) -> np.ndarray:
    """Phase of ``H`` in degrees, unwrapped along the last axis by default."""
    phase = np.angle(H)
    if unwrap:
        phase = np.unwrap(phase, axis=-1)
    return np.degrees(phase)
