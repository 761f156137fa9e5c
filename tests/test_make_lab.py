"""`make lab` (one of the README's two commands) really starts JupyterLab on notebooks/.

Runs the exact command the Makefile would run (``make -n lab``), on a free loopback port
with no browser, waits for the server's "is running at" line and stops it.
"""

import os
import shlex
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
pytestmark = pytest.mark.slow  # starts a JupyterLab server (several seconds)


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_make_lab_starts_jupyterlab_on_notebooks(tmp_path):
    dry = (
        subprocess.run(
            ["make", "-s", "-n", "lab"], cwd=ROOT, capture_output=True, text=True, check=True
        )
        .stdout.strip()
        .splitlines()
    )
    cmd = shlex.split(dry[-1])
    assert cmd[0].endswith("jupyter") and cmd[1] == "lab" and "--notebook-dir=notebooks" in cmd
    # the venv the suite runs in is the one `make lab` uses
    cmd[0] = str(Path(sys.executable).with_name("jupyter"))
    cmd += [
        "--no-browser",
        "--ip=127.0.0.1",
        f"--port={_free_port()}",
        "--ServerApp.token=test",
        f"--ServerApp.runtime_dir={tmp_path}",
    ]
    env = dict(
        os.environ,
        JUPYTER_CONFIG_DIR=str(tmp_path / "cfg"),
        JUPYTERLAB_SETTINGS_DIR=str(tmp_path / "settings"),
        JUPYTERLAB_WORKSPACES_DIR=str(tmp_path / "ws"),
    )
    proc = subprocess.Popen(
        cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True
    )
    lines = []
    try:
        deadline = time.monotonic() + 300  # generous: the machine may be busy
        while time.monotonic() < deadline:
            line = proc.stdout.readline()
            if not line and proc.poll() is not None:
                break
            lines.append(line)
            if "is running at" in line:
                break
        log = "".join(lines)
        assert "is running at" in log, log
        assert f"Serving notebooks from local directory: {ROOT / 'notebooks'}" in log, log
    finally:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
