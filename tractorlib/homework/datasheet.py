"""The data sheet of the homework: the tractor's fixed data (tyres, deflection law, Brixius
relations, engine and gears) as structured given data and in words.

Every number is stored exactly as the text prints it (:class:`Given`), so a solver that reads
the given data reads what a student reads. :mod:`~tractorlib.homework.statements` states the
whole sheet (``statement("vehicle")``); :mod:`~tractorlib.homework.problem_sets` states only
what a set of problems needs.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from .. import _validate as _v
from ..errors import InputError
from ..tractor import Tractor
from ..units import kN, mm, rpm
from .core import Statement

__all__ = ["Given", "fixed_data", "data_sheet", "printed", "shown"]

_SPECS = ("d", ".0f", ".1f", ".2f", ".3f", ".4f", ".5f")


@dataclass(frozen=True)
class Given:
    """One given number of a problem set, exactly as the text prints it.

    Attributes
    ----------
    name : str -- a plain name (``"cg_height_mm"``), ending in its unit
    value : float or int or tuple -- the printed value (gear ratios: a tuple)
    unit : str -- ``"mm"``, ``"kN"``, ``""`` ...
    what : str -- what it is, in words
    """

    name: str
    value: object
    unit: str
    what: str

    def as_dict(self):
        return {"value": self.value, "unit": self.unit, "what": self.what}


def printed(x, spec):
    """``x`` rounded as ``spec`` prints it (the given value is the printed one).

    >>> printed(1196.4997, ".1f"), printed(7, "d")
    (1196.5, 7)
    """
    _v.choice("spec", spec, _SPECS)
    x = _v.integer("x", x) if spec == "d" else _v.finite("x", x, scalar=True)
    text = format(x, spec)
    return int(text) if spec == "d" else float(text)


def _tyre_groups(t):
    out = {}
    for axle, a in (("front", t.front), ("rear", t.rear)):
        y = a.tire
        law = y.deflection_law
        out.setdefault("tyre_count", []).append(
            Given(f"{axle}_tyres", a.tires, "", f"number of {axle} tyres ({y.name})")
        )
        out.setdefault("static", []).append(
            Given(
                f"{axle}_static_radius_mm",
                printed(y.static_loaded_radius / mm, ".1f"),
                "mm",
                f"{axle} tyre static loaded radius",
            )
        )
        out.setdefault("rolling", []).append(
            Given(
                f"{axle}_rolling_circumference_mm",
                printed(y.rolling_circumference / mm, ".1f"),
                "mm",
                f"{axle} tyre rolling circumference (rolling radius = circumference / 2 pi)",
            )
        )
        out.setdefault("section", []).extend(
            [
                Given(
                    f"{axle}_section_width_mm",
                    printed(y.section_width / mm, ".1f"),
                    "mm",
                    f"{axle} tyre section width b",
                ),
                Given(
                    f"{axle}_overall_diameter_mm",
                    printed(y.overall_diameter / mm, ".1f"),
                    "mm",
                    f"{axle} tyre overall diameter d",
                ),
                Given(
                    f"{axle}_rim_diameter_mm",
                    printed(y.rim_diameter / mm, ".1f"),
                    "mm",
                    f"{axle} rim diameter",
                ),
            ]
        )
        if law.__class__.__name__ != "PowerLawDeflection":
            continue  # the homework tyres have power laws; another law is not stated
        out.setdefault("deflection", []).extend(
            [
                Given(
                    f"{axle}_deflection_ref_mm",
                    printed(law.reference_deflection / mm, ".4f"),
                    "mm",
                    f"{axle} tyre deflection at the reference load",
                ),
                Given(
                    f"{axle}_deflection_ref_load_kN",
                    printed(law.reference_load / kN, ".4f"),
                    "kN",
                    f"{axle} tyre reference load",
                ),
                Given(
                    f"{axle}_deflection_exponent",
                    printed(law.exponent, ".5f"),
                    "",
                    f"{axle} tyre deflection-law exponent",
                ),
            ]
        )
    return out


def fixed_data(t):
    """The tractor's fixed data (every variant shares them): group name -> list of
    :class:`Given` (groups: ``g``, ``wheelbase_mm``, ``tyre_count``, ``static``,
    ``rolling``, ``section``, ``deflection``, ``brixius``, ``engine``).

    >>> from tractorlib import load_tractor
    >>> fixed_data(load_tractor())["wheelbase_mm"][0].value
    2675.0
    """
    _v.instance("t", t, Tractor, "a Tractor")
    dt, eng = t.drivetrain, t.drivetrain.engine
    out = _tyre_groups(t)
    out["g"] = [
        Given("g_mm_s2", printed(t.gravity / mm, ".0f"), "mm/s^2", "acceleration of gravity")
    ]
    out["wheelbase_mm"] = [
        Given("wheelbase_mm", printed(t.wheelbase / mm, ".1f"), "mm", "wheelbase")
    ]
    co = t.rear.tire.coefficients
    out["brixius"] = [
        Given(f"brixius_{k}", getattr(co, k), "", f"Brixius constant {k} ({co.name} tyres)")
        for k in ("a", "k", "c", "mu0", "rho1", "rho0", "rho2")
    ]
    speeds = tuple(printed(s / rpm, ".0f") for s in eng.speeds)
    out["engine"] = [
        Given("engine_speeds_rpm", speeds, "rpm", "full-throttle engine curve: speeds"),
        Given(
            "engine_torques_Nm",
            tuple(printed(x, ".1f") for x in eng.torques),
            "N m",
            "full-throttle torque at those speeds (straight lines between them)",
        ),
        Given(
            "engine_lowest_rpm",
            printed(eng.lowest_speed / rpm, ".0f"),
            "rpm",
            "lowest speed the engine runs at under load (lugging below it stalls)",
        ),
        Given(
            "gear_ratios", tuple(printed(r, ".2f") for r in dt.gear_ratios), "", "G_r, gears 1-15"
        ),
        Given("driveline_efficiency", printed(dt.efficiency, ".2f"), "", "drive-line efficiency"),
    ]
    return out


def shown(g):
    """The value of a :class:`Given` as the text shows it (tuples comma-separated)."""
    _v.instance("g", g, Given, "a Given (from a problem set's given data)")
    if isinstance(g.value, tuple):
        return ", ".join(format(x, "g") for x in g.value)
    return format(g.value, "g") if not isinstance(g.value, int) else str(g.value)


def data_sheet(given, t):
    """The data sheet (a :class:`~tractorlib.homework.core.Statement` numbered
    ``"data"``): every fixed datum and relation in ``given`` (name -> :class:`Given`), in
    words, for the tractor ``t``.

    >>> from tractorlib import load_tractor
    >>> t = load_tractor()
    >>> given = {g.name: g for gs in fixed_data(t).values() for g in gs}
    >>> "B_n = (CI b d / W)" in data_sheet(given, t).text
    True
    """
    if not isinstance(given, Mapping) or not all(isinstance(g, Given) for g in given.values()):
        raise InputError("given", _v._describe(given), "a mapping name -> Given")
    _v.instance("t", t, Tractor, "a Tractor")
    G = {k: shown(g) for k, g in given.items()}
    lines = [
        f"**Data sheet.** The homework tractor: two {t.front.tire.name} tyres in front, four "
        f"{t.rear.tire.name} (duals) at the rear, radial, 138 kPa. Take g = {G['g_mm_s2']} "
        "mm/s². The traction, motion-resistance and deflection relations are for ONE tyre: "
        "divide an axle's load by its number of tyres, and multiply the tyre's forces back."
    ]
    if "wheelbase_mm" in given:
        lines.append(f"- Wheelbase L = {G['wheelbase_mm']} mm.")
    if "front_static_radius_mm" in given:
        lines.append(
            f"- Static loaded radius (front / rear): {G['front_static_radius_mm']} / "
            f"{G['rear_static_radius_mm']} mm -- used in Prob. 14.1 only (the tractor stands on "
            "its tyres while it is weighed)."
        )
    if "front_rolling_circumference_mm" in given:
        rf = given["front_rolling_circumference_mm"].value / (2 * math.pi)
        rr = given["rear_rolling_circumference_mm"].value / (2 * math.pi)
        lines.append(
            f"- Rolling circumference (front / rear): {G['front_rolling_circumference_mm']} / "
            f"{G['rear_rolling_circumference_mm']} mm; rolling radius r = circumference / 2 pi "
            f"= {rf:.2f} / {rr:.2f} mm, used in every problem after Prob. 14.1."
        )
    if "front_section_width_mm" in given:
        hf = (given["front_overall_diameter_mm"].value - given["front_rim_diameter_mm"].value) / 2
        hr = (given["rear_overall_diameter_mm"].value - given["rear_rim_diameter_mm"].value) / 2
        lines.append(
            f"- Section width b: {G['front_section_width_mm']} / {G['rear_section_width_mm']} "
            f"mm; overall diameter d: {G['front_overall_diameter_mm']} / "
            f"{G['rear_overall_diameter_mm']} mm; rim diameter: {G['front_rim_diameter_mm']} / "
            f"{G['rear_rim_diameter_mm']} mm; section height h = (d - rim)/2 = {hf:g} / {hr:g} mm."
        )
    if "front_deflection_ref_mm" in given:
        lines.append(
            "- Tyre deflection under a load W on one tyre: delta = delta_ref (W / W_ref)^k, "
            f"with delta_ref = {G['front_deflection_ref_mm']} / {G['rear_deflection_ref_mm']} "
            f"mm at W_ref = {G['front_deflection_ref_load_kN']} kN and k = "
            f"{G['front_deflection_exponent']} / {G['rear_deflection_exponent']} (front / "
            "rear; a power law fitted to the book's answers, which stands in for the "
            "relation of Prob. 13.3, so the printed answers it was fitted to -- TF_f and TF_r "
            "of Prob. 14.6(a), K_f and K_r of Prob. 14.9(a) -- follow from it by "
            "construction). Its vertical spring rate is dW/d(delta) = "
            "W / (k delta)."
        )
    if "brixius_a" in given:
        b = {k: G[f"brixius_{k}"] for k in ("a", "k", "c", "mu0", "rho1", "rho0", "rho2")}
        lines.append(
            "- Mobility number of one tyre (Brixius): B_n = (CI b d / W) (1 + 5 delta/h) / "
            "(1 + 3 b/d), with CI the cone index, W the load on that tyre, delta its "
            "deflection and h its section height."
        )
        lines.append(
            f"- Gross traction ratio (eq. (14.22)) F/R = {b['a']} (1 - e^(-{b['k']} B_n)) (1 - e^(-{b['c']} s))"
            f" + {b['mu0']}; its largest value (s -> 1 and beyond) {b['a']} (1 - e^(-{b['k']} "
            f"B_n)) + {b['mu0']}. Motion resistance ratio TF/R = {b['rho1']}/B_n + "
            f"{b['rho0']} + {b['rho2']} s / sqrt(B_n) (unless a problem fixes TF_r/R_r). The "
            "arm of the motion resistance is e = (TF/R) r."
        )
    if "engine_speeds_rpm" in given:
        s, q = given["engine_speeds_rpm"].value, given["engine_torques_Nm"].value
        pts = "; ".join(f"{a:g} rpm: {b:g} N m" for a, b in zip(s, q))
        lines.append(
            f"- Full-throttle engine torque, straight lines between ({pts}); under load the "
            f"engine lugs down no lower than {G['engine_lowest_rpm']} rpm, so the largest "
            "torque it can give while running is the torque there. Engine-to-axle gear "
            f"ratios G_r (gears 1 to 15): {G['gear_ratios']}; drive-line efficiency "
            f"{G['driveline_efficiency']} in every gear."
        )
    return Statement("data", "\n".join(lines))
