"""Step 2, completed: the special points of an arrangement, from its pairwise intersections.

The intersections of every pair of components and the critical points of each
(:mod:`~cdpr_design.section.intersect`) are merged into special points: clusters within the merge
tolerance, split again where their members are distinct beyond their own uncertainty (families of
nearly coincident curves next to a flat face), where three or more curves pass through
one point made that point again (:func:`.pencil.concurrent`), each represented by the
member nearest to all its curves at once.  Each special point also records the components through
it: every one within the merge tolerance (which stops a cell inheriting its class across
it), and those through it to its own uncertainty (where arc ends are snapped).
"""

from __future__ import annotations

import numpy as np

from . import kernels, poly
from .intersect import MERGE_TOL, intersect_pairs, merge_points
from .pencil import concurrent

__all__ = [
    "special_points",
    "split_clusters",
    "representatives",
    "CERTAIN",
    "SEPARATION",
    "OWNER_TOL",
]

#: (component, special point) pairs evaluated at once when the components through the
#: points are found (~100 bytes each).
CHUNK_PAIRS = 200_000
#: A component within this distance (local units) of a special point passes through it.
OWNER_TOL = 1e-6


#: Intersections with an uncertainty below this (local units) are well-conditioned.
CERTAIN = 1e-10


#: Intersections closer than this many times their uncertainty are the same point.
SEPARATION = 4.0


#: Rows of a cluster's distance matrix taken at once (2 MB per 1,000 columns).
CHUNK = 256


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
    pairs = np.concatenate(
        [np.column_stack([np.where(swap, j, i), np.where(swap, i, j)]).reshape(-1, 2), crit]
    )
    is_crit = np.zeros(len(pairs), dtype=bool)
    is_crit[len(pairs) - len(crit) :] = True
    pts, owner, residual = intersect_pairs(Cs, dvs, pairs, urange, both=is_crit)
    keep = is_crit[owner] | inside_box(pts, 1e-9)
    pts, owner, residual = pts[keep], owner[keep], residual[keep]
    # clusters within the merge tolerance, split where their points are distinct beyond
    # their own uncertainty (families of nearly coincident curves next to a flat face)
    _, cluster = merge_points(pts, score=residual - is_crit[owner])
    radius = _uncertainty(Cs[pairs[owner, 0]], Cs[pairs[owner, 1]], pts)
    label = split_clusters(cluster, pts, radius)
    pair_comps = base[pairs[owner]]  # (n, 2): the two components of each point's pair
    # where three or more curves pass through one point, their pairs' points are that point
    label, pts, pencil = concurrent(cluster, label, pts, pair_comps, is_crit[owner], Cs[:n])
    radius = np.maximum(radius, pencil)
    chosen = representatives(label, pts, pair_comps, is_crit[owner], comps)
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
    step = max(1, CHUNK_PAIRS // max(1, n))
    for a in range(0, len(merged), step):  # (components, points) in bounded runs of points
        f, g = _value_and_slope(C, merged[a : a + step, 0], merged[a : a + step, 1])
        c, k = np.nonzero(f <= OWNER_TOL * g + 1e-15)
        broad.append((a + k, c))
        c, k = np.nonzero(_distance(f, g) <= reach[a : a + step])
        sure.append((a + k, c))
    owners = _sets(len(merged), *map(np.concatenate, zip(*broad)), n)
    strict = _sets(len(merged), *map(np.concatenate, zip(*sure)), n)
    return merged, owners, critical, strict


def _sets(n_points: int, point, comp, n_comp: int) -> list[set]:
    """The set of components ``comp`` paired with each of the points 0..n_points-1 in ``point``."""
    key = np.unique(np.asarray(point, dtype=np.int64) * n_comp + comp)
    at, c = np.divmod(key, n_comp)
    return (
        [set(x) for x in np.split(c.tolist(), np.searchsorted(at, np.arange(1, n_points)))]
        if n_points
        else []
    )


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
    e = eps * np.maximum(
        np.einsum("nij,ni,nj->n", np.abs(F), np.abs(PU), np.abs(PV)),
        np.einsum("nij,ni,nj->n", np.abs(G), np.abs(PU), np.abs(PV)),
    )
    J = np.stack(
        [
            np.stack(
                [poly.evaluate_rows(poly.d_du(F), u, v), poly.evaluate_rows(poly.d_dv(F), u, v)],
                -1,
            ),
            np.stack(
                [poly.evaluate_rows(poly.d_du(G), u, v), poly.evaluate_rows(poly.d_dv(G), u, v)],
                -1,
            ),
        ],
        -2,
    )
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
        i, j = np.nonzero(
            _distances(p[rows], p) <= SEPARATION * np.maximum(r[rows, None], r[None, :]) + 1e-12
        )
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
        d = _distances(p[a : a + CHUNK], q)
        index[a : a + CHUNK] = np.argmin(d, axis=1)
        dist[a : a + CHUNK] = d[np.arange(len(d)), index[a : a + CHUNK]]
    return index, dist


def split_clusters(label, pts, radius) -> np.ndarray:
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
        key[members] = kernels.cluster_keys(
            starts,
            members,
            np.ascontiguousarray(pts, dtype=float),
            np.ascontiguousarray(radius, dtype=float),
            CERTAIN,
            SEPARATION,
        )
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
        m = members[starts[k] : starts[k + 1]]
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


def representatives(label, pts, pair_comps, is_crit, comps) -> np.ndarray:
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
    curves = np.unique(
        np.repeat(label[multi], 2) * n_comp + pair_comps[multi].ravel()
    )  # (cluster, curve)
    cluster, curve = np.divmod(curves, n_comp)
    start = np.searchsorted(cluster, label[multi])
    count = np.searchsorted(cluster, label[multi], side="right") - start
    mem = np.repeat(multi, count)
    cur = curve[
        np.repeat(start, count) + np.arange(len(mem)) - np.repeat(np.cumsum(count) - count, count)
    ]
    dist = np.zeros(len(label))
    if len(mem):
        C = np.array([comps[c].C for c in cur])
        u, v = pts[mem, 0], pts[mem, 1]
        f = np.abs(poly.evaluate_rows(C, u, v))
        g = np.hypot(
            poly.evaluate_rows(poly.d_du(C), u, v), poly.evaluate_rows(poly.d_dv(C), u, v)
        )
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
