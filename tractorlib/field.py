"""Measured field trials next to the model: predicted slip, tractive efficiency and speed.

A :class:`FieldTrial` holds what a field paper reports for one soil: the cone index, the
drawbar pull, the rear slip, the tractive efficiency and the travel speed, each with its
spread where published. :func:`compare_field` puts the model's numbers beside them: at the
measured pull and cone index it solves the force balance of eq. 14.20
(:func:`~tractorlib.forces.solve_forces`) and reports

* the rear slip ``s_r``;
* the tractive efficiency ``drawbar power / axle power``. With the axle speeds
  ``v / (r_i (1 - s_i))`` (eq. 14.25), the axle power is ``v sum F_i / (1 - s_i)``, so the
  efficiency is ``P cos(alpha) / sum_i F_i / (1 - s_i)``: it needs neither the gear nor the
  engine (the same number as :func:`~tractorlib.statics.operating_point` gives);
* the travel speed ``v0 (1 - s_r)``, with ``v0 = v_measured / (1 - s_measured)`` the
  no-slip speed the measured pair implies: the papers do not report the gear, so this tests
  the predicted slip's effect on speed only, not the drive line.

:func:`load_field_trials` reads the trials from a TOML file (``data/kim2022.toml``: Kim et
al. 2022, a TX58 ploughing three soils).

Examples
--------
>>> from tractorlib.spec import TX58_SPEC, load_spec, tractor_from_spec
>>> trials = load_field_trials(KIM2022)
>>> [t.soil for t in trials]
['sandy loam', 'loam', 'clay loam']
>>> c = compare_field(tractor_from_spec(load_spec(TX58_SPEC)).tractor, trials)
>>> row = c.table()[0]
>>> row["soil"], row["slip"], round(row["slip_model"], 3)
('sandy loam', 0.095, 0.042)
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, fields

import numpy as np

from . import _validate as v
from ._datareader import Reader
from .datafile import _source
from .errors import InputError
from .forces import solve_forces
from .spec import ASSUMED, DATA, SpecSheet, tractor_from_spec
from .tractor import Tractor

__all__ = [
    "FieldTrial",
    "FieldComparison",
    "FieldVariants",
    "load_field_trials",
    "compare_field",
    "field_variants",
    "KIM2022",
]

#: Kim et al. (2022), TX58 on three soils (top-level ``data/`` of a checkout).
KIM2022 = DATA / "kim2022.toml"


def _sd(name, value, unit=""):
    return None if value is None else v.nonnegative(name, value, unit, scalar=True)


@dataclass(frozen=True)
class FieldTrial:
    """One soil's measured means (SI; ``*_sd`` the standard deviations, None if not given).

    Parameters
    ----------
    soil : str
    cone_index : float -- Pa, > 0
    drawbar_pull : float -- N, > 0
    slip : float -- rear slip, 0 <= s < 1
    tractive_efficiency : float -- 0 < TE <= 1
    travel_speed : float -- m/s, > 0
    drawbar_pull_sd, slip_sd, tractive_efficiency_sd : float or None
    """

    soil: str
    cone_index: float
    drawbar_pull: float
    slip: float
    tractive_efficiency: float
    travel_speed: float
    drawbar_pull_sd: float | None = None
    slip_sd: float | None = None
    tractive_efficiency_sd: float | None = None

    def __post_init__(self):
        def keep(name, value):
            object.__setattr__(self, name, value)

        if not isinstance(self.soil, str) or not self.soil.strip():
            raise InputError("soil", v._describe(self.soil), "a non-empty string")
        keep("cone_index", v.positive("cone_index", self.cone_index, "Pa", scalar=True))
        keep("drawbar_pull", v.positive("drawbar_pull", self.drawbar_pull, "N", scalar=True))
        keep("slip", v.in_range("slip", self.slip, 0.0, 1.0, hi_open=True, scalar=True))
        keep(
            "tractive_efficiency",
            v.in_range(
                "tractive_efficiency", self.tractive_efficiency, 0.0, 1.0, lo_open=True, scalar=True
            ),
        )
        keep(
            "travel_speed",
            v.in_range(
                "travel_speed", self.travel_speed, 0.0, 50.0, "m/s", lo_open=True, scalar=True
            ),
        )
        keep("drawbar_pull_sd", _sd("drawbar_pull_sd", self.drawbar_pull_sd, "N"))
        keep("slip_sd", _sd("slip_sd", self.slip_sd))
        keep("tractive_efficiency_sd", _sd("tractive_efficiency_sd", self.tractive_efficiency_sd))


def load_field_trials(path):
    """Read ``[[trial]]`` tables of a field-data TOML file (keys with units, as
    ``data/kim2022.toml``).

    Parameters
    ----------
    path : str or path-like

    Returns
    -------
    tuple of FieldTrial

    Examples
    --------
    >>> round(load_field_trials(KIM2022)[2].cone_index / 1e3, 1)
    864.7
    """

    path = _source(path, "field data file")
    rd = Reader(path)
    data = rd.parse()
    rd.check(data, "", {"source": "table", "trial": "table"})
    trials = data.get("trial")
    if not isinstance(trials, list) or not trials or not all(isinstance(t, dict) for t in trials):
        raise rd.fail("trial", "missing: expected one or more [[trial]] tables")
    spec = {
        "soil": "text",
        "cone_index": "pressure",
        "cone_index_layers": ("list", "pressure"),
        "drawbar_pull": "force",
        "drawbar_pull_sd": "force",
        "slip": "number",
        "slip_sd": "number",
        "tractive_efficiency": "number",
        "tractive_efficiency_sd": "number",
        "travel_speed_kmh": "number",
        "tillage_depth": "length",
        "moisture_percent": "number",
        "plasticity_index": "number",
    }
    out = []
    for i, t in enumerate(trials):
        where = f"trial[{i}]"
        rd.check(t, where, spec)
        out.append(
            rd.call(
                FieldTrial,
                soil=rd.value(t, "soil", "text", where),
                cone_index=rd.qty(t, "cone_index", "pressure", where),
                drawbar_pull=rd.qty(t, "drawbar_pull", "force", where),
                slip=rd.value(t, "slip", "number", where),
                tractive_efficiency=rd.value(t, "tractive_efficiency", "number", where),
                travel_speed=rd.value(t, "travel_speed_kmh", "number", where) / 3.6,
                drawbar_pull_sd=rd.qty(t, "drawbar_pull_sd", "force", where, required=False),
                slip_sd=rd.value(t, "slip_sd", "number", where, required=False),
                tractive_efficiency_sd=rd.value(
                    t, "tractive_efficiency_sd", "number", where, required=False
                ),
                _where=where,
            )
        )
    return tuple(out)


@dataclass(frozen=True)
class FieldComparison:
    """Measured and predicted values, trial by trial.

    Attributes
    ----------
    trials : tuple of FieldTrial
    status : ndarray of str -- the force solution's status per trial
    slip, tractive_efficiency, travel_speed : ndarray -- predicted per trial (read-only;
        NaN where the status is not "ok")
    cone_index_factor : float -- the factor the model's cone index had (1 unless calibrated)
    """

    trials: tuple
    status: np.ndarray
    slip: np.ndarray
    tractive_efficiency: np.ndarray
    travel_speed: np.ndarray
    cone_index_factor: float = 1.0

    def table(self):
        """Rows of dicts: the measured values, the model's (``*_model``) and the errors
        (``slip_error`` in slip points; ``*_rel_error`` relative)."""
        out = []
        for i, tr in enumerate(self.trials):
            row = {f.name: getattr(tr, f.name) for f in fields(tr)}
            row["status"] = str(self.status[i])
            row["slip_model"] = float(self.slip[i])
            row["slip_error"] = self.slip[i] - tr.slip
            row["slip_rel_error"] = self.slip[i] / tr.slip - 1 if tr.slip else math.nan
            row["tractive_efficiency_model"] = float(self.tractive_efficiency[i])
            row["tractive_efficiency_error"] = self.tractive_efficiency[i] - tr.tractive_efficiency
            row["travel_speed_model"] = float(self.travel_speed[i])
            row["travel_speed_rel_error"] = self.travel_speed[i] / tr.travel_speed - 1
            row["slip_in_sd"] = (self.slip[i] - tr.slip) / tr.slip_sd if tr.slip_sd else math.nan
            out.append(row)
        return out

    def text(self):
        """The comparison as fixed-width text (slip and efficiency in %, speed km/h)."""
        lines = [
            f"{'soil':11s} {'CI kPa':>7s} {'pull kN':>11s} {'slip %':>10s} {'model':>6s} "
            f"{'TE %':>7s} {'model':>6s} {'km/h':>5s} {'model':>6s}"
        ]
        for r in self.table():
            sd = lambda x, s: f"{x:.3g}" + ("" if s is None else f"±{s:.2g}")  # noqa: E731
            lines.append(
                f"{r['soil']:11s} {r['cone_index'] / 1e3:7.1f} "
                f"{sd(r['drawbar_pull'] / 1e3, r['drawbar_pull_sd'] and r['drawbar_pull_sd'] / 1e3):>11s} "
                f"{sd(100 * r['slip'], r['slip_sd'] and 100 * r['slip_sd']):>10s} "
                f"{100 * r['slip_model']:6.2f} "
                f"{sd(100 * r['tractive_efficiency'], r['tractive_efficiency_sd'] and 100 * r['tractive_efficiency_sd']):>7s} "
                f"{100 * r['tractive_efficiency_model']:6.1f} {3.6 * r['travel_speed']:5.2f} "
                f"{3.6 * r['travel_speed_model']:6.2f}"
            )
        return "\n".join(lines)


def compare_field(tractor, trials, drawbar_angle=0.0, cone_index_factor=1.0):
    """The model at each trial's measured pull and cone index (see the module notes).

    Parameters
    ----------
    tractor : Tractor
    trials : list of FieldTrial
    drawbar_angle : float
        rad (as in :func:`~tractorlib.statics.solve_forces`; 0: a level pull).
    cone_index_factor : float
        k multiplying each measured cone index (a calibrated soil,
        :func:`~tractorlib.calibration.calibrate_soil`), 0 < k <= 1000.

    Returns
    -------
    FieldComparison
    """

    v.instance("tractor", tractor, Tractor, "a Tractor")
    if not isinstance(trials, (list, tuple)) or not trials:
        raise InputError("trials", v._describe(trials), "a non-empty list of FieldTrial")
    for tr in trials:
        v.instance("trials", tr, FieldTrial, "a list of FieldTrial")
    alpha = v.finite("drawbar_angle", drawbar_angle, "rad", scalar=True)
    v.slope_and_drawbar_angle(0.0, alpha)
    k = v.in_range("cone_index_factor", cone_index_factor, 0.0, 1000.0, lo_open=True, scalar=True)
    pulls = np.array([tr.drawbar_pull for tr in trials])
    ci = np.array([k * tr.cone_index for tr in trials])
    sol = solve_forces(tractor, pulls, drawbar_angle=alpha, cone_index=ci)
    status = np.atleast_1d(np.asarray(sol.status)).astype(str)
    ok = status == "ok"

    def arr(x):
        return np.broadcast_to(np.asarray(x, dtype=float), pulls.shape)

    s_r, s_f, F_r, F_f = (arr(getattr(sol, n)) for n in ("s_r", "s_f", "F_r", "F_f"))
    with np.errstate(invalid="ignore", divide="ignore"):
        thrust = np.where(ok, F_r / (1 - s_r) + F_f / (1 - s_f), np.nan)
        te = np.where(ok, pulls / thrust, np.nan)
    v0 = np.array([tr.travel_speed / (1 - tr.slip) for tr in trials])
    speed = np.where(ok, v0 * (1 - s_r), np.nan)
    s_r = np.where(ok, s_r, np.nan)
    arrays = [np.array(a) for a in (status, s_r, te, speed)]
    for a in arrays:
        a.setflags(write=False)
    return FieldComparison(tuple(trials), *arrays, k)


@dataclass(frozen=True)
class FieldVariants:
    """The field comparison repeated with the spec sheet's unreported values changed.

    Attributes
    ----------
    labels : tuple of str -- one per variant (the first is the sheet as it is, "as assumed")
    comparisons : tuple of FieldComparison
    """

    labels: tuple
    comparisons: tuple

    def table(self):
        """Rows of dicts: the variant, then per soil the predicted slip and tractive
        efficiency, and the mean relative slip error over the soils."""
        out = []
        for label, c in zip(self.labels, self.comparisons):
            row = {"variant": label}
            for r in c.table():
                row[f"slip {r['soil']}"] = r["slip_model"]
                row[f"TE {r['soil']}"] = r["tractive_efficiency_model"]
            errs = [r["slip_rel_error"] for r in c.table()]
            row["mean slip error"] = float(np.mean(errs))
            out.append(row)
        return out

    def text(self):
        """The table as text: predicted slip % per soil, then the mean relative error."""
        soils = [tr.soil for tr in self.comparisons[0].trials]
        measured = " ".join(f"{100 * tr.slip:>10.3g}" for tr in self.comparisons[0].trials)
        head = f"{'variant':28s} " + " ".join(f"{s[:10]:>10s}" for s in soils) + "  mean error"
        lines = [head, f"{'measured slip %':28s} {measured}"]
        for row in self.table():
            cells = " ".join(f"{100 * row[f'slip {s}']:>10.3g}" for s in soils)
            lines.append(f"{row['variant'][:28]:28s} {cells}  {row['mean slip error']:+10.1%}")
        return "\n".join(lines)


def field_variants(spec, trials, variants, drawbar_angle=0.0):
    """:func:`compare_field` for the spec-built tractor and for each variant of its sheet.

    Parameters
    ----------
    spec : SpecSheet
    trials : list of FieldTrial
    variants : dict
        Label -> a dict of :class:`~tractorlib.spec.SpecSheet` fields to change (for
        example ``{"mass 4072 kg": {"mass": 4072.0}}``), or values of the builder's
        assumptions (:data:`tractorlib.spec.ASSUMED`, passed as ``overrides``, e.g.
        ``{"deflection_ratio": 0.18}``); the key ``"drawbar_angle"`` (rad) changes the pull's
        angle instead.
    drawbar_angle : float
        rad, for the sheet as it is and every variant that does not set its own.

    Returns
    -------
    FieldVariants

    Examples
    --------
    >>> from tractorlib.spec import TX58_SPEC, load_spec
    >>> fv = field_variants(load_spec(TX58_SPEC), load_field_trials(KIM2022),
    ...                     {"mass 4072 kg": {"mass": 4072.0}})
    >>> fv.labels
    ('as assumed', 'mass 4072 kg')
    """

    v.instance("spec", spec, SpecSheet, "a SpecSheet")
    if not isinstance(variants, dict):
        raise InputError("variants", v._describe(variants), "a dict label -> field changes")
    labels, out = (
        ["as assumed"],
        [compare_field(tractor_from_spec(spec).tractor, trials, drawbar_angle)],
    )

    names = {f.name for f in dataclasses.fields(SpecSheet)} | {"drawbar_angle"} | set(ASSUMED)
    for label, changes in variants.items():
        if not isinstance(label, str) or not isinstance(changes, dict):
            raise InputError("variants", v._describe(variants), "a dict str -> dict")
        bad = set(changes) - names
        if bad:
            raise InputError(
                "variants",
                v._describe(variants),
                f"changes of SpecSheet fields, assumptions of tractorlib.spec.ASSUMED or "
                f"drawbar_angle ({sorted(bad)} are none of these)",
            )
        changes = dict(changes)
        angle = changes.pop("drawbar_angle", drawbar_angle)
        sheet = {f.name for f in dataclasses.fields(SpecSheet)}
        overrides = {k: changes.pop(k) for k in list(changes) if k not in sheet}
        t = tractor_from_spec(dataclasses.replace(spec, **changes), overrides).tractor
        labels.append(label)
        out.append(compare_field(t, trials, angle))
    return FieldVariants(tuple(labels), tuple(out))
