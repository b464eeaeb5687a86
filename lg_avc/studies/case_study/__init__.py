"""Chapter VI, the case study: the features of the LG response that Tables 6.1
and 6.2 report, the ranking of the driven forces, the three cases as one
system on three time scales, and Appendix A's modal form.
"""

from __future__ import annotations

from lg_avc.studies.case_study import appendix_a as _appendix_a
from lg_avc.studies.case_study import features as _features
from lg_avc.studies.case_study import ranking as _ranking
from lg_avc.studies.case_study import scaling as _scaling
from lg_avc.studies.case_study.appendix_a import *  # noqa: E402,F401,F403
from lg_avc.studies.case_study.features import *  # noqa: E402,F401,F403
from lg_avc.studies.case_study.ranking import *  # noqa: E402,F401,F403
from lg_avc.studies.case_study.scaling import *  # noqa: E402,F401,F403

__all__ = [*_appendix_a.__all__, *_features.__all__, *_ranking.__all__, *_scaling.__all__]
