"""Step 2: real intersection points of pairs of components, and critical points.

For two components f, g of degrees d1 >= d2 >= 1 in v, the resultant in v is a
polynomial of degree <= d1 d2 <= 9 in u.  It is sampled as the determinant of the
Sylvester matrix at d1 d2 + 1 Chebyshev nodes of the u-range (so the interpolant is
the resultant itself), and its real roots are found by Aberth–Ehrlich iteration on the
Chebyshev series (elementwise arithmetic throughout: the same bits on every machine).
For each root, the v's are the real roots of f(u, .) where g nearly vanishes; every
candidate is polished by Newton's method on the pair in 2-D, and points closer than a
tolerance are merged.  All pairs are processed together, batched by degree.

Critical points (vertical tangents, singular points) of a component are its
intersections with its own derivative f_v: every bounded oval has two, so a sweep in u
never misses one.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from . import kernels, poly

__all__ = ["intersect_pairs", "merge_points", "newton_polish"]

#: Resultant roots with |imag| below this (in [-1, 1] units) are tried (the 2-D polish
#: and its residual decide): a tangency, or two crossings at nearly one u on different
#: branches, gives a close pair of real roots that the resultant's rounding can turn
#: into a complex pair (1.2e-5 for two crossings 2e-5 apart at a 7-cable height).
IMAG_TOL = 1e-3
#: A polished point is kept when |f| and |g| (coefficients normalised to max 1) are below it.
RESIDUAL_TOL = 1e-9
#: Points closer than this (local units, 1 = half the bounds) are one point.  Where many
#: curves meet (five dependent columns), often tangentially, the pairwise intersections
#: scatter by up to ~1e-7; features smaller than this are below the tracer's resolution.
MERGE_TOL = 1e-6
#: Relative size below which a Chebyshev coefficient of a resultant is zero.
COEF_TOL = 1e-12


def _sylvester(af: np.ndarray, ag: np.ndarray) -> np.ndarray:
    """Sylvester matrices in v: coefficient stacks (..., d1+1), (..., d2+1), low -> high."""
    d1, d2 = af.shape[-1] - 1, ag.shape[-1] - 1
    n = d1 + d2
    S = np.zeros(af.shape[:-1] + (n, n))
    for r in range(d2):
        S[..., r, r : r + d1 + 1] = af[..., ::-1]
    for r in range(d1):
        S[..., d2 + r, r : r + d2 + 1] = ag[..., ::-1]
    return S


def _clenshaw(c: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Chebyshev series c (N, n+1) at complex points x (N, K)."""
    b1 = np.zeros(x.shape, dtype=complex)
    b2 = np.zeros(x.shape, dtype=complex)
    for j in range(c.shape[1] - 1, 0, -1):
        b1, b2 = 2 * x * b1 - b2 + c[:, j : j + 1], b1
    return x * b1 - b2 + c[:, :1]


def _chebyshev_derivative(c: np.ndarray) -> np.ndarray:
    """Coefficients (N, n) of the derivative of the Chebyshev series c (N, n+1)."""
    n = c.shape[1] - 1
    d = np.zeros((c.shape[0], max(n, 1)))
    for k in range(n, 0, -1):
        d[:, k - 1] = 2 * k * c[:, k] + (d[:, k + 1] if k + 1 < n else 0.0)
    d[:, 0] *= 0.5
    return d


def _modulus(z: np.ndarray) -> np.ndarray:
    """|z| by sqrt(re² + im²), correctly rounded steps only (numpy's complex abs is a
    hypot whose SIMD variants differ in the last bit: it decides when a root stops)."""
    return np.sqrt(z.real * z.real + z.imag * z.imag)


def _chebyshev_roots(c: np.ndarray, iterations: int = 500) -> np.ndarray:
    """All complex roots of Chebyshev series c (N, n+1), c[:, n] != 0: shape (N, n).

    Aberth–Ehrlich simultaneous iteration on the series itself (Clenshaw), from fixed
    starting points on a circle around [-1, 1]: elementwise arithmetic only, so the roots
    are the same bits on every machine (LAPACK's eigenvalue kernels are not).  Each root
    stops on its own once its step is below rounding or the series vanishes there to its
    evaluation's rounding (the root is exact for coefficients perturbed by a few eps): a
    double root, which Aberth approaches only linearly, stops within ~sqrt(eps) instead
    of iterating on noise (the 2-D Newton polish that follows settles it).
    """
    N, n = c.shape[0], c.shape[1] - 1
    if n == 1:
        return (-c[:, 0] / c[:, 1]).astype(complex)[:, None]
    scale = np.abs(c).max(axis=1, keepdims=True)
    c = c / scale
    d = _chebyshev_derivative(c)
    z0 = 1.2 * np.exp(1j * (2 * np.pi * np.arange(n) / n + 0.4))
    if kernels.COMPILED:
        return kernels.chebyshev_roots(np.ascontiguousarray(c), d, z0, iterations)
    z = np.broadcast_to(z0, (N, n)).copy()
    moving = np.ones((N, n), dtype=bool)
    off = ~np.eye(n, dtype=bool)
    noise = 4 * (n + 1) * np.finfo(float).eps
    for _ in range(iterations):
        a = np.flatnonzero(moving.any(axis=1))
        if not a.size:
            break
        za = z[a]
        p, dp = _clenshaw(c[a], za), _clenshaw(d[a], za)
        # |T_k(z)| <= rho^k, rho = |z| + sqrt(|z|^2 + 1): a bound on the evaluation's terms
        r = _modulus(za)
        rho = r + np.sqrt(r * r + 1)
        terms = np.zeros(rho.shape)
        for j in range(n, -1, -1):  # Horner on |c_j| rho^j: elementwise, a fixed order
            terms = terms * rho + np.abs(c[a, j : j + 1])
        with np.errstate(divide="ignore", invalid="ignore"):
            w = p / dp
            diff = za[:, :, None] - za[:, None, :]
            s = np.where(off, 1.0 / np.where(off, diff, 1.0), 0.0).sum(axis=2)
            step = w / (1 - w * s)
        step = np.where(np.isfinite(step) & moving[a], step, 0.0)
        z[a] = za - step
        moving[a] &= (_modulus(step) > 1e-15 * (1 + r)) & (_modulus(p) > noise * terms)
    return z


@lru_cache(maxsize=16)
def _chebyshev_transform(n: int) -> np.ndarray:
    """T (n, n): Chebyshev coefficients c = T @ y of the interpolant through the values y at
    the n Chebyshev points of the first kind (the discrete cosine transform, no LAPACK)."""
    k = np.arange(n) + 0.5
    T = np.array([[math.cos(math.pi * j * kk / n) for kk in k] for j in range(n)]) * (2.0 / n)
    T[0] *= 0.5
    T.setflags(write=False)
    return T


def _resultant_roots(Cs, d1, d2, pi, pj, urange):
    """u-roots (cand_pair_index, u) of the resultants of pairs (pi, pj), degrees d1, d2."""
    lo, hi = urange
    nres = d1 * d2 + 1
    x = np.array([math.cos(math.pi * (k + 0.5) / nres) for k in range(nres)])
    u = lo + (hi - lo) * (x + 1) / 2
    U = poly.powers(u)  # (K, 4)
    af = np.einsum("pij,ki->pkj", Cs[pi], U)[..., : d1 + 1]
    ag = np.einsum("pij,ki->pkj", Cs[pj], U)[..., : d2 + 1]
    res = poly.det(_sylvester(af, ag))  # (P, K)
    scale = np.abs(res).max(axis=1, keepdims=True)
    res = res / np.where(scale > 0, scale, 1.0)
    coef = poly.matvec(res, _chebyshev_transform(nres))  # (P, K)
    big = np.abs(coef) > COEF_TOL * np.abs(coef).max(axis=1, keepdims=True)
    deg = np.where(big.any(axis=1), nres - 1 - np.argmax(big[:, ::-1], axis=1), 0)
    out_p, out_u = [], []
    for n in np.unique(deg):
        if n < 1:
            continue
        sel = np.flatnonzero(deg == n)
        r = _chebyshev_roots(coef[sel, : n + 1])  # (len(sel), n)
        ok = np.isfinite(r) & (np.abs(r.imag) < IMAG_TOL) & (np.abs(r.real) <= 1 + 1e-6)
        rows, cols = np.nonzero(ok)
        out_p.append(sel[rows])
        out_u.append(lo + (hi - lo) * (r[rows, cols].real + 1) / 2)
    if not out_p:
        return np.zeros(0, dtype=int), np.zeros(0)
    return np.concatenate(out_p), np.concatenate(out_u)


def newton_polish(F, G, pts, iters: int = 10):
    """Newton on (f_n, g_n) = 0 from pts (N, 2) for stacks F, G (N, 4, 4) (compiled:
    :func:`.kernels.polish`)."""
    Fu, Fv, Gu, Gv = poly.d_du(F), poly.d_dv(F), poly.d_du(G), poly.d_dv(G)
    if kernels.COMPILED:
        return kernels.polish(
            *(np.ascontiguousarray(X, dtype=float) for X in (F, Fu, Fv, G, Gu, Gv, pts)), iters
        )
    pts = pts.copy()
    active = np.ones(len(pts), dtype=bool)
    for _ in range(iters):
        if not active.any():
            break
        a = np.flatnonzero(active)
        u, v = pts[a, 0], pts[a, 1]
        f, g = poly.evaluate_rows(F[a], u, v), poly.evaluate_rows(G[a], u, v)
        j11, j12 = poly.evaluate_rows(Fu[a], u, v), poly.evaluate_rows(Fv[a], u, v)
        j21, j22 = poly.evaluate_rows(Gu[a], u, v), poly.evaluate_rows(Gv[a], u, v)
        det = j11 * j22 - j12 * j21
        ok = np.abs(det) > 1e-300
        det = np.where(ok, det, 1.0)
        du = np.where(ok, (j22 * f - j12 * g) / det, 0.0)
        dv = np.where(ok, (j11 * g - j21 * f) / det, 0.0)
        step = np.hypot(du, dv)
        take = ok & (step < 1e-2)  # a long step left the basin: keep the candidate
        pts[a[take], 0] -= du[take]
        pts[a[take], 1] -= dv[take]
        active[a[~take | (step < 1e-15)]] = False
    u, v = pts[:, 0], pts[:, 1]
    res = np.maximum(np.abs(poly.evaluate_rows(F, u, v)), np.abs(poly.evaluate_rows(G, u, v)))
    return pts, res


def intersect_pairs(
    Cs: np.ndarray, dvs: np.ndarray, pairs: np.ndarray, urange, vrange=None, both=None
):
    """Real common points of the pairs of polynomials.

    Parameters
    ----------
    Cs : ndarray, shape (K, 4, 4)
        Polynomials (normalised).
    dvs : ndarray of int, shape (K,)
        Degree in v of each (>= 1 for the first of a pair, >= 1 for the second).
    pairs : ndarray of int, shape (P, 2)
        Index pairs (i, j), dvs[i] >= dvs[j] >= 1.
    urange : (float, float)
        Only points with u in this range are returned.
    vrange : (float, float), optional
        Only points with v in this range (default: any).
    both : ndarray of bool, shape (P,), optional
        Pairs whose points are also sought from the second polynomial's roots in v (a
        component and its derivative f_v: the critical points).

    Returns
    -------
    pts : ndarray, shape (n, 2)
    owner : ndarray of int, shape (n,)
        Index of the pair each point comes from (before merging).
    residual : ndarray, shape (n,)
        max(|f|, |g|) at each point after polishing.
    """
    pairs = np.asarray(pairs, dtype=int).reshape(-1, 2)
    cand_p, cand_u = [], []
    d1s, d2s = dvs[pairs[:, 0]], dvs[pairs[:, 1]]
    for d1 in np.unique(d1s):
        for d2 in np.unique(d2s[d1s == d1]):
            sel = np.flatnonzero((d1s == d1) & (d2s == d2))
            p, u = _resultant_roots(Cs, int(d1), int(d2), pairs[sel, 0], pairs[sel, 1], urange)
            cand_p.append(sel[p])
            cand_u.append(u)
    cp, cu = (
        (np.concatenate(cand_p), np.concatenate(cand_u))
        if cand_p
        else (np.zeros(0, dtype=int), np.zeros(0))
    )
    if cp.size == 0:  # no pair, or no resultant root in the u-range (a box no curve crosses)
        return np.zeros((0, 2)), np.zeros(0, dtype=int), np.zeros(0)
    # v candidates: real roots of the first polynomial at u, and of the second for the
    # ``both`` pairs (a curve and its f_v: a little off a fold in u, f's two roots are a
    # complex pair, while f_v's root stays simple)
    both = np.zeros(len(pairs), dtype=bool) if both is None else np.asarray(both, dtype=bool)
    pts_p, pts, from_g = [], [], []
    for side in (0, 1):
        fi = pairs[cp, side]
        for d in np.unique(dvs[fi]):
            sel = np.flatnonzero((dvs[fi] == d) & (both[cp] if side else True))
            a = poly.coefficients_rows(Cs[fi[sel]], cu[sel])  # (n, 4)
            r = poly.roots_from_coefficients(a, int(d))  # (n, d)
            ok = np.isfinite(r) & (np.abs(r.imag) < 1e-3 * (1 + np.abs(r.real)))
            rows, cols = np.nonzero(ok)
            pts_p.append(cp[sel[rows]])
            pts.append(np.column_stack([cu[sel[rows]], r[rows, cols].real]))
            from_g.append(np.full(len(rows), side == 1))
    pp, pts, from_g = np.concatenate(pts_p), np.concatenate(pts), np.concatenate(from_g)
    if len(pts) == 0:
        return pts, pp, np.zeros(0)
    F, G = Cs[pairs[pp, 0]], Cs[pairs[pp, 1]]
    other = np.where(from_g[:, None, None], F, G)  # the polynomial whose roots were not taken
    g = np.abs(poly.evaluate_rows(other, pts[:, 0], pts[:, 1]))
    gu = poly.evaluate_rows(poly.d_du(other), pts[:, 0], pts[:, 1])
    gv = poly.evaluate_rows(poly.d_dv(other), pts[:, 0], pts[:, 1])
    near = g <= 1e-3 * (np.hypot(gu, gv) + 1e-12) + 1e-9
    pp, pts = pp[near], pts[near]
    pts, res = newton_polish(F[near], G[near], pts)
    ok = res < RESIDUAL_TOL
    pad = 1e-9
    ok &= (pts[:, 0] >= urange[0] - pad) & (pts[:, 0] <= urange[1] + pad)
    if vrange is not None:
        ok &= (pts[:, 1] >= vrange[0] - pad) & (pts[:, 1] <= vrange[1] + pad)
    return pts[ok], pp[ok], res[ok]


def merge_points(pts: np.ndarray, tol: float = MERGE_TOL, score=None):
    """Merge points closer than tol in both coordinates.

    Each cluster is represented by its member of lowest ``score`` (default: the first),
    not by a mean: a critical point must keep its exact abscissa.

    Returns
    -------
    merged : ndarray, shape (k, 2)
    label : ndarray of int, shape (n,)
        Index into ``merged`` of each input point.
    """
    pts = np.asarray(pts, dtype=float).reshape(-1, 2)
    n = len(pts)
    score = np.zeros(n) if score is None else np.asarray(score, dtype=float)
    label = np.full(n, -1)
    if n == 0:
        return pts, label
    order = np.argsort(pts[:, 0], kind="stable")
    run = np.cumsum(np.r_[True, np.diff(pts[order, 0]) > tol]) - 1  # runs of close u, in u order
    single = np.bincount(run)[run] == 1
    # a run of several: blocks of close v (each in the run's order where v ties)
    several = order[~single]
    several = several[np.lexsort((pts[several, 1], run[~single]))]
    r_sev = np.sort(run[~single])
    block = (
        np.cumsum(np.r_[True, (np.diff(r_sev) != 0) | (np.diff(pts[several, 1]) > tol)])[
            : len(several)
        ]
        - 1
    )
    n_single = int(single.sum())
    label[order[single]] = np.arange(n_single)
    label[several] = n_single + block
    # each block's member of lowest score, the first in that order on ties
    best = np.lexsort((np.arange(len(several)), score[several], block))
    first = best[np.r_[True, np.diff(block[best]) != 0][: len(best)]]
    merged = np.concatenate([pts[order[single]], pts[several[first]]])
    return merged, label
