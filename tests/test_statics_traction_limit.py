"""Independent check of the solver's traction verdict (its bracketed fallback path).

The largest pull the rear tyres can sustain is found here by brute force with the traction
relations of :mod:`tractorlib.traction` and the 2WD moment balance of eq. 14.20 written out
afresh: for a pull, maximise the net thrust surplus over a dense grid of slips (the moment
balance solved for R_f at each slip with brentq). The solver must say "ok" just below that
pull and name the limit just above it ("traction", or "front_lift" where the moment
balance has no solution with R_f > 0 first).
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

from tractorlib import load_tractor, statics, traction
from tractorlib.units import deg

ALPHA = 15 * deg
CI = 1750e3


def _surplus(t, pull, s, beta):
    P = pull / math.cos(ALPHA)
    W, L, l, h = t.weight, t.wheelbase, t.cg_ahead, t.cg_height
    rr, rf = t.r_r, t.r_f
    N = W * math.cos(beta) + P * math.sin(ALPHA)
    M0 = (
        W * math.cos(beta) * l
        - W * math.sin(beta) * (rr + h)
        - P * math.cos(ALPHA) * (rr - t.hitch.below)
        - P * math.sin(ALPHA) * t.hitch.behind
    )

    def tyre(axle, R, slip):
        w = R / axle.tires
        tire = axle.tire
        bn = traction.mobility_number(
            CI,
            tire.section_width,
            tire.overall_diameter,
            w,
            tire.deflection(w),
            tire.section_height,
        )
        return (
            traction.gross_traction_ratio(bn, slip) * R,
            traction.motion_resistance_ratio(bn, slip) * R,
        )

    def moment(R_f):
        _, TF_f = tyre(t.front, R_f, 0.0)
        _, TF_r = tyre(t.rear, N - R_f, s)
        return R_f * L + TF_f * rf + TF_r * rr - M0

    if moment(1.0) > 0:  # the front wheels would lift first: not a traction case
        return -math.inf
    R_f = brentq(moment, 1.0, N - 1.0, xtol=1e-9)
    _, TF_f = tyre(t.front, R_f, 0.0)
    F_r, TF_r = tyre(t.rear, N - R_f, s)
    return F_r - TF_r - TF_f - W * math.sin(beta) - pull


def _max_pull(t, beta):
    slips = np.linspace(0.05, 0.95, 19)

    def feasible(pull):
        coarse = [_surplus(t, pull, s, beta) for s in slips]
        k = int(np.argmax(coarse))
        if coarse[k] >= 0:
            return True
        if not math.isfinite(coarse[k]):
            return False
        best = minimize_scalar(
            lambda s: -max(_surplus(t, pull, s, beta), -1e12),
            method="bounded",
            bounds=(slips[max(k - 1, 0)], slips[min(k + 1, 18)]),
            options={"xatol": 1e-7},
        )
        return -best.fun >= 0

    lo, hi = 10e3, 140e3
    for _ in range(16):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if feasible(mid) else (lo, mid)
    return lo


@pytest.mark.parametrize(
    "hitch,slope_deg,limit",
    [("standard", 0.0, "traction"), ("standard", 8.0, "traction"), ("raised", 0.0, "front_lift")],
)  # raised hitch: the front lifts before traction runs out
def test_limit_verdict_matches_brute_force(hitch, slope_deg, limit):
    t = load_tractor(hitch=hitch)
    beta = slope_deg * deg
    p_max = _max_pull(t, beta)
    sol = statics.solve_forces(
        t, np.array([0.995, 1.005]) * p_max, slope=beta, drawbar_angle=ALPHA, cone_index=CI
    )
    assert sol.status.tolist() == ["ok", limit], (p_max, sol.status)
