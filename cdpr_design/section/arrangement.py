"""Steps 3–4: split the components into arcs and classify them, by a sweep in u.

Between two consecutive special abscissae (intersection points in the box, critical
points of every component, box corners) no two components meet and none has a
vertical tangent, so over that slab the real points of the arrangement are disjoint
graphs v = y(u), ordered in v: the arcs.  An arc is the r-th real root in v of its
component, followed across the slab by root-finding (:mod:`.loops`).

The cells between consecutive arcs are classified with the point test at their middle,
a point strictly between the two arcs (so nearer to them than to any other curve), and
an arc is a boundary arc iff the cells on its two sides differ (the COWCW is open;
GUIDE §4 step 4).  A cell whose two arcs both pass a slab boundary where neither of
their components has a special point is the continuation of the cell between the
same arcs in the previous slab.  Such a chain of cells is classified once, at its
widest cell: a chain often starts in a sliver next to a point where several curves
meet, where the point test's margin vanishes and its decision is arbitrary.  The test
runs about once per special point rather than once per cell and slab.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from . import kernels, poly
from .intersect import MERGE_TOL, intersect_pairs, merge_points
from .pencil import concurrent

log = logging.getLogger(__name__)

__all__ = ["Box", "Sweep", "line_roots", "prune_components", "special_points", "slab_boundaries", "sweep", "boundary_runs"]

#: Roots with |imag| below this (local units) are real at a slab's middle.
REAL_TOL = 1e-7
#: Special abscissae closer than this are one slab boundary.
U_MERGE = 1e-10
#: Arc pieces swept at once (~150 bytes each); a larger arrangement is swept in runs
#: (also faster: 11 s instead of 17 s for the sweep of SEGESTA's 214 curves).
CHUNK_PIECES = 200_000
#: A component within this distance (local units) of a special point passes through it.
OWNER_TOL = 1e-6


@dataclass
class Sweep:
    """The swept arrangement.

    ``us`` are the slab boundaries (S + 1,); branch arrays (one entry per arc piece):
    ``slab``, ``comp``, ``rank``, ``v_mid``, ``below``/``above`` (WCW on that side).
    """

    us: np.ndarray
    slab: np.ndarray
    comp: np.ndarray
    rank: np.ndarray
    n_real: np.ndarray
    v_mid: np.ndarray
    below: np.ndarray
    above: np.ndarray
    points: np.ndarray  # (n, 2) special points (local)
    point_slab: np.ndarray  # (n,) index into us of each special point's abscissa
    involved: np.ndarray  # (S + 1, n_comp): component has a special point at us[k]
    n_cells: int
    n_tests: int
    point_owners: list = None  # components truly through each special point (arc ends snap there)
    complete: bool = True  # every piece kept (False: the boundary pieces only, see sweep)

    @property
    def boundary(self) -> np.ndarray:
        return self.below != self.above


def special_points(comps, degrees, urange, inside_box):
    """Pairwise intersections in the box and all critical points in the u-range.

    Returns
    -------
    points : ndarray, shape (n, 2)
    owners : list of sets of component indices through each point
    critical : ndarray of bool, shape (n,)
        The point is a critical point (vertical tangent or singular point).
    strict : list of sets
        The components passing through each point to its own uncertainty.
    """
    n = len(comps)
    dvs = list(degrees)
    Cs = [c.C for c in comps]
    base = list(range(n))
    for i in range(n):  # derivative polynomials for the critical points
        if degrees[i] >= 2:
            Cs.append(poly.d_dv(comps[i].C))
            dvs.append(degrees[i] - 1)
            base.append(i)
    Cs, dvs, base = np.array(Cs), np.array(dvs), np.array(base)
    bound = np.array([c.bound for c in comps], dtype=bool)
    i, j = np.triu_indices(n, 1)  # every pair of components (the higher degree in v first)
    ok = (dvs[i] >= 1) & (dvs[j] >= 1) & ~(bound[i] & bound[j])
    i, j = i[ok], j[ok]
    swap = dvs[i] < dvs[j]
    crit = np.column_stack([base[n:], np.arange(n, len(base))]).astype(int).reshape(-1, 2)
    pairs = np.concatenate([np.column_stack([np.where(swap, j, i), np.where(swap, i, j)]).reshape(-1, 2), crit])
    is_crit = np.zeros(len(pairs), dtype=bool)
    is_crit[len(pairs) - len(crit):] = True
    pts, owner, residual = intersect_pairs(Cs, dvs, pairs, urange, both=is_crit)
    keep = is_crit[owner] | inside_box(pts, 1e-9)
    pts, owner, residual = pts[keep], owner[keep], residual[keep]
    # clusters within the merge tolerance, split where their points are distinct beyond
    # their own uncertainty (families of nearly coincident curves next to a flat face)
    _, cluster = merge_points(pts, score=residual - is_crit[owner])
    radius = _uncertainty(Cs[pairs[owner, 0]], Cs[pairs[owner, 1]], pts)
    label = _split_clusters(cluster, pts, radius)
    pair_comps = base[pairs[owner]]  # (n, 2): the two components of each point's pair
    # where three or more curves pass through one point, their pairs' points are that point
    label, pts, pencil = concurrent(cluster, label, pts, pair_comps, is_crit[owner], Cs[:n])
    radius = np.maximum(radius, pencil)
    chosen = _representatives(label, pts, pair_comps, is_crit[owner], comps)
    merged = pts[chosen]
    critical = np.zeros(len(merged), dtype=bool)
    critical[label[is_crit[owner]]] = True
    # the components that truly pass through each point (to its own uncertainty): where
    # arc ends are snapped; the broad owners (every component through a point to the
    # merge tolerance) only stop cells inheriting a class
    broad = [(np.repeat(label, 2), pair_comps.ravel())]  # (point, component) pairs
    sure = [(np.repeat(np.arange(len(chosen)), 2), pair_comps[chosen].ravel())]
    C = np.array([c.C for c in comps])
    reach = SEPARATION * radius[chosen] + 1e-12
    step = max(1, CHUNK_PIECES // max(1, n))
    for a in range(0, len(merged), step):  # (components, points) in bounded runs of points
        f, g = _value_and_slope(C, merged[a:a + step, 0], merged[a:a + step, 1])
        c, k = np.nonzero(f <= OWNER_TOL * g + 1e-15)
        broad.append((a + k, c))
        c, k = np.nonzero(_distance(f, g) <= reach[a:a + step])
        sure.append((a + k, c))
    owners = _sets(len(merged), *map(np.concatenate, zip(*broad)), n)
    strict = _sets(len(merged), *map(np.concatenate, zip(*sure)), n)
    return merged, owners, critical, strict


def _sets(n_points: int, point, comp, n_comp: int) -> list[set]:
    """The set of components ``comp`` paired with each of the points 0..n_points-1 in ``point``."""
    key = np.unique(np.asarray(point, dtype=np.int64) * n_comp + comp)
    at, c = np.divmod(key, n_comp)
    return [set(x) for x in np.split(c.tolist(), np.searchsorted(at, np.arange(1, n_points)))] if n_points else []


def _value_and_slope(C, u, v) -> tuple[np.ndarray, np.ndarray]:
    """|f| and |grad f| of a stack C (N, 4, 4) at points (P,): shapes (N, P)."""
    f = np.abs(poly.evaluate_grid(C, u, v))
    g = np.hypot(poly.evaluate_grid(poly.d_du(C), u, v), poly.evaluate_grid(poly.d_dv(C), u, v))
    return f, g


def _distance(f, g) -> np.ndarray:
    """First-order distance (local units) to a curve from |f| and |grad f|; sqrt(|f|)
    where the gradient vanishes (a singular point), a safe upper estimate there."""
    return np.where(g > 1e-6, f / np.where(g > 1e-6, g, 1.0), np.sqrt(f))


def _uncertainty(F, G, pts) -> np.ndarray:
    """Position uncertainty (local units) of polished intersections of F and G (N, 4, 4).

    The polynomials are known to their evaluation's rounding ``e`` (a few eps times the sum
    of the terms' magnitudes); a transversal intersection moves by ``e / sigma_min(J)``
    (J the Jacobian of (f, g)), a tangential one by up to ~``sqrt(e)``.
    """
    u, v = pts[:, 0], pts[:, 1]
    PU, PV = poly.powers(u), poly.powers(v)
    eps = 8 * np.finfo(float).eps
    e = eps * np.maximum(np.einsum("nij,ni,nj->n", np.abs(F), np.abs(PU), np.abs(PV)),
                         np.einsum("nij,ni,nj->n", np.abs(G), np.abs(PU), np.abs(PV)))
    J = np.stack([np.stack([poly.evaluate_rows(poly.d_du(F), u, v), poly.evaluate_rows(poly.d_dv(F), u, v)], -1),
                  np.stack([poly.evaluate_rows(poly.d_du(G), u, v), poly.evaluate_rows(poly.d_dv(G), u, v)], -1)], -2)
    fro = np.sum(J * J, axis=(1, 2))  # smallest singular value of each 2 x 2, in closed form
    dj = J[:, 0, 0] * J[:, 1, 1] - J[:, 0, 1] * J[:, 1, 0]
    sv = np.sqrt(np.maximum(0.0, 0.5 * (fro - np.sqrt(np.maximum(0.0, fro * fro - 4 * dj * dj)))))
    with np.errstate(divide="ignore", invalid="ignore"):
        linear = np.where(sv > 0, e / np.where(sv > 0, sv, 1.0), np.inf)
    return np.minimum(np.where(linear < 1e-9, linear, np.maximum(linear, np.sqrt(e))), MERGE_TOL)


def _distances(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Euclidean distances (len(p), len(q)) between two sets of points (., 2)."""
    return np.hypot(p[:, None, 0] - q[None, :, 0], p[:, None, 1] - q[None, :, 1])


def _linked(p: np.ndarray, r: np.ndarray) -> np.ndarray:
    """Connected components of points p (n, 2) linked when closer than SEPARATION times
    the larger of their uncertainties r (plus 1e-12): the smallest member index of each
    point's component.  Distances are taken CHUNK rows at a time, so memory stays
    O(CHUNK n) for the clusters of tens of thousands of points next to a post."""
    n = len(p)
    comp = np.arange(n)  # each point's root, the smallest index of its component so far
    for a in range(0, n, CHUNK):
        rows = slice(a, min(n, a + CHUNK))
        i, j = np.nonzero(_distances(p[rows], p) <= SEPARATION * np.maximum(r[rows, None], r[None, :]) + 1e-12)
        i, j = i[i + a != j] + a, j[i + a != j]
        while True:  # union: the larger root points to the smaller, then pointer jumping
            ci, cj = comp[i], comp[j]
            apart = ci != cj
            if not apart.any():
                break
            np.minimum.at(comp, np.maximum(ci[apart], cj[apart]), np.minimum(ci[apart], cj[apart]))
            while True:
                up = comp[comp]
                if np.array_equal(up, comp):
                    break
                comp = up
    return comp


def _nearest(p: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For each point of p, the index of the nearest point of q (the first on ties) and
    its distance, CHUNK rows at a time."""
    index, dist = np.zeros(len(p), dtype=int), np.zeros(len(p))
    for a in range(0, len(p), CHUNK):
        d = _distances(p[a:a + CHUNK], q)
        index[a:a + CHUNK] = np.argmin(d, axis=1)
        dist[a:a + CHUNK] = d[np.arange(len(d)), index[a:a + CHUNK]]
    return index, dist


def _split_clusters(label, pts, radius) -> np.ndarray:
    """Refine clusters by the points' own uncertainty; relabelled 0..k-1.

    Well-conditioned members (transversal intersections, radius <= CERTAIN) are one
    point only when closer than SEPARATION times their uncertainty (plus 1e-12); an
    ill-conditioned member (a tangency) joins the nearest of them within its own reach
    and never glues two of them together.  A cluster's first point keeps its label, the
    others take new ones in order (compiled: :func:`.kernels.cluster_keys`).
    """
    if not len(label):
        return label.copy()
    members = np.argsort(label, kind="stable")
    starts = np.searchsorted(label[members], np.arange(label.max() + 2))
    if kernels.COMPILED:
        key = np.empty(len(label), dtype=np.int64)
        key[members] = kernels.cluster_keys(starts, members, np.ascontiguousarray(pts, dtype=float),
                                            np.ascontiguousarray(radius, dtype=float), CERTAIN, SEPARATION)
    else:
        key = _cluster_keys(starts, members, pts, radius)
    order = np.lexsort((key, label))
    lab, ky = label[order], key[order]
    first = np.r_[True, lab[1:] != lab[:-1]]  # a cluster's first point (sorted by label, key)
    start = first | np.r_[False, ky[1:] != ky[:-1]]  # the first point of each (label, key) group
    group_label = lab[start]
    further = ~first[start]
    group_label[further] = label.max() + 1 + np.arange(np.count_nonzero(further))
    out = np.empty(len(label), dtype=np.int64)
    out[order] = group_label[np.cumsum(start) - 1]
    return np.unique(out, return_inverse=True)[1]


def _cluster_keys(starts, members, pts, radius) -> np.ndarray:
    """Each point's key within its cluster ``members[starts[k]:starts[k + 1]]``: the
    smallest member position of its point among the well-conditioned ones, or the
    cluster's size plus that among the rest (the pure-numpy path of the kernel)."""
    key = np.zeros(len(pts), dtype=np.int64)
    for k in np.flatnonzero(np.diff(starts) > 1):
        m = members[starts[k]:starts[k + 1]]
        p, r = pts[m], radius[m]
        sure = r <= CERTAIN
        comp = np.full(len(m), -1)
        if sure.any():
            s_idx, u_idx = np.flatnonzero(sure), np.flatnonzero(~sure)
            comp[s_idx] = s_idx[_linked(p[s_idx], r[s_idx])]
            j, d = _nearest(p[u_idx], p[s_idx])
            near = d <= SEPARATION * r[u_idx] + 1e-12
            comp[u_idx[near]] = comp[s_idx[j[near]]]
        rest = np.flatnonzero(comp < 0)
        if rest.size:
            comp[rest] = len(m) + rest[_linked(p[rest], r[rest])]
        key[m] = comp
    return key


#: Intersections with an uncertainty below this (local units) are well-conditioned.
CERTAIN = 1e-10
#: Intersections closer than this many times their uncertainty are the same point.
SEPARATION = 4.0
#: Rows of a cluster's distance matrix taken at once (2 MB per 1,000 columns).
CHUNK = 256


def _representatives(label, pts, pair_comps, is_crit, comps) -> np.ndarray:
    """Index (into ``pts``) of one point per cluster: the member nearest to all the
    cluster's curves at once.

    Where several curves meet, often tangentially, a pair's own residual is tiny over
    a stretch of ~1e-8 along the tangent; the distance to the cluster's other curves
    tells the true meeting point.  Critical members (vertical tangents, whose abscissa
    must be exact) are preferred unless 10x farther than the best.
    """
    if not len(label):
        return np.zeros(0, dtype=int)
    n = label.max() + 1
    # the distance of every member of a cluster of several to each of the cluster's curves
    pair_comps = np.asarray(pair_comps, dtype=np.int64).reshape(-1, 2)
    multi = np.flatnonzero(np.bincount(label, minlength=n)[label] > 1)
    n_comp = len(comps)
    curves = np.unique(np.repeat(label[multi], 2) * n_comp + pair_comps[multi].ravel())  # (cluster, curve)
    cluster, curve = np.divmod(curves, n_comp)
    start = np.searchsorted(cluster, label[multi])
    count = np.searchsorted(cluster, label[multi], side="right") - start
    mem = np.repeat(multi, count)
    cur = curve[np.repeat(start, count) + np.arange(len(mem)) - np.repeat(np.cumsum(count) - count, count)]
    dist = np.zeros(len(label))
    if len(mem):
        C = np.array([comps[c].C for c in cur])
        u, v = pts[mem, 0], pts[mem, 1]
        f = np.abs(poly.evaluate_rows(C, u, v))
        g = np.hypot(poly.evaluate_rows(poly.d_du(C), u, v), poly.evaluate_rows(poly.d_dv(C), u, v))
        np.maximum.at(dist, mem, _distance(f, g))
    best = np.full(n, np.inf)
    np.minimum.at(best, label, dist)
    eligible = is_crit & (dist <= 10 * best[label] + 1e-14)
    has_crit = np.zeros(n, dtype=bool)
    np.logical_or.at(has_crit, label, eligible)
    rank = np.where(has_crit[label] & ~eligible, 1, 0)  # critical members first, where near
    order = np.lexsort((np.arange(len(label)), dist, rank, label))
    first = np.r_[True, np.diff(label[order]) != 0]
    return order[first]


def prune_components(comps, degrees, u, inside_box, classify, v=(), u_window=None, v_window=None,
                     inside_points: list | None = None, owners=None) -> np.ndarray:
    """Components that carry the boundary on at least one line u = u_k or v = v_k.

    Along each line the arrangement is exact: the real roots of every component in the
    box (and in the line's window, (k, 2) bounds on v along u = u_k, or on u along
    v = v_k, when given) split the line into intervals, each classified at its middle.
    A component is kept when one of its roots separates an inside interval from an
    outside one.
    Bounds are always kept.  Lines of both directions are used: an arc nearly parallel
    to one family still crosses the other.  A boundary arc that no line crosses is
    missed; ``trace_slice`` adds lines beside the boundary vertices it finds and checks
    that the loops close, and ``prune=False`` is the exhaustive reference.
    ``owners`` ((n, 2) int: orientation and 6-set index of each component's one curve,
    -1 for a bound) lets ``classify.along_lines`` update the signs root by root.
    """
    keep = np.array([c.bound for c in comps])
    Call = np.array([c.C for c in comps])
    for transpose, lines, window in ((False, np.asarray(u, dtype=float), u_window),
                                     (True, np.asarray(v, dtype=float), v_window)):
        if lines.size == 0:
            continue
        s, c, w = line_roots(Call, lines, transpose, inside_box, window)
        if not len(s):
            continue
        lo = np.flatnonzero(s[1:] == s[:-1])
        mw = (w[lo] + w[lo + 1]) / 2
        mid = np.column_stack([mw, lines[s[lo]]] if transpose else [lines[s[lo]], mw])
        inside = np.zeros(len(lo), dtype=bool)
        in_box = inside_box(mid, 0.0)
        if owners is not None and len(lo):  # neighbouring middles differ by the root between them
            first = np.r_[True, np.diff(lo) != 1]
            owner = owners[c[lo]]
            inside = in_box & classify.along_lines(mid, first, owner[:, 0], owner[:, 1])
        elif in_box.any():
            inside[in_box] = classify(mid[in_box])
        if inside_points is not None:
            inside_points.append(mid[inside])
        below = np.zeros(len(w), dtype=bool)
        above = np.zeros(len(w), dtype=bool)
        above[lo] = inside
        below[lo + 1] = inside
        split = below != above
        if window is not None:  # a window's end is not outside: its first and last roots tell nothing
            first = np.r_[True, s[1:] != s[:-1]]
            split &= ~first & ~np.r_[first[1:], True]
        keep[np.unique(c[split])] = True
    return keep


def line_roots(C, lines, transpose: bool, inside_box: "Box", window=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The real roots of the components ``C`` (n, 4, 4) on the lines u = lines[k] (v =
    lines[k] when ``transpose``) in the box (pad 1e-9), and in ``window`` ((k, 2) bounds
    on the other coordinate) when given: line index, component index and the other
    coordinate, sorted by line, then by that coordinate (ties by degree, then component)."""
    C = np.swapaxes(C, 1, 2) if transpose else C  # roots in u at fixed v
    deg = poly.degrees_in_v(C, 1e-12)
    lines = np.asarray(lines, dtype=float)
    if window is None:
        window = np.tile([-np.inf, np.inf], (len(lines), 1))
    if kernels.COMPILED:
        return kernels.line_roots(np.ascontiguousarray(C, dtype=float), deg.astype(np.int64),
                                  np.ascontiguousarray(lines), bool(transpose),
                                  inside_box.normals, inside_box.offsets, inside_box.floor(1e-9),
                                  np.ascontiguousarray(window[:, 0], dtype=float),
                                  np.ascontiguousarray(window[:, 1], dtype=float), REAL_TOL)
    x = lines[:, None]
    parts = []
    for d in np.unique(deg[deg >= 1]):
        cs = np.flatnonzero(deg == d)
        Cd = C[cs][:, None, :, :]  # (nc, 1, 4 [i], 4 [j]); the sum over i in a fixed order
        coef = Cd[..., 0, :] + Cd[..., 1, :] * x + Cd[..., 2, :] * (x * x) + Cd[..., 3, :] * (x * x * x)
        r = poly.roots_from_coefficients(coef, int(d))
        ci, s_idx, r_idx = np.nonzero(np.isfinite(r) & (np.abs(r.imag) < REAL_TOL))
        w = r[ci, s_idx, r_idx].real
        pts = np.column_stack([w, lines[s_idx]] if transpose else [lines[s_idx], w])
        ok = inside_box(pts, 1e-9) & (w >= window[s_idx, 0]) & (w <= window[s_idx, 1])
        parts.append((s_idx[ok], cs[ci[ok]], w[ok]))
    if not parts:
        return np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp), np.zeros(0)
    s, c, w = (np.concatenate(x) for x in zip(*parts))
    order = np.lexsort((w, s))
    return s[order], c[order], w[order]


class Box:
    """The traced box in local coordinates, a rectangle given by its corners (4, 2),
    counter-clockwise: ``box(pts, pad)`` tells which points (n, 2) lie in it grown by
    ``pad`` (local units; negative shrinks it)."""

    def __init__(self, corners):
        corners = np.asarray(corners, dtype=float)
        self.corners = corners
        edges = np.roll(corners, -1, axis=0) - corners
        self.normals = np.ascontiguousarray(np.column_stack([-edges[:, 1], edges[:, 0]]))  # inward (left) normals
        self.offsets = np.einsum("kj,kj->k", self.normals, corners)
        self._length = np.hypot(self.normals[:, 0], self.normals[:, 1])

    def floor(self, pad: float) -> np.ndarray:
        """The least ``normals . p - offsets`` of a point in the box grown by ``pad``."""
        return -pad * self._length

    def __call__(self, pts, pad: float) -> np.ndarray:
        pts = np.asarray(pts, dtype=float).reshape(-1, 2)
        if kernels.COMPILED:
            return kernels.box_contains(np.ascontiguousarray(pts), self.normals, self.offsets, self.floor(pad))
        return np.all(poly.matvec(pts, self.normals) - self.offsets >= self.floor(pad), axis=1)


def slab_boundaries(points_u, critical, corners_u) -> np.ndarray:
    """Sorted slab boundaries: special abscissae in the box's u-range, merged within
    ``U_MERGE``; a merged run takes the abscissa of a critical point when it has one
    (at a vertical tangent the branches are only exact at the exact abscissa)."""
    lo, hi = corners_u.min(), corners_u.max()
    u = np.concatenate([points_u, corners_u])
    crit = np.concatenate([critical, np.zeros(len(corners_u), dtype=bool)])
    keep = (u >= lo) & (u <= hi)
    u, crit = u[keep], crit[keep]
    order = np.lexsort((~crit, u))
    u, crit = u[order], crit[order]
    starts = np.flatnonzero(np.r_[True, np.diff(u) > U_MERGE])
    out = u[starts].copy()
    ends = np.r_[starts[1:], len(u)]
    for k, (a, b) in enumerate(zip(starts, ends)):
        if b - a > 1 and crit[a:b].any():
            out[k] = u[a:b][crit[a:b]][0]
    return out


def sweep(comps, degrees, points, owners, critical, corners_u, inside_box, classify, strict=None) -> Sweep:
    """Sweep the arrangement: slabs, arcs, cell classification (see the module docstring).

    Parameters
    ----------
    comps : list of Component (bounds included)
    degrees : list of int, degree in v of each component
    points, owners, critical : special points (n, 2), the components through each, and
        whether each is a critical point
    corners_u : ndarray, u of the box corners
    inside_box : callable (pts (n, 2), pad) -> bool (n,)
    classify : callable (pts (n, 2)) -> bool (n,), the point test

    An arrangement of more than ``CHUNK_PIECES`` arc pieces is swept in runs of slabs,
    each keeping its boundary pieces only, so that memory stays bounded; a chain of
    cells that goes on into the next run keeps the class of its widest cell so far.
    """
    us = slab_boundaries(points[:, 0], critical, corners_u)
    mids = (us[:-1] + us[1:]) / 2
    n_comp = len(comps)
    # which components have a special point at each slab boundary
    involved = np.zeros((len(us), n_comp), dtype=bool)
    k = np.zeros(len(points), dtype=int)
    if len(points):
        k = np.clip(np.searchsorted(us, points[:, 0]), 0, len(us) - 1)
        k_left = np.clip(k - 1, 0, len(us) - 1)
        k = np.where(np.abs(us[k_left] - points[:, 0]) < np.abs(us[k] - points[:, 0]), k_left, k)
        involved[np.repeat(k, [len(own) for own in owners]), [c for own in owners for c in own]] = True
    involved[0] = involved[-1] = True
    C, deg = np.array([comp.C for comp in comps]), np.array(degrees)
    bound = np.array([comp.bound for comp in comps])
    step = max(1, CHUNK_PIECES // max(1, int(deg[deg >= 1].sum())))
    chunked = len(mids) > step
    carry = (np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int8))
    parts, n_cells, n_tests = [], 0, 0
    for a in range(0, len(mids), step):
        b = min(a + step, len(mids))
        s, c, r, nr, v = _pieces(C, deg, bound, mids, a, b, inside_box)
        below, above, carry, cells, tests = _classify_cells(s, c, r, v, mids, involved, inside_box, classify,
                                                            carry, a, b, 4 * n_comp)
        keep = below != above if chunked else slice(None)
        parts.append((s[keep], c[keep], r[keep], nr[keep], v[keep], below[keep], above[keep]))
        n_cells, n_tests = n_cells + cells, n_tests + tests
    s, c, r, nr, v, below, above = (np.concatenate(x) for x in zip(*parts))
    return Sweep(us=us, slab=s, comp=c, rank=r, n_real=nr, v_mid=v, below=below, above=above,
                 points=points, point_slab=k, involved=involved, n_cells=n_cells, n_tests=n_tests,
                 point_owners=strict if strict is not None else owners, complete=not chunked)


def _pieces(C, deg, bound, mids, a: int, b: int, inside_box) -> tuple:
    """Every real root in the box of every component (coefficients C (N, 4, 4), degrees in
    v, bound flags) at the slab middles ``mids[a:b]``, batched by degree: slab, component,
    rank, number of real roots and v of each piece, sorted by slab and v."""
    parts = []
    for d in np.unique(deg[deg >= 1]):
        cs = np.flatnonzero(deg == d)
        coef = poly.coefficients_rows(C[cs], np.broadcast_to(mids[a:b], (len(cs), b - a)))  # (nc, S, 4)
        r = poly.roots_from_coefficients(coef, int(d))  # (nc, S, d)
        roots = np.sort(np.where(np.isfinite(r) & (np.abs(r.imag) < REAL_TOL), r.real, np.nan), axis=-1)
        n_real = np.isfinite(roots).sum(axis=-1)  # (nc, S)
        ci, s_idx, r_idx = np.nonzero(np.isfinite(roots))
        v = roots[ci, s_idx, r_idx]
        is_b = bound[cs[ci]]
        pts = np.column_stack([mids[a + s_idx], v])
        ok = np.empty(len(v), dtype=bool)
        ok[is_b], ok[~is_b] = inside_box(pts[is_b], 1e-9), inside_box(pts[~is_b], -1e-12)
        parts.append((a + s_idx[ok], cs[ci[ok]], r_idx[ok], n_real[ci[ok], s_idx[ok]], v[ok]))
    s, c, r, nr, v = (np.concatenate(x) for x in zip(*parts))
    order = np.lexsort((c, v, s))  # ties (never expected) broken by component
    return s[order], c[order], r[order], nr[order], v[order]


def _classify_cells(s, c, r, v, mids, involved, inside_box, classify, carry, a: int, b: int, kb: int) -> tuple:
    """Classify the cells between consecutive arcs of the slabs ``a`` to ``b - 1`` (pieces
    sorted by slab and v); ``kb`` numbers the branches (component, rank).

    ``carry``: the branch pairs (sorted) of the cells of slab ``a - 1`` and their chains'
    classes (1 inside, 0 outside, -1 not tested: no cell in the box yet).  Returns
    below, above (WCW on that side of each piece), the carry for the next run, and the
    numbers of cells and point tests.
    """
    same = s[1:] == s[:-1]
    lo_i = np.flatnonzero(same)
    hi_i = lo_i + 1
    cell_s = s[lo_i]
    cell_pts = np.column_stack([mids[cell_s], (v[lo_i] + v[hi_i]) / 2])
    in_box = inside_box(cell_pts, 0.0)
    key = c * 4 + r
    pair = key[lo_i].astype(np.int64) * kb + key[hi_i]
    code = cell_s.astype(np.int64) * kb * kb + pair
    # parent: the same pair of arcs in the previous slab, if neither is involved here
    free = ~involved[cell_s, c[lo_i]] & ~involved[cell_s, c[hi_i]] & (cell_s > 0)
    prev = code - kb * kb
    srt = np.argsort(code)
    pos = np.clip(np.searchsorted(code[srt], prev), 0, len(code) - 1)
    found = free & (cell_s > a) & (code[srt][pos] == prev)
    parent = np.where(found, srt[pos], np.arange(len(code)))
    while True:  # pointer jumping to the root of each chain
        nxt = parent[parent]
        if np.array_equal(nxt, parent):
            break
        parent = nxt
    # chains going on from the previous run keep their class
    cls = np.full(len(code), -1, dtype=np.int8)
    carried_pair, carried_cls = carry
    going_on = np.flatnonzero(free & (cell_s == a))
    if going_on.size and carried_pair.size:
        at = np.clip(np.searchsorted(carried_pair, pair[going_on]), 0, len(carried_pair) - 1)
        hit = carried_pair[at] == pair[going_on]
        cls[going_on[hit]] = carried_cls[at[hit]]
    # each chain is tested once, at its widest cell in the box (see the module docstring)
    width = np.where(in_box, v[hi_i] - v[lo_i], -1.0)
    order = np.lexsort((-width, parent))
    first = order[np.r_[True, parent[order][1:] != parent[order][:-1]]] if len(order) else order
    test = first[in_box[first] & (cls[parent[first]] < 0)]
    if test.size:
        cls[parent[test]] = classify(cell_pts[test])
    chain_cls = cls[parent]
    inside = (chain_cls == 1) & in_box
    below = np.zeros(len(v), dtype=bool)
    above = np.zeros(len(v), dtype=bool)
    above[lo_i] = inside
    below[hi_i] = inside
    last = cell_s == b - 1
    o = np.argsort(pair[last])
    return below, above, (pair[last][o], chain_cls[last][o]), len(code), int(test.size)


def boundary_runs(sw: Sweep) -> dict:
    """Maximal runs of boundary pieces along one branch.

    Consecutive boundary pieces of the same branch (component and rank) with the WCW on
    the same side, joined at slab boundaries where the component has no special point,
    are one arc over [a, b]: its real roots neither appear nor swap there.

    Returns a dict of arrays: comp, rank, n_real, v_ref, above, a, b and the indices
    ka, kb of a and b in ``sw.us``.
    """
    idx = np.flatnonzero(sw.boundary)
    if idx.size == 0:
        empty = np.zeros(0, dtype=int)
        return {k: empty for k in ("comp", "rank", "n_real", "v_ref", "above", "a", "b", "ka", "kb")}
    order = np.lexsort((sw.slab[idx], sw.above[idx], sw.rank[idx], sw.comp[idx]))
    idx = idx[order]
    c, r, s, up = sw.comp[idx], sw.rank[idx], sw.slab[idx], sw.above[idx]
    joined = np.zeros(len(idx), dtype=bool)
    if len(idx) > 1:
        cont = (c[1:] == c[:-1]) & (r[1:] == r[:-1]) & (up[1:] == up[:-1]) & (s[1:] == s[:-1] + 1)
        cont &= ~sw.involved[s[1:], c[1:]]
        joined[1:] = cont
    start = np.flatnonzero(~joined)
    end = np.r_[start[1:], len(idx)].astype(int) - 1
    first, last = idx[start], idx[end]
    return {
        "comp": sw.comp[first], "rank": sw.rank[first], "n_real": sw.n_real[first],
        "v_ref": sw.v_mid[first], "above": sw.above[first],
        "a": sw.us[sw.slab[first]], "b": sw.us[sw.slab[last] + 1],
        "ka": sw.slab[first], "kb": sw.slab[last] + 1,
    }
