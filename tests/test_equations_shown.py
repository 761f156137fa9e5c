"""Every numbered equation of Chapter 14 is displayed, numbered, in its section's notebook.

Eqs 14.1-14.62 each appear as a display equation ``$$ ... \\tag{14.N} $$``
in a markdown cell of the notebook of the section that derives it (the percent source and
the generated ``.ipynb``), and, when the book is built, in that page of the HTML book
(marked ``book``, like the other tests that need the built book).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SRC = ROOT / "notebooks" / "_src"
NB = ROOT / "notebooks"

#: Which notebook derives which equations (the chapter's sections).
SECTIONS = {
    "14-03": range(1, 15),
    "14-04": range(15, 21),
    "14-05": range(21, 26),
    "14-06": range(26, 30),
    "14-07": range(30, 46),
    "14-08": range(46, 53),
    "14-09": range(53, 57),
    "14-10": range(57, 61),
    "14-11": range(61, 63),
}
DISPLAY = re.compile(r"\$\$(.+?)\$\$", re.S)
TAG = re.compile(r"\\tag\{(14\.\d+)\}")


def _one(pattern: str, folder: Path, ext: str) -> Path:
    (path,) = folder.glob(f"{pattern}-*.{ext}")
    return path


def _markdown_of_source(path: Path) -> list[str]:
    cells, md, lines = [], False, []
    for line in path.read_text().splitlines() + ["# %%"]:
        if line.startswith("# %%"):
            if md:
                cells.append("\n".join(lines))
            md, lines = "[markdown]" in line, []
        elif md:
            lines.append(line[2:] if line.startswith("# ") else line.lstrip("#"))
    return cells


def displayed_tags(markdown: list[str]) -> set[str]:
    """The equation numbers tagged inside ``$$ ... $$`` displays of the markdown cells."""
    return {tag for cell in markdown for d in DISPLAY.findall(cell) for tag in TAG.findall(d)}


def test_displayed_tags_finds_only_display_math():
    # the checker must not count a number written in prose or in inline math
    assert displayed_tags(["see eq. 14.3 and $x \\tag{14.4}$"]) == set()
    assert displayed_tags(["$$ a = b \\tag{14.7} $$ text $$c\\tag{14.8}$$"]) == {"14.7", "14.8"}


@pytest.mark.parametrize("section", sorted(SECTIONS))
def test_source_shows_its_equations(section):
    shown = displayed_tags(_markdown_of_source(_one(section, SRC, "py")))
    missing = [f"14.{n}" for n in SECTIONS[section] if f"14.{n}" not in shown]
    assert not missing, f"{section}: equations not displayed with their number: {missing}"


@pytest.mark.parametrize("section", sorted(SECTIONS))
def test_built_notebook_shows_its_equations(section):
    nb = json.loads(_one(section, NB, "ipynb").read_text())
    md = ["".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown"]
    shown = displayed_tags(md)
    missing = [f"14.{n}" for n in SECTIONS[section] if f"14.{n}" not in shown]
    assert not missing, f"{section}.ipynb (rebuild it): equations missing: {missing}"


def test_every_equation_has_a_section():
    numbers = sorted(n for r in SECTIONS.values() for n in r)
    assert numbers == list(range(1, 63))


@pytest.mark.book
def test_book_shows_every_equation(book):
    for section, numbers in SECTIONS.items():
        (page,) = (book / "notebooks").glob(f"{section}-*.html")
        html = page.read_text()
        missing = [f"14.{n}" for n in numbers if f"\\tag{{14.{n}}}" not in html]
        assert not missing, f"book page {page.name}: equations missing: {missing}"
