# %% [markdown]
# # 14.5 The largest drawbar pull: stability, traction and engine power
#
# **What this section answers.** How hard can the tractor pull? Three things cap the drawbar
# pull, and the smallest one governs: **stability** (the pull that lifts the front wheels,
# eq. 14.21), **traction** (the most thrust the rear tyres can develop on this soil, eq. 14.22)
# and **engine power** (the torque the engine can deliver in the chosen gear, eqs 14.23-14.25).
# Here we compute each limit for the homework tractor, see how the hitch height changes the
# first, and find the operating point (slip, speed, powers, efficiencies) at a given pull.

# %%
import numpy as np

import tractorlib as tl
from tractorlib import plotting, statics, widgets
from tractorlib.units import deg, kN, mm, rpm

t = tl.load_tractor()
alpha = 15 * deg

# %% [markdown]
# ## Limit 1: stability
#
# Setting $R_f = 0$ in eq. 14.18 gives the drawbar force at which the front wheels just lift:
#
# $$ P_s = \frac{W_t L_2}{y_r} \tag{14.21} $$
#
# The arm $y_r$ of the drawbar force about the rear contact grows as the hitch rises, so a higher
# hitch lifts the front at a smaller pull (problems 14.4a and 14.5a, with $TF_r/R_r$ = 0.0325):

# %%
# NBVAL_CHECK_OUTPUT
for name in ("standard", "raised"):
    s = statics.stability_limited_pull(
        t.with_hitch(name), drawbar_angle=alpha, rear_resistance_ratio=0.0325
    )
    print(
        f"{name:8s} hitch ({t.with_hitch(name).hitch.below / mm:.0f} mm below the axle): "
        f"P_s cos(alpha) = {s.pull / kN:.3f} kN"
    )

# %% [markdown]
# The slope matters as much: uphill, the weight's arm $L_2$ shrinks.

# %%
slopes = np.linspace(0, 20, 41) * deg
ps = statics.stability_limited_pull(
    t, slope=slopes, drawbar_angle=alpha, rear_resistance_ratio=0.0325
)
_ = ps.plot(x=("slope", slopes))
# %% [markdown]
# ## Limit 2: traction
#
# A radial tyre's gross traction ratio grows with slip and saturates (Brixius):
#
# $$ \mu_g = \frac{F}{R} = 0.88\,(1 - e^{-0.1 B_n})(1 - e^{-9.5 s}) + 0.0325 \tag{14.22} $$
#
# so no slip, however large, gives more than $\mu_{max} = 0.88(1 - e^{-0.1B_n}) + 0.0325$.
# The mobility number $B_n$ (soil strength times tyre size over load) sets the ceiling:

# %%
_ = plotting.traction_ratio_curves([20, 50, 84])
# %% [markdown]
# Problem 14.4(b): at the stability-limited pull of the standard hitch the rear tyres would need
# a traction ratio above 1, more than they can give. With the raised hitch (14.5b) the smaller
# pull can be developed, at a large slip:

# %%
# NBVAL_CHECK_OUTPUT
for name, pull in (("standard", 144.855 * kN), ("raised", 105.536 * kN)):
    c = statics.traction_check(t.with_hitch(name), pull, drawbar_angle=alpha)
    verdict = f"enough, slip {c.slip:.3f}" if c.sufficient else "NOT enough traction"
    print(f"{name:8s}: mu needed {c.mu_required:.3f}, mu_max {c.mu_max:.3f} -> {verdict}")

# %% [markdown]
# ## Limit 3: engine torque
#
# The axle torque comes from the engine through the gear ratio $G$ and the drive-line efficiency
# $\eta$, so the engine must supply
#
# $$ T_e = \frac{1}{\eta}\left(\frac{F_f r_f}{G_f} + \frac{F_r r_r}{G_r}\right) \tag{14.23} $$
#
# and then runs at the speed where its full-throttle curve gives that torque; the axles turn at
# $\dot\phi_e/G_i$ (14.24) and the tractor moves at $r_r\dot\phi_{wr}(1-s_r)$ (14.25).
#
# Read literally, the book's torque line goes on rising as the engine slows, all the way down to
# standstill. A real diesel does not follow it there: loaded below a certain speed it lugs down
# and stalls. The book gives no such speed, so the data file sets one for this engine, 1400 rpm
# (`tractorlib/data/README.md` explains the choice and which answers depend on it). At 1400 rpm
# the line gives 800 N m, the most torque the *running* engine can deliver; a pull that needs
# more has status `"stall"`. The power limit is therefore the engine at full throttle at
# 1400 rpm, and every limit in the table below is a real operating point. In a low gear the
# tyres saturate before the engine does; in a high gear the engine runs out first:

# %%
# NBVAL_CHECK_OUTPUT
eng = t.drivetrain.engine
print(f"lowest running speed {eng.lowest_speed / rpm:.0f} rpm: {eng.max_running_torque:.0f} N m")
for gear in range(1, 16):  # max pull, governing limit, engine and travel speed there
    lim = statics.max_drawbar_pull(t, gear, drawbar_angle=alpha)
    op = statics.operating_point(t, lim.max_pull * (1 - 1e-9), gear, drawbar_angle=alpha)
    row = f"{lim.max_pull / kN:5.1f} kN {lim.governing:9s} {op.engine_speed / rpm:4.0f} rpm"
    print(f"gear {gear:2d}: {row} {op.engine_torque:3.0f} N m {op.travel_speed * 3.6:5.2f} km/h")

# %% [markdown]
# ## The operating point
#
# At a given pull and gear the library solves the forces (eq. 14.20 with the full Brixius motion
# resistance), then the drive line. A sweep of pulls in seventh gear shows the trade-off: more
# pull means more slip and a slower engine, and the drawbar power peaks in between.
# The kink near 40 kN is where the engine leaves its governed range (above 2150 rpm) and
# starts to lug down its torque curve. At 67.3 kN it reaches 1400 rpm: pulls above that would
# stall it, so the sweep shows a shaded "stall" stretch before the traction limit (89.3 kN),
# beyond which no slip gives the thrust. Neither stretch has a steady state: both are gaps.

# %%
# NBVAL_CHECK_OUTPUT
pulls = np.linspace(2, 100, 50) * kN
op = statics.operating_point(t, pulls, 7, drawbar_angle=alpha)
print("limits met:", np.unique(op.status[op.status != "ok"]).tolist())

# %%
_ = op.plot(y=("s_r", "tractive_efficiency", "travel_speed", "drawbar_power"))

# %% [markdown]
# ## Try it: the operating-point app
#
# Choose a gear and a pull; the app reports slip, speed, powers and efficiencies, and which limit
# stops you if the request is impossible.

# %% tags=["widget", "nbval-ignore-output"]
widgets.operating_point_app()

# %% tags=["static-twin", "nbval-ignore-output"]
widgets.static_operating_point()

# %% [markdown]
# ## Exercises
#
# 1. Why is the tractive efficiency (drawbar power / axle power) low at very small pulls as well
#    as at very large ones?
# 2. Ballast added on the rear axle: which of the three limits does it raise, and why does it
#    hardly change the stability limit?
# 3. Repeat the gear table with the raised hitch (`t.with_hitch("raised")`). Which limit governs
#    now in the low gears, and why did raising the hitch change the traction limit at all?
#
# <details><summary>Solutions</summary>
#
# 1. At small pulls the motion resistance (rolling the tyres over the soil) is a large share of
#    the thrust; at large pulls slip wastes a growing share of the wheel speed.
# 2. The traction limit: more load on the rear tyres, more thrust at the same $\mu_g$. Mass on
#    the rear axle has (almost) no arm about point C (only $e_r$), so it adds almost nothing to
#    $W_t L_2$ in eq. 14.21.
# 3. Stability: about 101.8 kN in gears 1-4 (with the full motion-resistance model), power from
#    gear 5 on: in those gears the engine reaches 1400 rpm and gives out before the front
#    lifts. A higher hitch transfers more load onto the rear axle per newton of pull
#    ($y_f$ grows), so the rear tyres can develop more thrust before saturating - but the front
#    lifts sooner.
#
# </details>
