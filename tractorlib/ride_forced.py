"""Forced bounce--pitch response of section 14.7: a ground wave and a terrain profile.

* :func:`frequency_response` -- steady harmonic response to a ground wave that the rear
  tyres meet ``L/u`` after the front ones (:class:`FrequencyResponse`, with ``.plot()``);
* :func:`ride_response` -- time response to travel over a terrain profile, integrated
  exactly for the linear model or with the parametric K8 terms (:class:`RideResponse`,
  with ``.plot()``);
* :func:`road_lope_speeds` -- the travel speeds at which a once-per-revolution tyre
  out-of-roundness forces each natural frequency (problem 14.9(b), :class:`RoadLopeSpeeds`).

Both use the linear model of :mod:`tractorlib.bounce_pitch` (eqs 14.36--14.37) with the
sign conventions of :mod:`tractorlib.ride`, which re-exports every public name here.

Examples
--------
>>> from tractorlib import load_tractor
>>> from tractorlib.bounce_pitch import ride_model
>>> r = frequency_response(ride_model(load_tractor(), C_f=4e3, C_r=8e3), 0.01, 5.0)
>>> round(abs(r.bounce).item(), 3)                  # transmissibility -> 1 at low frequency
1.0
"""

from __future__ import annotations

import math

import numpy as np
from scipy import linalg
from scipy.signal import lfilter

from . import _validate as v
from .bounce_pitch import _as_model, _field, _tractor, natural_frequencies
from .errors import InputError, PhysicalLimitError
from .results import Result, result

#: Bounds of :func:`ride_response` that keep a call within a few seconds: duration (s),
#: sample rate (Hz), samples (exact / parametric RK4 integration), speed (m/s), and the
#: largest ground displacement (m) and profile position (m) accepted.
RIDE_LIMITS = {
    "duration": 3600.0,
    "sample_rate": 1e4,
    "samples": 500_001,
    "samples_parametric": 20_001,
    "speed": 100.0,
    "ground": 100.0,
    "position": 1e7,
}

__all__ = [
    "frequency_response",
    "FrequencyResponse",
    "ride_response",
    "RideResponse",
    "road_lope_speeds",
    "RoadLopeSpeeds",
]


# ---------------------------------------------------------------- frequency response
@result
class FrequencyResponse(Result):
    """Complex bounce (m per m of ground input) and pitch (rad per m) amplitudes.

    Shapes are ``broadcast(frequency, speed)``. ``abs(bounce)`` is the bounce
    transmissibility; it tends to 1 as the frequency tends to 0.

    Attributes
    ----------
    frequency : ndarray, Hz
    speed : ndarray, m/s
    bounce : ndarray of complex, m/m -- CG bounce (down positive) per m of ground wave
    pitch : ndarray of complex, rad/m -- pitch (nose-up positive) per m of ground wave
    bounce_peak, pitch_peak : float -- the largest ``abs(bounce)`` (m/m) and
        ``abs(pitch)`` (rad/m) over the sweep

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> from tractorlib.bounce_pitch import ride_model
    >>> r = frequency_response(ride_model(load_tractor(), C_f=4e3, C_r=8e3), [0.5, 1.5, 2.5], 5.0)
    >>> r
    FrequencyResponse(frequency=array(shape=(3,), 0.5..2.5 Hz), speed=array(shape=(3,), 5..5 m/s), bounce_peak=6.89 m/m, pitch_peak=1.996 rad/m)
    """

    frequency: np.ndarray
    speed: np.ndarray
    bounce: np.ndarray
    pitch: np.ndarray

    _summary = ("frequency", "speed", "bounce_peak", "pitch_peak")
    _units = {
        "frequency": "Hz",
        "speed": "m/s",
        "bounce_peak": "m/m",
        "pitch_peak": "rad/m",
    }

    @property
    def bounce_peak(self):
        """Largest bounce amplitude over the sweep, m/m (NaN-safe)."""
        return float(np.nanmax(np.abs(self.bounce)))

    @property
    def pitch_peak(self):
        """Largest pitch amplitude over the sweep, rad/m (NaN-safe)."""
        return float(np.nanmax(np.abs(self.pitch)))

    def plot(self, ax=None):
        """Bounce (m/m) and pitch (rad/m) amplitudes against frequency (Hz) or speed (m/s);
        see :func:`tractorlib.plotting.plot_frequency_response`."""
        from .plotting import plot_frequency_response

        return plot_frequency_response(self, ax=ax)


def frequency_response(system, frequency, speed):
    """Steady harmonic response to a ground wave ``z_gf = e^{i w t}``, ``z_gr = z_gf(t - L/u)``.

    Linear model (14.36--14.37 without the parametric K8 terms), solved for each
    frequency and speed: ``(K - w^2 M + i w C) q = (K_g + i w C_g) (1, e^{-i w L/u})``.
    Undamped resonance gives an infinite amplitude (exactly at ``w`` = a natural frequency).

    Parameters
    ----------
    system : Tractor or RideModel
    frequency : array_like, Hz, 0 <= f <= 1000
    speed : array_like, m/s, 0 < u <= 1000 -- broadcast against ``frequency`` (an error
        names both and their shapes when they do not)

    Returns
    -------
    FrequencyResponse

    >>> import numpy as np
    >>> from tractorlib import load_tractor
    >>> from tractorlib.bounce_pitch import ride_model
    >>> r = frequency_response(ride_model(load_tractor(), C_f=4e3, C_r=8e3), [0.01, 1.0], 5.0)
    >>> np.round(np.abs(r.bounce), 3).tolist()
    [1.0, 0.132]
    """
    mdl = _as_model(system)
    f = np.asarray(v.in_range("frequency", frequency, 0.0, 1e3, "Hz"), float)
    u = np.asarray(v.in_range("speed", speed, 0.0, 1e3, "m/s", lo_open=True), float)
    v.broadcast(frequency=f, speed=u)
    f, u = np.broadcast_arrays(f, u)
    w = 2 * math.pi * f
    m, k, c = mdl.mass_matrix, mdl.stiffness_matrix, mdl.damping_matrix
    kg, cg = mdl.ground_stiffness_matrix, mdl.ground_damping_matrix
    d = k - (w**2)[..., None, None] * m + 1j * w[..., None, None] * c
    g = kg + 1j * w[..., None, None] * cg
    zin = np.stack([np.ones_like(w, dtype=complex), np.exp(-1j * w * mdl.wheelbase / u)], axis=-1)
    rhs = np.einsum("...ij,...j->...i", g, zin)
    det = d[..., 0, 0] * d[..., 1, 1] - d[..., 0, 1] * d[..., 1, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        zb = (d[..., 1, 1] * rhs[..., 0] - d[..., 0, 1] * rhs[..., 1]) / det
        th = (d[..., 0, 0] * rhs[..., 1] - d[..., 1, 0] * rhs[..., 0]) / det
    return FrequencyResponse(f, u, zb, th)


# ---------------------------------------------------------------- time response
@result
class RideResponse(Result):
    """Time response to a terrain profile. SI; z, z_g down positive, theta nose-up.

    Attributes
    ----------
    t : ndarray, s
    z, theta : ndarray, m, rad -- bounce of the CG and pitch
    z_dot, theta_dot : ndarray, m/s, rad/s
    z_ddot, theta_ddot : ndarray, m/s^2, rad/s^2 -- accelerations (the ground-velocity part
        uses finite differences of the sampled input when damping is non-zero)
    z_gf, z_gr : ndarray, m -- ground inputs under the front and rear tyres
    a1, a2 : float, m -- rear axle behind and front axle ahead of the CG
    method : str -- ``"exact"`` or ``"rk4 (parametric K8)"``
    front_axle, rear_axle : ndarray, m -- downward displacement of the axle centres

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> bump = lambda x: np.where(x > 2.0, -0.05, 0.0)
    >>> ride_response(load_tractor(), 2.0, bump, 4.0, 100.0, damping=(4e3, 8e3))
    RideResponse(t=array(shape=(401,), 0..4 s), z=array(shape=(401,), -0.08655..0 m), theta=array(shape=(401,), -0.01614..0.0377 rad), method='exact')
    """

    _summary = ("t", "z", "theta", "method")
    _units = {
        "t": "s",
        "z": "m",
        "theta": "rad",
        "z_dot": "m/s",
        "theta_dot": "rad/s",
        "z_ddot": "m/s^2",
        "theta_ddot": "rad/s^2",
        "z_gf": "m",
        "z_gr": "m",
        "a1": "m",
        "a2": "m",
    }

    t: np.ndarray
    z: np.ndarray
    theta: np.ndarray
    z_dot: np.ndarray
    theta_dot: np.ndarray
    z_ddot: np.ndarray
    theta_ddot: np.ndarray
    z_gf: np.ndarray
    z_gr: np.ndarray
    a1: float
    a2: float
    method: str = "exact"

    def at(self, x):
        """Downward displacement of the point ``x`` m ahead of the CG: ``z - x theta``
        (``x`` a single number, abs(x) <= 1000 m)."""
        return self.z - v.in_range("x", x, -1e3, 1e3, "m", scalar=True) * self.theta

    @property
    def front_axle(self):
        """Downward displacement of the front-axle centre, m."""
        return self.at(self.a2)

    @property
    def rear_axle(self):
        """Downward displacement of the rear-axle centre, m."""
        return self.at(-self.a1)

    def plot(self, ax=None):
        """Bounce (mm) and pitch (deg) against time (s), with the ground input; see
        :func:`tractorlib.plotting.plot_ride_response`."""
        from .plotting import plot_ride_response

        return plot_ride_response(self, ax=ax)


def _profile_function(profile):
    """Return f(x) -> z for a callable or a sampled (x, z) profile, and its x range."""
    if callable(profile):
        return profile, (-math.inf, math.inf)
    lim = RIDE_LIMITS
    try:
        xs, zs = profile
        xs = np.asarray(v.in_range("profile x", xs, -lim["position"], lim["position"], "m"))
        zs = np.asarray(v.in_range("profile z", zs, -lim["ground"], lim["ground"], "m"))
    except (TypeError, ValueError) as err:
        if isinstance(err, InputError):
            raise
        raise InputError(
            "profile", type(profile).__name__, "a callable z_g(x) or a pair of arrays (x, z)"
        ) from None
    if xs.ndim != 1 or xs.shape != zs.shape or xs.size < 2:
        raise InputError(
            "profile", f"x {xs.shape}, z {zs.shape}", "two 1-D arrays of equal length >= 2"
        )
    if np.any(np.diff(xs) <= 0):
        raise InputError("profile x", "not increasing", "strictly increasing positions", "m")
    return (lambda x: np.interp(x, xs, zs)), (xs[0], xs[-1])


def _height(out):
    """z_g from a profile's value: z_g itself, or the first of a ``(z_g, dz_g/dx)`` pair
    (the form of the :mod:`tractorlib.terrain_profiles` inputs)."""
    return out[0] if isinstance(out, tuple) and len(out) == 2 else out


def _eval_profile(fn, x, sampled):
    """z_g at the positions ``x``; a sampled profile was checked once (its interpolated
    values lie between its checked samples), a function's values are checked here."""
    if sampled:
        return fn(x)
    bad = InputError(
        "profile",
        v._Shown("a function that returned no array of real numbers"),
        "a vectorised function z_g(x) returning real numbers (m)",
    )
    try:
        z = np.asarray(_height(fn(x)))
        if z.shape != x.shape:
            z = np.asarray([np.asarray(_height(fn(float(xi)))).item() for xi in x])
    except (TypeError, ValueError) as err:
        if isinstance(err, InputError):
            raise
        raise bad from None
    if z.dtype.kind not in "iuf":
        raise bad
    z = np.asarray(z, dtype=float)
    top = RIDE_LIMITS["ground"]
    if not np.all(np.abs(z) <= top):  # also False for NaN
        what = "finite ground displacements" if np.all(np.isfinite(z)) else "finite values"
        raise InputError(
            "profile",
            v._Shown("a function with values beyond 100 m or not finite"),
            f"{what}, abs(z_g) <= {top:g} m",
        )
    return z


def _foh(a, b, h):
    """Exact first-order-hold discretisation: x[k+1] = Ad x[k] + G0 u[k] + G1 u[k+1]."""
    n, m = b.shape
    big = np.zeros((n + 2 * m, n + 2 * m))
    big[:n, :n] = a * h
    big[:n, n : n + m] = b * h
    big[n : n + m, n + m :] = np.eye(m)
    e = linalg.expm(big)
    ad = e[:n, :n]
    g_int = e[:n, n : n + m]  # int_0^h e^{A s} ds B
    g_ramp = e[:n, n + m :]  # int_0^h e^{A s} (h - s)/h ds B
    return ad, g_int - g_ramp, g_ramp


def _rows(x, mat):
    """``x @ mat.T`` for a tall (n, k) array and a small matrix, without BLAS threads
    (which only add overhead -- and contention on a busy machine -- at this size)."""
    return np.einsum("nk,jk->nj", x, mat, optimize=False)


def _recur(ad, x0, forcing):
    """States of ``x[k+1] = Ad x[k] + forcing[k]`` from ``x[0] = x0``; shape (n, 4).

    In the modal coordinates of Ad the recursion decouples into first-order filters run
    by :func:`scipy.signal.lfilter` (compiled); when Ad is not safely diagonalisable
    (nearly coincident eigenvalues) a plain loop is used instead.
    """
    n = forcing.shape[0] + 1
    mu, vec = np.linalg.eig(ad)
    if np.linalg.cond(vec) < 1e6:
        vinv = np.linalg.inv(vec)
        g = np.vstack([vinv @ x0, _rows(forcing, vinv)])  # (n, 4) complex
        eta = np.empty_like(g)
        for i in range(mu.size):
            eta[:, i] = lfilter([1.0], [1.0, -mu[i]], g[:, i])
        return _rows(eta, vec).real
    out = np.empty((n, x0.size))
    cur = out[0] = x0
    adt = ad.T
    for k in range(n - 1):
        cur = cur @ adt + forcing[k]
        out[k + 1] = cur
    return out


def _damping(damping):
    """(C_f, C_r) from the ``damping`` pair, each checked; errors name ``damping``."""
    try:
        pair = tuple(damping) if isinstance(damping, (tuple, list, np.ndarray)) else None
    except TypeError:
        pair = None
    if pair is None or len(pair) != 2:
        raise InputError("damping", v._describe(damping), "a pair (C_f, C_r) in N s/m")
    out = []
    for name, c in zip(("C_f", "C_r"), pair):
        try:
            out.append(_field(name, c))
        except InputError as err:
            raise InputError(
                "damping", v._describe(damping), f"a pair (C_f, C_r) with {err.valid}"
            ) from None
    return out


def ride_response(
    system,
    speed,
    profile,
    duration,
    sample_rate=200.0,
    damping=None,
    x0=None,
    parametric=False,
    initial="static",
):
    """Response of the bounce--pitch model to travel over a terrain profile (14.36--14.37).

    The front tyre at time t is at ``x0 + u t`` on the profile and the rear tyre a
    wheelbase behind it, so the rear input is the front input delayed by ``L/u``.

    Parameters
    ----------
    system : Tractor or RideModel
    speed : float, m/s, 0 < u <= 100 -- u
    profile : callable or (x, z) -- ground displacement (m, **positive downward**,
        abs <= 100) versus position (m): a vectorised function ``z_g(x)`` (one returning
        ``(z_g, dz_g/dx)``, as the :mod:`tractorlib.terrain_profiles` inputs do, is taken
        too) or sampled arrays (linearly interpolated; must cover every position the tyres
        reach)
    duration : float, s, 0 < duration <= 3600
    sample_rate : float, Hz -- output rate, <= 1e4; must exceed twice the highest natural
        frequency and give at least 2 samples and at most 500 001 (20 001 with
        ``parametric=True``, whose integration is a Python loop): ``RIDE_LIMITS``
    damping : (C_f, C_r), N s/m, optional -- replaces the model's damping (each 0 to 1e8)
    x0 : float, m, optional -- front-tyre position at t = 0, abs <= 1e7; default 0 for a
        callable profile, the first sample + L for a sampled one (both tyres on the
        profile)
    parametric : bool -- False (default): the linear time-invariant model, integrated
        exactly (matrix exponential with the ground input linearly interpolated between
        samples; exact for a piecewise-linear profile). True: keep the ground-input
        terms of K8 (time-varying pitch stiffness) and integrate with the classical
        fourth-order Runge--Kutta method, two steps per sample interval (slower, about
        1 s for 60 s at 200 Hz).
    initial : {"static", "zero"} -- start at rest in equilibrium on the initial ground
        heights (default), or with z = theta = 0

    All but ``system``, ``profile`` and ``damping`` are single values (not lists or arrays).

    Returns
    -------
    RideResponse

    >>> import numpy as np
    >>> from tractorlib import load_tractor
    >>> step = lambda x: np.where(x > 5.0, -0.05, 0.0)      # a 50 mm step up at 5 m
    >>> r = ride_response(load_tractor(), 2.0, step, 10.0, 200.0, damping=(4e3, 8e3))
    >>> round(float(r.z[0]), 6), round(float(r.z[-1]), 3)   # settles 50 mm higher
    (0.0, -0.05)
    """
    mdl = _as_model(system)
    if damping is not None:
        mdl = mdl.with_damping(*_damping(damping))
    lim = RIDE_LIMITS
    u = v.in_range("speed", speed, 0.0, lim["speed"], "m/s", lo_open=True, scalar=True)
    dur = v.in_range("duration", duration, 0.0, lim["duration"], "s", lo_open=True, scalar=True)
    fs = v.in_range(
        "sample_rate", sample_rate, 0.0, lim["sample_rate"], "Hz", lo_open=True, scalar=True
    )
    initial = v.choice("initial", initial, ("static", "zero"))
    parametric = v.flag("parametric", parametric)
    modes = natural_frequencies(mdl)
    if not np.all(modes.stable):
        raise PhysicalLimitError("a bounce-pitch mode is unstable; no ride response")
    f_hi = float(np.max(modes.frequency))
    if fs <= 2 * f_hi:
        raise InputError(
            "sample_rate", fs, f"> 2 x the highest natural frequency = {2 * f_hi:.3g} Hz", "Hz"
        )
    n = int(math.floor(dur * fs + 1e-9)) + 1
    if n < 2:
        raise InputError(
            "sample_rate", fs, f">= 1/duration = {1 / dur:.3g} Hz (at least 2 samples)", "Hz"
        )
    most = lim["samples_parametric" if parametric else "samples"]
    if n > most:
        raise InputError(
            "sample_rate", fs, f"<= {(most - 1) / dur:.4g} Hz (at most {most} samples)", "Hz"
        )
    fn, (xlo, xhi) = _profile_function(profile)
    L = mdl.wheelbase
    if x0 is None:
        x0 = 0.0 if callable(profile) else xlo + L
    x0 = v.in_range("x0", x0, -lim["position"], lim["position"], "m", scalar=True)
    t = np.arange(n) / fs
    xf = x0 + u * t
    xr = xf - L
    if xr[0] < xlo - 1e-12 or xf[-1] > xhi + 1e-12:
        raise InputError(
            "profile",
            f"x from {xlo:g} to {xhi:g} m",
            f"a profile covering {xr[0]:g} to {xf[-1]:g} m (rear tyre at start to "
            "front tyre at the end)",
            "",
        )
    sampled = not callable(profile)
    zg = np.stack([_eval_profile(fn, xf, sampled), _eval_profile(fn, xr, sampled)], axis=-1)
    a, b0, b1 = mdl.state_space()
    kmat, kg = mdl.stiffness_matrix, mdl.ground_stiffness_matrix
    x_init = np.zeros(4)
    if initial == "static":
        x_init[:2] = np.linalg.solve(kmat, kg @ zg[0])
    zg_dot = np.gradient(zg, t, axis=0)
    if not parametric:
        # xi = x - B1 z_g removes the input derivative: xi' = A xi + (A B1 + B0) z_g (exact)
        ad, g0, g1 = _foh(a, a @ b1 + b0, 1.0 / fs)
        forcing = _rows(zg[:-1], g0) + _rows(zg[1:], g1)
        xi = _recur(ad, x_init - b1 @ zg[0], forcing)
        states = xi + _rows(zg, b1)
        method = "exact"
    else:
        # classical 4th-order Runge-Kutta, two steps per sample interval; on each interval
        # the ground input is linear in time, so the right-hand side is smooth there
        i = mdl.pitch_inertia
        slope = np.diff(zg, axis=0) * fs  # (n-1, 2) = z_g'
        kpar = np.array([mdl.K_f * mdl.b2, mdl.K_r * mdl.b1]) / i
        cpar = np.array([mdl.C_f * mdl.b2, mdl.C_r * mdl.b1]) / i
        sub = 2
        h = 1.0 / fs / sub
        states = np.empty((n, 4))
        states[0] = cur = x_init.copy()
        at = a.T
        for k in range(n - 1):
            zd = slope[k]
            base_d = b1 @ zd
            cz = cpar @ zd
            for j in range(sub):
                z0 = zg[k] + zd * (j * h)
                zm = z0 + zd * (0.5 * h)
                z1 = z0 + zd * h
                f0 = b0 @ z0 + base_d
                fm = b0 @ zm + base_d
                f1 = b0 @ z1 + base_d
                p0, pm, p1 = kpar @ z0 + cz, kpar @ zm + cz, kpar @ z1 + cz
                k1 = cur @ at + f0
                k1[3] -= p0 * cur[1]
                y = cur + 0.5 * h * k1
                k2 = y @ at + fm
                k2[3] -= pm * y[1]
                y = cur + 0.5 * h * k2
                k3 = y @ at + fm
                k3[3] -= pm * y[1]
                y = cur + h * k3
                k4 = y @ at + f1
                k4[3] -= p1 * y[1]
                cur = cur + (h / 6.0) * (k1 + 2 * k2 + 2 * k3 + k4)
            states[k + 1] = cur
        method = "rk4 (parametric K8)"
    acc = _rows(states, a) + _rows(zg, b0) + _rows(zg_dot, b1)
    if parametric:
        acc[:, 3] -= (
            (
                (mdl.K_f * zg[:, 0] + mdl.C_f * zg_dot[:, 0]) * mdl.b2
                + (mdl.K_r * zg[:, 1] + mdl.C_r * zg_dot[:, 1]) * mdl.b1
            )
            / mdl.pitch_inertia
            * states[:, 1]
        )
    return RideResponse(
        t,
        states[:, 0],
        states[:, 1],
        states[:, 2],
        states[:, 3],
        acc[:, 2],
        acc[:, 3],
        zg[:, 0],
        zg[:, 1],
        mdl.a1,
        mdl.a2,
        method,
    )


# ---------------------------------------------------------------- road lope
@result
class RoadLopeSpeeds(Result):
    """Travel speeds at which a once-per-revolution tyre out-of-roundness excites each
    natural frequency (problem 14.9(b)).

    Attributes
    ----------
    front, rear : ndarray, m/s -- ``front[j]``, ``rear[j]``: the speed at which the front
        (rear) tyres excite mode j
    frequency : ndarray, Hz -- the natural frequencies

    Examples
    --------
    >>> RoadLopeSpeeds(np.array([7.13, 10.42]), np.array([9.4, 13.73]), np.array([1.68, 2.45]))
    RoadLopeSpeeds(front=array(shape=(2,), 7.13..10.42 m/s), rear=array(shape=(2,), 9.4..13.73 m/s), frequency=array(shape=(2,), 1.68..2.45 Hz))
    """

    _units = {"front": "m/s", "rear": "m/s", "frequency": "Hz"}

    front: np.ndarray
    rear: np.ndarray
    frequency: np.ndarray


def road_lope_speeds(tractor, frequencies=None):
    """Speeds ``v = f x rolling circumference`` (no slip) for front and rear tyres
    (problem 14.9(b)).

    Parameters
    ----------
    tractor : Tractor
    frequencies : array_like, Hz, optional -- 0 < f <= 1000; default the tractor's
        natural frequencies

    >>> from tractorlib import load_tractor
    >>> s = road_lope_speeds(load_tractor())
    >>> s.front.round(2).tolist(), s.rear.round(2).tolist()
    ([7.13, 10.42], [9.4, 13.73])
    """
    _tractor(tractor)
    if frequencies is None:
        f = natural_frequencies(tractor).frequency
        if not np.all(np.isfinite(f)):
            raise PhysicalLimitError("a bounce-pitch mode is unstable; no natural frequency")
    else:
        f = np.asarray(v.in_range("frequencies", frequencies, 0.0, 1e3, "Hz", lo_open=True), float)
    return RoadLopeSpeeds(
        f * tractor.front.tire.rolling_circumference, f * tractor.rear.tire.rolling_circumference, f
    )
