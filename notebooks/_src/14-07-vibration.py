# %% [markdown]
# # 14.7 The tractor as a two-degree-of-freedom vibrating system
#
# **What this section answers.** An unsuspended tractor rides on its tyres, which act as springs
# (and weak dampers). At which frequencies does it bounce and pitch by itself, what do those
# motions look like, and at which travel speeds will an out-of-round tyre shake it at
# resonance? Section 14.7 writes the vertical and pitch equations of the whole tractor on its tyre
# springs (eqs 14.30-14.35), linearises them (14.36-14.37), and solves the free, undamped case
# for the natural frequencies and mode shapes (14.38-14.45).

# %% tags=["prose"]
import math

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
#
# **What this means for the homework checks.** Each tyre's law has two constants, and they
# were fitted to the book's printed answers: the spring rates and frequencies of Prob. 14.9(a),
# the road speeds of Prob. 14.9(b) and $TF_f$, $TF_r$ of Prob. 14.6(a). Those answers therefore
# match *by construction*; seeing them agree checks the arithmetic, not the model. The
# independent checks, answers the fit never saw, are Prob. 14.5(b), 14.6(b) and 14.7.

# %% tags=["prose"]
# NBVAL_CHECK_OUTPUT
k = ride.tire_spring_rates(t)
print(f"per tyre: front {k.front_per_tire / 1e3:.0f} kN/m, rear {k.rear_per_tire / 1e3:.0f} kN/m")
print(
    f"axle totals: K_f = {k.K_f / 1e3:.1f} kN/m ({k.front_tires} tyres), K_r = {k.K_r / 1e3:.1f} kN/m ({k.rear_tires} tyres)"
)

# %% [markdown]
# ## The equations of motion on tyre springs
#
# Assume level ground, constant forward and wheel speeds, no drawbar pull and $e_r = e_f = 0$.
# The arms of $F_r$, $TF_f$, $TF_r$ about the CG are then equal and their sum is zero, so only the
# normal reactions move the tractor vertically and in pitch:
#
# $$ m_t\ddot z_t = W_t - R_r - R_f \tag{14.30} $$
#
# $$ I_{yyt}\ddot\theta = R_f\,h_{2t}\cos(\theta_{2t}-\theta) - R_r\,h_{1t}\cos(\theta_{1t}+\theta) \tag{14.31} $$
#
# At rest the reactions are the static ones. Write $a_1 = h_{1t}\cos\theta_{1t}$ for the
# horizontal distance from the rear axle to the CG and $a_2 = h_{2t}\cos\theta_{2t}$ from the CG
# to the front axle ($a_1 + a_2 = L$):
#
# $$ R_{rs} = \frac{W_t\,h_{2t}\cos\theta_{2t}}{h_{1t}\cos\theta_{1t}+h_{2t}\cos\theta_{2t}} = \frac{W_t a_2}{L} \tag{14.32} $$
#
# $$ R_{fs} = \frac{W_t\,h_{1t}\cos\theta_{1t}}{h_{1t}\cos\theta_{1t}+h_{2t}\cos\theta_{2t}} = \frac{W_t a_1}{L} \tag{14.33} $$
#
# Each axle's tyres are a spring $K$ and a damper $C$ in parallel (axle totals). Their force
# grows with how far the axle has come down toward the ground, relative to the ground's own
# displacement $z_g$ under it (positive downward, like $Z$). Nose-up pitch lowers the rear axle
# and raises the front:
#
# $$ R_r = R_{rs} + K_r\big[z_t + h_{1t}\sin(\theta_{1t}+\theta) - h_{1t}\sin\theta_{1t} - z_{gr}\big]
#  {}+ C_r\big[\dot z_t + h_{1t}\cos(\theta_{1t}+\theta)\,\dot\theta - \dot z_{gr}\big] \tag{14.34} $$
#
# $$ R_f = R_{fs} + K_f\big[z_t + h_{2t}\sin(\theta_{2t}-\theta) - h_{2t}\sin\theta_{2t} - z_{gf}\big]
#  {}+ C_f\big[\dot z_t - h_{2t}\cos(\theta_{2t}-\theta)\,\dot\theta - \dot z_{gf}\big] \tag{14.35} $$
#
# ## The linear model
#
# Substitute 14.34-14.35 into 14.30-14.31, set $\sin\theta \approx \theta$, $\cos\theta \approx 1$,
# drop products of the motion variables (but keep $\theta$ times the static loads and ground
# inputs) and use the static balance $W_t = R_{rs} + R_{fs}$, $R_{fs}a_2 = R_{rs}a_1$:
#
# $$ \ddot z_t + K_1\dot z_t + K_2\dot\theta + K_3 z_t + K_4\theta
#  = \frac{K_r z_{gr} + K_f z_{gf} + C_r\dot z_{gr} + C_f\dot z_{gf}}{m_t} \tag{14.36} $$
#
# $$ \ddot\theta + K_5\dot z_t + K_6\dot\theta + K_7 z_t + K_8\theta
#  = \frac{(K_r z_{gr} + C_r\dot z_{gr})\,a_1 - (K_f z_{gf} + C_f\dot z_{gf})\,a_2}{I_{yyt}} \tag{14.37} $$
#
# with the lumped coefficients
#
# $$ K_1 = \frac{C_f + C_r}{m_t},\quad K_2 = \frac{C_r a_1 - C_f a_2}{m_t},\quad
#    K_3 = \frac{K_f + K_r}{m_t},\quad K_4 = \frac{K_r a_1 - K_f a_2}{m_t}, $$
#
# $$ K_5 = \frac{C_r a_1 - C_f a_2}{I_{yyt}},\quad K_6 = \frac{C_f a_2^2 + C_r a_1^2}{I_{yyt}},\quad
#    K_7 = \frac{K_r a_1 - K_f a_2}{I_{yyt}}, $$
#
# $$ K_8 = \frac{K_f a_2^2 + K_r a_1^2 - \big[R_{fs} - K_f z_{gf} - C_f\dot z_{gf}\big]\,h_{2t}\sin\theta_{2t}
#  {}- \big[R_{rs} - K_r z_{gr} - C_r\dot z_{gr}\big]\,h_{1t}\sin\theta_{1t}}{I_{yyt}} . $$
#
# The bracketed terms of $K_8$ come from the arms of the tyre forces changing with pitch; in free
# vibration only their static parts $R_{fs}$, $R_{rs}$ remain.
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
# balance, $K_f a_2 = K_r a_1$). $K_8$ also contains a small negative part from the static loads:
# the CG sits above the axles, which acts like an inverted pendulum.

# %%
K = ride.ride_model(t).coefficients()
print("  ".join(f"{name} = {K[name]:.2f}" for name in ("K3", "K4", "K7", "K8")))

# %% [markdown]
# Try a motion in which both coordinates vibrate at one circular frequency $\omega$ with
# amplitudes $Z$ and $\Theta$:
#
# $$ z_t = Z\sin\omega t \tag{14.40} $$
#
# $$ \theta = \Theta\sin\omega t \tag{14.41} $$
#
# Substituted into 14.38-14.39, the $\sin\omega t$ cancels and two linear equations remain:
#
# $$ (K_3-\omega^2)\,Z + K_4\,\Theta = 0 \tag{14.42} $$
#
# $$ K_7\,Z + (K_8-\omega^2)\,\Theta = 0 \tag{14.43} $$
#
# They have a non-zero solution only when their determinant vanishes,
# $(K_3-\omega^2)(K_8-\omega^2) - K_4K_7 = 0$, a quadratic in $\omega^2$:
#
# $$ \omega^2 = \frac{(K_3+K_8) \pm \sqrt{(K_3+K_8)^2 - 4(K_3K_8 - K_4K_7)}}{2} \tag{14.44} $$
#
# $$ \frac{Z}{\Theta} = \frac{K_4}{\omega^2 - K_3} = \frac{\omega^2 - K_8}{K_7} \tag{14.45} $$

# %% tags=["prose"]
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
# fixed point, the node. In the {{ fmt(modes.frequency[0], ".2f") }} Hz mode the node lies between
# the axles, a little behind the CG: mostly **pitch**. In the
# {{ fmt(modes.frequency[1], ".2f") }} Hz mode it lies ahead of the front axle: mostly **bounce**,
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
# Radial tyres damp only a few per cent of critical. The dampers used here,
# $C_f$ = 4 and $C_r$ = 8 kN s/m, are {{ fmt(zeta_f, ".1%") }} (front) and
# {{ fmt(zeta_r, ".1%") }} (rear) of each axle's critical damping $2\sqrt{K R_s/g}$. (The
# simulations of §14.3 use 10 %, so that their transients settle quickly.) Driving at
# {{ fmt(u, ".0f") }} m/s over a sinusoidal ground wave, the rear tyres see the same wave as the
# front ones $L/u$ seconds later:

# %% tags=["prose"]
from scipy.signal import find_peaks

damped = ride.ride_model(t, C_f=4e3, C_r=8e3)
R_fs, R_rs = damped.static_loads
zeta_f = 4e3 / (2 * math.sqrt(k.K_f * R_fs / t.gravity))
zeta_r = 8e3 / (2 * math.sqrt(k.K_r * R_rs / t.gravity))
u, freq = 5.0, np.linspace(0.2, 4.0, 1901)  # m/s; Hz
resp = ride.frequency_response(damped, freq, u)
dips = freq[find_peaks(-np.abs(resp.bounce))[0]]  # the two minima of the bounce response

# %%
_ = resp.plot()

# %% [markdown]
# The response peaks near the natural frequencies, and the bounce curve has two dips that are
# not resonances at all:
#
# - **Wheelbase filtering**, at {{ fmt(dips[0], ".2f") }} Hz. When the rear tyres meet the wave
#   half a period after the front ones, $L/u = 1/(2f)$, the front is pushed up while the rear is
#   let down: no net vertical push, only pitch. That happens at $f = u/(2L)$ =
#   {{ fmt(u / (2 * t.wheelbase), ".2f") }} Hz at {{ fmt(u, ".0f") }} m/s (and again at
#   3, 5, ... times it). The null moves with speed.
# - **An antiresonance**, at {{ fmt(dips[1], ".2f") }} Hz, between the two natural frequencies.
#   Both modes move the CG vertically; below the upper mode's frequency and above the lower one's
#   they respond in opposite phase, and near {{ fmt(dips[1], ".2f") }} Hz their bounce parts
#   nearly cancel. Unlike the wheelbase null it stays near the same frequency when the speed
#   changes, because it belongs to the tractor, not to the input.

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
# 4 kN s/m on both axles is {{ fmt(zeta_f, ".1%") }} of critical at the front,
# {{ fmt(4e3 / 8e3 * zeta_r, ".1%") }} at the rear): see how the frequencies and the response
# move.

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
# 1. Both scale with $\sqrt{0.8}$ ({{ fmt(math.sqrt(0.8) - 1, ".1%") }}), apart from the small
#    static-load part of $K_8$: {{ fmt(soft[0], ".2f") }} and {{ fmt(soft[1], ".2f") }} Hz.
# 2. With $a_1 = h_{1t}\cos\theta_{1t}$ and $a_2 = h_{2t}\cos\theta_{2t}$ (the horizontal
#    distances from the CG to the rear and front axles), $K_4$ and $K_7$ are proportional to
#    $K_r a_1 - K_f a_2$ (eqs 14.36-14.37), so $K_f a_2 = K_r a_1$ makes them zero: the
#    equations decouple. (The dampers decouple too only if $C_f a_2 = C_r a_1$.)
# 3. {{ fmt(wrong[0], ".2f") }} and {{ fmt(wrong[1], ".2f") }} Hz - far from the printed 1.68
#    and 2.45 Hz, which is how we know the printed rates are per tyre.
#
# </details>

# %% tags=["prose"]
soft = ride.natural_frequencies(t, K_f=0.8 * k.K_f, K_r=0.8 * k.K_r).frequency  # exercise 1
wrong = ride.natural_frequencies(t, K_f=353e3, K_r=379e3).frequency  # exercise 3

# %% [markdown]
# ### A new exercise: power hop, in words
#
# Some four-wheel-drive tractors pulling hard in the field start to bounce and pitch violently,
# the front and rear axles hopping out of phase: *power hop*. Using the model of this section
# and the traction relations of §14.4, explain how a tractor can excite its own pitch mode
# while pulling, why it happens at high pull and large slip, and which set-up changes the
# practice literature recommends (and why they should help).

# %% [markdown] tags=["solution"]
# **Solution (in words).** At a steady pull each axle's gross traction depends on its load
# (through $B_n$ and $R$) and on its slip. When the chassis pitches nose-up, load moves from the
# front tyres to the rear (eq. 14.34-14.35: nose-up lowers the rear axle onto its tyres); near
# the traction limit the front tyres then lose grip and slip more, the rear ones grip, and the
# drawbar and drive torques (eq. 14.12, which couples traction to pitch through their arms)
# push the nose further. The pull therefore changes in step with the pitch motion, and if it
# adds energy faster than the tyres' weak damping (a few per cent of critical, above) takes it
# out, the pitch mode of eqs 14.38-14.45 grows instead of dying away. It happens at high pull
# because only there is traction sensitive enough to load and slip (the flat top of the
# $\mu_g$ curve, on soil near its limit), and on firm soil because soft soil would damp the
# motion. The remedies change the terms of this loop: ballast and tyre pressure change $K_f$,
# $K_r$ and so the mode's frequency (and liquid ballast adds damping); a correct front lead
# keeps the axles from fighting each other and storing wind-up in the drive line; less slip
# (more weight, lower pull) moves the operating point off the steep part of the traction curve.
# The linear model of this section has no traction in it, so it cannot show power hop; a model
# that coupled eqs 14.12 and 14.20 with the tyre springs could.

# %% [markdown]
# > **Common mistakes in this section**
# >
# > - Taking the book's printed tyre rates as axle totals: $K_f$, $K_r$ in eqs 14.34-14.37 are
# >   sums over the axle's tyres (2 front, 4 rear), the printed ones per tyre.
# > - Giving $\omega$ in rad/s where a frequency in Hz is asked: $f = \omega/2\pi$.
# > - The road-lope speed from the radius: one revolution covers the rolling circumference, so
# >   $v = f \times$ circumference, with $f$ in Hz and the rolling (not static) circumference.
# > - Dropping the static-load terms of $K_8$: the frequencies barely move, but the road speeds
# >   of Prob. 14.9(b) do.
# > - Confusing the damping rate $C$ (N s/m) with the damping ratio (a fraction of critical).
