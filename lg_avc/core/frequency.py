"""Frequency grids, frequency responses ``G(j omega)``, dB and phase, printed precision.

Frequencies are in rad/s throughout, as in the thesis's Bode plots and Tables 6.1, 6.2.
"""

from __future__ import annotations

import control as ct
import decimal
import numpy as np

from lg_avc.core.validation import POSITIVE, Rule, SIGNAL_RULE, SYSTEM_RULE, UnknownNameError, array, checked, integer, reject

__all__ = ["log_grid", "frequency_response", "magnitude_db", "phase_deg", "lag_phase_deg", "db_ratio", "round_significant", "significant_half_unit", "printed_resolution", "chop"]

# Most points of a log_grid: more is a typing error, not a finer plot (160 MB per channel).
_MAX_GRID_POINTS = 10_000_000

_NONNEGATIVE_ARRAY = array(ge=0)


def _frequencies(value) -> np.ndarray:
    a = _NONNEGATIVE_ARRAY.test(value)
    if a.ndim > 1:
        raise ValueError
    return np.atleast_1d(a)


#: Frequencies of a response: a number or a 1-D array, rad/s, >= 0.
_FREQUENCIES_RULE = Rule("a frequency or a 1-D array of finite frequencies >= 0 (rad/s)", _frequencies)


@checked(w_min=POSITIVE, w_max=POSITIVE, points_per_decade=integer(ge=1))
def log_grid(w_min: float, w_max: float, points_per_decade: int = 400) -> np.ndarray:
    """Logarithmically spaced frequencies from ``w_min`` to ``w_max``, rad/s (``0 < w_min <
    w_max``, at most 1e7 points)."""
    if not w_max > w_min:
        reject("log_grid", "w_max", f"a finite real number > w_min = {w_min:g} (rad/s)", w_max)
    n = int(np.ceil(np.log10(w_max / w_min) * points_per_decade)) + 1
    if n > _MAX_GRID_POINTS:
        reject("log_grid", "points_per_decade", f"an integer >= 1 giving at most {_MAX_GRID_POINTS} "
               f"points over {np.log10(w_max / w_min):.3g} decades", points_per_decade)
    return np.logspace(np.log10(w_min), np.log10(w_max), n)


def _signal_index(labels_index: dict, key, kind: str, sys, owner: str) -> int:
    """Index of the ``kind`` ("output" or "input") ``key`` of ``sys``; 0 for ``None``."""
    if key is None:
        return 0
    if isinstance(key, str):
        if key not in labels_index:
            reject(owner, kind, f"one of the {kind}s of {sys.name!r}, {tuple(labels_index)} "
                   f"(it has no {kind} {key!r})", key, UnknownNameError)
        return labels_index[key]
    if not 0 <= key < len(labels_index):
        reject(owner, kind, f"a signal name or an index 0..{len(labels_index) - 1}", key)
    return int(key)


@checked(sys=SYSTEM_RULE, omega=_FREQUENCIES_RULE, output=SIGNAL_RULE, input=SIGNAL_RULE)
def frequency_response(sys: ct.LTI, omega, output=None, input=None) -> np.ndarray:
    """Complex frequency response ``G(j omega)``, vectorised over ``omega`` (rad/s).

    ``C (j omega I - A)^-1 B + D`` in one batched solve, or the polynomials of a transfer
    function on the whole grid (python-control's ``sys(s)`` loops over frequencies).

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
    omega : float or array_like
        Frequencies, rad/s.
    output, input : str or int, optional
        One channel (name or index; the other defaults to 0): a 1-D result. Otherwise
        the shape is ``(n_out, n_in, len(omega))``.
    """
    channel = output is not None or input is not None
    if channel:
        i = _signal_index(sys.output_index, output, "output", sys, "frequency_response")
        j = _signal_index(sys.input_index, input, "input", sys, "frequency_response")
    if isinstance(sys, ct.StateSpace):
        A, B, C, D = (np.asarray(m, dtype=float) for m in (sys.A, sys.B, sys.C, sys.D))
        if channel:
            B, C, D = B[:, [j]], C[[i]], D[[i]][:, [j]]
        n = A.shape[0]
        if n == 0:
            H = np.broadcast_to(D[:, :, None], D.shape + omega.shape).astype(complex)
        else:
            X = np.linalg.solve(1j * omega[:, None, None] * np.eye(n) - A,
                                np.broadcast_to(B, (omega.size,) + B.shape))
            H = np.einsum("pn,knm->pmk", C, X) + D[:, :, None]
    else:
        s = 1j * omega
        rows = [i] if channel else range(sys.noutputs)
        cols = [j] if channel else range(sys.ninputs)
        H = np.array([[np.polyval(sys.num[r][c], s) / np.polyval(sys.den[r][c], s)
                       for c in cols] for r in rows])
    return H[0, 0] if channel else H


def magnitude_db(H) -> np.ndarray:
    """``20 log10 |H|``, dB (``-inf`` where ``H == 0``)."""
    with np.errstate(divide="ignore"):
        return 20.0 * np.log10(np.abs(H))


def phase_deg(H, unwrap: bool = True) -> np.ndarray:
    """Phase of ``H``, deg, unwrapped along the last axis by default."""
    phase = np.angle(H)
    if unwrap:
        phase = np.unwrap(phase, axis=-1)
    return np.degrees(phase)


def lag_phase_deg(H, upper: float = 90.0) -> np.ndarray:
    """The phase of every Bode figure, deg: continuous, a half-turn step (an undamped root, where
    the response changes sign) taken as a lag, shifted by whole turns to start in
    ``(upper - 360, upper]``."""
    angle = np.angle(np.asarray(H))
    step = np.diff(angle, axis=-1)
    step = (step + np.pi) % (2.0 * np.pi) - np.pi           # in [-pi, pi)
    step = np.where(np.abs(np.abs(step) - np.pi) <= 1e-9, -np.pi, step)
    phase = np.degrees(np.concatenate([angle[..., :1], angle[..., :1] + np.cumsum(step, axis=-1)],
                                      axis=-1))
    return phase - 360.0 * np.ceil((phase[..., :1] - upper) / 360.0)


def db_ratio(reference, value, floor: float = 1e-12):
    """Attenuation ``20 log10(|reference| / |value|)``, dB (positive: a reduction); ``inf``
    where ``|value| <= floor |reference|`` (cancellation exact to rounding)."""
    reference, value = np.abs(np.asarray(reference)), np.abs(np.asarray(value))
    exact = value <= floor * reference
    with np.errstate(divide="ignore"):
        out = np.where(exact, np.inf, 20.0 * np.log10(reference / np.where(exact, 1.0, value)))
    return float(out) if out.ndim == 0 else out


def round_significant(x, digits: int = 4):
    """``x`` rounded to ``digits`` significant digits, elementwise (0 stays 0)."""
    x = np.asarray(x, dtype=float)
    with np.errstate(divide="ignore"):
        exponent = np.where(x == 0, 0, np.floor(np.log10(np.abs(np.where(x == 0, 1, x)))))
    scale = 10.0 ** (digits - 1 - exponent)
    out = np.round(x * scale) / scale
    return float(out) if out.ndim == 0 else out


def significant_half_unit(x, digits: int = 4):
    """Half a unit in the last of ``digits`` significant digits of ``x`` (non-zero): the largest
    difference that still rounds to ``x``, 0.0005 for 2.583, 0.005 for 10.84."""
    x = np.asarray(x, dtype=float)
    if np.any(x == 0):
        reject("significant_half_unit", "x", "finite, non-zero values", x)
    out = 0.5 * 10.0 ** (np.floor(np.log10(np.abs(x))) - (digits - 1))
    return float(out) if out.ndim == 0 else out


def printed_resolution(value: float) -> float:
    """Half a unit of the last digit of ``format(value, "g")`` (``5.113`` -> ``0.0005``)."""
    exponent = decimal.Decimal(format(float(value), "g")).as_tuple().exponent
    return 0.5 * 10.0 ** exponent


def chop(x, tol: float = 1e-10):
    """``x`` with every value of magnitude ``<= tol`` set to exactly 0 (Mathematica's ``Chop``):
    a quantity zero up to rounding, whose digits would change with the CPU."""
    out = np.where(np.abs(np.asarray(x, dtype=float)) <= tol, 0.0, x)
    return float(out) if out.ndim == 0 else out
