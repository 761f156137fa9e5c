"""The grade book ``python -m tractorlib grade`` writes beside ``grades.csv``.

Files (all UTF-8; the CSV files with a byte-order mark so that Excel opens accented names
right):

``grades.csv``
    one row per answer: ``student,answer_id,submitted,key,correct``.
``summary.csv``
    one row per student: ``student,score,out_of,status,message``. ``status`` is one of
    :data:`STATUSES`: ``graded``; ``missing`` (no notebook returned, or the one handed out
    returned unchanged: score 0); ``timed_out`` (stopped at the time limit, scored on the
    checks that ran); ``error`` (a cell raised, the kernel died, or the file is not a
    notebook: scored on the checks that ran); ``tampered`` (set-up cell, statements or
    answer cells changed, or checks ran under another variant: no score, a person decides).
``feedback/<student>.md``
    per student: status, score, and for each answer what was submitted, the expected
    value, right or not and the hint of :func:`tractorlib.homework.check`.
``executed/<student>.ipynb``
    the notebook as it ran under the grader (outputs included); the submission itself is
    never written to.
``written_answers.csv``
    ``student,question_id,question,answer,out_of,mark``: the answers to the written
    questions (:data:`WRITTEN_QUESTIONS`), for marking by hand. Fill ``mark`` (0 ...
    ``out_of``; ``out_of`` may be changed too) and run ``grade`` again: the marks are kept
    and added to the scores.
``canvas.csv``
    Canvas's gradebook import: ``Student,ID,SIS User ID,SIS Login ID,Section,<assignment>``
    and a ``Points Possible`` row; ``ID``, ``SIS User ID``, ``SIS Login ID`` and
    ``Section`` come from roster columns of those names (a roster exported from Canvas has
    them), ``Student`` is the roster id. Canvas matches a row by ID, SIS User ID or SIS Login
    ID; a new column name makes a new assignment.
``moodle.csv``
    for Moodle's "Import grades from CSV": ``Student,Email address,ID number,<assignment>,
    Feedback``; map ``Email address`` (or ``ID number``) to the user field of that name,
    the assignment column to the grade item and ``Feedback`` to its feedback. Email is
    the roster's ``email`` column (or the id, when it is an address), ``ID number`` its
    ``id number`` column.

A tampered notebook's score is empty in both LMS files (nothing is imported for it).

>>> STATUSES
('graded', 'missing', 'timed_out', 'error', 'tampered')
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

from ..errors import DataFileError

__all__ = [
    "STATUSES",
    "WRITTEN_QUESTIONS",
    "AnswerGrade",
    "WrittenAnswer",
    "StudentGrade",
    "write_gradebook",
]

STATUSES = ("graded", "missing", "timed_out", "error", "tampered")

#: written (prose) questions: problem -> ((question id, question), ...); each is worth
#: one point unless ``out_of`` is changed in ``written_answers.csv``
WRITTEN_QUESTIONS = {
    "14.7": (("14.7.choose_ratio", "How would you choose G_f/G_r sensibly?"),),
}


@dataclass(frozen=True)
class AnswerGrade:
    """One answer of one student: as submitted, the key, right or not, the hint."""

    answer_id: str
    submitted: object
    key: str
    unit: str
    correct: object  # True, False, or "" (not graded: tampered)
    feedback: str = ""


@dataclass(frozen=True)
class WrittenAnswer:
    """A written answer collected for marking by hand."""

    question_id: str
    question: str
    answer: str


@dataclass(frozen=True)
class StudentGrade:
    """What ``grade`` found for one student (see the module notes for ``status``)."""

    student: str
    stem: str
    status: str
    message: str
    answers: tuple = ()
    written: tuple = ()
    fields: MappingProxyType = field(default_factory=lambda: MappingProxyType({}))

    @property
    def correct(self):
        return sum(a.correct is True for a in self.answers)

    @property
    def no_answer(self):
        return sum(a.submitted is None for a in self.answers)


def _write_csv(path, header, rows):
    with open(path, "w", newline="", encoding="utf-8-sig") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        w.writerows(rows)


def _num(x):
    return "" if x is None else f"{x:g}"


def _read_marks(path):
    """The marks of a ``written_answers.csv`` filled in by hand.

    Returns
    -------
    dict (student, question_id) -> (mark or None, out_of)

    Raises
    ------
    DataFileError
        A mark or ``out_of`` that is not a number, or a mark outside 0 ... ``out_of``
        (names the file and line).
    """
    path = Path(path)
    if not path.is_file():
        return {}
    text = path.read_bytes().decode("utf-8-sig", errors="replace")
    rows = list(csv.DictReader(text.splitlines()))
    marks = {}
    for line, r in enumerate(rows, start=2):
        try:
            out_of = float(r.get("out_of") or 1)
            mark = r.get("mark", "").strip()
            mark = float(mark) if mark else None
        except ValueError:
            mark = out_of = math.nan
        ok = math.isfinite(out_of) and out_of >= 0
        ok = ok and (mark is None or (math.isfinite(mark) and 0 <= mark <= out_of))
        if not ok:
            raise DataFileError(
                path,
                f"line {line}",
                "a mark 0 ... out_of",
                message=f"{path}: line {line}: mark {r.get('mark')!r} out of "
                f"{r.get('out_of')!r} is not a number 0 ... out_of",
            )
        marks[(r.get("student", ""), r.get("question_id", ""))] = (mark, out_of)
    return marks


def _scores(g, marks):
    """(score or None, out_of, note) of one student."""
    out_of = len(g.answers)
    score = g.correct
    to_mark = 0
    for w in g.written:
        mark, pts = marks.get((g.student, w.question_id), (None, 1.0))
        out_of += pts
        if mark is None:
            to_mark += bool(w.answer.strip())
        else:
            score += mark
    note = f"{to_mark} written answer(s) to mark" if to_mark else ""
    if g.status == "tampered":
        return None, out_of, ""
    if g.status == "missing":
        return 0, out_of, ""
    return score, out_of, note


def _shown(value):
    """A value for people: numbers to 6 significant digits (the key keeps all of them)."""
    if isinstance(value, bool):
        return str(value)
    try:
        return f"{float(value):.6g}"
    except (TypeError, ValueError):
        return str(value)


def _feedback(g, score, out_of, assignment):
    lines = [f"# {assignment}: {g.student}", ""]
    lines.append(f"Status: **{g.status}**" + (f" -- {g.message}" if g.message else ""))
    lines.append("")
    if score is not None:
        lines += [f"Score: {_num(score)} of {_num(out_of)}", ""]
    if g.answers and g.status != "missing":
        lines += ["| answer | submitted | expected | correct | hint |", "|---|---|---|---|---|"]
        for a in g.answers:
            sub = "(no answer)" if a.submitted is None else _shown(a.submitted)
            ok = {True: "yes", False: "no"}.get(a.correct, "not graded")
            exp = f"{_shown(a.key)} {a.unit}".strip()
            cells = [a.answer_id, sub, exp, ok, a.feedback]
            lines.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    for w in g.written:
        lines += ["", f"**{w.question_id}** {w.question}", "", w.answer or "(no answer)"]
    return "\n".join(lines) + "\n"


def write_gradebook(folder, assignment, grades, grades_file=None):
    """Write every file of the module notes into ``folder``; returns the summary rows.

    Parameters
    ----------
    folder : path -- an existing directory
    assignment : str -- the assignment name (the LMS column)
    grades : list of StudentGrade -- in roster order
    grades_file : path, optional -- where ``grades.csv`` goes (default in ``folder``)

    Returns
    -------
    dict student -> {"score", "out_of", "status", "message"}

    Raises
    ------
    DataFileError
        ``written_answers.csv`` holds a mark that is not a number in range.
    """
    folder = Path(folder)
    written_path = folder / "written_answers.csv"
    marks = _read_marks(written_path)
    rows, summary = [], {}
    (folder / "feedback").mkdir(exist_ok=True)
    for g in grades:
        for a in g.answers:
            sub = "" if a.submitted is None else a.submitted
            rows.append([g.student, a.answer_id, sub, a.key, a.correct])
        score, out_of, note = _scores(g, marks)
        message = "; ".join(m for m in (g.message, note) if m)
        summary[g.student] = {
            "score": score,
            "out_of": out_of,
            "status": g.status,
            "message": message,
        }
        (folder / "feedback" / f"{g.stem}.md").write_text(
            _feedback(g, score, out_of, assignment), encoding="utf-8"
        )
    with open(grades_file or folder / "grades.csv", "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["student", "answer_id", "submitted", "key", "correct"])
        w.writerows(rows)
    _write_csv(
        folder / "summary.csv",
        ["student", "score", "out_of", "status", "message"],
        [
            [s, _num(v["score"]), _num(v["out_of"]), v["status"], v["message"]]
            for s, v in summary.items()
        ],
    )
    written = []
    for g in grades:
        for w in g.written:
            mark, pts = marks.get((g.student, w.question_id), (None, 1.0))
            written.append([g.student, w.question_id, w.question, w.answer, _num(pts), _num(mark)])
    _write_csv(
        written_path, ["student", "question_id", "question", "answer", "out_of", "mark"], written
    )
    total = max((v["out_of"] for v in summary.values()), default=0)
    canvas = [["Points Possible", "", "", "", "", _num(total)]]
    moodle = []
    for g in grades:
        v = summary[g.student]
        f = _Fields(g.fields)
        canvas.append(
            [
                g.student,
                f.get("id") if f.id_is_lms else "",
                f.get("sisuserid"),
                f.get("sisloginid"),
                f.get("section"),
                _num(v["score"]),
            ]
        )
        email = f.get("email", "emailaddress") or (g.student if "@" in g.student else "")
        moodle.append(
            [g.student, email, f.get("idnumber"), _num(v["score"]), _moodle_feedback(g, v)]
        )
    _write_csv(
        folder / "canvas.csv",
        ["Student", "ID", "SIS User ID", "SIS Login ID", "Section", assignment],
        canvas,
    )
    _write_csv(
        folder / "moodle.csv",
        ["Student", "Email address", "ID number", assignment, "Feedback"],
        moodle,
    )
    return summary


def _moodle_feedback(g, v):
    text = v["status"] if not v["message"] else f"{v['status']}: {v['message']}"
    if v["score"] is not None:
        text = f"{_num(v['score'])}/{_num(v['out_of'])} ({text})"
    return text


class _Fields:
    """Roster columns by normalised header (``id`` counts only if it was not the student
    id column itself, i.e. when a ``student`` column exists beside it)."""

    def __init__(self, fields):
        self.fields = dict(fields)
        self.id_is_lms = "student" in self.fields or "studentid" in self.fields

    def get(self, *names):
        return next((self.fields[n] for n in names if self.fields.get(n)), "")
