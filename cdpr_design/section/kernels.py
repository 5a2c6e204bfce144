"""Compiled point tests (numba): Theorem 1 on the signs of a plane's curve polynomials.

The same decision as :func:`.classify.sign_closure` on the signs of
``sign * C(u, v)`` (the pure-numpy path, which the tests compare against), in two forms:

* :func:`closure_points`: every point on its own: its C(m, 6) signs in one vectorised
  loop (coefficients laid out by :func:`terms`), then the hyperplanes as ORs of two-bit
  side codes, stopping at the first one-sided hyperplane.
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
:func:`det` the determinants of their Sylvester matrices, :func:`polish` the Newton
polish of intersections, :func:`cluster_keys` the split of merge clusters of
intersections by their own uncertainty, :func:`box_contains` the traced box's test.

Every operation is in a fixed order, without fast-math (no reassociation, no fused
multiply-add): the result does not depend on the machine's vector units.
"""

from __future__ import annotations

import os

import numpy as np
from numba import njit

__all__ = ["COMPILED", "MONOMIALS", "terms", "closure_points", "closure_lines", "certified_radius", "refine_line", "roots",
           "line_roots", "chebyshev_roots", "det", "cluster_keys", "polish", "box_contains"]

#: Use these kernels unless ``CDPR_DESIGN_KERNELS=numpy``: then the pure-numpy paths,
#: which the tests compare the kernels against.
COMPILED = os.environ.get("CDPR_DESIGN_KERNELS", "compiled") != "numpy"


#: The ten monomials u^i v^j of a cubic, (i, j), in the order of :func:`terms`' rows.
MONOMIALS = ((0, 0), (0, 1), (0, 2), (0, 3), (1, 0), (1, 1), (1, 2), (2, 0), (2, 1), (3, 0))


def terms(C: np.ndarray) -> np.ndarray:
    """The point tests' layout of curve coefficients C (n_o, n_s, 4, 4): (n_o, 10, n_s),
    one row per monomial (:data:`MONOMIALS`), so that a point's n_s values are one
    vectorised loop."""
    i, j = np.array(MONOMIALS).T
    return np.ascontiguousarray(np.moveaxis(np.asarray(C, dtype=float)[:, :, i, j], 2, 1))


@njit(cache=True, nogil=True)
def _values(c, u, v, out):
    """The n_s cubics c (10, n_s) at (u, v) into out (n_s,), each in one fixed order."""
    pu2, pv2 = u * u, v * v
    pu3, pv3 = pu2 * u, pv2 * v
    m1, m2, m3 = u * v, u * pv2, pu2 * v
    for s in range(c.shape[1]):
        a = c[0, s] + c[1, s] * v + c[2, s] * pv2 + c[3, s] * pv3
        a += c[4, s] * u + c[5, s] * m1 + c[6, s] * m2
        a += c[7, s] * pu2 + c[8, s] * m3
        a += c[9, s] * pu3
        out[s] = a


@njit(cache=True, nogil=True)
def _value(c, s, u, v):
    """:func:`_values` of the one cubic c[:, s]: the same operations."""
    pu2, pv2 = u * u, v * v
    a = c[0, s] + c[1, s] * v + c[2, s] * pv2 + c[3, s] * (pv2 * v)
    a += c[4, s] * u + c[5, s] * (u * v) + c[6, s] * (u * pv2)
    a += c[7, s] * pu2 + c[8, s] * (pu2 * v)
    a += c[9, s] * (pu2 * u)
    return a


@njit(cache=True, nogil=True)
def _sign_of(value, sign):
    """sign(f_S) from the value of its curve polynomial and the factor sign (0, ±1)."""
    x = value * sign
    return np.int8(1) if x > 0 else (np.int8(-1) if x < 0 else np.int8(0))


#: Points tested together by :func:`closure_points`: one bit each in a 64-bit word.
BATCH = 64


@njit(cache=True, nogil=True)
def closure_points(T, sign, code, pts):
    """Inside every orientation's WCW: T (n_o, 10, n_s) from :func:`terms`, sign (n_o, n_s)
    float (0: zero curve), code (n_t, m - 5) int32 from ``classify.hyperplanes`` (the
    6-set index s where the permutation sign is +1, n_s + s where it is -1), pts (n, 2).

    Per point and orientation, every sign is evaluated (one vectorised loop).  BATCH
    points are tested together, as bit planes: for each signed 6-set, a word whose bit q
    says that point q is on the positive side, and one for the negative side.  A
    hyperplane fails at the points where the OR of its columns' positive words and that
    of their negative words differ (every column on one side)."""
    n_o, _, n_s = T.shape
    n_t, k_t = code.shape
    out = np.zeros(len(pts), dtype=np.bool_)
    val = np.empty(n_s)
    pos = np.zeros(2 * n_s, dtype=np.uint64)
    neg = np.zeros(2 * n_s, dtype=np.uint64)
    one = np.uint64(1)
    for p0 in range(0, len(pts), BATCH):
        nb = min(BATCH, len(pts) - p0)
        alive = (one << np.uint64(nb)) - one if nb < 64 else ~np.uint64(0)
        for o in range(n_o):
            if alive == 0:
                break
            pos[:n_s] = 0
            neg[:n_s] = 0
            for q in range(nb):
                shift = np.uint64(q)
                bit = one << shift
                if not alive & bit:
                    continue
                _values(T[o], pts[p0 + q, 0], pts[p0 + q, 1], val)
                some = np.uint64(0)
                for s in range(n_s):  # branch-free: the signs are as good as random
                    x = val[s] * sign[o, s]
                    bp, bn = np.uint64(x > 0), np.uint64(x < 0)
                    pos[s] |= bp << shift
                    neg[s] |= bn << shift
                    some |= bp | bn
                if not some:  # every minor vanishes: rank W < 6
                    alive &= ~bit
            pos[n_s:] = neg[:n_s]  # the negated 6-sets
            neg[n_s:] = pos[:n_s]
            for t in range(n_t):
                if alive == 0:
                    break
                any_pos = np.uint64(0)
                any_neg = np.uint64(0)
                for k in range(k_t):
                    any_pos |= pos[code[t, k]]
                    any_neg |= neg[code[t, k]]
                alive &= ~(any_pos ^ any_neg)
        for q in range(nb):
            out[p0 + q] = (alive >> np.uint64(q)) & one
    return out


@njit(cache=True, nogil=True)
def _sign_radius(c, s, u, v, f, hessian, rounding):
    """The radius about (u, v) on which the cubic c[:, s] (value f there) keeps its sign:
    from its value, gradient, a rounding allowance (``rounding`` times the sum of its
    terms' magnitudes) and the bound ``hessian`` on its second derivatives
    (:func:`.cover.certified_radius`)."""
    au, av = abs(u), abs(v)
    gu = c[4, s] + c[5, s] * v + c[6, s] * (v * v) + 2 * c[7, s] * u + 2 * c[8, s] * (u * v) + 3 * c[9, s] * (u * u)
    gv = c[1, s] + 2 * c[2, s] * v + 3 * c[3, s] * (v * v) + c[5, s] * u + 2 * c[6, s] * (u * v) + c[8, s] * (u * u)
    size = abs(c[0, s]) + abs(c[1, s]) * av + abs(c[2, s]) * (av * av) + abs(c[3, s]) * (av * av * av)
    size += abs(c[4, s]) * au + abs(c[5, s]) * (au * av) + abs(c[6, s]) * (au * av * av)
    size += abs(c[7, s]) * (au * au) + abs(c[8, s]) * (au * au * av) + abs(c[9, s]) * (au * au * au)
    a = max(abs(f) - rounding * size, 0.0)
    g = np.sqrt(gu * gu + gv * gv)
    return 2 * a / max(g + np.sqrt(g * g + 2 * hessian * a), 1e-300)


@njit(cache=True, nogil=True)
def _excluded(sg, idx, perm):
    """True when a hyperplane is one-sided on the signs sg (n_s,): the point is outside."""
    n_t, k_t = idx.shape
    for t in range(n_t):  # the test: the first one-sided hyperplane decides
        pos, neg = False, False
        for k in range(k_t):
            side = sg[idx[t, k]] * perm[t, k]
            pos = pos or side > 0
            neg = neg or side < 0
        if (pos or neg) and not (pos and neg):
            return True
    return False


@njit(cache=True, nogil=True)
def _outside_radius(c, hessian, idx, perm, u, v, val, sg, r, best, reach, rounding):
    """The largest of ``best`` and the least radius of each one-sided hyperplane's curves
    (stops once it reaches ``reach``)."""
    n_t, k_t = idx.shape
    for t in range(n_t):
        pos, neg = False, False
        for k in range(k_t):
            side = sg[idx[t, k]] * perm[t, k]
            pos = pos or side > 0
            neg = neg or side < 0
            if pos and neg:
                break
        if (pos or neg) and not (pos and neg):  # one-sided: on the disc of its least radius
            lo = np.inf
            for k in range(k_t):
                s = idx[t, k]
                if r[s] < 0:
                    r[s] = _sign_radius(c, s, u, v, val[s], hessian[s], rounding)
                lo = min(lo, r[s])
                if lo <= best:
                    break
            best = max(best, lo)
            if best >= reach:
                break
    return best


@njit(cache=True, nogil=True)
def _inside_radius(c, sign, hessian, idx, perm, u, v, val, sg, r, least, rounding):
    """The least of ``least`` and, over the hyperplanes with a live curve, the smaller of
    each side's largest radius (stops at 0)."""
    n_t, k_t = idx.shape
    for t in range(n_t):
        live = False
        for k in range(k_t):
            live = live or sign[idx[t, k]] != 0
        if not live:
            continue
        hp, hn = 0.0, 0.0  # a column on each side, on the disc of each side's largest radius
        for k in range(k_t):
            s = idx[t, k]
            side = sg[s] * perm[t, k]
            if side != 0 and r[s] < 0:
                r[s] = _sign_radius(c, s, u, v, val[s], hessian[s], rounding)
            if side > 0:
                hp = max(hp, r[s])
            elif side < 0:
                hn = max(hn, r[s])
        least = min(least, min(hp, hn))
        if least <= 0.0:
            break
    return least


@njit(cache=True, nogil=True)
def certified_radius(T, sign, hessian, idx, perm, pts, reach, rounding):
    """:func:`.cover.certified_radius` compiled: T (n_o, 10, n_s) from :func:`terms`, sign
    (n_o, n_s) float, hessian (n_o, n_s) bounds, idx and perm (n_t, m - 5) from
    ``classify.hyperplanes``, pts (n, 2).  Returns (inside (n,), radius (n,)), the numpy
    path's rules.  Every orientation's answer first; then only the radii the answer needs
    (outside: those of the orientations that exclude the point, until one reaches
    ``reach``), each curve's computed when a hyperplane asks for it."""
    n_o, _, n_s = T.shape
    inside = np.ones(len(pts), dtype=np.bool_)
    radius = np.empty(len(pts))
    val = np.empty((n_o, n_s))
    sg = np.empty((n_o, n_s), dtype=np.int8)
    out = np.empty(n_o, dtype=np.bool_)
    r = np.empty(n_s)
    for p in range(len(pts)):
        u, v = pts[p, 0], pts[p, 1]
        for o in range(n_o):
            _values(T[o], u, v, val[o])
            rank = False
            for s in range(n_s):
                x = val[o, s] * sign[o, s]
                sg[o, s] = 1 if x > 0 else (-1 if x < 0 else 0)
                rank = rank or sg[o, s] != 0
            out[o] = not rank or _excluded(sg[o], idx, perm)
            inside[p] = inside[p] and not out[o]
        best = 0.0 if not inside[p] else reach
        for o in range(n_o):
            if inside[p] == out[o]:
                continue  # inside: every orientation's radius; outside: the excluding ones'
            for s in range(n_s):
                r[s] = np.inf if sign[o, s] == 0 else -1.0  # -1: not computed yet
            if inside[p]:
                best = _inside_radius(T[o], sign[o], hessian[o], idx, perm, u, v, val[o], sg[o], r, best, rounding)
                if best <= 0.0:
                    break
            else:
                best = _outside_radius(T[o], hessian[o], idx, perm, u, v, val[o], sg[o], r, best, reach, rounding)
                if best >= reach:
                    break
        radius[p] = min(best, reach)
    return inside, radius


@njit(cache=True, nogil=True)
def _full_state(T, sign, idx, perm, u, v, val, sg, pos, neg, bad, nnz):
    """Every sign at (u, v) and the hyperplanes' side counts."""
    n_o, _, n_s = T.shape
    n_t, k_t = idx.shape
    for o in range(n_o):
        _values(T[o], u, v, val)
        nnz[o] = 0
        for s in range(n_s):
            sg[o, s] = _sign_of(val[s], sign[o, s])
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
def closure_lines(T, sign, idx, perm, code, members, pts, first, owner_o, owner_s):
    """:func:`closure_points` of interval middles along lines, incrementally.

    pts (n, 2) are the middles in line order; ``first[p]`` starts a line; ``owner_o[p]``,
    ``owner_s[p]`` name the curve (orientation, 6-set index; -1: a bound of the box) whose
    root lies between middles p - 1 and p.  ``idx`` / ``perm`` (n_t, m - 5) are
    ``classify.hyperplanes``; ``members[s]`` holds the 6 (hyperplane, slot) pairs of
    ``idx`` that refer to set s.
    """
    n_o, _, n_s = T.shape
    n_t = idx.shape[0]
    n = len(pts)
    out = np.zeros(n, dtype=np.bool_)
    val = np.empty(n_s)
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
            _full_state(T, sign, idx, perm, u, v, val, sg, pos, neg, bad, nnz)
        elif owner_s[p] >= 0:
            o, s = owner_o[p], owner_s[p]
            old = sg[o, s]
            new = _sign_of(_value(T[o], s, u, v), sign[o, s])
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
                _values(T[o], u, v, val)
                for s in range(n_s):
                    if _sign_of(val[s], sign[o, s]) != sg[o, s]:
                        consistent = False
            if not consistent:
                out[start:p + 1] = closure_points(T, sign, code, pts[start:p + 1])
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
        if not w_lo <= w_hi:  # the line misses the box (or the window), by 2 ROOT_FREE_PAD at least
            continue
        for c in order:
            d = deg[c]
            if d < 1:
                continue
            for j in range(4):
                a[j] = C[c, 0, j] + C[c, 1, j] * x + C[c, 2, j] * x2 + C[c, 3, j] * x3 if j <= d else 0.0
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
            S2, K2, W2 = np.empty(cap, dtype=np.int64), np.empty(cap, dtype=np.int64), np.empty(cap)
            S2[:n], K2[:n], W2[:n] = S[:n], K[:n], W[:n]
            S, K, W = S2, K2, W2
        by_w = np.argsort(line_w[:k], kind="mergesort")
        for i in range(k):
            S[n + i] = s
            K[n + i] = line_c[by_w[i]]
            W[n + i] = line_w[by_w[i]]
        n += k
    return S[:n], K[:n], W[:n]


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
def _find(parent, i):
    """The root of i (path halving); roots are their components' smallest index."""
    while parent[i] != i:
        parent[i] = parent[parent[i]]
        i = parent[i]
    return i


@njit(cache=True, nogil=True)
def _link(parent, p, r, idx, separation):
    """Union the points idx of p (., 2) closer than ``separation`` times the larger of
    their uncertainties r (plus 1e-12), each root the smallest index of its component."""
    for a in range(len(idx)):
        i = idx[a]
        for b in range(a + 1, len(idx)):
            j = idx[b]
            if np.hypot(p[i, 0] - p[j, 0], p[i, 1] - p[j, 1]) <= separation * max(r[i], r[j]) + 1e-12:
                ri, rj = _find(parent, i), _find(parent, j)
                if ri < rj:
                    parent[rj] = ri
                elif rj < ri:
                    parent[ri] = rj


@njit(cache=True, nogil=True)
def cluster_keys(starts, members, pts, radius, certain, separation):
    """:func:`.clusters._cluster_keys` (the same decisions): for the clusters
    ``members[starts[k]:starts[k + 1]]`` (indices into pts, ascending), each member's
    point key within its cluster; O(n^2) time and O(n) memory per cluster of n."""
    key = np.zeros(len(members), dtype=np.int64)
    for k in range(len(starts) - 1):
        a, b = starts[k], starts[k + 1]
        n = b - a
        if n < 2:
            continue
        p, r = pts[members[a:b]], radius[members[a:b]]
        parent = np.arange(n)
        sure = np.flatnonzero(r <= certain)
        comp = np.full(n, -1, dtype=np.int64)
        if len(sure):
            _link(parent, p, r, sure, separation)
            for i in sure:
                comp[i] = _find(parent, i)
            for i in range(n):  # an ill-conditioned member joins its nearest sure one, within its reach
                if r[i] <= certain:
                    continue
                best, at = np.inf, -1
                for j in sure:
                    d = np.hypot(p[i, 0] - p[j, 0], p[i, 1] - p[j, 1])
                    if d < best:
                        best, at = d, j
                if best <= separation * r[i] + 1e-12:
                    comp[i] = comp[at]
        rest = np.flatnonzero(comp < 0)
        if len(rest):
            _link(parent, p, r, rest, separation)
            for i in rest:
                comp[i] = n + _find(parent, i)
        key[a:b] = comp
    return key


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


@njit(cache=True, nogil=True)
def box_contains(pts, normals, offsets, floors):
    """:class:`.lines.Box` on points (n, 2): ``normals . p - offsets >= floors`` on
    every edge, the same operations as :func:`.poly.matvec`."""
    out = np.empty(len(pts), dtype=np.bool_)
    for n in range(len(pts)):
        out[n] = _in_box(pts[n, 0], pts[n, 1], normals, offsets, floors)
    return out
