"""The homework's text never writes a problem or a section like an equation number.

The review of the teaching text found "(14.5)" read as eq. 14.5 where Prob. 14.5 or §14.5
was meant.
Every chapter number in the homework notebook's prose, the statements, the data sheet and
``book/homework.md`` must say what it is: ``Prob. 14.5``/``Probs. 14.4-14.7``, ``eq. (14.21)``,
``§14.6``, ``Fig. 14.15`` (a list or range continues its prefix: "Probs. 14.4(a), 14.6(a) and
14.9(a)", "eqs. (14.18), (14.19)"). Answer ids in code (```14.6a.Rf```) and ``\\tag{}`` labels
are not prose. Also: the 14.4(b) cone index is flagged as our assumption.
"""

import re
import sys
from pathlib import Path

import pytest

from tractorlib.homework import problem_set, statement
from tractorlib.homework.statements import statements

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "notebooks" / "_src"))
import build  # noqa: E402  (notebooks/_src/build.py: its parser)

NUMBER = re.compile(r"(?<![\w.])14\.\d{1,2}(?:\([a-z]\))?(?![\w.]*\w)")
PREFIX = re.compile(r"(?:Probs?\.|Problems?|[Ee]qs?\.|§|Fig\.|Figs?\.)\s*\(?$")
CONTINUES = re.compile(r"^\)?(?:\([a-z]\))?\s*(?:,|and|-|–|to)\s*\(?$")
STRIP = re.compile(r"`[^`\n]*`|\\tag\{[^}]*\}|\bsolution\(\"[^\"]*\"\)")


def unlabelled(text):
    """The chapter numbers in ``text`` that say neither Prob., eq., § nor Fig."""
    text = STRIP.sub(" ", text)
    bad, last_ok_end = [], None
    for m in NUMBER.finditer(text):
        before = text[max(0, m.start() - 12) : m.start()]
        ok = bool(PREFIX.search(before))
        if not ok and last_ok_end is not None:
            ok = bool(CONTINUES.match(text[last_ok_end : m.start()].strip() or "-"))
            ok = ok and m.start() - last_ok_end <= 8
        if ok:
            last_ok_end = m.end()
        else:
            bad.append(text[max(0, m.start() - 30) : m.end() + 10].replace("\n", " "))
    return bad


def test_unlabelled_catches_a_bare_number():
    assert unlabelled("the limit (14.5) and section 14.6") != []
    assert unlabelled("Probs. 14.4(a), 14.6(a) and 14.9(a); eqs. (14.18), (14.19); §14.6") == []
    assert unlabelled("Probs. 14.4-14.7 and Prob. 14.5(b); eqs. (14.24)-(14.25)") == []


def _notebook_prose():
    cells = build.parse((ROOT / "notebooks" / "_src" / "homework.py").read_text("utf-8"))
    return [src for kind, src, _tags in cells if kind == "markdown"]


def test_homework_notebook_prose_labels_every_number():
    bad = [b for src in _notebook_prose() for b in unlabelled(src)]
    # headings "## Prob. 14.6: ..." name the problem; the try-first button names its block
    bad = [b for b in bad if "worked solution (" not in b]
    assert bad == []


def test_book_page_labels_every_number():
    text = (ROOT / "book" / "homework.md").read_text("utf-8")
    bad = [b for b in unlabelled(text) if "worked solution (" not in b]
    assert bad == []


@pytest.mark.parametrize("variant", [None, 7])
def test_statements_and_data_sheet_label_every_number(variant):
    bad = []
    for s in statements(variant):
        # each statement's own header "**Problem 14.6 -- ...**" is labelled by "Problem"
        bad += unlabelled(s.text)
    bad += unlabelled(problem_set(None, variant).text)
    assert bad == []


def test_cone_index_of_14_4b_is_flagged_as_our_assumption():
    text = " ".join(statement("14.4").text.split())
    assert "1750 kN/m² -- our assumption: the book names the soil only in Prob. 14.5(b)" in text
    assert any("14.4(b)" in a and "assumes" in a for a in problem_set("14.4").assumptions)
    prose = " ".join(" ".join(_notebook_prose()).split())
    assert "**The soil is our assumption.** Prob. 14.4(b) names no soil" in prose
