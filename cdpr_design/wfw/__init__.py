"""The wrench-feasible workspace (WFW): the positions where tensions within their limits
balance every wrench of a required set.

Modules: :mod:`.wrench_set` (the required box, the weight, tension limits),
:mod:`.capacity` (the point test by hyperplane shifting and the capacity margin),
:mod:`.section` (cross-sections: row-wise bisection and adaptive quadrature inside the
exact WCW cross-section), :mod:`.volume` (volume over z).
"""

from .capacity import Feasibility, capacity_margin, feasibility, wrench_feasible, zonotope_margin
from .section import WfwSlice, trace_wfw_slice
from .volume import WfwVolume, wfw_volume
from .wrench_set import DEFAULT_TENSION, WrenchSet, tension_limits, weight

__all__ = ["WrenchSet", "DEFAULT_TENSION", "tension_limits", "weight", "capacity_margin", "wrench_feasible",
           "feasibility", "Feasibility", "zonotope_margin", "trace_wfw_slice", "WfwSlice", "wfw_volume", "WfwVolume"]
