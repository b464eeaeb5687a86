"""Chapter VII and beyond: cancelling the impact force at the engine's cycle rate.

The thesis proposes active vibration cancellation (AVC) with a linear motor
(LM) but never computes a cancellation: its Bode plots and Tables 6.1-6.2 are
read only at the resonances, all below the cycle rate ``omega_0 = 2 pi / T``,
and the counter-force is simply set equal to the impact force (Table 4.1,
``F1 = F2``). This subpackage computes what the 2-DOF model says at the
operating point: the impact force (:mod:`.impact`), the plants with the
transmitted force (:mod:`.plants`), steady-state responses (:mod:`.harmonic`),
feedforward strategies (:mod:`.feedforward`), the periodic simulation
(:mod:`.periodic`), sensitivity (:mod:`.sensitivity`), the actuator that
makes a counter-force (:mod:`.actuator`), the filtered-x LMS
canceller (:mod:`.fxlms`, :mod:`.fxlms_analysis`), LQR (:mod:`.lqr`),
H-infinity (:mod:`.hinf`), margins and robustness (:mod:`.robustness`) and
the comparison of every strategy (:mod:`.comparison`).

Sign conventions: ``F1`` acts as ``-F1`` on the LM mass (eq. 4.1); a
collocated counter-force ``Fc`` acts as ``+Fc`` on the engine block, like
``F2``. Phasors ``X`` stand for ``x(t) = Re(X exp(j h omega_0 t))``.
"""

from __future__ import annotations

from lg_avc.studies.cancellation import actuator as _actuator
from lg_avc.studies.cancellation import comparison as _comparison
from lg_avc.studies.cancellation import feedforward as _feedforward
from lg_avc.studies.cancellation import fxlms as _fxlms
from lg_avc.studies.cancellation import fxlms_analysis as _fxlms_analysis
from lg_avc.studies.cancellation import harmonic as _harmonic
from lg_avc.studies.cancellation import hinf as _hinf
from lg_avc.studies.cancellation import impact as _impact
from lg_avc.studies.cancellation import lqr as _lqr
from lg_avc.studies.cancellation import periodic as _periodic
from lg_avc.studies.cancellation import plants as _plants
from lg_avc.studies.cancellation import robustness as _robustness
from lg_avc.studies.cancellation import sensitivity as _sensitivity
from lg_avc.studies.cancellation.actuator import *  # noqa: E402,F401,F403
from lg_avc.studies.cancellation.comparison import *  # noqa: E402,F401,F403
from lg_avc.studies.cancellation.feedforward import *  # noqa: E402,F401,F403
from lg_avc.studies.cancellation.fxlms import *  # noqa: E402,F401,F403
from lg_avc.studies.cancellation.fxlms_analysis import *  # noqa: E402,F401,F403
from lg_avc.studies.cancellation.harmonic import *  # noqa: E402,F401,F403
from lg_avc.studies.cancellation.hinf import *  # noqa: E402,F401,F403
from lg_avc.studies.cancellation.impact import *  # noqa: E402,F401,F403
from lg_avc.studies.cancellation.lqr import *  # noqa: E402,F401,F403
from lg_avc.studies.cancellation.periodic import *  # noqa: E402,F401,F403
from lg_avc.studies.cancellation.plants import *  # noqa: E402,F401,F403
from lg_avc.studies.cancellation.robustness import *  # noqa: E402,F401,F403
from lg_avc.studies.cancellation.sensitivity import *  # noqa: E402,F401,F403

__all__ = [
    *_actuator.__all__,
    *_comparison.__all__,
    *_feedforward.__all__,
    *_fxlms.__all__,
    *_fxlms_analysis.__all__,
    *_harmonic.__all__,
    *_hinf.__all__,
    *_impact.__all__,
    *_lqr.__all__,
    *_periodic.__all__,
    *_plants.__all__,
    *_robustness.__all__,
    *_sensitivity.__all__,
]
