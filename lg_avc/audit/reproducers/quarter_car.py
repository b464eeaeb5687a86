"""Ledger reproducers of Chapter V: the resonance bands of sections 5.1.5 and
5.3.1, the settling-time ratio, and the [45] resonance and displacement ranges.

A band ("resonance happens between 1 Hz and 10 Hz") is an approximate
statement: the model is consistent with it when every resonance peak of the
curves it describes lies in the band; both edges are judged on the same
peaks. "≈ 10e2" admits half a decade either side of the number it names.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

from lg_avc.audit.printed import printed_value
from lg_avc.audit.reproduction import Explanation, Reproduction
from lg_avc.core.validation import checked, choice, sequence
from lg_avc.studies.quarter_car.claim_quantities import (
    CLAIM_T,
    resonance_45,
    settling_ratio_44,
    step_range_45,
)
from lg_avc.studies.quarter_car.model_44 import passive_44, semi_active_44, smart_44
from lg_avc.studies.quarter_car.model_46 import closed_loop_46, h2_design_46, passive_46
from lg_avc.studies.quarter_car.parameters import DEFAULT_H2_WEIGHTS, TABLE_5_1, TABLE_5_3
from lg_avc.studies.quarter_car.responses import (
    CLAIM_GRID,
    ROADS,
    resonance_peaks,
    road_frequency_response,
)

__all__ = ["REPRODUCERS", "resonance_peak_frequencies"]


_MODELS = {
    "[44] passive": lambda p: passive_44(TABLE_5_1.replace(**p)),
    "[44] semi-active": lambda p: semi_active_44(TABLE_5_1.replace(**p)),
    "[44] smart": lambda p: smart_44(TABLE_5_1.replace(**p)),
    "[46] passive": lambda p: passive_46(TABLE_5_3.replace(**p)),
    "[46] active": lambda p: closed_loop_46(h2_design_46(DEFAULT_H2_WEIGHTS,
                                                         TABLE_5_3.replace(**p)),
                                            TABLE_5_3.replace(**p)),
}


@checked(models=sequence(choice(tuple(_MODELS))), unit=choice(("Hz", "rad/s")), road=choice(ROADS))
def resonance_peak_frequencies(models: Sequence[str], unit: str = "Hz", road: str = "velocity",
                               **changes) -> tuple[float, ...]:
    """Every resonance peak of |travel / road input| of the named quarter-car curves.

    Parameters
    ----------
    models : sequence of str
        Keys of the [44] and [46] models: ``"[44] passive"``, ``"[44] semi-active"``,
        ``"[44] smart"`` (constant elements), ``"[46] passive"``, ``"[46] active"``
        (the H2 stand-in).
    unit : {"Hz", "rad/s"}
        The axis the peaks are read on.
    road : {"velocity", "displacement"}
    **changes
        Parameter changes of the model's table (``mu=36.0``, ``ct=0.0``).
    """
    out = []
    for name in models:
        H = road_frequency_response(_MODELS[name](changes), CLAIM_GRID, "travel", road)
        w = resonance_peaks(CLAIM_GRID, H)[0]
        out += list(w / (2.0 * math.pi) if unit == "Hz" else w)
    return tuple(float(x) for x in sorted(out))


def _band_reproducer(models: Sequence[str], hypotheses: Sequence[tuple[str, dict]],
                     note: str) -> Callable:
    def reproduce(pv) -> Reproduction:
        group = pv.key.rsplit("_", 1)[0]
        band = (printed_value(group + "_low").value, printed_value(group + "_high").value)
        side = min if pv.key.endswith("_low") else max

        def peaks(spec):
            spec = dict(spec)
            return resonance_peak_frequencies(spec.pop("models", models), **spec)

        shown = peaks({})
        tried = []
        for reason, spec in hypotheses:
            p = peaks(spec)
            tried.append(Explanation(f"{reason} (peaks {', '.join(f'{x:.3g}' for x in p)})",
                                     side(p), values=p))
        peaks_words = ", ".join(f"{x:.3g}" for x in shown)
        return Reproduction(side(shown), math.nan, tuple(tried),
                            f"{note}; resonance peaks {peaks_words} Hz", admits=band,
                            values=shown)
    return reproduce


_44_PAPER = ("[44] passive", "[44] semi-active", "[44] smart")
_44_PAPER_NOTE = ("peaks of |suspension deflection / road velocity| of the paper's three "
                  "suspensions, Table 5.1; the paper's optimal control law is not given, so "
                  "the semi-active and smart ones have constant elements "
                  "(REPRESENTATIVE_ELEMENTS), Hz")

_44_STATE_SPACE_HYPOTHESES = (
    ("the thesis's rad/s axis (MATLAB bode) read as Hz", {"unit": "rad/s"}),
    ("rad/s read as Hz, road displacement instead of road velocity as input",
     {"unit": "rad/s", "road": "displacement"}),
    ("unsprung mass 36 kg instead of the printed 360 kg", {"mu": 36.0}),
    ("unsprung mass 36 kg and rad/s read as Hz", {"mu": 36.0, "unit": "rad/s"}),
)

_46_PAPER_HYPOTHESES = (
    ("the paper's curves are active: full-state H2 stand-in, ct = 0",
     {"models": ("[46] active",), "ct": 0.0}),
    ("passive without tyre damping (ct = 0), the paper's Figure 4 setting", {"ct": 0.0}),
    ("road displacement instead of road velocity as input", {"road": "displacement"}),
)


def _reproduce_settling(pv) -> Reproduction:
    value = settling_ratio_44({"road": "displacement"}, {"road": "velocity"})
    return Reproduction(value, math.nan, (),
                        "computed for comparison: passive suspension under a road-displacement "
                        "step over a road-velocity step (settling time is set by the slowest "
                        f"pole, whatever the input), 2 % settling on {CLAIM_T[-1]:g} s")


_ABOUT = 10.0 ** 0.5          # "about" a power of ten: half a decade either side


def _reproduce_resonance_45(pv) -> Reproduction:
    values = (resonance_45("C"), resonance_45(None))
    words = (f"highest resonance of |travel / road displacement|: LQR C {values[0]:.4g} rad/s "
             f"(Figure 5.12), eq. 5.17 with Fu = 0 {values[1]:.4g} rad/s (Figure 5.13); '≈' "
             "admits half a decade either side")
    as_power = 10.0 ** (math.log10(pv.value) - 1.0)
    return Reproduction(
        max(values), math.nan,
        (Explanation(f"'10e2' read as 10^2 = {as_power:g} rad/s", max(values), "ten_e2_power",
                     admits=(as_power / _ABOUT, as_power * _ABOUT), values=values),
         Explanation(f"'10e2' read as 10^2 Hz = {2 * math.pi * as_power:.4g} rad/s", max(values),
                     admits=(2 * math.pi * as_power / _ABOUT, 2 * math.pi * as_power * _ABOUT),
                     values=values)),
        words, admits=(pv.value / _ABOUT, pv.value * _ABOUT), values=values)


_RANGE_TOLERANCE = 0.25
_RANGE_NOTE = ("suspension travel for a 1 m road step; tolerance {tol:g} = half the 0.5 tick "
               "spacing implied by the printed range (read off a plot)")


def _reproduce_range_45(edge: int, design: str | None) -> Callable:
    def reproduce(pv) -> Reproduction:
        value = step_range_45(design)[edge]
        explanations = ()
        if design is not None:
            explanations = tuple(
                Explanation(f"LQR {name} closed loop", step_range_45(name)[edge],
                            "lqr_b_range" if name == "B" else None)
                for name in ("B", "A", "D", "E"))
        what = ("eq. 5.17 with Fu = 0 (the thesis's 'state-space approach')" if design is None
                else f"LQR {design} closed loop (the design section 5.2.2 compares)")
        return Reproduction(value, _RANGE_TOLERANCE, explanations,
                            f"{what}, " + _RANGE_NOTE.format(tol=_RANGE_TOLERANCE))
    return reproduce


REPRODUCERS: dict[str, Callable] = {
    "section_5_1_5.[44].settling_time_ratio": _reproduce_settling,
    **{f"section_5_1_5.[44].paper_resonance_band_{edge}":
       _band_reproducer(_44_PAPER, (), _44_PAPER_NOTE) for edge in ("low", "high")},
    **{f"section_5_1_5.[44].state_space_resonance_band_{edge}":
       _band_reproducer(("[44] passive",), _44_STATE_SPACE_HYPOTHESES,
                        "peaks of |suspension deflection / road velocity|, eq. 5.7 as printed")
       for edge in ("low", "high")},
    "section_5_2_2.[45].resonance_frequency": _reproduce_resonance_45,
    "section_5_2_2.[45].displacement_min": _reproduce_range_45(0, None),
    "section_5_2_2.[45].displacement_max": _reproduce_range_45(1, None),
    "section_5_2_2.[45].lqr_displacement_min": _reproduce_range_45(0, "C"),
    "section_5_2_2.[45].lqr_displacement_max": _reproduce_range_45(1, "C"),
    **{f"section_5_3_1.[46].paper_resonance_band_{edge}":
       _band_reproducer(("[46] passive",), _46_PAPER_HYPOTHESES,
                        "peaks of |suspension travel / road velocity|, Table 5.3 as printed")
       for edge in ("low", "high")},
    **{f"section_5_3_1.[46].state_space_resonance_band_{edge}":
       _band_reproducer(("[46] passive",), (),
                        "peaks of |suspension travel / road velocity|, Table 5.3 as printed")
       for edge in ("low", "high")},
}
