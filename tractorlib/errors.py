"""Exception types.

Two families:

* :class:`InputError` (a :class:`ValueError`) -- the caller gave a value outside the
  range the model accepts. The message names the parameter, the value and the valid
  range, e.g. ``wheelbase = -2.675 m is invalid: must be > 0 m``.
* :class:`PhysicalLimitError` -- the input is valid, but the tractor cannot do what was
  asked (the front wheels would lift, the tyres cannot develop the traction, the engine
  has not enough torque). The solvers report these as such, never as numbers.

Examples
--------
>>> from tractorlib.errors import InputError
>>> try:
...     raise InputError("slip", 1.2, "0 <= slip < 1")
... except ValueError as err:
...     print(err)
slip = 1.2 is invalid: must be 0 <= slip < 1
"""

import numbers
import os

__all__ = [
    "InputError",
    "DataFileError",
    "PhysicalLimitError",
    "StabilityLimitError",
    "TractionLimitError",
    "EngineTorqueLimitError",
    "OverturnError",
]


class InputError(ValueError):
    """A parameter is outside its valid range.

    Parameters
    ----------
    name : str
        Parameter name as the caller spelled it.
    value : object
        The offending value.
    valid : str
        The valid range, in words (``"> 0 m"``, ``"0 <= slip < 1"``).
    unit : str, optional
        Unit appended to the value in the message.
    """

    def __init__(self, name, value, valid, unit=""):
        self.name, self.value, self.valid = name, value, valid
        # a unit only after a number: "None N" or "'abc' m" would read as if they had one
        number = isinstance(value, numbers.Real) and not isinstance(value, bool)
        shown = f"{_show(value)} {unit}".strip() if number else _show(value)
        super().__init__(f"{name} = {shown} is invalid: must be {valid}")


def _show(value):
    """A value as an error message shows it: strings quoted, None as None, long text cut."""
    text = repr(value) if isinstance(value, (str, bytes)) else str(value)
    return text if len(text) <= 80 else text[:77] + "..."


class DataFileError(ValueError):
    """A data file is missing or malformed: names the file, the key and what was expected.

    Parameters
    ----------
    path : path-like
        The file (as the caller gave it, or as it was searched).
    key : str or None
        The dotted key (``"tractor.gravity_mm_per_s2"``), ``"(file)"`` for the file as a
        whole, or None when the file could not be found.
    expected : str
        What the key (or file) should have been, in words.
    found : object, optional
        The offending value, shown with ``repr``.

    Attributes
    ----------
    path, key, expected, found
        As given (``path`` as a string).

    Examples
    --------
    >>> print(DataFileError("t.toml", "tractor.gravity_m_per_s2", "a value > 0", 0.0))
    t.toml: key 'tractor.gravity_m_per_s2': expected a value > 0, found 0.0
    >>> print(DataFileError.not_found("/no/such/t.toml"))
    tractor data file not found: searched /no/such/t.toml
    """

    def __init__(self, path, key, expected, found=None, *, message=None):
        self.path, self.key, self.expected, self.found = str(path), key, expected, found
        if message is None:
            message = f"{path}: key '{key}': expected {expected}"
            if found is not None:
                message += f", found {found!r}"
        super().__init__(message)

    @classmethod
    def not_found(cls, path, what="tractor data file", hint=""):
        """The error for a file that is not there (or not a file): names the path searched.

        Parameters
        ----------
        path : path-like or None
            The path the caller gave (relative paths are shown resolved).
        what : str
            What the file is, for the message (``"tyre data file"``).
        hint : str, optional
            A sentence appended after a semicolon (how to pass another file).

        Returns
        -------
        DataFileError
        """
        tail = f"; {hint}" if hint else ""
        if path is None:
            msg = f"{what}: expected a path to a TOML file, found None{tail}"
            return cls("None", None, "a path to a TOML file", message=msg)
        try:
            searched = os.path.abspath(os.fspath(path))
        except TypeError:  # a Traversable inside a zip file, say
            searched = str(path)
        if os.path.isdir(searched):
            msg = f"{what} not found: {searched} is a directory, not a file{tail}"
        else:
            msg = f"{what} not found: searched {searched}{tail}"
        return cls(searched, None, "an existing TOML file", message=msg)


class PhysicalLimitError(RuntimeError):
    """Valid input, but the tractor cannot meet the request."""

    #: short status word used by vectorised results
    status = "limit"


class StabilityLimitError(PhysicalLimitError):
    """The front wheels would leave the ground (R_f < 0): pull above P_s, eq. 14.21."""

    status = "front_lift"


class TractionLimitError(PhysicalLimitError):
    """The tyres cannot develop the gross traction needed (mu_g above mu_max, eq. 14.22)."""

    status = "traction"


class EngineTorqueLimitError(PhysicalLimitError):
    """The engine cannot supply the torque needed in this gear (eq. 14.23)."""

    status = "torque"


class OverturnError(PhysicalLimitError):
    """The tractor passes the point of static instability (rearward or lateral overturn)."""

    status = "overturn"
