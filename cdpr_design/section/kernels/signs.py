"""Theorem 1 on the signs of a plane's curve polynomials, compiled.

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

:func:`certified_radius` adds to each point's answer the radius of a disc on which it
holds (:func:`.cover.certified_radius`).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .layout import MONOMIALS, terms

__all__ = ["MONOMIALS", "terms", "BATCH", "closure_points", "certified_radius", "closure_lines"]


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
    gu = (
        c[4, s]
        + c[5, s] * v
        + c[6, s] * (v * v)
        + 2 * c[7, s] * u
        + 2 * c[8, s] * (u * v)
        + 3 * c[9, s] * (u * u)
    )
    gv = (
        c[1, s]
        + 2 * c[2, s] * v
        + 3 * c[3, s] * (v * v)
        + c[5, s] * u
        + 2 * c[6, s] * (u * v)
        + c[8, s] * (u * u)
    )
    size = (
        abs(c[0, s]) + abs(c[1, s]) * av + abs(c[2, s]) * (av * av) + abs(c[3, s]) * (av * av * av)
    )
    size += abs(c[4, s]) * au + abs(c[5, s]) * (au * av) + abs(c[6, s]) * (au * av * av)
    size += (
        abs(c[7, s]) * (au * au) + abs(c[8, s]) * (au * au * av) + abs(c[9, s]) * (au * au * au)
    )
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
                best = _inside_radius(
                    T[o], sign[o], hessian[o], idx, perm, u, v, val[o], sg[o], r, best, rounding
                )
                if best <= 0.0:
                    break
            else:
                best = _outside_radius(
                    T[o], hessian[o], idx, perm, u, v, val[o], sg[o], r, best, reach, rounding
                )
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
                out[start : p + 1] = closure_points(T, sign, code, pts[start : p + 1])
    return out
