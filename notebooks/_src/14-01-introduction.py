# %% [markdown]
# # 14.1-14.2 The tractor as a planar body
#
# **What this section answers.** Chapter 14 asks how a farm tractor pulls, tips, rides and
# steers, using nothing more than statics and rigid-body dynamics. Sections 14.1-14.2 set the
# stage: which tractor (a two-wheel-drive tractor with driven rear wheels), which simplifications,
# and which picture - a side view in which the tractor moves in one vertical plane. This notebook
# draws that picture from the homework tractor's data, lists the assumptions in our own words,
# and fixes the sign conventions that every later notebook uses.

# %%
import matplotlib.pyplot as plt

import tractorlib as tl
from tractorlib import drawing
from tractorlib.units import deg, kN, mm

t = tl.load_tractor()
print(t.name)

# %% [markdown]
# ## The homework tractor
#
# A 120 kW tractor with single 14.9R30 front tyres and dual 18.4R42 rear tyres. The data file
# stores only what one can measure (dimensions, tyre handbook data, scale readings and pendulum
# periods); the CG and the inertias are computed from the measurements, exactly as sections
# 14.10-14.11 do:

# %%
# NBVAL_CHECK_OUTPUT
print(f"mass {t.mass:.1f} kg, weight {t.weight / kN:.4f} kN, wheelbase {t.wheelbase / mm:.1f} mm")
print(f"rolling radii r_f = {t.r_f / mm:.1f} mm, r_r = {t.r_r / mm:.1f} mm")
print(
    f"CG {t.cg_ahead / mm:.1f} mm ahead of and {t.cg_height / mm:.1f} mm above the rear-axle centre"
)
print(f"pitch inertia about the CG {t.pitch_inertia:.0f} kg m^2")

# %% [markdown]
# ## The side view
#
# Everything the chapter does in the longitudinal plane happens in this picture. The drawing is
# made by `tractorlib.drawing` from the tractor's numbers (wheel radii, wheelbase, CG, hitch):

# %%
_, ax = plt.subplots(figsize=(6, 3))
_ = drawing.draw_tractor(ax, t)  # sets equal aspect and axis labels (m)
_ = ax.set_title("Homework tractor, side view (CG and hitch marked)")
# %% [markdown]
# The chapter describes the CG position from the rear-axle centre by a length and an angle,
# $h_{1t}$ at $\theta_{1t}$ above the ground direction, and the front axle from the CG by $h_{2t}$
# at $\theta_{2t}$ below it. They are the same numbers as $l$, $h$ in polar form:

# %%
print(f"h1t = {t.h1t / mm:.1f} mm at theta1t = {t.theta1t / deg:.2f} deg")
print(f"h2t = {t.h2t / mm:.1f} mm at theta2t = {t.theta2t / deg:.2f} deg")

# %% [markdown]
# ## The simplifications (section 14.2, in our words)
#
# 1. **Rigid, flat ground.** The ground is a plane that does not deform (soil enters only
#    through the tyre traction equations).
# 2. **Planar motion.** Every point of the tractor moves in the same vertical plane: no roll, no
#    yaw, no sideways motion (sections 14.8-14.9 drop this one).
# 3. **Front-wheel rotation ignored.** The towed front wheels are light; their spin inertia is
#    left out.
# 4. **No air forces.** At field speeds aerodynamic drag and lift are negligible.
#
# The tractor is then two bodies: the **rear wheels** (which spin) and the **chassis**
# (everything else), joined at the rear axle.
#
# ## Sign conventions used throughout
#
# | quantity | positive when |
# |---|---|
# | $X$ (along the ground) | forward |
# | $Z$ (normal to the ground) | **downward**, into the ground |
# | slope $\beta$ | the tractor faces uphill |
# | pitch $\theta$ | nose-up (counter-clockwise in this side view, tractor facing right) |
# | drawbar angle $\alpha$ | the drawbar force points toward the ground |
# | rear-wheel angle $\phi_w$ | the wheels roll forward (relative to the chassis) |
#
# Ground forces on each axle: a normal reaction $R$ (away from the ground), a gross traction $F$
# (forward) and a motion resistance $TF$ (rearward). The drawbar force $P$ acts at the hitch,
# rearward and at $\alpha$ toward the ground.

# %% [markdown]
# ## A free-body diagram
#
# With these conventions, here are the forces on the whole tractor pulling 30 kN at
# $\alpha$ = 15° (values from the steady-state solution of section 14.4):

# %%
from tractorlib import statics

forces = statics.solve_forces(t, 30 * kN, drawbar_angle=15 * deg)
drawing.free_body_diagram(t, forces, drawbar_angle=15 * deg, title="Whole tractor, steady pull")

# %% [markdown]
# The same drawing on a 15° uphill slope with the tractor pitched nose-up by 10° about the
# rear axle, over its dashed rest position - the situation of section 14.6:

# %%
drawing.double_exposure(t, pitch=10 * deg, slope=15 * deg)

# %% [markdown]
# ## Exercises
#
# 1. Which of the four simplifications would you drop first to study a tractor crossing a
#    ditch, and why?
# 2. Why does it matter which radius (static loaded or rolling) is used for $r_r$ when you draw
#    the CG height above the ground?
# 3. Is a positive pitch $\theta$ good or bad news for a tractor pulling a heavy load?
#
# <details><summary>Solutions</summary>
#
# 1. Flat ground (1): the ditch is a ground profile; the ride model of 14.7 adds such inputs
#    $z_{gf}, z_{gr}$ under the tyres.
# 2. The CG height above the ground is $r_r + h$; the static loaded radius (846 mm) and the
#    rolling radius (891 mm) differ by 45 mm, a 4 % change in a number that governs overturning.
# 3. Bad: nose-up pitch unloads the front axle; large enough, it is the beginning of a rearward
#    overturn (14.6).
#
# </details>
