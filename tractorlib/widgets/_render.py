"""The apps' Agg canvas and PNG encoding: what every app frame costs to draw and send.

Matplotlib >= 3.10 lays out and rasterises text glyph by glyph on every draw: the labels,
notes and messages of a figure were most of an app's frame. The canvas made by
:func:`new_canvas` draws with :class:`_Renderer`, which keeps

* each distinct text's coverage mask (string, font, size, angle, dpi): a text drawn
  again is one composite of that mask in its colour at its position, rounded to whole
  pixels (as matplotlib placed text before 3.10);
* each glyph's bitmap at a quarter-pixel phase: a text not seen before (a number that
  changed) is laid out and put together from glyphs already drawn.

The picture is Agg's own to within a sub-pixel shift of the text. :func:`encode_png`
turns the canvas into the PNG the browser shows (256 colours, the palette kept from frame
to frame while it fits); at import, :func:`keep_freed_blocks` lets Pillow reuse the
image memory one frame frees for the next.

Every matplotlib internal the apps use is here, in this one module, each behind feature
detection: the apps draw faster with a few things matplotlib does not promise to keep
(private methods and attributes, an API new in 3.10). Each is detected once at import,
listed in :data:`FEATURES`, and has a plain path built on public API only:

=================  ==========================================  ==============================
feature            what it uses                                plain path
=================  ==========================================  ==============================
``root_figure``    ``Artist.get_figure(root=True)`` (3.10)     ``artist.figure``
``text_masks``     ``RendererAgg._renderer.draw_text_image``   Agg's ``draw_text`` each time
                   and ``matplotlib.text.                      (the canvas is a plain
                   _get_text_metrics_with_cache``              ``FigureCanvasAgg``)
``glyphs``         ``RendererAgg._draw_text_glyphs_and_boxes``  Agg's own glyph loop
                   (3.10), ``FT2Font._set_transform``,
                   ``FT2Font._render_glyph``, ``RenderMode``
``text_layout``    ``Text._get_layout``                        the drawbar note drawn as one
                                                               ordinary multi-line ``Text``
=================  ==========================================  ==============================

:func:`plain` turns them all off (a context manager), as on a matplotlib that has none of
them: the apps then draw with public API only. The pictures are the same to within the
sub-pixel placement of text (the fast text paths round a text's position to whole pixels,
as matplotlib did before 3.10); ``tests/test_widgets_plain.py`` measures the difference.
"""

from __future__ import annotations

import collections
import contextlib
import io
import math
import os
import threading

import numpy as np
from matplotlib.artist import Artist
from matplotlib.backends.backend_agg import FigureCanvasAgg, RendererAgg
from matplotlib.text import Text
from PIL import Image, ImageChops  # matplotlib depends on Pillow


def _has_root_figure():
    try:
        Artist().get_figure(root=True)
    except (TypeError, AttributeError):  # matplotlib < 3.10
        return False
    return True


try:  # the metrics Text.draw has just computed (a cache hit)
    from matplotlib.text import _get_text_metrics_with_cache
except ImportError:  # pragma: no cover - other matplotlib versions
    _get_text_metrics_with_cache = None


def _has_text_masks():
    if _get_text_metrics_with_cache is None:  # pragma: no cover
        return False
    return hasattr(getattr(RendererAgg(1, 1, 72), "_renderer", None), "draw_text_image")


try:  # Agg's glyph-by-glyph text (matplotlib >= 3.10)
    from matplotlib.backends.backend_agg import get_hinting_flag
    from matplotlib.ft2font import FT2Font, RenderMode
except ImportError:  # pragma: no cover - other matplotlib versions
    get_hinting_flag = FT2Font = RenderMode = None


def _glyph_api():
    """(get_hinting_flag, RenderMode) when Agg draws text glyph by glyph, else None."""
    if RenderMode is None:  # pragma: no cover
        return None
    needed = (
        hasattr(RendererAgg, "_draw_text_glyphs_and_boxes")
        and hasattr(FT2Font, "_set_transform")
        and hasattr(FT2Font, "_render_glyph")
    )
    return (get_hinting_flag, RenderMode) if needed else None


GLYPH_API = _glyph_api()

#: feature -> available (and in use); :func:`plain` sets them all False for a while
FEATURES = {
    "root_figure": _has_root_figure(),
    "text_masks": _has_text_masks(),
    "glyphs": GLYPH_API is not None,
    "text_layout": hasattr(Text, "_get_layout"),
}
_DETECTED = dict(FEATURES)
_LOCK = threading.Lock()


@contextlib.contextmanager
def plain():
    """Draw with public matplotlib API only inside the block (apps made inside it use a
    plain Agg canvas). Not for use while other threads draw.

    Examples
    --------
    >>> with plain():
    ...     FEATURES["glyphs"]
    False
    >>> FEATURES["glyphs"] == _DETECTED["glyphs"]
    True
    """
    with _LOCK:
        saved = dict(FEATURES)
        FEATURES.update(dict.fromkeys(FEATURES, False))
    try:
        yield
    finally:
        with _LOCK:
            FEATURES.update(saved)


def root_figure(artist):
    """The figure ``artist`` is drawn on (the root one, not a subfigure)."""
    if FEATURES["root_figure"]:
        return artist.get_figure(root=True)
    fig = artist.figure
    while fig is not None and getattr(fig, "figure", fig) is not fig:  # subfigures
        fig = fig.figure
    return fig


def text_metrics(renderer, s, prop, ismath, dpi):
    """``(width, height, descent)`` of a text, px: matplotlib's cached metrics (those
    ``Text.draw`` has just computed) where available, else the renderer's own."""
    if FEATURES["text_masks"]:
        return _get_text_metrics_with_cache(renderer, s, prop, ismath, dpi)
    return renderer.get_text_width_height_descent(s, prop, ismath)


def line_starts(text, renderer):
    """Where matplotlib puts each line of a multi-line ``text`` (its baseline start,
    relative to the text's position), px; ``None`` without ``Text._get_layout``."""
    if not FEATURES["text_layout"]:
        return None
    return [xy for _, _, xy in text._get_layout(renderer)[1]]


__all__ = [
    "new_canvas",
    "encode_png",
    "keep_freed_blocks",
    "FEATURES",
    "plain",
    "root_figure",
    "line_starts",
]


class _TextMasks:
    """The rendered coverage masks of texts, shared by every app (a thread-safe LRU).

    Agg (matplotlib >= 3.10) lays out and rasterises a text glyph by glyph on every draw:
    a figure's few dozen labels and notes were most of an
    app's frame. A text drawn again with the same string, font, size, angle and dpi is
    the same mask of grey levels, composited in the text's colour at its position.
    """

    def __init__(self, size=2048):
        self.size = size
        self._masks = collections.OrderedDict()
        self._lock = threading.Lock()

    def get(self, key):
        with self._lock:
            hit = self._masks.get(key)
            if hit is not None:
                self._masks.move_to_end(key)
            return hit

    def put(self, key, value):
        with self._lock:
            self._masks[key] = value
            while len(self._masks) > self.size:
                self._masks.popitem(last=False)


_TEXT_MASKS = _TextMasks()
#: glyph bitmaps by font, size, dpi, glyph and quarter-pixel phase (a text not seen before
#: is laid out, then put together from glyphs already drawn)
_GLYPH_BITMAPS = _TextMasks(8192)
#: a text the mask path does not take (drawn by Agg itself, every time)
_DIRECT = ("direct",)


def _font_key(prop):
    return (
        tuple(prop.get_family()),
        prop.get_style(),
        prop.get_variant(),
        prop.get_weight(),
        prop.get_stretch(),
        prop.get_size_in_points(),
        prop.get_file(),
        prop.get_math_fontfamily(),
    )


class _Renderer(RendererAgg):
    """Agg renderer that draws each distinct text once and then reuses its mask.

    The mask is drawn at the text's position rounded to whole pixels (as matplotlib
    before 3.10 placed text), so the picture is the one Agg draws to within a
    sub-pixel shift of the text. TeX text, and texts whose ink leaves the estimated
    box, are drawn by Agg as usual.
    """

    def draw_text(self, gc, x, y, s, prop, angle, ismath=False, mtext=None):
        if ismath == "TeX" or not s or not FEATURES["text_masks"]:
            return super().draw_text(gc, x, y, s, prop, angle, ismath=ismath, mtext=mtext)
        aa = bool(gc.get_antialiased())
        style = None
        if mtext is not None:
            features = getattr(mtext, "get_fontfeatures", lambda: None)()
            language = getattr(mtext, "get_language", lambda: None)()
            style = (tuple(features or ()), language)
        key = (s, _font_key(prop), float(angle), ismath, aa, self.dpi, style)
        hit = _TEXT_MASKS.get(key)
        if hit is None:
            hit = self._text_mask(s, prop, angle, ismath, mtext, aa)
            _TEXT_MASKS.put(key, hit)
        if hit is _DIRECT:
            return super().draw_text(gc, x, y, s, prop, angle, ismath=ismath, mtext=mtext)
        mask, dx, dy = hit
        if mask is not None:  # draw_text_image's y is downwards, at the mask's bottom
            self._renderer.draw_text_image(mask, round(x) + dx, round(y) + dy, 0, gc)

    def _draw_text_glyphs_and_boxes(self, gc, x, y, angle, glyphs, boxes):
        """Agg's glyph loop (matplotlib >= 3.10) with each glyph's bitmap cached at a
        quarter-pixel phase; rotated, slanted or boxed text goes to Agg's own."""
        glyphs = list(glyphs)
        boxes = list(boxes)
        if not FEATURES["glyphs"] or angle or boxes or any(g[3] or g[4] != 1 for g in glyphs):
            return super()._draw_text_glyphs_and_boxes(gc, x, y, angle, glyphs, boxes)
        aa = bool(gc.get_antialiased())
        get_hinting_flag, RenderMode = GLYPH_API
        flags = get_hinting_flag()
        placed = []
        for font, size, index, _, _, dx, dy in glyphs:  # dy is upwards
            ix, fx = divmod(round(64 * (x + dx)), 64)
            iy, fy = divmod(round(64 * (self.height - y + dy)), 64)  # FreeType's y is up
            fx, fy = 16 * round(fx / 16), 16 * round(fy / 16)  # quarter pixels
            key = (font.fname, size, self.dpi, index, fx, fy, aa, flags)
            hit = _GLYPH_BITMAPS.get(key)
            if hit is None:
                font.set_size(size, self.dpi)
                font._set_transform([[0x10000, 0], [0, 0x10000]], [fx, fy])
                bm = font._render_glyph(index, flags, RenderMode.NORMAL if aa else RenderMode.MONO)
                buf = np.array(bm.buffer, dtype=np.uint8)
                if not aa:
                    buf *= 0xFF
                hit = (buf, bm.left, bm.top)
                _GLYPH_BITMAPS.put(key, hit)
            placed.append((hit, ix, iy))
        for (buf, left, top), ix, iy in placed:  # draw_text_image: y down, bitmap bottom
            if buf.size:
                self._renderer.draw_text_image(
                    buf, ix + left, int(self.height) - (iy + top) + buf.shape[0], 0, gc
                )

    def _text_mask(self, s, prop, angle, ismath, mtext, aa):
        """(mask, dx, dy): the text's coverage (uint8) and its bottom-left corner relative
        to the anchor, in pixels; :data:`_DIRECT` if the ink leaves the scratch box."""
        w, h, d = text_metrics(self, s, prop, ismath, self.dpi)
        pad = 3 + math.ceil(0.5 * prop.get_size_in_points() * self.dpi / 72)
        c, sn = math.cos(math.radians(angle)), math.sin(math.radians(angle))
        # the text box (anchor at the left end of the baseline, y up), rotated by angle
        xs, ys = [], []
        for bx, by in ((0.0, -d), (w, -d), (w, h - d), (0.0, h - d)):
            xs.append(bx * c - by * sn)
            ys.append(bx * sn + by * c)
        ax0 = pad - math.floor(min(xs))  # anchor column in the scratch image
        ay0 = pad + math.ceil(max(ys))  # anchor row (rows run downwards)
        width = ax0 + math.ceil(max(xs)) + pad
        height = ay0 - math.floor(min(ys)) + pad
        scratch = _Renderer(width, height, self.dpi)
        gc = scratch.new_gc()
        gc.set_foreground((0.0, 0.0, 0.0, 1.0))
        gc.set_antialiased(aa)
        RendererAgg.draw_text(scratch, gc, ax0, ay0, s, prop, angle, ismath=ismath, mtext=mtext)
        gc.restore()
        a = np.asarray(scratch.buffer_rgba())[..., 3]
        rows, cols = np.flatnonzero(a.any(axis=1)), np.flatnonzero(a.any(axis=0))
        if rows.size == 0:
            return None, 0, 0
        r0, r1, c0, c1 = int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1
        if r0 == 0 or c0 == 0 or r1 == height or c1 == width:
            return _DIRECT
        return np.ascontiguousarray(a[r0:r1, c0:c1]), c0 - ax0, r1 - ay0


class _Canvas(FigureCanvasAgg):
    """The apps' Agg canvas: its renderer caches text masks (:class:`_Renderer`)."""

    def get_renderer(self):
        w, h = self.get_width_height(physical=True)
        key = w, h, self.figure.dpi
        if getattr(self, "_lastKey", None) != key:
            self.renderer = _Renderer(w, h, self.figure.dpi)
            self._lastKey = key
        return self.renderer


def new_canvas(figure):
    """The apps' canvas for ``figure`` (text masks and glyphs cached, see the module); a
    plain ``FigureCanvasAgg`` when the text-mask internals are missing or turned off
    (:func:`tractorlib.widgets.plain`).

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> fig = Figure(figsize=(2, 1), dpi=72)
    >>> canvas = new_canvas(fig)
    >>> _ = fig.text(0.1, 0.5, "R_f 34.2 kN")
    >>> canvas.draw(); encode_png(canvas)[0][:4]
    b'\\x89PNG'
    """
    return _Canvas(figure) if FEATURES["text_masks"] else FigureCanvasAgg(figure)


#: freed Pillow image blocks kept for reuse (see :func:`keep_freed_blocks`)
PIL_BLOCKS_KEPT = 16


def keep_freed_blocks(n=PIL_BLOCKS_KEPT):
    """Let Pillow keep up to ``n`` freed image blocks for reuse; returns the number in force.

    Encoding one frame (:func:`encode_png`) makes and frees about ten images of a few
    hundred kB. Pillow keeps no freed block by default (``PILLOW_BLOCKS_MAX`` = 0), so each
    is asked of the C allocator again, and whether that memory is still mapped or must be
    faulted in page by page depends on the process's past: the same frame then costs up to
    a third more from one process to the next (docs/DECISIONS.md#pil-block-cache). Pillow's
    own setting is left alone when the user set ``PILLOW_BLOCKS_MAX`` or a larger number
    is already in force; without Pillow's setter (not public API) nothing changes.

    Parameters
    ----------
    n : int -- blocks to keep (each at most Pillow's block size, 16 MB by default)

    Returns
    -------
    int or None -- Pillow's number of kept blocks afterwards; None without the setter

    Examples
    --------
    >>> keep_freed_blocks() >= 1
    True
    """
    core = getattr(Image, "core", None)
    get, put = getattr(core, "get_blocks_max", None), getattr(core, "set_blocks_max", None)
    if get is None or put is None:  # pragma: no cover - a Pillow without them
        return None
    if "PILLOW_BLOCKS_MAX" not in os.environ and get() < n:
        put(int(n))
    return get()


keep_freed_blocks()

#: a pixel further than this (any channel, 0-255) from its palette colour is "off"
_PALETTE_TOLERANCE = 40
#: share of the pixels that may be off before the palette is made again
_PALETTE_OFF = 5e-4


def encode_png(canvas, palette=None):
    """PNG bytes of an opaque Agg canvas in 256 colours, and the palette used.

    Line plots use a dozen colours and their edges, so 256 colours lose nothing visible;
    the PNG takes a third of the bytes and of the time of a true-colour one. The palette
    of PIL's fast octree costs most of that time, so the caller keeps the last one: each
    pixel takes its nearest colour of ``palette``, and if more than 0.05 % of the pixels
    end up further than 40 levels from their true colour (a new colour on the figure: a
    message box), a new palette is made from this frame.

    Parameters
    ----------
    canvas : FigureCanvasAgg -- drawn
    palette : PIL.Image.Image or None -- the palette image returned last time

    Returns
    -------
    (bytes, PIL.Image.Image) -- the PNG and the palette to pass next time
    """
    w, h = canvas.get_width_height()
    img = Image.frombuffer("RGBA", (w, h), canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
    img = img.convert("RGB")
    out = None
    if palette is not None:
        out = img.quantize(palette=palette, dither=Image.Dither.NONE)
        r, g, b = ImageChops.difference(out.convert("RGB"), img).split()
        diff = ImageChops.lighter(ImageChops.lighter(r, g), b)  # the largest channel
        if sum(diff.histogram()[_PALETTE_TOLERANCE:]) > _PALETTE_OFF * w * h:
            out = None
    if out is None:
        out = img.quantize(256, method=Image.Quantize.FASTOCTREE)
        palette = out
    buf = io.BytesIO()
    out.save(buf, format="png", compress_level=1)
    return buf.getvalue(), palette
