"""Try first, then reveal: worked solutions a notebook shows only when a student asks.

The convention (any notebook, see ``notebooks/_src/build.py``):

* a cell tagged ``solution`` (markdown or code) belongs to a worked solution; consecutive
  ``solution`` cells form one **block**, named by the tag ``solution:NAME`` on its first
  cell, or else by the problem number that starts the last heading above it ("## 14.6 ..."
  gives ``14.6``), or else by that heading's text;
* :func:`split_solutions` takes every block out of the notebook, puts one **reveal cell**
  (``reveal("14.6")``, tag ``reveal``) in its place, and packs the blocks into one
  **pack cell** (tag ``solution-pack``, after the first code cell) whose source shows no
  solution: compressed and base64-encoded text under a comment line;
* in the kernel the pack cell defines ``solution`` (a :class:`Solutions`) and ``reveal``
  (its :meth:`Solutions.button`). Running the cells shows buttons, never a solution;
  ``solution("14.6")`` or a click on the button shows that one block: its markdown, and its
  code run with its output, in a namespace of its own that starts from the notebook's names
  (nothing a solution defines overwrites a student's variables). Blocks above it are run
  first, silently (their names may be used), and never shown;
* :func:`expand_solutions` puts the blocks back (the book: markdown in closed
  ``<details>``, code cells tagged ``hide-cell``).

>>> import nbformat
>>> nb = nbformat.v4.new_notebook()
>>> nb.cells = [nbformat.v4.new_markdown_cell("## 14.1 Weighing"),
...             nbformat.v4.new_code_cell("x = 2"),
...             nbformat.v4.new_markdown_cell("l = 1196.5 mm", metadata={"tags": ["solution"]})]
>>> nb = split_solutions(nb)
>>> [c.source.splitlines()[0][:30] for c in nb.cells]
['## 14.1 Weighing', 'x = 2', '# Worked solutions, packed: Ru', 'reveal("14.1")  # the worked s']
>>> any("1196.5" in c.source for c in nb.cells)
False
>>> [c.source for c in expand_solutions(nb).cells][-1]
'l = 1196.5 mm'
"""

from __future__ import annotations

import ast
import base64
import contextlib
import difflib
import io
import json
import re
import sys
import zlib
from dataclasses import dataclass

import nbformat

from .. import _validate as _v
from ..errors import InputError

__all__ = [
    "SOLUTION_TAG",
    "REVEAL_TAG",
    "PACK_TAG",
    "Block",
    "Solutions",
    "solution_blocks",
    "split_solutions",
    "expand_solutions",
    "pack",
    "unpack",
    "notebook_blocks",
]

SOLUTION_TAG = "solution"
REVEAL_TAG = "reveal"
PACK_TAG = "solution-pack"
_NAME_TAG = "solution:"
_HEADING = re.compile(r"^#{1,6}\s+(.+?)\s*$", re.MULTILINE)
_NUMBER = re.compile(r"^(?:Prob(?:lem)?\.?\s*)?(\d+\.\d+[a-z]?)\b")
_WRAP = 76


@dataclass(frozen=True)
class Block:
    """One worked solution: its name and its cells ``(cell_type, source, tags)``."""

    key: str
    cells: tuple

    @property
    def code(self):
        """The sources of its code cells."""
        return tuple(src for kind, src, _ in self.cells if kind == "code")


def _tags(cell):
    return list(cell.get("metadata", {}).get("tags", []))


def _source(cell):
    src = cell.get("source", "")
    return "".join(src) if isinstance(src, list) else src


def _explicit(tags):
    for tag in tags:
        if tag.startswith(_NAME_TAG) and len(tag) > len(_NAME_TAG):
            return tag[len(_NAME_TAG) :]
    return None


def _is_solution(cell):
    return any(t == SOLUTION_TAG or t.startswith(_NAME_TAG) for t in _tags(cell))


def solution_blocks(cells):
    """Group cells into solution blocks.

    Returns a list whose items are either a cell (not a solution) or a :class:`Block`
    (in place of its cells), in notebook order. Names repeated in one notebook get
    " (2)", " (3)"... appended.
    """
    if not isinstance(cells, (list, tuple)) or not all(isinstance(c, dict) for c in cells):
        raise InputError("cells", _v._describe(cells), "a list of notebook cells (dicts)")
    out, seen, heading = [], {}, "Solution"
    current = None
    for cell in cells:
        tags = _tags(cell)
        if not _is_solution(cell):
            current = None
            out.append(cell)
            if cell.get("cell_type") == "markdown":
                heads = _HEADING.findall(_source(cell))
                if heads:
                    heading = heads[-1]
            continue
        name = _explicit(tags)
        if current is None or (name is not None and name != current[0]):
            if name is None:
                m = _NUMBER.match(heading)
                name = m.group(1) if m else heading
            base, n = name, seen.get(name, 0) + 1
            seen[name] = n
            key = base if n == 1 else f"{base} ({n})"
            current = (name, [])
            out.append((key, current[1]))
        keep = [t for t in tags if t != SOLUTION_TAG and not t.startswith(_NAME_TAG)]
        current[1].append((cell.get("cell_type"), _source(cell), tuple(keep)))
    return [Block(x[0], tuple(x[1])) if isinstance(x, tuple) else x for x in out]


def pack(blocks):
    """The blocks as compressed, base64-encoded text (lines of 76 characters)."""
    blocks = _blocks(blocks)
    data = [{"key": b.key, "cells": [list(c[:2]) + [list(c[2])] for c in b.cells]} for b in blocks]
    raw = json.dumps(data, ensure_ascii=False, separators=(",", ":")).encode()
    text = base64.b64encode(zlib.compress(raw, 9)).decode("ascii")
    return "\n".join(text[i : i + _WRAP] for i in range(0, len(text), _WRAP))


def _blocks(blocks):
    if not isinstance(blocks, (list, tuple)) or not all(isinstance(b, Block) for b in blocks):
        raise InputError("blocks", _v._describe(blocks), "a list of Block")
    return tuple(blocks)


def unpack(text):
    """The blocks of :func:`pack` text (whitespace ignored)."""
    if not isinstance(text, str):
        raise InputError("text", _v._describe(text), "the text of pack(blocks)")
    try:
        raw = zlib.decompress(base64.b64decode("".join(text.split()), validate=True))
        data = json.loads(raw.decode())
        return tuple(
            Block(d["key"], tuple((k, s, tuple(t)) for k, s, t in d["cells"])) for d in data
        )
    except (ValueError, zlib.error, KeyError, TypeError):
        raise InputError("text", _v._describe(text[:40]), "the text of pack(blocks)") from None


def _pack_source(blocks):
    body = "\n".join(f'    "{line}"' for line in pack(blocks).splitlines())
    return (
        "# Worked solutions, packed: Run All shows none. Ask: solution(...) or the buttons.\n"
        "from tractorlib.homework.reveal import Solutions\n\n"
        f"solution = Solutions.unpack(\n{body}\n)\n"
        "reveal = solution.button"
    )


def _reveal_source(key):
    q = json.dumps(key, ensure_ascii=False)  # a Python string literal too, quotes escaped
    return f"reveal({q})  # the worked solution, when you ask: click (or solution({q}))"


def _new_cell(kind, source, tags=(), **meta):
    make = nbformat.v4.new_markdown_cell if kind == "markdown" else nbformat.v4.new_code_cell
    cell = make(source)
    if tags:
        cell.metadata["tags"] = list(tags)
    cell.metadata.update(meta)
    return cell


def split_solutions(nb):
    """Replace each solution block of ``nb`` by a reveal cell; add the pack cell.

    The pack cell goes after the first code cell that precedes the first block (first if
    there is none). A notebook without solution cells is returned unchanged. Returns ``nb``
    (changed in place).
    """
    cells = _cells("nb", nb)
    items = solution_blocks(cells)
    blocks = [x for x in items if isinstance(x, Block)]
    if not blocks:
        return nb
    out, at = [], None
    for x in items:
        if isinstance(x, Block):
            if at is None:
                at = next((i + 1 for i, c in enumerate(out) if c.get("cell_type") == "code"), 0)
            out.append(
                _new_cell(
                    "code",
                    _reveal_source(x.key),
                    [REVEAL_TAG, "nbval-ignore-output"],
                    tractorlib={"role": "reveal", "solution": x.key},
                )
            )
        else:
            out.append(x)
    out.insert(
        at,
        _new_cell(
            "code",
            _pack_source(blocks),
            [PACK_TAG, "remove-cell"],
            jupyter={"source_hidden": True},
            tractorlib={"role": "solution-pack"},
        ),
    )
    nb["cells"] = out
    return nb


def _cells(name, nb):
    if not isinstance(nb, dict) or not isinstance(nb.get("cells"), list):
        raise InputError(name, _v._describe(nb), "a notebook (nbformat.NotebookNode or dict)")
    return nb["cells"]


def _pack_text(source):
    """The packed text inside a pack cell's source."""
    return "".join(re.findall(r'^\s*"([A-Za-z0-9+/=]*)"\s*$', source, re.MULTILINE))


def notebook_blocks(nb):
    """The blocks packed in a notebook (its pack cell), or () without one."""
    for cell in _cells("nb", nb):
        if PACK_TAG in _tags(cell):
            return unpack(_pack_text(_source(cell)))
    return ()


def expand_solutions(nb, hide_code=True):
    """Put the packed blocks back in place of their reveal cells (for the book).

    Markdown cells come back tagged ``solution``; code cells also get ``hide-cell`` when
    ``hide_code`` (unless already tagged ``hide-*`` or ``remove-*``). Works on nbformat
    notebooks and on plain JSON dicts. Returns ``nb`` (changed in place).
    """
    cells = _cells("nb", nb)
    hide_code = _v.flag("hide_code", hide_code)
    blocks = {b.key: b for b in notebook_blocks(nb)}
    if not blocks:
        return nb
    dict_style = not hasattr(nb, "cells")
    out = []
    for cell in cells:
        tags = _tags(cell)
        if PACK_TAG in tags:
            continue
        key = cell.get("metadata", {}).get("tractorlib", {}).get("solution")
        if REVEAL_TAG not in tags or key not in blocks:
            out.append(cell)
            continue
        for i, (kind, src, keep) in enumerate(blocks[key].cells):
            t = [SOLUTION_TAG, *keep]
            if (
                kind == "code"
                and hide_code
                and not any(x.startswith(("hide-", "remove-")) for x in keep)
            ):
                t.append("hide-cell")
            new = _new_cell(kind, src, t)
            new["id"] = f"{cell.get('id', 'reveal')}-{i}"[:64]
            if dict_style:
                new = json.loads(json.dumps(new))
            out.append(new)
    nb["cells"] = out
    return nb


class Solutions:
    """The worked solutions of one notebook, shown one at a time on request.

    ``solution("14.6")`` shows block "14.6"; :meth:`button` gives a button that does the
    same on a click (ipywidgets). Code runs in a namespace of its own built from
    ``namespace`` (the notebook's names; default: the IPython user namespace, else
    ``__main__``), which it never writes to; the blocks above the one asked for run first,
    silently. The last expression of a code cell is displayed, and so are the figures it
    makes (then closed).
    """

    def __init__(self, blocks, namespace=None):
        blocks = _blocks(blocks)
        if namespace is not None and not isinstance(namespace, dict):
            raise InputError("namespace", _v._describe(namespace), "a dict or None")
        self._blocks = {b.key: b for b in blocks}
        self._order = [b.key for b in blocks]
        self._ran = set()
        self._ns = namespace
        self._base = dict(self._user())
        self._own = {}

    @classmethod
    def unpack(cls, text, namespace=None):
        """From the text of :func:`pack`."""
        return cls(unpack(text), namespace)

    @property
    def keys(self):
        """The names of the blocks, in order."""
        return tuple(self._order)

    def block(self, key):
        """Block ``key``; a wrong key raises InputError naming the closest ones."""
        if not isinstance(key, str) or key not in self._blocks:
            close = difflib.get_close_matches(str(key), self._order, n=3, cutoff=0.3)
            hint = f" (closest: {', '.join(close)})" if close else ""
            raise InputError("key", key, f"one of {', '.join(self._order)}{hint}")
        return self._blocks[key]

    def __call__(self, key):
        """Show block ``key`` (markdown and code outputs) below the current cell."""
        block = self.block(key)
        for earlier in self._order[: self._order.index(key)]:
            if earlier not in self._ran:
                self._run_block(earlier, quiet=True)
        self._run_block(block.key, quiet=False)

    show = __call__

    def _run_block(self, key, quiet):
        for kind, src, _ in self._blocks[key].cells:
            if kind == "markdown":
                if not quiet:
                    _show_markdown(src)
            elif kind == "code":
                self._run(src, quiet, key)
        self._ran.add(key)

    def _namespace(self):
        """Where solutions run: the notebook's names now, overridden by those it had when the
        solutions were unpacked (the set-up cell's, so a student's ``t = ...`` changes
        nothing), overridden by what earlier solutions defined. Solutions never write into
        the notebook's namespace: a student's own variables stay as they were."""
        user = self._user()
        return {**user, **self._base, **self._own}

    def _user(self):
        if self._ns is not None:
            return self._ns
        shell = _shell()
        return shell.user_ns if shell is not None else sys.modules["__main__"].__dict__

    def _run(self, src, quiet, key):
        name = f"<worked solution {key}>"
        tree = ast.parse(src, name)
        last = tree.body.pop() if tree.body and isinstance(tree.body[-1], ast.Expr) else None
        ns = self._namespace()
        before = dict(ns)
        figures = _figure_numbers()
        if quiet:
            from IPython.utils.capture import capture_output

            quiet_ctx = capture_output(display=True) if _shell() else contextlib.nullcontext()
            with quiet_ctx, contextlib.redirect_stdout(io.StringIO()):
                value = _execute(tree, last, ns, name)
        else:
            value = _execute(tree, last, ns, name)
        new_figures = _new_figures(figures)
        if not quiet:
            for fig in new_figures:
                _display(fig)
            if value is not None and all(value is not f for f in new_figures):
                _display(value)
        _close(new_figures)
        self._own.update({k: v for k, v in ns.items() if k not in before or before[k] is not v})

    def button(self, key):
        """A button that shows block ``key`` below it (and hides it on a second click)."""
        import ipywidgets as widgets

        self.block(key)
        show = f"Show the worked solution ({key})"
        btn = widgets.Button(description=show, layout=widgets.Layout(width="auto"))
        btn.add_class("tl-reveal")
        out = widgets.Output()
        out.add_class("tl-reveal-output")

        def click(_):
            if out.outputs:
                out.clear_output()
                btn.description = show
                return
            with out:
                self(key)
            btn.description = f"Hide the worked solution ({key})"

        btn.on_click(click)
        return widgets.VBox([btn, out])

    def __repr__(self):
        return f"Solutions({', '.join(self._order)})"


def _execute(tree, last, ns, name):
    exec(compile(tree, name, "exec"), ns)
    if last is None:
        return None
    return eval(compile(ast.Expression(last.value), name, "eval"), ns)


def _figure_numbers():
    plt = sys.modules.get("matplotlib.pyplot")
    return set(plt.get_fignums()) if plt is not None else set()


def _new_figures(before):
    plt = sys.modules.get("matplotlib.pyplot")
    if plt is None:
        return []
    return [plt.figure(n) for n in plt.get_fignums() if n not in before]


def _close(figures):
    plt = sys.modules.get("matplotlib.pyplot")
    for fig in figures:
        plt.close(fig)


def _display(value):
    if _shell() is None:
        print(repr(value))
        return
    from IPython.display import display

    display(value)


def _shell():
    """The kernel's shell when running in Jupyter (a front end that renders Markdown and
    figures), else None: in a terminal IPython or plain Python, text is printed."""
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython comes with the notebooks extra
        return None
    shell = get_ipython()
    return shell if getattr(shell, "kernel", None) is not None else None


def _show_markdown(src):
    # only a kernel (JupyterLab, Notebook, VS Code) renders Markdown (see _shell)
    if _shell() is None:
        print(src)
        return
    from IPython.display import Markdown, display

    display(Markdown(src))
