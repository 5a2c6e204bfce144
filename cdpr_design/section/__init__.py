"""The exact cross-section tracer: curves, intersections, arcs, loops (the steps of
:mod:`~cdpr_design.section.trace`); the values it returns are in
:mod:`~cdpr_design.section.types`."""

from .trace import default_bounds, default_prune, trace_slice
from .types import Arc, Arrangement, Slice, SliceLoop

__all__ = [
    "trace_slice",
    "default_bounds",
    "default_prune",
    "Slice",
    "SliceLoop",
    "Arc",
    "Arrangement",
]
