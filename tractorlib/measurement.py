"""Measuring the CG and moments of inertia (sections 14.10--14.11, eqs 14.57--14.62).

Also the composite-body relations of problem 14.3: the combined CG of several parts and
the parallel-axis theorem, used to split the whole tractor into chassis and rear wheels.

Positions are in the tractor's side view: ``x`` ahead of the rear-axle centre and ``z``
above it (m). Masses in kg, weights and loads in N, inertias in kg m^2 about each part's
own CG, pitch axis.

The weighing and pendulum relations (:func:`cg_from_level_weighing`,
:func:`raised_tilt_angle`, :func:`cg_height_from_raised_weighing`,
:func:`minimum_pendulum_period`, :func:`pendulum_inertia`) are vectorised: their arguments
broadcast together (a sweep of readings costs one call) and a scalar call returns a float.
Their ranges keep every product finite: loads and weights up to 1e9 N, masses up to
1e8 kg, lengths up to 100 m, periods up to 1000 s, gravity 0 < g <= 30 m/s^2.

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

import numpy as np

from . import _validate as v
from .errors import InputError
from .results import Result, result, scalar_or_array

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
    "RaisedWeighingError",
    "raised_weighing_error_sweep",
    "PendulumInertiaCurve",
    "pendulum_inertia_sweep",
]

_LOAD, _MASS, _LENGTH = 1e9, 1e8, 100.0


def _load(name, value, positive=False, scalar=False):
    return v.in_range(name, value, 0.0, _LOAD, "N", lo_open=positive, scalar=scalar)


def _length(name, value, positive=True, scalar=False):
    lo = 0.0 if positive else -_LENGTH
    return v.in_range(name, value, lo, _LENGTH, "m", lo_open=positive, scalar=scalar)


def _gravity(gravity, scalar=False):
    return v.in_range("gravity", gravity, 0.0, 30.0, "m/s^2", lo_open=True, scalar=scalar)


def _first(values, mask):
    return v.first_where(values, mask)


def cg_from_level_weighing(front_axle_load, rear_axle_load, wheelbase):
    """CG distance ahead of the rear axle, ``l = R_f L / W_t`` (eq. 14.57), m.

    Parameters
    ----------
    front_axle_load, rear_axle_load : float or array, N -- axle loads with the tractor
        level, 0 to 1e9, not both zero
    wheelbase : float or array, m -- 0 < L <= 100

    The three broadcast together.

    >>> round(cg_from_level_weighing(40e3, 60e3, 2.5), 3)
    1.0
    >>> cg_from_level_weighing([40e3, 50e3], 50e3, 2.5).round(3).tolist()
    [1.111, 1.25]
    """
    rf = np.asarray(_load("front_axle_load", front_axle_load))
    rr = np.asarray(_load("rear_axle_load", rear_axle_load))
    big_l = _length("wheelbase", wheelbase)
    v.broadcast(front_axle_load=rf, rear_axle_load=rr, wheelbase=big_l)
    total = rf + rr
    if np.any(total <= 0):
        raise InputError("front_axle_load + rear_axle_load", 0.0, "> 0 N", "N")
    return scalar_or_array(rf * big_l / total)


def raised_tilt_angle(wheelbase, front_radius, rear_radius, raised_height):
    """Tilt :math:`\\lambda=\\lambda_1+\\lambda_2` of the body datum with the front raised (sec. 14.10).

    ``tan(lambda1) = (n - r_r)/L'``, ``tan(lambda2) = (r_r - r_f)/L``,
    ``L' = sqrt(L^2 + dr^2 - (n - r_r)^2)``; radii are static loaded radii (m).

    Parameters
    ----------
    wheelbase, front_radius, rear_radius : float or array, m -- each 0 < x <= 100
    raised_height : float or array, m -- n, the raised front wheel-centre height:
        rear_radius < n < rear_radius + sqrt(L^2 + dr^2)

    All broadcast together.

    Returns
    -------
    float or ndarray, rad

    >>> round(math.degrees(raised_tilt_angle(2.675, 0.632, 0.846, 1.6)), 3)
    20.892
    """
    big_l = np.asarray(_length("wheelbase", wheelbase))
    rf = np.asarray(_length("front_radius", front_radius))
    rr = np.asarray(_length("rear_radius", rear_radius))
    n = np.asarray(_length("raised_height", raised_height, positive=False))
    v.broadcast(wheelbase=big_l, front_radius=rf, rear_radius=rr, raised_height=n)
    dr = rr - rf
    rise = n - rr
    low = rise <= 0
    if np.any(low):
        raise InputError(
            "raised_height",
            _first(n, low),
            f"> rear_radius = {_first(rr, low):g} m (front must be raised above the rear axle)",
            "m",
        )
    reach2 = big_l**2 + dr**2 - rise**2
    high = reach2 <= 0
    if np.any(high):
        top = _first(rr + np.hypot(big_l, dr), high)
        raise InputError(
            "raised_height",
            _first(n, high),
            f"< rear_radius + sqrt(wheelbase^2 + dr^2) = {top:g} m",
            "m",
        )
    return scalar_or_array(np.arctan2(rise, np.sqrt(reach2)) + np.arctan2(dr, big_l))


def cg_height_from_raised_weighing(
    cg_ahead, weight, raised_front_load, wheelbase, front_radius, rear_radius, raised_height
):
    """CG height above the rear-axle centre from weighing with the front raised (eq. 14.60).

    ``h = (l W - R'_f L)/(W tan(lambda)) - R'_f (r_r - r_f)/W`` with the tilt from
    :func:`raised_tilt_angle`.

    Parameters
    ----------
    cg_ahead : float or array, m -- l from :func:`cg_from_level_weighing`, 0 < l < L
    weight : float or array, N -- W_t, 0 < W_t <= 1e9
    raised_front_load : float or array, N -- R'_f = W_t - R'_r, 0 <= R'_f <= W_t
    wheelbase, front_radius, rear_radius, raised_height : float or array, m (static loaded
        radii), as :func:`raised_tilt_angle`; the tilt must come out positive

    All broadcast together.

    >>> round(cg_height_from_raised_weighing(1.1965, 99.9035e3, 40.7154e3, 2.675, 0.632, 0.846, 1.6), 4)
    0.1913
    """
    l = np.asarray(_length("cg_ahead", cg_ahead))
    w = np.asarray(_load("weight", weight, positive=True))
    rfp = np.asarray(_load("raised_front_load", raised_front_load))
    big_l = np.asarray(_length("wheelbase", wheelbase))
    v.broadcast(cg_ahead=l, weight=w, raised_front_load=rfp, wheelbase=big_l)
    heavy = rfp > w
    if np.any(heavy):
        raise InputError(
            "raised_front_load", _first(rfp, heavy), f"<= weight = {_first(w, heavy):g} N", "N"
        )
    ahead = l >= big_l
    if np.any(ahead):
        raise InputError(
            "cg_ahead", _first(l, ahead), f"< wheelbase = {_first(big_l, ahead):g} m", "m"
        )
    lam = np.asarray(raised_tilt_angle(big_l, front_radius, rear_radius, raised_height))
    v.broadcast(cg_ahead=l, weight=w, raised_front_load=rfp, tilt=lam)
    flat = lam <= 1e-6
    if np.any(flat):
        raise InputError(
            "raised_height",
            _first(np.asarray(raised_height, float), flat),
            "high enough that the body tilts (lambda > 1e-6 rad; a front_radius smaller "
            "than the rear_radius can cancel the lift)",
            "m",
        )
    dr = np.asarray(rear_radius, float) - np.asarray(front_radius, float)
    return scalar_or_array((l * w - rfp * big_l) / (w * np.tan(lam)) - rfp * dr / w)


def minimum_pendulum_period(pivot_to_cg, gravity):
    """Shortest period a compound pendulum can have: the simple pendulum ``2 pi sqrt(R_o/g)``.

    A body with its mass spread out (positive inertia about its CG) always swings slower.

    Parameters
    ----------
    pivot_to_cg : float or array, m -- R_o, 0 < R_o <= 100
    gravity : float or array, m/s^2 -- 0 < g <= 30; broadcasts with ``pivot_to_cg``

    Returns
    -------
    float or ndarray, s

    >>> round(minimum_pendulum_period(2.0087, 9.806), 3)
    2.844
    """
    ro = _length("pivot_to_cg", pivot_to_cg)
    g = _gravity(gravity)
    v.broadcast(pivot_to_cg=ro, gravity=g)
    return scalar_or_array(2 * math.pi * np.sqrt(np.asarray(ro) / g))


def pendulum_inertia(period, mass, pivot_to_cg, gravity):
    """Inertia about the CG from a compound-pendulum test (eqs 14.61--14.62), kg m^2.

    ``I_o = W R_o (T / 2 pi)^2`` about the pivot, then ``I_t = I_o - m R_o^2``.
    The sling's mass and inertia are neglected (as eq. 14.62 does).

    Parameters
    ----------
    period : float or array, s -- T <= 1000, must exceed :func:`minimum_pendulum_period`
    mass : float or array, kg -- 0 < m <= 1e8
    pivot_to_cg : float or array, m -- R_o, 0 < R_o <= 100
    gravity : float or array, m/s^2 -- 0 < g <= 30

    All broadcast together.

    >>> round(pendulum_inertia(3.694, 10188.0, 2.0087, 9.806))
    28256
    """
    t = np.asarray(v.in_range("period", period, 0.0, 1e3, "s", lo_open=True))
    m = np.asarray(v.in_range("mass", mass, 0.0, _MASS, "kg", lo_open=True))
    ro = np.asarray(_length("pivot_to_cg", pivot_to_cg))
    g = np.asarray(_gravity(gravity))
    v.broadcast(period=t, mass=m, pivot_to_cg=ro, gravity=g)
    t_min = np.asarray(minimum_pendulum_period(ro, g))
    fast = t <= t_min
    if np.any(fast):
        raise InputError(
            "period",
            _first(t, fast),
            f"> {_first(t_min, fast):.4g} s (a point mass at pivot_to_cg = "
            f"{_first(ro, fast):g} m swings that fast under gravity = {_first(g, fast):g} "
            "m/s^2; a real body swings slower)",
            "s",
        )
    io = m * g * ro * (t / (2 * math.pi)) ** 2
    return scalar_or_array(io - m * ro**2)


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
    gravity : float, m/s^2 -- the g used throughout, 0 < g <= 30

    Every number is a single number (not a list or an array), within the ranges of the
    functions that produce it.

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
    half = math.pi / 2
    weight = _load("weight", weight, positive=True, scalar=True)
    cg_ahead = _length("cg_ahead", cg_ahead, scalar=True)
    raised_front_load = _load("raised_front_load", raised_front_load, scalar=True)
    tilt_angle = v.in_range("tilt_angle", tilt_angle, 0, half, "rad", True, True, scalar=True)
    cg_height = _length("cg_height", cg_height, positive=False, scalar=True)
    pivot_to_cg = _length("pivot_to_cg", pivot_to_cg, scalar=True)
    pitch_inertia = v.in_range("pitch_inertia", pitch_inertia, 0, 1e12, "kg m^2", True, scalar=True)
    gravity = _gravity(gravity, scalar=True)
    if not isinstance(rear_wheel, (tuple, list)) or len(rear_wheel) != 3:
        raise InputError(
            "rear_wheel", v._describe(rear_wheel), "a tuple (weight N, inertia kg m^2, count)"
        )
    wheel_weight = float(_load("rear_wheel[0] (weight)", rear_wheel[0]))
    wheel_inertia = float(v.in_range("rear_wheel[1] (inertia)", rear_wheel[1], 0.0, 1e12, "kg m^2"))
    wheels = v.integer("rear_wheel[2] (count)", rear_wheel[2], 0, 16)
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
    """A rigid part in the side view: mass (kg), CG position x, z (m), pitch inertia about its CG (kg m^2).

    Single numbers, kept as floats: ``0 < mass <= 1e12``, ``abs(x), abs(z) <= 1e6``,
    ``0 <= inertia <= 1e24`` (so that every parallel-axis product stays finite).

    >>> Part(500, 3.5, -0.2)
    Part(mass=500.0, x=3.5, z=-0.2, inertia=0.0)
    """

    mass: float
    x: float
    z: float
    inertia: float = 0.0

    def __post_init__(self):
        checks = (
            ("mass", 0.0, 1e12, "kg", True),
            ("x", -1e6, 1e6, "m", False),
            ("z", -1e6, 1e6, "m", False),
            ("inertia", 0.0, 1e24, "kg m^2", False),
        )
        for name, lo, hi, unit, lo_open in checks:
            value = v.in_range(name, getattr(self, name), lo, hi, unit, lo_open, scalar=True)
            object.__setattr__(self, name, float(value))


def combine_parts(*parts):
    """Combined CG and pitch inertia of several parts (composite body, parallel-axis theorem).

    >>> p = combine_parts(Part(1.0, 0.0, 0.0), Part(1.0, 2.0, 0.0))
    >>> (p.mass, p.x, p.inertia)
    (2.0, 1.0, 2.0)
    """
    if not parts:
        raise InputError("parts", "()", "at least one Part")
    for i, p in enumerate(parts):
        v.instance(f"parts[{i}]", p, Part)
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
    v.instance("whole", whole, Part)
    v.instance("part", part, Part)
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


# ------------------------------------------------------------ sweeps with .plot()
@result
class RaisedWeighingError(Result):
    """Error in the CG height of eq. 14.60 from a scale error, against the lift height,
    from :func:`raised_weighing_error_sweep`.

    Attributes
    ----------
    heights : ndarray, m -- front wheel-centre heights n
    error : ndarray, m -- h with ``R'_f`` read ``scale_error`` too low, minus h
    scale_error : float, N
    """

    _summary = ("heights", "error", "scale_error")
    _units = {"heights": "m", "error": "m", "scale_error": "N"}

    heights: np.ndarray
    error: np.ndarray
    scale_error: float

    def plot(self, ax=None):
        """Draw the error (:func:`tractorlib.plotting.plot_raised_weighing_error`)."""
        from .plotting import plot_raised_weighing_error

        return plot_raised_weighing_error(self, ax=ax)


def raised_weighing_error_sweep(
    cg_ahead, weight, raised_front_load, wheelbase, front_radius, rear_radius, heights,
    scale_error=50.0,
):  # fmt: skip
    """Error in the CG height of eq. 14.60 caused by a scale error, against the lift height.

    The rear-axle reading is taken ``scale_error`` too high (so ``R'_f`` that much too low);
    arguments as :func:`cg_height_from_raised_weighing`, with ``heights`` (m, 1 to 1000
    values) the front wheel-centre heights ``n`` to try and ``scale_error`` (N, 0 to 1e6).

    Returns
    -------
    RaisedWeighingError

    Examples
    --------
    >>> e = raised_weighing_error_sweep(1.1965, 99.9e3, 40.7e3, 2.675, 0.632, 0.846, [1.2, 1.6])
    >>> round(float(e.error[1]) * 1e3, 1)
    3.6
    """
    err = v.in_range("scale_error", scale_error, 0.0, 1e6, "N", scalar=True)
    args = (cg_ahead, weight, raised_front_load, wheelbase, front_radius, rear_radius)
    names = ("cg_ahead", "weight", "raised_front_load", "wheelbase", "front_radius")
    for name, value in zip((*names, "rear_radius"), args):
        v.real(name, value, scalar=True)
    n = v.curve_values("heights", heights, "m", most=1000)
    try:
        h0 = cg_height_from_raised_weighing(*args, n)
        low = max(raised_front_load - err, 0.0)
        dh = cg_height_from_raised_weighing(*args[:2], low, *args[3:], n) - h0
    except InputError as e:
        if e.name != "raised_height":
            raise
        raise InputError("heights", e.value, e.valid, "m") from None
    dh = np.array(dh, dtype=float, ndmin=1)
    for a in (n, dh):
        a.setflags(write=False)
    return RaisedWeighingError(n, dh, float(err))


@result
class PendulumInertiaCurve(Result):
    """Inertia about the CG (eqs 14.61-14.62) against the pendulum period, from
    :func:`pendulum_inertia_sweep`.

    Attributes
    ----------
    periods : ndarray, s
    inertia : ndarray, kg m^2 -- I_yyt at ``periods``
    measured_period : float, s
    shortest_period : float, s -- :func:`minimum_pendulum_period`
    """

    _summary = ("periods", "measured_period", "shortest_period")
    _units = {"periods": "s", "inertia": "kg m^2", "measured_period": "s", "shortest_period": "s"}

    periods: np.ndarray
    inertia: np.ndarray
    measured_period: float
    shortest_period: float

    def plot(self, ax=None):
        """Draw the curve (:func:`tractorlib.plotting.plot_pendulum_inertia`)."""
        from .plotting import plot_pendulum_inertia

        return plot_pendulum_inertia(self, ax=ax)


def pendulum_inertia_sweep(mass, pivot_to_cg, gravity, measured_period, periods=None):
    """Inertia about the CG (eqs 14.61-14.62) against the pendulum period. ``periods`` (s,
    1 to 1000 values) default from just above the shortest possible period
    (:func:`minimum_pendulum_period`) to 4.5 s; ``mass``, ``pivot_to_cg``, ``gravity`` and
    ``measured_period`` (0 < T <= 1000 s) are single numbers, as :func:`pendulum_inertia`
    takes them.

    Returns
    -------
    PendulumInertiaCurve

    Examples
    --------
    >>> c = pendulum_inertia_sweep(10188.0, 2.0087, 9.806, 3.694)
    >>> round(c.shortest_period, 3), c.periods.size
    (2.844, 60)
    """
    for name, value in (("mass", mass), ("pivot_to_cg", pivot_to_cg), ("gravity", gravity)):
        v.real(name, value, scalar=True)
    measured_period = v.in_range(
        "measured_period", measured_period, 0.0, 1e3, "s", lo_open=True, scalar=True
    )
    t_min = minimum_pendulum_period(pivot_to_cg, gravity)
    if t_min > 999.0:
        raise InputError(
            "gravity",
            gravity,
            f"large enough that the shortest period (here {t_min:.3g} s, with pivot_to_cg = "
            f"{pivot_to_cg:g} m) is under 1000 s",
            "m/s^2",
        )
    if periods is None:
        T = np.linspace(t_min + 0.05, max(4.5, t_min + 0.1), 60)
    else:
        T = v.curve_values("periods", periods, "s", most=1000)
    try:
        inertia = pendulum_inertia(T, mass, pivot_to_cg, gravity)
    except InputError as e:
        if e.name != "period":
            raise
        raise InputError("periods", e.value, e.valid, "s") from None
    inertia = np.array(inertia, dtype=float, ndmin=1)
    for a in (T, inertia):
        a.setflags(write=False)
    return PendulumInertiaCurve(T, inertia, float(measured_period), float(t_min))
