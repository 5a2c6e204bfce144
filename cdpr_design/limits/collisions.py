"""Cable-platform and cable-frame collisions, exact.

A convex body ``B = {x : N x <= c}`` (outward normals N).  A cable leaves the point
``o`` towards ``e``; it **cuts** B when the segment ``(o, e]`` meets B's interior.  The
set of far ends ``e`` that cut B is polyhedral (:func:`cutting_ends`):

* ``o`` inside B: every e (the cable starts inside the body: ``always``).
* ``o`` on B's surface, on the faces K: ``N_K (e - o) < 0``: the interior of B's
  tangent cone at o.  A cable leaving along a face (``N_k (e - o) = 0``) is a tangency,
  not a collision.
* ``o`` outside B: ``e`` in the interior of the cone from o over B (the planes of the
  facets of conv(B ∪ {o}) through o) and beyond the faces of B that o sees
  (``N_k e < c_k`` for ``N_k o > c_k``).

**Platform** (cable i, body P in the platform frame: the convex hull of the attachments,
or the robot file's ``platform_body`` box): in platform-centred world axes the cable
runs from ``o = R b_i`` towards ``e = A_i - p`` and the body is ``R P``; so the forbidden
positions ``{p : G (A_i - p) < g}`` form a polyhedron.  **Frame** (a box ``F`` of the
robot file's ``frame_body``, fixed): from ``o = A_i`` towards ``e = p + R b_i``:
``{p : G (p + R b_i) < g}``.  Cross-sections are convex polygons (:func:`forbidden_polygons`),
clipped to the bounds exactly (half-plane clipping).

A flat platform (coplanar attachments, no box given) has no interior: cables can only
graze it, so it yields no collisions (stated in :attr:`Body.flat`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..rotation import as_rotation
from ..section.trace import default_bounds
from .clipping import bounds_corners, clip_polygon

__all__ = [
    "Body",
    "Polyhedron",
    "platform_body",
    "frame_bodies",
    "cutting_ends",
    "collision_polyhedra",
    "forbidden_polygons",
    "collides",
    "SURFACE_TOL",
]

#: A point is on a face when |N_k x - c_k| <= SURFACE_TOL times the body's size.
SURFACE_TOL = 1e-9


@dataclass(frozen=True)
class Body:
    """A convex body ``{x : normals x <= offsets}`` [m] with its vertices (k, 3).

    Attributes
    ----------
    normals : np.ndarray
        (f, 3), unit
    offsets : np.ndarray
        (f,)
    vertices : np.ndarray
        (k, 3)
    name : str
    flat : bool
        No interior: never cut
    """

    normals: np.ndarray  # (f, 3), unit
    offsets: np.ndarray  # (f,)
    vertices: np.ndarray  # (k, 3)
    name: str
    flat: bool = False  # no interior: never cut

    @property
    def size(self) -> float:
        return float(np.ptp(self.vertices, axis=0).max()) if len(self.vertices) else 0.0

    def rotated(self, R: np.ndarray) -> "Body":
        return Body(self.normals @ R.T, self.offsets, self.vertices @ R.T, self.name, self.flat)


@dataclass(frozen=True)
class Polyhedron:
    """Forbidden positions ``{p : H p < h}`` [m] of one cable against one body.

    ``always``: every position (the cable starts inside the body); H has no rows then.

    Attributes
    ----------
    cable : int
        0-based
    body : str
        "platform" or "frame 1", "frame 2", ...
    H : np.ndarray
        (k, 3)
    h : np.ndarray
        (k,)
    always : bool
    """

    cable: int  # 0-based
    body: str  # "platform" or "frame 1", "frame 2", ...
    H: np.ndarray  # (k, 3)
    h: np.ndarray  # (k,)
    always: bool = False


def _box_body(box: np.ndarray, name: str) -> Body:
    lo, hi = np.asarray(box[0], dtype=float), np.asarray(box[1], dtype=float)
    N = np.vstack([np.eye(3), -np.eye(3)])
    c = np.concatenate([hi, -lo])
    corners = np.array(
        [[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
    )
    return Body(N, c, corners, name)


def _hull_body(points: np.ndarray, name: str) -> Body:
    from scipy.spatial import ConvexHull

    pts = np.asarray(points, dtype=float)
    centred = pts - pts.mean(axis=0)
    sv = np.linalg.svd(centred, compute_uv=False)
    size = float(np.ptp(pts, axis=0).max())
    if len(pts) < 4 or sv[-1] <= SURFACE_TOL * max(size, 1e-300) * np.sqrt(len(pts)):
        return Body(np.zeros((0, 3)), np.zeros(0), pts, name, flat=True)
    hull = ConvexHull(pts)
    eq = hull.equations  # n . x + off <= 0 inside, unit n
    keys = np.round(
        np.column_stack([eq[:, :3], eq[:, 3] / max(size, 1e-300)]) * 1e9
    )  # merge coplanar triangles
    _, first = np.unique(keys, axis=0, return_index=True)
    eq = eq[np.sort(first)]
    return Body(eq[:, :3], -eq[:, 3], pts[hull.vertices], name)


def platform_body(robot) -> Body:
    """The platform's body in the platform frame: the
    robot file's box, else the attachments' hull."""
    if getattr(robot, "platform_body", None) is not None:
        return _box_body(robot.platform_body, "platform")
    return _hull_body(robot.platform, "platform")


def frame_bodies(robot) -> list[Body]:
    """The robot file's frame boxes (world frame), named "frame 1", "frame 2", ..."""
    boxes = getattr(robot, "frame_bodies", None)
    return (
        [] if boxes is None else [_box_body(b, f"frame {k}") for k, b in enumerate(boxes, start=1)]
    )


def cutting_ends(origin: np.ndarray, body: Body) -> tuple[np.ndarray, np.ndarray] | str:
    """The far ends ``e`` for which the segment ``(origin, e]`` cuts the body's interior.

    Returns (G (k, 3), g (k,)) with the set ``{e : G e < g}``, or "always" (origin
    inside the body), or "never" (a flat body).
    """
    if body.flat:
        return "never"
    o = np.asarray(origin, dtype=float)
    tol = SURFACE_TOL * max(body.size, 1e-300)
    s = body.normals @ o - body.offsets
    if np.all(s < -tol):
        return "always"
    if np.all(s <= tol):  # on the surface: the open tangent cone
        active = s >= -tol
        G = body.normals[active]
        return G, G @ o
    from scipy.spatial import ConvexHull

    pts = np.vstack([body.vertices, o])
    hull = ConvexHull(pts)
    eq = hull.equations
    through = np.abs(eq[:, :3] @ o + eq[:, 3]) <= tol
    visible = s > tol
    G = np.vstack([eq[through, :3], body.normals[visible]])
    g = np.concatenate([-eq[through, 3], body.offsets[visible]])
    return G, g


def collision_polyhedra(robot, rotation=None) -> list[Polyhedron]:
    """Forbidden-position polyhedra of every cable against the platform and each frame body."""
    R = as_rotation(np.eye(3) if rotation is None else rotation)
    Rb = robot.platform @ R.T
    A = robot.base
    out = []
    body = platform_body(robot).rotated(R)
    for i in range(robot.m):
        cut = cutting_ends(Rb[i], body)  # e = A_i - p:  G (A_i - p) < g  <=>  -G p < g - G A_i
        if isinstance(cut, str):
            if cut == "always":
                out.append(Polyhedron(i, "platform", np.zeros((0, 3)), np.zeros(0), always=True))
            continue
        G, g = cut
        out.append(Polyhedron(i, "platform", -G, g - G @ A[i]))
    for frame in frame_bodies(robot):
        for i in range(robot.m):
            cut = cutting_ends(A[i], frame)  # e = p + R b_i:  G p < g - G R b_i
            if isinstance(cut, str):
                if cut == "always":
                    out.append(
                        Polyhedron(i, frame.name, np.zeros((0, 3)), np.zeros(0), always=True)
                    )
                continue
            G, g = cut
            out.append(Polyhedron(i, frame.name, G, g - G @ Rb[i]))
    return out


def forbidden_polygons(robot, z: float, rotation=None, bounds=None, polyhedra=None) -> list:
    """Cross-sections at height z [m] of the forbidden polyhedra, clipped to the bounds.

    Returns
    -------
    list of (Polyhedron, (k, 2) convex polygon [m], counter-clockwise), non-empty ones only.
    """
    if bounds is None:
        bounds = default_bounds(robot, rotation)
    polyhedra = collision_polyhedra(robot, rotation) if polyhedra is None else polyhedra
    out = []
    for ph in polyhedra:
        poly = bounds_corners(bounds)
        for a, b in zip(ph.H[:, :2], ph.h - ph.H[:, 2] * float(z)):
            if not np.any(a):
                if b <= 0:
                    poly = np.zeros((0, 2))
                continue
            poly = clip_polygon(poly, a, float(b))
            if len(poly) < 3:
                break
        if len(poly) >= 3 and abs(_area(poly)) > 0:
            out.append((ph, poly))
    return out


def _area(poly: np.ndarray) -> float:
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def collides(robot, positions, rotation=None, polyhedra=None) -> np.ndarray:
    """Which cables cut a body at each position: (n, m) bool (platform or any frame body)."""
    p = np.atleast_2d(np.asarray(positions, dtype=float))
    polyhedra = collision_polyhedra(robot, rotation) if polyhedra is None else polyhedra
    hit = np.zeros((len(p), robot.m), dtype=bool)
    for ph in polyhedra:
        inside = np.ones(len(p), dtype=bool) if ph.always else np.all(p @ ph.H.T < ph.h, axis=1)
        hit[:, ph.cable] |= inside
    return hit
