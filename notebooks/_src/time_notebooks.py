"""Execute notebooks in place (``jupyter nbconvert --execute --inplace``) and time each one.

Usage::

    .venv/bin/python notebooks/_src/time_notebooks.py [NAME_PREFIX ...]

Prints one line per notebook and, at the end, one JSON object ``{notebook: seconds}``.
The time is the wall time of the whole ``nbconvert`` run (kernel start-up included), i.e.
what a reader waits for with "Run all". Exits non-zero if a notebook fails to execute.
After a successful run the outputs of cells tagged ``animation`` are cleared (size).
Timings are reported, never asserted in a test (see DESIGN.md).
"""

import json
import subprocess
import sys
import time
from pathlib import Path

NB_DIR = Path(__file__).resolve().parent.parent
JUPYTER = Path(sys.executable).with_name("jupyter")


def clear_animation_outputs(nb):
    """Drop the stored output of cells tagged ``animation`` (their embedded frames are large;
    they are regenerated on every run, by the reader, by nbval and by the book build)."""
    import nbformat

    book = nbformat.read(nb, as_version=4)
    for cell in book.cells:
        if cell.cell_type == "code" and "animation" in cell.metadata.get("tags", []):
            cell.outputs, cell.execution_count = [], None
    nbformat.write(book, nb)


def run(nb, extra=()):
    t0 = time.perf_counter()
    proc = subprocess.run(
        [
            str(JUPYTER),
            "nbconvert",
            "--to",
            "notebook",
            "--execute",
            "--inplace",
            "--ExecutePreprocessor.timeout=300",
            "--ExecutePreprocessor.store_widget_state=False",
            *extra,
            str(nb),
        ],
        capture_output=True,
        text=True,
    )
    dt = time.perf_counter() - t0
    if proc.returncode == 0:
        clear_animation_outputs(nb)
    if proc.returncode:
        sys.stderr.write(proc.stderr[-1500:])
    return dt, proc.returncode


def main(args):
    extra = [a for a in args if a.startswith("--")]  # e.g. --allow-errors while drafting
    prefixes = [a for a in args if not a.startswith("--")]
    nbs = sorted(
        p
        for p in NB_DIR.glob("*.ipynb")
        if not prefixes or any(p.stem.startswith(x) for x in prefixes)
    )
    times, failed = {}, []
    for nb in nbs:
        dt, rc = run(nb, extra)
        times[nb.name] = round(dt, 1)
        print(
            f"{dt:6.1f} s  {'ok ' if rc == 0 else 'FAILED'}  {nb.name}  "
            f"({nb.stat().st_size / 1024:.0f} KiB)",
            flush=True,
        )
        if rc:
            failed.append(nb.name)
    print(json.dumps(times))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
