# %% [markdown]
# # 14.14 Beyond the chapter: your own tractor, and a field check
#
# **What this section answers.** The chapter's analyses need a tractor described the way the
# homework describes one: weighings, a pendulum test, tyre handbook rows, an engine curve.
# Someone with a real machine has a brochure instead. This page builds a tractor from a spec
# sheet, says what had to be estimated and how much each estimate matters, checks the route
# on the homework tractor, and then asks the question the chapter cannot: how close are the
# Brixius relations (eqs 14.20-14.22) to a tractor measured in a field?
#
# Every model number on this page is computed when the page runs; the measured values are
# the published ones.

# %%
import numpy as np

import tractorlib as tl
from tractorlib import field, spec
from tractorlib.units import deg

# %% [markdown]
# ## Tyre sizes
#
# A tyre is named by its size. Three forms are read: bias inch sizes (`14.9-30`: 14.9 in
# section width, 30 in rim), radial inch sizes (`18.4R42`) and metric sizes (`480/70R34`:
# 480 mm width, 70 % aspect ratio, 34 in rim). The section height, overall diameter, static
# loaded radius, rolling radius and rated load follow from rules listed in
# `tractorlib.tire_size.RULES`, each with its source:

# %%
for key, rule in tl.tire_size.RULES.items():
    print(f"{key:22s} {rule}")

# %% [markdown]
# For the two homework tyres, the derived values next to the handbook rows printed with the
# problems (`tractorlib/data/tires.toml`):

# %%
# NBVAL_CHECK_OUTPUT
book = tl.load_tires()
for size in ("14.9R30", "18.4R42"):
    d, b = tl.tire_from_size(size), book[size]
    for name in ("section_width", "overall_diameter", "static_loaded_radius", "rolling_radius"):
        print(f"{size} {name:21s} {getattr(d, name):.4f} m  handbook {getattr(b, name):.4f} m")

# %% [markdown]
# A malformed size is refused with a message that says why:

# %%
try:
    tl.parse_tire_size("18.4/42")
except tl.InputError as err:
    print(err)

# %% [markdown]
# ## A spec sheet
#
# `tractorlib/data/homework_spec.toml` holds the homework tractor as a brochure would give it: mass,
# wheelbase, front axle load, drive, tyre sizes, the engine's torque table, gear ratios,
# drawbar height. No weighing with the front raised, no pendulum, no tyre rows.
# `tractor_from_spec` builds the tractor and lists every value it had to estimate:

# %%
hw = spec.tractor_from_spec(spec.load_spec(spec.HOMEWORK_SPEC))
print(hw.tractor)

# %%
print(hw.report())

# %% [markdown]
# The rules for the CG height, pitch inertia, rear wheels and hitch position are ratios taken
# from the homework tractor itself (no published rule was to hand offline), so on this
# tractor they return its own values by construction. What the round trip below tests is
# everything else: the tyre rules, and how the analyses take a tractor built this way.
#
# ## The round trip: the homework from its spec sheet
#
# Every homework answer computed twice, from the full data file and from the spec sheet
# (plus what the problems themselves give: the raised hitch of 14.5 and the cornering
# stiffnesses of 14.10). The largest relative difference in each problem:

# %%
# NBVAL_CHECK_OUTPUT
rows = spec.homework_round_trip()
worst = {}
for r in rows:
    if r["rel_diff"] is not None:
        p = r["id"].split(".")[0] + "." + r["id"].split(".")[1][:2].rstrip("abcdefg")
        worst[p] = max(worst.get(p, 0.0), abs(r["rel_diff"]))
print("  ".join(f"{p}: {w:.1%}" for p, w in worst.items()))

# %% [markdown]
# Where the differences come from:
#
# * **Statics and the drive line (14.4, 14.5, 14.8, 14.11)** agree to a fraction of a
#   percent: the loads follow from the mass, the axle load and the wheelbase, which the
#   sheet gives; the tyre radii follow from the size within the small errors shown above.
# * **Motion resistance (14.6, 14.7)** differs by a percent or two and the 4WD split
#   between the axles (14.7) by several percent: the tyre's deflection enters the mobility
#   number, and the spec route uses the handbook rated-point deflection law, where the data
#   file uses a law fitted to the book's printed answers (`tractorlib/data/TIRE_DEFLECTION.md`).
#   The 4WD split rests on two small slips whose difference the rolling radii set.
# * **Ride (14.9)** differs most: the spring rates are the slopes of the deflection law, so
#   the frequencies carry the law's difference directly.
#
# The test suite holds each answer group to its tolerance (`tests/test_spec.py`,
# `ROUND_TRIP`).
#
# ## How much each estimate matters
#
# Each estimated value changed by -20 % and +20 % in turn (for the efficiency and the
# rolling factor the losses and the radius reduction are changed, for high idle the governor
# regulation), the tractor rebuilt and the main answers recomputed: the drawbar-pull limits
# in gear 7 (stability, traction, power), the operating point at 30 kN (slip, speed,
# tractive efficiency) and the bounce-pitch frequencies. Entries are the changes in percent;
# a dash means the limit is not reached (infinite) in either case.

# %%
sens = spec.spec_sensitivity(hw.spec, 7, 30e3, 15 * deg)
print(sens.text())

# %% [markdown]
# On level ground with a steady pull the CG height moves no load between the axles
# (eqs 14.15-14.19 have no CG-height term without slope or acceleration), so its zero
# column is the physics, not a missing link. The tyre rules move the ride frequencies most;
# the hitch position moves the traction limit. The pitch inertia moves the ride only.
#
# ## A field check: the TX58 of Kim et al. (2022)
#
# Kim et al. (2022) measured a 4WD TX58 tractor with bias 14.9-30 rear and 11.2-20 front
# tyres ploughing three soils: drawbar pull, rear slip, tractive efficiency, travel speed and
# cone index, as means with their standard deviations ({cite}`Kim2022`; the values as
# transcribed with units in `data/kim2022.toml`, with their provenance). The paper does not
# report the static axle split, the tyre pressures, the hitch height, the ballast or the
# gear: `data/tx58_spec.toml` states what is assumed instead (60 % on the rear axle,
# 120/160 kPa, a 0.5 m hitch, as the repository that transcribed the data did), and the
# builder adds its own estimates:

# %%
tx = spec.tractor_from_spec(spec.load_spec(spec.TX58_SPEC))
print(tx.tractor)
print(tx.report())

# %% [markdown]
# At each soil's measured pull and cone index the model gives the rear slip and the
# tractive efficiency (drawbar power over axle power; neither needs the gear). The paper
# gives no gear, so the predicted speed is the no-slip speed implied by the measured speed
# and slip, times one minus the predicted slip: it tests the slip, not the drive line.

# %%
trials = field.load_field_trials(field.KIM2022)
comp = field.compare_field(tx.tractor, trials)
print(comp.text())

# %%
for r in comp.table():
    print(
        f"{r['soil']:10s}: slip error {100 * r['slip_error']:+.1f} points "
        f"({r['slip_rel_error']:+.0%}, {r['slip_in_sd']:+.1f} standard deviations); "
        f"tractive efficiency {100 * r['tractive_efficiency_error']:+.1f} points"
    )

# %% [markdown]
# ### How the comparison moves with every assumption
#
# The same comparison with each unreported value changed: the axle split, the inflation
# pressures, the hitch height, the mass (the paper gives 3894 kg in its text and 4072 kg in
# its Table 1), the front lead, a drawbar angle (the plough is mounted, so the pull is
# not level), and the builder's own tyre rules (the deflection at the rated load, the aspect
# ratio of the inch sizes).

# %%
variants = {
    "rear share 55 %": {"front_share": 0.45},
    "rear share 65 %": {"front_share": 0.35},
    "mass 4072 kg (Table 1)": {"mass": 4072.0},
    "inflation -20 %": {"front_inflation": 128e3, "rear_inflation": 96e3},
    "inflation +20 %": {"front_inflation": 192e3, "rear_inflation": 144e3},
    "hitch 0.40 m": {"hitch_height": 0.40},
    "hitch 0.60 m": {"hitch_height": 0.60},
    "front lead 0": {"front_lead": 0.0},
    "front lead 5 %": {"front_lead": 0.05},
    "drawbar angle 10 deg": {"drawbar_angle": 10 * deg},
    "tyre deflection -20 %": {"deflection_ratio": 0.8 * 0.22},
    "tyre deflection +20 %": {"deflection_ratio": 1.2 * 0.22},
    "aspect ratio 0.80": {"aspect_ratio": 0.80},
    "aspect ratio 0.90": {"aspect_ratio": 0.90},
}
fv = field.field_variants(tx.spec, trials, variants)
print(fv.text())

# %%
errors = [row["mean slip error"] for row in fv.table()]
print(
    f"mean slip error over the soils, across all {len(errors)} variants: "
    f"{min(errors):+.0%} to {max(errors):+.0%}"
)

# %% [markdown]
# ### Cone index as a soil measure
#
# The cone index that would make the model reproduce each soil's mean slip (a factor k on
# the measured CI, found by root-finding on one point per soil), next to the soils' ranking:

# %%
from scipy.optimize import brentq


def slip_gap(k, tr):
    return field.compare_field(tx.tractor, [tr], cone_index_factor=k).slip[0] - tr.slip


def k_for(tr):  # the smallest k on a grid with a steady state, then the root above it
    grid = np.geomspace(0.05, 5.0, 80)
    lo = next(k for k in grid if np.isfinite(slip_gap(k, tr)))
    return brentq(slip_gap, lo, 5.0, args=(tr,))


for tr in trials:
    k = k_for(tr)
    print(
        f"{tr.soil:10s} CI {tr.cone_index / 1e3:6.1f} kPa, measured slip "
        f"{100 * tr.slip:4.1f} %: k = {k:.3f}, effective CI {k * tr.cone_index / 1e3:.0f} kPa"
    )

# %% [markdown]
# One factor for all three soils, fitted to the three means with their own cone indexes
# (`calibrate_soil`): if cone index were a complete soil measure for this model, one factor
# would fit them all and the residuals would be within the measured spreads.

# %%
pulls = [tr.drawbar_pull for tr in trials]
cal = tl.calibrate_soil(
    tx.tractor,
    pulls,
    [tr.slip for tr in trials],
    [tr.cone_index for tr in trials],
    bounds=(0.01, 10.0),
)
print(cal.text())
print(
    "residuals, slip points:",
    np.round(100 * cal.residuals, 2),
    " measured sd:",
    [100 * tr.slip_sd for tr in trials],
)

# %% [markdown]
# And the other way round: one *effective* cone index for all three soils, ignoring the
# measured ones (the same fit, with every point given the soils' mean cone index):

# %%
mean_ci = np.mean([tr.cone_index for tr in trials])
one = tl.calibrate_soil(
    tx.tractor, pulls, [tr.slip for tr in trials], [mean_ci] * 3, bounds=(0.01, 10.0)
)
print(
    f"one effective cone index {one.factor * mean_ci / 1e3:.0f} kPa for all three soils; "
    f"residuals, slip points: {np.round(100 * one.residuals, 2)}"
)
print("measured cone index improves the fit over one value for all:", cal.rms < one.rms)

# %% [markdown]
# ### What the comparison shows
#
# The numbers above say it; in words:
#
# * With the paper's tractor and every assumption we tried, the textbook Brixius relations
#   **under-predict the rear slip on all three soils**, by the range printed above, far
#   outside the measured standard deviations. No single unreported value (axle split,
#   inflation, hitch height, mass, lead, drawbar angle, tyre rules) closes the gap; each
#   moves the predicted slip by much less than the error.
# * The tractive efficiency is predicted closer, because near peak efficiency it changes
#   slowly with slip; on the clay loam, where the measured slip is highest, the model's
#   efficiency is too high as well.
# * **Cone index does not rank these soils**: the clay loam has the highest cone index and
#   the highest slip. The factors that reproduce each soil differ, and one factor on the
#   measured cone index fitted to all three leaves residuals beyond the spreads. Compare
#   the effective cone indexes that reproduce each soil (printed above) and the fit with
#   one value for all three: for this model and these soils the measured cone index carries
#   no useful ranking; the soils differ in ways (moisture, plasticity, a plough working in
#   the soil the tyres run on) that a cone index alone does not carry into the Brixius
#   mobility number. For one field, a factor calibrated from a few measured points is the
#   honest fix; it is a correction of the model to that field, not a property of the soil.
#   (Three means and one free factor are little data: what the one-value fit shows is that
#   the pulls alone, on one effective soil, account for the slips as well as the measured
#   cone indexes do.)
# * Caveats: the field data are means of one tillage series per soil, transcribed by a third
#   party; the paper's own definition of slip (its reference for zero slip) and its measured
#   pull (a mounted plough's draft, not a drawbar pull at a fixed height) may differ from the
#   model's. The gap is larger than any of these is likely to explain, but it is one
#   tractor on three soils.
#
# ## Calibrating the soil for one field, and using it
#
# Given a few measured (pull, slip) points of a tractor on one field, `calibrate_soil` fits
# the factor and its uncertainty. Here the points are made from the TX58 model itself with
# a known factor (0.4) and a little noise, to show the fit recovering it:

# %%
# NBVAL_CHECK_OUTPUT
rng = np.random.default_rng(2022)
p = np.array([4e3, 7e3, 10e3, 13e3, 16e3])
s = tl.solve_forces(tx.tractor, p, cone_index=0.4 * 700e3).s_r + rng.normal(0, 0.004, p.size)
soil = tl.calibrate_soil(tx.tractor, p, s, 700e3)
print(soil.text())

# %% [markdown]
# A calibrated soil is used by passing `soil.cone_index(CI)` wherever an analysis takes a
# cone index: the drawbar-pull limits, the operating point, and the design layer (ballast
# for *this* field, not the book's):

# %%
from tractorlib import design

for label, ci in (("as measured", 700e3), ("calibrated", soil.cone_index(700e3))):
    lim = tl.max_drawbar_pull(tx.tractor, 1, cone_index=ci)
    op = tl.operating_point(tx.tractor, 10e3, 1, cone_index=ci)
    print(f"{label:12s} slip at 10 kN {100 * op.s_r:.1f} %")
    best = design.optimum_ballast(
        tx.tractor, design.Duty(10e3, 1, cone_index=ci), 400, 400, n=7, refine=2
    )
    print(
        f"{label:12s} traction limit {lim.traction / 1e3:5.1f} kN; best ballast front "
        f"{best.front_mass:4.0f} kg, rear {best.rear_mass:4.0f} kg, tractive efficiency "
        f"{best.value:.3f}"
    )

# %% [markdown]
# ## Your own tractor
#
# Copy `data/tx58_spec.toml`, write your brochure's values (every key carries its unit),
# leave out what the brochure does not give, and run
#
# ```
# python -m tractorlib spec my_tractor.toml --sensitivity
# ```
#
# It prints the derived tractor and tyres, every assumption with its rule, the chapter's main
# numbers, and how much each assumption moves them. In Python,
# `tl.tractor_from_spec(tl.load_spec("my_tractor.toml")).tractor` is a `Tractor` for every
# analysis of the chapter.
