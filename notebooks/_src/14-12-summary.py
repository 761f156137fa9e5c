# %% [markdown]
# # 14.12 Summary: which analysis answers which design question
#
# **What this section answers.** The chapter used one tractor and a handful of rigid-body
# models to answer quite different questions about traction, stability, ride and handling. This
# page maps each design question to the analysis that answers it, the library function that
# computes it, and the notebook that explains it. It also shows how the answers pull against each
# other (the chapter's closing point: the ground clearance that helps on rough fields raises the
# CG and costs stability).
#
# | design question | analysis (equations) | library | notebook |
# |---|---|---|---|
# | How is the weight shared between the axles when pulling? | static force balance (14.15-14.19) | `statics.axle_reactions` | 14.4 |
# | What slip, speed and efficiency at a given pull, 2WD or 4WD? | simultaneous traction solution (14.20, 14.23-14.25) | `statics.operating_point` | 14.4, 14.5 |
# | How hard can it pull, and what limits it? | stability / traction / power limits (14.21-14.25) | `statics.max_drawbar_pull` | 14.5 |
# | Where should the hitch be? | stability-limited pull vs hitch height (eq. 14.21) | `statics.stability_limited_pull` | 14.5 |
# | Will it flip over backwards? | chassis pivoting on the rear axle (14.26-14.29) | `stability.critical_pitch_rate`, `simulate_rearward_pitch` | 14.6 |
# | How does it move in time (start-up, front lift, overturn, bumps)? | planar equations of motion (14.1-14.14) | `dynamics.PlanarModel` and scenarios | 14.3 |
# | Will it shake at some speed? | bounce-pitch vibration (14.30-14.45) | `ride.natural_frequencies`, `road_lope_speeds` | 14.7 |
# | Does it understeer, and is it stable at speed? | bicycle model (14.46-14.52) | `handling.understeer_coefficient`, `eigenvalues` | 14.8 |
# | How fast can it turn without tipping sideways? | moments about the tipping axis (14.53-14.56) | `stability.overturn_speed` | 14.9 |
# | Where is the CG? | weighing level and raised (14.57-14.60) | `measurement.cg_from_level_weighing`, `cg_height_from_raised_weighing` | 14.10 |
# | What are the inertias? | pendulum, composite bodies (14.61-14.62) | `measurement.pendulum_inertia`, `remove_part` | 14.11 |

# %% tags=["prose"]
import tractorlib as tl
from tractorlib import design, handling, ride, stability, statics
from tractorlib.units import deg, kN, mm

t = tl.load_tractor()

# %% [markdown]
# ## One tractor, all the answers
#
# The headline numbers for the homework tractor. Each comes from one library call:


# %%
# NBVAL_CHECK_OUTPUT
def headline(tr):
    ps = statics.stability_limited_pull(tr, slope=10 * deg, drawbar_angle=15 * deg).pull
    rate = stability.critical_pitch_rate(tr, 0.0)
    f = ride.natural_frequencies(tr).frequency
    return (
        f"front lifts at {ps / kN:5.1f} kN on 10 deg | critical pitch rate {rate:.2f} rad/s | "
        f"ride {f[0]:.2f}/{f[1]:.2f} Hz | K_us {handling.understeer_coefficient(tr):+.4f} rad | "
        f"tips at {stability.overturn_speed(tr, 7.0):.2f} m/s on R = 7 m"
    )


print(headline(t))

# %% [markdown]
# ## The trade-off the chapter ends with
#
# Raise the CG by 100 mm above the axles, with everything else (tyres, axle positions, hitch,
# mass) left as it is: the mass sits higher on the same chassis, as it would with a higher-built
# body for more clearance under it. (Bigger tyres would lift the axles and the hitch as well, a
# different change from the one computed here.) The stability-limited pull on a slope, the
# rearward margin and the turn speed all fall. The understeer coefficient does not change (height does not appear in the bicycle model),
# and the ride frequencies barely move (height enters only the small static-load terms of $K_8$).
# On *level* ground the stability-limited pull would not change either: with $\beta = 0$ the
# weight's arm $L_2$ about point C is horizontal, so the CG height drops out of eq. 14.21.

# %%
# NBVAL_CHECK_OUTPUT
print(headline(t.replace(cg_height=t.cg_height + 100 * mm)))

# %% [markdown]
# ## Exercises
#
# 1. Which of the analyses would change if the tractor had a suspended front axle?
# 2. A designer wants both a high stability-limited pull and good traction. Which parameters help
#    one without hurting the other?
#
# <details><summary>Solutions</summary>
#
# 1. The ride model (§14.7) gains suspension springs in series with the tyres; the static analyses
#    (14.4-14.6, 14.9) change only through the small static deflections.
# 2. Front ballast adds to $W_t L_2$ (a higher stability limit) and, in 4WD, to the front
#    axle's traction, but it is not free for the rear. Front weights hang ahead of the front
#    axle ({{ fmt(front.x - t.wheelbase, ".1f") }} m ahead here), so they lever load off the rear
#    axle: {{ fmt(off_rear / (front.mass * t.gravity), ".0%") }} of their weight.
#    {{ fmt(front.mass, ".0f") }} kg cuts the static rear load by {{ fmt(off_rear / kN, ".2f") }} kN
#    and the 2WD traction-limited pull (gear 1) from {{ fmt(trac0 / kN, ".1f") }} to
#    {{ fmt(trac1 / kN, ".1f") }} kN. For a 2WD tractor, front ballast buys stability with
#    traction; for 4WD the front axle's gain can make up for it. The hitch height is a real
#    trade-off too: a
#    lower hitch raises the stability limit but moves less load onto the rear tyres, so a 2WD
#    tractor loses some traction (compare the gear tables of §14.5).
#
# </details>

# %% tags=["prose"]
front = design.front_weights(500.0, t)  # exercise 2: 500 kg of front weights
heavy = design.add_ballast(t, front)
off_rear = statics.axle_reactions(t, 0.0).R_r - statics.axle_reactions(heavy, 0.0).R_r
trac0 = statics.max_drawbar_pull(t, 1, drawbar_angle=15 * deg).traction
trac1 = statics.max_drawbar_pull(heavy, 1, drawbar_angle=15 * deg).traction

# %% [markdown]
# > **Common mistakes across the chapter**
# >
# > - The rolling radius and the static loaded radius swapped: only the weighing of §14.10 uses
# >   the static loaded radius.
# > - Axle loads put into single-tyre relations (traction, deflection, cornering), or per-tyre
# >   rates and stiffnesses used as axle totals.
# > - $P$ and $P\cos\alpha$ confused: the pull is $P\cos\alpha$.
# > - Section numbers read as equation numbers: "§14.5" is a section, "eq. 14.5" the chassis's
# >   horizontal equation of motion, "Prob. 14.5" a homework problem.
# > - Units: rad/s against rpm, Hz against rad/s, kN against N, degrees against radians.
