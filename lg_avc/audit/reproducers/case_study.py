"""Ledger reproducers of Tables 6.1 and 6.2, one per printed cell.

The model's value is the exact frequency (|pole| or |zero|) of a frequency
cell and the true extremum of a magnitude cell; the named hypotheses are
``matlab_grid`` (the plotted extremum on MATLAB's grid, model as printed) and,
for the Table 6.2 magnitudes, ``table_6_2_model`` (the same grid with the
model of the last of :data:`lg_avc.audit.case_study.hypotheses.HYPOTHESES`).
The intermediate steps of that cumulative hypothesis are listed as readings
tried, unnamed.
"""

from __future__ import annotations

import math

from lg_avc.audit.case_study.cells import compare_cell, sibling_frequency
from lg_avc.audit.case_study.grid import TABLE_PREFIX, matlab_grid
from lg_avc.audit.case_study.hypotheses import HYPOTHESES
from lg_avc.audit.printed import PrintedValue, printed_values
from lg_avc.audit.reproduction import Explanation, Reproduction
from lg_avc.core.validation import checked, instance

__all__ = ["reproduce_table_cell", "REPRODUCERS"]


def _fmt_db(x: float) -> str:
    return "unbounded" if math.isinf(x) else f"{x:.4f} dB"


@checked(pv=instance(PrintedValue))
def reproduce_table_cell(pv: PrintedValue) -> Reproduction:
    """Ledger reproducer for one cell of Table 6.1 or 6.2 (see the module docstring)."""
    c = compare_cell(pv)
    grid = matlab_grid()
    kind = "dip" if c.feature == "LG zero" else "peak"
    point = f"{grid} point {c.grid_index}"
    if c.quantity == "frequency":
        explanations = (
            Explanation(f"frequency of the true {kind} of |z22|", c.peak_frequency),
            Explanation(f"plotted {kind} on MATLAB's grid {point} (data tip, 4 digits)", c.grid,
                        "matlab_grid"),
        )
        note = f"exact |{'z' if kind == 'dip' else 'λ'}| of the model"
        return Reproduction(c.exact, c.tolerance, explanations, note=note)
    w_printed = sibling_frequency(pv.key)
    explanations = [
        Explanation(f"model read at the printed {w_printed:g} rad/s", c.at_printed),
        Explanation(f"plotted {kind} on MATLAB's grid {point} (data tip, 4 digits), "
                    "model as printed", c.grid, "matlab_grid"),
    ]
    last = len(HYPOTHESES) - 1
    for i, (h, (_, value)) in enumerate(zip(HYPOTHESES, c.hypotheses)):
        explanations.append(Explanation(f"plotted {kind} on {point} with {h.summary(c.case)}",
                                        value, "table_6_2_model" if i == last else None))
    explanations.sort(key=lambda e: e.hypothesis is None)      # the named ones first
    note = f"true {kind} of the model: {_fmt_db(c.exact)} at {c.peak_frequency:.5f} rad/s"
    return Reproduction(c.exact, c.tolerance, tuple(explanations), note=note)


#: Ledger reproducers: every cell of Tables 6.1 and 6.2.
REPRODUCERS = {pv.key: reproduce_table_cell
               for prefix in TABLE_PREFIX.values() for pv in printed_values(prefix)}
