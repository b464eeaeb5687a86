"""lg-avc: a reproducible workbook for *Active Vibration Cancellation of a
Free-Piston Linear Generator Engine* (Yee Hong Hoe, MSc thesis, Universiti
Teknologi PETRONAS, 2009).

The package is layered; each layer imports only the layers below it::

    presentation  ->  audit  ->  studies  ->  core  ->  assumptions

* :mod:`lg_avc.core` - parameter tables and their validation, the 2-DOF AVC
  model (eq. 4.1-4.17, Appendix A), its modes (eq. 4.18-4.45), frequency tools;
* :mod:`lg_avc.studies` - one subpackage per chapter study (III, V, VI, VII);
* :mod:`lg_avc.audit` - printed values, the ledger, the registry of
  reproducers, hypotheses, errata and their symbolic derivations;
* :mod:`lg_avc.presentation` - figure style, tables, the catalogue, explorers;
* :mod:`lg_avc.assumptions` - every choice made where the thesis is silent.

The names of :mod:`lg_avc.core` are available here (``lg_avc.avc_state_space``,
``lg_avc.TABLE_4_1``, ...). ``import lg_avc`` itself imports nothing heavy: the
core loads on first use of one of its names (python-control, which it builds
on, imports matplotlib.pyplot), and the studies, the audit (sympy) and the
presentation load when they are imported.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

__version__ = "0.1.0"

#: The names of :mod:`lg_avc.core` re-exported here (a test checks the two agree).
__all__ = [
    # validation
    "ParameterError", "ParameterSet", "Rule", "param", "POSITIVE", "NONNEGATIVE", "FINITE",
    # parameters
    "AVCParameters", "ParameterTable", "CASES", "TABLE_4_1", "get_case",
    # the model
    "INPUT_SCALINGS", "mass_matrix", "damping_matrix", "stiffness_matrix", "force_matrix",
    "mechanical_state_space", "avc_state_space", "characteristic_polynomial",
    "avc_transfer_matrix", "damping_locus_system", "poles_over_damping", "DampingSweep",
    "damping_sweep", "static_displacement", "before_avc_state_space",
    "before_avc_transfer_function",
    # modes
    "UndampedModes", "undamped_modes", "modal_damping_ratios", "modal_state_space",
    "ComplexModes", "complex_modes", "complex_mode_motion", "free_response",
    "modal_free_response",
    # frequency tools
    "log_grid", "frequency_response", "magnitude_db", "phase_deg", "lag_phase_deg", "db_ratio",
    "oscillatory_roots", "natural_frequencies", "damping_ratios", "resonance_frequencies",
    "antiresonance_frequencies", "Extremum", "sampled_extremum", "peak_search",
    "round_significant", "significant_half_unit", "printed_resolution",
    "LogspaceGrid", "LogspaceFit", "fit_logspace", "riccati_residual",
]

if TYPE_CHECKING:  # pragma: no cover - for static analysis only
    from lg_avc.core import *  # noqa: F401,F403


def __getattr__(name: str):
    """Load :mod:`lg_avc.core` on first use of one of its names."""
    if name in __all__:
        from lg_avc import core

        value = getattr(core, name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'lg_avc' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(list(globals()) + __all__)
