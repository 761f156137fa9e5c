# %% [markdown]
# # 14.3 Equations of motion
#
# **What this section answers.** What equations govern the tractor's motion in the side view,
# and how do the steady-state, stability and ride analyses of the later sections follow from
# them? Section 14.3 writes Newton's laws for the two bodies - the rear wheels (eqs 14.1-14.4)
# and the chassis (eqs 14.5-14.7) - joins them at the axle (14.8-14.9), combines them for the
# whole tractor (14.10-14.12) and adds slip (eq. 14.13) and the drive line (eq. 14.14). The book stops there:
# the equations are too coupled to solve by hand. Here `tractorlib.dynamics` integrates them, and
# we watch three scenarios: a steady pull settling, a front lift, and a rearward overturn.

# %% tags=["prose"]
import math

import matplotlib.pyplot as plt
from IPython.display import HTML

import tractorlib as tl
from tractorlib import drawing, dynamics, statics
from tractorlib.units import deg, kN

t = tl.load_tractor()
plt.rcParams.update({"savefig.dpi": 60, "animation.frame_format": "jpeg"})  # small animation frames

# %% tags=["prose"]
# NBVAL_CHECK_OUTPUT
import inspect

from tractorlib import ride

zeta_sim = inspect.signature(dynamics.constant_pull).parameters["damping_ratio"].default
R_fs, R_rs = ride.ride_model(t).static_loads
k = ride.tire_spring_rates(t)  # the 14.7 notebook's dampers: C_f = 4, C_r = 8 kN s/m
zeta_f = 4e3 / (2 * math.sqrt(k.K_f * R_fs / t.gravity))
zeta_r = 8e3 / (2 * math.sqrt(k.K_r * R_rs / t.gravity))
print(
    f"simulation: {zeta_sim:.0%} of critical; ride notebook: {zeta_f:.1%} front, {zeta_r:.1%} rear"
)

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
# Normal to the ground ($Z$ positive downward) the wheels carry their weight, are pressed down
# by the chassis through the bearing force $V_r$ and held up by the soil reaction $R_r$:
#
# $$ m_w\ddot z_w = W_w\cos\beta + V_r - R_r \tag{14.2} $$
#
# About the axle centre (positive in the forward-rolling sense) the drive torque $T_r$ is
# resisted by the net ground force $F_r - TF_r$ acting at the radius $r_r$ and by $R_r$, whose
# line of action lies $e_r$ ahead of the wheel centre:
#
# $$ I_{yyw}(\ddot\phi_w - \ddot\theta) = T_r - (F_r - TF_r)\,r_r - R_r e_r \tag{14.3} $$
#
# Placing the reaction $e_r = (TF_r/R_r)\,r_r$ ahead of the axle (the Chapter 13 traction model)
# makes $R_r e_r = TF_r r_r$, and the motion-resistance terms cancel:
#
# $$ I_{yyw}(\ddot\phi_w - \ddot\theta) = T_r - F_r r_r \tag{14.4} $$
#
# The wheel's absolute rotation is $\phi_w - \theta$ because $\phi_w$ is measured relative to
# the chassis. Symbols: $m_w$, $W_w$ mass and weight of all rear wheels, $I_{yyw}$ their pitch
# inertia about the axle, $H_r$ and $V_r$ the bearing forces between wheels and chassis (along
# and normal to the ground), $\beta$ the slope.
#
# ## The chassis
#
# The chassis feels the bearing forces $H_r$, $V_r$ (equal and opposite to those on the wheels),
# the reaction of the drive torque (nose-up), the front-axle forces, the drawbar force $P$ at
# the angle $\alpha$ toward the ground, and gravity:
#
# $$ m_c\ddot x_c = H_r - W_c\sin\beta - TF_f - P\cos\alpha \tag{14.5} $$
#
# $$ m_c\ddot z_c = W_c\cos\beta + P\sin\alpha - V_r - R_f \tag{14.6} $$
#
# Moments about the chassis CG, counter-clockwise (nose-up) positive. Each force's arm follows
# from the CG geometry: the rear axle lies $h_{1c}$ from the chassis CG along a line inclined
# $\theta_{1c}+\theta$, the front axle $h_{2c}$ along $\theta_{2c}-\theta$, and the hitch
# $h_3$ from the rear axle at the current hitch angle $\phi_3 = \phi_0 - \theta$:
#
# $$ \begin{aligned}
# I_{yyc}\ddot\theta ={}& T_r + H_r h_{1c}\sin(\theta_{1c}+\theta) - V_r h_{1c}\cos(\theta_{1c}+\theta)\cr
# &+ P\sin\alpha\,[h_3\sin\phi_3 + h_{1c}\cos(\theta_{1c}+\theta)]
#  {}- P\cos\alpha\,[h_3\cos\phi_3 + h_{1c}\sin(\theta_{1c}+\theta)]\cr
# &- TF_f\,[h_{2c}\sin(\theta_{2c}-\theta) + r_f] + R_f\,[h_{2c}\cos(\theta_{2c}-\theta) + e_f]
# \end{aligned} \tag{14.7} $$
#
# With $e_f = (TF_f/R_f)\,r_f$ the terms $-TF_f r_f + R_f e_f$ cancel, as at the rear wheel.
#
# ## The whole tractor
#
# Adding the two bodies removes the bearing forces:
#
# $$ m_t\ddot x_t = F_r - TF_f - TF_r - W_t\sin\beta - P\cos\alpha \tag{14.10} $$
#
# $$ m_t\ddot z_t = W_t\cos\beta + P\sin\alpha - R_r - R_f \tag{14.11} $$
#
# and, about the tractor CG (subscript $t$: the CG geometry of the whole tractor),
#
# $$ \begin{aligned}
# I_{yyt}\ddot\theta ={}& I_{yyw}\ddot\phi_w + (F_r-TF_r)\,[h_{1t}\sin(\theta_{1t}+\theta) + r_r]
#  {}- TF_f\,[h_{2t}\sin(\theta_{2t}-\theta) + r_f]\cr
# &+ R_f\,[h_{2t}\cos(\theta_{2t}-\theta) + e_f] - R_r\,[h_{1t}\cos(\theta_{1t}+\theta) - e_r]\cr
# &+ P\sin\alpha\,[h_3\sin\phi_3 + h_{1t}\cos(\theta_{1t}+\theta)]
#  {}- P\cos\alpha\,[h_3\cos\phi_3 + h_{1t}\sin(\theta_{1t}+\theta)]
# \end{aligned} \tag{14.12} $$
#
# This is the central moment equation of the chapter: §§14.4-14.7 are all special cases of it.
# The term $I_{yyw}\ddot\phi_w$ is there because $I_{yyt}$ counts the wheels as if they
# turned with the chassis, while they spin relative to it; a moment sum on the free body of
# the whole tractor alone would miss it. Slip and the drive line close the system:
#
# $$ s = 1 - \frac{\dot x_w}{r_r\dot\phi_w} \tag{14.13} $$
#
# $$ I_{yyw}(\ddot\phi_w - \ddot\theta) = \eta\,G\,T_e - F_r r_r \tag{14.14} $$
#
# Here $\eta$ is the drive-line efficiency, $G$ the overall ratio engine speed / wheel speed and
# $T_e$ the engine torque ($T_r = \eta G T_e$). The library adds what the chapter leaves to
# other sections: tyre springs for $R_f$, $R_r$ (§14.7), Brixius traction for $F$ and $TF$
# (§14.4), the engine curve for $T_e$ (§14.5).
#
# **Tyre damping.** The simulations here give each axle's tyre damper
# {{ fmt(zeta_sim, ".0%") }} of critical (`damping_ratio` of the planar model; the chapter
# gives no value), so that a start-up or a bump settles within a few seconds of simulated time.
# The ride notebook (§14.7) uses the dampers of the ride app instead, which come to about
# {{ fmt(zeta_f, ".1%") }} (front) and {{ fmt(zeta_r, ".1%") }} (rear) of critical, closer to
# a radial tyre: it studies resonance, where
# the amount of damping is the point. The two are different choices for different questions.

# %% [markdown]
# ## Scenario 1: a steady pull settles to the static solution
#
# Start rolling, ramp a 30 kN pull on in seventh gear, wait. The accelerations die away and the
# state settles where the static analysis of §§14.4-14.5 (all accelerations zero) puts it:

# %% tags=["prose"]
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
# and the front ones a little less, so the chassis sits tilted nose-up by
# {{ fmt(sim.final("theta") / deg, ".2f") }} deg ({{ fmt(hill.final("theta") / deg, ".2f") }} deg
# on a 10 deg slope). That tilt shifts the lever arms of the weight and of the drawbar and moves
# a little load from the front axle to the rear: {{ fmt(op.R_f - sim.final("R_f"), ".1f") }} N on
# level ground, {{ fmt(op10.R_f - hill.final("R_f"), ".0f") }} N on the slope, tiny against the
# axle loads of tens of kN. The better-loaded rear tyres then need a little less slip: on level
# ground the slip differs by only {{ fmt(op.s_r - sim.final("s_r"), ".0e") }}; on the slope the
# rear slip comes out {{ fmt(op10.s_r - hill.final("s_r"), ".1e") }} lower and the speed
# {{ fmt(hill.final("travel_speed") / op10.travel_speed - 1, ".2%") }} higher than the rigid
# statics say. Make the tyres stiffer and the tilt and the gap shrink with them; run longer or
# with a tighter tolerance and nothing changes.

# %% tags=["prose"]
# NBVAL_CHECK_OUTPUT
hill = dynamics.constant_pull(t, 30 * kN, 7, drawbar_angle=15 * deg, slope=10 * deg)
op10 = statics.operating_point(t, 30 * kN, 7, drawbar_angle=15 * deg, slope=10 * deg)
print(f"pitch {hill.final('theta') / deg:.2f} deg on its tyres")
print(f"rear slip {hill.final('s_r'):.4f} simulated, {op10.s_r:.4f} static")

# %% [markdown]
# ## Scenario 2: pulling too hard lifts the front
#
# With the raised hitch and the full Brixius model (motion resistance from the tyres' loads and
# slip, eq. 14.20) the stability-limited pull is $P_s\cos\alpha$ =
# {{ fmt(lim.stability / kN, ".1f") }} kN (eq. 14.21); the homework's
# {{ fmt(hw_limit / kN, ".1f") }} kN (Prob. 14.5a) is the same limit with the fixed ratio
# $TF_r/R_r$ = 0.0325. Ask for $P$ = 120 kN in first gear, that is a pull
# $P\cos\alpha$ = {{ fmt(120 * math.cos(15 * deg), ".1f") }} kN: the front wheels leave the
# ground and the tractor pitches up - until the rear tyres run out of traction and spin (slip
# near 1), which here saves it. The run lasts a minute of simulated time.

# %% tags=["prose"]
lim = statics.max_drawbar_pull(t.with_hitch("raised"), 1, drawbar_angle=15 * deg)
hw_limit = statics.stability_limited_pull(
    t.with_hitch("raised"), drawbar_angle=15 * deg, rear_resistance_ratio=0.0325
).pull
lift = dynamics.front_lift(t, 120 * kN, 1, hitch="raised", drawbar_angle=15 * deg, duration=60.0)
print(
    f"largest pitch {lift['theta'].max() / deg:.1f} deg, final rear slip {lift.final('s_r'):.2f}, status {lift.status}"
)

# %% tags=["animation", "nbval-ignore-output"]
HTML(drawing.animate_overturn(t, lift.t, lift["theta"], frames=20).to_jshtml())

# %% [markdown]
# ### Why it ends up rocking, barely moving, with its wheels spinning
#
# After the first two seconds the tractor neither overturns nor recovers: it creeps along at
# {{ fmt(lift.final("travel_speed") * 100, ".1f") }} cm/s with the rear wheels slipping
# {{ fmt(lift.final("s_r"), ".0%") }}, and the chassis rocks nose-up, first between
# {{ fmt(swing.first_low, ".1f") }} and {{ fmt(swing.first_high, ".1f") }} deg with a period of
# {{ fmt(swing.first_period, ".1f") }} s; as the swing shrinks the period lengthens to
# {{ fmt(swing.last_period, ".1f") }} s and by the end of the minute it rocks between
# {{ fmt(swing.last_low, ".1f") }} and {{ fmt(swing.last_high, ".1f") }} deg (the cell below
# measures the swings). Three things are going on.
#
# 1. **The pull asked for cannot be delivered.** With the front axle in the air the whole
#    weight, plus the downward part of the pull, rests on the rear tyres, and on this soil they
#    can deliver a pull $P\cos\alpha$ of at most {{ fmt(lim.traction / kN, ".1f") }} kN (the
#    traction limit of eq. 14.22). The implement asks for
#    {{ fmt(120 * math.cos(15 * deg), ".1f") }} kN, so it wins: the tractor stops and the wheels
#    spin. A spinning tyre still pushes
#    with nearly its largest gross traction, which is what the implement feels.
# 2. **The creep speed is a modelling device.** A stopped implement does not drag the tractor
#    backward: the model fades its draft to zero below the `slip_speed` (default `0.02` m/s).
#    The tractor therefore settles at the speed where the faded draft equals what the spinning
#    tyres give, a little below that speed, and the slip (wheel speed versus travel speed, eq. 14.13) is close to
#    1. Halve the fade speed and the creep halves while the pitching stays the same (next
#    cell). In the field this is simply a stalled, wheel-spinning tractor.
# 3. **The rocking is the chassis balancing on its rear tyres.** The pull the tyres give
#    (traction limit {{ fmt(lim.traction / kN, ".1f") }} kN) is above the stability-limited pull
#    of {{ fmt(lim.stability / kN, ".1f") }} kN (eq. 14.21), so the front cannot stay down.
#    But as the nose rises, the raised hitch (behind the rear axle) swings down, which shortens
#    the drawbar's lever arm about the rear tyre contact, so a few degrees up there is an
#    attitude at which the pull's overturning moment and the weight's restoring moment
#    balance with no load on the front tyres. The chassis swings about that attitude (near
#    {{ fmt(swing.middle, ".1f") }} deg) like a pendulum pivoting at the rear axle. The early, larger
#    swings hit the front tyres hard at the bottom and bounce back sooner; as the swings shrink
#    to a graze that stiff contact matters less, and the period lengthens.
#
#    Almost nothing in the model damps that swing. The tyre dampers act vertically at the
#    axles, and a rotation about the rear axle hardly moves the rear one; the spinning tyres
#    sit on the flat top of their traction curve, so their pull does not change with the
#    motion either. Only the front tyres take energy out, when they touch the ground at the
#    bottom of a swing (the spikes of R_f): with the rear tyres squashed more than at rest and
#    the front ones unloaded, they reach the ground at about
#    {{ fmt(swing.last_low, ".1f") }} deg nose-up. So the swings shrink until they just graze
#    the ground, and then they go on for as long as the run lasts. Stiffer tyre dampers do not
#    change that. A real tractor has more pitch
#    damping (tyre and soil compliance along the ground, the driver), so it would settle.
#
# A driver would declutch; the model does not let spinning tyres dig themselves in, so in
# reality the tractor would also sink at the rear.

# %% tags=["prose"]
# NBVAL_CHECK_OUTPUT
from types import SimpleNamespace

from scipy.signal import find_peaks

th, tt = lift["theta"] / deg, lift.t  # the swings: highest and lowest pitch of each rock
hi, lo = find_peaks(th)[0], find_peaks(-th)[0]
swing = SimpleNamespace(
    first_high=th[hi[0]], first_low=th[lo[0]], last_high=th[hi[-1]], last_low=th[lo[-1]],
    first_period=tt[hi[1]] - tt[hi[0]], last_period=tt[hi[-1]] - tt[hi[-2]],
    middle=(th[hi[-1]] + th[lo[-1]]) / 2,
)  # fmt: skip
print(f"{len(hi)} swings; period {swing.first_period:.1f} s -> {swing.last_period:.1f} s")
print(
    f"first {swing.first_low:.1f}-{swing.first_high:.1f} deg, last {swing.last_low:.1f}-{swing.last_high:.1f} deg"
)

# %%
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
# The wheels are held, so all the drive torque lifts the chassis about the axle. The driver
# disengages the clutch at 20°. If the chassis is then turning at the book's 1.6 rad/s, it
# goes over (status "overturn"); at 1.2 rad/s it falls back (§14.6 explains the threshold,
# {{ fmt(rate_crit, ".3f") }} rad/s by eq. 14.29):

# %% tags=["prose"]
from tractorlib import stability

rate_crit = stability.critical_pitch_rate(t, 20 * deg, 15 * deg)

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
# ## Scenario 4: a bump (the ride problem of §14.7)
#
# At constant speed ({{ fmt(speed, ".0f") }} m/s) over a {{ fmt(ahead.height * 1e3, ".0f") }} mm
# bump the tractor bounces and pitches on its tyres; the oscillation frequencies are the
# natural frequencies of §14.7. The bump starts 1 m ahead of the front wheels, so the front
# axle crosses it first (at {{ fmt(1.0 / speed, ".1f") }} s) and the rear axle one wheelbase
# later (at {{ fmt((1.0 + t.wheelbase) / speed, ".2f") }} s): two kicks, one at each end.

# %% tags=["prose"]
speed = 5.0  # m/s
ahead = dynamics.Bump(start=t.wheelbase + 1.0, length=0.5, height=0.05)  # 1 m ahead of the front

# %%
bump = dynamics.terrain(t, speed, ahead, duration=5.0)
_ = bump.plot(("z_w", "theta", "R_f", "R_r"))

# %% [markdown]
# ## Exercises
#
# 1. Which of eqs 14.1-14.14 do *not* hold during scenario 3, and which constraint replaces them?
# 2. In scenario 1, the simulated front reaction settles slightly differently from the static
#    value. Name two modelling differences that could explain a small gap.
# 3. Re-run scenario 3 with pitch rates of 1.30 and 1.33 rad/s. Where does the outcome switch,
#    and which equation of §14.6 predicts it without a simulation?
#
# <details><summary>Solutions</summary>
#
# 1. All of 14.1-14.14 still hold as equations of motion; eqs 14.1-14.4 hold with the post's
#    reaction among the forces on the wheels. What no longer applies is the traction law
#    $F = \mu_g(s)\,R$: the wheels do not turn, so the slip of eq. 14.13 is 0/0 and the ground
#    (with the chain) supplies whatever force holds them. The constraint
#    $\ddot x_w = \ddot z_w = \dot\phi_w = 0$ replaces it, and the chassis obeys eq. 14.26
#    (rotation about the fixed axle).
# 2. The simulation's tyres are springs, so the chassis sits a little pitched on them (the
#    lever arms of weight and pull move), and the axle centres sit lower or higher than the
#    rolling radii; the static model fixes $\theta = 0$ on rigid wheels. (Settling time is
#    not one: the gap does not change when the run is made longer.)
# 3. Between them: at 1.30 rad/s the chassis falls back (and, as at 1.2 rad/s, bottoms its
#    front tyres: status "deflection"), at 1.33 rad/s it overturns. Eq. 14.29 gives the
#    threshold {{ fmt(rate_crit, ".3f") }} rad/s directly (energy balance of the chassis swinging about the held
#    axle).
#
# </details>

# %% [markdown]
# > **Common mistakes in this section**
# >
# > - Writing the wheel's rotation as $\phi_w$ in its moment equation: $\phi_w$ is measured
# >   relative to the chassis, so the wheel's absolute angular acceleration is
# >   $\ddot\phi_w - \ddot\theta$ (eqs 14.3, 14.4, 14.14).
# > - Dropping $I_{yyw}\ddot\phi_w$ from eq. 14.12: $I_{yyt}$ counts the wheels as turning with
# >   the chassis, which they do not.
# > - Mixing up masses and weights: $m\ddot x$ on the left, $W = m g$ in the forces.
# > - Taking $Z$ upward: here $Z$ points into the ground, so $R$ acts along $-Z$ and the weight
# >   along $+Z$ ($W\cos\beta$).
# > - Reading $P$ as the pull: the drawbar pull is $P\cos\alpha$, the downward part
# >   $P\sin\alpha$ loads the axles.
# > - Using the static loaded radius in the dynamics: the rolling radius (circumference / $2\pi$)
# >   belongs in eqs 14.3-14.14; the static loaded radius only in the weighing of §14.10.
