"""Closed forms of the static force analysis: eqs 14.15--14.19 and 14.21 (section 14.4).

For *given* motion-resistance ratios ``rho_i = TF_i/R_i`` (so that the reactions act
``e_i = rho_i r_i`` ahead of the wheel centres) the axle reactions follow from two
balances in closed form. This module holds them and the one home of the moment arms:

* :func:`moment_arms` -- ``L1``, ``L2``, ``y_r``, ``y_f`` about point C (EQUATIONS.md
  section 5), used by every static analysis, including the 14.20 solver
  (:mod:`tractorlib.forces`, with ``rho_i = 0``: the force system of 14.20 has the
  reactions through the wheel centres);
* :func:`axle_reactions` -- eqs 14.17--14.19;
* :func:`stability_limited_pull` -- eq. 14.21, the pull that just unloads the front axle;
* :func:`traction_check` -- the simple traction test of problems 14.4(b) and 14.5(b).

Everything here is re-exported by :mod:`tractorlib.statics`; sign conventions are those
of ``EQUATIONS.md`` section 0 (see :mod:`tractorlib.statics`).

Examples
--------
>>> from tractorlib import load_tractor
>>> arms = moment_arms(load_tractor(), drawbar_angle=np.radians(15))
>>> round(arms.L1, 3), round(arms.y_r, 4)
(2.675, 0.7703)
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from . import _validate as v
from .brixius import _slip_for
from .results import Result, result, scalar_or_array
from .traction import AxleTires
from .tractor import _tractor

__all__ = [
    "MomentArms",
    "moment_arms",
    "AxleReactions",
    "axle_reactions",
    "StabilityLimit",
    "stability_limited_pull",
    "TractionCheck",
    "traction_check",
]

#: ``R_f`` down to ``-_LIFT_TOL * W_t`` counts as zero (rounding at the exact stability limit).
_LIFT_TOL = 1e-9


def _status(status):
    return str(status) if status.ndim == 0 else status


def _inputs(tractor, slope, drawbar_angle, rear_resistance_ratio, front_resistance_ratio, **more):
    """Checked ``(tractor, beta, alpha, rho_r, rho_f)`` of the closed forms; ``more`` are
    further vectorised inputs (already checked numbers) whose shapes must broadcast too."""
    tractor = _tractor(tractor)
    beta, alpha = v.slope_and_drawbar_angle(slope, drawbar_angle)
    rho_r = v.resistance_ratio("rear_resistance_ratio", rear_resistance_ratio)
    rho_f = v.resistance_ratio("front_resistance_ratio", front_resistance_ratio)
    shapes = {k: x for k, x in more.items()}
    shapes.update(
        slope=beta,
        drawbar_angle=alpha,
        rear_resistance_ratio=rho_r,
        front_resistance_ratio=rho_f,
    )
    v.broadcast(**shapes)
    return tractor, beta, alpha, rho_r, rho_f


class MomentArms(NamedTuple):
    """The moment arms of eqs 14.17--14.19 about point C (m; arrays broadcast).

    Attributes
    ----------
    L1 : float or ndarray
        Arm of ``R_f``: ``L + e_f - e_r``
    L2 : float or ndarray
        Arm of ``W_t``: ``(l - e_r) cos(beta) - (r_r + h) sin(beta)``
    y_r : float or ndarray
        Arm of ``P`` about C: ``(r_r - below) cos(alpha) + (behind + e_r) sin(alpha)``
    y_f : float or ndarray
        Arm of ``P`` about ``R_f``'s point: ``y_r + L1 sin(alpha)``
    """

    L1: object
    L2: object
    y_r: object
    y_f: object


def _moment_arms(tractor, beta, alpha, rho_r, rho_f):
    """:class:`MomentArms` for checked float arrays (slope, drawbar angle, ``TF_i/R_i``)."""
    t = tractor
    e_r, e_f = rho_r * t.r_r, rho_f * t.r_f
    sa = np.sin(alpha)
    L1 = t.wheelbase + e_f - e_r
    L2 = (t.cg_ahead - e_r) * np.cos(beta) - (t.r_r + t.cg_height) * np.sin(beta)
    y_r = (t.r_r - t.hitch.below) * np.cos(alpha) + (t.hitch.behind + e_r) * sa
    return MomentArms(L1, L2, y_r, y_r + L1 * sa)


def moment_arms(
    tractor, slope=0.0, drawbar_angle=0.0, rear_resistance_ratio=0.0, front_resistance_ratio=0.0
):
    """Moment arms ``L1``, ``L2``, ``y_r``, ``y_f`` about point C (eqs 14.17--14.19, Fig. 14.5).

    Parameters
    ----------
    tractor : Tractor
    slope, drawbar_angle : float or array, rad -- as in :func:`axle_reactions`
    rear_resistance_ratio, front_resistance_ratio : float or array in ``[0, 1)``
        ``rho_i = TF_i/R_i``, placing the reactions ``e_i = rho_i r_i`` ahead of the
        wheel centres

    Returns
    -------
    MomentArms
        m, floats or arrays broadcast over the arguments.

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> a = moment_arms(load_tractor(), drawbar_angle=np.radians(15), rear_resistance_ratio=0.0325)
    >>> round(a.L2, 4), round(a.y_f, 4)
    (1.1675, 1.4626)
    """
    tractor, beta, alpha, rho_r, rho_f = _inputs(
        tractor, slope, drawbar_angle, rear_resistance_ratio, front_resistance_ratio
    )
    arms = np.broadcast_arrays(*_moment_arms(tractor, beta, alpha, rho_r, rho_f))
    return MomentArms(*map(scalar_or_array, arms))


# ------------------------------------------------------------------ closed forms 14.15-14.19
@result
class AxleReactions(Result):
    """Axle reactions from the closed forms 14.17--14.19 (N; arms in m).

    Attributes
    ----------
    R_f, R_r : float or ndarray
        Front and rear normal reactions, N (NaN where ``status != "ok"``)
    transfer_front : float or ndarray
        ``P y_r / L1``, the drawbar-induced decrease of ``R_f``, N
    transfer_rear : float or ndarray
        ``P y_f / L1``, the drawbar-induced increase of ``R_r``, N
    L1, L2, y_r, y_f : float or ndarray
        Moment arms about point C (section 5 of EQUATIONS.md, :func:`moment_arms`), m
    P : float or ndarray
        Drawbar force ``drawbar_pull / cos(alpha)``, N
    status : str or ndarray of str
        ``"ok"``, ``"front_lift"`` (R_f < 0) or ``"rear_lift"`` (R_r < 0)
    drawbar_pull : float or ndarray
        (property) ``P cos(alpha)``, N, as asked

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from tractorlib import load_tractor
    >>> r = axle_reactions(load_tractor(), np.linspace(0, 160e3, 33), drawbar_angle=0.26)
    >>> art = r.plot()        # R_f and R_r against the pull; the front lift shaded
    >>> art[0].axes.get_xlabel(), art[-1].get_label()
    ('drawbar pull P cos(alpha) (kN)', 'front wheels lift (stability, eq. 14.21)')
    >>> plt.close("all")
    """

    _summary = ("status", "R_f", "R_r", "transfer_front", "P")
    _units = {k: "N" for k in ("R_f", "R_r", "transfer_front", "transfer_rear", "P")} | {
        k: "m" for k in ("L1", "L2", "y_r", "y_f")
    }

    R_f: object
    R_r: object
    transfer_front: object
    transfer_rear: object
    L1: object
    L2: object
    y_r: object
    y_f: object
    P: object
    status: object

    @property
    def drawbar_pull(self):
        """``P cos(alpha)``, N, with ``sin(alpha) = (y_f - y_r)/L1`` (the arms of 14.17)."""
        sin_a = np.clip((np.asarray(self.y_f) - self.y_r) / self.L1, -1.0, 1.0)
        return scalar_or_array(self.P * np.sqrt(1.0 - sin_a**2))

    def plot(self, x="drawbar_pull", y=("R_f", "R_r"), ax=None):
        """Reactions (kN) over a 1-D sweep, front-lift points as a shaded gap; see
        :func:`tractorlib.plotting.plot_statics_sweep` (a scalar result raises InputError)."""
        from .plotting import plot_statics_sweep

        return plot_statics_sweep(self, x=x, y=y, ax=ax)


def axle_reactions(
    tractor,
    drawbar_pull,
    slope=0.0,
    drawbar_angle=0.0,
    rear_resistance_ratio=0.0,
    front_resistance_ratio=0.0,
):
    """Axle reactions for given motion-resistance ratios (eqs 14.15--14.19).

    Parameters
    ----------
    tractor : Tractor
    drawbar_pull : float or array, N -- the drawbar pull ``P cos(alpha)``, >= 0
    slope : float or array, rad -- beta, positive uphill, ``|beta| < pi/4``
    drawbar_angle : float or array, rad -- alpha, positive when P points toward the
        ground, ``|alpha| <= pi/3``
    rear_resistance_ratio, front_resistance_ratio : float or array -- ``rho_i = TF_i/R_i``
        in ``[0, 1)``; they place the reactions ``e_i = rho_i r_i`` ahead of the wheel
        centres

    Returns
    -------
    AxleReactions
        Arrays broadcast over the arguments.

    Raises
    ------
    InputError
        for an argument outside its range.
    StabilityLimitError
        for scalar input when ``R_f < 0`` (front wheels lift). Array input reports
        ``status="front_lift"`` with NaN reactions at those points instead.

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> t = load_tractor()
    >>> r = axle_reactions(t, 30e3, drawbar_angle=np.radians(15), rear_resistance_ratio=0.0325)
    >>> round(r.R_f / 1e3, 3), round(r.R_r / 1e3, 3), r.status
    (34.952, 72.99, 'ok')
    >>> axle_reactions(t, [0.0, 200e3], drawbar_angle=np.radians(15)).status.tolist()
    ['ok', 'front_lift']
    """
    tractor = _tractor(tractor)
    pull = np.asarray(v.nonnegative("drawbar_pull", drawbar_pull, "N"), dtype=float)
    tractor, beta, alpha, rho_r, rho_f = _inputs(
        tractor,
        slope,
        drawbar_angle,
        rear_resistance_ratio,
        front_resistance_ratio,
        drawbar_pull=pull,
    )
    W = tractor.weight
    L1, L2, y_r, y_f = _moment_arms(tractor, beta, alpha, rho_r, rho_f)
    with np.errstate(over="ignore", invalid="ignore"):  # a pull of 1e308 N: inf reactions
        P = pull / np.cos(alpha)
        R_f = (W * L2 - P * y_r) / L1  # 14.18
        R_r = W * np.cos(beta) - W * L2 / L1 + P * y_f / L1  # 14.19
    R_f, R_r, L1, L2, y_r, y_f, P = np.broadcast_arrays(R_f, R_r, L1, L2, y_r, y_f, P)
    status = np.where(
        R_f < -_LIFT_TOL * W, "front_lift", np.where(R_r <= 0, "rear_lift", "ok")
    ).astype("<U10")
    # a pull so large that the reactions overflow is beyond any limit: the front lifts
    status = np.where(
        (status == "ok") & ~(np.isfinite(R_f) & np.isfinite(R_r)), "front_lift", status
    )
    bad = status != "ok"
    if bad.ndim == 0 and bad:
        vals = (R_f, R_r, P * y_r / L1, P * y_f / L1, L1, L2, y_r, y_f, P)
        AxleReactions(*map(scalar_or_array, vals), str(status)).raise_for_status()
    R_f = np.where(bad, np.nan, np.maximum(R_f, 0.0))
    R_r = np.where(bad, np.nan, R_r)
    vals = (R_f, R_r, P * y_r / L1, P * y_f / L1, L1, L2, y_r, y_f, P)
    return AxleReactions(*map(scalar_or_array, vals), _status(status))


@result
class StabilityLimit(Result):
    """Stability-limited drawbar force, eq. 14.21.

    Attributes
    ----------
    pull : float or ndarray
        ``P_s cos(alpha)``, the drawbar pull that makes ``R_f = 0``, N
    P_s : float or ndarray
        The drawbar force itself, N
    status : str or ndarray of str
        ``"ok"``; ``"front_lift"`` where the front axle is unloaded even with no pull
        (``L2 <= 0``; then both values are NaN). Where the pull never unloads the front
        axle (``y_r <= 0``) the values are ``inf`` with status ``"ok"``.
    """

    _unbounded = ("pull", "P_s")  # inf: never reached (see above)
    _summary = ("status", "pull", "P_s")
    _units = {"pull": "N", "P_s": "N"}

    pull: object
    P_s: object
    status: object

    def plot(self, x, y=("pull",), ax=None):
        """The limit (kN) over a 1-D sweep named by ``x``, e.g. ``("slope", slopes)``; see
        :func:`tractorlib.plotting.plot_statics_sweep`."""
        from .plotting import plot_statics_sweep

        return plot_statics_sweep(self, x=x, y=y, ax=ax)


def stability_limited_pull(
    tractor, slope=0.0, drawbar_angle=0.0, rear_resistance_ratio=0.0, front_resistance_ratio=0.0
):
    """Drawbar pull at which the front wheels just lift, ``P_s cos(alpha)`` (eq. 14.21).

    ``P_s = W_t L2 / y_r`` with the arms of :func:`moment_arms`. The front ratio does
    not enter (``R_f = 0``); it is accepted for symmetry and validated.

    Parameters
    ----------
    tractor : Tractor
    slope, drawbar_angle : float or array, rad -- as in :func:`axle_reactions`
    rear_resistance_ratio, front_resistance_ratio : float or array in ``[0, 1)``

    Returns
    -------
    StabilityLimit

    Examples
    --------
    Problem 14.4(a) (``e_r = 0.0325 r_r``, alpha = 15 deg):

    >>> from tractorlib import load_tractor
    >>> s = stability_limited_pull(load_tractor(), drawbar_angle=np.radians(15),
    ...                            rear_resistance_ratio=0.0325)
    >>> round(s.pull / 1e3, 3)
    144.855
    """
    tractor, beta, alpha, rho_r, rho_f = _inputs(
        tractor, slope, drawbar_angle, rear_resistance_ratio, front_resistance_ratio
    )
    _, L2, y_r, _ = _moment_arms(tractor, beta, alpha, rho_r, 0.0)
    L2, y_r, ca, _ = np.broadcast_arrays(L2, y_r, np.cos(alpha), rho_f)
    with np.errstate(divide="ignore", invalid="ignore"):
        P_s = np.where(y_r > 0, tractor.weight * L2 / np.where(y_r > 0, y_r, 1.0), np.inf)
    status = np.where(L2 <= 0, "front_lift", "ok").astype("<U10")
    P_s = np.where(L2 <= 0, np.nan, P_s)
    res = StabilityLimit(scalar_or_array(P_s * ca), scalar_or_array(P_s), _status(status))
    if status.ndim == 0 and status != "ok":
        res.raise_for_status()
    return res


# ------------------------------------------------------------------ simple traction check
@result
class TractionCheck(Result):
    """The traction test of problems 14.4(b) and 14.5(b) (rear drive, fixed ``TF_r/R_r``).

    Attributes
    ----------
    R_f, R_r : float or ndarray
        Reactions from the closed form, N
    F_r : float or ndarray
        Gross traction needed, ``P cos(alpha) + W sin(beta) + TF_f + TF_r``, N
    mu_required : float or ndarray
        ``F_r / R_r``
    Bn_r : float or ndarray
        Mobility number of one rear tyre
    mu_max : float or ndarray
        Largest gross traction ratio (eq. 14.22, ``s -> infinity``)
    sufficient : bool or ndarray of bool
        ``mu0 <= mu_required < mu_max`` with a slip below 1: the rear tyres develop it
        while driving (False where the wheels would have to brake, or spin)
    slip : float or ndarray
        Slip that develops ``mu_required`` (NaN where ``status != "ok"``)
    status : str or ndarray of str
        ``"ok"``, ``"traction"``, ``"braking"`` where ``mu_required`` is below ``mu0``
        (the ratio at zero slip; negative on a downhill without pull: the wheels would
        have to hold the tractor back), or ``"deflection"`` where the rear tyres would
        deflect to their section height under ``R_r``
    """

    _summary = ("status", "mu_required", "mu_max", "slip", "R_r")
    _units = {"R_f": "N", "R_r": "N", "F_r": "N"}

    R_f: object
    R_r: object
    F_r: object
    mu_required: object
    Bn_r: object
    mu_max: object
    sufficient: object
    slip: object
    status: object


def traction_check(
    tractor,
    drawbar_pull,
    slope=0.0,
    drawbar_angle=0.0,
    cone_index=1750e3,
    rear_resistance_ratio=0.0325,
    front_resistance_ratio=0.0,
):
    """Is the rear-wheel traction sufficient for a pull? (problems 14.4(b), 14.5(b)).

    Reactions from the closed form 14.18--14.19 with the given resistance ratios; the
    rear tyres must supply ``F_r = P cos(alpha) + W_t sin(beta) + TF_f + TF_r``; the
    required ``mu_g = F_r/R_r`` is compared with ``mu_max`` of eq. 14.22 and, where it is
    below, inverted for the slip; below ``mu0`` (the ratio at zero slip) the drive wheels
    would have to brake (status ``"braking"``). Unlike :func:`axle_reactions`, a pull at or beyond the
    stability limit is accepted (``R_f`` is then reported as 0: the rear carries
    everything), because the book applies the test exactly at ``R_f = 0``.

    Parameters
    ----------
    tractor : Tractor
    drawbar_pull : float or array, N -- ``P cos(alpha)``, >= 0
    slope, drawbar_angle : float or array, rad -- as in :func:`axle_reactions`
    cone_index : float or array, Pa -- soil under the rear tyres
    rear_resistance_ratio, front_resistance_ratio : float or array in ``[0, 1)``
        Fixed ``TF_i/R_i``; by default the book's 0.0325 at the rear and 0 at the front

    Returns
    -------
    TractionCheck

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> t = load_tractor()
    >>> c = traction_check(t, 144.855e3, drawbar_angle=np.radians(15), cone_index=1750e3)
    >>> round(c.mu_required, 3), round(c.mu_max, 3), c.sufficient
    (1.077, 0.909, False)
    >>> c = traction_check(t, 0.0, slope=np.radians(-10))   # downhill, no pull
    >>> round(c.mu_required, 3), c.sufficient, c.status
    (-0.33, False, 'braking')
    """
    tractor = _tractor(tractor)
    pull = np.asarray(v.nonnegative("drawbar_pull", drawbar_pull, "N"), dtype=float)
    ci = np.asarray(v.positive("cone_index", cone_index, "Pa"), dtype=float)
    t, beta, alpha, rho_r, rho_f = _inputs(
        tractor,
        slope,
        drawbar_angle,
        rear_resistance_ratio,
        front_resistance_ratio,
        drawbar_pull=pull,
        cone_index=ci,
    )
    with np.errstate(over="ignore", invalid="ignore", divide="ignore", under="ignore"):
        # absurd pulls and soils (1e300 N, 1e-300 Pa) overflow in the tyre relations:
        # the statuses below say so ("traction" or "deflection"), no number is passed off
        return _traction_check(t, pull, beta, alpha, ci, rho_r, rho_f)


def _traction_check(t, pull, beta, alpha, ci, rho_r, rho_f):
    W = t.weight
    L1, L2, y_r, _ = _moment_arms(t, beta, alpha, rho_r, rho_f)
    P = pull / np.cos(alpha)
    R_f = np.maximum((W * L2 - P * y_r) / L1, 0.0)
    R_r = W * np.cos(beta) + P * np.sin(alpha) - R_f
    F_r = pull + W * np.sin(beta) + rho_f * R_f + rho_r * R_r
    mu_req = F_r / R_r
    rear = AxleTires(t.rear, ci)
    f = rear._forces(R_r, 0.0)
    bottomed = f.deflection >= rear.section_height
    braking = mu_req < rear.coefficients.mu0
    sufficient = (mu_req < f.mu_max) & ~braking
    usable = sufficient & ~bottomed
    with np.errstate(divide="ignore", invalid="ignore"):
        mu = np.where(usable, mu_req, rear.coefficients.mu0)
        slip = np.where(
            usable, _slip_for(rear.coefficients, f.mu_max - rear.coefficients.mu0, mu), np.nan
        )
    # a ratio within rounding of mu_max needs a slip of 1 or more: the wheels would spin
    # (the 14.20 solver's slips are below 1), so that is no traction either
    spin = usable & ~(slip < 1.0)
    if np.any(spin):
        sufficient = sufficient & ~spin
        slip = np.where(spin, np.nan, slip)
    status = np.where(
        bottomed,
        "deflection",
        np.where(braking, "braking", np.where(sufficient, "ok", "traction")),
    ).astype("<U10")
    # a required ratio that is not a number (a pull of 1e308 N) is no traction either
    status = np.where((status == "ok") & ~np.isfinite(slip), "traction", status)
    vals = (R_f, R_r, F_r, mu_req, f.Bn, f.mu_max, sufficient, slip)
    return TractionCheck(*map(scalar_or_array, vals), _status(status))
