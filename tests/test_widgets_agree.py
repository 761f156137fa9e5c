"""Every app agrees with the library at every slider setting.

For each app, 200 random settings drawn on the sliders' own grids over their full ranges
(every gear, downhill and uphill, 2WD and 4WD with the front axle geared to lead, match or
lag the rear), and each ``compute_<app>`` result is compared with direct calls of the
library functions it wraps: the same status (or, past the largest pull of the drawbar app,
the status of the limit met first, as documented) and the same numbers to 1e-9 relative.
A few settings per app also go through the App itself: its readout never prints "nan".
About 40 s in all: marked ``slow``.
"""

import math

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import ipywidgets  # noqa: E402

from tractorlib import handling, load_tractor, ride, stability, statics  # noqa: E402
from tractorlib import widgets as W  # noqa: E402
from tractorlib.errors import InputError, PhysicalLimitError  # noqa: E402
from tractorlib.tractor import Hitch  # noqa: E402
from tractorlib.widgets.handling import LINEAR_LIMIT  # noqa: E402

pytestmark = pytest.mark.slow

N = 200
REL = 1e-9
DEG = math.pi / 180
ALPHA = W.DEFAULT_DRAWBAR_ANGLE
T2 = load_tractor()
#: 2WD and 4WD with the front axle geared 2 % slower (lag), equal, 2 % faster (lead)
TRACTORS = [
    T2,
    *(T2.four_wheel_drive(T2.drivetrain.front_to_rear_ratio * k) for k in (0.98, 1.0, 1.02)),
]
GEARS = len(T2.drivetrain.gear_ratios)


def same(a, b, rel=REL):
    """Equal to ``rel`` relative (NaN equals NaN, inf equals inf)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert a.shape == b.shape
    both_nan = np.isnan(a) & np.isnan(b)
    ok = both_nan | (a == b) | np.isclose(a, b, rtol=rel, atol=0.0)
    return bool(np.all(ok))


def grid_value(rng, control):
    """A random value of a control on its own step grid (what a slider can produce)."""
    if isinstance(control, ipywidgets.ToggleButton):
        return bool(rng.integers(2))
    n = int(round((control.max - control.min) / control.step))
    v = control.min + int(rng.integers(n + 1)) * control.step
    return int(v) if isinstance(control, ipywidgets.IntSlider) else round(float(v), 10)


def settings(name, seed):
    """N random settings (display units) of an app's sliders."""
    rng = np.random.default_rng(seed)
    app = W.APPS[name][1]()
    return app, rng, [{k: grid_value(rng, c) for k, c in app.controls.items()} for _ in range(N)]


def with_hitch_height(t, hh):
    return t.with_hitch(Hitch(t.hitch.behind, t.r_r - hh))


def test_drawbar_agrees():
    app, rng, cases = settings("drawbar", 1)
    seen = set()
    for k, raw in enumerate(cases):
        t = TRACTORS[k % len(TRACTORS)]
        gear = int(rng.integers(1, GEARS + 1))
        si = app._to_si(raw)
        r = W.compute_drawbar(**si, gear=gear, tractor=t)
        th = with_hitch_height(t, si["hitch_height"])
        kw = dict(slope=si["slope"], drawbar_angle=ALPHA, cone_index=1750e3)
        op = statics.operating_point(th, si["drawbar_pull"], gear, **kw)
        where = f"case {k}: {raw}, gear {gear}, {t.drive}"
        # the numbers at the asked pull are the library's
        for mine, lib in (("R_f", "R_f"), ("R_r", "R_r"), ("slip", "s_r")):
            assert same(getattr(r, mine), getattr(op, lib)), (where, mine)
        pull = si["drawbar_pull"]
        if pull > r.max_pull and op.status != "ok":
            # past the largest pull: the limit met first as the pull rises, i.e. the status
            # the library gives just past that bound
            past = statics.operating_point(th, r.max_pull + 250.0, gear, **kw)
            assert r.status == past.status, where
        else:
            assert r.status == op.status, where
        seen.add(r.status)
        # the bounds are the library's to the documented 0.25 kN
        if math.isfinite(r.min_pull):
            assert statics.operating_point(th, r.min_pull, gear, **kw).status == "ok", where
            if r.min_pull > 0:
                below = statics.operating_point(th, r.min_pull - 250.0, gear, **kw)
                assert below.status == r.lower_limit == "braking", where
            if math.isfinite(r.max_pull):
                assert statics.operating_point(th, r.max_pull, gear, **kw).status == "ok"
        # the zero-pull reactions are never NaN (the closed form where the wheels brake)
        assert math.isfinite(r.R_f0) and math.isfinite(r.R_r0), where
        assert r.message is None if r.status == "ok" else r.message, where
    assert {"ok", "braking"} <= seen, seen


def test_drawbar_bounds_match_max_drawbar_pull():
    """The sweep's bounds and limit are :func:`statics.max_drawbar_pull`'s (0.25 kN)."""
    rng = np.random.default_rng(2)
    checked = 0
    for k in range(40):
        t = TRACTORS[k % len(TRACTORS)]
        gear = int(rng.integers(1, GEARS + 1))
        slope = float(rng.uniform(-15, 30)) * DEG
        hh = float(rng.uniform(0.2, 1.2))
        r = W.compute_drawbar(0.0, hitch_height=hh, slope=slope, gear=gear, tractor=t)
        lim = statics.max_drawbar_pull(
            with_hitch_height(t, hh), gear, slope=slope, drawbar_angle=ALPHA
        )
        if getattr(lim, "status", "ok") != "ok" or not math.isfinite(r.max_pull):
            continue
        if lim.max_pull >= W.drawbar._DRAWBAR_GRID[-1]:
            continue
        where = f"case {k}: gear {gear}, slope {slope / DEG:.1f}, hitch {hh:.2f}, {t.drive}"
        assert r.limited_by == lim.governing, where
        assert -1.0 <= lim.max_pull - r.max_pull <= 251.0, where
        if hasattr(lim, "min_pull"):
            assert -251.0 <= lim.min_pull - r.min_pull <= 1.0, where
        checked += 1
    assert checked >= 20


def test_drawbar_without_sweep_has_no_nan():
    for slope in (-15, -3, 0, 10):
        for t in TRACTORS:
            r = W.compute_drawbar(20e3, slope=slope * DEG, tractor=t, sweep=False)
            s = W.compute_drawbar(20e3, slope=slope * DEG, tractor=t)
            same_ok = ("stability_pull",) if r.status == "ok" else ()
            for f in ("R_f0", "R_r0", *same_ok):
                assert math.isfinite(getattr(r, f)), (slope, t.drive, f)
                assert getattr(r, f) == pytest.approx(getattr(s, f), rel=1e-9), f
            if r.status == "ok":
                assert math.isfinite(r.transfer) and math.isfinite(r.front_share)


def test_operating_point_agrees():
    app, rng, cases = settings("operating_point", 3)
    seen = set()
    for k, raw in enumerate(cases):
        t = TRACTORS[k % len(TRACTORS)]
        slope = float(rng.integers(-30, 61)) * 0.5 * DEG  # downhill and uphill
        si = app._to_si(raw)
        r = W.compute_operating_point(**si, slope=slope, tractor=t, sweep=k % 10 == 0)
        op = statics.operating_point(
            t, si["drawbar_pull"], si["gear"], slope=slope, drawbar_angle=ALPHA
        )
        where = f"case {k}: {raw}, slope {slope / DEG:.1f}, {t.drive}"
        assert r.status == op.status, where
        seen.add(r.status)
        for f in W.compute.operating_point._OP_FIELDS:
            assert same(getattr(r, f), getattr(op, W.compute.operating_point._OP_SRC.get(f, f))), (
                where,
                f,
            )
        if r.pulls is not None:
            sw = statics.operating_point(t, r.pulls, si["gear"], slope=slope, drawbar_angle=ALPHA)
            assert np.array_equal(r.status_sweep, np.asarray(sw.status)), where
            assert same(r.travel_speed_sweep, sw.travel_speed), where
    assert "ok" in seen and len(seen) >= 3, seen


def test_rearward_overturn_agrees():
    app, _, cases = settings("rearward_overturn", 4)
    for k, raw in enumerate(cases):
        si = app._to_si(raw)
        r = W.compute_rearward_overturn(**si)
        t = with_hitch_height(T2, si["hitch_height"])
        ts = float(stability.static_instability_angle(t, si["slope"]))
        where = f"case {k}: {raw}"
        assert same(r.theta_static, ts), where
        over = ts <= 0 or si["rotation_angle"] > ts
        assert r.status == ("overturn" if over else "ok"), where
        if not over:
            rate = stability.critical_pitch_rate(t, si["rotation_angle"], si["slope"])
            assert same(r.critical_rate, rate), where
        try:
            ps = float(
                statics.stability_limited_pull(
                    t,
                    slope=si["slope"],
                    drawbar_angle=si["drawbar_angle"],
                    rear_resistance_ratio=0.0325,
                ).pull
            )
        except PhysicalLimitError:
            ps = 0.0
        assert same(r.stability_pull, ps), where


def test_ride_agrees():
    app, _, cases = settings("ride", 5)
    seen = set()
    for k, raw in enumerate(cases):
        si = app._to_si(raw)
        r = W.compute_ride(**si)
        k0 = ride.tire_spring_rates(T2)
        sc, c = si["stiffness_scale"], si["damping"]
        m = ride.ride_model(T2, K_f=sc * k0.K_f, K_r=sc * k0.K_r, C_f=c, C_r=c)
        modes = ride.natural_frequencies(m)
        where = f"case {k}: {raw}"
        assert same(r.frequencies, modes.frequency), where
        if not np.all(modes.stable):
            assert r.status == "unstable", where
            continue
        lope = ride.road_lope_speeds(T2, np.asarray(modes.frequency))
        allv = np.concatenate([np.asarray(lope.front), np.asarray(lope.rear)])
        assert same(r.lope_front, lope.front) and same(r.lope_rear, lope.rear), where
        near = np.min(np.abs(allv - si["travel_speed"]) / allv) <= 0.05
        assert r.status == ("resonance" if near else "ok"), where
        fr = ride.frequency_response(m, r.freq, si["travel_speed"])
        assert same(r.bounce_gain, np.abs(fr.bounce)), where
        seen.add(r.status)
    assert {"ok", "resonance"} <= seen


def test_handling_agrees():
    app, _, cases = settings("handling", 6)
    seen = set()
    cf, cr = handling.axle_cornering_stiffness(T2)
    for k, raw in enumerate(cases):
        si = app._to_si(raw)
        r = W.compute_handling(**si)
        u, d = si["speed"], si["steer_angle"]
        m = handling.bicycle_model(
            T2, C_af=cf, C_ar=cr * si["rear_stiffness_scale"], yaw_inertia="pitch"
        )
        where = f"case {k}: {raw}"
        assert same(r.critical_speed, handling.critical_speed(m)), where
        assert same(r.yaw_rate_gain, handling.yaw_rate_gain(m, u)), where
        stable = bool(np.all(np.asarray(handling.eigenvalues(m, u)).real < 0))
        a_y = u * handling.yaw_rate_gain(m, u) * d
        assert same(r.lateral_acceleration, a_y), where
        try:
            radius = float(handling.turn_radius(m, u, d))
        except PhysicalLimitError:
            radius = math.nan
        assert same(r.radius, radius), where
        u_s = math.nan
        if math.isfinite(radius) and radius > T2.rear_tread / 2:
            try:
                u_s = float(stability.overturn_speed(T2, radius))
            except (InputError, PhysicalLimitError):
                pass
        assert same(r.overturn_speed, u_s), where
        if not stable:
            want = "yaw_unstable"
        elif u > u_s:
            want = "overturn"
        elif abs(a_y) > LINEAR_LIMIT:
            want = "nonlinear"
        else:
            want = "ok"
        assert r.status == want, where
        seen.add(r.status)
    assert {"ok", "nonlinear", "overturn"} <= seen, seen


def test_lateral_overturn_agrees():
    app, _, cases = settings("lateral_overturn", 7)
    for k, raw in enumerate(cases):
        si = app._to_si(raw)
        r = W.compute_lateral_overturn(**si)
        where = f"case {k}: {raw}"
        ld = W.DEFAULT_LOADER if si["loader"] else None
        if si["turn_radius"] <= T2.rear_tread / 2:
            assert r.status == "radius", where
            continue
        lib = stability.lateral_overturn(T2, si["speed"], si["turn_radius"], ld)
        assert same(r.overturn_speed, lib.overturn_speed), where
        assert r.status == ("ok" if lib.status == "ok" else "overturn"), where
        assert same(r.moment, lib.moment), where


@pytest.mark.parametrize("name", sorted(W.APPS))
def test_readouts_never_print_nan(name):
    app, _, cases = settings(name, 8)
    for raw in cases[:12]:
        app.set(**raw)
        text = app.readout.value + app.figure_texts()
        assert "nan" not in text.lower().replace("nans", ""), (name, raw, text)


# ------------------------------------------------------------------ hostile input (issue 11)
#: (compute function, keyword arguments, the public name the error must start with)
REFUSED = [
    (W.compute_operating_point, dict(gear=2.5), "gear"),
    (W.compute_operating_point, dict(gear=True), "gear"),
    (W.compute_operating_point, dict(gear="7"), "gear"),
    (W.compute_operating_point, dict(drawbar_pull=None), "drawbar_pull"),
    (W.compute_operating_point, dict(drawbar_pull=[1e3, 2e3]), "drawbar_pull"),
    (W.compute_operating_point, dict(cone_index=1e-300), "cone_index"),
    (W.compute_operating_point, dict(sweep="no"), "sweep"),
    (W.compute_rearward_overturn, dict(rotation_angle=-0.3), "rotation_angle"),
    (W.compute_rearward_overturn, dict(hitch_height="0.5"), "hitch_height"),
    (W.compute_rearward_overturn, dict(slope=float("nan")), "slope"),
    (W.compute_ride, dict(stiffness_scale=0), "stiffness_scale"),
    (W.compute_ride, dict(stiffness_scale=1e-300), "stiffness_scale"),
    (W.compute_ride, dict(damping=-1), "damping"),
    (W.compute_ride, dict(travel_speed=True), "travel_speed"),
    (W.compute_handling, dict(rear_stiffness_scale=0), "rear_stiffness_scale"),
    (W.compute_handling, dict(steer_angle=1e-300), "steer_angle"),
    (W.compute_handling, dict(duration=1e30), "duration"),
    (W.compute_handling, dict(yaw_inertia="yaw"), "yaw_inertia"),
    (W.compute_lateral_overturn, dict(loader="no"), "loader"),
    (W.compute_lateral_overturn, dict(turn_radius=[7.0]), "turn_radius"),
    (W.compute_lateral_overturn, dict(loader_spec=None), "loader_spec"),
    (W.compute_ballast, dict(front_mass=None), "front_mass"),
    (W.compute_ballast, dict(rear_mass=-1.0), "rear_mass"),
    (W.compute_ballast, dict(drawbar_pull=1e300), "drawbar_pull"),
    (W.compute_ballast, dict(gear=7.0), "gear"),
]


@pytest.mark.parametrize("fn, kw, name", REFUSED, ids=[f"{f.__name__}-{k}" for f, k, _ in REFUSED])
def test_apps_name_the_callers_parameter(fn, kw, name):
    with pytest.raises(InputError) as err:
        fn(**kw)
    assert str(err.value).startswith(f"{name} = "), str(err.value)


@pytest.mark.parametrize(
    "fn",
    [
        W.compute_operating_point,
        W.compute_rearward_overturn,
        W.compute_ride,
        W.compute_handling,
        W.compute_lateral_overturn,
        W.compute_ballast,
    ],
)
@pytest.mark.parametrize("bad", ["abc", {}, 1.0, T2.front])
def test_apps_refuse_what_is_not_a_tractor(fn, bad):
    with pytest.raises(InputError, match="^tractor = .* must be a Tractor"):
        fn(tractor=bad)


@pytest.mark.parametrize(
    "name", ["operating_point", "rearward_overturn", "ride", "handling", "lateral_overturn"]
)
def test_app_constructors_refuse_what_is_not_a_tractor(name):
    with pytest.raises(InputError, match="^tractor = "):
        W.APPS[name][1](tractor="abc")


def test_handling_caches_agree_with_direct_calls():
    cf, cr = handling.axle_cornering_stiffness(T2)
    for u, d, sc in ((5.0, 0.05, 1.0), (12.0, -0.3, 0.4), (3.0, 0.5, 1.7), (5.0, 0.05, 1.0)):
        r = W.compute_handling(u, d, rear_stiffness_scale=sc)
        m = handling.bicycle_model(T2, C_af=cf, C_ar=cr * sc, yaw_inertia="pitch")
        step = handling.step_steer(m, u, d, duration=4.0, sample_rate=50.0)
        np.testing.assert_allclose(r.r_step, step.r, rtol=1e-9, atol=1e-15)
        np.testing.assert_allclose(r.gain_curve, handling.yaw_rate_gain(m, r.speeds), rtol=1e-12)
        below = r.speeds < r.critical_speed
        np.testing.assert_allclose(
            r.radius_curve[below], handling.turn_radius(m, r.speeds[below], d), rtol=1e-12
        )


def test_handling_message_does_not_change_while_dragging():
    # the on-figure text is redrawn from a cache only when it is the same string
    for kw, speeds in (
        (dict(steer_angle=20 * DEG), (5.0, 6.0, 7.0)),  # nonlinear
        (dict(steer_angle=30 * DEG), (6.0, 6.5, 7.0)),  # overturn
        (dict(steer_angle=0.05, rear_stiffness_scale=0.3), (13.0, 15.0, 17.0)),  # yaw
    ):
        words = {W.compute_handling(u, **kw).message for u in speeds}
        assert len(words) == 1 and None not in words, words
