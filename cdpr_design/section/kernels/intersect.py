"""Intersections of two curves, compiled: resultants and the Newton polish.

:func:`det` gives the determinants of the Sylvester matrices (:func:`.poly.det`),
:func:`chebyshev_roots` the roots of the resultants' Chebyshev series by the
Aberth–Ehrlich iteration (:func:`.intersect._chebyshev_roots`), and :func:`polish`
the Newton polish of the intersections found (:func:`.intersect.newton_polish`).
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["det", "chebyshev_roots", "polish"]


@njit(cache=True, nogil=True, error_model="numpy")
def _clenshaw_at(c, x):
    """The Chebyshev series c (n+1,) at the complex point x."""
    b1 = 0j
    b2 = 0j
    for j in range(len(c) - 1, 0, -1):
        b1, b2 = 2 * x * b1 - b2 + c[j], b1
    return x * b1 - b2 + c[0]


@njit(cache=True, nogil=True, error_model="numpy")
def chebyshev_roots(c, d, z0, iterations):
    """:func:`.intersect._chebyshev_roots` of rows c (N, n+1) (scaled to max 1), their
    derivatives d (N, n), from the start points z0 (n,): the same Aberth–Ehrlich steps
    and stopping rules, one series at a time: (N, n) complex."""
    N, n = c.shape[0], c.shape[1] - 1
    out = np.empty((N, n), dtype=np.complex128)
    noise = 4 * (n + 1) * np.finfo(np.float64).eps
    z = np.empty(n, dtype=np.complex128)
    step = np.empty(n, dtype=np.complex128)
    moving = np.empty(n, dtype=np.bool_)
    for row in range(N):
        cr, dr = c[row], d[row]
        z[:] = z0
        moving[:] = True
        for _ in range(iterations):
            if not moving.any():
                break
            for k in range(n):
                step[k] = 0j
                if not moving[k]:
                    continue
                zk = z[k]
                p, dp = _clenshaw_at(cr, zk), _clenshaw_at(dr, zk)
                r = np.sqrt(zk.real * zk.real + zk.imag * zk.imag)
                rho = r + np.sqrt(r * r + 1)
                terms = 0.0
                for j in range(n, -1, -1):
                    terms = terms * rho + abs(cr[j])
                w = p / dp
                s = 0j
                for l in range(n):
                    if l != k:
                        s += 1.0 / (zk - z[l])
                st = w / (1 - w * s)
                if not (np.isfinite(st.real) and np.isfinite(st.imag)):
                    st = 0j
                step[k] = st
                keep = np.sqrt(st.real * st.real + st.imag * st.imag) > 1e-15 * (1 + r)
                moving[k] = keep and np.sqrt(p.real * p.real + p.imag * p.imag) > noise * terms
            for k in range(n):
                z[k] = z[k] - step[k]
        out[row] = z
    return out


@njit(cache=True, nogil=True, error_model="numpy")
def det(M):
    """:func:`.poly.det` of a stack M (N, n, n): the same Gaussian elimination with
    partial pivoting (the first largest pivot), one matrix at a time: (N,)."""
    N, n = M.shape[0], M.shape[1]
    out = np.empty(N)
    A = np.empty((n, n))
    for q in range(N):
        A[:, :] = M[q]
        acc = 1.0
        for k in range(n):
            p = k
            for i in range(k + 1, n):
                if abs(A[i, k]) > abs(A[p, k]):
                    p = i
            if p != k:
                for j in range(n):
                    A[k, j], A[p, j] = A[p, j], A[k, j]
                acc = -acc
            piv = A[k, k]
            acc = acc * piv
            safe = piv if piv != 0 else 1.0
            for i in range(k + 1, n):
                f = A[i, k] / safe
                for j in range(k + 1, n):
                    A[i, j] = A[i, j] - f * A[k, j]
        out[q] = acc
    return out


@njit(cache=True, nogil=True)
def _horner(C, u, v):
    """:func:`.poly.evaluate_rows` of one polynomial C (4, 4) at (u, v): the same operations."""
    a0 = ((C[3, 0] * u + C[2, 0]) * u + C[1, 0]) * u + C[0, 0]
    a1 = ((C[3, 1] * u + C[2, 1]) * u + C[1, 1]) * u + C[0, 1]
    a2 = ((C[3, 2] * u + C[2, 2]) * u + C[1, 2]) * u + C[0, 2]
    a3 = ((C[3, 3] * u + C[2, 3]) * u + C[1, 3]) * u + C[0, 3]
    return ((a3 * v + a2) * v + a1) * v + a0


@njit(cache=True, nogil=True)
def polish(F, Fu, Fv, G, Gu, Gv, pts, iters):
    """:func:`.intersect.newton_polish`, point by point (the same operations): Newton on
    (f_n, g_n) = 0 from pts (N, 2), given the stacks and their u- and v-derivatives
    (N, 4, 4); returns the polished points and max(|f|, |g|) there."""
    out = pts.copy()
    res = np.empty(len(pts))
    for n in range(len(pts)):
        u, v = out[n, 0], out[n, 1]
        for _ in range(iters):
            f, g = _horner(F[n], u, v), _horner(G[n], u, v)
            j11, j12 = _horner(Fu[n], u, v), _horner(Fv[n], u, v)
            j21, j22 = _horner(Gu[n], u, v), _horner(Gv[n], u, v)
            det = j11 * j22 - j12 * j21
            ok = abs(det) > 1e-300
            if not ok:
                break
            du, dv = (j22 * f - j12 * g) / det, (j11 * g - j21 * f) / det
            step = np.hypot(du, dv)
            if not step < 1e-2:  # a long step left the basin: keep the candidate
                break
            u -= du
            v -= dv
            if step < 1e-15:
                break
        out[n, 0], out[n, 1] = u, v
        res[n] = max(abs(_horner(F[n], u, v)), abs(_horner(G[n], u, v)))
    return out, res
