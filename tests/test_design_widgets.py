"""The design layer's apps (issue 14): ballast and 4WD lead."""

import statistics
import time

import pytest

pytest.importorskip("ipywidgets")

from tractorlib.widgets.ballast import ballast_app, compute_ballast, static_ballast  # noqa: E402
from tractorlib.widgets.lead import compute_lead, lead_app, static_lead  # noqa: E402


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
    assert compute_ballast(0.0, 0.0, -5.0).status == "error"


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
    assert w.status == "windup" and "kW circulates" in w.message
    assert compute_lead(0.5, 30e3).status == "error"


@pytest.mark.parametrize(
    "make, key, values",
    [
        (ballast_app, "rear_mass", [0.0, 500.0, 1000.0, 1500.0, 2000.0, 2500.0, 3000.0] * 2),
        (lead_app, "lead", [-4.0, -2.0, 0.0, 2.0, 4.0, 6.0] * 2),
    ],
)
def test_latency(make, key, values):
    """Compute plus render, median over slider moves (the pull fixed: sweeps cached)."""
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
