"""The data-file reader: tractors and tyres from TOML files with units in the key names.

Data files carry their units as key suffixes (``wheelbase_mm``, ``rated_load_kN``; the
suffixes are :data:`tractorlib.units.UNITS`). :func:`load_tractor` converts them to SI,
derives the CG and inertias from the weighing and pendulum measurements of problems
14.1--14.3 (eqs 14.57--14.62) when those are given, and builds the frozen dataclasses of
:mod:`tractorlib.tractor`. A malformed file raises
:class:`~tractorlib.errors.DataFileError` naming the file, the key path as the file writes
it and the value as written, in the file's own unit, with what is valid: an unknown key
(with a "did you mean"), a key of the wrong unit, both a ``[mass_properties]`` and a
``[measurements]`` table, a file that is not UTF-8 or not TOML (with the line), and
implausible combinations (a tyre pressed flat at its rated or static load, treads that do
not fit ``front_type``, a rated power the engine curve cannot give, a lowest engine speed
above the rated speed). A missing file (or a directory, or ``None``) raises it naming the
path searched. The reading itself is :mod:`tractorlib._datareader`; the corpus of
malformed files in ``tests/data_corpus/`` pins every message.

The homework tractor and its tyres ship inside the package, in ``tractorlib/data/``, and are
read through :mod:`importlib.resources`, so they are found wherever tractorlib is installed.
Files of your own are passed by path. :data:`DATA_DIR` is the shipped folder (an
``importlib.resources`` Traversable: a :class:`pathlib.Path` for an ordinary install),
:data:`HOMEWORK_TRACTOR` and :data:`TIRES` the two files in it.

Examples
--------
>>> from tractorlib.datafile import HOMEWORK_TRACTOR, load_tractor
>>> HOMEWORK_TRACTOR.name
'homework_tractor.toml'
>>> t = load_tractor()
>>> round(t.gravity, 6), round(t.mass, 1)    # m/s^2 from the file; kg, problem 14.1
(9.806, 10188.0)
"""

from __future__ import annotations

import difflib
import os
from importlib.resources import files
from pathlib import Path

from . import _validate as v
from . import measurement
from ._datareader import Reader, key_path, shown_unit, spellings
from .errors import DataFileError, InputError
from .traction import PowerLawDeflection
from .tractor import GRAVITY_RANGE, Axle, Drivetrain, EngineCurve, Hitch, Tire, Tractor
from .units import GRAVITY

__all__ = ["load_tractor", "load_tires", "DATA_DIR", "HOMEWORK_TRACTOR", "TIRES"]

#: Folder of the data files shipped inside the package (``tractorlib/data``), a Traversable.
#:
#: :meta hide-value:
DATA_DIR = files("tractorlib") / "data"
#: The homework tractor of problems 14.1-14.11.
#:
#: :meta hide-value:
HOMEWORK_TRACTOR = DATA_DIR / "homework_tractor.toml"
#: The homework tractor's tyres (14.9R30 front, 18.4R42 rear).
#:
#: :meta hide-value:
TIRES = DATA_DIR / "tires.toml"


#: What each table of a tractor file may hold (see :mod:`tractorlib._datareader`).
TRACTOR_TABLES = {
    "tractor": "table",
    "axles": "table",
    "mass_properties": "table",
    "measurements": "table",
    "hitch": "table",
    "engine": "table",
    "drivetrain": "table",
}
_TRACTOR = {
    "name": "text",
    "description": "text",
    "source": "text",
    "gravity": "acceleration",
    "wheelbase": "length",
    "front_tread": "length",
    "rear_tread": "length",
    "front_type": "text",
}
_AXLE = {"tire": "text", "tires": "int", "driven": "bool"}
_MASS = {
    "mass": "mass",
    "cg_ahead_of_rear_axle": "length",
    "cg_above_rear_axle": "length",
    "pitch_inertia": "inertia",
    "rear_wheels_mass": "mass",
    "rear_wheels_inertia": "inertia",
    "yaw_inertia": "inertia",
}
#: The Tractor fields a [mass_properties] key gives (for the "did you mean").
_MASS_ALIASES = {
    "cg_height": "cg_above_rear_axle",
    "cg_ahead": "cg_ahead_of_rear_axle",
    "rear_wheel_mass": "rear_wheels_mass",
    "rear_wheel_inertia": "rear_wheels_inertia",
    "inertia": "pitch_inertia",
}
_MEASUREMENTS = {
    "level_weighing": {"front_axle_load": "force", "rear_axle_load": "force"},
    "raised_weighing": {"front_wheel_centre_height": "length", "rear_axle_load": "force"},
    "pendulum": {"pivot_above_rear_axle": "length", "period": "time"},
    "rear_wheel": {"weight": "force", "inertia": "inertia"},
}
_HITCH = {"behind_rear_axle": "length", "below_rear_axle": "length"}
_ENGINE = {
    "speed": ("list", "angular_speed"),
    "torque": ("list", "torque"),
    "rated_power": "power",
    "rated_speed": "angular_speed",
    "lowest_speed": "angular_speed",
}
_DRIVETRAIN = {"efficiency": "number", "gear_ratios": "numbers", "front_to_rear_ratio": "number"}
_TIRE = {
    "construction": "text",
    "description": "text",
    "section_width": "length",
    "overall_diameter": "length",
    "rim_diameter": "length",
    "static_loaded_radius": "length",
    "rolling_circumference": "length",
    "rated_load": "force",
    "inflation_pressure": "pressure",
    "cornering_stiffness": "stiffness_per_rad",
    "deflection": "table",
}
_DEFLECTION = {
    "model": "text",
    "reference_deflection": "length",
    "reference_load": "force",
    "exponent": "number",
    "provenance": "text",
}
_TIRE_SIZES = (
    "section_width",
    "overall_diameter",
    "rim_diameter",
    "static_loaded_radius",
    "rolling_circumference",
)


def _source(path, what="tractor data file", hint=""):
    """The file to read: a :class:`~pathlib.Path` for a path-like, a Traversable as it is.

    Raises :class:`DataFileError` naming the path searched if it is not an existing file.
    """
    if isinstance(path, str) and not path.strip():
        tail = f"; {hint}" if hint else ""
        msg = f"{what}: expected a path to a TOML file, found {path!r} (an empty path){tail}"
        raise DataFileError(repr(path), None, "a path", message=msg)
    if isinstance(path, (str, os.PathLike)):
        path = Path(path)
    elif path is not None and not (hasattr(path, "is_file") and hasattr(path, "open")):
        tail = f"; {hint}" if hint else ""
        raise DataFileError(
            repr(path),
            None,
            "a path",
            message=f"{what}: expected a path to a TOML file, found {v._describe(path)!r}{tail}",
        )
    if path is None or not path.is_file():
        raise DataFileError.not_found(path, what, hint)
    return path


def _stray_keys(rd, data):
    """A key above the first table header belongs to no table: say which one it fits."""
    homes = {"tractor": _TRACTOR, "mass_properties": _MASS, "engine": _ENGINE}
    homes |= {"drivetrain": _DRIVETRAIN}
    for key, value in data.items():
        if isinstance(value, dict):
            continue
        for table, spec in homes.items():
            if any(key in spellings(b, k) for b, k in spec.items()):
                raise rd.fail(
                    key,
                    f"outside every table (a key above the first [table] line belongs to "
                    f"none): it belongs in [{table}], below its header",
                )


def _deflection_option(deflection):
    if deflection is not None and not (type(deflection) is str and deflection == "handbook"):
        raise InputError("deflection", v._describe(deflection), "None or 'handbook'")


def _deflection_law(rd, d, name):
    where = (name, "deflection")
    w = key_path(where)
    table = rd.table(d, "deflection", key_path((name,)), required=False)
    sizes = [rd.qty(d, k, "length", (name,)) for k in ("overall_diameter", "static_loaded_radius")]
    rated = rd.qty(d, "rated_load", "force", (name,))
    names = {k: (key_path((name,)), k) for k in ("overall_diameter", "static_loaded_radius")}
    names |= {"rated_load": (key_path((name,)), "rated_load"), "exponent": (w, "exponent")}
    if table is None:
        return rd.call(PowerLawDeflection.from_handbook, *sizes, rated, names=names, _where=w)
    rd.check(table, where, _DEFLECTION)
    model = rd.value(table, "model", "text", where)
    if model == "power_law":
        names |= {k: (w, k) for k in ("reference_deflection", "reference_load")}
        return rd.call(
            PowerLawDeflection,
            rd.qty(table, "reference_deflection", "length", where),
            rd.qty(table, "reference_load", "force", where),
            float(rd.value(table, "exponent", "number", where)),
            rd.value(table, "provenance", "text", where, required=False, default=""),
            names=names,
            _where=w,
        )
    if model == "handbook":
        for key in table:
            if key.startswith(("reference_deflection", "reference_load")):
                raise rd.fail(
                    key_path(where, key),
                    'not used by model = "handbook" (its law comes from overall_diameter, '
                    "static_loaded_radius and rated_load): remove it, or use model = "
                    '"power_law"',
                )
        exponent = float(rd.value(table, "exponent", "number", where, required=False, default=0.75))
        return rd.call(
            PowerLawDeflection.from_handbook, *sizes, rated, exponent, names=names, _where=w
        )
    raise rd.bad(key_path(where, "model"), '"power_law" or "handbook"', model)


def load_tires(path=TIRES, deflection=None):
    """Read a tyre file: a dict of size designation -> :class:`~tractorlib.tractor.Tire`.

    Parameters
    ----------
    path : path-like or Traversable, default the homework tyres (``tractorlib/data``)
        A TOML file of ``["<size>"]`` tables, keys with unit suffixes (``data/README.md``).
    deflection : {None, "handbook"}
        ``"handbook"`` replaces every tyre's stored law with the handbook rated-point law.

    Returns
    -------
    dict of str to Tire
        In file order.

    Raises
    ------
    DataFileError
        naming the file, the key path as written and the value as written (in its unit)
        with what was expected; an unknown key with a "did you mean"; a file that is not
        there (or a directory, or ``None``) with the path searched and how to pass one.

    Examples
    --------
    >>> tires = load_tires()
    >>> sorted(tires)
    ['14.9R30', '18.4R42']
    >>> round(tires['18.4R42'].rolling_radius * 1e3, 1)
    891.4
    """
    _deflection_option(deflection)
    hint = "pass a tyre file as load_tires(path) or load_tractor(..., tires=path)"
    return _read_tires(Reader(_source(path, "tyre data file", hint)), deflection)


def _read_tires(rd, deflection):
    data = rd.parse()
    out = {}
    for name, d in data.items():
        if not isinstance(d, dict):
            raise rd.bad(
                key_path((name,)),
                f'a ["{name}"] table describing one tyre (a tyre file holds only tyre tables)',
                d,
            )
        rd.check(d, (name,), _TIRE)
        size = {k: rd.qty(d, k, "length", (name,)) for k in _TIRE_SIZES}
        size["rated_load"] = rd.qty(d, "rated_load", "force", (name,))
        size["inflation_pressure"] = rd.qty(d, "inflation_pressure", "pressure", (name,))
        law = _deflection_law(rd, d, name)
        construction = rd.value(d, "construction", "text", (name,))
        stiffness = rd.qty(d, "cornering_stiffness", "stiffness_per_rad", (name,), required=False)
        names = {k: (key_path((name,)), k) for k in _TIRE}
        w = key_path((name,))
        try:
            tire = Tire(
                name, construction, deflection_law=law, cornering_stiffness=stiffness, **size
            )
        except InputError as err:
            if err.name != "deflection_law":
                raise rd.from_input_error(err, names, {}, w) from None
            least = 0.01 if "at least" in err.valid else 0.0
            raise _too_deep(
                rd, name, law, size, size["rated_load"], "the rated load", least=least
            ) from None
        if deflection == "handbook":
            tire = rd.call(tire.with_handbook_deflection, names=names, _where=w)
        out[name] = tire
    if not out:
        raise rd.fail(None, 'expected one ["<size>"] table per tyre, found no tables')
    return out


def _too_deep(rd, name, law, size, load, what, extra="", least=0.0):
    """The error for a law that presses the tyre flat at ``load`` (N per tyre), or with
    ``least`` deflects it by less than that share of its section height."""
    h = (size["overall_diameter"] - size["rim_diameter"]) / 2
    table = key_path((name, "deflection"))
    rec = rd.read.get((table, "reference_deflection"))
    unit, factor = (rec[2], rec[3]) if rec else ("mm", 1e-3)
    if rec is None:  # the handbook law, from the tyre's own sizes
        table = key_path((name,))
    lrec = rd.read.get((key_path((name,)), "rated_load"))
    lunit, lfactor = (lrec[2], lrec[3]) if lrec else ("kN", 1e3)
    d = float(law.deflection(load))
    gives = (
        f"the deflection law gives {d / factor:.4g} {shown_unit(unit)} at {what} "
        f"({load / lfactor:.4g} {shown_unit(lunit)} per tyre{extra}), expected "
    )
    height = f"the section height (overall_diameter - rim_diameter)/2 = {h / factor:.4g}"
    if least:
        return rd.fail(
            table,
            f"{gives}at least {least:.0%} of {height} {shown_unit(unit)}: a tyre that hardly "
            "deflects under its rated load is a unit or typing mistake",
        )
    return rd.fail(
        table,
        f"{gives}less than {height} {shown_unit(unit)}: the tyre would be pressed flat onto "
        "its rim",
    )


def _mass_properties(rd, data, g, wheelbase, front, rear):
    """Mass properties: given directly, or derived from the measurements of 14.1-14.3."""
    given = rd.table(data, "mass_properties", required=False)
    meas = rd.table(data, "measurements", required=False)
    if given is not None and meas is not None:
        raise rd.fail(
            None,
            "expected either a [mass_properties] table or a [measurements] table, found both: "
            "keep the one the tractor's CG and inertias should come from",
            about="mass_properties",
        )
    if given is not None:
        where = "mass_properties"
        rd.check(given, where, _MASS, _MASS_ALIASES)
        q = lambda k, kind, req=True: rd.qty(given, k, kind, where, required=req)  # noqa: E731
        names = {
            "mass": (where, "mass"),
            "cg_ahead": (where, "cg_ahead_of_rear_axle"),
            "cg_height": (where, "cg_above_rear_axle"),
            "pitch_inertia": (where, "pitch_inertia"),
            "rear_wheel_mass": (where, "rear_wheels_mass"),
            "rear_wheel_inertia": (where, "rear_wheels_inertia"),
            "yaw_inertia": (where, "yaw_inertia"),
        }
        props = dict(
            mass=q("mass", "mass"),
            cg_ahead=q("cg_ahead_of_rear_axle", "length"),
            cg_height=q("cg_above_rear_axle", "length"),
            pitch_inertia=q("pitch_inertia", "inertia"),
            rear_wheel_mass=q("rear_wheels_mass", "mass", False) or 0.0,
            rear_wheel_inertia=q("rear_wheels_inertia", "inertia", False) or 0.0,
            yaw_inertia=q("yaw_inertia", "inertia", False),
        )
        return props, (), names, {}
    if meas is None:
        raise rd.fail(
            None,
            "missing: expected a [mass_properties] table (the CG and inertias) or a "
            "[measurements] table (the weighings and pendulum test they are derived from)",
            about="mass_properties",
        )
    rd.check(meas, "measurements", dict.fromkeys(_MEASUREMENTS, "table"))
    tabs = {}
    for name, spec in _MEASUREMENTS.items():
        tabs[name] = rd.table(meas, name, "measurements")
        rd.check(tabs[name], ("measurements", name), spec)
    w1, w2, w3, w4 = (f"measurements.{n}" for n in _MEASUREMENTS)
    names = {
        "front_axle_load": (w1, "front_axle_load"),
        "rear_axle_load": (w1, "rear_axle_load"),
        "wheelbase": ("tractor", "wheelbase"),
        "raised_height": (w2, "front_wheel_centre_height"),
        "period": (w3, "period"),
    }
    derived = {
        "front_axle_load + rear_axle_load": w1,
        "cg_ahead": w1,
        "mass": w1,
        "weight": w1,
        "raised_front_load": w2,
        "cg_height": w2,
        "pivot_to_cg": w3,
        "pitch_inertia": w3,
        "rear_wheel_mass": w4,
        "rear_wheel_inertia": w4,
    }
    call = lambda fn, *a: rd.call(fn, *a, names=names, derived=derived)  # noqa: E731
    rf = rd.qty(tabs["level_weighing"], "front_axle_load", "force", w1)
    rr = rd.qty(tabs["level_weighing"], "rear_axle_load", "force", w1)
    weight = rf + rr
    l = call(measurement.cg_from_level_weighing, rf, rr, wheelbase)
    n = rd.qty(tabs["raised_weighing"], "front_wheel_centre_height", "length", w2)
    rr_raised = rd.qty(tabs["raised_weighing"], "rear_axle_load", "force", w2)
    rf_raised = weight - rr_raised
    slr_f, slr_r = front.tire.static_loaded_radius, rear.tire.static_loaded_radius
    names["raised_front_load"] = (w2, "rear_axle_load")
    if not 0 <= rf_raised <= weight:
        key, raw, unit, factor, _ = rd.read[(w2, "rear_axle_load")]
        raise rd.bad(
            key_path(w2, key),
            f"0 to {weight / factor:.6g} {shown_unit(unit)} (the tractor's weight, the sum of "
            f"the {w1} axle loads)",
            raw,
            shown_unit(unit),
        )
    del names["raised_front_load"]
    h = call(
        measurement.cg_height_from_raised_weighing, l, weight, rf_raised, wheelbase, slr_f, slr_r, n
    )
    mass = weight / g
    pivot = rd.qty(tabs["pendulum"], "pivot_above_rear_axle", "length", w3)
    period = rd.qty(tabs["pendulum"], "period", "time", w3)
    ro = pivot - h
    if ro <= 0:
        key, raw, unit, factor, _ = rd.read[(w3, "pivot_above_rear_axle")]
        raise rd.bad(
            key_path(w3, key),
            f"a pivot above the CG (> {h / factor:.6g} {shown_unit(unit)}, the CG height "
            f"the [{w2}] gives)",
            raw,
            shown_unit(unit),
        )
    iyyt = call(measurement.pendulum_inertia, period, mass, ro, g)
    wheel_weight = rd.qty(tabs["rear_wheel"], "weight", "force", w4)
    wheel_inertia = rd.qty(tabs["rear_wheel"], "inertia", "inertia", w4)
    tilt = call(measurement.raised_tilt_angle, wheelbase, slr_f, slr_r, n)
    found = (weight, l, rf_raised, tilt, h, ro, iyyt)
    each = (wheel_weight, wheel_inertia, rear.tires)
    props = call(measurement.measured_mass_properties, *found, each, g)
    return props, props.pop("derivation"), names, derived


def load_tractor(path=HOMEWORK_TRACTOR, tires=None, deflection=None, hitch="standard"):
    """Load a tractor from a TOML data file (the format: ``tractorlib/data/README.md``).

    Parameters
    ----------
    path : path-like or Traversable, default the homework tractor (``tractorlib/data``)
        The tractor file; a relative path is relative to the working folder.
    tires : path-like or Traversable, optional
        The tyre file; default ``tires.toml`` in the tractor file's folder.
    deflection : {None, "handbook"}
        ``"handbook"`` replaces the tyres' stored deflection laws by the handbook law.
    hitch : str
        Which named hitch (``[hitch.<name>]``) is in use.

    Returns
    -------
    Tractor
        Gravity is the file's ``tractor.gravity_*`` (0 < g <= 30 m/s^2), else
        :data:`tractorlib.units.GRAVITY` (9.806 m/s^2).

    Raises
    ------
    DataFileError
        naming the file, the key path as written and the value as written (in its unit)
        with what was expected: also for an unknown key (with a "did you mean"), both a
        ``[mass_properties]`` and a ``[measurements]`` table, a file that is not UTF-8 or
        not TOML (with the line), and implausible combinations (a tyre pressed flat at its
        static load, treads that do not fit ``front_type``, a rated power the engine curve
        cannot give, a lowest speed above the rated speed). For a file that is not there
        (or a directory, or ``None``): the path searched, and for a tyre file how to pass
        one.
    InputError
        for ``deflection`` or ``hitch`` arguments that are not valid.

    Examples
    --------
    >>> t = load_tractor(hitch="raised")
    >>> round(t.hitch.below * 1e3)
    37
    """
    _deflection_option(deflection)
    if not isinstance(hitch, str):
        raise InputError(
            "hitch", v._describe(hitch), "the name of a [hitch.<name>] table (a string)"
        )
    path = _source(path)
    if tires is None:
        hint = (
            "the tyre file defaults to tires.toml beside the tractor file; "
            "pass another with load_tractor(path, tires='my_tires.toml')"
        )
        tire_path = _source(path.parent / "tires.toml", "tyre data file", hint)
    else:
        hint = "the tyre file passed with tires= must be an existing TOML file"
        tire_path = _source(tires, "tyre data file", hint)
    rd = Reader(path)
    data = rd.parse()
    _stray_keys(rd, data)
    rd.check(data, "", TRACTOR_TABLES)
    top = rd.table(data, "tractor")
    rd.check(top, "tractor", _TRACTOR)
    trd = Reader(tire_path)
    tire_table = _read_tires(trd, deflection)
    g = rd.qty(top, "gravity", "acceleration", "tractor", required=False)
    names = {k: ("tractor", k) for k in _TRACTOR}
    if g is None:
        g = GRAVITY
    else:
        rd.call(v.positive, "gravity", g, "m/s^2", names=names)
        rd.call(v.in_range, "gravity", g, *GRAVITY_RANGE, "m/s^2", lo_open=True, names=names)
    wheelbase = rd.qty(top, "wheelbase", "length", "tractor")
    rd.call(v.positive, "wheelbase", wheelbase, "m", names=names)

    axles = {}
    ax = rd.table(data, "axles")
    rd.check(ax, "axles", {"front": "table", "rear": "table"})
    for side in ("front", "rear"):
        where = f"axles.{side}"
        a = rd.table(ax, side, "axles")
        rd.check(a, ("axles", side), _AXLE)
        tname = rd.value(a, "tire", "text", where)
        if tname not in tire_table:
            close = difflib.get_close_matches(tname, list(tire_table), 1, 0.6)
            hint = f' (did you mean "{close[0]}"?)' if close else ""
            raise rd.bad(
                f"{where}.tire",
                f"a tyre named in {tire_path} (one of "
                + ", ".join(f'"{n}"' for n in tire_table)
                + f"){hint}",
                tname,
            )
        count = rd.value(a, "tires", "int", where)
        driven = rd.value(a, "driven", "bool", where, required=False, default=side == "rear")
        anames = {"tires": (where, "tires"), "driven": (where, "driven")}
        axles[side] = rd.call(Axle, tire_table[tname], count, driven, names=anames, _where=where)

    props, derivation, mnames, derived = _mass_properties(
        rd, data, g, wheelbase, axles["front"], axles["rear"]
    )

    hitches = []
    htab = rd.table(data, "hitch")
    for hname, hd in htab.items():
        where = key_path(("hitch", hname))
        if not isinstance(hd, dict):
            raise rd.bad(where, "a table with behind_rear_axle_* and below_rear_axle_*", hd)
        rd.check(hd, ("hitch", hname), _HITCH)
        hn = {
            "hitch.behind": (where, "behind_rear_axle"),
            "hitch.below": (where, "below_rear_axle"),
        }
        q = [rd.qty(hd, k, "length", ("hitch", hname)) for k in _HITCH]
        hitches.append((hname, rd.call(Hitch, *q, names=hn, _where=where)))
    named = dict(hitches)
    if hitch not in named:
        if not named:
            raise rd.fail("hitch", "expected at least one [hitch.<name>] table, found none")
        if hitch == "standard":
            raise rd.fail(
                "hitch.standard",
                "missing: expected a [hitch.standard] table (load_tractor uses it unless "
                "told otherwise), or pass hitch= one of " + ", ".join(map(repr, named)),
            )
        raise InputError(
            "hitch", hitch, f"one of {', '.join(map(repr, named))} (the [hitch.*] tables of {path})"
        )
    hnames = {
        "hitch.behind": (key_path(("hitch", hitch)), "behind_rear_axle"),
        "hitch.below": (key_path(("hitch", hitch)), "below_rear_axle"),
    }

    et = rd.table(data, "engine")
    rd.check(et, "engine", _ENGINE)
    speeds = rd.qty(et, "speed", "angular_speed", "engine", array=True)
    torques = rd.qty(et, "torque", "torque", "engine", array=True)
    if len(speeds) != len(torques):
        key = rd.read[("engine", "torque")][0]
        raise rd.bad(f"engine.{key}", f"{len(speeds)} values, one per speed", et[key], "N m")
    lowest = rd.qty(et, "lowest_speed", "angular_speed", "engine", required=False)
    rated = rd.qty(et, "rated_speed", "angular_speed", "engine", required=False)
    enames = {
        "engine speeds": ("engine", "speed"),
        "engine torques": ("engine", "torque"),
        "lowest_speed": ("engine", "lowest_speed"),
        "rated_speed": ("engine", "rated_speed"),
        "rated_power": ("engine", "rated_power"),
    }
    engine = rd.call(
        EngineCurve,
        tuple(speeds),
        tuple(torques),
        0.0 if lowest is None else lowest,
        rated,
        names=enames,
        _where="engine",
    )
    dtt = rd.table(data, "drivetrain")
    rd.check(dtt, "drivetrain", _DRIVETRAIN)
    ratios = rd.value(dtt, "gear_ratios", "numbers", "drivetrain")
    ftr = rd.value(dtt, "front_to_rear_ratio", "number", "drivetrain", required=False)
    dnames = enames | {k: ("drivetrain", k) for k in _DRIVETRAIN}
    drivetrain = rd.call(
        Drivetrain,
        engine,
        tuple(float(x) for x in ratios),
        float(rd.value(dtt, "efficiency", "number", "drivetrain")),
        None if ftr is None else float(ftr),
        rd.qty(et, "rated_power", "power", "engine", required=False),
        names=dnames,
        _where="drivetrain",
    )
    front_type = rd.value(top, "front_type", "text", "tractor", required=False)
    kwargs = dict(
        name=rd.value(top, "name", "text", "tractor"),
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
        front_type=front_type,
        **props,
    )
    try:
        return Tractor(**kwargs)
    except InputError as err:
        if err.name in ("front", "rear"):
            axle = axles[err.name]
            share = kwargs["cg_ahead"] / wheelbase  # static loads, eqs 14.32-14.33
            share = share if err.name == "front" else 1.0 - share
            tire, load = axle.tire, kwargs["mass"] * g * share / axle.tires
            size = {k: getattr(tire, k) for k in _TIRE_SIZES}
            extra = f" on the {err.name} axle of {path}"
            raise _too_deep(
                trd, tire.name, tire.deflection_law, size, load, "the static load", extra
            ) from None
        raise rd.from_input_error(err, names | mnames | hnames, derived, "tractor") from None
