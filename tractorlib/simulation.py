"""The result of a simulated run of section 14.3: time histories, channels, frames, plot.

:meth:`tractorlib.planar.PlanarModel.simulate` and every scenario of
:mod:`tractorlib.dynamics` return a :class:`Simulation`: the sampled states, every named
channel of :data:`CHANNELS` (SI units, listed in :data:`CHANNEL_UNITS`), the events of the
run and its ``status``, a word of :data:`tractorlib.results.STATUS`:

* ``"ok"`` -- the run reached its duration;
* ``"overturn"`` -- the chassis CG passed over the rear axle (the static-instability point
  of eq. 14.29); ``overturned`` is True;
* ``"deflection"`` -- a tyre reached its section height (the rim would touch the ground,
  beyond the tyre model); ``events["deflection_axle"]`` says which axle;
* ``"undetermined"`` -- the run stopped before its end without either outcome: its work
  budget was spent, the solver failed, or a value stopped being finite
  (``events["undetermined_reason"]`` says which, ``events["undetermined_time"]`` when; see
  :mod:`tractorlib.integration`). The samples up to there are kept, all finite.

It is a :class:`~tractorlib.results.Result`: ``.ok``, ``.message``, ``raise_for_status()``,
a one-line ``repr`` and an HTML table in notebooks. ``.plot()`` draws channels against time
with :func:`tractorlib.plotting.plot_simulation` (every axis labelled with its unit) and
``.frames()`` gives the positions that :mod:`tractorlib.drawing` animates.

Examples
--------
>>> from tractorlib import load_tractor, dynamics
>>> run = dynamics.post_chained(load_tractor(), initial_pitch_rate=1.6)
>>> run
Simulation(status='overturn', mode='post', t_end=0.7043 s, theta_max=1.15 rad)
>>> run.ok, run.overturned, round(run.events["overturn_time"], 3)
(False, True, 0.704)
"""

from __future__ import annotations

import html
import math

import numpy as np

from . import _validate as v
from ._planar_system import PlanarSystem
from .errors import InputError
from .results import STATUS, Result, message, result

__all__ = ["Simulation", "CHANNELS", "CHANNEL_UNITS"]

#: Named channels of a :class:`Simulation`: name -> description and SI unit.
CHANNELS = {
    "x_w": "rear-axle position along the ground, m",
    "z_w": "rear-axle position, downward, m",
    "theta": "pitch, nose-up, rad",
    "phi_w": "rear-wheel angle relative to the chassis, rad",
    "phi_wf": "front-wheel angle relative to the chassis (4WD), rad",
    "travel_speed": "rear-axle forward speed, m/s",
    "pitch_rate": "pitch rate, nose-up, rad/s",
    "R_f": "front normal reaction (axle), N",
    "R_r": "rear normal reaction (axle), N",
    "F_f": "front gross traction, N",
    "F_r": "rear gross traction, N",
    "TF_f": "front motion resistance, N",
    "TF_r": "rear motion resistance, N",
    "s_f": "front slip, -",
    "s_r": "rear slip, -",
    "P": "drawbar force, N",
    "engine_speed": "engine speed, rad/s",
    "engine_torque": "engine torque T_e, N m",
    "axle_torque": "rear-axle drive torque T_r, N m",
    "clutch": "clutch, 1 engaged, 0 open",
}

#: Channel name -> its SI unit ("-" for slip, "" for the clutch flag).
CHANNEL_UNITS = {
    name: ("" if name == "clutch" else text.rsplit(", ", 1)[1]) for name, text in CHANNELS.items()
}

_EVENT_UNITS = {"declutch_pitch_rate": "rad/s"}  # every other event with a number is a time


@result(eq=False)
class Simulation(Result):
    """Time histories of one simulated run of the planar model (section 14.3).

    Attributes
    ----------
    t : ndarray, s -- sample times, uniform within each phase of the run
    states : ndarray, shape (n_state, n_t) -- ``[q, u]`` of
        :class:`~tractorlib.planar.PlanarModel`
    channels : dict of ndarray -- every entry of :data:`CHANNELS`, SI units
    status : str -- ``"ok"``, ``"overturn"`` (the chassis CG passed over the rear axle),
        ``"deflection"`` (a tyre reached its section height: the run stops there, see
        :meth:`~tractorlib.planar.PlanarModel.simulate`) or ``"undetermined"`` (stopped
        early, ``events["undetermined_reason"]`` says why)
    events : dict -- e.g. ``declutch_time`` (s), ``declutch_pitch_rate`` (rad/s),
        ``overturn_time`` (s), ``deflection_time`` (s) and ``deflection_axle``
        (``"front"`` or ``"rear"``)
    model : PlanarModel -- the model that was integrated
    ok : bool -- ``status == "ok"`` (from :class:`~tractorlib.results.Result`)
    overturned : bool -- ``status == "overturn"``
    mode : str -- the model's constraint mode (``"free"``, ``"ride"`` or ``"post"``)
    t_end : float, s -- the last sample time (where the run stopped)
    theta_max : float, rad -- the largest pitch reached

    Examples
    --------
    >>> from tractorlib import load_tractor, dynamics
    >>> run = dynamics.post_chained(load_tractor(), initial_pitch_rate=1.2)
    >>> run.status, run.events["deflection_axle"], round(run.t_end, 2)
    ('deflection', 'front', 2.2)
    >>> round(run.final("theta"), 3)          # rad: fallen back, nose down onto the front tyres
    -0.091
    """

    t: np.ndarray
    states: np.ndarray
    channels: dict
    status: str
    events: dict
    model: object

    _summary = ("status", "mode", "t_end", "theta_max")
    _units = {"t": "s", "t_end": "s", "theta_max": "rad"}

    @classmethod
    def from_states(cls, model, t, y, status, events):
        """Evaluate every channel of ``model`` at the sampled states ``y`` (shape
        (n_state, n_t)) at times ``t`` (s); the clutch opens at ``events["declutch_time"]``.

        Samples from the first non-finite one on are dropped and the status becomes
        ``"undetermined"`` (``events["undetermined_reason"]`` says so): a run never returns
        NaN or inf as a valid result."""
        v.instance("model", model, PlanarSystem, "a PlanarModel")
        t = np.array(v.real("t", t, "s"), dtype=float, ndmin=1)
        y = np.array(v.real("y", y), dtype=float, ndmin=2)
        if t.ndim != 1 or t.size == 0 or y.shape != (4 + model.nu, t.size):
            shown = v._Shown(f"arrays of shapes {t.shape} and {y.shape}")
            raise InputError("t, y", shown, f"t of shape (n,) and y of shape ({4 + model.nu}, n)")
        status = v.choice("status", status, tuple(STATUS))
        events = dict(v.instance("events", events, dict, "a dict"))
        clutch_open_at = events.get("declutch_time")
        keep_clutch = model.clutch
        rows = []
        evaluate = model._eval
        for ti, yi in zip(t.tolist(), y.T.tolist()):
            model.clutch = keep_clutch if clutch_open_at is None else ti < clutch_open_at
            try:
                rows.append(evaluate(ti, yi, True)[1])
            except ArithmeticError:  # a non-finite input: dropped below
                rows.append(dict.fromkeys(CHANNELS, math.nan))
        model.clutch = keep_clutch
        ch = {k: np.array([r[k] for r in rows], dtype=float) for k in CHANNELS}
        good = np.isfinite(t) & np.all(np.isfinite(y), axis=0)
        for x in ch.values():
            good &= np.isfinite(x)
        if not good.all():
            n = max(1, int(np.argmin(good)))  # keep the finite start (at least the first)
            status = "undetermined"
            events["undetermined_time"] = float(t[n - 1])
            events["undetermined_reason"] = "the state or a force stopped being finite"
            t, y = t[:n], y[:, :n]
            ch = {k: x[:n] for k, x in ch.items()}
        return cls(t, y, ch, status, events, model)

    def _channel(self, name):
        if isinstance(name, str) and name in self.channels:
            return self.channels[name]
        raise InputError("name", name, "one of the channels " + ", ".join(CHANNELS))

    def __getitem__(self, name):
        return self._channel(name)

    def final(self, name):
        """Last value of a channel (float, SI unit of :data:`CHANNEL_UNITS`)."""
        return float(self._channel(name)[-1])

    @property
    def overturned(self):
        """True if the run ended with the chassis CG past the rear axle (``"overturn"``)."""
        return self.status == "overturn"

    @property
    def mode(self):
        """The model's constraint mode: ``"free"``, ``"ride"`` or ``"post"``."""
        return self.model.mode

    @property
    def t_end(self):
        """The last sample time (s): the duration, or the instant the run stopped."""
        return float(self.t[-1])

    @property
    def theta_max(self):
        """The largest pitch reached (rad, nose-up)."""
        return float(np.max(self.channels["theta"]))

    @property
    def message(self):
        """What the status means, in words (for ``"deflection"``: which tyres, and when)."""
        return self._explain(self.status)

    def _explain(self, word):
        text = message(word)
        if word == "undetermined" and "undetermined_reason" in self.events:
            at = self.events.get("undetermined_time", self.t_end)
            text += f" (stopped at t = {at:.4g} s: {self.events['undetermined_reason']})"
        if word == "deflection" and "deflection_time" in self.events:
            axle = self.events.get("deflection_axle", "a")
            text += f" ({axle} tyres, at t = {self.events['deflection_time']:.3f} s)"
        return text

    def _repr_html_(self):
        def row(name, text):
            return f"<tr><td><code>{html.escape(name)}</code></td><td>{html.escape(text)}</td></tr>"

        rows = [
            row("status", f"{self.status!r}: {self._explain(self.status)}"),
            row("mode", self.mode),
            row("t_end", f"{self.t_end:.4g} s ({self.t.size} samples)"),
        ]
        for name, value in self.events.items():
            if isinstance(value, float):
                value = f"{value:.4g} {_EVENT_UNITS.get(name, 's')}"
            rows.append(row(f"events[{name!r}]", str(value)))
        rows.append("<tr><th>channel</th><th>final (min..max)</th></tr>")
        for name, x in self.channels.items():
            unit = CHANNEL_UNITS[name]
            text = f"{x[-1]:.4g} ({x.min():.4g}..{x.max():.4g}) {unit}".rstrip()
            rows.append(row(name, text))
        return (
            "<table><caption style='text-align:left'><b>Simulation</b></caption>"
            + "".join(rows)
            + "</table>"
        )

    def frames(self, step=1):
        """Positions for drawing and animating, in a side view with x forward and y **up**.

        Parameters
        ----------
        step : int -- keep every ``step``-th sample

        Returns
        -------
        dict -- arrays of shape (n, 2) (m) for ``rear_axle``, ``front_axle``,
        ``chassis_cg``, ``hitch``, and ``ground_rear``/``ground_front`` (the ground points
        below the axles), plus ``t`` (s) and ``theta`` (rad), shape (n,)
        """
        step = v.integer("step", step, 1)
        m = self.model
        x, z, th = self.states[0, ::step], self.states[1, ::step], self.states[2, ::step]
        c, s = np.cos(th), np.sin(th)

        def at(pt):
            a, b = pt
            return np.column_stack([x + a * c - b * s, -z + a * s + b * c])

        fa = at(m.front_pt)
        zr = np.asarray(m.ground(x)[0]) * np.ones_like(x)
        zf = np.asarray(m.ground(fa[:, 0])[0]) * np.ones_like(x)
        return dict(
            t=self.t[::step],
            theta=th,
            rear_axle=np.column_stack([x, -z]),
            front_axle=fa,
            chassis_cg=at((m.a_c, m.b_c)),
            hitch=at(m.hitch_pt),
            ground_rear=np.column_stack([x, -zr]),
            ground_front=np.column_stack([fa[:, 0], -zf]),
        )

    def plot(self, channels=("travel_speed", "theta", "R_f", "R_r"), axes=None):
        """Plot channels against time, one axis each, every axis labelled with its unit.

        Delegates to :func:`tractorlib.plotting.plot_simulation`.

        Parameters
        ----------
        channels : str or sequence of str -- 1 to 12 names of :data:`CHANNELS`
        axes : Axes or sequence of Axes, optional -- one per channel (default: a new figure)

        Returns
        -------
        list of Line2D -- one per channel
        """
        from .plotting import plot_simulation

        if axes is not None:  # named as this method spells it (the channels are checked there)
            n = (
                1
                if isinstance(channels, str)
                else len(channels)
                if hasattr(channels, "__len__")
                else 0
            )
            one = n == 1 and hasattr(axes, "plot")
            many = isinstance(axes, (list, tuple, np.ndarray)) and np.size(axes) == n
            if not (one or many) or not all(hasattr(a, "plot") for a in np.ravel(axes)):
                raise InputError(
                    "axes", v._describe(axes), "None or one matplotlib Axes per channel"
                )
        return plot_simulation(self, channels, ax=axes)
