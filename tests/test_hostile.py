"""Hostile input, across every public callable (docs/DECISIONS.md#input-policy).

* ``test_catalog_complete``: every public callable in the ``__all__`` of the covered modules
  (``hostile_catalog.COVERED_MODULES``), and every public method of their classes, has a
  catalog entry or a reasoned exclusion.
* ``test_hostile_module[<module>]``: runs ``tests/hostile_harness.py`` over one module's
  callables and fails on any leak (foreign exception or RuntimeWarning), any silently wrong
  result, any hang (> 10 s), any baseline the catalog cannot call, or unclear messages in
  1 % or more of the module's calls. The assertion message lists the offending calls.
  What is sampled: the catalog marks the slow callables (simulations, apps, figures) with
  ``sample=n``; for those ``n`` hostile values per parameter are tried, chosen
  deterministically (a fixed seed per callable and parameter; NaN, None, ``"1.5"``, 1e300
  and a list first) and only the first pair of vectorised parameters gets the
  mismatched-shape call. Every other callable gets every value. These tests are marked
  ``slow`` (``make check`` deselects them; ``make test`` runs them).
* Hypothesis properties of the vectorised statics: arrays mixing valid and invalid entries
  for ``operating_point``, ``solve_forces``, ``axle_reactions`` and ``traction_check`` give
  either an ``InputError`` naming the parameter or a result that is finite where its status
  is ``"ok"``; never another exception or a RuntimeWarning.
"""

from __future__ import annotations

import importlib
import inspect
import math
import warnings

import hostile_catalog as cat
import hostile_harness as hh
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import tractorlib as tl
from tractorlib.errors import InputError, PhysicalLimitError

#: unclear messages allowed per module (fraction of its calls)
UNCLEAR_LIMIT = 0.01


def _canonical(obj):
    return f"{obj.__module__}.{obj.__qualname__}"


def _public():
    """(canonical name, object) of every public callable of the covered modules."""
    out = {}
    for _, modname in cat.COVERED_MODULES:
        mod = importlib.import_module(modname)
        for n in getattr(mod, "__all__", ()):
            obj = getattr(mod, n)
            if inspect.ismodule(obj) or not callable(obj):
                continue
            out.setdefault(_canonical(obj), obj)
    return out


def _methods(cls):
    for n, v in vars(cls).items():
        if n.startswith("_"):
            continue
        if inspect.isfunction(v) or isinstance(v, (classmethod, staticmethod)):
            yield f"{_canonical(cls)}.{n}"


def _covered():
    names = set()
    for e in cat.entries():
        if e.canonical:
            names.add(e.canonical)
        else:
            names.add(_canonical(e.target()))
    return names


def _tail(name, parts):
    """The last ``parts`` dotted components: a name that moved between the modules of a
    group (``bounce_pitch`` to ``ride_forced``) still matches its entry or exclusion."""
    return ".".join(name.split(".")[-parts:])


def test_catalog_complete():
    covered = _covered()
    public = _public()
    covered_tails = {_tail(n, 1) for n in covered} | {_tail(n, 2) for n in covered}
    excluded = {_tail(n, 1) for n in cat.EXCLUDED}
    excluded_methods = {_tail(n, 2) for n in cat.EXCLUDED_METHODS}
    missing = sorted(
        n
        for n in public
        if n not in covered and _tail(n, 1) not in covered_tails and _tail(n, 1) not in excluded
    )
    methods = [m for obj in public.values() if inspect.isclass(obj) for m in _methods(obj)]
    # Result's methods live on the base class (raise_for_status), covered once
    methods += list(_methods(tl.results.Result))
    missing_methods = sorted(
        m
        for m in set(methods)
        if m not in covered
        and _tail(m, 2) not in covered_tails
        and _tail(m, 2) not in excluded_methods
    )
    public_tails = {_tail(n, 1) for n in public}
    stale = sorted(n for n in cat.EXCLUDED if _tail(n, 1) not in public_tails)
    assert not missing, f"public callables without a catalog entry or exclusion: {missing}"
    assert not missing_methods, f"public methods without an entry or exclusion: {missing_methods}"
    assert not stale, f"exclusions naming no public callable (renamed?): {stale}"


def test_catalog_baselines_are_distinct():
    names = [e.name for e in cat.entries()]
    assert len(names) == len(set(names)), "two catalog entries share a name"


@pytest.mark.slow
@pytest.mark.parametrize("module", cat.GROUPS)
def test_hostile_module(module):
    results = hh.run([module])
    r = results[module]
    calls = [c for c in r["calls"] if c.cls != "note"]
    hard = [c for c in calls if c.cls in ("leak", "wrong", "hang", "baseline")]
    unclear = [c for c in calls if c.cls == "unclear"]
    lines = [c.line() for c in hard]
    if len(unclear) >= UNCLEAR_LIMIT * max(len(calls), 1):
        lines += [c.line() for c in unclear]
    c = hh.counts(calls)
    summary = (
        f"{module}: {r['callables']} callables, {len(calls)} calls: {c['leak']} leaks, "
        f"{c['wrong']} wrong, {c['hang']} hangs, {c['baseline']} broken baselines, "
        f"{c['unclear']} unclear ({r['seconds']:.0f} s)"
    )
    assert not lines, summary + "\n" + "\n".join(lines[:300])


# ----------------------------------------------------------- hypothesis: the statics
_VALID_PULL = st.floats(0.0, 60e3)
_BAD = st.sampled_from([math.nan, math.inf, -math.inf, -1.0, 1e300, -1e30, 1e-300])


def _mixed(valid, n_max=5):
    return st.lists(st.one_of(valid, _BAD), min_size=1, max_size=n_max)


T2 = tl.load_tractor()
T4 = T2.four_wheel_drive()
_KNOWN = {}


def _known(fn, tractor, **kw):
    """Non-finite paths the valid scalar call returns itself (not for this test to judge)."""
    key = (fn.__name__, id(tractor))
    if key not in _KNOWN:
        _KNOWN[key] = set(hh.nonfinite(fn(tractor, **kw)))
    return _KNOWN[key]


def _check(fn, tractor, arrays, **scalars):
    """Call; an InputError must name a parameter given, a result must be finite where ok."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            res = fn(tractor, **arrays, **scalars)
        except InputError as err:
            assert any(name in str(err) for name in arrays), str(err)
            res = None
        except PhysicalLimitError:
            res = None
    rw = [w for w in caught if issubclass(w.category, RuntimeWarning)]
    assert not rw, f"RuntimeWarning: {rw[0].message}"
    if res is not None:
        known = _known(fn, tractor, drawbar_pull=20e3, **scalars)
        bad = {p: d for p, d in hh.nonfinite(res).items() if p not in known}
        assert not bad, f"non-finite where status is ok: {list(bad.values())[:3]}"


_SET = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@_SET
@given(pull=_mixed(_VALID_PULL), slope=_mixed(st.floats(-0.3, 0.3), 1))
def test_axle_reactions_mixed_arrays(pull, slope):
    _check(tl.axle_reactions, T2, {"drawbar_pull": pull, "slope": slope})


@_SET
@given(pull=_mixed(_VALID_PULL), cone=_mixed(st.floats(300e3, 3000e3), 1))
def test_solve_forces_mixed_arrays(pull, cone):
    _check(tl.solve_forces, T4, {"drawbar_pull": pull, "cone_index": cone})


@_SET
@given(pull=_mixed(_VALID_PULL), slope=_mixed(st.floats(-0.3, 0.3), 1))
def test_operating_point_mixed_arrays(pull, slope):
    _check(tl.operating_point, T4, {"drawbar_pull": pull, "slope": slope}, gear=7)


@_SET
@given(pull=_mixed(_VALID_PULL), angle=_mixed(st.floats(-0.5, 0.5), 1))
def test_traction_check_mixed_arrays(pull, angle):
    _check(tl.statics.traction_check, T2, {"drawbar_pull": pull, "drawbar_angle": angle})


def test_unbounded_fields_are_real_fields():
    """Every ``_unbounded`` name (fields allowed to be ``+inf`` with status "ok") is a
    field of its class, so the exception cannot silently cover a misspelt name."""
    import dataclasses

    seen = 0
    for _, modname in cat.COVERED_MODULES:
        mod = importlib.import_module(modname)
        for obj in vars(mod).values():
            names = getattr(obj, "_unbounded", ()) if inspect.isclass(obj) else ()
            if not names:
                continue
            if dataclasses.is_dataclass(obj):
                fields = {f.name for f in dataclasses.fields(obj)}
            else:
                fields = set(getattr(obj, "_fields", ()))
            assert set(names) <= fields, (obj, names)
            seen += 1
    assert seen >= 4
