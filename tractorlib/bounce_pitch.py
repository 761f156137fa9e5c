"""The bounce--pitch model of section 14.7 and its free vibration (eqs 14.30--14.45).

The linear two-degree-of-freedom model of an unsuspended tractor on its tyres
(:class:`RideModel`, :func:`ride_model`, with the tyre rates of :func:`tire_spring_rates`),
its natural frequencies and modes (:func:`natural_frequencies`, eq. 14.44--14.45, checked by
:func:`modes_eigen`) and mode-shape frames for drawings (:func:`mode_frames`). The sign
conventions and the notes on symmetry are in :mod:`tractorlib.ride`, which re-exports every
public name of this module; the forced responses (and the road-lope speeds of problem
14.9(b), where the tyres force the modes) are in :mod:`tractorlib.ride_forced`.

Examples
--------
>>> from tractorlib import load_tractor
>>> modes = natural_frequencies(load_tractor())
>>> modes
NaturalModes(status='ok', f1=1.678 Hz, f2=2.451 Hz, node=array(shape=(2,), -0.7065..3.926 m))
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
    "SpringRates",
    "tire_spring_rates",
    "RideModel",
    "ride_model",
    "natural_frequencies",
    "NaturalModes",
    "modes_eigen",
    "mode_frames",
    "ModeFrames",
]


#: Valid ranges of the :class:`RideModel` fields, (lo, hi, unit, lo_open): wide enough for
#: any wheeled vehicle, narrow enough that every coefficient and frequency stays finite.
MODEL_RANGES = {
    "mass": (1.0, 1e7, "kg", False),
    "pitch_inertia": (1e-3, 1e10, "kg m^2", False),
    "wheelbase": (0.1, 100.0, "m", False),
    "cg_height": (-5.0, 5.0, "m", False),
    "front_drop": (-5.0, 5.0, "m", False),
    "K_f": (1.0, 1e10, "N/m", False),
    "K_r": (1.0, 1e10, "N/m", False),
    "C_f": (0.0, 1e8, "N s/m", False),
    "C_r": (0.0, 1e8, "N s/m", False),
    "gravity": (0.0, 30.0, "m/s^2", True),
}


def _field(name, value, scalar=True):
    lo, hi, unit, lo_open = MODEL_RANGES[name]
    return v.in_range(name, value, lo, hi, unit, lo_open=lo_open, scalar=scalar)


# ------------------------------------------------------------------ tyre spring rates
@result
class SpringRates(Result):
    """Tyre vertical spring rates at the static loads, N/m.

    ``front_per_tire`` and ``rear_per_tire`` are one tyre's rate (the homework's printed
    K_f = 353, K_r = 379 kN/m); ``K_f`` and ``K_r`` are the axle totals used in the model
    (per tyre x number of tyres on the axle, Fig. 14.7).

    Attributes
    ----------
    front_per_tire, rear_per_tire : float, N/m -- one tyre's rate
    front_tires, rear_tires : int -- tyres on each axle
    K_f, K_r : float, N/m -- axle totals

    Examples
    --------
    >>> SpringRates(353e3, 379e3, 2, 4)
    SpringRates(front_per_tire=3.53e+05 N/m, rear_per_tire=3.79e+05 N/m, K_f=7.06e+05 N/m, K_r=1.516e+06 N/m)
    """

    _summary = ("front_per_tire", "rear_per_tire", "K_f", "K_r")
    _units = {"front_per_tire": "N/m", "rear_per_tire": "N/m", "K_f": "N/m", "K_r": "N/m"}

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
    r_fs, r_rs = _tractor(tractor).static_axle_loads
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
    mass : float, kg -- m_t, 1 to 1e7
    pitch_inertia : float, kg m^2 -- I_yyt about the tractor CG, 1e-3 to 1e10
    wheelbase : float, m -- L, 0.1 to 100
    cg_ahead : float, m -- a1 = h1t cos(theta1t), CG ahead of the rear axle, 0 < a1 < L
    cg_height : float, m -- b1 = h1t sin(theta1t), CG above the rear-axle centre, abs <= 5
    front_drop : float, m -- b2 = h2t sin(theta2t), front-axle centre below the CG, abs <= 5
    K_f, K_r : float, N/m -- axle-total tyre spring rates, 1 to 1e10
    C_f, C_r : float, N s/m -- axle-total damping rates, 0 to 1e8 (default 0)
    gravity : float, m/s^2 -- 0 < g <= 30, default :data:`tractorlib.units.GRAVITY` (the
        book's 9.806)

    Every field is a single number (not a list or an array), kept as a float; the ranges
    are those of ``MODEL_RANGES``.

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
    gravity: float = GRAVITY

    def __post_init__(self):
        for name in MODEL_RANGES:
            object.__setattr__(self, name, float(_field(name, getattr(self, name))))
        x = v.finite("cg_ahead", self.cg_ahead, "m", scalar=True)
        if not 0.0 < x < self.wheelbase:
            raise InputError("cg_ahead", x, f"0 < cg_ahead < wheelbase = {self.wheelbase:g} m", "m")
        object.__setattr__(self, "cg_ahead", float(x))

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
        """A copy with other axle damping rates (N s/m, single numbers 0 to 1e8)."""
        return replace(self, C_f=C_f, C_r=C_r)

    def coefficients(self, z_gf=0.0, z_gr=0.0, zdot_gf=0.0, zdot_gr=0.0):
        """K1..K8 of eqs 14.36--14.37, as a dict.

        K8 includes the static-load terms and, when ground inputs are given, their
        parametric terms. With no ground input it is the free-vibration K8.

        Parameters
        ----------
        z_gf, z_gr : float or array, m -- ground inputs (positive downward), abs <= 100
        zdot_gf, zdot_gr : float or array, m/s -- their rates, abs <= 1e4

        The four broadcast together; K8 then has their shape.

        >>> m = RideModel(10000.0, 28000.0, 2.7, 1.2, 0.2, 0.4, 7e5, 1.5e6)
        >>> k = m.coefficients()
        >>> round(k["K4"] * m.mass, 6) == round(k["K7"] * m.pitch_inertia, 6)
        True
        """
        z = {n: v.in_range(n, x, -100.0, 100.0, "m") for n, x in (("z_gf", z_gf), ("z_gr", z_gr))}
        for n, x in (("zdot_gf", zdot_gf), ("zdot_gr", zdot_gr)):
            z[n] = v.in_range(n, x, -1e4, 1e4, "m/s")
        v.broadcast(**z)
        m, i = self.mass, self.pitch_inertia
        a1, a2, b1, b2 = self.a1, self.a2, self.b1, self.b2
        kf, kr, cf, cr = self.K_f, self.K_r, self.C_f, self.C_r
        r_fs, r_rs = self.static_loads
        ff = r_fs - kf * np.asarray(z["z_gf"]) - cf * np.asarray(z["zdot_gf"])
        fr = r_rs - kr * np.asarray(z["z_gr"]) - cr * np.asarray(z["zdot_gr"])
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
    K_f, K_r : float, N/m, optional -- axle-total spring rates, 1 to 1e10; default from the
        tyres' load--deflection law at the static loads (:func:`tire_spring_rates`)
    C_f, C_r : float, N s/m -- axle-total damping rates, 0 to 1e8; default 0 (the book's
        free, undamped analysis). Radial farm tyres give damping ratios of a few per cent.

    All but ``tractor`` are single numbers (not lists or arrays).

    >>> from tractorlib import load_tractor
    >>> m = ride_model(load_tractor())
    >>> round(m.b2 * 1e3, 1)      # front-axle centre below the CG, mm
    406.2
    """
    _tractor(tractor)
    for name, value in (("K_f", K_f), ("K_r", K_r), ("C_f", C_f), ("C_r", C_r)):
        if value is not None or name[0] == "C":
            _field(name, value)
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
    if isinstance(system, Tractor):
        return ride_model(system)
    raise InputError("system", v._describe(system), "a RideModel or a Tractor")


# ---------------------------------------------------------------- free vibration
@result
class NaturalModes(Result):
    """Natural frequencies and mode shapes (eqs 14.44--14.45); last axis = mode (low, high).

    Attributes
    ----------
    omega : ndarray, rad/s
    frequency : ndarray, Hz
    ratio : ndarray, m/rad -- Z/Theta of each mode (z down, theta nose-up); +-inf for a
        pure bounce mode, 0 for a pure pitch mode
    status : str or ndarray of str -- per set of spring rates (a string for scalar rates):
        ``"ok"``, or ``"unstable"`` where omega^2 <= 0 (the static-load terms outweigh the
        tyres' pitch stiffness: the tractor would topple like an inverted pendulum). There
        omega and frequency are NaN -- by this status, never silently.
    a1, a2 : float or None, m -- rear axle behind and front axle ahead of the CG (for
        :meth:`plot`)
    ok : bool or ndarray -- ``status == "ok"`` (from :class:`~tractorlib.results.Result`)
    stable : bool or ndarray -- the same (the older name)
    node : ndarray, m -- node of each mode ahead of the CG (= ``ratio``)
    f1, f2 : float or ndarray, Hz -- the low and the high natural frequency

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> m = natural_frequencies(load_tractor())
    >>> m.ok, [round(f, 2) for f in m.frequency.tolist()]
    (True, [1.68, 2.45])
    >>> m.shapes[0][1:]                     # (Z, Theta) of the low mode, Theta = 1
    (-0.7064633881891891, 1.0)
    """

    omega: np.ndarray
    frequency: np.ndarray
    ratio: np.ndarray
    status: object
    a1: object = None
    a2: object = None

    _summary = ("status", "f1", "f2", "node")
    _units = {
        "omega": "rad/s",
        "frequency": "Hz",
        "ratio": "m/rad",
        "a1": "m",
        "a2": "m",
        "f1": "Hz",
        "f2": "Hz",
        "node": "m",
    }

    @property
    def node(self):
        """Node of each mode, m ahead of the CG (= Z/Theta; negative = behind the CG)."""
        return self.ratio

    @property
    def stable(self):
        """``status == "ok"`` (the older name of :attr:`ok`)."""
        return np.asarray(self.status) == "ok"

    @property
    def f1(self):
        """Low natural frequency, Hz."""
        return scalar_or_array(self.frequency[..., 0])

    @property
    def f2(self):
        """High natural frequency, Hz."""
        return scalar_or_array(self.frequency[..., 1])

    @property
    def shapes(self):
        """Per mode ``(frequency Hz, Z, Theta)`` with Theta = 1 (``(f, 1, 0)`` for pure
        bounce): the form :func:`tractorlib.drawing.mode_shapes_figure` and
        :func:`tractorlib.drawing.animate_modes` take. One set of modes only."""
        _one_set(self)
        return [
            (float(f), 1.0, 0.0) if np.isinf(r) else (float(f), float(r), 1.0)
            for f, r in zip(self.frequency, self.ratio)
        ]

    def plot(self, ax=None, tractor=None, amplitude=0.15):
        """Draw the mode shapes; see :func:`tractorlib.plotting.plot_natural_modes`."""
        from .plotting import plot_natural_modes

        return plot_natural_modes(self, ax=ax, tractor=tractor, amplitude=amplitude)


def _one_set(modes):
    if np.ndim(modes.status) != 0:
        raise InputError(
            "modes",
            f"status of shape {np.shape(modes.status)}",
            "one set of modes (scalar K_f, K_r)",
        )
    if modes.status != "ok":
        raise PhysicalLimitError("a bounce-pitch mode is unstable; it has no vibration shape")


def natural_frequencies(system, K_f=None, K_r=None):
    """Undamped natural frequencies and mode shapes, vectorised over spring rates.

    Solves the frequency equation ``(K3 - w^2)(K8 - w^2) - K4 K7 = 0`` (14.44) in closed
    form, and the amplitude ratio Z/Theta (14.45) for each root. The low root is taken as
    ``(K3 K8 - K4 K7) / w_high^2`` to avoid cancellation.

    Parameters
    ----------
    system : Tractor or RideModel
    K_f, K_r : float or array_like, N/m, optional -- axle-total spring rates replacing
        the model's, 1 to 1e10; arrays broadcast (an error names them and their shapes
        when they do not), so 10 000 pairs cost one call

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
    kf = mdl.K_f if K_f is None else np.asarray(_field("K_f", K_f, scalar=False))
    kr = mdl.K_r if K_r is None else np.asarray(_field("K_r", K_r, scalar=False))
    v.broadcast(K_f=kf, K_r=kr)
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
    if status.ndim == 0:
        status = str(status)
    return NaturalModes(omega, omega / (2 * math.pi), ratio, status, mdl.a1, mdl.a2)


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
    mdl = _as_model(system)
    w2, vec = linalg.eigh(mdl.stiffness_matrix, mdl.mass_matrix)
    if np.any(w2 <= 0):
        raise PhysicalLimitError(
            f"a bounce-pitch mode is unstable (omega^2 = {w2.min():.4g} "
            "1/s^2): the static-load pitch terms exceed the tyre stiffness"
        )
    return np.sqrt(w2), vec


# ---------------------------------------------------------------- mode frames
def _points(name, values, bound, most=10_000):
    """1-D float array of at most ``most`` finite values within +-``bound``."""
    a = np.atleast_1d(np.asarray(v.in_range(name, values, -bound, bound), float))
    if a.ndim != 1 or not 1 <= a.size <= most:
        raise InputError(
            name, v._Shown(f"an array of shape {a.shape}"), f"1 to {most} values in 1-D"
        )
    return a


@result
class ModeFrames(Result):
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
    rise : ndarray (2, n_p, n_x), m -- upward displacement, ``-displacement``

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> mode_frames(load_tractor(), phase=[1.5708], amplitude=0.1)
    ModeFrames(x=array(shape=(3,), -1.196..1.479 m), displacement=array(shape=(2, 1, 3), -0.1..0.1 m), frequency=array(shape=(2,), 1.678..2.451 Hz), node=array(shape=(2,), -0.7065..3.926 m))
    """

    _summary = ("x", "displacement", "frequency", "node")
    _units = {
        "x": "m",
        "phase": "rad",
        "z": "m",
        "theta": "rad",
        "displacement": "m",
        "frequency": "Hz",
        "node": "m",
    }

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

    def plot(self, ax=None):
        """Strobe view of each mode, rise (mm) against position (m); see
        :func:`tractorlib.plotting.plot_mode_frames`."""
        from .plotting import plot_mode_frames

        return plot_mode_frames(self, ax=ax)


def mode_frames(system, phase=None, amplitude=0.05, x=None, t=None):
    """Mode-shape frames: each mode drawn at ``sin(phase)`` of a given amplitude.

    Each mode is scaled so that the largest displacement among the points ``x`` is
    ``amplitude`` and its sign is fixed so that the pitch is nose-up at ``phase = pi/2``
    (bounce downward for a pure bounce mode). The "double exposure" still of Fig. 14.15
    is ``phase = [pi/2, 3 pi/2]`` over the undisturbed outline.

    Parameters
    ----------
    system : Tractor or RideModel
    phase : array_like, rad -- default 48 steps over one cycle (``omega t``); at most
        10 000 values, each abs <= 1e6
    amplitude : float, m -- 0 < amplitude <= 10, a single number
    x : array_like, m, optional -- positions ahead of the CG (at most 1000, abs <= 1000,
        and at most 200 000 positions x phases in all); default (-a1, 0, a2): rear axle,
        CG, front axle
    t : array_like, s, optional -- times instead of phases (at most 10 000, abs <= 1e6):
        mode j is then drawn at phase ``omega_j t`` (each at its own frequency; ``phase``
        must be None), and ``ModeFrames.phase`` has shape (2, n_t)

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
    amp = v.in_range("amplitude", amplitude, 0.0, 10.0, "m", lo_open=True, scalar=True)
    if t is not None and phase is not None:
        raise InputError("phase", "given with t", "None when t is given (one or the other)")
    if t is None:
        ph = _points("phase", 2 * np.pi * np.arange(48) / 48 if phase is None else phase, 1e6)
    else:
        tt = _points("t", t, 1e6)
    xs = _points("x", [-mdl.a1, 0.0, mdl.a2] if x is None else x, 1e3, 1000)
    n_p = ph.size if t is None else tt.size
    if n_p * xs.size > 200_000:
        raise InputError(
            "x",
            v._Shown(f"{xs.size} positions for {n_p} phases or times"),
            "at most 200 000 points in all (positions x phases)",
        )
    modes = natural_frequencies(mdl)
    if not np.all(modes.stable):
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
