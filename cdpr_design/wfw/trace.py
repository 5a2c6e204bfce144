"""Exact WFW cross-sections: the boundary traced as arcs of the capacity margin's facet terms.

At a fixed orientation (or a finite set of them) and height, the capacity margin minus
the decision threshold is the least of finitely many facet terms (:mod:`.terms`); the
cross-section, within the bounds, is where every term (and the bounds' sides) is
positive.  Its boundary is made of **pieces**: one term with one sign pattern, a smooth
curve (square roots of cable lengths only).  They are found in four steps:

1. **Seeds.**  The margin on a grid of cell centres over the bounds; where two
   neighbouring centres disagree in sign the margin's root on the segment between them
   (regula falsi) is a boundary point.
2. **Loops.**  From a seed not on a loop already traced, the boundary is followed
   (:func:`.follow.follow`: predictor along the tangent, Newton corrector to ~1e-14 of
   the bounds) from event to event: a **corner**, where another term cuts the piece
   (the two pieces' functions solved by Newton on two equations), or a **kink**, where
   a sign of the pattern flips (``n · w_j = 0``, a cubic curve of the WCW, or
   ``n_k = 0``: the term goes on with another smooth function, solved the same way),
   until the loop returns to its seed.
3. **Cover.**  Cells are certified one-signed by the margin's Lipschitz bound
   (:func:`lipschitz`): the margin is ``min over unit n of h_Z(n) - h_C(n)`` where it
   is >= 0 and has its sign everywhere, ``h_Z(n) = n · W mid + sum_i |n · w_i| dt_i/2``
   and h_C independent of p, so it changes by at most ``sum_i (|mid_i| + dt_i/2) Lip(w_i)``
   times the distance, ``Lip(w_i) <= sqrt(1 + |R b_i / L|²) / min |l_i|`` over the cell.
   A cell whose centre's sign disagrees with the traced loops reveals a missed
   component or hole: it is seeded and traced.  Cells left undecided near the traced
   boundary (within two diagonals and twice the distance the margin's slope there
   explains) are left to the tracer; the others are refined down to ``FINEST`` or the
   budget and counted as unresolved.
4. **Area and moments** on the exact pieces (:mod:`.area`: Green's theorem,
   Gauss–Legendre on sub-pieces along their chords, adaptive).

The loops run counter-clockwise around the cross-section (holes clockwise): inside on
the left.  Each arc is one piece, labelled with its term: the orientation, the 5-subset
(1-based cables), the side ±, the vertex of the required box that touches the facet, and
the signs of ``n · w_j``.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass

import numpy as np
from numba import njit

from .area import GL10, GL20, piece_integrals
from .capacity import _five
from .follow import (
    CLOSED,
    CORNER,
    FAILED,
    KINK,
    TURNED,
    all_values,
    ascend,
    corner,
    crossings,
    dependent_point,
    evaluate,
    follow,
    kink,
    margins,
    nearest,
    project,
    root,
    volume_of,
    winding,
)
from .terms import basis_tables, complements, n_facets, wedge_tables
from .types import WfwArc, WfwLoop, WfwSlice

__all__ = [
    "Plane",
    "trace_loops",
    "trace_arcs",
    "lipschitz",
    "dense_geometry",
    "densified",
    "COVER_BUDGET",
    "FINEST",
    "CoverMemo",
]

log = logging.getLogger(__name__)

#: Cells per side of the seed grid (its longer side), which is the cover's first level.
GRID = 24
#: Largest step of the continuation, as a fraction of the bounds' size.
HMAX = 0.04
#: First step, as a fraction of the bounds' size.
H0 = 2e-3
#: Smallest step: below it the continuation gives up (a loop left open).
HMIN = 1e-11
#: Points per call of the continuation (then it is called again from the last one).
MAXPTS = 4096
#: Events (corners, kinks) per loop, at most.
MAX_EVENTS = 5000
#: An unsolved event's step longer than this fraction of the bounds' size is retried shorter
#: before the event is bisected along the piece.
SHORT_STEP = 1e-6
#: A loop does not start where its term's 5-volume is below this (next to a turning point).
START_VOLUME = 1e-6
#: Retries with a shorter step where an event is not solved.
MAX_RETRIES = 6
#: A loop longer than this many times the bounds' perimeter is given up (left open).
MAX_LENGTH = 20
#: A term below -EPS times the largest tension limit
#: is negative (rounding of the terms is ~1e-13 of it).
EPS = 1e-12
#: The terms' rounding, times the largest tension limit (Newton stops there).
NOISE = 1e-14
#: Local maxima of the seed grid climbed, at most.
CLIMBS = 8
#: Event code of a corner already placed (found while placing a kink).
SOLVED = 7
#: Climbs at most from the cells the cover's budget leaves undecided.
LEFT_CLIMBS = 16
#: Cells evaluated by the cover, at most (the first grid included).
COVER_BUDGET = 3000
#: Half-size (fraction of the bounds' size) below which a cell is not split: unresolved.
FINEST = 1e-4
#: Half-size (fraction of the bounds' size) from which a cell next to the traced boundary
#: is left to the tracer.
NEAR = 4e-3
#: Seeds within this fraction of the bounds' size of a traced loop, on its term, are on it.
ON_LOOP = 1e-3
#: Heights either side whose cover evaluations a cross-section of a volume looks up
#: (:class:`CoverMemo`).
MEMO_HEIGHTS = 3
#: Absolute area tolerance per unit of chord length (times the bounds' size).
AREA_TOL = 1e-15


@dataclass
class _Piece:
    tid: int
    pat: np.ndarray
    pts: np.ndarray
    tans: np.ndarray


class Plane:
    """The terms of one cross-section (numba context ``P``, scalars ``sc``; see :mod:`.follow`)."""

    def __init__(
        self,
        robot,
        z: float,
        Rs,
        t_min,
        t_max,
        centre,
        half,
        L: float,
        threshold: float,
        rank_tol: float,
        bounds,
    ):
        m = robot.m
        self.m, self.n_o, self.z = m, len(Rs), float(z)
        Cs = np.ascontiguousarray(
            np.stack([robot.base - robot.platform @ R.T - np.array([0.0, 0.0, z]) for R in Rs])
        )
        Bs = np.ascontiguousarray(np.stack([(robot.platform @ R.T) / L for R in Rs]))
        self.five = np.ascontiguousarray(_five(m).astype(np.int64))
        mid, spread = (t_min + t_max) / 2, (t_max - t_min) / 2
        self.bounds = tuple(float(b) for b in bounds)
        t2, t3, t4, t5 = wedge_tables(m)
        self.P = (
            Cs,
            Bs,
            self.five,
            np.ascontiguousarray(mid, dtype=float),
            np.ascontiguousarray(spread, dtype=float),
            np.ascontiguousarray(centre, dtype=float),
            np.ascontiguousarray(half, dtype=float),
            t2,
            t3,
            t4,
            t5,
            np.array(self.bounds),
            complements(m),
            basis_tables(m),
        )
        self.size = max(self.bounds[1] - self.bounds[0], self.bounds[3] - self.bounds[2])
        t_scale = float(max(np.max(t_max), 1e-300))
        self.sc = np.array(
            [threshold, rank_tol, t_scale / self.size, self.size, EPS * t_scale, NOISE * t_scale]
        )
        self.nf = n_facets(len(Rs), m)
        self.K = len(self.five)
        # the Lipschitz bound's weights (module docstring)
        self.weights = np.abs(mid) + spread  # (m,)
        self.lever = np.sqrt(1.0 + np.sum(Bs * Bs, axis=2))  # (n_o, m)
        self.anchors = Cs  # (n_o, m, 3): A_i - R b_i - (0, 0, z)
        self.rotations = np.stack([np.asarray(R, dtype=float) for R in Rs])  # (n_o, 3, 3)
        self.moment_scale = float(L)  # [m]

    def margin(self, xs, ys) -> tuple[np.ndarray, np.ndarray]:
        """Least facet term (margin - threshold [N]) and its id at each point."""
        xs = np.ascontiguousarray(xs, dtype=float).ravel()
        ys = np.ascontiguousarray(ys, dtype=float).ravel()
        out = np.empty(len(xs))
        which = np.empty(len(xs), dtype=np.int64)
        margins(self.P, self.sc, xs, ys, out, which)
        return out, which

    def dense_geometry(self, sl, tol: float | None = None):
        """:func:`dense_geometry` of ``sl``, a cross-section traced on these terms."""
        return dense_geometry(sl, tol)

    def describe(self, tid: int, pat: np.ndarray) -> dict:
        """The label fields of a term id and pattern."""
        if tid >= self.nf:
            return {"kind": "bound", "term": int(tid)}
        o, S, side = (tid // 2) // self.K, (tid // 2) % self.K, 1 if tid % 2 else -1
        m = self.m
        # the box vertex touching the facet of side sigma0: centre + sigma0 sign(n) h
        rho = tuple(int(side * v) for v in pat[m : m + 6])
        return {
            "kind": "facet",
            "orientation": int(o),
            "cables": tuple(int(c) + 1 for c in self.five[S]),
            "side": int(side),
            "vertex": rho,
            "signs": tuple(int(v) for v in pat[:m]),
            "term": int(tid),
        }


def lipschitz(plane: Plane, cx, cy, hx, hy, dz=0.0) -> np.ndarray:
    """Upper bound on the margin's Lipschitz constant [N/m] over each cell (centre, half-sizes)
    (module docstring), the largest over the orientations; with ``dz`` [m], over the cell
    at every height within dz of the plane's (the bound holds for displacements in 3-D)."""
    cx, cy, hx, hy = (np.atleast_1d(np.asarray(a, dtype=float)) for a in (cx, cy, hx, hy))
    n = cx.shape[0]
    dz = np.ascontiguousarray(np.broadcast_to(np.abs(np.asarray(dz, dtype=float)), (n,)))
    out = np.empty(n)
    _lipschitz(
        plane.anchors,
        np.ascontiguousarray(plane.weights * plane.lever),
        np.ascontiguousarray(cx),
        np.ascontiguousarray(np.broadcast_to(cy, (n,))),
        np.ascontiguousarray(np.broadcast_to(hx, (n,))),
        np.ascontiguousarray(np.broadcast_to(hy, (n,))),
        dz,
        out,
    )
    return out


@njit(cache=True, nogil=True)
def _lipschitz(A, wl, cx, cy, hx, hy, dz, out):
    """:func:`lipschitz` per cell into out: A (n_o, m, 3) the anchors' offsets, wl (n_o, m)
    the cables' weights times their levers."""
    n_o, m = wl.shape
    for k in range(cx.shape[0]):
        best = 0.0
        for o in range(n_o):
            s = 0.0
            for i in range(m):
                dx = max(abs(A[o, i, 0] - cx[k]) - hx[k], 0.0)
                dy = max(abs(A[o, i, 1] - cy[k]) - hy[k], 0.0)
                dh = max(abs(A[o, i, 2]) - dz[k], 0.0)
                least = math.sqrt(dx * dx + dy * dy + dh * dh)
                s += wl[o, i] / least if least > 0.0 else np.inf
            if s > best:
                best = s
        out[k] = best


def _start(plane: Plane, point):
    """(tid, pattern, x, y) of the active term at a boundary point, the point projected onto
    its zero; None when it cannot be."""
    x, y = float(point[0]), float(point[1])
    vals = np.empty(plane.nf + 4)
    all_values(plane.P, plane.sc, x, y, vals)
    order = np.argsort(vals)
    m = plane.m
    for tid in order[:4]:
        tid = int(tid)
        if not np.isfinite(vals[tid]):
            break
        pat = np.zeros(m + 6, dtype=np.int8)
        g, kv, kg = np.empty(2), np.empty(m + 6), np.empty((m + 6, 2))
        evaluate(plane.P, plane.sc, tid, x, y, pat, False, g, kv, kg)
        res = np.empty(4)
        if project(plane.P, plane.sc, tid, pat, x, y, res):
            all_values(plane.P, plane.sc, res[0], res[1], vals)
            # on the boundary (no term negative there), and not where the term's columns are
            # dependent (every curve of that subset passes there: the tangent is undefined)
            if (
                vals.min() >= -plane.sc[4]
                and volume_of(plane.P, tid, res[0], res[1]) > START_VOLUME
            ):
                return tid, pat, float(res[0]), float(res[1])
            all_values(plane.P, plane.sc, x, y, vals)
    return None


def _trace_loop(plane: Plane, tid: int, pat, x: float, y: float, hops=None) -> tuple[list, bool]:
    """Follow the boundary from (x, y) on (tid, pat) around its loop: (pieces, closed).
    ``hops`` (a one-element list) counts the hops across points where no step converged."""
    hops = [0] if hops is None else hops
    P, sc = plane.P, plane.sc
    size = plane.size
    m = plane.m
    h = H0 * size
    pieces: list[_Piece] = []
    sx, sy, stid = x, y, tid
    pat = pat.copy()
    pts = np.empty((MAXPTS, 2))
    tans = np.empty((MAXPTS, 2))
    ev = np.empty(8)
    res = np.empty(4)
    closable = 2
    cur_pts: list = []
    cur_tans: list = []
    g, kv, kg = np.empty(2), np.empty(m + 6), np.empty((m + 6, 2))

    def tangent(t, px, py, pp):
        evaluate(P, sc, t, px, py, pp, True, g, kv, kg)
        n = math.hypot(g[0], g[1])
        return np.array([g[1] / n, -g[0] / n])

    def close_piece(end):
        cur_pts.append(np.asarray(end, dtype=float)[None])
        cur_tans.append(tangent(tid, end[0], end[1], pat)[None])
        pieces.append(_Piece(tid, pat.copy(), np.concatenate(cur_pts), np.concatenate(cur_tans)))
        cur_pts.clear()
        cur_tans.clear()

    def unclosed(why, at):
        log.debug("WFW trace: %s at %s", why, at)
        return pieces + [
            _Piece(tid, pat.copy(), np.concatenate(cur_pts), np.concatenate(cur_tans))
        ], False

    retries = 0

    def retry(p, q) -> bool:
        """Go on from p with a shorter step (an event the long step bracketed was not solved)."""
        nonlocal cx, cy, h, retries
        retries += 1
        d = math.hypot(q[0] - p[0], q[1] - p[1])
        if retries > MAX_RETRIES or d < 1e-9 * size:
            return False
        h = max(0.125 * d, 4 * HMIN * size)
        cx, cy = float(p[0]), float(p[1])
        cur_pts[-1], cur_tans[-1] = (
            cur_pts[-1][:-1],
            cur_tans[-1][:-1],
        )  # follow starts with p again
        return True

    cx, cy = x, y
    # the term of the piece before and their corner, when this piece starts at one
    came_from, corner_at = -1, (math.nan, math.nan)
    events: list = []  # (x, y, term before, term after, flipped sign) of each event, in order
    longest = (
        MAX_LENGTH * 2 * (plane.bounds[1] - plane.bounds[0] + plane.bounds[3] - plane.bounds[2])
    )
    length = 0.0
    for _ in range(MAX_EVENTS):
        n = follow(
            P,
            sc,
            tid,
            pat,
            cx,
            cy,
            h,
            HMIN * size,
            HMAX * size,
            sx,
            sy,
            stid,
            closable,
            pts,
            tans,
            ev,
        )
        code = int(ev[0])
        h = max(float(ev[6]), min(1e-6 * size, h))
        cur_pts.append(pts[:n].copy())
        cur_tans.append(tans[:n].copy())
        length += float(np.sum(np.hypot(*np.diff(pts[:n], axis=0).T))) if n > 1 else 0.0
        # the next call may close on its first step once the loop has left its seed (a seed on
        # a corner is passed again by the first step after it)
        closable = 1 if length > 1e-6 * size else 2
        if length > longest:
            log.debug("WFW trace: a loop longer than %g m", longest)
            return pieces + [
                _Piece(tid, pat.copy(), np.concatenate(cur_pts), np.concatenate(cur_tans))
            ], False
        if code == CLOSED:
            close_piece((sx, sy))
            return pieces, True
        p, q = (ev[2], ev[3]), (ev[4], ev[5])
        if code == KINK:
            comp = int(ev[1])
            ok = kink(P, sc, tid, pat, comp, p[0], p[1], q[0], q[1], res)
            if not ok or not _between(res, p, q, size):
                if math.hypot(q[0] - p[0], q[1] - p[1]) > SHORT_STEP * size and retry(p, q):
                    continue
                ok, pt = _kink_by_bisection(plane, tid, pat, comp, p, q)
                # a step this short that still does not place the kink: the kink at its start
                res[:2] = pt if ok else np.asarray(p, dtype=float)
            other = _cutting(plane, tid, -1, res[0], res[1])
            before = _cut_before(plane, tid, pat, -1, res) if other < 0 else None
            found = None if before is None else _first_cut(plane, tid, pat, p, before)
            if found is not None:
                # a third term through the kink, negative just before it, cut the piece first
                other, pt, pb = found
                res[:2] = pt
                code = SOLVED
            elif other < 0:
                close_piece(res[:2].copy())
                pat = pat.copy()
                pat[comp] = -pat[comp]
                cx, cy, came_from = float(res[0]), float(res[1]), -1
                again = _returned(events, (cx, cy, tid, tid, comp), size)
                if (
                    again is not None
                ):  # round the loop without passing its seed: close at this event
                    return pieces[again + 1 :], True
                events.append((cx, cy, tid, tid, comp))
                retries = 0
                continue
            else:
                code, q = (
                    CORNER,
                    (float(res[0]), float(res[1])),
                )  # another term cuts the piece before the kink
        if code == CORNER:
            other = int(ev[1]) if int(ev[0]) == CORNER else other
            pb = np.zeros(m + 6, dtype=np.int8)
            ok = corner(P, sc, tid, pat, other, p[0], p[1], q[0], q[1], pb, res)
            ok = (
                ok
                and _between(res, p, q, size)
                and _cutting(plane, tid, other, res[0], res[1]) < 0
                # not the corner this piece starts at: two curves crossing at a small angle
                # cross again nearby, and a first step past that second crossing brackets both
                and not (
                    other == came_from
                    and math.hypot(res[0] - corner_at[0], res[1] - corner_at[1]) <= 1e-9 * size
                )
            )
            # a third term through the corner, negative just before it, cut the piece first
            before = _cut_before(plane, tid, pat, other, res) if ok else None
            if before is not None:
                found = _first_cut(plane, tid, pat, p, before)
                if found is not None:
                    other, pt, pb = found
                    res[:2] = pt
            elif not ok:
                if math.hypot(q[0] - p[0], q[1] - p[1]) > SHORT_STEP * size and retry(p, q):
                    continue  # a shorter step brackets the first event alone
                found = _first_cut(plane, tid, pat, p, q)
                if found is None:
                    if retry(p, q):
                        continue
                    # next to a point where the terms are singular (a cable of length ~0): hop
                    code = FAILED
                else:
                    other, pt, pb = found
                    res[:2] = pt
        if code in (CORNER, SOLVED):
            close_piece(res[:2].copy())
            at = res[:2].copy()
            event = (float(at[0]), float(at[1]), tid, other, -1)
            # more terms through the corner, one negative just after it along other: which
            # one leaves the corner is read off a small circle about it
            out = (
                _leave(plane, at, tangent(tid, at[0], at[1], pat))
                if _third_term(plane, other, pb, tid, at, False)[0] >= 0
                else None
            )
            if out is not None:
                tid, pat, bx, by = out
                came_from, corner_at = -1, (math.nan, math.nan)
                cur_pts[:] = [at[None]]
                cur_tans[:] = [tangent(tid, bx, by, pat)[None]]
                cx, cy = bx, by
                event = (float(at[0]), float(at[1]), event[2], tid, -1)
            else:
                came_from, corner_at, tid, pat = tid, (float(at[0]), float(at[1])), other, pb
                cx, cy = float(at[0]), float(at[1])
            again = _returned(events, event, size)
            if again is not None:
                return pieces[again + 1 :], True
            events.append(event)
        elif code == TURNED:  # the facet's normal turns over at a point d between p and q
            d = _turning_point(plane, tid, pat, p, q)
            out = None if d is None else _leave(plane, d, tangent(tid, p[0], p[1], pat))
            if out is None:
                if retry(p, q):
                    continue
                return unclosed("turning point not resolved", p)
            t_in = tangent(tid, p[0], p[1], pat)
            cur_pts.append(d[None])
            cur_tans.append(t_in[None])
            pieces.append(
                _Piece(tid, pat.copy(), np.concatenate(cur_pts), np.concatenate(cur_tans))
            )
            tid, pat, bx, by = out
            came_from = -1
            cur_pts[:] = [d[None]]
            cur_tans[:] = [tangent(tid, bx, by, pat)[None]]
            cx, cy = bx, by
            event = (float(d[0]), float(d[1]), -1, tid, -2)
            again = _returned(events, event, size)
            if again is not None:
                return pieces[again + 1 :], True
            events.append(event)
        elif code == 5:  # the buffer is full: go on from its last point
            cx, cy = float(pts[n - 1, 0]), float(pts[n - 1, 1])
            cur_pts[-1] = cur_pts[-1][:-1]
            cur_tans[-1] = cur_tans[-1][:-1]
        else:
            # no step converges (a cable shorter than the step nearby, or a point where the
            # terms are singular): hop across on a small circle about p to where the boundary
            # leaves it, and go on from there along the chord (counted in ``hops``)
            out = None
            for r in HOP_RADII:
                out = _leave(
                    plane, np.asarray(p, dtype=float), tangent(tid, p[0], p[1], pat), radius=r
                )
                if out is not None:
                    break
            if out is None:
                return unclosed("the continuation failed", p)
            hops[0] += 1
            close_piece(np.asarray(p, dtype=float))
            tid, pat, bx, by = out
            came_from = -1
            cur_pts[:] = [np.asarray(p, dtype=float)[None]]
            cur_tans[:] = [tangent(tid, bx, by, pat)[None]]
            cx, cy = bx, by
            event = (float(p[0]), float(p[1]), -2, tid, -3)
            again = _returned(events, event, size)
            if again is not None:
                return pieces[again + 1 :], True
            events.append(event)
        retries = 0
    return unclosed("too many events", (cx, cy))


def _turning_point(plane: Plane, tid: int, pat, p, q):
    """The point near the step p -> q where the term's five columns are dependent (its
    normal turns over there): bisection of the chord on the sign of the normal's largest
    component at p, then Gauss–Newton on N_S = 0.  None when not found near the step."""
    m = plane.m
    g, kv, kg = np.empty(2), np.empty(m + 6), np.empty((m + 6, 2))
    p, q = np.asarray(p, dtype=float), np.asarray(q, dtype=float)
    evaluate(plane.P, plane.sc, tid, p[0], p[1], pat, True, g, kv, kg)
    k = m + int(np.argmax(np.abs(kv[m:])))
    s0 = np.sign(kv[k])
    lo, hi = 0.0, 1.0
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        x = p + mid * (q - p)
        evaluate(plane.P, plane.sc, tid, x[0], x[1], pat, True, g, kv, kg)
        if np.isfinite(kv[k]) and np.sign(kv[k]) == s0:
            lo = mid
        else:
            hi = mid
    x = p + 0.5 * (lo + hi) * (q - p)
    res = np.empty(3)
    if not dependent_point(plane.P, plane.sc, tid, x[0], x[1], res):
        return None
    d = res[:2].copy()
    if np.hypot(*(d - x)) > 0.5 * np.hypot(*(q - p)) + 1e-9 * plane.size:
        return None
    return d


#: Radii (fractions of the bounds' size) of the circles on which a continuation that does
#: not converge hops to where the boundary leaves them, in turn.
HOP_RADII = (1e-7, 1e-6, 1e-5, 1e-4)
#: Radius (fraction of the bounds' size) of the circle about a turning point on which the
#: boundary leaving it is found, and the circle's samples.
TURN_RADIUS, TURN_SAMPLES = 1e-7, 720


def _leave(plane: Plane, d, t_in, radius: float = None):
    """Where the boundary leaves the point d at which a facet's normal turns over (every
    term of that subset passes through it: a corner of several of them, often the tip of a
    horn), arriving along t_in with the inside on its left: sweeping clockwise about d from
    the arriving arc, the first change from inside to outside on a small circle.
    Returns the start (tid, pattern, x, y) there, or None."""
    r = (TURN_RADIUS if radius is None else radius) * plane.size
    back = math.atan2(-t_in[1], -t_in[0])  # the arriving arc's direction from d
    th = back - (np.arange(1, TURN_SAMPLES + 1) / TURN_SAMPLES) * 2 * math.pi  # clockwise
    pts = np.asarray(d)[None] + r * np.column_stack([np.cos(th), np.sin(th)])
    f, _ = plane.margin(pts[:, 0], pts[:, 1])
    inside = f > 0
    k = np.flatnonzero(inside[:-1] & ~inside[1:])
    first = np.flatnonzero(inside)
    if not len(k) or not len(first) or k[0] < first[0]:
        return None
    i = int(k[0])
    res = np.empty(2)
    a, b = pts[i], pts[i + 1]
    root(plane.P, plane.sc, a[0], a[1], f[i], b[0], b[1], f[i + 1], 1e-15 * plane.size, res)
    return _start(plane, res.copy())


def _returned(events: list, event: tuple, size: float):
    """Index of an earlier event equal to ``event`` (the same point and terms), or None."""
    for k, e in enumerate(events):
        if e[2:] == event[2:] and math.hypot(e[0] - event[0], e[1] - event[1]) <= 1e-9 * size:
            return k
    return None


def _sagitta(pts, tans) -> np.ndarray:
    """Bound on each chord's distance from the curve (length times turn / 8, doubled)."""
    d = np.hypot(*np.diff(pts, axis=0).T)
    turn = np.arccos(np.clip(np.einsum("ij,ij->i", tans[:-1], tans[1:]), -1.0, 1.0))
    return d * turn / 4


def _cutting(plane: Plane, tid: int, other: int, x: float, y: float) -> int:
    """The most negative term at (x, y) other than tid and other, below -eps; -1 if none."""
    vals = np.empty(plane.nf + 4)
    all_values(plane.P, plane.sc, x, y, vals)
    vals[tid] = np.inf
    if other >= 0:
        vals[other] = np.inf
    k = int(np.argmin(vals))
    return k if vals[k] < -plane.sc[4] else -1


def _third_term(plane: Plane, tid: int, pat, other: int, c, backwards: bool):
    """(s, t): a term s other than tid and other that vanishes at the point c of the piece
    (tid, pat) too (within 1e-9 of the bounds' size times tid's slope) and is negative just
    before c along the piece (``backwards``) or just after it, -1 if none; and the piece's
    unit tangent t at c."""
    m = plane.m
    g, kv, kg = np.empty(2), np.empty(m + 6), np.empty((m + 6, 2))
    vals = np.empty(plane.nf + 4)
    all_values(plane.P, plane.sc, c[0], c[1], vals)
    evaluate(plane.P, plane.sc, tid, c[0], c[1], pat, True, g, kv, kg)
    slope = math.hypot(g[0], g[1])
    t = np.array([g[1], -g[0]]) / slope
    vals[tid] = np.inf
    if other >= 0:
        vals[other] = np.inf
    for s in np.flatnonzero(np.abs(vals) <= 1e-9 * plane.size * slope):
        ps = np.zeros(m + 6, dtype=np.int8)
        evaluate(plane.P, plane.sc, int(s), c[0], c[1], ps, False, g, kv, kg)
        rate = (g[0] * t[0] + g[1] * t[1]) / math.hypot(g[0], g[1])
        if (rate > 1e-6) if backwards else (rate < -1e-6):
            return int(s), t
    return -1, t


def _cut_before(plane: Plane, tid: int, pat, other: int, c):
    """A point of the piece (tid, pat) just before its corner c with other where a third
    term through c is negative (:func:`_third_term`: it cut the piece first), or None."""
    s, t_in = _third_term(plane, tid, pat, other, c, True)
    if s < 0:
        return None
    for back in (1e-9, 1e-8, 1e-7):
        pt = _on_piece(plane, tid, pat, c[:2], c[:2] - back * plane.size * t_in, 1.0)
        if pt is not None and _cutting(plane, tid, -1, pt[0], pt[1]) >= 0:
            return pt
    return None


def _between(res, p, q, size) -> bool:
    """Whether the solved event point lies near the step p -> q."""
    p, q, r = np.asarray(p), np.asarray(q), np.asarray(res[:2])
    d = q - p
    dd = float(d @ d)
    if dd <= (1e-13 * size) ** 2:
        return bool(np.hypot(*(r - p)) <= 1e-12 * size)
    lam = float((r - p) @ d) / dd
    off = abs(float(d[0] * (r - p)[1] - d[1] * (r - p)[0])) / math.sqrt(dd)
    slack = 1e-12 * size / math.sqrt(dd)
    return bool(-slack <= lam <= 1.0 + slack and off <= 0.3 * math.sqrt(dd) + 1e-12 * size)


def _on_piece(plane, tid, pat, a, b, lam):
    """The point of the piece (tid, pat) next to a + lam (b - a)."""
    res = np.empty(4)
    x = np.asarray(a) + lam * (np.asarray(b) - np.asarray(a))
    if project(plane.P, plane.sc, tid, pat, x[0], x[1], res):
        return res[:2].copy()
    return None


def _first_cut(plane: Plane, tid: int, pat, p, q):
    """The first point of the piece between p and q where another term turns negative
    (bisection on the least other term, the chord's points put on the piece): (the term,
    the point, its pattern there), or None."""
    m = plane.m
    g, kv, kg = np.empty(2), np.empty(m + 6), np.empty((m + 6, 2))
    vals = np.empty(plane.nf + 4)
    eps = plane.sc[4]

    def least(pt):
        all_values(plane.P, plane.sc, pt[0], pt[1], vals)
        vals[tid] = np.inf
        k = int(np.argmin(vals))
        return vals[k], k

    if least(np.asarray(p))[0] < -eps:
        return None
    lo, hi = 0.0, 1.0
    best, other = np.asarray(p, dtype=float), -1
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        pt = _on_piece(plane, tid, pat, p, q, mid)
        if pt is None:
            return None
        v, k = least(pt)
        if v >= -eps:
            lo, best = mid, pt
        else:
            hi, other = mid, k
        if (hi - lo) * np.hypot(*(np.asarray(q) - np.asarray(p))) < 1e-14 * plane.size:
            break
    if other < 0:
        return None
    pb = np.zeros(m + 6, dtype=np.int8)
    evaluate(plane.P, plane.sc, other, best[0], best[1], pb, False, g, kv, kg)
    return other, best, pb


def _corner_by_bisection(plane, tid, pat, other, p, q):
    """The corner by bisection along the piece (when Newton on the two pieces fails: they
    meet at a small angle): the last point where ``other`` is >= 0."""
    m = plane.m
    g, kv, kg = np.empty(2), np.empty(m + 6), np.empty((m + 6, 2))
    lo, hi = 0.0, 1.0
    best = np.asarray(p, dtype=float)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        pt = _on_piece(plane, tid, pat, p, q, mid)
        if pt is None:
            return False, None, None
        pb = np.zeros(m + 6, dtype=np.int8)
        f = evaluate(plane.P, plane.sc, other, pt[0], pt[1], pb, False, g, kv, kg)
        if f >= 0:
            lo, best = mid, pt
        else:
            hi = mid
        if (hi - lo) * np.hypot(*(np.asarray(q) - np.asarray(p))) < 1e-14 * plane.size:
            break
    pb = np.zeros(m + 6, dtype=np.int8)
    evaluate(plane.P, plane.sc, other, best[0], best[1], pb, False, g, kv, kg)
    return True, best, pb


def _kink_by_bisection(plane, tid, pat, comp, p, q):
    m = plane.m
    g, kv, kg = np.empty(2), np.empty(m + 6), np.empty((m + 6, 2))
    lo, hi = 0.0, 1.0
    best = np.asarray(p, dtype=float)
    evaluate(plane.P, plane.sc, tid, p[0], p[1], pat, True, g, kv, kg)
    s0 = np.sign(kv[comp])
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        pt = _on_piece(plane, tid, pat, p, q, mid)
        if pt is None:
            return False, None
        evaluate(plane.P, plane.sc, tid, pt[0], pt[1], pat, True, g, kv, kg)
        if np.sign(kv[comp]) == s0:
            lo, best = mid, pt
        else:
            hi = mid
        if (hi - lo) * np.hypot(*(np.asarray(q) - np.asarray(p))) < 1e-14 * plane.size:
            break
    return True, best


class _Traced:
    """The loops traced so far, as closed polylines for the seeds' and the cover's tests."""

    def __init__(self, plane: Plane):
        self.plane = plane
        self.loops: list = []  # (pieces, closed)
        self.pts = np.zeros((0, 2))
        self.tids = np.zeros(0, dtype=np.int64)
        self.pats: list = []
        self.offsets = np.zeros(1, dtype=np.int64)  # closed loops' polylines
        self.open_pts = np.zeros((0, 2))
        self.open_offsets = np.zeros(1, dtype=np.int64)  # unclosed loops' polylines (as if closed)

    def add(self, pieces: list, closed: bool) -> None:
        self.loops.append((pieces, closed))
        if not closed:
            self.open_pts = np.ascontiguousarray(
                np.vstack([self.open_pts] + [p.pts for p in pieces])
            )
            self.open_offsets = np.append(self.open_offsets, len(self.open_pts))
            return
        first = len(self.pats)
        self.pats += [p.pat for p in pieces]
        pts = np.concatenate([p.pts[:-1] for p in pieces])
        tids = np.concatenate([np.full(len(p.pts) - 1, p.tid) for p in pieces])
        which = np.concatenate([np.full(len(p.pts) - 1, first + k) for k, p in enumerate(pieces)])
        self.pts = np.ascontiguousarray(np.vstack([self.pts, pts]))
        self.tids = np.concatenate([self.tids, tids])
        self.sag = np.concatenate(
            [getattr(self, "sag", np.zeros(0))] + [_sagitta(p.pts, p.tans) for p in pieces]
        )
        self.which = np.concatenate([getattr(self, "which", np.zeros(0, dtype=np.int64)), which])
        self.offsets = np.append(self.offsets, len(self.pts))

    def repeats(self, pieces: list) -> bool:
        """Whether the closed loop of ``pieces`` is one traced already: every point of it
        within the chords of the traced loops (a seed that :meth:`on_loop` did not place on
        its loop, e.g. next to a corner, retraces it)."""
        if len(self.offsets) < 2:
            return False
        return all(self.within_chords(x, y) for p in pieces for x, y in p.pts)

    def explained(self, a, b) -> bool:
        """Whether the traced loops cross the segment a -> b an odd number of times."""
        n = 0
        for k in range(len(self.offsets) - 1):
            n += crossings(a[0], a[1], b[0], b[1], self.pts, self.offsets[k], self.offsets[k + 1])
        return n % 2 == 1

    def on_loop(self, x: float, y: float) -> bool:
        """Whether the boundary point (x, y) lies on a traced loop (on the curve of the
        nearest traced segment's piece, next to it)."""
        size = self.plane.size
        if (
            len(self.open_offsets) > 1
            and nearest(self.open_pts, self.open_offsets, x, y)[0] <= ON_LOOP * size
        ):
            return True
        if len(self.offsets) < 2:
            return False
        dist, i = nearest(self.pts, self.offsets, x, y)
        if dist <= 1e-7 * size:
            return True
        if dist > ON_LOOP * size:
            return False
        res = np.empty(4)
        tid, pat = int(self.tids[i]), self.pats[int(self.which[i])]
        if not project(self.plane.P, self.plane.sc, tid, pat, x, y, res):
            return False
        return bool(math.hypot(res[0] - x, res[1] - y) <= 1e-9 * size)

    def inside(self, xs, ys) -> np.ndarray:
        out = np.zeros(len(xs), dtype=np.int64)
        if len(self.offsets) > 1:
            winding(
                self.pts,
                self.offsets,
                np.ascontiguousarray(xs, dtype=float),
                np.ascontiguousarray(ys, dtype=float),
                out,
            )
        return out > 0

    def distance(self, x: float, y: float) -> float:
        d = nearest(self.pts, self.offsets, x, y)[0] if len(self.offsets) > 1 else np.inf
        if len(self.open_offsets) > 1:
            d = min(d, nearest(self.open_pts, self.open_offsets, x, y)[0])
        return d

    def within_chords(self, x: float, y: float) -> bool:
        """Whether (x, y) is as near to the traced polylines as their chords may be from the
        curves (where the polygons' inside test is not the loops')."""
        if len(self.offsets) < 2:
            return False
        d, i = nearest(self.pts, self.offsets, x, y)
        return bool(d <= 2.0 * self.sag[i] + 1e-9 * self.plane.size)


def trace_loops(
    plane: Plane, cover_budget: int = COVER_BUDGET, grid: int = GRID, probes=(), memo=None
) -> dict:
    """Seeds, loops and the cover of one cross-section (module docstring).

    ``probes``: (x, y, r) points [m] inside the components of a region known to hold the
    cross-section (the WCW's), each with its component's size r: a component of the
    cross-section smaller than the grid's cells is found by ascent from them.

    ``memo``: a :class:`CoverMemo` shared by the cross-sections of one volume.

    Returns a dict: ``loops`` ((pieces, closed) per loop), ``cover`` (figures: cells
    considered, evaluated (the others' values reused from the memo), certified,
    unresolved, missed and found), ``evaluations``.
    """
    b = plane.bounds
    wx, wy = b[1] - b[0], b[3] - b[2]
    nx = max(2, int(round(grid * wx / max(wx, wy))))
    ny = max(2, int(round(grid * wy / max(wx, wy))))
    hx, hy = wx / (2 * nx), wy / (2 * ny)
    xs = b[0] + hx * (2 * np.arange(nx) + 1)
    ys = b[2] + hy * (2 * np.arange(ny) + 1)
    X, Y = np.meshgrid(xs, ys)
    F, _ = plane.margin(X, Y)
    F = F.reshape(ny, nx)
    tol = 1e-13 * plane.size
    traced = _Traced(plane)
    res = np.empty(2)
    hops = [0]

    def trace_from(pt) -> bool:
        start = _start(plane, pt)
        if start is None:
            return False
        tid, pat, x, y = start
        if traced.on_loop(x, y):
            return False
        pieces, closed = _trace_loop(plane, tid, pat, x, y, hops)
        if not pieces or (closed and traced.repeats(pieces)):
            return False
        traced.add(pieces, closed)
        return True

    def segment(a, c, fa, fc) -> None:
        if (fa > 0) == (fc > 0) or traced.explained(a, c):
            return
        root(plane.P, plane.sc, a[0], a[1], fa, c[0], c[1], fc, tol, res)
        trace_from(res.copy())

    # the grid's edges whose ends differ in sign, in row order (each cell's edge to the right,
    # then the one above): only those can hold a seed
    pos = F > 0
    across = np.zeros((ny, nx), dtype=bool)
    up = np.zeros((ny, nx), dtype=bool)
    across[:, :-1] = pos[:, 1:] != pos[:, :-1]
    up[:-1, :] = pos[1:, :] != pos[:-1, :]
    for i, j in zip(*np.nonzero(across | up)):
        a = (X[i, j], Y[i, j])
        if across[i, j]:
            segment(a, (X[i, j + 1], Y[i, j + 1]), F[i, j], F[i, j + 1])
        if up[i, j]:
            segment(a, (X[i + 1, j], Y[i + 1, j]), F[i, j], F[i + 1, j])
    # the bounds' sides next to positive centres: the cross-section may reach them
    ring = [
        (i, j, (b[0] if j == 0 else b[1], Y[i, j])) for i in range(ny) for j in (0, nx - 1)
    ] + [(i, j, (X[i, j], b[2] if i == 0 else b[3])) for j in range(nx) for i in (0, ny - 1)]
    for i, j, side in ring:
        if F[i, j] > 0:
            f = float(plane.margin([side[0]], [side[1]])[0][0])
            if f > 0:
                if not traced.explained((X[i, j], Y[i, j]), side):
                    trace_from(np.array(side))
            else:
                segment((X[i, j], Y[i, j]), side, F[i, j], f)

    for px, py, r in probes:
        _probe(plane, traced, float(px), float(py), float(r), trace_from)
    # hills of the margin between the grid's centres: a component narrower than a cell shows as a
    # local maximum of the centres' values; climb it
    _climb(plane, traced, X, Y, F, hx, hy, trace_from)

    cover = _cover(
        plane,
        traced,
        (X.ravel(), Y.ravel(), np.full(X.size, hx), np.full(X.size, hy), F.ravel()),
        cover_budget - F.size,
        trace_from,
        memo,
    )
    cover["cells"] += F.size
    cover["evaluated"] += F.size
    cover["hops"] = hops[0]
    return {"loops": traced.loops, "cover": cover, "evaluations": cover["evaluated"]}


def _climb(plane: Plane, traced: _Traced, X, Y, F, hx: float, hy: float, trace_from) -> int:
    """Steepest ascent of the margin from the grid's local maxima that are negative, outside
    the traced loops and not certified negative (:func:`lipschitz`); where it turns positive,
    a component is traced from there.  Returns how many were found."""
    ny, nx = F.shape
    pad = np.pad(F, 1, constant_values=-np.inf)
    peak = np.ones_like(F, dtype=bool)
    for di in (-1, 0, 1):
        for dj in (-1, 0, 1):
            if di or dj:
                peak &= F >= pad[1 + di : 1 + di + ny, 1 + dj : 1 + dj + nx]
    idx = np.flatnonzero(peak.ravel() & (F.ravel() <= 0))
    if not len(idx):
        return 0
    xs, ys, fs = X.ravel()[idx], Y.ravel()[idx], F.ravel()[idx]
    L = lipschitz(plane, xs, ys, np.full(len(xs), 2 * hx), np.full(len(xs), 2 * hy))
    keep = fs > -L * 2 * math.hypot(hx, hy)
    return _ascend_from(
        plane, traced, xs[keep], ys[keep], fs[keep], 0.5 * min(hx, hy), trace_from, CLIMBS
    )


def _ascend_from(plane: Plane, traced: _Traced, xs, ys, fs, h: float, trace_from, limit: int):
    """Steepest ascent (first step h [m]) from the ``limit`` points (x, y) of margin fs <= 0
    nearest to positive that lie outside the traced loops; where the margin turns positive,
    a component is traced from the boundary there.  Returns how many were found."""
    out = ~traced.inside(xs, ys)
    found = 0
    res = np.empty(3)
    tol = 1e-13 * plane.size
    root_at = np.empty(2)
    for x, y, f in sorted(zip(xs[out], ys[out], fs[out]), key=lambda t: -t[2])[:limit]:
        if traced.inside(np.array([x]), np.array([y]))[0]:
            continue
        if (
            ascend(plane.P, plane.sc, x, y, h, 200, res)
            and not traced.inside(res[:1], res[1:2])[0]
        ):  # climbed into a component not traced yet
            root(plane.P, plane.sc, res[0], res[1], res[2], x, y, f, tol, root_at)
            if trace_from(root_at.copy()):
                found += 1
    return found


def _probe(plane: Plane, traced: _Traced, x: float, y: float, r: float, trace_from) -> bool:
    """From a point (x, y) of a component of size r [m] that holds part of the cross-section
    (a WCW component): steepest ascent to a positive margin outside the traced loops, and a
    loop traced from the boundary next to it.  Returns whether one was traced."""
    if traced.inside(np.array([x]), np.array([y]))[0]:
        return False
    f = float(plane.margin([x], [y])[0][0])
    if f <= 0:
        res = np.empty(3)
        if not ascend(plane.P, plane.sc, x, y, 0.25 * r, 200, res):
            return False
        x, y, f = float(res[0]), float(res[1]), float(res[2])
        if traced.inside(np.array([x]), np.array([y]))[0]:
            return False
    pt = _boundary_near(plane, x, y, f, r / 64)
    return pt is not None and trace_from(pt)


class CoverMemo:
    """The cover's evaluations at earlier heights of one volume (same robot, orientations,
    wrench set and bounds), reused at other heights through the margin's Lipschitz bound
    in 3-D (:func:`lipschitz` with ``dz``).

    A refined cell's centre value F_e at height z_e (the nearest of the
    :data:`MEMO_HEIGHTS` evaluated heights either side that holds it) stands for the cell
    at height z where it fixes the centre's sign (``|F_e| > L |z - z_e|``); the cell is
    certified there when ``|F_e| > L sqrt(r² + (z - z_e)²)`` (r its half-diagonal).
    Elsewhere the cell is evaluated again.  The cover considers the same cells either way
    (its budget counts them all); only its evaluations are fewer.
    """

    def __init__(self):
        self.key = None
        self.heights: dict = {}  # z -> (sorted cell keys (int64), F)
        self.reused = 0

    def check(self, plane: Plane, hx0: float, hy0: float) -> None:
        """Forget the evaluations unless they were made on the same terms, bounds and grid."""
        key = (plane.bounds, plane.P[0].shape, plane.sc[0], plane.sc[1], hx0, hy0)
        if key != self.key:
            self.key, self.heights = key, {}

    def _cells(self, cx, cy, hx) -> np.ndarray:
        """Integer keys of cells (level of refinement, column, row)."""
        b, hx0, hy0 = self.key[0], self.key[4], self.key[5]
        level = np.rint(np.log2(hx0 / hx)).astype(np.int64)
        sx, sy = hx0 / 2.0**level, hy0 / 2.0**level
        i = np.rint(((cx - b[0]) / sx - 1) / 2).astype(np.int64)
        j = np.rint(((cy - b[2]) / sy - 1) / 2).astype(np.int64)
        return (level << 42) | (i << 21) | j

    def values(self, plane: Plane, cx, cy, hx, hy) -> tuple[np.ndarray, np.ndarray]:
        """(F, dz) per cell: a reused value and its height offset, or a new one (dz 0)."""
        n = len(cx)
        keys = self._cells(cx, cy, hx)
        z = plane.z
        below = sorted((h for h in self.heights if h < z), reverse=True)[:MEMO_HEIGHTS]
        above = sorted(h for h in self.heights if h > z)[:MEMO_HEIGHTS]
        F = np.zeros(n)
        ze = np.full(n, np.nan)
        for h in sorted(below + above, key=lambda h: abs(h - z)):  # nearest first
            todo = np.flatnonzero(np.isnan(ze))
            if not len(todo):
                break
            stored, fs = self.heights[h]
            at = np.minimum(np.searchsorted(stored, keys[todo]), len(stored) - 1)
            hit = stored[at] == keys[todo]
            F[todo[hit]], ze[todo[hit]] = fs[at[hit]], h
        dz = np.where(np.isnan(ze), 0.0, z - np.nan_to_num(ze, nan=z))
        fresh = np.isnan(ze)
        k = np.flatnonzero(~fresh)
        if len(k):
            L = lipschitz(plane, cx[k], cy[k], hx[k], hy[k], dz[k])
            fresh[k[~(np.abs(F[k]) > L * np.abs(dz[k]))]] = True
        k = np.flatnonzero(fresh)
        if len(k):
            F[k] = plane.margin(cx[k], cy[k])[0]
            dz[k] = 0.0
            new_keys, new_f = keys[k], F[k]
            if z in self.heights:
                new_keys = np.concatenate([self.heights[z][0], new_keys])
                new_f = np.concatenate([self.heights[z][1], new_f])
            order = np.argsort(new_keys, kind="stable")
            self.heights[z] = (new_keys[order], new_f[order])
        self.reused += n - len(k)
        return F, dz


def _cover(plane: Plane, traced: _Traced, first, budget: int, trace_from, memo=None) -> dict:
    """Certify cells by the Lipschitz bound; trace from cells that disagree with the loops.
    ``memo``: a :class:`CoverMemo` (refined cells' values reused from other heights)."""
    cx, cy, hx, hy, F = first
    dz = np.zeros(len(cx))
    size = plane.size
    found = missed = certified = unresolved = spent = evaluated = 0
    certified_area = 0.0
    dropped = []  # (cx, cy, h, F) of the cells the budget left undecided
    if memo is not None and len(hx):
        memo.check(plane, float(hx[0]), float(hy[0]))
    while len(cx):
        L = lipschitz(plane, cx, cy, hx, hy, dz)
        r = np.hypot(hx, hy)
        reach = L * np.hypot(r, dz)  # how far F can be from the centre's value over the cell
        sure = np.abs(F) > reach
        inside = traced.inside(cx, cy)
        wrong = (F > 0) != inside
        # the centre's sign is exact: a disagreement is
        # a missed piece (or the polygon's chord error)
        if wrong.any():
            again = False
            for k in np.flatnonzero(wrong):
                if traced.within_chords(cx[k], cy[k]):
                    continue
                missed += 1
                pt = _boundary_near(plane, cx[k], cy[k], F[k], r[k])
                if pt is not None and trace_from(pt):
                    found += 1
                    again = True
            if again:
                inside = traced.inside(cx, cy)
        certified += int(np.sum(sure))
        certified_area += float(np.sum(4 * hx[sure] * hy[sure]))
        todo = ~sure
        if not todo.any():
            break
        small = np.maximum(hx, hy) <= NEAR * size
        for k in np.flatnonzero(todo & small):
            # within two diagonals of the traced boundary, or as near as the margin's value
            # explains with a slope of L / 50: left to the tracer
            if traced.distance(cx[k], cy[k]) <= 4 * r[k] + 100 * abs(F[k]) / L[k]:
                todo[k] = False
        finest = np.maximum(hx, hy) <= FINEST * size
        unresolved += int(np.sum(todo & finest))
        todo &= ~finest
        k = np.flatnonzero(todo)
        if 4 * len(k) > budget - spent:  # the most undecided first
            keep = max(0, (budget - spent) // 4)
            ratio = np.abs(F[k]) / reach[k]
            order = np.argsort(ratio, kind="stable")
            unresolved += len(k) - keep
            rest = k[order[keep:]]
            dropped.append((cx[rest], cy[rest], np.minimum(hx[rest], hy[rest]), F[rest]))
            k = k[order[:keep]]
        if not len(k):
            break
        hx2, hy2 = hx[k] / 2, hy[k] / 2
        ox = np.array([-1, 1, -1, 1])
        oy = np.array([-1, -1, 1, 1])
        cx = (cx[k][:, None] + ox * hx2[:, None]).ravel()
        cy = (cy[k][:, None] + oy * hy2[:, None]).ravel()
        hx = np.repeat(hx2, 4)
        hy = np.repeat(hy2, 4)
        if memo is None:
            F, _ = plane.margin(cx, cy)
            dz = np.zeros(len(cx))
            evaluated += len(cx)
        else:
            before = memo.reused
            F, dz = memo.values(plane, cx, cy, hx, hy)
            evaluated += len(cx) - (memo.reused - before)
        spent += len(cx)
    if dropped and traced.loops:
        # a component beside the traced ones, between the centres of cells the budget left
        # undecided: climb from the ones nearest to positive within eight half-sizes of them
        xs, ys, h, fs = (np.concatenate(a) for a in zip(*dropped))
        k = np.flatnonzero(fs <= 0)
        k = k[~traced.inside(xs[k], ys[k])]
        near = [
            i
            for i in k[np.argsort(-fs[k], kind="stable")][: 8 * LEFT_CLIMBS]
            if traced.distance(xs[i], ys[i]) <= 8 * h[i]
        ][:LEFT_CLIMBS]
        k = np.array(near, dtype=np.int64)
        found += _ascend_from(
            plane, traced, xs[k], ys[k], fs[k], 0.5 * float(h.min()), trace_from, LEFT_CLIMBS
        )
    total = (plane.bounds[1] - plane.bounds[0]) * (plane.bounds[3] - plane.bounds[2])
    return {
        "cells": spent,
        "evaluated": evaluated,
        "certified": certified,
        "certified_fraction": certified_area / total,
        "unresolved": unresolved,
        "missed": missed,
        "found": found,
    }


def _boundary_near(plane: Plane, x: float, y: float, f: float, r: float):
    """A boundary point near (x, y) (margin f there): the root along the first of the
    four axis directions, at growing distances, where the sign changes."""
    b = plane.bounds
    res = np.empty(2)
    for scale in (1, 2, 4, 8, 16, 64, 256):
        for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            px = min(max(x + dx * r * scale, b[0]), b[1])
            py = min(max(y + dy * r * scale, b[2]), b[3])
            g = float(plane.margin([px], [py])[0][0])
            if (g > 0) != (f > 0):
                root(plane.P, plane.sc, x, y, f, px, py, g, 1e-13 * plane.size, res)
                return res.copy()
        if f > 0:  # inside up to the bounds: the bounds' side
            for px, py in ((b[0], y), (b[1], y), (x, b[2]), (x, b[3])):
                if float(plane.margin([px], [py])[0][0]) > 0:
                    return np.array([px, py])
    return None


def integrate(plane: Plane, pieces: list, ref) -> tuple[np.ndarray, np.ndarray, int]:
    """(area, ∬ x, ∬ y) [m², m³] of a loop, their error estimates, and failed sub-pieces."""
    out = np.zeros(6)
    failed = 0
    tol = AREA_TOL * plane.size
    for p in pieces:
        if len(p.pts) < 2:
            continue
        failed += piece_integrals(
            plane.P,
            plane.sc,
            p.tid,
            p.pat,
            np.ascontiguousarray(p.pts),
            np.ascontiguousarray(p.tans),
            float(ref[0]),
            float(ref[1]),
            tol,
            GL10[0],
            GL10[1],
            GL20[0],
            GL20[1],
            out,
        )
    area, mx, my = out[:3]
    # moments about the origin: ∬ x = ∬ X + ref_x A
    moments = np.array([mx + ref[0] * area, my + ref[1] * area])
    return np.array([area, *moments]), out[3:], failed


def build_loops(plane: Plane, traced: list) -> tuple[list, int, float]:
    """WfwLoop per closed traced loop (area, moments, arcs); the unclosed loops' count; the
    summed area error estimate."""
    ref = (0.5 * (plane.bounds[0] + plane.bounds[1]), 0.5 * (plane.bounds[2] + plane.bounds[3]))
    out = []
    unclosed = 0
    err_total = 0.0
    for pieces, closed in traced:
        if not closed:
            unclosed += 1
            continue
        vals, err, failed = integrate(plane, pieces, ref)
        if failed:
            log.debug("WFW area: %d sub-pieces fell back to chords", failed)
        area = float(vals[0])
        if abs(area) <= 1e-13 * plane.size**2:
            continue
        err_total += float(err[0])
        arcs = _arcs(plane, pieces)
        pts = np.concatenate([p.pts[:-1] for p in pieces])
        out.append(
            WfwLoop(
                points=pts,
                hole=area < 0,
                area=area,
                moments=vals[1:],
                arcs=tuple(arcs),
                area_error=float(err[0]),
            )
        )
    return out, unclosed, err_total


def _arcs(plane: Plane, pieces: list) -> list:
    """One arc per piece; the seed's piece (split by the start point) joined back.  Pieces
    shorter than rounding are left out of the list (their points stay in the loop)."""
    items = [(p.tid, p.pat, p.pts) for p in pieces]
    if (
        len(items) > 1
        and items[0][0] == items[-1][0]
        and np.array_equal(items[0][1], items[-1][1])
    ):
        last = items.pop()
        items[0] = (last[0], last[1], np.vstack([last[2], items[0][2][1:]]))
    arcs = []
    for tid, pat, pts in items:
        if len(pts) < 2 or np.sum(np.hypot(*np.diff(pts, axis=0).T)) < 1e-12 * plane.size:
            continue
        arcs.append(WfwArc(points=pts, **plane.describe(tid, pat)))
    return arcs


def _geometry(loops):
    """Shapely geometry of the loops' polygons: outer loops minus holes [m]."""
    import shapely

    outer = [shapely.Polygon(lp.points) for lp in loops if not lp.hole and len(lp.points) >= 3]
    holes = [shapely.Polygon(lp.points) for lp in loops if lp.hole and len(lp.points) >= 3]
    fix = [p if p.is_valid else shapely.make_valid(p) for p in outer]
    geom = shapely.union_all(fix) if fix else shapely.Polygon()
    if holes:
        geom = geom.difference(
            shapely.union_all([h if h.is_valid else shapely.make_valid(h) for h in holes])
        )
    return geom


def _wcw_probes(wcw) -> list:
    """(x, y, r) [m] per component of the WCW cross-section ``wcw``: a point inside it and its
    size (the WFW lies in the WCW when the required set holds the origin)."""
    import shapely

    if wcw is None or wcw.empty:
        return []
    out = []
    for lp in wcw.loops:
        if lp.hole or len(lp.points) < 3:
            continue
        poly = shapely.Polygon(lp.points)
        poly = poly if poly.is_valid else shapely.make_valid(poly)
        if poly.is_empty or poly.area <= 0:
            continue
        p = poly.representative_point()
        x0, y0, x1, y1 = poly.bounds
        out.append((p.x, p.y, max(x1 - x0, y1 - y0)))
    return out


def trace_arcs(
    robot,
    z: float,
    Rs,
    params,
    bounds,
    *,
    seed: str,
    wcw=None,
    cover: int = COVER_BUDGET,
    t0=None,
    memo=None,
):
    """The exact WFW cross-section (module docstring) as a :class:`~.section.WfwSlice`.

    ``params`` = (t_min, t_max, centre, half, L, threshold, rank_tol) as for the rows.
    """
    t0 = time.perf_counter() if t0 is None else t0
    t_min, t_max, centre, half, L, threshold, rank_tol = params
    R = Rs[0] if len(Rs) == 1 else Rs
    b = tuple(float(v) for v in bounds)

    def result(loops, unclosed, err, cover_figures, evaluations):
        area = max(0.0, float(sum(lp.area for lp in loops)))
        pts = np.concatenate([lp.points for lp in loops]) if loops else np.zeros((0, 2))
        touches = any(a.kind == "bound" for lp in loops for a in lp.arcs)
        return WfwSlice(
            z=float(z),
            rotation=R,
            area=area,
            area_error=float(err),
            geometry=_geometry(loops),
            seed=seed,
            wcw=wcw,
            bounds=b,
            y_range=(float(pts[:, 1].min()), float(pts[:, 1].max())) if len(pts) else None,
            events=(),
            rows={},
            pieces=(),
            touches_bounds=touches,
            evaluations=int(evaluations),
            seconds=time.perf_counter() - t0,
            method="arcs",
            loops=tuple(loops),
            unclosed=int(unclosed),
            cover=cover_figures,
            context=plane,
        )

    plane = None
    if not (b[0] < b[1] and b[2] < b[3]):
        return result([], 0, 0.0, None, 0)
    plane = Plane(robot, z, Rs, t_min, t_max, centre, half, L, threshold, rank_tol, b)
    traced = trace_loops(
        plane,
        cover_budget=int(cover),
        probes=_wcw_probes(wcw) if seed == "wcw" else (),
        memo=memo,
    )
    loops, unclosed, err = build_loops(plane, traced["loops"])
    if unclosed:
        log.warning(
            "WFW cross-section: %d boundary loops did not close (%s, z=%g)",
            unclosed,
            robot.name,
            z,
        )
    return result(loops, unclosed, err, traced["cover"], traced["evaluations"])


def densified(plane: Plane, arc: WfwArc, tol: float) -> np.ndarray:
    """The arc's points with points of its exact curve added until every chord is within
    ``tol`` [m] of the curve (its sagitta estimated from the end tangents)."""
    pts = arc.points
    if arc.kind == "bound" or len(pts) < 2:
        return pts
    m = plane.m
    pat = np.array(list(arc.signs) + [arc.side * v for v in arc.vertex], dtype=np.int8)
    g, kv, kg = np.empty(2), np.empty(m + 6), np.empty((m + 6, 2))
    res = np.empty(4)

    def tangent(p):
        evaluate(plane.P, plane.sc, arc.term, p[0], p[1], pat, True, g, kv, kg)
        n = math.hypot(g[0], g[1])
        return np.array([g[1] / n, -g[0] / n])

    out = [pts[0]]
    for a, b in zip(pts[:-1], pts[1:]):
        ta, tb = tangent(a), tangent(b)
        d = float(np.hypot(*(b - a)))
        turn = math.acos(min(1.0, max(-1.0, float(ta @ tb))))
        k = max(1, int(math.ceil(math.sqrt(d * turn / 8 / tol)))) if d > 0 else 1
        for t in np.arange(1, k) / k:
            x = a + t * (b - a)
            out.append(
                res[:2].copy() if project(plane.P, plane.sc, arc.term, pat, x[0], x[1], res) else x
            )
        out.append(b)
    return np.array(out)


def dense_geometry(sl, tol: float | None = None):
    """Shapely geometry of an exact WFW cross-section with every chord within ``tol`` [m]
    (default 1e-9 of the bounds' size) of its curve."""
    import shapely

    plane = sl.context
    if plane is None or not sl.loops:
        return sl.geometry
    tol = 1e-9 * plane.size if tol is None else float(tol)
    rings = []
    for lp in sl.loops:
        pts = np.concatenate([densified(plane, a, tol)[:-1] for a in lp.arcs])
        rings.append((lp.hole, pts))
    outer = [shapely.Polygon(p) for h, p in rings if not h and len(p) >= 3]
    holes = [shapely.Polygon(p) for h, p in rings if h and len(p) >= 3]
    geom = (
        shapely.union_all([p if p.is_valid else shapely.make_valid(p) for p in outer])
        if outer
        else shapely.Polygon()
    )
    if holes:
        geom = geom.difference(
            shapely.union_all([p if p.is_valid else shapely.make_valid(p) for p in holes])
        )
    return geom
