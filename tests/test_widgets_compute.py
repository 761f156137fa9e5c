"""The apps' compute half (:mod:`tractorlib.widgets.compute`) imports and computes with
matplotlib and ipywidgets made unimportable (a meta-path finder refuses them)."""

import json
import subprocess
import sys

import pytest

APPS = {
    # module: (compute function, keyword arguments)
    "drawbar": ("compute_drawbar", {"drawbar_pull": 30e3, "gear": 7}),
    "operating_point": ("compute_operating_point", {"gear": 7, "drawbar_pull": 30e3}),
    "rearward": ("compute_rearward_overturn", {}),
    "ride": ("compute_ride", {"travel_speed": 5.0}),
    "handling": ("compute_handling", {"speed": 5.0, "steer_angle": 0.05}),
    "lateral": ("compute_lateral_overturn", {}),
    "ballast": ("compute_ballast", {"front_mass": 0.0, "rear_mass": 500.0}),
    "lead": ("compute_lead", {"lead": 0.0, "drawbar_pull": 30e3}),
}

BLOCKER = """
import importlib.abc, json, sys

BLOCKED = ("matplotlib", "ipywidgets", "PIL", "IPython")

class Blocker(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in BLOCKED:
            raise ModuleNotFoundError(f"blocked: {name}", name=name)
        return None

sys.meta_path.insert(0, Blocker())
for name in list(sys.modules):
    if name.split(".")[0] in BLOCKED:
        del sys.modules[name]
"""


def _run(code):
    out = subprocess.run(
        [sys.executable, "-c", BLOCKER + code], capture_output=True, text=True, timeout=300
    )
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_the_blocker_blocks():
    got = _run(
        """
try:
    import matplotlib.pyplot
except ModuleNotFoundError as e:
    print(json.dumps(str(e)))
"""
    )
    assert got == "blocked: matplotlib"


@pytest.mark.parametrize("module", sorted(APPS))
def test_compute_imports_and_computes_without_matplotlib(module):
    fn, kw = APPS[module]
    got = _run(
        f"""
import importlib
mod = importlib.import_module("tractorlib.widgets.compute.{module}")
r = getattr(mod, "{fn}")(**{kw!r})
bad = sorted(n for n in sys.modules if n.split(".")[0] in BLOCKED)
print(json.dumps([r.status, r.message, type(r).__name__, bad]))
"""
    )
    status, message, cls, loaded = got
    assert loaded == []
    assert cls.endswith("Result")
    # the same call with everything importable gives the same status and message
    import importlib

    mod = importlib.import_module(f"tractorlib.widgets.compute.{module}")
    r = getattr(mod, fn)(**kw)
    assert (r.status, r.message) == (status, message)


def test_compute_registry_without_matplotlib():
    got = _run(
        """
import tractorlib.widgets as w
from tractorlib.widgets.compute import COMPUTE
print(json.dumps([sorted(COMPUTE), hasattr(w, "APPS"), hasattr(w, "drawbar_app")]))
"""
    )
    from tractorlib.widgets import APPS as apps

    names, has_apps, has_view = got
    assert names == sorted(apps)
    assert not has_apps and not has_view  # the views need matplotlib
