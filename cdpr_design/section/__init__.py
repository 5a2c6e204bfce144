"""The exact cross-section tracer: curves, intersections, arcs, loops (the steps of
:mod:`.trace`); the values it returns are in :mod:`.types`."""

from .trace import default_bounds, default_prune, trace_slice
from .types import Arc, Arrangement, Slice, SliceLoop

__all__ = ["trace_slice", "default_bounds", "default_prune", "Slice", "SliceLoop", "Arc", "Arrangement"]
