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

from importlib import import_module

#: Where each public name lives.  The names load on first use (PEP 562): importing a light
#: submodule (:mod:`.wrench_set`, :mod:`.types`) loads none of the numba kernels.
_HOMES = {
    "WrenchSet": "wrench_set",
    "DEFAULT_TENSION": "wrench_set",
    "tension_limits": "wrench_set",
    "weight": "wrench_set",
    "capacity_margin": "capacity",
    "wrench_feasible": "capacity",
    "feasibility": "capacity",
    "Feasibility": "capacity",
    "zonotope_margin": "capacity",
    "trace_wfw_slice": "section",
    "WfwSlice": "types",
    "wfw_volume": "volume",
    "WfwVolume": "types",
    "WfwArc": "types",
    "WfwLoop": "types",
    "box_in_wfw": "certificate",
}

__all__ = list(_HOMES)


def __getattr__(name: str):
    home = _HOMES.get(name)
    if home is None:
        try:  # a submodule: cdpr_design.wfw.area ...
            return import_module(f"{__name__}.{name}")
        except ModuleNotFoundError as exc:
            if exc.name != f"{__name__}.{name}":
                raise
            raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None
    value = getattr(import_module(f"{__name__}.{home}"), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))
