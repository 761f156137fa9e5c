"""Benchmark of ``python -m tractorlib grade``: seconds per returned notebook.

Assigns the whole problem set (14.1-14.11, 55 answers) to a class of N students
(default 8), fills every answer with the key's value (what a right notebook checks, each
in its own kernel), and grades the class with ``--jobs 1`` and ``--jobs 2`` (the same
``grade`` function the command line calls, printing nothing). Prints one JSON object:
seconds per notebook for each, the projected seconds for a class of 30 at ``--jobs 2``
(target <= 120 s on a 2-core machine), the load average before and after, and the
number of cores.

    python benchmarks/grading.py [--students 8]
"""

import argparse
import csv
import json
import os
import tempfile
import time
from pathlib import Path

import nbformat

from tractorlib.homework.classroom import assign, grade

TARGET_CLASS_OF_30_S = 120.0


def _fill(out):
    key = {}
    with open(out / "answer_key.csv", newline="", encoding="utf-8") as fh:
        for r in csv.DictReader(fh):
            key.setdefault(r["student"], {})[r["answer_id"]] = r["value"]
    for student, answers in key.items():
        path = out / "students" / f"{student}.ipynb"
        nb = nbformat.read(path, as_version=4)
        for c in nb.cells:
            aid = c.metadata.get("tractorlib", {}).get("answer_id")
            if aid and aid in answers:
                v = answers[aid]
                lit = v if v in ("True", "False") else _literal(v)
                c.source = c.source.replace("...", lit, 1)
        nbformat.write(nb, path)
    return key


def _literal(value):
    try:
        return repr(float(value))
    except ValueError:
        return repr(value)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--students", type=int, default=8)
    args = p.parse_args(argv)
    load_before = os.getloadavg()
    result = {"students": args.students, "problems": "14.1-14.11", "cores": os.cpu_count()}
    with tempfile.TemporaryDirectory() as tmp:
        roster = Path(tmp) / "roster.csv"
        names = [f"student{k:02d}" for k in range(args.students)]
        roster.write_text("student\n" + "\n".join(names) + "\n", encoding="utf-8")
        out = Path(tmp) / "hw"
        assign(roster, out, None, "bench")
        _fill(out)
        for jobs in (1, 2):
            t0 = time.perf_counter()
            summary = grade(out, timeout=300.0, echo=None, jobs=jobs)
            wall = time.perf_counter() - t0
            wrong = [
                s
                for s, v in summary.items()
                if v["status"] != "graded" or v["correct"] != v["total"]
            ]
            if wrong:
                raise SystemExit(
                    f"benchmark notebooks not graded right: {wrong} {summary[wrong[0]]}"
                )
            result[f"s_per_notebook_jobs{jobs}"] = round(wall / args.students, 2)
    result["projected_class_of_30_s_jobs2"] = round(30 * result["s_per_notebook_jobs2"], 1)
    result["target_class_of_30_s"] = TARGET_CLASS_OF_30_S
    result["meets_target"] = result["projected_class_of_30_s_jobs2"] <= TARGET_CLASS_OF_30_S
    result["loadavg_before"] = [round(x, 2) for x in load_before]
    result["loadavg_after"] = [round(x, 2) for x in os.getloadavg()]
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
