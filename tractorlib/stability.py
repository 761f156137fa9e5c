"""Rearward overturning (section 14.6) and lateral overturning in a steady turn (section 14.9).

This module gathers the two stability analyses of the chapter under one name; each lives in
its own module and every public name of both is re-exported here, so
``tractorlib.stability.X`` works for all of them:

* :mod:`tractorlib.rearward` (14.6, eqs 14.26--14.29) -- the chassis pivoting about the rear
  axle once the front wheels lift: :func:`~tractorlib.rearward.chassis_pivot`,
  :func:`~tractorlib.rearward.chassis_pitch_acceleration` (14.26),
  :func:`~tractorlib.rearward.static_instability_angle`,
  :func:`~tractorlib.rearward.critical_pitch_rate` (14.29) and
  :func:`~tractorlib.rearward.simulate_rearward_pitch` (14.26--14.27 integrated), whose
  :class:`~tractorlib.rearward.RearwardPitchResult` has ``status`` ``"overturn"``, ``"ok"``
  (recovers) or ``"undetermined"`` and a ``.plot()``.
* :mod:`tractorlib.lateral` (14.9, eqs 14.53--14.56) -- tipping about the axis through the
  outer contacts in a steady turn: :class:`~tractorlib.lateral.TippingAxis`,
  :class:`~tractorlib.lateral.FrontLoader`, :func:`~tractorlib.lateral.lateral_cg`,
  :func:`~tractorlib.lateral.overturn_speed` (14.53), :func:`~tractorlib.lateral.tipping_moment`
  and :func:`~tractorlib.lateral.lateral_overturn`, whose
  :class:`~tractorlib.lateral.LateralOverturnResult` has ``status`` ``"overturn"`` or ``"ok"``.

The status words are those of :data:`tractorlib.results.STATUS`.

Examples
--------
Problem 14.8 (beta = 15 deg, clutch released at theta = 20 deg):

>>> import math
>>> from tractorlib import load_tractor
>>> t = load_tractor()
>>> round(critical_pitch_rate(t, math.radians(20), math.radians(15)), 2)    # rad/s
1.31
>>> simulate_rearward_pitch(t, math.radians(20), 1.6, math.radians(15)).status
'overturn'

Problem 14.11 (R = 7 m; without and with the loaded front-end loader):

>>> round(overturn_speed(t, 7.0), 2)                                         # m/s
6.49
>>> round(overturn_speed(t, 7.0, FrontLoader(9000.0, 2.0, 1.75)), 2)
6.05
"""

# every public name (``__all__``) of both modules; no ``__all__`` here, so the API
# reference documents each object once, in its own module
from .lateral import *  # noqa: F403
from .rearward import *  # noqa: F403
