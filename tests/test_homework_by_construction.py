"""The answers that match the book by construction are marked as such, and only they.

The tyre deflection law's two constants per tyre were fitted to the printed 14.6(a) TF_f,
TF_r and 14.9(a) K_f, K_r (``tractorlib/data/TIRE_DEFLECTION.md``); the rest of 14.9 follows
from those spring rates. Agreement there checks nothing, so the table must not call it
"ok"; 14.5(b), 14.6(b) and 14.7 stay the independent checks of that calibration. Also
here: ``assign``'s refusal speaks Python from Python and the CLI's words from the CLI.
"""

import json
import re

import pytest

import tractorlib.__main__ as cli
from tractorlib.errors import InputError
from tractorlib.homework import Answer, answers_by_id

#: written out by hand from TIRE_DEFLECTION.md, not read from the library
FITTED = {
    "14.6a.TFf",
    "14.6a.TFr",
    "14.9a.Kf",
    "14.9a.Kr",
    "14.9a.f1",
    "14.9a.f2",
    "14.9b.front_f1",
    "14.9b.front_f2",
    "14.9b.rear_f1",
    "14.9b.rear_f2",
}

ANSWERS = answers_by_id()


def test_the_fitted_ids_exist():
    assert FITTED <= set(ANSWERS)


@pytest.mark.parametrize("aid", sorted(ANSWERS))
def test_marked_exactly_where_fitted(aid):
    a = ANSWERS[aid]
    assert a.by_construction is (aid in FITTED), aid
    assert a.status == ("fitted" if aid in FITTED else "ok"), aid
    # the note says why, in words, where it is fitted; nowhere else claims it
    assert ("by construction" in a.note) is (aid in FITTED), (aid, a.note)


def test_independent_checks_of_the_calibration_stay_ok():
    for aid in ("14.5b.slip", "14.6b.speed", "14.6a.sr", "14.7.TFr", "14.7.sr", "14.7.speed"):
        assert ANSWERS[aid].status == "ok", aid


def test_status_no_outside_tolerance_even_when_fitted():
    assert Answer("x", "353", 360.0, by_construction=True).status == "NO"
    assert Answer("x", "353", 353.2, by_construction=True).status == "fitted"
    assert Answer("x", "353", 353.2).status == "ok"


def test_cli_table_marks_them(capsys):
    assert cli.main(["homework"]) == 0
    out = capsys.readouterr().out
    lines = out.splitlines()
    assert lines[0].split()[-1] == "status"
    status = {}
    for line in lines[1:]:
        cells = line.split()
        if cells and cells[0] in ANSWERS:
            status[cells[0]] = cells[-1]
    assert status.keys() == ANSWERS.keys()
    assert {k for k, s in status.items() if s == "fitted"} == FITTED
    assert {s for k, s in status.items() if k not in FITTED} == {"ok"}
    foot = " ".join(out.split())
    assert f"fitted: {len(FITTED)} of them match by construction" in foot
    assert "14.5(b), 14.6(b) and 14.7 are the independent checks" in foot


def test_cli_json_marks_them(capsys):
    assert cli.main(["homework", "--json"]) == 0
    rows = {r["id"]: r for r in json.loads(capsys.readouterr().out)}
    assert {k for k, r in rows.items() if r["by_construction"]} == FITTED
    assert {k for k, r in rows.items() if r["status"] == "fitted"} == FITTED


# ---- assign's refusal: Python words from Python, CLI words from the CLI --------------------


@pytest.fixture
def held_folder(tmp_path):
    roster = tmp_path / "roster.csv"
    roster.write_text("student\nalice\n", encoding="utf-8")
    out = tmp_path / "hw"
    (out / "students").mkdir(parents=True)
    (out / "students" / "alice.ipynb").write_text("{}", encoding="utf-8")
    return roster, out


def test_assign_refusal_speaks_python(held_folder):
    from tractorlib.homework.classroom import assign

    roster, out = held_folder
    with pytest.raises(InputError) as err:
        assign(roster, out, "14.10", "hw")
    msg = str(err.value)
    assert msg.startswith("out = ") and "students/alice.ipynb" in msg
    assert "force=True" in msg and "--force" not in msg and "--out" not in msg


def test_assign_refusal_speaks_cli(held_folder, capsys):
    roster, out = held_folder
    code = cli.main(["assign", "--roster", str(roster), "--out", str(out), "--problems", "14.10"])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith("error: --out = ") and "students/alice.ipynb" in err
    assert re.search(r"\badd --force\b", err) and "force=True" not in err
    assert not (out / "assignment.json").exists()  # refused before writing anything
