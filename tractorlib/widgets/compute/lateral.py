"""App of sec. 14.9: speed, turn radius and loader on/off -> lateral overturn margin.

The pure logic of the app: :func:`compute_lateral_overturn` and its :class:`LateralOverturnAppResult`. No matplotlib,
no ipywidgets: the view (painter, :func:`~tractorlib.widgets.lateral.lateral_overturn_app`, its static twin
:func:`~tractorlib.widgets.lateral.static_lateral_overturn`) is :mod:`tractorlib.widgets.lateral`.

``"radius"`` (a turn radius inside the rear track) is this app's own status word, not one
of :data:`tractorlib.results.STATUS`; its message is the app's context alone.

Examples
--------
>>> from tractorlib.widgets.compute.lateral import compute_lateral_overturn
>>> print(compute_lateral_overturn(6.2, 7.0, loader=True).message)
the chassis passes its point of static instability and overturns; speed 6.20 m/s is above the overturn speed 6.05 m/s of a 7.0 m turn with the loader raised: slow down or turn wider
"""

from __future__ import annotations

import math

import numpy as np

from ... import _validate as v
from ... import stability as _stab
from ...errors import InputError
from ...results import result
from ._common import AppResult, _tractor

__all__ = ["DEFAULT_LOADER", "LateralOverturnAppResult", "compute_lateral_overturn"]

#: The loaded front-end loader of problem 14.11 (loader 4 kN + load 5 kN, CG 2.0 m ahead of
#: and 1.75 m above the rear axle).
DEFAULT_LOADER = _stab.FrontLoader(9000.0, 2.0, 1.75)

_LAT_R = np.linspace(2.0, 20.0, 91)
#: Valid ranges of :func:`compute_lateral_overturn`: speed and turn radius (m/s, m).
SPEED_MAX, RADIUS_MAX = 100.0, 1e4


@result
class LateralOverturnAppResult(AppResult):
    """Lateral overturn margin in a steady turn, from :func:`compute_lateral_overturn`.

    Attributes
    ----------
    speed : float, m/s -- u
    turn_radius : float, m -- R
    loader : bool -- with the raised, loaded front-end loader
    radii : ndarray, m -- the radius grid of the curves
    curve : ndarray, m/s -- u_s over ``radii`` with the chosen loader state
    curve_other : ndarray, m/s -- the same with the other loader state
    overturn_speed : float, m/s -- u_s (NaN for a radius inside the rear track)
    speed_margin : float, m/s -- ``u_s - u``
    moment : float, N m -- net moment about the tipping axis, positive = overturning
    restoring_moment : float, N m -- W A
    status : str -- ``"ok"``, ``"overturn"`` or ``"radius"`` (inside the rear track)
    context : str -- for ``message``
    message : str or None -- ``None`` when ``"ok"``
    """

    speed: float
    turn_radius: float
    loader: bool
    radii: np.ndarray
    curve: np.ndarray
    curve_other: np.ndarray
    overturn_speed: float
    speed_margin: float
    moment: float
    restoring_moment: float
    status: str
    context: str

    _summary = ("status", "speed", "turn_radius", "loader", "overturn_speed", "speed_margin")
    _units = {
        "speed": "m/s",
        "turn_radius": "m",
        "radii": "m",
        "curve": "m/s",
        "curve_other": "m/s",
        "overturn_speed": "m/s",
        "speed_margin": "m/s",
        "moment": "N m",
        "restoring_moment": "N m",
    }


def compute_lateral_overturn(
    speed=4.0, turn_radius=7.0, loader=False, tractor=None, loader_spec=DEFAULT_LOADER
):
    """Lateral overturn of a tricycle tractor in a steady turn (sec. 14.9, eqs 14.53-14.56).

    Parameters
    ----------
    speed : float, m/s -- u, ``0 <= speed <= 100``
    turn_radius : float, m -- R of the CG's circle, ``0 < turn_radius <= 1e4`` (at or
        inside rear tread / 2 the status is ``"radius"``)
    loader : bool -- with the raised, loaded front-end loader (:data:`DEFAULT_LOADER`)
    tractor : Tractor, optional -- needs its front and rear treads
    loader_spec : FrontLoader -- the loader used when ``loader`` is True

    Notes
    -----
    The numbers are single real numbers (:mod:`tractorlib._validate`).

    Returns
    -------
    LateralOverturnAppResult

    Raises
    ------
    InputError
        Naming the argument as spelled here.

    Examples
    --------
    >>> r = compute_lateral_overturn(6.2, 7.0)
    >>> round(r.overturn_speed, 2), r.status
    (6.49, 'ok')
    >>> compute_lateral_overturn(6.2, 7.0, loader=True).status
    'overturn'
    >>> compute_lateral_overturn(6.2, 7.0, loader="yes")
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: loader = 'yes' is invalid: must be True or False
    """
    t = _tractor(tractor)
    u = v.in_range("speed", speed, 0.0, SPEED_MAX, "m/s", scalar=True)
    turn_radius = v.in_range(
        "turn_radius", turn_radius, 0.0, RADIUS_MAX, "m", lo_open=True, scalar=True
    )
    loader = v.flag("loader", loader)
    loader_spec = v.instance("loader_spec", loader_spec, _stab.FrontLoader, "a FrontLoader")
    if t.rear_tread is None or t.front_tread is None:
        raise InputError("tractor", v._describe(t), "a Tractor with front and rear treads")
    ld = loader_spec if loader else None
    other = None if loader else loader_spec
    rmin = t.rear_tread / 2
    radii = _LAT_R[_LAT_R > rmin]
    common = dict(
        speed=u,
        turn_radius=float(turn_radius),
        loader=bool(loader),
        radii=radii,
        curve=np.asarray(_stab.overturn_speed(t, radii, ld)),
        curve_other=np.asarray(_stab.overturn_speed(t, radii, other)),
    )
    if turn_radius <= rmin:
        return LateralOverturnAppResult(
            **common,
            overturn_speed=math.nan,
            speed_margin=math.nan,
            moment=math.nan,
            restoring_moment=math.nan,
            status="radius",
            context=f"turn radius {turn_radius:.2f} m is inside the rear track: "
            f"must exceed rear tread / 2 = {rmin:.2f} m",
        )
    r = _stab.lateral_overturn(t, u, turn_radius, ld)
    us = float(r.overturn_speed)
    status = "ok" if r.status == "ok" else "overturn"
    context = (
        ""
        if status == "ok"
        else f"speed {u:.2f} m/s is above the overturn speed {us:.2f} m/s of a "
        f"{turn_radius:.1f} m turn"
        + (" with the loader raised" if loader else "")
        + ": slow down or turn wider"
    )
    return LateralOverturnAppResult(
        **common,
        overturn_speed=us,
        speed_margin=us - u,
        moment=float(r.moment),
        restoring_moment=float(r.restoring_moment),
        status=status,
        context=context,
    )
