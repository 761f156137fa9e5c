"""At the seam of assign and the problem sets: ``assign --problems`` hands out self-contained notebooks.

For each assigned subset, every student's notebook (as ``assign`` wrote it to disk) must
print every given number of :func:`~tractorlib.homework.problem_set` for that student's
variant, and the solver of ``test_homework_problem_sets`` -- reading only those numbers,
with any other input replaced by a 3 %-wrong placeholder -- must reproduce the student's
row of ``answer_key.csv``. A subset that cannot be made self-contained is refused before
anything is written, naming the problem and the input.
"""

import csv
import json
import re
import subprocess
import sys

import nbformat
import pytest
from test_homework_problem_sets import SEEDS as PS_SEEDS
from test_homework_problem_sets import SETS as PS_SETS
from test_homework_problem_sets import _agrees, solve_from_given

from tractorlib.errors import InputError
from tractorlib.homework import problem_set
from tractorlib.homework.classroom import assign
from tractorlib.homework.notebook import personal_notebook, student_notebook

ROSTER = "student\nalice\nbob\nZoë Ng\n"
#: the issue's set, and two others: one without 14.1 (carried W, l, h, I_yyt, wheels), one
#: that starts at 14.1 (the student's own answers), one single late problem
SETS = ["14.4-14.7", "14.8-14.11", "14.2-14.3", "14.10"]

_WORDS = "two three four five six seven eight nine".split()
_ORDINALS = "first second third fourth fifth sixth seventh eighth ninth tenth".split()


def _printed(name, x, text):
    """Is the given number ``x`` (of input ``name``) printed in ``text``?"""
    if isinstance(x, int):
        word = _ORDINALS[x - 1] if name.startswith("gear_") else _WORDS[x - 2]
        return word in text
    shown = {format(x, "g"), f"{x:.4f}", f"{x:.3f}", f"{x:.2f}", f"{x:.1f}", f"{x:.0f}"}
    return any(re.search(rf"(?<![\d.]){re.escape(s)}(?![\d])", text) for s in shown)


def _markdown(nb):
    return "\n\n".join(c.source for c in nb.cells if c.cell_type == "markdown")


def _given_in_text(ps, text):
    """The given data the text prints (name -> value); the names it does not print."""
    found, lost = {}, []
    for name, g in ps.given.items():
        vals = g.value if isinstance(g.value, tuple) else (g.value,)
        if all(_printed(name, x, text) for x in vals):
            found[name] = g.value
        else:
            lost.append(name)
    return found, lost


@pytest.mark.parametrize("problems", SETS)
def test_assigned_notebooks_carry_every_input(problems, tmp_path):
    (tmp_path / "roster.csv").write_text(ROSTER, encoding="utf-8")
    out = tmp_path / "hw"
    assign(tmp_path / "roster.csv", out, problems, "seams")
    meta = json.loads((out / "assignment.json").read_text(encoding="utf-8"))
    with open(out / "answer_key.csv", encoding="utf-8") as fh:
        key = {(r["student"], r["answer_id"]): r["value"] for r in csv.DictReader(fh)}
    assert len(meta["students"]) == 3
    for student, info in meta["students"].items():
        nb = nbformat.read(out / info["notebook"], as_version=4)
        text = _markdown(nb)
        ps = problem_set(problems, info["seed"])
        found, lost = _given_in_text(ps, text)
        assert not lost, f"{student} ({problems}): the notebook does not print {lost}"
        got = solve_from_given(found)
        bad = []
        for aid in ps.answer_ids:
            k = key[(student, aid)]
            k = {"True": True, "False": False}.get(k, k)
            k = k if isinstance(k, bool) or not re.fullmatch(r"[-+0-9.e]+", k) else float(k)
            if aid not in got or not _agrees(got[aid], k):
                bad.append((aid, got.get(aid), k))
        assert not bad, f"{student} ({problems}): not reproduced from the notebook: {bad}"


def test_a_late_problem_alone_states_the_earlier_results():
    """Without 14.1-14.3 the weight, CG, inertia and rear wheels are given as data."""
    nb = student_notebook("alice", "seams", "14.8")
    text = _markdown(nb)
    assert "Given from Probs. 14.1, 14.2, 14.3 (not in this set)" in text
    assert "statement-carried" in [c["id"] for c in nb.cells]
    # with 14.1 in the set the student's own answer is used: nothing carried
    chain = student_notebook("alice", "seams", "14.1-14.4")
    assert "not in this set" not in _markdown(chain)


def test_the_personal_notebook_of_a_subset_is_self_contained(tmp_path):
    path = personal_notebook(5, tmp_path / "me.ipynb", "14.6")
    nb = nbformat.read(path, as_version=4)
    text = _markdown(nb)
    found, lost = _given_in_text(problem_set("14.6", 5), text)
    assert not lost
    assert text.startswith("# Homework 14.6, variant 5")


def test_a_subset_that_is_not_self_contained_is_refused(tmp_path, monkeypatch):
    import tractorlib.homework.problem_sets as ps_mod

    real = ps_mod._carried_values

    def without_weight(v):
        out = dict(real(v))
        del out["weight_kN"]
        return out

    monkeypatch.setattr(ps_mod, "_carried_values", without_weight)
    (tmp_path / "roster.csv").write_text(ROSTER, encoding="utf-8")
    with pytest.raises(InputError, match="14.10 needs weight_kN"):
        assign(tmp_path / "roster.csv", tmp_path / "hw", "14.10", "seams")
    assert not (tmp_path / "hw").exists()  # refused before anything was written
    assign(tmp_path / "roster.csv", tmp_path / "ok", "14.1,14.10", "seams")  # own W


def test_cli_assign_subset(tmp_path):
    (tmp_path / "roster.csv").write_text(ROSTER, encoding="utf-8")
    out = tmp_path / "hw"
    cmd = [sys.executable, "-m", "tractorlib", "assign", "--roster", "roster.csv"]
    r = subprocess.run(
        cmd + ["--out", str(out), "--problems", "14.4-14.7"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stderr
    nb = nbformat.read(out / "students" / "alice.ipynb", as_version=4)
    meta = json.loads((out / "assignment.json").read_text(encoding="utf-8"))
    found, lost = _given_in_text(
        problem_set("14.4-14.7", meta["students"]["alice"]["seed"]), _markdown(nb)
    )
    assert not lost and "cg_height_mm" in found


@pytest.mark.parametrize("problems", PS_SETS)
def test_every_set_prints_every_given_number(problems):
    """The text, not only the data: over 20 variants each given number of every single
    problem (and three random ranges) is printed in the set's own statements (14.5-14.7
    alone once lacked the hitch of 14.4)."""
    for seed in PS_SEEDS:
        ps = problem_set(problems, seed)
        found, lost = _given_in_text(ps, ps.text)
        assert not lost, (problems, seed, lost)
