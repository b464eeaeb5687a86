"""The design study: does active vibration cancellation quiet the engine's base,
what does it cost, and what would a designer choose?

Built on the Chapter VII study (:mod:`lg_avc.studies.cancellation`) and the
model of eq. 4.1-4.5 with the optional mount damper (``AVCParameters.c3``):

* :mod:`.dynamics` - the two-mass steady state in closed form, vectorised, and
  the power balance over a cycle;
* :mod:`.transmissibility` - ``z2`` and the base force ``FT`` per newton of
  impact force, before AVC, after AVC and for every strategy;
* :mod:`.absorber` - the LM retuned as a tuned vibration absorber, Den
  Hartog's optimum, the band-optimal absorber, the adaptive absorber;
* :mod:`.transients` - exact simulation of run-up, shut-down and misfire and
  the ringing they leave;
* :mod:`.drift` - cycle-rate drift and jitter, the phase-tracking FXLMS;
* :mod:`.mounts` - mount frequency, damping and static deflection; the
  conclusions over decades of mount frequency;
* :mod:`.excitation` - the PRA travel a force implies and the force a travel implies;
* :mod:`.cases` - 3BM, 5BM and 3BC compared at one PRA travel;
* :mod:`.chart` - the designer's chart, and :mod:`.summary` its table.

The actuator sizing of every strategy is :mod:`lg_avc.studies.cancellation.actuator`.
"""

from __future__ import annotations

from lg_avc.studies.design import absorber as _absorber
from lg_avc.studies.design import cases as _cases
from lg_avc.studies.design import chart as _chart
from lg_avc.studies.design import drift as _drift
from lg_avc.studies.design import dynamics as _dynamics
from lg_avc.studies.design import excitation as _excitation
from lg_avc.studies.design import mounts as _mounts
from lg_avc.studies.design import summary as _summary
from lg_avc.studies.design import transients as _transients
from lg_avc.studies.design import transmissibility as _transmissibility
from lg_avc.studies.design.absorber import *  # noqa: E402,F401,F403
from lg_avc.studies.design.cases import *  # noqa: E402,F401,F403
from lg_avc.studies.design.chart import *  # noqa: E402,F401,F403
from lg_avc.studies.design.drift import *  # noqa: E402,F401,F403
from lg_avc.studies.design.dynamics import *  # noqa: E402,F401,F403
from lg_avc.studies.design.excitation import *  # noqa: E402,F401,F403
from lg_avc.studies.design.mounts import *  # noqa: E402,F401,F403
from lg_avc.studies.design.summary import *  # noqa: E402,F401,F403
from lg_avc.studies.design.transients import *  # noqa: E402,F401,F403
from lg_avc.studies.design.transmissibility import *  # noqa: E402,F401,F403

__all__ = [
    *_absorber.__all__,
    *_cases.__all__,
    *_chart.__all__,
    *_drift.__all__,
    *_dynamics.__all__,
    *_excitation.__all__,
    *_mounts.__all__,
    *_summary.__all__,
    *_transients.__all__,
    *_transmissibility.__all__,
]
