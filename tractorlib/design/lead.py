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
down to -0.5 (:func:`~tractorlib.forces.solve_forces` with ``min_slip``), to estimate
the wind-up; those states carry status ``"ok"`` and ``windup = True``.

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
from ..forces import MIN_SLIP_LIMIT, solve_forces
from ..operating import _engine_speed
from ..results import Result, result
from ..statics import operating_point
from ..tractor import _tractor

__all__ = ["LeadStudy", "lead_study", "lead_studies"]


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
    recommended_ratio : float -- of the ratios whose tractive efficiency at the pull is
        within 0.1 % of the best, those with the least wind-up at ``light_pull`` (none,
        as a rule), and of those the one of largest lead: matched to the loaded rolling
        radii, plus what lead the light duty absorbs (a margin for tyre wear, inflation
        and turns, where the front wheels must run faster); where the light duty has no
        state at all (NaN), the pull alone decides. NaN only where no ratio has a state
        at the pull (no status is ``"ok"``)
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
    """Engine torque (14.23), speeds (14.24--14.25), powers and the circulating power.

    Vectorised over the points; returns the quantities of :data:`_KEYS` (NaN where the
    engine cannot deliver) and the mask of points where it can (``0 < T_e`` and at most
    the running range's torque, as the operating point's engine check)."""
    dt = t4.drivetrain
    G_r = dt.ratio(gear)
    G_f = G_r * dt.front_to_rear_ratio
    Te = (F_f * t4.r_f / G_f + F_r * t4.r_r / G_r) / dt.efficiency
    good = (Te > 0.0) & (Te <= dt.engine.max_running_torque * (1 + 1e-12))
    Te = np.where(good, Te, dt.engine.max_running_torque)  # no speed asked off the curve
    we = np.asarray(_engine_speed(dt.engine, Te), dtype=float)
    wr, wf = we / G_r, we / G_f
    vel = t4.r_r * wr * (1.0 - s_r)
    pc = np.maximum(0.0, -F_f * t4.r_f * wf) + np.maximum(0.0, -F_r * t4.r_r * wr)
    pd = pull * vel
    vals = dict(
        s_f=s_f,
        s_r=s_r,
        F_f=F_f,
        F_r=F_r,
        travel_speed=vel,
        drawbar_power=pd,
        tractive_efficiency=pd / (dt.efficiency * Te * we),
        circulating_power=pc,
    )
    return {k: np.where(good, np.asarray(x, dtype=float), np.nan) for k, x in vals.items()}, good


def _extended(t4, pulls, gear, kw):
    """The 14.20 states with slips allowed below 0 (one axle braking, down to
    :data:`~tractorlib.forces.MIN_SLIP_LIMIT`), vectorised over ``pulls``: the quantities
    of :data:`_KEYS` and the mask of points solved."""
    f = solve_forces(t4, pulls, **kw, min_slip=MIN_SLIP_LIMIT)
    solved = np.array(f.status, ndmin=1) == "ok"
    F_f, F_r, s_f, s_r = (np.array(x, dtype=float, ndmin=1) for x in (f.F_f, f.F_r, f.s_f, f.s_r))
    F_f, F_r, s_f, s_r = (np.where(solved, x, 0.0) for x in (F_f, F_r, s_f, s_r))
    vals, good = _drive_line(t4, gear, F_f, F_r, s_f, s_r, pulls)
    return vals, solved & good


def _states(t4, pulls, gear, kw):
    """The states at ``pulls`` (a 1-d array) of one 4WD tractor: the quantities of
    :data:`_KEYS` and a status per pull. Driving states are the operating point's
    (one vectorised call); where it says ``"braking"``, the extended 14.20 solution."""
    op = operating_point(t4, pulls, gear, **kw)
    status = np.array(op.status, dtype="<U10", ndmin=1)
    F_f, F_r, s_f, s_r = (
        np.array(x, dtype=float, ndmin=1) for x in (op.F_f, op.F_r, op.s_f, op.s_r)
    )
    out = {k: np.full(pulls.shape, np.nan) for k in _KEYS}
    ok = status == "ok"
    if ok.any():
        vals, good = _drive_line(t4, gear, F_f[ok], F_r[ok], s_f[ok], s_r[ok], pulls[ok])
        for k in _KEYS:
            out[k][ok] = vals[k]
        # an "ok" point always has 0 < T_e within the running range (the operating
        # point checks it); should one not, it is not passed off as a state
        idx = np.flatnonzero(ok)[~good]
        status[idx] = "stall"
    brk = status == "braking"
    if brk.any():
        vals, good = _extended(t4, pulls[brk], gear, kw)
        idx = np.flatnonzero(brk)
        for k in _KEYS:
            out[k][idx[good]] = vals[k][good]
        status[idx[good]] = "ok"
    return out, status


def _check(tractor, gear, slope, drawbar_angle, cone_index, cone_index_front):
    """The boundary checks shared by :func:`lead_study` and :func:`lead_studies`."""
    _tractor(tractor)
    v.integer("gear", gear, 1, len(tractor.drivetrain.gear_ratios))
    v.slope_and_drawbar_angle(
        v.real("slope", slope, "rad", scalar=True),
        v.real("drawbar_angle", drawbar_angle, "rad", scalar=True),
    )
    v.positive("cone_index", cone_index, "Pa", scalar=True)
    if cone_index_front is not None:
        v.positive("cone_index_front", cone_index_front, "Pa", scalar=True)


def _ratios(tractor, ratios):
    if ratios is None:
        return tractor.r_f / tractor.r_r * np.linspace(0.92, 1.08, 33)
    # G_f/G_r as the drive train takes it (0 < ratio <= 10)
    ratios = np.atleast_1d(np.asarray(v.in_range("ratios", ratios, 0.0, 10.0, lo_open=True), float))
    if ratios.ndim != 1 or ratios.size == 0:
        raise InputError("ratios", f"shape {ratios.shape}", "a 1-d sequence of G_f/G_r")
    if ratios.size > _MAX_RATIOS:
        raise InputError("ratios", f"{ratios.size} values", f"at most {_MAX_RATIOS} values")
    return ratios


#: at most this many ratios (or pulls) per study: one operating-point solve per ratio,
#: about 2-10 ms each here, keeps a call under a few seconds
_MAX_RATIOS = 200
_MAX_PULLS = 1000


def _grid(tractor, pulls, gear, ratios, kw):
    """``out[k]`` of shape (ratios, pulls) and the status there, one solve per ratio."""
    n, m = ratios.size, pulls.size
    out = {k: np.full((n, m), np.nan) for k in _KEYS}
    status = np.empty((n, m), dtype="<U10")
    for i, r in enumerate(ratios):
        t4 = tractor.four_wheel_drive(front_to_rear_ratio=float(r))
        res, status[i] = _states(t4, pulls, gear, kw)
        for k in _KEYS:
            out[k][i] = res[k]
    return out, status


def _study(tractor, ratios, out, status, light, drawbar_pull, light_pull):
    """The :class:`LeadStudy` of one pull from its column of the grid."""
    base = tractor.r_f / tractor.r_r
    k = ratios * tractor.r_r / tractor.r_f
    lead = 1.0 / k - 1.0
    te = np.where(status == "ok", out["tractive_efficiency"], -np.inf)
    best = rec = np.nan
    if np.isfinite(te).any():
        best = float(ratios[int(np.argmax(te))])
        near = te >= np.max(te) - 1e-3 * abs(np.max(te))
        light_w = np.nan_to_num(light, nan=np.inf)
        near &= light_w == np.min(light_w[near])
        rec = float(ratios[near][np.argmax(lead[near])])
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
    light_pull : float, N -- a light duty, ``0 <= light_pull <= drawbar_pull`` (default
        0: driving with no load), where a lead that the working pull absorbs would make
        the axles fight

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
    _check(tractor, gear, slope, drawbar_angle, cone_index, cone_index_front)
    drawbar_pull = v.nonnegative("drawbar_pull", drawbar_pull, "N", scalar=True)
    light_pull = v.nonnegative("light_pull", light_pull, "N", scalar=True)
    return lead_studies(
        tractor,
        [drawbar_pull],
        gear,
        ratios,
        slope,
        drawbar_angle,
        cone_index,
        cone_index_front,
        light_pull,
    )[0]


def lead_studies(
    tractor,
    drawbar_pulls,
    gear,
    ratios=None,
    slope=0.0,
    drawbar_angle=0.0,
    cone_index=1750e3,
    cone_index_front=None,
    light_pull=0.0,
):
    """:func:`lead_study` at each of several pulls, one vectorised solve per ratio.

    Each study equals :func:`lead_study` at its pull (every point is solved on its own);
    asking for the pulls together costs about as much as one of them.

    Parameters
    ----------
    tractor, gear, ratios, slope, drawbar_angle, cone_index, cone_index_front, light_pull
        As in :func:`lead_study`.
    drawbar_pulls : sequence of float, N -- the working pulls (1 to 1000 of them, each
        at least ``light_pull``)

    Returns
    -------
    tuple of LeadStudy -- one per pull, in order

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> t = load_tractor()
    >>> a, b = lead_studies(t, [0.0, 30e3], 7, ratios=[0.74, 0.76, 0.78], drawbar_angle=0.26)
    >>> a.windup.tolist(), b.windup.tolist()
    ([True, False, True], [False, False, False])
    """
    _check(tractor, gear, slope, drawbar_angle, cone_index, cone_index_front)
    pulls = np.atleast_1d(np.asarray(v.nonnegative("drawbar_pulls", drawbar_pulls, "N"), float))
    if pulls.ndim != 1 or not 1 <= pulls.size <= _MAX_PULLS:
        raise InputError(
            "drawbar_pulls", f"shape {pulls.shape}", f"a 1-d sequence of 1 to {_MAX_PULLS} pulls"
        )
    light_pull = v.in_range("light_pull", light_pull, 0.0, float(pulls.min()), "N", scalar=True)
    ratios = _ratios(tractor, ratios)
    kw = dict(
        slope=slope,
        drawbar_angle=drawbar_angle,
        cone_index=cone_index,
        cone_index_front=cone_index_front,
    )
    out, status = _grid(tractor, np.append(pulls, light_pull), gear, ratios, kw)
    light = out["circulating_power"][:, -1]
    return tuple(
        _study(
            tractor,
            ratios,
            {k: a[:, j] for k, a in out.items()},
            status[:, j],
            light,
            p,
            light_pull,
        )
        for j, p in enumerate(pulls)
    )
