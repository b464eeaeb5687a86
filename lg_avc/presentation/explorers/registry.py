"""The list of the workbook's explorers."""

from __future__ import annotations

from lg_avc.presentation.explorers.avc_model import AVC_MODEL
from lg_avc.presentation.explorers.cancellation import CANCELLATION
from lg_avc.presentation.explorers.design import DESIGN
from lg_avc.presentation.explorers.quarter_car import QUARTER_CAR

__all__ = ["EXPLORERS"]


#: Every explorer by key, in the order of ``notebooks/09_explore.ipynb``.
EXPLORERS = {spec.key: spec for spec in (AVC_MODEL, CANCELLATION, QUARTER_CAR, DESIGN)}
