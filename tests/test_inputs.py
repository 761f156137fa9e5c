"""Bad input gets a clear error naming the parameter, its value and the valid range.

Covers the data model, the data-file loader, the traction relations and the measurement
formulas. (The solvers' own bad-input tests live beside their modules' tests.)
"""

import dataclasses
import shutil
from importlib.resources import files

import pytest

from tractorlib import measurement, traction
from tractorlib.components import Axle, EngineCurve, Hitch
from tractorlib.datafile import DATA_DIR, load_tires, load_tractor
from tractorlib.errors import DataFileError, InputError
from tractorlib.tractor import Tractor
from tractorlib.units import GRAVITY

T = load_tractor()
FRONT = T.front.tire
REAR = T.rear.tire


def tire(**kw):
    return dataclasses.replace(REAR, **kw)


# (case id, callable, parameter name the message must contain)
CASES = [
    ("tire negative width", lambda: tire(section_width=-0.475), "section_width"),
    ("tire zero diameter", lambda: tire(overall_diameter=0.0), "overall_diameter"),
    ("tire rim >= diameter", lambda: tire(rim_diameter=2.0), "rim_diameter"),
    (
        "tire loaded radius above d/2",
        lambda: tire(static_loaded_radius=0.95),
        "static_loaded_radius",
    ),
    ("tire zero pressure", lambda: tire(inflation_pressure=0.0), "inflation_pressure"),
    ("tire negative rated load", lambda: tire(rated_load=-30e3), "rated_load"),
    ("tire unknown construction", lambda: tire(construction="solid"), "construction"),
    ("tire NaN width", lambda: tire(section_width=float("nan")), "section_width"),
    (
        "tire negative cornering stiffness",
        lambda: tire(cornering_stiffness=-1.0),
        "cornering_stiffness",
    ),
    ("axle zero tyres", lambda: Axle(REAR, 0, True), "tires"),
    (
        "Bn zero cone index",
        lambda: traction.mobility_number(0.0, 0.475, 1.862, 18e3, 0.06, 0.3976),
        "cone_index",
    ),
    (
        "Bn negative load",
        lambda: traction.mobility_number(1750e3, 0.475, 1.862, -18e3, 0.06, 0.3976),
        "load",
    ),
    (
        "Bn deflection >= section height",
        lambda: traction.mobility_number(1750e3, 0.475, 1.862, 18e3, 0.5, 0.3976),
        "deflection",
    ),
    ("mu_g slip 1", lambda: traction.gross_traction_ratio(50.0, 1.0), "slip"),
    ("mu_g negative slip", lambda: traction.gross_traction_ratio(50.0, -0.1), "slip"),
    ("rho NaN slip", lambda: traction.motion_resistance_ratio(50.0, float("nan")), "slip"),
    ("mu_max negative Bn", lambda: traction.max_traction_ratio(-5.0), "mobility"),
    (
        "deflection law zero exponent",
        lambda: traction.PowerLawDeflection(0.01, 1e3, 0.0),
        "exponent",
    ),
    ("deflection law negative load", lambda: FRONT.deflection(-1.0), "load"),
    ("tractor zero mass", lambda: T.replace(mass=0.0), "mass"),
    ("tractor negative wheelbase", lambda: T.replace(wheelbase=-2.675), "wheelbase"),
    ("tractor CG behind rear axle", lambda: T.replace(cg_ahead=-0.1), "cg_ahead"),
    ("tractor CG ahead of front axle", lambda: T.replace(cg_ahead=3.0), "cg_ahead"),
    ("tractor negative pitch inertia", lambda: T.replace(pitch_inertia=-1.0), "pitch_inertia"),
    (
        "tractor pitch inertia below its wheels' share",
        lambda: T.replace(pitch_inertia=100.0),
        "pitch_inertia",
    ),
    (
        "tractor wheels heavier than tractor",
        lambda: T.replace(rear_wheel_mass=2e4),
        "rear_wheel_mass",
    ),
    ("hitch below the ground", lambda: T.with_hitch(Hitch(0.907, 0.95)), "hitch.below"),
    ("hitch beyond the tractor's reach", lambda: T.with_hitch(Hitch(3.0, 0.337)), "hitch.behind"),
    ("hitch ahead of the rear axle", lambda: Hitch(-0.2, 0.337), "hitch.behind"),
    ("unknown hitch name", lambda: T.with_hitch("drawbar2"), "hitch"),
    ("efficiency above 1", lambda: dataclasses.replace(T.drivetrain, efficiency=1.5), "efficiency"),
    (
        "negative gear ratio",
        lambda: dataclasses.replace(T.drivetrain, gear_ratios=(100.0, -5.0)),
        "gear_ratios",
    ),
    ("gear 0", lambda: T.drivetrain.ratio(0), "gear"),
    ("gear 16", lambda: T.drivetrain.ratio(16), "gear"),
    ("gear as text", lambda: T.drivetrain.ratio("3"), "gear"),
    (
        "engine speeds not increasing",
        lambda: EngineCurve((0.0, 200.0, 150.0), (1000.0, 500.0, 0.0)),
        "engine speeds",
    ),
    (
        "engine torque rising above peak",
        lambda: EngineCurve((0.0, 100.0, 200.0, 250.0), (500.0, 800.0, 300.0, 400.0)),
        "engine torques",
    ),
    ("engine negative speed", lambda: T.drivetrain.engine.torque(-10.0), "speed"),
    (
        "pendulum period too short",
        lambda: measurement.pendulum_inertia(2.0, 10188.0, 2.0087, GRAVITY),
        "period",
    ),
    (
        "pendulum zero mass",
        lambda: measurement.pendulum_inertia(3.694, 0.0, 2.0087, GRAVITY),
        "mass",
    ),
    (
        "weighing zero wheelbase",
        lambda: measurement.cg_from_level_weighing(44e3, 55e3, 0.0),
        "wheelbase",
    ),
    (
        "raised weighing front not raised",
        lambda: measurement.raised_tilt_angle(2.675, 0.632, 0.846, 0.5),
        "raised_height",
    ),
    (
        "raised load above weight",
        lambda: measurement.cg_height_from_raised_weighing(
            1.2, 99e3, 120e3, 2.675, 0.632, 0.846, 1.6
        ),
        "raised_front_load",
    ),
    (
        "remove part heavier than whole",
        lambda: measurement.remove_part(measurement.Part(1.0, 0, 0), measurement.Part(2.0, 0, 0)),
        "part.mass",
    ),
    ("part negative inertia", lambda: measurement.Part(1.0, 0.0, 0.0, -1.0), "inertia"),
    (
        "load_tractor unknown deflection model",
        lambda: load_tractor(deflection="linear"),
        "deflection",
    ),
]


@pytest.mark.parametrize("make,param", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_input_raises_clear_error(make, param):
    with pytest.raises(InputError) as info:
        make()
    msg = str(info.value)
    assert info.value.name == param or param in msg
    assert "must be" in msg, msg


# ----------------------------------------------------------------- data-file errors
@pytest.fixture
def data_copy(tmp_path):
    for name in ("homework_tractor.toml", "tires.toml"):
        shutil.copy(DATA_DIR / name, tmp_path / name)
    return tmp_path


def _edit(path, old, new):
    text = path.read_text()
    assert old in text, old
    path.write_text(text.replace(old, new, 1))


FILE_CASES = [
    (
        "wrong unit for a length",
        "homework_tractor.toml",
        "wheelbase_mm = 2675.0",
        "wheelbase_kg = 2675.0",
        "tractor.wheelbase_kg",
        "length",
    ),
    (
        "unknown unit suffix",
        "tires.toml",
        "rated_load_kN = 30.889",
        "rated_load_lbf = 30.889",
        "rated_load_lbf",
        "force",
    ),
    (
        "missing key",
        "homework_tractor.toml",
        "period_s = 3.694",
        "",
        "measurements.pendulum.period",
        "time",
    ),
    (
        "text instead of number",
        "homework_tractor.toml",
        "period_s = 3.694",
        'period_s = "3.694"',
        "period_s",
        "a number",
    ),
    (
        "two units for one value",
        "homework_tractor.toml",
        "wheelbase_mm = 2675.0",
        "wheelbase_mm = 2675.0\nwheelbase_m = 2.675",
        "wheelbase",
        "one unit",
    ),
    (
        "unknown tyre",
        "homework_tractor.toml",
        'tire = "18.4R42"',
        'tire = "18.4R38"',
        "axles.rear.tire",
        "a tyre named",
    ),
    (
        "non-integer tyre count",
        "homework_tractor.toml",
        "tires = 4 ",
        "tires = 4.5 ",
        "axles.rear.tires",
        "int",
    ),
    (
        "negative value reaches the dataclass",
        "tires.toml",
        "section_width_mm = 475.0",
        "section_width_mm = -475.0",
        "section_width",
        "must be",
    ),
    (
        "gear ratios not numbers",
        "homework_tractor.toml",
        "gear_ratios = [316.55,",
        'gear_ratios = ["a",',
        "drivetrain.gear_ratios",
        "numbers",
    ),
    (
        "unknown deflection model",
        "tires.toml",
        'model = "power_law"',
        'model = "cubic"',
        "deflection.model",
        "power_law",
    ),
    (
        "engine lists of unequal length",
        "homework_tractor.toml",
        "torque_Nm = [1360.0, 500.0, 0.0]",
        "torque_Nm = [1360.0, 500.0]",
        "engine.torque_Nm",
        "one per speed",
    ),
    (
        "pendulum pivot below the CG",
        "homework_tractor.toml",
        "pivot_above_rear_axle_mm = 2200.0",
        "pivot_above_rear_axle_mm = 100.0",
        "pivot_above_rear_axle",
        "pivot above the CG",
    ),
    ("invalid TOML", "homework_tractor.toml", "[engine]", "[engine", "(file)", "valid TOML"),
]


@pytest.mark.parametrize(
    "fname,old,new,key,expect", [c[1:] for c in FILE_CASES], ids=[c[0] for c in FILE_CASES]
)
def test_malformed_file_names_file_key_and_expectation(data_copy, fname, old, new, key, expect):
    _edit(data_copy / fname, old, new)
    with pytest.raises(DataFileError) as info:
        load_tractor(data_copy / "homework_tractor.toml")
    msg = str(info.value)
    assert fname in msg, msg
    assert key in msg, msg
    assert expect in msg, msg


def test_missing_file_names_the_path_searched(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(DataFileError) as info:
        load_tractor("nope.toml")
    assert str(info.value) == f"tractor data file not found: searched {tmp_path / 'nope.toml'}"
    assert info.value.path == str(tmp_path / "nope.toml") and info.value.key is None


def test_directory_or_none_is_not_a_data_file(tmp_path):
    with pytest.raises(DataFileError) as info:
        load_tractor(tmp_path)
    assert str(info.value) == f"tractor data file not found: {tmp_path} is a directory, not a file"
    with pytest.raises(DataFileError) as info:
        load_tractor(None)
    assert str(info.value) == "tractor data file: expected a path to a TOML file, found None"
    with pytest.raises(DataFileError, match="expected a path to a TOML file, found 3"):
        load_tractor(3)


def test_missing_tyre_file_says_where_it_looked_and_how_to_pass_one(data_copy):
    (data_copy / "tires.toml").rename(data_copy / "my_tires.toml")
    with pytest.raises(DataFileError) as info:
        load_tractor(data_copy / "homework_tractor.toml")
    assert str(info.value) == (
        f"tyre data file not found: searched {data_copy / 'tires.toml'}; the tyre file "
        "defaults to tires.toml beside the tractor file; pass another with "
        "load_tractor(path, tires='my_tires.toml')"
    )
    with pytest.raises(DataFileError) as info:
        load_tractor(data_copy / "homework_tractor.toml", tires=data_copy / "other.toml")
    assert str(info.value) == (
        f"tyre data file not found: searched {data_copy / 'other.toml'}; the tyre file "
        "passed with tires= must be an existing TOML file"
    )
    with pytest.raises(DataFileError) as info:
        load_tires(data_copy / "tires.toml")
    assert str(info.value) == (
        f"tyre data file not found: searched {data_copy / 'tires.toml'}; pass a tyre file "
        "as load_tires(path) or load_tractor(..., tires=path)"
    )
    moved = load_tractor(data_copy / "homework_tractor.toml", tires=data_copy / "my_tires.toml")
    assert moved == T


@pytest.mark.parametrize("value", ["0.0", "-9806.0", "nan", "inf"])
def test_gravity_must_be_positive_and_finite(data_copy, value):
    _edit(data_copy / "homework_tractor.toml", "9806.0 ", f"{value} ")
    with pytest.raises(DataFileError) as info:
        load_tractor(data_copy / "homework_tractor.toml")
    msg = str(info.value)
    assert msg.startswith(f"{data_copy / 'homework_tractor.toml'}: key 'tractor.gravity_mm_per_s2'")
    assert "> 0" in msg or "finite" in msg, msg


def test_one_gravity_default(data_copy):
    assert GRAVITY == 9.806  # the book's value: the homework's 55 answers need it
    assert Tractor.__dataclass_fields__["gravity"].default == GRAVITY
    _edit(data_copy / "homework_tractor.toml", "gravity_mm_per_s2 = 9806.0", "")
    assert load_tractor(data_copy / "homework_tractor.toml").gravity == GRAVITY


def test_shipped_data_is_read_from_the_package():
    assert DATA_DIR == files("tractorlib") / "data"
    assert (DATA_DIR / "homework_tractor.toml").is_file() and (DATA_DIR / "tires.toml").is_file()
    assert load_tractor(DATA_DIR / "homework_tractor.toml") == T


def test_copy_of_data_loads_identically(data_copy):
    assert load_tractor(data_copy / "homework_tractor.toml") == T
