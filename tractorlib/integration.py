"""Integrating the planar equations of motion of section 14.3: settings, bounds, events, budget.

:meth:`tractorlib.planar.PlanarModel.simulate` hands its run to :func:`integrate`, which
checks the integration settings against the bounds below, steps one of scipy's ODE solvers
(:class:`scipy.integrate.LSODA` by default) phase by phase -- a phase ends where the clutch
opens -- and stops at the chassis overturning, at a tyre reaching its section height, at the
duration, or when the run's work budget is spent. It returns a
:class:`~tractorlib.simulation.Simulation`.

The bounds keep every run short (a few seconds at most on a classroom laptop) and every
result finite:

* ``duration`` within :data:`DURATION_RANGE` (1 ms to 600 s);
* ``rtol`` within :data:`RTOL_RANGE` (1e-12 to 1e-2) and ``atol`` (a number or one per
  state) within :data:`ATOL_RANGE` (1e-13 to 1e-2);
* at most :data:`MAX_SAMPLES` output samples (``duration * sample_rate + 1``) and at most
  :data:`MAX_STEPS` steps of ``max_step`` (``max_step >= duration / MAX_STEPS``);
* the initial state finite, every entry within :data:`STATE_LIMIT` (m, rad, m/s, rad/s);
* a run that needs more than :data:`EVALUATION_BUDGET` evaluations of the equations of
  motion, or more than :data:`WALL_TIME_LIMIT` seconds of wall-clock time, or whose solver
  fails or its state stops being finite, stops there with status ``"undetermined"``; its
  ``events["undetermined_reason"]`` says why and ``events["undetermined_time"]`` where
  (the samples up to the last completed solver step are kept). The evaluation budget is
  deterministic and is what bounds a run in practice (``benchmarks/dynamics.py`` times
  the runs); the wall-clock limit is only a last resort against a stall, set far above
  any budgeted run so that a result never depends on how busy the machine is.

Examples
--------
>>> from tractorlib import load_tractor
>>> from tractorlib.planar import PlanarModel
>>> m = PlanarModel(load_tractor(), gear=7, drawbar_pull=20e3)
>>> run = integrate(m, 5.0, m.static_state(speed=1.5))
>>> run.status, run.t.size
('ok', 501)
>>> integrate(m, 1e-9)
Traceback (most recent call last):
...
tractorlib.errors.InputError: duration = 1e-09 s is invalid: must be 0.001 <= duration <= 600 s
"""

from __future__ import annotations

import inspect
import math
import time

import numpy as np
from scipy import integrate as _ivp
from scipy.optimize import brentq

from . import _validate as v
from ._planar_system import PlanarSystem
from .errors import InputError
from .simulation import Simulation

__all__ = [
    "integrate",
    "METHODS",
    "DURATION_RANGE",
    "RTOL_RANGE",
    "ATOL_RANGE",
    "MAX_SAMPLES",
    "MAX_STEPS",
    "STATE_LIMIT",
    "EVALUATION_BUDGET",
    "WALL_TIME_LIMIT",
    "NonFiniteInput",
]

#: The solvers of :func:`scipy.integrate.solve_ivp` that a run may use.
METHODS = ("LSODA", "DOP853", "RK45", "RK23", "Radau", "BDF")
#: Valid ``duration`` of a run, s.
DURATION_RANGE = (1e-3, 600.0)
#: Valid relative tolerance ``rtol``.
RTOL_RANGE = (1e-12, 1e-2)
#: Valid absolute tolerance ``atol`` (each entry), in the state's SI units.
ATOL_RANGE = (1e-13, 1e-2)
#: Most output samples of one run (``duration * sample_rate + 1``).
MAX_SAMPLES = 100_000
#: Most steps of ``max_step`` in one run: ``max_step >= duration / MAX_STEPS``.
MAX_STEPS = 20_000
#: Largest magnitude of an entry of the initial state (m, rad, m/s or rad/s).
STATE_LIMIT = 1e4
#: Evaluations of the equations of motion one run may use (a few seconds of computing).
EVALUATION_BUDGET = 100_000
#: Wall-clock seconds one run may take before it stops "undetermined": a last resort
#: against a stall, far above any run the evaluation budget allows (so that no result
#: depends on the machine's load).
WALL_TIME_LIMIT = 30.0

_EPS = np.finfo(float).eps


class NonFiniteInput(ArithmeticError):
    """Raised inside the equations of motion when an input function (the ground profile)
    returns a non-finite value: the run stops there, ``"undetermined"``."""


_ALT = "alt_segment" in inspect.signature(_ivp.OdeSolution).parameters


def _check_settings(
    model, duration, y0, declutch_angle, stop_at_overturn, sample_rate, method, rtol, atol, max_step
):
    lo, hi = DURATION_RANGE
    duration = v.in_range("duration", duration, lo, hi, "s", scalar=True)
    n = 4 + model.nu
    if y0 is None:
        y = model.static_state()
    else:
        y = np.array(v.in_range("y0", y0, -STATE_LIMIT, STATE_LIMIT), dtype=float)
        if y.shape != (n,):
            raise InputError("y0", v._Shown(f"an array of shape {y.shape}"), f"shape ({n},)")
    if declutch_angle is not None:
        declutch_angle = v.in_range(
            "declutch_angle", declutch_angle, -math.pi, math.pi, "rad", scalar=True
        )
    stop = v.flag("stop_at_overturn", stop_at_overturn)
    most = (MAX_SAMPLES - 1) / duration
    rate = v.in_range("sample_rate", sample_rate, 0.0, most, "1/s", lo_open=True, scalar=True)
    method = v.choice("method", method, METHODS)
    rtol = v.in_range("rtol", rtol, *RTOL_RANGE, scalar=True)
    if atol is None:
        atol = np.full(n, 1e-8)
        atol[3] = 1e-6
    else:
        atol = np.array(v.in_range("atol", atol, *ATOL_RANGE), dtype=float)
        if atol.shape not in ((), (n,)):
            shown = v._Shown(f"an array of shape {atol.shape}")
            raise InputError("atol", shown, f"a number or an array of shape ({n},)")
    ms = v.real("max_step", max_step, "s", scalar=True)
    if ms != math.inf:
        least = duration / MAX_STEPS
        if not (math.isfinite(ms) and ms >= least):
            raise InputError(
                "max_step", ms, f">= duration / {MAX_STEPS} = {least:g} s, or inf", "s"
            )
    return duration, y, declutch_angle, stop, rate, method, rtol, atol, ms


def _root(event, dense, a, b):
    """The instant in [a, b] where ``event(t, y(t))`` crosses zero (as solve_ivp finds it)."""
    return brentq(lambda u: event(u, dense(u)), a, b, xtol=4 * _EPS, rtol=4 * _EPS)


class _Phase:
    """One phase of a run: solver steps from ``t0`` until an event, a stop or the end."""

    def __init__(self, model, t0, y0, t_end, events, method, rtol, atol, max_step, counter):
        self.model = model
        self.counter = counter
        rhs = model._rhs

        def fun(t, y):
            counter[0] += 1
            return rhs(t, y)

        self.solver = getattr(_ivp, method)(
            fun, t0, y0, t_end, rtol=rtol, atol=atol, max_step=max_step
        )
        self.alt = method in ("LSODA", "BDF")
        self.events = events
        self.ts, self.interps, self.y0 = [t0], [], np.array(y0, dtype=float)
        self.t_event = self.which = None  # a terminal event: its time and index
        self.t_hit = None  # a tyre at its section height
        self.reason = None  # why the phase stopped undetermined

    def run(self, deadline):
        s = self.solver
        g = [e(s.t, s.y) for e in self.events]
        self.ends = [np.array(s.y)]  # the state at every step end (checked for bottoming)
        self.checked = 0
        while s.status == "running":
            if len(self.ends) - self.checked >= 64 and self._bottomed():
                return
            if self.counter[0] > EVALUATION_BUDGET:
                self.reason = f"the budget of {EVALUATION_BUDGET} evaluations is spent"
                break
            if time.monotonic() > deadline:
                self.reason = f"the wall-clock limit of {WALL_TIME_LIMIT:g} s is reached"
                break
            try:
                message = s.step()
            except NonFiniteInput as err:
                self.reason = str(err)
                break
            if s.status == "failed" or not np.all(np.isfinite(s.y)):
                self.reason = f"the solver failed ({message or 'non-finite state'})"
                break
            t_old, t = s.t_old, s.t
            dense = s.dense_output()
            g_new = [e(t, s.y) for e in self.events]
            roots = [
                (_root(e, dense, t_old, t), i)
                for i, e in enumerate(self.events)
                if g[i] <= 0 <= g_new[i]
            ]
            g = g_new
            self.interps.append(dense)
            self.ts.append(t)
            if roots:
                self.t_event, self.which = min(roots)
                self.ts[-1] = self.t_event
                self.ends.append(dense(self.t_event))
                break
            self.ends.append(np.array(s.y))
        self._bottomed()

    def _bottomed(self):
        """Check the step ends not yet checked; at the first one with a tyre at its section
        height, locate the instant, cut the phase there and return True."""
        block = np.array(self.ends[self.checked :]).T
        hit = np.flatnonzero(np.atleast_1d(self.model._bottoming(block)) >= 0.0)
        if hit.size == 0:
            self.checked = len(self.ends)
            return False
        k = self.checked + int(hit[0])  # step end k: after interpolant k - 1
        self.reason = self.t_event = self.which = None
        if k == 0:
            self.t_hit, self.ts, self.interps = self.ts[0], self.ts[:1], []
            return True
        a, b = self.ts[k - 1], self.ts[k]
        self.t_hit = self._bisect(self.interps[k - 1], a, b)
        self.ts, self.interps = self.ts[: k + 1], self.interps[:k]
        return True

    def _bisect(self, dense, a, b):
        """First instant in [a, b] at which a tyre reaches its section height."""
        for _ in range(60):  # the margin is smooth in t
            mid = 0.5 * (a + b)
            if self.model._bottoming(dense(mid)) >= 0.0:
                b = mid
            else:
                a = mid
            if b - a <= 1e-12 * max(1.0, abs(b)):
                break
        return float(b)

    @property
    def t_last(self):
        return float(self.ts[-1]) if self.t_hit is None else float(self.t_hit)

    def sample(self, sample_rate):
        """Uniform samples ``(t, y)`` from the phase start to where it stopped."""
        t0, t_end = self.ts[0], self.t_last
        if not self.interps or t_end <= t0:
            return np.array([t0]), np.array(self.y0, dtype=float)[:, None]
        kw = {"alt_segment": self.alt} if _ALT else {}
        sol = _ivp.OdeSolution(np.array(self.ts), self.interps, **kw)
        tt = np.linspace(t0, t_end, max(2, int(round((t_end - t0) * sample_rate)) + 1))
        return tt, sol(tt)


def integrate(
    model,
    duration,
    y0=None,
    declutch_angle=None,
    stop_at_overturn=True,
    sample_rate=100.0,
    method="LSODA",
    rtol=1e-6,
    atol=None,
    max_step=math.inf,
):
    """Integrate ``model`` for ``duration`` s (see :meth:`PlanarModel.simulate
    <tractorlib.planar.PlanarModel.simulate>` for the parameters and the module notes for
    their bounds).

    Returns
    -------
    Simulation
    """
    v.instance("model", model, PlanarSystem, "a PlanarModel")
    duration, y, declutch_angle, stop, rate, method, rtol, atol, max_step = _check_settings(
        model,
        duration,
        y0,
        declutch_angle,
        stop_at_overturn,
        sample_rate,
        method,
        rtol,
        atol,
        max_step,
    )
    over = model.overturn_angle()
    events, status, t0 = {}, "ok", 0.0
    ts, ys = [], []
    clutch0 = model.clutch
    counter = [0]
    deadline = time.monotonic() + WALL_TIME_LIMIT
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):  # checked below
        while True:
            evs = [lambda t, yy: yy[2] - over] if stop else []
            clutch_event = declutch_angle is not None and model.clutch
            if clutch_event:
                evs.append(lambda t, yy: yy[2] - declutch_angle)
            ph = _Phase(model, t0, y, duration, evs, method, rtol, atol, max_step, counter)
            ph.run(deadline)
            tt, yy = ph.sample(rate)
            ts.append(tt)
            ys.append(yy)
            if ph.t_hit is not None:
                status, events["deflection_time"] = "deflection", float(ph.t_hit)
                events["deflection_axle"] = model._bottomed_axle(yy[:, -1])
                break
            if ph.reason is not None:
                status = "undetermined"
                events["undetermined_time"] = float(tt[-1])
                events["undetermined_reason"] = ph.reason
                break
            if ph.t_event is None:
                break
            if clutch_event and ph.which == len(evs) - 1:
                te_, ye_ = ph.t_event, ph.interps[-1](ph.t_event)
                events["declutch_time"] = float(te_)
                events["declutch_pitch_rate"] = float(model._qdot(ye_)[2])
                model.clutch = False
                t0, y = float(te_), ye_.copy()
                continue
            status = "overturn"
            events["overturn_time"] = float(ph.t_event)
            break
    t_all = np.concatenate(ts)
    y_all = np.concatenate(ys, axis=1)
    keep = np.concatenate([[True], np.diff(t_all) > 0])
    model.clutch = clutch0  # the model is left as it was given
    return Simulation.from_states(model, t_all[keep], y_all[:, keep], status, events)
