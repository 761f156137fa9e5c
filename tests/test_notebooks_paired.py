"""Every ``notebooks/*.ipynb`` matches its percent-format source in ``notebooks/_src/``.

* The sources are jupytext "percent" files: jupytext (``jupytext.reads(text, "py:percent")``)
  reads each into exactly the cells (kind, source, tags) that ``build.py`` parses, so
  jupytext (JupyterLab's "Open as notebook", ``jupytext --to ipynb``) and ``build.py`` agree.
* ``build.py`` stays the builder because it also applies the try-first-then-reveal rule
  (solution cells -> reveal cells and a pack cell), which is not a pairing.
* Each notebook holds exactly the cells its source builds: the same kinds, sources and tags,
  in order (the pack cell compared by the solutions it unpacks to, not by its compressed
  bytes). Editing a notebook without its source, or a source without rebuilding
  (``.venv/bin/python notebooks/_src/build.py NAME``), fails here.
"""

import sys
from pathlib import Path

import jupytext
import nbformat
import pytest

from tractorlib.homework.reveal import PACK_TAG, notebook_blocks

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "notebooks" / "_src"))
import build  # noqa: E402

SOURCES = list(build.sources())
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


def _cells(nb):
    out = []
    for c in nb.cells:
        tags = list(c.metadata.get("tags", []))
        src = "(pack)" if PACK_TAG in tags else c.source
        out.append((c.cell_type, src, tags))
    return out


def test_every_notebook_has_a_source_and_back():
    assert {p.stem for p in NOTEBOOKS} == {p.stem for p in SOURCES}


@pytest.mark.parametrize("src", SOURCES, ids=lambda p: p.stem)
def test_source_is_jupytext_percent(src):
    text = src.read_text()
    nb = jupytext.reads(text, fmt="py:percent")
    theirs = [(c.cell_type, c.source, list(c.metadata.get("tags", []))) for c in nb.cells]
    assert theirs == [(k, b, list(t)) for k, b, t in build.parse(text)]


@pytest.mark.parametrize("src", SOURCES, ids=lambda p: p.stem)
def test_notebook_matches_its_source(src):
    path = ROOT / "notebooks" / (src.stem + ".ipynb")
    built = build.notebook(src)
    have = nbformat.read(path, as_version=4)
    assert _cells(have) == _cells(built), (
        f"{path.name} differs from {src.name}: rebuild it "
        f"(.venv/bin/python notebooks/_src/build.py {src.stem}) and execute it"
    )
    assert notebook_blocks(have) == notebook_blocks(built)
