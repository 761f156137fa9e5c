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
import math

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
# The agreement is close but not exact, and the difference is physics, not numerics. The
# simulated tractor stands on springy tyres: under the pull the rear tyres squash a little more
# and the front ones a little less, so the chassis sits tilted nose-up by about 0.6 deg (0.9 deg
# on a 10 deg slope). That tilt shifts the lever arms of the weight and of the drawbar, moves a
# few hundred newtons of load from the front axle to the rear, and the better-loaded rear tyres
# then need a little less slip. On level ground the slip differs by only 6e-6; for the 2WD
# tractor on a 10 deg slope the rear slip comes out 3.9e-4 lower and the speed 0.05 % higher
# than the rigid statics say. Make the tyres ten times stiffer and the tilt and the gap both
# shrink tenfold; run longer or with a tighter tolerance and nothing changes.

# %%
# NBVAL_CHECK_OUTPUT
hill = dynamics.constant_pull(t, 30 * kN, 7, drawbar_angle=15 * deg, slope=10 * deg)
op10 = statics.operating_point(t, 30 * kN, 7, drawbar_angle=15 * deg, slope=10 * deg)
print(f"pitch {hill.final('theta') / deg:.2f} deg on its tyres")
print(f"rear slip {hill.final('s_r'):.4f} simulated, {op10.s_r:.4f} static")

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
# ### Why it ends up rocking, barely moving, with its wheels spinning
#
# After the first two seconds the tractor neither overturns nor recovers: it creeps along at
# under 2 cm/s with the rear wheels slipping about 97 %, and the chassis rocks between roughly
# 2 and 8 deg nose-up, once every 3.3 s. Three things are going on.
#
# 1. **The pull asked for cannot be delivered.** With the front axle in the air the whole
#    weight, plus the downward part of the pull, rests on the rear tyres, and on this soil they
#    can push with at most about 105 kN (the traction limit of 14.22). The implement asks for
#    120 kN, so it wins: the tractor stops and the wheels spin. A spinning tyre still pushes
#    with nearly its largest gross traction, which is what the implement feels.
# 2. **The creep speed is a modelling device.** A stopped implement does not drag the tractor
#    backward: the model fades its draft to zero below the `slip_speed` of 2 cm/s. The tractor
#    therefore settles at the speed where the faded draft equals what the spinning tyres give,
#    a little below 2 cm/s, and the slip (wheel speed versus travel speed, 14.13) is close to
#    1. Halve the fade speed and the creep halves while the pitching stays the same (next
#    cell). In the field this is simply a stalled, wheel-spinning tractor.
# 3. **The rocking is the chassis balancing on its rear tyres.** The ~104 kN the tyres give is
#    above the stability-limited pull of about 102 kN (14.21), so the front cannot stay down.
#    But as the nose rises, the raised hitch (behind the rear axle) swings down, which shortens
#    the drawbar's lever arm about the rear tyre contact, so a few degrees up there is an
#    attitude at which the pull's overturning moment and the weight's restoring moment
#    balance with no load on the front tyres. The chassis swings about that attitude (near
#    4.5 deg) like a pendulum pivoting at the rear axle, once every 3.3 s.
#
#    Almost nothing in the model damps that swing. The tyre dampers act vertically at the
#    axles, and a rotation about the rear axle hardly moves the rear one; the spinning tyres
#    sit on the flat top of their traction curve, so their pull does not change with the
#    motion either. Only the front tyres take energy out, when they touch the ground at the
#    bottom of a swing (the spikes of R_f): with the rear tyres squashed 4 cm more than at
#    rest and the front ones unloaded from their 9 cm deflection, they reach the ground at
#    about 2.7 deg nose-up. So the swings shrink until they just graze the ground, and then
#    they go on for as long as the run lasts: a minute later the tractor still rocks between
#    2.7 and 6 deg. Stiffer tyre dampers do not change that. A real tractor has more pitch
#    damping (tyre and soil compliance along the ground, the driver), so it would settle.
#
# A driver would declutch; the model does not let spinning tyres dig themselves in, so in
# reality the tractor would also sink at the rear.

# %%
lim = statics.max_drawbar_pull(t.with_hitch("raised"), 1, drawbar_angle=15 * deg)
ax = lift.plot(("theta", "travel_speed", "s_r", "R_f", "P"))[-1].axes
c = math.cos(15 * deg) * kN  # the limits are pulls P cos(alpha); the axis shows P
ax.axhline(lim.stability / c, ls="--", color="C3", label="stability limit (14.21)")
ax.axhline(lim.traction / c, ls=":", color="C2", label="traction limit (14.22)")
_ = ax.legend(fontsize="small", loc="lower right")

# %%
raised = dict(hitch="raised", drawbar_angle=15 * deg)
for eps in (0.02, 0.005):  # m/s: the speed below which the draft fades
    run = dynamics.front_lift(t, 120 * kN, 1, slip_speed=eps, **raised)
    v, s, late = run.final("travel_speed"), run.final("s_r"), run["theta"][run.t > 5] / deg
    print(
        f"fade {eps} m/s: creep {v:.4f} m/s, slip {s:.3f}, pitch {late.min():.1f}-{late.max():.1f} deg"
    )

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
# oscillation frequencies are the natural frequencies of 14.7. The bump starts 1 m ahead of the
# front wheels, so the front axle crosses it first (at 0.2 s) and the rear axle one wheelbase
# later (at 0.7 s): two kicks, one at each end.

# %%
ahead = dynamics.Bump(start=t.wheelbase + 1.0, length=0.5, height=0.05)  # 1 m ahead of the front
bump = dynamics.terrain(t, 5.0, ahead, duration=5.0)
_ = bump.plot(("z_w", "theta", "R_f", "R_r"))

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
# 2. The simulation's tyres are springs, so the chassis sits a little pitched on them (the
#    lever arms of weight and pull move), and the axle centres sit lower or higher than the
#    rolling radii; the static model fixes $\theta = 0$ on rigid wheels. (Settling time is
#    not one: the gap does not change when the run is made longer.)
# 3. Between them: at 1.30 rad/s the chassis falls back (and, as at 1.2 rad/s, bottoms its
#    front tyres: status "deflection"), at 1.33 rad/s it overturns. Eq. 14.29 gives the
#    threshold 1.313 rad/s directly (energy balance of the chassis swinging about the held
#    axle).
#
# </details>
