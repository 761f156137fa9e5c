"""App of the design layer (issue 14): the 4WD lead G_f/G_r -> slips and wind-up power.

:func:`compute_lead` (the pure logic, a :class:`LeadResult`), the painter, the app
:func:`lead_app` and its static twin :func:`static_lead`.

Examples
--------
>>> from tractorlib.widgets.lead import compute_lead
>>> r = compute_lead(0.0, 30e3)
>>> r.status, round(r.s_f, 4) == round(r.s_r, 4)
('ok', True)
"""

from __future__ import annotations

import functools

import numpy as np

from .. import design as _design
from ..errors import InputError
from ..results import result
from ._base import (
    DEFAULT_DRAWBAR_ANGLE,
    App,
    AppError,
    AppResult,
    Painter,
    _need_widgets,
    _slider,
    _static_fig,
    _tractor,
    kN,
)

__all__ = ["LeadResult", "compute_lead", "lead_app", "static_lead"]

#: the sweep's leads (front theoretical speed over the rear's, less 1)
_LEADS = np.linspace(-0.08, 0.08, 17)


@result
class LeadResult(AppResult):
    """One G_f/G_r under a pull, from :func:`compute_lead`.

    Attributes
    ----------
    lead : float -- front theoretical speed over the rear's, less 1
    ratio : float -- G_f/G_r giving that lead
    drawbar_pull : float, N
    s_f, s_r : float -- slips
    tractive_efficiency : float
    circulating_power, circulating_power_light : float, W -- wind-up at the pull, at no pull
    status : str -- ``"ok"``, ``"windup"`` (an axle brakes: power circulates) or a
        statics word
    context : str
    leads, s_f_sweep, s_r_sweep, te_sweep, pc_sweep, pc_light_sweep : ndarray or None
    recommended_lead : float or None
    """

    lead: float
    ratio: float
    drawbar_pull: float
    s_f: float
    s_r: float
    tractive_efficiency: float
    circulating_power: float
    circulating_power_light: float
    status: str
    context: str
    leads: np.ndarray | None = None
    s_f_sweep: np.ndarray | None = None
    s_r_sweep: np.ndarray | None = None
    te_sweep: np.ndarray | None = None
    pc_sweep: np.ndarray | None = None
    pc_light_sweep: np.ndarray | None = None
    recommended_lead: float | None = None

    _summary = ("status", "lead", "s_f", "s_r", "circulating_power")
    _units = {"drawbar_pull": "N", "circulating_power": "W", "circulating_power_light": "W"}


def _ratio(t, lead):
    return t.r_f / t.r_r / (1.0 + lead)


@functools.lru_cache(maxsize=32)
def _sweep(t, pull, gear, drawbar_angle, cone_index):
    s = _design.lead_study(
        t,
        pull,
        gear,
        [_ratio(t, x) for x in _LEADS],
        drawbar_angle=drawbar_angle,
        cone_index=cone_index,
    )
    out = dict(
        leads=_LEADS,
        s_f_sweep=s.s_f,
        s_r_sweep=s.s_r,
        te_sweep=s.tractive_efficiency,
        pc_sweep=s.circulating_power,
        pc_light_sweep=s.circulating_power_light,
    )
    for a in out.values():
        a.setflags(write=False)
    k = (
        int(np.flatnonzero(s.ratios == s.recommended_ratio)[0])
        if np.isfinite(s.recommended_ratio)
        else None
    )
    return out, (float(_LEADS[k]) if k is not None else None)


def compute_lead(
    lead=0.0,
    drawbar_pull=30e3,
    gear=7,
    drawbar_angle=DEFAULT_DRAWBAR_ANGLE,
    cone_index=1750e3,
    tractor=None,
    sweep=True,
):
    """Slips, efficiency and wind-up of the 4WD tractor with a front lead.

    Parameters
    ----------
    lead : float -- front theoretical speed over the rear's, less 1 (-0.2 ... 0.2)
    drawbar_pull : float, N
    gear : int
    drawbar_angle : float, rad
    cone_index : float, Pa
    tractor : Tractor, optional
    sweep : bool -- also the curves over leads -8 ... +8 %

    Returns
    -------
    LeadResult or AppError

    Examples
    --------
    >>> compute_lead(0.06, 0.0).status
    'windup'
    """
    t = _tractor(tractor)
    try:
        if not -0.2 <= lead <= 0.2:
            raise InputError("lead", lead, "-0.2 <= lead <= 0.2")
        s = _design.lead_study(
            t,
            float(drawbar_pull),
            int(gear),
            [_ratio(t, lead)],
            drawbar_angle=drawbar_angle,
            cone_index=cone_index,
        )
    except InputError as exc:
        return AppError("error", str(exc))
    status = str(s.status[0])
    pc = float(s.circulating_power[0])
    context = ""
    if status == "ok" and pc > 0:
        status = "windup"
        context = (
            f"an axle brakes and {pc / 1e3:.1f} kW circulates through the drive line "
            "(wind-up): reduce the lead or add pull"
        )
    elif status != "ok":
        context = f"pull {drawbar_pull / kN:.0f} kN in gear {gear}"
    swept, rec = (
        _sweep(t, float(drawbar_pull), int(gear), float(drawbar_angle), float(cone_index))
        if sweep
        else ({}, None)
    )
    return LeadResult(
        float(lead),
        float(s.ratios[0]),
        float(drawbar_pull),
        float(s.s_f[0]),
        float(s.s_r[0]),
        float(s.tractive_efficiency[0]),
        pc,
        float(s.circulating_power_light[0]),
        status,
        context,
        **swept,
        recommended_lead=rec,
    )


class _LeadPainter(Painter):
    def dynamic_artists(self):
        return [self.sf, self.sr, self.pf, self.pr, self.pc, self.pl, self.ppc, self.title]

    def setup(self, fig):
        self.ax, self.ax2 = fig.subplots(1, 2)
        ax, ax2 = self.ax, self.ax2
        (self.sf,) = ax.plot([], [], "C1-", label="front slip (%)")
        (self.sr,) = ax.plot([], [], "C0-", label="rear slip (%)")
        (self.pf,) = ax.plot([], [], "C1o")
        (self.pr,) = ax.plot([], [], "C0o")
        ax.axvline(0, color="k", lw=0.8, ls=":")
        ax.set_xlim(-8, 8)
        ax.set_ylim(-10, 20)
        ax.set_xlabel("front lead (%)")
        ax.legend(loc="upper left", fontsize=8)
        ax.grid(alpha=0.3)
        (self.pc,) = ax2.plot([], [], "C3-", label="wind-up at the pull (kW)")
        (self.pl,) = ax2.plot([], [], "C3--", label="wind-up with no pull (kW)")
        (self.ppc,) = ax2.plot([], [], "C3o")
        ax2.set_xlim(-8, 8)
        ax2.set_ylim(0, 40)
        ax2.set_xlabel("front lead (%)")
        ax2.legend(loc="upper center", fontsize=8)
        ax2.grid(alpha=0.3)
        self.title = ax.set_title("", fontsize=10)

    def draw(self, r):
        if isinstance(r, AppError) or r.leads is None:
            self.info.set_text("")
            return
        x = r.leads * 100
        self.sf.set_data(x, r.s_f_sweep * 100)
        self.sr.set_data(x, r.s_r_sweep * 100)
        self.pc.set_data(x, r.pc_sweep / 1e3)
        self.pl.set_data(x, r.pc_light_sweep / 1e3)
        self.pf.set_data([r.lead * 100], [r.s_f * 100])
        self.pr.set_data([r.lead * 100], [r.s_r * 100])
        self.ppc.set_data([r.lead * 100], [r.circulating_power / 1e3])
        self.title.set_text(f"G_f/G_r = {r.ratio:.4f}, pull {r.drawbar_pull / kN:.0f} kN")
        rec = (
            ""
            if r.recommended_lead is None
            else f"  (study suggests {r.recommended_lead * 100:+.0f} %)"
        )
        self.info.set_text(
            f"lead {r.lead * 100:+.1f} %{rec}\nslips front {r.s_f * 100:.2f} %, rear "
            f"{r.s_r * 100:.2f} %  TE {r.tractive_efficiency:.3f}\n"
            f"wind-up {r.circulating_power / 1e3:.2f} kW (no pull: "
            f"{r.circulating_power_light / 1e3:.2f} kW)"
        )


def lead_app(tractor=None, gear=7, drawbar_angle=DEFAULT_DRAWBAR_ANGLE, cone_index=1750e3):
    """App: the 4WD front lead and the pull -> slips, efficiency and wind-up power.

    Returns
    -------
    App

    Examples
    --------
    >>> app = lead_app()
    >>> app.set(lead=8.0, drawbar_pull=0.0)
    >>> app.result.status
    'windup'
    """
    _need_widgets()
    controls = {
        "lead": _slider("float", 0.0, -8.0, 8.0, 0.5, "front lead (%)", "%", ".1f"),
        "drawbar_pull": _slider("float", 30.0, 0.0, 80.0, 1.0, "drawbar pull (kN)", "kN", ".0f"),
    }

    def to_si(r):
        return dict(lead=r["lead"] / 100, drawbar_pull=r["drawbar_pull"] * kN)

    return App(
        "lead",
        compute_lead,
        controls,
        to_si,
        _LeadPainter(tractor),
        (10.5, 3.8),
        tractor,
        dict(gear=gear, drawbar_angle=drawbar_angle, cone_index=cone_index),
    )


def static_lead(tractor=None, pulls=(0.0, 15e3, 30e3), gear=7, drawbar_angle=DEFAULT_DRAWBAR_ANGLE):
    """Static twin of :func:`lead_app`: slips and wind-up power against the lead, one
    curve per pull.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> len(static_lead(pulls=(30e3,)).axes[1].lines)
    1
    """
    t = _tractor(tractor)
    fig, (ax, ax2) = _static_fig()
    for k, p in enumerate(pulls):
        r = compute_lead(0.0, p, gear, drawbar_angle, tractor=t)
        x = r.leads * 100
        ax.plot(x, (r.s_f_sweep - r.s_r_sweep) * 100, f"C{k}-", label=f"{p / kN:.0f} kN")
        ax2.plot(x, r.pc_sweep / 1e3, f"C{k}-", label=f"{p / kN:.0f} kN")
    ax.set_xlabel("front lead (%)")
    ax.set_ylabel("front slip - rear slip (%)")
    ax2.set_xlabel("front lead (%)")
    ax2.set_ylabel("wind-up power (kW)")
    for a in (ax, ax2):
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    ax2.set_title("the lighter the pull, the less lead before the axles fight", fontsize=9)
    return fig
