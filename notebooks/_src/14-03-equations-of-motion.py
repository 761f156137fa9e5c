# %% [markdown]
# # 14.3 Equations of motion
#
# **What this section answers.** What equations govern the tractor's motion in the side view,
# and how do the steady-state, stability and ride analyses of the later sections follow from
# them? Section 14.3 writes Newton's laws for the two bodies - the rear wheels (eqs 14.1-14.4)
# and the chassis (14.5-14.7) - joins them at the axle (14.8-14.9), combines them for the whole
# tractor (14.10-14.12) and adds slip (14.13) and the drive line (14.14). The book stops there:
# the equations are too coupled to solve by hand. Here `tractorlib.dynamics` integrates them, and
# we watch three scenarios: a steady pull settling, a front lift, and a rearward overturn.

# %%
import matplotlib.pyplot as plt
from IPython.display import HTML

import tractorlib as tl
from tractorlib import drawing, dynamics, statics
from tractorlib.units import deg, kN

t = tl.load_tractor()
plt.rcParams.update({"savefig.dpi": 60, "animation.frame_format": "jpeg"})  # small animation frames

# %% [markdown]
# ## Two bodies, four coordinates
#
# The rear wheels translate with the axle and spin; the chassis translates and pitches. Six
# coordinates ($x_w, z_w, \phi_w$ and $x_c, z_c, \theta$) but the axle is a pin in the chassis:
#
# $$ x_c = x_w + h_{1c}\cos(\theta_{1c}+\theta) \tag{14.8} $$
#
# $$ z_c = z_w - h_{1c}\sin(\theta_{1c}+\theta) \tag{14.9} $$
#
# so four degrees of freedom remain: $x_w$, $z_w$, $\theta$ and $\phi_w$.
#
# ## The rear wheels
#
# Along the ground the wheels are pushed by the gross traction and held back by the motion
# resistance, gravity and the bearing force from the chassis; about their axle, the drive torque
# is resisted by the traction's moment:
#
# $$ m_w\ddot x_w = F_r - TF_r - W_w\sin\beta - H_r \tag{14.1} $$
#
# $$ I_{yyw}(\ddot\phi_w - \ddot\theta) = T_r - F_r r_r \tag{14.4} $$
#
# (14.4 is 14.3 once the normal reaction is placed $e_r = (TF_r/R_r)\,r_r$ ahead of the axle,
# which cancels the motion-resistance moment.) The wheel's absolute rotation is
# $\phi_w - \theta$ because $\phi_w$ is measured relative to the chassis.
#
# ## The chassis and the whole tractor
#
# The chassis feels the bearing forces $H_r$, $V_r$ (equal and opposite to those on the wheels),
# the reaction of the drive torque (nose-up), the front-axle forces, the drawbar and gravity
# (14.5-14.7). Adding the two bodies removes the bearing forces:
#
# $$ m_t\ddot x_t = F_r - TF_f - TF_r - W_t\sin\beta - P\cos\alpha \tag{14.10} $$
#
# $$ m_t\ddot z_t = W_t\cos\beta + P\sin\alpha - R_r - R_f \tag{14.11} $$
#
# and the moment equation 14.12, which contains the extra term $I_{yyw}\ddot\phi_w$ because the
# wheels spin relative to the chassis. Slip and the drive line close the system:
#
# $$ s = 1 - \frac{\dot x_w}{r_r\dot\phi_w} \tag{14.13} $$
#
# $$ I_{yyw}(\ddot\phi_w - \ddot\theta) = \eta\,G\,T_e - F_r r_r \tag{14.14} $$
#
# The library adds what the chapter leaves to other sections: tyre springs for $R_f$, $R_r$
# (14.7), Brixius traction for $F$ and $TF$ (14.4), the engine curve for $T_e$ (14.5).

# %% [markdown]
# ## Scenario 1: a steady pull settles to the static solution
#
# Start rolling, ramp a 30 kN pull on in seventh gear, wait. The accelerations die away and the
# state settles where the static analysis of 14.4-14.5 (all accelerations zero) puts it:

# %%
# NBVAL_CHECK_OUTPUT
sim = dynamics.constant_pull(t, 30 * kN, 7, drawbar_angle=15 * deg)
op = statics.operating_point(t, 30 * kN, 7, drawbar_angle=15 * deg)
print(
    f"simulated after {sim.t[-1]:.0f} s: speed {sim.final('travel_speed'):.3f} m/s, R_f {sim.final('R_f') / kN:.2f} kN"
)
print(f"static solution:        speed {op.travel_speed:.3f} m/s, R_f {op.R_f / kN:.2f} kN")

# %%
_ = sim.plot(("travel_speed", "s_r", "R_f", "R_r"))

# %% [markdown]
# ## Scenario 2: pulling too hard lifts the front
#
# With the raised hitch the stability limit is about 105 kN (14.5). Ask for 120 kN in first gear:
# the front wheels leave the ground and the tractor pitches up - until the rear tyres run out of
# traction and spin (slip near 1), which here saves it.

# %%
lift = dynamics.front_lift(t, 120 * kN, 1, hitch="raised", drawbar_angle=15 * deg)
print(
    f"largest pitch {lift['theta'].max() / deg:.1f} deg, final rear slip {lift.final('s_r'):.2f}, status {lift.status}"
)

# %% tags=["animation", "nbval-ignore-output"]
HTML(drawing.animate_overturn(t, lift.t, lift["theta"], frames=20).to_jshtml())

# %% [markdown]
# ## Scenario 3: the chained post (problem 14.8)
#
# The wheels are held, so all the drive torque lifts the chassis about the axle. The clutch
# opens at 20°. If the chassis is then turning at the book's 1.6 rad/s, it goes over (status
# "overturn"); at 1.2 rad/s it falls back (section 14.6 explains the threshold, about
# 1.31 rad/s):

# %%
# NBVAL_CHECK_OUTPUT
for rate in (1.2, 1.6):
    run = dynamics.post_chained(t, initial_pitch_rate=rate)
    print(
        f"{rate} rad/s: {run.status} at {run.t_end:.2f} s, largest pitch {run.theta_max / deg:.1f} deg"
    )

# %% [markdown]
# Falling back is not a gentle landing. The 1.2 rad/s run ends with status "deflection": the
# chassis swings back down past level and lands on its front tyres so hard that they would
# have to squash beyond their section height to stop it, putting the rims on the ground. The
# tyre model cannot describe that, so the run stops there instead of returning a made-up
# number. The tractor did not overturn, but the front axle takes a heavy blow:

# %%
_ = dynamics.post_chained(t, initial_pitch_rate=1.2).plot(("theta", "pitch_rate", "R_f"))

# %% tags=["animation", "nbval-ignore-output"]
over = dynamics.post_chained(t, initial_pitch_rate=1.6)
HTML(drawing.animate_overturn(t, over.t, over["theta"], slope=15 * deg, frames=20).to_jshtml())

# %% [markdown]
# ## Scenario 4: a bump (the ride problem of 14.7)
#
# At constant speed over a 50 mm bump the tractor bounces and pitches on its tyres; the
# oscillation frequencies are the natural frequencies of 14.7.

# %%
bump = dynamics.terrain(t, 5.0, dynamics.Bump(start=2.0, length=0.5, height=0.05), duration=5.0)
_ = bump.plot(("z_w", "theta", "R_f"))

# %% [markdown]
# ## Exercises
#
# 1. Which of 14.1-14.14 do *not* hold during scenario 3, and which constraint replaces them?
# 2. In scenario 1, the simulated front reaction settles slightly differently from the static
#    value. Name two modelling differences that could explain a small gap.
# 3. Re-run scenario 3 with pitch rates of 1.30 and 1.33 rad/s. Where does the outcome switch,
#    and which equation of section 14.6 predicts it without a simulation?
#
# <details><summary>Solutions</summary>
#
# 1. The wheel equations 14.1-14.4: the post holds the wheels ($\ddot x_w = \ddot z_w =
#    \dot\phi_w = 0$), so only the chassis rotates about the fixed axle (eq. 14.26).
# 2. The simulation's tyres are springs (the chassis sits a little pitched on them), and the
#    dynamic slip needs time to settle; the static model fixes $\theta = 0$.
# 3. Between them: at 1.30 rad/s the chassis falls back (and, as at 1.2 rad/s, bottoms its
#    front tyres: status "deflection"), at 1.33 rad/s it overturns. Eq. 14.29 gives the
#    threshold 1.313 rad/s directly (energy balance of the chassis swinging about the held
#    axle).
#
# </details>
