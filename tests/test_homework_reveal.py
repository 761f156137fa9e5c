"""Try first, then reveal (tractorlib.homework.reveal, notebooks/_src/build.py).

* the packing: blocks named by their heading or ``solution:NAME``, packed and unpacked,
  expanded back for the book; wrong keys named;
* the homework notebook as built: no cell source but the pack cell holds a solution value
  (values derived from the answer key, ``reveal_helpers``);
* executed (a real kernel, nbclient): Run All shows no answer of the key beyond what the
  statements state; then every worked solution, asked for one at a time
  (``solution(key)``), runs without error and shows the computed value of every answer of
  its problem (the same check for the instructor's key as nbval did for the old outputs).
"""

import sys
from pathlib import Path

import nbformat
import pytest
from reveal_helpers import give_aways, leaks, statements_text, value_shown

from tractorlib.errors import InputError
from tractorlib.homework import variant
from tractorlib.homework.notebook import answer_ids
from tractorlib.homework.reveal import (
    PACK_TAG,
    REVEAL_TAG,
    Block,
    Solutions,
    expand_solutions,
    notebook_blocks,
    pack,
    solution_blocks,
    split_solutions,
    unpack,
)

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "notebooks" / "_src"))
import build  # noqa: E402  (notebooks/_src/build.py)

HOMEWORK = ROOT / "notebooks" / "homework.ipynb"


def _md(src, tags=()):
    return nbformat.v4.new_markdown_cell(src, metadata={"tags": list(tags)} if tags else {})


def _code(src, tags=()):
    return nbformat.v4.new_code_cell(src, metadata={"tags": list(tags)} if tags else {})


def _nb(cells):
    nb = nbformat.v4.new_notebook()
    nb.cells = cells
    return nb


def test_blocks_are_named_by_heading_number_text_or_tag():
    cells = [
        _md("# Homework\n\n## 14.6 Two-wheel drive"),
        _md("a", ["solution"]),
        _code("x = 1", ["solution", "nbval-ignore-output"]),
        _md("between"),
        _md("b", ["solution"]),
        _md("## Exercises"),
        _md("c", ["solution"]),
        _md("d", ["solution:all-answers"]),
    ]
    items = solution_blocks(cells)
    blocks = [x for x in items if isinstance(x, Block)]
    assert [b.key for b in blocks] == ["14.6", "14.6 (2)", "Exercises", "all-answers"]
    assert blocks[0].cells == (("markdown", "a", ()), ("code", "x = 1", ("nbval-ignore-output",)))
    assert blocks[0].code == ("x = 1",)


def test_split_pack_expand_round_trip():
    nb = _nb(
        [
            _md("## 14.1 W"),
            _code("a = 1"),
            _md("l = 1196.5 mm", ["solution"]),
            _code("print(a + 1)", ["solution"]),
            _md("## 14.2 I"),
            _md("I = 28256", ["solution"]),
        ]
    )
    split_solutions(nb)
    kinds = [c.metadata.get("tags", []) for c in nb.cells]
    assert kinds[2] == [PACK_TAG, "remove-cell"]  # after the first code cell
    assert [REVEAL_TAG in t for t in kinds] == [False, False, False, True, False, True]
    text = "".join(c.source for c in nb.cells)
    assert "1196.5" not in text and "28256" not in text and "print(a + 1)" not in text
    assert nb.cells[2].metadata["jupyter"]["source_hidden"]
    first = nb.cells[2].source.splitlines()[0]
    assert first.startswith("#") and "1196" not in first
    nbformat.validate(nb)
    assert [b.key for b in notebook_blocks(nb)] == ["14.1", "14.2"]
    book = expand_solutions(nb)
    assert [c.source for c in book.cells] == [
        "## 14.1 W",
        "a = 1",
        "l = 1196.5 mm",
        "print(a + 1)",
        "## 14.2 I",
        "I = 28256",
    ]
    assert book.cells[3].metadata["tags"] == ["solution", "hide-cell"]
    assert book.cells[2].metadata["tags"] == ["solution"]


def test_expand_works_on_plain_json_and_without_pack():
    import json

    nb = split_solutions(_nb([_code("a = 1"), _md("x", ["solution"])]))
    as_dict = json.loads(json.dumps(nb))
    assert [c["source"] for c in expand_solutions(as_dict)["cells"]] == ["a = 1", "x"]
    plain = _nb([_md("nothing to hide")])
    assert expand_solutions(split_solutions(plain)).cells == plain.cells


def test_pack_unpack_and_bad_text():
    blocks = (Block("14.1", (("markdown", "ü $x$", ()), ("code", "y = 2", ("t",)))),)
    assert unpack(pack(blocks)) == blocks
    with pytest.raises(InputError, match="text"):
        unpack("not base64 at all!")
    with pytest.raises(InputError, match="text"):
        unpack(3)


def test_solutions_run_earlier_blocks_quietly_and_show_one(capsys):
    ns = {}
    s = Solutions(
        [
            Block("14.1", (("code", "a = 2\nprint('first', a)", ()),)),
            Block("14.2", (("markdown", "uses a", ()), ("code", "print('second', a * 3)", ()))),
        ],
        namespace=ns,
    )
    s("14.2")
    out = capsys.readouterr().out
    assert "second 6" in out and "first" not in out and "uses a" in out
    assert ns == {}  # the notebook's names are never written to
    with pytest.raises(InputError, match=r"closest: 14\.1"):
        s("14.11")
    assert s.keys == ("14.1", "14.2")


def test_solutions_see_the_set_up_names_not_a_students_later_ones(capsys):
    ns = {"t": "tractor"}
    s = Solutions([Block("14.1", (("code", "x = 5\nt, later, x * 2", ()),))], namespace=ns)
    ns["t"], ns["later"], ns["x"] = "student's", 2, 0
    s("14.1")
    assert "('tractor', 2, 10)" in capsys.readouterr().out
    assert ns == {"t": "student's", "later": 2, "x": 0}


def test_details_answers_become_solution_blocks():
    cells = build.split_details(
        [
            (
                "markdown",
                "## Exercises\n\n1. Q?\n\n<details><summary>Solutions</summary>\n\n"
                "1. 42 kN\n\n</details>\n\nafter",
                [],
            )
        ]
    )
    assert cells == [
        ("markdown", "## Exercises\n\n1. Q?", []),
        ("markdown", "**Worked solution**\n\n1. 42 kN", ["solution"]),
        ("markdown", "after", []),
    ]


def test_built_homework_sources_hold_no_answer():
    nb = build.notebook(ROOT / "notebooks" / "_src" / "homework.py")
    v = variant(None)
    text = "\n".join(c.source for c in nb.cells if PACK_TAG not in c.metadata.get("tags", []))
    assert leaks(text, v) == []
    keys = [b.key for b in notebook_blocks(nb)]
    for number in (f"14.{i}" for i in range(1, 12)):
        assert number in keys
    assert {"disagreements", "deflection-law", "all-answers", "Exercises"} <= set(keys)
    # the blocks do hold the answers (the leak check above can fail)
    packed = "\n".join(src for b in notebook_blocks(nb) for _, src, _ in b.cells)
    assert "1196.5" in packed or "understeer" in packed


@pytest.fixture(scope="module")
def executed():
    """homework.ipynb executed by a kernel, then every solution asked for, one per cell."""
    from nbclient import NotebookClient

    nb = nbformat.read(HOMEWORK, as_version=4)
    keys = [b.key for b in notebook_blocks(nb)]
    n = len(nb.cells)
    for k in keys:
        nb.cells.append(_code(f"solution({k!r})"))
    NotebookClient(
        nb,
        timeout=600,
        kernel_name="python3",
        resources={"metadata": {"path": str(HOMEWORK.parent)}},
    ).execute()
    return nb, n, keys


def _text(cell):
    parts = []
    for o in cell.get("outputs", []):
        if o.output_type == "stream":
            parts.append(o.text)
        elif o.output_type == "error":
            parts.append(f"ERROR {o.ename}: {o.evalue}")
        else:
            data = o.get("data", {})
            parts.append(data.get("text/markdown") or data.get("text/plain", ""))
    return "\n".join(parts)


def test_run_all_shows_no_answer(executed):
    nb, n, _ = executed
    shown = "\n".join(_text(c) for c in nb.cells[:n] if c.cell_type == "code")
    assert "ERROR" not in shown
    v = variant(None)
    assert give_aways(v)
    assert leaks(shown, v, statements_text(v)) == []


def test_each_solution_runs_and_shows_its_answers(executed):
    nb, n, keys = executed
    v = variant(None)
    for key, cell in zip(keys, nb.cells[n:]):
        text = _text(cell)
        assert "ERROR" not in text, (key, text[-500:])
        assert text.strip(), key
        if key.startswith("14."):
            missing = [a for a in answer_ids(key) if not value_shown(text, v.answers[a])]
            assert missing == [], (key, missing)


# -- the personal notebook (personal_notebook) ---------------------------------------------


def test_personal_notebook_refuses_to_overwrite_and_backs_up_with_force(tmp_path):
    from tractorlib.homework.notebook import personal_notebook

    out = tmp_path / "mine.ipynb"
    assert personal_notebook(3, out, "14.1") == out
    first = out.read_bytes()
    with pytest.raises(InputError, match="does not exist yet"):
        personal_notebook(3, out, "14.2")
    assert out.read_bytes() == first  # untouched
    personal_notebook(4, out, "14.2", force=True)
    assert (tmp_path / "mine.bak.ipynb").read_bytes() == first
    personal_notebook(5, out, "14.3", force=True)
    assert (tmp_path / "mine.bak2.ipynb").exists()
    with pytest.raises(InputError, match="ipynb"):
        personal_notebook(3, tmp_path / "mine.txt")
    with pytest.raises(InputError, match="existing folder"):
        personal_notebook(3, tmp_path / "nope" / "x.ipynb")
    with pytest.raises(InputError, match="seed"):
        personal_notebook("x", tmp_path / "y.ipynb")


SEED = 7


@pytest.fixture(scope="module")
def personal(tmp_path_factory):
    from nbclient import NotebookClient

    from tractorlib.homework.notebook import personal_notebook

    path = personal_notebook(SEED, tmp_path_factory.mktemp("personal") / "me.ipynb")
    nb = nbformat.read(path, as_version=4)
    keys = [b.key for b in notebook_blocks(nb)]
    n = len(nb.cells)
    for k in keys:
        nb.cells.append(_code(f"solution({k!r})"))
    NotebookClient(
        nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}}
    ).execute()
    return nb, n, keys


def test_personal_notebook_sources_and_run_all_show_no_answer(personal):
    nb, n, keys = personal
    v = variant(SEED)
    assert keys == [f"14.{i}" for i in range(1, 12)] + ["answer-key"]
    sources = "\n".join(
        c.source for c in nb.cells[:n] if PACK_TAG not in c.metadata.get("tags", [])
    )
    allowed = statements_text(v)
    assert leaks(sources, v, allowed) == []
    shown = "\n".join(_text(c) for c in nb.cells[:n] if c.cell_type == "code")
    assert "ERROR" not in shown
    assert leaks(shown, v, allowed) == []


def test_personal_notebook_solutions_show_the_variants_answers(personal):
    nb, n, keys = personal
    v = variant(SEED)
    for key, cell in zip(keys, nb.cells[n:]):
        text = _text(cell)
        assert "ERROR" not in text, (key, text[-500:])
        ids = answer_ids(key) if key.startswith("14.") else list(v.answers)
        missing = [a for a in ids if not value_shown(text, v.answers[a])]
        assert missing == [], (key, missing)


# -- by-hand cells ------------------------------------------------------


BY_HAND = {
    "14.4": ["14.4a.Ps_cos_alpha"],
    "14.6": [
        "14.6a.Rf",
        "14.6a.Rr",
        "14.6a.TFf",
        "14.6a.TFr",
        "14.6a.Fr",
        "14.6a.sr",
        "14.6a.speed",
    ],
    "14.9": ["14.9a.Kf", "14.9a.Kr", "14.9a.f1", "14.9a.f2"],
}


def test_by_hand_cells_use_plain_arithmetic_and_match_the_key(capsys):
    """The "by hand" cells of 14.4a, 14.6a, 14.9a run in plain Python (no tractorlib, no
    numpy: only ``math``) and print every answer of their part to the printed rounding."""
    blocks = {b.key: b for b in notebook_blocks(nbformat.read(HOMEWORK, as_version=4))}
    ns = {}
    v = variant(None)
    for key, ids in BY_HAND.items():
        cells = [src for src in blocks[key].code if "by hand:" in src]
        assert cells, key
        for src in cells:
            assert "tractorlib" not in src and "numpy" not in src and "np." not in src
            exec(compile(src, f"<by hand {key}>", "exec"), ns)
        text = capsys.readouterr().out
        assert "by hand" in text
        missing = [a for a in ids if not value_shown(text, v.answers[a], rel=0.0)]
        assert missing == [], (key, missing, text)


def test_book_gets_every_solution_back_closed():
    """book_ext.preprocess_notebook (the book's source-read hook) unpacks the solutions:
    no reveal or pack cell is left, markdown solutions are closed <details>, code cells of
    a solution are tagged hide-cell (myst-nb shows them collapsed, executed)."""
    import json

    sys.path.insert(0, str(ROOT / "book"))
    import book_ext

    raw = json.loads(HOMEWORK.read_text())
    blocks = notebook_blocks(nbformat.reads(json.dumps(raw), as_version=4))
    nb, problems = book_ext.preprocess_notebook(raw, HOMEWORK.name)
    assert problems == []
    cells = nb["cells"]
    tags = [c.get("metadata", {}).get("tags", []) for c in cells]
    assert not any(REVEAL_TAG in t or PACK_TAG in t for t in tags)
    sol = [c for c, t in zip(cells, tags) if "solution" in t]
    assert len(sol) == sum(len(b.cells) for b in blocks)
    for c in sol:
        src = "".join(c["source"]) if isinstance(c["source"], list) else c["source"]
        if c["cell_type"] == "markdown":
            assert src.startswith('<details class="tl-solution">')
        else:
            assert "hide-cell" in c["metadata"]["tags"]
    code = [
        "".join(c["source"]) if isinstance(c["source"], list) else c["source"]
        for c in sol
        if c["cell_type"] == "code"
    ]
    assert code == [src for b in blocks for src in b.code]


def test_reveal_cell_is_valid_python_for_any_heading():
    """A block named after a heading with quotes or an apostrophe still gives a reveal
    cell that parses and names the block exactly (14-04: "the front tyres' ruts")."""
    import ast

    from tractorlib.homework.reveal import _reveal_source

    for key in ["14.6", "the front tyres' ruts", 'say "hi"', "back\\slash", "Zoë"]:
        call = ast.parse(_reveal_source(key)).body[0].value
        assert call.func.id == "reveal" and call.args[0].value == key
