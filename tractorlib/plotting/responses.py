"""Plots of the responses of sections 14.3 and 14.6--14.9: simulated runs, rearward pitch,
bounce and pitch modes and responses, step steer, and the sweep curves of 14.6--14.9.
"""

from __future__ import annotations

import math

import numpy as np

from .. import _validate as v
from ..errors import InputError
from ..handling import eigenvalues, steady_state_steer
from ..lateral import overturn_speed
from ..rearward import critical_pitch_rate, static_instability_angle
from ._common import (
    _DEG,
    _axes,
    _axes_column,
    _axes_pair,
    _count,
    _instance,
    _quantity,
    _sweep,
    _tractor,
)

__all__ = [
    "plot_rearward_pitch",
    "plot_natural_modes",
    "plot_mode_frames",
    "plot_frequency_response",
    "plot_ride_response",
    "plot_step_steer",
    "critical_rate_curves",
    "steer_angle_curves",
    "stability_curves",
    "overturn_speed_curves",
    "plot_simulation",
]


# ------------------------------------------------------------ rearward pitch (14.6)
def plot_rearward_pitch(res, ax=None):
    """Pitch angle against time with the static-instability angle (eqs 14.26--14.27).

    Parameters
    ----------
    res : RearwardPitchResult -- from :func:`tractorlib.rearward.simulate_rearward_pitch`
    ax : Axes, optional

    Returns
    -------
    list of Artist -- the history line, the static-instability line and (if the clutch was
    released) the release line
    """
    _instance("res", res, ("rearward:RearwardPitchResult",), "a RearwardPitchResult")
    ax = _axes(ax)
    lines = ax.plot(res.t, np.degrees(res.theta), label="pitch angle")
    lines.append(
        ax.axhline(math.degrees(res.theta_static), ls="--", color="C3", label="static instability")
    )
    if res.declutch_time is not None:
        lines.append(ax.axvline(res.declutch_time, ls=":", color="0.5", label="clutch released"))
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("pitch angle theta (deg)")
    words = {"overturn": "overturns", "ok": "recovers", "undetermined": "undetermined"}
    ax.set_title(f"rearward pitch: {words.get(res.status, res.status)}")
    ax.legend()
    return lines


def critical_rate_curves(tractor, slopes, ax=None, points=141):
    """Critical pitch rate (eq. 14.29) against the pitch angle, one curve per slope.

    Each curve runs from theta = 0 to that slope's static-instability angle.

    Parameters
    ----------
    tractor : Tractor
    slopes : sequence of float, rad -- 1 to 50 slopes, each abs < pi/2
    ax : Axes, optional
    points : int -- points per curve, 2 to 10 000

    Returns
    -------
    list of Line2D

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from tractorlib import load_tractor
    >>> lines = critical_rate_curves(load_tractor(), [0.0, 0.26])
    >>> [ln.get_label() for ln in lines]
    ['slope 0 deg', 'slope 14.9 deg']
    >>> plt.close("all")
    """
    _tractor(tractor)
    betas = _sweep("slopes", slopes, "rad", most=50)
    half = math.pi / 2
    v.in_range("slopes", betas, -half, half, "rad", lo_open=True, hi_open=True)
    points = _count("points", points, 2, 10_000)
    ax = _axes(ax)
    lines = []
    for beta in betas:
        top = max(float(static_instability_angle(tractor, beta)), 0.0)
        theta = np.linspace(0.0, top, points)
        rate = critical_pitch_rate(tractor, theta, beta)
        lines += ax.plot(np.degrees(theta), rate, label=f"slope {math.degrees(beta):.3g} deg")
    ax.set_xlabel("pitch theta (deg)")
    ax.set_ylabel("critical pitch rate (rad/s)")
    ax.set_title("faster than this at theta: overturns (eq. 14.29)")
    ax.legend()
    return lines


# ------------------------------------------------------------ bounce and pitch (14.7)
def _mode_title(j, f, node):
    where = "pure bounce" if np.isinf(node) else f"node {node:+.2f} m from the CG"
    return f"mode {j + 1}: {f:.2f} Hz, {where}"


def plot_natural_modes(modes, ax=None, tractor=None, amplitude=0.15):
    """The bounce--pitch mode shapes (eq. 14.45), each at its two extreme positions.

    Without a tractor: one Axes, each mode as the line from the rear to the front axle,
    displaced ``Z - x Theta`` (drawn upward positive, scaled so that the larger axle
    displacement is ``amplitude``), its node marked. With a tractor: the side-view sketch
    of :func:`tractorlib.drawing.draw_mode_shape` over its dashed rest outline, one Axes
    per mode (``ax`` then a pair of Axes).

    Parameters
    ----------
    modes : NaturalModes -- one set (from scalar spring rates), every mode stable
    ax : Axes (or a pair with ``tractor``), optional
    tractor : Tractor, optional
    amplitude : float, m -- drawn displacement (a visual exaggeration), 0 < amplitude <= 10

    Returns
    -------
    list -- Line2D artists, or with a tractor the (reference, displaced) sketches per mode

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from tractorlib import load_tractor, ride
    >>> lines = plot_natural_modes(ride.natural_frequencies(load_tractor()))
    >>> lines[0].axes.get_xlabel()
    'position ahead of the CG x (m)'
    >>> plt.close("all")
    """
    _instance("modes", modes, ("bounce_pitch:NaturalModes",), "a NaturalModes")
    _tractor(tractor, optional=True)
    amplitude = v.in_range("amplitude", amplitude, 0.0, 10.0, "m", lo_open=True, scalar=True)
    shapes = modes.shapes  # checks: one set, stable
    if tractor is not None:
        from ..drawing import draw_mode_shape

        pair = _axes_pair(ax, (7, 6.4), sharex=False)
        return [
            draw_mode_shape(a, tractor, z, th, amplitude, _mode_title(j, f, node))
            for j, (a, (f, z, th), node) in enumerate(zip(pair, shapes, modes.node))
        ]
    ax = _axes(ax, (6, 3.4))
    a1 = 1.0 if modes.a1 is None else float(modes.a1)
    a2 = 1.0 if modes.a2 is None else float(modes.a2)
    x = np.linspace(-a1, a2, 50)
    lines = [ax.axhline(0.0, color="0.6", lw=0.8)]
    for j, ((f, z, th), node) in enumerate(zip(shapes, modes.node)):
        rise = -(z - x * th)
        rise *= amplitude / np.max(np.abs(rise[[0, -1]]))
        color = f"C{j}"
        lines += ax.plot(x, rise, color=color, label=_mode_title(j, f, node))
        lines += ax.plot(x, -rise, color=color, ls="--")
        if not np.isinf(node) and -a1 - 0.5 <= node <= a2 + 0.5:
            lines += ax.plot([node], [0.0], "v", color=color, ms=8)
    lines += ax.plot([-a1, 0.0, a2], [0.0, 0.0, 0.0], "ko", ms=4)
    for xx, name in ((-a1, "rear axle"), (0.0, "CG"), (a2, "front axle")):
        ax.annotate(name, (xx, 0.0), (0, 6), textcoords="offset points", ha="center", fontsize=8)
    ax.set_xlabel("position ahead of the CG x (m)")
    ax.set_ylabel("rise (m, scaled)")
    ax.set_title("bounce-pitch modes at their extreme positions (eq. 14.45)", fontsize=10)
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.2))
    return lines


def plot_mode_frames(frames, ax=None):
    """Strobe view of :class:`~tractorlib.bounce_pitch.ModeFrames`: the rise of the points
    ``x`` at every frame, one Axes per mode (``ax`` a pair of Axes, optional).

    Returns
    -------
    list of Line2D

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from tractorlib import load_tractor, ride
    >>> lines = plot_mode_frames(ride.mode_frames(load_tractor(), phase=[0.0, 1.0, 2.0]))
    >>> len(lines)
    6
    >>> plt.close("all")
    """
    _instance("frames", frames, ("bounce_pitch:ModeFrames",), "a ModeFrames")
    pair = _axes_pair(ax, (6, 5))
    lines = []
    for j, a in enumerate(pair):
        rise_mm = -frames.displacement[j] * 1e3  # (n_p, n_x)
        for k in range(rise_mm.shape[0]):
            lines += a.plot(frames.x, rise_mm[k], color=f"C{j}", alpha=0.5, lw=1)
        a.set_ylabel("rise (mm)")
        a.set_title(_mode_title(j, float(frames.frequency[j]), float(frames.node[j])), fontsize=10)
    pair[1].set_xlabel("position ahead of the CG x (m)")
    return lines


def plot_frequency_response(resp, ax=None):
    """Bounce and pitch amplitude per metre of ground wave, against frequency or speed.

    The sweep must be one-dimensional: frequencies at one speed (x axis: frequency, Hz) or
    speeds at one frequency (x axis: travel speed, m/s).

    Returns
    -------
    list of Line2D -- bounce, pitch

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from tractorlib import load_tractor, ride
    >>> mdl = ride.ride_model(load_tractor(), C_f=4e3, C_r=8e3)
    >>> lines = plot_frequency_response(ride.frequency_response(mdl, [0.5, 1.0, 2.0], 5.0))
    >>> lines[0].axes.get_xlabel()
    'excitation frequency f (Hz)'
    >>> plt.close("all")
    """
    _instance("resp", resp, ("ride_forced:FrequencyResponse",), "a FrequencyResponse")
    f, u = np.asarray(resp.frequency), np.asarray(resp.speed)
    if f.ndim != 1:
        raise InputError("response", f"a sweep of shape {f.shape}", "a 1-D sweep to plot")
    if np.ptp(f) > 0 or np.ptp(u) == 0:
        x, xlabel = f, "excitation frequency f (Hz)"
        title = f"ground wave at {u[0]:.3g} m/s" if np.ptp(u) == 0 else "ground wave"
    else:
        x, xlabel = u, "travel speed u (m/s)"
        title = f"ground wave of {f[0]:.3g} Hz"
    ax = _axes(ax)
    lines = ax.plot(x, np.abs(resp.bounce), label="bounce (m/m)")
    lines += ax.plot(x, np.abs(resp.pitch), label="pitch (rad/m)")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("amplitude per m of ground wave (m/m, rad/m)")
    ax.set_title(title)
    ax.legend()
    return lines


def plot_ride_response(resp, ax=None):
    """Bounce of the CG and ground under the tyres (mm, upward positive), and pitch (deg,
    nose-up positive), against time: two stacked Axes (``ax`` a pair, optional).

    Returns
    -------
    list of Line2D -- CG rise, ground under the front and under the rear tyres, pitch

    Examples
    --------
    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> from tractorlib import load_tractor, ride
    >>> bump = lambda x: np.where(x > 2.0, -0.05, 0.0)
    >>> r = ride.ride_response(load_tractor(), 2.0, bump, 4.0, 100.0, damping=(4e3, 8e3))
    >>> lines = plot_ride_response(r)
    >>> [ln.axes.get_ylabel() for ln in lines[::3]]
    ['rise (mm)', 'pitch, nose-up (deg)']
    >>> plt.close("all")
    """
    _instance("resp", resp, ("ride_forced:RideResponse",), "a RideResponse")
    top, bottom = _axes_pair(ax, (6, 4.4))
    lines = top.plot(resp.t, -resp.z * 1e3, label="CG")
    lines += top.plot(resp.t, -resp.z_gf * 1e3, ls="--", color="0.4", lw=1, label="ground, front")
    lines += top.plot(resp.t, -resp.z_gr * 1e3, ls=":", color="0.4", lw=1, label="ground, rear")
    top.set_ylabel("rise (mm)")
    top.legend(fontsize=8)
    lines += bottom.plot(resp.t, np.degrees(resp.theta), color="C1")
    bottom.set_ylabel("pitch, nose-up (deg)")
    bottom.set_xlabel("time t (s)")
    return lines


# ------------------------------------------------------------ handling (14.8)
def plot_step_steer(resp, ax=None):
    """Yaw rate after a step steer, with the steady state of eq. 14.52.

    Returns
    -------
    list of Line2D -- yaw rate, steady state

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from tractorlib import handling, load_tractor
    >>> s = handling.step_steer(load_tractor(), 5.0, 0.05, duration=3.0, yaw_inertia="pitch")
    >>> lines = plot_step_steer(s)
    >>> lines[0].axes.get_ylabel()
    'yaw rate r (rad/s)'
    >>> plt.close("all")
    """
    _instance("resp", resp, ("handling:StepSteerResponse",), "a StepSteerResponse")
    ax = _axes(ax, (5.5, 3))
    lines = ax.plot(resp.t, resp.r, label="yaw rate r")
    lines.append(ax.axhline(resp.r_ss, ls="--", color="k", lw=0.8, label="steady state (14.52)"))
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("yaw rate r (rad/s)")
    note = "" if resp.status == "ok" else " (unstable)"
    ax.set_title(
        f"step steer {math.degrees(resp.steer_angle):.3g} deg at {resp.speed:.3g} m/s{note}"
    )
    ax.legend()
    return lines


_SYSTEMS = ("tractor:Tractor", "handling:BicycleModel")
_SYSTEM = "a Tractor, a BicycleModel or a dict label -> one of those"


def _systems(systems):
    named = list(systems.items()) if isinstance(systems, dict) else [(None, systems)]
    if not named or len(named) > 20:
        raise InputError("systems", v._describe(systems), "1 to 20 systems")
    for label, system in named:
        if label is not None and not isinstance(label, str):
            raise InputError("systems", v._describe(systems), "labels that are strings")
        _instance("systems", system, _SYSTEMS, _SYSTEM)
    return named


def _speed_curves(systems, speed, ax, y_of, ylabel):
    """One curve ``y_of(system, u)`` against the speed ``u`` per system, labelled (with a
    legend) when ``systems`` is a dict; returns the axes and the lines."""
    named = _systems(systems)
    u = _sweep("speed", speed, "m/s")
    ax = _axes(ax)
    lines = []
    for label, system in named:
        lines += ax.plot(u, y_of(system, u), label=label)
    ax.set_xlabel("speed u (m/s)")
    ax.set_ylabel(ylabel)
    if any(label for label, _ in named):
        ax.legend()
    return ax, lines


def steer_angle_curves(systems, speed, radius, ax=None):
    """Steer angle for a steady turn (eq. 14.52) against speed, one curve per system.

    Parameters
    ----------
    systems : Tractor, BicycleModel, or dict label -> either (1 to 20)
    speed : array_like, m/s -- 1-D, 0 <= u <= 1000
    radius : float, m -- the CG's circle, 0 < R <= 1e6 (a single number)
    ax : Axes, optional

    Returns
    -------
    list of Line2D

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from tractorlib import load_tractor
    >>> lines = steer_angle_curves({"homework": load_tractor()}, [0.0, 5.0, 10.0], 20.0)
    >>> lines[0].axes.get_ylabel()
    'steer angle delta_f (deg)'
    >>> plt.close("all")
    """
    radius = v.in_range("radius", radius, 0.0, 1e6, "m", lo_open=True, scalar=True)

    def steer_deg(system, u):
        return np.degrees(steady_state_steer(system, u, radius))

    ax, lines = _speed_curves(systems, speed, ax, steer_deg, "steer angle delta_f (deg)")
    ax.set_title(f"holding a {radius:g} m circle (eq. 14.52)")
    return lines


def stability_curves(systems, speed, ax=None, yaw_inertia=None):
    """Largest real part of the bicycle model's eigenvalues (eqs 14.48--14.49) against speed;
    above zero the vehicle is directionally unstable.

    Parameters
    ----------
    systems : Tractor, BicycleModel, or dict label -> either (1 to 20)
    speed : array_like, m/s -- 1-D, 1e-3 <= u <= 1000
    ax : Axes, optional
    yaw_inertia : float, None or "pitch" -- see :mod:`tractorlib.handling`

    Returns
    -------
    list of Line2D

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from tractorlib import load_tractor
    >>> lines = stability_curves(load_tractor(), [2.0, 10.0], yaw_inertia="pitch")
    >>> lines[0].axes.get_ylabel()
    'largest real part of the eigenvalues (1/s)'
    >>> plt.close("all")
    """

    def largest_real_part(system, u):
        return eigenvalues(system, u, yaw_inertia=yaw_inertia).real.max(axis=-1)

    ylabel = "largest real part of the eigenvalues (1/s)"
    ax, lines = _speed_curves(systems, speed, ax, largest_real_part, ylabel)
    lines.append(ax.axhline(0.0, color="k", lw=0.8))
    return lines


# ------------------------------------------------------------ lateral overturn (14.9)
def overturn_speed_curves(tractor, radius, loaders=None, ax=None):
    """Overturn speed (eq. 14.53) against the turn radius, one curve per loader.

    Parameters
    ----------
    tractor : Tractor
    radius : array_like, m -- 1-D, rear_tread/2 < R <= 1e6
    loaders : dict label -> FrontLoader or None, optional -- default ``{"no loader": None}``
        (1 to 20 entries)
    ax : Axes, optional

    Returns
    -------
    list of Line2D

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from tractorlib import load_tractor
    >>> lines = overturn_speed_curves(load_tractor(), [5.0, 10.0])
    >>> lines[0].axes.get_xlabel()
    'turn radius R (m)'
    >>> plt.close("all")
    """
    _tractor(tractor)
    r = _sweep("radius", radius, "m")
    loaders = {"no loader": None} if loaders is None else loaders
    if not isinstance(loaders, dict) or not 1 <= len(loaders) <= 20:
        raise InputError("loaders", v._describe(loaders), "None or a dict label -> FrontLoader")
    for label, loader in loaders.items():
        if not isinstance(label, str):
            raise InputError("loaders", v._describe(loaders), "labels that are strings")
        if loader is not None:
            _instance("loaders", loader, ("lateral:FrontLoader",), "FrontLoader or None values")
    overturn_speed(tractor, r)  # checks the radii
    ax = _axes(ax)
    lines = []
    for label, loader in loaders.items():
        lines += ax.plot(r, overturn_speed(tractor, r, loader), label=label)
    ax.set_xlabel("turn radius R (m)")
    ax.set_ylabel("overturn speed u_s (m/s)")
    ax.legend()
    return lines


# ------------------------------------------------------------ simulated runs (14.3)
#: channel -> (short label, unit shown, factor from SI) for the channels of a Simulation
#: that :data:`_QUANTITY` does not give (or gives in a unit foreign to the dynamics)
_CHANNEL_AXIS = {
    "x_w": ("x_w", "m", 1.0),
    "z_w": ("z_w, down", "mm", 1e3),
    "theta": ("pitch theta", "deg", _DEG),
    "phi_w": ("phi_w", "rad", 1.0),
    "phi_wf": ("phi_wf", "rad", 1.0),
    "travel_speed": ("speed", "m/s", 1.0),
    "pitch_rate": ("pitch rate", "rad/s", 1.0),
    "axle_torque": ("T_r", "kN m", 1e-3),
    "engine_torque": ("T_e", "N m", 1.0),
    "clutch": ("clutch", "1 = in", 1.0),
}


def plot_simulation(sim, channels=("travel_speed", "theta", "R_f", "R_r"), ax=None):
    """Channels of a simulated run (section 14.3) against time, one Axes each, with units.

    Forces are drawn in kN, slips in %, the pitch in deg, the engine speed in rpm (the
    units of the statics plots); the instant the clutch opens is a dotted line and the
    top Axes' title gives the status (for ``"overturn"`` and ``"deflection"`` the run ends
    there).

    Parameters
    ----------
    sim : Simulation -- from :mod:`tractorlib.dynamics` or
        :meth:`~tractorlib.planar.PlanarModel.simulate`
    channels : sequence of str -- names of :data:`tractorlib.simulation.CHANNELS`
    ax : sequence of Axes, optional -- one per channel (default: a new figure)

    Returns
    -------
    list of Line2D -- the data lines, one per channel

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from tractorlib import load_tractor, dynamics
    >>> run = dynamics.post_chained(load_tractor(), initial_pitch_rate=1.2)
    >>> lines = plot_simulation(run, ["theta", "R_f"])
    >>> [line.axes.get_ylabel() for line in lines]
    ['pitch theta (deg)', 'R_f (kN)']
    >>> plt.close("all")
    """
    _instance("sim", sim, ("simulation:Simulation",), "a Simulation")
    try:
        names = [channels] if isinstance(channels, str) else list(channels)
    except TypeError:
        names = None
    if not names or len(names) > 12:
        raise InputError("channels", v._describe(channels), "1 to 12 channel names")
    for name in names:
        if not isinstance(name, str) or name not in sim.channels:
            raise InputError("channels", v._describe(name), f"names from {sorted(sim.channels)}")
    axes = _axes_column(ax, len(names), (7, 1.2 + 1.5 * len(names)))
    t_open = sim.events.get("declutch_time")
    if t_open is not None and not t_open > sim.t[0]:
        t_open = None  # open from the start (a post-chained run started at 14.29's angle)
    lines = []
    for a, name in zip(axes, names):
        label, unit, factor = _CHANNEL_AXIS.get(name) or (name, *_quantity(name)[1:])
        lines += a.plot(sim.t, factor * np.asarray(sim.channels[name]), label=name)
        a.set_ylabel(f"{label} ({unit})")
        a.grid(True, alpha=0.3)
        if t_open is not None:
            a.axvline(t_open, color="0.4", ls=":", lw=1)
    axes[-1].set_xlabel("time t (s)")
    title = f"status {sim.status!r}"
    if sim.status == "deflection":
        title += f": {sim.events.get('deflection_axle', 'a')} tyres at their section height"
    elif sim.status == "overturn":
        title += ": the chassis CG passes over the rear axle"
    if t_open is not None:
        title += f"; clutch open at {t_open:.2f} s (dotted)"
    axes[0].set_title(title, fontsize="medium", loc="left")
    return lines
