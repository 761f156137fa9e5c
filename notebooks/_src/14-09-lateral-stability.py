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

# %%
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
# front contact. Its direction (eq. 14.54) and the foot $D$ of the perpendicular from the CG
# (eq. 14.55) give the weight's horizontal arm $A$ about it (eq. 14.56), drawn here in plan view:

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
# 1. The rear, slightly: 6.62 against 6.60 m/s (from 6.49). With $y_1 = (T_r - T_f)/2$ and
#    $y_{cg} = T_r/2$, $A B = [T_r(L - x_{cg}) + T_f x_{cg}]/2$: a metre of rear tread is worth
#    $(L - x_{cg})/2$ = 0.74 m of $AB$, a metre of front tread $x_{cg}/2$ = 0.60 m.
# 2. The tyres slide (the tractor skids outward) before the tipping moment is reached - a limit
#    the lateral-force capacity $\mu R$ sets, not eq. 14.53.
# 3. $u_s \propto \sqrt{R}$: by $1/\sqrt 2$, about 0.71.
#
# </details>
