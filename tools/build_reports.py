"""Build every report of the workbook.

Executes each notebook under ``notebooks/`` in place (nbclient, the
``python3`` kernel of the running environment), which refreshes the PNG
figures under ``figures/`` and the CSV tables notebook 08 saves there; then writes
the derived files of ``catalog.py`` from those tables (the findings section of
``README.md``, the generated cells of ``notebooks/00_index.ipynb``, set before that
notebook is stored) and an HTML copy of each notebook to ``reports/`` (git-ignored).
Prints one line per notebook with its wall time.

* **In parallel**: the notebooks are independent, so they run side by side,
  one kernel per available core and one more (``--jobs``; a kernel waits while it
  starts and while its outputs are written, which the extra one fills), the longest first (the wall
  times of the last build are kept in ``reports/timings.json``). The results are
  byte-identical to a build one notebook after another (``--jobs 1``).
* **Checked first**: every notebook is read and validated before anything
  runs; a corrupt one stops the build with one line naming it.
* **Atomic**: every notebook, HTML copy and derived file is written to a
  temporary file and renamed (as the figures are by ``save_figure``), so an
  interrupted build leaves each file old or new, never half-written. If a
  cell raises, the build stops with one line naming the notebook and the cell,
  and leaves that notebook untouched.
* **Quiet on Ctrl-C**: the kernels are shut down and one line says so.
* **Pictures kept**: a figure (``figures/*.png``) or an image output that shows
  the same picture as before, within the tolerance of :mod:`pictures` (the
  anti-aliasing of another CPU's numeric kernels), keeps its committed bytes,
  so a rebuild on another machine leaves the checkout as it was.
* **Pinned**: the kernels run in the environment of
  :mod:`kernel_environment` (``MPLBACKEND``, ``PYTHONHASHSEED``, ...),
  whatever the user's shell has.

The stored notebooks are normalised so that a rebuild is byte-identical:
no execution timestamps, no widget model ids or widget state, a fixed notebook
metadata block.

Usage::

    python tools/build_reports.py                 # every notebook
    python tools/build_reports.py notebooks/04_modeling_and_simulation.ipynb
    python tools/build_reports.py --jobs 1        # one after another
"""

from __future__ import annotations

import argparse
import asyncio
import atexit
import base64
import copy
import json
import os
import re
import sys
import tempfile
import threading
import time
from pathlib import Path

#: Exit status after Ctrl-C (128 + SIGINT), as a shell reports it.
INTERRUPTED = 130

try:
    import nbformat

    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from kernel_environment import pin  # noqa: E402  (tools/ is not a package)
    from pictures import same_picture  # noqa: E402
except KeyboardInterrupt:  # Ctrl-C while starting up: nothing has run yet
    print("interrupted before any notebook ran", file=sys.stderr)
    sys.exit(INTERRUPTED)

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
REPORTS = ROOT / "reports"
FIGURES = ROOT / "figures"
#: The notebook whose generated cells the derived files include (catalog.INDEX).
INDEX = "notebooks/00_index.ipynb"
#: Wall times of the last build (in the reports folder), for the schedule of the next.
TIMINGS = "timings.json"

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

#: Kernel managers of this build (their kernels are killed if the build is interrupted).
_MANAGERS: list = []


def _kill_kernels() -> None:
    """Kill the kernel processes still running (each has a session, hence a group, of its own)."""
    import signal

    for km in _MANAGERS:
        process = getattr(getattr(km, "provisioner", None), "process", None)
        if process is not None and process.poll() is None:
            try:
                os.killpg(process.pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                process.kill()


class NotebookFailed(RuntimeError):
    """A notebook could not be read, executed or written (the message names it)."""


def normalise(nb) -> None:
    """Strip what changes from run to run; give every cell a stable id.

    The metadata becomes :data:`METADATA`; execution timings, widget views
    (random model ids) and widget state go; consecutive prints to one stream become one
    output. Also the server's pre-save hook
    (``jupyter/jupyter_server_config.py``), so that saving a notebook in
    JupyterLab after running it writes what the report builder writes.
    """
    nb.metadata = nbformat.from_dict(copy.deepcopy(METADATA))
    for index, cell in enumerate(nb.cells):
        cell.setdefault("id", f"cell-{index:03d}")
        cell.metadata.pop("execution", None)
        if "outputs" in cell:
            cell.outputs = _merged_streams(cell.outputs)
        for output in cell.get("outputs", []):
            for mime in RANDOM_MIME:
                output.get("data", {}).pop(mime, None)
            output.get("metadata", {}).pop("widgets", None)


def _merged_streams(outputs: list) -> list:
    """Consecutive stream outputs of one name joined into one: how a cell's prints arrive
    (one message or several) depends on the kernel's flush timing, not on the cell."""
    merged = []
    for output in outputs:
        last = merged[-1] if merged else None
        if (output.get("output_type") == "stream" and last is not None
                and last.get("output_type") == "stream" and last.get("name") == output.get("name")):
            last["text"] = "".join(last["text"]) + "".join(output["text"])
        else:
            merged.append(output)
    return merged


def _pictures(nb) -> dict[tuple[str, int], str]:
    """The PNG outputs of a notebook: (cell id, index among the cell's PNGs) -> base64 text."""
    out = {}
    for cell in nb.cells:
        pngs = [o for o in cell.get("outputs", []) if "image/png" in o.get("data", {})]
        for index, output in enumerate(pngs):
            out[cell.get("id"), index] = output.data["image/png"]
    return out


#: The text output of a figure saved by ``lg_avc``'s ``save_figure``: ``figures/<name>.png``.
_SAVED = re.compile(r"^'?figures/([A-Za-z0-9_]+\.png)'?$")


def keep_same_pictures(nb, stored: dict[tuple[str, int], str], figures: dict[Path, bytes]) -> None:
    """Give every PNG output of ``nb`` that shows the picture it showed before the bytes it
    had then (:func:`pictures.same_picture`): those of the same output (same cell, same
    place) in ``stored``. An output that shows a saved figure (its text is
    ``figures/<name>.png``) keeps them only together with the figure file: if the file held
    those bytes before the build (``figures``), they are put back into it too.
    """
    for cell in nb.cells:
        pngs = [o for o in cell.get("outputs", []) if "image/png" in o.get("data", {})]
        for index, output in enumerate(pngs):
            old, new = stored.get((cell.get("id"), index)), output.data["image/png"]
            if old is None or old == new:
                continue
            old_bytes = base64.b64decode("".join(old))
            saved = _SAVED.match("".join(output.data.get("text/plain", "")).strip())
            path = FIGURES / saved[1] if saved else None
            if path is not None and figures.get(path) != old_bytes:
                continue                    # the file was removed or edited: draw it anew
            if same_picture(old_bytes, base64.b64decode("".join(new))):
                output.data["image/png"] = old
                if path is not None:
                    write_atomically(path, old_bytes)


def keep_same_figures(before: dict[Path, bytes]) -> None:
    """Put back the bytes a figure file had before the build where the new file shows the
    same picture (:func:`pictures.same_picture`): the figures no output shows (the
    explorers' pictures), after the build."""
    for path, old in before.items():
        try:
            new = path.read_bytes()
        except OSError:
            continue
        if new != old and same_picture(old, new):
            write_atomically(path, old)


def shown(path: Path) -> str:
    """``path`` relative to the project if it is inside it, else as given."""
    try:
        return path.resolve().relative_to(ROOT).as_posix()
    except ValueError:
        return str(path)


def one_line(text: object) -> str:
    """The first non-empty line of ``text`` (messages are printed on one line)."""
    lines = [line.strip() for line in str(text).splitlines() if line.strip()]
    return lines[0] if lines else ""


def write_atomically(target: Path, data: bytes) -> None:
    """Write ``data`` to ``target`` through a temporary file in the same folder and a rename
    (the file is left untouched if it already holds ``data``)."""
    target.parent.mkdir(parents=True, exist_ok=True)
    if target.is_file() and target.read_bytes() == data:
        return
    fd, temporary = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.chmod(temporary, 0o644)
        os.replace(temporary, target)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def read_notebook(path: Path):
    """Read and validate one notebook; :class:`NotebookFailed` names it otherwise."""
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise NotebookFailed(f"{shown(path)}: cannot be read ({one_line(exc)})") from None
    try:
        nb = nbformat.reads(text, as_version=4)
        nbformat.validate(nb)
    except Exception as exc:  # noqa: BLE001 - NotJSONError, ValidationError, KeyError, ...
        raise NotebookFailed(f"{shown(path)}: not a valid notebook "
                             f"({type(exc).__name__}: {one_line(exc)})") from None
    return nb


def _failed_cell(nb) -> str:
    for index, cell in enumerate(nb.cells):
        for output in cell.get("outputs", []):
            if output.get("output_type") == "error":
                first = cell.source.strip().splitlines()[0] if cell.source.strip() else ""
                return (f"cell {index} (execution count {cell.get('execution_count')}, "
                        f"first line {first!r}) raised {output.get('ename')}: "
                        f"{one_line(output.get('evalue'))}")
    return "a cell raised (no error output recorded)"


async def execute(path: Path, nb, reports: Path, figures: dict[Path, bytes],
                  timeout: int = 600) -> float:
    """Execute one notebook and write it in place; return its wall time in seconds."""
    import zmq
    from jupyter_client.manager import AsyncKernelManager
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError

    # CurveZMQ between client and kernel where available (ipykernel >= 7.3 warns otherwise).
    stored = _pictures(nb)
    km = AsyncKernelManager(kernel_name="python3",
                            transport_encryption="auto" if zmq.has("curve") else "disabled")
    _MANAGERS.append(km)
    client = NotebookClient(nb, km=km, kernel_name="python3", timeout=timeout,
                            allow_errors=False, record_timing=False,
                            resources={"metadata": {"path": str(path.parent)}})
    # The kernel's own log (warnings, a crash) goes to a file beside the HTML copies (or to a
    # temporary file, removed if the notebook runs through).
    if reports is None:
        log = tempfile.NamedTemporaryFile(prefix=f"{path.stem}.", suffix=".kernel.log",
                                          delete=False)
    else:
        reports.mkdir(parents=True, exist_ok=True)
        log = open(reports / f"{path.stem}.kernel.log", "wb")  # noqa: SIM115 - closed below
    start = time.perf_counter()
    try:
        await client.async_execute(stdout=log, stderr=log)
    except CellExecutionError:
        raise NotebookFailed(f"{shown(path)}: {_failed_cell(nb)}") from None
    except NotebookFailed:
        raise
    except Exception as exc:  # noqa: BLE001 - a dead kernel, a timeout: name the notebook
        raise NotebookFailed(f"{shown(path)}: {type(exc).__name__}: {one_line(exc)} "
                             f"(kernel log: {shown(Path(log.name))})") from None
    finally:
        # nbclient registers an exit handler per client and may leave it when cancelled.
        atexit.unregister(client._cleanup_kernel)
        # The client does not own a kernel manager it was given. Every output has arrived
        # (or the build is stopping): the kernel is stopped at once, as nbval stops its
        # kernels. A polite shutdown request would often wait 2.5 s for an ipykernel that
        # does not exit, then signal it, holding a slot idle meanwhile.
        if km.has_kernel:
            await asyncio.shield(km.shutdown_kernel(now=True))
        log.close()
    elapsed = time.perf_counter() - start
    if reports is None:
        Path(log.name).unlink(missing_ok=True)

    def store():
        from html_export import export_html

        normalise(nb)
        keep_same_pictures(nb, stored, figures)
        text = nbformat.writes(nb)
        write_atomically(path, (text if text.endswith("\n") else text + "\n").encode("utf-8"))
        if reports is not None:
            export_html(nb, path, reports)

    try:
        await asyncio.to_thread(store)
    except OSError as exc:
        raise NotebookFailed(f"{shown(path)}: cannot be written ({one_line(exc)})") from None
    return elapsed


def write_artifacts(texts: dict[str, str]) -> list[str]:
    """Write the rendered derived files (atomically); return their paths."""
    for relative, text in texts.items():
        write_atomically(ROOT / relative, text.encode("utf-8"))
    return list(texts)


def _timings(reports: Path | None) -> dict[str, float]:
    try:
        return json.loads((reports / TIMINGS).read_text(encoding="utf-8"))
    except (OSError, ValueError, TypeError):
        return {}


def _estimates(paths: list[Path], reports: Path | None) -> dict[str, float]:
    known = _timings(reports)
    # Without a previous build, the file size stands for the run time (outputs, figures).
    return {shown(p): float(known.get(shown(p), p.stat().st_size / 1e5)) for p in paths}


async def build(notebooks: list[tuple[Path, object]], jobs: int, artifacts: bool,
                reports: Path, figures: dict[Path, bytes]) -> tuple[dict[str, float], list[str]]:
    """Run the notebooks on ``jobs`` slots, longest first; then write the derived files from
    what they wrote (the README's findings, notebook 00's generated cells), and store the
    index notebook with them."""
    estimate = _estimates([p for p, _ in notebooks], reports)
    queue = sorted(notebooks, key=lambda item: -estimate[shown(item[0])])
    slots = asyncio.Semaphore(jobs)
    times: dict[str, float] = {}
    written: list[str] = []
    index = asyncio.get_running_loop().create_future() if artifacts else None

    async def notebook(path, nb):
        if index is not None and path == ROOT / INDEX:
            cells = await index          # rendered once every other notebook has run
            for cell in nb.cells:
                if cell.get("id") in cells:
                    cell.source = cells[cell.id]
        async with slots:
            elapsed = await execute(path, nb, reports, figures)
        times[shown(path)] = elapsed
        print(f"{shown(path):<52} {elapsed:6.1f} s", flush=True)

    others = [asyncio.ensure_future(notebook(p, nb)) for p, nb in queue if p != ROOT / INDEX]
    tasks = list(others)
    try:
        if artifacts:
            await asyncio.gather(*others)
            texts = await asyncio.to_thread(render_artifacts)
            written.extend(write_artifacts(texts["files"]))
            index.set_result(texts["index"])
        tasks += [asyncio.ensure_future(notebook(p, nb)) for p, nb in queue if p == ROOT / INDEX]
        await asyncio.gather(*tasks)
    finally:
        for task in tasks:
            task.cancel()
        await asyncio.gather(*tasks, return_exceptions=True)
    return times, written


def render_artifacts() -> dict[str, dict[str, str]]:
    """The new text of every derived file (``"files"``: path -> text) and the generated
    cells of the index notebook (``"index"``: cell id -> source), from the files as the
    notebooks left them (:func:`catalog.render`)."""
    from catalog import render

    def read(relative: str) -> str:
        path = ROOT / relative
        return path.read_text(encoding="utf-8") if path.exists() else ""

    try:
        return render(read)
    except (OSError, ValueError, KeyError) as exc:
        raise NotebookFailed(f"derived files (tools/catalog.py): {type(exc).__name__}: "
                             f"{one_line(exc)}") from None


def _run_in_thread(coroutine):
    """Run ``coroutine`` on an event loop in a worker thread; Ctrl-C in the main thread
    cancels it (the kernels are shut down) and is re-raised as KeyboardInterrupt."""
    loop = asyncio.new_event_loop()
    result: dict = {}

    def target():
        asyncio.set_event_loop(loop)
        task = loop.create_task(coroutine)
        result["task"] = task
        try:
            result["value"] = loop.run_until_complete(task)
        except BaseException as exc:  # noqa: BLE001 - handed to the main thread
            result["error"] = exc
        finally:
            # nbclient leaves helper tasks (kernel polling) behind when cancelled: end them.
            pending = [t for t in asyncio.all_tasks(loop) if not t.done()]
            for t in pending:
                t.cancel()
            loop.run_until_complete(asyncio.gather(*pending, return_exceptions=True))
            loop.run_until_complete(loop.shutdown_asyncgens())
            loop.close()

    thread = threading.Thread(target=target, name="build", daemon=True)
    thread.start()
    try:
        while thread.is_alive():
            thread.join(0.2)
    except KeyboardInterrupt:
        task = result.get("task")
        if task is not None and not loop.is_closed():
            loop.call_soon_threadsafe(task.cancel)
        thread.join(5)
        raise
    if "error" in result:
        raise result["error"]
    return result["value"]


def jobs_available() -> int:
    """The cores this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("notebooks", nargs="*", type=Path,
                        help="notebooks to build (default: all under notebooks/)")
    parser.add_argument("--jobs", "-j", type=int, default=jobs_available() + 1,
                        help="notebooks run at the same time (default: the available cores + 1)")
    parser.add_argument("--no-artifacts", action="store_true",
                        help="do not rewrite the derived files (the README's findings, the "
                             "generated cells of notebook 00)")
    parser.add_argument("--reports", type=Path, default=REPORTS,
                        help="folder of the HTML copies (default: reports/)")
    parser.add_argument("--no-html", action="store_true", help="do not write the HTML copies")
    args = parser.parse_args(argv)
    if args.jobs < 1:
        parser.error("--jobs must be an integer >= 1")
    pin()
    paths = [p.resolve() for p in args.notebooks] or sorted(NOTEBOOKS.glob("[0-9][0-9]_*.ipynb"))
    start = time.perf_counter()
    try:
        notebooks = [(p, read_notebook(p)) for p in paths]
        figures = {p: p.read_bytes() for p in sorted(FIGURES.glob("*.png"))}
        try:
            times, written = _run_in_thread(build(notebooks, args.jobs, not args.no_artifacts,
                                                  None if args.no_html else args.reports, figures))
        except NotebookFailed:
            keep_same_figures(figures)
            raise
        keep_same_figures(figures)
    except NotebookFailed as exc:
        print(f"FAILED  {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        # The kernels were asked to stop; kill what is left and leave at once (the exit handlers
        # of nbclient and jupyter_client would wait on their channels and report on stderr).
        _kill_kernels()
        print("interrupted: the kernels are shut down; every file is either as before or "
              "completely rewritten", file=sys.stderr)
        sys.stdout.flush()
        sys.stderr.flush()
        folder = os.environ.get("LG_AVC_IPYTHONDIR")
        if folder and Path(folder).name.startswith("lg-avc-ipython-"):
            import shutil

            shutil.rmtree(folder, ignore_errors=True)
        os._exit(INTERRUPTED)
    for relative in written:
        print(f"{relative:<52} written")
    if not args.no_html:
        known = _timings(args.reports)
        write_atomically(args.reports / TIMINGS, json.dumps({**known, **times}, indent=1,
                                                            sort_keys=True).encode("utf-8"))
    print(f"{'total (wall)':<52} {time.perf_counter() - start:6.1f} s "
          f"({sum(times.values()):.1f} s of notebooks on {args.jobs} jobs)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
