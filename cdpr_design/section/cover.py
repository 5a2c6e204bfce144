"""Certified discs of the point test, and the check of a traced cross-section by them.

Candidate lines find the curves of every piece of a cross-section they cross; a piece
between two lines (an island at the end of a z-extent) is missed whole, and no check
on the traced loops can see it.  This module proves where the traced loops and the
point test agree, square by square, with nothing sampled between.

**Certified radius** (:func:`certified_radius`).  At a point p of a plane, Theorem 1
decides from the signs of the curves f_S (:mod:`.classify`).  Each f_S keeps its sign on
the disc of radius r_S about p given by |f(p + h) − f(p)| <= |∇f(p)| r + H r² / 2, H a
bound on the Hessian of f in the box:

* p outside: a hyperplane T is one-sided (its m − 5 sides agree); on the disc of radius
  min_j r_{T ∪ j} they keep agreeing, so the disc is outside.  The radius is the largest
  over the one-sided hyperplanes.
* p inside: every hyperplane has a column on each side; on the disc of radius
  min_T min(max_{j on +} r_{T ∪ j}, max_{j on −} r_{T ∪ j}) each keeps one on each side.

It is 0 on the boundary of the WCW and grows about linearly with the distance to it.
For a stack of orientations (the AND of their tests) it is the largest outside radius
of an orientation that excludes p, or the least inside radius.

**The check** (:func:`disagreements`).  Squares covering the box are split until a
disc holds each (the test's answer is one everywhere in it), down to ``FINEST``.
Squares within two diagonals of the traced boundary stop at ``NEAR``, where the
tracer's own checks apply, and so do squares inside the loops.  A square whose centre
the test and the loops classify differently is returned: a piece of the cross-section
(or a hole) that the loops miss lies there.  Nothing is sampled: a square not returned
is proved to agree, but for the band about the traced boundary, holes smaller than
``NEAR`` inside the loops, and the squares left unresolved at ``FINEST`` or by
``BUDGET`` (valleys where the discs shrink without the answer changing, a double line,
or a sliver narrower than ``FINEST``), which are returned apart.
"""

from __future__ import annotations

import numpy as np
import shapely

from . import kernels, poly
from .classify import hyperplanes

__all__ = ["certified_radius", "disagreements", "NEAR", "FINEST"]

#: Squares per side of the first cover (over the box's bounding square).
CELLS = 16
#: Half-size (local units) at and below which a square within two diagonals of the
#: traced boundary is left to the tracer's own checks, and one inside the loops is not split.
NEAR = 2e-3
#: Half-size (local units) below which a square is not split: counted as unresolved.
FINEST = 1e-5
#: Squares evaluated at most; the ones left are counted as unresolved.
BUDGET = 40_000
#: Relative rounding allowance of a curve's value (times the sum of its terms' magnitudes).
ROUNDING = 1e-13
#: Points per chunk of the numpy path (its sign arrays are chunk x C(m, 5) x (m - 5)).
_CHUNK = 1024


def _hessian_bound(C: np.ndarray, U: float) -> np.ndarray:
    """A bound on the Hessian's norm of the cubics C (..., 4, 4) on |u|, |v| <= U (Frobenius)."""
    a = np.abs(C)
    uu = 2 * a[..., 2, 0] + (6 * a[..., 3, 0] + 2 * a[..., 2, 1]) * U
    uv = a[..., 1, 1] + (2 * a[..., 2, 1] + 2 * a[..., 1, 2]) * U
    vv = 2 * a[..., 0, 2] + (2 * a[..., 1, 2] + 6 * a[..., 0, 3]) * U
    return np.sqrt(uu * uu + 2 * uv * uv + vv * vv)


def certified_radius(test, pts, reach: float, extent: float) -> tuple[np.ndarray, np.ndarray]:
    """The point test at pts (n, 2) (local) and a radius about each point on which its
    answer is the same, capped at ``reach``; the points' discs lie in |u|, |v| <=
    ``extent`` (where the Hessian is bounded).  ``test`` is a :class:`.classify.PointTest`.
    Returns (inside bool (n,), radius (n,) local units)."""
    pts = np.ascontiguousarray(np.asarray(pts, dtype=float).reshape(-1, 2))
    if test.compiled:
        return kernels.certified_radius(
            test.terms,
            test.fsign,
            _hessian_bound(test.C, extent),
            test.idx,
            test.perm,
            pts,
            float(reach),
            ROUNDING,
        )
    inside = np.ones(len(pts), dtype=bool)
    out_r = np.zeros(len(pts))
    in_r = np.full(len(pts), float(reach))
    idx, perm = hyperplanes(test.m)
    perm = perm.astype(np.int8)
    for a in range(0, len(pts), _CHUNK):
        p = pts[a : a + _CHUNK]
        for C, sign in zip(test.C, test.sign):
            ins, r_out, r_in = _one_orientation(C, sign, idx, perm, p, extent, reach)
            sl = slice(a, a + len(p))
            out_r[sl] = np.where(ins, out_r[sl], np.maximum(out_r[sl], r_out))
            in_r[sl] = np.minimum(in_r[sl], r_in)
            inside[sl] &= ins
    return inside, np.minimum(np.where(inside, in_r, out_r), reach)


def _one_orientation(C, sign, idx, perm, p, U, reach):
    """One orientation's test and radii (outside, inside) at points p: the numpy path."""
    val = poly.evaluate_grid(C, p[:, 0], p[:, 1]).T  # (n, n_s)
    gu = poly.evaluate_grid(poly.d_du(C), p[:, 0], p[:, 1]).T
    gv = poly.evaluate_grid(poly.d_dv(C), p[:, 0], p[:, 1]).T
    size = poly.evaluate_grid(np.abs(C), np.abs(p[:, 0]), np.abs(p[:, 1])).T
    g = np.hypot(gu, gv)
    H = _hessian_bound(C, U)
    f = np.maximum(np.abs(val) - ROUNDING * size, 0.0)
    r = 2 * f / np.maximum(g + np.sqrt(g * g + 2 * H * f), 1e-300)
    live = sign != 0
    r = np.where(live, r, np.inf)  # an identically zero curve is on its hyperplanes everywhere
    s = (np.sign(val) * sign).astype(np.int8)
    side = s[:, idx] * perm  # (n, C(m, 5), m - 5)
    pos, neg = side > 0, side < 0
    rj = r[:, idx]
    one_sided = ~(pos.any(axis=2) & neg.any(axis=2)) & (pos | neg).any(axis=2)
    rank = (s != 0).any(axis=1)
    inside = rank & ~one_sided.any(axis=1)
    r_out = np.max(
        np.where(one_sided, np.min(np.where(live[idx], rj, np.inf), axis=2), 0.0), axis=1
    )
    both = np.minimum(
        np.max(np.where(pos, rj, 0.0), axis=2), np.max(np.where(neg, rj, 0.0), axis=2)
    )
    dependent = ~live[idx].any(axis=1)  # hyperplanes whose curves all vanish: Theorem 1 skips them
    r_in = np.min(np.where(dependent[None, :], np.inf, both), axis=1)
    return inside, np.minimum(r_out, reach), np.minimum(r_in, reach)


def disagreements(
    test, corners, box, rings, *, near: float = NEAR, budget: int = BUDGET
) -> tuple[np.ndarray, np.ndarray]:
    """Centres (local (k, 2)) of squares where the traced loops ``rings`` (closed
    polylines, local (n_i, 2): counter-clockwise outer boundaries, clockwise holes) and
    the point test ``test`` disagree, in the box (a :class:`.lines.Box` with these
    ``corners``).  Squares are split until certified (:func:`certified_radius`), until
    within two diagonals of the traced boundary or inside the loops once at most
    ``near`` in half-size, or down to ``FINEST`` (or ``budget`` squares): a square whose
    centre's answer is not the loops', farther than a diagonal from their boundary, is
    returned.  Also returns the centres of the squares left unresolved farther than two
    diagonals from the boundary (along curves where the test's answer changes on a set of
    zero area, a double line, or about a sliver narrower than ``FINEST``)."""
    lo, hi = corners.min(axis=0), corners.max(axis=0)
    h = float(np.max(hi - lo)) / (2 * CELLS)
    reach = 2 * np.sqrt(2) * h
    extent = float(np.max(np.abs(np.r_[lo, hi]))) + 2 * reach
    rings = [np.asarray(r, dtype=float) for r in rings if len(r) >= 3]
    boundary = shapely.MultiLineString([np.vstack([r, r[:1]]) for r in rings]) if rings else None
    polygons = [shapely.polygons(r) for r in rings]
    signs = [1 if shapely.is_ccw(shapely.linearrings(r)) else -1 for r in rings]

    def traced(q):  # inside the traced loops (winding: outer loops +1, holes -1)
        w = np.zeros(len(q), dtype=int)
        for polygon, sgn in zip(polygons, signs):
            w += sgn * shapely.contains_xy(polygon, q[:, 0], q[:, 1])
        return w > 0

    if boundary is not None:
        shapely.prepare(
            boundary
        )  # indexed: dwithin on a prepared geometry is much faster than distance on long loops

    def beside(q, r):  # within r of the traced boundary
        if boundary is None or not len(q):
            return np.zeros(len(q), dtype=bool)
        return shapely.dwithin(boundary, shapely.points(q), r)

    mid = (lo + hi) / 2
    grid = h * (2 * np.arange(CELLS) + 1 - CELLS)
    q = mid + np.array(np.meshgrid(grid, grid, indexing="ij")).reshape(2, -1).T
    found, spent, unresolved = [np.zeros((0, 2))], 0, np.zeros((0, 2))
    while len(q):
        diag = np.sqrt(2) * h
        q = q[box(q, diag)]
        if h <= near:  # squares about the traced boundary: the tracer's own checks apply
            q = q[~beside(q, 2 * diag)]
        if spent + len(q) > budget or h < FINEST:
            unresolved = q[~beside(q, 2 * diag)] if h > near else q
            break
        spent += len(q)
        inside, r = certified_radius(test, q, reach, extent)
        held = traced(q)
        wrong = (inside != held) & box(q, 0.0)  # the test's answer at the centre is exact
        wrong[wrong] = ~beside(q[wrong], diag)
        found.append(q[wrong])
        # inside the loops, squares are not split below ``near`` (a hole smaller is not
        # looked for): nearly coincident curves there make valleys of the inside radius
        q = q[~wrong & (r < diag) & ~(held & (h <= near))]
        h /= 2
        q = (q[:, None, :] + h * np.array([[-1, -1], [-1, 1], [1, -1], [1, 1]])).reshape(-1, 2)
    return np.concatenate(found), unresolved
