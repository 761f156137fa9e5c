"""The apps' idle prefetch (docs/DECISIONS.md, "Compute ahead while idle"): in a kernel,
after a pause without slider changes, an app computes the settings one step and one page
step either side of its :attr:`App.prefetch` controls, so a key press finds its sweep
cached. It never changes a result, never runs while a slider is being dragged, and yields
to a new request.

No wall-clock threshold here (a busy machine may be slow, never wrong): the tests wait for
events with generous deadlines and check order and counts; what the prefetch gains in
time is measured by ``benchmarks/lab_latency.py``.
"""

import threading
import time

import pytest

from tractorlib import widgets
from tractorlib.widgets import _base

#: Deadline (s) for any awaited event: generous, for a machine whose cores are all busy.
WAIT = 60.0


def _live(app):
    app.live = True  # as in a kernel: slider changes go through the worker
    return app


@pytest.mark.parametrize(
    "factory, key, expect",
    [
        (widgets.drawbar_app, "slope", ("hitch_height", "slope")),
        (widgets.operating_point_app, "gear", ("gear",)),
        (widgets.ballast_app, "front_mass", ("front_mass", "drawbar_pull")),
    ],
)
def test_idle_app_computes_the_neighbours_and_results_do_not_change(factory, key, expect):
    app = _live(factory())
    assert app.prefetch == expect
    c = app.controls[key]
    c.value = c.value + 5 * c.step if c.value + 5 * c.step <= c.max else c.min
    assert app.wait(WAIT)
    deadline = time.monotonic() + WAIT
    while app.prefetched < 2 and time.monotonic() < deadline:
        time.sleep(0.05)
    assert app.prefetched >= 2
    # the neighbours: on the slider's grid, inside its range, one control changed each
    for raw in app._neighbours():
        changed = [k for k in raw if raw[k] != app.controls[k].value]
        assert len(changed) == 1 and changed[0] in app.prefetch
        ctl = app.controls[changed[0]]
        assert ctl.min <= raw[changed[0]] <= ctl.max
        grid = (raw[changed[0]] - ctl.min) / ctl.step  # on the grid the browser sets
        assert abs(grid - round(grid)) < 1e-6
        assert abs(raw[changed[0]] - ctl.value) <= 6 * ctl.step  # a step or a page step
    # a setting computed ahead gives the very result a cold app computes
    shown = app.result
    cold = factory()
    cold.set(**{k: ctl.value for k, ctl in app.controls.items()})
    assert cold.result == shown


def test_no_prefetch_while_a_slider_is_dragged(monkeypatch):
    """A drag (changes closer together than the quiet time) starts no prefetch; the pause
    after it does. The quiet time is raised to 3 s here so that a loaded machine, which can
    hold this thread for a fraction of a second between two changes, cannot fake a pause."""
    monkeypatch.setattr(_base, "QUIET", 3.0)
    app = _live(widgets.drawbar_app())
    c = app.controls["slope"]
    for i in range(20):  # a drag: a change every 40 ms, far shorter than the quiet time
        c.value = c.min + (i % 10) * c.step
        time.sleep(0.04)
    assert app.prefetched == 0
    assert app.wait(WAIT)
    deadline = time.monotonic() + WAIT + 3.0
    while app.prefetched == 0 and time.monotonic() < deadline:
        time.sleep(0.02)
    assert app.prefetched > 0  # the pause after the drag: computing ahead starts


def test_a_request_is_served_before_the_remaining_prefetch():
    """A slider change that arrives while a setting is being computed ahead is drawn right
    after that one setting, before any other setting is computed ahead (order, not time)."""
    app = _live(widgets.drawbar_app())
    events = []
    held, go = threading.Event(), threading.Event()
    ahead, update = app._ahead, app.update

    def logged_ahead(raw):
        events.append("ahead")
        if not held.is_set():  # hold the first setting computed ahead until the request
            held.set()
            go.wait(WAIT)
        ahead(raw)

    def logged_update():
        events.append("frame")
        update()

    app._ahead, app.update = logged_ahead, logged_update
    c = app.controls["slope"]
    c.value = 2.0
    assert app.wait(WAIT)
    assert held.wait(WAIT)  # computing ahead has started and is inside its first setting
    assert len(app._neighbours()) > 1  # more settings were left to compute ahead
    n = app.frames
    c.value = 7.5
    go.set()
    deadline = time.monotonic() + WAIT
    while app.frames == n and time.monotonic() < deadline:
        time.sleep(0.002)
    assert app.frames > n
    first = events.index("ahead")
    assert events[first : first + 2] == ["ahead", "frame"], events
    assert app.result.slope == pytest.approx(7.5 * 3.141592653589793 / 180)


def test_an_error_while_computing_ahead_does_not_stop_the_app():
    app = _live(widgets.drawbar_app())
    compute = app._compute
    c = app.controls["slope"]
    c.value = 1.0
    assert app.wait(WAIT)

    def broken(**kw):
        raise RuntimeError("a bug met only at a neighbouring setting")

    app._compute = broken
    deadline = time.monotonic() + WAIT
    while app.prefetched == 0 and time.monotonic() < deadline:
        time.sleep(0.02)
    assert app.prefetched > 0
    app._compute = compute
    n = app.frames
    c.value = 4.0
    deadline = time.monotonic() + WAIT
    while app.frames == n and time.monotonic() < deadline:
        time.sleep(0.01)
    assert app.frames > n and app.result.status == "ok"
