"""The core model: parameter tables and their validation, the 2-DOF AVC model
(eq. 4.1-4.17, Appendix A), its modes (eq. 4.18-4.45) and the frequency tools
(grids, responses, resonances, printed precision).
"""

from __future__ import annotations

from lg_avc.core import arguments as _arguments
from lg_avc.core import avc as _avc
from lg_avc.core import frequency as _frequency
from lg_avc.core import logspace as _logspace
from lg_avc.core import mechanics as _mechanics
from lg_avc.core import modal as _modal
from lg_avc.core import parameters as _parameters
from lg_avc.core import precision as _precision
from lg_avc.core import resolved as _resolved
from lg_avc.core import resonance as _resonance
from lg_avc.core import riccati as _riccati
from lg_avc.core import validation as _validation
from lg_avc.core.arguments import *  # noqa: E402,F401,F403
from lg_avc.core.avc import *  # noqa: E402,F401,F403
from lg_avc.core.frequency import *  # noqa: E402,F401,F403
from lg_avc.core.logspace import *  # noqa: E402,F401,F403
from lg_avc.core.mechanics import *  # noqa: E402,F401,F403
from lg_avc.core.modal import *  # noqa: E402,F401,F403
from lg_avc.core.parameters import *  # noqa: E402,F401,F403
from lg_avc.core.precision import *  # noqa: E402,F401,F403
from lg_avc.core.resolved import *  # noqa: E402,F401,F403
from lg_avc.core.resonance import *  # noqa: E402,F401,F403
from lg_avc.core.riccati import *  # noqa: E402,F401,F403
from lg_avc.core.validation import *  # noqa: E402,F401,F403

__all__ = [
    *_arguments.__all__,
    *_avc.__all__,
    *_frequency.__all__,
    *_logspace.__all__,
    *_mechanics.__all__,
    *_modal.__all__,
    *_parameters.__all__,
    *_precision.__all__,
    *_resolved.__all__,
    *_resonance.__all__,
    *_riccati.__all__,
    *_validation.__all__,
]
