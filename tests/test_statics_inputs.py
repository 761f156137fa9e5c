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
    ("gear 0", lambda: operating_point(T, 1e3, 0), "gear", "an integer 1..15"),
    ("gear 16", lambda: operating_point(T, 1e3, 16), "gear", "an integer 1..15"),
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
        "a single real number (not a list or an array)",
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
    # ---- the input policy (docs/DECISIONS.md#input-policy): types, shapes, the caller's names, None as None
    (
        "no tractor",
        lambda: solve_forces(None, 1e3),
        "tractor",
        "None is invalid: must be a Tractor",
    ),
    ("tyre for tractor", lambda: axle_reactions(T.rear.tire, 0.0), "tractor", "a Tractor"),
    ("tractor as text", lambda: max_drawbar_pull("T", 7), "tractor", "'T' is invalid"),
    ("None pull", lambda: operating_point(T, None, 7), "drawbar_pull", "= None is invalid"),
    ("numeric string pull", lambda: solve_forces(T, "1.5"), "drawbar_pull", "'1.5' is invalid"),
    ("bool pull", lambda: traction_check(T, True), "drawbar_pull", "= True is invalid"),
    ("complex slope", lambda: axle_reactions(T, 0.0, slope=1j), "slope", "a real number"),
    ("None slope", lambda: stability_limited_pull(T, slope=None), "slope", "= None is invalid"),
    ("gear True", lambda: operating_point(T, 1e3, True), "gear", "an integer 1..15"),
    ("gear as text", lambda: operating_point(T, 1e3, "7"), "gear", "'7' is invalid"),
    ("gear 3.0", lambda: max_drawbar_pull(T, 3.0), "gear", "an integer"),
    (
        "solve_forces shapes",
        lambda: solve_forces(T, np.full(3, 30e3), slope=np.full(2, 0.1)),
        "slope",
        "broadcastable with drawbar_pull (shape (3,))",
    ),
    (
        "axle_reactions shapes",
        lambda: axle_reactions(T, [0.0, 1e3], rear_resistance_ratio=[0.0, 0.01, 0.02]),
        "rear_resistance_ratio",
        "drawbar_pull (shape (2,))",
    ),
    (
        "traction_check shapes",
        lambda: traction_check(T, [0.0, 1e3, 2e3], cone_index=[1e6, 2e6]),
        "cone_index",
        "drawbar_pull (shape (3,))",
    ),
    (
        "stability_limited_pull shapes",
        lambda: stability_limited_pull(T, slope=[0.0, 0.1], front_resistance_ratio=[0.0] * 3),
        "front_resistance_ratio",
        "slope (shape (2,))",
    ),
    (
        "operating_point shapes",
        lambda: operating_point(T, [1e3, 2e3], 7, cone_index_front=[1e6, 2e6, 3e6]),
        "cone_index_front",
        "drawbar_pull (shape (2,))",
    ),
    (
        "max_drawbar_pull array soil",
        lambda: max_drawbar_pull(T, 7, cone_index=np.full(2, 1e6)),
        "cone_index",
        "a single real number",
    ),
    ("min_slip below -0.5", lambda: solve_forces(T, 1e3, min_slip=-0.6), "min_slip", "-0.5 <="),
    ("min_slip positive", lambda: solve_forces(T, 1e3, min_slip=0.1), "min_slip", "<= 0"),
    ("min_slip array", lambda: solve_forces(T, 1e3, min_slip=[-0.1]), "min_slip", "single"),
    (
        "coeffs as text",
        lambda: traction.gross_traction_ratio(40.0, 0.2, coeffs="bias"),
        "coeffs",
        "'bias' is invalid: must be a TractionCoefficients",
    ),
    (
        "mobility named as called",
        lambda: traction.net_traction_ratio(None, 0.1),
        "mobility",
        "None",
    ),
    (
        "ratio shapes",
        lambda: traction.gross_traction_ratio([40.0, 50.0], [0.1, 0.2, 0.3]),
        "slip",
        "mobility (shape (2,))",
    ),
    (
        "efficiency flag",
        lambda: traction.tractive_efficiency(40.0, 0.1, full="no"),
        "full",
        "True or False",
    ),
    ("construction dict", lambda: traction.coefficients_for({}), "construction", "one of"),
    ("axle None", lambda: traction.AxleTires(None), "axle", "an Axle or a Tire"),
    ("axle soil text", lambda: traction.AxleTires(T.rear, "1e6"), "cone_index", "'1e6'"),
    (
        "axle forces flag",
        lambda: traction.AxleTires(T.rear).forces(6e4, 0.1, derivatives=1),
        "derivatives",
        "True or False",
    ),
    (
        "axle forces on the rim",
        lambda: traction.AxleTires(T.rear).forces(1e300, 0.1),
        "R",
        "deflect less than",
    ),
    (
        "axle forces vanishing soil",
        lambda: traction.AxleTires(T.rear, 1e-300).forces(6e4, 0.1),
        "cone_index",
        "finite tyre forces",
    ),
    ("plain-float twin", lambda: traction.AxleTires(T.rear).traction(None, 0.1), "R", "None"),
    (
        "coefficient list",
        lambda: traction.TractionCoefficients("x", [0.88], 0.1, 9.5, 0.03, 0.9, 0.03, 0.5),
        "a",
        "a single real number",
    ),
    (
        "power law exponent text",
        lambda: traction.PowerLawDeflection(0.06, 18e3, "0.75"),
        "exponent",
        "'0.75'",
    ),
    (
        "load at an absurd deflection",
        lambda: T.rear.tire.deflection_law.load_at(1e300),
        "deflection",
        "finite result",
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
