"""At the seam of check and grade: the student's ``check()`` and the grader's
``grade_value`` give the same verdict on every answer.

The value goes the way it goes in a graded notebook: the student's session records it
(JSON line in the file of ``RECORD_ENV``), the grader reads that line back and marks it
against the student's row of ``answer_key.csv`` (``repr(float)`` or True/False/a word).
Values: the key itself, just inside and just outside the tolerance on both sides, 10 %
off, every wrong value of the slip table (:func:`~tractorlib.homework.mistakes.mistaken_answers`),
and for verdicts every spelling ``check`` takes (bool, numpy bool, "yes"/"No", a word in
another case) and some it refuses.
"""

import json

import numpy as np
import pytest

from tractorlib.homework import variant
from tractorlib.homework.checking import RECORD_ENV, check, session, tolerance
from tractorlib.homework.classroom import grade_value
from tractorlib.homework.mistakes import mistaken_answers

#: the book's data and seeds as assign makes them (12 hex digits), and small ones
SEEDS = [None, 3, 17, 0x5EED5EED5EED, 0xA11CE0000001]


def _key(a):
    """The key's text as assign writes it into answer_key.csv."""
    c = a.computed
    return str(c) if isinstance(c, (bool, str)) else repr(float(c))


def _recorded(seed, aid, value, tmp_path, monkeypatch):
    """What the grader reads back after a session of variant ``seed`` checked ``value``."""
    rec = tmp_path / "record.jsonl"
    rec.unlink(missing_ok=True)
    monkeypatch.setenv(RECORD_ENV, str(rec))
    session(seed=seed).check(aid, value)
    lines = rec.read_text(encoding="utf-8").splitlines() if rec.exists() else []
    return json.loads(lines[-1])["value"] if lines else None


def _numeric_values(v, a):
    x = float(a.computed)
    tol = tolerance(a, x)
    out = [x, x + 0.98 * tol, x - 0.98 * tol, x + 1.05 * tol, x - 1.05 * tol, 1.1 * x, 0.9 * x]
    out += [w for w, _ in mistaken_answers(v).get(a.id, ())]
    out += [np.float64(x), np.array(x), int(round(x)), str(x), True]
    return out


def _verdict_values(a):
    c = a.computed
    if isinstance(c, bool):
        return [True, False, np.True_, np.False_, "yes", "No", " TRUE ", "false", 1, 0, "maybe"]
    return [c, c.upper(), f"  {c.title()} ", "oversteer", "neutral", True, 1.0]


@pytest.mark.parametrize("seed", SEEDS, ids=repr)
def test_check_and_grade_agree_on_every_answer(seed, tmp_path, monkeypatch):
    v = variant(seed)
    bad, n = [], 0
    for aid, a in v.answers.items():
        values = (
            _verdict_values(a) if isinstance(a.computed, (bool, str)) else _numeric_values(v, a)
        )
        for value in values:
            mine = check(aid, value, variant=seed).correct
            stored = _recorded(seed, aid, value, tmp_path, monkeypatch)
            graded = grade_value(aid, stored, _key(a)) if stored is not None else False
            n += 1
            if bool(mine) is not graded:
                bad.append((aid, repr(value), stored, mine, graded))
    assert n > 500
    assert not bad, f"{len(bad)} of {n} disagree, e.g. {bad[:6]}"


def test_the_slip_table_is_exercised_and_marked_wrong_by_both():
    """The test's own control: the slip values are really there and really wrong."""
    v = variant(17)
    wrong = [
        (aid, w)
        for aid, slips in mistaken_answers(v).items()
        for w, _ in slips
        if not check(aid, w, variant=17).correct
    ]
    assert len(wrong) > 50
    for aid, w in wrong:
        assert grade_value(aid, w, _key(v.answers[aid])) is False, (aid, w)


def test_a_numpy_verdict_is_recorded_as_a_bool(tmp_path, monkeypatch):
    """``rate <= 1.2`` is a numpy bool: check marks it, and the grader must read it so."""
    a = variant(17).answers["14.8.in_danger"]
    stored = _recorded(17, a.id, np.bool_(a.computed), tmp_path, monkeypatch)
    assert stored is a.computed
    assert grade_value(a.id, stored, _key(a)) is True
