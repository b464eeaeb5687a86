"""Frequency grids, frequency responses and dB helpers (section 4.2.5, Ch. VI).

Frequencies are in rad/s throughout (the thesis's Bode plots and Tables 6.1,
6.2 use rad/s). Responses are evaluated directly from the system at
``s = j omega`` in one vectorised call.

Printed precision: significant digits and half a unit of the last printed digit.
"""

from __future__ import annotations

import control as ct
import decimal
import numpy as np

from lg_avc.core.validation import FINITE, FREQUENCIES_RULE, NONNEGATIVE, POSITIVE, ParameterError, SIGNAL_RULE, SYSTEM_RULE, UnknownNameError, anything, array, checked, choice, flag, integer, mapping, reject, text

__all__ = ["MAX_GRID_POINTS", "log_grid", "frequency_response", "magnitude_db", "phase_deg", "lag_phase_deg", "db_ratio", "signal_index", "round_significant", "significant_half_unit", "printed_resolution", "chop"]


#: Most points a frequency grid of :func:`log_grid` may have (160 MB of complex responses
#: per channel; more is a typing error, not a finer plot).
MAX_GRID_POINTS = 10_000_000



@checked(w_min=POSITIVE, w_max=POSITIVE, points_per_decade=integer(ge=1))
def log_grid(w_min: float, w_max: float, points_per_decade: int = 400) -> np.ndarray:
    """Logarithmically spaced frequencies from ``w_min`` to ``w_max`` (rad/s).

    Raises
    ------
    ParameterError
        Unless ``0 < w_min < w_max`` are finite, ``points_per_decade >= 1``
        and the grid has at most :data:`MAX_GRID_POINTS` points.
    """
    if not w_max > w_min:
        reject("log_grid", "w_max", f"a finite real number > w_min = {w_min:g} (rad/s)", w_max)
    n = int(np.ceil(np.log10(w_max / w_min) * points_per_decade)) + 1
    if n > MAX_GRID_POINTS:
        reject("log_grid", "points_per_decade", f"an integer >= 1 giving at most {MAX_GRID_POINTS} "
               f"points over {np.log10(w_max / w_min):.3g} decades", points_per_decade)
    return np.logspace(np.log10(w_min), np.log10(w_max), n)


@checked(
    labels_index=mapping(),
    key=SIGNAL_RULE,
    kind=choice(("output", "input")),
    sys=anything("a python-control system (named in the message)"),
    owner=text(),
)
def signal_index(labels_index: dict, key, kind: str, sys,
                 owner: str = "frequency_response") -> int:
    """Index of the ``kind`` (``"output"`` or ``"input"``) ``key`` of ``sys`` (0 for ``None``).

    Raises
    ------
    ParameterError
        Named ``<owner>.<kind>``: an unknown signal name (also a ``KeyError``)
        or an index out of range.
    """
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


@checked(sys=SYSTEM_RULE, omega=FREQUENCIES_RULE, output=SIGNAL_RULE, input=SIGNAL_RULE)
def frequency_response(sys: ct.LTI, omega, output=None, input=None) -> np.ndarray:
    """Complex frequency response ``G(j omega)``, vectorised over ``omega``.

    A state space is evaluated as ``C (j omega I - A)^-1 B + D`` in one
    batched linear solve, a transfer function by evaluating its numerator
    and denominator polynomials on the whole grid (python-control's
    ``sys(s)`` evaluates one frequency at a time, which is slow on fine
    grids; the values agree to rounding).

    Parameters
    ----------
    sys : control.StateSpace or control.TransferFunction
    omega : array_like
        Frequencies, rad/s.
    output, input : str or int, optional
        Select one channel (by signal name or index). If either is given the
        result is the 1-D response of that channel (the other defaults to
        index 0); otherwise it has shape ``(n_out, n_in, len(omega))``.

    Raises
    ------
    ParameterError
        For an unknown signal name or index.
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    channel = output is not None or input is not None
    if channel:
        i = signal_index(sys.output_index, output, "output", sys)
        j = signal_index(sys.input_index, input, "input", sys)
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
    elif isinstance(sys, ct.TransferFunction):
        s = 1j * omega
        rows = [i] if channel else range(sys.noutputs)
        cols = [j] if channel else range(sys.ninputs)
        H = np.array([[np.polyval(sys.num[r][c], s) / np.polyval(sys.den[r][c], s)
                       for c in cols] for r in rows])
    else:
        H = np.asarray(sys(1j * omega, squeeze=False))
        if channel:
            H = H[[i]][:, [j]]
    return H[0, 0] if channel else H


@checked(H=array(dtype=complex, nonempty=False, finite=False))
def magnitude_db(H: np.ndarray) -> np.ndarray:
    """``20 log10 |H|`` in dB (``-inf`` where ``H == 0``)."""
    with np.errstate(divide="ignore"):
        return 20.0 * np.log10(np.abs(H))


@checked(H=array(dtype=complex, nonempty=False), unwrap=flag())
def phase_deg(H: np.ndarray, unwrap: bool = True) -> np.ndarray:
    """Phase of ``H`` in degrees, unwrapped along the last axis by default."""
    phase = np.angle(H)
    if unwrap:
        phase = np.unwrap(phase, axis=-1)
    return np.degrees(phase)


@checked(H=array(dtype=complex, nonempty=False), upper=FINITE)
def lag_phase_deg(H: np.ndarray, upper: float = 90.0) -> np.ndarray:
    """The phase convention of every Bode figure: continuous, half-turn steps as lags (deg).

    The phase is unwrapped along the last axis, except that a step of exactly
    half a turn between neighbouring points is taken as a lag of 180 deg: at an
    undamped root the response is real and changes sign, so ``+180`` and
    ``-180`` are the same angle, and a damped pole always lags. The whole curve
    is then shifted by whole turns so that it starts in ``(upper - 360, upper]``.
    A curve that stays in that interval (before AVC: 0 and -180) is unchanged by
    the shift; one that goes on lagging (``z12``, ``z21`` after AVC) stays
    continuous instead of wrapping.
    """
    angle = np.angle(np.asarray(H))
    step = np.diff(angle, axis=-1)
    step = (step + np.pi) % (2.0 * np.pi) - np.pi           # in [-pi, pi)
    step = np.where(np.abs(np.abs(step) - np.pi) <= 1e-9, -np.pi, step)
    phase = np.degrees(np.concatenate([angle[..., :1], angle[..., :1] + np.cumsum(step, axis=-1)],
                                      axis=-1))
    first = phase[..., :1]
    return phase - 360.0 * np.ceil((first - upper) / 360.0)


@checked(
    reference=array(dtype=complex, nonempty=False, finite=False),
    value=array(dtype=complex, nonempty=False, finite=False),
    floor=NONNEGATIVE,
)
def db_ratio(reference, value, floor: float = 1e-12):
    """Attenuation ``20 log10(|reference| / |value|)`` in dB (positive = reduction).

    Returns ``inf`` where ``|value| <= floor * |reference|`` (cancellation exact
    to rounding).
    """
    reference, value = np.abs(np.asarray(reference)), np.abs(np.asarray(value))
    exact = value <= floor * reference
    with np.errstate(divide="ignore"):
        out = np.where(exact, np.inf, 20.0 * np.log10(reference / np.where(exact, 1.0, value)))
    return float(out) if out.ndim == 0 else out


def _digits(digits) -> int:
    if isinstance(digits, bool) or int(digits) != digits or digits < 1:
        raise ParameterError(f"digits must be an integer >= 1; got {digits!r}")
    return int(digits)


@checked(x=array(nonempty=False), digits=integer(ge=1, le=17))
def round_significant(x, digits: int = 4):
    """``x`` rounded to ``digits`` significant digits (elementwise; 0 stays 0)."""
    digits = _digits(digits)
    x = np.asarray(x, dtype=float)
    with np.errstate(divide="ignore"):
        exponent = np.where(x == 0, 0, np.floor(np.log10(np.abs(np.where(x == 0, 1, x)))))
    scale = 10.0 ** (digits - 1 - exponent)
    out = np.round(x * scale) / scale
    return float(out) if out.ndim == 0 else out


@checked(x=array(nonempty=False), digits=integer(ge=1, le=17))
def significant_half_unit(x, digits: int = 4):
    """Half a unit in the last of ``digits`` significant digits of ``x``.

    The largest difference from ``x`` that still rounds to ``x`` when
    printed with ``digits`` significant digits: 0.0005 for 2.583 or 6.080,
    0.005 for 10.84 or -33.65, 0.0005 for -1.144 (``digits=4``).
    """
    digits = _digits(digits)
    if np.any(x == 0):
        reject("significant_half_unit", "x", "finite, non-zero values", x)
    out = 0.5 * 10.0 ** (np.floor(np.log10(np.abs(x))) - (digits - 1))
    return float(out) if out.ndim == 0 else out


@checked(value=FINITE)
def printed_resolution(value: float) -> float:
    """Half a unit of the last printed digit of ``value`` (``5.113`` -> ``0.0005``).

    The printed digits are those of ``format(value, "g")`` (six significant
    digits at most, as every printed value of the thesis).
    """
    exponent = decimal.Decimal(format(float(value), "g")).as_tuple().exponent
    return 0.5 * 10.0 ** exponent



@checked(x=array(nonempty=False), tol=POSITIVE)
def chop(x, tol: float = 1e-10):
    """``x`` with every value of magnitude at most ``tol`` replaced by exactly 0.

    As Mathematica's ``Chop``: for a quantity that is zero up to rounding (the
    difference of two computations of one thing), whose digits would otherwise
    change with the CPU's numeric kernels.
    """
    out = np.where(np.abs(np.asarray(x, dtype=float)) <= tol, 0.0, x)
    return float(out) if out.ndim == 0 else out
