"""The offline explorers, the phone layout, search and the sizes of the built book.

* each app page (the six of the chapter and the two of 14.13) carries an explorer; headless Chromium (network cut) moves every
  explorer slider with the keyboard to its min, max and a middle value, and checks that the
  frame changes and that the readouts say the slider's value (the frame delays go to
  ``tests/artifacts/explorer-delays.json``; the 100 ms target is a ``benchmark`` test);
* the frames at three grid points per app are pixel-identical to the live app's PNG;
* every page at a 375 x 812 viewport: no page wider than the screen, no display equation
  whose left or right edge cannot be scrolled into view;
* search: an equation number finds its pages, with snippets and no console error;
* sizes: each explorer <= 4 MB, the whole book <= 50 MB.

Screenshots: ``tests/artifacts/explorer-*.png`` and ``tests/artifacts/phone-*.png``.
"""

from __future__ import annotations

import io
import json
import sys
from pathlib import Path

import pytest
from book_helpers import (
    ARTIFACTS,
    BOOK,
    PAGE_TIMEOUT,
    PHONE_PROBE,
    open_page,
)

sys.path.insert(0, str(BOOK))
import book_ext  # noqa: E402  (book/book_ext.py)

#: App -> the page that shows it.
APP_PAGES = {
    "drawbar": "notebooks/14-04-*.html",
    "operating_point": "notebooks/14-05-*.html",
    "rearward_overturn": "notebooks/14-06-*.html",
    "ride": "notebooks/14-07-*.html",
    "handling": "notebooks/14-08-*.html",
    "lateral_overturn": "notebooks/14-09-*.html",
    "ballast": "notebooks/14-13-*.html",
    "lead": "notebooks/14-13-*.html",
}

#: Installed before a key press: the time of the last keydown (same clock as performance.now).
KEY_CLOCK = """() => { if (!window.__tlKey) { window.__tlKey = 0;
  document.addEventListener('keydown', e => { window.__tlKey = e.timeStamp; }, true); } }"""

STATE = """(root) => {
  const m = window.tractorlibExplorers[root.dataset.explorer];
  return {frame: Number(root.dataset.frame), shown: root.dataset.shown,
    shownAt: Number(root.dataset.shownAt || 0), key: window.__tlKey,
    src: root.querySelector('img.tl-explorer-frame').getAttribute('src'),
    width: root.querySelector('img.tl-explorer-frame').naturalWidth,
    inputs: Array.from(root.querySelectorAll('input')).map(i => ({id: i.id, name: i.name,
      type: i.type, value: Number(i.value), checked: i.checked, max: Number(i.max),
      label: (document.querySelector('label[for="' + i.id + '"]') || {}).textContent,
      valuetext: i.getAttribute('aria-valuetext'),
      output: document.getElementById(i.id + '-value').textContent})),
    message: root.querySelector('.tl-explorer-message').textContent,
    axes: m.axes, texts: m.texts, messages: m.messages, frames: m.frames};
}"""


def _page(book: Path, pattern: str) -> Path:
    pages = sorted(book.glob(pattern))
    assert len(pages) == 1, f"{pattern}: {pages}"
    return pages[0]


def _expected_text(axis, i):
    unit = f" {axis['unit']}" if axis["unit"] and axis["kind"] != "toggle" else ""
    return axis["labels"][i] + unit


def _press_and_wait(page, root, input_id, key, before):
    page.evaluate(KEY_CLOCK)
    page.focus(f"#{input_id}")
    page.keyboard.press(key)
    page.wait_for_function(
        "([r, f]) => r.dataset.shown === r.dataset.frame && Number(r.dataset.frame) !== f",
        arg=[root, before],
        timeout=PAGE_TIMEOUT,
    )
    return root.evaluate(STATE)


#: The explorer's target: a key press shows its frame within this many ms (a benchmark).
FRAME_TARGET_MS = 100.0


@pytest.mark.book
@pytest.mark.browser
@pytest.mark.slow
@pytest.mark.parametrize("app", list(APP_PAGES))
def test_explorer_sliders_with_the_keyboard(book, browser, app):
    """Home / End / arrow keys move each slider; the frame and the readouts follow."""
    delays = _drive_sliders(book, browser, app)
    assert delays and min(delays) >= 0, delays  # the frame came after the key press
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    record = ARTIFACTS / "explorer-delays.json"
    seen = json.loads(record.read_text()) if record.exists() else {}
    seen[app] = sorted(round(d, 1) for d in delays)
    record.write_text(json.dumps(seen, indent=1))


@pytest.mark.benchmark
@pytest.mark.book
@pytest.mark.browser
@pytest.mark.slow
@pytest.mark.parametrize("app", list(APP_PAGES))
def test_explorer_frame_follows_the_key_within_the_target(book, browser, app):
    """The timing target (``pytest -m benchmark``, on a quiet machine): every frame is
    shown within FRAME_TARGET_MS of its key press."""
    delays = _drive_sliders(book, browser, app)
    assert max(delays) < FRAME_TARGET_MS, f"{app}: frame delays (ms) {sorted(delays)[-5:]}"


def _drive_sliders(book, browser, app):
    """Move every slider of *app*'s explorer by keyboard, checking frame and readouts after
    each key; return the delays (ms) from each key press to its frame being shown."""
    page_path = _page(book, APP_PAGES[app])
    with open_page(browser, page_path, book) as (page, report):
        root = page.locator(f'.tl-explorer[data-explorer="{app}"]').element_handle()
        assert root is not None, f"{page_path.name}: no explorer of {app}"
        root.scroll_into_view_if_needed()
        state = root.evaluate(STATE)
        assert state["width"] > 0 and state["shown"] is not None, state
        ARTIFACTS.mkdir(parents=True, exist_ok=True)
        root.screenshot(path=str(ARTIFACTS / f"explorer-{app}-default.png"))
        delays = []
        for k, axis in enumerate(state["axes"]):
            control = state["inputs"][k]
            assert control["label"] == axis["label"], control
            if axis["kind"] == "toggle":
                keys = [" ", " "]
            else:
                n = len(axis["values"])
                keys = (["Home", "End"] if control["value"] != 0 else ["End", "Home"]) + []
                assert control["max"] == n - 1
            for key in keys:
                state = _press_and_wait(page, root, control["id"], key, state["frame"])
                delays.append(state["shownAt"] - state["key"])
                _check_readouts(state)
            if axis["kind"] == "range":
                # a middle value with the arrow keys
                target = (len(axis["values"]) - 1) // 2
                current = state["inputs"][k]["value"]
                key = "ArrowRight" if target > current else "ArrowLeft"
                for _ in range(abs(target - current)):
                    state = _press_and_wait(page, root, control["id"], key, state["frame"])
                    delays.append(state["shownAt"] - state["key"])
                assert state["inputs"][k]["value"] == target
                _check_readouts(state)
                ends = {state["inputs"][k]["output"]}
                assert ends == {_expected_text(axis, target)}
        root.screenshot(path=str(ARTIFACTS / f"explorer-{app}-moved.png"))
        assert report.blocked == [] and report.failed == [], (report.blocked, report.failed)
        assert report.console_errors == [], report.console_errors
    return delays


def _check_readouts(state):
    """Each readout says the grid value of its slider; frame and message match the state."""
    index = 0
    for axis, control in zip(state["axes"], state["inputs"]):
        i = int(control["checked"]) if axis["kind"] == "toggle" else control["value"]
        assert control["output"] == _expected_text(axis, i), (axis["name"], control)
        if axis["kind"] == "range":
            assert control["valuetext"] == _expected_text(axis, i)
        index = index * len(axis["values"]) + i
    assert state["frame"] == index
    assert state["src"].endswith(f"f{index:04d}.webp")
    assert state["message"] == state["texts"][state["messages"][index]]


@pytest.mark.book
@pytest.mark.parametrize("app", list(APP_PAGES))
def test_explorer_frames_are_the_live_apps_png(book, app):
    """Frames at three grid points are pixel-identical to the live app's PNG there."""
    from PIL import Image

    from tractorlib.widgets import explorer as ex

    folder = book / "_static" / "explorers" / app
    manifest = json.loads(
        (folder / "manifest.js").read_text().split("] = ", 1)[1].rstrip().rstrip(";")
    )
    axes = ex.explorer_axes(ex.explorer_spec(app))
    assert [a.name for a in axes] == [a["name"] for a in manifest["axes"]]
    n = manifest["frames"]
    for index in (0, n // 2, n - 1):
        values = {a["name"]: a["values"][0] for a in manifest["axes"]}
        values = ex.grid_values(axes, index)
        live = ex.render_frame(app, values)
        frame = (folder / ex.frame_name(index)).read_bytes()
        pixels = [Image.open(io.BytesIO(b)).convert("RGB") for b in (live, frame)]
        assert pixels[0].size == pixels[1].size
        assert pixels[0].tobytes() == pixels[1].tobytes(), f"{app} frame {index} at {values}"


@pytest.mark.book
def test_sizes_within_budget(book):
    """Each explorer <= 4 MB, the whole book <= 50 MB (the build prints the same lines)."""
    lines = book_ext.size_report(book)
    print("\n".join(text for text, _ in lines))
    explorers = [text for text, _ in lines if text.startswith("explorer ")]
    assert len(explorers) >= 6, lines
    assert [text for text, over in lines if over] == []
    for folder in (book / "_static" / "explorers").iterdir():
        assert book_ext.tree_bytes(folder) <= book_ext.EXPLORER_BUDGET, folder.name
    assert book_ext.tree_bytes(book) <= book_ext.BOOK_BUDGET


@pytest.mark.book
@pytest.mark.browser
@pytest.mark.slow
def test_every_page_fits_a_phone(book, browser):
    """375 x 812: no page wider than the screen; every display equation reachable."""
    pages = sorted(
        p for p in book.rglob("*.html") if "_static" not in p.parts and "reports" not in p.parts
    )
    problems = {}
    shots = {"notebooks/14-07-vibration.html", "notebooks/14-09-lateral-stability.html"}
    shots.add("api/tractorlib.results.html")
    total = 0
    with open_page(browser, None, book, viewport=(375, 812)) as (page, report):
        for path in pages:
            rel = path.relative_to(book).as_posix()
            page.goto(path.resolve().as_uri(), wait_until="load")
            page.evaluate("() => window.MathJax && MathJax.startup && MathJax.startup.promise")
            result = page.evaluate(PHONE_PROBE)
            total += result["n"]
            if result["scrollWidth"] > result["innerWidth"] or result["cut"]:
                problems[rel] = result
            if rel in shots:
                page.screenshot(path=str(ARTIFACTS / f"phone-{path.stem}.png"))
        assert report.blocked == [], report.blocked
    assert total > 20, "no display equations found"
    assert problems == {}, json.dumps(problems, indent=1)[:4000]


@pytest.mark.book
@pytest.mark.browser
@pytest.mark.slow
@pytest.mark.parametrize("query", ["14.21", "14.44"])
def test_search_finds_equation_numbers_offline(book, browser, query):
    """An equation number finds its pages; results carry snippets; no console error."""
    url = (book / "search.html").resolve().as_uri() + "?q=" + query.replace(" ", "+")
    with open_page(browser, None, book) as (page, report):
        page.goto(url, wait_until="load")
        page.wait_for_selector("#search-results li", timeout=PAGE_TIMEOUT)
        page.wait_for_function(
            "() => Array.from(document.querySelectorAll('#search-results li'))"
            ".some(li => li.querySelector('p.context'))",
            timeout=PAGE_TIMEOUT,
        )
        results = page.evaluate(
            "() => Array.from(document.querySelectorAll('#search-results li')).map(li => ({"
            "href: li.querySelector('a').getAttribute('href'),"
            "snippet: (li.querySelector('p.context') || {}).textContent || ''}))"
        )
        page.screenshot(path=str(ARTIFACTS / f"search-{query.replace(' ', '_')}.png"))
        assert report.console_errors == [], report.console_errors
        assert report.blocked == [], report.blocked
    hrefs = [r["href"] for r in results]
    assert results, f"{query}: no results"
    pages = [p for p in book.rglob("*.html") if "_static" not in p.parts]
    assert len(results) < len(pages) / 2, f"{query}: nearly every page matches: {hrefs}"
    pages_with_it = [
        p.relative_to(book).as_posix()
        for p in book.rglob("*.html")
        if "_static" not in p.parts and f"{{{query}}}" in p.read_text(encoding="utf-8")
    ]  # the pages whose equations carry \\tag{14.21}
    # the page that states the equation is among the first results
    assert any(h.split("#")[0] in pages_with_it for h in hrefs[:5]), (hrefs, pages_with_it)
    with_snippet = [r for r in results if query in r["snippet"]]
    assert with_snippet, results
