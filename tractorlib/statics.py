"""Static force analysis and the steady operating point (sections 14.4--14.5).

Three levels of model, each a pure function of a :class:`~tractorlib.tractor.Tractor`:

* :func:`axle_reactions` -- the closed forms 14.15--14.19 for *given* motion-resistance
  ratios ``rho_i = TF_i/R_i`` (so that ``e_i = rho_i r_i``), and
  :func:`stability_limited_pull` -- eq. 14.21, the pull that just unloads the front axle.
* :func:`solve_forces` -- the simultaneous solution of eq. 14.20 (13 equations in 14
  unknowns, closed by the front/rear travel-speed relation for 4WD, or by ``s_f = 0``,
  ``F_f = 0`` for a towed front axle) with the Brixius single-tyre relations of
  :mod:`tractorlib.traction` and each tyre's load--deflection law.
* :func:`operating_point` -- the force solution plus the drive line (eqs 14.23--14.25):
  engine torque needed, engine speed on the full-throttle curve, axle and travel speeds,
  powers and efficiencies. :func:`max_drawbar_pull` reports the stability, traction and
  power limits and which one governs; :func:`traction_check` is the simple traction test
  of problems 14.4(b) and 14.5(b).

Sign conventions are those of ``EQUATIONS.md`` section 0: ``slope`` (beta) is positive
uphill, ``drawbar_angle`` (alpha) is positive when the drawbar force points toward the
ground, ``drawbar_pull`` is the book's drawbar pull ``P cos(alpha)`` (N).

How the simultaneous solution is computed
-----------------------------------------
The 14 unknowns reduce to two, the front reaction ``R_f`` and the rear slip ``s_r``: every
other unknown follows explicitly (``R_r`` from the vertical balance, the tyre loads, the
deflections, the mobility numbers, ``TF_i``, ``F_i`` and ``s_f`` from the speed relation).
Two residuals remain -- the moment balance about the ground point below the rear-axle
centre (the 4WD force system of eq. 14.20: reactions and motion resistances through the
wheel centres, gross traction at the ground) and the horizontal balance. They are solved
by Newton's method with an analytic Jacobian, **all points of an array at once**. Slip is
kept in ``[s_lo, 1)`` where ``s_lo`` makes every slip non-negative. A point whose Newton
iteration does not settle on the physical (lower) branch of the net-traction curve is
re-solved by a bracketed search on that branch (golden section for the peak of net
thrust over slip, then Newton kept inside the bracket by bisection), which also decides
whether a solution exists at all. Accepted points satisfy every balance to ~1e-15 of the
weight.

Failed points
-------------
Vectorised results carry a ``status`` array of words:

``"ok"``
    a valid operating point;
``"front_lift"``
    the balance needs ``R_f < 0``: the pull is above the stability limit (eq. 14.21);
``"rear_lift"``
    the balance needs ``R_r <= 0`` (forward overturn, e.g. steep downhill);
``"traction"``
    no slip in ``[0, 1)`` lets the tyres develop the thrust needed (eq. 14.22);
``"braking"``
    the thrust needed is below what the tyres give at zero slip (e.g. downhill with a
    small pull): the drive wheels would have to brake, outside this driving model;
``"torque"``
    (operating point only) the engine torque needed exceeds the full-throttle maximum.

A point where no slip balances the forces is ``"traction"`` even if the front would
also lift; ``"front_lift"`` means a balance exists but needs a negative front reaction.

Every field that a failed point cannot have is ``NaN`` **only** at points whose status
says why; for scalar input :meth:`ForceSolution.raise_for_status` raises the matching
:class:`~tractorlib.errors.PhysicalLimitError` subclass.

Examples
--------
>>> from tractorlib import load_tractor
>>> from tractorlib.statics import operating_point
>>> t = load_tractor()
>>> op = operating_point(t, 30e3, gear=7, drawbar_angle=np.radians(15), cone_index=1750e3)
>>> op.status, round(op.R_f / 1e3, 3), round(op.s_r, 3), round(op.travel_speed, 3)
('ok', 34.178, 0.074, 1.977)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import _validate as v
from .errors import (
    EngineTorqueLimitError,
    InputError,
    PhysicalLimitError,
    StabilityLimitError,
    TractionLimitError,
)
from .traction import PowerLawDeflection

__all__ = [
    "AxleReactions",
    "axle_reactions",
    "StabilityLimit",
    "stability_limited_pull",
    "ForceSolution",
    "solve_forces",
    "OperatingPoint",
    "operating_point",
    "TractionCheck",
    "traction_check",
    "DrawbarPullLimits",
    "max_drawbar_pull",
    "BrakingRequiredError",
    "RearLiftError",
    "STATUS_ERRORS",
    "SLOPE_LIMIT",
    "DRAWBAR_ANGLE_LIMIT",
]

#: Valid slopes are ``-SLOPE_LIMIT < slope < SLOPE_LIMIT`` (45 deg), rad.
SLOPE_LIMIT = math.pi / 4
#: Valid drawbar angles are ``-DRAWBAR_ANGLE_LIMIT <= drawbar_angle <= DRAWBAR_ANGLE_LIMIT`` (60 deg), rad.
DRAWBAR_ANGLE_LIMIT = math.pi / 3
#: ``R_f`` down to ``-_LIFT_TOL * W_t`` counts as zero (rounding at the exact stability limit).
_LIFT_TOL = 1e-9


class BrakingRequiredError(PhysicalLimitError):
    """The drive wheels would have to brake (negative slip): outside the driving model."""

    status = "braking"


class RearLiftError(StabilityLimitError):
    """The rear axle would be unloaded (R_r <= 0): forward overturn."""

    status = "rear_lift"


#: status word -> exception raised for a scalar result with that status
STATUS_ERRORS = {
    "front_lift": StabilityLimitError,
    "rear_lift": RearLiftError,
    "traction": TractionLimitError,
    "torque": EngineTorqueLimitError,
    "braking": BrakingRequiredError,
}


# ----------------------------------------------------------------------------- helpers
def _out(x):
    """0-d arrays become floats, others stay arrays."""
    a = np.asarray(x)
    if a.ndim == 0:
        return a.item()
    return a


class _Result:
    """Mixin for result dataclasses that carry a ``status``."""

    @property
    def ok(self):
        """True (or a boolean array) where the status is ``"ok"``."""
        st = np.asarray(self.status)
        return bool(st == "ok") if st.ndim == 0 else st == "ok"

    def raise_for_status(self):
        """Raise the :class:`~tractorlib.errors.PhysicalLimitError` subclass matching the
        (first) failed point; return ``self`` if every point is ``"ok"``."""
        st = np.atleast_1d(np.asarray(self.status))
        bad = np.flatnonzero(st != "ok")
        if bad.size == 0:
            return self
        k = int(bad[0])
        word = str(st[k])
        where = "" if np.ndim(self.status) == 0 else f" (point {k} of {st.size})"
        raise STATUS_ERRORS.get(word, PhysicalLimitError)(self._explain(word) + where)

    def _explain(self, word):
        return {
            "front_lift": "the front wheels would lift (R_f < 0): the pull exceeds the "
            "stability limit of eq. 14.21",
            "rear_lift": "the rear axle would be unloaded (R_r <= 0)",
            "traction": "the tyres cannot develop the tractive force needed at any slip "
            "below 1 (eq. 14.22)",
            "braking": "the drive wheels would have to brake (thrust needed below the "
            "zero-slip value)",
            "torque": "the engine torque needed exceeds the full-throttle maximum (eq. 14.23)",
        }.get(word, word)


def _angles(slope, drawbar_angle):
    beta = v.in_range("slope", slope, -SLOPE_LIMIT, SLOPE_LIMIT, "rad", lo_open=True, hi_open=True)
    alpha = v.in_range(
        "drawbar_angle", drawbar_angle, -DRAWBAR_ANGLE_LIMIT, DRAWBAR_ANGLE_LIMIT, "rad"
    )
    return np.asarray(beta, dtype=float), np.asarray(alpha, dtype=float)


def _ratio(name, value):
    return np.asarray(v.in_range(name, value, 0.0, 1.0, hi_open=True), dtype=float)


# ------------------------------------------------------------------- closed forms 14.15-14.21
@dataclass(frozen=True)
class AxleReactions(_Result):
    """Axle reactions from the closed forms 14.17--14.19 (N; arms in m).

    Fields
    ------
    R_f, R_r : float or ndarray
        Front and rear normal reactions, N (NaN where ``status != "ok"``)
    transfer_front : float or ndarray
        ``P y_r / L1``, the drawbar-induced decrease of ``R_f``, N
    transfer_rear : float or ndarray
        ``P y_f / L1``, the drawbar-induced increase of ``R_r``, N
    L1, L2, y_r, y_f : float or ndarray
        Moment arms about point C (section 5 of EQUATIONS.md), m
    P : float or ndarray
        Drawbar force ``drawbar_pull / cos(alpha)``, N
    status : str or ndarray of str
        ``"ok"``, ``"front_lift"`` (R_f < 0) or ``"rear_lift"`` (R_r < 0)
    """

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
    pull = np.asarray(v.nonnegative("drawbar_pull", drawbar_pull, "N"), dtype=float)
    beta, alpha = _angles(slope, drawbar_angle)
    rho_r = _ratio("rear_resistance_ratio", rear_resistance_ratio)
    rho_f = _ratio("front_resistance_ratio", front_resistance_ratio)
    t = tractor
    W, l, h, L = t.weight, t.cg_ahead, t.cg_height, t.wheelbase
    rr, rf = t.r_r, t.r_f
    behind, below = t.hitch.behind, t.hitch.below
    e_r, e_f = rho_r * rr, rho_f * rf
    ca, sa, cb, sb = np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta)
    P = pull / ca
    L1 = L + e_f - e_r  # arm of R_f about C
    L2 = (l - e_r) * cb - (rr + h) * sb  # arm of W_t about C
    y_r = (rr - below) * ca + (behind + e_r) * sa  # arm of P about C
    y_f = y_r + L1 * sa  # arm of P about R_f's point
    R_f = (W * L2 - P * y_r) / L1  # 14.18
    R_r = W * cb - W * L2 / L1 + P * y_f / L1  # 14.19
    R_f, R_r, L1, L2, y_r, y_f, P = np.broadcast_arrays(R_f, R_r, L1, L2, y_r, y_f, P)
    status = np.where(
        R_f < -_LIFT_TOL * W, "front_lift", np.where(R_r <= 0, "rear_lift", "ok")
    ).astype("<U10")
    bad = status != "ok"
    if bad.ndim == 0 and bad:
        res = AxleReactions(
            *(_out(x) for x in (R_f, R_r, P * y_r / L1, P * y_f / L1, L1, L2, y_r, y_f, P)),
            str(status),
        )
        res.raise_for_status()
    R_f = np.where(bad, np.nan, np.maximum(R_f, 0.0))
    R_r = np.where(bad, np.nan, R_r)
    return AxleReactions(
        _out(R_f),
        _out(R_r),
        _out(P * y_r / L1),
        _out(P * y_f / L1),
        _out(L1),
        _out(L2),
        _out(y_r),
        _out(y_f),
        _out(P),
        str(status) if status.ndim == 0 else status,
    )


@dataclass(frozen=True)
class StabilityLimit(_Result):
    """Stability-limited drawbar force, eq. 14.21.

    Fields
    ------
    pull : float or ndarray
        ``P_s cos(alpha)``, the drawbar pull that makes ``R_f = 0``, N
    P_s : float or ndarray
        The drawbar force itself, N
    status : str or ndarray of str
        ``"ok"``; ``"front_lift"`` where the front axle is unloaded even with no pull
        (``L2 <= 0``; then both values are NaN). Where the pull never unloads the front
        axle (``y_r <= 0``) the values are ``inf`` with status ``"ok"``.
    """

    pull: object
    P_s: object
    status: object


def stability_limited_pull(
    tractor, slope=0.0, drawbar_angle=0.0, rear_resistance_ratio=0.0, front_resistance_ratio=0.0
):
    """Drawbar pull at which the front wheels just lift, ``P_s cos(alpha)`` (eq. 14.21).

    ``P_s = W_t L2 / y_r`` with the arms of :func:`axle_reactions`. The front ratio does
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
    beta, alpha = _angles(slope, drawbar_angle)
    rho_r = _ratio("rear_resistance_ratio", rear_resistance_ratio)
    _ratio("front_resistance_ratio", front_resistance_ratio)
    t = tractor
    e_r = rho_r * t.r_r
    ca, sa = np.cos(alpha), np.sin(alpha)
    L2 = (t.cg_ahead - e_r) * np.cos(beta) - (t.r_r + t.cg_height) * np.sin(beta)
    y_r = (t.r_r - t.hitch.below) * ca + (t.hitch.behind + e_r) * sa
    L2, y_r, ca = np.broadcast_arrays(L2, y_r, ca)
    with np.errstate(divide="ignore", invalid="ignore"):
        P_s = np.where(y_r > 0, t.weight * L2 / np.where(y_r > 0, y_r, 1.0), np.inf)
    status = np.where(L2 <= 0, "front_lift", "ok").astype("<U10")
    P_s = np.where(L2 <= 0, np.nan, P_s)
    res = StabilityLimit(_out(P_s * ca), _out(P_s), str(status) if status.ndim == 0 else status)
    if status.ndim == 0 and status != "ok":
        res.raise_for_status()
    return res


# --------------------------------------------------------------- tyre model (vectorised)
class _Tyre:
    """Per-axle constants of the single-tyre Brixius relations, precomputed once."""

    __slots__ = ("n", "bd", "five_h", "co", "law_c", "law_k", "tire", "r")

    def __init__(self, axle, radius):
        tire = axle.tire
        self.tire = tire
        self.n = float(axle.tires)
        b, d = tire.section_width, tire.overall_diameter
        self.bd = b * d / (1.0 + 3.0 * b / d)
        self.five_h = 5.0 / tire.section_height
        self.co = tire.coefficients
        self.r = radius
        law = tire.deflection_law
        if type(law) is PowerLawDeflection:  # analytic fast path, same law as tire.deflection
            self.law_k = law.exponent
            self.law_c = law.reference_deflection / law.reference_load**law.exponent
        else:  # any other law: through tire.deflection
            self.law_k = None
            self.law_c = None

    def deflect(self, W):
        """Deflection (m) and d(delta)/dW (m/N) of one tyre at loads W > 0 (N)."""
        if self.law_k is not None:
            d = self.law_c * W**self.law_k
            return d, self.law_k * d / W
        step = 1e-6 * W
        d = np.asarray(self.tire.deflection(W), dtype=float)
        dd = (
            np.asarray(self.tire.deflection(W + step)) - np.asarray(self.tire.deflection(W - step))
        ) / (2 * step)
        return d, dd

    def forces(self, R, s, ci, rho_fixed=None):
        """Axle forces and their derivatives at axle load R (N) and slip s.

        Returns F, TF, dF/dR, dF/ds, dTF/dR, dTF/ds, Bn, mu_max. Where R <= 0 the axle
        is off the ground: forces, derivatives and mu_max are 0 and Bn is inf.
        """
        co = self.co
        on = R > 0
        all_on = bool(np.all(on))
        W = (R if all_on else np.where(on, R, self.n)) / self.n
        d, dd = self.deflect(W)
        q = ci * self.bd * (1.0 + self.five_h * d)  # Bn = q / W
        dq = ci * self.bd * self.five_h * dd
        Bn = q / W
        dBn = (dq * W - q) / (W * W)  # dBn/dW
        E = np.exp(-co.k * Bn)
        A = co.a * (1.0 - E)
        es = np.exp(-co.c * s)
        S = 1.0 - es
        mu = A * S + co.mu0
        dmu_W = co.a * co.k * E * dBn * S
        dmu_s = A * co.c * es
        if rho_fixed is None:
            u = 1.0 / Bn
            ru = np.sqrt(u)
            rho = co.rho1 * u + co.rho0 + co.rho2 * s * ru
            drho_W = -(co.rho1 * u * u + 0.5 * co.rho2 * s * ru * u) * dBn
            drho_s = co.rho2 * ru
        else:
            rho, drho_W, drho_s = rho_fixed, 0.0, 0.0
        mu_max = A + co.mu0
        if all_on:
            return (
                mu * R,
                rho * R,
                mu + W * dmu_W,
                R * dmu_s,
                rho + W * drho_W,
                R * drho_s,
                Bn,
                mu_max,
            )
        Rp = np.where(on, R, 0.0)
        F = mu * Rp
        TF = rho * Rp
        dF_R = np.where(on, mu + W * dmu_W, 0.0)
        dF_s = Rp * dmu_s
        dTF_R = np.where(on, rho + W * drho_W, 0.0)
        dTF_s = Rp * drho_s
        Bn = np.where(on, Bn, np.inf)
        mu_max = np.where(on, mu_max, 0.0)
        return F, TF, dF_R, dF_s, dTF_R, dTF_s, Bn, mu_max


class _System:
    """The reduced equations of 14.20 in the unknowns (R_f, s_r) for broadcast inputs."""

    def __init__(self, tractor, pull, beta, alpha, ci_r, ci_f, rho_r, rho_f, four_wd, ratio):
        t = tractor
        self.front = _Tyre(t.front, t.r_f)
        self.rear = _Tyre(t.rear, t.r_r)
        W, l, h, L = t.weight, t.cg_ahead, t.cg_height, t.wheelbase
        rr, rf = t.r_r, t.r_f
        ca, sa, cb, sb = np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta)
        self.W, self.L, self.rr, self.rf = W, L, rr, rf
        self.tan_a = sa / ca
        self.cos_a = ca
        self._Wcb = W * cb
        self._Mw = W * l * cb - W * sb * (rr + h)  # moment of W_t about C'
        self._Xw = W * sb
        self._arm_pull = (rr - t.hitch.below) + self.tan_a * t.hitch.behind  # -dM0/d(pull)
        self.ci_r, self.ci_f = ci_r, ci_f
        self.rho_r, self.rho_f = rho_r, rho_f
        self.four_wd = four_wd
        # 4WD speed relation: s_f = 1 - k (1 - s_r), k = G_f r_r / (G_r r_f); both slips >= 0
        self.k = ratio * rr / rf if four_wd else 0.0
        self.s_lo = max(0.0, 1.0 - 1.0 / self.k) if four_wd else 0.0
        self.s_hi = 1.0 - 1e-9
        self.set_pull(pull)

    def set_pull(self, pull):
        """Set the drawbar pull P cos(alpha) (N): updates N = R_f + R_r, the moment M0 of
        W_t and P about the ground point below the rear-axle centre, and the thrust X0."""
        self.pull = pull
        self.P = pull / self.cos_a
        self.N = self._Wcb + pull * self.tan_a  # 14.15
        self.M0 = self._Mw - pull * self._arm_pull
        self.X0 = self._Xw + pull
        self.shape = np.broadcast(
            self.N, self.M0, self.X0, self.ci_r, self.ci_f, self.rho_r, self.rho_f
        ).shape

    def slip_front(self, s_r):
        if self.four_wd:
            return 1.0 - self.k * (1.0 - s_r)
        return np.zeros_like(s_r)

    def evaluate(self, R_f, s_r, idx=None):
        """Residuals (g, h), Jacobian and the axle quantities at (R_f, s_r)."""
        take = (
            (lambda a: a if np.ndim(a) == 0 else np.broadcast_to(a, self.shape).reshape(-1)[idx])
            if idx is not None
            else (lambda a: a)
        )
        N, M0, X0 = take(self.N), take(self.M0), take(self.X0)
        rho_f = None if self.rho_f is None else take(self.rho_f)
        rho_r = None if self.rho_r is None else take(self.rho_r)
        s_f = self.slip_front(s_r)
        R_r = N - R_f
        fr = self.rear.forces(R_r, s_r, take(self.ci_r), rho_r)
        ff = self.front.forces(R_f, s_f, take(self.ci_f), rho_f)
        F_r, TF_r, dFr_R, dFr_s, dTFr_R, dTFr_s = fr[:6]
        F_f, TF_f, dFf_R, dFf_s, dTFf_R, dTFf_s = ff[:6]
        if not self.four_wd:  # towed front: no gross traction
            F_f = dFf_R = dFf_s = 0.0
        k = self.k
        g = R_f * self.L + TF_f * self.rf + TF_r * self.rr - M0
        h = F_f + F_r - TF_f - TF_r - X0
        g_x = self.L + self.rf * dTFf_R - self.rr * dTFr_R
        g_y = self.rf * dTFf_s * k + self.rr * dTFr_s
        h_x = (dFf_R - dTFf_R) - (dFr_R - dTFr_R)
        h_y = (dFf_s - dTFf_s) * k + (dFr_s - dTFr_s)
        return dict(
            g=g,
            h=h,
            g_x=g_x,
            g_y=g_y,
            h_x=h_x,
            h_y=h_y,
            R_r=R_r,
            s_f=s_f,
            dTFr_R=dTFr_R,
            dnet_r_R=dFr_R - dTFr_R,
            F_f=F_f + 0.0 * R_f,
            F_r=F_r,
            TF_f=TF_f,
            TF_r=TF_r,
            Bn_f=ff[6],
            Bn_r=fr[6],
            mu_max_f=ff[7],
            mu_max_r=fr[7],
        )

    # -- Newton on (R_f, s_r), all points at once --
    def newton(self, R_f, s_r, iters=40):
        tolR = 1e-13 * self.W
        n_conv, stalled = -1, 0
        for it in range(iters):
            e = self.evaluate(R_f, s_r)
            det = e["g_x"] * e["h_y"] - e["g_y"] * e["h_x"]
            with np.errstate(divide="ignore", invalid="ignore"):
                dR = (e["g"] * e["h_y"] - e["g_y"] * e["h"]) / det
                ds = (e["g_x"] * e["h"] - e["h_x"] * e["g"]) / det
            dR = np.where(np.isfinite(dR), dR, 0.0)
            ds = np.where(np.isfinite(ds), np.clip(ds, -0.25, 0.25), 0.25)
            R_f = R_f - dR
            s_new = np.clip(s_r - ds, self.s_lo, self.s_hi)
            step = np.abs(s_new - s_r)
            s_r = s_new
            conv = (np.abs(dR) <= tolR) & (step <= 1e-13)
            if np.all(conv):
                break
            # points that have not converged once the rest have (quadratically) are left
            # to the bracketed fallback, which decides whether a solution exists at all
            count = int(np.count_nonzero(conv))
            stalled = stalled + 1 if count == n_conv else 0
            n_conv = count
            if it >= 10 and stalled >= 3:
                break
        return R_f, s_r, self.evaluate(R_f, s_r)

    # -- bracketed fallback on the lower branch for a subset of points --
    def _balance(self, s_r, idx, R_f):
        """R_f satisfying the moment balance at fixed s_r (inner Newton, warm start);
        returns R_f and the evaluation there."""
        tol = 1e-12 * self.W * self.L
        for _ in range(30):
            e = self.evaluate(R_f, s_r, idx)
            if np.all(np.abs(e["g"]) <= tol):
                break
            R_f = R_f - e["g"] / e["g_x"]
        return R_f, e

    @staticmethod
    def _slope(e):
        """d(net thrust)/d(s_r) along the moment balance."""
        return e["h_y"] - e["h_x"] * e["g_y"] / e["g_x"]

    def robust(self, idx, R0):
        """Bracketed solution on the physical (lower) branch for the points ``idx``.

        1. locate the slip of peak net thrust on [s_lo, s_hi] (the moment balance solved
           at every trial slip) as the root of d(thrust)/d(slip), by the Illinois variant
           of regula falsi (superlinear, always bracketed); a point whose thrust already
           meets the demand at a trial slip is settled there (the root lies below it).
           No root if the peak is below the demand ("traction"), none needed if the
           thrust at s_lo already exceeds it ("braking");
        2. Newton from the left on [s_lo, s_peak] (net thrust is concave in slip there),
           kept inside the bracket by bisection.
        Returns R_f, s_r and a status per point.
        """
        n = idx.size
        lo = np.full(n, self.s_lo)
        hi = np.full(n, self.s_hi)
        R_lo, e_lo = self._balance(lo, idx, R0.copy())
        h_lo = e_lo["h"]
        R_hi, e_hi = self._balance(hi, idx, R_lo.copy())
        fa, fb = self._slope(e_lo), self._slope(e_hi)
        a, b = lo.copy(), hi.copy()
        # where the thrust is monotone on the whole range, the peak is at an end
        s_pk = np.where(fa <= 0, lo, hi)
        h_pk = np.where(fa <= 0, h_lo, e_hi["h"])
        R_pk = np.where(fa <= 0, R_lo, R_hi)
        feasible = (h_lo < 0) & (e_hi["h"] >= 0)  # demand met below s_hi: bracket known
        s_top = np.where(feasible, hi, s_pk)  # upper end of the Newton bracket
        active = (fa > 0) & (fb < 0) & (h_lo < 0) & ~feasible
        side = np.zeros(n, dtype=int)  # Illinois: which end was kept last
        R = 0.5 * (R_lo + R_hi)
        s_prev = np.full(n, np.inf)
        for it in range(80):
            if not active.any():
                break
            with np.errstate(divide="ignore", invalid="ignore"):
                s = (a * fb - b * fa) / (fb - fa)
            # three bisections first: the slope is nearly flat near full slip, where a
            # secant step alone would crawl
            ok_step = np.isfinite(s) & (s > a) & (s < b) & (it >= 3)
            s = np.where(ok_step, s, 0.5 * (a + b))
            s = np.where(active, s, s_pk)
            R, e = self._balance(s, idx, np.where(active, R, R_pk))
            fs, hs = self._slope(e), e["h"]
            met = active & (hs >= 0)  # demand met: settle here
            s_top = np.where(met, s, s_top)
            feasible |= met
            act = active & ~met
            right = act & (fs > 0)  # peak lies right of s
            left = act & (fs <= 0)
            fb = np.where(right & (side == 1), 0.5 * fb, fb)
            fa = np.where(left & (side == -1), 0.5 * fa, fa)
            a, fa = np.where(right, s, a), np.where(right, fs, fa)
            b, fb = np.where(left, s, b), np.where(left, fs, fb)
            side = np.where(right, 1, np.where(left, -1, side))
            s_pk = np.where(act, s, s_pk)
            h_pk = np.where(act, hs, h_pk)
            R_pk = np.where(act, R, R_pk)
            # the peak slip only classifies the point and bounds the root: 1e-8 is ample
            done = act & ((b - a <= 1e-8) | (np.abs(s - s_prev) <= 1e-8))
            s_prev = s
            active = act & ~done
        s_top = np.where(feasible, s_top, s_pk)
        status = np.where(
            h_lo > 0, "braking", np.where(feasible | (h_pk >= 0), "ok", "traction")
        ).astype("<U10")
        s_pk = s_top
        # Newton from the left inside [a, b] = [s_lo, s_peak]
        a, b = lo.copy(), s_pk.copy()
        s, R, e = lo.copy(), R_lo.copy(), e_lo
        for _ in range(60):
            h = e["h"]
            a = np.where(h < 0, s, a)
            b = np.where(h < 0, b, s)
            with np.errstate(divide="ignore", invalid="ignore"):
                s_new = s - h / self._slope(e)
            inside = np.isfinite(s_new) & (s_new > a) & (s_new < b)
            s_new = np.where(inside, s_new, 0.5 * (a + b))
            done = np.abs(s_new - s) <= 1e-14
            s = s_new
            R, e = self._balance(s, idx, R)
            if np.all(done | (status != "ok")):
                break
        return R, s, status


@dataclass(frozen=True)
class ForceSolution(_Result):
    """Simultaneous solution of eq. 14.20 (forces in N, per axle).

    Fields
    ------
    R_f, R_r : float or ndarray
        Normal reactions (axle totals), N
    TF_f, TF_r : float or ndarray
        Motion resistances, N
    F_f, F_r : float or ndarray
        Gross tractive forces, N (``F_f = 0`` for a towed front axle)
    s_f, s_r : float or ndarray
        Slips (``s_f = 0`` towed; 14.20's speed relation in 4WD)
    Bn_f, Bn_r : float or ndarray
        Mobility numbers of one tyre (``inf`` on an unloaded axle)
    mu_max_f, mu_max_r : float or ndarray
        Largest gross traction ratio of each axle's tyres (eq. 14.22)
    mu_g_f, mu_g_r : float or ndarray
        Gross traction ratios ``F/R`` in use
    rho_f, rho_r : float or ndarray
        Motion-resistance ratios ``TF/R`` in use
    P : float or ndarray
        Drawbar force, N
    drawbar_pull : float or ndarray
        ``P cos(alpha)``, N
    four_wheel_drive : bool
        True when the front axle is driven.
    status : str or ndarray of str
        See the module notes; every numeric field is NaN where ``status != "ok"``
    residual : float or ndarray
        Largest relative residual of the vertical, horizontal and moment balances
    """

    R_f: object
    R_r: object
    TF_f: object
    TF_r: object
    F_f: object
    F_r: object
    s_f: object
    s_r: object
    Bn_f: object
    Bn_r: object
    mu_max_f: object
    mu_max_r: object
    mu_g_f: object
    mu_g_r: object
    rho_f: object
    rho_r: object
    P: object
    drawbar_pull: object
    four_wheel_drive: bool
    status: object
    residual: object


def _front_ratio(tractor):
    dt = tractor.drivetrain
    if dt.front_to_rear_ratio is None:
        raise InputError("front_to_rear_ratio", None, "> 0 for a driven front axle (G_f/G_r)")
    return dt.front_to_rear_ratio


def _system(
    tractor,
    pull,
    slope,
    drawbar_angle,
    cone_index,
    cone_index_front,
    rear_resistance_ratio,
    front_resistance_ratio,
):
    """Validate the inputs and set up the reduced system of eq. 14.20."""
    beta, alpha = _angles(slope, drawbar_angle)
    ci_r = np.asarray(v.positive("cone_index", cone_index, "Pa"), dtype=float)
    ci_f = (
        ci_r
        if cone_index_front is None
        else np.asarray(v.positive("cone_index_front", cone_index_front, "Pa"), dtype=float)
    )
    rho_r = (
        None
        if rear_resistance_ratio is None
        else _ratio("rear_resistance_ratio", rear_resistance_ratio)
    )
    rho_f = (
        None
        if front_resistance_ratio is None
        else _ratio("front_resistance_ratio", front_resistance_ratio)
    )
    four = bool(tractor.front.driven)
    if four and not tractor.rear.driven:
        raise InputError("rear.driven", False, "True (front-only drive is not modelled)")
    ratio = _front_ratio(tractor) if four else 0.0
    return _System(tractor, pull, beta, alpha, ci_r, ci_f, rho_r, rho_f, four, ratio)


def _solve(
    tractor,
    drawbar_pull,
    slope,
    drawbar_angle,
    cone_index,
    cone_index_front,
    rear_resistance_ratio,
    front_resistance_ratio,
):
    pull = np.asarray(v.nonnegative("drawbar_pull", drawbar_pull, "N"), dtype=float)
    sysm = _system(
        tractor,
        pull,
        slope,
        drawbar_angle,
        cone_index,
        cone_index_front,
        rear_resistance_ratio,
        front_resistance_ratio,
    )
    shape = sysm.shape
    # initial guess: the closed form with rho ~ 0.05 on both axles and a small slip
    W = sysm.W
    R_f = np.broadcast_to(
        (sysm.M0 - 0.05 * sysm.N * sysm.rr) / (sysm.L + 0.05 * (sysm.rf - sysm.rr)), shape
    ).astype(float)
    R_f = np.clip(R_f, -W, 2 * W)
    s_r = np.full(shape, max(sysm.s_lo, 0.02))
    R_f, s_r, e = sysm.newton(R_f, s_r)
    scale = W
    conv = (np.abs(e["g"]) <= 1e-9 * scale * sysm.L) & (np.abs(e["h"]) <= 1e-9 * scale)
    # physical branch: net thrust rises with slip along the moment balance
    with np.errstate(divide="ignore", invalid="ignore"):
        dh_total = e["h_y"] - e["h_x"] * e["g_y"] / e["g_x"]
    good = conv & (dh_total > 0) & (s_r < sysm.s_hi) & np.isfinite(R_f)
    status = np.full(shape, "ok", dtype="<U10")
    if not np.all(good):
        idx = np.flatnonzero(~good.ravel())
        Rb, sb_, st = sysm.robust(idx, np.asarray(R_f).ravel()[idx])
        R_f = np.array(R_f, dtype=float).ravel()
        s_r = np.array(s_r, dtype=float).ravel()
        R_f[idx], s_r[idx] = Rb, sb_
        status.ravel()[idx] = st
        R_f, s_r = R_f.reshape(shape), s_r.reshape(shape)
        e = sysm.evaluate(R_f, s_r)
    R_r = e["R_r"]
    status = np.where((status == "ok") & (R_f < -_LIFT_TOL * W), "front_lift", status)
    status = np.where((status == "ok") & (R_r <= 0), "rear_lift", status)
    R_fp = np.maximum(R_f, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        mu_g_f = np.where(R_fp > 0, e["F_f"] / R_fp, 0.0)
        mu_g_r = e["F_r"] / R_r
        rho_f_used = np.where(
            R_fp > 0, e["TF_f"] / R_fp, sysm.front.co.rho0 if sysm.rho_f is None else sysm.rho_f
        )
        rho_r_used = e["TF_r"] / R_r
        # residuals of the three balances, relative to the weight (moment: weight x wheelbase)
        res_v = np.abs(sysm.N - R_fp - R_r) / W
        res_h = np.abs(e["h"]) / W
        res_m = np.abs(e["g"]) / (W * sysm.L)
    residual = np.maximum(np.maximum(res_v, res_h), res_m)
    vals = dict(
        R_f=R_fp,
        R_r=R_r,
        TF_f=e["TF_f"],
        TF_r=e["TF_r"],
        F_f=e["F_f"],
        F_r=e["F_r"],
        s_f=e["s_f"],
        s_r=s_r,
        Bn_f=e["Bn_f"],
        Bn_r=e["Bn_r"],
        mu_max_f=e["mu_max_f"],
        mu_max_r=e["mu_max_r"],
        mu_g_f=mu_g_f,
        mu_g_r=mu_g_r,
        rho_f=rho_f_used,
        rho_r=rho_r_used,
    )
    bad = status != "ok"
    out = {}
    for key, val in vals.items():
        a = np.broadcast_to(np.asarray(val, dtype=float), shape)
        out[key] = np.where(bad, np.nan, a) if bad.any() else a
    return sysm, out, status, np.where(bad, np.nan, np.broadcast_to(residual, shape))


def solve_forces(
    tractor,
    drawbar_pull,
    slope=0.0,
    drawbar_angle=0.0,
    cone_index=1750e3,
    cone_index_front=None,
    rear_resistance_ratio=None,
    front_resistance_ratio=None,
):
    """Forces, slips and mobility numbers of the steady state: eq. 14.20.

    Solves the moment balance (about the ground point below the rear-axle centre, with
    reactions and motion resistances through the wheel centres and gross traction at the
    ground), the vertical and horizontal balances and the single-tyre Brixius relations
    (mobility number, gross traction 14.22, motion resistance) with the tyres'
    load--deflection laws. A towed front axle (2WD) runs at ``s_f = 0`` with ``F_f = 0``;
    a driven one (``tractor.front.driven``, 4WD) at
    ``s_f = 1 - (G_f r_r)/(G_r r_f) (1 - s_r)``.

    Parameters
    ----------
    tractor : Tractor
    drawbar_pull : float or array, N -- ``P cos(alpha)``, >= 0
    slope, drawbar_angle : float or array, rad -- see :func:`axle_reactions`
    cone_index : float or array, Pa -- soil under the rear tyres (default 1750 kPa, the
        homework's firm soil)
    cone_index_front : float or array, Pa, optional -- soil under the front tyres
        (default: same as the rear)
    rear_resistance_ratio, front_resistance_ratio : float or array, optional -- fix
        ``TF_i/R_i`` (the simple case of problems 14.4--14.5) instead of the Brixius
        ``0.9/Bn + 0.0325 + 0.5 s/sqrt(Bn)`` of problem 14.6 (``None``, the default)

    Returns
    -------
    ForceSolution
        Arrays broadcast over the arguments, with a ``status`` per point.

    Examples
    --------
    Problem 14.7 (4WD):

    >>> from tractorlib import load_tractor
    >>> t = load_tractor().four_wheel_drive()
    >>> f = solve_forces(t, 30e3, drawbar_angle=np.radians(15))
    >>> round(f.F_f / 1e3, 3), round(f.F_r / 1e3, 3), round(f.s_f, 4), round(f.s_r, 4)
    (11.088, 23.955, 0.0425, 0.0425)
    """
    sysm, out, status, residual = _solve(
        tractor,
        drawbar_pull,
        slope,
        drawbar_angle,
        cone_index,
        cone_index_front,
        rear_resistance_ratio,
        front_resistance_ratio,
    )
    return ForceSolution(
        **{k: _out(a) for k, a in out.items()},
        P=_out(np.broadcast_to(sysm.P, status.shape)),
        drawbar_pull=_out(np.broadcast_to(sysm.pull, status.shape)),
        four_wheel_drive=sysm.four_wd,
        status=str(status) if status.ndim == 0 else status,
        residual=_out(residual),
    )


# ------------------------------------------------------------------------ operating point
@dataclass(frozen=True)
class OperatingPoint(ForceSolution):
    """A steady operating point: :class:`ForceSolution` plus the drive line (14.23--14.25).

    Extra fields
    ------------
    gear : int
        The gear used.
    G_r, G_f : float
        Overall engine-to-axle ratios (``G_f`` NaN for a towed front axle)
    engine_torque : float or ndarray
        Torque needed, eq. 14.23, N m (kept at ``"torque"`` points: it is
        the request the engine cannot meet)
    engine_speed : float or ndarray
        Engine speed on the full-throttle curve, rad/s
    axle_speed_r, axle_speed_f : float or ndarray
        Axle speeds, rad/s, eq. 14.24 (``axle_speed_f`` of a towed front axle
        is its rolling speed ``v / r_f``)
    travel_speed : float or ndarray
        Forward speed, m/s, eq. 14.25
    engine_power, axle_power, drawbar_power : float or ndarray
        Powers, W (axle power = eta x engine power)
    tractive_efficiency : float or ndarray
        Drawbar power / axle power
    power_delivery_efficiency : float or ndarray
        Drawbar power / engine power

    Speeds, powers and efficiencies are NaN where ``status != "ok"`` (including
    ``"torque"``); forces are NaN where the force solution itself failed.
    """

    gear: int = 0
    G_r: object = None
    G_f: object = None
    engine_torque: object = None
    engine_speed: object = None
    axle_speed_r: object = None
    axle_speed_f: object = None
    travel_speed: object = None
    engine_power: object = None
    axle_power: object = None
    drawbar_power: object = None
    tractive_efficiency: object = None
    power_delivery_efficiency: object = None


def _engine_speed(engine, torque):
    """Speed on the full-throttle curve from the peak torque upward (vectorised, no checks)."""
    tq = np.asarray(engine.torques)
    k = int(np.argmax(tq))
    return np.interp(torque, tq[k:][::-1], np.asarray(engine.speeds)[k:][::-1])


def operating_point(
    tractor,
    drawbar_pull,
    gear,
    slope=0.0,
    drawbar_angle=0.0,
    cone_index=1750e3,
    cone_index_front=None,
    rear_resistance_ratio=None,
    front_resistance_ratio=None,
):
    """Steady operating point at full throttle (sections 14.4--14.5, eqs 14.20--14.25).

    The force solution of :func:`solve_forces` (2WD or 4WD from
    ``tractor.front.driven``; see :meth:`Tractor.four_wheel_drive`), then

    * engine torque needed (14.23): ``T_e = (F_f r_f / G_f + F_r r_r / G_r) / eta``;
    * engine speed where the full-throttle curve gives ``T_e``;
    * axle speeds (14.24) ``phi_e / G_i`` and travel speed (14.25) ``r_r phi_r (1 - s_r)``;
    * engine power ``T_e phi_e``, axle power ``eta`` times that, drawbar power
      ``P cos(alpha) x travel speed``; tractive efficiency (drawbar / axle power) and power
      delivery efficiency (drawbar / engine power).

    Parameters
    ----------
    tractor : Tractor
    drawbar_pull : float or array, N -- ``P cos(alpha)``
    gear : int -- 1 ... number of gears
    slope, drawbar_angle, cone_index, cone_index_front
        As in :func:`solve_forces`.
    rear_resistance_ratio, front_resistance_ratio
        As in :func:`solve_forces`.

    Returns
    -------
    OperatingPoint
        ``status`` adds ``"torque"`` where ``T_e`` exceeds the curve's maximum. Call
        :meth:`~OperatingPoint.raise_for_status` to turn a failed scalar point into the
        matching :class:`~tractorlib.errors.PhysicalLimitError`.

    Examples
    --------
    Problem 14.6(a) and (b) in one call (level and 10 deg):

    >>> from tractorlib import load_tractor
    >>> op = operating_point(load_tractor(), 30e3, 7, slope=np.radians([0, 10]),
    ...                      drawbar_angle=np.radians(15))
    >>> np.round(op.travel_speed, 3).tolist(), op.status.tolist()
    ([1.977, 1.657], ['ok', 'ok'])
    """
    dt = tractor.drivetrain
    G_r = dt.ratio(gear)
    sysm, out, status, residual = _solve(
        tractor,
        drawbar_pull,
        slope,
        drawbar_angle,
        cone_index,
        cone_index_front,
        rear_resistance_ratio,
        front_resistance_ratio,
    )
    four = sysm.four_wd
    G_f = G_r * dt.front_to_rear_ratio if four else math.nan
    eta = dt.efficiency
    F_f, F_r = out["F_f"], out["F_r"]
    Te = (F_r * sysm.rr / G_r + (F_f * sysm.rf / G_f if four else 0.0)) / eta  # 14.23
    engine = dt.engine
    status = np.where((status == "ok") & (Te > engine.max_torque * (1 + 1e-12)), "torque", status)
    good = status == "ok"
    Tq = np.where(good, Te, 0.0)
    we = np.where(good, _engine_speed(engine, Tq), np.nan)
    wr = we / G_r  # 14.24
    vel = sysm.rr * wr * (1.0 - out["s_r"])  # 14.25
    wf = we / G_f if four else vel / sysm.rf
    Pe = Te * we
    Pa = eta * Pe
    Pd = np.broadcast_to(sysm.pull, status.shape) * vel
    with np.errstate(divide="ignore", invalid="ignore"):
        te = np.where(Pa > 0, Pd / Pa, np.where(good, 0.0, np.nan))
        pde = np.where(Pe > 0, Pd / Pe, np.where(good, 0.0, np.nan))
    return OperatingPoint(
        **{k: _out(a) for k, a in out.items()},
        P=_out(np.broadcast_to(sysm.P, status.shape)),
        drawbar_pull=_out(np.broadcast_to(sysm.pull, status.shape)),
        four_wheel_drive=four,
        status=str(status) if status.ndim == 0 else status,
        residual=_out(residual),
        gear=int(gear),
        G_r=G_r,
        G_f=G_f,
        engine_torque=_out(Te),
        engine_speed=_out(we),
        axle_speed_r=_out(wr),
        axle_speed_f=_out(wf),
        travel_speed=_out(vel),
        engine_power=_out(Pe),
        axle_power=_out(Pa),
        drawbar_power=_out(Pd),
        tractive_efficiency=_out(te),
        power_delivery_efficiency=_out(pde),
    )


# ------------------------------------------------------------------ simple traction check
@dataclass(frozen=True)
class TractionCheck(_Result):
    """The traction test of problems 14.4(b) and 14.5(b) (rear drive, fixed ``TF_r/R_r``).

    Fields
    ------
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
        ``mu_required < mu_max``
    slip : float or ndarray
        Slip that develops ``mu_required`` (NaN where ``status == "traction"``)
    status : str or ndarray of str
        ``"ok"`` or ``"traction"``
    """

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
    below, inverted for the slip. Unlike :func:`axle_reactions`, a pull at or beyond the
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
    """
    pull = np.asarray(v.nonnegative("drawbar_pull", drawbar_pull, "N"), dtype=float)
    beta, alpha = _angles(slope, drawbar_angle)
    ci = np.asarray(v.positive("cone_index", cone_index, "Pa"), dtype=float)
    rho_r = _ratio("rear_resistance_ratio", rear_resistance_ratio)
    rho_f = _ratio("front_resistance_ratio", front_resistance_ratio)
    t = tractor
    e_r, e_f = rho_r * t.r_r, rho_f * t.r_f
    ca, sa, cb, sb = np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta)
    P = pull / ca
    L1 = t.wheelbase + e_f - e_r
    L2 = (t.cg_ahead - e_r) * cb - (t.r_r + t.cg_height) * sb
    y_r = (t.r_r - t.hitch.below) * ca + (t.hitch.behind + e_r) * sa
    R_f = np.maximum((t.weight * L2 - P * y_r) / L1, 0.0)
    R_r = t.weight * cb + P * sa - R_f
    F_r = pull + t.weight * sb + rho_f * R_f + rho_r * R_r
    mu_req = F_r / R_r
    rear = _Tyre(t.rear, t.r_r)
    _, _, _, _, _, _, Bn, mu_max = rear.forces(R_r, 0.0, ci)
    co = rear.co
    sufficient = mu_req < mu_max
    with np.errstate(divide="ignore", invalid="ignore"):
        frac = np.clip((mu_req - co.mu0) / (mu_max - co.mu0), 0.0, None)
        slip = np.where(sufficient, -np.log1p(-np.where(sufficient, frac, 0.0)) / co.c, np.nan)
    status = np.where(sufficient, "ok", "traction").astype("<U10")
    return TractionCheck(
        _out(R_f),
        _out(R_r),
        _out(F_r),
        _out(mu_req),
        _out(Bn),
        _out(mu_max),
        _out(sufficient),
        _out(slip),
        str(status) if status.ndim == 0 else status,
    )


# ------------------------------------------------------------------------ maximum pull
@dataclass(frozen=True)
class DrawbarPullLimits:
    """The three limits on the drawbar pull ``P cos(alpha)`` (N) and which one governs.

    Fields
    ------
    stability : float
        Pull at which ``R_f`` reaches 0 along the branch of steady states, with the
        model's own resistance (it equals eq. 14.21 fed with the ``TF_r/R_r`` of the
        force solution there); 0 if the front is unloaded without pull, ``inf`` if not
        reached before the traction limit
    traction : float
        Largest pull the tyres can balance (peak of net thrust over slip)
    power : float
        Pull at which the engine torque needed (14.23) reaches the full-throttle
        maximum in this gear; ``inf`` if the tyres saturate first (not reached)
    governing : str
        ``"stability"``, ``"traction"`` or ``"power"``
    max_pull : float
        The smallest of the three, N
    slip_at_max : float
        Rear slip at ``max_pull``
    """

    stability: float
    traction: float
    power: float
    governing: str
    max_pull: float
    slip_at_max: float


def _pull_at_slip(sysm, s_r):
    """For given rear slips, the (pull, R_f) satisfying both balances: vectorised Newton
    on (R_f, pull) with the analytic Jacobian (the pull enters N, M0 and X0 linearly)."""
    W = sysm.W
    s_r = np.asarray(s_r, dtype=float)
    pull = np.full(s_r.shape, 0.3 * W)
    R_f = np.full(s_r.shape, 0.3 * W)
    for _ in range(60):
        sysm.set_pull(pull)
        e = sysm.evaluate(R_f, s_r)
        g_p = sysm.rr * e["dTFr_R"] * sysm.tan_a + sysm._arm_pull
        h_p = e["dnet_r_R"] * sysm.tan_a - 1.0
        det = e["g_x"] * h_p - g_p * e["h_x"]
        dR = (e["g"] * h_p - g_p * e["h"]) / det
        dp = (e["g_x"] * e["h"] - e["h_x"] * e["g"]) / det
        R_f = R_f - dR
        pull = pull - dp
        if np.all(np.abs(dR) <= 1e-13 * W) and np.all(np.abs(dp) <= 1e-13 * W):
            break
    sysm.set_pull(pull)
    return pull, R_f, sysm.evaluate(R_f, s_r)


def _first_crossing(fun, a, b, n=41, rounds=8):
    """Smallest s in [a, b] where fun(s) (vectorised) changes sign, by repeated grids.
    Returns None if fun does not change sign on the grid."""
    s = np.linspace(a, b, n)
    f = fun(s)
    for _ in range(rounds):
        sign = np.signbit(f)
        k = np.flatnonzero(sign[1:] != sign[:-1])
        if k.size == 0:
            return None
        k = int(k[0])
        s = np.linspace(s[k], s[k + 1], 21)
        f = fun(s)
    sign = np.signbit(f)
    k = np.flatnonzero(sign[1:] != sign[:-1])
    k = int(k[0]) if k.size else 0
    # linear interpolation inside the last (tiny) interval
    return float(s[k] - f[k] * (s[k + 1] - s[k]) / (f[k + 1] - f[k]))


def max_drawbar_pull(
    tractor,
    gear,
    slope=0.0,
    drawbar_angle=0.0,
    cone_index=1750e3,
    cone_index_front=None,
    rear_resistance_ratio=None,
    front_resistance_ratio=None,
):
    """The stability, traction and power limits of the drawbar pull and which governs.

    Along the physical branch of steady states (rear slip rising from its lower bound
    to the slip of peak net thrust), the pull and every force are functions of the rear
    slip; each is computed by :func:`solve_forces`' equations with the pull as an
    unknown instead of the slip. Then

    * **traction** limit: the largest pull on the branch (the peak of net thrust);
    * **stability** limit: the pull at which ``R_f`` reaches 0 on the branch (``inf`` if
      the tyres saturate first; :func:`stability_limited_pull` gives the closed form of
      eq. 14.21 for fixed resistance ratios). Beyond it the front axle would carry
      nothing, so a traction limit above it is computed with the front unloaded;
    * **power** limit: the pull at which the engine torque needed (14.23) reaches the
      full-throttle maximum in ``gear`` (``inf`` if not reached before the traction limit).

    Scalar inputs only.

    Parameters
    ----------
    tractor : Tractor
    gear : int
    slope, drawbar_angle, cone_index, cone_index_front
        As in :func:`solve_forces` (scalars).
    rear_resistance_ratio, front_resistance_ratio
        As in :func:`solve_forces` (scalars).

    Returns
    -------
    DrawbarPullLimits

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> lim = max_drawbar_pull(load_tractor(hitch="raised"), 3, drawbar_angle=np.radians(15))
    >>> lim.governing, round(lim.max_pull / 1e3, 2), round(lim.traction / 1e3, 2)
    ('stability', 101.82, 109.1)
    >>> max_drawbar_pull(load_tractor(), 15, drawbar_angle=np.radians(15)).governing
    'power'
    """
    dt = tractor.drivetrain
    G_r = dt.ratio(gear)
    for name, val in (
        ("slope", slope),
        ("drawbar_angle", drawbar_angle),
        ("cone_index", cone_index),
        ("cone_index_front", cone_index_front),
        ("rear_resistance_ratio", rear_resistance_ratio),
        ("front_resistance_ratio", front_resistance_ratio),
    ):
        if val is not None and np.ndim(val) != 0:
            raise InputError(name, val, "a scalar (max_drawbar_pull is not vectorised)")
    sysm = _system(
        tractor,
        0.0,
        slope,
        drawbar_angle,
        cone_index,
        cone_index_front,
        rear_resistance_ratio,
        front_resistance_ratio,
    )
    s_lo, s_hi = sysm.s_lo, sysm.s_hi

    # traction limit: the peak of pull(s), by repeated grids around the best point
    s = np.linspace(s_lo, s_hi, 81)
    for _ in range(9):
        p = _pull_at_slip(sysm, s)[0]
        k = int(np.argmax(p))
        s = np.linspace(s[max(k - 1, 0)], s[min(k + 1, s.size - 1)], 21)
    p, _, _ = _pull_at_slip(sysm, s)
    k = int(np.argmax(p))
    s_tr, p_tr = float(s[k]), float(p[k])

    def rf_of(x):
        return _pull_at_slip(sysm, x)[1]

    def pull_of(x):
        return float(_pull_at_slip(sysm, np.array([x]))[0][0])

    # where the pull becomes >= 0 on the branch (below it the tractor needs no pull)
    s0 = (
        s_lo
        if pull_of(s_lo) >= 0
        else _first_crossing(lambda x: _pull_at_slip(sysm, x)[0], s_lo, s_tr)
    )
    if s0 is None:
        s0 = s_tr

    # stability limit
    if rf_of(np.array([s0]))[0] <= 0:
        p_st = 0.0
    else:
        x = _first_crossing(rf_of, s0, s_tr)
        p_st = math.inf if x is None else pull_of(x)

    # power limit
    Tmax = dt.engine.max_torque

    def torque_excess(x):
        _, _, e = _pull_at_slip(sysm, x)
        Te = (
            e["F_r"] * tractor.r_r / G_r
            + (e["F_f"] * tractor.r_f / (G_r * _front_ratio(tractor)) if sysm.four_wd else 0.0)
        ) / dt.efficiency
        return Te - Tmax

    if torque_excess(np.array([s0]))[0] >= 0:
        p_pw = 0.0
    else:
        x = _first_crossing(torque_excess, s0, s_tr)
        p_pw = math.inf if x is None else pull_of(x)
    limits = {"stability": p_st, "traction": p_tr, "power": p_pw}
    gov = min(limits, key=limits.get)
    pmax = limits[gov]
    sysm.set_pull(np.array([pmax]))
    x = (
        _first_crossing(lambda z: _pull_at_slip(sysm, z)[0] - pmax, s_lo, s_tr)
        if gov != "traction"
        else s_tr
    )
    return DrawbarPullLimits(p_st, p_tr, p_pw, gov, pmax, s_tr if x is None else x)
