# %% [markdown]
# # 14.4 Static forces: axle loads, weight transfer, 2WD and 4WD
#
# **What this section answers.** When a tractor pulls steadily, how is its weight shared between
# the axles, how much load does the drawbar move from the front to the rear ("weight transfer"),
# and what traction, motion resistance and slip does each axle then have? Section 14.4 sets the
# accelerations of the equations of motion (§14.3) to zero. First we use the closed forms
# (eqs 14.15-14.19), in which the motion-resistance ratios are given. Then we solve the full
# simultaneous system of eq. 14.20, in which reactions, tyre deflections, mobility numbers,
# traction and slip all depend on each other, for the tractor in two- and four-wheel drive.
# The slider app lets you move the pull, hitch height and slope.

# %% tags=["prose"]
import numpy as np

import tractorlib as tl
from tractorlib import drawing, statics, widgets
from tractorlib.units import deg, kN, mm

t = tl.load_tractor()
alpha = 15 * deg  # drawbar force inclined 15 deg toward the ground

# %% [markdown]
# ## The free body in steady state
#
# Steady pulling means no acceleration. Then the normal forces must carry the weight and the
# downward part of the drawbar force,
#
# $$ W_t\cos\beta + P\sin\alpha - R_r - R_f = 0, \tag{14.15} $$
#
# and moments about point C (where $R_r$ meets the ground, $e_r$ ahead of the point below the rear
# axle) fix the front reaction. About C the rear-axle forces $F_r$, $TF_r$, $R_r$ and the front
# motion resistance $TF_f$ (all at ground level) have no arm, which is why C is chosen;
# counter-clockwise positive,
#
# $$ \begin{aligned}
# &R_f\,(h_{1t}\cos\theta_{1t} + h_{2t}\cos\theta_{2t} + e_f - e_r)
#  {}+ W_t\sin\beta\,(r_r + h_{1t}\sin\theta_{1t}) - W_t\cos\beta\,(h_{1t}\cos\theta_{1t} - e_r)\cr
# &\quad + P\cos\alpha\,(r_r - h_3\cos\phi_3) + P\sin\alpha\,(h_3\sin\phi_3 + e_r) = 0
# \end{aligned} \tag{14.16} $$
#
# Here $h_3$, $\phi_3$ place the hitch from the rear-axle centre ($h_3\sin\phi_3$ behind it,
# $h_3\cos\phi_3$ below it) and $e_r$, $e_f$ are the forward offsets of the reactions. Solved
# for the front reaction:
#
# $$ R_f = \frac{W_t\big[(h_{1t}\cos\theta_{1t}-e_r)\cos\beta - (r_r+h_{1t}\sin\theta_{1t})\sin\beta\big]
#  {}- P\big[(r_r-h_3\cos\phi_3)\cos\alpha + (h_3\sin\phi_3+e_r)\sin\alpha\big]}
#  {h_{1t}\cos\theta_{1t} + h_{2t}\cos\theta_{2t} + e_f - e_r} \tag{14.17} $$
#
# The brackets are moment arms about C, and naming them makes the result readable:
#
# $$ L_1 = h_{1t}\cos\theta_{1t} + h_{2t}\cos\theta_{2t} + e_f - e_r, \qquad
#    L_2 = (h_{1t}\cos\theta_{1t}-e_r)\cos\beta - (r_r+h_{1t}\sin\theta_{1t})\sin\beta, $$
#
# $$ y_r = (r_r-h_3\cos\phi_3)\cos\alpha + (h_3\sin\phi_3+e_r)\sin\alpha, \qquad
#    y_f = y_r + L_1\sin\alpha . $$
#
# With them,
#
# $$ R_f = \frac{W_t L_2 - P\,y_r}{L_1}, \tag{14.18} $$
#
# $$ R_r = W_t\cos\beta - \frac{W_t L_2}{L_1} + \frac{P\,y_f}{L_1}. \tag{14.19} $$
#
# $L_1$ is the arm of $R_f$, $L_2$ that of the weight, $y_r$ and $y_f$ those of the drawbar force
# about C and about the front contact. The drawbar takes $P y_r/L_1$ off the front axle and
# puts $P y_f/L_1$ on the rear one.

# %%
fs = statics.solve_forces(t, 30 * kN, drawbar_angle=alpha)
drawing.free_body_diagram(t, fs, drawbar_angle=alpha)

# %% [markdown]
# ## Weight transfer with a given motion resistance
#
# `axle_reactions` evaluates eqs 14.17-14.19 for given ratios $\rho_i = TF_i/R_i$ (they place the
# reactions $e_i = \rho_i r_i$ ahead of the wheel centres). With the rear ratio of problem 14.4:

# %%
# NBVAL_CHECK_OUTPUT
r = statics.axle_reactions(t, 30 * kN, drawbar_angle=alpha, rear_resistance_ratio=0.0325)
print(
    f"L1 = {r.L1 / mm:.1f} mm, L2 = {r.L2 / mm:.1f} mm, y_r = {r.y_r / mm:.1f} mm, y_f = {r.y_f / mm:.1f} mm"
)
print(
    f"R_f = {r.R_f / kN:.3f} kN, R_r = {r.R_r / kN:.3f} kN; "
    f"transfer off the front {r.transfer_front / kN:.3f} kN, onto the rear {r.transfer_rear / kN:.3f} kN"
)

# %% [markdown]
# The solvers take arrays, so a whole sweep of pulls is one call. The front reaction falls
# linearly with the pull and reaches zero at the stability limit $P_s\cos\alpha$ (eq. 14.21, the
# subject of §14.5):

# %%
# NBVAL_CHECK_OUTPUT
pulls = np.linspace(0, 160, 81) * kN
sweep = statics.axle_reactions(t, pulls, drawbar_angle=alpha, rear_resistance_ratio=0.0325)
limit = statics.stability_limited_pull(t, drawbar_angle=alpha, rear_resistance_ratio=0.0325)
print(f"R_f = 0 at P_s cos(alpha) = {limit.pull / kN:.1f} kN")

# %% [markdown]
# Beyond that pull there is no steady state *with all four wheels on the ground and
# $\theta = 0$*, which is what eqs 14.15-14.19 assume: those points carry
# `status == "front_lift"` and NaN reactions. (A lifted tractor is a different problem, the
# chassis pivoting on its rear axle of §14.6, and a properly hitched load can even hold it in
# a balanced nose-up attitude, as the §14.3 notebook shows.) The result's `.plot()` draws them
# as a shaded gap named after the limit:

# %%
_ = sweep.plot()
# %% [markdown]
# ## The simultaneous solution (eq. 14.20)
#
# In reality the motion resistance is not given: each tyre's resistance and traction depend on
# its load through its deflection and mobility number, and the load depends on the resistance
# through $e_i$ (and through $TF_i r_i$ in the moment balance). Eq. 14.20 collects these
# relations. For the tyres of axle $i$ ($i = f, r$; $n_i$ tyres sharing the load equally):
#
# $$ W_i = R_i / n_i, \qquad \delta_i = \delta_i(W_i) \;\text{(the tyre's load-deflection law)} $$
#
# $$ B_{ni} = \frac{CI\,b_i\,d_i}{W_i}\;\frac{1 + 5\,\delta_i/h_i}{1 + 3\,b_i/d_i} $$
#
# $$ TF_i = \left(\frac{0.9}{B_{ni}} + 0.0325 + \frac{0.5\,s_i}{\sqrt{B_{ni}}}\right) R_i, \qquad
#    F_i = R_i\left[0.88\,(1-e^{-0.1B_{ni}})(1-e^{-9.5 s_i}) + 0.0325\right] $$
#
# $B_{ni}$ is the **mobility number** of one tyre: the soil's cone index $CI$ times the tyre's
# section width $b_i$ and overall diameter $d_i$, over the tyre's load $W_i$, corrected by the
# deflection $\delta_i$ relative to the section height $h_i = (d_i - \text{rim diameter})/2$.
# (Here $W_i$ and $\delta_i$ are per-tyre load and deflection, not the axle loads and steer
# angle those letters mean in §14.8.) With $TF_i$ and $R_i$ moved to the wheel centres (exact,
# because $TF_i r_i = R_i e_i$) the moment and force balances become
#
# $$ \begin{aligned}
# R_f &= \frac{W_t\cos\beta\,h_{1t}\cos\theta_{1t} - W_t\sin\beta\,(r_r + h_{1t}\sin\theta_{1t})
#  {}- P\cos\alpha\,(r_r - h_3\cos\phi_3) - P\sin\alpha\,h_3\sin\phi_3 - TF_f r_f - TF_r r_r}
#  {h_{1t}\cos\theta_{1t} + h_{2t}\cos\theta_{2t}}\cr
# R_r &= W_t\cos\beta + P\sin\alpha - R_f, \qquad
# F_f - TF_f + F_r - TF_r - W_t\sin\beta - P\cos\alpha = 0
# \end{aligned} \tag{14.20} $$
#
# That is 13 equations for 14 unknowns ($R_i, W_i, \delta_i, B_{ni}, TF_i, F_i, s_i$ for both
# axles). In 2WD the front axle is towed ($F_f = 0$, $s_f = 0$). In 4WD a 14th equation ties
# the slips together, because both axles travel at the same speed but are geared with the
# ratio $G_f/G_r$:
#
# $$ s_f = 1 - \frac{G_f\,r_r}{G_r\,r_f}\,(1 - s_r) $$
#
# Problem 14.6(a) (2WD) and problem 14.7 (4WD): a 30 kN pull on firm soil ($CI$ = 1750 kPa):

# %% tags=["prose"]
# NBVAL_CHECK_OUTPUT
fs = statics.solve_forces(t, 30 * kN, drawbar_angle=alpha)
f4 = statics.solve_forces(t.four_wheel_drive(), 30 * kN, drawbar_angle=alpha)
for name, f in [("2WD", fs), ("4WD", f4)]:
    print(
        f"{name}: R_f {f.R_f / kN:.3f}  R_r {f.R_r / kN:.3f}  TF_f {f.TF_f / kN:.3f}  TF_r {f.TF_r / kN:.3f}"
        f"  F_f {f.F_f / kN:.3f}  F_r {f.F_r / kN:.3f} kN   s_f {f.s_f:.4f}  s_r {f.s_r:.4f}"
    )

# %% [markdown]
# In 4WD the same net thrust is shared by both axles, so each tyre works at a lower traction
# ratio and the slip falls from {{ fmt(fs.s_r, ".1%") }} to {{ fmt(f4.s_r, ".2%") }}. The motion resistance changes a little
# too: slip itself adds resistance (the $0.5\,s/\sqrt{B_n}$ term).
#
# ## Try it: the drawbar app
#
# Move the drawbar pull, the hitch height and the slope; the app redraws the axle loads and says
# which limit is near. (In the static book an explorer of this app and the sweep below stand here.)

# %% tags=["widget", "nbval-ignore-output"]
widgets.drawbar_app()

# %% tags=["static-twin", "nbval-ignore-output"]
widgets.static_drawbar()

# %% [markdown]
# ## Exercises
#
# 1. On a 10° uphill slope with no pull, how much of the weight does the front axle carry?
#    (Use `statics.axle_reactions(t, 0.0, slope=10 * deg)`.)
# 2. Why does a drawbar force inclined *toward the ground* ($\alpha > 0$) increase $R_r$ by more
#    than it decreases $R_f$?
# 3. In 4WD, what happens to the front slip if $G_f/G_r$ is made 1.0 (the same axle speeds)?
#
# <details><summary>Solutions</summary>
#
# 1. About {{ fmt(share_slope, ".2f") }} of $W_t$ (compare {{ fmt(share_level, ".3f") }} on the
#    level): the slope term of $L_2$, $-(r_r + h)\sin\beta$, moves load rearward.
# 2. The vertical component $P\sin\alpha$ is carried by the axles as well (eq. 14.15): the rear gains
#    $P y_f/L_1$, the front loses $P y_r/L_1$, and $y_f - y_r = L_1\sin\alpha$.
# 3. The front wheels would turn at the rear's angular speed but are smaller, so the front tyres
#    would try to travel slower: with $G_f r_r/(G_r r_f) = r_r/r_f$ =
#    {{ fmt(t.r_r / t.r_f, ".2f") }} the 14th relation of eq. 14.20 gives a negative front slip (braking) - the axles fight each other ("wind-up").
#
# </details>

# %% tags=["prose"]
share_slope = statics.axle_reactions(t, 0.0, slope=10 * deg).R_f / t.weight  # exercise 1
share_level = statics.axle_reactions(t, 0.0).R_f / t.weight

# %% [markdown]
# ### A new exercise: 4WD with the rear tyres in the front tyres' ruts
#
# In 4WD the rear tyres run in the ruts the front tyres have just made, on soil the front tyres
# have compacted. Take the 30 kN pull of problem 14.7 with the front tyres on the homework soil
# and the rear ones on firmer soil, $CI$ = 2200 kPa
# (`statics.solve_forces(t4, 30 * kN, drawbar_angle=alpha, cone_index=2200e3,
# cone_index_front=1750e3)`). How do the slips and the motion resistances change, and why does
# the front axle hardly notice?

# %% [markdown] tags=["solution"]
# **Solution.** The firmer soil raises the rear tyres' mobility number, so their motion
# resistance falls and their traction curve rises. With the axles geared together (eq. 14.20's
# 14th relation) the two slips move together, and both fall a little; the front tyres keep
# their soil and their load, so their forces barely change:

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
t4 = t.four_wheel_drive()
for ci in (1750e3, 2200e3):  # soil under the rear tyres, Pa
    f = statics.solve_forces(
        t4, 30 * kN, drawbar_angle=alpha, cone_index=ci, cone_index_front=1750e3
    )
    print(
        f"rear CI {ci / 1e3:.0f} kPa: s_f {f.s_f:.4f} s_r {f.s_r:.4f}  "
        f"TF_f {f.TF_f / kN:.3f} TF_r {f.TF_r / kN:.3f}  F_f {f.F_f / kN:.2f} F_r {f.F_r / kN:.2f} kN"
    )

# %% [markdown]
# > **Common mistakes in this section**
# >
# > - Putting an axle load into the single-tyre relations: $B_n$, the deflection law, $\mu_g$
# >   and $\rho$ are per tyre, so divide the axle load by the number of tyres (2 front, 4 rear
# >   duals) and multiply the tyre's force back.
# > - Taking the drawbar force as horizontal, or as pointing upward: $\alpha$ inclines it
# >   toward the ground, so $P\sin\alpha$ adds to the axle loads and the pull is $P\cos\alpha$.
# > - Taking moments about the point below the axle instead of point C, then forgetting $e_r$
# >   in the arms of $W_t$ and $P$ (eq. 14.17).
# > - Using the static loaded radius where the rolling radius belongs (every problem but 14.1).
# > - Reading the section height $h_i$ in $B_n$ as the CG height $h$ of §14.10 (one letter, two
# >   meanings).
