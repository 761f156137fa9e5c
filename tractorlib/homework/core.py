"""The homework package's core types: the leaf every other homework module imports.

Layering, bottom up (each module imports only from the ones above it in this list):

1. ``core`` (this module): :class:`Answer`, :class:`CheckResult`, the solver registry
   (:func:`problem`, :func:`registered`), looking an answer up by id
   (:func:`find_answer`, :class:`UnknownAnswerId`) and reading what a student typed
   (:func:`as_number`, :func:`as_verdict`);
2. ``inputs`` (the given data, the tractor it describes), ``datasheet`` (the fixed data
   and relations, in words and as numbers);
3. the problem modules (``measurement_problems`` ... ``handling_problems``), which register
   their solvers here;
4. ``solve`` (imports every problem module; :func:`~tractorlib.homework.solve.solve_all`);
5. ``variants``; 6. ``mistakes``; 7. ``checking``; 8. ``statements``; 9. ``problem_sets``;
   then ``notebook`` and ``classroom`` (the student's and instructor's tools) and the
   package ``__init__``, which only re-exports.

>>> a = Answer("14.1a.l", "1196.5", 1196.52, "mm")
>>> a.within, a.abs_tol, a.status
(True, 0.05, 'ok')
>>> find_answer({"14.6a.Rf": a}, "14.6.Rf").id
Traceback (most recent call last):
...
tractorlib.homework.core.UnknownAnswerId: answer_id = '14.6.Rf' is invalid: must be an answer id of problems 14.1-14.11 such as '14.6a.Rf' (did you mean '14.6a.Rf'?); python -m tractorlib homework lists them
"""

from __future__ import annotations

import difflib
import numbers
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from decimal import Decimal

import numpy as np

from .. import _validate as _v
from ..errors import InputError

__all__ = [
    "Answer",
    "CheckResult",
    "Statement",
    "UnknownAnswerId",
    "problem",
    "registered",
    "problem_key",
    "PROBLEM_NUMBERS",
    "find_answer",
    "as_number",
    "as_verdict",
    "BY_CONSTRUCTION_NOTE",
]

#: the note of an answer that matches the book by construction (``Answer.by_construction``)
BY_CONSTRUCTION_NOTE = (
    "matches by construction, not an independent check: the tyre deflection law's two "
    "constants per tyre were fitted to the printed 14.6(a) TF_f, TF_r and 14.9(a) K_f, K_r "
    "(Problem 13.3's relation is not available; data/TIRE_DEFLECTION.md); 14.5(b), 14.6(b) "
    "and 14.7 test that calibration"
)

#: the chapter's problem numbers, in order
PROBLEM_NUMBERS = tuple(f"14.{i}" for i in range(1, 12))

_REGISTRY: list[tuple[str, Callable]] = []


@dataclass(frozen=True)
class Answer:
    """One homework answer: book versus computed, in the book's units.

    Parameters
    ----------
    id : str -- like ``"14.6a.Rf"``
    printed : str or bool -- the book's value as printed (a string keeps its digits)
    computed : float, bool or str -- the library's value in the same unit
    unit : str -- the book's unit (``"kN"``, ``"mm"``, ``""``)
    rel_tol : float, optional -- explicit relative tolerance where the book disagrees
        with its own data; ``note`` must then say why
    note : str
    by_construction : bool, optional -- True where the book's printed value is one the
        model was calibrated to (the fitted tyre deflection law, ``TIRE_DEFLECTION.md``),
        or follows from such values alone: agreement then checks nothing, and
        :attr:`status` says ``"fitted"`` instead of ``"ok"``
    """

    id: str
    printed: object
    computed: object
    unit: str = ""
    rel_tol: float | None = None
    note: str = ""
    by_construction: bool = False

    @property
    def is_numeric(self):
        """A printed string that parses as a number ("353") is numeric; any other printed
        value (a bool, or text such as "understeer") is compared by equality."""
        if not isinstance(self.printed, str):
            return False
        try:
            float(self.printed)
        except ValueError:
            return False
        return True

    @property
    def printed_value(self):
        return float(self.printed) if self.is_numeric else self.printed

    @property
    def abs_tol(self):
        """Half a unit in the last printed digit."""
        if not self.is_numeric:
            return 0.0
        exp = Decimal(self.printed).as_tuple().exponent
        return 0.5 * 10.0**exp

    @property
    def rel_diff(self):
        if not self.is_numeric:
            return 0.0 if self.within else 1.0
        p = self.printed_value
        return (float(self.computed) - p) / abs(p) if p else float(self.computed)

    @property
    def within(self):
        if not self.is_numeric:
            return self.computed == self.printed
        err = abs(float(self.computed) - self.printed_value)
        if self.rel_tol is not None:
            return err <= self.rel_tol * abs(self.printed_value)
        return err <= self.abs_tol * (1 + 1e-9)

    @property
    def status(self):
        """``"ok"`` (an independent match), ``"fitted"`` (a match by construction, see
        ``by_construction``) or ``"NO"`` (outside the tolerance)."""
        if not self.within:
            return "NO"
        return "fitted" if self.by_construction else "ok"

    def as_dict(self):
        return {
            "id": self.id,
            "printed": self.printed_value,
            "computed": float(self.computed) if self.is_numeric else self.computed,
            "unit": self.unit,
            "rel_diff": self.rel_diff,
            "within": self.within,
            "tolerance": (
                f"rel {self.rel_tol:g}"
                if self.rel_tol is not None
                else f"abs {self.abs_tol:g}"
                if self.is_numeric
                else "exact"
            ),
            "note": self.note,
            "by_construction": self.by_construction,
            "status": self.status,
        }


@dataclass(frozen=True)
class CheckResult:
    """The outcome of :func:`~tractorlib.homework.checking.check`.

    Attributes
    ----------
    answer_id : str
    submitted : object -- the value as given (None for no answer)
    correct : bool or None -- None when feedback is off or nothing was submitted
    close : bool
    message : str -- one line to show the student
    hint : str or None -- the recognised mistake (named), or how far off the value is
    """

    answer_id: str
    submitted: object
    correct: bool | None
    close: bool = False
    message: str = ""
    hint: str | None = None

    def __bool__(self):
        return bool(self.correct)

    def __repr__(self):
        return self.message

    def _repr_markdown_(self):
        return self.message


@dataclass(frozen=True, repr=False)
class Statement:
    """A problem's statement: ``number`` and markdown ``text`` (shown as markdown in Jupyter)."""

    number: str
    text: str

    def _repr_markdown_(self):
        return self.text

    def __str__(self):
        return self.text

    __repr__ = __str__


class UnknownAnswerId(InputError):
    """An answer id that no problem has: the message is one line naming the nearest ids.

    In Jupyter (IPython) the error shows as that one line, not a traceback
    (``_render_traceback_``); everywhere else it is an ordinary
    :class:`~tractorlib.errors.InputError`.
    """

    def _render_traceback_(self):
        return [f"{type(self).__name__}: {self}"]


def problem(number):
    """Decorator: register a solver for problem ``number`` (``"14.1"`` ... ``"14.11"``).

    A solver takes the tractor and the :class:`~tractorlib.homework.inputs.HomeworkInputs`
    and returns a list of :class:`Answer`.
    """
    if not isinstance(number, str) or not re.fullmatch(r"14\.(?:[1-9]|1[01])", number):
        raise InputError("number", _v._describe(number), "a problem number '14.1' ... '14.11'")

    def deco(fn):
        if not callable(fn):
            raise InputError("fn", repr(fn)[:60], "a solver function (tractor, inputs)")
        _REGISTRY.append((number, fn))
        return fn

    return deco


def problem_key(number):
    """Sort key of a problem number: ``"14.10"`` after ``"14.9"``.

    >>> sorted(["14.10", "14.9"], key=problem_key)
    ['14.9', '14.10']
    """
    if not isinstance(number, str) or not re.fullmatch(r"\d+\.\d+", number):
        raise InputError("number", _v._describe(number), "a problem number such as '14.6'")
    return tuple(int(p) for p in number.split("."))


def registered():
    """The registered solvers ``(number, fn)`` in problem order (a tuple: read-only)."""
    return tuple(sorted(_REGISTRY, key=lambda item: problem_key(item[0])))


def find_answer(answers, answer_id):
    """The :class:`Answer` ``answer_id`` of ``answers`` (a mapping id -> Answer).

    Raises
    ------
    UnknownAnswerId
        ``answer_id`` is not text or not an id of ``answers``: one line naming the
        nearest ids (same letters in another case first, then close spellings).
    """
    if not isinstance(answers, Mapping):
        raise InputError("answers", _v._describe(answers), "a mapping answer id -> Answer")
    if not isinstance(answer_id, str):
        raise UnknownAnswerId(
            "answer_id", _v._describe(answer_id), "an answer id (text) such as '14.6a.Rf'"
        )
    if answer_id not in answers:
        same = [a for a in answers if a.lower() == answer_id.strip().lower()]
        near = same or difflib.get_close_matches(answer_id, list(answers), n=3, cutoff=0.5)
        hint = f" (did you mean {', '.join(map(repr, near))}?)" if near else ""
        raise UnknownAnswerId(
            "answer_id",
            answer_id,
            "an answer id of problems 14.1-14.11 such as '14.6a.Rf'"
            + hint
            + "; python -m tractorlib homework lists them",
        )
    return answers[answer_id]


def as_number(value):
    """``value`` as a float if it is a real number (not text, a bool, a list ...), else None.

    >>> as_number(np.float64(2.5)), as_number("2.5"), as_number(True)
    (2.5, None, None)
    """
    if isinstance(value, (bool, np.bool_, str, bytes)):
        return None
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, numbers.Real):
        return float(value)
    return None


_YES = {"yes", "true", "y", "1"}
_NO = {"no", "false", "n", "0"}


def as_verdict(value, expected):
    """A submitted verdict normalised to the type of ``expected`` (None if impossible).

    >>> as_verdict("Yes", True), as_verdict(" Understeer ", "understeer"), as_verdict(3, True)
    (True, 'understeer', None)
    """
    if isinstance(expected, bool):
        if isinstance(value, bool):
            return value
        if isinstance(value, str) and value.strip().lower() in _YES | _NO:
            return value.strip().lower() in _YES
        if isinstance(value, np.bool_):
            return bool(value)
        return None
    if isinstance(value, str):
        return value.strip().lower()
    return None
