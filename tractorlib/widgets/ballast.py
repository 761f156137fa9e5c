"""App of the design layer (docs/DECISIONS.md#design-layer): front and rear ballast -> efficiency, slip, margins.

Painter, :func:`ballast_app` and :func:`static_ballast`; the compute they call (re-exported here) is
:mod:`tractorlib.widgets.compute.ballast`.
"""

from __future__ import annotations

import numpy as np

from .. import _validate as v
from .. import design as _design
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
    PULL_RANGE,
    AppError,
    _checked_gear_pull,
    _tractor,
    kN,
)
from .compute.ballast import (
    _REAR_SWEEP,
    BallastResult,
    compute_ballast,
)

__all__ = ["BallastResult", "compute_ballast", "ballast_app", "static_ballast"]


class _BallastPainter(Painter):
    def dynamic_artists(self):
        return [self.te, self.pt, self.sl, self.ps, self.sh, self.title]

    def setup(self, fig):
        self.ax, self.ax2 = fig.subplots(1, 2)
        ax, ax2 = self.ax, self.ax2
        (self.te,) = ax.plot([], [], "C2-", label="tractive efficiency")
        (self.pt,) = ax.plot([], [], "C2o")
        ax.set_xlim(0, _REAR_SWEEP[-1])
        ax.set_ylim(0.6, 0.9)
        ax.set_xlabel("rear-wheel ballast (kg)")
        ax.set_ylabel("tractive efficiency (-)")
        ax.grid(alpha=0.3)
        (self.sl,) = ax2.plot([], [], "C3-", label="rear slip (%)")
        (self.sh,) = ax2.plot([], [], "C0-", label="front share under pull (%)")
        (self.ps,) = ax2.plot([], [], "C3o")
        ax2.axhline(20, color="C0", ls=":", lw=1)
        ax2.set_xlim(0, _REAR_SWEEP[-1])
        ax2.set_ylim(0, 60)
        ax2.set_xlabel("rear-wheel ballast (kg)")
        ax2.set_ylabel("slip, front share (%)")
        ax2.legend(loc="upper right", fontsize=8)
        ax2.grid(alpha=0.3)
        # the title of both panels, laid out at its longest (the layout is fixed once)
        # (over the left panel: a phone shows the panels apart)
        self.title = fig.suptitle(
            "front weights 2000 kg, pull 100 kN", fontsize=10, x=0.02, ha="left"
        )

    def draw(self, r):
        if isinstance(r, AppError) or r.rear_sweep is None:
            self.info.set_text("")
            return
        x = r.rear_sweep
        self.te.set_data(x, r.te_sweep)
        self.sl.set_data(x, r.slip_sweep * 100)
        self.sh.set_data(x, r.share_sweep * 100)
        self.pt.set_data([r.rear_mass], [r.tractive_efficiency])
        self.ps.set_data([r.rear_mass], [r.slip * 100])
        self.title.set_text(
            f"front weights {r.front_mass:.0f} kg, pull {r.drawbar_pull / kN:.0f} kN"
        )
        if np.isfinite(r.slip):
            self.info.set_text(
                f"TE {r.tractive_efficiency:.3f}  slip {r.slip * 100:.1f} %  "
                f"speed {r.travel_speed * 3.6:.2f} km/h\n"
                f"front share {r.front_share * 100:.0f} % (rest {r.front_share_static * 100:.0f} %)"
                f"  tyres {r.front_load_ratio * 100:.0f} / {r.rear_load_ratio * 100:.0f} % rated\n"
                f"front-lift pull ratio {r.stability_ratio:.2f}  "
                f"critical pitch rate {r.critical_pitch_rate:.2f} rad/s  "
                f"overturn speed {r.overturn_speed:.2f} m/s  ride {r.f1:.2f}/{r.f2:.2f} Hz"
            )
        else:
            self.info.set_text("")


def ballast_app(
    tractor=None, gear=7, slope=0.0, drawbar_angle=DEFAULT_DRAWBAR_ANGLE, cone_index=1750e3
):
    """App: front weights, rear-wheel ballast and pull -> efficiency, slip and margins.

    Parameters
    ----------
    tractor : Tractor, optional -- default the homework tractor
    gear : int -- fixed setting
    slope, drawbar_angle : float, rad -- fixed settings
    cone_index : float, Pa -- fixed setting

    Returns
    -------
    App

    Examples
    --------
    >>> app = ballast_app(gear=4)
    >>> app.set(rear_mass=3000.0, drawbar_pull=80.0)
    >>> app.result.status
    'overload'
    """
    _need_widgets()
    _, gear, _, slope, drawbar_angle, cone_index = _checked_gear_pull(
        tractor, gear, 0.0, slope, drawbar_angle, cone_index
    )
    _design.Duty(0.0, gear, slope, drawbar_angle, cone_index)  # the ranges
    controls = {
        "front_mass": _slider("float", 0.0, 0.0, 2000.0, 50.0, "front weights (kg)", "kg", ".0f"),
        "rear_mass": _slider("float", 0.0, 0.0, 3000.0, 50.0, "rear ballast (kg)", "kg", ".0f"),
        "drawbar_pull": _slider("float", 30.0, 0.0, 100.0, 1.0, "drawbar pull (kN)", "kN", ".0f"),
    }

    def to_si(r):
        return dict(
            front_mass=r["front_mass"],
            rear_mass=r["rear_mass"],
            drawbar_pull=r["drawbar_pull"] * kN,
        )

    return App(
        "ballast",
        compute_ballast,
        controls,
        to_si,
        _BallastPainter(tractor),
        (10.5, 3.8),
        tractor,
        dict(gear=gear, slope=slope, drawbar_angle=drawbar_angle, cone_index=cone_index),
        prefetch=("front_mass", "drawbar_pull"),
    )


def static_ballast(
    tractor=None, pulls=(20e3, 30e3, 45e3), gear=7, drawbar_angle=DEFAULT_DRAWBAR_ANGLE
):
    """Static twin of :func:`ballast_app`: tractive efficiency and slip against rear
    ballast, one curve per pull (no front weights).

    Parameters
    ----------
    tractor : Tractor, optional
    pulls : sequence of float, N -- 1 to 10 pulls, each 0 ... 1e7 N
    gear : int
    drawbar_angle : float, rad

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> len(static_ballast(pulls=(30e3,)).axes[0].lines)
    1
    """
    t = _tractor(tractor)
    pulls = v.in_range("pulls", pulls, *PULL_RANGE, "N")
    if np.ndim(pulls) != 1 or not 1 <= np.size(pulls) <= 10:
        raise InputError("pulls", v._describe(pulls), "a list of 1 to 10 pulls")
    fig, (ax, ax2) = _static_fig()
    for k, p in enumerate(pulls.tolist()):
        r = compute_ballast(0.0, 0.0, p, gear, drawbar_angle=drawbar_angle, tractor=t)
        ok = np.isin(r.status_sweep, ("ok", "overload"))
        x = r.rear_sweep[ok]
        ax.plot(x, r.te_sweep[ok], f"C{k}-", label=f"{p / kN:.0f} kN")
        ax2.plot(x, r.slip_sweep[ok] * 100, f"C{k}-", label=f"{p / kN:.0f} kN")
    ax.set_xlabel("rear-wheel ballast (kg)")
    ax.set_ylabel("tractive efficiency")
    ax2.set_xlabel("rear-wheel ballast (kg)")
    ax2.set_ylabel("rear slip (%)")
    for a in (ax, ax2):
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    ax.set_title(f"gear {gear}: ballast pays only where the slip is high", fontsize=9)
    return fig
