"""Tractor drawings: side-view sketches, free-body arrows, plan view, mode shapes, animations.

Everything here draws from a :class:`~tractorlib.tractor.Tractor`'s geometry: the wheels are
circles of the rolling radii ``r_f`` and ``r_r`` at the wheelbase ``L``; the CG sits ``l`` ahead
of and ``h`` above the rear-axle centre; the hitch ``behind``/``below`` the rear-axle centre
(sec. 14.3 conventions, EQUATIONS.md sec. 0). The chassis outline (cab, hood, grille) is only a
suggestive shape scaled by the wheel radii and the wheelbase.

Plot coordinates are metres: ``x`` forward along the horizontal, ``y`` upward, with the origin at
the ground point under the rear-axle centre. The tractor faces right, so a positive pitch
(nose-up, counter-clockwise, the chapter's sign) is a counter-clockwise rotation on the page.
A positive ``bounce`` is a *downward* CG displacement (the chapter's ``Z`` is positive down).
A positive ``slope`` (the chapter's beta) tilts the ground so that the tractor faces uphill.

Functions
---------
draw_tractor       draw a sketch on an Axes; returns a :class:`TractorSketch` you can move
draw_forces        labelled free-body arrows (W, R_f, R_r, F_r, TF_f, TF_r, P at alpha)
free_body_diagram  a figure: sketch plus arrows
double_exposure    dashed undisturbed outline plus a displaced one (the book's still)

Defined in the package's modules and imported here:

plan_view_tipping  plan view of the support triangle and tipping axis (:mod:`tractorlib.drawing.plan_view`)
draw_mode_shape    one bounce--pitch mode as a displaced sketch (:mod:`tractorlib.drawing.mode_shapes`)
mode_shapes_figure small multiples of the modes (:mod:`tractorlib.drawing.mode_shapes`)
animate_modes      FuncAnimation of the bounce--pitch modes (:mod:`tractorlib.drawing.animation`)
animate_overturn   FuncAnimation of a rearward overturn (:mod:`tractorlib.drawing.animation`)

Figures returned by the functions that build their own figure are closed in pyplot, so a
notebook shows each exactly once when it is the value of the cell's last line; show an
animation with ``HTML(anim.to_jshtml())``.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from tractorlib import load_tractor
>>> from tractorlib.drawing import double_exposure
>>> fig = double_exposure(load_tractor(), pitch=0.2)
>>> len(fig.axes)
1
"""

from __future__ import annotations

from .animation import animate_modes, animate_overturn
from .mode_shapes import draw_mode_shape, mode_shapes_figure
from .plan_view import plan_view_tipping
from .sketch import (
    FORCE_NAMES,
    TractorSketch,
    double_exposure,
    draw_forces,
    draw_tractor,
    free_body_diagram,
    sketch_points,
)

__all__ = [
    "TractorSketch",
    "sketch_points",
    "draw_tractor",
    "draw_forces",
    "free_body_diagram",
    "draw_mode_shape",
    "mode_shapes_figure",
    "double_exposure",
    "animate_modes",
    "animate_overturn",
    "plan_view_tipping",
    "FORCE_NAMES",
]
