"""Tables 6.1 and 6.2 against the model: the MATLAB-grid hypothesis, the model
hypotheses, every printed cell recomputed, and Appendix A's printed modal form.
"""

from lg_avc.audit.case_study.appendix_a import (  # noqa: F401
    AppendixAForm,
    appendix_a_checks,
    thesis_before_avc_modal_state_space,
)
from lg_avc.audit.case_study.cells import (  # noqa: F401
    COUPLING_VARIANTS,
    CellComparison,
    FeatureValues,
    GridPoint,
    compare_cell,
    comparisons,
    coupling_variant_misses,
    feature_values,
    fit_damping_matrix,
    grid_consistency,
    grid_points,
    paired_comparisons,
    parse_cell_key,
    printed_points,
    sibling_frequency,
)
from lg_avc.audit.case_study.grid import (  # noqa: F401
    GRID_SEARCH,
    TABLE_DIGITS,
    TABLE_PREFIX,
    grid_fit,
    matlab_grid,
    printed_table_frequencies,
    table_tolerance,
)
from lg_avc.audit.case_study.hypotheses import (  # noqa: F401
    AS_PRINTED,
    DAMPING_RULE_ZETA,
    HYPOTHESES,
    ModelHypothesis,
    damping_rule,
    lg_system,
)

__all__ = [
    "thesis_before_avc_modal_state_space", "AppendixAForm", "appendix_a_checks",
    "FeatureValues", "feature_values", "parse_cell_key", "CellComparison",
    "sibling_frequency", "compare_cell", "comparisons", "paired_comparisons",
    "printed_points", "GridPoint", "grid_points", "grid_consistency", "fit_damping_matrix",
    "COUPLING_VARIANTS", "coupling_variant_misses", "TABLE_DIGITS", "GRID_SEARCH",
    "table_tolerance", "printed_table_frequencies", "grid_fit", "matlab_grid",
    "TABLE_PREFIX", "DAMPING_RULE_ZETA", "damping_rule", "ModelHypothesis", "AS_PRINTED",
    "HYPOTHESES", "lg_system",
]
