"""Every package the code imports is declared, and every declared one has a floor that
``make check-oldest`` pins (docs/DECISIONS.md#dependency-floors).

The imports are read with :mod:`ast` from the library, the tests, the benchmarks, the book's
extension, the notebook sources and the CI scripts; the standard library and the project's
own modules are left out, an import guarded by ``except ImportError`` is optional. Each
remaining module is mapped to the distribution that installs it
(:func:`importlib.metadata.packages_distributions`) and must be declared in
``pyproject.toml``: a package that only arrives as someone else's dependency (PIL through
matplotlib) can go away with that package's next release. A module no installed
distribution provides (an extra missing from this venv) must be named as it is declared.
"""

from __future__ import annotations

import ast
import importlib.metadata
import re
import subprocess
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SOURCES = ["tractorlib", "tests", "benchmarks", "book", "notebooks/_src", ".ci", "docs"]


def _norm(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def _declared() -> dict[str, str]:
    """Normalised distribution name -> the requirement as written (core and extras)."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    reqs = list(project["dependencies"])
    for extra in project["optional-dependencies"].values():
        reqs += extra
    return {_norm(re.match(r"\s*([A-Za-z0-9][A-Za-z0-9._-]*)", r).group(1)): r for r in reqs}


def _optional(node: ast.Try) -> bool:
    for handler in node.handlers:
        names = handler.type
        names = names.elts if isinstance(names, ast.Tuple) else [names]
        if any(getattr(n, "id", None) in {"ImportError", "ModuleNotFoundError"} for n in names):
            return True
    return False


def _imports(tree: ast.AST) -> set[str]:
    """Top-level module names imported by *tree*, leaving out optional imports."""
    out: set[str] = set()

    def visit(node, optional):
        if isinstance(node, ast.Try) and _optional(node):
            optional = True
        if not optional:
            if isinstance(node, ast.Import):
                out.update(a.name.split(".")[0] for a in node.names)
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                out.add(node.module.split(".")[0])
        for child in ast.iter_child_nodes(node):
            visit(child, optional)

    visit(tree, False)
    return out


def _third_party_imports() -> dict[str, str]:
    """Imported module -> one file importing it (stdlib and the project's own left out)."""
    files = [
        p for d in SOURCES for p in sorted((ROOT / d).rglob("*.py")) if "_build" not in p.parts
    ]
    local = {p.stem for p in files} | {"tractorlib"}
    found: dict[str, str] = {}
    for path in files:
        for name in _imports(ast.parse(path.read_text(), filename=str(path))):
            if name in sys.stdlib_module_names or name in local or name == "__future__":
                continue
            found.setdefault(name, str(path.relative_to(ROOT)))
    return found


def test_the_scan_finds_the_known_imports():
    found = _third_party_imports()
    for name in ("numpy", "scipy", "matplotlib", "PIL", "ipywidgets", "pytest", "nbformat"):
        assert name in found, name
    assert "tomli" not in found  # only the fallback of an optional import


def test_every_imported_package_is_declared():
    declared = _declared()
    providers = importlib.metadata.packages_distributions()
    undeclared = {}
    for module, where in _third_party_imports().items():
        # not installed here (an extra this venv lacks): the import name must then be the
        # name of a declared distribution
        dists = {_norm(d) for d in providers.get(module, [])} or {_norm(module)}
        if not dists & set(declared):
            undeclared[module] = (sorted(dists), where)
    assert undeclared == {}, f"imported but not declared in pyproject.toml: {undeclared}"


def test_every_declared_dependency_has_a_floor_and_the_oldest_constraints_pin_it():
    out = subprocess.run(
        [sys.executable, str(ROOT / ".ci" / "oldest_constraints.py")],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    pins = dict(line.split("==") for line in out.splitlines() if line and not line.startswith("#"))
    declared = _declared()
    assert set(pins) == set(declared)
    for name, req in declared.items():
        floor = re.search(r"(?:>=|~=|==)\s*([0-9][^,;\s]*)", req).group(1)
        assert pins[name] == floor, (name, req, pins[name])
