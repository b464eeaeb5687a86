"""Every claim sentence of the abstract and of sections 7.3 to 7.6, and the chapter
summaries they rest on (sections 4.5 and 6.2), each with the evidence that decides it.

The sentences are quoted verbatim (:data:`CLAIMS`); each names an evidence function of
:mod:`lg_avc.audit.claims.evidence`, which computes its numbers from the model, the
studies and the audit, and
:func:`lg_avc.audit.claims.verdicts.verdict` turns them into a verdict.
:func:`claim_verdicts` evaluates them all (once per process).
"""

from __future__ import annotations

import csv
import functools
import io

from lg_avc.audit.claims.evidence import EVIDENCE as E
from lg_avc.audit.claims.evidence import not_checkable, recomputed
from lg_avc.audit.claims.verdicts import Claim, ClaimVerdict, judge_claim
from lg_avc.core.parameters import CASES
from lg_avc.core.validation import checked, instance, optional, sequence

__all__ = ["CLAIMS", "claim_verdicts", "claims_csv"]

_NB04, _NB05, _NB06 = ("04_modeling_and_simulation", "05_quarter_car_validation", "06_case_study")


#: Every claim, in thesis order.
CLAIMS: tuple[Claim, ...] = (
    Claim("abstract_vibration_source", "Abstract",
          "The unbalanced forces provide an undesirable impact force acting on the engine block, "
          "causing the engine to vibrate.",
          not_checkable("it is the model's premise (the impact force is its input, section 3.3)")),
    Claim("abstract_importance", "Abstract",
          "The control of vibration for the LG becomes crucial, because proper vibration controls "
          "maintain a consistent electricity output and maximize the efficiency of the engine.",
          not_checkable("there is no electrical or efficiency model (Appendix B is qualitative)")),
    Claim("abstract_proposal", "Abstract",
          "Current work proposed using a linear motor (LM) to create an anti-phase momentum into the "
          "system to counter the impact forces created by PRA.", E["proposal"]),
    Claim("abstract_instability", "Abstract",
          "Simulation shows the system instability characteristics, the time and frequency "
          "responses for LG.", E["instability"]),
    Claim("abstract_rhp_pole", "Abstract",
          "The results showed the existence of a real pole at the right hand side of complex plane "
          "which contribute to the system instability.", E["rhp"]),
    Claim("abstract_time_response", "Abstract",
          "The non-proportional damped time response obtained using state-space approach shows the "
          "overall interaction between mass forcer and PRA decreased with respect to time.",
          E["decay"]),
    Claim("abstract_resonance", "Abstract",
          "The frequency responses showed that with the application of active vibration "
          "cancellation, the resonance can be delayed and the magnitude of the resonance can be "
          "reduced.", E["resonance"]),
    Claim("abstract_validation", "Abstract",
          "A lumped-mass quarter car suspension model is used for validation.", E["validation"]),
    Claim("abstract_case_study", "Abstract",
          "Case study is carried out to decide the best available driven forces that drive the LG.",
          recomputed("driven forces ranked by the case study (section 6.6)", float(len(CASES)),
                      f"{_NB06}, section 6.6")),
    Claim("abstract_conclusion", "Abstract",
          "The conclusion of current study showed that with proper vibration control for the LG, "
          "the vibration level of LG can be reduced to a desirable level while maintaining the "
          "optimum operating conditions.", E["desirable_level"]),
    Claim("sec4_5_tf_forces", "Section 4.5",
          "Frequency response obtained using transfer function approach is not considered, because "
          "the method does not consider the amount and direction of applied force.",
          E["tf_forces"]),
    Claim("sec4_5_state_space", "Section 4.5",
          "State-space is more suitable approach because it meets objective of present study "
          "without idealization of the model.", E["same_model"]),
    Claim("sec6_2_3bm", "Section 6.2",
          "LG operates better on 3BM rather than 3BC because the combustion process is very hard to "
          "control.", E["three_bm"]),
    Claim("sec6_2_5bm", "Section 6.2",
          "Among the driven forces, 5BM is the more suitable. The resonance for 5BM happens after "
          "3BM and 3BC, with much more negative magnitudes are obtained.", E["five_bm"]),
    Claim("sec7_3_methods", "Section 7.3",
          "The pole-zero plots and root locus plots are obtained using transfer function approach.",
          recomputed("pole-zero maps and root loci recomputed from the transfer matrix (Figures "
                      "4.3-4.5)", 3.0, f"{_NB04}, sections 4.2.3, 4.2.4")),
    Claim("sec7_3_stable", "Section 7.3",
          "Transfer function approach does not consider the magnitude and direction of available "
          "forces, the system is stable initially.", E["stable"]),
    Claim("sec7_3_no_rhp", "Section 7.3",
          "No presence of RHP, with all the 'poles' and 'zeros' are on the left hand side of the "
          "complex plane.", E["no_rhp"]),
    Claim("sec7_3_two_responses", "Section 7.3",
          "Two types of time responses are obtained; proportional and non-proportional damped time "
          "response.", recomputed("time responses recomputed (complex modes, Figures 4.9, 4.10; "
                                   "proportional, Figures 4.13, 4.14)", 2.0,
                                   f"{_NB04}, sections 4.3.4, 4.4.7")),
    Claim("sec7_3_time_response", "Section 7.3",
          "The non-proportional damped time response showed the interactions of masses LM and LG, "
          "with the overall amplitude of the interactions reduced after the application of AVC.",
          E["decay"]),
    Claim("sec7_3_proportional", "Section 7.3",
          "As for the proportional damped time responses, some contradictions to the mathematical "
          "modeling are appealing. Thus, the non-proportional damped time response is a more "
          "relevant approach.", E["proportional"]),
    Claim("sec7_3_four_functions", "Section 7.3",
          "Frequency responses are obtained using all approaches derived in four distinct transfer "
          "functions.", recomputed("entries of the 2x2 transfer matrix recomputed for the three "
                                    "approaches (Figures 4.7, 4.11, 4.15)", 4.0,
                                    f"{_NB04}, sections 4.2.5, 4.3.5, 4.4.8")),
    Claim("sec7_3_lg_focus", "Section 7.3",
          "However, only the function that represents the LG is focused.",
          recomputed("features of z22 recomputed (Tables 6.1, 6.2)", 24.0, f"{_NB06}")),
    Claim("sec7_3_phase", "Section 7.3",
          "The frequency responses showed that with the application of AVC more consistent of phase "
          "is achieved", E["phase"]),
    Claim("sec7_3_magnitude", "Section 7.3",
          "and the magnitude of resonance is reduced with delay.", E["resonance"]),
    Claim("sec7_3_state_space", "Section 7.3",
          "State-space approach is selected as a more suitable and relevant approach compare to "
          "other two methods.", E["same_model"]),
    Claim("sec7_3_validation", "Section 7.3",
          "Lumped-mass quarter car suspension model is selected for validation purpose.",
          E["validation"]),
    Claim("sec7_3_three_models", "Section 7.3",
          "Three literatures using different methods are evaluated for validation.",
          recomputed("quarter-car models rebuilt from their equations of motion ([44], [45], [46])",
                      3.0, f"{_NB05}")),
    Claim("sec7_3_similar_results", "Section 7.3",
          "By using the parameters highlighted in the literatures, similar results are achieved with "
          "minor differences due to different approaches.", E["chapter_5"]),
    Claim("sec7_3_limited_stroke", "Section 7.3",
          "The case studies examined the LG under motoring limited stroke.",
          recomputed("driven forces of the case study (3BM, 5BM, 3BC)", float(len(CASES)),
                      f"{_NB06}")),
    Claim("sec7_3_case_study", "Section 7.3",
          "The results showed that with the appropriate AVC applied to the LG, the resonance can be "
          "delayed and the magnitude of the resonance also can be reduced.", E["resonance"]),
    Claim("sec7_3_5bm", "Section 7.3",
          "The drive force, 5BM offers the optimum operating conditions for LG under motoring "
          "limited stroke.", E["five_bm"]),
    Claim("sec7_4_detailed_model", "Section 7.4",
          "A more detailed and specific mathematical modeling should be used.",
          E["detailed_model"]),
    Claim("sec7_4_optimal_control", "Section 7.4",
          "For enhancement, instead of state-space approach, optimal control law or robust control "
          "theory can be applied.", E["optimal_control"]),
    Claim("sec7_4_experiments", "Section 7.4",
          "If possible, experimental works should be carried out to test the effectiveness of AVC "
          "for LG.", not_checkable("there is no experiment to compare with (section 7.5)")),
    Claim("sec7_5_data", "Section 7.5",
          "The lack of real experimental data and related literatures to prove the AVC for LG cause "
          "the difficulty to validate the simulation results.", E["data"]),
    Claim("sec7_6_review", "Section 7.6",
          "The review of literature highlighted the importance of active vibration control in "
          "structure and machinery.", not_checkable("a statement about the literature (Chapter II)")),
    Claim("sec7_6_literature", "Section 7.6",
          "However the literature does not show any related vibration control for free-piston "
          "linear generator engine.", not_checkable("a statement about the literature (Chapter II)")),
    Claim("sec7_6_investigation", "Section 7.6",
          "Present study makes use of some fundamental control approach to investigate the active "
          "vibration control for a free-piston linear generator engine.", E["investigation"]),
    Claim("sec7_6_documented", "Section 7.6",
          "The works conducted still has not been documented yet.",
          not_checkable("a statement about publication")),
)


@functools.lru_cache(maxsize=None)
def _verdicts() -> tuple[ClaimVerdict, ...]:
    return tuple(judge_claim(c) for c in CLAIMS)


def claim_verdicts() -> tuple[ClaimVerdict, ...]:
    """Every claim of :data:`CLAIMS` with its evidence and verdict (computed once per process)."""
    return _verdicts()


_COLUMNS = ("key", "location", "claim", "verdict", "quantity", "value", "unit", "criterion",
            "caveat", "evidence in")


@checked(verdicts=optional(sequence(instance(ClaimVerdict), nonempty=False)))
def claims_csv(verdicts=None) -> str:
    """The claim table as CSV text (numbers to 4 significant digits, ``\\n`` line ends)."""
    verdicts = claim_verdicts() if verdicts is None else verdicts
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(_COLUMNS)
    for v in verdicts:
        e = v.evidence
        value = "" if e.value is None else f"{e.value:.4g}"
        writer.writerow([v.claim.key, v.claim.location, v.claim.text, v.verdict, e.quantity, value,
                         e.unit, e.criterion, e.caveat, e.where])
    return buffer.getvalue()
