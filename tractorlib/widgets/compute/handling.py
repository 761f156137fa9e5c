"""App of sec. 14.8: speed and steer angle -> understeer, yaw-rate gain, stability.

The pure logic of the app: :func:`compute_handling` and its :class:`HandlingResult`. No matplotlib,
no ipywidgets: the view (painter, :func:`~tractorlib.widgets.handling.handling_app`, its static twin
:func:`~tractorlib.widgets.handling.static_handling`) is :mod:`tractorlib.widgets.handling`.

Examples
--------
>>> from tractorlib.widgets.compute.handling import compute_handling
>>> r = compute_handling(15.0, 0.05, rear_stiffness_scale=0.3)
>>> r.status, r.message.endswith("; above the critical speed of 12.64 m/s: slow down")
('yaw_unstable', True)
"""

from __future__ import annotations

import functools
import math

import numpy as np

from ... import _validate as v
from ... import handling as _handling
from ... import stability as _stab
from ...errors import InputError, PhysicalLimitError
from ...results import result
from ...units import GRAVITY
from ._common import AppResult, _tractor

__all__ = ["HandlingResult", "compute_handling", "LINEAR_LIMIT"]

_HANDLING_SPEEDS = np.linspace(0.25, 20.0, 80)

#: lateral acceleration up to which the linear bicycle model (eqs 14.46-14.52) is used,
#: m/s^2 (0.3 g). The model takes each tyre's side force proportional to its slip angle;
#: measured tractor and car tyres leave that proportion at a few degrees of slip angle,
#: which a steady turn reaches near 0.3-0.4 g (Wong, *Theory of Ground Vehicles*, ch. 5;
#: Gillespie, *Fundamentals of Vehicle Dynamics*, ch. 6). Above it the app says so.
LINEAR_LIMIT = 0.3 * GRAVITY


@result
class HandlingResult(AppResult):
    """Steady-state and step-steer handling at a speed, from :func:`compute_handling`.

    Attributes
    ----------
    speed : float, m/s -- u
    steer_angle : float, rad -- delta_f
    rear_stiffness_scale : float -- factor on the rear cornering stiffness
    understeer : float, rad -- K_us
    character : str -- ``"understeer"``, ``"neutral"`` or ``"oversteer"``
    critical_speed : float, m/s -- ``inf`` unless oversteering
    speeds : ndarray, m/s -- the speed grid of the curves
    gain_curve : ndarray, 1/s -- steady yaw-rate gain over ``speeds``
    yaw_rate_gain : float, 1/s -- r/delta at ``speed``
    eigenvalues : ndarray, 1/s
    stable : bool
    t, r_step : ndarray, s and rad/s -- the step-steer yaw rate
    yaw_rate : float, rad/s
    radius_curve : ndarray, m -- steady turn radius over ``speeds`` at this steer angle
        (NaN above the critical speed)
    lateral_acceleration : float, m/s^2 -- u r
    radius : float, m -- NaN without a steady turn
    overturn_speed : float, m/s -- 14.9's :func:`~tractorlib.stability.overturn_speed`
        for a steady turn of this radius (NaN without a steady turn or inside the rear
        track)
    status : str -- ``"yaw_unstable"`` (above the critical speed), else ``"overturn"``
        (the steady turn would tip the tractor sideways: ``speed`` above
        ``overturn_speed``), else ``"nonlinear"`` (``|lateral_acceleration|`` above
        :data:`LINEAR_LIMIT`: outside the linear model's range), else ``"ok"``
    context : str -- for ``message``
    message : str or None -- ``None`` when ``"ok"``
    """

    speed: float
    steer_angle: float
    rear_stiffness_scale: float
    understeer: float
    character: str
    critical_speed: float
    speeds: np.ndarray
    gain_curve: np.ndarray
    yaw_rate_gain: float
    eigenvalues: np.ndarray
    stable: bool
    t: np.ndarray
    r_step: np.ndarray
    yaw_rate: float
    radius_curve: np.ndarray
    lateral_acceleration: float
    radius: float
    overturn_speed: float
    status: str
    context: str

    _unbounded = ("critical_speed",)  # inf: no critical speed (see above)
    _summary = ("status", "speed", "character", "yaw_rate_gain", "critical_speed")
    _units = {
        "speed": "m/s",
        "steer_angle": "rad",
        "understeer": "rad",
        "critical_speed": "m/s",
        "speeds": "m/s",
        "gain_curve": "1/s",
        "yaw_rate_gain": "1/s",
        "t": "s",
        "r_step": "rad/s",
        "yaw_rate": "rad/s",
        "radius_curve": "m",
        "lateral_acceleration": "m/s^2",
        "radius": "m",
        "overturn_speed": "m/s",
    }


#: Valid ranges of :func:`compute_handling`: the factor on the rear cornering stiffness
#: and the step-steer duration (s, sampled at 50 Hz: at most 3001 samples).
REAR_SCALE_RANGE, DURATION_RANGE = (1e-3, 100.0), (0.02, 60.0)
#: Speeds (m/s) and the smallest steer angle (rad) of :func:`compute_handling`: beyond
#: them the steady turn is wider than 14.9's overturn analysis takes (1e6 m).
SPEED_RANGE, STEER_MIN = (1e-3, 100.0), 1e-3
_SAMPLE_RATE = 50.0


@functools.lru_cache(maxsize=32)
def _model(t, rear_stiffness_scale, yaw_inertia):
    """What does not depend on the speed or the steer angle (cached: a speed or steer
    slider moves without rebuilding it): the model, u_c, K_us and the gain curve."""
    h = _handling
    cf, cr = h.axle_cornering_stiffness(t)
    m = h.bicycle_model(t, C_af=cf, C_ar=cr * rear_stiffness_scale, yaw_inertia=yaw_inertia)
    gain_curve = np.asarray(h.yaw_rate_gain(m, _HANDLING_SPEEDS), dtype=float)
    gain_curve.setflags(write=False)
    under = float(h.understeer_coefficient(m))
    return m, float(h.critical_speed(m)), under, h.steer_behaviour(m), gain_curve


@functools.lru_cache(maxsize=64)
def _unit_step(m, u, duration):
    """Step-steer yaw rate per radian of steer (the model is linear in the steer angle,
    so a steer slider moves without a new matrix exponential); read-only arrays."""
    step = _handling.step_steer(m, u, 1.0, duration=duration, sample_rate=_SAMPLE_RATE)
    t, r = np.asarray(step.t, dtype=float), np.asarray(step.r, dtype=float)
    for a in (t, r):
        a.setflags(write=False)
    return t, r


@functools.lru_cache(maxsize=64)
def _radius_curve(m, critical, d):
    """Steady turn radius over the speed grid at steer ``d`` (NaN above u_c), read-only."""
    below = _HANDLING_SPEEDS < critical  # a steady turn exists
    out = np.full(_HANDLING_SPEEDS.shape, np.nan)
    if np.any(below):
        out[below] = _handling.turn_radius(m, _HANDLING_SPEEDS[below], d)
    out.setflags(write=False)
    return out


def _checked(speed, steer_angle, rear_stiffness_scale, yaw_inertia, duration):
    u = v.in_range("speed", speed, *SPEED_RANGE, "m/s", scalar=True)
    d = v.in_range(
        "steer_angle", steer_angle, -math.pi / 2, math.pi / 2, "rad", True, True, scalar=True
    )
    if abs(d) < STEER_MIN:
        raise InputError(
            "steer_angle", d, "at least 1e-3 rad either way (nearer zero drives straight)", "rad"
        )
    scale = v.in_range("rear_stiffness_scale", rear_stiffness_scale, *REAR_SCALE_RANGE, scalar=True)
    if isinstance(yaw_inertia, str):
        yaw_inertia = v.choice("yaw_inertia", yaw_inertia, ("pitch",))
    elif yaw_inertia is not None:
        yaw_inertia = v.in_range("yaw_inertia", yaw_inertia, 1e-3, 1e10, "kg m^2", scalar=True)
    dur = v.in_range("duration", duration, *DURATION_RANGE, "s", scalar=True)
    return u, d, scale, yaw_inertia, dur


def compute_handling(
    speed=5.0,
    steer_angle=0.05,
    rear_stiffness_scale=1.0,
    tractor=None,
    yaw_inertia="pitch",
    duration=4.0,
):
    """Understeer, steady yaw-rate gain and directional stability (sec. 14.8, eqs 14.46-14.52).

    Parameters
    ----------
    speed : float, m/s -- u, forward speed of the CG, 1e-3 ... 100
    steer_angle : float, rad -- front-wheel steer angle delta_f,
        ``1e-3 <= |steer_angle| < pi/2``
    rear_stiffness_scale : float -- factor on the rear axle's cornering stiffness, 1e-3 ...
        100 (below about 0.45 the homework tractor oversteers: try it)
    tractor : Tractor, optional -- needs tyre cornering stiffnesses
    yaw_inertia : float, None or "pitch" -- I_zz for the transient, 1e-3 ... 1e10 kg m^2
        (the data has none; "pitch" is the stated stand-in I_zz = I_yy of
        :mod:`tractorlib.handling`)
    duration : float, s -- length of the step-steer response, 0.02 ... 60 s (50 samples
        a second)

    Notes
    -----
    Each number is a single real number (:mod:`tractorlib._validate`).

    Returns
    -------
    HandlingResult

    Raises
    ------
    InputError
        Naming the argument as spelled here (``rear_stiffness_scale``, not C_ar).

    Examples
    --------
    >>> r = compute_handling(5.0, 0.05)
    >>> r.character, round(r.yaw_rate_gain, 4), r.status
    ('understeer', 1.8012, 'ok')
    >>> r = compute_handling(6.0, math.radians(30))  # a tight turn: tips above 5.69 m/s
    >>> r.status, round(r.radius, 2), round(r.overturn_speed, 2)
    ('overturn', 5.39, 5.69)
    >>> compute_handling(5.0, math.radians(20)).status  # a_y 3.1 m/s^2: past 0.3 g
    'nonlinear'

    >>> compute_handling(15.0, 0.05, rear_stiffness_scale=0.3).status
    'yaw_unstable'
    >>> compute_handling(rear_stiffness_scale=0)
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: rear_stiffness_scale = 0.0 is invalid: must be 0.001 <= rear_stiffness_scale <= 100
    """
    h = _handling
    t = _tractor(tractor)
    u, d, scale, yaw_inertia, duration = _checked(
        speed, steer_angle, rear_stiffness_scale, yaw_inertia, duration
    )
    m, critical, under, character, gain_curve = _model(t, scale, yaw_inertia)
    gain = float(h.yaw_rate_gain(m, u))
    lam = np.asarray(h.eigenvalues(m, u))
    stable = bool(np.all(lam.real < 0))
    times, unit_rate = _unit_step(m, u, duration)
    try:
        radius = float(h.turn_radius(m, u, d))
    except PhysicalLimitError:
        radius = math.nan
    a_y = u * gain * d
    u_s = math.nan
    if math.isfinite(radius) and radius > t.rear_tread / 2:
        try:
            u_s = float(_stab.overturn_speed(t, radius))
        except (InputError, PhysicalLimitError):
            u_s = math.nan
    # the contexts hold no number the speed or steer slider changes (those are in the
    # readout): a message that stays the same while a slider is dragged
    if not stable:
        status = "yaw_unstable"
        context = f"above the critical speed of {critical:.2f} m/s: slow down"
    elif u > u_s:
        status = "overturn"
        context = (
            "this steady turn tips the tractor sideways (faster than the overturn speed on "
            "this radius, eq. 14.53): slow down or steer less"
        )
    elif abs(a_y) > LINEAR_LIMIT:
        status = "nonlinear"
        context = (
            f"beyond the linear bicycle model (lateral acceleration above 0.3 g = "
            f"{LINEAR_LIMIT:.2f} m/s\u00b2): "
            "indicative only"
        )
    else:
        status, context = "ok", ""
    return HandlingResult(
        speed=u,
        steer_angle=d,
        rear_stiffness_scale=scale,
        understeer=under,
        character=character,
        critical_speed=critical,
        speeds=_HANDLING_SPEEDS,
        gain_curve=gain_curve,
        yaw_rate_gain=gain,
        eigenvalues=lam,
        stable=stable,
        t=times,
        r_step=unit_rate * d,
        yaw_rate=gain * d,
        radius_curve=_radius_curve(m, critical, d),
        lateral_acceleration=a_y,
        radius=radius,
        overturn_speed=u_s,
        status=status,
        context=context,
    )
