"""App of sec. 14.8: speed and steer angle -> understeer, yaw-rate gain, stability.

Painter, :func:`handling_app` and :func:`static_handling`; the compute they call (re-exported here) is
:mod:`tractorlib.widgets.compute.handling`.
"""

from __future__ import annotations

import math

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
    _tractor,
    deg,
)
from .compute.handling import (
    _HANDLING_SPEEDS,
    LINEAR_LIMIT,
    REAR_SCALE_RANGE,
    HandlingResult,
    compute_handling,
)

__all__ = ["HandlingResult", "compute_handling", "handling_app", "static_handling"]


class _HandlingPainter(Painter):
    def dynamic_artists(self):
        return [self.g, self.pt, self.uc, self.r, self.rss, self.info, self.rad, self.rpt, self.uc3]

    def setup(self, fig):
        self.ax, self.ax3, self.ax2 = fig.subplots(1, 3)
        ax3 = self.ax3
        (self.rad,) = ax3.plot([], [], "C2-", label="steady turn radius")
        (self.rpt,) = ax3.plot([], [], "ko")
        self.uc3 = ax3.axvline(-1, color="C3", ls="--")
        ax3.set_xlim(0, _HANDLING_SPEEDS[-1])
        ax3.set_yscale("log")
        ax3.set_ylim(2, 2000)
        ax3.set_xlabel("speed u (m/s)")
        ax3.set_ylabel("turn radius R (m)")
        ax3.legend(fontsize=8, loc="upper left")
        ax3.grid(alpha=0.3, which="both")
        ax = self.ax
        (self.g,) = ax.plot([], [], "C0-", label="steady yaw-rate gain r/delta")
        (self.pt,) = ax.plot([], [], "ko")
        self.uc = ax.axvline(-1, color="C3", ls="--", label="critical speed")
        ax.set_xlim(0, _HANDLING_SPEEDS[-1])
        ax.set_ylim(-2, 8)
        ax.set_xlabel("speed u (m/s)")
        ax.set_ylabel("r / delta_f (1/s)")
        ax.legend(fontsize=8, loc="upper left")
        ax.grid(alpha=0.3)
        ax2 = self.ax2
        (self.r,) = ax2.plot([], [], "C1-", label="after a step steer")
        self.rss = ax2.axhline(0, color="0.5", ls=":", label="steady state")
        ax2.set_xlim(0, 4)
        ax2.set_ylim(-2, 8)
        ax2.set_xlabel("time (s)")
        ax2.set_ylabel("yaw rate / steer angle r/delta_f (1/s)")
        ax2.legend(fontsize=8, loc="upper right")
        ax2.grid(alpha=0.3)

    def draw(self, r):
        self.g.set_data(r.speeds, r.gain_curve)
        self.pt.set_data([r.speed], [r.yaw_rate_gain])
        uc = r.critical_speed
        self.uc.set_xdata([uc, uc] if math.isfinite(uc) else [-1, -1])
        self.uc3.set_xdata([uc, uc] if math.isfinite(uc) else [-1, -1])
        self.rad.set_data(r.speeds, r.radius_curve)
        rad = r.radius
        self.rpt.set_data([r.speed], [rad if math.isfinite(rad) else np.nan])
        self.r.set_data(r.t, np.clip(r.r_step / r.steer_angle, -20, 20))
        self.rss.set_ydata([r.yaw_rate_gain] * 2)
        us = r.overturn_speed
        tip = f"   tips above {us:.2f} m/s" if math.isfinite(us) else ""
        self.info.set_text(
            f"K_us {r.understeer:+.4f} rad ({r.character})\n"
            f"radius {rad:6.1f} m   lateral acceleration {r.lateral_acceleration:5.2f} m/s2 "
            f"(linear model to {LINEAR_LIMIT:.2f}){tip}"
            if math.isfinite(rad)
            else f"K_us {r.understeer:+.4f} rad ({r.character})\nno steady turn"
        )


def handling_app(tractor=None):
    """App (sec. 14.8): speed and steer angle -> understeer, yaw-rate gain, stability.

    Sliders: speed (m/s), steer angle (deg) and a factor on the rear cornering stiffness
    (to make the tractor oversteer). Left: the steady yaw-rate gain against speed with the
    current point and, for an oversteering setting, the critical speed. Middle: the steady
    turn radius at this steer angle against speed (eq. 14.52). Right: the yaw rate (per
    unit steer) after a step steer (linear bicycle model, yaw inertia taken equal to the
    pitch inertia).

    Parameters
    ----------
    tractor : Tractor, optional -- default the homework tractor

    Returns
    -------
    App

    Examples
    --------
    >>> app = handling_app()
    >>> app.set(speed=20.0, rear_stiffness_scale=0.2)
    >>> app.result.status
    'yaw_unstable'
    """
    _need_widgets()
    _tractor(tractor)
    controls = {
        "speed": _slider("float", 5.0, 0.5, 20.0, 0.1, "speed (m/s)", "m/s", ".1f"),
        "steer_angle": _slider("float", 3.0, 0.5, 30.0, 0.5, "steer angle (deg)", "deg", ".1f"),
        "rear_stiffness_scale": _slider(
            "float", 1.0, 0.2, 2.0, 0.05, "rear cornering stiffness factor", "", ".2f"
        ),
    }

    def to_si(r):
        return dict(
            speed=r["speed"],
            steer_angle=r["steer_angle"] * deg,
            rear_stiffness_scale=r["rear_stiffness_scale"],
        )

    return App(
        "handling",
        compute_handling,
        controls,
        to_si,
        _HandlingPainter(tractor),
        (10.5, 3.8),
        tractor,
        {},
    )


def static_handling(tractor=None, scales=(1.0, 0.6, 0.45, 0.3)):
    """Static twin of :func:`handling_app`: yaw-rate gain against speed for several rear
    cornering stiffnesses (understeer to oversteer, with the critical speeds), and the
    step-steer yaw rate at 5 m/s.

    Parameters
    ----------
    tractor : Tractor, optional
    scales : sequence of float -- 1 to 10 factors on the rear cornering stiffness, each
        1e-3 ... 100

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = static_handling()
    >>> len(fig.axes)
    2
    """
    t = _tractor(tractor)
    scales = v.in_range("scales", scales, *REAR_SCALE_RANGE)
    if np.ndim(scales) != 1 or not 1 <= np.size(scales) <= 10:
        raise InputError("scales", v._describe(scales), "a list of 1 to 10 factors")
    fig, (ax, ax2) = _static_fig()
    for k, sc in enumerate(scales.tolist()):
        r = compute_handling(5.0, 3 * deg, rear_stiffness_scale=sc, tractor=t)
        g = np.where(np.abs(r.gain_curve) < 50, r.gain_curve, np.nan)
        ax.plot(r.speeds, g, f"C{k}-", label=f"rear C x {sc:g}: {r.character}")
        if math.isfinite(r.critical_speed):
            ax.axvline(r.critical_speed, color=f"C{k}", ls=":", lw=1)
        ax2.plot(r.t, r.r_step, f"C{k}-", label=f"rear C x {sc:g}")
    ax.set_ylim(-2, 8)
    ax.set_xlabel("speed u (m/s)")
    ax.set_ylabel("r / delta_f (1/s)")
    ax.set_title("dotted: critical speeds (oversteer)", fontsize=9)
    ax2.set_xlabel("time (s)")
    ax2.set_ylabel("yaw rate after a 3 deg step at 5 m/s (rad/s)")
    for a in (ax, ax2):
        a.grid(alpha=0.3)
        a.legend(fontsize=7.5)
    return fig
