"""Saving figures: stable names, fixed PNG metadata, the project's ``figures/`` folder.

The default folder is ``figures/`` of the project this package belongs to
(found from the package's own location, never from the working directory),
or the folder named by the environment variable ``LG_AVC_FIGURES``, which
the test suite points at a temporary folder so that running the notebooks
under test writes nothing into the checkout. Every PNG is written to a
temporary file in the target folder and renamed over the old one, so an
interrupted run leaves either the old figure or the new one, never half a
file.
"""

from __future__ import annotations

import io
import os
import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from lg_avc.core.validation import checked, flag, instance, optional, path, pattern, reject, text
from lg_avc.presentation.figure_lint import lint_figure

__all__ = ["FIGURES_ENVIRONMENT", "FIGURE_NAME_RULE", "project_root", "figures_folder",
           "SavedFigure", "save_figure", "write_atomically"]

#: Environment variable naming another folder for :func:`save_figure`'s default.
FIGURES_ENVIRONMENT = "LG_AVC_FIGURES"

#: The folder that holds this package (``lg_avc``).
_PACKAGE = Path(__file__).resolve().parents[1]

#: The argument rule of a figure's name (``figures/<name>.png``).
FIGURE_NAME_RULE = pattern(r"(fig|ext)[0-9A-Z]+_[0-9]{2}[a-z]?_[a-z0-9_]+",
                           "a figure name like 'fig4_05_root_locus' or 'ext7_01_operating_point' "
                           "(lower-case slug)")


@checked(start=optional(path()))
def project_root(start: str | os.PathLike | None = None) -> Path:
    """The project directory: the nearest directory at or above ``start`` that holds
    ``pyproject.toml``.

    Without ``start``, the directory above this package, provided it holds
    the project's ``pyproject.toml`` (an editable install or a checkout); the
    working directory plays no part, so a notebook run from another folder
    cannot write into another project's ``figures/``.

    Raises
    ------
    FileNotFoundError
        If there is none (for example a package installed into
        ``site-packages``: pass ``directory`` to :func:`save_figure` or set
        ``LG_AVC_FIGURES``).
    """
    if start is None:
        root = _PACKAGE.parent
        if (root / "pyproject.toml").is_file() and (root / "lg_avc").resolve() == _PACKAGE:
            return root
        raise FileNotFoundError(
            f"lg_avc is not inside its project (no pyproject.toml next to {_PACKAGE.name!r}); "
            f"pass save_figure(directory=...) or set {FIGURES_ENVIRONMENT}")
    here = start.resolve()
    for candidate in (here, *here.parents):
        if (candidate / "pyproject.toml").is_file():
            return candidate
    raise FileNotFoundError(f"no pyproject.toml at or above {here.name!r}")


def figures_folder() -> Path:
    """Where :func:`save_figure` writes by default: ``$LG_AVC_FIGURES`` if set, else
    ``figures/`` of :func:`project_root`."""
    override = os.environ.get(FIGURES_ENVIRONMENT)
    return Path(override) if override else project_root() / "figures"


@checked(target=path(), data=instance(bytes, "bytes"))
def write_atomically(target: str | os.PathLike, data: bytes) -> Path:
    """Write ``data`` to ``target`` through a temporary file in the same folder and a rename.

    A reader (or a run interrupted half-way) sees the old file or the new one,
    never a truncated file. The file is left untouched if it already holds
    ``data``.
    """
    target.parent.mkdir(parents=True, exist_ok=True)
    if target.is_file() and target.read_bytes() == data:
        return target
    fd, temporary = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.chmod(temporary, 0o644)
        os.replace(temporary, target)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
    return target


@checked(path=path(), shown=text())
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


@checked(name=FIGURE_NAME_RULE, fig=instance(Figure, "a matplotlib Figure"),
         directory=optional(path()), close=flag())
def save_figure(fig, name: str, directory: str | os.PathLike | None = None,
                close: bool = True) -> SavedFigure:
    """Save ``fig`` as ``<directory>/<name>.png`` with fixed metadata.

    The PNG carries no software or date metadata, so running a notebook twice
    writes identical bytes; it is rendered in memory and written atomically
    (:func:`write_atomically`). The figure is rendered once: it is closed
    after saving (unless ``close=False``) and the returned object displays
    the saved file.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    name : str
        Stable name carrying the thesis figure number, for example
        ``"fig4_05_root_locus"``; workbook figures with no thesis counterpart
        start with ``ext`` and the chapter (``"ext7_01_operating_point"``).
    directory : path, optional
        Default: :func:`figures_folder` (``figures/`` of the project, or
        ``$LG_AVC_FIGURES``).
    close : bool
        Close the figure after saving (default true).

    Returns
    -------
    SavedFigure
        Shows as the PNG in a notebook; its text is ``"figures/<name>.png"``
        for the default folder (whichever it is), or the file name if
        ``directory`` is given.
    """
    if directory is None:
        path_, shown = figures_folder() / f"{name}.png", f"figures/{name}.png"
    else:
        path_, shown = directory / f"{name}.png", f"{name}.png"
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", metadata={"Software": None})
    if os.environ.get("LG_AVC_FIGURE_LINT") == "1":
        problems = lint_figure(fig, saved=True)      # as just drawn into the file
        if problems:
            reject("save_figure", "fig", "a figure that passes the figure lint ("
                   + "; ".join(problems) + ")", name)
    write_atomically(path_, buffer.getvalue())
    if close:
        plt.close(fig)
    return SavedFigure(path_, shown)
