"""Classroom use: ``python -m tractorlib assign`` and ``python -m tractorlib grade``.

``assign --roster ROSTER.csv --out DIR [--problems 14.4-14.7] [--assignment NAME]
[--no-feedback]`` reads a CSV with a ``student`` column and writes

* ``DIR/students/<student>.ipynb`` -- the student's variant: statements and answer cells,
  no worked solutions, no answer values;
* ``DIR/instructor/<student>.ipynb`` -- the same variant with worked solutions and key;
* ``DIR/answer_key.csv`` -- columns ``student,answer_id,value,unit``;
* ``DIR/assignment.json`` -- assignment name, problems, feedback, students and seeds.

The seed is :func:`~tractorlib.homework.checking.seed_for` (sha256 of assignment and
student), so running ``assign`` again writes the same numbers.

``grade DIR [--key DIR/answer_key.csv] [--submissions DIR/students] [--timeout 60]``
executes each returned notebook with nbclient (errors allowed; a notebook that runs past
its time limit is stopped and graded on what ran), collects
every ``check(...)`` the notebook made (the session appends each one to a record file),
compares it with the key by the :func:`~tractorlib.homework.checking.check` rule and
writes ``DIR/grades.csv`` (``student,answer_id,submitted,key,correct``). A notebook whose
setup cell or statements were altered, whose answer cells were removed, or whose checks
ran under another variant is reported as TAMPERED and not graded (``correct`` empty).

Files that are missing, unreadable or malformed (the roster, ``assignment.json``, the
key, a returned notebook) raise :class:`~tractorlib.errors.DataFileError` naming the path
(a returned notebook that cannot be read is reported in the grades instead, so one broken
file does not stop the class); other bad arguments raise
:class:`~tractorlib.errors.InputError` naming the argument.

>>> safe_name("Ann O'Neil/2")
'Ann_O_Neil_2'
"""

from __future__ import annotations

import csv
import json
import math
import os
import re
import tempfile
import time
from pathlib import Path

from .. import _validate as _v
from ..errors import DataFileError, InputError

__all__ = ["assign", "grade", "add_commands", "safe_name", "grade_value", "TIMEOUT_RANGE"]

#: Time limit per notebook that ``grade`` accepts, s.
TIMEOUT_RANGE = (1.0, 3600.0)


def safe_name(student):
    """A file name for a student id."""
    from .checking import check_student

    return re.sub(r"[^A-Za-z0-9._-]+", "_", check_student(student)).strip("_") or "student"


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


def _read_roster(path):
    path = _path("roster", path)
    rows = _csv_rows(path, "roster", ["student"])
    students = [r["student"].strip() for r in rows if r["student"].strip()]
    if not students:
        raise DataFileError(
            path,
            "student",
            "at least one student id",
            message=f"{path}: the roster lists no student",
        )
    from .checking import check_student

    for k, s in enumerate(students):
        try:
            check_student(s)
        except InputError as err:
            raise DataFileError(
                path, "student", "student ids", message=f"{path}: student {k + 1}: {err}"
            ) from None
    if len(set(map(safe_name, students))) != len(students):
        raise DataFileError(
            path,
            "student",
            "unique ids",
            message=f"{path}: student ids must be unique (after making file names)",
        )
    return students


def assign(roster, out, problems=None, assignment=None, feedback=True):
    """Write the notebooks, the key and ``assignment.json`` (see the module notes).

    Parameters
    ----------
    roster : path -- CSV file with a ``student`` column (UTF-8)
    out : path -- output directory (created; must not be a file)
    problems : str or list of str, optional -- ``"14.4-14.7"``; default all
    assignment : str, optional -- the assignment name (part of every seed)
    feedback : bool

    Returns
    -------
    dict -- the contents of ``assignment.json``

    Raises
    ------
    DataFileError
        The roster is missing, unreadable or malformed (names the path).
    InputError
        Another argument is invalid (names it).
    """
    import nbformat

    from .checking import check_assignment, seed_for
    from .notebook import _problems, answer_ids, instructor_notebook, student_notebook
    from .variants import variant

    out = _path("out", out)
    if out.exists() and not out.is_dir():
        raise InputError("out", str(out), "a directory (this is a file)")
    feedback = _v.flag("feedback", feedback)
    problems = _problems(problems)
    if assignment is not None:
        assignment = check_assignment(assignment)
    students = _read_roster(roster)
    assignment = assignment or f"ch14-{problems[0]}-{problems[-1]}"
    (out / "students").mkdir(parents=True, exist_ok=True)
    (out / "instructor").mkdir(parents=True, exist_ok=True)
    meta = {
        "assignment": assignment,
        "problems": problems,
        "feedback": feedback,
        "students": {},
    }
    key_rows = []
    for s in students:
        seed = seed_for(s, assignment)
        v = variant(seed)
        name = safe_name(s) + ".ipynb"
        nbformat.write(student_notebook(s, assignment, problems, feedback), out / "students" / name)
        nbformat.write(
            instructor_notebook(s, assignment, problems, feedback), out / "instructor" / name
        )
        meta["students"][s] = {"seed": seed, "notebook": f"students/{name}"}
        for aid in (a for n in problems for a in answer_ids(n)):
            a = v.answers[aid]
            val = a.computed if isinstance(a.computed, (bool, str)) else repr(float(a.computed))
            key_rows.append({"student": s, "answer_id": aid, "value": val, "unit": a.unit})
    with open(out / "answer_key.csv", "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, ["student", "answer_id", "value", "unit"])
        w.writeheader()
        w.writerows(key_rows)
    (out / "assignment.json").write_text(json.dumps(meta, indent=2) + "\n", encoding="utf-8")
    return meta


def grade_value(answer_id, submitted, key):
    """Is ``submitted`` right for the key value (a string from answer_key.csv)?

    The rule of :func:`~tractorlib.homework.checking.check`: 1 % or the printed rounding.

    >>> grade_value("14.6a.Rf", 34.5, "34.178"), grade_value("14.4b.traction_sufficient", "no", "False")
    (True, True)
    """
    from .checking import _answer, _number, _verdict, tolerance
    from .variants import variant

    book = _answer(variant(None), answer_id)
    if not isinstance(key, str):
        raise InputError("key", _v._describe(key), "the key's value as text (from answer_key.csv)")
    if isinstance(book.computed, bool):
        return _verdict(submitted, True) is (key == "True")
    if isinstance(book.computed, str):
        return isinstance(submitted, str) and submitted.strip().lower() == key
    x = _number(submitted)
    try:
        k = float(key)
    except ValueError:
        raise InputError("key", key, f"a number for the numeric answer {answer_id}") from None
    if x is None or not math.isfinite(x) or not math.isfinite(k):
        return False
    return abs(x - k) <= tolerance(book, k) * (1 + 1e-9)


def _read_key(path):
    from .checking import _answer
    from .variants import variant

    key = {}
    book = variant(None)
    for k, r in enumerate(_csv_rows(path, "answer key", ["student", "answer_id", "value"]), 2):
        try:
            _answer(book, r["answer_id"])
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


def _execute(nb, record, timeout, workdir):
    """Run ``nb`` with the record file set; returns an error note or ''."""
    import nbformat
    from nbclient import NotebookClient
    from nbclient.exceptions import CellTimeoutError, DeadKernelError

    from .checking import RECORD_ENV

    first = nbformat.v4.new_code_cell(
        f"import os\nos.environ[{RECORD_ENV!r}] = {str(record)!r}", id="grader-record"
    )
    nb.cells.insert(0, first)
    client = NotebookClient(
        nb,
        timeout=int(math.ceil(timeout)),
        allow_errors=True,
        kernel_name="python3",
        resources={"metadata": {"path": str(workdir)}},
    )
    deadline = time.monotonic() + timeout
    try:
        with client.setup_kernel():
            for index, cell in enumerate(nb.cells):
                left = deadline - time.monotonic()
                if left <= 0:
                    raise CellTimeoutError("notebook time limit")
                client.timeout = max(1, int(math.ceil(left)))
                client.execute_cell(cell, index)
    except CellTimeoutError:
        return f"stopped at the time limit of {timeout:g} s"
    except DeadKernelError:
        return "stopped: the kernel died"
    errors = sum(
        1
        for c in nb.cells
        if c.cell_type == "code"
        and any(o.get("output_type") == "error" for o in c.get("outputs", []))
    )
    return f"{errors} cell(s) raised an error" if errors else ""


def grade(directory, key_path=None, submissions=None, timeout=60.0, out=None, echo=print):
    """Execute and grade every student's returned notebook; writes ``grades.csv``.

    Parameters
    ----------
    directory : path -- the directory written by :func:`assign`
    key_path : path, optional -- default ``directory/answer_key.csv``
    submissions : path, optional -- folder of returned notebooks (default
        ``directory/students``)
    timeout : float, s -- time limit per notebook, 1 ... 3600 s
    out : path, optional -- the grades file (default ``directory/grades.csv``)
    echo : callable -- called with one line per student (``print``; ``None``: silent)

    Returns
    -------
    dict student -> {"correct": int, "total": int, "no_answer": int, "status": str}

    Raises
    ------
    DataFileError
        ``assignment.json`` or the key is missing, unreadable or malformed (names the
        path). A returned notebook that cannot be read is graded 0 with the reason.
    InputError
        Another argument is invalid (names it).
    """

    from .checking import seed_for
    from .notebook import student_notebook

    directory = _path("directory", directory)
    if not directory.is_dir():
        raise DataFileError.not_found(
            directory, "assignment directory", "pass the directory written by assign"
        )
    timeout = _v.in_range("timeout", timeout, *TIMEOUT_RANGE, "s", scalar=True)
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
    out = _path("out", out) if out is not None else None
    rows, summary = [], {}
    for student, expected_key in key.items():
        info = meta["students"].get(student)
        ids = list(expected_key)
        path = subs / (safe_name(student) + ".ipynb")
        status, notes, submitted = "", [], {}
        if info is None or not path.exists():
            status = "no notebook returned" if info else "not in assignment.json"
        elif (nb := _read_notebook(path)) is None:
            status = f"unreadable notebook {path} (not a Jupyter notebook)"
        else:
            expected = student_notebook(
                student, meta["assignment"], meta["problems"], meta["feedback"]
            )
            notes = _tampering(nb, expected)
            with tempfile.TemporaryDirectory() as tmp:
                record = Path(tmp) / "record.jsonl"
                record.touch()
                t0 = time.perf_counter()
                run_note = _execute(nb, record, timeout, tmp)
                lines = record.read_text(encoding="utf-8").splitlines()
            seed = seed_for(student, meta["assignment"])
            for line in lines:
                r = json.loads(line)
                if r.get("seed") != seed or r.get("student") != student:
                    notes.append(f"checks ran under another variant ({r.get('student')!r})")
                    break
                submitted[r["id"]] = r["value"]  # the last check of an id counts
            if run_note:
                notes.append(run_note + f" after {time.perf_counter() - t0:.1f} s")
        tampered = any(
            "removed" in n or "changed" in n or "variant" in n or "no longer" in n for n in notes
        )
        n_ok = n_none = 0
        for aid in ids:
            sub = submitted.get(aid)
            ok = (
                ""
                if tampered
                else grade_value(aid, sub, expected_key[aid])
                if sub is not None
                else False
            )
            n_ok += ok is True
            n_none += sub is None
            rows.append(
                {
                    "student": student,
                    "answer_id": aid,
                    "submitted": "" if sub is None else sub,
                    "key": expected_key[aid],
                    "correct": ok,
                }
            )
        if tampered:
            status = "TAMPERED, not graded: " + "; ".join(notes)
        elif not status:
            status = "; ".join(notes)
        summary[student] = {
            "correct": n_ok,
            "total": len(ids),
            "no_answer": n_none,
            "status": status,
        }
        pct = "--" if tampered else f"{100 * n_ok / len(ids):.0f} %"
        line = f"{student}: {pct} ({n_ok}/{len(ids)} correct"
        line += f", {n_none} no answer)" if n_none else ")"
        echo(line + (f"  [{status}]" if status else ""))
    out = Path(out) if out else directory / "grades.csv"
    with open(out, "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, ["student", "answer_id", "submitted", "key", "correct"])
        w.writeheader()
        w.writerows(rows)
    return summary


def _silent(line):
    """``echo`` that prints nothing."""


def _read_notebook(path):
    """The returned notebook, or None if it cannot be read as one."""
    import nbformat

    try:
        return nbformat.read(path, as_version=4)
    except Exception:  # any malformed file: reported in the grades, never a traceback
        return None


def _need_jupyter():
    try:
        import nbclient  # noqa: F401
        import nbformat  # noqa: F401
    except ImportError as err:
        raise SystemExit(
            f"{err.name} is needed for assign/grade: pip install 'tractorlib[notebooks]' "
            "(or nbformat nbclient ipykernel)"
        ) from None


def _assign_cmd(args):
    _need_jupyter()
    meta = assign(args.roster, args.out, args.problems, args.assignment, not args.no_feedback)
    n = len(meta["students"])
    print(
        f"{meta['assignment']}: {n} student notebook(s) in {Path(args.out) / 'students'}, "
        f"instructor notebooks in {Path(args.out) / 'instructor'}, key {Path(args.out) / 'answer_key.csv'}"
    )
    return 0


def _grade_cmd(args):
    _need_jupyter()
    summary = grade(args.directory, args.key, args.submissions, args.timeout)
    return 0 if summary else 1


def add_commands(sub):
    """Add ``assign`` and ``grade`` to the CLI's subparsers."""
    a = sub.add_parser("assign", help="write one homework notebook per student (own variant)")
    a.add_argument("--roster", required=True, help="CSV with a 'student' column")
    a.add_argument("--out", required=True, help="output directory")
    a.add_argument("--problems", default=None, help="e.g. 14.4-14.7 or 14.1,14.3 (default all)")
    a.add_argument("--assignment", default=None, help="assignment name (part of the seed)")
    a.add_argument(
        "--no-feedback", action="store_true", help="check() records answers without marking them"
    )
    a.set_defaults(func=_assign_cmd)
    g = sub.add_parser("grade", help="execute returned notebooks and grade them against the key")
    g.add_argument("directory", help="the directory written by assign")
    g.add_argument("--key", default=None, help="answer_key.csv (default DIR/answer_key.csv)")
    g.add_argument(
        "--submissions", default=None, help="folder of returned notebooks (default DIR/students)"
    )
    g.add_argument("--timeout", type=float, default=60.0, help="time limit per notebook, s")
    g.set_defaults(func=_grade_cmd)
