"""The homework package is layered one way, its cached values are
read-only, and a wrong answer id is one line in a notebook."""

import ast
import contextlib
import io
from pathlib import Path

import pytest

import tractorlib.homework as hw
from tractorlib.homework import variant
from tractorlib.homework.mistakes import mistaken_answers
from tractorlib.homework.solve import answers_by_id

PKG = Path(hw.__file__).parent

#: bottom up: a module may import only modules before it in this list
ORDER = [
    "core",
    "inputs",
    "datasheet",
    "measurement_problems",
    "statics_problems",
    "stability_problems",
    "ride_problems",
    "handling_problems",
    "solve",
    "variants",
    "mistakes",
    "statements",
    "checking",
    "problem_sets",
]


def _relative_imports(tree):
    """(module imported, names, at module level?) of every ``from .x import ...``."""
    top = {id(n) for n in tree.body}
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            names = [a.name for a in node.names]
            if node.module is None:  # from . import a, b
                out += [(n, [], id(node) in top) for n in names]
            else:
                out.append((node.module, names, id(node) in top))
    return out


@pytest.mark.parametrize("name", ORDER)
def test_each_module_imports_only_below_it(name):
    tree = ast.parse((PKG / f"{name}.py").read_text())
    below = ORDER[: ORDER.index(name)]
    for mod, names, at_top in _relative_imports(tree):
        assert at_top, f"{name}: function-level import of .{mod}"
        assert mod in below, f"{name} imports .{mod}, which is not below it"
        private = [n for n in names if n.startswith("_")]
        assert not private, f"{name} imports private {private} from .{mod}"


def test_init_only_re_exports():
    tree = ast.parse((PKG / "__init__.py").read_text())
    body = [
        n for n in tree.body if not (isinstance(n, ast.Expr) and isinstance(n.value, ast.Constant))
    ]
    kinds = [type(n).__name__ for n in body]
    n_imports = sum(k == "ImportFrom" for k in kinds)
    assert kinds[:n_imports] == ["ImportFrom"] * n_imports  # every import first
    assert kinds[n_imports:] == ["Assign"]  # then only __all__
    for name in ("check", "statement", "variant", "solve_all", "answers_by_id", "session"):
        assert name in hw.__all__ and callable(getattr(hw, name))


def test_cached_variant_is_read_only():
    v = variant(7)
    key = next(iter(v.answers))
    before = v.answers[key]
    with pytest.raises(TypeError):
        v.answers[key] = None
    with pytest.raises(TypeError):
        del v.answers[key]
    with pytest.raises(AttributeError):
        v.answers = {}
    assert variant(7).answers[key] is before and variant(7).value(key) == before.computed
    with pytest.raises(TypeError):
        mistaken_answers(v)[key] = ()
    with pytest.raises(TypeError):
        answers_by_id()[key] = None


def test_a_wrong_id_is_one_line_in_a_notebook():
    pytest.importorskip("IPython")
    from IPython.testing.globalipapp import start_ipython

    ip = start_ipython()
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf), contextlib.redirect_stderr(buf):
        res = ip.run_cell('from tractorlib.homework import check\ncheck("14.6.Rf", 34.18)')
    shown = buf.getvalue().strip().splitlines()
    assert not res.success
    assert len(shown) == 1, shown
    assert shown[0].startswith("UnknownAnswerId: answer_id = '14.6.Rf'")
    assert "'14.6a.Rf'" in shown[0]


def test_a_wrong_id_is_an_input_error_naming_the_nearest():
    from tractorlib.errors import InputError

    with pytest.raises(InputError, match=r"did you mean '14\.6a\.Rf'"):
        hw.check("14.6.Rf", 34.18)
    with pytest.raises(hw.UnknownAnswerId, match="14.5c.torque_sufficient"):
        hw.check("14.5c.torque_sufficient_gear3", True)  # the renamed id points to the new one


def test_answer_ids_name_the_quantity_not_a_number_the_variant_changes():
    import re

    for aid in variant(None).answers:
        rest = aid.split(".", 2)[2]  # after '14.5c.'
        symbols = r"theta1[ct]|h1c|\bf[12]\b|_f[12]$"  # the book's subscripts, mode numbers
        assert not re.search(r"\d", re.sub(symbols, "", rest)), aid
