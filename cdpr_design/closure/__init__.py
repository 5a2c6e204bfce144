"""Wrench-closure tests and the closure margin.

A pose is in the wrench-closure workspace (WCW) when rank W = 6 and a strictly positive
tension vector t balances: ``W t = 0``, i.e. the m columns of the wrench matrix
positively span R^6.  Three independent implementations of that test, which must agree
away from the boundary:

* :mod:`.nullspace` — fast, batched, numpy only (the default);
* :mod:`.lp` — the LP reference through cvxpy and Clarabel, which also gives the
  continuous closure margin (imported lazily: cvxpy is heavy);
* :mod:`.hyperplane` — the seed paper's Theorem 1, a combinatorial check.
"""

from __future__ import annotations

import numpy as np

from ..rotation import as_rotation
from ..wrench import as_positions, wrench_matrix
from .hyperplane import hyperplane_closure
from .nullspace import DEFAULT_RANK_TOL, DEFAULT_TOL, nullspace_closure

__all__ = ["wrench_closure", "closure_margin", "METHODS", "DEFAULT_TOL", "DEFAULT_RANK_TOL"]

METHODS = ("nullspace", "lp", "hyperplane")
_CHUNK = 16384


def _scaled_wrench(robot, positions, rotation):
    """W with moment rows divided by the platform scale: same null space, better conditioning."""
    return wrench_matrix(robot, positions, rotation, moment_scale=robot.platform_scale)


def wrench_closure(
    robot, positions, rotation=None, *, method: str = "nullspace", tol: float = DEFAULT_TOL
) -> np.ndarray:
    """Whether each position is in the wrench-closure workspace at ``rotation``.

    Parameters
    ----------
    robot : Robot
    positions : array_like, shape (n, 3) or (3,) [m]
    rotation : array_like, shape (3, 3), optional
        Platform orientation (identity by default).
    method : {"nullspace", "lp", "hyperplane"}
        ``"nullspace"`` is the fast exact test; the others are independent references.
    tol : float
        Dimensionless decision tolerance of the chosen test (see its module).

    Returns
    -------
    inside : ndarray of bool, shape (n,)

    Examples
    --------
    >>> from cdpr_design import library, rpy, wrench_closure
    >>> robot = library.load("IPAnema 2")
    >>> wrench_closure(robot, [[0.0, 0.0, 3.0], [3.9, 2.9, 3.0]], rpy(0, 0, 10))
    array([ True, False])

    The LP reference gives the same answers:

    >>> wrench_closure(robot, [[0.0, 0.0, 3.0], [3.9, 2.9, 3.0]], rpy(0, 0, 10), method="lp")
    array([ True, False])
    """
    p = as_positions(positions)
    R = as_rotation(rotation)
    if method == "nullspace":
        out = np.empty(len(p), dtype=bool)
        for start in range(0, len(p), _CHUNK):
            sl = slice(start, start + _CHUNK)
            out[sl] = nullspace_closure(_scaled_wrench(robot, p[sl], R), tol=tol)
        return out
    if method == "lp":
        from .lp import lp_margin

        return lp_margin(_scaled_wrench(robot, p, R)) > tol
    if method == "hyperplane":
        return hyperplane_closure(_scaled_wrench(robot, p, R), tol=tol)
    raise ValueError(f"method must be one of {METHODS}, got {method!r}")


def closure_margin(robot, positions, rotation=None) -> np.ndarray:
    """Continuous closure margin (the LP form, :mod:`.lp`), shape (n,).

    ``m * s*`` where ``s* = max s`` subject to ``W t = 0``, ``t_i >= s``,
    ``sum t = 1``, with W's columns normalised to unit length after dividing the
    moment rows by the platform scale.  It is 1 when all cables can pull equally,
    positive exactly inside the WCW, and 0 (or negative) outside; a rank-deficient W
    gives at most 0.

    Examples
    --------
    >>> from cdpr_design import closure_margin, library, rpy
    >>> robot = library.load("IPAnema 2")
    >>> closure_margin(robot, [[0.0, 0.0, 3.0], [3.9, 2.9, 3.0]], rpy(0, 0, 10)).round(3)
    array([ 0.687, -1.031])
    """
    from .lp import lp_margin

    p = as_positions(positions)
    return lp_margin(_scaled_wrench(robot, p, as_rotation(rotation)))
