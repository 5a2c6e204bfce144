"""Area and first moments of a traced WFW cross-section: Green's theorem on its smooth pieces
(numba).

On a piece (one term, one pattern: a smooth curve between corners and kinks) the traced
points split it into **sub-pieces** along which the tangent stays within ``MAX_SPREAD`` of
the chord: each is the graph ``X(t) = P0 + t d + u(t) e`` over its chord (``e`` the unit
normal of ``d``), ``u`` by Newton on the piece's own function and
``u' = -(∇F · d) / (∇F · e)`` from its exact gradient.  Gauss–Legendre with 10 and 20
nodes integrates

    A = ½ ∮ (X dY - Y dX),   ∬ X dA = ½ ∮ X² dY,   ∬ Y dA = -½ ∮ Y² dX

(coordinates relative to a reference point); a sub-piece whose two rules differ by more
than its share of the tolerance is halved at its middle on the curve.  The 20-node value
is kept, the differences are the error estimate.  Sides of the bounds are straight:
their integrals are closed forms.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..gauss_legendre import gauss_legendre
from .follow import evaluate

__all__ = ["piece_integrals", "piece_nodes", "arc_lenses", "GL10", "GL20", "MAX_SPREAD"]

#: Largest angle [rad] between a sub-piece's chord and its tangents.
MAX_SPREAD = 0.7
#: Largest distance of a node from the cubic (Hermite) guess through the sub-piece's ends and
#: their tangents, times the chord's length: a node placed farther is on another branch of the
#: term's zero set (a term nearly flat beside its curve), and the sub-piece is halved.
MAX_OFFSET = 0.1
#: Halvings of a sub-piece, at most.
MAX_DEPTH = 40
#: Sub-pieces examined per run of points, at most.
MAX_WORK = 2000


#: The Gauss–Legendre rules on [0, 1]: (nodes, weights) of 10 and 20 nodes.
GL10, GL20 = gauss_legendre(10, (0.0, 1.0)), gauss_legendre(20, (0.0, 1.0))


@njit(cache=True, nogil=True)
def _segment(ax, ay, bx, by, out):
    """Exact integrals along the straight segment a -> b (relative coordinates) added to out."""
    dx, dy = bx - ax, by - ay
    out[0] += 0.5 * (ax * dy - ay * dx)
    # ½ ∫ X² dY and -½ ∫ Y² dX with X, Y linear: ∫_0^1 (a + t d)² dt = a² + a d + d²/3
    out[1] += 0.5 * dy * (ax * ax + ax * dx + dx * dx / 3.0)
    out[2] -= 0.5 * dx * (ay * ay + ay * dy + dy * dy / 3.0)


@njit(cache=True, nogil=True)
def _on_curve(P, sc, tid, pat, bx, by, ex, ey, u, pt):
    """Newton for u with F(b + u e) = 0; pt = (x, y, gx, gy).  False when it fails."""
    m = P[0].shape[1]
    g = np.empty(2)
    kv = np.empty(m + 6)
    kg = np.empty((m + 6, 2))
    tol = 1e-15 * sc[3]
    for it in range(30):
        x = bx + u * ex
        y = by + u * ey
        f = evaluate(P, sc, tid, x, y, pat, True, g, kv, kg)
        ge = g[0] * ex + g[1] * ey
        if not np.isfinite(f) or ge == 0.0:
            return False, u
        du = -f / ge
        u += du
        if abs(du) <= tol or abs(f) <= sc[5]:
            x = bx + u * ex
            y = by + u * ey
            evaluate(P, sc, tid, x, y, pat, True, g, kv, kg)
            pt[0], pt[1], pt[2], pt[3] = x, y, g[0], g[1]
            return True, u
    return False, u


@njit(cache=True, nogil=True)
def _rule(P, sc, tid, pat, x0, y0, x1, y1, s0, s1, rx, ry, nodes, weights, out, at):
    """Gauss–Legendre on the sub-piece (x0, y0) -> (x1, y1) with end slopes s0, s1 (du/dt)
    into out (5,): the three integrals, the integrated magnitude of the area's terms and the
    nodes' largest position error from the terms' rounding [m]; the nodes into ``at``
    (n, 6): (x, y, X'(t), Y'(t), weight, 1) [m, m, m, m, -, -];
    returns False when a node cannot be put on the curve or the curve is not a graph
    over the chord there."""
    dx, dy = x1 - x0, y1 - y0
    d = math.sqrt(dx * dx + dy * dy)
    ex, ey = -dy / d, dx / d
    pt = np.empty(4)
    out[0] = 0.0
    out[1] = 0.0
    out[2] = 0.0
    out[3] = 0.0
    out[4] = 0.0
    for k in range(nodes.shape[0]):
        t = nodes[k]
        u0 = s0 * (t * t * t - 2 * t * t + t) + s1 * (t * t * t - t * t)
        ok, u = _on_curve(P, sc, tid, pat, x0 + t * dx, y0 + t * dy, ex, ey, u0, pt)
        if (
            not ok or abs(u - u0) > MAX_OFFSET * d
        ):  # no root, or another branch of the term's zero set
            return False
        gd = pt[2] * dx + pt[3] * dy
        ge = pt[2] * ex + pt[3] * ey
        if not abs(ge) * d > 0.2 * abs(gd):  # the tangent is too far from the chord: not a graph
            return False
        up = -gd / ge
        X = pt[0] - rx
        Y = pt[1] - ry
        Xp = dx + up * ex
        Yp = dy + up * ey
        w = weights[k]
        at[k, 0], at[k, 1], at[k, 2], at[k, 3], at[k, 4], at[k, 5] = pt[0], pt[1], Xp, Yp, w, 1.0
        gn = math.sqrt(pt[2] * pt[2] + pt[3] * pt[3])
        out[4] = max(
            out[4], sc[5] / gn
        )  # the node's position is known to the terms' rounding over the slope
        out[0] += w * 0.5 * (X * Yp - Y * Xp)
        out[3] += (
            w * 0.5 * (abs(X * Yp) + abs(Y * Xp))
        )  # the size of the terms: the rounding floor
        out[1] += w * 0.5 * X * X * Yp
        out[2] -= w * 0.5 * Y * Y * Xp
    return True


@njit(cache=True, nogil=True)
def _slope(tx, ty, dx, dy):
    """du/dt of the graph over the chord d where the unit tangent is (tx, ty)."""
    d = math.sqrt(dx * dx + dy * dy)
    ex, ey = -dy / d, dx / d
    along = (tx * dx + ty * dy) / d
    return d * (tx * ex + ty * ey) / along


@njit(cache=True, nogil=True)
def _record(rec, nrec, nodes):
    """The nodes (n, 6) of an accepted rule appended to ``rec`` while it has room;
    ``nrec[0]`` counts them all."""
    for k in range(nodes.shape[0]):
        j = nrec[0] + k
        if j < rec.shape[0]:
            for c in range(6):
                rec[j, c] = nodes[k, c]
    nrec[0] += nodes.shape[0]


@njit(cache=True, nogil=True)
def _record_chord(rec, nrec, x0, y0, x1, y1, n20, w20):
    """The 20-node rule on the chord (x0, y0) -> (x1, y1) (flag 0) appended as :func:`_record`."""
    nodes = np.empty((n20.shape[0], 6))
    for k in range(n20.shape[0]):
        t = n20[k]
        nodes[k, 0] = x0 + t * (x1 - x0)
        nodes[k, 1] = y0 + t * (y1 - y0)
        nodes[k, 2] = x1 - x0
        nodes[k, 3] = y1 - y0
        nodes[k, 4] = w20[k]
        nodes[k, 5] = 0.0
    _record(rec, nrec, nodes)


@njit(cache=True, nogil=True)
def _run(P, sc, tid, pat, pts, tans, i0, i1, rx, ry, tol, n10, w10, n20, w20, out, rec, nrec):
    """The adaptive rule on the sub-piece pts[i0] -> pts[i1] (added to out); returns the
    number of its parts that fell back to their chords.  The nodes of the accepted rules
    go to ``rec`` (:func:`_record`)."""
    failed = 0
    a10 = np.empty((n10.shape[0], 6))
    a20 = np.empty((n20.shape[0], 6))
    stack = np.empty((4 * MAX_DEPTH + 8, 9))
    r10 = np.empty(5)
    r20 = np.empty(5)
    pt = np.empty(4)
    # adaptive rule on [i0, i1]
    top = 0
    stack[0, 0], stack[0, 1] = pts[i0, 0], pts[i0, 1]
    stack[0, 2], stack[0, 3] = pts[i1, 0], pts[i1, 1]
    stack[0, 4], stack[0, 5] = tans[i0, 0], tans[i0, 1]
    stack[0, 6], stack[0, 7] = tans[i1, 0], tans[i1, 1]
    stack[0, 8] = 0
    top = 1
    work = 0
    while top > 0:
        top -= 1
        work += 1
        x0, y0, x1, y1 = stack[top, 0], stack[top, 1], stack[top, 2], stack[top, 3]
        t0x, t0y, t1x, t1y = stack[top, 4], stack[top, 5], stack[top, 6], stack[top, 7]
        depth = stack[top, 8]
        dx, dy = x1 - x0, y1 - y0
        d = math.sqrt(dx * dx + dy * dy)
        if d == 0.0:
            continue
        a0 = (t0x * dx + t0y * dy) / d
        a1 = (t1x * dx + t1y * dy) / d
        ok = a0 > 0.3 and a1 > 0.3
        if ok:
            s0 = _slope(t0x, t0y, dx, dy)
            s1 = _slope(t1x, t1y, dx, dy)
            ok = _rule(
                P, sc, tid, pat, x0, y0, x1, y1, s0, s1, rx, ry, n10, w10, r10, a10
            ) and _rule(P, sc, tid, pat, x0, y0, x1, y1, s0, s1, rx, ry, n20, w20, r20, a20)
        floor = max(tol * d, 64 * 2.2e-16 * r20[3], 4.0 * max(r10[4], r20[4]) * d) if ok else 0.0
        if ok and (abs(r20[0] - r10[0]) <= floor or depth >= MAX_DEPTH):
            for c in range(3):
                out[c] += r20[c]
                out[3 + c] += abs(r20[c] - r10[c])
            _record(rec, nrec, a20)
            continue
        if depth >= MAX_DEPTH or top + 2 > stack.shape[0] or d < 1e-13 * sc[3] or work > MAX_WORK:
            # give up: the chord's trapezoid, counted as error
            failed += 1 if d >= 1e-13 * sc[3] else 0
            tmp = np.zeros(3)
            _segment(x0 - rx, y0 - ry, x1 - rx, y1 - ry, tmp)
            for c in range(3):
                out[c] += tmp[c]
                out[3 + c] += abs(tmp[c]) * 0 + d * d * 0.1
            _record_chord(rec, nrec, x0, y0, x1, y1, n20, w20)
            continue
        # halve at the middle, on the curve
        ex, ey = -dy / d, dx / d
        sm = 0.0
        if a0 > 0.3 and a1 > 0.3:
            s0 = _slope(t0x, t0y, dx, dy)
            s1 = _slope(t1x, t1y, dx, dy)
            sm = s0 * 0.125 - s1 * 0.125
        okm, um = _on_curve(P, sc, tid, pat, x0 + 0.5 * dx, y0 + 0.5 * dy, ex, ey, sm, pt)
        okm = okm and abs(um - sm) <= MAX_OFFSET * d
        if not okm:
            okm, um = _on_curve(P, sc, tid, pat, x0 + 0.5 * dx, y0 + 0.5 * dy, ex, ey, 0.0, pt)
            okm = okm and abs(um - sm) <= MAX_OFFSET * d
        if not okm:
            failed += 1
            tmp = np.zeros(3)
            _segment(x0 - rx, y0 - ry, x1 - rx, y1 - ry, tmp)
            for c in range(3):
                out[c] += tmp[c]
            out[3] += d * d * 0.1
            _record_chord(rec, nrec, x0, y0, x1, y1, n20, w20)
            continue
        gn = math.sqrt(pt[2] * pt[2] + pt[3] * pt[3])
        tmx, tmy = pt[3] / gn, -pt[2] / gn
        for half in range(2):
            if half == 0:
                stack[top, 0], stack[top, 1], stack[top, 2], stack[top, 3] = x0, y0, pt[0], pt[1]
                stack[top, 4], stack[top, 5], stack[top, 6], stack[top, 7] = t0x, t0y, tmx, tmy
            else:
                stack[top, 0], stack[top, 1], stack[top, 2], stack[top, 3] = pt[0], pt[1], x1, y1
                stack[top, 4], stack[top, 5], stack[top, 6], stack[top, 7] = tmx, tmy, t1x, t1y
            stack[top, 8] = depth + 1
            top += 1
    return failed


@njit(cache=True, nogil=True)
def piece_integrals(P, sc, tid, pat, pts, tans, rx, ry, tol, n10, w10, n20, w20, out):
    """Integrals (A, ∬ X dA, ∬ Y dA) of the piece through pts (k, 2) with unit tangents
    tans (k, 2), coordinates relative to (rx, ry), added to out[0:3]; the estimated
    errors added to out[3:6].  ``tol``: absolute tolerance of the area per unit of chord
    length.  Returns the number of sub-pieces that failed (0 when all converged)."""
    rec = np.empty((0, 6))
    nrec = np.zeros(1, dtype=np.int64)
    return piece_nodes(P, sc, tid, pat, pts, tans, rx, ry, tol, n10, w10, n20, w20, out, rec, nrec)


@njit(cache=True, nogil=True)
def piece_nodes(P, sc, tid, pat, pts, tans, rx, ry, tol, n10, w10, n20, w20, out, rec, nrec):
    """:func:`piece_integrals`, with the nodes of the rules it keeps into ``rec`` (n, 6):
    (x, y, X'(t), Y'(t), weight, on-curve flag) [m, m, m, m, -, -], so that
    ``sum w g(X) |X'|`` is the line integral of g along the piece (flag 0: a sub-piece that
    fell back to its chord); ``nrec[0]`` counts the nodes, also beyond ``rec``'s room
    (then give a larger ``rec``).  Sides of the bounds give no nodes."""
    K = P[2].shape[0]
    nf = P[0].shape[0] * K * 2
    k = pts.shape[0]
    if tid >= nf:  # a side of the bounds
        for i in range(k - 1):
            _segment(pts[i, 0] - rx, pts[i, 1] - ry, pts[i + 1, 0] - rx, pts[i + 1, 1] - ry, out)
        return 0
    failed = 0
    # sub-pieces: greedily the longest runs of points whose tangents stay near the chord; a run
    # with a part that falls back to its chord is done again point to point (a long chord is
    # no fallback: next to a singular end the run's budget can run out)
    acc = np.empty(6)
    i0 = 0
    lim = math.cos(MAX_SPREAD)
    while i0 < k - 1:
        i1 = i0 + 1
        while i1 + 1 < k:
            dx, dy = pts[i1 + 1, 0] - pts[i0, 0], pts[i1 + 1, 1] - pts[i0, 1]
            d = math.sqrt(dx * dx + dy * dy)
            good = d > 0.0
            if good:
                for j in range(i0, i1 + 2):
                    if (tans[j, 0] * dx + tans[j, 1] * dy) / d < lim:
                        good = False
                        break
            if not good:
                break
            i1 += 1
        acc[:] = 0.0
        start = nrec[0]
        f = _run(
            P, sc, tid, pat, pts, tans, i0, i1, rx, ry, tol, n10, w10, n20, w20, acc, rec, nrec
        )
        if f and i1 > i0 + 1:
            acc[:] = 0.0
            f = 0
            nrec[0] = start
            for j in range(i0, i1):
                f += _run(
                    P,
                    sc,
                    tid,
                    pat,
                    pts,
                    tans,
                    j,
                    j + 1,
                    rx,
                    ry,
                    tol,
                    n10,
                    w10,
                    n20,
                    w20,
                    acc,
                    rec,
                    nrec,
                )
        for c in range(6):
            out[c] += acc[c]
        failed += f
        i0 = i1
    return failed


@njit(cache=True, nogil=True)
def arc_lenses(P, sc, tid, pat, pts, offsets, tol, n10, w10, n20, w20, out):
    """The summed lenses [m²] of runs of chords over their arcs on the piece (tid, pat) into
    out (r,): run k is the polyline ``pts[offsets[k]:offsets[k + 1]]`` (points on the
    curve, travelled with the region on the left), its lens the arc's ``½ ∫ (X dY - Y dX)``
    minus the polyline's, about the run's first point, the arc's by :func:`piece_integrals`
    (tangents from the piece's gradient).  ``tol`` as for :func:`piece_integrals`."""
    m = P[0].shape[1]
    g = np.empty(2)
    kv = np.empty(m + 6)
    kg = np.empty((m + 6, 2))
    acc = np.empty(6)
    chords = np.empty(3)
    for r in range(offsets.shape[0] - 1):
        run = np.ascontiguousarray(pts[offsets[r] : offsets[r + 1]])
        tans = np.empty((run.shape[0], 2))
        for j in range(run.shape[0]):  # the unit tangent, inside on the left
            evaluate(P, sc, tid, run[j, 0], run[j, 1], pat, True, g, kv, kg)
            n = math.hypot(g[0], g[1])
            tans[j, 0], tans[j, 1] = g[1] / n, -g[0] / n
        rx, ry = run[0, 0], run[0, 1]
        acc[:] = 0.0
        piece_integrals(P, sc, tid, pat, run, tans, rx, ry, tol, n10, w10, n20, w20, acc)
        chords[:] = 0.0
        for j in range(run.shape[0] - 1):
            _segment(
                run[j, 0] - rx, run[j, 1] - ry, run[j + 1, 0] - rx, run[j + 1, 1] - ry, chords
            )
        out[r] = acc[0] - chords[0]
