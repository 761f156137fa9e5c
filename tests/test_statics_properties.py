"""Property tests (hypothesis) of the static force analysis over random valid tractors.

The tractors vary mass, CG, wheelbase, tyre sizes (with the handbook deflection law of
the scaled tyre) and hitch; the loads vary pull, slope, drawbar angle and soil.
"""

import dataclasses
import math

import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from tractorlib import load_tractor
from tractorlib.statics import (
    axle_reactions,
    max_drawbar_pull,
    solve_forces,
    stability_limited_pull,
    traction_check,
)
from tractorlib.tractor import Hitch

BASE = load_tractor()
SETTINGS = settings(
    max_examples=40,
    deadline=None,
    suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow],
)


def _scaled_axle(axle, k):
    tire = axle.tire
    new = dataclasses.replace(
        tire,
        section_width=tire.section_width * k,
        overall_diameter=tire.overall_diameter * k,
        rim_diameter=tire.rim_diameter * k,
        static_loaded_radius=tire.static_loaded_radius * k,
        rolling_circumference=tire.rolling_circumference * k,
        rated_load=tire.rated_load * k**2,
    )
    return dataclasses.replace(axle, tire=new.with_handbook_deflection())


@st.composite
def tractors(draw):
    m = draw(st.floats(0.6, 1.6))
    L = draw(st.floats(2.2, 3.2))
    front = _scaled_axle(BASE.front, draw(st.floats(0.85, 1.15)))
    rear = _scaled_axle(BASE.rear, draw(st.floats(0.85, 1.15)))
    hitch = Hitch(draw(st.floats(0.5, 1.2)), draw(st.floats(-0.2, 0.5)))
    return BASE.replace(
        mass=BASE.mass * m,
        wheelbase=L,
        cg_ahead=L * draw(st.floats(0.3, 0.6)),
        cg_height=draw(st.floats(0.0, 0.45)),
        pitch_inertia=BASE.pitch_inertia * m * (L / 2.675) ** 2,
        rear_wheel_mass=BASE.rear_wheel_mass * m,
        rear_wheel_inertia=BASE.rear_wheel_inertia * m,
        front=front,
        rear=rear,
        hitch=hitch,
    )


loads = st.fixed_dictionaries(
    {
        "pull_fraction": st.floats(0.0, 0.6),  # of the weight
        "slope": st.floats(-math.radians(8), math.radians(12)),
        "alpha": st.floats(0.0, math.radians(25)),
        "ci": st.floats(800e3, 3000e3),
        "ci_front": st.floats(800e3, 3000e3),
    }
)


def _balance_residuals(sol, t, pull, beta, alpha):
    """Vertical, horizontal and moment balances recomputed from the result fields,
    with the true force system (R_i at e_i = TF_i r_i / R_i ahead of the wheel centre,
    TF_i and F_i at the ground), moments about the rear contact point."""
    W, P = t.weight, pull / math.cos(alpha)
    vert = sol.R_f + sol.R_r - W * math.cos(beta) - P * math.sin(alpha)
    horiz = sol.F_f + sol.F_r - sol.TF_f - sol.TF_r - W * math.sin(beta) - pull
    e_f = sol.TF_f / sol.R_f * t.r_f if sol.R_f > 0 else 0.0
    e_r = sol.TF_r / sol.R_r * t.r_r
    mom = (
        sol.R_f * (t.wheelbase + e_f)
        + sol.R_r * e_r
        - W * math.cos(beta) * t.cg_ahead
        + W * math.sin(beta) * (t.r_r + t.cg_height)
        + P * math.sin(alpha) * t.hitch.behind
        + P * math.cos(alpha) * (t.r_r - t.hitch.below)
    )
    return abs(vert) / W, abs(horiz) / W, abs(mom) / (W * t.wheelbase)


@SETTINGS
@given(tractors(), loads, st.booleans())
def test_full_solution_balances(t, ld, four):
    tt = t.four_wheel_drive() if four else t
    pull = ld["pull_fraction"] * t.weight
    sol = solve_forces(tt, pull, ld["slope"], ld["alpha"], ld["ci"], ld["ci_front"])
    assume(sol.status == "ok")
    assert max(_balance_residuals(sol, tt, pull, ld["slope"], ld["alpha"])) < 1e-9
    assert 0 <= sol.s_r < 1 and 0 <= sol.s_f < 1
    assert sol.mu_g_r < sol.mu_max_r


@SETTINGS
@given(tractors(), st.floats(-0.1, 0.3), st.floats(0.0, 0.3))
def test_no_drawbar_force_gives_static_split(t, rho_r, rho_f):
    r = axle_reactions(t, 0.0)
    Rfs, Rrs = t.static_axle_loads
    assert math.isclose(r.R_f, Rfs, rel_tol=1e-12) and math.isclose(r.R_r, Rrs, rel_tol=1e-12)
    assert r.transfer_front == 0.0 and r.transfer_rear == 0.0
    # with resistance offsets the split moves, but the total does not
    rr = axle_reactions(t, 0.0, rear_resistance_ratio=abs(rho_r), front_resistance_ratio=rho_f)
    assert math.isclose(rr.R_f + rr.R_r, t.weight, rel_tol=1e-13)


@SETTINGS
@given(tractors(), loads)
def test_undriven_front_equals_two_wheel_drive(t, ld):
    pull = ld["pull_fraction"] * t.weight
    args = (pull, ld["slope"], ld["alpha"], ld["ci"], ld["ci_front"])
    two = solve_forces(t, *args)
    undriven = solve_forces(t.four_wheel_drive().two_wheel_drive(), *args)
    assert undriven.status == two.status and not undriven.four_wheel_drive
    assume(two.status == "ok")
    for name in ("R_f", "R_r", "TF_f", "TF_r", "F_f", "F_r", "s_f", "s_r"):
        assert getattr(undriven, name) == getattr(two, name)
    assert two.F_f == 0.0 and two.s_f == 0.0
    four = solve_forces(t.four_wheel_drive(), *args)
    if four.status == "ok":
        assert four.F_f > 0 and four.s_r < two.s_r


@SETTINGS
@given(tractors(), st.floats(0.0, math.radians(25)), st.floats(0.0, 0.1), st.floats(0.0, 0.1))
def test_stability_pull_unloads_front_fixed_ratios(t, alpha, rho_r, rho_f):
    """Same resistance assumption on both sides: fixed TF_i/R_i in 14.21 and in 14.20."""
    lim = stability_limited_pull(t, 0.0, alpha, rho_r, rho_f)
    assume(math.isfinite(lim.pull))
    chk = traction_check(t, lim.pull, 0.0, alpha, 1750e3, rho_r, rho_f)
    assume(bool(chk.sufficient))
    sol = solve_forces(
        t,
        lim.pull * np.array([1 - 1e-7, 1.0, 1 + 1e-7]),
        0.0,
        alpha,
        1750e3,
        rear_resistance_ratio=rho_r,
        front_resistance_ratio=rho_f,
    )
    assert sol.status[0] == "ok" and sol.status[1] == "ok"
    assert 0 <= sol.R_f[1] < 1e-9 * t.weight
    assert 0 < sol.R_f[0] < 1e-5 * t.weight
    assert sol.status[2] in ("front_lift", "traction")


@settings(
    max_examples=15,
    deadline=None,
    suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow],
)
@given(tractors(), st.floats(0.0, math.radians(20)), st.booleans())
def test_stability_pull_unloads_front_brixius(t, alpha, four):
    """With the Brixius resistance: the full model's stability pull equals eq. 14.21 fed
    with the rear resistance ratio of the full solution at that pull."""
    tt = t.four_wheel_drive() if four else t
    lim = max_drawbar_pull(tt, 7, 0.0, alpha)
    # near the traction peak the pull hardly changes with slip, so R_f(pull) is
    # ill-conditioned there; test where the stability limit is clearly below it
    assume(0 < lim.stability < 0.98 * lim.traction)
    sol = solve_forces(tt, lim.stability * (1 - 1e-8), 0.0, alpha)
    assert sol.status == "ok" and sol.R_f < 1e-5 * t.weight
    closed = stability_limited_pull(tt, 0.0, alpha, rear_resistance_ratio=sol.rho_r)
    assert math.isclose(closed.pull, lim.stability, rel_tol=1e-6)
