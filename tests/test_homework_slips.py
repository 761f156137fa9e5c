"""For every numeric answer id, each common slip that applies gives a hint
that names it.

Each slip is applied HERE to the right answer, independently of
tractorlib.homework.mistakes: a unit slip multiplies the answer, a method slip re-solves
the chain with the library on a tractor or inputs changed here, and a carried error
re-solves with the student's own wrong earlier answer. A slip "applies" to an id when it
moves that answer by more than 2.5 % (so the slipped value is not also a right one);
check() must then name it in its hint.
"""

import dataclasses
import math

import pytest

from tractorlib import measurement
from tractorlib.homework import check, variant
from tractorlib.homework.solve import solve_each
from tractorlib.units import mm

SEEDS = [None, 7]
APPLIES = 0.025


def _numeric(v):
    return {
        k: float(a.computed)
        for k, a in v.answers.items()
        if not isinstance(a.computed, (bool, str))
    }


def _tyres(t, **change):
    def one(axle):
        tire = dataclasses.replace(axle.tire, **{k: f(axle.tire) for k, f in change.items()})
        return dataclasses.replace(axle, tire=tire)

    return t.replace(front=one(t.front), rear=one(t.rear))


def _problem(aid):
    return aid.split(".")[0] + "." + aid.split(".")[1].rstrip("abcdefg")


def _unit_slips(v):
    out = []
    for aid, x in _numeric(v).items():
        unit = v.answers[aid].unit
        if unit in ("kN", "kN/m"):
            out.append((aid, x * 1e3, "N vs kN", None))
        if unit in ("rad", "rad/s"):
            out.append((aid, math.degrees(x), "degrees vs radians", None))
    return out


def _solved(v, t=None, inp=None):
    return solve_each(v.tractor if t is None else t, v.inputs if inp is None else inp)


def _method_slips(v):
    t, inp = v.tractor, v.inputs
    out = []
    # static vs rolling radius: the static radius after 14.1, the rolling one in 14.1
    after = _solved(
        v, _tyres(t, rolling_circumference=lambda y: 2 * math.pi * y.static_loaded_radius)
    )
    for aid, x in after.items():
        if _problem(aid) not in ("14.1", "14.2", "14.3", "14.10"):
            out.append((aid, x, "static vs rolling radius", None))
    in_14_1 = _solved(v, _tyres(t, static_loaded_radius=lambda y: y.rolling_radius))
    out += [(a, in_14_1[a], "static vs rolling radius", None) for a in ("14.1b.h", "14.2.Iyyt")]
    # axle vs per-tyre load: one tyre carrying the axle, and one tyre's share for a total
    one = t.replace(
        front=dataclasses.replace(t.front, tires=1), rear=dataclasses.replace(t.rear, tires=1)
    )
    for aid, x in _solved(v, one).items():
        if _problem(aid) in ("14.4", "14.5", "14.6", "14.7", "14.9", "14.10"):
            out.append((aid, x, "axle vs per-tyre load", None))
    a = _numeric(v)
    for aid in a:
        q = aid.rsplit(".", 1)[1]
        if _problem(aid) in ("14.6", "14.7") and q in ("Rf", "Rr", "TFf", "TFr", "Ff", "Fr"):
            n = t.front.tires if q.endswith("f") else t.rear.tires
            out.append((aid, a[aid] / n, "axle vs per-tyre load", None))
    out += [
        ("14.9a.Kf", a["14.9a.Kf"] * t.front.tires, "axle vs per-tyre load", None),
        ("14.9a.Kr", a["14.9a.Kr"] * t.rear.tires, "axle vs per-tyre load", None),
    ]
    # the sign of the slope (14.6b climbs, 14.8 tilts backward)
    flipped = inp.replace(slope_14_6_deg=-inp.slope_14_6_deg, slope_14_8_deg=-inp.slope_14_8_deg)
    for aid, x in _solved(v, inp=flipped).items():
        if aid in ("14.6b.speed", "14.8.theta_dot_s"):
            out.append((aid, x, "sign of the slope", None))
    # a missing cos(alpha): P_s for P_s cos(alpha); P for the given P cos(alpha)
    c = math.cos(inp.drawbar_angle)
    for aid in ("14.4a.Ps_cos_alpha", "14.5a.Ps_cos_alpha", "14.5e.drawbar_power"):
        out.append((aid, a[aid] / c, "missing cos(alpha)", None))
    smaller = math.degrees(math.atan(math.sin(inp.drawbar_angle)))
    for aid, x in _solved(v, inp=inp.replace(drawbar_angle_deg=smaller)).items():
        if _problem(aid) in ("14.6", "14.7"):
            out.append((aid, x, "missing cos(alpha)", None))
    return out


def _carried_slips(v):
    t, inp = v.tractor, v.inputs
    a = _numeric(v)
    out = []
    l_wrong, h_wrong = 1.1 * a["14.1a.l"], 0.9 * a["14.1b.h"]
    for src, tw in (
        ("14.1a.l", t.replace(cg_ahead=l_wrong * mm)),
        ("14.1b.h", t.replace(cg_height=h_wrong * mm)),
    ):
        own = {"14.1a.l": l_wrong} if src == "14.1a.l" else {"14.1b.h": h_wrong}
        for aid, x in solve_each(tw, inp).items():
            if not aid.startswith(("14.1a", "14.1b", "14.2.")):
                out.append((aid, x, "carried error", own))
    ro = inp.pivot_above_axle_mm * mm - h_wrong * mm
    iyy = measurement.pendulum_inertia(inp.period_s, t.mass, ro, t.gravity)
    out.append(("14.2.Iyyt", iyy, "carried error", {"14.1b.h": h_wrong}))
    f1 = 1.2 * a["14.9a.f1"]
    out.append(
        ("14.9b.rear_f1", f1 * t.rear.tire.rolling_circumference, "carried error", {"14.9a.f1": f1})
    )
    return out


def _table():
    rows = []
    for seed in SEEDS:
        v = variant(seed)
        a = _numeric(v)
        for aid, x, slip, earlier in _unit_slips(v) + _method_slips(v) + _carried_slips(v):
            if aid not in a or not math.isfinite(x):
                continue
            if abs(x - a[aid]) > APPLIES * abs(a[aid]):
                rows.append((seed, aid, slip, x, earlier))
    return rows


TABLE = _table()


def test_the_table_covers_every_slip():
    count = {}
    for _, _, slip, _, _ in TABLE:
        count[slip] = count.get(slip, 0) + 1
    kn = [a for a in variant(None).answers.values() if a.unit in ("kN", "kN/m")]
    assert count.get("N vs kN", 0) == len(SEEDS) * len(kn)  # every kN answer, every seed
    for slip in (
        "degrees vs radians",
        "static vs rolling radius",
        "axle vs per-tyre load",
        "sign of the slope",
        "missing cos(alpha)",
        "carried error",
    ):
        assert count.get(slip, 0) >= 4, (slip, count)


@pytest.mark.parametrize(
    "seed, aid, slip, value, earlier",
    TABLE,
    ids=[f"{s}-{a}-{slip}" for s, a, slip, _, _ in TABLE],
)
def test_the_slip_is_named(seed, aid, slip, value, earlier):
    r = check(aid, value, variant=seed, earlier=earlier)
    assert r.correct is False
    assert r.hint and f"{slip}:" in r.hint, r.message


def test_a_plain_wrong_number_says_how_far_and_where_to_look():
    r = check("14.1a.l", 1.1 * variant(None).value("14.1a.l"))
    assert "10 % too high" in r.hint and "eq. 14.57" in r.hint
    assert "(the answer is in" not in r.message and "mm" not in r.message
    r = check("14.6a.Rf", 0.5 * variant(None).value("14.6a.Rf"))
    assert "too low by a factor of 2" in r.message or "per-tyre" in r.message


def test_si_value_from_the_unit_multipliers_is_named():
    r = check("14.1a.l", 1196.5 * mm)
    assert r.correct is False and r.hint.startswith("m vs mm:") and "x / mm" in r.hint


def test_a_session_carries_the_students_own_earlier_answers():
    from tractorlib.homework import session
    from tractorlib.homework.mistakes import carried_answers

    s = session(seed=7)
    wrong_l = 1.1 * variant(7).value("14.1a.l")
    s.check("14.1a.l", wrong_l)
    x = carried_answers(variant(7), {"14.1a.l": wrong_l})["14.10a.Kus"][0]
    r = s.check("14.10a.Kus", x)
    assert r.hint.startswith("carried error:") and "14.1a.l" in r.hint
    assert not check("14.10a.Kus", x, variant=7).hint.startswith("carried error")
