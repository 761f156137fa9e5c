"""The explorers on a phone (375 x 812) and on a desktop.

For every explorer of the book, in headless Chromium (network cut):

* phone: the figure's panels are shown one under the other (``tl-narrow``), the page is no
  wider than the screen, the figure's smallest text is drawn at least about 10 CSS px high
  (its size in the frame times the scale the panel is shown at), no readout value breaks
  over two lines, and a tap on the figure opens it at full size (a dialog) that a second
  tap closes;
* desktop: the whole frame is shown, the panels are not;
* screenshots of each explorer at its default and at its first slider's maximum, on the
  phone and the desktop: ``tests/artifacts/i21-<app>-<phone|desktop>-<default|max>.png``.
"""

from __future__ import annotations

import pytest
from a11y_helpers import open_ready
from book_helpers import ARTIFACTS

pytestmark = [pytest.mark.browser, pytest.mark.book]

#: Smallest height of the figure's text on a phone, CSS px ("at least about 10").
MIN_TEXT_PX = 9.5


def smallest_text_px(app_name):
    """Height in frame pixels of the smallest visible text the live app draws."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.text import Text

    from tractorlib.widgets import APPS

    app = APPS[app_name][1]()
    fig = app.figure
    sizes = [
        t.get_fontsize() * fig.dpi / 72.0
        for t in fig.findobj(Text)
        if t.get_visible() and t.get_text().strip()
    ]
    return min(sizes)


LAYOUT = r"""(root) => {
  const panels = Array.from(root.querySelectorAll('.tl-explorer-panel img'));
  const frame = root.querySelector('img.tl-explorer-frame');
  const values = Array.from(root.querySelectorAll('.tl-readout-value'));
  const broken = values.filter(v => {
    const lh = parseFloat(getComputedStyle(v).lineHeight) || 16;
    return v.getBoundingClientRect().height > 1.5 * lh;
  }).map(v => v.textContent);
  return {narrow: root.classList.contains('tl-narrow'),
          frameShown: frame.getBoundingClientRect().width > 0,
          panels: panels.map(p => ({shown: p.getBoundingClientRect().width,
                                    natural: p.naturalWidth,
                                    box: p.parentElement.getBoundingClientRect().width})),
          scrollWidth: document.documentElement.scrollWidth, innerWidth: window.innerWidth,
          broken: broken, values: values.length};
}"""


def _explorer_pages(book):
    pages = {}
    for page in sorted(book.glob("notebooks/*.html")):
        text = page.read_text("utf-8")
        for chunk in text.split('data-explorer="')[1:]:
            pages.setdefault(chunk.split('"', 1)[0], page)
    return pages


def test_explorers_on_a_phone_and_a_desktop(book, browser):
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    pages = _explorer_pages(book)
    assert len(pages) >= 8, pages
    bad = []
    seen = {}
    for app, path in pages.items():
        small = smallest_text_px(app)
        for where, viewport in (("phone", (375, 812)), ("desktop", (1280, 900))):
            with open_ready(browser, path, book, viewport=viewport) as (page, visit):
                root = page.locator(f'.tl-explorer[data-explorer="{app}"]')
                root.scroll_into_view_if_needed()
                layout = root.evaluate(LAYOUT)
                root.screenshot(path=str(ARTIFACTS / f"i21-{app}-{where}-default.png"))
                # the first slider to its maximum (End), then wait for that frame
                slider = root.locator("input[type=range]").first
                slider.focus()
                page.keyboard.press("End")
                page.wait_for_function(
                    "(r) => r.dataset.shown === r.dataset.frame", arg=root.element_handle()
                )
                page.wait_for_function(
                    "(r) => Array.from(r.querySelectorAll('img')).every(i => !i.src || i.complete)",
                    arg=root.element_handle(),
                )
                root.screenshot(path=str(ARTIFACTS / f"i21-{app}-{where}-max.png"))
                after = root.evaluate(LAYOUT)
                if where == "phone":
                    # a tap on the figure opens the whole frame; a tap on it closes it
                    root.locator(".tl-explorer-figure").click()
                    page.wait_for_function(
                        "(r) => r.querySelector('dialog.tl-explorer-zoom').open",
                        arg=root.element_handle(),
                    )
                    page.screenshot(path=str(ARTIFACTS / f"i21-{app}-phone-zoom.png"))
                    root.locator("dialog.tl-explorer-zoom img").click()
                    page.wait_for_function(
                        "(r) => !r.querySelector('dialog.tl-explorer-zoom').open",
                        arg=root.element_handle(),
                    )
            assert not visit.outside, visit.outside
            for state in (layout, after):
                if state["scrollWidth"] > state["innerWidth"]:
                    bad.append(f"{app} {where}: page {state['scrollWidth']} px wide")
                if state["broken"]:
                    bad.append(f"{app} {where}: readout values broken: {state['broken']}")
            if where == "phone":
                if not layout["narrow"] or len(layout["panels"]) < 2:
                    bad.append(f"{app} phone: panels not stacked ({layout})")
                    continue
                scale = min(p["shown"] / p["natural"] for p in layout["panels"])
                text_px = small * scale
                seen[app] = round(text_px, 1)
                if text_px < MIN_TEXT_PX:
                    bad.append(f"{app} phone: smallest figure text {text_px:.1f} px")
            elif layout["narrow"] or not layout["frameShown"]:
                bad.append(f"{app} desktop: the whole frame is not shown ({layout})")
    print("smallest figure text on a phone, CSS px:", seen)
    assert not bad, "\n".join(bad)
