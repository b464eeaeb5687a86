"""lg_avc.audit.errata: every entry re-derived, and every derived form checked numerically
against the model of lg_avc.core.avc / lg_avc.core.modal at random parameter values."""

import dataclasses
import math

import numpy as np
import pytest
import sympy as sp
from helpers import random_avc_parameters

from lg_avc.core import avc
from lg_avc.core import frequency as fr
from lg_avc.core import modal
from lg_avc.core import parameters
from lg_avc.audit import consequences as cq
from lg_avc.audit import errata as er
from lg_avc.audit import symbolic as sy
from lg_avc.audit.ledger import ledger
from lg_avc.audit.printed import printed_value
from lg_avc.audit.printed_forms import printed_form
from lg_avc.presentation import tables as tb
from lg_avc.studies import methodology as lm

RNG = np.random.default_rng(2009)


def random_parameters(n=4, seed=2009):
    return random_avc_parameters(n, seed)


def parameter_values(p):
    """Symbol name -> value; the undefined 'c1', 'c4' of eq. 4.9 read as ``c``."""
    return {"M1": p.M1, "M2": p.M2, "k1": p.k1, "k2": p.k2, "k3": p.k3, "c": p.c,
            "c_1": p.c, "c_4": p.c, "F1": p.F1, "F2": p.F2}


def at(expr, values):
    """Substitute values by symbol name."""
    expr = sp.sympify(expr)
    return expr.subs({f: values[f.name] for f in expr.free_symbols if f.name in values})


@pytest.fixture(scope="module")
def derived():
    return {e.id: e.derived() for e in er.ERRATA + er.CONFIRMED}


def by_id(id_):
    return er.erratum(id_)


# ---------------------------------------------------------------- the list itself

def test_every_erratum_holds_and_every_confirmation_agrees():
    assert len(er.ERRATA) >= 20
    for e in er.ERRATA:
        assert e.holds(), e.id
    for c in er.CONFIRMED:
        assert c.agrees(), c.id


def test_ids_unique_and_fields_valid():
    entries = er.ERRATA + er.CONFIRMED
    ids = [e.id for e in entries]
    assert len(ids) == len(set(ids))
    for e in er.ERRATA + er.CONFIRMED:
        assert e.impact in er.IMPACTS and e.impact != "unassessed", e.id
        assert e.chapter in ("Abstract", "III", "IV", "V", "VI", "VII", "Appendix A", "Appendix E"), e.id
        assert e.location and e.title and e.check and e.consequence


def test_audit_covers_the_required_equations():
    located = " ".join(e.location for e in er.ERRATA + er.CONFIRMED)
    for required in ("Eq. 4.8", "Eq. 4.9", "Eq. 4.13", "Eq. 4.40", "Eq. 4.44", "Table 4.1",
                     "Eq. A.8", "Section 6.1", "Abstract", "Eq. 3.2"):
        assert required in located, required


def test_the_errata_collect_chapter_v():
    chapters = {e.chapter for e in er.ERRATA}
    assert {"IV", "V"} <= chapters


# ---------------------------------------------------------------- Chapter IV, numerically

def test_transfer_function_entries_equal_the_numeric_model(derived):
    ids = {(0, 0): "eq4_9a_z11", (0, 1): "eq4_9b_z12_sign", (1, 0): "eq4_9c_z21",
           (1, 1): "eq4_9d_z22"}
    for p in random_parameters():
        G = avc.avc_transfer_matrix(p, "newton")
        den = np.poly1d(avc.characteristic_polynomial(p))
        values = parameter_values(p)
        for s0 in (0.4 + 2.0j, -0.1 + 7.0j):
            Gs = np.asarray(G(s0))
            for (i, j), id_ in ids.items():
                value = complex(at(derived[id_], dict(values, s=s0, Den=den(s0))))
                assert value == pytest.approx(Gs[i, j], rel=1e-10), id_


def test_printed_transfer_functions_differ_numerically():
    p = parameters.TABLE_4_1["3BM"]
    G = avc.avc_transfer_matrix(p, "newton")
    den = np.poly1d(avc.characteristic_polynomial(p))
    s0 = 0.3 + 3.0j
    values = dict(parameter_values(p), s=s0, Den=den(s0))
    Gs = np.asarray(G(s0))
    for (i, j), id_ in {(0, 0): "eq4_9a_z11", (0, 1): "eq4_9b_z12_sign",
                        (1, 1): "eq4_9d_z22"}.items():
        assert abs(complex(at(by_id(id_).printed(), values)) - Gs[i, j]) > 1e-3 * abs(Gs[i, j])


def test_characteristic_polynomial_entries(derived):
    for p in random_parameters():
        coeffs = avc.characteristic_polynomial(p)
        values = parameter_values(p)
        assert float(at(derived["eq4_8_constant_term"], values)) == pytest.approx(coeffs[-1])
        np.testing.assert_allclose(np.array(at(derived["eq4_8_s4_to_s1"], values), dtype=float).ravel(),
                                   coeffs[:4], rtol=1e-12)
        s0 = 0.7 - 1.3j
        first = complex(at(derived["eq4_8_first_line"], dict(values, s=s0)))
        assert first == pytest.approx(np.polyval(coeffs, s0), rel=1e-12)


def test_state_matrix_entries(derived):
    for p in random_parameters(n=2):
        ss = avc.avc_state_space(p, "thesis")
        values = parameter_values(p)
        AB = np.array(at(derived["eq4_16_state_matrices"], values), dtype=float)
        np.testing.assert_allclose(AB, np.hstack([ss.A, ss.B]), rtol=1e-12)
        np.testing.assert_allclose(np.array(derived["eq4_15_direct_transmission"], dtype=float), ss.D)
        np.testing.assert_allclose(np.array(derived["eq4_17a_output_matrix"], dtype=float), ss.C)
        u = RNG.normal(size=2)
        Bu = np.array(at(derived["eq4_13_input_term"], dict(values, u1=u[0], u2=u[1])),
                      dtype=float).ravel()
        np.testing.assert_allclose(Bu, ss.B @ u, rtol=1e-12)


def test_modal_entries_equal_the_modal_model(derived):
    for p in random_parameters(n=3):
        modes = modal.undamped_modes(p)
        w = modes.frequencies
        assert float(at(derived["eq4_42a_rigid_body_mode"], parameter_values(p))) == \
            pytest.approx(np.prod(w**2), rel=1e-12)
        zeta = 0.02
        mss = modal.modal_state_space(p, zeta)
        AB = at(derived["eq4_44_modal_state_space"],
                {"omega1": w[0], "omega2": w[1], "zeta1": zeta, "zeta2": zeta, "F_p1": 0.0,
                 "F_p2": 0.0})
        A = np.array(AB[:, :4], dtype=float)
        np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(A)),
                                   np.sort_complex(np.linalg.eigvals(mss.A)), rtol=1e-12)
        Phi = modes.shapes
        C = np.array(at(derived["eq4_45_modal_output"],
                        {"phi11": Phi[0, 0], "phi12": Phi[0, 1], "phi21": Phi[1, 0],
                         "phi22": Phi[1, 1]}), dtype=float)
        np.testing.assert_allclose(C, mss.C, rtol=1e-12)


def test_printed_modal_model_has_a_rigid_body_pole_pair():
    for case in ("3BM", "5BM"):
        printed = cq.printed_modal_state_space(case)
        poles = np.sort(np.abs(printed.poles()))
        assert poles[0] == 0.0 and poles[1] == 0.0
        derived = modal.modal_state_space(case, input_scaling="newton")
        assert np.min(np.abs(derived.poles())) > 1.0
        # mode 2 (the upper pole of largest modulus) is the same in both
        mode_2 = lambda sys: max(sys.poles()[sys.poles().imag > 0], key=abs)  # noqa: E731
        np.testing.assert_allclose(mode_2(printed), mode_2(derived))


def test_printed_modal_model_scales_its_inputs_as_the_derived_one():
    # a unit "thesis" input is the Table 4.1 force: the newton model's columns times F1, F2,
    # as for the derived modal model
    for case in ("3BM", "5BM"):
        p = parameters.TABLE_4_1[case]
        newton, thesis = (cq.printed_modal_state_space(case, input_scaling=s) for s in ("newton", "thesis"))
        np.testing.assert_allclose(thesis.B, newton.B @ np.diag([p.F1, p.F2]), rtol=1e-13)
        np.testing.assert_array_equal(thesis.A, newton.A)
        derived = [modal.modal_state_space(p, 0.05, s).B for s in ("newton", "thesis")]
        np.testing.assert_allclose(derived[1], derived[0] @ np.diag([p.F1, p.F2]), rtol=1e-13)


def test_eq_4_40_is_indefinite_for_any_m_and_k():
    for m, k in RNG.uniform(0.1, 100.0, (4, 2)):
        eig = cq.eq_4_40_state_eigenvalues(m, k)
        real = eig[np.abs(eig.imag) < 1e-12]
        assert np.count_nonzero(real.real > 0) == 1
        assert np.max(real.real) == pytest.approx(math.sqrt((math.sqrt(45) - 5) / 2 * k / m))


def test_time_domain_entries(derived):
    sigma, omega, a, b, t, phi = RNG.normal(size=6)
    motion = float(at(derived["eq4_24_real_motion"],
                      {"sigma": sigma, "omega": omega, "a": a, "b": b, "t": t}))
    assert motion == pytest.approx(2 * (np.exp((sigma + 1j * omega) * t) * (a + 1j * b)).real)
    printed = float(at(by_id("eq4_24_real_motion").printed(), {"sigma": sigma, "a": a, "t": t}))
    assert printed == pytest.approx(2 * np.exp(sigma * t) * a)
    phase = float(at(derived["eq4_28_phase"], {"omega": omega, "t": t, "phi": phi}))
    assert phase == pytest.approx(math.sin(omega * t + phi))
    printed = float(at(by_id("eq4_28_phase").printed(), {"omega": omega, "t": t, "phi": phi}))
    assert printed == pytest.approx(math.exp(phi) * math.sin(omega * t))


# ---------------------------------------------------------------- Appendix A, Chapter III, VI

def test_appendix_a_entries(derived):
    for p in random_parameters(n=2):
        ss = avc.before_avc_state_space(p, "thesis")
        values = dict(parameter_values(p), zeta=0.0, x1=1.0, x2=0.0)
        AB = np.array(at(derived["eqA_6_state_matrices"], values), dtype=float)
        np.testing.assert_allclose(AB, np.hstack([ss.A, ss.B]), rtol=1e-12)
        np.testing.assert_allclose(float(at(derived["eqA_7_output_equation"], values)[0]),
                                   (ss.C @ np.array([1.0, 0.0]))[0])
        Ap = np.array(at(derived["eqA_8_modal_drops_k3"], values), dtype=float)
        np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(Ap[:, :2])),
                                   np.sort_complex(ss.poles()), rtol=1e-12)
        # mass-normalised shape times the modal force = the physical input column
        assert Ap[1, 2] / math.sqrt(p.M2) == pytest.approx(ss.B[1, 0])
    # the printed eq. A.11 is a double integrator; the derived modal form (zeta = 0) oscillates
    assert np.all(np.linalg.eigvals(np.array(printed_form("eq. A.11")[0], dtype=float)) == 0)
    A = at(sy.modal_state_matrices(before_avc=True)[0],
           dict(parameter_values(parameters.TABLE_4_1["3BM"]), zeta=0.0))
    assert np.all(np.abs(np.linalg.eigvals(np.array(A, dtype=float)).imag) > 1.0)


def test_air_spring_slope_entry(derived):
    spring = lm.AirSpring()
    values = {"K1": spring.K1, "K2": spring.K2, "l": spring.crevice_length,
              "n": spring.polytropic_index}
    for x in (0.0, 0.01, 0.03):
        slope = float(at(derived["eq3_4_linear_spring_slope"], dict(values, x=x)))
        assert slope == pytest.approx(-lm.air_spring_stiffness(x), rel=1e-12)
        assert slope < 0


def test_table_4_1_entries(derived):
    assert derived["table4_1_k2_3bm"] == pytest.approx(lm.table_4_1_rule(0.22).k2)
    assert derived["table4_1_c_5bm"] == pytest.approx(lm.table_4_1_rule(0.14).c)
    from sympy.physics import units as u
    assert derived["table4_1_stiffness_units"] == u.second ** -2
    assert by_id("table4_1_stiffness_units").printed() == u.kilogram / u.second**2
    # the consequence texts: frequencies and anti-resonance < 0.1 %, decay rates < 0.2 % (3BM);
    # 5BM: decay rates change by a fraction of a percent, frequencies by < 0.01 %
    def z22(case, rule):   # (upper poles of z22, |its zero|, natural frequencies)
        p = parameters.TABLE_4_1[case]
        if rule:
            v = lm.table_4_1_rule(p.cycle_time, p.M2)
            p = p.replace(k1=v.k1, k2=v.k2, k3=v.k3, c=v.c)
        G = avc.avc_transfer_matrix(p, "newton")[1, 1]
        poles = np.sort_complex(G.poles()[G.poles().imag > 0])
        return poles, np.max(np.abs(G.zeros())), modal.undamped_modes(p).frequencies

    rel = lambda a, b: np.abs(np.asarray(a) / np.asarray(b) - 1)  # noqa: E731
    (p3, z3, w3), (r3, y3, v3) = z22("3BM", False), z22("3BM", True)
    assert np.all(rel(w3, v3) < 1e-3) and rel(z3, y3) < 1e-3
    assert np.all(rel(p3.real, r3.real) < 2e-3)
    (p5, _, _), (r5, _, _) = z22("5BM", False), z22("5BM", True)
    assert np.all(rel(p5.real, r5.real) < 1e-2) and np.all(rel(p5.imag, r5.imag) < 1e-4)


def test_before_avc_stability_entry(derived):
    assert derived["sec6_1_unstable_before_avc"] == 0
    for case in parameters.CASES:
        poles = avc.before_avc_state_space(case).poles()
        assert np.all(np.abs(poles.real) < 1e-12)
        # the dB shift between input units is 20 log10 F2 at any frequency
        p = parameters.TABLE_4_1[case]
        for w in (0.5, 3.0, 40.0):
            thesis, newton = (20 * np.log10(np.abs(fr.frequency_response(
                avc.before_avc_transfer_function(p, u), [w])[0, 0, 0])) for u in ("thesis", "newton"))
            assert thesis - newton == pytest.approx(20 * math.log10(p.F2))


# ---------------------------------------------------------------- the RHP verdict

def test_rhp_verdict_for_every_case():
    for row in cq.rhp_verdict():
        assert row["derived_rhp"] == 0 and row["derived_real_rhp"] == 0
        assert row["printed_rhp"] == 1 and row["printed_real_rhp"] == 1
        assert row["printed_constant"] < 0 and row["printed_positive_root"] > 0
        assert row["first_line_rhp"] == 0


def test_derived_polynomial_has_no_rhp_root_for_random_parameters():
    constant = printed_form("eq. 4.8 coefficients")[-1]
    s = sy.avc_symbols()["s"]
    for p in random_parameters(n=10, seed=7):
        assert np.all(np.roots(avc.characteristic_polynomial(p)).real < 0)
        if float(at(constant, parameter_values(p))) < 0:
            # one sign change (Descartes): exactly one positive real root
            den = sp.expand(at(printed_form("eq. 4.8 second line"), parameter_values(p)))
            assert den.free_symbols == {s}
            printed = np.roots([float(a) for a in sp.Poly(den, s).all_coeffs()])
            real = printed[np.abs(printed.imag) <= 1e-9 * np.abs(printed).max()].real
            assert np.count_nonzero(real > 0) == 1


def test_derived_rhp_count_is_symbolic(derived):
    assert derived["abstract_real_rhp_pole"] == 0
    assert by_id("abstract_real_rhp_pole").printed() == 1
    assert derived["sec7_3_no_rhp"] == 0


def test_printed_z22_has_rhp_zeros():
    for case in ("3BM", "5BM"):
        p = parameters.TABLE_4_1[case]
        zeros = cq.printed_z22(p).zeros()
        np.testing.assert_allclose(zeros.real, p.c / (2 * p.M2), rtol=1e-9)
        derived_zero = np.max(np.abs(avc.avc_transfer_matrix(p, "newton")[1, 1].zeros()))
        table = printed_value(f"table_6_2.{case.lower()}.lg_zero_frequency").value
        # Table 6.2's zero is nearer the derived numerator than the printed one
        assert abs(table - derived_zero) < abs(table - np.max(np.abs(zeros)))


def test_stability_ledger_rows_follow_the_printed_values():
    rows = {r.key: r for r in ledger([printed_value("abstract.all.rhp_real_poles"),
                                      printed_value("section_4_2_3.all.rhp_poles"),
                                      printed_value("section_7_3.all.rhp_poles")])}
    abstract = rows["abstract.all.rhp_real_poles"]
    assert abstract.status == "explained" and abstract.reproduced == 0
    # two candidate sources predict the pole: the misprinted eq. 4.8 and eq. 4.40
    assert abstract.hypothesis == "rhp_eq_4_8" and abstract.rivals == ("rhp_eq_4_40",)
    assert dict(abstract.tried) == {"rhp_eq_4_8": 1.0, "rhp_eq_4_40": 1.0}
    assert rows["section_4_2_3.all.rhp_poles"].status == "reproduced"
    assert rows["section_7_3.all.rhp_poles"].status == "reproduced"
    flipped = dataclasses.replace(printed_value("abstract.all.rhp_real_poles"), value=0.0)
    assert ledger([flipped])[0].status == "reproduced"
    wrong = dataclasses.replace(printed_value("section_7_3.all.rhp_poles"), value=2.0)
    assert ledger([wrong])[0].status == "not reproducible"


def test_eq_4_40_has_one_real_rhp_pole_for_any_positive_m_and_k():
    for m, k in ((1.0, 1.0), (25.0, 165.29), (10.0, 1e4)):
        eig = cq.eq_4_40_state_eigenvalues(m, k)
        real = eig[np.abs(eig.imag) < 1e-9 * np.abs(eig).max()]
        assert np.sum(real.real > 0) == 1
        # det K = -5 k^2: the real pair is +-sqrt(lambda k/m) with lambda the negative
        # eigenvalue of [[4, -3], [-3, 1]], (5 - sqrt(45))/2
        assert real.real.max() == pytest.approx(np.sqrt((np.sqrt(45) - 5) / 2 * k / m), rel=1e-9)


# ---------------------------------------------------------------- machinery

def test_differs():
    x = sp.Symbol("x", real=True)
    assert not er.differs(sp.sin(x)**2 + sp.cos(x)**2, 1)
    assert er.differs(sp.Matrix([1, 2]), sp.Matrix([[1, 2]]))
    assert er.differs(266.16, 266.4577, abs_tol=0.005)
    assert not er.differs(101.17, 101.1684, abs_tol=0.005)
    assert er.differs(sp.Eq(sp.im(x), 0), sp.re(x) > 0)
    assert not er.differs((x + 1)**2, x**2 + 2 * x + 1)
    assert er.differs(sp.Matrix([x]), x)


def test_reports_render():
    e = by_id("eq4_8_constant_term")
    md = tb.ErratumReport(e)._repr_markdown_()
    assert md.count("$$") == 4 and e.id in md and "differs" in md
    assert e.id in repr(tb.ErratumReport(e))
    big = er.Erratum("big", "Eq. 0", "IV", "t", lambda: sp.Matrix(30, 30, lambda i, j: i * j + 1),
                    lambda: 0, "c", "q")
    assert "characters" in repr(tb.ErratumReport(big)) and "characters" in tb.ErratumReport(big)._repr_markdown_()
    assert "Δ" in repr(tb.Formulas([("Δ", 1)]))


def test_an_unknown_id_names_the_known_ones():
    with pytest.raises(KeyError, match="known"):
        er.erratum("eq9_9")
