"""benchmarks/widgets.py's target: every app's update (compute, move the artists, render,
encode the PNG) has a median <= ``TARGET_MS``.

A timing target, so marked ``benchmark``: deselected from ``make test`` and ``make check``
(a busy machine is slow, not wrong); ``make bench`` or ``pytest -m benchmark`` runs it on a
quiet machine. The benchmark moves every control through 8 values over its range; each
value is new to the app (the drawbar sweep's cache is cleared first, so the figure is what a
first visit to those settings costs, not a cache hit).
"""

import importlib.util
import pathlib

import pytest

from tractorlib import widgets

BENCH = pathlib.Path(__file__).resolve().parent.parent / "benchmarks" / "widgets.py"
pytestmark = pytest.mark.benchmark


@pytest.fixture(scope="module")
def bench():
    spec = importlib.util.spec_from_file_location("widgets_benchmark", BENCH)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("name", sorted(widgets.APPS))
def test_app_update_median_meets_the_target(bench, name):
    from tractorlib.widgets import drawbar

    sweep = getattr(drawbar, "_drawbar_sweep", None)
    if sweep is not None and hasattr(sweep, "cache_clear"):
        sweep.cache_clear()
    ms = bench.bench(name)
    target = bench.TARGET_MS
    assert ms <= target, f"{name}: median update {ms:.1f} ms > {target} ms"
