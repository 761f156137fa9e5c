"""Problems 14.4-14.7: stability-limited pull, traction, operating point, 2WD and 4WD.

Inputs as in ``HOMEWORK_DATA.md``: drawbar force 15 deg below the horizontal, firm soil
(CI = 1750 kPa front and rear), rolling radii, single-tyre Brixius relations, the tyres'
load--deflection laws from ``data/tires.toml``. 14.4-14.5 fix ``TF_r/R_r = 0.0325``;
14.6-14.7 use the full Brixius motion-resistance ratio. Every later part uses this
library's own earlier results (e.g. 14.5(b)-(g) run at the computed 14.5(a) pull), never
the book's printed answers.

14.7 also asks how one would choose ``G_f/G_r``: so that the front and rear wheels would
roll at the same speed with equal slip, ``G_f/G_r = r_f/r_r`` (0.7590 for these tyres;
the speed relation of eq. 14.20 then gives ``s_f = s_r``), see :func:`matched_front_ratio`.
"""

from .. import statics
from ..units import deg, kN, rpm
from .core import BY_CONSTRUCTION_NOTE, Answer, problem

# The book's values, kept for callers; the solvers read theirs from the inputs.
ALPHA = 15 * deg  # drawbar force inclination, downward
CI = 1750e3  # Pa, firm soil
RHO_SIMPLE = 0.0325  # TF_r/R_r of problems 14.4-14.5

_ROUNDED_PS = (
    "the book's own geometry gives {:.3f} kN; the printed value is consistent with "
    "rounded intermediates (EQUATIONS.md sec. 14; TIRE_DEFLECTION.md)"
)
_RR_NOTE = (
    "the printed Rf + Rr = 107.940 kN but W_t + P sin(alpha) = 107.942 kN (vertical "
    "balance, eq. 14.15); the printed Rr is 0.002 kN low"
)


def matched_front_ratio(tractor):
    """G_f/G_r that makes the front and rear slips equal: r_f / r_r (problem 14.7)."""
    return tractor.r_f / tractor.r_r


def _front_lift(t, inp, problem_id, printed):
    """Parts (a)-(b) of 14.4 and 14.5: the pull that just lifts the front wheels (eq. 14.21)
    with the hitch of ``t``, its :class:`Answer`, and the traction check there (eq. 14.22)."""
    alpha, rho = inp.drawbar_angle, inp.rear_resistance_ratio
    lim = statics.stability_limited_pull(t, drawbar_angle=alpha, rear_resistance_ratio=rho)
    chk = statics.traction_check(
        t, lim.pull, drawbar_angle=alpha, cone_index=inp.cone_index, rear_resistance_ratio=rho
    )
    pull = Answer(
        f"{problem_id}a.Ps_cos_alpha",
        printed,
        lim.pull / kN,
        "kN",
        rel_tol=5e-4,
        note=_ROUNDED_PS.format(lim.pull / kN),
    )
    return lim, chk, pull


@problem("14.4")
def p14_4(t, inp):
    """Stability-limited pull (eq. 14.21) and the traction check (eq. 14.22)."""
    _, chk, pull = _front_lift(t.with_hitch("standard"), inp, "14.4", "144.864")
    return [
        pull,
        Answer(
            "14.4b.traction_sufficient",
            False,
            bool(chk.sufficient),
            note=f"required mu_g = {chk.mu_required:.3f} > mu_max = {chk.mu_max:.3f}",
        ),
    ]


@problem("14.5")
def p14_5(t, inp):
    """Raised hitch: stability limit, slip, engine and axle speeds, powers, efficiencies."""
    tr = t.with_hitch("raised")
    lim, chk, pull = _front_lift(tr, inp, "14.5", "105.540")
    alpha, ci, rho = inp.drawbar_angle, inp.cone_index, inp.rear_resistance_ratio
    op = statics.operating_point(
        tr,
        lim.pull,
        inp.gear_14_5,
        drawbar_angle=alpha,
        cone_index=ci,
        rear_resistance_ratio=rho,
        front_resistance_ratio=0.0,
    )
    from_a = "computed at this library's 14.5(a) pull, not the printed one"
    return [
        pull,
        Answer(
            "14.5b.traction_sufficient",
            True,
            bool(chk.sufficient),
            note=f"required mu_g = {chk.mu_required:.4f} < mu_max = {chk.mu_max:.4f}",
        ),
        Answer("14.5b.slip", "0.293", chk.slip, ""),
        Answer(
            "14.5c.torque_sufficient",
            True,
            op.status == "ok",
            note=f"engine torque needed {op.engine_torque:.1f} N m, at most "
            f"{t.drivetrain.engine.max_running_torque:.0f} N m while running (at or above "
            f"{t.drivetrain.engine.lowest_speed / rpm:.0f} rpm)",
        ),
        Answer(
            "14.5c.engine_speed",
            "1827.2",
            op.engine_speed / rpm,
            "rpm",
            rel_tol=5e-4,
            note="the printed speed follows from the printed 105.540 kN; "
            + from_a
            + f" ({lim.pull / kN:.3f} kN) it is {op.engine_speed / rpm:.2f} rpm",
        ),
        Answer("14.5c.axle_speed", "1.046", op.axle_speed_r, "rad/s"),
        Answer("14.5d.speed", "0.659", op.travel_speed, "m/s"),
        Answer("14.5e.engine_power", "120.38", op.engine_power / 1e3, "kW"),
        Answer("14.5e.axle_power", "102.32", op.axle_power / 1e3, "kW"),
        Answer(
            "14.5e.drawbar_power",
            "69.60",
            op.drawbar_power / 1e3,
            "kW",
            rel_tol=5e-4,
            note="69.60 kW needs s = 0.29293; the printed slip 0.293 and speed 0.659 m/s "
            "themselves give 69.59 kW (" + from_a + ")",
        ),
        Answer("14.5f.tractive_efficiency", "0.680", op.tractive_efficiency, ""),
        Answer("14.5g.power_delivery_efficiency", "0.578", op.power_delivery_efficiency, ""),
    ]


@problem("14.6")
def p14_6(t, inp):
    """Two-wheel drive, 30 kN pull in 7th gear, full Brixius rho; (b) on a 10 deg slope."""
    t2 = t.with_hitch("standard").two_wheel_drive()
    kw = dict(drawbar_angle=inp.drawbar_angle, cone_index=inp.cone_index)
    a = statics.operating_point(t2, inp.pull, inp.gear_14_6, **kw)
    b = statics.operating_point(t2, inp.pull, inp.gear_14_6, slope=inp.slope_14_6_deg * deg, **kw)
    a.raise_for_status()
    b.raise_for_status()
    return [
        Answer("14.6a.Rf", "34.178", a.R_f / kN, "kN"),
        Answer("14.6a.Rr", "73.762", a.R_r / kN, "kN", rel_tol=5e-4, note=_RR_NOTE),
        Answer(
            "14.6a.TFf",
            "1.590",
            a.TF_f / kN,
            "kN",
            note=BY_CONSTRUCTION_NOTE,
            by_construction=True,
        ),
        Answer(
            "14.6a.TFr",
            "3.488",
            a.TF_r / kN,
            "kN",
            note=BY_CONSTRUCTION_NOTE,
            by_construction=True,
        ),
        Answer("14.6a.Fr", "35.078", a.F_r / kN, "kN"),
        Answer("14.6a.sr", "0.074", a.s_r, ""),
        Answer("14.6a.speed", "1.977", a.travel_speed, "m/s"),
        Answer("14.6b.speed", "1.657", b.travel_speed, "m/s"),
    ]


@problem("14.7")
def p14_7(t, inp):
    """Four-wheel drive, G_f/G_r = 0.759, otherwise 14.6(a)."""
    t4 = t.with_hitch("standard").four_wheel_drive(inp.front_to_rear_ratio)
    op = statics.operating_point(
        t4, inp.pull, inp.gear_14_6, drawbar_angle=inp.drawbar_angle, cone_index=inp.cone_index
    )
    op.raise_for_status()
    return [
        Answer("14.7.Rf", "34.197", op.R_f / kN, "kN"),
        Answer("14.7.Rr", "73.743", op.R_r / kN, "kN", rel_tol=5e-4, note=_RR_NOTE),
        Answer("14.7.TFf", "1.682", op.TF_f / kN, "kN"),
        Answer("14.7.TFr", "3.361", op.TF_r / kN, "kN"),
        Answer("14.7.Ff", "11.088", op.F_f / kN, "kN"),
        Answer("14.7.Fr", "23.955", op.F_r / kN, "kN"),
        Answer("14.7.sf", "0.0425", op.s_f, ""),
        Answer("14.7.sr", "0.0425", op.s_r, ""),
        Answer("14.7.speed", "2.043", op.travel_speed, "m/s"),
    ]
