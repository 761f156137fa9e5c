"""App of sec. 14.7: travel speed, tyre stiffness and damping -> ride response.

:func:`compute_ride` (the pure logic, a :class:`RideResult`), the painter, the app
:func:`ride_app` and its static twin :func:`static_ride`.

``"resonance"`` (within 5 % of a road-lope speed) is this app's own status word, not one of
:data:`tractorlib.results.STATUS`: it is a warning, not a limit, and its message is the
app's context alone.

Examples
--------
>>> from tractorlib.widgets.ride import compute_ride
>>> r = compute_ride(7.13)
>>> r.status, r.message.startswith("road lope: 7.13 m/s is near")
('resonance', True)
"""

from __future__ import annotations

import math

import numpy as np

from .. import _validate as v
from .. import drawing
from .. import ride as _ride
from ..errors import InputError
from ..results import result
from ._base import App, AppResult, Painter, _need_widgets, _slider, kN
from .operating_point import _checked_tractor

__all__ = ["RideResult", "compute_ride", "ride_app", "static_ride"]

_RIDE_FREQ = np.linspace(0.05, 5.0, 200)

#: Valid ranges of :func:`compute_ride`: travel speed (m/s), tyre stiffness factor and
#: axle damping (N s/m); far wider than the sliders', and each answer finite over them.
SPEED_MAX, STIFFNESS_SCALE_RANGE, DAMPING_MAX = 100.0, (1e-3, 100.0), 1e6


@result
class RideResult(AppResult):
    """Bounce--pitch ride response at a speed, from :func:`compute_ride`.

    Attributes
    ----------
    travel_speed : float, m/s -- u
    stiffness_scale : float -- factor on both axles' tyre spring rates
    damping : float, N s/m -- per axle
    frequencies : ndarray, Hz -- low and high mode
    nodes : ndarray, m -- each mode's node ahead of the CG
    excitation_front, excitation_rear : float, Hz -- wheel rotation frequencies at
        ``travel_speed``
    freq : ndarray, Hz -- the frequency grid of the gains
    lope_front, lope_rear : ndarray, m/s -- road-lope speeds of a once-per-revolution
        out-of-roundness of a front / rear tyre for each mode (problem 14.9(b))
    bounce_gain, pitch_gain : ndarray, m/m -- ``|Z|`` and ``|Theta| L`` of the response to
        a ground wave met by the front then the rear tyre at this speed
    nearest_lope : float, m/s -- the road-lope speed nearest ``travel_speed`` (relatively)
    status : str -- ``"ok"``, ``"resonance"`` (within 5 % of a road-lope speed) or
        ``"unstable"``
    context : str -- for ``message``
    message : str or None -- ``None`` when ``"ok"``
    """

    travel_speed: float
    stiffness_scale: float
    damping: float
    frequencies: np.ndarray
    nodes: np.ndarray
    excitation_front: float
    excitation_rear: float
    freq: np.ndarray
    lope_front: np.ndarray
    lope_rear: np.ndarray
    bounce_gain: np.ndarray
    pitch_gain: np.ndarray
    nearest_lope: float
    status: str
    context: str

    _summary = ("status", "travel_speed", "frequencies", "nearest_lope")
    _units = {
        "travel_speed": "m/s",
        "damping": "N s/m",
        "frequencies": "Hz",
        "nodes": "m",
        "excitation_front": "Hz",
        "excitation_rear": "Hz",
        "freq": "Hz",
        "lope_front": "m/s",
        "lope_rear": "m/s",
        "nearest_lope": "m/s",
    }


def compute_ride(travel_speed=5.0, stiffness_scale=1.0, damping=4e3, tractor=None):
    """Bounce--pitch ride response and road-lope speeds (sec. 14.7, eqs 14.36-14.45).

    Parameters
    ----------
    travel_speed : float, m/s -- u, ``0 < travel_speed <= 100``
    stiffness_scale : float -- factor on both axles' tyre spring rates (1 = the tyres'
        load--deflection law at the static loads, problem 14.9(a)),
        ``1e-3 <= stiffness_scale <= 100``
    damping : float, N s/m -- damping rate of each axle (front and rear),
        ``0 <= damping <= 1e6`` (1000 kN s/m)
    tractor : Tractor, optional

    Notes
    -----
    Each is a single real number (:mod:`tractorlib._validate`).

    Returns
    -------
    RideResult

    Raises
    ------
    InputError
        Naming the argument as spelled here (``stiffness_scale``, not the model's K_f).

    Examples
    --------
    >>> r = compute_ride(5.0)
    >>> [round(float(f), 2) for f in r.frequencies], r.status
    ([1.68, 2.45], 'ok')
    >>> compute_ride(7.13).status
    'resonance'
    >>> compute_ride(stiffness_scale=0)
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: stiffness_scale = 0.0 is invalid: must be 0.001 <= stiffness_scale <= 100
    """
    t = _checked_tractor(tractor)
    u = v.in_range("travel_speed", travel_speed, 0.0, SPEED_MAX, "m/s", lo_open=True, scalar=True)
    stiffness_scale = v.in_range(
        "stiffness_scale", stiffness_scale, *STIFFNESS_SCALE_RANGE, scalar=True
    )
    damping = v.in_range("damping", damping, 0.0, DAMPING_MAX, "N s/m", scalar=True)
    k0 = _ride.tire_spring_rates(t)
    mdl = _ride.ride_model(
        t, K_f=stiffness_scale * k0.K_f, K_r=stiffness_scale * k0.K_r, C_f=damping, C_r=damping
    )
    modes = _ride.natural_frequencies(mdl)
    freqs = np.asarray(modes.frequency, float)
    common = dict(
        travel_speed=u,
        stiffness_scale=float(stiffness_scale),
        damping=float(damping),
        frequencies=freqs,
        nodes=np.asarray(modes.node, float),
        excitation_front=u / t.front.tire.rolling_circumference,
        excitation_rear=u / t.rear.tire.rolling_circumference,
        freq=_RIDE_FREQ,
    )
    if not np.all(modes.stable):
        return RideResult(
            **common,
            lope_front=np.full(2, np.nan),
            lope_rear=np.full(2, np.nan),
            bounce_gain=np.full_like(_RIDE_FREQ, np.nan),
            pitch_gain=np.full_like(_RIDE_FREQ, np.nan),
            nearest_lope=math.nan,
            status="unstable",
            context="the tyres are too soft to hold the tractor up against its CG height",
        )
    lope = _ride.road_lope_speeds(t, freqs)
    front, rear = np.asarray(lope.front), np.asarray(lope.rear)
    fr = _ride.frequency_response(mdl, _RIDE_FREQ, u)
    allv = np.concatenate([front, rear])
    k = int(np.argmin(np.abs(allv - u) / allv))  # the nearest in relative terms
    status, context = "ok", ""
    if abs(allv[k] - u) <= 0.05 * allv[k]:
        which = "front" if k < 2 else "rear"
        status = "resonance"
        context = (
            f"road lope: {u:.2f} m/s is near {allv[k]:.2f} m/s, where an out-of-round "
            f"{which} tyre excites mode {k % 2 + 1} ({freqs[k % 2]:.2f} Hz)"
        )
    return RideResult(
        **common,
        lope_front=front,
        lope_rear=rear,
        bounce_gain=np.abs(fr.bounce),
        pitch_gain=np.abs(fr.pitch) * t.wheelbase,
        nearest_lope=float(allv[k]),
        status=status,
        context=context,
    )


class _RidePainter(Painter):
    def dynamic_artists(self):
        return [self.b, self.p, *self.nat, self.exf, self.exr, *self.lopes, self.speed, self.info]

    def setup(self, fig):
        self.ax, self.ax2 = fig.subplots(1, 2, gridspec_kw=dict(width_ratios=[1.2, 1]))
        ax = self.ax
        (self.b,) = ax.plot([], [], "C0-", label="bounce |Z| per m of ground wave")
        (self.p,) = ax.plot([], [], "C1-", label="pitch |Theta| L per m")
        self.nat = [ax.axvline(0, color="0.4", ls="--", lw=1) for _ in range(2)]
        self.exf = ax.axvline(0, color="C2", lw=2, alpha=0.6, label="front wheel rotation")
        self.exr = ax.axvline(0, color="C3", lw=2, alpha=0.6, label="rear wheel rotation")
        ax.set_xlim(0, _RIDE_FREQ[-1])
        ax.set_yscale("log")
        ax.set_ylim(0.01, 30)
        ax.set_xlabel("frequency (Hz)")
        ax.set_ylabel("response amplitude")
        ax.legend(fontsize=7.5, loc="upper right")
        ax.grid(alpha=0.3)
        ax2 = self.ax2
        self.lopes = ax2.barh([0, 1, 2, 3], [0, 0, 0, 0], color=["C2", "C2", "C3", "C3"], alpha=0.7)
        self.speed = ax2.axvline(0, color="k", lw=2)
        ax2.set_yticks(
            [0, 1, 2, 3],
            ["front, mode 1", "front, mode 2", "rear, mode 1", "rear, mode 2"],
            fontsize=8,
        )
        ax2.set_xlim(0, 16)
        ax2.set_xlabel("road-lope speed (m/s); black: travel speed")

    def draw(self, r):
        self.b.set_data(r.freq, r.bounce_gain)
        self.p.set_data(r.freq, r.pitch_gain)
        for line, fn in zip(self.nat, r.frequencies):
            x = fn if math.isfinite(fn) else -1
            line.set_xdata([x, x])
        self.exf.set_xdata([r.excitation_front] * 2)
        self.exr.set_xdata([r.excitation_rear] * 2)
        vals = np.concatenate([r.lope_front, r.lope_rear])
        for bar, val in zip(self.lopes, vals):
            bar.set_width(val if math.isfinite(val) else 0.0)
        self.speed.set_xdata([r.travel_speed] * 2)
        fr = r.frequencies
        self.info.set_text(f"f1 {fr[0]:.2f} Hz  f2 {fr[1]:.2f} Hz\nspeed {r.travel_speed:.2f} m/s")


def ride_app(tractor=None):
    """App (sec. 14.7): travel speed, tyre stiffness and damping -> ride response.

    Sliders: travel speed (m/s), tyre stiffness factor, axle damping (kN s/m). Left: the
    bounce and pitch response to a ground wave against frequency, with the natural
    frequencies (dashed) and the wheel rotation frequencies at this speed. Right: the four
    road-lope speeds against the travel speed; near one of them the message warns of road
    lope.

    Parameters
    ----------
    tractor : Tractor, optional -- default the homework tractor

    Returns
    -------
    App

    Examples
    --------
    >>> ride_app().result.status
    'ok'
    """
    _need_widgets()
    _checked_tractor(tractor)
    controls = {
        "travel_speed": _slider("float", 5.0, 0.5, 15.0, 0.05, "travel speed (m/s)", "m/s", ".2f"),
        "stiffness_scale": _slider(
            "float", 1.0, 0.05, 3.0, 0.05, "tyre stiffness factor", "", ".2f"
        ),
        "damping": _slider(
            "float", 4.0, 0.0, 40.0, 0.5, "damping per axle (kN s/m)", "kN s/m", ".1f"
        ),
    }

    def to_si(r):
        return dict(
            travel_speed=r["travel_speed"],
            stiffness_scale=r["stiffness_scale"],
            damping=r["damping"] * kN,
        )

    return App(
        "ride", compute_ride, controls, to_si, _RidePainter(tractor), (10.5, 3.8), tractor, {}
    )


def static_ride(tractor=None, scales=None):
    """Static twin of :func:`ride_app`: the modes (double exposure) and the natural
    frequencies and road-lope speeds against the tyre stiffness factor.

    Parameters
    ----------
    tractor : Tractor, optional
    scales : array, optional -- 2 to 1000 tyre stiffness factors, each 1e-3 ... 100
        (default 0.4 ... 3.0)

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = static_ride()
    >>> len(fig.axes)
    3
    """
    t = _checked_tractor(tractor)
    if scales is None:
        scales = np.linspace(0.4, 3.0, 27)
    else:
        scales = v.in_range("scales", scales, *STIFFNESS_SCALE_RANGE)
        if np.ndim(scales) != 1 or not 2 <= np.size(scales) <= 1000:
            raise InputError("scales", v._describe(scales), "an array of 2 to 1000 factors")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(10, 5.6), layout="constrained")
    plt.close(fig)
    gs = fig.add_gridspec(2, 2)
    modes = _ride.natural_frequencies(t)
    for j in range(2):
        ax = fig.add_subplot(gs[j, 0])
        drawing.draw_mode_shape(
            ax,
            t,
            modes.ratio[j],
            1.0,
            amplitude=0.2,
            label=f"mode {j + 1}: {modes.frequency[j]:.2f} Hz, node {modes.node[j]:+.2f} m from CG",
        )
    ax = fig.add_subplot(gs[:, 1])
    k0 = _ride.tire_spring_rates(t)
    m = _ride.natural_frequencies(t, K_f=scales * k0.K_f, K_r=scales * k0.K_r)
    circ_f, circ_r = t.front.tire.rolling_circumference, t.rear.tire.rolling_circumference
    for j, ls in ((0, "-"), (1, "--")):
        ax.plot(scales, m.frequency[:, j] * circ_f, "C2" + ls, label=f"front tyre, mode {j + 1}")
        ax.plot(scales, m.frequency[:, j] * circ_r, "C3" + ls, label=f"rear tyre, mode {j + 1}")
    ax.axvline(1.0, color="0.5", lw=1)
    ax.set_xlabel("tyre stiffness factor")
    ax.set_ylabel("road-lope speed (m/s)")
    ax.set_title("speeds to avoid (once-per-revolution excitation)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig
