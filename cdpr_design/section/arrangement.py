"""Steps 3–4: split the components into arcs and classify them, by a sweep in u.

Between two consecutive special abscissae (intersection points, critical points,
box corners) no two components meet and none has a vertical tangent, so the real
points of the arrangement over that slab are disjoint graphs v = y_k(u), ordered in v:
the arcs.  The cells between consecutive arcs are classified with the point test at
their middle — a point strictly between the two arcs, so nearer to them than to any
other curve — and an arc is a boundary arc iff the cells on its two sides differ
(the COWCW is open; GUIDE §4 step 4).  Each arc is a branch of one component: the
r-th real root in v of its polynomial, followed across the slab by root-finding.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import poly
from .intersect import critical_points, intersections, merge_points

__all__ = ["Piece", "Sweep", "special_points", "sweep"]

#: Roots with |imag| below this (local units) are real at a slab's middle.
REAL_TOL = 1e-7
#: Special abscissae closer than this are one slab boundary.
U_MERGE = 1e-10


@dataclass
class Piece:
    """An arc over one slab: branch ``rank`` (among real roots) of component ``comp``."""

    slab: int
    comp: int
    rank: int
    below: bool  # the cell below is in the WCW
    above: bool  # the cell above is in the WCW

    @property
    def boundary(self) -> bool:
        return self.below != self.above


@dataclass
class Sweep:
    """The swept arrangement: slab abscissae, every arc piece and the special points."""

    us: np.ndarray  # (S + 1,) slab boundaries
    pieces: list
    points: np.ndarray  # (n, 2) special points (local)
    n_cells: int


def special_points(comps, degrees, urange, vrange, inside_box) -> np.ndarray:
    """All pairwise intersections and critical points inside the box, merged, (n, 2)."""
    pts = []
    n = len(comps)
    for i in range(n):
        pts.append(critical_points(comps[i].C, degrees[i], urange, vrange))
        for j in range(i + 1, n):
            if comps[i].bound and comps[j].bound:
                continue
            a, b = (i, j) if degrees[i] >= degrees[j] else (j, i)
            pts.append(intersections(comps[a].C, degrees[a], comps[b].C, degrees[b], urange, vrange))
    pts = np.concatenate([p.reshape(-1, 2) for p in pts]) if pts else np.zeros((0, 2))
    pts = pts[inside_box(pts, 1e-9)]
    return merge_points(pts)


def _real_roots(C, u, d):
    """Real roots in v, sorted, (len(u), d) padded with nan."""
    r = poly.roots_in_v(C, u, d)
    real = np.where(np.isfinite(r) & (np.abs(r.imag) < REAL_TOL), r.real, np.nan)
    return np.sort(real, axis=-1)


def sweep(comps, degrees, points, corners_u, inside_box, classify) -> Sweep:
    """Sweep the arrangement: slabs, arcs, cell classification.

    Parameters
    ----------
    comps : list of Component (bounds included)
    degrees : list of int, degree in v of each component
    points : ndarray (n, 2), special points
    corners_u : ndarray, u of the box corners
    inside_box : callable (pts (n, 2), pad) -> bool (n,)
    classify : callable (pts (n, 2)) -> bool (n,), the point test
    """
    us = np.sort(np.concatenate([points[:, 0], corners_u]))
    keep = np.concatenate([[True], np.diff(us) > U_MERGE])
    us = us[keep]
    lo, hi = corners_u.min(), corners_u.max()
    us = us[(us >= lo) & (us <= hi)]
    mids = (us[:-1] + us[1:]) / 2
    S = len(mids)
    # every real root of every component at every slab middle
    branch_v, branch_c, branch_r, branch_s = [], [], [], []
    for c, (comp, d) in enumerate(zip(comps, degrees)):
        if d < 1:
            continue
        roots = _real_roots(comp.C, mids, d)  # (S, d)
        s_idx, r_idx = np.nonzero(np.isfinite(roots))
        v = roots[s_idx, r_idx]
        pts = np.column_stack([mids[s_idx], v])
        ok = inside_box(pts, 1e-12) if not comp.bound else inside_box(pts, 1e-9)
        branch_v.append(v[ok])
        branch_c.append(np.full(ok.sum(), c))
        branch_r.append(r_idx[ok])
        branch_s.append(s_idx[ok])
    v = np.concatenate(branch_v)
    c = np.concatenate(branch_c)
    r = np.concatenate(branch_r)
    s = np.concatenate(branch_s)
    order = np.lexsort((v, s))
    v, c, r, s = v[order], c[order], r[order], s[order]
    # cells: between consecutive branches of one slab
    same = s[1:] == s[:-1]
    cell_pts = np.column_stack([mids[s[:-1]], (v[:-1] + v[1:]) / 2])[same]
    inside_cells = np.zeros(len(cell_pts), dtype=bool)
    in_box = inside_box(cell_pts, 0.0)
    if in_box.any():
        inside_cells[in_box] = classify(cell_pts[in_box])
    # cell state below and above each branch
    above = np.zeros(len(v), dtype=bool)
    below = np.zeros(len(v), dtype=bool)
    idx = np.flatnonzero(same)
    above[idx] = inside_cells
    below[idx + 1] = inside_cells
    pieces = [Piece(int(si), int(ci), int(ri), bool(b), bool(a)) for si, ci, ri, b, a in zip(s, c, r, below, above)]
    return Sweep(us=us, pieces=pieces, points=points, n_cells=len(cell_pts))
