"""Classroom use: ``python -m tractorlib assign`` and ``python -m tractorlib grade``.

``assign --roster ROSTER.csv --out DIR [--problems 14.4-14.7] [--assignment NAME]
[--no-feedback] [--force]`` reads a roster (any export of a class list:
:mod:`~tractorlib.homework.roster`) and writes

* ``DIR/students/<student>.ipynb`` -- the student's variant: statements, answer cells and
  written-answer cells, no worked solutions, no answer values;
* ``DIR/instructor/<student>.ipynb`` -- the same variant with worked solutions and key;
* ``DIR/answer_key.csv`` -- columns ``student,answer_id,value,unit``;
* ``DIR/assignment.json`` -- assignment name, problems, feedback, and per student the
  seed, the notebook, its sha256 and the roster's columns (for the LMS files).

The seed is :func:`~tractorlib.homework.checking.seed_for` (sha256 of assignment and
student), so running ``assign`` again writes the same numbers.

**Nothing lost.** ``assign`` refuses a folder that holds an assignment
(``assignment.json``) or any notebook, which may be returned work. With ``--force`` it
first copies the whole folder to ``DIR.backup-YYYYMMDDTHHMMSSZ`` beside it (UTC), then
writes the new assignment in place of ``students/`` and ``instructor/`` and removes the old
assignment's grade book (``grades.csv``, ``summary.csv``, ``written_answers.csv``, the LMS
files, ``feedback/``, ``executed/``, ``previous/``), so no old mark reaches the new grades.

``grade DIR [--key DIR/answer_key.csv] [--submissions DIR/students] [--timeout 60]
[--jobs N]`` finds each student's returned notebook in the submissions folder by the
matching rule of :mod:`~tractorlib.homework.roster` (``alice (1).ipynb``, ``Zoë Ng.ipynb``,
any case), executes a copy of it with nbclient in a temporary folder (errors allowed; a
notebook past its time limit is stopped and graded on what ran), collects every
``check(...)`` it made (the session appends each one to a record file), compares it with
the key by the :func:`~tractorlib.homework.checking.check` rule and writes the grade book
of :mod:`~tractorlib.homework.gradebook` beside ``grades.csv``. A submission is only read:
``grade`` never writes to the submissions folder; run again, it first copies the earlier
grade book to ``previous/<UTC time>/``. ``--jobs N`` runs N notebooks at a time.
The console gets one line per student (the kernels' own logs go to a file in the
temporary folder), then the returned files that match no student with the names
expected.

A notebook whose set-up cell or statements were altered, whose answer cells were removed,
or whose checks ran under another variant is ``tampered`` and not scored. The notebook
handed out, returned byte for byte unchanged, counts as ``missing``.

Files that are missing, unreadable or malformed (the roster, ``assignment.json``, the
key) raise :class:`~tractorlib.errors.DataFileError` naming the path (a returned notebook
that cannot be read is graded ``error`` instead, so one broken file does not stop the
class); other bad arguments raise :class:`~tractorlib.errors.InputError` naming the
argument.

>>> safe_name("Ann O'Neil/2"), safe_name("Zoë Ng")
('Ann_O_Neil_2', 'Zoë_Ng')
"""

from __future__ import annotations

import csv
import datetime
import difflib
import hashlib
import json
import math
import os
import shutil
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from types import MappingProxyType

import nbformat
from nbclient import NotebookClient
from nbclient.exceptions import CellTimeoutError, DeadKernelError

from .. import _validate as _v
from ..errors import DataFileError, InputError
from .checking import RECORD_ENV, check, check_assignment, seed_for, tolerance
from .core import as_number, as_verdict
from .gradebook import (
    WRITTEN_QUESTIONS,
    AnswerGrade,
    StudentGrade,
    WrittenAnswer,
    write_gradebook,
)
from .notebook import answer_ids, instructor_notebook, parse_problems, student_notebook
from .problem_sets import problem_set
from .roster import file_stem, match_submissions, read_roster
from .variants import variant

__all__ = [
    "assign",
    "grade",
    "safe_name",
    "grade_value",
    "written_cells",
    "TIMEOUT_RANGE",
    "JOBS_RANGE",
]

#: Time limit per notebook that ``grade`` accepts, s.
TIMEOUT_RANGE = (1.0, 3600.0)
#: Notebooks ``grade`` runs at a time.
JOBS_RANGE = (1, 64)


def safe_name(student):
    """The notebook file name (without ``.ipynb``) of a student id: see
    :func:`~tractorlib.homework.roster.file_stem`."""
    return file_stem(student)


def _path(name, value):
    """A path argument (text or path-like) as a Path."""
    if isinstance(value, (str, os.PathLike)) and str(value).strip():
        return Path(value)
    raise InputError(name, _v._describe(value), "a path (text or a pathlib.Path)")


def _read_text(path, what, hint=""):
    """The UTF-8 text of ``path``, or a DataFileError naming it."""
    if not path.is_file():
        raise DataFileError.not_found(path, what, hint)
    try:
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise DataFileError(
            path, "(file)", "UTF-8 text", message=f"{path}: {what} is not UTF-8 text"
        ) from None
    except OSError as err:
        raise DataFileError(
            path,
            "(file)",
            "a readable file",
            message=f"{path}: cannot read the {what}: {err.strerror}",
        ) from None


def _csv_rows(path, what, columns):
    text = _read_text(path, what)
    try:
        rows = list(csv.DictReader(text.splitlines()))
    except csv.Error as err:
        raise DataFileError(
            path, "(file)", "a CSV file", message=f"{path}: {what} is not valid CSV ({err})"
        ) from None
    missing = [c for c in columns if not rows or c not in rows[0]]
    if missing:
        raise DataFileError(
            path,
            "(header)",
            "columns " + ", ".join(columns),
            message=f"{path}: {what} needs the column(s) {', '.join(map(repr, missing))} and one row or more",
        )
    for k, r in enumerate(rows, start=2):
        if any(r.get(c) is None for c in columns):
            raise DataFileError(
                path,
                f"line {k}",
                "a value in every column",
                message=f"{path}: line {k} of the {what} has missing values",
            )
    return rows


def _read_key(path):
    key = {}
    for k, r in enumerate(_csv_rows(path, "answer key", ["student", "answer_id", "value"]), 2):
        try:
            _book_answer(r["answer_id"])
        except InputError:
            raise DataFileError(
                path,
                f"line {k}",
                "an answer id",
                message=f"{path}: line {k}: no answer {r['answer_id']!r}",
            ) from None
        key.setdefault(r["student"], {})[r["answer_id"]] = r["value"]
    return key


def _read_meta(directory):
    path = directory / "assignment.json"
    hint = "pass the directory written by 'python -m tractorlib assign'"
    text = _read_text(path, "assignment file", hint)
    try:
        meta = json.loads(text)
    except json.JSONDecodeError as err:
        raise DataFileError(
            path, "(file)", "JSON", message=f"{path}: not valid JSON ({err.msg}, line {err.lineno})"
        ) from None
    ok = isinstance(meta, dict) and isinstance(meta.get("assignment"), str)
    ok = ok and isinstance(meta.get("problems"), list) and isinstance(meta.get("students"), dict)
    if not ok or not isinstance(meta.get("feedback"), bool):
        raise DataFileError(
            path,
            "(file)",
            "keys assignment, problems, feedback, students",
            message=f"{path}: expected the keys 'assignment', 'problems', 'feedback' and 'students' written by assign",
        )
    return meta


def _tampering(nb, expected):
    """What was changed in ``nb`` against the generated ``expected`` notebook."""
    got = {c.get("id"): c for c in nb.cells}
    problems = []
    for c in expected.cells:
        role = c.metadata["tractorlib"]["role"]
        if role not in ("setup", "statement", "answer"):
            continue
        mine = got.get(c["id"])
        if mine is None:
            problems.append(f"cell {c['id']} removed")
        elif role in ("setup", "statement") and mine.source.strip() != c.source.strip():
            problems.append(f"cell {c['id']} changed")
        elif role == "answer":
            aid = c.metadata["tractorlib"]["answer_id"]
            if f'check("{aid}"' not in mine.source and f"check('{aid}'" not in mine.source:
                problems.append(f"cell {c['id']} no longer checks {aid}")
    return problems


def _read_notebook(path):
    """The returned notebook, or None if it cannot be read as one."""
    try:
        return nbformat.read(path, as_version=4)
    except Exception:  # any malformed file: reported in the grades, never a traceback
        return None


def _sha256(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _problem_list(problems):
    if problems is None or isinstance(problems, str):
        return parse_problems(problems)
    if not isinstance(problems, (list, tuple)) or not all(isinstance(p, str) for p in problems):
        raise InputError(
            "problems",
            _v._describe(problems),
            "problems of 14.1 ... 14.11 such as '14.4-14.7' or '14.1,14.3' (or a list of them)",
        )
    return parse_problems(",".join(problems))


def written_cells(nb, problems):
    """Add a written-answer cell for each question of
    :data:`~tractorlib.homework.gradebook.WRITTEN_QUESTIONS` in ``problems`` (after the
    problem's last answer cell); returns ``nb``. ``grade`` collects what the student
    writes there.

    Parameters
    ----------
    nb : nbformat.NotebookNode -- a notebook of
        :func:`~tractorlib.homework.notebook.student_notebook` (or the instructor's)
    problems : list of str -- its problems

    >>> nb = written_cells(student_notebook("alice", "hw", "14.7"), ["14.7"])
    >>> [c.metadata["tractorlib"]["role"] for c in nb.cells if "written" in c.get("id")]
    ['written-question', 'written']
    """
    if not isinstance(nb, nbformat.NotebookNode) or not isinstance(nb.get("cells"), list):
        raise InputError("nb", _v._describe(nb), "a notebook (nbformat.NotebookNode)")
    problems = _problem_list(problems)
    for number in problems:
        for qid, question in WRITTEN_QUESTIONS.get(number, ()):
            cid = "written-" + qid.replace(".", "_")
            if any(c.get("id") in (cid, cid + "-question") for c in nb.cells):
                continue
            ask = nbformat.v4.new_markdown_cell(
                f"**Written answer ({qid}).** {question} Write your answer in the next "
                "cell (double-click it); it is marked by hand.",
                id=cid + "-question",
            )
            ask.metadata["tractorlib"] = {"role": "written-question", "question_id": qid}
            cell = nbformat.v4.new_markdown_cell(_WRITTEN_PLACEHOLDER, id=cid)
            cell.metadata["tractorlib"] = {"role": "written", "question_id": qid}
            at = _after_problem(nb, number)
            nb.cells[at:at] = [ask, cell]
    return nb


_WRITTEN_PLACEHOLDER = "*Your answer here.*"


def _after_problem(nb, number):
    """Index after the last answer cell of problem ``number`` (or its statement; or the end)."""
    mine = set(answer_ids(number))
    last = None
    for k, c in enumerate(nb.cells):
        meta = c.metadata.get("tractorlib", {})
        if meta.get("answer_id") in mine or c.get("id") == "statement-" + number.replace(".", "_"):
            last = k
    return len(nb.cells) if last is None else last + 1


def _collect_written(nb, problems):
    by_id = {c.get("id"): c for c in nb.cells}
    out = []
    for number in problems:
        for qid, question in WRITTEN_QUESTIONS.get(number, ()):
            cell = by_id.get("written-" + qid.replace(".", "_"))
            text = "" if cell is None else cell.source.strip()
            out.append(WrittenAnswer(qid, question, "" if text == _WRITTEN_PLACEHOLDER else text))
    return out


def _held_work(out):
    """What in ``out`` could be an assignment or returned work (relative paths)."""
    if not out.is_dir():
        return []
    held = [p for p in out.rglob("*") if p.is_file() and p.suffix.lower() == ".ipynb"]
    held += [out / n for n in ("assignment.json", "answer_key.csv") if (out / n).is_file()]
    return sorted(str(p.relative_to(out)) for p in held)


class _HeldWork(InputError):
    """:func:`assign` refuses a folder that holds an assignment or returned work.

    The message speaks Python (``force=True``); :meth:`for_cli` gives the same refusal in
    the command line's words (``--out``, ``--force``).
    """

    def __init__(self, out, held, name="out", remedy="pass force=True"):
        self.out, self.held = out, tuple(held)
        shown = ", ".join(held[:5]) + (f" and {len(held) - 5} more" if len(held) > 5 else "")
        super().__init__(
            name,
            str(out),
            f"a folder without an assignment or returned work; it holds {shown}. Grade or "
            f"move them first, or {remedy} to back the folder up beside it and write the "
            "new assignment",
        )

    def for_cli(self):
        """The same refusal, worded for ``python -m tractorlib assign``."""
        return _HeldWork(self.out, list(self.held), "--out", "add --force")


def _backup(out):
    out = out.resolve()
    stamp = datetime.datetime.now(datetime.UTC).strftime("%Y%m%dT%H%M%SZ")
    target = out.with_name(f"{out.name}.backup-{stamp}")
    k = 1
    while target.exists():
        k += 1
        target = out.with_name(f"{out.name}.backup-{stamp}-{k}")
    shutil.copytree(out, target, symlinks=True)
    return target


def assign(roster, out, problems=None, assignment=None, feedback=True, force=False):
    """Write the notebooks, the key and ``assignment.json`` (see the module notes).

    Parameters
    ----------
    roster : path -- CSV roster (:func:`~tractorlib.homework.roster.read_roster`)
    out : path -- output directory (created; must not be a file)
    problems : str or list of str, optional -- ``"14.4-14.7"``; default all
    assignment : str, optional -- the assignment name (part of every seed)
    feedback : bool
    force : bool -- write over a folder that holds an assignment or notebooks, after
        copying it to ``<out>.backup-<UTC time>`` beside it

    Returns
    -------
    dict -- the contents of ``assignment.json``, and ``"backup"``: the backup folder
    (or None)

    Raises
    ------
    DataFileError
        The roster is missing, unreadable or malformed (names the path).
    InputError
        Another argument is invalid (names it), or ``out`` holds an assignment or
        notebooks and ``force`` is not set (lists them).
    """
    out = _path("out", out)
    if out.exists() and not out.is_dir():
        raise InputError("out", str(out), "a directory (this is a file)")
    feedback = _v.flag("feedback", feedback)
    force = _v.flag("force", force)
    problems = _problem_list(problems)
    if assignment is not None:
        assignment = check_assignment(assignment)
    problem_set(problems, None)  # refuses a set that is not self-contained, before writing
    students = read_roster(_path("roster", roster))
    assignment = assignment or f"ch14-{problems[0]}-{problems[-1]}"
    held = _held_work(out)
    backup = None
    if held and not force:
        raise _HeldWork(out, held)
    if held:
        backup = _backup(out)
        # the old assignment's grade book goes too (it is in the backup): its written marks
        # would otherwise be merged into the new assignment's grades
        for sub in ("students", "instructor", "feedback", "executed", "previous"):
            shutil.rmtree(out / sub, ignore_errors=True)
        for name in ("grades.csv", *_BOOK_FILES):
            (out / name).unlink(missing_ok=True)
    (out / "students").mkdir(parents=True, exist_ok=True)
    (out / "instructor").mkdir(parents=True, exist_ok=True)
    meta = {"assignment": assignment, "problems": problems, "feedback": feedback, "students": {}}
    key_rows = []
    for st in students:
        s = st.id
        seed = seed_for(s, assignment)
        v = variant(seed)
        name = safe_name(s) + ".ipynb"
        nb = written_cells(student_notebook(s, assignment, problems, feedback), problems)
        nbformat.write(nb, out / "students" / name)
        inst = written_cells(instructor_notebook(s, assignment, problems, feedback), problems)
        nbformat.write(inst, out / "instructor" / name)
        meta["students"][s] = {
            "seed": seed,
            "notebook": f"students/{name}",
            "sha256": _sha256(out / "students" / name),
            "fields": dict(st.fields),
        }
        for aid in (a for n in problems for a in answer_ids(n)):
            a = v.answers[aid]
            val = a.computed if isinstance(a.computed, (bool, str)) else repr(float(a.computed))
            key_rows.append({"student": s, "answer_id": aid, "value": val, "unit": a.unit})
    with open(out / "answer_key.csv", "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, ["student", "answer_id", "value", "unit"])
        w.writeheader()
        w.writerows(key_rows)
    text = json.dumps(meta, indent=2, ensure_ascii=False) + "\n"
    (out / "assignment.json").write_text(text, encoding="utf-8")
    return {**meta, "backup": None if backup is None else str(backup)}


def _book_answer(answer_id):
    """The book's Answer ``answer_id``, or an InputError naming the nearest ids."""
    answers = variant(None).answers
    if not isinstance(answer_id, str):
        raise InputError("answer_id", _v._describe(answer_id), "an answer id such as '14.6a.Rf'")
    if answer_id not in answers:
        near = difflib.get_close_matches(answer_id, list(answers), n=3, cutoff=0.5)
        hint = f" (did you mean {', '.join(map(repr, near))}?)" if near else ""
        raise InputError("answer_id", answer_id, "an answer id such as '14.6a.Rf'" + hint)
    return answers[answer_id]


def grade_value(answer_id, submitted, key):
    """Is ``submitted`` right for the key value (a string from answer_key.csv)?

    The rule of :func:`~tractorlib.homework.checking.check`, by the same functions
    (:func:`~tractorlib.homework.checking.tolerance`, :func:`~tractorlib.homework.core.as_number`,
    :func:`~tractorlib.homework.core.as_verdict`): 1 % or the printed rounding; a yes/no
    answer as ``True``/``False`` or "yes"/"no"; a word in any case; a number given as text
    is wrong, as in ``check``; for the book's own data the printed answer counts too.

    >>> grade_value("14.6a.Rf", 34.5, "34.178"), grade_value("14.4b.traction_sufficient", "no", "False")
    (True, True)
    """
    book = _book_answer(answer_id)
    if not isinstance(key, str):
        raise InputError("key", _v._describe(key), "the key's value as text (from answer_key.csv)")
    if isinstance(book.computed, (bool, str)):
        if isinstance(book.computed, bool):
            if key not in ("True", "False"):
                raise InputError("key", key, f"True or False for the yes/no answer {answer_id}")
            expected = key == "True"
        else:
            expected = key.strip().lower()
        got = as_verdict(submitted, expected)
        return got is not None and got == expected
    x = as_number(submitted)
    try:
        k = float(key)
    except ValueError:
        raise InputError("key", key, f"a number for the numeric answer {answer_id}") from None
    if x is None or not math.isfinite(x) or not math.isfinite(k):
        return False
    if abs(x - k) <= tolerance(book, k) * (1 + 1e-9):
        return True
    # the book's own data (the key is the book's value): its printed answer counts too
    return k == float(book.computed) and abs(x - book.printed_value) <= book.abs_tol * (1 + 1e-9)


def _kernel_env(record):
    env = dict(os.environ)
    env[RECORD_ENV] = str(record)
    env.pop("JPY_SESSION_NAME", None)
    return env


def _execute(nb, record, timeout, workdir, own):
    """Run ``nb`` in a fresh kernel started in ``workdir`` (IPC transport, sockets and log
    in the grader's folder ``own``) with the record file set; returns (status, note):
    ("", "") when it ran to the end."""
    client = NotebookClient(
        nb,
        timeout=int(math.ceil(timeout)),
        allow_errors=True,
        kernel_name="python3",
        resources={"metadata": {"path": str(workdir)}},
    )
    client.km = client.create_kernel_manager()
    client.km.transport = "ipc"  # no "running over TCP without encryption" warning
    client.km.ip = str(Path(own) / "kernel-ipc")
    deadline = time.monotonic() + timeout
    with open(Path(own) / "kernel.log", "w", encoding="utf-8") as log:
        try:
            with client.setup_kernel(env=_kernel_env(record), stdout=log, stderr=log):
                for index, cell in enumerate(nb.cells):
                    left = deadline - time.monotonic()
                    if left <= 0:
                        raise CellTimeoutError("notebook time limit")
                    client.timeout = max(1, int(math.ceil(left)))
                    client.execute_cell(cell, index)
        except CellTimeoutError:
            return "timed_out", f"stopped at the time limit of {timeout:g} s"
        except DeadKernelError:
            return "error", "stopped: the kernel died"
        except Exception as err:  # a kernel that cannot start: reported, never a traceback
            return "error", f"could not run the notebook ({type(err).__name__}: {err})"
    bad = [
        k
        for k, c in enumerate(nb.cells, start=1)
        if c.cell_type == "code"
        and any(o.get("output_type") == "error" for o in c.get("outputs", []))
    ]
    if bad:
        return "error", f"{len(bad)} cell(s) raised an error (cell {', '.join(map(str, bad))})"
    return "", ""


def _hint(aid, value, seed):
    """The feedback of the public check for a wrong answer: its hint, else its message."""
    try:
        res = check(aid, value, variant=seed)
    except InputError:
        return ""
    if res.correct:
        return ""
    return res.hint or res.message.split(": ", 1)[-1]


def _grade_one(student, info, ids, key, meta, paths, timeout, executed_dir, directory=None):
    """Grade one student (runs in a worker thread); returns a StudentGrade. Whatever goes
    wrong with one student's files is that student's ``error``, never the class's."""
    try:
        return _grade_student(
            student, info, ids, key, meta, paths, timeout, executed_dir, directory
        )
    except (OSError, ValueError, KeyError, TypeError) as err:
        what = f"{type(err).__name__}: {err}"
        answers = tuple(
            AnswerGrade(a, None, key[a], variant(None).answers[a].unit, False) for a in ids
        )
        return StudentGrade(
            student, safe_name(student), "error", f"could not be graded ({what})", answers
        )


def _handed_out(directory, info):
    """The notebook ``assign`` handed out (``students/<name>.ipynb``, its sha256 as in
    ``assignment.json``), or None when it is gone or changed."""
    if directory is None or not info or not info.get("notebook") or not info.get("sha256"):
        return None
    path = Path(directory) / info["notebook"]
    if not path.is_file() or _sha256(path) != info["sha256"]:
        return None
    return _read_notebook(path)


def _grade_student(student, info, ids, key, meta, paths, timeout, executed_dir, directory=None):
    stem = safe_name(student)
    fields = MappingProxyType(dict((info or {}).get("fields", {})))
    problems = meta["problems"]
    seed = seed_for(student, meta["assignment"])
    expected_name = stem + ".ipynb"
    status, notes, submitted = "", [], {}
    written = tuple(
        WrittenAnswer(qid, q, "") for n in problems for qid, q in WRITTEN_QUESTIONS.get(n, ())
    )
    path = paths[0] if paths else None
    if len(paths) > 1:
        notes.append(f"graded {path.name}; also returned: {', '.join(p.name for p in paths[1:])}")
    if executed_dir is not None:
        (executed_dir / expected_name).unlink(missing_ok=True)  # no stale copy of a past run
    if info is None:
        status = "error"
        notes.insert(0, "in the key but not in assignment.json")
    elif path is None:
        status = "missing"
        notes.insert(0, f"no notebook returned (expected {expected_name})")
    elif info.get("sha256") and _sha256(path) == info["sha256"]:
        status = "missing"
        notes.insert(0, f"{path.name} is the notebook handed out, unchanged")
    elif (nb := _read_notebook(path)) is None:
        status = "error"
        notes.insert(0, f"unreadable notebook {path.name} (not a Jupyter notebook)")
    else:
        # the notebook handed out is the reference (a library upgrade between assign and
        # grade that rewords a statement is no tampering); regenerated if it is gone
        expected = _handed_out(directory, info) or written_cells(
            student_notebook(student, meta["assignment"], problems, meta["feedback"]), problems
        )
        tampered = _tampering(nb, expected)
        written = tuple(_collect_written(nb, problems))
        with tempfile.TemporaryDirectory(prefix="tractorlib-grade-") as tmp:
            work, own = Path(tmp) / "work", Path(tmp) / "grader"
            work.mkdir()
            own.mkdir()
            record = own / "record.jsonl"
            record.touch()
            run_status, run_note = _execute(nb, record, timeout, work, own)
            try:
                lines = record.read_text(encoding="utf-8").splitlines()
            except (OSError, UnicodeDecodeError):
                lines = []
                run_status, run_note = "error", "the record of the checks was removed"
        if executed_dir is not None:
            nbformat.write(nb, executed_dir / expected_name)
        for line in lines:
            try:
                r = json.loads(line)
            except json.JSONDecodeError:
                continue
            if r.get("seed") != seed or r.get("student") != student:
                tampered.append(f"checks ran under another variant ({r.get('student')!r})")
                break
            submitted[r.get("id")] = r.get("value")  # the last check of an id counts
        if run_note:
            notes.append(run_note)
        if tampered:
            status = "tampered"
            notes = ["not graded: " + "; ".join(tampered)] + notes
        else:
            status = run_status or "graded"
            if run_status:
                notes.append("graded on the checks that ran")
    answers = []
    for aid in ids:
        sub = submitted.get(aid)
        if status == "tampered":
            ok = ""
        else:
            ok = grade_value(aid, sub, key[aid]) if sub is not None else False
        fb = _hint(aid, sub, seed) if sub is not None and ok is False else ""
        unit = variant(None).answers[aid].unit
        answers.append(AnswerGrade(aid, sub, key[aid], unit, ok, fb))
    blank = sum(a.submitted is None for a in answers)
    if blank and status in ("graded", "timed_out", "error"):
        notes.append(f"{blank} of {len(answers)} answers not given")
    return StudentGrade(student, stem, status, "; ".join(notes), tuple(answers), written, fields)


def grade(directory, key_path=None, submissions=None, timeout=60.0, out=None, echo=print, jobs=1):
    """Execute and grade every student's returned notebook; writes the grade book.

    Parameters
    ----------
    directory : path -- the directory written by :func:`assign`
    key_path : path, optional -- default ``directory/answer_key.csv``
    submissions : path, optional -- folder of returned notebooks (default
        ``directory/students``); only read
    timeout : float, s -- time limit per notebook, 1 ... 3600 s
    out : path, optional -- the grades file (default ``directory/grades.csv``); the rest
        of the grade book (:mod:`~tractorlib.homework.gradebook`) goes beside it
    echo : callable -- called with one line per student (``print``; ``None``: silent)
    jobs : int -- notebooks run at a time, 1 ... 64

    Returns
    -------
    dict student -> {"correct", "total", "no_answer", "score", "out_of", "status",
    "message"}; ``status`` is one of :data:`~tractorlib.homework.gradebook.STATUSES`.
    The returned files that belong to no student are listed on the console and in
    ``unmatched.txt`` beside ``grades.csv``, with the names expected. Run again, it first
    copies the earlier grade book to ``previous/<UTC time>/`` beside it (and says so), then
    writes the new one; the marks of ``written_answers.csv`` are carried over.

    Raises
    ------
    DataFileError
        ``assignment.json``, the key or ``written_answers.csv`` is missing, unreadable or
        malformed (names the path). A returned notebook that cannot be read is graded
        ``error`` with the reason.
    InputError
        Another argument is invalid (names it).
    """
    directory = _path("directory", directory)
    if not directory.is_dir():
        raise DataFileError.not_found(
            directory, "assignment directory", "pass the directory written by assign"
        )
    timeout = _v.in_range("timeout", timeout, *TIMEOUT_RANGE, "s", scalar=True)
    jobs = _v.integer("jobs", jobs, *JOBS_RANGE)
    if echo is None:
        echo = _silent
    elif not callable(echo):
        raise InputError("echo", _v._describe(echo), "a function of one line (or None)")
    meta = _read_meta(directory)
    key = _read_key(
        _path("key_path", key_path) if key_path is not None else directory / "answer_key.csv"
    )
    subs = _path("submissions", submissions) if submissions is not None else directory / "students"
    if not subs.is_dir():
        raise DataFileError.not_found(subs, "folder of returned notebooks")
    out = _path("out", out) if out is not None else directory / "grades.csv"
    report = out.parent
    report.mkdir(parents=True, exist_ok=True)
    kept = _keep_previous(report, out)
    if kept is not None:
        echo(f"the previous grade book is kept in {kept}")
    executed = report / "executed"
    executed.mkdir(exist_ok=True)
    if executed.resolve() == subs.resolve():
        raise InputError("submissions", str(subs), "a folder other than the executed copies'")
    found, unmatched = match_submissions(list(key), subs)
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = [
            pool.submit(
                _grade_one,
                s,
                meta["students"].get(s),
                list(k),
                k,
                meta,
                found.get(s, []),
                timeout,
                executed,
                directory,
            )
            for s, k in key.items()
        ]
        grades = []
        for f in futures:  # roster order, each line as soon as that student is done
            g = f.result()
            grades.append(g)
            echo(_line(g))
    book = write_gradebook(report, meta["assignment"], grades, out)
    listing = report / "unmatched.txt"
    listing.unlink(missing_ok=True)
    if unmatched:
        listing.write_text(
            "".join(p.name + "\n" for p in unmatched)
            + "\nnames expected:\n"
            + "".join(safe_name(s) + ".ipynb\n" for s in key),
            encoding="utf-8",
        )
        names = ", ".join(safe_name(s) + ".ipynb" for s in list(key)[:30])
        more = f" and {len(key) - 30} more" if len(key) > 30 else ""
        echo(
            f"not graded, matching no student: {', '.join(p.name for p in unmatched)} "
            f"(names expected: {names}{more})"
        )
    summary = {}
    for g in grades:
        summary[g.student] = {
            "correct": g.correct,
            "total": len(g.answers),
            "no_answer": g.no_answer,
            **book[g.student],
        }
    return summary


#: the files of a grade book (beside the grades file), kept by a second ``grade``
_BOOK_FILES = ("summary.csv", "written_answers.csv", "canvas.csv", "moodle.csv", "unmatched.txt")


def _keep_previous(report, out):
    """Copy an earlier run's grade book to ``report/previous/<UTC time>/`` (None if none).

    A second ``grade`` rewrites ``grades.csv``, the summary, the LMS files, the feedback
    and the executed copies; the marks of ``written_answers.csv`` are carried into the new
    book, and this copy keeps the earlier book as it was (a resubmission or a changed key
    would otherwise leave no trace of the first grades).
    """
    if not out.is_file() and not (report / "summary.csv").is_file():
        return None
    stamp = datetime.datetime.now(datetime.UTC).strftime("%Y%m%dT%H%M%SZ")
    target, k = report / "previous" / stamp, 1
    while target.exists():
        k += 1
        target = report / "previous" / f"{stamp}-{k}"
    target.mkdir(parents=True)
    for name in (out.name, *_BOOK_FILES):
        if (report / name).is_file():
            shutil.copy2(report / name, target / name)
    for sub in ("feedback", "executed"):
        if (report / sub).is_dir():
            shutil.copytree(report / sub, target / sub)
    return target


def _line(g):
    if g.status == "tampered":
        score = "not scored"
    elif g.status == "missing":
        score = f"0/{len(g.answers)}"
    else:
        score = f"{g.correct}/{len(g.answers)} correct"
        score += f", {g.no_answer} no answer" if g.no_answer else ""
    return f"{g.student}: {g.status}, {score}" + (f"  [{g.message}]" if g.message else "")


def _silent(line):
    """``echo`` that prints nothing."""
