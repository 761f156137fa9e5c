"""Plots of the statics (14.4--14.5) and measurement (14.10--14.11) results.

>>> import matplotlib.pyplot as plt
>>> from tractorlib import load_tractor, statics
>>> sweep = statics.axle_reactions(load_tractor(), [0.0, 40e3, 80e3])
>>> axes = plot_statics_sweep(sweep)[0].axes.figure.axes
>>> axes[-1].get_xlabel()
'drawbar pull P cos(alpha) (kN)'
>>> plt.close("all")
"""

from __future__ import annotations

import numpy as np

from .. import _validate as v
from ..errors import InputError
from ..measurement import cg_height_from_raised_weighing as h_of
from ..measurement import minimum_pendulum_period, pendulum_inertia
from ..traction import gross_traction_ratio
from ._common import _LIMIT, _UNIT_WORD, _axes, _axes_column, _instance, _quantity, _sweep

_SWEEPS = (
    "reactions:AxleReactions",
    "reactions:StabilityLimit",
    "forces:ForceSolution",
    "operating:OperatingPoint",
)

__all__ = [
    "plot_statics_sweep",
    "traction_ratio_curves",
    "raised_weighing_error_curve",
    "pendulum_inertia_curve",
]


def _default_y(res):
    slips = ("s_r", "s_f") if getattr(res, "four_wheel_drive", False) else ("s_r",)
    if hasattr(res, "travel_speed"):  # OperatingPoint
        return ("R_f", "R_r", *slips, "tractive_efficiency", "travel_speed")
    if hasattr(res, "s_r"):  # ForceSolution
        return ("R_f", "R_r", *slips)
    if hasattr(res, "pull"):  # StabilityLimit
        return ("pull",)
    return ("R_f", "R_r")


def plot_statics_sweep(res, x="drawbar_pull", y=None, ax=None):
    """Curves of a statics result over a 1-D sweep (secs 14.4--14.5), infeasible points as gaps.

    Draws the ``y`` fields of an :class:`~tractorlib.reactions.AxleReactions`,
    :class:`~tractorlib.reactions.StabilityLimit`, :class:`~tractorlib.forces.ForceSolution`
    or :class:`~tractorlib.operating.OperatingPoint` against ``x``, in kN, %, km/h, kW, deg
    (the fields are SI). The fields are grouped by unit, one Axes per unit, stacked. Points
    whose ``status`` is not ``"ok"`` are left out (gaps in the curves) and shaded, with the
    limit they name in the legend. A scalar result has nothing to sweep and raises
    :class:`~tractorlib.errors.InputError`; draw one point as a free body with
    :func:`tractorlib.drawing.free_body_diagram` instead.

    Parameters
    ----------
    res : AxleReactions, StabilityLimit, ForceSolution or OperatingPoint -- from 1-D input
    x : str or (str, array_like)
        A field of ``res`` (default ``"drawbar_pull"``), or a name and the swept values in
        SI units, e.g. ``("slope", slopes)`` for a sweep of slopes (rad, drawn in deg)
    y : str or sequence of str, optional
        Fields to draw. Default: ``R_f``, ``R_r``; plus the slips for a force solution;
        plus tractive efficiency and travel speed for an operating point; ``pull`` for a
        stability limit
    ax : Axes or sequence of Axes, optional -- one per unit of ``y``

    Returns
    -------
    list of Artist -- the curves (in the order of ``y``), then the shaded infeasible spans

    Examples
    --------
    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> from tractorlib import load_tractor, statics
    >>> op = statics.operating_point(load_tractor(), np.linspace(0, 120e3, 25), 7)
    >>> art = plot_statics_sweep(op, y=("R_f", "R_r", "travel_speed"))
    >>> [a.get_ylabel() for a in {ln.axes: 0 for ln in art}]
    ['R_f, R_r (kN)', 'travel speed, eq. 14.25 (km/h)']
    >>> [t.get_text() for t in art[0].axes.get_legend().get_texts()]
    ['front reaction R_f', 'rear reaction R_r', 'traction exhausted (eq. 14.22)']
    >>> plt.close("all")
    """
    _instance(
        "res", res, _SWEEPS, "an AxleReactions, StabilityLimit, ForceSolution or OperatingPoint"
    )
    status = np.asarray(getattr(res, "status", "ok"))
    kind = type(res).__name__
    if status.ndim != 1:
        raise InputError(
            "result",
            f"{kind} of shape {status.shape}",
            "a 1-D array sweep to plot (e.g. drawbar_pull=np.linspace(0, 100e3, 51)); "
            "draw a single point with tractorlib.drawing.free_body_diagram(tractor, result)",
        )
    if isinstance(x, str):
        xname, xs = x, getattr(res, x, None)
    elif isinstance(x, (tuple, list)) and len(x) == 2 and isinstance(x[0], str):
        xname, xs = x
    else:
        xname, xs = None, None
    try:
        xs = None if xs is None else np.asarray(v.finite("x", xs), dtype=float)
    except InputError:
        xs = None
    if xs is None or np.shape(xs) != status.shape:
        raise InputError("x", v._describe(x), f"a field of {kind} or (name, {status.size} values)")
    if np.ptp(xs) == 0:
        raise InputError("x", f"{xname} (constant here)", "the swept input, e.g. ('slope', s)")
    xlabel, xunit, kx = _quantity(xname)
    xs = xs * kx
    groups = {}
    try:
        names = [y] if isinstance(y, str) else list(_default_y(res) if y is None else y)
    except TypeError:
        names = []
    fields = set(vars(res)) | {n for n in dir(type(res)) if not n.startswith("_")}
    good = [n for n in names if isinstance(n, str) and n in fields]
    if not names or len(good) != len(names) or len(names) > 12:
        raise InputError("y", v._describe(y), f"None or 1 to 12 field names of {kind}")
    for name in names:
        groups.setdefault(_quantity(name)[1], []).append(name)
    axes = _axes_column(ax, len(groups), (6, 1.2 + 1.9 * len(groups)))
    ok = status == "ok"
    art = []
    for a, (unit, group) in zip(axes, groups.items()):
        for name in group:
            label, _, k = _quantity(name)
            vals = np.broadcast_to(np.asarray(getattr(res, name), dtype=float), xs.shape)
            art += a.plot(xs, np.where(ok, vals * k, np.nan), label=label)
        symbols = ", ".join(group) if max(map(len, group)) <= 5 else _UNIT_WORD.get(unit, "value")
        a.set_ylabel(f"{_quantity(group[0])[0] if len(group) == 1 else symbols} ({unit})")

    def edge(i, k):  # shading edge between a failed point i and its neighbour k
        return xs[i] if not 0 <= k < xs.size else xs[k] if ok[k] else 0.5 * (xs[i] + xs[k])

    starts = np.flatnonzero(np.r_[True, status[1:] != status[:-1]])
    seen = set()
    for i, j in zip(starts, np.r_[starts[1:], status.size] - 1):
        word = str(status[i])
        if word == "ok":
            continue
        label, color = _LIMIT.get(word, (word, "tab:cyan"))
        for n, a in enumerate(axes):
            first = n == 0 and word not in seen
            span = a.axvspan(edge(i, i - 1), edge(j, j + 1), color=color, alpha=0.2, lw=0)
            span.set_label(label if first else "_nolegend_")
            art.append(span)
        seen.add(word)
    for a in axes:
        a.legend(fontsize=8)
    axes[-1].set_xlabel(f"{xlabel} ({xunit})")
    return art


def traction_ratio_curves(mobility_numbers, slip=None, ax=None):
    """Gross traction ratio against slip (eq. 14.22, radial tyres), one curve per ``B_n``,
    each with its ceiling ``mu_max`` dashed.

    Parameters
    ----------
    mobility_numbers : sequence of float -- B_n, 1 to 20 values, each 0 < B_n <= 1e6
    slip : array_like, optional -- 1-D, 0 <= s < 1; default 0 to 0.6
    ax : Axes, optional

    Returns
    -------
    list of Line2D

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> [ln.get_label() for ln in traction_ratio_curves([20, 50])[::2]]
    ['B_n = 20', 'B_n = 50']
    >>> plt.close("all")
    """
    bns = _sweep("mobility_numbers", mobility_numbers, most=20)
    v.in_range("mobility_numbers", bns, 0.0, 1e6, lo_open=True)
    s = np.linspace(0.0, 0.6, 61) if slip is None else _sweep("slip", slip)
    v.fraction("slip", s)
    ax = _axes(ax)
    lines = []
    for j, bn in enumerate(bns):
        lines += ax.plot(s * 100, gross_traction_ratio(bn, s), color=f"C{j}", label=f"B_n = {bn:g}")
        top = gross_traction_ratio(bn, 1.0 - 1e-12)
        lines.append(ax.axhline(top, color=f"C{j}", ls=":", lw=0.8))
    ax.set_xlabel("slip s (%)")
    ax.set_ylabel("gross traction ratio mu_g = F/R (-)")
    ax.set_title("traction saturates with slip (eq. 14.22); dotted: mu at s -> 1", fontsize=10)
    ax.legend()
    return lines


# ------------------------------------------------------------ measurement (14.10-14.11)
def raised_weighing_error_curve(
    cg_ahead, weight, raised_front_load, wheelbase, front_radius, rear_radius, heights, **kw
):
    """Error in the CG height of eq. 14.60 caused by a scale error, against the lift height.

    The rear-axle reading is taken ``scale_error`` too high (so ``R'_f`` that much too low);
    arguments as :func:`tractorlib.measurement.cg_height_from_raised_weighing`, with
    ``heights`` (m, 1 to 1000 values) the front wheel-centre heights ``n`` to try.
    Keywords: ``scale_error`` (N, 0 to 1e6, default 50) and ``ax``; no others.

    Returns
    -------
    list of Line2D

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> ln = raised_weighing_error_curve(1.1965, 99.9e3, 40.7e3, 2.675, 0.632, 0.846, [1.2, 1.6])
    >>> round(float(ln[0].get_ydata()[1]), 1)
    3.6
    >>> plt.close("all")
    """
    unknown = sorted(set(kw) - {"scale_error", "ax"})
    if unknown:
        raise InputError(
            unknown[0], v._describe(kw[unknown[0]]), "not a keyword here (scale_error, ax)"
        )
    err = v.in_range("scale_error", kw.get("scale_error", 50.0), 0.0, 1e6, "N", scalar=True)
    args = (cg_ahead, weight, raised_front_load, wheelbase, front_radius, rear_radius)
    for name, value in zip(("cg_ahead", "weight", "raised_front_load"), args[:3]):
        v.real(name, value, scalar=True)
    for name, value in zip(("wheelbase", "front_radius", "rear_radius"), args[3:]):
        v.real(name, value, scalar=True)
    n = _sweep("heights", heights, "m", most=1000)
    try:
        h0 = h_of(*args, n)
        dh = h_of(*args[:2], max(raised_front_load - err, 0.0), *args[3:], n) - h0
    except InputError as e:
        if e.name != "raised_height":
            raise
        raise InputError("heights", e.value, e.valid, "m") from None
    ax = _axes(kw.get("ax"))
    lines = ax.plot(n, np.asarray(dh) * 1e3, "o-")
    ax.set_xlabel("front wheel-centre height n (m)")
    ax.set_ylabel("error in h (mm)")
    ax.set_title(f"effect of a {err:g} N scale error on the CG height (eq. 14.60)", fontsize=10)
    return lines


def pendulum_inertia_curve(mass, pivot_to_cg, gravity, measured_period, periods=None, ax=None):
    """Inertia about the CG (eqs 14.61--14.62) against the pendulum period, the measured
    period marked. ``periods`` (s, 1 to 1000 values) default from just above the shortest
    possible period (:func:`tractorlib.measurement.minimum_pendulum_period`) to 4.5 s;
    ``mass``, ``pivot_to_cg``, ``gravity`` and ``measured_period`` (0 < T <= 1000 s) are
    single numbers, as :func:`tractorlib.measurement.pendulum_inertia` takes them.

    Returns
    -------
    list of Line2D -- the curve and the measured-period line

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> lines = pendulum_inertia_curve(10188.0, 2.0087, 9.806, 3.694)
    >>> lines[0].axes.get_ylabel()
    'I_yyt (1000 kg m^2)'
    >>> plt.close("all")
    """
    for name, value in (("mass", mass), ("pivot_to_cg", pivot_to_cg), ("gravity", gravity)):
        v.real(name, value, scalar=True)
    measured_period = v.in_range(
        "measured_period", measured_period, 0.0, 1e3, "s", lo_open=True, scalar=True
    )
    t_min = minimum_pendulum_period(pivot_to_cg, gravity)
    if t_min > 999.0:
        raise InputError(
            "gravity",
            gravity,
            f"large enough that the shortest period (here {t_min:.3g} s, with pivot_to_cg = "
            f"{pivot_to_cg:g} m) is under 1000 s",
            "m/s^2",
        )
    if periods is None:
        T = np.linspace(t_min + 0.05, max(4.5, t_min + 0.1), 60)
    else:
        T = _sweep("periods", periods, "s", most=1000)
    try:
        inertia = pendulum_inertia(T, mass, pivot_to_cg, gravity)
    except InputError as e:
        if e.name != "period":
            raise
        raise InputError("periods", e.value, e.valid, "s") from None
    ax = _axes(ax)
    lines = ax.plot(T, np.asarray(inertia) / 1e3)
    lines.append(
        ax.axvline(
            measured_period, color="k", lw=0.8, ls="--", label=f"measured, {measured_period:g} s"
        )
    )
    ax.set_xlabel("period T (s)")
    ax.set_ylabel("I_yyt (1000 kg m^2)")
    ax.set_title(f"pendulum period and inertia (shortest period {t_min:.3f} s)", fontsize=10)
    ax.legend()
    return lines
