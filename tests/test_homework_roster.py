"""Rosters as people export them, the file-matching rule, assign never losing work, and
the grade book's written marks and LMS files (no kernel runs here: quick)."""

import hashlib
import os
import subprocess
import sys
import time
import unicodedata

import nbformat
import pytest

from tractorlib.errors import DataFileError, InputError
from tractorlib.homework.classroom import assign, written_cells
from tractorlib.homework.gradebook import (
    AnswerGrade,
    StudentGrade,
    WrittenAnswer,
    _read_marks,
    write_gradebook,
)
from tractorlib.homework.notebook import student_notebook
from tractorlib.homework.roster import file_stem, match_key, match_submissions, read_roster


def _write(path, text, bom=False, crlf=False):
    if crlf:
        text = text.replace("\n", "\r\n")
    path.write_bytes((b"\xef\xbb\xbf" if bom else b"") + text.encode("utf-8"))
    return path


@pytest.mark.parametrize(
    "header", ["student", "Student", "STUDENT", "student_id", "Student ID", "email", "E-mail"]
)
@pytest.mark.parametrize("sep", [",", ";"])
def test_roster_as_exported(tmp_path, header, sep):
    text = f"{header}{sep}Section\nZoë Ng{sep}A\n  José Álvarez {sep}B\n\nbob{sep}A\n"
    p = _write(tmp_path / "r.csv", text, bom=True, crlf=True)
    students = read_roster(p)
    assert [s.id for s in students] == ["Zoë Ng", "José Álvarez", "bob"]
    assert [s.line for s in students] == [2, 3, 5]
    assert [s.get("section") for s in students] == ["A", "B", "A"]
    with pytest.raises(TypeError):
        students[0].fields["section"] = "C"  # read-only


def test_roster_student_column_wins_and_canvas_points_row_is_skipped(tmp_path):
    text = 'Student,ID,SIS User ID,Section\n"    Points Possible",,,\n"Ng, Zoë",101,s1,A\n'
    (s,) = read_roster(_write(tmp_path / "r.csv", text))
    assert (s.id, s.get("id"), s.get("SIS User ID")) == ("Ng, Zoë", "101", "s1")


def test_roster_duplicates_are_refused_by_name(tmp_path):
    text = "student\nZoë Ng\nbob\nzoe ng\nBob\nalice\n"
    with pytest.raises(DataFileError) as err:
        read_roster(_write(tmp_path / "r.csv", text))
    msg = str(err.value)
    assert "must be unique" in msg
    assert "'Zoë Ng' (line 2) and 'zoe ng' (line 4)" in msg
    assert "'bob' (line 3) and 'Bob' (line 5)" in msg
    assert "alice" not in msg


def test_roster_without_an_id_column_names_its_header(tmp_path):
    with pytest.raises(DataFileError, match=r"needs the column 'student'.*\['name', 'mark'\]"):
        read_roster(_write(tmp_path / "r.csv", "name;mark\nann;3\n"))
    with pytest.raises(DataFileError, match="lists no student"):
        read_roster(_write(tmp_path / "r.csv", "student\n\n  \n"))


def test_matching_rule():
    assert file_stem("Zoë Ng") == "Zoë_Ng" and file_stem("Ann O'Neil/2") == "Ann_O_Neil_2"
    nfd = unicodedata.normalize("NFD", "Zoë Ng")
    for name in ["Zoë Ng", "zoë ng", "ZOË NG", "Zoe_Ng", nfd, "Zoë Ng (1)", "Zoë_Ng - Copy"]:
        assert match_key(name) == match_key("Zoë Ng") == "zoe_ng", name
    for name in ["alice (1)", "alice(2)", "Alice", "ALICE copy", "alice - Copy (3)"]:
        assert match_key(name) == "alice", name
    assert match_key("Straße") == match_key("STRASSE")
    assert (
        match_key("Łukasz Wróbel") == "lukasz_wrobel" and match_key("Søren Æbelø") == "soren_aebelo"
    )
    assert match_key("alice2") != match_key("alice") != match_key("malice")


def test_match_submissions_lists_unmatched_and_prefers_the_newest(tmp_path):
    for name in ["alice.ipynb", "alice (1).ipynb", "Zoë Ng.ipynb", "bobby.ipynb", "notes.txt"]:
        (tmp_path / name).write_text("{}")
    old = time.time() - 100
    os.utime(tmp_path / "alice.ipynb", (old, old))
    found, unmatched = match_submissions(["alice", "Zoë Ng", "carol"], tmp_path)
    assert [p.name for p in found["alice"]] == ["alice (1).ipynb", "alice.ipynb"]
    assert [p.name for p in found["Zoë Ng"]] == ["Zoë Ng.ipynb"]
    assert found["carol"] == []
    assert [p.name for p in unmatched] == ["bobby.ipynb"]
    with pytest.raises(DataFileError, match="folder of returned notebooks not found"):
        match_submissions(["alice"], tmp_path / "alice.ipynb")
    for bad in (None, 3, ""):
        with pytest.raises(InputError, match="folder = "):
            match_submissions(["alice"], bad)
    with pytest.raises(InputError, match="students = "):
        match_submissions("alice", tmp_path)


def _tree(folder):
    return {
        str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


def test_assign_again_keeps_returned_work_and_force_backs_it_up(tmp_path):
    roster = _write(tmp_path / "roster.csv", "student\nalice\nZoë Ng\n")
    out = tmp_path / "hw"
    assign(roster, out, "14.10", "hw")
    # the returned notebooks are collected into the same folder, as the docs once said
    for name in ("alice.ipynb", "Zoë_Ng.ipynb"):
        nb = nbformat.read(out / "students" / name, as_version=4)
        nb.cells[-1].source = nb.cells[-1].source.replace("...", "0.5")
        nbformat.write(nb, out / "students" / name)
    (out / "students" / "alice (1).ipynb").write_bytes(b"returned twice")
    before = _tree(out)
    for again in (dict(), dict(problems="14.1")):
        with pytest.raises(InputError, match="out = .*holds answer_key.csv, assignment.json"):
            assign(roster, out, again.get("problems", "14.10"), "hw")
    res = subprocess.run(
        [sys.executable, "-m", "tractorlib", "assign", "--roster", str(roster), "--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert res.returncode == 2 and res.stdout == "" and "Traceback" not in res.stderr
    assert res.stderr.startswith("error: --out = ") and "--force" in res.stderr
    assert _tree(out) == before  # byte for byte, nothing added, nothing removed
    meta = assign(roster, out, "14.10", "hw", force=True)
    backup = tmp_path / os.path.basename(meta["backup"])
    assert backup.parent == out.parent and backup.name.startswith("hw.backup-")
    assert _tree(backup) == before  # the backup holds every byte
    assert not (out / "students" / "alice (1).ipynb").exists()
    assert _tree(out) != before and (out / "assignment.json").exists()
    with pytest.raises(InputError, match="force = "):
        assign(roster, tmp_path / "other", "14.10", "hw", force="yes")


def test_assign_adds_written_answer_cells(tmp_path):
    nb = written_cells(student_notebook("alice", "hw", "14.6-14.7"), ["14.6", "14.7"])
    roles = [c.metadata["tractorlib"]["role"] for c in nb.cells]
    k = roles.index("written")
    assert roles[k - 1] == "written-question" and "G_f/G_r" in nb.cells[k - 1].source
    assert nb.cells[k - 2].metadata["tractorlib"].get("answer_id", "").startswith("14.7")
    assert written_cells(nb, ["14.6", "14.7"]).cells == nb.cells  # added once
    nbformat.validate(nb)


def _grades():
    def a(aid, sub, ok, fb=""):
        return AnswerGrade(aid, sub, "2.5", "kN", ok, fb)

    w = ("14.7.choose_ratio", "How would you choose G_f/G_r sensibly?")
    return [
        StudentGrade(
            "Zoë Ng",
            "Zoë_Ng",
            "graded",
            "",
            (a("x.a", 2.5, True), a("x.b", 9.0, False, "too high")),
            (WrittenAnswer(*w, "equal slips: r_f/r_r"),),
            {"student": "Zoë Ng", "id": "101", "sisuserid": "s1", "email": "z@x"},
        ),
        StudentGrade(
            "bob",
            "bob",
            "missing",
            "no notebook returned (expected bob.ipynb)",
            (a("x.a", None, False), a("x.b", None, False)),
            (WrittenAnswer(*w, ""),),
            {"student": "bob", "idnumber": "77"},
        ),  # fmt: skip
        StudentGrade(
            "eve",
            "eve",
            "tampered",
            "not graded: cell setup changed",
            (a("x.a", 2.5, ""), a("x.b", 2.5, "")),
            (WrittenAnswer(*w, "?"),),
            {},
        ),  # fmt: skip
    ]


def _csv(path):
    return path.read_text(encoding="utf-8-sig").splitlines()


def test_gradebook_files_and_written_marks_merged_back(tmp_path):
    summary = write_gradebook(tmp_path, "hw 1", _grades())
    assert summary["Zoë Ng"] == {
        "score": 1,
        "out_of": 3.0,
        "status": "graded",
        "message": "1 written answer(s) to mark",
    }
    assert _csv(tmp_path / "summary.csv") == [
        "student,score,out_of,status,message",
        "Zoë Ng,1,3,graded,1 written answer(s) to mark",
        "bob,0,3,missing,no notebook returned (expected bob.ipynb)",
        "eve,,3,tampered,not graded: cell setup changed",
    ]
    assert _csv(tmp_path / "canvas.csv") == [
        "Student,ID,SIS User ID,SIS Login ID,Section,hw 1",
        "Points Possible,,,,,3",
        "Zoë Ng,101,s1,,,1",
        "bob,,,,,0",
        "eve,,,,,",
    ]
    assert _csv(tmp_path / "moodle.csv") == [
        "Student,Email address,ID number,hw 1,Feedback",
        "Zoë Ng,z@x,,1,1/3 (graded: 1 written answer(s) to mark)",
        "bob,,77,0,0/3 (missing: no notebook returned (expected bob.ipynb))",
        "eve,,,,tampered: not graded: cell setup changed",
    ]
    written = tmp_path / "written_answers.csv"
    assert _csv(written) == [
        "student,question_id,question,answer,out_of,mark",
        "Zoë Ng,14.7.choose_ratio,How would you choose G_f/G_r sensibly?,equal slips: r_f/r_r,1,",
        "bob,14.7.choose_ratio,How would you choose G_f/G_r sensibly?,,1,",
        "eve,14.7.choose_ratio,How would you choose G_f/G_r sensibly?,?,1,",
    ]
    feedback = (tmp_path / "feedback" / "Zoë_Ng.md").read_text(encoding="utf-8")
    assert "| x.a | 2.5 | 2.5 kN | yes |  |" in feedback
    assert "| x.b | 9 | 2.5 kN | no | too high |" in feedback
    # the instructor marks by hand (Excel saves with ';' kept as ','), out of 2 points
    lines = _csv(written)
    lines[1] = lines[1][: -len("1,")] + "2,1.5"
    written.write_text("\n".join(lines) + "\n", encoding="utf-8-sig")
    summary = write_gradebook(tmp_path, "hw 1", _grades())
    assert (summary["Zoë Ng"]["score"], summary["Zoë Ng"]["out_of"]) == (2.5, 4.0)
    assert summary["Zoë Ng"]["message"] == ""
    assert _csv(written)[1].endswith("equal slips: r_f/r_r,2,1.5")  # the marks are kept
    assert _read_marks(written)[("Zoë Ng", "14.7.choose_ratio")] == (1.5, 2.0)
    lines = _csv(written)
    lines[2] = lines[2] + "3"  # bob: 3 of 1
    written.write_text("\n".join(lines) + "\n", encoding="utf-8")
    with pytest.raises(DataFileError, match="line 3: mark '3' out of '1'"):
        write_gradebook(tmp_path, "hw 1", _grades())
