"""The given data of problems 14.1--14.11 as one value, and the tractor they describe.

:class:`HomeworkInputs` holds every number the problem set gives (weighings, pendulum,
hitch points, pull, gears, slopes, soil, drive ratio, stiffnesses, turn, loader) in the
units a student reads them in. :data:`BOOK` is the book's set; a variant
(:mod:`tractorlib.homework.variants`) is another instance. :func:`homework_tractor`
builds the :class:`~tractorlib.tractor.Tractor` from the inputs exactly as
:func:`~tractorlib.datafile.load_tractor` does from the data file: for :data:`BOOK` the two
agree field for field.

>>> t = homework_tractor(BOOK)
>>> round(t.cg_ahead * 1e3, 1), round(t.pitch_inertia)
(1196.5, 28256)
"""

from __future__ import annotations

import dataclasses
import difflib
from dataclasses import dataclass, fields
from functools import lru_cache

from .. import _validate as v
from .. import measurement
from ..components import Hitch
from ..datafile import load_tractor
from ..errors import InputError
from ..stability import FrontLoader
from ..tractor import Tractor
from ..units import deg, kN, kPa, mm

__all__ = ["HomeworkInputs", "BOOK", "homework_tractor", "mass_properties"]


@dataclass(frozen=True)
class HomeworkInputs:
    """Every given of problems 14.1--14.11, in the units of the problem statements.

    Field names end in their unit (``_kN``, ``_mm``, ``_deg``, ``_s``, ``_kPa``,
    ``_kN_per_rad``, ``_m``, ``_N``); plain names are ratios, gears or kg m^2.

    Every value is a single real number kept as a float (the gears ``int`` 1 ... 15);
    their physical ranges are checked where they are used, by the library's functions.

    >>> HomeworkInputs(gear_14_5=3.5)
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: gear_14_5 = 3.5 is invalid: must be an integer 1..15
    """

    # 14.1 weighing (static loaded radii)
    level_front_kN: float = 44.6858
    level_rear_kN: float = 55.2177
    raised_height_mm: float = 1600.0
    raised_rear_kN: float = 59.1881
    # 14.2 pendulum
    pivot_above_axle_mm: float = 2200.0
    period_s: float = 3.694
    # 14.3 one rear wheel
    wheel_weight_kN: float = 3.510
    wheel_inertia_kg_m2: float = 120.1
    # 14.4 drawbar and standard hitch
    drawbar_angle_deg: float = 15.0
    rear_resistance_ratio: float = 0.0325
    hitch_behind_mm: float = 907.0
    hitch_below_mm: float = 337.0
    # 14.5 raised hitch, soil, gear
    hitch_raise_mm: float = 300.0
    cone_index_kPa: float = 1750.0
    gear_14_5: int = 3
    # 14.6 two-wheel-drive operating point
    pull_kN: float = 30.0
    gear_14_6: int = 7
    slope_14_6_deg: float = 10.0
    # 14.7 four-wheel drive
    front_to_rear_ratio: float = 0.759
    # 14.8 rearward overturn
    slope_14_8_deg: float = 15.0
    theta_14_8_deg: float = 20.0
    pitch_rate_14_8: float = 1.6  # rad/s
    # 14.10 cornering stiffness of one tyre
    cornering_front_kN_per_rad: float = 176.0
    cornering_rear_kN_per_rad: float = 158.0
    # 14.11 tricycle tractor in a turn, front-end loader
    turn_radius_m: float = 7.0
    turn_speed_m_s: float = 6.2
    front_tread_m: float = 0.5
    rear_tread_m: float = 2.0
    loader_weight_N: float = 4000.0
    bucket_load_N: float = 5000.0
    loader_ahead_m: float = 2.0
    loader_above_m: float = 1.75

    def __post_init__(self):
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name in _GEARS:
                value = v.integer(f.name, value, 1, 15)
            else:
                value = v.finite(f.name, value, scalar=True)
            object.__setattr__(self, f.name, value)

    # -- SI views used by the solvers --
    @property
    def drawbar_angle(self):
        """alpha, rad (downward)."""
        return self.drawbar_angle_deg * deg

    @property
    def cone_index(self):
        """CI, Pa."""
        return self.cone_index_kPa * kPa

    @property
    def pull(self):
        """P cos(alpha) of 14.6-14.7, N."""
        return self.pull_kN * kN

    @property
    def loader(self):
        """The loader plus its bucket load of 14.11(b)."""
        return FrontLoader(
            weight=self.loader_weight_N + self.bucket_load_N,
            ahead=self.loader_ahead_m,
            above=self.loader_above_m,
        )

    def as_dict(self):
        """Field name -> value (JSON-ready)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}

    def replace(self, **changes):
        """A copy with some inputs changed (an unknown name is an error naming it)."""
        names = [f.name for f in fields(self)]
        for name in changes:
            if name not in names:
                near = difflib.get_close_matches(name, names, n=1)
                hint = f" (did you mean {near[0]!r}?)" if near else ""
                raise InputError(name, changes[name], "an input of HomeworkInputs" + hint)
        return dataclasses.replace(self, **changes)


_GEARS = ("gear_14_5", "gear_14_6")


#: The book's inputs (the default variant).
BOOK = HomeworkInputs()


def mass_properties(inputs, base):
    """Mass, CG and inertias from the 14.1--14.3 measurements (eqs 14.57--14.62).

    Parameters
    ----------
    inputs : HomeworkInputs
    base : Tractor -- supplies wheelbase, tyres, gravity and the rear tyre count

    Returns
    -------
    dict of Tractor field -> value, including ``derivation``

    >>> p = mass_properties(BOOK, load_tractor())
    >>> round(p["cg_height"] * 1e3, 1)
    191.3
    """
    v.instance("inputs", inputs, HomeworkInputs, "a HomeworkInputs")
    v.instance("base", base, Tractor, "a Tractor")
    g, big_l = base.gravity, base.wheelbase
    rf, rr = inputs.level_front_kN * kN, inputs.level_rear_kN * kN
    weight = rf + rr
    l = measurement.cg_from_level_weighing(rf, rr, big_l)
    n = inputs.raised_height_mm * mm
    rf_raised = weight - inputs.raised_rear_kN * kN
    slr_f = base.front.tire.static_loaded_radius
    slr_r = base.rear.tire.static_loaded_radius
    h = measurement.cg_height_from_raised_weighing(l, weight, rf_raised, big_l, slr_f, slr_r, n)
    mass = weight / g
    ro = inputs.pivot_above_axle_mm * mm - h
    if ro <= 0:
        raise InputError("pivot_above_axle_mm", inputs.pivot_above_axle_mm, "above the CG", "mm")
    iyyt = measurement.pendulum_inertia(inputs.period_s, mass, ro, g)
    tilt = measurement.raised_tilt_angle(big_l, slr_f, slr_r, n)
    found = (weight, l, rf_raised, tilt, h, ro, iyyt)
    each = (inputs.wheel_weight_kN * kN, inputs.wheel_inertia_kg_m2, base.rear.tires)
    return measurement.measured_mass_properties(*found, each, g)


@lru_cache(maxsize=4)
def _base_tractor(deflection):
    return load_tractor(deflection=deflection)  # frozen: safe to share


def homework_tractor(inputs=BOOK, deflection=None):
    """The homework tractor with the measurements and settings of ``inputs``.

    Tyres, wheelbase, engine and gears are the book's; the mass properties come from the
    inputs' weighings and pendulum, the standard and raised hitches from 14.4--14.5, the
    drive ratio G_f/G_r from 14.7, the tyres' cornering stiffness from 14.10 and the
    treads from 14.11.

    Parameters
    ----------
    inputs : HomeworkInputs
    deflection : {None, "handbook"} -- as in :func:`~tractorlib.datafile.load_tractor`

    >>> homework_tractor() == load_tractor()
    True
    """
    v.instance("inputs", inputs, HomeworkInputs, "a HomeworkInputs")
    if deflection is not None:
        v.choice("deflection", deflection, ("handbook",))
    base = _base_tractor(deflection)
    std = Hitch(inputs.hitch_behind_mm * mm, inputs.hitch_below_mm * mm)
    raised = Hitch(
        inputs.hitch_behind_mm * mm, (inputs.hitch_below_mm - inputs.hitch_raise_mm) * mm
    )
    front = dataclasses.replace(
        base.front,
        tire=dataclasses.replace(
            base.front.tire, cornering_stiffness=inputs.cornering_front_kN_per_rad * kN
        ),
    )
    rear = dataclasses.replace(
        base.rear,
        tire=dataclasses.replace(
            base.rear.tire, cornering_stiffness=inputs.cornering_rear_kN_per_rad * kN
        ),
    )
    return base.replace(
        front=front,
        rear=rear,
        hitch=std,
        hitches=(("standard", std), ("raised", raised)),
        drivetrain=dataclasses.replace(
            base.drivetrain, front_to_rear_ratio=inputs.front_to_rear_ratio
        ),
        front_tread=inputs.front_tread_m,
        rear_tread=inputs.rear_tread_m,
        **mass_properties(inputs, base),
    )
