"""Shared pieces of the plotting modules: Axes helpers and the quantity table (labels,
units shown and factors from SI) that every plot uses for its axis labels."""

from __future__ import annotations

import importlib
import math

import numpy as np

from .. import _validate as v
from ..errors import InputError
from ..tractor import _tractor as _checked_tractor


def _is_axes(ax):
    from matplotlib.axes import Axes

    return isinstance(ax, Axes)


def _axes(ax, figsize=(5.5, 3.2)):
    """The Axes to draw on: ``ax``, or the single Axes of a new figure."""
    if ax is not None:
        if not _is_axes(ax):
            raise InputError("ax", _shown(ax), "None or a matplotlib Axes")
        return ax
    import matplotlib.pyplot as plt

    _, ax = plt.subplots(figsize=figsize, layout="constrained")
    return ax


def _axes_pair(ax, figsize, sharex=True):
    """Two Axes: ``ax`` if it is a pair, else two stacked Axes of a new figure."""
    if ax is not None:
        try:
            first, second = ax
        except (TypeError, ValueError):
            first = second = None
        if not (_is_axes(first) and _is_axes(second)):
            raise InputError("ax", _shown(ax), "None or a pair of matplotlib Axes")
        return first, second
    import matplotlib.pyplot as plt

    _, axes = plt.subplots(2, 1, figsize=figsize, sharex=sharex, layout="constrained")
    return axes[0], axes[1]


_DEG = 180.0 / math.pi
_KN = ("kN", 1e-3)
#: quantity -> (label, unit shown, factor from SI); any field not listed is drawn as is ("-")
_QUANTITY = {
    "drawbar_pull": ("drawbar pull P cos(alpha)", *_KN),
    "P": ("drawbar force P", *_KN),
    "pull": ("front-lift pull P_s cos(alpha), eq. 14.21", *_KN),
    "P_s": ("front-lift force P_s, eq. 14.21", *_KN),
    "R_f": ("front reaction R_f", *_KN),
    "R_r": ("rear reaction R_r", *_KN),
    "F_f": ("front gross traction F_f", *_KN),
    "F_r": ("rear gross traction F_r", *_KN),
    "TF_f": ("front motion resistance TF_f", *_KN),
    "TF_r": ("rear motion resistance TF_r", *_KN),
    "transfer_front": ("transfer off the front P y_r/L1", *_KN),
    "transfer_rear": ("transfer onto the rear P y_f/L1", *_KN),
    "s_f": ("front slip s_f", "%", 100.0),
    "s_r": ("rear slip s_r", "%", 100.0),
    "tractive_efficiency": ("tractive efficiency", "%", 100.0),
    "power_delivery_efficiency": ("power delivery efficiency", "%", 100.0),
    "travel_speed": ("travel speed, eq. 14.25", "km/h", 3.6),
    "engine_speed": ("engine speed", "rpm", 30.0 / math.pi),
    "engine_torque": ("engine torque T_e, eq. 14.23", "N m", 1.0),
    "engine_power": ("engine power", "kW", 1e-3),
    "axle_power": ("axle power", "kW", 1e-3),
    "drawbar_power": ("drawbar power", "kW", 1e-3),
    "slope": ("slope beta", "deg", _DEG),
    "drawbar_angle": ("drawbar angle alpha", "deg", _DEG),
    "cone_index": ("cone index CI", "kPa", 1e-3),
}
#: status word -> (the limit it names, for legends; shading colour)
_LIMIT = {
    "front_lift": ("front wheels lift (stability, eq. 14.21)", "tab:red"),
    "rear_lift": ("rear axle unloaded", "tab:brown"),
    "traction": ("traction exhausted (eq. 14.22)", "tab:purple"),
    "braking": ("drive wheels would brake", "tab:olive"),
    "torque": ("engine torque exceeded (power, eq. 14.23)", "tab:gray"),
    "deflection": ("tyre deflects to its section height", "tab:pink"),
    "stall": ("engine below its lowest running speed (stalls)", "tab:cyan"),
    "immobile": ("no positive pull at any slip (immobile, eq. 14.22)", "goldenrod"),
}
_UNIT_WORD = {"kN": "force", "%": "per cent", "kW": "power", "km/h": "speed", "deg": "angle"}


def _quantity(name):
    return _QUANTITY.get(name, (name, "-", 1.0))


def _axes_column(ax, n, figsize):
    """``n`` stacked Axes sharing x: ``ax`` (one Axes if ``n == 1``, else n), or new ones."""
    if ax is None:
        import matplotlib.pyplot as plt

        _, axes = plt.subplots(n, 1, figsize=figsize, sharex=True, layout="constrained")
        return list(np.atleast_1d(axes))
    if n == 1 and _is_axes(ax):
        return [ax]
    try:
        axes = list(np.atleast_1d(np.asarray(ax, dtype=object)))
    except (TypeError, ValueError):
        axes = []
    if len(axes) != n or not all(_is_axes(a) for a in axes):
        raise InputError("ax", _shown(ax), f"None or {n} matplotlib Axes (one per unit of y)")
    return axes


def _shown(value):
    """``value`` as an error message shows it (short repr or its type)."""
    return v._describe(value)


def _instance(name, value, paths, what):
    """``value`` if it is an instance of one of the classes ``paths`` ("module:Class",
    imported on first use so the plotting modules stay light), else an InputError."""
    classes = tuple(
        getattr(importlib.import_module(f"tractorlib.{mod}"), cls)
        for mod, cls in (p.split(":") for p in paths)
    )
    return v.instance(name, value, classes, what)


def _tractor(tractor, optional=False):
    if optional and tractor is None:
        return None
    return _checked_tractor(tractor)


def _count(name, value, lo, hi):
    return v.integer(name, value, lo, hi)


def _sweep(name, values, unit="", most=100_000):
    """A 1-D array of 1 to ``most`` finite values (the x values of a curve)."""
    a = np.atleast_1d(np.asarray(v.finite(name, values, unit), dtype=float))
    if a.ndim != 1 or not 1 <= a.size <= most:
        raise InputError(name, _shown(a), f"1 to {most} values in a 1-D sequence")
    return a


# ------------------------------------------------ inputs of the drawings and animations
#: Largest drawn displacement, length or coordinate accepted by the sketches, m.
DRAW_SIZE = 100.0
#: Most frames an animation may have (each is a rendered image in ``to_jshtml``).
MAX_FRAMES = 1000


def _check_axes(ax):
    """``ax`` if it is a matplotlib Axes, else an InputError naming ``ax``."""
    if not _is_axes(ax):
        raise InputError("ax", _shown(ax), "a matplotlib Axes")
    return ax


def _state(pitch=0.0, bounce=0.0, slope=0.0, optional=()):
    """Checked pose of a sketch (floats; None stays None for the names in ``optional``):
    abs(pitch) <= 2 pi rad, abs(bounce) <= 100 m, abs(slope) < pi/2 rad."""
    out = []
    for name, value, lo, hi, unit, open_ in (
        ("pitch", pitch, -2 * math.pi, 2 * math.pi, "rad", False),
        ("bounce", bounce, -DRAW_SIZE, DRAW_SIZE, "m", False),
        ("slope", slope, -math.pi / 2, math.pi / 2, "rad", True),
    ):
        if value is not None or name not in optional:
            value = float(v.in_range(name, value, lo, hi, unit, open_, open_, scalar=True))
        out.append(value)
    return out


def _style(color, linestyle, alpha):
    """Checked line style of a sketch: a matplotlib colour, a line style, 0 <= alpha <= 1."""
    from matplotlib.colors import is_color_like

    if isinstance(color, (bool, np.bool_)) or not is_color_like(color):
        raise InputError("color", _shown(color), "a matplotlib colour ('C0', 'k', '0.5', ...)")
    v.choice("linestyle", linestyle, ("-", "--", "-.", ":", "solid", "dashed", "dashdot", "dotted"))
    return float(v.in_range("alpha", alpha, 0.0, 1.0, scalar=True))


def _text(name, value):
    """None or a string of at most 200 characters (a title, a label)."""
    if value is None or (isinstance(value, str) and len(value) <= 200):
        return value
    raise InputError(name, _shown(value), "None or a text of at most 200 characters")


def _flags(**named):
    return [v.flag(name, value) for name, value in named.items()]


def _frames(frames, interval):
    """Checked frame count (2..MAX_FRAMES) and frame interval (an integer 1 to 10 000 ms)."""
    return v.integer("frames", frames, 2, MAX_FRAMES), v.integer("interval", interval, 1, 10_000)
