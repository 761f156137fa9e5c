"""Solving a grid of ballasted tractors in one call (the engine of :func:`ballast_study`).

The ballasted tractors of a study differ only in weight and CG, so a duck-typed stand-in
(:class:`_TractorGrid`) carrying those as arrays goes through the library's vectorised
operating-point solver at once (weights, CGs and tolerances are per point throughout the
solver); :func:`_op_duty` does so under a duty's mode (a pull, a target speed or a target
power). :class:`_RideGrid` is a ride model holding arrays.
Private: the public names are in :mod:`tractorlib.design.study`.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..bounce_pitch import RideModel
from ..statics import operating_point
from ..tractor import Tractor


class _TractorGrid(Tractor):
    """The base tractor with array weight and CG: what the statics read of a tractor.

    A :class:`~tractorlib.tractor.Tractor` (the statics accept only those) built without
    the dataclass' scalar checks: every field is the base tractor's (checked when it was
    made), the weight, mass and CG are arrays of the ballasted set-ups (checked by
    :func:`~tractorlib.design.ballast.mass_properties`). Compared and hashed by identity.
    """

    weight = None  # a stored array here, not the base class' property m g
    __eq__ = object.__eq__
    __hash__ = object.__hash__

    def __init__(self, t, weight, cg_ahead, cg_height):
        for f in dataclasses.fields(Tractor):
            object.__setattr__(self, f.name, getattr(t, f.name))
        for name, value in (
            ("weight", weight),
            ("mass", weight / t.gravity),
            ("cg_ahead", cg_ahead),
            ("cg_height", cg_height),
        ):
            object.__setattr__(self, name, value)


_OP_FIELDS = (
    "R_f",
    "R_r",
    "s_r",
    "s_f",
    "rho_r",
    "travel_speed",
    "drawbar_power",
    "tractive_efficiency",
    "power_delivery_efficiency",
    "engine_power",
)


def _op_flat(t, weight, l, h, pull, gear, duty):
    """Operating points of flat arrays of set-ups, in one vectorised call; dict of flat
    arrays and status."""
    kw = dict(slope=duty.slope, drawbar_angle=duty.drawbar_angle, cone_index=duty.cone_index)
    op = operating_point(_TractorGrid(t, weight, l, h), pull, gear, **kw)
    return {k: np.asarray(getattr(op, k), float) for k in _OP_FIELDS} | {
        "status": np.asarray(op.status)
    }


def _op_duty(t, weight, l, h, duty):
    """The operating point under the duty's mode (pull, target speed or target power)."""
    if duty.mode == "pull":
        out = _op_flat(t, weight, l, h, float(duty.drawbar_pull), duty.gear, duty)
        out["gear"] = np.full(weight.shape, duty.gear)
        out["pull"] = np.full(weight.shape, float(duty.drawbar_pull))
        return out
    if duty.mode == "power":
        pull = np.full(weight.shape, duty.drawbar_power / 2.0)  # a first guess at 2 m/s
        for _ in range(8):  # fixed point P = power / v(P): v changes slowly with P
            out = _op_flat(t, weight, l, h, pull, duty.gear, duty)
            ok = out["status"] == "ok"
            new = np.where(ok, duty.drawbar_power / out["travel_speed"], pull * 0.7)
            if np.all(np.abs(new - pull) <= 1e-9 * pull):
                break
            pull = new
        out = _op_flat(t, weight, l, h, pull, duty.gear, duty)
        out["gear"] = np.full(weight.shape, duty.gear)
        out["pull"] = pull
        return out
    best, err = None, np.full(weight.shape, np.inf)
    for g in range(1, len(t.drivetrain.gear_ratios) + 1):
        o = _op_flat(t, weight, l, h, float(duty.drawbar_pull), g, duty)
        e = np.where(o["status"] == "ok", np.abs(o["travel_speed"] - duty.travel_speed), np.inf)
        o["gear"] = np.full(weight.shape, g)
        if best is None:
            best = o
        take = e < err
        for k in best:
            best[k] = np.where(take, o[k], best[k])
        err = np.minimum(err, e)
    best["pull"] = np.full(weight.shape, float(duty.drawbar_pull))
    return best


class _RideGrid(RideModel):
    """A :class:`RideModel` holding arrays (one model per set-up), for eq. 14.44."""

    def __post_init__(self):  # the fields were checked where they were computed
        pass
