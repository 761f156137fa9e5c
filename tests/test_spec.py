"""Tyre designations, spec-sheet tractors, their sensitivity table, the homework
round trip, soil calibration, the field comparison and the ``spec`` command."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import tractorlib as tl
from tractorlib.__main__ import main
from tractorlib.calibration import calibrate_soil
from tractorlib.errors import DataFileError, InputError
from tractorlib.field import KIM2022, compare_field, load_field_trials
from tractorlib.spec import (
    ASSUMED,
    HOMEWORK_SPEC,
    TX58_SPEC,
    SpecSheet,
    chapter_numbers,
    homework_round_trip,
    load_spec,
    spec_sensitivity,
    tractor_from_spec,
)
from tractorlib.statics import operating_point, solve_forces
from tractorlib.tire_size import parse_tire_size, tire_from_size

IN = 0.0254


# ------------------------------------------------------------------ tyre designations
@pytest.mark.parametrize(
    "text, construction, form, width, rim, aspect",
    [
        ("14.9-30", "bias", "inch", 14.9 * IN, 30 * IN, 0.85),
        ("11.2-20", "bias", "inch", 11.2 * IN, 20 * IN, 0.85),
        ("7.50-16", "bias", "inch", 7.5 * IN, 16 * IN, 0.85),
        ("18.4R42", "radial", "inch", 18.4 * IN, 42 * IN, 0.85),
        ("18.4r38", "radial", "inch", 18.4 * IN, 38 * IN, 0.85),
        (" 14.9 R 30 ", "radial", "inch", 14.9 * IN, 30 * IN, 0.85),
        ("480/70R34", "radial", "metric", 0.480, 34 * IN, 0.70),
        ("710/70R42", "radial", "metric", 0.710, 42 * IN, 0.70),
        ("IF 710/60R46", "radial", "metric", 0.710, 46 * IN, 0.60),
        ("VF600/70R30", "radial", "metric", 0.600, 30 * IN, 0.70),
        ("405/70-24", "bias", "metric", 0.405, 24 * IN, 0.70),
        ("600/55B26.5", "bias", "metric", 0.600, 26.5 * IN, 0.55),
    ],
)
def test_every_designation_form_parses(text, construction, form, width, rim, aspect):
    s = parse_tire_size(text)
    assert (s.construction, s.form) == (construction, form)
    assert s.section_width == pytest.approx(width, rel=1e-12)
    assert s.rim_diameter == pytest.approx(rim, rel=1e-12)
    assert s.aspect_ratio == pytest.approx(aspect, rel=1e-12)
    assert s.overall_diameter == pytest.approx(rim + 2 * aspect * width, rel=1e-12)


@pytest.mark.parametrize(
    "text, why",
    [
        ("18.4/42", "none of these forms"),
        ("18.4", "none of these forms"),
        ("R42", "none of these forms"),
        ("18.4R", "none of these forms"),
        ("480/70R", "none of these forms"),
        ("480-70R34", "none of these forms"),
        ("18,4R42", "none of these forms"),
        ("18.4X42", "none of these forms"),
        ("99.9R42", "section width of 99.9 in"),
        ("1.2-20", "section width of 1.2 in"),
        ("18.4R99", "rim diameter of 99 in"),
        ("18.4R2", "rim diameter of 2 in"),
        ("480/10R34", "aspect ratio of 10 %"),
        ("48/70R34", "section width of 48 mm"),
        ("4800/70R34", "section width of 4800 mm"),
    ],
)
def test_malformed_designation_names_parameter_and_value(text, why):
    with pytest.raises(InputError) as err:
        parse_tire_size(text)
    assert err.value.name == "designation"
    assert repr(text.strip()) in str(err.value)
    assert why in str(err.value)
    assert "'14.9-30' (bias)" in str(err.value)  # says what a valid one looks like


@pytest.mark.parametrize("bad", [None, 18.4, "", "   ", b"18.4R42", ["18.4R42"]])
def test_designation_of_wrong_type(bad):
    with pytest.raises(InputError, match="designation"):
        parse_tire_size(bad)


def test_metric_size_refuses_an_assumed_aspect_ratio():
    with pytest.raises(InputError, match="aspect_ratio .* metric"):
        parse_tire_size("480/70R34", aspect_ratio=0.8)


# The handbook rows printed with the homework (tractorlib/data/tires.toml) against the
# rules of tractorlib.tire_size. Tolerances: what the rules give, stated in the module.
@pytest.mark.parametrize(
    "field, rel",
    [
        ("rim_diameter", 1e-12),  # exact: the designation's rim
        ("section_width", 0.021),  # nominal width; the handbook's is 1.6-2.0 % wider
        ("overall_diameter", 0.009),  # 85 series: -0.8 % (14.9R30), -0.04 % (18.4R42)
        ("section_height", 0.018),
        ("static_loaded_radius", 0.004),
        ("rolling_radius", 0.003),
        ("rated_load", 0.05),  # a crude rule, used only for the deflection law's rated point
    ],
)
@pytest.mark.parametrize("size", ["14.9R30", "18.4R42"])
def test_derived_homework_tyres_against_the_data_file(size, field, rel):
    derived, book = tire_from_size(size), tl.load_tires()[size]
    assert getattr(derived, field) == pytest.approx(getattr(book, field), rel=rel)


def test_derived_tyre_follows_its_rules():
    t = tire_from_size("480/70R34", inflation_pressure=160e3)
    d, h = 34 * IN + 2 * 0.7 * 0.48, 0.7 * 0.48
    assert t.overall_diameter == pytest.approx(d)
    assert t.static_loaded_radius == pytest.approx(d / 2 - 0.22 * h)
    assert t.rolling_radius == pytest.approx(0.96 * d / 2)
    assert t.rated_load == pytest.approx(0.27 * 160e3 * 0.48 * d)
    # the handbook rated-point law: d/2 - static loaded radius at the rated load
    assert t.deflection(t.rated_load) == pytest.approx(0.22 * h)


# ------------------------------------------------------------------- spec-sheet tractor
def test_homework_spec_builds_the_sheets_values():
    st = tractor_from_spec(load_spec(HOMEWORK_SPEC))
    t, book = st.tractor, tl.load_tractor()
    assert t.mass == pytest.approx(book.mass, rel=1e-4)
    assert t.cg_ahead == pytest.approx(book.cg_ahead, rel=1e-6)  # from the front axle load
    assert t.drivetrain.gear_ratios == book.drivetrain.gear_ratios
    assert t.drivetrain.engine.torques == book.drivetrain.engine.torques
    assert t.cg_above_ground == pytest.approx(1.215 * t.r_r)  # the stated rule
    assert t.pitch_inertia == pytest.approx(t.mass * (0.62 * t.wheelbase) ** 2)
    names = {a.name for a in st.assumptions}
    # the sheet gives the efficiency, inflation, hitch height and engine table: not assumed
    assert not names & {"efficiency", "rear_inflation", "hitch_height", "torque_rise"}
    assert {"cg_height", "pitch_inertia", "deflection_ratio", "hitch_behind"} <= names
    assert all(a.rule for a in st.assumptions)


def test_tx58_spec_assumes_what_the_paper_does_not_report():
    st = tractor_from_spec(load_spec(TX58_SPEC))
    t = st.tractor
    assert t.is_four_wheel_drive
    assert t.static_axle_loads[1] / t.weight == pytest.approx(0.60)
    assert t.cg_above_ground - t.cg_height == pytest.approx(t.r_r)
    r_f, r_r = t.r_f, t.r_r
    lead = st.assumption("front_lead").value
    assert t.drivetrain.front_to_rear_ratio == pytest.approx(r_f / (r_r * (1 + lead)))
    # no torque table: rated torque at rated speed, a 25 % rise at 0.65 of it
    e, spec = t.drivetrain.engine, st.spec
    assert float(e.torque(spec.rated_speed)) * spec.rated_speed == pytest.approx(35.6e3)
    assert e.max_running_torque == pytest.approx(1.25 * 35.6e3 / spec.rated_speed)
    names = [a.name for a in st.assumptions]
    assert "travel_speed" in names and "front_lead" in names
    assert "rear_inflation" not in names  # given (as the repository's assumption) in the file


def test_front_axle_load_or_share_not_both():
    s = load_spec(HOMEWORK_SPEC)
    with pytest.raises(InputError, match="front_share"):
        dataclasses.replace(s, front_share=0.45)
    with pytest.raises(InputError, match="front_share"):
        dataclasses.replace(s, front_axle_load=None)


def test_overrides_only_for_assumptions():
    s = load_spec(HOMEWORK_SPEC)
    with pytest.raises(InputError, match="overrides"):
        tractor_from_spec(s, {"efficiency": 0.9})  # on the sheet
    with pytest.raises(InputError, match="overrides"):
        tractor_from_spec(s, {"wheelbase": 2.0})  # not an assumption
    t = tractor_from_spec(s, {"cg_height": 1.2}).tractor
    assert t.cg_above_ground == pytest.approx(1.2)


def test_load_spec_errors_name_file_and_key(tmp_path):
    text = HOMEWORK_SPEC.read_text()
    p = tmp_path / "s.toml"
    p.write_text(text.replace("wheelbase_mm", "wheelbse_mm"))
    with pytest.raises(DataFileError, match="wheelbse_mm.*did you mean 'wheelbase_mm'"):
        load_spec(p)
    p.write_text(text.replace('rear = "18.4R42"', 'rear = "18.4/42"'))
    with pytest.raises(DataFileError, match="18.4/42"):
        load_spec(p)
    with pytest.raises(DataFileError, match="not found"):
        load_spec(tmp_path / "none.toml")


def test_all_values_from_the_sheet_are_not_assumed():
    s = dataclasses.replace(
        load_spec(TX58_SPEC), cg_height=0.8, pitch_inertia=7000.0, hitch_behind=0.7
    )
    names = {a.name for a in tractor_from_spec(s).assumptions}
    assert not names & {"cg_height", "pitch_inertia", "hitch_behind", "hitch_height"}


# --------------------------------------------------------------------- the round trip
#: tolerance of the round trip, per answer group (see the notebook 14-14 for why)
ROUND_TRIP = [
    ("14.1", 0.006),  # CG height: the 1.215 r_r rule on the derived rolling radius
    ("14.2", 0.001),
    ("14.3", 0.01),  # chassis inertia: the rear-wheel rule
    ("14.4", 0.002),
    ("14.5", 0.002),
    ("14.6a.TF", 0.025),  # motion resistance: handbook-rule deflection vs fitted law
    ("14.6", 0.003),
    ("14.7.TF", 0.02),
    ("14.7.F", 0.06),  # the 4WD split between the axles: slips of 4 %, sensitive to radii
    ("14.7.s", 0.08),
    ("14.7", 0.001),
    ("14.8", 0.002),
    ("14.9", 0.095),  # spring rates and ride: the deflection law (fitted vs rule) 5-9 %
    ("14.10", 1e-3),
    ("14.11", 0.002),
]


def _tolerance(answer_id):
    for prefix, tol in ROUND_TRIP:
        if answer_id.startswith(prefix):
            return tol
    raise AssertionError(answer_id)


def test_homework_round_trip_within_its_tolerance():
    rows = homework_round_trip()
    assert len(rows) == len(tl.homework.solve_all())
    for r in rows:
        if r["rel_diff"] is None:
            assert r["spec"] == r["data_file"], r["id"]
            continue
        tol = _tolerance(r["id"])
        assert abs(r["rel_diff"]) <= tol, (r["id"], r["rel_diff"], tol)
    # and the differences are real: the ride answers do move (the deflection law differs)
    f1 = next(r for r in rows if r["id"] == "14.9a.f1")
    assert abs(f1["rel_diff"]) > 0.01


# ------------------------------------------------------------------------ sensitivity
def test_sensitivity_table_reproduced_row_by_row():
    spec, alpha = load_spec(HOMEWORK_SPEC), math.radians(15)
    s = spec_sensitivity(spec, 7, 30e3, alpha)
    base = tractor_from_spec(spec)
    assert len(s.rows) == 2 * len(base.assumptions)
    table = {(r["assumption"], r["change"]): r for r in s.table()}
    for name, dx in [("deflection_ratio", 0.2), ("pitch_inertia", -0.2), ("hitch_behind", 0.2)]:
        value = base.assumption(name).value * (1 + dx)
        t = tractor_from_spec(spec, {name: value}).tractor
        n = chapter_numbers(t, 7, 30e3, alpha)
        for key in ("traction", "slip", "f1", "f2"):
            want = 100 * (getattr(n, key) / getattr(s.base, key) - 1)
            assert table[(name, dx)][key] == pytest.approx(want, rel=1e-9, abs=1e-12)


def test_sensitivity_follows_the_physics():
    spec = load_spec(HOMEWORK_SPEC)
    table = {(r["assumption"], r["change"]): r for r in spec_sensitivity(spec, 7, 30e3).table()}
    # level ground, steady pull: the CG height moves no load (eqs 14.15-14.19) ...
    for key in ("traction", "slip", "travel_speed"):
        assert table[("cg_height", 0.2)][key] == pytest.approx(0.0, abs=1e-9)
    # ... the pitch inertia only the ride, and a larger one lowers the pitch frequency
    assert table[("pitch_inertia", 0.2)]["slip"] == pytest.approx(0.0, abs=1e-12)
    assert table[("pitch_inertia", 0.2)]["f1"] < 0
    # a stiffer tyre (less deflection at the rated load) raises both frequencies
    assert table[("deflection_ratio", -0.2)]["f1"] > 5
    assert table[("deflection_ratio", -0.2)]["f2"] > 5
    # the hitch further behind the rear axle takes more load off the front: the stability
    # limit is not reached in gear 7 (inf), so only finite entries are numbers
    assert table[("hitch_behind", 0.2)]["stability"] is None


def test_sensitivity_perturbation_of_bounded_quantities():
    st = tractor_from_spec(load_spec(TX58_SPEC))
    eff = st.assumption("efficiency")
    assert eff.changed(0.2) == pytest.approx(1 - 0.15 * 1.2)  # losses +20 %
    idle = st.assumption("high_idle")
    assert idle.changed(-0.2) == pytest.approx(1 + 0.1 * 0.8)
    rows = spec_sensitivity(load_spec(TX58_SPEC), 1, 8e3, 0.0, 700e3).table()
    assert all(r["note"] == "" for r in rows), [r["note"] for r in rows if r["note"]]


def test_every_assumption_has_a_rule():
    for name, (_default, _unit, rule, perturb) in ASSUMED.items():
        assert rule and perturb in ("x", "1-x", "x-1"), name


# ------------------------------------------------------------------------ calibration
@pytest.mark.parametrize("k", [0.35, 0.6, 1.0, 2.5])
def test_calibration_recovers_a_known_factor_from_slips(k):
    t = tl.load_tractor()
    pulls = np.array([10e3, 20e3, 30e3, 45e3])
    slips = solve_forces(t, pulls, cone_index=k * 1750e3).s_r
    cal = calibrate_soil(t, pulls, slips, 1750e3)
    assert cal.factor == pytest.approx(k, rel=1e-6)
    assert cal.rms < 1e-8
    assert cal.interval[0] <= cal.factor <= cal.interval[1]


def test_calibration_from_speeds_and_per_point_cone_index():
    t = tl.load_tractor()
    pulls = np.array([10e3, 25e3, 40e3])
    ci = np.array([1200e3, 1500e3, 1900e3])
    speeds = operating_point(t, pulls, 7, cone_index=0.7 * ci).travel_speed
    cal = calibrate_soil(t, pulls, speeds, ci, measure="speed", gear=7)
    assert cal.factor == pytest.approx(0.7, rel=1e-5)


def test_calibration_with_noise_brackets_the_truth():
    t = tl.load_tractor()
    pulls = np.linspace(10e3, 50e3, 8)
    slips = solve_forces(t, pulls, cone_index=0.6 * 1750e3).s_r
    noisy = slips + np.random.default_rng(3).normal(0, 0.003, pulls.size)
    cal = calibrate_soil(t, pulls, noisy, 1750e3)
    assert cal.interval[0] < 0.6 < cal.interval[1]
    assert cal.interval[1] / cal.interval[0] > 1.01  # a real spread, not a point
    assert cal.residuals == pytest.approx(cal.predicted - cal.measured)
    with pytest.raises(ValueError):
        cal.residuals[0] = 0.0  # read-only


def test_calibration_refuses_one_point():
    with pytest.raises(InputError, match="at least 2 points"):
        calibrate_soil(tl.load_tractor(), [20e3], [0.05], 1750e3)


def test_calibration_refuses_all_zero_pulls():
    with pytest.raises(InputError, match="zero pull") as err:
        calibrate_soil(tl.load_tractor(), [0.0, 0.0, 0.0], [0.01, 0.012, 0.011], 1750e3)
    assert err.value.name == "drawbar_pull"


def test_calibration_refuses_a_factor_at_the_bound():
    t = tl.load_tractor()
    pulls = np.array([10e3, 20e3, 30e3])
    slips = solve_forces(t, pulls, cone_index=5 * 1750e3).s_r
    with pytest.raises(InputError, match="at the bound") as err:
        calibrate_soil(t, pulls, slips, 1750e3, bounds=(0.1, 2.0))
    assert err.value.name == "bounds"


def test_calibration_needs_a_gear_for_speeds():
    with pytest.raises(InputError, match="gear"):
        calibrate_soil(tl.load_tractor(), [1e4, 2e4], [2.0, 1.9], 1750e3, measure="speed")


def test_calibrated_soil_in_the_design_layer():
    from tractorlib.design import Duty, optimum_ballast

    t = tl.load_tractor()
    pulls = np.array([15e3, 30e3, 45e3])
    slips = solve_forces(t, pulls, cone_index=0.5 * 1750e3).s_r
    cal = calibrate_soil(t, pulls, slips, 1750e3)
    soft = optimum_ballast(t, Duty(30e3, 7, cone_index=cal.cone_index(1750e3)), n=5, refine=1)
    book = optimum_ballast(t, Duty(30e3, 7, cone_index=1750e3), n=5, refine=1)
    assert cal.cone_index(1750e3) == pytest.approx(0.5 * 1750e3, rel=1e-6)
    assert soft.status == book.status == "ok"
    # on the softer (calibrated) field the same duty is done less efficiently
    assert soft.value < book.value


# ------------------------------------------------------------------ field comparison
def test_field_data_as_published():
    trials = load_field_trials(KIM2022)
    assert [t.soil for t in trials] == ["sandy loam", "loam", "clay loam"]
    assert [t.cone_index for t in trials] == [698.7e3, 563.2e3, 864.7e3]
    assert [t.slip for t in trials] == [0.095, 0.134, 0.223]
    assert [t.slip_sd for t in trials] == [0.005, 0.024, 0.038]
    assert [t.drawbar_pull_sd for t in trials] == [1.4e3, 2.5e3, 2.5e3]


def test_field_tractive_efficiency_equals_the_operating_points():
    t = tractor_from_spec(load_spec(TX58_SPEC)).tractor
    trials = load_field_trials(KIM2022)
    c = compare_field(t, trials)
    for i, tr in enumerate(trials):
        op = operating_point(t, tr.drawbar_pull, 1, cone_index=tr.cone_index)
        assert c.tractive_efficiency[i] == pytest.approx(op.tractive_efficiency, rel=1e-9)
        assert c.slip[i] == pytest.approx(op.s_r, rel=1e-12)
        v0 = tr.travel_speed / (1 - tr.slip)
        assert c.travel_speed[i] == pytest.approx(v0 * (1 - op.s_r), rel=1e-12)


def test_field_comparison_with_a_calibrated_factor_moves_slip():
    t = tractor_from_spec(load_spec(TX58_SPEC)).tractor
    trials = load_field_trials(KIM2022)
    base, soft = compare_field(t, trials), compare_field(t, trials, cone_index_factor=0.4)
    assert np.all(soft.slip > base.slip)


# ------------------------------------------------------------------------- command line
def test_spec_command(capsys):
    assert main(["spec", str(TX58_SPEC), "--pull", "8.1", "--cone-index", "698.7"]) == 0
    out = capsys.readouterr().out
    assert "TX58" in out and "assumed (not on the sheet)" in out and "cg_height" in out
    assert "drawbar-pull limits" in out and "bounce-pitch frequencies" in out
    assert "14.9-30 x2: bias" in out


def test_spec_command_sensitivity(capsys):
    assert main(["spec", str(HOMEWORK_SPEC), "--gear", "7", "--sensitivity"]) == 0
    out = capsys.readouterr().out
    assert "deflection_ratio" in out and "+20%" in out


def test_spec_command_errors(capsys, tmp_path):
    assert main(["spec", str(tmp_path / "none.toml")]) == 2
    assert "error:" in capsys.readouterr().err
    assert main(["spec", str(HOMEWORK_SPEC), "--gear", "99"]) == 2
    assert "gear = 99" in capsys.readouterr().err


def test_spec_sheet_type_checks():
    s = load_spec(HOMEWORK_SPEC)
    with pytest.raises(InputError, match="front_tire"):
        dataclasses.replace(s, front_tire="14.9/30")
    with pytest.raises(InputError, match="drive"):
        dataclasses.replace(s, drive="AWD")
    with pytest.raises(InputError, match="travel_speeds"):
        dataclasses.replace(s, travel_speeds=(2.0,))
    assert isinstance(s, SpecSheet)


def test_field_variants_rebuild_the_tractor():
    from tractorlib.field import field_variants

    spec, trials = load_spec(TX58_SPEC), load_field_trials(KIM2022)
    fv = field_variants(spec, trials, {"heavy": {"mass": 4072.0}, "steep": {"drawbar_angle": 0.2}})
    heavy = tractor_from_spec(dataclasses.replace(spec, mass=4072.0)).tractor
    assert fv.comparisons[1].slip == pytest.approx(compare_field(heavy, trials).slip)
    base = tractor_from_spec(spec).tractor
    assert fv.comparisons[2].slip == pytest.approx(compare_field(base, trials, 0.2).slip)
    assert "mean error" in fv.text()
    with pytest.raises(InputError, match="wheel_base"):
        field_variants(spec, trials, {"x": {"wheel_base": 2.0}})


def test_the_field_pages_words_still_hold():
    """Notebook 14-14 states in words what its numbers show; if the model changes, this
    says the words need a look: the slip is under-predicted on every soil under every
    variant tried, by more than any variant moves it, and one effective cone index fits the
    three soils at least as well as a factor on the measured ones."""
    from tractorlib.field import field_variants

    spec, trials = load_spec(TX58_SPEC), load_field_trials(KIM2022)
    fv = field_variants(
        spec,
        trials,
        {
            "share": {"front_share": 0.35},
            "mass": {"mass": 4072.0},
            "pressure": {"front_inflation": 192e3, "rear_inflation": 144e3},
            "hitch": {"hitch_height": 0.6},
            "lead": {"front_lead": 0.0},
            "angle": {"drawbar_angle": math.radians(10)},
        },
    )
    base = fv.comparisons[0]
    measured = np.array([tr.slip for tr in trials])
    for c in fv.comparisons:
        assert np.all(c.slip < measured)
        assert np.max(np.abs(c.slip - base.slip)) < np.min(measured - base.slip)
    t = tractor_from_spec(spec).tractor
    pulls, slips = [tr.drawbar_pull for tr in trials], measured
    ci = [tr.cone_index for tr in trials]
    on_measured = calibrate_soil(t, pulls, slips, ci, bounds=(0.01, 10.0))
    one_value = calibrate_soil(t, pulls, slips, [np.mean(ci)] * 3, bounds=(0.01, 10.0))
    assert one_value.rms <= on_measured.rms


def test_field_variants_take_the_builders_assumptions():
    from tractorlib.field import field_variants

    spec, trials = load_spec(TX58_SPEC), load_field_trials(KIM2022)
    fv = field_variants(spec, trials, {"stiff": {"deflection_ratio": 0.15}})
    stiff = tractor_from_spec(spec, {"deflection_ratio": 0.15}).tractor
    assert fv.comparisons[1].slip == pytest.approx(compare_field(stiff, trials).slip)
    assert not np.allclose(fv.comparisons[1].slip, fv.comparisons[0].slip)
