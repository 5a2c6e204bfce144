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
on the machine's vector units.  The kernels are compiled on first use and cached on disk
(``cache=True``); :func:`cdpr_design.design.objective.warm_up` compiles them ahead.
"""

from __future__ import annotations

import os

from .clusters import cluster_keys
from .curves import refine_line
from .intersect import chebyshev_roots, det, polish
from .real_roots import box_contains, line_roots, roots
from .signs import MONOMIALS, certified_radius, closure_lines, closure_points, terms

#: Use these kernels unless ``CDPR_DESIGN_KERNELS=numpy``: then the pure-numpy paths,
#: which the tests compare the kernels against.  The callers read it at each call.
COMPILED = os.environ.get("CDPR_DESIGN_KERNELS", "compiled") != "numpy"

__all__ = [
    "COMPILED",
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
