"""trace_slice: the exact boundary of a constant-orientation WCW cross-section.

The seed paper's five steps (GUIDE §4), in order: curves (:mod:`.curves`),
intersections (:mod:`.intersect`), arcs and their tests (:mod:`.arrangement`), loops
and area (:mod:`.loops`).
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass

import numpy as np

from ..errors import InputError, TracerError
from ..rotation import as_rotation, matrix_to_rpy
from . import poly
from .classify import sign_closure
from .arrangement import boundary_runs, prune_components, special_points, sweep
from .curves import Component, SliceFrame, components, curve_coefficients
from .loops import RESOLUTION, chain_loops, follow_runs, polish_vertices, vertex_ids

__all__ = ["trace_slice", "default_bounds", "Slice", "SliceLoop", "Arc", "Arrangement"]

log = logging.getLogger(__name__)

#: Generic sweep angles [rad], tried in turn until no line component is near vertical.
ANGLES = (0.4711, 0.2903, 0.6151, 0.1337, 0.7577)
#: A sweep angle is taken at once when every component's leading coefficient in v is at
#: least this fraction of its top-degree form (no vertical asymptote or line near the box).
VERTICAL_MARGIN = 1e-3
#: Loops with |area| below this (local units, bounds area ~4) are dropped as rounding slivers.
AREA_RESOLUTION = 1e-11
#: Default bounds margin, as a fraction of the largest extent of the anchors.
BOUNDS_MARGIN = 0.05


@dataclass(frozen=True)
class Arc:
    """A boundary arc: consecutive pieces of one component."""

    points: np.ndarray  # (k, 2) world [m], travel order (WCW on the left)
    combinations: tuple  # 6-sets (1-based cable numbers) whose curve carries the arc
    kind: str  # "line", "conic", "cubic" or "bound"

    @property
    def combination(self) -> tuple:
        """The first generating 6-set (1-based cable numbers)."""
        return self.combinations[0] if self.combinations else ()


@dataclass(frozen=True)
class SliceLoop:
    """A closed boundary loop: counter-clockwise outer boundary, or clockwise hole."""

    points: np.ndarray  # (k, 2) world [m], densified on the exact curves, closed (first != last)
    hole: bool
    area: float  # signed area [m^2] (negative for holes)
    arcs: tuple


@dataclass(frozen=True)
class Arrangement:
    """Everything the tracer built: curves, special points, classified arc pieces."""

    curves: tuple  # dicts: kind, combinations, coefficients (local)
    intersections: np.ndarray  # (n, 2) world [m]
    pieces: dict  # arrays over arc pieces: curve, slab, classification ("boundary", "inside", "outside")
    frame: SliceFrame
    zero_curves: int  # 6-sets whose determinant vanishes identically on the plane
    n_components: int  # distinct components before pruning (``curves`` holds those kept)
    fit_residual: float


@dataclass(frozen=True)
class Slice:
    """A traced cross-section of the constant-orientation WCW at height z."""

    z: float
    rotation: np.ndarray
    bounds: tuple  # (xmin, xmax, ymin, ymax) [m]
    area: float  # [m^2]
    loops: tuple
    touches_bounds: bool
    arrangement: Arrangement
    seconds: float
    dangling: int = 0  # boundary pieces that did not close into a loop (0 when consistent)

    @property
    def empty(self) -> bool:
        return not self.loops

    @property
    def n_components(self) -> int:
        return sum(not lp.hole for lp in self.loops)

    @property
    def n_holes(self) -> int:
        return sum(lp.hole for lp in self.loops)


def default_bounds(robot, rotation=None) -> tuple:
    """Bounds containing every cross-section at ``rotation``: xmin, xmax, ymin, ymax [m].

    A WCW position lies in the convex hull of the points ``A_i - R b_i`` (otherwise all
    cables pull into one open half-space), so their bounding box, grown by a margin,
    contains the cross-section.
    """
    R = as_rotation(rotation)
    a = robot.base - poly.matvec(robot.platform, R)
    lo, hi = a[:, :2].min(axis=0), a[:, :2].max(axis=0)
    pad = BOUNDS_MARGIN * max(float(np.max(hi - lo)), robot.length_scale)
    return (float(lo[0] - pad), float(hi[0] + pad), float(lo[1] - pad), float(hi[1] + pad))


def _vertical_score(curves) -> float:
    """Smallest |f_d(0, 1)| / max |f_d| over the components (f_d: the top-degree form).

    Near zero, a component has an asymptotic direction (or, for a line, a direction)
    close to the sweep's vertical: its branches run off to |v| >> 1 within the box.
    """
    score = 1.0
    for c in curves:
        d = c.degree
        top = np.array([c.C[d - j, j] for j in range(d + 1)])
        score = min(score, abs(top[d]) / np.abs(top).max())
    return score


def _bound_components(frame: SliceFrame, bounds) -> tuple[list, np.ndarray, np.ndarray]:
    xmin, xmax, ymin, ymax = bounds
    corners_w = np.array([[xmin, ymin], [xmax, ymin], [xmax, ymax], [xmin, ymax]])
    corners = frame.to_local(corners_w)
    comps = []
    for k in range(4):
        p, q = corners[k], corners[(k + 1) % 4]
        n = np.array([-(q - p)[1], (q - p)[0]])
        n /= np.hypot(*n)
        L = np.zeros((4, 4))
        L[0, 0], L[1, 0], L[0, 1] = -(n[0] * p[0] + n[1] * p[1]), n[0], n[1]
        comps.append(Component(C=poly.normalise(L), degree=1, sets=[], bound=True))
    return comps, corners, corners_w


def trace_slice(robot, z: float, rotation=None, bounds=None, *, prune: bool = False) -> Slice:
    """Trace the exact boundary of the COWCW cross-section at height ``z``.

    Parameters
    ----------
    robot : Robot
    z : float [m]
    rotation : array_like, shape (3, 3), optional
        Platform orientation (identity by default).
    bounds : (xmin, xmax, ymin, ymax) [m], optional
        Region traced; defaults to :func:`default_bounds`, which always contains the
        cross-section.  When the cross-section reaches the bounds, the result is its
        part inside them and ``touches_bounds`` is True.

    Returns
    -------
    Slice
    """
    t0 = time.perf_counter()
    R = as_rotation(rotation)
    if not np.isfinite(z):
        raise InputError(f"z must be finite, got {z}")
    if bounds is None:
        bounds = default_bounds(robot, R)
    bounds = tuple(float(b) for b in bounds)
    if len(bounds) != 4 or not all(np.isfinite(bounds)) or bounds[0] >= bounds[1] or bounds[2] >= bounds[3]:
        raise InputError(f"bounds must be finite (xmin, xmax, ymin, ymax) with xmin < xmax and ymin < ymax, got {bounds}")
    centre = np.array([(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2])
    scale = max(bounds[1] - bounds[0], bounds[3] - bounds[2]) / 2

    best = None
    for angle in ANGLES:
        frame = SliceFrame(centre=centre, scale=scale, angle=angle, z=float(z))
        sets, C, zero, residual, sign = curve_coefficients(robot, R, frame)
        curves = components(sets, C, zero)
        score = _vertical_score(curves)
        if best is None or score > best[0]:
            best = (score, frame, C, zero, residual, sign, curves)
        if score >= VERTICAL_MARGIN:
            break
    _, frame, C, zero, residual, sign, curves = best
    bound_comps, corners, corners_w = _bound_components(frame, bounds)
    comps = curves + bound_comps
    degrees = [poly.degree_in_v(c.C, 1e-12) for c in comps]
    n_components = len(curves)
    urange = (float(corners[:, 0].min()), float(corners[:, 0].max()))
    n_out = np.array([[-(corners[(k + 1) % 4] - corners[k])[1], (corners[(k + 1) % 4] - corners[k])[0]] for k in range(4)])
    off = np.einsum("kj,kj->k", n_out, corners)

    def inside_box(pts, pad):
        pts = np.asarray(pts).reshape(-1, 2)
        # corners are counter-clockwise: inside is n . p >= off with n the left normal
        return np.all(poly.matvec(pts, n_out) - off >= -pad * np.hypot(n_out[:, 0], n_out[:, 1]), axis=1)

    live = np.flatnonzero(sign != 0)

    def classify(pts):
        pts = np.asarray(pts, dtype=float).reshape(-1, 2)
        signs = np.zeros((len(pts), len(sets)), dtype=np.int8)
        if live.size:
            vals = np.einsum("sij,ni,nj->ns", C[live], poly.powers(pts[:, 0]), poly.powers(pts[:, 1]))
            signs[:, live] = np.sign(vals) * sign[live]
        return sign_closure(signs, robot.m)

    def arrange(keep):
        cs = [c for c, k in zip(comps, keep) if k]
        ds = [d for d, k in zip(degrees, keep) if k]
        points, owners, critical, strict = special_points(cs, ds, urange, inside_box)
        sw = sweep(cs, ds, points, owners, critical, corners[:, 0], inside_box, classify, strict)
        traces = follow_runs(boundary_runs(sw), cs, ds)
        bad = [t for t in traces if not (np.all(np.isfinite(t.points)) and np.isfinite(t.green))]
        if bad:
            raise TracerError(f"trace_slice: {len(bad)} non-finite boundary pieces for {robot.name!r} at "
                              f"rpy {np.round(matrix_to_rpy(R), 12).tolist()} deg, z = {z!r} m")
        loops_local, dangling = chain_loops(traces, vertex_ids(traces, sw.points, sw.point_slab, sw.point_owners))
        polish_vertices(loops_local, cs)
        return cs, sw, traces, loops_local, dangling

    everything = np.ones(len(comps), dtype=bool)
    if prune:
        # pass 1: uniform lines; pass 2: lines just beside every boundary vertex found,
        # where short arcs missed by pass 1 start; exhaustive if loops still do not close
        vrange = (float(corners[:, 1].min()), float(corners[:, 1].max()))
        keep = prune_components(comps, degrees, np.linspace(*urange, 66)[1:-1], inside_box, classify,
                                v=np.linspace(*vrange, 66)[1:-1])
        offsets = np.array([-1e-2, -1e-3, -1e-4, 1e-4, 1e-3, 1e-2])
        for _ in range(3):
            cs, sw, traces, loops_local, dangling = arrange(keep)
            ends = np.concatenate([t.points[[0, -1]] for t in traces]) if traces else np.zeros((0, 2))
            nu = (ends[:, :1] + (urange[1] - urange[0]) * offsets).ravel()
            nv = (ends[:, 1:] + (vrange[1] - vrange[0]) * offsets).ravel()
            more = keep | prune_components(comps, degrees, nu[(nu > urange[0]) & (nu < urange[1])], inside_box, classify,
                                           v=nv[(nv > vrange[0]) & (nv < vrange[1])])
            if np.array_equal(more, keep) and not dangling:
                break
            keep = more
        else:
            log.warning("trace_slice: pruning did not settle (z=%g); exhaustive arrangement", z)
            keep = everything
            cs, sw, traces, loops_local, dangling = arrange(keep)
    else:
        cs, sw, traces, loops_local, dangling = arrange(everything)
    comps, points = cs, sw.points
    if dangling:
        log.warning("trace_slice: %d boundary pieces did not close into loops (z=%g)", dangling, z)

    area2 = scale * scale
    # loops below the area resolution (slivers left by rounding where curves are nearly
    # degenerate, ~1e-13 of the bounds) are not part of the answer
    loops_local = [lp for lp in loops_local if abs(lp.green) > AREA_RESOLUTION]
    loops = []
    for lp in loops_local:
        arcs = _arcs(lp.traces, comps, frame)
        pts = np.concatenate([t.points[:-1] for t in lp.traces])
        signed = lp.green * area2
        loops.append(SliceLoop(points=frame.to_world(pts), hole=signed < 0, area=signed, arcs=tuple(arcs)))
    area = max(0.0, float(sum(lp.area for lp in loops)))
    touches = any(comps[t.comp].bound for t in traces)

    arrangement = Arrangement(
        curves=tuple({"kind": c.kind, "combinations": tuple(tuple(i + 1 for i in S) for S in c.sets), "coefficients": c.C}
                     for c in comps),
        intersections=frame.to_world(points) if len(points) else np.zeros((0, 2)),
        pieces={"curve": sw.comp, "slab": sw.slab, "classification": np.where(
            sw.below != sw.above, "boundary", np.where(sw.above, "inside", "outside"))},
        frame=frame,
        zero_curves=int(zero.sum()),
        n_components=n_components,
        fit_residual=float(residual.max()) if len(residual) else 0.0,
    )
    return Slice(z=float(z), rotation=R, bounds=bounds, area=area, loops=tuple(loops), touches_bounds=touches,
                 arrangement=arrangement, seconds=time.perf_counter() - t0, dangling=dangling)


def _arcs(traces, comps, frame) -> list:
    """Merge consecutive traces of one component into arcs (world coordinates), without
    arcs shorter than ``RESOLUTION``."""
    arcs = []  # (component, [polylines]) in travel order
    for t in traces:
        if arcs and arcs[-1][0] == t.comp:
            arcs[-1][1].append(t.points[1:])
        else:
            arcs.append((t.comp, [t.points]))
    arcs = [(c, np.concatenate(parts)) for c, parts in arcs]
    long = [(c, p) for c, p in arcs if np.sum(np.hypot(*np.diff(p, axis=0).T)) >= RESOLUTION]
    arcs = long if long else arcs
    merged = []
    for c, p in arcs:  # dropping a sliver can leave one component on both sides of it
        if merged and merged[-1][0] == c:
            merged[-1] = (c, np.vstack([merged[-1][1], p[1:]]))
        else:
            merged.append((c, p))
    if len(merged) > 1 and merged[0][0] == merged[-1][0]:  # the loop started inside an arc
        c, last = merged.pop()
        merged[0] = (c, np.vstack([last, merged[0][1][1:]]))
    return [Arc(points=frame.to_world(p), combinations=tuple(tuple(i + 1 for i in S) for S in comps[c].sets),
                kind=comps[c].kind) for c, p in merged]
