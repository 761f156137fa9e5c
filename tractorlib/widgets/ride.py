"""App of sec. 14.7: travel speed, tyre stiffness and damping -> ride response.

Painter, :func:`ride_app` and :func:`static_ride`; the compute they call (re-exported here) is
:mod:`tractorlib.widgets.compute.ride`.
"""

from __future__ import annotations

import math

import numpy as np

from .. import _validate as v
from .. import drawing
from .. import ride as _ride
from ..errors import InputError
from ._base import (
    App,
    Painter,
    _need_widgets,
    _slider,
)
from .compute._common import (
    _tractor,
    kN,
)
from .compute.ride import (
    _RIDE_FREQ,
    STIFFNESS_SCALE_RANGE,
    RideResult,
    compute_ride,
)

__all__ = ["RideResult", "compute_ride", "ride_app", "static_ride"]


class _RidePainter(Painter):
    def dynamic_artists(self):
        return [self.b, self.p, *self.nat, self.exf, self.exr, *self.lopes, self.speed, self.info]

    def setup(self, fig):
        self.ax, self.ax2 = fig.subplots(1, 2, gridspec_kw=dict(width_ratios=[1.2, 1]))
        ax = self.ax
        (self.b,) = ax.plot([], [], "C0-", label="bounce |Z| per m of ground wave")
        (self.p,) = ax.plot([], [], "C1-", label="pitch |Theta| L per m")
        self.nat = [ax.axvline(0, color="0.4", ls="--", lw=1) for _ in range(2)]
        self.exf = ax.axvline(0, color="C2", lw=2, alpha=0.6, label="front wheel rotation")
        self.exr = ax.axvline(0, color="C3", lw=2, alpha=0.6, label="rear wheel rotation")
        ax.set_xlim(0, _RIDE_FREQ[-1])
        ax.set_yscale("log")
        ax.set_ylim(0.01, 30)
        ax.set_xlabel("frequency (Hz)")
        ax.set_ylabel("response amplitude (per m of wave)")
        # the legend above the axes: inside, it covered the resonance peaks
        ax.legend(
            fontsize=7.5,
            loc="lower left",
            bbox_to_anchor=(0, 1.01),
            ncol=2,
            frameon=False,
            borderaxespad=0,
        )
        ax.grid(alpha=0.3)
        ax2 = self.ax2
        self.lopes = ax2.barh([0, 1, 2, 3], [0, 0, 0, 0], color=["C2", "C2", "C3", "C3"], alpha=0.7)
        self.speed = ax2.axvline(0, color="k", lw=2)
        ax2.set_yticks(
            [0, 1, 2, 3],
            ["front, mode 1", "front, mode 2", "rear, mode 1", "rear, mode 2"],
            fontsize=8,
        )
        ax2.set_xlim(0, 16)
        ax2.set_xlabel("road-lope speed (m/s); black: travel speed")

    def draw(self, r):
        self.b.set_data(r.freq, r.bounce_gain)
        self.p.set_data(r.freq, r.pitch_gain)
        for line, fn in zip(self.nat, r.frequencies):
            x = fn if math.isfinite(fn) else -1
            line.set_xdata([x, x])
        self.exf.set_xdata([r.excitation_front] * 2)
        self.exr.set_xdata([r.excitation_rear] * 2)
        vals = np.concatenate([r.lope_front, r.lope_rear])
        for bar, val in zip(self.lopes, vals):
            bar.set_width(val if math.isfinite(val) else 0.0)
        self.speed.set_xdata([r.travel_speed] * 2)
        fr = r.frequencies
        self.info.set_text(f"f1 {fr[0]:.2f} Hz  f2 {fr[1]:.2f} Hz\nspeed {r.travel_speed:.2f} m/s")


def ride_app(tractor=None):
    """App (sec. 14.7): travel speed, tyre stiffness and damping -> ride response.

    Sliders: travel speed (m/s), tyre stiffness factor, axle damping (kN s/m). Left: the
    bounce and pitch response to a ground wave against frequency, with the natural
    frequencies (dashed) and the wheel rotation frequencies at this speed. Right: the four
    road-lope speeds against the travel speed; near one of them the message warns of road
    lope.

    Parameters
    ----------
    tractor : Tractor, optional -- default the homework tractor

    Returns
    -------
    App

    Examples
    --------
    >>> ride_app().result.status
    'ok'
    """
    _need_widgets()
    _tractor(tractor)
    controls = {
        "travel_speed": _slider("float", 5.0, 0.5, 15.0, 0.05, "travel speed (m/s)", "m/s", ".2f"),
        "stiffness_scale": _slider(
            "float", 1.0, 0.05, 3.0, 0.05, "tyre stiffness factor", "", ".2f"
        ),
        "damping": _slider(
            "float", 4.0, 0.0, 40.0, 0.5, "damping per axle (kN s/m)", "kN s/m", ".1f"
        ),
    }

    def to_si(r):
        return dict(
            travel_speed=r["travel_speed"],
            stiffness_scale=r["stiffness_scale"],
            damping=r["damping"] * kN,
        )

    return App(
        "ride", compute_ride, controls, to_si, _RidePainter(tractor), (10.5, 3.8), tractor, {}
    )


def static_ride(tractor=None, scales=None):
    """Static twin of :func:`ride_app`: the modes (double exposure) and the natural
    frequencies and road-lope speeds against the tyre stiffness factor.

    Parameters
    ----------
    tractor : Tractor, optional
    scales : array, optional -- 2 to 1000 tyre stiffness factors, each 1e-3 ... 100
        (default 0.4 ... 3.0)

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = static_ride()
    >>> len(fig.axes)
    3
    """
    t = _tractor(tractor)
    if scales is None:
        scales = np.linspace(0.4, 3.0, 27)
    else:
        scales = v.in_range("scales", scales, *STIFFNESS_SCALE_RANGE)
        if np.ndim(scales) != 1 or not 2 <= np.size(scales) <= 1000:
            raise InputError("scales", v._describe(scales), "an array of 2 to 1000 factors")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(10, 5.6), layout="constrained")
    plt.close(fig)
    gs = fig.add_gridspec(2, 2)
    modes = _ride.natural_frequencies(t)
    for j in range(2):
        ax = fig.add_subplot(gs[j, 0])
        drawing.draw_mode_shape(
            ax,
            t,
            modes.ratio[j],
            1.0,
            amplitude=0.2,
            label=f"mode {j + 1}: {modes.frequency[j]:.2f} Hz, node {modes.node[j]:+.2f} m from CG",
        )
    ax = fig.add_subplot(gs[:, 1])
    k0 = _ride.tire_spring_rates(t)
    m = _ride.natural_frequencies(t, K_f=scales * k0.K_f, K_r=scales * k0.K_r)
    circ_f, circ_r = t.front.tire.rolling_circumference, t.rear.tire.rolling_circumference
    for j, ls in ((0, "-"), (1, "--")):
        ax.plot(scales, m.frequency[:, j] * circ_f, "C2" + ls, label=f"front tyre, mode {j + 1}")
        ax.plot(scales, m.frequency[:, j] * circ_r, "C3" + ls, label=f"rear tyre, mode {j + 1}")
    ax.axvline(1.0, color="0.5", lw=1)
    ax.set_xlabel("tyre stiffness factor")
    ax.set_ylabel("road-lope speed (m/s)")
    ax.set_title("speeds to avoid (once-per-revolution excitation)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig
