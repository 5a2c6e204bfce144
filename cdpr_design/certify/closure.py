"""Certified task-box inclusion in the wrench-closure workspace.

The cables positively span the wrench space at a pose exactly when the wrench matrix W has
rank 6 and, for every 5-subset S of its columns that spans a hyperplane, some column lies
strictly on each side of it. Column j's side of S's hyperplane is the sign of
``det[W_S, w_j]``, a 6 x 6 minor of W up to the order of its columns.

With the moment rows written ``(R b_i) x l_i`` for the unnormalised cable vectors
``l_i = A_i - p - R b_i`` (a positive scaling of each column, which changes no sign), every
minor is a polynomial of degree at most 3 in the position p at a fixed orientation. Its
Bernstein coefficients on a box bound it there. So a box is proven inside when, for every
5-subset S, one minor ``det[W_S, w_j]`` is proven positive and another proven negative on
the whole box: every pose of the box then passes the test above. Where no proof comes, the
box is split in eight (de Casteljau's rule gives the children's coefficients without new
determinants), down to ``levels`` times; the centres of the boxes left are tested, and an
outside centre confirmed by the LP test is a witness that the box is not inside.

A continuous range of orientations ``Rot(e, theta) R0``, theta in [theta_0, theta_1], is
certified the same way with tau = tan(theta / 2) as a fourth coordinate. Multiplied by
``1 + tau^2`` (a positive scaling of each column), the rotation's entries are polynomials
of degree 2 in tau, the columns ``((1 + tau^2)(A_i - p) - R~ b_i, R~ b_i x (A_i - p))`` with
``R~ = (1 + tau^2) Rot`` too, and every minor has degree at most 12 in tau: its Bernstein
coefficients on a box of (p, tau) bound it for every pose and every orientation of the range.

5-subsets whose minors all vanish on a box to rounding (shared attachments, coplanar
cables: columns that never span a hyperplane there) take no part in the test; the
certificate counts them. A rounding floor per minor, from the determinants' Hadamard
bound, keeps a coefficient below it from deciding a sign.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from functools import lru_cache
from itertools import combinations

import numpy as np

from ..errors import InputError
from ..orientations import orientation_set
from ..rotation import as_rotation_stack
from ..wrench import cable_vectors
from . import bernstein

__all__ = [
    "BoxCertificate",
    "box_in_workspace",
    "largest_certified_scale",
    "LEVELS",
    "MAX_BOXES",
    "as_box",
    "as_tilt_range",
    "reach",
]

#: Default subdivision levels (each halves the box's sides).
LEVELS = 8
#: Boxes examined per orientation before the answer is left undecided.
MAX_BOXES = 20_000
#: Boxes whose coefficients are tested at once (memory: boxes x C(m, 6) x 64 floats).
_CHUNK = 64
#: Coefficients one level of boxes may hold (8 bytes each) before the answer is left
#: undecided: a tilt range holds 13 times as many per box as one orientation.
MAX_COEFFICIENTS = 300_000_000
#: Rounding floor of a minor's coefficients, in units of eps x its Hadamard bound x the
#: coefficients' error amplification.
_FLOOR = 1e3


@dataclass(frozen=True)
class BoxCertificate:
    """Whether a task box lies in the wrench-closure workspace, proven.

    Attributes
    ----------
    status : {"inside", "outside", "undecided"}
        ``inside``: every pose of the box (at every orientation) is in the WCW;
        ``outside``: ``witness`` is a pose of the box outside it; ``undecided``: neither,
        within the subdivision budget.
    box : ndarray, shape (6,) [m]
        (xmin, xmax, ymin, ymax, zmin, zmax).
    witness : ndarray, shape (3,) [m] or None
        A position of the box outside the WCW at orientation ``witness_orientation``.
    witness_orientation : int or None
        Index of that orientation in the stack.
    witness_angle : float or None
        With a tilt range: the angle [deg] about its axis of the witness's orientation.
    undecided : ndarray, shape (k, 6) [m]
        The sub-boxes left undecided (empty unless ``status`` is ``undecided``).
    boxes : int
        Boxes examined, over every orientation.
    levels : int
        The deepest subdivision level reached.
    degenerate_subsets : int
        5-subsets skipped on some box because all their minors vanish there to rounding.
    seconds : float
        Wall time [s].
    """

    status: str
    box: np.ndarray
    witness: np.ndarray | None = None
    witness_orientation: int | None = None
    undecided: np.ndarray = field(default_factory=lambda: np.empty((0, 6)))
    boxes: int = 0
    levels: int = 0
    degenerate_subsets: int = 0
    seconds: float = 0.0
    witness_angle: float | None = None

    @classmethod
    def proven(cls, box, undecided: list, boxes: int, levels: int, t0: float, degenerate=0):
        """The certificate once no witness was found: ``inside``, or ``undecided`` with the
        sub-boxes left (a list of (k, 6) arrays, one per orientation); ``t0`` the start
        (:func:`time.perf_counter`)."""
        left = np.unique(np.vstack(undecided), axis=0) if undecided else np.empty((0, 6))
        return cls(
            "undecided" if undecided else "inside",
            box,
            undecided=left,
            boxes=boxes,
            levels=levels,
            degenerate_subsets=degenerate,
            seconds=time.perf_counter() - t0,
        )

    @property
    def inside(self) -> bool:
        """True when the box is proven inside."""
        return self.status == "inside"

    def summary(self) -> dict:
        """A JSON-ready dict of the certificate."""
        return {
            "status": self.status,
            "box": [float(v) for v in self.box],
            "witness": None if self.witness is None else [float(v) for v in self.witness],
            "witness_orientation": self.witness_orientation,
            "witness_angle": self.witness_angle,
            "undecided_boxes": [[float(v) for v in b] for b in self.undecided],
            "boxes": self.boxes,
            "levels": self.levels,
            "degenerate_subsets": self.degenerate_subsets,
            "seconds": self.seconds,
        }


def reach(robot) -> np.ndarray:
    """The box (2, 3) [m] that holds every workspace of ``robot``: its frame grown by the
    platform's radius (a pose p in the WCW lies in the box of the points A_i - R b_i)."""
    radius = float(np.linalg.norm(robot.platform, axis=1).max())
    return robot.frame_box + np.array([[-radius], [radius]])


def as_box(box, robot=None, where: str = "box") -> np.ndarray:
    """Validate a box (xmin, xmax, ymin, ymax, zmin, zmax) [m]: finite, lo <= hi, and inside
    ``robot``'s :func:`reach` when a robot is given; returns it as a float array (6,)."""
    try:
        b = np.asarray(box, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise InputError(
            f"{where}: expected six numbers XMIN XMAX YMIN YMAX ZMIN ZMAX [m], got {box!r}"
        ) from None
    if b.shape != (6,) or not np.all(np.isfinite(b)):
        raise InputError(
            f"{where}: expected six finite numbers XMIN XMAX YMIN YMAX ZMIN ZMAX [m], got {box!r}"
        )
    for k, axis in enumerate("xyz"):
        if b[2 * k] > b[2 * k + 1]:
            raise InputError(f"{where}: {axis}min {b[2 * k]:g} > {axis}max {b[2 * k + 1]:g}")
    if robot is not None:
        room = reach(robot)
        slack = 1e-9 * max(1.0, float(np.abs(room).max()))
        if np.any(b[0::2] < room[0] - slack) or np.any(b[1::2] > room[1] + slack):
            f = ", ".join(
                f"{axis} {room[0][k]:.6g}..{room[1][k]:.6g}" for k, axis in enumerate("xyz")
            )
            raise InputError(
                f"{where}: the box leaves the robot's frame, grown by the platform's radius "
                f"({f} m)"
            )
    return b


@lru_cache(maxsize=None)
def _plan(m: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Index tables for the test, per cable count m.

    ``sixes`` (n6, 6): the sorted 6-subsets. Per 5-subset S (n5 of them) and column j not
    in S (m - 5 of them, in increasing order): ``idx`` the 6-subset S + {j} and ``sign``
    the sign turning its minor into ``det[W_S, w_j]``. Per 5-subset S, member s of S and
    column j not in S: ``alt`` the 5-subset S - {s} + {j} and ``drop`` the position of s
    among the columns outside it (see :func:`_proven`).
    """
    sixes = list(combinations(range(m), 6))
    index = {s: k for k, s in enumerate(sixes)}
    fives = list(combinations(range(m), 5))
    five_index = {s: k for k, s in enumerate(fives)}
    rest = {S: [j for j in range(m) if j not in S] for S in fives}
    idx = np.empty((len(fives), m - 5), dtype=np.intp)
    sign = np.empty((len(fives), m - 5))
    alt = np.empty((len(fives), 5, m - 5), dtype=np.intp)
    drop = np.empty((len(fives), 5, m - 5), dtype=np.intp)
    for a, S in enumerate(fives):
        for b, j in enumerate(rest[S]):
            idx[a, b] = index[tuple(sorted((*S, j)))]
            sign[a, b] = (-1.0) ** sum(s > j for s in S)  # moving j from last to its sorted place
            for c, s in enumerate(S):
                other = tuple(sorted((*(t for t in S if t != s), j)))
                alt[a, c, b] = five_index[other]
                drop[a, c, b] = rest[other].index(s)
    return np.array(sixes), idx, sign, alt, drop


def _proven(coefficients: np.ndarray, floor: np.ndarray, plan) -> tuple[np.ndarray, np.ndarray]:
    """Per box (a stack (k, n6, 4, 4, 4), or (k, n6, 4, 4, 4, 13) over a tilt range): proven
    inside, and the number of degenerate 5-subsets.

    A 5-subset S passes on a box when one column is proven on each side of its hyperplane.
    Near poses where S's columns span only a 4-space (all its minors vanish there, so no
    sign is proven), S passes too when, for some member s and T = S - {s}, every 5-subset
    T + {j} (j outside S) has columns other than s proven on both sides: the columns
    outside T then positively span the plane orthogonal to T's columns, so every line of
    that plane, the one through w_s's projection included, has columns on both sides.
    """
    _, idx, sign, alt, drop = plan
    lo, hi = bernstein.bounds(coefficients, coefficients.ndim - 2)
    positive, negative = lo > floor, hi < -floor
    negligible = np.maximum(-lo, hi) <= floor
    plus = np.where(
        sign > 0, positive[:, idx], negative[:, idx]
    )  # (k, n5, m - 5): column j above S
    minus = np.where(sign > 0, negative[:, idx], positive[:, idx])
    separated = plus.any(axis=-1) & minus.any(axis=-1)
    degenerate = negligible[:, idx].all(axis=-1)
    undecided = ~(separated | degenerate)
    if undecided.any():
        # without column s: "some other column above" is (number above) - (s above) > 0
        plus_without = plus.sum(axis=-1, keepdims=True) - plus > 0
        minus_without = minus.sum(axis=-1, keepdims=True) - minus > 0
        both = plus_without & minus_without  # (k, n5, m - 5): S on both sides without that column
        around = both[:, alt, drop].all(axis=-1).any(axis=-1)  # (k, n5)
        separated = separated | (undecided & around)
    return (separated | degenerate).all(axis=-1) & separated.any(axis=-1), degenerate.sum(axis=-1)


def _children(lo: np.ndarray, hi: np.ndarray, coefficients: np.ndarray, axes):
    """The half-size boxes of [lo, hi], halved along each of ``axes``, with their coefficients."""
    mid = (lo + hi) / 2
    parts = [(lo.copy(), hi.copy(), coefficients)]
    for axis in axes:
        nxt = []
        for a, b, c in parts:
            lower, upper = bernstein.split(c, axis, len(lo))
            b_low, a_up = b.copy(), a.copy()
            b_low[axis], a_up[axis] = mid[axis], mid[axis]
            nxt += [(a, b_low, lower), (a_up, b, upper)]
        parts = nxt
    return parts


def _outside(robot, points: np.ndarray, R: np.ndarray) -> int | None:
    """Index of the first point the exact test finds outside and the LP test confirms."""
    from ..closure import wrench_closure

    if not len(points):
        return None
    for k in np.flatnonzero(~wrench_closure(robot, points, R)):
        if not wrench_closure(robot, points[k], R, method="lp")[0]:
            return int(k)
    return None


class _Tilt:
    """A continuous range of orientations Rot(e, theta) R0, theta in [lo, hi] [deg], in the
    coordinate tau = tan(theta / 2) (module docstring)."""

    DEGREE = 12

    def __init__(self, axis, lo_deg: float, hi_deg: float, R0: np.ndarray, robot):
        e = np.asarray(axis, dtype=float)
        self.K = np.array([[0.0, -e[2], e[1]], [e[2], 0.0, -e[0]], [-e[1], e[0], 0.0]])
        self.R0 = R0
        self.tau = (np.tan(np.radians(lo_deg) / 2), np.tan(np.radians(hi_deg) / 2))
        #: metres of attachment travel per unit of tau (d theta <= 2 d tau)
        self.reach = 2.0 * float(np.linalg.norm(robot.platform, axis=1).max())

    def scaled(self, tau: np.ndarray) -> np.ndarray:
        """(1 + tau^2) Rot(e, theta) R0, shape (n, 3, 3): polynomial of degree 2 in tau."""
        t = tau[:, None, None]
        K = self.K
        return ((1 + t * t) * np.eye(3) + 2 * t * K + 2 * t * t * (K @ K)) @ self.R0

    def rotation(self, tau: float) -> np.ndarray:
        return self.scaled(np.array([tau]))[0] / (1 + tau * tau)

    def angle(self, tau: float) -> float:
        return float(np.degrees(2 * np.arctan(tau)))


def _minors(
    robot, positions: np.ndarray, R: np.ndarray, sixes: np.ndarray, tilt: _Tilt | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Minors of the unnormalised wrench matrix at ``positions`` (n, 3), or at nodes (n, 4)
    of (position, tau) over a tilt range: values (n, n6) and their Hadamard bounds (n, n6)."""
    if tilt is None:
        l, rb = cable_vectors(robot, positions, R)
        moment = np.cross(rb, l)
    else:
        tau = positions[:, 3]
        rb = np.einsum("njk,mk->nmj", tilt.scaled(tau), robot.platform)
        arm = robot.base[None] - positions[:, None, :3]
        l, moment = (1 + tau * tau)[:, None, None] * arm - rb, np.cross(rb, arm)
    W = np.concatenate([l, moment / robot.platform_scale], axis=2)  # (n, m, 6): columns as rows
    sub = W[:, sixes]  # (n, n6, 6, 6)
    return np.linalg.det(sub), np.prod(np.linalg.norm(sub, axis=-1), axis=-1)


def _outside_tilted(robot, nodes: np.ndarray, tilt: _Tilt) -> int | None:
    """:func:`_outside` at nodes (n, 4) of (position, tau), each at its own orientation."""
    for k, node in enumerate(nodes):
        if _outside(robot, node[None, :3], tilt.rotation(node[3])) is not None:
            return k
    return None


def _certify_one(
    robot, box: np.ndarray, R: np.ndarray, levels: int, max_boxes: int, tilt=None
) -> tuple:
    """(status, witness, undecided boxes, boxes examined, deepest level, degenerate subsets)
    at one orientation, or over the range ``tilt`` (a :class:`_Tilt`; the witness is then
    (x, y, z, tau))."""
    plan = _plan(robot.m)
    sixes = plan[0]
    lo, hi = box[0::2].copy(), box[1::2].copy()
    if tilt is None:
        degrees, outside = bernstein.CUBIC, lambda pts: _outside(robot, pts, R)
    else:
        lo, hi = np.append(lo, min(tilt.tau)), np.append(hi, max(tilt.tau))
        degrees, outside = (
            bernstein.CUBIC + (tilt.DEGREE,),
            lambda pts: _outside_tilted(robot, pts, tilt),
        )
    dims = len(lo)
    probes = np.array(
        [(lo + hi) / 2] + [np.where(corner, hi, lo) for corner in np.ndindex(*(2,) * dims)]
    )  # the centre and the corners
    k = outside(probes)
    if k is not None:
        return "outside", probes[k], np.empty((0, 6)), 1, 0, 0
    nodes = bernstein.grid(lo, hi, degrees).reshape(-1, dims)
    values, hadamard = _minors(robot, nodes, R, sixes, tilt)
    root = bernstein.from_values(values.T.reshape(len(sixes), *(n + 1 for n in degrees)), degrees)
    floor = _FLOOR * np.finfo(float).eps * bernstein.amplification(degrees) * hadamard.max(axis=0)
    level, examined, degenerate = [(lo, hi, root)], 0, 0
    for depth in range(levels + 1):
        left = []
        for start in range(0, len(level), _CHUNK):
            chunk = level[start : start + _CHUNK]
            proven, n_degenerate = _proven(np.stack([c for _, _, c in chunk]), floor, plan)
            examined += len(chunk)
            degenerate = max(degenerate, int(n_degenerate.max()))
            left += [node for node, ok in zip(chunk, proven) if not ok]
        if not left:
            return "inside", None, np.empty((0, 6)), examined, depth, degenerate
        centres = np.array([(a + b) / 2 for a, b, _ in left])
        k = outside(centres)
        if k is not None:
            return "outside", centres[k], np.empty((0, 6)), examined, depth, degenerate
        children = 2**dims * len(left)
        if (
            depth == levels
            or examined + children > max_boxes
            or children * root.size > MAX_COEFFICIENTS
        ):
            undecided = np.array([np.column_stack([a[:3], b[:3]]).reshape(-1) for a, b, _ in left])
            return "undecided", None, undecided, examined, depth, degenerate
        level = [
            child for a, b, c in left for child in _children(a, b, c, _long_sides(a, b, tilt))
        ]
    raise AssertionError("unreachable")


def _long_sides(lo: np.ndarray, hi: np.ndarray, tilt) -> tuple[int, ...]:
    """The axes to halve: all three of a position box; over a tilt range, the sides at least
    half as long as the longest, tau's counted as the attachments' travel [m]."""
    if tilt is None:
        return (0, 1, 2)
    size = (hi - lo) * np.array([1.0, 1.0, 1.0, tilt.reach])
    return tuple(int(a) for a in np.flatnonzero((size > 0) & (size >= size.max() / 2)))


def as_tilt_range(tilt) -> tuple[np.ndarray, float, float]:
    """Validate a tilt range (axis, lo, hi): axis "x", "y", "z" or a nonzero 3-vector,
    angles [deg] with -90 <= lo <= hi <= 90. Returns (unit axis (3,), lo, hi)."""
    try:
        axis, lo, hi = tilt
        lo, hi = float(lo), float(hi)
    except (TypeError, ValueError):
        raise InputError(
            f"tilt: expected (axis, lo, hi) with angles in degrees, got {tilt!r}"
        ) from None
    if isinstance(axis, str):
        if axis.lower() not in ("x", "y", "z"):
            raise InputError(f"tilt: axis must be x, y, z or a 3-vector, got {axis!r}")
        e = np.eye(3)["xyz".index(axis.lower())]
    else:
        e = np.asarray(axis, dtype=float).reshape(-1)
        if e.shape != (3,) or not np.all(np.isfinite(e)) or not np.linalg.norm(e) > 0:
            raise InputError(f"tilt: axis must be x, y, z or a nonzero 3-vector, got {axis!r}")
        e = e / np.linalg.norm(e)
    if not (np.isfinite(lo) and np.isfinite(hi) and -90 <= lo <= hi <= 90):
        raise InputError(f"tilt: expected angles -90 <= lo <= hi <= 90 [deg], got {lo:g}, {hi:g}")
    return e, lo, hi


def _as_tilt(tilt, robot, R0) -> _Tilt | None:
    """:func:`as_tilt_range` as a :class:`_Tilt` about the orientation R0, or None."""
    return None if tilt is None else _Tilt(*as_tilt_range(tilt), R0, robot)


def box_in_workspace(
    robot,
    box,
    rotations=None,
    *,
    tilt=None,
    levels: int = LEVELS,
    max_boxes: int = MAX_BOXES,
) -> BoxCertificate:
    """Prove that a task box lies in the wrench-closure workspace, or that it does not.

    Parameters
    ----------
    robot : Robot
    box : array_like, shape (6,) [m]
        (xmin, xmax, ymin, ymax, zmin, zmax), inside the robot's :func:`reach`.
    rotations : array_like, shape (3, 3) or (n, 3, 3), or str, optional
        The orientation, or an orientation set (the box must be inside at every one; a
        spec such as ``"tilt:10"`` or an orientation file); identity by default.
    tilt : (axis, lo, hi), optional
        A continuous range of orientations instead: ``Rot(axis, theta) R`` for every theta
        in [lo, hi] [deg] (-90 <= lo <= hi <= 90) and every R of ``rotations``; ``axis``
        is "x", "y", "z" or a 3-vector.
    levels : int
        Subdivision levels (each halves the sides of the boxes left).
    max_boxes : int
        Boxes examined per orientation before the answer is left undecided.

    Returns
    -------
    BoxCertificate

    Examples
    --------
    >>> from cdpr_design import library
    >>> from cdpr_design.certify import box_in_workspace
    >>> robot = library.load("IPAnema 2")
    >>> box_in_workspace(robot, [-1, 1, -1, 1, 2, 3]).status
    'inside'
    >>> cert = box_in_workspace(robot, [-3.9, 3.9, -2.9, 2.9, 2, 3])
    >>> cert.status, bool(cert.witness is not None)
    ('outside', True)
    >>> box_in_workspace(robot, [-1, 1, -1, 1, 2, 3], tilt=("x", -10, 10)).status
    'inside'
    """
    t0 = time.perf_counter()
    b = as_box(box, robot)
    if int(levels) != levels or levels < 0:
        raise InputError(f"levels must be an integer >= 0, got {levels}")
    Rs = orientation_set(rotations) if isinstance(rotations, str) else as_rotation_stack(rotations)
    examined, depth, degenerate, undecided = 0, 0, 0, []
    for k, R in enumerate(Rs):
        span = _as_tilt(tilt, robot, R)
        status, witness, left, n, d, g = _certify_one(
            robot, b, R, int(levels), int(max_boxes), span
        )
        examined, depth, degenerate = examined + n, max(depth, d), max(degenerate, g)
        if status == "outside":
            return BoxCertificate(
                "outside",
                b,
                witness[:3],
                k,
                boxes=examined,
                levels=depth,
                degenerate_subsets=degenerate,
                seconds=time.perf_counter() - t0,
                witness_angle=None if span is None else span.angle(witness[3]),
            )
        if status == "undecided":
            undecided.append(left)
    return BoxCertificate.proven(b, undecided, examined, depth, t0, degenerate)


def largest_certified_scale(
    robot,
    box,
    rotations=None,
    *,
    step: float = 1e-3,
    upper: float | None = None,
    tilt=None,
    levels: int = LEVELS,
    max_boxes: int = MAX_BOXES,
) -> tuple[float, BoxCertificate | None]:
    """The largest scale s, to ``step``, for which the box scaled by s about its centre is
    proven inside (bisection on certified answers: an undecided answer counts as not proven).

    ``upper`` bounds the search (default: the largest scale that keeps the box in the
    robot's :func:`reach`); ``tilt`` as for :func:`box_in_workspace`. Returns (s, the
    certificate at s); (0, None) when the centre itself is not proven inside at the smallest
    scale tried.
    """
    b = as_box(box, robot)
    c, h = (b[0::2] + b[1::2]) / 2, (b[1::2] - b[0::2]) / 2
    if not (np.isfinite(step) and step > 0):
        raise InputError(f"step must be a positive number, got {step}")
    frame = reach(robot)
    with np.errstate(divide="ignore", invalid="ignore"):
        room = np.where(h > 0, np.minimum(c - frame[0], frame[1] - c) / h, np.inf)
    top = float(min(room.min(), np.inf if upper is None else upper))

    def scaled(s):
        return np.column_stack([c - s * h, c + s * h]).reshape(-1)

    lo, hi, best = 0.0, top, None
    cert = box_in_workspace(
        robot, scaled(hi), rotations, tilt=tilt, levels=levels, max_boxes=max_boxes
    )
    if cert.inside:
        return hi, cert
    while hi - lo > step:
        mid = (lo + hi) / 2
        cert = box_in_workspace(
            robot, scaled(mid), rotations, tilt=tilt, levels=levels, max_boxes=max_boxes
        )
        if cert.inside:
            lo, best = mid, cert
        else:
            hi = mid
    return lo, best
