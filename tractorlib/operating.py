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

from .errors import InputError
from .forces import ForceSolution, _front_ratio, _solve, _system
from .reactions import _status
from .results import Result, result, scalar_or_array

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
        Overall engine-to-axle ratios (``G_f`` NaN for a towed front axle)
    engine_torque : float or ndarray
        Torque needed, eq. 14.23, N m (kept at ``"torque"`` points: it is
        the request the engine cannot meet)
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
    ``"torque"``); forces are NaN where the force solution itself failed.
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


def _engine_speed(engine, torque):
    """Speed on the full-throttle curve from the peak torque upward (vectorised, no checks)."""
    tq = np.asarray(engine.torques)
    k = int(np.argmax(tq))
    return np.interp(torque, tq[k:][::-1], np.asarray(engine.speeds)[k:][::-1])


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
        ``status`` adds ``"torque"`` where ``T_e`` exceeds the curve's maximum. Call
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
    dt = tractor.drivetrain
    G_r = dt.ratio(gear)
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
    G_f = G_r * dt.front_to_rear_ratio if four else math.nan
    eta = dt.efficiency
    F_f, F_r = out["F_f"], out["F_r"]
    Te = (F_r * sysm.rr / G_r + (F_f * sysm.rf / G_f if four else 0.0)) / eta  # 14.23
    engine = dt.engine
    status = np.where((status == "ok") & (Te > engine.max_torque * (1 + 1e-12)), "torque", status)
    good = status == "ok"
    Tq = np.where(good, Te, 0.0)
    we = np.where(good, _engine_speed(engine, Tq), np.nan)
    wr = we / G_r  # 14.24
    vel = sysm.rr * wr * (1.0 - out["s_r"])  # 14.25
    wf = we / G_f if four else vel / sysm.rf
    Pe = Te * we
    Pa = eta * Pe
    Pd = np.broadcast_to(sysm.pull, status.shape) * vel
    with np.errstate(divide="ignore", invalid="ignore"):
        te = np.where(Pa > 0, Pd / Pa, np.where(good, 0.0, np.nan))
        pde = np.where(Pe > 0, Pd / Pe, np.where(good, 0.0, np.nan))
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
    """The three limits on the drawbar pull ``P cos(alpha)`` (N) and which one governs.

    Attributes
    ----------
    stability : float
        Pull at which ``R_f`` reaches 0 along the branch of steady states, with the
        model's own resistance (it equals eq. 14.21 fed with the ``TF_r/R_r`` of the
        force solution there); 0 if the front is unloaded without pull, ``inf`` if not
        reached before the traction limit
    traction : float
        Largest pull the tyres can balance (peak of net thrust over slip)
    power : float
        Pull at which the engine torque needed (14.23) reaches the full-throttle
        maximum in this gear; ``inf`` if the tyres saturate first (not reached)
    governing : str
        ``"stability"``, ``"traction"`` or ``"power"``
    max_pull : float
        The smallest of the three, N
    slip_at_max : float
        Rear slip at ``max_pull``
    """

    _summary = ("governing", "max_pull", "stability", "traction", "power")
    _units = {k: "N" for k in ("stability", "traction", "power", "max_pull")}

    stability: float
    traction: float
    power: float
    governing: str
    max_pull: float
    slip_at_max: float


def _pull_at_slip(sysm, s_r):
    """For given rear slips, the (pull, R_f) satisfying both balances: vectorised Newton
    on (R_f, pull) with the analytic Jacobian (the pull enters N, M0 and X0 linearly)."""
    W = sysm.W
    s_r = np.asarray(s_r, dtype=float)
    pull = np.full(s_r.shape, 0.3 * W)
    R_f = np.full(s_r.shape, 0.3 * W)
    for _ in range(60):
        sysm.set_pull(pull)
        e = sysm.evaluate(R_f, s_r)
        g_p = sysm.rr * e["dTFr_R"] * sysm.tan_a + sysm._arm_pull
        h_p = e["dnet_r_R"] * sysm.tan_a - 1.0
        det = e["g_x"] * h_p - g_p * e["h_x"]
        dR = (e["g"] * h_p - g_p * e["h"]) / det
        dp = (e["g_x"] * e["h"] - e["h_x"] * e["g"]) / det
        R_f = R_f - dR
        pull = pull - dp
        if np.all(np.abs(dR) <= 1e-13 * W) and np.all(np.abs(dp) <= 1e-13 * W):
            break
    sysm.set_pull(pull)
    return pull, R_f, sysm.evaluate(R_f, s_r)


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
    """The stability, traction and power limits of the drawbar pull and which governs.

    Along the physical branch of steady states (rear slip rising from its lower bound
    to the slip of peak net thrust), the pull and every force are functions of the rear
    slip; each is computed by :func:`solve_forces`' equations with the pull as an
    unknown instead of the slip. Then

    * **traction** limit: the largest pull on the branch (the peak of net thrust);
    * **stability** limit: the pull at which ``R_f`` reaches 0 on the branch (``inf`` if
      the tyres saturate first; :func:`stability_limited_pull` gives the closed form of
      eq. 14.21 for fixed resistance ratios). Beyond it the front axle would carry
      nothing, so a traction limit above it is computed with the front unloaded;
    * **power** limit: the pull at which the engine torque needed (14.23) reaches the
      full-throttle maximum in ``gear`` (``inf`` if not reached before the traction limit).

    Scalar inputs only.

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

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> lim = max_drawbar_pull(load_tractor(hitch="raised"), 3, drawbar_angle=np.radians(15))
    >>> lim.governing, round(lim.max_pull / 1e3, 2), round(lim.traction / 1e3, 2)
    ('stability', 101.82, 109.1)
    >>> max_drawbar_pull(load_tractor(), 15, drawbar_angle=np.radians(15)).governing
    'power'
    """
    dt = tractor.drivetrain
    G_r = dt.ratio(gear)
    for name, val in (
        ("slope", slope),
        ("drawbar_angle", drawbar_angle),
        ("cone_index", cone_index),
        ("cone_index_front", cone_index_front),
        ("rear_resistance_ratio", rear_resistance_ratio),
        ("front_resistance_ratio", front_resistance_ratio),
    ):
        if val is not None and np.ndim(val) != 0:
            raise InputError(name, val, "a scalar (max_drawbar_pull is not vectorised)")
    sysm = _system(
        tractor,
        0.0,
        slope,
        drawbar_angle,
        cone_index,
        cone_index_front,
        rear_resistance_ratio,
        front_resistance_ratio,
    )
    s_lo, s_hi = sysm.s_lo, sysm.s_hi

    # traction limit: the peak of pull(s), by repeated grids around the best point
    s = np.linspace(s_lo, s_hi, 81)
    for _ in range(9):
        p = _pull_at_slip(sysm, s)[0]
        k = int(np.argmax(p))
        s = np.linspace(s[max(k - 1, 0)], s[min(k + 1, s.size - 1)], 21)
    p, _, _ = _pull_at_slip(sysm, s)
    k = int(np.argmax(p))
    s_tr, p_tr = float(s[k]), float(p[k])

    def rf_of(x):
        return _pull_at_slip(sysm, x)[1]

    def pull_of(x):
        return float(_pull_at_slip(sysm, np.array([x]))[0][0])

    # where the pull becomes >= 0 on the branch (below it the tractor needs no pull)
    s0 = (
        s_lo
        if pull_of(s_lo) >= 0
        else _first_crossing(lambda x: _pull_at_slip(sysm, x)[0], s_lo, s_tr)
    )
    if s0 is None:
        s0 = s_tr

    # stability limit
    if rf_of(np.array([s0]))[0] <= 0:
        p_st = 0.0
    else:
        x = _first_crossing(rf_of, s0, s_tr)
        p_st = math.inf if x is None else pull_of(x)

    # power limit
    Tmax = dt.engine.max_torque

    def torque_excess(x):
        _, _, e = _pull_at_slip(sysm, x)
        Te = (
            e["F_r"] * tractor.r_r / G_r
            + (e["F_f"] * tractor.r_f / (G_r * _front_ratio(tractor)) if sysm.four_wd else 0.0)
        ) / dt.efficiency
        return Te - Tmax

    if torque_excess(np.array([s0]))[0] >= 0:
        p_pw = 0.0
    else:
        x = _first_crossing(torque_excess, s0, s_tr)
        p_pw = math.inf if x is None else pull_of(x)
    limits = {"stability": p_st, "traction": p_tr, "power": p_pw}
    gov = min(limits, key=limits.get)
    pmax = limits[gov]
    sysm.set_pull(np.array([pmax]))
    x = (
        _first_crossing(lambda z: _pull_at_slip(sysm, z)[0] - pmax, s_lo, s_tr)
        if gov != "traction"
        else s_tr
    )
    return DrawbarPullLimits(p_st, p_tr, p_pw, gov, pmax, s_tr if x is None else x)
