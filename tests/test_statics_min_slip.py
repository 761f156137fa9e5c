"""``solve_forces(..., min_slip=...)``: the public way to solve 14.20 with an axle braking
(docs/DECISIONS.md#design-layer: the 4WD lead study needs slips down to -0.5)."""

import math

import numpy as np
import pytest

from tractorlib import load_tractor
from tractorlib.errors import InputError
from tractorlib.forces import MIN_SLIP_LIMIT
from tractorlib.statics import solve_forces

T2 = load_tractor()
A15 = math.radians(15)


def _lead(factor):
    """The homework tractor as a 4WD whose front axle is geared ``factor`` ahead."""
    return T2.four_wheel_drive(front_to_rear_ratio=factor * T2.r_f / T2.r_r)


def test_default_is_unchanged():
    t4 = T2.four_wheel_drive()
    pulls = np.linspace(0.0, 120e3, 31)
    a = solve_forces(t4, pulls, drawbar_angle=A15)
    b = solve_forces(t4, pulls, drawbar_angle=A15, min_slip=0.0)
    np.testing.assert_array_equal(a.status, b.status)
    np.testing.assert_array_equal(a.s_r, b.s_r)
    np.testing.assert_array_equal(a.R_f, b.R_f)
    assert (a.s_f[a.ok] >= 0).all() and (a.s_r[a.ok] >= 0).all()


def test_leading_front_axle_brakes_and_the_balances_hold():
    lead = _lead(1.06)
    assert solve_forces(lead, 5e3).status == "braking"  # no driving solution
    f = solve_forces(lead, 5e3, min_slip=-0.5)
    assert f.status == "ok" and f.residual < 1e-12
    assert -0.5 <= f.s_f < 0 < f.s_r and f.F_f < 0 < f.F_r  # the front brakes
    # the speed relation of 14.20 with the lead: s_f = 1 - k (1 - s_r)
    k = lead.drivetrain.front_to_rear_ratio * lead.r_r / lead.r_f
    assert f.s_f == pytest.approx(1.0 - k * (1.0 - f.s_r), abs=1e-14)
    # horizontal balance: net thrust of both axles = pull (level ground)
    assert f.F_f + f.F_r - f.TF_f - f.TF_r == pytest.approx(5e3, rel=1e-12)


def test_slips_stay_above_min_slip():
    lead = _lead(1.3)  # a front geared 30 % ahead: at light pulls it brakes hard
    for m in (-0.05, -0.2, MIN_SLIP_LIMIT):
        f = solve_forces(lead, np.linspace(0.0, 40e3, 9), min_slip=m)
        ok = f.ok
        assert (f.s_f[ok] >= m - 1e-12).all() and (f.s_r[ok] >= m - 1e-12).all()
        assert ((f.status == "ok") | (f.status == "braking") | (f.status == "traction")).all()
    # with less room to brake, more pulls need braking beyond it
    tight = solve_forces(lead, np.linspace(0.0, 40e3, 9), min_slip=-0.05)
    loose = solve_forces(lead, np.linspace(0.0, 40e3, 9), min_slip=-0.5)
    assert (tight.status == "braking").sum() >= (loose.status == "braking").sum()


def test_two_wheel_drive_downhill_rear_brakes():
    beta = math.radians(-8)
    assert solve_forces(T2, 0.0, slope=beta).status == "braking"
    f = solve_forces(T2, 0.0, slope=beta, min_slip=-0.5)
    assert f.status == "ok" and f.s_r < 0 and f.F_r < 0 and f.s_f == 0.0
    assert f.residual < 1e-12


def test_agrees_with_the_lead_study_path():
    """The design layer's own braking solution (``design.lead._extended``, which used the
    private ``forces._system``) and the public keyword give the same state."""
    from tractorlib.design import lead as lead_mod

    if not hasattr(lead_mod, "_extended"):  # the design layer now calls solve_forces
        pytest.skip("design.lead has no private braking path any more")
    kw = dict(slope=0.0, drawbar_angle=0.26, cone_index=1750e3, cone_index_front=None)
    for factor in (1.02, 1.06):
        t4 = _lead(factor)
        pulls = np.array([0.0, 2e3, 10e3])
        vals, solved = lead_mod._extended(t4, pulls, 7, kw)
        f = solve_forces(t4, pulls, drawbar_angle=0.26, min_slip=-0.5)
        assert solved.any()
        assert (f.status[solved] == "ok").all()
        for name in ("s_f", "s_r", "F_f", "F_r"):
            np.testing.assert_allclose(
                getattr(f, name)[solved], vals[name][solved], rtol=1e-9, atol=1e-9, err_msg=name
            )


@pytest.mark.parametrize("bad", [-0.51, 0.01, math.nan, None, "0", [-0.1], True])
def test_min_slip_checked(bad):
    with pytest.raises(InputError, match="min_slip"):
        solve_forces(T2, 1e3, min_slip=bad)
