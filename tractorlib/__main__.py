"""Command line.

* ``python -m tractorlib homework [--json] [--handbook-deflection] [--variant SEED]``
* ``python -m tractorlib assign --roster ROSTER.csv --out DIR [--problems 14.4-14.7]
  [--assignment NAME] [--no-feedback]``
* ``python -m tractorlib grade DIR [--key DIR/answer_key.csv] [--timeout S]``

A bad argument or a missing, unreadable or malformed file prints one line ``error: ...``
naming it (the library's :class:`~tractorlib.errors.InputError` or
:class:`~tractorlib.errors.DataFileError`) and exits with status 2, never a traceback.
"""

import argparse
import json
import sys

from .errors import DataFileError, InputError


def _fmt(x):
    if isinstance(x, bool) or isinstance(x, str):
        return str(x)
    return f"{x:.6g}"


def variant_homework(args):
    from .homework import variant

    v = variant(args.variant)
    if args.json:
        print(
            json.dumps(
                {"variant": v.seed, "inputs": v.inputs.as_dict(), "answers": v.rows()}, indent=2
            )
        )
        return 0
    rows = [("id", "computed", "unit")] + [
        (r["id"], _fmt(r["computed"]), r["unit"]) for r in v.rows()
    ]
    widths = [max(len(r[i]) for r in rows) for i in range(3)]
    print(f"variant {v.seed}: inputs")
    for k, val in v.inputs.as_dict().items():
        print(f"  {k} = {val}")
    print()
    for r in rows:
        print("  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip())
    return 0


def homework(args):
    from .homework import solve_all

    if args.variant is not None:
        return variant_homework(args)

    answers = solve_all(deflection="handbook" if args.handbook_deflection else None)
    if args.json:
        print(json.dumps([a.as_dict() for a in answers], indent=2))
    else:
        rows = [("id", "book", "computed", "unit", "rel diff", "ok")]
        for a in answers:
            rows.append(
                (
                    a.id,
                    _fmt(a.printed),
                    _fmt(a.computed),
                    a.unit,
                    f"{a.rel_diff:+.2e}" if a.is_numeric else "",
                    "yes" if a.within else "NO",
                )
            )
        widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
        for r in rows:
            print("  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip())
        bad = sum(not a.within for a in answers)
        print(
            f"\n{len(answers) - bad} of {len(answers)} answers within the book's printed rounding"
        )
    return 0 if all(a.within for a in answers) or args.handbook_deflection else 1


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="python -m tractorlib", description="tractorlib: Chapter 14 companion library"
    )
    sub = parser.add_subparsers(dest="command", required=True)
    hw = sub.add_parser("homework", help="every homework answer: book vs computed")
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
        help="a variant of the whole problem set: new data drawn from SEED, answers computed",
    )
    hw.set_defaults(func=homework)
    from .homework.classroom import add_commands

    add_commands(sub)
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except (InputError, DataFileError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
