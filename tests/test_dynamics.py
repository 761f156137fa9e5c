"""Tests of tractorlib.dynamics: the simulated planar equations of motion (section 14.3).

Each test compares the simulation with an independent result: the static operating point
of 14.4--14.5 (tractorlib.statics), the linear bounce--pitch frequencies of 14.44
(tractorlib.ride and the K1..K8 of EQUATIONS.md section 8 computed here), conservation of
energy, and the overturn criterion 14.29 of problem 14.8.
"""

import dataclasses
import math

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest
from scipy.optimize import least_squares

from tractorlib import dynamics, load_tractor, ride, statics, traction
from tractorlib.errors import InputError
from tractorlib.units import rpm

ALPHA = math.radians(15)


@pytest.fixture(scope="module")
def tractor():
    return load_tractor()


# ------------------------------------------------------------- steady state vs statics
# The rigid statics take theta = 0; on its tyres the tractor pitches nose-up under the pull
# (0.6 deg on level ground, 0.9 deg on the 10 deg slope), which shifts the reactions by
# ~0.3 % (level) and ~0.5 % (slope). Hence 0.5 % on level ground, 1 % on the slope.
STEADY = [("2wd", 0.0, 5e-3), ("4wd", 0.0, 5e-3), ("2wd", 10.0, 1e-2), ("4wd", 10.0, 1e-2)]


@pytest.mark.parametrize("drive,slope_deg,rel", STEADY)
def test_constant_pull_settles_to_static_operating_point(tractor, drive, slope_deg, rel):
    t = tractor.four_wheel_drive() if drive == "4wd" else tractor
    beta = math.radians(slope_deg)
    run = dynamics.constant_pull(t, 30e3, gear=7, drawbar_angle=ALPHA, slope=beta, duration=20)
    op = statics.operating_point(t, 30e3, 7, slope=beta, drawbar_angle=ALPHA, cone_index=1750e3)
    assert run.status == "ok" and op.status == "ok"
    # settled: the last two seconds vary by less than 1e-4 relative
    tail = run.t > run.t[-1] - 2.0
    for name in ("travel_speed", "R_f", "s_r"):
        x = run[name][tail]
        assert np.ptp(x) <= 1e-4 * abs(x.mean()), name
    names = ["R_f", "R_r", "TF_f", "TF_r", "F_r", "s_r", "travel_speed", "engine_speed"]
    if drive == "4wd":
        names += ["F_f", "s_f"]
    for name in names:
        assert run.final(name) == pytest.approx(getattr(op, name), rel=rel), name
    if drive == "2wd":
        assert run.final("F_f") == 0.0 and run.final("s_f") == 0.0


def test_steady_state_reactions_never_negative_and_drive_balanced(tractor):
    run = dynamics.constant_pull(tractor.four_wheel_drive(), 30e3, gear=7, drawbar_angle=ALPHA)
    m = run.model
    # 14.23 at the end: axle torque = F_r r_r + (G_r/G_f) F_f r_f
    lhs = run.final("axle_torque")
    rhs = run.final("F_r") * tractor.r_r + m.rho * run.final("F_f") * tractor.r_f
    assert lhs == pytest.approx(rhs, rel=1e-4)
    # the front wheel turns at G_r/G_f times the rear wheel (mechanical 4WD)
    assert run.final("phi_wf") == pytest.approx(run.final("phi_w") / 0.759, rel=1e-9)


def test_inline_traction_equals_traction_module(tractor):
    m = dynamics.PlanarModel(tractor)
    tire = tractor.rear.tire
    for load_axle in (20e3, 55e3, 90e3):
        for s in (0.0, 0.05, 0.3):
            w = load_axle / 4
            dl = tire.deflection(w)
            bn = traction.mobility_number(
                1750e3, tire.section_width, tire.overall_diameter, w, dl, tire.section_height
            )
            F, TF = m.rear.traction(load_axle, s, 1.0, True)
            assert F == pytest.approx(4 * w * traction.gross_traction_ratio(bn, s), rel=1e-12)
            assert TF == pytest.approx(4 * w * traction.motion_resistance_ratio(bn, s), rel=1e-12)
    # braking mirrors the slip-dependent part; a tyre off the ground has no forces
    Fp, TFp = m.rear.traction(50e3, 0.1, 1.0, True)
    Fm, TFm = m.rear.traction(50e3, -0.1, 1.0, True)
    mu0 = tire.coefficients.mu0 * 50e3
    assert Fm - mu0 == pytest.approx(-(Fp - mu0)) and TFm == pytest.approx(TFp)
    assert m.rear.traction(0.0, 0.2, 1.0, True) == (0.0, 0.0)


# ------------------------------------------------------------- ride frequencies (14.44)
def _frequencies_14_44(t):
    """omega from K3, K4, K7, K8 of EQUATIONS.md sec. 8, per-tyre rates x tyre count."""
    R_fs, R_rs = t.static_axle_loads
    K_f = t.front.tires * t.front.tire.spring_rate(R_fs / t.front.tires)
    K_r = t.rear.tires * t.rear.tire.spring_rate(R_rs / t.rear.tires)
    a1, a2 = t.cg_ahead, t.wheelbase - t.cg_ahead
    b1, b2 = t.cg_height, t.cg_height + t.r_r - t.r_f
    m, i = t.mass, t.pitch_inertia
    k3, k4 = (K_f + K_r) / m, (K_r * a1 - K_f * a2) / m
    k7 = (K_r * a1 - K_f * a2) / i
    k8 = (K_f * a2**2 + K_r * a1**2 - R_fs * b2 - R_rs * b1) / i
    disc = math.sqrt((k3 + k8) ** 2 - 4 * (k3 * k8 - k4 * k7))
    return np.sqrt([(k3 + k8 - disc) / 2, (k3 + k8 + disc) / 2]) / (2 * math.pi)


def _fit_two_modes(t, signals):
    """Least-squares fit of two shared frequencies to the given zero-mean signals,
    started from the two largest FFT peaks."""
    dt = t[1] - t[0]
    spec = 0.0
    for s in signals:
        spec = spec + np.abs(np.fft.rfft((s - s.mean()) * np.hanning(s.size), 8 * s.size))
    fr = np.fft.rfftfreq(8 * t.size, dt)
    peaks = [k for k in range(1, spec.size - 1) if spec[k] > spec[k - 1] and spec[k] >= spec[k + 1]]
    peaks = sorted(sorted(peaks, key=lambda k: -spec[k])[:2])
    f0 = [fr[k] for k in peaks]

    def resid(p):
        out = []
        for j, s in enumerate(signals):
            c = p[2 + 5 * j : 7 + 5 * j]
            mdl = (
                c[0]
                + c[1] * np.cos(2 * np.pi * p[0] * t)
                + c[2] * np.sin(2 * np.pi * p[0] * t)
                + c[3] * np.cos(2 * np.pi * p[1] * t)
                + c[4] * np.sin(2 * np.pi * p[1] * t)
            )
            out.append((mdl - s) / np.std(s))
        return np.concatenate(out)

    p0 = np.concatenate([f0] + [[s.mean(), 0, 0, 0, 0] for s in signals])
    return np.sort(least_squares(resid, p0).x[:2]), np.array(f0)


@pytest.mark.parametrize("tire_model", ["nonlinear", "linear"])
def test_bump_response_frequencies_match_14_44(tractor, tire_model):
    bump = dynamics.Bump(start=0.5, length=0.3, height=0.003)
    speed = 2.0
    run = dynamics.terrain(
        tractor, speed, bump, duration=12.0, damping_ratio=0.0, tire_model=tire_model
    )
    after = run.t > (bump.start + bump.length + tractor.wheelbase) / speed + 0.1  # both axles past
    tt = run.t[after] - run.t[after][0]
    fit, fft_peaks = _fit_two_modes(tt, [run["z_w"][after], run["theta"][after]])
    expected = _frequencies_14_44(tractor)
    lib = np.sort(ride.natural_frequencies(tractor).frequency)
    assert lib == pytest.approx(expected, rel=1e-9)
    assert fft_peaks == pytest.approx(expected, rel=0.02)  # zero-padded FFT peaks (within 2 %)
    assert fit == pytest.approx(expected, rel=0.02)
    assert fit == pytest.approx(expected, rel=2e-3)  # what it actually achieves


def test_terrain_keeps_cg_speed_constant(tractor):
    run = dynamics.terrain(tractor, 3.0, dynamics.RoughProfile(rms=0.02, seed=3), duration=8.0)
    m = run.model
    th = run.states[2]
    xd, thd = run.states[4], run.states[6]
    _, dZc = m._offset((m.a_c, m.b_c), np.cos(th), np.sin(th))
    cg_speed = (m.m_c * (xd + dZc * thd) + m.m_w * xd) / m.m_t
    assert np.max(np.abs(cg_speed - 3.0)) < 1e-6
    assert run["R_f"].min() >= 0.0 and run["R_r"].min() >= 0.0
    assert np.std(run["theta"]) > 1e-4  # the field does excite pitch


# ------------------------------------------------------------------ energy conservation
@pytest.mark.parametrize("tire_model", ["nonlinear", "linear"])
def test_energy_conserved_without_damping_traction_drawbar(tractor, tire_model):
    m = dynamics.PlanarModel(
        tractor, traction=False, damping_ratio=0.0, tire_model=tire_model, mode="free", clutch=False
    )
    y_rest = m.static_state()
    e_rest = m.energy(y_rest)
    y0 = m.static_state(speed=1.5)
    y0[1] += 0.01  # 10 mm bounce
    y0[2] += 0.01  # 0.57 deg pitch
    y0[7] += 0.3  # extra wheel spin relative to the chassis
    run = m.simulate(
        10.0, y0, method="DOP853", rtol=1e-11, atol=np.full(8, 1e-12), stop_at_overturn=False
    )
    e = np.array([m.energy(run.states[:, i]) for i in range(run.t.size)])
    e_in = e[0] - e_rest  # the energy put into the motion
    assert e_in > 1e3
    assert np.max(np.abs(e - e[0])) / e_in < 1e-6
    assert np.ptp(run["theta"]) > 0.015  # it did vibrate


def test_damping_dissipates_energy(tractor):
    m = dynamics.PlanarModel(tractor, traction=False, damping_ratio=0.1, mode="free", clutch=False)
    y0 = m.static_state()
    y0[1] += 0.01
    run = m.simulate(5.0, y0, stop_at_overturn=False, rtol=1e-9)
    e = np.array([m.energy(run.states[:, i]) for i in range(run.t.size)]) - m.energy(
        m.static_state()
    )
    assert e[-1] < 0.01 * e[0]
    assert np.all(np.diff(e) <= 1e-6 * e[0])


# ------------------------------------------------------------- rearward overturn (14.8)
def _critical_rate_14_29(t, theta_s, beta):
    c = t.chassis
    h1c, th1c = math.hypot(c.x, c.z), math.atan2(c.z, c.x)
    w_c = c.mass * t.gravity
    return math.sqrt(
        2 * w_c * h1c * (1 - math.sin(th1c + beta + theta_s)) / (c.inertia + c.mass * h1c**2)
    )


def test_critical_rate_is_the_books_answer(tractor):
    crit = _critical_rate_14_29(tractor, math.radians(20), math.radians(15))
    assert round(crit, 2) == 1.31  # printed answer of problem 14.8


@pytest.mark.parametrize("factor", [0.97, 1.03])
def test_post_chained_declutched_overturns_iff_above_14_29(tractor, factor):
    crit = _critical_rate_14_29(tractor, math.radians(20), math.radians(15))
    run = dynamics.post_chained(tractor, initial_pitch_rate=factor * crit, duration=8.0)
    if factor > 1:
        assert run.overturned
    else:
        assert not run.overturned
        assert run["theta"].max() < run.model.overturn_angle()
        after = run.t > run.t[np.argmax(run["theta"])]
        assert run["R_f"][after].max() > 0  # fell back onto its front wheels


def test_post_chained_book_rate_overturns(tractor):
    assert dynamics.post_chained(tractor, initial_pitch_rate=1.6).overturned


def test_post_chained_with_clutch_engaged_consistent_with_14_29(tractor):
    crit = _critical_rate_14_29(tractor, math.radians(20), math.radians(15))
    outcomes = set()
    for n in (2150, 1800, 1200, 1000):
        run = dynamics.post_chained(tractor, engine_speed=n * rpm)
        rate = run.events["declutch_pitch_rate"]
        assert run.events["declutch_time"] > 0
        assert run.overturned == (rate > crit), n
        outcomes.add(run.overturned)
        # wheels held: the axle does not move
        assert np.ptp(run.states[0]) == 0 and np.ptp(run.states[1]) == 0
    assert outcomes == {True, False}


# ------------------------------------------------------------------ front lift
def test_front_lift_overturns_unless_declutched(tractor):
    hitched = tractor.with_hitch(dynamics.HIGH_HITCH)
    p_s = statics.stability_limited_pull(hitched).pull
    below = dynamics.front_lift(tractor, 0.9 * p_s, gear=3, duration=10)
    assert below.status == "ok" and below["R_f"][below.t > 3].min() > 0
    over = dynamics.front_lift(tractor, 1.1 * p_s, gear=3, duration=10)
    assert over.overturned
    assert over["R_f"].min() == 0.0  # the tyre left the ground, force never negative
    saved = dynamics.front_lift(
        tractor, 1.1 * p_s, gear=3, duration=10, declutch_angle=math.radians(10)
    )
    assert not saved.overturned
    assert saved["R_f"].min() == 0.0 and saved.final("R_f") > 0
    assert saved.final("theta") < math.radians(2)


# ------------------------------------------------------------------ result object, errors
def test_frames_and_plot(tractor):
    run = dynamics.terrain(tractor, 2.0, dynamics.Bump(1.0, 0.5, 0.05), duration=3.0)
    fr = run.frames(step=10)
    n = fr["t"].size
    for key in ("rear_axle", "front_axle", "chassis_cg", "hitch", "ground_rear", "ground_front"):
        assert fr[key].shape == (n, 2)
    # the axle spacing is the wheelbase-and-drop of the rigid chassis in every frame
    d = np.hypot(*(fr["front_axle"] - fr["rear_axle"]).T)
    assert d == pytest.approx(math.hypot(tractor.wheelbase, tractor.r_r - tractor.r_f), rel=1e-12)
    lines = run.plot(["theta", "R_f"])
    assert len(lines) == 2 and lines[0].get_xdata().size == run.t.size
    with pytest.raises(InputError):
        run.plot(["nonsense"])


def test_plot_labels_every_axis_with_its_unit(tractor):
    import matplotlib.pyplot as plt

    run = dynamics.post_chained(tractor, engine_speed=1800 * rpm)
    names = list(dynamics.CHANNELS)
    lines = run.plot(names[:10]) + run.plot(names[10:])  # at most 12 channels a figure
    for line, name in zip(lines, names):
        label = line.axes.get_ylabel()
        assert label.endswith(")") and " (" in label, (name, label)
    by_name = dict(zip(names, lines))
    assert by_name["theta"].axes.get_ylabel() == "pitch theta (deg)"
    assert by_name["R_f"].axes.get_ylabel() == "R_f (kN)"
    assert by_name["s_r"].axes.get_ylabel().endswith("(%)")
    # drawn in the unit of the label: deg and kN
    assert by_name["theta"].get_ydata() == pytest.approx(np.degrees(run["theta"]))
    assert by_name["R_f"].get_ydata() == pytest.approx(run["R_f"] / 1e3)
    assert lines[-1].axes.get_xlabel() == "time t (s)"
    # given axes are used, one per channel
    _, axes = plt.subplots(2, 1)
    assert [ln.axes for ln in run.plot(("theta", "R_f"), axes=axes)] == list(axes)
    plt.close("all")


# ------------------------------------------------------------------ one status vocabulary
def test_simulation_is_a_result_with_the_shared_status_words(tractor):
    from tractorlib.results import STATUS, Result

    ok = dynamics.constant_pull(tractor, 30e3, 7, drawbar_angle=ALPHA, duration=4.0)
    over = dynamics.post_chained(tractor, initial_pitch_rate=1.6)
    fell = dynamics.post_chained(tractor, initial_pitch_rate=1.2)
    assert isinstance(ok, Result)
    assert (ok.status, over.status, fell.status) == ("ok", "overturn", "deflection")
    assert {ok.status, over.status, fell.status} <= set(STATUS)
    assert ok.ok and not over.ok and not fell.ok
    assert over.overturned and not fell.overturned and not ok.overturned
    assert ok.raise_for_status() is ok
    from tractorlib.errors import OverturnError
    from tractorlib.results import TyreDeflectionError

    with pytest.raises(OverturnError):
        over.raise_for_status()
    # the 1.2 rad/s run falls back and bottoms its front tyres (eq. 14.29: below 1.31 rad/s)
    assert fell.events["deflection_axle"] == "front"
    assert fell.t_end == pytest.approx(fell.events["deflection_time"])
    with pytest.raises(TyreDeflectionError, match="front tyres"):
        fell.raise_for_status()
    assert "front tyres" in fell.message
    # a short repr and an HTML table
    assert repr(over) == (
        f"Simulation(status='overturn', mode='post', t_end={over.t_end:.4g} s, "
        f"theta_max={over.theta_max:.4g} rad)"
    )
    page = fell._repr_html_()
    assert page.startswith("<table>") and "deflection_axle" in page and "R_f" in page
    with pytest.raises(dataclasses.FrozenInstanceError):
        ok.status = "overturn"


def test_split_modules_keep_every_dynamics_name():
    from tractorlib import integration, planar, simulation, terrain_profiles

    assert dynamics.PlanarModel is planar.PlanarModel
    assert dynamics.Simulation is simulation.Simulation
    assert dynamics.CHANNELS is simulation.CHANNELS
    for name in ("Bump", "RoughProfile", "Implement"):
        assert getattr(dynamics, name) is getattr(terrain_profiles, name)
    for name in ("constant_pull", "front_lift", "post_chained", "terrain", "free_vibration"):
        assert callable(getattr(dynamics, name))
    assert set(simulation.CHANNEL_UNITS) == set(dynamics.CHANNELS)
    # each name is defined (and so documented) in exactly one module
    owners = {}
    for mod in (dynamics, planar, simulation, terrain_profiles, integration):
        for name in mod.__all__:
            owners.setdefault(name, []).append(mod.__name__)
    assert all(len(v) == 1 for v in owners.values()), owners


def test_bad_input_raises(tractor):
    with pytest.raises(InputError, match="mode"):
        dynamics.PlanarModel(tractor, mode="flying")
    with pytest.raises(InputError, match="tire_model"):
        dynamics.PlanarModel(tractor, tire_model="rigid")
    with pytest.raises(InputError, match="drawbar_pull"):
        dynamics.constant_pull(tractor, -1.0, gear=7)
    with pytest.raises(InputError, match="gear"):
        dynamics.PlanarModel(tractor, gear=16)
    with pytest.raises(InputError, match="throttle"):
        dynamics.PlanarModel(tractor, throttle=1.5)


def test_towed_implement_steady_state_matches_statics_at_its_draft(tractor):
    imp = dynamics.Implement(20e3, 2e3)
    m = dynamics.PlanarModel(tractor, gear=7, drawbar_pull=imp, drawbar_angle=ALPHA)
    run = m.simulate(20.0, m.static_state(1.5))
    v_end = run.final("travel_speed")
    pull = imp(0.0, v_end)
    assert run.final("P") * math.cos(ALPHA) == pytest.approx(pull, rel=1e-9)
    op = statics.operating_point(tractor, pull, 7, drawbar_angle=ALPHA)
    assert v_end == pytest.approx(op.travel_speed, rel=5e-3)
    assert run.final("R_f") == pytest.approx(op.R_f, rel=5e-3)


def test_simulate_leaves_the_model_unchanged(tractor):
    m = dynamics.PlanarModel(
        tractor,
        gear=1,
        slope=math.radians(15),
        engine_speed=1800 * rpm,
        mode="post",
        traction=False,
    )
    a = m.simulate(3.0, declutch_angle=math.radians(20))
    b = m.simulate(3.0, declutch_angle=math.radians(20))
    assert m.clutch and a.events == b.events and np.array_equal(a["theta"], b["theta"])
    assert a["clutch"][0] == 1.0 and a["clutch"][-1] == 0.0
