"""The drawing module :mod:`tractorlib.drawing.plan_view`, importable under its earlier name.

Re-exported by name (``X as X``) and without ``__all__``, so the API page documents each
function once, in the module that defines it.
"""

# re-exported by name, see above
from .drawing.plan_view import plan_view_tipping as plan_view_tipping
