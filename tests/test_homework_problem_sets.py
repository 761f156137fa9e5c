"""Every problem set is self-contained.

The solver here reads ONLY the structured given data of the assigned set
(``ProblemSet.values()``, the numbers the statements print): it rebuilds a tractor from
them with the library's components and re-runs the library's solvers. Whatever a set does
not give is filled with a deliberately wrong placeholder (the book's value x 0.97), so an
answer that depends on a number the statements leave out misses the key and fails.
"""

import math
import random
import re

import pytest

from tractorlib import measurement
from tractorlib.components import Axle, Drivetrain, EngineCurve, Hitch, Tire
from tractorlib.errors import InputError
from tractorlib.homework import problem_set, variant
from tractorlib.homework.core import PROBLEM_NUMBERS
from tractorlib.homework.inputs import BOOK, HomeworkInputs
from tractorlib.homework.problem_sets import missing_inputs, parse_problem_numbers
from tractorlib.homework.solve import solve_each
from tractorlib.traction import PowerLawDeflection
from tractorlib.tractor import Tractor
from tractorlib.units import kN, kPa, mm, rpm

SEEDS = [None] + list(range(1, 20))
_rng = random.Random(19)


def _ranges(k):
    out = []
    while len(out) < k:
        lo, hi = sorted(_rng.sample(range(1, 12), 2))
        r = f"14.{lo}-14.{hi}"
        if r not in out:
            out.append(r)
    return out


SETS = list(PROBLEM_NUMBERS) + _ranges(3)
WRONG = 0.97  # the placeholder factor: a number the set does not give is 3 % off

# the book's fixed data, only as placeholders (each x WRONG) for what a set leaves out
_BOOK_FIXED = {
    **problem_set(None, None).values(),
    "weight_kN": 99.9035,
    "cg_ahead_mm": 1196.5,
    "cg_height_mm": 191.3,
    "pitch_inertia_kg_m2": 28256.0,
}


def _get(given, name):
    if name in given:
        return given[name]
    x = _BOOK_FIXED.get(name, getattr(BOOK, name, None))
    if isinstance(x, tuple):
        return tuple(v * WRONG for v in x)
    if isinstance(x, int):
        return x  # counts and gears: a wrong one would usually just fail to solve
    return x * WRONG


def _tyre(given, axle, cornering):
    g = lambda n: _get(given, f"{axle}_{n}")  # noqa: E731
    law = PowerLawDeflection(
        g("deflection_ref_mm") * mm, g("deflection_ref_load_kN") * kN, g("deflection_exponent")
    )
    return Tire(
        name=axle,
        construction="radial",
        section_width=g("section_width_mm") * mm,
        overall_diameter=g("overall_diameter_mm") * mm,
        rim_diameter=g("rim_diameter_mm") * mm,
        static_loaded_radius=g("static_radius_mm") * mm,
        rolling_circumference=g("rolling_circumference_mm") * mm,
        rated_load=30 * kN,  # no problem uses the rating: a made-up one changes no answer
        inflation_pressure=138 * kPa,
        deflection_law=law,
        cornering_stiffness=cornering * kN,
    )


def solve_from_given(given):
    """id -> value, computed from the given data alone."""
    g = lambda n: _get(given, n)  # noqa: E731
    grav = g("g_mm_s2") * mm
    big_l = g("wheelbase_mm") * mm
    front = _tyre(given, "front", g("cornering_front_kN_per_rad"))
    rear = _tyre(given, "rear", g("cornering_rear_kN_per_rad"))
    own = {}
    if "level_front_kN" in given:  # 14.1 in the set: the CG from its weighings
        rf, rr = given["level_front_kN"] * kN, given["level_rear_kN"] * kN
        weight = rf + rr
        l = measurement.cg_from_level_weighing(rf, rr, big_l)
        h = measurement.cg_height_from_raised_weighing(
            l,
            weight,
            weight - given["raised_rear_kN"] * kN,
            big_l,
            front.static_loaded_radius,
            rear.static_loaded_radius,
            given["raised_height_mm"] * mm,
        )
        own.update({"14.1a.l": l / mm, "14.1b.h": h / mm})
    else:
        weight, l, h = g("weight_kN") * kN, g("cg_ahead_mm") * mm, g("cg_height_mm") * mm
    mass = weight / grav
    if "period_s" in given:  # 14.2 in the set: the inertia from its pendulum
        ro = given["pivot_above_axle_mm"] * mm - h
        iyy = measurement.pendulum_inertia(given["period_s"], mass, ro, grav)
        own["14.2.Iyyt"] = iyy
    else:
        iyy = g("pitch_inertia_kg_m2")
    n_f, n_r = int(g("front_tyres")), int(g("rear_tyres"))
    engine = EngineCurve(
        tuple(s * rpm for s in g("engine_speeds_rpm")),
        tuple(g("engine_torques_Nm")),
        lowest_speed=g("engine_lowest_rpm") * rpm,
    )
    drive = Drivetrain(
        engine, tuple(g("gear_ratios")), g("driveline_efficiency"), g("front_to_rear_ratio")
    )
    behind, below = g("hitch_behind_mm") * mm, g("hitch_below_mm") * mm
    std, raised = Hitch(behind, below), Hitch(behind, below - g("hitch_raise_mm") * mm)
    t = Tractor(
        name="rebuilt from the statements",
        wheelbase=big_l,
        front=Axle(front, n_f, False),
        rear=Axle(rear, n_r, True),
        mass=mass,
        cg_ahead=l,
        cg_height=h,
        pitch_inertia=iyy,
        rear_wheel_mass=n_r * g("wheel_weight_kN") * kN / grav,
        rear_wheel_inertia=n_r * g("wheel_inertia_kg_m2"),
        hitch=std,
        drivetrain=drive,
        gravity=grav,
        front_tread=g("front_tread_m"),
        rear_tread=g("rear_tread_m"),
        hitches=(("standard", std), ("raised", raised)),
    )
    names = HomeworkInputs.__dataclass_fields__
    inp = HomeworkInputs(**{n: g(n) for n in names})
    out = solve_each(t, inp)
    out.update(own)  # 14.1-14.2 from the set's own data (their solvers re-read the weighings)
    return out


def _agrees(got, key):
    if isinstance(key, (bool, str)):
        return got == key
    return math.isclose(float(got), float(key), rel_tol=2e-3, abs_tol=1e-6)


@pytest.mark.parametrize("problems", SETS)
def test_a_set_is_solved_from_its_statements_alone(problems):
    bad = []
    for seed in SEEDS:
        v = variant(seed)
        ps = problem_set(problems, seed)
        given = ps.values()
        got = solve_from_given(given)
        for aid in ps.answer_ids:
            key = v.answers[aid].computed
            if aid not in got or not _agrees(got[aid], key):
                bad.append((seed, aid, got.get(aid), key))
    assert not bad, f"{problems}: {len(bad)} answers not reproduced, e.g. {bad[:5]}"


def test_the_placeholder_really_breaks_an_answer():
    """The test's own control: leave one needed number out and the answer is missed."""
    ps = problem_set("14.10", 3)
    given = dict(ps.values())
    del given["cornering_front_kN_per_rad"]
    got = solve_from_given(given)
    assert not _agrees(got["14.10a.Kus"], variant(3).answers["14.10a.Kus"].computed)


@pytest.mark.parametrize("seed", [None, 4])
def test_every_given_number_is_printed_in_the_text(seed):
    ps = problem_set(None, seed)
    text = ps.text
    words = "two three four five six seven eight nine".split()
    ordinals = "first second third fourth fifth sixth seventh eighth ninth tenth".split()
    for name, g in ps.given.items():
        vals = g.value if isinstance(g.value, tuple) else (g.value,)
        for x in vals:
            if isinstance(x, int):
                word = ordinals[x - 1] if name.startswith("gear_") else words[x - 2]
                assert word in text, (name, x)
                continue
            shown = {format(x, "g"), f"{x:.4f}", f"{x:.3f}", f"{x:.2f}", f"{x:.1f}", f"{x:.0f}"}
            assert any(re.search(rf"(?<![\d.]){re.escape(s)}(?![\d])", text) for s in shown), (
                name,
                x,
            )


def test_carried_data_only_when_the_source_is_not_assigned():
    alone = problem_set("14.4", 5)
    assert {"weight_kN", "cg_ahead_mm", "cg_height_mm"} <= set(alone.given)
    assert "Given from Prob. 14.1 (not in this set)" in alone.text
    chain = problem_set("14.1-14.4", 5)
    assert "cg_height_mm" not in chain.given and "level_front_kN" in chain.given
    assert "not in this set" not in chain.text
    # 14.2 without 14.1: h is given, and 14.3 then uses the student's own I_yyt
    two = problem_set("14.2-14.3", 5)
    assert "cg_height_mm" in two.given and "pitch_inertia_kg_m2" not in two.given


def test_statements_have_no_internal_names_and_no_answers():
    for seed in (None, 5):
        ps = problem_set(None, seed)
        assert not re.search(r"gear_14_|slope_14_|pitch_rate_14|_kN\b|_mm\b|_deg\b", ps.text)
        v = variant(seed)
        for aid in ("14.1a.l", "14.6a.Rf", "14.9a.f1", "14.10a.Kus"):
            x = v.answers[aid].computed
            shown = re.escape(f"{x:.4g}")
            assert not re.search(rf"(?<![\d.]){shown}(?!\d)", ps.text), (aid, shown)


def test_data_sheet_states_the_relations_by_hand():
    text = problem_set("14.6", None).text
    for needed in (
        "B_n = (CI b d / W) (1 + 5 delta/h) / (1 + 3 b/d)",
        "delta = delta_ref (W / W_ref)^k",
        "8.84",
        "0.73352",
        "6.7947",
        "0.74966",
        "section height h = (d - rim)/2 = 327.5 / 397.6 mm",
        "rolling radius r = circumference / 2 pi",
        "0.9/B_n + 0.0325 + 0.5 s / sqrt(B_n)",
    ):
        assert needed in text, needed
    assert "Static loaded radius" in problem_set("14.1").text
    assert "cone index" in problem_set("14.4").assumptions[0]


def test_missing_input_is_refused_with_its_problem():
    assert missing_inputs(["14.10"], {"g_mm_s2": 9806.0})[0] == ("14.10", "wheelbase_mm")
    full = problem_set("14.10").values()
    assert missing_inputs(["14.10"], full) == []
    del full["weight_kN"]
    assert missing_inputs(["14.10"], full) == [("14.10", "weight_kN")]
    # with 14.1 in the set the weight is the student's own answer
    assert ("14.10", "weight_kN") not in missing_inputs(["14.1", "14.10"], full)


@pytest.mark.parametrize(
    "bad", ["14.12", "14.7-14.4", "", "14.4-", "4-7", 14.6, ["14.6", 7], None and 1], ids=repr
)
def test_bad_problem_specs_are_named(bad):
    if bad is None:
        return  # None means all problems (covered below)
    with pytest.raises(InputError, match="problems = "):
        problem_set(bad)


def test_parse_problem_numbers():
    assert parse_problem_numbers(None) == PROBLEM_NUMBERS
    assert parse_problem_numbers(["14.6", "14.1", "14.6"]) == ("14.1", "14.6")
    assert parse_problem_numbers("14.9-14.11") == ("14.9", "14.10", "14.11")


def test_problem_set_is_read_only():
    ps = problem_set("14.6", 2)
    with pytest.raises(TypeError):
        ps.given["pull_kN"] = None
    with pytest.raises(AttributeError):
        ps.numbers = ()


def test_a_set_that_cannot_be_self_contained_is_refused(monkeypatch):
    import tractorlib.homework.problem_sets as ps_mod

    real = ps_mod._carried_values

    def without_weight(v):
        out = dict(real(v))
        del out["weight_kN"]
        return out

    monkeypatch.setattr(ps_mod, "_carried_values", without_weight)
    with pytest.raises(InputError, match="missing: 14.10 needs weight_kN"):
        problem_set("14.10", 3)
    assert "weight_kN" not in problem_set("14.1,14.10", 3).given  # the student's own W
