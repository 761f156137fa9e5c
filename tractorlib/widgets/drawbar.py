"""App of secs 14.4-14.5: drawbar pull, hitch height and slope -> axle reactions.

Painter, :func:`drawbar_app` and :func:`static_drawbar`; the compute they call (re-exported here) is
:mod:`tractorlib.widgets.compute.drawbar`.
"""

from __future__ import annotations

import functools
import math
import re

import matplotlib.artist
import matplotlib.text
import matplotlib.transforms
import numpy as np

from .. import _validate as v
from .. import drawing
from ..drawing.sketch import _ForceArrows
from ..errors import InputError
from . import _render
from ._base import (
    App,
    Painter,
    _need_widgets,
    _slider,
    _static_fig,
)
from .compute._common import (
    DEFAULT_DRAWBAR_ANGLE,
    _hitch_tractor,
    deg,
    kN,
)
from .compute._drawbar_sweep import _DRAWBAR_GRID, SweepHistory
from .compute.drawbar import (
    DrawbarResult,
    _checked,
    _compute_drawbar,
    compute_drawbar,
)

__all__ = ["DrawbarResult", "compute_drawbar", "drawbar_app", "static_drawbar"]

#: arrow length per newton of the free-body sketch, m/N: the 155 kN drawbar force of the
#: slider's top (150 kN at 15 deg) stays inside the axes
_ARROW_SCALE = 0.9 / 100e3


def _num(x, unit="kN", scale=kN, fmt="7.1f"):
    """``x / scale`` formatted, or a dash where it is not defined (never "nan kN")."""
    return (
        f"{x / scale:{fmt}} {unit}"
        if math.isfinite(x)
        else f"{'--':>{len(format(0.0, fmt))}} {unit}"
    )


class _Still(matplotlib.artist.Artist):
    """Artists that often stand still between frames (the tractor sketch), drawn as one.

    Drawn over the app's cached background; while :attr:`state` (what they show) is the
    one of the last draw, the pixels of their axes are put back as they were then, which
    is the same picture as drawing each of them again (they are clipped to their axes,
    and nothing is drawn there before them). Their z-order is the lowest of theirs; the
    free-body arrows and labels above them are drawn after.
    """

    def __init__(self, ax, artists):
        super().__init__()
        self.members = sorted(artists, key=lambda a: a.get_zorder())
        self.ax = ax
        self.state = None
        self._key = self._region = None
        self.set_zorder(self.members[0].get_zorder())
        self.set_figure(_render.root_figure(ax))
        for a in self.members:
            a.set_animated(True)  # never drawn on their own: through this artist only
        ax.add_artist(self)  # a full draw of the figure (savefig) draws them too

    def get_children(self):
        return list(self.members)

    def draw(self, renderer):
        key = (self.state, id(renderer), renderer.width, renderer.height, renderer.dpi)
        key += tuple(a.get_visible() for a in self.members)
        if _render.root_figure(self).canvas.is_saving():
            return  # savefig draws animated artists too: the axes draws the members itself
        if self._key is not None and key == self._key:
            renderer.restore_region(self._region)
            return
        for a in self.members:
            if a.get_visible():
                a.draw(renderer)
        x0, y0, x1, y1 = self.ax.bbox.extents
        box = matplotlib.transforms.Bbox.from_extents(x0 - 2, y0 - 2, x1 + 2, y1 + 2)
        self._region = renderer.copy_from_bbox(box)
        self._key = key


class _OpaqueOverlay(matplotlib.artist.Artist):
    """An opaque artist that never changes (the legend, framealpha 1), drawn over the
    moving lines from the pixels of its first draw.

    Its box covers what lies under it, so putting its pixels back is the same picture as
    drawing it again (up to the anti-aliased rim of its frame), at a copy's cost instead
    of a text layout per label.
    """

    def __init__(self, artist):
        super().__init__()
        self.artist = artist
        self._key = self._region = None
        self.set_zorder(artist.get_zorder())
        self.set_figure(artist.get_figure())
        artist.set_animated(True)  # drawn through this artist only

    def get_children(self):
        return [self.artist]

    def draw(self, renderer):
        key = (id(renderer), renderer.width, renderer.height, renderer.dpi)
        if self._key == key:
            renderer.restore_region(self._region)
            return
        self.artist.draw(renderer)
        x0, y0, x1, y1 = self.artist.get_window_extent(renderer).extents
        box = matplotlib.transforms.Bbox.from_extents(x0 - 1, y0 - 1, x1 + 1, y1 + 1)
        self._region = renderer.copy_from_bbox(box)
        self._key = key


class _Note(matplotlib.artist.Artist):
    """The limits note high on the left of the curves: lines of words around a number.

    It reads as the one multi-line text it stands for (left-aligned, the block's bottom
    at ``xy`` in axes coordinates, matplotlib's line spacing), but each line is drawn in
    pieces -- words, `` number``, words -- on one baseline, so that a new number lays out
    only its own few glyphs: matplotlib lays out a text it has not drawn before at some
    0.04 ms a glyph (a new 40-character line costs ~1.7 ms), while the words come from
    the canvas's cache of drawn texts. The pieces are placed by the widths of the line
    with its digits as zeros (the font's digits all have one width), each at whole
    pixels.
    """

    def __init__(self, ax, xy, fontsize):
        super().__init__()
        self.ax, self.xy = ax, xy
        self.lines = []  # [(words, " number", words), ...], the top line first
        self._pieces = []
        self.set_figure(_render.root_figure(ax))
        self.set_zorder(matplotlib.text.Text.zorder)
        self._prop = matplotlib.text.Text(0, 0, "", fontsize=fontsize).get_fontproperties()
        self._widths = {}
        self._layouts = {}
        # the note as one text, with its digits as zeros: the layout of the lines
        self._template = matplotlib.text.Text(
            0, 0, "", ha="left", va="bottom", fontproperties=self._prop
        )
        self._template.set_transform(matplotlib.transforms.IdentityTransform())
        self._template.set_figure(_render.root_figure(self))
        self._drawn = 0
        ax.add_artist(self)  # a full draw of the figure (savefig) draws it too

    def get_children(self):
        return [self._template] if self._drawn < 0 else self._pieces[: self._drawn]

    def set_lines(self, lines):
        """The note's lines, each ``(words, " number", words)`` (any piece may be "")."""
        self.lines = [tuple(parts) for parts in lines]

    def get_text(self):
        """The note as one text (what it reads)."""
        return "\n".join("".join(parts) for parts in self.lines)

    def _metrics(self, renderer, text):
        key = (text, renderer.dpi)
        hit = self._widths.get(key)
        if hit is None:
            hit = renderer.get_text_width_height_descent(text, self._prop, ismath=False)
            self._widths[key] = hit
        return hit

    def _piece(self, k):
        while len(self._pieces) <= k:
            t = matplotlib.text.Text(0, 0, "", ha="left", va="baseline", fontproperties=self._prop)
            t.set_transform(matplotlib.transforms.IdentityTransform())
            t.set_figure(_render.root_figure(self))
            self._pieces.append(t)
        return self._pieces[k]

    def draw(self, renderer):
        if not self.get_visible() or not self.lines:
            return
        zeros = [[_DIGIT.sub("0", p) for p in parts] for parts in self.lines]
        key = (tuple("".join(z) for z in zeros), renderer.dpi)
        starts = self._layouts.get(key)
        if starts is None:  # where matplotlib puts each line of the note (its baseline)
            self._template.set_text("\n".join(key[0]))
            starts = _render.line_starts(self._template, renderer)
            if starts is not None:
                self._layouts[key] = starts
        x0, y0 = self.ax.transAxes.transform(self.xy)
        if starts is None:  # the plain path: the note as one ordinary text
            self._template.set_text(self.get_text())
            self._template.set_position((x0, y0))
            self._template.draw(renderer)
            self._drawn = -1
            return
        k = 0
        for parts, zero, (lx, ly) in zip(self.lines, zeros, starts):
            done = ""
            for text, z in zip(parts, zero):
                if text:  # at the pen position after the pieces before it
                    x = lx + (self._metrics(renderer, done + z)[0] - self._metrics(renderer, z)[0])
                    piece = self._piece(k)
                    k += 1
                    piece.set_text(text)
                    piece.set_position((x0 + (x if done else lx), y0 + ly))
                    piece.draw(renderer)
                done += z
        self._drawn = k


#: a digit (the pieces of the note are placed by the widths of their digits as zeros)
_DIGIT = re.compile(r"[0-9]")


class _DrawbarPainter(Painter):
    def dynamic_artists(self):
        arts = [self.lf, self.lr, self.now, self.pf, self.pr, self.span, self.low, self.lim]
        arts += [self.legend_still]  # drawn after (over) the moving lines: never crossed
        arts += [self.still] if self.still is not None else []
        arts += self.arrows.all_artists() if self.arrows is not None else []
        return arts

    def setup(self, fig):
        self.ax, self.ax2 = fig.subplots(1, 2, gridspec_kw=dict(width_ratios=[1, 1.25]))
        ax = self.ax
        (self.lf,) = ax.plot([], [], "C2-", label="R_f front")
        (self.lr,) = ax.plot([], [], "C0-", label="R_r rear")
        self.now = ax.axvline(0, color="k", lw=1)
        (self.pf,) = ax.plot([], [], "C2o")
        (self.pr,) = ax.plot([], [], "C0o")
        self.span = ax.axvspan(160, 170, color="C3", alpha=0.12)
        self.low = ax.axvspan(-2, -1, color="C4", alpha=0.12)
        # the limits note sits high on the left, above the reaction curves (which start
        # stay below about 130 kN); the message is shown above the figure, not on it
        self.lim = _Note(ax, (0.02, 0.86), fontsize=9)
        ax.set_xlim(0, _DRAWBAR_GRID[-1] / kN)
        ax.set_ylim(0, 160)  # headroom: the limits note stays above the curves
        ax.set_xlabel("drawbar pull P cos(alpha) (kN)")
        ax.set_ylabel("axle reaction (kN)")
        self.legend = ax.legend(loc="lower right", fontsize=8, framealpha=1.0)
        self.legend_still = _OpaqueOverlay(self.legend)
        ax.grid(alpha=0.3)
        self.sketch = None
        self.still = None  # the sketch's artists as one, kept as pixels while it stands
        self.arrows = None  # the free-body arrows, made on the first draw and then moved

    def draw(self, r):
        top = _DRAWBAR_GRID[-1] / kN
        if r.pulls is not None:
            self.lf.set_data(r.pulls / kN, r.R_f_sweep / kN)
            self.lr.set_data(r.pulls / kN, r.R_r_sweep / kN)
        x = r.drawbar_pull / kN
        self.now.set_xdata([x, x])
        self.pf.set_data([x], [r.R_f / kN])
        self.pr.set_data([x], [r.R_r / kN])
        mp = r.max_pull if r.max_pull is not None else math.inf
        lo = r.min_pull if r.min_pull is not None else 0.0
        lo = lo if math.isfinite(lo) else top * kN  # nothing solvable: all shaded
        xm = min(mp, top * kN) / kN
        self.span.set_x(xm)
        self.span.set_width(top - xm + 1)
        self.low.set_x(-1.0)
        self.low.set_width(lo / kN + 1.0 if lo > 0 else 0.0)
        self.low.set_visible(lo > 0)  # an empty span draws nothing: not drawn at all
        notes = []  # (words, " number", words): only the number is laid out anew
        if lo > 0 and math.isfinite(r.min_pull or math.nan):
            notes.append(("min pull", f" {lo / kN:.1f}", f" kN (below: {r.lower_limit})"))
        if r.min_pull is not None and not math.isfinite(r.min_pull):
            notes.append((f"no pull possible in gear {r.gear}: {r.limited_by}", "", ""))
        elif math.isfinite(mp):
            notes.append(("max pull", f" {mp / kN:.1f}", f" kN, limited by {r.limited_by or '?'}"))
        else:
            notes.append(("no upper limit in range", "", ""))
        self.lim.set_lines(notes)
        ax2 = self.ax2
        t = _hitch_tractor(self.tractor, r.hitch_height)
        if self.sketch is None:
            self.sketch = drawing.draw_tractor(ax2, t, slope=r.slope, alpha=0.7)
            ax2.set_xlim(-2.6, t.wheelbase + 1.4)
            ax2.set_ylim(-1.0, 3.6)
            ax2.set_xticks([])
            ax2.set_yticks([])
            ax2.set_xlabel("")
            ax2.set_ylabel("")
        elif self.sketch.tractor is not t:  # another hitch: the same artists, moved
            self.sketch.set_tractor(t)
        self.sketch.update(0.0, 0.0, r.slope)
        if self.still is None:
            self.still = _Still(ax2, self.sketch.artists)
        self.still.state = (t, r.slope)
        forces = {"W": t.weight, "R_f": r.R_f, "R_r": r.R_r}
        forces["P"] = r.drawbar_pull / math.cos(r.drawbar_angle)
        # as drawing.draw_forces draws them (a force that is zero or not defined here is
        # not drawn), on the same artists moved from frame to frame
        mags = {k: val for k, val in forces.items() if math.isfinite(val) and val != 0.0}
        if self.arrows is None:
            self.arrows = _ForceArrows(ax2, list(forces), 9, math_labels=False, bare=True)
        self.arrows.update(t, mags, r.drawbar_angle, r.slope, _ARROW_SCALE, self.sketch, False)
        # R_r's label beside the middle of its arrow: at the head it sat on the drawbar line
        label = self.arrows.artists["R_r"][1]
        if label.get_visible():  # the arrow starts at the rear contact, along the normal
            half = 0.5 * abs(r.R_r) * _ARROW_SCALE
            label.set_position((-half * math.sin(r.slope) + 0.08, half * math.cos(r.slope)))
            label.set_verticalalignment("center")
            label.set_horizontalalignment("left")
        lines = [
            f"R_f  {_num(r.R_f)}   (no pull {_num(r.R_f0, fmt='.1f')})",
            f"R_r  {_num(r.R_r)}   (no pull {_num(r.R_r0, fmt='.1f')})",
            f"transfer off front {_num(r.transfer, fmt='6.1f')}",
            f"front-lift margin {_num(r.lift_margin, fmt='6.1f')}",
            f"(P_s cos a = {_num(r.stability_pull, fmt='.1f')})",
        ]
        self.info.set_text("\n".join(lines))


def drawbar_app(tractor=None, gear=3, drawbar_angle=DEFAULT_DRAWBAR_ANGLE, cone_index=1750e3):
    """App (secs 14.4-14.5): drawbar pull, hitch height and slope -> axle reactions.

    Sliders: drawbar pull (kN), hitch height above ground (m), slope (deg). Shows R_f and
    R_r against the pull with the current point, the shaded range beyond the largest pull
    and whether stability (front wheels lift), traction or engine power limits it, and a
    free-body sketch with the reactions and the drawbar force.

    Parameters
    ----------
    tractor : Tractor, optional -- default the homework tractor
    gear, drawbar_angle, cone_index : fixed settings passed to :func:`compute_drawbar`
        (checked here, with the ranges given there)

    Returns
    -------
    App

    Examples
    --------
    >>> app = drawbar_app()
    >>> app.set(drawbar_pull=20.0)          # slider units: kN
    >>> app.result.status
    'ok'
    """
    _need_widgets()
    t, _, _, drawbar_angle, gear, cone_index = _checked(
        tractor, 0.0, 0.0, gear, drawbar_angle, cone_index
    )
    hh = round(t.r_r - t.hitch.below, 3)
    controls = {
        "drawbar_pull": _slider("float", 20.0, 0.0, 150.0, 1.0, "drawbar pull (kN)", "kN", ".0f"),
        "hitch_height": _slider("float", hh, 0.2, 1.2, 0.01, "hitch height (m)", "m", ".2f"),
        "slope": _slider("float", 0.0, -15.0, 30.0, 0.5, "slope (deg)", "deg", ".1f"),
    }

    def to_si(r):
        return dict(
            drawbar_pull=r["drawbar_pull"] * kN,
            hitch_height=r["hitch_height"],
            slope=r["slope"] * deg,
        )

    # the app's own sweep history: it orders the sweeps' work as the sliders move
    compute = functools.partial(_compute_drawbar, history=SweepHistory())
    return App(
        "drawbar",
        compute,
        controls,
        to_si,
        _DrawbarPainter(tractor),
        (10.5, 4.0),
        tractor,
        dict(gear=gear, drawbar_angle=drawbar_angle, cone_index=cone_index),
        prefetch=("hitch_height", "slope"),
    )


def _sequence(name, values, lo, hi, unit, open_ends=False, most=6):
    """``values`` as a list of 1 to ``most`` floats within [lo, hi] (or open)."""
    a = np.asarray(v.in_range(name, values, lo, hi, unit, open_ends, open_ends))
    if a.ndim != 1 or not 1 <= a.size <= most:
        raise InputError(name, values, f"a sequence of 1 to {most} values in {unit}")
    return [float(x) for x in a]


def static_drawbar(tractor=None, hitch_heights=(0.55, 0.85), slopes_deg=(0.0, 10.0), gear=3):
    """Static twin of :func:`drawbar_app`: R_f and R_r against the pull, small multiples.

    One panel per slope; one pair of curves per hitch height, each ending at its
    largest pull, marked with the limit that sets it.

    Parameters
    ----------
    tractor : Tractor, optional
    hitch_heights : sequence of float, m -- 1 to 6 of them, each 0.05 m ... ``r_r + 1`` m
    slopes_deg : sequence of float, deg -- one panel each, 1 to 6 of them, each within
        +-45 deg
    gear : int

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = static_drawbar()
    >>> len(fig.axes)
    2
    """
    t, _, _, _, gear, _ = _checked(tractor, 0.0, 0.0, gear, DEFAULT_DRAWBAR_ANGLE, 1750e3)
    hitch_heights = _sequence("hitch_heights", hitch_heights, 0.05, t.r_r + 1.0, "m")
    slopes_deg = _sequence("slopes_deg", slopes_deg, -45.0, 45.0, "deg", open_ends=True)
    fig, axes = _static_fig(ncols=len(slopes_deg))
    axes = np.atleast_1d(axes)
    for ax, sd in zip(axes, slopes_deg):
        for k, hh in enumerate(hitch_heights):
            r = compute_drawbar(0.0, hitch_height=hh, slope=sd * deg, gear=gear, tractor=t)
            ok = r.status_sweep == "ok"
            x = r.pulls[ok] / kN
            ax.plot(x, r.R_f_sweep[ok] / kN, f"C{k}-", label=f"R_f, hitch {hh:.2f} m")
            ax.plot(x, r.R_r_sweep[ok] / kN, f"C{k}--", label=f"R_r, hitch {hh:.2f} m")
            if math.isfinite(r.max_pull):
                ax.axvline(r.max_pull / kN, color=f"C{k}", lw=0.8, ls=":")
                ax.text(r.max_pull / kN, 5 + 12 * k, f" {r.limited_by}", color=f"C{k}", fontsize=8)
        ax.set_title(f"slope {sd:g} deg, gear {gear}", fontsize=10)
        ax.set_xlabel("drawbar pull (kN)")
        ax.set_ylabel("axle reaction (kN)")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    return fig
