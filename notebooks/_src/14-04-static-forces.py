# %% [markdown]
# # 14.4 Static forces: axle loads, weight transfer, 2WD and 4WD
#
# **What this section answers.** When a tractor pulls steadily, how is its weight shared between
# the axles, how much load does the drawbar move from the front to the rear ("weight transfer"),
# and what traction, motion resistance and slip does each axle then have? Section 14.4 sets the
# accelerations of the equations of motion (14.3) to zero. First we use the closed forms
# (eqs 14.15-14.19), in which the motion-resistance ratios are given. Then we solve the full
# simultaneous system of eq. 14.20, in which reactions, tyre deflections, mobility numbers,
# traction and slip all depend on each other, for the tractor in two- and four-wheel drive.
# The slider app lets you move the pull, hitch height and slope.

# %%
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
# axle) fix the front reaction. Written with moment arms about C,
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
# `axle_reactions` evaluates 14.17-14.19 for given ratios $\rho_i = TF_i/R_i$ (they place the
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
# subject of 14.5):

# %%
# NBVAL_CHECK_OUTPUT
pulls = np.linspace(0, 160, 81) * kN
sweep = statics.axle_reactions(t, pulls, drawbar_angle=alpha, rear_resistance_ratio=0.0325)
limit = statics.stability_limited_pull(t, drawbar_angle=alpha, rear_resistance_ratio=0.0325)
print(f"R_f = 0 at P_s cos(alpha) = {limit.pull / kN:.1f} kN")

# %% [markdown]
# Beyond that pull there is no steady state: those points carry `status == "front_lift"` and
# NaN reactions. The result's `.plot()` draws them as a shaded gap named after the limit:

# %%
_ = sweep.plot()
# %% [markdown]
# ## The simultaneous solution (eq. 14.20)
#
# In reality the motion resistance is not given: each tyre's resistance and traction depend on
# its load through its deflection and mobility number, and the load depends on the resistance
# through $e_i$ (and through $TF_i r_i$ in the moment balance). Eq. 14.20 collects these
# relations (Brixius radial-ply equations per single tyre, loads shared equally between the tyres
# of an axle). In 2WD the front axle is towed ($F_f = 0$, $s_f = 0$). In 4WD a 14th equation
# ties the slips together, because both axles travel at the same speed but are geared with the
# ratio $G_f/G_r$:
#
# $$ s_f = 1 - \frac{G_f\,r_r}{G_r\,r_f}\,(1 - s_r) $$
#
# Problem 14.6(a) (2WD) and problem 14.7 (4WD): a 30 kN pull on firm soil ($CI$ = 1750 kPa):

# %%
# NBVAL_CHECK_OUTPUT
f4 = statics.solve_forces(t.four_wheel_drive(), 30 * kN, drawbar_angle=alpha)
for name, f in [("2WD", fs), ("4WD", f4)]:
    print(
        f"{name}: R_f {f.R_f / kN:.3f}  R_r {f.R_r / kN:.3f}  TF_f {f.TF_f / kN:.3f}  TF_r {f.TF_r / kN:.3f}"
        f"  F_f {f.F_f / kN:.3f}  F_r {f.F_r / kN:.3f} kN   s_f {f.s_f:.4f}  s_r {f.s_r:.4f}"
    )

# %% [markdown]
# In 4WD the same net thrust is shared by both axles, so each tyre works at a lower traction
# ratio and the slip falls from about 7.4 % to 4.25 %. The motion resistance changes a little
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
# 1. About 0.37 of $W_t$ (compare 0.447 on the level): the slope term of $L_2$,
#    $-(r_r + h)\sin\beta$, moves load rearward.
# 2. The vertical component $P\sin\alpha$ is carried by the axles as well (eq. 14.15): the rear gains
#    $P y_f/L_1$, the front loses $P y_r/L_1$, and $y_f - y_r = L_1\sin\alpha$.
# 3. The front wheels would turn at the rear's angular speed but are smaller, so the front tyres
#    would try to travel slower: with $G_f r_r/(G_r r_f) = 1.32$ eq. 14.20's last relation gives a
#    negative front slip (braking) - the axles fight each other ("wind-up").
#
# </details>
