"""The planar equations of motion of the tractor (section 14.3, eqs 14.1--14.14).

The chapter writes the Newton--Euler equations of the rear wheels (14.1--14.4) and of the
chassis (14.5--14.7), ties them together with the axle constraint (14.8--14.9) and notes
that they are hard to solve by hand. :class:`PlanarModel` integrates them numerically with
:func:`scipy.integrate.solve_ivp` (LSODA by default: the slip and engine-curve terms
make the wheel-spin equation stiff). It is small on purpose: every force of the chapter
is a line or two of ``PlanarModel._eval``, and :meth:`PlanarModel.forces` reports them all.
The ready-made runs (constant pull, front lift, chained post, terrain, free vibration) are
in :mod:`tractorlib.dynamics`; a run's result is a :class:`~tractorlib.simulation.Simulation`.

Bodies and coordinates
----------------------
Two rigid bodies: the **chassis** (everything but the rear wheels; ``tractor.chassis``,
problem 14.3) and the **rear wheels** (``rear_wheel_mass``, ``rear_wheel_inertia``), joined
at the rear axle. The generalised coordinates are

* ``x_w`` -- rear-axle centre along the ground, forward (m);
* ``z_w`` -- rear-axle centre normal to the ground, **downward** (m; the book's Z);
* ``theta`` -- chassis pitch from the book's reference attitude, nose-up (rad);
* ``phi_w`` -- rear-wheel angle *relative to the chassis*, forward rolling (rad).

With a driven front axle (``tractor.front.driven``, problem 14.7) a fifth coordinate,
the front-wheel angle relative to the chassis ``phi_wf``, is reported. The mechanical
drive of eq. 14.20 fixes it to the rear wheel, ``phi_wf' = (G_r/G_f) phi_w'``, so it is a
kinematic coordinate, not an independent degree of freedom (an optional front-wheel spin
inertia, which the data file does not give, enters the mass matrix through that ratio).
In 2WD the front wheels' rotation is neglected (chapter assumption 3).

The chassis-CG position follows from the axle constraint (14.8--14.9),
``x_c = x_w + h1c cos(theta1c + theta)``, ``z_c = z_w - h1c sin(theta1c + theta)``.
The equations of motion are Lagrange's equations for these coordinates; written out
they are the book's 14.1--14.7 with the bearing forces ``H_r``, ``V_r`` eliminated.

Forces (all from the chapter)
-----------------------------
* **Gravity** on a slope ``beta``: ``W sin(beta)`` rearward, ``W cos(beta)`` into the
  ground, on the chassis CG and on the rear axle.
* **Tyres.** Each axle is a vertical spring in parallel with a damper between the axle
  centre and the ground point below it (Fig. 14.7). The spring is the tyre's own
  load--deflection law (default; any :class:`~tractorlib.deflection_law.DeflectionLaw`, its
  load at a deflection from :meth:`~tractorlib.traction.AxleTires.load_at`) or its
  linearisation at the static load (``tire.spring_rate``, ``tire_model="linear"``). The
  undeflected radius is placed so that the static equilibrium on level ground has the
  axle centres at the rolling radii -- the attitude the statics of 14.4 and the ride model
  of 14.7 call ``theta = 0``. The tyre force can only push: it is ``max(0, spring +
  damper)`` and zero once the tyre leaves the ground. The damping rate of an axle is
  ``C = 2 zeta sqrt(K R_s / g)`` (``damping_ratio`` zeta; the chapter gives no value).
  A tyre deflected to its section height has its rim on the ground, outside the model:
  the run stops there with status ``"deflection"`` (the law is never capped).
* **Traction** (Brixius, eqs 14.20 and 14.22, per single tyre times the number of tyres):
  the normal reaction ``R`` and the motion resistance ``TF = rho R`` act through the wheel
  centre (the 4WD force system of 14.20, exact because ``TF r = R e``); the gross traction
  ``F = mu_g R`` acts a rolling radius below it and its moment ``F r`` loads the wheel (14.4).
  The mobility number uses the tyre's current load and its deflection law; spring,
  energy and traction all come from :class:`~tractorlib.traction.AxleTires`, the tyre
  model the statics use.
* **Slip** (14.13) is ``s = (r omega - v)/max(|r omega|, |v|, v_eps)`` with ``omega`` the
  wheel's absolute spin and ``v`` the axle's forward speed. Above the regularisation
  speed ``v_eps`` (``slip_speed``, default 0.02 m/s) this is exactly 14.13 when driving
  and the usual braking slip ``r omega / v - 1`` when braking; below it the slip -- and so
  the traction -- goes smoothly to zero with the slip velocity instead of dividing by zero.
  (14.13 divides by the wheel speed relative to the chassis; the two agree whenever
  ``theta' = 0``, in particular at every steady state.) For negative slip the
  slip-dependent parts of the Brixius relations are mirrored (``mu_g - mu0`` odd,
  ``rho`` even in ``s``), and ``TF`` always opposes the axle's travel.
* **Drive line** (14.14): ``T_r = eta G_r T_e`` with ``T_e`` the full-throttle curve
  (times ``throttle``) at the engine speed ``G_r phi_w'``; zero when declutched. For 4WD
  the same engine work drives both axles (14.23): the generalised force on ``phi_w`` is
  ``eta G_r T_e - F_r r_r - (G_r/G_f) F_f r_f``. Engine and drive-line inertia are not in
  the data and are neglected.
* **Drawbar** ``P`` at the hitch, at ``drawbar_angle`` alpha toward the ground (14.5--14.7);
  it is a given pull ``P cos(alpha)`` that acts while the tractor moves forward (an
  implement's draft; it fades to zero below ``slip_speed`` so a stopped tractor is not
  dragged backward), optionally a function of time and speed.

Steady state versus the rigid statics
-------------------------------------
At a steady pull the simulation settles where 14.20 balances, with one difference the
statics leave out: on its tyres the tractor pitches nose-up under the pull (rear tyres
compress, front tyres extend; about 0.6 deg at 30 kN for the homework tractor, 0.9 deg on
a 10 deg slope), which moves the weight's and the drawbar's moment arms a little. The
reactions then differ from :func:`tractorlib.statics.operating_point` by up to 0.3 % on
level ground (0.5 % on a 10 deg slope). The slip and the travel speed agree to 1e-5 on
level ground; for the 2WD tractor on 10 deg the settled rear slip is 3.9e-4 lower and
the speed 4.6e-4 higher (relative), because the rear axle carries more of the load.
The gap is this compliance, not numerics: it is proportional to the tyres' compliance and
unchanged by a longer run or a tighter tolerance (``tests/test_dynamics_steady.py``).

Constraint modes (``PlanarModel.mode``)
---------------------------------------
``"free"``
    all four coordinates free (the general case).
``"ride"``
    the rear wheels turn at a constant speed relative to the chassis (``phi_w'' = 0``,
    assumption of section 14.7: the drive line holds the wheel speed). With traction and
    drawbar off, nothing acts along the ground, so the tractor CG travels at constant speed
    and the model is the nonlinear parent of 14.30--14.35.
``"post"``
    problem 14.8: the rear wheels are held (``x_w``, ``z_w`` fixed, wheels cannot turn) and
    only the chassis pitches about the axle (14.26).

Examples
--------
>>> from tractorlib import load_tractor
>>> m = PlanarModel(load_tractor(), gear=7, drawbar_pull=20e3)
>>> run = m.simulate(10.0, m.static_state(speed=1.5))
>>> run.status, round(run.final("travel_speed"), 2)     # m/s, speed under a 20 kN pull
('ok', 2.06)
"""

from __future__ import annotations

import math

import numpy as np

from . import _validate as v
from ._planar_system import PlanarSystem
from .errors import InputError
from .integration import NonFiniteInput, integrate
from .traction import AxleTires
from .tractor import _tractor

__all__ = ["PlanarModel", "CONE_INDEX_RANGE", "PULL_LIMIT", "SPEED_LIMIT"]

#: Valid cone index of the simulated soil, Pa (10 kPa, a swamp, to 10 MPa, a hard road).
CONE_INDEX_RANGE = (10e3, 10e6)
#: Largest drawbar pull ``P cos(alpha)`` of a simulation, in tractor weights ``W_t``.
PULL_LIMIT = 5.0
#: Largest travel speed of a simulation's start or of a ride run, m/s (72 km/h).
SPEED_LIMIT = 20.0


def check_ground(name, ground):
    """``ground`` if it is a callable ``ground(x) -> (z_g, dz_g/dx)`` giving two finite
    numbers at x = 0 and x = 1 m, and two arrays for an array of positions (the tyre checks
    and the drawings call it so), else an :class:`~tractorlib.errors.InputError` naming
    ``name``."""
    want = "a callable ground(x) -> (z_g, dz_g/dx) of two finite numbers (m, -)"
    if not callable(ground):
        raise InputError(name, v._describe(ground), want)
    for x in (0.0, 1.0, np.array([0.0, 1.0])):
        try:
            z, dz = ground(x)
            ok = all(not v._not_a_number(a) and np.shape(a) in ((), np.shape(x)) for a in (z, dz))
            ok = ok and bool(np.all(np.isfinite(z)) and np.all(np.isfinite(dz)))
        except (TypeError, ValueError, ArithmeticError):
            ok = False
        if not ok:
            at = f"x = {x:g} m" if np.ndim(x) == 0 else "an array x, elementwise"
            raise InputError(name, v._describe(ground), f"{want} (at {at})")
    return ground


def _check_pull(pull, limit):
    """``pull`` (a number, or a callable ``f(t, speed)``) checked: 0 to ``limit`` N."""
    want = f"0..{limit:.4g} N ({PULL_LIMIT:g} W_t)"
    if not callable(pull):
        return v.in_range("drawbar_pull", pull, 0.0, limit, "N", scalar=True)
    for t, speed in ((0.0, 0.0), (0.0, 1.0), (10.0, 5.0)):
        try:
            out = pull(t, speed)
            ok = not v._not_a_number(out) and np.ndim(out) == 0 and 0.0 <= float(out) <= limit
        except (TypeError, ValueError, ArithmeticError):
            ok = False
        if not ok:
            shown = v._describe(pull)
            raise InputError("drawbar_pull", shown, f"a number or a callable f(t, speed) of {want}")
    return pull


def _flat(x):
    return 0.0, 0.0


def _clip(x, lo, hi):
    return lo if x < lo else hi if x > hi else x


class _TyreAxle:
    """Spring, damper and Brixius traction of one axle, all from the one tyre model
    (:class:`tractorlib.traction.AxleTires`, its plain-float methods for speed)."""

    def __init__(self, axle, static_load, radius, gravity, damping_ratio, model, cone_index):
        tyres = AxleTires(axle, cone_index)
        self.tyres = tyres
        self.n = tyres.tires
        w_s = static_load / self.n
        self.delta_s = tyres.deflection(w_s)  # per tyre static deflection
        self.K = self.n * tyres.spring_rate(w_s)  # axle rate at static load
        self.R_s = static_load
        self.free_radius = radius + self.delta_s  # static attitude: axle at r
        self.radius = radius
        self.h = tyres.section_height  # the run stops where a deflection reaches it
        self.C = 2.0 * damping_ratio * math.sqrt(self.K * static_load / gravity)
        self.linear = model == "linear"
        self.delta0 = self.delta_s - self.R_s / self.K  # linear spring's zero-load point
        self._load_at = tyres.load_at
        # (F, TF) for normal reaction R, slip and travel direction (-1..1), driven or not
        self.traction = tyres.traction

    def energy(self, delta):
        """Potential energy stored in the axle's springs (J)."""
        if self.linear:
            d = max(0.0, delta - self.delta0)
            return 0.5 * self.K * d * d
        if delta <= 0.0:
            return 0.0
        return self.n * self.tyres.energy(delta)

    def normal(self, delta, rate, damped=True):
        """Normal force of the axle (N), >= 0: spring at the per-tyre deflection ``delta``
        (m; the tyre law's load, or its linearisation) plus damper at ``rate`` (m/s)."""
        if self.linear:
            if delta <= self.delta0:
                return 0.0
            f = self.R_s + self.K * (delta - self.delta_s)
        else:
            if delta <= 0.0:
                return 0.0
            f = self.n * self._load_at(delta)
        if damped:
            f += self.C * rate
        return f if f > 0.0 else 0.0


def _slip(r_omega, speed, eps):
    den = max(abs(r_omega), abs(speed), eps)
    return _clip((r_omega - speed) / den, -1.0, 1.0)


class PlanarModel(PlanarSystem):
    """The tractor's planar equations of motion (14.1--14.14) with the chapter's forces.

    Parameters
    ----------
    tractor : Tractor -- 2WD or 4WD from ``tractor.front.driven``
    gear : int -- drive gear (ratio ``G_r``), default 1
    drawbar_pull : float or callable, N -- ``P cos(alpha)``, 0 to :data:`PULL_LIMIT` (5)
        tractor weights; a callable ``f(t, speed)`` returns it as a function of time (s)
        and travel speed (m/s), checked at three points when the model is built
    drawbar_angle : float, rad -- alpha, toward the ground, within +-60 deg
    slope : float, rad -- beta, uphill positive, within +-60 deg
    cone_index, cone_index_front : float, Pa -- soil, 10 kPa to 10 MPa
        (:data:`CONE_INDEX_RANGE`; the front defaults to the rear value)
    tire_model : {"nonlinear", "linear"} -- tyre spring law (see module notes)
    damping_ratio : float -- zeta of the tyre dampers, 0 (none) to 2
    traction : bool -- include F and TF (False: frictionless, e.g. for ride or energy checks)
    throttle : float, 0..1 -- fraction of the full-throttle torque
    clutch : bool -- clutch engaged at the start
    engine_speed : float or None, rad/s -- if given (0 to high idle), the clutch slips and
        the engine runs at this speed, so the axle receives ``eta G_r T_e(engine_speed)``
        whatever the wheel speed (problem 14.8; see :func:`post_chained`)
    ground : callable or None -- ``ground(x) -> (z_g, dz_g/dx)``, book convention (down +),
        two finite numbers
    mode : {"free", "ride", "post"} -- constraint set (module notes)
    slip_speed : float, m/s -- slip regularisation speed v_eps, 1e-3 to 1
    front_wheel_inertia : float, kg m^2 -- spin inertia of all front wheels (4WD only),
        0 to 1e4

    Attributes
    ----------
    tractor : Tractor -- the tractor modelled
    mode : str -- the constraint mode
    clutch : bool -- clutch engaged (``simulate`` may open it, and restores it at the end)
    rear, front : the axles' tyre spring, damper and traction (from
        :class:`~tractorlib.traction.AxleTires`)

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> m = PlanarModel(load_tractor(), gear=7)
    >>> y = m.static_state(speed=1.0)
    >>> f = m.forces(0.0, y)
    >>> round(f["R_f"]), round(f["R_r"])      # level, no pull: the static axle loads, N
    (44686, 55218)
    """

    def __init__(
        self,
        tractor,
        gear=1,
        drawbar_pull=0.0,
        drawbar_angle=0.0,
        slope=0.0,
        cone_index=1750e3,
        cone_index_front=None,
        tire_model="nonlinear",
        damping_ratio=0.1,
        traction=True,
        throttle=1.0,
        clutch=True,
        engine_speed=None,
        ground=None,
        mode="free",
        slip_speed=0.02,
        front_wheel_inertia=0.0,
    ):
        t = _tractor(tractor)
        self.tractor = t
        self.G = t.drivetrain.ratio(gear)
        self.gear = gear
        self.eta = t.drivetrain.efficiency
        self.four = bool(t.front.driven and t.rear.driven)
        self.rho = 1.0 / t.drivetrain.front_to_rear_ratio if self.four else 0.0
        p = _check_pull(drawbar_pull, PULL_LIMIT * t.weight)
        self.pull = p if callable(p) else (lambda tt, vv, p0=p: p0)
        lim = v.DRAWBAR_ANGLE_LIMIT
        self.alpha = v.in_range("drawbar_angle", drawbar_angle, -lim, lim, "rad", scalar=True)
        self.beta = v.in_range("slope", slope, -math.pi / 3, math.pi / 3, "rad", scalar=True)
        ci = v.in_range("cone_index", cone_index, *CONE_INDEX_RANGE, "Pa", scalar=True)
        cif = (
            ci
            if cone_index_front is None
            else v.in_range(
                "cone_index_front", cone_index_front, *CONE_INDEX_RANGE, "Pa", scalar=True
            )
        )
        self.tire_model = v.choice("tire_model", tire_model, ("nonlinear", "linear"))
        self.zeta = v.in_range("damping_ratio", damping_ratio, 0.0, 2.0, scalar=True)
        self.traction_on = v.flag("traction", traction)
        self.throttle = v.in_range("throttle", throttle, 0.0, 1.0, scalar=True)
        self.clutch = v.flag("clutch", clutch)
        eng = t.drivetrain.engine
        self.engine_speed = (
            None
            if engine_speed is None
            else v.in_range("engine_speed", engine_speed, 0.0, eng.max_speed, "rad/s", scalar=True)
        )
        self.ground = _flat if ground is None else check_ground("ground", ground)
        self.mode = v.choice("mode", mode, ("free", "ride", "post"))
        self.v_eps = v.in_range("slip_speed", slip_speed, 1e-3, 1.0, "m/s", scalar=True)
        inertia = v.in_range(
            "front_wheel_inertia", front_wheel_inertia, 0.0, 1e4, "kg m^2", scalar=True
        )
        self.I_f = inertia if self.four else 0.0

        g = t.gravity
        ch = t.chassis
        self.m_c, self.a_c, self.b_c, self.I_c = ch.mass, ch.x, ch.z, ch.inertia
        self.m_w, self.I_w = t.rear_wheel_mass, t.rear_wheel_inertia
        self.m_t = self.m_c + self.m_w
        self.W_c, self.W_w = self.m_c * g, self.m_w * g
        self.h1c2 = self.a_c**2 + self.b_c**2
        self.theta1c = math.atan2(self.b_c, self.a_c)
        self.r_r, self.r_f = t.r_r, t.r_f
        # body-frame points (forward, up) relative to the rear-axle centre at theta = 0
        self.front_pt = (t.wheelbase, -(t.r_r - t.r_f))
        self.hitch_pt = (-t.hitch.behind, -t.hitch.below)
        R_fs, R_rs = t.static_axle_loads
        self.rear = _TyreAxle(t.rear, R_rs, t.r_r, g, self.zeta, tire_model, ci)
        self.front = _TyreAxle(t.front, R_fs, t.r_f, g, self.zeta, tire_model, cif)
        # constraint matrices: q' = B u + c
        if mode == "free":
            self.B = np.eye(4)
        elif mode == "ride":
            self.B = np.eye(4)[:, :3]
        else:
            self.B = np.array([[0.0], [0.0], [1.0], [1.0]])
        self.nu = self.B.shape[1]
        self.c = np.zeros(4)
        self._sb, self._cb = math.sin(self.beta), math.cos(self.beta)
        self._sa, self._ca = math.sin(self.alpha), math.cos(self.alpha)
        self._eng_speeds, self._eng_torques = eng.speeds, eng.torques
        If, r = self.I_f, self.rho
        self._J = self.I_c + self.m_c * self.h1c2 + self.I_w
        self._K = -self.I_w - r * If
        self._N = self.I_w + r * r * If

    # -- geometry ---------------------------------------------------------------------
    @staticmethod
    def _offset(pt, cth, sth):
        a, b = pt
        return a * cth - b * sth, -(a * sth + b * cth)  # (dX forward, dZ downward)

    def _qdot(self, y):
        return self.B @ y[4 : 4 + self.nu] + self.c

    def static_state(self, speed=0.0):
        """State at the static attitude (theta = 0, axles at the rolling radii), moving at
        ``speed`` (m/s, ``|speed| <=`` :data:`SPEED_LIMIT`) with rolling (slip-free) rear
        wheels. In mode ``"ride"`` it also sets the wheel speed the drive line holds."""
        speed = v.in_range("speed", speed, -SPEED_LIMIT, SPEED_LIMIT, "m/s", scalar=True)
        y = np.zeros(4 + self.nu)
        y[1] = -self.r_r
        qd = np.array([speed, 0.0, 0.0, speed / self.r_r])
        if self.mode == "ride":
            self.c = np.array([0.0, 0.0, 0.0, speed / self.r_r])
            y[4:] = qd[:3]
        elif self.mode == "free":
            y[4:] = qd
        return y

    # -- forces -----------------------------------------------------------------------
    def _velocities(self, yl):
        if self.mode == "free":
            return yl[4], yl[5], yl[6], yl[7]
        if self.mode == "ride":
            return yl[4], yl[5], yl[6], self.c[3]
        return 0.0, 0.0, yl[4], yl[4]

    def _eval(self, t, yl, full):
        """Generalised forces Q (with the velocity terms) and the mass-matrix entries;
        with ``full`` also the channel values. Plain float arithmetic, for speed."""
        x, z, th, ph = yl[0], yl[1], yl[2], yl[3]
        xd, zd, thd, phd = self._velocities(yl)
        cth, sth = math.cos(th), math.sin(th)
        ac, bc = self.a_c, self.b_c
        dXc, dZc = ac * cth - bc * sth, -(ac * sth + bc * cth)
        af, bf = self.front_pt
        dXf, dZf = af * cth - bf * sth, -(af * sth + bf * cth)
        ah, bh = self.hitch_pt
        dXh, dZh = ah * cth - bh * sth, -(ah * sth + bh * cth)
        # gravity on the chassis CG and on the rear axle
        gx, gz = -self._sb, self._cb
        Wc, Ww = self.W_c, self.W_w
        Q0 = (Wc + Ww) * gx
        Q1 = (Wc + Ww) * gz
        Q2 = Wc * (gx * dZc - gz * dXc)
        Q3 = 0.0
        # tyre normal forces: vertical spring-damper below each axle centre
        rear, front = self.rear, self.front
        zg_r, sl_r = self.ground(x)
        Xfd, Zfd = xd + dZf * thd, zd - dXf * thd
        zg_f, sl_f = self.ground(x + dXf)
        if not (math.isfinite(zg_r + sl_r) and math.isfinite(zg_f + sl_f)):
            xs = x if not math.isfinite(zg_r + sl_r) else x + dXf
            raise NonFiniteInput(f"the ground profile is not finite at x = {xs:.4g} m")
        damped = self.zeta > 0
        R_r = rear.normal(rear.free_radius - (zg_r - z), zd - sl_r * xd, damped)
        R_f = front.normal(front.free_radius - (zg_f - (z + dZf)), Zfd - sl_f * Xfd, damped)
        # traction (Brixius, per tyre x tyres): R, TF through the wheel centre, F r on the wheel
        s_r = s_f = F_r = TF_r = F_f = TF_f = 0.0
        if self.traction_on:
            eps = self.v_eps
            s_r = _slip(self.r_r * (phd - thd), xd, eps)
            F_r, TF_r = rear.traction(R_r, s_r, _clip(xd / eps, -1.0, 1.0), True)
            if self.four:
                s_f = _slip(self.r_f * (self.rho * phd - thd), Xfd, eps)
            F_f, TF_f = front.traction(R_f, s_f, _clip(Xfd / eps, -1.0, 1.0), self.four)
        Q0 += F_r - TF_r + F_f - TF_f
        Q1 -= R_r + R_f
        Q2 += (F_f - TF_f) * dZf + R_f * dXf + F_r * self.r_r + F_f * self.r_f
        Q3 -= F_r * self.r_r + self.rho * F_f * self.r_f
        # drive line (14.14): T_r = eta G_r T_e
        we = self.engine_speed if self.engine_speed is not None else self.G * phd
        te = self.throttle * self._engine_torque(we) if self.clutch else 0.0
        Tr = self.eta * self.G * te
        Q3 += Tr
        # drawbar at the hitch (an implement's draft: acts while moving forward)
        if self.mode == "post":
            Pc = self.pull(t, 0.0)
        else:
            Pc = self.pull(t, xd) * _clip(xd / self.v_eps, 0.0, 1.0)
        P = Pc / self._ca
        PZ = P * self._sa
        Q0 -= Pc
        Q1 += PZ
        Q2 += -Pc * dZh - PZ * dXh
        # centripetal terms of the chassis CG (Lagrange's equations)
        mc = self.m_c
        w2 = thd * thd
        Q0 += mc * dXc * w2
        Q1 += mc * dZc * w2
        out = (Q0, Q1, Q2, Q3, mc * dZc, -mc * dXc)
        if not full:
            return out, None
        ch = dict(
            x_w=x,
            z_w=z,
            theta=th,
            phi_w=ph,
            phi_wf=self.rho * ph,
            travel_speed=xd,
            pitch_rate=thd,
            R_f=R_f,
            R_r=R_r,
            F_f=F_f,
            F_r=F_r,
            TF_f=TF_f,
            TF_r=TF_r,
            s_f=s_f,
            s_r=s_r,
            P=P,
            engine_speed=we,
            engine_torque=te,
            axle_torque=Tr,
            clutch=1.0 if self.clutch else 0.0,
        )
        return out, ch

    def _engine_torque(self, we):
        sp, tq = self._eng_speeds, self._eng_torques
        if we <= sp[0]:
            return tq[0]
        for i in range(1, len(sp)):
            if we <= sp[i]:
                u = (we - sp[i - 1]) / (sp[i] - sp[i - 1])
                return tq[i - 1] + u * (tq[i] - tq[i - 1])
        return 0.0

    def mass_matrix(self, theta):
        """The 4 x 4 mass matrix of the coordinates (x_w, z_w, theta, phi_w) at pitch theta."""
        theta = v.finite("theta", theta, "rad", scalar=True)
        cth, sth = math.cos(theta), math.sin(theta)
        dXc, dZc = self._offset((self.a_c, self.b_c), cth, sth)
        mc = self.m_c
        return np.array(
            [
                [self.m_t, 0.0, mc * dZc, 0.0],
                [0.0, self.m_t, -mc * dXc, 0.0],
                [mc * dZc, -mc * dXc, self._J, self._K],
                [0.0, 0.0, self._K, self._N],
            ]
        )

    def forces(self, t, y):
        """All forces at time ``t`` (s) and state ``y``: a dict of the :data:`CHANNELS`
        (floats) plus ``"Q"``, the generalised forces (with the velocity terms) on
        (x_w, z_w, theta, phi_w), and ``"M"``, the mass matrix."""
        t, y = self._check_time_state(t, y)
        (Q0, Q1, Q2, Q3, _, _), ch = self._eval(t, y.tolist(), True)
        ch["Q"] = np.array([Q0, Q1, Q2, Q3])
        ch["M"] = self.mass_matrix(float(y[2]))
        return ch

    def _check_time_state(self, t, y):
        t = v.finite("t", t, "s", scalar=True)
        y = np.array(v.finite("y", y), dtype=float)
        if y.shape != (4 + self.nu,):
            shown = v._Shown(f"an array of shape {y.shape}")
            raise InputError("y", shown, f"a state of shape ({4 + self.nu},)")
        return t, y

    def rhs(self, t, y):
        """Time derivative of the state ``y = [q (4), u (n_u)]`` at time ``t`` (s).

        The mass matrix has the structure ``[[m_t, 0, A, 0], [0, m_t, B, 0], [A, B, J, K],
        [0, 0, K, N]]``, so it is solved by elimination in closed form."""
        return self._rhs(*self._check_time_state(t, y))

    def _rhs(self, t, y):
        yl = y.tolist()
        (Q0, Q1, Q2, Q3, A, Bc), _ = self._eval(t, yl, False)
        mt, J, K, N = self.m_t, self._J, self._K, self._N
        xd, zd, thd, phd = self._velocities(yl)
        if self.mode == "post":
            return np.array([0.0, 0.0, thd, phd, (Q2 + Q3) / (J + 2 * K + N)])
        if self.mode == "ride":
            thdd = (Q2 - (A * Q0 + Bc * Q1) / mt) / (J - (A * A + Bc * Bc) / mt)
            return np.array([xd, zd, thd, phd, (Q0 - A * thdd) / mt, (Q1 - Bc * thdd) / mt, thdd])
        thdd = (Q2 - (A * Q0 + Bc * Q1) / mt - K * Q3 / N) / (
            J - (A * A + Bc * Bc) / mt - K * K / N
        )
        return np.array(
            [
                xd,
                zd,
                thd,
                phd,
                (Q0 - A * thdd) / mt,
                (Q1 - Bc * thdd) / mt,
                thdd,
                (Q3 - K * thdd) / N,
            ]
        )

    def energy(self, y):
        """Total mechanical energy (J): kinetic + gravity + tyre springs. Gravity's zero
        is the static attitude at the origin, so a system at rest there has only spring
        energy."""
        _, y = self._check_time_state(0.0, y)
        qd = self._qdot(y)
        ke = 0.5 * qd @ self.mass_matrix(float(y[2])) @ qd
        x, z, th = y[0], y[1], y[2]
        cth, sth = math.cos(th), math.sin(th)
        dXc, dZc = self._offset((self.a_c, self.b_c), cth, sth)
        dXc0, dZc0 = self._offset((self.a_c, self.b_c), 1.0, 0.0)
        sb, cb = math.sin(self.beta), math.cos(self.beta)
        zc, zc0 = z + dZc, -self.r_r + dZc0
        xc, xc0 = x + dXc, dXc0
        pe = self.W_c * (sb * (xc - xc0) - cb * (zc - zc0)) + self.W_w * (
            sb * x - cb * (z + self.r_r)
        )
        dXf, dZf = self._offset(self.front_pt, cth, sth)
        zg_r, _ = self.ground(x)
        zg_f, _ = self.ground(x + dXf)
        se = self.rear.energy(self.rear.free_radius - (zg_r - z)) + self.front.energy(
            self.front.free_radius - (zg_f - (z + dZf))
        )
        return ke + pe + se

    def _margins(self, y):
        """Per-tyre deflection minus section height (m), rear and front, in the state(s)
        ``y`` (shape (n_state,) or (n_state, n)): negative while the tyre is above its rim."""
        x, z, th = y[0], y[1], y[2]
        dXf, dZf = self._offset(self.front_pt, np.cos(th), np.sin(th))
        d_r = self.rear.free_radius - (self.ground(x)[0] - z)
        d_f = self.front.free_radius - (self.ground(x + dXf)[0] - (z + dZf))
        return d_r - self.rear.h, d_f - self.front.h

    def _bottoming(self, y):
        """Largest per-tyre deflection minus that tyre's section height (m) in the state(s)
        ``y`` (shape (n_state,) or (n_state, n)): negative while every tyre is above its rim."""
        return np.maximum(*self._margins(y))

    def _bottomed_axle(self, y):
        """``"front"`` or ``"rear"``: the axle whose tyres are nearer their section height."""
        rear, front = self._margins(y)
        return "front" if front >= rear else "rear"

    def overturn_angle(self):
        """Pitch (rad) at which the chassis CG is straight above the rear axle (the
        static-instability point of 14.29): ``theta1c + beta + theta = pi/2``."""
        return math.pi / 2 - self.theta1c - self.beta

    # -- integration ------------------------------------------------------------------
    def simulate(
        self,
        duration,
        y0=None,
        declutch_angle=None,
        stop_at_overturn=True,
        sample_rate=100.0,
        method="LSODA",
        rtol=1e-6,
        atol=None,
        max_step=np.inf,
    ):
        """Integrate the equations of motion for ``duration`` (s), with
        :func:`tractorlib.integration.integrate`.

        The run stops early when the chassis CG passes over the rear axle (status
        ``"overturn"``), or when a tyre's deflection reaches its section height (status
        ``"deflection"``: the rim would touch the ground, beyond the tyre model; checked
        at every integrator step, the instant located in the dense output; also at the
        start if a tyre is already there), or -- status ``"undetermined"`` -- when it
        spends its work budget (:data:`~tractorlib.integration.EVALUATION_BUDGET`
        evaluations, :data:`~tractorlib.integration.WALL_TIME_LIMIT` s) or the solver fails.

        Parameters
        ----------
        duration : float
            Simulated time, s: 1e-3 to 600.
        y0 : array, optional
            Initial state ``[q, u]`` (default: the static state at rest), shape
            ``(4 + n_u,)``, each entry finite and within +-1e4 (SI units).
        declutch_angle : float, optional
            Open the clutch when the pitch first reaches it, rad (within +-pi).
        stop_at_overturn : bool
            Stop at the overturn point (default True).
        sample_rate : float
            Output samples per second, 1/s: > 0, at most 1e5 samples in all
            (``duration * sample_rate <= 99999``).
        method : str
            A solver of :func:`scipy.integrate.solve_ivp`: ``"LSODA"`` (default),
            ``"DOP853"``, ``"RK45"``, ``"RK23"``, ``"Radau"`` or ``"BDF"``.
        rtol : float
            Relative tolerance, 1e-12 to 1e-2.
        atol : float or array, optional
            Absolute tolerance, a number or one per state, each 1e-13 to 1e-2 (default 1e-8,
            1e-6 rad on the wheel angle).
        max_step : float
            Largest step, s: ``inf`` (default) or at least ``duration / 2e4``.

        Returns
        -------
        Simulation
            Its ``events`` hold ``declutch_time``, ``declutch_pitch_rate``,
            ``overturn_time`` or ``deflection_time`` and ``deflection_axle`` (or
            ``undetermined_time`` and ``undetermined_reason``) as they happened.
        """
        return integrate(
            self,
            duration,
            y0,
            declutch_angle,
            stop_at_overturn,
            sample_rate,
            method,
            rtol,
            atol,
            max_step,
        )
