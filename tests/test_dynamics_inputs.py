"""The simulations of section 14.3 under hostile input (docs/DECISIONS.md#input-policy).

Every public function, method and constructor of ``dynamics``, ``planar``, ``simulation``,
``terrain_profiles`` and ``integration`` refuses bad input with an ``InputError`` naming the
parameter as the caller spelled it; nothing returns NaN with status "ok"; nothing hangs: a
run that would need more work than its budget stops "undetermined", saying why.
"""

import math

import numpy as np
import pytest

from tractorlib import dynamics, integration, load_tractor
from tractorlib.dynamics import Bump, Implement, PlanarModel, RoughProfile
from tractorlib.errors import InputError
from tractorlib.results import STATUS

pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")

T = load_tractor()


def _finite(run):
    assert np.all(np.isfinite(run.t)) and np.all(np.isfinite(run.states))
    assert all(np.all(np.isfinite(x)) for x in run.channels.values())


# ------------------------------------ the hostile cases (docs/DECISIONS.md#input-policy)
ISSUE_11 = [
    ("drawbar_pull", lambda: dynamics.constant_pull(T, 1e30, 7)),
    ("ramp_time", lambda: dynamics.constant_pull(T, 30e3, 7, ramp_time=float("nan"))),
    ("rtol", lambda: dynamics.free_vibration(T, bounce=0.01, rtol=float("nan"))),
    ("rtol", lambda: dynamics.free_vibration(T, bounce=0.01, rtol=float("inf"))),
    ("duration", lambda: dynamics.constant_pull(T, 30e3, 7, duration=1e-250)),
    ("duration", lambda: dynamics.front_lift(T, 95e3, 3, duration=1e-250)),
    ("duration", lambda: dynamics.post_chained(T, duration=1e-250)),
    ("duration", lambda: dynamics.terrain(T, 2.0, Bump(3.0, 0.5, 0.05), duration=1e-250)),
    ("cone_index", lambda: dynamics.constant_pull(T, 30e3, 7, cone_index=1e-300)),
    ("bounce", lambda: dynamics.free_vibration(T, bounce=1e30)),
    ("duration", lambda: dynamics.free_vibration(T, duration=1e30)),
    ("duration", lambda: dynamics.constant_pull(T, 30e3, 7, duration=1e30)),
    ("start", lambda: Bump([1.0, 2.0], 0.5, 0.05)),
    ("start", lambda: Bump("1.0", 0.5, 0.05)),
    ("height", lambda: Bump(1.0, 0.5, [0.05])),
]


@pytest.mark.parametrize("name,call", ISSUE_11)
def test_issue_11_cases_are_input_errors_naming_the_parameter(name, call):
    with pytest.raises(InputError) as err:
        call()
    assert err.value.name == name
    assert str(err.value).startswith(f"{name} = ")


def test_none_is_shown_as_none_and_types_are_refused():
    with pytest.raises(InputError, match=r"^drawbar_pull = None( N)? is invalid"):
        dynamics.constant_pull(T, None, 7)
    for bad in (True, "30e3", 3 + 0j, {}, [30e3]):
        with pytest.raises(InputError, match="drawbar_pull"):
            dynamics.constant_pull(T, bad, 7)
    with pytest.raises(InputError, match=r"^tractor = None is invalid: must be a Tractor"):
        dynamics.front_lift(None, 95e3, 3)
    with pytest.raises(InputError, match="gear"):
        dynamics.constant_pull(T, 30e3, 7.0)
    with pytest.raises(InputError, match="traction"):
        PlanarModel(T, traction="no")
    with pytest.raises(InputError, match="hitch"):
        dynamics.front_lift(T, 95e3, 3, hitch=["raised"])


def test_bump_and_profiles_keep_plain_numbers():
    b = Bump(np.float64(1.0), 1, np.array(0.05))
    assert [type(x) for x in (b.start, b.length, b.height)] == [float, float, float]
    assert type(RoughProfile(components=np.int64(5)).components) is int
    for kw, name in [({"length": 0.0}, "length"), ({"height": 2.0}, "height")]:
        with pytest.raises(InputError, match=name):
            Bump(**{"start": 1.0, "length": 0.5, "height": 0.05, **kw})
    with pytest.raises(InputError, match="components"):
        RoughProfile(components=2.0)
    with pytest.raises(InputError, match="seed"):
        RoughProfile(seed=None)
    with pytest.raises(InputError, match="x"):
        Bump(1.0, 0.5, 0.05)("1.0")
    with pytest.raises(InputError, match="speed"):
        Implement(20e3, 1e3)(0.0, None)


def test_options_must_be_keywords_of_the_model_not_set_by_the_scenario():
    with pytest.raises(InputError, match=r"^colour = 'red' is invalid: must be not passed"):
        dynamics.constant_pull(T, 30e3, 7, colour="red")
    with pytest.raises(InputError, match=r"^mode = "):
        dynamics.terrain(T, 2.0, Bump(3.0, 0.5, 0.05), mode="free")
    run = dynamics.constant_pull(T, 30e3, 7, duration=1.0, slip_speed=0.05)
    assert run.model.v_eps == 0.05


def test_callables_are_checked_before_the_integration():
    with pytest.raises(InputError, match=r"^profile = "):
        dynamics.terrain(T, 2.0, "bump")
    with pytest.raises(InputError, match=r"^profile = .*at x = 0 m"):
        dynamics.terrain(T, 2.0, lambda x: np.where(x > 2.0, -0.05, 0.0))  # one value, not two
    with pytest.raises(InputError, match=r"^ground = "):
        PlanarModel(T, ground=lambda x: (math.nan, 0.0))
    with pytest.raises(InputError, match=r"^ground = .*an array x"):
        PlanarModel(T, ground=lambda x: (0.0, 0.0) if x < 5 else (0.1, 0.0))  # scalars only
    with pytest.raises(InputError, match=r"^drawbar_pull = "):
        PlanarModel(T, drawbar_pull=lambda t, v: "30e3")
    with pytest.raises(InputError, match=r"^drawbar_pull = Implement"):
        PlanarModel(T, drawbar_pull=Implement(1e7))  # 100 tractor weights


def test_declutch_angle_must_lie_below_the_overturn_angle():
    m = PlanarModel(T, slope=math.radians(15), mode="post", traction=False)
    with pytest.raises(InputError, match="declutch_angle"):
        dynamics.post_chained(T, declutch_angle=m.overturn_angle())
    with pytest.raises(InputError, match="declutch_angle = None"):
        dynamics.post_chained(T, declutch_angle=None)
    with pytest.raises(InputError, match="declutch_angle"):
        dynamics.front_lift(T, 95e3, 3, declutch_angle=-0.1)
    with pytest.raises(InputError, match="initial_pitch_rate"):
        dynamics.post_chained(T, initial_pitch_rate=1e3)
    with pytest.raises(InputError, match="engine_speed = None"):
        dynamics.post_chained(T, engine_speed=None)
    with pytest.raises(InputError, match="mode"):
        dynamics.free_vibration(T, bounce=0.01, mode="post")


def test_integration_settings_have_stated_bounds():
    m = PlanarModel(T, gear=7, drawbar_pull=20e3)
    y0 = m.static_state(1.5)
    bad = [
        ("duration", {"duration": 601.0}),
        ("sample_rate", {"sample_rate": 1e4, "duration": 600.0}),  # 6e6 samples
        ("max_step", {"max_step": 1e-9}),
        ("rtol", {"rtol": 1e-15}),
        ("atol", {"atol": [1e-8, 1e-8]}),
        ("atol", {"atol": 0.0}),
        ("method", {"method": "Euler"}),
        ("y0", {"y0": y0[:4]}),
        ("y0", {"y0": np.where(np.arange(8) == 4, 1e30, y0)}),
        ("stop_at_overturn", {"stop_at_overturn": 1}),
    ]
    for name, kw in bad:
        kw = {"duration": 2.0, **kw}
        with pytest.raises(InputError) as err:
            m.simulate(**kw)
        assert err.value.name == name, kw
    with pytest.raises(InputError, match="duration = 300.0 s .*<= 175 s"):
        dynamics.terrain(T, 2.0, Bump(3.0, 0.28, 0.05), duration=300.0)


def test_a_run_over_its_budget_stops_undetermined_and_says_why(monkeypatch):
    monkeypatch.setattr(integration, "EVALUATION_BUDGET", 300)
    run = dynamics.constant_pull(T, 30e3, 7, duration=20.0)
    assert run.status == "undetermined" and not run.ok
    assert 0 < run.t_end < 20.0 and run.t.size > 1  # the samples before the stop are kept
    assert "budget of 300 evaluations" in run.message
    _finite(run)
    monkeypatch.setattr(integration, "EVALUATION_BUDGET", 100_000)
    monkeypatch.setattr(integration, "WALL_TIME_LIMIT", 0.0)
    run = dynamics.free_vibration(T, bounce=0.01, duration=5.0)
    assert run.status == "undetermined" and "wall-clock" in run.message
    _finite(run)


def test_a_profile_that_turns_nan_ends_undetermined_with_finite_samples():
    def ground(x):
        z = np.where(np.asarray(x) > 3.0, math.nan, 0.0)
        return (float(z), float(z)) if np.ndim(x) == 0 else (z, z)

    run = dynamics.terrain(T, 2.0, ground, duration=3.0)
    assert run.status == "undetermined" and run.t_end < 1.0
    assert "ground" in run.message and "x = 3" in run.message
    _finite(run)


def test_the_slowest_valid_settings_stay_bounded():
    # an explicit low-order solver at the tightest tolerance: the budget ends it
    run = dynamics.free_vibration(T, bounce=0.01, duration=60.0, method="RK23", rtol=1e-12)
    assert run.status == "undetermined"
    assert run.events["undetermined_reason"].startswith(("the budget", "the wall-clock"))
    # the largest pull on the softest soil with the sharpest slip: a valid run
    run = dynamics.constant_pull(T, 5 * T.weight, 1, duration=20.0, cone_index=10e3,
                                 slip_speed=1e-3)  # fmt: skip
    assert run.status in STATUS
    _finite(run)


def test_simulation_methods_validate():
    run = dynamics.post_chained(T, initial_pitch_rate=1.2)
    for bad in ("bogus", None, 1, ["theta"]):
        with pytest.raises(InputError, match=r"^name = "):
            run.final(bad)
        with pytest.raises(InputError, match=r"^name = "):
            run[bad]
    for bad in (0, 1.0, True, None, "2"):
        with pytest.raises(InputError, match=r"^step = "):
            run.frames(step=bad)
    with pytest.raises(InputError, match=r"^channels = "):
        run.plot(42)
    with pytest.raises(InputError, match=r"^axes = "):
        run.plot(("theta", "R_f"), axes="ax")
    with pytest.raises(InputError, match=r"^model = "):
        type(run).from_states(None, run.t, run.states, "ok", {})
    with pytest.raises(InputError, match=r"^status = "):
        type(run).from_states(run.model, run.t, run.states, "fine", {})
    with pytest.raises(InputError, match=r"^t, y = "):
        type(run).from_states(run.model, run.t, run.states[:, :3], "ok", {})
    import matplotlib.pyplot as plt

    plt.close("all")


def test_model_methods_validate():
    m = PlanarModel(T, gear=7)
    y = m.static_state(1.0)
    for call, name in [
        (lambda: m.rhs(0.0, y[:3]), "y"),
        (lambda: m.rhs(None, y), "t"),
        (lambda: m.forces(0.0, np.full(8, np.nan)), "y"),
        (lambda: m.energy("y"), "y"),
        (lambda: m.mass_matrix([0.1, 0.2]), "theta"),
        (lambda: m.static_state(speed=1e3), "speed"),
    ]:
        with pytest.raises(InputError) as err:
            call()
        assert err.value.name == name
    assert np.all(np.isfinite(m.rhs(0.0, y)))
