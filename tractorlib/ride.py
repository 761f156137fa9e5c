"""Bounce--pitch ride vibration of an unsuspended tractor (section 14.7, eqs 14.30--14.45).

This module gathers the ride analysis under one name; it lives in two modules and every
public name of both is re-exported here, so ``tractorlib.ride.X`` works for all of them:

* :mod:`tractorlib.bounce_pitch` -- the model and its free vibration: tyre spring rates,
  :class:`~tractorlib.bounce_pitch.RideModel`, natural frequencies and modes
  (:class:`~tractorlib.bounce_pitch.NaturalModes`, with ``.plot()``) and mode-shape frames;
* :mod:`tractorlib.ride_forced` -- the forced responses: a ground wave
  (:class:`~tractorlib.ride_forced.FrequencyResponse`) and a terrain profile
  (:class:`~tractorlib.ride_forced.RideResponse`), both with ``.plot()``, and the road-lope
  speeds at which the tyres' out-of-roundness forces the modes.

The tractor is a rigid body on two tyre "axles", each a linear spring (rate ``K_f``,
``K_r``, summed over the tyres of the axle) in parallel with a viscous damper (``C_f``,
``C_r``). It has two degrees of freedom: bounce ``z`` of the CG and pitch ``theta``.

Sign conventions (EQUATIONS.md, sections 0 and 8):

* ``z`` is positive **downward** (into the ground), like the book's Z axis;
* ``theta`` is positive **nose-up** (counter-clockwise in the side view, tractor facing
  right);
* the ground inputs ``z_gf``, ``z_gr`` under the front and rear tyres are positive
  downward too: a pothole is positive, a bump negative;
* a point a distance ``x`` ahead of the CG moves ``z - x*theta`` downward, so a mode
  pivots about its node ``x = Z/Theta`` ahead of the CG (negative: behind the CG).

Geometry used (all from the :class:`~tractorlib.tractor.Tractor`): ``a1 = h1t cos(theta1t)``
(CG ahead of the rear axle), ``a2 = h2t cos(theta2t) = L - a1`` (front axle ahead of the
CG), ``b1 = h1t sin(theta1t)`` (CG above the rear-axle centre) and ``b2 = h2t sin(theta2t)``
(front-axle centre below the CG).

The linearised equations (14.36--14.37) in matrix form are ``M q'' + C q' + K q = K_g z_g
+ C_g z_g'`` with ``q = (z, theta)``, ``M = diag(m_t, I_yyt)`` and ``z_g = (z_gf, z_gr)``.
The coefficients K1..K8 of the book are the rows of ``M^-1 C`` and ``M^-1 K``.

**On symmetry.** The book's coefficient matrix ``[[K3, K4], [K7, K8]] = M^-1 K`` is not
symmetric (``K4 = k/m_t`` but ``K7 = k/I_yyt`` with the same ``k = K_r a1 - K_f a2``).
The physical stiffness matrix ``K = M [[K3, K4], [K7, K8]]`` *is* symmetric, also with
the static-load terms of K8: those terms (``-R_fs b2 - R_rs b1``, the change of the tyre
forces' moment arms with pitch, a geometric stiffness like an inverted pendulum's) only
add to the pitch--pitch entry. So the free vibration is a symmetric-definite generalised
eigenproblem ``K phi = omega^2 M phi``, solved with :func:`scipy.linalg.eigh`
(:func:`modes_eigen`), and that agrees with the book's quadratic formula (14.44) to
rounding. The ground-input terms of K8 make the pitch stiffness *time-varying* (a
parametric term, product of pitch with the ground input); they are kept only in
``ride_response(..., parametric=True)``; every other function here is the linear
time-invariant model about static equilibrium.

For the homework tractor (problem 14.9) the 1.68 Hz mode pivots about a node 0.71 m
behind the CG, between the axles near the rear axle: mostly pitch, the front end moving
about 4.5 times as much as the rear and in opposite phase. The 2.45 Hz mode has its node
3.9 m ahead of the CG, beyond the front axle: mostly bounce, both axles in phase, the
rear more.

Examples
--------
>>> from tractorlib import load_tractor
>>> from tractorlib import ride
>>> t = load_tractor()
>>> k = ride.tire_spring_rates(t)
>>> round(k.front_per_tire / 1e3), round(k.rear_per_tire / 1e3)     # kN/m, problem 14.9(a)
(353, 379)
>>> modes = ride.natural_frequencies(t)
>>> [round(float(f), 2) for f in modes.frequency]                    # Hz
[1.68, 2.45]
>>> [round(float(x), 3) for x in modes.node]  # node positions, m ahead of the CG
[-0.706, 3.926]
"""

# every public name (``__all__``) of both modules; no ``__all__`` here, so the API
# reference documents each object once, in its own module
from .bounce_pitch import *  # noqa: F403
from .ride_forced import *  # noqa: F403
