"""Bounce--pitch mode shapes drawn as displaced tractor sketches (sec. 14.7, eq. 14.45).

Split off :mod:`tractorlib.drawing` (which still exports both functions): a mode is drawn
as the tractor displaced from a dashed reference outline, turning about its node. Plot
coordinates and sign conventions are those of :mod:`tractorlib.drawing`.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from tractorlib import load_tractor
>>> from tractorlib.mode_shapes import mode_shapes_figure
>>> len(mode_shapes_figure(load_tractor(), [(1.68, 1.0, -0.2)]).axes)
1
"""

from __future__ import annotations

import matplotlib.pyplot as plt

from . import _validate as v
from .drawing import draw_tractor
from .errors import InputError

__all__ = ["draw_mode_shape", "mode_shapes_figure"]


def _mode_tuple(mode):
    """(frequency Hz or None, Z, Theta) from a tuple, dict or object."""
    if isinstance(mode, dict):
        get = mode.get
    elif isinstance(mode, (tuple, list)):
        if len(mode) == 2:
            return None, float(mode[0]), float(mode[1])
        return float(mode[0]), float(mode[1]), float(mode[2])
    else:

        def get(k):
            return getattr(mode, k, None)

    f = get("frequency")
    Z = get("Z") if get("Z") is not None else get("bounce")
    Th = get("Theta") if get("Theta") is not None else get("pitch")
    if Z is None or Th is None:
        raise InputError("mode", repr(mode), "(frequency, Z, Theta), or fields Z and Theta")
    return (None if f is None else float(f)), float(Z), float(Th)


def _mode_scale(tractor, Z, Theta, amplitude):
    """Factor making the larger axle displacement equal ``amplitude`` (m)."""
    l, a2 = tractor.cg_ahead, tractor.front_arm
    big = max(abs(Z + l * Theta), abs(Z - a2 * Theta))
    if big == 0:
        raise InputError("mode", (Z, Theta), "a non-zero bounce Z or pitch Theta")
    return amplitude / big


def draw_mode_shape(ax, tractor, bounce, pitch, amplitude=0.15, label=None):
    """Draw one bounce--pitch mode (sec. 14.7, eq. 14.45) as a displaced sketch.

    Parameters
    ----------
    ax : Axes
    tractor : Tractor
    bounce, pitch : float -- the mode's Z (m, down +) and Theta (rad) in any common scale;
        only their ratio matters
    amplitude : float, m -- the larger of the two axle-centre displacements in the drawing
        (a visual exaggeration)
    label : str, optional -- axes title

    A point ``x`` ahead of the CG moves ``Z - x Theta``, so the mode turns about the node
    ``x = Z/Theta`` ahead of the CG; it is marked when it lies within two wheelbases.

    Returns
    -------
    (reference sketch, displaced sketch)

    >>> import matplotlib.pyplot as plt
    >>> from tractorlib import load_tractor
    >>> fig, ax = plt.subplots()
    >>> ref, disp = draw_mode_shape(ax, load_tractor(), 0.01, 0.02)
    >>> plt.close(fig)
    """
    v.positive("amplitude", amplitude, "m")
    k = _mode_scale(tractor, bounce, pitch, amplitude)
    ref = draw_tractor(
        ax, tractor, pivot="cg", color="0.5", linestyle="--", show_cg=False, show_hitch=False
    )
    disp = draw_tractor(ax, tractor, pitch=k * pitch, bounce=k * bounce, pivot="cg")
    if pitch != 0 and abs(bounce / pitch) < 2 * tractor.wheelbase:
        xn = tractor.cg_ahead + bounce / pitch
        yn = tractor.r_r + tractor.cg_height
        ax.plot([xn], [yn], "v", color="C3", ms=8, zorder=9)
        ax.annotate(
            "node",
            (xn, yn),
            (0, 8),
            textcoords="offset points",
            color="C3",
            ha="center",
            fontsize=8,
        )
    if label:
        ax.set_title(label, fontsize=10)
    return ref, disp


def _mode_label(i, f, Z, Th, tractor):
    parts = [f"mode {i + 1}"]
    if f is not None:
        parts.append(f"{f:.2f} Hz")
    if Th != 0:
        parts.append(f"node {Z / Th:+.2f} m from CG")
    else:
        parts.append("pure bounce")
    return ", ".join(parts)


def mode_shapes_figure(tractor, modes, amplitude=0.15):
    """Small multiples: each bounce--pitch mode as a displaced sketch over a dashed reference.

    Parameters
    ----------
    tractor : Tractor
    modes : sequence -- per mode ``(frequency_Hz, Z, Theta)`` or ``(Z, Theta)`` or an object
        / dict with ``Z`` and ``Theta`` (and optionally ``frequency``)
    amplitude : float, m -- drawn axle displacement (exaggerated)

    >>> from tractorlib import load_tractor
    >>> fig = mode_shapes_figure(load_tractor(), [(1.68, 1.0, -0.2), (2.45, 1.0, 3.0)])
    >>> len(fig.axes)
    2
    """
    ms = [_mode_tuple(m) for m in modes]
    if not ms:
        raise InputError("modes", modes, "at least one mode")
    fig, axes = plt.subplots(
        len(ms), 1, figsize=(7, 3.2 * len(ms)), layout="constrained", squeeze=False
    )
    plt.close(fig)
    for i, (f, Z, Th) in enumerate(ms):
        draw_mode_shape(axes[i, 0], tractor, Z, Th, amplitude, _mode_label(i, f, Z, Th, tractor))
    return fig
