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

>>> safe_name("Ann O'Neil/2")
'Ann_O_Neil_2'
"""

from __future__ import annotations

import csv
import json
import math
import re
import tempfile
import time
from pathlib import Path

__all__ = ["assign", "grade", "add_commands", "safe_name", "grade_value"]


def safe_name(student):
    """A file name for a student id."""
    return re.sub(r"[^A-Za-z0-9._-]+", "_", str(student)).strip("_") or "student"


def _read_roster(path):
    with open(path, newline="", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    if not rows or "student" not in rows[0]:
        raise SystemExit(f"{path}: a CSV with a 'student' column is needed")
    students = [r["student"].strip() for r in rows if r["student"].strip()]
    if len(set(map(safe_name, students))) != len(students):
        raise SystemExit(f"{path}: student ids must be unique (after making file names)")
    return students


def assign(roster, out, problems=None, assignment=None, feedback=True):
    """Write the notebooks, the key and ``assignment.json`` (see the module notes).

    Returns
    -------
    dict -- the contents of ``assignment.json``
    """
    import nbformat

    from .checking import seed_for
    from .notebook import answer_ids, instructor_notebook, parse_problems, student_notebook
    from .variants import variant

    out = Path(out)
    students = _read_roster(roster)
    problems = parse_problems(problems)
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
    from .checking import _verdict, tolerance
    from .variants import variant

    book = variant(None).answers[answer_id]
    if isinstance(book.computed, bool):
        return _verdict(submitted, True) is (key == "True")
    if isinstance(book.computed, str):
        return isinstance(submitted, str) and submitted.strip().lower() == key
    try:
        x, k = float(submitted), float(key)
    except (TypeError, ValueError):
        return False
    return math.isfinite(x) and abs(x - k) <= tolerance(book, k) * (1 + 1e-9)


def _read_key(path):
    key = {}
    with open(path, newline="", encoding="utf-8") as fh:
        for r in csv.DictReader(fh):
            key.setdefault(r["student"], {})[r["answer_id"]] = r["value"]
    return key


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

    Returns
    -------
    dict student -> {"correct": int, "total": int, "no_answer": int, "status": str}
    """
    import nbformat

    from .checking import seed_for
    from .notebook import student_notebook

    directory = Path(directory)
    meta = json.loads((directory / "assignment.json").read_text(encoding="utf-8"))
    key = _read_key(key_path or directory / "answer_key.csv")
    subs = Path(submissions) if submissions else directory / "students"
    rows, summary = [], {}
    for student, expected_key in key.items():
        info = meta["students"].get(student)
        ids = list(expected_key)
        path = subs / (safe_name(student) + ".ipynb")
        status, notes, submitted = "", [], {}
        if info is None or not path.exists():
            status = "no notebook returned" if info else "not in assignment.json"
        else:
            nb = nbformat.read(path, as_version=4)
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
