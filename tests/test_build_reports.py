"""The report builder: checked first, one line per failure, atomic, quiet on Ctrl-C, parallel
and byte-identical, in a pinned kernel environment.

Runs ``tools/build_reports.py`` as the user does, on small notebooks in a temporary folder
(``--no-artifacts --reports <tmp>``), so nothing under the checkout is touched.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import nbformat
import psutil
import pytest

ROOT = Path(__file__).resolve().parents[1]
BUILDER = ROOT / "tools" / "build_reports.py"


def notebook(path: Path, *sources: str) -> Path:
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(s) for s in sources]
    nbformat.write(nb, path)
    return path


def build(tmp_path: Path, *paths: Path, jobs: int = 2, env: dict | None = None,
          **kwargs) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, str(BUILDER), "--no-artifacts", "--no-html", "--jobs", str(jobs),
         *map(str, paths)],
        capture_output=True, text=True, env=dict(os.environ, **(env or {})), timeout=120, **kwargs)


def builder():
    sys.path.insert(0, str(ROOT / "tools"))
    import build_reports

    return build_reports


def test_a_corrupt_notebook_stops_the_build_before_anything_runs(tmp_path, capsys):
    good = notebook(tmp_path / "good.ipynb", "print(1)")
    before = good.read_bytes()
    corrupt = tmp_path / "corrupt.ipynb"
    corrupt.write_text('{"cells": [', encoding="utf-8")
    invalid = tmp_path / "invalid.ipynb"
    invalid.write_text('{"cells": 3, "metadata": {}, "nbformat": 4, "nbformat_minor": 5}')
    for bad, words in ((corrupt, "not a valid notebook"), (invalid, "not a valid notebook"),
                       (tmp_path / "absent.ipynb", "cannot be read")):
        status = builder().main(["--no-artifacts", "--no-html", str(good), str(bad)])
        lines = capsys.readouterr().err.strip().splitlines()
        assert status == 1
        assert len(lines) == 1 and bad.name in lines[0] and words in lines[0], lines
    assert good.read_bytes() == before


def test_a_failing_cell_is_named_in_one_line_and_its_notebook_left_as_it_was(tmp_path):
    failing = notebook(tmp_path / "failing.ipynb", "x = 1", "1 / 0")
    before = failing.read_bytes()
    out = build(tmp_path, failing)
    assert out.returncode == 1
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1, out.stderr
    assert "failing.ipynb" in lines[0] and "cell 1" in lines[0] and "ZeroDivisionError" in lines[0]
    assert failing.read_bytes() == before


def test_parallel_builds_are_byte_identical_whatever_the_shell_has(tmp_path):
    """MPLBACKEND=Agg, PYTHONHASHSEED and PYTHONWARNINGS in the shell change nothing: the kernels
    get the pinned environment; two notebooks side by side give the bytes of one after another."""
    sources = ("import matplotlib, os\nprint(matplotlib.get_backend(), os.environ['PYTHONHASHSEED'])",
               "print(list({'lg', 'avc', 'pra', 'lm', 'thesis'}))",
               "import matplotlib.pyplot as plt\nplt.plot([0, 1], [1, 0]); plt.show()")
    hostile = {"MPLBACKEND": "Agg", "PYTHONHASHSEED": "123", "PYTHONWARNINGS": "error"}
    original = notebook(tmp_path / "original.ipynb", *sources).read_bytes()
    built = []
    for jobs, count in ((2, 2), (1, 1)):       # two side by side, then one alone
        folder = tmp_path / f"jobs{jobs}"
        folder.mkdir()
        paths = [folder / f"n{i}.ipynb" for i in range(count)]
        for path in paths:
            path.write_bytes(original)
        out = build(folder, *paths, jobs=jobs, env=hostile)
        assert out.returncode == 0, out.stderr
        built += [p.read_bytes() for p in paths]
        assert not [p.name for p in folder.iterdir() if p.name.startswith(".")]  # no temp files
    assert built[0] != original and built[0] == built[1] == built[2]
    nb = nbformat.reads(built[0].decode(), 4)
    assert nb.cells[0].outputs[0].text.split() == ["module://matplotlib_inline.backend_inline", "0"]
    assert "image/png" in nb.cells[2].outputs[0].data


@pytest.mark.skipif(not hasattr(signal, "SIGINT") or sys.platform == "win32", reason="POSIX")
def _sigint_as_a_terminal_has_it():
    # A background job (``make test &``) starts with SIGINT ignored, and Python keeps an
    # ignored SIGINT: the builder is started as from a terminal, with SIGINT at its default.
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def test_ctrl_c_ends_the_build_quietly_and_shuts_the_kernels_down(tmp_path):
    # The cell outlasts every wait below: only the interrupt can end the build in time.
    slow = notebook(tmp_path / "slow.ipynb", "import time\ntime.sleep(3600)")
    before = slow.read_bytes()
    # As a terminal does: SIGINT to the whole foreground process group.
    proc = subprocess.Popen(
        [sys.executable, str(BUILDER), "--no-artifacts", "--no-html", str(slow)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True,
        preexec_fn=_sigint_as_a_terminal_has_it)
    deadline = time.monotonic() + 60
    kernels = []
    while not kernels and time.monotonic() < deadline:   # wait until the kernel is up
        kernels = [c for c in psutil.Process(proc.pid).children(recursive=True)
                   if "ipykernel" in " ".join(c.cmdline())]
        time.sleep(0.2)
    assert kernels, "no kernel started"
    time.sleep(1.0)  # into its first cell (or still starting it: either way a quiet stop)
    os.killpg(proc.pid, signal.SIGINT)
    try:
        out, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        for p in [psutil.Process(proc.pid), *kernels]:
            p.kill()
        proc.communicate()
        pytest.fail("the build did not stop within 60 s of Ctrl-C")
    assert proc.returncode == 130
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("interrupted"), err
    assert slow.read_bytes() == before
    gone, alive = psutil.wait_procs(kernels, timeout=10)
    assert not alive, "a kernel of the build is still running"


def test_write_atomically_replaces_whole_files_only(tmp_path):
    sys.path.insert(0, str(ROOT / "tools"))
    from build_reports import write_atomically

    target = tmp_path / "x.csv"
    write_atomically(target, b"a,b\n")
    stamp = target.stat().st_mtime_ns
    write_atomically(target, b"a,b\n")        # same bytes: the file is not touched
    assert target.stat().st_mtime_ns == stamp
    write_atomically(target, b"c\n")
    assert target.read_bytes() == b"c\n" and sorted(p.name for p in tmp_path.iterdir()) == ["x.csv"]


def test_consecutive_prints_to_one_stream_are_one_output():
    """Under load a cell's prints can arrive as several stream messages; the stored notebook
    must not depend on that."""
    from build_reports import normalise

    nb = nbformat.v4.new_notebook()
    cell = nbformat.v4.new_code_cell("print(1); print(2)")
    cell.outputs = [nbformat.v4.new_output("stream", name="stdout", text="1\n"),
                    nbformat.v4.new_output("stream", name="stdout", text="2\n"),
                    nbformat.v4.new_output("stream", name="stderr", text="w\n"),
                    nbformat.v4.new_output("stream", name="stdout", text="3\n")]
    nb.cells = [cell]
    normalise(nb)
    assert [(o.name, o.text) for o in nb.cells[0].outputs] == [
        ("stdout", "1\n2\n"), ("stderr", "w\n"), ("stdout", "3\n")]


def test_the_numeric_kernel_settings_reach_the_notebook_kernels(tmp_path):
    """CI runs the suite once more under other numeric kernels (``OPENBLAS_CORETYPE``,
    ``NPY_DISABLE_CPU_FEATURES``): the pinned kernel environment passes them on, so the
    notebooks really run on those kernels."""
    probe = notebook(tmp_path / "probe.ipynb", "\n".join([
        "import numpy as np, threadpoolctl",
        "from numpy._core._multiarray_umath import __cpu_features__",
        "print(sorted({i['architecture'] for i in threadpoolctl.threadpool_info()"
        " if i['internal_api'] == 'openblas'}), __cpu_features__['X86_V3'])"]))
    out = build(tmp_path, probe, env={"OPENBLAS_CORETYPE": "Prescott",
                                      "NPY_DISABLE_CPU_FEATURES": "X86_V3"})
    assert out.returncode == 0, out.stderr
    printed = nbformat.read(probe, 4).cells[0].outputs[0].text
    # OpenBLAS calls its Prescott kernels Katmai; numpy's AVX2 (x86-64-v3) loops are off
    assert printed.split() == ["['Katmai']", "False"], printed
