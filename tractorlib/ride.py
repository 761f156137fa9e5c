"""Bounce--pitch ride vibration of an unsuspended tractor (section 14.7, eqs 14.30--14.45).

The tractor is a rigid body on two tyre "axles", each a linear spring (rate ``K_f``,
``K_r``, summed over the tyres of the axle) in parallel with a viscous damper (``C_f``,
``C_r``). It has two degrees of freedom: bounce ``z`` of the CG and pitch ``theta``.

Sign conventions (EQUATIONS.md, sections 0 and 8):

* ``z`` is positive **downward** (into the ground), like the book's Z axis;
* ``theta`` is positive **nose-up** (counter-clockwise in the side view, tractor facing
  right);
* the ground inputs ``z_gf``, ``z_gr`` under the front and rear tyres are positive
  downward too: a pothole is positive, a bump negative;
* a point a distance ``x`` ahead of the CG moves ``z - x*theta`` downward, so a mode
  pivots about its node ``x = Z/Theta`` ahead of the CG (negative: behind the CG).

Geometry used (all from the :class:`~tractorlib.tractor.Tractor`): ``a1 = h1t cos(theta1t)``
(CG ahead of the rear axle), ``a2 = h2t cos(theta2t) = L - a1`` (front axle ahead of the
CG), ``b1 = h1t sin(theta1t)`` (CG above the rear-axle centre) and ``b2 = h2t sin(theta2t)``
(front-axle centre below the CG).

The linearised equations (14.36--14.37) in matrix form are ``M q'' + C q' + K q = K_g z_g
+ C_g z_g'`` with ``q = (z, theta)``, ``M = diag(m_t, I_yyt)`` and ``z_g = (z_gf, z_gr)``.
The coefficients K1..K8 of the book are the rows of ``M^-1 C`` and ``M^-1 K``.

**On symmetry.** The book's coefficient matrix ``[[K3, K4], [K7, K8]] = M^-1 K`` is not
symmetric (``K4 = k/m_t`` but ``K7 = k/I_yyt`` with the same ``k = K_r a1 - K_f a2``).
The physical stiffness matrix ``K = M [[K3, K4], [K7, K8]]`` *is* symmetric, also with
the static-load terms of K8: those terms (``-R_fs b2 - R_rs b1``, the change of the tyre
forces' moment arms with pitch, a geometric stiffness like an inverted pendulum's) only
add to the pitch--pitch entry. So the free vibration is a symmetric-definite generalised
eigenproblem ``K phi = omega^2 M phi``, solved with :func:`scipy.linalg.eigh`
(:func:`modes_eigen`), and that agrees with the book's quadratic formula (14.44) to
rounding. The ground-input terms of K8 make the pitch stiffness *time-varying* (a
parametric term, product of pitch with the ground input); they are kept only in
``ride_response(..., parametric=True)``; every other function here is the linear
time-invariant model about static equilibrium.

For the homework tractor (problem 14.9) the 1.68 Hz mode pivots about a node 0.71 m
behind the CG, between the axles near the rear axle: mostly pitch, the front end moving
about 4.5 times as much as the rear and in opposite phase. The 2.45 Hz mode has its node
3.9 m ahead of the CG, beyond the front axle: mostly bounce, both axles in phase, the
rear more.

Examples
--------
>>> from tractorlib import load_tractor
>>> from tractorlib import ride
>>> t = load_tractor()
>>> k = ride.tire_spring_rates(t)
>>> round(k.front_per_tire / 1e3), round(k.rear_per_tire / 1e3)     # kN/m, problem 14.9(a)
(353, 379)
>>> modes = ride.natural_frequencies(t)
>>> [round(float(f), 2) for f in modes.frequency]                    # Hz
[1.68, 2.45]
>>> [round(float(x), 3) for x in modes.node]  # node positions, m ahead of the CG
[-0.706, 3.926]
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy import linalg

from . import _validate as v
from .errors import InputError

__all__ = [
    "SpringRates",
    "tire_spring_rates",
    "RideModel",
    "ride_model",
    "natural_frequencies",
    "NaturalModes",
    "modes_eigen",
    "mode_frames",
    "ModeFrames",
    "road_lope_speeds",
    "RoadLopeSpeeds",
    "frequency_response",
    "FrequencyResponse",
    "ride_response",
    "RideResponse",
]


# ------------------------------------------------------------------ tyre spring rates
@dataclass(frozen=True)
class SpringRates:
    """Tyre vertical spring rates at the static loads, N/m.

    ``front_per_tire`` and ``rear_per_tire`` are one tyre's rate (the homework's printed
    K_f = 353, K_r = 379 kN/m); ``K_f`` and ``K_r`` are the axle totals used in the model
    (per tyre x number of tyres on the axle, Fig. 14.7).
    """

    front_per_tire: float
    rear_per_tire: float
    front_tires: int
    rear_tires: int

    @property
    def K_f(self):
        """Front axle total, N/m."""
        return self.front_per_tire * self.front_tires

    @property
    def K_r(self):
        """Rear axle total, N/m."""
        return self.rear_per_tire * self.rear_tires


def tire_spring_rates(tractor):
    """Tyre spring rates from the load--deflection law at the static axle loads.

    Each tyre carries its share of the static axle load (eqs 14.32--14.33, split equally
    among the tyres of the axle); its rate is ``dW/d(delta)`` of the tyre's deflection law
    there (the Problem 13.3 stand-in, see TIRE_DEFLECTION.md).

    Parameters
    ----------
    tractor : Tractor

    Returns
    -------
    SpringRates

    >>> from tractorlib import load_tractor
    >>> k = tire_spring_rates(load_tractor())
    >>> round(k.K_f / 1e3, 1), round(k.K_r / 1e3, 1)     # axle totals, kN/m
    (705.8, 1515.0)
    """
    r_fs, r_rs = tractor.static_axle_loads
    nf, nr = tractor.front.tires, tractor.rear.tires
    return SpringRates(
        float(tractor.front.tire.spring_rate(r_fs / nf)),
        float(tractor.rear.tire.spring_rate(r_rs / nr)),
        nf,
        nr,
    )


# ------------------------------------------------------------------------ the model
@dataclass(frozen=True)
class RideModel:
    """The linear bounce--pitch model of section 14.7. SI units.

    Parameters
    ----------
    mass : float, kg -- m_t
    pitch_inertia : float, kg m^2 -- I_yyt about the tractor CG
    wheelbase : float, m -- L
    cg_ahead : float, m -- a1 = h1t cos(theta1t), CG ahead of the rear axle, 0 < a1 < L
    cg_height : float, m -- b1 = h1t sin(theta1t), CG above the rear-axle centre
    front_drop : float, m -- b2 = h2t sin(theta2t), front-axle centre below the CG
    K_f, K_r : float, N/m -- axle-total tyre spring rates (> 0)
    C_f, C_r : float, N s/m -- axle-total damping rates (>= 0, default 0)
    gravity : float, m/s^2

    >>> m = RideModel(10000.0, 28000.0, 2.7, 1.2, 0.2, 0.4, 7e5, 1.5e6)
    >>> round(m.coefficients()["K3"], 1)
    220.0
    """

    mass: float
    pitch_inertia: float
    wheelbase: float
    cg_ahead: float
    cg_height: float
    front_drop: float
    K_f: float
    K_r: float
    C_f: float = 0.0
    C_r: float = 0.0
    gravity: float = 9.806

    def __post_init__(self):
        v.positive("mass", self.mass, "kg")
        v.positive("pitch_inertia", self.pitch_inertia, "kg m^2")
        v.positive("wheelbase", self.wheelbase, "m")
        v.in_range("cg_ahead", self.cg_ahead, 0.0, self.wheelbase, "m", lo_open=True, hi_open=True)
        v.in_range("cg_height", self.cg_height, -5.0, 5.0, "m")
        v.in_range("front_drop", self.front_drop, -5.0, 5.0, "m")
        v.positive("K_f", self.K_f, "N/m")
        v.positive("K_r", self.K_r, "N/m")
        v.nonnegative("C_f", self.C_f, "N s/m")
        v.nonnegative("C_r", self.C_r, "N s/m")
        v.in_range("gravity", self.gravity, 0.0, 30.0, "m/s^2", lo_open=True)
        for name in (
            "mass",
            "pitch_inertia",
            "wheelbase",
            "cg_ahead",
            "cg_height",
            "front_drop",
            "K_f",
            "K_r",
            "C_f",
            "C_r",
            "gravity",
        ):
            object.__setattr__(self, name, float(getattr(self, name)))

    # geometry
    @property
    def a1(self):
        """h1t cos(theta1t): CG ahead of the rear axle, m."""
        return self.cg_ahead

    @property
    def a2(self):
        """h2t cos(theta2t) = L - a1: front axle ahead of the CG, m."""
        return self.wheelbase - self.cg_ahead

    @property
    def b1(self):
        """h1t sin(theta1t): CG above the rear-axle centre, m."""
        return self.cg_height

    @property
    def b2(self):
        """h2t sin(theta2t): front-axle centre below the CG, m."""
        return self.front_drop

    @property
    def weight(self):
        return self.mass * self.gravity

    @property
    def static_loads(self):
        """(R_fs, R_rs), N (eqs 14.32--14.33)."""
        w = self.weight
        return w * self.a1 / self.wheelbase, w * self.a2 / self.wheelbase

    def with_damping(self, C_f=0.0, C_r=0.0):
        """A copy with other axle damping rates (N s/m)."""
        return replace(self, C_f=C_f, C_r=C_r)

    def coefficients(self, z_gf=0.0, z_gr=0.0, zdot_gf=0.0, zdot_gr=0.0):
        """K1..K8 of eqs 14.36--14.37, as a dict.

        K8 includes the static-load terms and, when ground inputs are given (m, m/s,
        positive downward; scalars or arrays), their parametric terms. With no ground
        input it is the free-vibration K8.

        >>> m = RideModel(10000.0, 28000.0, 2.7, 1.2, 0.2, 0.4, 7e5, 1.5e6)
        >>> k = m.coefficients()
        >>> round(k["K4"] * m.mass, 6) == round(k["K7"] * m.pitch_inertia, 6)
        True
        """
        m, i = self.mass, self.pitch_inertia
        a1, a2, b1, b2 = self.a1, self.a2, self.b1, self.b2
        kf, kr, cf, cr = self.K_f, self.K_r, self.C_f, self.C_r
        r_fs, r_rs = self.static_loads
        ff = r_fs - kf * np.asarray(z_gf, float) - cf * np.asarray(zdot_gf, float)
        fr = r_rs - kr * np.asarray(z_gr, float) - cr * np.asarray(zdot_gr, float)
        k8 = (kf * a2**2 + kr * a1**2 - ff * b2 - fr * b1) / i
        return {
            "K1": (cf + cr) / m,
            "K2": (cr * a1 - cf * a2) / m,
            "K3": (kf + kr) / m,
            "K4": (kr * a1 - kf * a2) / m,
            "K5": (cr * a1 - cf * a2) / i,
            "K6": (cf * a2**2 + cr * a1**2) / i,
            "K7": (kr * a1 - kf * a2) / i,
            "K8": float(k8) if k8.ndim == 0 else k8,
        }

    # matrices, q = (z, theta), z_g = (z_gf, z_gr)
    @property
    def mass_matrix(self):
        """M = diag(m_t, I_yyt)."""
        return np.diag([self.mass, self.pitch_inertia])

    @property
    def stiffness_matrix(self):
        """K (symmetric; includes the static-load terms of K8), N/m, N, N m/rad."""
        a1, a2, kf, kr = self.a1, self.a2, self.K_f, self.K_r
        r_fs, r_rs = self.static_loads
        c = kr * a1 - kf * a2
        return np.array(
            [[kf + kr, c], [c, kf * a2**2 + kr * a1**2 - r_fs * self.b2 - r_rs * self.b1]]
        )

    @property
    def damping_matrix(self):
        """C (symmetric), N s/m etc."""
        a1, a2, cf, cr = self.a1, self.a2, self.C_f, self.C_r
        c = cr * a1 - cf * a2
        return np.array([[cf + cr, c], [c, cf * a2**2 + cr * a1**2]])

    @property
    def ground_stiffness_matrix(self):
        """K_g: generalised force per unit ground input (columns: front, rear)."""
        return np.array([[self.K_f, self.K_r], [-self.K_f * self.a2, self.K_r * self.a1]])

    @property
    def ground_damping_matrix(self):
        """C_g: generalised force per unit ground-input velocity (columns: front, rear)."""
        return np.array([[self.C_f, self.C_r], [-self.C_f * self.a2, self.C_r * self.a1]])

    def state_space(self):
        """First-order form ``x' = A x + B0 z_g + B1 z_g'`` with ``x = (z, theta, z', theta')``.

        Returns (A, B0, B1), shapes (4, 4), (4, 2), (4, 2).
        """
        minv = np.diag([1 / self.mass, 1 / self.pitch_inertia])
        a = np.zeros((4, 4))
        a[:2, 2:] = np.eye(2)
        a[2:, :2] = -minv @ self.stiffness_matrix
        a[2:, 2:] = -minv @ self.damping_matrix
        b0 = np.zeros((4, 2))
        b0[2:] = minv @ self.ground_stiffness_matrix
        b1 = np.zeros((4, 2))
        b1[2:] = minv @ self.ground_damping_matrix
        return a, b0, b1


def ride_model(tractor, K_f=None, K_r=None, C_f=0.0, C_r=0.0):
    """The :class:`RideModel` of a tractor.

    Parameters
    ----------
    tractor : Tractor
    K_f, K_r : float, N/m, optional -- axle-total spring rates; default from the tyres'
        load--deflection law at the static loads (:func:`tire_spring_rates`)
    C_f, C_r : float, N s/m -- axle-total damping rates; default 0 (the book's free,
        undamped analysis). Radial farm tyres give damping ratios of a few per cent.

    >>> from tractorlib import load_tractor
    >>> m = ride_model(load_tractor())
    >>> round(m.b2 * 1e3, 1)      # front-axle centre below the CG, mm
    406.2
    """
    if K_f is None or K_r is None:
        rates = tire_spring_rates(tractor)
        K_f = rates.K_f if K_f is None else K_f
        K_r = rates.K_r if K_r is None else K_r
    return RideModel(
        tractor.mass,
        tractor.pitch_inertia,
        tractor.wheelbase,
        tractor.cg_ahead,
        tractor.cg_height,
        tractor.front_drop,
        K_f,
        K_r,
        C_f,
        C_r,
        tractor.gravity,
    )


def _as_model(system):
    if isinstance(system, RideModel):
        return system
    if hasattr(system, "front_drop") and hasattr(system, "pitch_inertia"):
        return ride_model(system)
    raise InputError("system", type(system).__name__, "a RideModel or a Tractor")


# ---------------------------------------------------------------- free vibration
@dataclass(frozen=True)
class NaturalModes:
    """Natural frequencies and mode shapes (eqs 14.44--14.45); last axis = mode (low, high).

    Attributes
    ----------
    omega : ndarray, rad/s
    frequency : ndarray, Hz
    ratio : ndarray, m/rad -- Z/Theta of each mode (z down, theta nose-up); +-inf for a
        pure bounce mode, 0 for a pure pitch mode
    status : ndarray of str -- ``"ok"``, or ``"unstable"`` where omega^2 <= 0 (the
        static-load terms outweigh the tyres' pitch stiffness: the tractor would topple
        like an inverted pendulum). There omega and frequency are NaN -- by this status,
        never silently.
    """

    omega: np.ndarray
    frequency: np.ndarray
    ratio: np.ndarray
    status: np.ndarray

    @property
    def node(self):
        """Node of each mode, m ahead of the CG (= Z/Theta; negative = behind the CG)."""
        return self.ratio

    @property
    def stable(self):
        return self.status == "ok"

    @property
    def f1(self):
        return self.frequency[..., 0]

    @property
    def f2(self):
        return self.frequency[..., 1]


def natural_frequencies(system, K_f=None, K_r=None):
    """Undamped natural frequencies and mode shapes, vectorised over spring rates.

    Solves the frequency equation ``(K3 - w^2)(K8 - w^2) - K4 K7 = 0`` (14.44) in closed
    form, and the amplitude ratio Z/Theta (14.45) for each root. The low root is taken as
    ``(K3 K8 - K4 K7) / w_high^2`` to avoid cancellation.

    Parameters
    ----------
    system : Tractor or RideModel
    K_f, K_r : float or array_like, N/m, optional -- axle-total spring rates replacing
        the model's; arrays broadcast, so 10 000 pairs cost one call

    Returns
    -------
    NaturalModes -- arrays of shape ``broadcast(K_f, K_r).shape + (2,)``

    >>> import numpy as np
    >>> from tractorlib import load_tractor
    >>> t = load_tractor()
    >>> m = natural_frequencies(t, K_f=np.array([2, 4]) * 353e3, K_r=4 * 379e3)
    >>> np.round(m.frequency, 2).tolist()
    [[1.68, 2.45], [2.15, 2.71]]
    """
    mdl = _as_model(system)
    kf = mdl.K_f if K_f is None else np.asarray(v.positive("K_f", K_f, "N/m"))
    kr = mdl.K_r if K_r is None else np.asarray(v.positive("K_r", K_r, "N/m"))
    kf, kr = np.broadcast_arrays(np.asarray(kf, float), np.asarray(kr, float))
    m, i, a1, a2 = mdl.mass, mdl.pitch_inertia, mdl.a1, mdl.a2
    r_fs, r_rs = mdl.static_loads
    k3 = (kf + kr) / m
    c = kr * a1 - kf * a2
    k4, k7 = c / m, c / i
    k8 = (kf * a2**2 + kr * a1**2 - r_fs * mdl.b2 - r_rs * mdl.b1) / i
    s = k3 + k8
    disc = np.sqrt((k3 - k8) ** 2 + 4 * k4 * k7)  # = sqrt(s^2 - 4 p) >= 0
    p = k3 * k8 - k4 * k7
    w2_hi = 0.5 * (s + disc)
    with np.errstate(divide="ignore", invalid="ignore"):
        w2_lo = np.where(w2_hi > 0, p / np.where(w2_hi > 0, w2_hi, 1.0), 0.5 * (s - disc))
        w2 = np.stack([w2_lo, w2_hi], axis=-1)
        ok = np.all(w2 > 0, axis=-1)
        omega = np.where(w2 > 0, np.sqrt(np.abs(w2)), np.nan)
        # mode vector: (K4, w^2 - K3) or (w^2 - K8, K7), whichever is better conditioned
        k3e, k4e, k7e, k8e = (x[..., None] for x in (k3, k4, k7, k8))
        v1z, v1t = k4e * np.ones_like(w2), w2 - k3e
        v2z, v2t = w2 - k8e, k7e * np.ones_like(w2)
        use1 = np.hypot(v1z, v1t) >= np.hypot(v2z, v2t)
        zz, tt = np.where(use1, v1z, v2z), np.where(use1, v1t, v2t)
        ratio = np.where(tt != 0, zz / np.where(tt != 0, tt, 1.0), np.inf)
    status = np.where(ok, "ok", "unstable")
    return NaturalModes(omega, omega / (2 * math.pi), ratio, status)


def modes_eigen(system):
    """Natural frequencies and modes from the generalised eigenproblem ``K phi = w^2 M phi``.

    K and M are symmetric (see the module notes), so :func:`scipy.linalg.eigh` applies.
    A cross-check of :func:`natural_frequencies`.

    Returns
    -------
    omega : ndarray (2,), rad/s, ascending
    vectors : ndarray (2, 2), column j = (Z, Theta) of mode j, M-normalised

    Raises
    ------
    PhysicalLimitError -- if a mode is unstable (omega^2 <= 0)

    >>> import numpy as np
    >>> from tractorlib import load_tractor
    >>> w, phi = modes_eigen(load_tractor())
    >>> (w / (2 * np.pi)).round(2).tolist()
    [1.68, 2.45]
    """
    from .errors import PhysicalLimitError

    mdl = _as_model(system)
    w2, vec = linalg.eigh(mdl.stiffness_matrix, mdl.mass_matrix)
    if np.any(w2 <= 0):
        raise PhysicalLimitError(
            f"a bounce-pitch mode is unstable (omega^2 = {w2.min():.4g} "
            "1/s^2): the static-load pitch terms exceed the tyre stiffness"
        )
    return np.sqrt(w2), vec


# ---------------------------------------------------------------- mode frames
@dataclass(frozen=True)
class ModeFrames:
    """Displacements of points of the tractor in its modes, for drawings and animations.

    Attributes
    ----------
    x : ndarray (n_x,), m -- positions ahead of the CG (default: rear axle, CG, front axle)
    phase : ndarray (n_p,) or (2, n_p), rad -- (2, n_p) when the frames were asked by time
    z : ndarray (2, n_p), m -- bounce of the CG (down positive), per mode and phase
    theta : ndarray (2, n_p), rad -- pitch (nose-up positive)
    displacement : ndarray (2, n_p, n_x), m -- downward displacement ``z - x theta``
    frequency : ndarray (2,), Hz
    node : ndarray (2,), m ahead of the CG
    """

    x: np.ndarray
    phase: np.ndarray
    z: np.ndarray
    theta: np.ndarray
    displacement: np.ndarray
    frequency: np.ndarray
    node: np.ndarray

    @property
    def rise(self):
        """Upward displacement (for plotting with y up), m."""
        return -self.displacement


def mode_frames(system, phase=None, amplitude=0.05, x=None, t=None):
    """Mode-shape frames: each mode drawn at ``sin(phase)`` of a given amplitude.

    Each mode is scaled so that the largest displacement among the points ``x`` is
    ``amplitude`` and its sign is fixed so that the pitch is nose-up at ``phase = pi/2``
    (bounce downward for a pure bounce mode). The "double exposure" still of Fig. 14.15
    is ``phase = [pi/2, 3 pi/2]`` over the undisturbed outline.

    Parameters
    ----------
    system : Tractor or RideModel
    phase : array_like, rad -- default 48 steps over one cycle (``omega t``)
    amplitude : float, m (> 0)
    x : array_like, m, optional -- positions ahead of the CG; default (-a1, 0, a2):
        rear axle, CG, front axle
    t : array_like, s, optional -- times instead of phases: mode j is then drawn at
        phase ``omega_j t`` (each at its own frequency; ``phase`` must be None), and
        ``ModeFrames.phase`` has shape (2, n_t)

    Returns
    -------
    ModeFrames

    >>> import numpy as np
    >>> from tractorlib import load_tractor
    >>> f = mode_frames(load_tractor(), phase=[np.pi / 2, 3 * np.pi / 2], amplitude=0.1)
    >>> np.round(f.displacement[0], 3).tolist()       # low mode: rear, CG, front
    [[0.022, -0.032, -0.1], [-0.022, 0.032, 0.1]]
    """
    mdl = _as_model(system)
    amp = v.positive("amplitude", amplitude, "m")
    if t is not None and phase is not None:
        raise InputError("phase", "given with t", "None when t is given (one or the other)")
    if t is None:
        ph = np.atleast_1d(
            np.asarray(
                v.finite(
                    "phase", 2 * np.pi * np.arange(48) / 48 if phase is None else phase, "rad"
                ),
                float,
            )
        )
    else:
        tt = np.atleast_1d(np.asarray(v.finite("t", t, "s"), float))
    xs = np.atleast_1d(
        np.asarray(v.finite("x", [-mdl.a1, 0.0, mdl.a2] if x is None else x, "m"), float)
    )
    modes = natural_frequencies(mdl)
    if not np.all(modes.stable):
        from .errors import PhysicalLimitError

        raise PhysicalLimitError("a bounce-pitch mode is unstable; it has no vibration shape")
    zs, ts = [], []
    for r in modes.ratio:
        zt = np.array([1.0, 0.0]) if np.isinf(r) else np.array([r, 1.0])
        peak = np.max(np.abs(zt[0] - xs * zt[1]))
        if peak <= 1e-12 * (abs(zt[0]) + np.max(np.abs(xs)) * abs(zt[1])):
            raise InputError("x", xs.tolist(), "positions not all at a mode's node", "m")
        zt = zt / peak
        zs.append(amp * zt[0])
        ts.append(amp * zt[1])
    if t is not None:
        ph = modes.omega[:, None] * tt[None, :]
    s = np.sin(ph) * np.ones((2, 1))
    z = np.asarray(zs)[:, None] * s
    th = np.asarray(ts)[:, None] * s
    disp = z[..., None] - th[..., None] * xs
    return ModeFrames(xs, ph, z, th, disp, modes.frequency, modes.node)


# ---------------------------------------------------------------- road lope
@dataclass(frozen=True)
class RoadLopeSpeeds:
    """Travel speeds (m/s) at which a once-per-revolution tyre out-of-roundness excites each
    natural frequency: ``front[j]``, ``rear[j]`` for mode j."""

    front: np.ndarray
    rear: np.ndarray
    frequency: np.ndarray


def road_lope_speeds(tractor, frequencies=None):
    """Speeds ``v = f x rolling circumference`` (no slip) for front and rear tyres
    (problem 14.9(b)).

    Parameters
    ----------
    tractor : Tractor
    frequencies : array_like, Hz, optional -- default the tractor's natural frequencies

    >>> from tractorlib import load_tractor
    >>> s = road_lope_speeds(load_tractor())
    >>> s.front.round(2).tolist(), s.rear.round(2).tolist()
    ([7.13, 10.42], [9.4, 13.73])
    """
    if frequencies is None:
        f = natural_frequencies(tractor).frequency
        if not np.all(np.isfinite(f)):
            from .errors import PhysicalLimitError

            raise PhysicalLimitError("a bounce-pitch mode is unstable; no natural frequency")
    else:
        f = np.asarray(v.positive("frequencies", frequencies, "Hz"), float)
    return RoadLopeSpeeds(
        f * tractor.front.tire.rolling_circumference, f * tractor.rear.tire.rolling_circumference, f
    )


# ---------------------------------------------------------------- frequency response
@dataclass(frozen=True)
class FrequencyResponse:
    """Complex bounce (m per m of ground input) and pitch (rad per m) amplitudes.

    Shapes are ``broadcast(frequency, speed)``. ``abs(bounce)`` is the bounce
    transmissibility; it tends to 1 as the frequency tends to 0.
    """

    frequency: np.ndarray
    speed: np.ndarray
    bounce: np.ndarray
    pitch: np.ndarray


def frequency_response(system, frequency, speed):
    """Steady harmonic response to a ground wave ``z_gf = e^{i w t}``, ``z_gr = z_gf(t - L/u)``.

    Linear model (14.36--14.37 without the parametric K8 terms), solved for each
    frequency and speed: ``(K - w^2 M + i w C) q = (K_g + i w C_g) (1, e^{-i w L/u})``.
    Undamped resonance gives an infinite amplitude (exactly at ``w`` = a natural frequency).

    Parameters
    ----------
    system : Tractor or RideModel
    frequency : array_like, Hz, >= 0
    speed : array_like, m/s, > 0 -- broadcast against ``frequency``

    Returns
    -------
    FrequencyResponse

    >>> import numpy as np
    >>> from tractorlib import load_tractor
    >>> r = frequency_response(ride_model(load_tractor(), C_f=4e3, C_r=8e3), [0.01, 1.0], 5.0)
    >>> np.round(np.abs(r.bounce), 3).tolist()
    [1.0, 0.132]
    """
    mdl = _as_model(system)
    f = np.asarray(v.nonnegative("frequency", frequency, "Hz"), float)
    u = np.asarray(v.positive("speed", speed, "m/s"), float)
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
@dataclass(frozen=True)
class RideResponse:
    """Time response to a terrain profile. SI; z, z_g down positive, theta nose-up.

    Attributes: ``t`` (s), ``z`` (m), ``theta`` (rad), ``z_dot``, ``theta_dot``,
    ``z_gf``, ``z_gr`` (ground inputs under the front and rear tyres, m), ``a1``, ``a2``
    (axle positions behind / ahead of the CG, m), ``z_ddot``, ``theta_ddot``
    (accelerations; the ground-velocity part uses finite differences of the sampled
    input when damping is non-zero).
    """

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
        """Downward displacement of the point ``x`` m ahead of the CG: ``z - x theta``."""
        return self.z - float(x) * self.theta

    @property
    def front_axle(self):
        return self.at(self.a2)

    @property
    def rear_axle(self):
        return self.at(-self.a1)


def _profile_function(profile):
    """Return f(x) -> z for a callable or a sampled (x, z) profile, and its x range."""
    if callable(profile):
        return profile, (-math.inf, math.inf)
    try:
        xs, zs = profile
        xs = np.asarray(v.finite("profile x", xs, "m"), float)
        zs = np.asarray(v.finite("profile z", zs, "m"), float)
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


def _eval_profile(fn, x):
    z = np.asarray(fn(x), float)
    if z.shape != x.shape:
        z = np.asarray([float(fn(xi)) for xi in x])
    if not np.all(np.isfinite(z)):
        raise InputError("profile", "non-finite values", "finite ground displacements", "m")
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
    from scipy.signal import lfilter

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
    speed : float, m/s, > 0 -- u
    profile : callable or (x, z) -- ground displacement (m, **positive downward**) versus
        position (m): a vectorised function ``z_g(x)`` or sampled arrays (linearly
        interpolated; must cover every position the tyres reach)
    duration : float, s, > 0
    sample_rate : float, Hz -- output rate; must exceed twice the highest natural
        frequency and give at least 2 samples
    damping : (C_f, C_r), N s/m, optional -- replaces the model's damping
    x0 : float, m, optional -- front-tyre position at t = 0; default 0 for a callable
        profile, the first sample + L for a sampled one (both tyres on the profile)
    parametric : bool -- False (default): the linear time-invariant model, integrated
        exactly (matrix exponential with the ground input linearly interpolated between
        samples; exact for a piecewise-linear profile). True: keep the ground-input
        terms of K8 (time-varying pitch stiffness) and integrate with the classical
        fourth-order Runge--Kutta method, two steps per sample interval (slower, about
        1 s for 60 s at 200 Hz).
    initial : {"static", "zero"} -- start at rest in equilibrium on the initial ground
        heights (default), or with z = theta = 0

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
        try:
            cf, cr = damping
        except (TypeError, ValueError):
            raise InputError("damping", damping, "a pair (C_f, C_r) in N s/m, each >= 0") from None
        mdl = mdl.with_damping(v.nonnegative("C_f", cf, "N s/m"), v.nonnegative("C_r", cr, "N s/m"))
    u = v.positive("speed", speed, "m/s")
    dur = v.positive("duration", duration, "s")
    fs = v.positive("sample_rate", sample_rate, "Hz")
    if initial not in ("static", "zero"):
        raise InputError("initial", repr(initial), "'static' or 'zero'")
    modes = natural_frequencies(mdl)
    if not np.all(modes.stable):
        from .errors import PhysicalLimitError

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
    fn, (xlo, xhi) = _profile_function(profile)
    L = mdl.wheelbase
    if x0 is None:
        x0 = 0.0 if callable(profile) else xlo + L
    x0 = v.finite("x0", x0, "m")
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
    zg = np.stack([_eval_profile(fn, xf), _eval_profile(fn, xr)], axis=-1)  # (n, 2)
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
