"""Chapter VII and beyond: cancelling the impact force at the engine's cycle rate.

The thesis proposes active vibration cancellation (AVC) with a linear motor
(LM) but never computes a cancellation: its Bode plots and Tables 6.1-6.2 are
read only at the resonances, all below the cycle rate ``omega_0 = 2 pi / T``,
and the counter-force is simply set equal to the impact force (Table 4.1,
``F1 = F2``). This subpackage computes what the 2-DOF model says at the
operating point: the impact force (:mod:`.impact`), the plants with the
transmitted force (:mod:`.plants`), steady-state responses (:mod:`.harmonic`),
feedforward strategies (:mod:`.feedforward`), the periodic simulation
(:mod:`.periodic`), sensitivity (:mod:`.sensitivity`), the filtered-x LMS
canceller (:mod:`.fxlms`, :mod:`.fxlms_analysis`), LQR (:mod:`.lqr`),
H-infinity (:mod:`.hinf`), margins and robustness (:mod:`.robustness`) and
the comparison of every strategy (:mod:`.comparison`).

Sign conventions: ``F1`` acts as ``-F1`` on the LM mass (eq. 4.1); a
collocated counter-force ``Fc`` acts as ``+Fc`` on the engine block, like
``F2``. Phasors ``X`` stand for ``x(t) = Re(X exp(j h omega_0 t))``.
"""

from lg_avc.studies.cancellation.comparison import (  # noqa: F401
    StrategySummary,
    compare_strategies,
)
from lg_avc.studies.cancellation.feedforward import (  # noqa: F401
    STRATEGY_LABELS,
    cancelling_counter_force,
    operating_point,
)
from lg_avc.studies.cancellation.fxlms import (  # noqa: F401
    ERROR_SIGNALS,
    FXLMSResult,
    FXLMSSettings,
    damped_plant,
    discrete_paths,
    error_filter,
    model_response,
    model_secondary_path,
    secondary_path,
    simulate_fxlms,
    simulate_fxlms_batch,
)
from lg_avc.studies.cancellation.fxlms_analysis import (  # noqa: F401
    FXLMSComparison,
    equivalent_controller,
    equivalent_loop,
    fxlms_comparison,
    loop_radius,
    loop_radius_over_phase,
    perturbed_runs,
    velocity_loop_damping,
)
from lg_avc.studies.cancellation.harmonic import (  # noqa: F401
    HarmonicResponse,
    channel,
    closed_loop_harmonic_response,
    harmonic_response,
    relative_phase_deg,
)
from lg_avc.studies.cancellation.hinf import (  # noqa: F401
    HinfDesign,
    HinfWeights,
    hinf_design,
)
from lg_avc.studies.cancellation.impact import (  # noqa: F401
    ImpactProfile,
    harmonic_content,
    harmonic_signal,
    impact_profile,
)
from lg_avc.studies.cancellation.lqr import (  # noqa: F401
    CancellationLQRDesign,
    CancellationLQRWeights,
    lqr_design,
    lqr_residuals,
)
from lg_avc.studies.cancellation.periodic import (  # noqa: F401
    PeriodicSimulation,
    simulate_periodic,
)
from lg_avc.studies.cancellation.plants import (  # noqa: F401
    avc_plant,
    collocated_plant,
    transmitted_force,
)
from lg_avc.studies.cancellation.robustness import (  # noqa: F401
    LoopMargins,
    RobustnessRow,
    closed_loop_robustness,
    closed_loop_sensitivity,
    frequency_log_grid,
    loop_margins,
)
from lg_avc.studies.cancellation.sensitivity import (  # noqa: F401
    PERTURBED_FIELDS,
    affine_family,
    affine_response,
    check_factors,
    feedforward_model_error,
    perturbed_frequency_response,
    perturbed_parameters,
    perturbed_poles,
    tracking_residual_db,
    tracking_tolerance,
)

__all__ = [
    "StrategySummary", "compare_strategies", "cancelling_counter_force", "STRATEGY_LABELS",
    "operating_point", "ERROR_SIGNALS", "FXLMSSettings", "damped_plant", "error_filter",
    "secondary_path", "model_secondary_path", "FXLMSResult", "simulate_fxlms_batch",
    "simulate_fxlms", "discrete_paths", "model_response", "equivalent_controller",
    "equivalent_loop", "loop_radius", "loop_radius_over_phase", "velocity_loop_damping",
    "FXLMSComparison", "perturbed_runs", "fxlms_comparison", "relative_phase_deg",
    "HarmonicResponse", "harmonic_response", "closed_loop_harmonic_response", "channel",
    "HinfWeights", "HinfDesign", "hinf_design", "ImpactProfile", "impact_profile",
    "harmonic_signal", "harmonic_content", "CancellationLQRWeights",
    "CancellationLQRDesign", "lqr_design", "lqr_residuals", "PeriodicSimulation",
    "simulate_periodic", "avc_plant", "collocated_plant", "transmitted_force",
    "LoopMargins", "loop_margins", "frequency_log_grid", "RobustnessRow",
    "closed_loop_sensitivity", "closed_loop_robustness", "tracking_residual_db",
    "tracking_tolerance", "PERTURBED_FIELDS", "perturbed_parameters", "affine_family",
    "perturbed_frequency_response", "perturbed_poles", "feedforward_model_error",
    "check_factors", "affine_response",
]
