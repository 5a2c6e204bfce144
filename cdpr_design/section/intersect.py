"""Step 2: real intersection points of pairs of components, and critical points.

For two components f, g of degrees d1, d2 in v, the resultant in v is a polynomial of
degree <= d1 d2 <= 9 in u.  It is sampled as the determinant of the Sylvester matrix
at Chebyshev nodes of the u-range, interpolated (exact: degree known), and its real
roots found as eigenvalues of the colleague matrix.  For each root, the v's are the
real roots of f(u, .) where g nearly vanishes; every candidate is polished by Newton's
method on the pair in 2-D and points closer than a tolerance are merged.

Critical points (vertical tangents, singular points) of a component are its
intersections with its own derivative f_v: every bounded oval has two, so sweeping
in u never misses one.
"""

from __future__ import annotations

import numpy as np
from numpy.polynomial import chebyshev as cheb
from numpy.polynomial import polynomial as P

from . import poly

__all__ = ["intersections", "critical_points", "merge_points", "polish"]

#: Candidate roots with |imag| below this (relative) are tried: tangential
#: intersections give near-real complex pairs.
IMAG_TOL = 1e-5
#: A polished point is accepted when |f| and |g| (normalised coefficients) are below it.
RESIDUAL_TOL = 1e-9
#: Points closer than this (local units, ~1 = half the frame) are one point.
MERGE_TOL = 1e-9


def _sylvester(af: np.ndarray, ag: np.ndarray) -> np.ndarray:
    """Sylvester matrices of f, g in v, coefficient stacks (..., d1+1), (..., d2+1), low -> high."""
    d1, d2 = af.shape[-1] - 1, ag.shape[-1] - 1
    n = d1 + d2
    S = np.zeros(af.shape[:-1] + (n, n))
    for r in range(d2):
        S[..., r, r : r + d1 + 1] = af[..., ::-1]
    for r in range(d1):
        S[..., d2 + r, r : r + d2 + 1] = ag[..., ::-1]
    return S


def polish(F: np.ndarray, G: np.ndarray, pts: np.ndarray, iters: int = 12) -> tuple[np.ndarray, np.ndarray]:
    """Newton on (f, g) = 0 from points (n, 2); returns points and max(|f|, |g|)."""
    pts = np.array(pts, dtype=float)
    Fu, Fv, Gu, Gv = P.polyder(F, axis=0), P.polyder(F, axis=1), P.polyder(G, axis=0), P.polyder(G, axis=1)
    for _ in range(iters):
        u, v = pts[:, 0], pts[:, 1]
        f, g = P.polyval2d(u, v, F), P.polyval2d(u, v, G)
        a, b, c, d = P.polyval2d(u, v, Fu), P.polyval2d(u, v, Fv), P.polyval2d(u, v, Gu), P.polyval2d(u, v, Gv)
        det = a * d - b * c
        ok = np.abs(det) > 1e-300
        du = np.where(ok, (d * f - b * g) / np.where(ok, det, 1), 0.0)
        dv = np.where(ok, (a * g - c * f) / np.where(ok, det, 1), 0.0)
        step = np.hypot(du, dv)
        # a step longer than 1e-3 means Newton left the basin; keep the candidate as is
        take = ok & (step < 1e-3)
        pts[take, 0] -= du[take]
        pts[take, 1] -= dv[take]
        if np.all(step[take] < 1e-16) if np.any(take) else True:
            break
    u, v = pts[:, 0], pts[:, 1]
    res = np.maximum(np.abs(P.polyval2d(u, v, F)), np.abs(P.polyval2d(u, v, G)))
    return pts, res


def intersections(F: np.ndarray, dF: int, G: np.ndarray, dG: int, urange: tuple[float, float], vrange: tuple[float, float]) -> np.ndarray:
    """Real common points of f = 0 and g = 0 with u in urange and v in vrange, shape (n, 2).

    ``dF``, ``dG`` are the degrees in v (>= 1 for f; g may have degree 0 in v).
    """
    if dF < 1:
        return np.zeros((0, 2))
    if dG < 1:
        # g depends on u only (vertical lines): roots of g(u) then of f(u, .)
        gu = G[:, 0]
        deg = int(np.max(np.nonzero(np.abs(gu) > 1e-14)[0], initial=0))
        us = [r.real for r in np.roots(gu[: deg + 1][::-1]) if abs(r.imag) < IMAG_TOL] if deg else []
        return _complete(F, dF, G, np.array(us), urange, vrange)
    lo, hi = urange
    nres = dF * dG + 1
    k = np.arange(nres)
    x = np.cos(np.pi * (k + 0.5) / nres)  # Chebyshev nodes on [-1, 1]
    u = lo + (hi - lo) * (x + 1) / 2
    af = np.moveaxis(poly.coefficients_in_v(F, u), 0, -1)[:, : dF + 1]
    ag = np.moveaxis(poly.coefficients_in_v(G, u), 0, -1)[:, : dG + 1]
    res = np.linalg.det(_sylvester(af, ag))
    scale = np.abs(res).max()
    if scale == 0:
        return np.zeros((0, 2))
    coef = cheb.chebfit(x, res / scale, nres - 1)
    nz = np.nonzero(np.abs(coef) > 1e-13)[0]
    if nz.size == 0:
        return np.zeros((0, 2))
    coef = coef[: nz.max() + 1]
    if len(coef) < 2:
        return np.zeros((0, 2))
    roots = cheb.chebroots(coef)
    keep = (np.abs(roots.imag) < IMAG_TOL) & (roots.real > -1 - 1e-6) & (roots.real < 1 + 1e-6)
    us = lo + (hi - lo) * (roots[keep].real + 1) / 2
    return _complete(F, dF, G, us, urange, vrange)


def _complete(F, dF, G, us, urange, vrange) -> np.ndarray:
    if len(us) == 0:
        return np.zeros((0, 2))
    vs = poly.roots_in_v(F, us, dF)  # (n, dF)
    cand_u = np.repeat(us, dF)
    cand_v = vs.ravel()
    ok = np.isfinite(cand_v) & (np.abs(cand_v.imag) < 1e-3)
    pts = np.column_stack([cand_u[ok], cand_v[ok].real])
    if len(pts) == 0:
        return pts
    gval = np.abs(poly.evaluate(G, pts[:, 0], pts[:, 1]))
    gu, gv = poly.gradient(G, pts[:, 0], pts[:, 1])
    near = gval <= 1e-4 * (np.hypot(gu, gv) + 1e-12) + 1e-9
    pts, resid = polish(F, G, pts[near])
    ok = resid < RESIDUAL_TOL
    pad = 1e-9
    ok &= (pts[:, 0] >= urange[0] - pad) & (pts[:, 0] <= urange[1] + pad)
    ok &= (pts[:, 1] >= vrange[0] - pad) & (pts[:, 1] <= vrange[1] + pad)
    return merge_points(pts[ok])


def critical_points(F: np.ndarray, dF: int, urange, vrange) -> np.ndarray:
    """Points where f = 0 and f_v = 0 (vertical tangents and singular points), (n, 2)."""
    if dF < 2:
        return np.zeros((0, 2))
    Fv = P.polyder(F, axis=1)
    Fv4 = np.zeros((4, 4))
    Fv4[: Fv.shape[0], : Fv.shape[1]] = Fv
    return intersections(F, dF, Fv4, dF - 1, urange, vrange)


def merge_points(pts: np.ndarray, tol: float = MERGE_TOL) -> np.ndarray:
    """Merge points closer than tol (greedy, in order of u), shape (k, 2)."""
    pts = np.asarray(pts, dtype=float).reshape(-1, 2)
    if len(pts) <= 1:
        return pts
    order = np.lexsort((pts[:, 1], pts[:, 0]))
    pts = pts[order]
    keep = []
    for p in pts:
        if keep and any(abs(p[0] - q[0]) <= tol and abs(p[1] - q[1]) <= tol for q in keep[-8:]):
            continue
        keep.append(p)
    return np.array(keep)
