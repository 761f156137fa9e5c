"""How closely the simulated steady pull (section 14.3) settles to the rigid statics (14.4-14.5).

A settled rear slip was measured (docs/DECISIONS.md#steady-pull-gap) 3.9e-4 (travel
speed 4.6e-4 relative) away from ``statics.operating_point`` for the 2WD homework tractor
on a 10 deg slope, where the docstring promised 1e-4. The cause is a modelling difference, not the integration:

* the simulation's tractor stands on its tyres, so under the pull it sits pitched nose-up
  (rear tyres compressed, front tyres extended: 0.58 deg level, 0.93 deg on the slope); the
  moment arms of the weight and of the pull move with it, the front reaction falls and the
  rear one rises, and the rear tyres need less slip for the same thrust. The rigid statics
  fix theta = 0.
* the gap is proportional to the tyre compliance: with tyres k times stiffer (both models
  use the same tyre law, so the statics change too) the pitch and the gap are k times
  smaller;
* a longer settling time or a tighter tolerance changes the settled state by less than
  1e-6.

These tests measure each of the three statements and state the true bound.
"""

import dataclasses
import math

import pytest

from tractorlib import dynamics, load_tractor, statics

ALPHA = math.radians(15)


def _stiffer(t, k):
    """The tractor with tyres ``k`` times stiffer (deflection at every load / k)."""

    def axle(a):
        law = a.tire.deflection_law
        law = dataclasses.replace(law, reference_deflection=law.reference_deflection / k)
        return dataclasses.replace(a, tire=dataclasses.replace(a.tire, deflection_law=law))

    return t.replace(rear=axle(t.rear), front=axle(t.front))


def _gap(t, slope_deg, **kw):
    beta = math.radians(slope_deg)
    run = dynamics.constant_pull(t, 30e3, 7, drawbar_angle=ALPHA, slope=beta, **kw)
    op = statics.operating_point(t, 30e3, 7, drawbar_angle=ALPHA, slope=beta)
    assert run.status == "ok" and op.status == "ok"
    return (
        run.final("s_r") - op.s_r,
        run.final("travel_speed") / op.travel_speed - 1.0,
        run.final("theta"),
        run,
    )


# (drive, slope, bound on |slip gap|, bound on |relative speed gap|): the measured values
# (level: 5.7e-6 and 6.2e-6; 2WD 10 deg: 3.90e-4 and 4.59e-4; 4WD: <= 2e-6) with margin
BOUNDS = [("2wd", 0, 2e-5, 2e-5), ("2wd", 10, 5e-4, 6e-4), ("4wd", 0, 1e-5, 1e-5),
          ("4wd", 10, 1e-5, 1e-5)]  # fmt: skip


@pytest.mark.parametrize("drive,slope_deg,slip_bound,speed_bound", BOUNDS)
def test_settled_gap_to_statics_is_within_the_stated_bound(drive, slope_deg, slip_bound,
                                                           speed_bound):  # fmt: skip
    t = load_tractor()
    t = t.four_wheel_drive() if drive == "4wd" else t
    ds, dv, theta, _ = _gap(t, slope_deg)
    assert abs(ds) <= slip_bound and abs(dv) <= speed_bound
    assert 0.4 < math.degrees(theta) < 1.0  # the nose-up pitch on the tyres


def test_gap_is_the_tyre_compliance_not_the_integration():
    t = load_tractor()
    ds1, dv1, th1, run = _gap(t, 10)
    assert abs(ds1) == pytest.approx(3.9e-4, rel=0.05)  # the measured figure, reproduced
    assert dv1 == pytest.approx(4.6e-4, rel=0.05)
    # numerics: 3x the settling time and a 100x tighter tolerance leave it unchanged
    m = run.model
    tight = m.simulate(60.0, m.static_state(run.final("travel_speed")), rtol=1e-8)
    assert tight.final("s_r") == pytest.approx(run.final("s_r"), abs=1e-6)
    assert tight.final("travel_speed") == pytest.approx(run.final("travel_speed"), rel=1e-6)
    # model: ten times stiffer tyres, ten times smaller pitch and gap (within 15 %)
    ds10, dv10, th10, _ = _gap(_stiffer(t, 10.0), 10)
    assert th10 == pytest.approx(th1 / 10, rel=0.15)
    assert ds10 == pytest.approx(ds1 / 10, rel=0.15)
    assert dv10 == pytest.approx(dv1 / 10, rel=0.15)
