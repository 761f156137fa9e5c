"""App of sec. 14.9: speed, turn radius and loader on/off -> lateral overturn margin.

Painter, :func:`lateral_overturn_app` and :func:`static_lateral_overturn`; the compute they call (re-exported here) is
:mod:`tractorlib.widgets.compute.lateral`.
"""

from __future__ import annotations

from .. import drawing
from .. import stability as _stab
from ._base import (
    App,
    Painter,
    _need_widgets,
    _slider,
    _static_fig,
    _w,
)
from .compute._common import _tractor
from .compute.lateral import (
    _LAT_R,
    DEFAULT_LOADER,
    LateralOverturnAppResult,
    compute_lateral_overturn,
)

__all__ = [
    "LateralOverturnAppResult",
    "compute_lateral_overturn",
    "lateral_overturn_app",
    "static_lateral_overturn",
]


class _LateralPainter(Painter):
    def dynamic_artists(self):
        return [self.c, self.o, self.pt, self.info]

    def setup(self, fig):
        self.ax, self.ax2 = fig.subplots(1, 2, gridspec_kw=dict(width_ratios=[1, 1.1]))
        ax = self.ax
        (self.c,) = ax.plot([], [], "C0-", lw=2, label="u_s, this setting")
        (self.o,) = ax.plot([], [], "0.6", ls="--", label="u_s, other loader state")
        (self.pt,) = ax.plot([], [], "ko", ms=7)
        ax.set_xlim(0, _LAT_R[-1])
        ax.set_ylim(0, 14)
        ax.set_xlabel("turn radius R (m)")
        ax.set_ylabel("speed (m/s)")
        ax.legend(fontsize=8, loc="upper left")
        ax.grid(alpha=0.3)
        t = self.tractor
        cg0 = _stab.lateral_cg(t)
        cg1 = _stab.lateral_cg(t, DEFAULT_LOADER)
        drawing.plan_view_tipping(t, cg=(cg0.x, cg0.y), cg_with_loader=(cg1.x, cg1.y), ax=self.ax2)

    def draw(self, r):
        self.c.set_data(r.radii, r.curve)
        self.o.set_data(r.radii, r.curve_other)
        self.pt.set_data([r.turn_radius], [r.speed])
        self.pt.set_color("C3" if r.status != "ok" else "k")
        self.info.set_text(
            f"u_s {r.overturn_speed:5.2f} m/s  margin {r.speed_margin:+5.2f} m/s\n"
            f"loader {'raised' if r.loader else 'off'}"
        )


def lateral_overturn_app(tractor=None):
    """App (sec. 14.9): speed, turn radius and loader on/off -> lateral overturn margin.

    Sliders: speed (m/s), turn radius (m), and a toggle for the raised, loaded front-end
    loader of problem 14.11. Left: the overturn speed against the radius (with and without
    the loader) and the current point. Right: the plan view with the tipping axis and the
    arm of each CG.

    Parameters
    ----------
    tractor : Tractor, optional -- default the homework tractor

    Returns
    -------
    App

    Examples
    --------
    >>> app = lateral_overturn_app()
    >>> app.set(speed=6.2, loader=True)
    >>> app.result.status
    'overturn'
    """
    _need_widgets()
    _tractor(tractor)
    controls = {
        "speed": _slider("float", 4.0, 0.0, 12.0, 0.1, "speed (m/s)", "m/s", ".1f"),
        "turn_radius": _slider("float", 7.0, 1.5, 20.0, 0.1, "turn radius (m)", "m", ".1f"),
        "loader": _w.ToggleButton(value=False, description="front loader raised"),
    }

    def to_si(r):
        return dict(speed=r["speed"], turn_radius=r["turn_radius"], loader=bool(r["loader"]))

    return App(
        "lateral_overturn",
        compute_lateral_overturn,
        controls,
        to_si,
        _LateralPainter(tractor),
        (10.5, 3.8),
        tractor,
        {},
    )


def static_lateral_overturn(tractor=None):
    """Static twin of :func:`lateral_overturn_app`: overturn speed against turn radius with
    and without the loader, and the plan view of the tipping axis.

    Parameters
    ----------
    tractor : Tractor, optional

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = static_lateral_overturn()
    >>> len(fig.axes)
    2
    """
    t = _tractor(tractor)
    fig, (ax, ax2) = _static_fig(figsize=(10, 3.8))
    r0 = compute_lateral_overturn(0.0, 7.0, loader=False, tractor=t)
    ax.plot(r0.radii, r0.curve, "C0-", label="no loader")
    ax.plot(r0.radii, r0.curve_other, "C1-", label="loader raised, loaded")
    ax.fill_between(r0.radii, r0.curve_other, 14, color="C3", alpha=0.08)
    ax.set_ylim(0, 14)
    ax.set_xlabel("turn radius R (m)")
    ax.set_ylabel("overturn speed u_s (m/s)")
    ax.set_title("above a curve the tractor tips (eq. 14.53)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    cg0, cg1 = _stab.lateral_cg(t), _stab.lateral_cg(t, DEFAULT_LOADER)
    drawing.plan_view_tipping(t, cg=(cg0.x, cg0.y), cg_with_loader=(cg1.x, cg1.y), ax=ax2)
    return fig
