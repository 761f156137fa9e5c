"""Problems 14.1-14.3: CG by weighing, pitch inertia by pendulum, chassis properties."""

import math

from .. import measurement
from ..units import kN, mm
from .core import Answer, problem


def cg_from_weighings(t, inp):
    """(l, h) in m from the 14.1 weighings of ``inp`` (eqs 14.57, 14.60), static loaded radii
    of the tractor ``t``'s tyres."""
    rf, rr = inp.level_front_kN * kN, inp.level_rear_kN * kN
    l = measurement.cg_from_level_weighing(rf, rr, t.wheelbase)
    h = measurement.cg_height_from_raised_weighing(
        l,
        rf + rr,
        rf + rr - inp.raised_rear_kN * kN,
        t.wheelbase,
        t.front.tire.static_loaded_radius,
        t.rear.tire.static_loaded_radius,
        inp.raised_height_mm * mm,
    )
    return l, h


@problem("14.1")
def p14_1(t, inp):
    """CG from the level and raised weighings (eqs 14.57, 14.60), static loaded radii."""
    l, h = cg_from_weighings(t, inp)
    d = {"cg_ahead": l, "cg_height": h}
    return [
        Answer("14.1a.l", "1196.5", d["cg_ahead"] / mm, "mm"),
        Answer("14.1b.h", "191.3", d["cg_height"] / mm, "mm"),
    ]


@problem("14.2")
def p14_2(t, inp):
    """Pitch inertia by compound pendulum (eqs 14.61-14.62); R_o = pivot height - h."""
    l, h = cg_from_weighings(t, inp)
    mass = (inp.level_front_kN * kN + inp.level_rear_kN * kN) / t.gravity
    ro = inp.pivot_above_axle_mm * mm - h
    iyyt = measurement.pendulum_inertia(inp.period_s, mass, ro, t.gravity)
    return [Answer("14.2.Iyyt", "28256", iyyt, "kg m^2")]


def chassis_cg_on_axle_cg_line(t):
    """Problem 14.3(a) checked numerically: the chassis CG lies on the line from the
    rear-axle centre through the tractor CG (the wheels' CG is on the axle), so
    theta1c = theta1t."""
    c = t.chassis
    return math.isclose(math.atan2(c.z, c.x), t.theta1t, rel_tol=1e-12)


@problem("14.3")
def p14_3(t, inp):
    """Chassis = tractor less rear wheels (composite CG, parallel-axis theorem)."""
    c = t.chassis
    return [
        Answer("14.3a.theta1c_equals_theta1t", True, chassis_cg_on_axle_cg_line(t)),
        Answer("14.3b.Wc", "85.8635", c.mass * t.gravity / kN, "kN"),
        Answer(
            "14.3b.h1c_cos",
            "1392.2",
            c.x / mm,
            "mm",
            rel_tol=5e-4,
            note="the book's own data give 1392.146 mm (l W_t / W_c); the printed "
            "1392.2 differs by 4e-5, consistent with rounded intermediates",
        ),
        Answer("14.3b.h1c_sin", "222.6", c.z / mm, "mm"),
        Answer("14.3b.Iyyc", "25329.7", c.inertia, "kg m^2"),
    ]
