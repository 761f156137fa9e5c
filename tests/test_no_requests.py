"""No request out: every page of the built book and every notebook in JupyterLab.

* the book: every built page opened from ``file://`` in headless Chromium; every request is
  recorded and any that is not a file of the book (or a ``data:``/``blob:`` URL) is aborted
  and fails the test;
* JupyterLab: a server on 127.0.0.1 (``tests/lab_helpers.py``) with a copy of
  ``notebooks/*.ipynb``; each notebook is opened (its saved outputs rendered: figures,
  animations, HTML) and every request not to that server fails the test. Opening 14-07 used
  to load matplotlib's Font Awesome stylesheet from a CDN (``to_jshtml``): the library's
  animations no longer link it (``tractorlib/drawing/animation.py``).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from a11y_helpers import book_pages, open_ready
from book_helpers import HTML, book_is_stale, build_book
from lab_helpers import LabServer

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


@pytest.mark.book
def test_no_book_page_requests_anything_outside(browser):
    if book_is_stale() and not os.environ.get("TRACTORLIB_BOOK_AS_IS"):
        result = build_book()
        assert result.returncode == 0, "\n".join((result.stdout + result.stderr).splitlines()[-60:])
    pages = book_pages(HTML)
    assert len(pages) > 50
    outside = {}
    for path in pages:
        with open_ready(browser, path, HTML) as (_page, visit):
            pass
        if visit.outside:
            outside[str(path.relative_to(HTML))] = visit.outside
    assert not outside, outside


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    """JupyterLab on copies of the notebooks, each *trusted* (signed in a data folder of the
    test's own), so that their saved HTML outputs render as after a run: an untrusted
    notebook's HTML is sanitized, which would hide a stylesheet link of an animation."""
    root = tmp_path_factory.mktemp("lab-root")
    data = tmp_path_factory.mktemp("lab-data")
    for nb in NOTEBOOKS:
        shutil.copy(nb, root / nb.name)
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("JUPYTER_DATA_DIR", str(data))
        subprocess.run(
            [sys.executable, "-m", "jupyter", "trust", *sorted(str(p) for p in root.iterdir())],
            check=True,
            capture_output=True,
        )
        server = LabServer(root, tmp_path_factory.mktemp("lab-work"))
        server.start()
    try:
        yield server
    finally:
        server.stop()


#: The notebook panel of ``name`` among JupyterLab's main-area widgets (or null).
PANEL = """(name) => { const app = window.jupyterapp; if (!app) return null;
  for (const w of app.shell.widgets('main')) {
    if (w.context && w.context.path === name) return w; }
  return null; }"""

#: The notebook is open and its saved outputs are in the page, images loaded.
NOTEBOOK_SHOWN = (
    """(name) => { const w = ("""
    + PANEL
    + """)(name);
  if (!w || !w.context.isReady || !w.content || !w.content.widgets.length) return false;
  if (!w.node.querySelector('.jp-Cell')) return false;
  return Array.from(w.node.querySelectorAll('.jp-OutputArea img')).every(i => i.complete);
}"""
)

#: Visit every cell (the notebook attaches the outputs of the cells it shows).
VISIT_CELLS = (
    """async (name) => { const w = ("""
    + PANEL
    + """)(name);
  const cells = w.content.widgets;
  for (let i = 0; i < cells.length; i++) {
    w.content.activeCellIndex = i;
    if (w.content.scrollToItem) await w.content.scrollToItem(i);
    await new Promise(r => requestAnimationFrame(() => r()));
  }
  return cells.length;
}"""
)


def test_no_notebook_in_jupyterlab_requests_anything_outside(lab, browser):
    assert len(NOTEBOOKS) >= 13
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    outside: dict[str, list[str]] = {}
    current = ["(start)"]

    def route(r):
        url = r.request.url
        if url.startswith(lab.url + "/") or url.startswith(("data:", "blob:")):
            r.continue_()
        else:
            outside.setdefault(current[0], []).append(url)
            r.abort()

    context.route("**/*", route)
    page = context.new_page()
    page.set_default_timeout(180_000)
    try:
        for nb in NOTEBOOKS:
            current[0] = nb.name
            page.goto(lab.lab_url(nb.name), wait_until="load")
            page.wait_for_function(NOTEBOOK_SHOWN, arg=nb.name)
            # a kernel-choice dialog appears only if the notebook's kernel is unknown
            dialog = page.locator(".jp-Dialog .jp-mod-accept")
            if dialog.count():
                dialog.first.click()
            # go through the notebook so that every output is attached and rendered
            assert page.evaluate(VISIT_CELLS, nb.name) > 0
            page.wait_for_function(NOTEBOOK_SHOWN, arg=nb.name)
    finally:
        context.close()
    assert not outside, outside
