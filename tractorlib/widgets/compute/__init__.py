"""The apps' pure logic: one module per app, importable without matplotlib and ipywidgets.

Each ``compute_<app>(**slider_values)`` takes SI values and returns a frozen
:class:`AppResult` (``status``, ``message`` and plain numbers); the views in
:mod:`tractorlib.widgets` (painters, apps, static twins) call them. What the computes share
(the result base, messages, the tractor and settings checks) is
:mod:`tractorlib.widgets.compute._common`.

:data:`COMPUTE` maps every app's name to its compute function.

Examples
--------
>>> from tractorlib.widgets.compute import COMPUTE
>>> sorted(COMPUTE)
['ballast', 'drawbar', 'handling', 'lateral_overturn', 'lead', 'operating_point', 'rearward_overturn', 'ride']
>>> COMPUTE["operating_point"](7, 30e3).status
'ok'
"""

from __future__ import annotations

from ._common import DEFAULT_DRAWBAR_ANGLE, AppError, AppResult, explain
from .ballast import BallastResult, compute_ballast
from .drawbar import DrawbarResult, compute_drawbar
from .handling import HandlingResult, compute_handling
from .lateral import DEFAULT_LOADER, LateralOverturnAppResult, compute_lateral_overturn
from .lead import LeadResult, compute_lead
from .operating_point import OperatingPointResult, compute_operating_point
from .rearward import RearwardOverturnResult, compute_rearward_overturn
from .ride import RideResult, compute_ride

__all__ = [
    "COMPUTE",
    "AppResult",
    "AppError",
    "explain",
    "DEFAULT_DRAWBAR_ANGLE",
    "DEFAULT_LOADER",
    "compute_drawbar",
    "compute_operating_point",
    "compute_rearward_overturn",
    "compute_ride",
    "compute_handling",
    "compute_lateral_overturn",
    "compute_ballast",
    "compute_lead",
    "DrawbarResult",
    "OperatingPointResult",
    "RearwardOverturnResult",
    "RideResult",
    "HandlingResult",
    "LateralOverturnAppResult",
    "BallastResult",
    "LeadResult",
]

#: name -> ``compute_<app>`` for every app (the names of :data:`tractorlib.widgets.APPS`)
COMPUTE = {
    "drawbar": compute_drawbar,
    "operating_point": compute_operating_point,
    "rearward_overturn": compute_rearward_overturn,
    "ride": compute_ride,
    "handling": compute_handling,
    "lateral_overturn": compute_lateral_overturn,
    "ballast": compute_ballast,
    "lead": compute_lead,
}
