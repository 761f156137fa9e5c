"""The data-file reader: tractors and tyres from TOML files with units in the key names.

Data files carry their units as key suffixes (``wheelbase_mm``, ``rated_load_kN``; the
suffixes are :data:`tractorlib.units.UNITS`). :func:`load_tractor` converts them to SI,
derives the CG and inertias from the weighing and pendulum measurements of problems
14.1--14.3 (eqs 14.57--14.62) when those are given, and builds the frozen dataclasses of
:mod:`tractorlib.tractor`. A malformed file raises
:class:`~tractorlib.errors.DataFileError` naming the file, the key and what was expected; a
missing file (or a directory, or ``None``) raises it naming the path searched.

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

import math
import os
from importlib.resources import files
from pathlib import Path

from . import measurement
from .errors import DataFileError, InputError
from .traction import PowerLawDeflection
from .tractor import Axle, Drivetrain, EngineCurve, Hitch, Tire, Tractor
from .units import GRAVITY, UNITS

try:  # Python 3.11+
    import tomllib
except ModuleNotFoundError:  # pragma: no cover - Python 3.10
    import tomli as tomllib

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


class _Reader:
    """Reads unit-suffixed keys from a TOML table, with errors naming file and key."""

    def __init__(self, path):
        self.path = path

    def table(self, data, key, where="", required=True):
        full = f"{where}.{key}" if where else key
        if key not in data:
            if required:
                raise DataFileError(self.path, full, "a table")
            return None
        if not isinstance(data[key], dict):
            raise DataFileError(self.path, full, "a table", data[key])
        return data[key]

    def qty(self, data, name, kind, where, required=True, array=False, positive=False):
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
        if positive and raw <= 0:
            raise DataFileError(self.path, full(key), f"a {kind.replace('_', ' ')} > 0", raw)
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


def _source(path, what="tractor data file", hint=""):
    """The file to read: a :class:`~pathlib.Path` for a path-like, a Traversable as it is.

    Raises :class:`DataFileError` naming the path searched if it is not an existing file.
    """
    if isinstance(path, (str, os.PathLike)):
        path = Path(path)
    elif path is not None and not (hasattr(path, "is_file") and hasattr(path, "open")):
        raise DataFileError(
            path,
            None,
            "a path",
            message=f"{what}: expected a path to a TOML file, found {path!r}",
        )
    if path is None or not path.is_file():
        raise DataFileError.not_found(path, what, hint)
    return path


def _parse_toml(path):
    try:
        with path.open("rb") as fh:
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
        naming the file, the key and what was expected; or, if there is no such file, the
        path searched.

    Examples
    --------
    >>> tires = load_tires()
    >>> sorted(tires)
    ['14.9R30', '18.4R42']
    >>> round(tires['18.4R42'].rolling_radius * 1e3, 1)
    891.4
    """
    if deflection not in (None, "handbook"):
        raise InputError("deflection", repr(deflection), "None or 'handbook'")
    hint = "pass a tyre file as load_tires(path) or load_tractor(..., tires=path)"
    return _read_tires(_source(path, "tyre data file", hint), deflection)


def _read_tires(path, deflection):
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
    tilt = measurement.raised_tilt_angle(wheelbase, slr_f, slr_r, n)
    found = (weight, l, rf_raised, tilt, h, ro, iyyt)
    each = (wheel_weight, wheel_inertia, rear.tires)
    props = measurement.measured_mass_properties(*found, each, weight_g)
    return props, props.pop("derivation")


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
        Gravity is the file's ``tractor.gravity_*`` (> 0), else
        :data:`tractorlib.units.GRAVITY` (9.806 m/s^2).

    Raises
    ------
    DataFileError
        naming the file, the key and what was expected; for a file that is not there (or a
        directory, or ``None``), the path searched.

    Examples
    --------
    >>> t = load_tractor(hitch="raised")
    >>> round(t.hitch.below * 1e3)
    37
    """
    if deflection not in (None, "handbook"):
        raise InputError("deflection", repr(deflection), "None or 'handbook'")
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
    rd = _Reader(path)
    data = _parse_toml(path)
    top = rd.table(data, "tractor")
    tire_table = _read_tires(tire_path, deflection)
    g = rd.qty(top, "gravity", "acceleration", "tractor", required=False, positive=True)
    g = GRAVITY if g is None else g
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
    lowest = rd.qty(et, "lowest_speed", "angular_speed", "engine", required=False)
    engine = rd.wrap(
        "engine", EngineCurve, tuple(speeds), tuple(torques), 0.0 if lowest is None else lowest
    )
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
