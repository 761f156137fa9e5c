"""Build the notebooks in ``notebooks/`` from their sources in ``notebooks/_src/``.

The sources are plain Python files in the "percent" format (the format jupytext reads, but
jupytext is not needed): a line ``# %%`` starts a code cell, ``# %% [markdown]`` a markdown
cell whose lines are written as comments (``# `` is stripped). Cell tags go after the
marker as JSON: ``# %% tags=["widget", "nbval-ignore-output"]``.

Usage::

    .venv/bin/python notebooks/_src/build.py            # every source
    .venv/bin/python notebooks/_src/build.py 14-04      # names starting with 14-04

The written notebooks have no outputs; ``make notebooks`` then executes them in place.
The sources are the truth: edit them, not the .ipynb (a rebuild overwrites the .ipynb);
``tests/test_notebooks_paired.py`` fails when a notebook's cells (sources, tags) differ
from what its source builds.

Worked solutions: try first, then reveal (``tractorlib/homework/reveal.py``)
--------------------------------------------------------------------------
* Tag every cell of a worked solution ``solution`` (markdown and code). Consecutive
  ``solution`` cells form one block, named by a tag ``solution:NAME`` on its first cell, or
  by the problem number starting the last heading above it ("## 14.6 Two-wheel drive" ->
  ``14.6``), or by that heading's text. Other tags of the cells are kept
  (``# %% tags=["solution", "nbval-ignore-output"]``).
* A markdown cell holding ``<details><summary>...</summary> ... </details>`` (the
  exercises' answers) is split: the text inside becomes a ``solution`` block too.
* In the written notebook each block is replaced by one reveal cell, ``reveal("14.6")``
  (a button), and all blocks are packed into one hidden pack cell after the first code
  cell (compressed, so no solution text is in the notebook's visible sources). Run All
  shows buttons only; ``solution("14.6")`` or a click shows that one block, running its
  code (after the blocks above it, silently).
* The book (``book/book_ext.py``) unpacks the blocks again and shows them closed
  (markdown in ``<details>``, code cells tagged ``hide-cell``), executed.
"""

import json
import re
import sys
from pathlib import Path

import nbformat
from _prose import render  # beside this script: numbers in the prose, computed at build time

from tractorlib.homework.notebook import collapse_solutions
from tractorlib.homework.reveal import SOLUTION_TAG, split_solutions

SRC = Path(__file__).resolve().parent
OUT = SRC.parent
HEADER = re.compile(r"^# %%(?P<md>\s*\[markdown\])?(?:\s+tags=(?P<tags>\[.*\]))?\s*$")
DETAILS = re.compile(
    r"^[ \t]*<details>\s*<summary>.*?</summary>[ \t]*\n(?P<body>.*?)^[ \t]*</details>[ \t]*$",
    re.DOTALL | re.MULTILINE,
)


def parse(text):
    """Split percent-format text into a list of (kind, source, tags)."""
    cells, kind, tags, lines = [], None, [], []

    def flush():
        if kind is not None:
            body = "\n".join(lines).strip("\n")
            if body:
                cells.append((kind, body, tags))

    for line in text.splitlines():
        m = HEADER.match(line)
        if m:
            flush()
            kind = "markdown" if m.group("md") else "code"
            tags = json.loads(m.group("tags")) if m.group("tags") else []
            lines = []
            continue
        if kind is None:  # text before the first marker (module docstring etc.) is dropped
            continue
        if kind == "markdown":
            line = line[2:] if line.startswith("# ") else line[1:] if line.startswith("#") else line
        lines.append(line)
    flush()
    return cells


def split_details(cells):
    """Markdown cells with a ``<details>`` answer become text + ``solution`` cell + text."""
    out = []
    for kind, body, tags in cells:
        m = DETAILS.search(body) if kind == "markdown" and SOLUTION_TAG not in tags else None
        if m is None:
            out.append((kind, body, tags))
            continue
        before, after = body[: m.start()], body[m.end() :]
        inner = "**Worked solution**\n\n" + m.group("body").strip("\n")  # the book's summary
        for text, extra in ((before, []), (inner, [SOLUTION_TAG]), (after, [])):
            if text.strip():
                out.append(("markdown", text.strip("\n"), [*tags, *extra]))
    return out


def notebook(path):
    """The notebook (no outputs) that ``path`` builds, not written."""
    nb = nbformat.v4.new_notebook()
    nb.metadata = {
        "kernelspec": {
            "display_name": "Python 3 (ipykernel)",
            "language": "python",
            "name": "python3",
        },
        "language_info": {"name": "python"},
    }
    for kind, body, tags in split_details(render(parse(path.read_text()), path.stem)):
        cell = (
            nbformat.v4.new_markdown_cell(body)
            if kind == "markdown"
            else nbformat.v4.new_code_cell(body)
        )
        if tags:
            cell.metadata["tags"] = list(tags)
        nb.cells.append(cell)
    split_solutions(nb)  # solution blocks -> reveal cells + one pack cell
    collapse_solutions(nb)  # cells tagged hide-cell/hide-input start collapsed
    for i, cell in enumerate(nb.cells):  # stable ids keep diffs small
        cell["id"] = f"{path.stem[:40]}-{i:03d}"
    nbformat.validate(nb)
    return nb


def build(path):
    """Write ``notebooks/<stem>.ipynb`` from ``path`` (no outputs); returns its path."""
    nb = notebook(path)
    out = OUT / (path.stem + ".ipynb")
    nbformat.write(nb, out)
    return out


def sources(prefixes=()):
    for p in sorted(SRC.glob("*.py")):
        if p.name.startswith("_") or p.name in ("build.py", "time_notebooks.py"):
            continue
        if not prefixes or any(p.stem.startswith(x) for x in prefixes):
            yield p


if __name__ == "__main__":
    for src in sources(sys.argv[1:]):
        print("built", build(src).relative_to(OUT.parent))
