"""The mistakes students make in problems 14.1--14.11, each as a *computed* wrong answer.

:func:`mistaken_answers` returns, for one variant, a read-only mapping
``answer_id -> ((value, hint), ...)``: the value a student would get by making that
mistake, in the answer's unit. A submitted value that matches one of them (within the
checking tolerance) earns its hint, which starts with the slip's name (:data:`SLIP_NAMES`:
"N vs kN", "degrees vs radians", "static vs rolling radius", "axle vs per-tyre load",
"sign of the slope", "missing cos(alpha)" ...). Four kinds:

* **wrong inputs, whole chain re-solved** (:data:`SCENARIOS`): static loaded radius where
  the rolling radius belongs (and the reverse in 14.1), axle loads (or axle totals) in the
  single-tyre relations, the drawbar angle upward or ignored, the given P cos(alpha) taken
  as P, angles in degrees used as radians, a slope's sign flipped or the slope ignored,
  one rear wheel removed instead of four;
* **a step left out** (:func:`_steps`): the CG distance from the front axle, R_o without
  subtracting h, I_o instead of I_yyt, P_s instead of P_s cos(alpha), speed without slip,
  lope speed from the radius instead of the circumference, the loader ignored, masses in
  place of weights; one tyre's share for an axle total and the reverse
  (:data:`AXLE_ANSWERS`);
* **units and signs** (:data:`UNIT_SLIPS`): N for kN, m for mm, rpm for rad/s (and the
  reverse), rad/s for Hz, degrees for radians, km/h for m/s, percent for a ratio, a sign;
* **an error carried from an earlier part** (:func:`carried_answers`): the chain
  re-solved from the student's own earlier answers.

>>> from tractorlib.homework.variants import variant
>>> wrong = mistaken_answers(variant(None))
>>> [h for v, h in wrong["14.6a.Rf"] if "single" in h][0][:50]
'axle vs per-tyre load: axle loads (or axle totals)'
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from functools import lru_cache
from types import MappingProxyType

from .. import _validate
from ..errors import InputError, PhysicalLimitError
from ..units import deg, mm, rpm
from .core import as_number
from .inputs import homework_tractor
from .solve import solve_each
from .variants import Variant

__all__ = [
    "mistaken_answers",
    "carried_answers",
    "SCENARIOS",
    "UNIT_SLIPS",
    "SLIP_NAMES",
    "AXLE_ANSWERS",
    "solve_each",
]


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


#: the slips :func:`~tractorlib.homework.checking.check` names, each hint starting with
#: its name (``"N vs kN: this looks like newtons ..."``)
SLIP_NAMES = (
    "N vs kN",
    "m vs mm",
    "W vs kW",
    "degrees vs radians",
    "rpm vs rad/s",
    "Hz vs rad/s",
    "km/h vs m/s",
    "percent vs ratio",
    "static vs rolling radius",
    "axle vs per-tyre load",
    "sign of the slope",
    "slope ignored",
    "missing cos(alpha)",
    "drawbar force upward",
    "drawbar angle ignored",
    "step left out",
    "one wheel",
    "sign",
    "carried error",
)


def _angles_in_radian_mode(i):
    """Every angle given in degrees fed to sin/cos as if it were radians."""
    r = 180 / math.pi
    return i.replace(
        drawbar_angle_deg=i.drawbar_angle_deg * r,
        slope_14_6_deg=i.slope_14_6_deg * r,
        slope_14_8_deg=i.slope_14_8_deg * r,
        theta_14_8_deg=i.theta_14_8_deg * r,
    )


def _cos_alpha_left_out(i):
    """The given pull P cos(alpha) taken as P: its vertical part P sin(alpha) then comes
    out as (P cos alpha) sin(alpha), which the library reads as a smaller angle."""
    a = i.drawbar_angle
    return i.replace(drawbar_angle_deg=math.degrees(math.atan(math.sin(a))))


#: (key, slip name, hint, which problems it concerns, how it changes (tractor, inputs))
SCENARIOS = [
    (
        "static_radius",
        "static vs rolling radius",
        "the static loaded radius used where the rolling radius (circumference / 2 pi) "
        "belongs: only Prob. 14.1 uses the static loaded radius",
        ("14.4", "14.5", "14.6", "14.7", "14.8", "14.9", "14.11"),
        lambda t, i: (
            _tyres(t, rolling_circumference=lambda y: 2 * math.pi * y.static_loaded_radius),
            i,
        ),
    ),
    (
        "rolling_radius_in_14_1",
        "static vs rolling radius",
        "the rolling radius used in Prob. 14.1: the tractor stands on its tyres while it is "
        "weighed, so Prob. 14.1 uses the static loaded radii",
        ("14.1", "14.2", "14.3"),
        lambda t, i: (_tyres(t, static_loaded_radius=lambda y: y.rolling_radius), i),
    ),
    (
        "axle_load_single_tyre",
        "axle vs per-tyre load",
        "axle loads (or axle totals) put into the single-tyre relations: the traction, "
        "deflection and cornering relations are per tyre, so divide the axle load by the "
        "number of tyres on the axle (2 front, 4 rear) and multiply the tyre's result back",
        ("14.4", "14.5", "14.6", "14.7", "14.9"),
        lambda t, i: (_single_tyre_axles(t), i),
    ),
    (
        "per_tyre_cornering",
        "axle vs per-tyre load",
        "the cornering stiffness of one tyre used for the whole axle: C_af and C_ar are "
        "axle totals (2 x front tyre, 4 x rear tyre)",
        ("14.10",),
        lambda t, i: (_single_tyre_axles(t), i),
    ),
    (
        "alpha_upward",
        "drawbar force upward",
        "the drawbar force taken as pointing upward: here it is inclined downward, so its "
        "vertical component adds to the rear axle load",
        ("14.4", "14.5", "14.6", "14.7"),
        lambda t, i: (t, i.replace(drawbar_angle_deg=-i.drawbar_angle_deg)),
    ),
    (
        "alpha_ignored",
        "drawbar angle ignored",
        "the drawbar force taken as horizontal: include its inclination alpha (the pull "
        "is P cos(alpha), the vertical part P sin(alpha))",
        ("14.4", "14.5", "14.6", "14.7"),
        lambda t, i: (t, i.replace(drawbar_angle_deg=0.0)),
    ),
    (
        "cos_alpha_left_out",
        "missing cos(alpha)",
        "the given pull is P cos(alpha), the horizontal part: the force along the drawbar "
        "is P = (P cos alpha) / cos(alpha), and its vertical part P sin(alpha) = "
        "(P cos alpha) tan(alpha)",
        ("14.6", "14.7"),
        lambda t, i: (t, _cos_alpha_left_out(i)),
    ),
    (
        "radian_mode",
        "degrees vs radians",
        "angles in degrees put into sin/cos as if they were radians (calculator in "
        "radian mode): convert, alpha[rad] = alpha[deg] x pi / 180",
        ("14.4", "14.5", "14.6", "14.7", "14.8"),
        lambda t, i: (t, _angles_in_radian_mode(i)),
    ),
    (
        "slope_sign",
        "sign of the slope",
        "the slope's sign flipped: the tractor climbs the slope, so W sin(beta) resists "
        "the motion (Prob. 14.6(b)), and in Prob. 14.8 the effective slope tilts the tractor backward",
        ("14.6", "14.8"),
        lambda t, i: (
            t,
            i.replace(slope_14_6_deg=-i.slope_14_6_deg, slope_14_8_deg=-i.slope_14_8_deg),
        ),
    ),
    (
        "slope_ignored",
        "slope ignored",
        "the slope left out: include beta in the moment arms and in the forces",
        ("14.6", "14.8"),
        lambda t, i: (t, i.replace(slope_14_6_deg=0.0, slope_14_8_deg=0.0)),
    ),
    (
        "one_wheel",
        "one wheel",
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

_SI_NOTE = " (a value made with the unit multipliers is in SI: pass x / {u})"

#: unit -> [(factor, slip name, hint)]: the value read in the wrong unit
UNIT_SLIPS = {
    "kN": [
        (1e3, "N vs kN", "this looks like newtons: the answer is asked in kN" + _SI_NOTE),
        (1e-3, "N vs kN", "this looks like MN (or kN divided once too often): give kN"),
    ],
    "mm": [(1e-3, "m vs mm", "this looks like metres: the answer is asked in mm" + _SI_NOTE)],
    "kW": [(1e3, "W vs kW", "this looks like watts: the answer is asked in kW" + _SI_NOTE)],
    "kN/m": [(1e3, "N vs kN", "this looks like N/m: the answer is asked in kN/m" + _SI_NOTE)],
    "rad/s": [
        (
            60 / (2 * math.pi),
            "rpm vs rad/s",
            "this looks like rpm: the answer is asked in rad/s (1 rpm = 2 pi / 60 rad/s)",
        ),
        (1 / deg, "degrees vs radians", "this looks like deg/s: the answer is asked in rad/s"),
    ],
    "rpm": [
        (
            rpm,
            "rpm vs rad/s",
            "this looks like rad/s: the answer is asked in rpm (1 rpm = 2 pi / 60 rad/s)",
        )
    ],
    "Hz": [
        (
            2 * math.pi,
            "Hz vs rad/s",
            "this looks like rad/s: the answer is asked in Hz (f = omega / 2 pi)",
        )
    ],
    "rad": [
        (1 / deg, "degrees vs radians", "this looks like degrees: the answer is asked in radians")
    ],
    "m/s": [(3.6, "km/h vs m/s", "this looks like km/h: the answer is asked in m/s")],
    "": [
        (
            100.0,
            "percent vs ratio",
            "this looks like a percentage: give the ratio (e.g. 0.07, not 7)",
        )
    ],
}

#: answers that are an axle's total (or one tyre's): id -> (axle, total?)
AXLE_ANSWERS = {
    **{
        f"14.6a.{q}": ("front" if q.endswith("f") else "rear", True)
        for q in ("Rf", "Rr", "TFf", "TFr", "Fr")
    },
    **{
        f"14.7.{q}": ("front" if q.endswith("f") else "rear", True)
        for q in ("Rf", "Rr", "TFf", "TFr", "Ff", "Fr")
    },
    "14.9a.Kf": ("front", False),
    "14.9a.Kr": ("rear", False),
}


def _axle_slips(v):
    """One tyre's share given for an axle total, or the axle's total for one tyre's."""
    t = v.tractor
    out = []
    for aid, (axle, total) in AXLE_ANSWERS.items():
        n = getattr(t, axle).tires
        x = float(v.answers[aid].computed)
        if total:
            out.append(
                (
                    aid,
                    x / n,
                    "axle vs per-tyre load",
                    f"this is one tyre's share: the answer is the {axle} axle's total ({n} tyres)",
                )
            )
        else:
            out.append(
                (
                    aid,
                    x * n,
                    "axle vs per-tyre load",
                    f"this is the {axle} axle's total ({n} tyres): the answer is one tyre's",
                )
            )
    return out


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
            "subtract h from Prob. 14.1",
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


def _step_name(hint):
    if "cos(alpha)" in hint:
        return "missing cos(alpha)"
    if "static loaded radius" in hint:
        return "static vs rolling radius"
    if "in rad/s" in hint:
        return "Hz vs rad/s"
    return "step left out"


@lru_cache(maxsize=64)
def _mistaken(v):
    t0 = v.tractor
    out = {}

    def add(aid, value, name, hint):
        if aid in v.answers and _num(value):
            out.setdefault(aid, []).append((float(value), f"{name}: {hint}"))

    for aid, value, hint in _steps(v):
        add(aid, value, _step_name(hint), hint)
    for aid, value, name, hint in _axle_slips(v):
        add(aid, value, name, hint)
    for _key, name, hint, problems, change in SCENARIOS:
        try:
            t, inp = change(t0, v.inputs)
            if inp != v.inputs:
                t = _keep_axles(homework_tractor(inp), t0, t)
            wrong = solve_each(t, inp)
        except (PhysicalLimitError, ValueError, ArithmeticError):
            continue
        for aid, value in wrong.items():
            if aid.rsplit(".", 1)[0].rstrip("abcdefg") in problems:
                add(aid, value, name, hint)
    for aid, ans in v.answers.items():
        if _num(ans.computed):
            for factor, name, hint in UNIT_SLIPS.get(ans.unit, []):
                add(aid, float(ans.computed) * factor, name, hint.replace("{u}", ans.unit))
            add(
                aid,
                -float(ans.computed),
                "sign",
                "the sign is flipped: check the direction you took as positive",
            )
    return MappingProxyType({k: tuple(x) for k, x in out.items()})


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


#: the earlier answers a later one is built on, and how (see :func:`carried_answers`)
CARRIED_FROM = ("14.1a.l", "14.1b.h", "14.2.Iyyt", "14.9a.f1", "14.9a.f2", "14.5b.slip")


def carried_answers(v, earlier):
    """The answers a student gets by doing every later step right from their own
    (wrong) earlier answers: id -> (value, "carried error: ...").

    The chain is re-solved from the student's l and h of 14.1 and I_yyt of 14.2 (a
    tractor with those mass properties; 14.2 from the pendulum with their h), the lope
    speeds of 14.9(b) from their natural frequencies, and the speed of 14.5(d) from
    their slip. Only earlier answers that are themselves wrong count.

    Parameters
    ----------
    v : Variant
    earlier : mapping answer id -> the student's value (in the book's units)

    >>> from tractorlib.homework.variants import variant
    >>> v = variant(None)
    >>> wrong_l = 1.1 * v.value("14.1a.l")
    >>> value, hint = carried_answers(v, {"14.1a.l": wrong_l})["14.10a.Kus"]
    >>> hint[:48]
    'carried error: this follows from your own 14.1a.'
    """
    _validate.instance("v", v, Variant, "a homework Variant (from variants.variant)")
    if not isinstance(earlier, Mapping):
        raise InputError("earlier", _validate._describe(earlier), "a mapping answer id -> value")
    own = {}
    for aid in CARRIED_FROM:
        x = as_number(earlier.get(aid))
        if x is None or not math.isfinite(x) or aid not in v.answers:
            continue
        right = float(v.answers[aid].computed)
        if abs(x - right) > 0.01 * abs(right):
            own[aid] = x
    if not own:
        return {}
    return dict(_carried(v, tuple(sorted(own.items()))))


@lru_cache(maxsize=256)
def _carried(v, own_items):
    own = dict(own_items)
    t, inp, a = v.tractor, v.inputs, v.answers
    out = {}

    def add(values, sources):
        shown = ", ".join(
            f"{s} = {own[s]:g}" + (f" {a[s].unit}" if a[s].unit else "") for s in sources
        )
        hint = (
            f"carried error: this follows from your own {shown}, which is not right -- "
            "fix that first; the step itself you did right"
        )
        for aid, value in values.items():
            if aid in a and aid not in sources and _num(value):
                out.setdefault(aid, (float(value), hint))

    mass_src = [s for s in ("14.1a.l", "14.1b.h", "14.2.Iyyt") if s in own]
    if mass_src:
        l = own.get("14.1a.l", a["14.1a.l"].computed) * mm
        h = own.get("14.1b.h", a["14.1b.h"].computed) * mm
        ro = inp.pivot_above_axle_mm * mm - h
        iyy_from_h = t.weight * ro * (inp.period_s / (2 * math.pi)) ** 2 - t.mass * ro**2
        iyy = own.get("14.2.Iyyt", iyy_from_h)
        try:
            tw = t.replace(cg_ahead=l, cg_height=h, pitch_inertia=iyy)
            later = {
                k: x
                for k, x in solve_each(tw, inp).items()
                if not k.startswith(("14.1a.", "14.1b.", "14.2."))
            }
        except (PhysicalLimitError, ValueError, ArithmeticError):
            later = {}
        if "14.1b.h" in own and "14.2.Iyyt" not in own:
            later["14.2.Iyyt"] = iyy_from_h
        add(later, mass_src)
    for k in ("f1", "f2"):
        src = f"14.9a.{k}"
        if src in own:
            add(
                {
                    f"14.9b.{axle}_{k}": own[src] * getattr(t, axle).tire.rolling_circumference
                    for axle in ("front", "rear")
                },
                [src],
            )
    if "14.5b.slip" in own:
        add(
            {"14.5d.speed": a["14.5c.axle_speed"].computed * t.r_r * (1 - own["14.5b.slip"])},
            ["14.5b.slip"],
        )
    return MappingProxyType(out)
