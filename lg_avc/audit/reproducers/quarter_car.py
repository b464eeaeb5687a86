"""Ledger reproducers of Chapter V: the resonance bands of sections 5.1.5 and
5.3.1, the settling-time ratio, and the [45] resonance and displacement range.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from lg_avc.audit.reproduction import Explanation, Reproduction
from lg_avc.studies.quarter_car.claim_quantities import (
    claim_band,
    resonance_45,
    settling_ratio_44,
    step_range_45,
)

__all__ = ["REPRODUCERS"]


def _band_reproducer(model: str, edge: int, default: dict, hypotheses: Sequence[tuple[str, dict]],
                     note: str = "") -> Callable:
    def reproduce(pv) -> Reproduction:
        value = claim_band(model, **default)[edge]
        explanations = tuple(Explanation(reason, claim_band(spec.get("model", model),
                                                            **{k: v for k, v in spec.items()
                                                               if k != "model"})[edge])
                             for reason, spec in hypotheses)
        return Reproduction(value, 1e-6 * abs(pv.value), explanations, note)
    return reproduce


_BAND_NOTE = ("band = smallest interval between powers of ten holding every resonance peak "
              "of |travel / road input|")


_44_STATE_SPACE_HYPOTHESES = (
    ("the thesis's rad/s axis (MATLAB bode) read as Hz", {"unit": "rad/s"}),
    ("rad/s read as Hz, road displacement instead of road velocity as input",
     {"unit": "rad/s", "road": "displacement"}),
    ("unsprung mass 36 kg instead of the printed 360 kg", {"mu": 36.0}),
    ("unsprung mass 36 kg and rad/s read as Hz", {"mu": 36.0, "unit": "rad/s"}),
)


_46_PAPER_HYPOTHESES = (
    ("the paper's curves are active: full-state H2 stand-in, ct = 0",
     {"model": "[46] active", "ct": 0.0}),
    ("passive without tyre damping (ct = 0), the paper's Figure 4 setting", {"ct": 0.0}),
    ("road displacement instead of road velocity as input", {"road": "displacement"}),
)


def _reproduce_settling(pv) -> Reproduction:
    value = settling_ratio_44({"road": "displacement"}, {"road": "velocity"})
    explanations = (
        Explanation("paper with unsprung mass 36 kg, thesis with the printed 360 kg "
                    "(same road-velocity step)",
                    settling_ratio_44({"road": "velocity", "mu": 36.0}, {"road": "velocity"})),
        Explanation("paper 36 kg with a road-displacement step, thesis 360 kg with a "
                    "road-velocity step",
                    settling_ratio_44({"road": "displacement", "mu": 36.0},
                                      {"road": "velocity"})),
    )
    return Reproduction(value, 2.0, explanations,
                        "the paper's settling time is not printed and its optimal control law "
                        "is not given; computed: passive suspension under a road-displacement "
                        "step over a road-velocity step (settling time is set by the slowest "
                        "pole, whatever the input)")


def _reproduce_resonance_45(pv) -> Reproduction:
    value = resonance_45("C")
    return Reproduction(value, pv.value * (1.0 - 10.0 ** -0.5), (),
                        "LQR C, |travel / road displacement|; '≈ 10e2' read as an order of "
                        "magnitude (accepted down to half a decade below 100 rad/s)")


def _reproduce_range_45(edge: int) -> Callable:
    def reproduce(pv) -> Reproduction:
        value = step_range_45(None)[edge]
        lqr_c = step_range_45("C")[edge]
        return Reproduction(value, 0.25, (Explanation("LQR C closed loop", lqr_c),),
                            "eq. 5.17 with Fu = 0 (the thesis's 'state-space approach'), "
                            "suspension travel for a 1 m road step; tolerance = half the 0.5 "
                            "tick spacing implied by the printed range")
    return reproduce


REPRODUCERS: dict[str, Callable] = {
    "section_5_1_5.[44].settling_time_ratio": _reproduce_settling,
    "section_5_1_5.[44].paper_resonance_band_low":
        _band_reproducer("[44] passive", 0, {}, (), _BAND_NOTE + "; Hz, road velocity"),
    "section_5_1_5.[44].paper_resonance_band_high":
        _band_reproducer("[44] passive", 1, {}, (), _BAND_NOTE + "; Hz, road velocity"),
    "section_5_1_5.[44].state_space_resonance_band_low":
        _band_reproducer("[44] passive", 0, {}, _44_STATE_SPACE_HYPOTHESES, _BAND_NOTE),
    "section_5_1_5.[44].state_space_resonance_band_high":
        _band_reproducer("[44] passive", 1, {}, _44_STATE_SPACE_HYPOTHESES, _BAND_NOTE),
    "section_5_2_2.[45].resonance_frequency": _reproduce_resonance_45,
    "section_5_2_2.[45].displacement_min": _reproduce_range_45(0),
    "section_5_2_2.[45].displacement_max": _reproduce_range_45(1),
    "section_5_3_1.[46].paper_resonance_band_low":
        _band_reproducer("[46] passive", 0, {}, _46_PAPER_HYPOTHESES, _BAND_NOTE),
    "section_5_3_1.[46].paper_resonance_band_high":
        _band_reproducer("[46] passive", 1, {}, _46_PAPER_HYPOTHESES, _BAND_NOTE),
    "section_5_3_1.[46].state_space_resonance_band_low":
        _band_reproducer("[46] passive", 0, {}, (), _BAND_NOTE + "; Hz, Table 5.3 as printed"),
    "section_5_3_1.[46].state_space_resonance_band_high":
        _band_reproducer("[46] passive", 1, {}, (), _BAND_NOTE + "; Hz, Table 5.3 as printed"),
}

