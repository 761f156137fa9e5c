"""The drawbar app's pull sweep: its answer depends on its arguments alone (issue 20).

:func:`tractorlib.widgets.compute._drawbar_sweep._drawbar_sweep` solves only the pulls that can
change its answer, usually in one vectorised call, in an order an app's own
:class:`~tractorlib.widgets.compute._drawbar_sweep.SweepHistory` predicts (see its
module). Here it is compared with an independent brute force (every 0.25 kN from 0 to
160 kN solved by one direct :func:`tractorlib.statics.operating_point` call), and its
answer is shown the same whatever sweeps came before it, with any history or none.
"""

import math

import numpy as np
import pytest

from tractorlib import statics
from tractorlib.components import Hitch
from tractorlib.datafile import load_tractor
from tractorlib.widgets import drawbar_app
from tractorlib.widgets.compute import _drawbar_sweep as S

DEG = math.pi / 180
ALPHA = 15 * DEG
CI = 1750e3
T2 = load_tractor()
T4 = T2.four_wheel_drive(T2.drivetrain.front_to_rear_ratio * 1.02)
FINE = np.arange(641) * 250.0  # 0 ... 160 kN every 0.25 kN
COARSE = np.arange(81) * 2000.0  # the 2 kN points the sweep plots
LIMIT = {"front_lift": "stability", "rear_lift": "stability", "traction": "traction"}
LIMIT |= {"torque": "power", "stall": "power", "immobile": "traction"}


def brute(t, slope, gear):
    """The first run of "ok" over the 0.25 kN grid, by direct library calls."""
    kw = dict(slope=slope, drawbar_angle=ALPHA, cone_index=CI)
    op = statics.operating_point(t, FINE, gear, **kw)
    s = np.asarray(op.status)
    ok = np.flatnonzero(s == "ok")
    if ok.size == 0:
        return dict(min_pull=math.nan, max_pull=0.0, pulls=np.array([]))
    i0 = ok[0]
    bad = np.flatnonzero(s[i0:] != "ok")
    i1 = i0 + bad[0] - 1 if bad.size else FINE.size - 1
    lo, hi = FINE[i0], FINE[i1]
    pulls = np.unique(np.concatenate([[lo, hi], COARSE[(COARSE >= lo) & (COARSE <= hi)]]))
    at = statics.operating_point(t, pulls, gear, **kw)
    op0 = statics.operating_point(t, 0.0, gear, **kw)
    if math.isfinite(float(op0.R_f)):
        zero = float(op0.R_f), float(op0.R_r)
    else:
        ar = statics.axle_reactions(t, 0.0, slope, ALPHA)
        zero = float(ar.R_f), float(ar.R_r)
    first_bad = str(s[i1 + 1]) if i1 < FINE.size - 1 else "ok"
    return dict(
        min_pull=float(lo),
        max_pull=float(hi) if i1 < FINE.size - 1 else math.inf,
        lower_limit=str(s[i0 - 1]) if i0 > 0 else None,
        first_bad=first_bad,
        limited_by=LIMIT.get(first_bad, first_bad) if first_bad != "ok" else "none in range",
        pulls=pulls,
        R_f=np.asarray(at.R_f, float),
        R_r=np.asarray(at.R_r, float),
        zero_R_f=zero[0],
        zero_R_r=zero[1],
    )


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


def fields(sw):
    return {n: getattr(sw, n) for n in S._Sweep._fields}


def assert_same(a, b):
    """Two sweeps equal field by field, exactly (NaN equal to NaN)."""
    for name in S._Sweep._fields:
        x, y = getattr(a, name), getattr(b, name)
        if isinstance(x, np.ndarray):
            assert x.dtype.kind == y.dtype.kind and np.array_equal(
                x, y, equal_nan=x.dtype.kind == "f"
            ), name
        elif isinstance(x, float) and math.isnan(x):
            assert math.isnan(y), name
        else:
            assert x == y, name


@pytest.mark.parametrize("case", range(len(SETTINGS)))
def test_sweep_is_the_brute_force(case):
    t, hh, slope_deg, gear = SETTINGS[case]
    th, slope = hitched(t, hh), slope_deg * DEG
    S._MEMO.clear()
    got = S._drawbar_sweep(th, slope, gear, ALPHA, CI)
    want = brute(th, slope, gear)
    if not np.isfinite(want["min_pull"]):
        assert math.isnan(got.min_pull) and got.max_pull == 0.0 and got.pulls.size == 0
        return
    for k in ("min_pull", "max_pull", "lower_limit", "first_bad", "limited_by"):
        assert getattr(got, k) == want[k], (k, getattr(got, k), want[k])
    assert np.array_equal(got.pulls, want["pulls"])
    np.testing.assert_allclose(got.R_f, want["R_f"], rtol=1e-12, atol=1e-6)
    np.testing.assert_allclose(got.R_r, want["R_r"], rtol=1e-12, atol=1e-6)
    assert got.zero_R_f == pytest.approx(want["zero_R_f"], rel=1e-12)
    assert got.zero_R_r == pytest.approx(want["zero_R_r"], rel=1e-12)


@pytest.mark.parametrize("drive", ["2WD", "4WD"])
def test_answer_does_not_depend_on_history(drive):
    """Each setting alone (no memo, no history) and inside a slider-like sequence with a
    history (the prediction sometimes right, sometimes wrong): the same sweep."""
    cases = [c for c in SETTINGS if (c[0] is T4) == (drive == "4WD")]
    alone = []
    for t, hh, slope_deg, gear in cases:
        S._MEMO.clear()
        alone.append(S._drawbar_sweep(hitched(t, hh), slope_deg * DEG, gear, ALPHA, CI))
    for order in (cases, cases[::-1]):
        S._MEMO.clear()
        history = S.SweepHistory()
        got = {}
        for c in order:
            t, hh, slope_deg, gear = c
            got[c] = S._drawbar_sweep(hitched(t, hh), slope_deg * DEG, gear, ALPHA, CI, history)
        for c, want in zip(cases, alone):
            assert_same(got[c], want)


def test_each_app_has_its_own_history():
    a, b = drawbar_app(), drawbar_app()
    ha, hb = a._compute.keywords["history"], b._compute.keywords["history"]
    assert isinstance(ha, S.SweepHistory) and ha is not hb
    assert not any(isinstance(v, S.SweepHistory) for v in vars(S).values())

    def n(h):
        return sum(map(len, h.rows.values()))

    before = n(ha), n(hb)
    a.set(slope=4.0)  # a sweep of app a: recorded in a's history only
    assert (n(ha), n(hb)) == (before[0] + 1, before[1])


def test_one_call_when_the_bound_is_predicted(monkeypatch):
    """Dragging the slope: after two sweeps the bounds are predicted and one vectorised
    call settles each new sweep."""
    S._MEMO.clear()
    calls = []
    solve = S._solve

    def counted(*args):
        calls.append(args[1].size)
        return solve(*args)

    monkeypatch.setattr(S, "_solve", counted)
    th = hitched(T2, 0.6)
    history = S.SweepHistory()
    for k, slope_deg in enumerate(np.arange(2.0, 12.0, 1.5)):
        calls.clear()
        S._drawbar_sweep(th, float(slope_deg) * DEG, 3, ALPHA, CI, history)
        if k >= 2:
            assert len(calls) == 1, (slope_deg, calls)
