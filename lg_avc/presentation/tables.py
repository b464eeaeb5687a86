"""Small, deterministic tables for the notebooks (Markdown and plain text).

A :class:`Table` renders as Markdown in JupyterLab and as aligned plain text
elsewhere (and in nbval's comparison), with every number formatted by an
explicit format specification so that outputs are stable.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence

from lg_avc import assumptions
from lg_avc.core.validation import anything, checked, choice, optional, reject, sequence, text

__all__ = ["format_value", "Table", "choices_table"]

#: Notebooks the register of assumptions names.
_NOTEBOOKS = tuple(sorted({n for a in assumptions.REGISTER for n in a.notebooks}))


def _is_zero(text: str) -> bool:
    try:
        return float(text.rstrip("%")) == 0.0
    except ValueError:
        return False


@checked(value=anything('a value to print'), spec=text(nonempty=False))
def format_value(value, spec: str = ".4g") -> str:
    """Format one cell: numbers with ``spec``, ``None`` as an em dash, the rest as ``str``.

    A spec ``"<FLOOR:SPEC"`` (for example ``"<1e-10:.1e"``) prints numbers whose
    magnitude is below ``FLOOR`` as ``"< FLOOR"``: for residuals and cancelled
    amplitudes that are zero up to rounding, whose digits would change from
    one machine to another.
    """
    if spec.startswith("<"):
        floor_text, _, spec = spec[1:].partition(":")
        spec = spec or ".4g"
        if isinstance(value, (int, float, complex)) or hasattr(value, "__float__"):
            if not isinstance(value, bool) and abs(value) < float(floor_text):
                return f"< {floor_text}"
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, complex):
        real, imag = format_value(value.real, spec), format_value(abs(value.imag), spec)
        sign = "-" if value.imag < 0 and format_value(value.imag, spec) != imag else "+"
        return f"{real} {sign} {imag}j"
    if isinstance(value, numbers.Integral) and spec.endswith("d"):
        return f"{int(value):{spec}}"
    if isinstance(value, (int, float)) or hasattr(value, "__float__"):
        x = float(value)
        if math.isinf(x):
            return "∞" if x > 0 else "-∞"
        if math.isnan(x):
            return "n/a"
        text = f"{x:{spec}}"
        return f"{0.0:{spec}}" if _is_zero(text) else text  # a zero is printed one way: no "-0.000"
    return str(value)


@checked(
    header=sequence(text(nonempty=False)),
    rows=sequence(sequence(anything('a cell value'), nonempty=False), nonempty=False),
    formats=optional(sequence(text(nonempty=False))),
    title=optional(text()),
)
class Table:
    """A titled table of rows.

    Parameters
    ----------
    header : sequence of str
    rows : sequence of sequences
    formats : sequence of str, optional
        One format spec per column for numeric cells (default ``".4g"``).
    title : str, optional
    """

    def __init__(self, header: Sequence[str], rows: Sequence[Sequence], formats=None,
                 title: str | None = None):
        self.header = list(header)
        self.formats = list(formats) if formats is not None else [".4g"] * len(self.header)
        if len(self.formats) != len(self.header):
            reject("Table", "formats", f"one format per column ({len(self.header)})", formats)
        for row in rows:
            if len(row) != len(self.header):
                reject("Table", "rows", f"rows of {len(self.header)} cells (one per column)", row)
        self.cells = [[format_value(v, f) for v, f in zip(row, self.formats)] for row in rows]
        self.title = title

    def _repr_markdown_(self) -> str:
        esc = [[c.replace("|", "\\|") for c in row] for row in [self.header] + self.cells]
        lines = [f"**{self.title}**", ""] if self.title else []
        lines.append("| " + " | ".join(esc[0]) + " |")
        lines.append("|" + "|".join("---" for _ in self.header) + "|")
        lines += ["| " + " | ".join(row) + " |" for row in esc[1:]]
        return "\n".join(lines)

    def __repr__(self) -> str:
        widths = [max(len(r[i]) for r in [self.header] + self.cells) for i in range(len(self.header))]
        fmt = lambda row: "  ".join(c.ljust(w) for c, w in zip(row, widths)).rstrip()
        lines = [self.title] if self.title else []
        lines += [fmt(self.header), fmt(["-" * w for w in widths])] + [fmt(r) for r in self.cells]
        return "\n".join(lines)



@checked(notebook=choice(_NOTEBOOKS))
def choices_table(notebook: str) -> Table:
    """The choices a notebook makes where the thesis is silent, from :mod:`lg_avc.assumptions`.

    Parameters
    ----------
    notebook : str
        The notebook's file stem, for example ``"04_modeling_and_simulation"``.
    """
    entries = assumptions.for_notebook(notebook)
    return Table(["input", "thesis", "chosen here", "why"],
                 [[a.topic, a.thesis, a.choice, a.reason or "—"] for a in entries],
                 formats=["s"] * 4, title="Choices where the thesis is silent (lg_avc.assumptions)")
