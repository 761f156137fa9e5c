"""tractorlib: a companion library to Chapter 14, "Chassis Mechanics", of Goering, Stone,
Smith & Turnquist (2003), *Off-Road Vehicle Engineering Principles* (ASAE).

One module per analysis of the chapter; SI units inside (see :mod:`tractorlib.units`).

>>> import tractorlib as tl
>>> t = tl.load_tractor()
>>> t.name
'Homework tractor (Goering et al. 2003, ch. 14)'
"""

from . import (  # sections 14.7 and 14.8
    errors,
    handling,
    measurement,
    ride,
    stability,  # sections 14.6 and 14.9
    statics,  # sections 14.4 and 14.5
    traction,
    units,
)
from .components import Axle, Drivetrain, EngineCurve, Hitch, Tire
from .datafile import load_tires, load_tractor
from .errors import (
    DataFileError,
    EngineTorqueLimitError,
    InputError,
    PhysicalLimitError,
    StabilityLimitError,
    TractionLimitError,
)
from .results import EngineStallError, ImmobileError
from .statics import (
    axle_reactions,
    max_drawbar_pull,
    operating_point,
    solve_forces,
    stability_limited_pull,
)
from .tractor import Tractor

__version__ = "0.1.0"

__all__ = [
    "units",
    "errors",
    "traction",
    "measurement",
    "load_tractor",
    "load_tires",
    "Tractor",
    "Tire",
    "Axle",
    "Hitch",
    "EngineCurve",
    "Drivetrain",
    "InputError",
    "DataFileError",
    "PhysicalLimitError",
    "StabilityLimitError",
    "TractionLimitError",
    "EngineTorqueLimitError",
    "EngineStallError",
    "ImmobileError",
]
__all__ += ["stability"]
__all__ += ["ride", "handling"]
__all__ += [
    "statics",
    "axle_reactions",
    "stability_limited_pull",
    "solve_forces",
    "operating_point",
    "max_drawbar_pull",
]
