"""Layering of the library, checked statically (``ast``): where imports may sit.

Function-level imports are allowed only where a result's ``.plot()`` reaches its drawing
half in :mod:`tractorlib.plotting`, for matplotlib, and at the few seams listed in
:data:`ALLOWED` with their reason. Every other import sits at the top of its module, so the
import graph is the one the modules declare, and that graph has no cycle (every arrow
points down). ``tractorlib/homework/`` is left out of the function-level check (its own
layering belongs to the learning-loop issue, ``tests/test_homework_layering.py``) but not
out of the cycle check.
"""

import ast
import sys
from pathlib import Path

import tractorlib

ROOT = Path(tractorlib.__file__).parent
SKIP = ("homework",)

#: (file relative to tractorlib/, function qualname, imported module) -> why it is lazy.
#: Two kinds: an optional dependency's seam (the import fails on a core install, and the
#: function says what to install or does without), and arrows still pointing up, to move.
ALLOWED = {
    # optional dependencies (not in the core install) and matplotlib's own image library
    ("__main__.py", "problem_set_homework", ".homework.notebook"): "optional dependency: "
    "the --notebook writer needs nbformat (notebooks extra); the rest of the CLI runs on a "
    "core install",
    ("widgets/_base.py", "_kernel", "IPython"): "optional dependency: the running kernel, if "
    "any (IPython is not a dependency)",
    ("widgets/explorer.py", "_encode", "PIL"): "for matplotlib: Pillow is matplotlib's image "
    "library, needed only for the WebP frames",
    # arrows pointing up, no cycle today; each could move (owners' files, listed in the note)
    ("spec.py", "homework_round_trip", ".homework"): "upward: the round trip runs the "
    "homework solvers, a package above the analyses (would belong in tractorlib.homework)",
    ("widgets/explorer.py", "_apps", "."): "not needed: importing explorer runs "
    "widgets/__init__ first, which builds APPS (could be a top-level import)",
    ("widgets/explorer.py", "render_frame", "._base"): "not needed: widgets/__init__ already "
    "imports _base (could be a top-level import)",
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


def _module_graph():
    """Module name -> the tractorlib modules it imports at module level (what runs on
    import: the body and its ``if``/``try`` blocks, not ``if TYPE_CHECKING:``)."""
    mods = {}
    for path in ROOT.rglob("*.py"):
        parts = list(path.relative_to(ROOT.parent).with_suffix("").parts)
        mods[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path

    def top(body):
        for node in body:
            if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
                continue
            if isinstance(node, (ast.If, ast.Try)):
                yield from top(node.body + node.orelse + getattr(node, "finalbody", []))
                for h in getattr(node, "handlers", []):
                    yield from top(h.body)
            elif isinstance(node, (ast.Import, ast.ImportFrom)):
                yield node

    graph = {}
    for name, path in mods.items():
        pkg = name if path.name == "__init__.py" else name.rpartition(".")[0]
        out = set()
        for node in top(ast.parse(path.read_text(encoding="utf-8")).body):
            if isinstance(node, ast.Import):
                out |= {a.name for a in node.names if a.name in mods}
                continue
            base = node.module or ""
            if node.level:
                up = pkg.split(".")[: len(pkg.split(".")) - node.level + 1]
                base = ".".join(up + ([node.module] if node.module else []))
            if base in mods:  # a name of the module, or one of its submodules
                out |= {
                    f"{base}.{a.name}" if f"{base}.{a.name}" in mods else base for a in node.names
                }
        out.discard(name)
        graph[name] = out
    return graph


def _cycles(graph):
    """The strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on, found = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = set()
            while True:
                w = stack.pop()
                on.discard(w)
                comp.add(w)
                if w == v:
                    break
            if len(comp) > 1:
                found.append(sorted(comp))

    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(max(limit, 10 * len(graph) + 100))
    try:
        for v in sorted(graph):
            if v not in index:
                visit(v)
    finally:
        sys.setrecursionlimit(limit)
    return found


def test_module_level_imports_have_no_cycle():
    """With function-level imports only at the seams, the module-level graph is the whole
    import graph: it has no cycle (every arrow points down; homework included)."""
    graph = _module_graph()
    assert {"tractorlib.planar", "tractorlib.integration", "tractorlib.traction"} <= set(graph)
    assert "tractorlib.simulation" in graph["tractorlib.integration"]
    assert "tractorlib.components" in graph["tractorlib.traction"]
    assert not _cycles(graph), _cycles(graph)
    # the upward arrows removed (two lazy imports of planar; components importing traction
    # for the deflection laws, now in deflection_law) would each close a cycle again
    for a, b in (("integration", "planar"), ("simulation", "planar"), ("components", "traction")):
        g = {k: set(v) for k, v in graph.items()}
        g[f"tractorlib.{a}"].add(f"tractorlib.{b}")
        assert any({f"tractorlib.{a}", f"tractorlib.{b}"} <= set(c) for c in _cycles(g)), (a, b)


def test_the_cycle_finder_finds_cycles():
    g = {"a": {"b"}, "b": {"c"}, "c": {"a", "d"}, "d": set(), "e": {"e"}}
    assert _cycles(g) == [["a", "b", "c"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []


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


def test_critical_rate_sweep_is_the_analysis_and_plots_it():
    """The sweep lives beside its analysis (rearward) and carries .plot(); its numbers are
    the direct eq. 14.29 and 14.28 calls, and the plot draws exactly them."""
    import math

    import matplotlib.pyplot as plt
    import numpy as np

    from tractorlib import load_tractor, plotting, rearward

    t = load_tractor()
    c = rearward.critical_rate_sweep(t, [0.0, 0.2], points=7)
    for beta, theta, rate in zip(c.slopes, c.theta, c.rate):
        assert theta[-1] == rearward.static_instability_angle(t, beta)
        np.testing.assert_array_equal(rate, rearward.critical_pitch_rate(t, theta, beta))
    lines = c.plot()
    old = plotting.critical_rate_curves(t, [0.0, 0.2], points=7)
    for a, b, theta, rate in zip(lines, old, c.theta, c.rate):
        np.testing.assert_array_equal(a.get_xydata(), b.get_xydata())
        np.testing.assert_array_equal(a.get_xdata(), np.degrees(theta))
        np.testing.assert_array_equal(a.get_ydata(), rate)
    assert lines[1].get_label() == f"slope {math.degrees(0.2):.3g} deg"
    plt.close("all")


def test_overturn_speed_sweep_is_the_analysis_and_plots_it():
    import matplotlib.pyplot as plt
    import numpy as np

    from tractorlib import lateral, load_tractor, plotting

    t = load_tractor()
    loader = lateral.FrontLoader(9000.0, 2.0, 1.75)
    loaders = {"none": None, "loader": loader}
    r = np.linspace(3.0, 20.0, 9)
    c = lateral.overturn_speed_sweep(t, r, loaders)
    assert c.labels == ("none", "loader")
    np.testing.assert_array_equal(c.speed[0], lateral.overturn_speed(t, r))
    np.testing.assert_array_equal(c.speed[1], lateral.overturn_speed(t, r, loader))
    lines = c.plot()
    old = plotting.overturn_speed_curves(t, r, loaders)
    for a, b, u in zip(lines, old, c.speed):
        np.testing.assert_array_equal(a.get_xydata(), b.get_xydata())
        np.testing.assert_array_equal(a.get_ydata(), u)
    plt.close("all")


def test_speed_sweeps_are_the_analysis_and_plot_them():
    import matplotlib.pyplot as plt
    import numpy as np

    from tractorlib import handling, load_tractor, plotting

    t = load_tractor()
    both = {"2WD": t, "4WD": t.four_wheel_drive(t.drivetrain.front_to_rear_ratio * 1.02)}
    u = np.linspace(1.0, 15.0, 8)
    steer = handling.steer_angle_sweep(both, u, 20.0)
    stab = handling.stability_sweep(both, u, yaw_inertia="pitch")
    for system, a, b in zip(both.values(), steer.values, stab.values):
        np.testing.assert_array_equal(a, handling.steady_state_steer(system, u, 20.0))
        eig = handling.eigenvalues(system, u, yaw_inertia="pitch")
        np.testing.assert_array_equal(b, eig.real.max(axis=-1))
    for new, old in (
        (steer.plot(), plotting.steer_angle_curves(both, u, 20.0)),
        (stab.plot(), plotting.stability_curves(both, u, yaw_inertia="pitch")),
    ):
        assert len(new) == len(old)
        for a, b in zip(new, old):
            np.testing.assert_array_equal(a.get_xydata(), b.get_xydata())
    np.testing.assert_array_equal(steer.plot()[0].get_ydata(), np.degrees(steer.values[0]))
    plt.close("all")


def test_statics_and_measurement_sweeps_are_the_analyses_and_plot_them():
    import matplotlib.pyplot as plt
    import numpy as np

    from tractorlib import measurement, plotting, traction

    c = traction.traction_ratio_sweep([20.0, 50.0], slip=[0.0, 0.1, 0.3])
    for bn, mu, top in zip(c.mobility_numbers, c.ratio, c.ceiling):
        np.testing.assert_array_equal(mu, traction.gross_traction_ratio(bn, c.slip))
        assert top == traction.gross_traction_ratio(bn, 1.0 - 1e-12)
    new, old = c.plot(), plotting.traction_ratio_curves([20.0, 50.0], [0.0, 0.1, 0.3])
    for a, b in zip(new, old):
        np.testing.assert_array_equal(a.get_xydata(), b.get_xydata())

    args = (1.1965, 99.9e3, 40.7e3, 2.675, 0.632, 0.846)
    e = measurement.raised_weighing_error_sweep(*args, [1.2, 1.6], scale_error=80.0)
    h = measurement.cg_height_from_raised_weighing
    want = h(*args[:2], 40.7e3 - 80.0, *args[3:], e.heights) - h(*args, e.heights)
    np.testing.assert_array_equal(e.error, want)
    old = plotting.raised_weighing_error_curve(*args, [1.2, 1.6], scale_error=80.0)
    np.testing.assert_array_equal(e.plot()[0].get_xydata(), old[0].get_xydata())

    p = measurement.pendulum_inertia_sweep(10188.0, 2.0087, 9.806, 3.694, [3.0, 3.694, 4.0])
    np.testing.assert_array_equal(
        p.inertia, measurement.pendulum_inertia(p.periods, 10188.0, 2.0087, 9.806)
    )
    assert p.shortest_period == measurement.minimum_pendulum_period(2.0087, 9.806)
    old = plotting.pendulum_inertia_curve(10188.0, 2.0087, 9.806, 3.694, [3.0, 3.694, 4.0])
    np.testing.assert_array_equal(p.plot()[0].get_xydata(), old[0].get_xydata())
    plt.close("all")


def test_the_moved_names_are_the_same_objects_and_checks():
    """The cycles were broken without a behaviour change: the deflection laws are one class
    under both names, and the integrator and a run still accept a PlanarModel and refuse
    anything else in the same words."""
    import pytest

    from tractorlib import deflection_law, integration, load_tractor, planar, traction
    from tractorlib.errors import InputError
    from tractorlib.simulation import Simulation

    assert traction.PowerLawDeflection is deflection_law.PowerLawDeflection
    assert traction.DeflectionLaw is deflection_law.DeflectionLaw
    assert traction.AxleTires(load_tractor().rear).tires == 4
    with pytest.raises(InputError, match=r"^axle = .* must be an Axle or a Tire"):
        traction.AxleTires("rear")
    m = planar.PlanarModel(load_tractor())
    run = integration.integrate(m, 0.01)
    assert run.status == "ok" and run.model is m
    for call in (
        lambda: integration.integrate("model", 0.01),
        lambda: Simulation.from_states(object(), run.t, run.states, "ok", {}),
    ):
        with pytest.raises(InputError, match=r"^model = .* must be a PlanarModel"):
            call()
