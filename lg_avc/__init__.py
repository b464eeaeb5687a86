"""lg-avc: a reproducible workbook for *Active Vibration Cancellation of a
Free-Piston Linear Generator Engine* (Yee Hong Hoe, MSc thesis, Universiti
Teknologi PETRONAS, 2009).

Submodules (each also importable as ``lg_avc.<name>``):

* :mod:`~lg_avc.parameters` - ``AVCParameters``, ``TABLE_4_1`` and the validation
  every parameter table uses;
* :mod:`~lg_avc.avc` - the 2-DOF model (eq. 4.1-4.17) and Appendix A;
* :mod:`~lg_avc.modal` - undamped, proportional and complex modes (eq. 4.18-4.45);
* :mod:`~lg_avc.frequency` - frequency grids and responses, resonance extraction,
  the logspace-grid search;
* :mod:`~lg_avc.methodology` - Chapter III: the Table 4.1 rule, the air spring;
* :mod:`~lg_avc.quarter_car` - Chapter V: the quarter-car models of [44], [45], [46];
* :mod:`~lg_avc.case_study` - Chapter VI: Tables 6.1 and 6.2, the ranking, Appendix A;
* :mod:`~lg_avc.cancellation`, :mod:`~lg_avc.fxlms` - Chapter VII and beyond;
* :mod:`~lg_avc.thesis_values`, :mod:`~lg_avc.reproduction` - printed values and the
  ledger; :mod:`~lg_avc.errata`, :mod:`~lg_avc.symbolic` - the audit;
* :mod:`~lg_avc.catalog` - the list of figures; :mod:`~lg_avc.plotting`,
  :mod:`~lg_avc.tables` - the figure style and tables; :mod:`~lg_avc.explore` -
  the interactive explorer.

Names that two chapters use differently (``LQRWeights``, ``natural_frequencies``
of a quarter car) are reached through their module.
"""

from .parameters import (
    CASES,
    TABLE_4_1,
    AVCParameters,
    ParameterError,
    ParameterTable,
    get_case,
    validate_fields,
)
from .avc import (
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
    mechanical_state_space,
    poles_over_damping,
    static_displacement,
    stiffness_matrix,
)
from .modal import (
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
from .frequency import (
    Extremum,
    LogspaceGrid,
    antiresonance_frequencies,
    damping_ratios,
    fit_logspace,
    frequency_response,
    lag_phase_deg,
    log_grid,
    magnitude_db,
    natural_frequencies,
    peak_search,
    phase_deg,
    resonance_frequencies,
    round_significant,
    sampled_extremum,
    significant_half_unit,
)
from .riccati import riccati_residual
from .thesis_values import PRINTED_VALUES, PrintedValue, printed_value, printed_values
from .reproduction import (
    STATUSES,
    Explanation,
    LedgerRow,
    Reproduction,
    judge,
    ledger,
    ledger_csv,
    ledger_table,
    status_counts,
    status_table,
    write_ledger_csv,
)
from .errata import CONFIRMED, ERRATA, Confirmation, Erratum, all_confirmed, all_errata, erratum
from .methodology import (
    AirSpring,
    air_spring_stiffness,
    frequency_picture,
    table_4_1_check,
    table_4_1_rule,
)
from .quarter_car import (
    LQR_WEIGHTS,
    TABLE_5_1,
    TABLE_5_2,
    TABLE_5_3,
    LQRSuspensionParameters,
    SmartSuspensionParameters,
    TurkayAkcayParameters,
    VariableElements,
    closed_loop_45,
    closed_loop_46,
    plant_45,
    plant_46,
    road_frequency_response,
    road_step_response,
    suspension_44,
)
from .case_study import before_avc_modal_state_space, matlab_grid, rank_driven_forces
from .cancellation import (
    HinfWeights,
    ImpactProfile,
    avc_plant,
    cancelling_counter_force,
    collocated_plant,
    compare_strategies,
    hinf_design,
    impact_profile,
    lqr_design,
    operating_point,
    simulate_periodic,
    tracking_tolerance,
    transmitted_force,
)
from .fxlms import FXLMSSettings, loop_radius, simulate_fxlms
from .catalog import CATALOG, NOTEBOOKS, CatalogEntry
from . import (  # noqa: F401  (submodules as attributes)
    avc,
    cancellation,
    case_study,
    catalog,
    errata,
    explore,
    frequency,
    fxlms,
    methodology,
    modal,
    parameters,
    plotting,
    quarter_car,
    reproduction,
    tables,
    thesis_values,
)

__version__ = "0.1.0"


def __getattr__(name: str):
    """``lg_avc.symbolic`` on first use: it imports sympy, which most work never needs."""
    if name == "symbolic":
        import importlib

        return importlib.import_module(".symbolic", __name__)
    raise AttributeError(f"module 'lg_avc' has no attribute {name!r}")
