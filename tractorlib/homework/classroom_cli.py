"""The ``assign`` and ``grade`` subcommands of ``python -m tractorlib`` (see
:mod:`~tractorlib.homework.classroom`).

The classroom needs nbformat and nbclient (the ``notebooks`` extra); this module imports
neither, so ``python -m tractorlib homework`` runs without them, and a classroom command
without them says what to install (the one function-level import: the optional
dependency's seam).
"""

from pathlib import Path

__all__ = ["add_commands"]


def _classroom():
    """The classroom module, or SystemExit naming what to install."""
    try:
        import nbclient  # noqa: F401

        from . import classroom
    except ImportError as err:
        raise SystemExit(
            f"{err.name} is needed for assign/grade: pip install 'tractorlib[notebooks]' "
            "(or nbformat nbclient ipykernel)"
        ) from None
    return classroom


def _assign_cmd(args):
    classroom = _classroom()
    try:
        meta = classroom.assign(
            args.roster, args.out, args.problems, args.assignment, not args.no_feedback, args.force
        )
    except classroom._HeldWork as err:  # its message speaks Python (force=True)
        raise err.for_cli() from None
    n = len(meta["students"])
    out = Path(args.out)
    if meta["backup"]:
        print(f"backed up the folder's previous contents to {meta['backup']}")
    print(
        f"{meta['assignment']}: {n} student notebook(s) in {out / 'students'}, "
        f"instructor notebooks in {out / 'instructor'}, key {out / 'answer_key.csv'}"
    )
    return 0


def _grade_cmd(args):
    classroom = _classroom()
    summary = classroom.grade(
        args.directory, args.key, args.submissions, args.timeout, jobs=args.jobs
    )
    report = Path(args.directory)
    print(
        f"grade book in {report}: grades.csv, summary.csv, written_answers.csv, canvas.csv, "
        "moodle.csv, feedback/, executed/"
    )
    return 0 if summary else 1


def add_commands(sub):
    """Add ``assign`` and ``grade`` to the CLI's subparsers."""
    a = sub.add_parser("assign", help="write one homework notebook per student (own variant)")
    a.add_argument(
        "--roster", required=True, help="CSV roster with a 'student' (or email, id) column"
    )
    a.add_argument("--out", required=True, help="output directory")
    a.add_argument("--problems", default=None, help="e.g. 14.4-14.7 or 14.1,14.3 (default all)")
    a.add_argument("--assignment", default=None, help="assignment name (part of the seed)")
    a.add_argument(
        "--no-feedback", action="store_true", help="check() records answers without marking them"
    )
    a.add_argument(
        "--force",
        action="store_true",
        help="write over a folder holding an assignment or notebooks (backed up beside it first)",
    )
    a.set_defaults(func=_assign_cmd)
    g = sub.add_parser("grade", help="execute returned notebooks and grade them against the key")
    g.add_argument("directory", help="the directory written by assign")
    g.add_argument("--key", default=None, help="answer_key.csv (default DIR/answer_key.csv)")
    g.add_argument(
        "--submissions", default=None, help="folder of returned notebooks (default DIR/students)"
    )
    g.add_argument("--timeout", type=float, default=60.0, help="time limit per notebook, s")
    g.add_argument("--jobs", type=int, default=1, help="notebooks graded at a time (default 1)")
    g.set_defaults(func=_grade_cmd)
