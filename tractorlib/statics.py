"""Static force analysis and the steady operating point (sections 14.4--14.5).

Three levels of model, each a pure function of a :class:`~tractorlib.tractor.Tractor`:

* :func:`axle_reactions` -- the closed forms 14.15--14.19 for *given* motion-resistance
  ratios ``rho_i = TF_i/R_i`` (so that ``e_i = rho_i r_i``), with the moment arms of
  :func:`moment_arms`; :func:`stability_limited_pull` -- eq. 14.21, the pull that just
  unloads the front axle; :func:`traction_check` -- the simple traction test of problems
  14.4(b) and 14.5(b).
* :func:`solve_forces` -- the simultaneous solution of eq. 14.20 (13 equations in 14
  unknowns, closed by the front/rear travel-speed relation for 4WD, or by ``s_f = 0``,
  ``F_f = 0`` for a towed front axle) with the Brixius single-tyre relations and each
  tyre's load--deflection law, both through :class:`tractorlib.traction.AxleTires`.
* :func:`operating_point` -- the force solution plus the drive line (eqs 14.23--14.25):
  engine torque needed, engine speed on the full-throttle curve, axle and travel speeds,
  powers and efficiencies. :func:`max_drawbar_pull` reports the stability, traction and
  power limits and which one governs.

This module is the public face of the statics; the code lives in three modules of one
job each, in the order they build on each other (everything public is re-exported here,
so ``tractorlib.statics.X`` is the name to use):

* :mod:`tractorlib.reactions` -- the closed forms (14.15--14.19, 14.21), the moment arms
  and the traction check: no tyre model beyond a look-up;
* :mod:`tractorlib.forces` -- the reduced system of 14.20, its Newton and bracketed
  solution, :func:`solve_forces`;
* :mod:`tractorlib.operating` -- the drive line on top of it: :func:`operating_point`,
  :func:`max_drawbar_pull`.

Sign conventions are those of ``EQUATIONS.md`` section 0: ``slope`` (beta) is positive
uphill, ``drawbar_angle`` (alpha) is positive when the drawbar force points toward the
ground, ``drawbar_pull`` is the book's drawbar pull ``P cos(alpha)`` (N).

How the simultaneous solution is computed
-----------------------------------------
The 14 unknowns reduce to two, the front reaction ``R_f`` and the rear slip ``s_r``: every
other unknown follows explicitly (``R_r`` from the vertical balance, the tyre loads, the
deflections, the mobility numbers, ``TF_i``, ``F_i`` and ``s_f`` from the speed relation).
Two residuals remain -- the moment balance about the ground point below the rear-axle
centre (the 4WD force system of eq. 14.20: reactions and motion resistances through the
wheel centres, gross traction at the ground) and the horizontal balance. They are solved
by Newton's method with an analytic Jacobian (the tyre model's derivatives, with
``d(delta)/dW = 1/spring_rate``), **all points of an array at once**, each point
iterating on its own: a converged point leaves the iteration and a point is accepted
only once its own steps have converged, so an element of an array call equals the
scalar call of that element (status and numbers). Slip is kept in ``[s_lo, 1)`` where
``s_lo`` makes every slip non-negative (or at least ``min_slip`` of :func:`solve_forces`,
down to -0.5, when an axle may brake). A point whose Newton
iteration does not settle on the physical (lower) branch of the net-traction curve is
re-solved by a bracketed search on that branch: the slip of peak net thrust is located
as the root of d(thrust)/d(slip) along the moment balance by the Illinois variant of
regula falsi (which also decides whether a solution exists at all), then Newton from
the left, kept inside [s_lo, s_peak] by bisection, finds the root. Accepted points
satisfy every balance to ~1e-15 of the weight.

Failed points
-------------
Vectorised results carry a ``status`` array of words (:data:`tractorlib.results.STATUS`):

``"ok"``
    a valid operating point;
``"front_lift"``
    the balance needs ``R_f < 0``: the pull is above the stability limit (eq. 14.21);
``"rear_lift"``
    the balance needs ``R_r <= 0`` (forward overturn, e.g. steep downhill);
``"traction"``
    no slip in ``[0, 1)`` lets the tyres develop the thrust needed (eq. 14.22);
``"braking"``
    the thrust needed is below what the tyres give at zero slip (e.g. downhill with a
    small pull): the drive wheels would have to brake, outside this driving model;
``"deflection"``
    the balance puts a tyre at or beyond its section height (its rim on the ground),
    where the mobility number of 14.20 no longer holds;
``"torque"``
    (operating point only) the engine torque needed exceeds the full-throttle maximum;
``"stall"``
    (operating point; :func:`max_drawbar_pull` too) the full-throttle curve gives the torque needed only below the
    engine's lowest running speed (``EngineCurve.lowest_speed``): loaded that far, the
    engine lugs down and stalls (more than ``EngineCurve.max_running_torque``);
``"immobile"``
    (:func:`max_drawbar_pull` only) no positive pull is possible at any slip: the soil is
    too soft or the slope too steep for the tyres even to move the tractor.

A point where no slip balances the forces is ``"traction"`` even if the front would
also lift; ``"front_lift"`` means a balance exists but needs a negative front reaction.

Every field that a failed point cannot have is ``NaN`` **only** at points whose status
says why; for scalar input :meth:`ForceSolution.raise_for_status` raises the matching
:class:`~tractorlib.errors.PhysicalLimitError` subclass.

Examples
--------
>>> from tractorlib import load_tractor
>>> from tractorlib.statics import operating_point
>>> t = load_tractor()
>>> op = operating_point(t, 30e3, gear=7, drawbar_angle=np.radians(15), cone_index=1750e3)
>>> op.status, round(op.R_f / 1e3, 3), round(op.s_r, 3), round(op.travel_speed, 3)
('ok', 34.178, 0.074, 1.977)
"""

from __future__ import annotations

import numpy as np  # noqa: F401  (the doctests use it)

from ._validate import DRAWBAR_ANGLE_LIMIT, SLOPE_LIMIT
from .forces import ForceSolution, solve_forces
from .operating import DrawbarPullLimits, OperatingPoint, max_drawbar_pull, operating_point
from .reactions import (
    AxleReactions,
    MomentArms,
    StabilityLimit,
    TractionCheck,
    axle_reactions,
    moment_arms,
    stability_limited_pull,
    traction_check,
)
from .results import STATUS_ERRORS, BrakingRequiredError, RearLiftError, TyreDeflectionError

__all__ = [
    "MomentArms",
    "moment_arms",
    "AxleReactions",
    "axle_reactions",
    "StabilityLimit",
    "stability_limited_pull",
    "ForceSolution",
    "solve_forces",
    "OperatingPoint",
    "operating_point",
    "TractionCheck",
    "traction_check",
    "DrawbarPullLimits",
    "max_drawbar_pull",
    "BrakingRequiredError",
    "RearLiftError",
    "TyreDeflectionError",
    "STATUS_ERRORS",
    "SLOPE_LIMIT",
    "DRAWBAR_ANGLE_LIMIT",
]
