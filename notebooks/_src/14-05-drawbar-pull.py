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
import matplotlib.pyplot as plt
import numpy as np

import tractorlib as tl
from tractorlib import statics, traction, widgets
from tractorlib.units import deg, kN, kW, mm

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
fig, ax = plt.subplots(figsize=(5, 3))
ax.plot(slopes / deg, ps.pull / kN)
ax.set(
    xlabel=r"slope $\beta$ (deg, uphill)",
    ylabel=r"$P_s\cos\alpha$ (kN)",
    title="Stability-limited pull",
)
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
slip = np.linspace(0, 0.6, 61)
fig, ax = plt.subplots(figsize=(5, 3))
for bn in (20, 50, 84):
    ax.plot(slip, traction.gross_traction_ratio(bn, slip), label=f"$B_n$ = {bn}")
ax.set(xlabel="slip s", ylabel=r"$\mu_g$")
ax.legend()
# %% [markdown]
# Problem 14.4(b): at the stability-limited pull of the standard hitch the rear tyres would need
# a traction ratio above 1, more than they can give. With the raised hitch (14.5b) the smaller
# pull can be developed, at a large slip:

# %%
# NBVAL_CHECK_OUTPUT
for name, pull in (("standard", 144.855 * kN), ("raised", 105.536 * kN)):
    c = statics.traction_check(t.with_hitch(name), pull, drawbar_angle=alpha)
    print(
        f"{name:8s}: mu needed {c.mu_required:.3f}, mu_max {c.mu_max:.3f} -> "(
            f"enough, slip {c.slip:.3f}" if c.sufficient else "NOT enough traction"
        )
    )

# %% [markdown]
# ## Limit 3: engine torque
#
# The axle torque comes from the engine through the gear ratio $G$ and the drive-line efficiency
# $\eta$, so the engine must supply
#
# $$ T_e = \frac{1}{\eta}\left(\frac{F_f r_f}{G_f} + \frac{F_r r_r}{G_r}\right) \tag{14.23} $$
#
# and then runs at the speed where its full-throttle curve gives that torque; the axles turn at
# $\dot\phi_e/G_i$ (14.24) and the tractor moves at $r_r\dot\phi_{wr}(1-s_r)$ (14.25). In a low
# gear the tyres saturate before the engine does; in a high gear the engine runs out first:

# %%
# NBVAL_CHECK_OUTPUT
for gear in (3, 7, 9, 12, 15):
    lim = statics.max_drawbar_pull(t, gear, drawbar_angle=alpha)
    print(f"gear {gear:2d}: max pull {lim.max_pull / kN:6.1f} kN, governed by {lim.governing}")

# %% [markdown]
# ## The operating point
#
# At a given pull and gear the library solves the forces (eq. 14.20 with the full Brixius motion
# resistance), then the drive line. A sweep of pulls in seventh gear shows the trade-off: more
# pull means more slip and a slower engine, and the drawbar power peaks in between.
# The kink near 40 kN is where the engine leaves its governed range (above 2150 rpm) and
# starts to lug down its torque curve.

# %%
pulls = np.linspace(2, 70, 60) * kN
op = statics.operating_point(t, pulls, 7, drawbar_angle=alpha)
print("all points solved:", bool(np.all(op.status == "ok")))

# %%
fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.2))
a1.plot(pulls / kN, op.travel_speed)
a1.set(xlabel="drawbar pull (kN)", ylabel="speed (m/s)")
a2.plot(pulls / kN, op.drawbar_power / kW, label="drawbar power (kW)")
a2.plot(pulls / kN, 100 * op.tractive_efficiency, label="tractive efficiency (%)")
a2.legend()
a2.set(xlabel="drawbar pull (kN)")
fig.tight_layout()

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
# 3. Stability: about 101.8 kN in gears 1-7 (with the full motion-resistance model), power from
#    gear 8 on. A higher hitch transfers more load onto the rear axle per newton of pull
#    ($y_f$ grows), so the rear tyres can develop more thrust before saturating - but the front
#    lifts sooner.
#
# </details>
