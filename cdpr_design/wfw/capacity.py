"""The wrench-feasibility point test by hyperplane shifting, and the capacity margin.

At a pose, the wrenches the cables can produce with tensions ``t_min <= t <= t_max``
form the *available wrench set*, the zonotope ``Z = {W t}`` (generators ``(t_max_i -
t_min_i) w_i``, centre ``W (t_min + t_max) / 2``).  Its facets are parallel to
hyperplanes spanned by five linearly independent columns of W (Bouchard, Gosselin &
Moore 2010; Gouttefarde, Lamaury, Reichert & Bruckmann, IEEE T-RO 2015): for the unit
normal ``n_S`` of the 5-subset S the two facets lie at the support values

    h_Z(±n_S) = ±n_S · W c + sum_i |n_S · w_i| (t_max_i - t_min_i) / 2.

The required box ``C`` (centre ``q``, half-widths ``h``, see
:mod:`.wrench_set`) lies in Z iff every vertex lies in every facet's half-space, and
the **capacity margin** is

    s = min_S [ sum_i |n_S · w_i| Δt_i / 2  -  sum_k |n_S,k| h_k  -  |n_S · (W c - q)| ],

the smallest distance from the box's vertices to the facets' planes (negative when a
vertex lies beyond one).  Inside, ``s`` is the radius of the largest ball that can be
added to every required wrench: a continuous figure in newtons.

Degenerate subsets.  A 5-subset whose columns are (nearly) linearly dependent, e.g. two
parallel cables, spans no hyperplane: its normal is undefined and it is skipped when its
5-volume (the product of the QR diagonal, columns of unit length) is below
``rank_tol``.  Any unit vector n gives a valid half-space ``n · x <= h_Z(n)`` that
contains Z, so an inaccurate normal never declares a feasible pose infeasible; and
every facet of Z is orthogonal to five independent generators, so skipping dependent
subsets loses no facet.  When W has rank < 6, some kept normal is orthogonal to every
column and the margin is ``<= 0``: no box with interior fits a flat zonotope.  With no
5-subset of rank 5 the margin is ``-inf``.

Units and scaling.  Moments are divided by ``moment_scale`` [m] (default the
platform scale, :attr:`~cdpr_design.robot.Robot.platform_scale`) before distances are
taken, so the margin is in newtons with a moment of ``M`` N m counting as a force of
``M / moment_scale``.  The sign of the margin does not depend on that scale.

Decision: a pose is wrench-feasible when ``s > tol * t_scale`` with ``t_scale = max
t_max`` (``tol`` default :data:`DEFAULT_TOL`): the boundary of the WFW is open, and where
the required set touches Z without entering (zero required wrench, ``t_min = 0``,
outside the WCW) the margin is zero up to rounding.

numpy only: all poses and all 5-subsets at once (batched Householder QR).
"""

from __future__ import annotations

from functools import lru_cache
from itertools import combinations
from typing import NamedTuple

import numpy as np

from ..errors import InputError
from ..rotation import as_rotation
from ..wrench import as_positions, wrench_matrix
from . import kernels
from .wrench_set import WrenchSet, tension_limits

__all__ = [
    "capacity_margin",
    "wrench_feasible",
    "zonotope_margin",
    "Feasibility",
    "feasibility",
    "DEFAULT_TOL",
    "DEFAULT_RANK_TOL",
    "margin_inputs",
]

#: Relative decision tolerance: feasible iff margin > DEFAULT_TOL * max(t_max).
DEFAULT_TOL = 1e-9
#: 5-subsets of unit columns whose 5-volume is below this span no hyperplane.
DEFAULT_RANK_TOL = 1e-10
#: Upper bound on (poses x subsets) per batch (memory: ~100 floats each).
_BATCH = 1 << 15


@lru_cache(maxsize=None)
def _five(m: int) -> np.ndarray:
    five = np.array(list(combinations(range(m), 5)), dtype=np.intp)
    five.setflags(write=False)
    return five


def zonotope_margin(
    W, t_min, t_max, centre, half, rank_tol: float = DEFAULT_RANK_TOL, compiled: bool | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Capacity margins of a stack of wrench matrices (hyperplane shifting; module docstring).

    Parameters
    ----------
    W : array_like, shape (n, 6, m)
        Wrench matrices (columns: wrench of a unit tension; any row scaling, the same
        as the one of ``centre`` and ``half``).
    t_min, t_max : array_like, shape (m,) [N]
    centre : array_like, shape (6,) or (n, 6)
        Centre of the box of wrenches the cables must produce.
    half : array_like, shape (6,), >= 0
        Half-widths of that box.
    rank_tol : float
        5-volume below which a 5-subset of unit columns is skipped.
    compiled : bool, optional
        Use the numba kernel (:mod:`.kernels`); default: unless ``CDPR_DESIGN_KERNELS=numpy``.

    Returns
    -------
    margin : ndarray, shape (n,)
        Capacity margin (in the units of W t); ``-inf`` without a 5-subset of rank 5.
    subset : ndarray of int, shape (n,)
        Index (into ``itertools.combinations(range(m), 5)``) of the binding 5-subset, -1 if none.
    """
    W = np.asarray(W, dtype=float)
    if W.ndim != 3 or W.shape[1] != 6:
        raise InputError(f"Expected wrench matrices of shape (n, 6, m), got {W.shape}")
    n, _, m = W.shape
    t_min, t_max = np.asarray(t_min, dtype=float), np.asarray(t_max, dtype=float)
    q = np.broadcast_to(np.asarray(centre, dtype=float), (n, 6))
    h = np.asarray(half, dtype=float)
    five = _five(m)
    mid, spread = (t_min + t_max) / 2, (t_max - t_min) / 2
    margin = np.full(n, -np.inf)
    subset = np.full(n, -1, dtype=np.intp)
    if m < 5 or n == 0:
        return margin, subset

    if kernels.COMPILED if compiled is None else compiled:
        kernels.margins(
            np.ascontiguousarray(W),
            five,
            mid,
            spread,
            np.ascontiguousarray(q),
            h,
            float(rank_tol),
            margin,
            subset,
        )
        return margin, subset
    step = max(1, _BATCH // len(five))
    for start in range(0, n, step):
        sl = slice(start, min(n, start + step))
        Wc = np.ascontiguousarray(W[sl])
        norms = np.linalg.norm(Wc, axis=1)  # (k, m)
        sub = np.swapaxes(Wc[:, :, five], 1, 2)  # (k, C, 6, 5)
        Q, R = np.linalg.qr(sub, mode="complete")
        normal = Q[..., :, 5]  # (k, C, 6): orthogonal to the five columns, unit length
        diag = np.abs(np.diagonal(R[..., :5, :], axis1=-2, axis2=-1))  # (k, C, 5)
        colnorm = norms[:, five]  # (k, C, 5)
        with np.errstate(divide="ignore", invalid="ignore"):
            volume = np.prod(np.where(colnorm > 0, diag / colnorm, 0.0), axis=-1)
        proj = np.einsum("kcj,kjm->kcm", normal, Wc)  # n_S · w_i
        reach = np.abs(proj) @ spread - np.abs(normal) @ h  # (k, C)
        offset = np.abs(proj @ mid - np.einsum("kcj,kj->kc", normal, q[sl]))
        s = np.where(volume > rank_tol, reach - offset, np.inf)
        best = np.argmin(s, axis=1)
        value = np.take_along_axis(s, best[:, None], axis=1)[:, 0]
        ok = np.isfinite(value)
        margin[sl] = np.where(ok, value, -np.inf)
        subset[sl] = np.where(ok, best, -1)
    return margin, subset


class Feasibility(NamedTuple):
    """The point test's result for n poses."""

    feasible: np.ndarray  # (n,) bool
    margin: np.ndarray  # (n,) capacity margin [N] (moments divided by moment_scale)
    subset: np.ndarray  # (n,) binding 5-subset: (n, 5) 1-based cable numbers, 0 where none
    moment_scale: float  # [m]
    threshold: float  # [N]: feasible iff margin > threshold


def margin_inputs(robot, wrench_set, tension, mass, gravity, moment_scale):
    """What the capacity margin of ``robot`` needs from its arguments (see :func:`feasibility`),
    validated: tension limits ``t_min``, ``t_max`` (m,) [N], the centre and half-widths (6,)
    of the required wrench box with its moments divided by the moment scale, and that scale
    ``L`` [m] (default: the platform's)."""
    ws = wrench_set if wrench_set is not None else WrenchSet()
    if not isinstance(ws, WrenchSet):
        raise InputError(f"wrench_set must be a WrenchSet, got {type(ws).__name__}")
    t_min, t_max = tension_limits(robot, ws, tension)
    L = float(robot.platform_scale if moment_scale is None else moment_scale)
    if not (np.isfinite(L) and L > 0):
        raise InputError(f"moment_scale must be a finite length > 0 [m], got {moment_scale}")
    centre, half = ws.cable_box(robot, mass, gravity)
    scale = np.array([1, 1, 1, 1 / L, 1 / L, 1 / L])
    return t_min, t_max, centre * scale, half * scale, L


def feasibility(
    robot,
    positions,
    rotation=None,
    wrench_set: WrenchSet | None = None,
    *,
    tension=None,
    mass: float | None = None,
    gravity: float | None = None,
    moment_scale: float | None = None,
    tol: float = DEFAULT_TOL,
    rank_tol: float = DEFAULT_RANK_TOL,
) -> Feasibility:
    """Wrench feasibility, capacity margin and binding 5-subset at ``positions``.

    Parameters
    ----------
    robot : Robot
    positions : array_like, shape (n, 3) or (3,) [m]
    rotation : array_like, shape (3, 3), optional
    wrench_set : WrenchSet, optional
        Required external wrenches (default: none; the weight still counts).
    tension : array_like, shape (m, 2) or (2,) [N], optional
        Tension limits overriding the robot's (see :func:`~.wrench_set.tension_limits`).
    mass, gravity : float, optional [kg], [m/s^2]
        Override the robot's (see :func:`~.wrench_set.weight`).
    moment_scale : float, optional [m]
        Moments count as forces at this lever arm in the margin (default: the platform scale).
    tol, rank_tol : float
        See the module docstring.
    """
    p = as_positions(positions)
    R = as_rotation(rotation)
    t_min, t_max, centre, half, L = margin_inputs(
        robot, wrench_set, tension, mass, gravity, moment_scale
    )
    W = wrench_matrix(robot, p, R, moment_scale=L)
    margin, best = zonotope_margin(W, t_min, t_max, centre, half, rank_tol)
    threshold = tol * float(max(t_max.max(), 1e-300))
    five = _five(robot.m)
    sets = np.where(best[:, None] >= 0, five[np.maximum(best, 0)] + 1, 0)
    return Feasibility(margin > threshold, margin, sets, L, threshold)


def capacity_margin(
    robot, positions, rotation=None, wrench_set: WrenchSet | None = None, **kwargs
) -> np.ndarray:
    """Capacity margin [N], shape (n,): > 0 inside the
    wrench-feasible workspace (see :func:`feasibility`)."""
    return feasibility(robot, positions, rotation, wrench_set, **kwargs).margin


def wrench_feasible(
    robot, positions, rotation=None, wrench_set: WrenchSet | None = None, **kwargs
) -> np.ndarray:
    """Whether each position is wrench-feasible, shape (n,) bool (see :func:`feasibility`)."""
    return feasibility(robot, positions, rotation, wrench_set, **kwargs).feasible
