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

import logging
from dataclasses import dataclass, field

import numpy as np

from ..gauss_legendre import gauss_legendre
from . import poly
from .intersect import newton_polish

log = logging.getLogger(__name__)

__all__ = [
    "Trace",
    "Loop",
    "follow_runs",
    "vertex_ids",
    "chain_loops",
    "polish_vertices",
    "RESOLUTION",
]

#: Lengths below this (local units, the bounds' half-size is 1) are below the tracer's
#: resolution.  Where three or more curves meet at one point (all 6-sets sharing a
#: degenerate 5-set pass through it, the rule on symmetric robots) or families of
#: curves nearly coincide (within 1e-9 m of a flat face) their pairwise intersections
#: agree to rounding only, ~1e-13 over the sine of the angle between two of them: an arc
#: shorter than this is not listed among a loop's arcs (its points stay in the loop), and
#: a loop whose last piece ends this close to its first piece's start closes there.
RESOLUTION = 1e-9


_GL = {n: gauss_legendre(n) for n in (12, 24)}
#: Tolerance on each piece's integral, per unit of its length in u (local units; the
#: bounds' area is ~4, so the area's relative accuracy is ~1e-13).
PIECE_TOL = 1e-13
MAX_DEPTH = 30
#: Bisection stops when this many sub-pieces are pending (noise-level errors near a
#: singular end must not double the work at every level).
MAX_PENDING = 20000
#: An arc end nearer than this (local units) to a special point is that point.
SNAP_TOL = 1e-5


@dataclass
class Trace:
    """A followed boundary piece: points from start to end (in travel direction).

    Attributes
    ----------
    comp : int
    points : np.ndarray
        (k, 2) local, travel order
    green : float
        Contribution to -∮ v du (local units)
    ends : tuple
        Slab-boundary index of the start and of the end
    moments : tuple
        Contributions to -∮ u v du and -∮ v²/2 du: the first moments ∬ u, ∬ v
    """

    comp: int
    points: np.ndarray  # (k, 2) local, travel order
    green: float  # contribution to -∮ v du (local units)
    ends: tuple = (-1, -1)  # slab-boundary index of the start and of the end
    moments: tuple = (
        0.0,
        0.0,
    )  # contributions to -∮ u v du and -∮ v²/2 du: the first moments ∬ u, ∬ v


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
    return np.take_along_axis(
        re, np.argmin(np.abs(re - ref[..., None]), axis=-1)[..., None], axis=-1
    )[..., 0]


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
    out = np.take_along_axis(
        vals, np.minimum(rank, d - 1)[:, None, None].repeat(U.shape[1], 1), axis=-1
    )[..., 0]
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
        ref = np.where(
            has,
            np.take_along_axis(np.where(valid, out, 0.0), np.clip(src, 0, K - 1), axis=1),
            v_ref[:, None],
        )
        near = _nearest_root(roots, ref)
        out = np.where(valid, out, near)
    return out


def _root_noise(Cp, U, V) -> np.ndarray:
    """Uncertainty of tracked roots v(u) (N, K) from the rounding of f's evaluation.

    f is known to ``e = 8 eps sum |c_ij u^i v^j|``; a simple root moves by e / |f_v|, a
    near-double one (two branches almost touching: near-degenerate curves) by
    sqrt(2 e / |f_vv|).  Adaptive quadrature stops refining a piece once its two rules
    agree to this noise: below it the curve itself is not determined by its coefficients.
    """
    PU, PV = poly.powers(U), poly.powers(V)
    e = 8 * np.finfo(float).eps * np.einsum("nij,nki,nkj->nk", np.abs(Cp), np.abs(PU), np.abs(PV))
    fv = np.abs(poly.evaluate_rows(poly.d_dv(Cp), U, V))
    fvv = np.abs(poly.evaluate_rows(poly.d_dv(poly.d_dv(Cp)), U, V))
    with np.errstate(divide="ignore", invalid="ignore"):
        simple = e / fv
        double = np.sqrt(2 * e / fvv)
    out = np.where(fv * fv > 2 * e * fvv, simple, double)
    return np.where(np.isfinite(out), out, 0.0)


def follow_runs(runs: dict, comps, degrees) -> list:
    """Integrate and densify boundary runs (see ``arrangement.boundary_runs``); Traces."""
    Call = np.array([c.C for c in comps])
    deg = np.array(degrees)[runs["comp"]]
    traces = [None] * len(deg)
    for d in np.unique(deg):
        pos = np.flatnonzero(deg == d)
        Cp = Call[runs["comp"][pos]]
        rank, n_real, v_ref = runs["rank"][pos], runs["n_real"][pos], runs["v_ref"][pos]
        integral = np.zeros(len(pos))
        moments = np.zeros((len(pos), 2))  # ∫ u v du and ∫ v²/2 du on the same nodes
        nodes_u = [[] for _ in pos]
        nodes_v = [[] for _ in pos]
        pid = np.arange(len(pos))
        a, b = runs["a"][pos].astype(float), runs["b"][pos].astype(float)
        depth = 0
        while len(pid):
            U1, W1 = _nodes(a, b, 12)
            U2, W2 = _nodes(a, b, 24)
            V1 = _track(Cp[pid], int(d), rank[pid], n_real[pid], U1, v_ref[pid])
            V2 = _track(Cp[pid], int(d), rank[pid], n_real[pid], U2, v_ref[pid])
            I1, I2 = np.sum(W1 * V1, axis=1), np.sum(W2 * V2, axis=1)
            noise = np.sum(np.abs(W2) * _root_noise(Cp[pid], U2, V2), axis=1)
            done = (
                (np.abs(I1 - I2) <= np.maximum(PIECE_TOL * np.maximum(b - a, 1e-2), 4 * noise))
                | (depth >= MAX_DEPTH)
                | (b - a < 1e-13)
            )
            if 2 * np.count_nonzero(~done) > MAX_PENDING:
                log.warning(
                    "%d arc pieces did not reach the quadrature tolerance by depth %d "
                    "(near-degenerate curves); their noise-level error is accepted",
                    np.count_nonzero(~done),
                    depth,
                )
                done[:] = True
            np.add.at(integral, pid[done], I2[done])
            np.add.at(
                moments,
                pid[done],
                np.column_stack([np.sum(W2 * U2 * V2, axis=1), np.sum(W2 * V2 * V2, axis=1) / 2])[
                    done
                ],
            )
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
        # arc ends: limits at special abscissae, the nearest root to the end node
        ends_u = np.column_stack([runs["a"][pos], runs["b"][pos]])
        ref = np.array([[x[0], x[-1]] for x in vs])
        roots = poly.roots_from_coefficients(poly.coefficients_rows(Cp, ends_u), int(d))
        ends_v = _nearest_root(roots, ref)
        ends = np.stack([ends_u, ends_v], axis=-1)
        for k in range(len(pos)):
            pts = np.concatenate([ends[k, :1], np.column_stack([us[k], vs[k]]), ends[k, 1:]])
            comp = int(runs["comp"][pos[k]])
            ka, kb = int(runs["ka"][pos[k]]), int(runs["kb"][pos[k]])
            if runs["above"][pos[k]]:  # WCW above: travel towards +u
                traces[pos[k]] = Trace(comp, pts, -integral[k], (ka, kb), tuple(-moments[k]))
            else:
                traces[pos[k]] = Trace(comp, pts[::-1], integral[k], (kb, ka), tuple(moments[k]))
    return traces


@dataclass
class Loop:
    """A closed boundary loop in local coordinates.

    Attributes
    ----------
    traces : list
    """

    traces: list = field(default_factory=list)

    @property
    def green(self) -> float:
        return float(sum(t.green for t in self.traces))

    @property
    def moments(self) -> np.ndarray:
        """The loop's first moments (∬ u, ∬ v) (local units), signed as :attr:`green`."""
        return np.sum([t.moments for t in self.traces], axis=0) if self.traces else np.zeros(2)


def vertex_ids(
    traces, points, point_slab, point_owners=None, tol=SNAP_TOL, gap=1e-8
) -> np.ndarray:
    """Vertex id of each trace's start and end, shape (n, 2); ends snapped in place.

    Ends lie on slab boundaries, so vertices are found one boundary at a time, in v:
    an end within ``tol`` of a special point on its boundary that its component passes
    through (``point_owners``; any point when not given) is that point (and takes its
    coordinates); the other ends are regular points where a branch crosses the
    boundary, clustered with the ends they coincide with (within ``gap``).
    """
    n = len(traces)
    ids = -np.ones((n, 2), dtype=int)
    ends = [
        (k, e, t.ends[e], t.points[0 if e == 0 else -1])
        for k, t in enumerate(traces)
        for e in (0, 1)
    ]
    by_slab: dict[int, list] = {}
    for item in ends:
        by_slab.setdefault(item[2], []).append(item)
    next_id = len(points)
    by_point_slab = np.argsort(point_slab, kind="stable")
    sorted_slab = np.asarray(point_slab)[by_point_slab]
    for slab, items in by_slab.items():
        sp = by_point_slab[
            np.searchsorted(sorted_slab, slab) : np.searchsorted(sorted_slab, slab, side="right")
        ]
        regular = []
        for k, e, _, p in items:
            own = (
                sp
                if point_owners is None
                else np.array([j for j in sp if traces[k].comp in point_owners[j]], dtype=int)
            )
            if own.size:
                dv = np.abs(points[own, 1] - p[1])
                j = int(np.argmin(dv))
                if dv[j] < tol:
                    ids[k, e] = own[j]
                    pt = traces[k].points
                    pt[0 if e == 0 else -1] = points[own[j]]
                    continue
            regular.append((p[1], k, e))
        regular.sort()
        last = None
        for v, k, e in regular:
            if last is None or v - last > gap:
                next_id += 1
            ids[k, e] = next_id
            last = v
    return _balance(traces, ids)


#: Largest gap in v (local units) that ``_balance`` closes; a wider one stays dangling.
BALANCE_TOL = 1e-3


def _balance(traces, ids) -> np.ndarray:
    """Join vertices left unbalanced by rounding: a loop cannot jump in v at a slab boundary.

    Where near-degenerate curves (a conic close to a line pair, a near tangency) make an
    arc end miss its special point by more than the snap tolerance, the vertex has more
    arriving than leaving traces (or the reverse).  On each slab boundary, such excess
    ends are joined to excess starts nearest in v, when nearer than ``BALANCE_TOL``,
    until they balance (a vertex two starts short takes two ends).
    """
    ids = ids.copy()
    n_in: dict[int, int] = {}
    n_out: dict[int, int] = {}
    for s, e in ids:
        n_out[int(s)] = n_out.get(int(s), 0) + 1
        n_in[int(e)] = n_in.get(int(e), 0) + 1
    verts = set(n_in) | set(n_out)
    excess = {v: n_in.get(v, 0) - n_out.get(v, 0) for v in verts}
    if not any(excess.values()):
        return ids
    where: dict[int, tuple[int, float]] = {}
    for k, t in enumerate(traces):
        where[int(ids[k, 0])] = (t.ends[0], float(t.points[0, 1]))
        where[int(ids[k, 1])] = (t.ends[1], float(t.points[-1, 1]))
    by_slab: dict[int, list] = {}
    for v, x in excess.items():
        if x:
            by_slab.setdefault(where[v][0], []).append(v)
    group = {v: v for v in verts}  # joined vertices: each points towards its group's name

    def name(v):
        while group[v] != v:
            v = group[v]
        return v

    for slab, vs in by_slab.items():
        for v in sorted((v for v in vs if excess[v] > 0), key=lambda v: where[v][1]):
            while excess[name(v)] > 0:  # a vertex may need several: two arrivals, one of -2
                g = name(v)
                outs = [w for w in vs if excess[name(w)] < 0]
                if not outs:
                    break
                w = min(outs, key=lambda w: abs(where[w][1] - where[v][1]))
                if abs(where[w][1] - where[v][1]) > BALANCE_TOL:
                    break
                gw = name(w)
                group[gw] = g
                excess[g] += excess[gw]
                excess[gw] = 0
    for k in range(len(ids)):
        ids[k] = name(int(ids[k, 0])), name(int(ids[k, 1]))
    return ids


def _direction(pts, at_end: bool):
    """Unit tangent leaving the start (or reaching the end) of a polyline."""
    if at_end:
        d = pts[-1] - pts[max(0, len(pts) - 3)]
    else:
        d = pts[min(len(pts) - 1, 2)] - pts[0]
    n = np.hypot(*d)
    return d / n if n > 0 else d


def chain_loops(traces: list, ids: np.ndarray) -> tuple[list, int]:
    """Chain traces into closed loops given their end vertex ids (n, 2).

    Returns the loops and the number of traces that did not close (0 when consistent).
    """
    if not traces:
        return [], 0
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
                # two vertices of one cluster kept apart (each well conditioned, yet
                # closer than the resolution) close the loop; anything else dangles
                gap = traces[k].points[-1] - traces[start].points[0]
                dangling += int(np.hypot(gap[0], gap[1]) > RESOLUTION)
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


#: A vertex is moved onto the exact intersection of its two arcs' curves when that lies
#: this close (local units) and both curves vanish there to rounding.
POLISH_REACH = 1e-4


def polish_vertices(loops: list, comps) -> None:
    """Put each loop vertex where two different components meet on their exact intersection.

    A vertex is the representative of a cluster of nearby intersections, which need not
    lie on both arcs that meet there (next to a flat face, families of nearly coincident
    curves cross the boundary a little apart).  Newton on the two arcs' own curves from
    the vertex gives their intersection; both ends move there (in place).  The area is
    unchanged to second order: arcs end on slab boundaries.
    """
    ends, F, G, through, H = [], [], [], [], []
    for lp in loops:
        n = len(lp.traces)
        closed = np.hypot(*(lp.traces[-1].points[-1] - lp.traces[0].points[0])) <= RESOLUTION
        for i, t in enumerate(
            lp.traces[: n if closed else n - 1]
        ):  # an open loop's ends are no vertex
            nxt = lp.traces[(i + 1) % n]
            if nxt.comp != t.comp:
                ends.append((t, nxt))
                F.append(comps[t.comp].C)
                G.append(comps[nxt.comp].C)
            else:  # one arc continuing through a snapped point
                through.append((t, nxt))
                H.append(comps[t.comp].C)
    if through:  # back onto its curve: Newton in v at the point's u
        start = np.array([t.points[-1] for t, _ in through])
        _onto_curves(np.array(H), start, through)
    if not ends:
        return
    start = np.array([t.points[-1] for t, _ in ends])
    pts, res = newton_polish(np.array(F), np.array(G), start, iters=12)
    moved = np.hypot(*(pts - start).T)
    ok = np.isfinite(moved) & (moved <= POLISH_REACH) & (res < 1e-13)
    # not past the far end of either arc (two curves at a small angle, whose intersection
    # is ill-conditioned, next to short arcs): that would leave a gap there
    ok &= np.array(
        [
            _within(t.points, p, at_end=True) and _within(nxt.points, p, at_end=False)
            for (t, nxt), p in zip(ends, pts)
        ],
        dtype=bool,
    )
    for (t, nxt), p, good in zip(ends, pts, ok):
        if good:
            t.points = _clip(t.points, p, at_end=True)
            nxt.points = _clip(nxt.points, p, at_end=False)


def _onto_curves(H: np.ndarray, start: np.ndarray, through: list) -> None:
    """Three Newton steps in v for f_n(u_n, .) = 0 from ``start`` (n, 2); each arc pair of
    ``through`` whose point moves at most POLISH_REACH gets the new point (in place)."""
    Hv = poly.d_dv(H)
    u, v = start[:, 0], start[:, 1].copy()
    for _ in range(3):
        fv = poly.evaluate_rows(Hv, u, v)
        step = poly.evaluate_rows(H, u, v) / np.where(fv != 0, fv, np.inf)
        v = v - step
    ok = np.isfinite(v) & (np.abs(v - start[:, 1]) <= POLISH_REACH)
    for (t, nxt), ui, vi, good in zip(through, u, v, ok):
        if good:
            t.points[-1] = (ui, vi)
            nxt.points[0] = t.points[-1]


def _within(pts: np.ndarray, p: np.ndarray, at_end: bool) -> bool:
    """Whether p lies, in u, short of the far end of a trace's polyline (its start when
    p replaces its end): :func:`_clip` keeps that end."""
    direction = np.sign(pts[-1, 0] - pts[0, 0])
    return (
        bool((p[0] - pts[0, 0]) * direction > 0)
        if at_end
        else bool((pts[-1, 0] - p[0]) * direction > 0)
    )


def _clip(pts: np.ndarray, p: np.ndarray, at_end: bool) -> np.ndarray:
    """A trace's polyline with its end (or start) moved to p and the nodes past p dropped
    (a trace is a graph over u: no spike where the exact vertex lies inside the slab)."""
    direction = np.sign(pts[-1, 0] - pts[0, 0])
    if at_end:
        keep = (p[0] - pts[:-1, 0]) * direction > 0
        return np.vstack([pts[:-1][keep], p])
    keep = (pts[1:, 0] - p[0]) * direction > 0
    return np.vstack([p, pts[1:][keep]])
