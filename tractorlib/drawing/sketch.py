"""Side-view tractor sketches and free-body arrows: the core of :mod:`tractorlib.drawing`,
whose page gives the geometry, the plot coordinates and the sign conventions (sec. 14.3).

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from tractorlib import load_tractor
>>> from tractorlib.drawing.sketch import double_exposure
>>> fig = double_exposure(load_tractor(), pitch=0.2)
>>> len(fig.axes)
1
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Circle, FancyArrowPatch, Polygon

from .. import _validate as v
from ..errors import InputError
from ..plotting._common import (
    DRAW_SIZE,
    _check_axes,
    _flags,
    _shown,
    _state,
    _style,
    _text,
    _tractor,
)

__all__ = [
    "TractorSketch",
    "sketch_points",
    "draw_tractor",
    "draw_forces",
    "free_body_diagram",
    "double_exposure",
    "FORCE_NAMES",
]

#: Force names :func:`draw_forces` knows, in drawing order.
FORCE_NAMES = ("W", "R_f", "R_r", "F_r", "F_f", "TF_f", "TF_r", "P")

_FORCE_COLORS = {
    "W": "k",
    "R_f": "C2",
    "R_r": "C2",
    "F_r": "C3",
    "F_f": "C3",
    "TF_f": "C4",
    "TF_r": "C4",
    "P": "C1",
}


def _rot(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s], [s, c]])


def _body_outline(tractor):
    """Chassis outline in the body frame (origin at the rear-axle centre), m."""
    r, rf, L = tractor.r_r, tractor.r_f, tractor.wheelbase
    yf = rf - r  # front-axle centre relative to the rear one
    return np.array(
        [
            (-0.45 * r, -0.12 * r),
            (-0.45 * r, 0.55 * r),
            (-0.35 * r, 1.25 * r),  # cab roof, rear
            (0.45 * r, 1.25 * r),  # cab roof, front
            (0.55 * r, 0.50 * r),  # windscreen foot
            (L + 0.45 * rf, yf + 0.80 * rf),  # hood, front top
            (L + 0.65 * rf, yf + 0.10 * rf),  # grille foot
            (L - 0.2 * rf, yf - 0.05 * rf),
            (0.5 * r, -0.12 * r),
        ]
    )


def _ax_or_new(ax):
    return None if ax is None else _check_axes(ax)


def sketch_points(tractor):
    """Body-frame reference points of the sketch (origin at the rear-axle centre), m.

    Returns
    -------
    dict
        ``rear_axle``, ``front_axle``, ``cg``, ``hitch`` (2-vectors) and ``outline``
        (N x 2 array), all at theta = 0 on level ground.

    >>> from tractorlib import load_tractor
    >>> p = sketch_points(load_tractor())
    >>> [round(float(c), 4) for c in p["cg"]]
    [1.1965, 0.1913]
    """
    _tractor(tractor)
    return {
        "rear_axle": np.array([0.0, 0.0]),
        "front_axle": np.array([tractor.wheelbase, tractor.r_f - tractor.r_r]),
        "cg": np.array([tractor.cg_ahead, tractor.cg_height]),
        "hitch": np.array([-tractor.hitch.behind, -tractor.hitch.below]),
        "outline": _body_outline(tractor),
    }


class TractorSketch:
    """The artists of one drawn tractor, movable without redrawing.

    Made by :func:`draw_tractor`. Call :meth:`update` with a new pitch and bounce (and,
    optionally, slope) to move every artist with ``set_xy``/``set_data``; this is what the
    animations and the widgets do each frame.

    Attributes
    ----------
    body : matplotlib.patches.Polygon -- the chassis outline
    rear_wheel, front_wheel : matplotlib.patches.Circle
    cg : Line2D -- the CG marker; ``hitch`` : Line2D -- drawbar link and hitch point
    ground : Line2D -- the ground line
    artists : list -- every artist above (for FuncAnimation blitting)
    """

    def __init__(
        self,
        ax,
        tractor,
        pitch,
        bounce,
        slope,
        pivot,
        color,
        linestyle,
        alpha,
        show_cg,
        show_hitch,
        show_ground,
    ):
        _check_axes(ax)
        _tractor(tractor)
        pivot = v.choice("pivot", pivot, ("rear_axle", "cg"))
        pitch, bounce, slope = _state(pitch, bounce, slope)
        alpha = _style(color, linestyle, alpha)
        show_cg, show_hitch, show_ground = _flags(
            show_cg=show_cg, show_hitch=show_hitch, show_ground=show_ground
        )
        self.ax, self.tractor, self.pivot = ax, tractor, pivot
        self._pts = sketch_points(tractor)
        kw = dict(ec=color, ls=linestyle, alpha=alpha, lw=1.6)
        self.body = Polygon(
            self._pts["outline"], closed=True, fc=color if linestyle == "-" else "none", **kw
        )
        if linestyle == "-":
            self.body.set_facecolor((*_rgb(color), 0.25 * alpha))
        self.rear_wheel = Circle((0, 0), tractor.r_r, fc="none", **kw)
        self.front_wheel = Circle((0, 0), tractor.r_f, fc="none", **kw)
        for p in (self.body, self.rear_wheel, self.front_wheel):
            ax.add_patch(p)
        (self.hubs,) = ax.plot([], [], "o", color=color, ms=3, alpha=alpha)
        (self.hitch,) = ax.plot(
            [],
            [],
            color=color,
            lw=2.5,
            ls=linestyle,
            alpha=alpha,
            marker="o",
            markevery=[1],
            ms=5,
            visible=show_hitch,
        )
        (self.cg,) = ax.plot(
            [], [], "o", mfc="w", mec="k", ms=11, mew=1.5, alpha=alpha, visible=show_cg, zorder=5
        )
        (self.cg_cross,) = ax.plot(
            [], [], "+", color="k", ms=11, mew=1.5, alpha=alpha, visible=show_cg, zorder=6
        )
        (self.ground,) = ax.plot([], [], "-", color="0.3", lw=1.2, visible=show_ground)
        self.artists = [
            self.body,
            self.rear_wheel,
            self.front_wheel,
            self.hubs,
            self.hitch,
            self.cg,
            self.cg_cross,
            self.ground,
        ]
        self.update(pitch, bounce, slope)

    def set_tractor(self, tractor):
        """Redraw the sketch for another ``tractor`` (e.g. a moved hitch), keeping its state.

        Replaces the body-frame points (:func:`sketch_points`) and the wheel radii, then
        moves every artist to the current pitch, bounce and slope.

        Parameters
        ----------
        tractor : Tractor

        Returns
        -------
        list -- the changed artists (as :meth:`update`)

        Examples
        --------
        >>> import matplotlib.pyplot as plt
        >>> from tractorlib import load_tractor
        >>> from tractorlib.tractor import Hitch
        >>> t = load_tractor()
        >>> fig, ax = plt.subplots()
        >>> sk = draw_tractor(ax, t)
        >>> _ = sk.set_tractor(t.with_hitch(Hitch(t.hitch.behind, t.hitch.below - 0.2)))
        >>> round(float(sk.points["hitch"][1] - t.r_r + t.hitch.below), 3)   # 0.2 m higher
        0.2
        >>> plt.close(fig)
        """
        self._pts = sketch_points(tractor)
        self.tractor = tractor
        self.rear_wheel.set_radius(tractor.r_r)
        self.front_wheel.set_radius(tractor.r_f)
        return self.update(self.pitch, self.bounce, self.slope)

    def transform(self, body_xy, pitch=None, bounce=None, slope=None):
        """Plot coordinates of body-frame points (N x 2, m, abs <= 100, at most 10 000
        points) at the given (or current) state: ``pitch``, ``bounce``, ``slope`` as
        :meth:`update`."""
        pts = np.atleast_2d(np.asarray(v.in_range("body_xy", body_xy, -DRAW_SIZE, DRAW_SIZE, "m")))
        if pts.ndim != 2 or pts.shape[1] != 2 or not 1 <= pts.shape[0] <= 10_000:
            raise InputError("body_xy", _shown(body_xy), "1 to 10 000 points (x, y), shape (N, 2)")
        pitch, bounce, slope = _state(pitch, bounce, slope, optional=("pitch", "bounce", "slope"))
        pitch = self.pitch if pitch is None else pitch
        bounce = self.bounce if bounce is None else bounce
        slope = self.slope if slope is None else slope
        t = self.tractor
        if self.pivot == "rear_axle":
            centre = np.zeros(2)
        else:
            centre = self._pts["cg"]
        moved = (pts - centre) @ _rot(pitch).T + centre
        moved = moved + np.array([0.0, t.r_r - bounce])  # to ground frame, then bounce down
        return moved @ _rot(slope).T

    def update(self, pitch=0.0, bounce=0.0, slope=None):
        """Move the sketch to ``pitch`` (rad, nose-up +, abs <= 2 pi), ``bounce`` (m, down +,
        abs <= 100), ``slope`` (rad, abs < pi/2; None keeps the current one).

        Returns the list of changed artists.
        """
        self.pitch, self.bounce, slope = _state(pitch, bounce, slope, optional=("slope",))
        if slope is not None or not hasattr(self, "slope"):
            self.slope = slope or 0.0
        p = self._pts
        self.body.set_xy(self.transform(p["outline"]))
        ra, fa, cg, hi = self.transform(
            np.vstack([p["rear_axle"], p["front_axle"], p["cg"], p["hitch"]])
        )
        self.rear_wheel.set_center(tuple(ra))
        self.front_wheel.set_center(tuple(fa))
        self.hubs.set_data([ra[0], fa[0]], [ra[1], fa[1]])
        self.hitch.set_data([ra[0], hi[0]], [ra[1], hi[1]])
        self.cg.set_data([cg[0]], [cg[1]])
        self.cg_cross.set_data([cg[0]], [cg[1]])
        g = np.array([[-1.5, 0.0], [self.tractor.wheelbase + 1.5, 0.0]]) @ _rot(self.slope).T
        self.ground.set_data(g[:, 0], g[:, 1])
        self.points = {"rear_axle": ra, "front_axle": fa, "cg": cg, "hitch": hi}
        return self.artists


def _rgb(color):
    from matplotlib.colors import to_rgb

    return to_rgb(color)


def _setup_axes(ax, tractor, margin=0.6):
    L = tractor.wheelbase
    ax.set_aspect("equal")
    ax.set_xlim(-tractor.hitch.behind - margin - 0.8, L + tractor.r_f + margin + 0.3)
    ax.set_ylim(-0.4, 2.4 * tractor.r_r + 0.6)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def draw_tractor(
    ax,
    tractor,
    pitch=0.0,
    bounce=0.0,
    slope=0.0,
    pivot="rear_axle",
    color="C0",
    linestyle="-",
    alpha=1.0,
    show_cg=True,
    show_hitch=True,
    show_ground=True,
):
    """Draw a side-view sketch of ``tractor`` on ``ax`` and return a :class:`TractorSketch`.

    Parameters
    ----------
    ax : matplotlib Axes
    tractor : Tractor
    pitch : float, rad -- rotation from the static attitude, nose-up positive (theta),
        abs(pitch) <= 2 pi
    bounce : float, m -- downward displacement (Z, positive down), abs(bounce) <= 100
    slope : float, rad -- ground slope beta, positive facing uphill, abs(slope) < pi/2
    pivot : {"rear_axle", "cg"} -- the point the pitch turns about: the rear-axle centre
        (rearward overturn, sec. 14.6; the rear wheel stays put) or the tractor CG
        (bounce--pitch vibration, sec. 14.7; the whole tractor moves rigidly)
    color, linestyle, alpha : style -- a matplotlib colour, a line style (``"-"``,
        ``"--"``, ``"-."``, ``":"`` or their names), 0 <= alpha <= 1; a non-solid line
        style draws an unfilled outline
    show_cg, show_hitch, show_ground : bool -- True or False

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from tractorlib import load_tractor
    >>> fig, ax = plt.subplots()
    >>> sk = draw_tractor(ax, load_tractor(), pitch=0.1)
    >>> round(float(sk.points["rear_axle"][1]), 4)     # rear axle stays at r_r
    0.8914
    >>> _ = sk.update(pitch=0.0)
    >>> plt.close(fig)
    """
    sk = TractorSketch(
        ax,
        tractor,
        pitch,
        bounce,
        slope,
        pivot,
        color,
        linestyle,
        alpha,
        show_cg,
        show_hitch,
        show_ground,
    )
    if not ax.get_xlabel():
        _setup_axes(ax, tractor)
    return sk


def _get_force(forces, name):
    if isinstance(forces, dict):
        return forces.get(name)
    return getattr(forces, name, None)


def draw_forces(
    ax,
    tractor,
    forces,
    drawbar_angle=0.0,
    slope=0.0,
    scale=None,
    sketch=None,
    fontsize=9,
    math_labels=True,
    values=True,
):
    """Draw labelled free-body arrows at their points of action (Figs 14.3-14.5).

    Parameters
    ----------
    ax : Axes
    tractor : Tractor
    forces : dict or result object
        Magnitudes in N under any of the names in :data:`FORCE_NAMES` (``W``, ``R_f``,
        ``R_r``, ``F_r``, ``F_f``, ``TF_f``, ``TF_r``, ``P``), as dict keys or attributes;
        missing or zero forces are not drawn. ``W`` defaults to ``tractor.weight``.
        Each a single real number, abs <= 1e9 N.
    drawbar_angle : float, rad -- alpha, the drawbar force's inclination below the ground,
        abs(alpha) <= pi/2
    slope : float, rad -- beta (as in :func:`draw_tractor`)
    scale : float, m/N, optional -- arrow length per newton, 0 < scale <= 1; default makes
        the largest arrow 40 % of the wheelbase
    sketch : TractorSketch, optional -- where the points of action are (default: the
        tractor at rest on the slope)
    fontsize : float -- label size, 1 to 100 pt
    math_labels : bool -- typeset the names with mathtext (``R_f`` as R with subscript f);
        False writes them plainly, which is faster to redraw (the apps use it)
    values : bool -- append the magnitude in kN to each label

    Returns
    -------
    dict
        name -> (arrow annotation, label text) for each drawn force.

    Notes
    -----
    Directions follow EQUATIONS.md sec. 0: W vertically down at the CG; R normal to the
    ground, away from it, at each contact; F forward and TF rearward along the ground at the
    contacts; P rearward and toward the ground at alpha, at the hitch.

    Examples
    --------

    >>> import matplotlib.pyplot as plt
    >>> from tractorlib import load_tractor
    >>> fig, ax = plt.subplots()
    >>> arrows = draw_forces(ax, load_tractor(), {"R_f": 40e3, "R_r": 60e3, "P": 20e3})
    >>> sorted(arrows)
    ['P', 'R_f', 'R_r', 'W']
    >>> plt.close(fig)
    """
    _check_axes(ax)
    t = _tractor(tractor)
    half = math.pi / 2
    drawbar_angle = v.in_range("drawbar_angle", drawbar_angle, -half, half, "rad", scalar=True)
    _, _, slope = _state(slope=slope)
    if scale is not None:
        scale = v.in_range("scale", scale, 0.0, 1.0, "m/N", lo_open=True, scalar=True)
    if sketch is not None:
        v.instance("sketch", sketch, TractorSketch, "None or a TractorSketch")
    fontsize = v.in_range("fontsize", fontsize, 1.0, 100.0, "pt", scalar=True)
    math_labels, values = _flags(math_labels=math_labels, values=values)
    mags = {}
    for name in FORCE_NAMES:
        val = _get_force(forces, name)
        if name == "W" and val is None:
            val = t.weight
        if val is None:
            continue
        val = float(v.in_range(name, val, -1e9, 1e9, "N", scalar=True))
        if val != 0.0:
            mags[name] = val
    if not mags:
        return {}
    if scale is None:
        scale = 0.4 * t.wheelbase / max(abs(x) for x in mags.values())
    arrows = _ForceArrows(ax, list(mags), fontsize, math_labels)
    arrows.update(t, mags, drawbar_angle, slope, scale, sketch, values)
    return arrows.drawn()


def _force_points(t, drawbar_angle, slope, sketch):
    """name -> (tail point, unit direction) of every force in :data:`FORCE_NAMES`."""
    R = _rot(slope)
    along, normal = R @ np.array([1.0, 0.0]), R @ np.array([0.0, 1.0])
    if sketch is not None:
        cg, hitch = sketch.points["cg"], sketch.points["hitch"]
    else:
        cg = R @ np.array([t.cg_ahead, t.r_r + t.cg_height])
        hitch = R @ np.array([-t.hitch.behind, t.r_r - t.hitch.below])
    rear_c = R @ np.zeros(2)
    front_c = R @ np.array([t.wheelbase, 0.0])
    lift = 0.06 * normal
    pull_dir = -math.cos(drawbar_angle) * along - math.sin(drawbar_angle) * normal
    return {
        "W": (cg, np.array([0.0, -1.0])),
        "R_f": (front_c, normal),
        "R_r": (rear_c, normal),
        "F_r": (rear_c - lift, along),
        "F_f": (front_c - lift, along),
        "TF_f": (front_c + lift, -along),
        "TF_r": (rear_c + lift, -along),
        "P": (hitch, pull_dir),
    }


def _annotation_size():
    """Font size of a new annotation, pt: the mutation scale of its arrow head."""
    return plt.rcParams["font.size"]


class _ForceArrows:
    """Free-body arrows made once and moved (:func:`draw_forces`, and the apps each frame).

    One annotation (the arrow) and one text (its label) per name of ``names``, in that
    order; :meth:`update` moves them to new magnitudes and hides those not given (moving
    artists is cheaper than making new ones, and the picture is the same).
    """

    def __init__(self, ax, names, fontsize, math_labels, bare=False):
        self.ax, self.math_labels, self.bare = ax, math_labels, bare
        self.artists = {}
        for name in names:
            col = _FORCE_COLORS[name]
            props = dict(arrowstyle="-|>", lw=2.0, color=col, shrinkA=0, shrinkB=0)
            if bare:  # the arrow of such an annotation, without the annotation around it
                arr = FancyArrowPatch(
                    (0.0, 0.0),
                    (0.0, 0.0),
                    mutation_scale=_annotation_size(),
                    zorder=7,
                    transform=ax.transData,
                    **props,
                )
                ax.add_patch(arr)
                arr.set_clip_on(False)  # as an annotation's arrow: not clipped
            else:
                arr = ax.annotate("", xy=(0.0, 0.0), xytext=(0.0, 0.0), arrowprops=props, zorder=7)
            txt = ax.text(0.0, 0.0, "", color=col, fontsize=fontsize, zorder=8)
            self.artists[name] = (arr, txt)
        self._shown = set()

    def _label(self, name):
        if self.math_labels:
            return "$" + name.replace("_", "_{") + ("}" if "_" in name else "") + "$"
        return name

    def update(self, t, mags, drawbar_angle, slope, scale, sketch, values):
        """Show the forces of ``mags`` (name -> N, non-zero, checked) at ``scale`` m/N;
        hide the others."""
        spec = _force_points(t, drawbar_angle, slope, sketch)
        self._shown = set()
        for name, (arr, txt) in self.artists.items():
            mag = mags.get(name)
            if mag is None:
                arr.set_visible(False)
                txt.set_visible(False)
                continue
            tail, d = spec[name]
            head = tail + d * mag * scale
            if self.bare:
                arr.set_positions(tuple(tail), tuple(head))
            else:
                arr.xy = tuple(head)
                arr.xyann = tuple(tail)
            label = self._label(name)
            ha, va = ("left" if d[0] >= -0.1 else "right"), "bottom"
            where = head + 0.08 * d + np.array([0.03, 0.03])
            if name == "W":  # beside the middle of the arrow, clear of F_r
                where, va = 0.5 * (head + tail) + np.array([0.06, 0.0]), "center"
            elif name in ("F_r", "F_f"):  # below the ground line
                where, va = head + np.array([0.0, -0.06]), "top"
            if values:
                label = f"{label} {abs(mag) / 1e3:.1f} kN"
            txt.set_position(tuple(where))
            txt.set_text(label)
            txt.set_horizontalalignment(ha)
            txt.set_verticalalignment(va)
            # an annotation draws its arrow only while the point it annotates (the head)
            # is inside the axes: so does the bare arrow
            arr.set_visible(not self.bare or self._inside(head))
            txt.set_visible(True)
            self._shown.add(name)

    def _inside(self, xy):
        return bool(self.ax.patch.contains_point(self.ax.transData.transform(xy)))

    def drawn(self):
        """name -> (arrow annotation, label text) of the forces shown."""
        return {k: a for k, a in self.artists.items() if k in self._shown}

    def all_artists(self):
        """Every arrow and label, shown or hidden (for blitting)."""
        return [x for pair in self.artists.values() for x in pair]


def _new_fig(ax, figsize=(7, 3.6)):
    if ax is not None:
        return ax.figure, ax
    fig, ax = plt.subplots(figsize=figsize, layout="constrained")
    plt.close(fig)
    return fig, ax


def free_body_diagram(tractor, forces, drawbar_angle=0.0, slope=0.0, ax=None, title=None):
    """Figure: the tractor sketch with its free-body arrows (Figs 14.4-14.5).

    Parameters as in :func:`draw_forces`; ``ax`` draws into an existing Axes; ``title``:
    None or a text of at most 200 characters.

    >>> from tractorlib import load_tractor
    >>> fig = free_body_diagram(load_tractor(), {"R_f": 35e3, "R_r": 70e3, "F_r": 25e3,
    ...                                          "TF_r": 3e3, "TF_f": 2e3, "P": 20e3})
    >>> len(fig.axes[0].texts)      # 7 arrows (annotations) and their 7 labels
    14
    """
    _tractor(tractor)
    _text("title", title)
    fig, ax = _new_fig(_ax_or_new(ax))
    sk = draw_tractor(ax, tractor, slope=slope, alpha=0.6)
    draw_forces(ax, tractor, forces, drawbar_angle=drawbar_angle, slope=slope, sketch=sk)
    ax.set_ylim(
        -0.4 - 0.5 * tractor.wheelbase * abs(math.sin(slope)),
        2.4 * tractor.r_r + 0.9 + 0.5 * tractor.wheelbase * abs(math.sin(slope)),
    )
    ax.set_title(title or "free body: forces on the tractor")
    return fig


def double_exposure(
    tractor, pitch=0.0, bounce=0.0, slope=0.0, pivot="rear_axle", ax=None, title=None
):
    """The book's "double exposure": dashed undisturbed outline plus the displaced tractor.

    Parameters as in :func:`draw_tractor`; ``pivot="rear_axle"`` shows a rearward-overturn
    rotation (sec. 14.6), ``pivot="cg"`` a bounce--pitch displacement (sec. 14.7); ``title``:
    None or a text of at most 200 characters.

    >>> from tractorlib import load_tractor
    >>> fig = double_exposure(load_tractor(), pitch=0.05, bounce=0.03, pivot="cg")
    >>> fig.axes[0].get_title()
    'pitch 2.9 deg, bounce 30 mm'
    """
    _tractor(tractor)
    pitch, bounce, slope = _state(pitch, bounce, slope)
    v.choice("pivot", pivot, ("rear_axle", "cg"))
    _text("title", title)
    fig, ax = _new_fig(_ax_or_new(ax))
    draw_tractor(
        ax,
        tractor,
        slope=slope,
        pivot=pivot,
        color="0.5",
        linestyle="--",
        show_cg=True,
        show_hitch=True,
        alpha=0.8,
    )
    draw_tractor(ax, tractor, pitch=pitch, bounce=bounce, slope=slope, pivot=pivot)
    ax.set_ylim(-0.4, 2.4 * tractor.r_r + 0.6 + tractor.wheelbase * abs(math.sin(pitch + slope)))
    ax.set_title(title or f"pitch {math.degrees(pitch):.1f} deg, bounce {bounce * 1e3:.0f} mm")
    return fig
