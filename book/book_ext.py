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

All the build-time work (hashing, the jupyter-cache limit, the stub clean-up) runs in Sphinx
event handlers registered by :func:`setup`, never when ``conf.py`` is imported. The other
functions are plain (no Sphinx state) so that ``tests/test_book.py`` can test them.
"""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
#: Where autosummary writes the API stub pages (``:toctree: api`` in ``book/api.md``).
API_STUBS = Path(__file__).resolve().parent / "api"
WIDGET_TAG = "widget"
TWIN_TAG = "static-twin"
NOTE_TAG = "book-note"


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
        " Its slider apps are replaced here by static figures (sweeps and animations); "
        "to move the sliders, open the notebook in JupyterLab."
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


def twin_note(notebook: str) -> str:
    """The note put in front of every static-twin cell."""
    return (
        ":::{note}\n"
        f"In the notebook (`make lab`, then open `{notebook}`) a slider app sits here. The "
        "figure below is its static twin: the same analysis over the sliders' range.\n"
        ":::\n"
    )


def _tags(cell: dict) -> list[str]:
    return list(cell.get("metadata", {}).get("tags", []))


def preprocess_notebook(nb: dict, notebook: str, source_hash: str = "") -> tuple[dict, list[str]]:
    """Apply the book's cell-tag convention to a notebook (a JSON dict), in place.

    Parameters
    ----------
    nb : dict
        The notebook, as loaded by ``json.loads``.
    notebook : str
        Its file name (shown in the notes).
    source_hash : str
        Library hash to put in a hidden code cell (changes the execution-cache key).

    Returns
    -------
    nb : dict
        The same notebook.
    problems : list of str
        One message per ``widget`` cell whose next code cell is not tagged ``static-twin``.
    """
    cells = nb.get("cells", [])
    out: list[dict] = []
    problems: list[str] = []
    has_widgets = False
    for i, cell in enumerate(cells):
        tags = _tags(cell)
        if WIDGET_TAG in tags:
            has_widgets = True
            if "remove-cell" not in tags:
                cell.setdefault("metadata", {})["tags"] = tags + ["remove-cell"]
            following = [c for c in cells[i + 1 :] if c.get("cell_type") == "code"]
            if not following or TWIN_TAG not in _tags(following[0]):
                problems.append(
                    f"cell {i} is tagged {WIDGET_TAG!r} but the next code cell is not tagged "
                    f"{TWIN_TAG!r} (every slider app needs a static twin; see book/README.md)"
                )
        if TWIN_TAG in tags:
            out.append(_markdown_cell(twin_note(notebook), f"book-twin-note-{i}"))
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
        nb, problems = preprocess_notebook(
            json.loads(source[0]), path.name, app.env.tractorlib_hash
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


def _builder_inited(app):
    if not hasattr(app.env, "tractorlib_hash"):
        app.env.tractorlib_hash = library_hash()
    cache_path = getattr(app.config, "nb_execution_cache_path", "")
    if cache_path and app.config.nb_execution_mode == "cache":
        from jupyter_cache import get_cache

        cache = get_cache(cache_path)
        if cache.get_cache_limit() != CACHE_LIMIT:
            cache.change_cache_limit(CACHE_LIMIT)


def setup(app):
    # before autosummary generates the stubs (its builder-inited handler has priority 500)
    app.connect("builder-inited", _clean_api_stubs, priority=400)
    app.connect("builder-inited", _builder_inited)
    app.connect("env-get-outdated", _env_get_outdated)
    app.connect("source-read", _source_read)
    app.connect("doctree-read", _doctree_read)
    return {"parallel_read_safe": True, "parallel_write_safe": True, "env_version": 1}
