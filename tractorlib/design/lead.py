"""The 4WD lead study: the front-to-rear ratio G_f/G_r, slips and wind-up power.

With both axles geared to the engine (problem 14.7), the ratio of the front wheels'
theoretical speed to the rear's is fixed by the gearing and the rolling radii,

``v_tf / v_tr = (r_f / G_f) / (r_r / G_r) = 1 / k``, ``k = (G_f/G_r)(r_r/r_f)``,

and the travel speed is common, so ``1 - s_f = k (1 - s_r)`` (the speed relation of the
14.20 solution). ``lead = 1/k - 1`` is how much faster the front wheels would run on their
own; ``G_f/G_r = r_f/r_r`` is no lead and gives equal slips. With lead the front slips
more; with too much the rear wheels turn slower than the ground: their slip and then
their gross traction turn negative, they brake, and the drive line carries power from
the rear axle back to the front one. That **circulating (wind-up) power** is

``P_c = sum over axles of max(0, -F_i r_i w_i)``, ``w_i = v / (r_i (1 - s_i))``,

the power an axle whose gross traction F_i opposes travel feeds back into the drive
line (its wheel torque ``F_i r_i`` times its speed ``w_i``, the torques of eq. 14.23); it
is zero where both axles drive and positive where they fight.

The library's statics keep every slip >= 0 (a braking axle is outside its driving model
and reported as ``"braking"``). Here, at those points only, the same equations of 14.20
(the tyre relations mirror for negative slip) are solved again with the slip allowed
down to -0.5, to estimate the wind-up; those states carry status ``"ok"`` and
``windup = True``.

Examples
--------
>>> import numpy as np
>>> from tractorlib import load_tractor
>>> t = load_tractor()
>>> s = lead_study(t, 30e3, 7, drawbar_angle=np.radians(15))
>>> round(s.no_lead_ratio, 4), round(s.recommended_ratio, 4)
(0.759, 0.7514)
"""

from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..errors import InputError
from ..forces import _system
from ..operating import _engine_speed
from ..results import Result, result
from ..statics import operating_point

__all__ = ["LeadStudy", "lead_study"]


@result
class LeadStudy(Result):
    """Slips, efficiency and wind-up over G_f/G_r (from :func:`lead_study`).

    Attributes
    ----------
    ratios : ndarray -- G_f/G_r
    lead : ndarray -- front theoretical speed over the rear's, less 1
    s_f, s_r : ndarray -- slips
    F_f, F_r : ndarray, N -- gross traction of each axle
    travel_speed, drawbar_power : ndarray -- m/s, W
    tractive_efficiency : ndarray
    circulating_power : ndarray, W -- wind-up power at the duty's pull
    circulating_power_light : ndarray, W -- the same at ``light_pull`` (road or headland)
    windup : ndarray of bool -- an axle's gross traction opposes travel
    status : ndarray of str
    drawbar_pull, light_pull : float, N
    no_lead_ratio : float -- r_f / r_r: equal theoretical speeds, equal slips
    best_ratio : float -- the ratio of highest tractive efficiency at the pull
    recommended_ratio : float -- the largest lead (front not slower, lead >= 0) with no
        wind-up at ``light_pull`` whose tractive efficiency at the pull is within 0.1 % of
        the best: matched to the loaded rolling radii, plus what lead the light duty
        absorbs (a margin for tyre wear, inflation and turns, where the front wheels must
        run faster)
    """

    _summary = ("no_lead_ratio", "best_ratio", "recommended_ratio")

    ratios: np.ndarray
    lead: np.ndarray
    s_f: np.ndarray
    s_r: np.ndarray
    F_f: np.ndarray
    F_r: np.ndarray
    travel_speed: np.ndarray
    drawbar_power: np.ndarray
    tractive_efficiency: np.ndarray
    circulating_power: np.ndarray
    circulating_power_light: np.ndarray
    windup: np.ndarray
    status: np.ndarray
    drawbar_pull: float
    light_pull: float
    no_lead_ratio: float
    best_ratio: float
    recommended_ratio: float


_KEYS = (
    "s_f",
    "s_r",
    "F_f",
    "F_r",
    "travel_speed",
    "drawbar_power",
    "tractive_efficiency",
    "circulating_power",
)


def _drive_line(t4, gear, F_f, F_r, s_f, s_r, pull):
    """Engine torque (14.23), speeds (14.24--14.25), powers and the circulating power."""
    dt = t4.drivetrain
    G_r = dt.ratio(gear)
    G_f = G_r * dt.front_to_rear_ratio
    Te = (F_f * t4.r_f / G_f + F_r * t4.r_r / G_r) / dt.efficiency
    if not 0.0 < Te <= dt.engine.max_running_torque * (1 + 1e-12):  # as _engine_status
        return None
    we = float(_engine_speed(dt.engine, Te))
    wr, wf = we / G_r, we / G_f
    vel = t4.r_r * wr * (1.0 - s_r)
    pc = max(0.0, -F_f * t4.r_f * wf) + max(0.0, -F_r * t4.r_r * wr)
    pd = pull * vel
    return dict(
        s_f=s_f,
        s_r=s_r,
        F_f=F_f,
        F_r=F_r,
        travel_speed=vel,
        drawbar_power=pd,
        tractive_efficiency=pd / (dt.efficiency * Te * we),
        circulating_power=pc,
    )


def _extended(t4, pull, gear, kw):
    """The 14.20 state with slips allowed below 0 (one axle braking), or None."""
    sysm = _system(
        t4,
        np.array([pull]),
        kw["slope"],
        kw["drawbar_angle"],
        kw["cone_index"],
        kw["cone_index_front"],
        None,
        None,
    )
    sysm.s_lo = max(-0.5, 1.0 - 1.5 / sysm.k)  # both slips >= -0.5
    R0 = np.array([(sysm.M0[0] - 0.05 * sysm.N[0] * sysm.rr) / sysm.L])
    R_f, s_r, e = sysm.newton(R0, np.array([max(sysm.s_lo, -0.02)]), iters=60)
    W = sysm.W
    if not (
        abs(e["g"][0]) <= 1e-9 * W * sysm.L
        and abs(e["h"][0]) <= 1e-9 * W
        and R_f[0] > 0
        and e["R_r"][0] > 0
    ):
        return None
    return _drive_line(
        t4, gear, float(e["F_f"][0]), float(e["F_r"][0]), float(e["s_f"][0]), float(s_r[0]), pull
    )


def _point(t4, pull, gear, kw):
    op = operating_point(t4, pull, gear, **kw)
    if op.status == "ok":
        return _drive_line(t4, gear, op.F_f, op.F_r, op.s_f, op.s_r, pull), "ok"
    if op.status == "braking":
        out = _extended(t4, pull, gear, kw)
        return out, ("ok" if out is not None else "braking")
    return None, str(op.status)


def lead_study(
    tractor,
    drawbar_pull,
    gear,
    ratios=None,
    slope=0.0,
    drawbar_angle=0.0,
    cone_index=1750e3,
    cone_index_front=None,
    light_pull=0.0,
):
    """Front and rear slips, tractive efficiency and wind-up power over G_f/G_r.

    Parameters
    ----------
    tractor : Tractor -- 2WD or 4WD; made 4WD with each ratio
    drawbar_pull : float, N -- the working pull
    gear : int
    ratios : array, optional -- G_f/G_r; default ``r_f/r_r`` x (0.92 ... 1.08), 33 values
    slope, drawbar_angle, cone_index, cone_index_front
        As in :func:`~tractorlib.statics.operating_point` (scalars).
    light_pull : float, N -- a light duty (default 0: driving with no load) where a lead
        that the working pull absorbs would make the axles fight

    Returns
    -------
    LeadStudy

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> t = load_tractor()
    >>> s = lead_study(t, 30e3, 7, ratios=[t.r_f / t.r_r, 0.80], drawbar_angle=0.26)
    >>> bool(abs(s.s_f[0] - s.s_r[0]) < 1e-9), bool(s.circulating_power_light[1] > 0)
    (True, True)
    """
    v.nonnegative("drawbar_pull", drawbar_pull, "N")
    v.nonnegative("light_pull", light_pull, "N")
    base = tractor.r_f / tractor.r_r
    if ratios is None:
        ratios = base * np.linspace(0.92, 1.08, 33)
    ratios = np.atleast_1d(np.asarray(v.positive("ratios", ratios), dtype=float))
    if ratios.ndim != 1:
        raise InputError("ratios", f"shape {ratios.shape}", "a 1-d sequence of G_f/G_r")
    kw = dict(
        slope=slope,
        drawbar_angle=drawbar_angle,
        cone_index=cone_index,
        cone_index_front=cone_index_front,
    )
    n = ratios.size
    out = {k: np.full(n, np.nan) for k in _KEYS}
    light = np.full(n, np.nan)
    status = np.empty(n, dtype="<U10")
    for i, r in enumerate(ratios):
        t4 = tractor.four_wheel_drive(front_to_rear_ratio=float(r))
        res, status[i] = _point(t4, float(drawbar_pull), gear, kw)
        if res is not None:
            for k in _KEYS:
                out[k][i] = res[k]
        lres, _ = _point(t4, float(light_pull), gear, kw)
        light[i] = lres["circulating_power"] if lres is not None else np.nan
    k = ratios * tractor.r_r / tractor.r_f
    lead = 1.0 / k - 1.0
    te = np.where(status == "ok", out["tractive_efficiency"], -np.inf)
    best = float(ratios[int(np.argmax(te))]) if np.isfinite(te).any() else np.nan
    allowed = (lead >= -1e-12) & (np.nan_to_num(light, nan=np.inf) <= 0.0)
    allowed &= te >= np.max(te) - 1e-3 * abs(np.max(te))
    rec = float(ratios[allowed][np.argmax(lead[allowed])]) if allowed.any() else np.nan
    windup = np.nan_to_num(out["circulating_power"]) > 0
    return LeadStudy(
        ratios,
        lead,
        out["s_f"],
        out["s_r"],
        out["F_f"],
        out["F_r"],
        out["travel_speed"],
        out["drawbar_power"],
        out["tractive_efficiency"],
        out["circulating_power"],
        light,
        windup,
        status,
        float(drawbar_pull),
        float(light_pull),
        base,
        best,
        rec,
    )
