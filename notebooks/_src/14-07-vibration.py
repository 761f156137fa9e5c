# %% [markdown]
# # 14.7 The tractor as a two-degree-of-freedom vibrating system
#
# **What this section answers.** An unsuspended tractor rides on its tyres, which act as springs
# (and weak dampers). At which frequencies does it bounce and pitch by itself, what do those
# motions look like, and at which travel speeds will an out-of-round tyre shake it at
# resonance? Section 14.7 writes the vertical and pitch equations of the whole tractor on its tyre
# springs (eqs 14.30-14.35), linearises them (14.36-14.37), and solves the free, undamped case
# for the natural frequencies and mode shapes (14.38-14.45).

# %%
import matplotlib.pyplot as plt
import numpy as np
from IPython.display import HTML

import tractorlib as tl
from tractorlib import drawing, ride, widgets

t = tl.load_tractor()
plt.rcParams.update({"savefig.dpi": 60, "animation.frame_format": "jpeg"})  # small animation frames

# %% [markdown]
# ## Tyre springs
#
# Each tyre is a spring (rate $K$) in parallel with a damper ($C$); the axle's rate is the sum over
# its tyres. A tyre's rate is the slope $dW/d\delta$ of its load-deflection curve at its static
# load. The chapter takes that curve from a Chapter 13 problem that we do not have; the tractor
# carries a fitted power law instead (see the homework notebook and `TIRE_DEFLECTION.md`).

# %%
# NBVAL_CHECK_OUTPUT
k = ride.tire_spring_rates(t)
print(f"per tyre: front {k.front_per_tire / 1e3:.0f} kN/m, rear {k.rear_per_tire / 1e3:.0f} kN/m")
print(
    f"axle totals: K_f = {k.K_f / 1e3:.1f} kN/m ({k.front_tires} tyres), K_r = {k.K_r / 1e3:.1f} kN/m ({k.rear_tires} tyres)"
)

# %% [markdown]
# ## The linear model
#
# For small motions about the static position ($z_t$ down, $\theta$ nose-up), with no damping and
# no ground input, the two equations become
#
# $$ \ddot z_t + K_3 z_t + K_4\theta = 0 \tag{14.38} $$
#
# $$ \ddot\theta + K_7 z_t + K_8\theta = 0 \tag{14.39} $$
#
# $K_3$ is the bounce stiffness per unit mass, $K_8$ the pitch stiffness per unit inertia, and
# $K_4$, $K_7$ couple them (they vanish only if the axles' stiffness moments about the CG
# balance). $K_8$ also contains a small negative part from the static loads: the CG sits above the
# axles, which acts like an inverted pendulum.

# %%
K = ride.ride_model(t).coefficients()
print("  ".join(f"{name} = {K[name]:.2f}" for name in ("K3", "K4", "K7", "K8")))

# %% [markdown]
# Trying $z_t = Z\sin\omega t$, $\theta = \Theta\sin\omega t$ (14.40-14.41) leaves two linear
# equations in $Z$, $\Theta$ that have a non-zero solution only when their determinant vanishes:
#
# $$ \omega^2 = \frac{(K_3+K_8) \pm \sqrt{(K_3+K_8)^2 - 4(K_3K_8 - K_4K_7)}}{2} \tag{14.44} $$
#
# $$ \frac{Z}{\Theta} = \frac{K_4}{\omega^2 - K_3} = \frac{\omega^2 - K_8}{K_7} \tag{14.45} $$

# %%
# NBVAL_CHECK_OUTPUT
modes = ride.natural_frequencies(t)
for f, node in zip(modes.frequency, modes.node):
    print(f"f = {f:.2f} Hz, mode turns about the point {node:+.2f} m ahead of the CG")

# %% [markdown]
# A general eigenvalue solver agrees (a check on the algebra):

# %%
omega, vectors = ride.modes_eigen(t)
print(np.round(omega / (2 * np.pi), 4))

# %% [markdown]
# ## What the modes look like
#
# In each mode every point $x$ ahead of the CG moves $Z - x\Theta$, so the tractor rocks about a
# fixed point, the node. In the 1.68 Hz mode the node lies between the axles, a little behind the
# CG: mostly **pitch**. In the 2.45 Hz mode it lies ahead of the front axle: mostly **bounce**,
# with the front moving less than the rear. The double-exposure still shows each mode at one of its extreme
# positions over the dashed rest position (compare Fig. 14.15):

# %%
_ = modes.plot(tractor=t)

# %% [markdown]
# And animated (both modes shown at the same visual rate; the titles give the true
# frequencies):

# %% tags=["animation", "nbval-ignore-output"]
anim = drawing.animate_modes(t, modes.shapes, frames=20)
HTML(anim.to_jshtml())

# %% [markdown]
# ## Out-of-round tyres: the road-lope speeds
#
# A tyre that is not quite round pushes the tractor once per revolution. Without slip a wheel
# turns $v/c$ times per second ($c$ its rolling circumference), so it excites the natural frequency
# $f$ at the speed $v = f\,c$ (problem 14.9b):

# %%
# NBVAL_CHECK_OUTPUT
lope = ride.road_lope_speeds(t)
print("front tyres excite the modes at", np.round(lope.front, 2), "m/s")
print("rear tyres excite the modes at ", np.round(lope.rear, 2), "m/s")

# %% [markdown]
# ## Forced response with a little damping
#
# Radial tyres damp only a few per cent of critical. Driving over a sinusoidal ground wave, the
# rear tyres see the same wave as the front ones $L/u$ seconds later. The response peaks near the
# natural frequencies:

# %%
damped = ride.ride_model(t, C_f=4e3, C_r=8e3)
resp = ride.frequency_response(damped, np.linspace(0.2, 4.0, 300), 5.0)
_ = resp.plot()

# %% [markdown]
# The same damped tractor driving at 2 m/s over a 50 mm step up (the ground moves up, so
# $z_g$ is negative), in time: it settles on the new level after a few pitch and bounce
# oscillations.


# %%
def step_up(x):
    return np.where(x > 3.0, -0.05, 0.0)  # ground height, m (down positive)


_ = ride.ride_response(damped, 2.0, step_up, 6.0).plot()
# %% [markdown]
# ## Try it: the ride app
#
# Travel speed, a factor on both axles' tyre stiffness, and the damping coefficient of each
# axle in kN s/m (a damping rate, force per unit velocity, not a damping ratio: the default
# 4 kN s/m is a few per cent of critical): see how the frequencies and the response move.

# %% tags=["widget", "nbval-ignore-output"]
widgets.ride_app()

# %% tags=["static-twin", "nbval-ignore-output"]
widgets.static_ride()

# %% [markdown]
# ## Exercises
#
# 1. Lower the tyre pressure so that every tyre is 20 % softer. How do both frequencies change?
#    (Use `ride.natural_frequencies(t, K_f=0.8 * k.K_f, K_r=0.8 * k.K_r)`.)
# 2. Why would the two modes be pure bounce and pure pitch if $K_f a_2 = K_r a_1$?
# 3. The homework prints $K_f$ = 353 and $K_r$ = 379 kN/m. What frequencies result if these are
#    (wrongly) taken as axle totals?
#
# <details><summary>Solutions</summary>
#
# 1. Both scale with $\sqrt{0.8}$ (about -11 %), apart from the small static-load part of $K_8$:
#    about 1.50 and 2.19 Hz.
# 2. Then $K_4 = K_7 = 0$ (eqs for $K_4$, $K_7$ in 14.36-14.37): the equations decouple.
# 3. About 1.07 and 1.35 Hz - far from the printed 1.68 and 2.45 Hz, which is how we know the
#    printed rates are per tyre.
#
# </details>
