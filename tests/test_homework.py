"""Every printed homework answer is a test: computed vs printed, within the printed rounding."""

import json
import subprocess
import sys

import pytest

from tractorlib.homework import answers_by_id, solve_all

ANSWERS = solve_all()


@pytest.mark.parametrize("answer", ANSWERS, ids=[a.id for a in ANSWERS])
def test_printed_answer_reproduced(answer):
    if answer.rel_tol is not None:
        # only where the book disagrees with its own data, and then within 0.05 % with a reason
        assert answer.rel_tol <= 5e-4 and answer.note, answer.id
    assert answer.within, (
        f"{answer.id}: book {answer.printed} {answer.unit}, "
        f"computed {answer.computed} (tol {answer.as_dict()['tolerance']})"
    )


def test_answer_ids_unique():
    ids = [a.id for a in ANSWERS]
    assert len(ids) == len(set(ids))


def test_tolerance_is_half_last_digit():
    from tractorlib.homework import Answer

    assert Answer("x", "1196.5", 1196.54).within
    assert not Answer("x", "1196.5", 1196.56).within
    assert Answer("x", "28256", 28256.49).within
    assert not Answer("x", "0.293", 0.2936).within


def test_cli_json_matches_library():
    out = subprocess.run(
        [sys.executable, "-m", "tractorlib", "homework", "--json"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    rows = {r["id"]: r for r in json.loads(out)}
    lib = answers_by_id()
    assert rows.keys() == lib.keys()
    for key, row in rows.items():
        assert row["within"] is True, key
        assert set(row) >= {"id", "printed", "computed", "unit", "rel_diff"}


def test_cli_table_runs():
    res = subprocess.run(
        [sys.executable, "-m", "tractorlib", "homework"], capture_output=True, text=True
    )
    assert res.returncode == 0, res.stdout + res.stderr
    assert "14.1a.l" in res.stdout
