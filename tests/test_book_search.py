"""The book's offline search: an equation number finds the section that defines
the equation first, and result snippets are plain text (no TeX commands).

The page that defines an equation is found from the notebook sources (the notebook whose
markdown holds ``\\tag{14.21}``), independently of the book's own index code. The search
page is opened from ``file://`` in headless Chromium, network cut.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from a11y_helpers import open_ready

pytestmark = [pytest.mark.browser, pytest.mark.book]

ROOT = Path(__file__).resolve().parent.parent


def tex_commands() -> set[str]:
    """Every TeX command (``frac``, ``theta``, ``tag``, ...) in the notebooks' markdown."""
    names = set()
    for nb in (ROOT / "notebooks").glob("*.ipynb"):
        for c in json.loads(nb.read_text("utf-8"))["cells"]:
            if c["cell_type"] == "markdown":
                src = "".join(c["source"]) if isinstance(c["source"], list) else c["source"]
                names |= set(re.findall(r"\\([A-Za-z]+)", src))
    return names


def tex_left(snippet: str, commands: set[str]) -> list[str]:
    """The TeX commands (of ``commands``) or TeX delimiters left in a snippet."""
    found = [m.group(0) for m in re.finditer(r"\\([A-Za-z]+)(?![A-Za-z])", snippet)]
    found = [f for f in found if f[1:] in commands]
    return found + re.findall(r"\\[()\[\]]|\$\$", snippet)


def defining_notebooks(number: str) -> list[str]:
    """Stems of the notebooks whose markdown cells carry ``\\tag{number}``: the chapter's
    (``14-*``) if any shows it (the homework shows some again), else all."""
    found = []
    for nb in sorted((ROOT / "notebooks").glob("*.ipynb")):
        cells = json.loads(nb.read_text("utf-8"))["cells"]
        text = "".join(
            "".join(c["source"]) if isinstance(c["source"], list) else c["source"]
            for c in cells
            if c["cell_type"] == "markdown"
        )
        if re.search(r"\\tag\*?\{\s*" + re.escape(number) + r"\s*\}", text):
            found.append(nb.stem)
    return [s for s in found if s.startswith("14-")] or found


RESULTS = r"""() => Array.from(document.querySelectorAll('#search-results ul.search > li'))
  .map(li => ({href: li.querySelector('a').getAttribute('href'),
               title: li.querySelector('a').textContent,
               snippet: (li.querySelector('p.context') || {textContent: ''}).textContent}))"""

#: Search is done when Sphinx has written the summary line ("Search finished, ..."): it is
#: empty until the last result is listed. (Its progress pulse is no signal: a pending pulse
#: can restart it after the search stopped it.)
DONE = r"""() => {
  const s = document.querySelector('#search-results p.search-summary');
  return !!s && s.textContent.trim().length > 0;
}"""


def search(browser, book, query):
    url = book / "search.html"
    with open_ready(browser, url, book) as (page, visit):
        page.goto(url.resolve().as_uri() + "?q=" + query, wait_until="load")
        page.wait_for_function(DONE)
        return page.evaluate(RESULTS), visit


@pytest.mark.parametrize("number", ["14.21", "14.14", "14.29", "14.53"])
def test_equation_number_finds_its_section_first(book, browser, number):
    defining = defining_notebooks(number)
    assert defining, f"no notebook defines eq. {number}"
    results, visit = search(browser, book, number)
    assert results, f"no result for {number}"
    first = results[0]["href"]
    assert any(f"notebooks/{stem}.html" in first for stem in defining), (
        number,
        defining,
        [r["href"] for r in results[:5]],
    )
    assert "#" in first, f"the first result should point at the section: {first}"
    assert not visit.outside and not visit.errors, (visit.outside, visit.errors)


@pytest.mark.parametrize("query", ["14.21", "14.14", "traction", "cone index", "overturn"])
def test_snippets_are_plain_text(book, browser, query):
    results, _visit = search(browser, book, query)
    assert results
    with_snippet = [r for r in results if r["snippet"].strip()]
    assert with_snippet, results[:3]
    commands = tex_commands()
    assert {"frac", "tag"} <= commands  # the notebooks do use TeX
    bad = [r["snippet"] for r in results if tex_left(r["snippet"], commands)]
    assert not bad, bad[:3]
