"""Adaptive Romberg quadrature (Simpson's and Boole's rules with Richardson correction) of
A(z) and its moments over pieces of one type."""

from __future__ import annotations

import logging

import numpy as np

__all__ = ["simpson", "MAX_LEVEL", "MAX_EVALUATIONS"]

log = logging.getLogger(__name__)

#: Deepest bisection of a quadrature piece (2**-MAX_LEVEL of its height).
MAX_LEVEL = 30
#: The quadrature stops (with a warning) beyond this many nodes per piece set.
MAX_EVALUATIONS = 4000
#: A smooth segment is refined in place up to 2**MAX_DEPTH + 1 nodes (Boole's rule with
#: Richardson correction) before it is halved, when the caller names the cross-sections'
#: type (``kind``): fewer cross-sections than Simpson's rule alone (depth 2) for the same
#: tolerance.  Deeper rules do not pay: Romberg's high orders are used before their
#: asymptotic range, and their estimate can fall below the true error.
MAX_DEPTH = 3
#: The range of the ratio of the trapezoid's last two differences in which Romberg's
#: deepest column is trusted (:func:`_romberg`).
RATIO = (2.0, 128.0)
#: ... and only while the ratio before it is within this factor of it (the differences
#: shrink steadily): a ratio that jumps means the segment is not yet in the asymptotic
#: range, where the extrapolated estimate can be far below the error.
STEADY = 1.5
#: Boole's estimate |R[3][3] - R[3][2]| is that of the column before; it is taken times
#: this for R[3][3]'s own, a safety factor: the plain estimate can fall short of the error
#: by a few times on a segment of few nodes.
DEEP_SAFETY = 4.0
#: Boole's rule only on segments this many halvings below a whole piece: on a whole
#: piece of 9 nodes it is often still before its asymptotic range, where its estimate
#: falls short of the error.  From level 1 the study tolerance's cross-sections are those
#: of Simpson's alone.
MIN_LEVEL = 1
#: A halved smooth segment's estimate at depth d, divided by 2**(2d + 1) (how a rule of
#: that order shrinks on half the width) and by this margin, bounds its halves'
#: estimates from below: the two rules of a segment can cancel by accident (near a
#: vertex of A(z), say), and then the pair's difference says nothing of the error.
FLOOR = 2.0


def simpson(
    slicer,
    ids: list,
    pieces: list,
    tol: float,
    integrand,
    drive: int | None = None,
    kind=None,
    carry: list | None = None,
) -> tuple:
    """Adaptive Simpson and Boole with Richardson correction of a vector integrand over z pieces.

    Each piece [a, b] is mapped by ``z = a + (b - a)(1 - cos(π t))/2``, t in [0, 1],
    which smooths the square-root behaviour of A(z) at the ends of a piece (where a
    face appears or the workspace closes).  The cross-sections ``ids`` (orientation
    ids, -1 the set) of each new node are traced in one batch by ``slicer``, then
    ``integrand(z) -> (q,)`` reads them; its first ``drive`` components (default all) drive the
    refinement, the others (moments) are integrated on the same nodes.  A segment starts with 5
    nodes (Simpson's rule at two spacings, Richardson-corrected: :func:`_romberg`); one below
    a whole piece (``MIN_LEVEL``) that needs refining first takes the 4 nodes between
    them (Boole's rule at two spacings, error estimate ~h^6 where Simpson's is ~h^4,
    counted ``DEEP_SAFETY`` times), and is halved after that: the nodes are those of
    halving alone, the estimate sharper where A(z) is smooth.  Without
    ``kind`` nothing says where the integrand is smooth, and segments stay at Simpson's
    rule (a higher-order rule across a kink it does not know of overshoots).  A half's
    estimate is at least what its smooth parent's predicts for it (``FLOOR``).  ``kind(z)``,
    when given, is the cross-sections' combinatorial type: a segment whose nodes differ
    in it holds a kink of A'' (jumps of A or A' end pieces), where Richardson's
    extrapolation assumes a smoothness that is not there; such a segment counts twice the
    difference of its two finest Simpson values as its error, contributes the finer one,
    and is halved.  ``carry``, when given, holds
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
    depth = {s: 2 for s in segs}  # a segment's nodes: 2**depth + 1, evenly spaced in t
    deepest = MAX_DEPTH if kind is not None else 2  # Boole's rule only where smoothness is known

    def points(seg):
        a, b, ta, tb = seg
        n = 2 ** depth[seg]
        return [(a, b, ta + (tb - ta) * k / n) for k in range(n + 1)]

    need([k for s in segs for k in points(s)])

    def smooth(seg):
        if kind is None:
            return True
        kinds = [kind(zt(k, k[2])) for k in points(seg)]
        return all(k == kinds[0] for k in kinds[1:])

    # a smooth segment's estimates at each depth it took, and the floors they set its
    # halves: the error its rule predicts there (an estimate far below that is a
    # cancellation of the two rules, not accuracy)
    seen: dict = {}
    floor: dict = {}

    def estimate(seg):
        d, even = depth[seg], smooth(seg)
        value, err = _romberg([cache[k] for k in points(seg)], seg[3] - seg[2], even)
        if even:
            err = np.maximum(err, floor.get((seg, d), 0.0))
            seen.setdefault(seg, {})[d] = err
        return value, err

    while True:
        est = {s: estimate(s) for s in segs}
        total = sum(e[0] for e in est.values())
        err = sum(e[1] for e in est.values())
        q = drive if drive is not None else len(total)
        goal = tol * np.maximum(np.abs(total[:q]), 1e-300)
        if np.all(err[:q] <= goal):
            break
        if len(cache) > MAX_EVALUATIONS:
            log.warning(
                "volume quadrature stopped at %d nodes (estimated relative error %.2g > tol %.2g)",
                len(cache),
                float(np.max(err[:q] / np.maximum(np.abs(total[:q]), 1e-300))),
                tol,
            )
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
        # a smooth segment first takes the nodes between its own (one more Romberg order),
        # up to MAX_DEPTH; then it, or one where the type changes, is halved
        deeper = [s for s in refine if depth[s] < deepest and smooth(s) and level[s] >= MIN_LEVEL]
        halves = {
            s: ((*s[:3], 0.5 * (s[2] + s[3])), (*s[:2], 0.5 * (s[2] + s[3]), s[3]))
            for s in refine
            if s not in deeper
        }
        for s in deeper:
            depth[s] += 1
        for s, pair in halves.items():
            segs.remove(s)
            for h in pair:
                segs.append(h)
                level[h], depth[h] = level[s] + 1, max(2, depth[s] - 1)
                for d, e in (seen.get(s, {}) if smooth(s) else {}).items():
                    floor[(h, d)] = e / (FLOOR * 2 ** (2 * d + 1))
        need(
            [k for s in deeper for k in points(s)]
            + [k for pair in halves.values() for h in pair for k in points(h)]
        )
    if carry is not None:
        carry[:] = segs
    nodes = sorted({zt(k, k[2]) for k in cache})
    return total, err, nodes


def _romberg(f: list, h: float, smooth: bool) -> tuple:
    """The value and error estimate of the integral over width h of values f at 2**k + 1
    evenly spaced nodes (k >= 2), from their Romberg table R (R[j][0] the trapezoid of
    spacing h / 2**j, R[j][i] its i-th Richardson extrapolation).  Where the function is
    smooth: R[k][k] (Simpson's rule with Richardson correction for k = 2, Boole's with
    one for k = 3) and |R[k][k] - R[k][k - 1]|, the estimated error of R[k][k - 1]
    (times ``DEEP_SAFETY`` for k >= 3);
    across a kink, Simpson's R[k][1] and twice its difference from the coarser one.
    For k >= 3 the deepest column is taken only while the trapezoid's last two
    differences shrink as an error expansion in h² has them (by ``RATIO``: 4 where the
    h² term leads, 16 or 64 where it vanishes); otherwise (a trapezoid that converged
    at once, as on a trigonometric polynomial, or differences not yet regular) the
    column before, R[k][k - 1], with its own estimate."""
    k = len(f).bit_length() - 1
    R = []
    for j in range(k + 1):
        step = 2 ** (k - j)
        row = [h / 2**j * (sum(f[::step]) - 0.5 * (f[0] + f[-1]))]
        for i in range(1, j + 1):
            row.append(row[i - 1] + (row[i - 1] - R[j - 1][i - 1]) / (4**i - 1))
        R.append(row)
    if not smooth:
        return R[k][1], 2 * np.abs(R[k][1] - R[k - 1][1])
    value, err = R[k][k], np.abs(R[k][k] - R[k][k - 1])
    if k >= 3:
        with np.errstate(divide="ignore", invalid="ignore"):
            d = [R[j][0] - R[j - 1][0] for j in range(k - 2, k + 1)]  # the last three differences
            ratio, before = d[1] / d[2], d[0] / d[1]
            regular = (
                (ratio >= RATIO[0])
                & (ratio <= RATIO[1])
                & (np.abs(np.log(ratio / before)) <= np.log(STEADY))
            )
        value = np.where(regular, value, R[k][k - 1])
        err = np.where(regular, DEEP_SAFETY * err, np.abs(R[k][k - 1] - R[k][k - 2]))
    return value, err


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
