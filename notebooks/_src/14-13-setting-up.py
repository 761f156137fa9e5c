# %% [markdown]
# # 14.13 Beyond the chapter: setting up the tractor
#
# **What this section answers.** The chapter analyses a tractor that is already set up. A
# driver or a designer has to choose the set-up: how much ballast, front or rear, and (for
# 4WD) the gearing between the axles. This page uses the chapter's analyses together to make
# those choices, for the homework tractor pulling 30 kN in seventh gear on the homework soil.

# %% tags=["prose"]
import numpy as np

import tractorlib as tl
from tractorlib import design
from tractorlib.units import deg, kN

t = tl.load_tractor()
duty = design.Duty(30 * kN, 7, drawbar_angle=15 * deg, cone_index=1750e3)
base = design.ballast_study(t, duty, 0.0, [0.0])  # the tractor as it is, at the duty

# %% [markdown]
# ## Ballast is a mass at a point
#
# A front weight hangs on the chassis; a wheel weight or tyre liquid turns with the rear
# wheels. Adding either changes the mass, the CG and the pitch inertia (the composite-body
# relations of section 14.11). Taking it off again gives back the original tractor (to
# rounding).

# %%
# NBVAL_CHECK_OUTPUT
b = [design.front_weights(500.0, t), design.rear_wheel_weights(800.0)]
t2 = design.add_ballast(t, *b)
print(round(t2.mass), round(t2.cg_ahead, 3), round(t2.pitch_inertia))
back = design.remove_ballast(t2, *b)
print(abs(back.pitch_inertia - t.pitch_inertia) < 1e-12 * t.pitch_inertia)

# %% [markdown]
# The homework tractor is nose-heavy at rest. Its front tyres already carry more than their
# rated load before any ballast goes on (at rest, and so also in transport, where there is no
# pull to take load off them; at transport speed a tyre's rating is usually lower still):

# %% tags=["prose"]
# NBVAL_CHECK_OUTPUT
setup = design.check_setup(t)
print(setup.context)

# %% [markdown]
# ## The ballast app
#
# Move the front and rear ballast and the pull. The readout gives the tractive efficiency and
# slip, and every margin: front share under the pull (steering), tyre loads, the front-lift
# pull of eq. 14.21, the pitch rate of eq. 14.29, the overturn speed of eq. 14.53 and the
# ride frequencies of eq. 14.44.

# %%
from tractorlib import widgets

# %% tags=["widget", "nbval-ignore-output"]
widgets.ballast_app()

# %% tags=["static-twin"]
widgets.static_ballast()

# %% [markdown]
# ## The worked example: 30 kN in seventh gear
#
# Rear ballast lowers the slip, but the tractive efficiency falls slightly. Each kilogram
# also adds rolling resistance, and at {{ fmt(base.slip[0], ".0%") }} slip there is little slip
# loss left to save:

# %%
# NBVAL_CHECK_OUTPUT
s = design.ballast_study(t, duty, 0.0, [0.0, 1000.0, 3000.0])
print(np.round(s.tractive_efficiency, 3), np.round(s.slip, 3))

# %% [markdown]
# The constrained optimum: slip at most 15 %, front share under load at least 20 %, tyres
# within their rating **under the pull**. That is the load-rating convention the optimiser uses:
# it checks each tyre at the working duty only, where weight transfer has taken the front tyres
# down to {{ fmt(base.front_load_ratio[0], ".0%") }} of their rating. At rest and in transport
# they are at {{ fmt(setup.front_load_ratio, ".0%") }} (above), which no ballast choice here
# fixes; only taking nose weight off would. Under that convention nothing binds, and the best
# choice is (almost) no ballast:

# %%
# NBVAL_CHECK_OUTPUT
o = design.optimum_ballast(t, duty, 2000.0, 3000.0, slip=(0.0, 0.15))
print(o.status, round(o.front_mass), round(o.rear_mass), round(o.value, 4))
print([k for k, v in o.binding.items() if v])

# %% [markdown]
# If the nose weight were removable, taking 1000 kg off the front would raise the
# efficiency. The static split would then move from {{ fmt(setup.front_share, ".0%") }} front to
# {{ fmt(o2.study.front_share_static, ".0%") }}:

# %% tags=["prose"]
# NBVAL_CHECK_OUTPUT
o2 = design.optimum_ballast(t, duty, 2000.0, 3000.0, front_min=-1000.0)
print(round(o2.front_mass), round(o2.value, 4), round(float(o2.study.front_share_static), 3))

# %% [markdown]
# If you want speed (drawbar power) rather than efficiency, the answer turns around. The
# rear ballast goes up to the end of the range, for
# {{ fmt(o3.value / base.drawbar_power[0] - 1, ".1%") }} more power:

# %% tags=["prose"]
# NBVAL_CHECK_OUTPUT
o3 = design.optimum_ballast(t, duty, 2000.0, 3000.0, "drawbar_power")
print(round(o3.rear_mass), round(o3.value / 1e3, 1), o3.at_bound["rear_max"])

# %% [markdown]
# **Compared with ASABE D497.** The static weight-split guidance attributed to ASABE D497
# (*Agricultural Machinery Management Data*; we have not been able to check which edition the
# commonly quoted figures come from, so take them as approximate) is, for **towed** implements:
# 2WD tractors about 25–30 % of the weight on the front and 70–75 % on the rear; MFWD about
# 35–40 % front and 60–65 % rear; 4WD about 55–60 % front and 40–45 % rear. The split depends on
# the implement type: semi-mounted and fully mounted implements carry part of their weight on
# the tractor's rear axle and transfer more load there, so the recommended static rear share is
# lower for them (and higher front shares are advised for mounted work). Our duty is a towed
# pull, so the towed figures apply. The homework tractor carries
# {{ fmt(setup.front_share, ".0%") }} on the front at rest, far more than the 2WD guidance.
#
# The practice literature also gives the operator a slip target to ballast by: roughly
# 10–15 % for 2WD and 8–12 % for MFWD on firm soil; a tractor slipping less than that is
# over-ballasted for its duty. At the duty here the rear tyres slip
# {{ fmt(base.slip[0], ".1%") }}, below the 2WD band: the slip rule, too, says "remove weight".
# The analysis and both rules agree on the direction: this tractor should not carry front
# weights, and the best move for efficiency is to take nose weight off, towards
# {{ fmt(o2.study.front_share_static, ".0%") }} front. They differ on the amount. At this light
# duty (a pull of {{ fmt(duty.drawbar_pull / t.weight, ".2f") }} times the weight) weight
# transfer already brings the front share down to {{ fmt(base.front_share[0], ".0%") }} under
# load. Ballast then buys little, and rear ballast mainly trades efficiency for speed. The
# guidance is a rule for heavy draft, while the analysis answers for one duty, soil and gear.
#
# ## The 4WD lead, and problem 14.7's question
#
# *"If you were setting this ratio [G_f/G_r], what would be a logical way to determine it?"*
# Start from the theoretical speeds. The front wheels run at `r_f/G_f` and the rear at `r_r/G_r`
# (per unit engine speed), so `G_f/G_r = r_f/r_r` (rolling radii under load) makes them equal and
# the slips equal. Then check the light duties. Any lead that the working pull absorbs makes the
# axles fight at low pull: one axle brakes, and power circulates through the drive line
# (`P_c = -F_i r_i w_i` of the braking axle). So a logical designer matches the loaded radii on
# the soil the tractor works, then adds only as much front lead as the lightest duty absorbs
# without wind-up. That lead allows for tyre wear, inflation and the longer path of the front
# wheels in a turn.
#
# **The assumption behind the number below.** The study's light duty is a pull of
# {{ fmt(ls.light_pull / kN, ".0f") }} kN, i.e. driving with the front axle engaged and no
# load, as on a headland or the road. On the road MFWD is normally disengaged, and then only the
# headland counts; the homework quotes 1–5 % lead as common practice. So read the
# recommendation as "the least lead that causes no wind-up when running light with the front
# axle engaged"; a lighter duty that is never driven in 4WD does not constrain the lead, and a
# designer who also wants margin for wear and turns would go towards the practice range.

# %% tags=["prose"]
# NBVAL_CHECK_OUTPUT
ls = design.lead_study(t, 30 * kN, 7, drawbar_angle=15 * deg)
print(round(ls.no_lead_ratio, 4), round(ls.best_ratio, 4), round(ls.recommended_ratio, 4))
print(f"recommended lead {ls.lead[ls.ratios == ls.recommended_ratio][0] * 100:.1f} %")

# %% tags=["widget", "nbval-ignore-output"]
widgets.lead_app()

# %% tags=["static-twin"]
widgets.static_lead()

# %% [markdown]
# > **Common mistakes in this section**
# >
# > - Checking the tyres only under the working pull: at rest and in transport the front tyres
# >   carry more (no weight transfer), so check those loads too.
# > - Adding front weights "for traction" on a 2WD tractor: they lever load off the driven rear
# >   axle (the §14.12 notebook computes how much).
# > - Judging ballast by slip alone: below the slip target, more weight only adds rolling
# >   resistance.
# > - Setting the 4WD lead from unloaded radii: the front wheels' speed depends on the loaded
# >   rolling radii on the soil worked.
