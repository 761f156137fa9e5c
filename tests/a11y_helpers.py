"""Helpers of the book's accessibility, request and search tests.

* :func:`book_pages` lists every built page;
* :func:`open_ready` opens one with every request outside the book aborted and recorded,
  and waits (for events: the load event, MathJax's startup promise, every image's load,
  every explorer's first frame, every animation's first frame), never for a fixed time or
  for "network idle";
* :func:`axe_violations` runs axe-core (bundled by PyPI's ``axe-playwright-python``) with
  the WCAG 2.0/2.1 A and AA rules on the open page.
"""

from __future__ import annotations

import contextlib
from dataclasses import dataclass, field
from pathlib import Path

from book_helpers import HTML, open_page

#: The WCAG rules asked for: 2.0 and 2.1, levels A and AA.
WCAG_TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]

#: Resolves when the page is ready to be read: MathJax typeset, images loaded, explorers
#: showing their first frame, animations showing theirs.
READY = r"""
async () => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
    await MathJax.startup.promise;
  }
  const loaded = (img) => img.complete ? null : new Promise(r => {
    img.addEventListener('load', r, {once: true});
    img.addEventListener('error', r, {once: true});
  });
  await Promise.all(Array.from(document.images).map(loaded));
  const explorers = Array.from(document.querySelectorAll('.tl-explorer[data-explorer]'));
  await Promise.all(explorers.map(root => new Promise(r => {
    const done = () => root.dataset.ready && root.dataset.shown === root.dataset.frame;
    if (done()) return r();
    const o = new MutationObserver(() => { if (done()) { o.disconnect(); r(); } });
    o.observe(root, {attributes: true});
  })));
  return {explorers: explorers.length,
          animations: document.querySelectorAll('img[id^="_anim_img"]').length};
}
"""

#: An animation's first frame is set by matplotlib's script in a timeout after the load.
ANIMATIONS_SHOWN = """() => Array.from(document.querySelectorAll('img[id^="_anim_img"]'))
  .every(i => i.getAttribute('src') && i.complete)"""


def book_pages(html_dir: Path = HTML) -> list[Path]:
    """Every HTML page of the built book (not the copied sources or static files)."""
    return sorted(
        p
        for p in html_dir.rglob("*.html")
        if not {"_static", "_sources", "_images"} & set(p.relative_to(html_dir).parts)
    )


@dataclass
class Visit:
    url: str
    outside: list[str] = field(default_factory=list)  # requests that would leave the book
    errors: list[str] = field(default_factory=list)  # console errors and page errors
    ready: dict = field(default_factory=dict)


@contextlib.contextmanager
def open_ready(browser, path: Path, html_dir: Path = HTML, viewport=(1280, 900)):
    """Open a built page, network cut (:func:`book_helpers.open_page`), and wait until it is
    ready; yields ``(page, visit)``."""
    with open_page(browser, path, html_dir, viewport) as (page, report):
        page.set_default_timeout(120_000)
        visit = Visit(url=report.url, outside=report.blocked, errors=report.console_errors)
        visit.ready = page.evaluate(READY)
        if visit.ready["animations"]:
            page.wait_for_function(ANIMATIONS_SHOWN)
        yield page, visit


def axe_violations(page) -> list[dict]:
    """axe-core's WCAG 2.0/2.1 A and AA violations on the open page: one dict per rule with
    its id, impact, help and the first few offending elements."""
    from axe_playwright_python.sync_playwright import Axe

    results = Axe().run(
        page,
        options={"runOnly": {"type": "tag", "values": WCAG_TAGS}, "resultTypes": ["violations"]},
    )
    out = []
    for v in results.response["violations"]:
        out.append(
            {
                "id": v["id"],
                "impact": v["impact"],
                "help": v["help"],
                "count": len(v["nodes"]),
                "nodes": [f"{n['target']} {n['html'][:120]}" for n in v["nodes"][:3]],
            }
        )
    return out
