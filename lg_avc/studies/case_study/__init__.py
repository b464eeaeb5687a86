"""Chapter VI, the case study: the features of the LG response that Tables 6.1
and 6.2 report, the ranking of the driven forces, the three cases as one
system on three time scales, and Appendix A's modal form.
"""

from lg_avc.studies.case_study.appendix_a import (  # noqa: F401
    before_avc_modal_state_space,
)
from lg_avc.studies.case_study.features import (  # noqa: F401
    FEATURES,
    TABLES,
    ExactFeature,
    check_feature,
    check_table,
    exact_feature,
    feature_bands,
    sampled_feature,
)
from lg_avc.studies.case_study.ranking import (  # noqa: F401
    RANKING_METRICS,
    CaseResponse,
    Ranking,
    case_response,
    rank_driven_forces,
)
from lg_avc.studies.case_study.scaling import (  # noqa: F401
    scaling_invariants,
    time_scaled_response,
)

__all__ = [
    "before_avc_modal_state_space", "FEATURES", "TABLES", "check_table", "check_feature",
    "feature_bands", "ExactFeature", "exact_feature", "sampled_feature", "CaseResponse",
    "case_response", "RANKING_METRICS", "Ranking", "rank_driven_forces",
    "scaling_invariants", "time_scaled_response",
]
