"""The 14-01 symbols figure: the geometry it draws is the tractor's own."""

from __future__ import annotations

import math

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import tractorlib as tl  # noqa: E402
from tractorlib.errors import InputError  # noqa: E402
from tractorlib.plotting.symbols import symbols_figure  # noqa: E402


@pytest.fixture
def drawn():
    t = tl.load_tractor()
    _, ax = plt.subplots()
    labels = symbols_figure(t, ax=ax)
    yield t, ax, labels
    plt.close("all")


def _segment(ax, colour):
    (line,) = [ln for ln in ax.lines if ln.get_color() == colour and len(ln.get_xdata()) == 2]
    return np.column_stack([line.get_xdata(), line.get_ydata()])


def test_lengths_and_points_are_the_tractors(drawn):
    t, ax, labels = drawn
    h1, h2, h3 = _segment(ax, "C0"), _segment(ax, "C1"), _segment(ax, "C2")
    # rear-axle centre at (0, r_r); CG at (l, r_r + h); front axle a wheelbase ahead
    assert np.allclose(h1[0], [0.0, t.r_r])
    assert np.allclose(h1[1], [t.cg_ahead, t.r_r + t.cg_height])
    assert math.isclose(np.hypot(*(h1[1] - h1[0])), t.h1t)
    assert math.isclose(np.hypot(*(h2[1] - h2[0])), t.h2t)
    assert math.isclose(h2[1][0], t.wheelbase)
    assert np.allclose(h3[1], [-t.hitch.behind, t.r_r - t.hitch.below])
    assert math.isclose(math.atan2(*(h1[1] - h1[0])[::-1]), t.theta1t)
    assert sorted(labels) == ["CG", "h1t", "h2t", "h3", "phi3", "theta1t", "theta2t"]


def test_a_raised_hitch_moves_only_h3():
    t = tl.load_tractor()
    _, ax = plt.subplots()
    symbols_figure(t.with_hitch("raised"), ax=ax)
    h3 = _segment(ax, "C2")
    assert np.allclose(h3[1], [-0.907, t.r_r - t.with_hitch("raised").hitch.below])
    plt.close("all")


def test_bad_input_names_the_parameter():
    with pytest.raises(InputError, match="tractor"):
        symbols_figure("tractor")
    with pytest.raises(InputError, match="ax"):
        symbols_figure(tl.load_tractor(), ax=3)
