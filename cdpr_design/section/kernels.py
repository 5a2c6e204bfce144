"""Compiled point tests (numba): Theorem 1 on the signs of a plane's curve polynomials.

The same decision as :func:`.classify.sign_closure` on the signs of
``sign * C(u, v)`` (the pure-numpy path, which the tests compare against), in two forms:

* :func:`closure_points`: every point on its own, with early exits (an outside point
  stops at its first one-sided hyperplane, and the minors are evaluated only as the
  hyperplanes ask for them).
* :func:`closure_lines`: the middles of consecutive intervals along a line, where two
  neighbours differ only in the curve whose root lies between them.  That curve's sign
  is evaluated again at the new middle and the counts of positive and negative sides of
  the hyperplanes it belongs to (6 of them) are updated: O(1) per interval instead of
  O(C(m, 5)).  A line is classified point by point instead when a crossed curve's sign
  did not simply flip (a root counted twice, or one of its roots missed before) or when,
  at its last middle, the whole sign vector evaluated again disagrees (a root missed).

:func:`refine_line` is the Gauss–Newton refinement of a line factor (:mod:`.curves`),
:func:`roots` the closed-form roots of :func:`.poly.roots_from_coefficients`, row by row,
:func:`chebyshev_roots` the Aberth–Ehrlich iteration of the resultants' Chebyshev series,
:func:`det` the determinants of their Sylvester matrices.

Every operation is in a fixed order, without fast-math (no reassociation, no fused
multiply-add): the result does not depend on the machine's vector units.
"""

from __future__ import annotations

import os

import numpy as np
from numba import njit

__all__ = ["COMPILED", "closure_points", "closure_lines", "refine_line", "roots", "chebyshev_roots", "det"]

#: Use these kernels unless ``CDPR_DESIGN_KERNELS=numpy``: then the pure-numpy paths,
#: which the tests compare the kernels against.
COMPILED = os.environ.get("CDPR_DESIGN_KERNELS", "compiled") != "numpy"


@njit(cache=True, nogil=True)
def _sign(C, sign, o, s, u, v):
    """sign(f_S) at (u, v): the sign of the polynomial C[o, s] (u^i v^j) times sign[o, s]."""
    if sign[o, s] == 0:
        return 0
    pu1, pv1 = u, v
    pu2, pv2 = u * u, v * v
    pu3, pv3 = pu2 * u, pv2 * v
    c = C[o, s]
    acc = c[0, 0] + c[0, 1] * pv1 + c[0, 2] * pv2 + c[0, 3] * pv3
    acc += c[1, 0] * pu1 + c[1, 1] * (pu1 * pv1) + c[1, 2] * (pu1 * pv2)
    acc += c[2, 0] * pu2 + c[2, 1] * (pu2 * pv1)
    acc += c[3, 0] * pu3
    if acc > 0:
        return sign[o, s]
    if acc < 0:
        return -sign[o, s]
    return 0


@njit(cache=True, nogil=True)
def closure_points(C, sign, idx, perm, pts):
    """Inside every orientation's WCW: C (n_o, n_s, 4, 4) local coefficients, sign (n_o, n_s)
    int8 (0: zero curve), idx / perm (n_t, m - 5) from ``classify._hyperplanes``, pts (n, 2)."""
    n_o, n_s = sign.shape
    n_t, k_t = idx.shape
    out = np.zeros(len(pts), dtype=np.bool_)
    sg = np.empty(n_s, dtype=np.int8)
    for p in range(len(pts)):
        u, v = pts[p, 0], pts[p, 1]
        inside = True
        for o in range(n_o):
            sg[:] = 2  # not evaluated yet
            rank = False
            for t in range(n_t):
                pos = neg = False
                for k in range(k_t):
                    s = idx[t, k]
                    if sg[s] == 2:
                        sg[s] = _sign(C, sign, o, s, u, v)
                    side = sg[s] * perm[t, k]
                    if side > 0:
                        pos = True
                    elif side < 0:
                        neg = True
                if pos or neg:
                    rank = True
                if pos != neg:
                    inside = False
                    break
            if not (inside and rank):
                inside = False
                break
        out[p] = inside
    return out


@njit(cache=True, nogil=True)
def _full_state(C, sign, idx, perm, u, v, sg, pos, neg, bad, nnz):
    """Every sign at (u, v) and the hyperplanes' side counts."""
    n_o, n_s = sign.shape
    n_t, k_t = idx.shape
    for o in range(n_o):
        nnz[o] = 0
        for s in range(n_s):
            sg[o, s] = _sign(C, sign, o, s, u, v)
            if sg[o, s] != 0:
                nnz[o] += 1
        bad[o] = 0
        for t in range(n_t):
            pos[o, t] = 0
            neg[o, t] = 0
            for k in range(k_t):
                side = sg[o, idx[t, k]] * perm[t, k]
                if side > 0:
                    pos[o, t] += 1
                elif side < 0:
                    neg[o, t] += 1
            if (pos[o, t] > 0) != (neg[o, t] > 0):
                bad[o] += 1


@njit(cache=True, nogil=True)
def _inside(bad, nnz):
    for o in range(len(bad)):
        if bad[o] or nnz[o] == 0:
            return False
    return True


@njit(cache=True, nogil=True)
def closure_lines(C, sign, idx, perm, members, pts, first, owner_o, owner_s):
    """:func:`closure_points` of interval middles along lines, incrementally.

    pts (n, 2) are the middles in line order; ``first[p]`` starts a line; ``owner_o[p]``,
    ``owner_s[p]`` name the curve (orientation, 6-set index; -1: a bound of the box) whose
    root lies between middles p - 1 and p.  ``members[s]`` holds the 6 (hyperplane, slot)
    pairs of ``idx`` that refer to set s.
    """
    n_o, n_s = sign.shape
    n_t = idx.shape[0]
    n = len(pts)
    out = np.zeros(n, dtype=np.bool_)
    sg = np.zeros((n_o, n_s), dtype=np.int8)
    pos = np.zeros((n_o, n_t), dtype=np.int32)
    neg = np.zeros((n_o, n_t), dtype=np.int32)
    bad = np.zeros(n_o, dtype=np.int64)
    nnz = np.zeros(n_o, dtype=np.int64)
    start, consistent = 0, True
    for p in range(n):
        u, v = pts[p, 0], pts[p, 1]
        if first[p]:
            start, consistent = p, True
            _full_state(C, sign, idx, perm, u, v, sg, pos, neg, bad, nnz)
        elif owner_s[p] >= 0:
            o, s = owner_o[p], owner_s[p]
            old = sg[o, s]
            new = _sign(C, sign, o, s, u, v)
            if new != -old:  # not a simple sign change: a root counted twice, or one missed before
                consistent = False
            if new != old:
                sg[o, s] = new
                nnz[o] += (1 if new != 0 else 0) - (1 if old != 0 else 0)
                for r in range(members.shape[1]):
                    t, k = members[s, r, 0], members[s, r, 1]
                    was = (pos[o, t] > 0) != (neg[o, t] > 0)
                    side = old * perm[t, k]
                    if side > 0:
                        pos[o, t] -= 1
                    elif side < 0:
                        neg[o, t] -= 1
                    side = new * perm[t, k]
                    if side > 0:
                        pos[o, t] += 1
                    elif side < 0:
                        neg[o, t] += 1
                    now = (pos[o, t] > 0) != (neg[o, t] > 0)
                    bad[o] += (1 if now else 0) - (1 if was else 0)
        out[p] = _inside(bad, nnz)
        if p == n - 1 or first[p + 1]:  # the line's end: its signs evaluated again
            for o in range(n_o):
                for s in range(n_s):
                    if _sign(C, sign, o, s, u, v) != sg[o, s]:
                        consistent = False
            if not consistent:
                out[start:p + 1] = closure_points(C, sign, idx, perm, pts[start:p + 1])
    return out


@njit(cache=True, nogil=True)
def _poly2(C, x, y):
    """f(x, y) for C (4, 4) (coefficient of x^i y^j), Horner in x, then in y."""
    acc = 0.0
    for j in range(3, -1, -1):
        a = C[0, j] + x * (C[1, j] + x * (C[2, j] + x * C[3, j]))
        acc = a + y * acc
    return acc


@njit(cache=True, nogil=True)
def _line_residual(C, phi, s0, out):
    """f at four points of the line (cos phi, sin phi) . p = s0, into out (4,)."""
    n0, n1 = np.cos(phi), np.sin(phi)
    for k in range(4):
        t = 1.5 * (-1.0 + 2.0 * k / 3.0)
        out[k] = _poly2(C, s0 * n0 - t * n1, s0 * n1 + t * n0)


@njit(cache=True, nogil=True)
def refine_line(C, phi, s0, iters):
    """Gauss–Newton on (phi, s0) so that the line (cos phi, sin phi) . p = s0 lies on the
    curve C (4, 4); returns (phi, s0, largest residual on the line)."""
    h = 1e-7
    r, rp, rs = np.empty(4), np.empty(4), np.empty(4)
    for _ in range(iters):
        _line_residual(C, phi, s0, r)
        _line_residual(C, phi + h, s0, rp)
        _line_residual(C, phi, s0 + h, rs)
        a = b = d = g0 = g1 = 0.0
        for k in range(4):
            j0, j1 = (rp[k] - r[k]) / h, (rs[k] - r[k]) / h
            a += j0 * j0
            b += j0 * j1
            d += j1 * j1
            g0 -= j0 * r[k]
            g1 -= j1 * r[k]
        den = a * d - b * b
        if den == 0:
            break
        st0, st1 = (d * g0 - b * g1) / den, (a * g1 - b * g0) / den
        if not (np.isfinite(st0) and np.isfinite(st1)) or max(abs(st0), abs(st1)) > 0.1:
            break
        phi, s0 = phi + st0, s0 + st1
        if max(abs(st0), abs(st1)) < 1e-15:
            break
    _line_residual(C, phi, s0, r)
    return phi, s0, np.abs(r).max()


@njit(cache=True, nogil=True, error_model="numpy")
def _newton_monic(r, monic, d):
    """Two Newton steps on a complex root r of the monic polynomial x^d + sum monic[j] x^j,
    each taken only where it lowers |value| (at a double root the derivative is rounding)."""
    for _ in range(2):
        val = 0j
        der = 0j
        for j in range(d, -1, -1):
            coef = 1.0 if j == d else monic[j]
            der = der * r + val
            val = val * r + coef
        step = val / der if der != 0 else 0j
        if np.isfinite(step.real) and np.isfinite(step.imag) and abs(step) < 1e-2 * (1 + abs(r)):
            x = r - step
            after = 0j
            for j in range(d, -1, -1):
                after = after * x + (1.0 if j == d else monic[j])
            if abs(after) < abs(val):
                r = x
    return r


@njit(cache=True, nogil=True, error_model="numpy")
def roots(a, d):
    """:func:`.poly.roots_from_coefficients` of rows a (n, >= d + 1): the same closed forms
    and polishing, one polynomial at a time: (n, d) complex."""
    n = a.shape[0]
    out = np.empty((n, d), dtype=np.complex128)
    monic = np.empty(d)
    om = np.exp(2j * np.pi / 3)
    for k in range(n):
        for j in range(d):
            monic[j] = a[k, j] / a[k, d]
        if d == 1:
            out[k, 0] = -monic[0] + 0j
        elif d == 2:
            b, c = monic[1], monic[0]
            disc = np.sqrt(complex(b * b - 4 * c))
            q = -(b + (1.0 if b >= 0 else -1.0) * disc) / 2
            out[k, 0] = _newton_monic(q, monic, 2)
            out[k, 1] = _newton_monic(c / q if q != 0 else 0j, monic, 2)
        else:
            b, c, e = monic[2], monic[1], monic[0]
            p = c - b * b / 3
            q = 2 * (b * b * b) / 27 - b * c / 3 + e
            disc = np.sqrt(complex(q * q / 4 + (p * p * p) / 27))
            w = -q / 2 + (disc if (-q / 2 * disc.real) >= 0 else -disc)
            A = w ** (1 / 3) if w != 0 else 0j
            B = -p / (3 * A) if A != 0 else 0j
            r3 = (A + B - b / 3, om * A + B / om - b / 3, A / om + om * B - b / 3)
            pick, best = 0, -np.inf
            for i in range(3):
                key = abs(r3[i].real) if abs(r3[i].imag) <= 1e-6 * (1 + abs(r3[i].real)) else -1.0
                if key > best:
                    pick, best = i, key
            x = r3[pick].real
            for _ in range(3):
                f = ((x + b) * x + c) * x + e
                df = (3 * x + 2 * b) * x + c
                step = f / df if df != 0 else 0.0
                if np.isfinite(step) and abs(step) < 1e-2 * (1 + abs(x)):
                    y = x - step
                    if abs(((y + b) * y + c) * y + e) < abs(f):
                        x = y
            big = abs(x) > 1e-300
            qq = -e / x if big else 0.0
            pp = (qq - c) / x if big else b
            dq = np.sqrt(complex(pp * pp - 4 * qq))
            t = -(pp + (1.0 if pp >= 0 else -1.0) * dq) / 2
            out[k, 0] = x
            out[k, 1] = t
            out[k, 2] = qq / t if t != 0 else 0j
    return out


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
