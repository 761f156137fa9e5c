"""Problems 14.8 (rearward overturn while freeing a stuck tractor) and 14.11 (lateral
overturn of a tricycle tractor in a steady turn)."""

from .. import stability
from ..units import deg
from .core import Answer, problem

# The book's values, kept for callers; the solvers read theirs from the inputs.
#: Problem 14.8: effective slope, angle at which the clutch is released, pitch rate then.
P14_8_SLOPE = 15 * deg
P14_8_THETA = 20 * deg
P14_8_PITCH_RATE = 1.6  # rad/s

#: Problem 14.11: radius of the CG's circle, forward speed, loader plus bucket load.
P14_11_RADIUS = 7.0  # m
P14_11_SPEED = 6.2  # m/s
P14_11_LOADER = stability.FrontLoader(weight=4000.0 + 5000.0, ahead=2.0, above=1.75)


@problem("14.8")
def p14_8(t, inp):
    """Eq. 14.29 at theta = 20 deg on the 15 deg effective slope, against 1.6 rad/s."""
    rate = stability.critical_pitch_rate(t, inp.theta_14_8_deg * deg, inp.slope_14_8_deg * deg)
    return [
        Answer("14.8.theta_dot_s", "1.31", rate, "rad/s"),
        Answer(
            "14.8.in_danger",
            True,
            bool(inp.pitch_rate_14_8 >= rate),
            note="the tractor pitches faster than the rate that just reaches static instability",
        ),
    ]


@problem("14.11")
def p14_11(t, inp):
    """Eqs 14.53-14.56, tricycle reading: one front wheel each side of a 0.5 m tread."""
    speed, radius = inp.turn_speed_m_s, inp.turn_radius_m
    plain = stability.lateral_overturn(t, speed, radius)
    loaded = stability.lateral_overturn(t, speed, radius, inp.loader)
    return [
        Answer("14.11a.us", "6.49", plain.overturn_speed, "m/s"),
        Answer("14.11a.in_danger", False, bool(plain.in_danger)),
        Answer("14.11b.us", "6.05", loaded.overturn_speed, "m/s"),
        Answer("14.11b.in_danger", True, bool(loaded.in_danger)),
    ]


__all__ = [
    "p14_8",
    "p14_11",
    "P14_8_SLOPE",
    "P14_8_THETA",
    "P14_8_PITCH_RATE",
    "P14_11_RADIUS",
    "P14_11_SPEED",
    "P14_11_LOADER",
]
