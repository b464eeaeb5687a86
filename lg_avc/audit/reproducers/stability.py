"""Ledger reproducers of the stability claims: the abstract's real right-half-plane
pole, and the "no pole in the right half plane" of sections 4.2.3 and 7.3.

The abstract's pole has two candidate sources, each a registered hypothesis:
eq. 4.8 coded as printed (``rhp_eq_4_8``) and the indefinite stiffness matrix
of eq. 4.40 (``rhp_eq_4_40``); both predict exactly one real positive pole.
"""

from __future__ import annotations

import numpy as np

from lg_avc.audit.errata.consequences import eq_4_40_state_eigenvalues, rhp_verdict
from lg_avc.audit.reproduction import Explanation, Reproduction

__all__ = ["REPRODUCERS"]


def _counts_note(rows, field: str) -> str:
    return ", ".join(f"{r['case']}: {r[field]}" for r in rows)


def _eq_4_40_real_rhp() -> int:
    eig = eq_4_40_state_eigenvalues()
    scale = float(np.max(np.abs(eig)))
    return int(np.sum((np.abs(eig.imag) <= 1e-9 * scale) & (eig.real > 1e-9 * scale)))


def _reproduce_abstract(pv) -> Reproduction:
    rows = rhp_verdict()
    derived = max(r["derived_real_rhp"] for r in rows)
    printed = max(r["printed_real_rhp"] for r in rows)
    return Reproduction(
        float(derived), 0.0,
        (Explanation("characteristic polynomial coded as printed in eq. 4.8 (constant term "
                     "(k1 + k2)(k2 - k3) - k2^2)", float(printed), "rhp_eq_4_8"),
         Explanation("the modal section's stiffness matrix eq. 4.40, k [[4, -3], [-3, 1]] "
                     "(det -5 k^2), undamped", float(_eq_4_40_real_rhp()), "rhp_eq_4_40")),
        note=(f"real RHP poles of the derived model ({_counts_note(rows, 'derived_real_rhp')}); "
              f"of the printed eq. 4.8 ({_counts_note(rows, 'printed_real_rhp')})"),
    )


def _reproduce_no_rhp(pv) -> Reproduction:
    rows = rhp_verdict()
    return Reproduction(float(max(r["derived_rhp"] for r in rows)), 0.0,
                        note=f"RHP poles of the derived model ({_counts_note(rows, 'derived_rhp')})")


#: Reproducers for ledger rows owned by the audit (see lg_avc.audit.reproduction).
REPRODUCERS: dict = {
    "abstract.all.rhp_real_poles": _reproduce_abstract,
    "section_4_2_3.all.rhp_poles": _reproduce_no_rhp,
    "section_7_3.all.rhp_poles": _reproduce_no_rhp,
}
