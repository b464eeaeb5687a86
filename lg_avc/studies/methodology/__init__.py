"""Chapter III: the Table 4.1 rule, the model's frequencies against the engine's
cycle rate, the impact forces of section 3.3 and the air spring of eq. 3.1-3.4.
"""

from __future__ import annotations

from lg_avc.studies.methodology import air_spring as _air_spring
from lg_avc.studies.methodology import cycle_rate as _cycle_rate
from lg_avc.studies.methodology import impact as _impact
from lg_avc.studies.methodology import rule as _rule
from lg_avc.studies.methodology.air_spring import *  # noqa: E402,F401,F403
from lg_avc.studies.methodology.cycle_rate import *  # noqa: E402,F401,F403
from lg_avc.studies.methodology.impact import *  # noqa: E402,F401,F403
from lg_avc.studies.methodology.rule import *  # noqa: E402,F401,F403

__all__ = [*_air_spring.__all__, *_cycle_rate.__all__, *_impact.__all__, *_rule.__all__]
