"""The steady operating point and the drawbar-pull limits (section 14.5, eqs 14.21--14.25).

The force solution of :mod:`tractorlib.forces` plus the drive line:

* :func:`operating_point` -- engine torque needed (14.23), engine speed on the
  full-throttle curve, axle and travel speeds (14.24--14.25), powers and efficiencies;
* :func:`max_drawbar_pull` -- the stability, traction and power limits of the pull and
  which one governs.

Both are re-exported by :mod:`tractorlib.statics`, which describes the statuses.

Examples
--------
>>> from tractorlib import load_tractor
>>> op = operating_point(load_tractor(), 30e3, 7, drawbar_angle=np.radians(15))
>>> op
OperatingPoint(status='ok', R_f=3.418e+04 N, s_r=0.07372, travel_speed=1.977 m/s, engine_power=8.807e+04 W)
"""

from __future__ import annotations

import math

import numpy as np

from . import _validate as v
from .forces import ForceSolution, _front_ratio, _solve, _system
from .reactions import _status, _tractor
from .results import Result, message, result, scalar_or_array

__all__ = ["OperatingPoint", "operating_point", "DrawbarPullLimits", "max_drawbar_pull"]


# ------------------------------------------------------------------------ operating point
@result
class OperatingPoint(ForceSolution):
    """A steady operating point: :class:`ForceSolution` plus the drive line (14.23--14.25).

    It has every attribute of :class:`~tractorlib.forces.ForceSolution` and these.

    Attributes
    ----------
    gear : int
        The gear used.
    G_r, G_f : float
        Overall engine-to-axle ratios (``G_f`` None for a towed front axle)
    engine_torque : float or ndarray
        Torque needed, eq. 14.23, N m (kept at ``"torque"`` and ``"stall"``
        points: it is the request the engine cannot meet)
    engine_speed : float or ndarray
        Engine speed on the full-throttle curve, rad/s
    axle_speed_r, axle_speed_f : float or ndarray
        Axle speeds, rad/s, eq. 14.24 (``axle_speed_f`` of a towed front axle
        is its rolling speed ``v / r_f``)
    travel_speed : float or ndarray
        Forward speed, m/s, eq. 14.25
    engine_power, axle_power, drawbar_power : float or ndarray
        Powers, W (axle power = eta x engine power)
    tractive_efficiency : float or ndarray
        Drawbar power / axle power
    power_delivery_efficiency : float or ndarray
        Drawbar power / engine power

    Speeds, powers and efficiencies are NaN where ``status != "ok"`` (including
    ``"torque"`` and ``"stall"``); forces are NaN where the force solution itself failed.
    """

    _summary = ("status", "R_f", "s_r", "travel_speed", "engine_power")
    _units = ForceSolution._units | {
        "engine_torque": "N m",
        "engine_speed": "rad/s",
        "axle_speed_r": "rad/s",
        "axle_speed_f": "rad/s",
        "travel_speed": "m/s",
        "engine_power": "W",
        "axle_power": "W",
        "drawbar_power": "W",
    }

    gear: int = 0
    G_r: object = None
    G_f: object = None
    engine_torque: object = None
    engine_speed: object = None
    axle_speed_r: object = None
    axle_speed_f: object = None
    travel_speed: object = None
    engine_power: object = None
    axle_power: object = None
    drawbar_power: object = None
    tractive_efficiency: object = None
    power_delivery_efficiency: object = None


def _gear(tractor, gear):
    """The checked tractor's drive train and the rear ratio of ``gear`` (1 ... n)."""
    dt = _tractor(tractor).drivetrain
    return dt, dt.ratio(v.integer("gear", gear, 1, len(dt.gear_ratios)))


def _engine_speed(engine, torque):
    """Speed on the full-throttle curve's running branch, from the largest torque at or
    above the lowest running speed upward (vectorised, no checks)."""
    return engine._speed(torque)


def _engine_status(engine, Te, status):
    """``"torque"`` above the curve's peak, ``"stall"`` above the running range's most."""
    status = np.where((status == "ok") & (Te > engine.max_torque * (1 + 1e-12)), "torque", status)
    return np.where(
        (status == "ok") & (Te > engine.max_running_torque * (1 + 1e-12)), "stall", status
    )


def operating_point(
    tractor,
    drawbar_pull,
    gear,
    slope=0.0,
    drawbar_angle=0.0,
    cone_index=1750e3,
    cone_index_front=None,
    rear_resistance_ratio=None,
    front_resistance_ratio=None,
):
    """Steady operating point at full throttle (sections 14.4--14.5, eqs 14.20--14.25).

    The force solution of :func:`solve_forces` (2WD or 4WD from
    ``tractor.front.driven``; see :meth:`Tractor.four_wheel_drive`), then

    * engine torque needed (14.23): ``T_e = (F_f r_f / G_f + F_r r_r / G_r) / eta``;
    * engine speed where the full-throttle curve gives ``T_e``;
    * axle speeds (14.24) ``phi_e / G_i`` and travel speed (14.25) ``r_r phi_r (1 - s_r)``;
    * engine power ``T_e phi_e``, axle power ``eta`` times that, drawbar power
      ``P cos(alpha) x travel speed``; tractive efficiency (drawbar / axle power) and power
      delivery efficiency (drawbar / engine power).

    Parameters
    ----------
    tractor : Tractor
    drawbar_pull : float or array, N -- ``P cos(alpha)``
    gear : int -- 1 ... number of gears
    slope, drawbar_angle, cone_index, cone_index_front
        As in :func:`solve_forces`.
    rear_resistance_ratio, front_resistance_ratio
        As in :func:`solve_forces`.

    Returns
    -------
    OperatingPoint
        ``status`` adds ``"torque"`` where ``T_e`` exceeds the curve's maximum and
        ``"stall"`` where it exceeds only :attr:`EngineCurve.max_running_torque` (the
        curve gives it below the lowest running speed alone). No ``"ok"`` point has the
        engine below ``EngineCurve.lowest_speed``. Call
        :meth:`~OperatingPoint.raise_for_status` to turn a failed scalar point into the
        matching :class:`~tractorlib.errors.PhysicalLimitError`.

    Examples
    --------
    Problem 14.6(a) and (b) in one call (level and 10 deg):

    >>> from tractorlib import load_tractor
    >>> op = operating_point(load_tractor(), 30e3, 7, slope=np.radians([0, 10]),
    ...                      drawbar_angle=np.radians(15))
    >>> np.round(op.travel_speed, 3).tolist(), op.status.tolist()
    ([1.977, 1.657], ['ok', 'ok'])
    """
    dt, G_r = _gear(tractor, gear)
    sysm, out, status, residual = _solve(
        tractor,
        drawbar_pull,
        slope,
        drawbar_angle,
        cone_index,
        cone_index_front,
        rear_resistance_ratio,
        front_resistance_ratio,
    )
    four = sysm.four_wd
    G_f = G_r * dt.front_to_rear_ratio if four else None
    eta = dt.efficiency
    F_f, F_r = out["F_f"], out["F_r"]
    Te = (F_r * sysm.rr / G_r + (F_f * sysm.rf / G_f if four else 0.0)) / eta  # 14.23
    engine = dt.engine
    status = _engine_status(engine, Te, status)
    good = status == "ok"
    Tq = np.where(good, Te, 0.0)
    we = np.where(good, _engine_speed(engine, Tq), np.nan)
    wr = we / G_r  # 14.24
    vel = sysm.rr * wr * (1.0 - out["s_r"])  # 14.25
    wf = we / G_f if four else vel / sysm.rf
    Pe = Te * we
    Pa = eta * Pe
    Pd = np.broadcast_to(sysm.pull, status.shape) * vel
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        te = np.where(Pa > 0, Pd / Pa, np.where(good, 0.0, np.nan))
        pde = np.where(Pe > 0, Pd / Pe, np.where(good, 0.0, np.nan))
        # the drive line of a valid force solution is finite; should it not be, the
        # point is not passed off as "ok" (no NaN with status "ok")
        bad = good & ~np.isfinite(Pe + Pd)
    if bad.any():
        status = np.where(bad, "torque", status)
    return OperatingPoint(
        **{k: scalar_or_array(a) for k, a in out.items()},
        P=scalar_or_array(np.broadcast_to(sysm.P, status.shape)),
        drawbar_pull=scalar_or_array(np.broadcast_to(sysm.pull, status.shape)),
        four_wheel_drive=four,
        status=_status(status),
        residual=scalar_or_array(residual),
        gear=int(gear),
        G_r=G_r,
        G_f=G_f,
        engine_torque=scalar_or_array(Te),
        engine_speed=scalar_or_array(we),
        axle_speed_r=scalar_or_array(wr),
        axle_speed_f=scalar_or_array(wf),
        travel_speed=scalar_or_array(vel),
        engine_power=scalar_or_array(Pe),
        axle_power=scalar_or_array(Pa),
        drawbar_power=scalar_or_array(Pd),
        tractive_efficiency=scalar_or_array(te),
        power_delivery_efficiency=scalar_or_array(pde),
    )


# ------------------------------------------------------------------------ maximum pull
@result
class DrawbarPullLimits(Result):
    """The range of drawbar pulls ``P cos(alpha)`` (N) a gear allows, its limits and which
    one governs.

    All three limits are found along one branch of steady states parametrised by the rear
    slip: the 14.20 balances up to the slip where ``R_f`` reaches 0, then, past it, the
    rear axle carrying the whole normal load with the front unloaded (the book's check of
    problems 14.4(b), 14.5(b)). Operating points exist between :attr:`min_pull` and
    :attr:`max_pull` only.

    Attributes
    ----------
    stability : float
        Pull at which ``R_f`` reaches 0, or ``R_r`` (see :attr:`lifts`) (it equals eq. 14.21 fed with the ``TF_r/R_r``
        of the force solution there); ``inf`` if the tyres saturate first; NaN if no pull
        is possible
    traction : float
        Largest pull the tyres can balance (the peak of net thrust over slip; with the
        front unloaded if it lies beyond the stability limit); ``inf`` if the pull adds
        more traction than it takes (a steep downward pull on an unloaded front); NaN if
        no positive pull is possible (status ``"immobile"``)
    power : float
        Pull at which the engine torque needed (14.23) reaches
        :attr:`EngineCurve.max_running_torque`: the engine at full throttle at its lowest
        running speed (or at its torque peak, if that lies above); ``inf`` if the tyres
        saturate first; NaN if the engine stalls even at the smallest pull
    governing : str
        ``"stability"``, ``"traction"`` or ``"power"``: the limit that sets
        :attr:`max_pull` (or, when ``status != "ok"``, that rules every pull out)
    max_pull : float
        The smallest of the three, N (NaN when ``status != "ok"``)
    slip_at_max : float
        Rear slip at ``max_pull``
    status : str
        ``"ok"``; ``"immobile"`` (no positive pull at any slip: soil too soft or slope
        too steep), ``"front_lift"`` (the front is unloaded even at the smallest pull),
        ``"rear_lift"`` (the rear, with a steep upward pull), ``"stall"`` or ``"torque"``
        (the engine cannot carry even the smallest pull in this gear)
    min_pull : float
        Smallest pull without braking, N: 0, or the pull at zero slip (both slips >= 0 in
        4WD) where the slope alone drives the tractor; below it the wheels would have to
        brake (status ``"braking"`` of :func:`operating_point`)
    slip_at_min : float
        Rear slip at ``min_pull``
    stability_status, traction_status, power_status : str
        What each value is: ``"governs"`` (it is :attr:`max_pull`), ``"above"`` (reached
        at a larger pull, which no operating point reaches), ``"not_reached"`` (``inf``)
        or ``"none"`` (NaN: see :attr:`status`)
    lifts : str
        The axle the stability limit unloads: ``"front"`` (eq. 14.21), or ``"rear"``
        where a steep upward pull unloads the rear axle first (forward overturn,
        ``"rear_lift"``; no steady state beyond it)
    """

    _unbounded = ("stability", "traction", "power")  # inf: never reached (see above)
    _summary = ("status", "governing", "max_pull", "min_pull", "stability", "traction", "power")
    _units = {k: "N" for k in ("stability", "traction", "power", "max_pull", "min_pull")}

    stability: float
    traction: float
    power: float
    governing: str
    max_pull: float
    slip_at_max: float
    status: str = "ok"
    min_pull: float = 0.0
    slip_at_min: float = 0.0
    stability_status: str = "above"
    traction_status: str = "above"
    power_status: str = "above"
    lifts: str = "front"

    def _explain(self, word):
        return f"{message(word)} (governed by {self.governing})"


def _pull_at_slip(sysm, s_r, pull0=None, R0=None):
    """For given rear slips, the (pull, R_f) satisfying both balances: vectorised Newton
    on (R_f, pull) with the analytic Jacobian (the pull enters N, M0 and X0 linearly),
    from ``pull0``, ``R0`` (default: the static reactions at zero pull), steps limited to
    a quarter of the weight. NaN where it does not converge or converges with the rear
    axle off the ground (``R_r <= 0``, kept in ``e["R_r"]``: forward overturn)."""
    W = sysm.W
    s_r = np.asarray(s_r, dtype=float)
    pull = np.zeros(s_r.shape) if pull0 is None else np.array(pull0, dtype=float)
    sysm.set_pull(pull)
    if R0 is None:
        R_f = np.broadcast_to(np.clip(sysm.M0 / sysm.L, 0.05 * W, 0.95 * W), s_r.shape).copy()
    else:
        R_f = np.array(R0, dtype=float)
    conv = np.zeros(s_r.shape, dtype=bool)
    for _ in range(50):
        sysm.set_pull(pull)
        e = sysm.evaluate(R_f, s_r)
        g_p = sysm.rr * e["dTFr_R"] * sysm.tan_a + sysm._arm_pull
        h_p = e["dnet_r_R"] * sysm.tan_a - 1.0
        det = e["g_x"] * h_p - g_p * e["h_x"]
        with np.errstate(divide="ignore", invalid="ignore"):
            dR = (e["g"] * h_p - g_p * e["h"]) / det
            dp = (e["g_x"] * e["h"] - e["h_x"] * e["g"]) / det
        conv = (np.abs(dR) <= 1e-13 * W) & (np.abs(dp) <= 1e-13 * W)
        R_f = R_f - np.clip(np.nan_to_num(dR), -0.25 * W, 0.25 * W)
        pull = pull - np.clip(np.nan_to_num(dp), -0.25 * W, 0.25 * W)
        if np.all(conv):
            break
    sysm.set_pull(pull)
    e = sysm.evaluate(R_f, s_r)
    ok = conv | ((np.abs(e["g"]) <= 1e-9 * W * sysm.L) & (np.abs(e["h"]) <= 1e-9 * W))
    ok &= e["R_r"] > 0
    return np.where(ok, pull, np.nan), np.where(ok, R_f, np.nan), e


def _pull_unloaded(sysm, s_r, pull0):
    """For given rear slips, the pull the rear tyres balance with the front unloaded
    (``R_f = 0``, ``R_r = N``): Newton on the horizontal balance alone. ``inf`` where the
    pull adds more net thrust than it takes (no bounded root)."""
    W = sysm.W
    s_r = np.asarray(s_r, dtype=float)
    zero = np.zeros(s_r.shape)
    pull = np.full(s_r.shape, float(pull0))
    free = np.zeros(s_r.shape, dtype=bool)
    for _ in range(100):
        sysm.set_pull(pull)
        e = sysm.evaluate(zero, s_r)
        h_p = e["dnet_r_R"] * sysm.tan_a - 1.0
        free |= (h_p >= 0) & (e["h"] > 0)  # thrust grows faster than the pull
        with np.errstate(divide="ignore", invalid="ignore"):
            dp = np.where(free, 0.0, e["h"] / h_p)
        dp = np.clip(dp, -W, 10 * W)
        pull = pull - dp
        if np.all(np.abs(dp) <= 1e-13 * W):
            break
        free |= pull > 1e3 * W
    out = np.where(free, math.inf, pull)
    sysm.set_pull(np.where(free, 0.0, pull))
    return out, sysm.evaluate(zero, s_r)


class _Branch:
    """The steady states of one gear as functions of the rear slip: the 14.20 balances up
    to the slip ``s_lift`` where R_f reaches 0, the front unloaded beyond it."""

    def __init__(self, sysm, tractor, G_r):
        self.sysm = sysm
        dt = tractor.drivetrain
        self.kr = tractor.r_r / (G_r * dt.efficiency)
        self.kf = (
            tractor.r_f / (G_r * _front_ratio(tractor) * dt.efficiency) if sysm.four_wd else 0.0
        )
        self.s_lift = None
        self.p_lift = 0.0
        self._anchor = None

    def __call__(self, s):
        s = np.atleast_1d(np.asarray(s, dtype=float))
        pull, R_f, e = _pull_at_slip(self.sysm, s)
        good = np.isfinite(pull)
        if good.any():  # remember a solution: a start for points that fail
            k = int(np.flatnonzero(good)[0])
            self._anchor = (
                (s[good], pull[good], R_f[good])
                if good.sum() > 1
                else (s[k : k + 1], pull[k : k + 1], R_f[k : k + 1])
            )
        if not good.all() and self._anchor is not None:
            # start the failed points from the nearest slip solved so far (continuation)
            sa, pa, ra = self._anchor
            bad = np.flatnonzero(~good)
            j = np.abs(s[bad, None] - sa[None, :]).argmin(axis=1)
            p2, r2, e2 = _pull_at_slip(self.sysm, s[bad], pa[j], ra[j])
            pull, R_f = pull.copy(), R_f.copy()
            pull[bad], R_f[bad] = p2, r2
            e = {
                k2: np.array(np.broadcast_to(v2, s.shape), dtype=float)
                for k2, v2 in e.items()
                if k2 in ("F_f", "F_r", "R_r")
            }
            for k2 in ("F_f", "F_r", "R_r"):
                e[k2][bad] = np.broadcast_to(e2[k2], bad.shape)
        past = None
        F_f, F_r = np.array(e["F_f"], dtype=float), np.array(e["F_r"], dtype=float)
        pull, R_f = np.array(pull, dtype=float), np.array(R_f, dtype=float)
        if self.s_lift is not None:
            past = s > self.s_lift
            if past.any():
                pu, eu = _pull_unloaded(self.sysm, s[past], self.p_lift)
                pull[past], R_f[past] = pu, 0.0
                F_f[past], F_r[past] = 0.0, np.where(np.isfinite(pu), eu["F_r"], np.inf)
        R_r = np.array(e["R_r"], dtype=float)
        if self.s_lift is not None and past.any():
            R_r[past] = np.inf  # the rear carries the whole normal load
        return pull, R_f, F_r * self.kr + F_f * self.kf, R_r

    def pull(self, s):
        return self(s)[0]


def _peak(fun, a, b):
    """Slip in [a, b] of the largest ``fun`` (repeated grids around the best point)."""
    s = np.linspace(a, b, 81)
    for _ in range(9):
        p = fun(s)
        if np.all(np.isnan(p)):
            return float(s[0]), math.nan
        k = int(np.nanargmax(p))
        if np.isinf(p[k]):
            return float(s[k]), math.inf
        s = np.linspace(s[max(k - 1, 0)], s[min(k + 1, s.size - 1)], 21)
    p = fun(s)
    k = int(np.nanargmax(p))
    return float(s[k]), float(p[k])


def _solved_run(br, a, b):
    """The slips ``[s_a, s_b]`` in ``[a, b]`` of the first run of solved states (finite
    pull) that reaches a pull >= 0: the physical branch; its ends found by bisection
    where they lie inside. None if no such run."""
    s = np.linspace(a, b, 81)
    p = br.pull(s)
    good = np.isfinite(p)
    if good.all() and np.max(p) >= 0:
        return a, b

    def edge(inside, outside):
        for _ in range(26):
            mid = 0.5 * (inside + outside)
            if np.isfinite(br.pull(mid)[0]):
                inside = mid
            else:
                outside = mid
        return inside

    edges = np.flatnonzero(np.diff(np.concatenate(([0], good.astype(int), [0]))))
    for lo, hi in zip(edges[::2], edges[1::2] - 1):
        s_b = b if hi == s.size - 1 else edge(s[hi], s[hi + 1])
        # a steep branch may reach pull >= 0 only between the grid's last point and its end
        if np.max(p[lo : hi + 1]) >= 0 or br.pull(s_b)[0] >= 0:
            s_a = a if lo == 0 else edge(s[lo], s[lo - 1])
            return float(s_a), float(s_b)
    return None


def _first_crossing(fun, a, b, n=41, rounds=8):
    """Smallest s in [a, b] where fun(s) (vectorised) changes sign, by repeated grids.
    Returns None if fun does not change sign on the grid."""
    s = np.linspace(a, b, n)
    f = fun(s)
    for _ in range(rounds):
        sign = np.signbit(f)
        k = np.flatnonzero(sign[1:] != sign[:-1])
        if k.size == 0:
            return None
        k = int(k[0])
        s = np.linspace(s[k], s[k + 1], 21)
        f = fun(s)
    sign = np.signbit(f)
    k = np.flatnonzero(sign[1:] != sign[:-1])
    k = int(k[0]) if k.size else 0
    if not (np.isfinite(f[k]) and np.isfinite(f[k + 1])) or f[k + 1] == f[k]:
        return float(s[k])
    # linear interpolation inside the last (tiny) interval
    return float(s[k] - f[k] * (s[k + 1] - s[k]) / (f[k + 1] - f[k]))


def max_drawbar_pull(
    tractor,
    gear,
    slope=0.0,
    drawbar_angle=0.0,
    cone_index=1750e3,
    cone_index_front=None,
    rear_resistance_ratio=None,
    front_resistance_ratio=None,
):
    """The range of drawbar pulls in a gear: the stability, traction and power limits,
    which governs, and the smallest pull without braking.

    Along the physical branch of steady states (rear slip rising from its lower bound
    to the slip of peak net thrust), the pull and every force are functions of the rear
    slip; each is computed by :func:`solve_forces`' equations with the pull as an
    unknown instead of the slip. Then

    * **min pull**: the pull at the lowest slip (0; in 4WD the slip at which neither axle
      slips negatively) if it is positive -- downhill, or with a front axle that runs
      ahead -- else 0; smaller pulls need braking wheels (``"braking"``);
    * **traction** limit: the largest pull on the branch (the peak of net thrust);
      if it is negative, no pull is possible: status ``"immobile"``;
    * **stability** limit: the pull at which ``R_f`` reaches 0 on the branch (``inf`` if
      the tyres saturate first; :func:`stability_limited_pull` gives the closed form of
      eq. 14.21 for fixed resistance ratios). Beyond it the front axle carries nothing, so
      a traction or power limit above it is computed with the front unloaded;
    * **power** limit: the pull at which the engine torque needed (14.23) reaches the most
      the engine gives while running, :attr:`EngineCurve.max_running_torque` (the engine
      then runs at full throttle at that torque's speed, the lowest running speed for the
      homework engine; above it the engine stalls), ``inf`` if not reached before the
      traction limit.

    :attr:`DrawbarPullLimits.max_pull` is the smallest of the three. Scalar inputs only.

    Parameters
    ----------
    tractor : Tractor
    gear : int
    slope, drawbar_angle, cone_index, cone_index_front
        As in :func:`solve_forces` (scalars).
    rear_resistance_ratio, front_resistance_ratio
        As in :func:`solve_forces` (scalars).

    Returns
    -------
    DrawbarPullLimits
        Never a negative limit: a pull range that does not exist is NaN with a
        ``status`` saying why (call :meth:`~DrawbarPullLimits.raise_for_status`).

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> lim = max_drawbar_pull(load_tractor(hitch="raised"), 3, drawbar_angle=np.radians(15))
    >>> lim.governing, round(lim.max_pull / 1e3, 2), round(lim.traction / 1e3, 2)
    ('stability', 101.82, 105.33)
    >>> lim = max_drawbar_pull(load_tractor(), 15, drawbar_angle=np.radians(15))
    >>> lim.governing, round(lim.max_pull / 1e3, 2)
    ('power', 13.08)
    >>> max_drawbar_pull(load_tractor(), 7, cone_index=100e3).status
    'immobile'
    >>> lim = max_drawbar_pull(load_tractor(), 3, slope=np.radians(-5))
    >>> round(lim.min_pull / 1e3, 2), lim.status
    (6.0, 'ok')
    """
    dt, G_r = _gear(tractor, gear)
    sysm = _system(
        tractor,
        0.0,
        slope,
        drawbar_angle,
        cone_index,
        cone_index_front,
        rear_resistance_ratio,
        front_resistance_ratio,
        scalar=True,
    )
    # absurd soils (cone index 1e-300 or 1e300 Pa) overflow inside the tyre relations:
    # those slips give no finite pull, which the search below reads as "no steady state"
    with np.errstate(over="ignore", invalid="ignore", divide="ignore", under="ignore"):
        return _limits(tractor, dt, G_r, sysm)


def _limits(tractor, dt, G_r, sysm):
    """:func:`max_drawbar_pull` for checked inputs and the system at zero pull."""
    s_lo, s_hi = sysm.s_lo, sysm.s_hi
    br = _Branch(sysm, tractor, G_r)
    nan = math.nan

    def done(status, governing, p_min=nan, s_min=nan):
        return DrawbarPullLimits(
            nan, nan, nan, governing, nan, nan, status, p_min, s_min, "none", "none", "none"
        )

    # the 14.20 branch (front loaded): its peak, the slips around it where it solves,
    # and the smallest pull on it (at the lowest slip, or where the pull crosses 0)
    run = _solved_run(br, s_lo, s_hi)
    if run is None:  # no steady state with a pull >= 0 at any slip
        return done("immobile", "traction")
    s_a, s_b = run
    s_tr, p_tr = _peak(br.pull, s_a, s_b)
    p_lo = float(br.pull(s_a)[0])
    if p_lo < 0 and p_tr == 0:
        return done("immobile", "traction")
    if p_lo >= 0:
        s_min, p_min = s_a, p_lo
    else:
        s_min = _first_crossing(br.pull, s_a, s_tr)
        s_min = s_tr if s_min is None else s_min
        p_min = 0.0
    # the slip where R_f reaches 0; past it the front is unloaded: the traction peak moves
    at_min = br(s_min)
    if float(at_min[1][0]) <= 0:
        return done("front_lift", "stability", p_min, s_min)
    s_lift = _first_crossing(lambda x: br(x)[1], s_min, s_tr)
    # the rear lifts where the branch ends in roots with R_r < 0, at or below the peak
    s_rear = None
    if s_b < s_hi and s_b <= s_tr + 1e-6 and float(br(min(s_b + 1e-9, s_hi))[3][0]) < 0:
        s_rear = s_b
    lifts = "front"
    if s_rear is not None and (s_lift is None or s_rear < s_lift):
        # forward overturn first (a steep upward pull): no steady state beyond it
        s_lift, lifts = s_rear, "rear"
        p_rear = float(br.pull(s_lift)[0])
        br.p_lift = p_tr if math.isnan(p_rear) else min(p_rear, p_tr)
        if s_rear >= s_tr - 1e-6:  # the branch ends there: the tyres never saturate
            s_tr, p_tr = s_rear, math.inf
    elif s_lift is not None:
        br.p_lift = float(br.pull(s_lift)[0])
        br.s_lift = s_lift
        s_tr, p_tr = _peak(br.pull, s_lift, s_hi)
        if p_tr < br.p_lift:
            s_tr, p_tr = s_lift, br.p_lift

    # the engine: torque needed at the smallest pull, then where it reaches the most
    eng = dt.engine
    T_run = eng.max_running_torque
    Te_min = float(br(s_min)[2][0])
    if Te_min > T_run * (1 + 1e-12):
        word = "torque" if Te_min > eng.max_torque * (1 + 1e-12) else "stall"
        return done(word, "power", p_min, s_min)
    s_pw = _first_crossing(lambda x: br(x)[2] - T_run, s_min, s_tr)

    if lifts == "rear":
        p_st = br.p_lift
    else:
        p_st = math.inf if s_lift is None or s_lift >= s_tr else br.p_lift
    p_pw = math.inf if s_pw is None else float(br.pull(s_pw)[0])
    limits = {"stability": p_st, "traction": p_tr, "power": p_pw}
    slips = {"stability": s_lift, "traction": s_tr, "power": s_pw}
    gov = min(limits, key=limits.get)
    words = {k: "not_reached" if math.isinf(x) else "above" for k, x in limits.items()}
    words[gov] = "governs"
    return DrawbarPullLimits(
        p_st,
        p_tr,
        p_pw,
        gov,
        limits[gov],
        float(slips[gov]),
        "ok",
        float(p_min),
        float(s_min),
        words["stability"],
        words["traction"],
        words["power"],
        lifts,
    )
