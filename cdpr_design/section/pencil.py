"""Concurrent pencils: many curves through one point, taken as one structure.

Where five columns of W are dependent, every curve of a 6-set holding them passes
through one point (m - 5 curves); where seven columns span only five dimensions, their
seven 6-sets' curves do; where two columns are parallel, C(m - 2, 4) curves do, and a
cable of zero length (its attachment on its anchor) puts C(m - 1, 5) through one point.
Robots with posts (a lower and an upper anchor at each corner of the frame) have them
all: their cross-sections' sides are families of nearly coincident curves (two cables
of a side nearly collinear: the curves nearly share a factor), which meet at the
corners and at points along the sides at angles down to 1e-7 rad, and at the heights
where the attachments reach their anchors' level hundreds of curves pass through each
corner.  A plane a little off such a height (the evaluator traces a flat face's height
+- 1e-9 of the z bound) cuts curves that pass within ~1e-10 of one point instead.

Two places see a pencil as one structure:

* **the arrangement** (:func:`concurrent`, called by
  :func:`~.clusters.special_points`): the intersection of two curves at a small
  angle is known only to the curves' own accuracy over the sine of the angle, so a
  pencil's pairwise intersections scatter (along the common tangent, or over a tiny
  polygon) by more than their computed uncertainty, and the split of clusters by
  uncertainty keeps them apart: slab boundaries 1e-10 to 1e-8 apart, in which the
  curves make a microscopic arrangement of their own (slivers, and gaps between
  consecutive arcs of a loop).  In each cluster of intersections the split left in
  several points, the least-squares point of its curves is the pencil's point when
  three or more pass within ``PENCIL_TOL`` of it (to rounding), or when its
  best-conditioned pair is transversal and three or more pass within ``PENCIL_REACH``
  (below what the candidate checks resolve); every intersection of two of them within
  the uncertainty that implies for their pair becomes that one point.
* **the candidate checks** (:func:`separating`, called by
  :func:`~.candidates.candidate_arrangement`): at a traced vertex or an open end where
  more than ``PENCIL_CURVES`` curves pass, the candidates are not every curve through
  it, nor every curve crossing windows about it (towards the whole arrangement), but
  those that separate inside from outside on small squares about it: the few that
  carry the boundary there.  One check per pencil, however many vertices its own
  arrangement makes.
"""

from __future__ import annotations

import numpy as np

from . import poly
from .lines import line_roots

__all__ = [
    "concurrent",
    "common_point",
    "separating",
    "PENCIL_TOL",
    "PENCIL_REACH",
    "PENCIL_CURVES",
]

#: A curve passes through a pencil's point when within this (local units; the bounds'
#: half-size is 1): the curves' coefficients carry ~1e-13 of rounding.
PENCIL_TOL = 1e-11
#: A pencil whose best-conditioned pair is transversal (``TRANSVERSAL``) holds the
#: curves within this of its point (local units): its own arrangement is smaller than
#: the vertex checks of :mod:`.candidates` resolve (1e-6), and than ``MERGE_TOL``.
PENCIL_REACH = 1e-7
#: Two curves are transversal when the sine of their angle is at least this.
TRANSVERSAL = 0.1
#: A pair's intersection is the pencil's point when within this many times the
#: uncertainty ``tol / sin(angle)`` of the pair at the point.
SEPARATION = 4.0
#: Gauss-Newton steps towards a pencil's common point.
STEPS = 6
#: Pencils looked for per cluster: each pass starts from the best-conditioned pair left.
PASSES = 3


def _slopes(C: np.ndarray, u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Signed first-order distances f / |grad f| of the curves C (k, 4, 4) at the points
    (u_k, v_k), and their unit gradients (k, 2)."""
    f = poly.evaluate_rows(C, u, v)
    g = np.column_stack(
        [poly.evaluate_rows(poly.d_du(C), u, v), poly.evaluate_rows(poly.d_dv(C), u, v)]
    )
    norm = np.maximum(np.hypot(g[:, 0], g[:, 1]), 1e-300)
    return f / norm, g / norm[:, None]


def common_point(
    C: np.ndarray, group: np.ndarray, start: np.ndarray, tol: float = PENCIL_TOL
) -> tuple[np.ndarray, np.ndarray]:
    """Per group, the point nearest to its curves that pass near its start, and which of
    them pass within ``tol`` of it.

    Parameters
    ----------
    C : ndarray, shape (k, 4, 4)
        The curves, each in one group.
    group : ndarray of int, shape (k,)
        Each curve's group, 0..g-1.
    start : ndarray, shape (g, 2)
        Each group's starting point (local).

    Returns
    -------
    q : ndarray, shape (g, 2)
    through : ndarray of bool, shape (k,)

    Gauss-Newton on the distances of the curves within ``tol`` of the start (``STEPS``
    steps, each taken while it lowers the largest of them; 2 x 2 normal equations in
    closed form, the pseudo-inverse where the curves are all parallel), then those within
    ``tol`` of the result.
    """
    q = np.asarray(start, dtype=float).copy()
    d, n = _slopes(C, q[group, 0], q[group, 1])
    near = np.abs(d) <= tol
    g = len(q)
    for _ in range(STEPS):
        w = near.astype(float)
        a = np.bincount(group, w * n[:, 0] * n[:, 0], g)
        b = np.bincount(group, w * n[:, 0] * n[:, 1], g)
        c = np.bincount(group, w * n[:, 1] * n[:, 1], g)
        r0 = -np.bincount(group, w * n[:, 0] * d, g)
        r1 = -np.bincount(group, w * n[:, 1] * d, g)
        det = a * c - b * b
        trace = a + c
        regular = det > 1e-12 * trace * trace
        safe = np.where(regular, det, 1.0)
        step = np.column_stack([(c * r0 - b * r1) / safe, (a * r1 - b * r0) / safe])
        # all normals (nearly) parallel: the step along them, (n . r) n / |n|^2 summed
        flat = np.where(trace > 0, trace, 1.0)
        step = np.where(regular[:, None], step, np.column_stack([r0, r1]) / flat[:, None])
        moved = q + step
        d_new, n_new = _slopes(C, moved[group, 0], moved[group, 1])
        worst = np.zeros(g)
        np.maximum.at(worst, group, np.where(near, np.abs(d), 0.0))
        worst_new = np.zeros(g)
        np.maximum.at(worst_new, group, np.where(near, np.abs(d_new), 0.0))
        better = np.all(np.isfinite(step), axis=1) & (worst_new < worst)
        if not better.any():
            break
        q = np.where(better[:, None], moved, q)
        d = np.where(better[group], d_new, d)
        n = np.where(better[group][:, None], n_new, n)
    return q, np.abs(d) <= tol


def concurrent(
    cluster: np.ndarray,
    label: np.ndarray,
    pts: np.ndarray,
    pair_comps: np.ndarray,
    is_crit: np.ndarray,
    C: np.ndarray,
    tol: float = PENCIL_TOL,
    reach: float = PENCIL_REACH,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The intersections of each concurrent pencil made one point.

    Parameters
    ----------
    cluster : ndarray of int, shape (n,)
        Each intersection's cluster within the merge tolerance.
    label : ndarray of int, shape (n,)
        Each intersection's point after the split by uncertainty (within its cluster).
    pts : ndarray, shape (n, 2)
        The intersections (local).
    pair_comps : ndarray of int, shape (n, 2)
        The two components of each intersection's pair (a critical point's twice).
    is_crit : ndarray of bool, shape (n,)
        The intersection is a critical point of its component.
    C : ndarray, shape (N, 4, 4)
        The components' coefficients.
    tol, reach : float
        ``PENCIL_TOL`` and ``PENCIL_REACH`` (local units).

    Returns
    -------
    label : ndarray of int, shape (n,)
        Relabelled 0..k-1: the points of a pencil share one label.
    pts : ndarray, shape (n, 2)
        The points of a pencil moved to its common point.
    radius : ndarray, shape (n,)
        The distance within which the pencil's curves pass from its point (0 for the
        intersections made no pencil's point).

    In each cluster that the split left in several points and that holds three curves
    or more, the point of its best-conditioned pair (the largest angle) starts
    :func:`common_point` of the cluster's curves within ``reach``: a pencil when that
    pair is transversal (``TRANSVERSAL``) and three or more curves, the pair's among
    them, pass within ``reach`` of the result; otherwise within ``tol``, a pencil when
    three or more pass within ``tol`` of the result.  Its radius is the farthest of its
    curves' distances (at least ``tol``).  The cluster's intersections of two of the
    pencil's curves within ``SEPARATION`` times ``radius / sin(angle)`` of its point
    (their angle there), and the critical points of one of them within
    ``SEPARATION * radius``, become it.  What is left of the cluster is searched again, up
    to ``PASSES`` pencils per cluster.
    """
    label, pts = np.asarray(label).copy(), np.asarray(pts, dtype=float).copy()
    pair_comps = np.asarray(pair_comps, dtype=np.int64).reshape(-1, 2)
    cluster = np.asarray(cluster, dtype=np.int64)
    radius = np.zeros(len(label))
    if not len(label):
        return label, pts, radius
    open_ = _several_curves(cluster, pair_comps)
    open_ &= _split(cluster, label, open_)
    for _ in range(PASSES):
        todo = np.flatnonzero(open_)
        if not len(todo):
            break
        # the groups (clusters with points left to settle), each started at its
        # best-conditioned pair, and their curves as (group, curve) keys
        groups, at = np.unique(cluster[todo], return_inverse=True)
        sin = np.where(is_crit[todo], -1.0, _sines(C, pts[todo], pair_comps[todo]))
        best = np.lexsort((-sin, at))
        first = best[np.r_[True, np.diff(at[best]) != 0]]  # one per group, in group order
        start = todo[first]
        key = np.unique(at[:, None] * len(C) + pair_comps[todo])
        group, curve = np.divmod(key, len(C))
        # a transversal pair's point: the curves within reach of it
        q, through = common_point(C[curve], group, pts[start], reach)
        d, _ = _slopes(C[curve], q[group, 0], q[group, 1])
        a, b = (
            np.searchsorted(key, np.arange(len(groups)) * len(C) + pair_comps[start, k])
            for k in (0, 1)
        )
        found = (
            (sin[first] >= TRANSVERSAL)
            & through[a]
            & through[b]
            & (np.bincount(group, through, len(groups)) >= 3)
        )
        rho = np.zeros(len(groups))
        np.maximum.at(rho, group, np.where(through, np.abs(d), 0.0))
        rho = np.maximum(rho, tol)
        # else the curves through its point to rounding (meeting at small angles)
        if not found.all():
            q1, through1 = common_point(C[curve], group, pts[start], tol)
            exact = ~found & (np.bincount(group, through1, len(groups)) >= 3)
            q = np.where(exact[:, None], q1, q)
            through = np.where(exact[group], through1, through)
            rho = np.where(exact, tol, rho)
            found |= exact
        # the points of a pencil: both curves through q, within their pair's uncertainty
        both = through[np.searchsorted(key, at[:, None] * len(C) + pair_comps[todo])].all(axis=1)
        qt, rt = q[at], rho[at]
        near = np.where(
            is_crit[todo],
            SEPARATION * rt,
            SEPARATION * rt / np.maximum(_sines(C, qt, pair_comps[todo]), rt),
        )
        take = found[at] & both & (np.hypot(*(pts[todo] - qt).T) <= near)
        take[first] |= found
        label[todo[take]] = label[start][at[take]]
        pts[todo[take]] = qt[take]
        radius[todo[take]] = rt[take]
        # settled: the points taken, and a start's point that is no pencil's
        open_[todo[take]] = False
        open_[todo[~found[at] & (label[todo] == label[start][at])]] = False
        open_ &= _split(cluster, label, open_)
    return np.unique(label, return_inverse=True)[1], pts, radius


def _split(cluster: np.ndarray, label: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """Whether each point is in ``mask`` and its cluster holds two labels or more among
    the points in ``mask``."""
    out = np.zeros(len(label), dtype=bool)
    idx = np.flatnonzero(mask)
    if not len(idx):
        return out
    pairs = np.unique(np.column_stack([cluster[idx], label[idx]]), axis=0)
    clusters, count = np.unique(pairs[:, 0], return_counts=True)
    out[idx] = count[np.searchsorted(clusters, cluster[idx])] >= 2
    return out


def _several_curves(cluster: np.ndarray, pair_comps: np.ndarray) -> np.ndarray:
    """Whether each point's cluster holds three curves or more."""
    n = int(pair_comps.max()) + 1
    key = np.unique(np.repeat(cluster, 2) * n + pair_comps.ravel())
    count = np.bincount(key // n, minlength=int(cluster.max()) + 1)
    return count[cluster] >= 3


def _sines(C: np.ndarray, pts: np.ndarray, pair_comps: np.ndarray) -> np.ndarray:
    """|sin| of the angle between the two curves of
    each pair (indices (k, 2) into C) at pts (k, 2)."""
    u, v = pts[:, 0], pts[:, 1]
    F, G = C[pair_comps[:, 0]], C[pair_comps[:, 1]]
    fu, fv = poly.evaluate_rows(poly.d_du(F), u, v), poly.evaluate_rows(poly.d_dv(F), u, v)
    gu, gv = poly.evaluate_rows(poly.d_du(G), u, v), poly.evaluate_rows(poly.d_dv(G), u, v)
    return np.abs(fu * gv - fv * gu) / np.maximum(np.hypot(fu, fv) * np.hypot(gu, gv), 1e-300)


# ----------------------------------------------------------------------------------
# the candidate curves at a pencil
# ----------------------------------------------------------------------------------
#: A traced vertex or open end with more curves than this through it (within
#: ``candidates.THROUGH_TOL``) sits at a pencil: not every curve through it is a
#: candidate, only those that carry the boundary about it.  At m = 12 a 5-set of rank 4
#: holds 7 curves, a 4-set of rank 3 28, two parallel columns 210, a zero column 462.
PENCIL_CURVES = 24
#: Half-sizes (local units) of the squares about a pencil's point on whose sides the
#: curves that separate inside from outside are its candidates: larger than its own
#: arrangement (``PENCIL_REACH``, and ~1e-6 along a family of nearly coincident curves
#: through it), and than the vertex checks of :mod:`.candidates`.
SQUARE_RADII = (1e-5, 1e-3)


def separating(
    points: np.ndarray, C: np.ndarray, inside_box, classify, radii=SQUARE_RADII
) -> np.ndarray:
    """Which curves C (N, 4, 4) separate inside from outside on the sides of the squares
    of half-sizes ``radii`` about the points (local (k, 2)).

    Along each square's perimeter the arrangement is exact: the real roots of every curve
    on its four sides (:func:`~.lines.line_roots`) split it into arcs, each
    classified at its middle by ``classify`` (in ``inside_box``); a curve separates when
    one of its crossings lies between arcs of different classes.  A pencil of hundreds
    of curves through one point is one structure at the square's scale: the sectors
    about the point, bounded by the few curves that carry the boundary there.
    """
    hit = np.zeros(len(C), dtype=bool)
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    if not len(points) or not len(C):
        return hit
    P = np.repeat(points, len(radii), axis=0)
    r = np.tile(np.asarray(radii, dtype=float), len(points))
    n = len(P)
    square, comp, s = [], [], []
    for transpose in (False, True):
        k = (
            1 if transpose else 0
        )  # the lines' coordinate: u (right, left sides) or v (bottom, top)
        lines = (
            np.r_[P[:, k] + r, P[:, k] - r] if not transpose else np.r_[P[:, k] - r, P[:, k] + r]
        )
        window = np.tile(np.column_stack([P[:, 1 - k] - r, P[:, 1 - k] + r]), (2, 1))
        line, c, w = line_roots(C, lines, transpose, inside_box, window)
        sq, second = line % n, line >= n
        lo = P[sq, 1 - k] - r[sq]
        if not transpose:  # right side (u = P_u + r): 2r + (v - lo); left: 6r + (P_v + r - v)
            at = np.where(second, 6 * r[sq] + (lo + 2 * r[sq] - w), 2 * r[sq] + (w - lo))
        else:  # bottom (v = P_v - r): u - lo; top: 4r + (P_u + r - u)
            at = np.where(second, 4 * r[sq] + (lo + 2 * r[sq] - w), w - lo)
        square.append(sq)
        comp.append(c)
        s.append(at)
    square, comp, s = (np.concatenate(x) for x in (square, comp, s))
    if not len(s):
        return hit
    order = np.lexsort((s, square))
    square, comp, s = square[order], comp[order], s[order]
    # the arc after each crossing: to the next crossing of its square (the last wraps)
    first = np.r_[True, square[1:] != square[:-1]]
    start = np.flatnonzero(first)
    nxt = np.r_[s[1:], 0.0]
    last = np.r_[square[1:] != square[:-1], True]
    nxt[last] = s[start[np.cumsum(first) - 1][last]] + 8 * r[square[last]]
    mid = _on_perimeter(P[square], r[square], 0.5 * (s + nxt))
    ins = inside_box(mid, 0.0) & classify(mid)
    before = np.roll(ins, 1)
    before[first] = ins[last]  # the arc before a square's first crossing is its last arc
    hit[np.unique(comp[ins != before])] = True
    return hit


def _on_perimeter(P: np.ndarray, r: np.ndarray, s: np.ndarray) -> np.ndarray:
    """The point at perimeter coordinate s (counter-clockwise from the bottom-left corner)
    of the squares of centres P (k, 2) and half-sizes r (k,)."""
    s = np.mod(s, 8 * r)
    side = np.minimum(np.floor(s / (2 * r)), 3).astype(int)
    t = s - 2 * r * side
    u = np.choose(side, [P[:, 0] - r + t, P[:, 0] + r, P[:, 0] + r - t, P[:, 0] - r])
    v = np.choose(side, [P[:, 1] - r, P[:, 1] - r + t, P[:, 1] + r, P[:, 1] + r - t])
    return np.column_stack([u, v])
