"""Local Sphinx extension of the tractorlib book (registered in ``book/conf.py``).

1. **Widget convention** (``book/README.md``): a notebook cell tagged ``widget`` is removed
   from the page (it is still executed); the next code cell must be tagged ``static-twin`` and
   gets a short note in front of it.  Every notebook page gets a note saying which notebook it
   is and how to open it in JupyterLab (``make lab``).
2. **Figures from the current library**: a hidden code cell holding a hash of the
   ``tractorlib`` sources and data files is put in every notebook, so myst-nb's execution cache
   (keyed on the code cells) re-executes the notebooks whenever the library changes, and
   Sphinx re-reads every notebook and the API page when that hash differs from the last build.
3. **API reference**: ``api.md`` gets one ``automodule`` section per public ``tractorlib``
   module found on disk, so a new module appears in the book by itself.

The functions are plain (no Sphinx state) so that ``tests/test_book.py`` can test them.
"""

from __future__ import annotations

import hashlib
import json
import pkgutil
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
WIDGET_TAG = "widget"
TWIN_TAG = "static-twin"
NOTE_TAG = "book-note"


def library_hash(root: Path = ROOT) -> str:
    """Hash of every ``tractorlib/**/*.py`` and ``data/*`` file (names and contents)."""
    digest = hashlib.sha256()
    files = sorted((root / "tractorlib").rglob("*.py")) + sorted((root / "data").glob("*"))
    for path in files:
        if path.is_file() and "__pycache__" not in path.parts:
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


def library_modules() -> list[str]:
    """Every public module of ``tractorlib`` (found on disk, sorted by name)."""
    import tractorlib

    names = []
    for info in pkgutil.walk_packages(tractorlib.__path__, prefix="tractorlib."):
        if any(part.startswith("_") for part in info.name.split(".")):
            continue
        names.append(info.name)
    return sorted(names)


def api_sections(modules: list[str]) -> str:
    """MyST text with one autodoc section per module."""
    return "".join(
        f"\n## `{name}`\n\n```{{eval-rst}}\n.. automodule:: {name}\n```\n" for name in modules
    )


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


#: ``|x|`` outside backticks: in a numpydoc docstring it is an absolute value, not a docutils
#: substitution reference (which would be an "Undefined substitution" error).
_BARS = re.compile(r"(?<![\\|])\|(\S(?:[^|`]*?\S)?)\|(?![|_\w])")
_BACKTICKS = re.compile(r"(``.*?``|`[^`]*`)")


def escape_absolute_values(lines: list[str]) -> list[str]:
    r"""Escape ``|x|`` (absolute value) in docstring lines, outside code, math and doctests.

    >>> escape_absolute_values(["Valid for |beta| < pi/2 and :math:`|x| < 1`."])
    ['Valid for \\|beta\\| < pi/2 and :math:`|x| < 1`.']
    >>> escape_absolute_values(["``|x|`` and a link |name|_"])
    ['``|x|`` and a link |name|_']
    """
    out = []
    in_doctest = False
    for line in lines:
        stripped = line.strip()
        if stripped.startswith(">>>"):
            in_doctest = True
        elif not stripped:
            in_doctest = False
        if in_doctest or stripped.startswith("| "):
            out.append(line)
            continue
        parts = _BACKTICKS.split(line)
        out.append(
            "".join(
                part if part.startswith("`") else _BARS.sub(r"\\|\1\\|", part) for part in parts
            )
        )
    return out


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
    elif docname == "api":
        source[0] += api_sections(library_modules())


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


_UNDERLINE = re.compile(r"^(\s*)([-=~^])\2{2,}\s*$")


def fit_underlines(lines: list[str]) -> list[str]:
    """Lengthen a section underline that is shorter than its title (a docutils warning).

    >>> fit_underlines(["Constraint modes (``mode``)", "-------"])
    ['Constraint modes (``mode``)', '---------------------------']
    """
    out = list(lines)
    for i in range(1, len(out)):
        match = _UNDERLINE.match(out[i])
        title = out[i - 1].rstrip()
        if match and title.strip() and not _UNDERLINE.match(title):
            indent, char = match.group(1), match.group(2)
            if title.startswith(indent) and len(out[i].rstrip()) < len(title):
                out[i] = indent + char * (len(title) - len(indent))
    return out


def _process_docstring(app, what, name, obj, options, lines) -> None:
    lines[:] = fit_underlines(escape_absolute_values(lines))


def _env_get_outdated(app, env, added, changed, removed):
    """Re-read every notebook and the API page when the library changed since the last build."""
    current = library_hash()
    previous = getattr(env, "tractorlib_hash", None)
    env.tractorlib_hash = current
    if previous == current:
        return []
    return [
        doc for doc in env.found_docs if doc == "api" or str(env.doc2path(doc)).endswith(".ipynb")
    ]


#: Executed notebooks kept in the jupyter-cache (each library change adds one per notebook).
CACHE_LIMIT = 60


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
    app.connect("builder-inited", _builder_inited)
    app.connect("env-get-outdated", _env_get_outdated)
    app.connect("source-read", _source_read)
    app.connect("doctree-read", _doctree_read)
    app.connect("autodoc-process-docstring", _process_docstring)
    return {"parallel_read_safe": True, "parallel_write_safe": True, "env_version": 1}
