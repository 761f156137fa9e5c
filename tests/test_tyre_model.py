"""The one tyre model (:class:`tractorlib.traction.AxleTires`) and its deflection-law protocol.

A deflection law written by a user -- a small class with only ``deflection`` and
``spring_rate``, not a :class:`PowerLawDeflection` -- that computes the same power law must
give the same answers as the library's law, to 1e-12, through the statics, the ride model
and the dynamics (which then invert the law numerically and integrate its energy). A tyre
deflected to its section height is a ``"deflection"`` status, never an "ok" number.
"""

import dataclasses
import math

import numpy as np
import pytest

from tractorlib import dynamics, load_tractor, ride
from tractorlib.errors import InputError
from tractorlib.results import TyreDeflectionError
from tractorlib.statics import axle_reactions, operating_point, solve_forces, traction_check
from tractorlib.traction import AxleTires, DeflectionLaw, PowerLawDeflection

A15 = math.radians(15)
REL = 1e-12


class UserPowerLaw:
    """``delta = d_ref (W / W_ref)^k`` written from scratch: the two protocol methods only."""

    def __init__(self, d_ref, w_ref, k):
        self.d_ref, self.w_ref, self.k = d_ref, w_ref, k

    def deflection(self, load):
        return self.d_ref * (np.asarray(load, dtype=float) / self.w_ref) ** self.k

    def spring_rate(self, load):
        w = np.asarray(load, dtype=float)
        return w / (self.k * self.deflection(w))


def _with_laws(tractor, make):
    """The tractor with each axle's deflection law replaced by ``make(old_law)``."""

    def swap(axle):
        tire = dataclasses.replace(axle.tire, deflection_law=make(axle.tire.deflection_law))
        return dataclasses.replace(axle, tire=tire)

    return tractor.replace(front=swap(tractor.front), rear=swap(tractor.rear))


def _user(law):
    return UserPowerLaw(law.reference_deflection, law.reference_load, law.exponent)


@pytest.fixture(scope="module")
def pair():
    """(library law, user law) versions of the homework tractor."""
    t = load_tractor()
    return t, _with_laws(t, _user)


def _same(a, b, rel=REL, names=None):
    names = names or [f.name for f in dataclasses.fields(a)]
    for name in names:
        x, y = getattr(a, name), getattr(b, name)
        if isinstance(x, (str, bool)) or (isinstance(x, np.ndarray) and x.dtype.kind in "UOb"):
            assert np.array_equal(x, y), name
        elif isinstance(x, (float, np.ndarray)) and np.asarray(x).dtype.kind == "f":
            np.testing.assert_allclose(y, x, rtol=rel, atol=0, err_msg=name)
        else:
            assert x == y, name


def test_user_law_satisfies_the_protocol_only(pair):
    t, tu = pair
    law = tu.rear.tire.deflection_law
    assert isinstance(law, DeflectionLaw) and not isinstance(law, PowerLawDeflection)
    assert not hasattr(law, "load_at") and not hasattr(law, "energy")
    assert isinstance(t.rear.tire.deflection_law, DeflectionLaw)


@pytest.mark.parametrize("axle", ["front", "rear"])
def test_inversion_and_energy_of_a_user_law(pair, axle):
    t, tu = pair
    lib, user = AxleTires(getattr(t, axle)), AxleTires(getattr(tu, axle))
    delta = np.array([1e-4, 0.01, 0.05, 0.12, 0.3])
    np.testing.assert_allclose(user.load_at(delta), lib.load_at(delta), rtol=1e-14)
    np.testing.assert_allclose(user.energy(delta), lib.energy(delta), rtol=REL)
    assert user.load_at(0.05) == pytest.approx(lib.load_at(0.05), rel=1e-14)  # float path
    assert user.load_at(-0.01) == 0.0 and user.energy(0.0) == 0.0
    w = np.array([2e3, 13.8e3, 30e3])
    np.testing.assert_allclose(user.spring_rate(w), lib.spring_rate(w), rtol=1e-14)
    for R, s in ((55e3, 0.07), (80e3, -0.2), (0.0, 0.1)):
        F, TF = user.traction(R, s)
        assert (F, TF) == pytest.approx(lib.traction(R, s), rel=1e-14)
        f = user.forces(R, s)
        assert (float(f.F), float(f.TF)) == pytest.approx((F, TF), rel=1e-14)


@pytest.mark.parametrize("four", [False, True], ids=["2wd", "4wd"])
def test_statics_same_with_user_law(pair, four):
    t, tu = pair
    if four:
        t, tu = t.four_wheel_drive(), tu.four_wheel_drive()
    pulls = np.linspace(0.0, 120e3, 25)[:, None]
    slopes = np.radians([-10.0, 0.0, 10.0])
    a = operating_point(t, pulls, 7, slope=slopes, drawbar_angle=A15, cone_index=1200e3)
    b = operating_point(tu, pulls, 7, slope=slopes, drawbar_angle=A15, cone_index=1200e3)
    assert a.ok.sum() > 30 and not a.ok.all()  # both valid and failed points compared
    _same(a, b, names=[n for n in b.__dataclass_fields__ if n != "residual"])
    assert np.nanmax(b.residual) < 1e-13


def test_traction_check_same_with_user_law(pair):
    t, tu = pair
    pulls = np.linspace(0.0, 150e3, 7)
    _same(traction_check(t, pulls, drawbar_angle=A15), traction_check(tu, pulls, drawbar_angle=A15))


def test_ride_same_with_user_law(pair):
    t, tu = pair
    a, b = ride.natural_frequencies(t), ride.natural_frequencies(tu)
    np.testing.assert_allclose(b.omega, a.omega, rtol=REL)
    np.testing.assert_allclose(b.ratio, a.ratio, rtol=REL)


@pytest.mark.parametrize("four", [False, True], ids=["2wd", "4wd"])
def test_dynamics_forces_same_with_user_law(pair, four):
    """Every force of the equations of motion (spring through the numerical inversion,
    traction, energy) at the same states, along a constant-pull run."""
    t, tu = pair
    if four:
        t, tu = t.four_wheel_drive(), tu.four_wheel_drive()
    run = dynamics.constant_pull(t, 30e3, 7, drawbar_angle=A15, duration=4.0)
    kw = dict(gear=7, drawbar_pull=30e3, drawbar_angle=A15)
    ma, mb = dynamics.PlanarModel(t, **kw), dynamics.PlanarModel(tu, **kw)
    for i in range(0, run.t.size, 20):
        y = run.states[:, i]
        fa, fb = ma.forces(run.t[i], y), mb.forces(run.t[i], y)
        for name in ("R_f", "R_r", "F_f", "F_r", "TF_f", "TF_r"):
            assert fb[name] == pytest.approx(fa[name], rel=REL, abs=1e-9), name
        np.testing.assert_allclose(fb["Q"], fa["Q"], rtol=REL, atol=1e-9)
        assert mb.energy(y) == pytest.approx(ma.energy(y), rel=REL)


def test_constant_pull_same_with_user_law(pair):
    """The whole run agrees to the integrator's own tolerance: LSODA at rtol 1e-6 turns
    the laws' last-bit differences into ~1e-7 of the final forces through its step-size
    choices (the forces at equal states agree to 1e-12 above; the free vibration below,
    at rtol 1e-10, to 1e-12)."""
    t, tu = pair
    a = dynamics.constant_pull(t, 30e3, 7, drawbar_angle=A15, duration=6.0)
    b = dynamics.constant_pull(tu, 30e3, 7, drawbar_angle=A15, duration=6.0)
    assert a.status == b.status == "ok" and a.t.size == b.t.size
    for name in ("R_f", "R_r", "F_r", "s_r", "travel_speed", "engine_speed"):
        assert b.final(name) == pytest.approx(a.final(name), rel=1e-6), name


def test_free_vibration_same_with_user_law(pair):
    t, tu = pair
    a = dynamics.free_vibration(t, bounce=0.01, pitch=0.01, duration=3.0)
    b = dynamics.free_vibration(tu, bounce=0.01, pitch=0.01, duration=3.0)
    assert a.t.size == b.t.size
    np.testing.assert_allclose(b.states[:, -1], a.states[:, -1], rtol=REL, atol=1e-15)
    amplitude = np.abs(a.states).max(axis=1, keepdims=True)
    assert np.all(np.abs(b.states - a.states) <= 1e-11 * amplitude)


# ------------------------------------------------------------ beyond the section height
def _soft_rear(tractor, load_at_rim=19e3, user=False):
    """Rear tyres that reach their section height at ``load_at_rim`` per tyre (their
    rated load set below it: a tyre must not bottom at its rated load or the static one)."""
    h = tractor.rear.tire.section_height
    law = (UserPowerLaw if user else PowerLawDeflection)(h, load_at_rim, 0.75)
    tire = dataclasses.replace(
        tractor.rear.tire, deflection_law=law, rated_load=min(0.8 * load_at_rim, 15e3)
    )
    return tractor.replace(rear=dataclasses.replace(tractor.rear, tire=tire))


@pytest.mark.parametrize("user", [False, True], ids=["power_law", "user_law"])
def test_statics_deflection_status(user):
    t = _soft_rear(load_tractor(), user=user)
    op = operating_point(t, [0.0, 30e3, 60e3], 7, drawbar_angle=A15)
    assert op.status.tolist() == ["ok", "ok", "deflection"]
    assert np.isnan(op.R_r[2]) and np.isnan(op.travel_speed[2]) and np.isnan(op.Bn_r[2])
    assert op.R_r[1] / 4 < 19e3  # the ok points are below the rim
    one = solve_forces(t, 60e3, drawbar_angle=A15)
    assert one.status == "deflection" and not one.ok and math.isnan(one.s_r)
    with pytest.raises(TyreDeflectionError, match="section height"):
        one.raise_for_status()
    chk = traction_check(t, [0.0, 60e3], drawbar_angle=A15)
    assert chk.status.tolist() == ["ok", "deflection"] and np.isnan(chk.slip[1])


def test_statics_deflection_status_4wd_front():
    t = load_tractor().four_wheel_drive()
    h = t.front.tire.section_height
    w0 = axle_reactions(t, 0.0).R_f / 2  # static load of one front tyre
    # a front tyre flat on its rim at the static load is no valid tractor (input policy)
    with pytest.raises(InputError, match="deflection_law"):
        dataclasses.replace(t.front.tire, deflection_law=PowerLawDeflection(h, 5e3, 0.75))
    # one that reaches its rim 5 % above the static load: downhill, the front bottoms
    law = PowerLawDeflection(h, 1.05 * w0, 0.75)
    tire = dataclasses.replace(t.front.tire, deflection_law=law, rated_load=0.9 * w0)
    t2 = t.replace(front=dataclasses.replace(t.front, tire=tire))
    op = operating_point(t2, [20e3, 30e3], 7, slope=np.radians(-10), drawbar_angle=-0.3)
    assert op.status.tolist() == ["deflection", "ok"]
    assert np.isnan(op.R_f[0]) and op.R_f[1] / 2 < 1.05 * w0
    assert operating_point(t2, 30e3, 7, drawbar_angle=A15).status == "ok"


def test_dynamics_stops_at_the_section_height():
    t = _soft_rear(load_tractor(), load_at_rim=19e3)
    run = dynamics.constant_pull(t, 60e3, 3, drawbar_angle=A15, duration=8.0)
    assert run.status == "deflection"
    t_stop = run.events["deflection_time"]
    assert 0.0 < t_stop < 8.0 and run.t[-1] <= t_stop + 1e-9
    m = run.model
    assert m._bottoming(run.states[:, -1]) == pytest.approx(0.0, abs=1e-6)
    assert np.all([m._bottoming(run.states[:, i]) < 1e-6 for i in range(run.t.size)])
    # already at the rim at the static load: not a valid tractor (input policy)
    with pytest.raises(InputError, match="rear"):
        _soft_rear(load_tractor(), load_at_rim=10e3)
