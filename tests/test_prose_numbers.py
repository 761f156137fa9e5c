"""Numbers in the notebooks' prose come from the code.

The markdown of a notebook source may contain a number in three ways only:

* from a placeholder ``{{ ... }}`` that ``notebooks/_src/_prose.py`` fills in at build time
  from the notebook's ``prose`` cells (so a changed model cannot leave a stale number);
* as the book's own data or printed answers (any number in the chapter text or in the
  homework data sheet), an equation or section number (14.N), a year;
* from the small explicit allow-list below: inputs a notebook chooses (a 50 mm bump, a
  20 m circle), each listed with the notebook that uses it.

Code spans and display/inline math are checked like prose, except the ``\\tag{}`` labels.
Everything else fails the test, naming the notebook, the number and its context.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SRC = ROOT / "notebooks" / "_src"
BOOK_NUMBERS = ROOT / "tests" / "data_prose" / "book_numbers.txt"
sys.path.insert(0, str(SRC))
import _prose  # noqa: E402
import build  # noqa: E402  (notebooks/_src/build.py: its parser)

NUMBER = re.compile(r"(?<![\w.])\d+(?:\.\d+)?(?![\d])")
STRIP = [
    _prose.PLACEHOLDER,  # computed at build time
    re.compile(r"\\tag\{[^}]*\}"),  # equation labels
    re.compile(r"`[^`\n]*`"),  # code the reader runs (library calls with their inputs)
    re.compile(r"\b14-\d\d\b"),  # notebook names
    re.compile(r"^\s*\d+\.\s", re.M),  # numbered-list markers
    re.compile(r"<[^>]+>"),  # html tags (details, summary)
]
EQUATION_OR_SECTION = re.compile(r"^14\.\d{1,2}$")

#: Inputs a notebook chooses that the book does not print, per notebook.
ALLOWED = {
    "*": {str(n) for n in range(13)} | {"1.0", "2.0", "100", "1000", "0.5", "0.3", "90"},
    "14-03": {"1.2", "1.30", "1.33"},  # pitch rates to try either side of the threshold
    "14-06": {"1.2"},
    "14-07": {"50", "0.8"},  # a 50 mm step; tyres 20 % softer (exercise)
    "14-08": {"0.05", "0.15"},  # steer angles, rad, of the step and of exercise 3
    "14-10": {"50", "1800"},  # a 50 N scale error; exercise 3's lift height, mm
    "14-11": {"0.01"},  # a timing error, s
    # the literature's weight-split ranges and slip targets (D497 as commonly quoted), and
    # the optimiser's constraints (slip at most 15 %, front share at least 20 %)
    "14-13": {"25", "30", "35", "40", "45", "55", "60", "65", "70", "75", "15", "20", "8"},
    # a tyre designation read aloud (480/70R34, 11.2-20), the field paper's published masses
    # (Kim et al. 2022: 3894 kg in the text, 4072 kg in Table 1) and the spec sheet's stated
    # assumptions (60 % on the rear axle, 120/160 kPa)
    "14-14": {"480", "70", "34", "11.2", "3894", "4072", "60", "160"},
}


def _book_numbers() -> set[str]:
    lines = BOOK_NUMBERS.read_text().splitlines()
    return {x.strip() for x in lines if x.strip() and not x.startswith("#")}


BOOK = _book_numbers()


def typed_numbers(markdown: str, allowed: set[str]) -> list[str]:
    """Numbers in ``markdown`` that are neither computed, the book's, nor allowed."""
    text = markdown
    for pattern in STRIP:
        text = pattern.sub(" ", text)
    bad = []
    for m in NUMBER.finditer(text):
        n = m.group()
        if n in allowed or n in BOOK or EQUATION_OR_SECTION.match(n):
            continue
        if len(n) == 4 and n.isdigit() and 1900 <= int(n) <= 2099:
            continue
        bad.append(f"{n!r} in ...{text[max(0, m.start() - 40) : m.end() + 20]!r}")
    return bad


def test_typed_numbers_catches_a_typed_value():
    assert typed_numbers("the limit is 101.8 kN", set()) != []
    assert typed_numbers("the limit is {{ fmt(x, '.1f') }} kN (eq. 14.21)", set()) == []
    assert typed_numbers("call `f(t, 0.137)` then", set()) == []


def test_render_fills_placeholders():
    cells = [
        ("code", "x = 2 / 3", ["prose"]),
        ("code", "y = 1 / 0", []),  # not a prose cell: never run at build time
        ("markdown", "two thirds is {{ fmt(x, '.3f') }}, {{ fmt(x, '.0%') }}", []),
    ]
    (_, _, (kind, body, _)) = _prose.render(cells)
    assert body == "two thirds is 0.667, 67%"
    with pytest.raises(RuntimeError, match="nope"):
        _prose.render([("markdown", "{{ nope }}", [])])
    with pytest.raises(ValueError, match="finite"):
        _prose.fmt(float("nan"))


SOURCES = sorted(p for p in SRC.glob("14-*.py"))


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: p.stem[:5])
def test_prose_numbers_come_from_code(path):
    allowed = ALLOWED["*"] | ALLOWED.get(path.stem[:5], set())
    bad = []
    for kind, body, _ in build.parse(path.read_text()):
        if kind == "markdown":
            bad += typed_numbers(body, allowed)
    assert not bad, f"{path.name}: numbers typed by hand:\n" + "\n".join(bad)
