"""The chapter's geometry symbols drawn on a tractor's side view (§14.3, Fig. 14.2-14.3).

The CG of the whole tractor is located from the rear-axle centre by the length ``h1t`` at the
angle ``theta1t`` above the ground direction, the front-axle centre from the CG by ``h2t`` at
``theta2t`` below it, and the hitch from the rear-axle centre by ``h3`` at the angle ``phi3``
from the normal pointing into the ground, turning rearward (``EQUATIONS.md`` §0). These six
are the symbols students find hardest to place; :func:`symbols_figure` draws them, to scale,
from a tractor's own numbers (plain matplotlib: wheels, lines, angle arcs and labels).
"""

from __future__ import annotations

import math

import numpy as np

from .._figure_inputs import _axes, _tractor

__all__ = ["symbols_figure"]


def _arc(ax, centre, radius, start, end, **kw):
    """An angle arc from ``start`` to ``end`` (rad, counter-clockwise from +x)."""
    a = np.linspace(start, end, 40)
    return ax.plot(centre[0] + radius * np.cos(a), centre[1] + radius * np.sin(a), **kw)[0]


def symbols_figure(tractor, ax=None):
    """Side view with h1t, theta1t, h2t, theta2t, h3 and phi3 drawn and labelled.

    The tractor faces right, on level ground; the wheels are drawn at their rolling radii
    (the dynamics' and statics' ``r_r``, ``r_f``). Lengths are to scale; the angle arcs are
    drawn at a readable radius.

    Parameters
    ----------
    tractor : Tractor
    ax : Axes, optional -- drawn on a new figure when None

    Returns
    -------
    dict
        name -> the artist that labels it (keys ``"h1t"``, ``"theta1t"``, ``"h2t"``,
        ``"theta2t"``, ``"h3"``, ``"phi3"``, ``"CG"``), for a test or a caption to find.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from tractorlib import load_tractor
    >>> labels = symbols_figure(load_tractor())
    >>> sorted(labels)
    ['CG', 'h1t', 'h2t', 'h3', 'phi3', 'theta1t', 'theta2t']
    >>> plt.close("all")
    """
    from matplotlib.patches import Circle

    t = _tractor(tractor)
    ax = _axes(ax, figsize=(7.0, 4.0))
    r_r, r_f = t.r_r, t.r_f
    rear = np.array([0.0, r_r])
    cg = rear + t.h1t * np.array([math.cos(t.theta1t), math.sin(t.theta1t)])
    front = cg + t.h2t * np.array([math.cos(t.theta2t), -math.sin(t.theta2t)])
    hitch = rear + np.array([-t.hitch.behind, -t.hitch.below])
    h3 = math.hypot(t.hitch.behind, t.hitch.below)
    phi3 = math.atan2(t.hitch.behind, t.hitch.below)

    grey = dict(color="0.6", lw=1.0)
    ax.axhline(0.0, color="0.3", lw=1.5)
    for centre, r in ((rear, r_r), (front, r_f)):
        ax.add_patch(Circle(centre, r, fill=False, **grey))
        ax.plot(*centre, "k+", ms=8)
    ax.plot(*cg, "o", color="C3", ms=8, zorder=5)
    ax.plot(*hitch, "s", color="C2", ms=6, zorder=5)
    labels = {"CG": ax.annotate("CG", cg, xytext=(6, 6), textcoords="offset points", color="C3")}
    # the three lengths
    for name, a, b, colour in (
        ("h1t", rear, cg, "C0"),
        ("h2t", cg, front, "C1"),
        ("h3", rear, hitch, "C2"),
    ):
        ax.plot([a[0], b[0]], [a[1], b[1]], color=colour, lw=2.0)
        mid = (a + b) / 2
        offset = {"h1t": (0, 8), "h2t": (6, -20), "h3": (-12, 6)}[name]
        labels[name] = ax.annotate(
            f"${name[0]}_{{{name[1:]}}}$",
            mid,
            xytext=offset,
            textcoords="offset points",
            color=colour,
            fontsize=12,
            ha="center",
        )
    # reference directions: the ground direction through the axle and the CG, the normal
    # into the ground through the axle
    ax.plot([rear[0], rear[0] + 0.75 * t.h1t], [rear[1]] * 2, ls="--", **grey)
    ax.plot([cg[0], cg[0] + 0.75 * t.h2t], [cg[1]] * 2, ls="--", **grey)
    ax.plot([rear[0]] * 2, [rear[1], rear[1] - 1.1 * h3], ls="--", **grey)
    # the three angles
    arc = 0.6
    _arc(ax, rear, arc, 0.0, t.theta1t, color="C0", lw=1.5)
    labels["theta1t"] = ax.annotate(
        r"$\theta_{1t}$", rear + (arc + 0.03, -0.03), color="C0", fontsize=12, va="top"
    )
    _arc(ax, cg, arc, -t.theta2t, 0.0, color="C1", lw=1.5)
    labels["theta2t"] = ax.annotate(
        r"$\theta_{2t}$", cg + (arc + 0.03, 0.03), color="C1", fontsize=12, va="bottom"
    )
    down = -math.pi / 2
    _arc(ax, rear, 0.6 * arc, down - phi3, down, color="C2")
    mid = down - phi3 / 2
    labels["phi3"] = ax.annotate(
        r"$\phi_3$",
        rear + (0.6 * arc + 0.05) * np.array([math.cos(mid), math.sin(mid)]),
        color="C2",
        fontsize=12,
        ha="right",
        va="top",
    )
    ax.annotate("rear-axle centre", rear, xytext=(-10, 14), textcoords="offset points", ha="right")
    ax.annotate("hitch", hitch, xytext=(-8, 0), textcoords="offset points", ha="right", va="center")
    ax.annotate("front-axle centre", front, xytext=(8, 10), textcoords="offset points")
    ax.set_aspect("equal")
    ax.set_xlim(rear[0] - r_r - 0.5, front[0] + r_f + 0.9)
    ax.set_ylim(-0.1, max(2 * r_r, cg[1]) + 0.15)
    ax.set_xlabel("forward X (m)")
    ax.set_ylabel("height above the ground (m)")
    ax.set_title("Geometry symbols of §14.3 (tractor facing right, level ground)")
    return labels
