"""The errata audit: where the thesis's printed equations differ from what its own
equations of motion give, each re-derived by a test.
"""

from lg_avc.audit.errata.base import (  # noqa: F401
    IMPACTS,
    Confirmation,
    Erratum,
)
from lg_avc.audit.errata.compare import (  # noqa: F401
    differs,
)
from lg_avc.audit.errata.consequences import (  # noqa: F401
    before_avc_modal_poles,
    derived_modal_z22,
    eq_4_40_state_eigenvalues,
    input_scaling_shift_db,
    mode_poles,
    parameter_values,
    pole_comparison,
    printed_modal_state_space,
    printed_polynomials,
    printed_z22,
    rhp_pole_count,
    rhp_verdict,
)
from lg_avc.audit.errata.printed_forms import printed_forms  # noqa: F401
from lg_avc.audit.errata.quarter_car import (  # noqa: F401
    MATRIX_AUDIT,
    PrintedMatrix,
)
from lg_avc.audit.errata.registry import (  # noqa: F401
    ERRATA_SOURCES,
    all_confirmed,
    all_errata,
    erratum,
)

__all__ = [
    "IMPACTS",
    "Erratum",
    "Confirmation",
    "differs",
    "printed_forms",
    "parameter_values",
    "printed_polynomials",
    "rhp_pole_count",
    "pole_comparison",
    "rhp_verdict",
    "printed_z22",
    "printed_modal_state_space",
    "derived_modal_z22",
    "before_avc_modal_poles",
    "eq_4_40_state_eigenvalues",
    "mode_poles",
    "input_scaling_shift_db",
    "PrintedMatrix",
    "MATRIX_AUDIT",
    "ERRATA_SOURCES",
    "all_errata",
    "all_confirmed",
    "erratum",
]
