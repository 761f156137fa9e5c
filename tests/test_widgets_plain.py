"""The apps drawn with the matplotlib internals off (:func:`tractorlib.widgets._render.plain`):
public API only, as on a matplotlib without them. Same figures, to within the sub-pixel
placement of text."""

import numpy as np
import pytest

pytest.importorskip("ipywidgets")

from tractorlib.widgets import APPS, _render  # noqa: E402


def _frame(name):
    app = APPS[name][1]()
    app.update()
    return app, np.asarray(app.canvas.buffer_rgba())[..., :3].astype(int)


@pytest.mark.parametrize("name", sorted(APPS))
def test_plain_path_draws_the_same_figure(name):
    fast_app, fast = _frame(name)
    with _render.plain():
        assert not any(_render.FEATURES.values())
        plain_app, plain = _frame(name)
        assert type(plain_app.canvas).__name__ == "FigureCanvasAgg"
        png = plain_app._render()  # a blitted frame on the plain canvas
    assert _render.FEATURES == _render._DETECTED
    assert png[:4] == b"\x89PNG"
    assert plain_app.result.status == fast_app.result.status
    if name != "drawbar":  # the drawbar note is one text there, pieces here (tested below)
        assert plain_app.figure_texts() == fast_app.figure_texts()
    assert fast.shape == plain.shape
    diff = np.abs(fast - plain).max(axis=2)
    # text edges only: a sub-pixel shift of the text changes a few hundred pixels
    print(name, "pixels off by > 64 levels:", (diff > 64).mean())
    assert (diff > 64).mean() < 0.02, (name, (diff > 64).mean())


def test_drawbar_note_plain_reads_the_same():
    fast_app, _ = _frame("drawbar")
    with _render.plain():
        plain_app, _ = _frame("drawbar")
    note_fast, note_plain = fast_app._painter.lim, plain_app._painter.lim
    assert note_plain.get_text() == note_fast.get_text() != ""
    assert note_plain.get_children() == [note_plain._template]
    assert note_plain._template.get_text() == note_fast.get_text()
    assert len(note_fast.get_children()) > 1  # the fast note is drawn in pieces


def test_root_figure_plain_path():
    from matplotlib.figure import Figure

    fig = Figure()
    sub = fig.subfigures(1, 2)[0]
    ax = sub.subplots()
    want = _render.root_figure(ax)
    with _render.plain():
        assert _render.root_figure(ax) is want is fig
        assert _render.line_starts(ax.title, None) is None
