"""Helpers for the real-browser JupyterLab test (tests/test_browser_lab.py).

* :class:`LabServer` starts JupyterLab on 127.0.0.1 at a free port with a random token,
  no browser, its root in a temporary folder and every Jupyter config/runtime/settings
  path redirected there (nothing in the user's ``~/.jupyter`` is read or written), waits
  until the REST API answers, and stops it (and its kernels) cleanly.
* :func:`launch_chromium` starts Debian's headless Chromium (``/usr/bin/chromium``)
  through Playwright. Playwright's own browser download is never used.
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
from pathlib import Path

from book_helpers import CHROMIUM, CHROMIUM_ARGS  # one Chromium for every browser test

# JupyterLab settings that keep the page quiet and offline: no news or update checks.
_OVERRIDES = {
    "@jupyterlab/apputils-extension:notification": {"fetchNews": "false", "checkForUpdates": False},
    "@jupyterlab/extensionmanager-extension:plugin": {"enabled": False},
}


def free_port():
    """A TCP port on 127.0.0.1 that is free right now."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class LabServer:
    """A JupyterLab server for one test session.

    Parameters
    ----------
    root : Path -- the server's root directory (notebooks are opened relative to it)
    workdir : Path -- folder for config, runtime, settings and the server log
    """

    def __init__(self, root, workdir):
        self.root, self.workdir = Path(root), Path(workdir)
        self.port = free_port()
        self.token = secrets.token_hex(16)
        self.proc = None
        self.log_path = self.workdir / "jupyterlab.log"

    @property
    def url(self):
        return f"http://127.0.0.1:{self.port}"

    def lab_url(self, path):
        """URL that opens ``path`` (relative to the root) in JupyterLab, token included."""
        return f"{self.url}/lab/tree/{path}?token={self.token}"

    def start(self, timeout=120.0):
        cfg = self.workdir / "config"
        settings = self.workdir / "settings"
        app_settings = self.workdir / "app-settings"
        for d in (cfg, settings, app_settings, self.workdir / "runtime", self.workdir / "ws"):
            d.mkdir(parents=True, exist_ok=True)
        (app_settings / "overrides.json").write_text(json.dumps(_OVERRIDES))
        env = dict(os.environ)
        env.update(
            JUPYTER_CONFIG_DIR=str(cfg),
            JUPYTER_RUNTIME_DIR=str(self.workdir / "runtime"),
            JUPYTERLAB_SETTINGS_DIR=str(settings),
            JUPYTERLAB_WORKSPACES_DIR=str(self.workdir / "ws"),
            JUPYTER_PLATFORM_DIRS="1",
            PYTHONUNBUFFERED="1",
        )
        env.pop("JUPYTER_TOKEN", None)
        env.pop("MPLBACKEND", None)  # the kernel picks its inline backend itself
        cmd = [
            sys.executable,
            "-m",
            "jupyterlab",
            "--no-browser",
            "--ServerApp.ip=127.0.0.1",
            f"--ServerApp.port={self.port}",
            "--ServerApp.port_retries=0",
            f"--IdentityProvider.token={self.token}",
            f"--ServerApp.root_dir={self.root}",
            "--ServerApp.open_browser=False",
            f"--LabServerApp.app_settings_dir={app_settings}",
            f"--LabApp.user_settings_dir={settings}",
            f"--LabApp.workspaces_dir={self.workdir / 'ws'}",
            "--LabApp.expose_app_in_browser=True",
            "--LabApp.news_url=",
            "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
            "--LabApp.extension_manager=readonly",
        ]
        if hasattr(os, "geteuid") and os.geteuid() == 0:
            cmd.append("--allow-root")  # containers often run as root
        self._log = open(self.log_path, "wb")
        self.proc = subprocess.Popen(
            cmd,
            cwd=self.root,
            env=env,
            stdout=self._log,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        deadline = time.monotonic() + timeout
        status = f"{self.url}/api/status?token={self.token}"
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"JupyterLab exited with {self.proc.returncode}:\n{self.log()}")
            try:
                with urllib.request.urlopen(status, timeout=2) as r:
                    if r.status == 200:
                        return self
            except (urllib.error.URLError, ConnectionError, OSError):
                pass
            time.sleep(0.5)
        self.stop()
        raise RuntimeError(f"JupyterLab did not answer within {timeout:.0f} s:\n{self.log()}")

    def api(self, path, method="GET"):
        req = urllib.request.Request(f"{self.url}{path}?token={self.token}", method=method)
        with urllib.request.urlopen(req, timeout=10) as r:
            body = r.read()
        return json.loads(body) if body else None

    def log(self):
        try:
            return self.log_path.read_text(errors="replace")[-4000:]
        except OSError:
            return ""

    def stop(self, timeout=20.0):
        """Shut the server down: REST shutdown (stops kernels), then SIGTERM, then SIGKILL."""
        if self.proc is None or self.proc.poll() is not None:
            return
        try:
            self.api("/api/shutdown", method="POST")
            self.proc.wait(timeout=timeout)
        except Exception:
            pass
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGTERM)
            try:
                self.proc.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(timeout=timeout)
        self._log.close()


def launch_chromium(playwright):
    """Debian's Chromium, headless, via Playwright (never ``playwright install``)."""
    if not CHROMIUM.exists():
        raise RuntimeError(f"{CHROMIUM} is missing: run `make browser-deps`")
    return playwright.chromium.launch(
        executable_path=str(CHROMIUM), args=CHROMIUM_ARGS, headless=True
    )
