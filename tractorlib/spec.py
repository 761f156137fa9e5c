"""A tractor from its spec sheet: what a brochure gives, the rest estimated and reported.

A brochure gives a tractor's mass, wheelbase, static front/rear split, drive, tyre sizes,
rated engine power and speed (perhaps a torque rise), the gear ratios or travel speeds and
the drawbar height. The chapter's analyses need more: the CG height, the pitch inertia,
each tyre's dimensions and load--deflection law, the rolling radii, the hitch position.
:func:`tractor_from_spec` builds a complete :class:`~tractorlib.tractor.Tractor` from a
:class:`SpecSheet`, estimating every missing value by a stated rule, and lists each
estimate in :attr:`SpecTractor.assumptions`; :func:`spec_sensitivity` shows how much each
one moves the main answers (drawbar-pull limits, the operating point, the bounce--pitch
frequencies) when it is changed by +-20 %. :func:`load_spec` reads the same fields from a
short TOML file (``tractorlib/data/homework_spec.toml``, ``data/tx58_spec.toml``).

The rules for what a sheet does not give
----------------------------------------
Tyre dimensions: :mod:`tractorlib.tire_size` (each rule there, with its source). For the
tractor, no published rule was to hand offline, so each is the homework tractor's own ratio
(Goering et al. 2003, problems 14.1--14.4, ``tractorlib/data/homework_tractor.toml``) and
is flagged as such: a tractor built from the homework's spec sheet therefore recovers
these by construction (the round trip tests the tyre rules and the rest, not these).

* ``cg_height``: CG above the ground = 1.215 x rear rolling radius (homework: 1.2146);
* ``pitch_inertia``: radius of gyration about the CG = 0.62 x wheelbase (homework: 0.6225);
* ``rear_wheel_mass``: each rear wheel 221 kg/m^3 x b d^2 (homework: 357.9 kg for the
  18.4R42), its inertia m (0.62 d/2)^2 (homework: 120.1 kg m^2);
* ``hitch_height``: 0.62 x rear rolling radius above the ground (homework: 0.622);
* ``hitch_behind``: 0.34 x wheelbase behind the rear axle (homework: 0.339);
* ``efficiency``: 0.85, the homework's drive-line efficiency (problem 14.5(c));
* ``front_lead``: 0.02 for a driven front axle (MFWD tractors are geared with a small
  lead, commonly 1--5 %);
* ``torque_rise``: 0.25 (tractor diesels usually give 25--40 %; the low end);
* ``peak_torque_speed``: 0.65 x rated speed, also the lowest running speed
  (``tractorlib/data/README.md``: the usual 55--65 % lugging range);
* ``high_idle``: 1.10 x rated speed (governor regulation about 10 %; homework 1.116);
* ``travel_speed``: no gears on the sheet: one gear of 7 km/h at rated engine speed (a
  usual tillage speed).

How a +-20 % change is applied: a value ``x`` becomes ``x (1 +- 0.2)``, except for a
quantity bounded above by 1 (``efficiency``, ``rolling_factor``) whose complement
``1 - x`` (the losses, the radius reduction) is changed instead, and of ``high_idle``,
whose excess ``x - 1`` (the governor regulation) is.

Examples
--------
>>> st = tractor_from_spec(load_spec(HOMEWORK_SPEC))
>>> st.tractor
Tractor('Homework tractor from its spec sheet', mass=10188 kg, wheelbase=2.675 m, cg_ahead=1.196 m, cg_height=0.1921 m, drive=2WD)
>>> [a.name for a in st.assumptions][:4]
['aspect_ratio', 'deflection_ratio', 'rolling_factor', 'load_coefficient']
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

import numpy as np

from . import _validate as v
from ._datareader import Reader
from .bounce_pitch import natural_frequencies
from .components import Axle, Drivetrain, EngineCurve, Hitch
from .datafile import _source
from .errors import InputError, PhysicalLimitError
from .operating import max_drawbar_pull, operating_point
from .tire_size import DEFAULTS as TIRE_DEFAULTS
from .tire_size import RULES as TIRE_RULES
from .tire_size import parse_tire_size, tire_from_size
from .tractor import MASS_RANGE, WHEELBASE_RANGE, Tractor
from .units import GRAVITY, rpm

__all__ = [
    "SpecSheet",
    "Assumption",
    "SpecTractor",
    "ChapterNumbers",
    "SpecSensitivity",
    "tractor_from_spec",
    "load_spec",
    "chapter_numbers",
    "spec_sensitivity",
    "DRIVES",
    "ASSUMED",
    "DATA",
    "HOMEWORK_SPEC",
    "TX58_SPEC",
    "HOMEWORK_GIVENS",
    "homework_round_trip",
]

#: The drives a sheet may give: ``"2WD"`` (rear driven), ``"MFWD"`` and ``"4WD"`` (both).
DRIVES = ("2WD", "MFWD", "4WD")
#: The top-level ``data/`` folder of a checkout (spec sheets and field data; not installed).
DATA = Path(__file__).resolve().parent.parent / "data"
#: The homework tractor's spec sheet (ships with the package, beside the full data file).
HOMEWORK_SPEC = Path(__file__).resolve().parent / "data" / "homework_spec.toml"
TX58_SPEC = DATA / "tx58_spec.toml"

#: Each rule for a value the sheet may leave out: (default, unit, rule, how +-20 % applies).
ASSUMED = MappingProxyType(
    {
        "aspect_ratio": (TIRE_DEFAULTS["aspect_ratio"], "", TIRE_RULES["aspect_ratio"], "x"),
        "deflection_ratio": (
            TIRE_DEFAULTS["deflection_ratio"],
            "",
            TIRE_RULES["static_loaded_radius"],
            "x",
        ),
        "rolling_factor": (
            TIRE_DEFAULTS["rolling_factor"],
            "",
            TIRE_RULES["rolling_radius"],
            "1-x",
        ),
        "load_coefficient": (
            TIRE_DEFAULTS["load_coefficient"],
            "",
            TIRE_RULES["rated_load"],
            "x",
        ),
        "front_inflation": (
            TIRE_DEFAULTS["inflation_pressure"],
            "Pa",
            "138 kPa: the homework handbook table's pressure",
            "x",
        ),
        "rear_inflation": (
            TIRE_DEFAULTS["inflation_pressure"],
            "Pa",
            "138 kPa: the homework handbook table's pressure",
            "x",
        ),
        "cg_height": (
            None,
            "m",
            "CG above the ground = 1.215 x rear rolling radius "
            "(homework tractor, problem 14.1: 1.2146)",
            "x",
        ),
        "pitch_inertia": (
            None,
            "kg m^2",
            "radius of gyration 0.62 x wheelbase (homework tractor, problem 14.2: 0.6225)",
            "x",
        ),
        "rear_wheel_mass": (
            None,
            "kg",
            "each rear wheel 221 kg/m^3 x b d^2, inertia "
            "m (0.62 d/2)^2 (homework, problem 14.3: 357.9 kg, 120.1 kg m^2)",
            "x",
        ),
        "hitch_height": (
            None,
            "m",
            "0.62 x rear rolling radius above the ground (homework "
            "standard hitch, problem 14.4: 0.622)",
            "x",
        ),
        "hitch_behind": (
            None,
            "m",
            "0.34 x wheelbase behind the rear axle (homework, problem 14.4: 0.339)",
            "x",
        ),
        "efficiency": (
            0.85,
            "",
            "0.85: the homework's drive-line efficiency (problem 14.5(c)); +-20 % on the losses",
            "1-x",
        ),
        "front_lead": (0.02, "", "2 % lead of a driven front axle (MFWD tractors: 1-5 %)", "x"),
        "torque_rise": (0.25, "", "25 % torque rise (tractor diesels: 25-40 %)", "x"),
        "peak_torque_speed": (
            0.65,
            "",
            "peak torque (and lowest running speed) at 0.65 x "
            "rated speed (the usual 55-65 % lugging range)",
            "x",
        ),
        "high_idle": (
            1.10,
            "",
            "high idle 1.10 x rated speed (governor regulation about "
            "10 %; homework 1.116); +-20 % on the regulation",
            "x-1",
        ),
        "travel_speed": (
            7.0 / 3.6,
            "m/s",
            "one gear of 7 km/h at rated engine speed (no "
            "gears on the sheet; a usual tillage speed)",
            "x",
        ),
    }
)

_CG_RATIO, _GYRATION, _WHEEL_DENSITY, _WHEEL_GYRATION = 1.215, 0.62, 221.0, 0.62
_HITCH_HEIGHT, _HITCH_BEHIND = 0.62, 0.34


# ------------------------------------------------------------------------------ the sheet
def _opt(name, value, check, unit, *bounds, **kw):
    return None if value is None else check(name, value, *bounds, unit=unit, scalar=True, **kw)


def _ratios(name, value, unit, lo, hi):
    """A non-empty tuple of numbers within (lo, hi], or None."""
    if value is None:
        return None
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__") or len(value) == 0:
        raise InputError(name, v._describe(value), "a non-empty list of numbers", unit)
    a = np.asarray(v.in_range(name, value, lo, hi, unit, lo_open=True))
    if a.ndim != 1:
        raise InputError(name, v._describe(value), "a flat list of numbers", unit)
    return tuple(float(x) for x in a)


@dataclass(frozen=True)
class SpecSheet:
    """What a tractor's brochure gives (SI units). ``None``: not on the sheet.

    Parameters
    ----------
    name : str
        What the tractor is called.
    mass : float
        kg, within 1 kg to 1000 t.
    wheelbase : float
        m, 0.3 to 20 m.
    front_tire, rear_tire : str
        Size designations (``"14.9-30"``, ``"18.4R42"``, ``"480/70R34"``).
    rated_power : float
        Rated engine power, W, > 0.
    rated_speed : float
        Rated engine speed, rad/s, 50 to 500 rad/s.
    front_share : float or None
        Static front-axle share of the weight, 0 < share < 1 (give it or
        ``front_axle_load``).
    front_axle_load : float or None
        Static front-axle load, N, below the weight.
    drive : {"2WD", "MFWD", "4WD"}
        Which axles are driven.
    front_lead : float or None
        Lead of a driven front axle, -0.2 to 0.2 (0.02 = front wheels 2 % faster).
    front_tires, rear_tires : int
        Tyres per axle, 1 to 8.
    torque_rise : float or None
        (Peak torque - rated torque) / rated torque, 0 to 1.5.
    engine_speeds, engine_torques : tuple of float or None
        A full-throttle torque table instead (rad/s, N m): both or neither.
    lowest_speed : float or None
        Lowest running speed, rad/s (with a torque table).
    gear_ratios : tuple of float or None
        Engine-to-rear-axle ratios, 0 < G <= 1e4.
    travel_speeds : tuple of float or None
        Or the travel speeds at rated engine speed, m/s, 0 < v <= 20.
    efficiency : float or None
        Drive-line efficiency, 0 < eta <= 1.
    hitch_height : float or None
        Drawbar hitch point above the ground, m, 0 to 3 m.
    hitch_behind : float or None
        Hitch point behind the rear axle, m, 0 to 5 m.
    front_inflation, rear_inflation : float or None
        Tyre inflation pressures, Pa, 20 kPa to 1 MPa.
    cg_height : float or None
        CG above the ground, m, 0 to 5 m (if weighed).
    pitch_inertia : float or None
        kg m^2, > 0 (if measured).
    front_tread, rear_tread : float or None
        m (lateral stability).
    gravity : float
        m/s^2, default 9.806 (the book's).
    source : str
        Where the figures come from.
    """

    name: str
    mass: float
    wheelbase: float
    front_tire: str
    rear_tire: str
    rated_power: float
    rated_speed: float
    front_share: float | None = None
    front_axle_load: float | None = None
    drive: str = "2WD"
    front_lead: float | None = None
    front_tires: int = 2
    rear_tires: int = 2
    torque_rise: float | None = None
    engine_speeds: tuple | None = None
    engine_torques: tuple | None = None
    lowest_speed: float | None = None
    gear_ratios: tuple | None = None
    travel_speeds: tuple | None = None
    efficiency: float | None = None
    hitch_height: float | None = None
    hitch_behind: float | None = None
    front_inflation: float | None = None
    rear_inflation: float | None = None
    cg_height: float | None = None
    pitch_inertia: float | None = None
    front_tread: float | None = None
    rear_tread: float | None = None
    gravity: float = GRAVITY
    source: str = ""

    def __post_init__(self):
        def keep(name, value):
            object.__setattr__(self, name, value)

        if not isinstance(self.name, str) or not self.name.strip():
            raise InputError("name", v._describe(self.name), "a non-empty string")
        v.instance("source", self.source, str, "a string")
        keep("mass", v.in_range("mass", self.mass, *MASS_RANGE, "kg", scalar=True))
        keep(
            "wheelbase", v.in_range("wheelbase", self.wheelbase, *WHEELBASE_RANGE, "m", scalar=True)
        )
        for name in ("front_tire", "rear_tire"):
            try:
                parse_tire_size(getattr(self, name))
            except InputError as err:
                raise InputError(name, v._describe(getattr(self, name)), err.valid) from None
        keep(
            "rated_power",
            v.in_range("rated_power", self.rated_power, 0.0, 1e7, "W", lo_open=True, scalar=True),
        )
        keep(
            "rated_speed",
            v.in_range("rated_speed", self.rated_speed, 50.0, 500.0, "rad/s", scalar=True),
        )
        keep(
            "gravity",
            v.in_range("gravity", self.gravity, 0.0, 30.0, "m/s^2", lo_open=True, scalar=True),
        )
        weight = self.mass * self.gravity
        keep(
            "front_share",
            _opt(
                "front_share",
                self.front_share,
                v.in_range,
                "",
                0.0,
                1.0,
                lo_open=True,
                hi_open=True,
            ),
        )
        keep(
            "front_axle_load",
            _opt(
                "front_axle_load",
                self.front_axle_load,
                v.in_range,
                "N",
                0.0,
                weight,
                lo_open=True,
                hi_open=True,
            ),
        )
        if (self.front_share is None) == (self.front_axle_load is None):
            raise InputError(
                "front_share", self.front_share, "given, or front_axle_load given, but not both"
            )
        v.choice("drive", self.drive, DRIVES)
        keep("front_lead", _opt("front_lead", self.front_lead, v.in_range, "", -0.2, 0.2))
        for name in ("front_tires", "rear_tires"):
            keep(name, v.integer(name, getattr(self, name), 1, 8))
        keep("torque_rise", _opt("torque_rise", self.torque_rise, v.in_range, "", 0.0, 1.5))
        keep("engine_speeds", _ratios("engine_speeds", self.engine_speeds, "rad/s", -1e-9, 1e4))
        keep("engine_torques", _ratios("engine_torques", self.engine_torques, "N m", -1e-9, 1e6))
        if (self.engine_speeds is None) != (self.engine_torques is None):
            raise InputError(
                "engine_torques",
                v._describe(self.engine_torques),
                "given with engine_speeds (a torque table needs both)",
            )
        if self.engine_speeds is not None and self.torque_rise is not None:
            raise InputError(
                "torque_rise",
                self.torque_rise,
                "None with a torque table (the table gives the torque rise)",
            )
        keep("lowest_speed", _opt("lowest_speed", self.lowest_speed, v.in_range, "rad/s", 0.0, 1e4))
        if self.lowest_speed is not None and self.engine_speeds is None:
            raise InputError(
                "lowest_speed",
                self.lowest_speed,
                "None without a torque table (it is estimated with the curve)",
            )
        keep("gear_ratios", _ratios("gear_ratios", self.gear_ratios, "", 0.0, 1e4))
        keep("travel_speeds", _ratios("travel_speeds", self.travel_speeds, "m/s", 0.0, 20.0))
        if self.gear_ratios is not None and self.travel_speeds is not None:
            raise InputError(
                "travel_speeds",
                v._describe(self.travel_speeds),
                "None when gear_ratios are given (give one of them)",
            )
        keep(
            "efficiency",
            _opt("efficiency", self.efficiency, v.in_range, "", 0.0, 1.0, lo_open=True),
        )
        for name, lo, hi, unit in (
            ("hitch_height", 0.0, 3.0, "m"),
            ("hitch_behind", 0.0, 5.0, "m"),
            ("front_inflation", 20e3, 1e6, "Pa"),
            ("rear_inflation", 20e3, 1e6, "Pa"),
            ("cg_height", 0.0, 5.0, "m"),
            ("pitch_inertia", 0.0, 1e8, "kg m^2"),
            ("front_tread", 0.0, 10.0, "m"),
            ("rear_tread", 0.0, 10.0, "m"),
        ):
            keep(
                name,
                _opt(
                    name,
                    getattr(self, name),
                    v.in_range,
                    unit,
                    lo,
                    hi,
                    lo_open=name not in ("front_tread", "hitch_behind"),
                ),
            )

    @property
    def static_front_share(self):
        """The front axle's share of the static weight."""
        if self.front_share is not None:
            return self.front_share
        return self.front_axle_load / (self.mass * self.gravity)


# ----------------------------------------------------------------------------- results
@dataclass(frozen=True)
class Assumption:
    """One value the sheet did not give: what was used, by which rule.

    Attributes
    ----------
    name : str -- the key of :data:`ASSUMED` (and of ``overrides``)
    value : float -- as used, SI (``unit``)
    unit : str
    rule : str -- the rule and its source
    perturb : {"x", "1-x", "x-1"} -- what a +-20 % change scales
    """

    name: str
    value: float
    unit: str
    rule: str
    perturb: str = "x"

    def changed(self, change):
        """The value after a relative change ``change`` (e.g. +0.2) as :attr:`perturb` says."""
        change = v.in_range("change", change, -0.9, 0.9, scalar=True)
        if self.perturb == "1-x":
            return 1.0 - (1.0 - self.value) * (1.0 + change)
        if self.perturb == "x-1":
            return 1.0 + (self.value - 1.0) * (1.0 + change)
        return self.value * (1.0 + change)


@dataclass(frozen=True)
class SpecTractor:
    """A tractor built from a :class:`SpecSheet`, with what was assumed.

    Attributes
    ----------
    tractor : Tractor
    spec : SpecSheet
    assumptions : tuple of Assumption -- every value the sheet did not give
    """

    tractor: Tractor
    spec: SpecSheet
    assumptions: tuple

    def assumption(self, name):
        """The :class:`Assumption` called ``name``."""
        for a in self.assumptions:
            if a.name == name:
                return a
        raise InputError("name", name, f"one of {[a.name for a in self.assumptions]}")

    def report(self):
        """The assumptions as text lines: name, value, rule."""
        lines = []
        for a in self.assumptions:
            value = f"{a.value:.4g} {a.unit}".strip()
            lines.append(f"{a.name:18s} {value:>14s}  {a.rule}")
        return "\n".join(lines)


# ------------------------------------------------------------------------------ builder
def _check_overrides(overrides):
    if not isinstance(overrides, dict):
        raise InputError("overrides", v._describe(overrides), "a dict of assumption -> value")
    for name, value in overrides.items():
        if name not in ASSUMED:
            raise InputError(
                "overrides", v._describe(overrides), f"keys among {list(ASSUMED)} ({name!r} is not)"
            )
        v.finite(f"overrides[{name!r}]", value, scalar=True)


def tractor_from_spec(spec, overrides=None):
    """Build a complete :class:`~tractorlib.tractor.Tractor` from a spec sheet.

    Parameters
    ----------
    spec : SpecSheet
    overrides : dict or None
        Values replacing the estimates of :data:`ASSUMED` (name -> value, SI), as the
        sensitivity study uses them. A value the sheet gives is not an assumption and
        cannot be overridden (change the sheet with ``dataclasses.replace``).

    Returns
    -------
    SpecTractor

    Raises
    ------
    InputError
        A bad sheet or override, or a combination that gives no valid tractor (the message
        of the tractor's own check, naming the field).

    Examples
    --------
    >>> st = tractor_from_spec(load_spec(TX58_SPEC))
    >>> st.tractor.drive, round(st.tractor.r_r, 3)
    ('4WD', 0.675)
    >>> round(st.assumption("cg_height").value, 3)
    0.82
    """
    v.instance("spec", spec, SpecSheet, "a SpecSheet")
    overrides = {} if overrides is None else overrides
    _check_overrides(overrides)
    used = []

    def assumed(name, estimate=None):
        default, unit, rule, perturb = ASSUMED[name]
        value = overrides.get(name, default if estimate is None else estimate)
        used.append(Assumption(name, float(value), unit, rule, perturb))
        return float(value)

    def given_or(name, estimate=None):
        given = getattr(spec, name)
        if given is not None:
            if name in overrides:
                raise InputError(
                    "overrides",
                    v._describe(overrides),
                    f"only assumed values ({name!r} is on the sheet)",
                )
            return given
        return assumed(name, estimate)

    inch = any(parse_tire_size(d).form == "inch" for d in (spec.front_tire, spec.rear_tire))
    rules = {}
    if inch:
        rules["aspect_ratio"] = assumed("aspect_ratio")
    for name in ("deflection_ratio", "rolling_factor", "load_coefficient"):
        rules[name] = assumed(name)
    tires = {}
    for side in ("front", "rear"):
        designation = getattr(spec, f"{side}_tire")
        kw = dict(rules)
        if parse_tire_size(designation).form == "metric":
            kw.pop("aspect_ratio", None)
        p = given_or(f"{side}_inflation")
        tires[side] = tire_from_size(designation, inflation_pressure=p, **kw)
    front_driven = spec.drive != "2WD"
    r_r, r_f = tires["rear"].rolling_radius, tires["front"].rolling_radius
    L, m, g = spec.wheelbase, spec.mass, spec.gravity
    cg_ground = given_or("cg_height", _CG_RATIO * r_r)
    inertia = given_or("pitch_inertia", m * (_GYRATION * L) ** 2)
    rear = tires["rear"]
    wheel_est = _WHEEL_DENSITY * rear.section_width * rear.overall_diameter**2
    wheel = assumed("rear_wheel_mass", wheel_est * spec.rear_tires)
    wheel_inertia = wheel * (_WHEEL_GYRATION * rear.overall_diameter / 2) ** 2
    hitch_height = given_or("hitch_height", _HITCH_HEIGHT * r_r)
    hitch_behind = given_or("hitch_behind", _HITCH_BEHIND * L)
    efficiency = given_or("efficiency")
    lead = None
    if front_driven or spec.front_lead is not None:
        lead = spec.front_lead if spec.front_lead is not None else assumed("front_lead")
    engine = _engine(spec, assumed)
    if spec.gear_ratios is not None:
        gears = spec.gear_ratios
    else:
        speeds = spec.travel_speeds or (assumed("travel_speed"),)
        gears = tuple(spec.rated_speed * r_r / s for s in speeds)
    ftr = None if lead is None else r_f / (r_r * (1.0 + lead))
    try:
        dt = Drivetrain(engine, gears, efficiency, ftr, spec.rated_power)
        front = Axle(tires["front"], spec.front_tires, front_driven)
        axle_rear = Axle(rear, spec.rear_tires, True)
        hitch = Hitch(hitch_behind, r_r - hitch_height)
        t = Tractor(
            name=spec.name,
            wheelbase=L,
            front=front,
            rear=axle_rear,
            mass=m,
            cg_ahead=spec.static_front_share * L,
            cg_height=cg_ground - r_r,
            pitch_inertia=inertia,
            rear_wheel_mass=wheel,
            rear_wheel_inertia=wheel_inertia,
            hitch=hitch,
            drivetrain=dt,
            gravity=g,
            front_tread=spec.front_tread,
            rear_tread=spec.rear_tread,
            hitches=(("standard", hitch),),
        )
    except InputError as err:
        raise InputError(
            err.name, err.value, f"{err.valid} (tractor built from the spec sheet {spec.name!r})"
        ) from None
    return SpecTractor(t, spec, tuple(used))


def _engine(spec, assumed):
    """The full-throttle curve: the sheet's torque table, or three lines from rated power,
    rated speed and torque rise (peak at ``peak_torque_speed``, zero at high idle)."""
    if spec.engine_speeds is not None:
        lo = spec.lowest_speed if spec.lowest_speed is not None else 0.0
        return EngineCurve(spec.engine_speeds, spec.engine_torques, lo, spec.rated_speed)
    rise = spec.torque_rise if spec.torque_rise is not None else assumed("torque_rise")
    peak_at = assumed("peak_torque_speed") * spec.rated_speed
    idle = assumed("high_idle") * spec.rated_speed
    rated_torque = spec.rated_power / spec.rated_speed
    return EngineCurve(
        (peak_at, spec.rated_speed, idle),
        (rated_torque * (1 + rise), rated_torque, 0.0),
        peak_at,
        spec.rated_speed,
    )


# ---------------------------------------------------------------------------- the file
_TRACTOR_KEYS = {
    "name": "text",
    "source": "text",
    "description": "text",
    "mass": "mass",
    "wheelbase": "length",
    "front_share": "number",
    "front_axle_load": "force",
    "drive": "text",
    "front_lead": "number",
    "cg_height": "length",
    "pitch_inertia": "inertia",
    "front_tread": "length",
    "rear_tread": "length",
    "gravity": "acceleration",
}
_TIRE_KEYS = {
    "front": "text",
    "rear": "text",
    "front_count": "int",
    "rear_count": "int",
    "front_inflation": "pressure",
    "rear_inflation": "pressure",
}
_ENGINE_KEYS = {
    "rated_power": "power",
    "rated_speed": "angular_speed",
    "torque_rise": "number",
    "speed": ("list", "angular_speed"),
    "torque": ("list", "torque"),
    "lowest_speed": "angular_speed",
}
_DRIVE_KEYS = {"gear_ratios": "numbers", "travel_speeds_kmh": "numbers", "efficiency": "number"}
_HITCH_KEYS = {"height": "length", "behind_rear_axle": "length"}


def load_spec(path):
    """Read a spec sheet from a TOML file (keys carry units, as in the data files).

    Tables ``[tractor]`` (name, mass, wheelbase, ``front_share`` or ``front_axle_load``,
    drive, optional ``front_lead``, ``cg_height``, ``pitch_inertia``, treads, source),
    ``[tires]`` (``front``, ``rear`` designations, ``front_count``, ``rear_count``,
    optional inflation pressures), ``[engine]`` (``rated_power``, ``rated_speed``, optional
    ``torque_rise`` or ``speed``/``torque`` lists and ``lowest_speed``), ``[drivetrain]``
    (``gear_ratios`` or ``travel_speeds_kmh``, optional ``efficiency``), ``[hitch]``
    (optional ``height``, ``behind_rear_axle``). See ``data/tx58_spec.toml``.

    Parameters
    ----------
    path : str or path-like

    Returns
    -------
    SpecSheet

    Raises
    ------
    DataFileError
        The file is missing or malformed (names the file and the key).

    Examples
    --------
    >>> s = load_spec(TX58_SPEC)
    >>> s.drive, s.rear_tire, s.front_tire
    ('4WD', '14.9-30', '11.2-20')
    """

    path = _source(path, "spec sheet")
    rd = Reader(path)
    data = rd.parse()
    rd.check(data, "", {k: "table" for k in ("tractor", "tires", "engine", "drivetrain", "hitch")})
    t = rd.table(data, "tractor")
    rd.check(t, "tractor", _TRACTOR_KEYS)
    ti = rd.table(data, "tires")
    rd.check(ti, "tires", _TIRE_KEYS)
    e = rd.table(data, "engine")
    rd.check(e, "engine", _ENGINE_KEYS)
    d = rd.table(data, "drivetrain", required=False) or {}
    rd.check(d, "drivetrain", _DRIVE_KEYS)
    h = rd.table(data, "hitch", required=False) or {}
    rd.check(h, "hitch", _HITCH_KEYS)
    kmh = rd.value(d, "travel_speeds_kmh", "numbers", "drivetrain", required=False)
    gears = rd.value(d, "gear_ratios", "numbers", "drivetrain", required=False)
    fields = dict(
        name=rd.value(t, "name", "text", "tractor"),
        source=rd.value(t, "source", "text", "tractor", required=False, default=""),
        mass=rd.qty(t, "mass", "mass", "tractor"),
        wheelbase=rd.qty(t, "wheelbase", "length", "tractor"),
        front_share=rd.value(t, "front_share", "number", "tractor", required=False),
        front_axle_load=rd.qty(t, "front_axle_load", "force", "tractor", required=False),
        drive=rd.value(t, "drive", "text", "tractor", required=False, default="2WD"),
        front_lead=rd.value(t, "front_lead", "number", "tractor", required=False),
        cg_height=rd.qty(t, "cg_height", "length", "tractor", required=False),
        pitch_inertia=rd.qty(t, "pitch_inertia", "inertia", "tractor", required=False),
        front_tread=rd.qty(t, "front_tread", "length", "tractor", required=False),
        rear_tread=rd.qty(t, "rear_tread", "length", "tractor", required=False),
        gravity=rd.qty(t, "gravity", "acceleration", "tractor", required=False) or GRAVITY,
        front_tire=rd.value(ti, "front", "text", "tires"),
        rear_tire=rd.value(ti, "rear", "text", "tires"),
        front_tires=rd.value(ti, "front_count", "int", "tires", required=False, default=2),
        rear_tires=rd.value(ti, "rear_count", "int", "tires", required=False, default=2),
        front_inflation=rd.qty(ti, "front_inflation", "pressure", "tires", required=False),
        rear_inflation=rd.qty(ti, "rear_inflation", "pressure", "tires", required=False),
        rated_power=rd.qty(e, "rated_power", "power", "engine"),
        rated_speed=rd.qty(e, "rated_speed", "angular_speed", "engine"),
        torque_rise=rd.value(e, "torque_rise", "number", "engine", required=False),
        engine_speeds=rd.qty(e, "speed", "angular_speed", "engine", required=False, array=True),
        engine_torques=rd.qty(e, "torque", "torque", "engine", required=False, array=True),
        lowest_speed=rd.qty(e, "lowest_speed", "angular_speed", "engine", required=False),
        gear_ratios=None if gears is None else tuple(gears),
        travel_speeds=None if kmh is None else tuple(x / 3.6 for x in kmh),
        efficiency=rd.value(d, "efficiency", "number", "drivetrain", required=False),
        hitch_height=rd.qty(h, "height", "length", "hitch", required=False),
        hitch_behind=rd.qty(h, "behind_rear_axle", "length", "hitch", required=False),
    )
    for key in ("engine_speeds", "engine_torques"):
        if fields[key] is not None:
            fields[key] = tuple(fields[key])
    return rd.call(SpecSheet, **fields, _where="tractor")


# --------------------------------------------------------------------- the main answers
@dataclass(frozen=True)
class ChapterNumbers:
    """The chapter's main numbers for one tractor and duty (SI).

    Attributes
    ----------
    gear : int
    drawbar_pull, drawbar_angle, cone_index : float -- the duty (N, rad, Pa)
    static_front, static_rear : float -- static axle loads, N (eqs 14.32--14.33)
    stability, traction, power, max_pull : float -- drawbar-pull limits in ``gear``, N
        (:func:`~tractorlib.statics.max_drawbar_pull`; inf where not reached)
    governing : str
    status : str -- of the operating point at ``drawbar_pull``
    slip, travel_speed, tractive_efficiency, engine_speed : float -- that operating point
        (NaN unless ``status == "ok"``)
    f1, f2 : float -- bounce--pitch natural frequencies, Hz (eq. 14.44)
    """

    gear: int
    drawbar_pull: float
    drawbar_angle: float
    cone_index: float
    static_front: float
    static_rear: float
    stability: float
    traction: float
    power: float
    max_pull: float
    governing: str
    status: str
    slip: float
    travel_speed: float
    tractive_efficiency: float
    engine_speed: float
    f1: float
    f2: float

    #: the numbers a sensitivity table shows, with the unit and scale they print in
    SHOWN = (
        ("stability", "kN", 1e-3),
        ("traction", "kN", 1e-3),
        ("power", "kN", 1e-3),
        ("slip", "%", 100.0),
        ("travel_speed", "km/h", 3.6),
        ("tractive_efficiency", "%", 100.0),
        ("f1", "Hz", 1.0),
        ("f2", "Hz", 1.0),
    )

    def as_dict(self):
        """Field name -> value."""
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}

    def lines(self):
        """Text lines in the units a person reads."""
        out = [
            f"duty: gear {self.gear}, pull {self.drawbar_pull / 1e3:.4g} kN, drawbar angle "
            f"{math.degrees(self.drawbar_angle):.3g} deg, cone index "
            f"{self.cone_index / 1e3:.4g} kPa",
            f"static axle loads: front {self.static_front / 1e3:.4g} kN, rear "
            f"{self.static_rear / 1e3:.4g} kN",
            f"drawbar-pull limits: stability {_kn(self.stability)}, traction "
            f"{_kn(self.traction)}, power {_kn(self.power)} -> {self.governing} governs",
            f"operating point: {self.status}, slip {100 * self.slip:.3g} %, speed "
            f"{3.6 * self.travel_speed:.3g} km/h, tractive efficiency "
            f"{100 * self.tractive_efficiency:.3g} %, engine {self.engine_speed / rpm:.4g} rpm",
            f"bounce-pitch frequencies: {self.f1:.3g} Hz, {self.f2:.3g} Hz",
        ]
        return out


def _kn(x):
    return "not reached" if math.isinf(x) else f"{x / 1e3:.4g} kN"


def _nearest_gear(tractor, speed=7.0 / 3.6):
    dt = tractor.drivetrain
    rated = dt.engine.rated_speed or dt.engine.speeds[int(np.argmax(dt.engine.torques))]
    v0 = rated * tractor.r_r / np.asarray(dt.gear_ratios)
    return int(np.argmin(np.abs(v0 - speed))) + 1


def chapter_numbers(tractor, gear=None, drawbar_pull=None, drawbar_angle=0.0, cone_index=1750e3):
    """The chapter's main numbers for a tractor: limits, operating point, ride.

    Parameters
    ----------
    tractor : Tractor
    gear : int or None
        Default: the gear nearest 7 km/h at rated engine speed without slip.
    drawbar_pull : float or None
        ``P cos(alpha)``, N, >= 0; default a quarter of the weight.
    drawbar_angle : float
        rad, as in :func:`~tractorlib.statics.operating_point`.
    cone_index : float
        Pa, > 0.

    Returns
    -------
    ChapterNumbers

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> n = chapter_numbers(load_tractor(), 7, 30e3, np.radians(15))
    >>> n.status, round(n.slip, 3), round(n.f1, 2)
    ('ok', 0.074, 1.68)
    """

    v.instance("tractor", tractor, Tractor, "a Tractor")
    gear = _nearest_gear(tractor) if gear is None else gear
    tractor.drivetrain.ratio(gear)
    if drawbar_pull is None:
        drawbar_pull = 0.25 * tractor.weight
    pull = v.nonnegative("drawbar_pull", drawbar_pull, "N", scalar=True)
    alpha = v.finite("drawbar_angle", drawbar_angle, "rad", scalar=True)
    ci = v.positive("cone_index", cone_index, "Pa", scalar=True)
    lim = max_drawbar_pull(tractor, gear, drawbar_angle=alpha, cone_index=ci)
    op = operating_point(tractor, pull, gear, drawbar_angle=alpha, cone_index=ci)
    modes = natural_frequencies(tractor)
    f1, f2 = (float(x) for x in np.asarray(modes.frequency, dtype=float))
    front, rear = tractor.static_axle_loads
    return ChapterNumbers(
        gear,
        pull,
        alpha,
        ci,
        front,
        rear,
        float(lim.stability),
        float(lim.traction),
        float(lim.power),
        float(lim.max_pull),
        str(lim.governing),
        str(op.status),
        float(op.s_r),
        float(op.travel_speed),
        float(op.tractive_efficiency),
        float(op.engine_speed),
        f1,
        f2,
    )


# ------------------------------------------------------------------------- sensitivity
@dataclass(frozen=True)
class SpecSensitivity:
    """How the main answers move with each assumption changed by +-``change``.

    Attributes
    ----------
    base : ChapterNumbers -- with every assumption as estimated
    change : float -- the relative change applied (0.2)
    rows : tuple of (str, float, float, ChapterNumbers or str) -- assumption name, signed
        change, value used, the numbers (or the reason no tractor or answer exists)
    """

    base: ChapterNumbers
    change: float
    rows: tuple = field(repr=False)

    def table(self):
        """Rows of dicts: assumption, change, value, then each shown number's relative
        change in percent of its base value (None where either is not finite)."""
        out = []
        for name, dx, value, nums in self.rows:
            row = {"assumption": name, "change": dx, "value": value}
            for key, _unit, _scale in ChapterNumbers.SHOWN:
                if isinstance(nums, str):
                    row[key] = None
                    continue
                b, x = getattr(self.base, key), getattr(nums, key)
                ok = math.isfinite(b) and math.isfinite(x) and b != 0
                row[key] = 100.0 * (x / b - 1.0) if ok else None
            row["note"] = nums if isinstance(nums, str) else ""
            out.append(row)
        return out

    def text(self):
        """The table as fixed-width text (changes in % of the base value)."""
        keys = [k for k, _, _ in ChapterNumbers.SHOWN]
        head = f"{'assumption':18s} {'change':>6s} " + " ".join(f"{k[:9]:>9s}" for k in keys)
        lines = [head]
        for row in self.table():
            cells = " ".join("        -" if row[k] is None else f"{row[k]:+9.2f}" for k in keys)
            lines.append(
                f"{row['assumption']:18s} {row['change']:+6.0%} {cells} {row['note']}".rstrip()
            )
        return "\n".join(lines)


def spec_sensitivity(
    spec, gear=None, drawbar_pull=None, drawbar_angle=0.0, cone_index=1750e3, change=0.2
):
    """Sensitivity of the main answers to each assumption of a spec-built tractor.

    Each :class:`Assumption` of :func:`tractor_from_spec` is changed by ``-change`` and
    ``+change`` (see the module notes for how), one at a time, the tractor rebuilt and
    :func:`chapter_numbers` recomputed at the same duty.

    Parameters
    ----------
    spec : SpecSheet
    gear, drawbar_pull, drawbar_angle, cone_index
        The duty, as in :func:`chapter_numbers` (the gear is fixed from the base tractor).
    change : float
        Relative change, 0 < change <= 0.5 (default 0.2).

    Returns
    -------
    SpecSensitivity

    Examples
    --------
    >>> s = spec_sensitivity(load_spec(HOMEWORK_SPEC), 7, 30e3, np.radians(15))
    >>> row = [r for r in s.table() if r["assumption"] == "pitch_inertia"][1]
    >>> row["change"], round(row["f1"], 2), row["slip"]
    (0.2, -7.72, 0.0)
    """
    v.instance("spec", spec, SpecSheet, "a SpecSheet")
    change = v.in_range("change", change, 0.0, 0.5, lo_open=True, scalar=True)
    st = tractor_from_spec(spec)
    base = chapter_numbers(st.tractor, gear, drawbar_pull, drawbar_angle, cone_index)
    rows = []
    for a in st.assumptions:
        for dx in (-change, change):
            value = a.changed(dx)
            try:
                t = tractor_from_spec(spec, {a.name: value}).tractor
                nums = chapter_numbers(
                    t, base.gear, base.drawbar_pull, base.drawbar_angle, base.cone_index
                )
            except (InputError, PhysicalLimitError) as err:
                nums = f"no answer: {err}"
            rows.append((a.name, dx, value, nums))
    return SpecSensitivity(base, change, tuple(rows))


# ------------------------------------------------------------------------ command line
def _run_spec(args):
    """``python -m tractorlib spec``: the derived tractor, its assumptions, its numbers."""
    st = tractor_from_spec(load_spec(args.path))
    t = st.tractor
    print(t)
    for side in ("front", "rear"):
        tire = getattr(t, side).tire
        print(
            f"  {side} {tire.name} x{getattr(t, side).tires}: {tire.construction}, width "
            f"{tire.section_width * 1e3:.0f} mm, overall diameter {tire.overall_diameter * 1e3:.0f}"
            f" mm, section height {tire.section_height * 1e3:.0f} mm, static loaded radius "
            f"{tire.static_loaded_radius * 1e3:.0f} mm, rolling radius "
            f"{tire.rolling_radius * 1e3:.0f} mm, rated load {tire.rated_load / 1e3:.3g} kN"
        )
    print("\nassumed (not on the sheet):")
    print(st.report())
    pull = None if args.pull is None else args.pull * 1e3
    nums = chapter_numbers(
        t, args.gear, pull, math.radians(args.drawbar_angle), args.cone_index * 1e3
    )
    print("\nthe chapter's main numbers:")
    print("\n".join("  " + line for line in nums.lines()))
    if args.sensitivity:
        s = spec_sensitivity(
            st.spec, nums.gear, nums.drawbar_pull, nums.drawbar_angle, nums.cone_index
        )
        print("\nchange of each answer (%) for -20 % / +20 % on each assumption:")
        print(s.text())
    return 0


def add_command(sub):
    """Add the ``spec`` subcommand to the CLI's argparse subparsers."""
    p = sub.add_parser(
        "spec",
        help="a tractor from its spec sheet: derived values, "
        "assumptions and the chapter's main numbers",
    )
    p.add_argument("path", help="the spec sheet, a TOML file (see data/tx58_spec.toml)")
    p.add_argument("--gear", type=int, default=None, help="gear (default: nearest 7 km/h)")
    p.add_argument(
        "--pull",
        type=float,
        default=None,
        metavar="KN",
        help="drawbar pull, kN (default: a quarter of the weight)",
    )
    p.add_argument("--drawbar-angle", type=float, default=0.0, metavar="DEG")
    p.add_argument("--cone-index", type=float, default=1750.0, metavar="KPA")
    p.add_argument("--sensitivity", action="store_true", help="also the +-20 % sensitivity table")
    p.set_defaults(func=_run_spec)


# --------------------------------------------------------------- the homework round trip
#: What the homework problems themselves give beyond the spec sheet (not a brochure's):
#: the raised hitch of problem 14.5 (300 mm above the standard one) and the cornering
#: stiffnesses of problem 14.10 (N/rad per tyre, front and rear).
HOMEWORK_GIVENS = MappingProxyType({"raised_hitch": 0.300, "cornering_stiffness": (176e3, 158e3)})


def homework_round_trip():
    """Every homework answer from the spec-built tractor next to the full data file's.

    The tractor of ``tractorlib/data/homework_spec.toml`` (spec-sheet fields only) gets the problems'
    own givens (:data:`HOMEWORK_GIVENS`), then :func:`tractorlib.homework.solve_all` runs on
    it and on the data-file tractor.

    Returns
    -------
    list of dict
        ``id``, ``unit``, ``data_file`` (the answer from the full data file), ``spec``
        (from the spec sheet), ``rel_diff`` (``spec / data_file - 1``, or the difference
        when the data-file value is 0; None for text answers).

    Examples
    --------
    >>> rows = homework_round_trip()
    >>> r = [r for r in rows if r["id"] == "14.1a.l"][0]
    >>> r["unit"], round(r["rel_diff"], 6)
    ('mm', 0.0)
    """

    from .homework import solve_all

    t = tractor_from_spec(load_spec(HOMEWORK_SPEC)).tractor
    h = t.hitch
    raised = Hitch(h.behind, h.below - HOMEWORK_GIVENS["raised_hitch"])
    cf, cr = HOMEWORK_GIVENS["cornering_stiffness"]
    t = t.replace(
        hitches=t.hitches + (("raised", raised),),
        front=dataclasses.replace(
            t.front, tire=dataclasses.replace(t.front.tire, cornering_stiffness=cf)
        ),
        rear=dataclasses.replace(
            t.rear, tire=dataclasses.replace(t.rear.tire, cornering_stiffness=cr)
        ),
    )
    rows = []
    for a, b in zip(solve_all(), solve_all(tractor=t)):
        row = {"id": a.id, "unit": a.unit, "data_file": a.computed, "spec": b.computed}
        if a.is_numeric:
            x, y = float(a.computed), float(b.computed)
            row["rel_diff"] = y / x - 1 if x else y - x
        else:
            row["rel_diff"] = None
        rows.append(row)
    return rows
