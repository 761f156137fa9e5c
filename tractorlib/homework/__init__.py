"""The chapter's homework problems 14.1--14.11, each solved by the library, beside the
book's printed answer.

Each problem module registers solver functions with :func:`problem`. A solver takes the
homework :class:`~tractorlib.tractor.Tractor` and the problem inputs
(:class:`~tractorlib.homework.inputs.HomeworkInputs`) and returns a list of
:class:`Answer`. :func:`solve_all` runs them all; ``python -m tractorlib homework`` prints
the table. The book's inputs are the default; :mod:`~tractorlib.homework.variants` draws
others, and ``python -m tractorlib homework --variant SEED`` prints that variant's
personal problem set (statements with its numbers; answers only with ``--answers``).

For students: :func:`check` grades an answer (and names the usual mistake when it
recognises one), :func:`statement` states a problem in the variant's numbers,
:func:`problem_set` gives a self-contained set of problems (statements and their given
data), and :func:`variant` gives a variant's inputs, tractor and answers. See
``book/classroom.md`` for ``python -m tractorlib assign`` and ``grade``.

The package is layered one way (see :mod:`~tractorlib.homework.core`): this ``__init__``
only re-exports.

Tolerance rule: a numeric answer matches when ``|computed - printed|`` is at most half a
unit in the last printed digit (the printed rounding). The few printed values that
disagree with the book's own data carry an explicit relative tolerance and a note that
says why (see ``data/TIRE_DEFLECTION.md``).

>>> ans = {a.id: a for a in solve_all()}
>>> ans["14.1a.l"].printed, round(ans["14.1a.l"].computed, 2), ans["14.1a.l"].within
('1196.5', 1196.5, True)
"""

from .checking import Session, check, session
from .core import Answer, CheckResult, UnknownAnswerId, problem
from .problem_sets import ProblemSet, problem_set
from .solve import PROBLEM_MODULES, answers_by_id, solve_all
from .statements import statement
from .variants import Variant, variant

__all__ = [
    "Answer",
    "problem",
    "solve_all",
    "answers_by_id",
    "PROBLEM_MODULES",
    "check",
    "CheckResult",
    "UnknownAnswerId",
    "statement",
    "problem_set",
    "ProblemSet",
    "variant",
    "Variant",
    "session",
    "Session",
]
