"""Steps 3–4: split the components into arcs and classify them, by a sweep in u.

Between two consecutive special abscissae (:func:`.clusters.special_points`: intersection
points in the box, critical
points of every component, box corners) no two components meet and none has a
vertical tangent, so over that slab the real points of the arrangement are disjoint
graphs v = y(u), ordered in v: the arcs.  An arc is the r-th real root in v of its
component, followed across the slab by root-finding (:mod:`.loops`).

The cells between consecutive arcs are classified with the point test at their middle,
a point strictly between the two arcs (so nearer to them than to any other curve), and
an arc is a boundary arc iff the cells on its two sides differ (the WCW is open, so
its boundary is where the classes change).  A cell whose two arcs both pass a slab boundary where
neither of their components has a special point is the continuation of the cell between the
same arcs in the previous slab.  Such a chain of cells is classified once, at its
widest cell: a chain often starts in a sliver next to a point where several curves
meet, where the point test's margin vanishes and its decision is arbitrary.  The test
runs about once per special point rather than once per cell and slab.

The line primitives (:class:`.lines.Box`, :func:`.lines.line_roots`,
:func:`.lines.prune_components`) and :func:`.clusters.special_points` lived here
before and are still importable from this module.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import poly
from .clusters import special_points
from .lines import REAL_TOL, Box, line_roots, prune_components

__all__ = [
    "Sweep",
    "slab_boundaries",
    "sweep",
    "boundary_runs",
    "Box",
    "line_roots",
    "prune_components",
    "special_points",
]

#: Special abscissae closer than this are one slab boundary.
U_MERGE = 1e-10
#: Arc pieces swept at once (~150 bytes each); a larger arrangement is swept in runs of
#: slabs, keeping only their boundary pieces, so that its memory stays bounded.
CHUNK_PIECES = 200_000


@dataclass
class Sweep:
    """The swept arrangement.

    ``us`` are the slab boundaries (S + 1,); branch arrays (one entry per arc piece):
    ``slab``, ``comp``, ``rank``, ``v_mid``, ``below``/``above`` (WCW on that side).

    Attributes
    ----------
    us : np.ndarray
    slab : np.ndarray
    comp : np.ndarray
    rank : np.ndarray
    n_real : np.ndarray
    v_mid : np.ndarray
    below : np.ndarray
    above : np.ndarray
    points : np.ndarray
        (n, 2) special points (local)
    point_slab : np.ndarray
        (n,) index into us of each special point's abscissa
    involved : np.ndarray
        (S + 1, n_comp): component has a special point at us[k]
    n_cells : int
    n_tests : int
    point_owners : list
        Components truly through each special point (arc ends snap there)
    complete : bool
        Every piece kept (False: the boundary pieces only, see sweep)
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


def sweep(
    comps, degrees, points, owners, critical, corners_u, inside_box, classify, strict=None
) -> Sweep:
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
        involved[
            np.repeat(k, [len(own) for own in owners]), [c for own in owners for c in own]
        ] = True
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
        below, above, carry, cells, tests = _classify_cells(
            s, c, r, v, mids, involved, inside_box, classify, carry, a, b, 4 * n_comp
        )
        keep = below != above if chunked else slice(None)
        parts.append((s[keep], c[keep], r[keep], nr[keep], v[keep], below[keep], above[keep]))
        n_cells, n_tests = n_cells + cells, n_tests + tests
    s, c, r, nr, v, below, above = (np.concatenate(x) for x in zip(*parts))
    return Sweep(
        us=us,
        slab=s,
        comp=c,
        rank=r,
        n_real=nr,
        v_mid=v,
        below=below,
        above=above,
        points=points,
        point_slab=k,
        involved=involved,
        n_cells=n_cells,
        n_tests=n_tests,
        point_owners=strict if strict is not None else owners,
        complete=not chunked,
    )


def _pieces(C, deg, bound, mids, a: int, b: int, inside_box) -> tuple:
    """Every real root in the box of every component (coefficients C (N, 4, 4), degrees in
    v, bound flags) at the slab middles ``mids[a:b]``, batched by degree: slab, component,
    rank, number of real roots and v of each piece, sorted by slab and v."""
    parts = []
    for d in np.unique(deg[deg >= 1]):
        cs = np.flatnonzero(deg == d)
        coef = poly.coefficients_rows(
            C[cs], np.broadcast_to(mids[a:b], (len(cs), b - a))
        )  # (nc, S, 4)
        r = poly.roots_from_coefficients(coef, int(d))  # (nc, S, d)
        roots = np.sort(
            np.where(np.isfinite(r) & (np.abs(r.imag) < REAL_TOL), r.real, np.nan), axis=-1
        )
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


def _classify_cells(
    s, c, r, v, mids, involved, inside_box, classify, carry, a: int, b: int, kb: int
) -> tuple:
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
        return {
            k: empty for k in ("comp", "rank", "n_real", "v_ref", "above", "a", "b", "ka", "kb")
        }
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
        "comp": sw.comp[first],
        "rank": sw.rank[first],
        "n_real": sw.n_real[first],
        "v_ref": sw.v_mid[first],
        "above": sw.above[first],
        "a": sw.us[sw.slab[first]],
        "b": sw.us[sw.slab[last] + 1],
        "ka": sw.slab[first],
        "kb": sw.slab[last] + 1,
    }
