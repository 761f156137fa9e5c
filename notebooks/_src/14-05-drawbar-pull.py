# %% [markdown]
# # 14.5 The largest drawbar pull: stability, traction and engine power
#
# **What this section answers.** How hard can the tractor pull? Three things cap the drawbar
# pull, and the smallest one governs: **stability** (the pull that lifts the front wheels,
# eq. 14.21), **traction** (the most thrust the rear tyres can develop on this soil, eq. 14.22)
# and **engine power** (the torque the engine can deliver in the chosen gear, eqs 14.23-14.25).
# Here we compute each limit for the homework tractor, see how the hitch height changes the
# first, and find the operating point (slip, speed, powers, efficiencies) at a given pull.

# %% tags=["prose"]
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
# Its ceiling $\mu_{max} = 0.88(1 - e^{-0.1B_n}) + 0.0325$ is the limit of the formula as
# $s \to \infty$. A real wheel's slip cannot exceed 1 (a wheel spinning on a stopped tractor),
# and at $s = 1$ the formula is already within a fraction $e^{-9.5}$
# ({{ fmt(np.exp(-9.5), ".2%") }}) of the ceiling: the figure's dotted lines, $\mu_g$ at
# $s \to 1$, are $\mu_{max}$ for every practical purpose. A required $\mu_g$ above
# $\mu_{max}$ cannot be developed. The
# mobility number $B_n$ (eq. 14.20: soil strength times tyre size over load) sets the ceiling:

# %%
_ = plotting.traction_ratio_curves([20, 50, 84])
# %% [markdown]
# Problem 14.4(b): at the stability-limited pull of the standard hitch the rear tyres would need
# a traction ratio above 1, more than they can give. With the raised hitch (Prob. 14.5b) the
# smaller pull can be developed, at a large slip. (The book gives the cone index,
# 1750 kN/m², only in Prob. 14.5b; using it in Prob. 14.4b as well is our assumption.) The pulls
# are $P_s\cos\alpha$ of Probs 14.4a and 14.5a:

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
# and then runs at the speed where its full-throttle curve gives that torque. The axles turn at
#
# $$ \dot\phi_{wi} = \dot\phi_e / G_i \qquad (i = f, r) \tag{14.24} $$
#
# and the tractor moves at the axles' common travel speed
#
# $$ \dot x_w = r_f\dot\phi_{wf}(1-s_f) = r_r\dot\phi_{wr}(1-s_r) \tag{14.25} $$
#
#
# Read literally, the book's torque line goes on rising as the engine slows, all the way down to
# standstill. A real diesel does not follow it there: loaded below a certain speed it lugs down
# and stalls. The book gives no such speed, so the data file sets one for this engine,
# {{ fmt(eng.lowest_speed / rpm, ".0f") }} rpm (`tractorlib/data/README.md` explains the choice
# and which answers depend on it). There the line gives
# {{ fmt(eng.max_running_torque, ".0f") }} N m, the most torque the *running* engine can
# deliver; a pull that needs more has status `"stall"`. The power limit is therefore the engine
# at full throttle at its lowest running speed. In a low gear the tyres saturate before the
# engine does; in a high gear the engine runs out first.
#
# The limits in the table are steady states of the model, but not all of them are places to
# work. The traction limit is the **peak of net thrust**: gross traction grows with slip
# (eq. 14.22) while the motion resistance grows too (its $0.5\,s/\sqrt{B_n}$ term), so the
# net thrust $F - TF$ rises, flattens and falls again, and the largest pull sits at its top.
# In gear 1 that peak is at {{ fmt(op1.s_r, ".0%") }} slip, the tractor crawling at
# {{ fmt(op1.travel_speed * 3.6, ".2f") }} km/h while more than half the wheel speed is lost to
# slip: §14.5.2 calls such a limit impractical. A practical slip band for field work is
# 15-20 %, which caps the pull at {{ fmt(band[0] / kN, ".1f") }}-{{ fmt(band[1] / kN, ".1f") }} kN
# on this soil (the figure below the table):

# %% tags=["prose"]
# NBVAL_CHECK_OUTPUT
eng = t.drivetrain.engine
print(f"lowest running speed {eng.lowest_speed / rpm:.0f} rpm: {eng.max_running_torque:.0f} N m")
for gear in range(1, 16):  # max pull, governing limit, engine and travel speed there
    lim = statics.max_drawbar_pull(t, gear, drawbar_angle=alpha)
    op = statics.operating_point(t, lim.max_pull * (1 - 1e-9), gear, drawbar_angle=alpha)
    row = f"{lim.max_pull / kN:5.1f} kN {lim.governing:9s} {op.engine_speed / rpm:4.0f} rpm"
    print(f"gear {gear:2d}: {row} {op.engine_torque:3.0f} N m {op.travel_speed * 3.6:5.2f} km/h")
lim1 = statics.max_drawbar_pull(t, 1, drawbar_angle=alpha)
op1 = statics.operating_point(t, lim1.traction * (1 - 1e-9), 1, drawbar_angle=alpha)

# %% [markdown]
# Net thrust against rear slip (the pull the tyres balance at each slip, eq. 14.20), with the
# practical band shaded and the peak, the traction limit, marked. The top of the curve is very
# flat: the last few kN of pull cost tens of per cent of slip. (Past the peak the net thrust
# falls again; those states are not steady, since any extra slip lowers the thrust further.)

# %% tags=["prose"]
# NBVAL_CHECK_OUTPUT
top = lim1.traction * (1 - np.logspace(-3, -9, 25))  # close in on the flat top of the curve
grid = np.append(np.linspace(1 * kN, 0.999 * lim1.traction, 300), top)  # pulls P cos(alpha), N
sweep = statics.solve_forces(t, grid, drawbar_angle=alpha)
ok = sweep.status == "ok"
band = np.interp([0.15, 0.20], sweep.s_r[ok], grid[ok])  # pulls at 15 % and 20 % slip
print(f"pull at 15 % slip {band[0] / kN:.1f} kN, at 20 % {band[1] / kN:.1f} kN")

# %%
import matplotlib.pyplot as plt

_, ax = plt.subplots(figsize=(6, 3))
ax.plot(sweep.s_r[ok], grid[ok] / kN, label="pull the tyres balance")
ax.plot([op1.s_r], [lim1.traction / kN], "o", color="C3", label="peak: traction limit")
ax.axvspan(0.15, 0.20, color="C2", alpha=0.2, label="practical slip, 15-20 %")
ax.set(xlabel="rear slip $s_r$", ylabel="$P\\cos\\alpha$ (kN)", xlim=(0, 1))
_ = ax.legend(fontsize="small")

# %% [markdown]
# ## The operating point
#
# At a given pull and gear the library solves the forces (eq. 14.20 with the full Brixius motion
# resistance), then the drive line. A sweep of pulls in seventh gear shows the trade-off: more
# pull means more slip and a slower engine, and the drawbar power peaks in between.
# The kink near {{ fmt(kink / kN, ".0f") }} kN is where the engine leaves its governed range
# (above {{ fmt(eng.rated_speed / rpm, ".0f") }} rpm) and starts to lug down its torque curve.
# At {{ fmt(lim7.power / kN, ".1f") }} kN it reaches {{ fmt(eng.lowest_speed / rpm, ".0f") }} rpm:
# pulls above that would stall it, so the sweep shows a shaded "stall" stretch before the
# traction limit ({{ fmt(lim7.traction / kN, ".1f") }} kN), beyond which no slip gives the
# thrust. Neither stretch has a steady state: both are gaps.

# %% tags=["prose"]
# NBVAL_CHECK_OUTPUT
pulls = np.linspace(2, 100, 50) * kN
op = statics.operating_point(t, pulls, 7, drawbar_angle=alpha)
print("limits met:", np.unique(op.status[op.status != "ok"]).tolist())
lim7 = statics.max_drawbar_pull(t, 7, drawbar_angle=alpha)
kink = pulls[np.argmax(op.engine_speed < eng.rated_speed * (1 - 1e-6))]  # first lugging pull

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
# 3. Stability: {{ fmt(raised1.stability / kN, ".1f") }} kN in the low gears (with the full
#    motion-resistance model), power in the higher ones: in those gears the engine reaches {{ fmt(eng.lowest_speed / rpm, ".0f") }} rpm and gives out before the front
#    lifts. A higher hitch transfers more load onto the rear axle per newton of pull
#    ($y_f$ grows), so the rear tyres can develop more thrust before saturating - but the front
#    lifts sooner.
#
# </details>

# %% tags=["prose"]
raised1 = statics.max_drawbar_pull(t.with_hitch("raised"), 1, drawbar_angle=alpha)  # exercise 3

# %% [markdown]
# ### A new exercise: the hitch height at which the two limits are equal
#
# Raising the hitch lowers the stability limit (eq. 14.21) but moves more load onto the rear
# tyres, which raises the traction limit. Find the hitch height (below the rear-axle centre,
# with the standard hitch's distance behind it) at which the two limits are equal in gear 1.
# Above it the front lifts before the tyres saturate. (The library reports the stability
# limit as infinite when the tyres saturate first.)

# %% [markdown] tags=["solution"]
# **Solution.** Scan the height, compute both limits with `statics.max_drawbar_pull` and find
# where their difference changes sign (`scipy.optimize.brentq`). The tractor's `with_hitch`
# takes a hitch position; here the standard hitch is moved up and down:

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
import dataclasses

from scipy.optimize import brentq


def limits_at(below):  # hitch `below` m under the rear-axle centre
    tr = t.with_hitch(dataclasses.replace(t.hitch, below=below))
    lim = statics.max_drawbar_pull(tr, 1, drawbar_angle=alpha)
    return lim.stability, lim.traction


def gap(below):
    stab, trac = limits_at(below)
    return (stab if np.isfinite(stab) else 1e7) - trac


raised_below = t.with_hitch("raised").hitch.below
below = brentq(gap, raised_below, t.hitch.below, xtol=1e-5)  # between the two hitches
stab, trac = limits_at(below - 1e-4)  # just below the switch the front lifts first
print(f"equal at {below * 1e3:.0f} mm below the axle: {stab / kN:.1f} and {trac / kN:.1f} kN")

# %% [markdown]
# > **Common mistakes in this section**
# >
# > - Giving $P_s$ when the pull is asked: the drawbar pull at the limit is $P_s\cos\alpha$.
# > - Using the closed form of eq. 14.21 with $TF_r/R_r$ = 0.0325 and the full Brixius solution
# >   interchangeably: they differ by a few kN (the §14.3 notebook shows both).
# > - Taking the traction limit as a working point: it is the peak of net thrust, at a slip
# >   far beyond the practical 15-20 %.
# > - Drawbar power from $P$ instead of $P\cos\alpha$, or travel speed without the slip:
# >   $v = r_r\,\dot\phi_{wr}(1 - s_r)$ with the rolling radius.
# > - Engine speed from the axle speed without the gear ratio: $\dot\phi_e = G\,\dot\phi_w$
# >   (eq. 14.24).
