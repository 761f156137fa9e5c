"""Static force analysis and operating point (sections 14.4-14.5): unit tests.

Independent checks: balances recomputed here from the result fields, the tyre relations
recomputed with :mod:`tractorlib.traction`, the drive line from the engine curve, and the
per-point fsolve baseline of ``benchmarks/solver.py``.
"""

import dataclasses
import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest

from tractorlib import load_tractor, traction
from tractorlib.errors import (
    EngineTorqueLimitError,
    InputError,
    PhysicalLimitError,
    StabilityLimitError,
    TractionLimitError,
)
from tractorlib.statics import (
    BrakingRequiredError,
    axle_reactions,
    max_drawbar_pull,
    operating_point,
    solve_forces,
    stability_limited_pull,
    traction_check,
)
from tractorlib.traction import BIAS, PowerLawDeflection

A15 = math.radians(15)
CI = 1750e3


@pytest.fixture(scope="module")
def t():
    return load_tractor()


@pytest.fixture(scope="module")
def t4(t):
    return t.four_wheel_drive()


def _baseline():
    path = Path(__file__).resolve().parent.parent / "benchmarks" / "solver.py"
    spec = importlib.util.spec_from_file_location("benchmark_solver", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


# ------------------------------------------------------------------ closed forms
def test_closed_form_balances(t):
    """Vertical balance and the moment about the rear contact point, recomputed here
    with the reactions at e_i = rho_i r_i ahead of the wheel centres."""
    rho_r, rho_f = 0.05, 0.04
    pull, beta = 25e3, math.radians(5)
    r = axle_reactions(t, pull, beta, A15, rho_r, rho_f)
    P = pull / math.cos(A15)
    W = t.weight
    assert r.R_f + r.R_r == pytest.approx(W * math.cos(beta) + P * math.sin(A15), rel=1e-14)
    # moment about the ground point below the rear-axle centre, counter-clockwise positive
    x_rf, x_rr = t.wheelbase + rho_f * t.r_f, rho_r * t.r_r
    hitch_x, hitch_z = -t.hitch.behind, t.r_r - t.hitch.below
    m = (
        r.R_f * x_rf
        + r.R_r * x_rr
        - W * math.cos(beta) * t.cg_ahead
        + W * math.sin(beta) * (t.r_r + t.cg_height)
        + hitch_x * (-P * math.sin(A15))
        - hitch_z * (-P * math.cos(A15))
    )
    assert abs(m) < 1e-9 * W * t.wheelbase


def test_weight_transfer_fields(t):
    base = axle_reactions(t, 0.0, drawbar_angle=A15, rear_resistance_ratio=0.0325)
    r = axle_reactions(t, 40e3, drawbar_angle=A15, rear_resistance_ratio=0.0325)
    assert r.R_f == pytest.approx(base.R_f - r.transfer_front, rel=1e-13)
    assert r.R_r == pytest.approx(base.R_r + r.transfer_rear, rel=1e-13)
    assert r.y_f == pytest.approx(r.y_r + r.L1 * math.sin(A15))
    assert r.P == pytest.approx(40e3 / math.cos(A15))


def test_zero_pull_gives_static_split(t):
    r = axle_reactions(t, 0.0)
    Rfs, Rrs = t.static_axle_loads
    assert r.R_f == pytest.approx(Rfs, rel=1e-13) and r.R_r == pytest.approx(Rrs, rel=1e-13)


def test_closed_form_broadcasts(t):
    pulls = np.linspace(0, 50e3, 6)[:, None]
    slopes = np.radians([-5.0, 0.0, 5.0, 10.0])[None, :]
    r = axle_reactions(t, pulls, slopes, A15, 0.0325)
    assert r.R_f.shape == (6, 4) and r.status.shape == (6, 4)
    one = axle_reactions(t, float(pulls[3, 0]), float(slopes[0, 2]), A15, 0.0325)
    assert r.R_f[3, 2] == pytest.approx(one.R_f, rel=1e-14)
    # more pull unloads the front; uphill unloads the front
    assert np.all(np.diff(r.R_f, axis=0) < 0) and np.all(np.diff(r.R_f, axis=1) < 0)


def test_front_lift_scalar_raises_and_array_reports(t):
    lim = stability_limited_pull(t, drawbar_angle=A15, rear_resistance_ratio=0.0325)
    below = axle_reactions(
        t, lim.pull * (1 - 1e-6), drawbar_angle=A15, rear_resistance_ratio=0.0325
    )
    assert 0 < below.R_f < 1e-5 * t.weight
    with pytest.raises(StabilityLimitError):
        axle_reactions(t, lim.pull * (1 + 1e-6), drawbar_angle=A15, rear_resistance_ratio=0.0325)
    arr = axle_reactions(
        t, [0.5 * lim.pull, 1.5 * lim.pull], drawbar_angle=A15, rear_resistance_ratio=0.0325
    )
    assert arr.status.tolist() == ["ok", "front_lift"]
    assert np.isnan(arr.R_f[1]) and np.isnan(arr.R_r[1]) and arr.R_f[0] > 0


def test_stability_limit_matches_closed_form_zero(t):
    slopes = np.radians([0.0, 5.0, 10.0])
    lim = stability_limited_pull(t, slopes, A15, 0.05)
    r = axle_reactions(t, lim.pull * (1 - 1e-9), slopes, A15, 0.05)
    assert np.all(np.abs(r.R_f) < 1e-7 * t.weight)
    assert lim.P_s == pytest.approx(lim.pull / math.cos(A15))


def test_stability_limit_never_reached_and_always_lifted(t):
    # drawbar force through point C: y_r <= 0 -> the pull never lifts the front
    hitch = dataclasses.replace(t.hitch, behind=0.5, below=t.r_r - 1e-3)
    tt = t.replace(hitch=hitch)
    assert stability_limited_pull(tt, drawbar_angle=-math.radians(30)).pull == math.inf
    # a slope steep enough to unload the front axle with no pull at all
    steep = t.replace(cg_ahead=0.2, cg_height=1.0)
    with pytest.raises(StabilityLimitError):
        stability_limited_pull(steep, slope=math.radians(40))


# ------------------------------------------------------------- simultaneous solution
def _check_tyres(sol, tractor, ci_f, ci_r):
    """Recompute every tyre relation of eq. 14.20 with tractorlib.traction."""
    for axle, R, s, TF, F, Bn, ci in (
        (tractor.front, sol.R_f, sol.s_f, sol.TF_f, sol.F_f, sol.Bn_f, ci_f),
        (tractor.rear, sol.R_r, sol.s_r, sol.TF_r, sol.F_r, sol.Bn_r, ci_r),
    ):
        tire = axle.tire
        Wt = R / axle.tires
        bn = traction.mobility_number(
            ci,
            tire.section_width,
            tire.overall_diameter,
            Wt,
            tire.deflection(Wt),
            tire.section_height,
        )
        assert Bn == pytest.approx(bn, rel=1e-12)
        co = tire.coefficients
        assert TF == pytest.approx(traction.motion_resistance_ratio(bn, s, co) * R, rel=1e-12)
        if axle.driven:
            assert F == pytest.approx(traction.gross_traction_ratio(bn, s, co) * R, rel=1e-12)
        else:
            assert F == 0.0 and s == 0.0


def _balances(sol, tractor, pull, beta, alpha):
    W, P = tractor.weight, pull / math.cos(alpha)
    vert = sol.R_f + sol.R_r - W * math.cos(beta) - P * math.sin(alpha)
    horiz = sol.F_f + sol.F_r - sol.TF_f - sol.TF_r - W * math.sin(beta) - pull
    e_f, e_r = sol.TF_f / sol.R_f * tractor.r_f, sol.TF_r / sol.R_r * tractor.r_r
    # true force system: R_i at e_i ahead of the wheel centre, TF_i and F_i at the ground;
    # moments about the rear contact point below the axle centre
    mom = (
        sol.R_f * (tractor.wheelbase + e_f)
        + sol.R_r * e_r
        - W * math.cos(beta) * tractor.cg_ahead
        + W * math.sin(beta) * (tractor.r_r + tractor.cg_height)
        + P * math.sin(alpha) * tractor.hitch.behind
        + P * math.cos(alpha) * (tractor.r_r - tractor.hitch.below)
    )
    return vert / W, horiz / W, mom / (W * tractor.wheelbase)


@pytest.mark.parametrize("four", [False, True])
@pytest.mark.parametrize(
    "pull,beta", [(0.0, 0.0), (30e3, 0.0), (30e3, math.radians(10)), (60e3, math.radians(-5))]
)
def test_full_solution_satisfies_every_equation(t, four, pull, beta):
    tt = t.four_wheel_drive() if four else t
    sol = solve_forces(tt, pull, beta, A15, cone_index=CI, cone_index_front=1.3 * CI)
    assert sol.status == "ok"
    _check_tyres(sol, tt, 1.3 * CI, CI)
    assert max(abs(x) for x in _balances(sol, tt, pull, beta, A15)) < 1e-12
    assert sol.residual < 1e-12
    if four:
        k = tt.drivetrain.front_to_rear_ratio * tt.r_r / tt.r_f
        assert sol.s_f == pytest.approx(1 - k * (1 - sol.s_r), abs=1e-15)


def test_closed_form_agrees_with_full_solution(t4):
    sol = solve_forces(t4, 30e3, drawbar_angle=A15)
    r = axle_reactions(
        t4,
        30e3,
        drawbar_angle=A15,
        rear_resistance_ratio=sol.rho_r,
        front_resistance_ratio=sol.rho_f,
    )
    assert r.R_f == pytest.approx(sol.R_f, rel=1e-12)
    assert r.R_r == pytest.approx(sol.R_r, rel=1e-12)


def test_vectorised_equals_pointwise(t4):
    pulls = np.array([0.0, 10e3, 30e3, 70e3, 100e3])
    slopes = np.radians([0.0, 3.0, -3.0, 6.0, 0.0])
    vec = solve_forces(t4, pulls, slopes, A15)
    for i in range(pulls.size):
        one = solve_forces(t4, pulls[i], slopes[i], A15)
        for name in ("R_f", "R_r", "TF_f", "TF_r", "F_f", "F_r", "s_f", "s_r"):
            assert getattr(vec, name)[i] == pytest.approx(getattr(one, name), rel=1e-12, abs=1e-12)


def test_two_dimensional_grid_with_failed_points(t):
    """A pull x slope grid that includes traction-limited and braking points (the
    bracketed fallback path) equals point-by-point solutions."""
    pulls = np.array([0.0, 30e3, 95e3, 150e3])[:, None]
    slopes = np.radians([-15.0, 0.0, 8.0])[None, :]
    grid = solve_forces(t, pulls, slopes, A15, cone_index=[[1200e3, 1750e3, 2500e3]])
    assert grid.status.shape == (4, 3)
    assert {"ok", "traction", "braking"} <= set(grid.status.ravel().tolist())
    for i in range(4):
        for j in range(3):
            one = solve_forces(
                t, pulls[i, 0], slopes[0, j], A15, cone_index=[1200e3, 1750e3, 2500e3][j]
            )
            assert grid.status[i, j] == one.status
            if one.status == "ok":
                assert grid.s_r[i, j] == pytest.approx(one.s_r, rel=1e-10)
                assert grid.R_f[i, j] == pytest.approx(one.R_f, rel=1e-10)


def test_fixed_ratio_mode_matches_traction_check(t):
    tr = t.with_hitch("raised")
    lim = stability_limited_pull(tr, drawbar_angle=A15, rear_resistance_ratio=0.0325)
    pulls = np.array([0.3, 0.7, 1.0]) * lim.pull
    chk = traction_check(tr, pulls, drawbar_angle=A15)
    sol = solve_forces(
        tr, pulls, drawbar_angle=A15, rear_resistance_ratio=0.0325, front_resistance_ratio=0.0
    )
    np.testing.assert_allclose(sol.s_r, chk.slip, rtol=1e-10)
    np.testing.assert_allclose(sol.mu_g_r, chk.mu_required, rtol=1e-12)
    assert np.all(sol.rho_r == 0.0325)


def test_traction_check_insufficient(t):
    chk = traction_check(t, [50e3, 145e3], drawbar_angle=A15)
    assert chk.sufficient.tolist() == [True, False]
    assert chk.status.tolist() == ["ok", "traction"]
    assert np.isnan(chk.slip[1]) and chk.mu_required[1] > chk.mu_max[1]


def test_generic_deflection_law_path(t):
    """A law that is not exactly PowerLawDeflection goes through its own ``deflection``
    and ``spring_rate`` (d(delta)/dW = 1/spring_rate, no finite differences); same law,
    same answer (tests/test_tyre_model.py does the same with a user's own class)."""

    class SameLaw(PowerLawDeflection):
        pass

    def swap(axle):
        law = axle.tire.deflection_law
        new = SameLaw(law.reference_deflection, law.reference_load, law.exponent)
        return dataclasses.replace(axle, tire=dataclasses.replace(axle.tire, deflection_law=new))

    tg = t.replace(front=swap(t.front), rear=swap(t.rear)).four_wheel_drive()
    a = solve_forces(t.four_wheel_drive(), 30e3, drawbar_angle=A15)
    b = solve_forces(tg, 30e3, drawbar_angle=A15)
    for name in ("R_f", "F_f", "F_r", "s_r"):
        assert getattr(b, name) == pytest.approx(getattr(a, name), rel=1e-12)
    assert b.residual < 1e-12


def test_bias_tyres_use_bias_coefficients(t):
    def bias(axle):
        return dataclasses.replace(axle, tire=dataclasses.replace(axle.tire, construction="bias"))

    tb = t.replace(front=bias(t.front), rear=bias(t.rear))
    sol = solve_forces(tb, 30e3, drawbar_angle=A15)
    assert sol.mu_g_r == pytest.approx(
        traction.gross_traction_ratio(sol.Bn_r, sol.s_r, BIAS), rel=1e-12
    )
    assert sol.rho_f == pytest.approx(
        traction.motion_resistance_ratio(sol.Bn_f, 0.0, BIAS), rel=1e-12
    )
    radial = solve_forces(t, 30e3, drawbar_angle=A15)
    assert sol.s_r > radial.s_r  # bias tyres slip more for the same pull


def test_softer_soil_more_slip(t):
    sol = solve_forces(t, 30e3, drawbar_angle=A15, cone_index=[600e3, 1200e3, 1750e3])
    assert np.all(np.diff(sol.s_r) < 0) and np.all(np.diff(sol.TF_r) < 0)


def test_fsolve_baseline_agrees(t, t4):
    base = _baseline()
    for tt in (t, t4):
        for pull in (0.0, 30e3, 60e3):
            b = base.baseline_point(tt, pull)
            op = operating_point(tt, pull, base.GEAR, drawbar_angle=base.ALPHA, cone_index=base.CI)
            for key, val in b.items():
                scale = (
                    tt.weight
                    if key in ("R_f", "R_r", "TF_f", "TF_r", "F_f", "F_r")
                    else max(abs(val), 1e-3)
                )
                assert abs(getattr(op, key) - val) <= 1e-8 * scale, (key, pull)


# ------------------------------------------------------------ statuses and limits
def test_traction_status_and_error(t):
    sol = solve_forces(t, [30e3, 150e3], drawbar_angle=A15)
    assert sol.status.tolist() == ["ok", "traction"]
    assert all(np.isnan(getattr(sol, f)[1]) for f in ("R_f", "R_r", "F_r", "s_r", "TF_r"))
    assert not np.isnan(sol.R_f[0])
    with pytest.raises(TractionLimitError):
        solve_forces(t, 150e3, drawbar_angle=A15).raise_for_status()


def test_front_lift_status_in_full_solution(t):
    tr = t.with_hitch("raised")
    lim = max_drawbar_pull(tr, 3, drawbar_angle=A15)
    assert lim.governing == "stability"
    sol = solve_forces(
        tr, [lim.stability * (1 - 1e-6), lim.stability * (1 + 1e-6)], drawbar_angle=A15
    )
    assert sol.status.tolist() == ["ok", "front_lift"]
    assert 0 <= sol.R_f[0] < 1e-4 * t.weight
    with pytest.raises(StabilityLimitError):
        solve_forces(tr, lim.stability * 1.01, drawbar_angle=A15).raise_for_status()


def test_braking_status(t):
    sol = solve_forces(t, 0.0, slope=math.radians(-20))
    assert sol.status == "braking" and math.isnan(sol.s_r)
    with pytest.raises(BrakingRequiredError) as err:
        sol.raise_for_status()
    assert isinstance(err.value, PhysicalLimitError)


def test_torque_status_keeps_request(t):
    op = operating_point(t, [10e3, 70e3], 15, drawbar_angle=A15)
    assert op.status.tolist() == ["ok", "torque"]
    assert op.engine_torque[1] > t.drivetrain.engine.max_torque
    assert np.isnan(op.travel_speed[1]) and np.isnan(op.engine_speed[1])
    assert not np.isnan(op.F_r[1])  # the forces themselves are valid
    with pytest.raises(EngineTorqueLimitError):
        operating_point(t, 70e3, 15, drawbar_angle=A15).raise_for_status()
    assert operating_point(t, 10e3, 15, drawbar_angle=A15).raise_for_status().ok


def test_nan_only_with_status(t):
    op = operating_point(
        t, np.linspace(0, 200e3, 101), 10, drawbar_angle=A15, slope=math.radians(2)
    )
    fields = (
        "R_f",
        "R_r",
        "F_r",
        "s_r",
        "engine_speed",
        "travel_speed",
        "drawbar_power",
        "tractive_efficiency",
    )
    nan_any = np.zeros(101, bool)
    for f in fields:
        nan_any |= np.isnan(getattr(op, f))
    assert np.all(op.status[nan_any] != "ok")
    assert np.all(~nan_any[op.status == "ok"])
    assert {"ok", "traction"} <= set(op.status.tolist())


def test_operating_point_drive_line(t4):
    op = operating_point(t4, 30e3, 7, drawbar_angle=A15)
    dt = t4.drivetrain
    G_r, G_f = dt.ratio(7), dt.ratio(7) * dt.front_to_rear_ratio
    Te = (op.F_f * t4.r_f / G_f + op.F_r * t4.r_r / G_r) / dt.efficiency
    assert op.engine_torque == pytest.approx(Te, rel=1e-14)
    assert dt.engine.torque(op.engine_speed) == pytest.approx(Te, rel=1e-12)
    assert op.axle_speed_r == pytest.approx(op.engine_speed / G_r)
    assert op.axle_speed_f == pytest.approx(op.engine_speed / G_f)
    # both axles travel at the same ground speed (14.25)
    v_f = t4.r_f * op.axle_speed_f * (1 - op.s_f)
    assert op.travel_speed == pytest.approx(v_f, rel=1e-12)
    assert op.axle_power == pytest.approx(dt.efficiency * op.engine_power)
    # axle power = sum of axle torque x axle speed with T_i = F_i r_i
    assert op.axle_power == pytest.approx(
        op.F_f * t4.r_f * op.axle_speed_f + op.F_r * t4.r_r * op.axle_speed_r
    )
    assert op.drawbar_power == pytest.approx(30e3 * op.travel_speed)
    assert op.tractive_efficiency == pytest.approx(op.drawbar_power / op.axle_power)
    assert op.power_delivery_efficiency == pytest.approx(op.drawbar_power / op.engine_power)
    assert 0 < op.power_delivery_efficiency < op.tractive_efficiency < 1


def test_sweep_boundary_matches_traction_limit(t4):
    lim = max_drawbar_pull(t4, 3, drawbar_angle=A15)
    assert lim.governing == "traction" and lim.stability == math.inf
    sol = solve_forces(
        t4, [lim.traction * (1 - 1e-6), lim.traction * (1 + 1e-6)], drawbar_angle=A15
    )
    assert sol.status.tolist() == ["ok", "traction"]
    assert lim.slip_at_max == pytest.approx(sol.s_r[0], abs=2e-3)


def test_power_limit(t):
    lim = max_drawbar_pull(t, 15, drawbar_angle=A15)
    assert lim.governing == "power" and lim.max_pull == lim.power < lim.traction
    op = operating_point(t, [lim.power * (1 - 1e-6), lim.power * (1 + 1e-6)], 15, drawbar_angle=A15)
    assert op.status.tolist() == ["ok", "stall"]
    engine = t.drivetrain.engine
    assert op.engine_torque[0] == pytest.approx(engine.max_running_torque, rel=1e-5)
    assert op.engine_speed[0] == pytest.approx(engine.lowest_speed, rel=1e-5)


def test_four_wheel_drive_beats_two(t, t4):
    a = max_drawbar_pull(t, 7, drawbar_angle=A15)
    b = max_drawbar_pull(t4, 7, drawbar_angle=A15)
    assert b.traction > a.traction
    s2 = solve_forces(t, 30e3, drawbar_angle=A15)
    s4 = solve_forces(t4, 30e3, drawbar_angle=A15)
    assert s4.s_r < s2.s_r and s4.F_f > 0 == s2.F_f


# ------------------------------------------------------------------ .plot() of the sweeps
@pytest.fixture
def plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    yield plt
    plt.close("all")


def _ydata(line):
    return np.asarray(line.get_ydata(), dtype=float)


def _span(patch):
    """x range (data units) of an axvspan: a Rectangle since matplotlib 3.9."""
    return patch.get_x(), patch.get_x() + patch.get_width()


def test_axle_reactions_plot_gap_and_limit(t, plt):
    pulls = np.linspace(0.0, 160e3, 33)
    r = axle_reactions(t, pulls, drawbar_angle=A15, rear_resistance_ratio=0.0325)
    assert r.drawbar_pull == pytest.approx(pulls, abs=1e-6)
    art = r.plot()
    front, rear = art[:2]
    ax = front.axes
    assert ax.get_xlabel() == "drawbar pull P cos(alpha) (kN)"
    assert ax.get_ylabel() == "R_f, R_r (kN)"
    ok = r.status == "ok"
    assert (~ok).any() and set(r.status[~ok]) == {"front_lift"}
    np.testing.assert_allclose(_ydata(front)[ok], r.R_f[ok] / 1e3)
    np.testing.assert_allclose(front.get_xdata(), pulls / 1e3)
    assert np.isnan(_ydata(front)[~ok]).all() and np.isnan(_ydata(rear)[~ok]).all()
    labels = [x.get_text() for x in ax.get_legend().get_texts()]
    assert labels[-1] == "front wheels lift (stability, eq. 14.21)"
    # the shading starts at the last solvable pull, below the exact limit of eq. 14.21
    limit = stability_limited_pull(t, drawbar_angle=A15, rear_resistance_ratio=0.0325).pull
    x0 = _span(art[2])[0]
    last_ok = pulls[ok][-1]
    assert x0 == pytest.approx(last_ok / 1e3) and last_ok <= limit < last_ok + 5e3


def test_operating_point_plot_panels_units_and_limits(t, plt):
    pulls = np.linspace(2e3, 120e3, 60)
    op = operating_point(t.four_wheel_drive(), pulls, 12, drawbar_angle=A15)
    assert {"ok", "stall", "torque", "traction"} <= set(op.status)
    art = op.plot()
    axes = list({a.axes: None for a in art})
    units = [a.get_ylabel().rsplit("(", 1)[1] for a in axes]
    assert units == ["kN)", "%)", "km/h)"]
    assert axes[-1].get_xlabel().endswith("(kN)")
    speed = next(a for a in art if a.get_label() == "travel speed, eq. 14.25")
    ok = op.status == "ok"
    np.testing.assert_allclose(_ydata(speed)[ok], op.travel_speed[ok] * 3.6)
    assert np.isnan(_ydata(speed)[~ok]).all()
    # forces are kept at "stall"/"torque" points (the request), but drawn as gaps all the same
    rf = art[0]
    engine_limited = np.isin(op.status, ["stall", "torque"])
    assert np.isfinite(op.R_f[engine_limited]).all()
    assert np.isnan(_ydata(rf)[engine_limited]).all()
    labels = [x.get_text() for x in axes[0].get_legend().get_texts()]
    assert "engine below its lowest running speed (stalls)" in labels
    assert "engine torque exceeded (power, eq. 14.23)" in labels
    assert "traction exhausted (eq. 14.22)" in labels
    # the three shaded limits (stall, torque, traction, in that order) meet without overlapping
    spans = [_span(a) for a in art if a.axes is axes[0] and hasattr(a, "get_width")]
    assert len(spans) == 3
    for (a0, a1), (b0, b1) in zip(spans, spans[1:]):
        assert a0 < a1 < b1 and a1 == pytest.approx(b0)
    assert spans[-1][1] == pytest.approx(120.0)


def test_force_solution_plot_chosen_fields_and_axes(t, plt):
    sol = solve_forces(t, np.linspace(0.0, 60e3, 7), drawbar_angle=A15)
    fig, (a1, a2) = plt.subplots(2, 1)
    art = sol.plot(y=("F_r", "TF_r", "s_r"), ax=(a1, a2))
    assert [a.axes for a in art] == [a1, a1, a2]
    assert a2.get_ylabel() == "rear slip s_r (%)"
    np.testing.assert_allclose(_ydata(art[2]), sol.s_r * 100)
    with pytest.raises(InputError, match="2 (matplotlib )?Axes"):
        sol.plot(y=("F_r", "s_r"), ax=a1)


def test_slope_sweep_plot(t, plt):
    slopes = np.radians(np.linspace(0.0, 20.0, 11))
    ps = stability_limited_pull(t, slope=slopes, drawbar_angle=A15, rear_resistance_ratio=0.0325)
    (line,) = ps.plot(x=("slope", slopes))
    assert line.axes.get_xlabel() == "slope beta (deg)"
    np.testing.assert_allclose(line.get_xdata(), np.linspace(0.0, 20.0, 11))
    np.testing.assert_allclose(_ydata(line), ps.pull / 1e3)
    op = operating_point(t, 30e3, 7, slope=slopes, drawbar_angle=A15)
    with pytest.raises(InputError, match="constant"):
        op.plot()  # the pull does not vary: name the swept input
    assert len(op.plot(x=("slope", slopes))) >= 4


def test_scalar_result_plot_says_it_needs_a_sweep(t, plt):
    for res in (
        axle_reactions(t, 30e3),
        solve_forces(t, 30e3, drawbar_angle=A15),
        operating_point(t, 30e3, 7, drawbar_angle=A15),
    ):
        with pytest.raises(InputError, match="1-D array sweep.*free_body_diagram"):
            res.plot()
    grid = axle_reactions(t, np.zeros((2, 2)))
    with pytest.raises(InputError, match=r"shape \(2, 2\)"):
        grid.plot()
