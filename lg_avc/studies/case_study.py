"""The features Tables 6.1 and 6.2 report on the LG response, located exactly.

Table 6.1 reports one resonance of the LG before AVC, Table 6.2 three features
of ``z22`` after AVC: the first (LM-labelled) resonance, the anti-resonance
(the LG "zero") and the second (LG-labelled) resonance. For any SISO system
with that structure, this module isolates each feature in a frequency band
(:func:`feature_bands`), finds its exact frequency and damping from the roots
and its true extremum (:func:`exact_feature`), and what a plot on a given grid
shows of it (:func:`sampled_feature`).

The three driven forces as one system on three time scales: the products
Table 4.1's rule keeps equal, and the LG response on the normalised frequency
``omega T`` (at given points, or on a resolving grid with its exact peaks).

Which driven force is "most suitable"? The LG response after AVC of each case
by several measures, and the driven forces ranked by each.

Appendix A: the LG before AVC in modal form, built the way section 4.4 builds it.
"""

from __future__ import annotations

import control as ct
import dataclasses
import math
import numpy as np

from lg_avc.assumptions import RANKING_TIE
from lg_avc.core.avc import INPUT_SCALINGS, avc_state_space, before_avc_state_space, force_matrix
from lg_avc.core.frequency import frequency_response, magnitude_db
from lg_avc.core.parameters import AVCParameters, CASES, CASE_RULE, OPERATING_CASE_RULE, get_case
from lg_avc.core.resolved import Extremum, ResolvedResponse, antiresonance_frequencies, damping_ratios, natural_frequencies, peak_search, resolved_response, resonance_frequencies, sampled_extremum
from lg_avc.core.validation import FREQUENCIES_RULE, GRID_RULE, NONNEGATIVE, POSITIVE, ParameterError, SYSTEM_RULE, checked, choice, optional, reject, sequence, text, unchanged

__all__ = ["FEATURES", "TABLES", "check_table", "check_feature", "feature_bands", "ExactFeature", "exact_feature", "sampled_feature", "scaling_invariants", "time_scaled_response", "resolved_time_scaled_response", "CaseResponse", "case_response", "RANKING_METRICS", "Ranking", "rank_driven_forces", "before_avc_modal_state_space"]


#: Features of each table: name -> (kind of extremum, words).
FEATURES = {
    "6.1": {"pole": ("max", "LG pole (before AVC)")},
    "6.2": {
        "lm_pole": ("max", "LM pole"),
        "lg_zero": ("min", "LG zero"),
        "lg_pole": ("max", "LG pole"),
    },
}

#: The two tables.
TABLES = tuple(FEATURES)


@checked(table=choice(TABLES))
def check_table(table: str) -> str:
    """``table`` if it is "6.1" or "6.2", else :class:`ParameterError`."""
    return choice(TABLES)("case_study", "table", table)


@checked(table=choice(TABLES), feature=text())
def check_feature(table: str, feature: str) -> str:
    """``feature`` if it is a feature of ``table``, else :class:`ParameterError`."""
    return choice(tuple(FEATURES[table]))(f"Table {table}", "feature", feature)


@checked(sys=SYSTEM_RULE, table=choice(TABLES))
def feature_bands(sys: ct.LTI, table: str) -> dict[str, tuple[float, float]]:
    """Frequency band (rad/s) that isolates each feature of a table.

    Before AVC: one octave pair around the resonance. After AVC the bands
    are split at the geometric means of neighbouring resonance and
    anti-resonance frequencies, so each band holds exactly one feature.
    """
    check_table(table)
    poles = resonance_frequencies(sys)
    zeros = antiresonance_frequencies(sys)
    if (table == "6.1" and poles.size != 1) or (table == "6.2" and (poles.size, zeros.size) != (2, 1)):
        reject("feature_bands", "sys", "the LG response of Table " + table + (
            " (one oscillatory pole pair)" if table == "6.1" else
            " (two oscillatory pole pairs and one zero pair)"), sys.name)
    if table == "6.1":
        (w,) = poles
        return {"pole": (w / 4.0, 4.0 * w)}
    w1, w2 = poles
    (wz,) = zeros
    s1, s2 = math.sqrt(w1 * wz), math.sqrt(wz * w2)
    return {"lm_pole": (w1 / 4.0, s1), "lg_zero": (s1, s2), "lg_pole": (s2, 4.0 * w2)}


@dataclasses.dataclass(frozen=True)
class ExactFeature:
    """One feature of a table located exactly (see :func:`exact_feature`).

    Attributes
    ----------
    frequency : float
        ``|lambda|`` of the pole or ``|z|`` of the zero, rad/s.
    damping_ratio : float
        ``-Re/|.|`` of that root.
    peak : Extremum
        True extremum of ``|H|`` in the band (refined).
    band : tuple of float
        The feature's band, rad/s.
    """

    frequency: float
    damping_ratio: float
    peak: Extremum
    band: tuple[float, float]


@checked(sys=SYSTEM_RULE, table=choice(TABLES), feature=text())
def exact_feature(sys: ct.LTI, table: str, feature: str) -> ExactFeature:
    """Exact frequency and damping ratio from the roots, and the true extremum.

    The frequency is ``|lambda|`` of the pole (or ``|z|`` of the zero), what
    MATLAB's ``damp`` reports; the extremum is refined by
    :func:`lg_avc.core.resonance.peak_search` in the feature's band.
    """
    kind = FEATURES[check_table(table)][check_feature(table, feature)][0]
    band = feature_bands(sys, table)[feature]
    roots = sys.poles() if kind == "max" else sys.zeros()
    order = 1 if feature == "lg_pole" else 0
    return ExactFeature(float(natural_frequencies(roots)[order]),
                        float(damping_ratios(roots)[order]), peak_search(sys, band, kind), band)


@checked(sys=SYSTEM_RULE, table=choice(TABLES), feature=text(), omega=GRID_RULE)
def sampled_feature(sys: ct.LTI, table: str, feature: str, omega) -> Extremum:
    """The extremum a plot on the grid ``omega`` (rad/s) shows in the feature's band.

    ``index`` of the result is the index on the whole grid.
    """
    kind = FEATURES[check_table(table)][check_feature(table, feature)][0]
    band = feature_bands(sys, table)[feature]
    inside = np.flatnonzero((omega >= band[0]) & (omega <= band[1]))
    if inside.size == 0:
        reject("sampled_feature", "omega", f"a grid with a point in the band of {feature} "
               f"({band[0]:.4g}, {band[1]:.4g}) rad/s", omega)
    local = sampled_extremum(omega[inside], frequency_response(sys, omega[inside], 0, 0),
                             None, kind)
    return Extremum(local.frequency, local.magnitude, int(inside[local.index]))


@checked(case=OPERATING_CASE_RULE)
def scaling_invariants(case: AVCParameters | str) -> dict[str, float]:
    """Products that the Table 4.1 parameter rule keeps (nearly) equal across cases.

    ``k T^2`` (N s^2/m = kg), ``c T`` (kg) and ``F T^2`` (N s^2) with ``T`` the
    cycle time. If the masses and the first two agree, the cases are one
    dynamical system on the time scale ``T``: every frequency scales as
    ``1/T`` and every displacement per unit input as ``F T^2``.
    """
    p = get_case(case)
    if p.cycle_time is None:
        raise ParameterError("scaling_invariants needs AVCParameters.cycle_time > 0 s")
    T = p.cycle_time
    return {"k1 T^2": p.k1 * T**2, "k2 T^2": p.k2 * T**2, "k3 T^2": p.k3 * T**2,
            "c T": p.c * T, "F2 T^2": p.F2 * T**2}


@checked(case=OPERATING_CASE_RULE, nu=FREQUENCIES_RULE)
def time_scaled_response(case: AVCParameters | str, nu) -> np.ndarray:
    """``|z22(j nu / T)| / (F2 T^2)`` (1/kg) against the normalised frequency ``nu = omega T``.

    Collapses the three driven forces onto (almost) one curve; see
    :func:`scaling_invariants`.
    """
    p = get_case(case)
    if p.cycle_time is None:
        raise ParameterError("time_scaled_response needs AVCParameters.cycle_time > 0 s")
    nu = np.asarray(nu, dtype=float)
    H = frequency_response(avc_state_space(p), nu / p.cycle_time, "z2", "F2")
    return np.abs(H) / (p.F2 * p.cycle_time**2)



@checked(case=OPERATING_CASE_RULE, nu_min=POSITIVE, nu_max=POSITIVE)
def resolved_time_scaled_response(case: AVCParameters | str, nu_min: float,
                                  nu_max: float) -> ResolvedResponse:
    """:func:`time_scaled_response` on a resolving grid from ``nu_min`` to ``nu_max``.

    The frequency of the result is ``nu = omega T`` (rad, unit "1") and its
    response ``z22 / (F2 T^2)`` (1/kg), with the exact peaks and dips.
    """
    if not nu_max > nu_min:
        reject("resolved_time_scaled_response", "nu_max", f"a finite real number > nu_min = "
               f"{nu_min:g}", nu_max)
    p = case
    T = p.cycle_time
    r = resolved_response(avc_state_space(p), nu_min / T, nu_max / T, "z2", "F2")
    return r.scaled(T, 1.0 / (p.F2 * T**2), "1")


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


@checked(p=CASE_RULE, zeta=NONNEGATIVE, input_scaling=choice(INPUT_SCALINGS))
def before_avc_modal_state_space(p: AVCParameters | str, zeta: float = 0.0,
                                 input_scaling: str = "thesis") -> ct.StateSpace:
    """Modal state space of eq. A.1, built the way section 4.4 builds it.

    One mode: mass-normalised shape ``phi = 1/sqrt(M2)`` (``phi M2 phi = 1``,
    eq. 4.30), ``omega^2 = phi k3 phi = k3/M2`` (eq. 4.31), modal force
    ``F_p = phi F2`` (eq. 4.41), ``x_p'' + 2 zeta omega x_p' + omega^2 x_p = F_p u``
    and the physical output ``z2 = phi x_p``. With ``zeta = 0`` it is eq. A.3
    exactly; ``zeta`` is an assumed modal damping ratio like the 2 % of
    section 4.4.6 (the LG alone has no damper: ``c`` acts between LM and LG).

    Parameters
    ----------
    p : AVCParameters or str
    zeta : float
        Modal damping ratio, >= 0.
    input_scaling : {"thesis", "newton"}
    """
    p = get_case(p)
    if isinstance(zeta, bool) or not isinstance(zeta, (int, float)) or not math.isfinite(zeta) \
            or zeta < 0:
        raise ParameterError(f"zeta must be a finite real number >= 0; got {zeta!r}")
    gain = force_matrix(p, input_scaling)[1, 1]
    phi = 1.0 / math.sqrt(p.M2)
    w = math.sqrt(phi * p.k3 * phi)
    return ct.ss([[0.0, 1.0], [-w**2, -2.0 * zeta * w]], [[0.0], [phi * gain]], [[phi, 0.0]],
                 [[0.0]], inputs=["F2"], outputs=["z2"], states=["x_p", "x_p_dot"],
                 name="before_avc_modal")
