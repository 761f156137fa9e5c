"""Lateral overturning in a steady turn (section 14.9, eqs 14.53--14.56).

In a steady turn the outward D'Alembert force ``m u^2/R`` acts at the CG. The tractor
starts to tip about the axis through the outer (here: left) rear and front contacts
when the moment of that force about the axis equals the restoring moment of the weight
(eqs 14.53--14.56). For a tricycle (narrow-front) tractor the axis runs from the left
rear contact to the front contact, ``y1 = (rear tread - front tread)/2`` to the right
of it. Axes of section 14.9: origin on the ground under the left rear wheel, ``i``
forward, ``j`` to the right, ``k`` down.

* :class:`TippingAxis` / :func:`tipping_axis` -- eq. 14.54 geometry and eqs 14.55--14.56,
* :class:`FrontLoader`, :func:`lateral_cg` -- CG of tractor plus loader and load,
* :func:`overturn_speed` -- eq. 14.53 (vectorised over the turn radius),
* :func:`tipping_moment` -- the net moment about the tipping axis at a speed,
* :func:`lateral_overturn` -- speed, overturn speed, moment and ``status`` together.

:mod:`tractorlib.stability` re-exports every public name of this module.

Examples
--------
Problem 14.11 (R = 7 m; without and with the loaded front-end loader):

>>> from tractorlib import load_tractor
>>> t = load_tractor()
>>> round(overturn_speed(t, 7.0), 2)                                         # m/s
6.49
>>> round(overturn_speed(t, 7.0, FrontLoader(9000.0, 2.0, 1.75)), 2)
6.05
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import _validate as v
from .errors import InputError
from .measurement import Part, combine_parts
from .results import Result, result, scalar_or_array
from .tractor import _tractor
from .units import GRAVITY

__all__ = [
    "TippingAxis",
    "tipping_axis",
    "FrontLoader",
    "LateralCG",
    "lateral_cg",
    "overturn_speed_from_geometry",
    "overturn_speed",
    "tipping_moment",
    "LateralOverturnResult",
    "lateral_overturn",
]


#: Largest length accepted here (wheelbase, treads, CG coordinates, turn radius), m: it
#: keeps every product of the formulas finite.
_SIZE = 1e3


def _length(name, value, scalar=False):
    return v.in_range(name, value, -_SIZE, _SIZE, "m", scalar=scalar)


@dataclass(frozen=True)
class TippingAxis:
    """The axis through the left rear and left front contacts (eq. 14.54).

    Parameters
    ----------
    wheelbase : float, m -- L, 0 < L <= 1000
    y1 : float, m -- lateral offset of the left front contact to the right of the
        left rear contact, 0 <= y1 <= 1000

    Both are single numbers; they are kept as floats.

    Examples
    --------
    >>> ax = TippingAxis(2.675, 0.75)
    >>> round(ax.B, 4), round(math.degrees(ax.gamma), 3)
    (2.7782, 15.662)
    """

    wheelbase: float
    y1: float

    def __post_init__(self):
        big_l = v.in_range("wheelbase", self.wheelbase, 0.0, _SIZE, "m", lo_open=True, scalar=True)
        y1 = v.in_range("y1", self.y1, 0.0, _SIZE, "m", scalar=True)
        object.__setattr__(self, "wheelbase", float(big_l))
        object.__setattr__(self, "y1", float(y1))

    @property
    def B(self):
        """Distance between the two contacts, sqrt(L^2 + y1^2), m."""
        return math.hypot(self.wheelbase, self.y1)

    @property
    def unit(self):
        """Unit vector l = (L/B) i + (y1/B) j (+ 0 k), eq. 14.54."""
        return np.array([self.wheelbase / self.B, self.y1 / self.B, 0.0])

    @property
    def gamma(self):
        """Angle between the axis and the i direction, atan(y1/L), rad (eq. 14.53)."""
        return math.atan2(self.y1, self.wheelbase)

    def foot_distance(self, x_cg, y_cg):
        """E = r_cg . l = (x_cg L + y_cg y1)/B, m (eq. 14.55).

        ``x_cg``, ``y_cg`` (m, abs <= 1000) broadcast together.

        >>> round(TippingAxis(2.675, 0.75).foot_distance(1.1965, 1.0), 4)
        1.422
        """
        x, y = self._point(x_cg, y_cg)
        return scalar_or_array((x * self.wheelbase + y * self.y1) / self.B)

    @staticmethod
    def _point(x_cg, y_cg):
        x, y = _length("x_cg", x_cg), _length("y_cg", y_cg)
        v.broadcast(x_cg=x, y_cg=y)
        return np.asarray(x), np.asarray(y)

    def arm(self, x_cg, y_cg):
        """A: horizontal distance from the axis to the CG, m (eq. 14.56, via E and r_t).

        >>> round(TippingAxis(2.675, 0.75).arm(1.1965, 1.0), 4)
        0.6399
        """
        x, y = self._point(x_cg, y_cg)
        e = (x * self.wheelbase + y * self.y1) / self.B
        rx = x - e * self.wheelbase / self.B
        ry = y - e * self.y1 / self.B
        return scalar_or_array(np.sqrt(rx**2 + ry**2))

    def side(self, x_cg, y_cg):
        """Signed lateral offset of a ground point from the axis, m: > 0 to the right
        (inside the tractor), ``(y L - x y1)/B``.

        >>> round(TippingAxis(2.675, 0.75).side(1.1965, 1.0), 4)
        0.6399
        """
        x, y = self._point(x_cg, y_cg)
        return scalar_or_array((y * self.wheelbase - x * self.y1) / self.B)


def tipping_axis(wheelbase, front_tread, rear_tread):
    """Tipping axis of a tricycle (narrow-front) tractor: ``y1 = (rear - front tread)/2``.

    Parameters
    ----------
    wheelbase : float, m -- 0 < wheelbase <= 1000
    front_tread : float, m -- 0 for a single front wheel, <= rear_tread
    rear_tread : float, m -- 0 < rear_tread <= 1000

    Single numbers (not lists or arrays).

    >>> tipping_axis(2.675, 0.5, 2.0).y1
    0.75
    """
    big_l = v.in_range("wheelbase", wheelbase, 0.0, _SIZE, "m", lo_open=True, scalar=True)
    rt = v.in_range("rear_tread", rear_tread, 0.0, _SIZE, "m", lo_open=True, scalar=True)
    ft = v.finite("front_tread", front_tread, "m", scalar=True)
    if not 0.0 <= ft <= rt:
        raise InputError("front_tread", ft, f"0 <= front_tread <= rear_tread = {rt:g} m", "m")
    return TippingAxis(big_l, (rt - ft) / 2)


@dataclass(frozen=True)
class FrontLoader:
    """A front-end loader (with its load) as a point weight in the tractor's mid-plane.

    Parameters
    ----------
    weight : float, N -- loader plus bucket load, 0 < weight <= 1e8
    ahead : float, m -- combined CG ahead of the rear-axle centre, abs <= 1000
    above : float, m -- combined CG above the rear-axle centre, abs <= 1000

    Single numbers (not lists or arrays); they are kept as floats.

    >>> FrontLoader(4000.0 + 5000.0, 2.0, 1.75).weight
    9000.0
    """

    weight: float
    ahead: float
    above: float

    def __post_init__(self):
        w = v.in_range("weight", self.weight, 0.0, 1e8, "N", lo_open=True, scalar=True)
        object.__setattr__(self, "weight", float(w))
        for name in ("ahead", "above"):
            object.__setattr__(self, name, float(_length(name, getattr(self, name), scalar=True)))


@result
class LateralCG(Result):
    """CG for the lateral-overturn analysis, section 14.9 axes.

    Attributes
    ----------
    weight : float, N
    x, y : float, m -- ahead of and to the right of the left rear contact
    z : float, m -- above the ground

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> lateral_cg(load_tractor())
    LateralCG(weight=9.99e+04 N, x=1.196 m, y=1 m, z=1.083 m)
    """

    _units = {"weight": "N", "x": "m", "y": "m", "z": "m"}

    weight: float
    x: float
    y: float
    z: float


def _treads(tractor):
    for name in ("front_tread", "rear_tread"):
        if getattr(tractor, name) is None:
            raise InputError(
                f"tractor.{name}", None, "a tread width > 0 m (set it in the data file)"
            )
    return tractor.front_tread, tractor.rear_tread


def lateral_cg(tractor, loader=None):
    """CG of the tractor (plus an optional front-end loader) in section 14.9 axes.

    ``x_cg = l``, ``y_cg = rear tread / 2`` (symmetric tractor), ``z_cg = r_r + h``. With a
    loader the combined CG comes from :func:`tractorlib.measurement.combine_parts`.

    Parameters
    ----------
    tractor : Tractor
    loader : FrontLoader, optional

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> cg = lateral_cg(load_tractor(), FrontLoader(9000.0, 2.0, 1.75))
    >>> round(cg.x, 4), round(cg.z, 4)
    (1.2629, 1.2115)
    """
    _, rt = _treads(_tractor(tractor))
    body = Part(tractor.mass, tractor.cg_ahead, tractor.cg_height)
    weight = tractor.weight
    if loader is not None:
        v.instance("loader", loader, FrontLoader, "a FrontLoader or None")
        body = combine_parts(
            body, Part(loader.weight / tractor.gravity, loader.ahead, loader.above)
        )
        weight = body.mass * tractor.gravity
    return LateralCG(weight=weight, x=body.x, y=rt / 2, z=tractor.r_r + body.z)


def _check_cg_inside(axis, x_cg, y_cg, z_cg):
    z = v.in_range("z_cg", z_cg, 0.0, _SIZE, "m", lo_open=True)
    x = np.asarray(v.in_range("x_cg", x_cg, 0.0, axis.wheelbase, "m", lo_open=True, hi_open=True))
    y = np.asarray(_length("y_cg", y_cg))
    v.broadcast(x_cg=x, y_cg=y, z_cg=z)
    lo = x * axis.y1 / axis.wheelbase
    bad = y <= lo
    if np.any(bad):
        raise InputError(
            "y_cg",
            v.first_where(y, bad),
            f"> y1 x_cg / L = {v.first_where(lo, bad):.6g} m (the CG must lie inside the "
            "support triangle, to the right of the tipping axis)",
            "m",
        )


def overturn_speed_from_geometry(x_cg, y_cg, z_cg, axis, radius, gravity=GRAVITY):
    """Speed at which a steady turn starts to tip the vehicle about ``axis`` (eq. 14.53).

    ``u_s = sqrt(g A R / (z_cg cos(gamma)))`` with ``A`` from eq. 14.56.

    Parameters
    ----------
    x_cg, y_cg : float or array, m -- CG in the ground plane (section 14.9 axes); it must
        lie to the right of the tipping axis (inside the support triangle), 0 < x_cg < L
    z_cg : float or array, m -- CG height above the ground, 0 < z_cg <= 1000
    axis : TippingAxis
    radius : float or array, m -- R, radius of the CG's circle, 0 < R <= 1e6
    gravity : float, m/s^2 -- 0 < g <= 30, default :data:`tractorlib.units.GRAVITY` (the
        book's 9.806)

    ``x_cg``, ``y_cg``, ``z_cg`` and ``radius`` broadcast together.

    Returns
    -------
    float or ndarray, m/s

    >>> round(overturn_speed_from_geometry(1.1965, 1.0, 1.0827, TippingAxis(2.675, 0.75), 7.0), 2)
    6.49
    """
    v.instance("axis", axis, TippingAxis)
    _check_cg_inside(axis, x_cg, y_cg, z_cg)
    r = np.asarray(v.in_range("radius", radius, 0.0, _RADIUS_MAX, "m", lo_open=True))
    g = v.in_range("gravity", gravity, 0.0, 30.0, "m/s^2", lo_open=True, scalar=True)
    x, y, z = (np.asarray(a, float) for a in (x_cg, y_cg, z_cg))
    v.broadcast(x_cg=x, y_cg=y, z_cg=z, radius=r)
    a = np.asarray(axis.arm(x, y))
    return scalar_or_array(np.sqrt(g * a * r / (z * math.cos(axis.gamma))))


#: Largest turn radius accepted, m (beyond it the turn is straight running).
_RADIUS_MAX = 1e6


def _tractor_geometry(tractor, radius, loader):
    ft, rt = _treads(_tractor(tractor))
    axis = tipping_axis(tractor.wheelbase, ft, rt)
    cg = lateral_cg(tractor, loader)
    _check_cg_inside(axis, cg.x, cg.y, cg.z)
    r = np.asarray(v.in_range("radius", radius, rt / 2, _RADIUS_MAX, "m", lo_open=True))
    return axis, cg, r


def overturn_speed(tractor, radius, loader=None):
    """Overturn speed u_s of a tricycle tractor in a steady turn (eqs 14.53--14.56).

    Parameters
    ----------
    tractor : Tractor -- uses ``front_tread``, ``rear_tread``, ``wheelbase``, ``cg_ahead``,
        ``cg_height``, ``r_r`` (rolling radius) and ``gravity``
    radius : float or array, m -- radius of the CG's circle, rear_tread/2 < R <= 1e6 (the
        inner rear wheel must stay on the inside of the turn centre)
    loader : FrontLoader, optional

    Returns
    -------
    float or ndarray, m/s

    Examples
    --------
    >>> import numpy as np
    >>> from tractorlib import load_tractor
    >>> np.round(overturn_speed(load_tractor(), [5.0, 7.0, 10.0]), 2)
    array([5.49, 6.49, 7.76])
    """
    axis, cg, r = _tractor_geometry(tractor, radius, loader)
    return overturn_speed_from_geometry(cg.x, cg.y, cg.z, axis, r, tractor.gravity)


def _speed(speed):
    return v.in_range("speed", speed, 0.0, 1e3, "m/s")


def tipping_moment(tractor, speed, radius, loader=None):
    """Net moment about the tipping axis in a steady turn, N m (positive = overturning).

    ``M = (W/g) u^2/R z_cg cos(gamma) - W A`` (the two terms of eq. 14.53). Negative values
    are the margin left; it is zero at the overturn speed. ``speed`` and ``radius``
    broadcast together.

    Parameters
    ----------
    tractor : Tractor
    speed : float or array, m/s -- forward speed u of the CG, 0 <= u <= 1000
    radius : float or array, m -- rear_tread/2 < R <= 1e6
    loader : FrontLoader, optional

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> t = load_tractor()
    >>> tipping_moment(t, 6.2, 7.0) < 0 < tipping_moment(t, 6.2, 7.0, FrontLoader(9000.0, 2.0, 1.75))
    True
    """
    u = np.asarray(_speed(speed))
    axis, cg, r = _tractor_geometry(tractor, radius, loader)
    v.broadcast(speed=u, radius=r)
    a = axis.arm(cg.x, cg.y)
    m = cg.weight / tractor.gravity
    return scalar_or_array(m * u**2 / r * cg.z * math.cos(axis.gamma) - cg.weight * a)


@result
class LateralOverturnResult(Result):
    """Steady-turn overturn check (section 14.9), from :func:`lateral_overturn`.

    Attributes
    ----------
    speed, radius : float or ndarray -- m/s, m
    overturn_speed : float or ndarray, m/s -- u_s (eq. 14.53)
    moment : float or ndarray, N m -- net moment about the tipping axis (> 0 tips)
    restoring_moment : float, N m -- W A
    status : str or ndarray -- ``"overturn"`` (speed >= u_s) or ``"ok"`` per element, words
        of :data:`tractorlib.results.STATUS`
    ok : bool or ndarray -- ``status == "ok"`` (from :class:`~tractorlib.results.Result`)
    in_danger : bool or ndarray -- ``status == "overturn"`` (the older name)
    speed_margin : float or ndarray, m/s -- u_s - u

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> lateral_overturn(load_tractor(), 6.2, 7.0)
    LateralOverturnResult(status='ok', speed=6.2 m/s, radius=7 m, overturn_speed=6.491 m/s, moment=-5598 N m)
    """

    speed: object
    radius: object
    overturn_speed: object
    moment: object
    restoring_moment: float
    status: object

    _summary = ("status", "speed", "radius", "overturn_speed", "moment")
    _units = {
        "speed": "m/s",
        "radius": "m",
        "overturn_speed": "m/s",
        "moment": "N m",
        "restoring_moment": "N m",
        "speed_margin": "m/s",
    }

    @property
    def in_danger(self):
        """True (or a boolean array) where the turn tips the tractor: ``status == "overturn"``."""
        st = np.asarray(self.status)
        return bool(st == "overturn") if st.ndim == 0 else st == "overturn"

    @property
    def speed_margin(self):
        """u_s - u, m/s (negative when the turn tips the tractor)."""
        return scalar_or_array(np.asarray(self.overturn_speed) - np.asarray(self.speed))


def lateral_overturn(tractor, speed, radius, loader=None):
    """Overturn speed, tipping moment and verdict for a steady turn (section 14.9).

    Parameters
    ----------
    tractor : Tractor
    speed : float or array, m/s -- 0 <= u <= 1000
    radius : float or array, m -- rear_tread/2 < R <= 1e6; broadcasts with ``speed``
    loader : FrontLoader, optional

    Returns
    -------
    LateralOverturnResult

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> r = lateral_overturn(load_tractor(), 6.2, 7.0)
    >>> r.status, r.ok, round(r.speed_margin, 2)
    ('ok', True, 0.29)
    """
    u = np.asarray(_speed(speed))
    _, _, r = _tractor_geometry(tractor, radius, loader)
    v.broadcast(speed=u, radius=r)
    us = np.asarray(overturn_speed(tractor, radius, loader))
    moment = np.asarray(tipping_moment(tractor, u, radius, loader))
    axis, cg, _ = _tractor_geometry(tractor, radius, loader)
    danger = np.broadcast_to(u, v.broadcast_shape(u, us)) >= us
    status = np.where(danger, "overturn", "ok")
    if status.ndim == 0:
        status = str(status)
    return LateralOverturnResult(
        speed=scalar_or_array(np.asarray(u, float)),
        radius=scalar_or_array(r),
        overturn_speed=scalar_or_array(us),
        moment=scalar_or_array(moment),
        restoring_moment=float(cg.weight * axis.arm(cg.x, cg.y)),
        status=status,
    )
