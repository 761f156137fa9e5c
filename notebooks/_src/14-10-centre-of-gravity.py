# %% [markdown]
# # 14.10 Finding the centre of gravity by weighing
#
# **What this section answers.** Every analysis in the chapter needs the tractor's CG: its
# distance $l$ ahead of the rear axle and its height $h$ above the rear-axle centre. Neither can
# be measured with a ruler. Section 14.10 finds both from scale readings: one weighing with the
# tractor level gives $l$ (eq. 14.57), a second with the front axle lifted gives $h$
# (eqs 14.58-14.60). Here we run both with the homework tractor's measurements (problem 14.1)
# and see how sensitive the height is to the scale reading.

# %%
import numpy as np

import tractorlib as tl
from tractorlib import measurement, plotting
from tractorlib.units import deg, kN, mm

# %% [markdown]
# ## Level weighing: how far forward is the CG?
#
# With the tractor level, the front-axle load and the weight balance about the rear contact
# point, so the CG lies the fraction $R_f/W_t$ of the wheelbase ahead of the rear axle:
#
# $$ l = \frac{R_f L}{W_t} \tag{14.57} $$

# %%
# NBVAL_CHECK_OUTPUT
R_f, R_r, L = 44.6858 * kN, 55.2177 * kN, 2675.0 * mm
l = measurement.cg_from_level_weighing(R_f, R_r, L)
print(f"W_t = {(R_f + R_r) / kN:.4f} kN,  l = {l / mm:.1f} mm,  L - l = {(L - l) / mm:.1f} mm")

# %% [markdown]
# ## Raised weighing: how high is the CG?
#
# A level weighing says nothing about height: a CG anywhere on the vertical line above $l$ gives
# the same axle loads. Tilting the tractor moves a high CG rearward (towards the rear axle) more
# than a low one, so the front-axle load drops by an amount that depends on $h$. The front wheel
# centres are lifted to a height $n$; the tilt $\lambda$ follows from the geometry (the static
# loaded radii, because the tractor is standing), and moments about the rear-axle centre give
#
# $$ h = \frac{l W_t - R'_f L}{W_t \tan\lambda} - \frac{R'_f\,\Delta r}{W_t},
#    \qquad \Delta r = r_r - r_f \tag{14.60} $$

# %%
r_f, r_r, n = 632.0 * mm, 846.0 * mm, 1600.0 * mm
lam = measurement.raised_tilt_angle(L, r_f, r_r, n)
print(f"tilt lambda = {lam / deg:.2f} deg")

# %%
# NBVAL_CHECK_OUTPUT
W = R_f + R_r
R_f_raised = W - 59.1881 * kN  # the scale read the rear axle: R'_r
h = measurement.cg_height_from_raised_weighing(l, W, R_f_raised, L, r_f, r_r, n)
print(f"R'_f = {R_f_raised / kN:.4f} kN,  h = {h / mm:.1f} mm above the rear-axle centre")

# %% [markdown]
# The library's homework tractor is built from exactly these measurements (the data file stores
# scale readings, not the CG), so every later notebook uses this $l$ and $h$:

# %%
t = tl.load_tractor()
print(
    f"l = {t.cg_ahead / mm:.1f} mm, h = {t.cg_height / mm:.1f} mm, "
    f"CG {t.cg_above_ground / mm:.0f} mm above the ground (rolling radius)"
)

# %% [markdown]
# ## How good is the height estimate?
#
# The height comes from a small difference ($l W_t - R'_f L$ is only a few percent of either
# term). A scale error $\Delta R'$ therefore moves $h$ by roughly
# $\Delta R'\,(L/\tan\lambda + \Delta r)/W_t$. Lifting the front higher makes $\tan\lambda$ bigger
# and the estimate less sensitive. We re-run eq. 14.60 with the rear reading 50 N too high:

# %%
heights = np.linspace(1.2, 2.0, 9)  # front wheel-centre height n, m
args = (l, W, R_f_raised, L, r_f, r_r)
_ = plotting.raised_weighing_error_curve(*args, heights, scale_error=50.0)

# %% [markdown]
# At the homework's $n = 1.6$ m a 50 N error (0.05 % of the weight) moves $h$ by about 3.6 mm:
# the raised weighing needs a good scale and a generous lift.

# %% [markdown]
# ## Exercises
#
# 1. Why must the static loaded radii, not the rolling radii, be used in eq. 14.60?
# 2. Show that with the front raised, a tractor whose CG were exactly at the rear-axle height
#    ($h = 0$) would give $R'_f / W_t = l\cos\lambda / L''$ (use eq. 14.58).
# 3. Repeat the raised weighing with $n = 1800$ mm: what rear-axle reading would the same tractor
#    give? (Hint: solve eq. 14.60 for $R'_f$ numerically, e.g. with `scipy.optimize.brentq`.)
#
# <details><summary>Solutions</summary>
#
# 1. The tractor is standing still on the scale, so the wheel centres sit at the static loaded
#    radius above the floor; the rolling radius belongs to a wheel that turns under load.
# 2. With $h = 0$, eq. 14.58 reads $R'_f L''/W_t = l\cos\lambda$; divide by $L''$.
# 3. `brentq(lambda R: measurement.cg_height_from_raised_weighing(l, W, R, L, r_f, r_r, 1.8) - h, 1e3, W - 1e3)`
#    gives $R'_f \approx 39.8$ kN, so the rear axle reads about $60.1$ kN.
#
# </details>
