"""The homework package under hostile input (docs/DECISIONS.md#input-policy): what a student types is a message
naming the answer, never a traceback; the caller's mistakes (ids, seeds, names, files) are
the library's own errors naming the argument or the path."""

import json
import subprocess
import sys

import nbformat
import numpy as np
import pytest

from tractorlib.errors import DataFileError, InputError
from tractorlib.homework import check, session, statement, variant
from tractorlib.homework.checking import seed_for
from tractorlib.homework.classroom import assign, grade, grade_value, safe_name
from tractorlib.homework.notebook import (
    answer_ids,
    collapse_solutions,
    key_table,
    parse_problems,
    student_notebook,
)

TYPED = [None, ..., "abc", "34.18", "", True, np.bool_(True), [34.18], np.array([34.18]),
         34.18j, {}, object(), float("nan"), float("inf"), b"34"]  # fmt: skip


@pytest.mark.parametrize("typed", TYPED, ids=repr)
@pytest.mark.parametrize("aid", ["14.6a.Rf", "14.4b.traction_sufficient", "14.10b.behaviour"])
def test_a_student_never_gets_a_traceback(aid, typed):
    r = check(aid, typed)
    assert r.correct in (None, False)
    assert r.message.startswith(aid + ": ")


def test_numeric_answers_must_be_numbers():
    assert check("14.6a.Rf", np.float64(34.18)).correct
    assert check("14.6a.Rf", np.array(34.18)).correct  # a 0-d array is a number
    assert "not the text '34.18'" in check("14.6a.Rf", "34.18").message
    assert "give a number in kN" in check("14.6a.Rf", True).message


@pytest.mark.parametrize("bad", ["14.99.x", "", None, 14.6, ["14.6a.Rf"]], ids=repr)
def test_unknown_answer_ids_are_named(bad):
    with pytest.raises(InputError, match="answer_id = "):
        check(bad, 1.0)


def test_wrong_case_suggests_the_id():
    with pytest.raises(InputError, match=r"did you mean '14\.6a\.Rf'\?"):
        check("14.6A.RF", 34.18)


@pytest.mark.parametrize("seed", [2.5, 7.0, "7", True, [7], float("nan")], ids=repr)
def test_seeds_are_integers(seed):
    with pytest.raises(InputError, match="seed = "):
        variant(seed)
    with pytest.raises(InputError, match="seed = "):
        session(seed=seed)
    with pytest.raises(InputError, match="variant = "):
        check("14.6a.Rf", 34.18, variant=seed)
    with pytest.raises(InputError, match="variant = "):
        statement("14.6", seed)


def test_numpy_integer_seed_is_the_same_variant():
    assert variant(np.int64(7)) is variant(7)


@pytest.mark.parametrize(
    "kw, name",
    [
        (dict(student="", assignment="hw"), "student"),
        (dict(student=7, assignment="hw"), "student"),
        (dict(student="a\nb", assignment="hw"), "student"),
        (dict(student="x" * 201, assignment="hw"), "student"),
        (dict(student="alice"), "assignment"),
        (dict(assignment="hw"), "student"),
        (dict(student="alice", assignment="hw", feedback="no"), "feedback"),
    ],
)
def test_session_names(kw, name):
    with pytest.raises(InputError, match=f"^{name} = "):
        session(**kw)


def test_seed_for_and_safe_name_check_ids():
    with pytest.raises(InputError, match="student = None"):
        seed_for(None, "hw")
    with pytest.raises(InputError, match="assignment = 3"):
        seed_for("alice", 3)
    with pytest.raises(InputError, match="student = "):
        safe_name({})


def test_statements_and_problem_specs():
    with pytest.raises(InputError, match="number = '14.12'"):
        statement("14.12")
    with pytest.raises(InputError, match="number = 14.6"):
        statement(14.6)
    for spec in ("14.x", "14.4-14.x", "14.7-14.4", "15.1", "14.12", ",", 14.4, ["14.4", 5]):
        with pytest.raises(InputError, match="problems = "):
            student_notebook("alice", "hw", spec)
    assert parse_problems("4-5, 14.10") == ["14.4", "14.5", "14.10"]
    with pytest.raises(InputError, match="number = "):
        answer_ids("14.99")
    with pytest.raises(InputError, match="feedback = "):
        student_notebook("alice", "hw", "14.1", feedback="yes")
    with pytest.raises(InputError, match="v = "):
        key_table(None)
    with pytest.raises(InputError, match="answer_id = "):
        key_table(variant(None), ["14.99.x"])
    with pytest.raises(InputError, match="nb = "):
        collapse_solutions({"cells": "x"})


def test_grade_value_checks_its_arguments():
    assert grade_value("14.6a.Rf", 34.2, "34.178")
    assert not grade_value("14.6a.Rf", "34.2", "34.178")  # text is not a number
    assert not grade_value("14.6a.Rf", None, "34.178")
    with pytest.raises(InputError, match="answer_id = "):
        grade_value("14.99.x", 1.0, "1")
    with pytest.raises(InputError, match="key = "):
        grade_value("14.6a.Rf", 1.0, "abc")


def test_assign_reports_bad_files_by_path(tmp_path):
    with pytest.raises(DataFileError, match="roster not found: searched .*nope.csv"):
        assign(tmp_path / "nope.csv", tmp_path / "out")
    bad = tmp_path / "bad.csv"
    bad.write_bytes(b"\xff\xfe\x00s")
    with pytest.raises(DataFileError, match="bad.csv: roster is not UTF-8"):
        assign(bad, tmp_path / "out")
    bad.write_text("name\nalice\n")
    with pytest.raises(DataFileError, match="needs the column"):
        assign(bad, tmp_path / "out")
    bad.write_text("student\nalice\nalice\n")
    with pytest.raises(DataFileError, match="must be unique"):
        assign(bad, tmp_path / "out")
    with pytest.raises(DataFileError, match="roster not found: .* is a directory"):
        assign(tmp_path, tmp_path / "out")
    with pytest.raises(InputError, match="roster = None"):
        assign(None, tmp_path / "out")
    (tmp_path / "file").write_text("")
    bad.write_text("student\nalice\n")
    with pytest.raises(InputError, match="out = .* a directory"):
        assign(bad, tmp_path / "file")


def test_grade_reports_bad_files_by_path(tmp_path):
    with pytest.raises(DataFileError, match="assignment directory not found"):
        grade(tmp_path / "none")
    with pytest.raises(DataFileError, match="assignment.json"):
        grade(tmp_path)
    (tmp_path / "assignment.json").write_text("{not json")
    with pytest.raises(DataFileError, match="not valid JSON"):
        grade(tmp_path)
    (tmp_path / "assignment.json").write_text(json.dumps({"assignment": "hw"}))
    with pytest.raises(DataFileError, match="expected the keys"):
        grade(tmp_path)
    meta = {"assignment": "hw", "problems": ["14.1"], "feedback": True, "students": {}}
    (tmp_path / "assignment.json").write_text(json.dumps(meta))
    with pytest.raises(DataFileError, match="answer key not found"):
        grade(tmp_path)
    (tmp_path / "answer_key.csv").write_text("student,answer_id,value\nalice,14.99.x,1\n")
    with pytest.raises(DataFileError, match="no answer '14.99.x'"):
        grade(tmp_path)
    for kw, name in ((dict(timeout=0.0), "timeout"), (dict(timeout="60"), "timeout"),
                     (dict(echo=3), "echo"), (dict(key_path=3), "key_path")):  # fmt: skip
        with pytest.raises(InputError, match=f"{name} = "):
            grade(tmp_path, **kw)


def test_an_unreadable_notebook_is_reported_not_raised(tmp_path):
    meta = {
        "assignment": "hw",
        "problems": ["14.1"],
        "feedback": True,
        "students": {"alice": {"seed": seed_for("alice", "hw")}},
    }
    (tmp_path / "assignment.json").write_text(json.dumps(meta))
    (tmp_path / "answer_key.csv").write_text("student,answer_id,value\nalice,14.1a.l,1196.5\n")
    (tmp_path / "students").mkdir()
    (tmp_path / "students" / "alice.ipynb").write_text("not a notebook")
    summary = grade(tmp_path, echo=None)
    assert summary["alice"]["correct"] == 0 and summary["alice"]["status"] == "error"
    assert "unreadable notebook" in summary["alice"]["message"]
    assert (tmp_path / "grades.csv").exists()
    assert nbformat  # the grader reads notebooks with nbformat


def test_cli_prints_one_line_and_exits_2(tmp_path):
    res = subprocess.run(
        [sys.executable, "-m", "tractorlib", "grade", str(tmp_path / "none")],
        capture_output=True,
        text=True,
    )
    assert res.returncode == 2 and "Traceback" not in res.stderr
    assert res.stderr.startswith("error: assignment directory not found")
