"""Problems 14.1--14.11 stated in our own words, with every given number from a variant.

The book's wording is not reproduced; the data and the questions are. Each statement is a
template filled from :class:`~tractorlib.homework.inputs.HomeworkInputs`, so a variant
renders its own numbers. :data:`FORMATS` gives the printed precision of each input (the
variants draw their inputs on exactly that grid, so the text shows the value used).

>>> s = statement("14.6")
>>> "30 kN" in s.text and "seventh gear" in s.text
True
>>> sorted(STATEMENTS) == [f"14.{i}" for i in (1, 10, 11, 2, 3, 4, 5, 6, 7, 8, 9)]
True
"""

from __future__ import annotations

from .. import _validate as v
from ..units import mm
from .core import Statement
from .datasheet import data_sheet, fixed_data
from .variants import as_variant

__all__ = [
    "Statement",
    "statement",
    "statements",
    "vehicle",
    "problem_fields",
    "FORMATS",
    "STATEMENTS",
]

#: input field -> format spec of its printed value
FORMATS = {
    "level_front_kN": ".4f",
    "level_rear_kN": ".4f",
    "raised_height_mm": ".0f",
    "raised_rear_kN": ".4f",
    "pivot_above_axle_mm": ".0f",
    "period_s": ".3f",
    "wheel_weight_kN": ".3f",
    "wheel_inertia_kg_m2": ".1f",
    "drawbar_angle_deg": ".0f",
    "rear_resistance_ratio": ".4f",
    "hitch_behind_mm": ".0f",
    "hitch_below_mm": ".0f",
    "hitch_raise_mm": ".0f",
    "cone_index_kPa": ".0f",
    "gear_14_5": "d",
    "pull_kN": ".0f",
    "gear_14_6": "d",
    "slope_14_6_deg": ".0f",
    "front_to_rear_ratio": ".3f",
    "slope_14_8_deg": ".0f",
    "theta_14_8_deg": ".0f",
    "pitch_rate_14_8": ".1f",
    "cornering_front_kN_per_rad": ".0f",
    "cornering_rear_kN_per_rad": ".0f",
    "turn_radius_m": ".1f",
    "turn_speed_m_s": ".1f",
    "front_tread_m": ".2f",
    "rear_tread_m": ".2f",
    "loader_weight_N": ".0f",
    "bucket_load_N": ".0f",
    "loader_ahead_m": ".2f",
    "loader_above_m": ".2f",
}

_ORDINALS = "first second third fourth fifth sixth seventh eighth ninth tenth".split()


def _below_or_above(below_mm):
    """ "337 mm below" or, for a hitch raised above the axle centre, "2 mm above"."""
    text = format(abs(below_mm), ".0f")
    return f"{text} mm below" if below_mm >= 0 or text == "0" else f"{text} mm above"


def _ordinal(n):
    return _ORDINALS[n - 1] if 1 <= n <= len(_ORDINALS) else f"gear {n}"


STATEMENTS = {
    "14.1": """**Problem 14.1 -- locating the centre of gravity by weighing.** The tractor is
symmetric, so its CG lies in the longitudinal mid-plane. Use the static loaded radii of the
tyres in this problem.

(a) Standing level on scales, the tractor puts {level_rear_kN} kN on the rear axle and
{level_front_kN} kN on the front axle. The wheelbase is {wheelbase_mm} mm. How far ahead of
the rear axle is the CG (l, in mm)? `14.1a.l`

(b) The front wheel centres are then lifted to {raised_height_mm} mm above the floor of (a),
and the rear axle now carries {raised_rear_kN} kN. How high above the rear-axle centre is the
CG (h, in mm)? `14.1b.h`""",
    "14.2": """**Problem 14.2 -- pitch inertia from a pendulum test.** The tractor is hung from
a pivot by cables attached to both axles, adjusted so that it hangs level at rest. The pivot
is {pivot_above_axle_mm} mm straight above the rear-axle centre (the distance from the pivot
to the CG is not measured; use your h from Prob. 14.1). Swinging in pitch, the tractor has a mean
period of {period_s} s. Neglect the cables. Find the tractor's moment of inertia about a
transverse axis through its CG (I_yyt, kg m²). `14.2.Iyyt`""",
    "14.3": """**Problem 14.3 -- the chassis without its rear wheels.** Each of the four rear
wheels weighs {wheel_weight_kN} kN, has its CG at the wheel centre, and has a pitch moment of
inertia of {wheel_inertia_kg_m2} kg m² about its own centre (found by a pendulum test).

(a) Show that the chassis CG lies on the straight line from the rear-axle centre through the
tractor's CG, extended (theta_1c = theta_1t): answer True or False.
`14.3a.theta1c_equals_theta1t`

(b) Find the chassis weight W_c (kN) `14.3b.Wc`, the chassis CG's distance ahead of
`14.3b.h1c_cos` and above `14.3b.h1c_sin` the rear-axle centre (h_1c cos theta_1c and
h_1c sin theta_1c, mm), and the chassis pitch inertia I_yyc about its own CG (kg m²)
`14.3b.Iyyc`.""",
    "14.4": """**Problem 14.4 -- the largest pull before the front lifts.** Level ground,
steady motion. The drawbar force points {drawbar_angle_deg}° below the horizontal. For the
rear motion-resistance arm use e_r = (TF_r/R_r) r_r with TF_r/R_r = {rear_resistance_ratio}.
The hitch point is {hitch_behind_mm} mm behind and {hitch_below_mm} mm below the rear-axle
centre. Rolling radii from here on.

(a) What drawbar pull P_s cos(alpha) (kN) just lifts the front wheels (R_f = 0)?
`14.4a.Ps_cos_alpha`

(b) With the gross traction coefficient
mu_g = 0.88 (1 - e^(-0.1 B_n)) (1 - e^(-9.5 s)) + 0.0325 (eq. (14.22), single-tyre
relations) on soil of cone index {cone_index_kPa} kN/m² -- our assumption: the book names
the soil only in Prob. 14.5(b) -- can the tractor develop the tractive force that the pull
P_s cos(alpha) of (a) needs? True or False. `14.4b.traction_sufficient`""",
    "14.5": """**Problem 14.5 -- a higher hitch.** The hitch of Prob. 14.4 ({hitch_behind_mm} mm behind and
{hitch_below_mm} mm below the rear-axle centre) is raised {hitch_raise_mm} mm: it is now
{hitch_behind_mm} mm behind and {raised_where} the rear-axle centre.
Drawbar angle {drawbar_angle_deg}° downward, level ground, TF_r/R_r = {rear_resistance_ratio}.

(a) Find the new pull P_s cos(alpha) (kN) at which R_f = 0. `14.5a.Ps_cos_alpha`

(b) On firm soil of cone index {cone_index_kPa} kN/m², is there enough traction for that pull
P_s cos(alpha) (True/False) `14.5b.traction_sufficient`, and what is the drive-wheel slip?
`14.5b.slip`

(c) The full-throttle engine torque (N m, engine speed n in rpm) is T_e = 2.0 (2400 - n) from
2150 to 2400 rpm and T_e = 500 + 0.4 (2150 - n) below 2150 rpm. The engine-to-axle ratios of
the fifteen forward gears are G_r = {gears}; the drive line is {efficiency_pct}% efficient in
every gear. In {gear_14_5_word} gear (G_r = {gear_14_5_ratio}), does the engine have enough
torque (True/False)? `14.5c.torque_sufficient` Find the engine speed (rpm)
`14.5c.engine_speed` and the axle speed (rad/s) `14.5c.axle_speed`.

(d) With the slip of (b), find the forward speed (m/s). `14.5d.speed`

(e) Find the engine `14.5e.engine_power`, axle `14.5e.axle_power` and drawbar
`14.5e.drawbar_power` powers (kW).

(f) Find the tractive efficiency of the rear axle. `14.5f.tractive_efficiency`

(g) Find the power delivery efficiency. `14.5g.power_delivery_efficiency`""",
    "14.6": """**Problem 14.6 -- two-wheel-drive operating point.**

(a) Two-wheel drive, drawbar pull P cos(alpha) = {pull_kN} kN in {gear_14_6_word} gear
(G_r = {gear_14_6_ratio}) on level ground; drawbar angle {drawbar_angle_deg}° downward; the
hitch back at its Prob. 14.4 position ({hitch_behind_mm} mm behind and {hitch_below_mm} mm below the
rear-axle centre); firm soil of cone index {cone_index_kPa} kN/m² under all tyres. Motion resistance now follows TF/R = 0.9/B_n + 0.0325 + 0.5 s / sqrt(B_n) for both
axles, in e_r = (TF_r/R_r) r_r and e_f = (TF_f/R_f) r_f (an iterative solution). Find the
axle loads R_f `14.6a.Rf` and R_r `14.6a.Rr`, the motion resistances TF_f `14.6a.TFf` and
TF_r `14.6a.TFr`, the rear tractive force F_r `14.6a.Fr` (all kN), the slip `14.6a.sr` and
the forward speed (m/s) `14.6a.speed`.

(b) The same, climbing a {slope_14_6_deg}° slope: find the forward speed (m/s).
`14.6b.speed`""",
    "14.7": """**Problem 14.7 -- four-wheel drive.** Drive the front axle as well, with
G_f/G_r = {front_to_rear_ratio} in every gear; everything else as in Prob. 14.6(a)
(P cos(alpha) = {pull_kN} kN,
{gear_14_6_word} gear, {drawbar_angle_deg}°, the hitch {hitch_behind_mm} mm behind and
{hitch_below_mm} mm below the rear-axle centre, CI = {cone_index_kPa} kN/m²). Find R_f
`14.7.Rf`, R_r `14.7.Rr`, TF_f `14.7.TFf`, TF_r `14.7.TFr`, F_f `14.7.Ff`, F_r `14.7.Fr`
(kN), the front `14.7.sf` and rear `14.7.sr` slips and the forward speed (m/s)
`14.7.speed`. How would you choose G_f/G_r sensibly?""",
    "14.8": """**Problem 14.8 -- rearward overturn while freeing a stuck tractor.** No drawbar
load. The rear wheels have sunk until the tractor stands on an effective slope of
{slope_14_8_deg}°. A post chained ahead of the rear wheels holds them, and the clutch is
engaged in first gear, so the wheels cannot move or turn and the tractor pitches backward
about the rear axle. The clutch is disengaged when the pitch angle reaches {theta_14_8_deg}°;
the tractor is then pitching at {pitch_rate_14_8} rad/s. Find the pitch rate at that angle
that would just carry the tractor to static instability (rad/s) `14.8.theta_dot_s`, and say
whether the tractor is in danger of overturning (True/False). `14.8.in_danger`""",
    "14.9": """**Problem 14.9 -- ride vibration.**

(a) Estimate the vertical spring rate of one front `14.9a.Kf` and one rear `14.9a.Kr` tyre
(kN/m) at its static deflection, from the tyres' load-deflection relation. Model the tractor
as a linear two-degree-of-freedom (bounce and pitch) system and find its two natural
frequencies (Hz) `14.9a.f1` `14.9a.f2`; sketch the modes.

(b) Ignoring slip, at what forward speeds (m/s) does a once-per-revolution out-of-roundness
of the front tyre-wheel assemblies excite each natural frequency `14.9b.front_f1`
`14.9b.front_f2`, and of the rear assemblies `14.9b.rear_f1` `14.9b.rear_f2`?""",
    "14.10": """**Problem 14.10 -- handling.** One front tyre has a cornering stiffness of
{cornering_front_kN_per_rad} kN/rad and one rear tyre {cornering_rear_kN_per_rad} kN/rad.

(a) Find the understeer coefficient (rad). `14.10a.Kus`

(b) Does the tractor understeer or oversteer? `14.10b.behaviour`""",
    "14.11": """**Problem 14.11 -- sideways overturn of a tricycle tractor.** In a steady turn
the tractor's CG follows a circle of radius {turn_radius_m} m. Treat the tractor as a
tricycle type: front tread {front_tread_m} m, rear tread {rear_tread_m} m. The surface is
firm, and the tyres supply whatever side force the turn needs.

(a) At {turn_speed_m_s} m/s, what is the speed at which it would tip sideways (m/s)
`14.11a.us`, and is it in danger (True/False)? `14.11a.in_danger`

(b) A front-end loader weighing {loader_weight_N} N is fitted, with {bucket_load_N} N in the
bucket held at its highest position; the combined CG of loader and load is about
{loader_ahead_m} m ahead of and {loader_above_m} m above the rear-axle centre. In the same
turn, find the overturn speed (m/s) `14.11b.us` and say whether the tractor is in danger
(True/False). `14.11b.in_danger`""",
}


def problem_fields(variant=None):
    """The template fields of the statements: every input formatted as printed, plus the
    derived words (gear names and ratios, the raised hitch depth, the wheelbase).

    >>> problem_fields()["gear_14_6_word"]
    'seventh'
    """
    return _fields(variant)[1]


def _fields(v):
    v = as_variant(v)
    inp, t = v.inputs, v.tractor
    out = {k: format(getattr(inp, k), spec) for k, spec in FORMATS.items()}
    ratios = t.drivetrain.gear_ratios
    out.update(
        wheelbase_mm=f"{t.wheelbase / mm:.1f}",
        raised_below_mm=format(inp.hitch_below_mm - inp.hitch_raise_mm, ".0f"),
        raised_where=_below_or_above(inp.hitch_below_mm - inp.hitch_raise_mm),
        gears=", ".join(f"{r:.2f}" for r in ratios) + " (gears 1 to 15)",
        efficiency_pct=f"{100 * t.drivetrain.efficiency:.0f}",
        gear_14_5_word=_ordinal(inp.gear_14_5),
        gear_14_5_ratio=f"{ratios[inp.gear_14_5 - 1]:.2f}",
        gear_14_6_word=_ordinal(inp.gear_14_6),
        gear_14_6_ratio=f"{ratios[inp.gear_14_6 - 1]:.2f}",
    )
    return v, out


def statement(number, variant=None):
    """Problem ``number`` ("14.1" ... "14.11", or "vehicle") with a variant's numbers.

    Parameters
    ----------
    number : str
    variant : int, Variant or None -- None for the book's data

    Returns
    -------
    Statement

    Raises
    ------
    InputError
        ``number`` is not a problem of the chapter, or ``variant`` not a seed (an int),
        a Variant or None.

    >>> statement("14.12")
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: number = '14.12' is invalid: must be one of '14.1', '14.2', '14.3', '14.4', '14.5', '14.6', '14.7', '14.8', '14.9', '14.10', '14.11', 'vehicle'
    """
    order = sorted(STATEMENTS, key=lambda n: int(n.split(".")[1]))
    number = v.choice("number", number, (*order, "vehicle"))
    var, f = _fields(variant)
    if number == "vehicle":
        return vehicle(var)
    return Statement(number, STATEMENTS[number].format(**f))


def vehicle(variant=None):
    """The data sheet: the tractor's fixed data and every relation the problems use
    (tyres with section heights, static and rolling radii, the deflection law and its
    constants, B_n and the Brixius relations, the engine and the gears), shared by every
    variant.

    >>> "delta = delta_ref (W / W_ref)^k" in vehicle().text
    True
    """
    v, _ = _fields(variant)
    t = v.tractor
    given = {g.name: g for gs in fixed_data(t).values() for g in gs}
    sheet = data_sheet(given, t)
    return Statement("vehicle", sheet.text)


def statements(variant=None):
    """Every statement in problem order, the vehicle first."""
    order = sorted(STATEMENTS, key=lambda n: int(n.split(".")[1]))
    return [vehicle(variant)] + [statement(n, variant) for n in order]
