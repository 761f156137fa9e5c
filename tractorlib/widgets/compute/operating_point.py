"""App of sec. 14.5: gear and drawbar pull -> slip, travel speed, powers, efficiencies.

The pure logic of the app: :func:`compute_operating_point` and its :class:`OperatingPointResult`. No matplotlib,
no ipywidgets: the view (painter, :func:`~tractorlib.widgets.operating_point.operating_point_app`, its static twin
:func:`~tractorlib.widgets.operating_point.static_operating_point`) is :mod:`tractorlib.widgets.operating_point`.

Examples
--------
>>> from tractorlib.widgets.compute.operating_point import compute_operating_point
>>> r = compute_operating_point(15, 30e3)
>>> r.status, r.message.endswith("1578 N m needed, 1360 N m available")
('torque', True)
"""

from __future__ import annotations

import functools
import math

import numpy as np

from ... import _validate as v
from ... import statics as _statics
from ...results import result
from ._common import (
    DEFAULT_DRAWBAR_ANGLE,
    AppResult,
    _checked_gear_pull,
    kN,
)

__all__ = ["OperatingPointResult", "compute_operating_point"]

_OP_SWEEP = np.linspace(0.0, 100e3, 101)

#: result field -> operating-point field (where the names differ)
_OP_SRC = {"slip": "s_r"}
_OP_FIELDS = (
    "slip",
    "travel_speed",
    "engine_speed",
    "engine_torque",
    "engine_power",
    "axle_power",
    "drawbar_power",
    "tractive_efficiency",
    "power_delivery_efficiency",
    "R_f",
    "R_r",
)
_SWEPT = (
    "slip",
    "travel_speed",
    "drawbar_power",
    "tractive_efficiency",
    "power_delivery_efficiency",
)


@result
class OperatingPointResult(AppResult):
    """The operating point at a gear and pull, from :func:`compute_operating_point`.

    Attributes
    ----------
    gear : int
    drawbar_pull : float, N
    slip : float -- rear-wheel slip
    travel_speed : float, m/s
    engine_speed : float, rad/s
    engine_torque : float, N m
    engine_power, axle_power, drawbar_power : float, W
    tractive_efficiency, power_delivery_efficiency : float
    R_f, R_r : float, N
    status : str -- the operating point's status word
    context : str -- the bound behind a failed status (for ``message``)
    pulls : ndarray or None, N -- the sweep's pulls (0-100 kN); ``None`` without the sweep
    status_sweep : ndarray of str or None
    slip_sweep, travel_speed_sweep : ndarray or None -- slip and m/s over ``pulls``
    drawbar_power_sweep : ndarray or None, W -- over ``pulls``
    tractive_efficiency_sweep, power_delivery_efficiency_sweep : ndarray or None
    message : str or None -- ``None`` when ``"ok"``; else the status message and the bound
    """

    gear: int
    drawbar_pull: float
    slip: float
    travel_speed: float
    engine_speed: float
    engine_torque: float
    engine_power: float
    axle_power: float
    drawbar_power: float
    tractive_efficiency: float
    power_delivery_efficiency: float
    R_f: float
    R_r: float
    status: str
    context: str
    pulls: np.ndarray | None
    status_sweep: np.ndarray | None
    slip_sweep: np.ndarray | None
    travel_speed_sweep: np.ndarray | None
    drawbar_power_sweep: np.ndarray | None
    tractive_efficiency_sweep: np.ndarray | None
    power_delivery_efficiency_sweep: np.ndarray | None

    _summary = ("status", "gear", "drawbar_pull", "slip", "travel_speed", "drawbar_power")
    _units = {
        "drawbar_pull": "N",
        "travel_speed": "m/s",
        "engine_speed": "rad/s",
        "engine_torque": "N m",
        "engine_power": "W",
        "axle_power": "W",
        "drawbar_power": "W",
        "R_f": "N",
        "R_r": "N",
        "pulls": "N",
        "travel_speed_sweep": "m/s",
        "drawbar_power_sweep": "W",
    }


@functools.lru_cache(maxsize=64)
def _op_sweep(t, gear, slope, drawbar_angle, cone_index):
    """Operating points over the pull sweep (cached: independent of the pull slider)."""
    op = _statics.operating_point(
        t, _OP_SWEEP, gear, slope=slope, drawbar_angle=drawbar_angle, cone_index=cone_index
    )
    out = {"pulls": _OP_SWEEP, "status_sweep": np.asarray(op.status)}
    for n in _SWEPT:
        out[n + "_sweep"] = np.asarray(getattr(op, _OP_SRC.get(n, n)), dtype=float)
    for a in out.values():
        a.setflags(write=False)
    return out


_NO_SWEEP = dict.fromkeys(("pulls", "status_sweep", *(n + "_sweep" for n in _SWEPT)))


def compute_operating_point(
    gear=7,
    drawbar_pull=30e3,
    slope=0.0,
    drawbar_angle=DEFAULT_DRAWBAR_ANGLE,
    cone_index=1750e3,
    tractor=None,
    sweep=True,
):
    """Slip, travel speed, powers and efficiencies at a gear and pull (sec. 14.5).

    Every argument is a single value (the policy of :mod:`tractorlib._validate`): the gear
    an ``int`` (not ``2.5``, ``True`` or ``"7"``), the numbers real and finite, ``sweep`` a
    bool. Ranges: pull 0 ... 1e7 N, ``|slope| < pi/4``, ``|drawbar_angle| <= pi/3``, cone
    index 1 kPa ... 100 MPa. The sweep's arrays are NaN where ``status_sweep`` is not
    ``"ok"`` (no operating point there).

    Parameters
    ----------
    gear : int -- 1 ... number of gears
    drawbar_pull : float, N
    slope, drawbar_angle : float, rad
    cone_index : float, Pa
    tractor : Tractor, optional
    sweep : bool -- also return the same quantities over pulls 0-100 kN (for the plot)

    Returns
    -------
    OperatingPointResult

    Raises
    ------
    InputError
        Naming the argument as spelled here, e.g. ``gear = 2.5 is invalid``.

    Examples
    --------
    >>> r = compute_operating_point(7, 30e3)
    >>> r.status, round(r.slip, 3), round(r.travel_speed, 3)
    ('ok', 0.074, 1.977)
    >>> compute_operating_point(1, 95e3).status, compute_operating_point(15, 30e3).status
    ('traction', 'torque')
    >>> compute_operating_point(2.5, 30e3)
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: gear = 2.5 is invalid: must be an integer 1..15
    """
    t, gear, pull, slope, drawbar_angle, cone_index = _checked_gear_pull(
        tractor, gear, drawbar_pull, slope, drawbar_angle, cone_index
    )
    sweep = v.flag("sweep", sweep)
    op = _statics.operating_point(
        t, pull, gear, slope=slope, drawbar_angle=drawbar_angle, cone_index=cone_index
    )
    values = {n: float(getattr(op, _OP_SRC.get(n, n))) for n in _OP_FIELDS}
    engine = t.drivetrain.engine
    status = str(op.status)
    context = {
        "front_lift": f"pull {pull / kN:.1f} kN in gear {gear}",
        "traction": f"pull {pull / kN:.1f} kN",
        "torque": (
            f"gear {gear}: {values['engine_torque']:.0f} N m needed, "
            f"{engine.max_torque:.0f} N m available"
        ),
        "stall": (
            f"gear {gear}: {values['engine_torque']:.0f} N m needed, at most "
            f"{getattr(engine, 'max_running_torque', engine.max_torque):.0f} N m at or above "
            f"the lowest running speed {getattr(engine, 'lowest_speed', 0.0) * 30 / math.pi:.0f} rpm"
        ),
        "braking": f"pull {pull / kN:.1f} kN: the slope or a 4WD front lead drives the wheels",
        "rear_lift": "the tractor would tip forward",
    }.get(status, "")
    swept = _op_sweep(t, gear, slope, drawbar_angle, cone_index) if sweep else _NO_SWEEP
    return OperatingPointResult(
        gear=gear, drawbar_pull=pull, **values, status=status, context=context, **swept
    )
