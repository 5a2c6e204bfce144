"""Step 4's point test, from the signs of the minors: Theorem 1 on the chirotope.

With rank W = 6 a pose is in the WCW iff every hyperplane spanned by five linearly
independent columns has a column strictly on each side (the seed paper's Theorem 1).
The side of column j with respect to the hyperplane of the 5-set T is the sign of
``det[W_T, w_j]``, which is ``±f_{T ∪ j}`` (the sign of the permutation that sorts
``T, j``).  So the test needs only the signs of the C(m, 6) minors at the point: T is
independent iff some ``f_{T ∪ j}`` is non-zero, separating iff two of them have
opposite signs, and rank W = 6 iff some minor is non-zero.

The tracer evaluates those signs on the plane's exact curve polynomials (flat-face
factors divided out, :mod:`.minors`), at cell middles, which lie off every curve: the
decision needs no tolerance.  Within 1e-9 of a flat face, where the numeric point tests'
margins vanish with the distance, it stays exact.  This module shares no code with
:mod:`cdpr_design.closure`, which the tests use as the independent reference.
"""

from __future__ import annotations

from functools import lru_cache
from itertools import combinations

import numpy as np

from . import kernels, poly

__all__ = ["sign_closure", "PointTest", "hyperplanes"]

#: Entries of the (points, hyperplanes, columns) sign array per chunk (int8: 8 MB).
_ENTRIES = 2**23


@lru_cache(maxsize=None)
def hyperplanes(m: int) -> tuple[np.ndarray, np.ndarray]:
    """For each 5-set T and each j not in T: the index of T ∪ j among the sorted 6-sets
    (lexicographic, as ``itertools.combinations``) and the sign of det[W_T, w_j] / f_{T ∪ j}."""
    index = {S: k for k, S in enumerate(combinations(range(m), 6))}
    idx, sgn = [], []
    for T in combinations(range(m), 5):
        rest = [j for j in range(m) if j not in T]
        idx.append([index[tuple(sorted(T + (j,)))] for j in rest])
        sgn.append([(-1.0) ** sum(t > j for t in T) for j in rest])
    out = np.array(idx, dtype=np.intp), np.array(sgn)
    for a in out:
        a.setflags(write=False)
    return out


@lru_cache(maxsize=None)
def _members(m: int) -> np.ndarray:
    """For each 6-set s, the 6 (hyperplane, slot) pairs of
    ``hyperplanes(m)[0]`` equal to s: (C(m, 6), 6, 2)."""
    idx = hyperplanes(m)[0]
    t, k = np.nonzero(idx >= 0)
    order = np.argsort(idx[t, k], kind="stable")
    out = np.column_stack([t[order], k[order]]).reshape(-1, 6, 2).astype(np.int64)
    out.setflags(write=False)
    return out


class PointTest:
    """The exact point test of a plane: inside the WCW at every orientation of a stack.

    ``C`` (n_o, C(m, 6), 4, 4) are the curves' coefficients in the plane's local
    coordinates and ``sign`` (n_o, C(m, 6)) the factor with sign(f_S) = sign * sign(C(u, v))
    (0 for a curve that vanishes identically).  Calling it on points (n, 2) gives bool (n,).
    """

    def __init__(self, C: np.ndarray, sign: np.ndarray, m: int, compiled: bool | None = None):
        self.C = np.ascontiguousarray(C, dtype=float)
        self.sign = np.ascontiguousarray(np.sign(sign), dtype=np.int8)
        self.m = m
        self.compiled = kernels.COMPILED if compiled is None else compiled
        self.idx, perm = hyperplanes(m)
        self.perm = perm.astype(np.int8)
        if (
            self.compiled
        ):  # the kernels' layout: one row per monomial, signs as floats, signed 6-set codes
            self.terms = kernels.terms(self.C)
            self.fsign = self.sign.astype(float)
            self.code = np.where(self.perm > 0, self.idx, self.idx + self.C.shape[1]).astype(
                np.int32
            )

    def __call__(self, pts) -> np.ndarray:
        pts = np.ascontiguousarray(np.asarray(pts, dtype=float).reshape(-1, 2))
        if self.compiled:
            return kernels.closure_points(self.terms, self.fsign, self.code, pts)
        inside = np.ones(len(pts), dtype=bool)
        for C, sign in zip(self.C, self.sign):
            live = np.flatnonzero(sign != 0)
            todo = np.flatnonzero(inside)
            if not todo.size:
                break
            signs = np.zeros((todo.size, C.shape[0]), dtype=np.int8)
            if live.size:
                vals = np.einsum(
                    "sij,ni,nj->ns", C[live], poly.powers(pts[todo, 0]), poly.powers(pts[todo, 1])
                )
                signs[:, live] = np.sign(vals) * sign[live]
            inside[todo] = sign_closure(signs, self.m)
        return inside

    def along_lines(self, pts, first, owner_o, owner_s) -> np.ndarray:
        """The test at interval middles along lines (in line order; ``first`` starts a
        line; ``owner_o``, ``owner_s``: the orientation and 6-set index of the curve whose
        root lies before each middle, -1 for a bound).  The same answer as calling the
        test; compiled, each interval costs O(1) (:func:`.kernels.closure_lines`)."""
        if not self.compiled:
            return self(pts)
        return kernels.closure_lines(
            self.terms,
            self.fsign,
            self.idx,
            self.perm,
            self.code,
            _members(self.m),
            np.ascontiguousarray(pts, dtype=float),
            np.asarray(first, dtype=np.bool_),
            np.asarray(owner_o, dtype=np.int64),
            np.asarray(owner_s, dtype=np.int64),
        )


def sign_closure(signs: np.ndarray, m: int) -> np.ndarray:
    """Wrench closure from the signs of the minors.

    Parameters
    ----------
    signs : ndarray, shape (n, C(m, 6))
        sign(f_S) at each point (-1, 0 or 1), sets in lexicographic order.
    m : int

    Returns
    -------
    inside : ndarray of bool, shape (n,)
    """
    s = np.asarray(signs, dtype=np.int8)
    idx, perm = hyperplanes(m)
    perm = perm.astype(np.int8)
    out = np.zeros(len(s), dtype=bool)
    chunk = max(1, _ENTRIES // idx.size)
    for a in range(0, len(s), chunk):
        sl = s[a : a + chunk]
        side = sl[:, idx] * perm  # (n, C(m,5), m - 5)
        pos, neg = (side > 0).any(axis=2), (side < 0).any(axis=2)
        out[a : a + chunk] = (sl != 0).any(axis=1) & np.all((pos & neg) | ~(pos | neg), axis=1)
    return out
