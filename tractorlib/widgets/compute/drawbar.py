"""App of secs 14.4-14.5: drawbar pull, hitch height and slope -> axle reactions.

The pure logic of the app: :func:`compute_drawbar` and its :class:`DrawbarResult`. No matplotlib,
no ipywidgets: the view (painter, :func:`~tractorlib.widgets.drawbar.drawbar_app`, its static twin
:func:`~tractorlib.widgets.drawbar.static_drawbar`) is :mod:`tractorlib.widgets.drawbar`.

Examples
--------
>>> from tractorlib.widgets.compute.drawbar import compute_drawbar
>>> r = compute_drawbar(140e3, hitch_height=1.1)
>>> r.limited_by, r.status
('stability', 'front_lift')
>>> r.message
'the front wheels would lift (R_f < 0): the pull exceeds the stability limit of eq. 14.21; max pull P_s cos(alpha) = 84.0 kN'
"""

from __future__ import annotations

import math

import numpy as np

from ... import _validate as v
from ... import statics as _statics
from ...results import result
from ._common import (
    DEFAULT_DRAWBAR_ANGLE,
    AppResult,
    _checked_gear_pull,
    _hitch_tractor,
    _stability_pull,
    kN,
)
from ._drawbar_sweep import _drawbar_sweep, _zero_pull

__all__ = ["DrawbarResult", "compute_drawbar"]


@result
class DrawbarResult(AppResult):
    """Axle reactions at a pull and the limits on the pull, from :func:`compute_drawbar`.

    Every number at the asked pull is the direct :func:`~tractorlib.statics.operating_point`
    call with the same inputs; so is the status, except past the largest pull (see
    ``status``).

    Attributes
    ----------
    drawbar_pull : float, N -- ``P cos(alpha)``, as asked
    slope, drawbar_angle : float, rad -- beta and alpha
    hitch_height : float, m -- hitch above the ground
    gear : int -- gear of the power limit
    R_f, R_r : float, N -- axle reactions (:func:`~tractorlib.statics.operating_point`;
        NaN when impossible)
    R_f0, R_r0 : float, N -- the reactions with no pull, same slope: the operating point
        at zero pull, or where that is not solvable (a downhill: the wheels would brake)
        the closed form :func:`~tractorlib.statics.axle_reactions` (eqs 14.18-14.19) with
        the reactions under the wheel centres
    transfer : float, N -- ``R_f0 - R_f``, the drawbar weight transfer off the front axle
    front_share : float -- ``R_f / R_f0``
    slip : float -- rear-wheel slip
    stability_pull : float, N -- ``P_s cos(alpha)`` (eq. 14.21, with the model's rear
        resistance ratio)
    lift_margin : float, N -- ``stability_pull - drawbar_pull``
    status : str -- the operating point's (``"ok"``, ``"braking"``, ``"front_lift"``,
        ``"traction"``, ``"torque"``, ...); past the largest pull (with the sweep) the
        status of the limit met first as the pull rises, whichever the solver names there
    context : str -- the bound behind a failed status (for ``message``)
    pulls, R_f_sweep, R_r_sweep : ndarray, N -- the solvable pulls of the sweep (2 kN
        steps between the two bounds, the bounds included) and the reactions there;
        ``None`` without the sweep
    status_sweep : ndarray of str or None -- ``"ok"`` over ``pulls``
    min_pull : float or None, N -- the smallest solvable pull (0 if the range starts at
        zero; NaN if no pull from 0 to 160 kN is solvable); below it the status is
        ``"braking"`` (downhill, or a 4WD front axle that runs faster than the rear)
    max_pull : float or None, N -- the largest solvable pull (``inf`` if none fails up to
        160 kN, 0 if none is solvable); both bounds to 0.25 kN
    lower_limit : str or None -- the status below ``min_pull`` (``"braking"``), ``None``
        if the range starts at zero
    limited_by : str or None -- ``"stability"``, ``"traction"`` or ``"power"`` (the
        engine's torque or its lowest running speed): the first limit met as the pull
        rises, named as :func:`~tractorlib.statics.max_drawbar_pull` does (``"none in
        range"`` if none)
    message : str or None -- ``None`` when ``"ok"``; else the status message and the bound
    """

    drawbar_pull: float
    slope: float
    drawbar_angle: float
    hitch_height: float
    gear: int
    R_f: float
    R_r: float
    R_f0: float
    R_r0: float
    transfer: float
    front_share: float
    slip: float
    stability_pull: float
    lift_margin: float
    status: str
    context: str
    pulls: np.ndarray | None
    R_f_sweep: np.ndarray | None
    R_r_sweep: np.ndarray | None
    status_sweep: np.ndarray | None
    min_pull: float | None
    max_pull: float | None
    lower_limit: str | None
    limited_by: str | None

    _summary = ("status", "drawbar_pull", "R_f", "R_r", "min_pull", "max_pull", "limited_by")
    _units = {
        "drawbar_pull": "N",
        "slope": "rad",
        "drawbar_angle": "rad",
        "hitch_height": "m",
        "R_f": "N",
        "R_r": "N",
        "R_f0": "N",
        "R_r0": "N",
        "transfer": "N",
        "stability_pull": "N",
        "lift_margin": "N",
        "pulls": "N",
        "R_f_sweep": "N",
        "R_r_sweep": "N",
        "min_pull": "N",
        "max_pull": "N",
    }


def _why_braking(t, slope):
    """Why the smallest pulls make the drive wheels brake, in words."""
    why = []
    if slope < 0:
        why.append(f"the {math.degrees(slope):.1f} deg downhill drives the tractor by itself")
    if t.is_four_wheel_drive:
        why.append("a driven front axle geared to run faster than the rear pushes on it")
    return " and ".join(why)


def _context(status, pull, gear, slope, sw, stability_pull, t):
    """The bound behind a failed status, in words (for the message)."""
    kN_ = f"{pull / kN:.1f} kN"
    if sw is not None and not math.isfinite(sw.min_pull):
        return f"pull {kN_} asked; no pull from 0 to 160 kN is possible in gear {gear}"
    mp = sw.max_pull if sw is not None else math.nan
    upper = f", max pull {mp / kN:.1f} kN" if math.isfinite(mp) else ""
    if status == "braking":
        why = _why_braking(t, slope)
        if sw is not None and sw.min_pull > 0:
            text = f"pull {kN_} asked, below the smallest pull {sw.min_pull / kN:.1f} kN"
        else:
            text = f"pull {kN_} asked"
        return f"{text} ({why})" if why else text
    if status == "front_lift":
        ps = mp if sw is not None and sw.limited_by == "stability" else stability_pull
        return f"max pull P_s cos(alpha) = {ps / kN:.1f} kN"
    if status == "traction":
        return f"pull {kN_} asked{upper}"
    if status in ("torque", "stall"):
        return f"engine power limits the pull in gear {gear}{upper}"
    if status == "rear_lift":
        return "the tractor would tip forward"
    return f"pull {kN_} asked{upper}"


def _checked(tractor, drawbar_pull, slope, gear, drawbar_angle, cone_index):
    """The inputs of :func:`compute_drawbar` checked with their public names:
    ``(tractor, pull, slope, drawbar_angle, gear, cone_index)``."""
    t, gear, pull, slope, alpha, cone_index = _checked_gear_pull(
        tractor, gear, drawbar_pull, slope, drawbar_angle, cone_index
    )
    return t, pull, slope, alpha, gear, cone_index


def compute_drawbar(
    drawbar_pull=20e3,
    hitch_height=None,
    slope=0.0,
    gear=3,
    drawbar_angle=DEFAULT_DRAWBAR_ANGLE,
    cone_index=1750e3,
    tractor=None,
    sweep=True,
):
    """Axle reactions, weight transfer and the limits on the pull (secs 14.4-14.5).

    Parameters
    ----------
    drawbar_pull : float, N -- ``P cos(alpha)``, 0 ... 1e7
    hitch_height : float, m, optional -- hitch above the ground, 0.05 m ... ``r_r + 1``
        m (default the tractor's hitch; the setback behind the axle is kept)
    slope : float, rad -- beta, uphill positive, ``|slope| < 45 deg``
    gear : int -- gear for the power limit, 1 ... number of gears (default 3, as in
        problem 14.5(c))
    drawbar_angle : float, rad -- alpha, ``|alpha| <= 60 deg`` (default 15 deg, problems
        14.4-14.6)
    cone_index : float, Pa -- 1 kPa ... 100 MPa
    tractor : Tractor, optional -- default the homework tractor (2WD or 4WD)
    sweep : bool -- also solve a sweep of pulls (for the plot) and locate the solvable
        range of pulls: its lower bound (``"braking"`` below it) and its upper bound with
        the limit that sets it (0.25 kN resolution from 0 to 160 kN)

    Notes
    -----
    Every argument is a single value; anything else raises
    :class:`~tractorlib.errors.InputError` naming the argument.

    Returns
    -------
    DrawbarResult

    Examples
    --------
    >>> r = compute_drawbar(30e3, slope=0.0, gear=7)
    >>> r.status, round(r.R_f / 1e3, 1), r.limited_by
    ('ok', 34.2, 'power')
    >>> r = compute_drawbar(1e3, slope=math.radians(-3))  # downhill: the smallest pulls brake
    >>> r.status, round(r.min_pull / 1e3, 2), r.lower_limit
    ('braking', 2.75, 'braking')
    """
    return _compute_drawbar(
        drawbar_pull, hitch_height, slope, gear, drawbar_angle, cone_index, tractor, sweep
    )


def _compute_drawbar(
    drawbar_pull=20e3,
    hitch_height=None,
    slope=0.0,
    gear=3,
    drawbar_angle=DEFAULT_DRAWBAR_ANGLE,
    cone_index=1750e3,
    tractor=None,
    sweep=True,
    history=None,
):
    """:func:`compute_drawbar` with a :class:`~._drawbar_sweep.SweepHistory` (an app's own)
    that orders the sweep's work; the result is the same with any history or none."""
    t, pull, slope, alpha, gear, cone_index = _checked(
        tractor, drawbar_pull, slope, gear, drawbar_angle, cone_index
    )
    t = _hitch_tractor(t, hitch_height)
    sweep = v.flag("sweep", sweep)
    args = dict(slope=slope, drawbar_angle=alpha, cone_index=cone_index)
    op = _statics.operating_point(t, pull, gear, **args)  # the direct library call
    R_f, R_r, slip = float(op.R_f), float(op.R_r), float(op.s_r)
    status = str(op.status)
    sw = _drawbar_sweep(t, slope, gear, alpha, float(cone_index), history) if sweep else None
    if sw is not None:
        if status != "ok" and pull > sw.max_pull:
            # past the first limit met as the pull rises: report that limit, whichever
            # one the solver names at this pull
            status = sw.first_bad
        zero_R_f, zero_R_r, rho = sw.zero_R_f, sw.zero_R_r, sw.zero_rho
    else:
        op0 = _statics.operating_point(t, 0.0, gear, **args)
        rho = float(op0.rho_r)
        zero_R_f, zero_R_r = _zero_pull(t, slope, alpha, float(op0.R_f), float(op0.R_r))
    if math.isfinite(float(op.rho_r)):
        rho = float(op.rho_r)
    rho = rho if math.isfinite(rho) else 0.0325
    ps = _stability_pull(_statics, t, slope, alpha, rho)
    return DrawbarResult(
        drawbar_pull=pull,
        slope=slope,
        drawbar_angle=alpha,
        hitch_height=t.r_r - t.hitch.below,
        gear=gear,
        R_f=R_f,
        R_r=R_r,
        R_f0=zero_R_f,
        R_r0=zero_R_r,
        transfer=zero_R_f - R_f,
        front_share=R_f / zero_R_f if zero_R_f > 0 else math.nan,
        slip=slip,
        stability_pull=ps,
        lift_margin=ps - pull,
        status=status,
        context=_context(status, pull, gear, slope, sw, ps, t),
        pulls=sw.pulls if sw is not None else None,
        R_f_sweep=sw.R_f if sw is not None else None,
        R_r_sweep=sw.R_r if sw is not None else None,
        status_sweep=sw.status if sw is not None else None,
        min_pull=sw.min_pull if sw is not None else None,
        max_pull=sw.max_pull if sw is not None else None,
        lower_limit=sw.lower_limit if sw is not None else None,
        limited_by=sw.limited_by if sw is not None else None,
    )
