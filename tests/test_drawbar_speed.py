"""The drawbar app's lazy pull sweep returns what the full sweep returns (issue 10).

:func:`tractorlib.widgets.compute._drawbar_sweep._drawbar_sweep` solves only the pulls that can
change its answer, usually in one vectorised call (see its module). Here it is compared,
field by field and exactly, with the algorithm it replaced: every point of the merged grid
solved in one call, then the refinement around the bounds. Settings come in sequences
(as dragging a slider makes them) and in jumps, so that the prediction of the bounds is
sometimes right and sometimes wrong: the answer must not depend on it.
"""

import math

import numpy as np
import pytest

from tractorlib import load_tractor
from tractorlib.tractor import Hitch
from tractorlib.widgets.compute import _drawbar_sweep as S

DEG = math.pi / 180
ALPHA = 15 * DEG
T2 = load_tractor()
T4 = T2.four_wheel_drive(T2.drivetrain.front_to_rear_ratio * 1.02)


def full_sweep(t, slope, gear, alpha, cone_index, guess):
    """The replaced algorithm: the whole merged grid in one call, then the refinement."""
    kw = dict(slope=slope, drawbar_angle=alpha, cone_index=cone_index)
    p = S._DRAWBAR_GRID
    for g in guess:
        p = np.union1d(p, S._window(g))
    s, R_f, R_r, rho = S._solve(t, p, gear, kw)
    run = S._run(p, s)
    if run is not None:
        i0, i1 = run
        extra = []
        if i0 > 0 and p[i0] - p[i0 - 1] > S._STEP * 1.001:
            extra.append(np.linspace(p[i0 - 1], p[i0], S._REFINE)[1:-1])
        if i1 < p.size - 1 and p[i1 + 1] - p[i1] > S._STEP * 1.001:
            extra.append(np.linspace(p[i1], p[i1 + 1], S._REFINE)[1:-1])
        if extra:
            q = np.concatenate(extra)
            qs, qf, qr, qrho = S._solve(t, q, gear, kw)
            order = np.argsort(np.concatenate([p, q]), kind="stable")
            p = np.concatenate([p, q])[order]
            s, R_f, R_r, rho = (
                np.concatenate([x, y])[order]
                for x, y in ((s, qs), (R_f, qf), (R_r, qr), (rho, qrho))
            )
            run = S._run(p, s)
    if run is None:
        word = next((str(x) for x in s if x != "braking"), str(s[0]))
        z = S._zero_pull(t, slope, alpha, math.nan, math.nan)
        e = np.array([])
        lower = "braking" if s[0] == "braking" else None
        u = np.array([], dtype="<U10")
        limit = S._LIMIT_OF.get(word, word)
        return S._Sweep(math.nan, 0.0, lower, limit, word, e, e, e, u, *z, math.nan)
    i0, i1 = run
    lower = str(s[i0 - 1]) if i0 > 0 else None
    if i1 < p.size - 1:
        first_bad = str(s[i1 + 1])
        max_pull, limited_by = float(p[i1]), S._LIMIT_OF.get(first_bad, first_bad)
    else:
        max_pull, limited_by, first_bad = math.inf, "none in range", "ok"
    on_grid = np.isin(p, S._DRAWBAR_GRID)
    idx = [k for k in range(i0, i1 + 1) if on_grid[k] or k in (i0, i1)]
    z = S._zero_pull(t, slope, alpha, float(R_f[0]), float(R_r[0]))
    return S._Sweep(
        float(p[i0]),
        max_pull,
        lower,
        limited_by,
        first_bad,
        p[idx],
        R_f[idx],
        R_r[idx],
        np.full(len(idx), "ok"),
        *z,
        float(rho[i0]),
    )


def same(a, b):
    for name, x, y in zip(S._Sweep._fields, a, b):
        if isinstance(x, np.ndarray):
            assert x.shape == y.shape and x.dtype.kind == y.dtype.kind, name
            if x.dtype.kind == "f":
                assert np.array_equal(x, y, equal_nan=True), name
            else:
                assert np.array_equal(x, y), name
        elif isinstance(x, float) and math.isnan(x):
            assert isinstance(y, float) and math.isnan(y), name
        else:
            assert x == y and type(x) is type(y), name


def hitched(t, hh):
    return t.with_hitch(Hitch(t.hitch.behind, t.r_r - hh))


#: (tractor, hitch height m, slope deg, gear): a slope drag, a hitch drag, jumps, 4WD
#: with a leading front axle, a power-limited gear, nothing solvable, no upper limit
SETTINGS = [
    *((T2, 0.55, sl, 3) for sl in (0.0, 4.5, 9.0, 13.5, -6.0, -15.0, -10.5)),
    *((T2, hh, 0.0, 3) for hh in (0.2, 0.35, 0.5, 1.2, 0.9, 1.05)),
    (T4, 0.55, 0.0, 3),
    (T4, 0.55, -3.0, 3),
    (T4, 0.8, 20.0, 5),
    (T2, 0.55, 5.0, 9),
    (T2, 0.55, 30.0, 15),
    (T2, 1.2, 30.0, 1),
    (T2, 0.3, -15.0, 1),
]


@pytest.mark.parametrize("drive", ["2WD", "4WD"])
def test_lazy_sweep_is_the_full_sweep(drive):
    S._drawbar_sweep.cache_clear()
    cases = [c for c in SETTINGS if (c[0] is T4) == (drive == "4WD")]
    for t, hh, slope_deg, gear in cases:
        th = hitched(t, hh)
        key = (gear, ALPHA, 1750e3, th.is_four_wheel_drive)
        guess = S._GUESS.get(key, ())
        want = full_sweep(th, slope_deg * DEG, gear, ALPHA, 1750e3, guess)
        got = S._drawbar_sweep(th, slope_deg * DEG, gear, ALPHA, 1750e3)
        same(got, want)


def test_one_call_when_the_bound_is_predicted(monkeypatch):
    """Dragging the slope: after two sweeps the bounds are predicted and one vectorised
    call settles each new sweep."""
    S._drawbar_sweep.cache_clear()
    calls = []
    solve = S._solve

    def counted(*args):
        calls.append(args[1].size)
        return solve(*args)

    monkeypatch.setattr(S, "_solve", counted)
    th = hitched(T2, 0.6)
    for k, slope_deg in enumerate(np.arange(2.0, 12.0, 1.5)):
        calls.clear()
        S._drawbar_sweep(th, float(slope_deg) * DEG, 3, ALPHA, 1750e3)
        if k >= 2:
            assert len(calls) == 1, (slope_deg, calls)
