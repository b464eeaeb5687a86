"""Chapter III: the Table 4.1 rule, the model's frequencies against the engine's
cycle rate, the impact forces of section 3.3 and the air spring of eq. 3.1-3.4.
"""

from lg_avc.studies.methodology.air_spring import (  # noqa: F401
    TABLE_A_1_AIR_SPRING,
    AirSpring,
    air_spring_force,
    air_spring_secant_stiffness,
    air_spring_stiffness,
    turnaround_distance,
)
from lg_avc.studies.methodology.cycle_rate import (  # noqa: F401
    FrequencyPicture,
    cycle_rate_response,
    frequency_picture,
    locked_frequency,
)
from lg_avc.studies.methodology.impact import (  # noqa: F401
    THESIS_STROKE,
    OperatingStroke,
    harmonic_impact_force,
    pra_mass,
)
from lg_avc.studies.methodology.rule import (  # noqa: F401
    RULE_FIELDS,
    THESIS_RULE,
    ParameterRule,
    RuleValues,
    rule_consequences,
    rule_damping_rate,
    rule_parameters,
    table_4_1_rule,
)

__all__ = [
    "AirSpring", "TABLE_A_1_AIR_SPRING", "air_spring_force", "air_spring_stiffness",
    "air_spring_secant_stiffness", "turnaround_distance", "FrequencyPicture",
    "frequency_picture", "locked_frequency", "cycle_rate_response", "pra_mass",
    "OperatingStroke", "THESIS_STROKE", "harmonic_impact_force", "ParameterRule",
    "THESIS_RULE", "RuleValues", "rule_damping_rate", "table_4_1_rule", "rule_parameters",
    "rule_consequences", "RULE_FIELDS",
]
