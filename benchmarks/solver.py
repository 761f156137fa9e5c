"""Timing of the vectorised operating-point solver against a per-point fsolve baseline.

Prints ONE JSON object:

* ``single_solve_ms`` -- median time of one 4WD :func:`tractorlib.statics.operating_point`
  solve (problem 14.7 conditions);
* ``sweep_10000_ms`` -- median time of one vectorised call over 10,000 drawbar pulls;
* ``baseline_per_point_ms`` -- a straightforward :func:`scipy.optimize.fsolve` over the 14
  unknowns of eq. 14.20 (plus the drive-line relations), one point at a time, timed on
  50 points;
* ``speedup_per_point`` -- baseline per point / vectorised sweep per point.

All measured in the same run. ``python benchmarks/solver.py``. The baseline is also used
by ``tests/test_statics.py`` to check that both solvers agree (so the comparison is fair).
"""

import json
import math
import statistics
import time

import numpy as np
from scipy.optimize import fsolve

from tractorlib import load_tractor
from tractorlib.statics import operating_point

ALPHA = math.radians(15.0)
CI = 1750e3
GEAR = 7


def baseline_point(tractor, pull, gear=GEAR, slope=0.0, alpha=ALPHA, ci=CI):
    """Operating point by fsolve over the 14 unknowns of eq. 14.20, then eqs 14.23-14.25.

    Unknowns (scaled to order 1): R_f, R_r, W_f, W_r, delta_f, delta_r, Bn_f, Bn_r, TF_f,
    TF_r, F_f, F_r, s_f, s_r. The 14 equations are the 13 of eq. 14.20 and the front/rear
    speed relation (4WD) or ``s_f = 0`` with ``F_f = 0`` replacing the front traction
    relation (2WD). Returns a dict of the same quantities as ``operating_point``.
    """
    t = tractor
    W, l, h, L = t.weight, t.cg_ahead, t.cg_height, t.wheelbase
    rr, rf = t.r_r, t.r_f
    ft, rt = t.front.tire, t.rear.tire
    nf, nr = t.front.tires, t.rear.tires
    co_f, co_r = ft.coefficients, rt.coefficients
    four = t.front.driven
    dt = t.drivetrain
    G_r = dt.ratio(gear)
    G_f = G_r * dt.front_to_rear_ratio if four else None
    P = pull / math.cos(alpha)
    sa, ca, sb, cb = math.sin(alpha), math.cos(alpha), math.sin(slope), math.cos(slope)
    hb, hw = t.hitch.behind, t.hitch.below
    Fs = W  # force scale
    ds_f, ds_r = ft.section_height, rt.section_height

    def defl(tire, load):
        return (
            tire.deflection_law.reference_deflection
            * (max(load, 1e-9) / tire.deflection_law.reference_load) ** tire.deflection_law.exponent
        )

    def eqs(x):
        Rf, Rr, Wf, Wr, df, dr, Bnf, Bnr, TFf, TFr, Ff, Fr, sf, sr = x
        Rf, Rr, Wf, Wr, TFf, TFr, Ff, Fr = (q * Fs for q in (Rf, Rr, Wf, Wr, TFf, TFr, Ff, Fr))
        df, dr = df * ds_f, dr * ds_r
        Bnf, Bnr = Bnf * 100.0, Bnr * 100.0

        def mob(tire, w, d):
            return (
                ci
                * tire.section_width
                * tire.overall_diameter
                / w
                * (1 + 5 * d / tire.section_height)
                / (1 + 3 * tire.section_width / tire.overall_diameter)
            )

        rho = lambda co, bn, s: co.rho1 / bn + co.rho0 + co.rho2 * s / math.sqrt(bn)  # noqa: E731

        def mu(co, bn, s):
            return co.a * (1 - math.exp(-co.k * bn)) * (1 - math.exp(-co.c * s)) + co.mu0

        r = [
            (Wf - Rf / nf) / Fs,
            (Wr - Rr / nr) / Fs,
            (df - defl(ft, Wf)) / ds_f,
            (dr - defl(rt, Wr)) / ds_r,
            (Bnf - mob(ft, max(Wf, 1e-9), df)) / 100.0,
            (Bnr - mob(rt, max(Wr, 1e-9), dr)) / 100.0,
            (TFf - rho(co_f, max(Bnf, 1e-9), sf) * Rf) / Fs,
            (TFr - rho(co_r, max(Bnr, 1e-9), sr) * Rr) / Fs,
            (
                Rf * L
                - (
                    W * cb * l
                    - W * sb * (rr + h)
                    - P * ca * (rr - hw)
                    - P * sa * hb
                    - TFf * rf
                    - TFr * rr
                )
            )
            / (Fs * L),
            (Rr - (W * cb + P * sa - Rf)) / Fs,
            (Ff - TFf + Fr - TFr - W * sb - P * ca) / Fs,
            (Fr - mu(co_r, max(Bnr, 1e-9), sr) * Rr) / Fs,
        ]
        if four:
            r.append((Ff - mu(co_f, max(Bnf, 1e-9), sf) * Rf) / Fs)
            r.append(sf - (1 - G_f * rr / (G_r * rf) * (1 - sr)))
        else:
            r.append(Ff / Fs)
            r.append(sf)
        return r

    Rf0 = W * l / L
    x0 = [
        Rf0 / Fs,
        (W - Rf0) / Fs,
        Rf0 / nf / Fs,
        (W - Rf0) / nr / Fs,
        0.2,
        0.15,
        0.6,
        0.8,
        0.02,
        0.03,
        0.1 if four else 0.0,
        0.3,
        0.05,
        0.05,
    ]
    x, info, ier, msg = fsolve(eqs, x0, full_output=True, xtol=1e-13)
    if ier != 1 and not np.max(np.abs(info["fvec"])) < 1e-12:
        raise RuntimeError(f"fsolve failed at pull {pull}: {msg}")
    Rf, Rr, Wf, Wr, df, dr, Bnf, Bnr, TFf, TFr, Ff, Fr, sf, sr = x
    Rf, Rr, TFf, TFr, Ff, Fr = (q * Fs for q in (Rf, Rr, TFf, TFr, Ff, Fr))
    Te = (Fr * rr / G_r + (Ff * rf / G_f if four else 0.0)) / dt.efficiency
    we = float(dt.engine.speed_for_torque(Te))
    v = rr * we / G_r * (1 - sr)
    return dict(
        R_f=Rf,
        R_r=Rr,
        TF_f=TFf,
        TF_r=TFr,
        F_f=Ff,
        F_r=Fr,
        s_f=sf,
        s_r=sr,
        Bn_f=Bnf * 100,
        Bn_r=Bnr * 100,
        engine_torque=Te,
        engine_speed=we,
        travel_speed=v,
    )


def _median_ms(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times) * 1e3


def main():
    t4 = load_tractor().four_wheel_drive()
    operating_point(t4, 30e3, GEAR, drawbar_angle=ALPHA, cone_index=CI)  # warm up
    single = _median_ms(
        lambda: operating_point(t4, 30e3, GEAR, drawbar_angle=ALPHA, cone_index=CI), 300
    )
    pulls = np.linspace(0.0, 100e3, 10_000)
    sweep = _median_ms(
        lambda: operating_point(t4, pulls, GEAR, drawbar_angle=ALPHA, cone_index=CI), 7
    )
    few = np.linspace(0.0, 60e3, 50)
    base = _median_ms(lambda: [baseline_point(t4, p) for p in few], 3) / few.size
    per_point_sweep = sweep / pulls.size
    print(
        json.dumps(
            {
                "single_solve_ms": round(single, 4),
                "sweep_10000_ms": round(sweep, 3),
                "baseline_per_point_ms": round(base, 4),
                "speedup_per_point": round(base / per_point_sweep, 1),
            }
        )
    )


if __name__ == "__main__":
    main()
