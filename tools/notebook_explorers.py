"""The explorers of ``notebooks/09_explore.ipynb``, defined without a kernel and not shown.

The notebook defines each explorer in cells tagged ``explorer`` (cell metadata
``"tags": ["explorer"]``); they need only its set-up cell, the first code cell. The tests
and ``tools/bench_explorer.py`` load them here::

    from notebook_explorers import load_explorers
    EXPLORERS = load_explorers()       # {"avc": ExplorerSpec, "cancellation": ..., ...}
"""

from __future__ import annotations

import functools
import json
from pathlib import Path
from types import MappingProxyType

import matplotlib as mpl

NOTEBOOK = Path(__file__).resolve().parents[1] / "notebooks" / "09_explore.ipynb"
TAG = "explorer"


def explorer_cells(path: Path = NOTEBOOK) -> list[str]:
    """The sources of the set-up cell and of the cells tagged ``explorer``, in order."""
    cells = [c for c in json.loads(Path(path).read_text(encoding="utf-8"))["cells"]
             if c["cell_type"] == "code"]
    return ["".join(c["source"]) for i, c in enumerate(cells)
            if i == 0 or TAG in c.get("metadata", {}).get("tags", ())]


@functools.cache
def load_explorers(path: Path = NOTEBOOK) -> MappingProxyType:
    """Run those cells in a fresh namespace and return its ``EXPLORERS`` (key -> spec),
    read-only; once per process (the specs are frozen, so the callers can share them).

    The set-up cell's ``lp.use_style()`` changes matplotlib's ``rcParams`` for the block
    only (each explorer draws in the workbook's style anyway)."""
    namespace = {"__name__": "notebook_09_explore"}
    with mpl.rc_context():
        for index, source in enumerate(explorer_cells(path)):
            name = f"<{Path(path).name}: explorer cell {index}>"
            # dont_inherit: the cells run as the notebook runs them, without this module's
            # ``from __future__ import annotations``
            exec(compile(source, name, "exec", dont_inherit=True), namespace)
    return MappingProxyType(namespace["EXPLORERS"])
