"""The split of merge clusters of intersections by their own uncertainty, compiled
(:func:`.clusters.split_clusters`): a union-find over each cluster's points.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["cluster_keys"]


@njit(cache=True, nogil=True)
def _find(parent, i):
    """The root of i (path halving); roots are their components' smallest index."""
    while parent[i] != i:
        parent[i] = parent[parent[i]]
        i = parent[i]
    return i


@njit(cache=True, nogil=True)
def _link(parent, p, r, idx, separation):
    """Union the points idx of p (., 2) closer than ``separation`` times the larger of
    their uncertainties r (plus 1e-12), each root the smallest index of its component."""
    for a in range(len(idx)):
        i = idx[a]
        for b in range(a + 1, len(idx)):
            j = idx[b]
            if (
                np.hypot(p[i, 0] - p[j, 0], p[i, 1] - p[j, 1])
                <= separation * max(r[i], r[j]) + 1e-12
            ):
                ri, rj = _find(parent, i), _find(parent, j)
                if ri < rj:
                    parent[rj] = ri
                elif rj < ri:
                    parent[ri] = rj


@njit(cache=True, nogil=True)
def cluster_keys(starts, members, pts, radius, certain, separation):
    """:func:`.clusters._cluster_keys` (the same decisions): for the clusters
    ``members[starts[k]:starts[k + 1]]`` (indices into pts, ascending), each member's
    point key within its cluster; O(n^2) time and O(n) memory per cluster of n."""
    key = np.zeros(len(members), dtype=np.int64)
    for k in range(len(starts) - 1):
        a, b = starts[k], starts[k + 1]
        n = b - a
        if n < 2:
            continue
        p, r = pts[members[a:b]], radius[members[a:b]]
        parent = np.arange(n)
        sure = np.flatnonzero(r <= certain)
        comp = np.full(n, -1, dtype=np.int64)
        if len(sure):
            _link(parent, p, r, sure, separation)
            for i in sure:
                comp[i] = _find(parent, i)
            for i in range(
                n
            ):  # an ill-conditioned member joins its nearest sure one, within its reach
                if r[i] <= certain:
                    continue
                best, at = np.inf, -1
                for j in sure:
                    d = np.hypot(p[i, 0] - p[j, 0], p[i, 1] - p[j, 1])
                    if d < best:
                        best, at = d, j
                if best <= separation * r[i] + 1e-12:
                    comp[i] = comp[at]
        rest = np.flatnonzero(comp < 0)
        if len(rest):
            _link(parent, p, r, rest, separation)
            for i in rest:
                comp[i] = n + _find(parent, i)
        key[a:b] = comp
    return key
