"""Tyre traction relations that Chapter 14 borrows from Chapter 13 (Brixius, 1987).

All relations are for a **single** tyre; axle forces are the per-tyre force times the
number of tyres on the axle (homework rule, ch. 14).

* mobility number :math:`B_n = \\frac{CI\\,b\\,d}{W}\\frac{1+5\\delta/h}{1+3b/d}`
  (used in eq. 14.20);
* gross traction ratio :math:`\\mu_g = F/R = a(1-e^{-kB_n})(1-e^{-c s}) + \\mu_0` (eq. 14.22);
* motion-resistance ratio :math:`\\rho = TF/R = \\rho_1/B_n + \\rho_0 + \\rho_2 s/\\sqrt{B_n}`
  (eq. 14.20, problem 14.6);
* maximum gross traction ratio :math:`\\mu_{max} = a(1-e^{-kB_n}) + \\mu_0` (s -> infinity, 14.5).

Two coefficient sets from Brixius (1987) are provided: :data:`RADIAL` (the one the
chapter prints: 0.88, 0.1, 9.5, 0.0325; 0.9, 0.0325, 0.5) and :data:`BIAS`
(0.88, 0.1, 7.5, 0.04; 1.0, 0.04, 0.5).

The tyre load--deflection relation (Problem 13.3 of Chapter 13, not in our source) is a
replaceable object, :class:`PowerLawDeflection`: :math:`\\delta = \\delta_{ref}(W/W_{ref})^k`.
See ``data/README.md`` and ``data/TIRE_DEFLECTION.md`` for its provenance.

Examples
--------
>>> from tractorlib import traction
>>> bn = traction.mobility_number(1750e3, 0.475, 1.862, 18.44e3, 0.06041, 0.3976)
>>> round(float(bn), 2)
83.67
>>> round(float(traction.gross_traction_ratio(bn, 0.074)), 4)
0.4767
"""

from dataclasses import dataclass

import numpy as np

from . import _validate as v
from .errors import InputError

__all__ = [
    "TractionCoefficients",
    "RADIAL",
    "BIAS",
    "coefficients_for",
    "mobility_number",
    "gross_traction_ratio",
    "motion_resistance_ratio",
    "net_traction_ratio",
    "max_traction_ratio",
    "slip_for_gross_traction",
    "tractive_efficiency",
    "PowerLawDeflection",
]


@dataclass(frozen=True)
class TractionCoefficients:
    """Coefficients of the Brixius gross-traction and motion-resistance relations.

    ``mu_g = a (1 - exp(-k Bn)) (1 - exp(-c s)) + mu0`` and
    ``rho = rho1 / Bn + rho0 + rho2 s / sqrt(Bn)`` (dimensionless).
    """

    name: str
    a: float
    k: float
    c: float
    mu0: float
    rho1: float
    rho0: float
    rho2: float


#: Radial-ply tyres, Brixius (1987); the form printed in eqs 14.20 and 14.22.
RADIAL = TractionCoefficients("radial", 0.88, 0.1, 9.5, 0.0325, 0.9, 0.0325, 0.5)
#: Bias-ply tyres, Brixius (1987).
BIAS = TractionCoefficients("bias", 0.88, 0.1, 7.5, 0.04, 1.0, 0.04, 0.5)


def coefficients_for(construction):
    """Return the coefficient set for ``"radial"`` or ``"bias"`` construction.

    >>> coefficients_for("radial").c
    9.5
    """
    table = {"radial": RADIAL, "bias": BIAS}
    try:
        return table[construction]
    except KeyError:
        raise InputError("construction", repr(construction), "'radial' or 'bias'") from None


def _ret(x):
    x = np.asarray(x, dtype=float)
    return float(x) if x.ndim == 0 else x


def mobility_number(cone_index, width, diameter, load, deflection, section_height):
    """Brixius mobility number :math:`B_n` of one tyre (used in eq. 14.20).

    Parameters
    ----------
    cone_index : float or array, Pa
    width : float, m -- tyre section width b
    diameter : float, m -- overall unloaded diameter d
    load : float or array, N -- vertical load on this tyre W
    deflection : float or array, m -- tyre deflection delta under that load
    section_height : float, m -- h = (d - rim diameter)/2

    Returns
    -------
    float or ndarray, dimensionless

    Examples
    --------
    >>> round(mobility_number(1750e3, 0.386, 1.417, 17.089e3, 0.0709, 0.3275), 2)
    64.19
    """
    ci = v.positive("cone_index", cone_index, "Pa")
    b = v.positive("width", width, "m")
    d = v.positive("diameter", diameter, "m")
    w = v.positive("load", load, "N")
    dl = v.nonnegative("deflection", deflection, "m")
    h = v.positive("section_height", section_height, "m")
    if np.any(np.asarray(dl) >= h):
        raise InputError("deflection", np.max(dl), f"< section_height = {h:g} m", "m")
    return _ret(ci * b * d / w * (1.0 + 5.0 * np.asarray(dl) / h) / (1.0 + 3.0 * b / d))


def _bn(bn):
    return np.asarray(v.positive("mobility_number", bn), dtype=float)


def gross_traction_ratio(mobility, slip, coeffs=RADIAL):
    """Gross traction ratio :math:`\\mu_g = F/R` (eq. 14.22).

    Parameters
    ----------
    mobility : float or array -- B_n
    slip : float or array -- 0 <= s < 1
    coeffs : TractionCoefficients, default RADIAL

    Examples
    --------
    >>> round(gross_traction_ratio(40.0, 0.2), 4)
    0.7672
    """
    bn = _bn(mobility)
    s = np.asarray(v.fraction("slip", slip))
    return _ret(coeffs.a * (1 - np.exp(-coeffs.k * bn)) * (1 - np.exp(-coeffs.c * s)) + coeffs.mu0)


def motion_resistance_ratio(mobility, slip, coeffs=RADIAL):
    """Motion-resistance ratio :math:`\\rho = TF/R` (eq. 14.20, problem 14.6).

    Examples
    --------
    >>> round(motion_resistance_ratio(40.0, 0.0), 4)
    0.055
    """
    bn = _bn(mobility)
    s = np.asarray(v.fraction("slip", slip))
    return _ret(coeffs.rho1 / bn + coeffs.rho0 + coeffs.rho2 * s / np.sqrt(bn))


def net_traction_ratio(mobility, slip, coeffs=RADIAL):
    """Net traction ratio :math:`(F - TF)/R = \\mu_g - \\rho`.

    >>> round(net_traction_ratio(40.0, 0.2), 4)
    0.6964
    """
    return _ret(
        np.asarray(gross_traction_ratio(mobility, slip, coeffs))
        - np.asarray(motion_resistance_ratio(mobility, slip, coeffs))
    )


def max_traction_ratio(mobility, coeffs=RADIAL):
    """Largest gross traction ratio, :math:`\\mu_{max}` (eq. 14.22 with s -> infinity).

    >>> round(max_traction_ratio(40.0), 4)
    0.8964
    """
    bn = _bn(mobility)
    return _ret(coeffs.a * (1 - np.exp(-coeffs.k * bn)) + coeffs.mu0)


def slip_for_gross_traction(mobility, mu_g, coeffs=RADIAL):
    """Slip at which the gross traction ratio equals ``mu_g`` (inverse of eq. 14.22).

    Raises
    ------
    TractionLimitError
        If ``mu_g`` is at or above :math:`\\mu_{max}`: the tyre cannot develop it.

    Examples
    --------
    >>> s = slip_for_gross_traction(40.0, 0.7672)
    >>> round(s, 3)
    0.2
    """
    from .errors import TractionLimitError

    bn = _bn(mobility)
    mu = np.asarray(v.finite("mu_g", mu_g), dtype=float)
    span = coeffs.a * (1 - np.exp(-coeffs.k * bn))
    frac = (mu - coeffs.mu0) / span
    if np.any(frac >= 1):
        raise TractionLimitError(
            f"required gross traction ratio {np.max(mu):.4f} >= mu_max "
            f"{float(np.min(span + coeffs.mu0)):.4f}: the tyre cannot develop it"
        )
    frac = np.maximum(frac, 0.0)
    return _ret(-np.log1p(-frac) / coeffs.c)


def tractive_efficiency(mobility, slip, coeffs=RADIAL):
    """Tractive efficiency of one tyre, :math:`(\\mu_g-\\rho)(1-s)/\\mu_g`.

    >>> round(tractive_efficiency(40.0, 0.1), 3)
    0.799
    """
    mu = np.asarray(gross_traction_ratio(mobility, slip, coeffs))
    rho = np.asarray(motion_resistance_ratio(mobility, slip, coeffs))
    return _ret((mu - rho) / mu * (1 - np.asarray(slip)))


@dataclass(frozen=True)
class PowerLawDeflection:
    """Tyre load--deflection law :math:`\\delta = \\delta_{ref}\\,(W/W_{ref})^k`.

    Stands in for the Chapter 13 (Problem 13.3) relation, which is not in our source.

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
        v.positive("reference_deflection", self.reference_deflection, "m")
        v.positive("reference_load", self.reference_load, "N")
        v.in_range("exponent", self.exponent, 0.0, 2.0, lo_open=True)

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
        d = v.positive("overall_diameter", overall_diameter, "m")
        r = v.positive("static_loaded_radius", static_loaded_radius, "m")
        if r >= d / 2:
            raise InputError("static_loaded_radius", r, f"< overall_diameter/2 = {d / 2:g} m", "m")
        return cls(
            d / 2 - r,
            v.positive("rated_load", rated_load, "N"),
            exponent,
            provenance
            or "handbook rated-point law: deflection at rated load = "
            "d/2 - static loaded radius, exponent 3/4",
        )

    def deflection(self, load):
        """Deflection (m) under a vertical load (N) on one tyre."""
        w = np.asarray(v.positive("load", load, "N"))
        return _ret(self.reference_deflection * (w / self.reference_load) ** self.exponent)

    def spring_rate(self, load):
        """Vertical spring rate dW/d(delta) (N/m) of one tyre at a load (N)."""
        w = np.asarray(v.positive("load", load, "N"))
        return _ret(w / (self.exponent * np.asarray(self.deflection(w))))

    def load_at(self, deflection):
        """Inverse: load (N) that gives a deflection (m); zero for zero deflection."""
        dl = np.asarray(v.nonnegative("deflection", deflection, "m"))
        return _ret(self.reference_load * (dl / self.reference_deflection) ** (1 / self.exponent))
