"""Tables 6.1 and 6.2 against the model: the MATLAB-grid hypothesis, the model
hypotheses, every printed cell recomputed, and Appendix A's printed modal form.
"""

from __future__ import annotations

from lg_avc.audit.case_study import appendix_a as _appendix_a
from lg_avc.audit.case_study import cells as _cells
from lg_avc.audit.case_study import grid as _grid
from lg_avc.audit.case_study import hypotheses as _hypotheses
from lg_avc.audit.case_study.appendix_a import *  # noqa: E402,F401,F403
from lg_avc.audit.case_study.cells import *  # noqa: E402,F401,F403
from lg_avc.audit.case_study.grid import *  # noqa: E402,F401,F403
from lg_avc.audit.case_study.hypotheses import *  # noqa: E402,F401,F403

__all__ = [*_appendix_a.__all__, *_cells.__all__, *_grid.__all__, *_hypotheses.__all__]
