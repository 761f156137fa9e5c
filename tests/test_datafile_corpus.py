"""The corpus of malformed data files: each gives one exact, actionable message.

``tests/data_corpus/`` holds tractor files (``<case>.toml``, read with the corpus's good
``tires.toml``) and tyre files (``tires_<case>.toml``, read with ``load_tires``; one,
``tires_flat_at_static_load.toml``, with the good tractor, because its law fails only at
the tractor's static load). ``make_corpus.py`` there writes them from the shipped files.
Every message names the file, the key path as written in the file, the value as written
(with its unit) and what is valid; the paths are shown here as ``<corpus>``.
"""

from pathlib import Path

import pytest

from tractorlib import load_tires, load_tractor
from tractorlib.errors import DataFileError

CORPUS = Path(__file__).parent / "data_corpus"

# file -> the exact message (the corpus folder written as <corpus>)
EXPECTED = [
    (
        "binary.toml",
        "<corpus>/binary.toml: expected a UTF-8 text file, found byte 0x80 at offset 128 that is not UTF-8 (a binary file, or text in another encoding)",
    ),
    (
        "bool_for_number.toml",
        "<corpus>/bool_for_number.toml: key 'tractor.wheelbase_mm': expected a number in mm, found true",
    ),
    (
        "cg_beyond_wheelbase.toml",
        "<corpus>/cg_beyond_wheelbase.toml: key 'mass_properties.cg_ahead_of_rear_axle_mm' = 3000.0 mm is invalid: must be 0 < cg_ahead_of_rear_axle_mm < 2675 mm",
    ),
    (
        "conflicting_tables.toml",
        "<corpus>/conflicting_tables.toml: expected either a [mass_properties] table or a [measurements] table, found both: keep the one the tractor's CG and inertias should come from",
    ),
    (
        "directory.toml",
        "tractor data file not found: <corpus>/directory.toml is a directory, not a file",
    ),
    (
        "driven_as_text.toml",
        "<corpus>/driven_as_text.toml: key 'axles.rear.driven': expected true or false, found \"no\"",
    ),
    (
        "duplicate_key.toml",
        "<corpus>/duplicate_key.toml: key '(file)': expected valid TOML, found a syntax error at line 12, column 22: Cannot overwrite a value",
    ),
    (
        "efficiency_above_one.toml",
        "<corpus>/efficiency_above_one.toml: key 'drivetrain.efficiency' = 1.5 is invalid: must be 0 < efficiency <= 1",
    ),
    (
        "empty.toml",
        "<corpus>/empty.toml: expected a TOML data file, found an empty file",
    ),
    (
        "engine_lists_unequal.toml",
        "<corpus>/engine_lists_unequal.toml: key 'engine.torque_Nm': expected 3 values, one per speed, found [1360.0, 500.0] N m",
    ),
    (
        "engine_speed_negative.toml",
        "<corpus>/engine_speed_negative.toml: key 'engine.speed_rpm' = [-100.0, 2150.0, 2400.0] rpm is invalid: must be 0 <= speed_rpm <= 95493 rpm",
    ),
    (
        "engine_speed_text.toml",
        "<corpus>/engine_speed_text.toml: key 'engine.speed_rpm': expected a non-empty list of numbers in rpm, found [0.0, \"2150\", 2400.0]",
    ),
    (
        "engine_speeds_not_increasing.toml",
        "<corpus>/engine_speeds_not_increasing.toml: key 'engine.speed_rpm' = [0.0, 2400.0, 2150.0] rpm is invalid: must be strictly increasing",
    ),
    (
        "engine_table_misspelt.toml",
        "<corpus>/engine_table_misspelt.toml: unknown key 'engine_data' (did you mean 'engine'?); the file may hold: tractor, axles, mass_properties, measurements, hitch, engine, drivetrain",
    ),
    (
        "engine_torque_rising.toml",
        "<corpus>/engine_torque_rising.toml: key 'engine.torque_Nm' = [1360.0, 500.0, 600.0] N m is invalid: must be non-increasing above the peak-torque speed",
    ),
    (
        "front_tread_equal_tricycle.toml",
        "<corpus>/front_tread_equal_tricycle.toml: key 'tractor.front_tread_mm' = 2000.0 mm is invalid: must be < rear_tread_mm = 2000 mm for front_type 'tricycle' (a narrow front, sec. 14.9)",
    ),
    (
        "front_tread_negative.toml",
        "<corpus>/front_tread_negative.toml: key 'tractor.front_tread_mm' = -500.0 mm is invalid: must be >= 0 mm",
    ),
    (
        "front_tread_wider_tricycle.toml",
        "<corpus>/front_tread_wider_tricycle.toml: key 'tractor.front_tread_mm' = 2500.0 mm is invalid: must be < rear_tread_mm = 2000 mm for front_type 'tricycle' (a narrow front, sec. 14.9)",
    ),
    (
        "front_tread_wider_undeclared.toml",
        "<corpus>/front_tread_wider_undeclared.toml: key 'tractor.front_tread_mm' = 2500.0 mm is invalid: must be <= rear_tread_mm = 2000 mm: a front wider than the rear fits neither front type ('tricycle', narrower; 'wide', up to as wide)",
    ),
    (
        "front_type_unknown.toml",
        "<corpus>/front_type_unknown.toml: key 'tractor.front_type' = \"narrow\" is invalid: must be one of 'tricycle', 'wide'",
    ),
    (
        "front_type_wide_zero_tread.toml",
        "<corpus>/front_type_wide_zero_tread.toml: key 'tractor.front_tread_mm' = 0.0 mm is invalid: must be > 0 mm for front_type 'wide'",
    ),
    (
        "gear_ratio_negative.toml",
        "<corpus>/gear_ratio_negative.toml: key 'drivetrain.gear_ratios' = [-316.55, 221.11, 182.88, 145.6, 126.36, 111.34, 96.66, 84.13, 73.02, 64.35, 55.85, 49.92, 40.34, 28.84, 23.31] is invalid: must be 0 < gear_ratios <= 10000",
    ),
    (
        "gear_ratios_empty.toml",
        "<corpus>/gear_ratios_empty.toml: key 'drivetrain.gear_ratios': expected a non-empty list of numbers, found []",
    ),
    (
        "gravity_in_m_as_mm.toml",
        "<corpus>/gravity_in_m_as_mm.toml: key 'tractor.gravity_m_per_s2' = 9806.0 m/s^2 is invalid: must be 0 < gravity_m_per_s2 <= 30 m/s^2",
    ),
    (
        "gravity_nan.toml",
        "<corpus>/gravity_nan.toml: key 'tractor.gravity_mm_per_s2': expected a finite number (not nan or inf), found nan mm/s^2",
    ),
    (
        "gravity_negative.toml",
        "<corpus>/gravity_negative.toml: key 'tractor.gravity_mm_per_s2' = -9806.0 mm/s^2 is invalid: must be > 0 mm/s^2",
    ),
    (
        "gravity_too_big.toml",
        "<corpus>/gravity_too_big.toml: key 'tractor.gravity_mm_per_s2' = 98060.0 mm/s^2 is invalid: must be 0 < gravity_mm_per_s2 <= 30000 mm/s^2",
    ),
    (
        "gravity_zero.toml",
        "<corpus>/gravity_zero.toml: key 'tractor.gravity_mm_per_s2' = 0.0 mm/s^2 is invalid: must be > 0 mm/s^2",
    ),
    (
        "hitch_below_ground.toml",
        "<corpus>/hitch_below_ground.toml: key 'hitch.standard.below_rear_axle_mm' = 950.0 mm is invalid: must be < rear rolling radius = 891.4 mm (the hitch must be above the ground)",
    ),
    (
        "hitch_beyond_wheelbase.toml",
        "<corpus>/hitch_beyond_wheelbase.toml: key 'hitch.standard.behind_rear_axle_mm' = 3000.0 mm is invalid: must be < wheelbase_mm = 2675 mm (within the tractor's reach)",
    ),
    (
        "hitch_not_a_table.toml",
        "<corpus>/hitch_not_a_table.toml: key 'hitch.drawbar': expected a table with behind_rear_axle_* and below_rear_axle_*, found 3",
    ),
    (
        "hitch_too_far_behind.toml",
        "<corpus>/hitch_too_far_behind.toml: key 'hitch.standard.behind_rear_axle_mm' = 6000.0 mm is invalid: must be 0 <= behind_rear_axle_mm <= 5000 mm",
    ),
    (
        "lowest_above_high_idle.toml",
        "<corpus>/lowest_above_high_idle.toml: key 'engine.lowest_speed_rpm' = 2500.0 rpm is invalid: must be 0 <= lowest_speed_rpm < 2400 rpm",
    ),
    (
        "lowest_above_rated.toml",
        "<corpus>/lowest_above_rated.toml: key 'engine.lowest_speed_rpm' = 2200.0 rpm is invalid: must be < rated_speed_rpm = 2150 rpm: the engine must run from its lowest speed up through its rated speed",
    ),
    (
        "mass_properties_typo.toml",
        "<corpus>/mass_properties_typo.toml: unknown key 'mass_properties.cg_hieght_mm' (did you mean 'cg_above_rear_axle_mm'?); [mass_properties] may hold: mass_kg, cg_ahead_of_rear_axle_<m|mm|cm|in>, cg_above_rear_axle_<m|mm|cm|in>, pitch_inertia_kg_m2, rear_wheels_mass_kg, rear_wheels_inertia_kg_m2, yaw_inertia_kg_m2",
    ),
    (
        "missing_engine.toml",
        "<corpus>/missing_engine.toml: key 'engine': missing: expected the table [engine]",
    ),
    (
        "missing_name.toml",
        "<corpus>/missing_name.toml: key 'tractor.name': missing: expected a string",
    ),
    (
        "missing_rear_axle.toml",
        "<corpus>/missing_rear_axle.toml: key 'axles.rear': missing: expected the table [axles.rear]",
    ),
    (
        "no_mass_tables.toml",
        "<corpus>/no_mass_tables.toml: missing: expected a [mass_properties] table (the CG and inertias) or a [measurements] table (the weighings and pendulum test they are derived from)",
    ),
    (
        "no_standard_hitch.toml",
        "<corpus>/no_standard_hitch.toml: key 'hitch.standard': missing: expected a [hitch.standard] table (load_tractor uses it unless told otherwise), or pass hitch= one of 'drawbar', 'raised'",
    ),
    (
        "no_unit_suffix.toml",
        "<corpus>/no_unit_suffix.toml: key 'tractor.wheelbase': expected a length with a unit suffix: one of wheelbase_m, wheelbase_mm, wheelbase_cm, wheelbase_in (the units a file may use: tractorlib/data/README.md)",
    ),
    (
        "period_missing.toml",
        "<corpus>/period_missing.toml: key 'measurements.pendulum.period_s': missing: expected a time as period_s",
    ),
    (
        "period_too_short.toml",
        "<corpus>/period_too_short.toml: key 'measurements.pendulum.period_s' = 1.0 s is invalid: must be > 2.844 s (a point mass at pivot_to_cg = 2.0087 m swings that fast under gravity = 9.806 m/s^2; a real body swings slower)",
    ),
    (
        "pitch_inertia_below_wheels.toml",
        "<corpus>/pitch_inertia_below_wheels.toml: key 'mass_properties.pitch_inertia_kg_m2' = 1000.0 kg m^2 is invalid: must be >= 2926.33 kg m^2: the chassis inertia (I_yyt less the rear wheels' own and parallel-axis terms, problem 14.3) must be >= 0",
    ),
    (
        "pivot_below_cg.toml",
        "<corpus>/pivot_below_cg.toml: key 'measurements.pendulum.pivot_above_rear_axle_mm': expected a pivot above the CG (> 191.3 mm, the CG height the [measurements.raised_weighing] gives), found 100.0 mm",
    ),
    (
        "raised_load_above_weight.toml",
        "<corpus>/raised_load_above_weight.toml: key 'measurements.raised_weighing.rear_axle_load_kN': expected 0 to 99.9035 kN (the tractor's weight, the sum of the measurements.level_weighing axle loads), found 159.1881 kN",
    ),
    (
        "rated_power_in_W.toml",
        "<corpus>/rated_power_in_W.toml: key 'engine.rated_power_W' = 120.0 W is invalid: must be 0.5 to 1.05 times the 121.1 kW the engine curve gives at most (at 1700 rpm): 60.5 to 127.1 kW",
    ),
    (
        "rated_power_negative.toml",
        "<corpus>/rated_power_negative.toml: key 'engine.rated_power_kW' = -120.0 kW is invalid: must be > 0 kW",
    ),
    (
        "rated_power_too_high.toml",
        "<corpus>/rated_power_too_high.toml: key 'engine.rated_power_kW' = 1200.0 kW is invalid: must be 0.5 to 1.05 times the 121.1 kW the engine curve gives at most (at 1700 rpm): 60.5 to 127.1 kW",
    ),
    (
        "rated_power_zero.toml",
        "<corpus>/rated_power_zero.toml: key 'engine.rated_power_kW' = 0.0 kW is invalid: must be > 0 kW",
    ),
    (
        "rated_speed_above_high_idle.toml",
        "<corpus>/rated_speed_above_high_idle.toml: key 'engine.rated_speed_rpm' = 2500.0 rpm is invalid: must be 0 < rated_speed_rpm < 2400 rpm",
    ),
    (
        "rear_axle_misnamed.toml",
        "<corpus>/rear_axle_misnamed.toml: unknown key 'axles.back'; [axles] may hold: front, rear",
    ),
    (
        "stray_top_level_key.toml",
        "<corpus>/stray_top_level_key.toml: key 'wheelbase_mm': outside every table (a key above the first [table] line belongs to none): it belongs in [tractor], below its header",
    ),
    (
        "syntax_error_string.toml",
        "<corpus>/syntax_error_string.toml: key '(file)': expected valid TOML, found a syntax error at line 16, column 16: Illegal character '\\n'",
    ),
    (
        "syntax_error_table.toml",
        "<corpus>/syntax_error_table.toml: key '(file)': expected valid TOML, found a syntax error at line 49, column 32: Expected ']' at the end of a table declaration",
    ),
    (
        "text_for_number.toml",
        "<corpus>/text_for_number.toml: key 'measurements.pendulum.period_s': expected a number in s, found \"3.694\"",
    ),
    (
        "tires_construction_unknown.toml",
        "<corpus>/tires_construction_unknown.toml: key '\"18.4R42\".construction' = \"solid\" is invalid: must be one of 'radial', 'bias'",
    ),
    (
        "tires_cornering_stiffness_text.toml",
        '<corpus>/tires_cornering_stiffness_text.toml: key \'"18.4R42".cornering_stiffness_kN_per_rad\': expected a number in kN/rad, found "158"',
    ),
    (
        "tires_deflection_beyond_section.toml",
        "<corpus>/tires_deflection_beyond_section.toml: key '\"18.4R42\".deflection': the deflection law gives 889.2 mm at the rated load (30.89 kN per tyre), expected less than the section height (overall_diameter - rim_diameter)/2 = 397.6 mm: the tyre would be pressed flat onto its rim",
    ),
    (
        "tires_deflection_model_unknown.toml",
        '<corpus>/tires_deflection_model_unknown.toml: key \'"18.4R42".deflection.model\': expected "power_law" or "handbook", found "cubic"',
    ),
    (
        "tires_deflection_not_a_table.toml",
        "<corpus>/tires_deflection_not_a_table.toml: unknown key '\"18.4R42\".deflection_model' (did you mean 'deflection'?); [\"18.4R42\"] may hold: construction, description, section_width_<m|mm|cm|in>, overall_diameter_<m|mm|cm|in>, rim_diameter_<m|mm|cm|in>, static_loaded_radius_<m|mm|cm|in>, rolling_circumference_<m|mm|cm|in>, rated_load_<N|kN>, inflation_pressure_<Pa|kPa>, cornering_stiffness_<N_per_rad|kN_per_rad>, deflection",
    ),
    (
        "tires_deflection_too_small.toml",
        "<corpus>/tires_deflection_too_small.toml: key '\"18.4R42\".deflection': the deflection law gives 8.892e-05 m at the rated load (30.89 kN per tyre), expected at least 1% of the section height (overall_diameter - rim_diameter)/2 = 0.3976 m: a tyre that hardly deflects under its rated load is a unit or typing mistake",
    ),
    (
        "tires_empty.toml",
        '<corpus>/tires_empty.toml: expected one ["<size>"] table per tyre, found no tables',
    ),
    (
        "tires_exponent_too_big.toml",
        "<corpus>/tires_exponent_too_big.toml: key '\"18.4R42\".deflection.exponent' = 3.0 is invalid: must be 0 < exponent <= 2",
    ),
    (
        "tires_flat_at_static_load.toml",
        "<corpus>/tires_flat_at_static_load.toml: key '\"14.9R30\".deflection': the deflection law gives 346.4 mm at the static load (22.34 kN per tyre on the front axle of <corpus>/homework_tractor.toml), expected less than the section height (overall_diameter - rim_diameter)/2 = 327.5 mm: the tyre would be pressed flat onto its rim",
    ),
    (
        "tires_handbook_with_reference.toml",
        '<corpus>/tires_handbook_with_reference.toml: key \'"18.4R42".deflection.reference_deflection_mm\': not used by model = "handbook" (its law comes from overall_diameter, static_loaded_radius and rated_load): remove it, or use model = "power_law"',
    ),
    (
        "tires_loaded_radius_in_kg.toml",
        "<corpus>/tires_loaded_radius_in_kg.toml: key '\"18.4R42\".static_loaded_radius_kg': expected a length with a unit suffix: one of static_loaded_radius_m, static_loaded_radius_mm, static_loaded_radius_cm, static_loaded_radius_in (the units a file may use: tractorlib/data/README.md)",
    ),
    (
        "tires_loaded_radius_too_big.toml",
        "<corpus>/tires_loaded_radius_too_big.toml: key '\"18.4R42\".static_loaded_radius_mm' = 1000.0 mm is invalid: must be 533.4 < static_loaded_radius_mm < 931 mm",
    ),
    (
        "tires_missing_rated_load.toml",
        "<corpus>/tires_missing_rated_load.toml: key '\"18.4R42\".rated_load_<N|kN>': missing: expected a force as rated_load_N, rated_load_kN",
    ),
    (
        "tires_negative_width.toml",
        "<corpus>/tires_negative_width.toml: key '\"18.4R42\".section_width_mm' = -475.0 mm is invalid: must be 20 <= section_width_mm <= 3000 mm",
    ),
    (
        "tires_not_a_table.toml",
        "<corpus>/tires_not_a_table.toml: key 'size': expected a [\"size\"] table describing one tyre (a tyre file holds only tyre tables), found 3",
    ),
    (
        "tires_pressure_zero.toml",
        "<corpus>/tires_pressure_zero.toml: key '\"18.4R42\".inflation_pressure_kPa' = 0.0 kPa is invalid: must be 1 <= inflation_pressure_kPa <= 2000 kPa",
    ),
    (
        "tires_reference_load_zero.toml",
        "<corpus>/tires_reference_load_zero.toml: key '\"18.4R42\".deflection.reference_load_kN' = 0.0 kN is invalid: must be > 0 kN",
    ),
    (
        "tires_rim_too_big.toml",
        "<corpus>/tires_rim_too_big.toml: key '\"18.4R42\".rim_diameter_in' = 80.0 in is invalid: must be < overall_diameter = 73.3071 in",
    ),
    (
        "tires_syntax_error.toml",
        "<corpus>/tires_syntax_error.toml: key '(file)': expected valid TOML, found a syntax error at line 27, column 11: Expected ']' at the end of a table declaration",
    ),
    (
        "tires_unknown_key.toml",
        "<corpus>/tires_unknown_key.toml: unknown key '\"18.4R42\".section_widht_mm' (did you mean 'section_width_mm'?); [\"18.4R42\"] may hold: construction, description, section_width_<m|mm|cm|in>, overall_diameter_<m|mm|cm|in>, rim_diameter_<m|mm|cm|in>, static_loaded_radius_<m|mm|cm|in>, rolling_circumference_<m|mm|cm|in>, rated_load_<N|kN>, inflation_pressure_<Pa|kPa>, cornering_stiffness_<N_per_rad|kN_per_rad>, deflection",
    ),
    (
        "tires_unknown_key_deflection.toml",
        "<corpus>/tires_unknown_key_deflection.toml: unknown key '\"18.4R42\".deflection.exponnt' (did you mean 'exponent'?); [\"18.4R42\".deflection] may hold: model, reference_deflection_<m|mm|cm|in>, reference_load_<N|kN>, exponent, provenance",
    ),
    (
        "tires_utf16.toml",
        "<corpus>/tires_utf16.toml: expected a UTF-8 text file, found UTF-16 text (it starts with a UTF-16 byte-order mark); save it as UTF-8",
    ),
    (
        "tires_wrong_unit.toml",
        "<corpus>/tires_wrong_unit.toml: key '\"18.4R42\".rated_load_lbf': expected a force with a unit suffix: one of rated_load_N, rated_load_kN (the units a file may use: tractorlib/data/README.md)",
    ),
    (
        "two_units.toml",
        "<corpus>/two_units.toml: key 'tractor.wheelbase_m': expected one unit only, found wheelbase_m and wheelbase_mm both given",
    ),
    (
        "typo_rear_treads.toml",
        "<corpus>/typo_rear_treads.toml: unknown key 'tractor.rear_treads_mm' (did you mean 'rear_tread_mm'?); [tractor] may hold: name, description, source, gravity_<m_per_s2|mm_per_s2>, wheelbase_<m|mm|cm|in>, front_tread_<m|mm|cm|in>, rear_tread_<m|mm|cm|in>, front_type",
    ),
    (
        "tyre_count_float.toml",
        "<corpus>/tyre_count_float.toml: key 'axles.rear.tires': expected an integer, found 4.5",
    ),
    (
        "tyre_count_huge.toml",
        "<corpus>/tyre_count_huge.toml: key 'axles.rear.tires' = 40 is invalid: must be an integer 1..8",
    ),
    (
        "tyre_count_negative.toml",
        "<corpus>/tyre_count_negative.toml: key 'axles.front.tires' = -2 is invalid: must be an integer 1..8",
    ),
    (
        "tyre_count_zero.toml",
        "<corpus>/tyre_count_zero.toml: key 'axles.rear.tires' = 0 is invalid: must be an integer 1..8",
    ),
    (
        "tyre_name_not_text.toml",
        "<corpus>/tyre_name_not_text.toml: key 'axles.front.tire': expected a string, found 14.9",
    ),
    (
        "unknown_key_axle.toml",
        "<corpus>/unknown_key_axle.toml: unknown key 'axles.rear.drivn' (did you mean 'driven'?); [axles.rear] may hold: tire, tires, driven",
    ),
    (
        "unknown_key_drivetrain.toml",
        "<corpus>/unknown_key_drivetrain.toml: unknown key 'drivetrain.eficiency' (did you mean 'efficiency'?); [drivetrain] may hold: efficiency, gear_ratios, front_to_rear_ratio",
    ),
    (
        "unknown_key_engine.toml",
        "<corpus>/unknown_key_engine.toml: unknown key 'engine.rated_powr_kW' (did you mean 'rated_power_kW'?); [engine] may hold: speed_<rpm|rad_per_s>, torque_Nm, rated_power_<W|kW>, rated_speed_<rpm|rad_per_s>, lowest_speed_<rpm|rad_per_s>",
    ),
    (
        "unknown_key_hitch.toml",
        "<corpus>/unknown_key_hitch.toml: unknown key 'hitch.standard.behind_axle_mm' (did you mean 'behind_rear_axle_mm'?); [hitch.standard] may hold: behind_rear_axle_<m|mm|cm|in>, below_rear_axle_<m|mm|cm|in>",
    ),
    (
        "unknown_key_pendulum.toml",
        "<corpus>/unknown_key_pendulum.toml: unknown key 'measurements.pendulum.periode_s' (did you mean 'period_s'?); [measurements.pendulum] may hold: pivot_above_rear_axle_<m|mm|cm|in>, period_s",
    ),
    (
        "unknown_key_tractor.toml",
        "<corpus>/unknown_key_tractor.toml: unknown key 'tractor.wheelbse_mm' (did you mean 'wheelbase_mm'?); [tractor] may hold: name, description, source, gravity_<m_per_s2|mm_per_s2>, wheelbase_<m|mm|cm|in>, front_tread_<m|mm|cm|in>, rear_tread_<m|mm|cm|in>, front_type",
    ),
    (
        "unknown_measurement_table.toml",
        "<corpus>/unknown_measurement_table.toml: unknown key 'measurements.pendulm' (did you mean 'pendulum'?); [measurements] may hold: level_weighing, raised_weighing, pendulum, rear_wheel",
    ),
    (
        "unknown_table.toml",
        "<corpus>/unknown_table.toml: unknown key 'engin' (did you mean 'engine'?); the file may hold: tractor, axles, mass_properties, measurements, hitch, engine, drivetrain",
    ),
    (
        "unknown_tyre.toml",
        '<corpus>/unknown_tyre.toml: key \'axles.rear.tire\': expected a tyre named in <corpus>/tires.toml (one of "14.9R30", "18.4R42") (did you mean "18.4R42"?), found "18.4R38"',
    ),
    (
        "unknown_unit.toml",
        "<corpus>/unknown_unit.toml: key 'tractor.wheelbase_ft': expected a length with a unit suffix: one of wheelbase_m, wheelbase_mm, wheelbase_cm, wheelbase_in (the units a file may use: tractorlib/data/README.md)",
    ),
    (
        "utf16.toml",
        "<corpus>/utf16.toml: expected a UTF-8 text file, found UTF-16 text (it starts with a UTF-16 byte-order mark); save it as UTF-8",
    ),
    (
        "wheelbase_negative.toml",
        "<corpus>/wheelbase_negative.toml: key 'tractor.wheelbase_mm' = -2675.0 mm is invalid: must be > 0 mm",
    ),
    (
        "wheels_heavier_than_tractor.toml",
        "<corpus>/wheels_heavier_than_tractor.toml: key 'mass_properties.rear_wheels_mass_kg' = 20000.0 kg is invalid: must be 0 <= rear_wheels_mass_kg < 10188 kg",
    ),
    (
        "wrong_unit_kind.toml",
        "<corpus>/wrong_unit_kind.toml: key 'tractor.wheelbase_kg': expected a length with a unit suffix: one of wheelbase_m, wheelbase_mm, wheelbase_cm, wheelbase_in (the units a file may use: tractorlib/data/README.md)",
    ),
    (
        "yaw_inertia_negative.toml",
        "<corpus>/yaw_inertia_negative.toml: key 'mass_properties.yaw_inertia_kg_m2' = -30000.0 kg m^2 is invalid: must be > 0 kg m^2",
    ),
]


def _load(name):
    path = CORPUS / name
    if name == "tires_flat_at_static_load.toml":
        return load_tractor(CORPUS / "homework_tractor.toml", tires=path)
    if name.startswith("tires_"):
        return load_tires(path)
    return load_tractor(path, tires=CORPUS / "tires.toml")


def test_the_corpus_is_large_and_every_file_is_checked():
    files = {p.name for p in CORPUS.iterdir()} - {"tires.toml", "homework_tractor.toml"}
    files.discard("make_corpus.py")
    assert len(EXPECTED) >= 45
    assert files == {name for name, _ in EXPECTED}


def test_the_corpus_baseline_loads():
    assert load_tractor(CORPUS / "homework_tractor.toml") == load_tractor()


@pytest.mark.parametrize("name,message", EXPECTED, ids=[n for n, _ in EXPECTED])
def test_malformed_file_gives_its_exact_message(name, message):
    with pytest.raises(DataFileError) as info:
        _load(name)
    assert str(info.value).replace(str(CORPUS), "<corpus>") == message
    assert str(CORPUS / name) in str(info.value)  # the file, always
