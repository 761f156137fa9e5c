"""Offline explorers: an app's own sliders over a grid of frames rendered in advance.

The static HTML book cannot run Python, so it cannot call ``compute_<app>``. An *explorer*
is what it shows instead: the live app (:class:`~tractorlib.widgets.App`) is set to every
point of a grid of slider values at build time, and each PNG it renders is kept as one
frame. In the page, ``book/_static/explorer.js`` draws the app's sliders as HTML range
inputs over that grid and swaps the frame image as they move. The physics and the drawing
are the app's own (one implementation); the JavaScript only picks a file.

What is explored is an :class:`ExplorerSpec` in :data:`EXPLORERS`: for each slider, the
grid values in the slider's own (display) units, or nothing (the slider is held at the
app's default). An app of :data:`tractorlib.widgets.APPS` that has no spec gets one from its
slider definitions (:func:`default_spec`), so a new app gets an explorer by being
registered.

Files written by :func:`build_explorer` into ``folder``::

    f0000.webp ...   one frame per grid point (flat index, the last slider fastest)
    manifest.json    the sliders, their values and labels, each frame's message and readout
    manifest.js      the same, as ``window.tractorlibExplorers[name] = {...}`` (a page
                     opened from ``file://`` cannot fetch JSON, but it can load a script)

Frames are lossless WebP by default: pixel for pixel the app's PNG, at about half the
bytes (``fmt="png"`` keeps the app's PNG bytes as they are).

Examples
--------
>>> spec = EXPLORERS["ride"]
>>> [(a.name, len(a.values)) for a in explorer_axes(spec)]
[('travel_speed', 59), ('stiffness_scale', 3)]
>>> explorer_axes(spec)[0].labels[:3]
('0.50', '0.75', '1.00')
"""

from __future__ import annotations

import io
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

from .. import _validate as v
from ..errors import InputError

__all__ = [
    "Axis",
    "ExplorerSpec",
    "EXPLORERS",
    "register_explorer",
    "default_spec",
    "explorer_spec",
    "explorer_axes",
    "fixed_controls",
    "grid_values",
    "frame_count",
    "frame_name",
    "render_frame",
    "build_explorer",
    "start_explorer",
    "describe_grid",
]

#: Frame file format: ``"webp"`` (lossless, pixel-identical to the app's PNG) or ``"png"``.
FRAME_FORMAT = "webp"
#: Most frames a default grid (:func:`default_spec`) may have.
DEFAULT_BUDGET = 150
#: Digits of the frame number in file names (``f0042.webp``).
PAD = 4
#: The frame formats, and the most frames one explorer may have (a few minutes to render).
FORMATS = ("webp", "png")
MAX_FRAMES = 5000


@dataclass(frozen=True)
class ExplorerSpec:
    """Which slider values an explorer of one app covers.

    Attributes
    ----------
    app : str -- the app's name in :data:`tractorlib.widgets.APPS`
    grid : dict -- slider name -> tuple of values in the slider's display units (kN, deg,
        ...; ``(False, True)`` for a toggle), in slider order; a slider left out is held
        at the app's default value
    note : str -- why this grid (shown on the book page)
    """

    app: str
    grid: dict = field(default_factory=dict)
    note: str = ""

    def __post_init__(self):
        _app_name(self.app)
        v.instance("grid", self.grid, dict, "a dict of slider name -> values")
        for name, values in self.grid.items():
            v.instance("grid", name, str, "a dict keyed by slider names (str)")
            if isinstance(values, (str, bytes)) or not hasattr(values, "__len__"):
                raise InputError(f"grid[{name!r}]", values, "a sequence of slider values")
            if not 1 <= len(values) <= MAX_FRAMES:
                raise InputError(f"grid[{name!r}]", values, f"1 to {MAX_FRAMES} values")
        v.instance("note", self.note, str, "a string")


@dataclass(frozen=True)
class Axis:
    """One explored slider: its grid values and how the page shows them.

    Attributes
    ----------
    name : str -- the compute argument (the app's control name)
    label : str -- the slider's description, e.g. ``"drawbar pull (kN)"``
    unit : str -- unit of the values (``""`` when none)
    values : tuple -- the grid values, display units
    labels : tuple of str -- each value as the slider shows it (its readout format)
    default : int -- index of the value nearest the app's default
    kind : str -- ``"range"`` (a slider) or ``"toggle"`` (a check box)
    """

    name: str
    label: str
    unit: str
    values: tuple
    labels: tuple
    default: int
    kind: str


def _steps(lo, hi, step):
    """``lo, lo + step, ..., hi`` (both ends included), rounded to the step's digits."""
    n = int(round((hi - lo) / step))
    digits = max(0, -math.floor(math.log10(step)) + 2)
    return tuple(round(lo + i * step, digits) for i in range(n + 1))


def _apps():
    from . import APPS

    return APPS


def _app_name(name):
    """``name`` if it names an app of :data:`tractorlib.widgets.APPS`, else an error."""
    return v.choice("app", name, tuple(sorted(_apps())))


def _make_app(name):
    return _apps()[_app_name(name)][1]()


def _spec(spec):
    return v.instance("spec", spec, ExplorerSpec, "an ExplorerSpec")


def _controls(spec, controls):
    if controls is None:
        return _make_app(spec.app).controls
    return v.instance("controls", controls, dict, "a dict of the app's controls")


def _fmt_name(fmt):
    return v.choice("fmt", fmt, FORMATS)


#: The six apps of the book, each with the sliders that matter most at the finest steps.
EXPLORERS: dict[str, ExplorerSpec] = {}


def register_explorer(app, grid=None, note=""):
    """Register (or replace) the explorer of ``app``; ``grid=None`` means the default grid.

    Parameters
    ----------
    app : str -- name in :data:`tractorlib.widgets.APPS`
    grid : dict or None -- slider name -> values in display units (see :class:`ExplorerSpec`)
    note : str -- why this grid

    Returns
    -------
    ExplorerSpec

    Examples
    --------
    >>> register_explorer("ride", EXPLORERS["ride"].grid, EXPLORERS["ride"].note).app
    'ride'
    """
    _app_name(app)
    v.instance("note", note, str, "a string")
    if grid is not None:
        v.instance("grid", grid, dict, "a dict of slider name -> values")
    spec = default_spec(app) if grid is None else ExplorerSpec(app, dict(grid), note)
    if grid is None and note:
        spec = ExplorerSpec(app, spec.grid, note)
    EXPLORERS[app] = spec
    return spec


register_explorer(
    "drawbar",
    {
        "drawbar_pull": _steps(0.0, 150.0, 5.0),
        "hitch_height": (0.3, 0.55, 1.0),
        "slope": (0.0, 15.0),
    },
    "drawbar pull in 5 kN steps; hitch height and slope at a few values",
)
register_explorer(
    "operating_point",
    {"gear": tuple(range(1, 16)), "drawbar_pull": _steps(0.0, 100.0, 10.0)},
    "every gear; drawbar pull in 10 kN steps",
)
register_explorer(
    "rearward_overturn",
    {"slope": _steps(-10.0, 30.0, 5.0), "rotation_angle": _steps(0.0, 90.0, 5.0)},
    "slope and rotation in 5 deg steps; hitch height and drawbar angle at the homework values",
)
register_explorer(
    "ride",
    {"travel_speed": _steps(0.5, 15.0, 0.25), "stiffness_scale": (0.5, 1.0, 2.0)},
    "travel speed in 0.25 m/s steps (fine enough to meet every road-lope speed); "
    "three tyre stiffnesses; damping at 4 kN s/m",
)
register_explorer(
    "handling",
    {"speed": _steps(0.5, 20.0, 0.5), "rear_stiffness_scale": (0.3, 0.5, 0.7, 1.0, 1.5)},
    "speed in 0.5 m/s steps; five rear cornering stiffnesses (oversteer to understeer); "
    "steer angle 3 deg",
)
register_explorer(
    "lateral_overturn",
    {
        "speed": _steps(0.0, 12.0, 0.5),
        "turn_radius": (3.0, 5.0, 7.0, 12.0),
        "loader": (False, True),
    },
    "speed in 0.5 m/s steps; four turn radii; loader down or raised",
)


def _is_toggle(control):
    return not hasattr(control, "min")


def _fmt(control):
    if _is_toggle(control):
        return None
    fmt = getattr(control, "readout_format", None) or ""
    if type(control).__name__.startswith("Int"):
        return "d"
    return fmt or ".2f"


def _label(control, value):
    if _is_toggle(control):
        return "on" if value else "off"
    return format(int(value) if _fmt(control) == "d" else float(value), _fmt(control))


def default_spec(app, budget=DEFAULT_BUDGET):
    """A grid made from an app's slider definitions (for an app without a spec).

    Toggles get both states; the first slider about 20 steps from its minimum to its
    maximum; each further slider its minimum, default and maximum while the frame count
    stays within ``budget``; the rest stay at their defaults.

    Parameters
    ----------
    app : str -- name in :data:`tractorlib.widgets.APPS`
    budget : int -- most frames, 1 ... :data:`MAX_FRAMES`

    Returns
    -------
    ExplorerSpec

    Examples
    --------
    >>> spec = default_spec("handling")
    >>> len(spec.grid["speed"]), spec.grid["steer_angle"]
    (22, (0.5, 3.0, 30.0))
    """
    budget = v.integer("budget", budget, 1, MAX_FRAMES)
    controls = _make_app(app).controls
    grid, count = {}, 1
    first = True
    for name, c in controls.items():
        if _is_toggle(c):
            values = (False, True)
        elif first:
            n = max(1, round((c.max - c.min) / c.step / 20))
            values = _steps(c.min, c.max, c.step * n)
            if values[-1] != c.max:
                values = values + (c.max,)
            first = False
        else:
            values = tuple(sorted({c.min, c.value, c.max}))
        if count * len(values) <= budget:
            grid[name] = values
            count *= len(values)
    return ExplorerSpec(app, grid, "made from the app's sliders")


def explorer_spec(app):
    """The registered spec of ``app``, or its :func:`default_spec`.

    Examples
    --------
    >>> explorer_spec("drawbar").grid["slope"]
    (0.0, 15.0)
    """
    return EXPLORERS.get(_app_name(app)) or default_spec(app)


def explorer_axes(spec, controls=None):
    """The explored sliders of ``spec`` (:class:`Axis`, in the app's slider order).

    Parameters
    ----------
    spec : ExplorerSpec
    controls : dict, optional -- the app's controls (default: a new app's)

    Returns
    -------
    list of Axis

    Examples
    --------
    >>> a = explorer_axes(EXPLORERS["lateral_overturn"])[2]
    >>> a.kind, a.labels, a.default
    ('toggle', ('off', 'on'), 0)
    """
    controls = _controls(_spec(spec), controls)
    unknown = set(spec.grid) - set(controls)
    if unknown:
        raise InputError("grid", sorted(unknown), f"slider names of {spec.app}: {list(controls)}")
    axes = []
    for name, c in controls.items():
        if name not in spec.grid:
            continue
        values = tuple(spec.grid[name])
        default = min(range(len(values)), key=lambda i: abs(float(values[i]) - float(c.value)))
        axes.append(
            Axis(
                name=name,
                label=c.description,
                unit=getattr(c, "unit", "") or "",
                values=values,
                labels=tuple(_label(c, v) for v in values),
                default=default,
                kind="toggle" if _is_toggle(c) else "range",
            )
        )
    return axes


def fixed_controls(spec, controls=None):
    """The sliders ``spec`` holds fixed, as ``(label, value text)`` pairs.

    Examples
    --------
    >>> fixed_controls(EXPLORERS["ride"])
    [('damping per axle (kN s/m)', '4.0')]
    """
    controls = _controls(_spec(spec), controls)
    return [(c.description, _label(c, c.value)) for n, c in controls.items() if n not in spec.grid]


def frame_count(axes):
    """Number of grid points (frames).

    Examples
    --------
    >>> frame_count(explorer_axes(EXPLORERS["ride"]))
    177
    """
    return math.prod(len(a.values) for a in axes)


def grid_values(axes, index):
    """Slider values (display units) of frame ``index`` (the last axis varies fastest).

    Examples
    --------
    >>> axes = explorer_axes(EXPLORERS["ride"])
    >>> grid_values(axes, 4)
    {'travel_speed': 0.75, 'stiffness_scale': 1.0}
    """
    if not isinstance(axes, (list, tuple)) or not all(isinstance(a, Axis) for a in axes):
        raise InputError("axes", f"a {type(axes).__name__}", "a list of Axis (explorer_axes)")
    index = v.integer("index", index, 0, frame_count(axes) - 1)
    values = {}
    for a in reversed(axes):
        index, i = divmod(index, len(a.values))
        values[a.name] = a.values[i]
    return dict(reversed(list(values.items())))


def frame_name(index, fmt=FRAME_FORMAT):
    """File name of frame ``index``.

    Examples
    --------
    >>> frame_name(42)
    'f0042.webp'
    """
    index = v.integer("index", index, 0, 10**PAD - 1)
    fmt = _fmt_name(fmt)
    return f"f{index:0{PAD}d}.{fmt}"


def _encode(png, fmt):
    if fmt == "png":
        return png
    from PIL import Image

    img = Image.open(io.BytesIO(png))
    buf = io.BytesIO()
    img.save(buf, format="webp", lossless=True, quality=50, method=2)
    return buf.getvalue()


def render_frame(app, values, fmt="png"):
    """The frame of a live app at slider ``values`` (display units): its PNG, or as WebP.

    Parameters
    ----------
    app : App or str -- a live app, or an app name (a new app is made)
    values : dict -- slider name -> value, display units
    fmt : str -- ``"png"`` (the app's own bytes) or ``"webp"`` (lossless)

    Returns
    -------
    bytes

    Examples
    --------
    >>> render_frame("ride", {"travel_speed": 7.0})[:4]
    b'\\x89PNG'
    """
    from ._base import App

    app = (
        _make_app(app)
        if isinstance(app, str)
        else v.instance("app", app, App, "an App or an app name")
    )
    v.instance("values", values, dict, "a dict of slider name -> value")
    fmt = _fmt_name(fmt)
    app._palette = None  # a fresh PNG palette: the frame never depends on the ones before
    app.set(**values)
    return _encode(bytes(app.image.value), fmt)


def _figure_panels(fig):
    """The columns of panels of a drawn figure, as ``[x0, x1]`` fractions of its width.

    Each axes' extent (its labels and title included) is taken from the last draw; axes
    whose extents overlap horizontally form one column. The book's explorer shows each
    column as its own image on a narrow screen (the panels stacked).

    Examples
    --------
    >>> from matplotlib.backends.backend_agg import FigureCanvasAgg
    >>> from matplotlib.figure import Figure
    >>> fig = Figure(figsize=(8, 3), layout="constrained")
    >>> _ = fig.subplots(1, 2)
    >>> FigureCanvasAgg(fig).draw()
    >>> [[round(x, 1) for x in p] for p in _figure_panels(fig)]
    [[0.0, 0.5], [0.5, 1.0]]
    """
    renderer = fig._get_renderer()
    width = fig.bbox.width
    spans = []
    for ax in fig.axes:
        if not ax.get_visible():
            continue
        box = ax.get_tightbbox(renderer)
        if box is not None and box.width > 0:
            spans.append([max(0.0, box.x0 / width), min(1.0, box.x1 / width)])
    columns = []
    for x0, x1 in sorted(spans):
        if columns and x0 < columns[-1][1] - 0.01:
            columns[-1][1] = max(columns[-1][1], x1)
        else:
            columns.append([x0, x1])
    if not columns:
        return [[0.0, 1.0]]
    # the cuts half-way between columns; the outer edges at the figure's
    cuts = [0.0] + [(a[1] + b[0]) / 2 for a, b in zip(columns, columns[1:])] + [1.0]
    return [[round(float(cuts[i]), 4), round(float(cuts[i + 1]), 4)] for i in range(len(columns))]


def _render_chunk(name, grid, indices, folder, fmt):
    """Worker: render frames ``indices`` of the explorer of ``name`` into ``folder``.

    Returns ``([(index, message, readout, status), ...], panels)`` (:func:`_figure_panels`
    of the first frame).
    """
    app = _make_app(name)
    axes = explorer_axes(ExplorerSpec(name, grid), app.controls)
    out = []
    panels = None
    for index in indices:
        data = render_frame(app, grid_values(axes, index), fmt)
        (Path(folder) / frame_name(index, fmt)).write_bytes(data)
        if panels is None:
            panels = _figure_panels(app.figure)
        message = " ".join(app.message_text.get_text().split())
        out.append((index, message, app._painter.info.get_text(), app.result.status))
    return out, panels


def _chunks(n, size):
    return [list(range(i, min(n, i + size))) for i in range(0, n, size)]


def start_explorer(spec, folder, fmt=FRAME_FORMAT, executor=None, chunk=60):
    """Start rendering the frames of ``spec`` into ``folder``; returns ``finish()``.

    With an ``executor`` the frames are rendered in its workers while the caller goes on
    (the book executes its notebooks meanwhile); ``finish()`` waits for them, writes the
    manifest and returns it. Without one, everything happens in ``finish()``.

    Parameters
    ----------
    spec, folder, fmt, executor, chunk : see :func:`build_explorer`

    Returns
    -------
    callable -- ``finish() -> dict``, the manifest

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     finish = start_explorer(ExplorerSpec("ride", {"travel_speed": (5.0,)}), d)
    ...     finish()["frames"]
    1
    """
    _spec(spec)
    fmt = _fmt_name(fmt)
    chunk = v.integer("chunk", chunk, 1, MAX_FRAMES)
    if not isinstance(folder, (str, os.PathLike)):
        raise InputError("folder", f"a {type(folder).__name__}", "a path (str or Path)")
    first = _make_app(spec.app)
    controls = first.controls
    small = _smallest_text_px(first.figure)
    axes = explorer_axes(spec, controls)
    n = frame_count(axes)
    if n > MAX_FRAMES:
        raise InputError("spec", f"a grid of {n} frames", f"at most {MAX_FRAMES} frames")
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    args = [(spec.app, spec.grid, part, str(folder), fmt) for part in _chunks(n, chunk)]
    futures = None if executor is None else [executor.submit(_render_chunk, *a) for a in args]

    def finish():
        if futures is None:
            parts = [_render_chunk(*a) for a in args]
        else:
            parts = [f.result() for f in futures]
        return _write_manifest(spec, folder, fmt, axes, controls, parts, small)

    return finish


def build_explorer(spec, folder, fmt=FRAME_FORMAT, executor=None, chunk=60):
    """Render every frame of ``spec`` into ``folder`` and write its manifest.

    Parameters
    ----------
    spec : ExplorerSpec
    folder : path -- created if missing; frames, ``manifest.json``, ``manifest.js``
    fmt : str -- ``"webp"`` or ``"png"``
    executor : concurrent.futures.Executor, optional -- renders chunks of frames in
        parallel (each worker makes its own app); default: here, one after another
    chunk : int -- frames per task

    Returns
    -------
    dict -- the manifest (also in ``manifest.json``)

    Examples
    --------
    >>> import tempfile
    >>> spec = ExplorerSpec("ride", {"travel_speed": (5.0, 7.0)})
    >>> with tempfile.TemporaryDirectory() as d:
    ...     m = build_explorer(spec, d)
    ...     sorted(p.name for p in Path(d).iterdir())
    ['f0000.webp', 'f0001.webp', 'manifest.js', 'manifest.json']
    >>> m["frames"], m["statuses"]
    (2, ['ok', 'resonance'])
    """
    return start_explorer(spec, folder, fmt, executor, chunk)()


def _smallest_text_px(fig):
    """Height, in frame pixels, of the smallest visible text of a drawn app figure (the
    book's explorer shows a phone's panels large enough for it to be about 10 CSS px)."""
    from matplotlib.text import Text

    sizes = [
        t.get_fontsize() * fig.dpi / 72.0
        for t in fig.findobj(Text)
        if t.get_visible() and t.get_text().strip()
    ]
    return round(min(sizes), 2) if sizes else 10.0


def _write_manifest(spec, folder, fmt, axes, controls, parts, small=10.0):
    n = frame_count(axes)
    rows = sorted(r for part, _ in parts for r in part)
    panels = next((p for _, p in parts if p), [[0.0, 1.0]])
    texts: list[str] = []
    where: dict[str, int] = {}

    def text_id(text):
        if text not in where:
            where[text] = len(texts)
            texts.append(text)
        return where[text]

    manifest = {
        "app": spec.app,
        "note": spec.note,
        "ext": fmt,
        "pad": PAD,
        "frames": n,
        "axes": [
            {
                "name": a.name,
                "label": a.label,
                "unit": a.unit,
                "kind": a.kind,
                "values": list(a.values),
                "labels": list(a.labels),
                "default": a.default,
            }
            for a in axes
        ],
        "fixed": fixed_controls(spec, controls),
        "panels": panels,
        "min_text_px": small,
        "texts": texts,
        "messages": [text_id(r[1]) for r in rows],
        "readouts": [text_id(r[2]) for r in rows],
        "statuses": [r[3] for r in rows],
    }
    manifest["bytes"] = sum((folder / frame_name(i, fmt)).stat().st_size for i in range(n))
    text = json.dumps(manifest, separators=(",", ":"), ensure_ascii=False)
    (folder / "manifest.json").write_text(text, encoding="utf-8")
    js = (
        "window.tractorlibExplorers = window.tractorlibExplorers || {};\n"
        f"window.tractorlibExplorers[{json.dumps(spec.app)}] = {text};\n"
    )
    (folder / "manifest.js").write_text(js, encoding="utf-8")
    return manifest


def describe_grid(spec):
    """One sentence saying which values the explorer covers (for the book page).

    Examples
    --------
    >>> describe_grid(EXPLORERS["ride"])  # doctest: +NORMALIZE_WHITESPACE
    'travel speed (m/s) 0.50 to 15.00 (59 values); tyre stiffness factor 0.50 to 2.00
    (3 values); fixed: damping per axle (kN s/m) 4.0.'
    """
    controls = _make_app(_spec(spec).app).controls
    parts = []
    for a in explorer_axes(spec, controls):
        if a.kind == "toggle":
            parts.append(f"{a.label} off and on")
        else:
            parts.append(f"{a.label} {a.labels[0]} to {a.labels[-1]} ({len(a.values)} values)")
    fixed = fixed_controls(spec, controls)
    if fixed:
        parts.append("fixed: " + ", ".join(f"{label} {text}" for label, text in fixed))
    return "; ".join(parts) + "."


def worker_count():
    """Processes for rendering frames: ``TRACTORLIB_EXPLORER_WORKERS`` or up to 2."""
    env = os.environ.get("TRACTORLIB_EXPLORER_WORKERS")
    return max(1, int(env)) if env else max(1, min(2, os.cpu_count() or 1))
