"""The core model: parameter tables and their validation, the 2-DOF AVC model
(eq. 4.1-4.17, Appendix A), its modes (eq. 4.18-4.45) and the frequency tools
(grids, responses, resonances, printed precision).
"""

from lg_avc.core.avc import (  # noqa: F401
    INPUT_SCALINGS,
    DampingSweep,
    avc_state_space,
    avc_transfer_matrix,
    before_avc_state_space,
    before_avc_transfer_function,
    characteristic_polynomial,
    damping_locus_system,
    damping_matrix,
    damping_sweep,
    force_matrix,
    mass_matrix,
    poles_over_damping,
    static_displacement,
    stiffness_matrix,
)
from lg_avc.core.frequency import (  # noqa: F401
    db_ratio,
    frequency_response,
    lag_phase_deg,
    log_grid,
    magnitude_db,
    phase_deg,
)
from lg_avc.core.logspace import (  # noqa: F401
    LogspaceFit,
    LogspaceGrid,
    fit_logspace,
)
from lg_avc.core.mechanics import (  # noqa: F401
    mechanical_state_space,
)
from lg_avc.core.modal import (  # noqa: F401
    ComplexModes,
    UndampedModes,
    complex_mode_motion,
    complex_modes,
    free_response,
    modal_damping_ratios,
    modal_free_response,
    modal_state_space,
    undamped_modes,
)
from lg_avc.core.parameters import (  # noqa: F401
    CASES,
    TABLE_4_1,
    AVCParameters,
    ParameterTable,
    get_case,
)
from lg_avc.core.precision import (  # noqa: F401
    printed_resolution,
    round_significant,
    significant_half_unit,
)
from lg_avc.core.resonance import (  # noqa: F401
    Extremum,
    antiresonance_frequencies,
    damping_ratios,
    natural_frequencies,
    oscillatory_roots,
    peak_search,
    resonance_frequencies,
    sampled_extremum,
)
from lg_avc.core.riccati import (  # noqa: F401
    riccati_residual,
)
from lg_avc.core.validation import (  # noqa: F401
    FINITE,
    NONNEGATIVE,
    POSITIVE,
    ParameterError,
    ParameterSet,
    Rule,
    param,
)

__all__ = [
    "INPUT_SCALINGS", "mass_matrix", "damping_matrix", "stiffness_matrix", "force_matrix",
    "avc_state_space", "characteristic_polynomial", "avc_transfer_matrix",
    "damping_locus_system", "poles_over_damping", "DampingSweep", "damping_sweep",
    "static_displacement", "before_avc_state_space", "before_avc_transfer_function",
    "log_grid", "frequency_response", "magnitude_db", "phase_deg", "lag_phase_deg",
    "db_ratio", "LogspaceGrid", "LogspaceFit", "fit_logspace",
    "mechanical_state_space", "UndampedModes", "undamped_modes", "modal_damping_ratios",
    "modal_state_space", "ComplexModes", "complex_modes", "complex_mode_motion",
    "free_response", "modal_free_response", "AVCParameters", "ParameterTable", "CASES",
    "TABLE_4_1", "get_case", "round_significant", "significant_half_unit",
    "printed_resolution", "oscillatory_roots", "natural_frequencies", "damping_ratios",
    "resonance_frequencies", "antiresonance_frequencies", "Extremum", "sampled_extremum",
    "peak_search", "riccati_residual", "ParameterError", "Rule",
    "POSITIVE", "NONNEGATIVE",
    "FINITE", "param", "ParameterSet",
]
