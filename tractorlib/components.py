"""The tractor's components as frozen dataclasses: tyres, axles, hitches, engine, gears.

:class:`Tire`, :class:`Axle`, :class:`Hitch`, :class:`EngineCurve` and :class:`Drivetrain`
are the parts a :class:`~tractorlib.tractor.Tractor` is built from (sec. 14.3 symbols, SI
units). Each validates its fields on construction (an
:class:`~tractorlib.errors.InputError` names the field, the value and the valid range) and
prints as one summary line, or as a small table in a notebook (``_repr_html_``). They are
importable from :mod:`tractorlib.tractor` and :mod:`tractorlib` as well.

Examples
--------
>>> from tractorlib.components import Hitch
>>> Hitch(0.907, 0.337)
Hitch(behind=0.907 m, below=0.337 m)
>>> Hitch(0.907, 0.337) == Hitch(0.907, 0.337)
True
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from . import _validate as v
from ._summary import _num, _Summary
from .brixius import coefficients_for
from .deflection_law import DeflectionLaw, PowerLawDeflection
from .errors import EngineTorqueLimitError, InputError
from .results import EngineStallError

__all__ = [
    "Tire",
    "Axle",
    "Hitch",
    "EngineCurve",
    "Drivetrain",
    "MAX_TIRES_PER_AXLE",
    "MAX_GEARS",
    "RATED_POWER_RANGE",
    "check_deflection",
]


#: Most gears a drive train may have.
MAX_GEARS = 64
#: A rated power lies within these multiples of the engine curve's largest power.
RATED_POWER_RANGE = (0.5, 1.05)
#: Most tyres one axle may carry (2 singles, 4 duals, 6 triples, 8 for a quad set).
MAX_TIRES_PER_AXLE = 8

_TIRE_LENGTHS = (
    "section_width",
    "overall_diameter",
    "rim_diameter",
    "static_loaded_radius",
    "rolling_circumference",
)
_UNIT = dict.fromkeys(_TIRE_LENGTHS, "m") | {"rated_load": "N", "inflation_pressure": "Pa"}
#: Plausible tyre data, SI (m, N, Pa, N/rad): a value outside is a typing or unit mistake.
TIRE_RANGES = {
    "section_width": (0.02, 3.0),
    "overall_diameter": (0.1, 5.0),
    "rim_diameter": (0.05, 4.0),
    "rated_load": (10.0, 2.0e6),
    "inflation_pressure": (1.0e3, 2.0e6),
    "cornering_stiffness": (1.0, 1.0e7),
}


def _set(obj, name, value):
    """Store a checked (normalised) value on a frozen dataclass."""
    object.__setattr__(obj, name, value)


def _text(name, value, what):
    """A non-empty string, or an InputError naming ``name``."""
    if not isinstance(value, str) or not value.strip():
        raise InputError(name, v._describe(value), f"a non-empty string ({what})")
    return value


def check_deflection(tire, load, name, what, least=0.0):
    """Check that ``tire``'s law deflects it by more than 0 and less than its section height
    under ``load`` (N, one tyre), else raise an InputError naming ``name`` (``what`` says
    which load it is): a tyre flat on its rim is none the mobility number (14.20) describes.
    With ``least`` (a fraction) the deflection must also be at least that share of it.

    Examples
    --------
    >>> from tractorlib import load_tires
    >>> tire = load_tires()["18.4R42"]
    >>> check_deflection(tire, 30e3, "deflection_law", "rated_load")
    >>> check_deflection(tire, 3e6, "rear", "the static load")
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: rear = a law giving 2747 mm at the static load (3000 kN per tyre) is invalid: must be a law giving less than the section height 397.6 mm there (at or beyond it the tyre is flat on its rim)
    """
    v.instance("tire", tire, Tire, "a Tire")
    load = v.positive("load", load, "N", scalar=True)
    least = v.in_range("least", least, 0.0, 1.0, hi_open=True, scalar=True)
    _text("name", name, "the parameter an error names")
    _text("what", what, "which load it is")
    try:
        d = float(np.asarray(tire.deflection_law.deflection(load), dtype=float))
    except InputError:
        raise
    except Exception as err:  # a user's own law that fails: say so, naming it
        raise InputError(
            name,
            v._describe(tire.deflection_law),
            f"a law whose deflection({load:g}) gives a number (it raised "
            f"{type(err).__name__}: {err})",
        ) from None
    h = tire.section_height
    if least and math.isfinite(d) and 0.0 < d < least * h:
        raise InputError(
            name,
            v._Shown(f"a law giving {d * 1e3:.4g} mm at {what} ({load / 1e3:.4g} kN per tyre)"),
            f"a law giving at least {least:.0%} of the section height ({least * h * 1e3:.4g} "
            "mm) there: a tyre that hardly deflects under load is a unit or typing mistake",
        )
    if not (math.isfinite(d) and 0.0 < d < h):
        raise InputError(
            name,
            v._Shown(f"a law giving {d * 1e3:.4g} mm at {what} ({load / 1e3:.4g} kN per tyre)"),
            f"a law giving less than the section height {h * 1e3:.4g} mm there (at or beyond "
            "it the tyre is flat on its rim)",
        )


# ---------------------------------------------------------------------------- parts
@dataclass(frozen=True, repr=False)
class Tire(_Summary):
    """One tyre (handbook data), SI units.

    Parameters
    ----------
    name : str
        Size designation, e.g. ``"18.4R42"``.
    construction : {"radial", "bias"}
        Selects the Brixius coefficients (eqs 14.20--14.22).
    section_width, overall_diameter, rim_diameter : float
        b, d and the rim diameter, m (each within :data:`TIRE_RANGES`, as the loads,
        pressure and cornering stiffness are).
    static_loaded_radius, rolling_circumference : float
        Handbook values, m.
    rated_load : float
        N.
    inflation_pressure : float
        Pa.
    deflection_law : DeflectionLaw
        The load--deflection relation (the stand-in for Problem 13.3): any object with
        ``deflection(load)`` and ``spring_rate(load)``, see
        :class:`tractorlib.deflection_law.DeflectionLaw` (the data files give a
        :class:`~tractorlib.deflection_law.PowerLawDeflection`). At the rated load it must
        deflect the tyre by at least 1 % and less than 100 % of its section height.
    cornering_stiffness : float or None
        N/rad per tyre (sec. 14.8).

    Examples
    --------
    >>> from tractorlib import load_tires
    >>> load_tires()["18.4R42"]
    Tire('18.4R42', radial, overall_diameter=1.862 m, rolling_radius=0.8914 m, rated_load=30.89 kN)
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
    deflection_law: DeflectionLaw
    cornering_stiffness: float | None = None

    def __post_init__(self):
        _text("name", self.name, "the size designation, e.g. '18.4R42'")
        v.choice("construction", self.construction, ("radial", "bias"))
        for name in _TIRE_LENGTHS + ("rated_load", "inflation_pressure"):
            lo, hi = TIRE_RANGES.get(name, (0.0, math.inf))
            value = v.in_range(
                name, getattr(self, name), lo, hi, _UNIT[name], lo_open=not lo, scalar=True
            )
            _set(self, name, value)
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
        if self.cornering_stiffness is not None:
            _set(
                self,
                "cornering_stiffness",
                v.in_range(
                    "cornering_stiffness",
                    self.cornering_stiffness,
                    *TIRE_RANGES["cornering_stiffness"],
                    "N/rad",
                    scalar=True,
                ),
            )
        v.instance(
            "deflection_law",
            self.deflection_law,
            DeflectionLaw,
            "a DeflectionLaw (an object with deflection(load) and spring_rate(load))",
        )
        check_deflection(self, self.rated_load, "deflection_law", "rated_load", least=0.01)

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

    def _line(self):
        return (
            f"{self.name!r}, {self.construction}, "
            f"overall_diameter={_num(self.overall_diameter, 'm')}, "
            f"rolling_radius={_num(self.rolling_radius, 'm')}, "
            f"rated_load={_num(self.rated_load / 1e3, 'kN')}"
        )

    def _rows(self):
        rows = [
            ("size", self.name),
            ("construction", self.construction),
            ("section width", _num(self.section_width, "m")),
            ("overall diameter", _num(self.overall_diameter, "m")),
            ("rim diameter", _num(self.rim_diameter, "m")),
            ("static loaded radius", _num(self.static_loaded_radius, "m")),
            ("rolling radius", _num(self.rolling_radius, "m")),
            ("rated load", _num(self.rated_load / 1e3, "kN")),
            ("inflation pressure", _num(self.inflation_pressure / 1e3, "kPa")),
        ]
        if self.cornering_stiffness is not None:
            rows.append(("cornering stiffness", _num(self.cornering_stiffness / 1e3, "kN/rad")))
        return rows

    def deflection(self, load):
        """Deflection (m) of this tyre under a vertical load (N, > 0; vectorised)."""
        return self.deflection_law.deflection(v.positive("load", load, "N"))

    def spring_rate(self, load):
        """Vertical spring rate (N/m) of this tyre at a load (N, > 0): dW/d(delta)."""
        return self.deflection_law.spring_rate(v.positive("load", load, "N"))

    def with_handbook_deflection(self, exponent=0.75):
        """A copy whose deflection law is the handbook rated-point law (no fitted constants).

        ``exponent``: the law's exponent k, 0 < k <= 2 (default 3/4).
        """
        exponent = v.finite("exponent", exponent, scalar=True)
        law = PowerLawDeflection.from_handbook(
            self.overall_diameter, self.static_loaded_radius, self.rated_load, exponent
        )
        return dataclasses.replace(self, deflection_law=law)


@dataclass(frozen=True, repr=False)
class Axle(_Summary):
    """An axle: its tyre, how many of them, and whether it is driven.

    Parameters
    ----------
    tire : Tire
        The tyre (all tyres of an axle are alike).
    tires : int
        Number of tyres on the axle (2 singles, 4 duals), 1 to :data:`MAX_TIRES_PER_AXLE`.
    driven : bool
        Whether the axle is driven (the rear always is; the front in 4WD, problem 14.7):
        ``True`` or ``False`` only.

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> load_tractor().rear
    Axle(4 x '18.4R42', driven=True)
    """

    tire: Tire
    tires: int
    driven: bool

    def __post_init__(self):
        v.instance("tire", self.tire, Tire, "a Tire")
        v.integer("tires", self.tires, 1, MAX_TIRES_PER_AXLE)
        _set(self, "tires", int(self.tires))
        _set(self, "driven", v.flag("driven", self.driven))

    def _line(self):
        return f"{self.tires} x {self.tire.name!r}, driven={self.driven}"

    def _rows(self):
        return [("tyres", f"{self.tires} x {self.tire.name}"), ("driven", str(self.driven))]


@dataclass(frozen=True, repr=False)
class Hitch(_Summary):
    """Hitch point relative to the rear-axle centre at theta = 0, m.

    See EQUATIONS.md section 0 and reading 3.

    Parameters
    ----------
    behind : float
        h3 sin(phi0), rearward of the rear-axle centre, m (0 to 5).
    below : float
        h3 cos(phi0), toward the ground from the rear-axle centre, m (-5 to 5).

    Examples
    --------
    >>> hh = Hitch(0.907, 0.337)
    >>> hh
    Hitch(behind=0.907 m, below=0.337 m)
    >>> round(hh.h3, 4), round(math.degrees(hh.phi0), 3)
    (0.9676, 69.617)
    """

    behind: float
    below: float

    def __post_init__(self):
        _set(self, "behind", v.in_range("hitch.behind", self.behind, 0.0, 5.0, "m", scalar=True))
        _set(self, "below", v.in_range("hitch.below", self.below, -5.0, 5.0, "m", scalar=True))

    def _line(self):
        return f"behind={_num(self.behind, 'm')}, below={_num(self.below, 'm')}"

    def _rows(self):
        return [
            ("behind the rear axle", _num(self.behind, "m")),
            ("below the rear axle", _num(self.below, "m")),
            ("h3", _num(self.h3, "m")),
            ("phi0", _num(math.degrees(self.phi0), "deg")),
        ]

    @property
    def h3(self):
        """Distance rear-axle centre -> hitch, m."""
        return math.hypot(self.behind, self.below)

    @property
    def phi0(self):
        """Angle phi_0 from the downward normal, turning rearward, rad."""
        return math.atan2(self.behind, self.below)


@dataclass(frozen=True, repr=False)
class EngineCurve(_Summary):
    """Full-throttle engine torque versus speed, piecewise linear through the points, with
    the engine's lowest running speed.

    The operating point (problem 14.5(c)) lies on the part of the curve from the largest
    torque of the running range (speeds from ``lowest_speed`` up) upward in speed, where
    torque must not increase with speed. A load that needs more torque than the running
    range gives pulls the engine below its lowest running speed: it stalls (status
    ``"stall"``, :class:`~tractorlib.results.EngineStallError`), even where the curve
    itself (extended, like the book's linearisation, towards standstill) would give it.

    Parameters
    ----------
    speeds : tuple of float
        Engine speeds, rad/s, strictly increasing, 0 to 1e4.
    torques : tuple of float
        Full-throttle torques at those speeds, N m, 0 to 1e6, falling to high idle.
    lowest_speed : float
        Lowest running (lugging) speed, rad/s, from ``speeds[0]`` to below high idle
        (default 0: the whole curve is usable). See ``data/README.md`` for the homework
        engine's 1400 rpm.
    rated_speed : float or None
        Rated engine speed, rad/s, between the first speed and high idle and above
        ``lowest_speed`` (optional; informative, the operating point does not use it).

    Attributes
    ----------
    max_torque : float
        Largest torque on the whole curve, N m.
    max_running_torque : float
        Largest torque at or above ``lowest_speed``, N m: the most the running engine gives.
    max_speed : float
        High idle, rad/s.

    Examples
    --------
    >>> from tractorlib.units import rpm
    >>> e = EngineCurve((0.0, 2150 * rpm, 2400 * rpm), (1360.0, 500.0, 0.0), 1400 * rpm)
    >>> e
    EngineCurve(3 points, max_torque=1360 N m, max_speed=251.3 rad/s, lowest_speed=146.6 rad/s)
    >>> round(float(e.torque(2000 * rpm)), 1), round(e.max_running_torque, 1)
    (560.0, 800.0)
    >>> round(float(e.speed_for_torque(629.0)) / rpm, 1)
    1827.5
    >>> e.speed_for_torque(900.0)
    Traceback (most recent call last):
    ...
    tractorlib.results.EngineStallError: engine torque needed 900.0 N m exceeds the 800.0 N m the engine gives at or above its lowest running speed (1400 rpm): it stalls
    """

    speeds: tuple
    torques: tuple
    lowest_speed: float = 0.0
    rated_speed: float | None = None

    def __post_init__(self):
        s = np.asarray(v.real("engine speeds", self.speeds, "rad/s"))
        t = np.asarray(v.real("engine torques", self.torques, "N m"))
        if s.ndim != 1 or s.size < 2 or s.shape != t.shape:
            raise InputError(
                "engine curve",
                v._Shown(f"{s.size} speeds, {t.size} torques"),
                "two equal-length lists of at least 2 points",
            )
        v.in_range("engine speeds", s, 0.0, 1e4, "rad/s")
        v.in_range("engine torques", t, 0.0, 1e6, "N m")
        if np.any(np.diff(s) <= 0):
            raise InputError("engine speeds", list(np.round(s, 3)), "strictly increasing", "rad/s")
        k = int(np.argmax(t))
        if np.any(np.diff(t[k:]) > 0):
            raise InputError(
                "engine torques", t.tolist(), "non-increasing above the peak-torque speed", "N m"
            )
        if not t[-1] < t[k]:
            raise InputError(
                "engine torques", t.tolist(), "falling to high idle (the last speed)", "N m"
            )
        _set(self, "speeds", tuple(s.tolist()))
        _set(self, "torques", tuple(t.tolist()))
        lo = v.finite("lowest_speed", self.lowest_speed, "rad/s", scalar=True)
        if lo != 0.0 or s[0] != 0.0:
            v.in_range("lowest_speed", lo, float(s[0]), float(s[-1]), "rad/s", hi_open=True)
        _set(self, "lowest_speed", lo)
        if self.rated_speed is not None:
            rated = v.in_range(
                "rated_speed",
                self.rated_speed,
                float(s[0]),
                float(s[-1]),
                "rad/s",
                lo_open=True,
                hi_open=True,
                scalar=True,
            )
            if lo >= rated:
                raise InputError(
                    "lowest_speed",
                    lo,
                    f"< rated_speed = {rated:.6g} rad/s: the engine must run from its lowest "
                    "speed up through its rated speed",
                    "rad/s",
                )
            _set(self, "rated_speed", rated)
        # the running branch: from the largest running torque up to high idle
        keep = s > lo
        rs = np.concatenate(([max(lo, s[0])], s[keep]))
        rt = np.concatenate(([float(np.interp(rs[0], s, t))], t[keep]))
        j = int(np.argmax(rt))
        object.__setattr__(self, "_branch", (rt[j:][::-1].copy(), rs[j:][::-1].copy()))

    def _line(self):
        text = (
            f"{len(self.speeds)} points, max_torque={_num(self.max_torque, 'N m')}, "
            f"max_speed={_num(self.max_speed, 'rad/s')}"
        )
        if self.lowest_speed > 0:
            text += f", lowest_speed={_num(self.lowest_speed, 'rad/s')}"
        return text

    def _rows(self):
        rpm = 30 / math.pi
        return [
            ("points", str(len(self.speeds))),
            ("peak torque", _num(self.max_torque, "N m")),
            ("high idle", f"{_num(self.max_speed, 'rad/s')} ({_num(self.max_speed * rpm, 'rpm')})"),
            ("lowest running speed", _num(self.lowest_speed * rpm, "rpm")),
            ("most torque while running", _num(self.max_running_torque, "N m")),
            ("speeds", ", ".join(_num(x * rpm) for x in self.speeds) + " rpm"),
            ("torques", ", ".join(_num(x) for x in self.torques) + " N m"),
        ]

    @property
    def max_torque(self):
        """Peak torque of the whole curve, N m (may lie below the lowest running speed)."""
        return max(self.torques)

    @property
    def max_running_torque(self):
        """Largest torque at or above the lowest running speed, N m."""
        return float(self._branch[0][-1])

    @property
    def max_speed(self):
        """High idle (highest speed on the curve), rad/s."""
        return self.speeds[-1]

    def torque(self, speed):
        """Full-throttle torque (N m) at engine speed (rad/s); zero above high idle (the
        curve as given, also below the lowest running speed)."""
        s = np.asarray(v.nonnegative("speed", speed, "rad/s"), dtype=float)
        out = np.interp(s, self.speeds, self.torques, right=0.0)
        return float(out) if out.ndim == 0 else out

    def power(self, speed):
        """Full-throttle power (W) at engine speed (rad/s)."""
        s = np.asarray(v.nonnegative("speed", speed, "rad/s"), dtype=float)
        out = np.interp(s, self.speeds, self.torques, right=0.0) * s
        return float(out) if out.ndim == 0 else out

    @property
    def peak_power(self):
        """Largest full-throttle power on the curve, W, and the speed (rad/s) where it is.

        Power is a parabola on each linear piece: the largest is at a point of the curve or
        at a vertex inside a piece.

        >>> from tractorlib.units import rpm
        >>> e = EngineCurve((0.0, 2150 * rpm, 2400 * rpm), (1360.0, 500.0, 0.0))
        >>> p, n = e.peak_power
        >>> round(p / 1e3, 1), round(n / rpm)
        (121.1, 1700)
        """
        s, t = np.asarray(self.speeds), np.asarray(self.torques)
        cands = list(s)
        slope = np.diff(t) / np.diff(s)
        for i in np.flatnonzero(slope < 0):
            vertex = (t[i] - slope[i] * s[i]) / (-2.0 * slope[i])
            if s[i] < vertex < s[i + 1]:
                cands.append(float(vertex))
        cands = np.asarray(cands)
        p = np.interp(cands, s, t) * cands
        j = int(np.argmax(p))
        return float(p[j]), float(cands[j])

    def _speed(self, torque):
        """Speed (rad/s) on the running branch for torques (vectorised, no checks)."""
        return np.interp(torque, *self._branch)

    def speed_for_torque(self, torque):
        """Engine speed (rad/s) at which the full-throttle curve gives ``torque`` (N m),
        on the running branch (at or above :attr:`lowest_speed`).

        Raises
        ------
        EngineTorqueLimitError
            if the torque exceeds the peak torque of the curve.
        EngineStallError
            (a subclass) if it exceeds :attr:`max_running_torque` only: the curve gives it
            below the lowest running speed alone.
        """
        t = np.asarray(v.nonnegative("torque", torque, "N m"), dtype=float)
        need = float(np.max(t)) if t.size else 0.0
        if need > self.max_torque * (1 + 1e-12):
            raise EngineTorqueLimitError(
                f"engine torque needed {need:.1f} N m exceeds the maximum {self.max_torque:.1f} N m"
            )
        if need > self.max_running_torque * (1 + 1e-12):
            raise EngineStallError(
                f"engine torque needed {need:.1f} N m exceeds the "
                f"{self.max_running_torque:.1f} N m the engine gives at or above its lowest "
                f"running speed ({self.lowest_speed * 30 / math.pi:.0f} rpm): it stalls"
            )
        out = self._speed(t)
        return float(out) if out.ndim == 0 else out


@dataclass(frozen=True, repr=False)
class Drivetrain(_Summary):
    """Engine, gears and drive-line efficiency (sec. 14.3, eq. 14.14; problem 14.5).

    Parameters
    ----------
    engine : EngineCurve
        Full-throttle torque curve.
    gear_ratios : tuple of float
        Overall engine-to-rear-axle ratios G_r, gear 1 first, 0 < G_r <= 1e4.
    efficiency : float
        Drive-line efficiency, 0 < efficiency <= 1.
    front_to_rear_ratio : float or None
        G_f/G_r for a driven front axle (problem 14.7), 0 < G_f/G_r <= 10.
    rated_power : float or None
        Rated engine power, W, within :data:`RATED_POWER_RANGE` times the largest power
        of the engine curve (a rated power the curve cannot give, or one far below it, is
        a typing or unit mistake).

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> load_tractor().drivetrain
    Drivetrain(15 gears, G_r=316.6..23.31, efficiency=0.85, front_to_rear_ratio=0.759)
    """

    engine: EngineCurve
    gear_ratios: tuple
    efficiency: float
    front_to_rear_ratio: float | None = None
    rated_power: float | None = None

    def __post_init__(self):
        v.instance("engine", self.engine, EngineCurve, "an EngineCurve")
        g = np.asarray(v.in_range("gear_ratios", self.gear_ratios, 0.0, 1e4, lo_open=True))
        if g.ndim != 1 or g.size < 1 or g.size > MAX_GEARS:
            raise InputError("gear_ratios", self.gear_ratios, f"a list of 1 to {MAX_GEARS} ratios")
        _set(self, "gear_ratios", tuple(g.tolist()))
        eff = v.in_range("efficiency", self.efficiency, 0.0, 1.0, lo_open=True, scalar=True)
        _set(self, "efficiency", eff)
        if self.front_to_rear_ratio is not None:
            ftr = v.in_range(
                "front_to_rear_ratio",
                self.front_to_rear_ratio,
                0.0,
                10.0,
                lo_open=True,
                scalar=True,
            )
            _set(self, "front_to_rear_ratio", ftr)
        if self.rated_power is not None:
            p = v.positive("rated_power", self.rated_power, "W", scalar=True)
            peak, at = self.engine.peak_power
            lo, hi = RATED_POWER_RANGE
            if not lo * peak <= p <= hi * peak:
                raise InputError(
                    "rated_power",
                    p,
                    f"{lo:g} to {hi:g} times the {peak / 1e3:.1f} kW the engine curve gives "
                    f"at most (at {at * 30 / math.pi:.0f} rpm): {lo * peak / 1e3:.1f} to "
                    f"{hi * peak / 1e3:.1f} kW",
                    "W",
                )
            _set(self, "rated_power", p)

    def _line(self):
        g = self.gear_ratios
        text = f"{len(g)} gears, G_r={_num(g[0])}..{_num(g[-1])}, efficiency={self.efficiency:g}"
        if self.front_to_rear_ratio is not None:
            text += f", front_to_rear_ratio={self.front_to_rear_ratio:g}"
        return text

    def _rows(self):
        rows = [
            ("gears", str(len(self.gear_ratios))),
            ("G_r", ", ".join(_num(x) for x in self.gear_ratios)),
            ("efficiency", f"{self.efficiency:g}"),
            ("engine", self.engine._line()),
        ]
        if self.front_to_rear_ratio is not None:
            rows.append(("G_f / G_r", f"{self.front_to_rear_ratio:g}"))
        if self.rated_power is not None:
            rows.append(("rated power", _num(self.rated_power / 1e3, "kW")))
        return rows

    def ratio(self, gear):
        """Rear ratio G_r of a gear, numbered from 1 (an integer, not 3.0 or True)."""
        n = len(self.gear_ratios)
        if isinstance(gear, (bool, np.bool_)) or not isinstance(gear, (int, np.integer)):
            raise InputError("gear", v._describe(gear), f"an integer 1 <= gear <= {n}")
        if not 1 <= gear <= n:
            raise InputError("gear", gear, f"an integer 1 <= gear <= {n}")
        return self.gear_ratios[int(gear) - 1]
