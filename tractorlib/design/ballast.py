"""Adding ballast to a tractor: front weights, rear-wheel weights, liquid ballast.

A :class:`Ballast` is a rigid mass at a point of the side view (``x`` ahead of the
rear-axle centre, ``z`` above it, m), with its own pitch inertia, carried either by the
chassis (front weights on the nose) or by the rear wheels (cast-iron wheel weights,
liquid in the tyres). :func:`add_ballast` returns the new :class:`~tractorlib.tractor.Tractor`
through the composite-body relations of section 14.11 and problem 14.3
(:func:`~tractorlib.measurement.combine_parts`, :func:`~tractorlib.measurement.remove_part`:
combined CG and the parallel-axis theorem, eq. 14.62):

* whole tractor: ``m' = m_t + m_b``, ``x' = (m_t l + m_b x_b)/m'`` (likewise ``z'``) and
  ``I' = I_yyt + m_t d_t^2 + I_b + m_b d_b^2`` about the new CG (``d`` = each part's
  distance to it);
* ballast on the rear wheels (it must sit on the axle, ``x = z = 0``) also adds ``m_b``
  to ``rear_wheel_mass`` and ``I_b`` to ``rear_wheel_inertia``, so the chassis of
  problem 14.3 (what pivots in a rearward overturn, sec. 14.6) is unchanged; front
  weights change the chassis instead.

A negative mass takes ballast off again: :func:`remove_ballast` undoes :func:`add_ballast`
to rounding (1e-12). :func:`mass_properties` is the same arithmetic on numpy arrays for
a grid of ballast masses (:func:`~tractorlib.measurement.combine_parts` is scalar and
needs positive masses); :func:`check_setup` says whether a set-up is usable at rest.

Examples
--------
>>> from tractorlib import load_tractor
>>> t = load_tractor()
>>> t2 = add_ballast(t, front_weights(800.0, t), rear_wheel_weights(600.0))
>>> round(t2.mass), round(t2.cg_ahead, 4), round(t2.static_axle_loads[0] / t2.weight, 4)
(11588, 1.2988, 0.4855)
>>> back = remove_ballast(t2, front_weights(800.0, t), rear_wheel_weights(600.0))
>>> abs(back.pitch_inertia - t.pitch_inertia) < 1e-12 * t.pitch_inertia
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import _validate as v
from ..errors import InputError
from ..measurement import Part, combine_parts, remove_part
from ..results import STATUS_ERRORS, Result, message, result
from ..tractor import _tractor

__all__ = [
    "Ballast",
    "front_weights",
    "rear_wheel_weights",
    "liquid_ballast",
    "add_ballast",
    "remove_ballast",
    "MassProperties",
    "mass_properties",
    "SetupCheck",
    "check_setup",
]

#: Front weights hang this far ahead of the front axle by default, m (a nose bracket).
FRONT_OVERHANG = 0.9
#: Radius of gyration of cast-iron rear-wheel weights about the axle by default, m.
WHEEL_WEIGHT_RADIUS = 0.45
#: Largest ballast mass (either sign), kg, position (m) and radius of gyration (m) taken.
MASS_LIMIT, POSITION_LIMIT, GYRATION_LIMIT = 1e5, 100.0, 10.0
#: Most set-ups :func:`mass_properties` (and so a study) evaluates at once.
GRID_LIMIT = 1_000_000


def _mass(name, value, scalar=True):
    return v.in_range(name, value, -MASS_LIMIT, MASS_LIMIT, "kg", scalar=scalar)


def _position(name, value, scalar=True):
    return v.in_range(name, value, -POSITION_LIMIT, POSITION_LIMIT, "m", scalar=scalar)


def _gyration(name, value):
    return v.in_range(name, value, 0.0, GYRATION_LIMIT, "m", scalar=True)


@dataclass(frozen=True)
class Ballast:
    """One ballast mass in the side view.

    Parameters
    ----------
    mass : float
        kg, ``|mass| <= 1e5``; negative takes that ballast off again.
    x : float
        Its CG ahead of the rear-axle centre, m, ``|x| <= 100``.
    z : float
        Its CG above the rear-axle centre, m, ``|z| <= 100``.
    inertia : float
        Pitch inertia about its own CG, kg m^2 (0 ... 1e8).
    on_rear_wheels : bool
        Carried (and turned) by the rear wheels; then ``x = z = 0``.
    name : str
        What it is (for summaries).

    Notes
    -----
    Every number is a single real number (:mod:`tractorlib._validate`); the fields are
    kept as floats.

    Examples
    --------
    >>> Ballast(500.0, 3.5, -0.2).part
    Part(mass=500.0, x=3.5, z=-0.2, inertia=0.0)
    """

    mass: float
    x: float = 0.0
    z: float = 0.0
    inertia: float = 0.0
    on_rear_wheels: bool = False
    name: str = "ballast"

    def __post_init__(self):
        for name, value in (
            ("mass", _mass("mass", self.mass)),
            ("x", _position("x", self.x)),
            ("z", _position("z", self.z)),
            ("inertia", v.in_range("inertia", self.inertia, 0.0, 1e8, "kg m^2", scalar=True)),
            ("on_rear_wheels", v.flag("on_rear_wheels", self.on_rear_wheels)),
        ):
            object.__setattr__(self, name, value)
        if not isinstance(self.name, str):
            raise InputError("name", v._describe(self.name), "a string")
        if self.on_rear_wheels and (self.x != 0.0 or self.z != 0.0):
            raise InputError(
                "on_rear_wheels",
                True,
                f"False for ballast off the axle (x, z = ({self.x:g}, {self.z:g}) m; "
                "ballast on the rear wheels sits at x = z = 0)",
            )

    @property
    def part(self):
        """The ballast as a :class:`~tractorlib.measurement.Part` (positive mass)."""
        return Part(abs(self.mass), self.x, self.z, self.inertia)


def front_weights(mass, tractor, ahead=FRONT_OVERHANG, above=None):
    """Front weights on the nose: ``ahead`` m in front of the front axle.

    Parameters
    ----------
    mass : float, kg
    tractor : Tractor -- for the wheelbase and the front-axle height
    ahead : float, m -- ahead of the front axle (default 0.9 m)
    above : float, m, optional -- CG above the rear-axle centre; default the front-axle
        centre's height (``r_f - r_r``, a weight block hung at axle level)

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> b = front_weights(500.0, load_tractor())
    >>> round(b.x, 3), round(b.z, 4)
    (3.575, -0.2149)
    """
    _tractor(tractor)
    ahead = _position("ahead", ahead)
    z = tractor.r_f - tractor.r_r if above is None else _position("above", above)
    return Ballast(mass, tractor.wheelbase + ahead, z, 0.0, False, "front weights")


def rear_wheel_weights(mass, radius_of_gyration=WHEEL_WEIGHT_RADIUS):
    """Cast-iron weights bolted to the rear wheels: on the axle, inertia ``m k^2``.

    Examples
    --------
    >>> rear_wheel_weights(400.0).inertia
    81.0
    """
    mass = _mass("mass", mass)
    k = _gyration("radius_of_gyration", radius_of_gyration)
    return Ballast(mass, 0.0, 0.0, abs(mass) * k * k, True, "rear wheel weights")


def liquid_ballast(mass, tractor=None, radius_of_gyration=None):
    """Liquid in the rear tyres: on the axle, turned with the wheels.

    By default it turns as a thick ring between the rim and the tread,
    ``k^2 = (r_rim^2 + r_o^2)/2`` with the rear tyre's rim and overall radii (a real
    75 % fill sloshes and turns less: pass a smaller ``radius_of_gyration``, or 0).

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> round(liquid_ballast(500.0, load_tractor()).inertia, 1)
    287.8
    """
    mass = _mass("mass", mass)
    if radius_of_gyration is None:
        if tractor is None:
            raise InputError("tractor", None, "a Tractor (or give radius_of_gyration)")
        tire = _tractor(tractor).rear.tire
        k2 = ((tire.rim_diameter / 2) ** 2 + (tire.overall_diameter / 2) ** 2) / 2
    else:
        k2 = _gyration("radius_of_gyration", radius_of_gyration) ** 2
    return Ballast(mass, 0.0, 0.0, abs(mass) * k2, True, "liquid ballast")


def _items(ballast):
    items = []
    for b in ballast:
        if isinstance(b, (list, tuple)):
            items.extend(_items(b))
        elif isinstance(b, Ballast):
            items.append(b)
        else:
            raise InputError("ballast", v._describe(b), "Ballast objects (see front_weights)")
    return items


def _apply(whole, b, sign):
    m = sign * b.mass
    if m == 0:
        return whole
    if m > 0:
        return combine_parts(whole, b.part)
    return remove_part(whole, b.part)


def add_ballast(tractor, *ballast):
    """The tractor with ballast added (negative masses take it off).

    Parameters
    ----------
    tractor : Tractor
    *ballast : Ballast -- any number (or lists of them)

    Returns
    -------
    Tractor
        New mass, CG, pitch inertia about the new CG and rear-wheel mass and inertia;
        its ``static_axle_loads`` follow.

    Raises
    ------
    StabilityLimitError
        The CG would leave the wheelbase (front or rear axle unloaded at rest).
    InputError
        Taking off more mass or inertia than there is.

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> t = add_ballast(load_tractor(), rear_wheel_weights(1000.0))
    >>> round(t.rear_wheel_mass), round(t.rear_wheel_inertia)
    (2432, 683)
    """
    _tractor(tractor)
    whole = tractor.whole
    m_w, i_w = tractor.rear_wheel_mass, tractor.rear_wheel_inertia
    for b in _items(ballast):
        try:
            whole = _apply(whole, b, 1.0)
        except InputError as err:  # named after the internal parts: say which ballast
            raise InputError(
                "ballast",
                v._Shown(f"{b.name} of {b.mass:g} kg"),
                f"no more mass or inertia off than the tractor has ({err})",
            ) from None
        if b.on_rear_wheels:
            m_w += b.mass
            i_w += math.copysign(b.inertia, b.mass)
    if m_w < -1e-9 * tractor.mass:
        raise InputError(
            "rear-wheel ballast",
            m_w - tractor.rear_wheel_mass,
            f"no more than the rear wheels' {tractor.rear_wheel_mass:g} kg off",
            "kg",
        )
    if not 0.0 < whole.x < tractor.wheelbase:
        word = "rear_lift" if whole.x >= tractor.wheelbase else "front_lift"
        raise STATUS_ERRORS[word](
            f"{message(word)}: with this ballast the CG is {whole.x:.3f} m ahead of the "
            f"rear axle, outside the wheelbase 0..{tractor.wheelbase:g} m"
        )
    return tractor.replace(
        mass=whole.mass,
        cg_ahead=whole.x,
        cg_height=whole.z,
        pitch_inertia=whole.inertia,
        rear_wheel_mass=max(m_w, 0.0),
        rear_wheel_inertia=max(i_w, 0.0),
    )


def remove_ballast(tractor, *ballast):
    """Undo :func:`add_ballast` (the same ballast, taken off in reverse order).

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> t = load_tractor()
    >>> b = liquid_ballast(700.0, t)
    >>> abs(remove_ballast(add_ballast(t, b), b).cg_ahead - t.cg_ahead) < 1e-12
    True
    """
    _tractor(tractor)
    items = _items(ballast)[::-1]
    neg = [Ballast(-b.mass, b.x, b.z, b.inertia, b.on_rear_wheels, b.name) for b in items]
    return add_ballast(tractor, *neg)


# ------------------------------------------------------------------ arrays of set-ups
@result
class MassProperties(Result):
    """Mass properties of a grid of ballasted tractors (arrays broadcast together).

    Attributes
    ----------
    mass : ndarray, kg -- whole tractor
    cg_ahead, cg_height : ndarray, m -- l and h of the whole tractor
    pitch_inertia : ndarray, kg m^2 -- I_yyt about its CG
    chassis_mass, chassis_x, chassis_z, chassis_inertia : ndarray -- the chassis
        (tractor less rear wheels, problem 14.3), kg, m, m, kg m^2
    rear_wheel_mass, rear_wheel_inertia : ndarray, kg and kg m^2
    R_fs, R_rs : ndarray, N -- static axle loads (eqs 14.32--14.33)
    front_share : ndarray -- R_fs / W_t
    """

    _summary = ("mass", "cg_ahead", "front_share")
    _units = {"mass": "kg", "cg_ahead": "m", "cg_height": "m", "R_fs": "N", "R_rs": "N"}

    mass: np.ndarray
    cg_ahead: np.ndarray
    cg_height: np.ndarray
    pitch_inertia: np.ndarray
    chassis_mass: np.ndarray
    chassis_x: np.ndarray
    chassis_z: np.ndarray
    chassis_inertia: np.ndarray
    rear_wheel_mass: np.ndarray
    rear_wheel_inertia: np.ndarray
    R_fs: np.ndarray
    R_rs: np.ndarray
    front_share: np.ndarray


def _combine(m0, x0, z0, i0, m, x, z, i):
    """Eq. 14.62 (combined CG, parallel axis) on arrays; ``m`` may be 0 or negative."""
    mt = m0 + m
    xt = (m0 * x0 + m * x) / mt
    zt = (m0 * z0 + m * z) / mt
    it = i0 + m0 * ((x0 - xt) ** 2 + (z0 - zt) ** 2) + i + m * ((x - xt) ** 2 + (z - zt) ** 2)
    return mt, xt, zt, it


def mass_properties(
    tractor,
    front_mass=0.0,
    rear_mass=0.0,
    front_x=None,
    front_z=None,
    rear_radius_of_gyration=WHEEL_WEIGHT_RADIUS,
):
    """Mass properties of the tractor with front weights and rear-wheel ballast, on arrays.

    The arithmetic of :func:`add_ballast` (eq. 14.62) for every combination at once:
    ``front_mass`` kg at ``(front_x, front_z)`` on the chassis (default the nose position
    of :func:`front_weights`), ``rear_mass`` kg on the rear wheels with radius of gyration
    ``rear_radius_of_gyration``. All four arrays broadcast, to at most
    :data:`GRID_LIMIT` (10^6) set-ups; masses within +-1e5 kg, positions +-100 m, the
    radius of gyration 0 ... 10 m.

    Returns
    -------
    MassProperties

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> t = load_tractor()
    >>> mp = mass_properties(t, front_mass=[0.0, 800.0], rear_mass=600.0)
    >>> t2 = add_ballast(t, front_weights(800.0, t), rear_wheel_weights(600.0))
    >>> bool(abs(mp.pitch_inertia[1] - t2.pitch_inertia) < 1e-9 * t2.pitch_inertia)
    True
    """
    fb = front_weights(0.0, tractor)
    named = dict(
        front_mass=_mass("front_mass", front_mass, scalar=False),
        rear_mass=_mass("rear_mass", rear_mass, scalar=False),
        front_x=fb.x if front_x is None else _position("front_x", front_x, scalar=False),
        front_z=fb.z if front_z is None else _position("front_z", front_z, scalar=False),
    )
    shape = v.broadcast(**named)
    if math.prod(shape) > GRID_LIMIT:
        raise InputError(
            "front_mass, rear_mass", v._Shown(f"a grid of shape {shape}"), "at most 10^6 set-ups"
        )
    mf, mr, fx, fz = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in named.values()))
    k = _gyration("rear_radius_of_gyration", rear_radius_of_gyration)
    ch = tractor.chassis
    m_w = tractor.rear_wheel_mass + mr
    if np.any(ch.mass + mf <= 0):
        bad = v.first_where(mf, ch.mass + mf <= 0)
        raise InputError("front_mass", bad, f"> -{ch.mass:g} kg (the chassis' mass)", "kg")
    if np.any(m_w < 0):
        bad = v.first_where(mr, m_w < 0)
        rng = f">= -{tractor.rear_wheel_mass:g} kg (the rear wheels' mass)"
        raise InputError("rear_mass", bad, rng, "kg")
    c = _combine(ch.mass, ch.x, ch.z, ch.inertia, mf, fx, fz, 0.0)
    i_w = tractor.rear_wheel_inertia + np.abs(mr) * k * k
    w = _combine(*c, m_w, 0.0, 0.0, i_w)
    weight = w[0] * tractor.gravity
    R_fs = weight * w[1] / tractor.wheelbase
    return MassProperties(*w, *c, m_w, i_w, R_fs, weight - R_fs, w[1] / tractor.wheelbase)


# ------------------------------------------------------------------ a set-up at rest
@result
class SetupCheck(Result):
    """Is a (ballasted) tractor usable at rest? From :func:`check_setup`.

    Attributes
    ----------
    front_share : float -- static R_fs / W_t
    front_tire_load, rear_tire_load : float, N -- static load on one tyre
    front_load_ratio, rear_load_ratio : float -- those over the tyres' rated loads
    status : str -- ``"ok"``, ``"front_lift"``/``"rear_lift"`` (CG outside the
        wheelbase) or ``"overload"`` (a tyre above its rated load)
    context : str -- which tyre, by how much
    """

    _summary = ("status", "front_share", "front_load_ratio", "rear_load_ratio")
    _units = {"front_tire_load": "N", "rear_tire_load": "N"}

    front_share: float
    front_tire_load: float
    rear_tire_load: float
    front_load_ratio: float
    rear_load_ratio: float
    status: str
    context: str = ""

    def _explain(self, word):
        return message(word) + (f" ({self.context})" if self.context else "")


def check_setup(tractor):
    """Static axle loads against the tyres' rated loads (``tractor.front/rear.tire``).

    Examples
    --------
    >>> from tractorlib import load_tractor
    >>> c = check_setup(load_tractor())     # the homework tractor is nose-heavy at rest
    >>> c.status, c.context
    ('overload', 'front tyres at 107 % of their rated load at rest')
    >>> round(check_setup(add_ballast(load_tractor(), rear_wheel_weights(800.0))).rear_load_ratio, 3)
    0.51
    """
    _tractor(tractor)
    R_fs, R_rs = tractor.static_axle_loads
    wf, wr = R_fs / tractor.front.tires, R_rs / tractor.rear.tires
    qf, qr = wf / tractor.front.tire.rated_load, wr / tractor.rear.tire.rated_load
    status, context = "ok", ""
    if max(qf, qr) > 1.0:
        status = "overload"
        which = "front" if qf >= qr else "rear"
        context = f"{which} tyres at {max(qf, qr) * 100:.0f} % of their rated load at rest"
    return SetupCheck(R_fs / tractor.weight, wf, wr, qf, qr, status, context)
