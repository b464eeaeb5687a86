"""The two-mass quarter car common to the three models of Chapter V: mass,
damping and stiffness matrices in absolute coordinates, the change to the
deflection coordinates the papers use, body-bounce and wheel-hop modes, and a
static gain block for closing loops.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import control as ct
import numpy as np

from lg_avc.core.arguments import STATE_SPACE_RULE
from lg_avc.core.mechanics import mechanical_state_space
from lg_avc.core.validation import (
    NONNEGATIVE,
    POSITIVE,
    ParameterError,
    Rule,
    anything,
    array,
    checked,
    choice,
    instance,
    sequence,
    text,
)

__all__ = ["BodyWheelModes", "body_wheel_modes", "check_type", "absolute_model",
    "relative_coordinates", "gain_block"]


@checked(value=anything('any value (checked against cls)'), cls=instance((type, tuple), 'a class'))
def check_type(value, cls) -> None:
    if not isinstance(value, cls):
        raise ParameterError(f"expected {cls.__name__}; got {value!r} of type "
                             f"{type(value).__name__}")


def _two_mass_matrices(ms, mu, ks, cs, kt, ct_):
    """``M``, ``C``, ``K`` of a quarter car in ``q = (zs, zu)`` (eq. 5.1-5.2)."""
    M = np.diag([ms, mu])
    C = np.array([[cs, -cs], [-cs, cs + ct_]])
    K = np.array([[ks, -ks], [-ks, ks + kt]])
    return M, C, K


@checked(
    ms=POSITIVE,
    mu=POSITIVE,
    ks=POSITIVE,
    cs=NONNEGATIVE,
    kt=POSITIVE,
    ct_=NONNEGATIVE,
    force_sign=choice((1.0, -1.0)),
    name=text(),
)
def absolute_model(ms, mu, ks, cs, kt, ct_, force_sign: float, name: str) -> ct.StateSpace:
    """Quarter car in absolute coordinates from ``M q'' + C q' + K q = Bf u``.

    Inputs ``(zr, zr_dot, f)``: the road acts on the unsprung mass through
    the tyre spring (``kt zr``) and the tyre damper (``ct zr'``); the force
    ``f`` acts ``force_sign * f`` on the sprung mass and the opposite on the
    unsprung mass. States ``(zs, zs', zu, zu')``.
    """
    M, C, K = _two_mass_matrices(ms, mu, ks, cs, kt, ct_)
    Bf = np.array([[0.0, 0.0, force_sign], [kt, ct_, -force_sign]])
    return mechanical_state_space(
        M, C, K, Bf, inputs=["zr", "zr_dot", "f"], outputs=["zs", "zu"],
        states=["zs", "zs_dot", "zu", "zu_dot"], name=name)


# Rows of the relative coordinates in terms of (zs, zs', zu, zu'), and the
# coefficient of zr in each: travel = zs - zu, tyre = zu - zr.
_REL_ROWS = {
    "travel": (np.array([1.0, 0.0, -1.0, 0.0]), 0.0),
    "zs_dot": (np.array([0.0, 1.0, 0.0, 0.0]), 0.0),
    "tyre_defl": (np.array([0.0, 0.0, 1.0, 0.0]), -1.0),
    "zu_dot": (np.array([0.0, 0.0, 0.0, 1.0]), 0.0),
}


@checked(sys=STATE_SPACE_RULE, order=sequence(choice(tuple(_REL_ROWS)), unique=True))
def relative_coordinates(sys: ct.StateSpace, order: Sequence[str]):
    """Rewrite an absolute model in deflection coordinates ``x = T xi + e zr``.

    Returns ``A``, the column of the road velocity ``zr'`` and the column of
    the force, for the states named in ``order``. Because only relative
    positions enter the forces, the coefficient of the road displacement
    ``zr`` must vanish; that is checked (translation invariance).
    """
    T = np.array([_REL_ROWS[n][0] for n in order])
    e = np.array([_REL_ROWS[n][1] for n in order])
    Tinv = np.linalg.inv(T)
    A = T @ sys.A @ Tinv
    B = sys.B
    # xi = Tinv (x - e zr)  =>  x' = A x + (T B_zr - A e) zr + (T B_v + e) zr' + T B_f f
    zr_col = T @ B[:, 0] - A @ e
    scale = np.max(np.abs(A)) + np.max(np.abs(B))
    if np.max(np.abs(zr_col)) > 1e-12 * scale:  # pragma: no cover - a derivation bug
        raise RuntimeError("road displacement does not cancel in deflection coordinates")
    return A, T @ B[:, 1] + e, T @ B[:, 2]


@dataclasses.dataclass(frozen=True)
class BodyWheelModes:
    """Undamped natural frequencies of a quarter car (``K phi = w^2 M phi``).

    Attributes
    ----------
    body, wheel : float
        Body-bounce and wheel-hop natural frequencies, rad/s.
    body_shape, wheel_shape : ndarray, shape (2,)
        Mode shapes ``(zs, zu)``, scaled so the larger entry is 1.
    """

    body: float
    wheel: float
    body_shape: np.ndarray
    wheel_shape: np.ndarray

    @property
    def body_hz(self) -> float:
        """Body-bounce frequency, Hz."""
        return self.body / (2.0 * math.pi)

    @property
    def wheel_hz(self) -> float:
        """Wheel-hop frequency, Hz."""
        return self.wheel / (2.0 * math.pi)


_SUSPENSION = Rule("a quarter-car parameter table (Table 5.1, 5.2 or 5.3: ms, mu, ks, kt)",
                   lambda p: p if all(isinstance(getattr(p, n, None), float)
                                      for n in ("ms", "mu", "ks", "kt")) else _refuse())


def _refuse():
    raise TypeError


@checked(p=_SUSPENSION)
def body_wheel_modes(p) -> BodyWheelModes:
    """Body-bounce and wheel-hop frequencies of any of the three tables.

    For a car one expects about 1 Hz (body) and about 10 Hz (wheel hop).
    """
    M, _, K = _two_mass_matrices(p.ms, p.mu, p.ks, 0.0, p.kt, 0.0)
    w2, shapes = np.linalg.eig(np.linalg.solve(M, K))
    order = np.argsort(w2.real)
    w = np.sqrt(w2.real[order])
    shapes = shapes.real[:, order]
    shapes = shapes / shapes[np.argmax(np.abs(shapes), axis=0), [0, 1]]
    return BodyWheelModes(float(w[0]), float(w[1]), shapes[:, 0], shapes[:, 1])


@checked(D=array(), inputs=sequence(text()), outputs=sequence(text()), name=text())
def gain_block(D, inputs, outputs, name) -> ct.StateSpace:
    """A static gain ``y = D u`` as a state-space block for interconnection."""
    D = np.atleast_2d(np.asarray(D, dtype=float))
    return ct.ss(np.zeros((0, 0)), np.zeros((0, D.shape[1])), np.zeros((D.shape[0], 0)), D,
                 inputs=list(inputs), outputs=list(outputs), name=name)

