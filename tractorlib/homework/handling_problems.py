"""Problem 14.10: understeer coefficient of the homework tractor (section 14.8)."""

from .. import handling
from .core import Answer, problem


@problem("14.10")
def p14_10(t, inp):
    """(a) K_us = W_f/C_af - W_r/C_ar (eq. 14.52) with axle-total cornering stiffnesses
    (per tyre 176 / 158 kN/rad x 2 front / 4 rear tyres); (b) its sign."""
    return [
        Answer("14.10a.Kus", "0.0396", handling.understeer_coefficient(t), "rad"),
        Answer("14.10b.behaviour", "understeer", handling.steer_behaviour(t), ""),
    ]
