"""Certified task-box inclusion in the wrench-feasible workspace.

The capacity margin s(p) (:mod:`.capacity`) is, wherever it is >= 0, the radius of the
largest ball that can be added to the required wrench box C with the sum still inside the
available wrench zonotope Z(p). Equivalently

    s(p) = min over unit n of  phi_n(p),   phi_n(p) = h_Z(p)(n) - h_C(n),

with the support function h_Z(n) = sum_i [ (n . w_i) (t_min_i + t_max_i) / 2
+ |n . w_i| (t_max_i - t_min_i) / 2 ] of the unit-tension wrenches w_i(p) and h_C(n)
independent of p. For every n and 0 <= t_min_i, ``|phi_n(p) - phi_n(p')| <= sum_i t_max_i
|w_i(p) - w_i(p')|``, so s is Lipschitz on a box with the constant

    K = sum_i t_max_i sqrt(1 + |R b_i|^2 / L^2) / d_i,

where d_i is the distance from the point A_i - R b_i to the box (the cable's length is at
least d_i there, and the unit vector u_i moves by at most |p - p'| / d_i), and L the moment
scale of the margin. A box of half-diagonal rho whose centre c has
``s(c) - K rho > threshold`` therefore holds only wrench-feasible poses. Boxes that this
does not prove are split in eight, down to ``levels`` times; a centre or corner whose
margin is not above the threshold, confirmed by the LP test, is a witness that the box is
not inside.

The bound holds for any geometry (parallel cables, rank-deficient 5-subsets, flat
platforms): it needs no facet normal, only the margin at the centres. It is first order,
so the boxes left near the boundary shrink linearly with the margin's distance to the
threshold.
"""

from __future__ import annotations

import time

import numpy as np

from ..certify.closure import BoxCertificate, as_box
from ..closure.lp import lp_tension_margin
from ..errors import InputError
from ..orientations import orientation_set
from ..rotation import as_rotation_stack
from ..wrench import wrench_matrix
from .capacity import feasibility, margin_inputs
from .wrench_set import WrenchSet

__all__ = ["box_in_wfw", "LEVELS", "MAX_BOXES", "lipschitz_constants"]

#: Default subdivision levels (each halves the sides of the boxes left).
LEVELS = 8
#: Boxes examined per orientation before the answer is left undecided.
MAX_BOXES = 250_000
#: Rounding allowance on the margin at a centre, relative to the sum of the tension limits.
_ROUNDING = 1e-12


def lipschitz_constants(lo, hi, anchors, weights) -> np.ndarray:
    """The Lipschitz constant K [N/m] of the capacity margin on each box [lo, hi].

    Parameters
    ----------
    lo, hi : ndarray, shape (k, 3) [m]
        The boxes' corners.
    anchors : ndarray, shape (m, 3) [m]
        The points A_i - R b_i (base anchor minus the rotated attachment).
    weights : ndarray, shape (m,) [N]
        t_max_i sqrt(1 + |R b_i|^2 / L^2).

    Returns
    -------
    ndarray, shape (k,)
        ``inf`` for a box that holds some point A_i - R b_i (a cable of length zero).
    """
    gap = np.maximum(0.0, np.maximum(lo[:, None, :] - anchors, anchors - hi[:, None, :]))
    distance = np.linalg.norm(gap, axis=2)
    with np.errstate(divide="ignore"):
        return (weights / distance).sum(axis=1)


def _split(lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The eight half-size children (8k, 3) of each box [lo, hi] (k, 3)."""
    mid = (lo + hi) / 2
    bits = ((np.arange(8)[:, None] >> np.arange(3)) & 1).astype(bool)  # (8, 3)
    child_lo = np.where(bits[None], mid[:, None], lo[:, None]).reshape(-1, 3)
    child_hi = np.where(bits[None], hi[:, None], mid[:, None]).reshape(-1, 3)
    return child_lo, child_hi


def _as_boxes(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Boxes (k, 6) as (xmin, xmax, ymin, ymax, zmin, zmax)."""
    return np.stack([lo, hi], axis=2).reshape(-1, 6)


class _Margin:
    """The capacity margin of one robot, wrench set and orientation, with its LP check."""

    def __init__(self, robot, R, wrench_set, tension, mass, gravity, moment_scale):
        self.robot, self.R = robot, R
        self.options = dict(tension=tension, mass=mass, gravity=gravity, moment_scale=moment_scale)
        self.wrench_set = wrench_set
        t_min, t_max, centre, half, L = margin_inputs(
            robot, wrench_set, tension, mass, gravity, moment_scale
        )
        self.t_min, self.t_max, self.centre, self.half, self.L = t_min, t_max, centre, half, L
        rb = robot.platform @ R.T
        self.anchors = robot.base - rb
        self.weights = t_max * np.sqrt(1.0 + np.sum(rb**2, axis=1) / L**2)
        self.slack = _ROUNDING * (t_max.sum() + np.abs(centre).sum() + half.sum())

    def __call__(self, points: np.ndarray):
        f = feasibility(self.robot, points, self.R, self.wrench_set, **self.options)
        return f.margin, f.threshold

    def confirmed_outside(self, points: np.ndarray, margin: np.ndarray, threshold: float):
        """Index of the first point whose margin is not above the threshold and whose LP
        tension slack is not positive (the LP shares no code with the margin)."""
        for k in np.flatnonzero(~(margin > threshold)):
            W = wrench_matrix(self.robot, points[k], self.R, moment_scale=self.L)
            signs = ((np.arange(64)[:, None] >> np.arange(6)) & 1) * 2 - 1
            vertices = self.centre + signs * self.half
            reference = lp_tension_margin(W, self.t_min, self.t_max, vertices)[0]
            if reference <= 1e-6 * float((self.t_max - self.t_min).max()):
                return int(k)
        return None


def _certify_one(margin: _Margin, box: np.ndarray, levels: int, max_boxes: int):
    """(status, witness, undecided boxes, boxes examined, deepest level) at one orientation."""
    lo, hi = box[0::2][None].copy(), box[1::2][None].copy()
    corners = np.array(
        [[a, b, c] for a in box[0:2] for b in box[2:4] for c in box[4:6]]
    )  # the corners, probed once
    values, threshold = margin(corners)
    k = margin.confirmed_outside(corners, values, threshold)
    if k is not None:
        return "outside", corners[k], np.empty((0, 6)), 0, 0
    examined = 0
    for depth in range(levels + 1):
        centres = (lo + hi) / 2
        values, threshold = margin(centres)
        examined += len(centres)
        k = margin.confirmed_outside(centres, values, threshold)
        if k is not None:
            return "outside", centres[k], np.empty((0, 6)), examined, depth
        rho = np.linalg.norm(hi - lo, axis=1) / 2
        K = lipschitz_constants(lo, hi, margin.anchors, margin.weights)
        with np.errstate(invalid="ignore"):  # inf * 0 for a point box on an anchor
            proven = values - K * rho > threshold + margin.slack
        lo, hi = lo[~proven], hi[~proven]
        if not len(lo):
            return "inside", None, np.empty((0, 6)), examined, depth
        if depth == levels or examined + 8 * len(lo) > max_boxes:
            return "undecided", None, _as_boxes(lo, hi), examined, depth
        lo, hi = _split(lo, hi)
    raise AssertionError("unreachable")


def box_in_wfw(
    robot,
    box,
    rotations=None,
    wrench_set: WrenchSet | None = None,
    *,
    levels: int = LEVELS,
    max_boxes: int = MAX_BOXES,
    tension=None,
    mass: float | None = None,
    gravity: float | None = None,
    moment_scale: float | None = None,
) -> BoxCertificate:
    """Prove that a task box lies in the wrench-feasible workspace, or that it does not.

    Parameters
    ----------
    robot : Robot
    box : array_like, shape (6,) [m]
        (xmin, xmax, ymin, ymax, zmin, zmax), inside the robot's
        :func:`~cdpr_design.certify.closure.reach`.
    rotations : array_like, shape (3, 3) or (n, 3, 3), or str, optional
        The orientation, or an orientation set (the box must be inside at every one; a
        spec such as ``"tilt:10"`` or an orientation file); identity by default.
    wrench_set : WrenchSet, optional
        Required external wrenches (none by default; the weight counts when the robot or
        ``mass`` gives one).
    levels : int
        Subdivision levels (each halves the sides of the boxes left).
    max_boxes : int
        Boxes examined per orientation before the answer is left undecided.
    tension, mass, gravity, moment_scale
        As for :func:`~cdpr_design.wfw.feasibility`.

    Returns
    -------
    BoxCertificate
        ``inside``: every pose of the box is wrench-feasible (capacity margin above the point
        test's threshold) at every orientation; ``outside`` with a witness pose whose
        margin is not, confirmed by the LP; or ``undecided`` with the boxes left.

    Examples
    --------
    >>> from cdpr_design import library
    >>> from cdpr_design.wfw import WrenchSet, box_in_wfw
    >>> robot = library.load("IPAnema 2")
    >>> ws = WrenchSet(force=[[-50, 50]] * 3, moment=[[-5, 5]] * 3, mass=10.0)
    >>> box_in_wfw(robot, [-0.5, 0.5, -0.4, 0.4, 2.0, 2.75], None, ws).status
    'inside'
    >>> box_in_wfw(robot, [-3.3, 3.3, -0.4, 0.4, 2.0, 2.75], None, ws).status
    'outside'
    """
    t0 = time.perf_counter()
    b = as_box(box, robot)
    if isinstance(levels, bool) or int(levels) != levels or levels < 0:
        raise InputError(f"levels must be an integer >= 0, got {levels}")
    Rs = orientation_set(rotations) if isinstance(rotations, str) else as_rotation_stack(rotations)
    examined, depth, undecided = 0, 0, []
    for k, R in enumerate(Rs):
        margin = _Margin(robot, R, wrench_set, tension, mass, gravity, moment_scale)
        status, witness, left, n, d = _certify_one(margin, b, int(levels), int(max_boxes))
        examined, depth = examined + n, max(depth, d)
        if status == "outside":
            seconds = time.perf_counter() - t0
            return BoxCertificate(
                "outside", b, witness, k, boxes=examined, levels=depth, seconds=seconds
            )
        if status == "undecided":
            undecided.append(left)
    status = "undecided" if undecided else "inside"
    left = np.unique(np.vstack(undecided), axis=0) if undecided else np.empty((0, 6))
    return BoxCertificate(
        status, b, undecided=left, boxes=examined, levels=depth, seconds=time.perf_counter() - t0
    )
