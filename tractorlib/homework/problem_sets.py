"""A self-contained problem set: any subset of problems 14.1--14.11 with every number
its problems need, stated in words and given as data.

:func:`problem_set` returns a :class:`ProblemSet`: the statements (markdown text, one per
problem, after a *data sheet*) and the structured given data (:attr:`ProblemSet.given`,
name -> :class:`Given`, the very numbers the text prints). It is what
``python -m tractorlib homework --variant SEED`` prints and what ``assign`` puts in each
student's notebook.

Self-contained means solvable by hand from the set alone:

* the data sheet gives the tyres (radii, circumference, section width, diameter, rim and
  the section height h = (d - rim)/2), the tyre load--deflection law with its constants
  (from ``tractorlib/data/tires.toml``), the mobility number B_n and the Brixius traction
  and motion-resistance relations with their constants, the engine curve, the gear
  ratios and the drive-line efficiency -- each only when a problem of the set uses it;
* a quantity an earlier problem finds (the weight, CG and pitch inertia of 14.1--14.2,
  the rear-wheel data of 14.3) is given as data when that problem is not in the set, and
  the statements say "use your answer" when it is;
* assumptions the book leaves implicit are flagged (for example the cone index of
  14.4(b), which the book gives only in 14.5(b)).

If a set still lacked an input a problem needs, :func:`problem_set` refuses it with an
:class:`~tractorlib.errors.InputError` that names the problem and the missing input
(:func:`missing_inputs` is the check).

>>> ps = problem_set("14.4-14.7", 7)
>>> ps.numbers
('14.4', '14.5', '14.6', '14.7')
>>> ps.given["cg_height_mm"].unit, "cg_height_mm" in ps.given, "level_front_kN" in ps.given
('mm', True, False)
>>> "B_n" in ps.text and "torque_sufficient" in ps.text and "1196" not in ps.text
True
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from types import MappingProxyType

from .. import _validate as _v
from ..errors import InputError
from ..units import kN, mm, rpm
from .core import PROBLEM_NUMBERS, problem_key
from .statements import FORMATS, STATEMENTS, Statement, problem_fields
from .variants import as_variant

__all__ = [
    "Given",
    "ProblemSet",
    "problem_set",
    "parse_problem_numbers",
    "missing_inputs",
    "NEEDS",
]


@dataclass(frozen=True)
class Given:
    """One given number of a problem set, exactly as the text prints it.

    Attributes
    ----------
    name : str -- a plain name (``"cg_height_mm"``), ending in its unit
    value : float or int or tuple -- the printed value (gear ratios: a tuple)
    unit : str -- ``"mm"``, ``"kN"``, ``""`` ...
    what : str -- what it is, in words
    """

    name: str
    value: object
    unit: str
    what: str

    def as_dict(self):
        return {"value": self.value, "unit": self.unit, "what": self.what}


@dataclass(frozen=True)
class ProblemSet:
    """Statements and given data of a set of problems for one variant.

    Attributes
    ----------
    numbers : tuple of str -- the problems, in order
    seed : int or None -- the variant (None: the book's data)
    statements : tuple of Statement -- the data sheet first (number ``"data"``), then any
        data carried from problems not in the set (``"carried"``), then each problem
    given : mapping name -> Given, read-only
    answer_ids : tuple of str -- the ids the set asks for, in order
    assumptions : tuple of str -- what the set assumes beyond the book's statements
    """

    numbers: tuple
    seed: int | None
    statements: tuple
    given: MappingProxyType
    answer_ids: tuple
    assumptions: tuple = ()

    @property
    def text(self):
        """The whole set as markdown (statements separated by blank lines)."""
        return "\n\n".join(s.text for s in self.statements)

    def values(self):
        """name -> value of every given (a plain dict, JSON-ready)."""
        return {k: g.value for k, g in self.given.items()}

    def as_dict(self):
        """JSON-ready: problems, seed, statements (number -> text), given, answer ids."""
        return {
            "problems": list(self.numbers),
            "variant": self.seed,
            "statements": {s.number: s.text for s in self.statements},
            "given": {k: g.as_dict() for k, g in self.given.items()},
            "answer_ids": list(self.answer_ids),
            "assumptions": list(self.assumptions),
        }

    def _repr_markdown_(self):
        return self.text

    def __str__(self):
        return self.text


# ---------------------------------------------------------------- what each problem needs
_TYRES = ("static", "rolling", "section", "deflection", "tyre_count")
_CG = ("weight_kN", "cg_ahead_mm", "cg_height_mm")
_WHEELS = ("wheel_weight_kN", "wheel_inertia_kg_m2")
_TRACTION = ("brixius", "deflection", "section", "rolling", "tyre_count")

#: problem -> the groups of given data it needs (group names are expanded by _GROUPS)
NEEDS = MappingProxyType(
    {
        "14.1": ("g", "wheelbase_mm", "static", "p14_1"),
        "14.2": ("g", "p14_2", "weight_kN", "cg_height_mm"),
        "14.3": ("g", "tyre_count", "pitch_inertia_kg_m2", *_CG, *_WHEELS),
        "14.4": ("g", "wheelbase_mm", "p14_4", *_CG, *_TRACTION),
        "14.5": ("g", "wheelbase_mm", "p14_4", "p14_5", "engine", *_CG, *_TRACTION),
        "14.6": ("g", "wheelbase_mm", "p14_4", "p14_6", "engine", *_CG, *_TRACTION),
        "14.7": ("g", "wheelbase_mm", "p14_4", "p14_6", "p14_7", "engine", *_CG, *_TRACTION),
        "14.8": ("g", "p14_8", "rolling", "pitch_inertia_kg_m2", *_CG, *_WHEELS),
        "14.9": (
            "g",
            "wheelbase_mm",
            "deflection",
            "rolling",
            "tyre_count",
            "pitch_inertia_kg_m2",
            *_CG,
        ),
        "14.10": ("g", "wheelbase_mm", "p14_10", "tyre_count", "weight_kN", "cg_ahead_mm"),
        "14.11": ("g", "wheelbase_mm", "rolling", "p14_11", *_CG),
    }
)

#: what the earlier problems find, and which problem finds it
_CARRIED = {
    "weight_kN": "14.1",
    "cg_ahead_mm": "14.1",
    "cg_height_mm": "14.1",
    "pitch_inertia_kg_m2": "14.2",
    "wheel_weight_kN": "14.3",
    "wheel_inertia_kg_m2": "14.3",
}


def parse_problem_numbers(problems=None):
    """The problem numbers of ``problems``, in order, without repeats.

    Parameters
    ----------
    problems : None, str or sequence of str -- None for all; ``"14.4-14.7"``,
        ``"14.1,14.3,14.9-14.11"``, ``"14.6"`` or a list of numbers

    >>> parse_problem_numbers("14.9-14.11,14.1")
    ('14.1', '14.9', '14.10', '14.11')
    >>> parse_problem_numbers("14.7-14.4")
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: problems = '14.7-14.4' is invalid: must be problem numbers 14.1 ... 14.11: '14.4-14.7', '14.1,14.6' (a range low to high)
    """
    if problems is None:
        return PROBLEM_NUMBERS
    valid = "problem numbers 14.1 ... 14.11: '14.4-14.7', '14.1,14.6' (a range low to high)"
    if isinstance(problems, str):
        parts = [p.strip() for p in problems.split(",")]
    elif isinstance(problems, (list, tuple)) and all(isinstance(p, str) for p in problems):
        parts = [p.strip() for p in problems]
    else:
        raise InputError("problems", _v._describe(problems), valid)
    out = set()
    for part in parts:
        m = re.fullmatch(r"(14\.\d+)(?:\s*-\s*(14\.\d+))?", part)
        if not m or any(x and x not in PROBLEM_NUMBERS for x in m.groups()):
            raise InputError("problems", problems, valid)
        lo, hi = m.group(1), m.group(2) or m.group(1)
        if problem_key(hi) < problem_key(lo):
            raise InputError("problems", problems, valid)
        out.update(
            n for n in PROBLEM_NUMBERS if problem_key(lo) <= problem_key(n) <= problem_key(hi)
        )
    if not out:
        raise InputError("problems", problems, valid)
    return tuple(sorted(out, key=problem_key))


# -------------------------------------------------------------------------- the data
def _f(x, spec):
    """``x`` rounded as ``spec`` prints it (the given value is the printed one)."""
    text = format(x, spec)
    return int(text) if spec == "d" else float(text)


def _tyre_groups(t):
    out = {}
    for axle, a in (("front", t.front), ("rear", t.rear)):
        y = a.tire
        law = y.deflection_law
        out.setdefault("tyre_count", []).append(
            Given(f"{axle}_tyres", a.tires, "", f"number of {axle} tyres ({y.name})")
        )
        out.setdefault("static", []).append(
            Given(
                f"{axle}_static_radius_mm",
                _f(y.static_loaded_radius / mm, ".1f"),
                "mm",
                f"{axle} tyre static loaded radius",
            )
        )
        out.setdefault("rolling", []).append(
            Given(
                f"{axle}_rolling_circumference_mm",
                _f(y.rolling_circumference / mm, ".1f"),
                "mm",
                f"{axle} tyre rolling circumference (rolling radius = circumference / 2 pi)",
            )
        )
        out.setdefault("section", []).extend(
            [
                Given(
                    f"{axle}_section_width_mm",
                    _f(y.section_width / mm, ".1f"),
                    "mm",
                    f"{axle} tyre section width b",
                ),
                Given(
                    f"{axle}_overall_diameter_mm",
                    _f(y.overall_diameter / mm, ".1f"),
                    "mm",
                    f"{axle} tyre overall diameter d",
                ),
                Given(
                    f"{axle}_rim_diameter_mm",
                    _f(y.rim_diameter / mm, ".1f"),
                    "mm",
                    f"{axle} rim diameter",
                ),
            ]
        )
        if law.__class__.__name__ != "PowerLawDeflection":
            continue  # the homework tyres have power laws; another law is not stated
        out.setdefault("deflection", []).extend(
            [
                Given(
                    f"{axle}_deflection_ref_mm",
                    _f(law.reference_deflection / mm, ".4f"),
                    "mm",
                    f"{axle} tyre deflection at the reference load",
                ),
                Given(
                    f"{axle}_deflection_ref_load_kN",
                    _f(law.reference_load / kN, ".4f"),
                    "kN",
                    f"{axle} tyre reference load",
                ),
                Given(
                    f"{axle}_deflection_exponent",
                    _f(law.exponent, ".5f"),
                    "",
                    f"{axle} tyre deflection-law exponent",
                ),
            ]
        )
    return out


def _fixed_groups(t):
    """Groups of the tractor's fixed data (every variant shares them)."""
    dt, eng = t.drivetrain, t.drivetrain.engine
    out = _tyre_groups(t)
    out["g"] = [Given("g_mm_s2", _f(t.gravity / mm, ".0f"), "mm/s^2", "acceleration of gravity")]
    out["wheelbase_mm"] = [Given("wheelbase_mm", _f(t.wheelbase / mm, ".1f"), "mm", "wheelbase")]
    co = t.rear.tire.coefficients
    out["brixius"] = [
        Given(f"brixius_{k}", getattr(co, k), "", f"Brixius constant {k} ({co.name} tyres)")
        for k in ("a", "k", "c", "mu0", "rho1", "rho0", "rho2")
    ]
    speeds = tuple(_f(s / rpm, ".0f") for s in eng.speeds)
    out["engine"] = [
        Given("engine_speeds_rpm", speeds, "rpm", "full-throttle engine curve: speeds"),
        Given(
            "engine_torques_Nm",
            tuple(_f(x, ".1f") for x in eng.torques),
            "N m",
            "full-throttle torque at those speeds (straight lines between them)",
        ),
        Given(
            "engine_lowest_rpm",
            _f(eng.lowest_speed / rpm, ".0f"),
            "rpm",
            "lowest speed the engine runs at under load (lugging below it stalls)",
        ),
        Given("gear_ratios", tuple(_f(r, ".2f") for r in dt.gear_ratios), "", "G_r, gears 1-15"),
        Given("driveline_efficiency", _f(dt.efficiency, ".2f"), "", "drive-line efficiency"),
    ]
    return out


_INPUT_WORDS = {
    "level_front_kN": ("kN", "14.1(a) front axle load, level"),
    "level_rear_kN": ("kN", "14.1(a) rear axle load, level"),
    "raised_height_mm": ("mm", "14.1(b) front wheel centres above the floor"),
    "raised_rear_kN": ("kN", "14.1(b) rear axle load, front raised"),
    "pivot_above_axle_mm": ("mm", "14.2 pivot above the rear-axle centre"),
    "period_s": ("s", "14.2 pendulum period"),
    "drawbar_angle_deg": ("deg", "drawbar force below the horizontal"),
    "rear_resistance_ratio": ("", "TF_r/R_r of 14.4-14.5"),
    "hitch_behind_mm": ("mm", "hitch point behind the rear-axle centre"),
    "hitch_below_mm": ("mm", "standard hitch point below the rear-axle centre"),
    "hitch_raise_mm": ("mm", "14.5 hitch raised by"),
    "cone_index_kPa": ("kPa", "cone index of the soil"),
    "gear_14_5": ("", "14.5 gear"),
    "pull_kN": ("kN", "14.6-14.7 drawbar pull P cos(alpha)"),
    "gear_14_6": ("", "14.6-14.7 gear"),
    "slope_14_6_deg": ("deg", "14.6(b) slope climbed"),
    "front_to_rear_ratio": ("", "14.7 G_f/G_r"),
    "slope_14_8_deg": ("deg", "14.8 effective slope"),
    "theta_14_8_deg": ("deg", "14.8 pitch angle when the clutch is disengaged"),
    "pitch_rate_14_8": ("rad/s", "14.8 pitch rate then"),
    "cornering_front_kN_per_rad": ("kN/rad", "14.10 cornering stiffness of one front tyre"),
    "cornering_rear_kN_per_rad": ("kN/rad", "14.10 cornering stiffness of one rear tyre"),
    "turn_radius_m": ("m", "14.11 radius of the CG's circle"),
    "turn_speed_m_s": ("m/s", "14.11 forward speed"),
    "front_tread_m": ("m", "14.11 front tread"),
    "rear_tread_m": ("m", "14.11 rear tread"),
    "loader_weight_N": ("N", "14.11(b) loader weight"),
    "bucket_load_N": ("N", "14.11(b) load in the bucket"),
    "loader_ahead_m": ("m", "14.11(b) loader CG ahead of the rear-axle centre"),
    "loader_above_m": ("m", "14.11(b) loader CG above the rear-axle centre"),
}

_PROBLEM_INPUTS = {
    "p14_1": ("level_front_kN", "level_rear_kN", "raised_height_mm", "raised_rear_kN"),
    "p14_2": ("pivot_above_axle_mm", "period_s"),
    "p14_4": (
        "drawbar_angle_deg",
        "rear_resistance_ratio",
        "hitch_behind_mm",
        "hitch_below_mm",
        "cone_index_kPa",
    ),
    "p14_5": ("hitch_raise_mm", "gear_14_5"),
    "p14_6": ("pull_kN", "gear_14_6", "slope_14_6_deg"),
    "p14_7": ("front_to_rear_ratio",),
    "p14_8": ("slope_14_8_deg", "theta_14_8_deg", "pitch_rate_14_8"),
    "p14_10": ("cornering_front_kN_per_rad", "cornering_rear_kN_per_rad"),
    "p14_11": (
        "turn_radius_m",
        "turn_speed_m_s",
        "front_tread_m",
        "rear_tread_m",
        "loader_weight_N",
        "bucket_load_N",
        "loader_ahead_m",
        "loader_above_m",
    ),
}


def _input_groups(inp):
    out = {}
    for group, names in _PROBLEM_INPUTS.items():
        out[group] = [
            Given(n, _f(getattr(inp, n), FORMATS[n]), *_INPUT_WORDS.get(n, ("", n))) for n in names
        ]
    return out


def _carried_values(v):
    t, inp = v.tractor, v.inputs
    return {
        "weight_kN": Given(
            "weight_kN", _f(t.weight / kN, ".4f"), "kN", "tractor weight W_t (14.1)"
        ),
        "cg_ahead_mm": Given(
            "cg_ahead_mm", _f(t.cg_ahead / mm, ".2f"), "mm", "CG ahead of the rear axle, l (14.1)"
        ),
        "cg_height_mm": Given(
            "cg_height_mm",
            _f(t.cg_height / mm, ".2f"),
            "mm",
            "CG above the rear-axle centre, h (14.1)",
        ),
        "pitch_inertia_kg_m2": Given(
            "pitch_inertia_kg_m2",
            _f(t.pitch_inertia, ".1f"),
            "kg m^2",
            "tractor pitch inertia about its CG, I_yyt (14.2)",
        ),
        "wheel_weight_kN": Given(
            "wheel_weight_kN", _f(inp.wheel_weight_kN, ".3f"), "kN", "weight of one rear wheel"
        ),
        "wheel_inertia_kg_m2": Given(
            "wheel_inertia_kg_m2",
            _f(inp.wheel_inertia_kg_m2, ".1f"),
            "kg m^2",
            "pitch inertia of one rear wheel about its centre",
        ),
    }


def missing_inputs(numbers, given):
    """Which problem lacks which input: a list of ``(problem, input name)``.

    Parameters
    ----------
    numbers : sequence of str -- problem numbers
    given : mapping -- the set's given data (name -> Given or value)

    >>> missing_inputs(["14.10"], {"g_mm_s2": 9806})[:2]
    [('14.10', 'wheelbase_mm'), ('14.10', 'cornering_front_kN_per_rad')]
    """
    groups = _GROUP_NAMES
    numbers = tuple(numbers)
    out = []
    for n in numbers:
        for need in NEEDS[_v.choice("numbers", n, PROBLEM_NUMBERS)]:
            for name in groups.get(need, (need,)):
                if name not in given and not _found_in_set(name, n, numbers):
                    out.append((n, name))
    return list(dict.fromkeys(out))


def _found_in_set(name, number, numbers):
    """A quantity an earlier problem of the set finds (the student's own answer there)."""
    src = _CARRIED.get(name)
    return src is not None and src != number and src in numbers


_GROUP_NAMES = {
    "tyre_count": ("front_tyres", "rear_tyres"),
    "static": ("front_static_radius_mm", "rear_static_radius_mm"),
    "rolling": ("front_rolling_circumference_mm", "rear_rolling_circumference_mm"),
    "section": tuple(
        f"{a}_{k}_mm"
        for a in ("front", "rear")
        for k in ("section_width", "overall_diameter", "rim_diameter")
    ),
    "deflection": tuple(
        f"{a}_{k}"
        for a in ("front", "rear")
        for k in ("deflection_ref_mm", "deflection_ref_load_kN", "deflection_exponent")
    ),
    "g": ("g_mm_s2",),
    "brixius": tuple(f"brixius_{k}" for k in ("a", "k", "c", "mu0", "rho1", "rho0", "rho2")),
    "engine": (
        "engine_speeds_rpm",
        "engine_torques_Nm",
        "engine_lowest_rpm",
        "gear_ratios",
        "driveline_efficiency",
    ),
    **_PROBLEM_INPUTS,
}


# ---------------------------------------------------------------------------- the text
def _fmt(g):
    if isinstance(g.value, tuple):
        return ", ".join(format(x, "g") for x in g.value)
    return format(g.value, "g") if not isinstance(g.value, int) else str(g.value)


def _data_sheet(groups, given, t):
    """The data sheet: every fixed datum and relation the set's problems need."""
    G = {k: _fmt(g) for k, g in given.items()}
    lines = [
        f"**Data sheet.** The homework tractor: two {t.front.tire.name} tyres in front, four "
        f"{t.rear.tire.name} (duals) at the rear, radial, 138 kPa. Take g = {G['g_mm_s2']} "
        "mm/s². The traction, motion-resistance and deflection relations are for ONE tyre: "
        "divide an axle's load by its number of tyres, and multiply the tyre's forces back."
    ]
    if "wheelbase_mm" in given:
        lines.append(f"- Wheelbase L = {G['wheelbase_mm']} mm.")
    if "front_static_radius_mm" in given:
        lines.append(
            f"- Static loaded radius (front / rear): {G['front_static_radius_mm']} / "
            f"{G['rear_static_radius_mm']} mm -- used in 14.1 only (the tractor stands on "
            "its tyres while it is weighed)."
        )
    if "front_rolling_circumference_mm" in given:
        rf = given["front_rolling_circumference_mm"].value / (2 * math.pi)
        rr = given["rear_rolling_circumference_mm"].value / (2 * math.pi)
        lines.append(
            f"- Rolling circumference (front / rear): {G['front_rolling_circumference_mm']} / "
            f"{G['rear_rolling_circumference_mm']} mm; rolling radius r = circumference / 2 pi "
            f"= {rf:.2f} / {rr:.2f} mm, used in every problem after 14.1."
        )
    if "front_section_width_mm" in given:
        hf = (given["front_overall_diameter_mm"].value - given["front_rim_diameter_mm"].value) / 2
        hr = (given["rear_overall_diameter_mm"].value - given["rear_rim_diameter_mm"].value) / 2
        lines.append(
            f"- Section width b: {G['front_section_width_mm']} / {G['rear_section_width_mm']} "
            f"mm; overall diameter d: {G['front_overall_diameter_mm']} / "
            f"{G['rear_overall_diameter_mm']} mm; rim diameter: {G['front_rim_diameter_mm']} / "
            f"{G['rear_rim_diameter_mm']} mm; section height h = (d - rim)/2 = {hf:g} / {hr:g} mm."
        )
    if "front_deflection_ref_mm" in given:
        lines.append(
            "- Tyre deflection under a load W on one tyre: delta = delta_ref (W / W_ref)^k, "
            f"with delta_ref = {G['front_deflection_ref_mm']} / {G['rear_deflection_ref_mm']} "
            f"mm at W_ref = {G['front_deflection_ref_load_kN']} kN and k = "
            f"{G['front_deflection_exponent']} / {G['rear_deflection_exponent']} (front / "
            "rear; a power law fitted to the book's answers, which stands in for the "
            "relation of Problem 13.3). Its vertical spring rate is dW/d(delta) = "
            "W / (k delta)."
        )
    if "brixius_a" in given:
        b = {k: G[f"brixius_{k}"] for k in ("a", "k", "c", "mu0", "rho1", "rho0", "rho2")}
        lines.append(
            "- Mobility number of one tyre (Brixius): B_n = (CI b d / W) (1 + 5 delta/h) / "
            "(1 + 3 b/d), with CI the cone index, W the load on that tyre, delta its "
            "deflection and h its section height."
        )
        lines.append(
            f"- Gross traction ratio F/R = {b['a']} (1 - e^(-{b['k']} B_n)) (1 - e^(-{b['c']} s))"
            f" + {b['mu0']}; its largest value (s -> 1 and beyond) {b['a']} (1 - e^(-{b['k']} "
            f"B_n)) + {b['mu0']}. Motion resistance ratio TF/R = {b['rho1']}/B_n + "
            f"{b['rho0']} + {b['rho2']} s / sqrt(B_n) (unless a problem fixes TF_r/R_r). The "
            "arm of the motion resistance is e = (TF/R) r."
        )
    if "engine_speeds_rpm" in given:
        s, q = given["engine_speeds_rpm"].value, given["engine_torques_Nm"].value
        pts = "; ".join(f"{a:g} rpm: {b:g} N m" for a, b in zip(s, q))
        lines.append(
            f"- Full-throttle engine torque, straight lines between ({pts}); under load the "
            f"engine lugs down no lower than {G['engine_lowest_rpm']} rpm, so the largest "
            "torque it can give while running is the torque there. Engine-to-axle gear "
            f"ratios G_r (gears 1 to 15): {G['gear_ratios']}; drive-line efficiency "
            f"{G['driveline_efficiency']} in every gear."
        )
    return Statement("data", "\n".join(lines))


def _carried_text(given, carried):
    if not carried:
        return None
    G = {k: _fmt(given[k]) for k in carried}
    parts = []
    if "weight_kN" in carried:
        parts.append(f"the tractor weighs W_t = {G['weight_kN']} kN")
    if "cg_ahead_mm" in carried:
        parts.append(f"its CG is l = {G['cg_ahead_mm']} mm ahead of the rear-axle centre")
    if "cg_height_mm" in carried:
        parts.append(f"h = {G['cg_height_mm']} mm above it")
    if "pitch_inertia_kg_m2" in carried:
        parts.append(
            f"its pitch moment of inertia about the CG is I_yyt = {G['pitch_inertia_kg_m2']} kg m²"
        )
    if "wheel_weight_kN" in carried:
        parts.append(
            f"each of the four rear wheels weighs {G['wheel_weight_kN']} kN with its CG at "
            f"the wheel centre and a pitch inertia of {G['wheel_inertia_kg_m2']} kg m² about "
            "it"
        )
    src = sorted({_CARRIED[k] for k in carried}, key=problem_key)
    text = (
        f"**Given from {', '.join(src)} (not in this set).** "
        + ("; ".join(parts)[:1].upper() + "; ".join(parts)[1:])
        + ". Use these values wherever a problem below says to use an earlier result."
    )
    return Statement("carried", text)


_ASSUME_CI = (
    "14.4(b): the book gives the cone index only in 14.5(b); this set assumes the same "
    "soil in 14.4(b)."
)


def problem_set(problems=None, variant=None):
    """The statements and given data of ``problems`` for one variant.

    Parameters
    ----------
    problems : None, str or sequence of str -- see :func:`parse_problem_numbers`
    variant : int, Variant or None -- the variant's seed; None for the book's data

    Returns
    -------
    ProblemSet

    Raises
    ------
    InputError
        ``problems`` is not a set of problem numbers, ``variant`` not a seed, or the set
        would not be self-contained (names each problem and the input it lacks).

    >>> print(problem_set("14.10").statements[-1].text.splitlines()[0])
    **Problem 14.10 -- handling.** One front tyre has a cornering stiffness of
    """
    numbers = parse_problem_numbers(problems)
    v = as_variant(variant)
    t = v.tractor
    groups = {**_fixed_groups(t), **_input_groups(v.inputs)}
    carried_all = _carried_values(v)
    given = {}
    carried = []
    for n in numbers:
        for need in NEEDS[n]:
            if need in carried_all:
                if _found_in_set(need, n, numbers):
                    continue
                given.setdefault(need, carried_all[need])
                if _CARRIED[need] != n and need not in carried:
                    carried.append(need)
                continue
            for g in groups.get(need, ()):
                given.setdefault(g.name, g)
    lacking = missing_inputs(numbers, given)
    if lacking:
        raise InputError(
            "problems",
            ",".join(numbers),
            "a set every problem of which has its inputs; missing: "
            + "; ".join(f"{p} needs {name}" for p, name in lacking),
        )
    fields = problem_fields(v)
    stmts = [_data_sheet(groups, given, t)]
    c = _carried_text(given, [k for k in _CARRIED if k in carried])
    if c is not None:
        stmts.append(c)
    stmts += [Statement(n, STATEMENTS[n].format(**fields)) for n in numbers]
    pattern = re.compile(r"^(14\.\d+)[a-g]?\.")
    ids = tuple(a for a in v.answers if pattern.match(a).group(1) in numbers)
    assumptions = (_ASSUME_CI,) if "14.4" in numbers else ()
    return ProblemSet(numbers, v.seed, tuple(stmts), MappingProxyType(given), ids, assumptions)
