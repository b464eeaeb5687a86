"""The audit: the printed values (data only), the ledger that compares them with
the model, the one registry of reproducers, the register of hypotheses the
ledger may name and the strength computed for each, the hypotheses about what
the thesis simulated, the errata and their symbolic derivations (sympy is used
only here), and the claim checks.
"""

from __future__ import annotations

from lg_avc.audit import evidence as _evidence
from lg_avc.audit import hypothesis_register as _hypothesis_register
from lg_avc.audit import ledger as _ledger
from lg_avc.audit import printed as _printed
from lg_avc.audit import registry as _registry
from lg_avc.audit import reproduction as _reproduction
from lg_avc.audit import rule_check as _rule_check
from lg_avc.audit.evidence import *  # noqa: E402,F401,F403
from lg_avc.audit.hypothesis_register import *  # noqa: E402,F401,F403
from lg_avc.audit.ledger import *  # noqa: E402,F401,F403
from lg_avc.audit.printed import *  # noqa: E402,F401,F403
from lg_avc.audit.registry import *  # noqa: E402,F401,F403
from lg_avc.audit.reproduction import *  # noqa: E402,F401,F403
from lg_avc.audit.rule_check import *  # noqa: E402,F401,F403

__all__ = [
    *_printed.__all__,
    *_reproduction.__all__,
    *_ledger.__all__,
    *_registry.__all__,
    *_hypothesis_register.__all__,
    *_evidence.__all__,
    *_rule_check.__all__,
]
