"""Shared machinery of the apps: the :class:`App` widget, painters, sliders and messages.

An app is an :class:`App` (an ``ipywidgets.VBox``): sliders above an ``ipywidgets.Image``
holding a PNG rendered from a matplotlib Agg figure, and an HTML readout below it. A
:class:`Painter` draws the figure once (:meth:`Painter.setup`) and moves its artists for
each new result (:meth:`Painter.draw`); the App re-renders only the moving artists over a
cached background (blitting) and encodes the PNG, on the canvas of
:mod:`tractorlib.widgets._render` (texts and glyphs drawn once, the PNG palette kept).

Sliders update continuously while they are dragged. In a Jupyter kernel a slider change
only *requests* an update, once the kernel has answered the change's message: one
background thread per app draws, and requests that arrive while it draws are merged, so
the next frame always shows the latest slider values and a burst of inputs leaves no
backlog (:meth:`App.request_update`). When no slider has moved for a moment, the thread
computes the neighbouring settings of the controls whose computation is cached (a key
press then finds its sweep ready). Outside a kernel (scripts, tests) and through
:meth:`App.set` updates run at once, in the caller's thread.

Every ``compute_<app>`` returns an :class:`AppResult`: a frozen dataclass with a
``status`` word and a ``message`` made of :func:`tractorlib.results.message` (the one home
of the status explanations) plus the app's context (which bound, which value).
"""

from __future__ import annotations

import html
import re
import textwrap
import threading
import time

import matplotlib
from matplotlib.figure import Figure

from .. import _validate as v
from ..errors import InputError, PhysicalLimitError
from ._render import encode_png, new_canvas
from .compute._common import (
    APP_WORDS,
    DEFAULT_DRAWBAR_ANGLE,
    AppError,
    AppResult,
    _tractor,
    explain,
)

try:
    import ipywidgets as _w
except ImportError:  # pragma: no cover - the notebooks extra installs it
    _w = None

__all__ = [
    "App",
    "AppResult",
    "AppError",
    "Painter",
    "Readout",
    "explain",
    "DEFAULT_DRAWBAR_ANGLE",
    "APP_WORDS",
]


_DPI = 72
#: s without a request before an app computes neighbouring settings ahead (see
#: :meth:`App.request_update`)
QUIET = 0.15
_MSG_KW = dict(
    color="#b00000",
    fontsize=11,
    fontweight="bold",
    ha="center",
    va="top",
    bbox=dict(boxstyle="round", fc="#fff0f0", ec="#b00000"),
    zorder=20,
)


# ==================================================================== painters
#: ``nan`` as Python formats a NaN (also ``-nan``), as a whole word
_NAN_WORD = re.compile(r"-?\bnan\b")


class Readout:
    """Numbers shown below the figure (an HTML readout: cheaper than redrawn text)."""

    def __init__(self):
        self.text = ""

    def set_text(self, text):
        """Replace the text; a number that does not exist at this setting (a NaN formatted
        as ``nan``) shows as ``--``, never as a plausible-looking ``nan kN``."""
        self.text = _NAN_WORD.sub("--", text)

    def get_text(self):
        """The current text."""
        return self.text


class Painter:
    """Base of the apps' painters: draws a figure once, then moves its artists.

    Subclasses implement :meth:`setup` and :meth:`draw` and list the artists that move
    in :meth:`dynamic_artists` (everything else is drawn once into the cached background).

    Parameters
    ----------
    tractor : Tractor, optional -- the tractor the app shows (default the homework one)

    Attributes
    ----------
    tractor : Tractor -- never ``None``
    info : Readout -- the numbers shown below the figure

    Examples
    --------
    >>> p = Painter()
    >>> p.tractor.wheelbase > 0, p.info.get_text()
    (True, '')
    """

    def __init__(self, tractor=None):
        self.tractor = _tractor(tractor)
        self.info = Readout()

    def setup(self, fig):
        """Create the axes and artists on ``fig`` (called once)."""
        raise NotImplementedError

    def draw(self, result):
        """Move the artists to show ``result`` (an :class:`AppResult`)."""
        raise NotImplementedError

    def dynamic_artists(self):
        """The artists :meth:`draw` changes (re-rendered on every update)."""
        return []


# ==================================================================== the App
class App(_w.VBox if _w is not None else object):
    """An interactive app: sliders above an image of a matplotlib (Agg) figure.

    Parameters
    ----------
    name : str -- the app's name in :data:`tractorlib.widgets.APPS`
    compute : callable -- ``compute_<app>``, called with the SI slider values, ``tractor``
        and ``extra``
    controls : dict -- slider (or toggle) widgets by ``compute`` argument name
    to_si : callable -- slider values (display units) -> SI keyword arguments
    painter : Painter
    figsize : (float, float), inches
    tractor : Tractor or None
    extra : dict -- fixed keyword arguments of ``compute``
    prefetch : tuple of str -- controls whose neighbouring settings are computed ahead
        while the app is idle in a kernel (see :meth:`request_update`): those whose
        ``compute`` keeps a cache (a sweep of pulls) that a new value must refill

    Attributes
    ----------
    name : str
    controls : dict
    image : ipywidgets.Image -- the rendered PNG (``image.value`` are its bytes)
    readout : ipywidgets.HTML -- the main numbers as text below the figure
    figure : matplotlib.figure.Figure -- drawn once, updated in place
    message : ipywidgets.HTML -- the message (what went wrong, which bound), shown once
        above the figure; empty when all is well
    message_text : matplotlib Text -- the same message as an (invisible) figure text
    result : AppResult -- the last ``compute_<app>`` result
    timings : list of float -- seconds per update (callback plus redraw)
    live : bool -- slider changes are coalesced in a background thread (True in a Jupyter
        kernel); otherwise each change updates at once
    requests, frames : int -- slider changes seen and updates drawn (``frames <=
        requests`` once requests are coalesced)
    prefetched : int -- neighbouring settings computed ahead while idle

    Examples
    --------
    >>> from tractorlib.widgets import ride_app
    >>> app = ride_app()
    >>> app.set(travel_speed=7.15)
    >>> app.result.status, app.message_text.get_text().startswith("road lope")
    ('resonance', True)
    """

    def __init__(
        self, name, compute, controls, to_si, painter, figsize, tractor, extra, prefetch=()
    ):
        self.name = name
        self.prefetch = tuple(prefetch)
        self.prefetched = 0
        self._compute, self._to_si, self._painter = compute, to_si, painter
        self._tractor, self._extra = tractor, extra
        self.controls = controls
        self.figure = Figure(figsize=figsize, dpi=_DPI, layout="constrained")
        self.canvas = new_canvas(self.figure)
        painter.setup(self.figure)
        self.figure.canvas.draw()  # fix the constrained layout once
        self.figure.set_layout_engine("none")
        # the message is shown once, as text above the figure (self.message), never drawn
        # over the data; message_text keeps it for the explorer and the tests
        self.message_text = self.figure.text(0.5, 0.985, "", **_MSG_KW)
        self.message_text.set_visible(False)
        self._background = None
        self._palette = None  # the PNG palette of the last frame (see encode_png)
        self.image = _w.Image(format="png", layout=_w.Layout(max_width="100%"))
        self.image.add_class("tractorlib-figure")
        self.readout = _w.HTML()
        self.readout.add_class("tractorlib-readout")
        self.message = _w.HTML()
        self.message.add_class("tractorlib-message")
        self.timings = []
        self.result = None
        self._hold = False
        self.live = _in_kernel()
        self._after = _after_this_message()
        self.requests = self.frames = 0
        self._lock = threading.RLock()  # one update at a time (worker or caller)
        self._cv = threading.Condition()
        self._pending = False
        self._worker = None
        for c in controls.values():
            c.observe(self._on_change, names="value")
        box = _w.Box(
            list(controls.values()), layout=_w.Layout(display="flex", flex_flow="row wrap")
        )
        super().__init__([box, self.message, self.image, self.readout])
        self.add_class(f"tractorlib-app-{name}")
        self.update()

    def values(self):
        """Current slider values converted to the SI keyword arguments of compute."""
        raw = {k: c.value for k, c in self.controls.items()}
        return self._to_si(raw)

    def _on_change(self, change):
        if self._hold:
            return
        if self.live:
            if self._after is not None:  # the kernel reports "idle" first (_after_this_message)
                self._after(self.request_update)
            else:
                self.request_update()
        else:
            self.requests += 1
            self.update()

    def request_update(self):
        """Ask for an update with the latest slider values, drawn in the background.

        Requests that arrive while a frame is being drawn are merged into one: the next
        frame reads the sliders when it starts, so it shows the last input and no backlog
        builds up however fast the sliders move.

        Once the app has been idle for :data:`QUIET` s after a frame (not while a slider
        is dragged: requests then come every few tens of ms), the worker computes the
        settings one step and one page step (5 steps, PageUp/PageDown) either side of each
        control in :attr:`prefetch`, one at a time and only while no request is waiting,
        so that a cached part of ``compute`` (a sweep of pulls) is ready for the next key
        press. The results are the ones ``compute`` returns anyway: only when they are
        computed changes.
        """
        with self._cv:
            self.requests += 1
            self._pending = True
            if self._worker is None:
                self._worker = threading.Thread(
                    target=self._drain, name=f"tractorlib-{self.name}", daemon=True
                )
                self._worker.start()
            else:
                self._cv.notify()

    def _drain(self, idle=30.0):
        """The worker: draw while requests are pending, compute ahead while idle; stop
        after ``idle`` s without any request."""
        ahead = iter(())
        while True:
            with self._cv:
                if not self._pending:
                    self._cv.wait(timeout=QUIET)  # a pause first: no prefetch while dragging
                while not self._pending:
                    unit = next(ahead, None)
                    if unit is None:
                        self._cv.wait(timeout=idle)
                        if not self._pending:
                            self._worker = None
                            return
                        break
                    self._cv.release()  # requests may arrive meanwhile
                    try:
                        self._ahead(unit)
                    finally:
                        self._cv.acquire()
                self._pending = False
            try:
                self.update()
            except Exception as err:  # pragma: no cover - never kill the worker silently
                self.message_text.set_text(_wrap(f"update failed: {err}"))
            ahead = iter(self._neighbours())

    def _neighbours(self):
        """Raw control values one step and one page step either side of the current
        setting, for each control of :attr:`prefetch` (within its range)."""
        raw = {k: c.value for k, c in self.controls.items()}
        out = []
        for key in self.prefetch:
            c = self.controls[key]
            for k in (1, -1, 5, -5):
                val = c.value + k * c.step
                if isinstance(c, _w.IntSlider):
                    val = int(val)
                else:  # on the slider's grid, as the browser sets it
                    val = round(c.min + round((val - c.min) / c.step) * c.step, 10)
                if c.min <= val <= c.max:
                    out.append({**raw, key: val})
        return out

    def _ahead(self, raw):
        """Compute one neighbouring setting (the result is dropped: its caches stay)."""
        with self._lock:
            try:
                self._compute(**self._to_si(raw), tractor=self._tractor, **self._extra)
            except Exception:  # the update at this setting, if it comes, shows the error
                pass  # (an error escaping here would end the worker and freeze the app)
            self.prefetched += 1

    def wait(self, timeout=10.0):
        """Block until no request is pending or being drawn (for scripts and tests)."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            with self._cv:
                busy = self._pending
            if not busy and self._lock.acquire(timeout=0.01):
                self._lock.release()
                with self._cv:
                    if not self._pending:
                        return True
            time.sleep(0.002)
        return False

    def set(self, **values):
        """Set sliders (in their displayed units) and update once."""
        unknown = set(values) - set(self.controls)
        if unknown:
            raise InputError("control", sorted(unknown), f"one of {sorted(self.controls)}")
        for k, val in values.items():  # what the slider could show, or an error
            _check_control(k, self.controls[k], val)
        self._hold = True
        try:
            for k, val in values.items():
                self.controls[k].value = val
        finally:
            self._hold = False
        self.update()

    def update(self):
        """Recompute from the sliders, move the artists, re-render the PNG; returns the result."""
        with self._lock:
            return self._update()

    def _update(self):
        t0 = time.perf_counter()
        try:
            res = self._compute(**self.values(), tractor=self._tractor, **self._extra)
        except (InputError, PhysicalLimitError) as err:  # defensive: never a traceback
            res = AppError("error", str(err))
        self.result = res
        msg = res.message or ""
        try:
            if not isinstance(res, AppError):
                self._painter.draw(res)
        except (InputError, PhysicalLimitError, ValueError) as err:  # pragma: no cover
            msg += f" (drawing: {err})"
        self.message_text.set_text(_wrap(msg))
        self.message.value = (
            "<div role='status' style='color:#b00000; font-weight:600; margin:2px 8px'>"
            f"\u26a0 {html.escape(msg)}</div>"
            if msg
            else ""
        )
        self.image.value = self._render()
        text = self._painter.info.get_text()
        self.readout.value = (
            f"<pre style='margin:0 0 0 8px; font-size:12px'>{html.escape(text)}</pre>"
            if text
            else ""
        )
        self.timings.append(time.perf_counter() - t0)
        self.frames += 1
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
        """PNG bytes of the figure: a cached background plus the moving artists (blitting),
        drawn by the apps' canvas and encoded by :func:`~tractorlib.widgets._render.encode_png`."""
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
        png, self._palette = encode_png(self.canvas, self._palette)
        return png

    def redraw_full(self):
        """Drop the cached background (after changing static parts of the figure)."""
        self._background = None

    def figure_texts(self):
        """All text on the figure (titles, labels, message) as one string (for tests)."""
        return "\n".join(t.get_text() for t in self.figure.findobj(matplotlib.text.Text))


# ==================================================================== helpers
def _check_control(name, control, value):
    """Refuse a value the control cannot show (sliders would clamp it silently)."""
    if isinstance(control, _w.ToggleButton):
        v.flag(name, value)
    elif isinstance(control, _w.IntSlider):
        v.integer(name, value, control.min, control.max)
    else:
        unit = getattr(control, "unit", "")
        v.in_range(name, value, control.min, control.max, unit, scalar=True)


def _kernel():
    """The running Jupyter kernel, or ``None`` (scripts, tests)."""
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover
        return None
    return getattr(get_ipython(), "kernel", None)


def _in_kernel():
    """True inside a running Jupyter kernel (where slider changes come from a browser)."""
    return _kernel() is not None


def _after_this_message():
    """The kernel's ``add_callback`` (runs a function once the message being handled is
    done), or ``None`` outside a kernel.

    A slider change arrives as a message that the kernel answers with "busy", the
    handlers, then "idle"; the browser sends the next change of that slider only after
    the "idle". Starting the frame from the handler made that "idle" wait for the
    interpreter lock while the frame was drawn (the dragged slider's next value came
    later: fewer frames per second while dragging): the frame
    is requested just after the message instead.
    """
    return getattr(getattr(_kernel(), "io_loop", None), "add_callback", None)


def _wrap(msg, width=90):
    return "\n".join(textwrap.wrap(msg, width)) if msg else ""


def _slider(kind, value, lo, hi, step, label, unit, fmt=None, continuous=True):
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
