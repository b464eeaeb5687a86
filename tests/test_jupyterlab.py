"""A real JupyterLab check: the server of this environment serves the workbook, with
the workbook's configuration.

Starts ``jupyter lab`` headless on 127.0.0.1, a free port and a random token
(:class:`LabServer` of ``tools/bench_explorer.py``, the one the browser tests
use), checks over HTTP that the Lab page loads and that
``/api/contents/notebooks`` lists every notebook, starts a kernel through the
REST API, confirms it is alive by running code in it over the kernel's
websocket channel, and shuts everything down. Without a server: ``make lab``
passes the same flags, the server's pre-save hook normalises notebooks as the
report builder does, the settings turn the news and update check off, and every
committed notebook carries the metadata JupyterLab writes for the project's
kernel.
"""

from __future__ import annotations

import json
import sys
import time
import urllib.error
import urllib.request
import uuid
from pathlib import Path

import nbformat
import pytest
import websocket  # websocket-client, pinned in requirements.txt

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import bench_explorer as bench  # noqa: E402  (tools/ is not a package)
import build_reports  # noqa: E402
from helpers import same_python_as_the_notebooks  # noqa: E402

STARTUP_TIMEOUT = bench.STARTUP_TIMEOUT


def _request(url: str, token: str, method: str = "GET", body: dict | None = None):
    data = json.dumps(body).encode() if body is not None else None
    req = urllib.request.Request(url, data=data, method=method,
                                 headers={"Authorization": f"token {token}",
                                          "Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=10) as resp:
        raw = resp.read()
        return resp.status, raw


def _json(url: str, token: str, method: str = "GET", body: dict | None = None):
    status, raw = _request(url, token, method, body)
    return status, (json.loads(raw) if raw else None)


@pytest.fixture
def lab_server(tmp_path):
    with bench.LabServer(ROOT, tmp_path) as lab:
        yield lab.url, lab.token


def test_jupyterlab_serves_the_workbook(lab_server):
    base, token = lab_server
    status, page = _request(f"{base}/lab", token)
    assert status == 200 and b"JupyterLab" in page

    status, listing = _json(f"{base}/api/contents/notebooks", token)
    served = {item["name"] for item in listing["content"] if item["type"] == "notebook"}
    on_disk = {p.name for p in (ROOT / "notebooks").glob("*.ipynb")}
    assert status == 200 and on_disk and served == on_disk

    status, kernel = _json(f"{base}/api/kernels", token, method="POST", body={"name": "python3"})
    assert status == 201 and kernel["name"] == "python3"
    try:
        assert _run_in_kernel(base, token, kernel["id"], "print(6 * 7)") == "42\n"
        status, info = _json(f"{base}/api/kernels/{kernel['id']}", token)
        assert status == 200 and info["execution_state"] in ("idle", "busy")
    finally:
        status, _ = _request(f"{base}/api/kernels/{kernel['id']}", token, method="DELETE")
    assert status == 204
    status, kernels = _json(f"{base}/api/kernels", token)
    assert kernels == []


def _run_in_kernel(base: str, token: str, kernel_id: str, code: str) -> str:
    """Execute ``code`` through the kernel's websocket; return what it printed."""
    url = base.replace("http", "ws", 1) + f"/api/kernels/{kernel_id}/channels?token={token}"
    ws = websocket.create_connection(url, timeout=STARTUP_TIMEOUT)
    try:
        msg_id = uuid.uuid4().hex
        ws.send(json.dumps({
            "header": {"msg_id": msg_id, "msg_type": "execute_request", "username": "test",
                       "session": uuid.uuid4().hex, "version": "5.3"},
            "parent_header": {}, "metadata": {}, "channel": "shell", "buffers": [],
            "content": {"code": code, "silent": False, "store_history": False,
                        "user_expressions": {}, "allow_stdin": False, "stop_on_error": True},
        }))
        printed, replied = "", False
        deadline = time.monotonic() + STARTUP_TIMEOUT
        while not replied or not printed:
            assert time.monotonic() < deadline, "the kernel did not answer"
            msg = json.loads(ws.recv())
            if msg.get("parent_header", {}).get("msg_id") != msg_id:
                continue
            if msg["msg_type"] == "stream":
                printed += msg["content"]["text"]
            elif msg["msg_type"] == "execute_reply":
                assert msg["content"]["status"] == "ok", msg["content"]
                replied = True
            elif msg["msg_type"] == "error":
                pytest.fail(f"the kernel raised {msg['content']['ename']}")
        return printed
    finally:
        ws.close()


def test_make_lab_passes_the_server_flags_and_the_configuration():
    text = (ROOT / "Makefile").read_text(encoding="utf-8")
    target = text[text.index("\nlab:"):text.index("\nclean:")]
    flags = text[text.index("LAB_FLAGS :="):text.index("\nlab:")]
    for flag in bench.LAB_FLAGS:
        assert flag in flags, flag
    assert "$(LAB_FLAGS)" in target and 'JUPYTER_CONFIG_PATH="$(CURDIR)/jupyter' in target
    assert "$(ALLOW_ROOT)" in target and "ALLOW_ROOT := $(if $(filter 0,$(shell id -u)),--allow-root)" in text


def _server_config():
    path = ROOT / "jupyter" / "jupyter_server_config.py"
    namespace = {"get_config": lambda: _Config(), "__file__": str(path)}
    exec(compile(path.read_text(), str(path), "exec"), namespace)
    return namespace


class _Config(dict):
    def __getattr__(self, name):
        return self.setdefault(name, _Config())

    def __setattr__(self, name, value):
        self[name] = value


def test_saving_in_lab_normalises_as_the_report_builder_does():
    ns = _server_config()
    hook = ns["c"].ContentsManager.pre_save_hook
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("1", outputs=[
        nbformat.v4.new_output("display_data", data={
            "text/plain": "widget", "application/vnd.jupyter.widget-view+json": {"model_id": "x"}},
            metadata={"widgets": {}})])])
    nb.cells[0].metadata["execution"] = {"iopub.status.busy": "2026-01-01T00:00:00"}
    nb.metadata = {"kernelspec": {"name": "other"}, "widgets": {"state": {}}}
    model = {"type": "notebook", "content": json.loads(json.dumps(nb))}
    hook(model=model, path="x.ipynb", contents_manager=None)
    out = model["content"]
    assert out.metadata == build_reports.METADATA
    assert "execution" not in out.cells[0].metadata
    assert out.cells[0].outputs[0]["data"] == {"text/plain": "widget"}
    assert "widgets" not in out.cells[0].outputs[0]["metadata"]
    hook(model={"type": "file", "content": "x"}, path="x.txt", contents_manager=None)


def test_the_settings_turn_off_news_and_the_update_check():
    overrides = json.loads((ROOT / "jupyter" / "labconfig" /
                            "default_setting_overrides.json").read_text())
    notification = overrides["@jupyterlab/apputils-extension:notification"]
    assert notification == {"checkForUpdates": False, "fetchNews": "false"}


@same_python_as_the_notebooks
def test_committed_notebooks_carry_the_metadata_lab_writes():
    from ipykernel.ipkernel import IPythonKernel

    assert build_reports.METADATA["language_info"] == IPythonKernel.language_info
    for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        assert json.loads(path.read_text(encoding="utf-8"))["metadata"] == \
            build_reports.METADATA, path.name
