"""Rearward overturning (section 14.6) and lateral overturning in a steady turn (section 14.9).

Rearward overturning
--------------------
Once the front wheels leave the ground the chassis (everything except the rear wheels)
pivots about the rear-axle centre. Eq. 14.26 is the moment balance about that axle, with
the drive torque, the drawbar force, the weight and the D'Alembert forces of an
accelerating axle; with all of those but the weight removed it reduces to eq. 14.27.
Integrating 14.27 once over the angle (an energy balance) gives eq. 14.29: the pitch rate
that, at a given angle, just carries the chassis up to its balance point, where the line
from the axle to the chassis CG is vertical (``theta1c + beta + theta = pi/2``). A faster
rotation carries it over.

* :func:`chassis_pitch_acceleration` -- eq. 14.26 (vectorised),
* :func:`static_instability_angle` -- the balance angle,
* :func:`critical_pitch_rate` -- eq. 14.29 (vectorised over angle and slope),
* :func:`simulate_rearward_pitch` -- eq. 14.27 (optionally preceded by a clutch-engaged
  phase under eq. 14.26 with a constant axle torque), integrated with
  :func:`scipy.integrate.solve_ivp`; returns a :class:`RearwardPitchResult` whose
  ``outcome`` is ``"overturns"`` or ``"recovers"``.

Lateral overturning in a turn
-----------------------------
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
* :func:`lateral_overturn` -- speed, overturn speed, moment and verdict together.

Examples
--------
Problem 14.8 (beta = 15 deg, clutch released at theta = 20 deg):

>>> import math
>>> from tractorlib import load_tractor
>>> t = load_tractor()
>>> round(critical_pitch_rate(t, math.radians(20), math.radians(15)), 2)    # rad/s
1.31

Problem 14.11 (R = 7 m; without and with the loaded front-end loader):

>>> round(overturn_speed(t, 7.0), 2)                                         # m/s
6.49
>>> round(overturn_speed(t, 7.0, FrontLoader(9000.0, 2.0, 1.75)), 2)
6.05
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from . import _validate as v
from .errors import InputError
from .measurement import Part, combine_parts

__all__ = [
    "ChassisPivot",
    "chassis_pivot",
    "chassis_pitch_acceleration",
    "static_instability_angle",
    "critical_pitch_rate",
    "RearwardPitchResult",
    "simulate_rearward_pitch",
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

_HALF_PI = math.pi / 2


def _out(a):
    a = np.asarray(a, dtype=float)
    return float(a) if a.ndim == 0 else a


def _slope(slope):
    return v.in_range("slope", slope, -_HALF_PI, _HALF_PI, "rad", lo_open=True, hi_open=True)


# ============================================================ rearward overturn (14.6)
@dataclass(frozen=True)
class ChassisPivot:
    """The chassis as a body hinged at the rear-axle centre (section 14.6).

    Attributes
    ----------
    mass : float, kg -- m_c
    weight : float, N -- W_c
    h1c : float, m -- distance axle centre -> chassis CG
    theta1c : float, rad -- inclination of that line above the ground direction
    inertia_cg : float, kg m^2 -- I_yyc about the chassis CG
    inertia_axle : float, kg m^2 -- I_yyc + m_c h1c^2 (the coefficient in 14.26-14.29)
    """

    mass: float
    weight: float
    h1c: float
    theta1c: float
    inertia_cg: float
    inertia_axle: float

    def energy(self, theta, theta_dot, slope=0.0):
        """Kinetic plus potential energy about the fixed axle, J (the integral of eq. 14.27).

        ``1/2 (I_yyc + m_c h1c^2) theta'^2 + W_c h1c sin(theta1c + beta + theta)``; it is
        constant along a free rotation (eq. 14.28), which is how eq. 14.29 follows.
        """
        th = np.asarray(theta, dtype=float)
        return _out(
            0.5 * self.inertia_axle * np.asarray(theta_dot, dtype=float) ** 2
            + self.weight * self.h1c * np.sin(self.theta1c + slope + th)
        )


def chassis_pivot(tractor):
    """Chassis properties for the rearward-overturn equations, from ``tractor.chassis``.

    Parameters
    ----------
    tractor : Tractor

    Returns
    -------
    ChassisPivot

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> c = chassis_pivot(load_tractor())
    >>> round(c.weight / 1e3, 4), round(c.inertia_axle)     # kN, kg m^2
    (85.8635, 42734)
    """
    c = tractor.chassis
    h1c = math.hypot(c.x, c.z)
    if h1c <= 0:
        raise InputError("chassis CG distance from the rear axle", h1c, "> 0 m", "m")
    return ChassisPivot(
        mass=c.mass,
        weight=c.mass * tractor.gravity,
        h1c=h1c,
        theta1c=math.atan2(c.z, c.x),
        inertia_cg=c.inertia,
        inertia_axle=c.inertia + c.mass * h1c**2,
    )


def chassis_pitch_acceleration(
    tractor,
    theta,
    slope=0.0,
    drawbar_force=0.0,
    drawbar_angle=0.0,
    axle_torque=0.0,
    x_acc=0.0,
    z_acc=0.0,
):
    """Pitch acceleration of the chassis about the rear axle, front wheels off (eq. 14.26).

    ``(I_yyc + m_c h1c^2) theta'' = T_r - W_c h1c cos(theta1c + beta + theta)
    - P cos(alpha) h3 cos(phi0 - theta) + P sin(alpha) h3 sin(phi0 - theta)
    + m_c z_w'' h1c cos(theta1c + theta) + m_c x_w'' h1c sin(theta1c + theta)``

    The chassis properties come from ``tractor.chassis`` and the hitch (h3, phi0) from
    ``tractor.hitch``; the current hitch angle is ``phi0 - theta``. Positive is nose-up.
    All array arguments broadcast together.

    Parameters
    ----------
    tractor : Tractor
    theta : float or array, rad -- pitch from the static attitude, 0 <= theta <= pi
    slope : float or array, rad -- beta, uphill positive, |beta| < pi/2
    drawbar_force : float or array, N -- P >= 0
    drawbar_angle : float or array, rad -- alpha (below the ground direction), |alpha| < pi/2
    axle_torque : float or array, N m -- T_r on the rear wheels (its reaction lifts the nose)
    x_acc, z_acc : float or array, m/s^2 -- rear-axle accelerations x_w'', z_w''
        (X forward along the ground, Z into the ground)

    Returns
    -------
    float or ndarray, rad/s^2

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> t = load_tractor()
    >>> round(chassis_pitch_acceleration(t, 0.0), 3)            # gravity alone: nose down
    -2.797
    >>> chassis_pitch_acceleration(t, 0.0, axle_torque=150e3) > 0
    True
    """
    th = v.in_range("theta", theta, 0.0, math.pi, "rad")
    beta = _slope(slope)
    p = v.nonnegative("drawbar_force", drawbar_force, "N")
    alpha = v.in_range(
        "drawbar_angle", drawbar_angle, -_HALF_PI, _HALF_PI, "rad", lo_open=True, hi_open=True
    )
    tr = v.finite("axle_torque", axle_torque, "N m")
    xa = v.finite("x_acc", x_acc, "m/s^2")
    za = v.finite("z_acc", z_acc, "m/s^2")
    c = chassis_pivot(tractor)
    h3, phi0 = tractor.hitch.h3, tractor.hitch.phi0
    th = np.asarray(th)
    moment = (
        tr
        - c.weight * c.h1c * np.cos(c.theta1c + beta + th)
        - p * np.cos(alpha) * h3 * np.cos(phi0 - th)
        + p * np.sin(alpha) * h3 * np.sin(phi0 - th)
        + c.mass * za * c.h1c * np.cos(c.theta1c + th)
        + c.mass * xa * c.h1c * np.sin(c.theta1c + th)
    )
    return _out(moment / c.inertia_axle)


def static_instability_angle(tractor, slope=0.0):
    """Pitch angle at which the chassis CG is straight above the rear axle, rad.

    The balance point of eq. 14.27: ``theta1c + beta + theta = pi/2``, so
    ``theta_static = pi/2 - theta1c - beta``. A negative value means the chassis CG is
    already behind the axle at theta = 0 (the slope alone overturns the chassis).

    Parameters
    ----------
    tractor : Tractor
    slope : float or array, rad -- beta, |beta| < pi/2

    Examples
    --------
    >>> import math
    >>> from tractorlib import load_tractor
    >>> round(math.degrees(static_instability_angle(load_tractor(), math.radians(15))), 2)
    65.92
    """
    beta = _slope(slope)
    c = chassis_pivot(tractor)
    return _out(_HALF_PI - c.theta1c - np.asarray(beta))


def critical_pitch_rate(tractor, theta, slope=0.0):
    """Pitch rate at ``theta`` that just carries the chassis to static instability (eq. 14.29).

    ``1/2 (I_yyc + m_c h1c^2) theta_s'^2 = W_c h1c [1 - sin(theta1c + beta + theta_s)]``

    Rear axle fixed, no drive torque, no drawbar load (the 14.27 conditions). A tractor
    pitching back faster than this at ``theta`` overturns; slower, it falls back.

    Parameters
    ----------
    tractor : Tractor
    theta : float or array, rad -- 0 <= theta <= the static-instability angle
    slope : float or array, rad -- beta; broadcasts with ``theta``

    Returns
    -------
    float or ndarray, rad/s

    Raises
    ------
    InputError
        ``theta`` beyond the static-instability angle (the tractor is already going
        over), or a slope so steep that there is no stable attitude.

    Examples
    --------
    >>> import numpy as np
    >>> from tractorlib import load_tractor
    >>> t = load_tractor()
    >>> np.round(critical_pitch_rate(t, np.radians([0, 10, 20]), np.radians(15)), 3)
    array([1.831, 1.578, 1.313])
    """
    th = np.asarray(v.in_range("theta", theta, 0.0, math.pi, "rad"))
    beta = np.asarray(_slope(slope))
    c = chassis_pivot(tractor)
    _check_below_static(c, th, beta, "theta")
    energy = c.weight * c.h1c * (1.0 - np.sin(c.theta1c + beta + th))
    return _out(np.sqrt(np.maximum(2.0 * energy / c.inertia_axle, 0.0)))


def _first(values, mask):
    """First element of ``values`` where ``mask`` holds (both broadcast together)."""
    shape = _bshape(values, mask)
    return float(np.broadcast_to(values, shape)[np.broadcast_to(mask, shape)].flat[0])


def _bshape(*arrays):
    return np.broadcast(*[np.asarray(a) for a in arrays]).shape


def _check_below_static(c, th, beta, name, strict=False):
    """Raise unless every theta lies at or below (strict: below) the balance angle."""
    limit = _HALF_PI - c.theta1c - beta
    steep = np.broadcast_to(limit < 0, _bshape(th, beta))
    if np.any(steep):
        raise InputError(
            "slope",
            _first(beta, steep),
            f"< pi/2 - theta1c = {_HALF_PI - c.theta1c:.6g} rad (on a steeper slope the "
            "chassis CG is behind the rear axle: no stable attitude)",
            "rad",
        )
    bad = th >= limit if strict else th > limit + 1e-12
    if np.any(bad):
        rel = "<" if strict else "<="
        raise InputError(
            name,
            _first(th, bad),
            f"0 <= {name} {rel} {_first(limit, bad):.6g} rad, the static-instability "
            "angle pi/2 - theta1c - slope",
            "rad",
        )


@dataclass(frozen=True)
class RearwardPitchResult:
    """History of a rearward pitch-up (eqs 14.26--14.27), from :func:`simulate_rearward_pitch`.

    Attributes
    ----------
    t, theta, theta_dot : ndarray -- s, rad, rad/s, sampled uniformly in each phase
        and ending at the terminating event
    outcome : str -- ``"overturns"`` (reached the static-instability angle),
        ``"recovers"`` (fell back to theta = 0, front wheels down; at t = 0 when the
        front never lifts) or
        ``"undetermined"`` (neither within ``t_max``)
    event_time : float or None, s -- time of the terminating event
    theta_static : float, rad -- the static-instability angle
    declutch_time : float or None, s -- end of the axle-torque phase, if there was one
    theta_max : float, rad -- largest angle reached
    slope : float, rad
    """

    t: np.ndarray
    theta: np.ndarray
    theta_dot: np.ndarray
    outcome: str
    event_time: object
    theta_static: float
    declutch_time: object
    theta_max: float
    slope: float

    @property
    def overturns(self):
        return self.outcome == "overturns"

    def plot(self, ax=None):
        """Plot theta (deg) against time with the static-instability angle; returns the lines."""
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots()
        lines = ax.plot(self.t, np.degrees(self.theta), label="pitch angle")
        lines.append(
            ax.axhline(
                math.degrees(self.theta_static), ls="--", color="C3", label="static instability"
            )
        )
        if self.declutch_time is not None:
            lines.append(
                ax.axvline(self.declutch_time, ls=":", color="0.5", label="clutch released")
            )
        ax.set_xlabel("time (s)")
        ax.set_ylabel("theta (deg)")
        ax.set_title(f"rearward pitch: {self.outcome}")
        ax.legend()
        return lines


def _event_outcome(sol):
    """Outcome of one solve_ivp phase whose first two events are (over, back)."""
    if sol.t_events[0].size:
        return "overturns", float(sol.t_events[0][0])
    if sol.t_events[1].size:
        return "recovers", float(sol.t_events[1][0])
    return "undetermined", None


def simulate_rearward_pitch(
    tractor,
    theta0,
    theta_dot0,
    slope=0.0,
    axle_torque=0.0,
    declutch_angle=None,
    t_max=30.0,
    points=200,
    rtol=1e-9,
    atol=1e-12,
):
    """Integrate the chassis pitch about a fixed rear axle (eqs 14.26 and 14.27).

    Phase 1 (only if ``axle_torque`` is non-zero): eq. 14.26 with the constant torque
    ``T_r`` and no drawbar load, until theta reaches ``declutch_angle`` (the clutch is
    released; with ``declutch_angle=None`` the torque stays on). Phase 2: eq. 14.27, the
    free rotation under gravity. The run stops when theta reaches the static-instability
    angle (``"overturns"``) or falls back to 0 (``"recovers"``).

    Parameters
    ----------
    tractor : Tractor
    theta0 : float, rad -- initial pitch, 0 <= theta0 < static-instability angle
    theta_dot0 : float, rad/s -- initial pitch rate (finite)
    slope : float, rad -- beta
    axle_torque : float, N m -- T_r during phase 1
    declutch_angle : float or None, rad -- theta at which the torque is removed
    t_max : float, s -- give up (outcome ``"undetermined"``) after this time
    points : int -- samples per phase in the returned history
    rtol, atol : float -- solver tolerances (DOP853)

    Returns
    -------
    RearwardPitchResult

    Examples
    --------
    >>> import math
    >>> from tractorlib import load_tractor
    >>> t = load_tractor()
    >>> simulate_rearward_pitch(t, math.radians(20), 1.6, math.radians(15)).outcome
    'overturns'
    >>> simulate_rearward_pitch(t, math.radians(20), 1.2, math.radians(15)).outcome
    'recovers'
    """
    beta = float(_slope(slope))
    c = chassis_pivot(tractor)
    th0 = float(v.in_range("theta0", theta0, 0.0, math.pi, "rad"))
    _check_below_static(c, np.asarray(th0), np.asarray(beta), "theta0", strict=True)
    w0 = float(v.finite("theta_dot0", theta_dot0, "rad/s"))
    tr = float(v.finite("axle_torque", axle_torque, "N m"))
    t_end = float(v.positive("t_max", t_max, "s"))
    n = v.integer_at_least("points", points, 2)
    v.positive("rtol", rtol)
    v.positive("atol", atol)
    th_s = _HALF_PI - c.theta1c - beta
    if declutch_angle is not None:
        dc = float(v.in_range("declutch_angle", declutch_angle, 0.0, math.pi, "rad"))
        if tr == 0.0:
            raise InputError(
                "declutch_angle", dc, "None when axle_torque = 0 (nothing to release)", "rad"
            )
        if dc <= th0:
            raise InputError("declutch_angle", dc, f"> theta0 = {th0:.6g} rad", "rad")
    else:
        dc = None
    wh = c.weight * c.h1c

    def rhs(torque):
        def f(_t, y):
            return [y[1], (torque - wh * math.cos(c.theta1c + beta + y[0])) / c.inertia_axle]

        return f

    def over(_t, y):
        return y[0] - th_s

    over.terminal, over.direction = True, 1.0

    def back(_t, y):
        return y[0]

    back.terminal, back.direction = True, -1.0

    phases = []
    state, t0, declutch_time = [th0, w0], 0.0, None
    outcome, event_time = "undetermined", None
    if tr != 0.0:
        events = [over, back]
        if dc is not None:

            def release(_t, y):
                return y[0] - dc

            release.terminal, release.direction = True, 1.0
            events.append(release)
        sol = solve_ivp(
            rhs(tr),
            (t0, t_end),
            state,
            method="DOP853",
            events=events,
            dense_output=True,
            rtol=rtol,
            atol=atol,
        )
        phases.append(sol)
        outcome, event_time = _event_outcome(sol)
        if outcome == "undetermined":
            if dc is not None and sol.t_events[2].size:
                declutch_time = t0 = float(sol.t_events[2][0])
                state = [dc, float(sol.y_events[2][0][1])]
            else:
                t0 = None
    if outcome == "undetermined" and t0 is not None and (tr == 0.0 or declutch_time is not None):
        sol = solve_ivp(
            rhs(0.0),
            (t0, t_end),
            state,
            method="DOP853",
            events=[over, back],
            dense_output=True,
            rtol=rtol,
            atol=atol,
        )
        phases.append(sol)
        outcome, event_time = _event_outcome(sol)

    ts, ys = [], []
    for k, sol in enumerate(phases):
        tt = np.linspace(sol.t[0], sol.t[-1], n if sol.t[-1] > sol.t[0] else 1)
        yy = sol.sol(tt)
        yy[:, -1] = sol.y[:, -1]  # the event state exactly
        if k:  # the junction is already in the previous phase
            tt, yy = tt[1:], yy[:, 1:]
        ts.append(tt)
        ys.append(yy)
    t_all = np.concatenate(ts)
    y_all = np.concatenate(ys, axis=1)
    return RearwardPitchResult(
        t=t_all,
        theta=y_all[0],
        theta_dot=y_all[1],
        outcome=outcome,
        event_time=event_time,
        theta_static=th_s,
        declutch_time=declutch_time,
        theta_max=float(np.max(y_all[0])),
        slope=beta,
    )


# ============================================================ lateral overturn (14.9)
@dataclass(frozen=True)
class TippingAxis:
    """The axis through the left rear and left front contacts (eq. 14.54).

    Parameters
    ----------
    wheelbase : float, m -- L > 0
    y1 : float, m -- lateral offset of the left front contact to the right of the
        left rear contact, >= 0

    Examples
    --------
    >>> ax = TippingAxis(2.675, 0.75)
    >>> round(ax.B, 4), round(math.degrees(ax.gamma), 3)
    (2.7782, 15.662)
    """

    wheelbase: float
    y1: float

    def __post_init__(self):
        v.positive("wheelbase", self.wheelbase, "m")
        v.nonnegative("y1", self.y1, "m")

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
        """E = r_cg . l = (x_cg L + y_cg y1)/B, m (eq. 14.55)."""
        return (np.asarray(x_cg) * self.wheelbase + np.asarray(y_cg) * self.y1) / self.B

    def arm(self, x_cg, y_cg):
        """A: horizontal distance from the axis to the CG, m (eq. 14.56, via E and r_t).

        >>> round(TippingAxis(2.675, 0.75).arm(1.1965, 1.0), 4)
        0.6399
        """
        e = self.foot_distance(x_cg, y_cg)
        rx = np.asarray(x_cg) - e * self.wheelbase / self.B
        ry = np.asarray(y_cg) - e * self.y1 / self.B
        return _out(np.sqrt(rx**2 + ry**2))

    def side(self, x_cg, y_cg):
        """Signed lateral offset of a ground point from the axis, m: > 0 to the right
        (inside the tractor), ``(y L - x y1)/B``."""
        return _out((np.asarray(y_cg) * self.wheelbase - np.asarray(x_cg) * self.y1) / self.B)


def tipping_axis(wheelbase, front_tread, rear_tread):
    """Tipping axis of a tricycle (narrow-front) tractor: ``y1 = (rear - front tread)/2``.

    Parameters
    ----------
    wheelbase : float, m
    front_tread : float, m -- 0 for a single front wheel, <= rear_tread
    rear_tread : float, m

    >>> tipping_axis(2.675, 0.5, 2.0).y1
    0.75
    """
    big_l = v.positive("wheelbase", wheelbase, "m")
    rt = v.positive("rear_tread", rear_tread, "m")
    ft = v.in_range("front_tread", front_tread, 0.0, rt, "m")
    return TippingAxis(big_l, (rt - ft) / 2)


@dataclass(frozen=True)
class FrontLoader:
    """A front-end loader (with its load) as a point weight in the tractor's mid-plane.

    Parameters
    ----------
    weight : float, N -- loader plus bucket load, > 0
    ahead : float, m -- combined CG ahead of the rear-axle centre
    above : float, m -- combined CG above the rear-axle centre

    >>> FrontLoader(4000.0 + 5000.0, 2.0, 1.75).weight
    9000.0
    """

    weight: float
    ahead: float
    above: float

    def __post_init__(self):
        v.positive("loader.weight", self.weight, "N")
        v.finite("loader.ahead", self.ahead, "m")
        v.finite("loader.above", self.above, "m")


@dataclass(frozen=True)
class LateralCG:
    """CG for the lateral-overturn analysis, section 14.9 axes.

    Attributes
    ----------
    weight : float, N
    x, y : float, m -- ahead of and to the right of the left rear contact
    z : float, m -- above the ground
    """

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
    _, rt = _treads(tractor)
    body = Part(tractor.mass, tractor.cg_ahead, tractor.cg_height)
    weight = tractor.weight
    if loader is not None:
        if not isinstance(loader, FrontLoader):
            raise InputError("loader", repr(loader), "a FrontLoader or None")
        body = combine_parts(
            body, Part(loader.weight / tractor.gravity, loader.ahead, loader.above)
        )
        weight = body.mass * tractor.gravity
    return LateralCG(weight=weight, x=body.x, y=rt / 2, z=tractor.r_r + body.z)


def _check_cg_inside(axis, x_cg, y_cg, z_cg):
    v.positive("z_cg", z_cg, "m")
    x = np.asarray(v.in_range("x_cg", x_cg, 0.0, axis.wheelbase, "m", lo_open=True, hi_open=True))
    y = np.asarray(v.finite("y_cg", y_cg, "m"))
    lo = x * axis.y1 / axis.wheelbase
    bad = y <= lo
    if np.any(bad):
        raise InputError(
            "y_cg",
            _first(y, bad),
            f"> y1 x_cg / L = {_first(lo, bad):.6g} m (the CG must lie inside the "
            "support triangle, to the right of the tipping axis)",
            "m",
        )


def overturn_speed_from_geometry(x_cg, y_cg, z_cg, axis, radius, gravity=9.806):
    """Speed at which a steady turn starts to tip the vehicle about ``axis`` (eq. 14.53).

    ``u_s = sqrt(g A R / (z_cg cos(gamma)))`` with ``A`` from eq. 14.56.

    Parameters
    ----------
    x_cg, y_cg : float, m -- CG in the ground plane (section 14.9 axes); it must lie to
        the right of the tipping axis (inside the support triangle), 0 < x_cg < L
    z_cg : float, m -- CG height above the ground, > 0
    axis : TippingAxis
    radius : float or array, m -- R, radius of the CG's circle, > 0
    gravity : float, m/s^2

    Returns
    -------
    float or ndarray, m/s

    >>> round(overturn_speed_from_geometry(1.1965, 1.0, 1.0827, TippingAxis(2.675, 0.75), 7.0), 2)
    6.49
    """
    if not isinstance(axis, TippingAxis):
        raise InputError("axis", repr(axis), "a TippingAxis")
    _check_cg_inside(axis, x_cg, y_cg, z_cg)
    r = np.asarray(v.positive("radius", radius, "m"))
    g = v.positive("gravity", gravity, "m/s^2")
    a = np.asarray(axis.arm(x_cg, y_cg))
    return _out(np.sqrt(g * a * r / (np.asarray(z_cg) * math.cos(axis.gamma))))


def _tractor_geometry(tractor, radius, loader):
    ft, rt = _treads(tractor)
    axis = tipping_axis(tractor.wheelbase, ft, rt)
    cg = lateral_cg(tractor, loader)
    _check_cg_inside(axis, cg.x, cg.y, cg.z)
    r = np.asarray(v.in_range("radius", radius, rt / 2, math.inf, "m", lo_open=True))
    return axis, cg, r


def overturn_speed(tractor, radius, loader=None):
    """Overturn speed u_s of a tricycle tractor in a steady turn (eqs 14.53--14.56).

    Parameters
    ----------
    tractor : Tractor -- uses ``front_tread``, ``rear_tread``, ``wheelbase``, ``cg_ahead``,
        ``cg_height``, ``r_r`` (rolling radius) and ``gravity``
    radius : float or array, m -- radius of the CG's circle, > rear_tread/2 (the inner
        rear wheel must stay on the inside of the turn centre)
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


def tipping_moment(tractor, speed, radius, loader=None):
    """Net moment about the tipping axis in a steady turn, N m (positive = overturning).

    ``M = (W/g) u^2/R z_cg cos(gamma) - W A`` (the two terms of eq. 14.53). Negative values
    are the margin left; it is zero at the overturn speed. ``speed`` and ``radius``
    broadcast together.

    Parameters
    ----------
    tractor : Tractor
    speed : float or array, m/s -- forward speed u of the CG, >= 0
    radius : float or array, m -- > rear_tread/2
    loader : FrontLoader, optional

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> t = load_tractor()
    >>> tipping_moment(t, 6.2, 7.0) < 0 < tipping_moment(t, 6.2, 7.0, FrontLoader(9000.0, 2.0, 1.75))
    True
    """
    u = np.asarray(v.nonnegative("speed", speed, "m/s"))
    axis, cg, r = _tractor_geometry(tractor, radius, loader)
    a = axis.arm(cg.x, cg.y)
    m = cg.weight / tractor.gravity
    return _out(m * u**2 / r * cg.z * math.cos(axis.gamma) - cg.weight * a)


@dataclass(frozen=True)
class LateralOverturnResult:
    """Steady-turn overturn check (section 14.9), from :func:`lateral_overturn`.

    Attributes
    ----------
    speed, radius : float or ndarray -- m/s, m
    overturn_speed : float or ndarray, m/s -- u_s (eq. 14.53)
    moment : float or ndarray, N m -- net moment about the tipping axis (> 0 tips)
    restoring_moment : float, N m -- W A
    in_danger : bool or ndarray -- speed >= u_s
    status : str or ndarray -- ``"overturn"`` or ``"ok"`` per element
    """

    speed: object
    radius: object
    overturn_speed: object
    moment: object
    restoring_moment: float
    in_danger: object
    status: object

    @property
    def speed_margin(self):
        """u_s - u, m/s (negative when the turn tips the tractor)."""
        return np.asarray(self.overturn_speed) - np.asarray(self.speed)


def lateral_overturn(tractor, speed, radius, loader=None):
    """Overturn speed, tipping moment and verdict for a steady turn (section 14.9).

    Parameters
    ----------
    tractor : Tractor
    speed : float or array, m/s -- >= 0
    radius : float or array, m -- > rear_tread/2
    loader : FrontLoader, optional

    Returns
    -------
    LateralOverturnResult

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> r = lateral_overturn(load_tractor(), 6.2, 7.0)
    >>> bool(r.in_danger), str(r.status), round(float(r.speed_margin), 2)
    (False, 'ok', 0.29)
    """
    u = np.asarray(v.nonnegative("speed", speed, "m/s"))
    us = np.asarray(overturn_speed(tractor, radius, loader))
    moment = np.asarray(tipping_moment(tractor, u, radius, loader))
    axis, cg, _ = _tractor_geometry(tractor, radius, loader)
    danger = np.broadcast_to(u, _bshape(u, us)) >= us
    status = np.where(danger, "overturn", "ok")
    if danger.ndim == 0:
        danger, status = bool(danger), str(status)
    return LateralOverturnResult(
        speed=_out(u),
        radius=_out(radius),
        overturn_speed=_out(us),
        moment=_out(moment),
        restoring_moment=float(cg.weight * axis.arm(cg.x, cg.y)),
        in_danger=danger,
        status=status,
    )
