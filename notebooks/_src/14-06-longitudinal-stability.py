# %% [markdown]
# # 14.6 Longitudinal stability: rearward overturn
#
# **What this section answers.** When does a tractor flip over backwards? Once the front wheels
# are off the ground the chassis swings about the rear axle like a (top-heavy) pendulum. Section
# 14.6 writes the moment balance about the axle (eq. 14.26), simplifies it for a tractor whose
# wheels are held (eq. 14.27) and integrates it once to an energy balance (eq. 14.29): the
# pitch rate that, at a given angle, carries the chassis just up to its balance point. Faster,
# and the tractor goes over. We compute that rate, simulate both outcomes and animate them.

# %% tags=["prose"]
import math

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
# from the chassis properties of §14.11 (Prob. 14.3):

# %% tags=["prose"]
# NBVAL_CHECK_OUTPUT
c = stability.chassis_pivot(t)
print(
    f"W_c = {c.weight / kN:.4f} kN, h1c = {c.h1c / mm:.1f} mm at theta1c = {c.theta1c / deg:.2f} deg"
)
print(f"I_yyc + m_c h1c^2 = {c.inertia_axle:.0f} kg m^2")

# %% [markdown]
# ## The moment balance about the rear axle
#
# With the front wheels up, $R_f = TF_f = 0$. Put the inertia forces $-m_c\ddot x_c$,
# $-m_c\ddot z_c$ at the chassis CG and the inertia couple $I_{yyc}\ddot\theta$ on the
# chassis (d'Alembert), take moments about the rear-axle centre, and express $\ddot x_c$,
# $\ddot z_c$ through the axle's motion with the joint constraints 14.8-14.9. The
# centripetal ($\dot\theta^2$) parts pass through the axle and drop out, leaving
#
# $$ \begin{aligned}
# (I_{yyc} + m_c h_{1c}^2)\,\ddot\theta ={}& T_r - W_c h_{1c}\cos(\theta_{1c}+\beta+\theta)
#  {}- P\cos\alpha\,h_3\cos(\phi_0-\theta) + P\sin\alpha\,h_3\sin(\phi_0-\theta)\cr
# &+ m_c\ddot z_w\,h_{1c}\cos(\theta_{1c}+\theta) + m_c\ddot x_w\,h_{1c}\sin(\theta_{1c}+\theta)
# \end{aligned} \tag{14.26} $$
#
# ($\phi_0$ is the hitch angle at $\theta = 0$; as the chassis pitches up the hitch swings
# with it.) The drawbar terms carry the chapter's main safety message about the hitch. The
# parallel part of the pull, $P\cos\alpha$, acts on the arm $h_3\cos(\phi_0-\theta)$, the
# hitch's depth below the axle: it *restores* (nose-down) as long as the hitch is below the
# axle, and the lower the hitch, the larger that arm. The downward part $P\sin\alpha$ acts on
# the arm $h_3\sin(\phi_0-\theta)$ behind the axle and lifts the nose. A hitch raised above
# the axle, or pulled steeply downward, turns the drawbar from a stabiliser into an
# overturning moment; a properly placed low hitch can hold the chassis in a balanced nose-up
# attitude (as in the §14.3 notebook) instead of letting it go over. The drive torque $T_r$
# always lifts the nose.
#
# Held wheels ($\ddot x_w = \ddot z_w = 0$), no pull and the clutch disengaged ($T_r = 0$)
# leave only the weight:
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
# Since $\ddot\theta\,d\theta = \dot\theta\,d\dot\theta$, and $d\theta = d(\theta_{1c}+\beta+\theta)$
# because $\theta_{1c}+\beta$ is constant, eq. 14.27 can be written as
#
# $$ (I_{yyc} + m_c h_{1c}^2)\,\dot\theta\,d\dot\theta = -W_c h_{1c}\cos(\theta_{1c}+\beta+\theta)\,d(\theta_{1c}+\beta+\theta) \tag{14.28} $$
#
# Integrating from the current state $(\theta_s, \dot\theta_s)$ to the balance point (where
# $\theta_{1c}+\beta+\theta = 90°$ and the rate would just reach zero) gives the rotational
# kinetic energy needed to lift the chassis CG over the axle:
#
# $$ \tfrac12 (I_{yyc} + m_c h_{1c}^2)\,\dot\theta_s^{\,2} = W_c h_{1c}\,[1 - \sin(\theta_{1c}+\beta+\theta_s)] \tag{14.29} $$

# %%
_ = plotting.critical_rate_curves(t, np.array([0, 10, 15, 20]) * deg)

# %% [markdown]
# Problem 14.8: a stuck tractor on an effective 15° slope; the operator engages the clutch
# (the book's "releases the clutch": lets the pedal up) in first gear, the chassis pitches back,
# and at 20° the clutch is disengaged (pedal pressed) with the chassis turning at 1.6 rad/s:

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
# Integrating eq. 14.27 in time confirms the energy argument. Declutched at 20° on the 15°
# slope, a chassis turning at 1.2 rad/s falls back; at 1.6 rad/s it passes the balance point:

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
# $W_c h_{1c}\cos(\theta_{1c}+\beta)$ = {{ fmt(weight_moment / 1e3, ".0f") }} kN m. First gear
# with the engine at its rated {{ fmt(eng.rated_speed / rpm, ".0f") }} rpm delivers
# $\eta\,G_1 T_e$ = {{ fmt(t.drivetrain.efficiency, ".2f") }} × {{ fmt(G1, ".2f") }} ×
# {{ fmt(eng.torque(eng.rated_speed), ".0f") }} N m = {{ fmt(axle_rated / 1e3, ".0f") }} kN m,
# already more than enough to lift the chassis. And that is a lower bound: with the wheels held
# the engine is loaded down its torque curve, and before it stalls it gives up to
# {{ fmt(eng.max_running_torque, ".0f") }} N m, that is {{ fmt(axle_max / 1e3, ".0f") }} kN m at the
# axle:

# %% tags=["prose"]
from tractorlib.units import rpm  # noqa: F401 (used in the prose)

eng, G1 = t.drivetrain.engine, t.drivetrain.gear_ratios[0]
weight_moment = c.weight * c.h1c * math.cos(c.theta1c + 15 * deg)
axle_rated = t.drivetrain.efficiency * G1 * eng.torque(eng.rated_speed)
axle_max = t.drivetrain.efficiency * G1 * eng.max_running_torque

# %%
# NBVAL_CHECK_OUTPUT
for torque in (0.0, 100e3, axle_rated, axle_max):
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
# 3. About {{ fmt(rate_level, ".1f") }} rad/s: the rate a level tractor's chassis, starting from rest position, would
#    need to reach the balance point with no further help from the engine.
#
# </details>

# %% tags=["prose"]
rate_level = stability.critical_pitch_rate(t, 0.0)  # exercise 3

# %% [markdown]
# > **Common mistakes in this section**
# >
# > - Using the whole tractor's mass and inertia: the body that swings about the held axle is
# >   the chassis ($m_c$, $I_{yyc}$, $h_{1c}$, $\theta_{1c}$ of Prob. 14.3).
# > - Forgetting the parallel-axis term: the inertia about the axle is $I_{yyc} + m_c h_{1c}^2$.
# > - The slope's sign: on the effective slope of Prob. 14.8 the tractor is tilted backward, so
# >   $\beta$ adds to $\theta_{1c}+\theta$ and brings the balance point closer.
# > - Reading "releases the clutch" as disengaging it: in the book it means letting the pedal up,
# >   so the engine drives the held wheels.
# > - Taking the angle in degrees inside $\sin$ and $\cos$ on a calculator set to radians (or the
# >   other way round).
