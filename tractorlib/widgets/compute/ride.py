"""App of sec. 14.7: travel speed, tyre stiffness and damping -> ride response.

The pure logic of the app: :func:`compute_ride` and its :class:`RideResult`. No matplotlib,
no ipywidgets: the view (painter, :func:`~tractorlib.widgets.ride.ride_app`, its static twin
:func:`~tractorlib.widgets.ride.static_ride`) is :mod:`tractorlib.widgets.ride`.

``"resonance"`` (within 5 % of a road-lope speed) is this app's own status word, not one of
:data:`tractorlib.results.STATUS`: it is a warning, not a limit, and its message is the
app's context alone.

Examples
--------
>>> from tractorlib.widgets.compute.ride import compute_ride
>>> r = compute_ride(7.13)
>>> r.status, r.message.startswith("road lope: 7.13 m/s is near")
('resonance', True)
"""

from __future__ import annotations

import math

import numpy as np

from ... import _validate as v
from ... import ride as _ride
from ...results import result
from ._common import AppResult, _tractor

__all__ = ["RideResult", "compute_ride"]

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
    t = _tractor(tractor)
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
