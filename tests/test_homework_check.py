"""tractorlib.homework.check: accepts right answers, rejects wrong ones, names real mistakes.

Each mistake below is *computed* here with the library (the wrong radius, the wrong load,
the wrong unit...), independently of tractorlib.homework.mistakes, and check() must
recognise it.
"""

import dataclasses
import math

import pytest

from tractorlib import handling, measurement, stability, statics
from tractorlib.errors import InputError
from tractorlib.homework import check, session, solve_all
from tractorlib.homework.inputs import homework_tractor
from tractorlib.units import deg, kN, mm, rpm

ANSWERS = solve_all()
NUMERIC = [a for a in ANSWERS if a.is_numeric]
VERDICTS = [a for a in ANSWERS if not a.is_numeric]
T = homework_tractor()
ALPHA, CI = 15 * deg, 1750e3


def test_fifty_five_answers():
    assert len(ANSWERS) == 55 and len(NUMERIC) + len(VERDICTS) == 55


@pytest.mark.parametrize("a", NUMERIC, ids=[a.id for a in NUMERIC])
def test_numeric_accepted_and_rejected(a):
    assert check(a.id, a.computed).correct
    assert check(a.id, float(a.printed)).correct  # the book's printed value
    assert check(a.id, a.computed * 1.005).correct  # within 1 %
    for factor in (1.05, 0.95):
        r = check(a.id, a.computed * factor)
        assert r.correct is False and not r.close, r.message
    r = check(a.id, a.computed * 1.02)
    assert r.correct is False and (r.close or r.hint), r.message


@pytest.mark.parametrize("a", VERDICTS, ids=[a.id for a in VERDICTS])
def test_verdicts(a):
    assert check(a.id, a.computed).correct
    if isinstance(a.computed, bool):
        assert check(a.id, "yes" if a.computed else "no").correct
        assert check(a.id, not a.computed).correct is False
    else:
        assert check(a.id, a.computed.upper()).correct
        other = "oversteer" if a.computed == "understeer" else "understeer"
        assert check(a.id, other).correct is False


def test_placeholder_means_no_answer():
    r = check("14.6a.Rf", ...)
    assert r.correct is None and "no answer yet" in r.message


def test_garbage_is_wrong_not_an_error():
    assert check("14.6a.Rf", "abc").correct is False
    assert check("14.6a.Rf", float("nan")).correct is False
    assert check("14.8.in_danger", 3.5).correct is False
    with pytest.raises(InputError, match="answer_id = '14.99.x'"):
        check("14.99.x", 1.0)
    # what a student types is a message naming the answer, never a traceback
    for typed in (None, "abc", "34.18", True, [34.18], 34.18j, {}, float("inf")):
        r = check("14.6a.Rf", typed)
        assert r.correct in (None, False) and r.message.startswith("14.6a.Rf: "), typed
    assert "not the text '34.18'" in check("14.6a.Rf", "34.18").message
    assert check("14.4b.traction_sufficient", [True]).correct is False


def test_no_feedback_session_records_only():
    s = session("alice", "hw", feedback=False)
    v = s.variant.value("14.6a.Rf")
    r = s.check("14.6a.Rf", v)
    assert r.correct is None and "recorded" in r.message and "correct" not in r.message
    assert s.submissions[-1]["id"] == "14.6a.Rf" and s.submissions[-1]["value"] == v
    assert session("alice", "hw").check("14.6a.Rf", v).correct


def _hint(aid, value):
    r = check(aid, value)
    assert r.correct is False, (aid, value, r.message)
    assert r.hint, (aid, value, r.message)
    return r.hint.lower()


def _value(aid):
    return next(a.computed for a in ANSWERS if a.id == aid)


def _weighings():
    rf, rr = 44.6858 * kN, 55.2177 * kN
    return rf, rr, rf + rr


def test_mistake_newtons_for_kn():
    assert "newton" in _hint("14.6a.Rf", _value("14.6a.Rf") * kN)


def test_mistake_rolling_radius_in_14_1():
    rf, rr, w = _weighings()
    l = measurement.cg_from_level_weighing(rf, rr, T.wheelbase)
    h = measurement.cg_height_from_raised_weighing(
        l, w, w - 59.1881 * kN, T.wheelbase, T.r_f, T.r_r, 1600 * mm
    )
    assert "static loaded" in _hint("14.1b.h", h / mm)


def test_mistake_cg_from_front_axle():
    rf, rr, w = _weighings()
    assert "front" in _hint("14.1a.l", rr * T.wheelbase / w / mm)


def test_mistake_pivot_height_as_ro():
    _, _, w = _weighings()
    i = measurement.pendulum_inertia(3.694, w / T.gravity, 2.2, T.gravity)
    assert "r_o" in _hint("14.2.Iyyt", i)


def test_mistake_inertia_about_pivot():
    _, _, w = _weighings()
    m, ro = w / T.gravity, 2.2 - T.cg_height
    i_o = measurement.pendulum_inertia(3.694, m, ro, T.gravity) + m * ro**2
    assert "pivot" in _hint("14.2.Iyyt", i_o)


def test_mistake_one_rear_wheel_removed():
    _, _, w = _weighings()
    assert "four rear wheels" in _hint("14.3b.Wc", (w - 3.510 * kN) / kN)


def test_mistake_ps_instead_of_ps_cos_alpha():
    lim = statics.stability_limited_pull(T, drawbar_angle=ALPHA, rear_resistance_ratio=0.0325)
    assert "p_s" in _hint("14.4a.Ps_cos_alpha", lim.pull / math.cos(ALPHA) / kN)


def _static_radius_tractor():
    def one(axle):
        tire = axle.tire
        circ = 2 * math.pi * tire.static_loaded_radius
        return dataclasses.replace(axle, tire=dataclasses.replace(tire, rolling_circumference=circ))

    return T.replace(front=one(T.front), rear=one(T.rear))


def test_mistake_static_radius_for_rolling_radius():
    lim = statics.stability_limited_pull(
        _static_radius_tractor(), drawbar_angle=ALPHA, rear_resistance_ratio=0.0325
    )
    assert "static loaded radius" in _hint("14.4a.Ps_cos_alpha", lim.pull / kN)


def test_mistake_axle_load_in_single_tyre_relations():
    one = T.replace(
        front=dataclasses.replace(T.front, tires=1), rear=dataclasses.replace(T.rear, tires=1)
    )
    op = statics.operating_point(
        one.two_wheel_drive(), 30 * kN, 7, drawbar_angle=ALPHA, cone_index=CI
    )
    assert "single-tyre" in _hint("14.6a.speed", op.travel_speed)


def test_mistake_slope_sign_flipped():
    op = statics.operating_point(
        T.two_wheel_drive(), 30 * kN, 7, slope=-10 * deg, drawbar_angle=ALPHA, cone_index=CI
    )
    assert "sign" in _hint("14.6b.speed", op.travel_speed)
    rate = stability.critical_pitch_rate(T, 20 * deg, -15 * deg)
    assert "sign" in _hint("14.8.theta_dot_s", rate)


def test_mistake_drawbar_force_upward():
    op = statics.operating_point(
        T.two_wheel_drive(), 30 * kN, 7, drawbar_angle=-ALPHA, cone_index=CI
    )
    assert "upward" in _hint("14.6a.Rf", op.R_f / kN)


def test_mistake_rpm_and_rad_per_s_swapped():
    tr = T.with_hitch("raised")
    lim = statics.stability_limited_pull(tr, drawbar_angle=ALPHA, rear_resistance_ratio=0.0325)
    op = statics.operating_point(
        tr,
        lim.pull,
        3,
        drawbar_angle=ALPHA,
        cone_index=CI,
        rear_resistance_ratio=0.0325,
        front_resistance_ratio=0.0,
    )
    assert "rpm" in _hint("14.5c.axle_speed", op.axle_speed_r / rpm)
    assert "rad/s" in _hint("14.5c.engine_speed", op.engine_speed)
    assert "slip" in _hint("14.5d.speed", op.axle_speed_r * T.r_r)


def test_mistake_hz_and_radius_in_ride():
    f1 = _value("14.9a.f1")
    assert "rad/s" in _hint("14.9a.f1", 2 * math.pi * f1)
    assert "circumference" in _hint("14.9b.rear_f1", f1 * T.r_r)


def test_mistake_per_tyre_cornering_stiffness_and_degrees():
    w_f, w_r = T.static_axle_loads
    k_one = w_f / 176e3 - w_r / 158e3
    assert "one tyre" in _hint("14.10a.Kus", k_one)
    k = handling.understeer_coefficient(T)
    assert "degrees" in _hint("14.10a.Kus", math.degrees(k))


def test_mistake_loader_ignored():
    plain = stability.lateral_overturn(T, 6.2, 7.0)
    assert "loader" in _hint("14.11b.us", plain.overturn_speed)


def test_variant_check_uses_variant_numbers():
    from tractorlib.homework import variant

    v = variant(11)
    x = v.value("14.6a.Rf")
    assert check("14.6a.Rf", x, variant=11).correct
    assert check("14.6a.Rf", x * kN, variant=v).hint
    assert abs(x - _value("14.6a.Rf")) > 0.01 * x or check("14.6a.Rf", x).correct
