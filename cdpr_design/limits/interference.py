"""Cable-cable interference at a fixed orientation, exact.

Cable i is the segment from ``A_i`` to ``p + R b_i``.  Write ``a_i = A_i - R b_i`` (the
position at which cable i would have zero length) and ``d = A_j - A_i``.

**Coplanarity is linear in p.**  The cables can meet only where A_i, A_j, p + R b_i and
p + R b_j are coplanar: with ``u = R b_i - A_i`` and ``v = R b_j - A_i``,

    det[d, p + u, p + v] = d . ((p + u) x (p + v)) = p . ((v - u) x d) + d . (u x v),

the ``p x p`` term vanishing.  So the touching positions lie in the plane
``n . p + c = 0`` with ``n = (R b_j - R b_i) x (A_j - A_i)`` and ``c = d . (u x v)``.

**The touching set is two wedges of that plane.**  A meeting point
``X = A_i + s (p - a_i) = A_j + t (p - a_j)`` with ``s, t`` in [0, 1] gives, for s != t,
``p = (d + s a_i - t a_j) / (s - t)``: a projective image of the square of (s, t), whose
diagonal s = t goes to infinity.  The triangle s > t maps onto the closed wedge

    W_ij = { A_j - R b_i + alpha (A_j - A_i) + beta (R b_j - R b_i) : alpha, beta >= 0 }

(apex: cable i ends at A_j; edge alpha: cable i runs through the anchor A_j; edge beta:
cable i ends on cable j), the triangle s < t onto ``W_ji`` (i and j swapped).  The
touching set is ``W_ij u W_ji``, a planar polygon (unbounded: clipped to the region of
interest); its cross-section at a height is up to two segments (or points, or, where the
plane is horizontal, the wedges themselves at one height).

Degenerate pairs, as real robots have them (``kind``):

* ``"wedges"``: the generic case.
* ``"rays"``: the wedge's two edge directions are parallel and of one sense (a shared
  anchor A_i = A_j, coinciding attachments R b_i = R b_j, or R b_j - R b_i parallel to
  A_j - A_i with the same sense: cables that are the legs of a trapezoid).  Apart from
  a shared end point (which always touches and is not counted), the cables meet only
  when collinear: two rays of positions, a point per cross-section.
* ``"everywhere"``: R b_j - R b_i antiparallel to A_j - A_i: the four end points are
  always coplanar and the cables are the diagonals of a trapezoid, which always cross
  (s = t = 1 / (1 + |R b_j - R b_i| / |A_j - A_i|)): every position interferes.

With a cable radius r the touching set is ``{p : dist(cable_i, cable_j) <= 2 r}``
(:func:`pair_distance`), a thickened wedge; :func:`.strips.interference_strips` gives
its cross-sections as polygons (see there for how exact).
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import numpy as np

from ..errors import InputError
from ..rotation import as_rotation
from ..section.trace import default_bounds
from .clipping import bounds_corners, clip_polygon, clip_segment

__all__ = [
    "PairSet",
    "InterferenceSegment",
    "interference_sets",
    "interference_segments",
    "wedge_section",
    "segment_distance",
    "pair_distance",
    "interfering_pairs",
    "check_radius",
    "PARALLEL_TOL",
    "HEIGHT_TOL",
]

#: Two edge directions are parallel when |e1 x e2| <= PARALLEL_TOL |e1| |e2|.
PARALLEL_TOL = 1e-12
#: A plane is horizontal at a height when |n_xy| <= PARALLEL_TOL |n|; a cross-section within
#: HEIGHT_TOL times the robot's length scale of it meets the whole wedge.
HEIGHT_TOL = 1e-12


@dataclass(frozen=True)
class PairSet:
    """The positions where cables i and j touch, at one orientation (0-based cables).

    ``apexes`` (k, 3) [m] and ``edges`` (k, 2, 3) [m]: the wedges (or rays)
    ``apex + alpha e1 + beta e2`` with alpha, beta >= 0; ``normal`` (3,) and
    ``offset`` [m³]: their plane ``normal . p + offset = 0`` (normal 0 when undetermined).
    ``shared`` names a shared end point ("anchor", "attachment" or "").

    Attributes
    ----------
    cables : tuple
    kind : str
        "wedges", "rays", "everywhere"
    normal : np.ndarray
    offset : float
    apexes : np.ndarray
    edges : np.ndarray
    shared : str
    """

    cables: tuple
    kind: str  # "wedges", "rays", "everywhere"
    normal: np.ndarray
    offset: float
    apexes: np.ndarray
    edges: np.ndarray
    shared: str = ""


@dataclass(frozen=True)
class InterferenceSegment:
    """A piece of a pair's touching set in a cross-section, clipped to the bounds.

    ``kind`` "segment" (``points`` its two end points), "point" (two equal points),
    "polygon" (the plane is horizontal at this height: ``points`` its vertices,
    counter-clockwise) or "everywhere" (``points`` the bounds' corners).

    Attributes
    ----------
    cables : tuple
        0-based (i, j), i < j
    kind : str
    points : np.ndarray
        (k, 2) [m]
    """

    cables: tuple  # 0-based (i, j), i < j
    kind: str
    points: np.ndarray  # (k, 2) [m]


def interference_sets(robot, rotation=None) -> list[PairSet]:
    """The touching set of every cable pair at ``rotation`` (identity by default).

    Parameters
    ----------
    robot : Robot
    rotation : array_like, shape (3, 3), optional

    Returns
    -------
    list of PairSet, one per pair i < j (m (m - 1) / 2), in lexicographic order.
    """
    R = as_rotation(np.eye(3) if rotation is None else rotation)
    A = robot.base
    Rb = robot.platform @ R.T
    scale = robot.length_scale
    pairs = list(combinations(range(robot.m), 2))
    if not pairs:
        return []
    I, J = np.array(pairs).T
    d = A[J] - A[I]
    e = Rb[J] - Rb[I]
    u, v = Rb[I] - A[I], Rb[J] - A[I]
    normals = np.cross(e, d)
    offsets = np.einsum("pk,pk->p", d, np.cross(u, v))
    nd, ne = np.linalg.norm(d, axis=1), np.linalg.norm(e, axis=1)
    nn = np.linalg.norm(normals, axis=1)
    de = np.einsum("pk,pk->p", d, e)
    apexes = np.stack([A[J] - Rb[I], A[I] - Rb[J]], axis=1)  # (P, 2, 3)
    edges = np.stack([np.stack([d, e], axis=1), np.stack([-d, -e], axis=1)], axis=1)
    out = []
    for k, (i, j) in enumerate(pairs):
        shared = (
            "anchor"
            if nd[k] <= PARALLEL_TOL * scale
            else "attachment"
            if ne[k] <= PARALLEL_TOL * scale
            else ""
        )
        parallel = shared or nn[k] <= PARALLEL_TOL * nd[k] * ne[k]
        if not parallel:
            kind = "wedges"
        elif not shared and de[k] < 0:
            kind = "everywhere"
        else:
            kind = "rays"
        out.append(
            PairSet(
                cables=(i, j),
                kind=kind,
                normal=np.zeros(3) if parallel else normals[k],
                offset=0.0 if parallel else float(offsets[k]),
                apexes=apexes[k],
                edges=edges[k],
                shared=shared,
            )
        )
    return out


def _wedge_polygon(apex: np.ndarray, e1: np.ndarray, e2: np.ndarray, bounds) -> np.ndarray:
    """A horizontal wedge apex + alpha e1 + beta e2
    (alpha, beta >= 0) clipped to the bounds (2-D)."""
    poly = bounds_corners(bounds)
    c, a1, a2 = apex[:2], e1[:2], e2[:2]
    cross = a1[0] * a2[1] - a1[1] * a2[0]
    if cross < 0:
        a1, a2, cross = a2, a1, -cross
    # inside: left of the ray along a1, right of the ray along a2 (counter-clockwise from a1)
    for edge, sign in ((a1, 1.0), (a2, -1.0)):
        normal = -sign * np.array([-edge[1], edge[0]])  # keep sign * cross(edge, x - c) >= 0
        poly = clip_polygon(poly, normal, float(normal @ c))
    return poly


def wedge_section(apex, e1, e2, z: float, bounds, ztol: float) -> InterferenceSegment | None:
    """The cross-section at height z of one closed wedge (or ray), clipped to the bounds."""
    h = z - apex[2]
    n1, n2 = np.linalg.norm(e1), np.linalg.norm(e2)
    t1 = abs(e1[2]) <= PARALLEL_TOL * n1 if n1 > 0 else True
    t2 = abs(e2[2]) <= PARALLEL_TOL * n2 if n2 > 0 else True
    if t1 and t2:  # horizontal wedge (or point)
        if abs(h) > ztol:
            return None
        if n1 > 0 and n2 > 0 and np.linalg.norm(np.cross(e1, e2)) > PARALLEL_TOL * n1 * n2:
            poly = _wedge_polygon(apex, e1, e2, bounds)
            return None if len(poly) < 3 else InterferenceSegment((), "polygon", poly)
        v = e1 if n1 >= n2 else e2
        return _ray(apex[:2], v[:2], 0.0, np.inf, bounds)
    if t1 or t2:  # one edge horizontal: a ray along it from the other edge's crossing
        flat, tilted = (e1, e2) if t1 else (e2, e1)
        beta = h / tilted[2]
        if beta < 0:
            return None
        start = (apex + beta * tilted)[:2]
        if np.linalg.norm(flat) == 0:
            return _ray(start, np.zeros(2), 0.0, 0.0, bounds)
        return _ray(start, flat[:2], 0.0, np.inf, bounds)
    a, b = h / e1[2], h / e2[2]  # crossings of the two edges
    if (e1[2] > 0) == (e2[2] > 0):  # both edges rise (or fall): a bounded segment, or nothing
        if a < 0:
            return None
        p, q = (apex + a * e1)[:2], (apex + b * e2)[:2]
        return _ray(p, q - p, 0.0, 1.0, bounds)
    # the edges go opposite ways: a ray from the edge crossed, horizontal direction
    w = (e1 * e2[2] - e2 * e1[2]) * (-1.0 if e1[2] > 0 else 1.0)  # alpha, beta coefficients >= 0
    start = (apex + a * e1)[:2] if a >= 0 else (apex + b * e2)[:2]
    return _ray(start, w[:2], 0.0, np.inf, bounds)


def _ray(p0, v, t0, t1, bounds) -> InterferenceSegment | None:
    if not np.any(v):
        t = clip_segment(p0, np.zeros(2), 0.0, 0.0, bounds)
        return (
            None
            if t is None
            else InterferenceSegment((), "point", np.array([p0, p0], dtype=float))
        )
    t = clip_segment(p0, v, t0, t1, bounds)
    if t is None:
        return None
    pts = np.array([p0 + t[0] * v, p0 + t[1] * v], dtype=float)
    return InterferenceSegment((), "point" if t[0] == t[1] else "segment", pts)


def interference_segments(
    robot, z: float, rotation=None, bounds=None, sets=None
) -> list[InterferenceSegment]:
    """The cross-section at height ``z`` [m] of every pair's touching set, clipped to ``bounds``.

    Parameters
    ----------
    robot : Robot
    z : float [m]
    rotation : array_like, shape (3, 3), optional
    bounds : (xmin, xmax, ymin, ymax) [m], optional
        Defaults to the tracer's :func:`~cdpr_design.section.trace.default_bounds`, which
        contain the WCW cross-section.
    sets : list of PairSet, optional
        :func:`interference_sets` at this rotation, when already computed.

    Returns
    -------
    list of InterferenceSegment (0-based cables), pair by pair; a pair contributes up to two.
    """
    if not np.isfinite(z):
        raise InputError(f"z must be finite, got {z}")
    if bounds is None:
        bounds = default_bounds(robot, rotation)
    sets = interference_sets(robot, rotation) if sets is None else sets
    ztol = HEIGHT_TOL * robot.length_scale
    out = []
    for s in sets:
        if s.kind == "everywhere":
            out.append(InterferenceSegment(s.cables, "everywhere", bounds_corners(bounds)))
            continue
        for apex, (e1, e2) in zip(s.apexes, s.edges):
            piece = wedge_section(apex, e1, e2, float(z), bounds, ztol)
            if piece is not None:
                out.append(InterferenceSegment(s.cables, piece.kind, piece.points))
    return out


# -- distances ------------------------------------------------------------------------------
def segment_distance(p0, p1, q0, q1) -> np.ndarray:
    """Distance [m] between segments p0-p1 and q0-q1, batched over leading axes (..., 3).

    The closest points by clamped line parameters (minimise |p0 + s d1 - q0 - t d2| over
    the unit square: the interior stationary point, else the best edge).
    """
    p0, p1, q0, q1 = (np.asarray(x, dtype=float) for x in (p0, p1, q0, q1))
    d1, d2, r = p1 - p0, q1 - q0, p0 - q0
    a = np.einsum("...k,...k->...", d1, d1)
    e = np.einsum("...k,...k->...", d2, d2)
    b = np.einsum("...k,...k->...", d1, d2)
    c = np.einsum("...k,...k->...", d1, r)
    f = np.einsum("...k,...k->...", d2, r)
    tiny = 1e-300
    denom = a * e - b * b
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(
            denom > 1e-14 * a * e,
            np.clip((b * f - c * e) / np.maximum(denom, tiny), 0.0, 1.0),
            0.0,
        )
        t = np.where(e > tiny, (b * s + f) / np.maximum(e, tiny), 0.0)
        low, high = t < 0.0, t > 1.0
        s = np.where(
            low,
            np.clip(-c / np.maximum(a, tiny), 0.0, 1.0),
            np.where(high, np.clip((b - c) / np.maximum(a, tiny), 0.0, 1.0), s),
        )
        s = np.where(a > tiny, s, 0.0)
        t = np.clip(t, 0.0, 1.0)
    gap = r + s[..., None] * d1 - t[..., None] * d2
    return np.sqrt(np.einsum("...k,...k->...", gap, gap))


def pair_distance(robot, positions, rotation=None) -> np.ndarray:
    """Distance [m] between every two cables at positions (n, 3) [m]: shape (n, P), P pairs
    in :func:`interference_sets` order.  Pairs with a shared end point get the distance
    between the cables with that end point removed: 0 only where they overlap (collinear,
    same direction), else the sine of their angle times the shorter length.
    """
    R = as_rotation(np.eye(3) if rotation is None else rotation)
    p = np.atleast_2d(np.asarray(positions, dtype=float))
    A = robot.base
    q = p[:, None, :] + (robot.platform @ R.T)[None]  # (n, m, 3) platform ends
    pairs = list(combinations(range(robot.m), 2))
    I, J = np.array([i for i, _ in pairs]), np.array([j for _, j in pairs])
    dist = segment_distance(A[I][None], q[:, I], A[J][None], q[:, J])
    scale = PARALLEL_TOL * robot.length_scale
    for k, (i, j) in enumerate(pairs):
        if (
            np.linalg.norm(A[i] - A[j]) <= scale
        ):  # shared anchor: from A, how far apart the cables run
            dist[:, k] = _overlap_gap(q[:, i] - A[i], q[:, j] - A[j])
        elif np.linalg.norm(robot.platform[i] - robot.platform[j]) <= scale:  # shared attachment
            dist[:, k] = _overlap_gap(A[i] - q[:, i], A[j] - q[:, j])
    return dist


def _overlap_gap(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Distance from the end of the shorter of u, v (from a common point) to the other segment."""
    short = np.where((np.einsum("nk,nk->n", u, u) <= np.einsum("nk,nk->n", v, v))[:, None], u, v)
    long_ = np.where((np.einsum("nk,nk->n", u, u) <= np.einsum("nk,nk->n", v, v))[:, None], v, u)
    zero = np.zeros_like(short)
    return segment_distance(short, short, zero, long_)


def check_radius(radius) -> float:
    """A cable radius [m]: finite and >= 0 (raises InputError naming the value)."""
    try:
        r = float(radius)
    except (TypeError, ValueError):
        raise InputError(f"cable radius: expected a number >= 0 [m], got {radius!r}") from None
    if not np.isfinite(r) or r < 0:
        raise InputError(f"cable radius: expected a finite number >= 0 [m], got {radius!r}")
    return r


def interfering_pairs(
    robot, positions, rotation=None, radius: float = 0.0, tol: float = 1e-9
) -> np.ndarray:
    """Which cable pairs touch at each position: (n, P) bool, pairs in :func:`interference_sets`
    order.

    Touching means a distance between the cables of at most ``2 radius + tol L`` (L the
    robot's length scale, ``tol`` dimensionless).
    """
    r = check_radius(radius)
    return pair_distance(robot, positions, rotation) <= 2.0 * r + tol * robot.length_scale
