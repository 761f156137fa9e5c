"""The drawing module :mod:`tractorlib.drawing.mode_shapes`, importable under its earlier name.

Re-exported by name (``X as X``) and without ``__all__``, so the API page documents each
function once, in the module that defines it.
"""

# re-exported by name, see above
from .drawing.mode_shapes import draw_mode_shape as draw_mode_shape
from .drawing.mode_shapes import mode_shapes_figure as mode_shapes_figure
