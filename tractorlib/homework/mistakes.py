"""The mistakes students make in problems 14.1--14.11, each as a *computed* wrong answer.

:func:`mistaken_answers` returns, for one variant, ``answer_id -> [(value, hint), ...]``:
the value a student would get by making that mistake, in the answer's unit. A submitted
value that matches one of them (within the checking tolerance) earns its hint. Three kinds:

* **wrong inputs, whole chain re-solved** (:data:`SCENARIOS`): static loaded radius where
  the rolling radius belongs (and the reverse in 14.1), axle loads (or axle totals) in the
  single-tyre relations, the drawbar angle upward or ignored, a slope's sign flipped or the
  slope ignored, one rear wheel removed instead of four;
* **a step left out** (:func:`_steps`): the CG distance from the front axle, R_o without
  subtracting h, I_o instead of I_yyt, P_s instead of P_s cos(alpha), speed without slip,
  lope speed from the radius instead of the circumference, the loader ignored, masses in
  place of weights;
* **units and signs** (:data:`UNIT_SLIPS`): N for kN, m for mm, rpm for rad/s (and the
  reverse), rad/s for Hz, degrees for radians, km/h for m/s, percent for a ratio, a sign.

>>> from tractorlib.homework.variants import variant
>>> wrong = mistaken_answers(variant(None))
>>> [h for v, h in wrong["14.6a.Rf"] if "single" in h][0][:40]
'axle loads (or axle totals) put into the'
"""

from __future__ import annotations

import dataclasses
import math
from functools import lru_cache

from .. import _validate
from ..errors import PhysicalLimitError
from ..units import deg, mm, rpm
from .inputs import homework_tractor
from .solve import solve_each
from .variants import Variant

__all__ = ["mistaken_answers", "SCENARIOS", "UNIT_SLIPS", "solve_each"]


def _tyres(t, **changes):
    """A copy of tractor ``t`` with the same change made to both tyres."""

    def one(axle):
        tire = axle.tire
        ch = {k: f(tire) for k, f in changes.items()}
        return dataclasses.replace(axle, tire=dataclasses.replace(tire, **ch))

    return t.replace(front=one(t.front), rear=one(t.rear))


def _single_tyre_axles(t):
    """Each axle as one tyre carrying the whole axle load (and the axle's stiffness)."""

    def one(axle):
        tire = axle.tire
        c = tire.cornering_stiffness
        return dataclasses.replace(
            axle, tires=1, tire=dataclasses.replace(tire, cornering_stiffness=c)
        )

    return t.replace(front=one(t.front), rear=one(t.rear))


#: (name, hint, which problems it concerns, how it changes (tractor, inputs))
SCENARIOS = [
    (
        "static_radius",
        "the static loaded radius used where the rolling radius (circumference / 2 pi) "
        "belongs: only 14.1 uses the static loaded radius",
        ("14.4", "14.5", "14.6", "14.7", "14.8", "14.9", "14.11"),
        lambda t, i: (
            _tyres(t, rolling_circumference=lambda y: 2 * math.pi * y.static_loaded_radius),
            i,
        ),
    ),
    (
        "rolling_radius_in_14_1",
        "the rolling radius used in 14.1: the tractor stands on its tyres while it is "
        "weighed, so 14.1 uses the static loaded radii",
        ("14.1", "14.2", "14.3"),
        lambda t, i: (_tyres(t, static_loaded_radius=lambda y: y.rolling_radius), i),
    ),
    (
        "axle_load_single_tyre",
        "axle loads (or axle totals) put into the single-tyre relations: the traction, "
        "deflection and cornering relations are per tyre, so divide the axle load by the "
        "number of tyres on the axle (2 front, 4 rear) and multiply the tyre's result back",
        ("14.4", "14.5", "14.6", "14.7", "14.9"),
        lambda t, i: (_single_tyre_axles(t), i),
    ),
    (
        "per_tyre_cornering",
        "the cornering stiffness of one tyre used for the whole axle: C_af and C_ar are "
        "axle totals (2 x front tyre, 4 x rear tyre)",
        ("14.10",),
        lambda t, i: (_single_tyre_axles(t), i),
    ),
    (
        "alpha_upward",
        "the drawbar force taken as pointing upward: here it is inclined downward, so its "
        "vertical component adds to the rear axle load",
        ("14.4", "14.5", "14.6", "14.7"),
        lambda t, i: (t, i.replace(drawbar_angle_deg=-i.drawbar_angle_deg)),
    ),
    (
        "alpha_ignored",
        "the drawbar force taken as horizontal: include its inclination alpha (the pull "
        "is P cos(alpha), the vertical part P sin(alpha))",
        ("14.4", "14.5", "14.6", "14.7"),
        lambda t, i: (t, i.replace(drawbar_angle_deg=0.0)),
    ),
    (
        "slope_sign",
        "the slope's sign flipped: the tractor climbs the slope, so W sin(beta) resists "
        "the motion (14.6b), and in 14.8 the effective slope tilts the tractor backward",
        ("14.6", "14.8"),
        lambda t, i: (
            t,
            i.replace(slope_14_6_deg=-i.slope_14_6_deg, slope_14_8_deg=-i.slope_14_8_deg),
        ),
    ),
    (
        "slope_ignored",
        "the slope left out: include beta in the moment arms and in the forces",
        ("14.6", "14.8"),
        lambda t, i: (t, i.replace(slope_14_6_deg=0.0, slope_14_8_deg=0.0)),
    ),
    (
        "one_wheel",
        "only one rear wheel removed: the chassis is the tractor less all four rear wheels",
        ("14.3",),
        lambda t, i: (
            t,
            i.replace(
                wheel_weight_kN=i.wheel_weight_kN / 4, wheel_inertia_kg_m2=i.wheel_inertia_kg_m2 / 4
            ),
        ),
    ),
]


#: unit -> [(factor, hint)]: the value read in the wrong unit
UNIT_SLIPS = {
    "kN": [
        (1e3, "this looks like newtons: the answer is asked in kN"),
        (1e-3, "this looks like MN (or kN divided once too often): give kN"),
    ],
    "mm": [(1e-3, "this looks like metres: the answer is asked in mm")],
    "kW": [(1e3, "this looks like watts: the answer is asked in kW")],
    "kN/m": [(1e3, "this looks like N/m: the answer is asked in kN/m")],
    "rad/s": [
        (
            60 / (2 * math.pi),
            "this looks like rpm: the answer is asked in rad/s (1 rpm = 2 pi / 60 rad/s)",
        )
    ],
    "rpm": [(rpm, "this looks like rad/s: the answer is asked in rpm (1 rpm = 2 pi / 60 rad/s)")],
    "Hz": [(2 * math.pi, "this looks like rad/s: the answer is asked in Hz (f = omega / 2 pi)")],
    "rad": [(1 / deg, "this looks like degrees: the answer is asked in radians")],
    "m/s": [(3.6, "this looks like km/h: the answer is asked in m/s")],
    "": [(100.0, "this looks like a percentage: give the ratio (e.g. 0.07, not 7)")],
}


def _num(x):
    return not isinstance(x, (bool, str)) and math.isfinite(float(x))


def _steps(v):
    """Mistaken values from a step left out: (answer_id, value, hint)."""
    inp, t = v.inputs, v.tractor
    a = {k: x.computed for k, x in v.answers.items()}
    cos_a = math.cos(inp.drawbar_angle)
    out = [
        (
            "14.1a.l",
            t.wheelbase / mm - a["14.1a.l"],
            "this is the CG distance from the FRONT axle: l is measured ahead of the rear axle",
        ),
    ]
    d = dict(t.derivation)
    h, mass = d["cg_height"], t.mass
    ro = inp.pivot_above_axle_mm * mm
    iyy = a["14.2.Iyyt"]
    i_o = iyy + mass * (ro - h) ** 2
    out += [
        (
            "14.2.Iyyt",
            i_o,
            "this is I_o about the pivot: subtract m_t R_o^2 (eq. 14.62) to "
            "get the inertia about the CG",
        ),
        (
            "14.2.Iyyt",
            t.weight * ro * (inp.period_s / (2 * math.pi)) ** 2 - mass * ro**2,
            "R_o taken as the pivot height above the axle: R_o is measured to the CG, so "
            "subtract h from 14.1",
        ),
    ]
    for pid in ("14.4a.Ps_cos_alpha", "14.5a.Ps_cos_alpha"):
        out.append(
            (pid, a[pid] / cos_a, "this is P_s: the question asks for the pull P_s cos(alpha)")
        )
    out.append(
        (
            "14.5e.drawbar_power",
            a["14.5e.drawbar_power"] / cos_a,
            "drawbar power is the horizontal pull P cos(alpha) times the speed",
        )
    )
    out.append(
        (
            "14.5d.speed",
            a["14.5c.axle_speed"] * t.r_r,
            "slip left out: v = r_r (axle speed) (1 - s)",
        )
    )
    out.append(
        (
            "14.5d.speed",
            a["14.5c.axle_speed"] * t.rear.tire.static_loaded_radius * (1 - a["14.5b.slip"]),
            "the static loaded radius used: the speed uses the rolling radius",
        )
    )
    for axle, tire in (("front", t.front.tire), ("rear", t.rear.tire)):
        for k, f in (("f1", "14.9a.f1"), ("f2", "14.9a.f2")):
            aid = f"14.9b.{axle}_{k}"
            out.append(
                (
                    aid,
                    a[f] * tire.rolling_radius,
                    "the radius used: one revolution covers the rolling circumference, "
                    "v = f x circumference",
                )
            )
            out.append(
                (
                    aid,
                    a[f] * 2 * math.pi * tire.static_loaded_radius,
                    "the static loaded radius used: v = f x rolling circumference",
                )
            )
            out.append(
                (
                    aid,
                    a[f] * 2 * math.pi * tire.rolling_circumference,
                    "the frequency in rad/s used: v = f (in Hz) x circumference",
                )
            )
    out.append(
        (
            "14.10a.Kus",
            a["14.10a.Kus"] / t.gravity,
            "masses used where the axle weights W_f, W_r belong (eq. 14.52)",
        )
    )
    out.append(
        (
            "14.11b.us",
            a["14.11a.us"],
            "the loader left out: add the loader and its load to the tractor's CG",
        )
    )
    return out


@lru_cache(maxsize=64)
def _mistaken(v):
    t0 = v.tractor
    out = {}

    def add(aid, value, hint):
        if aid in v.answers and _num(value):
            out.setdefault(aid, []).append((float(value), hint))

    for aid, value, hint in _steps(v):
        add(aid, value, hint)
    for _name, hint, problems, change in SCENARIOS:
        try:
            t, inp = change(t0, v.inputs)
            if inp != v.inputs:
                t = _keep_axles(homework_tractor(inp), t0, t)
            wrong = solve_each(t, inp)
        except (PhysicalLimitError, ValueError, ArithmeticError):
            continue
        for aid, value in wrong.items():
            if aid.rsplit(".", 1)[0].rstrip("abcdefg") in problems:
                add(aid, value, hint)
    for aid, ans in v.answers.items():
        if _num(ans.computed):
            for factor, hint in UNIT_SLIPS.get(ans.unit, []):
                add(aid, float(ans.computed) * factor, hint)
            add(
                aid,
                -float(ans.computed),
                "the sign is flipped: check the direction you took as positive",
            )
    return out


def _keep_axles(built, t0, t):
    """A tractor built from changed inputs, with any tyre change of ``t`` kept."""
    if t.front == t0.front and t.rear == t0.rear:
        return built
    return built.replace(front=t.front, rear=t.rear)


def mistaken_answers(v):
    """answer_id -> [(mistaken value, hint), ...] for the variant ``v`` (cached).

    Parameters
    ----------
    v : tractorlib.homework.variants.Variant
        The variant (from :func:`~tractorlib.homework.variants.variant`).
    """
    _validate.instance("v", v, Variant, "a homework Variant (from variants.variant)")
    return _mistaken(v)
