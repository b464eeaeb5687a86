"""Small, deterministic tables for the notebooks (Markdown and plain text).

A :class:`Table` renders as Markdown in JupyterLab and as aligned plain text
elsewhere (and in nbval's comparison), with every number formatted by an
explicit format specification so that outputs are stable.

The reproduction ledger and its hypotheses as notebook tables.

Display objects for symbolic results: an erratum's printed and derived forms
(:class:`ErratumReport`) and a list of labelled formulas (:class:`Formulas`),
as Markdown with LaTeX in a notebook and as plain text elsewhere.

The glossary: one sentence per term the notebooks use, in one place.

:data:`GLOSSARY` maps each term to its definition; ``notebooks/00_index.ipynb``
renders it (:func:`glossary_markdown`) under the heading "Glossary", and every
notebook links there. A test checks that every term of :data:`GLOSSARY` a notebook
uses is defined and that every notebook links to the glossary.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Iterable, Sequence
from collections.abc import Sequence

from lg_avc.audit.errata import Confirmation, Erratum, differs, latex, plain_text, shown_latex, shown_text
from lg_avc.audit.ledger import HypothesisEntry, LEDGER_CATEGORIES, LedgerRow, STRENGTH_MEANINGS, category_counts, status_counts
from lg_avc.audit.reproduction import STATUSES
from lg_avc.core.validation import anything, checked, choice, instance, integer, optional, pair, reject, sequence, text
from lg_avc import assumptions

__all__ = ["format_value", "Table", "choices_table", "CHAPTER_ORDER", "ledger_table", "status_table", "strength_table", "hypotheses_table", "strength_meanings_table", "ErratumReport", "Formulas", "GLOSSARY", "glossary_markdown", "GLOSSARY_LINK"]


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


#: The thesis order of the ledger's chapters (others follow in order of appearance).
CHAPTER_ORDER = ("Abstract", "III", "IV", "V", "VI", "VII", "Appendix A")


def _short(text: str, width: int | None) -> str:
    if width is None or len(text) <= width:
        return text
    return text[: width - 1].rstrip() + "…"


def _admits(row: LedgerRow) -> str:
    if row.admits is None:
        return ""
    return f"[{row.admits[0]:.4g}, {row.admits[1]:.4g}]"


@checked(
    rows=sequence(instance(LedgerRow), nonempty=False),
    title=optional(text()),
    reason_width=optional(integer(ge=2)),
)
def ledger_table(rows: Iterable[LedgerRow], title: str | None = None,
                 reason_width: int | None = None) -> Table:
    """The ledger rows as a :class:`lg_avc.presentation.tables.Table` for a notebook.

    Parameters
    ----------
    rows : iterable of LedgerRow
    title : str, optional
    reason_width : int, optional
        Truncate reasons to this many characters (with an ellipsis); the
        CSV always holds the full reason.
    """
    return Table(
        ["location", "case", "quantity", "printed", "reproduced", "explained", "unit",
         "tolerance", "admits", "status", "hypothesis", "reason"],
        [[r.location, r.case, r.quantity, r.printed, r.reproduced,
          None if math.isnan(r.explained) else r.explained, r.unit,
          None if math.isnan(r.tolerance) else r.tolerance, _admits(r), r.status,
          r.hypothesis, _short(r.reason, reason_width)] for r in rows],
        formats=["s", "s", "s", ".6g", ".6g", ".6g", "s", ".2g", "s", "s", "s", "s"],
        title=title,
    )


@checked(
    rows=sequence(instance(LedgerRow), nonempty=False),
    by=choice(('chapter', 'location', 'case', 'unit', 'status')),
    title=optional(text()),
)
def status_table(rows: Iterable[LedgerRow], by: str = "chapter", title: str | None = None) -> Table:
    """:func:`status_counts` as a table, with a total row."""
    counts = status_counts(rows, by)
    body = [[group] + [c[s] for s in STATUSES] + [sum(c.values())] for group, c in counts.items()]
    total = ["total"] + [sum(c[s] for c in counts.values()) for s in STATUSES]
    body.append(total + [sum(total[1:])])
    return Table([by] + list(STATUSES) + ["rows"], body,
                 formats=["s"] + ["d"] * (len(STATUSES) + 1), title=title)


_BY = choice(("chapter", "location", "case", "unit", "status"))
_ENTRIES = sequence(instance(HypothesisEntry), nonempty=False)


@checked(rows=sequence(instance(LedgerRow), nonempty=False), entries=_ENTRIES, by=_BY,
         order=optional(sequence(text(), nonempty=False)), title=optional(text()))
def strength_table(rows: Sequence[LedgerRow], entries: Sequence[HypothesisEntry],
                   by: str = "chapter", order: Sequence[str] | None = None,
                   title: str | None = None) -> Table:
    """Rows per status, "explained" split by the strength of its hypothesis, with a total row.

    Only the categories that occur are shown; ``order`` sorts the groups (default: chapters
    in :data:`CHAPTER_ORDER`).
    """
    counts = category_counts(rows, by, entries)
    if order is None:
        rank = {c: i for i, c in enumerate(CHAPTER_ORDER)}
        order = sorted(counts, key=lambda g: rank.get(g, len(rank)))
    groups = list(order)
    used = [c for c in LEDGER_CATEGORIES if any(counts[g][c] for g in groups)]
    body = [[g] + [counts[g][c] for c in used] + [sum(counts[g].values())] for g in groups]
    total = [sum(counts[g][c] for g in groups) for c in used]
    body.append(["total"] + total + [sum(total)])
    return Table([by] + used + ["rows"], body, formats=["s"] + ["d"] * (len(used) + 1),
                 title=title)


@checked(entries=_ENTRIES, title=optional(text()), statement_width=optional(integer(ge=2)))
def hypotheses_table(entries: Sequence[HypothesisEntry], title: str | None = None,
                     statement_width: int | None = None) -> Table:
    """One row per hypothesis: id, strength, how found, choices, what it explains."""
    return Table(
        ["id", "strength", "how found", "discrete choices", "continuous choices", "explains",
         "tried on", "not fitted to", "largest residual (last digits)", "chance fits",
         "rivals", "statement"],
        [[e.id, e.strength, e.hypothesis.how_found, e.hypothesis.discrete_choices,
          e.hypothesis.continuous_choices, len(e.explains), len(e.tried_on), len(e.predictions),
          None if math.isnan(e.largest_residual) else e.largest_residual,
          None if math.isnan(e.chance) else e.chance, ", ".join(e.rivals),
          _short(e.hypothesis.statement, statement_width)] for e in entries],
        formats=["s", "s", "s", "d", "d", "d", "d", "d", ".2g", ".2g", "s", "s"],
        title=title,
    )


@checked(title=optional(text()))
def strength_meanings_table(title: str | None = None) -> Table:
    """What each strength word means (the rule that computes it)."""
    return Table(["strength", "meaning"], [[k, v] for k, v in STRENGTH_MEANINGS.items()],
                 formats=["s", "s"], title=title)


def _lhs(lhs: str) -> str:
    """``lhs = `` (or ``lhs `` if it already ends in a relation)."""
    if not lhs:
        return ""
    return f"{lhs} " if lhs.rstrip().endswith(("=", r"\iff", ":")) else f"{lhs} = "


@checked(entry=instance(Erratum))
class ErratumReport:
    """Markdown (with LaTeX) and plain-text rendering of one entry."""

    def __init__(self, entry: Erratum):
        self.entry = entry
        self.printed = entry.printed()
        self.derived = entry.derived()
        self.differs = differs(self.printed, self.derived, abs_tol=entry.tolerance)

    def _verdict(self) -> str:
        if isinstance(self.entry, Confirmation):
            return "agrees" if not self.differs else "DIFFERS (the confirmation no longer holds)"
        return "differs" if self.differs else "AGREES (the erratum no longer holds)"

    def _repr_markdown_(self) -> str:
        e = self.entry
        lhs = _lhs(e.lhs)
        return "\n".join([
            f"**{e.location}** ({e.chapter}) — {e.title} &nbsp; `{e.id}`",
            "",
            "Printed:",
            f"$$ {lhs}{shown_latex(self.printed)} $$",
            "Derived:",
            f"$$ {lhs}{shown_latex(self.derived)} $$",
            f"*Re-derived now:* printed {self._verdict()}. *How checked:* {e.check}",
            "",
            f"*Consequence* (impact: **{e.impact}**): {e.consequence}",
        ])

    def __repr__(self) -> str:
        e = self.entry
        return "\n".join([
            f"{e.id}: {e.location} ({e.chapter}) - {e.title}",
            f"  printed: {shown_text(self.printed)}",
            f"  derived: {shown_text(self.derived)}",
            f"  re-derived now: printed {self._verdict()}",
            f"  impact: {e.impact}",
        ])


@checked(
    items=sequence(pair(anything('a label or an expression'), increasing=False), nonempty=False),
    title=text(nonempty=False),
)
class Formulas:
    """A list of labelled sympy expressions: LaTeX in a notebook, text elsewhere.

    Parameters
    ----------
    items : sequence of (str, object)
        Label (LaTeX) and expression.
    title : str, optional
    """

    def __init__(self, items, title: str = ""):
        self.items = [(str(label), value) for label, value in items]
        self.title = title

    def _repr_markdown_(self) -> str:
        lines = [f"**{self.title}**", ""] if self.title else []
        lines += [f"$$ {_lhs(label)}{latex(value)} $$" for label, value in self.items]
        return "\n".join(lines)

    def __repr__(self) -> str:
        lines = [self.title] if self.title else []
        lines += [f"{label}: {plain_text(value)}" for label, value in self.items]
        return "\n".join(lines)


#: The anchor every notebook links to.
GLOSSARY_LINK = "00_index.ipynb#Glossary"

#: Term -> one sentence, in alphabetical order.
GLOSSARY: dict[str, str] = {
    "affine in c": "A quantity that is a constant plus c times another, such as the characteristic"
                   " polynomial Den(s; c) = Den(s; 0) + c N(s); its roots over c are then exactly "
                   "a root locus with gain c.",
    "air spring": "The gas trapped in a cylinder acting as a nonlinear spring on the piston (eq. "
                  "3.1-3.4); it reverses the PRA near each dead centre.",
    "anti-phase mode": "The natural mode in which the LM and the LG move in opposite directions; "
                       "it stretches the damper c and is the better damped of the two.",
    "anti-resonance": "A frequency where a response has a deep minimum because a pair of zeros "
                      "lies close to the imaginary axis; for z22 it is sqrt((k1 + k2)/M1), where "
                      "the LM branch acts as a tuned absorber for the LG.",
    "Bode plot": "Magnitude (in dB) and phase of a frequency response against a logarithmic "
                 "frequency axis.",
    "Bode's sensitivity integral": "For a stable loop whose transfer falls off with relative "
                                   "degree two or more, the integral of log|S(jω)| over frequency "
                                   "is zero: attenuation in one band is paid for by amplification "
                                   "in another.",
    "body bounce": "The low-frequency mode of a quarter car in which the sprung mass moves on the "
                   "suspension spring (about 1 Hz for a car).",
    "collocated": "Said of an actuator that pushes on the same mass whose motion is to be "
                  "controlled (here a counter-force on the engine block itself).",
    "complex mode": "An eigenvector of the first-order state matrix; with non-proportional damping"
                    " its displacement entries have different phases, so the masses do not reach "
                    "their extremes together.",
    "Cramer's rule": "Solving a linear system by ratios of determinants; applied to eq. 4.7 it "
                     "gives every entry of the transfer matrix over the common denominator det(Ms²"
                     " + Cs + K).",
    "cycle rate": "The engine's operating frequency 2π/T, T the time of one piston-rod cycle (0.22"
                  " s for 3BM and 3BC, 0.14 s for 5BM).",
    "damping ratio": "For a pole pair -ζω ± jω sqrt(1 - ζ²), the number ζ: the fraction of "
                     "critical damping; the half-power bandwidth of the resonance is about 2ζω.",
    "data tip": "The marker MATLAB shows on a plotted point with its coordinates, to four "
                "significant digits by default.",
    "dB re 1 m per unit input": "20 log10 of a displacement amplitude in metres per unit input; "
                                "with the thesis's scaling a unit input is the Table 4.1 force, so"
                                " the value of a curve depends on that force.",
    "Den Hartog's optimum": "The damping and tuning of a vibration absorber that make the two "
                            "invariant points of the main mass's response equally high, the "
                            "classic minimax design.",
    "erratum": "A printed equation, matrix or number that differs from what the thesis's own "
               "equations give, recorded with how it was checked and what it changes.",
    "exosystem": "An undamped linear system whose output generates a disturbance (here sinusoids "
                 "at the harmonics of the cycle rate), used to simulate a periodic steady state.",
    "feedforward": "A counter-force computed from the known disturbance (its amplitude and phase "
                   "at each harmonic) rather than from a measured response.",
    "filtered-x LMS": "An adaptive canceller (FXLMS) that adjusts the amplitude and phase of a "
                      "synchronised counter-force by least-mean-squares steps, filtering its "
                      "reference through a model of the secondary path.",
    "forcer": "The moving part of the linear motor (2.9 kg of the LM's 10 kg, section 4.1.4) whose"
              " acceleration produces the counter-force.",
    "H-infinity norm": "The largest gain of a system over frequency, sup |G(jω)|; H-infinity "
                       "design keeps a weighted version of it below a bound γ.",
    "H2 norm": "The root-mean-square output for a unit white-noise input over all frequencies, "
               "sqrt((1/2π) ∫ |G(jω)|² dω); a lightly damped mode dominates it (it grows like "
               "ζ^-1/2).",
    "half-power bandwidth": "The width of a resonance peak where the response is 3 dB below the "
                            "peak, about 2ζω for a lightly damped mode.",
    "in-phase mode": "The natural mode in which the LM and the LG move together; it barely "
                     "stretches the damper c, so its damping ratio is about 1.4e-4 here.",
    "input scaling": "Whether a unit input of the model is 1 N (\"newton\") or the Table 4.1 force "
                     "(\"thesis\", eq. 4.13); it shifts every dB value by 20 log10 F and changes "
                     "nothing else.",
    "internal-model principle": "A feedback loop rejects a persistent disturbance exactly when the"
                                " controller contains a model of the disturbance's generator (here"
                                " an undamped oscillator at the cycle rate).",
    "invariant point": "A frequency at which a response is the same whatever the value of a "
                       "parameter (a damping rate or a feedback gain), so no choice of it can "
                       "change the response there.",
    "Kalman's guaranteed margins": "The margins every LQR loop broken at the plant input has: gain"
                                   " margin from 1/2 to infinity and phase margin of at least 60 "
                                   "degrees.",
    "LQR": "Linear-quadratic regulator: the state feedback that minimises the integral of a "
           "weighted sum of squared states and inputs, from the algebraic Riccati equation.",
    "mass line": "The part of a receptance above every resonance, where it falls like 1/(mω²) and "
                 "the structure responds as a free mass.",
    "mass-normalised mode": "An undamped mode shape φ scaled so that φᵀMφ = 1; then φᵀKφ = ω².",
    "MATLAB grid": "The frequency vector logspace(0, 2, 200) on which every frequency printed in "
                   "Tables 6.1 and 6.2 lies; the tables were read off a plot drawn on it.",
    "modal damping ratio": "The damping ratio a damping matrix gives an undamped mode, "
                           "diag(ΦᵀCΦ)/(2ω) with mass-normalised modes Φ.",
    "modulus margin": "The smallest distance of the loop transfer L(jω) from the critical point "
                      "-1, min |1 + L(jω)|: how far the loop is from instability in any direction.",
    "natural frequency": "The magnitude |λ| of a pole: the undamped frequency of a mode, what "
                         "MATLAB's damp reports.",
    "non-proportional damping": "A damping matrix that the undamped modes do not diagonalise; the "
                                "modes are then complex and the modal equations stay coupled.",
    "phasor": "A complex amplitude X standing for the signal Re(X exp(jωt)).",
    "pole": "A root of a transfer function's denominator; each lightly damped pole pair is a "
            "resonance at its natural frequency |λ|.",
    "proportional damping": "A damping matrix that the undamped modes diagonalise (for example αM "
                            "+ βK), so each mode gets its own damping ratio and stays a real mode.",
    "quasi-static": "Slow enough that inertia does not matter: a response equal to its static "
                    "(zero-frequency) value.",
    "receptance": "Displacement per unit force as a function of frequency, in m/N.",
    "relative degree": "The number of poles minus the number of zeros of a transfer function: how "
                       "fast its gain falls at high frequency.",
    "reproduction ledger": "The table of every number the thesis prints, beside the value the "
                           "model gives and a computed status.",
    "Riccati equation": "The algebraic matrix equation A'S + SA - SBR^-1B'S + Q = 0 whose positive"
                        " solution S gives the LQR gain K = R^-1B'S.",
    "root locus": "The paths of a system's poles as one parameter (a gain, or here the damping "
                  "rate c) varies.",
    "Routh-Hurwitz": "The test that counts right-half-plane roots of a polynomial from its "
                     "coefficients, without solving for the roots.",
    "secondary path": "The dynamics from the canceller's command to the error sensor (LM force to "
                      "z2 here); an adaptive canceller needs its model to within 90 degrees of "
                      "phase.",
    "settling time": "The time after which a response stays within a band (here 2 % of its peak) "
                     "around its final value.",
    "shooting": "Finding the initial state of a periodic steady state by requiring the state after"
                " one period to equal the state at the start.",
    "sprung mass": "The part of a vehicle carried by the suspension (body); the unsprung mass is "
                   "the wheel and axle below it.",
    "state space": "The first-order form x' = Ax + Bu, y = Cx + Du of a linear system; the same "
                   "model as its transfer matrix C(sI - A)^-1 B + D.",
    "suspension travel": "The relative displacement of the sprung and unsprung masses, zs - zu.",
    "TDC": "Top dead centre: the piston position of smallest cylinder volume, where the PRA "
           "reverses.",
    "transmissibility": "The ratio of the force on the base to the force that drives the machine, "
                        "as a function of frequency.",
    "transmitted force": "The force the mounts pass to the base, F_T = k1 z1 + k3 z2 in the model "
                         "of Figure 4.1 (only k1 and k3 touch the base).",
    "tuned vibration absorber": "A small mass on a spring tuned to the excitation frequency, whose"
                                " motion holds the main mass still at that frequency.",
    "tyre deflection": "The compression of the tyre spring, zu - zr (wheel against road).",
    "wheel hop": "The high-frequency mode of a quarter car in which the unsprung mass bounces on "
                 "the tyre (about 10 Hz for a car).",
    "Youla parametrisation": "The description of every controller that stabilises a plant through "
                             "one free stable transfer function Q(s), which makes the closed loop "
                             "affine in Q.",
    "zero": "A root of a transfer function's numerator; a lightly damped zero pair is an "
            "anti-resonance.",
    "zero-order hold": "A digital-to-analogue model that holds each sample constant over the "
                       "sampling interval.",
}


def glossary_markdown() -> str:
    """The glossary as a Markdown list, terms in bold, alphabetical."""
    return "".join(f"- **{term}**: {text}\n"
                   for term, text in sorted(GLOSSARY.items(), key=lambda kv: kv[0].lower()))
