"""Interactive apps (ipywidgets) over the chapter's analyses, one function per app.

Each app has three parts:

``compute_<app>(**slider_values) -> dict``
    The pure logic: calls the physics modules (:mod:`~tractorlib.statics`,
    :mod:`~tractorlib.stability`, :mod:`~tractorlib.ride`, :mod:`~tractorlib.handling`)
    and returns plain numbers in SI units plus ``"status"`` (``"ok"`` or a status word)
    and ``"message"`` (``None``, or a sentence explaining why the request is impossible or
    what limits it). It never raises for a value the sliders can produce: physically
    impossible states come back as a status and a message, never as a traceback.
``<app>_app(tractor=None, ...) -> App``
    The widget: an :class:`App` (an ``ipywidgets.VBox``) holding the sliders and an
    ``ipywidgets.Image`` with a PNG rendered from a matplotlib Agg figure. The figure is
    drawn once; every slider change calls ``compute_<app>``, moves the artists
    (``set_data``/``set_xy``/``set_text``) and re-renders the PNG. Impossible states are
    written ON the figure in red (``app.message_text``). This works the same in JupyterLab,
    under nbval and in a headless browser, without ``%matplotlib widget``.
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
=====================  ================================================  ========

Sliders show engineering units (kN, deg, km/h where marked); ``compute_*`` take SI.

Examples
--------
>>> from tractorlib.widgets import compute_drawbar, drawbar_app
>>> r = compute_drawbar(drawbar_pull=140e3, hitch_height=1.1)
>>> r["limited_by"], r["message"].startswith("front wheels lift")
('stability', True)
>>> app = drawbar_app()
>>> app.set(drawbar_pull=20.0)          # slider units: kN
>>> app.result["status"]
'ok'
"""

from __future__ import annotations

import functools
import html
import io
import math
import time

import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from . import drawing
from . import ride as _ride
from . import stability as _stab
from . import statics as _statics
from .errors import InputError, PhysicalLimitError
from .tractor import Hitch, load_tractor

try:
    import ipywidgets as _w
except ImportError:  # pragma: no cover - the notebooks extra installs it
    _w = None

__all__ = [
    "App",
    "APPS",
    "compute_drawbar",
    "drawbar_app",
    "static_drawbar",
    "compute_operating_point",
    "operating_point_app",
    "static_operating_point",
    "compute_rearward_overturn",
    "rearward_overturn_app",
    "static_rearward_overturn",
    "compute_ride",
    "ride_app",
    "static_ride",
    "compute_handling",
    "handling_app",
    "static_handling",
    "compute_lateral_overturn",
    "lateral_overturn_app",
    "static_lateral_overturn",
    "DEFAULT_DRAWBAR_ANGLE",
    "DEFAULT_LOADER",
]

#: Drawbar angle alpha used by the homework (problems 14.4-14.6), rad.
DEFAULT_DRAWBAR_ANGLE = math.radians(15.0)
#: The loaded front-end loader of problem 14.11 (loader 4 kN + load 5 kN, CG 2.0 m ahead of
#: and 1.75 m above the rear axle).
DEFAULT_LOADER = _stab.FrontLoader(9000.0, 2.0, 1.75)

_DPI = 72
_MSG_KW = dict(
    color="#b00000",
    fontsize=11,
    fontweight="bold",
    ha="center",
    va="top",
    bbox=dict(boxstyle="round", fc="#fff0f0", ec="#b00000"),
    zorder=20,
)

kN, deg = 1e3, math.pi / 180


@functools.lru_cache(maxsize=4)
def _homework_tractor():
    return load_tractor()


def _tractor(tractor):
    return _homework_tractor() if tractor is None else tractor


@functools.lru_cache(maxsize=64)
def _with_hitch_height(tractor, hitch_height):
    """The tractor with its hitch ``hitch_height`` m above the ground (same setback)."""
    return tractor.with_hitch(Hitch(tractor.hitch.behind, tractor.r_r - hitch_height))


def _hitch_tractor(tractor, hitch_height):
    if hitch_height is None:
        return tractor
    lo, hi = 0.05, tractor.r_r + 1.0
    if not lo <= hitch_height <= hi:
        raise InputError("hitch_height", hitch_height, f"{lo:g} <= hitch_height <= {hi:.3g} m", "m")
    return _with_hitch_height(tractor, round(float(hitch_height), 6))


def _fail(result, status, message):
    result["status"], result["message"] = status, message
    return result


# =============================================================================== the App
class App(_w.VBox if _w is not None else object):
    """An interactive app: sliders above an image of a matplotlib (Agg) figure.

    Attributes
    ----------
    name : str -- the app's name in :data:`APPS`
    controls : dict -- slider (or toggle) widgets by ``compute_<app>`` argument name
    image : ipywidgets.Image -- the rendered PNG (``image.value`` are its bytes)
    readout : ipywidgets.HTML -- the main numbers as text below the figure
    figure : matplotlib.figure.Figure -- drawn once, updated in place
    message_text : matplotlib Text -- the on-figure message (empty when all is well)
    result : dict -- the last ``compute_<app>`` result
    timings : list of float -- seconds per update (callback plus redraw)

    Methods
    -------
    set(**values) -- set sliders (slider units) and update once
    update() -- recompute from the current slider values and redraw
    """

    def __init__(self, name, compute, controls, to_si, painter, figsize, tractor, extra):
        self.name = name
        self._compute, self._to_si, self._painter = compute, to_si, painter
        self._tractor, self._extra = tractor, extra
        self.controls = controls
        self.figure = Figure(figsize=figsize, dpi=_DPI, layout="constrained")
        self.canvas = FigureCanvasAgg(self.figure)
        painter.setup(self.figure)
        self.figure.canvas.draw()  # fix the constrained layout once
        self.figure.set_layout_engine("none")
        self.message_text = self.figure.text(0.5, 0.985, "", **_MSG_KW)
        self._background = None
        self.image = _w.Image(format="png", layout=_w.Layout(max_width="100%"))
        self.image.add_class("tractorlib-figure")
        self.readout = _w.HTML()
        self.readout.add_class("tractorlib-readout")
        self.timings = []
        self.result = None
        self._hold = False
        for c in controls.values():
            c.observe(self._on_change, names="value")
        box = _w.Box(
            list(controls.values()), layout=_w.Layout(display="flex", flex_flow="row wrap")
        )
        super().__init__([box, self.image, self.readout])
        self.add_class(f"tractorlib-app-{name}")
        self.update()

    def values(self):
        """Current slider values converted to the SI keyword arguments of compute."""
        raw = {k: c.value for k, c in self.controls.items()}
        return self._to_si(raw)

    def _on_change(self, change):
        if not self._hold:
            self.update()

    def set(self, **values):
        """Set sliders (in their displayed units) and update once."""
        unknown = set(values) - set(self.controls)
        if unknown:
            raise InputError("control", sorted(unknown), f"one of {sorted(self.controls)}")
        self._hold = True
        try:
            for k, val in values.items():
                self.controls[k].value = val
        finally:
            self._hold = False
        self.update()

    def update(self):
        """Recompute from the sliders, move the artists, re-render the PNG; returns the result."""
        t0 = time.perf_counter()
        try:
            res = self._compute(**self.values(), tractor=self._tractor, **self._extra)
        except (InputError, PhysicalLimitError) as err:  # defensive: never a traceback
            res = {"status": "error", "message": str(err)}
        self.result = res
        try:
            self._painter.draw(res)
        except (InputError, PhysicalLimitError, ValueError) as err:  # pragma: no cover
            res["message"] = (res.get("message") or "") + f" (drawing: {err})"
        self.message_text.set_text(_wrap(res.get("message") or ""))
        self.image.value = self._render()
        info = getattr(self._painter, "info", None)
        text = info.get_text() if info is not None else ""
        self.readout.value = (
            f"<pre style='margin:0 0 0 8px; font-size:12px'>{html.escape(text)}</pre>"
            if text
            else ""
        )
        self.timings.append(time.perf_counter() - t0)
        return res

    def _dynamic(self):
        arts = [
            a for a in self._painter.dynamic_artists() if isinstance(a, matplotlib.artist.Artist)
        ]
        arts.append(self.message_text)
        for a in arts:
            a.set_animated(True)
        return sorted(arts, key=lambda a: a.get_zorder())

    def _render(self):
        """PNG bytes of the figure: a cached background plus the moving artists (blitting)."""
        from PIL import Image

        arts = self._dynamic()
        if self._background is None:
            self.canvas.draw()  # animated artists are left out
            self._background = self.canvas.copy_from_bbox(self.figure.bbox)
        else:
            self.canvas.restore_region(self._background)
        renderer = self.canvas.get_renderer()
        for a in arts:
            if a.get_visible():
                a.draw(renderer)
        w, h = self.canvas.get_width_height()
        img = Image.frombuffer("RGBA", (w, h), self.canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
        img = img.convert("RGB")  # opaque figure: a quarter less to encode
        buf = io.BytesIO()
        img.save(buf, format="png", compress_level=1)
        return buf.getvalue()

    def redraw_full(self):
        """Drop the cached background (after changing static parts of the figure)."""
        self._background = None

    def figure_texts(self):
        """All text on the figure (titles, labels, message) as one string (for tests)."""
        return "\n".join(t.get_text() for t in self.figure.findobj(matplotlib.text.Text))


class _Readout:
    """Numbers shown beside the figure (an HTML readout: cheaper than redrawn text)."""

    def __init__(self):
        self.text = ""

    def set_text(self, text):
        self.text = text

    def get_text(self):
        return self.text


def _wrap(msg, width=90):
    import textwrap

    return "\n".join(textwrap.wrap(msg, width)) if msg else ""


def _slider(kind, value, lo, hi, step, label, unit, fmt=None, continuous=False):
    cls = {"float": _w.FloatSlider, "int": _w.IntSlider}[kind]
    kw = dict(
        value=value,
        min=lo,
        max=hi,
        step=step,
        description=label,
        continuous_update=continuous,
        style={"description_width": "initial"},
        layout=_w.Layout(width="330px"),
    )
    if fmt:
        kw["readout_format"] = fmt
    s = cls(**kw)
    s.unit = unit
    return s


def _need_widgets():
    if _w is None:  # pragma: no cover
        raise ImportError("ipywidgets is needed for the apps: pip install 'tractorlib[notebooks]'")


def _static_fig(figsize=(9, 3.6), ncols=2):
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, ncols, figsize=figsize, layout="constrained")
    plt.close(fig)
    return fig, axes


# ======================================================== 1. drawbar (14.4-14.5)
def compute_drawbar(
    drawbar_pull=20e3,
    hitch_height=None,
    slope=0.0,
    gear=3,
    drawbar_angle=DEFAULT_DRAWBAR_ANGLE,
    cone_index=1750e3,
    tractor=None,
    sweep=True,
):
    """Axle reactions, weight transfer and the limit on the pull (secs 14.4-14.5).

    Parameters
    ----------
    drawbar_pull : float, N -- ``P cos(alpha)``
    hitch_height : float, m, optional -- hitch above the ground (default the tractor's
        hitch; the setback behind the axle is kept)
    slope : float, rad -- beta, uphill positive
    gear : int -- gear for the power limit (default 3, as in problem 14.5(c))
    drawbar_angle : float, rad -- alpha (default 15 deg, problems 14.4-14.6)
    cone_index : float, Pa
    tractor : Tractor, optional -- default the homework tractor
    sweep : bool -- also return the reactions over a sweep of pulls (for the plot) and
        locate the largest pull and the limit that sets it

    Returns
    -------
    dict
        ``R_f``, ``R_r`` (N, from :func:`~tractorlib.statics.operating_point`, NaN when
        impossible), ``R_f0``, ``R_r0`` (with no pull, same slope), ``transfer``
        (``R_f0 - R_f``, the drawbar weight transfer off the front axle, N),
        ``stability_pull`` (``P_s cos(alpha)``, eq. 14.21, with the model's rear
        resistance ratio), ``lift_margin`` (``stability_pull - drawbar_pull``, N) and
        ``front_share`` (``R_f / R_f0``), ``slip``, ``status`` (the operating point's:
        ``"ok"``, ``"front_lift"``, ``"traction"``, ``"torque"``, ``"braking"``,
        ``"rear_lift"``; with ``sweep``, past the largest pull: the status of the limit met
        first as the pull rises), ``message``; with ``sweep``: ``pulls``, ``R_f_sweep``,
        ``R_r_sweep``, ``status_sweep`` (the solvable part of the sweep, for plots),
        ``max_pull`` and ``limited_by`` (``"stability"``, ``"traction"`` or ``"power"``:
        the first limit met as the pull rises, located on a 0.25 kN grid of pulls from 0
        to 160 kN solved in one vectorised call).

    Examples
    --------
    >>> r = compute_drawbar(30e3, slope=0.0, gear=7)
    >>> r["status"], round(r["R_f"] / 1e3, 1), r["limited_by"]
    ('ok', 34.2, 'traction')
    >>> compute_drawbar(30e3, slope=0.0, gear=1, hitch_height=0.85)["status"]
    'ok'
    """
    t = _hitch_tractor(_tractor(tractor), hitch_height)
    pull = float(drawbar_pull)
    res = {
        "drawbar_pull": pull,
        "slope": float(slope),
        "drawbar_angle": float(drawbar_angle),
        "hitch_height": t.r_r - t.hitch.below,
        "gear": int(gear),
    }
    args = dict(slope=slope, drawbar_angle=drawbar_angle, cone_index=cone_index)
    if sweep:
        sw = _drawbar_sweep(t, float(slope), int(gear), float(drawbar_angle), float(cone_index))
        res.update({k: val for k, val in sw.items() if not k.startswith("_")})
        if pull <= sw["max_pull"]:
            op = _statics.operating_point(t, pull, gear, **args)
            cur = dict(R_f=op.R_f, R_r=op.R_r, slip=op.s_r, rho_r=op.rho_r, status=op.status)
        else:
            # beyond the first limit met as the pull rises (the sweep found it): the solver
            # fails there; report that first limit rather than whichever one it names
            cur = dict(
                R_f=math.nan,
                R_r=math.nan,
                slip=math.nan,
                rho_r=math.nan,
                status=_STATUS_OF.get(sw["limited_by"], sw["_status_first_bad"]),
            )
        zero = sw["_zero"]
    else:
        op = _statics.operating_point(t, np.array([0.0, pull]), gear, **args)
        pick = lambda f, i: float(np.asarray(getattr(op, f))[i])  # noqa: E731
        zero = dict(R_f=pick("R_f", 0), R_r=pick("R_r", 0), rho_r=pick("rho_r", 0))
        cur = dict(
            R_f=pick("R_f", 1),
            R_r=pick("R_r", 1),
            slip=pick("s_r", 1),
            rho_r=pick("rho_r", 1),
            status=str(np.asarray(op.status)[1]),
        )
    res.update(
        R_f=float(cur["R_f"]),
        R_r=float(cur["R_r"]),
        R_f0=zero["R_f"],
        R_r0=zero["R_r"],
        slip=float(cur["slip"]),
        status=str(cur["status"]),
    )
    res["transfer"] = res["R_f0"] - res["R_f"]
    res["front_share"] = res["R_f"] / res["R_f0"] if res["R_f0"] > 0 else math.nan
    rho = next((float(x) for x in (cur["rho_r"], zero["rho_r"]) if math.isfinite(x)), 0.0325)
    try:
        sl = _statics.stability_limited_pull(
            t, slope=slope, drawbar_angle=drawbar_angle, rear_resistance_ratio=rho
        )
        res["stability_pull"] = float(sl.pull)
    except PhysicalLimitError:
        res["stability_pull"] = 0.0
    res["lift_margin"] = res["stability_pull"] - pull
    res["message"] = _drawbar_message(res, t)
    return res


#: fine pull grid of the drawbar app, N (0.25 kN steps): one vectorised solve finds the limit
_DRAWBAR_FINE = np.linspace(0.0, 160e3, 641)


@functools.lru_cache(maxsize=256)
def _drawbar_sweep(t, slope, gear, drawbar_angle, cone_index):
    """Reactions over the pull sweep and the first limit met (cached: pull-independent)."""
    op = _statics.operating_point(
        t, _DRAWBAR_FINE, gear, slope=slope, drawbar_angle=drawbar_angle, cone_index=cone_index
    )
    s = np.asarray(op.status)
    R_f, R_r, rho = (np.asarray(x, dtype=float) for x in (op.R_f, op.R_r, op.rho_r))
    bad = np.flatnonzero(s != "ok")
    if bad.size == 0:
        k, out = (
            s.size,
            {"max_pull": math.inf, "limited_by": "none in range", "_status_first_bad": "ok"},
        )
    else:
        k = int(bad[0])
        out = {
            "max_pull": float(_DRAWBAR_FINE[k - 1]) if k > 0 else 0.0,
            "limited_by": _LIMIT_OF.get(str(s[k]), str(s[k])),
            "_status_first_bad": str(s[k]),
        }
    # the plotted curves: every 8th point (2 kN) of the solvable range plus its last point
    idx = np.unique(np.concatenate([np.arange(0, k, 8), [k - 1] if k > 0 else []]).astype(int))
    out.update(
        pulls=_DRAWBAR_FINE[idx],
        R_f_sweep=R_f[idx],
        R_r_sweep=R_r[idx],
        status_sweep=s[idx],
        _zero=dict(R_f=float(R_f[0]), R_r=float(R_r[0]), rho_r=float(rho[0])),
    )
    for a in out.values():
        if isinstance(a, np.ndarray):
            a.setflags(write=False)
    return out


_LIMIT_OF = {
    "front_lift": "stability",
    "traction": "traction",
    "torque": "power",
    "rear_lift": "stability",
    "braking": "braking",
}


_STATUS_OF = {"stability": "front_lift", "traction": "traction", "power": "torque"}


def _drawbar_message(res, t):
    st = res["status"]
    if st == "ok":
        return None
    if st == "front_lift":
        ps = res["max_pull"] if res.get("limited_by") == "stability" else res["stability_pull"]
        return f"front wheels lift: pull above P_s cos(alpha) = {ps / kN:.1f} kN (eq. 14.21)"
    if st == "traction":
        return (
            "traction insufficient: the rear tyres cannot develop the thrust for "
            f"{res['drawbar_pull'] / kN:.1f} kN at any slip (eq. 14.22)"
        )
    if st == "torque":
        return (
            f"engine torque insufficient in gear {res['gear']}: power limits the pull (eq. 14.23)"
        )
    if st == "braking":
        return "downhill: the drive wheels would have to brake (outside this driving model)"
    if st == "rear_lift":
        return "rear axle unloaded: the tractor would tip forward"
    return st


class _DrawbarPainter:
    def dynamic_artists(self):
        arts = [self.lf, self.lr, self.now, self.pf, self.pr, self.span, self.lim, self.info]
        arts += self.sketch.artists if self.sketch is not None else []
        for arr, txt in self.arrows.values():
            arts += [arr, txt]
        return arts

    def setup(self, fig):
        self.ax, self.ax2 = fig.subplots(1, 2, gridspec_kw=dict(width_ratios=[1, 1.25]))
        ax = self.ax
        (self.lf,) = ax.plot([], [], "C2-", label="R_f front")
        (self.lr,) = ax.plot([], [], "C0-", label="R_r rear")
        self.now = ax.axvline(0, color="k", lw=1)
        (self.pf,) = ax.plot([], [], "C2o")
        (self.pr,) = ax.plot([], [], "C0o")
        self.span = ax.axvspan(160, 170, color="C3", alpha=0.12)
        self.lim = ax.text(0.98, 0.97, "", transform=ax.transAxes, ha="right", va="top", fontsize=9)
        ax.set_xlim(0, _DRAWBAR_FINE[-1] / kN)
        ax.set_ylim(0, 130)
        ax.set_xlabel("drawbar pull P cos(alpha) (kN)")
        ax.set_ylabel("axle reaction (kN)")
        ax.legend(loc="upper left", fontsize=8)
        ax.grid(alpha=0.3)
        self.sketch = None
        self.arrows = {}
        self.info = _Readout()

    def draw(self, r):
        if "pulls" in r:
            self.lf.set_data(r["pulls"] / kN, r["R_f_sweep"] / kN)
            self.lr.set_data(r["pulls"] / kN, r["R_r_sweep"] / kN)
        x = r["drawbar_pull"] / kN
        self.now.set_xdata([x, x])
        self.pf.set_data([x], [r["R_f"] / kN])
        self.pr.set_data([x], [r["R_r"] / kN])
        mp = r.get("max_pull", math.inf)
        xm = min(mp, _DRAWBAR_FINE[-1]) / kN
        self.span.set_x(xm)
        self.span.set_width(_DRAWBAR_FINE[-1] / kN - xm + 1)
        self.lim.set_text(
            f"max pull {mp / kN:.1f} kN\nlimited by {r.get('limited_by', '?')}"
            if math.isfinite(mp)
            else "no limit in range"
        )
        ax2 = self.ax2
        t = _hitch_tractor(
            _homework_tractor() if self.tractor is None else self.tractor, r["hitch_height"]
        )
        if self.sketch is None or self.sketch.tractor is not t:
            for a in list(ax2.patches) + list(ax2.lines):
                a.remove()
            self.sketch = drawing.draw_tractor(ax2, t, slope=r["slope"], alpha=0.7)
            ax2.set_xlim(-2.6, t.wheelbase + 1.4)
            ax2.set_ylim(-1.0, 3.6)
            ax2.set_xticks([])
            ax2.set_yticks([])
            ax2.set_xlabel("")
            ax2.set_ylabel("")
        else:
            self.sketch.update(0.0, 0.0, r["slope"])
        for arr, txt in self.arrows.values():
            arr.remove()
            txt.remove()
        forces = {
            "R_f": r["R_f"],
            "R_r": r["R_r"],
            "P": r["drawbar_pull"] / math.cos(r["drawbar_angle"]),
        }
        forces = {k: (0.0 if not math.isfinite(val) else val) for k, val in forces.items()}
        self.arrows = drawing.draw_forces(
            ax2,
            t,
            forces,
            drawbar_angle=r["drawbar_angle"],
            slope=r["slope"],
            scale=1.2 / 100e3,
            sketch=self.sketch,
            fontsize=9,
            math_labels=False,
            values=False,
        )
        lines = [
            f"R_f  {r['R_f'] / kN:7.1f} kN   (no pull {r['R_f0'] / kN:.1f})",
            f"R_r  {r['R_r'] / kN:7.1f} kN   (no pull {r['R_r0'] / kN:.1f})",
            f"transfer off front {r['transfer'] / kN:6.1f} kN",
            f"front-lift margin {r['lift_margin'] / kN:6.1f} kN",
            f"(P_s cos a = {r['stability_pull'] / kN:.1f} kN)",
        ]
        self.info.set_text("\n".join(lines))


def drawbar_app(tractor=None, gear=3, drawbar_angle=DEFAULT_DRAWBAR_ANGLE, cone_index=1750e3):
    """App (secs 14.4-14.5): drawbar pull, hitch height and slope -> axle reactions.

    Sliders: drawbar pull (kN), hitch height above ground (m), slope (deg). Shows R_f and
    R_r against the pull with the current point, the shaded range beyond the largest pull
    and whether stability (front wheels lift), traction or engine power limits it, and a
    free-body sketch with the reactions and the drawbar force.

    Parameters
    ----------
    tractor : Tractor, optional -- default the homework tractor
    gear, drawbar_angle, cone_index : fixed settings passed to :func:`compute_drawbar`

    Returns
    -------
    App
    """
    _need_widgets()
    t = _tractor(tractor)
    hh = round(t.r_r - t.hitch.below, 3)
    controls = {
        "drawbar_pull": _slider("float", 20.0, 0.0, 150.0, 1.0, "drawbar pull (kN)", "kN", ".0f"),
        "hitch_height": _slider("float", hh, 0.2, 1.2, 0.01, "hitch height (m)", "m", ".2f"),
        "slope": _slider("float", 0.0, -15.0, 30.0, 0.5, "slope (deg)", "deg", ".1f"),
    }

    def to_si(r):
        return dict(
            drawbar_pull=r["drawbar_pull"] * kN,
            hitch_height=r["hitch_height"],
            slope=r["slope"] * deg,
        )

    p = _DrawbarPainter()
    p.tractor = tractor
    return App(
        "drawbar",
        compute_drawbar,
        controls,
        to_si,
        p,
        (10.5, 4.0),
        tractor,
        dict(gear=gear, drawbar_angle=drawbar_angle, cone_index=cone_index),
    )


def static_drawbar(tractor=None, hitch_heights=(0.55, 0.85), slopes_deg=(0.0, 10.0), gear=3):
    """Static twin of :func:`drawbar_app`: R_f and R_r against the pull, small multiples.

    One panel per slope; one pair of curves per hitch height, each ending at its
    largest pull, marked with the limit that sets it.

    >>> fig = static_drawbar()
    >>> len(fig.axes)
    2
    """
    t = _tractor(tractor)
    fig, axes = _static_fig(ncols=len(slopes_deg))
    axes = np.atleast_1d(axes)
    for ax, sd in zip(axes, slopes_deg):
        for k, hh in enumerate(hitch_heights):
            r = compute_drawbar(0.0, hitch_height=hh, slope=sd * deg, gear=gear, tractor=t)
            ok = r["status_sweep"] == "ok"
            x = r["pulls"][ok] / kN
            ax.plot(x, r["R_f_sweep"][ok] / kN, f"C{k}-", label=f"R_f, hitch {hh:.2f} m")
            ax.plot(x, r["R_r_sweep"][ok] / kN, f"C{k}--", label=f"R_r, hitch {hh:.2f} m")
            if math.isfinite(r["max_pull"]):
                ax.axvline(r["max_pull"] / kN, color=f"C{k}", lw=0.8, ls=":")
                ax.text(
                    r["max_pull"] / kN, 5 + 12 * k, f" {r['limited_by']}", color=f"C{k}", fontsize=8
                )
        ax.set_title(f"slope {sd:g} deg, gear {gear}", fontsize=10)
        ax.set_xlabel("drawbar pull (kN)")
        ax.set_ylabel("axle reaction (kN)")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    return fig


# ================================================ 2. operating point (14.5)
_OP_SWEEP = np.linspace(0.0, 100e3, 101)


def compute_operating_point(
    gear=7,
    drawbar_pull=30e3,
    slope=0.0,
    drawbar_angle=DEFAULT_DRAWBAR_ANGLE,
    cone_index=1750e3,
    tractor=None,
    sweep=True,
):
    """Slip, travel speed, powers and efficiencies at a gear and pull (sec. 14.5).

    Parameters
    ----------
    gear : int -- 1 ... number of gears
    drawbar_pull : float, N
    slope, drawbar_angle : float, rad
    cone_index : float, Pa
    tractor : Tractor, optional
    sweep : bool -- also return the same quantities over pulls 0-100 kN (for the plot)

    Returns
    -------
    dict
        ``slip``, ``travel_speed`` (m/s), ``engine_speed`` (rad/s), ``engine_torque``
        (N m), ``engine_power``, ``axle_power``, ``drawbar_power`` (W),
        ``tractive_efficiency``, ``power_delivery_efficiency``, ``R_f``, ``R_r``,
        ``status``, ``message``; with ``sweep``: ``pulls`` and ``*_sweep`` arrays of
        ``slip``, ``travel_speed``, ``drawbar_power``, ``tractive_efficiency`` and
        ``power_delivery_efficiency``.

    Examples
    --------
    >>> r = compute_operating_point(7, 30e3)
    >>> r["status"], round(r["slip"], 3), round(r["travel_speed"], 3)
    ('ok', 0.074, 1.977)
    >>> compute_operating_point(1, 95e3)["status"], compute_operating_point(15, 30e3)["status"]
    ('traction', 'torque')
    """
    t = _tractor(tractor)
    pull = float(drawbar_pull)
    op = _statics.operating_point(
        t, pull, int(gear), slope=slope, drawbar_angle=drawbar_angle, cone_index=cone_index
    )
    res = {"gear": int(gear), "drawbar_pull": pull}
    for n in _OP_FIELDS:
        res[n] = float(getattr(op, _OP_SRC.get(n, n)))
    res["status"] = str(op.status)
    if sweep:
        res.update(_op_sweep(t, int(gear), float(slope), float(drawbar_angle), float(cone_index)))
    msg = {
        "ok": None,
        "front_lift": "front wheels lift: pull above the stability limit P_s (eq. 14.21)",
        "traction": (
            f"traction insufficient for {pull / kN:.1f} kN: the tyres cannot "
            "develop the thrust at any slip (eq. 14.22)"
        ),
        "torque": (
            f"engine torque insufficient in gear {int(gear)}: "
            f"{res['engine_torque']:.0f} N m needed, "
            f"{t.drivetrain.engine.max_torque:.0f} N m available (eq. 14.23)"
        ),
        "braking": "downhill: the drive wheels would have to brake",
        "rear_lift": "rear axle unloaded: the tractor would tip forward",
    }
    res["message"] = msg.get(res["status"], res["status"])
    return res


_OP_FIELDS = (
    "slip",
    "travel_speed",
    "engine_speed",
    "engine_torque",
    "engine_power",
    "axle_power",
    "drawbar_power",
    "tractive_efficiency",
    "power_delivery_efficiency",
    "R_f",
    "R_r",
)
_OP_SRC = {"slip": "s_r"}


@functools.lru_cache(maxsize=64)
def _op_sweep(t, gear, slope, drawbar_angle, cone_index):
    """Operating points over the pull sweep (cached: independent of the pull slider)."""
    op = _statics.operating_point(
        t, _OP_SWEEP, gear, slope=slope, drawbar_angle=drawbar_angle, cone_index=cone_index
    )
    out = {"pulls": _OP_SWEEP, "status_sweep": np.asarray(op.status)}
    for n in (
        "slip",
        "travel_speed",
        "drawbar_power",
        "tractive_efficiency",
        "power_delivery_efficiency",
    ):
        out[n + "_sweep"] = np.asarray(getattr(op, _OP_SRC.get(n, n)), dtype=float)
    for a in out.values():
        if isinstance(a, np.ndarray):
            a.setflags(write=False)
    return out


class _OpPainter:
    def dynamic_artists(self):
        return [
            self.v,
            self.s,
            self.pv,
            self.ps,
            self.te,
            self.pde,
            self.pte,
            self.ppde,
            self.title,
            self.info,
        ]

    def setup(self, fig):
        self.ax, self.ax2 = fig.subplots(1, 2)
        ax, ax2 = self.ax, self.ax2
        (self.v,) = ax.plot([], [], "C0-", label="travel speed (km/h)")
        (self.s,) = ax.plot([], [], "C3-", label="slip (%)")
        (self.pv,) = ax.plot([], [], "C0o")
        (self.ps,) = ax.plot([], [], "C3o")
        ax.set_xlim(0, _OP_SWEEP[-1] / kN)
        ax.set_ylim(0, 40)
        ax.set_xlabel("drawbar pull (kN)")
        ax.legend(loc="upper right", fontsize=8)
        ax.grid(alpha=0.3)
        (self.te,) = ax2.plot([], [], "C2-", label="tractive efficiency")
        (self.pde,) = ax2.plot([], [], "C1-", label="power delivery efficiency")
        (self.pte,) = ax2.plot([], [], "C2o")
        (self.ppde,) = ax2.plot([], [], "C1o")
        ax2.set_xlim(0, _OP_SWEEP[-1] / kN)
        ax2.set_ylim(0, 1)
        ax2.set_xlabel("drawbar pull (kN)")
        ax2.set_ylabel("efficiency")
        ax2.legend(loc="lower right", fontsize=8)
        ax2.grid(alpha=0.3)
        self.title = ax.set_title("gear 1", fontsize=10)
        self.info = _Readout()

    def draw(self, r):
        x = r["pulls"] / kN
        self.v.set_data(x, r["travel_speed_sweep"] * 3.6)
        self.s.set_data(x, r["slip_sweep"] * 100)
        self.te.set_data(x, r["tractive_efficiency_sweep"])
        self.pde.set_data(x, r["power_delivery_efficiency_sweep"])
        p = r["drawbar_pull"] / kN
        self.pv.set_data([p], [r["travel_speed"] * 3.6])
        self.ps.set_data([p], [r["slip"] * 100])
        self.pte.set_data([p], [r["tractive_efficiency"]])
        self.ppde.set_data([p], [r["power_delivery_efficiency"]])
        self.title.set_text(f"gear {r['gear']}")
        if r["status"] == "ok":
            self.info.set_text(
                f"slip {r['slip'] * 100:5.1f} %   speed {r['travel_speed'] * 3.6:5.2f} km/h\n"
                f"engine {r['engine_power'] / 1e3:5.1f} kW  axle {r['axle_power'] / 1e3:5.1f} kW\n"
                f"drawbar {r['drawbar_power'] / 1e3:5.1f} kW\n"
                f"TE {r['tractive_efficiency']:.3f}  PDE {r['power_delivery_efficiency']:.3f}"
            )
        else:
            self.info.set_text("")


def operating_point_app(
    tractor=None, slope=0.0, drawbar_angle=DEFAULT_DRAWBAR_ANGLE, cone_index=1750e3
):
    """App (sec. 14.5): gear and drawbar pull -> slip, travel speed, powers, efficiencies.

    Sliders: gear (1...n), drawbar pull (kN). Curves over the pull in the chosen gear with
    the current point; the traction and engine-torque limits appear as a message.

    Returns
    -------
    App
    """
    _need_widgets()
    t = _tractor(tractor)
    n = len(t.drivetrain.gear_ratios)
    controls = {
        "gear": _slider("int", min(7, n), 1, n, 1, "gear", ""),
        "drawbar_pull": _slider("float", 30.0, 0.0, 100.0, 1.0, "drawbar pull (kN)", "kN", ".0f"),
    }

    def to_si(r):
        return dict(gear=int(r["gear"]), drawbar_pull=r["drawbar_pull"] * kN)

    return App(
        "operating_point",
        compute_operating_point,
        controls,
        to_si,
        _OpPainter(),
        (10.5, 3.8),
        tractor,
        dict(slope=slope, drawbar_angle=drawbar_angle, cone_index=cone_index),
    )


def static_operating_point(tractor=None, gears=(3, 5, 7, 9, 11)):
    """Static twin of :func:`operating_point_app`: travel speed and drawbar power against
    the pull, one curve per gear.

    >>> fig = static_operating_point(gears=(5, 7))
    >>> len(fig.axes[0].lines)
    2
    """
    t = _tractor(tractor)
    fig, (ax, ax2) = _static_fig()
    for k, g in enumerate(gears):
        r = compute_operating_point(g, 0.0, tractor=t)
        ok = r["status_sweep"] == "ok"
        x = r["pulls"][ok] / kN
        ax.plot(x, r["travel_speed_sweep"][ok] * 3.6, f"C{k}-", label=f"gear {g}")
        ax2.plot(x, r["drawbar_power_sweep"][ok] / 1e3, f"C{k}-", label=f"gear {g}")
    ax.set_xlabel("drawbar pull (kN)")
    ax.set_ylabel("travel speed (km/h)")
    ax2.set_xlabel("drawbar pull (kN)")
    ax2.set_ylabel("drawbar power (kW)")
    ax2.set_title("tractive efficiency depends on the pull only, not on the gear", fontsize=9)
    for a in (ax, ax2):
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    ax.set_title("curves end where traction or engine torque runs out", fontsize=9)
    return fig


# ============================================ 3. rearward overturn (14.6)
def compute_rearward_overturn(
    slope=0.0,
    hitch_height=None,
    drawbar_angle=DEFAULT_DRAWBAR_ANGLE,
    rotation_angle=0.0,
    tractor=None,
):
    """Rearward-overturn margin and critical pitch rate (sec. 14.6, eqs 14.21, 14.27-14.29).

    Parameters
    ----------
    slope : float, rad -- beta, uphill positive
    hitch_height : float, m, optional -- hitch above the ground
    drawbar_angle : float, rad -- alpha
    rotation_angle : float, rad -- theta, the chassis' nose-up rotation about the rear axle
    tractor : Tractor, optional

    Returns
    -------
    dict
        ``theta_static`` (rad, the static-instability angle for this slope),
        ``margin`` (``theta_static - rotation_angle``, rad), ``critical_rate`` (rad/s,
        eq. 14.29: the pitch rate at ``rotation_angle`` that just carries the chassis over;
        NaN past the balance point), ``stability_pull`` (``P_s cos(alpha)``, eq. 14.21, the
        pull that lifts the front wheels, N; 0 if they lift with no pull), ``status``
        (``"ok"`` or ``"overturn"``) and ``message``; ``curve_theta``/``curve_rate``: the
        critical rate over ``[0, theta_static]``.

    Examples
    --------
    >>> import math
    >>> r = compute_rearward_overturn(slope=math.radians(15), rotation_angle=math.radians(20))
    >>> round(r["critical_rate"], 2), round(math.degrees(r["theta_static"]), 2)
    (1.31, 65.92)
    >>> compute_rearward_overturn(rotation_angle=math.radians(85))["status"]
    'overturn'
    """
    t = _hitch_tractor(_tractor(tractor), hitch_height)
    th = float(rotation_angle)
    res = {
        "slope": float(slope),
        "rotation_angle": th,
        "drawbar_angle": float(drawbar_angle),
        "hitch_height": t.r_r - t.hitch.below,
    }
    ts = float(_stab.static_instability_angle(t, slope))
    res["theta_static"] = ts
    res["margin"] = ts - th
    try:
        sl = _statics.stability_limited_pull(
            t, slope=slope, drawbar_angle=drawbar_angle, rear_resistance_ratio=0.0325
        )
        res["stability_pull"] = float(sl.pull)
    except PhysicalLimitError:
        res["stability_pull"] = 0.0
    if ts <= 0:
        res.update(critical_rate=math.nan, curve_theta=np.array([]), curve_rate=np.array([]))
        return _fail(
            res,
            "overturn",
            "the slope alone overturns the tractor: the chassis CG is "
            "behind the rear axle (no stable attitude)",
        )
    grid = np.linspace(0.0, ts, 60)
    res["curve_theta"] = grid
    res["curve_rate"] = np.asarray(_stab.critical_pitch_rate(t, grid, slope))
    if th > ts:
        res["critical_rate"] = math.nan
        return _fail(
            res,
            "overturn",
            f"overturns: rotation {math.degrees(th):.1f} deg is past the static-instability "
            f"angle {math.degrees(ts):.1f} deg (CG behind the rear axle)",
        )
    res["critical_rate"] = float(_stab.critical_pitch_rate(t, th, slope))
    res["status"], res["message"] = "ok", None
    return res


class _OverturnPainter:
    def dynamic_artists(self):
        return (
            self.ref.artists
            + self.sk.artists
            + [
                self.vert,
                self.ax.title,
                self.curve,
                self.pt,
                self.stat,
                self.info,
                self.parrow,
                self.plabel,
            ]
        )

    def setup(self, fig):
        self.ax, self.ax2 = fig.subplots(1, 2, gridspec_kw=dict(width_ratios=[1.2, 1]))
        t = _tractor(self.tractor)
        self.ref = drawing.draw_tractor(self.ax, t, color="0.5", linestyle="--", alpha=0.8)
        self.sk = drawing.draw_tractor(self.ax, t)
        self.vert = self.ax.axvline(0.0, color="C3", ls=":", lw=1)
        self.parrow = self.ax.annotate(
            "",
            xy=(0, 0),
            xytext=(0, 0),
            zorder=8,
            arrowprops=dict(arrowstyle="-|>", lw=2, color="C1"),
        )
        self.plabel = self.ax.text(
            0.02, 0.97, "", color="C1", fontsize=8.5, va="top", transform=self.ax.transAxes
        )
        self.ax.set_xlim(-2.4, t.wheelbase + 1.4)
        self.ax.set_ylim(-1.2, 4.2)
        self.ax.set_title("slope 0.0 deg, rotation 0.0 deg", fontsize=10)
        self._hh = None
        ax2 = self.ax2
        (self.curve,) = ax2.plot([], [], "C0-", label="critical pitch rate (14.29)")
        (self.pt,) = ax2.plot([], [], "C1o")
        self.stat = ax2.axvline(90, color="C3", ls="--", lw=1, label="static instability")
        ax2.set_xlim(0, 90)
        ax2.set_ylim(0, 2.5)
        ax2.set_xlabel("rotation theta (deg)")
        ax2.set_ylabel("critical pitch rate (rad/s)")
        ax2.legend(fontsize=8, loc="upper right")
        ax2.grid(alpha=0.3)
        self.info = _Readout()

    def draw(self, r):
        if r["hitch_height"] != self._hh:
            t = _hitch_tractor(_tractor(self.tractor), r["hitch_height"])
            for sk in (self.ref, self.sk):
                sk.tractor = t
                sk._pts = drawing.sketch_points(t)
            self._hh = r["hitch_height"]
        self.ref.update(0.0, 0.0, r["slope"])
        self.sk.update(r["rotation_angle"], 0.0, r["slope"])
        ax = self.sk.points["rear_axle"][0]
        self.vert.set_xdata([ax, ax])
        # the drawbar force at the hitch, at alpha below the ground direction
        hitch, b, a = self.sk.points["hitch"], r["slope"], r["drawbar_angle"]
        d = -math.cos(a) * np.array([math.cos(b), math.sin(b)]) - math.sin(a) * np.array(
            [-math.sin(b), math.cos(b)]
        )
        self.parrow.set_position(tuple(hitch))
        self.parrow.xy = tuple(hitch + 1.0 * d)
        self.plabel.set_text(
            f"drawbar force P (orange): the front wheels lift\n"
            f"at a pull of {r['stability_pull'] / kN:.1f} kN (eq. 14.21)"
        )
        self.ax.set_title(
            f"slope {math.degrees(r['slope']):.1f} deg, "
            f"rotation {math.degrees(r['rotation_angle']):.1f} deg",
            fontsize=10,
        )
        self.curve.set_data(np.degrees(r["curve_theta"]), r["curve_rate"])
        ts = math.degrees(r["theta_static"])
        self.stat.set_xdata([ts, ts])
        th = math.degrees(r["rotation_angle"])
        self.pt.set_data([th], [r["critical_rate"] if math.isfinite(r["critical_rate"]) else 0.0])
        cr = r["critical_rate"]
        lines = [f"margin to static instability {math.degrees(r['margin']):6.1f} deg"]
        if math.isfinite(cr):
            lines.append(f"critical pitch rate {cr:6.3f} rad/s")
        lines.append(f"front wheels lift at pull {r['stability_pull'] / kN:6.1f} kN")
        self.info.set_text("\n".join(lines))


def rearward_overturn_app(tractor=None):
    """App (sec. 14.6): slope, hitch height, drawbar angle and rotation -> overturn margin.

    Sliders: slope (deg), hitch height (m), drawbar angle (deg), rotation angle theta
    (deg). Left: the tractor rotated about its rear axle over the dashed static outline.
    Right: the critical pitch rate (eq. 14.29) against theta up to the static-instability
    angle, with the current point; the text gives the margin and the pull that lifts the
    front wheels (eq. 14.21, set by hitch height and drawbar angle).

    Returns
    -------
    App
    """
    _need_widgets()
    t = _tractor(tractor)
    controls = {
        "slope": _slider("float", 0.0, -10.0, 30.0, 0.5, "slope (deg)", "deg", ".1f"),
        "hitch_height": _slider(
            "float", round(t.r_r - t.hitch.below, 3), 0.2, 1.2, 0.01, "hitch height (m)", "m", ".2f"
        ),
        "drawbar_angle": _slider(
            "float", 15.0, -30.0, 45.0, 1.0, "drawbar angle (deg)", "deg", ".0f"
        ),
        "rotation_angle": _slider("float", 10.0, 0.0, 90.0, 0.5, "rotation (deg)", "deg", ".1f"),
    }

    def to_si(r):
        return dict(
            slope=r["slope"] * deg,
            hitch_height=r["hitch_height"],
            drawbar_angle=r["drawbar_angle"] * deg,
            rotation_angle=r["rotation_angle"] * deg,
        )

    p = _OverturnPainter()
    p.tractor = tractor
    return App(
        "rearward_overturn", compute_rearward_overturn, controls, to_si, p, (10.5, 4.0), tractor, {}
    )


def static_rearward_overturn(tractor=None, slopes_deg=(0.0, 10.0, 15.0, 20.0)):
    """Static twin of :func:`rearward_overturn_app`: critical pitch rate against rotation,
    one curve per slope, each ending at its static-instability angle; and the double
    exposure of a 20 deg rotation.

    >>> fig = static_rearward_overturn()
    >>> len(fig.axes[1].lines) >= 4
    True
    """
    t = _tractor(tractor)
    fig, (ax0, ax) = _static_fig(figsize=(10, 3.8))
    drawing.double_exposure(
        t, pitch=math.radians(20), ax=ax0, title="20 deg rotation about the rear axle"
    )
    ax0.set_ylim(-0.4, 3.8)
    for k, sd in enumerate(slopes_deg):
        r = compute_rearward_overturn(slope=sd * deg, tractor=t)
        ax.plot(np.degrees(r["curve_theta"]), r["curve_rate"], f"C{k}-", label=f"slope {sd:g} deg")
        ax.plot([math.degrees(r["theta_static"])], [0.0], f"C{k}o")
    ax.set_xlabel("rotation theta (deg)")
    ax.set_ylabel("critical pitch rate (rad/s)")
    ax.set_title("faster than this at theta: overturns (eq. 14.29)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig


# ========================================================== 4. ride (14.7)
_RIDE_FREQ = np.linspace(0.05, 5.0, 200)


def compute_ride(travel_speed=5.0, stiffness_scale=1.0, damping=4e3, tractor=None):
    """Bounce--pitch ride response and road-lope speeds (sec. 14.7, eqs 14.36-14.45).

    Parameters
    ----------
    travel_speed : float, m/s -- u
    stiffness_scale : float -- factor on both axles' tyre spring rates (1 = the tyres'
        load--deflection law at the static loads, problem 14.9(a))
    damping : float, N s/m -- damping rate of each axle (front and rear), >= 0
    tractor : Tractor, optional

    Returns
    -------
    dict
        ``frequencies`` (Hz, low and high mode), ``nodes`` (m ahead of the CG),
        ``lope_front``, ``lope_rear`` (road-lope speeds of a once-per-revolution
        out-of-roundness of a front / rear tyre for each mode, m/s, problem 14.9(b)),
        ``excitation_front``, ``excitation_rear`` (Hz: the wheel rotation frequencies at
        ``travel_speed``), ``freq`` (Hz grid), ``bounce_gain`` (|Z|, m/m) and
        ``pitch_gain`` (|Theta| L, m/m) of the response to a ground wave met by the front
        then the rear tyre at this speed, ``nearest_lope`` (m/s), ``status`` (``"ok"``,
        ``"resonance"`` within 5 % of a road-lope speed, or ``"unstable"``) and
        ``message``.

    Examples
    --------
    >>> r = compute_ride(5.0)
    >>> [round(float(f), 2) for f in r["frequencies"]], r["status"]
    ([1.68, 2.45], 'ok')
    >>> compute_ride(7.13)["status"]
    'resonance'
    """
    t = _tractor(tractor)
    u = float(travel_speed)
    if u <= 0:
        raise InputError("travel_speed", u, "> 0 m/s", "m/s")
    k0 = _ride.tire_spring_rates(t)
    mdl = _ride.ride_model(
        t, K_f=stiffness_scale * k0.K_f, K_r=stiffness_scale * k0.K_r, C_f=damping, C_r=damping
    )
    modes = _ride.natural_frequencies(mdl)
    res = {
        "travel_speed": u,
        "stiffness_scale": float(stiffness_scale),
        "damping": float(damping),
        "frequencies": np.asarray(modes.frequency, float),
        "nodes": np.asarray(modes.node, float),
        "excitation_front": u / t.front.tire.rolling_circumference,
        "excitation_rear": u / t.rear.tire.rolling_circumference,
        "freq": _RIDE_FREQ,
    }
    if not np.all(modes.stable):
        res.update(
            lope_front=np.full(2, np.nan),
            lope_rear=np.full(2, np.nan),
            bounce_gain=np.full_like(_RIDE_FREQ, np.nan),
            pitch_gain=np.full_like(_RIDE_FREQ, np.nan),
            nearest_lope=math.nan,
        )
        return _fail(
            res,
            "unstable",
            "pitch mode unstable: the tyres are too soft to hold the "
            "tractor up against its CG height (omega^2 <= 0)",
        )
    lope = _ride.road_lope_speeds(t, res["frequencies"])
    res["lope_front"], res["lope_rear"] = np.asarray(lope.front), np.asarray(lope.rear)
    fr = _ride.frequency_response(mdl, _RIDE_FREQ, u)
    res["bounce_gain"] = np.abs(fr.bounce)
    res["pitch_gain"] = np.abs(fr.pitch) * t.wheelbase
    allv = np.concatenate([res["lope_front"], res["lope_rear"]])
    k = int(np.argmin(np.abs(allv - u)))
    res["nearest_lope"] = float(allv[k])
    if abs(allv[k] - u) <= 0.05 * allv[k]:
        which = "front" if k < 2 else "rear"
        return _fail(
            res,
            "resonance",
            f"road lope: {u:.2f} m/s is near {allv[k]:.2f} m/s, where an out-of-round "
            f"{which} tyre excites mode {k % 2 + 1} ({res['frequencies'][k % 2]:.2f} Hz)",
        )
    res["status"], res["message"] = "ok", None
    return res


class _RidePainter:
    def dynamic_artists(self):
        return [self.b, self.p, *self.nat, self.exf, self.exr, *self.lopes, self.speed, self.info]

    def setup(self, fig):
        self.ax, self.ax2 = fig.subplots(1, 2, gridspec_kw=dict(width_ratios=[1.2, 1]))
        ax = self.ax
        (self.b,) = ax.plot([], [], "C0-", label="bounce |Z| per m of ground wave")
        (self.p,) = ax.plot([], [], "C1-", label="pitch |Theta| L per m")
        self.nat = [ax.axvline(0, color="0.4", ls="--", lw=1) for _ in range(2)]
        self.exf = ax.axvline(0, color="C2", lw=2, alpha=0.6, label="front wheel rotation")
        self.exr = ax.axvline(0, color="C3", lw=2, alpha=0.6, label="rear wheel rotation")
        ax.set_xlim(0, _RIDE_FREQ[-1])
        ax.set_yscale("log")
        ax.set_ylim(0.01, 30)
        ax.set_xlabel("frequency (Hz)")
        ax.set_ylabel("response amplitude")
        ax.legend(fontsize=7.5, loc="upper right")
        ax.grid(alpha=0.3)
        ax2 = self.ax2
        self.lopes = ax2.barh([0, 1, 2, 3], [0, 0, 0, 0], color=["C2", "C2", "C3", "C3"], alpha=0.7)
        self.speed = ax2.axvline(0, color="k", lw=2)
        ax2.set_yticks(
            [0, 1, 2, 3],
            ["front, mode 1", "front, mode 2", "rear, mode 1", "rear, mode 2"],
            fontsize=8,
        )
        ax2.set_xlim(0, 16)
        ax2.set_xlabel("road-lope speed (m/s); black: travel speed")
        self.info = _Readout()

    def draw(self, r):
        f = r["freq"]
        self.b.set_data(f, r["bounce_gain"])
        self.p.set_data(f, r["pitch_gain"])
        for line, fn in zip(self.nat, r["frequencies"]):
            x = fn if math.isfinite(fn) else -1
            line.set_xdata([x, x])
        self.exf.set_xdata([r["excitation_front"]] * 2)
        self.exr.set_xdata([r["excitation_rear"]] * 2)
        vals = np.concatenate([r["lope_front"], r["lope_rear"]])
        for bar, val in zip(self.lopes, vals):
            bar.set_width(val if math.isfinite(val) else 0.0)
        self.speed.set_xdata([r["travel_speed"]] * 2)
        fr = r["frequencies"]
        self.info.set_text(
            f"f1 {fr[0]:.2f} Hz  f2 {fr[1]:.2f} Hz\nspeed {r['travel_speed']:.2f} m/s"
        )


def ride_app(tractor=None):
    """App (sec. 14.7): travel speed, tyre stiffness and damping -> ride response.

    Sliders: travel speed (m/s), tyre stiffness factor, axle damping (kN s/m). Left: the
    bounce and pitch response to a ground wave against frequency, with the natural
    frequencies (dashed) and the wheel rotation frequencies at this speed. Right: the four
    road-lope speeds against the travel speed; near one of them the message warns of road
    lope.

    Returns
    -------
    App
    """
    _need_widgets()
    controls = {
        "travel_speed": _slider("float", 5.0, 0.5, 15.0, 0.05, "travel speed (m/s)", "m/s", ".2f"),
        "stiffness_scale": _slider(
            "float", 1.0, 0.05, 3.0, 0.05, "tyre stiffness factor", "", ".2f"
        ),
        "damping": _slider(
            "float", 4.0, 0.0, 40.0, 0.5, "damping per axle (kN s/m)", "kN s/m", ".1f"
        ),
    }

    def to_si(r):
        return dict(
            travel_speed=r["travel_speed"],
            stiffness_scale=r["stiffness_scale"],
            damping=r["damping"] * kN,
        )

    return App("ride", compute_ride, controls, to_si, _RidePainter(), (10.5, 3.8), tractor, {})


def static_ride(tractor=None, scales=None):
    """Static twin of :func:`ride_app`: the modes (double exposure) and the natural
    frequencies and road-lope speeds against the tyre stiffness factor.

    >>> fig = static_ride()
    >>> len(fig.axes)
    3
    """
    t = _tractor(tractor)
    scales = np.linspace(0.4, 3.0, 27) if scales is None else scales
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(10, 5.6), layout="constrained")
    plt.close(fig)
    gs = fig.add_gridspec(2, 2)
    modes = _ride.natural_frequencies(t)
    for j in range(2):
        ax = fig.add_subplot(gs[j, 0])
        drawing.draw_mode_shape(
            ax,
            t,
            modes.ratio[j],
            1.0,
            amplitude=0.2,
            label=f"mode {j + 1}: {modes.frequency[j]:.2f} Hz, node {modes.node[j]:+.2f} m from CG",
        )
    ax = fig.add_subplot(gs[:, 1])
    k0 = _ride.tire_spring_rates(t)
    m = _ride.natural_frequencies(t, K_f=scales * k0.K_f, K_r=scales * k0.K_r)
    circ_f, circ_r = t.front.tire.rolling_circumference, t.rear.tire.rolling_circumference
    for j, ls in ((0, "-"), (1, "--")):
        ax.plot(scales, m.frequency[:, j] * circ_f, "C2" + ls, label=f"front tyre, mode {j + 1}")
        ax.plot(scales, m.frequency[:, j] * circ_r, "C3" + ls, label=f"rear tyre, mode {j + 1}")
    ax.axvline(1.0, color="0.5", lw=1)
    ax.set_xlabel("tyre stiffness factor")
    ax.set_ylabel("road-lope speed (m/s)")
    ax.set_title("speeds to avoid (once-per-revolution excitation)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig


# ======================================================= 5. handling (14.8)
def _handling():
    from . import handling

    return handling


_HANDLING_SPEEDS = np.linspace(0.25, 20.0, 80)


def compute_handling(
    speed=5.0,
    steer_angle=0.05,
    rear_stiffness_scale=1.0,
    tractor=None,
    yaw_inertia="pitch",
    duration=4.0,
):
    """Understeer, steady yaw-rate gain and directional stability (sec. 14.8, eqs 14.46-14.52).

    Parameters
    ----------
    speed : float, m/s -- u, forward speed of the CG (> 0)
    steer_angle : float, rad -- front-wheel steer angle delta_f (non-zero)
    rear_stiffness_scale : float -- factor on the rear axle's cornering stiffness (below
        about 0.45 the homework tractor oversteers: try it)
    tractor : Tractor, optional -- needs tyre cornering stiffnesses
    yaw_inertia : float or "pitch" -- I_zz for the transient (the data has none; "pitch"
        is the stated stand-in I_zz = I_yy of :mod:`tractorlib.handling`)
    duration : float, s -- length of the step-steer response

    Returns
    -------
    dict
        ``understeer`` (K_us, rad), ``character`` (``"understeer"``, ``"neutral"``,
        ``"oversteer"``), ``critical_speed`` (m/s, ``inf`` unless oversteering),
        ``yaw_rate_gain`` (r/delta, 1/s), ``yaw_rate`` (rad/s), ``radius`` (m, NaN
        without a steady turn), ``lateral_acceleration`` (u r, m/s^2), ``eigenvalues``,
        ``stable``, ``speeds``/``gain_curve`` (gain over speed), ``radius_curve`` (steady turn radius
        over speed at this steer angle, NaN above the critical speed), ``t``/``r_step`` (the
        step-steer yaw rate), ``status`` (``"ok"`` or ``"unstable"``) and ``message``.

    Examples
    --------
    >>> r = compute_handling(5.0, 0.05)
    >>> r["character"], round(r["yaw_rate_gain"], 4), r["status"]
    ('understeer', 1.8012, 'ok')
    >>> compute_handling(15.0, 0.05, rear_stiffness_scale=0.3)["status"]
    'unstable'
    """
    h = _handling()
    t = _tractor(tractor)
    u, d = float(speed), float(steer_angle)
    cf, cr = h.axle_cornering_stiffness(t)
    m = h.bicycle_model(t, C_af=cf, C_ar=cr * rear_stiffness_scale, yaw_inertia=yaw_inertia)
    res = {
        "speed": u,
        "steer_angle": d,
        "rear_stiffness_scale": float(rear_stiffness_scale),
        "understeer": float(h.understeer_coefficient(m)),
        "character": h.steer_behaviour(m),
        "critical_speed": float(h.critical_speed(m)),
        "speeds": _HANDLING_SPEEDS,
    }
    res["gain_curve"] = np.asarray(h.yaw_rate_gain(m, _HANDLING_SPEEDS))
    res["yaw_rate_gain"] = float(h.yaw_rate_gain(m, u))
    lam = np.asarray(h.eigenvalues(m, u))
    res["eigenvalues"] = lam
    res["stable"] = bool(np.all(lam.real < 0))
    step = h.step_steer(m, u, d, duration=duration, sample_rate=50.0)
    res["t"], res["r_step"] = np.asarray(step.t), np.asarray(step.r)
    res["yaw_rate"] = res["yaw_rate_gain"] * d
    below = _HANDLING_SPEEDS < res["critical_speed"]  # a steady turn exists
    res["radius_curve"] = np.full(_HANDLING_SPEEDS.shape, np.nan)
    if np.any(below):
        res["radius_curve"][below] = h.turn_radius(m, _HANDLING_SPEEDS[below], d)
    res["lateral_acceleration"] = u * res["yaw_rate"]
    try:
        res["radius"] = float(h.turn_radius(m, u, d))
    except PhysicalLimitError:
        res["radius"] = math.nan
    if not res["stable"]:
        return _fail(
            res,
            "unstable",
            f"directionally unstable: {u:.1f} m/s is above the critical speed "
            f"u_c = {res['critical_speed']:.2f} m/s of this oversteering tractor",
        )
    res["status"], res["message"] = "ok", None
    return res


class _HandlingPainter:
    def dynamic_artists(self):
        return [self.g, self.pt, self.uc, self.r, self.rss, self.info, self.rad, self.rpt, self.uc3]

    def setup(self, fig):
        self.ax, self.ax3, self.ax2 = fig.subplots(1, 3)
        ax3 = self.ax3
        (self.rad,) = ax3.plot([], [], "C2-", label="steady turn radius")
        (self.rpt,) = ax3.plot([], [], "ko")
        self.uc3 = ax3.axvline(-1, color="C3", ls="--")
        ax3.set_xlim(0, _HANDLING_SPEEDS[-1])
        ax3.set_yscale("log")
        ax3.set_ylim(2, 2000)
        ax3.set_xlabel("speed u (m/s)")
        ax3.set_ylabel("turn radius R (m)")
        ax3.legend(fontsize=8, loc="upper left")
        ax3.grid(alpha=0.3, which="both")
        ax = self.ax
        (self.g,) = ax.plot([], [], "C0-", label="steady yaw-rate gain r/delta")
        (self.pt,) = ax.plot([], [], "ko")
        self.uc = ax.axvline(-1, color="C3", ls="--", label="critical speed")
        ax.set_xlim(0, _HANDLING_SPEEDS[-1])
        ax.set_ylim(-2, 8)
        ax.set_xlabel("speed u (m/s)")
        ax.set_ylabel("r / delta_f (1/s)")
        ax.legend(fontsize=8, loc="upper left")
        ax.grid(alpha=0.3)
        ax2 = self.ax2
        (self.r,) = ax2.plot([], [], "C1-", label="after a step steer")
        self.rss = ax2.axhline(0, color="0.5", ls=":", label="steady state")
        ax2.set_xlim(0, 4)
        ax2.set_ylim(-2, 8)
        ax2.set_xlabel("time (s)")
        ax2.set_ylabel("yaw rate / steer angle r/delta_f (1/s)")
        ax2.legend(fontsize=8, loc="upper right")
        ax2.grid(alpha=0.3)
        self.info = _Readout()

    def draw(self, r):
        self.g.set_data(r["speeds"], r["gain_curve"])
        self.pt.set_data([r["speed"]], [r["yaw_rate_gain"]])
        uc = r["critical_speed"]
        self.uc.set_xdata([uc, uc] if math.isfinite(uc) else [-1, -1])
        self.uc3.set_xdata([uc, uc] if math.isfinite(uc) else [-1, -1])
        self.rad.set_data(r["speeds"], r["radius_curve"])
        rad = r["radius"]
        self.rpt.set_data([r["speed"]], [rad if math.isfinite(rad) else np.nan])
        self.r.set_data(r["t"], np.clip(r["r_step"] / r["steer_angle"], -20, 20))
        self.rss.set_ydata([r["yaw_rate_gain"]] * 2)
        rad = r["radius"]
        self.info.set_text(
            f"K_us {r['understeer']:+.4f} rad ({r['character']})\n"
            f"radius {rad:6.1f} m   a_y {r['lateral_acceleration']:5.2f} m/s2"
            if math.isfinite(rad)
            else f"K_us {r['understeer']:+.4f} rad ({r['character']})\nno steady turn"
        )


def handling_app(tractor=None):
    """App (sec. 14.8): speed and steer angle -> understeer, yaw-rate gain, stability.

    Sliders: speed (m/s), steer angle (deg) and a factor on the rear cornering stiffness
    (to make the tractor oversteer). Left: the steady yaw-rate gain against speed with the
    current point and, for an oversteering setting, the critical speed. Middle: the steady
    turn radius at this steer angle against speed (eq. 14.52). Right: the yaw rate (per
    unit steer) after a step steer (linear bicycle model, yaw inertia taken equal to the
    pitch inertia).

    Returns
    -------
    App
    """
    _need_widgets()
    controls = {
        "speed": _slider("float", 5.0, 0.5, 20.0, 0.1, "speed (m/s)", "m/s", ".1f"),
        "steer_angle": _slider("float", 3.0, 0.5, 30.0, 0.5, "steer angle (deg)", "deg", ".1f"),
        "rear_stiffness_scale": _slider(
            "float", 1.0, 0.2, 2.0, 0.05, "rear cornering stiffness factor", "", ".2f"
        ),
    }

    def to_si(r):
        return dict(
            speed=r["speed"],
            steer_angle=r["steer_angle"] * deg,
            rear_stiffness_scale=r["rear_stiffness_scale"],
        )

    return App(
        "handling", compute_handling, controls, to_si, _HandlingPainter(), (10.5, 3.8), tractor, {}
    )


def static_handling(tractor=None, scales=(1.0, 0.6, 0.45, 0.3)):
    """Static twin of :func:`handling_app`: yaw-rate gain against speed for several rear
    cornering stiffnesses (understeer to oversteer, with the critical speeds), and the
    step-steer yaw rate at 5 m/s.

    >>> fig = static_handling()
    >>> len(fig.axes)
    2
    """
    t = _tractor(tractor)
    fig, (ax, ax2) = _static_fig()
    for k, sc in enumerate(scales):
        r = compute_handling(5.0, 3 * deg, rear_stiffness_scale=sc, tractor=t)
        g = np.where(np.abs(r["gain_curve"]) < 50, r["gain_curve"], np.nan)
        ax.plot(r["speeds"], g, f"C{k}-", label=f"rear C x {sc:g}: {r['character']}")
        if math.isfinite(r["critical_speed"]):
            ax.axvline(r["critical_speed"], color=f"C{k}", ls=":", lw=1)
        ax2.plot(r["t"], r["r_step"], f"C{k}-", label=f"rear C x {sc:g}")
    ax.set_ylim(-2, 8)
    ax.set_xlabel("speed u (m/s)")
    ax.set_ylabel("r / delta_f (1/s)")
    ax.set_title("dotted: critical speeds (oversteer)", fontsize=9)
    ax2.set_xlabel("time (s)")
    ax2.set_ylabel("yaw rate after a 3 deg step at 5 m/s (rad/s)")
    for a in (ax, ax2):
        a.grid(alpha=0.3)
        a.legend(fontsize=7.5)
    return fig


# ================================================= 6. lateral overturn (14.9)
_LAT_R = np.linspace(2.0, 20.0, 91)


def compute_lateral_overturn(
    speed=4.0, turn_radius=7.0, loader=False, tractor=None, loader_spec=DEFAULT_LOADER
):
    """Lateral overturn of a tricycle tractor in a steady turn (sec. 14.9, eqs 14.53-14.56).

    Parameters
    ----------
    speed : float, m/s -- u
    turn_radius : float, m -- R of the CG's circle (> rear tread / 2)
    loader : bool -- with the raised, loaded front-end loader (:data:`DEFAULT_LOADER`)
    tractor : Tractor, optional
    loader_spec : FrontLoader -- the loader used when ``loader`` is True

    Returns
    -------
    dict
        ``overturn_speed`` (u_s, m/s), ``speed_margin`` (u_s - u, m/s), ``moment``
        (net moment about the tipping axis, N m, positive = overturning),
        ``restoring_moment`` (W A, N m), ``radii`` and ``curve`` (u_s over the radius
        with the chosen loader state), ``curve_other`` (the other state), ``status``
        (``"ok"`` or ``"overturn"``) and ``message``.

    Examples
    --------
    >>> r = compute_lateral_overturn(6.2, 7.0)
    >>> round(r["overturn_speed"], 2), r["status"]
    (6.49, 'ok')
    >>> compute_lateral_overturn(6.2, 7.0, loader=True)["status"]
    'overturn'
    """
    t = _tractor(tractor)
    ld = loader_spec if loader else None
    other = None if loader else loader_spec
    res = {"speed": float(speed), "turn_radius": float(turn_radius), "loader": bool(loader)}
    rmin = t.rear_tread / 2
    radii = _LAT_R[_LAT_R > rmin]
    res["radii"] = radii
    res["curve"] = np.asarray(_stab.overturn_speed(t, radii, ld))
    res["curve_other"] = np.asarray(_stab.overturn_speed(t, radii, other))
    if turn_radius <= rmin:
        res.update(
            overturn_speed=math.nan,
            speed_margin=math.nan,
            moment=math.nan,
            restoring_moment=math.nan,
        )
        return _fail(
            res,
            "radius",
            f"turn radius {turn_radius:.2f} m is inside the rear track: "
            f"must exceed rear tread / 2 = {rmin:.2f} m",
        )
    r = _stab.lateral_overturn(t, speed, turn_radius, ld)
    res.update(
        overturn_speed=float(r.overturn_speed),
        moment=float(r.moment),
        restoring_moment=float(r.restoring_moment),
    )
    res["speed_margin"] = res["overturn_speed"] - res["speed"]
    if r.status != "ok":
        return _fail(
            res,
            "overturn",
            f"overturns: speed {speed:.2f} m/s is above u_s = "
            f"{res['overturn_speed']:.2f} m/s for R = {turn_radius:.1f} m"
            + (" with the loader raised" if loader else ""),
        )
    res["status"], res["message"] = "ok", None
    return res


class _LateralPainter:
    def dynamic_artists(self):
        return [self.c, self.o, self.pt, self.info]

    def setup(self, fig):
        self.ax, self.ax2 = fig.subplots(1, 2, gridspec_kw=dict(width_ratios=[1, 1.1]))
        ax = self.ax
        (self.c,) = ax.plot([], [], "C0-", lw=2, label="u_s, this setting")
        (self.o,) = ax.plot([], [], "0.6", ls="--", label="u_s, other loader state")
        (self.pt,) = ax.plot([], [], "ko", ms=7)
        ax.set_xlim(0, _LAT_R[-1])
        ax.set_ylim(0, 14)
        ax.set_xlabel("turn radius R (m)")
        ax.set_ylabel("speed (m/s)")
        ax.legend(fontsize=8, loc="upper left")
        ax.grid(alpha=0.3)
        self.fill = None
        t = _tractor(self.tractor)
        cg0 = _stab.lateral_cg(t)
        cg1 = _stab.lateral_cg(t, DEFAULT_LOADER)
        drawing.plan_view_tipping(t, cg=(cg0.x, cg0.y), cg_with_loader=(cg1.x, cg1.y), ax=self.ax2)
        self.info = _Readout()

    def draw(self, r):
        self.c.set_data(r["radii"], r["curve"])
        self.o.set_data(r["radii"], r["curve_other"])
        self.pt.set_data([r["turn_radius"]], [r["speed"]])
        self.pt.set_color("C3" if r["status"] != "ok" else "k")
        us = r["overturn_speed"]
        self.info.set_text(
            f"u_s {us:5.2f} m/s  margin {r['speed_margin']:+5.2f} m/s\n"
            f"loader {'raised' if r['loader'] else 'off'}"
        )


def lateral_overturn_app(tractor=None):
    """App (sec. 14.9): speed, turn radius and loader on/off -> lateral overturn margin.

    Sliders: speed (m/s), turn radius (m), and a toggle for the raised, loaded front-end
    loader of problem 14.11. Left: the overturn speed against the radius (with and without
    the loader) and the current point. Right: the plan view with the tipping axis and the
    arm of each CG.

    Returns
    -------
    App
    """
    _need_widgets()
    controls = {
        "speed": _slider("float", 4.0, 0.0, 12.0, 0.1, "speed (m/s)", "m/s", ".1f"),
        "turn_radius": _slider("float", 7.0, 1.5, 20.0, 0.1, "turn radius (m)", "m", ".1f"),
        "loader": _w.ToggleButton(value=False, description="front loader raised"),
    }

    def to_si(r):
        return dict(speed=r["speed"], turn_radius=r["turn_radius"], loader=bool(r["loader"]))

    p = _LateralPainter()
    p.tractor = tractor
    return App(
        "lateral_overturn", compute_lateral_overturn, controls, to_si, p, (10.5, 3.8), tractor, {}
    )


def static_lateral_overturn(tractor=None):
    """Static twin of :func:`lateral_overturn_app`: overturn speed against turn radius with
    and without the loader, and the plan view of the tipping axis.

    >>> fig = static_lateral_overturn()
    >>> len(fig.axes)
    2
    """
    t = _tractor(tractor)
    fig, (ax, ax2) = _static_fig(figsize=(10, 3.8))
    r0 = compute_lateral_overturn(0.0, 7.0, loader=False, tractor=t)
    ax.plot(r0["radii"], r0["curve"], "C0-", label="no loader")
    ax.plot(r0["radii"], r0["curve_other"], "C1-", label="loader raised, loaded")
    ax.fill_between(r0["radii"], r0["curve_other"], 14, color="C3", alpha=0.08)
    ax.set_ylim(0, 14)
    ax.set_xlabel("turn radius R (m)")
    ax.set_ylabel("overturn speed u_s (m/s)")
    ax.set_title("above a curve the tractor tips (eq. 14.53)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    cg0, cg1 = _stab.lateral_cg(t), _stab.lateral_cg(t, DEFAULT_LOADER)
    drawing.plan_view_tipping(t, cg=(cg0.x, cg0.y), cg_with_loader=(cg1.x, cg1.y), ax=ax2)
    return fig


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
    "lateral_overturn": (compute_lateral_overturn, lateral_overturn_app, static_lateral_overturn),
}
