"""Command line.

* ``python -m tractorlib homework [--json] [--handbook-deflection]``: every answer, book
  versus computed, each marked ``ok``, ``fitted`` (a match by construction: the tyre
  deflection law was fitted to it) or ``NO``;
* ``python -m tractorlib homework --variant SEED [--problems 14.4-14.7] [--answers]
  [--notebook FILE [--force]] [--json]``: a personal problem set -- the statements in words with
  that variant's numbers and units and every datum they need, no answers unless
  ``--answers``; ``--notebook`` writes the personal self-study notebook (an existing
  file only with ``--force``, which keeps the old one as ``FILE.bak.ipynb``);
* ``python -m tractorlib assign --roster ROSTER.csv --out DIR [--problems 14.4-14.7]
  [--assignment NAME] [--no-feedback] [--force]``
* ``python -m tractorlib grade DIR [--key DIR/answer_key.csv] [--submissions FOLDER]
  [--timeout S] [--jobs N]``
* ``python -m tractorlib spec SHEET.toml [--gear N] [--pull KN] [--cone-index KPA]
  [--sensitivity]`` (a tractor from its spec sheet: :mod:`tractorlib.spec`)

A bad argument or a missing, unreadable or malformed file prints one line ``error: ...``
naming it (the library's :class:`~tractorlib.errors.InputError` or
:class:`~tractorlib.errors.DataFileError`) and exits with status 2, never a traceback.
"""

import argparse
import json
import sys
import textwrap
from pathlib import Path

from .errors import DataFileError, InputError
from .homework import problem_set, solve_all, variant
from .homework.classroom_cli import add_commands
from .spec import add_command as add_spec_command


def _fmt(x):
    if isinstance(x, bool) or isinstance(x, str):
        return str(x)
    return f"{x:.6g}"


def _answer_lines(v, ids):
    rows = [("id", "answer", "unit")] + [
        (aid, _fmt(v.answers[aid].computed), v.answers[aid].unit) for aid in ids
    ]
    widths = [max(len(r[i]) for r in rows) for i in range(3)]
    return ["  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in rows]


def problem_set_homework(args):
    """A personal problem set: the statements with the variant's numbers; the answers
    only with --answers; --notebook FILE writes the self-study notebook."""
    ps = problem_set(args.problems, args.variant)
    if args.force and not args.notebook:
        raise InputError("--force", "given", "only with --notebook FILE (it replaces FILE)")
    if args.notebook:
        from .homework.notebook import backup_name, personal_notebook

        old = Path(args.notebook)
        if old.suffix == ".ipynb" and old.exists():
            if not args.force:
                raise InputError(
                    "--notebook",
                    args.notebook,
                    "a file that does not exist yet; add --force to keep the old one as "
                    f"{backup_name(old).name} and write a new one",
                )
            backup = backup_name(old)
        personal_notebook(args.variant, args.notebook, problems=args.problems, force=args.force)
        print(f"wrote {args.notebook} (variant {args.variant})", file=sys.stderr)
        if old.suffix == ".ipynb" and args.force and backup.exists():
            print(f"the old {old.name} is kept as {backup}", file=sys.stderr)
        if not args.json and not args.answers:
            return 0
    v = variant(args.variant)
    if args.json:
        data = ps.as_dict()
        if args.answers:
            data["inputs"] = v.inputs.as_dict()
            data["answers"] = [r for r in v.rows() if r["id"] in ps.answer_ids]
        print(json.dumps(data, indent=2, ensure_ascii=False))
        return 0
    who = "the book's data" if v.seed is None else f"variant {v.seed}"
    print(f"Problems {', '.join(ps.numbers)} -- {who}\n")
    print(ps.text)
    if ps.assumptions:
        print("\nAssumed: " + " ".join(ps.assumptions))
    if args.answers:
        print("\nAnswers\n")
        print("\n".join(_answer_lines(v, ps.answer_ids)))
    else:
        print(
            "\nCheck an answer with tractorlib.homework.check(id, value, variant="
            f"{v.seed}); add --answers to print them."
        )
    return 0


def homework(args):
    named = (args.variant, args.problems, args.notebook)
    if any(x is not None for x in named) or args.answers or args.force:
        return problem_set_homework(args)

    answers = solve_all(deflection="handbook" if args.handbook_deflection else None)
    if args.json:
        print(json.dumps([a.as_dict() for a in answers], indent=2))
    else:
        rows = [("id", "book", "computed", "unit", "rel diff", "status")]
        for a in answers:
            rows.append(
                (
                    a.id,
                    _fmt(a.printed),
                    _fmt(a.computed),
                    a.unit,
                    f"{a.rel_diff:+.2e}" if a.is_numeric else "",
                    a.status,
                )
            )
        widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
        for r in rows:
            print("  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip())
        bad = sum(not a.within for a in answers)
        fitted = sum(a.within and a.by_construction for a in answers)
        print(
            f"\n{len(answers) - bad} of {len(answers)} answers within the book's printed rounding."
        )
        footnote = (
            f"fitted: {fitted} of them match by construction, not as checks. The tyre "
            "deflection law's two constants per tyre were fitted to the printed 14.6(a) "
            "TF_f, TF_r and 14.9(a) K_f, K_r (tractorlib/data/TIRE_DEFLECTION.md); the rest "
            "of 14.9 follows from those rates. 14.5(b), 14.6(b) and 14.7 are the "
            "independent checks of that calibration."
        )
        print(textwrap.fill(footnote, 90))
    return 0 if all(a.within for a in answers) or args.handbook_deflection else 1


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="python -m tractorlib", description="tractorlib: Chapter 14 companion library"
    )
    sub = parser.add_subparsers(dest="command", required=True)
    hw = sub.add_parser(
        "homework", help="every homework answer: book vs computed; or a personal problem set"
    )
    hw.add_argument("--json", action="store_true", help="print JSON (values in the book's units)")
    hw.add_argument(
        "--handbook-deflection",
        action="store_true",
        help="use the handbook-only tyre deflection law instead of the fitted one",
    )
    hw.add_argument(
        "--variant",
        type=int,
        default=None,
        metavar="SEED",
        help="a personal problem set: the statements with new data drawn from SEED "
        "(answers only with --answers)",
    )
    hw.add_argument(
        "--problems",
        default=None,
        metavar="SPEC",
        help="only these problems, e.g. 14.4-14.7 or 14.1,14.6 (default: all)",
    )
    hw.add_argument(
        "--answers", action="store_true", help="also print the answers of the problem set"
    )
    hw.add_argument(
        "--notebook",
        default=None,
        metavar="FILE",
        help="write the personal self-study notebook of --variant SEED to FILE",
    )
    hw.add_argument(
        "--force",
        action="store_true",
        help="with --notebook: replace an existing FILE, keeping the old one as "
        "FILE.bak.ipynb (.bak2, ... if that exists)",
    )
    hw.set_defaults(func=homework)
    add_commands(sub)
    add_spec_command(sub)
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except (InputError, DataFileError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
