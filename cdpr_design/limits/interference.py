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
(:func:`pair_distance`), a thickened wedge; :func:`interference_strips` gives its
cross-sections as polygons (see there for how exact).
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import numpy as np

from ..errors import InputError
from ..rotation import as_rotation
from ..section.trace import default_bounds

__all__ = [
    "PairSet", "InterferenceSegment", "interference_sets", "interference_segments", "interference_strips",
    "segment_distance", "pair_distance", "interfering_pairs", "check_radius", "PARALLEL_TOL", "HEIGHT_TOL",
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
    """

    cables: tuple  # 0-based (i, j), i < j
    kind: str
    points: np.ndarray  # (k, 2) [m]


def _unit_scale(v: np.ndarray) -> float:
    return float(np.linalg.norm(v))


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
    out = []
    for i, j in combinations(range(robot.m), 2):
        d = A[j] - A[i]
        e = Rb[j] - Rb[i]
        u, v = Rb[i] - A[i], Rb[j] - A[i]
        normal = np.cross(e, d)
        offset = float(d @ np.cross(u, v))
        nd, ne = _unit_scale(d), _unit_scale(e)
        shared = "anchor" if nd <= PARALLEL_TOL * scale else "attachment" if ne <= PARALLEL_TOL * scale else ""
        apexes = np.array([A[j] - Rb[i], A[i] - Rb[j]])
        edges = np.array([[d, e], [-d, -e]])
        parallel = shared or _unit_scale(normal) <= PARALLEL_TOL * nd * ne
        if not parallel:
            kind = "wedges"
        elif not shared and float(d @ e) < 0:
            kind = "everywhere"
        else:
            kind = "rays"
        if parallel:
            normal = np.zeros(3)
            offset = 0.0
        out.append(PairSet(cables=(i, j), kind=kind, normal=normal, offset=offset, apexes=apexes, edges=edges,
                           shared=shared))
    return out


def _clip_param(p0: np.ndarray, v: np.ndarray, t0: float, t1: float, bounds) -> tuple | None:
    """Liang-Barsky: the part t in [t0, t1] of p0 + t v (2-D) inside the bounds box, or None."""
    xmin, xmax, ymin, ymax = bounds
    for pk, vk, lo, hi in ((p0[0], v[0], xmin, xmax), (p0[1], v[1], ymin, ymax)):
        if vk == 0.0:
            if pk < lo or pk > hi:
                return None
            continue
        a, b = (lo - pk) / vk, (hi - pk) / vk
        if a > b:
            a, b = b, a
        t0, t1 = max(t0, a), min(t1, b)
        if t0 > t1:
            return None
    return t0, t1


def _clip_polygon(poly: np.ndarray, a: np.ndarray, b: float) -> np.ndarray:
    """Sutherland-Hodgman: the part of a convex polygon (k, 2) where a . x <= b."""
    if len(poly) == 0:
        return poly
    s = poly @ a - b
    out = []
    k = len(poly)
    for n in range(k):
        p, q, sp, sq = poly[n], poly[(n + 1) % k], s[n], s[(n + 1) % k]
        if sp <= 0:
            out.append(p)
        if (sp < 0 < sq) or (sq < 0 < sp):
            out.append(p + (q - p) * (sp / (sp - sq)))
    return np.array(out).reshape(-1, 2)


def _box(bounds) -> np.ndarray:
    xmin, xmax, ymin, ymax = bounds
    return np.array([[xmin, ymin], [xmax, ymin], [xmax, ymax], [xmin, ymax]], dtype=float)


def _wedge_polygon(apex: np.ndarray, e1: np.ndarray, e2: np.ndarray, bounds) -> np.ndarray:
    """A horizontal wedge apex + alpha e1 + beta e2 (alpha, beta >= 0) clipped to the bounds (2-D)."""
    poly = _box(bounds)
    c, a1, a2 = apex[:2], e1[:2], e2[:2]
    cross = a1[0] * a2[1] - a1[1] * a2[0]
    if cross < 0:
        a1, a2, cross = a2, a1, -cross
    # inside: left of the ray along a1, right of the ray along a2 (counter-clockwise from a1)
    for edge, sign in ((a1, 1.0), (a2, -1.0)):
        normal = -sign * np.array([-edge[1], edge[0]])  # keep sign * cross(edge, x - c) >= 0
        poly = _clip_polygon(poly, normal, float(normal @ c))
    return poly


def _wedge_section(apex, e1, e2, z: float, bounds, ztol: float) -> InterferenceSegment | None:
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
        t = _clip_param(p0, np.zeros(2), 0.0, 0.0, bounds)
        return None if t is None else InterferenceSegment((), "point", np.array([p0, p0], dtype=float))
    t = _clip_param(p0, v, t0, t1, bounds)
    if t is None:
        return None
    pts = np.array([p0 + t[0] * v, p0 + t[1] * v], dtype=float)
    return InterferenceSegment((), "point" if t[0] == t[1] else "segment", pts)


def interference_segments(robot, z: float, rotation=None, bounds=None, sets=None) -> list[InterferenceSegment]:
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
            out.append(InterferenceSegment(s.cables, "everywhere", _box(bounds)))
            continue
        for apex, (e1, e2) in zip(s.apexes, s.edges):
            piece = _wedge_section(apex, e1, e2, float(z), bounds, ztol)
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
        s = np.where(denom > 1e-14 * a * e, np.clip((b * f - c * e) / np.maximum(denom, tiny), 0.0, 1.0), 0.0)
        t = np.where(e > tiny, (b * s + f) / np.maximum(e, tiny), 0.0)
        low, high = t < 0.0, t > 1.0
        s = np.where(low, np.clip(-c / np.maximum(a, tiny), 0.0, 1.0), np.where(high, np.clip((b - c) / np.maximum(a, tiny), 0.0, 1.0), s))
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
        if np.linalg.norm(A[i] - A[j]) <= scale:  # shared anchor: from A, how far apart the cables run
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


def interfering_pairs(robot, positions, rotation=None, radius: float = 0.0, tol: float = 1e-9) -> np.ndarray:
    """Which cable pairs touch at each position: (n, P) bool, pairs in :func:`interference_sets` order.

    Touching means a distance between the cables of at most ``2 radius + tol L`` (L the
    robot's length scale, ``tol`` dimensionless).
    """
    r = check_radius(radius)
    return pair_distance(robot, positions, rotation) <= 2.0 * r + tol * robot.length_scale


# -- strips (cable radius) -------------------------------------------------------------------
#: Grid steps across a strip's band per cable radius; vertices are then bisected onto the
#: exact level set dist = 2 r.
STRIP_STEPS_PER_RADIUS = 2
#: Bisection steps of a strip vertex along its grid edge (2**-40 of a step).
STRIP_BISECTIONS = 40
#: Most grid points per pair and cross-section (the step grows beyond).
STRIP_MAX_POINTS = 400_000


def interference_strips(robot, z: float, radius: float, rotation=None, bounds=None, sets=None, within=None) -> list:
    """Cross-sections at height ``z`` of every pair's thickened touching set
    ``{p : dist(cable_i, cable_j) <= 2 radius}``, as shapely polygons clipped to ``bounds``.

    How exact: the distance is exact (:func:`segment_distance`); the region is found in an
    exact band (``|n . p + c| <= 2 r max |(p - a_i) x (p - a_j)|`` over the bounds, a
    lower bound of the line distance), on a grid aligned with the plane's trace with
    ``STRIP_STEPS_PER_RADIUS`` steps per radius across it, contoured (contourpy) and each
    vertex bisected onto dist = 2 r along its grid edge to 2**-40 of a step.  Between
    vertices the boundary is a chord: its distance to the exact conic pieces is below
    h² κ / 8 for a step h and curvature κ; features narrower than a grid step can be
    missed.  Pairs with a shared end point are not thickened (they always touch there);
    "rays" pairs (trapezoid legs) are gridded in a window about where their rays cross
    the plane, doubled until the cables are apart on its border.  A grid holds at most
    ``STRIP_MAX_POINTS`` points (the step grows beyond): at the one height where a pair's
    plane is horizontal (a flat face), a long thin strip can then be coarser than r.
    ``within`` (a shapely geometry, e.g. the WCW cross-section) restricts the work to the
    part of each band that meets it (strips elsewhere are not returned).

    Returns
    -------
    list of (cables (i, j) 0-based, shapely Polygon or MultiPolygon), non-empty ones only.
    """
    import shapely

    r = check_radius(radius)
    if r == 0:
        return []
    R = as_rotation(np.eye(3) if rotation is None else rotation)
    if bounds is None:
        bounds = default_bounds(robot, R)
    sets = interference_sets(robot, R) if sets is None else sets
    A, Rb = robot.base, robot.platform @ R.T
    corners = np.column_stack([_box(bounds), np.full(4, float(z))])
    box = shapely.box(bounds[0], bounds[2], bounds[1], bounds[3])
    out = []
    for s in sets:
        i, j = s.cables
        if s.shared:
            continue
        if s.kind == "everywhere":
            out.append(((i, j), box))
            continue
        a_i, a_j = A[i] - Rb[i], A[j] - Rb[j]
        extent = None
        if s.kind == "wedges":
            M = max(float(np.linalg.norm(np.cross(c - a_i, c - a_j))) for c in corners)
            n = s.normal
            band = 2.0 * r * M  # |n . p + c| within this where the strip can be
            nxy = float(np.hypot(n[0], n[1]))
            level = float(n[2] * z + s.offset)
            if nxy <= PARALLEL_TOL * np.linalg.norm(n):
                if abs(level) > band:
                    continue
                origin, along, across, half = None, None, None, None
            else:
                along = np.array([-n[1], n[0]]) / nxy
                across = np.array([n[0], n[1]]) / nxy
                origin = -level / nxy * across  # n_xy . x + level = 0
                half = band / nxy
                if within is not None:  # only the part of the band that meets the region
                    t = (_box(bounds) - origin) @ along
                    ends = [origin + t.min() * along, origin + t.max() * along]
                    strip = shapely.Polygon([ends[0] - half * across, ends[1] - half * across,
                                             ends[1] + half * across, ends[0] + half * across])
                    part = strip.intersection(within)
                    if part.is_empty or part.area == 0:
                        continue
                    xy = np.concatenate([np.asarray(g.exterior.coords) for g in getattr(part, "geoms", [part])
                                         if g.geom_type == "Polygon"])
                    extent = (float(((xy - origin) @ along).min()), float(((xy - origin) @ along).max()),
                              max(-half, float(((xy - origin) @ across).min())), min(half, float(((xy - origin) @ across).max())))
        else:  # rays: a window about where they cross this plane, grown until its border is clear
            window = _ray_window(s, A[i], Rb[i], A[j], Rb[j], float(z), r, bounds)
            if window is None or (within is not None and not shapely.box(window[0], window[2], window[1], window[3]).intersects(within)):
                continue
            geom = _strip_grid(robot, A[i], Rb[i], A[j], Rb[j], float(z), r, window, None, None, None, None)
            if geom is not None and not geom.is_empty:
                geom = geom.intersection(box)
                if not geom.is_empty and geom.area > 0:
                    out.append(((i, j), geom))
            continue
        geom = _strip_grid(robot, A[i], Rb[i], A[j], Rb[j], float(z), r, bounds, origin,
                           None if origin is None else along, None if origin is None else across,
                           None if origin is None else half, extent)
        if geom is not None and not geom.is_empty:
            geom = geom.intersection(box)
            if not geom.is_empty and geom.area > 0:
                out.append(((i, j), geom))
    return out


def _ray_window(s, Ai, Rbi, Aj, Rbj, z, r, bounds):
    """Box about the points where a pair's rays cross the plane z (their thickening lies
    about them), doubled until the distance exceeds 2 r on its border; None when the rays
    miss the plane (or the bounds) and the cables are apart there."""
    xmin, xmax, ymin, ymax = bounds
    size = max(xmax - xmin, ymax - ymin)
    far = (xmin - 100 * size, xmax + 100 * size, ymin - 100 * size, ymax + 100 * size)
    pts = []
    for apex, (e1, e2) in zip(s.apexes, s.edges):
        piece = _wedge_section(apex, e1, e2, z, far, 0.0)
        if piece is not None and np.all(np.isfinite(piece.points)):
            pts.append(piece.points)
        if xmin <= apex[0] <= xmax and ymin <= apex[1] <= ymax:  # a ray's end just off the plane
            pts.append(apex[None, :2])
    if not pts:
        return None
    pts = np.concatenate(pts)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    w = 16 * r
    reach = 2 * max(xmax - xmin, ymax - ymin) + float(np.max(np.abs(pts - [xmin, ymin])))
    while True:
        win = (max(xmin, lo[0] - w), min(xmax, hi[0] + w), max(ymin, lo[1] - w), min(ymax, hi[1] + w))
        if win[0] >= win[1] or win[2] >= win[3]:
            if w > reach:
                return None
            w *= 2
            continue
        t = np.linspace(0, 1, 257)
        border = np.concatenate([np.column_stack([win[0] + t * (win[1] - win[0]), np.full_like(t, y)]) for y in win[2:]] +
                                [np.column_stack([np.full_like(t, x), win[2] + t * (win[3] - win[2])]) for x in win[:2]])
        p = np.column_stack([border, np.full(len(border), z)])
        clear = np.all(segment_distance(Ai, p + Rbi, Aj, p + Rbj) > 2 * r)
        if clear or win == bounds:
            return win
        w *= 2


def _strip_grid(robot, Ai, Rbi, Aj, Rbj, z, r, bounds, origin, along, across, half, extent=None):
    """The region dist <= 2 r in the plane z on a grid (world box, or a band about a line)."""
    import shapely
    from contourpy import contour_generator

    xmin, xmax, ymin, ymax = bounds
    if origin is None:  # the whole box
        origin = np.array([xmin, ymin])
        along, across = np.array([1.0, 0.0]), np.array([0.0, 1.0])
        t_lo, t_hi, s_lo, s_hi = 0.0, xmax - xmin, 0.0, ymax - ymin
    elif extent is not None:  # a given part of the band
        t_lo, t_hi, s_lo, s_hi = extent
    else:  # the band's extent along the line, inside the box
        rel = _box(bounds) - origin
        t = rel @ along
        t_lo, t_hi = float(t.min()), float(t.max())
        s_lo, s_hi = -half, half
    h = r / STRIP_STEPS_PER_RADIUS
    nt = max(int(np.ceil((t_hi - t_lo) / h)) + 1, 3)
    ns = max(int(np.ceil((s_hi - s_lo) / h)) + 1, 3)
    if nt * ns > STRIP_MAX_POINTS:
        grow = np.sqrt(nt * ns / STRIP_MAX_POINTS)
        nt, ns = max(int(nt / grow), 3), max(int(ns / grow), 3)
    ts, ss = np.linspace(t_lo, t_hi, nt), np.linspace(s_lo, s_hi, ns)

    ai, aj = Ai - Rbi, Aj - Rbj
    normal = np.cross(Rbj - Rbi, Aj - Ai)
    offset = float((Aj - Ai) @ np.cross(Rbi - Ai, Rbj - Ai))

    def excess(t, s):
        """dist - 2 r where the lines' distance (a lower bound) allows a touch, else that bound - 2 r
        (same sign, cheaper)."""
        xy = origin + t[..., None] * along + s[..., None] * across
        p = np.concatenate([xy, np.full(xy.shape[:-1] + (1,), z)], axis=-1).reshape(-1, 3)
        u, v = p - ai, p - aj
        cx = u[:, 1] * v[:, 2] - u[:, 2] * v[:, 1]
        cy = u[:, 2] * v[:, 0] - u[:, 0] * v[:, 2]
        cz = u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]
        with np.errstate(divide="ignore", invalid="ignore"):
            bound = np.abs(p @ normal + offset) / np.sqrt(cx * cx + cy * cy + cz * cz)
        bound = np.where(np.isfinite(bound), bound, 0.0)
        out = bound - 2.0 * r
        near = np.flatnonzero(out <= 0)
        if len(near):
            q = p[near]
            out[near] = segment_distance(Ai, q + Rbi, Aj, q + Rbj) - 2.0 * r
        return out.reshape(xy.shape[:-1])

    T, S = np.meshgrid(ts, ss)
    F = excess(T, S)
    if not np.any(F <= 0):
        return None
    gen = contour_generator(ts, ss, F, fill_type="OuterOffset")
    points, offsets = gen.filled(float(F.min()) - 1.0, 0.0)
    polys = []
    dt, ds = ts[1] - ts[0], ss[1] - ss[0]
    for pts, offs in zip(points, offsets):
        pts = _snap(pts, ts, ss, dt, ds, excess)
        rings = [pts[offs[k]:offs[k + 1]] for k in range(len(offs) - 1)]
        world = [origin + rg[:, :1] * along + rg[:, 1:] * across for rg in rings]
        polys.append(shapely.make_valid(shapely.Polygon(world[0], world[1:])))
    return shapely.union_all(polys)


def _snap(pts: np.ndarray, ts, ss, dt: float, ds: float, excess) -> np.ndarray:
    """Bisect each contour vertex onto excess = 0 along the grid edge it lies on."""
    pts = pts.copy()
    ct = (pts[:, 0] - ts[0]) / dt
    on_column = np.abs(ct - np.round(ct)) < 1e-6
    # vertices on a column move in s between the rows around them, the others in t
    for col, step, axis in ((on_column, ds, 1), (~on_column, dt, 0)):
        if not np.any(col):
            continue
        grid = ss if axis == 1 else ts
        v = pts[col, axis]
        k = np.clip(np.floor((v - grid[0]) / step), 0, len(grid) - 2)
        lo, hi = grid[0] + k * step, grid[0] + (k + 1) * step
        other = pts[col, 1 - axis]

        def f(x):
            return excess(other, x) if axis == 1 else excess(x, other)

        flo = f(lo)
        ok = (flo <= 0) != (f(hi) <= 0)
        for _ in range(STRIP_BISECTIONS):
            mid = 0.5 * (lo + hi)
            fm = f(mid)
            same = (fm <= 0) == (flo <= 0)
            lo, flo = np.where(same, mid, lo), np.where(same, fm, flo)
            hi = np.where(same, hi, mid)
        pts[col, axis] = np.where(ok, 0.5 * (lo + hi), v)
    return pts
