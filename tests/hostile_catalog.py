"""The catalog of every public callable of tractorlib, for the hostile-input harness.

Each :class:`Entry` names one callable (a function, a constructor, or a method of a model or
result object), how to get it (lazily: ``target()``), a *baseline* of valid arguments that
the call accepts (``args()``, a dict in signature order; ``*args`` under the key ``"*"``)
and, per parameter, the *kind* of value it takes. Kinds are inferred from the signature,
the baseline value and the numpydoc type line of the docstring (see :func:`infer_kind`);
an entry overrides where that is wrong.

Kinds (a trailing ``?`` means None is a documented option):

``real``     a real number or an array of them (vectorised)
``axis``     an array of real numbers that is its own axis of the result (a grid of
             positions and phases): as ``real``, but not broadcast against the others
``scalar``   a single real number (arrays with ndim >= 1 refused)
``int``      an integer (a gear, a count)
``flag``     True/False
``tractor``  a :class:`~tractorlib.tractor.Tractor`
``obj:Cls``  an object of a library class (``obj:RideModel``; ``obj:A|B`` either;
             ``obj:Cls[]`` a list of them is a documented option too)
``choice``   one of a few strings (options from the docstring's ``{...}`` or the entry)
``str``      free text (a name, a title)
``path``     a file path (data-file loaders)
``seq``      a sequence of numbers (tuple of pulls, gears...)
``ax``       a matplotlib Axes
``any``      anything (exception constructors): only leaks are looked for
``skip``     not mutated (callables, dicts of forces, profiles ...)

``COVERED_MODULES`` lists the modules whose ``__all__`` the catalog must cover;
``EXCLUDED`` the public names deliberately left out, each with its reason.
"""

from __future__ import annotations

import dataclasses
import functools
import inspect
import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

# ----------------------------------------------------------------- the modules covered
#: (report group, module) pairs whose ``__all__`` must be covered, in report order.
COVERED_MODULES = [
    ("tractor", "tractorlib"),
    ("statics", "tractorlib.statics"),
    ("statics", "tractorlib.reactions"),
    ("statics", "tractorlib.forces"),
    ("statics", "tractorlib.operating"),
    ("traction", "tractorlib.traction"),
    ("stability", "tractorlib.rearward"),
    ("stability", "tractorlib.lateral"),
    ("ride", "tractorlib.bounce_pitch"),
    ("ride", "tractorlib.ride_forced"),
    ("dynamics", "tractorlib.dynamics"),
    ("dynamics", "tractorlib.planar"),
    ("dynamics", "tractorlib.simulation"),
    ("dynamics", "tractorlib.terrain_profiles"),
    ("handling", "tractorlib.handling"),
    ("measurement", "tractorlib.measurement"),
    ("tractor", "tractorlib.tractor"),
    ("tractor", "tractorlib.components"),
    ("tractor", "tractorlib.datafile"),
    ("widgets", "tractorlib.widgets"),
    ("widgets", "tractorlib.widgets.explorer"),
    ("design", "tractorlib.design.ballast"),
    ("design", "tractorlib.design.study"),
    ("design", "tractorlib.design.lead"),
    ("homework", "tractorlib.homework"),
    ("homework", "tractorlib.homework.checking"),
    ("homework", "tractorlib.homework.classroom"),
    ("homework", "tractorlib.homework.roster"),
    ("homework", "tractorlib.homework.classroom_cli"),
    ("homework", "tractorlib.homework.gradebook"),
    ("homework", "tractorlib.homework.notebook"),
    ("homework", "tractorlib.homework.reveal"),
    ("homework", "tractorlib.homework.statements"),
    ("homework", "tractorlib.homework.variants"),
    ("homework", "tractorlib.homework.mistakes"),
    ("homework", "tractorlib.homework.inputs"),
    ("homework", "tractorlib.homework.core"),
    ("homework", "tractorlib.homework.solve"),
    ("homework", "tractorlib.homework.problem_sets"),
    ("homework", "tractorlib.homework.datasheet"),
    ("plotting", "tractorlib.plotting.responses"),
    ("plotting", "tractorlib.plotting.statics"),
    ("plotting", "tractorlib.plotting.symbols"),
    ("drawing", "tractorlib.drawing"),
    ("animation", "tractorlib.drawing.animation"),
    ("mode_shapes", "tractorlib.drawing.mode_shapes"),
    ("units", "tractorlib.units"),
    ("results", "tractorlib.results"),
    ("errors", "tractorlib.errors"),
]

#: report groups in order
GROUPS = list(dict.fromkeys(g for g, _ in COVERED_MODULES))

_RESULT = (
    "a result container built by the library from validated inputs; users read it, they do "
    "not construct it (its public methods are covered)"
)
_EXC = (
    "a physical-limit exception type: raised by the library with a message, not an input boundary"
)
#: canonical name (``module.qualname``) -> reason for leaving it out of the catalog
EXCLUDED = {
    # result containers (their methods are covered where they have any)
    **{
        n: _RESULT
        for n in [
            "tractorlib.reactions.MomentArms",
            "tractorlib.reactions.AxleReactions",
            "tractorlib.reactions.StabilityLimit",
            "tractorlib.reactions.TractionCheck",
            "tractorlib.forces.ForceSolution",
            "tractorlib.operating.OperatingPoint",
            "tractorlib.operating.DrawbarPullLimits",
            "tractorlib.traction.TireForces",
            "tractorlib.rearward.ChassisPivot",
            "tractorlib.rearward.RearwardPitchResult",
            "tractorlib.rearward.CriticalRateCurves",
            "tractorlib.lateral.OverturnSpeedCurves",
            "tractorlib.handling.SpeedCurves",
            "tractorlib.traction.TractionRatioCurves",
            "tractorlib.measurement.RaisedWeighingError",
            "tractorlib.measurement.PendulumInertiaCurve",
            "tractorlib.lateral.LateralCG",
            "tractorlib.lateral.LateralOverturnResult",
            "tractorlib.bounce_pitch.SpringRates",
            "tractorlib.bounce_pitch.NaturalModes",
            "tractorlib.bounce_pitch.ModeFrames",
            "tractorlib.bounce_pitch.RoadLopeSpeeds",
            "tractorlib.ride_forced.FrequencyResponse",
            "tractorlib.ride_forced.RideResponse",
            "tractorlib.simulation.Simulation",
            "tractorlib.handling.StepSteerResponse",
            "tractorlib.widgets.compute._common.AppResult",
            "tractorlib.widgets.compute._common.AppError",
            "tractorlib.widgets.compute.drawbar.DrawbarResult",
            "tractorlib.widgets.compute.operating_point.OperatingPointResult",
            "tractorlib.widgets.compute.rearward.RearwardOverturnResult",
            "tractorlib.widgets.compute.ride.RideResult",
            "tractorlib.widgets.compute.handling.HandlingResult",
            "tractorlib.widgets.compute.lateral.LateralOverturnAppResult",
            "tractorlib.widgets.compute.ballast.BallastResult",
            "tractorlib.widgets.compute.lead.LeadResult",
            "tractorlib.widgets.explorer.Axis",
            "tractorlib.design.ballast.MassProperties",
            "tractorlib.design.ballast.SetupCheck",
            "tractorlib.design.study.BallastStudy",
            "tractorlib.design.study.OptimumBallast",
            "tractorlib.design.lead.LeadStudy",
            "tractorlib.homework.checking.CheckResult",
            "tractorlib.homework.variants.Variant",
            "tractorlib.homework.Answer",
        ]
    },
    **{
        n: _EXC
        for n in [
            "tractorlib.errors.PhysicalLimitError",
            "tractorlib.errors.StabilityLimitError",
            "tractorlib.errors.TractionLimitError",
            "tractorlib.errors.EngineTorqueLimitError",
            "tractorlib.errors.OverturnError",
            "tractorlib.results.BrakingRequiredError",
            "tractorlib.results.EngineStallError",
            "tractorlib.results.ImmobileError",
            "tractorlib.results.RearLiftError",
            "tractorlib.results.TyreDeflectionError",
        ]
    },
    "tractorlib.deflection_law.DeflectionLaw": "a typing Protocol (the interface of a deflection "
    "law), not constructible",
    "tractorlib.widgets._base.App": "built by the *_app factories (covered) from a compute "
    "function and control specs; its public methods are covered on a factory-built app",
    "tractorlib.results.Result": "the base class of the result containers; its methods "
    "(raise_for_status) are covered on a real result",
    "tractorlib.results.result": "a class decorator (``@result``) used at import time to "
    "define result classes, not a runtime input boundary",
    "tractorlib.homework.classroom.grade": "executes every student's notebook in a Jupyter "
    "kernel (up to 60 s each); its parts (grade_value, the key) are covered",
    "tractorlib.homework.classroom_cli.add_commands": "adds subcommands to the CLI's argparse "
    "subparsers (an argparse object, at start-up)",
    "tractorlib.homework.gradebook.write_gradebook": "the grade book writer behind grade "
    "(excluded, above), fed the StudentGrade records grade builds; its files are tested",
    **{
        n: _RESULT
        for n in [
            "tractorlib.homework.roster.Student",
            "tractorlib.homework.gradebook.AnswerGrade",
            "tractorlib.homework.gradebook.WrittenAnswer",
            "tractorlib.homework.gradebook.StudentGrade",
        ]
    },
    "tractorlib.homework.statements.Statement": _RESULT,
    "tractorlib.homework.problem_sets.ProblemSet": _RESULT,
    "tractorlib.homework.problem_sets.Given": _RESULT,
    "tractorlib.homework.core.UnknownAnswerId": _EXC,
    "tractorlib.homework.core.registered": "takes no argument (the solver registry)",
    "tractorlib.homework.reveal.Block": _RESULT,
    "tractorlib.homework.checking.Session": "built by session() (covered), which checks its "
    "arguments; its methods are covered on a session",
    "tractorlib.widgets.explorer.build_explorer": "renders hundreds of frames to a folder "
    "(minutes); its parts (explorer_axes, grid_values, render_frame) are covered",
    "tractorlib.widgets.explorer.start_explorer": "starts build_explorer in a worker pool; "
    "same reason as build_explorer",
}

#: methods left out: "Class.method" canonical -> reason
EXCLUDED_METHODS = {
    "tractorlib.homework.roster.Student.get": "reads a roster column of a Student that "
    "read_roster (covered) built; a header it does not hold gives ''",
    "tractorlib.widgets._base.App.wait": "waits for a widget-thread update (no input "
    "besides a timeout handled by ipywidgets)",
    "tractorlib.widgets._base.App.request_update": "schedules an update on the widget thread",
    "tractorlib.planar.PlanarModel.forces": "the integrator's right-hand side helper; takes "
    "the state vector from the integrator (t, y), covered through simulate",
    "tractorlib.planar.PlanarModel.rhs": "the integrator's right-hand side (t, y), covered "
    "through simulate",
    "tractorlib.planar.PlanarModel.mass_matrix": "integrator helper on the state's pitch, "
    "covered through simulate",
    "tractorlib.widgets._base.Painter.setup": "abstract (raises NotImplementedError by "
    "design); each app's painter implements it, covered through the *_app factories",
    "tractorlib.widgets._base.Painter.draw": "abstract, as Painter.setup",
    "tractorlib.simulation.Simulation.from_states": "the simulations' constructor from the "
    "integrator's output (a model and its state arrays); covered through every simulation",
    "tractorlib.deflection_law.DeflectionLaw.deflection": "a Protocol's method (no implementation); "
    "covered on PowerLawDeflection and AxleTires",
    "tractorlib.deflection_law.DeflectionLaw.spring_rate": "as DeflectionLaw.deflection",
    "tractorlib.traction.AxleTires.traction": "solver helper called inside the 14.20 solver "
    "on validated arrays; covered through solve_forces",
}


# ------------------------------------------------------------------- the baselines
@functools.cache
def T():
    """The homework tractor (2WD)."""
    import tractorlib as tl

    return tl.load_tractor()


@functools.cache
def T4():
    """The homework tractor as a 4WD (the library's own variant)."""
    return T().four_wheel_drive()


@functools.cache
def RM():
    from tractorlib import ride

    return ride.ride_model(T(), C_f=4e3, C_r=8e3)


@functools.cache
def BM():
    from tractorlib import handling

    return handling.bicycle_model(T(), yaw_inertia=T().pitch_inertia)


@functools.cache
def MODES():
    from tractorlib import ride

    return ride.natural_frequencies(T())


@functools.cache
def LOADER():
    from tractorlib.lateral import FrontLoader

    return FrontLoader(9000.0, 2.0, 1.75)


@functools.cache
def BUMP():
    from tractorlib.terrain_profiles import Bump

    return Bump(start=1.0, length=0.5, height=0.05)


@functools.cache
def OP_SWEEP():
    import tractorlib as tl

    return tl.operating_point(T(), np.linspace(10e3, 40e3, 4), 7)


@functools.cache
def REACTIONS():
    import tractorlib as tl

    return tl.axle_reactions(T(), np.linspace(0.0, 30e3, 4))


@functools.cache
def SLIMIT():
    import tractorlib as tl

    return tl.stability_limited_pull(T(), slope=np.linspace(0.0, 0.2, 3))


@functools.cache
def PITCH():
    from tractorlib import stability

    return stability.simulate_rearward_pitch(T(), math.radians(20), 1.6, math.radians(15))


@functools.cache
def SIM():
    from tractorlib import dynamics

    return dynamics.post_chained(T(), initial_pitch_rate=1.2)


@functools.cache
def PLANAR():
    from tractorlib.planar import PlanarModel

    return PlanarModel(T(), gear=7, drawbar_pull=20e3)


@functools.cache
def FREQ():
    from tractorlib import ride

    return ride.frequency_response(RM(), [0.5, 1.5, 2.5], 5.0)


@functools.cache
def RIDE_RESP():
    from tractorlib import ride

    return ride.ride_response(T(), 2.0, ride_bump, 4.0, 100.0, damping=(4e3, 8e3))


def ride_bump(x):
    """A vectorised ground profile z_g(x) for the ride model (a 5 cm step up at 2 m)."""
    return np.where(np.asarray(x) > 2.0, -0.05, 0.0)


@functools.cache
def FRAMES():
    from tractorlib import ride

    return ride.mode_frames(T(), phase=[0.0, 1.0, 2.0])


@functools.cache
def STEP():
    from tractorlib import handling

    return handling.step_steer(BM(), 5.0, 0.05, duration=2.0)


@functools.cache
def DUTY():
    from tractorlib.design import Duty

    return Duty(30e3, 7, drawbar_angle=math.radians(15))


@functools.cache
def DRAWBAR_APP():
    from tractorlib import widgets

    return widgets.drawbar_app()


@functools.cache
def PAINTER():
    from tractorlib.widgets import Painter

    return Painter()


def fields_of(obj):
    """Baseline constructor arguments of a dataclass: the fields of a valid instance."""
    return {f.name: getattr(obj, f.name) for f in dataclasses.fields(obj) if f.init}


def new_axes():
    import matplotlib.pyplot as plt

    return plt.figure().add_subplot()


# ------------------------------------------------------------------------ the entries
@dataclass
class Entry:
    """One public callable and how to call it validly."""

    group: str
    name: str  #: as shown in the report: ``statics.solve_forces``, ``Tractor.replace``
    target: Callable[[], Callable]
    args: Callable[[], dict]
    kinds: dict = field(default_factory=dict)
    canonical: str = ""  #: ``module.qualname`` of the object covered (for completeness)
    sample: int | None = None  #: hostile values tried per parameter (None: all)
    budget: float | None = None  #: note: an expensive call (seconds, informational)


ENTRIES: list[Entry] = []


def add(group, name, target, args=dict, canonical="", sample=None, /, **kinds):
    ENTRIES.append(Entry(group, name, target, args, kinds, canonical, sample))


_PUBLIC_HOMES = (
    "tractorlib.statics",
    "tractorlib.stability",
    "tractorlib.ride",
    "tractorlib.dynamics",
    "tractorlib.design",
    "tractorlib.widgets",
)


def _attr(mod, name):
    """``mod.name``; if a name moved between the modules of a group, found where it went."""

    def get():
        import importlib

        try:
            return getattr(importlib.import_module(mod), name)
        except AttributeError:
            for _, other in COVERED_MODULES + [(None, m) for m in _PUBLIC_HOMES]:
                obj = getattr(importlib.import_module(other), name, None)
                if obj is not None:
                    return obj
            raise

    return get


def fn(group, mod, name, args=dict, /, sample=None, **kinds):
    """A module-level function or class of ``mod`` (``tractorlib.x``)."""
    short = mod.replace("tractorlib.", "")
    add(group, f"{short}.{name}", _attr(mod, name), args, "", sample, **kinds)


def meth(group, cls_canonical, name, obj, args=dict, /, sample=None, **kinds):
    """A method ``name`` of the object ``obj()`` (its class canonically ``cls_canonical``)."""
    cls = cls_canonical.rsplit(".", 1)[1]
    add(
        group,
        f"{cls}.{name}",
        lambda: getattr(obj(), name),
        args,
        f"{cls_canonical}.{name}",
        sample,
        **kinds,
    )


def _build():
    """Fill :data:`ENTRIES` (runs once, on first use)."""
    import tractorlib as tl

    t = T
    deg15 = math.radians(15)

    # ---------------------------------------------------------------- tractor & data
    g = "tractor"
    fn(
        g,
        "tractorlib.datafile",
        "load_tractor",
        dict,
        path="path",
        tires="path?",
        deflection="choice?",
        hitch="choice",
    )
    fn(g, "tractorlib.datafile", "load_tires", dict, path="path", deflection="choice?")
    fn(
        g,
        "tractorlib.tractor",
        "Tractor",
        lambda: fields_of(t()),
        name="str",
        front="obj:Axle",
        rear="obj:Axle",
        hitch="obj:Hitch",
        drivetrain="obj:Drivetrain",
        hitches="skip",
        derivation="skip",
    )
    tr = "tractorlib.tractor.Tractor"
    meth(
        g,
        tr,
        "replace",
        t,
        # every field changed at once to its own value: each is then attacked on its own
        lambda: {
            k: x for k, x in fields_of(t()).items() if k not in ("name", "hitches", "derivation")
        },
        front="obj:Axle",
        rear="obj:Axle",
        hitch="obj:Hitch",
        drivetrain="obj:Drivetrain",
        front_tread="scalar?",
        rear_tread="scalar?",
        yaw_inertia="scalar?",
    )
    # a Hitch or the name of one of the tractor's hitches (so "abc" must be refused too)
    meth(g, tr, "with_hitch", t, lambda: {"hitch": tl.Hitch(0.3, 0.5)}, hitch="obj:Hitch")
    meth(
        g,
        tr,
        "four_wheel_drive",
        t,
        lambda: {"front_to_rear_ratio": None},
        front_to_rear_ratio="scalar?",
    )
    meth(g, tr, "two_wheel_drive", T4)
    meth(g, tr, "with_handbook_deflection", t, lambda: {"exponent": 0.75})
    fn(
        g,
        "tractorlib.components",
        "Tire",
        lambda: fields_of(t().rear.tire),
        name="str",
        construction="choice",
        deflection_law="obj:PowerLawDeflection",
        cornering_stiffness="scalar?",
    )
    ti = "tractorlib.components.Tire"
    rear_tire = lambda: t().rear.tire  # noqa: E731
    meth(g, ti, "deflection", rear_tire, lambda: {"load": 30e3}, load="real")
    meth(g, ti, "spring_rate", rear_tire, lambda: {"load": 30e3}, load="real")
    meth(g, ti, "with_handbook_deflection", rear_tire, lambda: {"exponent": 0.75})
    fn(
        g,
        "tractorlib.components",
        "check_deflection",
        lambda: {
            "tire": t().rear.tire,
            "load": 30e3,
            "name": "deflection_law",
            "what": "the rated load",
        },
        tire="obj:Tire",
        load="scalar",
        name="skip",
        what="skip",
    )
    fn(g, "tractorlib.components", "Axle", lambda: fields_of(t().rear), tire="obj:Tire")
    fn(g, "tractorlib.components", "Hitch", lambda: fields_of(t().hitch))
    fn(
        g,
        "tractorlib.components",
        "EngineCurve",
        lambda: fields_of(t().drivetrain.engine),
        speeds="seq",
        torques="seq",
    )
    ec = "tractorlib.components.EngineCurve"
    eng = lambda: t().drivetrain.engine  # noqa: E731
    meth(g, ec, "torque", eng, lambda: {"speed": 200.0}, speed="real")
    meth(g, ec, "power", eng, lambda: {"speed": 200.0}, speed="real")
    meth(g, ec, "speed_for_torque", eng, lambda: {"torque": 400.0}, torque="real")
    fn(
        g,
        "tractorlib.components",
        "Drivetrain",
        lambda: fields_of(t().drivetrain),
        engine="obj:EngineCurve",
        gear_ratios="seq",
        front_to_rear_ratio="scalar?",
        rated_power="scalar?",
    )
    meth(
        g,
        "tractorlib.components.Drivetrain",
        "ratio",
        lambda: t().drivetrain,
        lambda: {"gear": 7},
        gear="int",
    )

    # ------------------------------------------------------------------------ statics
    g = "statics"
    pull = lambda **kw: lambda: {"tractor": t(), "drawbar_pull": 30e3, **kw}  # noqa: E731
    fn(
        g,
        "tractorlib.reactions",
        "moment_arms",
        lambda: {"tractor": t(), "slope": 0.1},
        slope="real",
        drawbar_angle="real",
        rear_resistance_ratio="real",
        front_resistance_ratio="real",
    )
    vec4 = dict(
        slope="real",
        drawbar_angle="real",
        rear_resistance_ratio="real",
        front_resistance_ratio="real",
    )
    fn(g, "tractorlib.reactions", "axle_reactions", pull(), drawbar_pull="real", **vec4)
    fn(g, "tractorlib.reactions", "stability_limited_pull", lambda: {"tractor": t()}, **vec4)
    fn(
        g,
        "tractorlib.reactions",
        "traction_check",
        pull(drawbar_angle=deg15),
        drawbar_pull="real",
        cone_index="real",
        **vec4,
    )
    vec6 = dict(
        vec4,
        cone_index="real",
        cone_index_front="real?",
        rear_resistance_ratio="real?",
        front_resistance_ratio="real?",
    )
    fn(g, "tractorlib.forces", "solve_forces", pull(), drawbar_pull="real", **vec6)
    fn(
        g,
        "tractorlib.operating",
        "operating_point",
        pull(gear=7, drawbar_angle=deg15),
        drawbar_pull="real",
        gear="int",
        **vec6,
    )
    fn(
        g,
        "tractorlib.operating",
        "max_drawbar_pull",
        lambda: {"tractor": t(), "gear": 7},
        gear="int",
        **vec6,
    )
    meth(
        g,
        "tractorlib.reactions.AxleReactions",
        "plot",
        REACTIONS,
        dict,
        x="choice",
        y="skip",
        ax="ax?",
    )
    meth(
        g,
        "tractorlib.reactions.StabilityLimit",
        "plot",
        SLIMIT,
        lambda: {"x": ("slope", [0.0, 0.1, 0.2])},
        x="choice",
        y="skip",
        ax="ax?",
    )
    meth(
        g, "tractorlib.forces.ForceSolution", "plot", OP_SWEEP, dict, x="choice", y="skip", ax="ax?"
    )

    # ----------------------------------------------------------------------- traction
    g = "traction"
    tm = "tractorlib.traction"
    fn(g, tm, "TractionCoefficients", lambda: fields_of(tl.traction.RADIAL), name="str")
    fn(g, tm, "coefficients_for", lambda: {"construction": "radial"}, construction="choice")
    fn(
        g,
        tm,
        "mobility_number",
        lambda: dict(
            cone_index=1750e3,
            width=0.475,
            diameter=1.862,
            load=18e3,
            deflection=0.06,
            section_height=0.3976,
        ),
        **{
            k: "real"
            for k in ("cone_index", "width", "diameter", "load", "deflection", "section_height")
        },
    )
    co = dict(coeffs="obj:TractionCoefficients", mobility="real", slip="real")
    fn(g, tm, "gross_traction_ratio", lambda: {"mobility": 40.0, "slip": 0.1}, **co)
    fn(
        g,
        tm,
        "traction_ratio_sweep",
        lambda: {"mobility_numbers": [20, 50]},
        mobility_numbers="real",
        slip="real?",
    )
    meth(
        g,
        "tractorlib.traction.TractionRatioCurves",
        "plot",
        lambda: tl.traction.traction_ratio_sweep([20.0]),
        dict,
        ax="ax?",
    )
    fn(g, tm, "motion_resistance_ratio", lambda: {"mobility": 40.0, "slip": 0.1}, **co)
    fn(g, tm, "net_traction_ratio", lambda: {"mobility": 40.0, "slip": 0.1}, **co)
    fn(
        g,
        tm,
        "max_traction_ratio",
        lambda: {"mobility": 40.0},
        coeffs="obj:TractionCoefficients",
        mobility="real",
    )
    fn(
        g,
        tm,
        "slip_for_gross_traction",
        lambda: {"mobility": 40.0, "mu_g": 0.4},
        coeffs="obj:TractionCoefficients",
        mobility="real",
        mu_g="real",
    )
    fn(g, tm, "tractive_efficiency", lambda: {"mobility": 40.0, "slip": 0.1}, **co)
    fn(
        g,
        tm,
        "PowerLawDeflection",
        lambda: fields_of(t().rear.tire.deflection_law),
        provenance="str",
    )
    pl = "tractorlib.deflection_law.PowerLawDeflection"
    law = lambda: t().rear.tire.deflection_law  # noqa: E731
    meth(
        g,
        pl,
        "from_handbook",
        lambda: tl.traction.PowerLawDeflection,
        lambda: {"overall_diameter": 1.862, "static_loaded_radius": 0.846, "rated_load": 30.889e3},
        provenance="str?",
    )
    meth(g, pl, "deflection", law, lambda: {"load": 20e3}, load="real")
    meth(g, pl, "spring_rate", law, lambda: {"load": 20e3}, load="real")
    meth(g, pl, "load_at", law, lambda: {"deflection": 0.03}, deflection="real")
    meth(g, pl, "energy", law, lambda: {"deflection": 0.03}, deflection="real")
    fn(
        g,
        tm,
        "AxleTires",
        lambda: {"axle": t().rear, "cone_index": 1750e3},
        axle="obj:Axle",
        cone_index="real",
    )
    at = "tractorlib.traction.AxleTires"
    axt = lambda: tl.traction.AxleTires(t().rear)  # noqa: E731
    meth(g, at, "deflection", axt, lambda: {"load": 40e3}, load="real")
    meth(g, at, "spring_rate", axt, lambda: {"load": 40e3}, load="real")
    meth(g, at, "load_at", axt, lambda: {"deflection": 0.03}, deflection="real")
    meth(g, at, "energy", axt, lambda: {"deflection": 0.03}, deflection="real")
    meth(
        g,
        at,
        "forces",
        axt,
        lambda: {"R": 60e3, "slip": 0.1},
        R="real",
        slip="real",
        cone_index="real?",
        resistance_ratio="real?",
    )

    # ---------------------------------------------------------------------- stability
    g = "stability"
    rw, lat = "tractorlib.rearward", "tractorlib.lateral"
    fn(g, rw, "chassis_pivot", lambda: {"tractor": t()})
    meth(
        g,
        "tractorlib.rearward.ChassisPivot",
        "energy",
        lambda: tl.stability.chassis_pivot(t()),
        lambda: {"theta": 0.3, "theta_dot": 1.0},
        theta="real",
        theta_dot="real",
        slope="real",
    )
    fn(
        g,
        rw,
        "chassis_pitch_acceleration",
        lambda: {"tractor": t(), "theta": 0.3},
        theta="real",
        slope="real",
        drawbar_force="real",
        drawbar_angle="real",
        axle_torque="real",
        x_acc="real",
        z_acc="real",
    )
    fn(g, rw, "static_instability_angle", lambda: {"tractor": t()}, slope="real")
    fn(
        g,
        rw,
        "critical_pitch_rate",
        lambda: {"tractor": t(), "theta": 0.35, "slope": 0.26},
        theta="real",
        slope="real",
    )
    fn(
        g,
        rw,
        "critical_rate_sweep",
        lambda: {"tractor": t(), "slopes": [0.0, 0.2], "points": 21},
        slopes="real",
    )
    meth(
        g,
        "tractorlib.rearward.CriticalRateCurves",
        "plot",
        lambda: tl.rearward.critical_rate_sweep(t(), [0.0], 5),
        dict,
        ax="ax?",
    )
    fn(
        g,
        rw,
        "simulate_rearward_pitch",
        lambda: {"tractor": t(), "theta0": 0.35, "theta_dot0": 1.2, "slope": 0.26},
        declutch_angle="scalar?",
        points="int",
    )
    meth(g, "tractorlib.rearward.RearwardPitchResult", "plot", PITCH, dict, ax="ax?")
    fn(g, lat, "TippingAxis", lambda: {"wheelbase": 2.675, "y1": 0.75})
    ta = "tractorlib.lateral.TippingAxis"
    axis = lambda: tl.lateral.TippingAxis(2.675, 0.75)  # noqa: E731
    for m in ("foot_distance", "arm", "side"):
        meth(g, ta, m, axis, lambda: {"x_cg": 1.1965, "y_cg": 1.0}, x_cg="real", y_cg="real")
    fn(g, lat, "tipping_axis", lambda: {"wheelbase": 2.675, "front_tread": 0.5, "rear_tread": 2.0})
    fn(g, lat, "FrontLoader", lambda: {"weight": 9000.0, "ahead": 2.0, "above": 1.75})
    fn(
        g,
        lat,
        "lateral_cg",
        lambda: {"tractor": t(), "loader": LOADER()},
        loader="obj:FrontLoader?",
    )
    fn(
        g,
        lat,
        "overturn_speed_from_geometry",
        lambda: {"x_cg": 1.1965, "y_cg": 1.0, "z_cg": 1.0827, "axis": axis(), "radius": 7.0},
        axis="obj:TippingAxis",
        x_cg="real",
        y_cg="real",
        z_cg="real",
        radius="real",
    )
    fn(
        g,
        lat,
        "overturn_speed",
        lambda: {"tractor": t(), "radius": 7.0},
        loader="obj:FrontLoader?",
        radius="real",
    )
    fn(
        g,
        lat,
        "overturn_speed_sweep",
        lambda: {"tractor": t(), "radius": [5.0, 10.0]},
        radius="real",
        loaders="skip",
    )
    meth(
        g,
        "tractorlib.lateral.OverturnSpeedCurves",
        "plot",
        lambda: tl.lateral.overturn_speed_sweep(t(), [5.0, 10.0]),
        dict,
        ax="ax?",
    )
    fn(
        g,
        lat,
        "tipping_moment",
        lambda: {"tractor": t(), "speed": 4.0, "radius": 7.0},
        loader="obj:FrontLoader?",
        speed="real",
        radius="real",
    )
    fn(
        g,
        lat,
        "lateral_overturn",
        lambda: {"tractor": t(), "speed": 4.0, "radius": 7.0},
        loader="obj:FrontLoader?",
        speed="real",
        radius="real",
    )

    # --------------------------------------------------------------------------- ride
    g = "ride"
    bp, rf = "tractorlib.bounce_pitch", "tractorlib.ride_forced"
    fn(g, bp, "tire_spring_rates", lambda: {"tractor": t()})
    fn(g, bp, "RideModel", lambda: fields_of(RM()))
    rm = "tractorlib.bounce_pitch.RideModel"
    meth(g, rm, "with_damping", RM, lambda: {"C_f": 4e3, "C_r": 8e3})
    meth(g, rm, "coefficients", RM, lambda: {"z_gf": 0.01})
    meth(g, rm, "state_space", RM)
    fn(
        g,
        bp,
        "ride_model",
        lambda: {"tractor": t(), "C_f": 4e3, "C_r": 8e3},
        K_f="scalar?",
        K_r="scalar?",
    )
    sysk = "obj:RideModel|Tractor"
    fn(g, bp, "natural_frequencies", lambda: {"system": t()}, system=sysk, K_f="real?", K_r="real?")
    fn(g, bp, "modes_eigen", lambda: {"system": RM()}, system=sysk)
    fn(
        g,
        bp,
        "mode_frames",
        lambda: {"system": t(), "phase": [0.0, 1.0]},
        system=sysk,
        phase="axis?",
        x="axis?",
        t="axis?",
    )
    fn(g, bp, "road_lope_speeds", lambda: {"tractor": t()}, frequencies="real?")
    meth(
        g, "tractorlib.bounce_pitch.NaturalModes", "plot", MODES, dict, ax="ax?", tractor="tractor?"
    )
    meth(g, "tractorlib.bounce_pitch.ModeFrames", "plot", FRAMES, dict, ax="ax?")
    fn(
        g,
        rf,
        "frequency_response",
        lambda: {"system": RM(), "frequency": [0.5, 1.5], "speed": 5.0},
        system=sysk,
        frequency="real",
    )
    meth(g, "tractorlib.ride_forced.FrequencyResponse", "plot", FREQ, dict, ax="ax?")
    fn(
        g,
        rf,
        "ride_response",
        lambda: {
            "system": t(),
            "speed": 2.0,
            "profile": ride_bump,
            "duration": 4.0,
            "sample_rate": 100.0,
            "damping": (4e3, 8e3),
        },
        system=sysk,
        profile="skip",
        damping="seq?",
        x0="scalar?",
        initial="choice",
    )
    rr = "tractorlib.ride_forced.RideResponse"
    meth(g, rr, "at", RIDE_RESP, lambda: {"x": 0.5}, x="real")
    meth(g, rr, "plot", RIDE_RESP, dict, ax="ax?")

    # ----------------------------------------------------------------------- dynamics
    g = "dynamics"
    dy = "tractorlib.dynamics"
    opt = dict(start_speed="scalar?", cone_index_front="scalar?", options="skip")
    fn(
        g,
        dy,
        "constant_pull",
        lambda: {"tractor": t(), "drawbar_pull": 20e3, "gear": 7, "duration": 3.0},
        tire_model="choice",
        sample=12,
        **opt,
    )
    fn(
        g,
        dy,
        "front_lift",
        lambda: {"tractor": t(), "drawbar_pull": 95e3, "gear": 3, "duration": 3.0},
        hitch="obj:Hitch?",
        declutch_angle="scalar?",
        sample=12,
        **opt,
    )
    fn(
        g,
        dy,
        "post_chained",
        lambda: {"tractor": t(), "initial_pitch_rate": 0.0, "duration": 3.0},
        initial_pitch_rate="scalar?",
        sample=12,
        options="skip",
    )
    fn(
        g,
        dy,
        "terrain",
        lambda: {"tractor": t(), "speed": 2.0, "profile": BUMP(), "duration": 3.0},
        profile="skip",
        tire_model="choice",
        sample=12,
        options="skip",
    )
    fn(
        g,
        dy,
        "free_vibration",
        lambda: {"tractor": t(), "bounce": 0.01, "duration": 2.0},
        tire_model="choice",
        mode="choice",
        method="choice",
        sample=12,
        options="skip",
    )
    fn(
        g,
        "tractorlib.planar",
        "PlanarModel",
        lambda: {"tractor": t(), "gear": 7, "drawbar_pull": 20e3},
        cone_index_front="scalar?",
        engine_speed="scalar?",
        ground="skip",
        tire_model="choice",
        mode="choice",
    )
    pm = "tractorlib.planar.PlanarModel"
    meth(g, pm, "static_state", PLANAR, lambda: {"speed": 1.5})
    meth(g, pm, "energy", PLANAR, lambda: {"y": PLANAR().static_state(speed=1.5)}, y="real")
    meth(g, pm, "overturn_angle", PLANAR)
    meth(
        g,
        pm,
        "simulate",
        PLANAR,
        lambda: {"duration": 2.0, "y0": PLANAR().static_state(speed=1.5)},
        y0="real?",
        declutch_angle="scalar?",
        atol="scalar?",
        method="choice",
        sample=12,
    )
    sm = "tractorlib.simulation.Simulation"
    meth(g, sm, "final", SIM, lambda: {"name": "theta"}, name="choice")
    meth(g, sm, "frames", SIM, lambda: {"step": 1}, step="int")
    meth(g, sm, "plot", SIM, lambda: {"channels": ("theta", "R_f")}, channels="skip", axes="skip")
    tp = "tractorlib.terrain_profiles"
    fn(g, tp, "Bump", lambda: {"start": 1.0, "length": 0.5, "height": 0.05})
    fn(g, tp, "RoughProfile", lambda: {"rms": 0.02, "seed": 1})
    fn(g, tp, "Implement", lambda: {"draft": 20e3, "speed_coefficient": 1e3})

    # ----------------------------------------------------------------------- handling
    g = "handling"
    hm = "tractorlib.handling"
    fn(g, hm, "BicycleModel", lambda: fields_of(BM()), yaw_inertia="scalar?")
    meth(g, "tractorlib.handling.BicycleModel", "require_yaw_inertia", BM)
    fn(
        g,
        hm,
        "bicycle_model",
        lambda: {"tractor": t()},
        C_af="scalar?",
        C_ar="scalar?",
        yaw_inertia="scalar?",
    )
    fn(g, hm, "axle_cornering_stiffness", lambda: {"tractor": t()})
    bsys = "obj:BicycleModel|Tractor"
    fn(g, hm, "understeer_coefficient", lambda: {"system": BM()}, system=bsys)
    fn(g, hm, "steer_behaviour", lambda: {"system": BM()}, system=bsys)
    fn(g, hm, "critical_speed", lambda: {"system": BM()}, system=bsys)
    fn(g, hm, "characteristic_speed", lambda: {"system": BM()}, system=bsys)
    fn(
        g,
        hm,
        "ackermann_angle",
        lambda: {"wheelbase": 2.675, "radius": 20.0},
        wheelbase="real",
        radius="real",
    )
    fn(
        g,
        hm,
        "steady_state_steer",
        lambda: {"system": BM(), "speed": 5.0, "radius": 20.0},
        system=bsys,
        speed="real",
        radius="real",
    )
    fn(
        g,
        hm,
        "turn_radius",
        lambda: {"system": BM(), "speed": 5.0, "steer_angle": 0.1},
        system=bsys,
        speed="real",
        steer_angle="real",
    )
    fn(g, hm, "yaw_rate_gain", lambda: {"system": BM(), "speed": 5.0}, system=bsys, speed="real")
    fn(
        g,
        hm,
        "state_matrices",
        lambda: {"system": BM(), "speed": 5.0},
        system=bsys,
        yaw_inertia="scalar?",
    )
    fn(
        g,
        hm,
        "eigenvalues",
        lambda: {"system": BM(), "speed": 5.0},
        system=bsys,
        yaw_inertia="scalar?",
    )
    fn(
        g,
        hm,
        "step_steer",
        lambda: {"system": BM(), "speed": 5.0, "steer_angle": 0.05, "duration": 2.0},
        system=bsys,
        yaw_inertia="scalar?",
        sample=16,
    )
    meth(g, "tractorlib.handling.StepSteerResponse", "plot", STEP, dict, ax="ax?")
    fn(
        g,
        hm,
        "steer_angle_sweep",
        lambda: {"systems": {"homework": t()}, "speed": [0.0, 5.0, 10.0], "radius": 20.0},
        systems="skip",
        speed="real",
    )
    fn(
        g,
        hm,
        "stability_sweep",
        lambda: {"systems": t(), "speed": [2.0, 10.0], "yaw_inertia": "pitch"},
        systems="obj:Tractor|BicycleModel",
        speed="real",
        yaw_inertia="skip",
    )
    meth(
        g,
        "tractorlib.handling.SpeedCurves",
        "plot",
        lambda: tl.handling.stability_sweep(t(), [2.0, 10.0], yaw_inertia="pitch"),
        dict,
        ax="ax?",
    )

    # -------------------------------------------------------------------- measurement
    g = "measurement"
    ms = "tractorlib.measurement"
    fn(
        g,
        ms,
        "cg_from_level_weighing",
        lambda: {"front_axle_load": 40e3, "rear_axle_load": 60e3, "wheelbase": 2.675},
    )
    fn(
        g,
        ms,
        "raised_tilt_angle",
        lambda: {
            "wheelbase": 2.675,
            "front_radius": 0.632,
            "rear_radius": 0.846,
            "raised_height": 1.2,
        },
    )
    fn(
        g,
        ms,
        "cg_height_from_raised_weighing",
        lambda: {
            "cg_ahead": 1.1965,
            "weight": 99.9e3,
            "raised_front_load": 40.7e3,
            "wheelbase": 2.675,
            "front_radius": 0.632,
            "rear_radius": 0.846,
            "raised_height": 1.2,
        },
    )
    fn(
        g,
        ms,
        "pendulum_inertia",
        lambda: {"period": 3.694, "mass": 10188.0, "pivot_to_cg": 2.0087, "gravity": 9.806},
    )
    fn(g, ms, "minimum_pendulum_period", lambda: {"pivot_to_cg": 2.0087, "gravity": 9.806})
    fn(
        g,
        ms,
        "raised_weighing_error_sweep",
        lambda: dict(
            cg_ahead=1.1965,
            weight=99.9e3,
            raised_front_load=40.7e3,
            wheelbase=2.675,
            front_radius=0.632,
            rear_radius=0.846,
            heights=[1.2, 1.6],
        ),
        heights="real",
        scale_error="real",
    )
    meth(
        g,
        "tractorlib.measurement.RaisedWeighingError",
        "plot",
        lambda: tl.measurement.raised_weighing_error_sweep(
            **dict(
                cg_ahead=1.1965,
                weight=99.9e3,
                raised_front_load=40.7e3,
                wheelbase=2.675,
                front_radius=0.632,
                rear_radius=0.846,
                heights=[1.2, 1.6],
            )
        ),
        dict,
        ax="ax?",
    )
    fn(
        g,
        ms,
        "pendulum_inertia_sweep",
        lambda: {
            "mass": 10188.0,
            "pivot_to_cg": 2.0087,
            "gravity": 9.806,
            "measured_period": 3.694,
        },
        periods="real?",
    )
    meth(
        g,
        "tractorlib.measurement.PendulumInertiaCurve",
        "plot",
        lambda: tl.measurement.pendulum_inertia_sweep(
            **{
                "mass": 10188.0,
                "pivot_to_cg": 2.0087,
                "gravity": 9.806,
                "measured_period": 3.694,
            }
        ),
        dict,
        ax="ax?",
    )
    fn(g, ms, "measured_mass_properties", _measured_args, rear_wheel="skip")
    fn(g, ms, "Part", lambda: {"mass": 1.0, "x": 2.0, "z": 0.0, "inertia": 0.5})
    part = lambda m, x: tl.measurement.Part(m, x, 0.0)  # noqa: E731
    fn(g, ms, "combine_parts", lambda: {"*": (part(1.0, 0.0), part(1.0, 2.0))}, parts="obj:Part")
    fn(
        g,
        ms,
        "remove_part",
        lambda: {"whole": tl.measurement.Part(2.0, 1.0, 0.0, 2.0), "part": part(1.0, 2.0)},
        whole="obj:Part",
        part="obj:Part",
    )

    # ------------------------------------------------------------------------ widgets
    g = "widgets"
    wm = "tractorlib.widgets"
    tro = dict(tractor="tractor?")
    fn(g, wm, "compute_drawbar", lambda: {"sweep": False}, hitch_height="scalar?", **tro)
    fn(g, wm, "drawbar_app", dict, sample=6, **tro)
    fn(
        g,
        wm,
        "static_drawbar",
        lambda: {"hitch_heights": (0.55,), "slopes_deg": (0.0,)},
        hitch_heights="seq",
        slopes_deg="seq",
        sample=6,
        **tro,
    )
    fn(g, wm, "compute_operating_point", lambda: {"sweep": False}, **tro)
    fn(g, wm, "operating_point_app", dict, sample=6, **tro)
    fn(g, wm, "static_operating_point", lambda: {"gears": (7,)}, gears="seq", sample=6, **tro)
    fn(g, wm, "compute_rearward_overturn", dict, hitch_height="scalar?", **tro)
    fn(g, wm, "rearward_overturn_app", dict, sample=6, **tro)
    fn(
        g,
        wm,
        "static_rearward_overturn",
        lambda: {"slopes_deg": (0.0, 10.0)},
        slopes_deg="seq",
        sample=6,
        **tro,
    )
    fn(g, wm, "compute_ride", dict, **tro)
    fn(g, wm, "ride_app", dict, sample=6, **tro)
    fn(g, wm, "static_ride", dict, scales="seq?", sample=6, **tro)
    fn(g, wm, "compute_handling", lambda: {"duration": 2.0}, yaw_inertia="scalar?", **tro)
    fn(g, wm, "handling_app", dict, sample=6, **tro)
    fn(g, wm, "static_handling", lambda: {"scales": (1.0, 0.45)}, scales="seq", sample=6, **tro)
    fn(g, wm, "compute_lateral_overturn", dict, loader_spec="obj:FrontLoader", **tro)
    fn(g, wm, "lateral_overturn_app", dict, sample=6, **tro)
    fn(g, wm, "static_lateral_overturn", dict, sample=6, **tro)
    fn(g, wm, "compute_ballast", lambda: {"sweep": False, "rear_mass": 500.0}, **tro)
    fn(g, wm, "ballast_app", dict, sample=6, **tro)
    fn(g, wm, "static_ballast", lambda: {"pulls": (30e3,)}, pulls="seq", sample=6, **tro)
    fn(g, wm, "compute_lead", lambda: {"sweep": False, "tractor": T4()}, **tro)
    fn(g, wm, "lead_app", lambda: {"tractor": T4()}, sample=6, **tro)
    fn(
        g,
        wm,
        "static_lead",
        lambda: {"tractor": T4(), "pulls": (30e3,)},
        pulls="seq",
        sample=6,
        **tro,
    )
    fn(
        g,
        wm,
        "explain",
        lambda: {"word": "torque", "context": "gear 15"},
        word="choice",
        context="str",
    )
    fn(g, wm, "Painter", dict, **tro)
    pa = "tractorlib.widgets._base.Painter"
    meth(g, pa, "dynamic_artists", PAINTER)
    app = "tractorlib.widgets._base.App"
    meth(g, app, "values", DRAWBAR_APP)
    meth(g, app, "set", DRAWBAR_APP, lambda: {"drawbar_pull": 20.0}, sample=8)
    meth(g, app, "update", DRAWBAR_APP)
    meth(g, app, "redraw_full", DRAWBAR_APP)
    meth(g, app, "figure_texts", DRAWBAR_APP)
    ex = "tractorlib.widgets.explorer"
    fn(
        g,
        ex,
        "ExplorerSpec",
        lambda: {"app": "ride", "grid": {}, "note": ""},
        app="choice",
        grid="skip",
        note="str",
    )
    fn(
        g,
        ex,
        "register_explorer",
        lambda: {
            "app": "ride",
            "grid": _explorers()["ride"].grid,
            "note": _explorers()["ride"].note,
        },
        app="choice",
        grid="skip",
        note="str",
    )
    fn(g, ex, "default_spec", lambda: {"app": "handling"}, app="choice", budget="int")
    fn(g, ex, "explorer_spec", lambda: {"app": "ride"}, app="choice")
    ride_spec = lambda: _explorers()["ride"]  # noqa: E731
    fn(
        g,
        ex,
        "explorer_axes",
        lambda: {"spec": ride_spec()},
        spec="obj:ExplorerSpec",
        controls="skip",
    )
    fn(
        g,
        ex,
        "fixed_controls",
        lambda: {"spec": ride_spec()},
        spec="obj:ExplorerSpec",
        controls="skip",
    )
    axes = lambda: tl.widgets.explorer.explorer_axes(ride_spec())  # noqa: E731
    fn(g, ex, "grid_values", lambda: {"axes": axes(), "index": 4}, axes="skip", index="int")
    fn(g, ex, "frame_count", lambda: {"axes": axes()}, axes="skip")
    fn(g, ex, "frame_name", lambda: {"index": 3}, index="int", fmt="choice")
    fn(
        g,
        ex,
        "render_frame",
        lambda: {"app": "ride", "values": {"travel_speed": 7.0}},
        app="choice",
        values="skip",
        fmt="choice",
        sample=6,
    )
    fn(g, ex, "describe_grid", lambda: {"spec": ride_spec()}, spec="obj:ExplorerSpec")

    # ------------------------------------------------------------------------- design
    g = "design"
    db, ds, dl = "tractorlib.design.ballast", "tractorlib.design.study", "tractorlib.design.lead"
    fn(g, db, "Ballast", lambda: {"mass": 500.0, "x": 1.0, "z": 0.5}, name="str")
    fn(g, db, "front_weights", lambda: {"mass": 500.0, "tractor": t()}, above="scalar?")
    fn(g, db, "rear_wheel_weights", lambda: {"mass": 500.0})
    fn(
        g,
        db,
        "liquid_ballast",
        lambda: {"mass": 500.0, "tractor": t()},
        tractor="tractor?",
        radius_of_gyration="scalar?",
    )
    bal = lambda: tl.design.rear_wheel_weights(500.0)  # noqa: E731
    fn(g, db, "add_ballast", lambda: {"tractor": t(), "*": (bal(),)}, ballast="obj:Ballast[]")
    fn(
        g,
        db,
        "remove_ballast",
        lambda: {"tractor": tl.design.add_ballast(t(), bal()), "*": (bal(),)},
        ballast="obj:Ballast[]",
    )
    fn(
        g,
        db,
        "mass_properties",
        lambda: {"tractor": t(), "front_mass": [0.0, 500.0]},
        front_mass="real",
        rear_mass="real",
        front_x="real?",
        front_z="real?",
    )
    # the homework tractor overloads its front tyres at rest (status "overload"); with the
    # CG 10 % further back the check is "ok", so a hostile value cannot hide behind it
    fn(g, db, "check_setup", lambda: {"tractor": t().replace(cg_ahead=0.9 * t().cg_ahead)})
    fn(
        g,
        ds,
        "Duty",
        lambda: {"drawbar_pull": 30e3, "gear": 7},
        drawbar_pull="scalar?",
        gear="int?",
        travel_speed="scalar?",
        drawbar_power="scalar?",
    )
    fn(
        g,
        ds,
        "ballast_study",
        lambda: {"tractor": t(), "duty": DUTY(), "rear_mass": [0.0, 500.0]},
        duty="obj:Duty",
        front_mass="real",
        rear_mass="real",
        front_x="real?",
        front_z="real?",
        sample=16,
    )
    fn(
        g,
        ds,
        "optimum_ballast",
        lambda: {"tractor": t(), "duty": DUTY(), "n": 5, "refine": 1},
        duty="obj:Duty",
        objective="choice",
        slip="seq",
        min_stability_ratio="scalar?",
        min_pitch_rate="scalar?",
        min_overturn_speed="scalar?",
        front_x="scalar?",
        sample=8,
    )
    fn(
        g,
        dl,
        "lead_study",
        lambda: {"tractor": T4(), "drawbar_pull": 30e3, "gear": 7, "drawbar_angle": deg15},
        ratios="real?",
        cone_index_front="scalar?",
        sample=16,
    )
    fn(
        g,
        dl,
        "lead_studies",
        lambda: {"tractor": T4(), "drawbar_pulls": [0.0, 30e3], "gear": 7, "drawbar_angle": deg15},
        drawbar_pulls="axis",
        ratios="axis?",
        cone_index_front="scalar?",
        sample=16,
    )

    # ----------------------------------------------------------------------- homework
    g = "homework"
    hw = "tractorlib.homework"
    fn(g, hw, "problem", lambda: {"number": "14.6"}, number="choice")
    fn(g, hw, "solve_all", dict, tractor="tractor?", deflection="choice?", inputs="skip", sample=4)
    fn(
        g,
        hw,
        "answers_by_id",
        dict,
        tractor="tractor?",
        deflection="choice?",
        inputs="skip",
        sample=4,
    )
    fn(
        g,
        hw,
        "check",
        lambda: {"answer_id": "14.6a.Rf", "value": 34.18},
        answer_id="choice",
        value="skip",
        variant="skip",
        earlier="skip",
    )
    fn(g, hw, "statement", lambda: {"number": "14.6"}, number="choice", variant="skip")
    fn(g, hw, "variant", lambda: {"seed": 7}, seed="int?", sample=10)
    fn(
        g,
        hw,
        "session",
        lambda: {"student": "alice", "assignment": "hw14", "feedback": False},
        student="str?",
        assignment="str?",
        seed="int?",
    )
    var = lambda: tl.homework.variant(None)  # noqa: E731
    vr = "tractorlib.homework.variants.Variant"
    meth(g, vr, "value", var, lambda: {"answer_id": "14.1a.l"}, answer_id="choice")
    meth(g, vr, "rows", var)
    meth(g, "tractorlib.homework.Answer", "as_dict", lambda: tl.homework.solve_all()[0])
    hc, hn = "tractorlib.homework.checking", "tractorlib.homework.notebook"
    fn(
        g,
        hc,
        "seed_for",
        lambda: {"student": "alice", "assignment": "hw14"},
        student="str",
        assignment="str",
    )
    fn(
        g,
        hc,
        "tolerance",
        lambda: {"answer": tl.homework.solve_all()[0], "value": 1.0},
        answer="obj:Answer",
    )
    fn(g, hc, "check_student", lambda: {"student": "alice"}, student="str")
    fn(g, hc, "how_far", lambda: {"value": 1.1, "answer": 1.0}, value="scalar", answer="scalar")
    fn(g, hc, "check_assignment", lambda: {"assignment": "hw14"}, assignment="str")
    sess = lambda: tl.homework.session("alice", "hw14")  # noqa: E731
    meth(
        g,
        "tractorlib.homework.checking.Session",
        "check",
        sess,
        lambda: {"answer_id": "14.1a.l", "value": 1.0},
        answer_id="choice",
        value="skip",
    )
    meth(
        g,
        "tractorlib.homework.checking.Session",
        "statement",
        sess,
        lambda: {"number": "14.1"},
        number="choice",
    )
    hk = "tractorlib.homework.classroom"
    fn(
        g,
        hk,
        "assign",
        lambda: {
            "roster": _roster(),
            "out": _fresh_dir(),
            "problems": "14.1-14.2",
            "assignment": "hw14",
        },
        roster="path",
        out="skip",
        problems="skip",
        assignment="str?",
        sample=8,
    )
    fn(g, hk, "safe_name", lambda: {"student": "alice"}, student="str")
    fn(g, hk, "written_cells", lambda: {"nb": _notebook(), "problems": ["14.7"]},
       nb="obj:NotebookNode", problems="skip")  # fmt: skip
    hr = "tractorlib.homework.roster"
    fn(g, hr, "read_roster", lambda: {"roster": _roster()}, roster="path")
    fn(g, hr, "match_key", lambda: {"name": "Zoë Ng (1)"}, name="str")
    fn(g, hr, "file_stem", lambda: {"student": "Zoë Ng"}, student="str")
    fn(
        g,
        hr,
        "match_submissions",
        lambda: {"students": ["alice"], "folder": _fresh_dir_made()},
        students="skip",
        folder="skip",
    )  # fmt: skip  (a directory: tested in test_homework_roster)
    fn(
        g,
        hk,
        "grade_value",
        lambda: {"answer_id": "14.6a.Rf", "submitted": 34.5, "key": "34.178"},
        answer_id="choice",
        submitted="skip",
        key="str",
    )
    fn(g, hn, "parse_problems", lambda: {"problems": "14.4-14.7"}, problems="choice?")
    fn(g, hn, "answer_ids", lambda: {"number": "14.6"}, number="choice")
    for name in ("student_notebook", "instructor_notebook"):
        fn(
            g,
            hn,
            name,
            lambda: {"student": "alice", "assignment": "hw14", "problems": "14.1"},
            student="str",
            assignment="str",
            problems="skip",
            sample=8,
        )
    fn(
        g,
        hn,
        "key_table",
        lambda: {"v": tl.homework.variant(None), "ids": ["14.1a.l"]},
        v="obj:Variant",
        ids="skip",
    )
    fn(g, hn, "collapse_solutions", lambda: {"nb": _notebook()}, nb="obj:NotebookNode")
    fn(
        g,
        hn,
        "personal_notebook",
        lambda: {"seed": 7, "path": _fresh_dir() + ".ipynb", "problems": "14.1"},
        seed="int?",
        path="skip",
        problems="skip",
        force="flag",
        sample=6,
    )
    fn(g, hn, "backup_name", lambda: {"path": "me.ipynb"}, path="str")
    hr = "tractorlib.homework.reveal"
    fn(g, hr, "solution_blocks", lambda: {"cells": _solution_notebook().cells}, cells="obj:list")
    fn(g, hr, "split_solutions", lambda: {"nb": _solution_notebook()}, nb="obj:NotebookNode")
    fn(g, hr, "notebook_blocks", lambda: {"nb": _solution_notebook()}, nb="obj:NotebookNode")
    fn(
        g,
        hr,
        "expand_solutions",
        lambda: {"nb": _solution_notebook()},
        nb="obj:NotebookNode",
        hide_code="flag",
    )
    fn(g, hr, "pack", lambda: {"blocks": [_block()]}, blocks="obj:Block[]")
    fn(g, hr, "unpack", lambda: {"text": _rv().pack([_block()])}, text="str")
    sols = lambda: _rv().Solutions([_block()], namespace={})  # noqa: E731
    fn(
        g,
        hr,
        "Solutions",
        lambda: {"blocks": [_block()], "namespace": {}},
        blocks="obj:Block[]",
        namespace="skip",
    )
    for name in ("block", "show", "button"):
        meth(
            g,
            "tractorlib.homework.reveal.Solutions",
            name,
            sols,
            lambda: {"key": "14.1"},
            key="choice",
        )
    meth(
        g,
        "tractorlib.homework.reveal.Solutions",
        "unpack",
        sols,
        lambda: {"text": _rv().pack([_block()])},
        text="str",
    )
    hs = "tractorlib.homework.statements"
    fn(g, hs, "statements", dict, variant="obj:Variant?")
    fn(g, hs, "vehicle", dict, variant="obj:Variant?")
    fn(g, hs, "problem_fields", dict, variant="obj:Variant?")
    hp = "tractorlib.homework.problem_sets"
    # problems: text or a list of numbers (both documented), so "skip" for the mutator;
    # bad text and bad items are covered in tests/test_homework_problem_sets.py
    fn(g, hp, "problem_set", lambda: {"problems": "14.4-14.7"}, problems="skip", variant="skip")
    fn(g, hp, "parse_problem_numbers", lambda: {"problems": "14.4-14.7"}, problems="skip")
    fn(
        g,
        hp,
        "missing_inputs",
        lambda: {"numbers": ["14.10"], "given": {"g_mm_s2": 9806.0}},
        numbers="skip",
        given="skip",
    )
    pset = lambda: tl.homework.problem_set("14.10")  # noqa: E731
    meth(g, f"{hp}.ProblemSet", "as_dict", pset)
    meth(g, f"{hp}.ProblemSet", "values", pset)
    meth(g, f"{hp}.Given", "as_dict", lambda: next(iter(pset().given.values())))
    hd = "tractorlib.homework.datasheet"
    fn(g, hd, "fixed_data", lambda: {"t": t()}, t="tractor")
    fn(
        g,
        hd,
        "data_sheet",
        lambda: {"given": dict(tl.homework.problem_set("14.6").given), "t": t()},
        given="skip",
        t="tractor",
    )
    fn(g, hd, "printed", lambda: {"x": 1.25, "spec": ".1f"}, x="scalar", spec="skip")
    fn(g, hd, "shown", lambda: {"g": next(iter(pset().given.values()))}, g="obj:Given")
    hco = "tractorlib.homework.core"
    fn(
        g,
        hco,
        "find_answer",
        lambda: {"answers": dict(tl.homework.variant(None).answers), "answer_id": "14.1a.l"},
        answers="skip",
        answer_id="choice",
    )
    fn(g, hco, "as_number", lambda: {"value": 1.5}, value="skip")
    fn(
        g,
        hco,
        "as_verdict",
        lambda: {"value": "yes", "expected": True},
        value="skip",
        expected="skip",
    )
    fn(g, hco, "problem_key", lambda: {"number": "14.6"}, number="choice")
    hv = "tractorlib.homework.variants"
    fn(g, hv, "as_variant", lambda: {"v": 7}, v="int?")
    fn(
        g,
        hv,
        "draw_inputs",
        lambda: {"rng": __import__("random").Random(1)},
        rng="obj:Random",
        base="tractor?",
    )
    hm = "tractorlib.homework.mistakes"
    fn(g, hm, "mistaken_answers", lambda: {"v": tl.homework.variant(None)}, v="obj:Variant")
    fn(
        g,
        hm,
        "carried_answers",
        lambda: {"v": tl.homework.variant(None), "earlier": {"14.1a.l": 1300.0}},
        v="obj:Variant",
        earlier="skip",
    )
    fn(
        g,
        hm,
        "solve_each",
        lambda: {"tractor": t(), "inputs": _book()},
        inputs="obj:HomeworkInputs",
    )
    hi = "tractorlib.homework.inputs"
    hin = "tractorlib.homework.inputs.HomeworkInputs"
    meth(g, hin, "as_dict", _book)
    meth(g, hin, "replace", _book, lambda: {"pull_kN": 30.0, "gear_14_6": 7, "period_s": 3.694})
    fn(g, hi, "HomeworkInputs", lambda: fields_of(_book()))
    fn(
        g,
        hi,
        "homework_tractor",
        lambda: {"inputs": _book()},
        inputs="obj:HomeworkInputs",
        deflection="choice?",
        sample=10,
    )
    fn(
        g,
        hi,
        "mass_properties",
        lambda: {"inputs": _book(), "base": t()},
        inputs="obj:HomeworkInputs",
        base="tractor",
    )

    # ------------------------------------------------------------------------ plotting
    g = "plotting"
    pr, ps = "tractorlib.plotting.responses", "tractorlib.plotting.statics"
    fn(
        g,
        "tractorlib.plotting.symbols",
        "symbols_figure",
        lambda: {"tractor": t()},
        tractor="tractor",
        ax="ax?",
    )
    fn(
        g,
        pr,
        "plot_rearward_pitch",
        lambda: {"res": PITCH()},
        res="obj:RearwardPitchResult",
        ax="ax?",
    )
    fn(
        g,
        pr,
        "plot_natural_modes",
        lambda: {"modes": MODES()},
        modes="obj:NaturalModes",
        ax="ax?",
        tractor="tractor?",
    )
    fn(g, pr, "plot_mode_frames", lambda: {"frames": FRAMES()}, frames="obj:ModeFrames", ax="ax?")
    fn(
        g,
        pr,
        "plot_frequency_response",
        lambda: {"resp": FREQ()},
        resp="obj:FrequencyResponse",
        ax="ax?",
    )
    fn(
        g,
        pr,
        "plot_ride_response",
        lambda: {"resp": RIDE_RESP()},
        resp="obj:RideResponse",
        ax="ax?",
    )
    fn(g, pr, "plot_step_steer", lambda: {"resp": STEP()}, resp="obj:StepSteerResponse", ax="ax?")
    fn(
        g,
        pr,
        "plot_critical_rates",
        lambda: {"curves": tl.rearward.critical_rate_sweep(t(), [0.0], 5)},
        curves="obj:CriticalRateCurves",
        ax="ax?",
    )
    fn(
        g,
        pr,
        "critical_rate_curves",
        lambda: {"tractor": t(), "slopes": [0.0, 0.2], "points": 21},
        slopes="real",
        ax="ax?",
    )
    fn(
        g,
        pr,
        "plot_speed_curves",
        lambda: {"curves": tl.handling.steer_angle_sweep(t(), [0.0, 10.0], 20.0)},
        curves="obj:SpeedCurves",
        ax="ax?",
    )
    fn(
        g,
        pr,
        "steer_angle_curves",
        lambda: {"systems": {"homework": t()}, "speed": [0.0, 5.0, 10.0], "radius": 20.0},
        systems="skip",
        speed="real",
        ax="ax?",
    )
    fn(
        g,
        pr,
        "stability_curves",
        lambda: {"systems": t(), "speed": [2.0, 10.0], "yaw_inertia": "pitch"},
        systems="obj:Tractor|BicycleModel",
        speed="real",
        yaw_inertia="skip",
        ax="ax?",
    )
    fn(
        g,
        pr,
        "plot_overturn_speeds",
        lambda: {"curves": tl.lateral.overturn_speed_sweep(t(), [5.0, 10.0])},
        curves="obj:OverturnSpeedCurves",
        ax="ax?",
    )
    fn(
        g,
        pr,
        "overturn_speed_curves",
        lambda: {"tractor": t(), "radius": [5.0, 10.0]},
        radius="real",
        loaders="skip",
        ax="ax?",
    )
    fn(
        g,
        pr,
        "plot_simulation",
        lambda: {"sim": SIM(), "channels": ["theta", "R_f"]},
        sim="obj:Simulation",
        channels="skip",
        ax="skip",
    )
    fn(
        g,
        ps,
        "plot_statics_sweep",
        lambda: {"res": OP_SWEEP(), "y": ("R_f", "R_r")},
        res="skip",
        x="choice",
        y="skip",
        ax="ax?",
    )
    fn(
        g,
        ps,
        "plot_traction_ratios",
        lambda: {"curves": tl.traction.traction_ratio_sweep([20.0])},
        curves="obj:TractionRatioCurves",
        ax="ax?",
    )
    fn(
        g,
        ps,
        "plot_raised_weighing_error",
        lambda: {
            "err": tl.measurement.raised_weighing_error_sweep(
                **dict(
                    cg_ahead=1.1965,
                    weight=99.9e3,
                    raised_front_load=40.7e3,
                    wheelbase=2.675,
                    front_radius=0.632,
                    rear_radius=0.846,
                    heights=[1.2, 1.6],
                )
            )
        },
        err="obj:RaisedWeighingError",
        ax="ax?",
    )
    fn(
        g,
        ps,
        "plot_pendulum_inertia",
        lambda: {
            "curve": tl.measurement.pendulum_inertia_sweep(
                **{
                    "mass": 10188.0,
                    "pivot_to_cg": 2.0087,
                    "gravity": 9.806,
                    "measured_period": 3.694,
                }
            )
        },
        curve="obj:PendulumInertiaCurve",
        ax="ax?",
    )
    fn(
        g,
        ps,
        "traction_ratio_curves",
        lambda: {"mobility_numbers": [20, 50]},
        mobility_numbers="real",
        slip="real?",
        ax="ax?",
    )
    fn(
        g,
        ps,
        "raised_weighing_error_curve",
        lambda: dict(
            cg_ahead=1.1965,
            weight=99.9e3,
            raised_front_load=40.7e3,
            wheelbase=2.675,
            front_radius=0.632,
            rear_radius=0.846,
            heights=[1.2, 1.6],
        ),
        heights="real",
        kw="skip",
    )
    fn(
        g,
        ps,
        "pendulum_inertia_curve",
        lambda: {
            "mass": 10188.0,
            "pivot_to_cg": 2.0087,
            "gravity": 9.806,
            "measured_period": 3.694,
        },
        periods="real?",
        ax="ax?",
    )

    # ------------------------------------------------------------------------- drawing
    g = "drawing"
    dr = "tractorlib.drawing"
    forces = {"R_f": 40e3, "R_r": 60e3, "P": 20e3}
    fn(
        g,
        dr,
        "TractorSketch",
        lambda: dict(
            ax=new_axes(),
            tractor=t(),
            pitch=0.0,
            bounce=0.0,
            slope=0.0,
            pivot="rear_axle",
            color="C0",
            linestyle="-",
            alpha=1.0,
            show_cg=True,
            show_hitch=True,
            show_ground=True,
        ),
        ax="ax",
        pivot="choice",
        color="skip",
        linestyle="skip",
    )
    sk = "tractorlib.drawing.sketch.TractorSketch"
    sketch = lambda: tl.drawing.TractorSketch(  # noqa: E731
        new_axes(), t(), 0.0, 0.0, 0.0, "rear_axle", "C0", "-", 1.0, True, True, True
    )
    meth(g, sk, "set_tractor", sketch, lambda: {"tractor": t()})
    meth(
        g,
        sk,
        "transform",
        sketch,
        lambda: {"body_xy": np.array([[0.0, 0.0], [1.0, 0.5]]), "pitch": 0.1},
        body_xy="real",
        pitch="scalar?",
        bounce="scalar?",
        slope="scalar?",
    )
    meth(g, sk, "update", sketch, lambda: {"pitch": 0.1}, slope="scalar?")
    fn(g, dr, "sketch_points", lambda: {"tractor": t()})
    fn(
        g,
        dr,
        "draw_tractor",
        lambda: {"ax": new_axes(), "tractor": t()},
        ax="ax",
        pivot="choice",
        color="skip",
        linestyle="skip",
    )
    fn(
        g,
        dr,
        "draw_forces",
        lambda: {"ax": new_axes(), "tractor": t(), "forces": forces},
        ax="ax",
        forces="skip",
        scale="scalar?",
        sketch="skip",
    )
    fn(
        g,
        dr,
        "free_body_diagram",
        lambda: {"tractor": t(), "forces": forces},
        forces="skip",
        ax="ax?",
        title="str?",
    )
    fn(
        g,
        dr,
        "double_exposure",
        lambda: {"tractor": t(), "pitch": 0.2},
        pivot="choice",
        ax="ax?",
        title="str?",
    )
    fn(
        g,
        dr,
        "plan_view_tipping",
        lambda: {"tractor": t()},
        cg="skip",
        cg_with_loader="skip",
        front_tread="scalar?",
        rear_tread="scalar?",
        ax="ax?",
    )

    # ---------------------------------------------------------- animation, mode_shapes
    fn(
        "animation",
        "tractorlib.drawing.animation",
        "animate_modes",
        lambda: {"tractor": t(), "modes": MODES().shapes, "frames": 4},
        modes="seq",
        sample=8,
    )
    fn(
        "animation",
        "tractorlib.drawing.animation",
        "animate_overturn",
        lambda: {
            "tractor": t(),
            "times": np.linspace(0, 1, 5),
            "theta": 0.8 * np.linspace(0, 1, 5) ** 2,
            "frames": 4,
        },
        times="real",
        theta="real",
        title="str?",
        sample=8,
    )
    fn(
        "mode_shapes",
        "tractorlib.drawing.mode_shapes",
        "draw_mode_shape",
        lambda: {"ax": new_axes(), "tractor": t(), "bounce": 0.3, "pitch": 0.9},
        ax="ax",
        label="str?",
    )
    fn(
        "mode_shapes",
        "tractorlib.drawing.mode_shapes",
        "mode_shapes_figure",
        lambda: {"tractor": t(), "modes": MODES().shapes},
        modes="seq",
    )

    # ----------------------------------------------------------------- results, errors
    g = "results"
    fn(g, "tractorlib.results", "message", lambda: {"word": "front_lift"}, word="any")
    fn(g, "tractorlib.results", "scalar_or_array", lambda: {"x": np.array(1.0)}, x="any")
    meth(
        g, "tractorlib.results.Result", "raise_for_status", lambda: tl.operating_point(t(), 30e3, 7)
    )
    g = "errors"
    fn(
        g,
        "tractorlib.errors",
        "InputError",
        lambda: {"name": "x", "value": 1.0, "valid": "> 0"},
        name="any",
        value="any",
        valid="any",
        unit="any",
    )
    fn(
        g,
        "tractorlib.errors",
        "DataFileError",
        lambda: {"path": "t.toml", "key": "a.b", "expected": "a value"},
        path="any",
        key="any",
        expected="any",
        found="any",
        message="any",
    )
    meth(
        g,
        "tractorlib.errors.DataFileError",
        "not_found",
        lambda: tl.errors.DataFileError,
        lambda: {"path": "/no/such.toml"},
        path="any",
        what="skip",
        hint="skip",
    )
    _build_spec(tl)  # at the end of this file


def _book():
    from tractorlib.homework.inputs import BOOK

    return BOOK


@functools.cache
def _roster():
    import tempfile
    from pathlib import Path

    path = Path(tempfile.mkdtemp(prefix="hostile_roster_")) / "roster.csv"
    path.write_text("student\nalice\nbob\n", encoding="utf-8")
    return str(path)


def _fresh_dir_made():
    """A new, empty, existing directory."""
    from pathlib import Path

    path = Path(_fresh_dir())
    path.mkdir(parents=True)
    return str(path)


def _fresh_dir():
    """A new, not yet existing output directory (under one temporary root per run)."""
    import tempfile
    from pathlib import Path

    root = _tmp_root()
    return str(Path(tempfile.mkdtemp(dir=root)) / "out")


@functools.cache
def _tmp_root():
    import tempfile

    return tempfile.mkdtemp(prefix="hostile_out_")


def cleanup():
    """Remove the temporary files the baselines wrote (called at the end of a run)."""
    import shutil

    for cached in (_tmp_root, _roster):
        if cached.cache_info().currsize:
            from pathlib import Path

            path = Path(cached())
            shutil.rmtree(path if path.is_dir() else path.parent, ignore_errors=True)
            cached.cache_clear()


def _rv():
    from tractorlib.homework import reveal

    return reveal


def _block():
    Block = _rv().Block
    return Block("14.1", (("markdown", "l = 1.2 m", ()), ("code", "x = 1", ())))


def _solution_notebook():
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.cells = [
        nbformat.v4.new_markdown_cell("## 14.1 Weighing"),
        nbformat.v4.new_code_cell("a = 1"),
        nbformat.v4.new_markdown_cell("l = 1.2 m", metadata={"tags": ["solution"]}),
    ]
    return nb


def _notebook():
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell("1", metadata={"tags": ["hide-cell"]})]
    return nb


def _figure():
    import matplotlib.pyplot as plt

    return plt.figure()


@functools.cache
def _explorers():
    from tractorlib.widgets.explorer import EXPLORERS

    return EXPLORERS


def _measured_args():
    return dict(
        weight=99.9e3,
        cg_ahead=1.1965,
        raised_front_load=40.7e3,
        tilt_angle=0.3646,
        cg_height=0.1913,
        pivot_to_cg=2.0087,
        pitch_inertia=28256.0,
        rear_wheel=(6.0e3, 200.0, 2),
        gravity=9.806,
    )


_built = False


def entries(group=None, name=None):
    """The catalog (built on first use), optionally one group or one callable."""
    global _built
    if not _built:
        _build()
        _built = True
    out = ENTRIES
    if group:
        groups = [group] if isinstance(group, str) else list(group)
        out = [e for e in out if e.group in groups]
    if name:
        out = [e for e in out if e.name == name or e.name.endswith("." + name)]
    return out


# ----------------------------------------------------------------- kind inference
_PARAM_LINE = re.compile(r"^\s*([A-Za-z_*][A-Za-z0-9_, *]*?)\s*:\s*(.+)$")


@functools.cache
def doc_types(obj) -> dict:
    """Parameter name -> numpydoc type line of ``obj``'s docstring (Parameters section)."""
    doc = inspect.getdoc(obj) or ""
    if inspect.isclass(obj) and "Parameters" not in doc:
        doc = inspect.getdoc(getattr(obj, "__init__", None)) or doc
    out = {}
    lines = doc.splitlines()
    in_params = False
    for i, line in enumerate(lines):
        if (
            line.strip() in ("Parameters", "Attributes", "Other Parameters")
            and i + 1 < len(lines)
            and set(lines[i + 1].strip()) == {"-"}
        ):
            in_params = True
            continue
        if (
            in_params
            and i + 1 < len(lines)
            and set(lines[i + 1].strip()) == {"-"}
            and (line.strip() not in ("Parameters", "Attributes", "Other Parameters"))
        ):
            in_params = False
        if in_params and line and not line.startswith(" "):
            m = _PARAM_LINE.match(line)
            if m:
                for n in m.group(1).split(","):
                    out.setdefault(n.strip().lstrip("*"), m.group(2))
    return out


def infer_kind(param: inspect.Parameter, value: Any, doctype: str) -> str:
    """The kind of a parameter from its default, its baseline value and its docstring type."""
    default = param.default
    opt = default is None or (doctype and re.search(r"\bNone\b", doctype.split("--")[0]))
    q = "?" if opt else ""
    dt = (doctype or "").split("--")[0]
    from tractorlib.tractor import Tractor

    probe = value if value is not None else default
    if param.kind is inspect.Parameter.VAR_KEYWORD:
        return "skip"
    if isinstance(probe, Tractor) or dt.startswith("Tractor"):
        return "tractor" + q
    if isinstance(probe, (bool, np.bool_)):
        return "flag"
    if isinstance(probe, (int, np.integer)) and not re.search(r"\bfloat\b", dt):
        return "int" + q
    if isinstance(probe, (float, np.floating)) or re.match(r"\s*(float|array|ndarray)", dt):
        if re.search(r"\barray|ndarray|array_like", dt):
            return "real" + q
        return "scalar" + q
    if isinstance(probe, np.ndarray):
        return "real" + q
    if isinstance(probe, str):
        return ("choice" if "{" in dt else "choice") + q
    if isinstance(probe, (tuple, list)):
        return "seq" + q
    if probe is None:
        return "skip"
    return "obj:" + type(probe).__name__ + q


# ------------------------------------------------------- spec sheets, calibration
COVERED_MODULES += [
    ("spec", "tractorlib.spec"),
    ("spec", "tractorlib.tire_size"),
    ("spec", "tractorlib.calibration"),
    ("spec", "tractorlib.field"),
]
GROUPS.append("spec")
EXCLUDED.update(
    {
        **{
            f"tractorlib.{n}": _RESULT
            for n in (
                "tire_size.TireSize",
                "spec.Assumption",
                "spec.SpecTractor",
                "spec.ChapterNumbers",
                "spec.SpecSensitivity",
                "calibration.SoilCalibration",
                "field.FieldComparison",
                "field.FieldVariants",
            )
        },
    }
)


@functools.cache
def SPEC():
    from tractorlib.spec import HOMEWORK_SPEC, load_spec

    return load_spec(HOMEWORK_SPEC)


@functools.cache
def SPEC_T():
    from tractorlib.spec import tractor_from_spec

    return tractor_from_spec(SPEC())


@functools.cache
def TRIALS():
    from tractorlib.field import KIM2022, load_field_trials

    return load_field_trials(KIM2022)


@functools.cache
def TX58():
    from tractorlib.spec import TX58_SPEC, load_spec, tractor_from_spec

    return tractor_from_spec(load_spec(TX58_SPEC)).tractor


@functools.cache
def CALIB():
    from tractorlib.calibration import calibrate_soil

    return calibrate_soil(T(), [10e3, 20e3, 30e3], [0.04, 0.07, 0.11], 1750e3)


def _build_spec(tl):
    g, sp, ts = "spec", "tractorlib.spec", "tractorlib.tire_size"
    cal, fd = "tractorlib.calibration", "tractorlib.field"
    fn(g, ts, "parse_tire_size", lambda: {"designation": "18.4R42"}, designation="str")
    fn(
        g,
        ts,
        "tire_from_size",
        lambda: {"designation": "14.9-30"},
        designation="str",
        inflation_pressure="scalar?",
        aspect_ratio="scalar?",
        deflection_ratio="scalar?",
        rolling_factor="scalar?",
        load_coefficient="scalar?",
        cornering_stiffness="scalar?",
    )
    opt = {
        n: "scalar?"
        for n in (
            "front_share",
            "front_lead",
            "torque_rise",
            "lowest_speed",
            "efficiency",
            "hitch_height",
            "hitch_behind",
            "front_inflation",
            "rear_inflation",
            "cg_height",
            "pitch_inertia",
            "front_tread",
            "rear_tread",
        )
    }
    fn(
        g,
        sp,
        "SpecSheet",
        lambda: {f.name: getattr(SPEC(), f.name) for f in dataclasses.fields(SPEC()) if f.init},
        name="str",
        source="str",
        front_tire="str",
        rear_tire="str",
        drive="choice",
        front_axle_load="scalar?",
        engine_speeds="seq?",
        engine_torques="seq?",
        gear_ratios="seq?",
        travel_speeds="seq?",
        gravity="scalar",
        sample=12,
        **opt,
    )
    fn(g, sp, "tractor_from_spec", lambda: {"spec": SPEC()}, spec="obj:SpecSheet", overrides="skip")
    fn(g, sp, "load_spec", lambda: {"path": str(tl.spec.HOMEWORK_SPEC)}, path="path")
    fn(
        g,
        sp,
        "chapter_numbers",
        lambda: {"tractor": t_(), "gear": 7, "drawbar_pull": 30e3},
        gear="int?",
        drawbar_pull="scalar?",
        drawbar_angle="scalar",
        cone_index="scalar",
        sample=10,
    )
    fn(
        g,
        sp,
        "spec_sensitivity",
        lambda: {"spec": SPEC(), "gear": 7, "drawbar_pull": 30e3},
        spec="obj:SpecSheet",
        gear="int?",
        drawbar_pull="scalar?",
        drawbar_angle="scalar",
        cone_index="scalar",
        change="scalar",
        sample=3,
    )
    fn(g, sp, "homework_round_trip", dict, sample=1)
    meth(g, "tractorlib.spec.SpecTractor", "report", SPEC_T)
    meth(
        g,
        "tractorlib.spec.SpecTractor",
        "assumption",
        SPEC_T,
        lambda: {"name": "cg_height"},
        name="choice",
    )
    meth(
        g,
        "tractorlib.spec.Assumption",
        "changed",
        lambda: SPEC_T().assumptions[0],
        lambda: {"change": 0.2},
        change="scalar",
    )
    nums = lambda: tl.spec.chapter_numbers(t_(), 7, 30e3)  # noqa: E731
    meth(g, "tractorlib.spec.ChapterNumbers", "as_dict", nums)
    meth(g, "tractorlib.spec.ChapterNumbers", "lines", nums)
    sens = functools.cache(lambda: tl.spec.spec_sensitivity(SPEC(), 7, 30e3))
    meth(g, "tractorlib.spec.SpecSensitivity", "table", sens)
    meth(g, "tractorlib.spec.SpecSensitivity", "text", sens)
    fn(
        g,
        cal,
        "calibrate_soil",
        lambda: {
            "tractor": t_(),
            "drawbar_pull": [10e3, 20e3, 30e3],
            "measured": [0.04, 0.07, 0.11],
            "cone_index": 1750e3,
        },
        drawbar_pull="real",
        measured="real",
        cone_index="real",
        measure="choice",
        gear="int?",
        drawbar_angle="scalar",
        bounds="seq",
        sample=8,
    )
    meth(
        g,
        "tractorlib.calibration.SoilCalibration",
        "cone_index",
        CALIB,
        lambda: {"cone_index": 1750e3},
        cone_index="real",
    )
    meth(g, "tractorlib.calibration.SoilCalibration", "text", CALIB)
    fn(g, fd, "load_field_trials", lambda: {"path": str(tl.field.KIM2022)}, path="path")
    fn(
        g,
        fd,
        "FieldTrial",
        lambda: {f.name: getattr(TRIALS()[0], f.name) for f in dataclasses.fields(TRIALS()[0])},
        soil="str",
        drawbar_pull_sd="scalar?",
        slip_sd="scalar?",
        tractive_efficiency_sd="scalar?",
    )
    fn(
        g,
        fd,
        "compare_field",
        lambda: {"tractor": TX58(), "trials": list(TRIALS())},
        trials="obj:FieldTrial[]",
        drawbar_angle="scalar",
        cone_index_factor="scalar",
    )
    comp = functools.cache(lambda: tl.field.compare_field(TX58(), TRIALS()))
    meth(g, "tractorlib.field.FieldComparison", "table", comp)
    meth(g, "tractorlib.field.FieldComparison", "text", comp)
    fn(
        g,
        fd,
        "field_variants",
        lambda: {"spec": SPEC(), "trials": list(TRIALS()), "variants": {"m": {"mass": 1e4}}},
        spec="obj:SpecSheet",
        trials="obj:FieldTrial[]",
        variants="skip",
        drawbar_angle="scalar",
        sample=6,
    )
    fv = functools.cache(lambda: tl.field.field_variants(SPEC(), TRIALS(), {}))
    meth(g, "tractorlib.field.FieldVariants", "table", fv)
    meth(g, "tractorlib.field.FieldVariants", "text", fv)


def t_():
    return T()
