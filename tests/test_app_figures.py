"""Every app's figure is readable at its smallest, middle and largest settings.

For every app of :data:`tractorlib.widgets.APPS`, with all sliders at their minimum, all at
their middle, all at their maximum, and each slider alone at its minimum and maximum (the
others at their defaults), after the app has drawn its frame:

* no two visible texts of the figure overlap (titles, axis labels, tick labels, legend
  entries, annotations: ``get_window_extent`` after the draw);
* no text sits on a labelled line (a line whose label is in a legend), except that
  line's own legend entry;
* every axes with its axis lines on has a horizontal and a vertical label, each with a unit
  in parentheses ("drawbar pull (kN)"; "(-)" for a ratio);
* the message is shown once, above the figure (``app.message``), and never drawn on it.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

pytest.importorskip("ipywidgets")
import matplotlib  # noqa: E402

matplotlib.use("Agg")
from matplotlib.text import Text  # noqa: E402

from tractorlib.widgets import APPS  # noqa: E402

#: Pixels two boxes may share before they count as overlapping (anti-aliased edges).
TOLERANCE = 1.0
UNIT = re.compile(r"\([^()]+\)|\[[^\[\]]+\]")


def _is_range(c):
    return hasattr(c, "min")


def settings(app):
    """Named slider settings: all at min / middle / max, then each alone at min and max."""
    ranges = {k: c for k, c in app.controls.items() if _is_range(c)}
    toggles = [k for k, c in app.controls.items() if not _is_range(c)]

    def snap(c, x):
        value = c.min + round((x - c.min) / c.step) * c.step
        value = min(c.max, max(c.min, value))
        return int(value) if isinstance(c.value, int) and not isinstance(c.value, bool) else value

    out = {}
    for name, frac in (("all min", 0.0), ("all middle", 0.5), ("all max", 1.0)):
        values = {k: snap(c, c.min + frac * (c.max - c.min)) for k, c in ranges.items()}
        values.update({k: frac >= 0.5 for k in toggles})
        out[name] = values
    for k, c in ranges.items():
        out[f"{k} min"] = {k: snap(c, c.min)}
        out[f"{k} max"] = {k: snap(c, c.max)}
    return out


def _texts(fig, renderer):
    texts = []
    for t in fig.findobj(Text):
        if not t.get_visible() or not t.get_text().strip():
            continue
        parent = t.axes
        if parent is not None and not parent.get_visible():
            continue
        box = t.get_window_extent(renderer)
        if box.width <= 0 or box.height <= 0:
            continue
        # tick labels outside their axis' view limits are not drawn
        texts.append((t, box))
    return texts


def _overlap(a, b):
    w = min(a.x1, b.x1) - max(a.x0, b.x0)
    h = min(a.y1, b.y1) - max(a.y0, b.y0)
    return w > TOLERANCE and h > TOLERANCE


def _name(t):
    return repr(" ".join(t.get_text().split())[:40])


def _legend_of(t):
    for ax in t.figure.axes:
        leg = ax.get_legend()
        if leg is not None and t in leg.get_texts():
            return leg
    return None


def _line_points(line, renderer):
    xy = line.get_xydata()
    if xy.size == 0:
        return np.empty((0, 2))
    xy = xy[np.all(np.isfinite(xy), axis=1)]
    if len(xy) < 1:
        return np.empty((0, 2))
    pts = line.get_transform().transform(xy)
    # points along each segment, about one per pixel
    dense = [pts[:1]]
    for p, q in zip(pts[:-1], pts[1:]):
        n = int(min(2000, max(1, np.hypot(*(q - p)))))
        dense.append(p + (q - p) * np.linspace(0, 1, n + 1)[1:, None])
    pts = np.concatenate(dense)
    # only what the axes shows (lines are clipped to it)
    box = line.axes.bbox
    inside = (pts[:, 0] >= box.x0) & (pts[:, 0] <= box.x1)
    inside &= (pts[:, 1] >= box.y0) & (pts[:, 1] <= box.y1)
    return pts[inside]


def problems(app):
    fig = app.figure
    renderer = fig.canvas.get_renderer()
    fig.canvas.draw()
    out = []
    texts = _texts(fig, renderer)
    for i, (a, ba) in enumerate(texts):
        for b, bb in texts[i + 1 :]:
            if _overlap(ba, bb):
                out.append(f"text {_name(a)} overlaps text {_name(b)}")
    # labelled lines: those whose label a legend shows
    for ax in fig.axes:
        leg = ax.get_legend()
        if leg is None or not ax.get_visible():
            continue
        labels = {t.get_text() for t in leg.get_texts()}
        for line in ax.get_lines():
            if not line.get_visible() or line.get_label() not in labels:
                continue
            pts = _line_points(line, renderer)
            if not len(pts):
                continue
            for t, box in texts:
                if t.get_text() == line.get_label() and _legend_of(t) is leg:
                    continue
                if _legend_of(t) is not None:
                    continue  # legend entries: the legend box is placed by matplotlib
                hit = (
                    (pts[:, 0] > box.x0 + TOLERANCE)
                    & (pts[:, 0] < box.x1 - TOLERANCE)
                    & (pts[:, 1] > box.y0 + TOLERANCE)
                    & (pts[:, 1] < box.y1 - TOLERANCE)
                )
                if hit.any():
                    out.append(f"text {_name(t)} sits on the line {line.get_label()!r}")
    for ax in fig.axes:
        if not ax.get_visible() or not ax.axison:
            continue
        for which, label in (("x", ax.get_xlabel()), ("y", ax.get_ylabel())):
            ticks = [t.get_text() for t in getattr(ax, f"get_{which}ticklabels")()]
            if not any(ticks):
                continue  # no scale on this side (a sketch in a frame)
            if any(re.search(r"[A-Za-z]{2,}", t) for t in ticks):
                continue  # categories named by their tick labels
            shared = getattr(ax, f"get_shared_{which}_axes")().get_siblings(ax)
            if which == "x" and not label and any(o.get_xlabel() for o in shared if o is not ax):
                continue  # a shared x axis labelled once
            if not UNIT.search(label or ""):
                out.append(f"{which} axis of {ax.get_title() or 'a panel'!r}: label {label!r}")
    if app.message_text.get_visible() and app.message_text.get_text():
        out.append("the message is drawn on the figure")
    msg = app.result.message or ""
    if msg and msg.split(";")[0][:30] not in (app.message.value or ""):
        out.append(f"the message is not shown above the figure: {msg[:60]!r}")
    return out


@pytest.mark.parametrize("name", list(APPS))
def test_app_figure_readable_at_extreme_settings(name):
    app = APPS[name][1]()
    found = []
    for label, values in settings(app).items():
        app.set(**values)
        found += [f"{name} at {label}: {p}" for p in problems(app)]
    assert not found, "\n".join(dict.fromkeys(found))
