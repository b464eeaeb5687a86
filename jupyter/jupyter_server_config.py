"""Jupyter server configuration of the workbook (``make lab`` puts this directory on
``JUPYTER_CONFIG_PATH``; a user's own ``~/.jupyter`` still takes precedence).

Saving a notebook passes it through the report builder's ``normalise`` first
(``tools/build_reports.py``): the same fixed metadata, no widget views, no
timings. Opening, running and saving a notebook without editing it therefore
writes the bytes that are committed.
"""

import importlib.util
from pathlib import Path

import nbformat

_BUILDER = Path(__file__).resolve().parents[1] / "tools" / "build_reports.py"


def _normalise():
    spec = importlib.util.spec_from_file_location("lg_avc_build_reports", _BUILDER)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.normalise


_NORMALISE = _normalise()


def normalise_notebook(model, **kwargs):
    """``FileContentsManager.pre_save_hook``: normalise a notebook model in place."""
    if model.get("type") != "notebook" or not model.get("content"):
        return
    nb = nbformat.from_dict(model["content"])
    _NORMALISE(nb)
    model["content"] = nb


c = get_config()  # noqa: F821 - provided by traitlets when the file is loaded
c.ContentsManager.pre_save_hook = normalise_notebook
