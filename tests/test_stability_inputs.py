"""Bad inputs to tractorlib.stability: each raises InputError naming the parameter and
its valid range."""

import math

import pytest

from tractorlib import load_tractor
from tractorlib import stability as st
from tractorlib.errors import InputError

DEG = math.pi / 180
T = load_tractor()
AXIS = st.TippingAxis(2.675, 0.75)

# (id, call, parameter name, a fragment of the valid range in the message)
CASES = [
    ("slope_90deg", lambda: st.critical_pitch_rate(T, 0.1, 90 * DEG), "slope", "< 1.5708"),
    (
        "slope_beyond_90deg",
        lambda: st.chassis_pitch_acceleration(T, 0.1, 100 * DEG),
        "slope",
        "< 1.5708",
    ),
    (
        "slope_no_stable_attitude",
        lambda: st.critical_pitch_rate(T, 0.0, 85 * DEG),
        "slope",
        "< pi/2 - theta1c",
    ),
    (
        "theta_beyond_static_instability",
        lambda: st.critical_pitch_rate(T, [0.2, 70 * DEG], 15 * DEG),
        "theta",
        "<= 1.15",
    ),
    ("theta_negative", lambda: st.critical_pitch_rate(T, -0.1, 0.0), "theta", "0 <= theta"),
    ("theta_nan", lambda: st.chassis_pitch_acceleration(T, float("nan")), "theta", "finite"),
    (
        "theta0_at_static_instability",
        lambda: st.simulate_rearward_pitch(T, st.static_instability_angle(T, 0.1), 0.0, 0.1),
        "theta0",
        "< ",
    ),
    (
        "theta_dot0_inf",
        lambda: st.simulate_rearward_pitch(T, 0.1, math.inf),
        "theta_dot0",
        "finite",
    ),
    (
        "declutch_without_torque",
        lambda: st.simulate_rearward_pitch(T, 0.1, 1.0, declutch_angle=0.3),
        "declutch_angle",
        "None when axle_torque = 0",
    ),
    (
        "declutch_before_start",
        lambda: st.simulate_rearward_pitch(T, 0.3, 0.0, axle_torque=2e5, declutch_angle=0.2),
        "declutch_angle",
        "> theta0",
    ),
    (
        "drawbar_force_negative",
        lambda: st.chassis_pitch_acceleration(T, 0.1, drawbar_force=-1.0),
        "drawbar_force",
        ">= 0",
    ),
    (
        "drawbar_angle_90deg",
        lambda: st.chassis_pitch_acceleration(T, 0.1, drawbar_force=1e3, drawbar_angle=math.pi / 2),
        "drawbar_angle",
        "< 1.5708",
    ),
    ("radius_below_half_rear_tread", lambda: st.overturn_speed(T, 0.9), "radius", "1 < radius"),
    (
        "radius_zero",
        lambda: st.overturn_speed_from_geometry(1.2, 1.0, 1.1, AXIS, 0.0),
        "radius",
        "0 < radius <= 1e+06",
    ),
    ("radius_negative_in_sweep", lambda: st.overturn_speed(T, [7.0, -3.0]), "radius", "1 < radius"),
    ("radius_nan", lambda: st.tipping_moment(T, 5.0, float("nan")), "radius", "finite"),
    ("speed_negative", lambda: st.lateral_overturn(T, -6.2, 7.0), "speed", "0 <= speed <= 1000"),
    ("speed_nan", lambda: st.tipping_moment(T, float("nan"), 7.0), "speed", "finite"),
    (
        "front_tread_wider_than_rear",
        lambda: st.overturn_speed(T.replace(front_tread=2.5), 7.0),
        "front_tread",
        "rear_tread = 2 m",
    ),
    (
        "front_tread_negative",
        lambda: st.tipping_axis(2.675, -0.5, 2.0),
        "front_tread",
        "0 <= front_tread",
    ),
    (
        "treads_missing",
        lambda: st.overturn_speed(T.replace(rear_tread=None), 7.0),
        "tractor.rear_tread",
        "> 0 m",
    ),
    (
        "loader_negative_weight",
        lambda: st.FrontLoader(-4000.0, 2.0, 1.75),
        "weight",
        "0 < weight <= 1e+08",
    ),
    (
        "loader_nan_position",
        lambda: st.FrontLoader(4000.0, float("nan"), 1.75),
        "ahead",
        "finite",
    ),
    ("loader_not_a_loader", lambda: st.lateral_cg(T, (9000.0, 2.0, 1.75)), "loader", "FrontLoader"),
    (
        "loader_cg_ahead_of_front_axle",
        lambda: st.overturn_speed(T, 7.0, st.FrontLoader(2e5, 4.0, 1.0)),
        "x_cg",
        "< 2.675",
    ),
    (
        "cg_outside_tipping_axis",
        lambda: st.overturn_speed_from_geometry(2.0, 0.5, 1.0, AXIS, 7.0),
        "y_cg",
        "> y1 x_cg / L",
    ),
    (
        "cg_below_ground",
        lambda: st.overturn_speed_from_geometry(1.2, 1.0, -0.1, AXIS, 7.0),
        "z_cg",
        "0 < z_cg <= 1000",
    ),
    (
        "negative_pitch_inertia_replace",
        lambda: st.critical_pitch_rate(T.replace(pitch_inertia=-5.0), 0.1),
        "pitch_inertia",
        "pitch_inertia = -5.0 kg m^2",  # the Tractor's own check (its range may change)
    ),
    (
        "negative_wheel_inertia_replace",
        lambda: st.simulate_rearward_pitch(T.replace(rear_wheel_inertia=-1.0), 0.1, 1.0),
        "rear_wheel_inertia",
        "rear_wheel_inertia = -1.0",
    ),
    ("wheelbase_zero_axis", lambda: st.TippingAxis(0.0, 0.5), "wheelbase", "0 < wheelbase <= 1000"),
    (
        "points_too_few",
        lambda: st.simulate_rearward_pitch(T, 0.1, 1.0, points=1),
        "points",
        "2..100000",
    ),
]


@pytest.mark.parametrize("call, name, fragment", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_input_names_parameter_and_range(call, name, fragment):
    with pytest.raises(InputError) as info:
        call()
    err = info.value
    assert err.name == name, str(err)
    message = str(err)
    assert message.startswith(f"{name} = ") and "is invalid: must be" in message
    assert fragment in message, message


def test_input_error_is_a_value_error():
    with pytest.raises(ValueError):
        st.overturn_speed(T, -1.0)


def test_boundary_values_are_accepted():
    """The edges of the valid ranges are not errors (the checks are not over-eager)."""
    th_s = st.static_instability_angle(T, 15 * DEG)
    assert st.critical_pitch_rate(T, th_s, 15 * DEG) == 0.0
    assert st.critical_pitch_rate(T, 0.0, -89 * DEG) > 0
    assert st.tipping_moment(T, 0.0, 7.0) < 0  # standing still: restoring only
    assert st.overturn_speed(T, 1.0 + 1e-9) > 0  # just above rear_tread/2
    assert st.tipping_axis(2.675, 2.0, 2.0).y1 == 0.0  # equal treads
