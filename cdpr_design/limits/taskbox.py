"""Is a task box free of the limits?  Exact tests for a study's constraint.

A task box ``[xmin, xmax] x [ymin, ymax] x [zmin, zmax]`` (positions of P) at one
orientation is

* **free of interference** when no pair's touching wedge meets it: a linear feasibility
  problem in (alpha, beta) >= 0 per wedge (HiGHS through scipy; ``"everywhere"`` pairs
  always meet it; rays are wedges with one direction);
* **free of collisions** when no forbidden polyhedron ``{p : H p < h}`` meets it: the
  largest slack ``s`` with ``H p + s <= h`` over the box is <= 0 (an LP);
* **within the cable lengths** when every corner is within ``L_max`` of ``a_i`` (a ball
  is convex) and the box's nearest point is at least ``L_min`` from it.

The cable radius is not applied here (the touching set of thick cables is not convex).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..rotation import as_rotation
from .collisions import collision_polyhedra
from .interference import interference_sets
from .lengths import length_limits

__all__ = ["TaskBoxLimits", "task_box_limits"]


@dataclass(frozen=True)
class TaskBoxLimits:
    """Which limits a task box violates (cables numbered from 1).

    Attributes
    ----------
    interference : list
        (i, j) pairs whose cables can meet inside the box
    collisions : list
        (cable, body)
    lengths : list
        Cables whose length range the box leaves
    """

    interference: list  # (i, j) pairs whose cables can meet inside the box
    collisions: list  # (cable, body)
    lengths: list  # cables whose length range the box leaves

    @property
    def free(self) -> bool:
        return not (self.interference or self.collisions or self.lengths)


def _box(task_box) -> np.ndarray:
    b = np.asarray(task_box, dtype=float)
    if b.shape != (6,) or not np.all(np.isfinite(b)) or np.any(b[0::2] > b[1::2]):
        raise InputError(
            "task box: expected (xmin, xmax, ymin, ymax, zmin, zmax) with min <= max, got "
            f"{task_box}"
        )
    return b.reshape(3, 2).T  # (2, 3): min, max


def _wedge_meets(apex, e1, e2, lo, hi) -> bool:
    from scipy.optimize import linprog

    E = np.column_stack([e1, e2])  # apex + E (alpha, beta) in [lo, hi]
    A = np.vstack([E, -E])
    b = np.concatenate([hi - apex, apex - lo])
    res = linprog([0.0, 0.0], A_ub=A, b_ub=b, bounds=[(0, None), (0, None)], method="highs")
    return res.status == 0


def _polyhedron_meets(H, h, lo, hi, tol) -> bool:
    from scipy.optimize import linprog

    # max s subject to H p + s <= h, lo <= p <= hi
    A = np.column_stack([H, np.ones(len(H))])
    res = linprog(
        np.array([0, 0, 0, -1.0]),
        A_ub=A,
        b_ub=h,
        bounds=[(l, u) for l, u in zip(lo, hi)] + [(None, 1.0)],
        method="highs",
    )
    return res.status == 0 and -res.fun > tol


def task_box_limits(
    robot,
    task_box,
    rotation=None,
    *,
    interference: bool = True,
    collisions: bool = True,
    lengths=None,
) -> TaskBoxLimits:
    """The limits a task box violates at ``rotation`` (see the module docstring).

    Parameters
    ----------
    robot : Robot
    task_box : (xmin, xmax, ymin, ymax, zmin, zmax) [m]
    rotation : array_like, shape (3, 3), optional
    lengths : [L_min, L_max] or (m, 2) [m], optional
        Default: the robot file's.

    Returns
    -------
    TaskBoxLimits
    """
    lo, hi = _box(task_box)
    R = as_rotation(np.eye(3) if rotation is None else rotation)
    tol = 1e-12 * robot.length_scale
    pairs = []
    if interference:
        for s in interference_sets(robot, R):
            if s.kind == "everywhere" or any(
                _wedge_meets(a, e1, e2, lo, hi) for a, (e1, e2) in zip(s.apexes, s.edges)
            ):
                pairs.append((s.cables[0] + 1, s.cables[1] + 1))
    hits = []
    if collisions:
        for ph in collision_polyhedra(robot, R):
            if ph.always or _polyhedron_meets(ph.H, ph.h, lo, hi, tol):
                hits.append((ph.cable + 1, ph.body))
    L = length_limits(robot, lengths)
    short = []
    if L is not None:
        a = robot.base - robot.platform @ R.T
        corners = np.array(
            [[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
        )
        for i in range(robot.m):
            far = float(np.linalg.norm(corners - a[i], axis=1).max())
            near = float(np.linalg.norm(np.clip(a[i], lo, hi) - a[i]))
            if far > L[i, 1] or near < L[i, 0]:
                short.append(i + 1)
    return TaskBoxLimits(interference=pairs, collisions=sorted(set(hits)), lengths=short)
