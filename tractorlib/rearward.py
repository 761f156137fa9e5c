"""Rearward overturning (section 14.6, eqs 14.26--14.29).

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
  ``status`` is ``"overturn"``, ``"ok"`` (it recovers) or ``"undetermined"``.

:mod:`tractorlib.stability` re-exports every public name of this module.

Examples
--------
Problem 14.8 (beta = 15 deg, clutch released at theta = 20 deg):

>>> import math
>>> from tractorlib import load_tractor
>>> t = load_tractor()
>>> round(critical_pitch_rate(t, math.radians(20), math.radians(15)), 2)    # rad/s
1.31
>>> simulate_rearward_pitch(t, math.radians(20), 1.6, math.radians(15)).status
'overturn'
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp

from . import _validate as v
from .errors import InputError
from .results import Result, result, scalar_or_array
from .tractor import _tractor

__all__ = [
    "ChassisPivot",
    "chassis_pivot",
    "chassis_pitch_acceleration",
    "static_instability_angle",
    "critical_pitch_rate",
    "RearwardPitchResult",
    "simulate_rearward_pitch",
]

_HALF_PI = math.pi / 2

#: Bounds of :func:`simulate_rearward_pitch` that keep every run well under a second:
#: ``t_max`` (s), ``points`` (samples per phase), ``rtol`` and ``atol`` (solver tolerances).
T_MAX_LIMIT = 600.0
POINTS_LIMIT = 100_000
RTOL_RANGE = (1e-12, 1e-3)
ATOL_RANGE = (1e-15, 1e-3)
#: Largest pitch rate accepted, rad/s (about 160 revolutions per second).
PITCH_RATE_LIMIT = 1e3
#: Largest axle torque accepted, N m.
AXLE_TORQUE_LIMIT = 1e8


def _slope(slope, scalar=False):
    return v.in_range(
        "slope", slope, -_HALF_PI, _HALF_PI, "rad", lo_open=True, hi_open=True, scalar=scalar
    )


@result
class ChassisPivot(Result):
    """The chassis as a body hinged at the rear-axle centre (section 14.6).

    Attributes
    ----------
    mass : float, kg -- m_c
    weight : float, N -- W_c
    h1c : float, m -- distance axle centre -> chassis CG
    theta1c : float, rad -- inclination of that line above the ground direction
    inertia_cg : float, kg m^2 -- I_yyc about the chassis CG
    inertia_axle : float, kg m^2 -- I_yyc + m_c h1c^2 (the coefficient in 14.26-14.29)

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> chassis_pivot(load_tractor())
    ChassisPivot(mass=8756 kg, weight=8.586e+04 N, h1c=1.41 m, theta1c=0.1585 rad, inertia_axle=4.273e+04 kg m^2)
    """

    _summary = ("mass", "weight", "h1c", "theta1c", "inertia_axle")
    _units = {
        "mass": "kg",
        "weight": "N",
        "h1c": "m",
        "theta1c": "rad",
        "inertia_cg": "kg m^2",
        "inertia_axle": "kg m^2",
    }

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

        Parameters
        ----------
        theta : float or array, rad -- pitch from the static attitude, abs(theta) <= pi
        theta_dot : float or array, rad/s -- abs(theta_dot) <= ``PITCH_RATE_LIMIT``
        slope : float or array, rad -- beta, abs(beta) < pi/2

        The three broadcast together.

        >>> from tractorlib import load_tractor
        >>> round(chassis_pivot(load_tractor()).energy(0.0, 1.0))      # J
        40478
        """
        th = v.in_range("theta", theta, -math.pi, math.pi, "rad")
        w = v.in_range("theta_dot", theta_dot, -PITCH_RATE_LIMIT, PITCH_RATE_LIMIT, "rad/s")
        beta = _slope(slope)
        v.broadcast(theta=th, theta_dot=w, slope=beta)
        return scalar_or_array(
            0.5 * self.inertia_axle * np.square(w)
            + self.weight * self.h1c * np.sin(self.theta1c + np.asarray(beta) + th)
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
    c = _tractor(tractor).chassis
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
    All array arguments broadcast together (an error names the ones that do not).

    Parameters
    ----------
    tractor : Tractor
    theta : float or array, rad -- pitch from the static attitude, 0 <= theta <= pi
    slope : float or array, rad -- beta, uphill positive, abs(beta) < pi/2
    drawbar_force : float or array, N -- P >= 0
    drawbar_angle : float or array, rad -- alpha (below the ground direction), abs(alpha) < pi/2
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
    v.broadcast(
        theta=th,
        slope=beta,
        drawbar_force=p,
        drawbar_angle=alpha,
        axle_torque=tr,
        x_acc=xa,
        z_acc=za,
    )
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
    return scalar_or_array(moment / c.inertia_axle)


def static_instability_angle(tractor, slope=0.0):
    """Pitch angle at which the chassis CG is straight above the rear axle, rad.

    The balance point of eq. 14.27: ``theta1c + beta + theta = pi/2``, so
    ``theta_static = pi/2 - theta1c - beta``. A negative value means the chassis CG is
    already behind the axle at theta = 0 (the slope alone overturns the chassis).

    Parameters
    ----------
    tractor : Tractor
    slope : float or array, rad -- beta, abs(beta) < pi/2

    Examples
    --------
    >>> import math
    >>> from tractorlib import load_tractor
    >>> round(math.degrees(static_instability_angle(load_tractor(), math.radians(15))), 2)
    65.92
    """
    c = chassis_pivot(tractor)
    beta = _slope(slope)
    return scalar_or_array(_HALF_PI - c.theta1c - np.asarray(beta))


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
    v.broadcast(theta=th, slope=beta)
    c = chassis_pivot(tractor)
    _check_below_static(c, th, beta, "theta")
    energy = c.weight * c.h1c * (1.0 - np.sin(c.theta1c + beta + th))
    return scalar_or_array(np.sqrt(np.maximum(2.0 * energy / c.inertia_axle, 0.0)))


def _check_below_static(c, th, beta, name, strict=False):
    """Raise unless every theta lies at or below (strict: below) the balance angle."""
    limit = _HALF_PI - c.theta1c - beta
    steep = np.broadcast_to(limit < 0, v.broadcast_shape(th, beta))
    if np.any(steep):
        raise InputError(
            "slope",
            v.first_where(beta, steep),
            f"< pi/2 - theta1c = {_HALF_PI - c.theta1c:.6g} rad (on a steeper slope the "
            "chassis CG is behind the rear axle: no stable attitude)",
            "rad",
        )
    bad = th >= limit if strict else th > limit + 1e-12
    if np.any(bad):
        rel = "<" if strict else "<="
        raise InputError(
            name,
            v.first_where(th, bad),
            f"0 <= {name} {rel} {v.first_where(limit, bad):.6g} rad, the static-instability "
            "angle pi/2 - theta1c - slope",
            "rad",
        )


#: status word of a rearward pitch -> the older ``outcome`` word (kept for callers)
_OUTCOME = {"overturn": "overturns", "ok": "recovers", "undetermined": "undetermined"}


@result
class RearwardPitchResult(Result):
    """History of a rearward pitch-up (eqs 14.26--14.27), from :func:`simulate_rearward_pitch`.

    Attributes
    ----------
    t, theta, theta_dot : ndarray -- s, rad, rad/s, sampled uniformly in each phase
        and ending at the terminating event
    status : str -- a word of :data:`tractorlib.results.STATUS`: ``"overturn"`` (reached
        the static-instability angle), ``"ok"`` (recovers: fell back to theta = 0, front
        wheels down; at t = 0 when the front never lifts) or ``"undetermined"`` (neither
        within ``t_max``)
    event_time : float or None, s -- time of the terminating event
    theta_static : float, rad -- the static-instability angle
    declutch_time : float or None, s -- end of the axle-torque phase, if there was one
    theta_max : float, rad -- largest angle reached
    slope : float, rad
    ok : bool -- ``status == "ok"`` (from :class:`~tractorlib.results.Result`)
    outcome : str -- the older word, derived from ``status``: ``"overturns"``,
        ``"recovers"`` or ``"undetermined"``
    overturns : bool -- ``status == "overturn"``

    Examples
    --------
    >>> import math
    >>> from tractorlib import load_tractor
    >>> r = simulate_rearward_pitch(load_tractor(), math.radians(20), 1.2, math.radians(15))
    >>> r
    RearwardPitchResult(status='ok', theta_max=0.8325 rad, theta_static=1.15 rad, event_time=2.138 s)
    >>> r.ok, r.outcome
    (True, 'recovers')
    """

    t: np.ndarray
    theta: np.ndarray
    theta_dot: np.ndarray
    status: str
    event_time: object
    theta_static: float
    declutch_time: object
    theta_max: float
    slope: float

    _summary = ("status", "theta_max", "theta_static", "event_time")
    _units = {
        "t": "s",
        "theta": "rad",
        "theta_dot": "rad/s",
        "event_time": "s",
        "theta_static": "rad",
        "declutch_time": "s",
        "theta_max": "rad",
        "slope": "rad",
    }

    @property
    def outcome(self):
        """The older word for ``status``: ``"overturns"``, ``"recovers"`` or ``"undetermined"``."""
        return _OUTCOME[self.status]

    @property
    def overturns(self):
        """True if the chassis passed its static-instability angle (``status == "overturn"``)."""
        return self.status == "overturn"

    def plot(self, ax=None):
        """Pitch angle (deg) against time (s), with the static-instability angle and the
        clutch release; see :func:`tractorlib.plotting.plot_rearward_pitch`."""
        from .plotting import plot_rearward_pitch

        return plot_rearward_pitch(self, ax=ax)


def _event_outcome(sol):
    """Status of one solve_ivp phase whose first two events are (over, back)."""
    if sol.t_events[0].size:
        return "overturn", float(sol.t_events[0][0])
    if sol.t_events[1].size:
        return "ok", float(sol.t_events[1][0])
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
    angle (status ``"overturn"``) or falls back to 0 (status ``"ok"``: it recovers).

    Parameters
    ----------
    tractor : Tractor
    theta0 : float, rad -- initial pitch, 0 <= theta0 < static-instability angle
    theta_dot0 : float, rad/s -- initial pitch rate, abs(theta_dot0) <= 1000
        (``PITCH_RATE_LIMIT``)
    slope : float, rad -- beta, abs(beta) < pi/2
    axle_torque : float, N m -- T_r during phase 1, abs(T_r) <= 1e8 (``AXLE_TORQUE_LIMIT``)
    declutch_angle : float or None, rad -- theta at which the torque is removed,
        theta0 < declutch_angle <= pi
    t_max : float, s -- give up (status ``"undetermined"``) after this time,
        0 < t_max <= 600 (``T_MAX_LIMIT``)
    points : int -- samples per phase in the returned history, 2..100 000
        (``POINTS_LIMIT``)
    rtol, atol : float -- solver tolerances (DOP853), 1e-12 <= rtol <= 1e-3 and
        1e-15 <= atol <= 1e-3 (``RTOL_RANGE``, ``ATOL_RANGE``)

    Every parameter but ``tractor`` is a single number (not a list or an array); within
    these bounds a run takes well under a second.

    Returns
    -------
    RearwardPitchResult

    Examples
    --------
    >>> import math
    >>> from tractorlib import load_tractor
    >>> t = load_tractor()
    >>> simulate_rearward_pitch(t, math.radians(20), 1.6, math.radians(15)).status
    'overturn'
    >>> simulate_rearward_pitch(t, math.radians(20), 1.2, math.radians(15)).status
    'ok'
    """
    c = chassis_pivot(tractor)
    beta = float(_slope(slope, scalar=True))
    th0 = float(v.in_range("theta0", theta0, 0.0, math.pi, "rad", scalar=True))
    _check_below_static(c, np.asarray(th0), np.asarray(beta), "theta0", strict=True)
    lim = PITCH_RATE_LIMIT
    w0 = float(v.in_range("theta_dot0", theta_dot0, -lim, lim, "rad/s", scalar=True))
    lim = AXLE_TORQUE_LIMIT
    tr = float(v.in_range("axle_torque", axle_torque, -lim, lim, "N m", scalar=True))
    t_end = float(v.in_range("t_max", t_max, 0.0, T_MAX_LIMIT, "s", lo_open=True, scalar=True))
    n = v.integer("points", points, 2, POINTS_LIMIT)
    rtol = float(v.in_range("rtol", rtol, *RTOL_RANGE, scalar=True))
    atol = float(v.in_range("atol", atol, *ATOL_RANGE, scalar=True))
    th_s = _HALF_PI - c.theta1c - beta
    if declutch_angle is not None:
        dc = float(v.in_range("declutch_angle", declutch_angle, 0.0, math.pi, "rad", scalar=True))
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
    status, event_time = "undetermined", None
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
        status, event_time = _event_outcome(sol)
        if status == "undetermined":
            if dc is not None and sol.t_events[2].size:
                declutch_time = t0 = float(sol.t_events[2][0])
                state = [dc, float(sol.y_events[2][0][1])]
            else:
                t0 = None
    if status == "undetermined" and t0 is not None and (tr == 0.0 or declutch_time is not None):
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
        status, event_time = _event_outcome(sol)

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
        status=status,
        event_time=event_time,
        theta_static=th_s,
        declutch_time=declutch_time,
        theta_max=float(np.max(y_all[0])),
        slope=beta,
    )
