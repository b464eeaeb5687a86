"""Every number the thesis prints as a result, with where it is printed. Data only.

No model reads these values: the ledger and the notebooks compare with them. Table 4.1's
stiffnesses and damping rate are here as well as in the parameter table because the thesis
computed them (section 4.1.4), which makes them results that can be checked. A value's
``form`` says what kind of statement it is: ``"number"`` (to its printed digits),
``"approximate"`` (a band edge, a decade, an "about", a sign, a level read off a plot) or
``"input"`` (measured data or a reference: not checkable). Values printed as one statement
share a ``group``.
"""

from __future__ import annotations

import dataclasses
import decimal

from lg_avc.core.validation import UnknownNameError, checked, reject, text

__all__ = ["PrintedValue", "PRINTED_VALUES", "printed_values", "printed_value"]


@dataclasses.dataclass(frozen=True)
class PrintedValue:
    """One number printed in the thesis, in the printed unit.

    ``key`` is ``<location>.<case>.<quantity>``; ``case`` a driven force, a model ("[44]")
    or "all"; ``context`` the printed words around it; ``form`` "number", "approximate" or
    "input" (which, and only which, names its ``source``); ``text`` the number as printed
    where ``value`` loses it ("6.080", "10e2").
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

    @property
    def last_digit(self) -> float:
        """One unit of the last printed digit ("6.080" -> 0.001, "10e2" -> 100)."""
        text = self.text or format(float(self.value), "g")
        return 10.0 ** decimal.Decimal(text).as_tuple().exponent


def _table_4_1() -> list[PrintedValue]:
    printed = {"3BM": (101.17, 266.16, 165.29, 3.26), "5BM": (249.82, 657.98, 408.16, 5.113),
               "3BC": (101.17, 266.16, 165.29, 3.26)}
    words = ("stiffness k1", "stiffness k2", "stiffness k3", "damping rate c")
    ctx = ("parameters calculated based on the mass ratio, damping ratio and time for a "
           "complete single full cycle")
    return [PrintedValue(f"table_4_1.{case.lower()}.{name}", "Table 4.1", "IV", what, case,
                         value, "N s/m" if name == "c" else "N/m", ctx)
            for case, row in printed.items()
            for name, what, value in zip(("k1", "k2", "k3", "c"), words, row)]


def _section_3_3() -> list[PrintedValue]:
    return [PrintedValue(
        f"section_3_3.{case.lower()}.impact_force", "Section 3.3", "III",
        "impact force on one side of the engine block", case, value, "N",
        f"Case when {case}: F_impact = {value:g} N (Figures 3.3-3.5, 120 mm stroke, idealised "
        "internal forces)", "input",
        source="read off the measured force profiles of Figures 3.3-3.5, adapted from [3, 13]; "
               "the thesis tabulates neither the profiles nor the motion")
        for case, value in (("3BM", 75.0), ("5BM", 87.5), ("3BC", 212.5))]


def _stability_claims() -> list[PrintedValue]:
    s = _statement
    return [
        s("abstract.all.rhp_real_poles", "Abstract", "Abstract",
          "number of real poles in the right half plane", 1.0, "1",
          "The results showed the existence of a real pole at the right hand side of complex "
          "plane which contribute to the system instability.", "number"),
        s("section_4_2_3.all.rhp_poles", "Section 4.2.3", "IV",
          "number of poles in the right half plane after AVC (pole-zero maps, Figures 4.3, 4.4)",
          0.0, "1", "The 'poles' and 'zeros' are at the left hand side of the complex plane after "
          "the application of AVC.", "number"),
        s("section_7_3.all.rhp_poles", "Section 7.3", "VII",
          "number of poles in the right half plane", 0.0, "1", "the system is stable initially. "
          "No presence of RHP, with all the 'poles' and 'zeros' are on the left hand side",
          "number"),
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
          "all resonances have positive magnitude, which reflect the responds of LG are unstable"),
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
    ctx = "Table 6.1: Magnitudes of 'Poles' before the application of AVC"
    return [PrintedValue(f"table_6_1.{case.lower()}.pole_{name}", "Table 6.1", "VI",
                         f"LG pole (resonance) {name} before AVC", case, value, unit, ctx,
                         text=f"{value:#.4g}")
            for case, values in rows.items()
            for name, unit, value in zip(("frequency", "magnitude"), ("rad/s", "dB"), values)]


def _table_6_2() -> list[PrintedValue]:
    rows = {"3BM": (2.768, 18.25, 6.080, -33.65, 6.826, -10.19),
            "3BC": (2.768, 27.29, 6.080, -24.61, 6.826, -1.144),
            "5BM": (4.297, 12.37, 9.438, -40.28, 10.84, -16.98)}
    features = (("lm_pole", "LM pole"), ("lg_zero", "LG zero (anti-resonance)"),
                ("lg_pole", "LG pole"))
    names = [(f"{f}_{q}", f"{words} {q} after AVC", unit) for f, words in features
             for q, unit in (("frequency", "rad/s"), ("magnitude", "dB"))]
    ctx = "Table 6.2: Magnitudes for 'poles' and 'zeros' after the application of AVC"
    return [PrintedValue(f"table_6_2.{case.lower()}.{name}", "Table 6.2", "VI", words, case,
                         value, unit, ctx, text=f"{value:#.4g}")
            for case, values in rows.items() for (name, words, unit), value in zip(names, values)]


def _bands(key: str, location: str, model: str, edges: tuple[float, float], figure: str,
           whose: str, context: str) -> list[PrintedValue]:
    return [PrintedValue(f"{key}_{edge}", location, "V",
                         f"{side} edge of the resonance band {whose} ({figure})", model, value,
                         "Hz", context, "approximate", group=key)
            for edge, side, value in zip(("low", "high"), ("lower", "upper"), edges)]


def _chapter_5() -> list[PrintedValue]:
    s44 = "resonance happens between the ranges of 1 Hz to 10 Hz"
    ss44 = "state-space approach delayed the resonance into a range of 10 Hz to 100 Hz"
    s46 = "State-space approach delays the resonance from 0.1-1Hz to 1-10Hz."
    range_words = "the displacement range shows the same for both approaches, from -1 to 0.5"
    k44, k45, k46 = "section_5_1_5.[44].", "section_5_2_2.[45].", "section_5_3_1.[46]."
    ss = "of the 'state-space approach'"
    out = [PrintedValue(
        k44 + "settling_time_ratio", "Section 5.1.5", "V", "settling time of the paper's "
        "optimal control over that of the 'state-space approach'", "[44]", 10.0, "1",
        "State-space approach leads with approximate 10 times faster compare to optimal control "
        "law in settling time.", "input",
        source="compares the thesis's Figure 5.5 with [44]'s Figure 5.4, whose settling time is "
               "not printed and whose optimal control law is not given")]
    out += _bands(k44 + "paper_resonance_band", "Section 5.1.5", "[44]", (1.0, 10.0),
                  "Figure 5.6", "in the paper's frequency response", s44)
    out += _bands(k44 + "state_space_resonance_band", "Section 5.1.5", "[44]", (10.0, 100.0),
                  "Figure 5.7", ss, ss44)
    out.append(PrintedValue(
        k45 + "resonance_frequency", "Section 5.2.2", "V", "frequency of the resonance in "
        "Figures 5.12 (LQR C) and 5.13, printed '≈ 10e2' (10 x 10^2 as written; the axis unit "
        "is not printed)", "[45]", 1000.0, "rad/s",
        "the frequency range for the resonance are almost similar at the range ≈ 10e2",
        "approximate", text="10e2"))
    for side, figure in (("", "the 'state-space approach', Figure 5.11"),
                         ("lqr_", "the LQR approach, Figures 5.10 and 5.11")):
        for edge, end, value in (("min", "lower", -1.0), ("max", "upper", 0.5)):
            out.append(PrintedValue(
                f"{k45}{side}displacement_{edge}", "Section 5.2.2", "V",
                f"{end} end of the displacement range of {figure}", "[45]", value,
                "(axis unit not printed)", range_words, group=f"{k45}{side}displacement_range"))
    out += _bands(k46 + "paper_resonance_band", "Section 5.3.1", "[46]", (0.1, 1.0),
                  "Figure 5.16", "of the paper", s46)
    out += _bands(k46 + "state_space_resonance_band", "Section 5.3.1", "[46]", (1.0, 10.0),
                  "Figure 5.17", ss, s46)
    return out


#: All printed results, in thesis order.
PRINTED_VALUES: tuple[PrintedValue, ...] = tuple(
    _stability_claims() + _section_3_3() + _table_4_1() + _bode_statements() + _chapter_5()
    + _table_6_1() + _table_6_2()
)


def printed_values(prefix: str = "", values=PRINTED_VALUES) -> tuple[PrintedValue, ...]:
    """The printed values whose key starts with ``prefix`` (e.g. ``"table_6_2."``)."""
    return tuple(v for v in values if v.key.startswith(prefix))


@checked(key=text())
def printed_value(key: str, values=PRINTED_VALUES) -> PrintedValue:
    """The printed value with this key (an unknown key raises, listing the locations)."""
    for v in values:
        if v.key == key:
            return v
    prefixes = sorted({v.key.split(".")[0] for v in values})
    reject("printed_value", "key", f"the key of a printed value (known locations: "
           f"{', '.join(prefixes)})", key, UnknownNameError)
