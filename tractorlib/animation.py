"""The drawing module :mod:`tractorlib.drawing.animation`, importable under its earlier name.

Re-exported by name (``X as X``) and without ``__all__``, so the API page documents each
function once, in the module that defines it.
"""

# re-exported by name, see above
from .drawing.animation import animate_modes as animate_modes
from .drawing.animation import animate_overturn as animate_overturn
