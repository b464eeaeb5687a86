"""Interactive explorers of the workbook, on one mechanism.

:mod:`.mechanism` holds the controls, the states and the in-place rendering;
:mod:`.view` the ipywidgets view. Each explorer is one module holding an
:class:`~.mechanism.ExplorerSpec` (its controls, a data function and a draw
function): the AVC model of Chapter IV (:mod:`.avc_model`), the cancellation
at the cycle rate of Chapter VII (:mod:`.cancellation`), the quarter cars of
Chapter V (:mod:`.quarter_car`) and the absorber and mount of the design study
(:mod:`.design`). :mod:`.registry` lists them
(:data:`EXPLORERS`).

Adding an explorer: write its ``compute`` (values -> data or
:class:`~.mechanism.Invalid`), ``panels`` (fixed axes, once) and ``draw``
(data -> ``canvas.line`` / ``canvas.text`` calls), list its controls in an
``ExplorerSpec``, add it to :data:`EXPLORERS`, and show it in
``notebooks/09_explore.ipynb`` with ``ExplorerView(spec, "<figure name>")``, the
figure (its default state, shown without a kernel) listed in
``lg_avc.presentation.catalog``.
"""

from __future__ import annotations

from lg_avc.presentation.explorers import avc_model as _avc_model
from lg_avc.presentation.explorers import cancellation as _cancellation
from lg_avc.presentation.explorers import design as _design
from lg_avc.presentation.explorers import mechanism as _mechanism
from lg_avc.presentation.explorers import quarter_car as _quarter_car
from lg_avc.presentation.explorers import registry as _registry
from lg_avc.presentation.explorers import view as _view
from lg_avc.presentation.explorers.avc_model import *  # noqa: E402,F401,F403
from lg_avc.presentation.explorers.cancellation import *  # noqa: E402,F401,F403
from lg_avc.presentation.explorers.design import *  # noqa: E402,F401,F403
from lg_avc.presentation.explorers.mechanism import *  # noqa: E402,F401,F403
from lg_avc.presentation.explorers.quarter_car import *  # noqa: E402,F401,F403
from lg_avc.presentation.explorers.registry import *  # noqa: E402,F401,F403
from lg_avc.presentation.explorers.view import *  # noqa: E402,F401,F403

__all__ = [
    *_avc_model.__all__,
    *_cancellation.__all__,
    *_design.__all__,
    *_mechanism.__all__,
    *_quarter_car.__all__,
    *_registry.__all__,
    *_view.__all__,
]
