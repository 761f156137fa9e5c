"""Interactive apps (ipywidgets) over the chapter's analyses, one module per app.

Each app has three parts, in two modules: the pure logic in
``tractorlib.widgets.compute.<app>`` (importable without matplotlib and ipywidgets, see
:mod:`tractorlib.widgets.compute`) and the view in ``tractorlib.widgets.<app>``:

``compute_<app>(**slider_values) -> result``
    The pure logic: calls the physics modules (:mod:`~tractorlib.statics`,
    :mod:`~tractorlib.stability`, :mod:`~tractorlib.ride`, :mod:`~tractorlib.handling`)
    and returns a frozen result object (an :class:`AppResult`) of plain numbers in SI
    units, with ``status`` (``"ok"`` or a status word) and ``message`` (``None``, or a
    sentence explaining why the request is impossible or what limits it: the status
    message of :mod:`tractorlib.results` plus the app's bound). It never raises for a
    value the sliders can produce: physically impossible states come back as a status and
    a message, never as a traceback.
``<app>_app(tractor=None, ...) -> App``
    The widget: an :class:`App` (an ``ipywidgets.VBox``) holding the sliders and an
    ``ipywidgets.Image`` with a PNG rendered from a matplotlib Agg figure. A
    :class:`Painter` draws the figure once; every slider change calls ``compute_<app>``,
    moves the artists (``set_data``/``set_xy``/``set_text``) and re-renders the PNG.
    Impossible states are said once, in red words above the figure (``app.message``),
    never drawn over the data. This works
    the same in JupyterLab, under nbval and in a headless browser, without
    ``%matplotlib widget``.
``static_<app>(tractor=None) -> Figure``
    The static twin: a sweep plot or small multiples carrying the app's meaning into the
    static book (where live widgets cannot run).

Apps (the :data:`APPS` registry maps these names to the three functions):

=====================  ================================================  ========
name                   sliders                                           section
=====================  ================================================  ========
``drawbar``            drawbar pull, hitch height, slope                 14.4-14.5
``operating_point``    gear, drawbar pull                                14.5
``rearward_overturn``  slope, hitch height, drawbar angle, rotation      14.6
``ride``               travel speed, tyre stiffness factor, damping      14.7
``handling``           speed, steer angle                                14.8
``lateral_overturn``   speed, turn radius, loader on/off                 14.9
``ballast``            front weights, rear ballast, drawbar pull         design
``lead``               4WD lead, drawbar pull                            design
=====================  ================================================  ========

``ballast`` and ``lead`` go beyond the chapter (notebook 14.13, setting up the tractor:
:mod:`tractorlib.design`).

Sliders show engineering units (kN, deg, km/h where marked); ``compute_*`` take SI.

Examples
--------
>>> from tractorlib.widgets import compute_drawbar, drawbar_app
>>> r = compute_drawbar(drawbar_pull=140e3, hitch_height=1.1)
>>> r.limited_by, r.message.startswith("the front wheels would lift")
('stability', True)
>>> app = drawbar_app()
>>> app.set(drawbar_pull=20.0)          # slider units: kN
>>> app.result.status
'ok'
"""

from __future__ import annotations

from .compute import (
    COMPUTE,
    DEFAULT_DRAWBAR_ANGLE,
    DEFAULT_LOADER,
    AppError,
    AppResult,
    BallastResult,
    DrawbarResult,
    HandlingResult,
    LateralOverturnAppResult,
    LeadResult,
    OperatingPointResult,
    RearwardOverturnResult,
    RideResult,
    compute_ballast,
    compute_drawbar,
    compute_handling,
    compute_lateral_overturn,
    compute_lead,
    compute_operating_point,
    compute_rearward_overturn,
    compute_ride,
    explain,
)

__all__ = [
    "COMPUTE",
    "compute_drawbar",
    "compute_operating_point",
    "compute_rearward_overturn",
    "compute_ride",
    "compute_handling",
    "compute_lateral_overturn",
    "compute_ballast",
    "compute_lead",
    "DEFAULT_DRAWBAR_ANGLE",
    "DEFAULT_LOADER",
    "AppResult",
    "AppError",
    "explain",
    "DrawbarResult",
    "OperatingPointResult",
    "RearwardOverturnResult",
    "RideResult",
    "HandlingResult",
    "LateralOverturnAppResult",
    "BallastResult",
    "LeadResult",
]

try:  # the views draw with matplotlib; without it the compute half above still works
    import matplotlib  # noqa: F401
except ModuleNotFoundError:  # pragma: no cover - matplotlib is a core dependency
    pass
else:
    from ._base import App, Painter
    from .ballast import ballast_app, static_ballast
    from .drawbar import drawbar_app, static_drawbar
    from .handling import handling_app, static_handling
    from .lateral import lateral_overturn_app, static_lateral_overturn
    from .lead import lead_app, static_lead
    from .operating_point import operating_point_app, static_operating_point
    from .rearward import rearward_overturn_app, static_rearward_overturn
    from .ride import ride_app, static_ride

    __all__ += [
        "App",
        "APPS",
        "Painter",
        "drawbar_app",
        "static_drawbar",
        "operating_point_app",
        "static_operating_point",
        "rearward_overturn_app",
        "static_rearward_overturn",
        "ride_app",
        "static_ride",
        "handling_app",
        "static_handling",
        "lateral_overturn_app",
        "static_lateral_overturn",
        "ballast_app",
        "static_ballast",
        "lead_app",
        "static_lead",
    ]

    #: name -> (compute, app, static) for every app
    APPS = {
        "drawbar": (compute_drawbar, drawbar_app, static_drawbar),
        "operating_point": (compute_operating_point, operating_point_app, static_operating_point),
        "rearward_overturn": (
            compute_rearward_overturn,
            rearward_overturn_app,
            static_rearward_overturn,
        ),
        "ride": (compute_ride, ride_app, static_ride),
        "handling": (compute_handling, handling_app, static_handling),
        "lateral_overturn": (
            compute_lateral_overturn,
            lateral_overturn_app,
            static_lateral_overturn,
        ),
        # beyond the chapter (notebook 14.13): setting up the tractor
        "ballast": (compute_ballast, ballast_app, static_ballast),
        "lead": (compute_lead, lead_app, static_lead),
    }
