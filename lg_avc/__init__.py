"""lg-avc: a reproducible workbook for *Active Vibration Cancellation of a Free-Piston Linear
Generator Engine* (Yee Hong Hoe, MSc thesis, Universiti Teknologi PETRONAS, 2009).

The package is a thin helper for the notebooks, in layers; a module imports only modules of
its own layer or below::

    presentation  ->  audit  ->  studies  ->  core  ->  assumptions

* :mod:`lg_avc.core` - the parameter tables, the 2-DOF AVC model from its equations of motion
  (eq. 4.1-4.17, Appendix A), its modes (eq. 4.18-4.45) and the frequency tools;
* :mod:`lg_avc.studies` - the chapter studies (III, V, VI, VII) and the design study;
* :mod:`lg_avc.audit` - the printed values, the ledger, hypotheses, errata, claims;
* :mod:`lg_avc.presentation` - figure style, tables, explorers;
* :mod:`lg_avc.assumptions` - every modelling choice made where the thesis is silent.

Modules are imported by name (``from lg_avc.core import avc``); ``import lg_avc`` itself
imports nothing heavy.
"""

__version__ = "0.1.0"
