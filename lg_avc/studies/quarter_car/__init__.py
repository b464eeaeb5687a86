"""Chapter V: the three quarter-car models of [44], [45] and [46], rebuilt from
their equations of motion, and the quantities the chapter's claims are about.

Signal names used throughout: ``travel`` is ``zs - zu`` (what [44] calls the
suspension deflection), ``tyre_defl`` is ``zu - zr``, ``zs_ddot`` the
sprung-mass acceleration. Frequencies are in rad/s unless a function says Hz.
"""

from lg_avc.studies.quarter_car.claim_quantities import (  # noqa: F401
    CLAIM_T,
    claim_band,
    resonance_45,
    settling_ratio_44,
    step_range_45,
)
from lg_avc.studies.quarter_car.h2_46 import (  # noqa: F401
    H2Design,
    closed_loop_46,
    h2_design_46,
    invariant_frequencies_46,
    passive_46,
    plant_46,
)
from lg_avc.studies.quarter_car.lqr_45 import (  # noqa: F401
    STATES_45,
    SuspensionLQRDesign,
    closed_loop_45,
    lqr_design_45,
    passive_45,
    plant_45,
)
from lg_avc.studies.quarter_car.parameters import (  # noqa: F401
    DEFAULT_H2_WEIGHTS,
    LQR_WEIGHTS,
    REPRESENTATIVE_ELEMENTS,
    TABLE_5_1,
    TABLE_5_2,
    TABLE_5_3,
    H2Weights,
    LQRSuspensionParameters,
    SmartSuspensionParameters,
    SuspensionLQRWeights,
    TurkayAkcayParameters,
    VariableElements,
)
from lg_avc.studies.quarter_car.responses import (  # noqa: F401
    CLAIM_GRID,
    ROADS,
    RoadResponse,
    channel_response,
    channel_time_response,
    decade_band,
    highest_peak,
    resonance_band,
    resonance_peaks,
    road_frequency_response,
    road_step_response,
    settling_time,
    steady_state,
)
from lg_avc.studies.quarter_car.smart_44 import (  # noqa: F401
    STATES_44,
    SUSPENSIONS_44,
    passive_44,
    plant_44,
    semi_active_44,
    smart_44,
    state_matrix_grid_44,
    suspension_44,
    sweep_44,
)
from lg_avc.studies.quarter_car.two_mass import (  # noqa: F401
    BodyWheelModes,
    absolute_model,
    body_wheel_modes,
    check_type,
    gain_block,
    relative_coordinates,
)

__all__ = [
    "claim_band", "settling_ratio_44", "step_range_45", "resonance_45", "CLAIM_T",
    "plant_46", "passive_46", "H2Design", "h2_design_46", "closed_loop_46",
    "invariant_frequencies_46", "plant_45", "passive_45", "SuspensionLQRDesign",
    "lqr_design_45", "closed_loop_45", "STATES_45", "SmartSuspensionParameters",
    "TABLE_5_1", "VariableElements", "REPRESENTATIVE_ELEMENTS", "LQRSuspensionParameters",
    "TABLE_5_2", "SuspensionLQRWeights", "LQR_WEIGHTS", "TurkayAkcayParameters",
    "TABLE_5_3", "H2Weights", "DEFAULT_H2_WEIGHTS", "channel_response",
    "road_frequency_response", "RoadResponse", "channel_time_response",
    "road_step_response", "settling_time", "resonance_peaks", "decade_band",
    "resonance_band", "steady_state", "highest_peak", "CLAIM_GRID", "ROADS",
    "SUSPENSIONS_44", "plant_44", "passive_44", "semi_active_44", "smart_44",
    "suspension_44", "state_matrix_grid_44", "sweep_44", "STATES_44", "BodyWheelModes",
    "body_wheel_modes", "check_type", "absolute_model", "relative_coordinates",
    "gain_block",
]
