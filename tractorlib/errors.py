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
        shown = f"{value} {unit}".strip()
        super().__init__(f"{name} = {shown} is invalid: must be {valid}")


class DataFileError(ValueError):
    """A tractor data file is malformed: names the file, the key and what was expected."""

    def __init__(self, path, key, expected, found=None):
        self.path, self.key, self.expected = str(path), key, expected
        msg = f"{path}: key '{key}': expected {expected}"
        if found is not None:
            msg += f", found {found!r}"
        super().__init__(msg)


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
