"""Homework notebooks for one student's variant: the student's and the instructor's.

A **student** notebook has, for each problem, the statement in the variant's numbers
(markdown), a cell for working, and one answer cell per answer,
``check("14.6a.Rf", ...)``; it holds no worked solution and no answer value. The first
code cell starts the student's :func:`~tractorlib.homework.checking.session` (variant seed
from the student id and the assignment name). The **instructor** notebook adds the worked
solution after each problem and the key at the end. A **self-study** notebook
(:func:`personal_notebook`, variant SEED) has the statements and answer cells, and keeps its
worked solutions and key behind the reveal (:mod:`tractorlib.homework.reveal`).

Every generated cell carries ``metadata["tractorlib"] = {"role": ...}`` (``setup``,
``statement``, ``work``, ``answer`` with its ``answer_id``, ``solution``, ``key``) and a
stable cell id, which the grader uses to find answer cells and to notice removed or
altered cells.

>>> nb = student_notebook("alice", "hw14", ["14.10"])
>>> [c.metadata["tractorlib"]["role"] for c in nb.cells][:4]
['title', 'setup', 'statement', 'statement']
>>> any("Kus =" in c.source for c in nb.cells)
False
"""

from __future__ import annotations

import os
import re
from pathlib import Path

import nbformat

from .. import _validate as _v
from ..errors import InputError
from .checking import check_assignment, check_student, seed_for
from .core import find_answer
from .problem_sets import problem_set
from .reveal import split_solutions
from .statements import STATEMENTS
from .variants import variant

__all__ = [
    "parse_problems",
    "answer_ids",
    "student_notebook",
    "instructor_notebook",
    "SOLUTIONS",
    "key_table",
    "collapse_solutions",
    "PLACEHOLDER",
    "personal_notebook",
    "backup_name",
]

#: what a student replaces in an answer cell
PLACEHOLDER = "..."

_ORDER = sorted(STATEMENTS, key=lambda n: int(n.split(".")[1]))


def parse_problems(problems=None):
    """Problem numbers from ``"14.4-14.7"``, ``"14.1,14.3"`` or None (all).

    >>> parse_problems("14.4-14.7")
    ['14.4', '14.5', '14.6', '14.7']
    >>> parse_problems("14.10, 14.2")
    ['14.2', '14.10']
    >>> parse_problems("14.4-14.x")
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: problems = '14.4-14.x' is invalid: must be problems of 14.1 ... 14.11 such as '14.4-14.7' or '14.1,14.3'
    """
    if problems is None:
        return list(_ORDER)
    if not isinstance(problems, str):
        raise InputError("problems", _v._describe(problems), _SPEC)
    out = set()
    for part in problems.split(","):
        part = part.strip()
        try:
            if "-" in part:
                lo, hi = (_number_of(x) for x in part.split("-"))
                out.update(f"14.{i}" for i in range(lo, hi + 1))
            elif part:
                out.add(f"14.{_number_of(part)}")
        except ValueError:
            raise InputError("problems", problems, _SPEC) from None
    bad = sorted(out - set(_ORDER))
    if bad or not out:
        raise InputError("problems", problems, _SPEC)
    return [n for n in _ORDER if n in out]


_SPEC = "problems of 14.1 ... 14.11 such as '14.4-14.7' or '14.1,14.3'"


def _number_of(text):
    """11 from "14.11" or "11" (ValueError otherwise)."""
    text = text.strip()
    if text.startswith("14."):
        text = text[3:]
    if not text.isdigit() or len(text) > 2:
        raise ValueError(text)
    return int(text)


def answer_ids(number):
    """The answer ids of problem ``number`` in order ("14.6" -> 14.6a.Rf, ...)."""
    number = _v.choice("number", number, tuple(_ORDER))
    pat = re.compile(rf"^{re.escape(number)}[a-z]?\.")
    return [a for a in variant(None).answers if pat.match(a)]


def _cid(text):
    """A valid nbformat cell id from a problem or answer id ("14.6a.Rf" -> "14_6a_Rf")."""
    return re.sub(r"[^A-Za-z0-9_-]", "_", text)


def _cell(kind, source, role, cid, **extra):
    cell = (
        nbformat.v4.new_markdown_cell(source) if kind == "md" else nbformat.v4.new_code_cell(source)
    )
    cell.metadata["tractorlib"] = {"role": role, **extra}
    cell["id"] = cid
    return cell


def _answer_hint(aid):
    a = variant(None).answers[aid]
    if isinstance(a.computed, bool):
        return "True or False"
    if isinstance(a.computed, str):
        return "a word"
    return f"in {a.unit}" if a.unit else "no unit"


#: worked solutions, per problem: code using ``hw`` (the session), run in the instructor's
#: notebook; each prints its steps
SOLUTIONS = {
    "14.1": """R_f, R_r = inp.level_front_kN * kN, inp.level_rear_kN * kN
W = R_f + R_r
l = measurement.cg_from_level_weighing(R_f, R_r, t.wheelbase)  # eq. 14.57
r_f0, r_r0 = t.front.tire.static_loaded_radius, t.rear.tire.static_loaded_radius
n = inp.raised_height_mm * mm
lam = measurement.raised_tilt_angle(t.wheelbase, r_f0, r_r0, n)
h = measurement.cg_height_from_raised_weighing(l, W, W - inp.raised_rear_kN * kN, t.wheelbase, r_f0, r_r0, n)
print(f"W_t = {W / kN:.4f} kN, l = {l / mm:.1f} mm; tilt {lam / deg:.3f} deg, h = {h / mm:.1f} mm")""",
    "14.2": """h, W = t.cg_height, t.weight  # from 14.1
R_o = inp.pivot_above_axle_mm * mm - h
m_t = W / t.gravity
I_yyt = measurement.pendulum_inertia(inp.period_s, m_t, R_o, t.gravity)  # eqs 14.61-14.62
print(f"m_t = {m_t:.1f} kg, R_o = {R_o / mm:.1f} mm, I_yyt = {I_yyt:.0f} kg m^2")""",
    "14.3": """c = t.chassis  # the tractor less its four rear wheels
print(f"theta1t = {t.theta1t / deg:.4f} deg, theta1c = {np.degrees(np.arctan2(c.z, c.x)):.4f} deg")
print(f"W_c = {c.mass * t.gravity / kN:.4f} kN, h1c cos = {c.x / mm:.1f} mm, "
      f"h1c sin = {c.z / mm:.1f} mm, I_yyc = {c.inertia:.1f} kg m^2")""",
    "14.4": """lim = statics.stability_limited_pull(t, drawbar_angle=alpha, rear_resistance_ratio=rho)
chk = statics.traction_check(t, lim.pull, drawbar_angle=alpha, cone_index=CI, rear_resistance_ratio=rho)
print(f"P_s cos(alpha) = {lim.pull / kN:.3f} kN; mu_g needed {chk.mu_required:.4f}, "
      f"available {chk.mu_max:.4f}: sufficient = {bool(chk.sufficient)}")""",
    "14.5": """tr = t.with_hitch("raised")
lim5 = statics.stability_limited_pull(tr, drawbar_angle=alpha, rear_resistance_ratio=rho)
chk5 = statics.traction_check(tr, lim5.pull, drawbar_angle=alpha, cone_index=CI, rear_resistance_ratio=rho)
op5 = statics.operating_point(tr, lim5.pull, inp.gear_14_5, drawbar_angle=alpha, cone_index=CI,
                              rear_resistance_ratio=rho, front_resistance_ratio=0.0)
print(f"P_s cos(alpha) = {lim5.pull / kN:.3f} kN, sufficient = {bool(chk5.sufficient)}, slip = {chk5.slip:.4f}")
print(f"gear {inp.gear_14_5}: T_e = {op5.engine_torque:.1f} N m ({op5.status}), engine "
      f"{op5.engine_speed / rpm:.1f} rpm, axle {op5.axle_speed_r:.4f} rad/s, v = {op5.travel_speed:.4f} m/s")
print(f"powers: engine {op5.engine_power / 1e3:.2f} kW, axle {op5.axle_power / 1e3:.2f} kW, "
      f"drawbar {op5.drawbar_power / 1e3:.2f} kW; tractive eff. {op5.tractive_efficiency:.4f}, "
      f"power delivery eff. {op5.power_delivery_efficiency:.4f}")""",
    "14.6": """t2 = t.two_wheel_drive()
for slope in (0.0, inp.slope_14_6_deg * deg):
    op = statics.operating_point(t2, inp.pull, inp.gear_14_6, slope=slope, drawbar_angle=alpha, cone_index=CI)
    print(f"slope {slope / deg:.0f} deg: R_f {op.R_f / kN:.3f}, R_r {op.R_r / kN:.3f}, TF_f {op.TF_f / kN:.3f}, "
          f"TF_r {op.TF_r / kN:.3f}, F_r {op.F_r / kN:.3f} kN, s_r {op.s_r:.4f}, v {op.travel_speed:.4f} m/s")""",
    "14.7": """t4 = t.four_wheel_drive(inp.front_to_rear_ratio)
op7 = statics.operating_point(t4, inp.pull, inp.gear_14_6, drawbar_angle=alpha, cone_index=CI)
print(f"R_f {op7.R_f / kN:.3f}, R_r {op7.R_r / kN:.3f}, TF_f {op7.TF_f / kN:.3f}, TF_r {op7.TF_r / kN:.3f}, "
      f"F_f {op7.F_f / kN:.3f}, F_r {op7.F_r / kN:.3f} kN; s_f {op7.s_f:.4f}, s_r {op7.s_r:.4f}, "
      f"v {op7.travel_speed:.4f} m/s")
print(f"equal slips need G_f/G_r = r_f/r_r = {t.r_f / t.r_r:.4f}")""",
    "14.8": """rate = stability.critical_pitch_rate(t, inp.theta_14_8_deg * deg, inp.slope_14_8_deg * deg)  # eq. 14.29
print(f"critical pitch rate {rate:.3f} rad/s vs {inp.pitch_rate_14_8} rad/s: in danger = {inp.pitch_rate_14_8 >= rate}")""",
    "14.9": """k = ride.tire_spring_rates(t)
modes = ride.natural_frequencies(t)
lope = ride.road_lope_speeds(t)
print(f"K_f = {k.front_per_tire / kN:.1f} kN/m, K_r = {k.rear_per_tire / kN:.1f} kN/m per tyre")
print(f"f = {modes.frequency[0]:.3f}, {modes.frequency[1]:.3f} Hz; nodes {modes.node[0]:+.3f}, {modes.node[1]:+.3f} m")
print(f"lope speeds front {lope.front[0]:.2f}, {lope.front[1]:.2f}; rear {lope.rear[0]:.2f}, {lope.rear[1]:.2f} m/s")""",
    "14.10": """print(f"K_us = {handling.understeer_coefficient(t):.4f} rad: {handling.steer_behaviour(t)}")  # eq. 14.52""",
    "14.11": """plain = stability.lateral_overturn(t, inp.turn_speed_m_s, inp.turn_radius_m)
loaded = stability.lateral_overturn(t, inp.turn_speed_m_s, inp.turn_radius_m, inp.loader)
print(f"overturn speed {plain.overturn_speed:.3f} m/s (danger {bool(plain.in_danger)}); "
      f"with loader {loaded.overturn_speed:.3f} m/s (danger {bool(loaded.in_danger)})")""",
}

#: the names every solution cell uses (each cell runs on its own)
_COMMON = """import numpy as np
from tractorlib import handling, measurement, ride, stability, statics
from tractorlib.units import deg, kN, mm, rpm
inp, t = hw.variant.inputs, hw.variant.tractor
alpha, CI, rho = inp.drawbar_angle, inp.cone_index, inp.rear_resistance_ratio
"""


def _setup_source(student, assignment, feedback):
    return (
        "from tractorlib.homework import session\n\n"
        f"hw = session({student!r}, {assignment!r}, feedback={feedback!r})\n"
        "check = hw.check"
    )


def _build(student, assignment, problems, feedback, solutions):
    student, assignment = check_student(student), check_assignment(assignment)
    feedback = _v.flag("feedback", feedback)
    seed = seed_for(student, assignment)
    v = variant(seed)
    title = (
        f"# Homework {assignment}: {student}\n\n"
        "Your own numbers are below. Work in the empty cells, then replace each `...` in "
        "the answer cells with your value (in the unit asked; True/False for yes-or-no "
        "questions) and run the cell. Do not change the first code cell or the problem "
        "statements."
    )
    if not feedback:
        title += " Answers are recorded, not marked, until they are graded."
    nb = nbformat.v4.new_notebook()
    nb.metadata = {
        "kernelspec": {
            "display_name": "Python 3 (ipykernel)",
            "language": "python",
            "name": "python3",
        },
        "language_info": {"name": "python"},
        "tractorlib": {
            "student": str(student),
            "assignment": str(assignment),
            "problems": list(problems),
            "feedback": bool(feedback),
            "kind": "instructor" if solutions else "student",
        },
    }
    cells = [
        _cell("md", title, "title", "title"),
        _cell("code", _setup_source(student, assignment, feedback), "setup", "setup"),
    ]
    texts = _set_cells(problems, v, cells)
    for number in problems:
        cells.append(_cell("md", texts[number], "statement", f"statement-{_cid(number)}"))
        cells.append(_cell("code", "# your working", "work", f"work-{_cid(number)}"))
        for aid in answer_ids(number):
            src = f"check({aid!r}, {PLACEHOLDER})  # {_answer_hint(aid)}".replace("'", '"')
            cells.append(_cell("code", src, "answer", f"answer-{_cid(aid)}", answer_id=aid))
        if solutions:
            cell = _cell(
                "code", _COMMON + SOLUTIONS[number], "solution", f"solution-{_cid(number)}"
            )
            cell.metadata["jupyter"] = {"source_hidden": True}
            cell.metadata["tags"] = ["hide-input"]
            cells.append(cell)
    if solutions:
        ids = [a for n in problems for a in answer_ids(n)]
        src = (
            f"from tractorlib.homework.notebook import key_table\n\nkey_table(hw.variant, {ids!r})"
        )
        cells.append(_cell("md", "## Answer key", "key", "key-title"))
        cells.append(_cell("code", src, "key", "key"))
    nb.cells = cells
    nbformat.validate(nb)
    return nb


def _set_cells(problems, v, cells):
    """Append the set's data cells to ``cells``; return problem -> statement text.

    The statements and data are those of :func:`~tractorlib.homework.problem_sets.problem_set`
    (the data sheet, the data carried from problems not in the set -- weight, CG, inertia,
    wheels -- and the set's assumptions), so every notebook of a subset carries every
    input its problems need; a set that cannot be made self-contained raises the
    :class:`~tractorlib.errors.InputError` of ``problem_set`` (problem and input named).
    """
    ps = problem_set(list(problems), v)
    texts = {}
    for st in ps.statements:
        if st.number == "data":
            cells.append(_cell("md", st.text, "statement", "statement-vehicle"))
        elif st.number == "carried":
            cells.append(_cell("md", st.text, "statement", "statement-carried"))
        else:
            texts[st.number] = st.text
    if ps.assumptions:
        text = "**Assumed in this set.** " + " ".join(ps.assumptions)
        cells.append(_cell("md", text, "statement", "statement-assumptions"))
    return texts


def key_table(v, ids=None):
    """A markdown table of a variant's answers (all, or ``ids``): id, value, unit.

    >>> print(key_table(variant(None), ["14.1a.l"]).text.splitlines()[-1])
    | 14.1a.l | 1196.5 | mm |
    """
    from .statements import Statement
    from .variants import Variant

    v = _v.instance("v", v, Variant, "a Variant (tractorlib.homework.variant(seed))")
    if ids is None:
        ids = list(v.answers)
    elif not isinstance(ids, (list, tuple)) or not all(isinstance(a, str) for a in ids):
        raise InputError("ids", _v._describe(ids), "a list of answer ids")
    for aid in ids:
        find_answer(v.answers, aid)
    rows = ["| answer | value | unit |", "|---|---|---|"]
    for aid in ids:
        a = v.answers[aid]
        val = a.computed if isinstance(a.computed, (bool, str)) else f"{float(a.computed):.6g}"
        rows.append(f"| {aid} | {val} | {a.unit} |")
    return Statement("key", "\n".join(rows))


def collapse_solutions(nb):
    """Collapse worked solutions in JupyterLab: cells tagged ``hide-cell`` (code: input and
    output), ``hide-input`` (code input) or ``solution`` (markdown) get
    ``metadata.jupyter.source_hidden`` (and ``outputs_hidden`` for ``hide-cell``), which
    JupyterLab honours; myst-nb collapses the same tags in the book. Returns ``nb``.

    >>> nb = nbformat.v4.new_notebook()
    >>> nb.cells = [nbformat.v4.new_code_cell("1", metadata={"tags": ["hide-cell"]})]
    >>> collapse_solutions(nb).cells[0].metadata["jupyter"]
    {'source_hidden': True, 'outputs_hidden': True}
    """
    if not isinstance(nb, nbformat.NotebookNode) or not isinstance(nb.get("cells"), list):
        raise InputError("nb", _v._describe(nb), "a notebook (nbformat.NotebookNode)")
    for cell in nb.cells:
        tags = cell.metadata.get("tags", [])
        if {"hide-cell", "hide-input", "solution"} & set(tags):
            jup = dict(cell.metadata.get("jupyter", {}))
            jup["source_hidden"] = True
            if "hide-cell" in tags and cell.cell_type == "code":
                jup["outputs_hidden"] = True
            cell.metadata["jupyter"] = jup
    return nb


def _problems(problems):
    if problems is None or isinstance(problems, str):
        return parse_problems(problems)
    if not isinstance(problems, (list, tuple)) or not all(isinstance(p, str) for p in problems):
        raise InputError("problems", _v._describe(problems), _SPEC + " (or a list of them)")
    return parse_problems(",".join(problems))


def student_notebook(student, assignment, problems=None, feedback=True):
    """The student's notebook (statements and answer cells only).

    Parameters
    ----------
    student, assignment : str -- non-empty text; the variant seed is :func:`seed_for` of
        the two
    problems : str or list of str, optional -- ``"14.4-14.7"``; default all
    feedback : bool -- False: ``check`` records without marking

    Raises
    ------
    InputError
        Naming the argument (see :func:`~tractorlib.homework.checking.check_student`,
        :func:`parse_problems`).
    """
    return _build(student, assignment, _problems(problems), feedback, False)


def instructor_notebook(student, assignment, problems=None, feedback=True):
    """The same variant with worked solutions (collapsed) and the answer key."""
    return _build(student, assignment, _problems(problems), feedback, True)


def _span(numbers):
    """ "14.1-14.11" for all problems, else the numbers ("14.4, 14.5, 14.6")."""
    return "14.1-14.11" if list(numbers) == list(_ORDER) else ", ".join(numbers)


def _solution_cells(number, v):
    """The worked solution of ``number`` for variant ``v`` as ``solution``-tagged cells."""
    head = _cell(
        "md",
        f"**Worked solution of {number}** (your variant's numbers; the library's calls, each "
        "printing its steps)",
        "solution",
        f"solution-text-{_cid(number)}",
    )
    code = _cell("code", _COMMON + SOLUTIONS[number], "solution", f"solution-{_cid(number)}")
    for cell in (head, code):
        cell.metadata["tags"] = ["solution"]
    return [head, code]


def personal_notebook(seed, path, problems=None, force=False):
    """Write the self-study notebook of variant ``seed`` to ``path``; returns the path.

    The notebook states each problem in words with the variant's numbers
    (:func:`~tractorlib.homework.statements.statement`), has a cell for working and one
    answer cell per answer (``check("14.6a.Rf", ...)``, bound to the variant), and keeps
    every worked solution and the answer key behind the reveal
    (:mod:`tractorlib.homework.reveal`): running the cells shows none of them; a button per
    problem (or ``solution("14.6")``) shows that one.

    Parameters
    ----------
    seed : int or None -- the variant (``python -m tractorlib homework --variant SEED``);
        None: the book's data
    path : str or os.PathLike -- the ``.ipynb`` file to write
    problems : str or list of str, optional -- ``"14.4-14.7"``; default all
    force : bool -- an existing ``path`` is never overwritten unless True; then the old file
        is first renamed to ``<name>.bak.ipynb`` (``.bak2``, ... if that exists)

    Raises
    ------
    InputError
        A bad seed or problem list, a path not ending in ``.ipynb``, a folder that does
        not exist, or an existing file without ``force``.

    >>> import tempfile, pathlib
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "me.ipynb"
    >>> personal_notebook(7, out, "14.10").name
    'me.ipynb'
    >>> "steer_behaviour" in out.read_text()  # the solution's code is packed, not shown
    False
    >>> personal_notebook(7, out, "14.10")
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: path = ... is invalid: must be a file that does not exist yet (force=True renames the old one to .bak.ipynb first)
    """
    if seed is not None:
        seed = _v.integer("seed", seed)
    force = _v.flag("force", force)
    if not isinstance(path, (str, os.PathLike)) or not str(path).endswith(".ipynb"):
        raise InputError("path", _v._describe(path), "a file name ending in .ipynb")
    path = Path(path)
    if not path.parent.is_dir():
        raise InputError("path", str(path), "a file in an existing folder")
    if path.exists() and not force:
        raise InputError(
            "path",
            str(path),
            "a file that does not exist yet (force=True renames the old one to .bak.ipynb first)",
        )
    numbers = _problems(problems)
    v = variant(seed)
    name = "the book's data" if seed is None else f"variant {seed}"
    title = (
        f"# Homework {_span(numbers)}, {name}: try first, then reveal\n\n"
        "Your own numbers are in the statements below. Work in the empty cells, then replace "
        "each `...` in the answer cells with your value (in the unit asked; True/False for "
        "yes-or-no questions) and run the cell: `check` says whether it is right and names "
        "the mistake when it recognises one. Running the cells (even Run All) shows no "
        "solution: each problem ends with a button that shows its worked solution when you "
        'click it (`solution("14.6")` does the same), and the answer key is behind the last '
        "button."
    )
    setup = (
        "from tractorlib.homework import session\n\n"
        f"hw = session(seed={seed!r})  # {name}\n"
        "check = hw.check"
    )
    cells = [
        _cell("md", title, "title", "title"),
        _cell("code", setup, "setup", "setup"),
    ]
    texts = _set_cells(numbers, v, cells)
    for number in numbers:
        cells.append(_cell("md", f"## Problem {number}", "statement", f"head-{_cid(number)}"))
        cells.append(_cell("md", texts[number], "statement", f"statement-{_cid(number)}"))
        cells.append(_cell("code", "# your working", "work", f"work-{_cid(number)}"))
        for aid in answer_ids(number):
            src = f"check({aid!r}, {PLACEHOLDER})  # {_answer_hint(aid)}".replace("'", '"')
            cells.append(_cell("code", src, "answer", f"answer-{_cid(aid)}", answer_id=aid))
        cells.extend(_solution_cells(number, v))
    ids = [a for n in numbers for a in answer_ids(n)]
    cells.append(_cell("md", "## Answer key", "key", "key-title"))
    key = _cell(
        "code",
        f"from tractorlib.homework.notebook import key_table\n\nkey_table(hw.variant, {ids!r})",
        "key",
        "key",
    )
    key.metadata["tags"] = ["solution:answer-key"]
    cells.append(key)
    nb = nbformat.v4.new_notebook()
    nb.metadata = {
        "kernelspec": {
            "display_name": "Python 3 (ipykernel)",
            "language": "python",
            "name": "python3",
        },
        "language_info": {"name": "python"},
        "tractorlib": {"seed": seed, "problems": list(numbers), "kind": "self-study"},
    }
    nb.cells = cells
    split_solutions(nb)
    for i, cell in enumerate(nb.cells):
        if "id" not in cell or not cell["id"]:
            cell["id"] = f"cell-{i:03d}"
        if cell.metadata.get("tractorlib", {}).get("role") == "reveal":
            cell["id"] = "reveal-" + _cid(cell.metadata["tractorlib"]["solution"])
        elif cell.metadata.get("tractorlib", {}).get("role") == "solution-pack":
            cell["id"] = "solution-pack"
    nbformat.validate(nb)
    if path.exists():
        path.rename(backup_name(path))
    nbformat.write(nb, path)
    return path


def backup_name(path):
    """Where :func:`personal_notebook` (``force``) moves an existing ``path``:
    ``<name>.bak.ipynb``, or ``.bak2.ipynb``, ... if that exists too.

    >>> backup_name(Path("/nonexistent/me.ipynb")).name
    'me.bak.ipynb'
    """
    if not isinstance(path, (str, os.PathLike)) or not str(path).endswith(".ipynb"):
        raise InputError("path", _v._describe(path), "a file name ending in .ipynb")
    path = Path(path)
    backup, n = path.with_suffix(".bak.ipynb"), 1
    while backup.exists():
        n += 1
        backup = path.with_suffix(f".bak{n}.ipynb")
    return backup
