"""``python -m tractorlib homework --variant SEED``: a personal problem set."""

import json
import re
import subprocess
import sys

import nbformat

import tractorlib.__main__ as cli
from tractorlib.homework import problem_set, variant
from tractorlib.homework.inputs import HomeworkInputs

#: the internal names: the inputs' fields and the given data's keys
_NAMES = set(HomeworkInputs.__dataclass_fields__) | set(problem_set(None).given)
INTERNAL = re.compile(r"\b(?:" + "|".join(sorted(_NAMES)) + r")\b|gear_14_|_14_\d")


def run(capsys, *argv):
    code = cli.main(["homework", *argv])
    out = capsys.readouterr()
    return code, out.out, out.err


def test_variant_prints_statements_without_internal_names_or_answers(capsys):
    code, out, _ = run(capsys, "--variant", "5")
    assert code == 0
    assert "**Problem 14.1 --" in out and "**Problem 14.11 --" in out
    assert not INTERNAL.search(out), INTERNAL.search(out)
    v = variant(5)
    assert f"{v.inputs.pull_kN:.0f} kN" in out
    for aid in ("14.1a.l", "14.6a.Rf", "14.9a.f1", "14.11a.us"):
        shown = re.escape(f"{v.answers[aid].computed:.4g}")
        assert not re.search(rf"(?<![\d.]){shown}(?!\d)", out), aid
    assert "add --answers" in out


def test_answers_only_with_the_flag(capsys):
    _, out, _ = run(capsys, "--variant", "5", "--problems", "14.10", "--answers")
    v = variant(5)
    assert re.search(rf"14\.10a\.Kus\s+{v.answers['14.10a.Kus'].computed:.6g}\s+rad", out)
    assert "14.9a.f1" not in out  # only the set's answers


def test_a_subset_is_self_contained_in_the_cli(capsys):
    _, out, _ = run(capsys, "--variant", "3", "--problems", "14.4-14.7")
    assert "Given from Prob. 14.1 (not in this set)" in out
    assert "B_n = (CI b d / W)" in out and "**Problem 14.3" not in out
    assert "Prob. 14.4(b): the book gives the cone index only in Prob. 14.5(b)" in out


def test_json_is_the_problem_set(capsys):
    _, out, _ = run(capsys, "--variant", "42", "--problems", "14.6", "--json")
    data = json.loads(out)
    ps = problem_set("14.6", 42)
    assert data == json.loads(json.dumps(ps.as_dict()))
    assert "answers" not in data
    _, out, _ = run(capsys, "--variant", "42", "--problems", "14.6", "--json", "--answers")
    rows = json.loads(out)["answers"]
    assert [r["id"] for r in rows] == list(ps.answer_ids)


def test_bad_problem_spec_is_one_line(capsys):
    code, out, err = run(capsys, "--variant", "1", "--problems", "14.4-14.77")
    assert code == 2 and err.startswith("error: problems = '14.4-14.77'") and not out


def test_notebook_flag_calls_the_writer(capsys, monkeypatch, tmp_path):
    calls = []
    import tractorlib.homework.notebook as writer

    def fake(seed, path, problems=None, force=False):
        calls.append((seed, path, problems))

    monkeypatch.setattr(writer, "personal_notebook", fake)
    code, out, err = run(capsys, "--variant", "9", "--notebook", str(tmp_path / "me.ipynb"))
    assert code == 0 and calls == [(9, str(tmp_path / "me.ipynb"), None)] and "wrote" in err


def test_notebook_flag_writes_a_notebook(tmp_path):
    """--notebook writes a valid personal notebook (homework.notebook.personal_notebook)."""
    path = tmp_path / "me.ipynb"
    res = subprocess.run(
        [sys.executable, "-m", "tractorlib", "homework", "--variant", "9", "--notebook", str(path)],
        capture_output=True,
        text=True,
    )
    assert res.returncode == 0, res.stderr
    nbformat.validate(nbformat.read(path, as_version=4))


def test_notebook_refuses_an_existing_file_in_cli_words(capsys, tmp_path):
    """Item 2 at the seam: the refusal speaks of the CLI (--force), not of force=True."""
    path = tmp_path / "me.ipynb"
    assert run(capsys, "--variant", "9", "--notebook", str(path))[0] == 0
    first = path.read_bytes()
    code, out, err = run(capsys, "--variant", "4", "--notebook", str(path))
    assert code == 2 and not out and len(err.strip().splitlines()) == 1
    assert err.startswith(f"error: --notebook = {str(path)!r} is invalid")
    assert "--force" in err and "me.bak.ipynb" in err and "force=True" not in err
    assert path.read_bytes() == first  # nothing touched


def test_notebook_force_backs_the_old_file_up(capsys, tmp_path):
    path = tmp_path / "me.ipynb"
    run(capsys, "--variant", "9", "--notebook", str(path))
    first = path.read_bytes()
    path.write_bytes(first + b"\n")  # the student's own edits
    edited = path.read_bytes()
    code, _, err = run(capsys, "--variant", "4", "--notebook", str(path), "--force")
    assert code == 0 and "me.bak.ipynb" in err
    assert (tmp_path / "me.bak.ipynb").read_bytes() == edited
    assert nbformat.read(path, as_version=4).metadata["tractorlib"]["seed"] == 4
    code, _, err = run(capsys, "--variant", "5", "--notebook", str(path), "--force")
    assert code == 0 and (tmp_path / "me.bak2.ipynb").exists() and "me.bak2.ipynb" in err
    assert (tmp_path / "me.bak.ipynb").read_bytes() == edited  # an older backup is kept


def test_force_without_notebook_is_refused(capsys):
    code, out, err = run(capsys, "--variant", "9", "--force")
    assert code == 2 and err.startswith("error: --force") and "--notebook" in err
