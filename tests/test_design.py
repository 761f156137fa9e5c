"""The design layer (docs/DECISIONS.md#design-layer): ballast, ballast studies, optimum ballast, 4WD lead."""

import dataclasses
import importlib.util
import math
import pathlib

import numpy as np
import pytest

import tractorlib as tl
from tractorlib import design as d
from tractorlib.errors import InputError, PhysicalLimitError, StabilityLimitError
from tractorlib.results import STATUS

ALPHA = math.radians(15)


@pytest.fixture(scope="module")
def t():
    return tl.load_tractor()


# ------------------------------------------------------------------ ballast
NUMERIC = (
    "mass",
    "cg_ahead",
    "cg_height",
    "pitch_inertia",
    "rear_wheel_mass",
    "rear_wheel_inertia",
)


@pytest.mark.parametrize("kind", ["front", "rear", "liquid", "all", "negative"])
def test_add_then_remove_returns_the_tractor(t, kind):
    items = {
        "front": [d.front_weights(900.0, t)],
        "rear": [d.rear_wheel_weights(700.0)],
        "liquid": [d.liquid_ballast(600.0, t)],
        "all": [
            d.front_weights(400.0, t),
            d.rear_wheel_weights(300.0),
            d.liquid_ballast(500.0, t),
            d.Ballast(200.0, 1.5, 0.8, 30.0),
        ],
        "negative": [d.Ballast(-300.0, 2.0, 0.5, 10.0)],
    }[kind]
    back = d.remove_ballast(d.add_ballast(t, *items), *items)
    for name in NUMERIC:
        a, b = getattr(back, name), getattr(t, name)
        assert abs(a - b) <= 1e-12 * max(abs(b), 1.0), name
    assert back.chassis.inertia == pytest.approx(t.chassis.inertia, rel=1e-12)


def test_ballast_mass_properties(t):
    b = d.front_weights(800.0, t)
    t2 = d.add_ballast(t, b)
    assert t2.mass == pytest.approx(t.mass + 800.0)
    assert t2.cg_ahead == pytest.approx((t.mass * t.cg_ahead + 800.0 * b.x) / t2.mass)
    dt, db = (
        (t.cg_ahead - t2.cg_ahead, t.cg_height - t2.cg_height),
        (b.x - t2.cg_ahead, b.z - t2.cg_height),
    )
    i = t.pitch_inertia + t.mass * (dt[0] ** 2 + dt[1] ** 2) + 800.0 * (db[0] ** 2 + db[1] ** 2)
    assert t2.pitch_inertia == pytest.approx(i, rel=1e-12)
    # front weights are on the chassis, wheel weights on the wheels (problem 14.3 split)
    assert t2.rear_wheel_mass == t.rear_wheel_mass
    t3 = d.add_ballast(t, d.rear_wheel_weights(500.0, 0.5))
    assert t3.rear_wheel_mass == t.rear_wheel_mass + 500.0
    assert t3.rear_wheel_inertia == pytest.approx(t.rear_wheel_inertia + 125.0)
    assert t3.chassis.mass == pytest.approx(t.chassis.mass)
    assert t3.static_axle_loads[0] == pytest.approx(t.static_axle_loads[0])


def test_mass_properties_agrees_with_add_ballast(t):
    fm = np.array([[0.0], [500.0], [1500.0]])
    rm = np.array([0.0, 800.0])
    mp = d.mass_properties(t, fm, rm, front_x=3.2, front_z=0.1)
    for i, j in np.ndindex(mp.mass.shape):
        t2 = d.add_ballast(
            t, d.Ballast(float(fm[i, 0]), 3.2, 0.1), d.rear_wheel_weights(float(rm[j]))
        )
        assert mp.cg_ahead[i, j] == pytest.approx(t2.cg_ahead, rel=1e-12)
        assert mp.pitch_inertia[i, j] == pytest.approx(t2.pitch_inertia, rel=1e-12)
        assert mp.chassis_inertia[i, j] == pytest.approx(t2.chassis.inertia, rel=1e-10)


def test_impossible_ballast(t):
    with pytest.raises(StabilityLimitError, match="rear axle would be unloaded"):
        d.add_ballast(t, d.Ballast(30000.0, 4.0, 0.0))
    with pytest.raises(StabilityLimitError, match="front wheels would lift"):
        d.add_ballast(t, d.Ballast(30000.0, -1.5, 0.0))
    with pytest.raises(InputError, match="x, z"):
        d.Ballast(100.0, 1.0, 0.0, on_rear_wheels=True)
    with pytest.raises(InputError, match="mass"):
        d.Ballast(float("nan"))
    c = d.check_setup(d.add_ballast(t, d.front_weights(1500.0, t)))
    assert c.status == "overload" and "front tyres" in c.context
    with pytest.raises(PhysicalLimitError, match="front tyres at 1"):
        c.raise_for_status()
    assert "overload" in STATUS and "infeasible" in STATUS


# ------------------------------------------------------------------ the study
def test_study_at_zero_ballast_equals_the_operating_point(t):
    duty = d.Duty(30e3, 7, drawbar_angle=ALPHA, cone_index=1750e3)
    s = d.ballast_study(t, duty, front_mass=[0.0], rear_mass=[0.0])
    op = tl.operating_point(t, 30e3, 7, drawbar_angle=ALPHA)
    for a, b in (
        ("slip", "s_r"),
        ("travel_speed", "travel_speed"),
        ("tractive_efficiency", "tractive_efficiency"),
        ("R_f", "R_f"),
        ("drawbar_power", "drawbar_power"),
        ("power_delivery_efficiency", "power_delivery_efficiency"),
    ):
        assert getattr(s, a)[0] == pytest.approx(getattr(op, b), rel=1e-12), a
    assert s.critical_pitch_rate[0] == pytest.approx(tl.stability.critical_pitch_rate(t, 0.0))
    assert s.overturn_speed[0] == pytest.approx(tl.stability.overturn_speed(t, 7.0))
    f = tl.ride.natural_frequencies(t).frequency
    assert (s.f1[0], s.f2[0]) == pytest.approx(tuple(f), rel=1e-12)
    lim = tl.stability_limited_pull(t, drawbar_angle=ALPHA, rear_resistance_ratio=op.rho_r)
    assert s.stability_ratio[0] == pytest.approx(lim.pull / 30e3)


def test_study_grid_equals_direct_calls(t):
    """Including points that need the solver's bracketed fallback (traction limit)."""
    duty = d.Duty(75e3, 2, drawbar_angle=ALPHA, cone_index=900e3)
    fm, rm = np.array([[0.0], [600.0], [1800.0]]), np.array([0.0, 900.0, 2500.0])
    s = d.ballast_study(t, duty, fm, rm)
    for i, j in np.ndindex(s.status.shape):
        t2 = d.add_ballast(
            t, d.front_weights(float(fm[i, 0]), t), d.rear_wheel_weights(float(rm[j]))
        )
        op = tl.operating_point(t2, 75e3, 2, drawbar_angle=ALPHA, cone_index=900e3)
        st = s.status[i, j]
        assert (st if st != "overload" else "ok") == op.status
        if op.status == "ok":
            assert s.slip[i, j] == pytest.approx(op.s_r, rel=1e-9)
            assert s.critical_pitch_rate[i, j] == pytest.approx(
                tl.stability.critical_pitch_rate(t2, 0.0), rel=1e-9
            )
            assert s.f1[i, j] == pytest.approx(tl.ride.natural_frequencies(t2).f1, rel=1e-9)


def test_duty_modes(t):
    s = d.ballast_study(
        t, d.Duty(None, 7, drawbar_power=50e3, drawbar_angle=0.2), rear_mass=[0.0, 500.0]
    )
    assert s.drawbar_power == pytest.approx([50e3, 50e3], rel=1e-6)
    s = d.ballast_study(t, d.Duty(30e3, None, travel_speed=2.5), rear_mass=[0.0, 500.0])
    for k in range(2):
        speeds = [
            tl.operating_point(
                d.add_ballast(t, d.rear_wheel_weights([0.0, 500.0][k])), 30e3, g
            ).travel_speed
            for g in range(1, 16)
        ]
        speeds = np.nan_to_num(np.array(speeds, float), nan=np.inf)
        assert s.gear[k] == 1 + int(np.argmin(np.abs(speeds - 2.5)))
    with pytest.raises(InputError, match="gear"):
        d.Duty(30e3, None)
    with pytest.raises(InputError, match="drawbar_angle"):
        d.Duty(30e3, 7, drawbar_angle=2.0)
    with pytest.raises(InputError, match="duty"):
        d.ballast_study(t, "pull 30 kN")


def test_study_statuses(t):
    duty = d.Duty(30e3, 7, drawbar_angle=ALPHA)
    s = d.ballast_study(
        t, duty, front_mass=[0.0, 30000.0], rear_mass=[9000.0, 0.0], front_x=[3.6, -1.5]
    )
    assert s.status.tolist() == ["overload", "front_lift"]
    assert np.isnan(s.overturn_speed[1])


# ------------------------------------------------------------------ optimum
def _brute(t, duty, objective, fmax, rmax, n, **con):
    """Best value over a grid of *direct* operating-point calls on ballasted tractors."""
    best, gains = -np.inf, {}
    vals = []
    for fm in np.linspace(0, fmax, n):
        for rm in np.linspace(0, rmax, n):
            t2 = d.add_ballast(t, d.front_weights(fm, t), d.rear_wheel_weights(rm))
            op = tl.operating_point(
                t2,
                duty.drawbar_pull,
                duty.gear,
                slope=duty.slope,
                drawbar_angle=duty.drawbar_angle,
                cone_index=duty.cone_index,
            )
            if op.status != "ok":
                continue
            share = op.R_f / (op.R_f + op.R_r)
            q = max(op.R_f / 2 / t.front.tire.rated_load, op.R_r / 4 / t.rear.tire.rated_load)
            met = {
                "slip_min": op.s_r >= con["slip"][0],
                "slip_max": op.s_r <= con["slip"][1],
                "front_share": share >= con["min_front_share"],
                "tyre_load": q <= 1.0,
            }
            vals.append((getattr(op, objective), met))
    feas = [val for val, m in vals if all(m.values())]
    best = max(feas) if feas else -np.inf
    for c in ("slip_min", "slip_max", "front_share", "tyre_load"):
        rel = [val for val, m in vals if all(x for k, x in m.items() if k != c)]
        gains[c] = (max(rel) - best) / abs(best) if rel and feas else np.nan
    return best, gains


@pytest.mark.slow
def test_optimum_ballast_against_brute_force(t):
    rng = np.random.default_rng(14)
    n_duty = 0
    while n_duty < 30:
        duty = d.Duty(
            float(rng.uniform(10e3, 60e3)),
            int(rng.integers(2, 10)),
            slope=float(rng.uniform(-0.05, 0.1)),
            drawbar_angle=float(rng.uniform(0.0, 0.3)),
            cone_index=float(rng.uniform(600e3, 2000e3)),
        )
        objective = ("tractive_efficiency", "drawbar_power")[n_duty % 2]
        con = dict(
            slip=(0.0, float(rng.uniform(0.08, 0.2))), min_front_share=float(rng.uniform(0.15, 0.3))
        )
        o = d.optimum_ballast(t, duty, 1500.0, 2000.0, objective, n=15, **con)
        best, gains = _brute(t, duty, objective, 1500.0, 2000.0, 9, **con)
        if not np.isfinite(best):
            assert o.status == "infeasible" or o.value >= 0
            continue
        n_duty += 1
        assert o.status == "ok"
        assert o.value >= best * (1 - 0.005), (duty, o, best)
        # at the answer every constraint is met
        assert all(m >= -1e-9 for m in o.margins.values()), o.margins
        # a constraint that clearly decides the brute-force answer is reported binding
        for c, g in gains.items():
            if g > 0.01:
                assert o.binding[c], (c, g, duty, o)
            if g == 0 and o.binding[c]:
                # binding here only if the finer search sees a (small) gain
                assert o.margins[c] < 0.05


def test_optimum_reports_infeasible(t):
    o = d.optimum_ballast(t, d.Duty(30e3, 7), slip=(0.5, 0.6), n=5, refine=0)
    assert o.status == "infeasible" and "slip_min" in o.context
    with pytest.raises(InputError, match="objective"):
        d.optimum_ballast(t, d.Duty(30e3, 7), objective="speed")
    with pytest.raises(InputError, match="front_max"):
        d.optimum_ballast(t, d.Duty(30e3, 7), front_max=-10.0)


def test_optimum_binding_front_share(t):
    o = d.optimum_ballast(
        t,
        d.Duty(30e3, 7, drawbar_angle=ALPHA),
        min_front_share=0.33,
        front_max=1500.0,
        rear_max=1500.0,
    )
    assert o.status == "ok" and o.binding["front_share"]
    assert o.margins["front_share"] == pytest.approx(0.0, abs=2e-3)


# ------------------------------------------------------------------ 4WD lead
def test_lead_no_lead_gives_equal_slips(t):
    base = t.r_f / t.r_r
    s = d.lead_study(t, 30e3, 7, ratios=[base], drawbar_angle=ALPHA)
    assert s.s_f[0] == pytest.approx(s.s_r[0], abs=1e-12)
    assert s.lead[0] == pytest.approx(0.0, abs=1e-15)
    assert s.circulating_power[0] == 0.0 and not s.windup[0]


def test_lead_windup(t):
    s = d.lead_study(t, 10e3, 7, drawbar_angle=ALPHA)
    ok = s.status == "ok"
    assert ok.all()
    fight = (s.F_f < 0) | (s.F_r < 0)
    assert fight.any() and (~fight).any()
    assert np.all(s.circulating_power[~fight] == 0)
    assert np.all(s.circulating_power[fight] > 0)
    # the lagging axle brakes: its wind-up power is its torque times its speed
    k = int(np.flatnonzero(fight)[0])
    assert s.circulating_power[k] > 0 and min(s.s_f[k], s.s_r[k]) < 0
    # lead makes the front slip more; equal slips exactly at no lead
    assert np.all(
        np.sign(s.s_f - s.s_r)[np.abs(s.lead) > 1e-9] == np.sign(s.lead[np.abs(s.lead) > 1e-9])
    )


def test_lead_recommendation(t):
    s = d.lead_study(t, 30e3, 7, drawbar_angle=ALPHA)
    assert s.best_ratio == pytest.approx(s.no_lead_ratio, rel=0.01)
    i = int(np.flatnonzero(s.ratios == s.recommended_ratio)[0])
    assert s.lead[i] >= 0 and s.circulating_power_light[i] == 0
    with pytest.raises(InputError, match="ratios"):
        d.lead_study(t, 30e3, 7, ratios=[-1.0])


# ------------------------------------------------------------------ the benchmark's functions
def test_benchmark_functions_small_grid():
    path = pathlib.Path(__file__).parents[1] / "benchmarks" / "design.py"
    spec = importlib.util.spec_from_file_location("bench_design", path)
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    s = bench.ballast_map(10)
    assert s.status.shape == (10, 10) and (s.status == "ok").any()
    o = bench.optimum(n=7, refine=1)
    assert o.status == "ok"
    t = tl.load_tractor()
    t2 = d.add_ballast(
        t,
        d.front_weights(float(s.front_mass[3, 0]), t),
        d.rear_wheel_weights(float(s.rear_mass[0, 4])),
    )
    op = tl.operating_point(t2, **bench.DUTY_KW)
    assert s.tractive_efficiency[3, 4] == pytest.approx(op.tractive_efficiency, rel=1e-9)


def test_tractor_fields_unchanged_by_zero_ballast(t):
    t2 = d.add_ballast(t, d.Ballast(0.0, 1.0, 1.0))
    assert dataclasses.astuple(t2) == dataclasses.astuple(t)


# ------------------------------------------ hostile input (docs/DECISIONS.md#input-policy)
@pytest.mark.parametrize(
    "call, name",
    [
        (lambda t: d.Ballast([500.0]), "mass"),
        (lambda t: d.Ballast("500"), "mass"),
        (lambda t: d.Ballast(500.0, on_rear_wheels="no"), "on_rear_wheels"),
        (lambda t: d.Ballast(500.0, x=1.0, on_rear_wheels=True), "on_rear_wheels"),
        (lambda t: d.Ballast(500.0, name=None), "name"),
        (lambda t: d.Ballast(1e30), "mass"),
        (lambda t: d.front_weights(500.0, None), "tractor"),
        (lambda t: d.front_weights(500.0, t, ahead=None), "ahead"),
        (lambda t: d.rear_wheel_weights(None), "mass"),
        (lambda t: d.liquid_ballast(500.0, "t"), "tractor"),
        (lambda t: d.add_ballast(None, d.rear_wheel_weights(1.0)), "tractor"),
        (lambda t: d.add_ballast(t, 500.0), "ballast"),
        (lambda t: d.add_ballast(t, d.rear_wheel_weights(-1e5)), "ballast"),
        (lambda t: d.check_setup({}), "tractor"),
        (lambda t: d.mass_properties(t, front_mass=-t.chassis.mass), "front_mass"),
        (lambda t: d.mass_properties(t, rear_mass=[0.0, -1e4]), "rear_mass"),
        (lambda t: d.mass_properties(t, [1.0, 2.0, 3.0], [1.0, 2.0]), "rear_mass"),
        (lambda t: d.mass_properties(t, np.zeros((1001, 1001))), "front_mass, rear_mass"),
        (lambda t: d.mass_properties(t, front_x="3"), "front_x"),
        (lambda t: d.Duty(30e3, 7.0), "gear"),
        (lambda t: d.Duty([30e3], 7), "drawbar_pull"),
        (lambda t: d.Duty(30e3, 7, slope=None), "slope"),
        (lambda t: d.Duty(30e3, 7, cone_index=0.0), "cone_index"),
        (lambda t: d.ballast_study("t", d.Duty()), "tractor"),
        (lambda t: d.ballast_study(t, d.Duty(30e3, 16)), "duty.gear"),
        (lambda t: d.ballast_study(t, d.Duty(), radius=0.5), "radius"),
        (lambda t: d.ballast_study(t, d.Duty(), rated_load_factor=0.0), "rated_load_factor"),
        (lambda t: d.optimum_ballast(t, d.Duty(), slip=None), "slip"),
        (lambda t: d.optimum_ballast(t, d.Duty(), slip=(0.3, 0.1)), "slip"),
        (lambda t: d.optimum_ballast(t, d.Duty(), n=2.5), "n"),
        (lambda t: d.optimum_ballast(t, d.Duty(), n=10**6), "n"),
        (lambda t: d.optimum_ballast(t, d.Duty(), refine=100), "refine"),
        (lambda t: d.optimum_ballast(t, d.Duty(), front_x=[3.0]), "front_x"),
        (lambda t: d.optimum_ballast(t, d.Duty(), front_max=None), "front_max"),
        (lambda t: d.optimum_ballast(t, d.Duty(), min_pitch_rate=-1.0), "min_pitch_rate"),
        (lambda t: d.optimum_ballast(t, d.Duty(), rated_load_factor=np.inf), "rated_load_factor"),
    ],
)
def test_design_inputs_name_the_parameter(t, call, name):
    with pytest.raises(InputError) as err:
        call(t)
    assert str(err.value).startswith(f"{name} = "), str(err.value)


def test_study_reports_the_front_position_used(t):
    s = d.ballast_study(t, d.Duty(30e3, 7, drawbar_angle=ALPHA), front_mass=[0.0, 500.0])
    assert np.all(s.front_x == d.front_weights(0.0, t).x)


@pytest.mark.benchmark
def test_ballast_map_and_optimum_meet_the_benchmark_targets():
    """benchmarks/design.py's targets (100 x 100 map <= 200 ms, optimum_ballast <= 500 ms),
    best of three here: a silent fall-back to one solve per set-up (what happened when the
    solver's tolerance was scalar-only) is 60 times slower and fails this."""
    import time

    path = pathlib.Path(__file__).resolve().parent.parent / "benchmarks" / "design.py"
    spec = importlib.util.spec_from_file_location("design_benchmark", path)
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    t = tl.load_tractor()
    bench.ballast_map(10, t)

    def best_ms(fn):
        times = []
        for _ in range(3):
            t0 = time.perf_counter()
            fn()
            times.append((time.perf_counter() - t0) * 1e3)
        return min(times)

    assert best_ms(lambda: bench.ballast_map(100, t)) <= bench.TARGETS["ballast_map_100x100_ms"]
    assert best_ms(lambda: bench.optimum(tractor=t)) <= bench.TARGETS["optimum_ballast_ms"]
