"""`max_drawbar_pull` against a brute-force sweep of `operating_point` (docs/DECISIONS.md#honest-limits).

Over 500 random tractors (the homework tractor with its mass, CG, hitch, tyres scaled;
2WD and 4WD with the front axle leading or lagging), soils (cone index 100-3000 kPa),
slopes (-20..25 deg), drawbar angles (-60..60 deg) and gears, the pull range
``[min_pull, max_pull]`` that `max_drawbar_pull` reports must be the set of pulls that
`operating_point` calls "ok" (within the sweep's step), the first failure above it must
name the governing limit, and every limit reported as a value must be finite and >= 0
(``inf`` only with ``"not_reached"``, NaN only with ``"none"`` and a failed status).
Limits that do not govern are checked too where the sweep can see them; a traction limit
beyond the stability limit (front unloaded) against a brute-force search of its own.
"""

import dataclasses
import math

import numpy as np
import pytest

from tractorlib import load_tractor
from tractorlib.components import Hitch
from tractorlib.statics import max_drawbar_pull, operating_point
from tractorlib.traction import AxleTires

BASE = load_tractor()
N_CASES = 500
N_GRID = 801
ENGINE_WORDS = {"stall", "torque"}
WORD = {"stability": {"front_lift", "rear_lift"}, "traction": {"traction"}, "power": ENGINE_WORDS}


def _scaled_axle(axle, k):
    tire = axle.tire
    new = dataclasses.replace(
        tire,
        section_width=tire.section_width * k,
        overall_diameter=tire.overall_diameter * k,
        rim_diameter=tire.rim_diameter * k,
        static_loaded_radius=tire.static_loaded_radius * k,
        rolling_circumference=tire.rolling_circumference * k,
        rated_load=tire.rated_load * k**2,
    )
    return dataclasses.replace(axle, tire=new.with_handbook_deflection())


def _case(rng):
    m = rng.uniform(0.6, 1.6)
    L = rng.uniform(2.2, 3.2)
    t = BASE.replace(
        mass=BASE.mass * m,
        wheelbase=L,
        cg_ahead=L * rng.uniform(0.3, 0.6),
        cg_height=rng.uniform(0.0, 0.45),
        pitch_inertia=BASE.pitch_inertia * m * (L / 2.675) ** 2,
        rear_wheel_mass=BASE.rear_wheel_mass * m,
        rear_wheel_inertia=BASE.rear_wheel_inertia * m,
        front=_scaled_axle(BASE.front, rng.uniform(0.9, 1.1)),
        rear=_scaled_axle(BASE.rear, rng.uniform(0.9, 1.1)),
        hitch=Hitch(rng.uniform(0.5, 1.2), rng.uniform(-0.2, 0.5)),
    )
    if rng.random() < 0.5:
        nominal = t.r_f / t.r_r  # G_f/G_r at which both axles run at equal slips
        t = t.four_wheel_drive(nominal * rng.uniform(0.96, 1.04))
    kw = dict(
        slope=math.radians(rng.uniform(-20, 25)),
        drawbar_angle=math.radians(rng.uniform(-60, 60)),
        cone_index=math.exp(rng.uniform(math.log(100e3), math.log(3000e3))),
    )
    return t, int(rng.integers(1, 16)), kw


def _unloaded_traction_feasible(t, pulls, kw):
    """Brute force with the front unloaded (R_f = 0, the rear carries N): can the rear
    tyres balance each pull at some slip?"""
    beta, alpha, ci = kw["slope"], kw["drawbar_angle"], kw["cone_index"]
    W = t.weight
    R_r = W * math.cos(beta) + pulls * math.tan(alpha)
    slips = np.concatenate([np.linspace(0.0, 0.3, 301), np.linspace(0.3, 1 - 1e-9, 351)])
    # the raw relations, unchecked as in the solver (R_r <= 0 rows are dropped below)
    f = AxleTires(t.rear, ci)._forces(R_r[:, None], slips[None, :])
    surplus = np.max(f.F - f.TF, axis=1) - W * math.sin(beta) - pulls
    return np.where(R_r > 0, surplus >= 0, False)


def _check_values(lim):
    for name in ("stability", "traction", "power"):
        val, word = getattr(lim, name), getattr(lim, f"{name}_status")
        if math.isnan(val):
            assert word == "none" and lim.status != "ok", (name, lim)
        elif math.isinf(val):
            assert val > 0 and word == "not_reached", (name, lim)
        else:
            assert val >= 0 and word in ("governs", "above"), (name, lim)
    if lim.status == "ok":
        assert math.isfinite(lim.max_pull) and math.isfinite(lim.min_pull)
        assert 0 <= lim.min_pull <= lim.max_pull
        assert lim.max_pull == getattr(lim, lim.governing)
        assert getattr(lim, f"{lim.governing}_status") == "governs"
        others = [getattr(lim, k) for k in WORD if k != lim.governing]
        assert all(math.isnan(x) or x >= lim.max_pull for x in others)
    else:
        assert math.isnan(lim.max_pull)


@pytest.mark.slow
def test_limits_agree_with_a_brute_force_sweep():
    rng = np.random.default_rng(20250110)
    seen = {"status": set(), "governing": set(), "above": 0, "braking": 0, "unloaded": 0}
    for i in range(N_CASES):
        t, gear, kw = _case(rng)
        lim = max_drawbar_pull(t, gear, **kw)
        _check_values(lim)
        seen["status"].add(lim.status)
        W = t.weight
        finite = [x for x in (lim.stability, lim.traction, lim.power) if math.isfinite(x)]
        top = 1.25 * max(finite + [lim.min_pull if math.isfinite(lim.min_pull) else 0.0, 0.2 * W])
        pulls = np.linspace(0.0, top, N_GRID)
        step = pulls[1]
        tol = 1.01 * step + 1e-6 * W
        st = operating_point(t, pulls, gear, **kw).status
        where = f"case {i}: gear {gear} {kw} 4wd={t.front.driven}\n{lim!r}"
        ok = st == "ok"
        if lim.status != "ok":
            assert not ok.any(), where
            if lim.status == "immobile":
                # (under a steep upward pull the rear may lift before braking ends)
                assert set(st) <= {"traction", "braking", "rear_lift"}, (where, set(st))
            elif lim.status in ("front_lift", "rear_lift"):
                assert set(st) <= {lim.status, "braking", "traction"}, (where, set(st))
            else:
                assert set(st) & ENGINE_WORDS, (where, set(st))
            continue
        seen["governing"].add(lim.governing)
        lo, hi = lim.min_pull, lim.max_pull
        inside = (pulls > lo + tol) & (pulls < hi - tol)
        assert ok[inside].all(), (where, sorted(set(st[inside])))
        assert not ok[(pulls < lo - tol) | (pulls > hi + tol)].any(), where
        assert (st[pulls < lo - tol] == "braking").all(), where
        if lo > tol:
            seen["braking"] += 1
        above = st[pulls > hi + tol]
        if above.size:
            # the governing limit's word (or a limit within one step of it: a tie)
            words = set().union(*(WORD[k] for k in WORD if abs(getattr(lim, k) - hi) <= tol))
            if "traction" in words:
                # beyond the traction peak under a steep upward pull the 14.20 solver may
                # land on a root with the rear off the ground and say "rear_lift"
                words.add("rear_lift")
            assert above[0] in words, (where, above[0])
        # the non-governing limits, where the sweep sees them
        first = {w: pulls[st == w][0] if (st == w).any() else math.inf for w in set(st)}
        if lim.traction_status == "above" and lim.traction <= lim.stability:
            assert abs(first.get("traction", math.inf) - lim.traction) <= tol, where
            seen["above"] += 1
        if lim.stability_status == "above" and lim.stability < lim.traction:
            word = f"{lim.lifts}_lift"
            assert abs(first.get(word, math.inf) - lim.stability) <= tol, where
            seen["above"] += 1
        if lim.lifts == "front" and lim.stability < lim.traction < math.inf:
            # beyond the stability limit: the front unloaded, the rear alone
            span = np.linspace(lim.stability, 1.25 * lim.traction, 401)
            feas = _unloaded_traction_feasible(t, span, kw)
            d = span[1] - span[0]
            assert feas[span < lim.traction - d].all(), where
            assert not feas[span > lim.traction + d].any(), where
            seen["unloaded"] += 1
    # the sample exercises every kind of answer
    assert {"ok", "immobile"} <= seen["status"]
    assert seen["governing"] == {"stability", "traction", "power"}
    assert seen["above"] > 20 and seen["braking"] > 20 and seen["unloaded"] > 10


def test_soft_soil_is_immobile_not_a_negative_pull():
    lim = max_drawbar_pull(BASE, 7, cone_index=100e3)
    assert lim.status == "immobile" and math.isnan(lim.max_pull)
    assert lim.traction_status == "none"
    st = operating_point(BASE, np.linspace(0, 20e3, 41), 7, cone_index=100e3).status
    assert set(st) == {"traction"}
    from tractorlib.results import ImmobileError

    with pytest.raises(ImmobileError, match="cannot move"):
        lim.raise_for_status()


def test_steep_slope_is_immobile():
    lim = max_drawbar_pull(BASE, 3, slope=math.radians(40))
    assert lim.status == "immobile"


@pytest.mark.slow
def test_steep_drawbar_angle_traction_is_bounded_or_unbounded_by_name():
    for deg in (33, 38, 45, 60):
        for t in (BASE, BASE.with_hitch("raised")):
            lim = max_drawbar_pull(t, 7, drawbar_angle=math.radians(deg))
            assert lim.status == "ok" and lim.governing in ("stability", "power")
            assert math.isinf(lim.traction) or lim.traction < 5 * t.weight
            assert (lim.traction_status == "not_reached") == math.isinf(lim.traction)


def test_downhill_has_a_lower_bound_with_braking_below():
    beta = math.radians(-6)
    lim = max_drawbar_pull(BASE, 5, slope=beta, drawbar_angle=math.radians(15))
    assert lim.status == "ok" and 0 < lim.min_pull < lim.max_pull
    below, above = lim.min_pull * (1 - 1e-4), lim.min_pull * (1 + 1e-4)
    op = operating_point(BASE, [below, above], 5, slope=beta, drawbar_angle=math.radians(15))
    assert op.status.tolist() == ["braking", "ok"]
    assert op.s_r[1] == pytest.approx(lim.slip_at_min, abs=1e-4)


def test_four_wheel_drive_with_a_leading_front_axle():
    t4 = BASE.four_wheel_drive(1.03 * BASE.r_f / BASE.r_r)  # front runs 3 % ahead
    lim = max_drawbar_pull(t4, 7, drawbar_angle=math.radians(15))
    assert lim.status == "ok" and lim.min_pull > 0  # the front pushes: pull without slip
    op = operating_point(
        t4,
        [0.5 * lim.min_pull, 0.5 * (lim.min_pull + lim.max_pull)],
        7,
        drawbar_angle=math.radians(15),
    )
    assert op.status.tolist() == ["braking", "ok"]
