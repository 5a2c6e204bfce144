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

__all__ = ["sign_closure"]

#: Entries of the (points, hyperplanes, columns) sign array per chunk (int8: 8 MB).
_ENTRIES = 2**23


@lru_cache(maxsize=None)
def _hyperplanes(m: int) -> tuple[np.ndarray, np.ndarray]:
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
    idx, perm = _hyperplanes(m)
    perm = perm.astype(np.int8)
    out = np.zeros(len(s), dtype=bool)
    chunk = max(1, _ENTRIES // idx.size)
    for a in range(0, len(s), chunk):
        sl = s[a : a + chunk]
        side = sl[:, idx] * perm  # (n, C(m,5), m - 5)
        pos, neg = (side > 0).any(axis=2), (side < 0).any(axis=2)
        out[a : a + chunk] = (sl != 0).any(axis=1) & np.all((pos & neg) | ~(pos | neg), axis=1)
    return out
