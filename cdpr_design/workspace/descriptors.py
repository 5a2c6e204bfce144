"""Shape descriptors of the set workspace: topology, mean closure margin, task box."""

from __future__ import annotations

import numpy as np

from ..closure import closure_margin
from .events import loop_type
from .records import geometry

__all__ = ["topology", "mean_margin", "task_box_fit", "rect_scale", "golden_minimum"]


def topology(records, ranges) -> tuple[int, int]:
    """3-D components and holes from slice connectivity.

    Loops of consecutive slices are connected when they overlap, or, inside one
    non-empty z-interval of ``ranges``, when they are of one type that no other loop of
    either slice has: between heights where the type does not change the loops deform
    continuously (a thin tip can move sideways by more than its width between them).
    """
    import shapely

    parent: dict = {}

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    counts = []
    for want_hole in (False, True):
        parent.clear()
        prev, z_prev = [], None
        for k, rec in enumerate(sorted(records, key=lambda r: r.z)):
            polys = [
                (k, i, shapely.Polygon(p), loop_type(hole, c))
                for i, (p, hole, c) in enumerate(rec.loops)
                if hole == want_hole and len(p) >= 3
            ]
            for key in polys:
                parent[key[:2]] = key[:2]
            kinds = [a[3] for a in polys + prev]
            along = z_prev is not None and any(lo <= z_prev and rec.z <= hi for lo, hi in ranges)
            for a in polys:
                for b in prev:
                    if a[2].intersects(b[2]) or (
                        along and a[3] == b[3] and kinds.count(a[3]) == 2
                    ):
                        ra, rb = find(a[:2]), find(b[:2])
                        if ra != rb:
                            parent[ra] = rb
            prev, z_prev = polys, rec.z
        counts.append(len({find(k) for k in parent}))
    return counts[0], counts[1]


def mean_margin(robot, Rs, set_records, samples: int, seed: int) -> float | None:
    """Mean over positions sampled uniformly in the set workspace of min_j margin_j."""
    import shapely

    recs = [r for r in set_records if r.area > 0]
    if not recs:
        return None
    rng = np.random.default_rng(seed)
    w = np.array([r.area for r in recs])
    picks = rng.choice(len(recs), size=samples, p=w / w.sum())
    pts = []
    for k in picks:
        g = geometry(recs[k]) if recs[k].orientation_id == -1 else None
        g = (
            g
            if g is not None and not g.is_empty
            else shapely.MultiPolygon([shapely.Polygon(p) for p, h, _ in recs[k].loops if not h])
        )
        x0, y0, x1, y1 = g.bounds
        for _ in range(1000):
            x, y = rng.uniform(x0, x1), rng.uniform(y0, y1)
            if g.contains(shapely.Point(x, y)):
                pts.append((x, y, recs[k].z))
                break
    if not pts:
        return None
    pts = np.array(pts)
    margins = np.min([closure_margin(robot, pts, R) for R in Rs], axis=0)
    return float(np.mean(margins))


def rect_scale(geom, c: np.ndarray, h: np.ndarray) -> float:
    """Largest t with the rectangle ``c ± t h`` [m] inside ``geom`` (0 if c is not inside).

    The smallest distance, in the norm ``max(|dx| / h_x, |dy| / h_y)``, from c to the
    segments of the boundary (a convex piecewise-linear function on each segment:
    its minimum is at an end or where the two terms are equal).
    """
    import shapely

    if geom.is_empty or not geom.contains(shapely.Point(*c)):
        return 0.0
    rings = [
        r
        for poly in getattr(geom, "geoms", [geom])
        if poly.geom_type == "Polygon"
        for r in (poly.exterior, *poly.interiors)
    ]
    q = [(np.asarray(r.coords) - c) / h for r in rings]
    p0 = np.concatenate([x[:-1] for x in q])
    d = np.concatenate([np.diff(x, axis=0) for x in q])
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.column_stack(
            [
                np.zeros(len(d)),
                np.ones(len(d)),
                (p0[:, 1] - p0[:, 0]) / (d[:, 0] - d[:, 1]),
                (-p0[:, 1] - p0[:, 0]) / (d[:, 0] + d[:, 1]),
            ]
        )
    t = np.clip(np.nan_to_num(t, nan=0.0, posinf=0.0, neginf=0.0), 0.0, 1.0)
    pts = p0[:, None, :] + t[..., None] * d[:, None, :]
    return float(np.abs(pts).max(axis=-1).min())


#: Golden-section steps refining the task box's binding height (the bracket shrinks
#: by 0.618 per step).
GOLDEN_STEPS = 20


def task_box_fit(box: np.ndarray, geometry, heights, ranges) -> tuple[bool, float]:
    """Whether the task box fits, and the largest scale about its centre that does.

    With f(z) the largest scale of the box's rectangle inside the set cross-section at
    z (0 outside the workspace), the largest scale is ``inf_z max(f(z), |z - c_z| / h_z)``
    (c the box's centre, h its half-sizes [m]).  Outside the non-empty ``ranges`` it is
    the distance term; inside, it is minimised over the traced ``heights``, then by a
    golden-section search between the neighbours of the best one (``geometry(z)``
    traces what it needs).
    """
    c = (box[0::2] + box[1::2]) / 2
    h = np.maximum((box[1::2] - box[0::2]) / 2, 1e-12 * max(float(np.abs(box).max()), 1.0))
    inside = [r for r in ranges if r[0] <= c[2] <= r[1]]
    if not inside:
        return False, 0.0
    lo, hi = inside[0]
    best = min(c[2] - lo, hi - c[2]) / h[2]  # just outside the workspace

    def psi(z):
        return max(rect_scale(geometry(z), c[:2], h[:2]), abs(z - c[2]) / h[2])

    zs = sorted({lo, hi, *(z for z in heights if lo <= z <= hi)})
    vals = [psi(z) for z in zs]
    k = int(np.argmin(vals))
    scale = min(
        best,
        vals[k],
        golden_minimum(psi, zs[max(k - 1, 0)], zs[min(k + 1, len(zs) - 1)], GOLDEN_STEPS),
    )
    return bool(scale > 1), float(scale)


def golden_minimum(f, a: float, b: float, steps: int, stop_below: float = -np.inf) -> float:
    """The smallest value of ``f`` seen by a golden-section search on [a, b] (``steps``
    steps; the bracket shrinks by 0.618 per step), stopping once a value is at most
    ``stop_below``."""
    g = (np.sqrt(5) - 1) / 2
    x1, x2 = b - g * (b - a), a + g * (b - a)
    f1, f2 = f(x1), f(x2)
    for _ in range(steps):
        if min(f1, f2) <= stop_below:
            break
        if f1 <= f2:
            b, x2, f2 = x2, x1, f1
            x1 = b - g * (b - a)
            f1 = f(x1)
        else:
            a, x1, f1 = x1, x2, f2
            x2 = a + g * (b - a)
            f2 = f(x2)
    return float(min(f1, f2))
