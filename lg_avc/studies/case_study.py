"""Chapter VI: the features Tables 6.1 and 6.2 report on the LG response, the ranking
of the driven forces, and Appendix A's modal form of the LG before AVC.

Table 6.1 reports one resonance of ``z2/F2`` before AVC, Table 6.2 three
features of ``z22`` after AVC: the first (LM-labelled) resonance, the
anti-resonance (the LG "zero") and the second (LG-labelled) resonance. Each
feature is isolated in a band, located exactly from the roots and its true
extremum (:func:`exact_feature`), or read as a plot on a grid shows it
(:func:`sampled_feature`).
"""

from __future__ import annotations

import control as ct
import dataclasses
import math
import numpy as np

from lg_avc.assumptions import RANKING_TIE
from lg_avc.core.avc import avc_state_space, before_avc_state_space, force_matrix
from lg_avc.core.frequency import frequency_response, magnitude_db
from lg_avc.core.parameters import AVCParameters, CASES, get_case
from lg_avc.core.resolved import antiresonance_frequencies, damping_ratios, natural_frequencies, peak_search, resonance_frequencies, sampled_extremum
from lg_avc.core.validation import choice, reject

__all__ = ["FEATURES", "check_table", "check_feature", "exact_feature", "sampled_feature",
           "time_scaled_response", "case_response", "RANKING_METRICS", "rank_driven_forces",
           "before_avc_modal_state_space"]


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
_TABLES = tuple(FEATURES)


def check_table(table: str) -> str:
    """``table`` if it is "6.1" or "6.2", else :class:`ParameterError`."""
    return choice(_TABLES)("case_study", "table", table)


def check_feature(table: str, feature: str) -> str:
    """``feature`` if it is a feature of ``table``, else :class:`ParameterError`."""
    return choice(tuple(FEATURES[check_table(table)]))(f"Table {table}", "feature", feature)


def _feature_bands(sys: ct.LTI, table: str) -> dict[str, tuple[float, float]]:
    """Frequency band (rad/s) that holds exactly one feature of a table.

    Before AVC two octaves either side of the resonance; after AVC split at the
    geometric means of neighbouring resonance and anti-resonance frequencies.
    """
    poles, zeros = resonance_frequencies(sys), antiresonance_frequencies(sys)
    if (table == "6.1" and poles.size != 1) or (table == "6.2" and (poles.size, zeros.size) != (2, 1)):
        reject("case_study", "sys", "the LG response of Table " + table + (
            " (one oscillatory pole pair)" if table == "6.1" else
            " (two oscillatory pole pairs and one zero pair)"), sys.name)
    if table == "6.1":
        (w,) = poles
        return {"pole": (w / 4.0, 4.0 * w)}
    (w1, w2), (wz,) = poles, zeros
    s1, s2 = math.sqrt(w1 * wz), math.sqrt(wz * w2)
    return {"lm_pole": (w1 / 4.0, s1), "lg_zero": (s1, s2), "lg_pole": (s2, 4.0 * w2)}


@dataclasses.dataclass(frozen=True)
class _ExactFeature:
    """One feature located exactly: ``frequency`` (``|root|``, rad/s), ``damping_ratio``
    (``-Re/|root|``), ``peak`` (true extremum of ``|H|`` in the ``band``, rad/s)."""

    frequency: float
    damping_ratio: float
    peak: object
    band: tuple[float, float]


def exact_feature(sys: ct.LTI, table: str, feature: str) -> _ExactFeature:
    """Frequency and damping ratio of a feature from its root (what MATLAB's ``damp``
    reports), and its true extremum refined in the feature's band."""
    kind = FEATURES[check_table(table)][check_feature(table, feature)][0]
    band = _feature_bands(sys, table)[feature]
    roots = sys.poles() if kind == "max" else sys.zeros()
    order = 1 if feature == "lg_pole" else 0
    return _ExactFeature(float(natural_frequencies(roots)[order]),
                         float(damping_ratios(roots)[order]), peak_search(sys, band, kind), band)


def sampled_feature(sys: ct.LTI, table: str, feature: str, omega):
    """The extremum a plot on the grid ``omega`` (rad/s) shows in the feature's band.

    ``index`` of the result is its index on the whole grid.
    """
    kind = FEATURES[check_table(table)][check_feature(table, feature)][0]
    band = _feature_bands(sys, table)[feature]
    omega = np.asarray(omega, dtype=float)
    inside = np.flatnonzero((omega >= band[0]) & (omega <= band[1]))
    if inside.size == 0:
        reject("sampled_feature", "omega", f"a grid with a point in the band of {feature} "
               f"({band[0]:.4g}, {band[1]:.4g}) rad/s", omega)
    local = sampled_extremum(omega[inside], frequency_response(sys, omega[inside], 0, 0),
                             None, kind)
    return dataclasses.replace(local, index=int(inside[local.index]))


def time_scaled_response(case: AVCParameters | str, nu) -> np.ndarray:
    """``|z22(j nu / T)| / (F2 T^2)`` (1/kg) at the normalised frequencies ``nu = omega T``.

    With Table 4.1's rule every stiffness times ``T^2`` and ``c T`` are the same
    for all cases, so this collapses the three driven forces onto (almost) one curve.
    """
    p = get_case(case)
    T = p.cycle_time
    H = frequency_response(avc_state_space(p), np.asarray(nu, dtype=float) / T, "z2", "F2")
    return np.abs(H) / (p.F2 * T**2)


@dataclasses.dataclass(frozen=True)
class _CaseResponse:
    """The LG response ``z22`` of one driven force after AVC (and ``z2/F2`` before).

    Frequencies in rad/s (``|lambda|`` of the LM- and LG-dominated modes, ``|z|`` of
    the zero, ``2 pi / T``); ``*_db`` in dB re 1 m per unit input (the Table 4.1
    force, or 1 N): exact peaks, the H2 norm (RMS under unit white noise) and the
    values at the operating frequency before and after AVC, and with ``F1``
    applied too (``|z21 + z22|``); ``before_op``, ``after_op`` in m per unit input.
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
        """After minus before AVC at the operating frequency, dB (negative: AVC helps)."""
        return self.after_op_db - self.before_op_db

    @property
    def op_ratio(self) -> float:
        """Operating frequency over the LG resonance."""
        return self.operating_frequency / self.lg_resonance


def case_response(case: AVCParameters | str, input_scaling: str = "thesis",
                  name: str | None = None) -> _CaseResponse:
    """Resonances, exact peaks, RMS and operating-point response of ``z22`` for one case.

    ``case`` needs a ``cycle_time``; ``input_scaling`` is "thesis" or "newton";
    ``name`` labels it (default the case name, or "custom").
    """
    p = get_case(case)
    full = avc_state_space(p, input_scaling)
    sys = full[1, 1]
    (w1, w2), (wz,) = resonance_frequencies(sys), antiresonance_frequencies(sys)
    bands = _feature_bands(sys, "6.2")
    lm, lg = peak_search(sys, bands["lm_pole"], "max"), peak_search(sys, bands["lg_pole"], "max")
    w_op = p.operating_frequency
    after = float(np.abs(frequency_response(sys, [w_op], 0, 0))[0])
    before = float(np.abs(frequency_response(before_avc_state_space(p, input_scaling), [w_op], 0, 0))[0])
    both = float(np.abs(frequency_response(full, [w_op])[1, :, 0].sum()))
    db = lambda x: float(magnitude_db(np.asarray(x)))
    return _CaseResponse(name or (case if isinstance(case, str) else "custom"), float(w1), float(w2),
                         float(wz), lm.magnitude_db, lg.magnitude_db, db(ct.norm(sys, 2)), w_op,
                         db(before), db(after), before, after, db(both))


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


@dataclasses.dataclass(frozen=True)
class _Ranking:
    """The driven forces ordered by each criterion of :data:`RANKING_METRICS`.

    ``orders``: criterion -> groups of cases, best first (a group: cases that tie).
    """

    responses: tuple[_CaseResponse, ...]
    orders: dict[str, tuple[tuple[str, ...], ...]]
    input_scaling: str

    def best(self, metric: str) -> tuple[str, ...]:
        """The case(s) ranked first by ``metric``."""
        return self.orders[metric][0]

    def order_text(self, metric: str) -> str:
        """E.g. ``"5BM > 3BM = 3BC"``."""
        return " > ".join(" = ".join(group) for group in self.orders[metric])


def rank_driven_forces(cases=CASES, input_scaling: str = "thesis", tie_db: float = RANKING_TIE.value,
                       tie_rel: float = 1e-6) -> _Ranking:
    """Rank the driven forces by the LG response after AVC (section 6.2).

    Two cases tie for a dB criterion within ``tie_db`` dB (0.05 dB: below what a
    Bode plot shows, above the effect of Table 4.1's rounding), for the frequency
    criterion within ``tie_rel`` relative.
    """
    responses = tuple(case_response(c, input_scaling) for c in cases)
    orders = {}
    for metric, (_, higher) in RANKING_METRICS.items():
        groups: list[list[str]] = []
        last = None
        for r in sorted(responses, key=lambda r: getattr(r, metric), reverse=higher):
            v = getattr(r, metric)
            tie = tie_rel * abs(last) if metric == "lg_resonance" and last is not None else tie_db
            if last is not None and abs(v - last) <= tie:
                groups[-1].append(r.case)
            else:
                groups.append([r.case])
                last = v
        orders[metric] = tuple(tuple(g) for g in groups)
    return _Ranking(responses, orders, input_scaling)


def before_avc_modal_state_space(p: AVCParameters | str, zeta: float = 0.0,
                                 input_scaling: str = "thesis") -> ct.StateSpace:
    """Modal state space of eq. A.1 built the way section 4.4 builds it.

    One mode: ``phi = 1/sqrt(M2)`` (``phi M2 phi = 1``, eq. 4.30), ``omega^2 =
    phi k3 phi`` (eq. 4.31), ``F_p = phi F2`` (eq. 4.41), ``x_p'' + 2 zeta omega
    x_p' + omega^2 x_p = F_p u`` and ``z2 = phi x_p``; eq. A.3 exactly for
    ``zeta = 0`` (the LG alone has no damper), an assumed modal ratio otherwise.
    """
    p = get_case(p)
    gain = force_matrix(p, input_scaling)[1, 1]
    phi = 1.0 / math.sqrt(p.M2)
    w = math.sqrt(phi * p.k3 * phi)
    return ct.ss([[0.0, 1.0], [-w**2, -2.0 * zeta * w]], [[0.0], [phi * gain]], [[phi, 0.0]],
                 [[0.0]], inputs=["F2"], outputs=["z2"], states=["x_p", "x_p_dot"],
                 name="before_avc_modal")
