"""Build every report of the workbook.

Executes each notebook under ``notebooks/`` in order and in place (nbclient,
the ``python3`` kernel of the running environment), which refreshes the PNG
figures under ``figures/``; writes the reproduction ledger to
``figures/reproduction_ledger.csv``, regenerates the results section of
``README.md`` from ``lg_avc.catalog`` and writes an HTML copy of each notebook
to ``reports/`` (git-ignored). Prints one line per notebook with its wall time.
If a cell raises, stops with a message naming the notebook and the cell and
leaves that notebook file untouched.

The stored notebooks are normalised so that a rebuild is byte-identical:
no execution timestamps, no widget model ids or widget state, a fixed notebook
metadata block.

Usage::

    python tools/build_reports.py                 # every notebook
    python tools/build_reports.py notebooks/04_modeling_and_simulation.ipynb
"""

from __future__ import annotations

import argparse
import copy
import os
import sys
import time
from pathlib import Path

import nbformat
import zmq
from jupyter_client.manager import KernelManager
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError

sys.path.insert(0, str(Path(__file__).resolve().parent))
from html_export import export_html  # noqa: E402  (tools/ is not a package)

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
REPORTS = ROOT / "reports"
FIGURES = ROOT / "figures"

#: The notebook metadata JupyterLab writes for the project's kernel (ipykernel's
#: kernel_info: the kernelspec and the language_info of the Python that runs the kernel,
#: the one running this script). Committed notebooks carry exactly this, so opening one in
#: Lab changes nothing.
METADATA = {
    "kernelspec": {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"},
    "language_info": {
        "codemirror_mode": {"name": "ipython", "version": sys.version_info[0]},
        "file_extension": ".py",
        "mimetype": "text/x-python",
        "name": "python",
        "nbconvert_exporter": "python",
        "pygments_lexer": f"ipython{sys.version_info[0]}",
        "version": sys.version.split()[0],
    },
}
RANDOM_MIME = ("application/vnd.jupyter.widget-view+json",)


class NotebookFailed(RuntimeError):
    """A cell raised while executing a notebook."""


def normalise(nb) -> None:
    """Strip what changes from run to run; give every cell a stable id.

    The metadata becomes :data:`METADATA`; execution timings, widget views
    (random model ids) and widget state go. Also the server's pre-save hook
    (``jupyter/jupyter_server_config.py``), so that saving a notebook in
    JupyterLab after running it writes what the report builder writes.
    """
    nb.metadata = nbformat.from_dict(copy.deepcopy(METADATA))
    for index, cell in enumerate(nb.cells):
        cell.setdefault("id", f"cell-{index:03d}")
        cell.metadata.pop("execution", None)
        for output in cell.get("outputs", []):
            for mime in RANDOM_MIME:
                output.get("data", {}).pop(mime, None)
            output.get("metadata", {}).pop("widgets", None)


def _failed_cell(nb) -> str:
    for index, cell in enumerate(nb.cells):
        for output in cell.get("outputs", []):
            if output.get("output_type") == "error":
                first = cell.source.strip().splitlines()[0] if cell.source.strip() else ""
                return (f"cell {index} (execution count {cell.get('execution_count')}, "
                        f"first line {first!r}) raised {output.get('ename')}: "
                        f"{output.get('evalue')}")
    return "a cell raised (no error output recorded)"


def execute(path: Path, timeout: int = 600) -> float:
    """Execute one notebook in place; return its wall time in seconds."""
    nb = nbformat.read(path, as_version=4)
    # CurveZMQ between client and kernel where available (ipykernel >= 7.3 warns otherwise).
    km = KernelManager(kernel_name="python3",
                       transport_encryption="auto" if zmq.has("curve") else "disabled")
    client = NotebookClient(
        nb, km=km, kernel_name="python3", timeout=timeout, allow_errors=False,
        record_timing=False,
        resources={"metadata": {"path": str(path.parent)}},
    )
    start = time.perf_counter()
    try:
        client.execute()
    except CellExecutionError as exc:
        raise NotebookFailed(f"{path.relative_to(ROOT)}: {_failed_cell(nb)}") from exc
    finally:
        if km.has_kernel:  # the client does not own a kernel manager it was given
            km.shutdown_kernel(now=False)
    elapsed = time.perf_counter() - start
    normalise(nb)
    nbformat.write(nb, path)
    export_html(nb, path, REPORTS)
    return elapsed


def write_artifacts() -> list[str]:
    """Write every file of :data:`lg_avc.presentation.artifacts.ARTIFACTS`; return their paths."""
    from lg_avc.presentation.artifacts import render

    def read(relative: str) -> str:
        path = ROOT / relative
        return path.read_text(encoding="utf-8") if path.exists() else ""

    texts = render(read)
    for relative, text in texts.items():
        (ROOT / relative).write_text(text, encoding="utf-8", newline="")
    return list(texts)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("notebooks", nargs="*", type=Path,
                        help="notebooks to build (default: all under notebooks/)")
    args = parser.parse_args(argv)
    os.environ.setdefault("PYTHONHASHSEED", "0")
    paths = [p.resolve() for p in args.notebooks] or sorted(NOTEBOOKS.glob("[0-9][0-9]_*.ipynb"))
    total = 0.0
    for path in paths:
        try:
            elapsed = execute(path)
        except NotebookFailed as exc:
            print(f"FAILED  {exc}", file=sys.stderr)
            return 1
        total += elapsed
        print(f"{path.relative_to(ROOT).as_posix():<52} {elapsed:6.1f} s", flush=True)
    for relative in write_artifacts():
        print(f"{relative:<52} written")
    print(f"{'total':<52} {total:6.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
