"""Ballast studies: a grid of set-ups under one duty, and the best ballast for it.

:func:`ballast_study` evaluates every combination of front weights and rear-wheel ballast
(and, if asked, of front-weight positions) under a :class:`Duty`: the steady operating
point of sections 14.4--14.5 (:func:`tractorlib.statics.operating_point`) and the margins
of the other analyses,

* steering: the front axle's share of the ground reactions under the pull (a tractor
  steers badly below about a fifth of its weight on the front), and the pull of eq. 14.21
  that would lift the front, over the pull asked for;
* tyres: the load on one tyre under the pull (and at rest) over its rated load;
* rearward overturn: the critical pitch rate of eq. 14.29 at ``theta = 0`` on the duty's
  slope (:class:`~tractorlib.rearward.ChassisPivot`, whose energy integral gives 14.29);
* lateral overturn: the speed of eq. 14.53 on a turn of ``radius``
  (:func:`~tractorlib.lateral.overturn_speed_from_geometry`);
* ride: the two bounce--pitch natural frequencies of eq. 14.44
  (:func:`~tractorlib.bounce_pitch.natural_frequencies`) with the tyres' rates at the
  new static loads.

The grid is solved as arrays: the ballasted tractors differ only in weight and CG, so one
stand-in tractor carrying those as arrays goes through the library's vectorised solver in
one call (or, where its bracketed fallback needs a scalar weight, one call per distinct
weight; :mod:`tractorlib.design._grid`). :func:`optimum_ballast` searches a grid of front and rear ballast,
refines it around the best feasible point and reports which constraints bind.

Examples
--------
>>> from tractorlib import load_tractor
>>> import numpy as np
>>> s = ballast_study(load_tractor(), Duty(30e3, 7, drawbar_angle=np.radians(15)),
...                   rear_mass=[0.0, 1000.0])
>>> np.round(s.slip, 4).tolist(), s.status.tolist()
([0.0737, 0.0622], ['ok', 'ok'])
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from ..bounce_pitch import natural_frequencies
from ..errors import InputError
from ..lateral import overturn_speed_from_geometry, tipping_axis
from ..rearward import ChassisPivot
from ..results import Result, message, result
from ..statics import stability_limited_pull
from ..tractor import _tractor
from ._grid import _op_duty, _RideGrid, _TractorGrid
from .ballast import MASS_LIMIT, POSITION_LIMIT, WHEEL_WEIGHT_RADIUS, front_weights, mass_properties

__all__ = ["Duty", "BallastStudy", "ballast_study", "OptimumBallast", "optimum_ballast"]


@dataclass(frozen=True)
class Duty:
    """What the tractor has to do, and where.

    Every number is a single real number and the gear an ``int``
    (:mod:`tractorlib._validate`); the fields are kept as floats (the gear as an int).

    Parameters
    ----------
    drawbar_pull : float or None
        P cos(alpha), N, >= 0. ``None`` with ``drawbar_power``: the pull that gives that
        power.
    gear : int or None
        >= 1 (and at most the tractor's gears, checked by the study). ``None`` with
        ``travel_speed``: at each set-up, the gear whose speed is nearest.
    travel_speed : float or None
        Target forward speed, m/s (chooses the gear).
    drawbar_power : float or None
        Target drawbar power, W (finds the pull in ``gear``).
    slope, drawbar_angle : float
        rad (as in :func:`~tractorlib.statics.operating_point`).
    cone_index : float
        Pa.

    Examples
    --------
    >>> Duty(30e3, 7).mode
    'pull'
    >>> Duty(None, 7, drawbar_power=60e3).mode
    'power'
    """

    drawbar_pull: float | None = 30e3
    gear: int | None = 7
    slope: float = 0.0
    drawbar_angle: float = 0.0
    cone_index: float = 1750e3
    travel_speed: float | None = None
    drawbar_power: float | None = None

    def __post_init__(self):
        def keep(name, value):
            object.__setattr__(self, name, value)

        if self.gear is not None:
            keep("gear", v.integer("gear", self.gear, 1))
        for name, unit in (("drawbar_power", "W"), ("travel_speed", "m/s")):
            if getattr(self, name) is not None:
                keep(name, v.positive(name, getattr(self, name), unit, scalar=True))
        if self.drawbar_pull is not None:
            keep("drawbar_pull", v.nonnegative("drawbar_pull", self.drawbar_pull, "N", scalar=True))
        if self.drawbar_power is not None:
            if self.gear is None:
                raise InputError("gear", None, "a gear for a target drawbar power")
        elif self.drawbar_pull is None:
            raise InputError("drawbar_pull", None, ">= 0 N (or give drawbar_power)", "N")
        if self.gear is None and self.travel_speed is None:
            raise InputError("gear", None, "a gear (or give travel_speed)")
        keep("slope", v.finite("slope", self.slope, "rad", scalar=True))
        keep("drawbar_angle", v.finite("drawbar_angle", self.drawbar_angle, "rad", scalar=True))
        v.slope_and_drawbar_angle(self.slope, self.drawbar_angle)
        keep("cone_index", v.positive("cone_index", self.cone_index, "Pa", scalar=True))

    @property
    def mode(self):
        """``"power"``, ``"speed"`` or ``"pull"``: what the duty fixes."""
        if self.drawbar_power is not None:
            return "power"
        return "speed" if self.gear is None else "pull"


def _radius(t, radius):
    """The turn radius of the overturn margin: outside the rear track, at most 1e4 m."""
    lo = t.rear_tread / 2 if t.rear_tread is not None else 0.0
    return v.in_range("radius", radius, lo, 1e4, "m", lo_open=True, scalar=True)


def _load_factor(value):
    """A tyre-load factor: > 0, ``inf`` for "never overloaded"."""
    f = v.real("rated_load_factor", value, scalar=True)
    if not f > 0:  # NaN too
        raise InputError("rated_load_factor", f, "> 0 (inf: no tyre-load limit)")
    return f


@result
class BallastStudy(Result):
    """A grid of ballast set-ups under one duty (from :func:`ballast_study`); arrays of the
    broadcast shape of the ballast arguments.

    Attributes
    ----------
    front_mass, rear_mass, front_x : ndarray -- the set-ups, kg, kg, m
    mass, front_share_static : ndarray -- kg; static R_fs / W_t
    gear, drawbar_pull : ndarray -- gear used, pull N (the duty's, or found)
    slip, slip_front : ndarray -- s_r, s_f
    travel_speed, drawbar_power : ndarray -- m/s, W
    tractive_efficiency, power_delivery_efficiency : ndarray
    R_f, R_r : ndarray, N -- under the duty
    front_share : ndarray -- R_f / (R_f + R_r) under the duty (steering)
    stability_ratio : ndarray -- eq. 14.21's pull over the duty's pull (> 1: front stays down)
    front_load_ratio, rear_load_ratio : ndarray -- one tyre's load under the duty over
        its rated load
    static_load_ratio : ndarray -- the larger of the two at rest (reported, not part of
        ``status``: rear-wheel ballast cannot unload the front tyres at rest; see
        :func:`~tractorlib.design.ballast.check_setup`)
    critical_pitch_rate : ndarray, rad/s -- eq. 14.29 at theta = 0 on the duty's slope
    overturn_speed : ndarray, m/s -- eq. 14.53 on a turn of ``radius`` (NaN without treads)
    f1, f2 : ndarray, Hz -- bounce--pitch natural frequencies (eq. 14.44)
    status : ndarray of str -- the operating point's, ``"overload"`` where a tyre is above
        ``rated_load_factor`` times its rating (its values are kept), ``"front_lift"`` /
        ``"rear_lift"`` where the CG leaves the wheelbase at rest
    radius : float, m
    """

    _summary = ("status", "tractive_efficiency", "slip", "front_share")
    _units = {
        "travel_speed": "m/s",
        "drawbar_power": "W",
        "R_f": "N",
        "R_r": "N",
        "critical_pitch_rate": "rad/s",
        "overturn_speed": "m/s",
        "f1": "Hz",
        "f2": "Hz",
    }

    front_mass: np.ndarray
    rear_mass: np.ndarray
    front_x: np.ndarray
    mass: np.ndarray
    front_share_static: np.ndarray
    gear: np.ndarray
    drawbar_pull: np.ndarray
    slip: np.ndarray
    slip_front: np.ndarray
    travel_speed: np.ndarray
    drawbar_power: np.ndarray
    tractive_efficiency: np.ndarray
    power_delivery_efficiency: np.ndarray
    R_f: np.ndarray
    R_r: np.ndarray
    front_share: np.ndarray
    stability_ratio: np.ndarray
    front_load_ratio: np.ndarray
    rear_load_ratio: np.ndarray
    static_load_ratio: np.ndarray
    critical_pitch_rate: np.ndarray
    overturn_speed: np.ndarray
    f1: np.ndarray
    f2: np.ndarray
    status: np.ndarray
    radius: float = 7.0


def ballast_study(
    tractor,
    duty,
    front_mass=0.0,
    rear_mass=0.0,
    front_x=None,
    front_z=None,
    radius=7.0,
    rated_load_factor=1.0,
    rear_radius_of_gyration=WHEEL_WEIGHT_RADIUS,
):
    """Operating point and margins of every ballast set-up of a grid under one duty.

    Parameters
    ----------
    tractor : Tractor -- the tractor before ballast (2WD or 4WD)
    duty : Duty
    front_mass : float or array, kg -- front weights (negative: taken off)
    rear_mass : float or array, kg -- rear-wheel weights or liquid, on the axle
    front_x, front_z : float or array, m, optional -- the front weights' CG ahead of and
        above the rear-axle centre (default the nose of :func:`front_weights`); any
        ``x`` is allowed, so a weight between the axles is a "position" study
    radius : float, m -- turn radius for the lateral overturn speed (> rear tread / 2,
        <= 1e4 m)
    rated_load_factor : float -- a tyre above this times its rated load is ``"overload"``
        (> 0; ``inf``: no limit)
    rear_radius_of_gyration : float, m -- of the rear-wheel ballast (0 ... 10 m)

    Notes
    -----
    The ballast arguments broadcast to at most 10^6 set-ups, with the ranges of
    :func:`~tractorlib.design.ballast.mass_properties`.

    Returns
    -------
    BallastStudy

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> s = ballast_study(load_tractor(), Duty(30e3, 7, drawbar_angle=np.radians(15)),
    ...                   front_mass=[[0.0], [1000.0]], rear_mass=[0.0, 1000.0])
    >>> s.status.shape, np.round(s.tractive_efficiency, 3).tolist()
    ((2, 2), [[0.792, 0.791], [0.773, 0.773]])
    """
    t = _tractor(tractor)
    duty = v.instance("duty", duty, Duty, "a Duty")
    n_gears = len(t.drivetrain.gear_ratios)
    if duty.gear is not None and duty.gear > n_gears:
        raise InputError("duty.gear", duty.gear, f"an integer 1..{n_gears} (this tractor's gears)")
    radius = _radius(t, radius)
    rated_load_factor = _load_factor(rated_load_factor)
    mp = mass_properties(t, front_mass, rear_mass, front_x, front_z, rear_radius_of_gyration)
    shape = mp.mass.shape
    L = t.wheelbase
    inside = (mp.cg_ahead > 0) & (mp.cg_ahead < L)
    l_safe = np.where(inside, mp.cg_ahead, 0.5 * L).ravel()
    weight = (mp.mass * t.gravity).ravel()
    op = _op_duty(t, weight, l_safe, mp.cg_height.ravel(), duty)
    op = {k: a.reshape(shape) for k, a in op.items()}
    status = np.where(
        inside, op["status"], np.where(mp.cg_ahead <= 0, "front_lift", "rear_lift")
    ).astype("<U10")
    ok = status == "ok"
    R_f, R_r = op["R_f"], op["R_r"]
    # steering and eq. 14.21 (with the rear resistance ratio in use)
    share = R_f / (R_f + R_r)
    grid = _TractorGrid(
        t, mp.mass * t.gravity, np.where(inside, mp.cg_ahead, 0.5 * L), mp.cg_height
    )
    rho = np.where(ok, op["rho_r"], 0.05)
    lim = stability_limited_pull(grid, duty.slope, duty.drawbar_angle, rho)
    with np.errstate(divide="ignore", invalid="ignore"):
        stab = np.where(ok, np.asarray(lim.pull) / op["pull"], np.nan)
    # tyres: under the duty (and, reported apart, at rest)
    qf = R_f / t.front.tires / t.front.tire.rated_load
    qr = R_r / t.rear.tires / t.rear.tire.rated_load
    q_rest = np.maximum(
        mp.R_fs / t.front.tires / t.front.tire.rated_load,
        mp.R_rs / t.rear.tires / t.rear.tire.rated_load,
    )
    over = ok & (np.maximum(qf, qr) > rated_load_factor)
    status = np.where(over, "overload", status)
    # rearward overturn, eq. 14.29 at theta = 0: 1/2 I theta'^2 = W h1c (1 - sin(...))
    h1c = np.hypot(mp.chassis_x, mp.chassis_z)
    wc = mp.chassis_mass * t.gravity
    piv = ChassisPivot(
        mp.chassis_mass,
        wc,
        h1c,
        np.arctan2(mp.chassis_z, mp.chassis_x),
        mp.chassis_inertia,
        mp.chassis_inertia + mp.chassis_mass * h1c**2,
    )
    e_top = wc * h1c  # energy with the chassis CG straight above the axle, at rest
    rate = np.sqrt(
        np.maximum(2 * (e_top - piv.energy(0.0, 0.0, duty.slope)), 0.0) / piv.inertia_axle
    )
    # lateral overturn, eq. 14.53
    if t.front_tread is not None and t.rear_tread is not None:
        axis = tipping_axis(L, t.front_tread, t.rear_tread)
        u = overturn_speed_from_geometry(
            np.where(inside, mp.cg_ahead, 0.5 * L),
            t.rear_tread / 2,
            t.r_r + mp.cg_height,
            axis,
            radius,
            t.gravity,
        )
        u = np.where(inside, u, np.nan)
    else:
        u = np.full(shape, np.nan)
    # ride, eq. 14.44, tyre rates at the new static loads
    kf = t.front.tires * t.front.tire.spring_rate(np.maximum(mp.R_fs, 1.0) / t.front.tires)
    kr = t.rear.tires * t.rear.tire.spring_rate(np.maximum(mp.R_rs, 1.0) / t.rear.tires)
    ride = _RideGrid(
        mp.mass,
        mp.pitch_inertia,
        L,
        np.where(inside, mp.cg_ahead, 0.5 * L),
        mp.cg_height,
        mp.cg_height + t.r_r - t.r_f,
        kf,
        kr,
        0.0,
        0.0,
        t.gravity,
    )
    modes = natural_frequencies(ride)
    f = np.where(inside[..., None], modes.frequency, np.nan)
    fm, rm, fx = np.broadcast_arrays(
        np.asarray(front_mass, float),
        np.asarray(rear_mass, float),
        np.asarray(front_weights(0.0, t).x if front_x is None else front_x, float),
    )
    return BallastStudy(
        fm,
        rm,
        fx,
        mp.mass,
        mp.front_share,
        op["gear"],
        op["pull"],
        op["s_r"],
        op["s_f"],
        op["travel_speed"],
        op["drawbar_power"],
        op["tractive_efficiency"],
        op["power_delivery_efficiency"],
        R_f,
        R_r,
        share,
        stab,
        qf,
        qr,
        q_rest,
        np.broadcast_to(rate, shape),
        u,
        f[..., 0],
        f[..., 1],
        status,
        float(radius),
    )


# ------------------------------------------------------------------------ optimum
@result
class OptimumBallast(Result):
    """The best ballast for a duty under constraints (from :func:`optimum_ballast`).

    Attributes
    ----------
    front_mass, rear_mass : float, kg -- the ballast (NaN if ``"infeasible"``)
    objective : str -- what was maximised
    value : float -- its best value
    study : BallastStudy -- the study of that one set-up (0-d arrays)
    binding : dict -- constraint name -> True where relaxing it alone would improve the
        objective (by more than 0.05 %): the constraints that decide the answer
    at_bound : dict -- ``"front_max"``/``"rear_max"``/``"front_min"``/``"rear_min"`` ->
        whether the answer sits on that end of the range searched
    margins : dict -- constraint name -> its margin at the answer (>= 0 is met)
    status : str -- ``"ok"`` or ``"infeasible"`` (no set-up in the range meets them all)
    context : str -- for ``"infeasible"``: which constraints no set-up meets
    evaluations : int -- set-ups evaluated
    """

    _summary = ("status", "front_mass", "rear_mass", "value", "binding")
    _units = {"front_mass": "kg", "rear_mass": "kg"}

    front_mass: float
    rear_mass: float
    objective: str
    value: float
    study: BallastStudy
    binding: dict
    at_bound: dict
    margins: dict
    status: str
    context: str
    evaluations: int

    def _explain(self, word):
        return message(word) + (f" ({self.context})" if self.context else "")


_OBJECTIVES = ("tractive_efficiency", "drawbar_power", "power_delivery_efficiency")
#: Largest grid size ``n`` and number of refinement rounds of :func:`optimum_ballast`.
N_LIMIT, REFINE_LIMIT = 201, 10


def _margins(
    s,
    slip,
    min_front_share,
    rated_load_factor,
    min_stability_ratio,
    min_pitch_rate,
    min_overturn_speed,
):
    m = {
        "slip_min": s.slip - slip[0],
        "slip_max": slip[1] - s.slip,
        "front_share": s.front_share - min_front_share,
        "tyre_load": rated_load_factor - np.maximum(s.front_load_ratio, s.rear_load_ratio),
    }
    if min_stability_ratio is not None:
        m["stability"] = s.stability_ratio - min_stability_ratio
    if min_pitch_rate is not None:
        m["pitch_rate"] = s.critical_pitch_rate - min_pitch_rate
    if min_overturn_speed is not None:
        m["overturn_speed"] = s.overturn_speed - min_overturn_speed
    return m


def optimum_ballast(
    tractor,
    duty,
    front_max=2000.0,
    rear_max=2000.0,
    objective="tractive_efficiency",
    slip=(0.0, 0.2),
    min_front_share=0.2,
    rated_load_factor=1.0,
    min_stability_ratio=None,
    min_pitch_rate=None,
    min_overturn_speed=None,
    radius=7.0,
    front_x=None,
    n=21,
    refine=3,
    front_min=0.0,
    rear_min=0.0,
):
    """Front and rear ballast that maximise an objective under constraints.

    A grid of ``n`` x ``n`` set-ups over ``[front_min, front_max] x [rear_min, rear_max]``
    (:func:`ballast_study`), then ``refine`` rounds of a 9 x 9 grid around the best
    feasible point, each a quarter the size. Every constraint is a margin that must be
    >= 0: slip in ``slip`` (a band, e.g. the 8--15 % often quoted for best tractive
    efficiency), front share under the pull >= ``min_front_share`` (steering), tyre loads
    <= ``rated_load_factor`` x rated, and, if given, eq. 14.21's pull >=
    ``min_stability_ratio`` x the pull, the 14.29 pitch rate >= ``min_pitch_rate`` (rad/s),
    the 14.53 overturn speed on ``radius`` >= ``min_overturn_speed`` (m/s).

    Parameters
    ----------
    tractor : Tractor
    duty : Duty
    front_max, rear_max, front_min, rear_min : float, kg -- the range searched
    objective : str -- ``"tractive_efficiency"``, ``"drawbar_power"`` or
        ``"power_delivery_efficiency"``
    slip : (float, float) -- rear-slip band
    min_front_share, rated_load_factor, min_stability_ratio, min_pitch_rate, min_overturn_speed, radius
        The constraints, as above.
    front_x : float, m, optional -- where the front weights sit (default the nose)
    n, refine : int -- grid size (3 ... 201) and refinement rounds (0 ... 10): at most
        201 x 201 + 10 x 81 set-ups, about a second here

    Notes
    -----
    The masses are single real numbers within +-1e5 kg, the slip band a pair in [0, 1],
    ``min_front_share`` in [0, 1], ``rated_load_factor`` finite and > 0, the other minimums
    >= 0 (or None) and ``radius`` as in :func:`ballast_study`.

    Returns
    -------
    OptimumBallast

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> o = optimum_ballast(load_tractor(), Duty(30e3, 7, drawbar_angle=np.radians(15)))
    >>> o.status, round(o.front_mass), round(o.rear_mass), round(o.value, 4)
    ('ok', 0, 145, 0.7922)
    >>> [k for k, b in o.binding.items() if b]      # none: an interior optimum
    []
    """
    t = _tractor(tractor)
    v.instance("duty", duty, Duty, "a Duty")
    objective = v.choice("objective", objective, _OBJECTIVES)
    lims = {}
    for name, value in (
        ("front_min", front_min),
        ("front_max", front_max),
        ("rear_min", rear_min),
        ("rear_max", rear_max),
    ):
        lims[name] = v.in_range(name, value, -MASS_LIMIT, MASS_LIMIT, "kg", scalar=True)
    front_min, front_max, rear_min, rear_max = lims.values()
    for name, lo, hi in (("front", front_min, front_max), ("rear", rear_min, rear_max)):
        if not hi >= lo:
            raise InputError(f"{name}_max", hi, f">= {name}_min = {lo:g} kg", "kg")
    n = v.integer("n", n, 3, N_LIMIT)
    refine = v.integer("refine", refine, 0, REFINE_LIMIT)
    if not isinstance(slip, (tuple, list)) or len(slip) != 2:
        raise InputError("slip", v._describe(slip), "a (low, high) pair of slips")
    lo_s = v.in_range("slip", slip[0], 0.0, 1.0, scalar=True)
    hi_s = v.in_range("slip", slip[1], lo_s, 1.0, scalar=True)
    slip = (lo_s, hi_s)
    min_front_share = v.in_range("min_front_share", min_front_share, 0.0, 1.0, scalar=True)
    rated_load_factor = v.positive("rated_load_factor", rated_load_factor, scalar=True)
    if min_stability_ratio is not None:
        min_stability_ratio = v.nonnegative("min_stability_ratio", min_stability_ratio, scalar=True)
    if min_pitch_rate is not None:
        min_pitch_rate = v.nonnegative("min_pitch_rate", min_pitch_rate, "rad/s", scalar=True)
    if min_overturn_speed is not None:
        min_overturn_speed = v.nonnegative(
            "min_overturn_speed", min_overturn_speed, "m/s", scalar=True
        )
    radius = _radius(t, radius)
    if front_x is not None:
        front_x = v.in_range("front_x", front_x, -POSITION_LIMIT, POSITION_LIMIT, "m", scalar=True)
    args = (
        slip,
        min_front_share,
        rated_load_factor,
        min_stability_ratio,
        min_pitch_rate,
        min_overturn_speed,
    )
    pts = {"f": [], "r": [], "obj": [], "m": []}

    def run(fm, rm):
        s = ballast_study(tractor, duty, fm, rm, front_x, radius=radius, rated_load_factor=np.inf)
        ok = s.status == "ok"
        obj = np.where(ok, getattr(s, objective), -np.inf).ravel()
        mg = {k: np.where(ok, a, -np.inf).ravel() for k, a in _margins(s, *args).items()}
        pts["f"].append(np.broadcast_to(fm, s.status.shape).ravel())
        pts["r"].append(np.broadcast_to(rm, s.status.shape).ravel())
        pts["obj"].append(obj)
        pts["m"].append(mg)

    def gather():
        f = np.concatenate(pts["f"])
        r = np.concatenate(pts["r"])
        obj = np.concatenate(pts["obj"])
        mg = {k: np.concatenate([d[k] for d in pts["m"]]) for k in pts["m"][0]}
        return f, r, obj, mg

    # coarse grid with one step for both (equal steps share the few distinct weights)
    span = max(front_max - front_min, rear_max - rear_min, 1e-9)
    h = span / (n - 1)
    fg = np.minimum(
        front_min + h * np.arange(int(np.ceil((front_max - front_min) / h)) + 1), front_max
    )
    rg = np.minimum(rear_min + h * np.arange(int(np.ceil((rear_max - rear_min) / h)) + 1), rear_max)
    run(fg[:, None], rg[None, :])
    for _ in range(refine):
        f, r, obj, mg = gather()
        feas = np.all(np.stack([a >= 0 for a in mg.values()]), axis=0) & np.isfinite(obj)
        if not feas.any():
            break
        k = int(np.argmax(np.where(feas, obj, -np.inf)))
        local = h * np.linspace(-1.0, 1.0, 9)
        fl = np.unique(np.clip(f[k] + local, front_min, front_max))
        rl = np.unique(np.clip(r[k] + local, rear_min, rear_max))
        run(fl[:, None], rl[None, :])
        h /= 4.0
    f, r, obj, mg = gather()
    met = {k: a >= 0 for k, a in mg.items()}
    feas = np.all(np.stack(list(met.values())), axis=0) & np.isfinite(obj)
    if not feas.any():
        never = [k for k, a in met.items() if not a.any()] or ["their combination"]
        s = ballast_study(tractor, duty, front_min, rear_min, front_x, radius=radius)
        return OptimumBallast(
            np.nan,
            np.nan,
            objective,
            np.nan,
            s,
            {},
            {},
            {k: np.nan for k in mg},
            "infeasible",
            "no set-up meets " + ", ".join(never),
            int(obj.size),
        )
    k = int(np.argmax(np.where(feas, obj, -np.inf)))
    best = float(obj[k])
    binding = {}
    for name in met:
        others = np.all(np.stack([a for c, a in met.items() if c != name]), axis=0)
        relaxed = np.max(np.where(others & np.isfinite(obj), obj, -np.inf))
        binding[name] = bool(relaxed > best + 5e-4 * abs(best))
    tol = 1e-9 * max(span, 1.0)
    at_bound = {
        "front_min": bool(f[k] <= front_min + tol),
        "front_max": bool(f[k] >= front_max - tol),
        "rear_min": bool(r[k] <= rear_min + tol),
        "rear_max": bool(r[k] >= rear_max - tol),
    }
    s = ballast_study(
        tractor,
        duty,
        float(f[k]),
        float(r[k]),
        front_x,
        radius=radius,
        rated_load_factor=rated_load_factor,
    )
    return OptimumBallast(
        float(f[k]),
        float(r[k]),
        objective,
        best,
        s,
        binding,
        at_bound,
        {c: float(a[k]) for c, a in mg.items()},
        "ok",
        "",
        int(obj.size),
    )
