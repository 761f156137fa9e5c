"""Traction relations, the tyre deflection law and the measurement formulas: properties
and independent cross-checks."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tractorlib import load_tractor, measurement, traction
from tractorlib.errors import TractionLimitError
from tractorlib.traction import BIAS, RADIAL, PowerLawDeflection

bn = st.floats(5.0, 300.0)
slip = st.floats(0.0, 0.95)


@given(bn, slip, st.sampled_from([RADIAL, BIAS]))
def test_gross_traction_below_mu_max_and_slip_inverse(b, s, coeffs):
    mu = traction.gross_traction_ratio(b, s, coeffs)
    assert mu <= traction.max_traction_ratio(b, coeffs) + 1e-15
    assert traction.slip_for_gross_traction(b, mu, coeffs) == pytest.approx(s, abs=1e-9)


@given(bn, st.floats(0.0, 0.9), st.floats(1e-4, 0.05))
def test_traction_increases_with_slip_and_mobility(b, s, ds):
    assert traction.gross_traction_ratio(b, s + ds) > traction.gross_traction_ratio(b, s)
    assert traction.gross_traction_ratio(b * 1.1, s + ds) > traction.gross_traction_ratio(b, s + ds)
    assert traction.motion_resistance_ratio(b * 1.1, s) < traction.motion_resistance_ratio(b, s)


def test_required_traction_above_mu_max_is_a_limit_not_a_number():
    with pytest.raises(TractionLimitError, match="mu_max"):
        traction.slip_for_gross_traction(50.0, 1.077)


def test_vectorised_matches_scalar():
    b = np.array([20.0, 50.0, 90.0])
    s = np.array([0.05, 0.1, 0.3])
    vec = traction.gross_traction_ratio(b, s)
    assert np.allclose(
        vec, [traction.gross_traction_ratio(x, y) for x, y in zip(b, s)], rtol=0, atol=0
    )


def test_radial_coefficients_are_the_chapters():
    # eq. 14.22: 0.88 (1 - e^{-0.1 Bn}) (1 - e^{-9.5 s}) + 0.0325 at Bn = 40, s = 0.2
    expect = 0.88 * (1 - math.exp(-4.0)) * (1 - math.exp(-1.9)) + 0.0325
    assert traction.gross_traction_ratio(40.0, 0.2) == pytest.approx(expect, rel=1e-15)
    assert traction.motion_resistance_ratio(40.0, 0.2) == pytest.approx(
        0.9 / 40 + 0.0325 + 0.5 * 0.2 / math.sqrt(40), rel=1e-15
    )


@given(st.floats(1e-3, 0.1), st.floats(100.0, 1e5), st.floats(0.3, 1.5), st.floats(500.0, 5e4))
def test_spring_rate_is_derivative_of_load(dref, wref, k, w):
    law = PowerLawDeflection(dref, wref, k)
    h = w * 1e-6
    numeric = 2 * h / (law.deflection(w + h) - law.deflection(w - h))
    assert law.spring_rate(w) == pytest.approx(numeric, rel=1e-6)
    assert law.load_at(law.deflection(w)) == pytest.approx(w, rel=1e-12)


def test_handbook_law_passes_through_rated_point():
    t = load_tractor(deflection="handbook")
    tire = t.rear.tire
    assert tire.deflection(tire.rated_load) == pytest.approx(
        tire.overall_diameter / 2 - tire.static_loaded_radius, rel=1e-12
    )


def test_fitted_law_reproduces_implied_deflection():
    # TIRE_DEFLECTION.md: rear tyre at 18.44 kN implies delta = 60.41 mm (from 14.6a/14.7)
    t = load_tractor()
    assert t.rear.tire.deflection(18.44e3) * 1e3 == pytest.approx(60.41, abs=0.01)
    assert "Problem 13.3" in t.rear.tire.deflection_law.provenance


# ------------------------------------------------------------------- measurement
parts = st.builds(
    measurement.Part, st.floats(1.0, 1e4), st.floats(-3, 3), st.floats(-2, 2), st.floats(0.0, 1e4)
)


@given(st.lists(parts, min_size=2, max_size=5))
def test_combine_then_remove_returns_the_rest(ps):
    whole = measurement.combine_parts(*ps)
    rest = measurement.remove_part(whole, ps[-1])
    ref = measurement.combine_parts(*ps[:-1])
    assert rest.mass == pytest.approx(ref.mass, rel=1e-9)
    assert rest.x == pytest.approx(ref.x, rel=1e-7, abs=1e-7)
    assert rest.z == pytest.approx(ref.z, rel=1e-7, abs=1e-7)
    assert rest.inertia == pytest.approx(ref.inertia, rel=1e-6, abs=1e-4 * whole.inertia + 1e-9)


def _raised_front_load(l, h, w, big_l, rf, rr, n):
    """Independent forward model of the raised weighing: place the rigid tractor in the
    plane (rear axle at (0, rr), front axle at height n), put the CG in body coordinates
    and take moments about the rear contact (wheel loads act below the axle centres)."""
    dr = rr - rf
    # body datum through the rear-axle centre; front-axle centre is at (L, -dr) in body axes
    ax_len = math.hypot(big_l, dr)
    lam1 = math.asin((n - rr) / ax_len)  # tilt of the axle-centre line
    lam = lam1 + math.atan2(dr, big_l)  # tilt of the body datum
    c, s = math.cos(lam), math.sin(lam)
    front_x = big_l * c + dr * s  # horizontal axle spacing
    cg_x = l * c - h * s
    return w * cg_x / front_x


@settings(max_examples=50)
@given(st.floats(0.8, 1.6), st.floats(0.05, 0.6), st.floats(1.0, 1.8))
def test_cg_height_recovered_from_synthetic_weighing(l, h, n):
    big_l, rf, rr, w = 2.675, 0.632, 0.846, 1e5
    rfp = _raised_front_load(l, h, w, big_l, rf, rr, n)
    got = measurement.cg_height_from_raised_weighing(l, w, rfp, big_l, rf, rr, n)
    assert got == pytest.approx(h, rel=1e-9)


@given(st.floats(1e3, 2e4), st.floats(0.5, 3.0), st.floats(100.0, 5e4))
def test_pendulum_round_trip(m, ro, i_cg):
    g = 9.806
    period = 2 * math.pi * math.sqrt((i_cg + m * ro**2) / (m * g * ro))
    assert measurement.pendulum_inertia(period, m, ro, g) == pytest.approx(i_cg, rel=1e-7)


def test_homework_tractor_geometry_consistency():
    t = load_tractor()
    assert t.h1t * math.cos(t.theta1t) + t.h2t * math.cos(t.theta2t) == pytest.approx(t.wheelbase)
    # level ground, both axles at their rolling radii (EQUATIONS.md sec. 0)
    assert t.h2t * math.sin(t.theta2t) == pytest.approx(t.h1t * math.sin(t.theta1t) + t.r_r - t.r_f)
    assert sum(t.static_axle_loads) == pytest.approx(t.weight)
