"""Hostile-input harness: every public callable, every parameter, one hostile value at a time.

For each :class:`~hostile_catalog.Entry` of ``tests/hostile_catalog.py`` the harness first
calls the baseline (valid arguments; a baseline that fails is reported as ``BASELINE``),
then substitutes, one parameter at a time with the others at baseline, the hostile values
of the parameter's kind (:func:`hostile_values`): NaN, +-inf, negative, zero, huge (1e30,
1e300), tiny (1e-300), wrong types (None, ``"abc"``, ``"1.5"``, bytes, ``{}``, ``1+2j``,
booleans, another library object), lists, empty, 0-d and 2-D arrays, arrays mixing good and
bad entries; for integers 2.5, 3.0, ``"7"``, True; for flags ``"no"``, 0, None; and, for
every pair of vectorised parameters, mismatched shapes (3,) and (2,).

Each call is classified (precedence: hang, leak, wrong, unclear):

``hang``      over :data:`TIMEOUT` s (SIGALRM interrupts it); after :data:`MAX_HANGS`
              hangs of one callable its remaining values are not tried (and count as
              hangs), so a run stays bounded;
``leak``      an exception other than ``InputError``, ``DataFileError``,
              ``PhysicalLimitError`` (and subclasses), or any ``RuntimeWarning`` emitted;
``wrong``     returned normally although the value is of a type (or choice) the policy
              refuses; or a NaN (alone or in an array) accepted without a failed status;
              or a non-finite number anywhere in the result where its status is ``"ok"``
              or it has none (elementwise for status arrays, an app's sweep arrays by its
              ``status_sweep``), other than those the valid baseline returns itself
              (reported once as ``note``);
``unclear``   a library error whose message does not name the parameter as the caller
              spelled it (data-file loaders: the parameter or the path), or a
              ``PhysicalLimitError`` for a value of a refused type;
``clean``     a library error naming the parameter (or a returned result whose status
              is ``"error"`` and whose message names it: the apps' ``AppError``);
``accepted``  a valid-typed value accepted (a finite result, a status, or a
              ``PhysicalLimitError``).

The baseline itself must not raise; a baseline whose status is not ``"ok"`` or that
returns non-finite numbers with status ``"ok"`` gets a ``note``. Figures are closed after
every call (Agg backend) and the address space is capped at the current size + 4 GB during
a run, so a huge allocation fails fast as a ``MemoryError`` (a leak) instead of swapping.

Entries marked ``sample=n`` in the catalog (the slow ones: simulations, apps, figures) try
``n`` values per parameter, chosen deterministically (``zlib.crc32`` of the callable and
parameter names seeds the choice; NaN, None, ``"1.5"``, 1e300 and a list always come first).
``--full`` tries every value everywhere.

Usage::

    python tests/hostile_harness.py [--module NAME ...] [--callable NAME] [--report]
                                    [--json FILE] [--full] [--kinds] [--verbose]

``--report`` prints every failing call (and the notes) as one line,
``module.callable(param=<value>) -> CLASS: exception type: message``; ``--kinds`` lists the
kind each parameter is taken to be and runs nothing. A run over all modules writes
``/tmp/hostile/report.txt``; every run writes ``/tmp/hostile/<module>.txt`` for the modules
it ran (unless ``--callable`` narrows it); ``HOSTILE_REPORT_DIR`` moves them. The exit
status is 1 when any call failed.
"""

from __future__ import annotations

import argparse
import dataclasses
import gc
import inspect
import json
import math
import os
import random
import re
import signal
import sys
import tempfile
import time
import warnings
import zlib
from dataclasses import dataclass, field
from pathlib import Path

import hostile_catalog as cat  # tests/ is on sys.path: the script's folder, or pytest's
import matplotlib
import matplotlib.pyplot as plt
import numpy as np

#: seconds before a call counts as a hang
TIMEOUT = 10.0
#: after this many hangs of one callable its remaining values count as hangs, untried
MAX_HANGS = 3
#: where the reports go
REPORT_DIR = Path(os.environ.get("HOSTILE_REPORT_DIR", "/tmp/hostile"))
CLASSES = ("hang", "leak", "wrong", "unclear", "clean", "accepted")
FAILING = ("hang", "leak", "wrong", "unclear")


class _Hang(BaseException):
    """Raised by the alarm handler (a BaseException so ``except Exception`` cannot eat it)."""


def _alarm(signum, frame):
    raise _Hang()


# ------------------------------------------------------------------ hostile values
@dataclass
class Hostile:
    label: str  #: how the value is shown in the report
    value: object
    refused: bool  #: the policy refuses this value: returning normally is "wrong"
    numeric: bool = False  #: a valid-typed number or array (PhysicalLimitError is fine)


class _Opaque:
    """An object of no library type."""

    def __repr__(self):
        return "<object>"


def _base_number(base, default=1.0):
    try:
        a = np.asarray(base, dtype=float)
        if a.size and np.all(np.isfinite(a)):
            return float(a.flat[0])
    except (TypeError, ValueError):
        pass
    return default


@dataclass
class _Files:
    """Malformed files for path parameters (made once per run)."""

    root: Path = field(default_factory=lambda: Path(tempfile.mkdtemp(prefix="hostile_")))

    def __post_init__(self):
        (self.root / "binary.toml").write_bytes(bytes(range(256)) * 4)
        (self.root / "utf16.toml").write_text('[tractor]\nname = "x"\n', encoding="utf-16")
        (self.root / "empty.toml").write_text("")
        (self.root / "broken.toml").write_text("[tractor\nname = \n")
        (self.root / "adir").mkdir(exist_ok=True)


_FILES: _Files | None = None


def _files():
    global _FILES
    if _FILES is None:
        _FILES = _Files()
    return _FILES


def _foreign(accepted: str):
    """Library objects of the wrong type for a parameter accepting ``accepted`` class names."""
    names = set(accepted.split("|"))
    pool = [
        ("RideModel", cat.RM),
        ("Tractor", cat.T),
        ("Tire", lambda: cat.T().rear.tire),
        ("FrontLoader", cat.LOADER),
        ("BicycleModel", cat.BM),
    ]
    out = []
    for n, make in pool:
        if n not in names:
            out.append(Hostile(f"<a {n}>", make(), True))
        if len(out) == 2:
            break
    return out


def hostile_values(kind: str, base) -> list[Hostile]:
    """The hostile values for a parameter of ``kind`` whose baseline value is ``base``."""
    opt = kind.endswith("?")
    k = kind.rstrip("?")
    H = Hostile
    none = [] if opt else [H("None", None, True)]
    types = [
        H("'abc'", "abc", True),
        H("'1.5'", "1.5", True),
        H("b'1'", b"1", True),
        H("{}", {}, True),
        H("(1+2j)", 1 + 2j, True),
        H("True", True, True),
        H("False", False, True),
        H("<object>", _Opaque(), True),
    ]
    if k in ("real", "scalar", "axis"):
        b = _base_number(base)
        nums = [
            H("nan", math.nan, False, True),
            H("inf", math.inf, False, True),
            H("-inf", -math.inf, False, True),
            H("-1.0", -1.0, False, True),
            *([H(f"{-abs(b):g}", -abs(b), False, True)] if b and abs(b) != 1 else []),
            H("0.0", 0.0, False, True),
            H("1e30", 1e30, False, True),
            H("-1e30", -1e30, False, True),
            H("1e300", 1e300, False, True),
            H("1e-300", 1e-300, False, True),
            H("np.float64(nan)", np.float64("nan"), False, True),
            H(f"np.array({b:g})", np.array(b), False, True),  # 0-d: a scalar
        ]
        arr = k == "scalar"  # arrays refused for scalar-only parameters
        arrays = [
            H(f"[{b:g}, {b:g}]", [b, b], arr, True),
            H(f"np.array([{b:g}, {b:g}])", np.array([b, b]), arr, True),
            H("np.empty(0)", np.empty(0), arr, True),
            H(f"np.full((2, 2), {b:g})", np.full((2, 2), b), arr, True),
            H(f"[{b:g}, nan]", [b, math.nan], arr, True),
            H(f"[{b:g}, -1.0]", [b, -1.0], arr, True),
            H(f"np.array([{b:g}, 1e300])", np.array([b, 1e300]), arr, True),
            H(f"[{b:g}, 'abc']", [b, "abc"], True),
            H(f"[[{b:g}], [{b:g}, {b:g}]]", [[b], [b, b]], True),
            H(f"[{b:g}, None]", [b, None], True),
        ]
        return nums + none + types + arrays
    if k == "int":
        i = int(base) if isinstance(base, (int, np.integer)) else 3
        return [
            H("2.5", 2.5, True),
            H(f"{float(i)!r}", float(i), True),
            H(f"'{i}'", str(i), True),
            H("True", True, True),
            H("False", False, True),
            *none,
            H("nan", math.nan, True),
            H("inf", math.inf, True),
            H("-1", -1, False, True),
            H("0", 0, False, True),
            H("10**9", 10**9, False, True),
            H("-10**9", -(10**9), False, True),
            H("2**70", 2**70, False, True),
            H(f"np.int64({i})", np.int64(i), False, True),
            H(f"[{i}, {i}]", [i, i], True),
            H("{}", {}, True),
            H("(1+2j)", 1 + 2j, True),
            H("'abc'", "abc", True),
        ]
    if k == "flag":
        b = bool(base)
        return [
            H("'no'", "no", True),
            H("0", 0, True),
            H("1", 1, True),
            *none,
            H("'abc'", "abc", True),
            H("1.0", 1.0, True),
            H("nan", math.nan, True),
            H(f"np.bool_({not b})", np.bool_(not b), False),
            H(f"{not b}", not b, False),
        ]
    if k == "tractor":
        return [
            *none,
            H("'abc'", "abc", True),
            H("{}", {}, True),
            H("1.0", 1.0, True),
            H("nan", math.nan, True),
            H("<a RideModel>", cat.RM(), True),
            H("<a Tire>", cat.T().rear.tire, True),
            H("<a BicycleModel>", cat.BM(), True),
            H("[<a Tractor>]", [cat.T()], True),
            H("<the 4WD Tractor>", cat.T4(), False),
        ]
    if k.startswith("obj:"):
        lists = k.endswith("[]")  # a list of the objects is a documented option
        k = k.removesuffix("[]")
        return [
            *none,
            H("'abc'", "abc", True),
            H("1.0", 1.0, True),
            H("nan", math.nan, True),
            H("{}", {}, True),
            H("<object>", _Opaque(), True),
            H("[<baseline>]", [base], not lists),
            H("[<baseline>, None]", [base, None], True),
            *_foreign(k[4:]),
        ]
    if k == "choice":
        return [
            H("'bogus'", "bogus", True),
            H("''", "", True),
            *none,
            H("1", 1, True),
            H("nan", math.nan, True),
            H("{}", {}, True),
            H("b'x'", b"x", True),
            H("['<baseline>']", [base], True),
        ]
    if k == "str":
        return [*none, H("1.5", 1.5, True), H("{}", {}, True), H("<object>", _Opaque(), True)]
    if k == "path":
        f = _files()
        return [
            *none,
            H("'/nonexistent/x.toml'", "/nonexistent/x.toml", True),
            H("<a directory>", str(f.root / "adir"), True),
            H("<a binary file>", str(f.root / "binary.toml"), True),
            H("<a UTF-16 file>", str(f.root / "utf16.toml"), True),
            H("<an empty file>", str(f.root / "empty.toml"), True),
            H("<a broken TOML file>", str(f.root / "broken.toml"), True),
            H("''", "", True),
            H("1.0", 1.0, True),
            H("{}", {}, True),
            H("b'/x.toml'", b"/x.toml", True),
            H("['x.toml']", ["x.toml"], True),
        ]
    if k == "seq":
        b = _base_number(base)
        return [
            *none,
            H("'abc'", "abc", True),
            H("{}", {}, True),
            H("()", (), False, True),
            H("(nan,)", (math.nan,), False, True),
            H("(inf,)", (math.inf,), False, True),
            H("(-1.0,)", (-1.0,), False, True),
            H("(1e300,)", (1e300,), False, True),
            H(f"({b:g}, 'x')", (b, "x"), True),
            H(f"({b:g}, None)", (b, None), True),
            H(f"[[{b:g}]]", [[b]], True),
            H("1.0", 1.0, False, True),
        ]
    if k == "ax":
        return [*none, H("'abc'", "abc", True), H("1.0", 1.0, True), H("{}", {}, True)]
    if k == "any":
        return [
            H("None", None, False),
            H("nan", math.nan, False),
            H("{}", {}, False),
            H("(1+2j)", 1 + 2j, False),
            H("np.empty(0)", np.empty(0), False),
            H("np.ones((2, 2))", np.ones((2, 2)), False),
            H("'x' * 10000", "x" * 10000, False),
            H("<object>", _Opaque(), False),
        ]
    return []  # skip


_ALWAYS = ("nan", "None", "'1.5'", "1e300", "<a RideModel>", "'bogus'", "2.5", "'no'")


def sample_values(values, n, key):
    """``n`` of ``values``, deterministically (the :data:`_ALWAYS` labels first)."""
    if n is None or len(values) <= n:
        return values
    first = [h for h in values if h.label in _ALWAYS][:4]
    first += [h for h in values if h.label.startswith("[") and h not in first][:1]
    rest = [h for h in values if all(h is not f for f in first)]
    rng = random.Random(zlib.crc32(key.encode()))
    picked = rng.sample(rest, max(0, n - len(first)))
    chosen = {id(h) for h in first + picked}
    return [h for h in values if id(h) in chosen]


# ------------------------------------------------------------------ the result check
def _status_mask(obj):
    """True/False for a scalar status, a bool array for a status array, None without one."""
    if isinstance(obj, (np.ndarray, list, tuple, dict, str, float, int)) or obj is None:
        return None
    try:
        st = getattr(obj, "status", None)
    except Exception:  # noqa: BLE001 - a property failing is not our business here
        return None
    if st is None or callable(st):
        return None
    if isinstance(st, str):
        return st == "ok"
    if isinstance(st, np.ndarray) and st.dtype.kind in "USO":
        return st == "ok"
    return None


def _is_lib(obj):
    mod = type(obj).__module__ or ""
    return mod.startswith("tractorlib")


def nonfinite(res, mask=None, path="result", depth=0, seen=None, found=None, inf_ok=False):
    """Descriptions of the non-finite numbers in ``res`` where the status is "ok".

    Returns a dict ``path -> description`` (empty when everything is finite). Dataclass
    fields, tuples, lists, dicts, numpy arrays and the attributes of library objects are
    walked; a ``status`` attribute (a string or an array of strings) masks its object.
    A field a result class lists in ``_unbounded`` (a limit documented as ``inf`` when it
    is never reached, see :class:`tractorlib.results.Result`) may be ``+inf``; NaN and
    ``-inf`` there are still reported.
    """
    if seen is None:
        seen, found = set(), {}
    if depth > 6 or len(found) > 50:
        return found
    if isinstance(res, (bool, np.bool_, str, bytes)) or res is None:
        return found
    if isinstance(res, (float, int, complex, np.number)):
        if isinstance(res, (int, np.integer)):
            return found
        ok = mask is None or (mask is True) or (isinstance(mask, np.ndarray) and mask.all())
        if ok and not np.isfinite(res) and not (inf_ok and res == np.inf):
            found[path] = f"{path} = {res}"
        return found
    if isinstance(res, np.ndarray):
        if res.dtype.kind not in "fc" or res.size == 0:
            return found
        bad = ~np.isfinite(res)
        if inf_ok and res.dtype.kind == "f":
            bad &= res != np.inf
        if not bad.any():
            return found
        if mask is None or mask is True:
            found[path] = f"{path} has non-finite values ({int(bad.sum())} of {res.size})"
        elif mask is False:
            pass
        elif res.shape[: mask.ndim] == mask.shape:
            m = mask.reshape(mask.shape + (1,) * (res.ndim - mask.ndim))
            if (bad & m).any():
                found[path] = f"{path} non-finite where status is 'ok'"
        elif mask.all():
            found[path] = f"{path} has non-finite values (all statuses 'ok')"
        return found
    if id(res) in seen:
        return found
    seen.add(id(res))
    if isinstance(res, (list, tuple)):
        names = getattr(res, "_fields", ())  # a NamedTuple result
        unbounded = getattr(type(res), "_unbounded", ())
        for i, x in enumerate(res[:2000]):
            name = names[i] if i < len(names) else None
            where = f"{path}.{name}" if name else f"{path}[{i}]"
            nonfinite(x, mask, where, depth + 1, seen, found, inf_ok=name in unbounded)
        return found
    if isinstance(res, dict):
        for k, x in list(res.items())[:2000]:
            nonfinite(x, mask, f"{path}[{k!r}]", depth + 1, seen, found)
        return found
    own = _status_mask(res)
    if own is not None:
        mask = own
    if dataclasses.is_dataclass(res) and not isinstance(res, type):
        items = [(f.name, getattr(res, f.name, None)) for f in dataclasses.fields(res)]
    elif _is_lib(res) and hasattr(res, "__dict__"):
        items = [(k, x) for k, x in vars(res).items() if not k.startswith("_")]
    else:
        return found
    sweep = _sweep_mask(res)
    unbounded = getattr(type(res), "_unbounded", ())
    for name, x in items:
        m = mask
        if sweep is not None and isinstance(x, np.ndarray) and x.shape[: sweep.ndim] == sweep.shape:
            m = sweep  # an app's sweep arrays carry their own status array
        nonfinite(x, m, f"{path}.{name}", depth + 1, seen, found, inf_ok=name in unbounded)
    return found


def _sweep_mask(obj):
    """``status_sweep == "ok"`` of an app result that has a sweep, else None."""
    st = getattr(obj, "status_sweep", None) if _is_lib(obj) else None
    if isinstance(st, np.ndarray) and st.dtype.kind in "USO":
        return st == "ok"
    return None


# ------------------------------------------------------------------------- calling
@dataclass
class Call:
    group: str
    callable: str
    param: str
    label: str
    cls: str
    detail: str
    seconds: float

    def line(self):
        return f"{self.callable}({self.param}={self.label}) -> {self.cls.upper()}: {self.detail}"


def _names(param, name_re_cache={}):  # noqa: B006 - a cache
    if param not in name_re_cache:
        names = param.split("+")
        name_re_cache[param] = [
            re.compile(rf"(?<![A-Za-z0-9_]){re.escape(n)}(?![A-Za-z0-9_])") for n in names
        ]
    return name_re_cache[param]


def _memory_guard():
    """Cap the address space (current + 4 GB) so a huge allocation fails fast."""
    try:
        import resource

        with open("/proc/self/statm") as fh:
            pages = int(fh.read().split()[0])
        current = pages * os.sysconf("SC_PAGE_SIZE")
        soft, hard = resource.getrlimit(resource.RLIMIT_AS)
        limit = current + 4 * 2**30
        if hard != resource.RLIM_INFINITY:
            limit = min(limit, hard)
        resource.setrlimit(resource.RLIMIT_AS, (limit, hard))
        return lambda: resource.setrlimit(resource.RLIMIT_AS, (soft, hard))
    except (ImportError, OSError, ValueError):
        return lambda: None


def _split(args):
    args = dict(args)
    star = tuple(args.pop("*", ()))
    return star, args


def invoke(entry, args, param=None, hostile=None, message_names=None, known=None):
    """Call ``entry`` with ``args`` and classify the outcome: (class, detail, seconds).

    ``known``: paths of the non-finite values the baseline itself returns (those are
    reported once, as notes, not for every hostile call). For the baseline call
    (``hostile`` None) the detail of an accepted call is the dict of those paths.
    """
    from tractorlib.errors import DataFileError, InputError, PhysicalLimitError

    star, kw = _split(args)
    target = entry.target()
    if star:  # parameters before *args go positionally
        lead = []
        for p in inspect.signature(target).parameters.values():
            if p.kind is inspect.Parameter.VAR_POSITIONAL:
                break
            if p.name in kw:
                lead.append(kw.pop(p.name))
        star = (*lead, *star)
    timer = hasattr(signal, "setitimer")  # POSIX; elsewhere no hang detection
    old = signal.signal(signal.SIGALRM, _alarm) if timer else None
    t0 = time.perf_counter()
    res = exc = None
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        if timer:
            signal.setitimer(signal.ITIMER_REAL, TIMEOUT)
        try:
            res = target(*star, **kw)
        except _Hang:
            exc = _Hang()
        except BaseException as e:  # noqa: BLE001 - classify everything
            if isinstance(e, KeyboardInterrupt):
                raise
            exc = e
        finally:
            if timer:
                signal.setitimer(signal.ITIMER_REAL, 0)
                signal.signal(signal.SIGALRM, old)
        dt = time.perf_counter() - t0
        rw = [w for w in caught if issubclass(w.category, RuntimeWarning)]
        try:
            cls, detail = _classify(
                entry,
                res,
                exc,
                rw,
                param,
                hostile,
                message_names,
                known,
                (InputError, DataFileError, PhysicalLimitError),
            )
        finally:
            cyclic = "animation" in (type(res).__module__ or "")
            res = None  # dropped here, so an unrendered animation's warning is caught
            plt.close("all")
            if cyclic:  # an Animation lives in reference cycles: free it now, not later
                gc.collect()
    return cls, detail, dt


def _classify(entry, res, exc, rw, param, hostile, message_names, known, ours):
    """(class, detail) of one call's outcome; see the module notes. ``ours``: the
    library's error types; for the baseline call (``param`` None) an accepted call's
    detail is the dict of its non-finite paths."""
    from tractorlib.errors import DataFileError, InputError, PhysicalLimitError

    if isinstance(exc, _Hang):
        return "hang", f"no answer after {TIMEOUT:g} s"
    if exc is not None and not isinstance(exc, ours):
        return "leak", f"{type(exc).__name__}: {_short(exc)}"
    if rw:
        w = rw[0]
        where = f" ({Path(w.filename).name}:{w.lineno})"
        return "leak", f"RuntimeWarning: {_short(w.message)}{where}"
    names = message_names or [param]
    if exc is None:
        if hostile is None and param is None:  # the baseline
            return "accepted", (nonfinite(res), _status_text(res))
        said = _error_status(res)
        if said is not None:  # an explicit error status (the apps' AppError)
            ok = any(rx.search(said) for n in names for rx in _names(n))
            return ("clean" if ok else "unclear"), f"status 'error': {_short(said)}"
        if isinstance(res, BaseException) or entry.kinds.get(param, "") == "any":
            return "accepted", f"returned {_describe(res)}"  # no numbers to judge
        if hostile is not None and hostile.refused:
            return "wrong", f"accepted, returned {_describe(res)}"
        if hostile is not None and _has_nan(hostile.value):
            st = _status_mask(res)
            if st is None or st is True or (isinstance(st, np.ndarray) and st.all()):
                return "wrong", f"NaN accepted: returned {_describe(res)} without a failed status"
        new = [d for p, d in nonfinite(res).items() if p not in (known or {})]
        if new:
            return "wrong", f"non-finite with status ok: {new[0]}"[:300]
        return "accepted", f"returned {_describe(res)}"
    text = str(exc)
    detail = f"{type(exc).__name__}: {_short(exc)}"
    if isinstance(exc, PhysicalLimitError) and not isinstance(exc, InputError):
        if hostile is None or not hostile.refused:
            return "accepted", detail
        return "unclear", detail + " [a physical limit for a refused value]"
    if param is None:
        return "clean", detail  # a failing baseline, reported as such by the caller
    ok = any(rx.search(text) for n in names for rx in _names(n))
    value = hostile.value if hostile is not None else None
    if not ok and entry.kinds.get(param, "").startswith("path") and isinstance(value, str):
        # a data-file error names the file: as given, or resolved
        ok = bool(value) and (value in text or os.path.abspath(value) in text)
    if not ok and isinstance(exc, DataFileError) and isinstance(value, str) and value:
        ok = os.path.abspath(value) in text
    return ("clean" if ok else "unclear"), detail


def _has_nan(value):
    """True for a NaN or a list/tuple/array of numbers holding one."""
    if isinstance(value, float):
        return math.isnan(value)
    if isinstance(value, (list, tuple, np.ndarray, np.floating)):
        try:
            a = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            return False
        return bool(np.isnan(a).any())
    return False


def _status_text(res):
    """A result's status as text (None without one)."""
    m = _status_mask(res)
    if m is None:
        return None
    st = res.status
    if isinstance(st, str):
        return st
    words = sorted({str(x) for x in np.asarray(st).flat})
    return "ok" if words == ["ok"] else "an array of " + ", ".join(words)


def _error_status(res):
    """The message of a result whose scalar status is ``"error"`` (an explicit refusal)."""
    try:
        if getattr(res, "status", None) == "error":
            return str(getattr(res, "message", "") or getattr(res, "context", ""))
    except Exception:  # noqa: BLE001
        return None
    return None


def _short(x, n=150):
    s = str(x).replace("\n", " ")
    return s if len(s) <= n else s[: n - 3] + "..."


def _describe(res):
    if isinstance(res, (float, int, str, bool)) or res is None:
        return _short(repr(res), 60)
    if isinstance(res, np.ndarray):
        return f"ndarray{res.shape}"
    st = _status_mask(res)
    tail = ""
    if st is not None:
        s = getattr(res, "status", None)
        tail = f" (status {s!r})" if isinstance(s, str) else " (status array)"
    return f"a {type(res).__name__}{tail}"


def _signature_params(entry, baseline):
    """(name, kind, baseline value) of the parameters to attack."""
    target = entry.target()
    try:
        sig = inspect.signature(target)
    except (TypeError, ValueError):
        sig = None
    owner = target
    if inspect.ismethod(target):
        owner = target.__func__
    try:
        docs = cat.doc_types(owner)
    except TypeError:
        docs = {}
    out = []
    seen = set()
    if sig is not None:
        for p in sig.parameters.values():
            if p.kind is inspect.Parameter.VAR_POSITIONAL:
                if "*" in baseline:
                    kind = entry.kinds.get(p.name, "skip")
                    base = baseline["*"][0] if baseline["*"] else None
                    out.append((p.name, kind, base, "*"))
                continue
            if p.kind is inspect.Parameter.VAR_KEYWORD:
                for k, val in baseline.items():
                    if k not in sig.parameters and k != "*":
                        kind = entry.kinds.get(k) or _infer_value(val)
                        out.append((k, kind, val, k))
                        seen.add(k)
                continue
            base = baseline.get(p.name, p.default)
            if base is inspect.Parameter.empty:
                continue
            kind = entry.kinds.get(p.name) or cat.infer_kind(p, base, docs.get(p.name, ""))
            out.append((p.name, kind, base, p.name))
    return out


def _infer_value(val):
    if isinstance(val, bool):
        return "flag"
    if isinstance(val, int):
        return "int"
    if isinstance(val, float):
        return "scalar"
    return "skip"


def run_entry(entry, full=False):
    """Every hostile call of one entry: a list of :class:`Call`."""
    calls = []
    try:
        baseline = entry.args()
        cls, detail, dt = invoke(entry, baseline)
    except Exception as e:  # noqa: BLE001 - a catalog error
        cls, detail, dt = "baseline", f"{type(e).__name__}: {_short(e)}", 0.0
    if cls not in ("accepted",):
        calls.append(
            Call(entry.group, entry.name, "(baseline)", "", "baseline", f"{cls}: {detail}", dt)
        )
        return calls
    known, status = detail
    if status not in (None, "ok"):
        calls.append(
            Call(
                entry.group,
                entry.name,
                "(baseline)",
                "",
                "note",
                f"the baseline's status is {status}, not 'ok' (the result check is masked)",
                dt,
            )
        )
    for d in known.values():
        calls.append(
            Call(
                entry.group,
                entry.name,
                "(baseline)",
                "",
                "note",
                f"the valid baseline returns non-finite with status ok: {d}",
                dt,
            )
        )
    params = _signature_params(entry, baseline)
    n = None if full else entry.sample
    hangs = 0
    for name, kind, base, slot in params:
        values = hostile_values(kind, base)
        values = sample_values(values, n, f"{entry.name}.{name}")
        for h in values:
            if hangs >= MAX_HANGS:  # keep the run bounded: the hangs are reported already
                calls.append(
                    Call(
                        entry.group,
                        entry.name,
                        name,
                        h.label,
                        "hang",
                        f"not tried: {MAX_HANGS} calls of {entry.name} hung already",
                        0.0,
                    )
                )
                continue
            args = entry.args()
            if slot == "*":
                star = list(args.get("*", ()))
                star[0:1] = [h.value]
                args["*"] = tuple(star)
            else:
                args[slot] = h.value
            cls, detail, dt = invoke(entry, args, name, h, known=known)
            hangs += cls == "hang"
            calls.append(Call(entry.group, entry.name, name, h.label, cls, detail, dt))
    # mismatched shapes for every pair of vectorised parameters (at most 6 pairs)
    vec = [(nm, b) for nm, k, b, slot in params if k.rstrip("?") == "real" and slot != "*"]
    pairs = [(a, b) for i, a in enumerate(vec) for b in vec[i + 1 :]][:6]
    if n is not None:
        pairs = pairs[:1]
    for (p1, b1), (p2, b2) in pairs:
        args = entry.args()
        args[p1] = np.full(3, _base_number(b1))
        args[p2] = np.full(2, _base_number(b2))
        h = Hostile("shape (3,) with shape (2,)", None, True)
        cls, detail, dt = invoke(entry, args, p1, h, message_names=[p1, p2], known=known)
        calls.append(Call(entry.group, entry.name, f"{p1}+{p2}", "(3,)/(2,)", cls, detail, dt))
    return calls


def run(groups=None, callable_name=None, full=False, progress=None):
    """Run the harness; returns {group: {"calls": [...], "seconds": s, "callables": n}}."""
    restore = _memory_guard()
    out = {}
    try:
        for g in groups or cat.GROUPS:
            t0 = time.perf_counter()
            es = cat.entries(g, callable_name)
            if callable_name and not es:
                continue
            calls = []
            for e in es:
                calls += run_entry(e, full)
                if progress:
                    progress(e, calls)
            out[g] = {"calls": calls, "seconds": time.perf_counter() - t0, "callables": len(es)}
    finally:
        restore()
        cat.cleanup()
        _remove_files()
    return out


def _remove_files():
    global _FILES
    if _FILES is not None:
        import shutil

        shutil.rmtree(_FILES.root, ignore_errors=True)
        _FILES = None


def counts(calls):
    c = dict.fromkeys((*CLASSES, "baseline", "note"), 0)
    for x in calls:
        c[x.cls] += 1
    return c


def table(results):
    head = (
        f"{'module':<12} {'callables':>9} {'calls':>6} {'leaks':>6} {'wrong':>6} {'hangs':>6} "
        f"{'unclear':>7} {'clean':>6} {'accepted':>8} {'baseline':>8} {'notes':>5} {'time s':>7}"
    )
    lines = [head, "-" * len(head)]
    tot = dict.fromkeys((*CLASSES, "baseline", "note"), 0)
    ncall = ncallable = 0
    secs = 0.0
    for g, r in results.items():
        c = counts(r["calls"])
        for k in tot:
            tot[k] += c[k]
        n = sum(x.cls != "note" for x in r["calls"])
        ncall += n
        ncallable += r["callables"]
        secs += r["seconds"]
        lines.append(_row(g, r["callables"], n, c, r["seconds"]))
    lines.append("-" * len(head))
    lines.append(_row("total", ncallable, ncall, tot, secs))
    return "\n".join(lines)


def _row(g, ncallable, ncall, c, secs):
    return (
        f"{g:<12} {ncallable:>9} {ncall:>6} {c['leak']:>6} {c['wrong']:>6} {c['hang']:>6} "
        f"{c['unclear']:>7} {c['clean']:>6} {c['accepted']:>8} {c['baseline']:>8} {c['note']:>5} "
        f"{secs:>7.1f}"
    )


def failures(calls, notes=True):
    """The calls to report: failures, broken baselines and (optionally) notes."""
    keep = (*FAILING, "baseline", "note") if notes else (*FAILING, "baseline")
    return [c for c in calls if c.cls in keep]


def write_reports(results, all_modules):
    REPORT_DIR.mkdir(parents=True, exist_ok=True)
    stamp = time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime())
    for g, r in results.items():
        text = [f"hostile harness, module {g}, {stamp}", table({g: r}), ""]
        text += [c.line() for c in failures(r["calls"])]
        (REPORT_DIR / f"{g}.txt").write_text("\n".join(text) + "\n")
    if all_modules:
        text = [f"hostile harness, all modules, {stamp}", table(results), ""]
        for r in results.values():
            text += [c.line() for c in failures(r["calls"])]
        (REPORT_DIR / "report.txt").write_text("\n".join(text) + "\n")


def main(argv=None):
    matplotlib.use("Agg")
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument(
        "--module",
        nargs="*",
        default=None,
        metavar="NAME",
        help=f"report groups to run (default all): {' '.join(cat.GROUPS)}",
    )
    ap.add_argument("--callable", default=None, help="only this callable (e.g. solve_forces)")
    ap.add_argument("--report", action="store_true", help="print every non-clean call")
    ap.add_argument("--json", default=None, metavar="FILE", help="write every call as JSON")
    ap.add_argument("--full", action="store_true", help="no sampling: every value everywhere")
    ap.add_argument("--verbose", action="store_true", help="print progress per callable")
    ap.add_argument(
        "--kinds",
        action="store_true",
        help="list each callable's parameters and kinds, run nothing",
    )
    a = ap.parse_args(argv)
    groups = a.module or None
    if groups:
        unknown = set(groups) - set(cat.GROUPS)
        if unknown:
            ap.error(f"unknown module(s) {sorted(unknown)}; choose from {cat.GROUPS}")

    last = [time.perf_counter()]

    if a.kinds:
        for e in cat.entries(groups, a.callable):
            params = _signature_params(e, e.args())
            shown = ", ".join(f"{n}: {k}" for n, k, _, _ in params)
            print(
                f"{e.group:<11} {e.name}({shown})" + (f"  [sample {e.sample}]" if e.sample else "")
            )
        return 0

    def progress(e, calls):
        now = time.perf_counter()
        if a.verbose:
            print(
                f"  {e.name}: {now - last[0]:.1f} s ({len(calls)} calls in its module so far)",
                file=sys.stderr,
            )
        last[0] = now

    t0 = time.perf_counter()
    results = run(groups, a.callable, a.full, progress)
    print(table(results))
    print(f"wall time {time.perf_counter() - t0:.1f} s")
    if a.report:
        for r in results.values():
            for c in failures(r["calls"]):
                print(c.line())
    if a.callable is None:
        write_reports(results, groups is None)
    if a.json:
        data = {g: [dataclasses.asdict(c) for c in r["calls"]] for g, r in results.items()}
        Path(a.json).write_text(json.dumps(data, indent=1))
    bad = sum(len(failures(r["calls"])) for r in results.values())
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
