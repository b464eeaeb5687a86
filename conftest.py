"""Test configuration of the whole project (loaded for every pytest run inside it).

* **The kernels' environment** is pinned (:mod:`tools.kernel_environment`:
  ``MPLBACKEND``, ``MATPLOTLIBRC``, ``PYTHONHASHSEED``, the kernel spec, ...),
  so a user's shell cannot change what nbval's kernels print or draw.
  matplotlib is switched to Agg inside the test process only.
* **Figures go to a temporary folder**: ``LG_AVC_FIGURES`` points
  ``save_figure`` (in nbval's kernels too) at a folder outside the checkout.
* **Every saved figure is linted** (``tools/figure_lint.py``): the lint is installed in
  this process and, by a startup file of the pinned IPython profile, in every kernel the
  tests start, so a figure that fails it fails its notebook under nbval.
* **Pictures are compared as pictures**: nbval compares the text outputs
  exactly and skips PNGs; here every cell's PNG outputs are compared too, decoded,
  within the tolerance of ``tools/pictures.py`` (anti-aliasing that another CPU's
  numeric kernels change passes, a moved curve or a changed label fails), and
  ``tests/test_committed_figures.py`` checks that every committed
  ``figures/*.png`` is byte-for-byte the image its notebook's stored output
  shows; together a committed PNG that differs from what its notebook draws
  fails.
* **Nothing under the checkout changes**: the controller takes a snapshot of
  the files (sizes and modification times, caches and ``.venv`` excluded)
  when the session starts and fails the run if it differs at the end.
* **The whole suite runs from any directory**: ``pytest`` with no paths run
  inside ``tests/`` or ``notebooks/`` collects the ``testpaths`` of the
  project, not the subset below the working directory.
"""

from __future__ import annotations

import atexit
import os
import shutil
import sys
import tempfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT / "tools"))
from kernel_environment import pin  # noqa: E402  (tools/ is not a package)
from pictures import png_outputs_differ  # noqa: E402

pin()
import figure_lint  # noqa: E402  (after pin(): it imports matplotlib, which reads MATPLOTLIBRC)

figure_lint.install()
if not os.environ.get("PYTEST_XDIST_WORKER"):
    # The tests' copy of the pinned IPython profile, with a startup file that loads the lint
    # from tools/ into every kernel (its sys.path and namespace unchanged). A copy of its own:
    # a report build the tests interrupt removes the profile it inherited as lg-avc-ipython-*.
    # The xdist workers inherit it.
    _PROFILE = Path(tempfile.mkdtemp(prefix="lg-avc-tests-ipython-"))
    atexit.register(shutil.rmtree, _PROFILE, True)
    shutil.copytree(os.environ["IPYTHONDIR"], _PROFILE, dirs_exist_ok=True)
    (_PROFILE / "profile_default" / "startup").mkdir(parents=True, exist_ok=True)
    (_PROFILE / "profile_default" / "startup" / "00-lg-avc-figure-lint.py").write_text(
        "import importlib.util as _u\n"
        f"_s = _u.spec_from_file_location('figure_lint', {str(ROOT / 'tools' / 'figure_lint.py')!r})\n"
        "_m = _u.module_from_spec(_s)\n_s.loader.exec_module(_m)\n_m.install()\n"
        "del _u, _s, _m\n", encoding="utf-8")
    os.environ["LG_AVC_IPYTHONDIR"] = os.environ["IPYTHONDIR"] = str(_PROFILE)
    _FIGURES = tempfile.mkdtemp(prefix="lg-avc-figures-")
    atexit.register(shutil.rmtree, _FIGURES, True)
    os.environ["LG_AVC_FIGURES"] = _FIGURES   # the xdist workers inherit it

import matplotlib  # noqa: E402

matplotlib.use("Agg")

#: Not part of the snapshot: environments, caches, version control.
_SKIPPED = {".git", ".venv", "__pycache__", ".pytest_cache", ".ipynb_checkpoints"}


def _snapshot(root: Path) -> dict[str, tuple[int, int]]:
    out = {}
    for folder, dirs, files in os.walk(root):
        dirs[:] = [d for d in dirs if d not in _SKIPPED and not d.startswith(".venv")]
        for name in files:
            path = Path(folder) / name
            try:
                stat = path.stat()
            except FileNotFoundError:
                continue
            out[path.relative_to(root).as_posix()] = (stat.st_size, stat.st_mtime_ns)
    return out


def pytest_configure(config):
    if config.args_source == pytest.Config.ArgsSource.INVOCATION_DIR \
            and config.invocation_params.dir != config.rootpath:
        config.args[:] = [str(config.rootpath / p) for p in config.getini("testpaths")]
    if not hasattr(config, "workerinput"):
        config.stash[_BEFORE] = _snapshot(config.rootpath)


_BEFORE = pytest.StashKey[dict]()


#: Files run first, longest first (xdist hands out whole files in collection order, with
#: ``--no-loadscope-reorder``): those that wait on a browser, a JupyterLab server or report
#: builds, then the notebooks by size (outputs and figures: a proxy of their run time), then
#: the quick unit tests, which fill in the end of the run on whichever worker is free.
_FIRST = ("test_browser.py", "test_build_reports.py", "test_jupyterlab.py")


def _rank(item) -> tuple[int, float]:
    name = item.path.name
    if name in _FIRST:
        return 0, _FIRST.index(name)
    if name.endswith(".ipynb"):
        return 1, -item.path.stat().st_size
    return 2, 0


def _comparing_pictures(item) -> None:
    """Make an nbval cell compare its PNG outputs as pictures after nbval's own comparison
    (which compares every other output exactly and skips PNGs)."""
    exact = item.compare_outputs

    def compare_outputs(test, ref, skip_compare=None):
        if not exact(test, ref, skip_compare):
            return False
        why = png_outputs_differ(test, ref)
        if why:
            item.comparison_traceback.append(why)
        return not why

    item.compare_outputs = compare_outputs


def pytest_collection_modifyitems(session, config, items):
    for item in items:
        if hasattr(item, "compare_outputs") and hasattr(item, "cell"):   # an nbval cell
            _comparing_pictures(item)
    items.sort(key=_rank)     # stable: a file's items keep their order


def pytest_sessionfinish(session, exitstatus):
    config = session.config
    if hasattr(config, "workerinput") or _BEFORE not in config.stash:
        return
    before, after = config.stash[_BEFORE], _snapshot(config.rootpath)
    changed = sorted(p for p in before.keys() | after.keys() if before.get(p) != after.get(p))
    if changed:
        shown = ", ".join(changed[:10]) + (f" and {len(changed) - 10} more" if len(changed) > 10 else "")
        session.config.get_terminal_writer().line(
            f"ERROR: the test run changed files under the checkout: {shown}", red=True)
        session.exitstatus = pytest.ExitCode.TESTS_FAILED
