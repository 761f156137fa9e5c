"""Bounce-pitch ride model (section 14.7, eqs 14.30-14.45) and problem 14.9."""

import dataclasses
import math

import numpy as np
import pytest
from scipy import linalg, signal

from tractorlib import load_tractor, ride, ride_forced
from tractorlib.errors import InputError, PhysicalLimitError
from tractorlib.homework import answers_by_id

T = load_tractor()
MODEL = ride.ride_model(T)
ANS = answers_by_id()


def printed(key):
    a = ANS[key]
    assert a.within, (key, a.printed, a.computed)
    return a


# ------------------------------------------------------------ problem 14.9 answers
def test_14_9a_spring_rates_per_tyre_and_axle_totals():
    k = ride.tire_spring_rates(T)
    assert abs(k.front_per_tire / 1e3 - 353) <= 0.5
    assert abs(k.rear_per_tire / 1e3 - 379) <= 0.5
    # the model uses axle totals: 2 front singles, 4 rear duals
    assert MODEL.K_f == pytest.approx(2 * k.front_per_tire, rel=1e-15)
    assert MODEL.K_r == pytest.approx(4 * k.rear_per_tire, rel=1e-15)
    # the rate is the slope of the deflection law at the static tyre load
    r_fs, r_rs = T.static_axle_loads
    law = T.front.tire.deflection_law
    dw = 1.0
    slope = 2 * dw / (law.deflection(r_fs / 2 + dw) - law.deflection(r_fs / 2 - dw))
    assert k.front_per_tire == pytest.approx(slope, rel=1e-6)
    printed("14.9a.Kf"), printed("14.9a.Kr")


def test_14_9a_frequencies_printed():
    f = ride.natural_frequencies(T).frequency
    assert abs(f[0] - 1.68) <= 0.005 and abs(f[1] - 2.45) <= 0.005
    printed("14.9a.f1"), printed("14.9a.f2")


def test_14_9a_per_tyre_rates_as_axle_totals_would_be_wrong():
    """TIRE_DEFLECTION.md: treating the printed per-tyre rates as axle totals gives
    about 1.07 / 1.35 Hz -- far from the printed answer."""
    k = ride.tire_spring_rates(T)
    f = ride.natural_frequencies(T, K_f=k.front_per_tire, K_r=k.rear_per_tire).frequency
    assert abs(f[0] - 1.68) > 0.3 and abs(f[1] - 2.45) > 0.8


def test_14_9b_road_lope_speeds_printed():
    s = ride.road_lope_speeds(T)
    for got, book in zip(list(s.front) + list(s.rear), (7.13, 10.42, 9.40, 13.73)):
        assert abs(got - book) <= 0.005
    for key in ("front_f1", "front_f2", "rear_f1", "rear_f2"):
        printed(f"14.9b.{key}")
    # v = f x circumference: the wheel turns once per period at that speed
    f = ride.natural_frequencies(T).frequency
    assert s.front / T.front.tire.rolling_circumference == pytest.approx(f, rel=1e-14)


def test_k8_static_load_terms_move_14_9b_off_the_book():
    """EQUATIONS.md reading 8: without the static-load terms of K8 the 14.9(b) speeds
    become 7.16 / 10.43 / 9.43 / 13.74 -- outside the printed rounding."""
    flat = dataclasses.replace(MODEL, cg_height=0.0, front_drop=0.0)
    f = ride.natural_frequencies(flat).frequency
    lope = ride.road_lope_speeds(T, f)
    assert abs(lope.front[0] - 7.13) > 0.02 and abs(lope.rear[0] - 9.40) > 0.02


# ------------------------------------------------------------ frequency equation
def _nonlinear_generalised_forces(mdl, z, theta, zgf=0.0, zgr=0.0):
    """Right-hand sides of 14.30 and 14.31 with the reactions 14.34-14.35 (no damping),
    written from the book's geometry (h, theta angles), not from the K coefficients."""
    h1 = math.hypot(mdl.a1, mdl.b1)
    th1 = math.atan2(mdl.b1, mdl.a1)
    h2 = math.hypot(mdl.a2, mdl.b2)
    th2 = math.atan2(mdl.b2, mdl.a2)
    r_fs, r_rs = mdl.static_loads
    rr = r_rs + mdl.K_r * (z + h1 * math.sin(th1 + theta) - h1 * math.sin(th1) - zgr)
    rf = r_fs + mdl.K_f * (z + h2 * math.sin(th2 - theta) - h2 * math.sin(th2) - zgf)
    fz = mdl.weight - rr - rf  # 14.30
    mth = rf * h2 * math.cos(th2 - theta) - rr * h1 * math.cos(th1 + theta)  # 14.31
    return np.array([fz, mth])


def _fd_stiffness(mdl, zgf=0.0, zgr=0.0, eps=1e-7):
    k = np.empty((2, 2))
    for j, (dz, dth) in enumerate(((eps, 0.0), (0.0, eps))):
        fp = _nonlinear_generalised_forces(mdl, dz, dth, zgf, zgr)
        fm = _nonlinear_generalised_forces(mdl, -dz, -dth, zgf, zgr)
        k[:, j] = -(fp - fm) / (2 * eps)
    return k


def test_stiffness_matrix_is_the_linearisation_of_the_nonlinear_equations():
    k_fd = _fd_stiffness(MODEL)
    assert np.allclose(k_fd, MODEL.stiffness_matrix, rtol=1e-6, atol=1e-3)
    # symmetric in physical coordinates, static-load terms included
    assert MODEL.stiffness_matrix[0, 1] == MODEL.stiffness_matrix[1, 0]
    c = MODEL.coefficients()
    assert np.allclose(
        np.diag([MODEL.mass, MODEL.pitch_inertia]) @ [[c["K3"], c["K4"]], [c["K7"], c["K8"]]],
        k_fd,
        rtol=1e-6,
        atol=1e-3,
    )
    # while the book's coefficient matrix M^-1 K is not symmetric
    assert abs(c["K4"] - c["K7"]) > 0.1 * abs(c["K7"])


def test_k8_ground_input_terms_match_linearisation_about_a_displaced_ground():
    zgf, zgr = 0.03, -0.02
    k_fd = _fd_stiffness(MODEL, zgf, zgr)
    k8 = MODEL.coefficients(z_gf=zgf, z_gr=zgr)["K8"]
    assert k8 * MODEL.pitch_inertia == pytest.approx(k_fd[1, 1], rel=1e-6)
    assert k8 != MODEL.coefficients()["K8"]


def test_static_load_terms_lower_k8():
    c = MODEL.coefficients()
    no_static = (MODEL.K_f * MODEL.a2**2 + MODEL.K_r * MODEL.a1**2) / MODEL.pitch_inertia
    assert c["K8"] < no_static


def test_quadratic_formula_equals_generalised_eigenproblem():
    rng = np.random.default_rng(7)
    kf = rng.uniform(2e5, 3e6, 200)
    kr = rng.uniform(2e5, 5e6, 200)
    nf = ride.natural_frequencies(MODEL, kf, kr)
    assert np.all(nf.stable)
    for i in range(kf.size):
        mdl = dataclasses.replace(MODEL, K_f=kf[i], K_r=kr[i])
        w2 = linalg.eigh(mdl.stiffness_matrix, mdl.mass_matrix, eigvals_only=True)
        assert nf.omega[i] ** 2 == pytest.approx(w2, rel=1e-10)
        # and the non-symmetric M^-1 K route agrees
        w2b = np.sort(
            np.linalg.eigvals(np.linalg.solve(mdl.mass_matrix, mdl.stiffness_matrix)).real
        )
        assert nf.omega[i] ** 2 == pytest.approx(w2b, rel=1e-10)


def test_eigen_modes_give_the_same_ratios_and_nodes():
    w, phi = ride.modes_eigen(MODEL)
    nf = ride.natural_frequencies(MODEL)
    assert w == pytest.approx(nf.omega, rel=1e-10)
    assert phi[0] / phi[1] == pytest.approx(nf.ratio, rel=1e-9)


def test_vectorised_frequencies_equal_scalar_calls_and_shape():
    kf = np.linspace(3e5, 1.5e6, 12).reshape(3, 4)
    nf = ride.natural_frequencies(T, kf, 1.5e6)
    assert nf.frequency.shape == (3, 4, 2)
    one = ride.natural_frequencies(T, float(kf[2, 1]), 1.5e6)
    assert nf.frequency[2, 1] == pytest.approx(one.frequency, rel=1e-14)


def test_frequency_equation_residuals_vanish():
    c = MODEL.coefficients()
    nf = ride.natural_frequencies(MODEL)
    for w2, r in zip(nf.omega**2, nf.ratio):
        # (K3 - w^2) Z + K4 Theta = 0 and K7 Z + (K8 - w^2) Theta = 0 with Theta = 1
        assert abs((c["K3"] - w2) * r + c["K4"]) < 1e-9 * c["K3"]
        assert abs(c["K7"] * r + (c["K8"] - w2)) < 1e-9 * c["K8"]


# ------------------------------------------------------------ mode shapes
def test_mode_shapes_signs_and_nodes():
    nf = ride.natural_frequencies(T)
    n1, n2 = nf.node
    a1, a2 = MODEL.a1, MODEL.a2
    # low mode (1.68 Hz): node between the axles, behind the CG, near the rear axle ->
    # mostly pitch; nose-up pitch goes with the CG rising (z down positive => Z/Theta < 0)
    assert -a1 < n1 < 0
    front, rear = (1 * n1 - a2), (1 * n1 + a1)  # displacement for Theta = 1
    assert abs(front) > 3 * abs(rear)  # the front end moves most
    assert front < 0 < rear  # front up, rear down: opposite phase
    # high mode (2.45 Hz): node ahead of the front axle -> mostly bounce, both axles in
    # phase; the rear axle, further from the node, moves more
    assert n2 > a2
    front2, rear2 = n2 - a2, n2 + a1
    assert front2 > 0 and rear2 > 0 and rear2 > front2


def test_modes_are_mass_orthogonal():
    """phi1' M phi2 = 0  =>  (Z/Theta)_1 (Z/Theta)_2 = -I/m: an independent check of 14.45."""
    r1, r2 = ride.natural_frequencies(T).ratio
    assert r1 * r2 == pytest.approx(-T.pitch_inertia / T.mass, rel=1e-10)


def test_mode_frames_node_is_still_and_amplitude_scaled():
    nf = ride.natural_frequencies(T)
    x = np.array([-MODEL.a1, nf.node[0], 0.0, MODEL.a2])
    fr = ride.mode_frames(T, phase=np.linspace(0, 2 * np.pi, 25), amplitude=0.08, x=x)
    assert fr.displacement.shape == (2, 25, 4)
    assert np.max(np.abs(fr.displacement[0, :, 1])) < 1e-15  # the node does not move
    for j in range(2):
        assert np.max(np.abs(fr.displacement[j])) == pytest.approx(0.08, rel=1e-12)
        # displacement is z - x theta at every frame
        assert fr.displacement[j] == pytest.approx(fr.z[j][:, None] - fr.theta[j][:, None] * x)
    # double exposure: the two extreme frames are mirror images
    de = ride.mode_frames(T, phase=[np.pi / 2, 3 * np.pi / 2], amplitude=0.1)
    assert de.displacement[:, 0] == pytest.approx(-de.displacement[:, 1])
    assert de.theta[0, 0] > 0  # nose-up at phase pi/2
    assert np.allclose(de.rise, -de.displacement)


# ------------------------------------------------------------ unstable pitch
def test_soft_tyres_make_the_pitch_mode_unstable_and_say_so():
    soft = ride.natural_frequencies(T, K_f=np.array([1e3, 7e5]), K_r=np.array([1e3, 1.5e6]))
    assert soft.status.tolist() == ["unstable", "ok"]
    assert np.isnan(soft.frequency[0, 0]) and np.all(np.isfinite(soft.frequency[1]))
    with pytest.raises(PhysicalLimitError):
        ride.modes_eigen(dataclasses.replace(MODEL, K_f=1e3, K_r=1e3))


# ------------------------------------------------------------ frequency response
def test_frequency_response_tends_to_one_at_low_frequency():
    mdl = MODEL.with_damping(5e3, 1e4)
    for u in (1.0, 5.0, 20.0):
        r = ride.frequency_response(mdl, np.array([0.0, 1e-4]), u)
        assert abs(r.bounce[0] - 1) < 1e-12 and abs(r.pitch[0]) < 1e-12
        assert abs(abs(r.bounce[1]) - 1) < 1e-5
    hi = ride.frequency_response(mdl, 100.0, 5.0)
    assert abs(hi.bounce) < 0.05


def test_frequency_response_peaks_near_natural_frequencies():
    mdl = MODEL.with_damping(500.0, 1000.0)  # light damping
    f = np.linspace(0.5, 4.0, 3501)
    nf = ride.natural_frequencies(mdl).frequency
    # at a speed where a ground wave of frequency f1 hits the axles in opposite phase,
    # pitch dominates; the pitch peak sits at the low natural frequency
    u = 2 * MODEL.wheelbase * nf[0]
    r = ride.frequency_response(mdl, f, u)
    assert f[np.argmax(np.abs(r.pitch))] == pytest.approx(nf[0], abs=0.01)


def test_frequency_response_matches_time_domain_steady_state():
    mdl = MODEL.with_damping(6e3, 1.2e4)
    u, lam, amp = 4.0, 2.0, 0.01
    f = u / lam
    prof = lambda x: amp * np.sin(2 * np.pi * x / lam)  # noqa: E731
    resp = ride.ride_response(mdl, u, prof, 40.0, 400.0, initial="zero")
    fr = ride.frequency_response(mdl, f, u)
    tail = resp.t > 30.0
    # complex amplitude of sin(w t) input => response Im(H e^{iwt}) * amp
    w = 2 * np.pi * f
    expect_z = amp * np.imag(fr.bounce * np.exp(1j * w * resp.t[tail]))
    expect_th = amp * np.imag(fr.pitch * np.exp(1j * w * resp.t[tail]))
    assert np.max(np.abs(resp.z[tail] - expect_z)) < 2e-3 * np.max(np.abs(expect_z))
    assert np.max(np.abs(resp.theta[tail] - expect_th)) < 2e-3 * np.max(np.abs(expect_th))


# ------------------------------------------------------------ time response
def test_ride_response_matches_lsim_with_ground_velocity_input():
    mdl = MODEL.with_damping(4e3, 8e3)
    u, fs = 3.0, 200.0
    prof = lambda x: 0.02 * np.sin(2 * np.pi * x / 3.0) + 0.01 * np.sin(2 * np.pi * x / 1.1)  # noqa: E731
    r = ride.ride_response(mdl, u, prof, 8.0, fs)
    a, b0, b1 = mdl.state_space()
    x = u * r.t
    xr = x - mdl.wheelbase

    def d(xx):
        return (
            0.02 * 2 * np.pi / 3.0 * np.cos(2 * np.pi * xx / 3.0)
            + 0.01 * 2 * np.pi / 1.1 * np.cos(2 * np.pi * xx / 1.1)
        ) * u

    U = np.stack([prof(x), prof(xr), d(x), d(xr)], axis=1)
    x0 = np.zeros(4)
    x0[:2] = np.linalg.solve(mdl.stiffness_matrix, mdl.ground_stiffness_matrix @ U[0, :2])
    _, _, xs = signal.lsim((a, np.hstack([b0, b1]), np.eye(4), np.zeros((4, 4))), U, r.t, X0=x0)
    assert np.max(np.abs(xs[:, 0] - r.z)) < 1e-4 * np.max(np.abs(r.z))
    assert np.max(np.abs(xs[:, 1] - r.theta)) < 1e-4 * np.max(np.abs(r.theta))


def test_rear_input_is_front_input_delayed_by_wheelbase_over_speed():
    u, fs = 2.675, 100.0  # L/u = 1 s = 100 samples
    prof = lambda x: 0.05 * np.exp(-(((x - 3.0) / 0.3) ** 2))  # noqa: E731
    r = ride.ride_response(MODEL.with_damping(4e3, 8e3), u, prof, 6.0, fs)
    assert r.z_gr[100:] == pytest.approx(r.z_gf[:-100], abs=1e-15)
    # nothing moves before the bump reaches the front tyre (x = 3 - 5 widths at t ~ 0.56 s),
    # then the front tyre's input drives the response for a full L/u before the rear's does
    before = r.t < 0.4
    assert np.max(np.abs(r.z[before])) < 1e-8
    t_in_front = r.t[np.argmax(r.z_gf > 0.01 * 0.05)]
    t_in_rear = r.t[np.argmax(r.z_gr > 0.01 * 0.05)]
    assert t_in_rear - t_in_front == pytest.approx(1.0, abs=0.011)
    moving = np.abs(r.front_axle) > 1e-4
    assert r.t[np.argmax(moving)] < t_in_rear


def test_step_settles_to_new_static_height_exactly_for_piecewise_linear_profile():
    prof = (np.array([-5.0, 4.0, 4.01, 60.0]), np.array([0.0, 0.0, -0.04, -0.04]))
    r = ride.ride_response(MODEL.with_damping(1e4, 2e4), 2.0, prof, 25.0, 200.0, x0=0.0)
    assert r.z[0] == 0.0 and r.theta[0] == 0.0
    assert r.z[-1] == pytest.approx(-0.04, abs=1e-5)
    assert abs(r.theta[-1]) < 1e-5
    assert r.method == "exact"


def test_undamped_response_conserves_energy_after_the_bump():
    prof = lambda x: np.where((x > 1.0) & (x < 1.2), -0.02, 0.0)  # noqa: E731
    r = ride.ride_response(MODEL, 2.0, prof, 20.0, 500.0)
    k, m = MODEL.stiffness_matrix, MODEL.mass_matrix
    after = r.t > 5.0
    q = np.stack([r.z, r.theta])[:, after]
    qd = np.stack([r.z_dot, r.theta_dot])[:, after]
    e = 0.5 * np.einsum("it,ij,jt->t", qd, m, qd) + 0.5 * np.einsum("it,ij,jt->t", q, k, q)
    assert e.max() - e.min() < 1e-9 * e.mean()


def test_accelerations_are_derivatives_of_velocities():
    prof = lambda x: 0.02 * np.sin(2 * np.pi * x / 4.0)  # noqa: E731
    r = ride.ride_response(MODEL.with_damping(4e3, 8e3), 3.0, prof, 10.0, 1000.0)
    num = np.gradient(r.z_dot, r.t)
    assert np.max(np.abs(num[5:-5] - r.z_ddot[5:-5])) < 2e-3 * np.max(np.abs(r.z_ddot))


def test_parametric_k8_terms_are_second_order_small():
    mdl = MODEL.with_damping(4e3, 8e3)
    rel = []
    for amp in (0.02, 0.002):
        prof = lambda x, a=amp: a * np.sin(2 * np.pi * x / 3.0)  # noqa: E731
        lti = ride.ride_response(mdl, 3.0, prof, 10.0, 200.0)
        par = ride.ride_response(mdl, 3.0, prof, 10.0, 200.0, parametric=True)
        assert par.method.startswith("rk4")
        rel.append(np.max(np.abs(par.theta - lti.theta)) / np.max(np.abs(lti.theta)))
    assert rel[0] > 1e-4  # they do change the answer
    assert rel[0] / rel[1] == pytest.approx(10.0, rel=0.05)  # in proportion to amplitude
    # with the CG level with the axle centres the parametric terms vanish
    flat = dataclasses.replace(mdl, cg_height=0.0, front_drop=0.0)
    prof = lambda x: 0.02 * np.sin(2 * np.pi * x / 3.0)  # noqa: E731
    a = ride.ride_response(flat, 3.0, prof, 10.0, 200.0)
    b = ride.ride_response(flat, 3.0, prof, 10.0, 200.0, parametric=True)
    assert np.max(np.abs(a.theta - b.theta)) < 1e-6 * np.max(np.abs(a.theta))


def test_sampled_profile_default_start_puts_both_tyres_on_it():
    xs = np.linspace(0.0, 50.0, 501)
    zs = 0.01 * np.sin(xs)
    r = ride.ride_response(T, 2.0, (xs, zs), 10.0, 100.0)
    assert r.z_gr[0] == pytest.approx(zs[0], abs=1e-15)


def test_modal_recursion_equals_plain_loop_and_falls_back_when_defective():
    rng = np.random.default_rng(3)
    a, _, _ = MODEL.with_damping(4e3, 8e3).state_space()
    ad = linalg.expm(a / 200.0)
    forcing = rng.normal(size=(500, 4))
    x0 = rng.normal(size=4)
    loop = np.empty((501, 4))
    loop[0] = x0
    for k in range(500):
        loop[k + 1] = ad @ loop[k] + forcing[k]
    assert ride_forced._recur(ad, x0, forcing) == pytest.approx(loop, rel=1e-9, abs=1e-12)
    jordan = np.array([[0.9, 1.0, 0, 0], [0, 0.9, 0, 0], [0, 0, 0.5, 0], [0, 0, 0, 0.2]])
    loop[0] = x0
    for k in range(500):
        loop[k + 1] = jordan @ loop[k] + forcing[k]
    assert ride_forced._recur(jordan, x0, forcing) == pytest.approx(loop, rel=1e-12, abs=1e-12)


def test_mode_frames_by_time_use_each_modes_own_frequency():
    nf = ride.natural_frequencies(T)
    tt = np.linspace(0.0, 2.0, 201)
    fr = ride.mode_frames(T, t=tt, amplitude=0.05)
    assert fr.phase.shape == (2, 201) and fr.displacement.shape == (2, 201, 3)
    for j in range(2):
        # the displacement repeats after one period of mode j
        period = 1.0 / nf.frequency[j]
        shifted = ride.mode_frames(T, t=tt + period, amplitude=0.05)
        assert shifted.displacement[j] == pytest.approx(fr.displacement[j], abs=1e-12)
    # phase-based and time-based frames agree at phase = omega t
    ph = ride.mode_frames(T, phase=nf.omega[1] * tt, amplitude=0.05)
    assert ph.displacement[1] == pytest.approx(fr.displacement[1], abs=1e-15)


# ------------------------------------------------------------ result vocabulary and plots
def _agg():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def test_natural_modes_status_ok_and_short_repr():
    nf = ride.natural_frequencies(T)
    assert nf.status == "ok" and nf.ok is True and bool(nf.stable)
    assert nf.raise_for_status() is nf
    soft = ride.natural_frequencies(T, K_f=np.array([1e3, 7e5]), K_r=np.array([1e3, 1.5e6]))
    assert soft.ok.tolist() == [False, True] and soft.stable.tolist() == [False, True]
    with pytest.raises(PhysicalLimitError, match="omega"):
        soft.raise_for_status()
    for obj in (nf, ride.tire_spring_rates(T), ride.road_lope_speeds(T), ride.mode_frames(T)):
        text = repr(obj)
        assert "\n" not in text and len(text) < 250, text
        assert "<table>" in obj._repr_html_()
    assert repr(nf).startswith("NaturalModes(status='ok', f1=1.678 Hz, f2=2.451 Hz")


def test_natural_modes_plot_shapes_follow_z_minus_x_theta():
    plt = _agg()
    nf = ride.natural_frequencies(T)
    fig, ax = plt.subplots()
    lines = nf.plot(ax, amplitude=0.1)
    assert "(m)" in ax.get_xlabel() and "(m" in ax.get_ylabel()
    low = lines[1]  # mode 1 at phase pi/2
    x, y = low.get_xdata(), low.get_ydata()
    # a rigid line through the node: rise proportional to (x - node)
    assert y == pytest.approx((x - nf.node[0]) * (y[-1] / (x[-1] - nf.node[0])), abs=1e-12)
    assert np.max(np.abs(y[[0, -1]])) == pytest.approx(0.1)
    plt.close(fig)
    sketches = nf.plot(tractor=T)
    assert len(sketches) == 2
    plt.close("all")
    assert [s[1:] for s in nf.shapes] == [(float(r), 1.0) for r in nf.ratio]
    soft = ride.natural_frequencies(T, K_f=1e3, K_r=1e3)
    with pytest.raises(PhysicalLimitError):
        soft.plot()


def test_response_plots_return_artists_with_units():
    plt = _agg()
    mdl = MODEL.with_damping(4e3, 8e3)
    freq = np.linspace(0.2, 4.0, 50)
    fr = ride.frequency_response(mdl, freq, 5.0)
    lines = fr.plot()
    assert np.array_equal(lines[0].get_xdata(), freq)
    assert np.array_equal(lines[0].get_ydata(), np.abs(fr.bounce))
    assert "(Hz)" in lines[0].axes.get_xlabel() and "m/m" in lines[0].axes.get_ylabel()
    by_speed = ride.frequency_response(mdl, 1.5, np.linspace(1.0, 10.0, 20)).plot()
    assert "(m/s)" in by_speed[0].axes.get_xlabel()
    with pytest.raises(InputError):
        ride.frequency_response(mdl, freq[:, None], np.array([2.0, 5.0])).plot()

    def step(x):
        return np.where(x > 3.0, -0.05, 0.0)

    r = ride.ride_response(mdl, 2.0, step, 5.0, 100.0)
    lines = r.plot()
    assert len(lines) == 4
    assert lines[0].get_ydata() == pytest.approx(-r.z * 1e3)
    assert lines[3].get_ydata() == pytest.approx(np.degrees(r.theta))
    for ln in (lines[0], lines[3]):
        assert "(mm)" in ln.axes.get_ylabel() or "(deg)" in ln.axes.get_ylabel()
    assert "(s)" in lines[3].axes.get_xlabel()
    frames = ride.mode_frames(T, phase=[0.0, 1.0])
    assert len(frames.plot()) == 4
    plt.close("all")


def test_ride_reexports_both_modules():
    from tractorlib import bounce_pitch

    for module in (bounce_pitch, ride_forced):
        for name in module.__all__:
            assert getattr(ride, name) is getattr(module, name), name
