"""lg-avc: a reproducible workbook for *Active Vibration Cancellation of a
Free-Piston Linear Generator Engine* (Yee Hong Hoe, MSc thesis, Universiti
Teknologi PETRONAS, 2009).

The public names below are re-exported from the submodules:

* :mod:`lg_avc.parameters` - ``AVCParameters``, ``TABLE_4_1`` and validation;
* :mod:`lg_avc.avc` - the 2-DOF model (eq. 4.1-4.17) and Appendix A;
* :mod:`lg_avc.modal` - undamped, proportional and complex modes (eq. 4.18-4.45);
* :mod:`lg_avc.frequency` - frequency grids and responses;
* :mod:`lg_avc.plotting` - the figure style and ``save_figure``;
* :mod:`lg_avc.thesis_values`, :mod:`lg_avc.reproduction` - printed values and
  the ledger; :mod:`lg_avc.errata` - the audit; :mod:`lg_avc.catalog` - the
  list of figures.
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
    avc_state_space,
    avc_transfer_matrix,
    before_avc_state_space,
    before_avc_transfer_function,
    characteristic_polynomial,
    DampingSweep,
    damping_locus_system,
    damping_sweep,
    damping_matrix,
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
from .frequency import frequency_response, log_grid, magnitude_db, phase_deg
from .thesis_values import PRINTED_VALUES, PrintedValue, printed_value, printed_values
from .reproduction import Explanation, LedgerRow, Reproduction, ledger
from .errata import Erratum, all_errata
from .catalog import CATALOG, CatalogEntry

__version__ = "0.1.0"
