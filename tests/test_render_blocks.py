"""The apps' PNG encoding reuses Pillow's freed image blocks (docs/DECISIONS.md#pil-block-cache)."""

import os
import subprocess
import sys

import pytest

CODE = (
    "import tractorlib.widgets, PIL.Image as I, sys;sys.stdout.write(str(I.core.get_blocks_max()))"
)


def _blocks_after_import(**env):
    full = {k: v for k, v in os.environ.items() if k != "PILLOW_BLOCKS_MAX"}
    full.update(MPLBACKEND="Agg", **env)
    out = subprocess.run(
        [sys.executable, "-c", CODE], env=full, capture_output=True, text=True, check=True
    )
    return int(out.stdout)


def test_widgets_import_keeps_freed_blocks():
    from tractorlib.widgets import _render

    assert _blocks_after_import() == _render.PIL_BLOCKS_KEPT


@pytest.mark.parametrize("value", ["0", "3", "40"])
def test_user_setting_is_left_alone(value):
    assert _blocks_after_import(PILLOW_BLOCKS_MAX=value) == int(value)


def test_larger_setting_in_force_is_kept():
    from PIL import Image

    from tractorlib.widgets import _render

    before = Image.core.get_blocks_max()
    try:
        Image.core.set_blocks_max(64)
        assert _render.keep_freed_blocks(16) == 64
        Image.core.set_blocks_max(2)
        assert _render.keep_freed_blocks(16) == 16
    finally:
        Image.core.set_blocks_max(before)
