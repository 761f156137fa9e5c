"""A regular (non-editable) install works from any folder: the wheel carries every sub-package
and the data files, and ``load_tractor()`` / ``python -m tractorlib homework`` find them.

The test builds a wheel from a copy of the sources (``pip wheel --no-deps``, so the checkout
gets no ``build/`` folder), installs it with its dependencies into a fresh virtual environment
and runs it from a temporary folder outside the checkout. pip may download the build backend
and the dependencies from the package index (its cache makes a second run quicker).
"""

import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

pytestmark = pytest.mark.slow

#: run from the temporary folder by the installed interpreter
SCRIPT = """
import importlib.resources, pathlib, shutil
import tractorlib
from tractorlib.datafile import HOMEWORK_TRACTOR, TIRES
print(pathlib.Path(tractorlib.__file__).resolve())
print(tractorlib.load_tractor().name)
data = importlib.resources.files("tractorlib") / "data"
print(sorted(p.name for p in data.iterdir() if not p.name.startswith("__")))
for src in (HOMEWORK_TRACTOR, TIRES):  # a user's own files, by relative path
    shutil.copy(src, src.name.replace("homework_tractor", "mine"))
print(tractorlib.load_tractor("mine.toml") == tractorlib.load_tractor())
"""


def _run(cmd, cwd, env=None):
    out = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    assert out.returncode == 0, f"{cmd} failed:\n{out.stdout[-3000:]}\n{out.stderr[-3000:]}"
    return out.stdout


def test_wheel_installs_and_runs_outside_the_checkout(tmp_path):
    t0 = time.perf_counter()
    src = tmp_path / "src"
    src.mkdir()
    for name in ("pyproject.toml", "README.md", "LICENSE"):
        if (ROOT / name).exists():
            shutil.copy(ROOT / name, src / name)
    shutil.copytree(
        ROOT / "tractorlib", src / "tractorlib", ignore=shutil.ignore_patterns("__pycache__")
    )
    dist = tmp_path / "dist"
    _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", dist, src], tmp_path)
    (wheel,) = dist.glob("tractorlib-*.whl")
    t_wheel = time.perf_counter()

    venv = tmp_path / "venv"
    _run([sys.executable, "-m", "venv", venv], tmp_path)
    python = venv / ("Scripts/python.exe" if os.name == "nt" else "bin/python")
    _run([python, "-m", "pip", "install", "-q", wheel], tmp_path)
    t_install = time.perf_counter()

    work = tmp_path / "elsewhere"
    work.mkdir()
    env = {k: val for k, val in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    lines = _run([python, "-c", SCRIPT], work, env).splitlines()
    installed_at, name, data_files, same = lines[-4:]
    assert Path(installed_at).is_relative_to(venv.resolve()), installed_at
    assert name == "Homework tractor (Goering et al. 2003, ch. 14)"
    for f in ("README.md", "TIRE_DEFLECTION.md", "homework_tractor.toml", "tires.toml"):
        assert f in data_files, data_files
    assert same == "True"

    answers = json.loads(_run([python, "-m", "tractorlib", "homework", "--json"], work, env))
    assert len(answers) == 55
    assert all(a["within"] for a in answers), [a["id"] for a in answers if not a["within"]]
    t_end = time.perf_counter()
    print(
        f"wheel {t_wheel - t0:.1f} s, venv + install {t_install - t_wheel:.1f} s, "
        f"run {t_end - t_install:.1f} s, total {t_end - t0:.1f} s"
    )
