"""The external inputs of the simulated runs of section 14.3: ground profiles and implement draft.

:class:`~tractorlib.planar.PlanarModel` takes the ground as a function ``ground(x) ->
(z_g, dz_g/dx)`` of the position along the ground (m; the book's convention, downward
positive, so a bump is negative) and the drawbar pull ``P cos(alpha)`` as a number or a
function ``pull(t, speed)`` (N, of time in s and travel speed in m/s). This module holds the
ready-made ones:

* :class:`Bump` -- a single (1 - cos) bump, the ride input of section 14.7;
* :class:`RoughProfile` -- a rough field, a seeded sum of sinusoids scaled to an rms height;
* :class:`Implement` -- a towed implement whose draft grows with the square of the speed.

Each is a frozen dataclass that checks its parameters and is called with plain floats inside
the integrator (a scalar fast path) or with arrays for plotting.

Examples
--------
>>> import numpy as np
>>> z, slope = Bump(start=1.0, length=0.5, height=0.05)(np.array([1.25]))
>>> round(float(z[0]), 3)                    # 50 mm up, so z_g = -0.05 m (downward positive)
-0.05
>>> Implement(draft=20e3, speed_coefficient=1e3)(0.0, 2.0)    # N at 2 m/s
24000.0
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import _validate as v

__all__ = ["Bump", "RoughProfile", "Implement"]


def _keep(obj, name, value):
    """Store a checked value (as a plain float or int) in a frozen dataclass."""
    object.__setattr__(obj, name, value)


@dataclass(frozen=True)
class Bump:
    """A single (1 - cos) bump on flat ground, the ride input of section 14.7.

    Called with positions ``x`` (m; a float or an array) it returns ``(z_g, dz_g/dx)``, the
    book's ground input, **downward** positive (so a bump is negative, m), and its slope.

    Parameters
    ----------
    start : float, m -- where the bump begins, along the ground
    length : float, m -- its length along the ground (> 0)
    height : float, m -- its height, upward positive (negative for a dip)

    Examples
    --------
    >>> b = Bump(start=1.0, length=0.5, height=0.05)
    >>> [round(float(z), 3) for z in b(np.array([0.0, 1.25, 2.0]))[0]]
    [0.0, -0.05, 0.0]
    """

    start: float
    length: float
    height: float

    def __post_init__(self):
        _keep(self, "start", v.in_range("start", self.start, -1e4, 1e4, "m", scalar=True))
        _keep(self, "length", v.in_range("length", self.length, 0.01, 1e3, "m", scalar=True))
        _keep(self, "height", v.in_range("height", self.height, -1.0, 1.0, "m", scalar=True))

    def __call__(self, x):
        if isinstance(x, float):  # scalar fast path (inside the ODE)
            u = (x - self.start) / self.length
            if u <= 0.0 or u >= 1.0:
                return 0.0, 0.0
            a = 2 * math.pi * u
            return (
                -0.5 * self.height * (1 - math.cos(a)),
                -0.5 * self.height * (2 * math.pi / self.length) * math.sin(a),
            )
        u = (np.asarray(v.finite("x", x, "m"), dtype=float) - self.start) / self.length
        inside = (u > 0) & (u < 1)
        w = 2 * math.pi / self.length
        z = np.where(inside, -0.5 * self.height * (1 - np.cos(2 * math.pi * u)), 0.0)
        dz = np.where(inside, -0.5 * self.height * w * np.sin(2 * math.pi * u), 0.0)
        return z, dz


@dataclass(frozen=True)
class RoughProfile:
    """A rough field: a sum of sinusoids with random phases, deterministic for a ``seed``.

    The wavelengths are spaced geometrically from ``shortest`` to ``longest``; the amplitudes
    grow in proportion to the wavelength (a typical field spectrum: long undulations are
    higher than short ones) and are scaled so the profile's rms height is ``rms``. Called
    with positions ``x`` (m) it returns ``(z_g, dz_g/dx)`` like :class:`Bump`.

    Parameters
    ----------
    rms : float, m -- rms height of the profile (default 0.02)
    shortest, longest : float, m -- the wavelength range (default 0.5 to 20)
    components : int -- number of sinusoids (default 40)
    seed : int -- seed of the random phases (default 0)

    Examples
    --------
    >>> p = RoughProfile(rms=0.02, seed=1)
    >>> z = p(np.linspace(0, 200, 20001))[0]
    >>> round(float(np.sqrt(np.mean(z ** 2))), 3)
    0.02
    """

    rms: float = 0.02
    shortest: float = 0.5
    longest: float = 20.0
    components: int = 40
    seed: int = 0
    _table: tuple = field(default=(), init=False, repr=False, compare=False)

    def __post_init__(self):
        _keep(self, "rms", v.in_range("rms", self.rms, 0.0, 1.0, "m", scalar=True))
        shortest = v.in_range("shortest", self.shortest, 0.01, 1e3, "m", scalar=True)
        _keep(self, "shortest", shortest)
        longest = v.in_range("longest", self.longest, shortest, 1e4, "m", lo_open=True, scalar=True)
        _keep(self, "longest", longest)
        _keep(self, "components", v.integer("components", self.components, 1, 200))
        _keep(self, "seed", v.integer("seed", self.seed, 0))
        rng = np.random.default_rng(self.seed)
        lam = np.geomspace(self.shortest, self.longest, self.components)
        amp = lam / np.sqrt(np.sum(lam**2) / 2) * self.rms
        k = 2 * math.pi / lam
        ph = rng.uniform(0, 2 * math.pi, self.components)
        object.__setattr__(self, "_table", (amp, k, ph))

    def __call__(self, x):
        amp, k, ph = self._table
        if isinstance(x, float):  # scalar fast path (inside the ODE)
            arg = k * x + ph
            return float(amp @ np.sin(arg)), float((amp * k) @ np.cos(arg))
        xx = np.asarray(v.finite("x", x, "m"), dtype=float)[..., None]
        arg = k * xx + ph
        return np.sum(amp * np.sin(arg), axis=-1), np.sum(amp * k * np.cos(arg), axis=-1)


@dataclass(frozen=True)
class Implement:
    """A towed implement whose draft grows with speed: ``P cos(alpha) = draft + c v^2``.

    Usable as the ``drawbar_pull`` of :class:`~tractorlib.planar.PlanarModel`. Like every
    pull of the planar model it acts only while the tractor moves forward. Called as
    ``implement(t, speed)`` (s, m/s) it returns the pull ``P cos(alpha)`` (N).

    Parameters
    ----------
    draft : float, N -- the draft at zero speed
    speed_coefficient : float, N s^2/m^2 -- ``c``, the growth with the square of the speed

    Examples
    --------
    >>> Implement(20e3, 1e3)(0.0, 2.0)
    24000.0
    """

    draft: float
    speed_coefficient: float = 0.0

    def __post_init__(self):
        _keep(self, "draft", v.in_range("draft", self.draft, 0.0, 1e7, "N", scalar=True))
        c = v.in_range(
            "speed_coefficient", self.speed_coefficient, 0.0, 1e6, "N s^2/m^2", scalar=True
        )
        _keep(self, "speed_coefficient", c)

    def __call__(self, t, speed):
        if not (isinstance(t, float) and isinstance(speed, float)):  # the ODE passes floats
            v.finite("t", t, "s")
            speed = v.finite("speed", speed, "m/s")
        return self.draft + self.speed_coefficient * speed * speed
