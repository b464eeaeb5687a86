"""The list of explorers and the view of one of them by name."""

from __future__ import annotations

from lg_avc.core.validation import ParameterError
from lg_avc.presentation.explorers.avc_model import AVC_MODEL
from lg_avc.presentation.explorers.cancellation import CANCELLATION
from lg_avc.presentation.explorers.quarter_car import QUARTER_CAR
from lg_avc.presentation.explorers.view import ExplorerView

__all__ = ["EXPLORERS", "explorer_view"]


#: Every explorer: key -> (spec, name of its saved default figure under ``figures/``).
EXPLORERS = {
    "avc": (AVC_MODEL, "ext9_01_avc_model_explorer"),
    "cancellation": (CANCELLATION, "ext9_02_cancellation_explorer"),
    "quarter_car": (QUARTER_CAR, "ext9_03_quarter_car_explorer"),
}


def explorer_view(key: str, **values) -> ExplorerView:
    """The :class:`ExplorerView` of one of :data:`EXPLORERS` (``"avc"``, ``"cancellation"``,
    ``"quarter_car"``), starting from its defaults changed by ``values``.

    Raises
    ------
    ParameterError
        For an unknown key (the message lists the known ones).
    """
    if key not in EXPLORERS:
        raise ParameterError(f"no explorer {key!r}; explorers: {', '.join(EXPLORERS)}")
    spec, figure = EXPLORERS[key]
    return ExplorerView(spec, figure, **values)
