"""Presentation: the figure style and generic plot helpers (:mod:`.style`), figure
saving (:mod:`.figures`) and tables (:mod:`.tables`), re-exported here; the
catalogue (:mod:`.catalog`), the ledger tables (:mod:`.ledger_view`), formula
displays (:mod:`.formulas`) and the explorers (:mod:`.explorers`) load when
imported, since they read the audit or need ipywidgets.
"""

from __future__ import annotations

from lg_avc.presentation import figures as _figures
from lg_avc.presentation import style as _style
from lg_avc.presentation import tables as _tables
from lg_avc.presentation.figures import *  # noqa: E402,F401,F403
from lg_avc.presentation.style import *  # noqa: E402,F401,F403
from lg_avc.presentation.tables import *  # noqa: E402,F401,F403

__all__ = [*_style.__all__, *_figures.__all__, *_tables.__all__]
