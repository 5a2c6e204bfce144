"""Candidate curves: the arrangement of the few curves that carry the boundary.

A cross-section's boundary uses ~10 of its curves, while a set of orientations or many
cables give hundreds (C(m, 6) per orientation).  :func:`candidate_arrangement` finds the
curves that separate inside from outside on lines across the box, arranges those only,
and checks the result for completeness (see its docstring), falling back on every curve
when the checks do not settle.  ``trace_slice(..., prune=True)`` uses it; the exhaustive
arrangement (``prune=False``) is the reference (benchmarks/candidates.py).
"""

from __future__ import annotations

import logging

import numpy as np

from . import poly
from .cover import BUDGET, NEAR, disagreements
from .intersect import MERGE_TOL
from .lines import line_roots, prune_components
from .loops import RESOLUTION, Loop, Trace
from .pencil import PENCIL_CURVES, SQUARE_RADII, separating

__all__ = ["candidate_arrangement", "is_small", "SMALL"]

log = logging.getLogger("cdpr_design.section.trace")

#: Rounds of candidate checks before the arrangement falls back (``fallback``).
PRUNE_ROUNDS = 10
#: Lines per direction across the box (first pass) and across the traced boundary's extent.
PRUNE_LINES, PRUNE_LOCAL_LINES = 64, 16
#: The first pass runs ``PRUNE_LINES`` lines for up to this many curves (m = 8's 28), fewer
#: as 1/sqrt(curves) beyond, down to ``PRUNE_LOCAL_LINES``: a line costs in proportion to
#: the curves it solves, a candidate it misses one more round's arrangement.
PRUNE_LINES_CURVES = 32
#: Below this fraction of the box's area, the cross-section is small: once settled, the
#: cover of the box (:func:`.cover.disagreements`) looks for pieces between the lines.
SMALL = 2e-3
#: The cover of a large cross-section (a piece between the lines can lie beside it too):
#: squares about its boundary and inside it stop at this half-size (local units), and it
#: evaluates at most this many squares (a small one's: ``.cover.NEAR``, ``.cover.BUDGET``).
COARSE_NEAR, COARSE_BUDGET = 4e-2, 4_000
#: The places where the cover finds the loops and the point test disagree are thinned to
#: one per square of this size (local units) before lines are run through them.
COVER_SPACING = 1e-2
#: The cover's windows add curves while at most this many are kept; the fallback on
#: every curve is taken only when there are at most this many (m <= 9).
COVER_CURVES = 160
#: The candidate rounds that do not settle fall back on every curve while there are at
#: most this many (m <= 10; m = 12's 924 would take minutes and gigabytes); beyond, the
#: last arrangement is kept as traced (logged).
FALLBACK_CURVES = 210
#: Offsets (local units, the box's half-size ~1) of the lines beside each traced vertex,
#: and of the two points either side of each traced arc that the point test checks.
PRUNE_OFFSETS = (1e-2, 1e-3, 1e-4, 1e-5, 1e-6)
SIDE_OFFSET = 1e-7
#: Lines per direction through the squares the cover leaves unresolved (at most; evenly
#: chosen): a sliver narrower than its finest square leaves ~10-20 of them.
LOOSE_LINES = 64
#: Half-length (local units) of the lines beside a vertex or a misplaced point.
WINDOW = 0.05
#: Half-sizes (local units) of the windows about a loop's open ends, tried in turn, in
#: which every crossing curve becomes a candidate; and the lines per direction across each.
NEAR_RADII, NEAR_LINES = (1e-3, 1e-2, 0.05, 0.3), 9
#: Circles (radii, local units) and directions on which each traced vertex is checked.
VERTEX_RADII = (1e-6, 1e-4)
VERTEX_DIRECTIONS = 16


def candidate_arrangement(
    comps,
    degrees,
    corners,
    inside_box,
    classify,
    arrange,
    z,
    fallback=None,
    owners=None,
    first=None,
    cover=True,
    unsettled_fallback=False,
):
    """The arrangement of the candidate curves only, checked for completeness.

    Candidates are the curves that separate inside from outside on lines across the box
    (:func:`~.lines.prune_components`).  Then, round by round, lines are added
    where a missed arc would show: across the extent of the traced boundary and of every
    point found inside so far (a thin cross-section falls between the first lines, and
    an arrangement of too few curves can miss it whole), and short ones beside every
    traced vertex where the cross-section is not one sector (a missed short arc cuts the
    corner: :func:`_plain_vertices`) and beside the points where a traced arc stops
    having the WCW on exactly one side (a missed curve crosses it there:
    :func:`_misplaced`); when a loop stays open, or two of its traces meet across a gap
    (:func:`_open_ends`), and the lines add nothing, every curve through those ends (the
    missing arc starts there: :func:`_through`), then every curve crossing windows of
    growing size about them while at most ``COVER_CURVES`` are kept (``NEAR_RADII``: the
    missing arc may start a little away: :func:`_crossing`).  Where more than
    ``pencil.PENCIL_CURVES`` curves pass through a vertex or an open end (a concurrent
    pencil: next to a post, hundreds), the candidates there are those that separate on
    small squares about it (:func:`.pencil.separating`, once per pencil) instead of the
    lines beside it or every curve through it; a loop left open there by less than
    ``MERGE_TOL`` (within the pencil's own arrangement) once they are kept is settled.
    When the cross-section settles, the cover of the box (:func:`.cover.disagreements`)
    proves where the loops and the point test agree (a piece can lie between every line:
    at the ends of a z-extent, or an island beside a large cross-section; the band about
    a large one's boundary is ``COARSE_NEAR`` wide, a small one's ``.cover.NEAR``);
    lines go through the places where they do not, then the curves crossing growing
    windows about them; where it agrees but leaves squares unresolved (a sliver narrower
    than its finest square, or a double line), lines through up to ``LOOSE_LINES`` of
    them.  It is complete when a round adds no candidate, every loop closes and the
    cover agrees.  Otherwise (a round adds nothing while a loop stays
    open or the cover disagrees, or after ``PRUNE_ROUNDS``) it returns
    ``fallback(keep)``, by default the exhaustive arrangement, while there are at most
    ``FALLBACK_CURVES`` curves (or with ``unsettled_fallback``); beyond, the last
    arrangement as traced (logged).
    ``owners`` is passed to :func:`~.lines.prune_components`; ``first`` (bool per
    component), when given, are candidates from the first round too (a hint); ``cover``
    False skips the cover.  Where the cover still disagrees and no candidate is left to
    add, the result goes to ``fallback`` while there are at most ``COVER_CURVES`` curves,
    and is kept as traced (logged) beyond, unless ``unsettled_fallback`` (a fallback
    that stays cheap with many curves: an orientation set's own boundaries).
    ``arrange(keep, inside)`` arranges the kept curves, ``inside`` the points found
    inside so far (local (k, 2)) or None, and returns (components, sweep, traces, loops,
    dangling, the :class:`~.lines.Box` it arranged in): while points found inside
    lie beyond that box (a piece found by the cover), the round is not the last.
    """
    urange = (float(corners[:, 0].min()), float(corners[:, 0].max()))
    vrange = (float(corners[:, 1].min()), float(corners[:, 1].max()))
    inside: list[np.ndarray] = []  # points the point test found inside, on the lines
    n = first_lines(len(comps))
    keep = prune_components(
        comps,
        degrees,
        np.linspace(*urange, n + 2)[1:-1],
        inside_box,
        classify,
        v=np.linspace(*vrange, n + 2)[1:-1],
        inside_points=inside,
        owners=owners,
    )
    if first is not None:
        keep = keep | first
    offsets = np.array([-d for d in PRUNE_OFFSETS] + list(PRUNE_OFFSETS))
    C_all = np.array([c.C for c in comps])
    reach = 0
    checks = _Checked()  # what earlier rounds checked: the same answers again
    for _ in range(PRUNE_ROUNDS):
        inside = [np.concatenate(inside)] if inside else []
        result = arrange(keep, inside[0] if inside else None)
        traces, dangling = result[2], result[4]
        more = keep
        pts = np.concatenate([t.points for t in traces] + inside + [np.zeros((0, 2))])
        if len(pts):
            lo, hi = pts.min(axis=0), pts.max(axis=0)
            pad = 0.1 * (hi - lo) + 1e-6
            lines = [
                np.linspace(lo[k] - pad[k], hi[k] + pad[k], PRUNE_LOCAL_LINES) for k in (0, 1)
            ]
            windows = [
                np.tile([lo[1 - k] - pad[1 - k], hi[1 - k] + pad[1 - k]], (PRUNE_LOCAL_LINES, 1))
                for k in (0, 1)
            ]
            ends = np.unique(
                np.round(
                    np.concatenate([t.points[[0, -1]] for t in traces] + [np.zeros((0, 2))]), 12
                ),
                axis=0,
            )
            region = lambda q: inside_box(q, 0.0) & classify(q)  # noqa: E731
            near = np.concatenate(
                [ends[~checks.plain(ends, region)], checks.misplaced(traces, result[0], classify)]
            )
            # where hundreds of curves meet, their own arrangement makes vertices and arcs
            # below the resolution: one check of the pencil instead (the curves that
            # separate about it), not lines beside each of them
            pencil = _at_pencil(near, comps)
            more = more | checks.pencils(
                near[pencil], lambda q: separating(q, C_all, inside_box, classify), len(comps)
            )
            near = near[~pencil]
            for k, rng in enumerate((urange, vrange)):
                at = (near[:, k : k + 1] + (rng[1] - rng[0]) * offsets).ravel()
                other = np.repeat(near[:, 1 - k], len(offsets))
                ok = (at > rng[0]) & (at < rng[1])
                lines[k] = np.r_[lines[k], at[ok]]
                windows[k] = np.vstack(
                    [windows[k], np.column_stack([other - WINDOW, other + WINDOW])[ok]]
                )
                lines[k], windows[k] = checks.new_lines(k, lines[k], windows[k])
            if len(lines[0]) or len(lines[1]):
                more = more | prune_components(
                    comps,
                    degrees,
                    lines[0],
                    inside_box,
                    classify,
                    v=lines[1],
                    u_window=windows[0],
                    v_window=windows[1],
                    inside_points=inside,
                    owners=owners,
                )
        ends, gaps = (
            _open_ends(result[3], gaps=True)
            if np.array_equal(more, keep)
            else (np.zeros((0, 2)), np.zeros(0))
        )
        at_pencil = _at_pencil(ends, comps)
        if len(
            ends
        ):  # a loop stays open, or a vertex is no intersection: the curves through its ends
            # (at a pencil of hundreds of curves through one point, those about it that separate)
            more = (
                more
                | _through(ends[~at_pencil], comps)
                | checks.pencils(
                    ends[at_pencil],
                    lambda q: separating(q, C_all, inside_box, classify),
                    len(comps),
                )
            )
        # open only within a pencil's own arrangement (below the resolution), every curve
        # that separates about it kept: nothing is missing
        micro = (
            bool(len(ends))
            and np.array_equal(more, keep)
            and bool(at_pencil.all())
            and gaps.max() <= MERGE_TOL
        )
        if micro:  # the loops closed across those gaps by chords
            result = _bridged(result)
            dangling = result[4]
            log.info(
                "trace_slice: loops closed across gaps of at most %.2g at %d points where more "
                "than %d curves meet (their own arrangement, below the resolution; z=%g)",
                gaps.max(),
                len(ends),
                PENCIL_CURVES,
                z,
            )
        if len(ends) and not micro:
            # then every curve that crosses a growing window about them, while few: the
            # missed arc can start at a vertex the open end does not sit on
            more, reach = _grow(more, keep, ends, comps, inside_box, reach, cap=COVER_CURVES)
        open_loops = dangling and not micro
        if cover and np.array_equal(more, keep) and not open_loops:
            # settled: where the point test and the loops disagree, a piece lies between
            # every line so far (the ends of the z-extent, an island beside a large
            # cross-section); lines through those places
            near, budget = (
                (NEAR, BUDGET) if is_small(result[3], corners) else (COARSE_NEAR, COARSE_BUDGET)
            )
            wrong, loose = checks.cover(
                result[3],
                lambda rings: disagreements(
                    classify, corners, inside_box, rings, near=near, budget=budget
                ),
            )
            if not len(wrong) and len(loose):
                # squares the cover could not settle (a double line, or a sliver narrower than
                # its finest square): lines through them keep what separates on them
                loose = loose[poly.spread(len(loose), LOOSE_LINES)]
                more = more | prune_components(
                    comps,
                    degrees,
                    loose[:, 0],
                    inside_box,
                    classify,
                    v=loose[:, 1],
                    inside_points=inside,
                    owners=owners,
                )
            if len(wrong):
                wrong = wrong[
                    np.unique(np.round(wrong / COVER_SPACING), axis=0, return_index=True)[1]
                ]
                more = more | prune_components(
                    comps,
                    degrees,
                    wrong[:, 0],
                    inside_box,
                    classify,
                    v=wrong[:, 1],
                    inside_points=inside,
                    owners=owners,
                )
                if np.array_equal(more, keep) and _beyond(result, inside):
                    # a piece beyond the box arranged: the kept curves, in a box that holds it
                    continue
                # a piece whose ends are cut by curves those lines do not cross (a sliver):
                # every curve crossing growing windows about the places, while they are few
                # (next to a post, even a small window holds hundreds of curves, whose
                # arrangement would be the costliest of the cross-section)
                more, reach = _grow(more, keep, wrong, comps, inside_box, reach, cap=COVER_CURVES)
                if np.array_equal(more, keep) and (
                    len(comps) <= COVER_CURVES or unsettled_fallback
                ):
                    # the cover disagrees, no candidate is left to add: every curve, while few
                    break
                if np.array_equal(more, keep) and not _beyond(result, inside):
                    log.info(
                        "trace_slice: the loops leave out %d places of the point test that no "
                        "candidate settles (z=%g); kept as traced",
                        len(wrong),
                        z,
                    )
                    return result
        if np.array_equal(more, keep) and not _beyond(result, inside):
            if not open_loops:
                return result
            break  # no candidate to add, and a loop stays open
        keep = more
    if len(comps) > FALLBACK_CURVES and not unsettled_fallback:  # every curve would be hundreds
        log.info(
            "trace_slice: candidate curves did not settle (z=%g, %d of %d curves kept); "
            "kept as traced",
            z,
            int(np.count_nonzero(keep)),
            len(comps),
        )
        return result
    log.info("trace_slice: candidate curves did not settle (z=%g); fallback arrangement", z)
    return fallback(keep) if fallback is not None else arrange(np.ones(len(comps), dtype=bool))


def first_lines(n_curves: int) -> int:
    """Lines per direction of the first pass across
    the box for this many curves (bounds included)."""
    scaled = PRUNE_LINES * np.sqrt(PRUNE_LINES_CURVES / max(n_curves, 1))
    return int(np.clip(round(scaled), PRUNE_LOCAL_LINES, PRUNE_LINES))


def _beyond(result, inside) -> bool:
    """Whether points found inside lie outside the box the result was arranged in
    (``result[5]``): arranged again, in a box that holds them."""
    pts = np.concatenate(inside) if inside else np.zeros((0, 2))
    return bool(len(pts)) and not result[5](pts, 1e-12).all()


def is_small(loops, corners) -> bool:
    """Whether traced loops (:class:`.loops.Loop`) cover less than ``SMALL`` of the box
    with these corners (local (4, 2)): the ends of a z-extent."""
    lo, hi = corners.min(axis=0), corners.max(axis=0)
    return sum(abs(lp.green) for lp in loops) < SMALL * float(np.prod(hi - lo))


class _Checked:
    """The checks of one cross-section's rounds, remembered: a line, a vertex or an arc
    that an earlier round checked gives the same answer (the point test and the curves
    are those of the whole cross-section), so only new ones are checked."""

    def __init__(self):
        self.lines = (set(), set())  # per direction: (line, window) already run
        self.vertices: dict = {}  # vertex (rounded) -> the cross-section is one sector there
        self.arcs: dict = {}  # (curve, polyline) -> misplaced points
        self.covers: dict = {}  # loops -> the cover's places
        self.pencil_points = np.zeros(
            (0, 2)
        )  # pencils checked, and the curves that separate about them
        self.pencil_curves = None

    def pencils(self, points: np.ndarray, check, n: int) -> np.ndarray:
        """The union of ``check(points)`` (bool per curve, ``n`` curves) over the points
        checked so far: a point within ``pencil.SQUARE_RADII[0]`` of one checked before
        (the same pencil) is not checked again."""
        if self.pencil_curves is None:
            self.pencil_curves = np.zeros(n, dtype=bool)
        new = []
        for p in np.asarray(points, dtype=float).reshape(-1, 2):
            seen = np.concatenate([self.pencil_points] + [np.array(new).reshape(-1, 2)])
            if not len(seen) or np.min(np.max(np.abs(seen - p), axis=1)) > SQUARE_RADII[0]:
                new.append(p)
        if new:
            new = np.array(new)
            self.pencil_points = np.vstack([self.pencil_points, new])
            self.pencil_curves = self.pencil_curves | check(new)
        return self.pencil_curves

    def cover(self, loops, check) -> np.ndarray:
        """``check(rings)`` of the loops' closed polylines,
        unless these loops were checked before."""
        rings = [np.concatenate([t.points[:-1] for t in lp.traces]) for lp in loops]
        key = tuple(r.tobytes() for r in rings)
        if key not in self.covers:
            self.covers[key] = check(rings)
        return self.covers[key]

    def new_lines(
        self, k: int, lines: np.ndarray, windows: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """The lines of direction k (and their windows) not run before, now marked run."""
        keys = [(a, b, c) for a, (b, c) in zip(lines.tolist(), windows.tolist())]
        fresh = np.array([key not in self.lines[k] for key in keys], dtype=bool)
        self.lines[k].update(keys)
        return lines[fresh], windows[fresh]

    def plain(self, points: np.ndarray, region) -> np.ndarray:
        """:func:`_plain_vertices`, for the vertices not checked before."""
        keys = [tuple(p) for p in points.tolist()]
        todo = [i for i, key in enumerate(keys) if key not in self.vertices]
        if todo:
            for i, ok in zip(todo, _plain_vertices(points[todo], region)):
                self.vertices[keys[i]] = bool(ok)
        return np.array([self.vertices[key] for key in keys], dtype=bool)

    def misplaced(self, traces, comps, classify) -> np.ndarray:
        """:func:`_misplaced`, for the arcs not checked before."""
        keys = [(comps[t.comp].C.tobytes(), t.points.tobytes()) for t in traces]
        todo = [i for i, key in enumerate(keys) if key not in self.arcs]
        for i, found in zip(todo, _misplaced([traces[i] for i in todo], comps, classify)):
            self.arcs[keys[i]] = found
        return np.concatenate([self.arcs[key] for key in keys] + [np.zeros((0, 2))])


#: A curve passes through a point (local units) when its first-order distance is below this.
THROUGH_TOL = 1e-6


def _open_ends(loops, gaps: bool = False):
    """Where consecutive traces of a loop do not meet (local (k, 2), both sides of each gap):
    a loop that did not close, and a vertex that is no intersection of its two arcs'
    curves (the polish moves the ends of one that is onto it).  ``.loops._balance`` joins
    ends up to ``BALANCE_TOL`` apart on a slab boundary, for rounding's sake; with too few
    curves it also closes a loop whose missing arc would run between them."""
    ends, sizes = [], []
    for lp in loops:
        last = np.array([t.points[-1] for t in lp.traces])
        first = np.array([t.points[0] for t in lp.traces[1:] + lp.traces[:1]])
        size = np.hypot(*(last - first).T)
        gap = size > RESOLUTION
        ends += [last[gap], first[gap]]
        sizes += [size[gap], size[gap]]
    out = np.concatenate(ends) if ends else np.zeros((0, 2))
    return (out, np.concatenate(sizes) if sizes else np.zeros(0)) if gaps else out


def _bridged(result) -> tuple:
    """``result`` (:func:`candidate_arrangement`'s) with each gap between consecutive
    traces of a loop (longer than ``RESOLUTION``) closed by a chord: a trace of the
    component before it, with its terms of the area and the first moments."""
    cs, sw, traces, loops, _, box = result
    out, added = [], []
    for lp in loops:
        joined = []
        for k, t in enumerate(lp.traces):
            joined.append(t)
            nxt = lp.traces[(k + 1) % len(lp.traces)]
            a, b = t.points[-1], nxt.points[0]
            if np.hypot(*(b - a)) > RESOLUTION:
                du, dv = b[0] - a[0], b[1] - a[1]
                green = -du * (a[1] + dv / 2)
                moments = (
                    -du * (a[0] * a[1] + (a[0] * dv + a[1] * du) / 2 + du * dv / 3),
                    -du / 2 * (a[1] * a[1] + a[1] * dv + dv * dv / 3),
                )
                chord = Trace(t.comp, np.array([a, b]), green, (t.ends[1], nxt.ends[0]), moments)
                joined.append(chord)
                added.append(chord)
        out.append(Loop(traces=joined))
    return cs, sw, list(traces) + added, out, 0, box


def _at_pencil(points, comps) -> np.ndarray:
    """Whether more than ``pencil.PENCIL_CURVES`` components pass within ``THROUGH_TOL``
    of each point (local (k, 2))."""
    if not len(points):
        return np.zeros(0, dtype=bool)
    return np.count_nonzero(_passing(points, comps), axis=0) > PENCIL_CURVES


def _through(points, comps) -> np.ndarray:
    """Which components pass within ``THROUGH_TOL`` of one of the points (|f| / |grad f|)."""
    if not len(points):
        return np.zeros(len(comps), dtype=bool)
    return np.any(_passing(points, comps), axis=1)


def _passing(points, comps) -> np.ndarray:
    """(components, points) bool: the component passes within ``THROUGH_TOL`` of the point."""
    C = np.array([c.C for c in comps])
    f = poly.evaluate_grid(C, points[:, 0], points[:, 1])
    g = np.hypot(
        poly.evaluate_grid(poly.d_du(C), points[:, 0], points[:, 1]),
        poly.evaluate_grid(poly.d_dv(C), points[:, 0], points[:, 1]),
    )
    return np.abs(f) <= THROUGH_TOL * np.maximum(g, 1e-300)


def _crossing(points, comps, radius: float, inside_box) -> np.ndarray:
    """Which components cross the squares of half-size ``radius`` about the points
    (local (k, 2)): a real root on one of ``NEAR_LINES`` lines per direction across them."""
    hit = np.zeros(len(comps), dtype=bool)
    if not len(points):
        return hit
    C = np.array([c.C for c in comps])
    t = np.linspace(-radius, radius, NEAR_LINES)
    for k in (0, 1):
        lines = (points[:, k : k + 1] + t).ravel()
        centre = np.repeat(points[:, 1 - k], NEAR_LINES)
        _, c, _ = line_roots(
            C, lines, k == 1, inside_box, np.column_stack([centre - radius, centre + radius])
        )
        hit[c] = True
    return hit


def _grow(more, keep, points, comps, inside_box, reach: int, cap=None) -> tuple[np.ndarray, int]:
    """While ``more`` adds no candidate to ``keep``: every curve crossing the next window
    about the points (``NEAR_RADII[reach]``), unless that keeps more than ``cap`` curves.
    Returns ``more`` and the next window's index (windows are shared by a cross-section's
    rounds)."""
    while np.array_equal(more, keep) and reach < len(NEAR_RADII):
        grown = more | _crossing(points, comps, NEAR_RADII[reach], inside_box)
        reach += 1
        if cap is not None and np.count_nonzero(grown) > cap:
            break
        more = grown
    return more, reach


def _plain_vertices(points, region) -> np.ndarray:
    """Whether the cross-section is one sector at each vertex (local (k, 2)): on circles of
    radii ``VERTEX_RADII`` about it, ``region`` (the point test, in the box) changes
    exactly twice.  A vertex of too few curves fails: a missed arc cuts the corner."""
    if not len(points):
        return np.zeros(0, dtype=bool)
    angles = 2 * np.pi * (np.arange(VERTEX_DIRECTIONS) + 0.37) / VERTEX_DIRECTIONS
    ring = np.column_stack([np.cos(angles), np.sin(angles)])
    ok = np.ones(len(points), dtype=bool)
    for r in VERTEX_RADII:
        q = (points[:, None, :] + r * ring[None]).reshape(-1, 2)
        ins = region(q).reshape(len(points), -1)
        ok &= np.count_nonzero(ins != np.roll(ins, 1, axis=1), axis=1) == 2
    return ok


def _misplaced(traces, comps, classify) -> list[np.ndarray]:
    """Points (local) of each traced arc beside which the WCW stops being on exactly one side.

    Each polyline is checked at its inner vertices (points of the exact curve).  Between
    a vertex that passes and one that fails, a missed curve crosses the arc: the
    crossing is bisected along the curve (midpoints projected onto it by Newton steps)
    to ``SIDE_OFFSET``.  Of a polyline that fails everywhere, its middle vertex.
    Returns one (k, 2) array per trace.
    """
    out = [np.zeros((0, 2)) for _ in traces]
    rows = [i for i, t in enumerate(traces) if len(t.points) >= 3]
    if not rows:
        return out

    def one_side(pts, C):
        d = np.column_stack(
            [
                poly.evaluate_rows(poly.d_du(C), pts[:, 0], pts[:, 1]),
                poly.evaluate_rows(poly.d_dv(C), pts[:, 0], pts[:, 1]),
            ]
        )
        n = d / np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-300)[:, None]
        return classify(pts + SIDE_OFFSET * n) != classify(pts - SIDE_OFFSET * n)

    def project(pts, C, steps=3):
        for _ in range(steps):
            f = poly.evaluate_rows(C, pts[:, 0], pts[:, 1])
            g = np.column_stack(
                [
                    poly.evaluate_rows(poly.d_du(C), pts[:, 0], pts[:, 1]),
                    poly.evaluate_rows(poly.d_dv(C), pts[:, 0], pts[:, 1]),
                ]
            )
            pts = pts - (f / np.maximum(np.sum(g * g, axis=1), 1e-300))[:, None] * g
        return pts

    at = np.concatenate([traces[i].points[1:-1] for i in rows])
    C = np.concatenate(
        [np.repeat(comps[traces[i].comp].C[None], len(traces[i].points) - 2, axis=0) for i in rows]
    )
    ok = one_side(at, C)
    lo, hi, Cs, good, owner, start = [], [], [], [], [], 0
    for i in rows:
        t = traces[i]
        k, q = ok[start : start + len(t.points) - 2], at[start : start + len(t.points) - 2]
        start += len(t.points) - 2
        if not k.any():
            out[i] = q[len(q) // 2 : len(q) // 2 + 1]
        elif not k.all():
            switch = np.flatnonzero(k[1:] != k[:-1])
            lo.append(q[switch])
            hi.append(q[switch + 1])
            good.append(k[switch])
            owner.append(np.full(len(switch), i))
            Cs.append(np.repeat(comps[t.comp].C[None], len(switch), axis=0))
    if lo:
        lo, hi, good, Cs, owner = (np.concatenate(x) for x in (lo, hi, good, Cs, owner))
        for _ in range(40):
            if np.max(np.hypot(*(hi - lo).T)) <= SIDE_OFFSET:
                break
            mid = project(0.5 * (lo + hi), Cs)
            same = (one_side(mid, Cs) == good)[:, None]
            lo, hi = np.where(same, mid, lo), np.where(same, hi, mid)
        found = 0.5 * (lo + hi)
        for i in np.unique(owner):
            out[i] = np.concatenate([out[i], found[owner == i]])
    return out
