"""The static HTML book (docs/DECISIONS.md#offline-book): built offline, read offline, checked in headless Chromium.

The module builds the book with ``make book`` (Sphinx warnings are errors) when it is missing
or older than any notebook, library module or book source, then

* opens the index, the 14.4 and 14.7 pages and the homework pages in the Debian Chromium with
  every request outside the book folder aborted and recorded, and checks from the DOM that
  images loaded, MathJax rendered every equation with the chapter's number, the 14.7 mode-shape
  animation has frames and working controls, and no console error happened
  (screenshots: ``tests/artifacts/book-*.png``);
* loads every other page of the book with the same network cut;
* checks every internal link and resource of the built HTML;
* tests the book's notebook pre-processing (widget / static-twin convention) directly.

Tests that need the built book are marked ``book`` (``make check`` deselects them); the ones
that drive Chromium are marked ``browser`` and skip without it (fail under ``CI=true``, see
``tests/conftest.py``).
"""

from __future__ import annotations

import json
import os
import pkgutil
import re
import subprocess
import sys
from pathlib import Path

import pytest
from book_helpers import (
    ARTIFACTS,
    BOOK,
    ROOT,
    check_links,
    inspect_page,
)

sys.path.insert(0, str(BOOK))
import book_ext  # noqa: E402  (book/book_ext.py)

#: The pages a person must be able to read offline: name -> glob inside the built book.
REQUIRED_PAGES = {
    "index": "index.html",
    "14.4": "notebooks/14-04-*.html",
    "14.7": "notebooks/14-07-*.html",
    "homework": "homework.html",
    "homework-notebooks": "notebooks/homework*.html",
}
TAG = re.compile(r"^14\.\d+[a-z]?$")


def _pages(book: Path, name: str) -> list[Path]:
    pages = sorted(book.glob(REQUIRED_PAGES[name]))
    assert pages, (
        f"the book has no {name!r} page ({REQUIRED_PAGES[name]} in {book}); is its notebook "
        f"missing from notebooks/ (e.g. notebooks/14-07-vibration.ipynb, notebooks/homework.ipynb)?"
    )
    return pages


def _assert_page_offline_and_rendered(report, book: Path) -> None:
    dom = report.dom
    where = report.url
    assert report.blocked == [], f"{where} tried to leave the book folder: {report.blocked}"
    assert report.failed == [], f"{where}: local requests failed: {report.failed}"
    assert report.console_errors == [], f"{where}: console errors: {report.console_errors}"
    bad_images = [img for img in dom["images"] if not img["complete"] or img["width"] == 0]
    assert bad_images == [], f"{where}: images not loaded: {bad_images}"
    if dom["math_boxes"]:
        assert dom["mathjax"], f"{where} has math but MathJax did not start"
        assert dom["mathjax"].startswith("3."), dom["mathjax"]
        assert dom["math_unrendered"] == [], (
            f"{where}: math left unrendered: {dom['math_unrendered']}"
        )
        assert dom["mjx"] >= dom["math_boxes"]
    assert dom["raw_tex"] == [], f"{where}: raw TeX visible: {dom['raw_tex']}"
    for tag in dom["tags"]:
        assert tag["drawn"] and tag["label"] == f"({tag['tex']})", (
            f"{where}: equation \\tag{{{tag['tex']}}} is labelled {tag['label']!r}"
        )


@pytest.mark.book
@pytest.mark.browser
@pytest.mark.slow
@pytest.mark.parametrize("name", list(REQUIRED_PAGES))
def test_required_page_offline(book, browser, name):
    """Each required page renders completely with no network (and is screenshotted)."""
    for i, page in enumerate(_pages(book, name)):
        shot = ARTIFACTS / f"book-{name}{'-' + str(i) if i else ''}.png"
        report = inspect_page(browser, page, book, screenshot=shot)
        _assert_page_offline_and_rendered(report, book)
        dom = report.dom
        assert shot.is_file() and shot.stat().st_size > 10_000, "screenshot missing or blank"
        assert dom["text_length"] > 300, f"{page} is nearly empty"
        if page.parent.name == "notebooks":
            assert dom["page_note"], f"{page}: no 'this page is a notebook / make lab' note"
            assert dom["mjx"] > 0, f"{page}: a chapter notebook page without equations"
        if name == "index":
            assert {"tex": "14.61", "label": "(14.61)", "drawn": True} in dom["tags"]
        if name == "14.4":
            numbers = [t["tex"] for t in dom["tags"]]
            assert numbers and all(TAG.match(n) for n in numbers), numbers
            assert any(n in numbers for n in ("14.15", "14.16", "14.17", "14.18", "14.19")), (
                f"14.4 page shows none of eqs 14.15-14.19 with its number: {numbers}"
            )
            assert len(dom["images"]) >= 1, "14.4 page has no figure"


@pytest.mark.book
@pytest.mark.browser
@pytest.mark.slow
def test_mode_shape_animation_plays_offline(book, browser):
    """The 14.7 page's to_jshtml animations: frames embedded, buttons there, 'next' works."""
    page = _pages(book, "14.7")[0]
    report = inspect_page(browser, page, book, screenshot=ARTIFACTS / "book-14.7-animation.png")
    _assert_page_offline_and_rendered(report, book)
    animations = report.dom["animations"]
    assert animations, f"{page}: no to_jshtml animation (<img id='_anim_img...'>)"
    for anim in animations:
        assert anim["frames"] >= 2, anim
        assert anim["buttons"] >= 8, anim  # -, first, previous, reverse, pause, play, next, last, +
        assert anim["width"] > 0, anim
    step = report.dom["animation_step"]
    assert step["clicked"] and step["changed"] and step["slider"] == 1 and step["width"] > 0, step


@pytest.mark.book
@pytest.mark.browser
@pytest.mark.slow
def test_every_page_stays_inside_the_book(book, browser):
    """Every other page of the book (API, references, search, ...) with the network cut."""
    required = {p for name in REQUIRED_PAGES for p in book.glob(REQUIRED_PAGES[name])}
    pages = sorted(
        p for p in book.rglob("*.html") if "_static" not in p.parts and "reports" not in p.parts
    )
    assert len(pages) >= 8
    pages = [p for p in pages if p not in required]  # those are checked in detail above
    problems = {}
    for page in pages:
        report = inspect_page(browser, page, book)
        found = {
            k: v
            for k, v in {
                "blocked": report.blocked,
                "failed": report.failed,
                "console": report.console_errors,
                "images": [i for i in report.dom["images"] if i["width"] == 0],
                "unrendered math": report.dom["math_unrendered"],
                "raw tex": report.dom["raw_tex"],
            }.items()
            if v
        }
        if found:
            problems[str(page.relative_to(book))] = found
    assert problems == {}


@pytest.mark.book
def test_internal_links_resolve(book):
    """Every href/src (with its #anchor) inside the book exists; nothing is loaded from outside."""
    report = check_links(book)
    assert report.checked > 100
    assert report.broken == [], "\n".join(report.broken[:40])
    assert report.external_loads == [], "\n".join(report.external_loads[:40])


@pytest.mark.book
def test_chapter_notebooks_are_pages_in_chapter_order(book):
    """Every notebooks/14-*.ipynb is a page, listed in sorted (chapter) order on the index."""
    expected = [p.stem for p in sorted((ROOT / "notebooks").glob("14-*.ipynb"))]
    assert expected, "no chapter notebooks in notebooks/"
    index = (book / "index.html").read_text(encoding="utf-8")
    main = index[index.index("<main") :]
    linked = []
    for stem in re.findall(r'href="notebooks/(14-[^"#]+)\.html"', main):
        if stem not in linked:
            linked.append(stem)
    assert linked == expected
    for stem in expected:
        assert (book / "notebooks" / f"{stem}.html").is_file()


def _public_modules() -> list[str]:
    """Every public module of the package on disk (what autosummary must have documented)."""
    import tractorlib

    return sorted(
        info.name
        for info in pkgutil.walk_packages(tractorlib.__path__, prefix="tractorlib.")
        if not any(part.startswith("_") for part in info.name.split("."))
    )


@pytest.mark.book
def test_api_reference_documents_every_module(book):
    """autosummary (recursive) made one page per public module, linked from the API page."""
    modules = _public_modules()
    assert "tractorlib.traction" in modules and "tractorlib.tractor" in modules
    index = (book / "api.html").read_text(encoding="utf-8")
    assert 'href="api/tractorlib.html"' in index
    pages = {p.stem for p in (book / "api").glob("tractorlib*.html")}
    assert set(modules) | {"tractorlib"} <= pages, sorted(set(modules) - pages)
    for module in modules:
        page = (book / "api" / f"{module}.html").read_text(encoding="utf-8")
        assert f'id="module-{module}"' in page, f"{module}: no automodule on its API page"
        parent = module.rsplit(".", 1)[0]
        parent_page = (book / "api" / f"{parent}.html").read_text(encoding="utf-8")
        # linked from its parent's page: by the navigation, or by the parent's autosummary
        # table of modules (a link to the module's anchor on its page)
        assert f'href="{module}.html"' in parent_page or (
            f'href="{module}.html#module-{module}"' in parent_page
        ), f"{parent} page does not list {module}"
    # numpydoc sections rendered by napoleon: parameters are a field list, not raw headings
    # (mobility_number is defined in tractorlib.brixius and re-exported by traction)
    brixius = (book / "api" / "tractorlib.brixius.html").read_text(encoding="utf-8")
    assert 'id="tractorlib.brixius.mobility_number"' in brixius
    assert "Parameters" in brixius and '<dl class="field-list' in brixius
    # a module documents only what it defines: its re-exports appear once, where defined
    traction = (book / "api" / "tractorlib.traction.html").read_text(encoding="utf-8")
    assert 'id="tractorlib.traction.AxleTires"' in traction
    top = (book / "api" / "tractorlib.html").read_text(encoding="utf-8")
    for page in (top, traction):
        assert 'id="tractorlib.traction.mobility_number"' not in page
        assert 'id="tractorlib.mobility_number"' not in page


@pytest.mark.book
def test_bibliography(book):
    refs = (book / "references.html").read_text(encoding="utf-8")
    for text in (
        "Brixius",
        "Traction prediction equations",
        "87-1622",
        "Goering",
        "Off-Road Vehicle Engineering Principles",
        "Dwyer",
        "Smith",
        "84-1560",
    ):
        assert text in refs, text
    # the index cites the chapter and Brixius, and the citations link to the bibliography
    index = (book / "index.html").read_text(encoding="utf-8")
    assert index.count('href="references.html#id') >= 2


@pytest.mark.book
def test_mathjax_is_local(book):
    """MathJax 3 (with its fonts) is served from the book's own _static folder."""
    text = (book / "index.html").read_text(encoding="utf-8")
    srcs = re.findall(r'<script[^>]*src="([^"]*mathjax[^"]*)"', text, re.IGNORECASE)
    assert srcs and all(s.startswith("_static/mathjax/tex-chtml.js") for s in srcs), srcs
    assert (book / "_static/mathjax/tex-chtml.js").stat().st_size > 500_000
    fonts = list((book / "_static/mathjax/output/chtml/fonts/woff-v2").glob("*.woff"))
    assert len(fonts) > 10


# -- the notebook pre-processing, tested directly --------------------------------------------


def _cell(kind, source, tags=()):
    cell = {"cell_type": kind, "metadata": {"tags": list(tags)} if tags else {}, "source": source}
    if kind == "code":
        cell.update(outputs=[], execution_count=None)
    return cell


def test_widget_cells_removed_and_twins_announced():
    nb = {
        "cells": [
            _cell("markdown", "# 14.4 Title"),
            _cell("code", "import x"),
            _cell("code", "app()", ["widget", "nbval-ignore-output"]),
            _cell("markdown", "Between."),
            _cell("code", "static_app()", ["static-twin"]),
        ]
    }
    nb, problems = book_ext.preprocess_notebook(nb, "14-04-static-forces.ipynb", "abc123")
    assert problems == []
    sources = [c["source"] for c in nb["cells"]]
    assert sources[0] == "# 14.4 Title"
    assert "This page is a notebook" in sources[1] and "make lab" in sources[1]
    assert "slider apps" in sources[1] and "14-04-static-forces.ipynb" in sources[1]
    assert "abc123" in sources[2] and "remove-cell" in nb["cells"][2]["metadata"]["tags"]
    widget = next(c for c in nb["cells"] if c["source"] == "app()")
    assert "remove-cell" in widget["metadata"]["tags"]
    twin = sources.index("static_app()")
    assert "static twin" in sources[twin - 1]
    assert "remove-cell" not in nb["cells"][twin]["metadata"]["tags"]


def test_widget_without_twin_is_reported():
    nb = {
        "cells": [
            _cell("markdown", "# T"),
            _cell("code", "app()", ["widget"]),
            _cell("code", "print(1)"),
        ]
    }
    _, problems = book_ext.preprocess_notebook(nb, "n.ipynb")
    assert len(problems) == 1 and "static-twin" in problems[0]
    plain = {"cells": [_cell("markdown", "# T"), _cell("code", "print(1)")]}
    plain, problems = book_ext.preprocess_notebook(plain, "n.ipynb")
    assert problems == [] and "slider" not in plain["cells"][1]["source"]


def test_library_hash_follows_sources(tmp_path):
    (tmp_path / "tractorlib").mkdir()
    (tmp_path / "data").mkdir()
    module = tmp_path / "tractorlib" / "ride.py"
    module.write_text("A = 1\n")
    first = book_ext.library_hash(tmp_path)
    assert book_ext.library_hash(tmp_path) == first
    module.write_text("A = 2\n")
    assert book_ext.library_hash(tmp_path) != first


def test_cdn_stylesheets_stripped_from_outputs():
    html = (
        '<link rel="stylesheet" href="https://maxcdn.bootstrapcdn.com/font-awesome/4.4.0/'
        'css/font-awesome.min.css">\n<div class="animation"><img id="_anim_img1"></div>'
        '<a href="https://example.org/">a link</a>'
    )
    cleaned, leftovers = book_ext.strip_external_links(html)
    assert "maxcdn" not in cleaned and "_anim_img1" in cleaned and leftovers == []
    _, leftovers = book_ext.strip_external_links('<script src="https://cdn.example/x.js"></script>')
    assert leftovers == ['src="https://']


@pytest.mark.parametrize("path", sorted((ROOT / "notebooks").glob("*.ipynb")), ids=lambda p: p.name)
def test_notebooks_follow_the_book_convention(path):
    """Each notebook, as the book pre-processes it: still a valid notebook, a title first,
    every widget cell followed by its static twin."""
    import nbformat

    nb = json.loads(path.read_text(encoding="utf-8"))
    widgets = sum("widget" in c.get("metadata", {}).get("tags", []) for c in nb["cells"])
    nb, problems = book_ext.preprocess_notebook(nb, path.name, "0123abcd")
    assert problems == []
    nbformat.validate(nbformat.from_dict(nb))
    assert nb["cells"][0]["cell_type"] == "markdown"
    title = "".join(nb["cells"][0]["source"]).lstrip()
    assert title.startswith("# "), f"{path.name}: the first cell must start with the page title"
    notes = [c for c in nb["cells"] if "static twin" in "".join(c["source"])]
    assert len(notes) == widgets


def test_api_stub_clean_up_keeps_other_files(tmp_path):
    """The stale autosummary stubs go before each build; nothing else in the folder does."""
    (tmp_path / "tractorlib.stability.rst").write_text("old")
    (tmp_path / "notes.txt").write_text("keep")
    book_ext.clean_api_stubs(tmp_path)
    assert [p.name for p in tmp_path.iterdir()] == ["notes.txt"]
    book_ext.clean_api_stubs(tmp_path / "missing")  # no folder yet: nothing to do


def test_conf_py_has_no_side_effects(tmp_path):
    """Importing book/conf.py writes no file and starts no process (work is in book_ext)."""
    code = (
        "import runpy, subprocess, builtins, pathlib\n"
        "def refuse(*a, **k): raise AssertionError(f'side effect: {a[:1]}')\n"
        "subprocess.Popen = refuse\n"
        "_open = builtins.open\n"
        "def guarded(file, mode='r', *a, **k):\n"
        "    if any(c in mode for c in 'wax+'): refuse(file)\n"
        "    return _open(file, mode, *a, **k)\n"
        "builtins.open = guarded\n"
        "for name in ('write_text', 'write_bytes', 'mkdir', 'touch', 'unlink'):\n"
        "    setattr(pathlib.Path, name, refuse)\n"
        f"ns = runpy.run_path({str(BOOK / 'conf.py')!r})\n"
        "assert 'sphinx-mathjax-offline' in ns['extensions']\n"
        "assert 'sphinx.ext.autosummary' in ns['extensions']\n"
    )
    subprocess.run([sys.executable, "-c", code], cwd=tmp_path, check=True)


@pytest.mark.slow
@pytest.mark.parametrize("ci", ["", "true"])
def test_browser_tests_skip_without_chromium_but_fail_under_ci(ci):
    """No Chromium: a developer gets a skip with the reason; CI=true gets a failure."""
    env = dict(os.environ, TRACTORLIB_CHROMIUM="/nonexistent/chromium", CI=ci)
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-rsf"]
        + ["tests/test_browser_lab.py"],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    out = result.stdout + result.stderr
    assert "Chromium not found at /nonexistent/chromium" in out, out
    if ci:
        assert result.returncode == 1 and "1 error" in out and "CI=true" in out, out
    else:
        assert result.returncode == 0 and "1 skipped" in out, out


@pytest.mark.book
def test_homework_solutions_start_collapsed(book):
    """Every worked solution of the self-study homework is closed on the page: its words sit
    in closed ``<details>`` elements and its code in myst-nb's hidden cells, so a student can
    try a problem before seeing it solved (docs/DECISIONS.md#homework-self-study)."""
    page = next(book.glob("notebooks/homework*.html")).read_text(encoding="utf-8")
    opened = [m.start() for m in re.finditer(r'<details class="tl-solution">', page)]
    closed = [m.start() for m in re.finditer(r"</details>", page)]
    assert len(opened) >= 11, "a closed solution per problem 14.1-14.11"
    assert '<details class="tl-solution" open' not in page

    def inside(pos):
        return any(o < pos < min(c for c in closed if c > o) for o in opened)

    for words in ("Level weighing, moments about the rear contact", "tag{14.60}"):
        spots = [m.start() for m in re.finditer(re.escape(words), page)]
        assert spots and all(inside(p) for p in spots), f"{words!r} shows outside a solution"


def test_solution_markdown_is_wrapped_closed():
    src = "**Worked solution** (collapsed: click to expand)\n\n**(a)** $l = 1$"
    out = book_ext.collapse_solution_text(src)
    assert out.startswith('<details class="tl-solution">\n<summary>Worked solution')
    assert "**(a)** $l = 1$" in out and out.rstrip().endswith("</details>")
    assert "Solution, continued" in book_ext.collapse_solution_text(["more ", "text"])
