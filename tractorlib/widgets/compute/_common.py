"""What every app's compute shares: results, messages, the tractor and the settings checks.

No matplotlib and no ipywidgets here (nor in any module of :mod:`tractorlib.widgets.compute`):
the apps' pure logic imports and runs without them.

Every ``compute_<app>`` returns an :class:`AppResult`: a frozen dataclass with a
``status`` word and a ``message`` made of :func:`tractorlib.results.message` (the one home
of the status explanations) plus the app's context (which bound, which value).
"""

from __future__ import annotations

import functools
import math

from ... import _validate as v
from ...components import Hitch
from ...datafile import load_tractor
from ...errors import InputError, PhysicalLimitError
from ...results import STATUS, Result, result
from ...results import message as status_message
from ...tractor import _tractor as _checked_tractor

__all__ = [
    "AppResult",
    "AppError",
    "explain",
    "DEFAULT_DRAWBAR_ANGLE",
    "APP_WORDS",
    "PULL_RANGE",
    "CONE_INDEX_RANGE",
]

#: Drawbar angle alpha used by the homework (problems 14.4-14.6), rad.
DEFAULT_DRAWBAR_ANGLE = math.radians(15.0)

kN, deg = 1e3, math.pi / 180

#: Ranges the apps take beyond the statics' own: the drawbar pull (N) and the cone index
#: (Pa; 1 kPa is softer than any soil a tractor stands on, 100 MPa harder than concrete).
PULL_RANGE, CONE_INDEX_RANGE = (0.0, 1e7), (1e3, 1e8)


# ==================================================================== tractors
@functools.lru_cache(maxsize=4)
def _homework_tractor():
    return load_tractor()


def _tractor(tractor):
    """``tractor``, or the homework tractor for ``None``; anything else is refused."""
    return _homework_tractor() if tractor is None else _checked_tractor(tractor)


@functools.lru_cache(maxsize=64)
def _with_hitch_height(tractor, hitch_height):
    """The tractor with its hitch ``hitch_height`` m above the ground (same setback)."""
    return tractor.with_hitch(Hitch(tractor.hitch.behind, tractor.r_r - hitch_height))


def _hitch_tractor(tractor, hitch_height):
    if hitch_height is None:
        return tractor
    lo, hi = 0.05, tractor.r_r + 1.0
    v.real("hitch_height", hitch_height, "m", scalar=True)  # a number before its range
    if not lo <= hitch_height <= hi:
        raise InputError("hitch_height", hitch_height, f"{lo:g} <= hitch_height <= {hi:.3g} m", "m")
    return _with_hitch_height(tractor, round(float(hitch_height), 6))


def _stability_pull(statics, t, slope, drawbar_angle, rho):
    """``P_s cos(alpha)`` (eq. 14.21), N; 0 if the front wheels lift with no pull."""
    try:
        sl = statics.stability_limited_pull(
            t, slope=slope, drawbar_angle=drawbar_angle, rear_resistance_ratio=rho
        )
    except PhysicalLimitError:
        return 0.0
    return float(sl.pull)


# ==================================================================== settings
def _checked_settings(slope, drawbar_angle, cone_index):
    """The fixed settings as floats (single real numbers; slope and drawbar angle within
    the statics' limits, the cone index within :data:`CONE_INDEX_RANGE`)."""
    beta = v.in_range(
        "slope",
        slope,
        -v.SLOPE_LIMIT,
        v.SLOPE_LIMIT,
        "rad",
        lo_open=True,
        hi_open=True,
        scalar=True,
    )
    lim = v.DRAWBAR_ANGLE_LIMIT
    alpha = v.in_range("drawbar_angle", drawbar_angle, -lim, lim, "rad", scalar=True)
    ci = v.in_range("cone_index", cone_index, *CONE_INDEX_RANGE, "Pa", scalar=True)
    return beta, alpha, ci


def _checked_gear_pull(tractor, gear, drawbar_pull, slope, drawbar_angle, cone_index):
    """Tractor, gear, pull and settings of an app's compute, checked with their public
    names (shared by the operating-point, ballast, drawbar and lead apps)."""
    t = _tractor(tractor)
    gear = v.integer("gear", gear, 1, len(t.drivetrain.gear_ratios))
    pull = v.in_range("drawbar_pull", drawbar_pull, *PULL_RANGE, "N", scalar=True)
    return (t, gear, pull, *_checked_settings(slope, drawbar_angle, cone_index))


# ==================================================================== results
#: The apps' own status words, beside those of :data:`tractorlib.results.STATUS`: their
#: message is the app's context alone.
APP_WORDS = ("error", "resonance", "nonlinear", "radius")


def explain(word, context=""):
    """The message of an app's status: :func:`tractorlib.results.message` plus context.

    Parameters
    ----------
    word : str -- the status word (``"ok"`` gives ``None``): one of
        :data:`tractorlib.results.STATUS` or of :data:`APP_WORDS` (an app's own, like
        ``"resonance"``, whose message is the context alone)
    context : str -- the app's particulars (which bound, which value)

    Returns
    -------
    str or None

    Examples
    --------
    >>> explain("torque", "gear 15: 912 N m needed, 640 N m available")
    'the engine torque needed exceeds the full-throttle maximum (eq. 14.23); gear 15: 912 N m needed, 640 N m available'
    >>> explain("ok") is None
    True
    """
    v.choice("word", word, (*STATUS, *APP_WORDS))
    v.instance("context", context, str, "a string")
    return _explain(word, context)


def _explain(word, context):
    """:func:`explain` without the checks (results built by the apps themselves)."""
    if word == "ok":
        return None
    if word not in STATUS:
        return context or str(word)
    base = status_message(word)
    return f"{base}; {context}" if context else base


class AppResult(Result):
    """Base of the ``compute_<app>`` results (frozen dataclasses, see :func:`result`).

    Subclasses have the fields ``status`` (``"ok"`` or a status word) and ``context``
    (the app's particulars, ``""`` when there are none).

    Attributes
    ----------
    message : str or None -- ``None`` when the status is ``"ok"``; otherwise
        :func:`explain` of the status and the context: what went wrong and which bound
    """

    @property
    def message(self):
        """``None`` when all is well, else what limits the request (see :func:`explain`)."""
        return _explain(self.status, self.context)

    def _explain(self, word):
        return _explain(word, self.context) or status_message(word)


@result
class AppError(AppResult):
    """What an app shows when its compute function raised (never a traceback).

    Attributes
    ----------
    status : str -- ``"error"``
    context : str -- the error's text (the message)

    Examples
    --------
    >>> AppError("error", "hitch_height = 3 is outside 0.05 <= hitch_height <= 1.89 m").message
    'hitch_height = 3 is outside 0.05 <= hitch_height <= 1.89 m'
    """

    status: str
    context: str
