"""The environment every notebook kernel runs in, whatever the user's shell has.

The report builder (``tools/build_reports.py``) and the test suite (the
project's ``conftest.py``: nbval's kernels and the JupyterLab check) call
:func:`pin` before they start a kernel, so the committed outputs do not
depend on the user's shell:

* ``MPLBACKEND`` is the inline backend (with ``MPLBACKEND=Agg`` a cell that
  shows a figure would show nothing) and ``MATPLOTLIBRC`` is matplotlib's
  own default file (a user's ``matplotlibrc`` would change every PNG);
* ``PYTHONHASHSEED=0`` (string hashing, hence set order, as committed);
* one BLAS/OpenMP thread per kernel (the builder runs kernels side by side);
* ``PYTHONUTF8=1`` (``LANG=C`` must not change text output);
* ``IPYTHONDIR`` is a fresh folder with no history database (a user's IPython
  profile and its startup scripts would run in every kernel otherwise);
* ``JUPYTER_PATH`` starts with this environment's ``share/jupyter``, so the
  ``python3`` kernel is this environment's Python even if the user has
  another ``python3`` kernel spec installed;
* ``PYTHONPATH``, ``PYTHONWARNINGS``, ``PYTHONOPTIMIZE``, ``PYTHONSTARTUP``,
  ``PYTHONDEVMODE`` and ``PYTHONINSPECT`` are removed (they would shadow the
  pinned packages, turn warnings into errors or strip docstrings).
"""

from __future__ import annotations

import atexit
import importlib.util
import json
import os
import shutil
import sys
import tempfile
from collections.abc import MutableMapping
from pathlib import Path

__all__ = ["PINNED", "REMOVED", "pin"]

#: Variables set to a fixed value.
PINNED = {
    "PYTHONHASHSEED": "0",
    "MPLBACKEND": "module://matplotlib_inline.backend_inline",
    "OMP_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "PYTHONUTF8": "1",
}

#: Variables removed.
REMOVED = ("PYTHONPATH", "PYTHONWARNINGS", "PYTHONOPTIMIZE", "PYTHONSTARTUP", "PYTHONDEVMODE",
           "PYTHONINSPECT", "JUPYTER_PATH")


def _matplotlibrc() -> str:
    spec = importlib.util.find_spec("matplotlib")
    return str(Path(spec.origin).parent / "mpl-data" / "matplotlibrc")


def pin(environ: MutableMapping[str, str] = os.environ) -> MutableMapping[str, str]:
    """Pin ``environ`` (default: this process's environment, which kernels inherit)."""
    for name in REMOVED:
        environ.pop(name, None)
    environ.update(PINNED)
    environ["MATPLOTLIBRC"] = _matplotlibrc()
    environ["JUPYTER_PATH"] = str(Path(sys.prefix) / "share" / "jupyter")
    if not environ.get("LG_AVC_IPYTHONDIR"):
        folder = Path(tempfile.mkdtemp(prefix="lg-avc-ipython-"))
        # No history database: kernels share the folder and it is removed at exit.
        (folder / "profile_default").mkdir()
        (folder / "profile_default" / "ipython_config.json").write_text(
            json.dumps({"HistoryManager": {"enabled": False}}), encoding="utf-8")
        atexit.register(shutil.rmtree, folder, True)
        environ["LG_AVC_IPYTHONDIR"] = str(folder)
    environ["IPYTHONDIR"] = environ["LG_AVC_IPYTHONDIR"]
    return environ
