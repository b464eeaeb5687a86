"""lg_avc.studies.methodology: the Table 4.1 rule, its physical meaning and the air spring."""

import dataclasses
import math

import numpy as np
import pytest
import sympy as sp

from lg_avc.core import avc
from lg_avc.core import frequency as fr
from lg_avc.core import modal
from lg_avc.core import parameters
from lg_avc.core.validation import ParameterError
from lg_avc.audit.printed import PRINTED_VALUES, printed_value, printed_values
from lg_avc.audit import reproducers as rp
from lg_avc.audit.ledger import ledger
from lg_avc.audit import symbolic as sy
from lg_avc.studies import methodology as lm

#: Printed Table 4.1 values that do not follow the unrounded rule.
BREAKS = {"table_4_1.3bm.k2", "table_4_1.3bc.k2", "table_4_1.5bm.k2", "table_4_1.5bm.c"}


def rule_breaks(values=PRINTED_VALUES):
    """Keys of the printed Table 4.1 values farther than half a unit of their last digit
    from the unrounded rule."""
    out = set()
    for case, p in parameters.TABLE_4_1.items():
        rule = lm.table_4_1_rule(p.cycle_time, p.M2)
        for name in ("k1", "k2", "k3", "c"):
            pv = printed_value(f"table_4_1.{case.lower()}.{name}", values)
            if abs(pv.value - getattr(rule, name)) > fr.printed_resolution(pv.value):
                out.add(pv.key)
    return out


def test_rule_reproduces_the_printed_digits_except_the_known_breaks():
    assert rule_breaks() == BREAKS
    # 5BM k2 is the sum of the printed (rounded) k1 and k3; 3BM's is not
    k = {case: parameters.TABLE_4_1[case] for case in ("3BM", "5BM")}
    assert k["5BM"].k1 + k["5BM"].k3 == pytest.approx(k["5BM"].k2, abs=fr.printed_resolution(k["5BM"].k2))
    assert abs(k["3BM"].k1 + k["3BM"].k3 - k["3BM"].k2) > 0.1


def test_a_changed_printed_value_is_detected():
    changed = tuple(dataclasses.replace(v, value=101.27) if v.key == "table_4_1.3bm.k1" else v
                    for v in PRINTED_VALUES)
    assert rule_breaks(changed) == BREAKS | {"table_4_1.3bm.k1"}
    row = ledger([v for v in changed if v.key == "table_4_1.3bm.k1"])[0]
    assert row.status == "not reproducible"


def test_ledger_statuses_of_table_4_1_and_section_3_3():
    """Table 4.1 has no independent reproduction (the thesis gives no formula): its entries
    are explained by the inferred rule, the 5BM k2 by the printed sum; the impact forces are
    measured inputs."""
    rows = {r.key: r for r in ledger(printed_values("table_4_1.") + printed_values("section_3_3."))}
    assert rows["table_4_1.5bm.k2"].status == "explained"
    assert rows["table_4_1.5bm.k2"].hypothesis == "k2_printed_sum"
    assert {k for k, r in rows.items() if r.status == "not reproducible"} == \
        BREAKS - {"table_4_1.5bm.k2"}
    assert all(r.status == "explained" and r.hypothesis == "table_4_1_rule"
               for k, r in rows.items() if k.startswith("table_4_1.") and k not in BREAKS)
    assert not any(r.status == "reproduced" for r in rows.values())
    assert "hypotheses tried" in rows["table_4_1.5bm.c"].reason
    for case in ("3bm", "5bm", "3bc"):
        r = rows[f"section_3_3.{case}.impact_force"]
        assert r.status == "input" and "[3, 13]" in r.reason
        assert r.reproduced == pytest.approx(lm.harmonic_impact_force(case.upper()))


def test_rule_scales_with_the_cycle_time():
    a, b = lm.table_4_1_rule(0.22), lm.table_4_1_rule(0.14)
    for name in ("k1", "k2", "k3"):
        assert getattr(a, name) * 0.22**2 == pytest.approx(getattr(b, name) * 0.14**2, rel=1e-13)
    assert a.c * 0.22 == pytest.approx(b.c * 0.14, rel=1e-13)
    assert a.k3 * 0.22**2 == pytest.approx(2 * 4.0)
    assert a.k1 * 0.22**2 == pytest.approx(2 * 7.1 / 2.9)
    assert a.c == pytest.approx(2 * 0.02 * math.sqrt(a.k2 * 25.0))


def rule_case(case):
    """A Table 4.1 case with k1, k2, k3, c replaced by the unrounded rule values."""
    p = parameters.TABLE_4_1[case]
    v = lm.table_4_1_rule(p.cycle_time, p.M2)
    return p.replace(k1=v.k1, k2=v.k2, k3=v.k3, c=v.c)


def test_rule_models_are_time_scaled_copies():
    p3, p5 = rule_case("3BM"), rule_case("5BM")
    poles3 = np.sort_complex(avc.avc_state_space(p3).poles()) * p3.cycle_time
    poles5 = np.sort_complex(avc.avc_state_space(p5).poles()) * p5.cycle_time
    np.testing.assert_allclose(poles3, poles5, rtol=1e-10)
    ratio = np.logspace(-1.5, 0.5, 50)
    np.testing.assert_allclose(lm.cycle_rate_response(p3, ratio),
                               lm.cycle_rate_response(p5, ratio), rtol=1e-9)
    np.testing.assert_allclose(modal.undamped_modes(p3).frequencies * p3.cycle_time,
                               modal.undamped_modes(p5).frequencies * p5.cycle_time, rtol=1e-12)
    assert p3.c / (2 * math.sqrt(p3.k2 * p3.M2)) == pytest.approx(0.02, rel=1e-12)


def test_natural_frequencies_against_the_cycle_rate_and_the_damping_c_gives():
    for case in parameters.CASES:
        p = parameters.TABLE_4_1[case]
        w = modal.undamped_modes(p).frequencies
        assert p.operating_frequency == pytest.approx(2 * math.pi / p.cycle_time)
        assert np.all(w / p.operating_frequency < 0.3)  # both resonances well below the cycle rate
        zeta = modal.modal_damping_ratios(p)[0]
        assert zeta[0] < 0.02 / 100 < 0.02 < zeta[1]
        # Rayleigh: the locked (in-phase) motion lies between the two natural frequencies
        u = np.ones(2)
        locked = math.sqrt(u @ avc.stiffness_matrix(p) @ u / (u @ avc.mass_matrix(p) @ u))
        assert locked == pytest.approx(math.sqrt((p.k1 + p.k3) / (p.M1 + p.M2)))
        assert w[0] <= locked <= w[1]


def test_normalised_response_static_limit():
    p = parameters.TABLE_4_1["3BM"]
    static = lm.cycle_rate_response(p, np.array([1e-6]))[0]
    K = avc.stiffness_matrix(p)
    assert static.real == pytest.approx(p.k3 * np.linalg.inv(K)[1, 1], rel=1e-6)


def test_the_printed_values_that_break_the_rule_change_little():
    for case in ("3BM", "5BM"):
        pr, ru = parameters.TABLE_4_1[case], rule_case(case)
        np.testing.assert_allclose(modal.undamped_modes(pr).frequencies,
                                   modal.undamped_modes(ru).frequencies, rtol=1e-3)
        z22 = [avc.avc_transfer_matrix(p, "newton")[1, 1] for p in (pr, ru)]
        zero = [np.max(np.abs(G.zeros())) for G in z22]
        assert abs(zero[0] / zero[1] - 1) < 1e-3
        poles = [np.sort_complex(G.poles()[G.poles().imag > 0]) for G in z22]
        assert np.all(np.abs(poles[0].real / poles[1].real - 1) < 0.01)


def test_impact_force_of_eq_3_6():
    f3, f5 = lm.harmonic_impact_force("3BM"), lm.harmonic_impact_force("5BM")
    assert f5 / f3 == pytest.approx((0.22 / 0.14) ** 2)
    assert f3 == pytest.approx(5.0 * 0.03 * (2 * math.pi / 0.22) ** 2)
    assert lm.pra_mass() == pytest.approx(5.0)
    assert lm.harmonic_impact_force("3BC") == pytest.approx(f3)  # forces do not enter eq. 3.6


def test_air_spring_geometry():
    s = lm.AirSpring()
    assert (s.stroke + s.crevice_length) / s.crevice_length == pytest.approx(s.compression_ratio)
    assert s.area == pytest.approx(math.pi * 0.038**2)
    # two cylinders of this bore and stroke make the 626 cc of Table A.1
    assert 2 * s.area * s.stroke * 1e6 == pytest.approx(626.0, abs=0.5)
    assert lm.air_spring_force(s.trapped_length) == pytest.approx(s.K1)  # eq. 3.1 at V1 = V2


def test_air_spring_force_matches_sympy_eq_3_2():
    s = lm.AirSpring()
    S = sy.air_spring_symbols()
    F = sp.lambdify(S["x"], sy.symbolic_air_spring_force().subs(
        {S["K1"]: s.K1, S["K2"]: s.K2, S["l"]: s.crevice_length, S["n"]: s.polytropic_index}))
    x = np.linspace(0.0, s.trapped_length, 7)
    np.testing.assert_allclose(lm.air_spring_force(x), F(x), rtol=1e-12)


def test_air_spring_stiffness_is_positive_and_matches_finite_differences():
    for spring in (lm.AirSpring(), lm.AirSpring(polytropic_index=1.3)):
        x = np.linspace(0.002, spring.trapped_length - 0.002, 9)
        h = 1e-7
        fd = -(lm.air_spring_force(x + h, spring) - lm.air_spring_force(x - h, spring)) / (2 * h)
        k = lm.air_spring_stiffness(x, spring)
        assert np.all(k > 0)
        np.testing.assert_allclose(k, fd, rtol=1e-6)
        assert np.all(np.diff(k) < 0)  # stiffer towards TDC


def test_secant_stiffness_lies_between_tangent_stiffnesses():
    s = lm.AirSpring()
    x_in = 0.5 * (s.stroke - lm.OperatingStroke().pra_travel)   # where a centred travel turns
    sec = (lm.air_spring_force(x_in) - lm.air_spring_force(s.trapped_length)) / (s.trapped_length - x_in)
    assert lm.air_spring_stiffness(s.trapped_length) < sec < lm.air_spring_stiffness(x_in)
    assert x_in == pytest.approx(0.0045)
    assert sec > 100 * parameters.TABLE_4_1["5BM"].k3  # far stiffer than any k3 of Table 4.1


def test_printed_resolution():
    assert fr.printed_resolution(5.113) == pytest.approx(0.0005)
    assert fr.printed_resolution(266.16) == pytest.approx(0.005)
    assert fr.printed_resolution(75.0) == pytest.approx(0.5)
    assert fr.printed_resolution(87.5) == pytest.approx(0.05)


def test_reproducers_are_registered_for_every_owned_key():
    keys = {v.key for v in printed_values("table_4_1.") + printed_values("section_3_3.")}
    assert keys <= set(rp.REPRODUCERS)
    assert {k for k in rp.REPRODUCERS if k.startswith(("table_4_1.", "section_3_3."))} == keys


@pytest.mark.parametrize("bad", [0.0, -0.22, float("nan"), float("inf"), "0.22", True, None])
def test_rule_rejects_bad_cycle_times(bad):
    with pytest.raises(ParameterError, match="cycle_time"):
        lm.table_4_1_rule(bad)


@pytest.mark.parametrize("field, value", [("zeta", 0.0), ("factor", -2.0),
                                          ("lg_block_over_pra", float("nan")),
                                          ("lm_block_over_forcer", "2.4")])
def test_parameter_rule_validates(field, value):
    with pytest.raises(ParameterError, match=field):
        lm.ParameterRule(**{field: value})


@pytest.mark.parametrize("changes, match", [({"compression_ratio": 1.0}, "compression_ratio"),
                                            ({"bore": -0.076}, "bore"),
                                            ({"trapped_length": 0.08}, "trapped_length"),
                                            ({"p_atm": float("nan")}, "p_atm")])
def test_air_spring_validates(changes, match):
    with pytest.raises(ParameterError, match=match):
        lm.AirSpring(**changes)


def test_other_bad_inputs_raise():
    with pytest.raises(ParameterError, match="x"):
        lm.air_spring_force(-0.001)
    with pytest.raises(ParameterError, match="x"):
        lm.air_spring_stiffness(0.05)
    with pytest.raises(ParameterError, match="pra_travel"):
        lm.OperatingStroke(pra_travel=0.0)
