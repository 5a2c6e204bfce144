"""Adaptive Simpson quadrature of A(z) (and its moments) over pieces of one type."""

from __future__ import annotations

import logging

import numpy as np

__all__ = ["simpson", "MAX_LEVEL", "MAX_EVALUATIONS"]

log = logging.getLogger(__name__)

#: Deepest bisection of a quadrature piece (2**-MAX_LEVEL of its height).
MAX_LEVEL = 30
#: The quadrature stops (with a warning) beyond this many nodes per piece set.
MAX_EVALUATIONS = 4000


def simpson(slicer, ids: list, pieces: list, tol: float, integrand, drive: int | None = None, kind=None,
            carry: list | None = None) -> tuple:
    """Adaptive Simpson with Richardson correction of a vector integrand over z pieces.

    Each piece [a, b] is mapped by ``z = a + (b - a)(1 - cos(π t))/2``, t in [0, 1],
    which smooths the square-root behaviour of A(z) at the ends of a piece (where a
    face appears or the workspace closes).  The cross-sections ``ids`` (orientation
    ids, -1 the set) of each new node are traced in one batch by ``slicer``, then
    ``integrand(z) -> (q,)`` reads them; its first ``drive`` components (default all) drive the refinement, the
    others (moments) are integrated on the same nodes.  ``kind(z)``, when given, is the
    cross-sections' combinatorial type: a segment whose nodes differ in it holds a kink
    of A'' (jumps of A or A' end pieces), where Richardson's 1/15 assumes a smoothness
    that is not there; such a segment counts twice the difference of its two Simpson
    values as its error and contributes the finer value.  ``carry``, when given, holds
    the final segments ``(a, b, ta, tb)`` (t in [ta, tb] of the map of [a, b]) of an
    earlier call on other pieces: those lying inside one of the new pieces are kept with
    their nodes (a new bracket splits a piece: only the segments across it and the parts
    next to it are new), and the list is replaced by this call's final segments.
    Returns (integral (q,), error estimate (q,), z nodes).
    """
    def zt(seg, t):
        return _z(seg[0], seg[1], t)

    def jac(seg, t):
        a, b = seg[0], seg[1]
        return (b - a) * np.pi / 2 * np.sin(np.pi * t)

    cache: dict[tuple, np.ndarray] = {}  # (a, b, t) -> integrand times the map's Jacobian

    def need(keys):
        keys = [k for k in keys if k not in cache]
        zs = sorted({zt(k, k[2]) for k in keys})
        slicer.get([(j, z) for z in zs for j in ids])  # one batch
        for k in keys:
            cache[k] = integrand(zt(k, k[2])) * jac(k, k[2])

    segs = _start(pieces, carry or [])
    level = {s: max(0, round(-np.log2(s[3] - s[2]))) for s in segs}

    def points(seg):
        a, b, ta, tb = seg
        return [(a, b, ta + (tb - ta) * f) for f in (0.0, 0.25, 0.5, 0.75, 1.0)]

    need([k for s in segs for k in points(s)])

    def smooth(seg):
        if kind is None:
            return True
        kinds = [kind(zt(k, k[2])) for k in points(seg)]
        return all(k == kinds[0] for k in kinds[1:])

    def estimate(seg):
        f0, f1, f2, f3, f4 = (cache[k] for k in points(seg))
        h = seg[3] - seg[2]
        s1 = h / 6 * (f0 + 4 * f2 + f4)
        s2 = h / 12 * (f0 + 4 * f1 + 2 * f2 + 4 * f3 + f4)
        if smooth(seg):
            return s2 + (s2 - s1) / 15, np.abs(s2 - s1) / 15
        return s2, 2 * np.abs(s2 - s1)

    while True:
        est = {s: estimate(s) for s in segs}
        total = sum(e[0] for e in est.values())
        err = sum(e[1] for e in est.values())
        q = drive if drive is not None else len(total)
        goal = tol * np.maximum(np.abs(total[:q]), 1e-300)
        if np.all(err[:q] <= goal):
            break
        if len(cache) > MAX_EVALUATIONS:
            log.warning("volume quadrature stopped at %d nodes (estimated relative error %.2g > tol %.2g)",
                        len(cache), float(np.max(err[:q] / np.maximum(np.abs(total[:q]), 1e-300))), tol)
            break
        # refine the segments carrying the largest errors, until the rest fits the goal
        order = sorted(segs, key=lambda s: -float(np.max(est[s][1][:q] / goal)))
        refine, rest = [], err[:q].copy()
        for s in order:
            if np.all(rest <= 0.5 * goal):
                break
            if level[s] < MAX_LEVEL:
                refine.append(s)
            rest = rest - est[s][1][:q]
        if not refine:
            break
        halves = {s: ((*s[:3], 0.5 * (s[2] + s[3])), (*s[:2], 0.5 * (s[2] + s[3]), s[3])) for s in refine}
        need([k for pair in halves.values() for h in pair for k in points(h)])
        for s, pair in halves.items():
            segs.remove(s)
            for h in pair:
                segs.append(h)
                level[h] = level[s] + 1
    if carry is not None:
        carry[:] = segs
    nodes = sorted({zt(k, k[2]) for k in cache})
    return total, err, nodes


def _start(pieces: list, carried: list) -> list:
    """The first segments (a, b, ta, tb) of the pieces (a, b): the carried segments that lie
    inside a piece, and each piece's parts they leave uncovered, mapped whole (0, 1)."""
    spans = sorted(((_z(a, b, ta), _z(a, b, tb)), (a, b, ta, tb)) for a, b, ta, tb in carried)
    out = []
    for lo, hi in pieces:
        slack = 1e-12 * (hi - lo)
        at = lo
        for (u, v), s in spans:
            if u >= at - slack and v <= hi + slack:
                if u - at > slack:
                    out.append((at, u, 0.0, 1.0))
                out.append(s)
                at = v
        if hi - at > slack or at == lo:
            out.append((at, hi, 0.0, 1.0))
    return out


def _z(a: float, b: float, t: float) -> float:
    """The height [m] at t in [0, 1] of the map of the piece [a, b]."""
    return a + (b - a) * (1 - np.cos(np.pi * t)) / 2
