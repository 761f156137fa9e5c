"""App of the design layer (docs/DECISIONS.md#design-layer): front and rear ballast -> efficiency, slip, margins.

The pure logic of the app: :func:`compute_ballast` and its :class:`BallastResult`. No matplotlib,
no ipywidgets: the view (painter, :func:`~tractorlib.widgets.ballast.ballast_app`, its static twin
:func:`~tractorlib.widgets.ballast.static_ballast`) is :mod:`tractorlib.widgets.ballast`.

Examples
--------
>>> from tractorlib.widgets.compute.ballast import compute_ballast
>>> r = compute_ballast(0.0, 500.0, 30e3)
>>> r.status, round(r.slip, 3)
('ok', 0.067)
"""

from __future__ import annotations

import functools

import numpy as np

from ... import _validate as v
from ... import design as _design
from ...errors import InputError
from ...results import result
from ._common import (
    DEFAULT_DRAWBAR_ANGLE,
    AppError,
    AppResult,
    _checked_gear_pull,
    kN,
)

__all__ = ["BallastResult", "compute_ballast"]

_REAR_SWEEP = np.linspace(0.0, 3000.0, 61)
#: Largest front or rear ballast :func:`compute_ballast` takes, kg.
MASS_MAX = 20000.0
_FIELDS = (
    "slip",
    "travel_speed",
    "drawbar_power",
    "tractive_efficiency",
    "front_share",
    "front_share_static",
    "stability_ratio",
    "front_load_ratio",
    "rear_load_ratio",
    "critical_pitch_rate",
    "overturn_speed",
    "f1",
    "f2",
)


@result
class BallastResult(AppResult):
    """One ballast set-up under a duty, from :func:`compute_ballast`.

    Attributes
    ----------
    front_mass, rear_mass : float, kg -- front weights, rear-wheel ballast
    drawbar_pull : float, N
    gear : int
    slip, travel_speed, drawbar_power, tractive_efficiency : float -- -, m/s, W, -
    front_share, front_share_static : float -- front axle's share under the pull, at rest
    stability_ratio : float -- eq. 14.21's pull over the pull
    front_load_ratio, rear_load_ratio : float -- one tyre's load over its rating
    critical_pitch_rate : float, rad/s -- eq. 14.29 at theta = 0
    overturn_speed : float, m/s -- eq. 14.53 on a 7 m turn
    f1, f2 : float, Hz -- ride natural frequencies
    status : str -- the study's status word (``"overload"``, ``"traction"`` ...)
    context : str
    rear_sweep : ndarray or None, kg -- rear ballast 0-3000 kg at this front mass
    te_sweep, slip_sweep, share_sweep : ndarray or None
    status_sweep : ndarray of str or None
    """

    front_mass: float
    rear_mass: float
    drawbar_pull: float
    gear: int
    slip: float
    travel_speed: float
    drawbar_power: float
    tractive_efficiency: float
    front_share: float
    front_share_static: float
    stability_ratio: float
    front_load_ratio: float
    rear_load_ratio: float
    critical_pitch_rate: float
    overturn_speed: float
    f1: float
    f2: float
    status: str
    context: str
    rear_sweep: np.ndarray | None = None
    te_sweep: np.ndarray | None = None
    slip_sweep: np.ndarray | None = None
    share_sweep: np.ndarray | None = None
    status_sweep: np.ndarray | None = None

    _summary = ("status", "front_mass", "rear_mass", "tractive_efficiency", "slip")
    _units = {"front_mass": "kg", "rear_mass": "kg", "drawbar_pull": "N"}


@functools.lru_cache(maxsize=64)
def _sweep(t, front_mass, duty):
    s = _design.ballast_study(t, duty, front_mass, _REAR_SWEEP)
    out = dict(
        rear_sweep=_REAR_SWEEP,
        te_sweep=np.asarray(s.tractive_efficiency, float),
        slip_sweep=np.asarray(s.slip, float),
        share_sweep=np.asarray(s.front_share, float),
        status_sweep=np.asarray(s.status),
    )
    for a in out.values():
        a.setflags(write=False)
    return out


def compute_ballast(
    front_mass=0.0,
    rear_mass=0.0,
    drawbar_pull=30e3,
    gear=7,
    slope=0.0,
    drawbar_angle=DEFAULT_DRAWBAR_ANGLE,
    cone_index=1750e3,
    tractor=None,
    sweep=True,
):
    """Operating point and margins with front weights and rear-wheel ballast.

    Parameters
    ----------
    front_mass, rear_mass : float, kg -- 0 ... 20000 kg each
    drawbar_pull : float, N -- 0 ... 1e7 N
    gear : int -- 1 ... number of gears
    slope, drawbar_angle : float, rad -- as in :class:`~tractorlib.design.Duty`
    cone_index : float, Pa -- 1 kPa ... 100 MPa
    tractor : Tractor, optional
    sweep : bool -- also the curves over rear ballast 0-3000 kg

    Notes
    -----
    Each number is a single real number (:mod:`tractorlib._validate`).

    Returns
    -------
    BallastResult or AppError
        An :class:`AppError` where the design layer refuses the set-up itself.

    Raises
    ------
    InputError
        For an argument of the wrong type or outside its range, naming it.

    Examples
    --------
    >>> r = compute_ballast(0.0, 0.0, 95e3, gear=1)
    >>> r.status, r.message.startswith("the tyres cannot")
    ('traction', True)
    >>> compute_ballast(None)
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: front_mass = None is invalid: must be a real number
    """
    front_mass = v.in_range("front_mass", front_mass, 0.0, MASS_MAX, "kg", scalar=True)
    rear_mass = v.in_range("rear_mass", rear_mass, 0.0, MASS_MAX, "kg", scalar=True)
    t, gear, drawbar_pull, slope, drawbar_angle, cone_index = _checked_gear_pull(
        tractor, gear, drawbar_pull, slope, drawbar_angle, cone_index
    )
    sweep = v.flag("sweep", sweep)
    duty = _design.Duty(drawbar_pull, gear, slope, drawbar_angle, cone_index)
    try:
        s = _design.ballast_study(t, duty, front_mass, rear_mass)
    except InputError as exc:
        return AppError("error", str(exc))
    values = {n: float(getattr(s, n)) for n in _FIELDS}
    status = str(s.status)
    context = {
        "overload": (
            f"front tyres {values['front_load_ratio'] * 100:.0f} %, rear "
            f"{values['rear_load_ratio'] * 100:.0f} % of rated load"
        ),
        "traction": f"pull {drawbar_pull / kN:.0f} kN: add ballast or pull less",
        "torque": f"gear {gear} (fixed here) cannot pull {drawbar_pull / kN:.0f} kN: pull less",
        "stall": (
            f"gear {gear} stalls the engine at {drawbar_pull / kN:.0f} kN (the gear is fixed "
            "in this app): pull less"
        ),
        "front_lift": "the front axle is unloaded",
    }.get(status, "")
    swept = _sweep(t, front_mass, duty) if sweep else {}
    return BallastResult(
        front_mass,
        rear_mass,
        drawbar_pull,
        gear,
        **values,
        status=status,
        context=context,
        **swept,
    )
