"""Check a student's answer: right, close, or wrong with a hint naming the likely mistake.

Tolerance rule, for a numeric answer with computed value ``x`` (in the book's unit):

* **correct** if ``|value - x| <= max(1 % of |x|, half a unit in the last digit the book
  prints for that answer)``; for the book's own data the printed value is always accepted
  too (it is within 0.05 % of ``x``);
* **close** if not correct but within 3 % of ``x`` (rounding of intermediates, usually);
* otherwise **wrong**; if the value matches a computed mistake of
  :mod:`~tractorlib.homework.mistakes` (within the same tolerance) the hint names it,
  starting with the slip's name ("N vs kN: ...", "static vs rolling radius: ...", every
  match when several fit); with the student's earlier answers (``earlier=``, or a
  :class:`Session`'s own record) a value that follows from a wrong earlier answer is
  named "carried error: ..." and the earlier answer is quoted; a wrong value that fits no
  known mistake gets how far off it is -- high or low and by what factor -- and where to
  look again (:data:`METHODS`). A close value says high or low too.

Units: ``check`` takes the number in the unit the answer is asked in (``1196.5`` for an
answer in mm). It does NOT take values made with the library's unit multipliers:
``1196.5 * mm`` is 1.1965 (SI, metres) and is marked wrong with the hint
"m vs mm: ... pass x / mm" -- an SI value cannot be told apart from a student's own slip
into metres, and accepting it silently would hide that slip.

A qualitative answer (a verdict) is a bool (``True``/``False`` or "yes"/"no") or a word
("understeer"); it must equal the computed one. ``...`` (the notebook's placeholder) or
``None`` gives "no answer yet" and no error.

What a student types is never a traceback: a numeric answer must be a real number (an
``int``, ``float`` or numpy number), and anything else -- text such as ``"abc"`` or even
``"34.18"`` (the library takes no numbers as text), a bool, a list, a complex number,
NaN or inf -- is marked wrong with a message that names the answer and what to give.
Only the *caller's* mistakes raise :class:`~tractorlib.errors.InputError`: an answer id
that does not exist (:class:`~tractorlib.homework.core.UnknownAnswerId`, one line with
the nearest ids -- and in Jupyter exactly that line, no traceback: a mistyped id stops the
cell like any error, so Run All does not carry on past it), a variant that is not a seed.

>>> r = check("14.6a.Rf", 34.18)
>>> r.correct, r.close
(True, False)
>>> check("14.6a.Rf", 34178.0).hint
'N vs kN: this looks like newtons: the answer is asked in kN (a value made with the unit multipliers is in SI: pass x / kN)'
>>> print(check("14.6a.Rf", 37.6).message)
14.6a.Rf: not right -- 10 % too high (1.1 x the answer); recheck: iterate: axle loads from the moment balance with the motion-resistance arms e = (TF/R) r (eqs 14.15-14.19), B_n per tyre, then TF, F and the slip
>>> check("14.10b.behaviour", "oversteer").correct
False
>>> print(check("14.6a.Rf", ...).message)
14.6a.Rf: no answer yet
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from .. import _validate as _v
from ..errors import InputError
from ..traction import RADIAL
from .core import Answer, CheckResult, as_number, as_verdict, find_answer
from .mistakes import carried_answers, mistaken_answers
from .statements import statement
from .variants import as_variant, variant

__all__ = [
    "CheckResult",
    "check",
    "session",
    "Session",
    "seed_for",
    "tolerance",
    "REL_TOL",
    "CLOSE_TOL",
    "RECORD_ENV",
    "check_student",
    "check_assignment",
    "how_far",
    "METHODS",
]

#: relative tolerance of a correct answer
REL_TOL = 0.01
#: relative distance still called "close"
CLOSE_TOL = 0.03
#: environment variable naming a JSON-lines file that records every check (grading)
RECORD_ENV = "TRACTORLIB_HOMEWORK_RECORD"


def tolerance(answer, value):
    """Absolute tolerance for a correct answer around ``value`` (see the module notes).

    Parameters
    ----------
    answer : tractorlib.homework.Answer
        The printed answer (its rounding sets the absolute part).
    value : float
        The value the tolerance is centred on, in the answer's unit.
    """
    _v.instance("answer", answer, Answer, "a homework Answer")
    value = _v.finite("value", value, scalar=True)
    digits = answer.abs_tol if answer.is_numeric else 0.0
    return max(REL_TOL * abs(value), digits)


def _what_was_given(value):
    if isinstance(value, (str, bytes)):
        return f"the text {value!r}"
    if isinstance(value, (bool, np.bool_)):
        return f"{bool(value)} (a yes/no)"
    return f"a {type(value).__name__}"


# the ceiling of eq. 14.22 (s -> 1), written from the tyre model's own coefficients
_TRACTION_HINT = (
    "compare the mu_g the pull needs (F_r / R_r with R_f = 0) with the largest the tyres "
    f"can give, {RADIAL.a:g} (1 - exp(-{RADIAL.k:g} B_n)) + {RADIAL.mu0:g}"
)
_VERDICT_HINTS = {
    "14.3a.theta1c_equals_theta1t": "the rear wheels' CG is on the axle, so removing them "
    "moves the CG along the line through the axle centre",
    "14.4b.traction_sufficient": _TRACTION_HINT,
    "14.5b.traction_sufficient": _TRACTION_HINT,
    "14.5c.torque_sufficient": "find the engine torque the axle torque needs "
    "(T_e = F_r r_r / (G_r eta), eq. 14.23) and compare it with the largest torque the "
    "engine gives while running: the curve's torque at its lowest running speed (data sheet)",
    "14.8.in_danger": "compare the pitch rate at release with the rate of eq. 14.29 that "
    "just reaches the static-instability angle",
    "14.11a.in_danger": "compare the forward speed with the overturn speed of eq. 14.56",
    "14.11b.in_danger": "compare the forward speed with the overturn speed of the tractor "
    "WITH the loader (CG higher and further forward)",
    "14.10b.behaviour": "the sign of K_us decides: positive understeer, negative oversteer",
}


def _check(v, answer_id, value, earlier=None):
    ans = find_answer(v.answers, answer_id)
    if value is Ellipsis or value is None:
        return CheckResult(answer_id, None, None, message=f"{answer_id}: no answer yet")
    expected = ans.computed
    if isinstance(expected, (bool, str)):
        got = as_verdict(value, expected)
        if got is None:
            word = "True or False" if isinstance(expected, bool) else "a word such as 'understeer'"
            return CheckResult(answer_id, value, False, message=f"{answer_id}: give {word}")
        ok = got == expected
        hint = None if ok else _VERDICT_HINTS.get(answer_id)
        msg = f"{answer_id}: " + (
            "correct" if ok else "not right" + (f"; hint: {hint}" if hint else "")
        )
        return CheckResult(answer_id, value, ok, message=msg, hint=hint)
    x = as_number(value)
    unit = f" {ans.unit}" if ans.unit else ""
    if x is None:
        return CheckResult(
            answer_id,
            value,
            False,
            message=f"{answer_id}: give a number in {ans.unit or '(no unit)'}, "
            f"not {_what_was_given(value)}",
        )
    if not math.isfinite(x):
        return CheckResult(
            answer_id, value, False, message=f"{answer_id}: {x} is not a finite number"
        )
    target = float(expected)
    ok = abs(x - target) <= tolerance(ans, target) * (1 + 1e-9)
    if v.is_book and ans.is_numeric and not ok:
        ok = abs(x - ans.printed_value) <= ans.abs_tol * (1 + 1e-9)
    if ok:
        return CheckResult(answer_id, value, True, message=f"{answer_id}: correct ({x:g}{unit})")
    hints = _recognised(v, ans, x, target, earlier)
    if hints:
        hint = " -- or -- ".join(hints)
        return CheckResult(
            answer_id, value, False, message=f"{answer_id}: not right; hint: {hint}", hint=hint
        )
    close = abs(x - target) <= CLOSE_TOL * abs(target)
    how = how_far(x, target)
    if close:
        hint = f"{how}: carry more digits through the intermediate results"
        msg = f"{answer_id}: close but not within 1 % -- {hint}"
    else:
        hint = f"{how}; recheck: {_method_of(answer_id)}"
        msg = f"{answer_id}: not right -- {hint}"
    return CheckResult(answer_id, value, False, close=close, message=msg, hint=hint)


def _recognised(v, ans, x, target, earlier):
    """Every named mistake whose value ``x`` matches (carried errors first)."""
    found = []
    cands = []
    if earlier:
        carried = carried_answers(v, earlier).get(ans.id)
        if carried is not None:
            cands.append(carried)
    cands += list(mistaken_answers(v).get(ans.id, ()))
    for wrong, hint in cands:
        if abs(wrong - target) <= tolerance(ans, target):
            continue  # that mistake gives the right number here
        if abs(x - wrong) <= tolerance(ans, wrong) * (1 + 1e-9) and hint not in found:
            found.append(hint)
    return found


def how_far(value, answer):
    """How far ``value`` is from ``answer``, in words: high or low, and by what factor.

    >>> how_far(1316.15, 1196.5)
    '10 % too high (1.1 x the answer)'
    >>> how_far(0.5, 2.0), how_far(-3.0, 1.5)
    ('too low by a factor of 4', 'the wrong sign (-2 x the answer)')
    """
    value = _v.finite("value", value, scalar=True)
    answer = _v.finite("answer", answer, scalar=True)
    if answer == 0:
        return f"{value:g} where the answer is 0"
    r = value / answer
    if r == 0:
        return "0, and the answer is not 0"
    if r < 0:
        return f"the wrong sign ({r:.3g} x the answer)"
    if r >= 1:
        return (
            f"{100 * (r - 1):.0f} % too high ({r:.3g} x the answer)"
            if r < 2
            else (f"too high by a factor of {r:.3g}")
        )
    return (
        f"{100 * (1 - r):.0f} % too low ({r:.3g} x the answer)"
        if r > 0.5
        else (f"too low by a factor of {1 / r:.3g}")
    )


#: where to look again, per problem part, when a number is wrong for no named reason
METHODS = {
    "14.1a.l": "take moments about the rear axle: l = R_f L / W_t (eq. 14.57)",
    "14.1b.h": "raised weighing, static loaded radii: the tilt sin(lambda) = (n - r_f) / L "
    "... and eq. 14.60 for h",
    "14.2.Iyyt": "compound pendulum: I_o = W_t R_o (T / 2 pi)^2 about the pivot, then "
    "I_yyt = I_o - m_t R_o^2 with R_o from the pivot to the CG (eqs 14.61-14.62)",
    "14.3b": "the chassis is the tractor less its four rear wheels: subtract their weight, "
    "take moments for the CG, and the parallel-axis theorem for the inertia",
    "14.4a": "set R_f = 0 in the moment balance about the rear-wheel contact: "
    "P_s = W_t L_2 / y_r (eq. 14.21), then the drawbar pull is P_s cos(alpha)",
    "14.5a": "as Prob. 14.4(a) with the raised hitch: P_s = W_t L_2 / y_r (eq. 14.21)",
    "14.5b": "mu_g the pull needs is F_r / R_r with R_f = 0; invert eq. 14.22 for the slip "
    "with B_n of one rear tyre at its share of R_r",
    "14.5c": "the axle torque is F_r r_r; the engine torque T_e = F_r r_r / (G_r eta) "
    "(eq. 14.23); engine speed from the torque curve; axle speed = engine speed / G_r",
    "14.5d": "v = r_r (axle speed) (1 - s) (eq. 14.25), rolling radius",
    "14.5e": "engine power T_e x engine speed (rad/s); axle power = eta x engine power; "
    "drawbar power = P cos(alpha) x v",
    "14.5f": "tractive efficiency = drawbar power / axle power",
    "14.5g": "power delivery efficiency = drawbar power / engine power",
    "14.6a": "iterate: axle loads from the moment balance with the motion-resistance arms "
    "e = (TF/R) r (eqs 14.15-14.19), B_n per tyre, then TF, F and the slip",
    "14.6b": "as Prob. 14.6(a) with the slope beta in the weight's components and the arms",
    "14.7": "as Prob. 14.6(a) with both axles driven; the speeds of both axles must agree "
    "(eq. 14.25 with G_f/G_r), which sets the two slips",
    "14.8": "energy from theta to the balance angle: eq. 14.29 with the chassis' inertia "
    "about the rear axle I_yyc + m_c h_1c^2",
    "14.9a": "per tyre: the spring rate dW/d(delta) at its static load; then eq. 14.44 "
    "with the axle totals",
    "14.9b": "v = f x rolling circumference (one disturbance per revolution)",
    "14.10a": "K_us = W_f / C_af - W_r / C_ar (eq. 14.52), static axle weights and "
    "axle-total cornering stiffnesses",
    "14.11": "eqs 14.53-14.56: the CG's distance A from the tipping axis through a rear "
    "wheel and the front pivot, z_cg above the ground",
}


def _method_of(answer_id):
    if answer_id in METHODS:
        return METHODS[answer_id]
    part = answer_id.rsplit(".", 1)[0]
    return METHODS.get(part, METHODS.get(part.rstrip("abcdefg"), "recheck the method"))


def check(answer_id, value, variant=None, earlier=None):
    """Check ``value`` (in the book's unit) against answer ``answer_id`` of a variant.

    ``value`` is the number in the unit the answer is asked in (1196.5 for 1196.5 mm);
    a value built with the library's unit multipliers (``1196.5 * mm`` is 1.1965, SI) is
    not converted back -- it is marked wrong with the hint "m vs mm" that says to pass
    ``x / mm``. (An SI value cannot be told from a student's own slip into metres, so
    taking it silently would teach the slip.)

    Parameters
    ----------
    answer_id : str -- e.g. ``"14.6a.Rf"`` (``python -m tractorlib homework`` lists them)
    value : float, bool, str or ``...`` (no answer yet)
    variant : int, Variant or None -- the variant's seed; None for the book's data
    earlier : mapping id -> value, optional -- the student's own earlier answers; a wrong
        value that follows from a wrong earlier one is named "carried error" (a
        :class:`Session` passes its own record)

    Returns
    -------
    CheckResult
        Never an exception for what the student typed (see the module notes).

    Raises
    ------
    InputError
        ``answer_id`` is not an answer id, or ``variant`` not a seed (an int), a Variant
        or None.

    Examples
    --------
    >>> print(check("14.6a.Rf", "34.18").message)
    14.6a.Rf: give a number in kN, not the text '34.18'
    >>> check("14.6a.RF", 34.18)
    Traceback (most recent call last):
    ...
    tractorlib.homework.core.UnknownAnswerId: answer_id = '14.6a.RF' is invalid: must be an answer id of problems 14.1-14.11 such as '14.6a.Rf' (did you mean '14.6a.Rf'?); python -m tractorlib homework lists them
    """
    if earlier is not None and not isinstance(earlier, Mapping):
        raise InputError("earlier", _v._describe(earlier), "a mapping answer id -> value")
    return _check(as_variant(variant), answer_id, value, earlier)


def seed_for(student, assignment):
    """The variant seed of a student in an assignment: the first 12 hex digits of
    sha256(assignment, student), so re-running ``assign`` gives the same numbers.

    >>> seed_for("alice", "hw14") == seed_for("alice", "hw14") != seed_for("bob", "hw14")
    True
    """
    student = check_student(student)
    assignment = check_assignment(assignment)
    digest = hashlib.sha256(f"{assignment}\x1f{student}".encode()).hexdigest()
    return int(digest[:12], 16)


#: Longest student id and assignment name accepted (characters).
NAME_LIMIT = 200


def _name(name, value, what):
    if not isinstance(value, str) or not value.strip() or len(value) > NAME_LIMIT:
        raise InputError(
            name, _v._describe(value), f"{what}: non-empty text of at most 200 characters"
        )
    if any(ord(c) < 32 for c in value):
        raise InputError(name, value, f"{what} without control characters (newlines, tabs)")
    return value


def check_student(student):
    """A student id: non-empty text (at most 200 characters, no control characters).

    >>> check_student(None)
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: student = None is invalid: must be a student id: non-empty text of at most 200 characters
    """
    return _name("student", student, "a student id")


def check_assignment(assignment):
    """An assignment name: non-empty text (at most 200 characters, no control characters)."""
    return _name("assignment", assignment, "an assignment name")


@dataclass
class Session:
    """A student's working session: the variant, feedback on or off, and a record.

    ``check`` inside a session uses the session's variant; with ``feedback=False`` it
    records the answer and says only "recorded". When the environment variable
    :data:`RECORD_ENV` names a file (the grader sets it), every check is appended to it
    as one JSON line, so whatever ran is graded even if a later cell fails.
    """

    student: str | None = None
    assignment: str | None = None
    seed: int | None = None
    feedback: bool = True
    submissions: list = field(default_factory=list)

    @property
    def variant(self):
        return variant(self.seed)

    def check(self, answer_id, value):
        """Check (or, without feedback, record) an answer; see :func:`check`."""
        earlier = {r["id"]: r["value"] for r in self.submissions if r["id"] != answer_id}
        res = _check(self.variant, answer_id, value, earlier)
        if res.submitted is not None:
            self._record(answer_id, value)
        if not self.feedback and res.submitted is not None:
            return CheckResult(answer_id, value, None, message=f"{answer_id}: recorded")
        return res

    def statement(self, number):
        """Problem ``number`` stated with this session's numbers."""
        return statement(number, self.variant)

    def _record(self, answer_id, value):
        x = as_number(value)
        if isinstance(value, (bool, str)):
            stored = value
        elif isinstance(value, np.bool_):
            stored = bool(value)  # a numpy verdict (``rate <= 1.2``) is graded as check marks it
        elif x is not None and math.isfinite(x):
            stored = x
        else:
            stored = repr(value)[:200]
        row = {
            "student": self.student,
            "assignment": self.assignment,
            "seed": self.seed,
            "id": answer_id,
            "value": stored,
        }
        self.submissions.append(row)
        path = os.environ.get(RECORD_ENV)
        if path:
            with open(path, "a", encoding="utf-8") as fh:
                fh.write(json.dumps(row) + "\n")


def session(student=None, assignment=None, feedback=True, seed=None):
    """Start a :class:`Session`. A student and assignment give the seed of
    :func:`seed_for`; neither gives the book's data (or ``seed`` if given).

    Parameters
    ----------
    student, assignment : str or None -- both or neither (each non-empty text)
    feedback : bool
    seed : int or None -- the variant without a student (ignored with one)

    >>> s = session("alice", "hw14", feedback=False)
    >>> print(s.check("14.1a.l", 1.0).message)
    14.1a.l: recorded
    """
    feedback = _v.flag("feedback", feedback)
    if seed is not None:
        seed = _v.integer("seed", seed)
    if student is not None or assignment is not None:
        if student is None:
            raise InputError("student", None, "a student id with an assignment name")
        student, assignment = check_student(student), check_assignment(assignment)
        seed = seed_for(student, assignment)
    return Session(student, assignment, seed, feedback)
