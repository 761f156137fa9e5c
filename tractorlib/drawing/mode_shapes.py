"""Bounce--pitch mode shapes drawn as displaced tractor sketches (sec. 14.7, eq. 14.45).

Part of :mod:`tractorlib.drawing` (which exports both functions): a mode is drawn
as the tractor displaced from a dashed reference outline, turning about its node. Plot
coordinates and sign conventions are those of :mod:`tractorlib.drawing`.

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> from tractorlib import load_tractor
>>> from tractorlib.drawing.mode_shapes import mode_shapes_figure
>>> len(mode_shapes_figure(load_tractor(), [(1.68, 1.0, -0.2)]).axes)
1
"""

from __future__ import annotations

import matplotlib.pyplot as plt

from .. import _validate as v
from .._figure_inputs import _check_axes, _shown, _text, _tractor
from ..errors import InputError
from .sketch import draw_tractor

#: Most modes a figure or an animation draws (one panel each).
MAX_MODES = 10

__all__ = ["draw_mode_shape", "mode_shapes_figure"]


_MODE = "(frequency, Z, Theta), (Z, Theta), or an object or dict with Z and Theta"


def _mode_tuple(mode):
    """(frequency Hz or None, Z, Theta) from a tuple, dict or object, each checked."""
    if isinstance(mode, dict):
        get = mode.get
    elif isinstance(mode, (tuple, list)):
        if len(mode) not in (2, 3):
            raise InputError("modes", _shown(mode), _MODE)
        f, Z, Th = (None, *mode) if len(mode) == 2 else mode
        return _mode_numbers(f, Z, Th)
    else:

        def get(k):
            return getattr(mode, k, None)

    f = get("frequency")
    Z = get("Z") if get("Z") is not None else get("bounce")
    Th = get("Theta") if get("Theta") is not None else get("pitch")
    if Z is None or Th is None:
        raise InputError("modes", _shown(mode), _MODE)
    return _mode_numbers(f, Z, Th)


def _mode_numbers(f, Z, Th):
    if f is not None:
        f = float(v.in_range("modes (frequency)", f, 0.0, 1e6, "Hz", scalar=True))
    Z = float(v.in_range("modes (Z)", Z, -1e6, 1e6, scalar=True))
    return f, Z, float(v.in_range("modes (Theta)", Th, -1e6, 1e6, scalar=True))


def _modes(modes):
    """The checked (frequency, Z, Theta) of 1 to :data:`MAX_MODES` modes."""
    if isinstance(modes, (str, bytes, dict)) or not hasattr(modes, "__len__"):
        raise InputError("modes", _shown(modes), "a sequence of modes: " + _MODE)
    if not 1 <= len(modes) <= MAX_MODES:
        raise InputError("modes", _shown(modes), f"1 to {MAX_MODES} modes")
    return [_mode_tuple(m) for m in modes]


def _amplitude(amplitude):
    return v.in_range("amplitude", amplitude, 0.0, 10.0, "m", lo_open=True, scalar=True)


def _mode_scale(tractor, Z, Theta, amplitude):
    """Factor making the larger axle displacement equal ``amplitude`` (m)."""
    l, a2 = tractor.cg_ahead, tractor.front_arm
    big = max(abs(Z + l * Theta), abs(Z - a2 * Theta))
    if big == 0:
        raise InputError("modes", (Z, Theta), "a non-zero bounce Z or pitch Theta")
    return amplitude / big


def draw_mode_shape(ax, tractor, bounce, pitch, amplitude=0.15, label=None):
    """Draw one bounce--pitch mode (sec. 14.7, eq. 14.45) as a displaced sketch.

    Parameters
    ----------
    ax : Axes
    tractor : Tractor
    bounce, pitch : float -- the mode's Z (m, down +) and Theta (rad) in any common scale;
        only their ratio matters (each abs <= 1e6, not both zero)
    amplitude : float, m -- the larger of the two axle-centre displacements in the drawing
        (a visual exaggeration), 0 < amplitude <= 10
    label : str, optional -- axes title (at most 200 characters)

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
    _check_axes(ax)
    _tractor(tractor)
    bounce = float(v.in_range("bounce", bounce, -1e6, 1e6, scalar=True))
    pitch = float(v.in_range("pitch", pitch, -1e6, 1e6, scalar=True))
    amplitude = _amplitude(amplitude)
    _text("label", label)
    if bounce == 0 and pitch == 0:
        raise InputError("pitch", 0.0, "non-zero when bounce = 0 (a mode moves)")
    k = _mode_scale(tractor, bounce, pitch, amplitude)
    ref = draw_tractor(
        ax, tractor, pivot="cg", color="0.5", linestyle="--", show_cg=False, show_hitch=False
    )
    disp = draw_tractor(ax, tractor, pitch=k * pitch, bounce=k * bounce, pivot="cg")
    if pitch != 0 and abs(bounce / pitch) < 2 * tractor.wheelbase:
        xn = tractor.cg_ahead + bounce / pitch
        yn = tractor.r_r + tractor.cg_height
        ax.plot([xn], [yn], "v", color="C3", ms=8, zorder=9)
        ax.annotate(  # above the body, with a leader line down to the marker
            "node",
            (xn, yn),
            (0, 34),
            textcoords="offset points",
            color="C3",
            ha="center",
            fontsize=8,
            arrowprops=dict(arrowstyle="-", color="C3", lw=0.8, shrinkA=1, shrinkB=5),
            bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.85),
            zorder=10,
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
    modes : sequence -- 1 to 10 modes, each ``(frequency_Hz, Z, Theta)`` or ``(Z, Theta)``
        or an object / dict with ``Z`` and ``Theta`` (and optionally ``frequency``)
    amplitude : float, m -- drawn axle displacement (exaggerated), 0 < amplitude <= 10

    >>> from tractorlib import load_tractor
    >>> fig = mode_shapes_figure(load_tractor(), [(1.68, 1.0, -0.2), (2.45, 1.0, 3.0)])
    >>> len(fig.axes)
    2
    """
    _tractor(tractor)
    ms = _modes(modes)
    amplitude = _amplitude(amplitude)
    fig, axes = plt.subplots(
        len(ms), 1, figsize=(7, 3.2 * len(ms)), layout="constrained", squeeze=False
    )
    plt.close(fig)
    for i, (f, Z, Th) in enumerate(ms):
        draw_mode_shape(axes[i, 0], tractor, Z, Th, amplitude, _mode_label(i, f, Z, Th, tractor))
    return fig
