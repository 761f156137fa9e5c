"""App of the design layer (docs/DECISIONS.md#design-layer): the 4WD lead G_f/G_r -> slips and wind-up power.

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
import math

import numpy as np

from .. import _validate as v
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
from .operating_point import PULL_RANGE, _checked_settings

__all__ = ["LeadResult", "compute_lead", "lead_app", "static_lead"]

#: the lead slider: -8 ... +8 % in 0.5 % steps (fractions; ``k / 200`` exactly, as the
#: slider's ``percent / 100``); the sweep's curves are drawn over the same leads
_LEAD_STEPS = 16
_LEADS = np.arange(-_LEAD_STEPS, _LEAD_STEPS + 1) / 200
#: the pull slider: 0 ... 80 kN in 1 kN steps, N
_PULL_MAX_KN = 80
_PULLS = np.arange(_PULL_MAX_KN + 1) * 1e3
#: the largest magnitude of the lead that :func:`compute_lead` takes
LEAD_LIMIT = 0.2
_LEADS.setflags(write=False)


@result
class LeadResult(AppResult):
    """One G_f/G_r under a pull, from :func:`compute_lead`.

    Attributes
    ----------
    lead : float -- front theoretical speed over the rear's, less 1
    ratio : float -- G_f/G_r giving that lead
    drawbar_pull : float, N
    s_f, s_r : float -- slips (NaN unless the status is ``"ok"`` or ``"windup"``)
    tractive_efficiency : float
    circulating_power, circulating_power_light : float, W -- wind-up at the pull, at no pull
    status : str -- ``"ok"``, ``"windup"`` (an axle brakes: power circulates, the message
        of :data:`tractorlib.results.STATUS`) or a statics word
    context : str
    leads, s_f_sweep, s_r_sweep, te_sweep, pc_sweep, pc_light_sweep : ndarray or None --
        the same over the slider's leads (-8 ... +8 % in 0.5 % steps), NaN where that
        lead has no state
    recommended_lead : float or None -- the study's recommended ratio
        (:class:`~tractorlib.design.LeadStudy`) over those leads, as a lead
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


def _pack(t, s):
    """The sweep's arrays (read-only) and the recommended lead of one LeadStudy."""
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
    rec = s.recommended_ratio
    k = np.flatnonzero(s.ratios == rec) if math.isfinite(rec) else ()
    return s, out, (float(_LEADS[k[0]]) if len(k) else None)


def _studies(t, pulls, gear, drawbar_angle, cone_index):
    ss = _design.lead_studies(
        t,
        pulls,
        gear,
        [_ratio(t, x) for x in _LEADS],
        drawbar_angle=drawbar_angle,
        cone_index=cone_index,
    )
    return [_pack(t, s) for s in ss]


@functools.lru_cache(maxsize=8)
def _table(t, gear, drawbar_angle, cone_index):
    """Every setting the two sliders can produce, solved at once (one vectorised solve
    per lead): pull (N) -> (study, sweep, recommended lead).

    Dragging a slider is then a look-up; each study equals
    :func:`~tractorlib.design.lead_study` at its pull (points are solved on their own)."""
    return dict(zip(_PULLS.tolist(), _studies(t, _PULLS, gear, drawbar_angle, cone_index)))


@functools.lru_cache(maxsize=32)
def _off_grid(t, pull, gear, drawbar_angle, cone_index):
    """The same for a pull that is not on the slider's grid."""
    return _studies(t, [pull], gear, drawbar_angle, cone_index)[0]


def _study(t, pull, gear, drawbar_angle, cone_index):
    if pull in _PULLS_SET:
        return _table(t, gear, drawbar_angle, cone_index)[pull]
    return _off_grid(t, pull, gear, drawbar_angle, cone_index)


_PULLS_SET = frozenset(_PULLS.tolist())


def _checked(tractor, lead, drawbar_pull, gear, drawbar_angle, cone_index):
    """The inputs of :func:`compute_lead`, checked with their public names."""
    t = _tractor(tractor)
    lead = v.in_range("lead", lead, -LEAD_LIMIT, LEAD_LIMIT, scalar=True)
    pull = v.in_range("drawbar_pull", drawbar_pull, *PULL_RANGE, "N", scalar=True)
    gear = v.integer("gear", gear, 1, len(t.drivetrain.gear_ratios))
    _, alpha, ci = _checked_settings(0.0, drawbar_angle, cone_index)
    return t, lead, pull, gear, alpha, ci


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

    The state at the lead is :func:`~tractorlib.design.lead_study`'s at
    ``G_f/G_r = (r_f/r_r) / (1 + lead)``. For the slider's settings (leads -8 ... +8 %
    in 0.5 % steps, pulls 0 ... 80 kN in 1 kN steps) every state is solved once per
    tractor, gear, drawbar angle and soil (:func:`~tractorlib.design.lead_studies`)
    and then looked up; other values are solved when asked.

    Parameters
    ----------
    lead : float -- front theoretical speed over the rear's, less 1 (-0.2 ... 0.2)
    drawbar_pull : float, N -- 0 ... 1e7
    gear : int -- 1 ... number of gears
    drawbar_angle : float, rad -- within +-60 deg
    cone_index : float, Pa -- 1 kPa ... 100 MPa
    tractor : Tractor, optional -- 2WD or 4WD (made 4WD with the ratio); default the
        homework tractor
    sweep : bool -- also the curves over the slider's leads

    Notes
    -----
    Every argument is a single value; anything else raises
    :class:`~tractorlib.errors.InputError` naming the argument.

    Returns
    -------
    LeadResult

    Examples
    --------
    >>> r = compute_lead(0.06, 0.0)
    >>> r.status, r.message.startswith("a 4WD point where one axle brakes")
    ('windup', True)
    """
    t, lead, pull, gear, alpha, ci = _checked(
        tractor, lead, drawbar_pull, gear, drawbar_angle, cone_index
    )
    sweep = v.flag("sweep", sweep)
    k = round(lead * 200)
    on_grid = abs(k) <= _LEAD_STEPS and _LEADS[k + _LEAD_STEPS] == lead
    swept, rec = {}, None
    if on_grid and (sweep or pull in _PULLS_SET):  # the state is in the sweep's study
        s, swept, rec = _study(t, pull, gear, alpha, ci)
        i = k + _LEAD_STEPS
    else:  # the state at this lead on its own
        s = _design.lead_study(t, pull, gear, [_ratio(t, lead)], drawbar_angle=alpha, cone_index=ci)
        i = 0
        if sweep:
            _, swept, rec = _study(t, pull, gear, alpha, ci)
    status = str(s.status[i])
    pc = float(s.circulating_power[i])
    context = ""
    if status == "ok" and pc > 0:
        status = "windup"
        context = f"{pc / 1e3:.1f} kW at lead {lead * 100:+.1f} %: less lead or more pull"
    elif status != "ok":
        context = f"pull {pull / kN:.0f} kN in gear {gear}"
    if not sweep:
        swept, rec = {}, None
    return LeadResult(
        lead,
        float(s.ratios[i]),
        pull,
        float(s.s_f[i]),
        float(s.s_r[i]),
        float(s.tractive_efficiency[i]),
        pc,
        float(s.circulating_power_light[i]),
        status,
        context,
        **swept,
        recommended_lead=rec,
    )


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
