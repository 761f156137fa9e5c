"""At the seam of assign and grade: grading twice loses nothing.

The first run grades a class where bob has returned nothing; bob then hands in a notebook
and the instructor marks alice's written answer; the second run must keep the first grade
book byte for byte under ``previous/<UTC time>/``, carry the written mark into the new
book, and leave the submissions untouched.
"""

import csv
import hashlib

import nbformat

from tractorlib.homework.classroom import assign, grade

ROSTER = "\ufeffStudent;Email\r\nalice;alice@example.org\r\nbob;bob@example.org\r\n"
BOOK = ("grades.csv", "summary.csv", "written_answers.csv", "canvas.csv", "moodle.csv")


def _digests(folder):
    return {
        str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


def _answered(path, key, student):
    nb = nbformat.read(path, as_version=4)
    for c in nb.cells:
        t = c.metadata.get("tractorlib", {})
        if t.get("role") == "answer":
            v = key[(student, t["answer_id"])]
            try:
                lit = repr(float(v))
            except ValueError:
                lit = v if v in ("True", "False") else repr(v)
            c.source = c.source.replace("...", lit)
        elif t.get("role") == "written":
            c.source = "Make G_f/G_r equal to r_f/r_r so both axles slip alike."
    return nb


def test_grading_twice_keeps_the_first_grade_book(tmp_path):
    (tmp_path / "roster.csv").write_text(ROSTER, encoding="utf-8", newline="")
    hw, returned = tmp_path / "hw", tmp_path / "returned"
    assign(tmp_path / "roster.csv", hw, "14.7", "twice")
    with open(hw / "answer_key.csv", encoding="utf-8") as fh:
        key = {(r["student"], r["answer_id"]): r["value"] for r in csv.DictReader(fh)}
    returned.mkdir()
    nbformat.write(_answered(hw / "students/alice.ipynb", key, "alice"), returned / "alice.ipynb")
    lines = []
    first = grade(hw, submissions=returned, echo=lines.append, timeout=120)
    assert first["alice"]["status"] == "graded" and first["bob"]["status"] == "missing"
    assert not any("previous grade book" in x for x in lines)  # nothing to keep yet
    before = {n: (hw / n).read_bytes() for n in BOOK}
    feedback = _digests(hw / "feedback")
    executed = _digests(hw / "executed")
    # the instructor marks alice's written answer; bob hands in late
    rows = list(csv.DictReader(open(hw / "written_answers.csv", encoding="utf-8-sig")))
    for r in rows:
        r["mark"] = "1" if r["student"] == "alice" else ""
    with open(hw / "written_answers.csv", "w", encoding="utf-8-sig", newline="") as fh:
        w = csv.DictWriter(fh, list(rows[0]), lineterminator="\r\n")
        w.writeheader()
        w.writerows(rows)
    marked = (hw / "written_answers.csv").read_bytes()
    nbformat.write(_answered(hw / "students/bob.ipynb", key, "bob"), returned / "bob (1).ipynb")
    subs = _digests(returned)
    lines = []
    second = grade(hw, submissions=returned, echo=lines.append, timeout=120)
    kept = [x for x in lines if x.startswith("the previous grade book is kept in ")]
    assert len(kept) == 1
    prev = hw / "previous"
    (stamp,) = list(prev.iterdir())
    assert str(stamp) in kept[0]
    for n in BOOK:
        want = marked if n == "written_answers.csv" else before[n]
        assert (stamp / n).read_bytes() == want, n  # the book as it was before this run
    assert _digests(stamp / "feedback") == feedback
    assert _digests(stamp / "executed") == executed
    # the new book: bob graded, alice's written mark carried over and scored
    assert second["bob"]["status"] == "graded"
    assert second["alice"]["score"] == first["alice"]["score"] + 1
    summary = (hw / "summary.csv").read_text(encoding="utf-8-sig")
    assert summary != before["summary.csv"].decode("utf-8-sig")
    assert _digests(returned) == subs  # grade never changes a submission


def test_assign_force_over_a_graded_folder(tmp_path):
    """--force backs the graded folder up, and the old written marks do not reach the new
    assignment's grades (same question id 14.7.choose_ratio)."""
    (tmp_path / "roster.csv").write_text(ROSTER, encoding="utf-8", newline="")
    hw = tmp_path / "hw"
    assign(tmp_path / "roster.csv", hw, "14.7", "one")
    grade(hw, echo=None)  # nothing returned: all missing, no kernel runs
    rows = list(csv.DictReader(open(hw / "written_answers.csv", encoding="utf-8-sig")))
    for r in rows:
        r["mark"] = "1"
    with open(hw / "written_answers.csv", "w", encoding="utf-8-sig", newline="") as fh:
        w = csv.DictWriter(fh, list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    before = _digests(hw)
    res = assign(tmp_path / "roster.csv", hw, "14.7", "two", force=True)
    backup = tmp_path / res["backup"]
    assert _digests(backup) == before  # the graded folder, byte for byte
    for name in BOOK:
        assert not (hw / name).exists(), name
    assert not (hw / "feedback").exists() and not (hw / "executed").exists()
    grade(hw, echo=None)
    rows = list(csv.DictReader(open(hw / "written_answers.csv", encoding="utf-8-sig")))
    assert rows and all(r["mark"] == "" for r in rows)  # no old mark carried over


def test_a_notebook_handed_out_by_an_older_library_is_not_tampered(tmp_path, monkeypatch):
    """The reference for tampering is the notebook handed out, not today's generator: a
    statement reworded by an upgrade between assign and grade is no tampering."""
    import tractorlib.homework.classroom as cls

    (tmp_path / "roster.csv").write_text(ROSTER, encoding="utf-8", newline="")
    hw, returned = tmp_path / "hw", tmp_path / "returned"
    assign(tmp_path / "roster.csv", hw, "14.10", "upgrade")
    with open(hw / "answer_key.csv", encoding="utf-8") as fh:
        key = {(r["student"], r["answer_id"]): r["value"] for r in csv.DictReader(fh)}
    returned.mkdir()
    nb = _answered(hw / "students/alice.ipynb", key, "alice")
    nbformat.write(nb, returned / "alice.ipynb")
    bad = _answered(hw / "students/bob.ipynb", key, "bob")
    for c in bad.cells:
        if c.get("id") == "statement-14_10":
            c.source = c.source.replace("One front tyre", "One FRONT tyre")
    nbformat.write(bad, returned / "bob.ipynb")
    real = cls.student_notebook

    def reworded(*args, **kw):
        out = real(*args, **kw)
        for c in out.cells:
            if c.get("id") == "statement-14_10":
                c.source += "\n\n(reworded by a later version)"
        return out

    monkeypatch.setattr(cls, "student_notebook", reworded)
    res = grade(hw, submissions=returned, echo=None, timeout=120)
    assert res["alice"]["status"] == "graded" and res["alice"]["correct"] == 2
    assert res["bob"]["status"] == "tampered"  # changed against what was handed out
