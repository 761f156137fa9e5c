"""App of sec. 14.6: slope, hitch height, drawbar angle and rotation -> overturn margin.

The pure logic of the app: :func:`compute_rearward_overturn` and its :class:`RearwardOverturnResult`. No matplotlib,
no ipywidgets: the view (painter, :func:`~tractorlib.widgets.rearward.rearward_overturn_app`, its static twin
:func:`~tractorlib.widgets.rearward.static_rearward_overturn`) is :mod:`tractorlib.widgets.rearward`.

Examples
--------
>>> import math
>>> from tractorlib.widgets.compute.rearward import compute_rearward_overturn
>>> compute_rearward_overturn(rotation_angle=math.radians(85)).message
'the chassis passes its point of static instability and overturns; rotation 85.0 deg is past the static-instability angle 80.9 deg (CG behind the rear axle)'
"""

from __future__ import annotations

import math

import numpy as np

from ... import _validate as v
from ... import stability as _stab
from ... import statics as _statics
from ...results import result
from ._common import (
    DEFAULT_DRAWBAR_ANGLE,
    AppResult,
    _checked_settings,
    _hitch_tractor,
    _stability_pull,
    _tractor,
)

__all__ = ["RearwardOverturnResult", "compute_rearward_overturn"]


@result
class RearwardOverturnResult(AppResult):
    """Margin to rearward overturn, from :func:`compute_rearward_overturn`.

    Attributes
    ----------
    slope, rotation_angle, drawbar_angle : float, rad -- beta, theta and alpha, as asked
    hitch_height : float, m -- hitch above the ground
    theta_static : float, rad -- the static-instability angle for this slope
    margin : float, rad -- ``theta_static - rotation_angle``
    stability_pull : float, N -- ``P_s cos(alpha)`` (eq. 14.21): the pull that lifts the
        front wheels; 0 if they lift with no pull, ``inf`` if no pull lifts them (a
        drawbar pulling upward steeply enough)
    critical_rate : float, rad/s -- eq. 14.29: the pitch rate at ``rotation_angle`` that
        just carries the chassis over; NaN past the balance point
    curve_theta, curve_rate : ndarray, rad and rad/s -- the critical rate over
        ``[0, theta_static]`` (empty when there is no stable attitude)
    status : str -- ``"ok"`` or ``"overturn"``
    context : str -- why it overturns (for ``message``)
    message : str or None -- ``None`` when ``"ok"``
    """

    slope: float
    rotation_angle: float
    drawbar_angle: float
    hitch_height: float
    theta_static: float
    margin: float
    stability_pull: float
    critical_rate: float
    curve_theta: np.ndarray
    curve_rate: np.ndarray
    status: str
    context: str

    _unbounded = ("stability_pull",)  # inf: never reached (see above)
    _summary = ("status", "rotation_angle", "theta_static", "critical_rate", "stability_pull")
    _units = {
        "slope": "rad",
        "rotation_angle": "rad",
        "drawbar_angle": "rad",
        "hitch_height": "m",
        "theta_static": "rad",
        "margin": "rad",
        "stability_pull": "N",
        "critical_rate": "rad/s",
        "curve_theta": "rad",
        "curve_rate": "rad/s",
    }


def compute_rearward_overturn(
    slope=0.0,
    hitch_height=None,
    drawbar_angle=DEFAULT_DRAWBAR_ANGLE,
    rotation_angle=0.0,
    tractor=None,
):
    """Rearward-overturn margin and critical pitch rate (sec. 14.6, eqs 14.21, 14.27-14.29).

    Parameters
    ----------
    slope : float, rad -- beta, uphill positive, ``|slope| < pi/4`` (45 deg)
    hitch_height : float, m, optional -- hitch above the ground, 0.05 m ... r_r + 1 m
    drawbar_angle : float, rad -- alpha, ``|drawbar_angle| <= pi/3`` (60 deg)
    rotation_angle : float, rad -- theta, the chassis' nose-up rotation about the rear
        axle, ``0 <= rotation_angle <= pi/2`` (past the static-instability angle the
        status is ``"overturn"``)
    tractor : Tractor, optional

    Notes
    -----
    Each is a single real number (:mod:`tractorlib._validate`).

    Returns
    -------
    RearwardOverturnResult

    Raises
    ------
    InputError
        Naming the argument as spelled here (``rotation_angle``, not the library's theta).

    Examples
    --------
    >>> import math
    >>> r = compute_rearward_overturn(slope=math.radians(15), rotation_angle=math.radians(20))
    >>> round(r.critical_rate, 2), round(math.degrees(r.theta_static), 2)
    (1.31, 65.92)
    >>> compute_rearward_overturn(rotation_angle=math.radians(85)).status
    'overturn'
    >>> compute_rearward_overturn(rotation_angle=-0.3)
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: rotation_angle = -0.3 rad is invalid: must be 0 <= rotation_angle <= 1.5708 rad
    """
    t = _tractor(tractor)
    slope, drawbar_angle, _ = _checked_settings(slope, drawbar_angle, 1e6)
    th = v.in_range("rotation_angle", rotation_angle, 0.0, math.pi / 2, "rad", scalar=True)
    if hitch_height is not None:
        hitch_height = v.finite("hitch_height", hitch_height, "m", scalar=True)
    t = _hitch_tractor(t, hitch_height)
    ts = float(_stab.static_instability_angle(t, slope))
    status, context = "ok", ""
    if ts <= 0:
        grid = rate = np.array([])
        critical = math.nan
        status = "overturn"
        context = (
            "the slope alone overturns the tractor: the chassis CG is "
            "behind the rear axle (no stable attitude)"
        )
    else:
        grid = np.linspace(0.0, ts, 60)
        rate = np.asarray(_stab.critical_pitch_rate(t, grid, slope))
        if th > ts:
            critical = math.nan
            status = "overturn"
            context = (
                f"rotation {math.degrees(th):.1f} deg is past the static-instability "
                f"angle {math.degrees(ts):.1f} deg (CG behind the rear axle)"
            )
        else:
            critical = float(_stab.critical_pitch_rate(t, th, slope))
    return RearwardOverturnResult(
        slope=float(slope),
        rotation_angle=th,
        drawbar_angle=float(drawbar_angle),
        hitch_height=t.r_r - t.hitch.below,
        theta_static=ts,
        margin=ts - th,
        stability_pull=_stability_pull(_statics, t, slope, drawbar_angle, 0.0325),
        critical_rate=critical,
        curve_theta=grid,
        curve_rate=rate,
        status=status,
        context=context,
    )
