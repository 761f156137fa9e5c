"""An array call of the statics equals the scalar calls of its elements (docs/DECISIONS.md#elementwise-statics).

Near the traction limit the status of a pull used to depend on the other pulls of the same
call (alpha 15 deg, gear 3: 89.25 kN "traction" inside ``np.linspace(0, 95e3, n)`` and "ok"
alone, or the reverse). The cause: the Newton iteration of eq. 14.20 ran all points
together and stopped them all once the converged ones stalled, and its acceptance test
(residuals below 1e-9 of the weight) then took a half-converged point near the peak of
net thrust, where the slip is poorly determined, as a solution; alone, the same point
iterated on and converged, or went to the bracketed search. Now each point iterates on
its own (the converged ones leave the iteration) and is accepted only once its own steps
have converged, so its answer never depends on the others. The tests below compare random
sweeps near the traction, stability and braking limits with element-wise scalar calls,
2WD and 4WD: statuses equal, numbers to 1e-9 relative, also ``min_slip`` and the fixed
resistance ratios of problems 14.4--14.5.
"""

import math
import zlib

import numpy as np
import pytest

from tractorlib import load_tractor
from tractorlib.statics import max_drawbar_pull, operating_point, solve_forces

T2 = load_tractor()
T4 = T2.four_wheel_drive()
FIELDS = ("R_f", "R_r", "F_f", "F_r", "TF_r", "s_f", "s_r", "Bn_r", "residual")
DRIVE = ("engine_torque", "engine_speed", "travel_speed", "tractive_efficiency")


def _same(array_result, i, one, fields):
    """Element ``i`` of an array result equals the scalar result ``one``."""
    assert one.status == array_result.status[i], (i, one.status, array_result.status[i])
    if one.status != "ok":
        return
    for name in fields:
        a, b = getattr(one, name), getattr(array_result, name)[i]
        if name == "residual":  # both solved to rounding: ~1e-15 of the weight
            assert a < 1e-12 and b < 1e-12
        else:
            assert b == pytest.approx(a, rel=1e-9, abs=1e-12), (name, i)


def _pulls(limit, rng, n_near=24, n_sweep=12):
    """Pulls within 1e-3 ... 1e-7 of a limit (both sides), and a sweep across it."""
    widths = np.repeat([1e-3, 1e-5, 1e-7], n_near // 3)
    near = limit * (1.0 + widths * rng.uniform(-1.0, 1.0, widths.size))
    sweep = rng.uniform(0.0, 1.1 * limit, n_sweep)
    pulls = np.concatenate([near, sweep])
    rng.shuffle(pulls)
    return np.abs(pulls)


CASES = [
    # (id, four-wheel drive, gear, kwargs, which limit of max_drawbar_pull)
    ("2wd traction", False, 3, dict(drawbar_angle=math.radians(15)), "traction"),
    ("4wd traction", True, 3, dict(drawbar_angle=math.radians(15)), "traction"),
    ("2wd traction uphill", False, 3, dict(slope=math.radians(8)), "traction"),
    ("2wd stability", False, 3, dict(drawbar_angle=math.radians(30)), "stability"),
    ("4wd stability", True, 3, dict(drawbar_angle=math.radians(30)), "stability"),
    ("2wd braking", False, 3, dict(slope=math.radians(-5)), "min_pull"),
    ("4wd braking", True, 3, dict(slope=math.radians(-5), drawbar_angle=0.2), "min_pull"),
]


@pytest.mark.parametrize("four,gear,kw,limit", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_array_call_equals_scalar_calls_near_limits(four, gear, kw, limit):
    t = T4 if four else T2
    lim = max_drawbar_pull(t, gear, **kw)
    assert lim.status == "ok"
    value = getattr(lim, limit)
    assert math.isfinite(value) and value > 0
    rng = np.random.default_rng(zlib.crc32(f"{four} {gear} {limit} {kw}".encode()))
    pulls = _pulls(value, rng)
    swept = operating_point(t, pulls, gear, **kw)
    words = set(swept.status.tolist())
    assert "ok" in words and len(words) > 1  # the sweep crosses the limit
    for i, p in enumerate(pulls):
        _same(swept, i, operating_point(t, float(p), gear, **kw), FIELDS + DRIVE)


def test_the_reported_case_in_sweeps_of_every_length():
    """The case of the issue: 89.25 kN in gear 3 at 15 deg, alone and in sweeps."""
    kw = dict(drawbar_angle=math.radians(15))
    alone = operating_point(T2, 89.25e3, 3, **kw)
    for n in (7, 96, 200, 951, 4001):
        pulls = np.append(np.linspace(0.0, 95e3, n), 89.25e3)
        swept = operating_point(T2, pulls, 3, **kw)
        _same(swept, n, alone, FIELDS + DRIVE)
    # every point of one sweep near the peak equals its own scalar call
    pulls = np.linspace(89.0e3, 89.5e3, 41)
    swept = solve_forces(T2, pulls, **kw)
    for i, p in enumerate(pulls):
        _same(swept, i, solve_forces(T2, float(p), **kw), FIELDS)


def test_broadcast_grid_and_fixed_ratios_equal_scalar_calls():
    """A 2-D grid (pull x slope) and the fixed-ratio mode, element by element."""
    rng = np.random.default_rng(7)
    lim = max_drawbar_pull(T4, 3).traction
    pulls = np.concatenate([lim * (1 + 1e-4 * rng.uniform(-1, 1, 6)), [0.0, 20e3]])[:, None]
    slopes = np.radians([-6.0, 0.0, 4.0])[None, :]
    grid = solve_forces(T4, pulls, slope=slopes, rear_resistance_ratio=0.05)
    assert grid.status.shape == (8, 3)
    for i in range(8):
        for j in range(3):
            one = solve_forces(T4, pulls[i, 0], slope=slopes[0, j], rear_resistance_ratio=0.05)
            assert one.status == grid.status[i, j]
            if one.ok:
                assert grid.s_r[i, j] == pytest.approx(one.s_r, rel=1e-9)
                assert grid.R_f[i, j] == pytest.approx(one.R_f, rel=1e-9)


def test_min_slip_sweep_equals_scalar_calls():
    lead = T2.four_wheel_drive(front_to_rear_ratio=1.05 * T2.r_f / T2.r_r)
    pulls = np.linspace(0.0, 60e3, 25)
    swept = solve_forces(lead, pulls, min_slip=-0.5)
    assert (swept.s_f[:3] < 0).all()  # light pulls: the leading front axle brakes
    for i, p in enumerate(pulls):
        _same(swept, i, solve_forces(lead, float(p), min_slip=-0.5), FIELDS)
