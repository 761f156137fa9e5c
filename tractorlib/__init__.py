"""tractorlib: a companion library to Chapter 14, "Chassis Mechanics", of Goering, Stone,
Smith & Turnquist (2003), *Off-Road Vehicle Engineering Principles* (ASAE).

One module per analysis of the chapter; SI units inside (see :mod:`tractorlib.units`).

>>> import tractorlib as tl
>>> t = tl.load_tractor()
>>> t.name
'Homework tractor (Goering et al. 2003, ch. 14)'
"""

from . import (  # sections 14.7 and 14.8
    calibration,
    errors,
    field,
    handling,
    measurement,
    ride,
    spec,
    stability,  # sections 14.6 and 14.9
    statics,  # sections 14.4 and 14.5
    tire_size,
    traction,
    units,
)
from .calibration import calibrate_soil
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
from .spec import load_spec, spec_sensitivity, tractor_from_spec
from .statics import (
    axle_reactions,
    max_drawbar_pull,
    operating_point,
    solve_forces,
    stability_limited_pull,
)
from .tire_size import parse_tire_size, tire_from_size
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
__all__ += ["spec", "tire_size", "calibration", "field", "load_spec", "tractor_from_spec"]
__all__ += ["spec_sensitivity", "parse_tire_size", "tire_from_size", "calibrate_soil"]
