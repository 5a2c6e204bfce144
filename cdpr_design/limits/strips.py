"""Interference with a cable radius: the cross-sections of each pair's thickened touching set.

Two cables of radius r interfere where their distance is at most 2 r
(:func:`.interference.pair_distance`): about the touching wedges of
:mod:`.interference`, a band in each cross-section.  :func:`interference_strips` finds
those bands as polygons on a grid along the pair's plane, each vertex bisected onto the
exact distance.
"""

from __future__ import annotations

import numpy as np

from ..rotation import as_rotation
from ..section.trace import default_bounds
from .clipping import bounds_corners
from .interference import (
    PARALLEL_TOL,
    check_radius,
    interference_sets,
    segment_distance,
    wedge_section,
)

__all__ = ["interference_strips", "STRIP_STEPS_PER_RADIUS", "STRIP_BISECTIONS", "STRIP_MAX_POINTS"]

#: Grid steps across a strip's band per cable radius; vertices are then bisected onto the
#: exact level set dist = 2 r.
STRIP_STEPS_PER_RADIUS = 2
#: Bisection steps of a strip vertex along its grid edge (2**-40 of a step).
STRIP_BISECTIONS = 40
#: Most grid points per pair and cross-section (the step grows beyond).
STRIP_MAX_POINTS = 400_000


def interference_strips(
    robot, z: float, radius: float, rotation=None, bounds=None, sets=None, within=None
) -> list:
    """Cross-sections at height ``z`` of every pair's thickened touching set
    ``{p : dist(cable_i, cable_j) <= 2 radius}``, as shapely polygons clipped to ``bounds``.

    How exact: the distance is exact (:func:`.interference.segment_distance`); the region is found
    in an exact band (``|n . p + c| <= 2 r max |(p - a_i) x (p - a_j)|`` over the bounds, a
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
    corners = np.column_stack([bounds_corners(bounds), np.full(4, float(z))])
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
                    t = (bounds_corners(bounds) - origin) @ along
                    ends = [origin + t.min() * along, origin + t.max() * along]
                    strip = shapely.Polygon(
                        [
                            ends[0] - half * across,
                            ends[1] - half * across,
                            ends[1] + half * across,
                            ends[0] + half * across,
                        ]
                    )
                    part = strip.intersection(within)
                    if part.is_empty or part.area == 0:
                        continue
                    xy = np.concatenate(
                        [
                            np.asarray(g.exterior.coords)
                            for g in getattr(part, "geoms", [part])
                            if g.geom_type == "Polygon"
                        ]
                    )
                    extent = (
                        float(((xy - origin) @ along).min()),
                        float(((xy - origin) @ along).max()),
                        max(-half, float(((xy - origin) @ across).min())),
                        min(half, float(((xy - origin) @ across).max())),
                    )
        else:  # rays: a window about where they cross this plane, grown until its border is clear
            window = _ray_window(s, A[i], Rb[i], A[j], Rb[j], float(z), r, bounds)
            if window is None or (
                within is not None
                and not shapely.box(window[0], window[2], window[1], window[3]).intersects(within)
            ):
                continue
            geom = _strip_grid(
                robot, A[i], Rb[i], A[j], Rb[j], float(z), r, window, None, None, None, None
            )
            if geom is not None and not geom.is_empty:
                geom = geom.intersection(box)
                if not geom.is_empty and geom.area > 0:
                    out.append(((i, j), geom))
            continue
        geom = _strip_grid(
            robot,
            A[i],
            Rb[i],
            A[j],
            Rb[j],
            float(z),
            r,
            bounds,
            origin,
            None if origin is None else along,
            None if origin is None else across,
            None if origin is None else half,
            extent,
        )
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
        piece = wedge_section(apex, e1, e2, z, far, 0.0)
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
        win = (
            max(xmin, lo[0] - w),
            min(xmax, hi[0] + w),
            max(ymin, lo[1] - w),
            min(ymax, hi[1] + w),
        )
        if win[0] >= win[1] or win[2] >= win[3]:
            if w > reach:
                return None
            w *= 2
            continue
        t = np.linspace(0, 1, 257)
        border = np.concatenate(
            [
                np.column_stack([win[0] + t * (win[1] - win[0]), np.full_like(t, y)])
                for y in win[2:]
            ]
            + [
                np.column_stack([np.full_like(t, x), win[2] + t * (win[3] - win[2])])
                for x in win[:2]
            ]
        )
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
        rel = bounds_corners(bounds) - origin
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
        """dist - 2 r where the lines' distance (a lower bound) allows a touch, else that bound - 2
        r (same sign, cheaper)."""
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
        rings = [pts[offs[k] : offs[k + 1]] for k in range(len(offs) - 1)]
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
