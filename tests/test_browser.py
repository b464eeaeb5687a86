"""The workbook in a real browser: Debian's Chromium, driven by Playwright.

One JupyterLab (127.0.0.1, a token, throwaway config and settings, the
workbook's server configuration of ``jupyter/``) serves a scratch copy of the
working tree (``notebooks/`` copied, everything else linked: the server rewrites
saved files in place, and tests beside this one read the notebooks). The tests run ``notebooks/09_explore.ipynb`` at 1280x800 with the file browser
open, move sliders and selectors of every explorer and check, on screenshots of
the picture, that each panel changes, that an invalid value replaces the figure
by the message, that a zero force says why its response is zero, that no
readout is clipped and that the picture never collapses; they open every
notebook and check that none is marked modified and that saving them writes back
the committed bytes (and that the project's ``git status`` does not change); and they open the HTML reports from disk with the network off
and check the math, the titles and the links. The measured latencies are
reported as a warning (visible in the summary of a parallel run).

Skips, saying why, only where Chromium or Playwright cannot be had.
"""

from __future__ import annotations

import re
import subprocess
import sys
import tempfile
import time
import warnings
from pathlib import Path

import nbformat
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import bench_explorer as bench  # noqa: E402  (tools/ is not a package)
from html_export import notebook_title  # noqa: E402
from helpers import same_python_as_the_notebooks  # noqa: E402
from notebook_explorers import load_explorers  # noqa: E402

from lg_avc.presentation import explorers as ex  # noqa: E402

playwright_api = pytest.importorskip("playwright.sync_api",
                                     reason="Playwright for Python is not installed")
BINARY, WHY = bench.chromium_binary()
pytestmark = pytest.mark.skipif(BINARY is None, reason=f"no Chromium: {WHY}")

NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
EXPLORE = "notebooks/09_explore.ipynb"
EXPLORERS = load_explorers()


class BrowserLatency(UserWarning):
    """Latencies measured in the browser (reported, not asserted beyond a sanity bound)."""


def git_status() -> str:
    return subprocess.run(["git", "status", "--porcelain", "--untracked-files=all"], cwd=ROOT,
                          capture_output=True, text=True, check=True).stdout


@pytest.fixture(scope="module")
def tree(tmp_path_factory):
    """The scratch copy of the project the Lab session works on (notebooks copied)."""
    return bench.scratch_tree(tmp_path_factory.mktemp("lab"))


@pytest.fixture(scope="module")
def reports(tree):
    """HTML reports of the committed notebooks, exported in the background while the Lab
    tests run, into the scratch tree (beside links to everything the reports point at)."""
    proc = subprocess.Popen([sys.executable, str(ROOT / "tools" / "html_export.py"),
                             str(tree / "reports"), *map(str, NOTEBOOKS)],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)

    def wait() -> Path:
        out, _ = proc.communicate(timeout=120)
        assert proc.returncode == 0, out
        return tree / "reports"

    yield wait
    if proc.poll() is None:
        proc.kill()
        proc.wait()


@pytest.fixture(scope="module")
def session(tree, reports):
    """Lab on the scratch tree, Chromium, one page; the committed notebooks' bytes and the
    project's ``git status`` to compare with."""
    before = {tree / "notebooks" / p.name: p.read_bytes() for p in NOTEBOOKS}
    status = git_status()
    with tempfile.TemporaryDirectory() as tmp, bench.LabServer(tree, Path(tmp)) as lab, \
            playwright_api.sync_playwright() as pw:
        browser = bench.launch_chromium(pw, BINARY)
        page = browser.new_page(viewport={"width": 1280, "height": 800})
        try:
            yield lab, browser, page, before, status
        finally:
            browser.close()


def changed_notebooks(before: dict, settle: float = 10.0) -> list[str]:
    """Notebooks whose bytes differ from ``before``, after letting pending saves finish."""
    deadline = time.monotonic() + settle
    while True:
        changed = [p.name for p, data in before.items() if p.read_bytes() != data]
        if not changed or time.monotonic() > deadline:
            return changed
        time.sleep(0.25)


def panel_change(a: np.ndarray, b: np.ndarray, boxes: dict) -> dict[str, float]:
    """Fraction of pixels that changed in each panel box (fractions of the picture)."""
    h, w = a.shape[:2]
    out = {}
    for name, (x0, y0, x1, y1) in boxes.items():
        sl = (slice(int(y0 * h), int(y1 * h)), slice(int(x0 * w), int(x1 * w)))
        out[name] = float(np.mean(np.any(np.abs(a[sl] - b[sl]) > 24, axis=-1)))
    return out


def ink(a: np.ndarray, boxes: dict) -> dict[str, float]:
    """Fraction of non-white pixels in each panel box."""
    h, w = a.shape[:2]
    return {name: float(np.mean(np.any(a[int(y0 * h):int(y1 * h), int(x0 * w):int(x1 * w)] < 200,
                                       axis=-1)))
            for name, (x0, y0, x1, y1) in boxes.items()}


#: explorer -> (slider and value that moves every panel, selector and option label,
#:              invalid slider value, zero-force slider, value and what the note says, or None)
SCENARIOS = {
    "avc": (("k2", 420), ("case", "5BM (Table 4.1)"), ("M2", 0), ("F2", 0, "F2 = 0 N")),
    "cancellation": (("phase_error", -40), ("strategy", "(b) thesis: F1 = F2 (anti-phase on the LM)"),
                     ("cycle_time", 0), ("amplitude_error", -1, "counter-force is zero")),
    "quarter_car": (("mu", 60), ("model", "[44] smart suspension"), ("ms", 0), None),
    "design": (("tuning", 0.9), ("case", "5BM (Table 4.1)"), ("mount_frequency", 0),
               ("drift", 0, "drift is zero")),
}


def status_text(root, ready, timeout: float = 5.0) -> str:
    """The status line once ``ready(text)`` holds (or at the timeout): the picture and the
    line are two widget messages, and the line may arrive a frame after the picture."""
    end = time.monotonic() + timeout
    while True:
        text = root.locator(".lg-avc-status-line").inner_text()
        if ready(text) or time.monotonic() > end:
            return text
        time.sleep(0.02)


@same_python_as_the_notebooks
def test_explorers_in_jupyterlab(session):
    lab, _, page, before, status = session
    bench.open_notebook(page, lab, EXPLORE)
    bench.wait_kernel_idle(page)
    time.sleep(0.5)        # the notebook takes its kernel's language info
    assert page.locator(".lm-TabBar-tab.jp-mod-dirty").count() == 0, \
        "opening the notebook marked it modified"
    assert page.locator(".jp-FileBrowser").first.is_visible(), "the file browser is not open"
    bench.run_all_cells(page)
    assert page.locator(".lg-avc-explorer").count() == len(EXPLORERS)
    latencies = []
    for key, spec in EXPLORERS.items():
        root = bench.explorer_root(page, key)
        root.scroll_into_view_if_needed()
        boxes = ex.Explorer(spec).renderer.panel_boxes()
        boxes = {k: v for k, v in boxes.items() if k != "phase"}   # a twin of "bode"
        page.evaluate("""(root) => { const img = root.querySelector('img.lg-avc-picture');
            root.__minh = img.getBoundingClientRect().height;
            new ResizeObserver(() => { root.__minh = Math.min(root.__minh,
                img.getBoundingClientRect().height); }).observe(img); }""", root.element_handle())
        # layout: the controls keep their width, no readout is clipped
        controls = root.locator(".widget-vbox").first.bounding_box()
        assert controls["width"] >= 299, f"{key}: controls squeezed to {controls['width']} px"
        clipped = page.evaluate("""(root) => Array.from(root.querySelectorAll('.widget-readout'))
            .filter(r => r.offsetParent !== null && r.scrollWidth > r.clientWidth + 1)
            .map(r => r.textContent)""", root.element_handle())
        assert not clipped, f"{key}: clipped readouts {clipped}"
        start = bench.picture(root)
        assert min(ink(start, boxes).values()) > 0.02, f"{key}: the default figure is missing"
        (name, value), (choice, label), (bad, bad_value), zero = SCENARIOS[key]
        latencies.append(bench.set_slider(page, root, name, value))
        moved = bench.picture(root)
        change = panel_change(start, moved, boxes)
        assert min(change.values()) > 0.0005, f"{key}: {name} = {value} left a panel still: {change}"
        latencies.append(bench.select_option(page, root, choice, label))
        chosen = bench.picture(root)
        change = panel_change(moved, chosen, boxes)
        assert min(change.values()) > 0.0005, f"{key}: {choice} left a panel still: {change}"
        # an invalid value: the message replaces the figure, nothing stale stays
        latencies.append(bench.set_slider(page, root, bad, bad_value))
        status_line = status_text(root, lambda t: "must be" in t)
        assert "must be" in status_line and bad.split("_")[0] in status_line, status_line
        invalid = bench.picture(root)
        assert max(ink(invalid, boxes).values()) < 0.02, f"{key}: a stale figure stays on screen"
        shown = page.evaluate("""(root) => { const s = root.querySelector('.lg-avc-status');
            return s.scrollWidth <= s.clientWidth + 1 && s.scrollHeight <= s.clientHeight + 1 }""",
                              root.element_handle())
        assert shown, f"{key}: the message is cut off"
        default = spec.defaults[bad]
        latencies.append(bench.set_slider(page, root, bad, default))
        assert status_text(root, lambda t: "must be" not in t).strip() == "" or zero is None
        if zero is not None:
            latencies.append(bench.set_slider(page, root, zero[0], zero[1]))
            note = status_text(root, lambda t: "zero" in t)
            assert "zero" in note and zero[2] in note, note
        minh = page.evaluate("(root) => root.__minh", root.element_handle())
        height = root.locator("img.lg-avc-picture").bounding_box()["height"]
        assert minh > 0.9 * height, f"{key}: the picture collapsed to {minh} px"
    # running and saving without edits writes back the committed notebook
    page.keyboard.press("Control+s")
    page.wait_for_function("() => !document.querySelector('.lm-TabBar-tab.jp-mod-dirty')",
                           timeout=20_000)
    assert not changed_notebooks(before), "saving the run notebook changed it"
    assert git_status() == status
    median = float(np.median(latencies))
    warnings.warn(BrowserLatency(f"explorer updates in Chromium: median {median:.0f} ms, range "
                                 f"{min(latencies):.0f}-{max(latencies):.0f} ms over "
                                 f"{len(latencies)} changes"))
    assert median < 1000, latencies


@same_python_as_the_notebooks
def test_opening_every_notebook_changes_nothing(session):
    lab, _, page, before, status = session
    if not page.url.startswith(lab.url):
        bench.open_notebook(page, lab, EXPLORE)
    listing = page.locator(".jp-DirListing-item")
    for nb in NOTEBOOKS:                 # open them all at once; their kernels start together
        listing.filter(has_text=nb.name).first.dblclick()
    deadline = time.monotonic() + 60
    while True:
        tabs = page.eval_on_selector_all(".lm-TabBar-tab .lm-TabBar-tabLabel",
                                         "t => t.map(e => e.textContent)")
        sessions = lab.request("/api/sessions")
        states = [s["kernel"]["execution_state"] for s in sessions]
        if set(tabs) >= {nb.name for nb in NOTEBOOKS} and len(sessions) >= len(NOTEBOOKS) \
                and all(s == "idle" for s in states):
            break
        assert time.monotonic() < deadline, f"notebooks or kernels did not open: {tabs} {states}"
        time.sleep(0.2)
    time.sleep(0.5)        # the notebooks take their kernels' language info
    dirty = page.eval_on_selector_all(".lm-TabBar-tab.jp-mod-dirty .lm-TabBar-tabLabel",
                                      "t => t.map(e => e.textContent)")
    assert not dirty, f"opening marked these notebooks modified: {dirty}"
    page.click("div.lm-MenuBar-itemLabel:text-is('File')")
    page.click("li.lm-Menu-item[data-command='docmanager:save-all']")
    page.wait_for_function("() => !document.querySelector('.lm-TabBar-tab.jp-mod-dirty')",
                           timeout=20_000)
    changed = changed_notebooks(before)
    assert not changed, f"opening and saving changed {changed}"
    assert git_status() == status


def test_html_reports_work_offline(session, reports):
    _, browser, _, _, _ = session
    folder = reports()
    for path in NOTEBOOKS:                   # every report: title, links, no network script
        html = (folder / f"{path.stem}.html").read_text(encoding="utf-8")
        title = notebook_title(nbformat.read(path, as_version=4), path.stem)
        assert re.search(r"<title>(.*?)</title>", html).group(1) == \
            title.replace("&", "&amp;"), path.name
        for href in re.findall(r'<a[^>]* href="([^"]+)"', html):
            if re.match(r"^(https?:|mailto:|#)", href):
                continue
            assert not href.split("#")[0].endswith(".ipynb"), f"{path.name}: link to {href}"
            assert (folder / href.split("#")[0]).resolve().exists(), f"{path.name}: {href}"
        scripts = re.findall(r'<script[^>]* src="([^"]+)"', html)
        assert all(not re.match(r"^(https?:)?//", src) for src in scripts), scripts
    context = browser.new_context(offline=True, viewport={"width": 1280, "height": 800})
    requested = []
    context.on("request", lambda r: requested.append(r.url))
    page = context.new_page()
    page.goto((folder / "00_index.html").as_uri())
    page.locator("a[href='04_modeling_and_simulation.html']").first.click()
    page.wait_for_load_state()
    assert page.url.endswith("/reports/04_modeling_and_simulation.html")
    assert page.title() == notebook_title(nbformat.read(NOTEBOOKS[2], as_version=4), "")
    page.goto((folder / "09_explore.html").as_uri())
    page.wait_for_function("() => window.MathJax && MathJax.Hub && MathJax.Hub.queue.pending === 0"
                           " && document.querySelectorAll('.MathJax').length > 0",
                           timeout=20_000)
    sizes = page.eval_on_selector_all(".MathJax", "m => m.map(e => e.getBoundingClientRect().width)")
    assert sizes and min(sizes) > 0, "math not rendered"
    assert page.locator(".MathJax .merror, .MathJax_Error").count() == 0
    assert "$" not in page.inner_text(".jp-RenderedMarkdown >> nth=0"), "raw TeX left"
    text = page.inner_text("body")
    assert "need a running kernel" in text and "HBox(" not in text
    loaded = page.eval_on_selector_all("img[src*='ext9_0']", "i => i.filter(e => e.complete && "
                                       "e.naturalWidth > 0).length")
    assert loaded == len(EXPLORERS), "the explorers' static figures do not show"
    external = [u for u in requested if not u.startswith(("file:", "data:", "blob:", "about:"))]
    assert not external, f"the reports asked the network for {external[:3]}"
    context.close()
