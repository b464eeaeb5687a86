"""Chapter V: the three quarter-car models of [44], [45] and [46], rebuilt from
their equations of motion, and the quantities the chapter's claims are about.

Signal names used throughout: ``travel`` is ``zs - zu`` (what [44] calls the
suspension deflection), ``tyre_defl`` is ``zu - zr``, ``zs_ddot`` the
sprung-mass acceleration. Frequencies are in rad/s unless a function says Hz.
"""

from __future__ import annotations

from lg_avc.studies.quarter_car import claim_quantities as _claim_quantities
from lg_avc.studies.quarter_car import model_44 as _model_44
from lg_avc.studies.quarter_car import model_45 as _model_45
from lg_avc.studies.quarter_car import model_46 as _model_46
from lg_avc.studies.quarter_car import parameters as _parameters
from lg_avc.studies.quarter_car import responses as _responses
from lg_avc.studies.quarter_car import two_mass as _two_mass
from lg_avc.studies.quarter_car.claim_quantities import *  # noqa: E402,F401,F403
from lg_avc.studies.quarter_car.model_44 import *  # noqa: E402,F401,F403
from lg_avc.studies.quarter_car.model_45 import *  # noqa: E402,F401,F403
from lg_avc.studies.quarter_car.model_46 import *  # noqa: E402,F401,F403
from lg_avc.studies.quarter_car.parameters import *  # noqa: E402,F401,F403
from lg_avc.studies.quarter_car.responses import *  # noqa: E402,F401,F403
from lg_avc.studies.quarter_car.two_mass import *  # noqa: E402,F401,F403

__all__ = [
    *_claim_quantities.__all__,
    *_model_44.__all__,
    *_model_45.__all__,
    *_model_46.__all__,
    *_parameters.__all__,
    *_responses.__all__,
    *_two_mass.__all__,
]
