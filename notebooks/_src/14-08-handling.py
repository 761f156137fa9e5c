# %% [markdown]
# # 14.8 Transient and steady-state handling
#
# **What this section answers.** How does the tractor respond to the steering wheel: does it
# turn more or less than the front wheels' geometry suggests as speed rises (understeer or
# oversteer), is there a speed above which it becomes directionally unstable, and how quickly
# does it settle into a turn? Section 14.8 uses a single-track ("bicycle") model in plan view
# with linear tyres (eqs 14.46-14.49) and its steady turn (14.50-14.52), which defines the
# understeer coefficient $K_{us}$.

# %% tags=["prose"]
import matplotlib.pyplot as plt
import numpy as np

import tractorlib as tl
from tractorlib import handling, plotting, stability, widgets

t = tl.load_tractor()

# %% [markdown]
# ## Tyres that steer by slipping sideways
#
# A rolling tyre generates a lateral force only if it moves a little sideways relative to where
# it points: the slip angle $\alpha_s$. For small angles the force is linear,
# $L = -C_\alpha\alpha_s$, with the cornering stiffness $C_\alpha$ (here axle totals: per-tyre
# value times the number of tyres).
#
# ## The single-track model and its signs
#
# Vehicle axes: $x$ forward, $y$ to the right, $z$ down; yaw rate $r$ positive turning right.
# The CG moves forward at the constant speed $u$ and sideways at $v$; the front axle is
# $x_{fw}$ ahead of the CG, the rear axle $x_{cg}$ behind it ($L = x_{fw} + x_{cg}$), and the
# front wheels are steered by $\delta_f$. The velocity of the front axle points at the angle
# $\tan^{-1}[(v + x_{fw} r)/u]$, that of the rear axle at $\tan^{-1}[(v - x_{cg} r)/u]$, so the
# slip angles (direction of travel minus direction the wheel points) are
#
# $$ \alpha_{sf} = \tan^{-1}\!\left(\frac{v + x_{fw}\,r}{u}\right) - \delta_f, \qquad
#    \alpha_{sr} = \tan^{-1}\!\left(\frac{v - x_{cg}\,r}{u}\right) $$
#
# In a right turn both come out **negative** and the lateral forces $L_f = -C_{\alpha f}\alpha_{sf}$,
# $L_r = -C_{\alpha r}\alpha_{sr}$ positive (toward the centre of the turn). The lateral
# acceleration of the CG is $\dot v + u r$, and with $I_{zzt}$ the yaw inertia about the CG,
#
# $$ m_t(\dot v + u r) = L_f\cos\delta_f + L_r \tag{14.46} $$
#
# $$ I_{zzt}\,\dot r = L_f\cos\delta_f\,x_{fw} - L_r\,x_{cg} \tag{14.47} $$
#
# With linear tyres and small angles ($\tan^{-1}x \approx x$, $\cos\delta_f \approx 1$):
#
# $$ m_t(\dot v + u r) = -C_{\alpha f}\left(\frac{v + x_{fw} r}{u} - \delta_f\right) - C_{\alpha r}\,\frac{v - x_{cg} r}{u} \tag{14.48} $$
#
# $$ I_{zzt}\,\dot r = -C_{\alpha f}\left(\frac{v + x_{fw} r}{u} - \delta_f\right)x_{fw} + C_{\alpha r}\,\frac{v - x_{cg} r}{u}\,x_{cg} \tag{14.49} $$
#
# two linear equations in $v$ and $r$ with $\delta_f(t)$ as the input.

# %% tags=["prose"]
# NBVAL_CHECK_OUTPUT
C_af, C_ar = handling.axle_cornering_stiffness(t)
print(f"C_af = {C_af / 1e3:.0f} kN/rad (2 tyres), C_ar = {C_ar / 1e3:.0f} kN/rad (4 tyres)")

# %% [markdown]
# ## The steady turn and the understeer coefficient
#
# In a steady turn of radius $R$ at speed $u$ on level ground, $\dot v = \dot r = 0$ and
# $r = u/R$; with small angles 14.46-14.47 become
#
# $$ m_t(\dot v + u r) = m_t u^2/R = L_f + L_r \tag{14.50} $$
#
# $$ I_{zzt}\,\dot r = 0 = L_f x_{fw} - L_r x_{cg} \tag{14.51} $$
#
# so $L_r = L_f x_{fw}/x_{cg}$ and $L_f = (x_{cg}/L)\,m_t u^2/R = (W_f/g)(u^2/R)$, where
# $W_f = x_{cg}W_t/L$ is the static front **axle** load (in §14.4 the same letter was the load on
# one tyre). Each axle supplies the centripetal force for the share of the weight it carries,
# $|\alpha_{sf}| = \frac{W_f}{g C_{\alpha f}}\frac{u^2}{R}$, and likewise at the rear. The
# geometry of the turn, $\delta_f = L/R + |\alpha_{sf}| - |\alpha_{sr}|$, then fixes the steer angle:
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
# much softer, e.g. under-inflated) for comparison. The speed axis runs past what the model
# may be trusted with, and the figure shades two limits. Beyond
# {{ fmt(u_linear, ".1f") }} m/s the lateral acceleration $u^2/R$ exceeds 0.3 g, where tyres stop
# being linear (the handling app flags such settings as outside the linear model); at 15 m/s it would be
# {{ fmt(15**2 / 20 / t.gravity, ".2f") }} g. And at {{ fmt(u_tip, ".1f") }} m/s the tractor would
# tip over on that radius (eq. 14.53, §14.9) long before its steering told the driver anything:

# %% tags=["prose"]
soft = handling.bicycle_model(t, C_ar=0.4 * C_ar, yaw_inertia="pitch")
both = {"homework tractor": t, "rear $C_\\alpha$ x 0.4": soft}
u_linear = np.sqrt(0.3 * t.gravity * 20.0)  # u^2 / R = 0.3 g on R = 20 m
u_tip = stability.overturn_speed(t, 20.0)  # eq. 14.53

# %%
ax = plotting.steer_angle_curves(both, np.linspace(0, 15, 61), 20.0)[0].axes
ax.axvspan(u_linear, 15, color="C1", alpha=0.15, label="beyond 0.3 g: tyres not linear")
ax.axvspan(u_tip, 15, color="C3", alpha=0.25, label="tips over (eq. 14.53)")
_ = ax.legend(fontsize="small", loc="upper left")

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
# the book gives no value (it says only how it is measured, §14.11), so *we* assume
# $I_{zz} \approx I_{yy}$ (the pitch inertia) - a rough stand-in of ours, not the book's; below
# we see how much it matters. Above the critical speed an oversteering vehicle has a positive
# real eigenvalue.
#
# The curves have a kink (for the homework tractor at {{ fmt(u_kink, ".1f") }} m/s). Below it
# the two eigenvalues are real and different, and the plot follows the larger (slower) one;
# at the kink they meet, and above it they are a complex pair with one common real part: the
# response to a disturbance becomes a decaying oscillation, and the curve follows that shared
# real part from then on.

# %% tags=["prose"]
speeds = np.linspace(1, 25, 2401)
complex_pair = np.abs(handling.eigenvalues(t, speeds, yaw_inertia="pitch").imag).max(axis=-1) > 0
u_kink = speeds[np.argmax(complex_pair)]  # first speed with a complex pair

# %%
_ = plotting.stability_curves(both, np.linspace(1, 25, 100), yaw_inertia="pitch")

# %% [markdown]
# A step steer of 0.05 rad at 5 m/s: the yaw rate settles on the steady value of eq. 14.52 within
# about {{ fmt(settle, ".1f") }} s (to 2 %).

# %% tags=["prose"]
step = handling.step_steer(t, 5.0, 0.05, duration=3.0, yaw_inertia="pitch")
settle = step.t[np.nonzero(np.abs(step.r - step.r_ss) > 0.02 * abs(step.r_ss))[0][-1] + 1]

# %%
_ = step.plot()

# %% [markdown]
# How much does our guess of $I_{zzt}$ matter? The same step with the yaw inertia 30 % lower
# and higher: the steady yaw rate is the same (eq. 14.52 has no inertia in it), and the time to
# settle changes by roughly the square root of the inertia ratio, from
# {{ fmt(settles[0], ".2f") }} to {{ fmt(settles[-1], ".2f") }} s:

# %% tags=["prose"]
# NBVAL_CHECK_OUTPUT
I_yy = t.pitch_inertia
settles = []
_, ax = plt.subplots(figsize=(6, 3))
for f in (0.7, 1.0, 1.3):
    run = handling.step_steer(t, 5.0, 0.05, duration=3.0, yaw_inertia=f * I_yy)
    late = np.nonzero(np.abs(run.r - run.r_ss) > 0.02 * abs(run.r_ss))[0][-1] + 1
    settles.append(run.t[late])
    ax.plot(run.t, run.r, label=f"$I_{{zz}}$ = {f:.1f} $I_{{yy}}$: settles in {run.t[late]:.2f} s")
ax.set(xlabel="time (s)", ylabel="yaw rate r (rad/s)")
_ = ax.legend(fontsize="small")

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
# 3. $R = (L + K_{us}u^2/g)/\delta_f$ = {{ fmt(R8, ".1f") }} m.
#
# </details>

# %% tags=["prose"]
R8 = handling.turn_radius(t, 8.0, 0.15)  # exercise 3

# %% [markdown]
# ### A new exercise: understeer while pulling
#
# §14.8 remarks that the axle loads of a tractor under drawbar load make it tend toward
# oversteer. Compute $K_{us}$ with the axle loads under a 30 kN pull (15° drawbar, eq. 14.20)
# in place of the static ones, keeping the cornering stiffnesses, and say what changes. Is
# there now a critical speed, and does it matter for a tractor?

# %% [markdown] tags=["solution"]
# **Solution.** The pull moves load from the front axle to the rear; $W_f/C_{\alpha f}$ falls and
# $W_r/C_{\alpha r}$ grows, so $K_{us}$ falls, here through zero:

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
from tractorlib import statics
from tractorlib.units import deg, kN

f = statics.solve_forces(t, 30 * kN, drawbar_angle=15 * deg)
K_pull = f.R_f / C_af - f.R_r / C_ar  # eq. 14.52 with the loaded axle loads
print(f"K_us static {handling.understeer_coefficient(t):+.4f} rad, under 30 kN {K_pull:+.4f} rad")
print(f"critical speed sqrt(-L g / K_us) = {np.sqrt(-t.wheelbase * t.gravity / K_pull):.1f} m/s")

# %% [markdown] tags=["solution"]
# The pulling tractor oversteers, so it has a critical speed, but one far above any speed at
# which it pulls 30 kN: the tendency is real (the driver feels the front go light and the
# steering get quick), the instability is not. (The model keeps $C_\alpha$ fixed; in reality the
# lighter front tyres also lose cornering stiffness, and traction uses up some of the rear
# tyres' side grip, which pushes the other way.)

# %% [markdown]
# > **Common mistakes in this section**
# >
# > - Using one tyre's cornering stiffness for an axle: $C_{\alpha f}$, $C_{\alpha r}$ are axle
# >   totals (2 × front tyre, 4 × rear tyre).
# > - Masses where the axle *weights* belong in eq. 14.52: $W_f/C_{\alpha f}$ has units of rad
# >   only with $W_f$ in newtons.
# > - Slip-angle signs: in a right turn both slip angles are negative and both lateral forces
# >   positive; the geometry uses their magnitudes.
# > - Taking $W_f$, $W_r$ as tyre loads (their §14.4 meaning) instead of axle loads.
# > - Trusting the linear model past about 0.3 g, or past the speed at which the tractor tips.
