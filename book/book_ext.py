"""Local Sphinx extension of the tractorlib book (registered in ``book/conf.py``).

1. **Widget convention** (``book/README.md``): a notebook cell tagged ``widget`` is removed
   from the page (it is still executed); the next code cell must be tagged ``static-twin`` and
   gets a short note in front of it.  Every notebook page gets a note saying which notebook it
   is and how to open it in JupyterLab (``make lab``).
2. **Figures from the current library**: a hidden code cell holding a hash of the
   ``tractorlib`` package (sources and data files) is put in every notebook, so myst-nb's execution cache
   (keyed on the code cells) re-executes the notebooks whenever the library changes, and
   Sphinx re-reads every notebook and the API page when that hash differs from the last build.
3. **API stubs start clean**: ``sphinx.ext.autosummary`` (recursive, from ``api.md``) writes
   one stub page per module into ``book/api/`` when the build starts; this extension empties
   that folder just before, so a module that was removed or renamed leaves no stale page.
4. **No CDN in outputs**: external stylesheet links are dropped from HTML outputs, and any
   other outside resource in an output is a build warning.
5. **Offline explorers** (``tractorlib.widgets.explorer``): for every widget cell showing an
   app (``widgets.<name>_app()``), the app's frames over a grid of slider values are rendered
   at build time in worker processes (while the notebooks execute), cached by the library
   hash in ``_build/.explorer_cache``, and copied to ``_static/explorers/<app>/``; the page
   gets the explorer (``_static/explorer.js``) above the static twin.
6. **Trimmed MathJax**: of the MathJax 3 tree copied by ``sphinx-mathjax-offline`` only what
   ``tex-chtml.js`` can load is kept (:data:`MATHJAX_KEEP`).
7. **Sizes**: each explorer's bytes and the whole book's are printed; over budget
   (:data:`EXPLORER_BUDGET`, :data:`BOOK_BUDGET`) is a warning, so ``-W`` fails the build.

All the build-time work (hashing, the jupyter-cache limit, the stub clean-up) runs in Sphinx
event handlers registered by :func:`setup`, never when ``conf.py`` is imported. The other
functions are plain (no Sphinx state) so that ``tests/test_book.py`` can test them.
"""

from __future__ import annotations

import hashlib
import html
import json
import re
import shutil
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
#: Where autosummary writes the API stub pages (``:toctree: api`` in ``book/api.md``).
API_STUBS = Path(__file__).resolve().parent / "api"
WIDGET_TAG = "widget"
TWIN_TAG = "static-twin"
NOTE_TAG = "book-note"
#: Where the rendered explorer frames are cached (one folder per library hash).
EXPLORER_CACHE = Path(__file__).resolve().parent / "_build" / ".explorer_cache"
#: Budgets of the built book, bytes.
EXPLORER_BUDGET = 4_000_000
BOOK_BUDGET = 50_000_000
#: What the book's MathJax (``tex-chtml.js``) needs: the combined component itself, the TeX
#: extensions it may autoload, the CHTML web fonts, the menu and the accessibility modules
#: the menu can switch on (with the speech rule engine). The other combined components
#: (SVG output, MathML input, "full" builds) are never loaded.
MATHJAX_KEEP = (
    "tex-chtml.js",
    "input/tex/extensions",
    "output/chtml/fonts/woff-v2",
    "ui",
    "a11y",
    "sre",
)


#: The kernel startup file that gives every figure output a description (its ``alt`` text).
FIGURE_ALT = Path(__file__).resolve().parent / "figure_alt.py"


def library_hash(root: Path = ROOT) -> str:
    """Hash of every file of the ``tractorlib`` package (code and its ``data/`` TOML files)
    and of a top-level ``data/`` folder if there is one (names and contents)."""
    digest = hashlib.sha256()
    files = sorted((root / "tractorlib").rglob("*")) + sorted((root / "data").glob("*"))
    for path in files:
        if path.is_file() and "__pycache__" not in path.parts and path.suffix != ".pyc":
            digest.update(str(path.relative_to(root)).encode())
            digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def _markdown_cell(text: str, ident: str) -> dict:
    return {"cell_type": "markdown", "id": ident, "metadata": {"tags": [NOTE_TAG]}, "source": text}


def page_note(notebook: str, has_widgets: bool) -> str:
    """The admonition put under the title of every notebook page."""
    sliders = (
        " Its slider apps appear here as explorers, whose sliders snap to a grid of values "
        "drawn when the book was built, each followed by a static figure (a sweep or an "
        "animation); for continuous sliders, open the notebook in JupyterLab."
        if has_widgets
        else " To change an input and re-run a cell, open the notebook in JupyterLab."
    )
    return (
        ":::{admonition} This page is a notebook\n"
        ":class: tip\n"
        f"It is `notebooks/{notebook}`, executed when the book was built, so every number "
        f"and figure comes from the current `tractorlib`.{sliders} From the repository root "
        f"run `make lab` and open `{notebook}`.\n"
        ":::\n"
    )


def twin_note(notebook: str, explorer: bool = False) -> str:
    """The note put in front of every static-twin cell (``explorer``: one is shown above)."""
    above = (
        " The explorer above shows it over a grid of slider values, drawn by the app itself."
        if explorer
        else ""
    )
    return (
        ":::{note}\n"
        f"In the notebook (`make lab`, then open `{notebook}`) a slider app sits here.{above} "
        "The figure below is its static twin: the same analysis over the sliders' range.\n"
        ":::\n"
    )


def explorer_html(app: str, prefix: str = "../") -> str:
    """The markdown cell of an app's explorer: a short text and the explorer's HTML.

    The controls are built by ``_static/explorer.js`` from the manifest (a script, so that
    a page opened from ``file://`` can read it); without JavaScript the default frame shows.
    """
    from tractorlib.widgets import explorer as ex

    spec = ex.explorer_spec(app)
    axes = ex.explorer_axes(spec)
    default = 0
    for a in axes:
        default = default * len(a.values) + a.default
    base = f"{prefix}_static/explorers/{app}/"
    grid = html.escape(ex.describe_grid(spec))
    return (
        f'<div class="tl-explorer" id="tl-explorer-{app}" data-explorer="{app}" '
        f'data-base="{base}" role="group" aria-label="explorer of the {app} app">\n'
        '<p class="tl-explorer-title"><strong>Explorer</strong> (works offline): move a '
        "slider with the mouse or the arrow keys and the figure is redrawn as the app draws "
        "it.</p>\n"
        '<div class="tl-explorer-controls"></div>\n'
        '<p class="tl-explorer-message" role="status" aria-live="polite"></p>\n'
        '<div class="tl-explorer-figure">\n'
        f'<img class="tl-explorer-frame" src="{base}{ex.frame_name(default)}" '
        f'alt="Figure of the {app} app at its default slider values">\n'
        '<div class="tl-explorer-panels" role="img" hidden></div>\n'
        "</div>\n"
        '<button type="button" class="tl-explorer-enlarge">Enlarge the figure</button>\n'
        '<dialog class="tl-explorer-zoom" aria-label="the figure at full size">'
        '<button type="button" class="tl-explorer-close">Close</button>'
        "</dialog>\n"  # its <img> is made on the first tap (an empty src is no image)
        '<p class="tl-explorer-readout" aria-live="polite"></p>\n'
        f'<p class="tl-explorer-grid">Values snap to a grid (frames rendered when the book '
        f"was built by the app's own code): {grid} For continuous sliders and every "
        "input, run the notebook (<code>make lab</code>).</p>\n"
        "</div>\n"
        f'<script src="{base}manifest.js"></script>\n'
    )


#: A widget cell showing an app: ``widgets.ride_app()`` (no arguments: the homework tractor).
APP_CALL = re.compile(r"^\s*(?:\w+\.)*(\w+)_app\(\s*\)\s*;?\s*$")


def widget_app(cell: dict, apps: dict | None = None) -> str | None:
    """The app name (a key of ``tractorlib.widgets.APPS``) a widget cell shows, or None."""
    if WIDGET_TAG not in _tags(cell):
        return None
    source = cell.get("source", "")
    source = "".join(source) if isinstance(source, list) else source
    match = APP_CALL.match(source)
    if not match:
        return None
    if apps is None:
        from tractorlib.widgets import APPS as apps
    factories = {funcs[1].__name__: name for name, funcs in apps.items()}
    return factories.get(match.group(1) + "_app")


def _tags(cell: dict) -> list[str]:
    return list(cell.get("metadata", {}).get("tags", []))


#: Markdown cells of a worked solution (the homework notebook); its code cells are tagged
#: ``hide-cell``, which myst-nb already collapses.
SOLUTION_TAG = "solution"
_SOLUTION_HEAD = re.compile(r"^\s*\*\*Worked solution\*\*[^\n]*\n?")


def collapse_solution_text(source) -> str:
    r"""A solution's markdown wrapped in a closed ``<details>`` element, so the book shows a
    "click to open" bar instead of the worked text (JupyterLab collapses the same cells through
    their ``source_hidden`` metadata).

    >>> print(collapse_solution_text("**Worked solution** (collapsed)\n\n**(a)** $l = 1$"))
    <details class="tl-solution">
    <summary>Worked solution (click to open)</summary>
    <BLANKLINE>
    **(a)** $l = 1$
    <BLANKLINE>
    </details>
    """
    text = "".join(source) if isinstance(source, list) else source
    first = _SOLUTION_HEAD.match(text)
    summary = "Worked solution (click to open)" if first else "Solution, continued (click to open)"
    body = text[first.end() :] if first else text
    return (
        f'<details class="tl-solution">\n<summary>{summary}</summary>\n\n'
        f"{body.strip()}\n\n</details>"
    )


def preprocess_notebook(
    nb: dict, notebook: str, source_hash: str = "", explorers: dict | None = None
) -> tuple[dict, list[str]]:
    """Apply the book's cell-tag convention to a notebook (a JSON dict), in place.

    Parameters
    ----------
    nb : dict
        The notebook, as loaded by ``json.loads``.
    notebook : str
        Its file name (shown in the notes).
    source_hash : str
        Library hash to put in a hidden code cell (changes the execution-cache key).
    explorers : dict, optional
        App name -> markdown of its explorer (:func:`explorer_html`), put in place of the
        widget cell that shows that app.

    Returns
    -------
    nb : dict
        The same notebook.
    problems : list of str
        One message per ``widget`` cell whose next code cell is not tagged ``static-twin``.
    """
    from tractorlib.homework.reveal import expand_solutions

    expand_solutions(nb)  # the packed worked solutions back in place, closed (hide-cell)
    cells = nb.get("cells", [])
    out: list[dict] = []
    problems: list[str] = []
    has_widgets = False
    shown = False  # an explorer stands in for the last widget cell
    for i, cell in enumerate(cells):
        tags = _tags(cell)
        if WIDGET_TAG in tags:
            has_widgets = True
            app = widget_app(cell) if explorers else None
            shown = app in (explorers or {})
            if shown:
                out.append(_markdown_cell(explorers[app], f"book-explorer-{i}"))
            if "remove-cell" not in tags:
                cell.setdefault("metadata", {})["tags"] = tags + ["remove-cell"]
            following = [c for c in cells[i + 1 :] if c.get("cell_type") == "code"]
            if not following or TWIN_TAG not in _tags(following[0]):
                problems.append(
                    f"cell {i} is tagged {WIDGET_TAG!r} but the next code cell is not tagged "
                    f"{TWIN_TAG!r} (every slider app needs a static twin; see book/README.md)"
                )
        if TWIN_TAG in tags:
            out.append(_markdown_cell(twin_note(notebook, shown), f"book-twin-note-{i}"))
        if SOLUTION_TAG in tags and cell.get("cell_type") == "markdown":
            cell["source"] = collapse_solution_text(cell.get("source", ""))
        out.append(cell)
    first = 1 if out and out[0].get("cell_type") == "markdown" else 0
    inserted = [_markdown_cell(page_note(notebook, has_widgets), "book-page-note")]
    if source_hash:
        inserted.append(
            {
                "cell_type": "code",
                "id": "book-source-hash",
                "execution_count": None,
                "outputs": [],
                "metadata": {"tags": ["remove-cell", NOTE_TAG]},
                "source": f"# tractorlib sources: {source_hash} (book execution-cache key)",
            }
        )
    out[first:first] = inserted
    if (nb.get("nbformat", 4), nb.get("nbformat_minor", 5)) < (4, 5):  # no cell ids before 4.5
        for cell in out:
            if NOTE_TAG in _tags(cell):
                cell.pop("id", None)
    nb["cells"] = out
    return nb, problems


#: ``<link rel="stylesheet" href="http...">`` tags in HTML outputs.  matplotlib's ``to_jshtml``
#: template loads Font Awesome 4 from a CDN for its button icons; the theme already ships Font
#: Awesome (``_static/scripts/fontawesome.js`` draws the same ``fa fa-*`` icons), so the link
#: is dropped.
EXTERNAL_LINK = re.compile(r"""<link\b[^>]*\bhref=["']?(?:https?:)?//[^>]*>""", re.IGNORECASE)
#: Any other reference to an outside resource in an HTML output (script, img, iframe, ...).
EXTERNAL_LOAD = re.compile(r"""\b(?:src|href|data)=["']?(?:https?:)?//""", re.IGNORECASE)


def strip_external_links(html: str) -> tuple[str, list[str]]:
    """Remove external ``<link>`` tags from an HTML output; list other external loads left."""
    cleaned = EXTERNAL_LINK.sub("", html)
    leftovers = [m.group(0) for m in EXTERNAL_LOAD.finditer(cleaned)]
    # plain <a href="https://..."> links are fine (nothing is fetched until clicked)
    leftovers = [
        text for text in leftovers if not re.search(r"<a\b[^>]*" + re.escape(text), cleaned)
    ]
    return cleaned, leftovers


# -- Sphinx glue ------------------------------------------------------------------------------


def _source_read(app, docname: str, source: list[str]) -> None:
    from sphinx.util import logging

    path = Path(app.env.doc2path(docname))
    if path.suffix == ".ipynb":
        alt = hashlib.sha256(FIGURE_ALT.read_bytes()).hexdigest()[:8]
        nb, problems = preprocess_notebook(
            json.loads(source[0]),
            path.name,
            f"{app.env.tractorlib_hash} (figure text {alt})",
            _page_explorers(app),
        )
        for problem in problems:
            logging.getLogger(__name__).warning("%s: %s", docname, problem, location=docname)
        source[0] = json.dumps(nb)


def _doctree_read(app, doctree) -> None:
    """Drop CDN stylesheet links from raw HTML outputs; warn about any other external load."""
    from docutils import nodes
    from sphinx.util import logging

    for node in list(doctree.findall(nodes.raw)):
        if "html" not in node.get("format", "").split():
            continue
        text = node.astext()
        cleaned, leftovers = strip_external_links(text)
        for item in leftovers:
            logging.getLogger(__name__).warning(
                "HTML output loads an outside resource (%s...): the offline book cannot show it",
                item,
                location=node,
            )
        if cleaned != text:
            node.replace_self(nodes.raw(cleaned, cleaned, format=node["format"]))


def _env_get_outdated(app, env, added, changed, removed):
    """Re-read every notebook and the API page when the library changed since the last build."""
    current = library_hash()
    previous = getattr(env, "tractorlib_hash", None)
    env.tractorlib_hash = current
    if previous == current:
        return []
    return [
        doc
        for doc in env.found_docs
        if doc.startswith("api/") or str(env.doc2path(doc)).endswith(".ipynb")
    ]


#: Executed notebooks kept in the jupyter-cache (each library change adds one per notebook).
CACHE_LIMIT = 60


def clean_api_stubs(folder: Path = API_STUBS) -> None:
    """Remove the autosummary stub pages (``*.rst``) of the last build; autosummary writes
    them anew, so a module that no longer exists leaves no page behind."""
    for stub in folder.glob("*.rst"):
        stub.unlink()


def _clean_api_stubs(app) -> None:
    clean_api_stubs(Path(app.srcdir) / API_STUBS.name)


def _quiet_kernels(app):
    """Give the notebook kernels an IPython profile that logs errors only.

    Each kernel otherwise prints ipykernel's "running over TCP without encryption" warning
    (the kernels are local and short-lived), one line per notebook, into the build output.
    The profile lives in the build folder; kernel errors and cell errors still show.
    """
    import os

    profile = Path(app.outdir).parent / "ipython" / "profile_default"
    profile.mkdir(parents=True, exist_ok=True)
    (profile / "ipython_kernel_config.py").write_text(
        'c.IPKernelApp.log_level = "ERROR"  # written by book_ext: a quiet book build\n'
    )
    # every figure's output carries a text alternative (book/figure_alt.py)
    (profile / "startup").mkdir(exist_ok=True)
    shutil.copyfile(FIGURE_ALT, profile / "startup" / "50-figure-alt.py")
    os.environ["IPYTHONDIR"] = str(profile.parent)


def _builder_inited(app):
    _quiet_kernels(app)
    if not hasattr(app.env, "tractorlib_hash"):
        app.env.tractorlib_hash = library_hash()
    cache_path = getattr(app.config, "nb_execution_cache_path", "")
    if cache_path and app.config.nb_execution_mode == "cache":
        from jupyter_cache import get_cache

        cache = get_cache(cache_path)
        if cache.get_cache_limit() != CACHE_LIMIT:
            cache.change_cache_limit(CACHE_LIMIT)


# -- explorers, MathJax trim, sizes ------------------------------------------------------------


def notebook_apps(folder: Path) -> list[str]:
    """The apps shown by widget cells of the notebooks in ``folder`` (in page order)."""
    names: list[str] = []
    for path in sorted(folder.glob("*.ipynb")):
        for cell in json.loads(path.read_text(encoding="utf-8")).get("cells", []):
            name = widget_app(cell)
            if name and name not in names:
                names.append(name)
    return names


def _page_explorers(app) -> dict:
    return getattr(app, "tractorlib_explorer_html", {})


def _start_explorers(app) -> None:
    """Start rendering every explorer that is not cached (in worker processes)."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    from tractorlib.widgets import explorer as ex

    names = notebook_apps(Path(app.srcdir) / "notebooks")
    cache = EXPLORER_CACHE / library_hash()
    app.tractorlib_explorer_cache = cache
    app.tractorlib_explorer_html = {name: explorer_html(name) for name in names}
    app.tractorlib_explorer_finish = {}
    app.tractorlib_executor = None
    todo = [n for n in names if not (cache / n / "manifest.json").is_file()]
    if EXPLORER_CACHE.is_dir():  # frames of older library versions
        for old in EXPLORER_CACHE.iterdir():
            if old != cache:
                shutil.rmtree(old, ignore_errors=True)
    if not todo:
        return
    executor = ProcessPoolExecutor(
        ex.worker_count(), mp_context=multiprocessing.get_context("spawn")
    )
    app.tractorlib_executor = executor
    for name in todo:
        shutil.rmtree(cache / name, ignore_errors=True)
        app.tractorlib_explorer_finish[name] = ex.start_explorer(
            ex.explorer_spec(name), cache / name, executor=executor
        )


def _finish_explorers(app, exc) -> None:
    """Wait for the frames, copy them into the book, trim MathJax, print and check sizes."""
    from sphinx.util import logging

    log = logging.getLogger(__name__)
    executor = getattr(app, "tractorlib_executor", None)
    try:
        for finish in getattr(app, "tractorlib_explorer_finish", {}).values():
            if exc is None:
                finish()
    finally:
        if executor is not None:
            executor.shutdown(cancel_futures=True)
    if exc is not None or app.builder.format != "html":
        return
    out = Path(app.outdir) / "_static" / "explorers"
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    cache = app.tractorlib_explorer_cache
    for name in app.tractorlib_explorer_html:
        shutil.copytree(cache / name, out / name, ignore=shutil.ignore_patterns("*.json"))
    trim_mathjax(Path(app.outdir) / "_static" / "mathjax")
    fix_pages(Path(app.outdir))
    write_search_snippets(Path(app.outdir))
    rank_equations(Path(app.outdir))
    for line, over in size_report(Path(app.outdir)):
        if over:
            log.warning("%s", line)
        else:
            log.info("%s", line)


def trim_mathjax(folder: Path, keep=MATHJAX_KEEP) -> int:
    """Delete the parts of the copied MathJax tree the book never loads; returns bytes freed."""
    if not folder.is_dir():
        return 0
    kept = {folder / k for k in keep}
    freed = 0
    for path in sorted(folder.rglob("*"), reverse=True):
        inside = any(path == k or k in path.parents for k in kept)
        holds = any(path in k.parents for k in kept)
        if inside or holds:
            continue
        if path.is_file():
            freed += path.stat().st_size
            path.unlink()
        elif path.is_dir() and not any(path.iterdir()):
            path.rmdir()
    return freed


def tree_bytes(folder: Path) -> int:
    """Bytes of every file under ``folder``."""
    return sum(p.stat().st_size for p in folder.rglob("*") if p.is_file())


def size_report(html_dir: Path) -> list[tuple[str, bool]]:
    """One line per explorer and one for the whole book: ``(text, over budget)``."""
    lines = []
    explorers = html_dir / "_static" / "explorers"
    for folder in (
        sorted(p for p in explorers.iterdir() if p.is_dir()) if explorers.is_dir() else []
    ):
        size = tree_bytes(folder)
        frames = len([p for p in folder.iterdir() if p.name.startswith("f")])
        lines.append(
            (
                f"explorer {folder.name}: {frames} frames, {size / 1e6:.2f} MB "
                f"(budget {EXPLORER_BUDGET / 1e6:.0f} MB)",
                size > EXPLORER_BUDGET,
            )
        )
    size = tree_bytes(html_dir)
    lines.append(
        (
            f"book: {size / 1e6:.1f} MB in {html_dir} (budget {BOOK_BUDGET / 1e6:.0f} MB)",
            size > BOOK_BUDGET,
        )
    )
    return lines


# -- search: equation numbers as words, snippets from file:// ----------------------------------

#: A dotted number ("14.21", "14.4") is one search term; everything else splits as in Sphinx.
NUMBER_WORD = r"\d+(?:\.\d+)+"


def _search_language():
    """Sphinx's English search, with equation numbers ("14.21") kept whole on both sides:
    the indexer (``split``) and the query splitter in the browser (``splitQuery``)."""
    from sphinx.search.en import SearchEnglish

    class SearchEnglishNumbers(SearchEnglish):
        _word_re = re.compile(NUMBER_WORD + r"|\w+")
        js_splitter_code = (
            "function splitQuery(query) {\n"
            "  return query.match(/" + NUMBER_WORD.replace("\\", "\\") + "|"
            "[\\p{Letter}\\p{Number}_\\p{Emoji_Presentation}]+/gu) || [];\n"
            "}\n"
        )

        def stem(self, word: str) -> str:
            return word if re.fullmatch(NUMBER_WORD, word) else super().stem(word)

    return SearchEnglishNumbers


class _SectionText:
    """Text of each ``<section id=...>`` of a page's main block (for search snippets), with
    its formulas as plain text (:func:`tex_to_text`) and the equation numbers its display
    math defines: ``sections = [[id, text, [tag, ...]], ...]``."""

    def __init__(self, text: str):
        from html.parser import HTMLParser

        self.sections: list[list] = []
        stack: list[int] = []
        skip = [0]
        main = [False]
        math: list = []  # [tag name, depth, display?, tex] while inside a formula
        sections = self.sections

        def add(data):
            ids = [i for i in stack if i >= 0]
            if main[0] and not skip[0] and ids:
                sections[ids[-1]][1] += data
                return sections[ids[-1]]
            return None

        class Parser(HTMLParser):
            def handle_starttag(self, tag, attrs):
                a = dict(attrs)
                classes = (a.get("class") or "").split()
                if math:
                    if tag == math[0]:
                        math[1] += 1
                    return
                if "math" in classes and tag in ("span", "div"):
                    math[:] = [tag, 1, tag == "div", ""]
                    return
                if tag == "main" or a.get("role") == "main":
                    main[0] = True
                if tag in ("script", "style") or "headerlink" in classes:
                    skip[0] += 1
                if main[0] and tag == "section" and a.get("id"):
                    sections.append([a["id"], "", []])
                    stack.append(len(sections) - 1)
                elif tag == "section":
                    stack.append(-1)

            def handle_endtag(self, tag):
                if math:
                    if tag == math[0]:
                        math[1] -= 1
                        if math[1] == 0:
                            tex = math[3]
                            section = add(" " + tex_to_text(tex) + " ")
                            if section is not None and math[2]:
                                section[2].extend(_TAG.findall(tex))
                            math.clear()
                    return
                if tag in ("script", "style") or (tag == "a" and skip[0] > 0):
                    skip[0] = max(0, skip[0] - 1)
                if tag == "section" and stack:
                    stack.pop()

            def handle_data(self, data):
                if math:
                    math[3] += data
                else:
                    add(data)

        Parser().feed(text)
        for item in self.sections:
            item[1] = " ".join(item[1].split())


def _pages(html_dir: Path) -> dict[str, list[list]]:
    """Every content page of the built book: page name -> :class:`_SectionText` sections."""
    pages = {}
    for page in sorted(html_dir.rglob("*.html")):
        rel = page.relative_to(html_dir)
        if rel.parts[0] in ("_static", "_sources") or rel.name in ("search.html", "genindex.html"):
            continue
        pages[rel.with_suffix("").as_posix()] = _SectionText(page.read_text("utf-8")).sections
    return pages


def write_search_snippets(html_dir: Path) -> Path:
    """``_static/search_snippets.js``: every page's text by section, for the search page."""
    pages = {doc: [s[:2] for s in sections] for doc, sections in _pages(html_dir).items()}
    out = html_dir / "_static" / "search_snippets.js"
    out.write_text(
        "window.tractorlibSnippets = " + json.dumps(pages, separators=(",", ":")) + ";\n",
        encoding="utf-8",
    )
    return out


# -- accessibility (WCAG 2.1 AA): what the theme and the docutils writer leave out -----------

#: pydata-sphinx-theme's navigation toggle: a ``<summary>`` holding only a chevron icon
#: (axe ``summary-name``). The link it follows names the subsections it opens.
_NAV_TOGGLE = re.compile(
    r'(<a class="reference internal"[^>]*>(?P<text>(?:(?!</a>).)*)</a>\s*'
    r'<details(?: open="open")?>\s*'
    r"<summary>)(?P<toggle>\s*<span class=\"toctree-toggle\")",
    re.DOTALL,
)
#: A summary that is still nameless after that (a toggle with no link before it).
_BARE_TOGGLE = re.compile(r'<summary>(\s*<span class="toctree-toggle")')


def _strip_tags(text: str) -> str:
    return " ".join(html.unescape(re.sub(r"<[^>]+>", " ", text)).split())


def fix_page_html(text: str) -> str:
    """A built page with what axe-core's WCAG 2.0/2.1 A and AA rules miss in the theme added.

    * every navigation toggle (``<summary>`` with an icon only) gets a visually hidden name,
      "subsections of <page>";
    * the bibliography's entries (docutils ``role="doc-biblioentry"``, a role deprecated in
      DPUB-ARIA 1.1) become the ``listitem`` children that their ``role="list"`` needs;
    * the module index's toggle images (alt text "-") say what they do.

    Applying it twice changes nothing.

    >>> page = ('<a class="reference internal" href="a.html">14.4 Static</a><details>'
    ...         '<summary><span class="toctree-toggle" role="presentation"></span></summary>')
    >>> print(fix_page_html(page).split("<summary>")[1][:67])
    <span class="tl-sr-only">Show the subsections of 14.4 Static</span>
    >>> two = '<a class="reference internal" href="b.html">B</a></li><li>' + page
    >>> print(fix_page_html(two).split("<summary>")[1][:67])
    <span class="tl-sr-only">Show the subsections of 14.4 Static</span>
    """

    def name(m):
        label = html.escape(f"Show the subsections of {_strip_tags(m.group('text'))}")
        return f'{m.group(1)}<span class="tl-sr-only">{label}</span>{m.group("toggle")}'

    if "tl-sr-only" not in text:  # not fixed already
        text = _NAV_TOGGLE.sub(name, text)
        text = _BARE_TOGGLE.sub(
            r'<summary><span class="tl-sr-only">Show the subsections</span>\1', text
        )
    # the module index's collapse toggles are images with the alt text "-"
    text = re.sub(
        r'(<img [^>]*class="toggler"[^>]*)alt="-"', r'\1alt="Show or hide the submodules"', text
    )
    return text.replace('role="doc-biblioentry"', 'role="listitem"')


def fix_pages(html_dir: Path) -> int:
    """Apply :func:`fix_page_html` to every page of the built book; returns pages changed."""
    changed = 0
    for page in html_dir.rglob("*.html"):
        if "_static" in page.relative_to(html_dir).parts:
            continue
        text = page.read_text("utf-8")
        fixed = fix_page_html(text)
        if fixed != text:
            page.write_text(fixed, "utf-8")
            changed += 1
    return changed


def _image_alt_from_output():
    """Let myst-nb give a figure's ``<img>`` the ``alt`` text its output metadata carries
    (``book/figure_alt.py`` puts it there); without one, the image keeps myst-nb's."""
    from myst_nb.core.render import NbElementRenderer

    original = NbElementRenderer.render_image
    if getattr(original, "_tractorlib", False):
        return

    def render_image(self, data):
        nodes_ = original(self, data)
        alt = (data.output_metadata or {}).get(data.mime_type, {}).get("alt")
        if alt:
            for node in nodes_:
                if "alt" not in node.attributes or not node["alt"]:
                    node["alt"] = str(alt)
        return nodes_

    render_image._tractorlib = True
    NbElementRenderer.render_image = render_image


# -- search: equations ranked at the section that defines them, plain-text snippets ----------

_GREEK = {
    "alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "epsilon": "ε", "varepsilon": "ε",
    "zeta": "ζ", "eta": "η", "theta": "θ", "vartheta": "θ", "iota": "ι", "kappa": "κ",
    "lambda": "λ", "mu": "μ", "nu": "ν", "xi": "ξ", "pi": "π", "rho": "ρ", "sigma": "σ",
    "tau": "τ", "upsilon": "υ", "phi": "φ", "varphi": "φ", "chi": "χ", "psi": "ψ",
    "omega": "ω", "Gamma": "Γ", "Delta": "Δ", "Theta": "Θ", "Lambda": "Λ", "Xi": "Ξ",
    "Pi": "Π", "Sigma": "Σ", "Phi": "Φ", "Psi": "Ψ", "Omega": "Ω",
    "cdot": "·", "times": "×", "le": "≤", "leq": "≤", "ge": "≥", "geq": "≥", "ne": "≠",
    "neq": "≠", "approx": "≈", "pm": "±", "infty": "∞", "partial": "∂", "sum": "Σ",
    "int": "∫", "to": "→", "rightarrow": "→", "Rightarrow": "⇒", "degree": "°", "circ": "°",
    "prime": "′", "ldots": "...", "dots": "...", "cdots": "...", "sim": "~", "propto": "∝",
}  # fmt: skip
_TEX_GROUP = r"\{([^{}]*)\}"


def tex_to_text(tex: str) -> str:
    r"""A TeX formula as plain text for a search snippet (no backslash commands left).

    >>> tex_to_text(r"\(B_n = \frac{CI\,b\,d}{W}\)")
    'B_n = (CI b d)/(W)'
    >>> tex_to_text(r"\[\tan\theta \le \mu \tag{14.14}\]")
    'tan θ ≤ μ (14.14)'
    """
    s = tex.strip()
    s = re.sub(r"^(\\\(|\\\[|\$\$?)|(\\\)|\\\]|\$\$?)$", "", s).strip()
    s = re.sub(r"\\tag\*?" + _TEX_GROUP, r" (\1)", s)
    s = re.sub(r"\\(?:begin|end)" + _TEX_GROUP + r"(?:\{[^{}]*\})?", " ", s)
    s = re.sub(
        r"\\(?:text|mathrm|mathit|mathbf|mathsf|operatorname|textrm|textit|mbox|boldsymbol)"
        + _TEX_GROUP,
        r"\1",
        s,
    )
    for _ in range(6):  # innermost first
        s = re.sub(r"\\[dt]?frac\s*" + _TEX_GROUP + r"\s*" + _TEX_GROUP, r"(\1)/(\2)", s)
        s = re.sub(r"\\sqrt\s*" + _TEX_GROUP, r"√(\1)", s)
        s = re.sub(r"\\(?:bar|hat|tilde|vec|dot|ddot|overline)\s*" + _TEX_GROUP, r"\1", s)
    s = re.sub(r"\\(left|right|big|Big|bigg|Bigg)\b", "", s)
    s = re.sub(r"\\([A-Za-z]+)\s?", lambda m: _GREEK.get(m.group(1), m.group(1)) + " ", s)
    s = re.sub(r"\\\\", "; ", s)
    s = re.sub(r"\\.", " ", s)  # \, \; \! \  and escaped characters
    s = s.replace("\\", " ").replace("&", " ").replace("{", "").replace("}", "")
    s = re.sub(r"\s+([,.;:)])", r"\1", " ".join(s.split()))
    return re.sub(r"([(])\s+", r"\1", s).strip()


#: The chapter's pages, where its equations are defined (others may show them again).
CHAPTER_PAGES = ("notebooks/14-",)
#: ``\tag{14.21}`` in a display equation's TeX.
_TAG = re.compile(r"\\tag\*?\{\s*([0-9][0-9.]*[0-9])\s*\}")


def equation_sections(html_dir: Path) -> dict[str, list[tuple[str, str]]]:
    """Equation number -> ``[(page, section id), ...]`` of the sections whose display math
    defines it (carries its ``\\tag``)."""
    found: dict[str, list[tuple[str, str]]] = {}
    for doc, sections in _pages(html_dir).items():
        for ident, _text, tags in sections:
            for tag in tags:
                if (doc, ident) not in found.setdefault(tag, []):
                    found[tag].append((doc, ident))
    return found


def rank_equations(html_dir: Path) -> int:
    """Put every numbered equation into Sphinx's search index as an index entry of the
    section that defines it, so that searching "14.21" lists that section first (index
    entries score above full-text matches); returns the entries added."""
    index_file = html_dir / "searchindex.js"
    if not index_file.is_file():
        return 0
    text = index_file.read_text("utf-8")
    head, tail = "Search.setIndex(", ")"
    body = text.strip()
    if not (body.startswith(head) and body.endswith(tail)):
        return 0
    index = json.loads(body[len(head) : -len(tail)])
    docs = {d: i for i, d in enumerate(index["docnames"])}
    entries = index.setdefault("indexentries", {})
    added = 0
    for tag, places in equation_sections(html_dir).items():
        # an equation shown again (the homework, the summary) is defined on its chapter page
        chapter = [(d, i) for d, i in places if d.startswith(CHAPTER_PAGES)]
        rows = [[docs[d], ident, True] for d, ident in chapter or places if d in docs]
        if rows:
            entries[tag] = rows
            added += len(rows)
    index_file.write_text(head + json.dumps(index, separators=(",", ":")) + tail, "utf-8")
    return added


def _page_context(app, pagename, templatename, context, doctree):
    if pagename == "search":
        app.add_js_file("search_snippets.js")
        app.add_js_file("search_offline.js")


class _NoConfigDump:
    """Drops myst-parser's and myst-nb's dump of their whole configuration (an info line of
    a few thousand characters on every build); their warnings pass."""

    def filter(self, record) -> bool:
        import logging

        return record.levelno > logging.INFO or "Config(" not in str(record.msg % record.args)


def setup(app):
    import logging

    from sphinx import search

    for name in ("sphinx.myst_parser.sphinx_ext.main", "sphinx.myst_nb.sphinx_ext"):
        logging.getLogger(name).addFilter(_NoConfigDump())
    search.languages["en"] = _search_language()
    _image_alt_from_output()
    # before autosummary generates the stubs (its builder-inited handler has priority 500)
    app.connect("builder-inited", _clean_api_stubs, priority=400)
    app.connect("builder-inited", _builder_inited)
    app.connect("builder-inited", _start_explorers)
    # after sphinx-mathjax-offline copies MathJax (its build-finished handler, priority 500)
    app.connect("build-finished", _finish_explorers, priority=800)
    app.connect("html-page-context", _page_context)
    app.connect("env-get-outdated", _env_get_outdated)
    app.connect("source-read", _source_read)
    app.connect("doctree-read", _doctree_read)
    return {"parallel_read_safe": True, "parallel_write_safe": True, "env_version": 1}
