"""The wrench-feasible workspace (WFW): the positions where tensions within their limits
balance every wrench of a required set.

Modules: :mod:`.wrench_set` (the required box, the weight, tension limits),
:mod:`.capacity` (the point test by hyperplane shifting and the capacity margin),
:mod:`.terms` (the margin's facet terms and their gradients), :mod:`.follow`
(continuation along a term), :mod:`.area` (Green's theorem on the pieces),
:mod:`~cdpr_design.wfw.trace` (exact cross-sections: loops of arcs), :mod:`.section`
(cross-sections, exact by default, row-wise as the reference), :mod:`.evaluate` (the volume
on exact cross-sections), :mod:`.volume` (volume over z), :mod:`.certificate` (task boxes
proven inside), :mod:`~cdpr_design.wfw.types` (the values returned).
"""

from .capacity import Feasibility, capacity_margin, feasibility, wrench_feasible, zonotope_margin
from .certificate import box_in_wfw
from .section import trace_wfw_slice
from .types import WfwArc, WfwLoop, WfwSlice, WfwVolume
from .volume import wfw_volume
from .wrench_set import DEFAULT_TENSION, WrenchSet, tension_limits, weight

__all__ = [
    "WrenchSet",
    "DEFAULT_TENSION",
    "tension_limits",
    "weight",
    "capacity_margin",
    "wrench_feasible",
    "feasibility",
    "Feasibility",
    "zonotope_margin",
    "trace_wfw_slice",
    "WfwSlice",
    "wfw_volume",
    "WfwVolume",
    "WfwArc",
    "WfwLoop",
    "box_in_wfw",
]
