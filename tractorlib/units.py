"""Unit constants: multiply a value in the named unit to get SI.

tractorlib works in SI (N, m, kg, s, rad, Pa, W) everywhere inside. Units appear only
at the edges: data files, widget labels and printed tables. Like :mod:`scipy.constants`,
each name is the size of one unit in SI, so ``25 * kN`` is 25 000 N and
``force / kN`` turns newtons back into kilonewtons.

Examples
--------
>>> from tractorlib.units import kN, mm, rpm
>>> 25 * kN
25000.0
>>> round(2150 * rpm, 3)    # rad/s
225.147
>>> 891.4 * mm
0.8914
"""

import math

__all__ = [
    "N",
    "kN",
    "m",
    "mm",
    "cm",
    "inch",
    "kg",
    "s",
    "Pa",
    "kPa",
    "W",
    "kW",
    "Nm",
    "kg_m2",
    "rad",
    "deg",
    "rpm",
    "g_book",
    "g_standard",
    "GRAVITY",
    "UNITS",
]

N = 1.0
kN = 1.0e3
m = 1.0
mm = 1.0e-3
cm = 1.0e-2
inch = 0.0254
kg = 1.0
s = 1.0
Pa = 1.0
kPa = 1.0e3
W = 1.0
kW = 1.0e3
Nm = 1.0
kg_m2 = 1.0
rad = 1.0
deg = math.pi / 180.0
rpm = 2.0 * math.pi / 60.0

#: Gravitational acceleration the chapter's homework uses, 9806 mm/s^2.
g_book = 9.806
#: Standard gravity (CGPM 1901), m/s^2.
g_standard = 9.80665
#: The one default gravitational acceleration of tractorlib, m/s^2: the book's 9.806. A
#: :class:`~tractorlib.tractor.Tractor` built without ``gravity`` and a data file without a
#: ``gravity_*`` key both use it. (The homework needs it: with 9.80665 the pendulum inertias
#: of problems 14.2 and 14.3(b) miss the printed digits.)
GRAVITY = g_book

#: Units a data file may use, by physical kind: suffix -> factor to SI.
UNITS = {
    "length": {"m": m, "mm": mm, "cm": cm, "in": inch},
    "force": {"N": N, "kN": kN},
    "mass": {"kg": kg},
    "pressure": {"Pa": Pa, "kPa": kPa},
    "inertia": {"kg_m2": kg_m2},
    "time": {"s": s},
    "angular_speed": {"rpm": rpm, "rad_per_s": 1.0},
    "torque": {"Nm": Nm},
    "angle": {"deg": deg, "rad": rad},
    "stiffness_per_rad": {"N_per_rad": 1.0, "kN_per_rad": kN},
    "acceleration": {"m_per_s2": 1.0, "mm_per_s2": mm},
    "power": {"W": W, "kW": kW},
    "dimensionless": {"": 1.0},
}
