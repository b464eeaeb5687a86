"""The three quarter-car models of Chapter V derived with sympy, and the
matrices as the thesis prints them (transcribed, the only typed algebra).

:func:`derived_matrices` solves Newton's second law for each model of
sections 5.1-5.3 and writes the state equations in the thesis's state
ordering; :func:`printed_matrices` holds eq. 5.7-5.23 as printed;
:func:`numeric_matrix` evaluates either at a parameter table and
:func:`printed_state_space` builds the model as printed, to show what an
erratum changes.
"""

from __future__ import annotations

import functools

import control as ct
import numpy as np
import sympy as sp

from lg_avc.core.validation import ParameterError, anything, checked, choice, reject
from lg_avc.studies.quarter_car.model_44 import STATES_44
from lg_avc.studies.quarter_car.model_45 import STATES_45
from lg_avc.studies.quarter_car.parameters import TABLE_5_1, TABLE_5_2

__all__ = ["derived_matrices", "printed_matrices", "numeric_matrix", "printed_state_space"]


def _sym():
    names = "m_s m_u k_s k_t b_s b_t c_st c_s c_t"
    syms = dict(zip(names.split(), sp.symbols(names, positive=True)))
    syms.update(zip(("v", "v1", "v2"), sp.symbols("v v_1 v_2", nonnegative=True)))
    syms.update(zip(("x1", "x2", "x3", "x4"), sp.symbols("x_1:5", real=True)))
    return sp, syms


def _state_equations(sp, eoms, accelerations, subs, rates):
    """Solve the EOM for the accelerations and write the state derivatives.

    Parameters
    ----------
    eoms : list of sympy expressions, each ``= 0`` (Newton's second law)
    accelerations : the acceleration symbols to solve for
    subs : dict
        Absolute positions and velocities in terms of the states and inputs.
    rates : list
        The state derivatives in absolute terms (accelerations, velocity
        differences).

    Returns
    -------
    xdot : sp.Matrix
        The state derivatives in the states and inputs (linear).
    accel : dict
        The solved accelerations, in absolute terms.
    """
    accel = sp.solve(eoms, accelerations, dict=True)[0]
    xdot = sp.Matrix([sp.expand(sp.sympify(r).subs(accel).subs(subs)) for r in rates])
    return xdot, accel


def _derive_44(kind: str) -> dict:
    sp, s = _sym()
    zs, zu, zr, vs, vu, vr, a_s, a_u, f1, f2 = sp.symbols(
        "z_s z_u z_r zdot_s zdot_u zdot_r zddot_s zddot_u f_1 f_2", real=True)
    ms, mu, ks, kt, bs, bt = (s[n] for n in ("m_s", "m_u", "k_s", "k_t", "b_s", "b_t"))
    x1, x2, x3, x4 = (s[n] for n in ("x1", "x2", "x3", "x4"))
    force = f1 + f2                                 # control forces up on m_s, down on m_u
    eoms = [ms * a_s + bs * (vs - vu) + ks * (zs - zu) - force,                        # (5.1)
            mu * a_u + bt * (vu - vr) + kt * (zu - zr) - bs * (vs - vu) - ks * (zs - zu)
            + force]                                                                 # (5.2)
    subs = {zs: x1 + x3 + zr, zu: x3 + zr, vs: x2, vu: x4}
    rates = [vs - vu, a_s, vu - vr, a_u]            # (5.3)-(5.6) differentiated
    xdot, _ = _state_equations(sp, eoms, [a_s, a_u], subs, rates)
    if xdot.has(zr):  # pragma: no cover - a derivation bug
        raise RuntimeError("road displacement did not cancel")
    X = sp.Matrix([x1, x2, x3, x4])
    out = {"A0": xdot.subs({f1: 0, f2: 0, vr: 0}).jacobian(X),
           "L": xdot.jacobian([vr])}
    if kind == "semi-active":
        out["B"] = xdot.jacobian([f1])
        closed = xdot.subs({f1: -s["v"] * (x2 - x4), f2: 0})                         # (5.8)
        out["Phi"] = closed.jacobian([s["v"]])
    elif kind == "smart":
        out["B"] = xdot.jacobian([f1, f2])
    return out


def _derive_45() -> dict:
    sp, s = _sym()
    Zs, Zu, Zt, Vs, Vu, As, Au, Fu = sp.symbols(
        "Z_s Z_u Z_t Zdot_s Zdot_u Zddot_s Zddot_u F_u", real=True)
    ms, mu, ks, kt, cst = (s[n] for n in ("m_s", "m_u", "k_s", "k_t", "c_st"))
    Fsc = ks * (Zs - Zu) + cst * (Vs - Vu)                                            # (5.14)
    Ft = kt * (Zu - Zt)                                                               # (5.13)
    eoms = [ms * As + Fsc + Fu,                                                       # (5.15)
            mu * Au - Fsc - Fu + Ft]                                                  # (5.16)
    # states (Zs', Zs, Zu', Zu) = (x1, x2, x3, x4), the ordering of the printed A
    subs = dict(zip([Vs, Zs, Vu, Zu], [s["x1"], s["x2"], s["x3"], s["x4"]]))
    xdot, _ = _state_equations(sp, eoms, [As, Au], subs, [As, Vs, Au, Vu])
    X = sp.Matrix([s["x1"], s["x2"], s["x3"], s["x4"]])
    return {"A": xdot.jacobian(X), "B1": xdot.jacobian([Fu]), "B2": xdot.jacobian([Zt])}


def _derive_46() -> dict:
    sp, s = _sym()
    z1, z2, w, v1, v2, wd, a1, a2, u = sp.symbols(
        "x_s x_u w xdot_s xdot_u wdot xddot_s xddot_u u", real=True)
    ms, mu, ks, kt, cs, ct_ = (s[n] for n in ("m_s", "m_u", "k_s", "k_t", "c_s", "c_t"))
    x1, x2, x3, x4 = (s[n] for n in ("x1", "x2", "x3", "x4"))
    eoms = [ms * a1 + ks * (z1 - z2) + cs * (v1 - v2) + u,                            # (5.18)
            mu * a2 - ks * (z1 - z2) - cs * (v1 - v2) - u + kt * (z2 - w)
            + ct_ * (v2 - wd)]                                                        # (5.19)
    subs = {z1: x1 + x2 + w, z2: x2 + w, v1: x3, v2: x4}
    rates = [v1 - v2, v2 - wd, a1, a2]
    xdot, sol = _state_equations(sp, eoms, [a1, a2], subs, rates)
    if xdot.has(w):  # pragma: no cover - a derivation bug
        raise RuntimeError("road displacement did not cancel")
    X = sp.Matrix([x1, x2, x3, x4])
    y = sp.Matrix([sp.expand(sol[a1].subs(subs)), x1])                               # (5.22)
    return {"A": xdot.jacobian(X), "B1": xdot.jacobian([wd]), "B2": xdot.jacobian([u]),
            "C": y.jacobian(X), "D": y.jacobian([u])}


_MODELS = ("[44] passive", "[44] semi-active", "[44] smart", "[45]", "[46]")


@checked(model=choice(_MODELS))
def derived_matrices(model: str) -> dict:
    """State-space matrices derived with sympy from the equations of motion.

    The derivation runs once per model (memoised; the matrices are immutable).

    Parameters
    ----------
    model : {"[44] passive", "[44] semi-active", "[44] smart", "[45]", "[46]"}

    Returns
    -------
    dict of str to sp.Matrix
        Named as the thesis names them (``A0``, ``L``, ``B``, ``Phi``; ``A``,
        ``B1``, ``B2``, ``C``, ``D``), in the thesis's state ordering.
    """
    if model not in _MODELS:
        raise ParameterError(f"model must be one of {_MODELS}; got {model!r}")
    return dict(_derived_cached(model))


@functools.lru_cache(maxsize=None)
def _derived_cached(model: str) -> tuple:
    if model.startswith("[44]"):
        out = _derive_44(model.split()[1])
    else:
        out = _derive_45() if model == "[45]" else _derive_46()
    return tuple((k, sp.ImmutableMatrix(v)) for k, v in out.items())


@checked(model=choice(_MODELS))
def printed_matrices(model: str) -> dict:
    """The matrices as printed in Chapter V, transcribed (the only typed part)."""
    if model not in _MODELS:
        raise ParameterError(f"model must be one of {_MODELS}; got {model!r}")
    sp, s = _sym()
    M = sp.Matrix
    x2, x4 = s["x2"], s["x4"]
    if model.startswith("[44]"):
        ms, mu, ks, kt, bs, bt = (s[n] for n in ("m_s", "m_u", "k_s", "k_t", "b_s", "b_t"))
        A0 = M([[0, 1, 0, -1], [-ks / ms, -bs / ms, 0, bs / ms], [0, 0, 0, 1],
                [ks / mu, bs / mu, -kt / mu, -bt / mu - bs / mu]])
        B = M([0, 1 / ms, 0, -1 / mu])
        if model == "[44] passive":                                            # eq. 5.7
            return {"A0": A0, "L": M([0, 0, 1, bt / mu])}
        if model == "[44] semi-active":                                        # eq. 5.9
            return {"A0": A0, "B": B, "L": M([0, 0, -1, bt / mu]), "Phi": -B * (x2 - x4)}
        return {"A0": A0, "B": M([[0, 0], [1 / ms, 1 / ms], [0, 0], [-1 / mu, -1 / mu]]),
                "L": M([0, 0, 1, bt / mu])}                                    # eq. 5.12
    if model == "[45]":                                                        # eq. 5.17
        ms, mu, ks, kt, c = (s[n] for n in ("m_s", "m_u", "k_s", "k_t", "c_st"))
        return {"A": M([[-c / mu, -ks / ms, c / ms, ks / ms], [1, 0, 0, 0],
                        [c / mu, ks / mu, -c / mu, -(ks + kt) / mu], [0, 0, 1, 0]]),
                "B1": M([-1 / ms, 0, 1 / mu, 0]), "B2": M([0, 0, kt / mu, 0])}
    ms, mu, ks, kt, cs, ct_ = (s[n] for n in ("m_s", "m_u", "k_s", "k_t", "c_s", "c_t"))
    return {"A": M([[0, 0, 1, -1], [0, 0, 0, 1], [-ks / ms, 0, -cs / ms, cs / ms],       # 5.20
                    [ks / mu, -kt / mu, cs / mu, -(cs + ct_) / mu]]),
            "B1": M([0, -1, 0, ct_ / mu]), "B2": M([0, 0, -1 / ms, 1 / mu]),        # 5.21
            "C": M([[-ks / ms, 0, -cs / ms, cs / ms], [1, 0, 0, 0]]),               # 5.22
            "D": M([-1 / ms, 0])}                                                   # 5.23


@checked(
    matrix=anything('a sympy matrix or a nested list'),
    p=anything('a quarter-car parameter table'),
)
def numeric_matrix(matrix, p, **extra) -> np.ndarray:
    """Evaluate a sympy matrix of this module at the values of a parameter table.

    Parameters
    ----------
    matrix : sp.Matrix
        From :func:`derived_matrices` or :func:`printed_matrices`.
    p : SmartSuspensionParameters, LQRSuspensionParameters or TurkayAkcayParameters
    **extra
        Values for the other symbols (``v``, ``v1``, ``v2``, ``x1``...).
    """
    sp, s = _sym()
    values = {s[f"{name[0]}_{name[1:]}"]: getattr(p, name)
              for name in ("ms", "mu", "ks", "kt", "bs", "bt", "cst", "cs", "ct")
              if hasattr(p, name)}
    values.update({s[k]: v for k, v in extra.items()})
    out = sp.Matrix(matrix).subs(values)
    if out.free_symbols:
        reject("numeric_matrix", "extra", "values for every symbol the parameters do not give "
               f"(no value for {sorted(map(str, out.free_symbols))})", extra)
    return np.array(out.tolist(), dtype=float)


@checked(model=choice(_MODELS), p=anything('None or a quarter-car parameter table'))
def printed_state_space(model: str, p=None) -> ct.StateSpace:
    """The model built from the matrices *as printed* (for showing what an erratum does).

    Parameters
    ----------
    model : {"[44] passive", "[45]"}
        Eq. 5.7 (input ``zr_dot``, outputs the states) or eq. 5.17 (inputs
        ``Fu``, ``zt``; outputs the states and ``travel``).
    """
    printed = printed_matrices(model)
    if model == "[44] passive":
        p = TABLE_5_1 if p is None else p
        return ct.ss(numeric_matrix(printed["A0"], p), numeric_matrix(printed["L"], p),
                     np.eye(4), np.zeros((4, 1)), inputs=["zr_dot"],
                     outputs=list(STATES_44), states=list(STATES_44), name="printed44")
    if model == "[45]":
        p = TABLE_5_2 if p is None else p
        B = np.hstack([numeric_matrix(printed["B1"], p), numeric_matrix(printed["B2"], p)])
        C = np.vstack([np.eye(4), [0.0, 1.0, 0.0, -1.0]])
        return ct.ss(numeric_matrix(printed["A"], p), B, C, np.zeros((5, 2)),
                     inputs=["Fu", "zt"], outputs=list(STATES_45) + ["travel"],
                     states=list(STATES_45), name="printed45")
    reject("printed_state_space", "model", "'[44] passive' or '[45]' (the printed models "
           "with a complete state space)", model)

