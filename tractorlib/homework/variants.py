"""Variants of the homework: the whole problem chain with new data, drawn from a seed.

A variant draws a "true" tractor (weight, CG, pitch inertia) and *simulates the
measurements* of 14.1--14.2 from it, rounded to the digits the book prints, so the
weighings and the period are always consistent. It then draws every later problem's inputs
(hitch, drawbar angle, soil, gears, pull, slopes, G_f/G_r, stiffnesses, turn, loader)
within ranges around the book's. A draw is kept only if every problem stays meaningful:

* 14.5: traction suffices at the raised-hitch limit and the engine has the torque in the
  drawn gear (the book asks the student to *show* both);
* 14.6--14.7: all three operating points exist (no wheel lift, traction and torque enough);
* verdicts are not knife-edge: the pitch rate of 14.8, the speed of 14.11, the required
  traction of 14.4(b) and K_us of 14.10 each differ from their thresholds by >= 3 %;

otherwise the next draw of the same seeded generator is tried, so a seed always gives the
same variant. Seed ``None`` is the book's own data.

>>> v = variant(7)
>>> v == variant(7), v.inputs == variant(8).inputs
(True, False)
>>> sorted(v.answers) == sorted(variant(None).answers)
True
"""

from __future__ import annotations

import math
import random
import warnings
from dataclasses import dataclass, field
from functools import cached_property, lru_cache
from types import MappingProxyType

from .. import _validate as _v
from .. import handling, measurement, stability, statics
from ..datafile import load_tractor
from ..errors import PhysicalLimitError
from ..tractor import Tractor
from ..units import deg, kN, mm
from .core import find_answer
from .inputs import BOOK, HomeworkInputs, homework_tractor
from .solve import answers_by_id

__all__ = ["Variant", "variant", "as_variant", "draw_inputs", "MAX_DRAWS", "MARGIN"]

#: give up after this many rejected draws (never reached in practice: ~2 draws on average)
MAX_DRAWS = 500
#: minimum relative distance of a verdict's quantity from its threshold
MARGIN = 0.03


@dataclass(frozen=True)
class Variant:
    """One variant of the problem set.

    Attributes
    ----------
    seed : int or None -- None is the book's data
    inputs : HomeworkInputs
    answers : mapping id -> Answer, read-only (``computed`` in the book's units;
        ``printed`` is the book's value, meaningful only for the book's variant)

    A variant is cached and shared: its ``answers`` are a read-only mapping
    (``types.MappingProxyType``) of frozen Answers, so no caller can change what a later
    ``variant(seed)`` hands out.

    >>> variant(7).answers["14.1a.l"] = None
    Traceback (most recent call last):
    ...
    TypeError: 'mappingproxy' object does not support item assignment
    """

    seed: int | None
    inputs: HomeworkInputs
    answers: MappingProxyType = field(compare=False, repr=False)

    def __post_init__(self):
        object.__setattr__(self, "answers", MappingProxyType(dict(self.answers)))

    @property
    def is_book(self):
        return self.seed is None

    @cached_property
    def tractor(self):
        """The homework tractor with this variant's measurements and settings."""
        return homework_tractor(self.inputs)

    def value(self, answer_id):
        """The computed answer (float, bool or str) for ``answer_id`` (an
        :class:`~tractorlib.errors.InputError` naming the nearest ids if there is none)."""
        return find_answer(self.answers, answer_id).computed

    def rows(self):
        """JSON-ready answer rows: id, computed value, unit."""
        return [
            {
                "id": a.id,
                "computed": a.computed
                if isinstance(a.computed, (bool, str))
                else float(a.computed),
                "unit": a.unit,
            }
            for a in self.answers.values()
        ]


def _pick(rng, lo, hi, step):
    """A uniform draw from lo, lo + step, ..., hi, rounded to the step's digits."""
    n = round((hi - lo) / step)
    digits = max(0, -math.floor(math.log10(step) + 1e-9))
    return round(lo + step * rng.randint(0, n), digits)


def _simulated_measurements(rng, base):
    """Draw a true tractor and return the 14.1-14.3 measurements it would give."""
    big_l, g = base.wheelbase, base.gravity
    weight = _pick(rng, 85.0, 115.0, 0.0001) * kN
    l = rng.uniform(0.40, 0.50) * big_l
    h = rng.uniform(0.12, 0.27)
    inertia = rng.uniform(24000.0, 33000.0)
    rf = round(weight * l / big_l / kN, 4)
    rr = round(weight / kN - rf, 4)
    n = _pick(rng, 1400.0, 1800.0, 10.0)
    slr_f = base.front.tire.static_loaded_radius
    slr_r = base.rear.tire.static_loaded_radius
    tan_lam = math.tan(measurement.raised_tilt_angle(big_l, slr_f, slr_r, n * mm))
    w = (rf + rr) * kN
    l_meas = rf * kN * big_l / w
    rf_raised = (l_meas * w - h * w * tan_lam) / (big_l + (slr_r - slr_f) * tan_lam)
    raised_rear = round((w - rf_raised) / kN, 4)
    pivot = _pick(rng, 2000.0, 2400.0, 10.0)
    ro = pivot * mm - h
    mass = w / g
    period = round(2 * math.pi * math.sqrt((inertia + mass * ro**2) / (w * ro)), 3)
    return dict(
        level_front_kN=rf,
        level_rear_kN=rr,
        raised_height_mm=n,
        raised_rear_kN=raised_rear,
        pivot_above_axle_mm=pivot,
        period_s=period,
        wheel_weight_kN=_pick(rng, 3.0, 4.2, 0.001),
        wheel_inertia_kg_m2=_pick(rng, 100.0, 140.0, 0.1),
    )


def draw_inputs(rng, base=None):
    """One unchecked draw of every input (see the module notes for the ranges).

    Parameters
    ----------
    rng : random.Random
        The generator the draw uses (seeded by :func:`variant`).
    base : Tractor, optional
        The tractor whose measurements are simulated (default: the homework tractor).
    """
    _v.instance("rng", rng, random.Random, "a random.Random generator")
    if base is not None:
        _v.instance("base", base, Tractor, "a Tractor")
    base = load_tractor() if base is None else base
    d = _simulated_measurements(rng, base)
    below = _pick(rng, 250.0, 420.0, 1.0)
    d.update(
        drawbar_angle_deg=_pick(rng, 8.0, 22.0, 1.0),
        hitch_behind_mm=_pick(rng, 820.0, 1000.0, 1.0),
        hitch_below_mm=below,
        hitch_raise_mm=_pick(rng, 200.0, min(350.0, below - 20.0), 50.0),
        cone_index_kPa=_pick(rng, 1200.0, 2200.0, 50.0),
        gear_14_5=rng.randint(2, 5),
        pull_kN=_pick(rng, 20.0, 40.0, 1.0),
        gear_14_6=rng.randint(5, 9),
        slope_14_6_deg=_pick(rng, 4.0, 12.0, 1.0),
        front_to_rear_ratio=_pick(rng, 0.700, 0.820, 0.001),
        slope_14_8_deg=_pick(rng, 8.0, 20.0, 1.0),
        theta_14_8_deg=_pick(rng, 10.0, 30.0, 1.0),
        pitch_rate_14_8=_pick(rng, 0.8, 2.4, 0.1),
        cornering_front_kN_per_rad=_pick(rng, 140.0, 200.0, 1.0),
        cornering_rear_kN_per_rad=_pick(rng, 130.0, 190.0, 1.0),
        turn_radius_m=_pick(rng, 5.0, 10.0, 0.5),
        turn_speed_m_s=_pick(rng, 4.5, 8.0, 0.1),
        front_tread_m=_pick(rng, 0.4, 0.6, 0.05),
        rear_tread_m=_pick(rng, 1.8, 2.2, 0.1),
        loader_weight_N=_pick(rng, 3000.0, 5000.0, 100.0),
        bucket_load_N=_pick(rng, 3000.0, 7000.0, 100.0),
        loader_ahead_m=_pick(rng, 1.8, 2.4, 0.05),
        loader_above_m=_pick(rng, 1.5, 2.0, 0.05),
    )
    return HomeworkInputs(**d)


def _far(x, threshold):
    return abs(x - threshold) >= MARGIN * abs(threshold)


def _plausible(inp):
    """The cheap tests, before the full solve: no knife-edge verdict, and traction enough
    at the raised-hitch limit of 14.5."""
    t = homework_tractor(inp)
    rate = stability.critical_pitch_rate(t, inp.theta_14_8_deg * deg, inp.slope_14_8_deg * deg)
    if not _far(inp.pitch_rate_14_8, rate):
        return False
    for loader in (None, inp.loader):
        us = stability.overturn_speed(t, inp.turn_radius_m, loader)
        if not _far(inp.turn_speed_m_s, us):
            return False
    kw = dict(drawbar_angle=inp.drawbar_angle, rear_resistance_ratio=inp.rear_resistance_ratio)
    for hitch in ("standard", "raised"):
        th = t.with_hitch(hitch)
        lim = statics.stability_limited_pull(th, **kw)
        chk = statics.traction_check(th, lim.pull, cone_index=inp.cone_index, **kw)
        if not _far(chk.mu_required, chk.mu_max) or (hitch == "raised" and not chk.sufficient):
            return False
    return abs(handling.understeer_coefficient(t)) >= 0.003


def _complete(answers):
    """Every answer finite, and the 14.5 questions that say "show that" answered yes."""
    for a in answers.values():
        c = a.computed
        if not isinstance(c, (bool, str)) and not math.isfinite(float(c)):
            return False
    return bool(
        answers["14.5b.traction_sufficient"].computed
        and answers["14.5c.torque_sufficient"].computed
    )


def _solve(inp):
    with warnings.catch_warnings():  # a rejected draw may pass through nan
        warnings.simplefilter("ignore", RuntimeWarning)
        return answers_by_id(inputs=inp)


def variant(seed=None):
    """The variant for ``seed`` (an int; ``None`` for the book's data). Deterministic.

    Raises
    ------
    InputError
        ``seed`` is not an int (``7.0``, ``"7"`` and ``True`` are refused) or None.

    >>> variant(None).value("14.1a.l") == variant().answers["14.1a.l"].computed
    True
    >>> variant("7")
    Traceback (most recent call last):
    ...
    tractorlib.errors.InputError: seed = '7' is invalid: must be an integer
    """
    if seed is not None:
        seed = _v.integer("seed", seed)  # before the cache: 7 and np.int64(7) are one
    return _variant(seed)


def as_variant(v):
    """``v`` as a :class:`Variant`: a Variant as it is, a seed (int) or None through
    :func:`variant`; anything else an :class:`~tractorlib.errors.InputError` naming
    ``variant`` (the argument name of the functions that take one).

    >>> as_variant(None) is variant(None)
    True
    """
    if isinstance(v, Variant):
        return v
    if v is not None:
        _v.integer("variant", v)  # named as the callers' argument
    return variant(v)


@lru_cache(maxsize=256)
def _variant(seed):
    if seed is None:
        return Variant(None, BOOK, _solve(BOOK))
    rng = random.Random(f"tractorlib-homework-{seed}")
    base = load_tractor()
    for _ in range(MAX_DRAWS):
        inp = draw_inputs(rng, base)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)
                if not _plausible(inp):
                    continue
            answers = _solve(inp)
        except (PhysicalLimitError, ValueError, ArithmeticError):
            continue
        if _complete(answers):
            return Variant(seed, inp, answers)
    raise RuntimeError(f"no meaningful variant found for seed {seed} in {MAX_DRAWS} draws")
