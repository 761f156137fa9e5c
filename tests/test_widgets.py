"""The interactive apps of tractorlib.widgets, driven programmatically (no browser).

Every slider of every app is moved to its minimum, middle and maximum: no exception, a
valid PNG, and the drawn data change when the input changes. States the physics rejects
show a readable message ON the figure (never a traceback), and the message goes away
when the sliders return to a possible state. The pure ``compute_*`` functions are checked
against the physics modules they wrap, and every static twin draws something.
"""

import dataclasses
import hashlib
import math

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import ipywidgets  # noqa: E402

from tractorlib import drawing, handling, load_tractor, ride, stability, statics  # noqa: E402
from tractorlib import widgets as W  # noqa: E402
from tractorlib.errors import EngineTorqueLimitError, InputError  # noqa: E402
from tractorlib.results import STATUS, message  # noqa: E402

APP_NAMES = sorted(W.APPS)
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def apps():
    """One instance of each app, built lazily and shared by the tests of this module."""
    built = {}

    def get(name):
        if name not in built:
            built[name] = W.APPS[name][1]()
        return built[name]

    return get


def png(app):
    """The bytes of the app's image (ipywidgets keeps them as a memoryview)."""
    return bytes(app.image.value)


def data_signature(fig):
    """Hash of every line's data, patch geometry and text on the figure."""
    h = hashlib.sha1()
    for ax in fig.axes:
        for ln in ax.lines:
            x, y = ln.get_data()
            h.update(np.asarray(x, float).tobytes())
            h.update(np.asarray(y, float).tobytes())
        for p in ax.patches:
            h.update(np.asarray(p.get_path().vertices, float).tobytes())
            h.update(np.asarray(p.get_patch_transform().get_matrix(), float).tobytes())
    for t in fig.findobj(matplotlib.text.Text):
        h.update(t.get_text().encode())
    return h.hexdigest()


def slider_points(control):
    """Minimum, middle (on the step grid) and maximum of a control."""
    if isinstance(control, ipywidgets.ToggleButton):
        return [False, True, False]
    lo, hi, step = control.min, control.max, control.step
    mid = lo + round((hi - lo) / 2 / step) * step
    if isinstance(control, ipywidgets.IntSlider):
        mid = int(mid)
    return [lo, mid, hi]


def test_registry_is_complete():
    assert APP_NAMES == [
        "ballast",
        "drawbar",
        "handling",
        "lateral_overturn",
        "lead",
        "operating_point",
        "rearward_overturn",
        "ride",
    ]
    for name, (compute, app, static) in W.APPS.items():
        assert compute.__name__ == f"compute_{name}"
        assert app.__name__ == f"{name}_app"
        assert static.__name__ == f"static_{name}"
        for f in (compute, app, static):
            assert f.__doc__ and len(f.__doc__) > 40, f


@pytest.mark.parametrize("name", APP_NAMES)
def test_app_structure(apps, name):
    app = apps(name)
    assert isinstance(app, ipywidgets.VBox)
    assert isinstance(app.image, ipywidgets.Image)
    assert png(app).startswith(PNG_MAGIC)
    assert app.controls, "an app needs at least one control"
    for c in app.controls.values():
        if isinstance(c, (ipywidgets.FloatSlider, ipywidgets.IntSlider)):
            assert c.continuous_update is True  # the figure follows the hand (coalesced)
    assert set(app.controls) <= set(app.values())


@pytest.mark.parametrize("name", APP_NAMES)
def test_every_slider_min_mid_max(apps, name):
    app = apps(name)
    start = {k: c.value for k, c in app.controls.items()}
    try:
        for key, control in app.controls.items():
            seen_sig, seen_png = set(), set()
            for val in slider_points(control):
                app.set(**{key: val})
                res = app.result
                assert isinstance(res, W.AppResult) and dataclasses.is_dataclass(res)
                assert png(app).startswith(PNG_MAGIC)
                if res.status == "ok":
                    assert res.message is None
                    assert app.message_text.get_text() == ""
                else:
                    assert res.message, f"{name}: status {res.status} without a message"
                    assert app.message_text.get_text().replace("\n", " ") == res.message
                seen_sig.add(data_signature(app.figure))
                seen_png.add(hashlib.sha1(png(app)).hexdigest())
            # moving this input changed what is drawn and the image sent to the browser
            assert len(seen_sig) >= 2, f"{name}.{key}: figure data did not change"
            assert len(seen_png) >= 2, f"{name}.{key}: image did not change"
            app.set(**{key: start[key]})
    finally:
        app.set(**start)


# app, impossible slider setting (display units), words expected in the on-figure message
IMPOSSIBLE = [
    ("drawbar", dict(drawbar_pull=150.0, hitch_height=1.2, slope=0.0), "front wheels would lift"),
    (
        "drawbar",
        dict(drawbar_pull=150.0, hitch_height=0.55, slope=0.0),
        "cannot develop the tractive",
    ),
    ("operating_point", dict(gear=15, drawbar_pull=30.0), "engine torque needed exceeds"),
    ("operating_point", dict(gear=1, drawbar_pull=100.0), "cannot develop the tractive force"),
    ("rearward_overturn", dict(rotation_angle=90.0), "overturns"),
    ("ride", dict(travel_speed=7.15, stiffness_scale=1.0), "road lope"),
    ("handling", dict(speed=20.0, rear_stiffness_scale=0.2), "directionally unstable"),
    ("lateral_overturn", dict(speed=12.0, turn_radius=5.0, loader=False), "overturns"),
    ("lateral_overturn", dict(speed=6.2, turn_radius=7.0, loader=True), "overturns"),
]


@pytest.mark.parametrize("name, setting, words", IMPOSSIBLE)
def test_impossible_states_show_a_message(apps, name, setting, words):
    app = apps(name)
    start = {k: c.value for k, c in app.controls.items()}
    try:
        app.set(**setting)
        assert app.result.status != "ok"
        assert words in app.result.message
        assert words in app.figure_texts().replace("\n", " ")
        if app.result.status in STATUS:
            # one home for the explanation: results.STATUS, then the app's bound
            assert app.result.message.startswith(message(app.result.status) + "; ")
        before = png(app)
        app.set(**start)  # back to a possible state: message cleared
        assert app.result.status == "ok", app.result.message
        assert app.message_text.get_text() == ""
        assert png(app) != before
    finally:
        app.set(**start)


def test_drawbar_message_names_the_first_limit():
    # raised hitch: front lift (stability) comes before traction, as in problem 14.5
    r = W.compute_drawbar(140e3, hitch_height=1.1)
    assert r.limited_by == "stability"
    assert r.status == "front_lift"
    assert r.message.startswith("the front wheels would lift")
    assert "max pull P_s cos(alpha) = 84.0 kN" in r.message  # the bound it met
    r = W.compute_drawbar(140e3, hitch_height=0.55)
    assert r.limited_by == "traction" and r.status == "traction"


def test_compute_drawbar_matches_statics():
    t = load_tractor()
    r = W.compute_drawbar(30e3, gear=7, tractor=t)
    op = statics.operating_point(t, 30e3, 7, drawbar_angle=W.DEFAULT_DRAWBAR_ANGLE)
    assert r.R_f == pytest.approx(op.R_f, rel=1e-9)
    assert r.R_r == pytest.approx(op.R_r, rel=1e-9)
    assert r.transfer > 0  # the pull unloads the front axle
    # the limit found on the sweep agrees with statics.max_drawbar_pull
    lim = statics.max_drawbar_pull(t, 7, drawbar_angle=W.DEFAULT_DRAWBAR_ANGLE)
    assert r.limited_by == lim.governing
    # the sweep's largest pull lies within one fine step (250 N) below the true limit
    assert -1.0 <= lim.max_pull - r.max_pull <= 251.0


def test_compute_operating_point_matches_statics():
    t = load_tractor()
    r = W.compute_operating_point(7, 30e3, tractor=t)
    op = statics.operating_point(t, 30e3, 7, drawbar_angle=W.DEFAULT_DRAWBAR_ANGLE)
    for key, field in (
        ("slip", "s_r"),
        ("travel_speed", "travel_speed"),
        ("tractive_efficiency", "tractive_efficiency"),
        ("engine_power", "engine_power"),
    ):
        assert getattr(r, key) == pytest.approx(getattr(op, field), rel=1e-9)


def test_compute_rearward_overturn_matches_stability():
    t = load_tractor()
    beta, th = math.radians(15), math.radians(20)
    r = W.compute_rearward_overturn(slope=beta, rotation_angle=th, tractor=t)
    assert r.critical_rate == pytest.approx(stability.critical_pitch_rate(t, th, beta))
    assert r.theta_static == pytest.approx(stability.static_instability_angle(t, beta))
    assert r.margin == pytest.approx(r.theta_static - th)
    # a raised hitch lowers the pull that lifts the front wheels (eq. 14.21)
    low = W.compute_rearward_overturn(hitch_height=0.4, tractor=t).stability_pull
    high = W.compute_rearward_overturn(hitch_height=1.0, tractor=t).stability_pull
    assert high < low


def test_compute_ride_matches_ride():
    t = load_tractor()
    r = W.compute_ride(5.0, damping=0.0, tractor=t)
    m = ride.natural_frequencies(t)
    np.testing.assert_allclose(r.frequencies, m.frequency, rtol=1e-12)
    lope = ride.road_lope_speeds(t)
    np.testing.assert_allclose(r.lope_front, lope.front, rtol=1e-12)
    # stiffer tyres raise both natural frequencies
    assert np.all(W.compute_ride(5.0, 2.0, tractor=t).frequencies > r.frequencies)


def test_compute_handling_matches_handling():
    t = load_tractor()
    r = W.compute_handling(5.0, 0.05, tractor=t)
    assert r.understeer == pytest.approx(handling.understeer_coefficient(t))
    assert r.yaw_rate_gain == pytest.approx(handling.yaw_rate_gain(t, 5.0))
    assert r.character == "understeer" and math.isinf(r.critical_speed)
    over = W.compute_handling(5.0, 0.05, rear_stiffness_scale=0.3, tractor=t)
    assert over.character == "oversteer"
    assert over.status == "ok"  # below its critical speed
    assert (
        W.compute_handling(
            over.critical_speed * 1.05, 0.05, rear_stiffness_scale=0.3, tractor=t
        ).status
        == "yaw_unstable"
    )


def test_compute_lateral_overturn_matches_stability():
    t = load_tractor()
    r = W.compute_lateral_overturn(6.2, 7.0, tractor=t)
    assert r.overturn_speed == pytest.approx(stability.overturn_speed(t, 7.0))
    assert r.speed_margin == pytest.approx(r.overturn_speed - 6.2)
    rl = W.compute_lateral_overturn(6.2, 7.0, loader=True, tractor=t)
    assert rl.overturn_speed == pytest.approx(stability.overturn_speed(t, 7.0, W.DEFAULT_LOADER))
    assert rl.overturn_speed < r.overturn_speed
    assert W.compute_lateral_overturn(3.0, 0.9, tractor=t).status == "radius"


@pytest.mark.parametrize("name", APP_NAMES)
def test_static_twin_draws(name):
    fig = W.APPS[name][2]()
    assert isinstance(fig, matplotlib.figure.Figure)
    drawn = sum(len(ax.lines) + len(ax.patches) for ax in fig.axes)
    assert drawn >= 2
    for ax in fig.axes:
        for ln in ax.lines:
            y = np.asarray(ln.get_ydata(), float)
            assert not np.all(np.isnan(y)) or y.size == 0


def test_app_timings_recorded(apps):
    app = apps("lateral_overturn")
    n = len(app.timings)
    app.set(speed=3.0)
    assert len(app.timings) == n + 1 and app.timings[-1] > 0


DEFAULT_CALLS = {
    "drawbar": lambda: W.compute_drawbar(30e3),
    "operating_point": lambda: W.compute_operating_point(7, 30e3),
    "rearward_overturn": lambda: W.compute_rearward_overturn(rotation_angle=0.2),
    "ride": lambda: W.compute_ride(5.0),
    "handling": lambda: W.compute_handling(5.0, 0.05),
    "lateral_overturn": lambda: W.compute_lateral_overturn(4.0, 7.0),
    "ballast": lambda: W.compute_ballast(0.0, 0.0, 30e3),
    "lead": lambda: W.compute_lead(0.0, 30e3),
}


@pytest.mark.parametrize("name", APP_NAMES)
def test_compute_returns_a_frozen_result(name):
    r = DEFAULT_CALLS[name]()
    assert isinstance(r, W.AppResult) and r.ok and r.message is None
    names = [f.name for f in dataclasses.fields(r)]
    assert "status" in names and not any(n.startswith("_") for n in names)
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.status = "front_lift"
    text = repr(r)
    assert "\n" not in text and text.startswith(type(r).__name__ + "(status='ok'")
    assert r.raise_for_status() is r


def test_failed_result_raises_with_its_message():
    r = W.compute_operating_point(15, 30e3)
    assert not r.ok
    with pytest.raises(EngineTorqueLimitError) as err:
        r.raise_for_status()
    assert str(err.value) == r.message


def test_compute_without_sweep_matches_the_sweep():
    swept, single = W.compute_drawbar(30e3, gear=7), W.compute_drawbar(30e3, gear=7, sweep=False)
    assert single.pulls is None and single.max_pull is None
    assert single.status == swept.status == "ok"
    for f in ("R_f", "R_r", "R_f0", "R_r0", "slip", "stability_pull"):
        assert getattr(single, f) == pytest.approx(getattr(swept, f), rel=1e-9)
    op = W.compute_operating_point(7, 30e3, sweep=False)
    assert op.pulls is None and op.slip == pytest.approx(W.compute_operating_point(7, 30e3).slip)


def test_explain_builds_on_the_status_vocabulary():
    assert W.explain("ok") is None
    assert W.explain("traction") == message("traction")
    assert W.explain("traction", "pull 90 kN") == message("traction") + "; pull 90 kN"
    assert W.explain("resonance", "road lope near 7.1 m/s") == "road lope near 7.1 m/s"


def test_painter_takes_its_tractor():
    t = load_tractor()
    p = W.Painter(t)
    assert p.tractor is t and p.info.get_text() == ""
    assert W.Painter().tractor.wheelbase == pytest.approx(t.wheelbase)


def test_drawing_keeps_every_name():
    from tractorlib import animation, mode_shapes

    for name in drawing.__all__:
        assert getattr(drawing, name) is not None, name
    assert drawing.animate_modes is animation.animate_modes
    assert drawing.draw_mode_shape is mode_shapes.draw_mode_shape
    assert "animate_overturn" in dir(drawing)
    with pytest.raises(AttributeError):
        drawing.no_such_name  # noqa: B018


def test_live_updates_are_coalesced():
    """In a kernel, slider changes only request a frame; a burst leaves no backlog and the
    last frame shows the last input."""
    app = W.APPS["drawbar"][1]()
    app.live = True
    try:
        before = app.frames
        slider = app.controls["drawbar_pull"]
        for v in range(0, 101, 2):  # 51 changes, faster than frames can be drawn
            slider.value = float(v)
        assert app.wait(20.0)
        drawn = app.frames - before
        assert 1 <= drawn < 51, drawn
        assert app.result.drawbar_pull == pytest.approx(100e3)  # the latest value won
        direct = W.compute_drawbar(100e3)
        assert app.result.status == direct.status
    finally:
        app.live = False


# ------------------------------------------------------------------ the rendering pipeline
@pytest.mark.parametrize("name", ["drawbar", "lead"])
def test_text_masks_draw_what_agg_draws(apps, name):
    """The apps' renderer reuses each text's mask: the frame is Agg's own picture to within
    a sub-pixel shift of the text (a few hundred edge pixels of about 200 000), and a
    text drawn again comes from the cache."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from tractorlib.widgets import _render

    app = apps(name)
    app.redraw_full()
    app.update()
    fast = np.asarray(app.canvas.buffer_rgba())[..., :3].astype(int)
    for a in app._dynamic():
        a.set_animated(False)
    try:
        ref = FigureCanvasAgg(app.figure)
        ref.draw()
        plain = np.asarray(ref.buffer_rgba())[..., :3].astype(int)
    finally:
        app.figure.set_canvas(app.canvas)
        app._dynamic()
        app.redraw_full()
        app.update()
    diff = np.abs(fast - plain).max(axis=2)
    assert fast.shape == plain.shape
    assert (diff > 64).mean() < 0.02, (diff > 64).mean()
    key_count = len(_render._TEXT_MASKS._masks)
    app.update()  # the same picture again: every text is a cache hit
    assert len(_render._TEXT_MASKS._masks) == key_count


def test_text_mask_of_a_rotated_and_a_math_text():
    from matplotlib.figure import Figure

    from tractorlib.widgets._render import _Canvas

    fig = Figure(figsize=(3, 2), dpi=72)
    canvas = _Canvas(fig)
    fig.text(0.5, 0.5, "rotated 30", rotation=30)
    fig.text(0.1, 0.1, r"$\alpha_f$ (kN)")
    canvas.draw()
    a = np.asarray(canvas.buffer_rgba())[..., :3]
    assert (a < 128).any()  # ink was drawn


def test_app_set_refuses_what_a_slider_cannot_show(apps):
    app = apps("drawbar")
    for bad in (None, "20", True, [20.0], 1e6, float("nan")):
        with pytest.raises(InputError, match="drawbar_pull"):
            app.set(drawbar_pull=bad)
    with pytest.raises(InputError, match="gear"):
        apps("operating_point").set(gear=7.0)
    app.set(drawbar_pull=20.0)
    assert app.controls["drawbar_pull"].value == 20.0


def test_explain_refuses_unknown_words():
    with pytest.raises(InputError, match="word"):
        W.explain("bogus", "x")
    with pytest.raises(InputError, match="context"):
        W.explain("torque", None)
    assert W.explain("resonance", "near 7 m/s") == "near 7 m/s"


@pytest.mark.parametrize(
    "kw, name",
    [
        (dict(drawbar_pull=None), "drawbar_pull"),
        (dict(drawbar_pull="20"), "drawbar_pull"),
        (dict(drawbar_pull=[1e3, 2e3]), "drawbar_pull"),
        (dict(hitch_height="1.0"), "hitch_height"),
        (dict(hitch_height=[1.0, 1.0]), "hitch_height"),
        (dict(slope=None), "slope"),
        (dict(slope=1.0), "slope"),
        (dict(gear=3.0), "gear"),
        (dict(gear=float("nan")), "gear"),
        (dict(gear=True), "gear"),
        (dict(drawbar_angle=b"1"), "drawbar_angle"),
        (dict(cone_index=[1.75e6, 1.75e6]), "cone_index"),
        (dict(tractor="homework"), "tractor"),
        (dict(sweep="no"), "sweep"),
    ],
)
def test_compute_drawbar_checks_its_inputs(kw, name):
    with pytest.raises(InputError, match=name):
        W.compute_drawbar(**kw)


def test_drawbar_app_and_twin_check_their_inputs():
    with pytest.raises(InputError, match="gear"):
        W.drawbar_app(gear=2.5)
    with pytest.raises(InputError, match="cone_index"):
        W.drawbar_app(cone_index=None)
    with pytest.raises(InputError, match="hitch_heights"):
        W.static_drawbar(hitch_heights=(0.55, "x"))
    with pytest.raises(InputError, match="slopes_deg"):
        W.static_drawbar(slopes_deg=(1e300,))
    with pytest.raises(InputError, match="tractor"):
        W.Painter("abc")
