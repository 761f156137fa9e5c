"""Tyre traction relations that Chapter 14 borrows from Chapter 13 (Brixius, 1987): THE tyre model.

All relations are for a **single** tyre; axle forces are the per-tyre force times the
number of tyres on the axle (homework rule, ch. 14).

* mobility number :math:`B_n = \\frac{CI\\,b\\,d}{W}\\frac{1+5\\delta/h}{1+3b/d}`
  (used in eq. 14.20);
* gross traction ratio :math:`\\mu_g = F/R = a(1-e^{-kB_n})(1-e^{-c s}) + \\mu_0` (eq. 14.22);
* motion-resistance ratio :math:`\\rho = TF/R = \\rho_1/B_n + \\rho_0 + \\rho_2 s/\\sqrt{B_n}`
  (eq. 14.20, problem 14.6);
* maximum gross traction ratio :math:`\\mu_{max} = a(1-e^{-kB_n}) + \\mu_0` (s -> infinity, 14.5).

The relations live in :mod:`tractorlib.brixius` (re-exported here). Two coefficient
sets from Brixius (1987) are provided: :data:`RADIAL` (the one the
chapter prints: 0.88, 0.1, 9.5, 0.0325; 0.9, 0.0325, 0.5) and :data:`BIAS`
(0.88, 0.1, 7.5, 0.04; 1.0, 0.04, 0.5).

One model for every analysis
----------------------------
:class:`AxleTires`, built once from an :class:`~tractorlib.tractor.Axle` and a cone
index, is the tyre model of the statics (14.20 solver, traction check) and the dynamics
(traction, tyre spring, spring energy); it and the public functions below share the same
few lines of Brixius relations. :meth:`AxleTires.forces` is vectorised, with the
derivatives the statics' Newton iteration needs on request; :meth:`AxleTires.traction`
is its plain-float twin (``math`` instead of ``numpy``) for the dynamics' right-hand side,
called for one point at a time tens of thousands of times per run. Negative (braking)
slip mirrors the slip terms: ``mu_g - mu0`` is odd and ``rho`` even in ``s``.

The load--deflection law
------------------------
The tyre load--deflection relation (Problem 13.3 of Chapter 13, not in our source) is
any object with the methods of the :class:`~tractorlib.deflection_law.DeflectionLaw`
protocol, ``deflection(load)`` and ``spring_rate(load)``
(``tire = dataclasses.replace(tire, deflection_law=my_law)``).
The mobility number's derivative uses ``d(delta)/dW = 1/spring_rate(W)`` (no finite
differences). The optional ``load_at(deflection)`` and ``energy(deflection)`` are
otherwise computed: by Newton's method on ``ln(delta)`` versus ``ln(W)``, to full
precision, and by a 32-point Gauss--Legendre rule on ``delta(W)``. The library's law is
:class:`~tractorlib.deflection_law.PowerLawDeflection`,
:math:`\\delta = \\delta_{ref}(W/W_{ref})^k`, all four in closed form; ``data/README.md``
and ``data/TIRE_DEFLECTION.md`` give its provenance.
Both names are defined in :mod:`tractorlib.deflection_law` (a leaf that
:mod:`tractorlib.components` imports too) and re-exported here.

A tyre deflected to its section height has its rim on the ground, beyond the mobility
number's ``1 + 5 delta/h``: :meth:`AxleTires.forces` reports the deflection so that the
callers say so (status ``"deflection"``); :func:`mobility_number` refuses it.

Examples
--------
>>> from tractorlib import traction
>>> bn = traction.mobility_number(1750e3, 0.475, 1.862, 18.44e3, 0.06041, 0.3976)
>>> round(float(bn), 2)
83.67
>>> round(float(traction.gross_traction_ratio(bn, 0.074)), 4)
0.4767
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from . import _validate as v
from .brixius import (
    BIAS,
    RADIAL,
    TractionCoefficients,
    _mobility,
    _ratios,
    _soil,
    coefficients_for,
    gross_traction_ratio,
    max_traction_ratio,
    mobility_number,
    motion_resistance_ratio,
    net_traction_ratio,
    slip_for_gross_traction,
    tractive_efficiency,
)
from .components import Axle, Tire
from .deflection_law import DeflectionLaw, PowerLawDeflection, _finite_result
from .errors import InputError
from .results import Result, result, scalar_or_array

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
    "DeflectionLaw",
    "PowerLawDeflection",
    "AxleTires",
    "TractionRatioCurves",
    "traction_ratio_sweep",
    "TireForces",
]


# ------------------------------------------------------------------- the tyre model
class TireForces(NamedTuple):
    """What :meth:`AxleTires.forces` returns (arrays broadcast over load and slip).

    Attributes
    ----------
    F, TF : ndarray -- gross traction ``mu_g R`` (14.22), motion resistance ``rho R`` (14.20)
        of the axle, N (0 where ``R <= 0``: the axle is off the ground)
    Bn : ndarray -- mobility number of one tyre (``inf`` off the ground)
    mu_max : ndarray -- ``a (1 - exp(-k Bn)) + mu0`` (0 off the ground)
    deflection : ndarray, m -- of one tyre (0 off the ground; rim down at ``section_height``)
    dF_R, dF_s, dTF_R, dTF_s : ndarray or None -- ``dF/dR``, ``dF/ds``, ``dTF/dR``,
        ``dTF/ds`` (``None`` unless asked for)
    """

    _unbounded = ("Bn",)  # inf off the ground (see above)

    F: object
    TF: object
    Bn: object
    mu_max: object
    deflection: object
    dF_R: object = None
    dF_s: object = None
    dTF_R: object = None
    dTF_s: object = None


#: Gauss--Legendre rule on [0, 1] in t, W' = W t^4, for the energy of a law without ``energy``
_GL_T, _GL_W = np.polynomial.legendre.leggauss(32)
_GL_T4, _GL_K = (0.5 * (_GL_T + 1.0)) ** 4, 2.0 * (0.5 * (_GL_T + 1.0)) ** 3 * _GL_W


def _positive(deflection):
    """Where a deflection (m) is > 0, and the deflections with 1.0 elsewhere."""
    dl = np.asarray(v.finite("deflection", deflection, "m"), dtype=float)
    return dl > 0.0, np.where(dl > 0.0, dl, 1.0)


class AxleTires:
    """The tyres of one axle on one soil: Brixius relations and the deflection law.

    Loads and forces are per axle (``R``, N), deflections per tyre (m), unless stated.

    Parameters
    ----------
    axle : Axle or Tire
        An :class:`~tractorlib.tractor.Axle` (its ``tire`` and number of ``tires``) or a
        single :class:`~tractorlib.tractor.Tire` (one tyre)
    cone_index : float or array, Pa
        Soil under these tyres (arrays broadcast with the loads and slips)

    Attributes
    ----------
    tire : Tire
    tires : int -- number of tyres on the axle
    law : DeflectionLaw -- ``tire.deflection_law``
    coefficients : TractionCoefficients
    section_height : float, m -- ``h``; a deflection there puts the rim on the ground
    cone_index : float or ndarray, Pa

    Examples
    --------
    Problem 14.6(a), rear axle of the homework tractor (four tyres) at 73.76 kN, slip 0.074:

    >>> from tractorlib import load_tractor
    >>> rear = AxleTires(load_tractor().rear, 1750e3)
    >>> f = rear.forces(73.76e3, 0.074)
    >>> round(float(f.Bn), 2), round(float(f.F) / 1e3, 2), round(float(f.TF) / 1e3, 3)
    (83.67, 35.16, 3.489)
    >>> F, TF = rear.traction(73.76e3, 0.074)     # the plain-float twin
    >>> bool(abs(F / f.F - 1) < 1e-14)
    True
    """

    def __init__(self, axle, cone_index=1750e3):
        if axle.__class__ is Axle:
            tire, n = axle.tire, axle.tires
        else:
            tire, n = v.instance("axle", axle, (Axle, Tire), "an Axle or a Tire"), 1
        self.tire = tire
        self.tires = n = int(n)
        self.law = tire.deflection_law
        self.coefficients = tire.coefficients
        self.section_height = tire.section_height
        self._geometry = _soil(1.0, tire.section_width, tire.overall_diameter)
        ci = cone_index
        if not (ci.__class__ is float and 0.0 < ci < math.inf):  # the common case first
            ci = v.positive("cone_index", ci, "Pa")
        self.cone_index = ci
        self._soil = ci * self._geometry
        co, fh = self.coefficients, 5.0 / self.section_height
        self._floats = (co.a, co.k, co.c, co.mu0, co.rho1, co.rho0, co.rho2, self._soil, fh, n)
        self._guess = tire.rated_load  # start of the Newton inversion of a generic law
        law = self.law
        if type(law) is PowerLawDeflection:  # closed form, the same law as law.deflection
            self._k = law.exponent
            self._p = 1.0 / law.exponent
            self._c = law.reference_deflection / law.reference_load**law.exponent
        else:
            self._k = self._p = self._c = None

    # -- the deflection law ---------------------------------------------------------
    def _deflect(self, W):
        """Deflection (m) and d(delta)/dW = 1/spring_rate (m/N) of one tyre at loads W > 0."""
        if self._k is not None:
            d = self._c * W**self._k
            return d, self._k * d / W
        d = np.asarray(self.law.deflection(W), dtype=float)
        return d, 1.0 / np.asarray(self.law.spring_rate(W), dtype=float)

    def deflection(self, load):
        """Deflection (m) of one tyre under a load (N) on that tyre (> 0).

        >>> from tractorlib import load_tractor
        >>> round(AxleTires(load_tractor().rear).deflection(18.44e3) * 1e3, 2)
        60.4
        """
        w = np.asarray(v.positive("load", load, "N"), dtype=float)
        return scalar_or_array(self._deflect(w)[0])

    def spring_rate(self, load):
        """Spring rate ``dW/d(delta)`` (N/m) of one tyre at a load (N) on that tyre."""
        w = np.asarray(v.positive("load", load, "N"), dtype=float)
        return scalar_or_array(1.0 / self._deflect(w)[1])

    def load_at(self, deflection):
        """Load (N) on one tyre that deflects it by ``deflection`` (m); 0 where <= 0.

        The law's own ``load_at`` if it has one, else Newton's method on
        ``ln(delta)`` versus ``ln(W)`` (slope ``W / (delta spring_rate)``: one step for a
        power law), iterated until the step is below 1e-14. A plain float with the
        :class:`~tractorlib.deflection_law.PowerLawDeflection` law takes a float-only path
        (the dynamics' spring).

        >>> from tractorlib import load_tractor
        >>> rear = AxleTires(load_tractor().rear)
        >>> round(rear.load_at(rear.deflection(13.8e3)))
        13800
        """
        if self._p is not None and deflection.__class__ is float and abs(deflection) < 1e3:
            return (deflection / self._c) ** self._p if deflection > 0.0 else 0.0
        pos, dp = _positive(deflection)
        with np.errstate(over="ignore"):
            if self._p is not None:
                w = (dp / self._c) ** self._p
            elif hasattr(self.law, "load_at"):
                w = np.asarray(self.law.load_at(dp), dtype=float)
            else:
                w = self._invert(dp)
        w = _finite_result("deflection", dp, w, "m")
        return scalar_or_array(np.where(pos, w, 0.0))

    def _invert(self, dl):
        target = np.log(dl)
        w = np.full(dl.shape, float(self._guess))
        for _ in range(100):
            d = np.asarray(self.law.deflection(w), dtype=float)
            k = np.asarray(self.law.spring_rate(w), dtype=float)
            step = np.clip((target - np.log(d)) * d * k / w, -2.0, 2.0)
            w = w * np.exp(step)
            if np.all(np.abs(step) <= 1e-14):
                return w
        valid = f"a deflection {type(self.law).__name__}.deflection(load) reaches (Newton)"
        raise InputError("deflection", float(np.max(dl)), valid, "m")

    def energy(self, deflection):
        """Spring energy (J) of one tyre deflected by ``deflection`` (m): the integral of
        the load over the deflection from 0 (0 where the deflection is <= 0).

        The law's own ``energy`` if it has one, else ``W delta - integral of delta(W) dW``
        from 0 to ``W = load_at(delta)`` by a 32-point Gauss--Legendre rule in
        ``t = (W'/W)^(1/4)`` (which smooths the ``W^k`` of power-like laws at 0).

        >>> from tractorlib import load_tractor
        >>> rear = AxleTires(load_tractor().rear)
        >>> round(rear.energy(0.05), 1)          # J
        307.0
        """
        if self._p is not None and deflection.__class__ is float and abs(deflection) < 1e3:
            if deflection <= 0.0:
                return 0.0
            return deflection * (deflection / self._c) ** self._p / (self._p + 1.0)
        pos, dp = _positive(deflection)
        with np.errstate(over="ignore", invalid="ignore"):
            if self._p is not None:
                e = dp * (dp / self._c) ** self._p / (self._p + 1.0)
            elif hasattr(self.law, "energy"):
                e = np.asarray(self.law.energy(dp), dtype=float)
            else:
                w = np.asarray(self.load_at(dp), dtype=float)
                nodes = np.asarray(self.law.deflection(w[..., None] * _GL_T4), dtype=float)
                e = w * dp - w * np.sum(nodes * _GL_K, axis=-1)
        e = _finite_result("deflection", dp, e, "m")
        return scalar_or_array(np.where(pos, e, 0.0))

    # -- traction -------------------------------------------------------------------
    def forces(self, R, slip, cone_index=None, resistance_ratio=None, derivatives=False):
        """Axle forces at axle load ``R`` (N) and slip (any sign), vectorised.

        Parameters
        ----------
        R : float or array, N -- normal reaction of the axle (the tyres share it equally),
            >= 0; where ``R = 0`` the axle is off the ground (forces 0, ``Bn`` inf: the
            mobility number's limit for a vanishing load); the statics' own iteration
            (:meth:`_forces`) also passes ``R < 0``, treated the same
        slip : float or array -- s; negative slip (braking) mirrors the slip terms
        cone_index : float or array, Pa, optional -- replaces the model's soil
        resistance_ratio : float or array, optional -- a fixed ``TF/R`` instead of the
            Brixius motion resistance (problems 14.4--14.5)
        derivatives : bool -- also return dF/dR, dF/ds, dTF/dR, dTF/ds (the statics'
            Newton iteration), with ``d(delta)/dW = 1/spring_rate(W)``

        Returns
        -------
        TireForces
            Arrays (or 0-d arrays) broadcast over the arguments.

        Raises
        ------
        InputError
            for a non-finite or non-numeric load or slip, a cone index that is not > 0,
            a resistance ratio outside ``[0, 1)``, shapes that do not broadcast, or a
            ``derivatives`` that is not True/False.

        Examples
        --------
        >>> from tractorlib import load_tractor
        >>> f = AxleTires(load_tractor().rear).forces([60e3, 80e3], 0.1)
        >>> np.round(f.F / 1e3, 2).tolist()
        [34.33, 45.76]
        """
        R = v.nonnegative("R", R, "N")
        slip = v.finite("slip", slip)
        if cone_index is not None:
            cone_index = v.positive("cone_index", cone_index, "Pa")
        if resistance_ratio is not None:
            resistance_ratio = v.resistance_ratio("resistance_ratio", resistance_ratio)
        derivatives = v.flag("derivatives", derivatives)
        v.broadcast(
            R=R,
            slip=slip,
            cone_index=self.cone_index if cone_index is None else cone_index,
            resistance_ratio=0.0 if resistance_ratio is None else resistance_ratio,
        )
        with np.errstate(over="ignore", under="ignore", invalid="ignore", divide="ignore"):
            out = self._forces(R, slip, cone_index, resistance_ratio, derivatives)
        rim = out.deflection >= self.section_height
        if np.any(rim):  # the rim on the ground: the relations of 14.20 do not hold
            valid = f"a load at which the tyres deflect less than {self.section_height:g} m"
            raise InputError("R", v.first_where(R, rim), valid, "N")
        on = np.asarray(R) > 0
        bad = on & ~(np.isfinite(out.F) & np.isfinite(out.TF) & np.isfinite(out.Bn))
        if np.any(bad):  # only a vanishing soil gets here (cone index 1e-300 Pa)
            ci = self.cone_index if cone_index is None else cone_index
            valid = "large enough for finite tyre forces"
            raise InputError("cone_index", v.first_where(ci, bad), valid, "Pa")
        return out

    def _forces(self, R, slip, cone_index=None, resistance_ratio=None, derivatives=False):
        """:meth:`forces` without input checks (the statics' inner loop: its callers
        check their own inputs)."""

        co = self.coefficients
        soil = self._soil if cone_index is None else cone_index * self._geometry
        R = np.asarray(R, dtype=float)[()]  # [()]: a 0-d array becomes a (fast) numpy scalar
        s = np.asarray(slip, dtype=float)[()]
        n = self.tires
        on = R > 0
        all_on = bool(on) if on.ndim == 0 else bool(on.all())
        W = (R if all_on else np.where(on, R, n)) / n
        d, dd = self._deflect(W)
        Bn = _mobility(soil, W, d, self.section_height)
        signed = bool(s < 0.0) if s.ndim == 0 else bool(s.size and s.min() < 0.0)
        mu, rho, A, E, es, S, sa, u, ru = _ratios(co, Bn, s, np, signed)
        if resistance_ratio is not None:
            rho = np.asarray(resistance_ratio, dtype=float)
        Rp = R if all_on else np.where(on, R, 0.0)
        out = [mu * Rp, rho * Rp, Bn, A + co.mu0, d]
        if not all_on:
            out[2:] = np.where(on, Bn, np.inf), np.where(on, out[3], 0.0), np.where(on, d, 0.0)
        if not derivatives:
            return TireForces(*out)
        dBn = (soil * (5.0 / self.section_height) * dd - Bn) / W  # dBn/dW
        dmu_W = (co.a * co.k) * E * dBn * S
        dmu_s = A * co.c * es
        if resistance_ratio is None:
            drho_W = -(co.rho1 * u + 0.5 * co.rho2 * sa * ru) * u * dBn
            drho_s = np.copysign(co.rho2 * ru, s) if signed else co.rho2 * ru
        else:
            drho_W = drho_s = 0.0
        dF_R, dTF_R = mu + W * dmu_W, rho + W * drho_W
        if not all_on:
            dF_R = np.where(on, dF_R, 0.0)
            dTF_R = np.where(on, dTF_R, 0.0)
        return TireForces(*out, dF_R, Rp * dmu_s, dTF_R, Rp * drho_s)

    def traction(self, R, slip, direction=1.0, driven=True):
        """``(F, TF)`` of the axle (N) for one float load ``R`` (N) and slip (scalar cone
        index): the plain-float twin of :meth:`forces` for the dynamics' right-hand side
        (the same relations written with ``math`` on cached floats: measured 3.7 times
        faster per simulation than :meth:`forces`). ``TF`` is multiplied by ``direction``
        (the sign of travel, -1..1); ``F`` is 0 unless ``driven``; ``(0.0, 0.0)`` where
        ``R <= 0``. ``R`` and ``slip`` are finite real numbers, ``direction`` in
        ``[-1, 1]``, ``driven`` True or False (checked: a float fast path first).

        >>> from tractorlib import load_tractor
        >>> F, TF = AxleTires(load_tractor().rear).traction(60e3, 0.1)
        >>> round(F / 1e3, 2), round(TF / 1e3, 3)
        (34.33, 2.815)
        """
        if not (
            R.__class__ is float
            and slip.__class__ is float
            and math.isfinite(R + slip)
            and (direction.__class__ is float and -1.0 <= direction <= 1.0)
            and (driven is True or driven is False)
        ):
            R = v.finite("R", R, "N", scalar=True)
            slip = v.finite("slip", slip, scalar=True)
            direction = v.in_range("direction", direction, -1.0, 1.0, scalar=True)
            driven = v.flag("driven", driven)
        if R <= 0.0:
            return 0.0, 0.0
        a, k, c, mu0, rho1, rho0, rho2, soil, five_h, n = self._floats
        w = R / n
        dl = self._c * w**self._k if self._k is not None else float(self.law.deflection(w))
        bn = soil * (1.0 + five_h * dl) / w  # eq. 14.20
        sa = abs(slip)
        tf = R * (rho1 / bn + rho0 + rho2 * sa / math.sqrt(bn)) * direction
        if not driven:
            return 0.0, tf
        g = a * (1.0 - math.exp(-k * bn)) * (1.0 - math.exp(-c * sa))  # eq. 14.22
        return R * (math.copysign(g, slip) + mu0), tf


@result
class TractionRatioCurves(Result):
    """Gross traction ratio against slip (eq. 14.22, radial tyres), one curve per mobility
    number, from :func:`traction_ratio_sweep`.

    Attributes
    ----------
    mobility_numbers : ndarray -- B_n of each curve
    slip : ndarray -- the slips, 0 <= s < 1
    ratio : tuple of ndarray -- mu_g over ``slip``, one per mobility number
    ceiling : ndarray -- mu_g as s -> 1, one per mobility number
    """

    _summary = ("mobility_numbers", "slip")

    mobility_numbers: np.ndarray
    slip: np.ndarray
    ratio: tuple
    ceiling: np.ndarray

    def plot(self, ax=None):
        """Draw the curves (:func:`tractorlib.plotting.plot_traction_ratios`); returns the
        lines."""
        from .plotting import plot_traction_ratios

        return plot_traction_ratios(self, ax=ax)


def traction_ratio_sweep(mobility_numbers, slip=None):
    """Gross traction ratio against slip (eq. 14.22, radial tyres), one curve per ``B_n``,
    with its ceiling as the slip approaches 1.

    Parameters
    ----------
    mobility_numbers : sequence of float -- B_n, 1 to 20 values, each 0 < B_n <= 1e6
    slip : array_like, optional -- 1-D, 0 <= s < 1; default 0 to 0.6

    Returns
    -------
    TractionRatioCurves

    Examples
    --------
    >>> c = traction_ratio_sweep([20, 50], slip=[0.1, 0.2])
    >>> c.ratio[0].round(3).tolist(), c.ceiling.round(3).tolist()
    ([0.499, 0.68], [0.793, 0.907])
    """
    bns = v.curve_values("mobility_numbers", mobility_numbers, most=20)
    v.in_range("mobility_numbers", bns, 0.0, 1e6, lo_open=True)
    s = np.linspace(0.0, 0.6, 61) if slip is None else v.curve_values("slip", slip)
    v.fraction("slip", s)
    ratio = tuple(np.array(gross_traction_ratio(bn, s), dtype=float, ndmin=1) for bn in bns)
    ceiling = np.array([float(gross_traction_ratio(bn, 1.0 - 1e-12)) for bn in bns])
    for a in (bns, s, ceiling, *ratio):
        a.setflags(write=False)
    return TractionRatioCurves(bns, s, ratio, ceiling)
