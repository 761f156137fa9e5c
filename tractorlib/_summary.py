"""How the data classes print: one summary line (``repr``) and a small HTML table.

:func:`_num` writes a number to four significant digits; :class:`_Summary` is the mixin
the dataclasses of :mod:`tractorlib.components` and :mod:`tractorlib.tractor` share.
"""

import html
import math


def _num(x, unit=""):
    """A number to 4 significant digits (no trailing zeros, no exponent from 1e-3 to 1e6).

    >>> _num(0.9070, "m"), _num(10188.3, "kg"), _num(30889.0 / 1e3, "kN"), _num(2.5e-5)
    ('0.907 m', '10188 kg', '30.89 kN', '2.5e-05')
    """
    x = float(x)
    if x == 0 or not math.isfinite(x) or not 1e-3 <= abs(x) < 1e6:
        text = f"{x:.4g}"
    else:
        text = f"{x:.{max(0, 3 - math.floor(math.log10(abs(x))))}f}"
        text = text.rstrip("0").rstrip(".") if "." in text else text
    return f"{text} {unit}".rstrip()


class _Summary:
    """One-line ``repr`` and a small HTML table (``_repr_html_``) for the data classes.

    A subclass gives ``_line()``, the text inside ``Name(...)``, and ``_rows()``, the
    (label, text) pairs of its table. The dataclasses are declared with ``repr=False`` so
    that :func:`dataclasses.dataclass` keeps these; equality and hashing are unchanged.
    """

    def _line(self):
        raise NotImplementedError

    def _rows(self):
        return [("", self._line())]

    def __repr__(self):
        return f"{type(self).__name__}({self._line()})"

    def _repr_html_(self):
        cells = "".join(
            f"<tr><td>{html.escape(k)}</td><td>{html.escape(str(val))}</td></tr>"
            for k, val in self._rows()
        )
        title = html.escape(type(self).__name__)
        return f"<table><caption style='text-align:left'><b>{title}</b></caption>{cells}</table>"
