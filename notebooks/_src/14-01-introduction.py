# %% [markdown]
# # 14.1-14.2 The tractor as a planar body
#
# **What this section answers.** Chapter 14 asks how a farm tractor pulls, tips, rides and
# steers, using nothing more than statics and rigid-body dynamics. Sections 14.1-14.2 set the
# stage: which tractor (a two-wheel-drive tractor with driven rear wheels), which simplifications,
# and which picture - a side view in which the tractor moves in one vertical plane. This notebook
# draws that picture from the homework tractor's data, lists the assumptions in our own words,
# and fixes the sign conventions that every later notebook uses.

# %% tags=["prose"]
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
# periods); the CG and the inertias are computed from the measurements, exactly as §§14.10-14.11
# do:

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
# ## The geometry symbols, labelled
#
# These six symbols are the ones that cause most trouble, so here they are on the homework
# tractor, to scale. Read them like this:
#
# - $h_{1t}$: the straight line from the **rear-axle centre to the tractor's CG**; $\theta_{1t}$
#   is its angle *above* the ground direction (the line points forward and up).
# - $h_{2t}$: the line from the **CG to the front-axle centre**; $\theta_{2t}$ is its angle *below*
#   the ground direction (forward and down, because the CG sits higher than the front axle).
# - $h_3$: the line from the **rear-axle centre to the hitch point**; $\phi_3$ is its angle from
#   the downward normal (the dashed vertical), turning **rearward**. So $h_3\sin\phi_3$ is how far
#   the hitch is behind the axle and $h_3\cos\phi_3$ how far below it.
#
# The subscript $t$ means the whole tractor; the same letters with $c$ ($h_{1c}$, $\theta_{1c}$,
# ...) describe the chassis alone (everything but the rear wheels), used in §14.6. When the
# tractor pitches by $\theta$ (nose-up positive) the lines turn with it: $\theta_{1t}$ becomes
# $\theta_{1t}+\theta$, $\theta_{2t}$ becomes $\theta_{2t}-\theta$ and $\phi_3$ becomes
# $\phi_0-\theta$.

# %%
from tractorlib.plotting.symbols import symbols_figure

_ = symbols_figure(t)

# %% [markdown]
# ## The simplifications (§14.2, in our words)
#
# 1. **Rigid, flat ground.** The ground is a plane that does not deform (soil enters only
#    through the tyre traction equations).
# 2. **Planar motion.** Every point of the tractor moves in the same vertical plane: no roll, no
#    yaw, no sideways motion (§§14.8-14.9 drop this one).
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
# $\alpha$ = 15° (values from the steady-state solution of §14.4):

# %%
from tractorlib import statics

forces = statics.solve_forces(t, 30 * kN, drawbar_angle=15 * deg)
drawing.free_body_diagram(t, forces, drawbar_angle=15 * deg, title="Whole tractor, steady pull")

# %% [markdown]
# The same drawing on a 15° uphill slope with the tractor pitched nose-up by 10° about the
# rear axle, over its dashed rest position - the situation of §14.6:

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
# 1. Flat ground (1): the ditch is a ground profile; the ride model of §14.7 adds such inputs
#    $z_{gf}, z_{gr}$ under the tyres.
# 2. The CG height above the ground is $r_r + h$; the static loaded radius
#    ({{ fmt(t.rear.tire.static_loaded_radius / mm, ".0f") }} mm) and the rolling radius
#    ({{ fmt(t.r_r / mm, ".0f") }} mm) differ by
#    {{ fmt((t.r_r - t.rear.tire.static_loaded_radius) / mm, ".0f") }} mm, a
#    {{ fmt((t.r_r - t.rear.tire.static_loaded_radius) / (t.rear.tire.static_loaded_radius + t.cg_height), ".0%") }}
#    change in a number that governs overturning.
# 3. A warning sign, whose outcome depends on the hitch. Nose-up pitch unloads the front axle
#    (and the steering), and it is how a rearward overturn starts (§14.6). But the drawbar
#    terms of eq. 14.26 change with the pitch: as the nose rises, a hitch behind and below the
#    rear axle swings down, the pull's overturning arm shrinks, and the chassis can find a
#    balanced nose-up attitude instead of going over. §14.6 notes that a properly hitched load
#    may stabilise the chassis, and the §14.3 notebook (scenario 2) shows such a balance a few
#    degrees nose-up with the front wheels in the air. Held wheels (Prob. 14.8) or a badly
#    placed hitch remove that help.
#
# </details>

# %% [markdown]
# > **Common mistakes in this section**
# >
# > - Taking $\theta_{2t}$ above the ground direction like $\theta_{1t}$: it is measured *below*
# >   it, from the CG down to the front axle.
# > - Measuring $\phi_3$ from the horizontal: it is measured from the downward normal, turning
# >   rearward, so the hitch is $h_3\sin\phi_3$ behind and $h_3\cos\phi_3$ below the axle
# >   (swapping them makes the stability-limited pull about ten times too large).
# > - Using the static loaded radius where the rolling radius belongs: only the weighing of
# >   §14.10 uses the static loaded radius.
# > - Taking $Z$ upward: it points into the ground.
# > - Using the tractor's $h_{1t}$, $\theta_{1t}$ where the chassis values $h_{1c}$, $\theta_{1c}$
# >   belong (the overturn of §14.6).
