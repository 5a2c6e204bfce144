"""Facet terms of the capacity margin in a plane: values, exact gradients, and all at once (numba).

Fix the orientation R and the height z.  At p = (x, y, z) the columns are
``w_i = [u_i ; (R b_i / L) x u_i]`` (``u_i`` the unit cable direction, moments divided by
the moment scale L, as in :mod:`.capacity`).  For a 5-subset S of columns let ``N_S`` be
their generalized cross product (``det[W_S | x] = N_S · x``, ``N_S,k = (-1)^(k+1)
det(W_S without row k)``, 0-based k) and ``n = N_S / |N_S|``.  The **term** of S and the
side ``sigma0 = ±1`` is

    s_T(p) = sum_j |n · w_j| dt_j / 2 - sum_k |n_k| h_k - sigma0 n · (W mid - q) - threshold,

so that the capacity margin minus the decision threshold is the least term over every
kept S and both sides (:func:`.capacity.zonotope_margin` realises the side by ``|.|``).
Where the signs ``sigma_j = sign(n · w_j)`` (j not in S) and ``rho_k = sign(n_k)`` hold,
``s_T = n · V`` with

    V = sum_{j not in S} (sigma_j dt_j / 2 - sigma0 mid_j) w_j - rho ∘ h + sigma0 q,

a smooth function (square roots of cable lengths only): a **piece**.  Its gradient is
exact in closed form: ``ds = dn · V + n · dV`` with ``dn = -A (A^T A)^-1 dA^T n``
(A = W_S; n stays orthogonal to the five columns and of unit length) and
``du_i/dp = -(I - u_i u_i^T) / |l_i|``.  The signs flip where ``n · w_j = 0`` (the
cubic curve of the 6-set S ∪ {j}) or ``n_k = 0``: there the term is continuous with a kink.

The four sides of the traced bounds are terms too (``K · distance`` inside, K the
``bound_slope``), so that the cross-section inside them is ``{min over terms > 0}``.

Term ids: ``(o * K + S) * 2 + (sigma0 > 0)`` for orientation o and the S-th 5-subset of
``itertools.combinations(range(m), 5)`` (K of them), then ``n_facets + b`` for the bounds'
sides b = 0 (y >= ymin), 1 (x <= xmax), 2 (y <= ymax), 3 (x >= xmin).

A **pattern** (int8, m + 6) holds sigma_j (0 for j in S and where dt_j = 0) then rho_k (0
where h_k = 0); a sign within ``KINK_TOL`` of zero is 0: it does not matter to the value
(an n · w_j that vanishes on the whole plane, a 6-set of dependent columns).

All terms at once (:func:`values`) use the 5 x 5 minors of W as exterior products of
its rows (Laplace expansion, ~4 C(m, 5) multiply-adds per omitted row), the single
terms pivoted LU determinants; the tests compare both with :func:`.capacity.zonotope_margin`.
"""

from __future__ import annotations

import math
from functools import lru_cache
from itertools import combinations

import numpy as np
from numba import njit

__all__ = [
    "wedge_tables",
    "basis_tables",
    "complements",
    "KINK_TOL",
    "columns",
    "term",
    "values",
    "n_facets",
]

#: |n · w_j| or |n_k| below this is sign 0 in a pattern (unit normal, columns of norm ~1).
KINK_TOL = 1e-12


@lru_cache(maxsize=None)
def wedge_tables(m: int) -> tuple:
    """Laplace tables of the k x k minors, k = 2..5, over the columns' k-subsets
    (itertools.combinations order): for subset i and position p, the index of the subset
    without its p-th column (one level down) and that column.  Four arrays (C(m, k), k, 2)."""
    levels = [list(combinations(range(m), k)) for k in range(6)]
    index = [{c: i for i, c in enumerate(lv)} for lv in levels]
    out = []
    for k in range(2, 6):
        t = np.empty((len(levels[k]), k, 2), dtype=np.int64)
        for i, T in enumerate(levels[k]):
            for p, c in enumerate(T):
                t[i, p, 0] = index[k - 1][T[:p] + T[p + 1 :]]
                t[i, p, 1] = c
        t.setflags(write=False)
        out.append(t)
    return tuple(out)


def n_facets(n_orientations: int, m: int) -> int:
    """Number of facet term ids (the bounds' sides follow)."""
    return n_orientations * math.comb(m, 5) * 2


@njit(cache=True, nogil=True)
def columns(C, B, x, y, W, Wx, Wy):
    """Columns (6, m) and their x and y derivatives at (x, y) of one orientation:
    C (m, 3) = A_i - R b_i - (0, 0, z), B (m, 3) = R b_i / L.  Returns the least cable length."""
    m = C.shape[0]
    least = np.inf
    for i in range(m):
        lx = C[i, 0] - x
        ly = C[i, 1] - y
        lz = C[i, 2]
        r = math.sqrt(lx * lx + ly * ly + lz * lz)
        if r < least:
            least = r
        ux = lx / r
        uy = ly / r
        uz = lz / r
        bx = B[i, 0]
        by = B[i, 1]
        bz = B[i, 2]
        W[0, i] = ux
        W[1, i] = uy
        W[2, i] = uz
        W[3, i] = by * uz - bz * uy
        W[4, i] = bz * ux - bx * uz
        W[5, i] = bx * uy - by * ux
        # d u / d x = -(e_x - u u_x) / r, d u / d y = -(e_y - u u_y) / r
        ax = (ux * ux - 1.0) / r
        ay = ux * uy / r
        az = ux * uz / r
        Wx[0, i] = ax
        Wx[1, i] = ay
        Wx[2, i] = az
        Wx[3, i] = by * az - bz * ay
        Wx[4, i] = bz * ax - bx * az
        Wx[5, i] = bx * ay - by * ax
        ax = uy * ux / r
        ay = (uy * uy - 1.0) / r
        az = uy * uz / r
        Wy[0, i] = ax
        Wy[1, i] = ay
        Wy[2, i] = az
        Wy[3, i] = by * az - bz * ay
        Wy[4, i] = bz * ax - bx * az
        Wy[5, i] = bx * ay - by * ax
    return least


@njit(cache=True, nogil=True)
def _det5(M):
    """Determinant of M (5, 5), overwritten (LU with partial pivoting)."""
    d = 1.0
    for k in range(5):
        p = k
        best = abs(M[k, k])
        for i in range(k + 1, 5):
            if abs(M[i, k]) > best:
                best = abs(M[i, k])
                p = i
        if best == 0.0:
            return 0.0
        if p != k:
            for j in range(k, 5):
                t = M[k, j]
                M[k, j] = M[p, j]
                M[p, j] = t
            d = -d
        piv = M[k, k]
        d *= piv
        for i in range(k + 1, 5):
            f = M[i, k] / piv
            if f != 0.0:
                for j in range(k + 1, 5):
                    M[i, j] -= f * M[k, j]
    return d


@njit(cache=True, nogil=True)
def _cross5(W, S, N, M):
    """Generalized cross product of the columns S (5,) of W (6, m) into N (6,); returns |N|."""
    nn = 0.0
    for k in range(6):
        r = 0
        for i in range(6):
            if i == k:
                continue
            for c in range(5):
                M[r, c] = W[i, S[c]]
            r += 1
        d = _det5(M)
        N[k] = d if k % 2 == 1 else -d
        nn += N[k] * N[k]
    return math.sqrt(nn)


@njit(cache=True, nogil=True)
def _solve5(G, R, nr):
    """Solve G (5, 5) X = R (5, nr) in place (R becomes X; G overwritten), partial pivoting.
    Returns False when G is singular."""
    for k in range(5):
        p = k
        best = abs(G[k, k])
        for i in range(k + 1, 5):
            if abs(G[i, k]) > best:
                best = abs(G[i, k])
                p = i
        if best == 0.0:
            return False
        if p != k:
            for j in range(5):
                t = G[k, j]
                G[k, j] = G[p, j]
                G[p, j] = t
            for j in range(nr):
                t = R[k, j]
                R[k, j] = R[p, j]
                R[p, j] = t
        for i in range(k + 1, 5):
            f = G[i, k] / G[k, k]
            if f != 0.0:
                for j in range(k + 1, 5):
                    G[i, j] -= f * G[k, j]
                for j in range(nr):
                    R[i, j] -= f * R[k, j]
    for k in range(4, -1, -1):
        for j in range(nr):
            s = R[k, j]
            for i in range(k + 1, 5):
                s -= G[k, i] * R[i, j]
            R[k, j] = s / G[k, k]
    return True


@njit(cache=True, nogil=True)
def bound_term(b, bounds, slope, x, y, grad):
    """Value and gradient of the bounds' side b (0 bottom, 1 right, 2 top, 3 left)."""
    if b == 0:
        grad[0] = 0.0
        grad[1] = slope
        return slope * (y - bounds[2])
    if b == 1:
        grad[0] = -slope
        grad[1] = 0.0
        return slope * (bounds[1] - x)
    if b == 2:
        grad[0] = 0.0
        grad[1] = -slope
        return slope * (bounds[3] - y)
    grad[0] = slope
    grad[1] = 0.0
    return slope * (x - bounds[0])


@njit(cache=True, nogil=True)
def term(C, B, S, sigma0, mid, spread, q, h, thr, rank_tol, x, y, pat, fixed, grad, kv, kg):
    """One facet term at (x, y): value (NaN when S spans no hyperplane) and gradient into
    ``grad`` (2,).

    C, B : (m, 3) of the term's orientation (:func:`columns`); S : (5,) int; sigma0 : ±1.
    pat : (m + 6,) int8 pattern.  ``fixed``: use it (the smooth piece it names, continued
    past its kinks); otherwise it is set to the signs at (x, y) (0 within ``KINK_TOL``),
    keeping a nonzero entry of ``pat`` where the sign there is 0.
    kv, kg : (m + 6,), (m + 6, 2): the kink functions n · w_j, n_k and their gradients.
    """
    m = C.shape[0]
    W = np.empty((6, m))
    Wx = np.empty((6, m))
    Wy = np.empty((6, m))
    columns(C, B, x, y, W, Wx, Wy)
    M = np.empty((5, 5))
    N = np.empty(6)
    nrm = _cross5(W, S, N, M)
    vol = nrm
    for c in range(5):
        s = 0.0
        for r in range(6):
            s += W[r, S[c]] * W[r, S[c]]
        vol /= math.sqrt(s)
    if not vol > rank_tol:
        grad[0] = np.nan
        grad[1] = np.nan
        return np.nan
    n = N / nrm
    inS = np.zeros(m, dtype=np.bool_)
    for c in range(5):
        inS[S[c]] = True
    # the pattern
    for j in range(m):
        d = 0.0
        for r in range(6):
            d += n[r] * W[r, j]
        kv[j] = d
        if not fixed:
            if inS[j] or spread[j] == 0.0:
                pat[j] = 0
            elif d > KINK_TOL:
                pat[j] = 1
            elif d < -KINK_TOL:
                pat[j] = -1
    for k in range(6):
        kv[m + k] = n[k]
        if not fixed:
            if h[k] == 0.0:
                pat[m + k] = 0
            elif n[k] > KINK_TOL:
                pat[m + k] = 1
            elif n[k] < -KINK_TOL:
                pat[m + k] = -1
    # V and its derivatives
    V = np.empty(6)
    Vx = np.zeros(6)
    Vy = np.zeros(6)
    for r in range(6):
        V[r] = sigma0 * q[r] - pat[m + r] * h[r]
    for j in range(m):
        if inS[j]:
            continue
        a = pat[j] * spread[j] - sigma0 * mid[j]
        if a == 0.0:
            continue
        for r in range(6):
            V[r] += a * W[r, j]
            Vx[r] += a * Wx[r, j]
            Vy[r] += a * Wy[r, j]
    value = 0.0
    for r in range(6):
        value += n[r] * V[r]
    # dn = -A (A^T A)^-1 dA^T n
    G = np.empty((5, 5))
    R = np.empty((5, 2))
    for a in range(5):
        for b in range(5):
            s = 0.0
            for r in range(6):
                s += W[r, S[a]] * W[r, S[b]]
            G[a, b] = s
        sx = 0.0
        sy = 0.0
        for r in range(6):
            sx += Wx[r, S[a]] * n[r]
            sy += Wy[r, S[a]] * n[r]
        R[a, 0] = sx
        R[a, 1] = sy
    _solve5(G, R, 2)
    nx = np.zeros(6)
    ny = np.zeros(6)
    for r in range(6):
        sx = 0.0
        sy = 0.0
        for a in range(5):
            sx += W[r, S[a]] * R[a, 0]
            sy += W[r, S[a]] * R[a, 1]
        nx[r] = -sx
        ny[r] = -sy
    gx = 0.0
    gy = 0.0
    for r in range(6):
        gx += nx[r] * V[r] + n[r] * Vx[r]
        gy += ny[r] * V[r] + n[r] * Vy[r]
    grad[0] = gx
    grad[1] = gy
    for j in range(m):
        sx = 0.0
        sy = 0.0
        for r in range(6):
            sx += nx[r] * W[r, j] + n[r] * Wx[r, j]
            sy += ny[r] * W[r, j] + n[r] * Wy[r, j]
        kg[j, 0] = sx
        kg[j, 1] = sy
    for k in range(6):
        kg[m + k, 0] = nx[k]
        kg[m + k, 1] = ny[k]
    return value - thr


@njit(cache=True, nogil=True)
def _wedge(prev, row, tab, out):
    """The next exterior power: out[i] = det of the rows so far and ``row`` on the columns of
    subset i, by Laplace expansion along ``row`` (the last row; cofactor signs alternate
    from (-1)^(k + 1) at the first position)."""
    k = tab.shape[1]
    n = tab.shape[0]
    if k == 2:
        for i in range(n):
            out[i] = (
                row[tab[i, 1, 1]] * prev[tab[i, 1, 0]] - row[tab[i, 0, 1]] * prev[tab[i, 0, 0]]
            )
    elif k == 3:
        for i in range(n):
            out[i] = (
                row[tab[i, 0, 1]] * prev[tab[i, 0, 0]]
                - row[tab[i, 1, 1]] * prev[tab[i, 1, 0]]
                + row[tab[i, 2, 1]] * prev[tab[i, 2, 0]]
            )
    elif k == 4:
        for i in range(n):
            out[i] = (
                row[tab[i, 1, 1]] * prev[tab[i, 1, 0]]
                - row[tab[i, 0, 1]] * prev[tab[i, 0, 0]]
                + row[tab[i, 3, 1]] * prev[tab[i, 3, 0]]
                - row[tab[i, 2, 1]] * prev[tab[i, 2, 0]]
            )
    else:
        for i in range(n):
            out[i] = (
                row[tab[i, 0, 1]] * prev[tab[i, 0, 0]]
                - row[tab[i, 1, 1]] * prev[tab[i, 1, 0]]
                + row[tab[i, 2, 1]] * prev[tab[i, 2, 0]]
                - row[tab[i, 3, 1]] * prev[tab[i, 3, 0]]
                + row[tab[i, 4, 1]] * prev[tab[i, 4, 0]]
            )


@njit(cache=True, nogil=True)
def _minors(W, t2, t3, t4, t5, D):
    """D (6, C(m, 5)): D[k, S] = det(W without row k, on the columns S)."""
    m = W.shape[1]
    P2 = np.empty(t2.shape[0])
    P3 = np.empty(t3.shape[0])
    P4 = np.empty(t4.shape[0])
    Q3 = np.empty(t3.shape[0])
    Q4 = np.empty(t4.shape[0])
    r0 = W[0]
    _wedge(r0, W[1], t2, P2)
    _wedge(P2, W[2], t3, P3)
    _wedge(P3, W[3], t4, P4)
    _wedge(P4, W[4], t5, D[5])
    _wedge(P4, W[5], t5, D[4])
    _wedge(P3, W[4], t4, Q4)
    _wedge(Q4, W[5], t5, D[3])
    _wedge(P2, W[3], t3, Q3)
    _wedge(Q3, W[4], t4, Q4)
    _wedge(Q4, W[5], t5, D[2])
    _wedge(r0, W[2], t2, P2)  # rows 0, 2, 3, 4, 5
    _wedge(P2, W[3], t3, Q3)
    _wedge(Q3, W[4], t4, Q4)
    _wedge(Q4, W[5], t5, D[1])
    _wedge(W[1], W[2], t2, P2)  # rows 1 .. 5
    _wedge(P2, W[3], t3, Q3)
    _wedge(Q3, W[4], t4, Q4)
    _wedge(Q4, W[5], t5, D[0])
    return m


@njit(cache=True, nogil=True)
def _columns0(C, B, x, y, W, norms):
    """Columns (6, m) at (x, y) and their norms; returns the least cable length."""
    m = C.shape[0]
    least = np.inf
    for i in range(m):
        lx = C[i, 0] - x
        ly = C[i, 1] - y
        lz = C[i, 2]
        r = math.sqrt(lx * lx + ly * ly + lz * lz)
        if r < least:
            least = r
        ux = lx / r
        uy = ly / r
        uz = lz / r
        bx = B[i, 0]
        by = B[i, 1]
        bz = B[i, 2]
        W[0, i] = ux
        W[1, i] = uy
        W[2, i] = uz
        a = by * uz - bz * uy
        b = bz * ux - bx * uz
        c = bx * uy - by * ux
        W[3, i] = a
        W[4, i] = b
        W[5, i] = c
        norms[i] = math.sqrt(ux * ux + uy * uy + uz * uz + a * a + b * b + c * c)
    return least


#: Largest m with the basis tables (:func:`basis_tables`): a 5-subset holds at most
#: m - 6 <= 2 columns outside a basis, so its normal is a cross product of at most three.
BASIS_MAX_M = 8
#: The basis path is used where the least pivot of the columns' complete-pivoting
#: elimination is at least this fraction of the largest (condition ~ its inverse): the
#: normals then carry the minors' rounding to ~1e-13; elsewhere the minors are used.
BASIS_PIVOT = 1e-3


@lru_cache(maxsize=None)
def basis_tables(m: int) -> tuple:
    """Tables of the 5-subsets' normals in the coordinates of a basis of 6 columns.

    For a basis B (a 6-subset, sorted) of the columns and Λ = W_B^-1 W, the column j of
    B is a unit vector of Λ, so the generalized cross product of a 5-subset S has
    ``det[W_S | x] = det(W_B) sign_S det[Λ_F[R] | y_R]`` with ``y = W_B^-1 x``, F the
    columns of S outside B and R the rows of Λ that S's basis columns leave (|R| = |F| + 1):
    ``N_S = det(W_B) sign_S W_B^-T c``, c on R the cross product of Λ_F[R].

    Returns (lookup (2^m,) the basis index of a column mask or -1, sign (nB, K), dim (nB,
    K) = |R|, rows (nB, K, 3), extra (nB, K, 2) the columns F), all empty unless
    6 <= m <= :data:`BASIS_MAX_M`.
    """
    if not 6 <= m <= BASIS_MAX_M:
        return (
            np.full(1, -1, dtype=np.int64),
            np.zeros((0, 0)),
            np.zeros((0, 0), dtype=np.int64),
            np.zeros((0, 0, 3), dtype=np.int64),
            np.zeros((0, 0, 2), dtype=np.int64),
        )
    bases = list(combinations(range(m), 6))
    fives = list(combinations(range(m), 5))
    lookup = np.full(2**m, -1, dtype=np.int64)
    sign = np.zeros((len(bases), len(fives)))
    dim = np.zeros((len(bases), len(fives)), dtype=np.int64)
    rows = np.full((len(bases), len(fives), 3), -1, dtype=np.int64)
    extra = np.full((len(bases), len(fives), 2), -1, dtype=np.int64)
    for b, B in enumerate(bases):
        lookup[sum(1 << j for j in B)] = b
        pos = {j: i for i, j in enumerate(B)}
        for c, S in enumerate(fives):
            unit_rows = {pos[j] for j in S if j in pos}
            R = [r for r in range(6) if r not in unit_rows]
            F = [j for j in S if j not in pos]
            # the bijection columns -> rows of [Λ_S | y]: a basis column to its unit row,
            # the others (F in S order, then y) to R in order
            rest = iter(R)
            sigma = [pos[j] if j in pos else next(rest) for j in S] + [next(rest)]
            inversions = sum(1 for i in range(6) for k in range(i + 1, 6) if sigma[i] > sigma[k])
            sign[b, c] = -1.0 if inversions % 2 else 1.0
            dim[b, c] = len(R)
            rows[b, c, : len(R)] = R
            extra[b, c, : len(F)] = F
    for t in (lookup, sign, dim, rows, extra):
        t.setflags(write=False)
    return lookup, sign, dim, rows, extra


@njit(cache=True, nogil=True)
def _basis_minors(W, lookup, sign, dim, rows, extra, D):
    """D (6, C(m, 5)) as :func:`_minors` computes it, through a well-conditioned basis of
    6 columns (:func:`basis_tables`).  Returns False (D untouched) where no basis passes
    :data:`BASIS_PIVOT` or the tables are empty."""
    m = W.shape[1]
    if sign.shape[0] == 0:
        return False
    # the basis: complete pivoting on a copy of W
    A = W.copy()
    used = np.zeros(m, dtype=np.bool_)
    first = 0.0
    for k in range(6):
        best = -1.0
        bi = -1
        bj = -1
        for i in range(k, 6):
            for j in range(m):
                if not used[j] and abs(A[i, j]) > best:
                    best = abs(A[i, j])
                    bi = i
                    bj = j
        if k == 0:
            first = best
        if not best > BASIS_PIVOT * first:
            return False
        if bi != k:
            for j in range(m):
                t = A[k, j]
                A[k, j] = A[bi, j]
                A[bi, j] = t
        used[bj] = True
        for i in range(k + 1, 6):
            f = A[i, bj] / A[k, bj]
            if f != 0.0:
                for j in range(m):
                    A[i, j] -= f * A[k, j]
    mask = 0
    cols = np.empty(6, dtype=np.int64)
    r = 0
    for j in range(m):
        if used[j]:
            mask += 1 << j
            cols[r] = j
            r += 1
    b = lookup[mask]
    # W_B^-1 and det(W_B): LU with partial pivoting of W_B (columns in ascending order)
    M = np.empty((6, 6))
    for i in range(6):
        for c in range(6):
            M[i, c] = W[i, cols[c]]
    inv = np.zeros((6, 6))
    for i in range(6):
        inv[i, i] = 1.0
    det = 1.0
    for k in range(6):
        p = k
        best = abs(M[k, k])
        for i in range(k + 1, 6):
            if abs(M[i, k]) > best:
                best = abs(M[i, k])
                p = i
        if best == 0.0:
            return False
        if p != k:
            for c in range(6):
                t = M[k, c]
                M[k, c] = M[p, c]
                M[p, c] = t
                t = inv[k, c]
                inv[k, c] = inv[p, c]
                inv[p, c] = t
            det = -det
        piv = M[k, k]
        det *= piv
        for i in range(k + 1, 6):
            f = M[i, k] / piv
            if f != 0.0:
                for c in range(k + 1, 6):
                    M[i, c] -= f * M[k, c]
                for c in range(6):
                    inv[i, c] -= f * inv[k, c]
    for k in range(5, -1, -1):
        for c in range(6):
            s = inv[k, c]
            for i in range(k + 1, 6):
                s -= M[k, i] * inv[i, c]
            inv[k, c] = s / M[k, k]
    # Λ's columns outside the basis
    lam = np.zeros((6, m))
    for j in range(m):
        if not used[j]:
            for i in range(6):
                s = 0.0
                for c in range(6):
                    s += inv[i, c] * W[c, j]
                lam[i, j] = s
    cvec = np.empty(3)
    K = sign.shape[1]
    for c in range(K):
        d = dim[b, c]
        R0, R1, R2 = rows[b, c, 0], rows[b, c, 1], rows[b, c, 2]
        if d == 1:
            cvec[0] = 1.0
        elif d == 2:
            j = extra[b, c, 0]
            cvec[0] = -lam[R1, j]
            cvec[1] = lam[R0, j]
        else:
            u = extra[b, c, 0]
            v = extra[b, c, 1]
            cvec[0] = lam[R1, u] * lam[R2, v] - lam[R2, u] * lam[R1, v]
            cvec[1] = lam[R2, u] * lam[R0, v] - lam[R0, u] * lam[R2, v]
            cvec[2] = lam[R0, u] * lam[R1, v] - lam[R1, u] * lam[R0, v]
        f = det * sign[b, c]
        for k in range(6):
            s = cvec[0] * inv[R0, k]
            if d > 1:
                s += cvec[1] * inv[R1, k]
            if d > 2:
                s += cvec[2] * inv[R2, k]
            N = f * s
            D[k, c] = N if k % 2 == 1 else -N  # N_k = (-1)^(k + 1) D[k] (module docstring)
    return True


@lru_cache(maxsize=None)
def complements(m: int) -> np.ndarray:
    """(C(m, 5), m - 5): the columns not in each 5-subset (combinations order)."""
    out = np.array(
        [[j for j in range(m) if j not in S] for S in combinations(range(m), 5)], dtype=np.int64
    ).reshape(-1, m - 5)
    out.setflags(write=False)
    return out


@njit(cache=True, nogil=True)
def values(
    Cs,
    Bs,
    five,
    rest,
    mid,
    spread,
    q,
    h,
    thr,
    rank_tol,
    t2,
    t3,
    t4,
    t5,
    bounds,
    slope,
    x,
    y,
    out,
    basis=None,
):
    """Every term at (x, y) into out (n_facets + 4,) (inf where S spans no hyperplane),
    over the orientations Cs, Bs (n_o, m, 3).  The columns of S are orthogonal to n: only
    the others count.  ``basis``: :func:`basis_tables` (the normals through a basis of
    columns where it is well conditioned, else the minors).  Returns the least cable length."""
    n_o, m, _ = Cs.shape
    K = five.shape[0]
    W = np.empty((6, m))
    D = np.empty((6, K))
    norms = np.empty(m)
    n = np.empty(6)
    least = np.inf
    for o in range(n_o):
        r = _columns0(Cs[o], Bs[o], x, y, W, norms)
        if r < least:
            least = r
        if basis is None or not _basis_minors(
            W, basis[0], basis[1], basis[2], basis[3], basis[4], D
        ):
            _minors(W, t2, t3, t4, t5, D)
        for c in range(K):
            nn = 0.0
            for k in range(6):
                nn += D[k, c] * D[k, c]
            nrm = math.sqrt(nn)
            prod = (
                norms[five[c, 0]]
                * norms[five[c, 1]]
                * norms[five[c, 2]]
                * norms[five[c, 3]]
                * norms[five[c, 4]]
            )
            base = (o * K + c) * 2
            if not nrm > rank_tol * prod:  # the 5-volume of the unit columns
                out[base] = np.inf
                out[base + 1] = np.inf
                continue
            inv = 1.0 / nrm
            reach = 0.0
            centre = 0.0
            for k in range(6):
                nk = (D[k, c] if k % 2 == 1 else -D[k, c]) * inv
                n[k] = nk
                reach -= abs(nk) * h[k]
                centre -= nk * q[k]
            for a in range(rest.shape[1]):
                j = rest[c, a]
                d = (
                    n[0] * W[0, j]
                    + n[1] * W[1, j]
                    + n[2] * W[2, j]
                    + n[3] * W[3, j]
                    + n[4] * W[4, j]
                    + n[5] * W[5, j]
                )
                reach += abs(d) * spread[j]
                centre += d * mid[j]
            out[base] = reach + centre - thr  # sigma0 = -1
            out[base + 1] = reach - centre - thr  # sigma0 = +1
    g = np.empty(2)
    nf = n_o * K * 2
    for b in range(4):
        out[nf + b] = bound_term(b, bounds, slope, x, y, g)
    return least
