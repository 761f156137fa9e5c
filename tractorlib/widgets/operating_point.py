"""App of sec. 14.5: gear and drawbar pull -> slip, travel speed, powers, efficiencies.

Painter, :func:`operating_point_app` and :func:`static_operating_point`; the compute they call (re-exported here) is
:mod:`tractorlib.widgets.compute.operating_point`.
"""

from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..errors import InputError
from ._base import (
    App,
    Painter,
    _need_widgets,
    _slider,
    _static_fig,
)
from .compute._common import (
    DEFAULT_DRAWBAR_ANGLE,
    _checked_settings,
    _tractor,
    kN,
)
from .compute.operating_point import (
    _OP_SWEEP,
    OperatingPointResult,
    compute_operating_point,
)

__all__ = [
    "OperatingPointResult",
    "compute_operating_point",
    "operating_point_app",
    "static_operating_point",
]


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
        ax2.set_ylabel("efficiency (-)")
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
    t = _tractor(tractor)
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
    t = _tractor(tractor)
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
