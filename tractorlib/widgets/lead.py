"""App of the design layer (issue 14): the 4WD lead G_f/G_r -> slips and wind-up power.

Painter, :func:`lead_app` and :func:`static_lead`; the compute they call (re-exported here) is
:mod:`tractorlib.widgets.compute.lead`.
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
    PULL_RANGE,
    AppError,
    kN,
)
from .compute.lead import (
    _LEAD_STEPS,
    _PULL_MAX_KN,
    LeadResult,
    _checked,
    compute_lead,
)

__all__ = ["LeadResult", "compute_lead", "lead_app", "static_lead"]


class _LeadPainter(Painter):
    def dynamic_artists(self):
        return [self.sf, self.sr, self.pf, self.pr, self.pc, self.pl, self.ppc]

    def setup(self, fig):
        self.ax, self.ax2 = fig.subplots(1, 2)
        ax, ax2 = self.ax, self.ax2
        (self.sf,) = ax.plot([], [], "C1-", label="front slip")
        (self.sr,) = ax.plot([], [], "C0-", label="rear slip")
        (self.pf,) = ax.plot([], [], "C1o")
        (self.pr,) = ax.plot([], [], "C0o")
        ax.axvline(0, color="k", lw=0.8, ls=":")
        top = _LEAD_STEPS / 2  # %
        ax.set_xlim(-top, top)
        ax.set_ylim(-10, 20)
        ax.set_xlabel("front lead (%)")
        ax.set_ylabel("slip (%)")
        ax.legend(loc="lower left", fontsize=8)
        ax.grid(alpha=0.3)
        (self.pc,) = ax2.plot([], [], "C3-", label="at the pull")
        (self.pl,) = ax2.plot([], [], "C3--", label="with no pull")
        (self.ppc,) = ax2.plot([], [], "C3o")
        ax2.set_xlim(-top, top)
        ax2.set_ylim(0, 40)
        ax2.set_xlabel("front lead (%)")
        ax2.set_ylabel("wind-up power (kW)")
        ax2.legend(loc="center", fontsize=8)
        ax2.grid(alpha=0.3)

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
        rec = (
            ""
            if r.recommended_lead is None
            else f"  (study suggests {r.recommended_lead * 100:+.1f} %)"
        )
        self.info.set_text(
            f"lead {r.lead * 100:+.1f} %: G_f/G_r = {r.ratio:.4f}, pull "
            f"{r.drawbar_pull / kN:.0f} kN{rec}\nslips front {r.s_f * 100:.2f} %, rear "
            f"{r.s_r * 100:.2f} %  TE {r.tractive_efficiency:.3f}\n"
            f"wind-up {r.circulating_power / 1e3:.2f} kW (no pull: "
            f"{r.circulating_power_light / 1e3:.2f} kW)"
        )


def lead_app(tractor=None, gear=7, drawbar_angle=DEFAULT_DRAWBAR_ANGLE, cone_index=1750e3):
    """App: the 4WD front lead and the pull -> slips, efficiency and wind-up power.

    Sliders: front lead (-8 ... +8 %, 0.5 % steps) and drawbar pull (0 ... 80 kN). The
    first update solves every slider setting at once (:func:`compute_lead`); moving a
    slider then looks its state up.

    Parameters
    ----------
    tractor : Tractor, optional -- default the homework tractor (made 4WD)
    gear, drawbar_angle, cone_index : fixed settings passed to :func:`compute_lead`
        (checked here, with the ranges given there)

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
    _, _, _, gear, drawbar_angle, cone_index = _checked(
        tractor, 0.0, 0.0, gear, drawbar_angle, cone_index
    )
    top = _LEAD_STEPS / 2  # %
    controls = {
        "lead": _slider("float", 0.0, -top, top, 0.5, "front lead (%)", "%", ".1f"),
        "drawbar_pull": _slider(
            "float", 30.0, 0.0, float(_PULL_MAX_KN), 1.0, "drawbar pull (kN)", "kN", ".0f"
        ),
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

    Parameters
    ----------
    tractor : Tractor, optional
    pulls : sequence of float, N -- 1 to 6 pulls, each 0 ... 1e7 N
    gear : int
    drawbar_angle : float, rad

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> len(static_lead(pulls=(30e3,)).axes[1].lines)
    1
    """
    t, _, _, gear, drawbar_angle, _ = _checked(tractor, 0.0, 0.0, gear, drawbar_angle, 1750e3)
    a = np.asarray(v.in_range("pulls", pulls, *PULL_RANGE, "N"), dtype=float)
    if a.ndim != 1 or not 1 <= a.size <= 6:
        raise InputError("pulls", pulls, "a sequence of 1 to 6 pulls in N")
    pulls = a
    fig, (ax, ax2) = _static_fig()
    for k, p in enumerate(pulls.tolist()):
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
