"""Presentation: the figure style and generic plot helpers (:mod:`.style`), figure
saving (:mod:`.figures`) and tables (:mod:`.tables`), re-exported here; the
catalogue (:mod:`.catalog`), the ledger tables (:mod:`.ledger_view`), formula
displays (:mod:`.formulas`) and the explorer (:mod:`.explore`) load when
imported, since they read the audit or need ipywidgets.
"""

from lg_avc.presentation.figures import SavedFigure, project_root, save_figure  # noqa: F401
from lg_avc.presentation.style import (
    CASE_COLORS,
    CASE_LINESTYLES,
    STYLE,
    bode_axes,
    case_style,
    plot_bode,
    plot_pole_zero,
    plot_transfer_matrix,
    transfer_matrix_axes,
    use_style,
)  # noqa: F401
from lg_avc.presentation.tables import Table, format_value  # noqa: F401

__all__ = [
    "STYLE",
    "CASE_COLORS",
    "CASE_LINESTYLES",
    "use_style",
    "case_style",
    "bode_axes",
    "plot_bode",
    "plot_pole_zero",
    "transfer_matrix_axes",
    "plot_transfer_matrix",
    "project_root",
    "SavedFigure",
    "save_figure",
    "format_value",
    "Table",
]
