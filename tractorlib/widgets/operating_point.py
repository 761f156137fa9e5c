"""App of sec. 14.5: gear and drawbar pull -> slip, travel speed, powers, efficiencies.

:func:`compute_operating_point` (the pure logic, an :class:`OperatingPointResult`), the
painter, the app :func:`operating_point_app` and its static twin
:func:`static_operating_point`.

Examples
--------
>>> from tractorlib.widgets.operating_point import compute_operating_point
>>> r = compute_operating_point(15, 30e3)
>>> r.status, r.message.endswith("1578 N m needed, 1360 N m available")
('torque', True)
"""

from __future__ import annotations

import functools
import math

import numpy as np

from .. import _validate as v
from .. import statics as _statics
from ..errors import InputError
from ..results import result
from ..tractor import Tractor
from ._base import (
    DEFAULT_DRAWBAR_ANGLE,
    App,
    AppResult,
    Painter,
    _need_widgets,
    _slider,
    _static_fig,
    _tractor,
    kN,
)

__all__ = [
    "OperatingPointResult",
    "compute_operating_point",
    "operating_point_app",
    "static_operating_point",
]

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


def _checked_tractor(tractor):
    """The tractor (default the homework one), refused unless it is a Tractor."""
    return _tractor(
        None if tractor is None else v.instance("tractor", tractor, Tractor, "a Tractor")
    )


#: Ranges the apps take beyond the statics' own: the drawbar pull (N) and the cone index
#: (Pa; 1 kPa is softer than any soil a tractor stands on, 100 MPa harder than concrete).
PULL_RANGE, CONE_INDEX_RANGE = (0.0, 1e7), (1e3, 1e8)


def _checked_settings(slope, drawbar_angle, cone_index):
    """The fixed settings as floats (single real numbers; slope and drawbar angle within
    the statics' limits, the cone index within :data:`CONE_INDEX_RANGE`)."""
    beta = v.in_range(
        "slope",
        slope,
        -v.SLOPE_LIMIT,
        v.SLOPE_LIMIT,
        "rad",
        lo_open=True,
        hi_open=True,
        scalar=True,
    )
    lim = v.DRAWBAR_ANGLE_LIMIT
    alpha = v.in_range("drawbar_angle", drawbar_angle, -lim, lim, "rad", scalar=True)
    ci = v.in_range("cone_index", cone_index, *CONE_INDEX_RANGE, "Pa", scalar=True)
    return beta, alpha, ci


def _checked(tractor, gear, drawbar_pull, slope, drawbar_angle, cone_index):
    """Tractor, gear, pull and settings of an app's compute, checked with their public
    names (shared by the operating-point and ballast apps)."""
    t = _checked_tractor(tractor)
    gear = v.integer("gear", gear, 1, len(t.drivetrain.gear_ratios))
    pull = v.in_range("drawbar_pull", drawbar_pull, *PULL_RANGE, "N", scalar=True)
    return (t, gear, pull, *_checked_settings(slope, drawbar_angle, cone_index))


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
    t, gear, pull, slope, drawbar_angle, cone_index = _checked(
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


class _OpPainter(Painter):
    def dynamic_artists(self):
        return [
            self.v,
            self.s,
            self.pv,
            self.ps,
            self.te,
            self.pde,
            self.pte,
            self.ppde,
            self.title,
            self.info,
        ]

    def setup(self, fig):
        self.ax, self.ax2 = fig.subplots(1, 2)
        ax, ax2 = self.ax, self.ax2
        (self.v,) = ax.plot([], [], "C0-", label="travel speed (km/h)")
        (self.s,) = ax.plot([], [], "C3-", label="slip (%)")
        (self.pv,) = ax.plot([], [], "C0o")
        (self.ps,) = ax.plot([], [], "C3o")
        ax.set_xlim(0, _OP_SWEEP[-1] / kN)
        ax.set_ylim(0, 40)
        ax.set_xlabel("drawbar pull (kN)")
        ax.set_ylabel("travel speed (km/h), slip (%)")
        ax.legend(loc="lower right", fontsize=8)
        ax.grid(alpha=0.3)
        (self.te,) = ax2.plot([], [], "C2-", label="tractive efficiency")
        (self.pde,) = ax2.plot([], [], "C1-", label="power delivery efficiency")
        (self.pte,) = ax2.plot([], [], "C2o")
        (self.ppde,) = ax2.plot([], [], "C1o")
        ax2.set_xlim(0, _OP_SWEEP[-1] / kN)
        ax2.set_ylim(0, 1)
        ax2.set_xlabel("drawbar pull (kN)")
        ax2.set_ylabel("efficiency")
        ax2.legend(loc="lower right", fontsize=8)
        ax2.grid(alpha=0.3)
        self.title = ax.set_title("gear 1", fontsize=10)

    def draw(self, r):
        x = r.pulls / kN
        self.v.set_data(x, r.travel_speed_sweep * 3.6)
        feasible = r.status_sweep == "ok"  # curves end where the points stop existing
        self.s.set_data(x, np.where(feasible, r.slip_sweep * 100, np.nan))
        self.te.set_data(x, r.tractive_efficiency_sweep)
        self.pde.set_data(x, r.power_delivery_efficiency_sweep)
        # the operating-point dots only where the point exists
        p = r.drawbar_pull / kN if r.status == "ok" else np.nan
        self.pv.set_data([p], [r.travel_speed * 3.6])
        self.ps.set_data([p], [r.slip * 100])
        self.pte.set_data([p], [r.tractive_efficiency])
        self.ppde.set_data([p], [r.power_delivery_efficiency])
        self.title.set_text(f"gear {r.gear}")
        if r.status == "ok":
            self.info.set_text(
                f"slip {r.slip * 100:5.1f} %   speed {r.travel_speed * 3.6:5.2f} km/h\n"
                f"engine {r.engine_power / 1e3:5.1f} kW  axle {r.axle_power / 1e3:5.1f} kW\n"
                f"drawbar {r.drawbar_power / 1e3:5.1f} kW\n"
                f"TE {r.tractive_efficiency:.3f}  PDE {r.power_delivery_efficiency:.3f}"
            )
        else:
            self.info.set_text("")


def operating_point_app(
    tractor=None, slope=0.0, drawbar_angle=DEFAULT_DRAWBAR_ANGLE, cone_index=1750e3
):
    """App (sec. 14.5): gear and drawbar pull -> slip, travel speed, powers, efficiencies.

    Sliders: gear (1...n), drawbar pull (kN). Curves over the pull in the chosen gear with
    the current point; the traction and engine-torque limits appear as a message.

    Parameters
    ----------
    tractor : Tractor, optional -- default the homework tractor
    slope, drawbar_angle : float, rad -- fixed settings
    cone_index : float, Pa -- fixed setting

    Returns
    -------
    App

    Examples
    --------
    >>> app = operating_point_app()
    >>> app.set(gear=15)
    >>> app.result.status
    'torque'
    """
    _need_widgets()
    t = _checked_tractor(tractor)
    slope, drawbar_angle, cone_index = _checked_settings(slope, drawbar_angle, cone_index)
    n = len(t.drivetrain.gear_ratios)
    controls = {
        "gear": _slider("int", min(7, n), 1, n, 1, "gear", ""),
        "drawbar_pull": _slider("float", 30.0, 0.0, 100.0, 1.0, "drawbar pull (kN)", "kN", ".0f"),
    }

    def to_si(r):
        return dict(gear=int(r["gear"]), drawbar_pull=r["drawbar_pull"] * kN)

    return App(
        "operating_point",
        compute_operating_point,
        controls,
        to_si,
        _OpPainter(tractor),
        (10.5, 3.8),
        tractor,
        dict(slope=slope, drawbar_angle=drawbar_angle, cone_index=cone_index),
        prefetch=("gear",),
    )


def static_operating_point(tractor=None, gears=(3, 5, 7, 9, 11)):
    """Static twin of :func:`operating_point_app`: travel speed and drawbar power against
    the pull, one curve per gear.

    Parameters
    ----------
    tractor : Tractor, optional
    gears : sequence of int -- each 1 ... number of gears (at most 15 curves)

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = static_operating_point(gears=(5, 7))
    >>> len(fig.axes[0].lines)
    2
    """
    t = _checked_tractor(tractor)
    n = len(t.drivetrain.gear_ratios)
    if not isinstance(gears, (list, tuple, range, np.ndarray)) or not 1 <= len(gears) <= 15:
        raise InputError("gears", v._describe(gears), "a list of 1 to 15 gears")
    gears = [v.integer("gears", g, 1, n) for g in gears]
    fig, (ax, ax2) = _static_fig()
    for k, g in enumerate(gears):
        r = compute_operating_point(g, 0.0, tractor=t)
        ok = r.status_sweep == "ok"
        x = r.pulls[ok] / kN
        ax.plot(x, r.travel_speed_sweep[ok] * 3.6, f"C{k}-", label=f"gear {g}")
        ax2.plot(x, r.drawbar_power_sweep[ok] / 1e3, f"C{k}-", label=f"gear {g}")
    ax.set_xlabel("drawbar pull (kN)")
    ax.set_ylabel("travel speed (km/h)")
    ax2.set_xlabel("drawbar pull (kN)")
    ax2.set_ylabel("drawbar power (kW)")
    ax2.set_title("drawbar power = pull x travel speed: the gear sets the speed", fontsize=9)
    for a in (ax, ax2):
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    ax.set_title("curves end where traction or engine torque runs out", fontsize=9)
    return fig
