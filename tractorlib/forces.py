"""The simultaneous solution of eq. 14.20: forces, slips and mobility numbers (section 14.4).

:func:`solve_forces` solves the 13 equations of 14.20 in 14 unknowns, closed by the
front/rear travel-speed relation for 4WD, or by ``s_f = 0``, ``F_f = 0`` for a towed front
axle, with the single-tyre Brixius relations and each tyre's load--deflection law, all
through :class:`tractorlib.traction.AxleTires`. :mod:`tractorlib.statics` describes how
(the reduced system in ``R_f`` and ``s_r``, vectorised Newton with an analytic Jacobian,
the bracketed fallback) and what each ``status`` word means; it re-exports everything
public here. :mod:`tractorlib.operating` adds the drive line to this solution.

Examples
--------
>>> from tractorlib import load_tractor
>>> f = solve_forces(load_tractor(), 30e3, drawbar_angle=np.radians(15))
>>> f
ForceSolution(status='ok', R_f=3.418e+04 N, R_r=7.376e+04 N, F_r=3.508e+04 N, s_r=0.07372)
"""

from __future__ import annotations

import numpy as np

from . import _validate as v
from .errors import InputError
from .reactions import _LIFT_TOL, _moment_arms, _status, _tractor
from .results import Result, result, scalar_or_array
from .traction import AxleTires

__all__ = ["ForceSolution", "solve_forces", "MIN_SLIP_LIMIT"]


class _System:
    """The reduced equations of 14.20 in the unknowns (R_f, s_r) for broadcast inputs."""

    def __init__(
        self, tractor, pull, beta, alpha, ci_r, ci_f, rho_r, rho_f, four_wd, ratio, min_slip=0.0
    ):
        t = tractor
        self.front = AxleTires(t.front, ci_f)
        self.rear = AxleTires(t.rear, ci_r)
        W, rr, rf = t.weight, t.r_r, t.r_f
        # the force system of 14.20 has R_i and TF_i through the wheel centres: the arms
        # about C' (below the rear-axle centre) are those of 14.17 with e_r = e_f = 0
        L, L2, y_r, _ = _moment_arms(t, beta, alpha, 0.0, 0.0)
        ca = np.cos(alpha)
        self.W, self.L, self.rr, self.rf = W, L, rr, rf
        self.tan_a = np.sin(alpha) / ca
        self.cos_a = ca
        self._Wcb = W * np.cos(beta)
        self._Mw = W * L2  # moment of W_t about C'
        self._Xw = W * np.sin(beta)
        self._arm_pull = y_r / ca  # -dM0/d(pull)
        self.ci_r, self.ci_f = ci_r, ci_f
        self.rho_r, self.rho_f = rho_r, rho_f
        self.four_wd = four_wd
        # 4WD speed relation: s_f = 1 - k (1 - s_r), k = G_f r_r / (G_r r_f); both slips
        # >= min_slip (0: neither axle brakes; down to -0.5 for the design layer's lead study)
        self.k = ratio * rr / rf if four_wd else 0.0
        m = min_slip
        self.s_lo = max(m, 1.0 - (1.0 - m) / self.k) if four_wd else m
        self.s_hi = 1.0 - 1e-9
        self.set_pull(pull)

    def set_pull(self, pull):
        """Set the drawbar pull P cos(alpha) (N): updates N = R_f + R_r, the moment M0 of
        W_t and P about the ground point below the rear-axle centre, and the thrust X0."""
        self.pull = pull
        with np.errstate(over="ignore", invalid="ignore"):  # a pull of 1e308 N: no point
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
        fr = self.rear._forces(R_r, s_r, take(self.ci_r), rho_r, derivatives=True)
        ff = self.front._forces(R_f, s_f, take(self.ci_f), rho_f, derivatives=True)
        F_r, TF_r, dFr_R, dFr_s, dTFr_R, dTFr_s = fr.F, fr.TF, fr.dF_R, fr.dF_s, fr.dTF_R, fr.dTF_s
        F_f, TF_f, dFf_R, dFf_s, dTFf_R, dTFf_s = ff.F, ff.TF, ff.dF_R, ff.dF_s, ff.dTF_R, ff.dTF_s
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
            Bn_f=ff.Bn,
            Bn_r=fr.Bn,
            mu_max_f=ff.mu_max,
            mu_max_r=fr.mu_max,
            deflection_f=ff.deflection,
            deflection_r=fr.deflection,
        )

    # -- Newton on (R_f, s_r), every point on its own --
    def newton_points(self, R_f, s_r, iters=20):
        """Newton's method on (R_f, s_r), each point of the array iterated on its own.

        A point stops once its steps are below ``1e-13 W`` and ``1e-13`` (converged) or
        after ``iters`` steps; only the points still running are evaluated. A point's
        iterates, and whether it converged, therefore never depend on the other points
        of the array (docs/DECISIONS.md#elementwise-statics: near the traction limit a status used
        to change with the sweep around it). Returns ``R_f``, ``s_r`` (shaped as given) and the mask of
        converged points.
        """
        tolR = 1e-13 * self.W
        shape = np.shape(R_f)
        R_f = np.asarray(R_f, dtype=float)
        s_r = np.asarray(s_r, dtype=float)
        it = 0
        while it < iters:  # while no point has converged: every point, in the given shape
            it += 1
            e = self.evaluate(R_f, s_r)
            dR, ds = self._step(e)
            s_new = np.clip(s_r - ds, self.s_lo, self.s_hi)
            done = (np.abs(dR) <= tolR) & (np.abs(s_new - s_r) <= 1e-13)
            R_f, s_r = R_f - dR, s_new
            if done.ndim == 0:  # one point: it has converged, or it goes on alone
                if done:
                    return R_f, s_r, done
            elif done.any():
                break
        R = np.array(R_f, dtype=float).reshape(-1)
        S = np.array(s_r, dtype=float).reshape(-1)
        conv = np.array(done, dtype=bool).reshape(-1)
        # the weight (and so the tolerance) may be an array too: per point, like R and S
        tol = np.broadcast_to(tolR, shape).reshape(-1) if np.ndim(tolR) else tolR
        while it < iters:  # then only the points still running
            idx = np.flatnonzero(~conv)
            if idx.size == 0:
                break
            it += 1
            e = self.evaluate(R[idx], S[idx], idx)
            dR, ds = self._step(e)
            s_old = S[idx]
            s_new = np.clip(s_old - ds, self.s_lo, self.s_hi)
            R[idx] -= dR
            S[idx] = s_new
            tol_i = tol[idx] if np.ndim(tol) else tol
            conv[idx] = (np.abs(dR) <= tol_i) & (np.abs(s_new - s_old) <= 1e-13)
        return R.reshape(shape), S.reshape(shape), conv.reshape(shape)

    @staticmethod
    def _step(e):
        """Newton step (dR, ds) from an evaluation; a singular Jacobian gives dR = 0 and
        the largest slip step."""
        det = e["g_x"] * e["h_y"] - e["g_y"] * e["h_x"]
        dR = (e["g"] * e["h_y"] - e["g_y"] * e["h"]) / det
        ds = (e["g_x"] * e["h"] - e["h_x"] * e["g"]) / det
        dR = np.where(np.isfinite(dR), dR, 0.0)
        ds = np.where(np.isfinite(ds), np.clip(ds, -0.25, 0.25), 0.25)
        return dR, ds

    def newton(self, R_f, s_r, iters=20):
        """:meth:`newton_points`, then the evaluation at the result: ``(R_f, s_r, e)``."""
        R_f, s_r, _ = self.newton_points(R_f, s_r, iters)
        return R_f, s_r, self.evaluate(R_f, s_r)

    # -- bracketed fallback on the lower branch for a subset of points --
    def _balance(self, s_r, idx, R_f):
        """R_f satisfying the moment balance at fixed s_r (inner Newton, warm start);
        returns R_f and the evaluation there."""
        W = self.W if np.ndim(self.W) == 0 else np.broadcast_to(self.W, self.shape).reshape(-1)[idx]
        tol = 1e-12 * W * self.L
        for _ in range(30):
            e = self.evaluate(R_f, s_r, idx)
            # non-finite residuals (absurd soils or pulls) cannot be improved: they stay
            # as they are and the statuses say so
            met = (np.abs(e["g"]) <= tol) | ~np.isfinite(e["g"])
            if np.all(met):
                break
            # points already balanced stay put: each point's answer is its own
            R_f = np.where(met, R_f, R_f - e["g"] / e["g_x"])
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
        fin = status != "ok"  # points settled (a converged root, or no root to find)
        for _ in range(60):
            h = e["h"]
            a = np.where(h < 0, s, a)
            b = np.where(h < 0, b, s)
            s_new = s - h / self._slope(e)
            inside = np.isfinite(s_new) & (s_new > a) & (s_new < b)
            s_new = np.where(inside, s_new, 0.5 * (a + b))
            done = np.abs(s_new - s) <= 1e-14
            s = np.where(fin, s, s_new)
            fin = fin | done
            R, e = self._balance(s, idx, R)
            if np.all(fin):
                break
        return R, s, status


@result
class ForceSolution(Result):
    """Simultaneous solution of eq. 14.20 (forces in N, per axle).

    Attributes
    ----------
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
        ``"ok"``, ``"front_lift"``, ``"rear_lift"``, ``"traction"``, ``"braking"`` or
        ``"deflection"`` (see :mod:`tractorlib.statics`); every numeric field is NaN
        where ``status != "ok"``
    residual : float or ndarray
        Largest relative residual of the vertical, horizontal and moment balances
    """

    _summary = ("status", "R_f", "R_r", "F_r", "s_r")
    _units = {k: "N" for k in ("R_f", "R_r", "TF_f", "TF_r", "F_f", "F_r", "P", "drawbar_pull")}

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

    def plot(self, x="drawbar_pull", y=None, ax=None):
        """Curves over a 1-D sweep, one Axes per unit (kN, %, km/h), infeasible points as
        shaded gaps naming the limit; by default the reactions and slips (and, for an
        :class:`~tractorlib.operating.OperatingPoint`, tractive efficiency and travel
        speed) against the pull. See :func:`tractorlib.plotting.plot_statics_sweep`."""
        from .plotting import plot_statics_sweep

        return plot_statics_sweep(self, x=x, y=y, ax=ax)


#: Lowest ``min_slip`` of :func:`solve_forces` (a wheel braking at 50 % slip).
MIN_SLIP_LIMIT = -0.5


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
    min_slip=0.0,
    scalar=False,
):
    """Validate the inputs and set up the reduced system of eq. 14.20 (``pull`` already
    checked; ``scalar=True`` refuses arrays, for :func:`max_drawbar_pull`)."""
    tractor = _tractor(tractor)
    s = scalar
    # plain floats inside their ranges (the common case) skip the general checks
    lim_b, lim_a = v.SLOPE_LIMIT, v.DRAWBAR_ANGLE_LIMIT
    beta = slope
    if not (beta.__class__ is float and -lim_b < beta < lim_b):
        beta = v.in_range("slope", beta, -lim_b, lim_b, "rad", True, True, scalar=s)
    alpha = drawbar_angle
    if not (alpha.__class__ is float and -lim_a <= alpha <= lim_a):
        alpha = v.in_range("drawbar_angle", alpha, -lim_a, lim_a, "rad", scalar=s)
    beta, alpha = np.asarray(beta, dtype=float), np.asarray(alpha, dtype=float)
    ci_r = cone_index
    if not (ci_r.__class__ is float and 0.0 < ci_r < np.inf):
        ci_r = v.positive("cone_index", ci_r, "Pa", scalar=s)
    ci_r = np.asarray(ci_r, dtype=float)
    ci_f = (
        ci_r
        if cone_index_front is None
        else np.asarray(
            v.positive("cone_index_front", cone_index_front, "Pa", scalar=s), dtype=float
        )
    )
    rho = []
    for name, val in (
        ("rear_resistance_ratio", rear_resistance_ratio),
        ("front_resistance_ratio", front_resistance_ratio),
    ):
        if val is not None:
            val = np.asarray(v.in_range(name, val, 0.0, 1.0, hi_open=True, scalar=s), dtype=float)
        rho.append(val)
    rho_r, rho_f = rho
    if not (min_slip.__class__ is float and MIN_SLIP_LIMIT <= min_slip <= 0.0):
        min_slip = v.in_range("min_slip", min_slip, MIN_SLIP_LIMIT, 0.0, scalar=True)
    if any(np.ndim(x) for x in (pull, beta, alpha, ci_r, ci_f, rho_r, rho_f)):
        _shapes(pull, beta, alpha, ci_r, ci_f, rho_r, rho_f)
    four = bool(tractor.front.driven)
    if four and not tractor.rear.driven:
        raise InputError("rear.driven", False, "True (front-only drive is not modelled)")
    ratio = _front_ratio(tractor) if four else 0.0
    return _System(tractor, pull, beta, alpha, ci_r, ci_f, rho_r, rho_f, four, ratio, min_slip)


def _shapes(pull, beta, alpha, ci_r, ci_f, rho_r, rho_f):
    """An InputError naming the parameters and their shapes unless they broadcast."""
    v.broadcast(
        drawbar_pull=pull,
        slope=beta,
        drawbar_angle=alpha,
        cone_index=ci_r,
        cone_index_front=ci_f,
        rear_resistance_ratio=0.0 if rho_r is None else rho_r,
        front_resistance_ratio=0.0 if rho_f is None else rho_f,
    )


def _roots(sysm):
    """Solve the reduced system at every point: Newton from the closed form, then the
    bracketed search for the points Newton did not settle on the physical branch.
    Returns ``R_f``, ``s_r``, the status (``"ok"``, ``"traction"`` or ``"braking"``) and
    the evaluation there; each point's answer is independent of the other points."""
    shape = sysm.shape
    W = sysm.W
    # initial guess: the closed form with rho ~ 0.05 on both axles and a small slip
    R_f = np.broadcast_to(
        (sysm.M0 - 0.05 * sysm.N * sysm.rr) / (sysm.L + 0.05 * (sysm.rf - sysm.rr)), shape
    ).astype(float)
    R_f = np.clip(R_f, -W, 2 * W)
    s_r = np.full(shape, max(sysm.s_lo, 0.02))
    R_f, s_r, conv = sysm.newton_points(R_f, s_r)
    e = sysm.evaluate(R_f, s_r)
    conv &= (np.abs(e["g"]) <= 1e-9 * W * sysm.L) & (np.abs(e["h"]) <= 1e-9 * W)
    # physical branch: net thrust rises with slip along the moment balance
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
        # the bracketed search always converges where it reports a root; a point it
        # could not settle is not passed off as a solution
        settled = (
            np.isfinite(R_f) & (np.abs(e["g"]) <= 1e-9 * W * sysm.L) & (np.abs(e["h"]) <= 1e-9 * W)
        )
        status = np.where((status == "ok") & ~settled, "traction", status)
    return R_f, s_r, status, e


def _solve(
    tractor,
    drawbar_pull,
    slope,
    drawbar_angle,
    cone_index,
    cone_index_front,
    rear_resistance_ratio,
    front_resistance_ratio,
    min_slip=0.0,
):
    _tractor(tractor)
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
        min_slip,
    )
    # absurd soils and pulls (cone index 1e-300, a pull of 1e300 N) overflow inside the
    # tyre relations: such points do not converge, the bracketed search finds no root
    # and they get a status; the overflow itself is expected here, so not warned about
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        R_f, s_r, status, e = _roots(sysm)
    R_r = e["R_r"]
    W, shape = sysm.W, sysm.shape
    status = np.where((status == "ok") & (R_f < -_LIFT_TOL * W), "front_lift", status)
    status = np.where((status == "ok") & (R_r <= 0), "rear_lift", status)
    # a tyre at or beyond its section height has its rim on the ground: no valid point
    bottomed = (e["deflection_f"] >= sysm.front.section_height) | (
        e["deflection_r"] >= sysm.rear.section_height
    )
    status = np.where((status == "ok") & bottomed, "deflection", status)
    R_fp = np.maximum(R_f, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        mu_g_f = np.where(R_fp > 0, e["F_f"] / R_fp, 0.0)
        mu_g_r = e["F_r"] / R_r
        rho_f_used = np.where(
            R_fp > 0,
            e["TF_f"] / R_fp,
            sysm.front.coefficients.rho0 if sysm.rho_f is None else sysm.rho_f,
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
    *,
    min_slip=0.0,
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
    min_slip : float, keyword only, ``-0.5 <= min_slip <= 0`` (default 0)
        The lowest slip the solution may have on either axle (a single number). With the
        default 0 neither axle brakes: a request that needs braking wheels is status
        ``"braking"``. A negative value lets an axle brake down to that slip (the
        mirrored Brixius relations of :class:`~tractorlib.traction.AxleTires`): a
        downhill with a small pull, or a 4WD whose front axle runs ahead of the rear and
        fights it (the design layer's lead study, where such a point is "wind-up").
        ``"braking"`` then means even ``min_slip`` is not enough.

    Returns
    -------
    ForceSolution
        Arrays broadcast over the arguments, with a ``status`` per point. Each point's
        result is the same as a call with that point alone (the iteration of each point
        never depends on the others).

    Raises
    ------
    InputError
        For a ``tractor`` that is not a :class:`~tractorlib.tractor.Tractor`, any number
        that is not a finite real (or out of its range: ``drawbar_pull >= 0``,
        ``|slope| < pi/4``, ``|drawbar_angle| <= pi/3``, cone indices > 0, resistance
        ratios in ``[0, 1)``, ``min_slip`` in ``[-0.5, 0]``), or shapes that do not
        broadcast together (the message names the parameters and their shapes).

    Examples
    --------
    Problem 14.7 (4WD):

    >>> from tractorlib import load_tractor
    >>> t = load_tractor().four_wheel_drive()
    >>> f = solve_forces(t, 30e3, drawbar_angle=np.radians(15))
    >>> round(f.F_f / 1e3, 3), round(f.F_r / 1e3, 3), round(f.s_f, 4), round(f.s_r, 4)
    (11.088, 23.955, 0.0425, 0.0425)

    A front axle geared 6 % ahead, at a light pull: without ``min_slip`` no driving
    solution exists (the front would have to brake); with it the front brakes:

    >>> lead = t.four_wheel_drive(front_to_rear_ratio=1.06 * t.r_f / t.r_r)
    >>> solve_forces(lead, 5e3).status
    'braking'
    >>> f = solve_forces(lead, 5e3, min_slip=-0.5)
    >>> f.status, bool(f.s_f < 0 < f.s_r), bool(f.F_f < 0)
    ('ok', True, True)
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
        min_slip,
    )
    return ForceSolution(
        **{k: scalar_or_array(a) for k, a in out.items()},
        P=scalar_or_array(np.broadcast_to(sysm.P, status.shape)),
        drawbar_pull=scalar_or_array(np.broadcast_to(sysm.pull, status.shape)),
        four_wheel_drive=sysm.four_wd,
        status=_status(status),
        residual=scalar_or_array(residual),
    )
