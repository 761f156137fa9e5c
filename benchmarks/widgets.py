"""Benchmark: median callback-plus-redraw time of every interactive app, in ms.

For each app of ``tractorlib.widgets.APPS`` the script builds the app once, then moves each
control in turn through 8 values spread over its range (possible and impossible states
alike; each value on the slider's own step grid, as dragging produces them), so every move
runs the app's full update: ``compute_<app>`` (the physics call), moving the artists, the
Agg rendering of the figure (cached background plus the artists that move) and the PNG
encoding that is sent to the browser. The time of each update is taken from
``App.timings`` (``time.perf_counter`` around the whole update).

Prints ONE JSON object: app name -> median time in ms. Target: <= ``TARGET_MS`` each
(docs/DECISIONS.md, "Widget frame budget"); ``pytest -m benchmark`` asserts it.

Usage: ``python benchmarks/widgets.py``
"""

import json
import statistics

import matplotlib

matplotlib.use("Agg")

import ipywidgets  # noqa: E402
import numpy as np  # noqa: E402

from tractorlib import widgets  # noqa: E402

STEPS = 8
TARGET_MS = 20.0  # median update of each app, ms


def _values(control):
    """STEPS values over the control's range, on its step grid (what the slider can set)."""
    if isinstance(control, ipywidgets.ToggleButton):
        return [True, False] * (STEPS // 2)
    vals = np.linspace(control.min, control.max, STEPS)
    if isinstance(control, ipywidgets.IntSlider):
        return [int(round(x)) for x in vals]
    steps = np.round((vals - control.min) / control.step)
    return [round(float(control.min + k * control.step), 10) for k in steps]


def bench(name):
    app = widgets.APPS[name][1]()
    app.timings.clear()
    for key, control in app.controls.items():
        start = control.value
        for val in _values(control):
            app.set(**{key: val})
        app.set(**{key: start})
    return statistics.median(app.timings) * 1e3


def main():
    out = {name: round(bench(name), 2) for name in sorted(widgets.APPS)}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
