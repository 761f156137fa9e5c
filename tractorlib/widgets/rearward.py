"""App of sec. 14.6: slope, hitch height, drawbar angle and rotation -> overturn margin.

Painter, :func:`rearward_overturn_app` and :func:`static_rearward_overturn`; the compute they call (re-exported here) is
:mod:`tractorlib.widgets.compute.rearward`.
"""

from __future__ import annotations

import math

import numpy as np

from .. import _validate as v
from .. import drawing
from ..errors import InputError
from ._base import (
    App,
    Painter,
    _need_widgets,
    _slider,
    _static_fig,
)
from .compute._common import (
    _hitch_tractor,
    _tractor,
    deg,
    kN,
)
from .compute.rearward import (
    RearwardOverturnResult,
    compute_rearward_overturn,
)

__all__ = [
    "RearwardOverturnResult",
    "compute_rearward_overturn",
    "rearward_overturn_app",
    "static_rearward_overturn",
]


class _OverturnPainter(Painter):
    def dynamic_artists(self):
        return (
            self.ref.artists
            + self.sk.artists
            + [
                self.vert,
                self.curve,
                self.pt,
                self.stat,
                self.info,
                self.parrow,
                self.plabel,
            ]
        )

    def setup(self, fig):
        self.ax, self.ax2 = fig.subplots(1, 2, gridspec_kw=dict(width_ratios=[1.2, 1]))
        t = self.tractor
        self.ref = drawing.draw_tractor(self.ax, t, color="0.5", linestyle="--", alpha=0.8)
        self.sk = drawing.draw_tractor(self.ax, t)
        self.vert = self.ax.axvline(0.0, color="C3", ls=":", lw=1)
        self.parrow = self.ax.annotate(
            "",
            xy=(0, 0),
            xytext=(0, 0),
            zorder=8,
            arrowprops=dict(arrowstyle="-|>", lw=2, color="C1"),
        )
        self.plabel = self.ax.text(
            0.02, 0.97, "", color="C1", fontsize=8.5, va="top", transform=self.ax.transAxes
        )
        self.ax.set_xlim(-2.4, t.wheelbase + 1.4)
        self.ax.set_ylim(-1.2, 4.2)
        # a fixed title: the slope and rotation are in the readout (text is the costly
        # part of a frame)
        self.ax.set_title("rotation about the rear axle (dashed: at rest)", fontsize=10)
        self._hh = None
        ax2 = self.ax2
        (self.curve,) = ax2.plot([], [], "C0-", label="critical pitch rate (14.29)")
        (self.pt,) = ax2.plot([], [], "C1o")
        self.stat = ax2.axvline(90, color="C3", ls="--", lw=1, label="static instability")
        ax2.set_xlim(0, 90)
        ax2.set_ylim(0, 2.5)
        ax2.set_xlabel("rotation theta (deg)")
        ax2.set_ylabel("critical pitch rate (rad/s)")
        ax2.legend(fontsize=8, loc="upper right")
        ax2.grid(alpha=0.3)

    def draw(self, r):
        if r.hitch_height != self._hh:
            t = _hitch_tractor(self.tractor, r.hitch_height)
            for sk in (self.ref, self.sk):
                sk.set_tractor(t)
            self._hh = r.hitch_height
        self.ref.update(0.0, 0.0, r.slope)
        self.sk.update(r.rotation_angle, 0.0, r.slope)
        ax = self.sk.points["rear_axle"][0]
        self.vert.set_xdata([ax, ax])
        # the drawbar force at the hitch, at alpha below the ground direction
        hitch, b, a = self.sk.points["hitch"], r.slope, r.drawbar_angle
        d = -math.cos(a) * np.array([math.cos(b), math.sin(b)]) - math.sin(a) * np.array(
            [-math.sin(b), math.cos(b)]
        )
        self.parrow.set_position(tuple(hitch))
        self.parrow.xy = tuple(hitch + 1.0 * d)
        ps = r.stability_pull
        self.plabel.set_text(
            f"P (orange) lifts the front at {ps / kN:.1f} kN"
            if math.isfinite(ps)
            else "P (orange) never lifts the front (it pulls upward)"
        )
        self.curve.set_data(np.degrees(r.curve_theta), r.curve_rate)
        ts = math.degrees(r.theta_static)
        self.stat.set_xdata([ts, ts])
        th = math.degrees(r.rotation_angle)
        cr = r.critical_rate
        self.pt.set_data([th], [cr if math.isfinite(cr) else 0.0])
        lines = [
            f"slope {math.degrees(r.slope):.1f} deg, rotation {th:.1f} deg",
            f"margin to static instability {math.degrees(r.margin):6.1f} deg",
        ]
        if math.isfinite(cr):
            lines.append(f"critical pitch rate {cr:6.3f} rad/s")
        lines.append(
            f"front wheels lift at pull {ps / kN:6.1f} kN (eq. 14.21)"
            if math.isfinite(ps)
            else "no pull lifts the front wheels (eq. 14.21)"
        )
        self.info.set_text("\n".join(lines))


def rearward_overturn_app(tractor=None):
    """App (sec. 14.6): slope, hitch height, drawbar angle and rotation -> overturn margin.

    Sliders: slope (deg), hitch height (m), drawbar angle (deg), rotation angle theta
    (deg). Left: the tractor rotated about its rear axle over the dashed static outline.
    Right: the critical pitch rate (eq. 14.29) against theta up to the static-instability
    angle, with the current point; the text gives the margin and the pull that lifts the
    front wheels (eq. 14.21, set by hitch height and drawbar angle).

    Parameters
    ----------
    tractor : Tractor, optional -- default the homework tractor

    Returns
    -------
    App

    Examples
    --------
    >>> app = rearward_overturn_app()
    >>> app.set(rotation_angle=90.0)
    >>> app.result.status
    'overturn'
    """
    _need_widgets()
    t = _tractor(tractor)
    controls = {
        "slope": _slider("float", 0.0, -10.0, 30.0, 0.5, "slope (deg)", "deg", ".1f"),
        "hitch_height": _slider(
            "float", round(t.r_r - t.hitch.below, 3), 0.2, 1.2, 0.01, "hitch height (m)", "m", ".2f"
        ),
        "drawbar_angle": _slider(
            "float", 15.0, -30.0, 45.0, 1.0, "drawbar angle (deg)", "deg", ".0f"
        ),
        "rotation_angle": _slider("float", 10.0, 0.0, 90.0, 0.5, "rotation (deg)", "deg", ".1f"),
    }

    def to_si(r):
        return dict(
            slope=r["slope"] * deg,
            hitch_height=r["hitch_height"],
            drawbar_angle=r["drawbar_angle"] * deg,
            rotation_angle=r["rotation_angle"] * deg,
        )

    return App(
        "rearward_overturn",
        compute_rearward_overturn,
        controls,
        to_si,
        _OverturnPainter(tractor),
        (10.5, 4.0),
        tractor,
        {},
    )


def static_rearward_overturn(tractor=None, slopes_deg=(0.0, 10.0, 15.0, 20.0)):
    """Static twin of :func:`rearward_overturn_app`: critical pitch rate against rotation,
    one curve per slope, each ending at its static-instability angle; and the double
    exposure of a 20 deg rotation.

    Parameters
    ----------
    tractor : Tractor, optional
    slopes_deg : sequence of float, deg -- 1 to 10 slopes, each ``|slope| < 45`` deg

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = static_rearward_overturn()
    >>> len(fig.axes[1].lines) >= 4
    True
    """
    t = _tractor(tractor)
    slopes_deg = v.in_range("slopes_deg", slopes_deg, -45.0, 45.0, "deg", True, True)
    if np.ndim(slopes_deg) != 1 or not 1 <= np.size(slopes_deg) <= 10:
        raise InputError("slopes_deg", v._describe(slopes_deg), "a list of 1 to 10 slopes")
    fig, (ax0, ax) = _static_fig(figsize=(10, 3.8))
    drawing.double_exposure(
        t, pitch=math.radians(20), ax=ax0, title="20 deg rotation about the rear axle"
    )
    ax0.set_ylim(-0.4, 3.8)
    for k, sd in enumerate(slopes_deg):
        r = compute_rearward_overturn(slope=sd * deg, tractor=t)
        ax.plot(np.degrees(r.curve_theta), r.curve_rate, f"C{k}-", label=f"slope {sd:g} deg")
        ax.plot([math.degrees(r.theta_static)], [0.0], f"C{k}o")
    ax.set_xlabel("rotation theta (deg)")
    ax.set_ylabel("critical pitch rate (rad/s)")
    ax.set_title("faster than this at theta: overturns (eq. 14.29)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig
