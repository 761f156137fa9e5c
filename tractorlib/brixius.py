"""The Brixius (1987) relations of one tyre, which Chapter 14 borrows from Chapter 13.

* mobility number :math:`B_n = \\frac{CI\\,b\\,d}{W}\\frac{1+5\\delta/h}{1+3b/d}`
  (used in eq. 14.20);
* gross traction ratio :math:`\\mu_g = F/R = a(1-e^{-kB_n})(1-e^{-c s}) + \\mu_0` (eq. 14.22);
* motion-resistance ratio :math:`\\rho = TF/R = \\rho_1/B_n + \\rho_0 + \\rho_2 s/\\sqrt{B_n}`
  (eq. 14.20, problem 14.6);
* maximum gross traction ratio :math:`\\mu_{max} = a(1-e^{-kB_n}) + \\mu_0` (s -> infinity, 14.5).

The relations are written once here (the private ``_soil``, ``_mobility``, ``_ratios``,
``_slip_for``) and used by the public functions below and by the one tyre model,
:class:`tractorlib.traction.AxleTires`. :mod:`tractorlib.traction` re-exports everything
public here (``tractorlib.traction.X`` is the name to use).

Examples
--------
>>> bn = mobility_number(1750e3, 0.475, 1.862, 18.44e3, 0.06041, 0.3976)
>>> round(float(bn), 2), round(float(gross_traction_ratio(bn, 0.074)), 4)
(83.67, 0.4767)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _validate as v
from .errors import InputError, PhysicalLimitError, TractionLimitError
from .results import STATUS, BrakingRequiredError, scalar_or_array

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
]


@dataclass(frozen=True)
class TractionCoefficients:
    """Coefficients of the Brixius gross-traction and motion-resistance relations.

    ``mu_g = a (1 - exp(-k Bn)) (1 - exp(-c s)) + mu0`` and
    ``rho = rho1 / Bn + rho0 + rho2 s / sqrt(Bn)`` (dimensionless).

    Attributes
    ----------
    name : str -- ``"radial"`` or ``"bias"``
    a, k, c, mu0 : float
        Gross-traction coefficients (eq. 14.22)
    rho1, rho0, rho2 : float
        Motion-resistance coefficients (eq. 14.20)

    Examples
    --------
    >>> RADIAL.a, BIAS.c
    (0.88, 7.5)
    """

    name: str
    a: float
    k: float
    c: float
    mu0: float
    rho1: float
    rho0: float
    rho2: float

    def __post_init__(self):
        v.instance("name", self.name, str, "a string (e.g. 'radial')")
        for field, check in (
            ("a", v.positive),
            ("k", v.positive),
            ("c", v.positive),
            ("mu0", v.nonnegative),
            ("rho1", v.nonnegative),
            ("rho0", v.nonnegative),
            ("rho2", v.nonnegative),
        ):
            object.__setattr__(self, field, check(field, getattr(self, field), scalar=True))


#: Radial-ply tyres, Brixius (1987); the form printed in eqs 14.20 and 14.22.
RADIAL = TractionCoefficients("radial", 0.88, 0.1, 9.5, 0.0325, 0.9, 0.0325, 0.5)
#: Bias-ply tyres, Brixius (1987).
BIAS = TractionCoefficients("bias", 0.88, 0.1, 7.5, 0.04, 1.0, 0.04, 0.5)


def coefficients_for(construction):
    """Return the coefficient set for ``"radial"`` or ``"bias"`` construction.

    >>> coefficients_for("radial").c
    9.5
    """
    return {"radial": RADIAL, "bias": BIAS}[v.choice("construction", construction, _KINDS)]


_KINDS = ("radial", "bias")


def _coeffs(coeffs):
    """The ``coeffs`` argument, checked: a :class:`TractionCoefficients`."""
    if coeffs.__class__ is TractionCoefficients:
        return coeffs
    return v.instance(
        "coeffs", coeffs, TractionCoefficients, "a TractionCoefficients (RADIAL or BIAS)"
    )


# ------------------------------------------------------------ the relations, written once
def _soil(cone_index, width, diameter):
    """``CI b d / (1 + 3 b/d)``: the load-independent part of the mobility number, N."""
    return cone_index * (width * diameter / (1.0 + 3.0 * width / diameter))


def _mobility(soil, load, deflection, section_height):
    """Mobility number B_n of one tyre (eq. 14.20) from :func:`_soil` (floats or arrays)."""
    return soil * (1.0 + 5.0 * deflection / section_height) / load


def _ratios(co, bn, s, xp, signed=True):
    """mu_g (14.22) and rho (14.20) of one tyre at mobility ``bn`` and slip ``s`` of any
    sign (``signed=False`` promises ``s >= 0``), with the pieces of their derivatives;
    ``xp`` is ``numpy`` or ``math``.

    Returns mu_g, rho, A = a (1 - exp(-k Bn)), E = exp(-k Bn), es = exp(-c |s|),
    S = sign(s) (1 - es), |s|, 1/Bn, 1/sqrt(Bn).
    """
    E = xp.exp(-co.k * bn)
    A = co.a * (1.0 - E)
    sa = abs(s) if signed else s
    es = xp.exp(-co.c * sa)
    S = xp.copysign(1.0 - es, s) if signed else 1.0 - es
    u = 1.0 / bn
    ru = xp.sqrt(u)
    return A * S + co.mu0, co.rho1 * u + co.rho0 + co.rho2 * sa * ru, A, E, es, S, sa, u, ru


def _slip_for(co, span, mu):
    """Slip at which ``mu_g = mu`` for ``span = mu_max - mu0`` (arrays; ``mu < mu_max``)."""
    frac = np.maximum((mu - co.mu0) / span, 0.0)
    return -np.log1p(-frac) / co.c


# ------------------------------------------------------------------ public functions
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

    Raises
    ------
    InputError
        for a deflection at or beyond the section height (the rim on the ground).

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
    v.broadcast(cone_index=ci, width=b, diameter=d, load=w, deflection=dl, section_height=h)
    dl, h = np.asarray(dl), np.asarray(h)
    if np.any(dl >= h):
        at = f"< section_height = {v.first_where(h, dl >= h):g} m"
        raise InputError("deflection", v.first_where(dl, dl >= h), at, "m")
    with np.errstate(over="ignore", under="ignore"):  # e.g. cone index 1e300: Bn inf
        bn = _mobility(_soil(np.asarray(ci), np.asarray(b), np.asarray(d)), np.asarray(w), dl, h)
    if not np.all(np.isfinite(bn)):
        raise InputError(
            "cone_index",
            v.first_where(ci, ~np.isfinite(bn)),
            "small enough for a finite mobility number",
            "Pa",
        )
    return scalar_or_array(bn)


def _bn(bn):
    return np.asarray(v.positive("mobility", bn), dtype=float)


def _slip(s):
    return np.asarray(v.fraction("slip", s), dtype=float)


def _bn_slip(mobility, slip, coeffs):
    """The checked ``(coeffs, mobility, slip)`` of the ratio functions (shapes checked)."""
    co = _coeffs(coeffs)
    bn, s = _bn(mobility), _slip(slip)
    v.broadcast(mobility=bn, slip=s)
    return co, bn, s


def _ratios_checked(co, bn, s):
    """``_ratios`` for checked arrays: no warning escapes for extreme mobility numbers
    (1e-300: ``rho`` inf, which is what the relations give; 1e300: exp underflows to 0)."""
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        return _ratios(co, bn, s, np, False)


def gross_traction_ratio(mobility, slip, coeffs=RADIAL):
    """Gross traction ratio :math:`\\mu_g = F/R` (eq. 14.22).

    Parameters
    ----------
    mobility : float or array -- B_n
    slip : float or array -- 0 <= s < 1
    coeffs : TractionCoefficients, default RADIAL

    Returns
    -------
    float or ndarray, dimensionless

    Examples
    --------
    >>> round(gross_traction_ratio(40.0, 0.2), 4)
    0.7672
    """
    return scalar_or_array(_ratios_checked(*_bn_slip(mobility, slip, coeffs))[0])


def motion_resistance_ratio(mobility, slip, coeffs=RADIAL):
    """Motion-resistance ratio :math:`\\rho = TF/R` (eq. 14.20, problem 14.6); arguments
    and return as :func:`gross_traction_ratio`.

    >>> round(motion_resistance_ratio(40.0, 0.0), 4)
    0.055

    Raises
    ------
    InputError
        where the mobility number is so small that the ratio overflows (``> 1e300``).
    """
    rho = _ratios_checked(*_bn_slip(mobility, slip, coeffs))[1]
    _finite_out("mobility", mobility, rho)
    return scalar_or_array(rho)


def _finite_out(name, value, out):
    """An InputError naming the input where a ratio came out non-finite (absurd input)."""
    bad = ~np.isfinite(out)
    if np.any(bad):
        first = v.first_where(np.asarray(value, dtype=float), bad)
        raise InputError(name, first, "large enough for finite traction ratios (> 1e-300)")


def net_traction_ratio(mobility, slip, coeffs=RADIAL):
    """Net traction ratio :math:`(F - TF)/R = \\mu_g - \\rho` (arguments as
    :func:`gross_traction_ratio`).

    >>> round(net_traction_ratio(40.0, 0.2), 4)
    0.6964
    """
    mu, rho = _ratios_checked(*_bn_slip(mobility, slip, coeffs))[:2]
    _finite_out("mobility", mobility, rho)
    return scalar_or_array(mu - rho)


def max_traction_ratio(mobility, coeffs=RADIAL):
    """Largest gross traction ratio, :math:`\\mu_{max}` (eq. 14.22 with s -> infinity).

    >>> round(max_traction_ratio(40.0), 4)
    0.8964
    """
    co = _coeffs(coeffs)
    return scalar_or_array(_ratios_checked(co, _bn(mobility), 0.0)[2] + co.mu0)


def slip_for_gross_traction(mobility, mu_g, coeffs=RADIAL):
    """Slip at which the gross traction ratio equals ``mu_g`` (inverse of eq. 14.22).

    Parameters
    ----------
    mobility : float or array -- B_n
    mu_g : float or array -- ``mu0 <= mu_g < mu_max`` (less than ``mu0`` needs braking)
    coeffs : TractionCoefficients, default RADIAL

    Returns
    -------
    float or ndarray -- the slip, ``0 <= s < 1``

    Raises
    ------
    TractionLimitError
        If ``mu_g`` is at or above :math:`\\mu_{max}`: the tyre cannot develop it.
    BrakingRequiredError
        If ``mu_g`` is below ``mu0`` (status ``"braking"``).

    Examples
    --------
    >>> round(slip_for_gross_traction(40.0, 0.7672), 3)
    0.2
    """
    coeffs = _coeffs(coeffs)
    bn = _bn(mobility)
    mu = np.asarray(v.finite("mu_g", mu_g), dtype=float)
    shape = v.broadcast(mobility=bn, mu_g=mu)
    if 0 in shape:
        return np.zeros(shape)
    span = _ratios_checked(coeffs, bn, 0.0)[2]
    top = float(np.min(span + coeffs.mu0))
    if np.any(mu >= span + coeffs.mu0):
        msg = f"required gross traction ratio {np.max(mu):.4f} >= mu_max {top:.4f}"
        raise TractionLimitError(msg + ": the tyre cannot develop it")
    if np.any(mu < coeffs.mu0):
        msg = f"gross traction ratio {np.min(mu):.4f} < mu0 = {coeffs.mu0:g}: the wheel must brake"
        raise BrakingRequiredError(msg)
    return scalar_or_array(_slip_for(coeffs, span, mu))


def tractive_efficiency(mobility, slip, coeffs=RADIAL, full=False):
    """Tractive efficiency of one tyre, :math:`(\\mu_g-\\rho)(1-s)/\\mu_g`, never negative.

    Where motion resistance >= gross traction the tyre gives no net pull and the
    efficiency is undefined: ``full=True`` returns ``(efficiency, net ratio, status)``
    with NaN and status ``"no_net_pull"`` there; with ``full=False`` (the default) such a
    point raises :class:`~tractorlib.errors.PhysicalLimitError` (it is never a NaN without
    a status). Other arguments as :func:`gross_traction_ratio`; ``full`` is True or False.

    >>> round(tractive_efficiency(40.0, 0.1), 3)
    0.799
    >>> eff, net, status = tractive_efficiency(10.0, [0.0, 0.1], full=True)
    >>> status.tolist(), np.round(eff, 3).tolist()
    (['no_net_pull', 'ok'], [nan, 0.567])
    """
    full = v.flag("full", full)
    co, bn, s = _bn_slip(mobility, slip, coeffs)
    mu, rho = _ratios_checked(co, bn, s)[:2]
    net = mu - rho
    good = net > 0  # False where rho is inf (mobility ~1e-300): no net pull either
    with np.errstate(invalid="ignore", over="ignore"):
        eff = np.where(good, net / mu * (1 - s), np.nan)
        net = np.where(np.isfinite(net), net, -np.inf)
    status = np.where(good, "ok", "no_net_pull")
    if not full:
        if not np.all(good):
            where = "" if np.ndim(good) == 0 else f" (point {int(np.argmin(good.ravel()))})"
            raise PhysicalLimitError(
                STATUS["no_net_pull"][0] + where + "; full=True gives a status per point"
            )
        return scalar_or_array(eff)
    return scalar_or_array(eff), scalar_or_array(net), scalar_or_array(status)
