"""Layering of the library, checked statically (``ast``): where imports may sit.

Function-level imports are allowed only where a result's ``.plot()`` reaches its drawing
half in :mod:`tractorlib.plotting`, for matplotlib, and at the few seams listed in
:data:`ALLOWED` with their reason. Every other import sits at the top of its module, so the
import graph is the one the modules declare. ``tractorlib/homework/`` is left out: its own
layering belongs to the learning-loop issue (another engineer's package).
"""

import ast
from pathlib import Path

import tractorlib

ROOT = Path(tractorlib.__file__).parent
SKIP = ("homework",)

#: (file relative to tractorlib/, function qualname, imported module) -> why it is lazy
ALLOWED = {
    ("__main__.py", "variant_homework", ".homework"): "CLI subcommand: imports its package "
    "when it runs",
    ("__main__.py", "homework", ".homework"): "CLI subcommand, as above",
    ("__main__.py", "main", ".homework.classroom"): "CLI: the classroom subcommands",
    ("plotting/responses.py", "plot_natural_modes", "..drawing"): "drawing half reaching the "
    "sketches (drawing imports plotting._common: a cycle at module level)",
    ("widgets/_base.py", "_kernel", "IPython"): "the running kernel, if any (IPython is not "
    "a dependency)",
    ("widgets/explorer.py", "_apps", "."): "the apps registry (explorer.py is the book's)",
    ("widgets/explorer.py", "_encode", "PIL"): "matplotlib's image library (explorer.py is "
    "the book's)",
    ("widgets/explorer.py", "render_frame", "._base"): "the App class (explorer.py is the book's)",
    # import cycles still to break (each an arrow pointing up)
    ("integration.py", "integrate", ".planar"): "cycle: planar imports integration",
    ("simulation.py", "Simulation.from_states", ".planar"): "cycle: planar -> integration -> "
    "simulation",
    ("traction.py", "AxleTires.__init__", ".components"): "cycle: components imports traction",
    ("tractor.py", "__getattr__", "."): "the PEP 562 shim kept only for tractorlib/homework, "
    "which imports load_tractor from here; remove it once homework imports from datafile",
}


def _imports(tree):
    """(function qualname, module, line) of every import inside a function."""
    out = []

    def walk(node, scope, in_function):
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                name = f"{scope}.{child.name}" if scope else child.name
                fn = in_function or not isinstance(child, ast.ClassDef)
                walk(child, name, fn)
            elif isinstance(child, (ast.Import, ast.ImportFrom)) and in_function:
                if isinstance(child, ast.Import):
                    mods = [a.name for a in child.names]
                else:
                    mods = ["." * child.level + (child.module or "")]
                out.extend((scope, m, child.lineno) for m in mods)
            else:
                walk(child, scope, in_function)

    walk(tree, "", False)
    return out


def _function_level_imports():
    found = []
    for path in sorted(ROOT.rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        if rel.split("/")[0] in SKIP:
            continue
        for scope, mod, line in _imports(ast.parse(path.read_text(encoding="utf-8"))):
            found.append((rel, scope, mod, line))
    return found


def _allowed(rel, scope, mod):
    if mod.split(".")[0] == "matplotlib":
        return True
    depth = rel.count("/")  # the plotting package seen from the module
    plotting = "." * (depth + 1) + "plotting"
    if scope.split(".")[-1] == "plot" and mod in (plotting, f"{plotting}.statics"):
        return True  # a result's .plot() delegating to its drawing half
    return (rel, scope, mod) in ALLOWED


def test_function_level_imports_only_at_seams():
    found = _function_level_imports()
    assert len(found) > 10  # the walk sees the .plot() seams
    bad = [f"{r}:{line} {s}() imports {m}" for r, s, m, line in found if not _allowed(r, s, m)]
    assert not bad, "function-level imports outside the seams:\n" + "\n".join(bad)


def test_allow_list_is_not_stale():
    found = {(r, s, m) for r, s, m, _ in _function_level_imports()}
    stale = sorted(k for k in ALLOWED if k not in found)
    assert not stale, f"allowed imports that no longer exist: {stale}"


def test_the_walk_finds_what_it_should():
    tree = ast.parse(
        "import os\n"
        "def f():\n    import json\n"
        "class C:\n    import re\n    def plot(self):\n        from .plotting import x\n"
    )
    assert _imports(tree) == [("f", "json", 3), ("C.plot", ".plotting", 7)]


def test_no_pep562_shims_outside_the_allow_list():
    shims = []
    for path in sorted(ROOT.rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in tree.body:
            if isinstance(node, ast.FunctionDef) and node.name in ("__getattr__", "__dir__"):
                if (rel, node.name, ".") not in ALLOWED:
                    shims.append(f"{rel}: {node.name}")
    assert not shims, shims
