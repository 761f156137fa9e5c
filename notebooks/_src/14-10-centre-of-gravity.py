# %% [markdown]
# # 14.10 Finding the centre of gravity by weighing
#
# **What this section answers.** Every analysis in the chapter needs the tractor's CG: its
# distance $l$ ahead of the rear axle and its height $h$ above the rear-axle centre. Neither can
# be measured with a ruler. Section 14.10 finds both from scale readings: one weighing with the
# tractor level gives $l$ (eq. 14.57), a second with the front axle lifted gives $h$
# (eqs 14.58-14.60). Here we run both with the homework tractor's measurements (problem 14.1)
# and see how sensitive the height is to the scale reading.

# %% tags=["prose"]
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

# %% tags=["prose"]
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
# loaded radii $r_f$, $r_r$, because the tractor is standing; tyres treated as rigid). With the
# front raised the front-axle load is $R'_f$ and the horizontal distance between the axle
# centres shrinks to $L''$. Moments about the rear-axle centre give the CG's horizontal
# distance ahead of it, $l' = R'_f L''/W_t$, and rotating the point $(l, h)$ by
# $\lambda$ gives the same distance from the geometry, $l' = l\cos\lambda - h\sin\lambda$:
#
# $$ \frac{R'_f\,L''}{W_t} = l\cos\lambda - h\sin\lambda \tag{14.58} $$
#
# The line through the axle centres is not the body datum (the rear wheel is larger), which
# makes
#
# $$ L'' = (L + \Delta r\tan\lambda)\cos\lambda, \qquad \Delta r = r_r - r_f \tag{14.59} $$
#
# Substituting 14.59 into 14.58, dividing by $\cos\lambda$ and solving for $h$:
#
# $$ h = \frac{l W_t - R'_f L}{W_t \tan\lambda} - \frac{R'_f\,\Delta r}{W_t} \tag{14.60} $$
#
# The tilt itself comes from lengths one can measure: $\lambda = \lambda_1 + \lambda_2$ with
# $\tan\lambda_1 = (n - r_r)/L'$, $\tan\lambda_2 = \Delta r/L$ and
# $L' = \sqrt{L^2 + \Delta r^2 - (n - r_r)^2}$ ($L'$ and $L''$ are the same length).

# %% tags=["prose"]
r_f, r_r, n = 632.0 * mm, 846.0 * mm, 1600.0 * mm
lam = measurement.raised_tilt_angle(L, r_f, r_r, n)
print(f"tilt lambda = {lam / deg:.2f} deg")

# %% tags=["prose"]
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
# The height comes from a small difference: $l W_t - R'_f L$ is
# {{ fmt((l * W - R_f_raised * L) / (l * W), ".1%") }} of $l W_t$. A scale error $\Delta R'$ therefore moves $h$ by roughly
# $\Delta R'\,(L/\tan\lambda + \Delta r)/W_t$. Lifting the front higher makes $\tan\lambda$ bigger
# and the estimate less sensitive. We re-run eq. 14.60 with the rear reading 50 N too high:

# %% tags=["prose"]
heights = np.linspace(1.2, 2.0, 9)  # front wheel-centre height n, m
args = (l, W, R_f_raised, L, r_f, r_r)
dh = measurement.cg_height_from_raised_weighing(l, W, R_f_raised - 50.0, L, r_f, r_r, n) - h

# %%
_ = plotting.raised_weighing_error_curve(*args, heights, scale_error=50.0)

# %% [markdown]
# At the homework's $n = 1.6$ m a 50 N error ({{ fmt(50.0 / W, ".2%") }} of the weight) moves $h$
# by {{ fmt(abs(dh) / mm, ".1f") }} mm: the raised weighing needs a good scale and a generous lift.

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
#    gives $R'_f$ = {{ fmt(R18 / kN, ".1f") }} kN, so the rear axle reads
#    {{ fmt((W - R18) / kN, ".1f") }} kN.
#
# </details>

# %% tags=["prose"]
from scipy.optimize import brentq  # exercise 3


def h_at_1800(R):
    return measurement.cg_height_from_raised_weighing(l, W, R, L, r_f, r_r, 1.8) - h


R18 = brentq(h_at_1800, 1e3, W - 1e3)

# %% [markdown]
# ### A new exercise: how uncertain is $h$?
#
# Suppose the scale reads to $\pm$ 50 N and the lift height $n$ is measured to $\pm$ 2 mm
# (independent errors). Estimate the standard uncertainty of $h$ from both, by first-order
# error propagation, $\sigma_h^2 = (\partial h/\partial R'_f)^2\sigma_R^2 + (\partial h/\partial n)^2\sigma_n^2$,
# with the derivatives taken numerically. Which error dominates, and what would you improve?

# %% [markdown] tags=["solution"]
# **Solution.** Central differences of eq. 14.60 (with the tilt of the lift height) give both
# sensitivities; the reading $R'_f$ enters through the rear scale ($R'_f = W_t - R'_r$):


# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
def height(R, n_):
    return measurement.cg_height_from_raised_weighing(l, W, R, L, r_f, r_r, n_)


sigma_R, sigma_n = 50.0, 2.0 * mm  # N, m
dh_dR = (height(R_f_raised + 1.0, n) - height(R_f_raised - 1.0, n)) / 2.0
dh_dn = (height(R_f_raised, n + 1e-4) - height(R_f_raised, n - 1e-4)) / 2e-4
parts = np.array([dh_dR * sigma_R, dh_dn * sigma_n])
print(f"dh/dR'_f = {dh_dR * 1e3:.4f} mm/N, dh/dn = {dh_dn:.3f} mm/mm")
print(f"from the scale {abs(parts[0]) / mm:.1f} mm, from n {abs(parts[1]) / mm:.2f} mm, "
      f"together {np.hypot(*parts) / mm:.1f} mm")  # fmt: skip

# %% [markdown] tags=["solution"]
# The scale dominates by far: $h$ comes from the small difference $l W_t - R'_f L$, so every
# newton of reading error is multiplied by $L/(W_t\tan\lambda)$, while a millimetre of lift
# height changes the tilt only a little. Improve the scale (or average several weighings) and
# lift higher; the tape measure is good enough.

# %% [markdown]
# > **Common mistakes in this section**
# >
# > - Using the rolling radii: the tractor stands on the scale, so Prob. 14.1 uses the static loaded
# >   radii (and every other problem the rolling ones).
# > - Giving the CG distance from the front axle: $l$ is measured ahead of the *rear* axle.
# > - Mixing up the axle that stands on the scale: in Prob. 14.1 the scale reads the rear axle,
# >   so $R'_f = W_t - R'_r$.
# > - Reading $h$ as the height above the ground: it is the height above the rear-axle centre;
# >   above the ground add $r_r$.
# > - Rounding $\tan\lambda$ or the readings early: $h$ is a small difference of large numbers.
