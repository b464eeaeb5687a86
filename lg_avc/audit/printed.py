"""Every number the thesis prints as a result, with its location. Data only.

These values are used **only for comparison** (the ledger, the notebooks'
side-by-side tables). No model reads them. Model *inputs* printed by the
thesis (Table 4.1's masses and forces, Tables 5.1-5.3) live in their
parameter tables; Table 4.1's stiffnesses and damping rate appear here as
well because the thesis computed them from the cycle times and mass ratios
(section 4.1.4), which makes them results that can be checked.

Each entry records the printed value exactly as printed, in the printed
unit, and ``context`` quotes the sentence or table cell it comes from.
"""

from __future__ import annotations

import dataclasses

from lg_avc.core.validation import UnknownNameError, checked, instance, reject, sequence, text

__all__ = ["PrintedValue", "PRINTED_VALUES", "printed_values", "printed_value"]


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
    """

    key: str
    location: str
    chapter: str
    quantity: str
    case: str
    value: float
    unit: str
    context: str = ""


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
            key="section_7_3.all.rhp_poles", location="Section 7.3", chapter="VII",
            quantity="number of poles in the right half plane", case="all",
            value=0.0, unit="1",
            context="the system is stable initially. No presence of RHP, with all "
                    "the 'poles' and 'zeros' are on the left hand side",
        ),
    ]


def _table_6_1() -> list[PrintedValue]:
    rows = {"3BM": (2.583, 34.23), "3BC": (2.583, 43.27), "5BM": (4.009, 22.72)}
    out = []
    for case, (w, mag) in rows.items():
        ctx = "Table 6.1: Magnitudes of 'Poles' before the application of AVC"
        out += [
            PrintedValue(f"table_6_1.{case.lower()}.pole_frequency", "Table 6.1", "VI",
                         "LG pole (resonance) frequency before AVC", case, w, "rad/s", ctx),
            PrintedValue(f"table_6_1.{case.lower()}.pole_magnitude", "Table 6.1", "VI",
                         "LG pole (resonance) magnitude before AVC", case, mag, "dB", ctx),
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
                     value, unit, ctx)
        for case, values in rows.items()
        for (name, words, unit), value in zip(names, values)
    ]


def _chapter_5() -> list[PrintedValue]:
    return [
        PrintedValue(
            "section_5_1_5.[44].settling_time_ratio", "Section 5.1.5", "V",
            "settling time of the paper's optimal control over that of the "
            "'state-space approach'", "[44]", 10.0, "1",
            "State-space approach leads with approximate 10 times faster compare to "
            "optimal control law in settling time.",
        ),
        PrintedValue(
            "section_5_1_5.[44].paper_resonance_band_low", "Section 5.1.5", "V",
            "lower edge of the resonance band in the paper's frequency response "
            "(Figure 5.6)", "[44]", 1.0, "Hz",
            "resonance happens between the ranges of 1 Hz to 10 Hz",
        ),
        PrintedValue(
            "section_5_1_5.[44].paper_resonance_band_high", "Section 5.1.5", "V",
            "upper edge of the resonance band in the paper's frequency response "
            "(Figure 5.6)", "[44]", 10.0, "Hz",
            "resonance happens between the ranges of 1 Hz to 10 Hz",
        ),
        PrintedValue(
            "section_5_1_5.[44].state_space_resonance_band_low", "Section 5.1.5", "V",
            "lower edge of the resonance band of the 'state-space approach' "
            "(Figure 5.7)", "[44]", 10.0, "Hz",
            "state-space approach delayed the resonance into a range of 10 Hz to 100 Hz",
        ),
        PrintedValue(
            "section_5_1_5.[44].state_space_resonance_band_high", "Section 5.1.5", "V",
            "upper edge of the resonance band of the 'state-space approach' "
            "(Figure 5.7)", "[44]", 100.0, "Hz",
            "state-space approach delayed the resonance into a range of 10 Hz to 100 Hz",
        ),
        PrintedValue(
            "section_5_2_2.[45].resonance_frequency", "Section 5.2.2", "V",
            "frequency of the resonance in Figures 5.12 (LQR C) and 5.13 "
            "(printed '≈ 10e2', read here as 10^2; the axis unit is not printed)",
            "[45]", 100.0, "rad/s",
            "the frequency range for the resonance are almost similar at the range ≈ 10e2",
        ),
        PrintedValue(
            "section_5_2_2.[45].displacement_min", "Section 5.2.2", "V",
            "lower end of the displacement range in Figures 5.10 and 5.11", "[45]",
            -1.0, "(axis unit not printed)",
            "the displacement range shows the same for both approaches, from -1 to 0.5",
        ),
        PrintedValue(
            "section_5_2_2.[45].displacement_max", "Section 5.2.2", "V",
            "upper end of the displacement range in Figures 5.10 and 5.11", "[45]",
            0.5, "(axis unit not printed)",
            "the displacement range shows the same for both approaches, from -1 to 0.5",
        ),
        PrintedValue(
            "section_5_3_1.[46].paper_resonance_band_low", "Section 5.3.1", "V",
            "lower edge of the resonance band of the paper (Figure 5.16)", "[46]",
            0.1, "Hz", "State-space approach delays the resonance from 0.1-1Hz to 1-10Hz.",
        ),
        PrintedValue(
            "section_5_3_1.[46].paper_resonance_band_high", "Section 5.3.1", "V",
            "upper edge of the resonance band of the paper (Figure 5.16)", "[46]",
            1.0, "Hz", "State-space approach delays the resonance from 0.1-1Hz to 1-10Hz.",
        ),
        PrintedValue(
            "section_5_3_1.[46].state_space_resonance_band_low", "Section 5.3.1", "V",
            "lower edge of the resonance band of the 'state-space approach' "
            "(Figure 5.17)", "[46]", 1.0, "Hz",
            "State-space approach delays the resonance from 0.1-1Hz to 1-10Hz.",
        ),
        PrintedValue(
            "section_5_3_1.[46].state_space_resonance_band_high", "Section 5.3.1", "V",
            "upper edge of the resonance band of the 'state-space approach' "
            "(Figure 5.17)", "[46]", 10.0, "Hz",
            "State-space approach delays the resonance from 0.1-1Hz to 1-10Hz.",
        ),
    ]


#: All printed results, in thesis order.
PRINTED_VALUES: tuple[PrintedValue, ...] = tuple(
    _stability_claims() + _section_3_3() + _table_4_1() + _chapter_5()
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

