"""Real roots of the curves, compiled: closed forms row by row, and along lines.

:func:`roots` is :func:`.poly.roots_from_coefficients` (Cardano's and the stable
quadratic formula, polished by Newton steps), one polynomial at a time;
:func:`line_roots` solves every curve on every line of the arrangement along lines
(:func:`.lines.line_roots`) in one pass, skipping the curves it proves root-free near
the line's part in the box; :func:`box_contains` is the traced box's test
(:class:`.lines.Box`).
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["roots", "line_roots", "box_contains", "ROOT_FREE_PAD", "ROOT_FREE_IMAG"]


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


#: The primitive cube root of unity of Cardano's formula.
_OMEGA = complex(np.exp(2j * np.pi / 3))


@njit(cache=True, nogil=True, error_model="numpy")
def _roots_into(a, d, monic, out):
    """The roots of sum_j a[j] x**j (degree d, a[d] != 0) into out[:d]: Cardano's and the
    stable quadratic formula, polished as :func:`.poly.roots_from_coefficients` does."""
    for j in range(d):
        monic[j] = a[j] / a[d]
    if d == 1:
        out[0] = -monic[0] + 0j
    elif d == 2:
        b, c = monic[1], monic[0]
        disc = np.sqrt(complex(b * b - 4 * c))
        q = -(b + (1.0 if b >= 0 else -1.0) * disc) / 2
        out[0] = _newton_monic(q, monic, 2)
        out[1] = _newton_monic(c / q if q != 0 else 0j, monic, 2)
    else:
        om = _OMEGA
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
        big = abs(x) > 1e-300  # deflation as in .poly: backward when x is the largest root
        qq = -e / x if big else 0.0
        if big and x * x >= abs(qq):
            pp = (qq - c) / x
        else:
            pp = b + x
            qq = c + (b + x) * x
        dq = np.sqrt(complex(pp * pp - 4 * qq))
        t = -(pp + (1.0 if pp >= 0 else -1.0) * dq) / 2
        out[0] = x
        out[1] = t
        out[2] = qq / t if t != 0 else 0j


@njit(cache=True, nogil=True, error_model="numpy")
def roots(a, d):
    """:func:`.poly.roots_from_coefficients` of rows a (n, >= d + 1): the same closed forms
    and polishing, one polynomial at a time: (n, d) complex."""
    n = a.shape[0]
    out = np.empty((n, d), dtype=np.complex128)
    monic = np.empty(d)
    for k in range(n):
        _roots_into(a[k], d, monic, out[k])
    return out


#: A curve is skipped on a line only when it has no complex root within ROOT_FREE_IMAG of
#: the line's part in the box and window grown by ROOT_FREE_PAD at each end (local
#: units): far beyond what the roots' rounding (~1e-8 at a double root) could move.
ROOT_FREE_PAD, ROOT_FREE_IMAG = 1e-4, 1e-6


@njit(cache=True, nogil=True)
def _box_range(x, transpose, normals, offsets, floors, lo, hi):
    """The w with (x, w) (or (w, x) when transposed) in the box grown as ``floors`` say,
    and in [lo, hi]: an interval (lo > hi when empty)."""
    for e in range(len(offsets)):
        cw, cx = (normals[e, 0], normals[e, 1]) if transpose else (normals[e, 1], normals[e, 0])
        k = cx * x - offsets[e] - floors[e]  # cw * w + k >= 0
        if cw > 0:
            lo = max(lo, -k / cw)
        elif cw < 0:
            hi = min(hi, -k / cw)
        elif k < 0:
            return 1.0, -1.0
    return lo, hi


@njit(cache=True, nogil=True)
def _in_box(pu, pv, normals, offsets, floors):
    """``normals . (pu, pv) - offsets >= floors`` on every edge (:func:`.poly.matvec`'s order)."""
    for e in range(len(offsets)):
        if not (pu * normals[e, 0] + pv * normals[e, 1]) - offsets[e] >= floors[e]:
            return False
    return True


@njit(cache=True, nogil=True)
def _root_free(a, lo, hi, reach):
    """True when the cubic sum_j a[j] w**j (a (4,)) certainly has no complex root within
    ``reach`` of the segment [lo, hi]: its Bernstein coefficients there are all of one sign
    and their least magnitude (a lower bound of |p| on the segment) exceeds what the
    polynomial can change within ``reach`` (its derivatives, bounded by the coefficients)
    plus a generous rounding allowance."""
    if not (np.isfinite(lo) and np.isfinite(hi)) or hi < lo:
        return False
    h = hi - lo
    # Taylor coefficients at lo, then scaled to t in [0, 1]: q(t) = p(lo + h t)
    q0 = ((a[3] * lo + a[2]) * lo + a[1]) * lo + a[0]
    q1 = ((3 * a[3] * lo + 2 * a[2]) * lo + a[1]) * h
    q2 = (3 * a[3] * lo + a[2]) * h * h
    q3 = a[3] * h * h * h
    b0, b1 = q0, q0 + q1 / 3
    b2, b3 = q0 + (2 * q1 + q2) / 3, q0 + q1 + q2 + q3
    least = min(b0, b1, b2, b3)
    if least <= 0:
        least = -max(b0, b1, b2, b3)
        if least <= 0:
            return False
    R = max(abs(lo), abs(hi)) + reach
    size = abs(a[0]) + abs(a[1]) * R + abs(a[2]) * R * R + abs(a[3]) * R * R * R
    slope = abs(a[1]) + 2 * abs(a[2]) * R + 3 * abs(a[3]) * R * R
    bend = abs(a[2]) + 3 * abs(a[3]) * R
    change = slope * reach + bend * reach * reach + abs(a[3]) * reach * reach * reach
    return least > 2 * change + 1e-12 * size


@njit(cache=True, nogil=True, error_model="numpy")
def line_roots(C, deg, lines, transpose, normals, offsets, floors, lo, hi, real_tol):
    """:func:`.lines.line_roots` in one pass: the real roots w of every curve C[c]
    (n, 4, 4), of degree deg[c] >= 1 in its second variable, on each line (first variable
    = lines[s]), kept in the box (``normals . p - offsets >= floors`` for p = (line, w),
    (w, line) when ``transpose``) and in [lo[s], hi[s]].  Returns (line, curve, w), by
    line, then w (ties: by degree, then curve, then root, as a stable sort would).

    A curve is not solved on a line where :func:`_root_free` proves it has no root near
    the line's part in the box and the window (most curves on most lines): what is
    returned is what solving every curve returns."""
    n_c = C.shape[0]
    order = np.argsort(deg, kind="mergesort")
    cap = max(64, 4 * len(lines) * n_c // 8)
    S = np.empty(cap, dtype=np.int64)
    K = np.empty(cap, dtype=np.int64)
    W = np.empty(cap)
    a = np.empty(4)
    monic = np.empty(3)
    r = np.empty(3, dtype=np.complex128)
    line_w = np.empty(3 * n_c)
    line_c = np.empty(3 * n_c, dtype=np.int64)
    n = 0
    for s in range(len(lines)):
        x = lines[s]
        x2 = x * x
        x3 = x2 * x
        k = 0
        w_lo, w_hi = _box_range(x, transpose, normals, offsets, floors, lo[s], hi[s])
        w_lo, w_hi = w_lo - ROOT_FREE_PAD, w_hi + ROOT_FREE_PAD
        if (
            not w_lo <= w_hi
        ):  # the line misses the box (or the window), by 2 ROOT_FREE_PAD at least
            continue
        for c in order:
            d = deg[c]
            if d < 1:
                continue
            for j in range(4):
                a[j] = (
                    C[c, 0, j] + C[c, 1, j] * x + C[c, 2, j] * x2 + C[c, 3, j] * x3
                    if j <= d
                    else 0.0
                )
            if _root_free(a, w_lo, w_hi, ROOT_FREE_IMAG):
                continue
            _roots_into(a, d, monic, r)
            for i in range(d):
                w = r[i].real
                if not (np.isfinite(w) and np.isfinite(r[i].imag) and abs(r[i].imag) < real_tol):
                    continue
                if not (w >= lo[s] and w <= hi[s]):
                    continue
                pu, pv = (w, x) if transpose else (x, w)
                if _in_box(pu, pv, normals, offsets, floors):
                    line_w[k] = w
                    line_c[k] = c
                    k += 1
        if n + k > cap:
            cap = 2 * (n + k)
            S2, K2, W2 = (
                np.empty(cap, dtype=np.int64),
                np.empty(cap, dtype=np.int64),
                np.empty(cap),
            )
            S2[:n], K2[:n], W2[:n] = S[:n], K[:n], W[:n]
            S, K, W = S2, K2, W2
        by_w = np.argsort(line_w[:k], kind="mergesort")
        for i in range(k):
            S[n + i] = s
            K[n + i] = line_c[by_w[i]]
            W[n + i] = line_w[by_w[i]]
        n += k
    return S[:n], K[:n], W[:n]


@njit(cache=True, nogil=True)
def box_contains(pts, normals, offsets, floors):
    """:class:`.lines.Box` on points (n, 2): ``normals . p - offsets >= floors`` on
    every edge, the same operations as :func:`.poly.matvec`."""
    out = np.empty(len(pts), dtype=np.bool_)
    for n in range(len(pts)):
        out[n] = _in_box(pts[n, 0], pts[n, 1], normals, offsets, floors)
    return out
