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
  :class:`~tractorlib.terrain_profiles.Implement` draft.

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

import math
from dataclasses import replace

import numpy as np

from . import _validate as v

# re-exported (the redundant ``as`` marks them so): every ``tractorlib.dynamics.X`` of the
# module before the split keeps working; each is documented once, in its own module
from .planar import PlanarModel as PlanarModel
from .simulation import CHANNEL_UNITS as CHANNEL_UNITS
from .simulation import CHANNELS as CHANNELS
from .simulation import Simulation as Simulation
from .terrain_profiles import Bump as Bump
from .terrain_profiles import Implement as Implement
from .terrain_profiles import RoughProfile as RoughProfile
from .tractor import Hitch
from .units import rpm

# the names defined here (the re-exported ones are listed in their own modules)
__all__ = ["constant_pull", "front_lift", "post_chained", "terrain", "free_vibration", "HIGH_HITCH"]

#: A hitch point 0.3 m behind and 0.5 m *above* the rear-axle centre (a chain hooked high,
#: e.g. on the top-link bracket): the classic cause of a rearward overturn, and the default
#: of :func:`front_lift`. (At the drawbar heights of problems 14.4--14.5 this tractor runs
#: out of traction before its front wheels lift far, as 14.4(b) shows.)
HIGH_HITCH = Hitch(behind=0.3, below=-0.5)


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

    Parameters
    ----------
    tractor : Tractor -- 2WD or 4WD
    drawbar_pull : float, N -- ``P cos(alpha)``, reached by a smooth ramp over ``ramp_time`` s
    gear : int
    duration : float, s
    drawbar_angle, slope : float, rad
    cone_index, cone_index_front : float, Pa
    start_speed : float, m/s -- initial speed, rolling without slip; default 90 % of the
        no-slip speed at the engine's peak-power speed
    damping_ratio, tire_model, options : passed to :class:`~tractorlib.planar.PlanarModel`

    Returns
    -------
    Simulation -- its final values are the steady state of 14.4--14.5

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> run = constant_pull(load_tractor(), 30e3, gear=7, duration=10)
    >>> run.status, round(run.final("s_r"), 3)            # settled rear slip (14.13)
    ('ok', 0.094)
    """
    v.nonnegative("drawbar_pull", drawbar_pull, "N")
    m = PlanarModel(
        tractor,
        gear=gear,
        drawbar_pull=_ramp(drawbar_pull, ramp_time),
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
    y0 = m.static_state(v.nonnegative("start_speed", start_speed, "m/s"))
    return m.simulate(duration, y0)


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
    drawbar_pull : float, N -- ``P cos(alpha)``, reached by a smooth ramp over ``ramp_time`` s
    gear : int
    declutch_angle : float, rad, optional -- open the clutch when the pitch reaches it
    duration : float, s
    hitch : Hitch, str or None -- a :class:`~tractorlib.tractor.Hitch`, the name of one in
        the data file, or None for the tractor's own (default :data:`HIGH_HITCH`)
    drawbar_angle, slope : float, rad
    cone_index : float, Pa
    ramp_time : float, s
    start_speed : float, m/s -- default as in :func:`constant_pull`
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
    t = tractor if hitch is None else tractor.with_hitch(hitch)
    m = PlanarModel(
        t,
        gear=gear,
        drawbar_pull=_ramp(v.nonnegative("drawbar_pull", drawbar_pull, "N"), ramp_time),
        drawbar_angle=drawbar_angle,
        slope=slope,
        cone_index=cone_index,
        damping_ratio=damping_ratio,
        **options,
    )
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
    engine_speed : float, rad/s -- engine speed while the clutch slips (default 2150 rpm)
    throttle : float, 0..1
    gear : int
    slope : float, rad -- beta (default 15 deg)
    declutch_angle : float, rad -- pitch at which the clutch opens (default 20 deg)
    duration : float, s
    initial_pitch_rate : float, rad/s, optional -- start declutched at ``declutch_angle``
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
    # starts at rest at theta = 0 with the front tyres at their level-ground deflection; the
    # effective slope (the wheels sunk at the rear) is felt only through gravity's direction
    y0 = m.static_state()
    if initial_pitch_rate is not None:
        y0[2] = y0[3] = declutch_angle
        y0[4] = v.finite("initial_pitch_rate", initial_pitch_rate, "rad/s")
        m.clutch = False
        run = m.simulate(duration, y0, method="LSODA", rtol=1e-9)
        events = {**run.events, "declutch_pitch_rate": float(initial_pitch_rate)}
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
    speed : float, m/s
    profile : callable -- a :class:`~tractorlib.terrain_profiles.Bump`, a
        :class:`~tractorlib.terrain_profiles.RoughProfile` or any
        ``f(x) -> (z_g, dz_g/dx)`` (m, book convention: downward positive)
    duration : float, s
    damping_ratio, tire_model, options : passed to :class:`~tractorlib.planar.PlanarModel`

    Returns
    -------
    Simulation -- in mode ``"ride"``

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> run = terrain(load_tractor(), 2.0, Bump(start=1.0, length=0.5, height=0.05), 3.0)
    >>> run.status, round(run["R_f"].max() / 1e3)           # kN, static 44.7 kN
    ('ok', 64)
    """
    speed = v.nonnegative("speed", speed, "m/s")
    m = PlanarModel(
        tractor,
        ground=profile,
        mode="ride",
        traction=False,
        damping_ratio=damping_ratio,
        tire_model=tire_model,
        **options,
    )
    # the step must resolve the shortest ground feature, or the solver may step over it
    feature = getattr(profile, "length", getattr(profile, "shortest", None))
    max_step = 0.01 if feature is None or speed == 0 else min(0.05, feature / speed / 8)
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
    bounce : float, m -- initial bounce, downward
    pitch : float, rad -- initial pitch, nose-up
    duration : float, s
    damping_ratio, tire_model, mode, options : passed to
        :class:`~tractorlib.planar.PlanarModel`
    method, rtol : passed to :func:`scipy.integrate.solve_ivp`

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
