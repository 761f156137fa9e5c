"""The engine's operating range (docs/DECISIONS.md#honest-limits): a lowest running speed, "stall" below it.

The book's linearised full-throttle curve runs down to 0 rpm; the data file gives the
homework engine a lowest running speed (``[engine] lowest_speed_rpm``, see
``tractorlib/data/README.md``). No "ok" operating point may have the engine below it, in
any gear, at any pull; a point that would is "stall" (EngineStallError), and the power
limit of ``max_drawbar_pull`` is the engine at full throttle at that speed.
"""

import dataclasses
import math

import numpy as np
import pytest

from tractorlib import load_tractor
from tractorlib.components import EngineCurve
from tractorlib.errors import DataFileError, EngineTorqueLimitError, PhysicalLimitError
from tractorlib.results import STATUS, EngineStallError
from tractorlib.statics import max_drawbar_pull, operating_point, stability_limited_pull
from tractorlib.units import deg, rpm

T = load_tractor()
ENGINE = T.drivetrain.engine
A15 = 15 * deg


def test_the_data_file_gives_a_lowest_running_speed():
    assert ENGINE.lowest_speed == pytest.approx(1400 * rpm)
    assert ENGINE.max_running_torque == pytest.approx(800.0)  # 500 + 0.4 (2150 - 1400)
    assert ENGINE.max_torque == pytest.approx(1360.0)  # the curve itself is unchanged
    assert "stall" in STATUS and STATUS["stall"][1] is EngineStallError
    assert issubclass(EngineStallError, EngineTorqueLimitError)
    assert issubclass(EngineStallError, PhysicalLimitError)


@pytest.mark.parametrize("four", [False, True])
@pytest.mark.parametrize("slope", [-8 * deg, 0.0, 8 * deg])
def test_no_ok_point_below_the_lowest_running_speed(four, slope):
    t = T.four_wheel_drive() if four else T
    pulls = np.linspace(0.0, 160e3, 1601)  # 100 N steps
    words = set()
    for gear in range(1, len(t.drivetrain.gear_ratios) + 1):
        op = operating_point(t, pulls, gear, slope=slope, drawbar_angle=A15)
        ok = op.status == "ok"
        words |= set(op.status.tolist())
        assert np.all(op.engine_speed[ok] >= ENGINE.lowest_speed * (1 - 1e-12)), gear
        assert np.all(op.engine_torque[ok] <= ENGINE.max_running_torque * (1 + 1e-12))
        stall = op.status == "stall"
        Te = op.engine_torque[stall]
        assert np.all((Te > ENGINE.max_running_torque) & (Te <= ENGINE.max_torque))
        assert np.all(np.isnan(op.engine_speed[stall]) & np.isnan(op.travel_speed[stall]))
        assert np.all(op.engine_torque[op.status == "torque"] > ENGINE.max_torque)
    assert {"ok", "stall"} <= words


def test_stall_is_an_error_for_a_scalar_point():
    op = operating_point(T, 40e3, 12, drawbar_angle=A15)
    assert op.status == "stall" and not op.ok
    with pytest.raises(EngineStallError, match="lowest running speed"):
        op.raise_for_status()
    with pytest.raises(EngineStallError):
        ENGINE.speed_for_torque(900.0)
    with pytest.raises(EngineTorqueLimitError):
        ENGINE.speed_for_torque(1400.0)


def _gear_table(t):
    """The 14.5 notebook's table: per gear the max pull, what governs it, and the
    operating point just below it."""
    rows = []
    for gear in range(1, len(t.drivetrain.gear_ratios) + 1):
        lim = max_drawbar_pull(t, gear, drawbar_angle=A15)
        op = operating_point(t, lim.max_pull * (1 - 1e-6), gear, drawbar_angle=A15)
        rows.append((gear, lim, op))
    return rows


def test_power_limit_is_the_engine_at_its_lowest_running_speed():
    rows = _gear_table(T)
    governs = [lim.governing for _, lim, _ in rows]
    # the tyres limit gears 1-4; from gear 5 on the engine at its lowest running speed
    assert governs[:4] == ["traction"] * 4 and set(governs[4:]) == {"power"}
    for gear, lim, op in rows:
        assert lim.status == "ok" and op.status == "ok"
        assert 0 < lim.max_pull < T.weight
        if lim.governing == "power":
            # the engine at full throttle at 1400 rpm, 800 N m: never a pull at a few rpm
            assert op.engine_speed == pytest.approx(ENGINE.lowest_speed, rel=1e-4)
            assert op.engine_torque == pytest.approx(ENGINE.max_running_torque, rel=1e-4)
            assert op.travel_speed > 0.5  # m/s
            above = operating_point(T, lim.max_pull * (1 + 1e-6), gear, drawbar_angle=A15)
            assert above.status == "stall"
    # gear 9 used to report 86.6 kN "power" at 4 rpm (0.01 km/h)
    _, lim9, op9 = rows[8]
    assert lim9.max_pull < 60e3 and op9.engine_speed / rpm > 1399


def test_without_a_lowest_speed_the_old_curve_comes_back():
    old = dataclasses.replace(ENGINE, lowest_speed=0.0)
    assert old.max_running_torque == old.max_torque == pytest.approx(1360.0)
    t0 = T.replace(drivetrain=dataclasses.replace(T.drivetrain, engine=old))
    lim = max_drawbar_pull(t0, 9, drawbar_angle=A15)
    op = operating_point(t0, lim.max_pull * (1 - 1e-6), 9, drawbar_angle=A15)
    assert op.engine_speed / rpm < 10  # the artefact the lowest running speed removes


@pytest.mark.parametrize("lowest", [1000.0, 1200.0, 1400.0, 1600.0])
def test_homework_engine_speeds_are_above_any_lowest_speed_tried(lowest):
    eng = dataclasses.replace(ENGINE, lowest_speed=lowest * rpm)
    t = T.replace(drivetrain=dataclasses.replace(T.drivetrain, engine=eng))
    # problem 14.5(c): 1827 rpm; 14.6(a), (b) in gear 7 at 30 kN: well above
    tr = t.with_hitch("raised")
    ps = stability_limited_pull(tr, drawbar_angle=A15, rear_resistance_ratio=0.0325).pull
    op = operating_point(
        tr,
        ps,
        3,
        drawbar_angle=A15,
        cone_index=1750e3,
        rear_resistance_ratio=0.0325,
        front_resistance_ratio=0.0,
    )
    assert op.status == "ok" and op.engine_speed / rpm == pytest.approx(1827.3, abs=0.2)
    op = operating_point(t, 30e3, 7, slope=np.radians([0, 10]), drawbar_angle=A15)
    assert op.status.tolist() == ["ok", "ok"]


def test_engine_curve_checks_the_lowest_speed(tmp_path):
    with pytest.raises(ValueError, match="lowest_speed"):
        EngineCurve((0.0, 200.0, 250.0), (1000.0, 500.0, 0.0), 260.0)
    from tractorlib.datafile import HOMEWORK_TRACTOR, TIRES

    text = HOMEWORK_TRACTOR.read_text().replace(
        "lowest_speed_rpm = 1400.0", "lowest_speed_rpm = 2500.0"
    )
    (tmp_path / "t.toml").write_text(text)
    (tmp_path / "tires.toml").write_text(TIRES.read_text())
    with pytest.raises(DataFileError, match="engine.lowest_speed"):
        load_tractor(tmp_path / "t.toml")
    assert math.isclose(load_tractor(HOMEWORK_TRACTOR).drivetrain.engine.lowest_speed, 1400 * rpm)
