"""Continuation along the pieces of a WFW cross-section's boundary, and its events (numba).

The boundary is ``{min over terms = 0}`` (:mod:`.terms`).  From a point of the piece
(term, pattern) :func:`follow` steps along the tangent (inside on the left), corrects
by Newton along the gradient of the piece's own smooth function, and stops at the
first event:

* **corner** — another term is negative at the step's end: it cuts the piece;
* **kink** — a sign of the pattern flips (``n · w_j`` or ``n_k`` changes sign): the term
  goes on with another smooth function;
* **turned** — every sign flips at once: the term's five columns are dependent at a
  point of the curve, where its normal turns over (the curve of ``N_S · V``, N_S the
  unnormalised cross product, goes on smoothly: the same subset's other side, every
  sign negated);
* **closed** — the step passes over the loop's start point;
* **failure** — no step above ``hmin`` converges.

:func:`corner` and :func:`kink` then solve the event's point by Newton on two equations
(the two pieces' functions, or the piece's and the flipping sign's).  Steps adapt to
the turn of the tangent; a step next to another term's zero is checked at its middle
too (a term can cut a short notch between two points).

The context ``P`` is the tuple ``(Cs, Bs, five, mid, spread, q, h, t2, t3, t4, t5,
bounds, rest, basis)`` (rest: :func:`.terms.complements`, basis:
:func:`.terms.basis_tables`) and ``sc`` the scalars ``(thr, rank_tol, slope, size, eps,
noise)``: threshold [N], rank tolerance, the bounds' slope [N/m], the bounds' size [m],
the value below which a term counts as negative [N] and the terms' rounding [N].
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .terms import _cross5, bound_term, columns, term, values

__all__ = [
    "evaluate",
    "all_values",
    "follow",
    "corner",
    "kink",
    "project",
    "project_middles",
    "CORNER",
    "KINK",
    "CLOSED",
    "FAILED",
    "FULL",
    "TURNED",
]

CORNER, KINK, CLOSED, FAILED, FULL, TURNED = 1, 2, 3, 4, 5, 6
#: Largest turn of the tangent over one step [rad], and the turn the step size aims at.
MAX_TURN, AIM_TURN = 0.25, 0.12
#: Newton iterations of the corrector, and its tolerance (times the bounds' size).
NEWTON, STEP_TOL = 12, 1e-14
#: Newton also stops once the value is within the terms' rounding (``sc[5]``).
#: A step that brackets two events (two sign flips, or a flip and another term's zero) is
#: halved until it is shorter than this fraction of the bounds' size.
SPLIT_STEP = 1e-9


@njit(cache=True, nogil=True)
def evaluate(P, sc, tid, x, y, pat, fixed, grad, kv, kg):
    """The term ``tid`` at (x, y): value and gradient (:func:`.terms.term`, or a bounds' side)."""
    Cs, Bs, five = P[0], P[1], P[2]
    K = five.shape[0]
    nf = Cs.shape[0] * K * 2
    if tid >= nf:
        return bound_term(tid - nf, P[11], sc[2], x, y, grad)
    o = (tid // 2) // K
    S = five[(tid // 2) % K]
    sigma0 = 1.0 if tid % 2 == 1 else -1.0
    return term(
        Cs[o],
        Bs[o],
        S,
        sigma0,
        P[3],
        P[4],
        P[5],
        P[6],
        sc[0],
        sc[1],
        x,
        y,
        pat,
        fixed,
        grad,
        kv,
        kg,
    )


@njit(cache=True, nogil=True)
def all_values(P, sc, x, y, out):
    """Every term at (x, y) into out (inf for subsets spanning no hyperplane)."""
    return values(
        P[0],
        P[1],
        P[2],
        P[12],
        P[3],
        P[4],
        P[5],
        P[6],
        sc[0],
        sc[1],
        P[7],
        P[8],
        P[9],
        P[10],
        P[11],
        sc[2],
        x,
        y,
        out,
        P[13],
    )


@njit(cache=True, nogil=True)
def margins(P, sc, xs, ys, out, which):
    """The least term at each point (xs, ys) into out,
    its id into which (the bounds' sides not counted)."""
    K = P[2].shape[0]
    nf = P[0].shape[0] * K * 2
    buf = np.empty(nf + 4)
    for i in range(xs.shape[0]):
        all_values(P, sc, xs[i], ys[i], buf)
        best = np.inf
        arg = -1
        for t in range(nf):
            if buf[t] < best:
                best = buf[t]
                arg = t
        out[i] = best
        which[i] = arg


@njit(cache=True, nogil=True)
def project(P, sc, tid, pat, x, y, res):
    """Newton along the gradient of the piece (tid, pat) from (x, y) onto its zero:
    res = (x, y, gx, gy).  Returns False when it does not converge."""
    m = P[0].shape[1]
    g = np.empty(2)
    kv = np.empty(m + 6)
    kg = np.empty((m + 6, 2))
    tol = STEP_TOL * sc[3]
    for it in range(NEWTON):
        f = evaluate(P, sc, tid, x, y, pat, True, g, kv, kg)
        gg = g[0] * g[0] + g[1] * g[1]
        if not (gg > 0.0) or not np.isfinite(f):
            return False
        dx = -f * g[0] / gg
        dy = -f * g[1] / gg
        x += dx
        y += dy
        step = math.sqrt(dx * dx + dy * dy)
        # converged, or at the terms' rounding (a small gradient makes it a wider position: a
        # term within its rounding of zero is on its curve as far as it can tell)
        if step <= tol or abs(f) <= sc[5]:
            evaluate(P, sc, tid, x, y, pat, True, g, kv, kg)
            res[0] = x
            res[1] = y
            res[2] = g[0]
            res[3] = g[1]
            return True
    return False


@njit(cache=True, nogil=True)
def project_middles(P, sc, tid, pat, a, b, out):
    """The middles of the chords ``a[k] -> b[k]`` (n, 2) projected by :func:`project` onto
    the piece (tid, pat) into out (n, 2) (a middle where it does not converge stays)."""
    res = np.empty(4)
    for k in range(a.shape[0]):
        out[k, 0] = 0.5 * (a[k, 0] + b[k, 0])
        out[k, 1] = 0.5 * (a[k, 1] + b[k, 1])
        if project(P, sc, tid, pat, out[k, 0], out[k, 1], res):
            out[k, 0], out[k, 1] = res[0], res[1]


@njit(cache=True, nogil=True)
def _tangent(gx, gy, out):
    n = math.sqrt(gx * gx + gy * gy)
    out[0] = gy / n
    out[1] = -gx / n


@njit(cache=True, nogil=True)
def _patterns(P, sc, tid, pat, x, y, act, kv):
    """The signs at (x, y) of the term tid into act (starting from pat), kink values into kv."""
    m = P[0].shape[1]
    g = np.empty(2)
    kg = np.empty((m + 6, 2))
    for c in range(act.shape[0]):
        act[c] = pat[c]
    K = P[2].shape[0]
    if tid >= P[0].shape[0] * K * 2:
        return
    evaluate(P, sc, tid, x, y, act, False, g, kv, kg)


@njit(cache=True, nogil=True)
def _least_other(vals, tid, nf):
    best = np.inf
    arg = -1
    for t in range(nf + 4):
        if t != tid and vals[t] < best:
            best = vals[t]
            arg = t
    return best, arg


@njit(cache=True, nogil=True)
def follow(P, sc, tid, pat, x0, y0, h0, hmin, hmax, sx, sy, stid, closable, pts, tans, ev):
    """Trace the piece (tid, pat) from (x0, y0) (on it) until an event (module docstring).

    pts, tans (maxpts, 2): the accepted points (the first is (x0, y0)) and unit tangents.
    (sx, sy): the loop's start point, which closes it when a step passes over it and
    ``closable`` is 1 (or 2, after the first step: the trace starts there); on any term:
    nearly coincident terms (a family of curves closing in on a WCW edge when the
    margin vanishes outside it) take over from each other along an arc.  ``stid`` is
    not used.
    ``pat`` gains the signs of entries that were 0 (a piece starting on a kink).
    ev (8,): [code, other term or flipped entry, p (2), q (2), next step, 0].
    Returns the number of points.
    """
    m = P[0].shape[1]
    K = P[2].shape[0]
    nf = P[0].shape[0] * K * 2
    size = sc[3]
    eps = sc[4]
    g = np.empty(2)
    kv = np.empty(m + 6)
    kvq = np.empty(m + 6)
    kg = np.empty((m + 6, 2))
    act = np.empty(m + 6, dtype=np.int8)
    res = np.empty(4)
    mres = np.empty(4)
    vp = np.empty(nf + 4)
    vq = np.empty(nf + 4)
    vm = np.empty(nf + 4)
    t = np.empty(2)
    tq = np.empty(2)
    maxpts = pts.shape[0]
    evaluate(P, sc, tid, x0, y0, pat, True, g, kv, kg)
    _tangent(g[0], g[1], t)
    gnorm = math.sqrt(g[0] * g[0] + g[1] * g[1])
    all_values(P, sc, x0, y0, vp)
    pts[0, 0] = x0
    pts[0, 1] = y0
    tans[0, 0] = t[0]
    tans[0, 1] = t[1]
    n = 1
    px, py = x0, y0
    h = h0
    travelled = 0.0
    for c in range(ev.shape[0]):
        ev[c] = 0.0
    while True:
        if n >= maxpts:
            ev[0] = FULL
            ev[2], ev[3] = px, py
            ev[6] = h
            return n
        if h < hmin:
            ev[0] = FAILED
            ev[2], ev[3] = px, py
            ev[6] = h
            return n
        ok = project(P, sc, tid, pat, px + h * t[0], py + h * t[1], res)
        if not ok:
            h *= 0.5
            continue
        qx, qy = res[0], res[1]
        _tangent(res[2], res[3], tq)
        dx, dy = qx - px, qy - py
        d = math.sqrt(dx * dx + dy * dy)
        cosang = t[0] * tq[0] + t[1] * tq[1]
        turn = math.acos(min(1.0, max(-1.0, cosang)))
        if turn > MAX_TURN or dx * t[0] + dy * t[1] <= 0.0 or d > 2.0 * h or d == 0.0:
            h *= 0.5
            continue
        # the pattern at q
        _patterns(P, sc, tid, pat, qx, qy, act, kvq)
        # every sign flipped at once: the facet's normal turned over (its five columns
        # dependent at a point of the curve between p and q)
        same_n = 0
        flip_n = 0
        for c in range(m + 6):
            if pat[c] != 0 and act[c] != 0:
                if act[c] == pat[c]:
                    same_n += 1
                else:
                    flip_n += 1
        if flip_n >= 2 and same_n == 0:
            # another term may cut the curve before the turning point: a corner first
            all_values(P, sc, qx, qy, vq)
            other = -1
            lam_corner = 2.0
            for s in range(nf + 4):
                if s != tid and s != (tid ^ 1) and vq[s] < -eps:
                    den = vp[s] - vq[s]
                    lam = vp[s] / den if den > 0.0 else 0.0
                    if lam < lam_corner:
                        lam_corner = lam
                        other = s
            ev[0] = TURNED if other < 0 else CORNER
            ev[1] = other
            ev[2], ev[3] = px, py
            ev[4], ev[5] = qx, qy
            ev[6] = h
            return n
        flip = -1
        lam_flip = 2.0
        adopt = False
        flips = 0
        for c in range(m + 6):
            if pat[c] == 0 and act[c] != 0:
                adopt = True
            elif pat[c] != 0 and act[c] == -pat[c]:
                flips += 1
                den = kv[c] - kvq[c]
                lam = kv[c] / den if den != 0.0 else 0.5
                if lam < lam_flip:
                    lam_flip = lam
                    flip = c
        if adopt:  # a piece starting on a kink: its signs are those past the start
            for c in range(m + 6):
                if pat[c] == 0 and act[c] != 0:
                    pat[c] = act[c]
            evaluate(P, sc, tid, px, py, pat, True, g, kv, kg)
            _tangent(g[0], g[1], t)
            continue
        # the step passes over the loop's start point
        lam_close = 2.0
        if closable > 0 and (closable == 1 or travelled > 0.0) and d > 0.0:
            ex, ey = sx - px, sy - py
            lam = (ex * dx + ey * dy) / (d * d)
            if -1e-9 <= lam <= 1.0 + 1e-9:
                cx, cy = ex - lam * dx, ey - lam * dy
                # within the chord's sagitta of the curve, and on this piece's curve (or a nearly
                # coincident one's)
                if math.sqrt(cx * cx + cy * cy) <= 0.25 * d * turn + 1e-9 * size:
                    fs = evaluate(P, sc, tid, sx, sy, pat, True, g, kv, kg)
                    if abs(fs) <= 1e-7 * size * math.sqrt(g[0] * g[0] + g[1] * g[1]):
                        lam_close = lam
                    evaluate(P, sc, tid, px, py, pat, True, g, kv, kg)
        # the other terms at q
        all_values(P, sc, qx, qy, vq)
        other = -1
        lam_corner = 2.0
        for s in range(nf + 4):
            if s != tid and vq[s] < -eps:
                den = vp[s] - vq[s]
                lam = vp[s] / den if den > 0.0 else 0.0
                if lam < lam_corner:
                    lam_corner = lam
                    other = s
        if other < 0:
            # a short notch between p and q: look at the middle
            # when another term is near zero at both ends
            lp, _ = _least_other(vp, tid, nf)
            lq, _ = _least_other(vq, tid, nf)
            if lp < gnorm * d and lq < gnorm * d and d > 1e-9 * size:
                if project(P, sc, tid, pat, 0.5 * (px + qx), 0.5 * (py + qy), mres):
                    all_values(P, sc, mres[0], mres[1], vm)
                    lm, _ = _least_other(vm, tid, nf)
                    if lm < -eps and h > 4.0 * hmin:
                        h *= 0.5
                        continue
        if lam_close <= 1.0 + 1e-9 and lam_close <= lam_corner and lam_close <= lam_flip:
            ev[0] = CLOSED
            ev[2], ev[3] = px, py
            ev[6] = h
            return n
        if (flips > 1 or (other >= 0 and flip >= 0)) and d > SPLIT_STEP * size:
            # two events in one step: their order by linear estimates is not safe; shorter steps
            # bring the first alone
            h *= 0.5
            continue
        if other >= 0 or flip >= 0:
            corner_first = other >= 0 and (flip < 0 or lam_corner <= lam_flip)
            ev[0] = CORNER if corner_first else KINK
            ev[1] = other if corner_first else flip
            ev[2], ev[3] = px, py
            ev[4], ev[5] = qx, qy
            ev[6] = h
            return n
        # accept
        pts[n, 0] = qx
        pts[n, 1] = qy
        tans[n, 0] = tq[0]
        tans[n, 1] = tq[1]
        n += 1
        travelled += d
        px, py = qx, qy
        t[0], t[1] = tq[0], tq[1]
        for c in range(m + 6):
            kv[c] = kvq[c]
        for s in range(nf + 4):
            vp[s] = vq[s]
        gnorm = math.sqrt(res[2] * res[2] + res[3] * res[3])
        fac = AIM_TURN / turn if turn > 0.0 else 2.0
        h = min(hmax, h * min(2.0, max(0.5, fac)))


@njit(cache=True, nogil=True)
def _newton2(P, sc, ta, pa, tb, pb, comp, x, y, res):
    """Newton on two equations from (x, y): the piece (ta, pa) and either the piece (tb, pb)
    (comp < 0) or the kink function ``comp`` of (ta, pa).  res = (x, y).  False when it
    does not converge (parallel gradients)."""
    m = P[0].shape[1]
    ga = np.empty(2)
    gb = np.empty(2)
    kv = np.empty(m + 6)
    kg = np.empty((m + 6, 2))
    tol = STEP_TOL * sc[3]
    for it in range(40):
        fa = evaluate(P, sc, ta, x, y, pa, True, ga, kv, kg)
        if comp >= 0:
            fb = kv[comp]
            gb[0] = kg[comp, 0]
            gb[1] = kg[comp, 1]
        else:
            fb = evaluate(P, sc, tb, x, y, pb, True, gb, kv, kg)
        det = ga[0] * gb[1] - ga[1] * gb[0]
        scale = math.sqrt((ga[0] * ga[0] + ga[1] * ga[1]) * (gb[0] * gb[0] + gb[1] * gb[1]))
        if not np.isfinite(fa) or not np.isfinite(fb) or not (abs(det) > 1e-14 * scale):
            return False
        dx = -(fa * gb[1] - fb * ga[1]) / det
        dy = -(ga[0] * fb - gb[0] * fa) / det
        x += dx
        y += dy
        step = math.sqrt(dx * dx + dy * dy)
        if step <= tol or (abs(fa) <= sc[5] and abs(fb) <= sc[5] * (1.0 if comp < 0 else 1e-3)):
            res[0] = x
            res[1] = y
            return True
    return False


@njit(cache=True, nogil=True)
def corner(P, sc, ta, pa, tb, px, py, qx, qy, pb, res):
    """The corner of the piece (ta, pa) and the term tb between p (tb >= 0) and q (tb < 0):
    res = (x, y); pb (m + 6,) int8 gets tb's signs there.  Returns False when Newton fails."""
    m = P[0].shape[1]
    kv = np.empty(m + 6)
    g = np.empty(2)
    kg = np.empty((m + 6, 2))
    for c in range(m + 6):
        pb[c] = 0
    _patterns(P, sc, tb, pb, qx, qy, pb, kv)
    fp = evaluate(P, sc, tb, px, py, pb, True, g, kv, kg)
    fq = evaluate(P, sc, tb, qx, qy, pb, True, g, kv, kg)
    lam = fp / (fp - fq) if fp != fq else 0.5
    lam = min(1.0, max(0.0, lam))
    x = px + lam * (qx - px)
    y = py + lam * (qy - py)
    act = np.empty(m + 6, dtype=np.int8)
    for rounds in range(4):
        if not _newton2(P, sc, ta, pa, tb, pb, -1, x, y, res):
            return False
        x, y = res[0], res[1]
        _patterns(P, sc, tb, pb, x, y, act, kv)
        same = True
        for c in range(m + 6):
            if act[c] != pb[c]:
                same = False
            pb[c] = act[c]
        if same:
            return True
    return False  # the other term's signs do not settle: a kink at the corner


@njit(cache=True, nogil=True)
def kink(P, sc, ta, pa, comp, px, py, qx, qy, res):
    """The point between p and q where the sign ``comp``
    of the piece (ta, pa) flips: res = (x, y)."""
    m = P[0].shape[1]
    kv = np.empty(m + 6)
    g = np.empty(2)
    kg = np.empty((m + 6, 2))
    evaluate(P, sc, ta, px, py, pa, True, g, kv, kg)
    fp = kv[comp]
    evaluate(P, sc, ta, qx, qy, pa, True, g, kv, kg)
    fq = kv[comp]
    lam = fp / (fp - fq) if fp != fq else 0.5
    lam = min(1.0, max(0.0, lam))
    return _newton2(P, sc, ta, pa, -1, pa, comp, px + lam * (qx - px), py + lam * (qy - py), res)


@njit(cache=True, nogil=True)
def root(P, sc, ax, ay, fa, bx, by, fb, tol, res):
    """The root of the least facet term on the segment a -> b (fa, fb of opposite signs):
    Illinois regula falsi to ``tol`` [m]; res = (x, y)."""
    K = P[2].shape[0]
    nf = P[0].shape[0] * K * 2
    buf = np.empty(nf + 4)
    lo, hi = 0.0, 1.0
    flo, fhi = fa, fb
    dx, dy = bx - ax, by - ay
    d = math.sqrt(dx * dx + dy * dy)
    side = 0
    for it in range(200):
        if (hi - lo) * d <= tol:
            break
        t = hi - fhi * (hi - lo) / (fhi - flo) if fhi != flo else 0.5 * (lo + hi)
        if not (lo < t < hi):
            t = 0.5 * (lo + hi)
        all_values(P, sc, ax + t * dx, ay + t * dy, buf)
        f = np.inf
        for s in range(nf):
            if buf[s] < f:
                f = buf[s]
        if f == 0.0:
            lo = hi = t
            break
        if (f > 0) == (fhi > 0):
            hi, fhi = t, f
            if side == 1:
                flo *= 0.5
            side = 1
        else:
            lo, flo = t, f
            if side == -1:
                fhi *= 0.5
            side = -1
    t = 0.5 * (lo + hi)
    res[0] = ax + t * dx
    res[1] = ay + t * dy


@njit(cache=True, nogil=True)
def crossings(ax, ay, bx, by, pts, start, stop):
    """How many segments of the closed polyline pts[start:stop] the segment a -> b crosses."""
    n = 0
    k = stop - start
    for i in range(k):
        px, py = pts[start + i, 0], pts[start + i, 1]
        j = start + (i + 1) % k
        qx, qy = pts[j, 0], pts[j, 1]
        d1 = (bx - ax) * (py - ay) - (by - ay) * (px - ax)
        d2 = (bx - ax) * (qy - ay) - (by - ay) * (qx - ax)
        if (d1 > 0) == (d2 > 0):
            continue
        d3 = (qx - px) * (ay - py) - (qy - py) * (ax - px)
        d4 = (qx - px) * (by - py) - (qy - py) * (bx - px)
        if (d3 > 0) != (d4 > 0):
            n += 1
    return n


@njit(cache=True, nogil=True)
def nearest(pts, offsets, x, y):
    """(distance, index of the nearest segment's first point) from (x, y) to the closed
    polylines pts[offsets[k]:offsets[k + 1]]."""
    best = np.inf
    arg = -1
    for k in range(offsets.shape[0] - 1):
        a, b = offsets[k], offsets[k + 1]
        n = b - a
        for i in range(n):
            px, py = pts[a + i, 0], pts[a + i, 1]
            j = a + (i + 1) % n
            dx, dy = pts[j, 0] - px, pts[j, 1] - py
            dd = dx * dx + dy * dy
            lam = ((x - px) * dx + (y - py) * dy) / dd if dd > 0 else 0.0
            lam = min(1.0, max(0.0, lam))
            ex, ey = px + lam * dx - x, py + lam * dy - y
            dist = math.sqrt(ex * ex + ey * ey)
            if dist < best:
                best = dist
                arg = a + i
    return best, arg


@njit(cache=True, nogil=True)
def winding(pts, offsets, xs, ys, out):
    """Winding numbers of the closed polylines around each point (xs, ys) into out."""
    for p in range(xs.shape[0]):
        x, y = xs[p], ys[p]
        w = 0
        for k in range(offsets.shape[0] - 1):
            a, b = offsets[k], offsets[k + 1]
            n = b - a
            for i in range(n):
                px, py = pts[a + i, 0], pts[a + i, 1]
                j = a + (i + 1) % n
                qx, qy = pts[j, 0], pts[j, 1]
                if py <= y:
                    if qy > y and (qx - px) * (y - py) - (x - px) * (qy - py) > 0:
                        w += 1
                elif qy <= y and (qx - px) * (y - py) - (x - px) * (qy - py) < 0:
                    w -= 1
        out[p] = w


@njit(cache=True, nogil=True)
def _min_norm(G, k, out):
    """The least-norm point of the convex hull of the k points G[:k] (2-D) into out:
    the best of the vertices and the edges' nearest points, 0 when the hull holds the origin."""
    best = np.inf
    for i in range(k):
        n = G[i, 0] * G[i, 0] + G[i, 1] * G[i, 1]
        if n < best:
            best = n
            out[0], out[1] = G[i, 0], G[i, 1]
        for j in range(i + 1, k):
            ex, ey = G[i, 0] - G[j, 0], G[i, 1] - G[j, 1]
            ee = ex * ex + ey * ey
            if ee == 0.0:
                continue
            lam = -(G[j, 0] * ex + G[j, 1] * ey) / ee
            if 0.0 < lam < 1.0:
                px, py = G[j, 0] + lam * ex, G[j, 1] + lam * ey
                n = px * px + py * py
                if n < best:
                    best = n
                    out[0], out[1] = px, py
    # the origin inside a triangle of the points: a maximum of the least term
    for i in range(k):
        for j in range(i + 1, k):
            for l in range(j + 1, k):
                d1 = G[i, 0] * G[j, 1] - G[i, 1] * G[j, 0]
                d2 = G[j, 0] * G[l, 1] - G[j, 1] * G[l, 0]
                d3 = G[l, 0] * G[i, 1] - G[l, 1] * G[i, 0]
                if (d1 > 0 and d2 > 0 and d3 > 0) or (d1 < 0 and d2 < 0 and d3 < 0):
                    out[0], out[1] = 0.0, 0.0
                    return


@njit(cache=True, nogil=True)
def ascend(P, sc, x, y, h, iterations, res):
    """Steepest ascent of the least term from (x, y), first step h [m]: along the least-norm
    point of the convex hull of the gradients of the terms within one step's change of the
    least (the steepest ascent of their minimum), with a step that grows on success and
    halves on failure.  res = (x, y, value).  Returns True as soon as the value is positive."""
    m = P[0].shape[1]
    K = P[2].shape[0]
    nf = P[0].shape[0] * K * 2
    vals = np.empty(nf + 4)
    g = np.empty(2)
    G = np.empty((6, 2))
    d = np.empty(2)
    kv = np.empty(m + 6)
    kg = np.empty((m + 6, 2))
    pat = np.zeros(m + 6, dtype=np.int8)
    order = np.empty(6, dtype=np.int64)
    all_values(P, sc, x, y, vals)
    s = np.inf
    for t in range(nf + 4):
        if vals[t] < s:
            s = vals[t]
    for it in range(iterations):
        if s > 0.0 or h < 1e-9 * sc[3]:
            break
        # the six least terms
        k = 0
        for t in range(nf + 4):
            if not np.isfinite(vals[t]):
                continue
            if k < 6:
                order[k] = t
                k += 1
            else:
                worst = 0
                for i in range(1, 6):
                    if vals[order[i]] > vals[order[worst]]:
                        worst = i
                if vals[t] < vals[order[worst]]:
                    order[worst] = t
        n1 = 0.0
        used = 0
        for i in range(k):
            t = order[i]
            for c in range(m + 6):
                pat[c] = 0
            evaluate(P, sc, t, x, y, pat, False, g, kv, kg)
            gn = math.sqrt(g[0] * g[0] + g[1] * g[1])
            if vals[t] == s:
                n1 = max(n1, gn)
            if vals[t] - s <= max(n1, gn) * h and np.isfinite(gn):
                G[used, 0], G[used, 1] = g[0], g[1]
                used += 1
        if used == 0:
            break
        _min_norm(G, used, d)
        n = math.sqrt(d[0] * d[0] + d[1] * d[1])
        if not (n > 0.0) or not np.isfinite(n):
            h *= 0.5  # a maximum of these terms within a step: look closer
            continue
        nx, ny = x + h * d[0] / n, y + h * d[1] / n
        all_values(P, sc, nx, ny, vals)
        snew = np.inf
        for t in range(nf + 4):
            if vals[t] < snew:
                snew = vals[t]
        if snew > s:
            x, y, s = nx, ny, snew
            h *= 1.5
        else:
            h *= 0.5
            all_values(P, sc, x, y, vals)
    res[0] = x
    res[1] = y
    res[2] = s
    return s > 0.0


@njit(cache=True, nogil=True)
def _cross_of(P, tid, x, y, N):
    """The unnormalised cross product N_S of the term's subset at (x, y) into N (6,)."""
    Cs, Bs, five = P[0], P[1], P[2]
    K = five.shape[0]
    m = Cs.shape[1]
    o = (tid // 2) // K
    S = five[(tid // 2) % K]
    W = np.empty((6, m))
    Wx = np.empty((6, m))
    Wy = np.empty((6, m))
    columns(Cs[o], Bs[o], x, y, W, Wx, Wy)
    M = np.empty((5, 5))
    return _cross5(W, S, N, M)


@njit(cache=True, nogil=True)
def dependent_point(P, sc, tid, x, y, res):
    """Gauss–Newton on N_S(x, y) = 0 (the term's five columns dependent) from (x, y), the
    Jacobian by central differences: res = (x, y, |N| there).  Returns False when |N| does
    not fall below 1e-9 of its start."""
    N = np.empty(6)
    Np = np.empty(6)
    Nm = np.empty(6)
    h = 1e-7 * sc[3]
    start = _cross_of(P, tid, x, y, N)
    for it in range(30):
        nrm = _cross_of(P, tid, x, y, N)
        J = np.empty((6, 2))
        _cross_of(P, tid, x + h, y, Np)
        _cross_of(P, tid, x - h, y, Nm)
        for k in range(6):
            J[k, 0] = (Np[k] - Nm[k]) / (2 * h)
        _cross_of(P, tid, x, y + h, Np)
        _cross_of(P, tid, x, y - h, Nm)
        for k in range(6):
            J[k, 1] = (Np[k] - Nm[k]) / (2 * h)
        a = b = c = r0 = r1 = 0.0
        for k in range(6):
            a += J[k, 0] * J[k, 0]
            b += J[k, 0] * J[k, 1]
            c += J[k, 1] * J[k, 1]
            r0 += J[k, 0] * N[k]
            r1 += J[k, 1] * N[k]
        det = a * c - b * b
        if not det > 0.0:
            break
        dx = -(c * r0 - b * r1) / det
        dy = -(a * r1 - b * r0) / det
        x += dx
        y += dy
        if math.sqrt(dx * dx + dy * dy) <= 1e-14 * sc[3]:
            break
    nrm = _cross_of(P, tid, x, y, N)
    res[0] = x
    res[1] = y
    res[2] = nrm
    return nrm <= 1e-9 * start


@njit(cache=True, nogil=True)
def volume_of(P, tid, x, y):
    """The 5-volume of the term's unit columns at (x, y) (0 where they are dependent); 1 for
    a side of the bounds."""
    Cs, Bs, five = P[0], P[1], P[2]
    K = five.shape[0]
    if tid >= Cs.shape[0] * K * 2:
        return 1.0
    m = Cs.shape[1]
    o = (tid // 2) // K
    S = five[(tid // 2) % K]
    W = np.empty((6, m))
    Wx = np.empty((6, m))
    Wy = np.empty((6, m))
    columns(Cs[o], Bs[o], x, y, W, Wx, Wy)
    M = np.empty((5, 5))
    N = np.empty(6)
    vol = _cross5(W, S, N, M)
    for c in range(5):
        s = 0.0
        for r in range(6):
            s += W[r, S[c]] * W[r, S[c]]
        vol /= math.sqrt(s)
    return vol
