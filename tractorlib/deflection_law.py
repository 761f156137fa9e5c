"""Tyre load--deflection laws: the :class:`DeflectionLaw` protocol and the library's
:class:`PowerLawDeflection` (per tyre; the module notes of :mod:`tractorlib.traction`, "The
load--deflection law", say how the tyre model uses them).

A leaf below both the tyre model (:mod:`tractorlib.traction`) and the components
(:mod:`tractorlib.components`, a :class:`~tractorlib.components.Tire` carries its law): both
import from here, and :mod:`tractorlib.traction` re-exports the two names.

Examples
--------
>>> law = PowerLawDeflection(6.7947e-3, 1e3, 0.74966)
>>> isinstance(law, DeflectionLaw), round(law.deflection(18.44e3) * 1e3, 2)   # mm
(True, 60.4)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from . import _validate as v
from .errors import InputError
from .results import scalar_or_array

__all__ = ["DeflectionLaw", "PowerLawDeflection"]


@runtime_checkable
class DeflectionLaw(Protocol):
    """What a tyre load--deflection law must provide (per tyre; see the module notes).

    ``deflection(load)`` (N -> m) and ``spring_rate(load)`` (N -> N/m, ``dW/d(delta)``),
    both for loads > 0 and vectorised over arrays. Optional, used when present:
    ``load_at(deflection)`` (m -> N, the inverse, 0 at zero deflection) and
    ``energy(deflection)`` (m -> J, ``integral of W d(delta)`` from 0).

    Examples
    --------
    >>> class Linear:          # a user's own law, 400 kN/m
    ...     def deflection(self, load): return np.asarray(load) / 400e3
    ...     def spring_rate(self, load): return np.full(np.shape(load), 400e3)
    >>> isinstance(Linear(), DeflectionLaw)
    True
    """

    def deflection(self, load): ...

    def spring_rate(self, load): ...


@dataclass(frozen=True)
class PowerLawDeflection:
    """Tyre load--deflection law :math:`\\delta = \\delta_{ref}\\,(W/W_{ref})^k`.

    Stands in for the Chapter 13 (Problem 13.3) relation, which is not in our source.
    It implements the whole :class:`DeflectionLaw` protocol in closed form.

    Parameters
    ----------
    reference_deflection : float, m -- deflection at the reference load
    reference_load : float, N
    exponent : float -- k, 0 < k <= 2
    provenance : str -- where the constants come from (shown in notebooks)

    Examples
    --------
    Rear 18.4R42 tyre of the homework tractor, constants fitted to the printed answers
    (c = 6.7947e-3 m at 1 kN, k = 0.74966):

    >>> law = PowerLawDeflection(6.7947e-3, 1e3, 0.74966)
    >>> round(law.deflection(18.44e3) * 1e3, 2)       # mm
    60.4
    >>> round(law.spring_rate(13.804e3) / 1e3, 1)      # kN/m per tyre
    378.8
    """

    reference_deflection: float
    reference_load: float
    exponent: float
    provenance: str = ""

    def __post_init__(self):
        for name, check, unit in (
            ("reference_deflection", v.positive, "m"),
            ("reference_load", v.positive, "N"),
        ):
            object.__setattr__(self, name, check(name, getattr(self, name), unit, scalar=True))
        k = v.in_range("exponent", self.exponent, 0.0, 2.0, lo_open=True, scalar=True)
        object.__setattr__(self, "exponent", k)
        v.instance("provenance", self.provenance, str, "a string (where the constants come from)")

    @classmethod
    def from_handbook(
        cls, overall_diameter, static_loaded_radius, rated_load, exponent=0.75, provenance=None
    ):
        """Build the law from handbook data alone: deflection at rated load is
        ``d/2 - static_loaded_radius``.

        >>> law = PowerLawDeflection.from_handbook(1.862, 0.846, 30.889e3)
        >>> round(law.reference_deflection * 1e3, 1)
        85.0
        """
        d = v.positive("overall_diameter", overall_diameter, "m", scalar=True)
        r = v.positive("static_loaded_radius", static_loaded_radius, "m", scalar=True)
        if r >= d / 2:
            raise InputError("static_loaded_radius", r, f"< overall_diameter/2 = {d / 2:g} m", "m")
        if provenance is not None:
            v.instance("provenance", provenance, str, "None or a string")
        return cls(
            d / 2 - r,
            v.positive("rated_load", rated_load, "N", scalar=True),
            v.in_range("exponent", exponent, 0.0, 2.0, lo_open=True, scalar=True),
            provenance
            or "handbook rated-point law: deflection at rated load = "
            "d/2 - static loaded radius, exponent 3/4",
        )

    def deflection(self, load):
        """Deflection (m) under a vertical load (N) on one tyre."""
        w = np.asarray(v.positive("load", load, "N"))
        return scalar_or_array(
            self.reference_deflection * (w / self.reference_load) ** self.exponent
        )

    def spring_rate(self, load):
        """Vertical spring rate dW/d(delta) (N/m) of one tyre at a load (N)."""
        w = np.asarray(v.positive("load", load, "N"))
        return scalar_or_array(w / (self.exponent * np.asarray(self.deflection(w))))

    def load_at(self, deflection):
        """Inverse: load (N) that gives a deflection (m); zero for zero deflection."""
        dl = np.asarray(v.nonnegative("deflection", deflection, "m"))
        with np.errstate(over="ignore"):
            w = self.reference_load * (dl / self.reference_deflection) ** (1 / self.exponent)
        return scalar_or_array(_finite_result("deflection", dl, w, "m"))

    def energy(self, deflection):
        """Spring energy (J) of one tyre deflected by ``deflection`` (m) from unloaded:
        ``W_ref delta_ref (delta/delta_ref)^(1+1/k) / (1+1/k)``."""
        dl = np.asarray(v.nonnegative("deflection", deflection, "m"))
        with np.errstate(over="ignore"):
            e = dl * np.asarray(self.load_at(dl)) / (1.0 + 1.0 / self.exponent)
        return scalar_or_array(_finite_result("deflection", dl, e, "m"))


def _finite_result(name, value, out, unit=""):
    """``out``, or an InputError naming the input where it overflowed (absurd input such
    as a deflection of 1e300 m)."""
    bad = ~np.isfinite(out)
    if np.any(bad):
        first = v.first_where(value, bad)
        raise InputError(name, first, "small enough for a finite result", unit)
    return out
