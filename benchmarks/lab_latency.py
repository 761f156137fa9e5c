"""Benchmark: end-to-end slider latency of every app in JupyterLab, in a real browser.

Starts JupyterLab (``tests/lab_helpers.LabServer``: 127.0.0.1, free port, random token, its
own config) with one small notebook per app (``from tractorlib import widgets`` and the
app, exactly the cell the chapter notebooks use), and Debian's headless Chromium
(``/usr/bin/chromium``) with its network limited to the local server (every host name but
127.0.0.1 resolves to nothing and every other address goes to a closed proxy port).

For each app, Playwright attaches to Chromium (over its DevTools port), opens the notebook,
runs it, starts the measurement *in the page* and detaches. The page then measures with
``performance.now()``:

* **step latency**: for every slider of the app in turn, several ``PageUp``/``PageDown``
  keydowns on its handle (turning round at the end of the range), one every ~0.5 s so the
  physics is recomputed each time: from the keydown to the ``load`` event of the next image
  of the figure; ``median_ms`` and ``worst_ms``;
* **dragging**: one slider's handle (the first, or the finest: :data:`DRAG`) dragged across
  60 % of its track in 1.5 s, one ``mousemove`` every 25 ms on a fixed schedule, twice:
  ``drag_updates_per_s`` are the new images loaded per second while dragging (the lower of
  the two drags), ``last_frame_ms`` the time from the last move to the load of the last
  image (the one that shows the last input: updates are coalesced; the larger of the two).

The events are dispatched in the page, so the slider's own keyboard and mouse handlers run
on them exactly as on a user's. The harness stays out of the way while it measures:
attached, Playwright mirrors every WebSocket frame to its driver (the DevTools network
events), its ``wait_for_function`` polls the page on every animation frame and its
``mouse.move`` waits for each event's acknowledgement (moves came ~58 ms apart instead of
25); on this 2-core machine that work competed with the kernel, the server and the page
during the very window measured. When the run ends the page saves its times to a file
beside the notebook (the Lab contents API) and shuts its kernel down; the harness reads
the file and closes the page.

Prints ONE JSON object ``{app: {"median_ms", "worst_ms", "drag_updates_per_s",
"last_frame_ms"}}`` on stdout; the load average of the machine before and after goes to
stderr. Targets (docs/DECISIONS.md#frame-budget): median <= 50 ms, worst <= 120 ms, >= 15 updates/s while
dragging, last frame within 150 ms of the last input.

Usage: ``python benchmarks/lab_latency.py [app ...]`` (default: every app). It takes about
a minute per app. Needs the ``test`` extra (Playwright) and ``/usr/bin/chromium``.
"""

import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))  # the Lab/Chromium helpers of the browser tests

from book_helpers import CHROMIUM, CHROMIUM_ARGS  # noqa: E402
from lab_helpers import LabServer, free_port  # noqa: E402

APPS = {
    "drawbar": "drawbar_app",
    "operating_point": "operating_point_app",
    "rearward_overturn": "rearward_overturn_app",
    "ride": "ride_app",
    "handling": "handling_app",
    "lateral_overturn": "lateral_overturn_app",
    # beyond the chapter (notebook 14.13): the set-up apps
    "ballast": "ballast_app",
    "lead": "lead_app",
}
STEPS_PER_SLIDER = 6
#: ms the page waits after a keydown before it looks at the slider and the image
SETTLE = 400
#: the slider dragged (index among the app's sliders): the finest one (the gear slider of
#: the operating-point app has only 15 positions, the lead slider 33, the ballast masses
#: 41 and 61: a drag across 60 % of those crosses too few positions for 15 updates/s)
DRAG = {"operating_point": 1, "lead": 1, "ballast": 2}
DRAGS = 2
TIMEOUT = 180_000  # ms, for the notebook to start (the machine may be busy)
RUN_TIMEOUT = 600.0  # s, for one app's measurement
#: Chromium reaches the local server only (see the module docstring)
OFFLINE_ARGS = [
    "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1",
    "--proxy-server=127.0.0.1:9",
    "--proxy-bypass-list=127.0.0.1",
]

#: the measurement, run in the page (see the module docstring); saves its result beside
#: the notebook and shuts the kernel down
_RUN_JS = """async ({sel, steps, settle, index, moves, pause, drags, out}) => {
    const app = window.jupyterapp;
    const img = document.querySelector(sel + ' img.tractorlib-figure');
    const loads = [];
    img.addEventListener('load', () => loads.push(performance.now()));
    const sleep = (ms) => new Promise((r) => setTimeout(r, Math.max(0, ms)));
    const result = {steps: [], drags: [], error: null};
    try {
        for (const slider of document.querySelectorAll(sel + ' .widget-slider')) {
            const handle = slider.querySelector('.noUi-handle');
            const readout = slider.querySelector('.widget-readout');
            let key = 'PageUp', taken = 0, presses = 0;
            while (taken < steps && presses < 3 * steps) {
                presses++;
                const before = readout.innerText, n0 = loads.length;
                handle.focus();
                await sleep(50);
                const t = performance.now();
                handle.dispatchEvent(new KeyboardEvent('keydown',
                    {key: key, code: key, bubbles: true, cancelable: true}));
                await sleep(settle);
                if (readout.innerText === before) {  // the end of the range: turn round
                    key = key === 'PageUp' ? 'PageDown' : 'PageUp';
                    continue;
                }
                const t1 = performance.now();
                while (loads.length <= n0 && performance.now() - t1 < 10000) await sleep(20);
                if (loads.length <= n0) throw new Error('no new image within 10 s of a keydown');
                result.steps.push(loads[n0] - t);
                taken++;
            }
        }
        const slider = document.querySelectorAll(sel + ' .widget-slider')[index];
        const handle = slider.querySelector('.noUi-handle');
        for (let d = 0; d < drags; d++) {
            const track = slider.querySelector('.noUi-target').getBoundingClientRect();
            const hb = handle.getBoundingClientRect();
            const y = hb.top + hb.height / 2;
            const fire = (target, type, x) => target.dispatchEvent(new MouseEvent(type, {
                clientX: x, clientY: y, buttons: type === 'mouseup' ? 0 : 1, button: 0,
                bubbles: true, cancelable: true, view: window}));
            const root = document.documentElement;
            const x0 = hb.left + hb.width / 2, xs = track.left + 0.2 * track.width;
            fire(handle, 'mousedown', x0);
            for (let k = 1; k <= 4; k++) fire(root, 'mousemove', x0 + (xs - x0) * k / 4);
            await sleep(500);
            const n0 = loads.length, times = [], t0 = performance.now();
            for (let k = 1; k <= moves; k++) {
                await sleep(t0 + k * pause - performance.now());  // on schedule
                times.push(performance.now());
                fire(root, 'mousemove', xs + 0.6 * track.width * k / moves);
            }
            fire(root, 'mouseup', xs + 0.6 * track.width);
            let n = -1;
            while (loads.length !== n) { n = loads.length; await sleep(1500); }  // quiet
            const first = times[0], last = times[times.length - 1];
            const got = loads.slice(n0);
            result.drags.push({
                rate: got.filter((t) => t > first && t <= last).length / ((last - first) / 1e3),
                last: got.length ? Math.max(got[got.length - 1] - last, 0) : null,
                moves: times.length, span_ms: last - first});
        }
    } catch (err) {
        result.error = String(err);
    }
    await app.serviceManager.contents.save(out,
        {type: 'file', format: 'text', content: JSON.stringify(result)});
    await app.commands.execute('kernelmenu:shutdown');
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


def _wait_for_devtools(port, proc, timeout=60.0):
    """Wait until Chromium's DevTools endpoint answers."""
    import urllib.request

    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"Chromium exited with {proc.returncode}")
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/version", timeout=2):
                return
        except OSError:
            time.sleep(0.3)
    raise RuntimeError(f"Chromium's DevTools port {port} did not answer in {timeout:.0f} s")


def _attached(port, fn):
    """Run ``fn(browser)`` with Playwright attached to Chromium, then detach."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = p.chromium.connect_over_cdp(f"http://127.0.0.1:{port}", timeout=TIMEOUT)
        try:
            return fn(browser)
        finally:
            browser.close()  # over CDP: detaches, the browser keeps running


def _start(browser, lab, name, out):
    page = browser.contexts[0].new_page()
    page.set_default_timeout(TIMEOUT)
    sel = f".tractorlib-app-{name}"
    _open(page, lab, name, sel)
    page.locator(sel).scroll_into_view_if_needed()
    args = dict(
        sel=sel,
        steps=STEPS_PER_SLIDER,
        settle=SETTLE,
        index=DRAG.get(name, 0),
        moves=60,
        pause=25,
        drags=DRAGS,
        out=out,
    )
    # started, not awaited: the page runs it on its own once Playwright has detached
    page.evaluate("([src, args]) => { (0, eval)('(' + src + ')')(args); }", [_RUN_JS, args])


def _close_pages(browser):
    for page in list(browser.contexts[0].pages):
        page.close()


def _summary(run, name):
    if run["error"] or not run["steps"] or len(run["drags"]) < DRAGS:
        raise RuntimeError(f"{name}: the measurement failed: {run['error']}")
    steps = run["steps"]
    return {
        "median_ms": round(statistics.median(steps), 1),
        "worst_ms": round(max(steps), 1),
        "drag_updates_per_s": round(min(d["rate"] for d in run["drags"]), 1),
        "last_frame_ms": round(max(d["last"] for d in run["drags"]), 1),
    }


def measure(names):
    work = Path(tempfile.mkdtemp(prefix="lab-latency-"))
    root = work / "root"
    root.mkdir()
    for name in names:
        (root / f"lab_{name}.ipynb").write_text(json.dumps(_notebook(APPS[name])))
    lab = LabServer(root, work / "lab").start()
    port = free_port()
    chromium = subprocess.Popen(
        [
            str(CHROMIUM),
            *CHROMIUM_ARGS,
            *OFFLINE_ARGS,
            f"--remote-debugging-port={port}",
            "--remote-debugging-address=127.0.0.1",
            f"--user-data-dir={work / 'chromium'}",
            "--window-size=1400,1000",
            "about:blank",
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    results = {}
    try:
        _wait_for_devtools(port, chromium)
        for name in names:
            out = f"latency_{name}.json"
            _attached(port, lambda b, name=name, out=out: _start(b, lab, name, out))
            deadline = time.monotonic() + RUN_TIMEOUT
            while not (root / out).exists():  # the harness sleeps; the page measures
                if time.monotonic() > deadline:
                    raise RuntimeError(f"{name}: no result after {RUN_TIMEOUT:.0f} s")
                time.sleep(1.0)
            time.sleep(0.5)  # the file is written in one request; let it finish
            results[name] = _summary(json.loads((root / out).read_text()), name)
            _attached(port, _close_pages)
            time.sleep(2.0)  # the kernel has shut down; let the machine settle
    finally:
        chromium.terminate()
        try:
            chromium.wait(timeout=20)
        except subprocess.TimeoutExpired:
            chromium.kill()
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
