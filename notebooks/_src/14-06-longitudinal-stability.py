# %% [markdown]
# # 14.6 Longitudinal stability: rearward overturn
#
# **What this section answers.** When does a tractor flip over backwards? Once the front wheels
# are off the ground the chassis swings about the rear axle like a (top-heavy) pendulum. Section
# 14.6 writes the moment balance about the axle (eq. 14.26), simplifies it for a tractor whose
# wheels are held (eq. 14.27) and integrates it once to an energy balance (eq. 14.29): the
# pitch rate that, at a given angle, carries the chassis just up to its balance point. Faster,
# and the tractor goes over. We compute that rate, simulate both outcomes and animate them.

# %%
import matplotlib.pyplot as plt
import numpy as np
from IPython.display import HTML

import tractorlib as tl
from tractorlib import drawing, plotting, stability, widgets
from tractorlib.units import deg, kN, mm

t = tl.load_tractor()
plt.rcParams.update({"savefig.dpi": 60, "animation.frame_format": "jpeg"})  # small animation frames

# %% [markdown]
# ## The chassis as a hinged body
#
# With the front wheels up and the rear wheels not moving, only the chassis rotates, about the
# rear-axle centre. Its inertia about that axis (parallel-axis theorem) and its CG position come
# from the chassis properties of 14.11:

# %%
# NBVAL_CHECK_OUTPUT
c = stability.chassis_pivot(t)
print(
    f"W_c = {c.weight / kN:.4f} kN, h1c = {c.h1c / mm:.1f} mm at theta1c = {c.theta1c / deg:.2f} deg"
)
print(f"I_yyc + m_c h1c^2 = {c.inertia_axle:.0f} kg m^2")

# %% [markdown]
# The full balance about the axle has the drive torque, the drawbar force, the weight and the
# inertia forces of an accelerating axle. Held wheels, no pull and the clutch released leave only
# the weight:
#
# $$ (I_{yyc} + m_c h_{1c}^2)\,\ddot\theta = -W_c h_{1c}\cos(\theta_{1c}+\beta+\theta) \tag{14.27} $$
#
# $\theta_{1c}+\beta+\theta$ is the true angle of the axle-to-CG line above the horizontal; at
# 90° the CG is straight above the axle - the balance point.

# %%
# NBVAL_CHECK_OUTPUT
for beta in (0, 15):
    print(
        f"slope {beta:2d} deg: balance point at theta = "
        f"{stability.static_instability_angle(t, beta * deg) / deg:.2f} deg"
    )

# %% [markdown]
# ## The critical pitch rate
#
# Multiplying 14.27 by $\dot\theta$ and integrating from the current state to the balance point
# (where the rate would just reach zero) gives the rotational kinetic energy needed to lift the
# chassis CG over the axle:
#
# $$ \tfrac12 (I_{yyc} + m_c h_{1c}^2)\,\dot\theta_s^{\,2} = W_c h_{1c}\,[1 - \sin(\theta_{1c}+\beta+\theta_s)] \tag{14.29} $$

# %%
_ = plotting.critical_rate_curves(t, np.array([0, 10, 15, 20]) * deg)

# %% [markdown]
# Problem 14.8: a stuck tractor on an effective 15° slope, clutch released at 20° with the
# chassis pitching back at 1.6 rad/s:

# %%
# NBVAL_CHECK_OUTPUT
rate = stability.critical_pitch_rate(t, 20 * deg, 15 * deg)
print(
    f"critical rate at 20 deg on 15 deg: {rate:.2f} rad/s -> 1.6 rad/s "
    f"{'overturns' if 1.6 > rate else 'recovers'}"
)

# %% [markdown]
# ## Simulating both outcomes
#
# Integrating eq. 14.27 in time confirms the energy argument. Released at 20° on the 15° slope,
# a chassis turning at 1.2 rad/s falls back; at 1.6 rad/s it passes the balance point:

# %%
# NBVAL_CHECK_OUTPUT
runs = {w: stability.simulate_rearward_pitch(t, 20 * deg, w, slope=15 * deg) for w in (1.2, 1.6)}
for w, r in runs.items():
    print(
        f"{w} rad/s: {r.status!r}, largest angle {r.theta_max / deg:.1f} deg, after {r.event_time:.2f} s"
    )

# %% [markdown]
# Each run is a result object: its `status` is `"overturn"` or `"ok"` (it recovers), and
# `.plot()` draws its history against the balance point:

# %%
_ = runs[1.6].plot()

# %% tags=["animation", "nbval-ignore-output"]
anim = drawing.animate_overturn(t, runs[1.2].t, runs[1.2].theta, slope=15 * deg, frames=20)
HTML(anim.to_jshtml())

# %% tags=["animation", "nbval-ignore-output"]
anim = drawing.animate_overturn(t, runs[1.6].t, runs[1.6].theta, slope=15 * deg, frames=20)
HTML(anim.to_jshtml())

# %% [markdown]
# ## With the clutch engaged
#
# Eq. 14.26 adds the drive torque: while the wheels are held, the axle torque pushes the chassis
# nose-up directly (the reaction of $T_r$). On the 15° slope the weight's moment about the axle is
# $W_c h_{1c}\cos(\theta_{1c}+\beta) \approx$ 110 kN m. First gear at 2150 rpm delivers
# $\eta\,G_1 T_e$ = 0.85 × 316.55 × 500 N m ≈ 135 kN m, more than enough to lift the chassis:

# %%
# NBVAL_CHECK_OUTPUT
for torque in (0.0, 100e3, 0.85 * 316.55 * 500):
    acc = stability.chassis_pitch_acceleration(t, 0.0, slope=15 * deg, axle_torque=torque)
    print(f"T_r = {torque / 1e3:5.1f} kN m: pitch acceleration {acc:+.2f} rad/s^2")

# %% [markdown]
# ## Try it: the rearward-overturn app
#
# Slope, hitch height, drawbar angle and rotation angle: the app shows the margin to overturning
# and the critical pitch rate.

# %% tags=["widget", "nbval-ignore-output"]
widgets.rearward_overturn_app()

# %% tags=["static-twin", "nbval-ignore-output"]
widgets.static_rearward_overturn()

# %% [markdown]
# ## Exercises
#
# 1. Why do eqs 14.27-14.29 use the *chassis* mass and inertia, not those of the whole tractor?
# 2. Why is chaining a post *ahead* of the rear wheels (problem 14.8) so dangerous, compared with
#    the wheels being free to roll?
# 3. Read the critical rate at $\theta = 0$ on level ground from the plot. What does it mean
#    physically?
#
# <details><summary>Solutions</summary>
#
# 1. The rear wheels are held and do not rotate with the chassis; only the chassis swings about
#    the axle.
# 2. With free wheels, the axle torque would mostly drive the tractor forward; with the wheels
#    held, all of it reacts on the chassis as a nose-up moment.
# 3. About 2.2 rad/s: the rate a level tractor's chassis, starting from rest position, would
#    need to reach the balance point with no further help from the engine.
#
# </details>
