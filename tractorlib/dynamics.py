"""Simulated runs of the tractor's planar equations of motion (section 14.3, eqs 14.1--14.14).

Section 14.3 writes the equations of motion of the rear wheels and the chassis and leaves
them unsolved; the later sections take them apart (the statics of 14.4--14.5 set every
acceleration to zero, the overturn of 14.6 holds the rear wheels, the ride of 14.7 holds
their speed). This module runs them whole, in the chapter's scenarios, each one call that
returns a :class:`~tractorlib.simulation.Simulation`:

* :func:`constant_pull` -- a steady drawbar pull from a rolling start; it settles at the
  operating point of 14.4--14.5 (:func:`tractorlib.statics.operating_point`);
* :func:`front_lift` -- a pull above the stability limit (14.21) on the high hitch
  :data:`HIGH_HITCH` lifts the front wheels: overturn, or recovery by declutching;
* :func:`post_chained` -- problem 14.8, the wheels chained to a post (14.26--14.29);
* :func:`terrain` -- constant speed over a :class:`~tractorlib.terrain_profiles.Bump` or a
  :class:`~tractorlib.terrain_profiles.RoughProfile` (the ride problem of 14.7);
* :func:`free_vibration` -- bounce and pitch released from rest (14.38--14.45).

The work is shared by three modules, each with one job, whose public names are also
importable from here (``tractorlib.dynamics.PlanarModel`` and so on):

* :mod:`tractorlib.planar` -- :class:`~tractorlib.planar.PlanarModel`: the equations, the
  chapter's forces (tyres, Brixius traction, slip, drive line, drawbar) and the
  integration, with the overturn and tyre-deflection stops;
* :mod:`tractorlib.simulation` -- the result: :class:`~tractorlib.simulation.Simulation`,
  :data:`~tractorlib.simulation.CHANNELS`, :data:`~tractorlib.simulation.CHANNEL_UNITS`;
* :mod:`tractorlib.terrain_profiles` -- the inputs: ground profiles and
  :class:`~tractorlib.terrain_profiles.Implement` draft;
* :mod:`tractorlib.integration` -- the stepping of the solver, its events, and the bounds
  on durations, tolerances and sample counts that keep every run to a few seconds.

Every scenario checks its inputs before it integrates (issue 11's policy, see
:mod:`tractorlib._validate`): an :class:`~tractorlib.errors.InputError` names the
parameter, the value and the valid range stated in each docstring. ``**options`` are the
other keywords of :class:`~tractorlib.planar.PlanarModel`; any other keyword is an error.

Examples
--------
>>> import numpy as np
>>> from tractorlib import load_tractor
>>> t = load_tractor()
>>> run = constant_pull(t, 30e3, gear=7, drawbar_angle=np.radians(15), duration=20)
>>> run.status
'ok'
>>> round(run.final("travel_speed"), 2), round(run.final("R_f") / 1e3, 1)
(1.98, 34.2)
>>> post_chained(t, initial_pitch_rate=1.2).status     # falls back and bottoms its front tyres
'deflection'
"""

from __future__ import annotations

import inspect
import math
from dataclasses import replace

import numpy as np

from . import _validate as v
from .errors import InputError
from .integration import DURATION_RANGE
from .planar import PULL_LIMIT, SPEED_LIMIT, check_ground

# re-exported (the redundant ``as`` marks them so): every ``tractorlib.dynamics.X`` of the
# module before the split keeps working; each is documented once, in its own module
from .planar import PlanarModel as PlanarModel
from .simulation import CHANNEL_UNITS as CHANNEL_UNITS
from .simulation import CHANNELS as CHANNELS
from .simulation import Simulation as Simulation
from .terrain_profiles import Bump as Bump
from .terrain_profiles import Implement as Implement
from .terrain_profiles import RoughProfile as RoughProfile
from .tractor import Hitch, _tractor
from .units import rpm

# the names defined here (the re-exported ones are listed in their own modules)
__all__ = [
    "constant_pull",
    "front_lift",
    "post_chained",
    "terrain",
    "free_vibration",
    "HIGH_HITCH",
    "PITCH_RATE_LIMIT",
    "FREE_VIBRATION_DURATION",
    "TERRAIN_STEPS",
]

#: A hitch point 0.3 m behind and 0.5 m *above* the rear-axle centre (a chain hooked high,
#: e.g. on the top-link bracket): the classic cause of a rearward overturn, and the default
#: of :func:`front_lift`. (At the drawbar heights of problems 14.4--14.5 this tractor runs
#: out of traction before its front wheels lift far, as 14.4(b) shows.)
HIGH_HITCH = Hitch(behind=0.3, below=-0.5)


#: Largest ``|initial_pitch_rate|`` of :func:`post_chained`, rad/s (the book's case: 1.6).
PITCH_RATE_LIMIT = 10.0
#: Longest ``duration`` of :func:`free_vibration`, s (its tight default tolerance makes it
#: the slowest scenario per simulated second).
FREE_VIBRATION_DURATION = 60.0

#: Most solver steps of a :func:`terrain` run (its step resolves the shortest feature,
#: and each costs about six evaluations of the equations of motion).
TERRAIN_STEPS = 10_000

_KEYWORDS = tuple(inspect.signature(PlanarModel).parameters)[1:]


def _options(function, options, taken):
    """Refuse a keyword in ``options`` that :class:`PlanarModel` does not take or that
    ``function`` sets itself (``taken``: names, or one string of them), naming it."""
    taken = taken.split() if isinstance(taken, str) else taken
    free = [k for k in _KEYWORDS if k not in taken]
    for key, value in options.items():
        if key not in free:
            want = f"not passed: {function} takes as options only {', '.join(free)}"
            raise InputError(key, v._describe(value), want)


def _duration(duration, hi=DURATION_RANGE[1]):
    return v.in_range("duration", duration, DURATION_RANGE[0], hi, "s", scalar=True)


def _pull(tractor, drawbar_pull):
    """The pull ``P cos(alpha)`` (N), 0 to :data:`~tractorlib.planar.PULL_LIMIT` W_t."""
    p = v.finite("drawbar_pull", drawbar_pull, "N", scalar=True)
    top = PULL_LIMIT * tractor.weight
    if not 0.0 <= p <= top:
        want = f"0 <= drawbar_pull <= {top:.6g} N ({PULL_LIMIT:g} times the tractor's weight)"
        raise InputError("drawbar_pull", p, want, "N")
    return p


def _start_speed(start_speed):
    if start_speed is None:
        return None
    return v.in_range("start_speed", start_speed, 0.0, SPEED_LIMIT, "m/s", scalar=True)


def _declutch(name, angle, m):
    """A pitch (rad) strictly between 0 and the model's overturn angle, or None."""
    if angle is None:
        return None
    over = m.overturn_angle()
    return v.in_range(name, angle, 0.0, over, "rad", lo_open=True, hi_open=True, scalar=True)


def _ramp(p0, ramp_time):
    def pull(t, speed):
        if ramp_time <= 0 or t >= ramp_time:
            return p0
        u = t / ramp_time
        return p0 * u * u * (3 - 2 * u)

    return pull


def _rolling_start_speed(tractor, ratio):
    """90 % of the no-slip speed (m/s) at the engine's peak-power speed, in gear ``ratio``."""
    eng = tractor.drivetrain.engine
    k = int(np.argmax(np.asarray(eng.torques) * np.asarray(eng.speeds)))
    return 0.9 * eng.speeds[k] / ratio * tractor.r_r


def constant_pull(
    tractor,
    drawbar_pull,
    gear,
    duration=20.0,
    drawbar_angle=0.0,
    slope=0.0,
    cone_index=1750e3,
    cone_index_front=None,
    start_speed=None,
    ramp_time=2.0,
    damping_ratio=0.1,
    tire_model="nonlinear",
    **options,
):
    """Constant drawbar pull from a rolling start, settling to the steady operating point.

    The settled state is the operating point of :func:`tractorlib.statics.operating_point`
    up to the tyres' compliance, which the rigid statics leave out: on its tyres the tractor
    sits pitched nose-up by about 0.6 deg (level) to 0.9 deg (10 deg slope) at 30 kN, which
    moves the moment arms of the weight and the pull. For the homework tractor at 30 kN in
    7th gear the rear slip then differs by 6e-6 (level) to 3.9e-4 (2WD on 10 deg) and the
    travel speed by 6e-6 to 4.6e-4 relative; the reactions by up to 0.5 %. The gap shrinks
    in proportion to the tyre compliance (ten times stiffer tyres: ten times smaller), and
    neither a longer settling time nor a tighter tolerance changes it (see
    ``tests/test_dynamics_steady.py``).

    Parameters
    ----------
    tractor : Tractor -- 2WD or 4WD
    drawbar_pull : float, N -- ``P cos(alpha)``, 0 to 5 tractor weights
        (:data:`~tractorlib.planar.PULL_LIMIT`), reached by a smooth ramp over ``ramp_time``
    gear : int -- 1 to the number of gears
    duration : float, s -- 1e-3 to 600
    drawbar_angle : float, rad -- within +-60 deg
    slope : float, rad -- within +-60 deg
    cone_index, cone_index_front : float, Pa -- 10 kPa to 10 MPa
        (:data:`~tractorlib.planar.CONE_INDEX_RANGE`); the front defaults to ``cone_index``
    start_speed : float, m/s -- initial speed, rolling without slip, 0 to 20; default 90 %
        of the no-slip speed at the engine's peak-power speed
    ramp_time : float, s -- 0 (a step) to 600
    damping_ratio, tire_model, options : passed to :class:`~tractorlib.planar.PlanarModel`
        (``options``: its other keywords, e.g. ``slip_speed``, ``throttle``)

    Returns
    -------
    Simulation -- its final values are the steady state of 14.4--14.5 (above). A run whose
    integration needs more than its work budget (e.g. undamped tyres,
    ``damping_ratio=0``, over minutes) ends ``"undetermined"`` where it stopped
    (:mod:`tractorlib.integration`).

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> run = constant_pull(load_tractor(), 30e3, gear=7, duration=10)
    >>> run.status, round(run.final("s_r"), 3)            # settled rear slip (14.13)
    ('ok', 0.094)
    """
    tractor = _tractor(tractor)
    _options(
        "constant_pull",
        options,
        "gear drawbar_pull drawbar_angle slope cone_index cone_index_front damping_ratio tire_model",
    )
    p0 = _pull(tractor, drawbar_pull)
    duration = _duration(duration)
    ramp_time = v.in_range("ramp_time", ramp_time, 0.0, DURATION_RANGE[1], "s", scalar=True)
    start_speed = _start_speed(start_speed)
    m = PlanarModel(
        tractor,
        gear=gear,
        drawbar_pull=_ramp(p0, ramp_time),
        drawbar_angle=drawbar_angle,
        slope=slope,
        cone_index=cone_index,
        cone_index_front=cone_index_front,
        damping_ratio=damping_ratio,
        tire_model=tire_model,
        **options,
    )
    if start_speed is None:
        start_speed = _rolling_start_speed(tractor, m.G)
    return m.simulate(duration, m.static_state(start_speed))


def front_lift(
    tractor,
    drawbar_pull,
    gear,
    declutch_angle=None,
    duration=10.0,
    hitch=HIGH_HITCH,
    drawbar_angle=0.0,
    slope=0.0,
    cone_index=1750e3,
    ramp_time=1.0,
    start_speed=None,
    damping_ratio=0.1,
    **options,
):
    """A drawbar pull above the stability limit (14.21) lifts the front wheels.

    Without a declutch the tractor may pitch on until it overturns rearward; opening the
    clutch at ``declutch_angle`` lets it fall back. The pull is an implement's draft: it
    acts while the tractor moves forward, so a stalled tractor is not dragged back.

    Parameters
    ----------
    tractor : Tractor
    drawbar_pull : float, N -- ``P cos(alpha)``, 0 to 5 tractor weights, reached by a
        smooth ramp over ``ramp_time`` s
    gear : int
    declutch_angle : float, rad, optional -- open the clutch when the pitch reaches it;
        between 0 and the overturn angle (:meth:`~tractorlib.planar.PlanarModel.overturn_angle`)
    duration : float, s -- 1e-3 to 600
    hitch : Hitch, str or None -- a :class:`~tractorlib.tractor.Hitch`, the name of one in
        the data file, or None for the tractor's own (default :data:`HIGH_HITCH`)
    drawbar_angle, slope : float, rad -- within +-60 deg
    cone_index : float, Pa -- 10 kPa to 10 MPa
    ramp_time : float, s -- 0 to 600
    start_speed : float, m/s -- 0 to 20, default as in :func:`constant_pull`
    damping_ratio, options : passed to :class:`~tractorlib.planar.PlanarModel`

    Returns
    -------
    Simulation -- ``status`` ``"overturn"`` if the chassis CG passed over the rear axle;
    ``events["declutch_time"]`` (s) if the clutch opened

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> front_lift(load_tractor(), 95e3, 3).status
    'overturn'
    """
    tractor = _tractor(tractor)
    _options(
        "front_lift",
        options,
        ("gear", "drawbar_pull", "drawbar_angle", "slope", "cone_index", "damping_ratio"),
    )
    want = "a Hitch, the name of one of the tractor's hitches, or None"
    v.instance("hitch", hitch, (Hitch, str, type(None)), want)
    t = tractor if hitch is None else tractor.with_hitch(hitch)
    p0 = _pull(t, drawbar_pull)
    duration = _duration(duration)
    ramp_time = v.in_range("ramp_time", ramp_time, 0.0, DURATION_RANGE[1], "s", scalar=True)
    start_speed = _start_speed(start_speed)
    m = PlanarModel(
        t,
        gear=gear,
        drawbar_pull=_ramp(p0, ramp_time),
        drawbar_angle=drawbar_angle,
        slope=slope,
        cone_index=cone_index,
        damping_ratio=damping_ratio,
        **options,
    )
    declutch_angle = _declutch("declutch_angle", declutch_angle, m)
    if start_speed is None:
        start_speed = _rolling_start_speed(t, m.G)
    return m.simulate(duration, m.static_state(start_speed), declutch_angle=declutch_angle)


def post_chained(
    tractor,
    engine_speed=2150 * rpm,
    throttle=1.0,
    gear=1,
    slope=math.radians(15),
    declutch_angle=math.radians(20),
    duration=6.0,
    initial_pitch_rate=None,
    damping_ratio=0.1,
    **options,
):
    """Problem 14.8: the rear wheels chained to a post, the axle torque lifts the chassis.

    The rear axle is fixed (``x_w``, ``z_w``) and the wheels cannot turn, so only the chassis
    pitches about the axle (14.26); the clutch opens at ``declutch_angle``. A locked clutch
    would force the engine to turn at ``G_r theta'`` (above high idle for ``theta' > 0.8``
    rad/s in first gear, leaving no torque), so -- as the book does by taking
    ``phi_w' = 0`` -- the engine runs at ``engine_speed`` with the clutch slipping: the
    axle torque is ``eta G_r throttle T_e(engine_speed)``.

    With ``initial_pitch_rate`` the run instead starts at ``declutch_angle`` with the clutch
    already open and that pitch rate: the setting of 14.29. Below the critical rate (about
    1.31 rad/s for the homework tractor on 15 deg) the chassis falls back and lands on its
    front tyres hard enough to drive them to their section height: status ``"deflection"``.

    Parameters
    ----------
    tractor : Tractor
    engine_speed : float, rad/s -- engine speed while the clutch slips (default 2150 rpm),
        0 to high idle
    throttle : float, 0..1
    gear : int
    slope : float, rad -- beta (default 15 deg), within +-60 deg
    declutch_angle : float, rad -- pitch at which the clutch opens (default 20 deg),
        between 0 and the overturn angle on that slope
    duration : float, s -- 1e-3 to 600
    initial_pitch_rate : float, rad/s, optional -- start declutched at ``declutch_angle``;
        within +-10 (:data:`PITCH_RATE_LIMIT`)
    damping_ratio, options : passed to :class:`~tractorlib.planar.PlanarModel`

    Returns
    -------
    Simulation -- ``events["declutch_pitch_rate"]`` is the pitch rate when the clutch
    opened (rad/s); ``status`` is ``"overturn"`` if the chassis went over, ``"deflection"``
    if it fell back onto its front tyres and bottomed them

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> t = load_tractor()
    >>> post_chained(t, initial_pitch_rate=1.6).status    # the book's answer: it overturns
    'overturn'
    >>> run = post_chained(t, initial_pitch_rate=1.2)
    >>> run.status, run.events["deflection_axle"]
    ('deflection', 'front')
    """
    tractor = _tractor(tractor)
    _options(
        "post_chained",
        options,
        ("gear", "slope", "engine_speed", "throttle", "mode", "traction", "damping_ratio"),
    )
    duration = _duration(duration)
    top = tractor.drivetrain.engine.max_speed
    engine_speed = v.in_range("engine_speed", engine_speed, 0.0, top, "rad/s", scalar=True)
    m = PlanarModel(
        tractor,
        gear=gear,
        slope=slope,
        engine_speed=engine_speed,
        throttle=throttle,
        mode="post",
        traction=False,
        damping_ratio=damping_ratio,
        **options,
    )
    declutch_angle = _declutch("declutch_angle", declutch_angle, m)
    if declutch_angle is None:
        raise InputError("declutch_angle", None, f"0 < declutch_angle < {m.overturn_angle():g} rad")
    # starts at rest at theta = 0 with the front tyres at their level-ground deflection; the
    # effective slope (the wheels sunk at the rear) is felt only through gravity's direction
    y0 = m.static_state()
    if initial_pitch_rate is not None:
        lim = PITCH_RATE_LIMIT
        rate = v.in_range("initial_pitch_rate", initial_pitch_rate, -lim, lim, "rad/s", scalar=True)
        y0[2] = y0[3] = declutch_angle
        y0[4] = rate
        m.clutch = False
        run = m.simulate(duration, y0, method="LSODA", rtol=1e-9)
        events = {**run.events, "declutch_pitch_rate": rate}
        return replace(run, events={**events, "declutch_time": 0.0})
    return m.simulate(duration, y0, declutch_angle=declutch_angle, rtol=1e-9)


def terrain(
    tractor, speed, profile, duration=10.0, damping_ratio=0.1, tire_model="nonlinear", **options
):
    """Travel over a bump or a rough field profile at constant speed (section 14.7).

    The drive line holds the wheel speed and no force acts along the ground (the
    assumptions of 14.30--14.31), so the tractor CG keeps ``speed`` while it bounces and
    pitches on its tyres. The time step is limited to 1/8 of the time to cross the shortest
    feature (``Bump.length``, ``RoughProfile.shortest``; 0.01 s for other profiles).

    Parameters
    ----------
    tractor : Tractor
    speed : float, m/s -- 0 to 20
    profile : callable -- a :class:`~tractorlib.terrain_profiles.Bump`, a
        :class:`~tractorlib.terrain_profiles.RoughProfile` or any
        ``f(x) -> (z_g, dz_g/dx)`` (m, book convention: downward positive) giving two
        finite numbers
    duration : float, s -- 1e-3 to 600, and at most :data:`TERRAIN_STEPS` (10 000) time
        steps: e.g. 208 s over the default rough field at 3 m/s, 15 s over a 0.3 m bump at
        2.5 m/s
    damping_ratio, tire_model, options : passed to :class:`~tractorlib.planar.PlanarModel`

    Returns
    -------
    Simulation -- in mode ``"ride"``

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> t = load_tractor()                  # the bump 0.3 m ahead of the front wheels
    >>> run = terrain(t, 2.0, Bump(start=t.wheelbase + 0.3, length=0.5, height=0.05), 3.0)
    >>> run.status, round(run["R_f"].max() / 1e3), round(run["R_r"].max() / 1e3)  # kN
    ('ok', 73, 118)
    """
    tractor = _tractor(tractor)
    _options("terrain", options, ("ground", "mode", "traction", "damping_ratio", "tire_model"))
    speed = v.in_range("speed", speed, 0.0, SPEED_LIMIT, "m/s", scalar=True)
    check_ground("profile", profile)
    duration = _duration(duration)
    # the step must resolve the shortest ground feature, or the solver may step over it
    feature = getattr(profile, "length", getattr(profile, "shortest", None))
    feature = feature if isinstance(feature, float) and feature > 0 else None
    max_step = 0.01 if feature is None or speed == 0 else min(0.05, feature / speed / 8)
    if duration > TERRAIN_STEPS * max_step:
        most = TERRAIN_STEPS * max_step
        raise InputError(
            "duration",
            duration,
            f"<= {most:.4g} s at this speed over this profile ({TERRAIN_STEPS} steps of "
            f"{max_step:.3g} s, 1/8 of the time to cross its shortest feature)",
            "s",
        )
    m = PlanarModel(
        tractor,
        ground=profile,
        mode="ride",
        traction=False,
        damping_ratio=damping_ratio,
        tire_model=tire_model,
        **options,
    )
    return m.simulate(duration, m.static_state(speed), stop_at_overturn=False, max_step=max_step)


def free_vibration(
    tractor,
    bounce=0.0,
    pitch=0.0,
    duration=10.0,
    damping_ratio=0.0,
    tire_model="nonlinear",
    mode="ride",
    method="DOP853",
    rtol=1e-10,
    **options,
):
    """Free bounce--pitch vibration about the static attitude (the setting of 14.38--14.45).

    No traction and no drawbar; by default no damping, so the run shows the natural
    frequencies of 14.44 (and their nonlinear change with amplitude).

    Parameters
    ----------
    tractor : Tractor
    bounce : float, m -- initial bounce, downward; within +- the rear tyres' section height
    pitch : float, rad -- initial pitch, nose-up; within +- the angle that moves the front
        axle by the front tyres' section height, ``atan(h_f / wheelbase)``
    duration : float, s -- 1e-3 to 60 (:data:`FREE_VIBRATION_DURATION`)
    mode : {"ride", "free"} -- passed to :class:`~tractorlib.planar.PlanarModel`
    damping_ratio, tire_model, options : passed to :class:`~tractorlib.planar.PlanarModel`
    method, rtol : the solver (one of :data:`tractorlib.integration.METHODS`) and its
        relative tolerance, 1e-12 to 1e-2 (default DOP853 at 1e-10); an implicit or low-order
        solver at a tight tolerance may spend the work budget and end ``"undetermined"``

    Returns
    -------
    Simulation

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> run = free_vibration(load_tractor(), bounce=0.01, duration=2.0)
    >>> z = run["z_w"]
    >>> run.status, round(float(z.max() - z.min()) * 1e3, 1)   # rear axle, mm peak to peak
    ('ok', 24.2)
    """
    tractor = _tractor(tractor)
    _options("free_vibration", options, ("mode", "traction", "damping_ratio", "tire_model"))
    mode = v.choice("mode", mode, ("ride", "free"))
    duration = _duration(duration, FREE_VIBRATION_DURATION)
    h_r = tractor.rear.tire.section_height
    bounce = v.in_range("bounce", bounce, -h_r, h_r, "m", scalar=True)
    tilt = math.atan(tractor.front.tire.section_height / tractor.wheelbase)
    pitch = v.in_range("pitch", pitch, -tilt, tilt, "rad", scalar=True)
    m = PlanarModel(
        tractor,
        mode=mode,
        traction=False,
        damping_ratio=damping_ratio,
        tire_model=tire_model,
        **options,
    )
    y0 = m.static_state()
    y0[1] += bounce
    y0[2] += pitch
    atol = np.full(y0.size, 1e-12)
    return m.simulate(duration, y0, method=method, rtol=rtol, atol=atol, stop_at_overturn=False)
