"""Plots of the results of sections 14.4--14.11: the drawing half of their ``.plot()``.

Computing and drawing live apart (python-control's pattern): a result object's ``.plot()``
is a two-line delegate to a function here, so ``simulate_rearward_pitch(...).plot()``,
``natural_frequencies(t).plot()``, ``frequency_response(...).plot()``,
``ride_response(...).plot()`` and ``step_steer(...).plot()`` all draw with the code below.
The sweeps behind the curve plots live beside their analyses and return results with
``.plot()`` (``rearward.critical_rate_sweep``, ``handling.steer_angle_sweep`` and
``stability_sweep``, ``lateral.overturn_speed_sweep``, ``traction.traction_ratio_sweep``,
``measurement.raised_weighing_error_sweep`` and ``pendulum_inertia_sweep``); the
``*_curves`` functions here are ``sweep(...).plot(ax)`` in one call.

Every function takes ``ax=None`` (a new figure is made) or the Axes to draw on, and returns
the matplotlib artists it drew. Every axis label carries its unit.

Examples
--------
>>> import math
>>> import matplotlib.pyplot as plt
>>> from tractorlib import load_tractor, stability
>>> t = load_tractor()
>>> run = stability.simulate_rearward_pitch(t, math.radians(20), 1.6, math.radians(15))
>>> lines = plot_rearward_pitch(run)
>>> lines[0].axes.get_ylabel()
'pitch angle theta (deg)'
>>> plt.close("all")
"""

# re-exported by name (``X as X``) and without ``__all__`` here, so the API page documents
# each function once, in the module that defines it
from .responses import critical_rate_curves as critical_rate_curves
from .responses import overturn_speed_curves as overturn_speed_curves
from .responses import plot_critical_rates as plot_critical_rates
from .responses import plot_frequency_response as plot_frequency_response
from .responses import plot_mode_frames as plot_mode_frames
from .responses import plot_natural_modes as plot_natural_modes
from .responses import plot_overturn_speeds as plot_overturn_speeds
from .responses import plot_rearward_pitch as plot_rearward_pitch
from .responses import plot_ride_response as plot_ride_response
from .responses import plot_simulation as plot_simulation
from .responses import plot_speed_curves as plot_speed_curves
from .responses import plot_step_steer as plot_step_steer
from .responses import stability_curves as stability_curves
from .responses import steer_angle_curves as steer_angle_curves
from .statics import pendulum_inertia_curve as pendulum_inertia_curve
from .statics import plot_pendulum_inertia as plot_pendulum_inertia
from .statics import plot_raised_weighing_error as plot_raised_weighing_error
from .statics import plot_statics_sweep as plot_statics_sweep
from .statics import plot_traction_ratios as plot_traction_ratios
from .statics import raised_weighing_error_curve as raised_weighing_error_curve
from .statics import traction_ratio_curves as traction_ratio_curves
