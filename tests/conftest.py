"""Shared test configuration.

matplotlib is switched to Agg inside the test process only: the environment
variable MPLBACKEND is deliberately not set, because nbval's kernels inherit
the environment and must keep the inline backend. PYTHONHASHSEED is fixed so
that kernels started by nbval hash strings as the report builder's do.
"""

import os

os.environ.setdefault("PYTHONHASHSEED", "0")
os.environ["LG_AVC_FIGURE_LINT"] = "1"   # save_figure checks every figure (nbval kernels inherit this)

import matplotlib  # noqa: E402

matplotlib.use("Agg")
