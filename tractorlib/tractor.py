"""The tractor as data: the frozen :class:`Tractor` dataclass of the chapter's planar model.

A :class:`Tractor` holds the whole tractor's mass properties (sec. 14.3 symbols:
``l = h1t cos(theta1t)``, ``h = h1t sin(theta1t)``, ``I_yyt``), its rear wheels' mass and
inertia (to split off the chassis, problem 14.3), its axles and tyres, hitch points and
drive train. Everything is SI. Nothing mutates a tractor: derive a variant with
:meth:`Tractor.replace`, :meth:`Tractor.with_hitch` or :meth:`Tractor.four_wheel_drive`.

Its parts (:class:`~tractorlib.components.Tire`, ``Axle``, ``Hitch``, ``EngineCurve``,
``Drivetrain``) live in :mod:`tractorlib.components`, the data files and their reader in
:mod:`tractorlib.datafile`; all of them (and ``load_tractor``, ``load_tires``, ``DATA_DIR``,
``HOMEWORK_TRACTOR``, ``TIRES``) stay importable from here. A tractor prints as one summary
line, and as a small table in a notebook.

Examples
--------
>>> from tractorlib import load_tractor
>>> t = load_tractor()                      # the homework tractor
>>> t
Tractor('Homework tractor (Goering et al. 2003, ch. 14)', mass=10188 kg, wheelbase=2.675 m, cg_ahead=1.196 m, cg_height=0.1913 m, drive=2WD)
>>> round(t.cg_ahead * 1e3, 1), round(t.cg_height * 1e3, 1)    # mm, problem 14.1
(1196.5, 191.3)
>>> round(t.pitch_inertia)                  # kg m^2, problem 14.2
28256
>>> round(t.weight / 1e3, 4)                # kN
99.9035
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from . import _validate as v
from . import measurement
from .components import Axle as Axle
from .components import Drivetrain as Drivetrain
from .components import EngineCurve as EngineCurve
from .components import Hitch as Hitch
from .components import Tire as Tire
from .components import _num, _Summary
from .errors import InputError
from .units import GRAVITY

__all__ = ["Tractor"]

#: names that live in :mod:`tractorlib.datafile` and stay importable from here
_FROM_DATAFILE = ("load_tractor", "load_tires", "DATA_DIR", "HOMEWORK_TRACTOR", "TIRES")


def __getattr__(name):
    # the loader imports these dataclasses, so it is imported on first use, not at the top
    if name in _FROM_DATAFILE:
        from . import datafile

        return getattr(datafile, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


# --------------------------------------------------------------------------- tractor
@dataclass(frozen=True, repr=False)
class Tractor(_Summary):
    """A tractor in the chapter's planar model. SI units throughout.

    Parameters
    ----------
    name : str
        What the tractor is called.
    wheelbase : float
        L, m.
    front, rear : Axle
        The axles with their tyres.
    mass : float
        m_t, the whole tractor, kg.
    cg_ahead : float
        l = h1t cos(theta1t), CG ahead of the rear-axle centre, m (eq. 14.57).
    cg_height : float
        h = h1t sin(theta1t), CG above the rear-axle centre, m (eq. 14.60).
    pitch_inertia : float
        I_yyt about the tractor CG, kg m^2 (eqs 14.61--14.62).
    rear_wheel_mass : float
        m_w, all rear wheels together, kg.
    rear_wheel_inertia : float
        I_yyw, all rear wheels about the axle, kg m^2.
    hitch : Hitch
        The hitch in use.
    drivetrain : Drivetrain
        Engine, gears, efficiency.
    gravity : float, default :data:`tractorlib.units.GRAVITY` (9.806)
        g, m/s^2, 0 < g <= 30.
    front_tread, rear_tread : float or None
        Treads, m (lateral stability, sec. 14.9).
    yaw_inertia : float or None
        I_zz, kg m^2 (handling, sec. 14.8).
    hitches : tuple of (str, Hitch)
        Named hitch points from the data file.
    derivation : tuple of (str, float)
        Intermediate results when the mass properties were derived from measurements
        (problems 14.1--14.3); not compared by ``==``.

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> t = load_tractor()
    >>> t.four_wheel_drive()
    Tractor('Homework tractor (Goering et al. 2003, ch. 14)', mass=10188 kg, wheelbase=2.675 m, cg_ahead=1.196 m, cg_height=0.1913 m, drive=4WD)
    >>> "<table>" in t._repr_html_()
    True
    """

    name: str
    wheelbase: float
    front: Axle
    rear: Axle
    mass: float
    cg_ahead: float
    cg_height: float
    pitch_inertia: float
    rear_wheel_mass: float
    rear_wheel_inertia: float
    hitch: Hitch
    drivetrain: Drivetrain
    gravity: float = GRAVITY
    front_tread: float | None = None
    rear_tread: float | None = None
    yaw_inertia: float | None = None
    hitches: tuple = ()
    derivation: tuple = field(default=(), compare=False)

    def __post_init__(self):
        v.positive("wheelbase", self.wheelbase, "m")
        v.positive("mass", self.mass, "kg")
        v.in_range("cg_ahead", self.cg_ahead, 0.0, self.wheelbase, "m", lo_open=True, hi_open=True)
        v.in_range(
            "cg_height", self.cg_height, -self.rear.tire.rolling_radius, 5.0, "m", lo_open=True
        )
        v.positive("pitch_inertia", self.pitch_inertia, "kg m^2")
        v.in_range("rear_wheel_mass", self.rear_wheel_mass, 0.0, self.mass, "kg", hi_open=True)
        v.nonnegative("rear_wheel_inertia", self.rear_wheel_inertia, "kg m^2")
        v.in_range("gravity", self.gravity, 0.0, 30.0, "m/s^2", lo_open=True)
        for name in ("front_tread", "rear_tread", "yaw_inertia"):
            if getattr(self, name) is not None:
                v.positive(name, getattr(self, name))
        if self.hitch.below >= self.rear.tire.rolling_radius:
            raise InputError(
                "hitch.below",
                self.hitch.below,
                f"< rear rolling radius = {self.rear.tire.rolling_radius:.4f} m "
                "(the hitch must be above the ground)",
                "m",
            )
        if self.hitch.behind >= self.wheelbase:
            raise InputError(
                "hitch.behind",
                self.hitch.behind,
                f"< wheelbase = {self.wheelbase:g} m (within the tractor's reach)",
                "m",
            )
        try:
            _ = self.chassis  # validates the derived chassis inertia
        except InputError:
            raise InputError(
                "pitch_inertia",
                self.pitch_inertia,
                "large enough that the chassis inertia (I_yyt less the rear wheels' "
                "own and parallel-axis terms, problem 14.3) is >= 0",
                "kg m^2",
            ) from None

    # -- summaries --
    @property
    def drive(self):
        """``"4WD"`` if both axles are driven, else ``"2WD"``."""
        return "4WD" if self.is_four_wheel_drive else "2WD"

    def _line(self):
        return (
            f"{self.name!r}, mass={_num(self.mass, 'kg')}, "
            f"wheelbase={_num(self.wheelbase, 'm')}, cg_ahead={_num(self.cg_ahead, 'm')}, "
            f"cg_height={_num(self.cg_height, 'm')}, drive={self.drive}"
        )

    def _rows(self):
        hitch = next((n for n, h in self.hitches if h == self.hitch), "")
        rows = [
            ("name", self.name),
            ("drive", self.drive),
            ("mass", f"{_num(self.mass, 'kg')} (weight {_num(self.weight / 1e3, 'kN')})"),
            ("wheelbase", _num(self.wheelbase, "m")),
            ("CG ahead of rear axle", _num(self.cg_ahead, "m")),
            ("CG above rear axle", _num(self.cg_height, "m")),
            ("pitch inertia", _num(self.pitch_inertia, "kg m^2")),
            ("front axle", self.front._line()),
            ("rear axle", self.rear._line()),
            ("hitch", f"{hitch} {self.hitch._line()}".strip()),
            ("drive train", self.drivetrain._line()),
            ("gravity", _num(self.gravity, "m/s^2")),
        ]
        for label, name in (("front tread", "front_tread"), ("rear tread", "rear_tread")):
            if getattr(self, name) is not None:
                rows.append((label, _num(getattr(self, name), "m")))
        if self.yaw_inertia is not None:
            rows.append(("yaw inertia", _num(self.yaw_inertia, "kg m^2")))
        return rows

    # -- derived quantities (properties, never stored) --
    @property
    def weight(self):
        """W_t = m_t g, N."""
        return self.mass * self.gravity

    @property
    def r_f(self):
        """Front rolling radius, m."""
        return self.front.tire.rolling_radius

    @property
    def r_r(self):
        """Rear rolling radius, m."""
        return self.rear.tire.rolling_radius

    @property
    def h1t(self):
        """Length rear-axle centre -> tractor CG, m."""
        return math.hypot(self.cg_ahead, self.cg_height)

    @property
    def theta1t(self):
        """Inclination of that line above the ground, rad."""
        return math.atan2(self.cg_height, self.cg_ahead)

    @property
    def front_arm(self):
        """h2t cos(theta2t) = L - l, m: CG to front axle, along the ground."""
        return self.wheelbase - self.cg_ahead

    @property
    def front_drop(self):
        """h2t sin(theta2t) = h + r_r - r_f, m: front-axle centre below the CG (level ground)."""
        return self.cg_height + self.r_r - self.r_f

    @property
    def h2t(self):
        """Length tractor CG -> front-axle centre, m."""
        return math.hypot(self.front_arm, self.front_drop)

    @property
    def theta2t(self):
        """Inclination of that line below the ground direction, rad."""
        return math.atan2(self.front_drop, self.front_arm)

    @property
    def cg_above_ground(self):
        """CG height above level ground, r_r + h, m."""
        return self.r_r + self.cg_height

    @property
    def whole(self):
        """The whole tractor as a :class:`~tractorlib.measurement.Part` (x, z from the rear axle)."""
        return measurement.Part(self.mass, self.cg_ahead, self.cg_height, self.pitch_inertia)

    @property
    def rear_wheels(self):
        """All rear wheels as a Part at the axle centre."""
        return (
            measurement.Part(self.rear_wheel_mass, 0.0, 0.0, self.rear_wheel_inertia)
            if self.rear_wheel_mass > 0
            else None
        )

    @property
    def chassis(self):
        """The chassis (tractor less rear wheels) as a Part: problem 14.3."""
        if self.rear_wheels is None:
            return self.whole
        return measurement.remove_part(self.whole, self.rear_wheels)

    @property
    def static_axle_loads(self):
        """(R_fs, R_rs) on level ground with no drawbar load, N (eqs 14.32--14.33)."""
        w = self.weight
        return w * self.cg_ahead / self.wheelbase, w * self.front_arm / self.wheelbase

    @property
    def is_four_wheel_drive(self):
        return self.front.driven and self.rear.driven

    # -- variants --
    def replace(self, **changes):
        """A copy with fields changed (validated again)."""
        return dataclasses.replace(self, **changes)

    def with_hitch(self, hitch):
        """A copy using ``hitch``: a :class:`Hitch` or the name of one in the data file."""
        if isinstance(hitch, str):
            named = dict(self.hitches)
            if hitch not in named:
                raise InputError("hitch", repr(hitch), f"one of {sorted(named)}")
            hitch = named[hitch]
        return self.replace(hitch=hitch)

    def four_wheel_drive(self, front_to_rear_ratio=None):
        """A copy with the front axle driven (problem 14.7)."""
        dt = self.drivetrain
        if front_to_rear_ratio is not None:
            dt = dataclasses.replace(dt, front_to_rear_ratio=front_to_rear_ratio)
        if dt.front_to_rear_ratio is None:
            raise InputError("front_to_rear_ratio", None, "> 0 for a driven front axle")
        return self.replace(front=dataclasses.replace(self.front, driven=True), drivetrain=dt)

    def two_wheel_drive(self):
        """A copy with the front axle not driven."""
        return self.replace(front=dataclasses.replace(self.front, driven=False))

    def with_handbook_deflection(self, exponent=0.75):
        """A copy whose tyres use the handbook rated-point deflection law."""
        return self.replace(
            front=dataclasses.replace(
                self.front, tire=self.front.tire.with_handbook_deflection(exponent)
            ),
            rear=dataclasses.replace(
                self.rear, tire=self.rear.tire.with_handbook_deflection(exponent)
            ),
        )
