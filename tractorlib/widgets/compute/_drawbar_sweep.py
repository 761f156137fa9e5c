"""The pull sweep of the drawbar app (secs 14.4-14.5): the solvable range of pulls.

:func:`_drawbar_sweep` finds, for one setting (tractor with its hitch, slope, gear,
drawbar angle, soil), the first run of ``"ok"`` pulls of
:func:`~tractorlib.statics.operating_point` on a 2 kN grid from 0 to 160 kN, each bound
placed to 0.25 kN, and the reactions over it. It is independent of the pull slider, so
it is cached.

What it returns is defined by one grid and one rule, and depends on nothing else (not on
the sweeps before it):

1. the 2 kN grid :data:`_DRAWBAR_GRID`;
2. the first run of ``"ok"`` over it; where a bound of that run is not placed to
   0.25 kN, the seven 0.25 kN points inside the 2 kN step around it are added and the
   first run is taken again over the merged points.

Only the statuses at pulls up to the first failing point after that run can change the
answer, and each point's operating point is the same whatever other points are solved
with it (:func:`~tractorlib.statics.solve_forces`). So the sweep solves lazily: its first
vectorised call takes the points of the grid up to a little past a *predicted* upper bound,
together with the 0.25 kN points the rule would add around the predicted bounds; only if
the answer is not settled by those does a second call solve what the rule still needs.
The prediction comes from a :class:`SweepHistory` the caller owns (each drawbar app has
its own: a linear fit through the nearest earlier sweeps along the slider that moved); it
decides only which points are solved first, never the answer. The solver's costly points
are those past the traction limit (each one needs the bracketed search of
:mod:`tractorlib.forces`): solving few of them, in one call, is the gain. Answers are kept
in a small memo keyed by the arguments alone (:data:`_MEMO`), which is safe to share
because the answer is a function of those arguments.

Examples
--------
>>> from tractorlib import load_tractor
>>> sw = _drawbar_sweep(load_tractor(), 0.0, 3, math.radians(15), 1750e3)
>>> sw.min_pull, sw.max_pull, sw.limited_by, sw.first_bad
(0.0, 89250.0, 'traction', 'traction')
"""

from __future__ import annotations

import collections
import math
import threading
from typing import NamedTuple

import numpy as np

from ... import statics as _statics
from ...errors import InputError, PhysicalLimitError

#: coarse pull grid of the drawbar app's sweep, N (2 kN steps)
_DRAWBAR_GRID = np.linspace(0.0, 160e3, 81)
#: points of the refinement inside a 2 kN step (0.25 kN resolution of the bounds)
_REFINE = 9
_BIG = _DRAWBAR_GRID[1] - _DRAWBAR_GRID[0]  # 2 kN
_STEP = _BIG / (_REFINE - 1)  # 0.25 kN
#: half-width of the pull range around a predicted bound whose 2 kN steps the first call
#: refines, N (the prediction is usually within 2 kN of the bound found)
_MARGIN = 2e3

#: status met first past the largest pull -> the limit it names
_LIMIT_OF = {
    "front_lift": "stability",
    "rear_lift": "stability",
    "traction": "traction",
    "torque": "power",
    "stall": "power",
    "immobile": "traction",
}


class _Sweep(NamedTuple):
    """The pull sweep of one setting (independent of the pull slider)."""

    min_pull: float
    max_pull: float
    lower_limit: str | None
    limited_by: str
    first_bad: str  # status just past the largest pull ("ok" if none fails)
    pulls: np.ndarray
    R_f: np.ndarray
    R_r: np.ndarray
    status: np.ndarray
    zero_R_f: float
    zero_R_r: float
    zero_rho: float


def _zero_pull(t, slope, alpha, op0_R_f, op0_R_r):
    """(R_f0, R_r0): the operating point at zero pull, else the closed form (14.18-14.19)
    with the reactions under the wheel centres (the braking wheels' resistance is not
    defined by the driving model)."""
    if math.isfinite(op0_R_f) and math.isfinite(op0_R_r):
        return op0_R_f, op0_R_r
    try:
        ar = _statics.axle_reactions(t, 0.0, slope, alpha)
    except (InputError, PhysicalLimitError):
        return math.nan, math.nan
    return float(ar.R_f), float(ar.R_r)


def _solve(t, pulls, gear, kw):
    op = _statics.operating_point(t, pulls, gear, **kw)
    return (
        np.array(op.status, ndmin=1),
        np.array(op.R_f, float, ndmin=1),
        np.array(op.R_r, float, ndmin=1),
        np.array(op.rho_r, float, ndmin=1),
    )


def _steps(x):
    """Indices ``(j0, j1)`` of the 2 kN steps that meet ``x +- _MARGIN``."""
    return math.floor((x - _MARGIN) / _BIG), math.floor((x + _MARGIN) / _BIG)


def _fine_steps(x):
    """The 0.25 kN points of the 2 kN steps within :data:`_MARGIN` of ``x``."""
    j0, j1 = _steps(x)
    n = _REFINE - 1
    pts = np.arange(j0 * n, (j1 + 1) * n + 1) * _STEP
    return pts[(pts >= 0) & (pts <= _DRAWBAR_GRID[-1])]


def _run(p, s):
    """Indices (i0, i1) of the first run of ``"ok"`` in ``s`` (over sorted pulls ``p``)."""
    ok = np.flatnonzero(s == "ok")
    if ok.size == 0:
        return None
    i0 = int(ok[0])
    after = np.flatnonzero(s[i0:] != "ok")
    return i0, (i0 + int(after[0]) - 1 if after.size else s.size - 1)


class _Points:
    """Operating points solved so far at the pulls of one setting (each point's answer
    is independent of the others solved with it); :meth:`solve` adds the missing ones
    in one vectorised call."""

    def __init__(self, t, gear, kw):
        self.t, self.gear, self.kw = t, gear, kw
        self.p = np.empty(0)
        self.cols = (np.empty(0, dtype="<U10"), np.empty(0), np.empty(0), np.empty(0))

    def solve(self, q):
        new = np.setdiff1d(q, self.p)
        if new.size == 0:
            return
        got = _solve(self.t, new, self.gear, self.kw)
        p = np.concatenate([self.p, new])
        order = np.argsort(p, kind="stable")
        self.p = p[order]
        self.cols = tuple(np.concatenate([a, b])[order] for a, b in zip(self.cols, got))

    def at(self, q):
        """(status, R_f, R_r, rho_r) at the pulls ``q`` (all solved)."""
        i = np.searchsorted(self.p, q)
        return tuple(c[i] for c in self.cols)


class SweepHistory:
    """Bounds of one app's earlier sweeps, by (gear, angle, soil, drive, front ratio,
    weight, hitch setback), for the prediction of its next sweep's bounds (which points
    to solve first, never the answer). One per app: apps, their worker threads and the
    explorer's processes never share one."""

    def __init__(self, size=16):
        self.size = size
        self.rows = {}
        self._lock = threading.Lock()

    def add(self, key, slope, below, lo, hi):
        with self._lock:
            rows = self.rows.setdefault(key, [])
            rows.append((slope, below, lo, hi))
            del rows[: -self.size]

    def predict(self, key, slope, below):
        """(lower, upper) predicted bounds, N (``None`` where there is nothing to go on)."""
        with self._lock:
            rows = list(self.rows.get(key, ()))
        if not rows:
            return None
        same_below = [r for r in rows if r[1] == below]
        same_slope = [r for r in rows if r[0] == slope]
        last = rows[-1]
        if same_below and (last[1] == below or not same_slope):
            line, x, col = same_below, slope, 0
        elif same_slope:
            line, x, col = same_slope, below, 1
        else:
            near = min(rows, key=lambda r: abs(r[0] - slope) / 0.1 + abs(r[1] - below) / 0.1)
            return near[2], near[3]
        seen = {}
        for r in line:  # the latest sweep at each value of the moving parameter
            seen[r[col]] = r
        pts = sorted(seen.values(), key=lambda r: abs(r[col] - x))[:2]
        if len(pts) == 1:
            return pts[0][2], pts[0][3]
        (a, b) = pts
        w = (x - a[col]) / (b[col] - a[col])
        out = []
        for k in (2, 3):
            ya, yb = a[k], b[k]
            out.append(ya + w * (yb - ya) if math.isfinite(ya) and math.isfinite(yb) else ya)
        return tuple(out)


class _Memo:
    """A small thread-safe LRU memo of sweeps keyed by their arguments."""

    def __init__(self, size=256):
        self.size = size
        self._d = collections.OrderedDict()
        self._lock = threading.Lock()

    def get(self, key):
        with self._lock:
            hit = self._d.get(key)
            if hit is not None:
                self._d.move_to_end(key)
            return hit

    def put(self, key, value):
        with self._lock:
            self._d[key] = value
            self._d.move_to_end(key)
            while len(self._d) > self.size:
                self._d.popitem(last=False)

    def clear(self):
        with self._lock:
            self._d.clear()


#: sweeps by their arguments (the answer depends on them alone)
_MEMO = _Memo()


def _first_call(P, guess):
    """Pulls of the first vectorised call: the points of ``P`` up to a little past the
    predicted upper bound and the 0.25 kN points around both predicted bounds (all of
    ``P`` without a usable prediction)."""
    if guess is None:
        return P
    lo, hi = guess
    if not (math.isfinite(hi) and math.isfinite(lo)) or hi >= _DRAWBAR_GRID[-1]:
        return P
    top = (_steps(max(hi, 0.0))[1] + 1) * _BIG  # the end of the last refined step
    parts = [P[P <= top], _fine_steps(max(hi, 0.0))]
    if lo > 0:
        parts.append(_fine_steps(lo))
    return np.unique(np.concatenate(parts))


def _first_run(pts, P, n_known):
    """The first run of ``"ok"`` over ``P`` from the statuses of its first ``n_known``
    points: ``(i0, i1)``, ``None`` (no ``"ok"`` anywhere), or ``False`` if the known
    points do not settle it."""
    s = pts.at(P[:n_known])[0]
    run = _run(P[:n_known], s)
    if n_known == P.size:
        return run
    if run is None or run[1] == n_known - 1:
        return False
    return run


def _drawbar_sweep(t, slope, gear, drawbar_angle, cone_index, history=None):
    """The solvable pull range and the reactions over it (pull-independent).

    The first run of ``"ok"`` pulls over the 2 kN grid, its bounds placed to 0.25 kN
    (see the module for the definition and how it is solved lazily, usually in one
    vectorised call). The lower bound has ``"braking"`` below it, the upper bound the
    first limit met. ``history`` (a :class:`SweepHistory`, optional) orders the work and
    records the bounds found; the answer is the same with any history or none.
    """
    key = (t, slope, gear, drawbar_angle, cone_index)
    sw = _MEMO.get(key)
    hkey = (
        gear,
        drawbar_angle,
        cone_index,
        t.is_four_wheel_drive,
        t.drivetrain.front_to_rear_ratio,
        t.weight,
        t.hitch.behind,
    )
    if sw is None:
        guess = history.predict(hkey, slope, t.hitch.below) if history is not None else None
        sw = _sweep(t, slope, gear, drawbar_angle, cone_index, guess)
        _MEMO.put(key, sw)
    if history is not None:
        history.add(hkey, slope, t.hitch.below, sw.min_pull, sw.max_pull)
    return sw


def _sweep(t, slope, gear, drawbar_angle, cone_index, guess):
    """:func:`_drawbar_sweep` without the memo: ``guess`` (predicted bounds or ``None``)
    picks the points of the first call."""
    kw = dict(slope=slope, drawbar_angle=drawbar_angle, cone_index=cone_index)
    P = _DRAWBAR_GRID
    pts = _Points(t, gear, kw)
    first = _first_call(P, guess)
    pts.solve(first)
    solved = np.isin(P, pts.p)  # the points of P solved: a prefix of it, and more
    n_known = P.size if solved.all() else int(np.argmin(solved))
    run = _first_run(pts, P, n_known)
    if run is False:  # not settled by the first call: the rest of the merged grid
        pts.solve(P)
        run = _first_run(pts, P, P.size)
    if run is None:  # no pull in the range is solvable
        s = pts.at(P)[0]
        word = next((str(x) for x in s if x != "braking"), str(s[0]))
        empty = np.array([])
        lower = "braking" if s[0] == "braking" else None
        limit = _LIMIT_OF.get(word, word)
        z = _zero_pull(t, slope, drawbar_angle, math.nan, math.nan)
        arrays = [empty, empty, empty, np.array([], dtype="<U10")]
        for a in arrays:
            a.setflags(write=False)
        return _Sweep(math.nan, 0.0, lower, limit, word, *arrays, *z, math.nan)
    i0, i1 = run
    extra = []
    if i0 > 0 and P[i0] - P[i0 - 1] > _STEP * 1.001:
        extra.append(np.linspace(P[i0 - 1], P[i0], _REFINE)[1:-1])
    if i1 < P.size - 1 and P[i1 + 1] - P[i1] > _STEP * 1.001:
        extra.append(np.linspace(P[i1], P[i1 + 1], _REFINE)[1:-1])
    # the merged grid up to the first failing point after the run, and the refinement:
    # nothing past that point can change the first run
    p = P[: i1 + 2]
    if extra:
        q = np.concatenate(extra)
        pts.solve(q)
        p = np.sort(np.concatenate([p, q]), kind="stable")
        s = pts.at(p)[0]
        i0, i1 = _run(p, s)
    s, R_f, R_r, rho = pts.at(p)
    min_pull = float(p[i0])
    lower = str(s[i0 - 1]) if i0 > 0 else None
    if i1 < p.size - 1:
        first_bad = str(s[i1 + 1])
        max_pull, limited_by = float(p[i1]), _LIMIT_OF.get(first_bad, first_bad)
    else:
        max_pull, limited_by, first_bad = math.inf, "none in range", "ok"
    # the plotted curves: the 2 kN grid inside the range and both bounds
    on_grid = np.isin(p, _DRAWBAR_GRID)
    idx = [k for k in range(i0, i1 + 1) if on_grid[k] or k in (i0, i1)]
    arrays = [p[idx], R_f[idx], R_r[idx], np.full(len(idx), "ok")]
    for a in arrays:
        a.setflags(write=False)
    z = _zero_pull(t, slope, drawbar_angle, float(R_f[0]), float(R_r[0]))
    return _Sweep(min_pull, max_pull, lower, limited_by, first_bad, *arrays, *z, float(rho[i0]))
