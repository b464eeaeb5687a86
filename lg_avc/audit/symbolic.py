"""Symbolic derivations (sympy) from the equations of motion.

Everything here starts from the equations of motion as printed and correct:
eq. 4.1-4.2 (the AVC model of Figure 4.1), eq. A.1 (the LG alone, before AVC)
and eq. 3.2 (the air spring). From them, with no other typed formula:

* the mass, damping, stiffness and input matrices (eq. 4.5), as Jacobians of
  the EOM residual;
* the dynamic stiffness ``M s^2 + C s + K`` (eq. 4.7), its determinant (the
  characteristic polynomial, eq. 4.8) and the four transfer functions by
  Cramer's rule (eq. 4.9);
* first-order (state-space) forms of any ``M q'' + C q' + K q = Bf u``
  (eq. 4.10-4.17, A.4-A.7, and the modal forms of eq. 4.42-4.45, A.8-A.11);
* the Routh-Hurwitz determinants of a polynomial (the stability verdict).

The module is pure: every function builds its own symbols (sympy symbols with
equal names and assumptions are equal, so results of different calls combine)
and nothing is cached. Used by :mod:`lg_avc.audit.errata` and its tests.

Sign convention: the LM force enters eq. 4.1 as ``-F1``, so an input ``F1``
has the generalised force ``-F1`` on ``M1`` (as in :mod:`lg_avc.core.avc`).

The three quarter-car models of Chapter V derived with sympy, and the
matrices as the thesis prints them (transcribed, the only typed algebra).

:func:`derived_matrices` solves Newton's second law for each model of
sections 5.1-5.3 and writes the state equations in the thesis's state
ordering; :func:`printed_matrices` holds eq. 5.7-5.23 as printed;
:func:`numeric_matrix` evaluates either at a parameter table and
:func:`printed_state_space` builds the model as printed, to show what an
erratum changes.
"""

from __future__ import annotations

import control as ct
import functools
import numpy as np
import sympy as sp

from lg_avc.core.validation import ParameterError, anything, checked, choice, instance, integer, mapping, optional, reject, sequence
from lg_avc.studies.quarter_car import STATES_44, STATES_45, TABLE_5_1, TABLE_5_2

__all__ = ["avc_symbols", "avc_eom", "matrices_from_eom", "avc_matrices", "dynamic_stiffness", "symbolic_characteristic_polynomial", "polynomial_coefficients", "transfer_matrix", "transfer_numerators", "first_order_form", "avc_state_matrices", "modal_state_matrices", "natural_frequency_invariants", "before_avc_eom", "before_avc_matrices", "symbolic_before_avc_transfer_function", "before_avc_modal_state_matrices", "hurwitz_determinants", "routh_sign_changes", "conjugate_pair_motion", "air_spring_symbols", "symbolic_air_spring_force", "air_spring_slope", "derived_matrices", "printed_matrices", "numeric_matrix", "printed_state_space"]


#: A matrix argument: a sympy matrix or anything sympy.Matrix accepts.
_MATRIX = anything("a sympy matrix or a nested list of expressions")


def avc_symbols() -> dict[str, sp.Symbol]:
    """The symbols of the AVC model.

    Returns
    -------
    dict
        ``M1, M2`` (kg), ``k1, k2, k3`` (N/m), ``c`` (N s/m): positive;
        ``F1, F2`` (N): real; ``s`` (1/s): the Laplace variable; ``t`` (s).
    """
    positive = sp.symbols("M1 M2 k1 k2 k3 c", positive=True)
    real = sp.symbols("F1 F2 t", real=True)
    names = ("M1", "M2", "k1", "k2", "k3", "c", "F1", "F2", "t")
    out = dict(zip(names, positive + real))
    out["s"] = sp.Symbol("s")
    return out


def _coordinates(n: int) -> tuple[list, list, list]:
    """Displacement, velocity and acceleration symbols ``z_i, z_i', z_i''``."""
    q = [sp.Symbol(f"z{i + 1}", real=True) for i in range(n)]
    v = [sp.Symbol(f"zdot{i + 1}", real=True) for i in range(n)]
    a = [sp.Symbol(f"zddot{i + 1}", real=True) for i in range(n)]
    return q, v, a


def avc_eom() -> list[sp.Eq]:
    """Eq. 4.1 and 4.2, the equations of motion of Figure 4.2.

    Written with the coordinate symbols ``z1, z2``, their rates ``zdot1,
    zdot2`` and accelerations ``zddot1, zddot2``::

        -F1 - k1 z1 + k2 (z2 - z1) + c (z2' - z1') = M1 z1''     (4.1)
         F2 - k3 z2 - k2 (z2 - z1) - c (z2' - z1') = M2 z2''     (4.2)
    """
    S = avc_symbols()
    (z1, z2), (v1, v2), (a1, a2) = _coordinates(2)
    M1, M2, k1, k2, k3, c, F1, F2 = (S[n] for n in ("M1", "M2", "k1", "k2", "k3", "c", "F1", "F2"))
    return [
        sp.Eq(-F1 - k1 * z1 + k2 * (z2 - z1) + c * (v2 - v1), M1 * a1),
        sp.Eq(F2 - k3 * z2 - k2 * (z2 - z1) - c * (v2 - v1), M2 * a2),
    ]


@checked(
    equations=sequence(instance(sp.Equality, 'a sympy equation')),
    n=integer(ge=1),
    forces=sequence(instance(sp.Symbol, 'a sympy symbol')),
)
def matrices_from_eom(equations, n: int, forces) -> tuple[sp.Matrix, ...]:
    """``M, C, K, Bf`` of linear equations of motion, as Jacobians.

    The residual ``r = rhs - lhs`` of each equation ``lhs = rhs`` (the
    inertia term on the right, as in eq. 4.1) is written as
    ``M q'' + C q' + K q - Bf F``.

    Parameters
    ----------
    equations : list of sympy.Eq
        In the coordinate symbols of :func:`avc_eom` (``z1``, ``zdot1``,
        ``zddot1``, ...).
    n : int
        Number of coordinates.
    forces : list of sympy.Symbol
        The external forces, the inputs of ``Bf``.

    Raises
    ------
    ValueError
        If the equations are not linear in the coordinates and forces.
    """
    q, v, a = _coordinates(n)
    residual = sp.Matrix([eq.rhs - eq.lhs for eq in equations])
    variables = list(a) + list(v) + list(q) + list(forces)
    for r in residual:
        poly = sp.Poly(r, *variables)
        if poly.total_degree() > 1 or poly.coeff_monomial(1) != 0:
            reject("matrices_from_eom", "equations", "equations of motion linear and homogeneous "
                   "in the coordinates and forces (this one is not linear and homogeneous)", str(r))
    M = residual.jacobian(a)
    C = residual.jacobian(v)
    K = residual.jacobian(q)
    Bf = -residual.jacobian(list(forces))
    return M, C, K, Bf


def avc_matrices() -> tuple[sp.Matrix, sp.Matrix, sp.Matrix, sp.Matrix]:
    """``M, C, K`` (eq. 4.5) and ``Bf = diag(-1, 1)`` from eq. 4.1-4.2."""
    S = avc_symbols()
    return matrices_from_eom(avc_eom(), 2, [S["F1"], S["F2"]])


def dynamic_stiffness() -> sp.Matrix:
    """``M s^2 + C s + K``, the matrix of eq. 4.7."""
    s = avc_symbols()["s"]
    M, C, K, _ = avc_matrices()
    return M * s**2 + C * s + K


def symbolic_characteristic_polynomial() -> sp.Expr:
    """``det(M s^2 + C s + K)`` expanded in ``s`` (what eq. 4.8 should read)."""
    return sp.expand(dynamic_stiffness().det())


@checked(expr=instance(sp.Expr, 'a sympy expression'), values=optional(mapping()))
def polynomial_coefficients(expr: sp.Expr, values: dict | None = None) -> list:
    """Coefficients of ``expr`` in ``s``, highest power first.

    Parameters
    ----------
    expr : sympy expression, polynomial in ``s``
    values : dict, optional
        Symbol name (``"M1"``, ``"k2"``, ...) or symbol to a number. If
        given, the coefficients are returned as floats.
    """
    s = avc_symbols()["s"]
    if values:
        subs = {(sp.Symbol(k) if isinstance(k, str) else k): v for k, v in values.items()}
        subs = {next((f for f in expr.free_symbols if f.name == k.name), k): v
                for k, v in subs.items()}
        expr = expr.subs(subs)
    coeffs = sp.Poly(sp.expand(expr), s).all_coeffs()
    return [float(x) for x in coeffs] if values else coeffs


def transfer_matrix() -> sp.Matrix:
    """The four transfer functions of eq. 4.9, by Cramer's rule on eq. 4.7.

    Entry ``[i, j]`` is ``Z_{i+1}/F_{j+1}``: column ``i`` of the dynamic
    stiffness is replaced by the force column of input ``j`` and the
    determinant divided by ``Den``.
    """
    Z = dynamic_stiffness()
    _, _, _, Bf = avc_matrices()
    den = Z.det()
    out = sp.zeros(2, 2)
    for i in range(2):
        for j in range(2):
            Zi = Z.copy()
            Zi[:, i] = Bf[:, j]
            out[i, j] = sp.cancel(Zi.det() / den)
    return out


@checked(den=optional(instance(sp.Expr, 'a sympy expression')))
def transfer_numerators(den: sp.Symbol | None = None) -> sp.Matrix:
    """Numerators of eq. 4.9 over the common denominator ``Den``.

    Returns ``N_ij / den`` with ``N_ij`` the Cramer numerator (the
    determinant of ``M s^2 + C s + K`` with column ``i`` replaced by the
    force column of input ``j``), a polynomial in ``s``; ``den`` defaults to
    the symbol ``Den``, which is how the thesis prints eq. 4.9.
    """
    den = sp.Symbol("Den") if den is None else den
    Z = dynamic_stiffness()
    _, _, _, Bf = avc_matrices()
    out = sp.zeros(2, 2)
    for i in range(2):
        for j in range(2):
            Zi = Z.copy()
            Zi[:, i] = Bf[:, j]
            out[i, j] = sp.expand(Zi.det()) / den
    return out


@checked(M=_MATRIX, C=_MATRIX, K=_MATRIX, Bf=_MATRIX)
def first_order_form(M, C, K, Bf) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix, sp.Matrix]:
    """State matrices of ``M q'' + C q' + K q = Bf u`` (eq. 4.10-4.17).

    States interleaved ``(q1, q1', q2, q2', ...)`` (eq. 4.11); outputs the
    displacements (eq. 4.14); ``D = 0`` with one column per input.

    Returns
    -------
    A, B, C_out, D : sympy.Matrix
    """
    M, C, K, Bf = (sp.Matrix(x) for x in (M, C, K, Bf))
    n, m = M.shape[0], Bf.shape[1]
    Minv = M.inv()
    acc_q, acc_v, acc_u = -Minv * K, -Minv * C, Minv * Bf
    A = sp.zeros(2 * n, 2 * n)
    B = sp.zeros(2 * n, m)
    C_out = sp.zeros(n, 2 * n)
    for i in range(n):
        A[2 * i, 2 * i + 1] = 1
        for j in range(n):
            A[2 * i + 1, 2 * j] = acc_q[i, j]
            A[2 * i + 1, 2 * j + 1] = acc_v[i, j]
        B[2 * i + 1, :] = acc_u[i, :]
        C_out[i, 2 * i] = 1
    A = A.applyfunc(sp.cancel)
    B = B.applyfunc(sp.cancel)
    return A, B, C_out, sp.zeros(n, m)


@checked(input_scaling=choice(('thesis', 'newton')))
def avc_state_matrices(input_scaling: str = "thesis") -> tuple[sp.Matrix, ...]:
    """``A, B, C, D`` of eq. 4.13-4.17 from eq. 4.1-4.2.

    Parameters
    ----------
    input_scaling : {"thesis", "newton"}
        ``"thesis"``: a unit input is the Table 4.1 force, so ``B`` holds
        ``-F1/M1`` and ``F2/M2`` (eq. 4.13); ``"newton"``: inputs in N.

    Raises
    ------
    ParameterError
        For another ``input_scaling``.
    """
    if input_scaling not in ("thesis", "newton"):
        raise ParameterError(f"input_scaling must be 'thesis' or 'newton'; got {input_scaling!r}")
    S = avc_symbols()
    M, C, K, Bf = avc_matrices()
    if input_scaling == "thesis":
        Bf = Bf * sp.diag(S["F1"], S["F2"])
    return first_order_form(M, C, K, Bf)


def modal_state_matrices() -> tuple[sp.Matrix, ...]:
    """State matrices of the proportional-damped modal model (eq. 4.41-4.45).

    Each mode of the mass-normalised undamped problem obeys
    ``x_pi'' + 2 zeta_i omega_i x_pi' + omega_i^2 x_pi = F_pi`` with
    ``F_p = Phi^T f`` (eq. 4.41); put in first-order form with
    :func:`first_order_form` (one input column ``[F_p1, F_p2]``, as eq. 4.44).
    The outputs are the principal displacements.

    Returns
    -------
    A, B, C, D : sympy.Matrix
        In the symbols ``omega1, omega2, zeta1, zeta2`` (positive) and
        ``F_p1, F_p2`` (real).
    """
    w1, w2, z1, z2 = sp.symbols("omega1 omega2 zeta1 zeta2", positive=True)
    f1, f2 = sp.symbols("F_p1 F_p2", real=True)
    return first_order_form(sp.eye(2), sp.diag(2 * z1 * w1, 2 * z2 * w2),
                            sp.diag(w1**2, w2**2), sp.Matrix([f1, f2]))


def natural_frequency_invariants() -> tuple[sp.Expr, sp.Expr]:
    """``omega1^2 + omega2^2`` and ``omega1^2 omega2^2`` of ``K phi = omega^2 M phi``.

    The trace of ``M^-1 K`` and ``det K / det M``: a product that is
    non-zero means there is no rigid-body (zero-frequency) mode.
    """
    M, _, K, _ = avc_matrices()
    Minv_K = M.inv() * K
    return sp.factor(Minv_K.trace()), sp.factor(K.det() / M.det())


def before_avc_eom() -> list[sp.Eq]:
    """Eq. A.1, the LG alone: ``F2 - k3 z2 = M2 z2''`` (in coordinate ``z1``).

    The single coordinate is the first symbol of the coordinate list
    (``z1`` here stands for the thesis's ``z2``).
    """
    S = avc_symbols()
    (z,), _, (a,) = _coordinates(1)
    return [sp.Eq(S["F2"] - S["k3"] * z, S["M2"] * a)]


def before_avc_matrices() -> tuple[sp.Matrix, ...]:
    """``M, C, K, Bf`` of eq. A.1 (1x1 each)."""
    return matrices_from_eom(before_avc_eom(), 1, [avc_symbols()["F2"]])


def symbolic_before_avc_transfer_function() -> sp.Expr:
    """``Z2/F2`` of eq. A.3 from eq. A.1."""
    s = avc_symbols()["s"]
    M, C, K, Bf = before_avc_matrices()
    return sp.cancel(Bf[0, 0] / (M[0, 0] * s**2 + C[0, 0] * s + K[0, 0]))


def before_avc_modal_state_matrices() -> tuple[sp.Matrix, ...]:
    """The modal state space of eq. A.1, what eq. A.8-A.11 should read.

    One mode: shape ``phi = 1/sqrt(M2)`` (``phi M2 phi = 1``), frequency
    ``omega^2 = phi k3 phi = k3/M2``, modal force ``F_p = phi F2``
    (thesis scaling: the input carries ``F2``). Modal damping is added as in
    eq. 4.42b with the ratio ``zeta``.

    Returns
    -------
    A, B, C, D : sympy.Matrix
    """
    S = avc_symbols()
    zeta = sp.Symbol("zeta", positive=True)
    M, C, K, Bf = before_avc_matrices()
    phi = 1 / sp.sqrt(M[0, 0])
    omega2 = sp.simplify(phi * K[0, 0] * phi)
    force = phi * Bf[0, 0] * S["F2"]
    return first_order_form(sp.eye(1), sp.Matrix([[2 * zeta * sp.sqrt(omega2)]]),
                            sp.Matrix([[omega2]]), sp.Matrix([[force]]))


@checked(
    poly=instance(sp.Expr, 'a sympy expression'),
    s=optional(instance(sp.Symbol, 'a sympy symbol')),
)
def hurwitz_determinants(poly: sp.Expr, s: sp.Symbol | None = None) -> list[sp.Expr]:
    """Leading principal minors of the Hurwitz matrix of ``poly`` (in ``s``).

    For ``a_n s^n + ... + a_0`` with ``a_n > 0`` all roots are in the open
    left half plane if and only if every determinant is positive. Each is
    returned factorised.
    """
    s = avc_symbols()["s"] if s is None else s
    a = sp.Poly(sp.expand(poly), s).all_coeffs()  # a[0] = a_n
    n = len(a) - 1

    def coeff(k):  # a_k with a_n = a[0]
        return a[n - k] if 0 <= k <= n else 0

    H = sp.Matrix(n, n, lambda i, j: coeff(n - 2 * (j + 1) + (i + 1)))
    minors = [H[:k, :k].det() for k in range(1, n)]
    minors.append(a[n] * minors[-1] if minors else a[n])  # last column of H is (0, ..., 0, a_0)
    return [sp.factor(d) for d in minors]


@checked(
    poly=instance(sp.Expr, 'a sympy expression'),
    s=optional(instance(sp.Symbol, 'a sympy symbol')),
)
def routh_sign_changes(poly: sp.Expr, s: sp.Symbol | None = None) -> int:
    """Number of right-half-plane roots of ``poly`` for all positive symbols.

    Counts sign changes in the sequence ``a_n, D_1, D_2/D_1, ...,
    D_n/D_{n-1}`` (the first column of the Routh array), using sympy's sign
    assumptions on the symbols (all positive here).

    Raises
    ------
    ValueError
        If the sign of an entry cannot be decided for all parameter values,
        or a Hurwitz determinant is identically zero (degenerate array).
    """
    s = avc_symbols()["s"] if s is None else s
    lead = sp.Poly(sp.expand(poly), s).LC()
    D = hurwitz_determinants(poly, s)
    if any(d == 0 for d in D):
        reject("routh_sign_changes", "poly", "a polynomial whose Hurwitz determinants are not "
               "identically zero (a zero in the first column of the Routh array is not handled)",
               str(poly))
    column = [lead, D[0]] + [sp.factor(D[k] / D[k - 1]) for k in range(1, len(D))]
    signs = []
    for entry in column:
        if entry.is_positive or entry.is_nonnegative:
            signs.append(1)
        elif entry.is_negative or entry.is_nonpositive:
            signs.append(-1)
        else:
            reject("routh_sign_changes", "poly", "a polynomial whose Routh entries have a decided "
                   f"sign (the sign of the Routh entry {entry} is not decided)", str(poly))
    return sum(1 for x, y in zip(signs, signs[1:]) if x != y)


def conjugate_pair_motion() -> sp.Expr:
    """The real motion of a conjugate eigen-pair (eq. 4.24), expanded.

    ``e^{lambda t} x + e^{conj(lambda) t} conj(x)`` with
    ``lambda = sigma + j omega`` and one (scalar) entry ``x = a + j b``.
    """
    sigma, omega, a, b, t = sp.symbols("sigma omega a b t", real=True)
    x = a + sp.I * b
    pair = (sp.exp((sigma + sp.I * omega) * t) * x
            + sp.exp((sigma - sp.I * omega) * t) * sp.conjugate(x))
    return sp.factor(sp.simplify(sp.expand_complex(pair)))


def air_spring_symbols() -> dict[str, sp.Symbol]:
    """Symbols of eq. 3.2: ``K1`` (N), ``K2`` (m), ``l`` (m), ``n`` (1), ``x`` (m)."""
    names = ("K1", "K2", "l", "n", "x")
    return dict(zip(names, sp.symbols(names, positive=True)))


def symbolic_air_spring_force() -> sp.Expr:
    """Eq. 3.2, ``F(x) = K1 (K2/(x + l))^n``: compression force at ``x`` from TDC."""
    S = air_spring_symbols()
    return S["K1"] * (S["K2"] / (S["x"] + S["l"])) ** S["n"]


def air_spring_slope() -> sp.Expr:
    """``dF/dx`` of eq. 3.2 (negative: the force grows towards TDC)."""
    return sp.diff(symbolic_air_spring_force(), air_spring_symbols()["x"])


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
