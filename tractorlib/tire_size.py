"""Tyre size designations and the tyre dimensions they imply.

A brochure gives a tractor's tyres as size designations, not as the handbook rows the
chapter's analyses need (section width, overall and rim diameter, static loaded radius,
rolling circumference, rated load: the inputs of the mobility number, eq. 14.20).
:func:`parse_tire_size` reads the three forms found on tractors,

* bias, inch sizes: ``"14.9-30"`` (section width 14.9 in, rim 30 in);
* radial, inch sizes: ``"18.4R42"``;
* metric: ``"480/70R34"`` (section width 480 mm, aspect ratio 70 %, rim 34 in; ``-`` or
  ``B`` instead of ``R`` for a bias or belted-bias tyre; an ``IF`` or ``VF`` prefix is
  accepted and does not change the dimensions),

and :func:`tire_from_size` derives a whole :class:`~tractorlib.components.Tire` by the
rules below. Each rule is a stated, replaceable assumption (a keyword argument), never a
hidden constant.

The rules and their sources
---------------------------
:data:`RULES` holds them; the numbers were checked against the two rows of the handbook
table printed with the chapter's homework (``tractorlib/data/tires.toml``, 14.9R30 and
18.4R42, both at 138 kPa):

``section width``
    the nominal width of the designation (inches x 25.4 mm, or the metric millimetres).
    The handbook widths are 1.7-2.0 % wider than nominal (a tyre's width inflated on its
    rim); the nominal figure is kept, as a brochure gives it.
``aspect ratio`` (inch sizes)
    0.85: the conventional inch-size agricultural drive tyres are the "85 series" (section
    height 85 % of the width; a metric size states its own). The table gives 0.851
    (18.4R42) and 0.865 (14.9R30).
``overall diameter``
    rim diameter + 2 x section height, the geometry of the designation.
``static loaded radius``
    ``d/2 - deflection_ratio x h`` with ``deflection_ratio`` = 0.22: the tyre deflects by
    22 % of its section height at its rated load (table: 0.213 and 0.220). No bias-ply row
    was to hand, so bias tyres use the same ratio: an assumption.
``rolling radius``
    ``rolling_factor x d/2`` with ``rolling_factor`` = 0.96 (table: 0.958 and 0.963);
    rolling circumference = 2 pi x rolling radius.
``rated load``
    ``load_coefficient x p x b x d`` with ``load_coefficient`` = 0.27 (inflation pressure
    p, Pa; nominal width b and overall diameter d, m; table: 0.257 and 0.283): a carcass
    carries load in proportion to its inflation pressure and the size of its footprint. A
    crude rule, used only to place the rated point of the load--deflection law.
``deflection law``
    the handbook rated-point law of :meth:`~tractorlib.traction.PowerLawDeflection.from_handbook`
    (deflection at the rated load = d/2 - static loaded radius, exponent 3/4), as for any
    tyre of the library without a fitted law.

Examples
--------
>>> s = parse_tire_size("480/70R34")
>>> s.construction, round(s.section_width * 1e3), round(s.overall_diameter, 4)
('radial', 480, 1.5356)
>>> parse_tire_size("14.9-30").construction
'bias'
>>> t = tire_from_size("18.4R42")
>>> round(t.overall_diameter, 3), round(t.static_loaded_radius, 3), round(t.rolling_radius, 3)
(1.861, 0.843, 0.893)
>>> parse_tire_size("18.4/42")
Traceback (most recent call last):
...
tractorlib.errors.InputError: designation = '18.4/42' is invalid: must be a tyre size such as '14.9-30' (bias), '18.4R42' (radial) or '480/70R34' (metric); '18.4/42' is none of these forms
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from types import MappingProxyType

from . import _validate as v
from .components import Tire
from .errors import InputError
from .traction import PowerLawDeflection
from .units import inch as INCH

__all__ = ["TireSize", "parse_tire_size", "tire_from_size", "RULES", "DEFAULTS"]

_EXAMPLES = "a tyre size such as '14.9-30' (bias), '18.4R42' (radial) or '480/70R34' (metric)"
_INCH = re.compile(r"^(?P<w>\d{1,2}(?:\.\d{1,2})?)\s*(?P<sep>-|R)\s*(?P<rim>\d{1,2}(?:\.\d)?)$")
_METRIC = re.compile(
    r"^(?:IF|VF)?\s*(?P<w>\d{2,4})\s*/\s*(?P<ar>\d{2,3})\s*(?P<sep>-|R|B)\s*"
    r"(?P<rim>\d{1,2}(?:\.\d)?)$"
)
#: Valid ranges of the parts of a designation (inches; mm and percent for metric sizes).
LIMITS = {"inch_width": (3.0, 50.0), "metric_width": (100, 1300), "aspect": (25, 100)}
RIM_RANGE = (8.0, 54.0)

#: The default value of each rule of :func:`tire_from_size` (dimensionless, Pa).
DEFAULTS = MappingProxyType(
    {
        "aspect_ratio": 0.85,
        "deflection_ratio": 0.22,
        "rolling_factor": 0.96,
        "load_coefficient": 0.27,
        "inflation_pressure": 138e3,
    }
)

#: Each rule of the derivation, in words, with its source.
RULES = MappingProxyType(
    {
        "section_width": "nominal width of the designation (in x 25.4 mm, or metric mm)",
        "aspect_ratio": "inch sizes: 0.85, the conventional '85 series' of agricultural drive "
        "tyres (homework handbook table: 0.851, 0.865); metric sizes state theirs",
        "overall_diameter": "rim diameter + 2 x section height (geometry of the designation)",
        "static_loaded_radius": "d/2 - 0.22 x section height: 22 % deflection at the rated "
        "load (homework handbook table: 0.213, 0.220; no bias row to hand, same ratio used)",
        "rolling_radius": "0.96 x d/2 (homework handbook table: 0.958, 0.963)",
        "rated_load": "0.27 x inflation pressure x width x overall diameter (homework "
        "handbook table: 0.257, 0.283)",
        "inflation_pressure": "138 kPa when not given (the homework handbook table's pressure)",
        "deflection_law": "handbook rated-point power law, exponent 3/4 "
        "(PowerLawDeflection.from_handbook)",
    }
)


@dataclass(frozen=True)
class TireSize:
    """A parsed tyre size designation (SI).

    Attributes
    ----------
    designation : str -- as written (stripped)
    construction : {"bias", "radial"}
    form : {"inch", "metric"}
    section_width : float, m -- nominal
    rim_diameter : float, m
    aspect_ratio : float -- section height / width (inch sizes: the assumed series)
    """

    designation: str
    construction: str
    form: str
    section_width: float
    rim_diameter: float
    aspect_ratio: float

    @property
    def section_height(self):
        """h = aspect ratio x section width, m."""
        return self.aspect_ratio * self.section_width

    @property
    def overall_diameter(self):
        """d = rim diameter + 2 h, m."""
        return self.rim_diameter + 2 * self.section_height


def _bad(designation, why):
    return InputError("designation", designation, f"{_EXAMPLES}; {why}")


def parse_tire_size(designation, aspect_ratio=None):
    """Parse a tyre size designation.

    Parameters
    ----------
    designation : str
        ``"14.9-30"``, ``"18.4R42"`` or ``"480/70R34"`` (see the module notes).
    aspect_ratio : float or None
        Section height / width assumed for an inch size, 0.3 to 1.2 (default
        ``DEFAULTS["aspect_ratio"]`` = 0.85); a metric size states its own and must not be
        given one.

    Returns
    -------
    TireSize

    Raises
    ------
    InputError
        Naming ``designation`` and saying what is wrong (form, width or rim out of range).

    Examples
    --------
    >>> s = parse_tire_size("14.9R30")
    >>> round(s.section_width, 5), round(s.rim_diameter, 4), s.aspect_ratio
    (0.37846, 0.762, 0.85)
    >>> parse_tire_size("480/70R34").aspect_ratio
    0.7
    """
    if not isinstance(designation, str) or not designation.strip():
        raise InputError("designation", v._describe(designation), _EXAMPLES)
    text = designation.strip()
    up = text.upper()
    if aspect_ratio is not None:
        aspect_ratio = v.in_range("aspect_ratio", aspect_ratio, 0.3, 1.2, scalar=True)
    m = _INCH.match(up)
    if m:
        w, rim = float(m["w"]), float(m["rim"])
        lo, hi = LIMITS["inch_width"]
        if not lo <= w <= hi:
            raise _bad(text, f"a section width of {w:g} in is outside {lo:g} to {hi:g} in")
        form, width = "inch", w * INCH
        ratio = DEFAULTS["aspect_ratio"] if aspect_ratio is None else aspect_ratio
    else:
        m = _METRIC.match(up)
        if not m:
            raise _bad(text, f"{text!r} is none of these forms")
        w, ar, rim = int(m["w"]), int(m["ar"]), float(m["rim"])
        lo, hi = LIMITS["metric_width"]
        if not lo <= w <= hi:
            raise _bad(text, f"a section width of {w} mm is outside {lo} to {hi} mm")
        lo, hi = LIMITS["aspect"]
        if not lo <= ar <= hi:
            raise _bad(text, f"an aspect ratio of {ar} % is outside {lo} to {hi} %")
        if aspect_ratio is not None:
            raise InputError(
                "aspect_ratio", aspect_ratio, f"None for a metric size ({text!r} states {ar} %)"
            )
        form, width, ratio = "metric", w / 1e3, ar / 100
    lo, hi = RIM_RANGE
    if not lo <= rim <= hi:
        raise _bad(text, f"a rim diameter of {rim:g} in is outside {lo:g} to {hi:g} in")
    construction = "radial" if m["sep"] == "R" else "bias"
    return TireSize(text, construction, form, width, rim * INCH, ratio)


def tire_from_size(
    designation,
    inflation_pressure=None,
    aspect_ratio=None,
    deflection_ratio=None,
    rolling_factor=None,
    load_coefficient=None,
    cornering_stiffness=None,
):
    """A :class:`~tractorlib.components.Tire` from a size designation, by the rules of
    :data:`RULES` (each a keyword argument; ``None`` takes :data:`DEFAULTS`).

    Parameters
    ----------
    designation : str
        The size (see :func:`parse_tire_size`).
    inflation_pressure : float or None
        Pa, 20 kPa to 1 MPa (default 138 kPa).
    aspect_ratio : float or None
        Inch sizes only, 0.3 to 1.2 (default 0.85).
    deflection_ratio : float or None
        Deflection at the rated load / section height, 0.02 to 0.6 (default 0.22).
    rolling_factor : float or None
        Rolling radius / (d/2), 0.8 to 1.0 (default 0.96).
    load_coefficient : float or None
        Rated load / (p b d), 0.05 to 1.0 (default 0.27).
    cornering_stiffness : float or None
        N/rad per tyre (handling only), passed to the Tire.

    Returns
    -------
    Tire

    Examples
    --------
    >>> t = tire_from_size("14.9-30", inflation_pressure=120e3)
    >>> t.construction, round(t.rated_load / 1e3, 2)
    ('bias', 17.23)
    """
    size = parse_tire_size(designation, aspect_ratio)
    p = DEFAULTS["inflation_pressure"] if inflation_pressure is None else inflation_pressure
    p = v.in_range("inflation_pressure", p, 20e3, 1e6, "Pa", scalar=True)
    rules = {}
    for name, value, lo, hi in (
        ("deflection_ratio", deflection_ratio, 0.02, 0.6),
        ("rolling_factor", rolling_factor, 0.8, 1.0),
        ("load_coefficient", load_coefficient, 0.05, 1.0),
    ):
        value = DEFAULTS[name] if value is None else value
        rules[name] = v.in_range(name, value, lo, hi, scalar=True)
    d, h, b = size.overall_diameter, size.section_height, size.section_width
    slr = d / 2 - rules["deflection_ratio"] * h
    rolling = rules["rolling_factor"] * d / 2
    if rolling <= slr:
        raise InputError(
            "rolling_factor",
            rules["rolling_factor"],
            f"> {slr / (d / 2):.4g}: the rolling radius must exceed the static loaded "
            f"radius ({slr:.4g} m; deflection_ratio = {rules['deflection_ratio']:g})",
        )
    rated = rules["load_coefficient"] * p * b * d
    law = PowerLawDeflection.from_handbook(
        d,
        slr,
        rated,
        0.75,
        f"derived from the size {size.designation!r} by tractorlib.tire_size rules: "
        f"deflection {rules['deflection_ratio']:g} x section height at the rated load "
        f"{rated / 1e3:.4g} kN, exponent 3/4",
    )
    return Tire(
        name=size.designation,
        construction=size.construction,
        section_width=b,
        overall_diameter=d,
        rim_diameter=size.rim_diameter,
        static_loaded_radius=slr,
        rolling_circumference=2 * math.pi * rolling,
        rated_load=rated,
        inflation_pressure=p,
        deflection_law=law,
        cornering_stiffness=cornering_stiffness,
    )
