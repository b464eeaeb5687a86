"""A real JupyterLab check: the server of this environment serves the workbook.

Starts ``jupyter lab`` headless on 127.0.0.1, a free port and a random token,
checks over HTTP that the Lab page loads and that ``/api/contents/notebooks``
lists every notebook, starts a kernel through the REST API, confirms it is
alive by running code in it over the kernel's websocket channel, and shuts
everything down. The server is stopped in a
``finally`` block (process group killed if it does not exit), so a failing
check leaves nothing running.
"""

from __future__ import annotations

import json
import os
import secrets
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
import uuid
from pathlib import Path

import pytest
import websocket  # websocket-client, pinned in requirements.txt

ROOT = Path(__file__).resolve().parents[1]
STARTUP_TIMEOUT = 60.0  # s; a cold start on a loaded 2-core machine


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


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
    port, token = _free_port(), secrets.token_hex(16)
    env = dict(os.environ,
               JUPYTER_RUNTIME_DIR=str(tmp_path / "runtime"),
               JUPYTER_CONFIG_DIR=str(tmp_path / "config"),
               JUPYTERLAB_SETTINGS_DIR=str(tmp_path / "settings"),
               JUPYTERLAB_WORKSPACES_DIR=str(tmp_path / "workspaces"))
    cmd = [sys.executable, "-m", "jupyterlab", "--no-browser",
           "--ServerApp.ip=127.0.0.1", f"--ServerApp.port={port}", "--ServerApp.port_retries=0",
           f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={ROOT}",
           "--LabApp.news_url=", "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
           "--LabApp.extension_manager=readonly"]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        cmd.append("--allow-root")  # CI containers run as root
    log = open(tmp_path / "lab.log", "wb")
    proc = subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=log, stderr=subprocess.STDOUT,
                            start_new_session=True)
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + STARTUP_TIMEOUT
        while True:
            if proc.poll() is not None:
                pytest.fail(f"jupyter lab exited with {proc.returncode}:\n"
                            f"{(tmp_path / 'lab.log').read_text(errors='replace')}")
            try:
                if _request(f"{base}/api/status", token)[0] == 200:
                    break
            except (urllib.error.URLError, ConnectionError, TimeoutError):
                pass
            if time.monotonic() > deadline:
                pytest.fail("jupyter lab did not answer within "
                            f"{STARTUP_TIMEOUT:.0f} s:\n{(tmp_path / 'lab.log').read_text(errors='replace')}")
            time.sleep(0.2)
        yield base, token
    finally:
        try:
            _request(f"{base}/api/shutdown", token, method="POST", body={})
        except Exception:  # noqa: BLE001 - the server may already be gone
            pass
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGTERM)
            try:
                proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
        log.close()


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
