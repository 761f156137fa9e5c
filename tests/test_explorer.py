"""The explorers' Python side (``tractorlib.widgets.explorer``), without the book."""

from __future__ import annotations

import io
import json

import pytest

pytest.importorskip("ipywidgets")

from PIL import Image  # noqa: E402

from tractorlib.widgets import APPS  # noqa: E402
from tractorlib.widgets import explorer as ex  # noqa: E402


def _pixels(data: bytes) -> bytes:
    return Image.open(io.BytesIO(data)).convert("RGB").tobytes()


def test_every_app_has_an_explorer_over_its_own_sliders():
    for name in APPS:
        spec = ex.explorer_spec(name)
        controls = APPS[name][1]().controls
        axes = ex.explorer_axes(spec, controls)
        assert axes, name
        for a in axes:
            c = controls[a.name]
            assert a.label == c.description
            if a.kind == "range":
                assert c.min <= min(a.values) and max(a.values) <= c.max, (name, a.name)
                assert list(a.values) == sorted(a.values)
        assert ex.frame_count(axes) <= 400, name


def test_grid_index_round_trip():
    axes = ex.explorer_axes(ex.EXPLORERS["lateral_overturn"])
    n = ex.frame_count(axes)
    seen = {tuple(ex.grid_values(axes, i).values()) for i in range(n)}
    assert len(seen) == n
    last = ex.grid_values(axes, n - 1)
    assert last == {a.name: a.values[-1] for a in axes}


def test_default_spec_for_an_unregistered_app():
    spec = ex.default_spec("handling", budget=50)
    assert ex.frame_count(ex.explorer_axes(spec)) <= 50


def test_frames_are_the_live_apps_pixels(tmp_path):
    """WebP frames are lossless: pixel for pixel the PNG the live app renders."""
    spec = ex.ExplorerSpec("lateral_overturn", {"speed": (3.0, 6.2), "loader": (False, True)})
    manifest = ex.build_explorer(spec, tmp_path)
    axes = ex.explorer_axes(spec)
    for i in range(manifest["frames"]):
        values = ex.grid_values(axes, i)
        live = ex.render_frame("lateral_overturn", values)
        frame = (tmp_path / ex.frame_name(i)).read_bytes()
        assert frame[8:12] == b"WEBP"
        assert _pixels(frame) == _pixels(live), values
    assert "overturn" in manifest["statuses"]
    # the on-figure message of an overturning frame is in the manifest
    k = manifest["statuses"].index("overturn")
    assert manifest["texts"][manifest["messages"][k]]
    js = (tmp_path / "manifest.js").read_text()
    assert js.startswith("window.tractorlibExplorers")
    assert json.loads((tmp_path / "manifest.json").read_text())["frames"] == 4


def test_inputs_are_checked():
    from tractorlib.errors import InputError

    for call, name in (
        (lambda: ex.ExplorerSpec("bogus"), "app"),
        (lambda: ex.ExplorerSpec("ride", note=None), "note"),
        (lambda: ex.ExplorerSpec("ride", grid={"travel_speed": "fast"}), "grid"),
        (lambda: ex.default_spec("ride", budget=2.5), "budget"),
        (lambda: ex.explorer_axes(None), "spec"),
        (lambda: ex.grid_values(ex.explorer_axes(ex.EXPLORERS["ride"]), 4.0), "index"),
        (lambda: ex.frame_name(3, fmt="gif"), "fmt"),
        (lambda: ex.frame_name(True), "index"),
        (lambda: ex.render_frame(None, {}), "app"),
        (lambda: ex.render_frame("ride", {"travel_speed": 7.0}, fmt="bmp"), "fmt"),
    ):
        with pytest.raises(InputError, match=name):
            call()


def test_a_frame_does_not_depend_on_the_frames_before():
    app = APPS["drawbar"][1]()
    a = ex.render_frame(app, {"drawbar_pull": 140.0})
    ex.render_frame(app, {"drawbar_pull": 10.0, "slope": 12.0})
    assert _pixels(ex.render_frame(app, {"drawbar_pull": 140.0, "slope": 0.0})) == _pixels(a)
