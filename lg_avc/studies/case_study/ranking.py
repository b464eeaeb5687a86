"""Which driven force is "most suitable"? The LG response after AVC of each case
by several measures, and the driven forces ranked by each.
"""

from __future__ import annotations

import dataclasses

import control as ct
import numpy as np

from lg_avc.assumptions import RANKING_TIE
from lg_avc.core.avc import INPUT_SCALINGS, avc_state_space, before_avc_state_space
from lg_avc.core.frequency import frequency_response, magnitude_db
from lg_avc.core.parameters import CASE_RULE, CASES, AVCParameters, get_case
from lg_avc.core.resonance import (
    antiresonance_frequencies,
    peak_search,
    resonance_frequencies,
)
from lg_avc.core.validation import (
    NONNEGATIVE,
    checked,
    choice,
    optional,
    sequence,
    text,
    unchanged,
)
from lg_avc.studies.case_study.features import feature_bands

__all__ = ["CaseResponse", "case_response", "RANKING_METRICS", "Ranking", "rank_driven_forces"]


@dataclasses.dataclass(frozen=True)
class CaseResponse:
    """The LG response ``z22`` of one driven force, after and before AVC.

    Magnitudes in dB re 1 m per unit input (``input_scaling="thesis"``: the
    unit input is the Table 4.1 force) or re 1 m/N (``"newton"``).

    Attributes
    ----------
    case : str
    lm_resonance, lg_resonance : float
        ``|lambda|`` of the LM-dominated (first) and LG-dominated (second)
        mode, rad/s.
    antiresonance : float
        ``|z|`` of the zero of ``z22``, rad/s.
    lm_peak_db, lg_peak_db : float
        True peaks of ``|z22|`` at the two resonances, dB.
    rms_db : float
        ``20 log10`` of the H2 norm of ``z22`` (RMS displacement under a unit
        white-noise input, all frequencies; dB re 1 m (rad/s)^1/2 per unit input).
    operating_frequency : float
        ``2 pi / cycle_time``, rad/s: the rate of the PRA force.
    before_op_db, after_op_db : float
        ``|z2/F2|`` before AVC (eq. A.3) and ``|z22|`` after, at the operating
        frequency, dB.
    before_op, after_op : float
        The same as amplitudes, m per unit input.
    both_op_db : float
        ``|z21 + z22|`` at the operating frequency, dB: the LG response with
        the LM force applied too, at the same unit input (``F1`` acting as
        ``-F1``, eq. 4.1). ``z22`` alone (the tables) leaves the LM force out.
    """

    case: str
    lm_resonance: float
    lg_resonance: float
    antiresonance: float
    lm_peak_db: float
    lg_peak_db: float
    rms_db: float
    operating_frequency: float
    before_op_db: float
    after_op_db: float
    before_op: float
    after_op: float
    both_op_db: float

    @property
    def avc_change_db(self) -> float:
        """After minus before AVC at the operating frequency, dB (negative = AVC helps)."""
        return self.after_op_db - self.before_op_db

    @property
    def op_ratio(self) -> float:
        """Operating frequency over the LG resonance."""
        return self.operating_frequency / self.lg_resonance


@checked(case=unchanged(CASE_RULE), input_scaling=choice(INPUT_SCALINGS), name=optional(text()))
def case_response(case: AVCParameters | str, input_scaling: str = "thesis",
                  name: str | None = None) -> CaseResponse:
    """Resonances, peaks, RMS and operating-point response of ``z22`` for one case.

    Parameters
    ----------
    case : str or AVCParameters
        Needs ``cycle_time`` (for the operating frequency).
    input_scaling : {"thesis", "newton"}
    name : str, optional
        Label (default the case name, or "custom").
    """
    p = get_case(case)
    label = name or (case if isinstance(case, str) else "custom")
    full = avc_state_space(p, input_scaling)
    sys = full[1, 1]
    before = before_avc_state_space(p, input_scaling)
    w1, w2 = resonance_frequencies(sys)
    (wz,) = antiresonance_frequencies(sys)
    bands = feature_bands(sys, "6.2")
    lm = peak_search(sys, bands["lm_pole"], "max")
    lg = peak_search(sys, bands["lg_pole"], "max")
    w_op = p.operating_frequency
    after = float(np.abs(frequency_response(sys, [w_op], 0, 0))[0])
    bef = float(np.abs(frequency_response(before, [w_op], 0, 0))[0])
    both = float(np.abs(frequency_response(full, [w_op])[1, :, 0].sum()))
    return CaseResponse(label, float(w1), float(w2), float(wz), lm.magnitude_db,
                        lg.magnitude_db, float(magnitude_db(np.asarray(ct.norm(sys, 2)))),
                        w_op, float(magnitude_db(np.asarray(bef))),
                        float(magnitude_db(np.asarray(after))), bef, after,
                        float(magnitude_db(np.asarray(both))))


#: Ranking criteria: attribute -> (words, True if a higher value is better).
RANKING_METRICS = {
    "lg_resonance": ("LG resonance frequency (thesis: 'resonance happens after')", True),
    "lg_peak_db": ("LG-mode peak of |z22|", False),
    "lm_peak_db": ("LM-mode peak of |z22| (the largest LG response)", False),
    "rms_db": ("RMS of z22 over all frequencies (H2 norm)", False),
    "after_op_db": ("|z22| at the operating frequency 2π/cycle time", False),
    "avc_change_db": ("change of |z22| by AVC at the operating frequency", False),
    "both_op_db": ("|z21 + z22| at the operating frequency (F1 applied too)", False),
}


_METRIC = choice(tuple(RANKING_METRICS))


@dataclasses.dataclass(frozen=True)
class Ranking:
    """Driven forces ordered by each criterion of :data:`RANKING_METRICS`.

    Attributes
    ----------
    responses : tuple of CaseResponse
    orders : dict
        Criterion -> tuple of groups of cases, best first; a group holds
        cases that tie (within ``tie_db`` dB, or ``tie_rel`` relative for
        frequencies).
    input_scaling : str
    """

    responses: tuple[CaseResponse, ...]
    orders: dict[str, tuple[tuple[str, ...], ...]]
    input_scaling: str

    @checked(metric=_METRIC)
    def best(self, metric: str) -> tuple[str, ...]:
        """The case(s) ranked first by ``metric``."""
        return self.orders[metric][0]

    @checked(metric=_METRIC)
    def order_text(self, metric: str) -> str:
        """E.g. ``"5BM > 3BM = 3BC"``."""
        return " > ".join(" = ".join(group) for group in self.orders[metric])


@checked(
    cases=sequence(unchanged(CASE_RULE)),
    input_scaling=choice(INPUT_SCALINGS),
    tie_db=NONNEGATIVE,
    tie_rel=NONNEGATIVE,
)
def rank_driven_forces(cases=CASES, input_scaling: str = "thesis", tie_db: float = RANKING_TIE.value,
                       tie_rel: float = 1e-6) -> Ranking:
    """Rank the driven forces by the LG response after AVC (section 6.2).

    Two cases tie for a dB criterion if they differ by less than ``tie_db``
    (0.05 dB: well below anything a reader of a Bode plot can see, above the
    effect of Table 4.1's rounding), for the frequency criterion if they differ
    by less than ``tie_rel`` relative.
    """
    responses = tuple(case_response(c, input_scaling) for c in cases)
    orders = {}
    for metric, (_, higher) in RANKING_METRICS.items():
        ranked = sorted(responses, key=lambda r: getattr(r, metric), reverse=higher)
        groups: list[list[str]] = []
        last = None
        for r in ranked:
            v = getattr(r, metric)
            same = last is not None and (
                abs(v - last) <= (tie_rel * abs(last) if metric == "lg_resonance" else tie_db))
            if same:
                groups[-1].append(r.case)
            else:
                groups.append([r.case])
                last = v
        orders[metric] = tuple(tuple(g) for g in groups)
    return Ranking(responses, orders, input_scaling)
