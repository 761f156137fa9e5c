"""Input checks shared by every module. Each raises :class:`~tractorlib.errors.InputError`.

The policy, decided once for the whole library (docs/DECISIONS.md#input-policy):

* **Numbers** are ``int``, ``float``, numpy real scalars, and -- where a parameter is
  vectorised -- lists, tuples and numpy arrays of those. ``None``, strings (also numeric
  ones such as ``"1.5"``), bytes, booleans (``True`` is not 1 N), complex numbers,
  dicts and other objects are rejected, with the value shown as given (``None`` as
  ``None``, strings quoted).
* **Scalar-only** parameters (``scalar=True``) reject lists and arrays of one or more
  dimensions; a 0-d array is a scalar.
* **Integers** (a gear, a count) are ``int`` or numpy integers, not floats (``3.0``),
  strings or booleans.
* **Flags** are ``True``/``False`` (or ``numpy.bool_``) only: ``"no"`` is not False.
* **Shapes**: vectorised parameters must broadcast together; :func:`broadcast` names
  each parameter and its shape when they do not.
"""

import math
import numbers

import numpy as np

from .errors import InputError

__all__ = [
    "real",
    "finite",
    "positive",
    "nonnegative",
    "in_range",
    "fraction",
    "integer",
    "integer_at_least",
    "flag",
    "choice",
    "instance",
    "broadcast",
    "SLOPE_LIMIT",
    "DRAWBAR_ANGLE_LIMIT",
    "slope_and_drawbar_angle",
    "resistance_ratio",
    "broadcast_shape",
    "first_where",
]

_REAL = "a real number"
_REAL_OR_ARRAY = "a real number or an array of real numbers"
_SCALAR = "a single real number (not a list or an array)"


def _not_a_number(value):
    """True for values the policy refuses as numbers before numpy sees them."""
    return (
        value is None
        or isinstance(value, (str, bytes, bool, np.bool_, complex, dict, set, frozenset))
        or (isinstance(value, numbers.Complex) and not isinstance(value, numbers.Real))
    )


def real(name, value, unit="", scalar=False):
    """``value`` as a float (0-d input) or a float array, without range checks.

    Parameters
    ----------
    name : str
        The parameter as the caller spelled it (used in the message).
    value : object
        What the caller passed.
    unit : str, optional
        Unit shown after the value in the message.
    scalar : bool, optional
        Reject lists and arrays with one or more dimensions.

    Returns
    -------
    float or numpy.ndarray

    Raises
    ------
    InputError
        For anything that is not a real number (see the module policy).

    Examples
    --------
    >>> real("mass", 3)
    3.0
    >>> real("mass", None, scalar=True)
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: mass = None is invalid: must be a real number
    >>> real("mass", "1.5")
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: mass = '1.5' is invalid: must be a real number or an array of real numbers
    """
    if type(value) is float:  # the common case, first
        return value
    want = _SCALAR if scalar else _REAL_OR_ARRAY
    if _not_a_number(value):
        raise InputError(name, value, _REAL if scalar else want, unit)
    try:
        a = np.asarray(value)
    except (TypeError, ValueError):  # ragged lists, objects numpy cannot take
        raise InputError(name, value, want, unit) from None
    if a.dtype.kind not in "iuf":
        raise InputError(name, value, want, unit)
    if scalar and a.ndim:
        raise InputError(name, value, _SCALAR, unit)
    a = np.asarray(a, dtype=float)
    return float(a) if a.ndim == 0 else a


def _first_bad(a, mask):
    return a[mask].flat[0] if a.ndim else float(a)


def _out(a):
    return float(a) if a.ndim == 0 else a


def broadcast_shape(*arrays):
    """Shape the arguments broadcast to (scalars count as shape ``()``).

    >>> broadcast_shape(1.0, [1.0, 2.0], [[0.0], [1.0]])
    (2, 2)
    """
    return np.broadcast(*[np.asarray(a) for a in arrays]).shape


def broadcast(**named):
    """Shape that the named arguments broadcast to, or an error naming them and their shapes.

    Parameters
    ----------
    **named
        ``parameter_name=value`` pairs (values already checked as numbers).

    Returns
    -------
    tuple of int

    Raises
    ------
    InputError
        When the shapes are incompatible: names the first parameter that does not fit
        and the shapes of all.

    Examples
    --------
    >>> broadcast(drawbar_pull=[1.0, 2.0, 3.0], slope=0.1)
    (3,)
    >>> broadcast(drawbar_pull=[1.0, 2.0, 3.0], slope=[0.1, 0.2])
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: slope = an array of shape (2,) is invalid: must be broadcastable with drawbar_pull (shape (3,))
    """
    shape = ()
    seen = []
    for name, value in named.items():
        s = np.shape(value)
        try:
            shape = np.broadcast_shapes(shape, s)
        except ValueError:
            others = ", ".join(f"{n} (shape {t})" for n, t in seen)
            raise InputError(
                name, _Shown(f"an array of shape {s}"), f"broadcastable with {others}"
            ) from None
        if s:
            seen.append((name, s))
    return shape


class _Shown(str):
    """A description shown in a message as is (not quoted like a string value)."""

    def __repr__(self):
        return str(self)


def first_where(values, mask):
    """First element of ``values`` where ``mask`` holds (the two broadcast together), as
    a float: the value an error message names.

    >>> first_where([1.0, 2.0, 3.0], [False, True, True])
    2.0
    """
    shape = broadcast_shape(values, mask)
    return float(np.broadcast_to(values, shape)[np.broadcast_to(mask, shape)].flat[0])


def finite(name, value, unit="", scalar=False):
    """Return ``value`` as float/array, raising if any element is NaN or infinite.

    >>> finite("slope", float("nan"))
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: slope = nan is invalid: must be a finite number (not NaN or inf)
    """
    a = real(name, value, unit, scalar)
    if type(a) is float:
        if math.isfinite(a):
            return a
        raise InputError(name, a, "a finite number (not NaN or inf)", unit)
    bad = ~np.isfinite(a)
    if np.any(bad):
        raise InputError(name, _first_bad(a, bad), "a finite number (not NaN or inf)", unit)
    return a


def positive(name, value, unit="", scalar=False):
    """Finite and strictly positive."""
    a = np.asarray(finite(name, value, unit, scalar))
    bad = a <= 0
    if np.any(bad):
        raise InputError(name, _first_bad(a, bad), f"> 0 {unit}".strip(), unit)
    return _out(a)


def nonnegative(name, value, unit="", scalar=False):
    """Finite and >= 0."""
    a = np.asarray(finite(name, value, unit, scalar))
    bad = a < 0
    if np.any(bad):
        raise InputError(name, _first_bad(a, bad), f">= 0 {unit}".strip(), unit)
    return _out(a)


def in_range(
    name, value, lo=-math.inf, hi=math.inf, unit="", lo_open=False, hi_open=False, scalar=False
):
    """Finite and within [lo, hi] (open ends as flagged).

    >>> in_range("slip", 1.2, 0.0, 1.0, hi_open=True)
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: slip = 1.2 is invalid: must be 0 <= slip < 1
    """
    a = np.asarray(finite(name, value, unit, scalar))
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
    return _out(a)


def fraction(name, value, scalar=False):
    """A slip-like fraction: 0 <= value < 1."""
    return in_range(name, value, 0.0, 1.0, hi_open=True, scalar=scalar)


def integer(name, value, lo=None, hi=None):
    """An ``int`` (or numpy integer) within ``[lo, hi]``; floats, strings and bools refused.

    >>> integer("gear", 3, 1, 16)
    3
    >>> integer("gear", 3.0, 1, 16)
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: gear = 3.0 is invalid: must be an integer 1..16
    """
    ok = not isinstance(value, (bool, np.bool_)) and isinstance(value, (int, np.integer))
    if not ok or (lo is not None and value < lo) or (hi is not None and value > hi):
        if lo is not None and hi is not None:
            rng = f"an integer {lo}..{hi}"
        elif lo is not None:
            rng = f"an integer >= {lo}"
        elif hi is not None:
            rng = f"an integer <= {hi}"
        else:
            rng = "an integer"
        raise InputError(name, value, rng)
    return int(value)


def integer_at_least(name, value, lo):
    """An integer >= lo."""
    return integer(name, value, lo)


def flag(name, value):
    """``True`` or ``False`` (a ``numpy.bool_`` too); ``"no"``, 0 and None are refused.

    >>> flag("driven", "no")
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: driven = 'no' is invalid: must be True or False
    """
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise InputError(name, value, "True or False")


def choice(name, value, options):
    """One of ``options`` (compared with ``==``; unhashable values are refused cleanly).

    >>> choice("kind", "rear", ("front", "rear"))
    'rear'
    >>> choice("kind", "side", ("front", "rear"))
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: kind = 'side' is invalid: must be one of 'front', 'rear'
    """
    for option in options:
        if type(value) is type(option) and value == option:
            return option
    raise InputError(name, value, "one of " + ", ".join(repr(o) for o in options))


def instance(name, value, cls, what=None):
    """``value`` if it is an instance of ``cls`` (a class or tuple), else an error.

    ``what`` names the expected thing in words (default: the class name with an article).

    >>> instance("tractor", None, int, "a Tractor")
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: tractor = None is invalid: must be a Tractor
    """
    if isinstance(value, cls):
        return value
    if what is None:
        names = [c.__name__ for c in (cls if isinstance(cls, tuple) else (cls,))]
        what = " or ".join(f"a {n}" for n in names)
    raise InputError(name, _describe(value), what)


def _describe(value):
    """How an object of the wrong type is shown: its repr when short, else its type."""
    if value is None or isinstance(value, (str, bytes, bool, numbers.Number)):
        return value
    text = repr(value)
    if len(text) > 60:
        text = f"a {type(value).__name__} object"
    return _Shown(text)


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
    broadcast(slope=beta, drawbar_angle=alpha)
    return np.asarray(beta, dtype=float), np.asarray(alpha, dtype=float)


def resistance_ratio(name, value):
    """A motion-resistance ratio ``TF/R`` in ``[0, 1)`` as a float array."""
    return np.asarray(in_range(name, value, 0.0, 1.0, hi_open=True), dtype=float)


def curve_values(name, values, unit="", most=100_000):
    """``values`` as a 1-D float array of 1 to ``most`` finite numbers (the x values of a
    curve), else an error naming ``name``.

    >>> curve_values("speed", [1, 2]).tolist()
    [1.0, 2.0]
    >>> curve_values("speed", [[1.0]])
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: speed = array([[1.]]) is invalid: must be 1 to 100000 values in a 1-D sequence
    """
    a = np.atleast_1d(np.asarray(finite(name, values, unit), dtype=float))
    if a.ndim != 1 or not 1 <= a.size <= most:
        raise InputError(name, _describe(a), f"1 to {most} values in a 1-D sequence")
    return a
