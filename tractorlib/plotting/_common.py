"""Shared pieces of the plotting modules: Axes helpers and the quantity table (labels,
units shown and factors from SI) that every plot uses for its axis labels."""

from __future__ import annotations

import math

import numpy as np

from ..errors import InputError


def _axes(ax, figsize=(5.5, 3.2)):
    """The Axes to draw on: ``ax``, or the single Axes of a new figure."""
    if ax is not None:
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
            raise InputError("ax", type(ax).__name__, "None or a pair of Axes") from None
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
    axes = [ax] if n == 1 and hasattr(ax, "plot") else list(np.atleast_1d(ax))
    if len(axes) != n or not all(hasattr(a, "plot") for a in axes):
        raise InputError("ax", type(ax).__name__, f"None or {n} Axes (one per unit of y)")
    return axes
