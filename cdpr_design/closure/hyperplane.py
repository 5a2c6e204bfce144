"""Wrench closure by the seed paper's Theorem 1: every hyperplane of five columns separates.

With rank W = 6, a pose is in the WCW iff every hyperplane of R^6 spanned by five
linearly independent columns of W is *separating*: some column lies strictly on each
side of it.  There are C(m, 5) candidate hyperplanes (21 for m = 7, 56 for m = 8).

Written independently of :mod:`.nullspace` (no shared code).  The rows of W are first
scaled to unit length (closure does not change under a positive scaling of the rows,
so the tolerances below do not depend on the units of the moments), then the columns
are normalised to unit length.  The normal of the hyperplane through the 5-subset S is the vector
of signed 5 x 5 cofactors ``n_j = (-1)^j det(W_S without row j)`` (``np.linalg.det``),
so ``n · w = det[W_S, w]`` for every column w.  All poses and all subsets are done at
once.

Tolerances (dimensionless, rows then columns of unit length, so every 6 x 6 minor is at most 1
in magnitude by Hadamard's inequality):

* ``rank_tol``: rank W = 6 iff some ``|det[W_S, w_i]|`` (a 6 x 6 minor) exceeds
  ``rank_tol``.  The five columns of S count as linearly independent iff their
  5-volume ``|n|`` exceeds ``rank_tol``.
* ``tol``: column i is strictly on the positive (negative) side when
  ``n · w_i / |n|`` — the sine of its angle with the hyperplane — exceeds ``tol``
  (is below ``-tol``).
"""

from __future__ import annotations

from functools import lru_cache
from itertools import combinations

import numpy as np

__all__ = ["hyperplane_closure", "DEFAULT_TOL", "DEFAULT_RANK_TOL"]

DEFAULT_TOL = 1e-9
DEFAULT_RANK_TOL = 1e-10

#: Upper bound on the float64 entries of the cofactor stack per chunk (about 32 MB).
_ENTRIES = 2**22


@lru_cache(maxsize=None)
def _subsets(m: int) -> tuple[np.ndarray, np.ndarray]:
    """5-subsets of the m columns (C, 5) and their complements (C, m - 5)."""
    five = list(combinations(range(m), 5))
    rest = [[i for i in range(m) if i not in S] for S in five]
    five = np.array(five, dtype=np.intp)
    rest = np.array(rest, dtype=np.intp).reshape(len(five), m - 5)
    five.setflags(write=False)
    rest.setflags(write=False)
    return five, rest


_MINOR_ROWS = np.array(
    [[i for i in range(6) if i != j] for j in range(6)], dtype=np.intp
)  # (6, 5)
_SIGNS = np.array([(-1.0) ** j for j in range(6)])


def _chunk_closure(W: np.ndarray, tol: float, rank_tol: float) -> np.ndarray:
    n, _, m = W.shape
    five, rest = _subsets(m)
    rows = np.linalg.norm(W, axis=2, keepdims=True)
    Wu = W / np.where(rows > 0, rows, 1.0)
    norm = np.linalg.norm(Wu, axis=1, keepdims=True)
    Wu /= np.where(norm > 0, norm, 1.0)
    cols = np.swapaxes(Wu, 1, 2)  # (n, m, 6): the columns as rows
    sub = np.swapaxes(cols[:, five, :], 2, 3)  # (n, C, 6, 5): W_S
    cof = sub[:, :, _MINOR_ROWS, :]  # (n, C, 6, 5, 5): W_S without row j
    normal = _SIGNS * np.linalg.det(cof)  # (n, C, 6)
    volume = np.linalg.norm(normal, axis=2)  # (n, C)
    side = np.einsum("ncj,ncij->nci", normal, cols[:, rest, :])  # (n, C, m - 5): 6 x 6 minors
    full_rank = np.abs(side).reshape(n, -1).max(axis=1) > rank_tol
    independent = volume > rank_tol
    sine = side / np.where(independent, volume, 1.0)[:, :, None]
    separating = (sine.max(axis=2) > tol) & (sine.min(axis=2) < -tol)
    return full_rank & np.all(separating | ~independent, axis=1)


def hyperplane_closure(
    W: np.ndarray, tol: float = DEFAULT_TOL, rank_tol: float = DEFAULT_RANK_TOL
) -> np.ndarray:
    """Wrench closure of a stack of wrench matrices by Theorem 1.

    Parameters
    ----------
    W : array_like, shape (n, 6, m), m >= 7
        Wrench matrices (any positive scaling of rows or columns).
    tol, rank_tol : float
        See the module docstring.

    Returns
    -------
    inside : ndarray of bool, shape (n,)
    """
    W = np.asarray(W, dtype=float)
    if W.ndim != 3 or W.shape[1] != 6:
        raise ValueError(f"Expected wrench matrices of shape (n, 6, m), got {W.shape}")
    n, _, m = W.shape
    out = np.zeros(n, dtype=bool)
    if m < 6:
        return out
    per_pose = len(_subsets(m)[0]) * 6 * 25
    chunk = max(1, _ENTRIES // per_pose)
    for start in range(0, n, chunk):
        sl = slice(start, min(n, start + chunk))
        out[sl] = _chunk_closure(W[sl], tol, rank_tol)
    return out
