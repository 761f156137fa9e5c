"""Cross-checks of tractorlib.stability (sections 14.6 and 14.9) by independent routes:
simulation versus the energy integral, free-body vector moments versus the printed
equations, and 3-D cross products versus the closed-form overturn speed."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st_
from scipy.optimize import brentq

from tractorlib import load_tractor
from tractorlib import stability as st
from tractorlib.measurement import Part
from tractorlib.tractor import Hitch

DEG = math.pi / 180


@pytest.fixture(scope="module")
def tractor():
    return load_tractor()


# ------------------------------------------------------------------ helpers (independent)
def _bisect_critical_rate(tractor, theta0, slope, lo=0.05, hi=8.0, rel=1e-10):
    """Smallest initial pitch rate for which the simulation reaches static instability."""

    def outcome(w):
        r = st.simulate_rearward_pitch(
            tractor, theta0, w, slope, t_max=200.0, points=2, rtol=1e-12, atol=1e-14
        )
        assert r.outcome in ("overturns", "recovers"), (w, r.outcome)
        return r.outcome

    assert outcome(lo) == "recovers" and outcome(hi) == "overturns"
    while (hi - lo) > rel * hi:
        mid = 0.5 * (lo + hi)
        if outcome(mid) == "overturns":
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def _chassis_geometry(tractor):
    c = tractor.chassis
    return c.mass, c.x, c.z, c.inertia + c.mass * (c.x**2 + c.z**2)


def _cross2(r, f):
    """z-component of r x f in a side view with x forward, y up (counter-clockwise +)."""
    return r[0] * f[1] - r[1] * f[0]


def _rot(theta, vec):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([c * vec[0] - s * vec[1], s * vec[0] + c * vec[1]])


# ------------------------------------------------------------------ rearward overturn
@pytest.mark.parametrize("theta0_deg, slope_deg", [(20.0, 15.0), (0.0, 0.0), (40.0, -10.0)])
def test_critical_rate_equals_simulated_threshold(tractor, theta0_deg, slope_deg):
    theta0, slope = theta0_deg * DEG, slope_deg * DEG
    simulated = _bisect_critical_rate(tractor, theta0, slope)
    formula = st.critical_pitch_rate(tractor, theta0, slope)
    assert simulated == pytest.approx(formula, rel=1e-6)


def test_energy_conserved_along_free_rotation(tractor):
    slope = 15 * DEG
    res = st.simulate_rearward_pitch(
        tractor, 20 * DEG, 1.25, slope, points=400, rtol=1e-11, atol=1e-13
    )
    assert res.outcome == "recovers"
    m, x, z, i_axle = _chassis_geometry(tractor)
    w_c = m * tractor.gravity
    # CG height above the axle, measured vertically (the slope tilts the body datum)
    height = math.hypot(x, z) * np.sin(math.atan2(z, x) + slope + res.theta)
    energy = 0.5 * i_axle * res.theta_dot**2 + w_c * height
    scale = w_c * math.hypot(x, z)
    assert np.ptp(energy) / scale < 1e-8
    lib = st.chassis_pivot(tractor).energy(res.theta, res.theta_dot, slope)
    assert np.allclose(lib, energy, rtol=1e-12)
    # the motion really did exchange energy (the test is not trivially satisfied)
    assert np.ptp(0.5 * i_axle * res.theta_dot**2) / scale > 1e-2


def test_torque_phase_obeys_work_energy(tractor):
    """Clutch engaged from rest at theta = 0 until 20 deg, then free: work of T_r at declutch."""
    slope, torque, release = 15 * DEG, 1.25e5, 20 * DEG
    res = st.simulate_rearward_pitch(
        tractor, 0.0, 0.0, slope, axle_torque=torque, declutch_angle=release, rtol=1e-11, atol=1e-13
    )
    assert res.declutch_time is not None
    k = int(np.argmin(np.abs(res.t - res.declutch_time)))
    assert res.theta[k] == pytest.approx(release, rel=1e-9)
    m, x, z, i_axle = _chassis_geometry(tractor)
    h1c, th1c = math.hypot(x, z), math.atan2(z, x)
    work = torque * release - m * tractor.gravity * h1c * (
        math.sin(th1c + slope + release) - math.sin(th1c + slope)
    )
    assert 0.5 * i_axle * res.theta_dot[k] ** 2 == pytest.approx(work, rel=1e-8)
    # after declutch the rotation is free: the verdict must agree with eq. 14.29
    crit = st.critical_pitch_rate(tractor, release, slope)
    assert res.outcome == ("overturns" if res.theta_dot[k] > crit else "recovers")


def test_torque_sizes_give_both_outcomes(tractor):
    """Small clutch torque: the front falls back; large: the tractor goes over."""
    slope, release = 15 * DEG, 20 * DEG
    outcomes = {}
    for torque in (1.15e5, 2.5e5):
        r = st.simulate_rearward_pitch(
            tractor, 0.0, 0.0, slope, axle_torque=torque, declutch_angle=release
        )
        outcomes[torque] = r.outcome
    assert outcomes == {1.15e5: "recovers", 2.5e5: "overturns"}


def test_simulation_history_ends_at_event(tractor):
    res = st.simulate_rearward_pitch(tractor, 20 * DEG, 1.6, 15 * DEG, points=50)
    assert res.outcome == "overturns"
    assert np.all(np.diff(res.t) > 0)
    assert res.t[-1] == pytest.approx(res.event_time)
    assert res.theta[-1] == pytest.approx(res.theta_static, abs=1e-8)
    back = st.simulate_rearward_pitch(tractor, 20 * DEG, 0.5, 15 * DEG, points=50)
    assert back.outcome == "recovers" and back.theta[-1] == pytest.approx(0.0, abs=1e-8)
    assert back.theta_max < back.theta_static


@pytest.mark.parametrize(
    "theta_deg, slope_deg, pull, alpha_deg, torque, xa, za",
    [
        (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        (12.0, 8.0, 30e3, 15.0, 4e4, 0.7, -1.2),
        (35.0, -5.0, 60e3, -10.0, -2e4, -0.3, 2.0),
    ],
)
def test_pitch_acceleration_matches_free_body(
    tractor, theta_deg, slope_deg, pull, alpha_deg, torque, xa, za
):
    """Eq. 14.26 against moments of force vectors about the axle (x forward, y up)."""
    theta, beta, alpha = theta_deg * DEG, slope_deg * DEG, alpha_deg * DEG
    m, x, z, i_axle = _chassis_geometry(tractor)
    g = tractor.gravity
    r_cg = _rot(theta, (x, z))
    weight = np.array([-m * g * math.sin(beta), -m * g * math.cos(beta)])
    r_hitch = _rot(theta, (-tractor.hitch.behind, -tractor.hitch.below))
    drawbar = np.array([-pull * math.cos(alpha), -pull * math.sin(alpha)])
    inertia = -m * np.array([xa, -za])  # D'Alembert force of the axle's acceleration
    moment = torque + _cross2(r_cg, weight) + _cross2(r_hitch, drawbar) + _cross2(r_cg, inertia)
    got = st.chassis_pitch_acceleration(tractor, theta, beta, pull, alpha, torque, xa, za)
    assert got == pytest.approx(moment / i_axle, rel=1e-12, abs=1e-12)


def test_hitch_matters_only_with_a_drawbar_load(tractor):
    low = tractor.with_hitch(Hitch(0.907, 0.337))
    high = tractor.with_hitch(Hitch(0.907, 0.037))
    assert st.chassis_pitch_acceleration(low, 0.2) == st.chassis_pitch_acceleration(high, 0.2)
    # a lower hitch gives the pull a longer arm below the axle: less nose-up moment
    assert st.chassis_pitch_acceleration(
        low, 0.2, drawbar_force=50e3
    ) < st.chassis_pitch_acceleration(high, 0.2, drawbar_force=50e3)


def test_acceleration_zero_at_static_instability(tractor):
    slopes = np.radians([-20.0, 0.0, 15.0, 30.0])
    ths = st.static_instability_angle(tractor, slopes)
    acc = st.chassis_pitch_acceleration(tractor, ths, slopes)
    assert np.allclose(acc, 0.0, atol=1e-12)
    # just below it gravity pulls the nose down, just above it over
    assert np.all(st.chassis_pitch_acceleration(tractor, ths - 1e-3, slopes) < 0)
    assert np.all(st.chassis_pitch_acceleration(tractor, ths + 1e-3, slopes) > 0)
    assert np.all(st.critical_pitch_rate(tractor, ths, slopes) == 0.0)


def test_critical_rate_broadcasts(tractor):
    thetas = np.radians([0.0, 10.0, 20.0, 30.0])[:, None]
    slopes = np.radians([0.0, 10.0, 20.0])[None, :]
    grid = st.critical_pitch_rate(tractor, thetas, slopes)
    assert grid.shape == (4, 3)
    for i in range(4):
        for j in range(3):
            assert grid[i, j] == st.critical_pitch_rate(
                tractor, float(thetas[i, 0]), float(slopes[0, j])
            )
    # rate falls as the tractor approaches the balance point or the slope steepens
    assert np.all(np.diff(grid, axis=0) < 0) and np.all(np.diff(grid, axis=1) < 0)


def test_problem_14_8_simulation_agrees(tractor):
    """At 1.6 rad/s (> 1.31) the free rotation from 20 deg goes over on the 15 deg slope."""
    res = st.simulate_rearward_pitch(tractor, 20 * DEG, 1.6, 15 * DEG)
    assert res.overturns
    crit = st.critical_pitch_rate(tractor, 20 * DEG, 15 * DEG)
    just_under = st.simulate_rearward_pitch(tractor, 20 * DEG, 0.999 * crit, 15 * DEG)
    assert just_under.outcome == "recovers"


# ------------------------------------------------------------------ lateral overturn
def _vector_moment(x, y, z, weight, speed, radius, axis, gravity):
    """Moment about the tipping axis (toward tipping) from 3-D cross products, N m."""
    r_cg = np.array([x, y, -z])  # k points down; CG above the ground
    contact_front = np.array([axis.wheelbase, axis.y1, 0.0])
    unit = contact_front / np.linalg.norm(contact_front)
    mass = weight / gravity
    inertia_force = np.array([0.0, -mass * speed**2 / radius, 0.0])  # outward, to the left
    weight_force = np.array([0.0, 0.0, weight])
    # moment of a force about an axis: (r x F) . l, with r from any point on the axis
    return -(
        np.dot(np.cross(r_cg, inertia_force), unit) + np.dot(np.cross(r_cg, weight_force), unit)
    )


@pytest.mark.parametrize(
    "loader", [None, st.FrontLoader(9000.0, 2.0, 1.75), st.FrontLoader(2500.0, 1.5, 0.9)]
)
@pytest.mark.parametrize("radius", [3.0, 7.0, 15.0])
def test_overturn_speed_equals_vector_moment_zero(tractor, loader, radius):
    cg = st.lateral_cg(tractor, loader)
    axis = st.tipping_axis(tractor.wheelbase, tractor.front_tread, tractor.rear_tread)

    def m(u):
        return _vector_moment(cg.x, cg.y, cg.z, cg.weight, u, radius, axis, tractor.gravity)

    assert m(0.0) < 0 < m(50.0)
    root = brentq(m, 0.0, 50.0, xtol=1e-14, rtol=1e-15)
    assert st.overturn_speed(tractor, radius, loader) == pytest.approx(root, rel=1e-9)
    # and the library's tipping moment equals the vector moment at other speeds
    for u in (0.0, 0.5 * root, 1.3 * root):
        assert st.tipping_moment(tractor, u, radius, loader) == pytest.approx(
            m(u), rel=1e-9, abs=1e-6
        )


@settings(max_examples=200, deadline=None)
@given(
    big_l=st_.floats(0.5, 5.0),
    frac_y1=st_.floats(0.0, 0.49),
    fx=st_.floats(0.01, 0.99),
    fy=st_.floats(0.01, 0.99),
)
def test_arm_equals_closed_form(big_l, frac_y1, fx, fy):
    tread = 2.0
    y1 = frac_y1 * tread
    axis = st.TippingAxis(big_l, y1)
    x = fx * big_l
    lo, hi = x * y1 / big_l, tread - x * y1 / big_l  # inside the support triangle
    y = lo + fy * (hi - lo)
    expected = abs(x * y1 - y * big_l) / math.hypot(big_l, y1)
    assert axis.arm(x, y) == pytest.approx(expected, rel=1e-9, abs=1e-12)
    assert axis.side(x, y) == pytest.approx(expected, rel=1e-9, abs=1e-12)


def test_lateral_cg_is_weighted_mean(tractor):
    loader = st.FrontLoader(9000.0, 2.0, 1.75)
    cg = st.lateral_cg(tractor, loader)
    w = tractor.weight
    assert cg.weight == pytest.approx(w + 9000.0)
    assert cg.x == pytest.approx((w * tractor.cg_ahead + 9000.0 * 2.0) / (w + 9000.0))
    assert cg.z == pytest.approx(
        tractor.r_r + (w * tractor.cg_height + 9000.0 * 1.75) / (w + 9000.0)
    )
    assert cg.y == pytest.approx(tractor.rear_tread / 2)


def test_overturn_speed_vectorised_and_scales_with_root_radius(tractor):
    radii = np.array([2.0, 4.0, 8.0, 16.0])
    us = st.overturn_speed(tractor, radii)
    assert us.shape == radii.shape
    assert np.allclose(us / np.sqrt(radii), us[0] / math.sqrt(radii[0]), rtol=1e-12)
    for r, u in zip(radii, us):
        assert u == st.overturn_speed(tractor, float(r))


def test_lateral_overturn_result_consistent(tractor):
    speeds = np.array([[4.0], [6.2], [8.0]])
    radii = np.array([[5.0, 7.0, 12.0]])
    res = st.lateral_overturn(tractor, speeds, radii)
    assert res.in_danger.shape == (3, 3)
    assert np.array_equal(res.in_danger, np.asarray(res.moment) >= 0)
    assert np.array_equal(res.status == "overturn", res.in_danger)
    assert np.allclose(res.speed_margin, res.overturn_speed - speeds)


def test_loader_lowers_overturn_speed_and_raised_cg_too(tractor):
    base = st.overturn_speed(tractor, 7.0)
    raised = st.overturn_speed(tractor, 7.0, st.FrontLoader(9000.0, 2.0, 1.75))
    lowered = st.overturn_speed(tractor, 7.0, st.FrontLoader(9000.0, 2.0, -0.5))
    assert raised < base
    # the same loader carried low moves the CG down: the tractor is more stable than with it raised
    assert lowered > raised


def test_wide_front_is_more_stable(tractor):
    narrow = st.overturn_speed(tractor, 7.0)
    wide = st.overturn_speed(tractor.replace(front_tread=2.0), 7.0)
    single = st.overturn_speed(tractor.replace(front_tread=0.1), 7.0)
    assert single < narrow < wide
    # a four-wheel layout (equal treads): the axis is the left side, A = tread/2, gamma = 0
    cg = st.lateral_cg(tractor)
    g = tractor.gravity
    assert wide == pytest.approx(math.sqrt(g * (tractor.rear_tread / 2) * 7.0 / cg.z), rel=1e-12)


def test_chassis_pivot_consistent_with_tractor(tractor):
    c = st.chassis_pivot(tractor)
    # problem 14.3(a): the chassis CG lies on the axle-to-tractor-CG line
    assert c.theta1c == pytest.approx(tractor.theta1t, rel=1e-12)
    whole = Part(tractor.mass, tractor.cg_ahead, tractor.cg_height)
    assert c.mass * c.h1c == pytest.approx(whole.mass * tractor.h1t, rel=1e-12)


def test_front_that_never_lifts_recovers_at_once(tractor):
    # gravity's nose-down moment at theta = 0 exceeds this clutch torque on level ground
    res = st.simulate_rearward_pitch(tractor, 0.0, 0.0, 0.0, axle_torque=1.0e5, declutch_angle=0.3)
    assert res.outcome == "recovers" and res.event_time == 0.0
    assert res.t.shape == (1,) and res.theta_max == 0.0


def test_plot_returns_artists(tractor):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    res = st.simulate_rearward_pitch(
        tractor, 0.0, 0.0, 15 * DEG, axle_torque=2.5e5, declutch_angle=20 * DEG
    )
    fig, ax = plt.subplots()
    artists = res.plot(ax)
    assert len(artists) == 3  # history, instability line, declutch line
    assert np.allclose(artists[0].get_ydata(), np.degrees(res.theta))
    plt.close(fig)


# ------------------------------------------------------------ result vocabulary
def test_rearward_status_words_with_derived_outcome(tractor):
    from tractorlib.errors import OverturnError, PhysicalLimitError

    over = st.simulate_rearward_pitch(tractor, 20 * DEG, 1.6, 15 * DEG)
    back = st.simulate_rearward_pitch(tractor, 20 * DEG, 1.2, 15 * DEG)
    stuck = st.simulate_rearward_pitch(tractor, 20 * DEG, 1.2, 15 * DEG, t_max=0.1)
    assert (over.status, over.outcome, over.overturns, over.ok) == (
        "overturn",
        "overturns",
        True,
        False,
    )
    assert (back.status, back.outcome, back.overturns, back.ok) == ("ok", "recovers", False, True)
    assert (stuck.status, stuck.outcome, stuck.ok) == ("undetermined", "undetermined", False)
    assert back.raise_for_status() is back
    with pytest.raises(OverturnError):
        over.raise_for_status()
    with pytest.raises(PhysicalLimitError, match="simulation ended"):
        stuck.raise_for_status()
    text = repr(over)
    assert text.startswith("RearwardPitchResult(status='overturn'") and "\n" not in text
    assert len(text) < 200 and "<table>" in over._repr_html_()


def test_lateral_status_words_with_derived_in_danger(tractor):
    from tractorlib.errors import OverturnError

    loader = st.FrontLoader(9000.0, 2.0, 1.75)
    safe = st.lateral_overturn(tractor, 6.2, 7.0)
    tips = st.lateral_overturn(tractor, 6.2, 7.0, loader)
    assert (safe.status, safe.ok, safe.in_danger) == ("ok", True, False)
    assert (tips.status, tips.ok, tips.in_danger) == ("overturn", False, True)
    with pytest.raises(OverturnError):
        tips.raise_for_status()
    sweep = st.lateral_overturn(tractor, np.array([4.0, 8.0]), 7.0)
    assert sweep.ok.tolist() == [True, False] and sweep.in_danger.tolist() == [False, True]
    for obj in (safe, st.lateral_cg(tractor), st.chassis_pivot(tractor)):
        assert "\n" not in repr(obj) and len(repr(obj)) < 200
        assert "<table>" in obj._repr_html_()


def test_stability_reexports_both_modules():
    from tractorlib import lateral, rearward

    for module in (rearward, lateral):
        for name in module.__all__:
            assert getattr(st, name) is getattr(module, name), name


def test_critical_rate_curves_stop_at_static_instability(tractor):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from tractorlib import plotting

    lines = plotting.critical_rate_curves(tractor, [0.0, 15 * DEG])
    for ln, beta in zip(lines, (0.0, 15 * DEG)):
        x, y = ln.get_xdata(), ln.get_ydata()
        assert x[-1] == pytest.approx(math.degrees(st.static_instability_angle(tractor, beta)))
        assert y[-1] == pytest.approx(0.0, abs=1e-6)
    ax = lines[0].axes
    assert "(deg)" in ax.get_xlabel() and "(rad/s)" in ax.get_ylabel()
    plt.close("all")
