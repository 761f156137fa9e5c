"""App of the design layer (docs/DECISIONS.md#design-layer): the 4WD lead G_f/G_r -> slips and wind-up power.

The pure logic of the app: :func:`compute_lead` and its :class:`LeadResult`. No matplotlib,
no ipywidgets: the view (painter, :func:`~tractorlib.widgets.lead.lead_app`, its static twin
:func:`~tractorlib.widgets.lead.static_lead`) is :mod:`tractorlib.widgets.lead`.

Examples
--------
>>> from tractorlib.widgets.compute.lead import compute_lead
>>> r = compute_lead(0.0, 30e3)
>>> r.status, round(r.s_f, 4) == round(r.s_r, 4)
('ok', True)
"""

from __future__ import annotations

import functools
import math

import numpy as np

from ... import _validate as v
from ... import design as _design
from ...results import result
from ._common import (
    DEFAULT_DRAWBAR_ANGLE,
    AppResult,
    _checked_gear_pull,
    kN,
)

__all__ = ["LeadResult", "compute_lead"]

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
    t, gear, pull, _, alpha, ci = _checked_gear_pull(
        tractor, gear, drawbar_pull, 0.0, drawbar_angle, cone_index
    )
    lead = v.in_range("lead", lead, -LEAD_LIMIT, LEAD_LIMIT, scalar=True)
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
    tractor, gear, drawbar angle and soil (:func:`~tractorlib.design.lead_studies`,
    about 0.1-0.3 s) and then looked up; other values are solved when asked.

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
        context = f"pull {pull / kN:.0f} kN in gear {gear} (fixed here): pull less"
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
