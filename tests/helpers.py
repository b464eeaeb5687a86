"""Helpers shared by the tests: one way to draw random AVC parameter sets, and the mark of
the tests that compare a kernel's metadata with the committed notebooks'."""

from __future__ import annotations

import json
import platform
from pathlib import Path

import numpy as np
import pytest

from lg_avc.core import parameters

_INDEX = Path(__file__).resolve().parents[1] / "notebooks" / "00_index.ipynb"

#: The Python version the committed notebooks record (their kernel's ``language_info``).
COMMITTED_PYTHON = json.loads(_INDEX.read_text(encoding="utf-8"))["metadata"]["language_info"]["version"]

#: For a test that needs a kernel recording what the committed notebooks record: JupyterLab
#: writes the kernel's Python version into a notebook it opens, so under another Python
#: every committed notebook would rightly count as modified.
same_python_as_the_notebooks = pytest.mark.skipif(
    platform.python_version() != COMMITTED_PYTHON,
    reason=f"the committed notebooks record Python {COMMITTED_PYTHON} (the pinned environment); "
           f"this is {platform.python_version()}, which JupyterLab would write into them")

FIELDS = ("M1", "M2", "k1", "k2", "k3", "c", "F1", "F2")


def random_avc_parameters(n: int, seed: int, signed_forces: bool = False) -> list:
    """``n`` physically valid parameter sets around Table 4.1.

    Every field of the 3BM row is scaled by a factor drawn log-uniformly in
    [0.3, 3] (so masses, stiffnesses and damping stay positive and span an order
    of magnitude); with ``signed_forces`` the forces also get a random sign.
    """
    rng = np.random.default_rng(seed)
    base = parameters.TABLE_4_1["3BM"]
    out = []
    for _ in range(n):
        factors = np.exp(rng.uniform(np.log(0.3), np.log(3.0), size=len(FIELDS)))
        if signed_forces:
            factors[-2:] *= rng.choice([-1.0, 1.0], size=2)
        out.append(base.replace(**{f: getattr(base, f) * x for f, x in zip(FIELDS, factors)}))
    return out
