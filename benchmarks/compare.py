"""Old against new in one run: the benchmark scripts of two trees, alternately.

``python benchmarks/compare.py OLD [NEW] [--rounds N] [--bench solver,widgets,dynamics]
[--env NAME=VALUE ...]``

``OLD`` and ``NEW`` are each a folder holding a tractorlib tree or a git revision of this
repository (checked out for the run in a temporary worktree, removed afterwards). ``NEW``
defaults to this tree. Each round runs every named benchmark script once for each side,
in ABBA order (old first in odd rounds, new first in even ones) so that a machine getting
slower or faster during the run favours neither side; each side runs its *own* script
with its own tree first on ``PYTHONPATH``, with this interpreter. ``--env`` sets a
variable for both sides (e.g. ``PILLOW_BLOCKS_MAX=16`` to give both the same Pillow
memory reuse).

Prints ONE JSON object: ``{"old": ..., "new": ..., "rounds": N, "env": {...}, "rows":
[{"bench", "metric", "old", "new", "new/old"}, ...]}`` with the median of each numeric
metric over the rounds; times are "lower is better", except ``speedup_per_point``.
``make bench-compare OLD=<revision>`` runs it for this tree against ``<revision>``.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent.parent
BENCHES = ("solver", "widgets", "dynamics")


def flatten(obj, prefix=""):
    """(dotted key, float) for every number in a nested JSON object (booleans left out).

    >>> list(flatten({"a": 1, "b": {"c": 2.5, "d": True}, "e": "x"}))
    [('a', 1.0), ('b.c', 2.5)]
    """
    for key, val in obj.items():
        if isinstance(val, dict):
            yield from flatten(val, f"{prefix}{key}.")
        elif isinstance(val, (int, float)) and not isinstance(val, bool):
            yield prefix + key, float(val)


def table(samples):
    """Rows of medians and their ratio from ``{(bench, metric): {"old": [...], "new": [...]}}``.

    >>> table({("s", "t_ms"): {"old": [2.0, 4.0, 3.0], "new": [3.3, 3.0, 3.6]}})
    [{'bench': 's', 'metric': 't_ms', 'old': 3.0, 'new': 3.3, 'new/old': 1.1}]
    """
    rows = []
    for (bench, metric), sides in sorted(samples.items()):
        if not (sides.get("old") and sides.get("new")):
            continue
        old, new = statistics.median(sides["old"]), statistics.median(sides["new"])
        rows.append(
            {
                "bench": bench,
                "metric": metric,
                "old": round(old, 4),
                "new": round(new, 4),
                "new/old": round(new / old, 3) if old else None,
            }
        )
    return rows


def run_script(tree, bench, env):
    """The JSON object printed by ``<tree>/benchmarks/<bench>.py`` (its last JSON line)."""
    script = Path(tree) / "benchmarks" / f"{bench}.py"
    if not script.is_file():
        raise SystemExit(f"compare: {script} does not exist")
    full = dict(os.environ, PYTHONPATH=str(tree), MPLBACKEND="Agg", **env)
    out = subprocess.run(
        [sys.executable, str(script)],
        env=full,
        cwd=tempfile.gettempdir(),  # not either tree: only PYTHONPATH decides
        capture_output=True,
        text=True,
        check=False,
    )
    if out.returncode:
        raise SystemExit(f"compare: {script} failed (exit {out.returncode}):\n{out.stderr}")
    lines = [ln for ln in out.stdout.splitlines() if ln.lstrip().startswith("{")]
    if not lines:
        raise SystemExit(f"compare: {script} printed no JSON object")
    return json.loads(lines[-1])


@contextlib.contextmanager
def checkout(spec):
    """A folder holding tree ``spec``: the folder itself, or a temporary git worktree."""
    path = Path(spec)
    if path.is_dir():
        yield path.resolve()
        return
    with tempfile.TemporaryDirectory(prefix="tractorlib-compare-") as tmp:
        wt = Path(tmp) / "tree"
        made = subprocess.run(
            ["git", "-C", str(HERE), "worktree", "add", "--detach", str(wt), spec],
            capture_output=True,
            text=True,
            check=False,
        )
        if made.returncode:
            raise SystemExit(
                f"compare: {spec!r} is neither a folder nor a git revision of {HERE}:\n"
                + made.stderr
            )
        try:
            yield wt
        finally:
            subprocess.run(
                ["git", "-C", str(HERE), "worktree", "remove", "--force", str(wt)],
                capture_output=True,
                check=False,
            )


def compare(old, new, rounds, benches, env):
    """Medians over ``rounds`` ABBA rounds; see the module docstring."""
    samples = {}
    for r in range(rounds):
        order = [("old", old), ("new", new)] if r % 2 == 0 else [("new", new), ("old", old)]
        for bench in benches:
            for side, tree in order:
                for key, val in flatten(run_script(tree, bench, env)):
                    samples.setdefault((bench, key), {}).setdefault(side, []).append(val)
        print(f"compare: round {r + 1}/{rounds} done", file=sys.stderr, flush=True)
    return table(samples)


def _env(pair):
    name, sep, value = pair.partition("=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"--env takes NAME=VALUE, got {pair!r}")
    return name, value


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", help="folder or git revision of the old tree")
    ap.add_argument("new", nargs="?", default=str(HERE), help="default: this tree")
    ap.add_argument("--rounds", type=int, default=6, help="ABBA rounds (default 6)")
    ap.add_argument("--bench", default=",".join(BENCHES), help="comma-separated scripts")
    ap.add_argument("--env", type=_env, action="append", default=[], metavar="NAME=VALUE")
    args = ap.parse_args(argv)
    if args.rounds < 1:
        ap.error(f"--rounds = {args.rounds} is invalid: must be >= 1")
    benches = [b for b in args.bench.split(",") if b]
    env = dict(args.env)
    with checkout(args.old) as old, checkout(args.new) as new:
        rows = compare(old, new, args.rounds, benches, env)
    out = {"old": args.old, "new": args.new, "rounds": args.rounds, "env": env, "rows": rows}
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
