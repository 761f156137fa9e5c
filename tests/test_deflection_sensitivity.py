"""How far the answers of problems 14.4-14.7 move with the handbook-only deflection law.

The tyre load--deflection relation of Problem 13.3 is not in our source; the data file
carries per-tyre constants fitted to the printed answers (TIRE_DEFLECTION.md). This test
re-solves the same problems with the rated-point law built from handbook data alone
(``load_tractor(deflection="handbook")``) and records the shift of every answer. The
table is printed (``pytest -s``) and attached to the test report as a property.
"""

import re

import pytest

from tractorlib import load_tractor
from tractorlib.homework import answers_by_id

PROBLEMS = ("14.4", "14.5", "14.6", "14.7")


def _problem(answer_id):
    """'14.6a.Rf' -> '14.6'."""
    return re.match(r"^(\d+\.\d+)", answer_id).group(1)


def _statics(answers):
    return {k: a for k, a in answers.items() if _problem(k) in PROBLEMS}


@pytest.fixture(scope="module")
def moves():
    fitted = _statics(answers_by_id())
    handbook = _statics(answers_by_id(load_tractor(deflection="handbook")))
    assert fitted.keys() == handbook.keys() and len(fitted) >= 30
    table = {}
    for key, a in fitted.items():
        b = handbook[key]
        if a.is_numeric:
            table[key] = (
                float(a.computed),
                float(b.computed),
                (float(b.computed) - float(a.computed)) / abs(float(a.computed)),
            )
        else:
            table[key] = (a.computed, b.computed, None)
    return table


def test_record_table(moves, record_property):
    lines = [f"{'answer':34s} {'fitted':>12s} {'handbook':>12s} {'move':>9s}"]
    for key, (a, b, rel) in moves.items():
        if rel is None:
            lines.append(f"{key:34s} {str(a):>12s} {str(b):>12s}")
        else:
            lines.append(f"{key:34s} {a:12.5g} {b:12.5g} {rel:+9.2%}")
    text = "\n".join(lines)
    print("\n" + text)
    record_property("deflection_sensitivity", text)
    assert len(lines) == len(moves) + 1


def test_closed_forms_do_not_depend_on_deflection(moves):
    for key in ("14.4a.Ps_cos_alpha", "14.5a.Ps_cos_alpha"):
        assert moves[key][2] == 0.0


def test_verdicts_unchanged(moves):
    for key in (
        "14.4b.traction_sufficient",
        "14.5b.traction_sufficient",
        "14.5c.torque_sufficient",
    ):
        a, b, _ = moves[key]
        assert a == b


def test_moves_are_bounded(moves):
    rel = {k: abs(r) for k, (_, _, r) in moves.items() if r is not None}
    assert max(rel.values()) < 0.02, max(rel, key=rel.get)
    # the towed front tyre's motion resistance is the most deflection-sensitive answer:
    # about 1 % (TIRE_DEFLECTION.md)
    assert 0.005 < rel["14.6a.TFf"] < 0.02
    assert 0.005 < rel["14.7.TFf"] < 0.02
    assert rel["14.6a.TFf"] == max(
        rel["14.6a.TFf"], rel["14.6a.TFr"], rel["14.6a.Fr"], rel["14.6a.Rf"]
    )
    # forces and speeds move far less than the resistance itself
    for key in ("14.6a.Rf", "14.6a.speed", "14.7.Rf", "14.7.speed", "14.5d.speed"):
        assert rel[key] < 2e-3, key
