"""Text alternatives of the book's matplotlib figures (run in every notebook kernel of the book).

``book_ext`` copies this file into the IPython profile of the book build as a startup file.
It wraps ``matplotlib_inline``'s figure metadata so that every figure a notebook shows carries
``{"image/png": {"alt": <description>}}`` in its output; ``book_ext`` gives that text to the
``<img alt>`` of the page. The description says what the figure shows, read from the figure
itself: each panel's title, its axes with their labels and ranges, the labelled lines (legend)
and the other texts on it.

>>> import matplotlib
>>> matplotlib.use("Agg")
>>> import matplotlib.pyplot as plt
>>> fig, ax = plt.subplots()
>>> _ = ax.plot([0, 10], [0, 5], label="pull")
>>> _ = ax.set(title="drawbar", xlabel="slip (%)", ylabel="pull (kN)", xlim=(0, 10), ylim=(0, 5))
>>> _ = ax.legend()
>>> describe_figure(fig)
'Figure: drawbar; horizontal axis slip (%) from 0 to 10, vertical axis pull (kN) from 0 to 5; lines: pull.'
"""

from __future__ import annotations

#: Longest description (characters); longer ones end with "...".
MAX_CHARS = 900


def _clean(text: str) -> str:
    text = " ".join(str(text).split())
    return text.replace("$", "")


def _number(x: float) -> str:
    return f"{x:.3g}"


def _axis(name: str, label: str, lo: float, hi: float) -> str:
    label = _clean(label)
    lo, hi = sorted((lo, hi))
    return f"{name} axis {label + ' ' if label else ''}from {_number(lo)} to {_number(hi)}"


def _panel(ax) -> str:
    parts = []
    title = " ".join(_clean(t.get_text()) for t in (ax._left_title, ax.title, ax._right_title))
    title = title.strip()
    axes_on = ax.axison and (ax.get_xlabel() or ax.get_ylabel() or ax.get_xticks().size)
    if axes_on:
        axes = [_axis("horizontal", ax.get_xlabel(), *ax.get_xlim())]
        axes.append(_axis("vertical", ax.get_ylabel(), *ax.get_ylim()))
        parts.append(", ".join(axes))
    else:
        parts.append("a drawing")
    legend = ax.get_legend()
    labels = [_clean(t.get_text()) for t in legend.get_texts()] if legend else []
    if labels:
        parts.append("lines: " + ", ".join(labels))
    texts = [_clean(t.get_text()) for t in ax.texts if t.get_visible() and t.get_text().strip()]
    if texts:
        parts.append("marked: " + ", ".join(texts[:8]) + (" ..." if len(texts) > 8 else ""))
    return (title + "; " if title else "") + "; ".join(parts)


def describe_figure(fig) -> str:
    """One sentence (or a few) saying what ``fig`` shows: panel titles, axes, lines, texts."""
    axes = [ax for ax in fig.axes if ax.get_visible() and ax.get_label() != "<colorbar>"]
    head = _clean(fig._suptitle.get_text()) if getattr(fig, "_suptitle", None) else ""
    panels = [_panel(ax) for ax in axes]
    if len(panels) == 1:
        body = panels[0]
    else:
        body = f"{len(panels)} panels. " + " ".join(
            f"Panel {i + 1}: {p}." for i, p in enumerate(panels)
        )
    text = "Figure: " + (head + ". " if head else "") + body
    text = text if text.endswith(".") else text + "."
    return text if len(text) <= MAX_CHARS else text[: MAX_CHARS - 4].rstrip() + " ..."


def install() -> None:
    """Make the inline backend put the description into each figure's output metadata:
    for figures it shows (``plt.show``, the end of a cell) and for figures displayed as
    values (``display(fig)``, a figure as a cell's last expression: IPython's PNG formatter,
    which may return ``(data, metadata)``)."""
    try:
        from IPython.core import pylabtools
        from matplotlib_inline import backend_inline
    except ImportError:  # no inline backend: nothing to describe
        return

    def described(printer):
        def print_figure(fig, *args, **kwargs):
            data = printer(fig, *args, **kwargs)
            if data is None or isinstance(data, tuple):
                return data
            try:
                return data, {"alt": describe_figure(fig)}
            except Exception:  # a figure we cannot read: the image as it was
                return data

        return print_figure

    # for formatters registered from now on, and for the one registered already
    pylabtools.print_figure = described(pylabtools.print_figure)
    try:
        from IPython import get_ipython
        from matplotlib.figure import Figure

        png = get_ipython().display_formatter.formatters["image/png"]
        png.for_type(Figure, described(png.lookup_by_type(Figure)))
    except (AttributeError, KeyError, ImportError):  # no kernel, or no figure formatter yet
        pass
    original = backend_inline._fetch_figure_metadata

    def with_alt(fig):
        meta = original(fig) or {}
        try:
            alt = describe_figure(fig)
        except Exception:  # a figure we cannot read: keep the output as it was
            return meta or None
        return {**meta, "image/png": {**meta.get("image/png", {}), "alt": alt}}

    backend_inline._fetch_figure_metadata = with_alt


if __name__ == "__main__":  # run as an IPython startup file
    install()
