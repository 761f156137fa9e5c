"""Hostile input to the other analyses (issue 11): stability, ride, handling, measurement,
and the drawings, plots and animations. Each call either raises the library's InputError
naming the parameter as the caller spelled it, or returns finite numbers (or a non-"ok"
status); none hangs, none leaks a foreign exception or a RuntimeWarning."""

import math
import time
import warnings

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from tractorlib import drawing, handling, load_tractor, measurement, plotting, ride  # noqa: E402
from tractorlib import stability as st  # noqa: E402
from tractorlib.errors import InputError  # noqa: E402

T = load_tractor()
RIDE = ride.ride_model(T)
BIKE = handling.bicycle_model(T, yaw_inertia="pitch")
FLAT = lambda x: 0.0 * x  # noqa: E731

# (id, call, the parameter the message must name, a fragment of the message)
CASES = [
    # --- the examples of the issue
    (
        "simulate_theta0_list",
        lambda: st.simulate_rearward_pitch(T, [0.1, 0.2], 1.0),
        "theta0",
        "a single real number",
    ),
    ("ride_model_damping_list", lambda: ride.ride_model(T, C_f=[4e3, 8e3]), "C_f", "single"),
    (
        "step_steer_duration_huge",
        lambda: handling.step_steer(T, 5.0, 0.05, duration=1e30, yaw_inertia="pitch"),
        "duration",
        "<= 600 s",
    ),
    (
        "simulate_points_huge",
        lambda: st.simulate_rearward_pitch(T, 0.3, 1.2, points=10**9),
        "points",
        "2..100000",
    ),
    (
        "energy_nan",
        lambda: st.chassis_pivot(T).energy(float("nan"), 1.0),
        "theta",
        "finite",
    ),
    (
        "eigenvalues_tiny_speed",
        lambda: handling.eigenvalues(T, 1e-300, yaw_inertia="pitch"),
        "speed",
        "0.001 <= speed",
    ),
    # --- wrong object types name the tractor (or the system)
    ("pivot_none", lambda: st.chassis_pivot(None), "tractor", "a Tractor"),
    ("overturn_ride_model", lambda: st.overturn_speed(RIDE, 7.0), "tractor", "a Tractor"),
    ("ride_model_dict", lambda: ride.ride_model({}), "tractor", "a Tractor"),
    ("spring_rates_str", lambda: ride.tire_spring_rates("t"), "tractor", "a Tractor"),
    ("frequencies_model_bike", lambda: ride.natural_frequencies(BIKE), "system", "RideModel"),
    ("handling_ride_model", lambda: handling.critical_speed(RIDE), "system", "BicycleModel"),
    ("bicycle_model_none", lambda: handling.bicycle_model(None), "tractor", "a Tractor"),
    (
        "pitch_word_needs_tractor",
        lambda: handling.eigenvalues(handling.bicycle_model(T), 5.0, "pitch"),
        "yaw_inertia",
        "Tractor",
    ),
    # --- constructors keep no lists, strings or booleans
    (
        "bicycle_mass_list",
        lambda: handling.BicycleModel([1e4], 2.7, 1.2, 3e5, 6e5),
        "mass",
        "single",
    ),
    ("bicycle_mass_str", lambda: handling.BicycleModel("1e4", 2.7, 1.2, 3e5, 6e5), "mass", "real"),
    (
        "ride_model_bool",
        lambda: ride.RideModel(1e4, 2.8e4, 2.7, 1.2, 0.2, 0.4, True, 1.5e6),
        "K_f",
        "real",
    ),
    ("part_list", lambda: measurement.Part([1.0, 2.0], 0.0, 0.0), "mass", "single"),
    ("part_inertia_huge", lambda: measurement.Part(1.0, 0.0, 0.0, 1e300), "inertia", "1e+24"),
    ("loader_str", lambda: st.FrontLoader("9000", 2.0, 1.75), "weight", "real"),
    ("axis_list", lambda: st.TippingAxis([2.675], 0.75), "wheelbase", "single"),
    ("combine_not_a_part", lambda: measurement.combine_parts((1.0, 0.0, 0.0)), "parts[0]", "Part"),
    # --- vectorised parameters: incompatible shapes name both
    (
        "pitch_acc_shapes",
        lambda: st.chassis_pitch_acceleration(T, [0.1, 0.2, 0.3], slope=[0.1, 0.2]),
        "slope",
        "theta (shape (3,))",
    ),
    (
        "weighing_shapes",
        lambda: measurement.cg_from_level_weighing([4e4, 5e4, 6e4], [5e4, 6e4], 2.675),
        "rear_axle_load",
        "front_axle_load (shape (3,))",
    ),
    (
        "spring_rate_shapes",
        lambda: ride.natural_frequencies(T, K_f=np.full(3, 7e5), K_r=np.full(2, 1.5e6)),
        "K_r",
        "K_f (shape (3,))",
    ),
    (
        "turn_shapes",
        lambda: st.lateral_overturn(T, [5.0, 6.0, 7.0], [7.0, 8.0]),
        "radius",
        "speed (shape (3,))",
    ),
    # --- bounds that keep every call short
    (
        "ride_too_many_samples",
        lambda: ride.ride_response(T, 1.0, FLAT, 3600.0, 1000.0),
        "sample_rate",
        "at most 500001 samples",
    ),
    (
        "ride_parametric_too_many",
        lambda: ride.ride_response(T, 1.0, FLAT, 60.0, 1000.0, parametric=True),
        "sample_rate",
        "at most 20001 samples",
    ),
    (
        "ride_parametric_word",
        lambda: ride.ride_response(T, 1.0, FLAT, 1.0, parametric="yes"),
        "parametric",
        "True or False",
    ),
    (
        "simulate_t_max_huge",
        lambda: st.simulate_rearward_pitch(T, 0.3, 1.2, t_max=1e30),
        "t_max",
        "<= 600",
    ),
    (
        "simulate_rtol_nan",
        lambda: st.simulate_rearward_pitch(T, 0.3, 1.2, rtol=math.nan),
        "rtol",
        "finite",
    ),
    (
        "simulate_atol_zero",
        lambda: st.simulate_rearward_pitch(T, 0.3, 1.2, atol=0.0),
        "atol",
        "1e-15",
    ),
    (
        "mode_frames_huge",
        lambda: ride.mode_frames(T, phase=np.zeros(10_000), x=np.zeros(100)),
        "x",
        "200 000",
    ),
    (
        "step_steer_rate_huge",
        lambda: handling.step_steer(BIKE, 5.0, 0.05, sample_rate=1e30),
        "sample_rate",
        "<= 10000",
    ),
    # --- drawings, plots and animations
    (
        "animate_frames_huge",
        lambda: drawing.animate_modes(T, [(1.0, -0.2)], frames=10**6),
        "frames",
        "2..1000",
    ),
    (
        "animate_interval_float",
        lambda: drawing.animate_modes(T, [(1.0, -0.2)], interval=2.5),
        "interval",
        "integer",
    ),
    ("animate_modes_none", lambda: drawing.animate_modes(T, None), "modes", "sequence"),
    ("draw_ax_str", lambda: drawing.draw_tractor("ax", T), "ax", "matplotlib Axes"),
    (
        "double_exposure_pitch_huge",
        lambda: drawing.double_exposure(T, pitch=1e30),
        "pitch",
        "6.28319",
    ),
    (
        "fbd_title_dict",
        lambda: drawing.free_body_diagram(T, {"R_f": 1e3}, title={}),
        "title",
        "text",
    ),
    ("fbd_force_str", lambda: drawing.free_body_diagram(T, {"R_f": "1e3"}), "R_f", "real"),
    ("plan_view_cg", lambda: drawing.plan_view_tipping(T, cg=(1.0,)), "cg", "pair"),
    ("plot_wrong_result", lambda: plotting.plot_step_steer(RIDE), "resp", "StepSteerResponse"),
    (
        "plot_ax_float",
        lambda: plotting.plot_rearward_pitch(st.simulate_rearward_pitch(T, 0.3, 1.2), ax=1.0),
        "ax",
        "Axes",
    ),
    (
        "curve_points_huge",
        lambda: plotting.critical_rate_curves(T, [0.0], points=10**8),
        "points",
        "2..10000",
    ),
    (
        "traction_curves_scalar",
        lambda: plotting.traction_ratio_curves(math.nan),
        "mobility_numbers",
        "finite",
    ),
]


@pytest.mark.parametrize("call, name, fragment", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_hostile_input_names_the_parameter(call, name, fragment):
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        t0 = time.perf_counter()
        with pytest.raises(InputError) as err:
            call()
        assert time.perf_counter() - t0 < 5.0
    plt.close("all")
    assert err.value.name == name, str(err.value)
    assert fragment in str(err.value), str(err.value)


def test_weighing_relations_are_vectorised_and_scalar_calls_return_floats():
    rf = np.array([44e3, 45e3])
    got = measurement.cg_from_level_weighing(rf, 55e3, 2.675)
    np.testing.assert_allclose(
        got, [measurement.cg_from_level_weighing(r, 55e3, 2.675) for r in rf]
    )
    assert isinstance(measurement.cg_from_level_weighing(44e3, 55e3, 2.675), float)
    periods = np.array([3.6, 3.694, 3.8])
    inertia = measurement.pendulum_inertia(periods, 10188.0, 2.0087, 9.806)
    one = [measurement.pendulum_inertia(p, 10188.0, 2.0087, 9.806) for p in periods]
    np.testing.assert_allclose(inertia, one, rtol=1e-15)
    heights = np.array([1.2, 1.6])
    h = measurement.cg_height_from_raised_weighing(
        1.1965, 99.9e3, 40.7e3, 2.675, 0.632, 0.846, heights
    )
    h1 = [
        measurement.cg_height_from_raised_weighing(1.1965, 99.9e3, 40.7e3, 2.675, 0.632, 0.846, n)
        for n in heights
    ]
    np.testing.assert_allclose(h, h1, rtol=1e-15)


def test_no_stable_attitude_left_means_no_nan_and_no_warning():
    """Near-singular but valid inputs come back finite (or with a non-"ok" status)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        lam = handling.eigenvalues(T, [1e-3, 1e3], yaw_inertia="pitch")
        assert np.all(np.isfinite(lam))
        e = st.chassis_pivot(T).energy([-math.pi, math.pi], [-1e3, 1e3])
        assert np.all(np.isfinite(e))
        worst = handling.BicycleModel(1.0, 0.1, 0.09, 1e10, 1.0, 1e-3)
        s = handling.step_steer(worst, 1e3, 0.05, duration=600.0, sample_rate=333.0)
        assert s.status == "yaw_unstable"  # its history leaves the numbers: NaN, by status
        ok = handling.step_steer(BIKE, 5.0, 0.05, duration=600.0, sample_rate=333.0)
        assert ok.status == "ok" and np.all(np.isfinite(ok.r))


def test_longest_runs_stay_short():
    t0 = time.perf_counter()
    st.simulate_rearward_pitch(T, 0.0, 1e3, t_max=600.0, points=100_000, rtol=1e-12, atol=1e-15)
    handling.step_steer(BIKE, 5.0, 0.05, duration=600.0, sample_rate=333.0)
    ride.ride_response(T, 1.0, FLAT, 2.0, 10000.0, parametric=True)
    assert time.perf_counter() - t0 < 10.0


def test_terrain_profile_pairs_are_a_ride_input():
    from tractorlib.terrain_profiles import Bump

    bump = Bump(start=1.0, length=0.5, height=0.05)
    r = ride.ride_response(T, 2.0, bump, 4.0, 100.0)
    ref = ride.ride_response(T, 2.0, lambda x: bump(x)[0], 4.0, 100.0)
    np.testing.assert_array_equal(r.z, ref.z)
    assert r.z_gf.min() < -0.04  # the bump passed under the front tyres


def test_road_lope_speeds_moved_but_still_in_ride():
    from tractorlib import ride_forced

    assert ride.road_lope_speeds is ride_forced.road_lope_speeds
    assert drawing.plan_view_tipping.__module__ == "tractorlib.drawing.plan_view"
