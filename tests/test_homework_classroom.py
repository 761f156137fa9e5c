"""Classroom workflow: assign per-student variants, grade returned notebooks, catch tampering."""

import csv
import json
import re
import subprocess
import sys

import nbformat
import pytest

from tractorlib.homework.checking import RECORD_ENV, seed_for
from tractorlib.homework.classroom import assign
from tractorlib.homework.notebook import student_notebook
from tractorlib.homework.variants import variant

#: assign/grade execute notebooks: part of `make test`, not of the quick `make check`
pytestmark = pytest.mark.slow

CLI = [sys.executable, "-m", "tractorlib"]
ANSWER_CELL = re.compile(r'check\("(?P<id>[^"]+)", \.\.\.\)')


def _run(*args, cwd=None):
    res = subprocess.run([*CLI, *args], capture_output=True, text=True, cwd=cwd)
    assert res.returncode == 0, res.stdout + res.stderr
    return res.stdout


@pytest.fixture(scope="module")
def assigned(tmp_path_factory):
    root = tmp_path_factory.mktemp("class")
    (root / "roster.csv").write_text("student,email\nalice,a@x\nbob,b@x\ncarol,c@x\n")
    out = root / "out"
    _run(
        "assign", "--roster", str(root / "roster.csv"), "--out", str(out), "--problems", "14.4-14.7"
    )
    key = {}
    with open(out / "answer_key.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert list(rows[0]) == ["student", "answer_id", "value", "unit"]
    for r in rows:
        key.setdefault(r["student"], {})[r["answer_id"]] = r["value"]
    return out, key


def _literal(value, off):
    if value in ("True", "False"):
        return str((value == "True") != bool(off))
    return repr(float(value) * (1 + off))


def _fill(path, key, off):
    nb = nbformat.read(path, as_version=4)
    for c in nb.cells:
        m = ANSWER_CELL.search(c.source) if c.cell_type == "code" else None
        if m:
            c.source = c.source.replace("...", _literal(key[m["id"]], off), 1)
    nbformat.write(nb, path)


def _grades(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


@pytest.mark.slow
def test_assign_then_grade_end_to_end(assigned):
    out, key = assigned
    assert sorted(key) == ["alice", "bob", "carol"]
    _fill(out / "students" / "alice.ipynb", key["alice"], 0.0)
    _fill(out / "students" / "bob.ipynb", key["bob"], 0.10)
    report = _run("grade", str(out), "--key", str(out / "answer_key.csv"), "--timeout", "120")
    lines = {ln.split(":")[0]: ln for ln in report.splitlines() if ":" in ln}
    n = len(key["alice"])
    assert f"alice: graded, {n}/{n} correct" in lines["alice"], report
    assert "bob: graded, 0/" in lines["bob"], report
    # carol handed back the notebook she was given, unchanged: missing, not blank
    assert "carol: missing" in lines["carol"] and "handed out, unchanged" in lines["carol"]
    rows = _grades(out / "grades.csv")
    assert list(rows[0]) == ["student", "answer_id", "submitted", "key", "correct"]
    assert sum(r["correct"] == "True" for r in rows if r["student"] == "alice") == n
    assert all(r["correct"] == "False" for r in rows if r["student"] != "alice")
    assert all(r["submitted"] == "" for r in rows if r["student"] == "carol")


def test_assign_is_reproducible(assigned, tmp_path):
    out, key = assigned
    meta = json.loads((out / "assignment.json").read_text())
    for student, info in meta["students"].items():
        assert info["seed"] == seed_for(student, meta["assignment"])
    again = student_notebook("alice", meta["assignment"], meta["problems"], meta["feedback"])
    fresh = nbformat.read(out / "instructor" / "alice.ipynb", as_version=4)
    assert [c.source for c in again.cells if c.metadata["tractorlib"]["role"] == "statement"] == [
        c.source for c in fresh.cells if c.metadata["tractorlib"]["role"] == "statement"
    ]


def test_student_notebooks_hold_no_solutions_or_answers(tmp_path):
    (tmp_path / "roster.csv").write_text("student\nalice\nbob\ncarol\n")
    out = tmp_path / "out"
    assign(tmp_path / "roster.csv", out, None, "hw-all", feedback=False)
    key = {}
    with open(out / "answer_key.csv", newline="") as fh:
        for r in csv.DictReader(fh):
            key.setdefault(r["student"], {})[r["answer_id"]] = r["value"]
    assert all(len(v) == 55 for v in key.values())
    for student, answers in key.items():
        text = (out / "students" / f"{student}.ipynb").read_text()
        nb = nbformat.reads(text, as_version=4)
        roles = {c.metadata["tractorlib"]["role"] for c in nb.cells}
        assert roles == {
            "title",
            "setup",
            "statement",
            "work",
            "answer",
            "written",
            "written-question",
        }
        code = "\n".join(c.source for c in nb.cells if c.cell_type == "code")
        for word in (
            "statics",
            "operating_point",
            "stability_limited_pull",
            "traction_check",
            "key_table",
            ".answers",
            ".value(",
            "solve_all",
            "variant(",
        ):
            assert word not in code, (student, word)
        for aid, value in answers.items():
            if value in ("True", "False") or value.isalpha():
                continue
            x = float(value)
            for s in (value, f"{x:.5g}", f"{x:.4f}"):
                assert s not in text, (student, aid, s)
        answer_cells = [c for c in nb.cells if c.metadata["tractorlib"]["role"] == "answer"]
        assert len(answer_cells) == len(answers)
        assert all(ANSWER_CELL.search(c.source) for c in answer_cells)
    inst = (out / "instructor" / "alice.ipynb").read_text()
    assert "operating_point" in inst and "key_table" in inst


@pytest.mark.slow
def test_tampered_notebook_is_reported(assigned, tmp_path):
    out, key = assigned
    nb = nbformat.read(out / "students" / "bob.ipynb", as_version=4)
    setup = next(c for c in nb.cells if c.metadata["tractorlib"]["role"] == "setup")
    setup.source = setup.source.replace("'bob'", "'alice'")
    nb.cells = [c for c in nb.cells if c.get("id") != "answer-14_6a_Rf"]
    subs = tmp_path / "returned"
    subs.mkdir()
    nbformat.write(nb, subs / "bob.ipynb")
    # carol adds a failing cell of her own, then answers: graded on what ran, not tampered
    carol = student_notebook("carol", "ch14-14.4-14.7", ["14.4", "14.5", "14.6", "14.7"])
    carol.cells.insert(3, nbformat.v4.new_code_cell("1 / 0"))
    nbformat.write(carol, subs / "carol.ipynb")
    _fill(subs / "carol.ipynb", key["carol"], 0.0)
    report = _run("grade", str(out), "--submissions", str(subs), "--timeout", "120")
    bob = next(ln for ln in report.splitlines() if ln.startswith("bob:"))
    assert "tampered" in bob and "setup" in bob and "removed" in bob, report
    assert "no notebook returned" in next(
        ln for ln in report.splitlines() if ln.startswith("alice:")
    )
    rows = [r for r in _grades(out / "grades.csv") if r["student"] == "bob"]
    assert rows and all(r["correct"] == "" for r in rows)


def test_no_feedback_notebook(tmp_path):
    nb = student_notebook("dana", "quiz", "14.10", feedback=False)
    setup = next(c for c in nb.cells if c.metadata["tractorlib"]["role"] == "setup")
    assert "feedback=False" in setup.source
    ns = {}
    exec(setup.source, ns)
    v = variant(seed_for("dana", "quiz"))
    r = ns["check"]("14.10a.Kus", v.value("14.10a.Kus"))
    assert r.correct is None and r.message.endswith("recorded")


@pytest.mark.slow
def test_twenty_variant_notebooks_run_with_placeholders(tmp_path, monkeypatch):
    from jupyter_client.manager import start_new_kernel
    from nbclient import NotebookClient

    monkeypatch.setenv(RECORD_ENV, str(tmp_path / "record.jsonl"))
    km, kc = start_new_kernel(kernel_name="python3")
    try:
        for i in range(20):
            nb = student_notebook(f"student{i:02d}", "ch14", None)
            NotebookClient(nb, km=km, timeout=120, kernel_name="python3").execute()
            outs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
            assert not [o for o in outs if o.get("output_type") == "error"], i
            plain = [o.get("data", {}).get("text/plain", "") for o in outs]
            assert sum("no answer yet" in t for t in plain) == 55, i
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)
    assert not (tmp_path / "record.jsonl").exists() or not (tmp_path / "record.jsonl").read_text()
