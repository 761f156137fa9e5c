"""Writes the malformed data files of tests/data_corpus/ from the shipped files.

Run once (`python tests/data_corpus/make_corpus.py`); the files are committed, and
tests/test_datafile_corpus.py checks the exact message each one gives.
"""

from pathlib import Path

root = Path(__file__).parent
src = root.parents[1] / "tractorlib" / "data"
T = (src / "homework_tractor.toml").read_text()
Y = (src / "tires.toml").read_text()
(root / "tires.toml").write_text(Y)
(root / "homework_tractor.toml").write_text(T)


def edit(text, *pairs):
    for old, new in zip(pairs[::2], pairs[1::2]):
        assert old in text, old
        text = text.replace(old, new, 1)
    return text


MEAS = T[T.index("[measurements.level_weighing]") : T.index("[hitch.standard]")]
MASS = """[mass_properties]
mass_kg = 10188.0
cg_ahead_of_rear_axle_mm = 1196.5
cg_above_rear_axle_mm = 191.3
pitch_inertia_kg_m2 = 28256.0
rear_wheels_mass_kg = 1431.8
rear_wheels_inertia_kg_m2 = 480.4

"""
tractor = {
    "unknown_table": ("[engine]", "[engin]"),
    "unknown_key_tractor": ("wheelbase_mm", "wheelbse_mm"),
    "typo_rear_treads": ("rear_tread_mm", "rear_treads_mm"),
    "unknown_key_axle": ("driven = true", "drivn = true"),
    "unknown_key_hitch": ("behind_rear_axle_mm = 907.0", "behind_axle_mm = 907.0"),
    "unknown_key_engine": ("rated_power_kW", "rated_powr_kW"),
    "unknown_key_drivetrain": ("efficiency = 0.85", "eficiency = 0.85"),
    "unknown_measurement_table": ("[measurements.pendulum]", "[measurements.pendulm]"),
    "unknown_key_pendulum": ("period_s", "periode_s"),
    "mass_properties_typo": (MEAS, MASS.replace("cg_above_rear_axle_mm", "cg_hieght_mm")),
    "conflicting_tables": ("[hitch.standard]", MASS + "[hitch.standard]"),
    "no_mass_tables": (MEAS, ""),
    "wrong_unit_kind": ("wheelbase_mm", "wheelbase_kg"),
    "unknown_unit": ("wheelbase_mm", "wheelbase_ft"),
    "no_unit_suffix": ("wheelbase_mm", "wheelbase"),
    "two_units": ("wheelbase_mm = 2675.0", "wheelbase_mm = 2675.0\nwheelbase_m = 2.675"),
    "text_for_number": ("period_s = 3.694", 'period_s = "3.694"'),
    "bool_for_number": ("wheelbase_mm = 2675.0", "wheelbase_mm = true"),
    "tyre_count_float": ("tires = 4 ", "tires = 4.5 "),
    "tyre_count_zero": ("tires = 4 ", "tires = 0 "),
    "tyre_count_huge": ("tires = 4 ", "tires = 40 "),
    "driven_as_text": ("driven = true", 'driven = "no"'),
    "unknown_tyre": ('tire = "18.4R42"', 'tire = "18.4R38"'),
    "gravity_zero": ("gravity_mm_per_s2 = 9806.0", "gravity_mm_per_s2 = 0.0"),
    "gravity_negative": ("gravity_mm_per_s2 = 9806.0", "gravity_mm_per_s2 = -9806.0"),
    "gravity_nan": ("gravity_mm_per_s2 = 9806.0", "gravity_mm_per_s2 = nan"),
    "gravity_in_m_as_mm": ("gravity_mm_per_s2 = 9806.0", "gravity_m_per_s2 = 9806.0"),
    "wheelbase_negative": ("wheelbase_mm = 2675.0", "wheelbase_mm = -2675.0"),
    "hitch_too_far_behind": ("behind_rear_axle_mm = 907.0", "behind_rear_axle_mm = 6000.0"),
    "hitch_beyond_wheelbase": ("behind_rear_axle_mm = 907.0", "behind_rear_axle_mm = 3000.0"),
    "hitch_below_ground": ("below_rear_axle_mm = 337.0", "below_rear_axle_mm = 950.0"),
    "no_standard_hitch": ("[hitch.standard]", "[hitch.drawbar]"),
    "engine_speeds_not_increasing": (
        "speed_rpm = [0.0, 2150.0, 2400.0]",
        "speed_rpm = [0.0, 2400.0, 2150.0]",
    ),
    "engine_speed_negative": (
        "speed_rpm = [0.0, 2150.0, 2400.0]",
        "speed_rpm = [-100.0, 2150.0, 2400.0]",
    ),
    "engine_lists_unequal": ("torque_Nm = [1360.0, 500.0, 0.0]", "torque_Nm = [1360.0, 500.0]"),
    "engine_speed_text": ("speed_rpm = [0.0, 2150.0, 2400.0]", 'speed_rpm = [0.0, "2150", 2400.0]'),
    "engine_torque_rising": (
        "torque_Nm = [1360.0, 500.0, 0.0]",
        "torque_Nm = [1360.0, 500.0, 600.0]",
    ),
    "rated_power_negative": ("rated_power_kW = 120.0", "rated_power_kW = -120.0"),
    "rated_power_zero": ("rated_power_kW = 120.0", "rated_power_kW = 0.0"),
    "rated_power_too_high": ("rated_power_kW = 120.0", "rated_power_kW = 1200.0"),
    "rated_power_in_W": ("rated_power_kW = 120.0", "rated_power_W = 120.0"),
    "lowest_above_rated": ("lowest_speed_rpm = 1400.0", "lowest_speed_rpm = 2200.0"),
    "lowest_above_high_idle": ("lowest_speed_rpm = 1400.0", "lowest_speed_rpm = 2500.0"),
    "rated_speed_above_high_idle": ("rated_speed_rpm = 2150.0", "rated_speed_rpm = 2500.0"),
    "efficiency_above_one": ("efficiency = 0.85", "efficiency = 1.5"),
    "gear_ratios_empty": (
        "[316.55, 221.11, 182.88, 145.60, 126.36, 111.34, 96.66, 84.13,\n               73.02, 64.35, 55.85, 49.92, 40.34, 28.84, 23.31]",
        "[]",
    ),
    "gear_ratio_negative": ("gear_ratios = [316.55,", "gear_ratios = [-316.55,"),
    "front_tread_wider_tricycle": (
        "front_tread_mm = 500.0",
        'front_tread_mm = 2500.0\nfront_type = "tricycle"',
    ),
    "front_tread_equal_tricycle": (
        "front_tread_mm = 500.0",
        'front_tread_mm = 2000.0\nfront_type = "tricycle"',
    ),
    "front_tread_wider_undeclared": ("front_tread_mm = 500.0", "front_tread_mm = 2500.0"),
    "front_type_unknown": (
        "front_tread_mm = 500.0",
        'front_tread_mm = 500.0\nfront_type = "narrow"',
    ),
    "front_type_wide_zero_tread": (
        "front_tread_mm = 500.0",
        'front_tread_mm = 0.0\nfront_type = "wide"',
    ),
    "pivot_below_cg": ("pivot_above_rear_axle_mm = 2200.0", "pivot_above_rear_axle_mm = 100.0"),
    "period_too_short": ("period_s = 3.694", "period_s = 1.0"),
    "raised_load_above_weight": ("rear_axle_load_kN = 59.1881", "rear_axle_load_kN = 159.1881"),
    "syntax_error_table": ("[engine]", "[engine"),
    "syntax_error_string": ('tire = "14.9R30"', 'tire = "14.9R30'),
    "missing_name": ('name = "Homework tractor (Goering et al. 2003, ch. 14)"\n', ""),
    "missing_engine": (T[T.index("[engine]") : T.index("[drivetrain]")], ""),
    "engine_table_misspelt": ("[engine]", "[engine_data]"),
    "rear_axle_misnamed": ("[axles.rear]", "[axles.back]"),
    "missing_rear_axle": (
        T[T.index("[axles.rear]") : T.index("[measurements.level_weighing]")],
        "",
    ),
    "cg_beyond_wheelbase": (MEAS, MASS.replace("1196.5", "3000.0")),
    "pitch_inertia_below_wheels": (MEAS, MASS.replace("28256.0", "1000.0")),
    "stray_top_level_key": ("[tractor]", "wheelbase_mm = 2675.0\n\n[tractor]"),
    "period_missing": ("period_s = 3.694", ""),
    "wheels_heavier_than_tractor": (MEAS, MASS.replace("1431.8", "20000.0")),
    "yaw_inertia_negative": (MEAS, MASS + "yaw_inertia_kg_m2 = -30000.0\n"),
    "hitch_not_a_table": ("[hitch.standard]", "[hitch]\ndrawbar = 3\n\n[hitch.standard]"),
    "tyre_count_negative": ("tires = 2 ", "tires = -2 "),
    "duplicate_key": ("wheelbase_mm = 2675.0", "wheelbase_mm = 2675.0\nwheelbase_mm = 2675.0"),
    "tyre_name_not_text": ('tire = "14.9R30"', "tire = 14.9"),
    "gravity_too_big": ("gravity_mm_per_s2 = 9806.0", "gravity_mm_per_s2 = 98060.0"),
    "front_tread_negative": ("front_tread_mm = 500.0", "front_tread_mm = -500.0"),
}
fix = {"missing_engine": None}
for name, pairs in tractor.items():
    text = edit(T, *pairs)
    (root / f"{name}.toml").write_text(text)
(root / "empty.toml").write_text("")
(root / "utf16.toml").write_bytes(T.encode("utf-16"))
(root / "binary.toml").write_bytes(bytes(range(256)) * 4)
(root / "directory.toml").mkdir(exist_ok=True)
(root / "directory.toml" / "README").write_text("a directory named like a data file\n")

tyres = {
    "unknown_key": ("section_width_mm = 475.0", "section_widht_mm = 475.0"),
    "unknown_key_deflection": ("exponent = 0.74966", "exponnt = 0.74966"),
    "wrong_unit": ("rated_load_kN = 30.889", "rated_load_lbf = 30.889"),
    "negative_width": ("section_width_mm = 475.0", "section_width_mm = -475.0"),
    "rim_too_big": ("rim_diameter_in = 42.0", "rim_diameter_in = 80.0"),
    "loaded_radius_too_big": (
        "static_loaded_radius_mm = 846.0",
        "static_loaded_radius_mm = 1000.0",
    ),
    "construction_unknown": (
        'construction = "radial"\nsection_width_mm = 475.0',
        'construction = "solid"\nsection_width_mm = 475.0',
    ),
    "deflection_model_unknown": (
        'model = "power_law"\nreference_deflection_mm = 6.7947',
        'model = "cubic"\nreference_deflection_mm = 6.7947',
    ),
    "deflection_beyond_section": (
        "reference_deflection_mm = 6.7947",
        "reference_deflection_mm = 67.947",
    ),
    "handbook_with_reference": (
        'model = "power_law"\nreference_deflection_mm = 6.7947',
        'model = "handbook"\nreference_deflection_mm = 6.7947',
    ),
    "exponent_too_big": ("exponent = 0.74966", "exponent = 3.0"),
    "not_a_table": ('["14.9R30"]', 'size = 3\n\n["14.9R30"]'),
    "cornering_stiffness_text": (
        "cornering_stiffness_kN_per_rad = 158.0",
        'cornering_stiffness_kN_per_rad = "158"',
    ),
    "pressure_zero": (
        "inflation_pressure_kPa = 138.0\ncornering_stiffness_kN_per_rad = 158.0",
        "inflation_pressure_kPa = 0.0\ncornering_stiffness_kN_per_rad = 158.0",
    ),
    "missing_rated_load": ("rated_load_kN = 30.889\n", ""),
    "syntax_error": ('["18.4R42"]', '["18.4R42"'),
    "deflection_not_a_table": (
        '["18.4R42".deflection]\n',
        'deflection_model = "power_law"\n[unused]\n',
    ),
    "deflection_too_small": (
        "reference_deflection_mm = 6.7947",
        "reference_deflection_m = 6.7947e-6",
    ),
    "reference_load_zero": (
        "reference_load_kN = 1.0\nexponent = 0.74966",
        "reference_load_kN = 0.0\nexponent = 0.74966",
    ),
    "loaded_radius_in_kg": ("static_loaded_radius_mm = 846.0", "static_loaded_radius_kg = 846.0"),
}
for name, pairs in tyres.items():
    (root / f"tires_{name}.toml").write_text(edit(Y, *pairs))
(root / "tires_empty.toml").write_text("# no tyres here\n")
(root / "tires_utf16.toml").write_bytes(Y.encode("utf-16"))
# a law fine at the rated load that presses the front tyre flat at the static load
(root / "tires_flat_at_static_load.toml").write_text(
    edit(
        Y,
        "reference_deflection_mm = 8.8400",
        "reference_deflection_mm = 0.694",
        "exponent = 0.73352",
        "exponent = 2.0",
    )
)
