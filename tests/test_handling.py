"""Bicycle-model handling (section 14.8, eqs 14.46-14.52) and problem 14.10."""

import dataclasses
import math

import numpy as np
import pytest

from tractorlib import handling as hd
from tractorlib import load_tractor
from tractorlib.errors import InputError, PhysicalLimitError
from tractorlib.homework import Answer, answers_by_id

T = load_tractor()
ANS = answers_by_id()


def with_rear_cornering(t, per_tyre):
    """A copy whose rear tyres have another cornering stiffness (N/rad per tyre)."""
    tire = dataclasses.replace(t.rear.tire, cornering_stiffness=per_tyre)
    return t.replace(rear=dataclasses.replace(t.rear, tire=tire))


OVER = with_rear_cornering(T, 50e3)  # 4 x 50 kN/rad: oversteers


# ------------------------------------------------------------ problem 14.10
def test_14_10a_understeer_coefficient_printed():
    k = hd.understeer_coefficient(T)
    assert abs(k - 0.0396) <= 0.00005
    a = ANS["14.10a.Kus"]
    assert a.is_numeric and a.within


def test_14_10a_uses_axle_totals_from_per_tyre_values():
    cf, cr = hd.axle_cornering_stiffness(T)
    assert cf == 2 * 176e3 and cr == 4 * 158e3
    r_fs, r_rs = T.static_axle_loads
    assert hd.understeer_coefficient(T) == pytest.approx(r_fs / cf - r_rs / cr, rel=1e-14)
    # per-tyre values used as axle totals would give a different (wrong) number
    assert abs(r_fs / 176e3 - r_rs / 158e3 - 0.0396) > 0.01


def test_14_10b_behaviour_is_text_answer():
    a = ANS["14.10b.behaviour"]
    assert a.printed == "understeer" and a.computed == "understeer"
    assert not a.is_numeric and a.within
    d = a.as_dict()
    assert d["printed"] == "understeer" and d["tolerance"] == "exact"


def test_answer_text_vs_number_classification():
    assert Answer("x", "353", 353.2).is_numeric
    assert not Answer("x", "understeer", "oversteer").within
    assert Answer("x", "understeer", "understeer").within
    assert not Answer("x", True, False).within and not Answer("x", True, True).is_numeric


def test_behaviour_categories():
    assert hd.steer_behaviour(T) == "understeer"
    assert hd.steer_behaviour(OVER) == "oversteer"
    m = hd.bicycle_model(T)
    # neutral: C_ar chosen so that W_f/C_af = W_r/C_ar
    neutral = dataclasses.replace(m, C_ar=m.W_r * m.C_af / m.W_f)
    assert hd.steer_behaviour(neutral) == "neutral"
    assert hd.critical_speed(neutral) == math.inf


# ------------------------------------------------------------ steady state
def test_steady_state_steer_14_52_and_ackermann():
    R = np.array([5.0, 10.0, 40.0])
    assert hd.steady_state_steer(T, 0.0, R) == pytest.approx(T.wheelbase / R, rel=1e-15)
    assert hd.ackermann_angle(T.wheelbase, R) == pytest.approx(T.wheelbase / R)
    u = 6.0
    d = hd.steady_state_steer(T, u, R)
    assert np.all(d > T.wheelbase / R)  # understeer needs more than Ackermann
    assert hd.turn_radius(T, u, d) == pytest.approx(R, rel=1e-12)
    # at the characteristic speed the steer angle is twice Ackermann
    uch = hd.characteristic_speed(T)
    assert hd.steady_state_steer(T, uch, 10.0) == pytest.approx(2 * T.wheelbase / 10.0, rel=1e-12)


def test_slip_angles_from_lateral_forces_reproduce_14_52():
    """Build delta from the slip angles and the geometry L/R = |a_r| + delta - |a_f|."""
    m = hd.bicycle_model(T)
    u, R = 7.0, 25.0
    lat = m.mass * u**2 / R
    lf = lat * m.x_cg / m.wheelbase  # 14.51 moment balance
    lr = lat - lf
    assert lf * m.x_fw == pytest.approx(lr * m.x_cg)
    delta = m.wheelbase / R + lf / m.C_af - lr / m.C_ar
    assert hd.steady_state_steer(m, u, R) == pytest.approx(delta, rel=1e-12)


def test_yaw_rate_gain_is_state_space_steady_state():
    u = np.array([1.0, 5.0, 12.0])
    A, B = hd.state_matrices(T, u, yaw_inertia="pitch")
    ss = np.linalg.solve(A, -B[..., None])[..., 0]
    assert ss[:, 1] == pytest.approx(hd.yaw_rate_gain(T, u), rel=1e-10)


def test_critical_speed_only_for_oversteer():
    assert hd.critical_speed(T) == math.inf
    uc = hd.critical_speed(OVER)
    k = hd.understeer_coefficient(OVER)
    assert k < 0
    assert uc == pytest.approx(math.sqrt(-T.wheelbase * T.gravity / k), rel=1e-14)
    with pytest.raises(PhysicalLimitError):
        hd.turn_radius(OVER, 1.01 * uc, 0.05)
    assert abs(hd.yaw_rate_gain(OVER, 0.999 * uc)) > 100 * hd.yaw_rate_gain(OVER, 0.3 * uc)


# ------------------------------------------------------------ dynamics
def _nonlinear_rates(m, u, v, r, delta):
    """14.46-14.47 with arctan slip angles and cos(delta), linear tyres."""
    a_f = math.atan((v + m.x_fw * r) / u) - delta
    a_r = math.atan((v - m.x_cg * r) / u)
    lf, lr = -m.C_af * a_f, -m.C_ar * a_r
    vdot = (lf * math.cos(delta) + lr) / m.mass - u * r
    rdot = (lf * math.cos(delta) * m.x_fw - lr * m.x_cg) / m.yaw_inertia
    return np.array([vdot, rdot])


def test_state_matrices_linearise_the_nonlinear_equations():
    m = hd.bicycle_model(T, yaw_inertia=30000.0)
    u, eps = 6.0, 1e-7
    A, B = hd.state_matrices(m, u)
    for j, (dv, dr) in enumerate(((eps, 0.0), (0.0, eps))):
        num = (_nonlinear_rates(m, u, dv, dr, 0.0) - _nonlinear_rates(m, u, -dv, -dr, 0.0)) / (
            2 * eps
        )
        assert num == pytest.approx(A[:, j], rel=1e-6)
    num = (_nonlinear_rates(m, u, 0, 0, eps) - _nonlinear_rates(m, u, 0, 0, -eps)) / (2 * eps)
    assert num == pytest.approx(B, rel=1e-6)


def test_eigenvalues_vectorised_match_numpy():
    u = np.linspace(0.5, 40.0, 50)
    lam = hd.eigenvalues(T, u, yaw_inertia="pitch")
    A, _ = hd.state_matrices(T, u, yaw_inertia="pitch")
    ref = np.linalg.eigvals(A)
    for i in range(u.size):
        assert np.sort_complex(lam[i]) == pytest.approx(
            np.sort_complex(ref[i]), rel=1e-9, abs=1e-12
        )


def test_understeer_is_stable_at_all_speeds():
    u = np.geomspace(0.05, 200.0, 400)
    lam = hd.eigenvalues(T, u, yaw_inertia="pitch")
    assert np.all(lam.real < 0)


def test_oversteer_eigenvalue_crosses_zero_at_critical_speed():
    uc = hd.critical_speed(OVER)
    lam = hd.eigenvalues(OVER, np.array([0.98, 1.0, 1.02]) * uc, yaw_inertia="pitch")
    top = lam[:, -1]
    assert top[0].real < 0 and top[2].real > 0
    scale = np.max(np.abs(lam[1]))
    assert abs(top[1]) < 1e-9 * scale  # exactly zero at u_c
    # the crossing is a real eigenvalue (divergence, not flutter)
    assert abs(top[2].imag) == 0.0
    # below u_c: stable everywhere
    below = hd.eigenvalues(OVER, np.linspace(0.1, 0.99, 100) * uc, yaw_inertia="pitch")
    assert np.all(below.real < 0)


def test_step_steer_settles_to_14_52():
    u, delta = 6.0, 0.08
    s = hd.step_steer(T, u, delta, duration=12.0, sample_rate=200.0, yaw_inertia="pitch")
    assert s.stable
    R = hd.turn_radius(T, u, delta)  # from 14.52
    assert s.r[-1] == pytest.approx(u / R, rel=1e-6)
    assert s.r_ss == pytest.approx(u / R, rel=1e-12)
    assert s.lateral_acceleration[-1] == pytest.approx(u**2 / R, rel=1e-5)
    assert s.radius[-1] == pytest.approx(R, rel=1e-6)
    assert s.r[0] == 0.0 and s.v[0] == 0.0


def test_step_steer_matches_solve_ivp():
    from scipy.integrate import solve_ivp

    m = hd.bicycle_model(T, yaw_inertia="pitch")
    u, delta = 4.0, 0.05
    s = hd.step_steer(m, u, delta, duration=3.0, sample_rate=50.0)
    A, B = hd.state_matrices(m, u)
    sol = solve_ivp(
        lambda t, x: A @ x + B * delta, (0, 3.0), [0.0, 0.0], t_eval=s.t, rtol=1e-10, atol=1e-13
    )
    assert sol.y[1] == pytest.approx(s.r, rel=1e-6, abs=1e-10)
    assert sol.y[0] == pytest.approx(s.v, rel=1e-6, abs=1e-10)


def test_step_steer_above_critical_speed_diverges():
    uc = hd.critical_speed(OVER)
    s = hd.step_steer(OVER, 1.2 * uc, 0.01, duration=6.0, yaw_inertia="pitch")
    assert not s.stable
    assert abs(s.r[-1]) > 10 * abs(s.r_ss)


def test_yaw_inertia_assumption_and_missing_value():
    assert T.yaw_inertia is None
    with pytest.raises(InputError) as err:
        hd.eigenvalues(T, 5.0)
    assert err.value.name == "yaw_inertia" and "pitch" in str(err.value)
    m = hd.bicycle_model(T, yaw_inertia="pitch")
    assert m.yaw_inertia == T.pitch_inertia
    # steady-state results do not depend on it
    a = hd.step_steer(T, 5.0, 0.05, 20.0, yaw_inertia=1e4).r[-1]
    b = hd.step_steer(T, 5.0, 0.05, 20.0, yaw_inertia=5e4).r[-1]
    assert a == pytest.approx(b, rel=1e-6)


# ------------------------------------------------------------ result vocabulary and plots
def test_step_steer_status_words_and_raise_for_status():
    ok = hd.step_steer(T, 5.0, 0.05, duration=2.0, yaw_inertia="pitch")
    assert ok.status == "ok" and ok.ok and ok.stable
    assert ok.raise_for_status() is ok
    uc = hd.critical_speed(OVER)
    bad = hd.step_steer(OVER, 1.2 * uc, 0.01, duration=2.0, yaw_inertia="pitch")
    assert bad.status == "yaw_unstable" and not bad.ok and not bad.stable
    assert "directionally unstable" in bad.message
    with pytest.raises(PhysicalLimitError, match="directionally unstable"):
        bad.raise_for_status()
    text = repr(ok)
    assert text.startswith("StepSteerResponse(status='ok'") and "\n" not in text
    assert "rad/s" in text and len(text) < 200
    assert "<table>" in ok._repr_html_()


def test_step_steer_plot_returns_artists_with_units():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = hd.step_steer(T, 5.0, 0.05, duration=2.0, yaw_inertia="pitch")
    fig, ax = plt.subplots()
    lines = s.plot(ax)
    assert len(lines) == 2 and lines[0].axes is ax
    assert np.array_equal(lines[0].get_ydata(), s.r)
    assert "(s)" in ax.get_xlabel() and "(rad/s)" in ax.get_ylabel()
    plt.close(fig)
    lines = s.plot()  # a new figure
    assert lines[0].axes.figure is not fig
    plt.close("all")
