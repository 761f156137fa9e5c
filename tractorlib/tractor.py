"""The tractor as data: frozen dataclasses and the data-file loader.

A :class:`Tractor` holds the whole tractor's mass properties (sec. 14.3 symbols:
``l = h1t cos(theta1t)``, ``h = h1t sin(theta1t)``, ``I_yyt``), its rear wheels' mass and
inertia (to split off the chassis, problem 14.3), its axles and tyres, hitch points and
drive train. Everything is SI. Nothing mutates a tractor: derive a variant with
:meth:`Tractor.replace`, :meth:`Tractor.with_hitch` or :meth:`Tractor.four_wheel_drive`.

Data files (``data/*.toml``) carry their units in the key names (``wheelbase_mm``,
``rated_load_kN``). :func:`load_tractor` converts them, derives the CG and inertias from
the weighing and pendulum measurements of problems 14.1--14.3 when those are given,
and raises :class:`~tractorlib.errors.DataFileError` naming the file, key and what was
expected when a file is malformed.

Examples
--------
>>> from tractorlib import load_tractor
>>> t = load_tractor()                      # the homework tractor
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
from pathlib import Path

import numpy as np

from . import _validate as v
from . import measurement
from .errors import DataFileError, EngineTorqueLimitError, InputError
from .traction import PowerLawDeflection, coefficients_for
from .units import UNITS

try:  # Python 3.11+
    import tomllib
except ModuleNotFoundError:  # pragma: no cover - Python 3.10
    import tomli as tomllib

__all__ = [
    "Tire",
    "Axle",
    "Hitch",
    "EngineCurve",
    "Drivetrain",
    "Tractor",
    "load_tractor",
    "load_tires",
    "DATA_DIR",
    "HOMEWORK_TRACTOR",
]

#: Folder of the data files shipped with the repository.
DATA_DIR = Path(__file__).resolve().parent.parent / "data"
#: The homework tractor of problems 14.1-14.11.
HOMEWORK_TRACTOR = DATA_DIR / "homework_tractor.toml"


# ---------------------------------------------------------------------------- parts
@dataclass(frozen=True)
class Tire:
    """One tyre (handbook data), SI units.

    Parameters
    ----------
    name : str -- size designation, e.g. ``"18.4R42"``
    construction : {"radial", "bias"} -- selects the Brixius coefficients
    section_width, overall_diameter, rim_diameter : float, m
    static_loaded_radius, rolling_circumference : float, m
    rated_load : float, N
    inflation_pressure : float, Pa
    deflection_law : PowerLawDeflection -- load--deflection relation (Problem 13.3 stand-in)
    cornering_stiffness : float or None, N/rad per tyre (sec. 14.8)
    """

    name: str
    construction: str
    section_width: float
    overall_diameter: float
    rim_diameter: float
    static_loaded_radius: float
    rolling_circumference: float
    rated_load: float
    inflation_pressure: float
    deflection_law: PowerLawDeflection
    cornering_stiffness: float | None = None

    def __post_init__(self):
        coefficients_for(self.construction)
        v.positive("section_width", self.section_width, "m")
        v.positive("overall_diameter", self.overall_diameter, "m")
        v.positive("rim_diameter", self.rim_diameter, "m")
        if self.rim_diameter >= self.overall_diameter:
            raise InputError(
                "rim_diameter",
                self.rim_diameter,
                f"< overall_diameter = {self.overall_diameter:g} m",
                "m",
            )
        v.in_range(
            "static_loaded_radius",
            self.static_loaded_radius,
            self.rim_diameter / 2,
            self.overall_diameter / 2,
            "m",
            lo_open=True,
            hi_open=True,
        )
        v.in_range(
            "rolling_circumference",
            self.rolling_circumference,
            2 * math.pi * self.rim_diameter / 2,
            math.pi * self.overall_diameter * 1.05,
            "m",
            lo_open=True,
        )
        v.positive("rated_load", self.rated_load, "N")
        v.positive("inflation_pressure", self.inflation_pressure, "Pa")
        if self.cornering_stiffness is not None:
            v.positive("cornering_stiffness", self.cornering_stiffness, "N/rad")

    @property
    def section_height(self):
        """h = (overall diameter - rim diameter)/2, m (mobility number, eq. 14.20)."""
        return (self.overall_diameter - self.rim_diameter) / 2

    @property
    def rolling_radius(self):
        """Rolling circumference / 2 pi, m (the r_f, r_r of the chapter's statics)."""
        return self.rolling_circumference / (2 * math.pi)

    @property
    def coefficients(self):
        """Brixius :class:`~tractorlib.traction.TractionCoefficients` for this construction."""
        return coefficients_for(self.construction)

    def deflection(self, load):
        """Deflection (m) of this tyre under a vertical load (N)."""
        return self.deflection_law.deflection(load)

    def spring_rate(self, load):
        """Vertical spring rate (N/m) of this tyre at a load (N): dW/d(delta)."""
        return self.deflection_law.spring_rate(load)

    def with_handbook_deflection(self, exponent=0.75):
        """A copy whose deflection law is the handbook rated-point law (no fitted constants)."""
        law = PowerLawDeflection.from_handbook(
            self.overall_diameter, self.static_loaded_radius, self.rated_load, exponent
        )
        return dataclasses.replace(self, deflection_law=law)


@dataclass(frozen=True)
class Axle:
    """An axle: its tyre, how many of them, and whether it is driven."""

    tire: Tire
    tires: int
    driven: bool

    def __post_init__(self):
        v.integer_at_least("tires", self.tires, 1)


@dataclass(frozen=True)
class Hitch:
    """Hitch point relative to the rear-axle centre at theta = 0, m.

    ``behind`` is h3 sin(phi0) (rearward), ``below`` is h3 cos(phi0) (toward the ground);
    see EQUATIONS.md section 0 and reading 3.

    >>> hh = Hitch(0.907, 0.337)
    >>> round(hh.h3, 4), round(math.degrees(hh.phi0), 3)
    (0.9676, 69.617)
    """

    behind: float
    below: float

    def __post_init__(self):
        v.in_range("hitch.behind", self.behind, 0.0, 5.0, "m")
        v.in_range("hitch.below", self.below, -5.0, 5.0, "m")

    @property
    def h3(self):
        """Distance rear-axle centre -> hitch, m."""
        return math.hypot(self.behind, self.below)

    @property
    def phi0(self):
        """Angle phi_0 from the downward normal, turning rearward, rad."""
        return math.atan2(self.behind, self.below)


@dataclass(frozen=True)
class EngineCurve:
    """Full-throttle engine torque versus speed, piecewise linear through the points.

    Parameters
    ----------
    speeds : tuple of float, rad/s, strictly increasing
    torques : tuple of float, N m, >= 0

    The operating point (problem 14.5(c)) lies on the part of the curve from the peak
    torque upward in speed, where torque must not increase with speed.

    >>> from tractorlib.units import rpm
    >>> e = EngineCurve((0.0, 2150 * rpm, 2400 * rpm), (1360.0, 500.0, 0.0))
    >>> round(float(e.torque(2000 * rpm)), 1)
    560.0
    >>> round(float(e.speed_for_torque(629.1)) / rpm, 1)
    1827.3
    """

    speeds: tuple
    torques: tuple

    def __post_init__(self):
        s = np.asarray(self.speeds, dtype=float)
        t = np.asarray(self.torques, dtype=float)
        if s.ndim != 1 or s.size < 2 or s.shape != t.shape:
            raise InputError(
                "engine curve",
                f"{s.size} speeds, {t.size} torques",
                "two equal-length lists of at least 2 points",
            )
        v.nonnegative("engine speeds", s, "rad/s")
        v.nonnegative("engine torques", t, "N m")
        if np.any(np.diff(s) <= 0):
            raise InputError("engine speeds", list(np.round(s, 3)), "strictly increasing", "rad/s")
        k = int(np.argmax(t))
        if np.any(np.diff(t[k:]) > 0):
            raise InputError(
                "engine torques", list(t), "non-increasing above the peak-torque speed", "N m"
            )
        object.__setattr__(self, "speeds", tuple(s.tolist()))
        object.__setattr__(self, "torques", tuple(t.tolist()))

    @property
    def max_torque(self):
        """Peak torque, N m."""
        return max(self.torques)

    @property
    def max_speed(self):
        """High idle (highest speed on the curve), rad/s."""
        return self.speeds[-1]

    def torque(self, speed):
        """Full-throttle torque (N m) at engine speed (rad/s); zero above high idle."""
        s = np.asarray(v.nonnegative("engine_speed", speed, "rad/s"), dtype=float)
        out = np.interp(s, self.speeds, self.torques, right=0.0)
        return float(out) if out.ndim == 0 else out

    def power(self, speed):
        """Full-throttle power (W) at engine speed (rad/s)."""
        return np.asarray(self.torque(speed)) * np.asarray(speed)

    def speed_for_torque(self, torque):
        """Engine speed (rad/s) at which the full-throttle curve gives ``torque`` (N m).

        Raises
        ------
        EngineTorqueLimitError
            if the torque exceeds the peak torque.
        """
        t = np.asarray(v.nonnegative("engine_torque", torque, "N m"), dtype=float)
        if np.any(t > self.max_torque * (1 + 1e-12)):
            raise EngineTorqueLimitError(
                f"engine torque needed {float(np.max(t)):.1f} N m exceeds the maximum "
                f"{self.max_torque:.1f} N m"
            )
        k = int(np.argmax(self.torques))
        ts = np.asarray(self.torques[k:])[::-1]
        ss = np.asarray(self.speeds[k:])[::-1]
        out = np.interp(t, ts, ss)
        return float(out) if out.ndim == 0 else out


@dataclass(frozen=True)
class Drivetrain:
    """Engine, gears and drive-line efficiency (sec. 14.3, eq. 14.14; problem 14.5).

    ``gear_ratios`` are the overall engine-to-rear-axle ratios G_r (gear 1 first);
    ``front_to_rear_ratio`` is G_f/G_r for a driven front axle (problem 14.7).
    """

    engine: EngineCurve
    gear_ratios: tuple
    efficiency: float
    front_to_rear_ratio: float | None = None
    rated_power: float | None = None

    def __post_init__(self):
        g = np.asarray(self.gear_ratios, dtype=float)
        if g.ndim != 1 or g.size < 1:
            raise InputError("gear_ratios", self.gear_ratios, "a non-empty list")
        v.positive("gear_ratios", g)
        object.__setattr__(self, "gear_ratios", tuple(g.tolist()))
        v.in_range("efficiency", self.efficiency, 0.0, 1.0, lo_open=True)
        if self.front_to_rear_ratio is not None:
            v.positive("front_to_rear_ratio", self.front_to_rear_ratio)

    def ratio(self, gear):
        """Rear ratio G_r of a gear, numbered from 1."""
        n = len(self.gear_ratios)
        if isinstance(gear, bool) or not isinstance(gear, (int, np.integer)) or not 1 <= gear <= n:
            raise InputError("gear", gear, f"an integer 1 <= gear <= {n}")
        return self.gear_ratios[gear - 1]


# --------------------------------------------------------------------------- tractor
@dataclass(frozen=True)
class Tractor:
    """A tractor in the chapter's planar model. SI units throughout.

    Parameters
    ----------
    name : str
    wheelbase : float, m -- L
    front, rear : Axle
    mass : float, kg -- m_t, the whole tractor
    cg_ahead : float, m -- l = h1t cos(theta1t), CG ahead of the rear-axle centre
    cg_height : float, m -- h = h1t sin(theta1t), CG above the rear-axle centre
    pitch_inertia : float, kg m^2 -- I_yyt about the tractor CG
    rear_wheel_mass : float, kg -- m_w, all rear wheels together
    rear_wheel_inertia : float, kg m^2 -- I_yyw, all rear wheels about the axle
    hitch : Hitch -- the hitch in use
    drivetrain : Drivetrain
    gravity : float, m/s^2
    front_tread, rear_tread : float, m (optional; lateral stability)
    hitches : tuple of (name, Hitch) -- named hitch points from the data file
    derivation : tuple of (name, value) -- intermediate results when the mass
        properties were derived from measurements (problems 14.1-14.3)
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
    gravity: float = 9.806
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


# --------------------------------------------------------------------------- loading
class _Reader:
    """Reads unit-suffixed keys from a TOML table, with errors naming file and key."""

    def __init__(self, path):
        self.path = Path(path)

    def table(self, data, key, where="", required=True):
        full = f"{where}.{key}" if where else key
        if key not in data:
            if required:
                raise DataFileError(self.path, full, "a table")
            return None
        if not isinstance(data[key], dict):
            raise DataFileError(self.path, full, "a table", data[key])
        return data[key]

    def qty(self, data, name, kind, where, required=True, array=False):
        units = UNITS[kind]
        full = lambda k: f"{where}.{k}" if where else k  # noqa: E731
        hits = [
            (k, u) for u, _ in units.items() for k in [f"{name}_{u}" if u else name] if k in data
        ]
        if not hits:
            others = [k for k in data if k == name or k.startswith(name + "_")]
            if others:
                allowed = ", ".join(f"{name}_{u}" if u else name for u in units)
                raise DataFileError(
                    self.path,
                    full(others[0]),
                    f"a {kind.replace('_', ' ')} with a unit suffix: one of {allowed}",
                )
            if required:
                allowed = ", ".join(f"{name}_{u}" if u else name for u in units)
                raise DataFileError(
                    self.path, full(name), f"a {kind.replace('_', ' ')} value as one of {allowed}"
                )
            return None
        if len(hits) > 1:
            raise DataFileError(self.path, full(hits[0][0]), "one unit only", [k for k, _ in hits])
        key, unit = hits[0]
        raw = data[key]
        factor = units[unit]
        if array:
            if (
                not isinstance(raw, list)
                or not raw
                or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in raw)
            ):
                raise DataFileError(self.path, full(key), "a non-empty list of numbers", raw)
            vals = [float(x) * factor for x in raw]
            if not all(math.isfinite(x) for x in vals):
                raise DataFileError(self.path, full(key), "finite numbers", raw)
            return vals
        if isinstance(raw, bool) or not isinstance(raw, (int, float)):
            raise DataFileError(self.path, full(key), "a number", raw)
        if not math.isfinite(raw):
            raise DataFileError(self.path, full(key), "a finite number", raw)
        return float(raw) * factor

    def value(self, data, key, types, where, required=True, default=None):
        full = f"{where}.{key}" if where else key
        if key not in data:
            if required:
                raise DataFileError(self.path, full, f"a {types[0].__name__}")
            return default
        val = data[key]
        if isinstance(val, bool) and bool not in types:
            raise DataFileError(self.path, full, f"a {types[0].__name__}", val)
        if not isinstance(val, types):
            raise DataFileError(self.path, full, f"a {types[0].__name__}", val)
        return val

    def wrap(self, where, fn, *args, **kwargs):
        """Call a constructor; turn its InputError into a DataFileError naming the key."""
        try:
            return fn(*args, **kwargs)
        except InputError as err:
            raise DataFileError(self.path, f"{where}.{err.name}", f"a value with {err}") from err


def _parse_toml(path):
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"tractor data file not found: {path}")
    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except tomllib.TOMLDecodeError as err:
        raise DataFileError(path, "(file)", f"valid TOML ({err})") from err


def _deflection_law(rd, d, tire_name, size, where):
    table = rd.table(d, "deflection", where, required=False)
    w = f"{where}.deflection"
    if table is None:
        return rd.wrap(
            where,
            PowerLawDeflection.from_handbook,
            size["overall_diameter"],
            size["static_loaded_radius"],
            size["rated_load"],
        )
    model = rd.value(table, "model", (str,), w)
    if model == "power_law":
        return rd.wrap(
            w,
            PowerLawDeflection,
            rd.qty(table, "reference_deflection", "length", w),
            rd.qty(table, "reference_load", "force", w),
            float(rd.value(table, "exponent", (float, int), w)),
            rd.value(table, "provenance", (str,), w, required=False, default=""),
        )
    if model == "handbook":
        exponent = float(rd.value(table, "exponent", (float, int), w, required=False, default=0.75))
        return rd.wrap(
            w,
            PowerLawDeflection.from_handbook,
            size["overall_diameter"],
            size["static_loaded_radius"],
            size["rated_load"],
            exponent,
        )
    raise DataFileError(rd.path, f"{w}.model", "'power_law' or 'handbook'", model)


def load_tires(path=DATA_DIR / "tires.toml", deflection=None):
    """Read a tyre file: a dict of size designation -> :class:`Tire`.

    Parameters
    ----------
    path : path-like
    deflection : {None, "handbook"}
        ``"handbook"`` replaces every tyre's stored law with the handbook rated-point law.

    >>> tires = load_tires()
    >>> sorted(tires)
    ['14.9R30', '18.4R42']
    >>> round(tires['18.4R42'].rolling_radius * 1e3, 1)
    891.4
    """
    rd = _Reader(path)
    data = _parse_toml(path)
    out = {}
    for name, d in data.items():
        if not isinstance(d, dict):
            raise DataFileError(path, name, "a table describing one tyre", d)
        size = {
            "section_width": rd.qty(d, "section_width", "length", name),
            "overall_diameter": rd.qty(d, "overall_diameter", "length", name),
            "rim_diameter": rd.qty(d, "rim_diameter", "length", name),
            "static_loaded_radius": rd.qty(d, "static_loaded_radius", "length", name),
            "rolling_circumference": rd.qty(d, "rolling_circumference", "length", name),
            "rated_load": rd.qty(d, "rated_load", "force", name),
            "inflation_pressure": rd.qty(d, "inflation_pressure", "pressure", name),
        }
        law = _deflection_law(rd, d, name, size, name)
        construction = rd.value(d, "construction", (str,), name)
        tire = rd.wrap(
            name,
            Tire,
            name=name,
            construction=construction,
            deflection_law=law,
            cornering_stiffness=rd.qty(
                d, "cornering_stiffness", "stiffness_per_rad", name, required=False
            ),
            **size,
        )
        if deflection == "handbook":
            tire = tire.with_handbook_deflection()
        elif deflection is not None:
            raise InputError("deflection", repr(deflection), "None or 'handbook'")
        out[name] = tire
    return out


def _mass_properties(rd, data, weight_g, wheelbase, front, rear):
    """Mass properties: given directly, or derived from the measurements of 14.1-14.3."""
    where = "mass_properties"
    given = rd.table(data, where, required=False)
    meas = rd.table(data, "measurements", required=False)
    if given is not None:
        m = rd.qty(given, "mass", "mass", where)
        return dict(
            mass=m,
            cg_ahead=rd.qty(given, "cg_ahead_of_rear_axle", "length", where),
            cg_height=rd.qty(given, "cg_above_rear_axle", "length", where),
            pitch_inertia=rd.qty(given, "pitch_inertia", "inertia", where),
            rear_wheel_mass=rd.qty(given, "rear_wheels_mass", "mass", where, required=False) or 0.0,
            rear_wheel_inertia=rd.qty(
                given, "rear_wheels_inertia", "inertia", where, required=False
            )
            or 0.0,
            yaw_inertia=rd.qty(given, "yaw_inertia", "inertia", where, required=False),
        ), ()
    if meas is None:
        raise DataFileError(
            rd.path, "mass_properties", "a [mass_properties] table or a [measurements] table"
        )
    w = "measurements.level_weighing"
    lvl = rd.table(meas, "level_weighing", "measurements")
    rf = rd.qty(lvl, "front_axle_load", "force", w)
    rr = rd.qty(lvl, "rear_axle_load", "force", w)
    weight = rf + rr
    l = rd.wrap(w, measurement.cg_from_level_weighing, rf, rr, wheelbase)
    w2 = "measurements.raised_weighing"
    rsd = rd.table(meas, "raised_weighing", "measurements")
    n = rd.qty(rsd, "front_wheel_centre_height", "length", w2)
    rr_raised = rd.qty(rsd, "rear_axle_load", "force", w2)
    rf_raised = weight - rr_raised
    slr_f, slr_r = front.tire.static_loaded_radius, rear.tire.static_loaded_radius
    h = rd.wrap(
        w2,
        measurement.cg_height_from_raised_weighing,
        l,
        weight,
        rf_raised,
        wheelbase,
        slr_f,
        slr_r,
        n,
    )
    mass = weight / weight_g
    w3 = "measurements.pendulum"
    pend = rd.table(meas, "pendulum", "measurements")
    pivot = rd.qty(pend, "pivot_above_rear_axle", "length", w3)
    period = rd.qty(pend, "period", "time", w3)
    ro = pivot - h
    if ro <= 0:
        raise DataFileError(
            rd.path,
            f"{w3}.pivot_above_rear_axle_mm",
            f"a pivot above the CG (> {h * 1e3:.1f} mm)",
            pivot * 1e3,
        )
    iyyt = rd.wrap(w3, measurement.pendulum_inertia, period, mass, ro, weight_g)
    w4 = "measurements.rear_wheel"
    wheel = rd.table(meas, "rear_wheel", "measurements")
    wheel_weight = rd.qty(wheel, "weight", "force", w4)
    wheel_inertia = rd.qty(wheel, "inertia", "inertia", w4)
    mw = rear.tires * wheel_weight / weight_g
    derivation = (
        ("weight", weight),
        ("cg_ahead", l),
        ("raised_front_load", rf_raised),
        ("tilt_angle", measurement.raised_tilt_angle(wheelbase, slr_f, slr_r, n)),
        ("cg_height", h),
        ("pivot_to_cg", ro),
        ("pitch_inertia", iyyt),
        ("rear_wheel_weight_each", wheel_weight),
    )
    return dict(
        mass=mass,
        cg_ahead=l,
        cg_height=h,
        pitch_inertia=iyyt,
        rear_wheel_mass=mw,
        rear_wheel_inertia=rear.tires * wheel_inertia,
        yaw_inertia=None,
    ), derivation


def load_tractor(path=HOMEWORK_TRACTOR, tires=None, deflection=None, hitch="standard"):
    """Load a tractor from a TOML data file (see ``data/README.md`` for the format).

    Parameters
    ----------
    path : path-like, default the homework tractor
    tires : path-like, optional -- tyre file; default ``tires.toml`` beside ``path``
    deflection : {None, "handbook"} -- replace the tyres' stored deflection laws
    hitch : str -- which named hitch is in use

    Returns
    -------
    Tractor

    Raises
    ------
    DataFileError
        naming the file, the key and what was expected.

    >>> t = load_tractor(hitch="raised")
    >>> round(t.hitch.below * 1e3)
    37
    """
    path = Path(path)
    rd = _Reader(path)
    data = _parse_toml(path)
    top = rd.table(data, "tractor")
    tire_path = Path(tires) if tires is not None else path.parent / "tires.toml"
    tire_table = load_tires(tire_path, deflection=deflection)
    g = rd.qty(top, "gravity", "acceleration", "tractor", required=False) or 9.80665
    wheelbase = rd.qty(top, "wheelbase", "length", "tractor")

    axles = {}
    ax = rd.table(data, "axles")
    for side in ("front", "rear"):
        where = f"axles.{side}"
        a = rd.table(ax, side, "axles")
        tname = rd.value(a, "tire", (str,), where)
        if tname not in tire_table:
            raise DataFileError(
                path,
                f"{where}.tire",
                f"a tyre named in {tire_path.name}: {sorted(tire_table)}",
                tname,
            )
        count = rd.value(a, "tires", (int,), where)
        axles[side] = rd.wrap(
            where,
            Axle,
            tire_table[tname],
            count,
            rd.value(a, "driven", (bool,), where, required=False, default=side == "rear"),
        )

    props, derivation = _mass_properties(rd, data, g, wheelbase, axles["front"], axles["rear"])

    hitches = []
    htab = rd.table(data, "hitch")
    for hname, hd in htab.items():
        where = f"hitch.{hname}"
        if not isinstance(hd, dict):
            raise DataFileError(
                path, where, "a table with behind_rear_axle_* and below_rear_axle_*", hd
            )
        hitches.append(
            (
                hname,
                rd.wrap(
                    where,
                    Hitch,
                    rd.qty(hd, "behind_rear_axle", "length", where),
                    rd.qty(hd, "below_rear_axle", "length", where),
                ),
            )
        )
    named = dict(hitches)
    if hitch not in named:
        raise InputError("hitch", repr(hitch), f"one of {sorted(named)}")

    et = rd.table(data, "engine")
    speeds = rd.qty(et, "speed", "angular_speed", "engine", array=True)
    torques = rd.qty(et, "torque", "torque", "engine", array=True)
    if len(speeds) != len(torques):
        raise DataFileError(
            path, "engine.torque_Nm", f"{len(speeds)} values, one per speed", len(torques)
        )
    engine = rd.wrap("engine", EngineCurve, tuple(speeds), tuple(torques))
    dtt = rd.table(data, "drivetrain")
    ratios = rd.value(dtt, "gear_ratios", (list,), "drivetrain")
    if not ratios or not all(
        isinstance(x, (int, float)) and not isinstance(x, bool) for x in ratios
    ):
        raise DataFileError(path, "drivetrain.gear_ratios", "a non-empty list of numbers", ratios)
    ftr = rd.value(dtt, "front_to_rear_ratio", (float, int), "drivetrain", required=False)
    drivetrain = rd.wrap(
        "drivetrain",
        Drivetrain,
        engine,
        tuple(float(x) for x in ratios),
        float(rd.value(dtt, "efficiency", (float, int), "drivetrain")),
        None if ftr is None else float(ftr),
        rd.qty(et, "rated_power", "power", "engine", required=False),
    )

    return rd.wrap(
        "tractor",
        Tractor,
        name=rd.value(top, "name", (str,), "tractor"),
        wheelbase=wheelbase,
        front=axles["front"],
        rear=axles["rear"],
        hitch=named[hitch],
        drivetrain=drivetrain,
        gravity=g,
        front_tread=rd.qty(top, "front_tread", "length", "tractor", required=False),
        rear_tread=rd.qty(top, "rear_tread", "length", "tractor", required=False),
        hitches=tuple(hitches),
        derivation=derivation,
        **props,
    )
