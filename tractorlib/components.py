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
import html
import math
from dataclasses import dataclass

import numpy as np

from . import _validate as v
from .errors import EngineTorqueLimitError, InputError
from .results import EngineStallError
from .traction import DeflectionLaw, PowerLawDeflection, coefficients_for

__all__ = ["Tire", "Axle", "Hitch", "EngineCurve", "Drivetrain"]


# -------------------------------------------------------------------------- summaries
def _num(x, unit=""):
    """A number to 4 significant digits (no trailing zeros, no exponent from 1e-3 to 1e6).

    >>> _num(0.9070, "m"), _num(10188.3, "kg"), _num(30889.0 / 1e3, "kN"), _num(2.5e-5)
    ('0.907 m', '10188 kg', '30.89 kN', '2.5e-05')
    """
    x = float(x)
    if x == 0 or not math.isfinite(x) or not 1e-3 <= abs(x) < 1e6:
        text = f"{x:.4g}"
    else:
        text = f"{x:.{max(0, 3 - math.floor(math.log10(abs(x))))}f}"
        text = text.rstrip("0").rstrip(".") if "." in text else text
    return f"{text} {unit}".rstrip()


class _Summary:
    """One-line ``repr`` and a small HTML table (``_repr_html_``) for the data classes.

    A subclass gives ``_line()``, the text inside ``Name(...)``, and ``_rows()``, the
    (label, text) pairs of its table. The dataclasses are declared with ``repr=False`` so
    that :func:`dataclasses.dataclass` keeps these; equality and hashing are unchanged.
    """

    def _line(self):
        raise NotImplementedError

    def _rows(self):
        return [("", self._line())]

    def __repr__(self):
        return f"{type(self).__name__}({self._line()})"

    def _repr_html_(self):
        cells = "".join(
            f"<tr><td>{html.escape(k)}</td><td>{html.escape(str(val))}</td></tr>"
            for k, val in self._rows()
        )
        title = html.escape(type(self).__name__)
        return f"<table><caption style='text-align:left'><b>{title}</b></caption>{cells}</table>"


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
        b, d and the rim diameter, m.
    static_loaded_radius, rolling_circumference : float
        Handbook values, m.
    rated_load : float
        N.
    inflation_pressure : float
        Pa.
    deflection_law : DeflectionLaw
        The load--deflection relation (the stand-in for Problem 13.3): any object with
        ``deflection(load)`` and ``spring_rate(load)``, see
        :class:`tractorlib.traction.DeflectionLaw` (the data files give a
        :class:`~tractorlib.traction.PowerLawDeflection`).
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


@dataclass(frozen=True, repr=False)
class Axle(_Summary):
    """An axle: its tyre, how many of them, and whether it is driven.

    Parameters
    ----------
    tire : Tire
        The tyre (all tyres of an axle are alike).
    tires : int
        Number of tyres on the axle (2 singles, 4 duals), >= 1.
    driven : bool
        Whether the axle is driven (the rear always is; the front in 4WD, problem 14.7).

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
        v.integer_at_least("tires", self.tires, 1)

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
        v.in_range("hitch.behind", self.behind, 0.0, 5.0, "m")
        v.in_range("hitch.below", self.below, -5.0, 5.0, "m")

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
        Engine speeds, rad/s, strictly increasing.
    torques : tuple of float
        Full-throttle torques at those speeds, N m, >= 0.
    lowest_speed : float
        Lowest running (lugging) speed, rad/s, from ``speeds[0]`` to below high idle
        (default 0: the whole curve is usable). See ``data/README.md`` for the homework
        engine's 1400 rpm.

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
        lo = float(self.lowest_speed)
        if lo != 0.0 or s[0] != 0.0:
            v.in_range("lowest_speed", lo, float(s[0]), float(s[-1]), "rad/s", hi_open=True)
        object.__setattr__(self, "lowest_speed", lo)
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
        s = np.asarray(v.nonnegative("engine_speed", speed, "rad/s"), dtype=float)
        out = np.interp(s, self.speeds, self.torques, right=0.0)
        return float(out) if out.ndim == 0 else out

    def power(self, speed):
        """Full-throttle power (W) at engine speed (rad/s)."""
        return np.asarray(self.torque(speed)) * np.asarray(speed)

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
        t = np.asarray(v.nonnegative("engine_torque", torque, "N m"), dtype=float)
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
        Overall engine-to-rear-axle ratios G_r, gear 1 first, > 0.
    efficiency : float
        Drive-line efficiency, 0 < efficiency <= 1.
    front_to_rear_ratio : float or None
        G_f/G_r for a driven front axle (problem 14.7).
    rated_power : float or None
        Rated engine power, W.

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
        g = np.asarray(self.gear_ratios, dtype=float)
        if g.ndim != 1 or g.size < 1:
            raise InputError("gear_ratios", self.gear_ratios, "a non-empty list")
        v.positive("gear_ratios", g)
        object.__setattr__(self, "gear_ratios", tuple(g.tolist()))
        v.in_range("efficiency", self.efficiency, 0.0, 1.0, lo_open=True)
        if self.front_to_rear_ratio is not None:
            v.positive("front_to_rear_ratio", self.front_to_rear_ratio)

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
        """Rear ratio G_r of a gear, numbered from 1."""
        n = len(self.gear_ratios)
        if isinstance(gear, bool) or not isinstance(gear, (int, np.integer)) or not 1 <= gear <= n:
            raise InputError("gear", gear, f"an integer 1 <= gear <= {n}")
        return self.gear_ratios[gear - 1]
