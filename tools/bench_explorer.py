"""Benchmark of the explorers: kernel-side update time and browser-side latency.

Usage::

    python tools/bench_explorer.py            # both, 28 browser samples
    python tools/bench_explorer.py --kernel   # kernel side only (no browser needed)

The kernel side drives each :class:`~lg_avc.presentation.explorers.Explorer` in
this process (the explorers of the notebook, loaded by ``tools/notebook_explorers.py``)
through a fixed sequence of slider values (compute, draw, encode)
and prints the median and range of the total per update. The browser side
starts JupyterLab on 127.0.0.1 with a token and throwaway settings, runs
``notebooks/09_explore.ipynb`` in Debian's Chromium (driven by Playwright),
types values into slider readouts and measures in the page, from the key that
commits a value to the frame in which the new picture has been decoded and
painted.

The same machinery (starting Lab, finding and launching Chromium, driving a
notebook) is what ``tests/test_browser.py`` uses; it lives here, beside the
benchmark that needs it too.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import re
import secrets
import shutil
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

#: Server flags of ``make lab`` (a test checks the Makefile passes the same ones).
LAB_FLAGS = ("--LabApp.news_url=",
             "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
             "--KernelManager.transport_encryption=auto")

#: Chromium flags: headless in a container, nothing fetched in the background.
CHROMIUM_FLAGS = ("--disable-dev-shm-usage", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--disable-default-apps",
                  "--disable-domain-reliability", "--disable-client-side-phishing-detection",
                  "--disable-breakpad", "--no-first-run", "--no-default-browser-check",
                  "--no-pings", "--disable-features=Translate,OptimizationHints,MediaRouter")

STARTUP_TIMEOUT = 60.0   # s


def chromium_binary() -> tuple[Path | None, str]:
    """Debian's real Chromium binary (the one its ``/usr/bin/chromium`` wrapper starts).

    Returns
    -------
    (path or None, reason)
        ``reason`` says why there is none.
    """
    wrapper = shutil.which("chromium")
    if wrapper is None:
        return None, "no chromium on PATH (Debian: apt-get install chromium)"
    text = Path(wrapper).read_text(errors="replace") if Path(wrapper).stat().st_size < 100_000 \
        else ""
    app = re.search(r"^APPNAME=(\S+)", text, re.M)
    libdir = re.search(r"^LIBDIR=(\S+)", text, re.M)
    if app and libdir:
        binary = Path(libdir.group(1).replace("$APPNAME", app.group(1))) / app.group(1)
    else:
        binary = Path(wrapper).resolve()   # not a wrapper script: the binary itself
    if not (binary.is_file() and os.access(binary, os.X_OK)):
        return None, f"the chromium wrapper {wrapper} starts {binary}, which is missing"
    return binary, ""


def launch_chromium(playwright, binary: Path):
    """Launch headless Chromium from ``binary`` with :data:`CHROMIUM_FLAGS`."""
    args = list(CHROMIUM_FLAGS)
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        args.append("--no-sandbox")          # the sandbox refuses to run as root
    return playwright.chromium.launch(executable_path=str(binary), args=args, headless=True)


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def scratch_tree(folder: Path) -> Path:
    """A working copy of the project for a Lab session: ``notebooks/`` copied, everything
    else linked (so the kernels import this ``lg_avc`` and write this ``figures/``).

    Jupyter's server rewrites a saved file in place (not by rename), so a session that saves
    the project's own notebooks could let a test running beside it read half a file.
    """
    tree = Path(folder) / "tree"
    tree.mkdir(parents=True)
    for item in ROOT.iterdir():
        if item.name == "notebooks":
            shutil.copytree(item, tree / item.name, ignore=shutil.ignore_patterns(".*"))
        elif item.name not in (".git", "reports"):
            (tree / item.name).symlink_to(item)
    return tree


class LabServer:
    """JupyterLab on 127.0.0.1 with a token, the workbook's server configuration
    (``jupyter/``) and throwaway config, settings, workspaces and runtime dirs.

    Use as a context manager; the server's process group is stopped on exit.
    """

    def __init__(self, root_dir: Path, scratch: Path):
        self.root_dir = Path(root_dir)
        self.scratch = Path(scratch)
        self.port = _free_port()
        self.token = secrets.token_hex(16)
        self.url = f"http://127.0.0.1:{self.port}"
        self.proc = None
        self.log_path = self.scratch / "lab.log"

    #: Server extensions the tests do not use, left out to start faster.
    UNUSED_EXTENSIONS = ("jupyter_lsp", "jupyter_server_terminals", "jupyter_server_mathjax",
                         "notebook_shim")

    def __enter__(self):
        config = self.scratch / "config"
        config.mkdir(parents=True, exist_ok=True)
        (config / "jupyter_server_config.json").write_text(json.dumps(
            {"ServerApp": {"jpserver_extensions": {e: False for e in self.UNUSED_EXTENSIONS}}}))
        env = dict(os.environ,
                   JUPYTER_CONFIG_DIR=str(self.scratch / "config"),
                   JUPYTER_CONFIG_PATH=str(ROOT / "jupyter"),
                   JUPYTERLAB_SETTINGS_DIR=str(self.scratch / "settings"),
                   JUPYTERLAB_WORKSPACES_DIR=str(self.scratch / "workspaces"),
                   JUPYTER_RUNTIME_DIR=str(self.scratch / "runtime"),
                   JUPYTER_DATA_DIR=str(self.scratch / "data"))
        env.pop("MPLBACKEND", None)
        cmd = [sys.executable, "-m", "jupyterlab", "--no-browser", "--ServerApp.ip=127.0.0.1",
               f"--ServerApp.port={self.port}", "--ServerApp.port_retries=0",
               f"--IdentityProvider.token={self.token}", f"--ServerApp.root_dir={self.root_dir}",
               "--LabApp.extension_manager=readonly", *LAB_FLAGS]
        if hasattr(os, "geteuid") and os.geteuid() == 0:
            cmd.append("--allow-root")
        self._log = open(self.log_path, "wb")
        self.proc = subprocess.Popen(cmd, cwd=self.root_dir, env=env, stdout=self._log,
                                     stderr=subprocess.STDOUT, start_new_session=True)
        deadline = time.monotonic() + STARTUP_TIMEOUT
        while True:
            if self.proc.poll() is not None:
                self.__exit__()
                raise RuntimeError(f"jupyter lab exited with {self.proc.returncode}:\n{self.log()}")
            try:
                with urllib.request.urlopen(f"{self.url}/api/status?token={self.token}",
                                            timeout=5):
                    break
            except (urllib.error.URLError, ConnectionError, TimeoutError):
                pass
            if time.monotonic() > deadline:
                self.__exit__()
                raise RuntimeError(f"jupyter lab did not answer within {STARTUP_TIMEOUT:.0f} s")
            time.sleep(0.1)
        return self

    def log(self) -> str:
        return self.log_path.read_text(errors="replace") if self.log_path.exists() else ""

    def request(self, path: str, method: str = "GET", body: dict | None = None):
        data = json.dumps(body).encode() if body is not None else None
        req = urllib.request.Request(f"{self.url}{path}", data=data, method=method,
                                     headers={"Authorization": f"token {self.token}",
                                              "Content-Type": "application/json"})
        with urllib.request.urlopen(req, timeout=10) as resp:
            raw = resp.read()
            return json.loads(raw) if raw else None

    def __exit__(self, *exc):
        if self.proc is None:
            return
        with contextlib.suppress(Exception):
            self.request("/api/shutdown", method="POST", body={})
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            for sig in (signal.SIGTERM, signal.SIGKILL):
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(self.proc.pid, sig)
                try:
                    self.proc.wait(timeout=5)
                    break
                except subprocess.TimeoutExpired:
                    continue
        self._log.close()
        self.proc = None

    def lab_url(self, path: str) -> str:
        return f"{self.url}/lab/tree/{path}?token={self.token}"


# --- driving a notebook -------------------------------------------------------------------

#: Page script: arms ``root.__p``, a promise of the performance.now() of the second frame
#: after the picture of ``root`` changed and was decoded; ``root.__t`` is set to the time of
#: the next Enter key (``key``) or to now (no key).
_ARM = """([root, key]) => {
  const img = root.querySelector('img.lg-avc-picture'); const before = img.src;
  root.__t = key ? null : performance.now();
  if (key) root.addEventListener('keydown', (e) => { if (e.key === key) root.__t = performance.now(); },
                                 {capture: true, once: true});
  root.__p = new Promise((resolve, reject) => {
    const obs = new MutationObserver(() => { if (img.src !== before) { obs.disconnect();
      img.decode().then(() => requestAnimationFrame(() => requestAnimationFrame(() =>
        resolve(performance.now())))); } });
    obs.observe(img, {attributes: true, attributeFilter: ['src']});
    setTimeout(() => { obs.disconnect(); reject(new Error('the picture did not change')); }, 20000);
  });
}"""

_LATENCY = "async ([root]) => (await root.__p) - root.__t"


def open_notebook(page, lab: LabServer, path: str) -> None:
    """Open ``path`` (relative to the server's root) and wait until all its cells are shown."""
    cells = len(json.loads((lab.root_dir / path).read_text(encoding="utf-8"))["cells"])
    page.goto(lab.lab_url(path))
    page.wait_for_function(
        "(n) => { const p = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden)');"
        " return p && p.querySelectorAll('.jp-Notebook > .jp-WindowedPanel-outer .jp-Cell,"
        " .jp-Notebook .jp-Cell').length >= n; }", arg=cells, timeout=STARTUP_TIMEOUT * 1000)


def wait_kernel_idle(page, timeout: float = STARTUP_TIMEOUT) -> None:
    page.wait_for_selector(".jp-NotebookPanel:not(.lm-mod-hidden) "
                           ".jp-Notebook-ExecutionIndicator[data-status='idle']",
                           timeout=timeout * 1000)


_PROMPTS = ("Array.from(document.querySelectorAll('.jp-NotebookPanel:not(.lm-mod-hidden) "
            ".jp-CodeCell .jp-InputPrompt')).map(p => p.textContent)")


def run_all_cells(page, timeout: float = 300.0) -> None:
    """Run every cell of the shown notebook (Run menu) and wait until each has run."""
    wait_kernel_idle(page)
    dialog = page.locator("dialog.jp-Dialog")
    if dialog.count():
        raise RuntimeError(f"JupyterLab shows a dialog: {dialog.first.inner_text()!r}")
    before = page.evaluate(f"() => {_PROMPTS}")
    for attempt in range(3):           # a menu clicked while Lab is still busy may not open
        page.click("div.lm-MenuBar-itemLabel:text-is('Run')")
        page.click("li.lm-Menu-item[data-command='runmenu:run-all']")
        try:
            page.wait_for_function(f"(before) => {_PROMPTS}.join() !== before.join()",
                                   arg=before, timeout=10_000)
            break
        except Exception:              # playwright's TimeoutError: try the menu again
            if attempt == 2:
                raise
            page.keyboard.press("Escape")
    page.wait_for_function(f"() => {_PROMPTS}.every(t => /\\[\\d+\\]/.test(t))",
                           timeout=timeout * 1000)
    wait_kernel_idle(page)


def explorer_root(page, key: str):
    return page.locator(f".lg-avc-explorer-{key}").first


def set_slider(page, root, name: str, value) -> float:
    """Type ``value`` into the readout of slider ``name`` of ``root`` and commit it with Enter;
    return the latency (ms) from the key to the new picture on screen."""
    readout = root.locator(f".lg-avc-control-{name} .widget-readout")
    readout.scroll_into_view_if_needed()
    readout.click()
    page.keyboard.press("Control+A")
    page.keyboard.type(f"{value}")
    handle = root.element_handle()
    page.evaluate(_ARM, [handle, "Enter"])
    page.keyboard.press("Enter")
    return page.evaluate(_LATENCY, [handle])


def select_option(page, root, name: str, label: str) -> float:
    """Choose the option labelled ``label`` in drop-down ``name``; return the latency (ms) to
    the new picture."""
    handle = root.element_handle()
    page.evaluate(_ARM, [handle, None])
    root.locator(f".lg-avc-control-{name} select").select_option(label=label)
    return page.evaluate(_LATENCY, [handle])


def picture(root):
    """Screenshot of an explorer's picture as an RGB array."""
    import io

    import numpy as np
    from PIL import Image

    png = root.locator("img.lg-avc-picture").screenshot()
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.int16)


# --- the benchmark ------------------------------------------------------------------------

#: (explorer, slider, values) typed in turn by the browser benchmark.
BROWSER_STEPS = (
    ("avc", "k2", (300, 400, 500, 350, 266.16)),
    ("avc", "c", (1, 6, 12, 3.26)),
    ("avc", "M1", (12, 15, 10)),
    ("cancellation", "phase_error", (20, -30, 45, 10)),
    ("cancellation", "amplitude_error", (0.2, -0.3, 0.1)),
    ("cancellation", "cycle_time", (0.18, 0.3, 0.22)),
    ("quarter_car", "q1", (1e8, 1e7, 1e9)),
    ("quarter_car", "mu", (60, 30, 40)),
    ("design", "tuning", (0.9, 1.1, 1.0)),
    ("design", "mount_damping", (0.0, 0.2, 0.05)),
)


def kernel_benchmark(repeats: int = 3) -> dict[str, list[float]]:
    """Kernel-side seconds per update, per explorer (the steps of :data:`BROWSER_STEPS`)."""
    from notebook_explorers import load_explorers

    from lg_avc.presentation import explorers as ex

    out = {}
    for key, spec in load_explorers().items():
        explorer = ex.Explorer(spec)
        times = []
        for _ in range(repeats):
            for k, name, values in BROWSER_STEPS:
                if k != key:
                    continue
                for v in values:
                    explorer.update(**{name: v})
                    times.append((explorer.timing["total"], explorer.timing["cpu"]))
        out[key] = times
    return out


def browser_benchmark(samples_per_step: int = 1) -> dict[str, list[float]]:
    """Browser-side ms per update, per explorer, in JupyterLab in Chromium."""
    from playwright.sync_api import sync_playwright

    binary, why = chromium_binary()
    if binary is None:
        raise RuntimeError(why)
    out: dict[str, list[float]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        with LabServer(scratch_tree(Path(tmp)), Path(tmp)) as lab, sync_playwright() as pw:
            browser = launch_chromium(pw, binary)
            page = browser.new_page(viewport={"width": 1280, "height": 800})
            open_notebook(page, lab, "notebooks/09_explore.ipynb")
            run_all_cells(page)
            for _ in range(samples_per_step):
                for key, name, values in BROWSER_STEPS:
                    root = explorer_root(page, key)
                    for v in values:
                        out.setdefault(key, []).append(set_slider(page, root, name, v))
            browser.close()
    return out


def _summary(label: str, values: list[float], scale: float, unit: str) -> str:
    v = [x * scale for x in values]
    return (f"{label:<28} median {statistics.median(v):7.1f} {unit}  "
            f"range {min(v):6.1f}-{max(v):6.1f} {unit}  ({len(v)} samples)")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--kernel", action="store_true", help="kernel side only")
    args = parser.parse_args(argv)
    kernel = kernel_benchmark()
    print("kernel side (compute + draw + encode, per update): wall clock, then processor time")
    for key, times in {**kernel, "all": sum(kernel.values(), [])}.items():
        print(_summary(f"  {key} (wall)", [t for t, _ in times], 1e3, "ms"))
        print(_summary(f"  {key} (cpu)", [c for _, c in times], 1e3, "ms"))
    if args.kernel:
        return 0
    browser = browser_benchmark()
    print("browser side (Enter in a slider readout -> new picture painted)")
    for key, times in browser.items():
        print(_summary(f"  {key}", times, 1.0, "ms"))
    print(_summary("  all", sum(browser.values(), []), 1.0, "ms"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
