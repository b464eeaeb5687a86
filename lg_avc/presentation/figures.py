"""Saving figures: stable names, fixed PNG metadata, the project's ``figures/`` folder.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import matplotlib.pyplot as plt

from lg_avc.core.validation import ParameterError
from lg_avc.presentation.figure_lint import lint_figure

__all__ = ["project_root", "SavedFigure", "save_figure"]


def project_root(start: str | os.PathLike | None = None) -> Path:
    """The nearest directory at or above ``start`` (default: the working
    directory) that holds ``pyproject.toml``.

    Raises
    ------
    FileNotFoundError
        If there is none.
    """
    here = Path(start or Path.cwd()).resolve()
    for candidate in (here, *here.parents):
        if (candidate / "pyproject.toml").is_file():
            return candidate
    raise FileNotFoundError(f"no pyproject.toml at or above {here.name!r}")


_NAME = re.compile(r"^(fig|ext)[0-9A-Z]+_[0-9]{2}[a-z]?_[a-z0-9_]+$")


class SavedFigure:
    """A figure written to disk; displays as the saved PNG in a notebook.

    Its text form is the path, so a notebook's text output names the file
    and its image output is byte-for-byte the file under ``figures/``.
    """

    def __init__(self, path: Path, shown: str):
        self.path = Path(path)
        self.shown = shown

    def _repr_png_(self) -> bytes:
        return self.path.read_bytes()

    def __repr__(self) -> str:
        return self.shown

    __str__ = __repr__


def save_figure(fig, name: str, directory: str | os.PathLike | None = None,
                close: bool = True) -> SavedFigure:
    """Save ``fig`` as ``<directory>/<name>.png`` with fixed metadata.

    The PNG carries no software or date metadata, so running a notebook twice
    writes identical bytes. The figure is rendered once: it is closed after
    saving (unless ``close=False``) and the returned object displays the
    saved file.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    name : str
        Stable name carrying the thesis figure number, for example
        ``"fig4_05_root_locus"``; workbook figures with no thesis counterpart
        start with ``ext`` and the chapter (``"ext7_01_operating_point"``).
    directory : path, optional
        Default: ``figures/`` of :func:`project_root`.
    close : bool
        Close the figure after saving (default true).

    Returns
    -------
    SavedFigure
        Shows as the PNG in a notebook; its text is the path relative to the
        project root (``"figures/<name>.png"``), or the file name if
        ``directory`` is given.
    """
    if not _NAME.match(name):
        raise ParameterError(
            f"figure name {name!r} must look like 'fig4_05_root_locus' or "
            "'ext7_01_operating_point' (lower-case slug)"
        )
    if directory is None:
        root = project_root()
        path = root / "figures" / f"{name}.png"
        shown = path.relative_to(root).as_posix()
    else:
        path = Path(directory) / f"{name}.png"
        shown = path.name
    if os.environ.get("LG_AVC_FIGURE_LINT") == "1":
        problems = lint_figure(fig)
        if problems:
            raise ValueError(f"figure {name!r} fails the figure lint: " + "; ".join(problems))
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, format="png", metadata={"Software": None})
    if close:
        plt.close(fig)
    return SavedFigure(path, shown)

