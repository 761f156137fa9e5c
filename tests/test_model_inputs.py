"""The tractor model's constructors and variants under the input policy (docs/DECISIONS.md#input-policy).

Every public class of ``tractor.py`` and ``components.py`` (and ``load_tractor`` /
``load_tires`` arguments) refuses wrong types, lists for scalars, flags that are not
bools, and impossible combinations with an :class:`InputError` naming the parameter as the
caller spelled it.
"""

import dataclasses

import numpy as np
import pytest

from tractorlib import load_tires, load_tractor
from tractorlib.components import Axle, Drivetrain, EngineCurve, Hitch, check_deflection
from tractorlib.errors import DataFileError, InputError
from tractorlib.units import rpm

T = load_tractor()
REAR = T.rear.tire
ENGINE = T.drivetrain.engine
HOSTILE = [None, "1.5", b"1", True, 1 + 2j, {}, [1.0, 2.0], np.array([1.0, 2.0]), object()]

# (case, call, the parameter the error must name)
CASES = [
    ("axle driven 'no'", lambda: Axle(REAR, 4, "no"), "driven"),
    ("axle driven 1", lambda: Axle(REAR, 4, 1), "driven"),
    ("axle tyre None", lambda: Axle(None, 4, True), "tire"),
    ("axle tyres 4.0", lambda: Axle(REAR, 4.0, True), "tires"),
    ("axle tyres True", lambda: Axle(REAR, True, True), "tires"),
    ("axle tyres 40", lambda: Axle(REAR, 40, True), "tires"),
    ("drivetrain engine None", lambda: Drivetrain(None, (100.0,), 0.85), "engine"),
    ("drivetrain ratios None", lambda: Drivetrain(ENGINE, None, 0.85), "gear_ratios"),
    ("drivetrain ratios text", lambda: Drivetrain(ENGINE, "316", 0.85), "gear_ratios"),
    ("drivetrain ratios 2-D", lambda: Drivetrain(ENGINE, [[1.0]], 0.85), "gear_ratios"),
    ("drivetrain efficiency text", lambda: Drivetrain(ENGINE, (1.0,), "0.85"), "efficiency"),
    ("drivetrain efficiency list", lambda: Drivetrain(ENGINE, (1.0,), [0.85]), "efficiency"),
    (
        "drivetrain rated power < 0",
        lambda: Drivetrain(ENGINE, (1.0,), 0.85, None, -1.0),
        "rated_power",
    ),
    (
        "drivetrain rated power 0",
        lambda: Drivetrain(ENGINE, (1.0,), 0.85, None, 0.0),
        "rated_power",
    ),
    (
        "drivetrain rated power 10x",
        lambda: Drivetrain(ENGINE, (1.0,), 0.85, None, 1.2e6),
        "rated_power",
    ),
    ("engine speeds None", lambda: EngineCurve(None, (1.0, 0.0)), "speeds"),
    ("engine lowest list", lambda: EngineCurve((0.0, 100.0), (10.0, 0.0), [1.0]), "lowest_speed"),
    (
        "engine lowest above rated",
        lambda: EngineCurve(ENGINE.speeds, ENGINE.torques, 2200 * rpm, 2150 * rpm),
        "lowest_speed",
    ),
    (
        "engine rated above high idle",
        lambda: EngineCurve(ENGINE.speeds, ENGINE.torques, 0.0, 2500 * rpm),
        "rated_speed",
    ),
    ("engine flat curve", lambda: EngineCurve((0.0, 100.0), (10.0, 10.0)), "torques"),
    ("hitch text", lambda: Hitch("0.9", 0.3), "behind"),
    ("hitch list", lambda: Hitch(0.9, [0.3]), "below"),
    ("tyre name None", lambda: dataclasses.replace(REAR, name=None), "name"),
    (
        "tyre construction list",
        lambda: dataclasses.replace(REAR, construction=["radial"]),
        "construction",
    ),
    ("tyre law None", lambda: dataclasses.replace(REAR, deflection_law=None), "deflection_law"),
    ("tyre width list", lambda: dataclasses.replace(REAR, section_width=[0.4]), "section_width"),
    ("tyre width True", lambda: dataclasses.replace(REAR, section_width=True), "section_width"),
    (
        "tyre pressed flat at rated load",
        lambda: dataclasses.replace(REAR, rated_load=3e6),
        "rated_load",
    ),
    ("replace front None", lambda: T.replace(front=None), "front"),
    ("replace rear a tyre", lambda: T.replace(rear=REAR), "rear"),
    ("replace hitch None", lambda: T.replace(hitch=None), "hitch"),
    ("replace drivetrain None", lambda: T.replace(drivetrain=None), "drivetrain"),
    (
        "replace rear wheel inertia",
        lambda: T.replace(rear_wheel_inertia=1e30),
        "rear_wheel_inertia",
    ),
    (
        "replace rear wheel inertia 25900",
        lambda: T.replace(rear_wheel_inertia=25900.0),
        "rear_wheel_inertia",
    ),
    ("replace unknown field", lambda: T.replace(masss=1.0), "masss"),
    ("replace mass text", lambda: T.replace(mass="10188"), "mass"),
    ("replace mass huge", lambda: T.replace(mass=1e30), "mass"),
    ("replace wheelbase tiny", lambda: T.replace(wheelbase=1e-300), "wheelbase"),
    ("replace gravity 0", lambda: T.replace(gravity=0.0), "gravity"),
    ("replace front tread wider", lambda: T.replace(front_tread=2.5), "front_tread"),
    (
        "tricycle front as wide as rear",
        lambda: T.replace(front_type="tricycle", front_tread=2.0),
        "front_tread",
    ),
    (
        "wide front of zero tread",
        lambda: T.replace(front_type="wide", front_tread=0.0),
        "front_tread",
    ),
    ("front type unknown", lambda: T.replace(front_type="narrow"), "front_type"),
    ("hitches not pairs", lambda: T.replace(hitches=3), "hitches"),
    ("name not text", lambda: T.replace(name=3), "name"),
    ("with_hitch None", lambda: T.with_hitch(None), "hitch"),
    ("with_hitch unknown name", lambda: T.with_hitch("front"), "hitch"),
    ("four_wheel_drive text", lambda: T.four_wheel_drive("0.759"), "front_to_rear_ratio"),
    ("handbook exponent nan", lambda: T.with_handbook_deflection(float("nan")), "exponent"),
    ("handbook exponent list", lambda: T.with_handbook_deflection([0.75]), "exponent"),
    ("tyre handbook exponent", lambda: REAR.with_handbook_deflection(None), "exponent"),
    ("gear True", lambda: T.drivetrain.ratio(True), "gear"),
    ("gear 7.0", lambda: T.drivetrain.ratio(7.0), "gear"),
    ("check_deflection tyre None", lambda: check_deflection(None, 1e3, "x", "y"), "tire"),
    ("check_deflection load list", lambda: check_deflection(REAR, [1e3], "x", "y"), "load"),
    ("load_tractor hitch list", lambda: load_tractor(hitch=["standard"]), "hitch"),
    ("load_tractor hitch unknown", lambda: load_tractor(hitch="front"), "hitch"),
    ("load_tractor deflection array", lambda: load_tractor(deflection=np.ones(2)), "deflection"),
    ("load_tires deflection text", lambda: load_tires(deflection="linear"), "deflection"),
]


@pytest.mark.parametrize("call,param", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_input_names_the_parameter(call, param):
    with pytest.raises(InputError) as info:
        call()
    msg = str(info.value)
    assert param in msg and "must be" in msg, msg


def test_replace_names_what_the_caller_passed():
    with pytest.raises(InputError) as info:
        T.replace(rear_wheel_inertia=1e30)
    assert info.value.name == "rear_wheel_inertia"
    assert str(info.value).startswith("rear_wheel_inertia = 1e+30 kg m^2 is invalid: must be <")
    with pytest.raises(InputError) as info:
        T.replace(rear_wheel_inertia=25900.0)
    assert str(info.value).startswith(
        "rear_wheel_inertia = 25900.0 kg m^2 is invalid: must be <= 25810.1"
    )
    assert T.replace(rear_wheel_inertia=25810.0).rear_wheel_inertia == 25810.0


def test_valid_values_are_stored_as_floats():
    t = T.replace(mass=np.float64(10188.0), wheelbase=3, front_tread=np.int64(0))
    assert type(t.mass) is float and type(t.wheelbase) is float and type(t.front_tread) is float
    assert type(Axle(REAR, np.int64(4), np.bool_(True)).driven) is bool
    assert T.replace(front_type="tricycle").front_type == "tricycle"
    assert T.replace(front_type="wide", front_tread=2.0).front_tread == 2.0


@pytest.mark.parametrize("value", HOSTILE, ids=repr)
@pytest.mark.parametrize(
    "field", ["wheelbase", "mass", "cg_ahead", "cg_height", "pitch_inertia", "gravity"]
)
def test_tractor_scalar_fields_refuse_hostile_values(field, value):
    with pytest.raises(InputError) as info:
        T.replace(**{field: value})
    assert info.value.name == field


@pytest.mark.parametrize("value", HOSTILE, ids=repr)
@pytest.mark.parametrize(
    "field",
    ["section_width", "overall_diameter", "rim_diameter", "rated_load", "inflation_pressure"],
)
def test_tyre_scalar_fields_refuse_hostile_values(field, value):
    with pytest.raises(InputError) as info:
        dataclasses.replace(REAR, **{field: value})
    assert info.value.name == field


@pytest.mark.parametrize("value", [None, 3, {}, b"x", object(), "", "  "], ids=repr)
def test_paths_that_are_not_paths(value):
    with pytest.raises(DataFileError, match="expected a path to a TOML file"):
        load_tractor(value)
    with pytest.raises(DataFileError, match="tires="):
        load_tractor(tires=value if value is not None else 3)
    with pytest.raises(DataFileError, match="load_tires"):
        load_tires(value)


def test_engine_peak_power_and_rated_speed_of_the_homework_engine():
    power, speed = ENGINE.peak_power
    assert power / 1e3 == pytest.approx(121.056, abs=0.001) and speed / rpm == pytest.approx(1700)
    assert ENGINE.rated_speed == pytest.approx(2150 * rpm)
    assert T.drivetrain.rated_power == 120e3
