"""Fast batched wrench-closure test in the null space of W (the null-space form of wrench closure).

Let the columns of ``N`` (m x k, k = m - 6) span the null space of the 6 x m wrench
matrix.  A pose is in the WCW iff rank W = 6 and some ``λ`` gives ``N λ > 0``: the m
rows of N lie in an open half-space of R^k.

The work is done on all poses of a chunk at once, in a "structure of arrays" layout
``(6, m, n)`` (poses last, so that every numpy operation runs over long contiguous
rows):

* Gaussian elimination with complete pivoting: at step s the entry of largest
  magnitude among the rows not yet used is the pivot; its row, divided by the pivot,
  is stored and eliminated from every row.  Back substitution then gives the null
  space in the form ``N = [Y ; I]`` up to a permutation of the rows (rows of the
  pivot columns first, then the k free columns), which is all the half-space test
  needs: it does not depend on the order of the rows.
* Rows of N are normalised to unit length.
* k = 1 (m = 7): the null vector has one strict sign.
* k = 2 (m = 8): the free rows of N are ``e1, e2``, so λ lies in the open positive
  quadrant, ``λ = (cos θ, sin θ)`` with ``0 < θ < π/2``; a unit row at angle φ needs
  ``|θ - φ| < π/2``.  The feasible θ form one interval ``(θ_lo, θ_hi)`` in closed
  form; its width w gives the best worst-case cosine ``sin(w / 2)``.
* k >= 3: exact cone test.  The cone ``{λ : N λ >= 0}`` is pointed (N contains the
  identity); its extreme rays are orthogonal to k - 1 rows of N.  The rows lie in an
  open half-space iff the sum of the (unit) extreme rays is strictly positive on every
  row.  All C(m, k - 1) candidate rays are generalised cross products of k - 1 rows;
  their products with the rows are the k x k minors of ``N = [Y ; I]``, i.e. the
  minors of all sizes of the 6 x k block Y, computed once by Laplace expansion.

Tolerances (dimensionless):

* ``rank_tol``: a pivot below ``rank_tol`` times the largest |entry| of W means
  rank W < 6 (the result is then False).
* ``tol``: rows of N are normalised to unit length; a row shorter than ``tol`` times
  the longest counts as zero (False).  A row counts as strictly positive on a unit
  direction when its cosine with it exceeds ``tol``: for k = 2 the test is
  ``sin(w / 2) > tol``; for k >= 3 a candidate ray (norm > ``tol``) is feasible when
  no row has a cosine below ``-tol``, and the normalised sum of the feasible rays must
  have a cosine above ``tol`` with every row.  Poses whose margin is below about
  ``tol`` are decided either way.
"""

from __future__ import annotations

from functools import lru_cache
from itertools import combinations
from math import asin, comb, pi

import numpy as np

__all__ = ["nullspace_basis", "nullspace_closure", "DEFAULT_TOL", "DEFAULT_RANK_TOL"]

DEFAULT_TOL = 1e-9
DEFAULT_RANK_TOL = 1e-10

_ROWS = 6


# -- work arrays --------------------------------------------------------------------
class _Scratch:
    """Work arrays reused by the chunks of one call.

    Fresh large temporaries per chunk cost more in page faults than the arithmetic
    (glibc returns freed large blocks to the system); each named array is allocated
    once, at the size of the first (largest) chunk, and later chunks use views of it.
    """

    def __init__(self):
        self._arrays: dict[str, np.ndarray] = {}

    def get(self, name: str, shape: tuple[int, ...], dtype=float) -> np.ndarray:
        count = 1
        for d in shape:
            count *= d
        flat = self._arrays.get(name)
        if flat is None or flat.size < count:
            flat = self._arrays[name] = np.empty(count, dtype=dtype)
        return flat[:count].reshape(shape)


# -- elimination --------------------------------------------------------------------
def _soa(W: np.ndarray, scratch: _Scratch) -> np.ndarray:
    """A private C-contiguous copy of W (n, 6, m) in the layout (6, m, n)."""
    n, r, m = W.shape
    A = scratch.get("A", (r, m, n))
    # A W built by wrench_matrix is already a view of (6, m, n) memory: a plain copy.
    np.copyto(A, np.transpose(W, (1, 2, 0)))
    return A


def _eliminate(
    A: np.ndarray, rank_tol: float, scratch: _Scratch
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Gaussian elimination with complete pivoting on a stack (6, m, n), in place.

    Returns
    -------
    D : ndarray, shape (6, m, n)
        Pivot rows divided by their pivot: ``D[s]`` is 1 in column ``piv[s]`` and
        exactly 0 in the columns ``piv[:s]``.
    piv : ndarray of intp, shape (6, n)
        Pivot column of each step.
    full_rank : ndarray of bool, shape (n,)
        Every pivot exceeds ``rank_tol`` times the largest |entry| of A.

    Notes
    -----
    After step s the pivot column is exactly zero in every row (``x - x * 1``), so a
    later pivot never falls in it unless the remaining block is exactly zero (then
    ``full_rank`` is False).  Used rows keep rounding residues; they are excluded from
    the pivot search by a ``-inf`` penalty.
    """
    r, m, n = A.shape
    cols = np.arange(n)
    row_offsets = (np.arange(m) * n)[:, None]
    flat = A.reshape(-1)
    by_column = A.reshape(r, m * n)
    work = scratch.get("work", (r, m, n))
    D = scratch.get("D", (r, m, n))
    piv = scratch.get("piv", (r, n), np.intp)
    row_max = scratch.get("row_max", (r, n))
    penalty = scratch.get("penalty", (r, n))
    penalty[...] = 0.0
    row_index = scratch.get("row_index", (m, n), np.intp)
    abs_row = scratch.get("abs_row", (m, n))
    colv = scratch.get("colv", (r, n))
    full_rank = np.ones(n, dtype=bool)
    threshold = None
    for s in range(r):
        np.abs(A, out=work)
        np.max(work, axis=1, out=row_max)
        if threshold is None:
            threshold = rank_tol * row_max.max(axis=0)
        row_max += penalty
        pr = row_max.argmax(axis=0)  # (n,)
        np.add(row_offsets, pr * (m * n) + cols, out=row_index)
        prow = D[s]
        np.take(flat, row_index, out=prow, mode="clip")  # (m, n)
        np.abs(prow, out=abs_row)
        pc = abs_row.argmax(axis=0)
        at = pc * n + cols
        pval = prow.reshape(-1)[at]
        full_rank &= np.abs(pval) > threshold
        pval[pval == 0.0] = 1.0
        prow /= pval
        np.take(by_column, at, axis=1, out=colv, mode="clip")  # (r, n)
        np.multiply(colv[:, None, :], prow[None, :, :], out=work)
        A -= work
        penalty.reshape(-1)[pr * n + cols] = -np.inf
        piv[s] = pc
    return D, piv, full_rank


def _free_columns(piv: np.ndarray, m: int) -> np.ndarray:
    """The k = m - 6 columns (k, n) that are not pivots, in increasing order.

    Poses with repeated pivots (exactly rank deficient, flagged by the elimination)
    get arbitrary valid column indices.
    """
    used = np.zeros(piv.shape[1], dtype=np.int64)
    for s in range(len(piv)):
        used |= np.left_shift(1, piv[s])
    bits = ((1 << m) - 1) & ~used
    free = np.empty((m - len(piv), piv.shape[1]), dtype=np.intp)
    for j in range(len(free)):
        low = bits & -bits
        free[j] = np.maximum(np.frexp(low.astype(float))[1] - 1, 0)
        bits ^= low
    return free


def _null_rows(D: np.ndarray, piv: np.ndarray, free: np.ndarray, scratch: _Scratch) -> np.ndarray:
    """Rows of N at the pivot columns: Y, shape (6, k, n), with ``N[piv[s]] = Y[s]``.

    The rows of N at the free columns are the identity.
    """
    r, m, n = D.shape
    k = len(free)
    cols = np.arange(n)
    by_column = D.reshape(r, m * n)
    U = scratch.get("U", (r, r, n))  # U[s, j] = D[s, piv[j]]
    np.take(by_column, piv * n + cols, axis=1, out=U, mode="clip")
    Y = scratch.get("Y", (r, k, n))
    np.take(by_column, free * n + cols, axis=1, out=Y, mode="clip")
    np.negative(Y, out=Y)
    tmp = scratch.get("back", (r, k, n))
    for j in range(r - 1, 0, -1):
        np.multiply(U[:j, j, None, :], Y[j][None, :, :], out=tmp[:j])
        Y[:j] -= tmp[:j]
    return Y


def _unit_rows(Y: np.ndarray, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Normalise the rows Y (6, k, n) of N in place; the free rows (unit vectors) have norm 1.

    Returns the unit rows and whether every row of N is longer than ``tol`` times the
    longest one.
    """
    norm = np.sqrt(np.einsum("rkn,rkn->rn", Y, Y))
    longest = np.maximum(norm.max(axis=0), 1.0)
    nonzero = np.all(norm > tol * longest, axis=0)
    norm[norm == 0] = 1.0
    Y /= norm[:, None, :]
    return Y, nonzero


# -- half-space tests ---------------------------------------------------------------
def _positive_k1(Y: np.ndarray, tol: float) -> np.ndarray:
    """k = 1: the unit rows (+1 for the free row) are all +1."""
    return np.all(Y[:, 0, :] > tol, axis=0)


def _positive_k2(Y: np.ndarray, tol: float) -> np.ndarray:
    """k = 2: the feasible directions ``θ`` form an interval of width w; ``sin(w/2) > tol``."""
    phi = np.arctan2(Y[:, 1, :], Y[:, 0, :])  # (6, n), in (-pi, pi]
    lo = np.maximum(phi.max(axis=0) - pi / 2, 0.0)
    hi = np.minimum(phi.min(axis=0) + pi / 2, pi / 2)
    return hi - lo > 2.0 * asin(min(max(tol, 0.0), 1.0))


def _frozen(values) -> np.ndarray:
    """A read-only C-contiguous intp array (the cached plans are shared)."""
    a = np.ascontiguousarray(values, dtype=np.intp)
    a.setflags(write=False)
    return a


@lru_cache(maxsize=None)
def _minor_plan(k: int):
    """Index plan for all square minors of a 6 x k matrix by Laplace expansion.

    Returns ``(index, steps)``: ``index[(R, C)]`` is the row of the minor on rows R and
    columns C in the table (row 0 is the empty minor, 1); ``steps`` lists per size
    r = 1..min(6, k) a tuple ``(start, size, entry, sub)``: the minors of size r fill
    table rows ``start : start + size`` and equal the sum over q < r of
    ``X_signed[entry[q * size + i]] * table[sub[q * size + i]]`` (Laplace expansion
    along the last column), where ``X_signed = [X ; -X]`` is X flattened to
    (2 * 6 * k, n).
    """
    index = {((), ()): 0}
    steps = []
    for r in range(1, min(_ROWS, k) + 1):
        pairs = [(R, C) for R in combinations(range(_ROWS), r) for C in combinations(range(k), r)]
        start = len(index)
        for pair in pairs:
            index[pair] = len(index)
        entry, sub = [], []
        for q in range(r):
            negative = (q + r - 1) % 2 == 1
            for R, C in pairs:
                entry.append(R[q] * k + C[-1] + (_ROWS * k if negative else 0))
                sub.append(index[(R[:q] + R[q + 1 :], C[:-1])])
        steps.append((start, len(pairs), _frozen(entry), _frozen(sub)))
    return index, steps


@lru_cache(maxsize=None)
def _cone_plan(m: int):
    """Candidate extreme rays of ``{λ : N λ >= 0}`` for ``N = [Y ; I_k]`` (m rows).

    For each (k-1)-subset S of the rows and each row i not in S, ``t_i(S) =
    det[N_S ; N_i]`` (the product of row i with the ray of S) is a signed minor of Y;
    the entries at the free rows form the ray λ(S) itself.

    Returns
    -------
    minor : ndarray of intp, shape (C, m - k + 1)
        Per candidate and row not in S, the row of the signed minor table ``[M ; -M]``.
    ray : ndarray of intp, shape (k, C)
        The row of the table holding ``λ(S)_j`` (the entry of free row j), or of the
        zero row appended after the table where free row j is in S.
    """
    k = m - _ROWS
    index, _ = _minor_plan(k)
    total = len(index)
    zero = 2 * total
    minor, ray = [], []
    for S in combinations(range(m), k - 1):
        entries, lam = [], [zero] * k
        for i in range(m):
            if i in S:
                continue
            T = tuple(sorted(S + (i,)))
            swaps = sum(1 for s in S if s > i)
            TY = tuple(t for t in T if t < _ROWS)
            J = [t - _ROWS for t in T if t >= _ROWS]
            r = len(TY)
            cols = tuple(col for col in range(k) if col not in J)
            sign = swaps + sum(range(r, k)) + sum(J)
            entries.append(index[(TY, cols)] + (total if sign % 2 else 0))
            if i >= _ROWS:
                lam[i - _ROWS] = entries[-1]
        minor.append(entries)
        ray.append(lam)
    return _frozen(minor), _frozen(np.array(ray).T)


def _minors(Y: np.ndarray, scratch: _Scratch) -> np.ndarray:
    """All square minors of Y (6, k, n): the signed table ``[M ; -M ; 0]``, (2 * count + 1, n)."""
    _, k, n = Y.shape
    index, steps = _minor_plan(k)
    half = len(index)
    X = scratch.get("X", (2 * _ROWS * k, n))
    X[: _ROWS * k] = Y.reshape(-1, n)
    np.negative(X[: _ROWS * k], out=X[_ROWS * k :])
    table = scratch.get("table", (2 * half + 1, n))
    table[0] = 1.0
    table[-1] = 0.0
    largest = max(len(entry) for _, _, entry, _ in steps)
    x = scratch.get("minor_x", (largest, n))
    y = scratch.get("minor_y", (largest, n))
    for start, size, entry, sub in steps:
        xs, ys = x[: len(entry)], y[: len(entry)]
        np.take(X, entry, axis=0, out=xs, mode="clip")
        np.take(table, sub, axis=0, out=ys, mode="clip")
        xs *= ys
        np.sum(xs.reshape(-1, size, n), axis=0, out=table[start : start + size])
    np.negative(table[:half], out=table[half:-1])
    return table


def _positive_cone(Y: np.ndarray, tol: float, scratch: _Scratch) -> np.ndarray:
    """k >= 3: the sum of the feasible unit extreme rays is positive on every row."""
    r, k, n = Y.shape
    minor, ray = _cone_plan(r + k)
    C = len(minor)
    table = _minors(Y, scratch)
    lam_vec = scratch.get("lam_vec", (k, C, n))  # the candidate rays λ(S)
    np.take(table, ray, axis=0, out=lam_vec, mode="clip")
    lam = scratch.get("lam", (C, n))
    np.einsum("kcn,kcn->cn", lam_vec, lam_vec, out=lam)
    np.sqrt(lam, out=lam)
    # |λ| times the cosines with the rows not in S: running min and max over them.
    low = scratch.get("low", (C, n))
    high = scratch.get("high", (C, n))
    entry = scratch.get("entry", (C, n))
    np.take(table, minor[:, 0], axis=0, out=low, mode="clip")
    high[...] = low
    for p in range(1, minor.shape[1]):
        np.take(table, minor[:, p], axis=0, out=entry, mode="clip")
        np.minimum(low, entry, out=low)
        np.maximum(high, entry, out=high)
    valid = lam > tol
    slack = np.multiply(lam, tol, out=entry)
    weight = scratch.get("weight", (C, n))
    weight[...] = low >= -slack
    weight -= high <= slack
    weight *= valid
    lam[~valid] = 1.0
    weight /= lam
    total = np.einsum("kcn,cn->kn", lam_vec, weight)  # sum of the feasible unit rays
    norm = np.sqrt(np.einsum("kn,kn->n", total, total))
    total /= np.where(norm > 0, norm, 1.0)
    pivot_rows = np.einsum("rkn,kn->rn", Y, total)
    return (norm > 0) & np.all(total > tol, axis=0) & np.all(pivot_rows > tol, axis=0)


# -- public -------------------------------------------------------------------------
def nullspace_basis(
    W: np.ndarray, rank_tol: float = DEFAULT_RANK_TOL
) -> tuple[np.ndarray, np.ndarray]:
    """Null-space bases of a stack of 6 x m matrices by elimination with complete pivoting.

    Parameters
    ----------
    W : ndarray, shape (n, 6, m), m >= 7
    rank_tol : float
        A pivot below ``rank_tol`` times the largest |entry| of W means rank < 6.

    Returns
    -------
    N : ndarray, shape (n, m, m - 6)
        ``W @ N = 0``; rows of the free (non-pivot) columns form the identity.
        Meaningless where ``full_rank`` is False.
    full_rank : ndarray of bool, shape (n,)
    """
    W = np.asarray(W, dtype=float)
    n, r, m = W.shape
    scratch = _Scratch()
    D, piv, full_rank = _eliminate(_soa(W, scratch), rank_tol, scratch)
    free = _free_columns(piv, m)
    Y = _null_rows(D, piv, free, scratch)
    k = m - r
    N = np.zeros((n, m, k))
    poses = np.arange(n)
    N[poses[:, None], piv.T, :] = np.transpose(Y, (2, 0, 1))
    N[poses[:, None], free.T, np.arange(k)[None, :]] = 1.0
    return N, full_rank


#: Poses per chunk of :func:`nullspace_closure` for m <= 8, and the largest number of
#: float64 entries of one work array of the k >= 3 cone test (the chunk shrinks to fit).
_CHUNK_SMALL = 2048
_CONE_ENTRIES = 2**18


def nullspace_closure(
    W: np.ndarray,
    tol: float = DEFAULT_TOL,
    rank_tol: float = DEFAULT_RANK_TOL,
    chunk: int = _CHUNK_SMALL,
) -> np.ndarray:
    """Wrench closure of a stack of wrench matrices by the null-space test.

    Parameters
    ----------
    W : ndarray, shape (n, 6, m), m >= 7
        Wrench matrices (any positive row scaling, e.g. moments divided by a length;
        any memory layout, ``(6, m, n)`` memory as built by
        :func:`~cdpr_design.wrench.wrench_matrix` is fastest).
    tol, rank_tol : float
        See the module docstring.
    chunk : int
        Poses eliminated at once; for m >= 9 the cone test runs on sub-chunks that keep
        its largest work array below ``_CONE_ENTRIES`` float64 entries.

    Returns
    -------
    inside : ndarray of bool, shape (n,)
    """
    W = np.asarray(W, dtype=float)
    n, r, m = W.shape
    k = m - r
    if k < 1:
        return np.zeros(n, dtype=bool)
    chunk = max(1, int(chunk))
    # k >= 3: the cone test runs on sub-chunks small enough for its work arrays.
    sub = max(16, _CONE_ENTRIES // (k * comb(m, k - 1))) if k >= 3 else chunk
    scratch = _Scratch()
    out = np.empty(n, dtype=bool)
    for start in range(0, n, chunk):
        sl = slice(start, min(n, start + chunk))
        D, piv, full_rank = _eliminate(_soa(W[sl], scratch), rank_tol, scratch)
        Y = _null_rows(D, piv, _free_columns(piv, m), scratch)
        U, ok = _unit_rows(Y, tol)
        ok &= full_rank
        if k == 1:
            ok &= _positive_k1(U, tol)
        elif k == 2:
            ok &= _positive_k2(U, tol)
        else:
            for a in range(0, U.shape[2], sub):
                part = slice(a, a + sub)
                ok[part] &= _positive_cone(U[:, :, part], tol, scratch)
        out[sl] = ok
    return out
