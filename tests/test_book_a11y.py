"""WCAG 2.1 AA on every page of the built book.

* axe-core (bundled by ``axe-playwright-python``) with the WCAG 2.0/2.1 A and AA rules over
  every built page in Debian's headless Chromium, network cut: zero violations; the explorer
  pages also at a phone's 375 x 812;
* every image of a page says what it shows: an ``alt`` that is not a file name (a figure's
  title, axes and lines; an explorer frame's settings and numbers; an animation's story);
* explorer sliders announce their value with its unit (``aria-valuetext``);
* animations are keyboard-operable: the "next frame" button, reached by Tab and pressed
  with Enter, moves the frame.
"""

from __future__ import annotations

import re

import pytest
from a11y_helpers import axe_violations, book_pages, open_ready

pytestmark = [pytest.mark.browser, pytest.mark.book]


def _report(found: dict) -> str:
    lines = []
    for page, violations in found.items():
        for v in violations:
            lines.append(f"{page}: {v['id']} ({v['impact']}, {v['count']}x) {v['help']}")
            lines += [f"    {n}" for n in v["nodes"]]
    return "\n".join(lines)


def test_every_page_passes_axe_wcag21_aa(book, browser):
    pages = book_pages(book)
    assert len(pages) > 50, pages
    found = {}
    for path in pages:
        with open_ready(browser, path, book) as (page, _visit):
            violations = axe_violations(page)
        if violations:
            found[str(path.relative_to(book))] = violations
    assert not found, f"{len(found)} of {len(pages)} pages fail:\n" + _report(found)


def test_explorer_pages_pass_axe_on_a_phone(book, browser):
    pages = [p for p in book_pages(book) if "tl-explorer" in p.read_text("utf-8")]
    assert len(pages) >= 7, pages
    found = {}
    for path in pages:
        with open_ready(browser, path, book, viewport=(375, 812)) as (page, visit):
            assert visit.ready["explorers"] >= 1
            violations = axe_violations(page)
        if violations:
            found[str(path.relative_to(book))] = violations
    assert not found, _report(found)


#: Every image in the main column: its alt text, and (explorers) the sliders' value texts.
IMAGES = r"""() => {
  const main = document.querySelector('main') || document.body;
  // the zoom dialog's copy and the phone-layout crops are decorative (alt=""): the frame
  // itself (or the crops' role=img box) carries the text
  const imgs = Array.from(main.querySelectorAll('img')).filter(i =>
      !i.closest('dialog') && !i.closest('.tl-explorer-panel'));
  return {
    images: imgs.map(i => ({src: (i.getAttribute('src') || '').slice(-40),
                            alt: i.getAttribute('alt'), cls: i.className, id: i.id})),
    sliders: Array.from(document.querySelectorAll('.tl-explorer input[type=range]')).map(s =>
      ({label: s.labels.length ? s.labels[0].textContent : '',
        valuetext: s.getAttribute('aria-valuetext')})),
  };
}"""

FILE_NAME = re.compile(r"\.(png|jpe?g|webp|svg|gif)$|^[0-9a-f]{16,}", re.IGNORECASE)


def test_every_image_says_what_it_shows(book, browser):
    bad = []
    counts = {"figures": 0, "explorer frames": 0, "animations": 0}
    for path in book_pages(book):
        if "<img" not in path.read_text("utf-8"):
            continue
        with open_ready(browser, path, book) as (page, _visit):
            seen = page.evaluate(IMAGES)
        name = str(path.relative_to(book))
        for img in seen["images"]:
            alt = (img["alt"] or "").strip()
            if "tl-explorer-frame" in img["cls"]:
                counts["explorer frames"] += 1
                ok = alt.startswith("Figure of the") and re.search(r"\d", alt)
            elif img["id"].startswith("_anim_img"):
                counts["animations"] += 1
                ok = alt.startswith("Animation")
            else:
                counts["figures"] += 1
                ok = len(alt) >= 20 and not FILE_NAME.search(alt)
            if not ok:
                bad.append(f"{name}: {img['src']} alt={alt[:80]!r}")
        for s in seen["sliders"]:
            # the slider's unit is in its label, "drawbar pull (kN)": the value text says it
            unit = re.search(r"\(([^)]*)\)\s*$", s["label"])
            text = s["valuetext"] or ""
            if not text or (unit and unit.group(1) not in text):
                bad.append(f"{name}: slider {s['label']!r} aria-valuetext={text!r}")
    assert counts["figures"] > 20 and counts["explorer frames"] >= 8, counts
    assert counts["animations"] >= 3, counts
    assert not bad, "\n".join(bad)


def test_animations_are_keyboard_operable(book, browser):
    pages = [p for p in book_pages(book) if "_anim_img" in p.read_text("utf-8")]
    assert pages
    for path in pages:
        with open_ready(browser, path, book) as (page, _visit):
            before = page.eval_on_selector("input[id^=_anim_slider]", "s => Number(s.value)")
            button = page.locator(".anim-buttons button[aria-label='Next frame']").first
            button.focus()
            assert page.evaluate("() => document.activeElement.getAttribute('aria-label')") == (
                "Next frame"
            )
            page.keyboard.press("Enter")
            page.wait_for_function(
                "(b) => Number(document.querySelector('input[id^=_anim_slider]').value) > b",
                arg=before,
            )
            slider = page.locator("input[id^=_anim_slider]").first
            slider.focus()
            page.keyboard.press("ArrowRight")
            page.wait_for_function(
                "(b) => Number(document.querySelector('input[id^=_anim_slider]').value) > b + 1",
                arg=before,
            )
