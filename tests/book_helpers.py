"""Helpers for tests/test_book.py: build the book when stale, drive it in headless Chromium.

Kept apart from the test module so a person can also run a page check by hand::

    .venv/bin/python -c "from tests.book_helpers import *; print(inspect_page(...))"
"""

from __future__ import annotations

import contextlib
import os
import re
import subprocess
from dataclasses import dataclass, field
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urldefrag, urlsplit

ROOT = Path(__file__).resolve().parent.parent
BOOK = ROOT / "book"
HTML = BOOK / "_build" / "html"
ARTIFACTS = ROOT / "tests" / "artifacts"
#: Written by ``make book`` after a successful build (warnings are errors), removed before.
STAMP = BOOK / "_build" / ".book-built"
#: Debian's Chromium (``make browser-deps``). ``TRACTORLIB_CHROMIUM`` overrides the path for
#: the tests only (e.g. ``TRACTORLIB_CHROMIUM=/nonexistent`` to see the skip / CI failure).
CHROMIUM = Path(os.environ.get("TRACTORLIB_CHROMIUM", "/usr/bin/chromium"))
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


def chromium_missing_reason(chromium: Path = CHROMIUM) -> str | None:
    """Why the browser tests cannot run here, or None when Chromium and Playwright are there."""
    if not (chromium.is_file() and os.access(chromium, os.X_OK)):
        return (
            f"Chromium not found at {chromium}: the browser tests need Debian's chromium "
            "(`make browser-deps` as root, or `sudo apt-get install chromium`)"
        )
    try:
        import playwright  # noqa: F401
    except ImportError:
        return "playwright is not installed (pip install -e '.[test]')"
    return None


def book_sources() -> list[Path]:
    """Every file the built book depends on."""
    patterns = [
        (BOOK, "*.md"),
        (BOOK, "*.py"),
        (BOOK, "*.bib"),
        (BOOK / "_static", "*"),
        (ROOT / "notebooks", "*.ipynb"),
        (ROOT / "tractorlib", "**/*.py"),
        (ROOT / "tractorlib" / "data", "**/*"),
        (ROOT / "data", "*"),
    ]
    files = []
    for folder, pattern in patterns:
        files += [p for p in folder.glob(pattern) if p.is_file()]
    return files


def book_is_stale() -> bool:
    """True when the built book is missing or older than one of its sources."""
    stamp = STAMP
    if not (HTML / "index.html").is_file() or not stamp.is_file():
        return True
    built = stamp.stat().st_mtime
    return any(p.stat().st_mtime > built for p in book_sources())


def build_book() -> subprocess.CompletedProcess:
    """Run ``make book`` (warnings are errors); returns the completed process."""
    return subprocess.run(["make", "-C", str(ROOT), "book"], capture_output=True, text=True)


# -- static checks of the built HTML ------------------------------------------------------------

#: (tag, attribute) pairs that make the browser fetch something when the page loads.
LOADED = {
    ("script", "src"),
    ("img", "src"),
    ("link", "href"),
    ("iframe", "src"),
    ("source", "src"),
    ("video", "src"),
    ("audio", "src"),
    ("embed", "src"),
    ("object", "data"),
    ("input", "src"),
}


class _Refs(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.refs: list[tuple[str, str, str]] = []  # (tag, attr, value)
        self.ids: set[str] = set()

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        for key in ("id", "name"):
            if attrs.get(key):
                self.ids.add(attrs[key])
        for attr in ("href", "src", "data"):
            value = attrs.get(attr)
            if value is not None:
                self.refs.append((tag, attr, value))


def parse_html(path: Path) -> _Refs:
    parser = _Refs()
    parser.feed(path.read_text(encoding="utf-8"))
    return parser


def is_external(url: str) -> bool:
    scheme = urlsplit(url).scheme
    return bool(scheme) or url.startswith("//")


@dataclass
class LinkReport:
    checked: int = 0
    broken: list[str] = field(default_factory=list)
    external_loads: list[str] = field(default_factory=list)


def check_links(html_dir: Path = HTML) -> LinkReport:
    """Every href/src of every page: internal targets (and #anchors) exist; nothing loaded
    from outside (``<a href="https://...">`` links are allowed, they are not fetched)."""
    report = LinkReport()
    pages = sorted(p for p in html_dir.rglob("*.html") if "_static" not in p.parts)
    ids: dict[Path, set[str]] = {}
    parsed = {p: parse_html(p) for p in pages}
    for page, refs in parsed.items():
        ids[page.resolve()] = refs.ids
    for page, refs in parsed.items():
        for tag, attr, value in refs.refs:
            if value.startswith(("mailto:", "javascript:", "data:", "tel:")) or value == "":
                continue
            if is_external(value):
                if (tag, attr) in LOADED and not _is_plain_link(page, value):
                    report.external_loads.append(
                        f"{page.relative_to(html_dir)}: <{tag} {attr}={value}>"
                    )
                continue
            report.checked += 1
            target, fragment = urldefrag(value)
            target = urlsplit(target).path  # drop ?digest=... cache busters
            target_path = (page.parent / unquote(target)).resolve() if target else page.resolve()
            if not target_path.exists():
                report.broken.append(f"{page.relative_to(html_dir)}: {value} (no such file)")
                continue
            if target_path.is_dir():
                target_path = target_path / "index.html"
                if not target_path.exists():
                    report.broken.append(f"{page.relative_to(html_dir)}: {value} (folder)")
                    continue
            if fragment and target_path.suffix == ".html":
                known = ids.get(target_path)
                if known is None:
                    known = ids[target_path] = parse_html(target_path).ids
                if unquote(fragment) not in known:
                    report.broken.append(f"{page.relative_to(html_dir)}: {value} (no #{fragment})")
    return report


def _is_plain_link(page: Path, value: str) -> bool:
    """``<link rel="canonical">``-style links are not fetched; stylesheets/preloads are."""
    text = page.read_text(encoding="utf-8")
    for match in re.finditer(r"<link\b[^>]*>", text):
        tag = match.group(0)
        if value in tag:
            rel = re.search(r'rel="([^"]*)"', tag)
            return bool(rel) and not set(rel.group(1).split()) & {
                "stylesheet",
                "preload",
                "prefetch",
                "icon",
                "modulepreload",
                "manifest",
                "shortcut",
                "apple-touch-icon",
                "dns-prefetch",
                "preconnect",
            }
    return False


# -- browser -------------------------------------------------------------------------------------


@dataclass
class PageReport:
    url: str
    blocked: list[str] = field(default_factory=list)  # requests that would leave the book
    console_errors: list[str] = field(default_factory=list)
    failed: list[str] = field(default_factory=list)  # local requests that failed
    dom: dict = field(default_factory=dict)


DOM_PROBE = r"""
async () => {
  const out = {};
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
    await MathJax.startup.promise;
    out.mathjax = MathJax.version;
  } else { out.mathjax = null; }
  // images: every <img> complete with a decoded width
  out.images = Array.from(document.images).map(img => ({
      src: img.currentSrc.slice(0, 80), id: img.id, complete: img.complete,
      width: img.naturalWidth}));
  // math: every Sphinx math container must hold a MathJax rendering
  const boxes = Array.from(document.querySelectorAll('.math, div.math, span.math'));
  out.math_boxes = boxes.length;
  out.math_unrendered = boxes.filter(b => !b.querySelector('mjx-container'))
      .map(b => b.textContent.slice(0, 80));
  out.mjx = document.querySelectorAll('mjx-container').length;
  // raw TeX delimiters left in the visible text (code blocks and scripts excluded)
  const main = document.querySelector('main') || document.body;
  const clone = main.cloneNode(true);
  clone.querySelectorAll('pre, code, script, style, mjx-container, textarea, .highlight')
      .forEach(n => n.remove());
  const text = clone.textContent;
  out.raw_tex = [];
  for (const pat of ['$$', '\\(', '\\[', '\\begin{', '\\frac', '\\tag{']) {
    const i = text.indexOf(pat);
    if (i >= 0) out.raw_tex.push(text.slice(Math.max(0, i - 40), i + 40));
  }
  // equation tags: the \tag{..} of each TeX source and the label MathJax printed for it
  out.tags = [];
  if (window.MathJax && MathJax.startup && MathJax.startup.document) {
    for (const item of MathJax.startup.document.math) {
      const m = /\\tag\*?\{([^}]*)\}/.exec(item.math);
      if (!m) continue;
      const root = item.typesetRoot;
      const mml = root ? root.querySelector('mjx-assistive-mml') : null;
      const row = mml ? mml.querySelector('mlabeledtr') : null;
      const label = row ? row.firstElementChild.textContent.trim() : null;
      out.tags.push({tex: m[1], label: label,
                     drawn: !!(root && root.querySelector('mjx-labels, mjx-mlabeledtr'))});
    }
  }
  // to_jshtml animations
  out.animations = Array.from(document.querySelectorAll('img[id^="_anim_img"]')).map(img => {
    const id = img.id.slice('_anim_img'.length);
    const slider = document.getElementById('_anim_slider' + id);
    const buttons = img.closest('.animation')
        ? img.closest('.animation').querySelectorAll('.anim-buttons button').length : 0;
    return {id: id, width: img.naturalWidth, frames: slider ? Number(slider.max) + 1 : 0,
            buttons: buttons};
  });
  out.title = document.title;
  out.h1 = Array.from(document.querySelectorAll('main h1')).map(h => h.textContent.trim());
  out.page_note = !!document.querySelector('.admonition.tip');
  out.text_length = main.innerText.length;
  return out;
}
"""

STEP_ANIMATION = r"""
async (id) => {
  const img = document.getElementById('_anim_img' + id);
  const slider = document.getElementById('_anim_slider' + id);
  const buttons = Array.from(img.closest('.animation').querySelectorAll('.anim-buttons button'));
  const before = img.src;
  // the "next frame" button is the one whose onclick calls next_frame()
  const next = buttons.find(b => (b.getAttribute('onclick') || '').includes('next_frame'));
  if (!next) return {clicked: false};
  next.click();
  await new Promise(r => setTimeout(r, 100));
  return {clicked: true, changed: img.src !== before, slider: Number(slider.value),
          width: img.naturalWidth};
}
"""


#: Deadline (ms) for any page event the browser tests wait for: generous, because a busy
#: machine (a book build and a notebook server beside the tests) can take tens of seconds.
PAGE_TIMEOUT = 180_000

#: What a book page has finished doing after its ``load`` event (awaited): MathJax (loaded
#: from the book, offline) done with its first typesetting and the web fonts in; then
#: IMAGES_DONE: every image loaded or failed (a broken one is left to the probe to report).
#: The tests wait for these events, never for network silence or a fixed time.
PAGE_SETTLED = """async () => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) await MathJax.startup.promise;
  if (document.fonts) await document.fonts.ready;
}"""
IMAGES_DONE = "() => Array.from(document.images).every(i => i.complete)"


def open_browser(playwright):
    """Launch the Debian Chromium headless (never a downloaded browser)."""
    return playwright.chromium.launch(
        executable_path=str(CHROMIUM), args=CHROMIUM_ARGS, headless=True
    )


def inspect_page(
    browser, path: Path, html_dir: Path = HTML, screenshot: Path | None = None, viewport=(1280, 900)
) -> PageReport:
    """Open *path* (a built page) with the network cut and return what was seen.

    Every request that is not a ``file://`` URL inside *html_dir* is aborted and recorded.
    """
    root = html_dir.resolve().as_uri()
    report = PageReport(url=path.resolve().as_uri())
    context = browser.new_context(
        viewport={"width": viewport[0], "height": viewport[1]}, service_workers="block"
    )

    def route(r):
        url = r.request.url
        if url.startswith(root + "/") or url.startswith("data:") or url.startswith("blob:"):
            r.continue_()
        else:
            report.blocked.append(url)
            r.abort()

    context.route("**/*", route)
    page = context.new_page()
    page.on(
        "console", lambda m: report.console_errors.append(m.text) if m.type == "error" else None
    )
    page.on("pageerror", lambda e: report.console_errors.append(f"pageerror: {e}"))
    page.on(
        "requestfailed",
        lambda r: report.failed.append(f"{r.url} {r.failure}") if r.url.startswith(root) else None,
    )
    page.set_default_timeout(PAGE_TIMEOUT)
    page.goto(report.url, wait_until="load")
    page.evaluate(PAGE_SETTLED)
    page.wait_for_function(IMAGES_DONE)
    report.dom = page.evaluate(DOM_PROBE)
    if report.dom["animations"]:
        report.dom["animation_step"] = page.evaluate(
            STEP_ANIMATION, report.dom["animations"][0]["id"]
        )
    if screenshot is not None:
        screenshot.parent.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(screenshot), full_page=False)
        page.screenshot(
            path=str(screenshot.with_name(screenshot.stem + "-full.png")), full_page=True
        )
        if report.dom["animations"]:  # the first animation (after one "next frame" click)
            page.locator(".animation").first.screenshot(
                path=str(screenshot.with_name(screenshot.stem + "-anim.png"))
            )
    context.close()
    return report


@contextlib.contextmanager
def open_page(browser, path: Path | None, html_dir: Path = HTML, viewport=(1280, 900)):
    """A page with the network cut (as :func:`inspect_page`), left open for the caller.

    Yields ``(page, report)``; ``path`` (a built page) is opened first unless None. Every
    request outside ``html_dir`` is aborted and recorded in ``report.blocked``.
    """
    root = html_dir.resolve().as_uri()
    report = PageReport(url=path.resolve().as_uri() if path else "")
    context = browser.new_context(
        viewport={"width": viewport[0], "height": viewport[1]}, service_workers="block"
    )

    def route(r):
        url = r.request.url
        if url.startswith(root + "/") or url.startswith(("data:", "blob:")):
            r.continue_()
        else:
            report.blocked.append(url)
            r.abort()

    context.route("**/*", route)
    page = context.new_page()
    page.set_default_timeout(PAGE_TIMEOUT)
    page.on(
        "console", lambda m: report.console_errors.append(m.text) if m.type == "error" else None
    )
    page.on("pageerror", lambda e: report.console_errors.append(f"pageerror: {e}"))
    page.on(
        "requestfailed",
        lambda r: report.failed.append(f"{r.url} {r.failure}") if r.url.startswith(root) else None,
    )
    try:
        if path is not None:
            page.goto(report.url, wait_until="load")
        yield page, report
    finally:
        context.close()


#: Phone-layout probe: the page's scroll width, and every display equation (mjx-container)
#: whose left or right edge cannot be brought into view (by scrolling its own box, or the
#: nearest scrollable ancestor) inside the viewport and every clipping ancestor.
PHONE_PROBE = r"""
() => {
  const out = {scrollWidth: document.documentElement.scrollWidth, innerWidth: window.innerWidth, cut: [], n: 0};
  const clips = (el) => { const s = getComputedStyle(el).overflowX; return s !== 'visible'; };
  const scrolls = (el) => { const s = getComputedStyle(el).overflowX; return (s === 'auto' || s === 'scroll') && el.scrollWidth > el.clientWidth + 1; };
  for (const c of document.querySelectorAll('mjx-container[display="true"]')) {
    out.n++;
    const parts = Array.from(c.querySelectorAll('mjx-math, mjx-labels, mjx-mtd'));
    const extent = () => { let l = Infinity, r = -Infinity; for (const p of parts) { const b = p.getBoundingClientRect(); if (b.width > 0) { l = Math.min(l, b.left); r = Math.max(r, b.right); } } return [l, r]; };
    // the visible window: the viewport cut by every clipping ancestor
    const visible = () => { let l = 0, r = window.innerWidth; for (let a = c; a && a !== document.documentElement; a = a.parentElement) { if (clips(a)) { const b = a.getBoundingClientRect(); l = Math.max(l, b.left); r = Math.min(r, b.right); } } return [l, r]; };
    let box = c; while (box && box !== document.body && !scrolls(box)) box = box.parentElement;
    if (box === document.body) box = null;
    let leftOk, rightOk, l, r, vl, vr;
    if (box) { box.scrollLeft = 0; [l] = extent(); [vl] = visible(); leftOk = l >= vl - 1;
      box.scrollLeft = box.scrollWidth; [, r] = extent(); [, vr] = visible(); rightOk = r <= vr + 1; box.scrollLeft = 0; }
    else { [l, r] = extent(); [vl, vr] = visible(); leftOk = l >= vl - 1; rightOk = r <= vr + 1; }
    if (!(leftOk && rightOk)) out.cut.push({text: c.textContent.slice(-20), l: Math.round(l), r: Math.round(r), vl: Math.round(vl), vr: Math.round(vr), box: box ? box.tagName + '.' + box.className : null});
  }
  return out;
}
"""
