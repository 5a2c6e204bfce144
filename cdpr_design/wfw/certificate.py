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
does not prove are halved along their long sides, down to ``levels`` times; a centre or corner
whose margin is not above the threshold, confirmed by the LP test, is a witness that the box is
not inside.

Over a continuous range of orientations Rot(e, theta) R, theta in [theta_c - h, theta_c + h],
the attachment R b_i moves by at most |b_i| h as well: the cable vector by rho + |b_i| h,
its unit vector by (rho + |b_i| h) / d_i (d_i now the distance less |b_i| h), the moment
row by |b_i| (h + |u_i(p') - u_i(c)|) / L, and the same sum bounds the margin's fall on a
box of (position, theta).

The bound holds for any geometry (parallel cables, rank-deficient 5-subsets, flat
platforms): it needs no facet normal, only the margin at the centres. It is first order,
so the boxes left near the boundary shrink linearly with the margin's distance to the
threshold.
"""

from __future__ import annotations

import time

import numpy as np

from ..certify.closure import BoxCertificate, as_box, as_tilt_range
from ..closure.lp import lp_tension_margin
from ..errors import InputError
from ..orientations import orientation_set
from ..rotation import as_rotation_stack
from ..wrench import wrench_matrix
from .capacity import DEFAULT_TOL, margin_inputs, zonotope_margin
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
    anchors : ndarray, shape (m, 3) or (k, m, 3) [m]
        The points A_i - R b_i (base anchor minus the rotated attachment), per box or for all.
    weights : ndarray, shape (m,) [N]
        t_max_i sqrt(1 + |R b_i|^2 / L^2).

    Returns
    -------
    ndarray, shape (k,)
        ``inf`` for a box that holds some point A_i - R b_i (a cable of length zero).
    """
    return (weights / _distances(lo, hi, anchors)).sum(axis=1)


def _distances(lo, hi, anchors) -> np.ndarray:
    """Distances (k, m) [m] from the points ``anchors`` ((m, 3) or (k, m, 3)) to the boxes."""
    gap = np.maximum(0.0, np.maximum(lo[:, None, :] - anchors, anchors - hi[:, None, :]))
    with np.errstate(divide="ignore"):
        return np.linalg.norm(gap, axis=2)


def _split(lo: np.ndarray, hi: np.ndarray, scale: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The children of each box [lo, hi] (k, d): halved along every side at least half as
    long as its longest one, side k's length measured as ``scale[k]`` times its width (a
    flat box is not split across its zero width). The boxes of one level share their shape,
    so they share the sides split."""
    width = (hi[0] - lo[0]) * scale
    axes = np.flatnonzero((width > 0) & (width >= width.max() / 2))
    bits = ((np.arange(2 ** len(axes))[:, None] >> np.arange(len(axes))) & 1).astype(bool)
    upper = np.zeros((len(bits), lo.shape[1]), dtype=bool)
    upper[:, axes] = bits
    mid = (lo + hi) / 2
    child_lo = np.where(upper[None], mid[:, None], lo[:, None]).reshape(-1, lo.shape[1])
    child_hi = np.where(upper[None], hi[:, None], mid[:, None]).reshape(-1, lo.shape[1])
    return child_lo, child_hi


def _as_boxes(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Boxes (k, 6) as (xmin, xmax, ymin, ymax, zmin, zmax) (the positions' part)."""
    return np.stack([lo[:, :3], hi[:, :3]], axis=2).reshape(-1, 6)


def _rodrigues(e: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """Rot(e, theta) (n, 3, 3) for a unit axis e and angles theta (n,) [rad]."""
    K = np.array([[0.0, -e[2], e[1]], [e[2], 0.0, -e[0]], [-e[1], e[0], 0.0]])
    s, c = np.sin(theta)[:, None, None], np.cos(theta)[:, None, None]
    return np.eye(3) + s * K + (1 - c) * (K @ K)


class _Margin:
    """The capacity margin of one robot and wrench set at one orientation R, or over the
    range Rot(e, theta) R (``tilt`` = (e, lo, hi), angles in radians), with its LP check.
    Points are positions (n, 3), or (position, theta) (n, 4) over a range."""

    def __init__(self, robot, R, wrench_set, tension, mass, gravity, moment_scale, tilt=None):
        self.robot, self.R, self.tilt = robot, R, tilt
        t_min, t_max, centre, half, L = margin_inputs(
            robot, wrench_set, tension, mass, gravity, moment_scale
        )
        self.t_min, self.t_max, self.centre, self.half, self.L = t_min, t_max, centre, half, L
        self.threshold = DEFAULT_TOL * float(max(t_max.max(), 1e-300))
        self.lever = np.linalg.norm(robot.platform, axis=1)  # |R b_i| [m]
        self.weights = t_max * np.sqrt(1.0 + self.lever**2 / L**2)
        self.slack = _ROUNDING * (t_max.sum() + np.abs(centre).sum() + half.sum())
        #: how far a unit of each coordinate moves the attachments [m]
        self.scale = np.array([1.0, 1.0, 1.0] + ([self.lever.max()] if tilt else []))

    def rotations(self, points: np.ndarray) -> np.ndarray:
        if self.tilt is None:
            return self.R
        return _rodrigues(self.tilt[0], points[:, 3]) @ self.R

    def __call__(self, points: np.ndarray) -> np.ndarray:
        W = wrench_matrix(self.robot, points[:, :3], self.rotations(points), moment_scale=self.L)
        return zonotope_margin(W, self.t_min, self.t_max, self.centre, self.half)[0]

    def deficit(self, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
        """An upper bound (k,) [N] of how far the margin falls below its centre's value on
        each box: sum_i t_max_i |w_i(p', theta') - w_i(c)| (module docstring)."""
        rho = np.linalg.norm(hi[:, :3] - lo[:, :3], axis=1) / 2
        centres = (lo + hi) / 2
        rb = self.robot.platform @ np.swapaxes(self.rotations(centres), -1, -2)
        if self.tilt is None:
            return lipschitz_constants(lo, hi, self.robot.base - rb, self.weights) * rho
        h = (hi[:, 3] - lo[:, 3]) / 2  # [rad]
        turn = self.lever[None] * h[:, None]  # (k, m): how far each attachment moves [m]
        d = _distances(lo[:, :3], hi[:, :3], self.robot.base[None] - rb) - turn
        with np.errstate(divide="ignore", invalid="ignore"):
            du = np.where(d > 0, (rho[:, None] + turn) / d, np.inf)  # unit vectors' travel
        dw = du * np.sqrt(1.0 + self.lever**2 / self.L**2) + turn / self.L
        return (self.t_max * dw).sum(axis=1)

    def confirmed_outside(self, points: np.ndarray, margin: np.ndarray):
        """Index of the first point whose margin is not above the threshold and whose LP
        tension slack is not positive (the LP shares no code with the margin)."""
        signs = ((np.arange(64)[:, None] >> np.arange(6)) & 1) * 2 - 1
        vertices = self.centre + signs * self.half
        for k in np.flatnonzero(~(margin > self.threshold)):
            R = self.rotations(points[k : k + 1])
            W = wrench_matrix(self.robot, points[k, :3], R[0] if R.ndim == 3 else R, self.L)
            reference = lp_tension_margin(W, self.t_min, self.t_max, vertices)[0]
            if reference <= 1e-6 * float((self.t_max - self.t_min).max()):
                return int(k)
        return None


def _certify_one(margin: _Margin, box: np.ndarray, levels: int, max_boxes: int):
    """(status, witness, undecided boxes, boxes examined, deepest level) at one orientation
    or over one range (a witness is then (x, y, z, theta))."""
    lo, hi = box[0::2][None].copy(), box[1::2][None].copy()
    corners = np.array([np.where(c, hi[0], lo[0]) for c in np.ndindex(*(2,) * lo.shape[1])])
    k = margin.confirmed_outside(corners, margin(corners))  # the corners, probed once
    if k is not None:
        return "outside", corners[k], np.empty((0, 6)), 0, 0
    examined = 0
    for depth in range(levels + 1):
        centres = (lo + hi) / 2
        values = margin(centres)
        examined += len(centres)
        k = margin.confirmed_outside(centres, values)
        if k is not None:
            return "outside", centres[k], np.empty((0, 6)), examined, depth
        with np.errstate(invalid="ignore"):  # inf * 0 for a point box on an anchor
            proven = values - margin.deficit(lo, hi) > margin.threshold + margin.slack
        lo, hi = lo[~proven], hi[~proven]
        if not len(lo):
            return "inside", None, np.empty((0, 6)), examined, depth
        if depth == levels or examined + 2 ** lo.shape[1] * len(lo) > max_boxes:
            return "undecided", None, _as_boxes(lo, hi), examined, depth
        lo, hi = _split(lo, hi, margin.scale)
    raise AssertionError("unreachable")


def box_in_wfw(
    robot,
    box,
    rotations=None,
    wrench_set: WrenchSet | None = None,
    *,
    tilt=None,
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
    tilt : (axis, lo, hi), optional
        A continuous range of orientations instead: ``Rot(axis, theta) R`` for every theta
        in [lo, hi] [deg] and every R of ``rotations`` (as for
        :func:`~cdpr_design.certify.box_in_workspace`).
    levels : int
        Subdivision levels (each halves the long sides of the boxes left).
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
    span = None
    if tilt is not None:
        e, lo, hi = as_tilt_range(tilt)
        span = (e, np.radians(lo), np.radians(hi))
        b = np.append(b, [span[1], span[2]])
    examined, depth, undecided = 0, 0, []
    for k, R in enumerate(Rs):
        margin = _Margin(robot, R, wrench_set, tension, mass, gravity, moment_scale, span)
        status, witness, left, n, d = _certify_one(margin, b, int(levels), int(max_boxes))
        examined, depth = examined + n, max(depth, d)
        if status == "outside":
            seconds = time.perf_counter() - t0
            angle = None if span is None else float(np.degrees(witness[3]))
            return BoxCertificate(
                "outside",
                b[:6],
                witness[:3],
                k,
                boxes=examined,
                levels=depth,
                seconds=seconds,
                witness_angle=angle,
            )
        if status == "undecided":
            undecided.append(left)
    return BoxCertificate.proven(b[:6], undecided, examined, depth, t0)
