"""The features Tables 6.1 and 6.2 report on the LG response, located exactly.

Table 6.1 reports one resonance of the LG before AVC, Table 6.2 three features
of ``z22`` after AVC: the first (LM-labelled) resonance, the anti-resonance
(the LG "zero") and the second (LG-labelled) resonance. For any SISO system
with that structure, this module isolates each feature in a frequency band
(:func:`feature_bands`), finds its exact frequency and damping from the roots
and its true extremum (:func:`exact_feature`), and what a plot on a given grid
shows of it (:func:`sampled_feature`).
"""

from __future__ import annotations

import dataclasses
import math

import control as ct
import numpy as np

from lg_avc.core.arguments import GRID_RULE, SYSTEM_RULE
from lg_avc.core.frequency import frequency_response
from lg_avc.core.resonance import (
    Extremum,
    antiresonance_frequencies,
    damping_ratios,
    natural_frequencies,
    peak_search,
    resonance_frequencies,
    sampled_extremum,
)
from lg_avc.core.validation import checked, choice, reject, text

__all__ = ["FEATURES", "TABLES", "check_table", "check_feature", "feature_bands",
           "ExactFeature", "exact_feature", "sampled_feature"]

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
