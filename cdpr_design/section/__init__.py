"""The exact cross-section tracer (GUIDE §4): curves, intersections, arcs, loops."""

from .trace import Arc, Arrangement, Slice, SliceLoop, default_bounds, default_prune, trace_slice

__all__ = ["trace_slice", "default_bounds", "default_prune", "Slice", "SliceLoop", "Arc", "Arrangement"]
