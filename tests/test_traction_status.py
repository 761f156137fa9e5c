"""Braking and below-mu0 cases are reported, not hidden in a plausible number (docs/DECISIONS.md#honest-limits)."""

import numpy as np
import pytest

from tractorlib import load_tractor, traction
from tractorlib.errors import TractionLimitError
from tractorlib.results import BrakingRequiredError, PhysicalLimitError
from tractorlib.statics import traction_check
from tractorlib.traction import BIAS, RADIAL
from tractorlib.units import deg

T = load_tractor()


def test_traction_check_downhill_without_pull_says_braking():
    chk = traction_check(T, 0.0, slope=-10 * deg)
    assert chk.status == "braking" and not chk.sufficient
    assert chk.mu_required < 0 and chk.F_r < 0 and np.isnan(chk.slip)
    with pytest.raises(BrakingRequiredError):
        chk.raise_for_status()


def test_traction_check_statuses_over_a_slope_sweep():
    slopes = np.radians(np.linspace(-15, 10, 51))
    chk = traction_check(T, 10e3, slope=slopes, drawbar_angle=15 * deg)
    mu0 = RADIAL.mu0
    braking = chk.mu_required < mu0
    assert braking.any() and (~braking).any()
    assert (chk.status[braking] == "braking").all() and not chk.sufficient[braking].any()
    ok = chk.status == "ok"
    assert ok.any() and (chk.mu_required[ok] >= mu0).all() and np.isfinite(chk.slip[ok]).all()
    assert np.isnan(chk.slip[~ok]).all()
    # where it is "ok", the slip gives the required ratio back (round trip)
    back = traction.gross_traction_ratio(chk.Bn_r[ok], chk.slip[ok])
    np.testing.assert_allclose(back, chk.mu_required[ok], rtol=1e-12)


@pytest.mark.parametrize("coeffs", [RADIAL, BIAS])
def test_slip_for_a_ratio_below_mu0_is_braking_not_zero(coeffs):
    with pytest.raises(BrakingRequiredError, match="mu0"):
        traction.slip_for_gross_traction(40.0, coeffs.mu0 * 0.5, coeffs)
    with pytest.raises(BrakingRequiredError):
        traction.slip_for_gross_traction([40.0, 40.0], [0.3, -0.1], coeffs)
    assert issubclass(BrakingRequiredError, PhysicalLimitError)
    # at mu0 exactly: zero slip, and the round trip holds
    assert traction.slip_for_gross_traction(40.0, coeffs.mu0, coeffs) == 0.0
    with pytest.raises(TractionLimitError):
        traction.slip_for_gross_traction(40.0, 2.0, coeffs)


def test_slip_round_trip_over_the_valid_range():
    bn = np.linspace(5, 300, 60)[:, None]
    s = np.linspace(0, 0.95, 40)[None, :]
    mu = traction.gross_traction_ratio(bn, s)
    np.testing.assert_allclose(
        traction.slip_for_gross_traction(bn, mu), np.broadcast_to(s, mu.shape), atol=1e-9
    )


def test_tractive_efficiency_never_negative():
    bn = np.linspace(5, 300, 120)[:, None]
    s = np.linspace(0, 0.95, 96)[None, :]
    eff, net2, status = traction.tractive_efficiency(bn, s, full=True)
    with pytest.raises(PhysicalLimitError, match="no net pull.*full=True"):
        traction.tractive_efficiency(bn, s)  # no NaN without a status
    net = traction.net_traction_ratio(bn, s)
    bad = net <= 0
    assert bad.any() and (~bad).any()  # pairs where the tyre gives no net pull
    assert np.isnan(eff[bad]).all() and (status[bad] == "no_net_pull").all()
    good = ~bad
    assert ((eff[good] > 0) & (eff[good] < 1)).all() and (status[good] == "ok").all()
    np.testing.assert_allclose(net2, net)
    cols = good.all(axis=0)  # slips where every mobility gives a net pull
    assert cols.any()
    np.testing.assert_array_equal(traction.tractive_efficiency(bn, s[:, cols]), eff[:, cols])
    # the value itself where defined: (mu_g - rho)(1 - s)/mu_g
    mu = traction.gross_traction_ratio(bn, s)
    np.testing.assert_allclose(eff[good], (net / mu * (1 - s))[good])


def test_tractive_efficiency_scalar():
    with pytest.raises(PhysicalLimitError, match="no net pull"):
        traction.tractive_efficiency(10.0, 0.0)
    eff, net, status = traction.tractive_efficiency(10.0, 0.0, full=True)
    assert status == "no_net_pull" and net < 0 and np.isnan(eff)
    assert traction.tractive_efficiency(40.0, 0.1, full=True)[2] == "ok"
