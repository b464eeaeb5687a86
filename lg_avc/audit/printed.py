"""Every number the thesis prints as a result, with its location. Data only.

These values are used **only for comparison** (the ledger, the notebooks'
side-by-side tables). No model reads them. Model *inputs* printed by the
thesis (Table 4.1's masses and forces, Tables 5.1-5.3) live in their
parameter tables; Table 4.1's stiffnesses and damping rate appear here as
well because the thesis computed them from the cycle times and mass ratios
(section 4.1.4), which makes them results that can be checked.

Each entry records the printed value exactly as printed, in the printed
unit, and ``context`` quotes the sentence or table cell it comes from. Its
``form`` says what kind of statement the number is (:data:`FORMS`): a number
to its printed digits, an approximate statement (a band edge, a decade, an
"about", a sign, a level read off a plot), or an input the thesis took from
measurements or a reference. Values printed as one statement (the two edges
of a band, the two ends of a range) share a ``group``: one reading must
explain all of them.
"""

from __future__ import annotations

import dataclasses
import decimal

from lg_avc.core.validation import UnknownNameError, checked, instance, reject, sequence, text

__all__ = ["FORMS", "PrintedValue", "PRINTED_VALUES", "printed_values", "printed_value"]


#: What kind of statement a printed number is.
#:
#: ``"number"``
#:     A number to its printed digits: reproduced within half a unit of its
#:     last printed digit (or a wider tolerance the reproducer justifies).
#: ``"approximate"``
#:     A band edge, a decade, an "about", a sign or a level read off a plot:
#:     the model is *consistent* with it if it falls in the interval the
#:     printed words admit.
#: ``"input"``
#:     Measured data or a value taken from a reference: not checkable.
FORMS = ("number", "approximate", "input")


@dataclasses.dataclass(frozen=True)
class PrintedValue:
    """One number printed in the thesis.

    Attributes
    ----------
    key : str
        Unique identifier, ``<location>.<case>.<quantity>`` in lower case.
    location : str
        Where it is printed ("Table 6.2", "Section 5.1.5", "Abstract").
    chapter : str
        Thesis chapter as a Roman numeral ("III" ... "VII"), "Abstract" or
        "Appendix A".
    quantity : str
        What the number is, in words.
    case : str
        Driven-force case ("3BM", "5BM", "3BC"), a model ("[44]", "[45]",
        "[46]") or "all".
    value : float
        The printed number.
    unit : str
        The printed unit ("rad/s", "dB", "N/m", "N s/m", "N", "Hz", "1").
    context : str
        The printed words around the number.
    form : str
        One of :data:`FORMS`.
    text : str
        The number exactly as printed where ``value`` loses it ("6.080",
        "10e2"); empty when ``format(value, "g")`` is the printed text.
    group : str
        Values printed as one statement share a group (empty: alone).
    source : str
        Where an ``input`` comes from (measurements, a reference).
    """

    key: str
    location: str
    chapter: str
    quantity: str
    case: str
    value: float
    unit: str
    context: str = ""
    form: str = "number"
    text: str = ""
    group: str = ""
    source: str = ""

    def __post_init__(self) -> None:
        if self.form not in FORMS:
            raise ValueError(f"PrintedValue {self.key!r}: form must be one of {FORMS}; "
                             f"got {self.form!r}")
        if (self.form == "input") != bool(self.source):
            raise ValueError(f"PrintedValue {self.key!r}: an input, and only an input, "
                             "names its source")

    @property
    def last_digit(self) -> float:
        """One unit of the last printed digit ("6.080" -> 0.001, "-1" -> 1, "10e2" -> 100)."""
        text = self.text or format(float(self.value), "g")
        return 10.0 ** decimal.Decimal(text).as_tuple().exponent


def _table_4_1() -> list[PrintedValue]:
    printed = {
        "3BM": {"k1": 101.17, "k2": 266.16, "k3": 165.29, "c": 3.26},
        "5BM": {"k1": 249.82, "k2": 657.98, "k3": 408.16, "c": 5.113},
        "3BC": {"k1": 101.17, "k2": 266.16, "k3": 165.29, "c": 3.26},
    }
    words = {"k1": "stiffness k1", "k2": "stiffness k2", "k3": "stiffness k3",
             "c": "damping rate c"}
    out = []
    for case, row in printed.items():
        for name, value in row.items():
            out.append(PrintedValue(
                key=f"table_4_1.{case.lower()}.{name}", location="Table 4.1",
                chapter="IV", quantity=words[name], case=case, value=value,
                unit="N s/m" if name == "c" else "N/m",
                context="parameters calculated based on the mass ratio, damping "
                        "ratio and time for a complete single full cycle",
            ))
    return out


def _section_3_3() -> list[PrintedValue]:
    return [
        PrintedValue(
            key=f"section_3_3.{case.lower()}.impact_force", location="Section 3.3",
            chapter="III", quantity="impact force on one side of the engine block",
            case=case, value=value, unit="N",
            context=f"Case when {case}: F_impact = {value:g} N (Figures 3.3-3.5, "
                    "120 mm stroke, idealised internal forces)",
            form="input",
            source="read off the measured force profiles of Figures 3.3-3.5, adapted from "
                   "[3, 13]; the thesis tabulates neither the profiles nor the motion",
        )
        for case, value in (("3BM", 75.0), ("5BM", 87.5), ("3BC", 212.5))
    ]


def _stability_claims() -> list[PrintedValue]:
    return [
        PrintedValue(
            key="abstract.all.rhp_real_poles", location="Abstract", chapter="Abstract",
            quantity="number of real poles in the right half plane", case="all",
            value=1.0, unit="1",
            context="The results showed the existence of a real pole at the right "
                    "hand side of complex plane which contribute to the system "
                    "instability.",
        ),
        PrintedValue(
            key="section_4_2_3.all.rhp_poles", location="Section 4.2.3", chapter="IV",
            quantity="number of poles in the right half plane after AVC (pole-zero maps, "
                     "Figures 4.3, 4.4)", case="all", value=0.0, unit="1",
            context="The 'poles' and 'zeros' are at the left hand side of the complex plane "
                    "after the application of AVC.",
        ),
        PrintedValue(
            key="section_7_3.all.rhp_poles", location="Section 7.3", chapter="VII",
            quantity="number of poles in the right half plane", case="all",
            value=0.0, unit="1",
            context="the system is stable initially. No presence of RHP, with all "
                    "the 'poles' and 'zeros' are on the left hand side",
        ),
    ]


def _statement(key: str, location: str, chapter: str, quantity: str, value: float, unit: str,
               context: str, form: str = "approximate") -> PrintedValue:
    return PrintedValue(key, location, chapter, quantity, "all", value, unit, context, form)


_SIGN = "printed as a sign: the bound 0 dB"
_SHIFT = "phase change from the low-frequency end of the plot"


def _bode_statements() -> list[PrintedValue]:
    """The words of sections 4.2.5, 4.3.5, 6.1 and 6.2 about the Bode plots."""
    s = _statement
    return [
        s("section_4_2_5_1.all.lg_phase_shift", "Section 4.2.5.1", "IV",
          f"LG phase before AVC above its resonance, {_SHIFT} (Figure 4.6)", 180.0, "deg",
          "The phase of LG shifted permanently from 0 deg to 180 deg for all driven forces."),
        s("section_4_2_5_2.all.z22_peak_count", "Section 4.2.5.2", "IV",
          "number of resonance peaks of |z22|, transfer-function approach (Figure 4.7)",
          2.0, "1", "Magnitude plots of function z22 in Figure 4.7 shows two peaks", "number"),
        s("section_4_2_5_2.all.z22_peak_magnitude", "Section 4.2.5.2", "IV",
          "highest resonance peak of |z22| per newton, transfer-function approach "
          f"(Figure 4.7; 'negative', {_SIGN})", 0.0, "dB re 1 m/N",
          "All the peaks are having a negative magnitude."),
        s("section_4_2_5_2.all.z22_phase_shift", "Section 4.2.5.2", "IV",
          f"z22 phase after the first (LM) resonance, {_SHIFT} (Figure 4.8)", 180.0, "deg",
          "Phase plot for function z22 in Figure 4.8 shows initially the phase shifted from "
          "0 deg to 180 deg due to the presence of LM."),
        s("section_4_3_5.all.z22_peak_count", "Section 4.3.5", "IV",
          "number of resonance peaks of |z22|, state-space approach (Figure 4.11)", 2.0, "1",
          "Magnitude plot of function z22 show two peaks which are the LM and LG.", "number"),
        s("section_4_3_5.all.lg_peak_magnitude", "Section 4.3.5", "IV",
          f"LG (second) resonance peak of |z22|, state-space approach (Figure 4.11; "
          f"'negative', {_SIGN})", 0.0, "dB",
          "All peaks of LG are negative for all driven forces."),
        s("section_4_3_5.all.lm_peak_magnitude", "Section 4.3.5", "IV",
          f"LM (first) resonance peak of |z22|, state-space approach (Figure 4.11; "
          f"'positive', {_SIGN})", 0.0, "dB", "However, the LM has a positive magnitude."),
        s("section_4_3_5.all.z22_phase_shift", "Section 4.3.5", "IV",
          f"z22 phase after the first (LM) resonance, {_SHIFT} (Figure 4.12)", -180.0, "deg",
          "Initially the phase shifted from 0 deg to -180 deg, and then the phase remains "
          "constant."),
        s("section_4_3_5.all.z22_phase_shift_back", "Section 4.3.5", "IV",
          f"highest z22 phase between the LG zero and the LG pole, {_SHIFT} (Figure 4.12; "
          "'shifted back' to the initial 0 deg)", 0.0, "deg",
          "The phase shifted back right after the resonance without delay."),
        s("section_6_1.all.lg_peak_magnitude", "Section 6.1", "VI",
          f"LG resonance peak before AVC (Figure 6.1; 'positive', {_SIGN})", 0.0, "dB",
          "all resonances have positive magnitude, which reflect the responds of LG are "
          "unstable"),
        s("section_6_2.all.z22_peak_count", "Section 6.2", "VI",
          "number of resonance peaks of |z22| after AVC (Figure 6.2(a))", 2.0, "1",
          "Figure 6.2(a) indicates the presence of two peaks for all driven forces.", "number"),
        s("section_6_2.all.lm_peak_magnitude", "Section 6.2", "VI",
          f"LM (first) resonance peak of |z22| (Figure 6.2(a); 'positive', {_SIGN})", 0.0, "dB",
          "The magnitude of LM is positive"),
        s("section_6_2.all.lg_peak_magnitude", "Section 6.2", "VI",
          f"LG (second) resonance peak of |z22| (Figure 6.2(a); 'negative', {_SIGN})", 0.0,
          "dB", "while LG has negative magnitude"),
        s("section_6_2.all.z22_phase_shift", "Section 6.2", "VI",
          f"z22 phase after the first (LM) resonance, {_SHIFT} (Figure 6.2(b))", -180.0, "deg",
          "After the application of LM, the phase of LG shifted from 0 deg to -180 deg. Then "
          "consistent phase is achieved."),
        s("section_6_2.all.z22_phase_shift_back", "Section 6.2", "VI",
          f"highest z22 phase between the LG zero and the LG pole, {_SHIFT} (Figure 6.2(b); "
          "'back to the initial phase', 0 deg)", 0.0, "deg",
          "The peak heads down has a damping effect which reacted to shift the phase back to "
          "the initial phase."),
    ]


def _table_6_1() -> list[PrintedValue]:
    rows = {"3BM": (2.583, 34.23), "3BC": (2.583, 43.27), "5BM": (4.009, 22.72)}
    out = []
    for case, (w, mag) in rows.items():
        ctx = "Table 6.1: Magnitudes of 'Poles' before the application of AVC"
        out += [
            PrintedValue(f"table_6_1.{case.lower()}.pole_frequency", "Table 6.1", "VI",
                         "LG pole (resonance) frequency before AVC", case, w, "rad/s", ctx,
                         text=f"{w:#.4g}"),
            PrintedValue(f"table_6_1.{case.lower()}.pole_magnitude", "Table 6.1", "VI",
                         "LG pole (resonance) magnitude before AVC", case, mag, "dB", ctx,
                         text=f"{mag:#.4g}"),
        ]
    return out


def _table_6_2() -> list[PrintedValue]:
    rows = {
        "3BM": (2.768, 18.25, 6.080, -33.65, 6.826, -10.19),
        "3BC": (2.768, 27.29, 6.080, -24.61, 6.826, -1.144),
        "5BM": (4.297, 12.37, 9.438, -40.28, 10.84, -16.98),
    }
    names = (
        ("lm_pole_frequency", "LM pole frequency after AVC", "rad/s"),
        ("lm_pole_magnitude", "LM pole magnitude after AVC", "dB"),
        ("lg_zero_frequency", "LG zero (anti-resonance) frequency after AVC", "rad/s"),
        ("lg_zero_magnitude", "LG zero (anti-resonance) magnitude after AVC", "dB"),
        ("lg_pole_frequency", "LG pole frequency after AVC", "rad/s"),
        ("lg_pole_magnitude", "LG pole magnitude after AVC", "dB"),
    )
    ctx = "Table 6.2: Magnitudes for 'poles' and 'zeros' after the application of AVC"
    return [
        PrintedValue(f"table_6_2.{case.lower()}.{name}", "Table 6.2", "VI", words, case,
                     value, unit, ctx, text=f"{value:#.4g}")
        for case, values in rows.items()
        for (name, words, unit), value in zip(names, values)
    ]


def _band(key: str, location: str, model: str, edge: str, value: float, figure: str,
          whose: str, context: str) -> PrintedValue:
    return PrintedValue(
        f"{key}_{edge}", location, "V",
        f"{'lower' if edge == 'low' else 'upper'} edge of the resonance band {whose} "
        f"({figure})", model, value, "Hz", context, "approximate", group=key)


def _chapter_5() -> list[PrintedValue]:
    s44 = "resonance happens between the ranges of 1 Hz to 10 Hz"
    ss44 = "state-space approach delayed the resonance into a range of 10 Hz to 100 Hz"
    s46 = "State-space approach delays the resonance from 0.1-1Hz to 1-10Hz."
    range_words = "the displacement range shows the same for both approaches, from -1 to 0.5"
    out = [
        PrintedValue(
            "section_5_1_5.[44].settling_time_ratio", "Section 5.1.5", "V",
            "settling time of the paper's optimal control over that of the "
            "'state-space approach'", "[44]", 10.0, "1",
            "State-space approach leads with approximate 10 times faster compare to "
            "optimal control law in settling time.", "input",
            source="compares the thesis's Figure 5.5 with [44]'s Figure 5.4, whose settling "
                   "time is not printed and whose optimal control law is not given",
        ),
        _band("section_5_1_5.[44].paper_resonance_band", "Section 5.1.5", "[44]", "low", 1.0,
              "Figure 5.6", "in the paper's frequency response", s44),
        _band("section_5_1_5.[44].paper_resonance_band", "Section 5.1.5", "[44]", "high", 10.0,
              "Figure 5.6", "in the paper's frequency response", s44),
        _band("section_5_1_5.[44].state_space_resonance_band", "Section 5.1.5", "[44]", "low",
              10.0, "Figure 5.7", "of the 'state-space approach'", ss44),
        _band("section_5_1_5.[44].state_space_resonance_band", "Section 5.1.5", "[44]", "high",
              100.0, "Figure 5.7", "of the 'state-space approach'", ss44),
        PrintedValue(
            "section_5_2_2.[45].resonance_frequency", "Section 5.2.2", "V",
            "frequency of the resonance in Figures 5.12 (LQR C) and 5.13, printed '≈ 10e2' "
            "(10 x 10^2 as written; the axis unit is not printed)",
            "[45]", 1000.0, "rad/s",
            "the frequency range for the resonance are almost similar at the range ≈ 10e2",
            "approximate", text="10e2",
        ),
    ]
    for side, figure in (("", "the 'state-space approach', Figure 5.11"),
                         ("lqr_", "the LQR approach, Figures 5.10 and 5.11")):
        for edge, value in (("min", -1.0), ("max", 0.5)):
            out.append(PrintedValue(
                f"section_5_2_2.[45].{side}displacement_{edge}", "Section 5.2.2", "V",
                f"{'lower' if edge == 'min' else 'upper'} end of the displacement range of "
                f"{figure}", "[45]", value, "(axis unit not printed)", range_words,
                group=f"section_5_2_2.[45].{side}displacement_range"))
    out += [
        _band("section_5_3_1.[46].paper_resonance_band", "Section 5.3.1", "[46]", "low", 0.1,
              "Figure 5.16", "of the paper", s46),
        _band("section_5_3_1.[46].paper_resonance_band", "Section 5.3.1", "[46]", "high", 1.0,
              "Figure 5.16", "of the paper", s46),
        _band("section_5_3_1.[46].state_space_resonance_band", "Section 5.3.1", "[46]", "low",
              1.0, "Figure 5.17", "of the 'state-space approach'", s46),
        _band("section_5_3_1.[46].state_space_resonance_band", "Section 5.3.1", "[46]", "high",
              10.0, "Figure 5.17", "of the 'state-space approach'", s46),
    ]
    return out


#: All printed results, in thesis order.
PRINTED_VALUES: tuple[PrintedValue, ...] = tuple(
    _stability_claims() + _section_3_3() + _table_4_1() + _bode_statements() + _chapter_5()
    + _table_6_1() + _table_6_2()
)


@checked(prefix=text(nonempty=False), values=sequence(instance(PrintedValue), nonempty=False))
def printed_values(prefix: str = "", values=PRINTED_VALUES) -> tuple[PrintedValue, ...]:
    """The printed values whose key starts with ``prefix`` (e.g. ``"table_6_2."``)."""
    return tuple(v for v in values if v.key.startswith(prefix))


@checked(key=text(), values=sequence(instance(PrintedValue), nonempty=False))
def printed_value(key: str, values=PRINTED_VALUES) -> PrintedValue:
    """The printed value with this key.

    Raises
    ------
    KeyError
        For an unknown key (the message lists the known prefixes).
    """
    for v in values:
        if v.key == key:
            return v
    prefixes = sorted({v.key.split(".")[0] for v in values})
    reject("printed_value", "key", f"the key of a printed value (known locations: "
           f"{', '.join(prefixes)})", key, UnknownNameError)
