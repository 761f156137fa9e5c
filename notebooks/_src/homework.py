# %% [markdown]
# # Homework, Probs. 14.1-14.11: try, check, then read the worked solution
#
# **What this notebook answers.** Every homework problem of Chapter 14 (Probs. 14.1-14.11),
# worked step by step with the library, each step naming the equation it uses, for the 120 kW
# homework tractor. Later
# problems use our own earlier results, never the book's printed answers. The "explain/show"
# parts are answered in words and numbers. The last sections show where the book's printed
# numbers and ours disagree, and why, and the full book-versus-computed table, which marks the
# answers that match by construction (the tyre deflection law was fitted to them) apart from
# the independent checks.
#
# **Numbering and pulls.** §14.5 is a section of the chapter, eq. (14.21) an equation, Prob. 14.5
# a homework problem. The drawbar force $P$ acts along the drawbar, $\alpha$ = 15° below the
# horizontal; the *drawbar pull* the problems quote is its horizontal part $P\cos\alpha$
# ($P_s\cos\alpha$ at the stability limit of Probs. 14.4-14.5).
#
# **How to use it for self-study.** Each problem starts with its statement (in our words, with
# all its data) and one answer cell per answer: replace the `...` in `check("14.6a.Rf", ...)`
# with your value, in the unit the comment names (True or False for a yes-or-no question), and
# run the cell. `check` says *correct* (within 1 % or the book's printed rounding), *close*
# (within 3 %), or *not right*, and names the mistake when it recognises one (a wrong radius,
# axle instead of tyre loads, a flipped sign, a wrong unit...).
#
# **Try first, then reveal.** Running the cells (even Run All) shows no worked solution and no
# answer: each problem ends with a button, *Show the worked solution (14.6)*, that shows that
# one problem's solution when you click it (`solution("14.6")` does the same). The solutions
# of Probs. 14.4(a), 14.6(a) and 14.9(a) also work the numbers by hand, next to the library call. For new numbers, `python -m tractorlib homework --variant 7`
# gives a whole variant; `check(..., variant=7)` checks against it and
# `statement("14.6", variant=7)` states it.
#
# Inputs are the book's data (stored in `tractorlib/data/homework_tractor.toml` and `tires.toml`).
# $g$ = 9.806 m/s². Prob. 14.1 uses the static loaded radii; all others use the rolling
# radii (circumference / 2π).

# %%
import numpy as np

import tractorlib as tl
from tractorlib import drawing, handling, measurement, ride, stability, statics
from tractorlib.homework import answers_by_id, check, statement
from tractorlib.homework.statics_problems import matched_front_ratio
from tractorlib.units import deg, kN, kW, mm, rpm

t = tl.load_tractor()
alpha = 15 * deg  # drawbar force 15 deg below the horizontal (Probs. 14.4-14.7)

# %% tags=["remove-input"]
statement("vehicle")

# %% [markdown]
# ## Prob. 14.1: Centre of gravity by weighing

# %% tags=["remove-input"]
statement("14.1")

# %%
check("14.1a.l", ...)  # in mm

# %%
check("14.1b.h", ...)  # in mm

# %% [markdown] tags=["solution"]
# **Worked solution**
#
#
# **(a)** Level weighing, moments about the rear contact:
#
# $$ l = \frac{R_f L}{W_t} \tag{14.57} $$

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
R_f, R_r, L = 44.6858 * kN, 55.2177 * kN, 2675.0 * mm
W = R_f + R_r
l = measurement.cg_from_level_weighing(R_f, R_r, L)
print(f"W_t = {W / kN:.4f} kN, l = {l / mm:.1f} mm")

# %% [markdown] tags=["solution"]
# **(b)** Front wheel centres raised to $n$ = 1600 mm. The tilt of the body datum is
# $\lambda = \lambda_1 + \lambda_2$ with $\tan\lambda_1 = (n - r_r)/L'$,
# $L' = \sqrt{L^2 + \Delta r^2 - (n - r_r)^2}$ and $\tan\lambda_2 = \Delta r / L$ (static loaded
# radii, $\Delta r = r_r - r_f$). The front load is $R'_f = W_t - R'_r$, and
#
# $$ h = \frac{l W_t - R'_f L}{W_t\tan\lambda} - \frac{R'_f\,\Delta r}{W_t} \tag{14.60} $$

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
r_f0, r_r0 = t.front.tire.static_loaded_radius, t.rear.tire.static_loaded_radius
lam = measurement.raised_tilt_angle(L, r_f0, r_r0, 1600 * mm)
R_f_raised = W - 59.1881 * kN
h = measurement.cg_height_from_raised_weighing(l, W, R_f_raised, L, r_f0, r_r0, 1600 * mm)
print(f"lambda = {lam / deg:.3f} deg, R'_f = {R_f_raised / kN:.4f} kN, h = {h / mm:.1f} mm")

# %% [markdown]
# ## Prob. 14.2: Pitch inertia by pendulum

# %% tags=["remove-input"]
statement("14.2")

# %%
check("14.2.Iyyt", ...)  # in kg m^2

# %% [markdown] tags=["solution"]
# **Worked solution**
#
#
# The tractor hangs level, the pivot 2200 mm above the rear-axle centre, so the CG is
# $R_o = 2200\text{ mm} - h$ below the pivot. From the period,
#
# $$ T = 2\pi\sqrt{\frac{I_o}{W R_o}} \tag{14.61} $$
#
# $$ I_t = I_o - m_t R_o^2 \tag{14.62} $$

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
m_t = W / t.gravity
R_o = 2200 * mm - h
I_o = W * R_o * (3.694 / (2 * np.pi)) ** 2
I_yyt = measurement.pendulum_inertia(3.694, m_t, R_o, t.gravity)
print(
    f"m_t = {m_t:.1f} kg, R_o = {R_o / mm:.1f} mm, I_o = {I_o:.0f} kg m^2, I_yyt = {I_yyt:.0f} kg m^2"
)

# %% [markdown]
# ## Prob. 14.3: Chassis properties

# %% tags=["remove-input"]
statement("14.3")

# %%
check("14.3a.theta1c_equals_theta1t", ...)  # True or False

# %%
check("14.3b.Wc", ...)  # in kN

# %%
check("14.3b.h1c_cos", ...)  # in mm

# %%
check("14.3b.h1c_sin", ...)  # in mm

# %%
check("14.3b.Iyyc", ...)  # in kg m^2

# %% [markdown] tags=["solution"]
# **Worked solution**
#
#
# **(a) Show that $\theta_{1c} = \theta_{1t}$.** Measure positions from the rear-axle centre. The
# tractor is the chassis (mass $m_c$, CG at $x_c, z_c$) plus the rear wheels (mass $m_w$, CG *at
# the axle*, $x = z = 0$). The composite-CG rule gives
# $m_t x_t = m_c x_c + m_w\cdot 0$ and $m_t z_t = m_c z_c + m_w \cdot 0$, so
# $x_c = (m_t/m_c)\,x_t$ and $z_c = (m_t/m_c)\,z_t$: the chassis CG is the tractor CG scaled
# outward from the axle by the same factor in both directions. Hence
# $\tan\theta_{1c} = z_c/x_c = z_t/x_t = \tan\theta_{1t}$, and the chassis CG lies on the
# extension of the line from the axle centre through the tractor CG. Numerically:

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
c = t.chassis
print(
    f"m_t/m_c = {t.mass / c.mass:.5f}; theta1t = {t.theta1t / deg:.4f} deg, "
    f"theta1c = {np.degrees(np.arctan2(c.z, c.x)):.4f} deg"
)

# %% [markdown] tags=["solution"]
# **(b)** Four rear wheels of 3.510 kN and 120.1 kg m² each, at the axle. Removing them from the
# tractor (composite CG in reverse, then the parallel-axis theorem
# $I_{yyt} = I_{yyc} + m_c d_c^2 + I_{yyw} + m_w d_w^2$ with $d$ the distances from the tractor CG):

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
wheels = t.rear_wheels
print(f"wheels: m_w = {wheels.mass:.1f} kg, I_yyw = {wheels.inertia:.1f} kg m^2")
print(
    f"W_c = {c.mass * t.gravity / kN:.4f} kN, h1c cos = {c.x / mm:.2f} mm, "
    f"h1c sin = {c.z / mm:.2f} mm, I_yyc = {c.inertia:.1f} kg m^2"
)

# %% [markdown]
# ## Prob. 14.4: Stability-limited pull $P_s\cos\alpha$, standard hitch

# %% tags=["remove-input"]
statement("14.4")

# %%
check("14.4a.Ps_cos_alpha", ...)  # in kN

# %%
check("14.4b.traction_sufficient", ...)  # True or False

# %% [markdown] tags=["solution"]
# **Worked solution**
#
#
# **(a)** Level ground, $\alpha$ = 15°, $TF_r/R_r$ = 0.0325 so $e_r = 0.0325\,r_r$; hitch
# 907 mm behind and 337 mm below the axle ($h_3\sin\phi_3$, $h_3\cos\phi_3$). The moment arms
# about point C are
#
# $$ L_2 = (h_{1t}\cos\theta_{1t} - e_r)\cos\beta - (r_r + h_{1t}\sin\theta_{1t})\sin\beta, \quad
#    y_r = (r_r - h_3\cos\phi_3)\cos\alpha + (h_3\sin\phi_3 + e_r)\sin\alpha $$
#
# and the front wheels lift ($R_f = 0$ in eq. (14.18)) at
#
# $$ P_s = \frac{W_t L_2}{y_r} \tag{14.21} $$

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
arms = statics.axle_reactions(t, 0.0, drawbar_angle=alpha, rear_resistance_ratio=0.0325)
lim4 = statics.stability_limited_pull(t, drawbar_angle=alpha, rear_resistance_ratio=0.0325)
print(
    f"e_r = {0.0325 * t.r_r / mm:.2f} mm, L1 = {arms.L1 / mm:.2f} mm, L2 = {arms.L2 / mm:.2f} mm, y_r = {arms.y_r / mm:.2f} mm"
)
print(f"P_s = {lim4.P_s / kN:.3f} kN, P_s cos(alpha) = {lim4.pull / kN:.3f} kN")

# %% [markdown] tags=["solution"]
# **(a) by hand.** The same with plain arithmetic (SI units): $W_t$, $l$ and $h$ from Prob. 14.1,
# rolling radii $r = c/2\pi$ from the tyre table, level ground so $\beta = 0$ and
# $L_2 = l - e_r$:

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
import math

W_t, l_cg, h_cg, L_wb = 99.9035e3, 1.1965, 0.1913, 2.675  # N, m (Prob. 14.1, data)
r_f, r_r = 4.251 / (2 * math.pi), 5.601 / (2 * math.pi)  # rolling radii, m
a = math.radians(15)
e_r = 0.0325 * r_r
L2 = l_cg - e_r
y_r = (r_r - 0.337) * math.cos(a) + (0.907 + e_r) * math.sin(a)
P_s = W_t * L2 / y_r  # eq. (14.21)
print(f"by hand: e_r = {e_r * 1e3:.2f} mm, L2 = {L2 * 1e3:.2f} mm, y_r = {y_r * 1e3:.2f} mm")
print(f"by hand: P_s = {P_s / 1e3:.3f} kN, P_s cos(alpha) = {P_s * math.cos(a) / 1e3:.3f} kN")

# %% tags=["solution"]
assert f"{P_s * math.cos(a) / 1e3:.3f}" == f"{lim4.pull / kN:.3f}"  # by hand = library

# %% [markdown] tags=["solution"]
# **(b) Show that the tractor cannot develop this pull.** With $R_f = 0$ the rear axle carries
# $W_t + P_s\sin\alpha$, and its tyres must push $F_r = P_s\cos\alpha + TF_r$. The largest traction
# ratio eq. (14.22) allows is $\mu_{max} = 0.88(1 - e^{-0.1B_n}) + 0.0325$ (the limit of large
# slip; at $s = 1$ the factor $1 - e^{-9.5 s}$ is already within 0.01 % of 1), with the mobility
# number of one rear tyre at its load.
#
# **The soil is our assumption.** Prob. 14.4(b) names no soil; the book gives the cone index
# only in Prob. 14.5(b), "firm soil" of $CI$ = 1750 kN/m². We take the same soil here (the
# statement above says so too). On softer soil $B_n$ and $\mu_{max}$ are smaller, so the
# verdict *insufficient* only gets firmer:

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
chk4 = statics.traction_check(t, lim4.pull, drawbar_angle=alpha, cone_index=1750e3)
print(f"R_r = {chk4.R_r / kN:.3f} kN, F_r needed = {chk4.F_r / kN:.3f} kN, B_n = {chk4.Bn_r:.2f}")
print(
    f"mu needed = {chk4.mu_required:.3f} > mu_max = {chk4.mu_max:.3f}: sufficient = {chk4.sufficient}"
)

# %% [markdown] tags=["solution"]
# The tyres would need to push about 108 % of their load forward, but even spinning flat out
# they can give only about 91 %. So the tractor stalls by wheel spin before this pull can lift
# the front.

# %% [markdown]
# ## Prob. 14.5: Raised hitch (37 mm below the axle)

# %% tags=["remove-input"]
statement("14.5")

# %%
check("14.5a.Ps_cos_alpha", ...)  # in kN

# %%
check("14.5b.traction_sufficient", ...)  # True or False

# %%
check("14.5b.slip", ...)  # no unit

# %%
check("14.5c.torque_sufficient", ...)  # True or False

# %%
check("14.5c.engine_speed", ...)  # in rpm

# %%
check("14.5c.axle_speed", ...)  # in rad/s

# %%
check("14.5d.speed", ...)  # in m/s

# %%
check("14.5e.engine_power", ...)  # in kW

# %%
check("14.5e.axle_power", ...)  # in kW

# %%
check("14.5e.drawbar_power", ...)  # in kW

# %%
check("14.5f.tractive_efficiency", ...)  # no unit

# %%
check("14.5g.power_delivery_efficiency", ...)  # no unit

# %% [markdown] tags=["solution"]
# **Worked solution**
#
#
# **(a)** Eq. (14.21) again, with the smaller $h_3\cos\phi_3$ (a longer arm $y_r$):

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
tr = t.with_hitch("raised")
lim5 = statics.stability_limited_pull(tr, drawbar_angle=alpha, rear_resistance_ratio=0.0325)
print(f"P_s cos(alpha) = {lim5.pull / kN:.3f} kN")

# %% [markdown] tags=["solution"]
# **(b) Show that traction is sufficient, and find the slip.** The required ratio is now below
# $\mu_{max}$, so eq. (14.22) can be solved for the slip:
# $s = -\ln\!\big(1 - (\mu_g - 0.0325)/(0.88(1 - e^{-0.1B_n}))\big)/9.5$.

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
chk5 = statics.traction_check(tr, lim5.pull, drawbar_angle=alpha, cone_index=1750e3)
print(f"mu needed = {chk5.mu_required:.4f} < mu_max = {chk5.mu_max:.4f}; slip = {chk5.slip:.4f}")

# %% [markdown] tags=["solution"]
# The tyres can develop the thrust, but at almost 30 % slip: the tractor is near the top of its
# traction curve and would dig in on weaker soil.
#
# **(c)-(g) Third gear.** Engine torque needed (eq. (14.23), rear drive only), then the engine
# speed on the full-throttle curve, the axle speed (eq. (14.24)) and the travel speed (eq. (14.25)):
#
# $$ T_e = \frac{F_r r_r}{\eta\,G_r} \tag{14.23} $$
#
# $$ \dot\phi_{wr} = \dot\phi_e / G_r \tag{14.24} $$
#
# $$ \dot x_w = r_r\dot\phi_{wr}(1 - s_r) \tag{14.25} $$

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
op5 = statics.operating_point(
    tr, lim5.pull, 3, drawbar_angle=alpha, rear_resistance_ratio=0.0325, front_resistance_ratio=0.0
)
print(
    f"(c) T_e needed = {op5.engine_torque:.1f} N m (the running engine gives up to "
    f"{t.drivetrain.engine.max_running_torque:.0f} N m): {op5.status}"
)
print(f"    engine speed {op5.engine_speed / rpm:.1f} rpm, axle speed {op5.axle_speed_r:.4f} rad/s")
print(f"(d) forward speed {op5.travel_speed:.4f} m/s")

# %% [markdown] tags=["solution"]
# Powers: engine $T_e\dot\phi_e$, axle $\eta$ times that, drawbar $P\cos\alpha\;\dot x_w$;
# tractive efficiency = drawbar / axle power, power delivery efficiency = drawbar / engine power.

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
print(
    f"(e) engine {op5.engine_power / kW:.2f} kW, axle {op5.axle_power / kW:.2f} kW, drawbar {op5.drawbar_power / kW:.2f} kW"
)
print(f"(f) tractive efficiency {op5.tractive_efficiency:.3f}")
print(f"(g) power delivery efficiency {op5.power_delivery_efficiency:.3f}")

# %% [markdown]
# ## Prob. 14.6: Two-wheel drive, a 30 kN pull $P\cos\alpha$ in seventh gear

# %% tags=["remove-input"]
statement("14.6")

# %%
check("14.6a.Rf", ...)  # in kN

# %%
check("14.6a.Rr", ...)  # in kN

# %%
check("14.6a.TFf", ...)  # in kN

# %%
check("14.6a.TFr", ...)  # in kN

# %%
check("14.6a.Fr", ...)  # in kN

# %%
check("14.6a.sr", ...)  # no unit

# %%
check("14.6a.speed", ...)  # in m/s

# %%
check("14.6b.speed", ...)  # in m/s

# %% [markdown] tags=["solution"]
# **Worked solution**
#
#
# Now nothing is fixed: each tyre's motion resistance
# $TF/R = 0.9/B_n + 0.0325 + 0.5\,s/\sqrt{B_n}$ and traction (eq. (14.22)) depend on its load through
# its deflection and mobility number, and the loads depend on the resistances through
# $e_i = (TF_i/R_i)\,r_i$. Eq. (14.20) collects these equations, solved simultaneously; the towed
# front tyres run at $s_f = 0$.
#
# **(a)** Level ground:

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
op6 = statics.operating_point(t, 30 * kN, 7, drawbar_angle=alpha)
print(
    f"R_f {op6.R_f / kN:.3f}  R_r {op6.R_r / kN:.3f}  TF_f {op6.TF_f / kN:.3f}  TF_r {op6.TF_r / kN:.3f}  F_r {op6.F_r / kN:.3f} kN"
)
print(
    f"B_n front {op6.Bn_f:.2f}, rear {op6.Bn_r:.2f}; slip {op6.s_r:.4f}; speed {op6.travel_speed:.3f} m/s"
)

# %% [markdown] tags=["solution"]
# **(a) by hand.** Eq. (14.20) as a fixed-point iteration in plain arithmetic. Each tyre: the
# deflection law $\delta = \delta_0 (W/1\,\text{kN})^k$ with $\delta_0$ and $k$ from
# `tractorlib/data/tires.toml`, the section height $h_s = (d - \text{rim})/2$, and the
# mobility number
#
# $$ B_n = \frac{CI\,b\,d}{W}\;\frac{1 + 5\delta/h_s}{1 + 3b/d} $$
#
# Start from $TF/R = 0.0325$ on both axles; the loads (eqs. (14.18), (14.19)) give $B_n$, the front
# resistance (towed, $s_f = 0$), the rear thrust $F_r = P\cos\alpha + TF_f + TF_r$, the slip
# (eq. (14.22) solved for $s$) and the rear resistance; repeat until nothing changes. Then the
# engine torque (eq. (14.23)), the engine speed on the governed part of its curve
# ($T_e = 2.0\,(2400 - n_e)$ N m) and the speed (eqs. (14.24)-(14.25)).

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
CI = 1750e3  # Pa
tyres = {  # n tyres, width b, diameter d, rim (m); deflection law: delta0 (m at 1 kN), k
    "front": (2, 0.386, 1.417, 30 * 0.0254, 8.8400e-3, 0.73352),
    "rear": (4, 0.475, 1.862, 42 * 0.0254, 6.7947e-3, 0.74966),
}


def mobility(axle, R):
    n, b, d, rim, delta0, k_exp = tyres[axle]
    W1 = R / n  # one tyre's load, N
    delta = delta0 * (W1 / 1e3) ** k_exp
    h_s = (d - rim) / 2
    return CI * b * d / W1 * (1 + 5 * delta / h_s) / (1 + 3 * b / d)


Pc = 30e3  # P cos(alpha), N
P = Pc / math.cos(a)
rho_f = rho_r = 0.0325
for _ in range(30):
    e_f, e_r = rho_f * r_f, rho_r * r_r
    L1, L2 = L_wb + e_f - e_r, l_cg - e_r
    y_r = (r_r - 0.337) * math.cos(a) + (0.907 + e_r) * math.sin(a)
    R_f = (W_t * L2 - P * y_r) / L1  # eq. (14.18)
    R_r = W_t - W_t * L2 / L1 + P * (y_r + L1 * math.sin(a)) / L1  # eq. (14.19)
    B_f, B_r = mobility("front", R_f), mobility("rear", R_r)
    rho_f = 0.9 / B_f + 0.0325
    F_r = Pc + rho_f * R_f + rho_r * R_r
    s = -math.log(1 - (F_r / R_r - 0.0325) / (0.88 * (1 - math.exp(-0.1 * B_r)))) / 9.5
    rho_r = 0.9 / B_r + 0.0325 + 0.5 * s / math.sqrt(B_r)
T_e = F_r * r_r / (0.85 * 96.66)  # eq. (14.23), seventh gear
n_e = 2400 - T_e / 2.0  # rpm
v = r_r * (n_e * 2 * math.pi / 60) / 96.66 * (1 - s)  # eqs. (14.24)-(14.25)
print(
    f"by hand: R_f {R_f / 1e3:.3f}  R_r {R_r / 1e3:.3f}  TF_f {rho_f * R_f / 1e3:.3f}  "
    f"TF_r {rho_r * R_r / 1e3:.3f}  F_r {F_r / 1e3:.3f} kN"
)
print(
    f"by hand: B_n {B_f:.2f}, {B_r:.2f}; slip {s:.4f}; T_e {T_e:.1f} N m at {n_e:.1f} rpm; "
    f"speed {v:.3f} m/s"
)

# %% tags=["solution"]
for mine, lib in ((R_f, op6.R_f), (R_r, op6.R_r), (rho_f * R_f, op6.TF_f), (F_r, op6.F_r)):
    assert f"{mine / 1e3:.3f}" == f"{lib / kN:.3f}"  # by hand = library (kN, 3 decimals)
assert f"{s:.4f} {v:.3f}" == f"{op6.s_r:.4f} {op6.travel_speed:.3f}"

# %% [markdown] tags=["solution"]
# That $TF_f$ and $TF_r$ agree with the book is no test of the model: the deflection law's
# constants were fitted to these two printed values (see *The missing tyre-deflection law*
# below). Part (b) and Prob. 14.7 are the real checks.
#
# **(b)** The same pull $P\cos\alpha$ = 30 kN up a 10° slope: the weight's component adds
# $W_t\sin 10°$ = 17.3 kN to the thrust needed, the slip grows and the tractor slows.

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
op6b = statics.operating_point(t, 30 * kN, 7, slope=10 * deg, drawbar_angle=alpha)
print(f"slip {op6b.s_r:.4f}, speed {op6b.travel_speed:.3f} m/s")

# %% [markdown]
# ## Prob. 14.7: Four-wheel drive

# %% tags=["remove-input"]
statement("14.7")

# %%
check("14.7.Rf", ...)  # in kN

# %%
check("14.7.Rr", ...)  # in kN

# %%
check("14.7.TFf", ...)  # in kN

# %%
check("14.7.TFr", ...)  # in kN

# %%
check("14.7.Ff", ...)  # in kN

# %%
check("14.7.Fr", ...)  # in kN

# %%
check("14.7.sf", ...)  # no unit

# %%
check("14.7.sr", ...)  # no unit

# %%
check("14.7.speed", ...)  # in m/s

# %% [markdown] tags=["solution"]
# **Worked solution**
#
#
# **How to choose $G_f/G_r$.** Each axle's wheel speed is fixed by the gearing,
# $\dot\phi_{wi} = \dot\phi_e/G_i$. Both axles travel at the same ground speed, so
# $r_f\dot\phi_{wf}(1 - s_f) = r_r\dot\phi_{wr}(1 - s_r)$. A sensible ratio makes the two axles'
# *theoretical* (no-slip) speeds equal, $r_f\dot\phi_{wf} = r_r\dot\phi_{wr}$, i.e.
# $G_f/G_r = \dot\phi_{wr}/\dot\phi_{wf} = r_f/r_r$ (the smaller front wheels must turn faster,
# in the ratio $r_r/r_f$). Then the speed relation of eq. (14.20) gives $s_f = s_r$: neither axle
# drives against the other (no drive-line "wind-up"), and the thrust is shared in proportion to
# the axles' traction. For these tyres:

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
print(
    f"r_f / r_r = {t.r_f / mm:.1f} / {t.r_r / mm:.1f} = {matched_front_ratio(t):.4f} (the book's 0.759)"
)

# %% [markdown] tags=["solution"]
# In practice manufacturers give the front axle a small lead (1-5 % faster) so that it never
# brakes as tyres wear or loads change; a larger mismatch wastes power in tyre scrub.
#
# The same conditions as Prob. 14.6(a) (the same pull $P\cos\alpha$ = 30 kN), front axle driven:

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
op7 = statics.operating_point(t.four_wheel_drive(), 30 * kN, 7, drawbar_angle=alpha)
print(
    f"R_f {op7.R_f / kN:.3f}  R_r {op7.R_r / kN:.3f}  TF_f {op7.TF_f / kN:.3f}  TF_r {op7.TF_r / kN:.3f}"
    f"  F_f {op7.F_f / kN:.3f}  F_r {op7.F_r / kN:.3f} kN"
)
print(f"s_f {op7.s_f:.4f}, s_r {op7.s_r:.4f}, speed {op7.travel_speed:.3f} m/s")

# %% [markdown] tags=["solution"]
# With the thrust shared, the slip falls from 7.4 % to 4.25 % and the tractor is 3 % faster.

# %% [markdown]
# ## Prob. 14.8: Freeing a stuck tractor with a chained post

# %% tags=["remove-input"]
statement("14.8")

# %%
check("14.8.theta_dot_s", ...)  # in rad/s

# %%
check("14.8.in_danger", ...)  # True or False

# %% [markdown] tags=["solution"]
# **Worked solution**
#
#
# Wheels held, clutch released at $\theta$ = 20° on the effective slope $\beta$ = 15°. The pitch
# rate that would just carry the chassis to its balance point is, from the energy balance,
#
# $$ \tfrac12 (I_{yyc} + m_c h_{1c}^2)\,\dot\theta_s^{\,2} = W_c h_{1c}\,[1 - \sin(\theta_{1c}+\beta+\theta_s)] \tag{14.29} $$

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
cp = stability.chassis_pivot(t)
rate = stability.critical_pitch_rate(t, 20 * deg, 15 * deg)
print(
    f"I_yyc + m_c h1c^2 = {cp.inertia_axle:.0f} kg m^2, W_c h1c = {cp.weight * cp.h1c / 1e3:.3f} kN m"
)
print(f"critical rate {rate:.3f} rad/s < 1.6 rad/s: the tractor is in danger of overturning")

# %% [markdown] tags=["solution"]
# At 1.6 rad/s the chassis has $(1.6/1.31)^2 \approx 1.5$ times the kinetic energy needed to
# reach the balance point (the notebook of §14.6 simulates and animates it).

# %% [markdown]
# ## Prob. 14.9: Ride

# %% tags=["remove-input"]
statement("14.9")

# %%
check("14.9a.Kf", ...)  # in kN/m

# %%
check("14.9a.Kr", ...)  # in kN/m

# %%
check("14.9a.f1", ...)  # in Hz

# %%
check("14.9a.f2", ...)  # in Hz

# %%
check("14.9b.front_f1", ...)  # in m/s

# %%
check("14.9b.front_f2", ...)  # in m/s

# %%
check("14.9b.rear_f1", ...)  # in m/s

# %%
check("14.9b.rear_f2", ...)  # in m/s

# %% [markdown] tags=["solution"]
# **Worked solution**
#
#
# **(a)** Each tyre's spring rate is the slope $dW/d\delta$ of its load-deflection law at its
# static load ($R_{fs}/2$, $R_{rs}/4$, eqs. (14.32)-(14.33)). The axle rates of the model are the sums
# ($\times 2$ front, $\times 4$ rear duals). The natural frequencies follow from eq. (14.44):
#
# $$ \omega^2 = \frac{(K_3+K_8) \pm \sqrt{(K_3+K_8)^2 - 4(K_3K_8 - K_4K_7)}}{2} \tag{14.44} $$

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
R_fs, R_rs = t.static_axle_loads
k = ride.tire_spring_rates(t)
modes = ride.natural_frequencies(t)
print(f"static tyre loads: front {R_fs / 2 / kN:.3f} kN, rear {R_rs / 4 / kN:.3f} kN")
print(f"K_f = {k.front_per_tire / kN:.1f} kN/m, K_r = {k.rear_per_tire / kN:.1f} kN/m per tyre")
print(
    f"natural frequencies {modes.frequency[0]:.3f} and {modes.frequency[1]:.3f} Hz; nodes {modes.node[0]:+.2f}, {modes.node[1]:+.2f} m ahead of the CG"
)

# %% [markdown] tags=["solution"]
# **(a) by hand.** At rest the axles carry $R_{fs} = W_t l/L$ and $R_{rs} = W_t (L - l)/L$.
# With $\delta = \delta_0 (W/W_0)^k$ the slope is $dW/d\delta = W/(k\delta)$ per tyre. The
# model's $K_3, K_4, K_7, K_8$ (eqs. (14.36)-(14.37), axle rates $2K_f$, $4K_r$, axles $a_1 = l$
# behind and $a_2 = L - l$ ahead of the CG, their centres $b_1 = h$ and $b_2 = h + r_r - r_f$
# below it) go into eq. (14.44):

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
m_t, I_t = W_t / 9.806, 28256.0  # kg, kg m^2 (Prob. 14.2)
R_fs, R_rs = W_t * l_cg / L_wb, W_t * (L_wb - l_cg) / L_wb
axle_rates = []
for axle, R in (("front", R_fs), ("rear", R_rs)):
    n, b, d, rim, delta0, k_exp = tyres[axle]
    W1 = R / n
    delta = delta0 * (W1 / 1e3) ** k_exp
    axle_rates.append(n * W1 / (k_exp * delta))
    print(
        f"by hand: {axle} {W1 / 1e3:.3f} kN per tyre, deflection {delta * 1e3:.2f} mm, "
        f"{W1 / (k_exp * delta) / 1e3:.1f} kN/m per tyre"
    )
K_f2, K_r4 = axle_rates
a1, a2, b1, b2 = l_cg, L_wb - l_cg, h_cg, h_cg + r_r - r_f
K3 = (K_f2 + K_r4) / m_t
K4 = (K_r4 * a1 - K_f2 * a2) / m_t
K7 = (K_r4 * a1 - K_f2 * a2) / I_t
K8 = (K_f2 * a2**2 + K_r4 * a1**2 - R_fs * b2 - R_rs * b1) / I_t
root = math.sqrt((K3 + K8) ** 2 - 4 * (K3 * K8 - K4 * K7))
f_hand = [math.sqrt((K3 + K8 + sign * root) / 2) / (2 * math.pi) for sign in (-1, 1)]
print(f"by hand: natural frequencies {f_hand[0]:.3f} and {f_hand[1]:.3f} Hz")

# %% tags=["solution"]
assert [f"{x:.2f}" for x in f_hand] == [f"{x:.2f}" for x in modes.frequency]  # = library
assert f"{axle_rates[0] / 2e3:.0f} {axle_rates[1] / 4e3:.0f}" == (
    f"{k.front_per_tire / kN:.0f} {k.rear_per_tire / kN:.0f}"
)

# %% [markdown] tags=["solution"]
# These spring rates, and so the frequencies and the speeds of (b), match the book by
# construction: the deflection law's constants were fitted to the printed $K_f$ and $K_r$.
#
# The modes (compare Fig. 14.15; dashed: the undisturbed tractor). The 1.68 Hz mode rocks about a
# point between the axles (mostly pitch); the 2.45 Hz mode about a point ahead of the front axle
# (mostly bounce):

# %% tags=["solution"]
drawing.mode_shapes_figure(t, [(f, ratio, 1.0) for f, ratio in zip(modes.frequency, modes.ratio)])

# %% [markdown] tags=["solution"]
# **(b)** Without slip a wheel turns $v/c$ times per second ($c$ = rolling circumference), so a
# once-per-revolution out-of-roundness excites frequency $f$ at $v = f\,c$:

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
lope = ride.road_lope_speeds(t)
print(
    f"front tyres (c = {t.front.tire.rolling_circumference:.3f} m): {lope.front[0]:.2f} and {lope.front[1]:.2f} m/s"
)
print(
    f"rear tyres  (c = {t.rear.tire.rolling_circumference:.3f} m): {lope.rear[0]:.2f} and {lope.rear[1]:.2f} m/s"
)

# %% [markdown]
# ## Prob. 14.10: Steering behaviour in a turn

# %% tags=["remove-input"]
statement("14.10")

# %%
check("14.10a.Kus", ...)  # in rad

# %%
check("14.10b.behaviour", ...)  # a word

# %% [markdown] tags=["solution"]
# **Worked solution**
#
#
# **(a)** Axle-total cornering stiffnesses: 2 × 176 = 352 kN/rad front, 4 × 158 = 632 kN/rad
# rear. With the static axle loads,
#
# $$ K_{us} = \frac{W_f}{C_{\alpha f}} - \frac{W_r}{C_{\alpha r}} \quad\text{(the bracket of eq. (14.52))} $$

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
bm = handling.bicycle_model(t)
print(f"W_f/C_af = {bm.W_f / bm.C_af:.4f} rad, W_r/C_ar = {bm.W_r / bm.C_ar:.4f} rad")
print(f"K_us = {handling.understeer_coefficient(t):.4f} rad -> {handling.steer_behaviour(t)}")

# %% [markdown] tags=["solution"]
# **(b) Understeer or oversteer?** $K_{us} > 0$: **understeer**. The front axle carries 45 % of
# the weight on only 36 % of the total cornering stiffness (two single tyres against four duals),
# so in a turn the front tyres must run at larger slip angles than the rear ones. The tractor then
# turns less than the steering geometry alone suggests, and the driver must steer more as the
# speed rises: $\delta_f = L/R + K_{us}u^2/(gR)$. It has no critical speed; the steer needed
# doubles the Ackermann angle at the characteristic speed $\sqrt{gL/K_{us}}$:

# %% tags=["solution"]
print(f"characteristic speed {handling.characteristic_speed(t):.1f} m/s")

# %% [markdown]
# ## Prob. 14.11: Lateral overturn of a tricycle tractor

# %% tags=["remove-input"]
statement("14.11")

# %%
check("14.11a.us", ...)  # in m/s

# %%
check("14.11a.in_danger", ...)  # True or False

# %%
check("14.11b.us", ...)  # in m/s

# %%
check("14.11b.in_danger", ...)  # True or False

# %% [markdown] tags=["solution"]
# **Worked solution**
#
#
# Tipping axis from the left rear contact to the left front contact, $y_1$ = (2 - 0.5)/2 = 0.75 m
# inboard over the wheelbase. CG at $x_{cg} = l$, $y_{cg}$ = 1 m, $z_{cg} = r_r + h$. Arm of the
# weight $A$ (eq. (14.56)), then
#
# $$ u_s = \sqrt{\frac{g A R}{z_{cg}\cos\gamma}},\qquad \gamma = \tan^{-1}(y_1/L) \tag{14.53} $$

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
axis = stability.tipping_axis(t.wheelbase, 0.5, 2.0)
cg = stability.lateral_cg(t)
print(
    f"B = {axis.B:.4f} m, gamma = {axis.gamma / deg:.3f} deg, CG ({cg.x:.4f}, {cg.y:.4f}, {cg.z:.4f}) m, A = {axis.arm(cg.x, cg.y):.4f} m"
)
print(
    f"(a) u_s = {stability.overturn_speed(t, 7.0):.2f} m/s > 6.2 m/s: not in danger (margin 0.29 m/s)"
)

# %% [markdown] tags=["solution"]
# **(b)** The loader (4000 N) and its load (5000 N), raised, act together 2 m ahead of and 1.75 m
# above the rear axle. Combining them with the tractor (composite CG) moves the CG up and forward,
# towards the narrow front where the axis is closest:

# %% tags=["solution"]
# NBVAL_CHECK_OUTPUT
loader = stability.FrontLoader(9000.0, 2.0, 1.75)
cgl = stability.lateral_cg(t, loader)
print(
    f"CG with loader ({cgl.x:.4f}, {cgl.y:.4f}, {cgl.z:.4f}) m, A = {axis.arm(cgl.x, cgl.y):.4f} m"
)
print(
    f"(b) u_s = {stability.overturn_speed(t, 7.0, loader=loader):.2f} m/s < 6.2 m/s: in danger of overturning"
)

# %% [markdown]
# ## Where the book's numbers and ours disagree
#
# Behind the button: which printed values do not follow exactly from the book's own data
# (this names the answers, so try the problems first).

# %% [markdown] tags=["solution:disagreements"]
# Every printed answer is reproduced within its printed rounding (table below; the rows marked
# *fitted* match by construction, see the deflection law below). A few printed
# values do not follow *exactly* from the book's own data. The library's tests accept them with an
# explicit tolerance, each with its reason:
#
# * **Prob. 14.3(b)** $h_{1c}\cos\theta_{1c}$: the data give 1392.15 mm ($l W_t/W_c$); the book prints
#   1392.2, a rounded intermediate.
# * **Probs. 14.4(a), 14.5(a)**: the stated geometry gives $P_s\cos\alpha$ = 144.855 and 105.536 kN; the book prints
#   144.864 and 105.540 (differences of 6 and 4 in 10⁵, consistent with rounded sines and
#   cosines). The printed Prob. 14.5(c) engine speed 1827.2 rpm follows from the printed 105.540 kN;
#   from our 105.536 kN it is 1827.3 rpm.
# * **Prob. 14.5(e)**: 69.60 kW of drawbar power needs a slip of 0.29293. The printed slip 0.293 and
#   speed 0.659 m/s themselves give 69.59 kW.
# * **Probs. 14.6(a), 14.7**: the printed $R_f + R_r$ is 107.940 kN, but the vertical balance (eq. (14.15))
#   needs $W_t + P\sin\alpha$ = 107.942 kN: the printed $R_r$ is 0.002 kN low.
# * **Prob. 14.9(a)**: the printed spring rates (353, 379 kN/m) are per tyre. Taken as axle totals
#   (as Fig. 14.7's $K_f$, $K_r$ are), they would give 1.07 and 1.35 Hz, not the printed 1.68 and
#   2.45 Hz:

# %% tags=["solution:disagreements"]
# NBVAL_CHECK_OUTPUT
wrong = ride.natural_frequencies(t, K_f=353e3, K_r=379e3)
print(f"353 and 379 kN/m as axle totals: {wrong.frequency[0]:.2f} and {wrong.frequency[1]:.2f} Hz")

# %% [markdown]
# ### The missing tyre-deflection law
#
# Probs. 14.4-14.9 compute tyre deflections from "the relation of Problem 13.3", which is in
# Chapter 13 and not available to us. Two stand-ins, both power laws
# $\delta = \delta_0\,(W/W_0)^k$:
#
# * **handbook-only law** - from the handbook table alone: at the rated load the deflection is the
#   unloaded radius less the static loaded radius, $\delta_0 = d/2 - r_{SLR}$, $W_0$ = rated load,
#   $k = 3/4$. No constant is fitted;
# * **fitted law** (the library's default) - $\delta_0$ and $k$ per tyre, fitted to the printed
#   answers of Probs. 14.6(a) and 14.9(a). This calibrates a missing input; it is not a correction of the
#   physics. Those printed answers ($TF_f$, $TF_r$ of Prob. 14.6(a); all of Prob. 14.9, which
#   follows from $K_f$, $K_r$) therefore match *by construction*: they are marked *fitted* in
#   the answers table and test nothing. Prob. 14.5(b), Prob. 14.6(b) and Prob. 14.7 are the
#   independent checks.

# %%
hb = t.with_handbook_deflection()
for tire, tire_hb in ((t.front.tire, hb.front.tire), (t.rear.tire, hb.rear.tire)):
    for law in (tire.deflection_law, tire_hb.deflection_law):
        print(
            f"{tire.name}: delta = {law.reference_deflection / mm:6.2f} mm x (W / {law.reference_load / kN:.3f} kN)^{law.exponent:.4f}"
        )

# %% [markdown]
# At the static loads the handbook law gives about 6 % less deflection, hence stiffer tyres.
# How much that moves each deflection-dependent answer is behind the button (it names the
# answers).

# %% [markdown] tags=["solution:deflection-law"]
# Here is how much each deflection-dependent answer moves (book; fitted law; handbook-only law, and
# its difference from the book):

# %% tags=["solution:deflection-law"]
# NBVAL_CHECK_OUTPUT
fit, hand = answers_by_id(), answers_by_id(deflection="handbook")
for key, a in fit.items():
    if a.is_numeric and abs(hand[key].rel_diff - a.rel_diff) > 2e-4:
        print(
            f"{key:32s} book {a.printed:>7s}  fitted {float(a.computed):8.5g}  handbook {float(hand[key].computed):8.5g} ({hand[key].rel_diff:+.2%})"
        )

# %% [markdown] tags=["solution:deflection-law"]
# The handbook-only law misses by up to 1.1 % in the motion resistances of Probs. 14.6-14.7 and by
# 2-4.5 % in Prob. 14.9 (spring rates, frequencies, speeds), far more than the printed rounding. The
# fitted law matches every answer within its rounding: by construction where it was fitted,
# and as a real check in Probs. 14.5(b), 14.6(b) and 14.7. Its two tyres need different exponents
# (0.733 and 0.750), so no single law in any units fits both tyres exactly. We conclude that the
# Chapter 13 relation differs somewhat from the rated-point law, perhaps by an inflation-pressure
# factor (the handbook law scaled by 1.046 already fits to within 0.4 %). That is a guess we
# cannot check.

# %% [markdown]
# ## All answers: book versus computed
#
# Every answer, the book's printed value beside ours, behind the button;
# `python -m tractorlib homework` prints the same table and `tests/test_homework.py`
# checks every row.
#
# **Not every match is a check.** The status column says *ok* for an independent match and
# *fitted* for a match by construction: the deflection law's two constants per tyre (above)
# were fitted to the printed Prob. 14.6(a) $TF_f$, $TF_r$ and Prob. 14.9(a) $K_f$, $K_r$, and
# the rest of Prob. 14.9 follows from those spring rates, so those rows agree because we made
# them agree. The independent checks of that calibration are Prob. 14.5(b) (the slip at a
# rear tyre load far from the fitted one), Prob. 14.6(b) (the slope) and Prob. 14.7 (four-wheel
# drive).

# %% tags=["solution:all-answers"]
# NBVAL_CHECK_OUTPUT
from tractorlib.__main__ import main

status = main(["homework"])

# %% [markdown]
# ## Exercises
#
# 1. Redo Prob. 14.6(a) in eighth gear (the same pull $P\cos\alpha$ = 30 kN). Is the engine still able to deliver the torque?
# 2. Redo Prob. 14.11(b) with the bucket lowered to 0.5 m above the rear axle. Is the turn safe now?
# 3. Redo Prob. 14.9(a) with the handbook-only deflection law. By how much do the natural frequencies
#    rise, and why do stiffer tyres matter for the road-lope speeds?
#
# <details><summary>Solutions</summary>
#
# 1. `statics.operating_point(t, 30 * kN, 8, drawbar_angle=alpha)`: status "ok", the engine needs
#    about 437 N m at about 2181 rpm (still on the governed part of its curve), 2.24 m/s.
# 2. `stability.FrontLoader(9000.0, 2.0, 0.5)`: $u_s$ is about 6.33 m/s, above 6.2 m/s. Safe,
#    but with little margin.
# 3. `ride.natural_frequencies(t.with_handbook_deflection())`: about 1.72 and 2.51 Hz (+2.1 %,
#    +2.3 %). The speeds to avoid, $v = f c$, rise in the same proportion.
#
# </details>
