# %% [markdown]
# # 14.8 Transient and steady-state handling
#
# **What this section answers.** How does the tractor respond to the steering wheel: does it
# turn more or less than the front wheels' geometry suggests as speed rises (understeer or
# oversteer), is there a speed above which it becomes directionally unstable, and how quickly
# does it settle into a turn? Section 14.8 uses a single-track ("bicycle") model in plan view
# with linear tyres (eqs 14.46-14.49) and its steady turn (14.50-14.52), which defines the
# understeer coefficient $K_{us}$.

# %%
import numpy as np

import tractorlib as tl
from tractorlib import handling, plotting, widgets

t = tl.load_tractor()

# %% [markdown]
# ## Tyres that steer by slipping sideways
#
# A rolling tyre generates a lateral force only if it moves a little sideways relative to where
# it points: the slip angle $\alpha_s$. For small angles the force is linear,
# $L = -C_\alpha\alpha_s$, with the cornering stiffness $C_\alpha$ (here axle totals: per-tyre
# value times the number of tyres).

# %%
# NBVAL_CHECK_OUTPUT
C_af, C_ar = handling.axle_cornering_stiffness(t)
print(f"C_af = {C_af / 1e3:.0f} kN/rad (2 tyres), C_ar = {C_ar / 1e3:.0f} kN/rad (4 tyres)")

# %% [markdown]
# ## The steady turn and the understeer coefficient
#
# In a steady turn of radius $R$ at speed $u$, each axle must supply the centripetal force for
# the share of the weight it carries, so $|\alpha_{sf}| = \frac{W_f}{g C_{\alpha f}}\frac{u^2}{R}$
# and likewise at the rear. The geometry of the turn then fixes the steer angle:
#
# $$ \delta_f = \frac{L}{R} + \frac{u^2}{g R}\left(\frac{W_f}{C_{\alpha f}} - \frac{W_r}{C_{\alpha r}}\right) \tag{14.52} $$
#
# $L/R$ is the low-speed (Ackermann) angle; the bracket is the understeer coefficient
# $K_{us}$. Positive: the driver must steer more as speed rises (understeer).

# %%
# NBVAL_CHECK_OUTPUT
K_us = handling.understeer_coefficient(t)
print(f"K_us = {K_us:.4f} rad -> {handling.steer_behaviour(t)}")
print(
    f"characteristic speed {handling.characteristic_speed(t):.1f} m/s; critical speed {handling.critical_speed(t)}"
)

# %% [markdown]
# Steer angle needed to hold a 20 m circle, against speed; an oversteering variant (rear tyres
# much softer, e.g. under-inflated) for comparison:

# %%
soft = handling.bicycle_model(t, C_ar=0.4 * C_ar, yaw_inertia="pitch")
both = {"homework tractor": t, "rear $C_\\alpha$ x 0.4": soft}
_ = plotting.steer_angle_curves(both, np.linspace(0, 15, 61), 20.0)

# %%
# NBVAL_CHECK_OUTPUT
print(
    f"softened rear: K_us = {handling.understeer_coefficient(soft):+.4f} rad, "
    f"{handling.steer_behaviour(soft)}, critical speed {handling.critical_speed(soft):.2f} m/s"
)

# %% [markdown]
# ## Transients: eqs 14.48-14.49
#
# With lateral velocity $v$ and yaw rate $r$ as states, the bicycle model is a linear system
# whose eigenvalues tell whether a disturbance dies out. The yaw inertia $I_{zzt}$ enters here;
# the book gives no value, so we take the stated assumption $I_{zz} \approx I_{yy}$ (the
# pitch inertia) - a rough stand-in. Above the critical speed an oversteering vehicle has a
# positive real eigenvalue:

# %%
_ = plotting.stability_curves(both, np.linspace(1, 25, 100), yaw_inertia="pitch")

# %% [markdown]
# A step steer of 0.05 rad at 5 m/s: the yaw rate settles on the steady value of 14.52 within
# about half a second.

# %%
step = handling.step_steer(t, 5.0, 0.05, duration=3.0, yaw_inertia="pitch")
_ = step.plot()

# %% [markdown]
# ## Try it: the handling app

# %% tags=["widget", "nbval-ignore-output"]
widgets.handling_app()

# %% tags=["static-twin", "nbval-ignore-output"]
widgets.static_handling()

# %% [markdown]
# ## Exercises
#
# 1. A front-end loader moves weight onto the front axle. Does the tractor become more or less
#    understeering?
# 2. Why does an understeering vehicle have no critical speed?
# 3. What turn radius does the tractor follow at 8 m/s with a steer angle of 0.15 rad?
#    (Use `handling.turn_radius`.)
#
# <details><summary>Solutions</summary>
#
# 1. More: $W_f/C_{\alpha f}$ grows and $W_r/C_{\alpha r}$ shrinks, so $K_{us}$ increases.
# 2. The determinant of the system matrix is proportional to $1 + K_{us}u^2/(gL)$, which stays
#    positive for every speed when $K_{us} \ge 0$; the trace is always negative.
# 3. $R = (L + K_{us}u^2/g)/\delta_f \approx 19.6$ m.
#
# </details>
