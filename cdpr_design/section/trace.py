"""trace_slice: the exact boundary of a constant-orientation WCW cross-section.

The seed paper's five steps, in order: the curves f_S = 0 of the 6-sets, on which the
boundary lies (:mod:`~cdpr_design.section.curves`); their intersections
(:mod:`~cdpr_design.section.intersect`,
:mod:`~cdpr_design.section.clusters`); the arcs between them and the test of each arc
(:mod:`.arrangement`); the loops the boundary arcs close into, and their area
(:mod:`.loops`).
"""

from __future__ import annotations

import itertools
import logging
import time
from dataclasses import replace

import numpy as np

from ..errors import InputError, TracerError
from ..rotation import as_rotation_stack, matrix_to_rpy
from . import poly
from .arrangement import boundary_runs, sweep
from .candidates import candidate_arrangement
from .classify import PointTest
from .clusters import special_points
from .curves import (
    EXACT_TOL,
    FACTOR_TOL,
    components,
    containing,
    curve_coefficients,
    few_components,
)
from .lines import Box
from .loops import RESOLUTION, chain_loops, follow_runs, polish_vertices, vertex_ids
from .types import Arc, Arrangement, Component, Slice, SliceFrame, SliceLoop

__all__ = [
    "trace_slice",
    "default_bounds",
    "default_prune",
    "Slice",
    "SliceLoop",
    "Arc",
    "Arrangement",
]

log = logging.getLogger(__name__)

#: Generic sweep angles [rad], tried in turn until no line component is near vertical.
ANGLES = (0.4711, 0.2903, 0.6151, 0.1337, 0.7577)
#: A sweep angle is taken at once when every component's leading coefficient in v is at
#: least this fraction of its top-degree form (no vertical asymptote or line near the box).
VERTICAL_MARGIN = 1e-3
#: Loops with |area| below this (local units, bounds area ~4) are dropped as rounding slivers.
AREA_RESOLUTION = 1e-11
#: Cable counts from which the evaluators trace from candidate curves by default: from 8
#: cables on, pruning the C(m, 6) curves to candidates costs less than arranging them
#: all; with 7 (seven curves) it costs more, so every curve is arranged.
PRUNE_FROM_M = 8
#: Default bounds margin, as a fraction of the largest extent of the anchors.
BOUNDS_MARGIN = 0.05
#: Margin of an orientation's own cross-section's box, as a fraction of its size, when
#: it bounds the set's.
OWN_PAD = 0.02
#: Bounds narrower than this fraction of their length are arranged with every curve.
#: The candidate lines (u or v constant, 1/65 of the box apart) find an arc they cross;
#: in a box thinner than their spacing each line crosses only a piece as short as its
#: width, and a curve that crosses the box from one long side to the other fits between
#: them (tests/test_trace.py traces such a window).  An own box is never made thinner.
MIN_ASPECT = 0.05
#: Candidate curves are arranged first in the box about the points the candidate lines
#: found inside, padded by this fraction of its size and this many local units (the
#: bounds' half-size is 1; the first lines are 1/65 of the bounds apart): their
#: intersections outside it are not swept.  When the traced loops reach one of its
#: sides that is not a side of the bounds, the curves are arranged in the whole bounds.
#: Not when it is more than this fraction of the bounds.  (A larger pad sweeps more
#: intersections for loops that seldom reach the box's sides.)
SUB_PAD, SUB_MARGIN, SUB_AREA = 0.02, 0.06, 0.8


def default_bounds(robot, rotation=None) -> tuple:
    """Bounds containing every cross-section at ``rotation``: xmin, xmax, ymin, ymax [m].

    A WCW position lies in the convex hull of the points ``A_i - R b_i`` (otherwise all
    cables pull into one open half-space), so their bounding box, grown by a margin,
    contains the cross-section.  For a stack of rotations (n, 3, 3), the intersection
    of their boxes (xmin >= xmax or ymin >= ymax when they do not overlap: the
    orientation-set workspace is empty).
    """
    Rs = as_rotation_stack(rotation)
    a = np.stack([robot.base - poly.matvec(robot.platform, R) for R in Rs])
    lo, hi = a[..., :2].min(axis=1), a[..., :2].max(axis=1)  # (n, 2)
    pad = BOUNDS_MARGIN * np.maximum(np.max(hi - lo, axis=1), robot.length_scale)
    lo, hi = (lo - pad[:, None]).max(axis=0), (hi + pad[:, None]).min(axis=0)
    return (float(lo[0]), float(hi[0]), float(lo[1]), float(hi[1]))


def default_prune(robot, n_rotations: int = 1) -> bool:
    """Whether :func:`trace_slice` and the evaluators trace from candidate curves by
    default: from ``PRUNE_FROM_M`` cables, and for a stack of orientations (their union
    holds n_rotations C(m, 6) curves)."""
    return robot.m >= PRUNE_FROM_M or n_rotations > 1


def _vertical_score(C: np.ndarray, degrees: np.ndarray) -> float:
    """Smallest |f_d(0, 1)| / max |f_d| over the components (coefficients C (n, 4, 4) of
    degrees (n,); f_d: the top-degree form).

    Near zero, a component has an asymptotic direction (or, for a line, a direction)
    close to the sweep's vertical: its branches run off to |v| >> 1 within the box.
    """
    score = 1.0
    for d in np.unique(degrees):
        top = np.abs(np.stack([C[degrees == d][:, d - j, j] for j in range(d + 1)], axis=1))
        score = min(score, float(np.min(top[:, d] / top.max(axis=1))))
    return score


def _bound_components(frame: SliceFrame, bounds) -> tuple[list, np.ndarray, np.ndarray]:
    """The lines of the sides of ``bounds`` (bottom, right, top, left: counter-clockwise)
    as components, and the corners (local, world)."""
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


def trace_slice(
    robot,
    z: float,
    rotation=None,
    bounds=None,
    *,
    prune: bool | None = None,
    exhaustive: bool = False,
    hint=None,
) -> Slice:
    """Trace the exact boundary of the COWCW cross-section at height ``z``.

    Parameters
    ----------
    robot : Robot
    z : float [m]
    rotation : array_like, shape (3, 3) or (n, 3, 3), optional
        Platform orientation (identity by default).  A stack of n rotations traces the
        cross-section of the orientation-set workspace: bounded by arcs of the union of
        the orientations' curves, its cells classified by the AND of their point tests
        (each arc then names the orientation of its 6-sets: :attr:`Arc.orientations`).
    bounds : (xmin, xmax, ymin, ymax) [m], optional
        Region traced; defaults to :func:`default_bounds`, which always contains the
        cross-section.  When the cross-section reaches the bounds, the result is its
        part inside them and ``touches_bounds`` is True.
    prune : bool, optional
        Arrange the candidate curves only (those that can carry the boundary), with the
        completeness checks that add what they miss (:mod:`.candidates`); the result is
        the exhaustive arrangement's.  By default (None) as the evaluators trace
        (:func:`default_prune`): from ``PRUNE_FROM_M`` cables, and for a stack of
        orientations; but a single orientation's plane whose curves factor into few
        components (:func:`~.curves.few_components`: symmetric robots, shared
        attachments, flat platforms) is arranged with every curve, which costs less
        there.  True prunes whatever the curves; False arranges every curve, as
        ``exhaustive`` does.
    exhaustive : bool
        Arrange every curve (the reference the candidates are checked against;
        ``prune=False``).  Not with ``prune=True``.
    hint : iterable of (orientation index, 0-based 6-set), optional
        Curves to start the candidates from, e.g. :attr:`Slice.boundary_curves` of a
        nearby height (only with ``prune``; the checks still decide the result).

    Returns
    -------
    Slice

    Examples
    --------
    >>> from cdpr_design import library, rpy, trace_slice
    >>> robot = library.load("IPAnema 2")
    >>> sl = trace_slice(robot, 3.0, rpy(0, 0, 10))
    >>> print(f"{sl.area:.6f} m² in {sl.n_components} component(s), {sl.n_holes} hole(s)")
    23.625830 m² in 1 component(s), 0 hole(s)
    >>> arc = sl.loops[0].arcs[0]
    >>> arc.combination, arc.kind
    ((1, 2, 4, 5, 6, 8), 'conic')

    Above the anchors the cross-section is empty, which is a result, not an error:

    >>> trace_slice(robot, 10.0).empty
    True
    """
    t0 = time.perf_counter()
    Rs = as_rotation_stack(rotation)
    if exhaustive and prune:
        raise InputError(
            "trace_slice: exhaustive=True arranges every curve, prune=True the candidates only; "
            f"got both (prune={prune!r}, exhaustive={exhaustive!r})"
        )
    auto = prune is None and not exhaustive and len(Rs) == 1
    prune = (
        False if exhaustive else default_prune(robot, len(Rs)) if prune is None else bool(prune)
    )
    if not np.isfinite(z):
        raise InputError(f"z must be finite, got {z}")
    if bounds is None:
        bounds = default_bounds(robot, Rs)
        if (
            bounds[0] >= bounds[1] or bounds[2] >= bounds[3]
        ):  # the orientations' hulls do not overlap
            return _empty_slice(float(z), Rs if len(Rs) > 1 else Rs[0], bounds, t0)
    bounds = tuple(float(b) for b in bounds)
    if (
        len(bounds) != 4
        or not all(np.isfinite(bounds))
        or bounds[0] >= bounds[1]
        or bounds[2] >= bounds[3]
    ):
        raise InputError(
            "bounds must be finite (xmin, xmax, ymin, ymax) with xmin < xmax and ymin < "
            f"ymax, got {bounds}"
        )
    hint = None if hint is None else {(int(o), tuple(int(i) for i in S)) for o, S in hint}
    sides = (bounds[1] - bounds[0], bounds[3] - bounds[2])
    thin = min(sides) < MIN_ASPECT * max(sides)
    return _trace(robot, float(z), Rs, bounds, prune and not thin, t0, hint=hint, auto=auto)


def _trace(
    robot, z: float, Rs, bounds, prune: bool, t0: float, hint=None, auto: bool = False
) -> Slice:
    """trace_slice, its arguments checked; ``auto``: ``prune`` is the default, which a
    single orientation's plane of few components (:func:`~.curves.few_components`)
    turns off."""
    centre = np.array([(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2])
    scale = max(bounds[1] - bounds[0], bounds[3] - bounds[2]) / 2

    best = None
    first = few = None
    for angle in ANGLES:
        frame = SliceFrame(centre=centre, scale=scale, angle=angle, z=float(z))
        if first is None:  # per orientation: sets, C, zero, residual, sign
            first = frame, [curve_coefficients(robot, R, frame) for R in Rs]
            fits = first[1]
            few = few_components(*fits[0][:3]) if prune and auto else None
            if few is not None:  # few components: every curve costs less than the candidates
                prune = False
        else:  # the same polynomials in the turned frame
            fits = [_turned(fit, angle - first[0].angle) for fit in first[1]]
        if prune:  # candidates are whole curves, factored once kept
            live = np.array(_live(fits), dtype=int).reshape(-1, 2)
            C = np.stack([fit[1] for fit in fits])[live[:, 0], live[:, 1]]
            degrees = np.stack([poly.degrees(fit[1], FACTOR_TOL) for fit in fits])[
                live[:, 0], live[:, 1]
            ]
            score = _vertical_score(C, degrees) if len(live) else 1.0
            curves = (live, C, degrees)  # made components below, for the frame kept
        else:
            curves = few if few is not None and angle == ANGLES[0] else []  # one orientation's
            for j, (S, C, zero, _, _) in enumerate(fits if not curves else ()):
                components(S, C, zero, j, curves)
            score = _vertical_score(
                np.array([c.C for c in curves]).reshape(-1, 4, 4),
                np.array([c.degree for c in curves], dtype=int),
            )
        if best is None or score > best[0]:
            best = (score, frame, fits, curves)
        if score >= VERTICAL_MARGIN:
            break
    _, frame, fits, curves = best
    if prune:
        live, C, degrees = curves
        curves = [
            Component(C=C[k], degree=int(degrees[k]), sets=[fits[j][0][i]], orientations=[j])
            for k, (j, i) in enumerate(live.tolist())
        ]
    zero = np.concatenate([f[2] for f in fits])
    residual = np.concatenate([f[3] for f in fits])
    bound_comps, corners, corners_w = _bound_components(frame, bounds)
    n_components = len(curves)
    inside_box = Box(corners)

    # the point test of every orientation, ANDed: inside the set's cross-section
    classify = PointTest(np.stack([f[1] for f in fits]), np.stack([f[4] for f in fits]), robot.m)

    def arrange(cs, corners=corners, inside_box=inside_box):  # in the box of these corners
        ds = list(poly.degrees_in_v(np.array([c.C for c in cs]), 1e-12))
        urange = (float(corners[:, 0].min()), float(corners[:, 0].max()))
        points, owners, critical, strict = special_points(cs, ds, urange, inside_box)
        sw = sweep(cs, ds, points, owners, critical, corners[:, 0], inside_box, classify, strict)
        traces = follow_runs(boundary_runs(sw), cs, ds)
        bad = [t for t in traces if not (np.all(np.isfinite(t.points)) and np.isfinite(t.green))]
        if bad:
            rpys = [np.round(matrix_to_rpy(R), 12).tolist() for R in Rs]
            raise TracerError(
                f"trace_slice: {len(bad)} non-finite boundary pieces for {robot.name!r} at "
                f"rpy {rpys[0] if len(rpys) == 1 else rpys} deg, z = {z!r} m"
            )
        loops_local, dangling = chain_loops(
            traces, vertex_ids(traces, sw.points, sw.point_slab, sw.point_owners)
        )
        polish_vertices(loops_local, cs)
        return cs, sw, traces, loops_local, dangling, inside_box

    if prune:

        def arrange_kept(keep, inside=None):  # the components of the kept curves, and the bounds
            found: list[Component] = []
            kept = [c for c, k in zip(curves, keep) if k]
            for j, group in itertools.groupby(
                kept, key=lambda c: c.orientations[0]
            ):  # one stack per orientation
                group = list(group)
                components(
                    [c.sets[0] for c in group],
                    np.stack([c.C for c in group]),
                    np.zeros(len(group), dtype=bool),
                    j,
                    found,
                )
            sub = _sub_bounds(frame, bounds, inside)
            if sub is not None:  # first in the box about the points found inside
                sub_comps, sub_corners, _ = _bound_components(frame, sub)
                result = arrange(found + sub_comps, sub_corners, Box(sub_corners))
                cut = _inner_sides(sub, bounds)
                if not any(cut[t.comp - len(found)] for t in result[2] if t.comp >= len(found)):
                    return result
            return arrange(found + bound_comps)

        candidates = curves + bound_comps
        owners = np.array(_live(fits) + [(-1, -1)] * len(bound_comps), dtype=np.int64).reshape(
            -1, 2
        )
        degrees = list(poly.degrees_in_v(np.array([c.C for c in candidates]), 1e-12))

        # the curves of every orientation's own boundary, which hold the set's
        def own_boundaries():
            held = _within_own(robot, z, Rs, bounds)[1]
            return np.array(
                [(c.orientations[0], c.sets[0]) in held for c in curves]
                + [True] * len(bound_comps)
            )

        def with_own(keep):  # the kept curves and the orientations' boundaries; then every curve
            result = arrange_kept(keep | own_boundaries())
            return arrange_kept(np.ones(len(candidates), dtype=bool)) if result[4] else result

        # a set's fallback, its orientations' own boundaries, is a few dozen curves: it
        # settles what the cover leaves unsettled, however many curves the union has
        fallback = (
            with_own
            if len(Rs) > 1
            else lambda keep: arrange_kept(np.ones(len(candidates), dtype=bool))
        )
        first = (
            None
            if not hint
            else np.array(
                [(c.orientations[0], c.sets[0]) in hint for c in curves]
                + [False] * len(bound_comps)
            )
        )
        result = candidate_arrangement(
            candidates,
            degrees,
            corners,
            inside_box,
            classify,
            arrange_kept,
            z,
            fallback,
            owners,
            first,
            unsettled_fallback=len(Rs) > 1,
        )
        cs, sw, traces, loops_local, dangling, _ = result
    else:
        cs, sw, traces, loops_local, dangling, _ = arrange(curves + bound_comps)
    comps, points = cs, sw.points
    if dangling:
        log.warning("trace_slice: %d boundary pieces did not close into loops (z=%g)", dangling, z)

    area2 = scale * scale
    # loops below the area resolution (slivers left by rounding where curves are nearly
    # degenerate, ~1e-13 of the bounds) are not part of the answer, nor are loops of
    # fewer than 3 points (arcs below the resolution: their Green integral is rounding)
    loops_local = [
        lp
        for lp in loops_local
        if abs(lp.green) > AREA_RESOLUTION and sum(len(t.points) - 1 for t in lp.traces) >= 3
    ]
    comps = _with_every_set(comps, loops_local, fits, inside_box)
    loops = []
    for lp in loops_local:
        arcs = _arcs(lp.traces, comps, frame)
        pts = np.concatenate([t.points[:-1] for t in lp.traces])
        signed = lp.green * area2
        # ∬ p dA in world coordinates, p = centre + scale L(q): area2 (centre A + scale L(∬ q))
        moments = area2 * (frame.to_world(lp.moments) - frame.centre + lp.green * frame.centre)
        loops.append(
            SliceLoop(
                points=frame.to_world(pts),
                hole=signed < 0,
                area=signed,
                arcs=tuple(arcs),
                moments=moments,
            )
        )
    area = max(0.0, float(sum(lp.area for lp in loops)))
    touches = any(comps[t.comp].bound for t in traces)

    arrangement = Arrangement(
        curves=tuple(
            {
                "kind": c.kind,
                "combinations": tuple(tuple(i + 1 for i in S) for S in c.sets),
                "orientations": tuple(c.orientations),
                "coefficients": c.C,
            }
            for c in comps
        ),
        intersections=frame.to_world(points) if len(points) else np.zeros((0, 2)),
        pieces={
            "curve": sw.comp,
            "slab": sw.slab,
            "classification": np.where(
                sw.below != sw.above, "boundary", np.where(sw.above, "inside", "outside")
            ),
        },
        frame=frame,
        zero_curves=int(zero.sum()),
        n_components=n_components,
        fit_residual=float(residual.max()) if len(residual) else 0.0,
        pruned=prune,
    )
    return Slice(
        z=float(z),
        rotation=Rs if len(Rs) > 1 else Rs[0],
        bounds=bounds,
        area=area,
        loops=tuple(loops),
        touches_bounds=touches,
        arrangement=arrangement,
        seconds=time.perf_counter() - t0,
        dangling=dangling,
    )


def _with_every_set(comps: list, loops, fits, box) -> list:
    """``comps`` with each component that carries a loop's arc given every 6-set whose
    curve contains it (:func:`~.curves.containing`): first, in (orientation, 6-set)
    order, those that carry it to rounding (``EXACT_TOL``: the first is the arc's label),
    then those that nearly coincide with it.  An arc's 6-sets are then the plane's, not
    those of the curves an arrangement of candidates happened to keep (on symmetric
    robots a line lies on up to 16 curves, of which the candidates keep a few, other ones
    at other heights), and its label does not change as a family of curves closes in on
    it next to a flat face (which the quadrature would take for a change of arcs)."""
    traces = {}  # component -> its longest trace
    for t in (t for lp in loops for t in lp.traces if not comps[t.comp].bound):
        if len(t.points) > len(traces.get(t.comp, t.points[:0])):
            traces[t.comp] = t.points
    if not traces:
        return comps
    traced = sorted(traces)
    live = _live(fits)
    index = {(j, tuple(fits[j][0][i])): k for k, (j, i) in enumerate(live)}
    own = [[index[p] for p in zip(comps[c].orientations, comps[c].sets)] for c in traced]
    probes = np.stack([traces[c][[len(traces[c]) // 3, 2 * len(traces[c]) // 3]] for c in traced])
    out = list(comps)
    at = np.array(live).reshape(-1, 2)
    C = np.stack([f[1] for f in fits])[at[:, 0], at[:, 1]]
    for c, (rows, dist) in zip(
        traced, containing(C, [comps[c] for c in traced], probes, own, box)
    ):
        if not len(rows):
            continue
        pairs = sorted(
            (bool(d > EXACT_TOL), *live[k]) for k, d in zip(rows.tolist(), dist.tolist())
        )
        out[c] = replace(
            comps[c],
            sets=[tuple(fits[j][0][i]) for _, j, i in pairs],
            orientations=[j for _, j, _ in pairs],
            near=sum(far for far, _, _ in pairs),
        )
    return out


def _inner_sides(sub, bounds) -> list:
    """Which sides of ``sub`` (within ``bounds``), in :func:`_bound_components`' order,
    are not sides of ``bounds``."""
    return [sub[2] > bounds[2], sub[1] < bounds[1], sub[3] < bounds[3], sub[0] > bounds[0]]


def _sub_bounds(frame: SliceFrame, bounds, inside) -> tuple | None:
    """World bounds about the points found inside (local (k, 2)), padded by ``SUB_PAD`` of
    their extent and ``SUB_MARGIN`` local units, within ``bounds``; None (arrange in the
    whole bounds) without points or when that box is not much smaller."""
    if inside is None or not len(inside):
        return None
    pts = frame.to_world(inside)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    pad = SUB_PAD * (hi - lo) + SUB_MARGIN * frame.scale
    sub = (
        max(bounds[0], lo[0] - pad[0]),
        min(bounds[1], hi[0] + pad[0]),
        max(bounds[2], lo[1] - pad[1]),
        min(bounds[3], hi[1] + pad[1]),
    )
    if (sub[1] - sub[0]) * (sub[3] - sub[2]) > SUB_AREA * (bounds[1] - bounds[0]) * (
        bounds[3] - bounds[2]
    ):
        return None
    return sub


def _turned(fit, delta: float) -> tuple:
    """A :func:`~.curves.curve_coefficients` result in the frame turned by ``delta`` [rad]
    about its centre: each f(u, v) becomes f(Q(delta) (u, v)), renormalised (its sign factor
    follows the new leading coefficient)."""
    sets, C, zero, residual, sign = fit
    turned = poly.rotate(C, delta)
    flat = turned.reshape(len(turned), -1)
    lead = flat[np.arange(len(flat)), np.argmax(np.abs(flat), axis=1)]
    safe = np.where(lead != 0, lead, 1.0)
    return sets, turned / safe[:, None, None], zero, residual, sign * np.sign(safe)


def _live(fits) -> list:
    """(orientation, 6-set index) of every curve that does not vanish on the plane."""
    return [(j, int(i)) for j, f in enumerate(fits) for i in np.flatnonzero(~f[2])]


def _own(robot, z: float, R, j: int, box) -> tuple:
    """Orientation ``j``'s own cross-section at ``R``, traced in ``box`` (by default, as
    the evaluators trace: :func:`default_prune`): the box of it (:func:`_box_of`, None
    when empty) and its boundary's curves {(j, 0-based 6-set)}."""
    loops = trace_slice(robot, z, R, box).loops
    if not loops:
        return None, set()
    return _box_of(loops, box), {
        (j, tuple(i - 1 for i in S)) for lp in loops for a in lp.arcs for S in a.combinations
    }


def _box_of(loops, box) -> tuple:
    """The bounding box of ``loops`` (SliceLoop), padded by ``OWN_PAD`` of its size and
    twice its longest densified chord (an arc never bulges beyond), and on its short side
    to ``2 MIN_ASPECT`` of its long side (a thin box is arranged with every curve), inside
    ``box``."""
    pts = np.concatenate([lp.points for lp in loops])
    chord = max(
        float(np.max(np.hypot(*(np.roll(lp.points, -1, axis=0) - lp.points).T))) for lp in loops
    )
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    pad = OWN_PAD * float(np.max(hi - lo)) + 2 * chord
    lo, hi = lo - pad, hi + pad
    grow = np.maximum(0.0, 2 * MIN_ASPECT * float(np.max(hi - lo)) - (hi - lo)) / 2
    lo, hi = lo - grow, hi + grow
    return (max(box[0], lo[0]), min(box[1], hi[0]), max(box[2], lo[1]), min(box[3], hi[1]))


def _within_own(robot, z: float, Rs, box) -> tuple:
    """The curves of the orientations' own boundaries, which hold the set's (the boundary
    of an intersection lies on its terms' boundaries), each traced in the box of the ones
    before it: (box, {(orientation, 0-based 6-set)}); box None when one orientation's
    cross-section is empty (so is the set's)."""
    held = set()
    for j, R in enumerate(Rs):
        box, curves = _own(robot, z, R, j, box)
        if box is None:
            return None, set()
        held |= curves
    return box, held


def _empty_slice(z: float, rotation, bounds, t0: float) -> Slice:
    """An empty cross-section (the orientations'
    bounds do not overlap, or one of them has none)."""
    frame = SliceFrame(centre=np.zeros(2), scale=1.0, angle=ANGLES[0], z=z)
    nothing = np.zeros(0, dtype=int)
    arrangement = Arrangement(
        curves=(),
        intersections=np.zeros((0, 2)),
        frame=frame,
        zero_curves=0,
        n_components=0,
        pieces={"curve": nothing, "slab": nothing, "classification": np.zeros(0, dtype="<U8")},
        fit_residual=0.0,
    )
    return Slice(
        z=z,
        rotation=rotation,
        bounds=tuple(float(b) for b in bounds),
        area=0.0,
        loops=(),
        touches_bounds=False,
        arrangement=arrangement,
        seconds=time.perf_counter() - t0,
    )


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
    return [
        Arc(
            points=frame.to_world(p),
            combinations=tuple(tuple(i + 1 for i in S) for S in comps[c].sets),
            kind=comps[c].kind,
            orientations=tuple(comps[c].orientations),
            near=comps[c].near,
        )
        for c, p in merged
    ]
