"""Input checks shared by every module. Each raises :class:`~tractorlib.errors.InputError`."""

import math

import numpy as np

from .errors import InputError

__all__ = [
    "finite",
    "positive",
    "nonnegative",
    "in_range",
    "fraction",
    "integer_at_least",
    "SLOPE_LIMIT",
    "DRAWBAR_ANGLE_LIMIT",
    "slope_and_drawbar_angle",
    "resistance_ratio",
    "broadcast_shape",
    "first_where",
]


def _arr(name, value, unit):
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InputError(name, value, "a real number", unit) from None
    return a


def _first_bad(a, mask):
    return a[mask].flat[0] if a.ndim else float(a)


def broadcast_shape(*arrays):
    """Shape the arguments broadcast to (scalars count as shape ``()``).

    >>> broadcast_shape(1.0, [1.0, 2.0], [[0.0], [1.0]])
    (2, 2)
    """
    return np.broadcast(*[np.asarray(a) for a in arrays]).shape


def first_where(values, mask):
    """First element of ``values`` where ``mask`` holds (the two broadcast together), as
    a float: the value an error message names.

    >>> first_where([1.0, 2.0, 3.0], [False, True, True])
    2.0
    """
    shape = broadcast_shape(values, mask)
    return float(np.broadcast_to(values, shape)[np.broadcast_to(mask, shape)].flat[0])


def finite(name, value, unit=""):
    """Return ``value`` as float/array, raising if any element is NaN or infinite."""
    a = _arr(name, value, unit)
    bad = ~np.isfinite(a)
    if np.any(bad):
        raise InputError(name, _first_bad(a, bad), "a finite number (not NaN or inf)", unit)
    return float(a) if a.ndim == 0 else a


def positive(name, value, unit=""):
    """Finite and strictly positive."""
    a = np.asarray(finite(name, value, unit))
    bad = a <= 0
    if np.any(bad):
        raise InputError(name, _first_bad(a, bad), f"> 0 {unit}".strip(), unit)
    return float(a) if a.ndim == 0 else a


def nonnegative(name, value, unit=""):
    """Finite and >= 0."""
    a = np.asarray(finite(name, value, unit))
    bad = a < 0
    if np.any(bad):
        raise InputError(name, _first_bad(a, bad), f">= 0 {unit}".strip(), unit)
    return float(a) if a.ndim == 0 else a


def in_range(name, value, lo=-math.inf, hi=math.inf, unit="", lo_open=False, hi_open=False):
    """Finite and within [lo, hi] (open ends as flagged)."""
    a = np.asarray(finite(name, value, unit))
    bad = (a <= lo if lo_open else a < lo) | (a >= hi if hi_open else a > hi)
    if np.any(bad):
        left = "<" if lo_open else "<="
        right = "<" if hi_open else "<="
        parts = []
        if lo > -math.inf:
            parts.append(f"{lo:g} {left}")
        parts.append(name)
        if hi < math.inf:
            parts.append(f"{right} {hi:g}")
        rng = " ".join(parts) + (f" {unit}" if unit else "")
        raise InputError(name, _first_bad(a, bad), rng, unit)
    return float(a) if a.ndim == 0 else a


def fraction(name, value):
    """A slip-like fraction: 0 <= value < 1."""
    return in_range(name, value, 0.0, 1.0, hi_open=True)


def integer_at_least(name, value, lo):
    """An integer >= lo."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < lo:
        raise InputError(name, value, f"an integer >= {lo}")
    return int(value)


# ----------------------------------------------------- the steady-state (statics) inputs
#: Valid slopes of the steady-state analyses are ``|slope| < SLOPE_LIMIT`` (45 deg), rad.
SLOPE_LIMIT = math.pi / 4
#: Valid drawbar angles there are ``|drawbar_angle| <= DRAWBAR_ANGLE_LIMIT`` (60 deg), rad.
DRAWBAR_ANGLE_LIMIT = math.pi / 3


def slope_and_drawbar_angle(slope, drawbar_angle):
    """``(beta, alpha)`` as float arrays, checked against :data:`SLOPE_LIMIT` and
    :data:`DRAWBAR_ANGLE_LIMIT` (rad)."""
    beta = in_range("slope", slope, -SLOPE_LIMIT, SLOPE_LIMIT, "rad", lo_open=True, hi_open=True)
    alpha = in_range(
        "drawbar_angle", drawbar_angle, -DRAWBAR_ANGLE_LIMIT, DRAWBAR_ANGLE_LIMIT, "rad"
    )
    return np.asarray(beta, dtype=float), np.asarray(alpha, dtype=float)


def resistance_ratio(name, value):
    """A motion-resistance ratio ``TF/R`` in ``[0, 1)`` as a float array."""
    return np.asarray(in_range(name, value, 0.0, 1.0, hi_open=True), dtype=float)
