"""App of secs 14.4-14.5: drawbar pull, hitch height and slope -> axle reactions.

:func:`compute_drawbar` (the pure logic, a :class:`DrawbarResult`), the painter, the app
:func:`drawbar_app` and its static twin :func:`static_drawbar`.

Examples
--------
>>> from tractorlib.widgets.drawbar import compute_drawbar
>>> r = compute_drawbar(140e3, hitch_height=1.1)
>>> r.limited_by, r.status
('stability', 'front_lift')
>>> r.message
'the front wheels would lift (R_f < 0): the pull exceeds the stability limit of eq. 14.21; max pull P_s cos(alpha) = 84.0 kN'
"""

from __future__ import annotations

import functools
import math
from typing import NamedTuple

import numpy as np

from .. import drawing
from .. import statics as _statics
from ..results import result
from ._base import (
    DEFAULT_DRAWBAR_ANGLE,
    App,
    AppResult,
    Painter,
    _hitch_tractor,
    _need_widgets,
    _slider,
    _stability_pull,
    _static_fig,
    _tractor,
    deg,
    kN,
)

__all__ = ["DrawbarResult", "compute_drawbar", "drawbar_app", "static_drawbar"]

#: fine pull grid of the drawbar app, N (0.25 kN steps): one vectorised solve finds the limit
_DRAWBAR_FINE = np.linspace(0.0, 160e3, 641)

#: status of the first failed point of the sweep -> the limit it names
_LIMIT_OF = {
    "front_lift": "stability",
    "traction": "traction",
    "torque": "power",
    "rear_lift": "stability",
    "braking": "braking",
}
_STATUS_OF = {"stability": "front_lift", "traction": "traction", "power": "torque"}


@result
class DrawbarResult(AppResult):
    """Axle reactions at a pull and the limit on the pull, from :func:`compute_drawbar`.

    Attributes
    ----------
    drawbar_pull : float, N -- ``P cos(alpha)``, as asked
    slope, drawbar_angle : float, rad -- beta and alpha
    hitch_height : float, m -- hitch above the ground
    gear : int -- gear of the power limit
    R_f, R_r : float, N -- axle reactions (:func:`~tractorlib.statics.operating_point`;
        NaN when impossible)
    R_f0, R_r0 : float, N -- the reactions with no pull, same slope
    transfer : float, N -- ``R_f0 - R_f``, the drawbar weight transfer off the front axle
    front_share : float -- ``R_f / R_f0``
    slip : float -- rear-wheel slip
    stability_pull : float, N -- ``P_s cos(alpha)`` (eq. 14.21, with the model's rear
        resistance ratio)
    lift_margin : float, N -- ``stability_pull - drawbar_pull``
    status : str -- the operating point's (``"ok"``, ``"front_lift"``, ``"traction"``,
        ``"torque"``, ``"braking"``, ``"rear_lift"``); with the sweep, past the largest
        pull: the status of the limit met first as the pull rises
    context : str -- the bound behind a failed status (for ``message``)
    pulls, R_f_sweep, R_r_sweep : ndarray, N -- the solvable part of the sweep (for the
        plot); ``None`` without the sweep
    status_sweep : ndarray of str or None
    max_pull : float or None, N -- the largest pull on a 0.25 kN grid from 0 to 160 kN
        (``inf`` if none fails)
    limited_by : str or None -- ``"stability"``, ``"traction"`` or ``"power"``: the first
        limit met as the pull rises (``"none in range"`` if none)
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
    max_pull: float | None
    limited_by: str | None

    _summary = ("status", "drawbar_pull", "R_f", "R_r", "max_pull", "limited_by")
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
        "max_pull": "N",
    }


class _Sweep(NamedTuple):
    """The pull sweep of one setting (independent of the pull slider)."""

    max_pull: float
    limited_by: str
    first_bad: str  # status of the first failed point ("ok" if none)
    pulls: np.ndarray
    R_f: np.ndarray
    R_r: np.ndarray
    status: np.ndarray
    zero_R_f: float
    zero_R_r: float
    zero_rho: float


@functools.lru_cache(maxsize=256)
def _drawbar_sweep(t, slope, gear, drawbar_angle, cone_index):
    """Reactions over the pull sweep and the first limit met (cached: pull-independent)."""
    op = _statics.operating_point(
        t, _DRAWBAR_FINE, gear, slope=slope, drawbar_angle=drawbar_angle, cone_index=cone_index
    )
    s = np.asarray(op.status)
    R_f, R_r, rho = (np.asarray(x, dtype=float) for x in (op.R_f, op.R_r, op.rho_r))
    bad = np.flatnonzero(s != "ok")
    if bad.size == 0:
        k, max_pull, limited_by, first_bad = s.size, math.inf, "none in range", "ok"
    else:
        k = int(bad[0])
        max_pull = float(_DRAWBAR_FINE[k - 1]) if k > 0 else 0.0
        limited_by, first_bad = _LIMIT_OF.get(str(s[k]), str(s[k])), str(s[k])
    # the plotted curves: every 8th point (2 kN) of the solvable range plus its last point
    idx = np.unique(np.concatenate([np.arange(0, k, 8), [k - 1] if k > 0 else []]).astype(int))
    arrays = [_DRAWBAR_FINE[idx], R_f[idx], R_r[idx], s[idx]]
    for a in arrays:
        a.setflags(write=False)
    return _Sweep(
        max_pull, limited_by, first_bad, *arrays, float(R_f[0]), float(R_r[0]), float(rho[0])
    )


def _context(status, pull, gear, slope, max_pull, limited_by, stability_pull):
    """The bound behind a failed status, in words (for the message)."""
    bound = (
        f", max pull {max_pull / kN:.1f} kN"
        if max_pull is not None and math.isfinite(max_pull)
        else ""
    )
    if status == "front_lift":
        ps = max_pull if limited_by == "stability" else stability_pull
        return f"max pull P_s cos(alpha) = {ps / kN:.1f} kN"
    if status == "traction":
        return f"pull {pull / kN:.1f} kN asked{bound}"
    if status == "torque":
        return f"engine power limits the pull in gear {gear}{bound}"
    if status == "braking":
        return f"slope {math.degrees(slope):.1f} deg (outside this driving model)"
    if status == "rear_lift":
        return "the tractor would tip forward"
    return ""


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
    """Axle reactions, weight transfer and the limit on the pull (secs 14.4-14.5).

    Parameters
    ----------
    drawbar_pull : float, N -- ``P cos(alpha)``
    hitch_height : float, m, optional -- hitch above the ground (default the tractor's
        hitch; the setback behind the axle is kept)
    slope : float, rad -- beta, uphill positive
    gear : int -- gear for the power limit (default 3, as in problem 14.5(c))
    drawbar_angle : float, rad -- alpha (default 15 deg, problems 14.4-14.6)
    cone_index : float, Pa
    tractor : Tractor, optional -- default the homework tractor
    sweep : bool -- also solve a sweep of pulls (for the plot) and locate the largest
        pull and the limit that sets it (0.25 kN grid from 0 to 160 kN, one vectorised
        call)

    Returns
    -------
    DrawbarResult

    Examples
    --------
    >>> r = compute_drawbar(30e3, slope=0.0, gear=7)
    >>> r.status, round(r.R_f / 1e3, 1), r.limited_by
    ('ok', 34.2, 'traction')
    >>> compute_drawbar(30e3, slope=0.0, gear=1, hitch_height=0.85).status
    'ok'
    """
    t = _hitch_tractor(_tractor(tractor), hitch_height)
    pull, slope, alpha, gear = float(drawbar_pull), float(slope), float(drawbar_angle), int(gear)
    args = dict(slope=slope, drawbar_angle=alpha, cone_index=cone_index)
    sw = None
    if sweep:
        sw = _drawbar_sweep(t, slope, gear, alpha, float(cone_index))
        if pull <= sw.max_pull:
            op = _statics.operating_point(t, pull, gear, **args)
            R_f, R_r, slip, rho, status = op.R_f, op.R_r, op.s_r, op.rho_r, op.status
        else:
            # beyond the first limit met as the pull rises (the sweep found it): the solver
            # fails there; report that first limit rather than whichever one it names
            R_f = R_r = slip = rho = math.nan
            status = _STATUS_OF.get(sw.limited_by, sw.first_bad)
        zero_R_f, zero_R_r, zero_rho = sw.zero_R_f, sw.zero_R_r, sw.zero_rho
    else:
        op = _statics.operating_point(t, np.array([0.0, pull]), gear, **args)
        R_f, R_r, slip, rho = (float(np.asarray(x)[1]) for x in (op.R_f, op.R_r, op.s_r, op.rho_r))
        zero_R_f, zero_R_r, zero_rho = (float(np.asarray(x)[0]) for x in (op.R_f, op.R_r, op.rho_r))
        status = np.asarray(op.status)[1]
    R_f, R_r, status = float(R_f), float(R_r), str(status)
    rho = next((float(x) for x in (rho, zero_rho) if math.isfinite(x)), 0.0325)
    ps = _stability_pull(_statics, t, slope, alpha, rho)
    max_pull = sw.max_pull if sw is not None else None
    limited_by = sw.limited_by if sw is not None else None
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
        slip=float(slip),
        stability_pull=ps,
        lift_margin=ps - pull,
        status=status,
        context=_context(status, pull, gear, slope, max_pull, limited_by, ps),
        pulls=sw.pulls if sw is not None else None,
        R_f_sweep=sw.R_f if sw is not None else None,
        R_r_sweep=sw.R_r if sw is not None else None,
        status_sweep=sw.status if sw is not None else None,
        max_pull=max_pull,
        limited_by=limited_by,
    )


class _DrawbarPainter(Painter):
    def dynamic_artists(self):
        arts = [self.lf, self.lr, self.now, self.pf, self.pr, self.span, self.lim, self.info]
        arts += self.sketch.artists if self.sketch is not None else []
        for arr, txt in self.arrows.values():
            arts += [arr, txt]
        return arts

    def setup(self, fig):
        self.ax, self.ax2 = fig.subplots(1, 2, gridspec_kw=dict(width_ratios=[1, 1.25]))
        ax = self.ax
        (self.lf,) = ax.plot([], [], "C2-", label="R_f front")
        (self.lr,) = ax.plot([], [], "C0-", label="R_r rear")
        self.now = ax.axvline(0, color="k", lw=1)
        (self.pf,) = ax.plot([], [], "C2o")
        (self.pr,) = ax.plot([], [], "C0o")
        self.span = ax.axvspan(160, 170, color="C3", alpha=0.12)
        self.lim = ax.text(0.98, 0.97, "", transform=ax.transAxes, ha="right", va="top", fontsize=9)
        ax.set_xlim(0, _DRAWBAR_FINE[-1] / kN)
        ax.set_ylim(0, 130)
        ax.set_xlabel("drawbar pull P cos(alpha) (kN)")
        ax.set_ylabel("axle reaction (kN)")
        ax.legend(loc="upper left", fontsize=8)
        ax.grid(alpha=0.3)
        self.sketch = None
        self.arrows = {}

    def draw(self, r):
        if r.pulls is not None:
            self.lf.set_data(r.pulls / kN, r.R_f_sweep / kN)
            self.lr.set_data(r.pulls / kN, r.R_r_sweep / kN)
        x = r.drawbar_pull / kN
        self.now.set_xdata([x, x])
        self.pf.set_data([x], [r.R_f / kN])
        self.pr.set_data([x], [r.R_r / kN])
        mp = r.max_pull if r.max_pull is not None else math.inf
        xm = min(mp, _DRAWBAR_FINE[-1]) / kN
        self.span.set_x(xm)
        self.span.set_width(_DRAWBAR_FINE[-1] / kN - xm + 1)
        self.lim.set_text(
            f"max pull {mp / kN:.1f} kN\nlimited by {r.limited_by or '?'}"
            if math.isfinite(mp)
            else "no limit in range"
        )
        ax2 = self.ax2
        t = _hitch_tractor(self.tractor, r.hitch_height)
        if self.sketch is None or self.sketch.tractor is not t:
            for a in list(ax2.patches) + list(ax2.lines):
                a.remove()
            self.sketch = drawing.draw_tractor(ax2, t, slope=r.slope, alpha=0.7)
            ax2.set_xlim(-2.6, t.wheelbase + 1.4)
            ax2.set_ylim(-1.0, 3.6)
            ax2.set_xticks([])
            ax2.set_yticks([])
            ax2.set_xlabel("")
            ax2.set_ylabel("")
        else:
            self.sketch.update(0.0, 0.0, r.slope)
        for arr, txt in self.arrows.values():
            arr.remove()
            txt.remove()
        forces = {"R_f": r.R_f, "R_r": r.R_r, "P": r.drawbar_pull / math.cos(r.drawbar_angle)}
        forces = {k: (0.0 if not math.isfinite(val) else val) for k, val in forces.items()}
        self.arrows = drawing.draw_forces(
            ax2,
            t,
            forces,
            drawbar_angle=r.drawbar_angle,
            slope=r.slope,
            scale=1.2 / 100e3,
            sketch=self.sketch,
            fontsize=9,
            math_labels=False,
            values=False,
        )
        lines = [
            f"R_f  {r.R_f / kN:7.1f} kN   (no pull {r.R_f0 / kN:.1f})",
            f"R_r  {r.R_r / kN:7.1f} kN   (no pull {r.R_r0 / kN:.1f})",
            f"transfer off front {r.transfer / kN:6.1f} kN",
            f"front-lift margin {r.lift_margin / kN:6.1f} kN",
            f"(P_s cos a = {r.stability_pull / kN:.1f} kN)",
        ]
        self.info.set_text("\n".join(lines))


def drawbar_app(tractor=None, gear=3, drawbar_angle=DEFAULT_DRAWBAR_ANGLE, cone_index=1750e3):
    """App (secs 14.4-14.5): drawbar pull, hitch height and slope -> axle reactions.

    Sliders: drawbar pull (kN), hitch height above ground (m), slope (deg). Shows R_f and
    R_r against the pull with the current point, the shaded range beyond the largest pull
    and whether stability (front wheels lift), traction or engine power limits it, and a
    free-body sketch with the reactions and the drawbar force.

    Parameters
    ----------
    tractor : Tractor, optional -- default the homework tractor
    gear, drawbar_angle, cone_index : fixed settings passed to :func:`compute_drawbar`

    Returns
    -------
    App

    Examples
    --------
    >>> app = drawbar_app()
    >>> app.set(drawbar_pull=20.0)          # slider units: kN
    >>> app.result.status
    'ok'
    """
    _need_widgets()
    t = _tractor(tractor)
    hh = round(t.r_r - t.hitch.below, 3)
    controls = {
        "drawbar_pull": _slider("float", 20.0, 0.0, 150.0, 1.0, "drawbar pull (kN)", "kN", ".0f"),
        "hitch_height": _slider("float", hh, 0.2, 1.2, 0.01, "hitch height (m)", "m", ".2f"),
        "slope": _slider("float", 0.0, -15.0, 30.0, 0.5, "slope (deg)", "deg", ".1f"),
    }

    def to_si(r):
        return dict(
            drawbar_pull=r["drawbar_pull"] * kN,
            hitch_height=r["hitch_height"],
            slope=r["slope"] * deg,
        )

    return App(
        "drawbar",
        compute_drawbar,
        controls,
        to_si,
        _DrawbarPainter(tractor),
        (10.5, 4.0),
        tractor,
        dict(gear=gear, drawbar_angle=drawbar_angle, cone_index=cone_index),
    )


def static_drawbar(tractor=None, hitch_heights=(0.55, 0.85), slopes_deg=(0.0, 10.0), gear=3):
    """Static twin of :func:`drawbar_app`: R_f and R_r against the pull, small multiples.

    One panel per slope; one pair of curves per hitch height, each ending at its
    largest pull, marked with the limit that sets it.

    Parameters
    ----------
    tractor : Tractor, optional
    hitch_heights : sequence of float, m
    slopes_deg : sequence of float, deg -- one panel each
    gear : int

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = static_drawbar()
    >>> len(fig.axes)
    2
    """
    t = _tractor(tractor)
    fig, axes = _static_fig(ncols=len(slopes_deg))
    axes = np.atleast_1d(axes)
    for ax, sd in zip(axes, slopes_deg):
        for k, hh in enumerate(hitch_heights):
            r = compute_drawbar(0.0, hitch_height=hh, slope=sd * deg, gear=gear, tractor=t)
            ok = r.status_sweep == "ok"
            x = r.pulls[ok] / kN
            ax.plot(x, r.R_f_sweep[ok] / kN, f"C{k}-", label=f"R_f, hitch {hh:.2f} m")
            ax.plot(x, r.R_r_sweep[ok] / kN, f"C{k}--", label=f"R_r, hitch {hh:.2f} m")
            if math.isfinite(r.max_pull):
                ax.axvline(r.max_pull / kN, color=f"C{k}", lw=0.8, ls=":")
                ax.text(r.max_pull / kN, 5 + 12 * k, f" {r.limited_by}", color=f"C{k}", fontsize=8)
        ax.set_title(f"slope {sd:g} deg, gear {gear}", fontsize=10)
        ax.set_xlabel("drawbar pull (kN)")
        ax.set_ylabel("axle reaction (kN)")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    return fig
