"""Handling: the linear single-track ("bicycle") model (section 14.8, eqs 14.46--14.52).

Vehicle axes are SAE (x forward, y right, z down; EQUATIONS.md section 9): ``v`` is the
lateral velocity of the CG, ``r`` the yaw rate (positive turning right), ``delta_f`` the
front steer angle, ``u`` the constant forward speed. ``x_fw`` is the CG-to-front-axle
distance, ``x_cg`` the rear-axle-to-CG distance. Cornering stiffnesses ``C_af``, ``C_ar``
are **axle totals**: the per-tyre value of the data (``Tire.cornering_stiffness``) times
the number of tyres on the axle.

With linear tyres and small angles, 14.48--14.49 are ``x' = A(u) x + B(u) delta_f`` with
``x = (v, r)``::

    A = [[-(C_af + C_ar)/(m u),            -u - (C_af x_fw - C_ar x_cg)/(m u)],
         [-(C_af x_fw - C_ar x_cg)/(I u),  -(C_af x_fw^2 + C_ar x_cg^2)/(I u)]]
    B = [C_af/m, C_af x_fw/I]

Its determinant is ``C_af C_ar L^2 (1 + K_us u^2/(g L)) / (m I u^2)`` and its trace is
always negative, so the model is stable at every speed when the understeer coefficient
``K_us = W_f/C_af - W_r/C_ar`` (14.52) is >= 0, and an oversteering vehicle loses
stability (a real eigenvalue crosses zero) at the critical speed ``u_c = sqrt(-g L / K_us)``.

**Yaw inertia.** The book gives no value (it is measured with a multifilar pendulum) and
the homework tractor's ``yaw_inertia`` is ``None``. Functions that need it take
``yaw_inertia``: a number (kg m^2), ``None`` (use ``tractor.yaw_inertia``; an
:class:`~tractorlib.errors.InputError` explains what to pass when it is missing) or the
string ``"pitch"``: the *assumption* ``I_zz = I_yy`` (pitch inertia about the CG), a
rough stand-in only. Given a :class:`BicycleModel` instead of a tractor, ``"pitch"`` keeps
the model's own yaw inertia (a model without one is an error: it has no pitch inertia).
Steady-state results (K_us, 14.52, critical speed, yaw-rate gain) do not depend on it.

Examples
--------
>>> from tractorlib import load_tractor
>>> from tractorlib import handling
>>> t = load_tractor()
>>> round(handling.understeer_coefficient(t), 4)            # rad, problem 14.10(a)
0.0396
>>> handling.steer_behaviour(t)                            # problem 14.10(b)
'understeer'
>>> handling.critical_speed(t)                             # none: understeers
inf
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy import linalg

from . import _validate as v
from .errors import InputError, PhysicalLimitError
from .results import Result, result, scalar_or_array
from .tractor import Tractor, _tractor
from .units import GRAVITY

__all__ = [
    "BicycleModel",
    "bicycle_model",
    "axle_cornering_stiffness",
    "understeer_coefficient",
    "steer_behaviour",
    "critical_speed",
    "characteristic_speed",
    "ackermann_angle",
    "steady_state_steer",
    "turn_radius",
    "yaw_rate_gain",
    "state_matrices",
    "eigenvalues",
    "step_steer",
    "StepSteerResponse",
]

NEUTRAL_TOL = 1e-9  # abs(K_us) (rad) below which a vehicle is called neutral steer

#: Valid ranges of the :class:`BicycleModel` fields (SI), wide enough for any vehicle and
#: narrow enough that every matrix entry and eigenvalue stays finite.
MODEL_RANGES = {
    "mass": (1.0, 1e7, "kg"),
    "wheelbase": (0.1, 100.0, "m"),
    "C_af": (1.0, 1e10, "N/rad"),
    "C_ar": (1.0, 1e10, "N/rad"),
    "yaw_inertia": (1e-3, 1e10, "kg m^2"),
}
#: Forward speeds of the transient model (``state_matrices``, ``eigenvalues``,
#: ``step_steer``), m/s: its matrices have 1/u terms, so u = 0 is excluded.
SPEED_RANGE = (1e-3, 1e3)
#: Bounds of :func:`step_steer`: duration (s), sample rate (Hz) and number of samples.
STEP_STEER_LIMITS = {"duration": 600.0, "sample_rate": 1e4, "samples": 200_001}


@dataclass(frozen=True)
class BicycleModel:
    """Linear 2-DOF bicycle model data (section 14.8). SI units.

    Parameters
    ----------
    mass : float, kg -- m_t, 1 <= m_t <= 1e7
    wheelbase : float, m -- L, 0.1 <= L <= 100
    cg_ahead : float, m -- x_cg, rear axle to CG, 0 < x_cg < L
    C_af, C_ar : float, N/rad -- axle-total cornering stiffnesses, 1 to 1e10
    yaw_inertia : float or None, kg m^2 -- I_zzt, 1e-3 to 1e10 (needed only for transients)
    gravity : float, m/s^2 -- 0 < g <= 30, default :data:`tractorlib.units.GRAVITY` (the
        book's 9.806)

    Every field is a single number (not a list or an array) and is kept as a float; the
    ranges are those of ``MODEL_RANGES``.

    >>> m = BicycleModel(10000.0, 2.7, 1.2, 3.5e5, 6.3e5, 2.8e4)
    >>> round(m.x_fw, 2), round(m.W_f / 1e3, 2)
    (1.5, 43.58)
    """

    mass: float
    wheelbase: float
    cg_ahead: float
    C_af: float
    C_ar: float
    yaw_inertia: object = None
    gravity: float = GRAVITY

    def __post_init__(self):
        for name, (lo, hi, unit) in MODEL_RANGES.items():
            value = getattr(self, name)
            if value is not None or name != "yaw_inertia":
                value = float(v.in_range(name, value, lo, hi, unit, scalar=True))
            object.__setattr__(self, name, value)
        x = v.finite("cg_ahead", self.cg_ahead, "m", scalar=True)
        if not 0.0 < x < self.wheelbase:
            raise InputError("cg_ahead", x, f"0 < cg_ahead < wheelbase = {self.wheelbase:g} m", "m")
        g = v.in_range("gravity", self.gravity, 0.0, 30.0, "m/s^2", lo_open=True, scalar=True)
        object.__setattr__(self, "cg_ahead", float(x))
        object.__setattr__(self, "gravity", float(g))

    @property
    def x_cg(self):
        """Rear axle to CG, m."""
        return self.cg_ahead

    @property
    def x_fw(self):
        """CG to front axle, m."""
        return self.wheelbase - self.cg_ahead

    @property
    def weight(self):
        return self.mass * self.gravity

    @property
    def W_f(self):
        """Static front axle load x_cg W / L, N."""
        return self.weight * self.x_cg / self.wheelbase

    @property
    def W_r(self):
        """Static rear axle load x_fw W / L, N."""
        return self.weight * self.x_fw / self.wheelbase

    @property
    def K_us(self):
        """Understeer coefficient W_f/C_af - W_r/C_ar, rad (eq. 14.52)."""
        return self.W_f / self.C_af - self.W_r / self.C_ar

    def require_yaw_inertia(self):
        if self.yaw_inertia is None:
            raise InputError(
                "yaw_inertia",
                None,
                "> 0 kg m^2 for a transient (the tractor has none: pass "
                "yaw_inertia=<kg m^2>, or yaw_inertia='pitch' to assume I_zz = I_yy)",
            )
        return float(self.yaw_inertia)


def axle_cornering_stiffness(tractor):
    """Axle-total cornering stiffnesses (C_af, C_ar), N/rad: per tyre x tyres on the axle.

    >>> from tractorlib import load_tractor
    >>> [round(c / 1e3) for c in axle_cornering_stiffness(load_tractor())]     # kN/rad
    [352, 632]
    """
    _tractor(tractor)
    out = []
    for name, axle in (("front", tractor.front), ("rear", tractor.rear)):
        c = axle.tire.cornering_stiffness
        if c is None:
            raise InputError(
                f"{name} tire cornering_stiffness",
                None,
                "> 0 N/rad per tyre (not in the data: pass C_af/C_ar)",
            )
        out.append(c * axle.tires)
    return tuple(out)


def bicycle_model(tractor, C_af=None, C_ar=None, yaw_inertia=None):
    """The :class:`BicycleModel` of a tractor.

    Parameters
    ----------
    tractor : Tractor
    C_af, C_ar : float, N/rad, optional -- axle totals, 1 to 1e10; default from the tyres'
        data
    yaw_inertia : float, None or "pitch" -- see the module notes (a number: 1e-3 to 1e10
        kg m^2)

    >>> from tractorlib import load_tractor
    >>> m = bicycle_model(load_tractor(), yaw_inertia="pitch")
    >>> round(m.yaw_inertia)       # the stated assumption I_zz = I_yy
    28256
    """
    _tractor(tractor)
    for name, value in (("C_af", C_af), ("C_ar", C_ar)):
        if value is not None:
            lo, hi, unit = MODEL_RANGES[name]
            v.in_range(name, value, lo, hi, unit, scalar=True)
    if C_af is None or C_ar is None:
        cf, cr = axle_cornering_stiffness(tractor)
        C_af = cf if C_af is None else C_af
        C_ar = cr if C_ar is None else C_ar
    if isinstance(yaw_inertia, str):
        if yaw_inertia != "pitch":
            raise InputError("yaw_inertia", yaw_inertia, "a number (kg m^2), None or 'pitch'")
        yaw_inertia = tractor.pitch_inertia
    elif yaw_inertia is None:
        yaw_inertia = tractor.yaw_inertia
    return BicycleModel(
        tractor.mass, tractor.wheelbase, tractor.cg_ahead, C_af, C_ar, yaw_inertia, tractor.gravity
    )


def _as_model(system, yaw_inertia=None):
    if isinstance(system, BicycleModel):
        if isinstance(yaw_inertia, str):  # 'pitch' names a Tractor's I_yy; a model has none
            v.choice("yaw_inertia", yaw_inertia, ("pitch",))
            if system.yaw_inertia is None:
                raise InputError(
                    "yaw_inertia",
                    yaw_inertia,
                    "a number (kg m^2): this BicycleModel has no yaw inertia and no pitch "
                    "inertia to assume ('pitch' needs a Tractor)",
                )
            return system  # it keeps the yaw inertia it carries
        if yaw_inertia is not None:
            return replace(system, yaw_inertia=yaw_inertia)
        return system
    if isinstance(system, Tractor):
        return bicycle_model(system, yaw_inertia=yaw_inertia)
    raise InputError("system", v._describe(system), "a BicycleModel or a Tractor")


def _transient_speed(speed, scalar=False):
    lo, hi = SPEED_RANGE
    return v.in_range("speed", speed, lo, hi, "m/s", scalar=scalar)


def _steady_speed(speed):
    return v.in_range("speed", speed, 0.0, SPEED_RANGE[1], "m/s")


# ------------------------------------------------------------------ steady state
def understeer_coefficient(system):
    """K_us = W_f/C_af - W_r/C_ar, rad (eq. 14.52): > 0 understeer, < 0 oversteer.

    >>> m = BicycleModel(10000.0, 2.7, 1.2, 3.5e5, 6.3e5)
    >>> round(understeer_coefficient(m), 4)
    0.038
    """
    return _as_model(system).K_us


def steer_behaviour(system, tol=NEUTRAL_TOL):
    """``"understeer"``, ``"neutral"`` or ``"oversteer"`` from the sign of K_us
    (``abs(K_us) <= tol`` rad counts as neutral; ``0 <= tol <= 1``, a single number).

    >>> steer_behaviour(BicycleModel(10000.0, 2.7, 1.2, 3.5e5, 2.0e5))
    'oversteer'
    """
    k = understeer_coefficient(system)
    tol = v.in_range("tol", tol, 0.0, 1.0, "rad", scalar=True)
    if abs(k) <= tol:
        return "neutral"
    return "understeer" if k > 0 else "oversteer"


def critical_speed(system):
    """Critical speed of an oversteering vehicle, ``u_c = sqrt(-g L / K_us)``, m/s.

    Above ``u_c`` the linear model is directionally unstable. An understeering or
    neutral vehicle has **no** critical speed: the function then returns ``math.inf``
    (meaning "stable at every speed"), never a NaN.

    >>> round(critical_speed(BicycleModel(10000.0, 2.7, 1.2, 3.5e5, 2.0e5)), 2)
    13.38
    """
    m = _as_model(system)
    k = m.K_us
    if k >= -NEUTRAL_TOL:
        return math.inf
    return math.sqrt(-m.gravity * m.wheelbase / k)


def characteristic_speed(system):
    """Characteristic speed of an understeering vehicle, ``sqrt(g L / K_us)``, m/s: the
    speed at which the steer angle is twice the Ackermann angle (and the yaw-rate gain
    is greatest). ``math.inf`` for neutral or oversteer (no such speed).

    >>> from tractorlib import load_tractor
    >>> round(characteristic_speed(load_tractor()), 1)
    25.7
    """
    m = _as_model(system)
    k = m.K_us
    if k <= NEUTRAL_TOL:
        return math.inf
    return math.sqrt(m.gravity * m.wheelbase / k)


def ackermann_angle(wheelbase, radius):
    """Ackermann (low-speed) steer angle L/R, rad. Vectorised: ``wheelbase`` (0.1 to 100 m)
    and ``radius`` (0 < R <= 1e6 m) broadcast together.

    >>> round(ackermann_angle(2.675, 10.0), 4)
    0.2675
    """
    L = v.in_range("wheelbase", wheelbase, *MODEL_RANGES["wheelbase"])
    R = _radius(radius)
    v.broadcast(wheelbase=L, radius=R)
    return scalar_or_array(np.asarray(L) / R)


def _radius(radius):
    return v.in_range("radius", radius, 0.0, 1e6, "m", lo_open=True)


def steady_state_steer(system, speed, radius):
    """Steer angle for a steady turn of radius R at speed u (eq. 14.52), rad. Vectorised.

    ``delta_f = L/R + K_us u^2 / (g R)``

    Parameters
    ----------
    system : Tractor or BicycleModel
    speed : array_like, m/s, 0 <= u <= 1000
    radius : array_like, m, 0 < R <= 1e6 -- radius of the CG's circle; broadcasts with
        ``speed``

    >>> from tractorlib import load_tractor
    >>> round(steady_state_steer(load_tractor(), 5.0, 20.0), 5)
    0.1388
    """
    m = _as_model(system)
    u = _steady_speed(speed)
    R = _radius(radius)
    v.broadcast(speed=u, radius=R)
    out = np.asarray(m.wheelbase / R + m.K_us * np.square(u) / (m.gravity * R))
    return scalar_or_array(out)


def turn_radius(system, speed, steer_angle):
    """Radius of the steady turn (m) at speed u and steer angle delta_f (14.52 inverted):
    ``R = (L + K_us u^2/g) / delta_f``. ``speed`` (0 to 1000 m/s) and ``steer_angle``
    (non-zero, ``abs(delta_f) < pi/2`` rad) broadcast together.

    Raises
    ------
    PhysicalLimitError -- an oversteering vehicle at or above its critical speed has no
        steady turn (the required steer is zero or of the opposite sign).

    >>> from tractorlib import load_tractor
    >>> round(turn_radius(load_tractor(), 5.0, 0.138797), 2)
    20.0
    """
    m = _as_model(system)
    u = np.asarray(_steady_speed(speed), float)
    half = math.pi / 2
    d = np.asarray(
        v.in_range("steer_angle", steer_angle, -half, half, "rad", lo_open=True, hi_open=True),
        float,
    )
    v.broadcast(speed=u, steer_angle=d)
    if np.any(d == 0):
        raise InputError("steer_angle", 0.0, "non-zero (a zero steer angle drives straight)", "rad")
    num = m.wheelbase + m.K_us * u**2 / m.gravity
    if np.any(num <= 0):
        raise PhysicalLimitError(
            "no steady turn: the speed is at or above the critical speed "
            f"{critical_speed(m):.3g} m/s of this oversteering vehicle"
        )
    out = num / np.abs(d)
    return scalar_or_array(out)


def yaw_rate_gain(system, speed):
    """Steady-state yaw-rate gain r/delta_f = (u/L) / (1 + K_us u^2/(g L)), 1/s. Vectorised.

    Infinite at the critical speed of an oversteering vehicle (and negative above it,
    where no stable steady state exists). ``speed``: 0 to 1000 m/s.

    >>> from tractorlib import load_tractor
    >>> round(yaw_rate_gain(load_tractor(), 5.0), 4)
    1.8012
    """
    m = _as_model(system)
    u = np.asarray(_steady_speed(speed), float)
    with np.errstate(divide="ignore"):
        out = (u / m.wheelbase) / (1 + m.K_us * u**2 / (m.gravity * m.wheelbase))
    return scalar_or_array(out)


# ------------------------------------------------------------------ dynamics
def state_matrices(system, speed, yaw_inertia=None):
    """State-space matrices of 14.48--14.49 at forward speed(s) u, vectorised.

    Parameters
    ----------
    system : Tractor or BicycleModel
    speed : array_like, m/s, 1e-3 <= u <= 1000 (``SPEED_RANGE``; the matrices have 1/u
        terms)
    yaw_inertia : float, None or "pitch" (see the module notes; "pitch" needs a Tractor)

    Returns
    -------
    A : ndarray (..., 2, 2) -- state (v, r)
    B : ndarray (..., 2) -- input delta_f

    >>> m = BicycleModel(10000.0, 2.7, 1.2, 3.5e5, 6.3e5, 2.8e4)
    >>> A, B = state_matrices(m, 10.0)
    >>> A.round(3).tolist(), B.round(3).tolist()
    ([[-9.8, -7.69], [0.825, -6.053]], [35.0, 18.75])
    """
    m = _as_model(system, yaw_inertia)
    i = m.require_yaw_inertia()
    u = np.asarray(_transient_speed(speed), float)
    cf, cr, a, b, mass = m.C_af, m.C_ar, m.x_fw, m.x_cg, m.mass
    A = np.empty(u.shape + (2, 2))
    A[..., 0, 0] = -(cf + cr) / (mass * u)
    A[..., 0, 1] = -u - (cf * a - cr * b) / (mass * u)
    A[..., 1, 0] = -(cf * a - cr * b) / (i * u)
    A[..., 1, 1] = -(cf * a**2 + cr * b**2) / (i * u)
    B = np.empty(u.shape + (2,))
    B[..., 0] = cf / mass
    B[..., 1] = cf * a / i
    return A, B


def eigenvalues(system, speed, yaw_inertia=None):
    """Eigenvalues (1/s, complex) of the bicycle model versus speed, shape (..., 2),
    sorted by real part (the least stable last). Vectorised over speed.

    Parameters
    ----------
    system : Tractor or BicycleModel
    speed : array_like, m/s, 1e-3 <= u <= 1000 (as :func:`state_matrices`)
    yaw_inertia : float, None or "pitch" (see the module notes; "pitch" needs a Tractor)

    Returns
    -------
    ndarray of complex, shape ``speed.shape + (2,)``, 1/s

    >>> import numpy as np
    >>> from tractorlib import load_tractor
    >>> lam = eigenvalues(load_tractor(), np.array([2.0, 10.0]), yaw_inertia="pitch")
    >>> bool(np.all(lam.real < 0))
    True
    """
    A, _ = state_matrices(system, speed, yaw_inertia)
    tr = A[..., 0, 0] + A[..., 1, 1]
    det = A[..., 0, 0] * A[..., 1, 1] - A[..., 0, 1] * A[..., 1, 0]
    disc = np.sqrt((0.25 * tr**2 - det).astype(complex))
    lam = np.stack([0.5 * tr - disc, 0.5 * tr + disc], axis=-1)
    order = np.argsort(lam.real, axis=-1, kind="stable")
    return np.take_along_axis(lam, order, axis=-1)


@result
class StepSteerResponse(Result):
    """Response to a step steer of ``steer_angle`` at t = 0 (from straight running).

    Attributes
    ----------
    t : ndarray, s
    v : ndarray, m/s -- lateral velocity of the CG
    r : ndarray, rad/s -- yaw rate
    lateral_acceleration : ndarray, m/s^2 -- v' + u r
    speed : float, m/s -- u
    steer_angle : float, rad -- delta_f
    status : str -- ``"ok"`` (every eigenvalue has a negative real part) or
        ``"yaw_unstable"`` (an oversteering vehicle above its critical speed), words of
        :data:`tractorlib.results.STATUS`
    r_ss, v_ss : float -- rad/s, m/s: the linear steady state (NaN-free: for an unstable
        vehicle these are the equilibrium values it moves away from)
    ok, stable : bool -- ``status == "ok"`` (``stable`` is the older name)
    radius : ndarray, m -- instantaneous path radius u/r

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> step_steer(load_tractor(), 5.0, 0.05, duration=3.0, yaw_inertia="pitch")
    StepSteerResponse(status='ok', speed=5 m/s, steer_angle=0.05 rad, r_ss=0.09006 rad/s, v_ss=0.0877 m/s)
    """

    t: np.ndarray
    v: np.ndarray
    r: np.ndarray
    lateral_acceleration: np.ndarray
    speed: float
    steer_angle: float
    status: str
    r_ss: float
    v_ss: float

    _summary = ("status", "speed", "steer_angle", "r_ss", "v_ss")
    _units = {
        "t": "s",
        "v": "m/s",
        "r": "rad/s",
        "lateral_acceleration": "m/s^2",
        "speed": "m/s",
        "steer_angle": "rad",
        "r_ss": "rad/s",
        "v_ss": "m/s",
    }

    @property
    def stable(self):
        """True if the linear model is stable at this speed (``status == "ok"``)."""
        return self.status == "ok"

    @property
    def radius(self):
        """Instantaneous path radius u/r of the CG, m (inf while r = 0)."""
        with np.errstate(divide="ignore"):
            return self.speed / np.abs(self.r)

    def plot(self, ax=None):
        """Yaw rate (rad/s) against time (s) with its steady state; see
        :func:`tractorlib.plotting.plot_step_steer`."""
        from .plotting import plot_step_steer

        return plot_step_steer(self, ax=ax)


def step_steer(system, speed, steer_angle, duration=5.0, sample_rate=100.0, yaw_inertia=None):
    """Step-steer response of the linear bicycle model, integrated exactly (zero-order hold
    of a constant input with the matrix exponential).

    Parameters
    ----------
    system : Tractor or BicycleModel
    speed : float, m/s, 1e-3 <= u <= 1000
    steer_angle : float, rad, finite, ``abs(delta) < pi/2``
    duration : float, s, 0 < duration <= 600
    sample_rate : float, Hz, 0 < rate <= 1e4, with at least 2 and at most 200 001
        samples in ``duration`` (``STEP_STEER_LIMITS``: a call takes well under a second)
    yaw_inertia : float, None or "pitch" (see the module notes)

    All but ``system`` are single numbers (not lists or arrays). For an unstable vehicle
    (status ``"yaw_unstable"``) the history grows exponentially; where it would pass
    1e150 it is cut off and the rest is NaN, by that status.

    Returns
    -------
    StepSteerResponse

    >>> from tractorlib import load_tractor
    >>> s = step_steer(load_tractor(), 5.0, 0.1, duration=10.0, yaw_inertia="pitch")
    >>> round(float(s.r[-1]), 4), round(s.r_ss, 4)       # rad/s: settled on 14.52
    (0.1801, 0.1801)
    """
    m = _as_model(system, yaw_inertia)
    u = _transient_speed(speed, scalar=True)
    half = math.pi / 2
    d = v.in_range(
        "steer_angle", steer_angle, -half, half, "rad", lo_open=True, hi_open=True, scalar=True
    )
    lim = STEP_STEER_LIMITS
    dur = v.in_range("duration", duration, 0.0, lim["duration"], "s", lo_open=True, scalar=True)
    fs = v.in_range(
        "sample_rate", sample_rate, 0.0, lim["sample_rate"], "Hz", lo_open=True, scalar=True
    )
    n = int(math.floor(dur * fs + 1e-9)) + 1
    if n < 2:
        raise InputError(
            "sample_rate", fs, f">= 1/duration = {1 / dur:.3g} Hz (at least 2 samples)", "Hz"
        )
    if n > lim["samples"]:
        top = (lim["samples"] - 1) / dur
        raise InputError(
            "sample_rate", fs, f"<= {top:.4g} Hz (at most {lim['samples']} samples)", "Hz"
        )
    A, B = state_matrices(m, u)
    t = np.arange(n) / fs
    big = np.zeros((3, 3))
    big[:2, :2] = A
    big[:2, 2] = B * d
    # x(t) = expm(big t) applied to (0, 0, 1): exact for a constant input
    e1 = linalg.expm(big / fs)
    x = np.empty((n, 3))
    x[0] = (0.0, 0.0, 1.0)
    for k in range(n - 1):
        x[k + 1] = e1 @ x[k]
        if abs(x[k + 1, 0]) + abs(x[k + 1, 1]) > 1e150:  # diverging (unstable): cut off
            x[k + 1 :, :2] = np.nan
            break
    states = x[:, :2]
    with np.errstate(invalid="ignore", over="ignore"):
        dx = states @ A.T + B * d
        lat = dx[:, 0] + u * states[:, 1]
    lam = eigenvalues(m, u)
    status = "ok" if bool(np.all(lam.real < 0)) else "yaw_unstable"
    ss = np.linalg.solve(A, -B * d)
    return StepSteerResponse(
        t, states[:, 0], states[:, 1], lat, u, d, status, float(ss[1]), float(ss[0])
    )
