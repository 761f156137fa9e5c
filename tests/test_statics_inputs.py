"""Bad inputs to the statics functions raise InputError naming the parameter and its range."""

import dataclasses
import math

import numpy as np
import pytest

from tractorlib import load_tractor, traction
from tractorlib.errors import InputError
from tractorlib.statics import (
    axle_reactions,
    max_drawbar_pull,
    operating_point,
    solve_forces,
    stability_limited_pull,
    traction_check,
)

T = load_tractor()
A15 = math.radians(15)
#: front axle driven, but no G_f/G_r in the drive train
NO_RATIO_4WD = T.replace(
    front=dataclasses.replace(T.front, driven=True),
    drivetrain=dataclasses.replace(T.drivetrain, front_to_rear_ratio=None),
)

CASES = [
    # (id, callable, parameter name, a fragment of the valid range in the message)
    ("negative pull", lambda: axle_reactions(T, -1.0), "drawbar_pull", ">= 0"),
    ("NaN pull", lambda: solve_forces(T, math.nan), "drawbar_pull", "finite"),
    ("inf pull in array", lambda: operating_point(T, [1e3, math.inf], 7), "drawbar_pull", "finite"),
    (
        "negative pull in array",
        lambda: solve_forces(T, np.array([1e3, -5.0])),
        "drawbar_pull",
        ">= 0",
    ),
    ("slope pi/2", lambda: axle_reactions(T, 0.0, slope=math.pi / 2), "slope", "< 0.785398"),
    ("slope below -pi/4", lambda: solve_forces(T, 0.0, slope=-0.8), "slope", "-0.785398 <"),
    ("NaN slope", lambda: stability_limited_pull(T, slope=math.nan), "slope", "finite"),
    (
        "drawbar angle 70 deg",
        lambda: axle_reactions(T, 0.0, drawbar_angle=math.radians(70)),
        "drawbar_angle",
        "<= 1.0472",
    ),
    (
        "drawbar angle -70 deg",
        lambda: operating_point(T, 0.0, 7, drawbar_angle=-math.radians(70)),
        "drawbar_angle",
        "-1.0472 <=",
    ),
    ("cone index zero", lambda: solve_forces(T, 1e3, cone_index=0.0), "cone_index", "> 0"),
    (
        "cone index negative",
        lambda: operating_point(T, 1e3, 7, cone_index=-1750e3),
        "cone_index",
        "> 0",
    ),
    (
        "front cone index zero",
        lambda: solve_forces(T, 1e3, cone_index_front=0.0),
        "cone_index_front",
        "> 0",
    ),
    (
        "cone index in traction check",
        lambda: traction_check(T, 1e3, cone_index=-1.0),
        "cone_index",
        "> 0",
    ),
    ("gear 0", lambda: operating_point(T, 1e3, 0), "gear", "1 <= gear <= 15"),
    ("gear 16", lambda: operating_point(T, 1e3, 16), "gear", "1 <= gear <= 15"),
    ("gear 2.5", lambda: max_drawbar_pull(T, 2.5), "gear", "integer"),
    (
        "rear resistance ratio 1",
        lambda: axle_reactions(T, 0.0, rear_resistance_ratio=1.0),
        "rear_resistance_ratio",
        "< 1",
    ),
    (
        "front resistance ratio negative",
        lambda: stability_limited_pull(T, front_resistance_ratio=-0.1),
        "front_resistance_ratio",
        "0 <=",
    ),
    (
        "fixed ratio in solver",
        lambda: solve_forces(T, 1e3, rear_resistance_ratio=1.5),
        "rear_resistance_ratio",
        "< 1",
    ),
    (
        "array slope to the scalar limit search",
        lambda: max_drawbar_pull(T, 7, slope=[0.0, 0.1]),
        "slope",
        "scalar",
    ),
    (
        "slip 1 in traction relation",
        lambda: traction.gross_traction_ratio(40.0, 1.0),
        "slip",
        "< 1",
    ),
    (
        "negative slip in resistance relation",
        lambda: traction.motion_resistance_ratio(40.0, -0.1),
        "slip",
        "0 <=",
    ),
    (
        "4WD without a front ratio",
        lambda: solve_forces(NO_RATIO_4WD, 1e3),
        "front_to_rear_ratio",
        "> 0",
    ),
]


@pytest.mark.parametrize("call,name,fragment", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_input_raises_input_error(call, name, fragment):
    with pytest.raises(InputError) as err:
        call()
    assert err.value.name == name
    msg = str(err.value)
    assert msg.startswith(name) and fragment in msg, msg
    assert isinstance(err.value, ValueError)


def test_at_least_twelve_distinct_cases():
    assert len({c[0] for c in CASES}) >= 12


def test_valid_edges_accepted():
    """The ends of the documented ranges that are closed are accepted."""
    axle_reactions(T, 0.0, drawbar_angle=math.pi / 3)
    axle_reactions(T, 0.0, drawbar_angle=-math.pi / 3)
    operating_point(T, 0.0, 1)
    operating_point(T, 0.0, 15)
    assert axle_reactions(T, 0.0, rear_resistance_ratio=0.0).status == "ok"
