"""No RuntimeWarning escapes the statics for hostile extremes (docs/DECISIONS.md#no-runtime-warnings).

Absurd soils (cone index 1e-300 ... 1e300 Pa), pulls up to 1e308 N, slopes and drawbar
angles at their limits and tyres near their section height, through every statics entry
point and the tyre model, with RuntimeWarnings turned into errors. Each call either
raises one of the library's own errors or returns a result whose "ok" points are finite
(the solver handles the overflow it expects under a local ``np.errstate`` and then gives
such points a status).
"""

import dataclasses
import math
import warnings

import numpy as np
import pytest

from tractorlib import load_tractor, traction
from tractorlib.errors import InputError, PhysicalLimitError
from tractorlib.statics import (
    axle_reactions,
    max_drawbar_pull,
    moment_arms,
    operating_point,
    solve_forces,
    stability_limited_pull,
    traction_check,
)
from tractorlib.traction import AxleTires, PowerLawDeflection

T2 = load_tractor()
T4 = T2.four_wheel_drive()
EDGE = math.pi / 4 - 1e-12  # just inside the slope limit
ANGLE = math.pi / 3  # the drawbar-angle limit (closed)
SOILS = [1e-300, 1e-200, 1e-50, 1e-3, 1.0, 1e3, 1e9, 1e50, 1e200, 1e300]
PULLS = [0.0, 1e-300, 1.0, 1e6, 1e9, 1e15, 1e30, 1e100, 1e300, 1.7e308]
LIBRARY_ERRORS = (InputError, PhysicalLimitError)


@pytest.fixture(autouse=True)
def runtime_warnings_are_errors():
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        yield


def _near_rim():
    """The homework tractor with rear tyres that reach their section height 3 % above
    their (lowered) rated load: a moderate pull presses them onto the rim."""
    tire = T2.rear.tire
    w_rim = 1.2 * T2.weight / 4  # per tyre, above the static load
    law = PowerLawDeflection(tire.section_height, w_rim, 0.75)
    tire = dataclasses.replace(tire, deflection_law=law, rated_load=w_rim / 1.03)
    return T2.replace(rear=dataclasses.replace(T2.rear, tire=tire))


TRACTORS = {"2wd": T2, "4wd": T4, "near_rim": _near_rim()}
FORCE_FIELDS = ("R_f", "R_r", "F_f", "F_r", "TF_f", "TF_r", "s_f", "s_r", "residual")
DRIVE_FIELDS = ("engine_torque", "engine_speed", "travel_speed", "drawbar_power")


def _ok_points_finite(res, fields):
    ok = np.asarray(res.status) == "ok"
    for name in fields:
        value = np.broadcast_to(np.asarray(getattr(res, name), dtype=float), ok.shape)
        assert np.isfinite(value[ok]).all(), (name, res.status)


def _call(fn, *args, **kw):
    """The call's result, or None if it raised one of the library's errors."""
    try:
        return fn(*args, **kw)
    except LIBRARY_ERRORS:
        return None


@pytest.mark.parametrize("name", TRACTORS)
def test_solver_over_soils_and_pulls(name):
    t = TRACTORS[name]
    grid_p, grid_ci = np.meshgrid(PULLS, SOILS, indexing="ij")
    for angle in (math.radians(15), -ANGLE):
        f = solve_forces(t, grid_p, drawbar_angle=angle, cone_index=grid_ci)
        _ok_points_finite(f, FORCE_FIELDS)
        op = operating_point(t, grid_p, 3, drawbar_angle=angle, cone_index=grid_ci)
        _ok_points_finite(op, FORCE_FIELDS + DRIVE_FIELDS)
    for p in PULLS[::3]:  # the scalar path (numpy scalars warn differently)
        for ci in (SOILS[0], SOILS[-1]):
            f = solve_forces(t, p, cone_index=ci, drawbar_angle=0.26)
            _ok_points_finite(f, FORCE_FIELDS)
        op = operating_point(t, p, 7, cone_index=SOILS[0], cone_index_front=SOILS[-1])
        _ok_points_finite(op, FORCE_FIELDS + DRIVE_FIELDS)


@pytest.mark.parametrize("name", TRACTORS)
def test_solver_at_the_slope_and_angle_limits(name):
    t = TRACTORS[name]
    for beta in (EDGE, -EDGE, 0.0):
        for alpha in (ANGLE, -ANGLE, 0.0):
            for p in (0.0, 30e3, 1e30):
                f = solve_forces(t, p, slope=beta, drawbar_angle=alpha)
                _ok_points_finite(f, FORCE_FIELDS)
                f = solve_forces(t, p, slope=beta, drawbar_angle=alpha, min_slip=-0.5)
                _ok_points_finite(f, FORCE_FIELDS)
                r = _call(axle_reactions, t, p, slope=beta, drawbar_angle=alpha)
                if r is not None:
                    _ok_points_finite(r, ("R_f", "R_r", "P"))
                c = traction_check(t, p, slope=beta, drawbar_angle=alpha, cone_index=1e-300)
                _ok_points_finite(c, ("R_f", "R_r", "F_r", "mu_required", "slip"))
            moment_arms(t, slope=beta, drawbar_angle=alpha, rear_resistance_ratio=0.999)
            stability_limited_pull(t, slope=beta, drawbar_angle=alpha)


def test_closed_forms_over_pulls_and_soils():
    pulls = np.array(PULLS)
    r = axle_reactions(T2, pulls, drawbar_angle=ANGLE)
    _ok_points_finite(r, ("R_f", "R_r", "P"))
    for ci in SOILS:
        c = traction_check(T2, pulls, drawbar_angle=0.26, cone_index=ci)
        _ok_points_finite(c, ("R_f", "R_r", "F_r", "mu_required", "slip"))
        assert _call(traction_check, T2, 1.7e308, cone_index=ci) is not None
    with pytest.raises(InputError, match="drawbar_pull"):
        solve_forces(T2, -1e30)
    with pytest.raises(InputError, match="drawbar_pull"):
        axle_reactions(T2, [0.0, -1e30])


@pytest.mark.parametrize("t", [T2, T4], ids=["2wd", "4wd"])
def test_max_drawbar_pull_over_soils_and_limits(t):
    for ci in (1e-300, 1e-50, 1.0, 1e50, 1e300):
        lim = max_drawbar_pull(t, 7, cone_index=ci)
        assert lim.status != "ok" or (math.isfinite(lim.max_pull) and lim.max_pull >= 0)
    # (+60 deg is left to the slow steep-angle tests of test_max_drawbar_pull: ~2 s a call)
    for beta, alpha in ((EDGE, 0.0), (-EDGE, 0.0), (-EDGE, -ANGLE), (0.0, -ANGLE)):
        lim = max_drawbar_pull(t, 7, slope=beta, drawbar_angle=alpha)
        assert lim.status != "ok" or (math.isfinite(lim.max_pull) and lim.max_pull >= 0)


def test_tyre_model_extremes():
    rear = AxleTires(T2.rear)
    loads = np.array([0.0, 1e-300, 1.0, 1e4, 1e5])
    for s in (-1.0, -0.5, 0.0, 0.5, 0.999):
        f = rear.forces(loads, s, derivatives=True)
        assert np.isfinite(f.F).all() and np.isfinite(f.TF).all()
    for ci in SOILS:
        _call(AxleTires(T2.rear, ci).forces, 6e4, 0.1, derivatives=True)
        AxleTires(T2.front, ci).traction(3e4, 0.2, 1.0, True)
    for R in PULLS:
        _call(rear.forces, R, 0.1)
        rear.traction(R, 0.1, -1.0, False)
    for d in (0.0, 1e-300, 0.05, 1e3, 1e100, 1e300):
        _call(rear.load_at, d)
        _call(rear.energy, d)
        _call(rear.load_at, np.array([0.03, d]))
        _call(T2.rear.tire.deflection_law.energy, d)
    for w in (1e-300, 1.0, 1e100, 1e300):
        rear.deflection(w)
        _call(rear.spring_rate, w)


def test_traction_relations_extremes():
    for bn in (5e-324, 1e-300, 1e-100, 1.0, 1e100, 1e300):
        for s in (0.0, 0.5, 1.0 - 1e-16):
            _call(traction.gross_traction_ratio, bn, s)
            _call(traction.motion_resistance_ratio, bn, s)
            _call(traction.net_traction_ratio, bn, s)
            eff, net, status = traction.tractive_efficiency(bn, s, full=True)
            assert status != "ok" or math.isfinite(eff)
        _call(traction.max_traction_ratio, bn)
        _call(traction.slip_for_gross_traction, bn, 0.5)
    for ci in SOILS:
        _call(traction.mobility_number, ci, 0.475, 1.862, 18e3, 0.06, 0.3976)
