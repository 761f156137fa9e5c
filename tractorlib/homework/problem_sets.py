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

import re
from dataclasses import dataclass
from types import MappingProxyType

from .. import _validate as _v
from ..errors import InputError
from ..units import kN, mm
from .core import PROBLEM_NUMBERS, Statement, problem_key
from .datasheet import Given, data_sheet, fixed_data, printed, shown
from .statements import FORMATS, STATEMENTS, problem_fields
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
        "14.7": ("g", "wheelbase_mm", "p14_4", "p14_6a", "p14_7", "engine", *_CG, *_TRACTION),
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
_INPUT_WORDS = {
    "level_front_kN": ("kN", "Prob. 14.1(a) front axle load, level"),
    "level_rear_kN": ("kN", "Prob. 14.1(a) rear axle load, level"),
    "raised_height_mm": ("mm", "Prob. 14.1(b) front wheel centres above the floor"),
    "raised_rear_kN": ("kN", "Prob. 14.1(b) rear axle load, front raised"),
    "pivot_above_axle_mm": ("mm", "Prob. 14.2 pivot above the rear-axle centre"),
    "period_s": ("s", "Prob. 14.2 pendulum period"),
    "drawbar_angle_deg": ("deg", "drawbar force below the horizontal"),
    "rear_resistance_ratio": ("", "TF_r/R_r of Probs. 14.4-14.5"),
    "hitch_behind_mm": ("mm", "hitch point behind the rear-axle centre"),
    "hitch_below_mm": ("mm", "standard hitch point below the rear-axle centre"),
    "hitch_raise_mm": ("mm", "Prob. 14.5 hitch raised by"),
    "cone_index_kPa": ("kPa", "cone index of the soil"),
    "gear_14_5": ("", "Prob. 14.5 gear"),
    "pull_kN": ("kN", "Probs. 14.6-14.7 drawbar pull P cos(alpha)"),
    "gear_14_6": ("", "Probs. 14.6-14.7 gear"),
    "slope_14_6_deg": ("deg", "Prob. 14.6(b) slope climbed"),
    "front_to_rear_ratio": ("", "Prob. 14.7 G_f/G_r"),
    "slope_14_8_deg": ("deg", "Prob. 14.8 effective slope"),
    "theta_14_8_deg": ("deg", "Prob. 14.8 pitch angle when the clutch is disengaged"),
    "pitch_rate_14_8": ("rad/s", "Prob. 14.8 pitch rate then"),
    "cornering_front_kN_per_rad": ("kN/rad", "Prob. 14.10 cornering stiffness of one front tyre"),
    "cornering_rear_kN_per_rad": ("kN/rad", "Prob. 14.10 cornering stiffness of one rear tyre"),
    "turn_radius_m": ("m", "Prob. 14.11 radius of the CG's circle"),
    "turn_speed_m_s": ("m/s", "Prob. 14.11 forward speed"),
    "front_tread_m": ("m", "Prob. 14.11 front tread"),
    "rear_tread_m": ("m", "Prob. 14.11 rear tread"),
    "loader_weight_N": ("N", "Prob. 14.11(b) loader weight"),
    "bucket_load_N": ("N", "Prob. 14.11(b) load in the bucket"),
    "loader_ahead_m": ("m", "Prob. 14.11(b) loader CG ahead of the rear-axle centre"),
    "loader_above_m": ("m", "Prob. 14.11(b) loader CG above the rear-axle centre"),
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
    "p14_6a": ("pull_kN", "gear_14_6"),  # 14.7 runs as 14.6(a): level ground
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
            Given(n, printed(getattr(inp, n), FORMATS[n]), *_INPUT_WORDS.get(n, ("", n)))
            for n in names
        ]
    return out


def _carried_values(v):
    t, inp = v.tractor, v.inputs
    return {
        "weight_kN": Given(
            "weight_kN", printed(t.weight / kN, ".4f"), "kN", "tractor weight W_t (14.1)"
        ),
        "cg_ahead_mm": Given(
            "cg_ahead_mm",
            printed(t.cg_ahead / mm, ".2f"),
            "mm",
            "CG ahead of the rear axle, l (14.1)",
        ),
        "cg_height_mm": Given(
            "cg_height_mm",
            printed(t.cg_height / mm, ".2f"),
            "mm",
            "CG above the rear-axle centre, h (14.1)",
        ),
        "pitch_inertia_kg_m2": Given(
            "pitch_inertia_kg_m2",
            printed(t.pitch_inertia, ".1f"),
            "kg m^2",
            "tractor pitch inertia about its CG, I_yyt (14.2)",
        ),
        "wheel_weight_kN": Given(
            "wheel_weight_kN", printed(inp.wheel_weight_kN, ".3f"), "kN", "weight of one rear wheel"
        ),
        "wheel_inertia_kg_m2": Given(
            "wheel_inertia_kg_m2",
            printed(inp.wheel_inertia_kg_m2, ".1f"),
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
def _probs(numbers):
    """ "Prob. 14.1" or "Probs. 14.1, 14.3": problem numbers, never read as equations."""
    return ("Probs. " if len(numbers) > 1 else "Prob. ") + ", ".join(numbers)


def _carried_text(given, carried):
    if not carried:
        return None
    G = {k: shown(given[k]) for k in carried}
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
        f"**Given from {_probs(src)} (not in this set).** "
        + ("; ".join(parts)[:1].upper() + "; ".join(parts)[1:])
        + ". Use these values wherever a problem below says to use an earlier result."
    )
    return Statement("carried", text)


_ASSUME_CI = (
    "Prob. 14.4(b): the book gives the cone index only in Prob. 14.5(b); this set assumes "
    "the same soil in Prob. 14.4(b) (our assumption, not the book's)."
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
    groups = {**fixed_data(t), **_input_groups(v.inputs)}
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
    stmts = [data_sheet(given, t)]
    c = _carried_text(given, [k for k in _CARRIED if k in carried])
    if c is not None:
        stmts.append(c)
    stmts += [Statement(n, STATEMENTS[n].format(**fields)) for n in numbers]
    pattern = re.compile(r"^(14\.\d+)[a-g]?\.")
    ids = tuple(a for a in v.answers if pattern.match(a).group(1) in numbers)
    assumptions = (_ASSUME_CI,) if "14.4" in numbers else ()
    return ProblemSet(numbers, v.seed, tuple(stmts), MappingProxyType(given), ids, assumptions)
