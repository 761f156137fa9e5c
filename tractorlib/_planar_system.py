"""What the integrator and a simulated run need of a planar model: the interface, a leaf.

:class:`~tractorlib.planar.PlanarModel` builds on :mod:`tractorlib.integration` (its
``simulate`` calls :func:`~tractorlib.integration.integrate`), which builds on
:mod:`tractorlib.simulation` (a run's result). Both of those check that they were given a
planar model; they check against :class:`PlanarSystem`, defined here below all three, so
every import points down (planar -> integration -> simulation -> this module).
:class:`~tractorlib.planar.PlanarModel` is the one implementation; the checks still say
"a PlanarModel".

Attributes every implementation sets: ``nu`` (number of velocity states; the state has
``4 + nu`` entries), ``clutch`` (bool, engaged; the integrator opens it and restores it),
``mode`` (``"free"``, ``"ride"`` or ``"post"``), and for the frames of a run ``front_pt``,
``hitch_pt``, ``a_c``, ``b_c`` and ``ground``.

Examples
--------
>>> from tractorlib import load_tractor
>>> from tractorlib.planar import PlanarModel
>>> isinstance(PlanarModel(load_tractor()), PlanarSystem)
True
"""

from __future__ import annotations

from abc import ABC, abstractmethod

__all__ = ["PlanarSystem"]


class PlanarSystem(ABC):
    """The methods :func:`~tractorlib.integration.integrate` and
    :meth:`~tractorlib.simulation.Simulation.from_states` call (see the module notes)."""

    __slots__ = ()

    @abstractmethod
    def static_state(self, speed=0.0):
        """The state (shape ``(4 + nu,)``) at the static attitude, moving at ``speed``."""

    @abstractmethod
    def overturn_angle(self):
        """Pitch (rad) at which the run stops as ``"overturn"``."""

    @abstractmethod
    def _rhs(self, t, y):
        """Time derivative of the state ``y`` at time ``t`` (s), unchecked."""

    @abstractmethod
    def _eval(self, t, yl, full):
        """Generalised forces and mass-matrix entries at ``(t, yl)``; with ``full`` also the
        dict of channel values (the keys of :data:`tractorlib.simulation.CHANNELS`)."""

    @abstractmethod
    def _qdot(self, y):
        """The generalised velocities (4) of the state ``y``."""

    @abstractmethod
    def _bottoming(self, y):
        """Largest per-tyre deflection minus section height (m): >= 0 stops the run."""

    @abstractmethod
    def _bottomed_axle(self, y):
        """``"front"`` or ``"rear"``: the axle whose tyres reached their section height."""
