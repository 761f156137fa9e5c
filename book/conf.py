"""Sphinx configuration of the tractorlib book (Sphinx + myst-nb + sphinx-book-theme).

The book must build and be read without network access (see ``book/README.md``):

* MathJax 3 is served from ``_static/mathjax`` (installed by ``book/fetch_mathjax.py``);
* myst-nb's require.js / ipywidgets embed scripts (CDN) are switched off;
* widget cells (tag ``widget``) are removed, their static twins (tag ``static-twin``) shown;
* every notebook is executed at build time (cached), so figures come from the current library.
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

BOOK = Path(__file__).resolve().parent
ROOT = BOOK.parent
sys.path.insert(0, str(BOOK))  # fetch_mathjax, book_ext (the library is installed editable)

import fetch_mathjax  # noqa: E402

# -- Project -------------------------------------------------------------------------------
project = "tractorlib: Chassis Mechanics (Chapter 14)"
author = "tractorlib contributors"
copyright = "2026, tractorlib contributors (code and notebooks, MIT)"
language = "en"

extensions = [
    "myst_nb",
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.mathjax",
    "sphinxcontrib.bibtex",
    "book_ext",  # book/book_ext.py: widget-cell convention, notebook notes, API page
]

root_doc = "index"
exclude_patterns = [
    "_build",
    "README.md",
    "**/.ipynb_checkpoints",
    "notebooks/_src",
    "notebooks/README.md",
    "notebooks/**/*.md",
    "notebooks/**/*.py",
]
templates_path: list[str] = []

# -- MyST / myst-nb ----------------------------------------------------------------------------
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_dmath_double_inline = True
myst_heading_anchors = 3

nb_execution_mode = "cache"
nb_execution_cache_path = str(BOOK / "_build" / ".jupyter_cache")
nb_execution_timeout = 120  # seconds per notebook
nb_execution_raise_on_error = True  # an exception in a notebook fails the build
nb_execution_show_tb = True
nb_merge_streams = True
# myst-nb would add require.js and the ipywidgets embed manager from a CDN: never.
nb_ipywidgets_js: dict = {}
nb_render_markdown_format = "myst"

# -- Math: MathJax 3 from the book's own static files ------------------------------------------
MATHJAX_STATIC = BOOK / "_build" / "mathjax" / "static"
#: The parts of the MathJax ``es5`` tree the book needs: the TeX->CHTML bundle, the TeX
#: extensions it may autoload, the CHTML output and its woff fonts, the menu and a11y parts.
MATHJAX_PARTS = ["tex-chtml.js", "input", "output", "ui", "a11y", "adaptors", "sre"]


def _stage_mathjax() -> None:
    """Copy the cached MathJax package into a folder that Sphinx copies to ``_static``."""
    es5 = fetch_mathjax.es5_dir()
    if fetch_mathjax.installed_version() is None:
        raise RuntimeError(
            f"MathJax 3 is not installed in {es5.parent}. Run `make book` (or "
            "`python book/fetch_mathjax.py`) once to install it from the npm registry."
        )
    target = MATHJAX_STATIC / "mathjax"
    stamp = target / ".version"
    version = fetch_mathjax.installed_version()
    if stamp.is_file() and stamp.read_text() == version:
        return
    shutil.rmtree(target, ignore_errors=True)
    target.mkdir(parents=True)
    for part in MATHJAX_PARTS:
        src = es5 / part
        if src.is_dir():
            shutil.copytree(src, target / part)
        else:
            shutil.copy2(src, target / part)
    stamp.write_text(version)


_stage_mathjax()
mathjax_path = "mathjax/tex-chtml.js"  # relative to _static
mathjax3_config = {
    # Equations carry the chapter's own numbers with \tag{14.17}; nothing is auto-numbered.
    "tex": {"tags": "none"},
}

# -- Bibliography ----------------------------------------------------------------------------
bibtex_bibfiles = ["references.bib"]
bibtex_default_style = "plain"
bibtex_reference_style = "author_year"

# -- API reference (numpydoc docstrings through napoleon) ---------------------------------------
autodoc_default_options = {"members": True, "show-inheritance": True}
autodoc_member_order = "bysource"
autodoc_typehints = "description"
napoleon_google_docstring = False
napoleon_numpy_docstring = True
napoleon_use_rtype = False
napoleon_use_ivar = True
napoleon_preprocess_types = False
# Result objects document their fields under these headings (numpydoc-style lists).
napoleon_custom_sections = [("Fields", "params_style"), ("Extra fields", "params_style")]

# -- HTML ------------------------------------------------------------------------------------
html_theme = "sphinx_book_theme"
html_title = "tractorlib — Chassis Mechanics"
html_static_path = ["_static", str(MATHJAX_STATIC)]
html_css_files = ["book.css"]
html_theme_options = {
    "use_download_button": True,
    "use_fullscreen_button": False,
    "use_repository_button": False,
    "show_toc_level": 2,
    "navigation_with_keys": False,
}
# pydata-sphinx-theme logs a console error when no default colour mode is given.
html_context = {"default_mode": "light"}
html_show_sourcelink = False
html_last_updated_fmt = None
html_copy_source = True  # the download button offers the .ipynb / .md source
