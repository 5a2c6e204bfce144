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

__all__ = ["Trace", "Loop", "follow_pieces", "chain_loops"]

_GL = {n: np.polynomial.legendre.leggauss(n) for n in (12, 24)}
#: Absolute tolerance on each piece's integral (local units; the bounds' area is ~4).
PIECE_TOL = 1e-13
MAX_DEPTH = 40
#: An arc end nearer than this (local units) to a special point is that point.
SNAP_TOL = 1e-6


@dataclass
class Trace:
    """A followed boundary piece: points from start to end (in travel direction)."""

    comp: int
    points: np.ndarray  # (k, 2) local, travel order
    green: float  # contribution to -∮ v du (local units)


def _nodes(a, b, n: int):
    """Nodes (M, n) and weights of the cos-substituted Gauss–Legendre rule on [a, b]."""
    x, w = _GL[n]
    theta = np.pi * (x + 1) / 2
    half = ((b - a) / 2)[:, None]
    u = a[:, None] + half * (1 - np.cos(theta))
    wu = w * (np.pi / 2) * half * np.sin(theta)
    return u, wu


def _nearest_root(roots, ref):
    re = np.where(np.isfinite(roots), roots.real, np.inf)
    return np.take_along_axis(re, np.argmin(np.abs(re - ref[..., None]), axis=-1)[..., None], axis=-1)[..., 0]


def _track(Cp, d, rank, n_real, U, v_ref):
    """Branch values at abscissae U (N, K), ascending, of rank-th real roots of Cp (N, 4, 4).

    Where the number of real roots differs from the slab's (only next to a vertical
    tangent at a slab end, where two roots merge), the nearest root to the value at the
    nearest regular node is taken: both merging roots are then the same to rounding.
    """
    roots = poly.roots_from_coefficients(poly.coefficients_rows(Cp, U), d)  # (N, K, d)
    real = np.isfinite(roots) & (np.abs(roots.imag) < 1e-7)
    vals = np.sort(np.where(real, roots.real, np.inf), axis=-1)
    valid = real.sum(axis=-1) == n_real[:, None]
    out = np.take_along_axis(vals, np.minimum(rank, d - 1)[:, None, None].repeat(U.shape[1], 1), axis=-1)[..., 0]
    valid &= np.isfinite(out)
    if not valid.all():
        K = U.shape[1]
        idx = np.arange(K)
        left = np.maximum.accumulate(np.where(valid, idx, -1), axis=1)
        right = np.minimum.accumulate(np.where(valid, idx, K)[:, ::-1], axis=1)[:, ::-1]
        dl = np.where(left >= 0, idx - left, K + 1)
        dr = np.where(right < K, right - idx, K + 1)
        src = np.where(dl <= dr, left, right)
        has = (dl <= K) | (dr <= K)
        ref = np.where(has, np.take_along_axis(np.where(valid, out, 0.0), np.clip(src, 0, K - 1), axis=1), v_ref[:, None])
        near = _nearest_root(roots, ref)
        out = np.where(valid, out, near)
    return out


def follow_pieces(sweep, which, comps, degrees) -> list:
    """Integrate and densify the arc pieces ``which`` of a sweep; returns Traces."""
    which = np.asarray(which, dtype=int)
    Call = np.array([c.C for c in comps])
    deg = np.array(degrees)
    traces = [None] * len(which)
    for d in np.unique(deg[sweep.comp[which]]):
        sel = which[deg[sweep.comp[which]] == d]
        pos = np.flatnonzero(deg[sweep.comp[which]] == d)
        Cp = Call[sweep.comp[sel]]
        rank, n_real, v_mid = sweep.rank[sel], sweep.n_real[sel], sweep.v_mid[sel]
        integral = np.zeros(len(sel))
        nodes_u = [[] for _ in sel]
        nodes_v = [[] for _ in sel]
        pid = np.arange(len(sel))
        a, b = sweep.us[sweep.slab[sel]], sweep.us[sweep.slab[sel] + 1]
        depth = 0
        while len(pid):
            U1, W1 = _nodes(a, b, 12)
            U2, W2 = _nodes(a, b, 24)
            V1 = _track(Cp[pid], int(d), rank[pid], n_real[pid], U1, v_mid[pid])
            V2 = _track(Cp[pid], int(d), rank[pid], n_real[pid], U2, v_mid[pid])
            I1, I2 = np.sum(W1 * V1, axis=1), np.sum(W2 * V2, axis=1)
            done = (np.abs(I1 - I2) <= PIECE_TOL) | (depth >= MAX_DEPTH) | (b - a < 1e-13)
            np.add.at(integral, pid[done], I2[done])
            for k in np.flatnonzero(done):
                nodes_u[pid[k]].append(U2[k])
                nodes_v[pid[k]].append(V2[k])
            rest = ~done
            m = (a[rest] + b[rest]) / 2
            pid = np.concatenate([pid[rest], pid[rest]])
            a, b = np.concatenate([a[rest], m]), np.concatenate([m, b[rest]])
            depth += 1
        us = [np.concatenate(x) for x in nodes_u]
        vs = [np.concatenate(x) for x in nodes_v]
        order = [np.argsort(x) for x in us]
        us = [x[o] for x, o in zip(us, order)]
        vs = [x[o] for x, o in zip(vs, order)]
        # arc ends: limits at the special abscissae, the nearest root to the end node
        ua, ub = sweep.us[sweep.slab[sel]], sweep.us[sweep.slab[sel] + 1]
        ends_u = np.column_stack([ua, ub])
        ref = np.array([[x[0], x[-1]] for x in vs])
        roots = poly.roots_from_coefficients(poly.coefficients_rows(Cp, ends_u), int(d))
        ends_v = _nearest_root(roots, ref)
        for k in range(len(sel)):
            pts = np.column_stack([np.r_[ua[k], us[k], ub[k]], np.r_[ends_v[k, 0], vs[k], ends_v[k, 1]]])
            pts = _snap(pts, sweep.points)
            if sweep.above[sel[k]]:  # WCW above: travel towards +u
                traces[pos[k]] = Trace(int(sweep.comp[sel[k]]), pts, -integral[k])
            else:
                traces[pos[k]] = Trace(int(sweep.comp[sel[k]]), pts[::-1], integral[k])
    return traces


def _snap(pts, special, tol=SNAP_TOL):
    """Replace each end by the special point it converges to, when one is that near."""
    if len(special) == 0:
        return pts
    for k in (0, -1):
        dist = np.hypot(special[:, 0] - pts[k, 0], special[:, 1] - pts[k, 1])
        j = int(np.argmin(dist))
        if dist[j] < tol:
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
