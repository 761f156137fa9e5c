# %% [markdown]
# # 14.9 Lateral stability in a steady turn
#
# **What this section answers.** How fast can a tractor take a turn before it tips sideways?
# In a turn the CG needs a centripetal force from the tyres; seen from the tractor, an outward
# inertia force acts at the CG, high above the ground, and tries to roll the tractor about the
# line joining its outer wheel contacts. Section 14.9 balances that moment against the weight's
# (eq. 14.53), finds the arm of the weight about that tipping axis with vectors
# (eqs 14.54-14.56), and shows why a narrow-front (tricycle) tractor with a raised front loader is
# the dangerous case (problem 14.11).

# %% tags=["prose"]
import math

import numpy as np

import tractorlib as tl
from tractorlib import drawing, plotting, stability, widgets

t = tl.load_tractor()
loader = stability.FrontLoader(4000.0 + 5000.0, 2.0, 1.75)  # loader + bucket load, raised (14.11b)

# %% [markdown]
# ## The tipping axis
#
# A tricycle tractor stands on a triangle-like support: the two rear contacts and the narrow
# front pair. Turning right, it would tip about the axis from the left rear contact to the left
# front contact. Put the origin on the ground below the left rear wheel centre, $\mathbf i$
# forward, $\mathbf j$ to the right, $\mathbf k$ down. The left front contact is $L$ ahead and
# $y_1$ to the right of the origin (half the difference of the treads), so the axis has the
# unit vector
#
# $$ \mathbf l = \frac{L}{B}\,\mathbf i + \frac{y_1}{B}\,\mathbf j, \qquad B = \sqrt{L^2 + y_1^2} \tag{14.54} $$
#
# The CG is at $\mathbf r_{cg} = x_{cg}\mathbf i + y_{cg}\mathbf j - z_{cg}\mathbf k$ (with
# $x_{cg} = h_{1t}\cos\theta_{1t}$ and $z_{cg} = r_r + h_{1t}\sin\theta_{1t}$). The foot $D$ of
# the perpendicular from the CG to the axis lies the distance
#
# $$ E = \mathbf r_{cg}\cdot\mathbf l = \frac{x_{cg}L + y_{cg}y_1}{B} \tag{14.55} $$
#
# along it. The vector from $D$ to the CG is $\mathbf r_t = \mathbf r_{cg} - E\,\mathbf l$; its
# horizontal part is the arm of the weight about the axis:
#
# $$ A = \sqrt{\left(x_{cg}-\frac{EL}{B}\right)^2 + \left(y_{cg}-\frac{Ey_1}{B}\right)^2} \tag{14.56} $$
#
# (the same as $A = |x_{cg}y_1 - y_{cg}L|/B$). For the homework tractor $B$ =
# {{ fmt(axis.B, ".3f") }} m, $E$ = {{ fmt(axis.foot_distance(cg0.x, cg0.y), ".3f") }} m and
# $A$ = {{ fmt(A0, ".3f") }} m, drawn here in plan view:

# %% tags=["prose"]
axis = stability.tipping_axis(t.wheelbase, t.front_tread, t.rear_tread)
cg0 = stability.lateral_cg(t)
A0 = axis.arm(cg0.x, cg0.y)  # eq. 14.56

# %%
cg0, cg1 = stability.lateral_cg(t), stability.lateral_cg(t, loader)
drawing.plan_view_tipping(t, cg=(cg0.x, cg0.y), cg_with_loader=(cg1.x, cg1.y))

# %% [markdown]
# ## The speed at which it tips
#
# The inertia force $m_t u^2/R$ at height $z_{cg}$, taken perpendicular to the tractor's axis,
# has the component $\cos\gamma$ normal to the tipping axis. Tipping starts when its moment equals
# the weight's:
#
# $$ \frac{m_t u_s^2}{R}\,z_{cg}\cos\gamma = W_t A \;\Rightarrow\; u_s = \sqrt{\frac{g A R}{z_{cg}\cos\gamma}} \tag{14.53} $$
#
# Problem 14.11: a 7 m circle at 6.2 m/s, without and with the raised loader:

# %%
# NBVAL_CHECK_OUTPUT
for name, ld in (("no loader", None), ("raised loader", loader)):
    r = stability.lateral_overturn(t, 6.2, 7.0, loader=ld)
    print(
        f"{name:13s}: u_s = {float(r.overturn_speed):.2f} m/s -> "
        f"{'IN DANGER' if r.status == 'overturn' else 'safe'} at 6.2 m/s"
    )

# %% [markdown]
# The loader raises the CG (larger $z_{cg}$) and moves it forward, towards the narrow front where
# the tipping axis comes closest to the centre line (smaller $A$). Both lower $u_s$.
#
# Overturn speed against turn radius:

# %%
loaders = {"no loader": None, "raised loader": loader}
_ = plotting.overturn_speed_curves(t, np.linspace(3, 20, 60), loaders)

# %% [markdown]
# ## Try it: the lateral-overturn app

# %% tags=["widget", "nbval-ignore-output"]
widgets.lateral_overturn_app()

# %% tags=["static-twin", "nbval-ignore-output"]
widgets.static_lateral_overturn()

# %% [markdown]
# ## Exercises
#
# 1. Which raises $u_s$ more: widening the front tread by 0.1 m or the rear tread by 0.1 m?
#    (Try `stability.overturn_speed(t.replace(front_tread=0.6), 7.0)`.)
# 2. The analysis assumes the tyres can supply any lateral force. On a slippery surface, what
#    happens instead of overturning?
# 3. By what factor does $u_s$ change if the turn radius is halved?
#
# <details><summary>Solutions</summary>
#
# 1. The rear, slightly: {{ fmt(wide_rear, ".2f") }} against {{ fmt(wide_front, ".2f") }} m/s
#    (from {{ fmt(base, ".2f") }}). With $y_1 = (T_r - T_f)/2$ and
#    $y_{cg} = T_r/2$, $A B = [T_r(L - x_{cg}) + T_f x_{cg}]/2$: a metre of rear tread is worth
#    $(L - x_{cg})/2$ = {{ fmt((t.wheelbase - cg0.x) / 2, ".2f") }} m of $AB$, a metre of front
#    tread $x_{cg}/2$ = {{ fmt(cg0.x / 2, ".2f") }} m.
# 2. The tyres slide (the tractor skids outward) before the tipping moment is reached - a limit
#    the lateral-force capacity $\mu R$ sets, not eq. 14.53.
# 3. $u_s \propto \sqrt{R}$: by $1/\sqrt 2$, about {{ fmt(1 / math.sqrt(2), ".2f") }}.
#
# </details>

# %% tags=["prose"]
base = stability.overturn_speed(t, 7.0)  # exercise 1
wide_front = stability.overturn_speed(t.replace(front_tread=t.front_tread + 0.1), 7.0)
wide_rear = stability.overturn_speed(t.replace(rear_tread=t.rear_tread + 0.1), 7.0)

# %% [markdown]
# ### A new exercise: sliding or tipping?
#
# Eq. 14.53 assumes the tyres can supply any side force. If the side force they can supply is
# at most $\mu$ times the weight, at what speed does the homework tractor slide out of the 7 m
# circle, and for which $\mu$ does it tip before it slides? Is a tractor on dry concrete or
# on wet grass more likely to tip?

# %% [markdown] tags=["solution"]
# **Solution.** It slides when the centripetal force $m_t u^2/R$ exceeds $\mu W_t$, i.e. above
# $u_{slide} = \sqrt{\mu g R}$. It tips above $u_s = \sqrt{g A R/(z_{cg}\cos\gamma)}$
# (eq. 14.53). Both grow with $\sqrt R$, so the radius drops out of the comparison: the tractor
# tips first when $\mu > A/(z_{cg}\cos\gamma)$, a property of the tractor alone:

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
mu_tip = A0 / (cg0.z * math.cos(axis.gamma))  # tips first above this friction coefficient
print(f"A = {A0:.3f} m, z_cg = {cg0.z:.3f} m: tips first if mu > {mu_tip:.2f}")
for mu in (0.4, 0.8):  # wet grass, dry concrete (rough values)
    u_slide = math.sqrt(mu * t.gravity * 7.0)
    print(
        f"mu = {mu}: slides at {u_slide:.2f} m/s, tips at {stability.overturn_speed(t, 7.0):.2f} m/s"
    )

# %% [markdown] tags=["solution"]
# On a grippy surface the tractor tips before it slides; on a slippery one it skids outward
# first, which is why overturns in turns happen on firm, dry ground (and why a raised loader,
# which lowers $A/z_{cg}$, moves the threshold into the range of ordinary surfaces).

# %% [markdown]
# > **Common mistakes in this section**
# >
# > - Using the rear tread as if the tractor had one wheel per side at its duals' outer edge:
# >   Prob. 14.11 takes one wheel per side at the 2 m tread.
# > - Measuring the CG height from the axle ($h$) instead of from the ground
# >   ($z_{cg} = r_r + h$, with the rolling radius).
# > - Leaving the loader out of the CG, or adding its mass without moving the CG forward and up.
# > - Dropping $\cos\gamma$: the inertia force is perpendicular to the tractor, not to the
# >   tipping axis.
# > - Mixing up $R$ (the turn radius here) with a reaction.
