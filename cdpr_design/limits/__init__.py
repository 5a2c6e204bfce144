"""The limits of the workspace beyond wrench closure, exact where geometry allows.

The seed paper names four limits: cable lengths, cable-cable interference, cable-platform
interference and unilateral forces (the WCW).  One module per concept:

* :mod:`.interference`: the positions where two cables touch (planar wedges) and their
  cross-sections (segments); :mod:`.strips`: with a cable radius, the thickened ones.
* :mod:`.collisions`: cables cutting the platform's body or a frame box (polyhedra).
* :mod:`.lengths`: length ranges (spherical shells, annuli; exact circle areas).
* :mod:`.clipping`: segments and convex polygons clipped to a box or a half-plane.
* :mod:`.regions`: connected regions of a cut cross-section, the one holding a home pose.
* :mod:`.section`: a traced cross-section cut by all of them; :mod:`.volume`: over z.
* :mod:`.taskbox`: whether a task box is free of them (exact LPs and ball tests).
"""

from .collisions import collides, collision_polyhedra, forbidden_polygons
from .interference import (
    interference_segments,
    interference_sets,
    interfering_pairs,
    pair_distance,
)
from .lengths import annuli, cable_lengths, length_ok, limited_area
from .section import LimitedSection, limit_section
from .strips import interference_strips
from .taskbox import TaskBoxLimits, task_box_limits

__all__ = [
    "interference_sets",
    "interference_segments",
    "interference_strips",
    "interfering_pairs",
    "pair_distance",
    "collision_polyhedra",
    "forbidden_polygons",
    "collides",
    "annuli",
    "cable_lengths",
    "length_ok",
    "limited_area",
    "limit_section",
    "LimitedSection",
    "task_box_limits",
    "TaskBoxLimits",
]
