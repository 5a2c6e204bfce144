"""Compiled kernels (numba) of the tracer, one module per family:

* :mod:`.signs`: Theorem 1 on the signs of a plane's curve polynomials, point by point
  (:func:`closure_points`), incrementally along lines (:func:`closure_lines`), and with
  the radius of a disc on which the answer holds (:func:`certified_radius`);
* :mod:`.real_roots`: real roots in closed form (:func:`roots`), every curve's on every line
  of the arrangement along lines (:func:`line_roots`), the traced box's test
  (:func:`box_contains`);
* :mod:`.intersect`: the intersections of two curves: resultants' determinants
  (:func:`det`) and Chebyshev roots (:func:`chebyshev_roots`), the Newton polish
  (:func:`polish`);
* :mod:`.clusters`: the split of merge clusters of intersections (:func:`cluster_keys`);
* :mod:`.curves`: the refinement of a line factor (:func:`refine_line`).

Each is the pure-numpy path of the module that calls it, compiled: the same operations
in the same order, which the tests compare.  Every operation is in a fixed order,
without fast-math (no reassociation, no fused multiply-add): the result does not depend
on the machine's vector units.  The kernels come compiled ahead of time when
:mod:`.aot` has built them for these sources (``python -m
cdpr_design.section.kernels.build``, part of the setup): then numba is not even imported.
Otherwise they are compiled on first use and cached on disk (``cache=True``);
:func:`cdpr_design.design.objective.warm_up` compiles them ahead.
"""

from __future__ import annotations

import importlib
import os

from . import aot
from .layout import MONOMIALS, terms

#: ``CDPR_DESIGN_KERNELS``: ``compiled`` (default: ahead of time if built, else numba's
#: just-in-time kernels), ``jit`` (numba's just-in-time kernels) or ``numpy`` (the
#: pure-numpy paths, which the tests compare the kernels against).
MODE = os.environ.get("CDPR_DESIGN_KERNELS", "compiled")

#: Use the kernels unless ``CDPR_DESIGN_KERNELS=numpy``.  The callers read it at each call.
COMPILED = MODE != "numpy"

#: The kernels' modules (numba's just-in-time path), loaded when first named.
_MODULES = ("signs", "real_roots", "intersect", "clusters", "curves")


def _kernels() -> tuple[dict, bool]:
    ahead = aot.load() if MODE != "jit" else None
    if ahead is not None:
        return ahead, True
    found = {}
    for name, (module, _) in aot.EXPORTS.items():
        found[name] = getattr(importlib.import_module(f"{__name__}.{module}"), name)
    return found, False


#: The kernels by name, and whether they are the ahead-of-time compiled ones.
_KERNELS, AHEAD = _kernels()

closure_points = _KERNELS["closure_points"]
closure_lines = _KERNELS["closure_lines"]
certified_radius = _KERNELS["certified_radius"]
refine_line = _KERNELS["refine_line"]
roots = _KERNELS["roots"]
line_roots = _KERNELS["line_roots"]
box_contains = _KERNELS["box_contains"]
chebyshev_roots = _KERNELS["chebyshev_roots"]
det = _KERNELS["det"]
polish = _KERNELS["polish"]
cluster_keys = _KERNELS["cluster_keys"]


def __getattr__(name: str):
    if name in _MODULES:  # the just-in-time modules themselves (the tests read their helpers)
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = [
    "COMPILED",
    "AHEAD",
    "MODE",
    "MONOMIALS",
    "terms",
    "closure_points",
    "closure_lines",
    "certified_radius",
    "refine_line",
    "roots",
    "line_roots",
    "chebyshev_roots",
    "det",
    "cluster_keys",
    "polish",
    "box_contains",
]
