"""Problem 14.9: bounce-pitch ride of the homework tractor (section 14.7)."""

from .. import ride
from ..units import kN
from .core import BY_CONSTRUCTION_NOTE, Answer, problem

_RATES_NOTE = (
    "per-tyre rate dW/d(delta) at the static tyre load; the deflection law is the "
    "power law fitted to the printed answers (Problem 13.3 is not available, see "
    "TIRE_DEFLECTION.md)"
)
_FITTED = dict(by_construction=True)


@problem("14.9")
def p14_9(t, inp):
    """(a) tyre spring rates and natural frequencies (eqs 14.44, K8 with the static-load
    terms; axle totals = per tyre x tyres); (b) road-lope speeds v = f x circumference."""
    k = ride.tire_spring_rates(t)
    modes = ride.natural_frequencies(t)
    f1, f2 = (float(x) for x in modes.frequency)
    n1, n2 = (float(x) for x in modes.node)
    lope = ride.road_lope_speeds(t)
    modes_note = (
        f"low mode node {n1:+.3f} m ahead of the CG (between the axles, near the "
        f"rear axle: mostly pitch); high mode node {n2:+.3f} m ahead of the CG "
        "(beyond the front axle: mostly bounce)"
    )
    rates_note = f"{_RATES_NOTE}; {BY_CONSTRUCTION_NOTE}"
    modes_note = f"{modes_note}; from the fitted rates, so it {BY_CONSTRUCTION_NOTE}"
    lope_note = f"v = f x rolling circumference, f from the fitted rates: {BY_CONSTRUCTION_NOTE}"
    return [
        Answer("14.9a.Kf", "353", k.front_per_tire / kN, "kN/m", note=rates_note, **_FITTED),
        Answer("14.9a.Kr", "379", k.rear_per_tire / kN, "kN/m", note=rates_note, **_FITTED),
        Answer("14.9a.f1", "1.68", f1, "Hz", note=modes_note, **_FITTED),
        Answer("14.9a.f2", "2.45", f2, "Hz", note=modes_note, **_FITTED),
        Answer("14.9b.front_f1", "7.13", float(lope.front[0]), "m/s", note=lope_note, **_FITTED),
        Answer("14.9b.front_f2", "10.42", float(lope.front[1]), "m/s", note=lope_note, **_FITTED),
        Answer("14.9b.rear_f1", "9.40", float(lope.rear[0]), "m/s", note=lope_note, **_FITTED),
        Answer("14.9b.rear_f2", "13.73", float(lope.rear[1]), "m/s", note=lope_note, **_FITTED),
    ]
