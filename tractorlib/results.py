"""One vocabulary for results: status words, their messages and errors, and a result base.

Every analysis that can fail reports a ``status``: a word from :data:`STATUS` (a string for
scalar input, an array of strings for array input). Each word has one meaning, one message
and one exception class, whichever module reports it:

==================  ==========================================================  ======================
status              meaning                                                     scalar error
==================  ==========================================================  ======================
``"ok"``            a valid result                                              --
``"front_lift"``    the balance needs R_f < 0: pull above the stability limit   StabilityLimitError
``"rear_lift"``     the balance needs R_r <= 0 (forward overturn)               RearLiftError
``"traction"``      no slip below 1 develops the thrust needed (eq. 14.22)      TractionLimitError
``"braking"``       thrust needed below the zero-slip value: wheels must brake  BrakingRequiredError
``"torque"``        engine torque needed above the full-throttle maximum        EngineTorqueLimitError
``"stall"``         torque only below the lowest running speed: engine stalls   EngineStallError
``"immobile"``      no positive pull possible (soil too soft, slope too steep)  ImmobileError
``"no_net_pull"``   motion resistance above gross traction at this slip         PhysicalLimitError
``"deflection"``    a tyre would deflect beyond its section height              TyreDeflectionError
``"overturn"``      the chassis passes its point of static instability          OverturnError
``"undetermined"``  a simulation ended before either outcome                    PhysicalLimitError
``"unstable"``      a natural mode has omega^2 <= 0 (statically unstable)       PhysicalLimitError
``"yaw_unstable"``  an eigenvalue of 14.48-14.49 has a positive real part       PhysicalLimitError
``"overload"``      a tyre carries more than its rated load                     PhysicalLimitError
``"infeasible"``    no set-up in the range meets every constraint asked for     PhysicalLimitError
``"windup"``        4WD: one axle brakes against the other (power circulates)   PhysicalLimitError
==================  ==========================================================  ======================

:class:`Result` is the base of the result dataclasses: ``.ok``, ``.message``,
:meth:`Result.raise_for_status`, a one-line ``repr`` and a small HTML table for notebooks.
Decorate a result class with :func:`result` (a frozen dataclass that keeps the base's
``repr``). :func:`scalar_or_array` is the one helper that turns 0-d arrays into floats.

Examples
--------
>>> from tractorlib.results import STATUS, message
>>> message("front_lift")
'the front wheels would lift (R_f < 0): the pull exceeds the stability limit of eq. 14.21'
>>> sorted(STATUS)[:3]
['braking', 'deflection', 'front_lift']
"""

from __future__ import annotations

import html
from dataclasses import dataclass, fields

import numpy as np

from .errors import (
    EngineTorqueLimitError,
    OverturnError,
    PhysicalLimitError,
    StabilityLimitError,
    TractionLimitError,
)

__all__ = [
    "STATUS",
    "STATUS_ERRORS",
    "BrakingRequiredError",
    "EngineStallError",
    "ImmobileError",
    "RearLiftError",
    "TyreDeflectionError",
    "Result",
    "result",
    "message",
    "scalar_or_array",
]


class BrakingRequiredError(PhysicalLimitError):
    """The drive wheels would have to brake (negative slip): outside the driving model."""

    status = "braking"


class EngineStallError(EngineTorqueLimitError):
    """The engine gives the torque needed only below its lowest running speed: it stalls."""

    status = "stall"


class ImmobileError(TractionLimitError):
    """No positive drawbar pull is possible: the tyres cannot even move the tractor."""

    status = "immobile"


class RearLiftError(StabilityLimitError):
    """The rear axle would be unloaded (R_r <= 0): forward overturn."""

    status = "rear_lift"


class TyreDeflectionError(PhysicalLimitError):
    """A tyre would deflect beyond its section height (the rim would reach the ground)."""

    status = "deflection"


#: status word -> (message, exception class raised for a scalar result with that status)
STATUS = {
    "ok": ("a valid result", None),
    "front_lift": (
        "the front wheels would lift (R_f < 0): the pull exceeds the stability limit of eq. 14.21",
        StabilityLimitError,
    ),
    "rear_lift": ("the rear axle would be unloaded (R_r <= 0)", RearLiftError),
    "traction": (
        "the tyres cannot develop the tractive force needed at any slip below 1 (eq. 14.22)",
        TractionLimitError,
    ),
    "braking": (
        "the drive wheels would have to brake (thrust needed below the zero-slip value)",
        BrakingRequiredError,
    ),
    "torque": (
        "the engine torque needed exceeds the full-throttle maximum (eq. 14.23)",
        EngineTorqueLimitError,
    ),
    "stall": (
        "the engine gives the torque needed only below its lowest running speed: at full "
        "throttle it lugs down and stalls (eq. 14.23)",
        EngineStallError,
    ),
    "immobile": (
        "the tractor cannot move: no positive drawbar pull is possible at any slip "
        "(soil too soft or slope too steep for the tyres, eq. 14.22)",
        ImmobileError,
    ),
    "no_net_pull": (
        "at this slip the motion resistance exceeds the gross traction: the tyre gives no "
        "net pull (tractive efficiency undefined)",
        PhysicalLimitError,
    ),
    "deflection": (
        "a tyre would deflect beyond its section height (the rim would reach the ground)",
        TyreDeflectionError,
    ),
    "overturn": (
        "the chassis passes its point of static instability and overturns",
        OverturnError,
    ),
    "undetermined": (
        "the simulation ended before the tractor either overturned or recovered",
        PhysicalLimitError,
    ),
    "unstable": (
        "a natural mode has omega^2 <= 0: the sprung body is statically unstable",
        PhysicalLimitError,
    ),
    "yaw_unstable": (
        "the vehicle is directionally unstable: an eigenvalue of eqs 14.48-14.49 has a "
        "positive real part (an oversteering vehicle above its critical speed)",
        PhysicalLimitError,
    ),
    "overload": (
        "a tyre would carry more than its rated load (the tyre maker's limit)",
        PhysicalLimitError,
    ),
    "infeasible": (
        "no set-up in the range searched meets every constraint asked for",
        PhysicalLimitError,
    ),
    "windup": (
        "a 4WD point where one axle brakes against the other: power circulates through the "
        "drive line (wind-up); the forces balance but the set-up wastes power",
        PhysicalLimitError,
    ),
}

#: status word -> exception class (every word but ``"ok"``)
STATUS_ERRORS = {word: err for word, (_msg, err) in STATUS.items() if err is not None}


def message(word):
    """The message for one status word (the word itself if it is not in :data:`STATUS`)."""
    entry = STATUS.get(str(word))
    return entry[0] if entry is not None else str(word)


def scalar_or_array(x):
    """A 0-d array (or numpy scalar) becomes a Python scalar; other arrays stay arrays.

    >>> scalar_or_array(np.float64(2.5)), scalar_or_array(np.array([1.0, 2.0]))
    (2.5, array([1., 2.]))
    """
    a = np.asarray(x)
    if a.ndim == 0:
        return a.item()
    return a


def result(cls=None, **kwargs):
    """Decorator for result classes: a frozen dataclass that keeps :class:`Result`'s repr.

    ``@dataclass`` would otherwise write its own (very long) ``__repr__`` over the base's.
    """

    def wrap(c):
        return dataclass(frozen=True, repr=False, **kwargs)(c)

    return wrap if cls is None else wrap(cls)


def _fmt_value(value, unit=""):
    if isinstance(value, (bool, np.bool_)):
        return str(bool(value))
    if isinstance(value, (int, float, np.integer, np.floating)):
        return f"{value:.4g} {unit}".rstrip()
    if isinstance(value, str):
        return repr(value)
    if isinstance(value, np.ndarray):
        if value.size == 0:
            return f"array(shape={value.shape})"
        if value.dtype.kind in "fiu":
            finite = value[np.isfinite(value)] if value.dtype.kind == "f" else value
            if finite.size == 0:
                span = "all non-finite"
            else:
                span = f"{finite.min():.4g}..{finite.max():.4g} {unit}".rstrip()
            return f"array(shape={value.shape}, {span})"
        if value.dtype.kind in "UO":
            words, counts = np.unique(value.astype(str), return_counts=True)
            inner = ", ".join(f"{w}: {c}" for w, c in zip(words, counts))
            return f"array(shape={value.shape}, {inner})"
        return f"array(shape={value.shape})"
    if value is None:
        return "None"
    return type(value).__name__


class Result:
    """Base of result objects: status vocabulary, a one-line repr and an HTML table.

    Subclasses are dataclasses (see :func:`result`) with a ``status`` field or property
    whenever they can fail. Two class attributes shape the summaries:

    ``_summary``
        names of the fields shown by ``repr`` (default: ``status`` and the first five fields);
    ``_units``
        field name -> unit string, shown after values in ``repr`` and the HTML table.

    A third declares the one exception to "no non-finite number with status ``"ok"``":

    ``_unbounded``
        names of the fields whose value is ``+inf`` by definition where a limit is never
        reached (a pull that never lifts the front wheels, say); each class documents
        when. NaN (and ``-inf``) are never valid values of an ``"ok"`` result; the
        hostile-input tests hold every result to that.
    """

    _summary: tuple = ()
    _units: dict = {}
    _unbounded: tuple = ()

    # -- status -------------------------------------------------------------------------
    @property
    def ok(self):
        """True (or a boolean array) where the status is ``"ok"``."""
        st = np.asarray(getattr(self, "status", "ok"))
        return bool(st == "ok") if st.ndim == 0 else st == "ok"

    @property
    def message(self):
        """What the status means, in words (an array of messages for array results)."""
        st = np.asarray(getattr(self, "status", "ok"))
        if st.ndim == 0:
            return message(st.item())
        return np.vectorize(message, otypes=[object])(st)

    def _explain(self, word):
        return message(word)

    def raise_for_status(self):
        """Raise the :class:`~tractorlib.errors.PhysicalLimitError` subclass of the (first)
        failed point; return ``self`` if every point is ``"ok"``."""
        status = getattr(self, "status", "ok")
        st = np.atleast_1d(np.asarray(status))
        bad = np.flatnonzero(st != "ok")
        if bad.size == 0:
            return self
        k = int(bad[0])
        word = str(st[k])
        where = "" if np.ndim(status) == 0 else f" (point {k} of {st.size})"
        raise STATUS_ERRORS.get(word, PhysicalLimitError)(self._explain(word) + where)

    # -- summaries ----------------------------------------------------------------------
    def _field_names(self):
        try:
            return [f.name for f in fields(self)]
        except TypeError:
            return [k for k in vars(self) if not k.startswith("_")]

    def _summary_names(self):
        if self._summary:
            return list(self._summary)
        names = self._field_names()
        head = ["status"] if hasattr(self, "status") else []
        return head + [n for n in names if n != "status"][:5]

    def __repr__(self):
        parts = []
        for name in self._summary_names():
            try:
                value = getattr(self, name)
            except Exception:  # a derived property that cannot be evaluated here
                continue
            parts.append(f"{name}={_fmt_value(value, self._units.get(name, ''))}")
        return f"{type(self).__name__}({', '.join(parts)})"

    def _repr_html_(self):
        rows = []
        names = self._field_names()
        if hasattr(self, "status") and "status" not in names:
            names = ["status", *names]
        for name in names:
            try:
                value = getattr(self, name)
            except Exception:
                continue
            text = _fmt_value(value, self._units.get(name, ""))
            rows.append(
                f"<tr><td><code>{html.escape(name)}</code></td><td>{html.escape(text)}</td></tr>"
            )
        title = html.escape(type(self).__name__)
        return (
            f"<table><caption style='text-align:left'><b>{title}</b></caption>"
            + "".join(rows)
            + "</table>"
        )
