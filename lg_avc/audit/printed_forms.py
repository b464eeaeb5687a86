"""The printed equations of the AVC model (and Appendix E's Riccati term), transcribed
from the thesis: the only typed algebra of the audit. Chapter V's printed matrices sit
beside their derivation in :mod:`lg_avc.audit.symbolic`; the derived counterparts of these
forms are in :mod:`lg_avc.audit.errata`.
"""

from __future__ import annotations

import sympy as sp
from sympy.physics import units as u
from typing import Any

from lg_avc.audit.symbolic import avc_symbols

__all__ = ["printed_form"]


def printed_form(key: str) -> Any:
    """The form printed at ``key`` ("eq. 4.7", "eq. 4.8 first line", ...), built on request.

    Symbols as :func:`lg_avc.audit.symbolic.avc_symbols`; eq. 4.9 over the symbol ``Den``
    ('-cs - k2/Den' read as ``(-c s - k2)/Den``, the undefined ``c_1``, ``c_4`` kept);
    eq. 4.40 in ``m, k``; eq. 4.44 and A.11 in ``omega2, zeta2, F_p1, F_p2``.
    """
    S = avc_symbols()
    M1, M2, k1, k2, k3, c, s, F1, F2 = (S[n] for n in
                                        ("M1", "M2", "k1", "k2", "k3", "c", "s", "F1", "F2"))
    c_1, c_4, m, k, w2, z2 = sp.symbols("c_1 c_4 m k omega2 zeta2", positive=True)
    f1, f2, y1, y2, sigma, a, t, w, phi = sp.symbols("F_p1 F_p2 y1 y2 sigma a t omega phi",
                                                     real=True)
    Den = sp.Symbol("Den")
    M = sp.Matrix

    def coefficients():  # eq. 4.8, second line, s^4 ... s^0
        return [M1 * M2, M1 * c + M2 * c, M1 * (k2 + k3) + M2 * (k1 + k2),
                c * (k2 + k3) + c * (k1 + k2) - 2 * c * k2, (k1 + k2) * (k2 - k3) - k2**2]

    def riccati_term():  # the quadratic term of the algebraic Riccati equation
        P, B, R = sp.MatrixSymbol("P", 4, 4), sp.MatrixSymbol("B", 4, 1), sp.MatrixSymbol("R", 1, 1)
        return M(P * B * R.I)

    forms = {
        "eq. 3.4": lambda: sp.Symbol("k", positive=True),   # dF/dx of F = k x
        "Table 4.1 unit of k": lambda: u.convert_to(u.newton / u.meter,
                                                    [u.kilogram, u.meter, u.second]),
        "section 4.2.2": lambda: sp.Eq(sp.im(sp.Symbol("p")), 0),   # 'RHP': 'real poles'
        "eq. 4.5": lambda: (M([[M1, 0], [0, M2]]), M([[c, -c], [-c, c]]),
                            M([[k1 + k2, -k2], [-k2, k2 + k3]])),
        "eq. 4.7": lambda: M([[M1 * s**2 + c * s + (k1 + k2), -c * s - k2],
                              [-c * s - k2, M2 * s**2 + c * s + (k2 + k3)]]),
        "eq. 4.8 first line": lambda: ((M1 * s**2 + c * s + (k1 + k2))
                                       * (M2 * s**2 + c * s + (k2 + k3)) - (c * s - k2)**2),
        "eq. 4.8 coefficients": coefficients,
        "eq. 4.8 second line": lambda: sum(x * s**(4 - i) for i, x in enumerate(coefficients())),
        "eq. 4.9": lambda: M([[(M1 * s**2 + c_1 * s + (k1 + k2)) / Den, (-c * s - k2) / Den],
                              [(-c * s - k2) / Den, (M2 * s**2 - c_4 * s + (k2 + k3)) / Den]]),
        # A (eq. 4.16a), B (eq. 4.13, 4.16b), C (eq. 4.17a), D (eq. 4.15, 4.17b)
        "eq. 4.16": lambda: (M([[0, 1, 0, 0], [-(k1 + k2) / M1, -c / M1, k2 / M1, c / M1],
                                [0, 0, 0, 1], [k2 / M2, c / M2, -(k2 + k3) / M2, -c / M2]]),
                             M([[0, 0], [-F1 / M1, 0], [0, 0], [0, F2 / M2]]),
                             M([[1, 0, 0, 0], [0, 0, 1, 0]]), M([[0], [0]])),
        "eq. 4.24": lambda: 2 * sp.exp(sigma * t) * a,      # 2 e^{sigma t} Re(x), x = a + j b
        "eq. 4.28": lambda: sp.simplify(sp.im(sp.exp(sp.I * w * t + phi))),
        "eq. 4.40": lambda: (M([[m, 0], [0, m]]), M([[4 * k, -3 * k], [-3 * k, k]])),
        "eq. 4.44": lambda: (M([[0, 1, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1],
                                [0, 0, -w2**2, -2 * z2 * w2]]), M([0, -f1, 0, f2])),
        "eq. 4.45": lambda: sp.eye(4),
        "eq. A.3": lambda: 1 / (M2 * s**2 + k3),
        "eq. A.6": lambda: M([[0, 1, 0], [-k3 / M2, 0, F2 / M2]]),
        "eq. A.7": lambda: M([[1, 0]]) * M([y1, y2]),
        "eq. A.11": lambda: (M([[0, 1], [0, 0]]), M([0, -f2])),
        "Appendix E": riccati_term,
    }
    return forms[key]()
