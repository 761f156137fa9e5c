"""Benchmark: end-to-end slider latency of every app in JupyterLab, in a real browser.

Starts JupyterLab (``tests/lab_helpers.LabServer``: 127.0.0.1, free port, random token, its
own config) with one small notebook per app (``from tractorlib import widgets`` and the
app, exactly the cell the chapter notebooks use), opens each in Debian's headless Chromium
(``/usr/bin/chromium`` through Playwright; every request that is not to the local server
is aborted), runs it, and measures in the page, with ``performance.now()``:

* **step latency**: from the ``keydown`` on a slider handle (PageUp/PageDown, several
  presses per slider, every slider of the app in turn, so the physics is recomputed) to the
  ``load`` event of the next image of the figure; ``median_ms`` and ``worst_ms``;
* **dragging**: one slider's handle (the first, or the finest: :data:`DRAG`) dragged with the mouse across 60 % of its
  track in about 1.5 s (one ``pointermove`` every ~25 ms): ``drag_updates_per_s`` are the
  new images loaded per second while dragging, and ``last_frame_ms`` is the time from the
  last ``pointermove`` to the load of the last image (the one that shows the last input:
  updates are coalesced, so it is drawn from the latest slider value).

Prints ONE JSON object ``{app: {"median_ms", "worst_ms", "drag_updates_per_s",
"last_frame_ms"}}`` on stdout; the load average of the machine before and after goes to
stderr. Targets (issue 10): median <= 50 ms, worst <= 120 ms, >= 15 updates/s while
dragging, last frame within 150 ms of the last input.

Usage: ``python benchmarks/lab_latency.py [app ...]`` (default: every app). It takes about
a minute per app. Needs the ``test`` extra (Playwright) and ``/usr/bin/chromium``.
"""

import json
import os
import shutil
import statistics
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))  # the Lab/Chromium helpers of the browser tests

from lab_helpers import LabServer, launch_chromium  # noqa: E402

APPS = {
    "drawbar": "drawbar_app",
    "operating_point": "operating_point_app",
    "rearward_overturn": "rearward_overturn_app",
    "ride": "ride_app",
    "handling": "handling_app",
    "lateral_overturn": "lateral_overturn_app",
    # beyond the chapter (notebook 14.13, issue 14): the set-up apps
    "ballast": "ballast_app",
    "lead": "lead_app",
}
STEPS_PER_SLIDER = 6
#: the slider dragged (index among the app's sliders): the finest one (the gear slider of
#: the operating-point app has only 15 positions, the lead slider 33, the ballast masses
#: 41 and 61: a drag across 60 % of those crosses too few positions for 15 updates/s)
DRAG = {"operating_point": 1, "lead": 1, "ballast": 2}
TIMEOUT = 180_000  # ms, for the notebook to start (the machine may be busy)

_INSTRUMENT = """(sel) => {
    const img = document.querySelector(sel + ' img.tractorlib-figure');
    window.__loads = [];
    window.__inputs = [];
    img.addEventListener('load', () => window.__loads.push(performance.now()));
    for (const ev of ['keydown', 'pointermove']) {
        document.addEventListener(ev, () => window.__inputs.push([ev, performance.now()]), true);
    }
    return true;
}"""


def _notebook(factory):
    cells = [
        ["import matplotlib\n", "from tractorlib import widgets"],
        [f"widgets.{factory}()"],
    ]
    return {
        "cells": [
            {
                "cell_type": "code",
                "execution_count": None,
                "id": f"cell{i}",
                "metadata": {},
                "outputs": [],
                "source": src,
            }
            for i, src in enumerate(cells)
        ],
        "metadata": {
            "kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"},
            "language_info": {"name": "python"},
        },
        "nbformat": 4,
        "nbformat_minor": 5,
    }


def _open(page, lab, name, sel):
    # a workspace of its own per app: no tab of the previous app is restored
    page.goto(f"{lab.url}/lab/workspaces/{name}/tree/lab_{name}.ipynb?token={lab.token}")
    page.wait_for_selector(".jp-NotebookPanel .jp-Notebook .jp-Cell")
    page.wait_for_function(
        "() => window.jupyterapp && window.jupyterapp.shell.currentWidget "
        "&& window.jupyterapp.shell.currentWidget.sessionContext"
    )
    dlg = page.locator(".jp-Dialog .jp-mod-accept")
    if dlg.count():
        dlg.first.click()
    page.wait_for_function("""() => { const s = window.jupyterapp.shell.currentWidget
        .sessionContext.session; return s && s.kernel && s.kernel.status === 'idle'; }""")
    page.evaluate("() => window.jupyterapp.commands.execute('notebook:run-all-cells')")
    page.wait_for_function(f"""() => {{ const i = document.querySelector('{sel} img.tractorlib-figure');
        return i && i.complete && i.naturalWidth > 300; }}""")
    page.wait_for_function("""() => window.jupyterapp.shell.currentWidget.sessionContext
        .session.kernel.status === 'idle'""")
    page.wait_for_timeout(1000)
    page.evaluate(_INSTRUMENT, sel)


def _loads(page):
    return page.evaluate("() => window.__loads.slice()")


def _last_input(page, kind):
    return page.evaluate(
        "(k) => { const a = window.__inputs.filter(x => x[0] === k); "
        "return a.length ? a[a.length - 1][1] : null; }",
        kind,
    )


def _steps(page, sel):
    """Latencies (ms) of single key steps on every slider of the app."""
    out = []
    sliders = page.locator(f"{sel} .widget-slider")
    for i in range(sliders.count()):
        slider = sliders.nth(i)
        handle = slider.locator(".noUi-handle")
        readout = slider.locator(".widget-readout")
        key = "PageUp"
        for _ in range(STEPS_PER_SLIDER):
            n0 = len(_loads(page))
            before = readout.inner_text()
            handle.press(key)
            page.wait_for_timeout(30)
            if readout.inner_text() == before:  # at the end of the range: turn round
                key = "PageDown" if key == "PageUp" else "PageUp"
                handle.press(key)
            t_in = _last_input(page, "keydown")
            page.wait_for_function("(n) => window.__loads.length > n", arg=n0, timeout=5000)
            out.append(_loads(page)[n0] - t_in)
            page.wait_for_timeout(250)  # let the kernel go idle between steps
    return out


def _drag(page, sel, index=0, moves=60, pause=25):
    """(updates per second while dragging, ms from the last input to the last frame)."""
    slider = page.locator(f"{sel} .widget-slider").nth(index)
    track = slider.locator(".noUi-target").bounding_box()
    hb = slider.locator(".noUi-handle").bounding_box()
    x0, y = hb["x"] + hb["width"] / 2, hb["y"] + hb["height"] / 2
    x_start = track["x"] + 0.2 * track["width"]
    page.mouse.move(x0, y)
    page.mouse.down()
    page.mouse.move(x_start, y, steps=4)
    page.wait_for_timeout(300)
    n0 = len(_loads(page))
    page.evaluate("() => { window.__inputs = []; }")
    for k in range(1, moves + 1):
        page.mouse.move(x_start + 0.6 * track["width"] * k / moves, y)
        page.wait_for_timeout(pause)
    page.mouse.up()
    # wait until the frames stop coming (1.5 s without a new image)
    last_n, quiet = -1, 0
    while quiet < 6:
        page.wait_for_timeout(250)
        n = len(_loads(page))
        quiet = quiet + 1 if n == last_n else 0
        last_n = n
    moves_t = [t for kind, t in page.evaluate("() => window.__inputs") if kind == "pointermove"]
    t_first, t_last = moves_t[0], moves_t[-1]
    loads = _loads(page)[n0:]
    during = [t for t in loads if t_first < t <= t_last]
    rate = len(during) / ((t_last - t_first) / 1e3)
    last = max(loads[-1] - t_last, 0.0) if loads else float("nan")
    return rate, last


def measure(names):
    from playwright.sync_api import sync_playwright

    work = Path(tempfile.mkdtemp(prefix="lab-latency-"))
    root = work / "root"
    root.mkdir()
    for name in names:
        (root / f"lab_{name}.ipynb").write_text(json.dumps(_notebook(APPS[name])))
    lab = LabServer(root, work / "lab").start()
    results = {}
    try:
        with sync_playwright() as p:
            browser = launch_chromium(p)
            try:
                context = browser.new_context(viewport={"width": 1400, "height": 1000})
                # the network is the local server only
                context.route(
                    "**/*",
                    lambda route: (
                        route.continue_()
                        if route.request.url.startswith(lab.url)
                        else route.abort()
                    ),
                )
                for name in names:
                    page = context.new_page()
                    page.set_default_timeout(TIMEOUT)
                    sel = f".tractorlib-app-{name}"
                    _open(page, lab, name, sel)
                    page.locator(sel).scroll_into_view_if_needed()
                    steps = _steps(page, sel)
                    rate, last = _drag(page, sel, DRAG.get(name, 0))
                    results[name] = {
                        "median_ms": round(statistics.median(steps), 1),
                        "worst_ms": round(max(steps), 1),
                        "drag_updates_per_s": round(rate, 1),
                        "last_frame_ms": round(last, 1),
                    }
                    page.evaluate("() => window.jupyterapp.commands.execute('kernelmenu:shutdown')")
                    page.close()
                context.close()
            finally:
                browser.close()
    finally:
        lab.stop()
        shutil.rmtree(work, ignore_errors=True)
    return results


def main():
    names = sys.argv[1:] or list(APPS)
    unknown = set(names) - set(APPS)
    if unknown:
        raise SystemExit(f"unknown app(s) {sorted(unknown)}: choose from {list(APPS)}")
    before = os.getloadavg()
    out = measure(names)
    after = os.getloadavg()
    print(
        f"load average before {before[0]:.2f} {before[1]:.2f} {before[2]:.2f}, "
        f"after {after[0]:.2f} {after[1]:.2f} {after[2]:.2f} ({os.cpu_count()} cores)",
        file=sys.stderr,
    )
    print(json.dumps(out))


if __name__ == "__main__":
    main()
