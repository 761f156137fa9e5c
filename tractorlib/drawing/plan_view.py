"""Plan view of a tricycle tractor's support triangle and tipping axis (sec. 14.9).

Part of :mod:`tractorlib.drawing` (which exports :func:`plan_view_tipping`). Axes
as in sec. 14.9 (EQUATIONS.md sec. 1.5), the arm A of eq. 14.56 drawn from the CG to the
axis; the numbers behind it are :mod:`tractorlib.lateral`'s.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from tractorlib import load_tractor
>>> round(plan_view_tipping(load_tractor()).arm_A, 2)
0.64
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.patches import Polygon

from .. import _validate as v
from .._figure_inputs import DRAW_SIZE, _shown, _tractor
from ..errors import InputError
from .sketch import _ax_or_new, _new_fig

__all__ = ["plan_view_tipping"]


def plan_view_tipping(
    tractor, cg=None, cg_with_loader=None, front_tread=None, rear_tread=None, ax=None
):
    """Plan view of the support polygon and the tipping axis of a tricycle tractor (14.9).

    Axes as in sec. 14.9 (EQUATIONS.md sec. 1.5): origin on the ground under the left rear
    wheel, x forward (to the right on the page), y to the right of the tractor (down the
    page). The left rear and left front contacts define the tipping axis for a turn to the
    right; the arm A (eq. 14.56) is drawn from the CG to the axis.

    Parameters
    ----------
    tractor : Tractor
    cg : (x_cg, y_cg), m, optional -- default (l, rear_tread/2); each abs <= 100
    cg_with_loader : (x_cg, y_cg), m, optional -- a second CG (e.g. with a raised loader)
    front_tread, rear_tread : float, m -- default the tractor's (a tricycle has a narrow
        front tread); a front tread of 0 means one front wheel; 0 < rear_tread <= 100,
        0 <= front_tread <= rear_tread

    Returns
    -------
    Figure

    >>> from tractorlib import load_tractor
    >>> fig = plan_view_tipping(load_tractor())
    >>> round(fig.arm_A, 3)          # m, horizontal arm of W about the tipping axis
    0.64
    """
    t = _tractor(tractor)
    T_r = rear_tread if rear_tread is not None else t.rear_tread
    T_f = front_tread if front_tread is not None else t.front_tread
    if T_r is None or T_f is None:
        name = "rear_tread" if T_r is None else "front_tread"
        raise InputError(name, None, "a tread (m): the tractor has none, pass it")
    T_r = v.in_range("rear_tread", T_r, 0.0, DRAW_SIZE, "m", lo_open=True, scalar=True)
    T_f = v.finite("front_tread", T_f, "m", scalar=True)
    if not 0.0 <= T_f <= T_r:
        raise InputError("front_tread", T_f, f"0 <= front_tread <= rear_tread = {T_r:g} m", "m")
    for name, point in (("cg", cg), ("cg_with_loader", cg_with_loader)):
        if point is not None:
            xy = np.asarray(v.in_range(name, point, -DRAW_SIZE, DRAW_SIZE, "m"))
            if xy.shape != (2,):
                raise InputError(name, _shown(point), "None or a pair (x, y) in m")
    ax = _ax_or_new(ax)
    L = t.wheelbase
    y1 = (T_r - T_f) / 2
    fig, ax = _new_fig(ax, figsize=(6, 3.6))
    rear = np.array([[0, 0], [0, T_r]])
    front = np.array([[L, y1], [L, y1 + T_f]])
    ax.fill([0, L, L, 0], [0, y1, y1 + T_f, T_r], color="C0", alpha=0.12, label="support polygon")
    for x, y in np.vstack([rear, front]):
        ax.add_patch(
            Polygon(
                [
                    (x - 0.35, y - 0.12),
                    (x + 0.35, y - 0.12),
                    (x + 0.35, y + 0.12),
                    (x - 0.35, y + 0.12),
                ],
                fc="0.3",
            )
        )
    ax.plot(
        [-0.3, L + 0.3], [-0.3 * y1 / L, (L + 0.3) * y1 / L], "C3-", lw=1.5, label="tipping axis"
    )
    B = math.hypot(L, y1)
    lvec = np.array([L / B, y1 / B])
    cgs = [("CG", cg if cg is not None else (t.cg_ahead, T_r / 2), "k")]
    if cg_with_loader is not None:
        cgs.append(("CG with loader", cg_with_loader, "C1"))
    arms = []
    for k, (name, (x, y), col) in enumerate(cgs):
        p = np.array([x, y], dtype=float)
        D = (p @ lvec) * lvec
        A = float(np.linalg.norm(p - D))
        arms.append(A)
        ax.plot([x], [y], "o", mfc="w", mec=col, ms=10, mew=1.5)
        ax.plot([x], [y], "+", color=col, ms=10, mew=1.5)
        ax.plot([x, D[0]], [y, D[1]], "--", color=col, lw=1)
        ax.annotate(
            f"{name}: A = {A:.3f} m",
            (x, y),
            # below and left of the CG: the tipping axis runs above it, the rear tyres
            # stand to its right
            (-10, -8 - 14 * k),
            textcoords="offset points",
            color=col,
            fontsize=9,
            va="top",
            ha="right",
        )
    ax.set_aspect("equal")
    ax.set_xlim(-0.8, L + 0.8)
    ax.set_ylim(T_r + 0.5, -0.5)  # y (to the right of the tractor) points down the page
    ax.set_xlabel("x forward (m)")
    ax.set_ylabel("y to the right (m)")
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title("plan view: tipping axis for a right turn", fontsize=10)
    fig.arm_A = arms[0]
    return fig
