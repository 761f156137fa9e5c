"""The design layer's apps (docs/DECISIONS.md#design-layer): ballast and 4WD lead."""

import math
import statistics
import time

import numpy as np
import pytest

pytest.importorskip("ipywidgets")

from tractorlib import design, load_tractor  # noqa: E402
from tractorlib.errors import InputError  # noqa: E402
from tractorlib.widgets.ballast import ballast_app, compute_ballast, static_ballast  # noqa: E402
from tractorlib.widgets.lead import compute_lead, lead_app, static_lead  # noqa: E402

ALPHA = math.radians(15)


@pytest.mark.parametrize(
    "values",
    [
        dict(front_mass=0.0, rear_mass=0.0, drawbar_pull=0.0),
        dict(front_mass=2000.0, rear_mass=3000.0, drawbar_pull=100.0),
        dict(front_mass=2000.0, rear_mass=0.0, drawbar_pull=100.0),
        dict(front_mass=0.0, rear_mass=3000.0, drawbar_pull=0.0),
    ],
)
def test_ballast_slider_extremes(values):
    app = ballast_app()
    app.set(**values)
    r = app.result
    assert r.status == "ok" or r.message
    assert app.image.value[:4] == b"\x89PNG"


def test_ballast_messages():
    assert compute_ballast(0.0, 3000.0, 80e3, gear=4).status == "overload"
    assert "rated load" in compute_ballast(0.0, 3000.0, 80e3, gear=4).message
    stall = compute_ballast(0.0, 3000.0, 80e3, gear=7)
    assert stall.status == "stall" and "gear 7 stalls the engine at 80 kN" in stall.message
    assert compute_ballast(0.0, 0.0, 95e3, gear=1).status == "traction"
    with pytest.raises(InputError, match="drawbar_pull = -5.0 N is invalid"):
        compute_ballast(0.0, 0.0, -5.0)


@pytest.mark.parametrize("lead, pull", [(-8.0, 0.0), (8.0, 0.0), (-8.0, 80.0), (8.0, 80.0)])
def test_lead_slider_extremes(lead, pull):
    app = lead_app()
    app.set(lead=lead, drawbar_pull=pull)
    r = app.result
    assert r.status == "ok" or r.message
    assert app.image.value[:4] == b"\x89PNG"


def test_lead_messages():
    r = compute_lead(0.0, 30e3)
    assert r.status == "ok" and r.s_f == pytest.approx(r.s_r, abs=1e-9)
    w = compute_lead(0.06, 0.0)
    assert w.status == "windup" and w.message.startswith("a 4WD point where one axle brakes")
    assert "17.6 kW at lead +6.0 %" in w.message
    with pytest.raises(InputError, match="lead = 0.5 is invalid"):
        compute_lead(0.5, 30e3)


@pytest.mark.benchmark
@pytest.mark.parametrize(
    "make, key, values",
    [
        (ballast_app, "rear_mass", [0.0, 500.0, 1000.0, 1500.0, 2000.0, 2500.0, 3000.0] * 2),
        (lead_app, "lead", [-4.0, -2.0, 0.0, 2.0, 4.0, 6.0] * 2),
    ],
)
def test_latency(make, key, values):
    """Compute plus render, median over slider moves (the pull fixed: sweeps cached).
    A timing target: ``benchmark`` (run by ``make bench`` / ``pytest -m benchmark``)."""
    app = make()
    times = []
    for x in values:
        t0 = time.perf_counter()
        app.set(**{key: x})
        times.append(time.perf_counter() - t0)
    med = statistics.median(times) * 1e3
    print(f"{make.__name__}: median {med:.1f} ms")
    assert med <= 40.0  # target 20 ms; slack for a shared machine


def test_static_twins():
    assert len(static_ballast().axes) == 2
    assert len(static_lead().axes) == 2


def _same(a, b, rel=1e-9):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return bool(np.all((np.isnan(a) & np.isnan(b)) | np.isclose(a, b, rtol=rel, atol=0.0)))


@pytest.mark.parametrize("gear", [7, pytest.param(3, marks=pytest.mark.slow)])
def test_lead_app_agrees_with_lead_study(gear):
    """The looked-up slider settings (the table solved once) equal direct lead_study calls:
    at the lead (one ratio) and over the sweep's leads, at random slider settings."""
    t = load_tractor()
    rng = np.random.default_rng(gear)
    for case in range(8):
        lead = int(rng.integers(-16, 17)) * 0.5 / 100
        pull = float(rng.integers(0, 81)) * 1e3
        r = compute_lead(lead, pull, gear)
        ratio = t.r_f / t.r_r / (1 + lead)
        one = design.lead_study(t, pull, gear, [ratio], drawbar_angle=ALPHA)
        assert r.ratio == pytest.approx(ratio, rel=1e-15)
        st = str(one.status[0])
        assert r.status == ("windup" if st == "ok" and one.circulating_power[0] > 0 else st)
        for mine, lib in (
            ("s_f", "s_f"),
            ("s_r", "s_r"),
            ("tractive_efficiency", "tractive_efficiency"),
            ("circulating_power", "circulating_power"),
            ("circulating_power_light", "circulating_power_light"),
        ):
            assert _same(getattr(r, mine), getattr(one, lib)[0]), (lead, pull, mine)
        if case >= 3:  # the whole sweep: a few cases
            continue
        full = design.lead_study(t, pull, gear, t.r_f / t.r_r / (1 + r.leads), drawbar_angle=ALPHA)
        assert _same(r.s_f_sweep, full.s_f) and _same(r.pc_sweep, full.circulating_power)
        assert _same(r.pc_light_sweep, full.circulating_power_light)
        rec = full.recommended_ratio
        if math.isnan(rec):  # no ratio has a state at this pull
            assert r.recommended_lead is None
        else:
            assert r.recommended_lead == pytest.approx(t.r_f / t.r_r / rec - 1, abs=1e-12)
    # off the slider's grid: solved on its own, the same numbers
    r = compute_lead(0.0123, 30.5e3, gear)
    one = design.lead_study(t, 30.5e3, gear, [t.r_f / t.r_r / 1.0123], drawbar_angle=ALPHA)
    assert _same(r.s_r, one.s_r[0]) and r.leads.size == 33


def test_lead_inputs_are_checked():
    for kw, name in (
        (dict(lead=None), "lead"),
        (dict(lead="0.01"), "lead"),
        (dict(drawbar_pull=[1e3, 2e3]), "drawbar_pull"),
        (dict(gear=7.0), "gear"),
        (dict(gear=True), "gear"),
        (dict(drawbar_angle=float("nan")), "drawbar_angle"),
        (dict(cone_index=None), "cone_index"),
        (dict(tractor="homework"), "tractor"),
        (dict(sweep="no"), "sweep"),
    ):
        with pytest.raises(InputError, match=name):
            compute_lead(**kw)
    with pytest.raises(InputError, match="gear"):
        lead_app(gear=2.5)
    with pytest.raises(InputError, match="pulls"):
        static_lead(pulls=None)
