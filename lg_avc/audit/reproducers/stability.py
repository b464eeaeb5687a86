"""Ledger reproducers of the stability claims: the abstract's real right-half-plane
pole and section 7.3's "no presence of RHP".
"""

from __future__ import annotations

from lg_avc.audit.errata.consequences import rhp_verdict
from lg_avc.audit.reproduction import Explanation, Reproduction

__all__ = ["REPRODUCERS"]


def _counts_note(rows, field: str) -> str:
    return ", ".join(f"{r['case']}: {r[field]}" for r in rows)


def _reproduce_abstract(pv) -> Reproduction:
    rows = rhp_verdict()
    derived = max(r["derived_real_rhp"] for r in rows)
    printed = max(r["printed_real_rhp"] for r in rows)
    return Reproduction(
        float(derived), 0.0,
        (Explanation("characteristic polynomial coded as printed in eq. 4.8 (constant term "
                     "(k1 + k2)(k2 - k3) - k2^2)", float(printed)),),
        note=(f"real RHP poles of the derived model ({_counts_note(rows, 'derived_real_rhp')}); "
              f"of the printed eq. 4.8 ({_counts_note(rows, 'printed_real_rhp')})"),
    )


def _reproduce_section_7_3(pv) -> Reproduction:
    rows = rhp_verdict()
    return Reproduction(float(max(r["derived_rhp"] for r in rows)), 0.0,
                        note=f"RHP poles of the derived model ({_counts_note(rows, 'derived_rhp')})")


#: Reproducers for ledger rows owned by the audit (see lg_avc.audit.reproduction).
REPRODUCERS: dict = {
    "abstract.all.rhp_real_poles": _reproduce_abstract,
    "section_7_3.all.rhp_poles": _reproduce_section_7_3,
}

