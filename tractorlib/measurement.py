"""Measuring the CG and moments of inertia (sections 14.10--14.11, eqs 14.57--14.62).

Also the composite-body relations of problem 14.3: the combined CG of several parts and
the parallel-axis theorem, used to split the whole tractor into chassis and rear wheels.

Positions are in the tractor's side view: ``x`` ahead of the rear-axle centre and ``z``
above it (m). Masses in kg, weights and loads in N, inertias in kg m^2 about each part's
own CG, pitch axis.

Examples
--------
Problem 14.1 with the homework tractor's weighings:

>>> l = cg_from_level_weighing(44.6858e3, 55.2177e3, 2.675)
>>> round(l * 1e3, 1)
1196.5
>>> h = cg_height_from_raised_weighing(l, 99.9035e3, 40.7154e3, 2.675, 0.632, 0.846, 1.600)
>>> round(h * 1e3, 1)
191.3
"""

import math
from dataclasses import dataclass

from . import _validate as v
from .errors import InputError

__all__ = [
    "cg_from_level_weighing",
    "raised_tilt_angle",
    "cg_height_from_raised_weighing",
    "pendulum_inertia",
    "minimum_pendulum_period",
    "measured_mass_properties",
    "Part",
    "combine_parts",
    "remove_part",
]


def cg_from_level_weighing(front_axle_load, rear_axle_load, wheelbase):
    """CG distance ahead of the rear axle, ``l = R_f L / W_t`` (eq. 14.57), m.

    Parameters
    ----------
    front_axle_load, rear_axle_load : float, N -- axle loads with the tractor level
    wheelbase : float, m

    >>> round(cg_from_level_weighing(40e3, 60e3, 2.5), 3)
    1.0
    """
    rf = v.nonnegative("front_axle_load", front_axle_load, "N")
    rr = v.nonnegative("rear_axle_load", rear_axle_load, "N")
    big_l = v.positive("wheelbase", wheelbase, "m")
    if rf + rr <= 0:
        raise InputError("front_axle_load + rear_axle_load", rf + rr, "> 0 N", "N")
    return rf * big_l / (rf + rr)


def raised_tilt_angle(wheelbase, front_radius, rear_radius, raised_height):
    """Tilt :math:`\\lambda=\\lambda_1+\\lambda_2` of the body datum with the front raised (sec. 14.10).

    ``tan(lambda1) = (n - r_r)/L'``, ``tan(lambda2) = (r_r - r_f)/L``,
    ``L' = sqrt(L^2 + dr^2 - (n - r_r)^2)``; radii are static loaded radii (m).

    Returns
    -------
    float, rad

    >>> round(math.degrees(raised_tilt_angle(2.675, 0.632, 0.846, 1.6)), 3)
    20.892
    """
    big_l = v.positive("wheelbase", wheelbase, "m")
    rf = v.positive("front_radius", front_radius, "m")
    rr = v.positive("rear_radius", rear_radius, "m")
    n = v.finite("raised_height", raised_height, "m")
    dr = rr - rf
    rise = n - rr
    if rise <= 0:
        raise InputError(
            "raised_height",
            n,
            f"> rear_radius = {rr:g} m (front must be raised above the rear axle)",
            "m",
        )
    reach2 = big_l**2 + dr**2 - rise**2
    if reach2 <= 0:
        raise InputError(
            "raised_height",
            n,
            f"< rear_radius + sqrt(L^2 + dr^2) = {rr + math.hypot(big_l, dr):g} m",
            "m",
        )
    return math.atan2(rise, math.sqrt(reach2)) + math.atan2(dr, big_l)


def cg_height_from_raised_weighing(
    cg_ahead, weight, raised_front_load, wheelbase, front_radius, rear_radius, raised_height
):
    """CG height above the rear-axle centre from weighing with the front raised (eq. 14.60).

    ``h = (l W - R'_f L)/(W tan(lambda)) - R'_f (r_r - r_f)/W`` with the tilt from
    :func:`raised_tilt_angle`.

    Parameters
    ----------
    cg_ahead : float, m -- l from :func:`cg_from_level_weighing`
    weight : float, N -- W_t
    raised_front_load : float, N -- R'_f = W_t - R'_r
    wheelbase, front_radius, rear_radius, raised_height : float, m (static loaded radii)

    >>> round(cg_height_from_raised_weighing(1.1965, 99.9035e3, 40.7154e3, 2.675, 0.632, 0.846, 1.6), 4)
    0.1913
    """
    l = v.positive("cg_ahead", cg_ahead, "m")
    w = v.positive("weight", weight, "N")
    rfp = v.in_range("raised_front_load", raised_front_load, 0.0, w, "N")
    big_l = v.positive("wheelbase", wheelbase, "m")
    if l >= big_l:
        raise InputError("cg_ahead", l, f"< wheelbase = {big_l:g} m", "m")
    lam = raised_tilt_angle(big_l, front_radius, rear_radius, raised_height)
    dr = rear_radius - front_radius
    return (l * w - rfp * big_l) / (w * math.tan(lam)) - rfp * dr / w


def minimum_pendulum_period(pivot_to_cg, gravity):
    """Shortest period a compound pendulum can have: the simple pendulum ``2 pi sqrt(R_o/g)``.

    A body with its mass spread out (positive inertia about its CG) always swings slower.

    >>> round(minimum_pendulum_period(2.0087, 9.806), 3)
    2.844
    """
    ro = v.positive("pivot_to_cg", pivot_to_cg, "m")
    g = v.positive("gravity", gravity, "m/s^2")
    return 2 * math.pi * math.sqrt(ro / g)


def pendulum_inertia(period, mass, pivot_to_cg, gravity):
    """Inertia about the CG from a compound-pendulum test (eqs 14.61--14.62), kg m^2.

    ``I_o = W R_o (T / 2 pi)^2`` about the pivot, then ``I_t = I_o - m R_o^2``.
    The sling's mass and inertia are neglected (as eq. 14.62 does).

    Parameters
    ----------
    period : float, s -- T, must exceed :func:`minimum_pendulum_period`
    mass : float, kg
    pivot_to_cg : float, m -- R_o
    gravity : float, m/s^2

    >>> round(pendulum_inertia(3.694, 10188.0, 2.0087, 9.806))
    28256
    """
    t = v.positive("period", period, "s")
    m = v.positive("mass", mass, "kg")
    ro = v.positive("pivot_to_cg", pivot_to_cg, "m")
    t_min = minimum_pendulum_period(ro, gravity)
    if t <= t_min:
        raise InputError(
            "period",
            t,
            f"> {t_min:.4g} s (a point mass at R_o = {ro:g} m swings that fast; "
            "a real body swings slower)",
            "s",
        )
    io = m * gravity * ro * (t / (2 * math.pi)) ** 2
    return io - m * ro**2


def measured_mass_properties(
    weight,
    cg_ahead,
    raised_front_load,
    tilt_angle,
    cg_height,
    pivot_to_cg,
    pitch_inertia,
    rear_wheel,
    gravity,
):
    """The tractor's mass-property fields from the results of the tests of problems
    14.1--14.3, with the record of how they were found.

    The one place that turns the weighings (eqs 14.57, 14.60) and the pendulum test
    (eqs 14.61--14.62) into :class:`~tractorlib.tractor.Tractor` fields, for the data-file
    reader and for the homework's own inputs alike.

    Parameters
    ----------
    weight : float, N -- W_t, the sum of the level axle loads
    cg_ahead : float, m -- l (eq. 14.57)
    raised_front_load : float, N -- R'_f with the front raised
    tilt_angle : float, rad -- lambda of :func:`raised_tilt_angle`
    cg_height : float, m -- h (eq. 14.60)
    pivot_to_cg : float, m -- R_o of the pendulum test
    pitch_inertia : float, kg m^2 -- I_t (eq. 14.62)
    rear_wheel : tuple (float, float, int)
        One rear wheel as weighed and swung on its own -- its weight (N) and its inertia
        about the axle (kg m^2) -- and how many the rear axle carries.
    gravity : float, m/s^2 -- the g used throughout

    Returns
    -------
    dict
        ``mass``, ``cg_ahead``, ``cg_height``, ``pitch_inertia``, ``rear_wheel_mass`` and
        ``rear_wheel_inertia`` (all rear wheels), and ``derivation``: the intermediate
        results as (name, value) pairs, in SI units.

    Examples
    --------
    >>> found = (99.9e3, 1.1965, 40.7e3, 0.3646, 0.1913, 2.0087, 28256.0)
    >>> p = measured_mass_properties(*found, (6.0e3, 200.0, 2), 9.806)
    >>> round(p["mass"], 1), round(p["rear_wheel_mass"], 1), p["derivation"][0]
    (10187.6, 1223.7, ('weight', 99900.0))
    """
    wheel_weight, wheel_inertia, wheels = rear_wheel
    return dict(
        mass=weight / gravity,
        cg_ahead=cg_ahead,
        cg_height=cg_height,
        pitch_inertia=pitch_inertia,
        rear_wheel_mass=wheels * wheel_weight / gravity,
        rear_wheel_inertia=wheels * wheel_inertia,
        derivation=(
            ("weight", weight),
            ("cg_ahead", cg_ahead),
            ("raised_front_load", raised_front_load),
            ("tilt_angle", tilt_angle),
            ("cg_height", cg_height),
            ("pivot_to_cg", pivot_to_cg),
            ("pitch_inertia", pitch_inertia),
            ("rear_wheel_weight_each", wheel_weight),
        ),
    )


@dataclass(frozen=True)
class Part:
    """A rigid part in the side view: mass (kg), CG position x, z (m), pitch inertia about its CG (kg m^2)."""

    mass: float
    x: float
    z: float
    inertia: float = 0.0

    def __post_init__(self):
        v.positive("mass", self.mass, "kg")
        v.finite("x", self.x, "m")
        v.finite("z", self.z, "m")
        v.nonnegative("inertia", self.inertia, "kg m^2")


def combine_parts(*parts):
    """Combined CG and pitch inertia of several parts (composite body, parallel-axis theorem).

    >>> p = combine_parts(Part(1.0, 0.0, 0.0), Part(1.0, 2.0, 0.0))
    >>> (p.mass, p.x, p.inertia)
    (2.0, 1.0, 2.0)
    """
    if not parts:
        raise InputError("parts", "()", "at least one Part")
    m = sum(p.mass for p in parts)
    x = sum(p.mass * p.x for p in parts) / m
    z = sum(p.mass * p.z for p in parts) / m
    i = sum(p.inertia + p.mass * ((p.x - x) ** 2 + (p.z - z) ** 2) for p in parts)
    return Part(m, x, z, i)


def remove_part(whole, part):
    """The rest of a body once ``part`` is taken away (inverse of :func:`combine_parts`).

    Problem 14.3: the chassis is the whole tractor less its rear wheels. Raises if the
    part is as heavy as the whole or the remainder's inertia would be negative.

    >>> rest = remove_part(Part(2.0, 1.0, 0.0, 2.0), Part(1.0, 2.0, 0.0))
    >>> (rest.mass, rest.x, rest.inertia)
    (1.0, 0.0, 0.0)
    """
    mr = whole.mass - part.mass
    if mr <= 0:
        raise InputError("part.mass", part.mass, f"< whole.mass = {whole.mass:g} kg", "kg")
    x = (whole.mass * whole.x - part.mass * part.x) / mr
    z = (whole.mass * whole.z - part.mass * part.z) / mr
    i = (
        whole.inertia
        - part.inertia
        - part.mass * ((part.x - whole.x) ** 2 + (part.z - whole.z) ** 2)
        - mr * ((x - whole.x) ** 2 + (z - whole.z) ** 2)
    )
    scale = (
        whole.inertia + whole.mass * (whole.x**2 + whole.z**2) + part.mass * (part.x**2 + part.z**2)
    )
    if i < -1e-9 * scale:
        raise InputError(
            "whole.inertia",
            whole.inertia,
            "large enough that the remainder's inertia is >= 0",
            "kg m^2",
        )
    return Part(mr, x, z, max(i, 0.0))  # clamp round-off only
