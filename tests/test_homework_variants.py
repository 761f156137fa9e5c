"""Variants of the homework: 300 seeds solvable, deterministic, reproduced by the library."""

import json
import math
import subprocess
import sys

import pytest

from tractorlib import handling, load_tractor, measurement, stability, statics
from tractorlib.homework import answers_by_id, statement, variant
from tractorlib.homework.inputs import BOOK
from tractorlib.homework.statements import FORMATS, STATEMENTS, statements
from tractorlib.homework.variants import _variant as cached_variant  # the lru-cached solver
from tractorlib.tractor import Hitch
from tractorlib.units import deg, kN, mm

SEEDS = range(300)
BOOK_IDS = list(answers_by_id())


@pytest.fixture(scope="module")
def variants():
    return [variant(s) for s in SEEDS]


def test_book_variant_is_todays_answers():
    v = variant(None)
    assert v.inputs == BOOK
    assert {k: a.computed for k, a in v.answers.items()} == {
        k: a.computed for k, a in answers_by_id().items()
    }


@pytest.mark.slow
def test_every_answer_finite_and_every_verdict_boolean(variants):
    for v in variants:
        assert list(v.answers) == BOOK_IDS, v.seed
        for aid, a in v.answers.items():
            book = variant(None).answers[aid]
            if isinstance(book.computed, bool):
                assert isinstance(a.computed, bool), (v.seed, aid)
            elif isinstance(book.computed, str):
                assert a.computed in ("understeer", "oversteer"), (v.seed, aid)
            else:
                assert math.isfinite(float(a.computed)), (v.seed, aid)


@pytest.mark.slow
def test_variants_differ_and_are_deterministic(variants):
    assert len({v.inputs for v in variants}) == len(variants)
    for s in (0, 17, 299):
        fresh = cached_variant.__wrapped__(s)
        assert fresh.inputs == variants[s].inputs
        assert {k: a.computed for k, a in fresh.answers.items()} == {
            k: a.computed for k, a in variants[s].answers.items()
        }


@pytest.mark.slow
def test_verdicts_vary_across_variants(variants):
    for aid in ("14.4b.traction_sufficient", "14.8.in_danger", "14.11b.in_danger"):
        assert len({v.value(aid) for v in variants}) == 2, aid


def _tractor_by_hand(inp):
    """The variant's tractor, built here from the library's own functions."""
    base = load_tractor()
    rf, rr = inp.level_front_kN * kN, inp.level_rear_kN * kN
    w = rf + rr
    l = measurement.cg_from_level_weighing(rf, rr, base.wheelbase)
    h = measurement.cg_height_from_raised_weighing(
        l,
        w,
        w - inp.raised_rear_kN * kN,
        base.wheelbase,
        base.front.tire.static_loaded_radius,
        base.rear.tire.static_loaded_radius,
        inp.raised_height_mm * mm,
    )
    m = w / base.gravity
    i = measurement.pendulum_inertia(
        inp.period_s, m, inp.pivot_above_axle_mm * mm - h, base.gravity
    )
    std = Hitch(inp.hitch_behind_mm * mm, inp.hitch_below_mm * mm)
    raised = Hitch(inp.hitch_behind_mm * mm, (inp.hitch_below_mm - inp.hitch_raise_mm) * mm)
    return base.replace(
        mass=m,
        cg_ahead=l,
        cg_height=h,
        pitch_inertia=i,
        rear_wheel_mass=4 * inp.wheel_weight_kN * kN / base.gravity,
        rear_wheel_inertia=4 * inp.wheel_inertia_kg_m2,
        hitch=std,
        hitches=(("standard", std), ("raised", raised)),
        front_tread=inp.front_tread_m,
        rear_tread=inp.rear_tread_m,
    ), (l, h, i)


@pytest.mark.parametrize("seed", [0, 1, 2, 3, 5, 8, 13, 21, 34, 55, 89, 144, 233])
def test_variant_answers_reproduced_by_library(seed):
    v = variant(seed)
    inp = v.inputs
    t, (l, h, i) = _tractor_by_hand(inp)
    got = {aid: a.computed for aid, a in v.answers.items()}
    close = lambda a, b: math.isclose(a, b, rel_tol=1e-9)  # noqa: E731
    assert close(got["14.1a.l"], l / mm) and close(got["14.1b.h"], h / mm)
    assert close(got["14.2.Iyyt"], i)
    assert close(got["14.3b.Wc"], t.chassis.mass * t.gravity / kN)
    alpha = inp.drawbar_angle_deg * deg
    lim = statics.stability_limited_pull(t, drawbar_angle=alpha, rear_resistance_ratio=0.0325)
    assert close(got["14.4a.Ps_cos_alpha"], lim.pull / kN)
    op = statics.operating_point(
        t.two_wheel_drive(),
        inp.pull_kN * kN,
        inp.gear_14_6,
        slope=inp.slope_14_6_deg * deg,
        drawbar_angle=alpha,
        cone_index=inp.cone_index_kPa * 1e3,
    )
    assert close(got["14.6b.speed"], op.travel_speed)
    op7 = statics.operating_point(
        t.four_wheel_drive(inp.front_to_rear_ratio),
        inp.pull_kN * kN,
        inp.gear_14_6,
        drawbar_angle=alpha,
        cone_index=inp.cone_index_kPa * 1e3,
    )
    assert close(got["14.7.Ff"], op7.F_f / kN)
    rate = stability.critical_pitch_rate(t, inp.theta_14_8_deg * deg, inp.slope_14_8_deg * deg)
    assert close(got["14.8.theta_dot_s"], rate)
    assert got["14.8.in_danger"] == (inp.pitch_rate_14_8 >= rate)
    w_f, w_r = t.static_axle_loads
    k_us = w_f / (2 * inp.cornering_front_kN_per_rad * kN) - w_r / (
        4 * inp.cornering_rear_kN_per_rad * kN
    )
    assert close(got["14.10a.Kus"], k_us)
    model = handling.BicycleModel(
        t.mass,
        t.wheelbase,
        t.cg_ahead,
        2 * inp.cornering_front_kN_per_rad * kN,
        4 * inp.cornering_rear_kN_per_rad * kN,
    )
    assert close(got["14.10a.Kus"], handling.understeer_coefficient(model))
    loaded = stability.lateral_overturn(t, inp.turn_speed_m_s, inp.turn_radius_m, inp.loader)
    assert close(got["14.11b.us"], loaded.overturn_speed)
    assert got["14.11b.in_danger"] == bool(loaded.in_danger)


@pytest.mark.slow
def test_statements_carry_the_variant_numbers(variants):
    for v in variants:
        text = "\n".join(s.text for s in statements(v))
        for name, spec in FORMATS.items():
            assert format(getattr(v.inputs, name), spec) in text, (v.seed, name)
        assert "{" not in text and "}" not in text, v.seed


def test_every_answer_id_is_named_in_a_statement():
    text = "\n".join(statement(n).text for n in STATEMENTS)
    for aid in BOOK_IDS:
        assert f"`{aid}`" in text, aid


@pytest.mark.slow
def test_cli_variant_json():
    cmd = [sys.executable, "-m", "tractorlib", "homework", "--variant", "42", "--json"]
    bare = json.loads(subprocess.run(cmd, capture_output=True, text=True, check=True).stdout)
    assert "answers" not in bare and bare["answer_ids"] == BOOK_IDS  # answers only on request
    cmd.append("--answers")
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    data = json.loads(out)
    assert data["variant"] == 42
    assert data["inputs"] == variant(42).inputs.as_dict()
    assert [r["id"] for r in data["answers"]] == BOOK_IDS
    assert all(set(r) >= {"id", "computed", "unit"} for r in data["answers"])
    again = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    assert again == out
