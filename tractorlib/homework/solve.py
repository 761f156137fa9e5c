"""Solve the homework: every registered problem, or each on its own.

This module imports every problem module (which register their solvers in
:mod:`~tractorlib.homework.core`), so importing it is enough to have them all.

>>> ans = answers_by_id()
>>> ans["14.1a.l"].printed, round(ans["14.1a.l"].computed, 2), ans["14.1a.l"].within
('1196.5', 1196.5, True)
"""

from __future__ import annotations

from types import MappingProxyType

from .. import _validate as v
from ..errors import PhysicalLimitError
from ..tractor import Tractor
from . import (  # noqa: F401  (each registers its solvers)
    handling_problems,
    measurement_problems,
    ride_problems,
    stability_problems,
    statics_problems,
)
from .core import registered
from .inputs import BOOK, HomeworkInputs, homework_tractor

__all__ = ["solve_all", "answers_by_id", "solve_each", "PROBLEM_MODULES"]

#: the problem modules (all imported above)
PROBLEM_MODULES = (
    "measurement_problems",
    "statics_problems",
    "stability_problems",
    "ride_problems",
    "handling_problems",
)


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

    >>> len(solve_all()) > 50
    True
    """
    if tractor is not None:
        v.instance("tractor", tractor, Tractor, "a Tractor")
    if deflection is not None:
        v.choice("deflection", deflection, ("handbook",))
    if inputs is not None:
        v.instance("inputs", inputs, HomeworkInputs, "a HomeworkInputs")
    inputs = BOOK if inputs is None else inputs
    if tractor is None:
        tractor = homework_tractor(inputs, deflection=deflection)
    out = []
    for _number, fn in registered():
        out.extend(fn(tractor, inputs))
    return out


def answers_by_id(tractor=None, deflection=None, inputs=None):
    """Read-only mapping id -> Answer (arguments as :func:`solve_all`)."""
    return MappingProxyType({a.id: a for a in solve_all(tractor, deflection, inputs)})


def solve_each(tractor, inputs):
    """Every problem solved on its own: id -> computed value (a problem that cannot be
    solved is left out).

    Parameters
    ----------
    tractor : Tractor
        The tractor the problems are set on.
    inputs : tractorlib.homework.inputs.HomeworkInputs
        Each problem's inputs.
    """
    v.instance("tractor", tractor, Tractor, "a Tractor")
    v.instance("inputs", inputs, HomeworkInputs, "HomeworkInputs")
    out = {}
    for _number, fn in registered():
        try:
            for a in fn(tractor, inputs):
                out[a.id] = a.computed
        except (PhysicalLimitError, ValueError, ArithmeticError):
            continue
    return out
