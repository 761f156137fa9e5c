# %% [markdown]
# # 14.11 Moments of inertia by pendulum
#
# **What this section answers.** The ride (§14.7), overturn (§14.6) and equations of motion (§14.3)
# need the pitch inertia of the tractor, of its chassis and of its rear wheels. Section 14.11
# measures them by swinging the body as a compound pendulum and timing the period
# (eqs 14.61-14.62). Here we reproduce problem 14.2 (the whole tractor) and problem 14.3 (splitting
# off the rear wheels with the composite-body rules), and check how precisely the period must be
# timed.

# %% tags=["prose"]
import tractorlib as tl
from tractorlib import measurement, plotting
from tractorlib.units import kN, mm

t = tl.load_tractor()

# %% [markdown]
# ## The tractor as a compound pendulum
#
# Hung from a pivot and swung through a small angle, a rigid body of weight $W$ whose CG is $R_o$
# below the pivot has the period
#
# $$ T = 2\pi\sqrt{\frac{I_o}{W R_o}} \tag{14.61} $$
#
# where $I_o$ is its inertia about the pivot. The parallel-axis theorem moves this to the CG:
#
# $$ I_t = I_o - m_t R_o^2 \tag{14.62} $$
#
# In problem 14.2 the pivot is 2200 mm above the rear-axle centre and the tractor hangs level, so
# $R_o$ is 2200 mm less the CG height $h$ found in §14.10 (Prob. 14.1).

# %%
# NBVAL_CHECK_OUTPUT
R_o = 2200.0 * mm - t.cg_height
I_t = measurement.pendulum_inertia(3.694, t.mass, R_o, t.gravity)
print(f"m_t = {t.mass:.1f} kg, R_o = {R_o / mm:.1f} mm, I_yyt = {I_t:.0f} kg m^2")

# %% [markdown]
# ## How precisely must the period be timed?
#
# A point mass at $R_o$ would swing with the shortest possible period,
# $2\pi\sqrt{R_o/g}$; the inertia about the CG is what makes the real period longer. Since
# $I_t \propto T^2$ minus a constant, a small timing error is amplified:

# %%
T_min = measurement.minimum_pendulum_period(R_o, t.gravity)
print(f"shortest possible period {T_min:.3f} s; measured 3.694 s")

# %%
_ = plotting.pendulum_inertia_curve(t.mass, R_o, t.gravity, measured_period=3.694)
# %%
# NBVAL_CHECK_OUTPUT
dI = measurement.pendulum_inertia(3.704, t.mass, R_o, t.gravity) - I_t
print(f"a 0.01 s longer period adds {dI:.0f} kg m^2 ({dI / I_t:.1%})")

# %% [markdown]
# Timing many swings and dividing is how the 0.01 s precision is reached in practice.
#
# ## Chassis and rear wheels (problem 14.3)
#
# The overturn analysis of §14.6 treats the chassis hinged on a rear axle whose wheels stay put, so
# it needs the chassis alone. One rear wheel was weighed (3.510 kN) and swung (120.1 kg m² about
# its centre). Removing four such wheels, all centred on the axle, from the whole tractor
# (composite CG and the parallel-axis theorem in reverse) gives the chassis:

# %%
# NBVAL_CHECK_OUTPUT
wheels, chassis = t.rear_wheels, t.chassis
print(f"rear wheels: {wheels.mass * t.gravity / kN:.3f} kN, I_yyw = {wheels.inertia:.1f} kg m^2")
print(
    f"chassis: W_c = {chassis.mass * t.gravity / kN:.4f} kN, x = {chassis.x / mm:.1f} mm, "
    f"z = {chassis.z / mm:.1f} mm, I_yyc = {chassis.inertia:.1f} kg m^2"
)

# %% [markdown]
# Because the wheels' CG is on the axle, taking them away slides the CG straight outward along
# the line from the axle through the tractor CG: the ratios $z/x$ agree (problem 14.3a).

# %%
print(f"tractor z/x = {t.cg_height / t.cg_ahead:.6f}, chassis z/x = {chassis.z / chassis.x:.6f}")

# %% [markdown]
# Putting the parts back together must return the whole tractor:

# %%
whole = measurement.combine_parts(chassis, wheels)
print(
    f"recombined: m = {whole.mass:.1f} kg, I = {whole.inertia:.0f} kg m^2 (tractor {t.pitch_inertia:.0f})"
)

# %% [markdown]
# ## Exercises
#
# 1. Why does eq. 14.62 *subtract* $m_t R_o^2$, and what goes wrong if the pivot is very far above
#    the CG?
# 2. The yaw inertia $I_{zzt}$ (needed in §14.8) cannot be found with this pendulum. Why not, and
#    what rig is used instead?
# 3. Estimate the radius of gyration $\sqrt{I_{yyt}/m_t}$ of the tractor and compare it with the
#    wheelbase.
#
# <details><summary>Solutions</summary>
#
# 1. $I_o$ is about the pivot; the parallel-axis theorem says $I_o = I_t + m R_o^2$. If $R_o$ is
#    large, $m R_o^2$ dominates $I_o$ and $I_t$ becomes a small difference of large numbers, so
#    small errors in $T$ or $R_o$ swamp it.
# 2. The pendulum swings about a horizontal axis under gravity; yaw is rotation about a vertical
#    axis, on which gravity exerts no restoring moment. A bifilar/trifilar (or quadrifilar)
#    suspension supplies one.
# 3. `(t.pitch_inertia / t.mass) ** 0.5` is {{ fmt(k_gyr, ".2f") }} m,
#    {{ fmt(k_gyr / t.wheelbase, ".0%") }} of the {{ fmt(t.wheelbase, ".3f") }} m wheelbase.
#
# </details>

# %% tags=["prose"]
k_gyr = (t.pitch_inertia / t.mass) ** 0.5  # exercise 3

# %% [markdown]
# > **Common mistakes in this section**
# >
# > - Reporting $I_o$, the inertia about the pivot, as the answer: subtract $m_t R_o^2$
# >   (eq. 14.62) to move it to the CG.
# > - Taking $R_o$ as the pivot's height above the axle: it is the distance from the pivot to
# >   the CG, so subtract $h$ from Prob. 14.1.
# > - Removing only one rear wheel in Prob. 14.3: the chassis is the tractor less all four.
# > - Using the weight where the mass belongs in $m_t R_o^2$ (or $g$ in mm/s² with lengths in m).
# > - Forgetting that the wheels' CG is on the axle, so taking them off moves the CG along the
# >   axle-CG line (the ratio $z/x$ is unchanged).
