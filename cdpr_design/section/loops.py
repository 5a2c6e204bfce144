"""Step 5: follow the boundary arcs exactly, integrate, and chain them into loops.

Each boundary piece (a branch over one slab) is evaluated at quadrature nodes of the
substitution ``u = a + (b - a)(1 - cos θ)/2``, which clusters nodes at the ends and
removes the square-root behaviour of a branch at a vertical tangent.  The area is
Green's theorem ``A = -∮ v du`` along the exact arcs, each piece integrated with
Gauss–Legendre rules of two orders and bisected until they agree (adaptive).

Orientation: the WCW is on the left, so a piece with the WCW above runs towards +u
and one with the WCW below towards -u; outer boundaries come out counter-clockwise and
holes clockwise.  At a vertex shared by several loops the next piece is the first
one clockwise from the reversed incoming direction, which keeps touching loops apart.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import poly

__all__ = ["Trace", "follow_piece", "chain_loops"]

_GL = {n: np.polynomial.legendre.leggauss(n) for n in (12, 24)}
#: Absolute tolerance on each piece's integral (local units; area of the frame ~ 4).
PIECE_TOL = 1e-13
MAX_DEPTH = 40


@dataclass
class Trace:
    """A followed boundary piece: points from start to end (in travel direction)."""

    piece: object
    points: np.ndarray  # (k, 2) local, travel order
    green: float  # contribution to -∮ v du (local units)


def _nodes(a: float, b: float, n: int):
    x, w = _GL[n]
    theta = np.pi * (x + 1) / 2
    u = a + (b - a) * (1 - np.cos(theta)) / 2
    wu = w * (np.pi / 2) * (b - a) / 2 * np.sin(theta)
    return u, wu


def _track(C, d, rank, n_real, u, v_guess):
    """Branch values at abscissae u (ascending), given the value at the slab middle."""
    roots = poly.roots_in_v(C, u, d)
    real = np.isfinite(roots) & (np.abs(roots.imag) < 1e-7)
    vals = np.sort(np.where(real, roots.real, np.inf), axis=1)
    count = real.sum(axis=1)
    out = np.where(count == n_real, vals[:, min(rank, d - 1)], np.nan)
    bad = np.flatnonzero(~np.isfinite(out))
    if bad.size:
        # near a merging pair at a slab end: nearest root (real part) to the neighbour
        re = np.where(np.isfinite(roots), roots.real, np.inf)
        mid = len(u) // 2
        for k in sorted(bad, key=lambda k: abs(k - mid)):
            nb = k - 1 if k > mid else k + 1
            ref = out[nb] if 0 <= nb < len(u) and np.isfinite(out[nb]) else v_guess
            out[k] = re[k][np.argmin(np.abs(re[k] - ref))]
    return out


def _integrate(C, d, rank, n_real, a, b, v_mid, depth=0):
    u1, w1 = _nodes(a, b, 12)
    u2, w2 = _nodes(a, b, 24)
    v1 = _track(C, d, rank, n_real, u1, v_mid)
    v2 = _track(C, d, rank, n_real, u2, v_mid)
    i1, i2 = w1 @ v1, w2 @ v2
    if abs(i1 - i2) <= PIECE_TOL or depth >= MAX_DEPTH or b - a < 1e-13:
        return i2, u2, v2
    m = (a + b) / 2
    vm = _track(C, d, rank, n_real, np.array([m]), v_mid)[0]
    ia, ua, va = _integrate(C, d, rank, n_real, a, m, vm, depth + 1)
    ib, ub, vb = _integrate(C, d, rank, n_real, m, b, vm, depth + 1)
    return ia + ib, np.concatenate([ua, ub]), np.concatenate([va, vb])


def follow_piece(piece, comps, degrees, sweep) -> Trace:
    """Integrate and densify one boundary piece; returns it in travel order."""
    comp = comps[piece.comp]
    d = degrees[piece.comp]
    a, b = sweep.us[piece.slab], sweep.us[piece.slab + 1]
    mid = np.array([(a + b) / 2])
    roots = poly.roots_in_v(comp.C, mid, d)[0]
    real = np.isfinite(roots) & (np.abs(roots.imag) < 1e-7)
    n_real = int(real.sum())
    v_mid = np.sort(roots[real].real)[piece.rank]
    integral, u, v = _integrate(comp.C, d, piece.rank, n_real, a, b, v_mid)
    ends = _track(comp.C, d, piece.rank, n_real, np.array([a, b]), v_mid)
    # the ends are limits at special abscissae: take the nearest root to the end node
    for k, (ue, ref) in enumerate(((a, v[0]), (b, v[-1]))):
        r = poly.roots_in_v(comp.C, np.array([ue]), d)[0]
        r = r[np.isfinite(r)]
        if r.size:
            ends[k] = r.real[np.argmin(np.abs(r.real - ref))]
    pts = np.column_stack([np.concatenate([[a], u, [b]]), np.concatenate([ends[:1], v, ends[1:]])])
    pts = _snap(pts, sweep.points)
    if piece.above:  # WCW above: travel towards +u
        return Trace(piece, pts, -integral)
    return Trace(piece, pts[::-1], integral)


def _snap(pts, special, tol=1e-6):
    """Replace each end by the special point it converges to, when one is that near."""
    if len(special) == 0:
        return pts
    for k in (0, -1):
        d = np.hypot(special[:, 0] - pts[k, 0], special[:, 1] - pts[k, 1])
        j = int(np.argmin(d))
        if d[j] < tol:
            pts[k] = special[j]
    return pts


@dataclass
class Loop:
    """A closed boundary loop in local coordinates."""

    traces: list = field(default_factory=list)

    @property
    def green(self) -> float:
        return float(sum(t.green for t in self.traces))


def _cluster_ends(traces, tol=1e-7):
    """Vertex ids for each trace's start and end."""
    ends = np.array([[t.points[0], t.points[-1]] for t in traces]).reshape(-1, 2)
    order = np.lexsort((ends[:, 1], ends[:, 0]))
    ids = -np.ones(len(ends), dtype=int)
    reps: list[np.ndarray] = []
    for k in order:
        p = ends[k]
        for j in range(len(reps) - 1, max(-1, len(reps) - 12), -1):
            q = reps[j]
            if abs(p[0] - q[0]) <= tol and abs(p[1] - q[1]) <= tol:
                ids[k] = j
                break
        else:
            reps.append(p)
            ids[k] = len(reps) - 1
    return ids.reshape(-1, 2)


def _direction(pts, at_end: bool):
    """Unit tangent leaving the start (or reaching the end) of a polyline."""
    if at_end:
        d = pts[-1] - pts[max(0, len(pts) - 3)]
    else:
        d = pts[min(len(pts) - 1, 2)] - pts[0]
    n = np.hypot(*d)
    return d / n if n > 0 else d


def chain_loops(traces: list) -> tuple[list, int]:
    """Chain traces into closed loops; returns loops and the number of dangling traces."""
    if not traces:
        return [], 0
    ids = _cluster_ends(traces)
    out_by_vertex: dict[int, list[int]] = {}
    for k, (s, _) in enumerate(ids):
        out_by_vertex.setdefault(int(s), []).append(k)
    used = np.zeros(len(traces), dtype=bool)
    loops = []
    dangling = 0
    for start in range(len(traces)):
        if used[start]:
            continue
        loop = Loop()
        k = start
        while True:
            used[k] = True
            loop.traces.append(traces[k])
            end_v = int(ids[k, 1])
            if end_v == ids[start, 0] and len(loop.traces) > 0:
                cands = [c for c in out_by_vertex.get(end_v, []) if not used[c]]
                # close unless another unused piece leaves this vertex first clockwise
                if not cands:
                    break
            cands = [c for c in out_by_vertex.get(end_v, []) if not used[c]]
            if end_v == ids[start, 0]:
                cands.append(start)
            if not cands:
                dangling += 1
                break
            if len(cands) == 1:
                nxt = cands[0]
            else:
                r = -_direction(traces[k].points, at_end=True)
                ar = np.arctan2(r[1], r[0])
                best, nxt = np.inf, cands[0]
                for c in cands:
                    dv = _direction(traces[c].points, at_end=False)
                    cw = (ar - np.arctan2(dv[1], dv[0])) % (2 * np.pi)
                    if cw < 1e-12:
                        cw = 2 * np.pi
                    if cw < best:
                        best, nxt = cw, c
            if nxt == start:
                break
            k = nxt
        loops.append(loop)
    return loops, dangling
