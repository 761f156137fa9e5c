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
import difflib
import math
from dataclasses import dataclass, field

from . import _validate as v
from . import measurement
from ._summary import _num, _Summary
from .components import Axle as Axle
from .components import Drivetrain as Drivetrain
from .components import EngineCurve as EngineCurve
from .components import Hitch as Hitch
from .components import Tire as Tire
from .components import _text, check_deflection
from .errors import InputError
from .units import GRAVITY

__all__ = [
    "Tractor",
    "FRONT_TYPES",
    "GRAVITY_RANGE",
    "MASS_RANGE",
    "WHEELBASE_RANGE",
    "TREAD_MAX",
    "INERTIA_MAX",
]

#: Valid wheelbases, m (a tractor, not a toy or a train).
WHEELBASE_RANGE = (0.3, 20.0)
#: Valid tractor masses, kg.
MASS_RANGE = (1.0, 1.0e6)
#: Largest tread, m, and largest pitch or yaw inertia, kg m^2, a tractor may have.
TREAD_MAX, INERTIA_MAX = 10.0, 1.0e8
#: Valid gravity, m/s^2: ``GRAVITY_RANGE[0] < gravity <= GRAVITY_RANGE[1]``.
GRAVITY_RANGE = (0.0, 30.0)
#: The front types a tractor may declare (``front_type``).
FRONT_TYPES = ("tricycle", "wide")

#: names that live in :mod:`tractorlib.datafile` and stay importable from here
_FROM_DATAFILE = ("load_tractor", "load_tires", "DATA_DIR", "HOMEWORK_TRACTOR", "TIRES")


def __getattr__(name):
    # the loader imports these dataclasses, so it is imported on first use, not at the top
    if name in _FROM_DATAFILE:
        from . import datafile

        return getattr(datafile, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _tractor(tractor):
    """The ``tractor`` argument of an analysis, checked: a :class:`Tractor`, else an
    :class:`~tractorlib.errors.InputError` naming ``tractor`` (the one check every module
    uses)."""
    if tractor.__class__ is Tractor:
        return tractor
    return v.instance("tractor", tractor, Tractor, "a Tractor")


def _check_hitches(hitches):
    """``hitches``: a tuple of (name, Hitch) pairs with distinct string names."""
    what = "a tuple of (name, Hitch) pairs"
    if not isinstance(hitches, (tuple, list)):
        raise InputError("hitches", v._describe(hitches), what)
    seen = set()
    for pair in hitches:
        if not (
            isinstance(pair, tuple)
            and len(pair) == 2
            and isinstance(pair[0], str)
            and isinstance(pair[1], Hitch)
        ):
            raise InputError("hitches", v._describe(hitches), f"{what} ({pair!r} is not)")
        if pair[0] in seen:
            raise InputError("hitches", v._describe(hitches), f"{what} with distinct names")
        seen.add(pair[0])


# --------------------------------------------------------------------------- tractor
@dataclass(frozen=True, repr=False)
class Tractor(_Summary):
    """A tractor in the chapter's planar model. SI units throughout.

    Parameters
    ----------
    name : str
        What the tractor is called.
    wheelbase : float
        L, m, within :data:`WHEELBASE_RANGE` (0.3 to 20 m).
    front, rear : Axle
        The axles with their tyres.
    mass : float
        m_t, the whole tractor, kg, within :data:`MASS_RANGE` (1 kg to 1000 t).
    cg_ahead : float
        l = h1t cos(theta1t), CG ahead of the rear-axle centre, m (eq. 14.57).
    cg_height : float
        h = h1t sin(theta1t), CG above the rear-axle centre, m (eq. 14.60).
    pitch_inertia : float
        I_yyt about the tractor CG, kg m^2 (eqs 14.61--14.62), up to :data:`INERTIA_MAX`.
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
        Treads, m (lateral stability, sec. 14.9): rear > 0, front >= 0 (0 for a single
        front tyre), front <= rear, both up to :data:`TREAD_MAX`; front < rear for a
        ``"tricycle"``.
    yaw_inertia : float or None
        I_zz, kg m^2 (handling, sec. 14.8).
    hitches : tuple of (str, Hitch)
        Named hitch points from the data file.
    derivation : tuple of (str, float)
        Intermediate results when the mass properties were derived from measurements
        (problems 14.1--14.3); not compared by ``==``.
    front_type : {None, "tricycle", "wide"}
        The front end, when declared: ``"tricycle"`` (a narrow front, front tread below
        the rear, the tractor of sec. 14.9) or ``"wide"`` (a wide front axle).

    Notes
    -----
    Every scalar field is a single real number (stored as a float); the parts are checked
    to be an :class:`Axle`, a :class:`Hitch`, a :class:`Drivetrain`. Each axle's tyres
    must deflect less than their section height under the static load.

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
    front_type: str | None = None

    def __post_init__(self):
        _text("name", self.name, "what the tractor is called")
        v.instance("front", self.front, Axle, "an Axle")
        v.instance("rear", self.rear, Axle, "an Axle")
        v.instance("hitch", self.hitch, Hitch, "a Hitch")
        v.instance("drivetrain", self.drivetrain, Drivetrain, "a Drivetrain")
        wheelbase = self._number("wheelbase", v.in_range, "m", *WHEELBASE_RANGE)
        mass = self._number("mass", v.in_range, "kg", *MASS_RANGE)
        r_r = self.rear.tire.rolling_radius
        self._number("cg_ahead", v.in_range, "m", 0.0, wheelbase, lo_open=True, hi_open=True)
        self._number("cg_height", v.in_range, "m", -r_r, 5.0, lo_open=True)
        self._number("pitch_inertia", v.positive, "kg m^2")
        self._number("pitch_inertia", v.in_range, "kg m^2", 0.0, INERTIA_MAX, lo_open=True)
        self._number("rear_wheel_mass", v.in_range, "kg", 0.0, mass, hi_open=True)
        self._number("rear_wheel_inertia", v.nonnegative, "kg m^2")
        self._number("gravity", v.in_range, "m/s^2", *GRAVITY_RANGE, lo_open=True)
        for name, most, unit in (
            ("yaw_inertia", INERTIA_MAX, "kg m^2"),
            ("rear_tread", TREAD_MAX, "m"),
        ):
            if getattr(self, name) is not None:  # "> 0" first: the usual mistake's message
                self._number(name, v.positive, unit)
                self._number(name, v.in_range, unit, 0.0, most, lo_open=True)
        if self.front_tread is not None:
            self._number("front_tread", v.nonnegative, "m")
            self._number("front_tread", v.in_range, "m", 0.0, TREAD_MAX)
        if self.front_type is not None:
            v.choice("front_type", self.front_type, FRONT_TYPES)
        self._check_treads()
        _check_hitches(self.hitches)
        if self.hitch.below >= r_r:
            raise InputError(
                "hitch.below",
                self.hitch.below,
                f"< rear rolling radius = {r_r:.4f} m (the hitch must be above the ground)",
                "m",
            )
        if self.hitch.behind >= wheelbase:
            raise InputError(
                "hitch.behind",
                self.hitch.behind,
                f"< wheelbase = {wheelbase:g} m (within the tractor's reach)",
                "m",
            )
        if self.rear_wheel_inertia >= self.pitch_inertia:
            raise InputError(
                "rear_wheel_inertia",
                self.rear_wheel_inertia,
                f"< pitch_inertia = {self.pitch_inertia:.6g} kg m^2 (the rear wheels are part "
                "of the tractor)",
                "kg m^2",
            )
        try:
            _ = self.chassis  # validates the derived chassis inertia
        except InputError:
            raise InputError(
                "pitch_inertia",
                self.pitch_inertia,
                f">= {self._wheel_share():.6g} kg m^2: the chassis inertia (I_yyt less the rear "
                "wheels' own and parallel-axis terms, problem 14.3) must be >= 0",
                "kg m^2",
            ) from None
        f_load, r_load = self.static_axle_loads
        for side, load in (("front", f_load), ("rear", r_load)):
            axle = getattr(self, side)
            what = "the static load (from mass, gravity, cg_ahead and wheelbase)"
            check_deflection(axle.tire, load / axle.tires, side, what)

    def _number(self, name, check, unit, *bounds, **options):
        """Check a scalar field with ``check`` (a :mod:`._validate` function); store a float."""
        value = check(name, getattr(self, name), *bounds, unit=unit, scalar=True, **options)
        object.__setattr__(self, name, value)
        return value

    def _check_treads(self):
        """The treads must fit the front type (sec. 14.9: a tricycle's front is narrower)."""
        ft, rt, kind = self.front_tread, self.rear_tread, self.front_type
        if ft is None:
            return
        if kind == "tricycle" and rt is not None and not ft < rt:
            raise InputError(
                "front_tread",
                ft,
                f"< rear_tread = {rt:g} m for front_type 'tricycle' (a narrow front, sec. 14.9)",
                "m",
            )
        if kind == "wide" and ft == 0:
            raise InputError("front_tread", ft, "> 0 m for front_type 'wide'", "m")
        if kind != "tricycle" and rt is not None and ft > rt:
            raise InputError(
                "front_tread",
                ft,
                f"<= rear_tread = {rt:g} m: a front wider than the rear fits neither front type "
                f"({FRONT_TYPES[0]!r}, narrower; {FRONT_TYPES[1]!r}, up to as wide)",
                "m",
            )

    def _wheel_share(self):
        """Smallest I_yyt that leaves the chassis a non-negative inertia, kg m^2: the rear
        wheels' own inertia plus the parallel-axis terms of wheels and chassis."""
        m, mw = self.mass, self.rear_wheel_mass
        d2 = self.cg_ahead**2 + self.cg_height**2
        return self.rear_wheel_inertia + (mw * d2 * m / (m - mw) if mw > 0 else 0.0)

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
        """A copy with fields changed (validated again).

        An error names the field as passed: ``replace(rear_wheel_inertia=25900.0)`` says
        ``rear_wheel_inertia``, although the rule it breaks (the chassis inertia must stay
        >= 0) involves the pitch inertia too. An unknown field name is an
        :class:`~tractorlib.errors.InputError` too (with a "did you mean").

        >>> from tractorlib import load_tractor
        >>> load_tractor().replace(rear_wheel_inertia=25900.0)
        Traceback (most recent call last):
        ...
        tractorlib.errors.InputError: rear_wheel_inertia = 25900.0 kg m^2 is invalid: must be <= 25810.1 kg m^2: the chassis inertia (I_yyt less the rear wheels' own and parallel-axis terms, problem 14.3) must be >= 0
        """
        fields = [f.name for f in dataclasses.fields(self)]
        for name in changes:
            if name not in fields:
                close = difflib.get_close_matches(name, fields, 1)
                hint = f" (did you mean {close[0]!r}?)" if close else ""
                raise InputError(
                    name,
                    changes[name],
                    f"passed as a field of Tractor{hint}; the fields are {', '.join(fields)}",
                )
        try:
            return dataclasses.replace(self, **changes)
        except InputError as err:
            if err.name in changes or err.name.split(".")[0] in changes:
                raise
            inertia = "pitch_inertia" in changes or "rear_wheel_inertia" in changes
            if err.name == "pitch_inertia" and "rear_wheel_inertia" in changes and inertia:
                if "pitch_inertia" not in changes:
                    trial = dataclasses.replace(self, **{**changes, "rear_wheel_inertia": 0.0})
                    most = trial.pitch_inertia - trial._wheel_share()
                    raise InputError(
                        "rear_wheel_inertia",
                        changes["rear_wheel_inertia"],
                        f"<= {most:.6g} kg m^2: the chassis inertia (I_yyt less the rear "
                        "wheels' own and parallel-axis terms, problem 14.3) must be >= 0",
                        "kg m^2",
                    ) from None
            passed = ", ".join(f"{k}={v._describe(x)!r}" for k, x in changes.items())
            raise InputError(
                next(iter(changes)),
                changes[next(iter(changes))],
                f"a change that leaves a valid tractor; replace({passed}) gives: {err}",
            ) from None

    def with_hitch(self, hitch):
        """A copy using ``hitch``: a :class:`Hitch` or the name of one in the data file."""
        if isinstance(hitch, str):
            named = dict(self.hitches)
            if hitch not in named:
                raise InputError("hitch", hitch, f"one of {sorted(named)} or a Hitch")
            hitch = named[hitch]
        v.instance("hitch", hitch, Hitch, "a Hitch or the name of one of the tractor's hitches")
        return self.replace(hitch=hitch)

    def four_wheel_drive(self, front_to_rear_ratio=None):
        """A copy with the front axle driven (problem 14.7)."""
        dt = self.drivetrain
        if front_to_rear_ratio is not None:
            ftr = v.positive("front_to_rear_ratio", front_to_rear_ratio, scalar=True)
            dt = dataclasses.replace(dt, front_to_rear_ratio=ftr)
        if dt.front_to_rear_ratio is None:
            raise InputError("front_to_rear_ratio", None, "> 0 for a driven front axle")
        return self.replace(front=dataclasses.replace(self.front, driven=True), drivetrain=dt)

    def two_wheel_drive(self):
        """A copy with the front axle not driven."""
        return self.replace(front=dataclasses.replace(self.front, driven=False))

    def with_handbook_deflection(self, exponent=0.75):
        """A copy whose tyres use the handbook rated-point deflection law (exponent k,
        0 < k <= 2)."""
        exponent = v.finite("exponent", exponent, scalar=True)
        return self.replace(
            front=dataclasses.replace(
                self.front, tire=self.front.tire.with_handbook_deflection(exponent)
            ),
            rear=dataclasses.replace(
                self.rear, tire=self.rear.tire.with_handbook_deflection(exponent)
            ),
        )
