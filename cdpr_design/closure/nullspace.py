"""Fast batched wrench-closure test in the null space of W (GUIDE §3, form 2).

Let the columns of ``N`` (m x k, k = m - 6) span the null space of the 6 x m wrench
matrix.  A pose is in the WCW iff rank W = 6 and some ``λ`` gives ``N λ > 0``: the m
rows of N lie in an open half-space of R^k.

* ``N`` comes from batched Gauss–Jordan elimination with complete pivoting (numpy,
  all poses at once): ``W P = [I | F]`` gives ``N = [-F ; I]`` up to the permutation.
* k = 1 (m = 7): the null vector has one strict sign.
* k >= 2: exact cone test.  The cone ``{λ : N λ >= 0}`` is pointed (N has full column
  rank); its extreme rays are orthogonal to k - 1 rows of N.  The rows lie in an open
  half-space iff the sum of the extreme rays is strictly positive on every row.  For
  k = 2 the candidate rays are the rows turned by ±90° (2 m candidates, closed form).

Tolerances (dimensionless, rows of N normalised to unit length):

* ``rank_tol``: a pivot below ``rank_tol`` times the largest |entry| of W means rank < 6.
* ``tol``: a row counts as strictly positive on a direction when its cosine with it
  exceeds ``tol``; a candidate ray is feasible when no row has a cosine below ``-tol``.
  Poses whose closure margin is below about ``tol`` are decided either way.
"""

from __future__ import annotations

from itertools import combinations

import numpy as np

__all__ = ["nullspace_basis", "nullspace_closure", "DEFAULT_TOL", "DEFAULT_RANK_TOL"]

DEFAULT_TOL = 1e-9
DEFAULT_RANK_TOL = 1e-10


def nullspace_basis(W: np.ndarray, rank_tol: float = DEFAULT_RANK_TOL) -> tuple[np.ndarray, np.ndarray]:
    """Null-space bases of a stack of 6 x m matrices by elimination with complete pivoting.

    Parameters
    ----------
    W : ndarray, shape (n, 6, m)

    Returns
    -------
    N : ndarray, shape (n, m, m - 6)
        ``W @ N = 0``; rows of the free columns form the identity.
    full_rank : ndarray of bool, shape (n,)
    """
    A = np.array(W, dtype=float, copy=True)
    n, r, m = A.shape
    idx = np.arange(n)
    scale = np.abs(A).reshape(n, -1).max(axis=1)
    full_rank = scale > 0
    row_free = np.ones((n, r))
    col_free = np.ones((n, m))
    piv_col = np.zeros((n, r), dtype=np.intp)
    for _ in range(r):
        score = np.abs(A) * row_free[:, :, None] * col_free[:, None, :]
        flat = score.reshape(n, -1).argmax(axis=1)
        pr, pc = np.divmod(flat, m)
        pval = A[idx, pr, pc]
        full_rank &= np.abs(pval) > rank_tol * scale
        pval = np.where(pval == 0, 1.0, pval)
        prow = A[idx, pr, :] / pval[:, None]
        colv = A[idx, :, pc]
        colv[idx, pr] = 0.0
        A -= colv[:, :, None] * prow[:, None, :]
        A[idx, pr, :] = prow
        row_free[idx, pr] = 0.0
        col_free[idx, pc] = 0.0
        piv_col[idx, pr] = pc
    col_used = col_free == 0.0
    k = m - r
    free = np.argsort(col_used, axis=1, kind="stable")[:, :k]  # (n, k), False first
    N = np.zeros((n, m, k))
    F = -np.take_along_axis(A, free[:, None, :], axis=2)  # (n, 6, k)
    np.put_along_axis(N, piv_col[:, :, None], F, axis=1)
    N[idx[:, None], free, np.arange(k)[None, :]] = 1.0
    return N, full_rank


def _unit_rows(N: np.ndarray, tol: float) -> tuple[np.ndarray, np.ndarray]:
    norm = np.linalg.norm(N, axis=2)
    nonzero = np.all(norm > tol * norm.max(axis=1, keepdims=True), axis=1)
    return N / np.where(norm > 0, norm, 1.0)[..., None], nonzero


def _orthogonal_complements(V: np.ndarray) -> np.ndarray:
    """Generalised cross product of k-1 vectors in R^k: V (..., k-1, k) -> (..., k)."""
    k = V.shape[-1]
    if k == 2:
        return np.stack([-V[..., 0, 1], V[..., 0, 0]], axis=-1)
    if k == 3:
        return np.cross(V[..., 0, :], V[..., 1, :])
    cols = np.arange(k)
    minors = np.stack([V[..., np.delete(cols, j)] for j in range(k)], axis=-3)  # (..., k, k-1, k-1)
    signs = (-1.0) ** cols
    return signs * np.linalg.det(minors)


def _half_space(U: np.ndarray, tol: float) -> np.ndarray:
    """Whether the unit rows U (n, m, k) lie in an open half-space of R^k (k >= 2)."""
    n, m, k = U.shape
    subsets = np.array(list(combinations(range(m), k - 1)), dtype=np.intp)  # (C, k-1)
    rays = _orthogonal_complements(U[:, subsets, :])  # (n, C, k)
    norm = np.linalg.norm(rays, axis=2, keepdims=True)
    rays = rays / np.where(norm > 0, norm, 1.0)
    cos = np.einsum("nck,nmk->ncm", rays, U)  # (n, C, m)
    valid = norm[..., 0] > tol
    plus = valid & np.all(cos >= -tol, axis=2)
    minus = valid & np.all(cos <= tol, axis=2)
    total = np.einsum("nc,nck->nk", plus.astype(float), rays) - np.einsum("nc,nck->nk", minus.astype(float), rays)
    tnorm = np.linalg.norm(total, axis=1, keepdims=True)
    total = total / np.where(tnorm > 0, tnorm, 1.0)
    return np.all(np.einsum("nk,nmk->nm", total, U) > tol, axis=1) & (tnorm[:, 0] > 0)


def nullspace_closure(W: np.ndarray, tol: float = DEFAULT_TOL, rank_tol: float = DEFAULT_RANK_TOL, chunk: int = 4096) -> np.ndarray:
    """Wrench closure of a stack of wrench matrices by the null-space test.

    Parameters
    ----------
    W : ndarray, shape (n, 6, m), m >= 7
        Wrench matrices (any positive row scaling, e.g. moments divided by a length).
    tol, rank_tol : float
        See the module docstring.

    Returns
    -------
    inside : ndarray of bool, shape (n,)
    """
    W = np.asarray(W, dtype=float)
    n, _, m = W.shape
    out = np.empty(n, dtype=bool)
    step = chunk if m <= 8 else max(1, chunk // (4 * len(list(combinations(range(m), m - 7))) or 1))
    for start in range(0, n, step):
        sl = slice(start, min(n, start + step))
        N, full_rank = nullspace_basis(W[sl], rank_tol)
        U, nonzero = _unit_rows(N, tol)
        if m - 6 == 1:
            ok = np.all(U[:, :, 0] > tol, axis=1)  # the free row is +1, so all must be positive
        else:
            ok = _half_space(U, tol)
        out[sl] = full_rank & nonzero & ok
    return out
