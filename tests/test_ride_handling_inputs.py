"""Bad inputs to tractorlib.ride and tractorlib.handling: each raises InputError naming the
parameter and its valid range."""

import numpy as np
import pytest

from tractorlib import handling as hd
from tractorlib import load_tractor, ride
from tractorlib.errors import InputError

T = load_tractor()
M = ride.ride_model(T)
B = hd.bicycle_model(T, yaw_inertia="pitch")
FLAT = lambda x: 0.0 * x  # noqa: E731
NAN = float("nan")


def ride_model_kw(**kw):
    base = dict(
        mass=1e4,
        pitch_inertia=2.8e4,
        wheelbase=2.7,
        cg_ahead=1.2,
        cg_height=0.2,
        front_drop=0.4,
        K_f=7e5,
        K_r=1.5e6,
    )
    base.update(kw)
    return ride.RideModel(**base)


def bicycle_kw(**kw):
    base = dict(mass=1e4, wheelbase=2.7, cg_ahead=1.2, C_af=3.5e5, C_ar=6.3e5, yaw_inertia=2.8e4)
    base.update(kw)
    return hd.BicycleModel(**base)


# (id, call, parameter name, a fragment of the valid range in the message)
CASES = [
    # --- handling
    ("bicycle_speed_zero", lambda: hd.state_matrices(B, 0.0), "speed", "0.001 <= speed <= 1000"),
    (
        "bicycle_speed_negative_in_sweep",
        lambda: hd.eigenvalues(B, np.array([5.0, -1.0])),
        "speed",
        "0.001 <= speed",
    ),
    ("step_steer_speed_negative", lambda: hd.step_steer(B, -3.0, 0.05), "speed", "0.001 <= speed"),
    ("cornering_stiffness_zero_front", lambda: bicycle_kw(C_af=0.0), "C_af", "1 <= C_af <= 1e+10"),
    (
        "cornering_stiffness_zero_rear",
        lambda: hd.bicycle_model(T, C_ar=0.0),
        "C_ar",
        "1 <= C_ar <= 1e+10",
    ),
    ("cornering_stiffness_nan", lambda: bicycle_kw(C_ar=NAN), "C_ar", "finite"),
    (
        "yaw_inertia_negative",
        lambda: bicycle_kw(yaw_inertia=-10.0),
        "yaw_inertia",
        "0.001 <= yaw_inertia",
    ),
    (
        "yaw_inertia_unknown_word",
        lambda: hd.bicycle_model(T, yaw_inertia="roll"),
        "yaw_inertia",
        "'pitch'",
    ),
    ("yaw_inertia_missing", lambda: hd.step_steer(T, 5.0, 0.05), "yaw_inertia", "> 0 kg m^2"),
    ("turn_radius_zero", lambda: hd.steady_state_steer(T, 5.0, 0.0), "radius", "0 < radius"),
    (
        "turn_radius_negative_in_sweep",
        lambda: hd.steady_state_steer(T, 5.0, [10.0, -2.0]),
        "radius",
        "0 < radius",
    ),
    ("ackermann_radius_negative", lambda: hd.ackermann_angle(2.675, -3.0), "radius", "0 < radius"),
    ("steady_speed_negative", lambda: hd.steady_state_steer(T, -1.0, 10.0), "speed", "0 <= speed"),
    ("steer_angle_nan", lambda: hd.step_steer(B, 5.0, NAN), "steer_angle", "finite"),
    ("steer_angle_beyond_90deg", lambda: hd.step_steer(B, 5.0, 2.0), "steer_angle", "< 1.5708"),
    ("steer_angle_zero_for_radius", lambda: hd.turn_radius(T, 5.0, 0.0), "steer_angle", "non-zero"),
    ("bicycle_cg_behind_rear_axle", lambda: bicycle_kw(cg_ahead=-0.1), "cg_ahead", "0 <"),
    (
        "bicycle_cg_ahead_of_front_axle",
        lambda: bicycle_kw(cg_ahead=2.8),
        "cg_ahead",
        "< wheelbase = 2.7",
    ),
    (
        "step_steer_duration_zero",
        lambda: hd.step_steer(B, 5.0, 0.05, duration=0.0),
        "duration",
        "0 < duration <= 600",
    ),
    (
        "step_steer_too_few_samples",
        lambda: hd.step_steer(B, 5.0, 0.05, duration=0.5, sample_rate=1.0),
        "sample_rate",
        "at least 2 samples",
    ),
    # --- ride
    (
        "spring_rate_negative",
        lambda: ride.natural_frequencies(T, K_f=-7e5),
        "K_f",
        "1 <= K_f <= 1e+10",
    ),
    (
        "spring_rate_nan_in_sweep",
        lambda: ride.natural_frequencies(T, K_r=np.array([1e6, NAN])),
        "K_r",
        "finite",
    ),
    ("spring_rate_zero_model", lambda: ride_model_kw(K_f=0.0), "K_f", "1 <= K_f"),
    ("damping_negative_model", lambda: ride.ride_model(T, C_f=-50.0), "C_f", "0 <= C_f <= 1e+08"),
    (
        "damping_negative_response",
        lambda: ride.ride_response(T, 2.0, FLAT, 5.0, damping=(0.0, -1.0)),
        "damping",
        "with 0 <= C_r",
    ),
    (
        "damping_not_a_pair",
        lambda: ride.ride_response(T, 2.0, FLAT, 5.0, damping=4e3),
        "damping",
        "a pair",
    ),
    (
        "pitch_inertia_negative",
        lambda: ride_model_kw(pitch_inertia=-5.0),
        "pitch_inertia",
        "0.001 <= pitch_inertia",
    ),
    ("mass_zero", lambda: ride_model_kw(mass=0.0), "mass", "1 <= mass <= 1e+07"),
    (
        "ride_cg_outside_wheelbase",
        lambda: ride_model_kw(cg_ahead=3.0),
        "cg_ahead",
        "< wheelbase = 2.7",
    ),
    ("ride_cg_at_rear_axle", lambda: ride_model_kw(cg_ahead=0.0), "cg_ahead", "0 <"),
    (
        "frequency_negative",
        lambda: ride.frequency_response(T, -1.0, 5.0),
        "frequency",
        "0 <= frequency <= 1000",
    ),
    (
        "frequency_nan_in_sweep",
        lambda: ride.frequency_response(T, [1.0, NAN], 5.0),
        "frequency",
        "finite",
    ),
    (
        "frequency_response_speed_zero",
        lambda: ride.frequency_response(T, 1.0, 0.0),
        "speed",
        "0 < speed <= 1000",
    ),
    ("ride_speed_zero", lambda: ride.ride_response(T, 0.0, FLAT, 5.0), "speed", "0 < speed <= 100"),
    (
        "ride_duration_zero",
        lambda: ride.ride_response(T, 2.0, FLAT, 0.0),
        "duration",
        "0 < duration <= 3600",
    ),
    (
        "ride_duration_negative",
        lambda: ride.ride_response(T, 2.0, FLAT, -1.0),
        "duration",
        "0 < duration",
    ),
    (
        "sample_rate_too_low_for_duration",
        lambda: ride.ride_response(T, 2.0, FLAT, 0.01, 50.0),
        "sample_rate",
        "at least 2 samples",
    ),
    (
        "sample_rate_below_nyquist_of_modes",
        lambda: ride.ride_response(T, 2.0, FLAT, 10.0, 4.0),
        "sample_rate",
        "> 2 x the highest natural frequency",
    ),
    (
        "sample_rate_negative",
        lambda: ride.ride_response(T, 2.0, FLAT, 10.0, -200.0),
        "sample_rate",
        "0 < sample_rate <= 10000",
    ),
    (
        "profile_too_short",
        lambda: ride.ride_response(T, 5.0, ([0.0, 10.0], [0.0, 0.0]), 10.0),
        "profile",
        "a profile covering",
    ),
    (
        "profile_not_increasing",
        lambda: ride.ride_response(T, 1.0, ([0.0, 5.0, 4.0], [0.0, 0.0, 0.0]), 1.0),
        "profile x",
        "strictly increasing",
    ),
    ("profile_not_arrays", lambda: ride.ride_response(T, 1.0, 3.0, 1.0), "profile", "callable"),
    (
        "profile_returns_nan",
        lambda: ride.ride_response(T, 1.0, lambda x: x * NAN, 1.0),
        "profile",
        "finite",
    ),
    (
        "initial_state_unknown",
        lambda: ride.ride_response(T, 1.0, FLAT, 1.0, initial="moving"),
        "initial",
        "'static'",
    ),
    (
        "mode_amplitude_zero",
        lambda: ride.mode_frames(T, amplitude=0.0),
        "amplitude",
        "0 < amplitude <= 10",
    ),
    (
        "lope_frequency_negative",
        lambda: ride.road_lope_speeds(T, [-1.0, 2.0]),
        "frequencies",
        "0 < frequencies <= 1000",
    ),
    ("not_a_model", lambda: ride.natural_frequencies("tractor"), "system", "RideModel"),
]


@pytest.mark.parametrize("call,name,fragment", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_input_raises_input_error_naming_parameter(call, name, fragment):
    with pytest.raises(InputError) as err:
        call()
    assert err.value.name == name, str(err.value)
    msg = str(err.value)
    assert msg.startswith(f"{name} = ") and "must be" in msg
    assert fragment in msg, msg


def test_input_error_is_a_value_error():
    with pytest.raises(ValueError):
        ride.frequency_response(T, -1.0, 5.0)


def test_at_least_ten_distinct_parameters_checked():
    assert len({c[2] for c in CASES}) >= 10


def test_mode_frames_phase_and_time_together_rejected():
    with pytest.raises(InputError) as err:
        ride.mode_frames(T, phase=[0.0], t=[0.0])
    assert err.value.name == "phase" and "None when t is given" in str(err.value)


def test_mode_frames_points_only_at_node_rejected():
    node = float(ride.natural_frequencies(T).node[0])
    with pytest.raises(InputError) as err:
        ride.mode_frames(T, x=[node])
    assert err.value.name == "x"
