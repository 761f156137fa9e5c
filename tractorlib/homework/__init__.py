"""The chapter's homework problems 14.1--14.11, each solved by the library, beside the
book's printed answer.

Each problem module registers solver functions with :func:`problem`. A solver takes the
homework :class:`~tractorlib.tractor.Tractor` and the problem inputs
(:class:`~tractorlib.homework.inputs.HomeworkInputs`) and returns a list of
:class:`Answer`. :func:`solve_all` runs them all; ``python -m tractorlib homework`` prints
the table. The book's inputs are the default; :mod:`~tractorlib.homework.variants` draws
others (``python -m tractorlib homework --variant SEED``).

For students: :func:`check` grades an answer (and names the usual mistake when it
recognises one), :func:`statement` states a problem in the variant's numbers, and
:func:`variant` gives a variant's inputs, tractor and answers. See ``book/classroom.md``
for ``python -m tractorlib assign`` and ``grade``.

Tolerance rule: a numeric answer matches when ``|computed - printed|`` is at most half a
unit in the last printed digit (the printed rounding). The few printed values that
disagree with the book's own data carry an explicit relative tolerance and a note that
says why (see ``data/TIRE_DEFLECTION.md``).

>>> from tractorlib.homework import solve_all
>>> ans = {a.id: a for a in solve_all()}
>>> ans["14.1a.l"].printed, round(ans["14.1a.l"].computed, 2), ans["14.1a.l"].within
('1196.5', 1196.5, True)
"""

from __future__ import annotations

import importlib
import re
from collections.abc import Callable
from dataclasses import dataclass
from decimal import Decimal

from ..errors import InputError

__all__ = [
    "Answer",
    "problem",
    "solve_all",
    "answers_by_id",
    "PROBLEM_MODULES",
    "check",
    "CheckResult",
    "statement",
    "variant",
    "Variant",
    "session",
]

#: problem modules, imported on first use (each registers its solvers)
PROBLEM_MODULES = [
    "measurement_problems",
    "statics_problems",
    "stability_problems",
    "ride_problems",
    "handling_problems",
]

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
    """

    id: str
    printed: object
    computed: object
    unit: str = ""
    rel_tol: float | None = None
    note: str = ""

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
        }


def problem(number):
    """Decorator: register a solver for problem ``number`` (``"14.1"`` ... ``"14.11"``)."""
    if not isinstance(number, str) or not re.fullmatch(r"14\.(?:[1-9]|1[01])", number):
        from .. import _validate as v

        raise InputError("number", v._describe(number), "a problem number '14.1' ... '14.11'")

    def deco(fn):
        if not callable(fn):
            raise InputError("fn", repr(fn)[:60], "a solver function (tractor, inputs)")
        _REGISTRY.append((number, fn))
        return fn

    return deco


def _load_modules():
    for name in PROBLEM_MODULES:
        try:
            importlib.import_module(f"{__name__}.{name}")
        except ModuleNotFoundError as err:
            if err.name != f"{__name__}.{name}":
                raise


def _key(number):
    return tuple(int(p) for p in number.split("."))


def solve_all(tractor=None, deflection=None, inputs=None):
    """Solve every registered problem; returns Answers in problem order.

    Parameters
    ----------
    tractor : Tractor, optional -- default the homework tractor built from ``inputs``
    deflection : {None, "handbook"} -- load the tractor with the handbook deflection law
    inputs : HomeworkInputs, optional -- the problems' given data; default the book's

    Raises
    ------
    InputError
        An argument of the wrong type (names it).
    """
    from .. import _validate as v
    from ..tractor import Tractor
    from .inputs import BOOK, HomeworkInputs, homework_tractor

    if tractor is not None:
        v.instance("tractor", tractor, Tractor, "a Tractor")
    if deflection is not None:
        v.choice("deflection", deflection, ("handbook",))
    if inputs is not None:
        v.instance("inputs", inputs, HomeworkInputs, "a HomeworkInputs")
    _load_modules()
    inputs = BOOK if inputs is None else inputs
    if tractor is None:
        tractor = homework_tractor(inputs, deflection=deflection)
    out = []
    for _number, fn in sorted(_REGISTRY, key=lambda item: _key(item[0])):
        out.extend(fn(tractor, inputs))
    return out


def answers_by_id(tractor=None, deflection=None, inputs=None):
    """Dict id -> Answer."""
    return {a.id: a for a in solve_all(tractor, deflection, inputs)}


from .checking import CheckResult, check, session  # noqa: E402
from .statements import statement  # noqa: E402
from .variants import Variant, variant  # noqa: E402
