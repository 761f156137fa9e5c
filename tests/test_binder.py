"""The files a hub builds the class's environment from (docs/DECISIONS.md#serving-a-class).

repo2docker (what BinderHub and many JupyterHubs build images with) reads ``binder/``:
``runtime.txt`` (the Python), ``requirements.txt`` (pip installs it) and ``postBuild``
(run from the repository's root afterwards). The quick tests check that those files agree
with ``pyproject.toml``; the slow one does what repo2docker does with them, in a fresh venv
from a copy of the repository, and executes a notebook there with nbclient.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
BINDER = ROOT / "binder"
NOTEBOOK = "notebooks/14-04-static-forces.ipynb"


def _requirements() -> list[str]:
    lines = (BINDER / "requirements.txt").read_text().splitlines()
    return [line.split("#")[0].strip() for line in lines if line.split("#")[0].strip()]


def _project() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]


def test_requirements_are_the_library_and_its_notebooks_extra():
    project = _project()
    expected = project["dependencies"] + project["optional-dependencies"]["notebooks"]
    spaced = [re.sub(r"\s+", "", r) for r in expected]
    assert sorted(re.sub(r"\s+", "", r) for r in _requirements()) == sorted(spaced)


def test_runtime_is_the_python_floor_and_postbuild_installs_the_project():
    floor = re.search(r">=\s*(\d+\.\d+)", _project()["requires-python"]).group(1)
    assert (BINDER / "runtime.txt").read_text().strip() == f"python-{floor}"
    post = BINDER / "postBuild"
    assert os.access(post, os.X_OK), "postBuild must be executable"
    assert re.search(r"pip install .*--no-deps \.$", post.read_text(), re.MULTILINE)


def _copy_of_the_repository(dest: Path) -> Path:
    """The repository's files (as git lists them: a clone's content) copied to *dest*."""
    out = subprocess.run(
        ["git", "ls-files", "-co", "--exclude-standard"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split("\n")
    for rel in filter(None, out):
        src = ROOT / rel
        if src.is_file():
            (dest / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / rel)
    return dest


def _run(cmd, cwd, env, timeout=1800):
    out = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert out.returncode == 0, f"{cmd}:\n{out.stdout[-3000:]}\n{out.stderr[-3000:]}"
    return out.stdout


@pytest.mark.slow
def test_an_environment_built_from_binder_runs_a_notebook(tmp_path):
    repo = _copy_of_the_repository(tmp_path / "repo")
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    env = {
        k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "JUPYTER", "VIRTUAL"))
    }
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}"
    env["VIRTUAL_ENV"] = str(venv)
    python = str(venv / "bin" / "python")
    # what repo2docker does: pip install -r binder/requirements.txt, then binder/postBuild
    _run([python, "-m", "pip", "install", "-q", "-r", "binder/requirements.txt"], repo, env)
    _run([str(repo / "binder" / "postBuild")], repo, env)
    # tractorlib comes from the venv's site-packages, not from the copy of the sources
    where = _run(
        [python, "-c", "import tractorlib; print(tractorlib.__file__)"], tmp_path, env
    ).strip()
    assert Path(where).is_relative_to(venv), where
    script = (
        "import sys, nbformat, nbclient\n"
        "nb = nbformat.read(sys.argv[1], as_version=4)\n"
        "nbclient.NotebookClient(nb, timeout=900, kernel_name='python3',\n"
        "    resources={'metadata': {'path': 'notebooks'}}).execute()\n"
        "errors = [o for c in nb.cells if c.cell_type == 'code' for o in c.get('outputs', [])\n"
        "          if o.get('output_type') == 'error']\n"
        "print(len(nb.cells), len(errors))\n"
    )
    cells, errors = _run([python, "-c", script, NOTEBOOK], repo, env).split()
    assert int(cells) > 5 and int(errors) == 0
