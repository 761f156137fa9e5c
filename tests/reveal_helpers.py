"""What a worked solution gives away, derived from the answer key (not typed by hand).

Used by ``tests/test_homework_reveal.py`` (executed notebooks) and
``tests/test_browser_reveal.py`` (the page JupyterLab shows).

* :func:`give_aways` -- for each answer of a key: the patterns whose presence in a text
  means the answer is shown: a numeric answer's printed value and its computed value at the
  printed number of decimals (as whole numbers: ``1196.5`` does not match ``11196.52``),
  a word answer's word ("understeer"). Yes/no answers give nothing away by themselves.
* :func:`leaks` -- the answers whose patterns occur in a text more often than in the
  problem statements (a statement may carry a number that happens to equal an answer).
"""

from __future__ import annotations

import re

from tractorlib.homework.statements import statement, vehicle

_NUM = r"(?<![\d.]){}(?![\d])"


def _decimals(printed):
    return len(printed.split(".")[1]) if "." in printed else 0


def give_aways(variant):
    """``{answer id: [regex, ...]}`` for a variant's answers (``tractorlib.homework.variant``)."""
    out = {}
    for aid, a in variant.answers.items():
        if isinstance(a.computed, bool) or isinstance(a.printed, bool):
            continue
        if isinstance(a.computed, str):
            out[aid] = [rf"\b{re.escape(a.computed)}\b"]
            continue
        d = _decimals(str(a.printed)) if a.printed is not None else 3
        texts = {f"{float(a.computed):.{d}f}"}
        if isinstance(a.printed, str):
            texts.add(a.printed)
        out[aid] = [_NUM.format(re.escape(t)) for t in sorted(texts) if t.strip("0.-")]
    return out


def statements_text(variant, problems=None):
    """The text of the vehicle and problem statements of a variant."""
    from tractorlib.homework.notebook import parse_problems

    numbers = parse_problems(problems) if isinstance(problems, (str, type(None))) else problems
    return "\n".join([vehicle(variant).text] + [statement(n, variant).text for n in numbers])


def leaks(text, variant, allowed=""):
    """Answer ids whose patterns occur in ``text`` more often than in ``allowed``."""
    found = []
    for aid, patterns in give_aways(variant).items():
        for pat in patterns:
            if len(re.findall(pat, text, re.IGNORECASE)) > len(
                re.findall(pat, allowed, re.IGNORECASE)
            ):
                found.append((aid, pat))
                break
    return found


def shown(text, variant, ids):
    """The ids among ``ids`` whose value (a pattern) is in ``text``."""
    ga = give_aways(variant)
    return [a for a in ids if a in ga and any(re.search(p, text, re.IGNORECASE) for p in ga[a])]


_NUMBER = re.compile(r"[-+]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")


def value_shown(text, answer, rel=2e-3):
    """Whether ``text`` shows ``answer``'s computed value: a number in it within the
    printed rounding or ``rel`` of the value (a word: the word; yes/no: always True)."""
    c = answer.computed
    if isinstance(c, bool):
        return True
    if isinstance(c, str):
        return re.search(rf"\b{re.escape(c)}\b", text, re.IGNORECASE) is not None
    c = float(c)
    tol = max(answer.abs_tol, rel * abs(c))
    return any(abs(float(x) - c) <= tol for x in _NUMBER.findall(text))
