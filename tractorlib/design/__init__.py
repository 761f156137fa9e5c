"""Setting up the tractor: ballast, weight split and 4WD lead (beyond the chapter).

The chapter analyses a given tractor; this package uses those analyses to choose a set-up.
Every public name of its three modules is re-exported here, so ``tractorlib.design.X``
works for all of them:

* :mod:`tractorlib.design.ballast` -- ballast as a mass at a point (front weights,
  rear-wheel weights, liquid), the new tractor through the composite-body relations of
  14.11 (:func:`add_ballast`, :func:`remove_ballast`), the same on arrays
  (:func:`mass_properties`) and a check at rest (:func:`check_setup`);
* :mod:`tractorlib.design.study` -- a :class:`Duty`, the grid study of operating point and
  margins (:func:`ballast_study`) and the constrained best ballast (:func:`optimum_ballast`);
* :mod:`tractorlib.design.lead` -- the 4WD lead study over G_f/G_r: slips, tractive
  efficiency and circulating (wind-up) power (:func:`lead_study`).

Examples
--------
>>> import numpy as np
>>> from tractorlib import load_tractor
>>> from tractorlib import design
>>> t = design.add_ballast(load_tractor(), design.rear_wheel_weights(500.0))
>>> round(t.mass)
10688
"""

from .ballast import *  # noqa: F403
from .lead import *  # noqa: F403
from .study import *  # noqa: F403
