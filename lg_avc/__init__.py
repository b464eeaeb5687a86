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

import sys
from typing import TYPE_CHECKING

__version__ = "0.1.0"

if TYPE_CHECKING:  # pragma: no cover - for static analysis only
    from lg_avc.core import *  # noqa: F401,F403


def _core():
    """The core subpackage, imported on first use."""
    import lg_avc.core  # noqa: F401  (a submodule import sets the attribute, no getattr)

    return sys.modules["lg_avc.core"]


def __getattr__(name: str):
    """Load :mod:`lg_avc.core` on first use of one of its names (or of ``__all__``)."""
    if name.startswith("__") and name != "__all__":
        raise AttributeError(name)
    core = _core()
    if name == "__all__":
        return list(core.__all__)
    if name in core.__all__:
        value = getattr(core, name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'lg_avc' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_core().__all__))
