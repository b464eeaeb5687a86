"""Symbolic derivations (sympy) from the equations of motion.

The AVC model starts from eq. 4.1-4.2 (Figure 4.2) or, before AVC, eq. A.1; every
matrix, polynomial and transfer function here is derived from them, never typed.
The three quarter-car models of Chapter V are derived from their Newton's laws
(sections 5.1-5.3), beside the matrices as Chapter V prints them.

Functions build their own symbols (sympy symbols with equal names and assumptions
are equal). Sign convention: the LM force enters eq. 4.1 as ``-F1``.
"""

from __future__ import annotations

import control as ct
import functools
import numpy as np
import sympy as sp

from lg_avc.core.validation import choice, reject
from lg_avc.studies.quarter_car import TABLE_5_1, TABLE_5_2, passive_44, plant_45

__all__ = ["avc_symbols", "avc_matrices", "dynamic_stiffness",
           "symbolic_characteristic_polynomial", "transfer_numerators", "avc_state_matrices",
           "modal_state_matrices", "hurwitz_determinants", "routh_sign_changes",
           "air_spring_symbols", "symbolic_air_spring_force", "derived_matrices",
           "printed_matrices", "printed_state_space"]


def avc_symbols() -> dict[str, sp.Symbol]:
    """``M1, M2`` (kg), ``k1, k2, k3`` (N/m), ``c`` (N s/m): positive; ``F1, F2`` (N),
    ``t`` (s): real; ``s`` (1/s): the Laplace variable."""
    positive = sp.symbols("M1 M2 k1 k2 k3 c", positive=True)
    real = sp.symbols("F1 F2 t", real=True)
    out = dict(zip(("M1", "M2", "k1", "k2", "k3", "c", "F1", "F2", "t"), positive + real))
    out["s"] = sp.Symbol("s")
    return out


def _coordinates(n: int) -> tuple[list, list, list]:
    """Displacement, velocity and acceleration symbols ``z_i, zdot_i, zddot_i``."""
    return tuple([sp.Symbol(f"{kind}{i + 1}", real=True) for i in range(n)]
                 for kind in ("z", "zdot", "zddot"))


def _avc_eom(before_avc: bool = False) -> list[sp.Eq]:
    """Eq. 4.1-4.2, or eq. A.1 (the LG alone, its coordinate ``z1`` standing for ``z2``)::

        -F1 - k1 z1 + k2 (z2 - z1) + c (z2' - z1') = M1 z1''     (4.1)
         F2 - k3 z2 - k2 (z2 - z1) - c (z2' - z1') = M2 z2''     (4.2)
         F2 - k3 z2 = M2 z2''                                    (A.1)
    """
    S = avc_symbols()
    M1, M2, k1, k2, k3, c, F1, F2 = (S[n] for n in ("M1", "M2", "k1", "k2", "k3", "c", "F1", "F2"))
    if before_avc:
        (z,), _, (a,) = _coordinates(1)
        return [sp.Eq(F2 - k3 * z, M2 * a)]
    (z1, z2), (v1, v2), (a1, a2) = _coordinates(2)
    return [sp.Eq(-F1 - k1 * z1 + k2 * (z2 - z1) + c * (v2 - v1), M1 * a1),
            sp.Eq(F2 - k3 * z2 - k2 * (z2 - z1) - c * (v2 - v1), M2 * a2)]


def avc_matrices(before_avc: bool = False) -> tuple[sp.Matrix, ...]:
    """``M, C, K`` (eq. 4.5) and ``Bf`` (``diag(-1, 1)``; ``[1]`` before AVC).

    Jacobians of the residual ``rhs - lhs = M q'' + C q' + K q - Bf F`` of eq. 4.1-4.2 (A.1).
    """
    S = avc_symbols()
    eom = _avc_eom(before_avc)
    q, v, a = _coordinates(len(eom))
    forces = [S["F2"]] if before_avc else [S["F1"], S["F2"]]
    residual = sp.Matrix([eq.rhs - eq.lhs for eq in eom])
    J = residual.jacobian
    return J(a), J(v), J(q), -J(forces)


def dynamic_stiffness(before_avc: bool = False) -> sp.Matrix:
    """``M s^2 + C s + K``, the matrix of eq. 4.7."""
    s = avc_symbols()["s"]
    M, C, K, _ = avc_matrices(before_avc)
    return M * s**2 + C * s + K


def symbolic_characteristic_polynomial() -> sp.Expr:
    """``det(M s^2 + C s + K)`` expanded in ``s`` (what eq. 4.8 should read)."""
    return sp.expand(dynamic_stiffness().det())


def transfer_numerators(den: sp.Expr | None = None) -> sp.Matrix:
    """``N_ij / den``: eq. 4.9 by Cramer's rule on eq. 4.7 (``Z_{i+1}/F_{j+1}``).

    ``N_ij`` is the determinant of ``M s^2 + C s + K`` with column ``i`` replaced by the
    force column of input ``j``; ``den`` defaults to the symbol ``Den``, as eq. 4.9 prints.
    """
    den = sp.Symbol("Den") if den is None else den
    Z = dynamic_stiffness()
    Bf = avc_matrices()[3]
    out = sp.zeros(2, 2)
    for i in range(2):
        for j in range(2):
            Zi = Z.copy()
            Zi[:, i] = Bf[:, j]
            out[i, j] = sp.expand(Zi.det()) / den
    return out


def _first_order_form(M, C, K, Bf) -> tuple[sp.Matrix, ...]:
    """``A, B, C, D`` of ``M q'' + C q' + K q = Bf u``, states ``(q1, q1', q2, q2', ...)``
    (eq. 4.11), outputs the displacements (eq. 4.14)."""
    n, m = M.shape[0], Bf.shape[1]
    Minv = M.inv()
    acc_q, acc_v, acc_u = -Minv * K, -Minv * C, Minv * Bf
    A, B, C_out = sp.zeros(2 * n, 2 * n), sp.zeros(2 * n, m), sp.zeros(n, 2 * n)
    for i in range(n):
        A[2 * i, 2 * i + 1] = 1
        for j in range(n):
            A[2 * i + 1, 2 * j] = acc_q[i, j]
            A[2 * i + 1, 2 * j + 1] = acc_v[i, j]
        B[2 * i + 1, :] = acc_u[i, :]
        C_out[i, 2 * i] = 1
    return A.applyfunc(sp.cancel), B.applyfunc(sp.cancel), C_out, sp.zeros(n, m)


def avc_state_matrices(input_scaling: str = "thesis",
                       before_avc: bool = False) -> tuple[sp.Matrix, ...]:
    """``A, B, C, D`` of eq. 4.13-4.17 (before AVC: eq. A.4-A.7).

    ``input_scaling="thesis"``: a unit input is the Table 4.1 force (``B`` holds
    ``-F1/M1``, ``F2/M2``, eq. 4.13); ``"newton"``: inputs in N.
    """
    S = avc_symbols()
    M, C, K, Bf = avc_matrices(before_avc)
    if input_scaling == "thesis":
        Bf = Bf * (sp.diag(S["F2"]) if before_avc else sp.diag(S["F1"], S["F2"]))
    return _first_order_form(M, C, K, Bf)


def modal_state_matrices(before_avc: bool = False) -> tuple[sp.Matrix, ...]:
    """``A, B, C, D`` of the proportional-damped modal model (eq. 4.41-4.45; eq. A.8-A.11).

    Each mode obeys ``x_pi'' + 2 zeta_i omega_i x_pi' + omega_i^2 x_pi = F_pi``, ``F_p = Phi^T f``
    (eq. 4.41); outputs the principal displacements. After AVC in the symbols ``omega_i``,
    ``zeta_i``, ``F_p1, F_p2`` (one input column, as eq. 4.44). Before AVC the one mode of
    eq. A.1: ``phi = 1/sqrt(M2)``, ``omega^2 = k3/M2``, ``F_p = phi F2``, damping ratio ``zeta``.
    """
    if not before_avc:
        w1, w2, z1, z2 = sp.symbols("omega1 omega2 zeta1 zeta2", positive=True)
        f1, f2 = sp.symbols("F_p1 F_p2", real=True)
        return _first_order_form(sp.eye(2), sp.diag(2 * z1 * w1, 2 * z2 * w2),
                                 sp.diag(w1**2, w2**2), sp.Matrix([f1, f2]))
    zeta = sp.Symbol("zeta", positive=True)
    M, _, K, Bf = avc_matrices(before_avc=True)
    phi = 1 / sp.sqrt(M[0, 0])
    omega2 = sp.simplify(phi * K[0, 0] * phi)
    force = phi * Bf[0, 0] * avc_symbols()["F2"]
    return _first_order_form(sp.eye(1), sp.Matrix([[2 * zeta * sp.sqrt(omega2)]]),
                             sp.Matrix([[omega2]]), sp.Matrix([[force]]))


def hurwitz_determinants(poly: sp.Expr, s: sp.Symbol | None = None) -> list[sp.Expr]:
    """Leading principal minors of the Hurwitz matrix of ``poly`` in ``s``, factorised.

    With a positive leading coefficient all roots are in the open left half plane if and
    only if every determinant is positive.
    """
    s = avc_symbols()["s"] if s is None else s
    a = sp.Poly(sp.expand(poly), s).all_coeffs()  # a[0] = a_n
    n = len(a) - 1

    def coeff(k):  # a_k
        return a[n - k] if 0 <= k <= n else 0

    H = sp.Matrix(n, n, lambda i, j: coeff(n - 2 * (j + 1) + (i + 1)))
    minors = [H[:k, :k].det() for k in range(1, n)]
    minors.append(a[n] * minors[-1] if minors else a[n])  # last column of H is (0, ..., 0, a_0)
    return [sp.factor(d) for d in minors]


def routh_sign_changes(poly: sp.Expr, s: sp.Symbol | None = None) -> int:
    """Number of right-half-plane roots of ``poly`` for all values of its (signed) symbols.

    Sign changes of ``a_n, D_1, D_2/D_1, ..., D_n/D_{n-1}`` (the first column of the Routh
    array), decided by sympy's assumptions. Raises ``ValueError`` if a sign is not decided
    or a Hurwitz determinant is identically zero.
    """
    s = avc_symbols()["s"] if s is None else s
    D = hurwitz_determinants(poly, s)
    if any(d == 0 for d in D):
        raise ValueError(f"a Hurwitz determinant of {poly} is identically zero (a zero in the "
                         "first column of the Routh array is not handled)")
    column = [sp.Poly(sp.expand(poly), s).LC(), D[0]] + [sp.factor(D[k] / D[k - 1])
                                                         for k in range(1, len(D))]
    signs = []
    for entry in column:
        if entry.is_positive or entry.is_nonnegative:
            signs.append(1)
        elif entry.is_negative or entry.is_nonpositive:
            signs.append(-1)
        else:
            raise ValueError(f"the sign of the Routh entry {entry} of {poly} is not decided")
    return sum(1 for x, y in zip(signs, signs[1:]) if x != y)


def air_spring_symbols() -> dict[str, sp.Symbol]:
    """Symbols of eq. 3.2: ``K1`` (N), ``K2`` (m), ``l`` (m), ``n`` (1), ``x`` (m)."""
    names = ("K1", "K2", "l", "n", "x")
    return dict(zip(names, sp.symbols(names, positive=True)))


def symbolic_air_spring_force() -> sp.Expr:
    """Eq. 3.2, ``F(x) = K1 (K2/(x + l))^n``: compression force at ``x`` from TDC."""
    S = air_spring_symbols()
    return S["K1"] * (S["K2"] / (S["x"] + S["l"])) ** S["n"]


# ------------------------------------------------------------------ Chapter V, the quarter cars

_MODELS = ("[44] passive", "[44] semi-active", "[44] smart", "[45]", "[46]")


def _sym() -> dict[str, sp.Symbol]:
    names = "m_s m_u k_s k_t b_s b_t c_st c_s c_t"
    syms = dict(zip(names.split(), sp.symbols(names, positive=True)))
    syms.update(zip(("v", "v1", "v2"), sp.symbols("v v_1 v_2", nonnegative=True)))
    syms.update(zip(("x1", "x2", "x3", "x4"), sp.symbols("x_1:5", real=True)))
    return syms


def _state_equations(eoms, accelerations, subs, rates):
    """Solve Newton's laws (``eoms``, each ``= 0``) for the accelerations; return the state
    derivatives ``rates`` in the states and inputs (``subs``: absolute motion in states) and
    the solved accelerations."""
    accel = sp.solve(eoms, accelerations, dict=True)[0]
    return sp.Matrix([sp.expand(sp.sympify(r).subs(accel).subs(subs)) for r in rates]), accel


def _derive_44(kind: str) -> dict:
    s = _sym()
    zs, zu, zr, vs, vu, vr, a_s, a_u, f1, f2 = sp.symbols(
        "z_s z_u z_r zdot_s zdot_u zdot_r zddot_s zddot_u f_1 f_2", real=True)
    ms, mu, ks, kt, bs, bt = (s[n] for n in ("m_s", "m_u", "k_s", "k_t", "b_s", "b_t"))
    x1, x2, x3, x4 = (s[n] for n in ("x1", "x2", "x3", "x4"))
    force = f1 + f2                                 # control forces up on m_s, down on m_u
    eoms = [ms * a_s + bs * (vs - vu) + ks * (zs - zu) - force,                        # (5.1)
            mu * a_u + bt * (vu - vr) + kt * (zu - zr) - bs * (vs - vu) - ks * (zs - zu)
            + force]                                                                 # (5.2)
    subs = {zs: x1 + x3 + zr, zu: x3 + zr, vs: x2, vu: x4}
    xdot, _ = _state_equations(eoms, [a_s, a_u], subs, [vs - vu, a_s, vu - vr, a_u])  # (5.3)-(5.6)
    assert not xdot.has(zr), "road displacement did not cancel"
    X = sp.Matrix([x1, x2, x3, x4])
    out = {"A0": xdot.subs({f1: 0, f2: 0, vr: 0}).jacobian(X), "L": xdot.jacobian([vr])}
    if kind == "semi-active":
        out["B"] = xdot.jacobian([f1])
        out["Phi"] = xdot.subs({f1: -s["v"] * (x2 - x4), f2: 0}).jacobian([s["v"]])   # (5.8)
    elif kind == "smart":
        out["B"] = xdot.jacobian([f1, f2])
    return out


def _derive_45() -> dict:
    s = _sym()
    Zs, Zu, Zt, Vs, Vu, As, Au, Fu = sp.symbols(
        "Z_s Z_u Z_t Zdot_s Zdot_u Zddot_s Zddot_u F_u", real=True)
    ms, mu, ks, kt, cst = (s[n] for n in ("m_s", "m_u", "k_s", "k_t", "c_st"))
    Fsc = ks * (Zs - Zu) + cst * (Vs - Vu)                                            # (5.14)
    Ft = kt * (Zu - Zt)                                                               # (5.13)
    eoms = [ms * As + Fsc + Fu,                                                       # (5.15)
            mu * Au - Fsc - Fu + Ft]                                                  # (5.16)
    # states (Zs', Zs, Zu', Zu) = (x1, x2, x3, x4), the ordering of the printed A
    subs = dict(zip([Vs, Zs, Vu, Zu], [s["x1"], s["x2"], s["x3"], s["x4"]]))
    xdot, _ = _state_equations(eoms, [As, Au], subs, [As, Vs, Au, Vu])
    X = sp.Matrix([s["x1"], s["x2"], s["x3"], s["x4"]])
    return {"A": xdot.jacobian(X), "B1": xdot.jacobian([Fu]), "B2": xdot.jacobian([Zt])}


def _derive_46() -> dict:
    s = _sym()
    z1, z2, w, v1, v2, wd, a1, a2, u = sp.symbols(
        "x_s x_u w xdot_s xdot_u wdot xddot_s xddot_u u", real=True)
    ms, mu, ks, kt, cs, ct_ = (s[n] for n in ("m_s", "m_u", "k_s", "k_t", "c_s", "c_t"))
    x1, x2, x3, x4 = (s[n] for n in ("x1", "x2", "x3", "x4"))
    eoms = [ms * a1 + ks * (z1 - z2) + cs * (v1 - v2) + u,                            # (5.18)
            mu * a2 - ks * (z1 - z2) - cs * (v1 - v2) - u + kt * (z2 - w)
            + ct_ * (v2 - wd)]                                                        # (5.19)
    subs = {z1: x1 + x2 + w, z2: x2 + w, v1: x3, v2: x4}
    xdot, sol = _state_equations(eoms, [a1, a2], subs, [v1 - v2, v2 - wd, a1, a2])
    assert not xdot.has(w), "road displacement did not cancel"
    X = sp.Matrix([x1, x2, x3, x4])
    y = sp.Matrix([sp.expand(sol[a1].subs(subs)), x1])                               # (5.22)
    return {"A": xdot.jacobian(X), "B1": xdot.jacobian([wd]), "B2": xdot.jacobian([u]),
            "C": y.jacobian(X), "D": y.jacobian([u])}


def derived_matrices(model: str) -> dict:
    """State-space matrices of a Chapter V model derived from its equations of motion.

    Parameters
    ----------
    model : {"[44] passive", "[44] semi-active", "[44] smart", "[45]", "[46]"}

    Returns
    -------
    dict of str to sympy.ImmutableMatrix
        Named as the thesis names them (``A0``, ``L``, ``B``, ``Phi``; ``A``, ``B1``, ``B2``,
        ``C``, ``D``), in the thesis's state ordering (memoised).
    """
    return dict(_derived_cached(choice(_MODELS)("derived_matrices", "model", model)))


@functools.lru_cache(maxsize=None)
def _derived_cached(model: str) -> tuple:
    if model.startswith("[44]"):
        out = _derive_44(model.split()[1])
    else:
        out = _derive_45() if model == "[45]" else _derive_46()
    return tuple((k, sp.ImmutableMatrix(v)) for k, v in out.items())


def printed_matrices(model: str) -> dict:
    """The matrices of eq. 5.7-5.23 as Chapter V prints them, transcribed."""
    s = _sym()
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


def _numeric_matrix(matrix, p, **extra) -> np.ndarray:
    """A matrix of :func:`derived_matrices` or :func:`printed_matrices` at the values of a
    quarter-car parameter table; ``extra`` gives the other symbols (``v``, ``x1``, ...)."""
    s = _sym()
    values = {s[f"{name[0]}_{name[1:]}"]: getattr(p, name)
              for name in ("ms", "mu", "ks", "kt", "bs", "bt", "cst", "cs", "ct")
              if hasattr(p, name)}
    values.update({s[k]: v for k, v in extra.items()})
    return np.array(sp.Matrix(matrix).subs(values).tolist(), dtype=float)


def printed_state_space(model: str, p=None) -> ct.StateSpace:
    """The model built from the matrices *as printed*: ``"[44] passive"`` (eq. 5.7, input
    ``zr_dot``, outputs the states) or ``"[45]"`` (eq. 5.17, inputs ``Fu``, ``zt``; outputs the
    states and ``travel``); ``p`` defaults to Table 5.1 or 5.2."""
    printed = printed_matrices(model)
    if model == "[44] passive":
        p = TABLE_5_1 if p is None else p
        return ct.ss(_numeric_matrix(printed["A0"], p), _numeric_matrix(printed["L"], p),
                     np.eye(4), np.zeros((4, 1)), inputs=["zr_dot"],
                     outputs=list(passive_44().output_labels), states=list(passive_44().output_labels),
                     name="printed44")
    if model != "[45]":
        reject("printed_state_space", "model", "'[44] passive' or '[45]'", model)
    p = TABLE_5_2 if p is None else p
    B = np.hstack([_numeric_matrix(printed["B1"], p), _numeric_matrix(printed["B2"], p)])
    C = np.vstack([np.eye(4), [0.0, 1.0, 0.0, -1.0]])
    return ct.ss(_numeric_matrix(printed["A"], p), B, C, np.zeros((5, 2)),
                 inputs=["Fu", "zt"], outputs=list(plant_45().state_labels) + ["travel"],
                 states=list(plant_45().state_labels), name="printed45")
