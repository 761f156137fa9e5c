"""benchmarks/compare.py: old against new, alternately, each tree's own scripts."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SCRIPT = ROOT / "benchmarks" / "compare.py"

FAKE = """import json, os, tractorlib_fake
print("noise line")
print(json.dumps({{"t_ms": tractorlib_fake.T, "nested": {{"k": 2}}, "flag": True,
                   "env": float(os.environ.get("FAKE_ENV", "0"))}}))
"""


def _tree(tmp_path, name, t_ms):
    tree = tmp_path / name
    (tree / "benchmarks").mkdir(parents=True)
    (tree / "tractorlib_fake.py").write_text(f"T = {t_ms}\n")
    (tree / "benchmarks" / "fake.py").write_text(FAKE.format())
    return tree


def _run(*args):
    return subprocess.run(
        [sys.executable, str(SCRIPT), *map(str, args)], capture_output=True, text=True
    )


def test_each_side_runs_its_own_tree(tmp_path):
    old, new = _tree(tmp_path, "old", 4.0), _tree(tmp_path, "new", 5.0)
    out = _run(old, new, "--rounds", 2, "--bench", "fake", "--env", "FAKE_ENV=7")
    assert out.returncode == 0, out.stderr
    res = json.loads(out.stdout)
    rows = {r["metric"]: r for r in res["rows"]}
    assert rows["t_ms"] == {
        "bench": "fake",
        "metric": "t_ms",
        "old": 4.0,
        "new": 5.0,
        "new/old": 1.25,
    }
    assert rows["nested.k"]["new/old"] == 1.0
    assert rows["env"]["old"] == rows["env"]["new"] == 7.0
    assert "flag" not in rows
    assert res["rounds"] == 2 and res["env"] == {"FAKE_ENV": "7"}
    assert out.stderr.count("round") == 2


def test_failing_script_is_reported(tmp_path):
    old, new = _tree(tmp_path, "old", 1.0), _tree(tmp_path, "new", 1.0)
    (new / "benchmarks" / "fake.py").write_text("raise SystemExit('boom')\n")
    out = _run(old, new, "--rounds", 1, "--bench", "fake")
    assert out.returncode != 0 and "fake.py failed" in out.stderr and "boom" in out.stderr


@pytest.mark.parametrize(
    "args, words",
    [
        (["no-such-revision-xyz", "--bench", "fake"], "neither a folder nor a git revision"),
        ([".", "--rounds", "0"], "--rounds = 0 is invalid"),
        ([".", "--env", "NOEQUALS"], "NAME=VALUE"),
    ],
)
def test_bad_arguments_are_named(args, words):
    out = _run(*args)
    assert out.returncode != 0 and words in out.stderr


def test_git_revision_worktree_is_removed(tmp_path):
    if subprocess.run(
        ["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True
    ).returncode:
        pytest.fail("the tests run in a git clone of the repository")
    before = subprocess.run(
        ["git", "-C", str(ROOT), "worktree", "list"], capture_output=True, text=True
    ).stdout
    new = _tree(tmp_path, "new", 1.0)
    out = _run("HEAD", new, "--rounds", 1, "--bench", "fake")  # HEAD has no fake.py
    assert out.returncode != 0 and "fake.py does not exist" in out.stderr
    after = subprocess.run(
        ["git", "-C", str(ROOT), "worktree", "list"], capture_output=True, text=True
    ).stdout
    assert after == before


def test_docstring_examples():
    import doctest
    import importlib.util

    spec = importlib.util.spec_from_file_location("bench_compare", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    res = doctest.testmod(mod)
    assert res.attempted >= 2 and res.failed == 0
