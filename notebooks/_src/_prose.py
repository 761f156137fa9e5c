"""Numbers in the notebooks' prose, computed when the notebook is built.

A markdown cell of a percent source may contain placeholders ``{{ expression }}`` or
``{{ fmt(value, ".1f") }}``. At build time (``build.py``) the code cells tagged ``prose`` of
the same source are run, in order, in one namespace, and each placeholder is replaced by
the value of its expression in that namespace. The ``prose`` cells stay in the notebook as
ordinary code cells, so the reader sees where every number in the text comes from, and a
changed model cannot leave a stale number behind: the next build writes the new one.

The sources stay readable as text: ``the stability limit is {{ fmt(Ps / kN, ".1f") }} kN``.
An expression that fails, or a placeholder in a source without ``prose`` cells, stops the
build with the cell and the expression named.
"""

from __future__ import annotations

import re

PLACEHOLDER = re.compile(r"\{\{(.+?)\}\}", re.S)


def fmt(value, spec: str = "") -> str:
    """Format a number for the prose: ``fmt(0.0325, ".1%")`` -> ``'3.2%'``.

    A value that is not finite is refused (a NaN in the text is always a bug).
    """
    x = float(value)
    if x != x or x in (float("inf"), float("-inf")):
        raise ValueError(f"fmt: the value {value!r} is not a finite number")
    text = format(x, spec)
    return "0" + text[2:] if text.startswith("-0") and float(text) == 0 else text


def namespace(cells) -> dict:
    """Run the ``prose`` code cells of ``cells`` (build.parse's list) in one namespace."""
    import contextlib
    import io

    import matplotlib

    matplotlib.use("Agg")  # build time only: prose cells must not open windows
    ns: dict = {"fmt": fmt, "__name__": "__prose__"}
    for kind, body, tags in cells:
        if kind == "code" and "prose" in tags:
            with contextlib.redirect_stdout(io.StringIO()):  # the notebook shows the prints
                exec(compile(body, "<prose cell>", "exec"), ns)  # noqa: S102 (our sources)
    return ns


def render(cells, name: str = "notebook"):
    """Return ``cells`` with every markdown placeholder replaced by its computed value."""
    if not any(kind == "markdown" and PLACEHOLDER.search(body) for kind, body, _ in cells):
        return cells
    ns = namespace(cells)

    def value(match):
        expr = match.group(1).strip()
        try:
            result = eval(expr, ns)  # noqa: S307 (our own sources)
        except Exception as exc:  # noqa: BLE001 - name the placeholder, then stop the build
            raise RuntimeError(f"{name}: placeholder {{{{ {expr} }}}} failed: {exc!r}") from exc
        return result if isinstance(result, str) else fmt(result, "g")

    return [
        (kind, PLACEHOLDER.sub(value, body) if kind == "markdown" else body, tags)
        for kind, body, tags in cells
    ]
