"""Animations of the tractor sketch: bounce--pitch modes and a rearward overturn.

Part of :mod:`tractorlib.drawing` (which exports both functions). Each function
draws the figure once, moves the :class:`~tractorlib.drawing.TractorSketch` artists in its
``update(i)``, closes the figure in pyplot and returns the
:class:`~matplotlib.animation.FuncAnimation`; show it with ``HTML(anim.to_jshtml())``.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from tractorlib import load_tractor
>>> from tractorlib.drawing.animation import animate_modes
>>> animate_modes(load_tractor(), [(1.0, -0.2)], frames=3).to_jshtml().count("<img") >= 0
True
"""

from __future__ import annotations

import html
import math
import re

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.animation import FuncAnimation

from .. import _validate as v
from .._figure_inputs import _flags, _frames, _state, _text, _tractor
from ..errors import InputError
from .mode_shapes import _amplitude, _mode_label, _mode_scale, _modes
from .sketch import draw_tractor

__all__ = ["animate_modes", "animate_overturn"]

#: smallest pixels per point at which the frames' text stays readable
_MIN_DPI = 80.0


#: matplotlib's to_jshtml buttons draw Font Awesome 4 icons from a CDN stylesheet; these
#: plain characters (in every system font) replace them, so the HTML loads nothing from
#: outside (JupyterLab has no Font Awesome 4; the offline book cannot reach the CDN).
_BUTTON_GLYPHS = {
    "fa-minus": "\u2212",
    "fa-fast-backward": "|\u25c0\u25c0",
    "fa-step-backward": "|\u25c0",
    "fa-play fa-flip-horizontal": "\u25c0",
    "fa-pause": "||",
    "fa-play": "\u25b6",
    "fa-step-forward": "\u25b6|",
    "fa-fast-forward": "\u25b6\u25b6|",
    "fa-plus": "+",
}
_CDN_LINK = re.compile(r"<link\b[^>]*\bhref=[\"']?(?:https?:)?//[^>]*>", re.IGNORECASE)
_ICON = re.compile(r'<i class="fa ([^"]*)"></i>')


def _accessible_html(text, description):
    """``to_jshtml`` output that loads nothing from outside and says what it shows.

    The Font Awesome stylesheet link (a CDN) is dropped and the button icons become plain
    characters (hidden from screen readers: every button has an ``aria-label``); the frame
    image gets ``description`` as its ``alt`` text and the frame slider a label.
    """
    text = _CDN_LINK.sub("", text)
    text = _ICON.sub(
        lambda m: f'<span aria-hidden="true">{_BUTTON_GLYPHS.get(m.group(1), "")}</span>', text
    )
    alt = html.escape(description, quote=True)
    text = re.sub(r'<img id="(_anim_img\w+)">', rf'<img id="\1" alt="{alt}">', text)
    return re.sub(
        r'(<input id="_anim_slider\w+" type="range")',
        r'\1 aria-label="animation frame"',
        text,
    )


class _Animation(FuncAnimation):
    """A :class:`~matplotlib.animation.FuncAnimation` whose ``to_jshtml`` (and notebook HTML)
    loads nothing from outside and carries a text alternative, :attr:`description`."""

    def __init__(self, fig, func, description, **kwargs):
        super().__init__(fig, func, **kwargs)
        self.description = description

    def to_jshtml(self, fps=None, embed_frames=True, default_mode=None):
        return _accessible_html(
            super().to_jshtml(fps, embed_frames, default_mode), self.description
        )


def _font_scale():
    """Factor on the font sizes so text stays readable in frames saved at a low dpi.

    Frames are saved at ``rcParams["savefig.dpi"]`` (the notebooks use 60 to keep the
    animations small): below :data:`_MIN_DPI` every font grows by ``_MIN_DPI / dpi``
    (a 10 pt label is then 11 px high at 60 dpi instead of 8).
    """
    dpi = plt.rcParams["savefig.dpi"]
    if dpi == "figure":
        dpi = plt.rcParams["figure.dpi"]
    return max(1.0, _MIN_DPI / float(dpi))


def _fonts(k):
    return {"font.size": 10.0 * k, "legend.fontsize": 8.0 * k}


def animate_modes(tractor, modes, amplitude=0.15, frames=40, interval=50):
    """Animation of the bounce--pitch modes, one panel per mode (sec. 14.7).

    Each panel shows the dashed static outline and the tractor swinging through one cycle
    of its mode (all modes are shown at the same visual rate; the titles give the true
    frequencies). Parameters as in :func:`mode_shapes_figure`; ``frames`` per cycle (an
    integer 2 to 1000), ``interval`` in ms (an integer 1 to 10 000).

    Returns
    -------
    matplotlib.animation.FuncAnimation -- show it with ``HTML(anim.to_jshtml())``

    >>> from tractorlib import load_tractor
    >>> anim = animate_modes(load_tractor(), [(1.0, -0.2), (1.0, 3.0)], frames=4)
    >>> len(anim.to_jshtml()) > 1000
    True
    """
    _tractor(tractor)
    ms = _modes(modes)
    amplitude = _amplitude(amplitude)
    frames, interval = _frames(frames, interval)
    fk = _font_scale()
    with plt.rc_context(_fonts(fk)):
        fig, axes = plt.subplots(
            len(ms), 1, figsize=(6, 2.9 * len(ms)), layout="constrained", squeeze=False
        )
        moving = []
        for i, (f, Z, Th) in enumerate(ms):
            ax = axes[i, 0]
            k = _mode_scale(tractor, Z, Th, amplitude)
            draw_tractor(
                ax,
                tractor,
                pivot="cg",
                color="0.5",
                linestyle="--",
                show_cg=False,
                show_hitch=False,
            )
            sk = draw_tractor(ax, tractor, pivot="cg")
            ax.set_title(_mode_label(i, f, Z, Th, tractor), fontsize=10 * fk)
            moving.append((sk, k * Z, k * Th))

    def update(i):
        s = math.sin(2 * math.pi * i / frames)
        changed = []
        for sk, Z, Th in moving:
            changed += sk.update(pitch=s * Th, bounce=s * Z)
        return changed

    description = (
        f"Animation ({frames} frames, buttons and a slider to step through them): the "
        "tractor sketch, side view, swinging through one cycle of each bounce-pitch mode "
        "over its dashed static outline; "
        + "; ".join(_mode_label(i, f, Z, Th, tractor) for i, (f, Z, Th) in enumerate(ms))
        + "."
    )
    anim = _Animation(fig, update, description, frames=frames, interval=interval, blit=False)
    plt.close(fig)
    return anim


def animate_overturn(
    tractor, times, theta, slope=0.0, frames=60, interval=50, chassis=True, title=None
):
    """Animation of a pitch history theta(t) about the rear axle (sec. 14.6, eq. 14.27).

    Parameters
    ----------
    tractor : Tractor
    times : array, s -- increasing sample times (2 to 1 000 000 of them, abs <= 1e6)
    theta : array, rad -- chassis pitch about the rear axle at those times (nose-up +),
        abs <= 2 pi
    slope : float, rad -- ground slope beta, abs < pi/2
    frames : int -- frames in the animation, 2 to 1000 (the history is resampled evenly in
        time)
    interval : int, ms between frames, 1 to 10 000
    chassis : bool -- if True the balance line uses the chassis CG (the body that rotates,
        sec. 14.6); otherwise the tractor CG
    title : str, optional -- at most 200 characters; default from the history: "rearward
        overturn about the rear
        axle" if theta reaches the balance angle, else "front lifts ..., no overturn"
        (with the largest pitch and whether it comes back down)

    The left panel shows the tractor turning about the rear axle with a dotted vertical
    through the axle: once the CG crosses it the tractor has passed static instability
    (theta_1c + beta + theta = 90 deg). The right panel plots theta(t) with a moving marker.

    Returns
    -------
    matplotlib.animation.FuncAnimation

    >>> import numpy as np
    >>> from tractorlib import load_tractor
    >>> t = np.linspace(0, 1, 11)
    >>> anim = animate_overturn(load_tractor(), t, 0.8 * t ** 2, frames=5)
    >>> len(anim.to_jshtml()) > 1000
    True
    """
    _tractor(tractor)
    tt = np.asarray(v.in_range("times", times, -1e6, 1e6, "s"), dtype=float)
    th = np.asarray(v.in_range("theta", theta, -2 * math.pi, 2 * math.pi, "rad"), dtype=float)
    _, _, slope = _state(slope=slope)
    (chassis,) = _flags(chassis=chassis)
    _text("title", title)
    if tt.ndim != 1 or tt.shape != th.shape or not 2 <= tt.size <= 1_000_000:
        raise InputError(
            "theta",
            v._Shown(f"an array of shape {th.shape}"),
            f"1-D, of the shape of times {tt.shape}, 2 to 1 000 000 values",
        )
    if np.any(np.diff(tt) <= 0):
        raise InputError("times", v._Shown("not increasing"), "strictly increasing", "s")
    frames, interval = _frames(frames, interval)
    ft = np.linspace(tt[0], tt[-1], frames)
    fth = np.interp(ft, tt, th)
    if chassis and tractor.rear_wheels is not None:
        c = tractor.chassis
        theta1 = math.atan2(c.z, c.x)
    else:
        theta1 = tractor.theta1t
    balance = math.degrees(math.pi / 2 - theta1 - slope)

    if title is None:
        top = math.degrees(float(np.max(th)))
        if top >= balance:
            title = "rearward overturn about the rear axle"
        elif abs(math.degrees(th[-1])) <= 1.0:
            title = f"front lifts (up to {top:.1f} deg) and recovers: no overturn"
        else:
            title = f"front lifts (up to {top:.1f} deg), no overturn"
    fk = _font_scale()
    with plt.rc_context(_fonts(fk)):
        fig, (ax, ax2) = plt.subplots(
            1, 2, figsize=(9, 3.8), layout="constrained", gridspec_kw=dict(width_ratios=[1.6, 1])
        )
        draw_tractor(ax, tractor, slope=slope, color="0.5", linestyle="--", alpha=0.8)
        sk = draw_tractor(ax, tractor, slope=slope)
        axle = sk.points["rear_axle"]
        ax.axvline(axle[0], color="C3", ls=":", lw=1)
        L = tractor.wheelbase
        ax.set_xlim(-2.2, L + 1.2)
        ax.set_ylim(-0.3, max(2.4 * tractor.r_r + 0.6, tractor.r_r + L + 1.0))
        ax.set_title(title, fontsize=10 * fk)
        label = ax.text(0.02, 0.97, "", transform=ax.transAxes, va="top", fontsize=9 * fk)
        ax2.plot(tt, np.degrees(th), "C0-")
        ax2.axhline(balance, color="C3", ls=":", lw=1)
        ax2.text(
            tt[0], balance, " balance (CG over axle)", color="C3", va="bottom", fontsize=8 * fk
        )
        (dot,) = ax2.plot([], [], "o", color="C1")
        ax2.set_xlabel("time (s)")
        ax2.set_ylabel("pitch theta (deg)")

    def update(i):
        sk.update(pitch=fth[i])
        dot.set_data([ft[i]], [math.degrees(fth[i])])
        label.set_text(f"t = {ft[i]:.2f} s, theta = {math.degrees(fth[i]):.1f} deg")
        return sk.artists + [dot, label]

    update(0)
    description = (
        f"Animation ({frames} frames, buttons and a slider to step through them): {title}. "
        f"Left, the tractor sketch pitching about the rear axle on a "
        f"{math.degrees(slope):.0f} deg slope, with a dotted vertical through the axle; "
        f"right, pitch theta against time from {tt[0]:.2f} to {tt[-1]:.2f} s, reaching "
        f"{math.degrees(float(np.max(th))):.1f} deg, with the balance angle "
        f"{balance:.1f} deg (CG over the axle) as a dotted line."
    )
    anim = _Animation(fig, update, description, frames=frames, interval=interval, blit=False)
    plt.close(fig)
    return anim
