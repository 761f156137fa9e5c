"""Calibrating the soil from a few measured points: a factor on the cone index.

The Brixius relations (eqs 14.20--14.22) see the soil only through the cone index CI, in the
mobility number. A field whose tyres slip more (or less) than its measured CI predicts can
be described by an *effective* cone index ``k x CI``: :func:`calibrate_soil` fits the one
factor ``k`` to a handful of measured (pull, slip) or (pull, travel speed) points of a
tractor on that soil, by least squares on ``ln k`` over ``bounds``, and reports the fit and
its uncertainty. The calibrated soil is then used in every analysis by passing
:meth:`SoilCalibration.cone_index` of the measured CI wherever a ``cone_index`` is taken
(:func:`~tractorlib.statics.operating_point`, :func:`~tractorlib.statics.max_drawbar_pull`,
the design layer's :class:`~tractorlib.design.Duty`: ballast for *this* field).

Uncertainty: with ``n`` points and residual sum of squares ``S``, the standard error of
``ln k`` is ``sqrt(S / (n - 1) / sum J_i^2)``, ``J_i`` the derivative of the i-th prediction
with respect to ``ln k`` (central differences); the 95 % interval uses Student's t with
``n - 1`` degrees of freedom. This is the usual linearised estimate; it says how well the
points fix ``k`` if the model's shape is right, not whether it is.

Refused, with the reason (an :class:`~tractorlib.errors.InputError`): fewer than two
points (one point fits any factor exactly and leaves no estimate of the uncertainty);
no point with a pull above zero (the slip at zero pull only balances the motion
resistance: the tractive part of the model is not measured); a best factor at a bound
(the points do not determine it there); predictions that do not respond to the factor.

Examples
--------
>>> from tractorlib import load_tractor
>>> from tractorlib.statics import solve_forces
>>> t = load_tractor()
>>> pulls = np.array([10e3, 20e3, 30e3, 40e3])
>>> slips = solve_forces(t, pulls, cone_index=0.6 * 1750e3).s_r     # made with k = 0.6
>>> cal = calibrate_soil(t, pulls, slips, 1750e3)
>>> round(cal.factor, 6), cal.n
(0.6, 4)
>>> round(cal.cone_index(1750e3) / 1e3, 1)
1050.0
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize_scalar
from scipy.stats import t as student

from . import _validate as v
from .errors import InputError
from .forces import solve_forces
from .operating import operating_point
from .results import scalar_or_array
from .tractor import Tractor

__all__ = ["SoilCalibration", "calibrate_soil", "MEASURES", "CONE_INDEX_MAX"]

#: Largest cone index a point may give, Pa (100 MPa: beyond any soil; a unit mistake).
CONE_INDEX_MAX = 1e8
#: What the measured values are: rear slip (fraction) or travel speed (m/s).
MEASURES = ("slip", "speed")


@dataclass(frozen=True)
class SoilCalibration:
    """A fitted soil factor on the cone index.

    Attributes
    ----------
    factor : float -- k: the effective cone index is k x CI
    std_log : float -- standard error of ln k
    interval : tuple of float -- 95 % interval of k
    measure : str -- ``"slip"`` or ``"speed"``
    measured, predicted, residuals : ndarray -- per point (read-only), in the measure's
        unit (slip as a fraction, speed m/s); residual = predicted - measured
    rms : float -- root mean square residual
    n : int -- number of points
    """

    factor: float
    std_log: float
    interval: tuple
    measure: str
    measured: np.ndarray
    predicted: np.ndarray
    residuals: np.ndarray
    rms: float
    n: int

    def cone_index(self, cone_index):
        """The effective cone index ``k x cone_index`` (Pa, > 0; vectorised)."""
        return scalar_or_array(self.factor * np.asarray(v.positive("cone_index", cone_index, "Pa")))

    def text(self):
        """One line: the factor, its interval and the fit."""
        unit = "" if self.measure == "slip" else " m/s"
        scale = 100.0 if self.measure == "slip" else 1.0
        unit = " %" if self.measure == "slip" else unit
        lo, hi = self.interval
        return (
            f"soil factor k = {self.factor:.4g} (95 % interval {lo:.4g} to {hi:.4g}; "
            f"{self.n} points, rms residual {scale * self.rms:.3g}{unit} in {self.measure})"
        )


def _points(drawbar_pull, measured, cone_index, measure):
    pulls = np.asarray(v.nonnegative("drawbar_pull", drawbar_pull, "N"), dtype=float)
    if pulls.ndim != 1:
        raise InputError("drawbar_pull", v._describe(drawbar_pull), "a list of pulls, N", "N")
    if measure == "slip":
        meas = np.asarray(v.in_range("measured", measured, 0.0, 1.0, hi_open=True), float)
    else:
        meas = np.asarray(v.in_range("measured", measured, 0.0, 50.0, "m/s", lo_open=True), float)
    if meas.shape != pulls.shape:
        raise InputError(
            "drawbar_pull",
            v._describe(drawbar_pull),
            f"one pull per measured value ({pulls.size} pulls, {meas.size} values in measured)",
        )
    ci = np.asarray(
        v.in_range("cone_index", cone_index, 0.0, CONE_INDEX_MAX, "Pa", lo_open=True), float
    )
    if ci.ndim > 1 or (ci.ndim == 1 and ci.shape != pulls.shape):
        raise InputError("cone_index", v._describe(cone_index), "one value, or one per pull", "Pa")
    return pulls, meas, np.broadcast_to(ci, pulls.shape)


def calibrate_soil(
    tractor,
    drawbar_pull,
    measured,
    cone_index,
    measure="slip",
    gear=None,
    drawbar_angle=0.0,
    bounds=(0.05, 20.0),
):
    """Fit a factor k on the cone index to measured points of a tractor on one soil.

    Parameters
    ----------
    tractor : Tractor
    drawbar_pull : array_like
        Measured pulls ``P cos(alpha)``, N, >= 0 (one per point).
    measured : array_like
        The measured rear slips (0 <= s < 1) or travel speeds (m/s), one per pull.
    cone_index : float or array_like
        The measured cone index, Pa, 0 < CI <= 1e8 (one, or one per point).
    measure : {"slip", "speed"}
        What ``measured`` is.
    gear : int or None
        The gear (needed for ``"speed"``).
    drawbar_angle : float
        rad (as in :func:`~tractorlib.statics.solve_forces`).
    bounds : tuple of float
        The range searched for k, ``0 < lo < hi <= 1000``.

    Returns
    -------
    SoilCalibration

    Raises
    ------
    InputError
        Bad input, or points that cannot determine k (see the module notes).

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> calibrate_soil(load_tractor(), [20e3], [0.05], 1750e3)
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: measured = [0.05] is invalid: must be at least 2 points: one point fits a factor exactly and leaves no estimate of its uncertainty
    """

    v.instance("tractor", tractor, Tractor, "a Tractor")
    v.choice("measure", measure, MEASURES)
    if gear is not None:
        tractor.drivetrain.ratio(gear)
    elif measure == "speed":
        raise InputError("gear", None, "the gear of the measured speeds (measure='speed')")
    alpha = v.finite("drawbar_angle", drawbar_angle, "rad", scalar=True)
    v.slope_and_drawbar_angle(0.0, alpha)
    if (
        not isinstance(bounds, (tuple, list))
        or len(bounds) != 2
        or any(isinstance(b, (bool, str)) for b in bounds)
    ):
        raise InputError("bounds", v._describe(bounds), "a pair (lo, hi), 0 < lo < hi <= 1000")
    lo = v.in_range("bounds", bounds[0], 0.0, 1000.0, lo_open=True, scalar=True)
    hi = v.in_range("bounds", bounds[1], 0.0, 1000.0, lo_open=True, scalar=True)
    if not lo < hi:
        raise InputError("bounds", v._describe(bounds), "a pair (lo, hi) with lo < hi")
    pulls, meas, ci = _points(drawbar_pull, measured, cone_index, measure)
    if pulls.size < 2:
        raise InputError(
            "measured",
            meas.tolist(),
            "at least 2 points: one point fits a factor exactly and leaves no estimate of "
            "its uncertainty",
        )
    if not np.any(pulls > 0):
        raise InputError(
            "drawbar_pull",
            pulls.tolist(),
            "at least one pull > 0 N: at zero pull the slip only balances the motion "
            "resistance, so the tractive part of the model is not measured",
            "N",
        )

    def predict(log_k):
        k = math.exp(log_k)
        if measure == "slip":
            sol = solve_forces(tractor, pulls, drawbar_angle=alpha, cone_index=k * ci)
            out = np.asarray(sol.s_r, dtype=float)
        else:
            op = operating_point(tractor, pulls, gear, drawbar_angle=alpha, cone_index=k * ci)
            out = np.asarray(op.travel_speed, dtype=float)
        return np.where(
            np.asarray(sol.status if measure == "slip" else op.status) == "ok", out, np.nan
        )

    def cost(log_k):
        r = predict(log_k) - meas
        return float(np.sum(r * r)) if np.all(np.isfinite(r)) else math.inf

    a, b = math.log(lo), math.log(hi)
    grid = np.linspace(a, b, 49)
    costs = np.array([cost(x) for x in grid])
    if not np.any(np.isfinite(costs)):
        raise InputError(
            "measured",
            meas.tolist(),
            f"points the model can reach: for no factor in {lo:g} to {hi:g} does every "
            "pull give a steady state (traction or engine limits)",
        )
    i = int(np.nanargmin(np.where(np.isfinite(costs), costs, np.nan)))

    left, right = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
    best = minimize_scalar(cost, bounds=(left, right), method="bounded", options={"xatol": 1e-10})
    x = float(best.x) if best.fun <= costs[i] else float(grid[i])
    edge = 1e-3 * (b - a)
    if x - a < edge or b - x < edge:
        raise InputError(
            "bounds",
            v._describe(tuple(bounds)),
            f"a range whose inside holds the best factor: it lies at the bound "
            f"({math.exp(x):.4g}), so these points do not determine it there",
        )
    h = 1e-4
    up, down = predict(x + h), predict(x - h)
    jac = (up - down) / (2 * h)
    if not np.all(np.isfinite(jac)) or float(np.sum(jac * jac)) < 1e-20:
        raise InputError(
            "measured",
            meas.tolist(),
            "points whose predictions respond to the soil factor (they do not here)",
        )
    pred = predict(x)
    res = pred - meas
    n = int(pulls.size)
    ssr = float(np.sum(res * res))
    std = math.sqrt(ssr / (n - 1) / float(np.sum(jac * jac)))

    q = float(student.ppf(0.975, n - 1))
    k = math.exp(x)
    arrays = [np.array(a, dtype=float) for a in (meas, pred, res)]
    for arr in arrays:
        arr.setflags(write=False)
    return SoilCalibration(
        k,
        std,
        (k * math.exp(-q * std), k * math.exp(q * std)),
        measure,
        *arrays,
        math.sqrt(ssr / n),
        n,
    )
