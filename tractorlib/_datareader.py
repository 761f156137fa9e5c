"""Reading the data files' TOML: each table's keys checked against what it may hold,
unit-suffixed quantities converted to SI, and every error naming the file, the key path as
written in the file and the value as written, in the file's own unit.

A table's *spec* maps each base name to what it holds: a kind of :data:`tractorlib.units.UNITS`
(``"length"``: the key carries a unit suffix, ``wheelbase_mm``), ``("list", kind)`` for a
list of such quantities, or one of ``"text"``, ``"int"``, ``"bool"``, ``"number"``,
``"numbers"``, ``"table"`` (a key without a unit). :meth:`Reader.check` refuses any key the
spec does not know, with a "did you mean" (:mod:`difflib`). The error texts are the
ones :class:`~tractorlib.errors.DataFileError` carries; ``tests/test_datafile_corpus.py``
checks each against a corpus of malformed files.

Examples
--------
>>> rd = Reader("t.toml")
>>> rd.check({"wheelbase_mm": 2675.0, "name": "x"}, "tractor", {"wheelbase": "length", "name": "text"})
>>> round(rd.qty({"wheelbase_mm": 2675.0}, "wheelbase", "length", "tractor"), 6)
2.675
>>> rd.check({"wheelbse_mm": 2675.0}, "tractor", {"wheelbase": "length"})
Traceback (most recent call last):
...
tractorlib.errors.DataFileError: t.toml: unknown key 'tractor.wheelbse_mm' (did you mean 'wheelbase_mm'?); [tractor] may hold: wheelbase_<m|mm|cm|in>
"""

from __future__ import annotations

import difflib
import math
import re

from .errors import DataFileError, InputError
from .units import UNITS

try:  # Python 3.11+
    import tomllib
except ModuleNotFoundError:  # pragma: no cover - Python 3.10
    import tomli as tomllib

__all__ = ["Reader", "key_path", "shown_unit", "spellings", "SI_UNIT"]

#: The SI unit of each kind, as the library's messages write it.
SI_UNIT = {
    "length": "m",
    "force": "N",
    "mass": "kg",
    "pressure": "Pa",
    "inertia": "kg m^2",
    "time": "s",
    "angular_speed": "rad/s",
    "torque": "N m",
    "angle": "rad",
    "stiffness_per_rad": "N/rad",
    "acceleration": "m/s^2",
    "power": "W",
    "dimensionless": "",
}
_WORD = {
    "angular_speed": "an engine speed",
    "acceleration": "an acceleration",
    "inertia": "an inertia",
}
_PLAIN = {"text": "a string", "int": "an integer", "bool": "true or false", "number": "a number"}
_PLAIN |= {"numbers": "a non-empty list of numbers", "table": "a table"}
_BARE = re.compile(r"^[A-Za-z0-9_-]+$")
_NUMBER = r"(?<![\w.])-?\d+(?:\.\d+)?(?:e[-+]?\d+)?(?![\w.])"


def key_path(where, key=None):
    """A dotted key path as TOML writes it: ``where`` a path already written (a string)
    or a tuple of parts, which are quoted where they are not bare keys.

    >>> key_path(("18.4R42", "deflection"), "model"), key_path("axles.rear", "tire")
    ('"18.4R42".deflection.model', 'axles.rear.tire')
    """
    if isinstance(where, tuple):  # parts, quoted where needed
        where = ".".join(p if _BARE.match(p) else '"' + p.replace('"', '\\"') + '"' for p in where)
    if key is None:
        return where
    key = key if _BARE.match(key) else '"' + key + '"'
    return f"{where}.{key}" if where else key


def shown_unit(suffix):
    """A key's unit suffix as a message writes it: ``kg_m2`` -> ``kg m^2``.

    >>> shown_unit("mm_per_s2"), shown_unit("Nm"), shown_unit("kN_per_rad")
    ('mm/s^2', 'N m', 'kN/rad')
    """
    text = {"Nm": "N m", "kg_m2": "kg m^2"}.get(suffix, suffix)
    return text.replace("_per_", "/").replace("s2", "s^2")


def toml_text(raw):
    """A value as the file wrote it (TOML spelling: true, "text", [1.0, 2.0])."""
    if isinstance(raw, bool):
        return "true" if raw else "false"
    if isinstance(raw, str):
        return '"' + (raw if len(raw) <= 60 else raw[:57] + "...") + '"'
    if isinstance(raw, dict):
        return "a table"
    if isinstance(raw, list):
        return "[" + ", ".join(toml_text(x) for x in raw) + "]"
    return str(raw)


def _what(kind):
    if isinstance(kind, tuple):
        return f"a non-empty list of {kind[1].replace('_', ' ')}s"
    if kind in _PLAIN:
        return _PLAIN[kind]
    return _WORD.get(kind, "a " + kind.replace("_", " "))


def spellings(base, kind):
    """Every key a base name of a ``kind`` may be written as.

    >>> spellings("wheelbase", "length")
    ['wheelbase_m', 'wheelbase_mm', 'wheelbase_cm', 'wheelbase_in']
    """
    kind = kind[1] if isinstance(kind, tuple) else kind
    if kind in UNITS:
        return [f"{base}_{u}" if u else base for u in UNITS[kind]]
    return [base]


def _listed(base, kind):
    kind = kind[1] if isinstance(kind, tuple) else kind
    if kind in UNITS and len(UNITS[kind]) > 1:
        return f"{base}_<{'|'.join(UNITS[kind])}>"
    return spellings(base, kind)[0]


class Reader:
    """Reads one file's tables; remembers each quantity as written, for the messages."""

    def __init__(self, path):
        self.path = path
        #: (table path, base name) -> (key, value as written, unit suffix, factor, kind)
        self.read = {}

    # -- messages ------------------------------------------------------------------
    def fail(self, key, text, found=None, about=None):
        """A :class:`DataFileError` for ``key`` (a key path, or None for the whole file);
        ``about`` sets the error's ``key`` when the text names it itself."""
        where = f"key '{key}': " if key else ""
        return DataFileError(
            self.path, about or key or "(file)", text, found, message=f"{self.path}: {where}{text}"
        )

    def bad(self, key, expected, raw, unit=""):
        """``key: expected X, found <value as written> <unit>``."""
        found = f"{toml_text(raw)} {unit}".rstrip()
        return self.fail(key, f"expected {expected}, found {found}", raw)

    # -- the file --------------------------------------------------------------------
    def parse(self):
        """The file's tables: UTF-8 (a UTF-8 byte-order mark is allowed) TOML."""
        with self.path.open("rb") as fh:
            data = fh.read()
        if data[:2] in (b"\xff\xfe", b"\xfe\xff"):
            raise self.fail(
                None,
                "expected a UTF-8 text file, found UTF-16 text (it starts with a UTF-16 "
                "byte-order mark); save it as UTF-8",
            )
        try:
            text = data.decode("utf-8-sig")
        except UnicodeDecodeError as err:
            raise self.fail(
                None,
                f"expected a UTF-8 text file, found byte 0x{data[err.start]:02x} at offset "
                f"{err.start} that is not UTF-8 (a binary file, or text in another encoding)",
            ) from None
        if not text.strip():
            raise self.fail(None, "expected a TOML data file, found an empty file")
        try:
            return tomllib.loads(text)
        except tomllib.TOMLDecodeError as err:
            msg = str(err)
            m = re.search(r"\(at line (\d+), column (\d+)\)", msg)
            where = f"line {m.group(1)}, column {m.group(2)}" if m else "end of file"
            what = re.sub(r"\s*\(at (line \d+, column \d+|end of document)\)", "", msg)
            raise self.fail(
                "(file)", f"expected valid TOML, found a syntax error at {where}: {what}"
            ) from None

    # -- keys ------------------------------------------------------------------------
    def check(self, data, where, spec, aliases=None):
        """Refuse keys of ``data`` (the table at ``where``) that ``spec`` does not know.

        ``aliases`` maps other names a user may reach for (the dataclass field, say
        ``cg_height``) to the base name the file uses (``cg_above_rear_axle``), for the
        "did you mean".
        """
        known = {k: (base, kind) for base, kind in spec.items() for k in spellings(base, kind)}
        for key in data:
            if key in known:
                continue
            full = key_path(where, key)
            for base, kind in sorted(spec.items(), key=lambda bk: -len(bk[0])):
                unitful = (kind[1] if isinstance(kind, tuple) else kind) in UNITS
                if unitful and (key == base or key.startswith(base + "_")):
                    allowed = ", ".join(spellings(base, kind))
                    raise self.fail(
                        full,
                        f"expected {_what(kind)} with a unit suffix: one of {allowed} "
                        f"(the units a file may use: tractorlib/data/README.md)",
                    )
            hint = _suggest(key, spec, known, aliases or {})
            hint = f" (did you mean '{hint}'?)" if hint else ""
            table = f"[{key_path(where)}]" if where else "the file"
            listed = ", ".join(_listed(b, k) for b, k in spec.items())
            raise self.fail(
                None, f"unknown key '{full}'{hint}; {table} may hold: {listed}", about=full
            )

    def table(self, data, key, where="", required=True):
        """The sub-table ``key`` of ``data`` (None if absent and not required)."""
        full = key_path(where, key)
        if key not in data:
            if required:
                raise self.fail(full, f"missing: expected the table [{full}]")
            return None
        if not isinstance(data[key], dict):
            raise self.bad(full, f"a [{full}] table", data[key])
        return data[key]

    def qty(self, data, name, kind, where, required=True, array=False):
        """The quantity ``name`` in SI units (a list of them with ``array``), or None."""
        units = UNITS[kind]
        hits = [(k, u) for u in units for k in [f"{name}_{u}" if u else name] if k in data]
        if not hits:
            if required:
                allowed = ", ".join(spellings(name, kind))
                what = _what(("list", kind) if array else kind)
                full = f"{key_path(where)}.{_listed(name, kind)}" if where else _listed(name, kind)
                raise self.fail(full, f"missing: expected {what} as {allowed}")
            return None
        if len(hits) > 1:
            given = " and ".join(k for k, _ in hits)
            raise self.fail(
                key_path(where, hits[0][0]), f"expected one unit only, found {given} both given"
            )
        key, unit = hits[0]
        raw, factor, full = data[key], units[unit], key_path(where, key)
        self.read[(key_path(where), name)] = (key, raw, unit, factor, kind)
        shown = shown_unit(unit)
        if array:
            if not isinstance(raw, list) or not raw or not all(_is_number(x) for x in raw):
                raise self.bad(full, f"a non-empty list of numbers in {shown}", raw)
            if not all(math.isfinite(x) for x in raw):
                raise self.bad(full, "finite numbers (no nan or inf)", raw, shown)
            return [float(x) * factor for x in raw]
        if not _is_number(raw):
            raise self.bad(full, f"a number in {shown}" if shown else "a number", raw)
        if not math.isfinite(raw):
            raise self.bad(full, "a finite number (not nan or inf)", raw, shown)
        return float(raw) * factor

    def value(self, data, key, kind, where, required=True, default=None):
        """A key without a unit: ``kind`` one of text, int, bool, number, numbers."""
        full = key_path(where, key)
        if key not in data:
            if required:
                raise self.fail(full, f"missing: expected {_PLAIN[kind]}")
            return default
        raw = data[key]
        ok = {
            "text": lambda x: isinstance(x, str),
            "int": lambda x: isinstance(x, int) and not isinstance(x, bool),
            "bool": lambda x: isinstance(x, bool),
            "number": _is_number,
            "numbers": lambda x: isinstance(x, list) and x and all(_is_number(y) for y in x),
        }[kind](raw)
        if not ok:
            raise self.bad(full, _PLAIN[kind], raw)
        if kind == "number" and not math.isfinite(raw):
            raise self.bad(full, "a finite number (not nan or inf)", raw)
        if kind == "numbers" and not all(math.isfinite(y) for y in raw):
            raise self.bad(full, "finite numbers (no nan or inf)", raw)
        self.read[(key_path(where), key)] = (key, raw, "", 1.0, "dimensionless")
        return raw

    # -- errors of the dataclasses, in the file's terms -----------------------------------
    def call(self, fn, *args, names=None, derived=None, **kwargs):
        """``fn(*args, **kwargs)``; its :class:`InputError` becomes a :class:`DataFileError`.

        ``names`` maps a parameter name of ``fn`` to ``(table path, base name)`` of the
        file key it came from (the message shows that key, its value as written and the
        valid range in the key's unit); ``derived`` maps one to the table whose values it
        was derived from. Names in neither are reported against ``fn``'s table ``where``
        (keyword ``_where``).
        """
        where = kwargs.pop("_where", "")
        try:
            return fn(*args, **kwargs)
        except InputError as err:
            raise self.from_input_error(err, names or {}, derived or {}, where) from None

    def from_input_error(self, err, names, derived, where):
        base = names.get(err.name)
        rec = self.read.get(base) if base else None
        if rec is not None:
            key, raw, unit, factor, kind = rec
            renames = {  # other keys named in the text, where they share this key's unit
                n: self.read[b][0]
                for n, b in names.items()
                if b in self.read and (b == base or self.read[b][2] == unit)
            }
            valid = _convert(err.valid, SI_UNIT[kind], shown_unit(unit), factor, renames)
            full = key_path(base[0], key)
            shown = f"{toml_text(raw)} {shown_unit(unit)}".rstrip()
            return self.fail(None, f"key '{full}' = {shown} is invalid: must be {valid}", raw, full)
        table = derived.get(err.name)
        if table is not None:
            return self.fail(
                table, f"the values of [{table}] give {err}", getattr(err, "value", None)
            )
        label = f"[{where}]" if where else "the file"
        return self.fail(where or None, f"the values of {label} give {err}")


_SUFFIXES = sorted({u for units in UNITS.values() for u in units if u}, key=len, reverse=True)


def _suggest(key, spec, known, aliases):
    """The key a misspelt ``key`` most likely meant, or None (:mod:`difflib`)."""
    close = difflib.get_close_matches(key, list(known), 1, 0.6)
    if close:
        return close[0]
    stem, unit = key, ""
    for u in _SUFFIXES:  # compare without the unit suffix, against aliases too
        if key.endswith("_" + u):
            stem, unit = key[: -len(u) - 1], u
            break
    bases = difflib.get_close_matches(stem, list(spec) + list(aliases), 1, 0.6)
    if not bases:
        return None
    base = aliases.get(bases[0], bases[0])
    spelled = f"{base}_{unit}"
    return spelled if spelled in known else spellings(base, spec[base])[0]


def _is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _convert(valid, si, unit, factor, renames):
    """A valid-range text of an :class:`InputError` (SI) in a key's own unit and names.

    >>> _convert("0 <= hitch.behind <= 5 m", "m", "mm", 1e-3, {"hitch.behind": "behind_mm"})
    '0 <= behind_mm <= 5000 mm'
    >>> _convert("< wheelbase = 2.675 m (within reach)", "m", "mm", 1e-3, {})
    '< wheelbase = 2675 mm (within reach)'
    >>> _convert("0 < g <= 30 m/s^2", "m/s^2", "mm/s^2", 1e-3, {})
    '0 < g <= 30000 mm/s^2'
    """
    for name, key in sorted(renames.items(), key=lambda nk: -len(nk[0])):
        valid = re.sub(rf"(?<![\w.]){re.escape(name)}(?![\w.])", key, valid)
    if not si or (factor == 1.0 and si == unit):
        return valid

    tail = rf" {re.escape(si)}(?![\w/^])"
    m = re.fullmatch(rf"({_NUMBER}) (<=?) (\S+) (<=?) ({_NUMBER}){tail}", valid)
    if m:  # lo <= x <= hi m: the unit is that of both bounds
        lo, op1, name, op2, hi = m.groups()
        return f"{float(lo) / factor:.6g} {op1} {name} {op2} {float(hi) / factor:.6g} {unit}"
    return re.sub(
        rf"({_NUMBER}){tail}", lambda m: f"{float(m.group(1)) / factor:.6g} {unit}", valid
    )
